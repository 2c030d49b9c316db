//! The shader nodes, and the shader variants of `mix` and `convert`.
//!
//! A surface shader is the reference GLSL's closure struct: emitted color then
//! transparency, six float lanes; a material is its surface shader. An unconnected or
//! opaque shader has no value ([`Val::Null`]).

use super::{mix, Arg, Args, Lanes, Ops, Val};
use crate::ops::Op;
use crate::types::Type;

/// The six lanes of a shader argument; `None` for no value.
fn shader<'a, O: Ops>(a: &Arg<'a, O>) -> Option<&'a [O::F]> {
    match a {
        Arg::F(l) if l.len() == 6 => Some(l),
        _ => None,
    }
}

/// Evaluates `op` with the shader output type `ty`; `None` for an op without a shader
/// variant or arguments of the wrong kind.
pub fn eval<O: Ops>(o: &mut O, op: Op, ty: &Type, a: &Args<'_, O>) -> Option<Val<O>> {
    match op {
        Op::SurfaceUnlit => {
            // mx_surface_unlit.glsl:
            //   color = emission * emission_color * opacity
            //   transparency = mix(vec3(1.0), transmission * transmission_color, opacity)
            // The three lanes of the mix share x (1.0) and t (opacity): llvmpipe lowers such
            // a mix to the strict form x*(1 - t) + y*t (as observed for saturate's grey
            // lanes), which is (1 - opacity) + y*opacity here. (The reference bakes of a
            // material show its color only, so this form is inferred, not observed.)
            let (emission, transmission, opacity) = (a.x(0, 0)?, a.x(2, 0)?, a.x(4, 0)?);
            let mut out = Lanes::<O>::new();
            for i in 0..3 {
                let e = o.mul(emission, a.x(1, i)?);
                out.push(o.mul(e, opacity));
            }
            let one = o.c(1.0);
            let k = o.sub(one, opacity);
            for i in 0..3 {
                let y = o.mul(transmission, a.x(3, i)?);
                let yo = o.mul(y, opacity);
                out.push(o.add(k, yo));
            }
            Some(Val::F(out))
        }
        // The material is its (front) surface shader; an unconnected or opaque shader stays
        // without a value.
        Op::SurfaceMaterial => Some(match shader(a.args.first()?) {
            Some(l) => Val::F(Lanes::<O>::from_slice(l)),
            None => Val::Null,
        }),
        // `mx_mix_surfaceshader`: color and transparency lerped by the weight. An input
        // without a value is the GLSL default shader (zero color and transparency); with
        // neither input a shader value, and for displacement and volume shaders, there is
        // no value.
        Op::Mix => {
            if *ty != Type::SurfaceShader {
                return Some(Val::Null);
            }
            let (fg, bg) = (shader(a.args.first()?), shader(a.args.get(1)?));
            if fg.is_none() && bg.is_none() {
                return Some(Val::Null);
            }
            let w = a.x(2, 0)?;
            let zero = o.c(0.0);
            let mut out = Lanes::<O>::new();
            for k in 0..6 {
                let f = fg.map_or(zero, |l| l[k]);
                let b = bg.map_or(zero, |l| l[k]);
                out.push(mix(o, b, f, w));
            }
            Some(Val::F(out))
        }
        // The surfaceshader converts: `surface_unlit` with emission 1, transmission 0 and
        // transmission colour 1 of the colour (widened to three channels as the reference
        // converts: a scalar broadcasts, missing channels are 0), with alpha as opacity for
        // the four-channel inputs: `color = emission * c * opacity`, `transparency = mix(1,
        // transmission * transmission_color, opacity)` (llvmpipe's `mix(x, y, a) = x + a *
        // (y - x)`).
        Op::Convert if *ty == Type::SurfaceShader => {
            let src = a.args.first()?;
            let lanes = match src {
                Arg::F(l) => l.len(),
                _ => 1,
            };
            let zero = o.c(0.0);
            let c: [O::F; 3] = if lanes <= 1 {
                let x = a.scalar(o, 0)?;
                [x; 3]
            } else {
                core::array::from_fn(|k| src.lane(k).filter(|_| k < lanes).unwrap_or(zero))
            };
            let opacity = if lanes == 4 { src.lane(3)? } else { o.c(1.0) };
            let (emission, transmission, tcolor, one) = (o.c(1.0), o.c(0.0), o.c(1.0), o.c(1.0));
            let t = o.mul(transmission, tcolor);
            let mut out = Lanes::<O>::new();
            for x in c {
                let e = o.mul(emission, x);
                out.push(o.mul(e, opacity));
            }
            let d = o.sub(t, one);
            let m = o.mul(opacity, d);
            let tr = o.add(one, m);
            out.extend([tr; 3]);
            Some(Val::F(out))
        }
        Op::VolumeMaterial => Some(Val::Null),
        _ => None,
    }
}
