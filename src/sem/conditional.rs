//! The conditional nodes (ifgreater, ifgreatereq, ifequal, switch) and the logical nodes
//! (and, or, xor, not).
//!
//! Comparisons are IEEE (a NaN operand compares false, so the `in2` branch is taken);
//! integer and boolean selectors compare exactly. Switch is the reference nodegraph's
//! `ifgreater` chain. Degenerate inputs are in docs/semantics.md.

use super::{Arg, Args, Lanes, Ops, Val};
use crate::ops::Op;
use crate::types::Type;

/// Evaluates `op`, one of this family's ops (the registry's `Native` entries of the family) for output type `ty`; `None` for another op or arguments of
/// the wrong kind.
pub fn eval<O: Ops>(o: &mut O, op: Op, ty: &Type, a: &Args<'_, O>) -> Option<Val<O>> {
    match op {
        Op::IfGreater | Op::IfGreaterEq | Op::IfEqual => {
            let take = compare(o, op, a.args.first()?, a.args.get(1)?)?;
            if a.args.len() < 4 {
                // The boolean-output variants: `(value1 OP value2) ? true : false`.
                return Some(Val::B(take));
            }
            select(o, ty, take, a.args.get(2)?, a.args.get(3)?)
        }
        Op::Switch => switch(o, ty, a),
        Op::And => {
            let (x, y) = (a.bool(0)?, a.bool(1)?);
            Some(Val::B(o.and(x, y)))
        }
        Op::Or => {
            let (x, y) = (a.bool(0)?, a.bool(1)?);
            Some(Val::B(o.or(x, y)))
        }
        // NG_logical_xor: (in1 && !in2) || (in2 && !in1), which is "exactly one".
        Op::Xor => {
            let (x, y) = (a.bool(0)?, a.bool(1)?);
            Some(Val::B(o.xor(x, y)))
        }
        Op::Not => {
            let x = a.bool(0)?;
            Some(Val::B(o.not(x)))
        }
        _ => None,
    }
}

/// `value1 > value2` (ifgreater), `>=` (ifgreatereq) or `==` (ifequal), on floats (lane
/// 0), integers or booleans (false < true) as the variant declares them.
fn compare<O: Ops>(o: &mut O, op: Op, x: &Arg<'_, O>, y: &Arg<'_, O>) -> Option<O::B> {
    Some(match (x, y) {
        (Arg::I(x), Arg::I(y)) => match op {
            Op::IfGreater => o.ilt(*y, *x),
            Op::IfGreaterEq => o.ige(*x, *y),
            _ => o.ieq(*x, *y),
        },
        (Arg::B(x), Arg::B(y)) => {
            let ny = o.not(*y);
            match op {
                Op::IfGreater => o.and(*x, ny),
                Op::IfGreaterEq => o.or(*x, ny),
                _ => {
                    let d = o.xor(*x, *y);
                    o.not(d)
                }
            }
        }
        _ => {
            let (x, y) = (x.lane(0)?, y.lane(0)?);
            match op {
                Op::IfGreater => o.gt(x, y),
                Op::IfGreaterEq => o.ge(x, y),
                _ => o.eq(x, y),
            }
        }
    })
}

/// `c ? x : y` of values of type `ty` (float lanes lane-wise, one-lane values
/// broadcasting; integers; booleans).
fn select<O: Ops>(o: &mut O, ty: &Type, c: O::B, x: &Arg<'_, O>, y: &Arg<'_, O>) -> Option<Val<O>> {
    Some(match (x, y) {
        (Arg::I(p), Arg::I(q)) => Val::I(o.iselect(c, *p, *q)),
        (Arg::B(p), Arg::B(q)) => Val::B(o.bselect(c, *p, *q)),
        _ => {
            let n = ty.lanes()?;
            let mut out = Lanes::<O>::new();
            for i in 0..n {
                let (p, q) = (x.lane(i)?, y.lane(i)?);
                out.push(o.select(c, p, q));
            }
            Val::F(out)
        }
    })
}

/// NG_switch_*: `ifgreater(k, which)` for k = 1..10 from the outside in: `which < 1` gives
/// in1, `[k, k+1)` gives in(k+1), `which >= 10` (and NaN) gives zero. `which` is float or
/// integer; inputs are `in1..in10` then `which`. A selector known now picks its input.
fn switch<O: Ops>(o: &mut O, ty: &Type, a: &Args<'_, O>) -> Option<Val<O>> {
    let n = ty.lanes()?;
    let which = a.args.get(10)?;
    let known = match which {
        Arg::I(w) => o.known_int(*w).map(|w| (1..=10).find(|&k| k > w)),
        Arg::F(l) => {
            let w = *l.first()?;
            o.known_f(w).map(|w| (1..=10).find(|&k| k as f64 > w))
        }
        _ => return None,
    };
    let zero = o.c(0.0);
    let zeros = Arg::F(core::slice::from_ref(&zero));
    if let Some(pick) = known {
        let v = match pick {
            Some(k) => a.args.get(k as usize - 1)?,
            None => &zeros,
        };
        let mut out = Lanes::<O>::new();
        for i in 0..n {
            out.push(v.lane(i)?);
        }
        return Some(Val::F(out));
    }
    let mut acc: Lanes<O> = (0..n).map(|_| zero).collect();
    for k in (1..=10i32).rev() {
        let take = match which {
            Arg::I(w) => {
                let kc = o.ic(k);
                o.ilt(*w, kc)
            }
            Arg::F(l) => {
                let kf = o.c(k as f64);
                o.gt(kf, l[0])
            }
            _ => return None,
        };
        let x = a.args.get(k as usize - 1)?;
        for (i, v) in acc.iter_mut().enumerate() {
            *v = o.select(take, x.lane(i)?, *v);
        }
    }
    Some(Val::F(acc))
}
