//! The compositing nodes in the interpreter: [`crate::sem::compositing`] evaluated on `R`
//! lanes, and the surface shader mix (its color and transparency lanes mixed).

use mxjit_runtime::Real;

use super::Cx;
use crate::interp::value::V;
use crate::ops::Op;
use crate::sem::{mix, Scalar};
use crate::types::Type;

/// The ops this family implements.
pub(super) const OPS: &[Op] = crate::sem::compositing::OPS;

/// Evaluates one of [`OPS`]: the float-based ones as [`crate::sem::compositing`] writes
/// them, the surface shader mix here.
pub(super) fn eval<'g, R: Real>(op: Op, cx: &Cx<'_, 'g, R>) -> V<'g, R> {
    if op == Op::Mix && cx.ty.is_shader() {
        return mix_shader(cx);
    }
    super::sem_eval(cx, |o, n, args| {
        crate::sem::compositing::eval(o, op, n, args).map(crate::sem::Val::F)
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
    let o = &mut Scalar::<R>::default();
    V::Shader {
        color: core::array::from_fn(|k| mix(o, bg.0[k], fg.0[k], w)),
        transparency: core::array::from_fn(|k| mix(o, bg.1[k], fg.1[k], w)),
    }
}
