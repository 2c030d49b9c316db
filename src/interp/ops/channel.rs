//! The channel nodes in the interpreter: [`crate::sem::channel`] evaluated on `R` lanes,
//! and the surfaceshader converts (`surface_unlit` of the colour).

use mxjit_runtime::Real;

use super::Cx;
use crate::interp::value::V;
use crate::ops::Op;
use crate::types::Type;

/// The ops this family implements.
pub(super) const OPS: &[Op] = &[
    Op::Extract,
    Op::Convert,
    Op::Combine2,
    Op::Combine3,
    Op::Combine4,
    Op::Separate2,
    Op::Separate3,
    Op::Separate4,
];

/// Evaluates one of [`OPS`].
pub(super) fn eval<'g, R: Real>(op: Op, cx: &Cx<'_, 'g, R>) -> V<'g, R> {
    if !(op == Op::Convert && *cx.ty == Type::SurfaceShader) {
        return super::sem_eval(cx, |o, _, args| {
            crate::sem::channel::eval(o, op, cx.ty, args)
        });
    }
    // The surfaceshader converts: `surface_unlit` with the colour as emission colour (and
    // alpha as opacity for the four-channel inputs).
    let v = cx.a(0);
    let c = widen(v, 3);
    let opacity = if v.lanes().len() == 4 {
        v.lane(3)
    } else {
        R::ONE
    };
    surface_unlit(c, opacity)
}

/// The reference conversion of `v` to `n` channels: a scalar (float, integer, boolean)
/// broadcasts; otherwise leading channels are kept and missing ones are 0, except the
/// fourth, which is 1.
fn widen<R: Real>(v: &V<'_, R>, n: usize) -> [R; 16] {
    let src = v.lanes();
    let mut out = [R::ZERO; 16];
    for (k, o) in out.iter_mut().enumerate().take(n.min(16)) {
        *o = if src.len() <= 1 {
            v.x()
        } else if k < src.len() {
            src[k]
        } else if k == 3 {
            R::ONE
        } else {
            R::ZERO
        };
    }
    out
}

/// `mx_surface_unlit` with emission 1, transmission 0, transmission colour 1:
/// `color = emission * emission_color * opacity`,
/// `transparency = mix(1, transmission * transmission_color, opacity)`
/// (llvmpipe's `mix(x, y, a) = x + a * (y - x)`).
fn surface_unlit<'g, R: Real>(c: [R; 16], opacity: R) -> V<'g, R> {
    let (emission, transmission, tcolor) = (R::ONE, R::ZERO, R::ONE);
    let t = transmission * tcolor;
    V::Shader {
        color: core::array::from_fn(|k| emission * c[k] * opacity),
        transparency: [R::ONE + opacity * (t - R::ONE); 3],
    }
}
