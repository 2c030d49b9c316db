//! The conditional nodes (ifgreater, ifgreatereq, ifequal, switch) and the logical nodes
//! (and, or, xor, not).
//!
//! Comparisons are IEEE (a NaN operand compares false, so the `in2` branch is taken);
//! integer and boolean selectors compare exactly. Switch is the reference nodegraph's
//! `ifgreater` chain. Degenerate inputs are in docs/semantics.md.

use mxjit_runtime::Real;

use super::Cx;
use crate::interp::value::V;
use crate::ops::Op;

/// The ops this family implements.
pub(super) const OPS: &[Op] = &[
    Op::IfGreater,
    Op::IfGreaterEq,
    Op::IfEqual,
    Op::Switch,
    Op::And,
    Op::Or,
    Op::Xor,
    Op::Not,
];

/// Evaluates one of [`OPS`].
pub(super) fn eval<'g, R: Real>(op: Op, cx: &Cx<'_, 'g, R>) -> V<'g, R> {
    match op {
        Op::IfGreater | Op::IfGreaterEq | Op::IfEqual => {
            let take_first = compare(op, cx.a(0), cx.a(1));
            if cx.args.len() < 4 {
                // The boolean-output variants: `(value1 OP value2) ? true : false`.
                V::B(take_first)
            } else if take_first {
                *cx.a(2)
            } else {
                *cx.a(3)
            }
        }
        Op::Switch => switch(cx),
        Op::And => V::B(cx.a(0).bool() && cx.a(1).bool()),
        Op::Or => V::B(cx.a(0).bool() || cx.a(1).bool()),
        // NG_logical_xor: (in1 && !in2) || (in2 && !in1).
        Op::Xor => {
            let (a, b) = (cx.a(0).bool(), cx.a(1).bool());
            V::B((a && !b) || (b && !a))
        }
        Op::Not => V::B(!cx.a(0).bool()),
        _ => V::Null,
    }
}

/// `value1 > value2` (ifgreater), `>=` (ifgreatereq) or `==` (ifequal), on floats,
/// integers or booleans as the variant declares them.
fn compare<R: Real>(op: Op, a: &V<'_, R>, b: &V<'_, R>) -> bool {
    match (a, b) {
        (V::I(x), V::I(y)) => match op {
            Op::IfGreater => x > y,
            Op::IfGreaterEq => x >= y,
            _ => x == y,
        },
        (V::B(x), V::B(y)) => match op {
            Op::IfGreater => x & !y,
            Op::IfGreaterEq => x | !y,
            _ => x == y,
        },
        _ => {
            let (x, y) = (a.x(), b.x());
            match op {
                Op::IfGreater => x > y,
                Op::IfGreaterEq => x >= y,
                _ => x == y,
            }
        }
    }
}

/// NG_switch_*: `ifgreater(k, which)` for k = 1..10 from the outside in: `which < 1` gives
/// in1, `[k, k+1)` gives in(k+1), `which >= 10` (and NaN) gives zero. `which` is float or
/// integer; inputs are `in1..in10` then `which`.
fn switch<'g, R: Real>(cx: &Cx<'_, 'g, R>) -> V<'g, R> {
    let which = cx.args.get(10).copied().unwrap_or(V::Null);
    let pick = (1..=10i32).find(|&k| match which {
        V::I(w) => k > w,
        _ => R::from_i32(k) > which.x(),
    });
    match pick {
        Some(k) => cx.args.get(k as usize - 1).copied().unwrap_or(V::Null),
        None => cx.map(|_| R::ZERO),
    }
}
