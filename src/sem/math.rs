//! The scalar math: arithmetic, trigonometry, exp/ln/pow, rounding, min/max/clamp, and the
//! matrix product and quotient.
//!
//! Formulas follow the reference GLSL (stdlib_genglsl_impl.mtlx inline templates) and, for
//! the nodes that are nodegraphs in the reference (safepower, trianglewave,
//! mincomponent/maxcomponent), the nodegraph's node math in its order. Degenerate inputs
//! follow docs/semantics.md.

use super::{clamp, fmod, safe_div, safe_pow, safe_sqrt, sign, Arg, Args, Func, Lanes, Ops, Val};
use crate::ops::Op;
use crate::types::Type;

/// Lane-wise `f` over `n` output lanes of the first `K` arguments (one-lane arguments
/// broadcast).
fn map<O: Ops, const K: usize>(
    o: &mut O,
    n: usize,
    a: &Args<'_, O>,
    f: impl Fn(&mut O, [O::F; K]) -> O::F,
) -> Option<Val<O>> {
    let mut out = Lanes::<O>::new();
    for i in 0..n {
        let x = a.at::<K>(i)?;
        out.push(f(o, x));
    }
    Some(Val::F(out))
}

/// Natural log; `x <= 0` gives `ln(FLT_MIN)` (OSL `safe_log`).
pub fn safe_ln<O: Ops>(o: &mut O, x: O::F) -> O::F {
    let zero = o.c(0.0);
    let l = o.func(Func::Ln, x);
    let le = o.le(x, zero);
    let floor = o.c((f32::MIN_POSITIVE as f64).ln());
    o.select(le, floor, l)
}

/// asin or acos of `x` clamped to [-1, 1] (GLSL clamp).
fn arc<O: Ops>(o: &mut O, f: Func, x: O::F) -> O::F {
    let (lo, hi) = (o.c(-1.0), o.c(1.0));
    let c = clamp(o, x, lo, hi);
    o.func(f, c)
}

/// Evaluates `op`, one of this family's ops (the registry's `Native` entries of the family) for output type `ty`; `None` for another op or arguments of
/// the wrong kind.
pub fn eval<O: Ops>(o: &mut O, op: Op, ty: &Type, a: &Args<'_, O>) -> Option<Val<O>> {
    let n = ty.lanes().unwrap_or(1);
    if *ty == Type::Integer {
        return Some(Val::I(match op {
            Op::Add | Op::Subtract => {
                let (x, y) = (a.int(0)?, a.int(1)?);
                if op == Op::Add {
                    o.iadd(x, y)
                } else {
                    o.isub(x, y)
                }
            }
            // ND_floor_integer and the others: `int(f(x))`, NaN giving 0, saturating.
            Op::Floor | Op::Ceil | Op::Round => {
                let x = a.x(0, 0)?;
                let r = match op {
                    Op::Floor => o.floor(x),
                    Op::Ceil => o.ceil(x),
                    _ => o.round_even(x),
                };
                o.to_int(r)
            }
            _ => return None,
        }));
    }
    let dim = match ty {
        Type::Matrix33 => Some(3),
        Type::Matrix44 => Some(4),
        _ => None,
    };
    if let (Some(d), Op::Multiply | Op::Divide) = (dim, op) {
        let (x, y) = (a.lanes(0)?, a.lanes(1)?);
        let y = if op == Op::Divide {
            super::linalg::inverse(o, d, y)?
        } else {
            Lanes::<O>::from_slice(y)
        };
        return Some(Val::F(matmul(o, d, x, &y)?));
    }
    match op {
        Op::Add => map(o, n, a, |o, [x, y]| o.add(x, y)),
        Op::Subtract => map(o, n, a, |o, [x, y]| o.sub(x, y)),
        Op::Multiply => map(o, n, a, |o, [x, y]| o.mul(x, y)),
        // docs/semantics.md: a zero divisor lane gives 0 (never IEEE inf/NaN).
        Op::Divide => map(o, n, a, |o, [x, y]| safe_div(o, x, y)),
        // GLSL mod with safe division: a - b * floor(b == 0 ? 0 : a / b).
        Op::Modulo => map(o, n, a, |o, [x, y]| fmod(o, x, y)),
        Op::Fract => map(o, n, a, |o, [x]| {
            let f = o.floor(x);
            o.sub(x, f)
        }),
        // `amount - in` (argument order: in, amount; amount may be a float).
        Op::Invert => map(o, n, a, |o, [x, amount]| o.sub(amount, x)),
        Op::AbsVal => map(o, n, a, |o, [x]| o.abs(x)),
        Op::Sign => map(o, n, a, |o, [x]| sign(o, x)),
        Op::Floor => map(o, n, a, |o, [x]| o.floor(x)),
        Op::Ceil => map(o, n, a, |o, [x]| o.ceil(x)),
        // round: half to even (GLSL roundEven, as llvmpipe evaluates round).
        Op::Round => map(o, n, a, |o, [x]| o.round_even(x)),
        Op::Power => map(o, n, a, |o, [x, y]| safe_pow(o, x, y)),
        // NG_safepower: sign(in1) * power(absval(in1), in2).
        Op::SafePower => map(o, n, a, |o, [x, y]| {
            let s = sign(o, x);
            let ax = o.abs(x);
            let p = safe_pow(o, ax, y);
            o.mul(s, p)
        }),
        Op::Sin => map(o, n, a, |o, [x]| o.func(Func::Sin, x)),
        Op::Cos => map(o, n, a, |o, [x]| o.func(Func::Cos, x)),
        Op::Tan => map(o, n, a, |o, [x]| o.func(Func::Tan, x)),
        Op::Exp => map(o, n, a, |o, [x]| o.func(Func::Exp, x)),
        Op::Asin => map(o, n, a, |o, [x]| arc(o, Func::Asin, x)),
        Op::Acos => map(o, n, a, |o, [x]| arc(o, Func::Acos, x)),
        // atan2(0, 0) is 0.
        Op::Atan2 => map(o, n, a, |o, [y, x]| super::safe_atan2(o, y, x)),
        // docs/semantics.md: sqrt of a negative gives 0.
        Op::Sqrt => map(o, n, a, |o, [x]| safe_sqrt(o, x)),
        Op::Ln => map(o, n, a, |o, [x]| safe_ln(o, x)),
        // clamp = min(max(x, low), high) with the NaN rule of min/max (NaN gives low).
        Op::Clamp => map(o, n, a, |o, [x, lo, hi]| clamp(o, x, lo, hi)),
        // min/max: the non-NaN operand (IEEE minNum/maxNum).
        Op::Min => map(o, n, a, |o, [x, y]| o.min(x, y)),
        Op::Max => map(o, n, a, |o, [x, y]| o.max(x, y)),
        // NG_trianglewave_float: `0.5 - |mod(|x|, 1) - 0.5|`.
        Op::TriangleWave => map(o, n, a, |o, [x]| {
            let (half, one) = (o.c(0.5), o.c(1.0));
            let ax = o.abs(x);
            let m = fmod(o, ax, one);
            let d = o.sub(m, half);
            let ad = o.abs(d);
            o.sub(half, ad)
        }),
        // NG_mincomponent/NG_maxcomponent: `f(x, y)` for 2 lanes, `f(f(x, y), z)` for 3,
        // `f(f(x, y), f(z, w))` for 4.
        Op::MinComponent | Op::MaxComponent => {
            let f = |o: &mut O, x, y| {
                if op == Op::MinComponent {
                    o.min(x, y)
                } else {
                    o.max(x, y)
                }
            };
            let lanes = match a.args.first()? {
                Arg::F(l) => *l,
                _ => return None,
            };
            Some(Val::F(smallvec::smallvec![match *lanes {
                [x] => x,
                [x, y] => f(o, x, y),
                [x, y, z] => {
                    let xy = f(o, x, y);
                    f(o, xy, z)
                }
                [x, y, z, w] => {
                    let xy = f(o, x, y);
                    let zw = f(o, z, w);
                    f(o, xy, zw)
                }
                _ => return None,
            }]))
        }
        _ => None,
    }
}

/// The MaterialX matrix product `a * b` of two `n` x `n` row-major matrices (the
/// reference's `mx_matrix_mul(in2, in1)` on the transposed GLSL matrices): `r[i][j] =
/// sum_k a[i][k] * b[k][j]`, summed in k order.
pub fn matmul<O: Ops>(o: &mut O, n: usize, a: &[O::F], b: &[O::F]) -> Option<Lanes<O>> {
    if a.len() < n * n || b.len() < n * n {
        return None;
    }
    let mut out = Lanes::<O>::new();
    for idx in 0..n * n {
        let (i, j) = (idx / n, idx % n);
        let mut s = o.mul(a[i * n], b[j]);
        for k in 1..n {
            let p = o.mul(a[i * n + k], b[k * n + j]);
            s = o.add(s, p);
        }
        out.push(s);
    }
    Some(out)
}
