//! The noise and flake nodes in the interpreter: the runtime crate's functions, which the
//! JIT calls through their `abi.rs` entries (one source of semantics). The ramps, splits,
//! shapes and random nodes are [`crate::sem::procedural`]'s.

use mxjit_runtime::{flake, nodes, Real};

use super::Cx;
use crate::interp::value::V;
use crate::ops::Op;

/// Evaluates one of the registry's `Runtime` ops.
pub(super) fn eval<'g, R: Real>(op: Op, cx: &Cx<'_, 'g, R>) -> V<'g, R> {
    let a = Args(cx);
    match op {
        Op::Noise2d => {
            let (amp, pivot, p) = (|i| a.x(0, i), a.x(1, 0), a.v2(2));
            match cx.n() {
                1 => V::scalar(nodes::noise2d_float(amp(0), pivot, p)),
                2 => V::f(&nodes::noise2d_vector2([0, 1].map(amp), pivot, p)),
                3 => V::f(&nodes::noise2d_vector3([0, 1, 2].map(amp), pivot, p)),
                _ => V::f(&nodes::noise2d_vector4([0, 1, 2, 3].map(amp), pivot, p)),
            }
        }
        Op::Noise3d => {
            let (amp, pivot, p) = (|i| a.x(0, i), a.x(1, 0), a.v3(2));
            match cx.n() {
                1 => V::scalar(nodes::noise3d_float(amp(0), pivot, p)),
                2 => V::f(&nodes::noise3d_vector2([0, 1].map(amp), pivot, p)),
                3 => V::f(&nodes::noise3d_vector3([0, 1, 2].map(amp), pivot, p)),
                _ => V::f(&nodes::noise3d_vector4([0, 1, 2, 3].map(amp), pivot, p)),
            }
        }
        Op::Fractal2d => {
            let amp = |i| a.x(0, i);
            let (o, l, d, p) = (a.int(1), a.x(2, 0), a.x(3, 0), a.v2(4));
            match cx.n() {
                1 => V::scalar(nodes::fractal2d_float(amp(0), o, l, d, p)),
                2 => V::f(&nodes::fractal2d_vector2([0, 1].map(amp), o, l, d, p)),
                3 => V::f(&nodes::fractal2d_vector3([0, 1, 2].map(amp), o, l, d, p)),
                _ => V::f(&nodes::fractal2d_vector4([0, 1, 2, 3].map(amp), o, l, d, p)),
            }
        }
        Op::Fractal3d => {
            let amp = |i| a.x(0, i);
            let (o, l, d, p) = (a.int(1), a.x(2, 0), a.x(3, 0), a.v3(4));
            match cx.n() {
                1 => V::scalar(nodes::fractal3d_float(amp(0), o, l, d, p)),
                2 => V::f(&nodes::fractal3d_vector2([0, 1].map(amp), o, l, d, p)),
                3 => V::f(&nodes::fractal3d_vector3([0, 1, 2].map(amp), o, l, d, p)),
                _ => V::f(&nodes::fractal3d_vector4([0, 1, 2, 3].map(amp), o, l, d, p)),
            }
        }
        Op::CellNoise2d => V::scalar(nodes::cellnoise2d_float(a.v2(0))),
        Op::CellNoise3d => V::scalar(nodes::cellnoise3d_float(a.v3(0))),
        Op::WorleyNoise2d => {
            let (p, jitter, style) = (a.v2(0), a.x(1, 0), a.int(2));
            match cx.n() {
                1 => V::scalar(nodes::worleynoise2d_float(p, jitter, style)),
                2 => V::f(&nodes::worleynoise2d_vector2(p, jitter, style)),
                _ => V::f(&nodes::worleynoise2d_vector3(p, jitter, style)),
            }
        }
        Op::WorleyNoise3d => {
            let (p, jitter, style) = (a.v3(0), a.x(1, 0), a.int(2));
            match cx.n() {
                1 => V::scalar(nodes::worleynoise3d_float(p, jitter, style)),
                2 => V::f(&nodes::worleynoise3d_vector2(p, jitter, style)),
                _ => V::f(&nodes::worleynoise3d_vector3(p, jitter, style)),
            }
        }
        Op::UnifiedNoise2d => {
            let params = nodes::UnifiedNoiseParams {
                freq: a.v2(1),
                offset: a.v2(2),
                ..unified_params(&a)
            };
            V::scalar(nodes::unifiednoise2d(a.v2(0), &params))
        }
        Op::UnifiedNoise3d => {
            let params = nodes::UnifiedNoiseParams {
                freq: a.v3(1),
                offset: a.v3(2),
                ..unified_params(&a)
            };
            V::scalar(nodes::unifiednoise3d(a.v3(0), &params))
        }
        Op::Flake2d | Op::Flake3d => {
            let (size, rough, cover) = (a.x(0, 0), a.x(1, 0), a.x(2, 0));
            let (n, t, b) = (a.v3(4), a.v3(5), a.v3(6));
            let f = if op == Op::Flake2d {
                flake::flake2d(size, rough, cover, a.v2(3), n, t, b)
            } else {
                flake::flake3d(size, rough, cover, a.v3(3), n, t, b)
            };
            match cx.output {
                0 => V::I(f.id),
                1 => V::scalar(f.rand),
                2 => V::scalar(f.presence),
                _ => V::f(&f.flakenormal),
            }
        }
        _ => V::Null,
    }
}

/// Argument access that never panics: a missing argument is `V::Null` (lanes 0).
struct Args<'c, 'a, 'g, R: Real>(&'c Cx<'a, 'g, R>);

impl<'g, R: Real> Args<'_, '_, 'g, R> {
    fn v(&self, i: usize) -> V<'g, R> {
        self.0.args.get(i).map_or(V::Null, |v| **v)
    }
    /// Lane `k` of argument `i` (a one-lane argument broadcasts; a missing one is 0, as
    /// `V::Null`'s lanes are).
    fn x(&self, i: usize, k: usize) -> R {
        self.0.args.get(i).map_or(R::ZERO, |v| v.lane(k))
    }
    fn int(&self, i: usize) -> i32 {
        self.0.args.get(i).map_or(0, |v| v.int())
    }
    fn v2(&self, i: usize) -> [R; 2] {
        [0, 1].map(|k| self.x(i, k))
    }
    fn v3(&self, i: usize) -> [R; 3] {
        [0, 1, 2].map(|k| self.x(i, k))
    }
}

fn unified_params<R: Real, const D: usize>(
    a: &Args<'_, '_, '_, R>,
) -> nodes::UnifiedNoiseParams<R, D> {
    nodes::UnifiedNoiseParams {
        freq: [R::ONE; D],
        offset: [R::ZERO; D],
        jitter: a.x(3, 0),
        outmin: a.x(4, 0),
        outmax: a.x(5, 0),
        clampoutput: a.v(6).bool(),
        octaves: a.int(7),
        lacunarity: a.x(8, 0),
        diminish: a.x(9, 0),
        noise_type: a.int(10),
        style: a.int(11),
    }
}

#[cfg(test)]
mod tests {
    use mxjit_runtime::ShadingContext;

    use super::*;
    use crate::types::Type;

    /// Through the dispatcher ([`super::super::eval`]): the ops the tests name are
    /// `sem`'s.
    fn run(op: Op, args: &[V<'static, f32>], ty: &Type, ctx: &ShadingContext) -> V<'static, f32> {
        let args: Vec<&V<'static, f32>> = args.iter().collect();
        let cx = Cx {
            args: &args,
            ty,
            output: 0,
            ctx,
            tex: None,
        };
        super::super::eval(op, &cx)
    }

    #[test]
    fn ramp_uses_all_ten_control_points() {
        // texcoord, type, interpolation (step), num_intervals, then (interval, color) x 10.
        let mut args = vec![V::f(&[0.85, 0.5]), V::I(0), V::I(2), V::I(10)];
        for k in 1..=10 {
            args.push(V::scalar((k - 1) as f32 / 9.0));
            args.push(V::f(&[if k % 2 == 0 { 1.0 } else { 0.0 }; 4]));
        }
        let ctx = ShadingContext::default();
        assert_eq!(run(Op::Ramp, &args, &Type::Color4, &ctx), V::f(&[1.0; 4]));
        args[0] = V::f(&[0.95, 0.5]);
        assert_eq!(run(Op::Ramp, &args, &Type::Color4, &ctx), V::f(&[0.0; 4]));
    }

    #[test]
    fn geometric_space_by_string() {
        let ctx = ShadingContext {
            position_object: [1.0, 2.0, 3.0],
            position_world: [4.0, 5.0, 6.0],
            normal_world: [0.0, 1.0, 0.0],
            tangent_world: [0.0, 0.0, 1.0],
            bitangent_world: [1.0, 0.0, 0.0],
            ..Default::default()
        };
        let w = [V::S("world"), V::I(0)];
        let o = [V::S("object"), V::I(5)];
        let v3 = &Type::Vector3;
        assert_eq!(run(Op::Position, &w, v3, &ctx), V::f(&[4.0, 5.0, 6.0]));
        assert_eq!(run(Op::Position, &o, v3, &ctx), V::f(&[1.0, 2.0, 3.0]));
        assert_eq!(run(Op::Normal, &w, v3, &ctx), V::f(&[0.0, 1.0, 0.0]));
        assert_eq!(run(Op::Normal, &o, v3, &ctx), V::f(&[0.0, 0.0, 1.0]));
        assert_eq!(run(Op::Tangent, &w, v3, &ctx), V::f(&[0.0, 0.0, 1.0]));
        assert_eq!(run(Op::Bitangent, &w, v3, &ctx), V::f(&[1.0, 0.0, 0.0]));
        assert_eq!(run(Op::Bitangent, &o, v3, &ctx), V::f(&[0.0, 1.0, 0.0]));
    }

    #[test]
    fn frame_time_texcoord_ops() {
        let mut ctx = ShadingContext {
            frame: 3.0,
            time: 0.5,
            ..Default::default()
        };
        ctx.texcoord[2] = [0.25, 0.5, 0.75];
        let f = &Type::Float;
        assert_eq!(run(Op::Frame, &[], f, &ctx), V::scalar(3.0));
        assert_eq!(run(Op::Time, &[V::scalar(24.0)], f, &ctx), V::scalar(0.5));
        let t = [V::I(2)];
        assert_eq!(
            run(Op::Texcoord, &t, &Type::Vector2, &ctx),
            V::f(&[0.25, 0.5])
        );
        assert_eq!(
            run(Op::Texcoord, &t, &Type::Vector3, &ctx),
            V::f(&[0.25, 0.5, 0.75])
        );
        let bad = [V::I(i32::MIN)];
        assert_eq!(
            run(Op::Texcoord, &bad, &Type::Vector3, &ctx),
            V::f(&[0.0; 3])
        );
    }

    /// Every op with missing, null or non-finite arguments of every output type: no panic.
    #[test]
    fn no_panic_on_any_arguments() {
        let ctx = ShadingContext::default();
        let tys = [
            Type::Float,
            Type::Vector2,
            Type::Vector3,
            Type::Color4,
            Type::Integer,
            Type::Boolean,
            Type::String,
            Type::Matrix44,
        ];
        let fills = [
            V::Null,
            V::scalar(f32::NAN),
            V::f(&[f32::INFINITY; 4]),
            V::f(&[-1e38; 16]),
            V::I(i32::MIN),
            V::B(true),
            V::S("world"),
        ];
        for &op in Op::ALL {
            for ty in &tys {
                for n in [0, 1, 5, 16, 30] {
                    for fill in fills {
                        let args = vec![fill; n];
                        let _ = run(op, &args, ty, &ctx);
                    }
                }
            }
        }
    }
}
