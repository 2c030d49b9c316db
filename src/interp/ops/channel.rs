//! The channel nodes: extract, convert, combine, separate.
//!
//! Convert follows the reference nodegraphs: a float (or a boolean or integer, through
//! float) broadcasts to every channel, alpha included; widening pads 0, except the fourth
//! channel, which is 1; narrowing keeps the leading channels; the surfaceshader variants
//! are `surface_unlit` with the colour as emission colour (and alpha as opacity for the
//! four-channel inputs). Degenerate inputs are in docs/semantics.md.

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
    match op {
        Op::Extract => extract(cx),
        Op::Convert => convert(cx),
        Op::Combine2 | Op::Combine3 | Op::Combine4 => {
            // The lanes of the inputs in order (combine2_color4CF, _vector4VF, _vector4VV
            // concatenate a color3/vector3/vector2 with the rest).
            let mut out = [R::ZERO; 16];
            let mut n = 0;
            for a in cx.args {
                for &x in a.lanes() {
                    if n < out.len() {
                        out[n] = x;
                        n += 1;
                    }
                }
            }
            cx.map(|k| out[k])
        }
        Op::Separate2 | Op::Separate3 | Op::Separate4 => {
            let v = cx.a(0);
            let k = cx.output as usize;
            V::scalar(v.lanes().get(k).copied().unwrap_or(R::ZERO))
        }
        _ => V::Null,
    }
}

/// `in[index]`: a channel of a colour or vector, a row of a matrix (MaterialX matrices are
/// row-major; GLSL's column `index` of the transposed matrix is MaterialX row `index`).
/// An index outside the value gives 0 (a zero row).
fn extract<'g, R: Real>(cx: &Cx<'_, 'g, R>) -> V<'g, R> {
    let v = cx.a(0);
    let index = cx.a(1).int();
    let width = match cx.tys.first().copied() {
        Some(Type::Matrix33) => 3,
        Some(Type::Matrix44) => 4,
        _ => 1,
    };
    let rows = v.lanes().len() / width;
    let ok = index >= 0 && (index as usize) < rows;
    V::from_fn(width, |k| {
        if ok {
            v.lanes()[index as usize * width + k]
        } else {
            R::ZERO
        }
    })
}

fn convert<'g, R: Real>(cx: &Cx<'_, 'g, R>) -> V<'g, R> {
    let v = cx.a(0);
    match cx.ty {
        // float(bool), float(int).
        Type::Float => V::scalar(v.x()),
        // NG_convert_boolean_integer: ifequal(in, true) ? 1 : 0.
        Type::Integer => match v {
            V::B(b) => V::I(*b as i32),
            V::I(i) => V::I(*i),
            _ => V::I(v.x().to_i32_sat()),
        },
        // NG_convert_integer_boolean: not(ifequal(in, 0)).
        Type::Boolean => match v {
            V::I(i) => V::B(*i != 0),
            V::B(b) => V::B(*b),
            _ => V::B(v.x() != R::ZERO),
        },
        Type::SurfaceShader => {
            let c = widen(v, 3);
            let opacity = if v.lanes().len() == 4 {
                v.lane(3)
            } else {
                R::ONE
            };
            surface_unlit(c, opacity)
        }
        ty => match ty.lanes() {
            Some(n) => {
                let w = widen(v, n);
                V::from_fn(n, |k| w[k])
            }
            None => V::Null,
        },
    }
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
