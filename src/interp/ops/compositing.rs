//! The compositing nodes: premult/unpremult, the blend modes, the Porter-Duff operators,
//! inside/outside and mix (every data type, and the surface shader mix).
//!
//! Formulas are the reference's inline GLSL and `mx_*.glsl` files in their operation order;
//! overlay is its reference nodegraph. Degenerate inputs are in
//! docs/semantics.md.

use mxjit_runtime::real::glsl_min;
use mxjit_runtime::Real;

use super::Cx;
use crate::interp::value::V;
use crate::ops::Op;
use crate::types::Type;

/// The ops this family implements.
pub(super) const OPS: &[Op] = &[
    Op::Premult,
    Op::Unpremult,
    Op::Plus,
    Op::Minus,
    Op::Difference,
    Op::Burn,
    Op::Dodge,
    Op::Screen,
    Op::Overlay,
    Op::DisjointOver,
    Op::In,
    Op::Mask,
    Op::Matte,
    Op::Out,
    Op::Over,
    Op::Inside,
    Op::Outside,
    Op::Mix,
];

/// `M_FLOAT_EPS` of `lib/mx_math.glsl`, as the reference's f32 literal: the f64
/// evaluator compares against the same number as the f32 ones, so that an input of
/// "1e-8" (f32 9.99999994e-9) is guarded in neither precision rather than in f64 only.
const EPS: f64 = 1e-8f32 as f64;

/// Evaluates one of [`OPS`].
pub(super) fn eval<'g, R: Real>(op: Op, cx: &Cx<'_, 'g, R>) -> V<'g, R> {
    let one = R::ONE;
    match op {
        Op::Premult => {
            let c = cx.a(0);
            let a = c.lane(3);
            V::f(&[c.lane(0) * a, c.lane(1) * a, c.lane(2) * a, a])
        }
        Op::Unpremult => {
            let c = cx.a(0);
            let a = c.lane(3);
            // rgb / a; a == 0 gives rgb 0 (docs/semantics.md).
            let d = |x: R| if a == R::ZERO { R::ZERO } else { x / a };
            V::f(&[d(c.lane(0)), d(c.lane(1)), d(c.lane(2)), a])
        }
        Op::Plus => cx.map3(|fg, bg, m| (m * (bg + fg)) + ((one - m) * bg)),
        Op::Minus => cx.map3(|fg, bg, m| (m * (bg - fg)) + ((one - m) * bg)),
        Op::Difference => cx.map3(|fg, bg, m| (m * (bg - fg).abs()) + ((one - m) * bg)),
        Op::Screen => cx.map3(|fg, bg, m| (m * (one - (one - fg) * (one - bg))) + ((one - m) * bg)),
        Op::Burn => cx.map3(|fg, bg, m| {
            if fg.abs() < R::lit(EPS) {
                R::ZERO
            } else {
                m * (one - ((one - bg) / fg)) + ((one - m) * bg)
            }
        }),
        Op::Dodge => cx.map3(|fg, bg, m| {
            if (one - fg).abs() < R::lit(EPS) {
                R::ZERO
            } else {
                m * (bg / (one - fg)) + ((one - m) * bg)
            }
        }),
        Op::Overlay => cx.map3(|fg, bg, m| {
            // NG_overlay_float, node by node.
            let upper = (fg * bg) * R::TWO;
            let lower = one - ((one - bg) * (one - fg)) * R::TWO;
            let sel = if bg >= R::HALF { lower } else { upper };
            mix(bg, sel, m)
        }),
        Op::DisjointOver => disjointover(cx),
        Op::In => porter_duff(cx, |fg, bg, k| fg[k] * bg[3]),
        Op::Mask => porter_duff(cx, |fg, bg, k| bg[k] * fg[3]),
        Op::Out => porter_duff(cx, |fg, bg, k| fg[k] * (one - bg[3])),
        Op::Matte => {
            let (fg, bg, m) = (lanes4(cx.a(0)), lanes4(cx.a(1)), cx.a(2).x());
            let fa = fg[3];
            let top: [R; 4] = core::array::from_fn(|k| {
                if k < 3 {
                    fg[k] * fa + bg[k] * (one - fa)
                } else {
                    fa + (bg[3] * (one - fa))
                }
            });
            V::from_fn(4, |k| top[k] * m + (bg[k] * (one - m)))
        }
        Op::Over => {
            let (fg, bg, m) = (lanes4(cx.a(0)), lanes4(cx.a(1)), cx.a(2).x());
            V::from_fn(4, |k| {
                (fg[k] + (bg[k] * (one - fg[3]))) * m + bg[k] * (one - m)
            })
        }
        Op::Inside => cx.map2(|x, mask| x * mask),
        Op::Outside => cx.map2(|x, mask| x * (one - mask)),
        Op::Mix => {
            if cx.ty.is_shader() {
                mix_shader(cx)
            } else {
                cx.map3(|fg, bg, m| mix(bg, fg, m))
            }
        }
        _ => V::Null,
    }
}

use super::mix;

fn lanes4<R: Real>(v: &V<'_, R>) -> [R; 4] {
    core::array::from_fn(|k| v.lane(k))
}

/// The in/mask/out template: `(f(fg, bg) * mix) + (bg * (1 - mix))` on the four lanes.
fn porter_duff<'g, R: Real>(
    cx: &Cx<'_, 'g, R>,
    f: impl Fn(&[R; 4], &[R; 4], usize) -> R,
) -> V<'g, R> {
    let (fg, bg, m) = (lanes4(cx.a(0)), lanes4(cx.a(1)), cx.a(2).x());
    V::from_fn(4, |k| (f(&fg, &bg, k) * m) + (bg[k] * (R::ONE - m)))
}

/// `mx_disjointover_color4`.
fn disjointover<'g, R: Real>(cx: &Cx<'_, 'g, R>) -> V<'g, R> {
    let (fg, bg, m) = (lanes4(cx.a(0)), lanes4(cx.a(1)), cx.a(2).x());
    let one = R::ONE;
    let summed = fg[3] + bg[3];
    let rgb: [R; 3] = if summed <= one {
        core::array::from_fn(|k| fg[k] + bg[k])
    } else if bg[3].abs() < R::lit(EPS) {
        [R::ZERO; 3]
    } else {
        let x = (one - fg[3]) / bg[3];
        core::array::from_fn(|k| fg[k] + bg[k] * x)
    };
    let a = glsl_min(summed, one);
    V::from_fn(4, |k| {
        if k < 3 {
            rgb[k] * m + (one - m) * bg[k]
        } else {
            a * m + (one - m) * bg[3]
        }
    })
}

/// `mx_mix_surfaceshader`: color and transparency lerped by the weight. An input without a
/// value (unconnected) is the GLSL default shader (zero color and transparency); with
/// neither input a shader value, and for displacement and volume shaders, there is no value.
fn mix_shader<'g, R: Real>(cx: &Cx<'_, 'g, R>) -> V<'g, R> {
    if *cx.ty != Type::SurfaceShader {
        return V::Null;
    }
    let parts = |v: &V<'_, R>| match v {
        V::Shader {
            color,
            transparency,
        } => Some((*color, *transparency)),
        _ => None,
    };
    let (fg, bg) = match (parts(cx.a(0)), parts(cx.a(1))) {
        (None, None) => return V::Null,
        (f, b) => (
            f.unwrap_or(([R::ZERO; 3], [R::ZERO; 3])),
            b.unwrap_or(([R::ZERO; 3], [R::ZERO; 3])),
        ),
    };
    let w = cx.a(2).x();
    V::Shader {
        color: core::array::from_fn(|k| mix(bg.0[k], fg.0[k], w)),
        transparency: core::array::from_fn(|k| mix(bg.1[k], fg.1[k], w)),
    }
}
