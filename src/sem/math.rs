//! The math nodes written once so far: `safepower`, `trianglewave`, `mincomponent` and
//! `maxcomponent` (nodegraphs in the reference, reproduced node by node). The other math
//! nodes are still the interpreter's code (`interp::ops::math`) with hand-written CLIF in
//! codegen.

use super::{fmod, safe_pow, sign, Args, Lanes, Ops};
use crate::ops::Op;

/// The ops of this family written here.
pub const OPS: &[Op] = &[
    Op::SafePower,
    Op::TriangleWave,
    Op::MinComponent,
    Op::MaxComponent,
];

/// Evaluates `op` of [`OPS`], giving `n` output lanes; `None` for another op or an
/// argument of the wrong kind.
pub fn eval<O: Ops>(o: &mut O, op: Op, n: usize, a: &Args<'_, O>) -> Option<Lanes<O>> {
    Some(match op {
        // NG_safepower: sign(in1) * power(absval(in1), in2).
        Op::SafePower => (0..n)
            .map(|i| {
                let (x, y) = (a.x(0, i)?, a.x(1, i)?);
                let s = sign(o, x);
                let ax = o.abs(x);
                let p = safe_pow(o, ax, y);
                Some(o.mul(s, p))
            })
            .collect::<Option<Lanes<O>>>()?,
        // NG_trianglewave_float: `0.5 - |mod(|x|, 1) - 0.5|`.
        Op::TriangleWave => (0..n)
            .map(|i| {
                let (half, one) = (o.c(0.5), o.c(1.0));
                let ax = o.abs(a.x(0, i)?);
                let m = fmod(o, ax, one);
                let d = o.sub(m, half);
                let ad = o.abs(d);
                Some(o.sub(half, ad))
            })
            .collect::<Option<Lanes<O>>>()?,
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
            let lanes = match &a.args.first()? {
                super::Arg::F(l) => *l,
                _ => return None,
            };
            smallvec::smallvec![match *lanes {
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
            }]
        }
        _ => return None,
    })
}
