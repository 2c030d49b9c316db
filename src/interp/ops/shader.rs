//! The shader nodes.
//!
//! A surface shader is the reference GLSL's closure struct (`V::Shader`: emitted color and
//! transparency); a material is its surface shader. (`mix` of shaders is the compositing
//! family's `Op::Mix`.)

use mxjit_runtime::Real;

use super::Cx;
use crate::interp::value::V;
use crate::ops::Op;

/// The ops this family implements.
pub(super) const OPS: &[Op] = &[Op::SurfaceUnlit, Op::SurfaceMaterial, Op::VolumeMaterial];

/// Evaluates one of [`OPS`].
pub(super) fn eval<'g, R: Real>(op: Op, cx: &Cx<'_, 'g, R>) -> V<'g, R> {
    let arg = |i: usize| cx.args.get(i).copied().unwrap_or(V::Null);
    match op {
        Op::SurfaceUnlit => {
            // mx_surface_unlit.glsl:
            //   color = emission * emission_color * opacity
            //   transparency = mix(vec3(1.0), transmission * transmission_color, opacity)
            // The three lanes of the mix share x (1.0) and t (opacity): llvmpipe lowers such a
            // mix to the strict form x*(1 - t) + y*t (as observed for saturate's grey lanes),
            // which is (1 - opacity) + y*opacity here. (The reference bakes of a material show
            // its color only, so this form is inferred, not observed.)
            let (emission, ec) = (arg(0).x(), arg(1));
            let (transmission, tc) = (arg(2).x(), arg(3));
            let opacity = arg(4).x();
            V::Shader {
                color: [0, 1, 2].map(|i| emission * ec.lane(i) * opacity),
                transparency: [0, 1, 2].map(|i| {
                    let y = transmission * tc.lane(i);
                    (R::ONE - opacity) + y * opacity
                }),
            }
        }
        // The material is its (front) surface shader; an unconnected or opaque shader
        // (V::Null) stays Null.
        Op::SurfaceMaterial => match arg(0) {
            v @ V::Shader { .. } => v,
            _ => V::Null,
        },
        _ => V::Null,
    }
}
