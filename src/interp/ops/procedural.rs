//! The procedural, noise, shape, geometric and application nodes.
//!
//! Ramps, splits and shapes follow the reference GLSL files and stdlib nodegraphs node by
//! node, in their operation order, with the arithmetic of the reference renderer (Mesa
//! llvmpipe, checked against the oracle): `mix(x, y, t)` is `x + t*(y - x)`; `min`, `max`
//! and `clamp` return the other operand when one is NaN (so `clamp(NaN, lo, hi)` is `lo`,
//! and `lo > hi` gives `hi`); the builtin `smoothstep` is `t*(t*(3 - 2t))` with
//! `t = clamp((x - e0)/(e1 - e0), 0, 1)` saturating NaN to 0; division and `mod` are IEEE
//! (`mod(x, y) = x - y*floor(x/y)`). Where the reference GLSL is undefined (a division by
//! zero, `sqrt` of a negative number, `atan(0, 0)`) the OSL safe-math value is used; the
//! cases are listed in docs/semantics.md. Noise comes from the runtime crate.

use mxjit_runtime::context::{GeomPropValue, MAX_GEOMCOLORS, MAX_TEXCOORDS};
use mxjit_runtime::{flake, nodes, Real};

use super::Cx;
use crate::interp::value::V;
use crate::ops::Op;
use crate::types::Type;

/// The ops this family implements.
pub(super) const OPS: &[Op] = &[
    // procedural
    Op::Constant,
    Op::RampLr,
    Op::RampTb,
    Op::Ramp4,
    Op::Ramp,
    Op::RampGradient,
    Op::SplitLr,
    Op::SplitTb,
    Op::RandomFloat,
    Op::RandomColor,
    // noise
    Op::Noise2d,
    Op::Noise3d,
    Op::Fractal2d,
    Op::Fractal3d,
    Op::CellNoise2d,
    Op::CellNoise3d,
    Op::WorleyNoise2d,
    Op::WorleyNoise3d,
    Op::UnifiedNoise2d,
    Op::UnifiedNoise3d,
    Op::Flake2d,
    Op::Flake3d,
    // shape
    Op::Checkerboard,
    Op::Line,
    Op::Circle,
    Op::Cloverleaf,
    Op::Hexagon,
    Op::Grid,
    Op::Crosshatch,
    Op::TiledCircles,
    Op::TiledCloverleafs,
    Op::TiledHexagons,
    // geometric (those the IR did not lower to shading-context reads) and application
    Op::Position,
    Op::Normal,
    Op::Tangent,
    Op::Bitangent,
    Op::Texcoord,
    Op::GeomColor,
    Op::GeomPropValue,
    Op::GeomPropValueUniform,
    Op::Frame,
    Op::Time,
];

/// Evaluates one of [`OPS`].
pub(super) fn eval<'g, R: Real>(op: Op, cx: &Cx<'_, 'g, R>) -> V<'g, R> {
    let a = Args(cx);
    match op {
        Op::Constant => a.v(0),
        Op::RampLr => {
            // mix(valuel, valuer, clamp(texcoord.x, 0, 1))
            let t = clamp(a.x(2, 0), R::ZERO, R::ONE);
            cx.map(|i| mix(a.x(0, i), a.x(1, i), t))
        }
        Op::RampTb => {
            // mix(valueb, valuet, clamp(texcoord.y, 0, 1))
            let t = clamp(a.x(2, 1), R::ZERO, R::ONE);
            cx.map(|i| mix(a.x(1, i), a.x(0, i), t))
        }
        Op::Ramp4 => {
            // NG_ramp4_*: clamp(texcoord) → s, t; mix(bl..br, tl..tr by s) by t.
            let s = clamp(a.x(4, 0), R::ZERO, R::ONE);
            let t = clamp(a.x(4, 1), R::ZERO, R::ONE);
            cx.map(|i| {
                let top = mix(a.x(0, i), a.x(1, i), s);
                let bot = mix(a.x(2, i), a.x(3, i), s);
                mix(bot, top, t)
            })
        }
        // Arguments 4 and 5 are the screen derivatives of `texcoord` (ir/build/derive.rs).
        Op::SplitLr => {
            let s = aastep(a.x(2, 0), a.x(3, 0), a.x(4, 0), a.x(5, 0));
            cx.map(|i| mix(a.x(0, i), a.x(1, i), s))
        }
        Op::SplitTb => {
            let s = aastep(a.x(2, 0), a.x(3, 1), a.x(4, 1), a.x(5, 1));
            cx.map(|i| mix(a.x(1, i), a.x(0, i), s))
        }
        Op::RampGradient => V::f(&ramp_gradient(
            a.x(0, 0),
            a.x(1, 0),
            a.x(2, 0),
            a.c4(3),
            a.c4(4),
            a.int(5),
            a.c4(6),
            a.int(7),
            a.int(8),
        )),
        Op::Ramp => V::f(&ramp(&a)),
        Op::RandomFloat => V::scalar(match a.v(0) {
            V::I(i) => nodes::randomfloat_integer(i, a.x(1, 0), a.x(2, 0), a.int(3)),
            v => nodes::randomfloat_float(v.x(), a.x(1, 0), a.x(2, 0), a.int(3)),
        }),
        Op::RandomColor => {
            let p = [1, 2, 3, 4, 5, 6].map(|i| a.x(i, 0));
            let seed = a.int(7);
            V::f(&match a.v(0) {
                V::I(i) => nodes::randomcolor_integer(i, p[0], p[1], p[2], p[3], p[4], p[5], seed),
                v => nodes::randomcolor_float(v.x(), p[0], p[1], p[2], p[3], p[4], p[5], seed),
            })
        }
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
        Op::Checkerboard => V::f(&checkerboard(&a)),
        Op::Line => V::scalar(line(a.v2(0), a.v2(1), a.x(2, 0), a.v2(3), a.v2(4))),
        Op::Circle => V::scalar(circle(a.v2(0), a.v2(1), a.x(2, 0))),
        Op::Cloverleaf => V::scalar(cloverleaf(a.v2(0), a.v2(1), a.x(2, 0))),
        Op::Hexagon => V::scalar(hexagon(a.v2(0), a.v2(1), a.x(2, 0))),
        Op::Grid => gray(grid(&a)),
        Op::Crosshatch => gray(crosshatch(&a)),
        Op::TiledCircles => gray(tiled(&a, &TILED_CIRCLES, |p, r| circle(p, [R::ZERO; 2], r))),
        Op::TiledCloverleafs => gray(tiled(&a, &TILED_CLOVERLEAFS, |p, r| {
            cloverleaf(p, [R::ZERO; 2], r)
        })),
        Op::TiledHexagons => gray(tiled(&a, &TILED_CIRCLES, |p, r| {
            hexagon(p, [R::ZERO; 2], r)
        })),
        Op::Position => {
            let c = cx.ctx;
            vec3(pick(a.str(0), &c.position_object, &c.position_world))
        }
        Op::Normal => {
            let c = cx.ctx;
            vec3(pick(a.str(0), &c.normal_object, &c.normal_world))
        }
        Op::Tangent => {
            let c = cx.ctx;
            vec3(pick(a.str(0), &c.tangent_object, &c.tangent_world))
        }
        Op::Bitangent => {
            let c = cx.ctx;
            vec3(pick(a.str(0), &c.bitangent_object, &c.bitangent_world))
        }
        Op::Texcoord => {
            let t = usize::try_from(a.int(0))
                .ok()
                .filter(|&i| i < MAX_TEXCOORDS)
                .map_or([0.0; 3], |i| cx.ctx.texcoord[i]);
            V::from_fn(cx.n().min(3), |k| R::lit(t[k] as f64))
        }
        Op::GeomColor => {
            let c = usize::try_from(a.int(0))
                .ok()
                .filter(|&i| i < MAX_GEOMCOLORS)
                .map_or([0.0; 4], |i| cx.ctx.geomcolor[i]);
            V::from_fn(cx.n().min(4), |k| R::lit(c[k] as f64))
        }
        Op::GeomPropValue | Op::GeomPropValueUniform => {
            geomprop(cx.ty, cx.ctx.geomprop(a.str(0))).unwrap_or_else(|| a.v(1))
        }
        Op::Frame => V::scalar(R::lit(cx.ctx.frame as f64)),
        Op::Time => V::scalar(R::lit(cx.ctx.time as f64)),
        _ => V::Null,
    }
}

/// Argument access that never panics: a missing argument is `V::Null` (lanes 0).
struct Args<'c, 'a, 'g, R: Real>(&'c Cx<'a, 'g, R>);

impl<'g, R: Real> Args<'_, '_, 'g, R> {
    fn v(&self, i: usize) -> V<'g, R> {
        self.0.args.get(i).copied().unwrap_or(V::Null)
    }
    /// Lane `k` of argument `i` (a one-lane argument broadcasts).
    fn x(&self, i: usize, k: usize) -> R {
        self.v(i).lane(k)
    }
    fn int(&self, i: usize) -> i32 {
        self.v(i).int()
    }
    fn str(&self, i: usize) -> &'g str {
        self.v(i).str()
    }
    fn v2(&self, i: usize) -> [R; 2] {
        [0, 1].map(|k| self.x(i, k))
    }
    fn v3(&self, i: usize) -> [R; 3] {
        [0, 1, 2].map(|k| self.x(i, k))
    }
    fn c4(&self, i: usize) -> [R; 4] {
        [0, 1, 2, 3].map(|k| self.x(i, k))
    }
}

// --- the reference renderer's arithmetic -------------------------------------------------

// min/max/clamp as llvmpipe computes them (the non-NaN operand), shared with every family.
use mxjit_runtime::real::{glsl_clamp as clamp, glsl_max as max, glsl_min as min};

use super::mix;

/// Saturation to [0, 1] with NaN → 0 (the builtin `smoothstep`'s clamp).
fn saturate<R: Real>(t: R) -> R {
    if t > R::ZERO {
        if t < R::ONE {
            t
        } else {
            R::ONE
        }
    } else {
        R::ZERO
    }
}

/// The GLSL builtin `smoothstep(e0, e1, x)`; `e0 == e1` is the hard step
/// `x > e0 ? 1 : 0`, which is what IEEE division gives the reference there.
fn smoothstep<R: Real>(e0: R, e1: R, x: R) -> R {
    let d = e1 - e0;
    let n = x - e0;
    let t = if d == R::ZERO {
        if n > R::ZERO {
            R::ONE
        } else {
            R::ZERO
        }
    } else {
        saturate(n / d)
    };
    t * (t * (R::lit(3.0) - R::TWO * t))
}

/// `mx_smoothstep_float`: 1 at or above `high`, 0 at or below `low`, else the builtin.
fn mx_smoothstep<R: Real>(x: R, low: R, high: R) -> R {
    if x >= high {
        R::ONE
    } else if x <= low {
        R::ZERO
    } else {
        smoothstep(low, high, x)
    }
}

/// `mx_aastep(center, value)` with the screen derivatives `dx`, `dy` of `value` (from the
/// context's footprint through the texcoord subgraph): `smoothstep(c - w, c + w, v)` with
/// `w = length(dx, dy) * 0.70710678`. Without a footprint it is the hard step `v > c`.
/// A non-finite `value` gives 0: the reference's screen-space derivative of a non-finite
/// value is NaN, and so is its `smoothstep`, which saturates to 0.
fn aastep<R: Real>(center: R, value: R, dx: R, dy: R) -> R {
    if !value.is_finite() {
        return R::ZERO;
    }
    let w = (dx * dx + dy * dy).sqrt() * R::lit(core::f64::consts::FRAC_1_SQRT_2);
    smoothstep(center - w, center + w, value)
}

/// Division with the OSL rule `a / 0 = 0` (GLSL leaves it undefined).
fn div<R: Real>(a: R, b: R) -> R {
    if b == R::ZERO {
        R::ZERO
    } else {
        a / b
    }
}

/// GLSL `mod(x, y) = x - y*floor(x/y)`; `y = 0` gives `x` (OSL).
fn fmod<R: Real>(x: R, y: R) -> R {
    if y == R::ZERO {
        x
    } else {
        x - y * (x / y).floor()
    }
}

/// `sqrt` with the OSL rule `sqrt(x < 0) = 0`.
fn sqrt<R: Real>(x: R) -> R {
    if x < R::ZERO {
        R::ZERO
    } else {
        x.sqrt()
    }
}

/// GLSL `atan(y, x)` with `atan(0, 0) = 0`.
fn atan2<R: Real>(y: R, x: R) -> R {
    if y == R::ZERO && x == R::ZERO {
        R::ZERO
    } else {
        y.atan2(x)
    }
}

fn dot2<R: Real>(a: [R; 2], b: [R; 2]) -> R {
    a[0] * b[0] + a[1] * b[1]
}

fn sub2<R: Real>(a: [R; 2], b: [R; 2]) -> [R; 2] {
    [a[0] - b[0], a[1] - b[1]]
}

fn length2<R: Real>(a: [R; 2]) -> R {
    dot2(a, a).sqrt()
}

/// `ifgreater(value1, value2, 0, 1)`: 0 when `value1 > value2`, else 1.
fn le01<R: Real>(v1: R, v2: R) -> R {
    if v1 > v2 {
        R::ZERO
    } else {
        R::ONE
    }
}

fn gray<'g, R: Real>(x: R) -> V<'g, R> {
    V::f(&[x, x, x])
}

fn vec3<'g, R: Real>(a: &[f32; 3]) -> V<'g, R> {
    V::f(&a.map(|x| R::lit(x as f64)))
}

/// The object- or world-space vector by the `space` string: `world` is world space,
/// anything else object space (as the reference's geometric nodes).
fn pick<'a>(space: &str, object: &'a [f32; 3], world: &'a [f32; 3]) -> &'a [f32; 3] {
    if space == "world" {
        world
    } else {
        object
    }
}

/// A named geometric property as a value of type `ty`, when it has that type.
fn geomprop<'g, R: Real>(ty: &Type, p: Option<&GeomPropValue>) -> Option<V<'g, R>> {
    match (ty, p?) {
        (Type::Integer, GeomPropValue::Integer(i)) => Some(V::I(*i)),
        (Type::Boolean, GeomPropValue::Boolean(b)) => Some(V::B(*b)),
        (_, GeomPropValue::Floats(l)) if ty.lanes() == Some(l.len()) && l.len() <= 4 => {
            Some(V::from_fn(l.len(), |k| R::lit(l[k] as f64)))
        }
        // String properties cannot outlive the shading context; the default is used.
        _ => None,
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

// --- ramp ----------------------------------------------------------------------------------

/// `NG_ramp_gradient`: one control interval of a `ramp`.
#[allow(clippy::too_many_arguments)]
fn ramp_gradient<R: Real>(
    x: R,
    interval1: R,
    interval2: R,
    color1: [R; 4],
    color2: [R; 4],
    interpolation: i32,
    prev: [R; 4],
    interval_num: i32,
    num_intervals: i32,
) -> [R; 4] {
    // ifgreatereq(interval_num, num_intervals, prev_color, ifgreater3)
    if interval_num >= num_intervals {
        return prev;
    }
    // ifgreater3: x > interval1 ? interpolation_selector2 : prev_color
    let above = x > interval1;
    if !above {
        return prev;
    }
    // interpolation_selector2: switch(interpolation; mix3, mix3, step_ifgreater) (0 beyond)
    if interpolation <= 1 {
        // interpolation_selector: switch(interpolation; linear_remap, smoothstep)
        let s = if interpolation < 1 {
            let c = clamp(x, interval1, interval2);
            // remap(c, interval1, interval2, 0, 1)
            R::ZERO + div((c - interval1) * (R::ONE - R::ZERO), interval2 - interval1)
        } else {
            mx_smoothstep(x, interval1, interval2)
        };
        [0, 1, 2, 3].map(|i| mix(color1[i], color2[i], s))
    } else if interpolation == 2 {
        // step_ifgreater: interval2 > x ? color1 : color2
        if interval2 > x {
            color1
        } else {
            color2
        }
    } else {
        [R::ZERO; 4]
    }
}

/// `NG_ramp`: the ramp coordinate chosen by `type`, then nine chained gradients.
#[allow(clippy::approx_constant)] // 6.28319 is the reference graph's constant, not 2π.
fn ramp<R: Real>(a: &Args<'_, '_, '_, R>) -> [R; 4] {
    let tc = a.v2(0);
    let (ty, interpolation, num_intervals) = (a.int(1), a.int(2), a.int(3));
    let interval = |k: usize| a.x(4 + 2 * (k - 1), 0);
    let color = |k: usize| a.c4(5 + 2 * (k - 1));
    let sh = [tc[0] - R::HALF, tc[1] - R::HALF];
    // ramp_type_selector: switch(type; texcoord.x, radial, circular, box) (0 beyond)
    let x = match ty {
        i32::MIN..=0 => tc[0],
        1 => atan2(sh[0], sh[1]) / R::lit(6.28319) + R::HALF,
        2 => {
            let k = R::lit(1.414);
            length2([sh[0] * k, sh[1] * k])
        }
        3 => {
            let ab = [sh[0].abs(), sh[1].abs()];
            let m = [ab[0] * R::TWO, ab[1] * R::TWO];
            if ab[0] > ab[1] {
                m[0]
            } else {
                m[1]
            }
        }
        _ => R::ZERO,
    };
    let mut prev = color(1);
    for k in 1..=9 {
        prev = ramp_gradient(
            x,
            interval(k),
            interval(k + 1),
            color(k),
            color(k + 1),
            interpolation,
            prev,
            k as i32,
            num_intervals,
        );
    }
    prev
}

// --- shapes --------------------------------------------------------------------------------

/// `texcoord * uvtiling - uvoffset` (arguments 0..2 of the tiled patterns).
fn tiled_coord<R: Real>(
    a: &Args<'_, '_, '_, R>,
    tc: usize,
    tiling: usize,
    offset: usize,
) -> [R; 2] {
    let (t, s, o) = (a.v2(tc), a.v2(tiling), a.v2(offset));
    [t[0] * s[0] - o[0], t[1] * s[1] - o[1]]
}

/// `NG_checkerboard_color3`.
fn checkerboard<R: Real>(a: &Args<'_, '_, '_, R>) -> [R; 3] {
    let s = tiled_coord(a, 4, 2, 3);
    let f = [s[0].floor(), s[1].floor()];
    let d = dot2(f, [R::ONE, R::ONE]);
    let m = fmod(d, R::TWO);
    let (c1, c2) = (a.v3(0), a.v3(1));
    [0, 1, 2].map(|i| mix(c2[i], c1[i], m))
}

/// `NG_line_float`: 1 within `radius` of the segment `point1`–`point2` (relative to
/// `center`), else 0.
fn line<R: Real>(tc: [R; 2], center: [R; 2], radius: R, p1: [R; 2], p2: [R; 2]) -> R {
    let delta = sub2(tc, center);
    let pa = sub2(delta, p1);
    let ba = sub2(p2, p1);
    let h = clamp(div(dot2(pa, ba), dot2(ba, ba)), R::ZERO, R::ONE);
    let d = length2(sub2(pa, [ba[0] * h, ba[1] * h]));
    le01(d, radius)
}

/// `NG_circle_float`.
fn circle<R: Real>(tc: [R; 2], center: [R; 2], radius: R) -> R {
    let delta = sub2(tc, center);
    le01(dot2(delta, delta), radius * radius)
}

/// `NG_cloverleaf_float`: four circles of `radius` around the doubled coordinates.
fn cloverleaf<R: Real>(tc: [R; 2], center: [R; 2], radius: R) -> R {
    let sd = [tc[0] + tc[0], tc[1] + tc[1]];
    let cd = [center[0] + center[0], center[1] + center[1]];
    let sa = [sd[0] + radius, sd[1] + radius];
    let ss = [sd[0] - radius, sd[1] - radius];
    let c1 = circle([sa[0], sd[1]], cd, radius);
    let c2 = circle([ss[0], sd[1]], cd, radius);
    let c3 = circle([sd[0], ss[1]], cd, radius);
    let c4 = circle([sd[0], sa[1]], cd, radius);
    max(max(c1, c2), max(c3, c4))
}

/// `NG_hexagon_float` (Inigo Quilez's hexagon distance, as the graph composes it).
fn hexagon<R: Real>(tc: [R; 2], center: [R; 2], radius: R) -> R {
    let k = [R::lit(-0.866025), R::lit(0.5), R::lit(0.57735)];
    let mk = k.map(|x| x * R::lit(-1.0));
    let delta = sub2(tc, center);
    let p = [delta[1].abs(), delta[0].abs()];
    let kz_r = k[2] * radius;
    let minus_kz_r = mk[2] * radius;
    let mkx_ky = [mk[0], k[1]];
    let kxy = [k[0], k[1]];
    let m1 = min(dot2(kxy, p), R::ZERO);
    let p1 = sub2(p, [kxy[0] * m1 * R::TWO, kxy[1] * m1 * R::TWO]);
    let m2 = min(dot2(mkx_ky, p1), R::ZERO);
    let p2 = sub2(p1, [mkx_ky[0] * m2 * R::TWO, mkx_ky[1] * m2 * R::TWO]);
    let c = clamp(p2[0], minus_kz_r, kz_r);
    let p3 = sub2(p2, [c, radius]);
    let d = sqrt(dot2(p3, [R::ONE, R::ONE]));
    le01(d, R::ZERO)
}

/// The shared start of `grid` and `crosshatch`: `(subX_1, subY_1)`, the cell
/// coordinates mapped to [-1, 1], with the staggered row shift.
fn line_cell<R: Real>(a: &Args<'_, '_, '_, R>) -> [R; 2] {
    let tb = tiled_coord(a, 0, 1, 2);
    let mod_y = fmod(tb[1], R::ONE);
    let mod_y_row = fmod(tb[1], R::TWO);
    let mody_2 = mod_y * R::TWO;
    let shift = if mod_y_row > R::ONE { R::HALF } else { R::ZERO };
    let shift_x = tb[0] + shift;
    let x = if a.v(4).bool() { shift_x } else { tb[0] };
    let modx_2 = fmod(x, R::ONE) * R::TWO;
    [modx_2 - R::ONE, mody_2 - R::ONE]
}

/// `NG_grid_color3` (the gray level).
fn grid<R: Real>(a: &Args<'_, '_, '_, R>) -> R {
    let size = R::ONE - a.x(3, 0);
    let s = line_cell(a);
    let xd = le01(s[0].abs(), size);
    let yd = le01(s[1].abs(), size);
    R::ONE - min(xd, yd)
}

/// `NG_crosshatch_color3` (the gray level).
fn crosshatch<R: Real>(a: &Args<'_, '_, '_, R>) -> R {
    let s = line_cell(a);
    let t = a.x(3, 0);
    let (one, zero) = (R::ONE, R::ZERO);
    let l1 = line(s, [zero; 2], t, [one, one], [-one, -one]);
    let l2 = line(s, [zero; 2], t, [-one, one], [one, -one]);
    let c = max(l1, l2);
    max(c, c)
}

/// The constants of a tiled pattern: the staggered row period, the row-shift
/// threshold and the row height.
struct Tiling {
    period: f64,
    threshold: f64,
    row: f64,
}

const TILED_CIRCLES: Tiling = Tiling {
    period: 1.73205,
    threshold: 0.866025,
    row: 0.866025,
};

const TILED_CLOVERLEAFS: Tiling = Tiling {
    period: 1.0,
    threshold: 0.5,
    row: 0.5,
};

/// `NG_tiledcircles_color3`, `NG_tiledcloverleafs_color3` and `NG_tiledhexagons_color3`
/// (the gray level), with `shape(texcoord, radius)` centred at the origin.
fn tiled<R: Real>(a: &Args<'_, '_, '_, R>, k: &Tiling, shape: impl Fn([R; 2], R) -> R) -> R {
    let tb = tiled_coord(a, 0, 1, 2);
    let size = a.x(3, 0);
    if a.v(4).bool() {
        let (period, threshold, row) = (R::lit(k.period), R::lit(k.threshold), R::lit(k.row));
        let stagg_y = fmod(tb[1], period);
        let delta_x = if stagg_y > threshold {
            R::HALF
        } else {
            R::ZERO
        };
        let mod_x = fmod(tb[0] + delta_x, R::ONE);
        let mod_y = fmod(tb[1], row);
        let half = size / R::TWO;
        let s1 = shape([mod_x, mod_y], half);
        let s2 = shape([R::ONE - mod_x, mod_y], half);
        let s3 = shape([mod_x - R::HALF, row - mod_y], half);
        max(max(s1, s2), s3)
    } else {
        let m = [fmod(tb[0], R::ONE), fmod(tb[1], R::ONE)];
        let recenter = [m[0] * R::TWO - R::ONE, m[1] * R::TWO - R::ONE];
        shape(recenter, size)
    }
}

#[cfg(test)]
mod tests {
    use mxjit_runtime::ShadingContext;

    use super::*;

    fn run(op: Op, args: &[V<'static, f32>], ty: &Type, ctx: &ShadingContext) -> V<'static, f32> {
        let tys: Vec<&Type> = args.iter().map(|_| &Type::Float).collect();
        let cx = Cx {
            args,
            tys: &tys,
            ty,
            output: 0,
            ctx,
            tex: None,
        };
        eval(op, &cx)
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
        for &op in OPS {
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
