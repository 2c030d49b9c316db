//! Node-level functions: the stdlib noise nodes (`mx_noise2d_*.glsl`,
//! `mx_fractal*_*.glsl`, `mx_worleynoise*_*.glsl`, `mx_cellnoise*`), and the
//! node graphs `NG_unifiednoise2d/3d` collapsed into one function each with the same
//! semantics.
//!
//! Amplitudes are per channel (the `FA` nodedef variants broadcast a float
//! amplitude first). `value * amplitude + pivot` is a multiply followed by an
//! add (never fused).

use crate::noise::{
    cell_float2, cell_float3, fbm2, fbm2_vec2, fbm2_vec3, fbm2_vec4, perlin2, perlin2_vec3,
    worley2, WORLEY_EUCLIDEAN,
};
use crate::noise::{
    fbm3_vec2_with, fbm3_vec3_with, fbm3_vec4_with, fbm3_with, offset, Leaves, Scalar,
};
use crate::real::{glsl_clamp, Real};

/// The offset of the `w` channel of the `noise2d` vector4 output.
pub const NOISE2D_W_OFFSET: [f64; 2] = [19.0, 73.0];
/// The offset of the `w` channel of the `noise3d` vector4 output.
pub const NOISE3D_W_OFFSET: [f64; 3] = [19.0, 73.0, 29.0];

/// `v * amplitude + pivot` per channel: the noise nodes' output mapping (also applied by
/// the four-point entries of [`crate::fast::x4`]).
#[inline(always)]
pub(crate) fn mad<T: Real, const N: usize>(v: [T; N], amplitude: [T; N], pivot: T) -> [T; N] {
    let mut out = v;
    for (o, a) in out.iter_mut().zip(amplitude) {
        *o = *o * a + pivot;
    }
    out
}

/// `v * amplitude` per channel: the fractal nodes' output mapping (also applied by the
/// four-point entries of [`crate::fast::x4`]).
#[inline(always)]
pub(crate) fn scale<T: Real, const N: usize>(v: [T; N], amplitude: [T; N]) -> [T; N] {
    let mut out = v;
    for (o, a) in out.iter_mut().zip(amplitude) {
        *o = *o * a;
    }
    out
}

// --- noise2d / noise3d ------------------------------------------------------

/// `noise2d` float: `perlin2(texcoord) * amplitude + pivot`.
pub fn noise2d_float<T: Real>(amplitude: T, pivot: T, texcoord: [T; 2]) -> T {
    perlin2(texcoord) * amplitude + pivot
}

/// `noise2d` vector2: `perlin2_vec3(texcoord).xy * amplitude + pivot`.
pub fn noise2d_vector2<T: Real>(amplitude: [T; 2], pivot: T, texcoord: [T; 2]) -> [T; 2] {
    let v = perlin2_vec3(texcoord);
    mad([v[0], v[1]], amplitude, pivot)
}

/// `noise2d` vector3: `perlin2_vec3(texcoord) * amplitude + pivot`.
pub fn noise2d_vector3<T: Real>(amplitude: [T; 3], pivot: T, texcoord: [T; 2]) -> [T; 3] {
    mad(perlin2_vec3(texcoord), amplitude, pivot)
}

/// `noise2d` vector4: `(perlin2_vec3(p), perlin2(p + (19, 73))) * amplitude + pivot`.
pub fn noise2d_vector4<T: Real>(amplitude: [T; 4], pivot: T, texcoord: [T; 2]) -> [T; 4] {
    let xyz = perlin2_vec3(texcoord);
    let w = perlin2(offset(texcoord, NOISE2D_W_OFFSET));
    mad([xyz[0], xyz[1], xyz[2], w], amplitude, pivot)
}

/// `noise3d` float: `perlin3(position) * amplitude + pivot`.
pub fn noise3d_float<T: Real>(amplitude: T, pivot: T, position: [T; 3]) -> T {
    noise3d_float_with::<T, Scalar>(amplitude, pivot, position)
}

/// [`noise3d_float`] with the 3D noise leaves of `L` (the same values for every `L`).
pub fn noise3d_float_with<T: Real, L: Leaves<T>>(amplitude: T, pivot: T, position: [T; 3]) -> T {
    L::perlin3(position) * amplitude + pivot
}

/// `noise3d` vector2: `perlin3_vec3(position).xy * amplitude + pivot`.
pub fn noise3d_vector2<T: Real>(amplitude: [T; 2], pivot: T, position: [T; 3]) -> [T; 2] {
    noise3d_vector2_with::<T, Scalar>(amplitude, pivot, position)
}

/// [`noise3d_vector2`] with the 3D noise leaves of `L` (the same values for every `L`).
pub fn noise3d_vector2_with<T: Real, L: Leaves<T>>(
    amplitude: [T; 2],
    pivot: T,
    position: [T; 3],
) -> [T; 2] {
    let v = L::perlin3_vec3(position);
    mad([v[0], v[1]], amplitude, pivot)
}

/// `noise3d` vector3: `perlin3_vec3(position) * amplitude + pivot`.
pub fn noise3d_vector3<T: Real>(amplitude: [T; 3], pivot: T, position: [T; 3]) -> [T; 3] {
    noise3d_vector3_with::<T, Scalar>(amplitude, pivot, position)
}

/// [`noise3d_vector3`] with the 3D noise leaves of `L` (the same values for every `L`).
pub fn noise3d_vector3_with<T: Real, L: Leaves<T>>(
    amplitude: [T; 3],
    pivot: T,
    position: [T; 3],
) -> [T; 3] {
    mad(L::perlin3_vec3(position), amplitude, pivot)
}

/// `noise3d` vector4: `(perlin3_vec3(p), perlin3(p + (19, 73, 29))) * amplitude + pivot`.
pub fn noise3d_vector4<T: Real>(amplitude: [T; 4], pivot: T, position: [T; 3]) -> [T; 4] {
    noise3d_vector4_with::<T, Scalar>(amplitude, pivot, position)
}

/// [`noise3d_vector4`] with the 3D noise leaves of `L` (the same values for every `L`).
pub fn noise3d_vector4_with<T: Real, L: Leaves<T>>(
    amplitude: [T; 4],
    pivot: T,
    position: [T; 3],
) -> [T; 4] {
    let xyz = L::perlin3_vec3(position);
    let w = L::perlin3(offset(position, NOISE3D_W_OFFSET));
    mad([xyz[0], xyz[1], xyz[2], w], amplitude, pivot)
}

// --- fractal2d / fractal3d (no pivot) --------------------------------------

/// `fractal2d` float: `fbm2(texcoord) * amplitude`.
pub fn fractal2d_float<T: Real>(
    amplitude: T,
    octaves: i32,
    lacunarity: T,
    diminish: T,
    texcoord: [T; 2],
) -> T {
    fbm2(texcoord, octaves, lacunarity, diminish) * amplitude
}

/// `fractal2d` vector2: `(fbm2(p), fbm2(p + (19, 193))) * amplitude`.
pub fn fractal2d_vector2<T: Real>(
    amplitude: [T; 2],
    octaves: i32,
    lacunarity: T,
    diminish: T,
    texcoord: [T; 2],
) -> [T; 2] {
    scale(
        fbm2_vec2(texcoord, octaves, lacunarity, diminish),
        amplitude,
    )
}

/// `fractal2d` vector3: `fbm2_vec3(texcoord) * amplitude`.
pub fn fractal2d_vector3<T: Real>(
    amplitude: [T; 3],
    octaves: i32,
    lacunarity: T,
    diminish: T,
    texcoord: [T; 2],
) -> [T; 3] {
    scale(
        fbm2_vec3(texcoord, octaves, lacunarity, diminish),
        amplitude,
    )
}

/// `fractal2d` vector4: `(fbm2_vec3(p), fbm2(p + (19, 193))) * amplitude`.
pub fn fractal2d_vector4<T: Real>(
    amplitude: [T; 4],
    octaves: i32,
    lacunarity: T,
    diminish: T,
    texcoord: [T; 2],
) -> [T; 4] {
    scale(
        fbm2_vec4(texcoord, octaves, lacunarity, diminish),
        amplitude,
    )
}

/// `fractal3d` float: `fbm3(position) * amplitude`.
pub fn fractal3d_float<T: Real>(
    amplitude: T,
    octaves: i32,
    lacunarity: T,
    diminish: T,
    position: [T; 3],
) -> T {
    fractal3d_float_with::<T, Scalar>(amplitude, octaves, lacunarity, diminish, position)
}

/// [`fractal3d_float`] with the 3D noise leaves of `L` (the same values for every `L`).
pub fn fractal3d_float_with<T: Real, L: Leaves<T>>(
    amplitude: T,
    octaves: i32,
    lacunarity: T,
    diminish: T,
    position: [T; 3],
) -> T {
    fbm3_with::<T, L>(position, octaves, lacunarity, diminish) * amplitude
}

/// `fractal3d` vector2: `(fbm3(p), fbm3(p + (19, 193, 17))) * amplitude`.
pub fn fractal3d_vector2<T: Real>(
    amplitude: [T; 2],
    octaves: i32,
    lacunarity: T,
    diminish: T,
    position: [T; 3],
) -> [T; 2] {
    fractal3d_vector2_with::<T, Scalar>(amplitude, octaves, lacunarity, diminish, position)
}

/// [`fractal3d_vector2`] with the 3D noise leaves of `L` (the same values for every `L`).
pub fn fractal3d_vector2_with<T: Real, L: Leaves<T>>(
    amplitude: [T; 2],
    octaves: i32,
    lacunarity: T,
    diminish: T,
    position: [T; 3],
) -> [T; 2] {
    scale(
        fbm3_vec2_with::<T, L>(position, octaves, lacunarity, diminish),
        amplitude,
    )
}

/// `fractal3d` vector3: `fbm3_vec3(position) * amplitude`.
pub fn fractal3d_vector3<T: Real>(
    amplitude: [T; 3],
    octaves: i32,
    lacunarity: T,
    diminish: T,
    position: [T; 3],
) -> [T; 3] {
    fractal3d_vector3_with::<T, Scalar>(amplitude, octaves, lacunarity, diminish, position)
}

/// [`fractal3d_vector3`] with the 3D noise leaves of `L` (the same values for every `L`).
pub fn fractal3d_vector3_with<T: Real, L: Leaves<T>>(
    amplitude: [T; 3],
    octaves: i32,
    lacunarity: T,
    diminish: T,
    position: [T; 3],
) -> [T; 3] {
    scale(
        fbm3_vec3_with::<T, L>(position, octaves, lacunarity, diminish),
        amplitude,
    )
}

/// `fractal3d` vector4: `(fbm3_vec3(p), fbm3(p + (19, 193, 17))) * amplitude`.
pub fn fractal3d_vector4<T: Real>(
    amplitude: [T; 4],
    octaves: i32,
    lacunarity: T,
    diminish: T,
    position: [T; 3],
) -> [T; 4] {
    fractal3d_vector4_with::<T, Scalar>(amplitude, octaves, lacunarity, diminish, position)
}

/// [`fractal3d_vector4`] with the 3D noise leaves of `L` (the same values for every `L`).
pub fn fractal3d_vector4_with<T: Real, L: Leaves<T>>(
    amplitude: [T; 4],
    octaves: i32,
    lacunarity: T,
    diminish: T,
    position: [T; 3],
) -> [T; 4] {
    scale(
        fbm3_vec4_with::<T, L>(position, octaves, lacunarity, diminish),
        amplitude,
    )
}

// --- cellnoise / worleynoise -------------------------------------------------

/// `cellnoise2d` float: [`cell_float2`].
pub fn cellnoise2d_float<T: Real>(texcoord: [T; 2]) -> T {
    cell_float2(texcoord)
}

/// `cellnoise3d` float: [`cell_float3`].
pub fn cellnoise3d_float<T: Real>(position: [T; 3]) -> T {
    cell_float3(position)
}

/// `worleynoise2d` float (metric 0): [`worley2`] with one feature.
pub fn worleynoise2d_float<T: Real>(texcoord: [T; 2], jitter: T, style: i32) -> T {
    worley2::<T, 1>(texcoord, jitter, style, WORLEY_EUCLIDEAN)[0]
}

/// `worleynoise2d` vector2 (metric 0): [`worley2`] with two features.
pub fn worleynoise2d_vector2<T: Real>(texcoord: [T; 2], jitter: T, style: i32) -> [T; 2] {
    worley2(texcoord, jitter, style, WORLEY_EUCLIDEAN)
}

/// `worleynoise2d` vector3 (metric 0): [`worley2`] with three features.
pub fn worleynoise2d_vector3<T: Real>(texcoord: [T; 2], jitter: T, style: i32) -> [T; 3] {
    worley2(texcoord, jitter, style, WORLEY_EUCLIDEAN)
}

/// `worleynoise3d` float (metric 0): [`crate::noise::worley3`] with one feature.
pub fn worleynoise3d_float<T: Real>(position: [T; 3], jitter: T, style: i32) -> T {
    worleynoise3d_float_with::<T, Scalar>(position, jitter, style)
}

/// [`worleynoise3d_float`] with the 3D noise leaves of `L` (the same values for every `L`).
pub fn worleynoise3d_float_with<T: Real, L: Leaves<T>>(
    position: [T; 3],
    jitter: T,
    style: i32,
) -> T {
    L::worley3::<1>(position, jitter, style, WORLEY_EUCLIDEAN)[0]
}

/// `worleynoise3d` vector2 (metric 0): [`crate::noise::worley3`] with two features.
pub fn worleynoise3d_vector2<T: Real>(position: [T; 3], jitter: T, style: i32) -> [T; 2] {
    worleynoise3d_vector2_with::<T, Scalar>(position, jitter, style)
}

/// [`worleynoise3d_vector2`] with the 3D noise leaves of `L` (the same values for every `L`).
pub fn worleynoise3d_vector2_with<T: Real, L: Leaves<T>>(
    position: [T; 3],
    jitter: T,
    style: i32,
) -> [T; 2] {
    L::worley3(position, jitter, style, WORLEY_EUCLIDEAN)
}

/// `worleynoise3d` vector3 (metric 0): [`crate::noise::worley3`] with three features.
pub fn worleynoise3d_vector3<T: Real>(position: [T; 3], jitter: T, style: i32) -> [T; 3] {
    worleynoise3d_vector3_with::<T, Scalar>(position, jitter, style)
}

/// [`worleynoise3d_vector3`] with the 3D noise leaves of `L` (the same values for every `L`).
pub fn worleynoise3d_vector3_with<T: Real, L: Leaves<T>>(
    position: [T; 3],
    jitter: T,
    style: i32,
) -> [T; 3] {
    L::worley3(position, jitter, style, WORLEY_EUCLIDEAN)
}

// --- pieces of the node graphs ---------------------------------------------

/// `range` (`NG_range_float`) with `inlow = 0`, `inhigh = 1`, `gamma = 1`, as
/// the unifiednoise graphs instantiate it (the random nodes, written in the compiler's
/// `sem`, evaluate the range node's own formula, which gives these values for their inputs
/// in `[0, 1]`).
///
/// The graph is `remap(in, 0, 1 -> 0, 1)`, then `sign(x) * pow(|x|, 1/1)`, then
/// `remap(x, 0, 1 -> outlow, outhigh)`, then `clamp(x, outlow, outhigh)` if
/// `doclamp`. The first remap is `0 + (in - 0) * (1 - 0) / (1 - 0)`, which is
/// `in` except that `-0` becomes `+0`; the gamma step is the identity for
/// `gamma = 1` (IEEE `pow(x, 1) = x`, and `sign(0) * 0 = 0`), so it is not
/// evaluated. The second remap keeps the GLSL operation order
/// `outlow + ((x - 0) * (outhigh - outlow)) / (1 - 0)`.
pub fn range_unit<T: Real>(x: T, outlow: T, outhigh: T, doclamp: bool) -> T {
    let r1 = T::ZERO + (x - T::ZERO) * (T::ONE - T::ZERO) / (T::ONE - T::ZERO);
    let r2 = outlow + (r1 - T::ZERO) * (outhigh - outlow) / (T::ONE - T::ZERO);
    if doclamp {
        glsl_clamp(r2, outlow, outhigh)
    } else {
        r2
    }
}

/// Degrees to radians (GLSL `radians`): `deg * (π / 180)`.
#[inline(always)]
fn radians<T: Real>(deg: T) -> T {
    deg * T::lit(core::f64::consts::PI / 180.0)
}

/// `rotate2d` (`mx_rotate_vector2`): rotate by `amount` degrees,
/// `(c*x + s*y, -s*x + c*y)`.
pub fn rotate2d<T: Real>(v: [T; 2], amount: T) -> [T; 2] {
    let r = radians(amount);
    let sa = r.sin();
    let ca = r.cos();
    [ca * v[0] + sa * v[1], -sa * v[0] + ca * v[1]]
}

/// `rotate3d` (`mx_rotate_vector3`): Rodrigues' rotation of `v` by `amount`
/// degrees about `normalize(axis)` (`axis / length(axis)`), written for row
/// vectors: `v*c + cross(v, axis)*s + axis*dot(axis, v)*(1 - c)`.
pub fn rotate3d<T: Real>(v: [T; 3], amount: T, axis: [T; 3]) -> [T; 3] {
    let len = (axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]).sqrt();
    let a = axis.map(|x| x / len);
    let r = radians(amount);
    let s = r.sin();
    let c = r.cos();
    let oc = T::ONE - c;
    let cross = [
        v[1] * a[2] - v[2] * a[1],
        v[2] * a[0] - v[0] * a[2],
        v[0] * a[1] - v[1] * a[0],
    ];
    let d = a[0] * v[0] + a[1] * v[1] + a[2] * v[2];
    [0, 1, 2].map(|i| v[i] * c + cross[i] * s + a[i] * d * oc)
}

// --- unifiednoise -------------------------------------------------------------

/// Inputs of `unifiednoise2d` (`D = 2`) and `unifiednoise3d` (`D = 3`) other
/// than the position. [`Default`] gives the nodedef defaults.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UnifiedNoiseParams<T, const D: usize> {
    /// Frequency, multiplied into the position (default all 1).
    pub freq: [T; D],
    /// Offset added after the frequency (default all 0).
    pub offset: [T; D],
    /// Worley jitter; for the other types, `(jitter - 1) * 90000` degrees of
    /// rotation (and, for 2D fractal, the third coordinate). Default 1.
    pub jitter: T,
    /// Output low value (default 0).
    pub outmin: T,
    /// Output high value (default 1).
    pub outmax: T,
    /// Clamp the output to `[outmin, outmax]` (default true).
    pub clampoutput: bool,
    /// Fractal octaves (default 3).
    pub octaves: i32,
    /// Fractal lacunarity (default 2).
    pub lacunarity: T,
    /// Fractal diminish (default 0.5).
    pub diminish: T,
    /// Noise type: `<= 0` Perlin, 1 cell, 2 Worley, 3 fractal, anything else
    /// gives 0 before the output range (the `switch` node's unconnected inputs).
    pub noise_type: i32,
    /// Worley style: 1 solid, anything else distance (default 0).
    pub style: i32,
}

impl<T: Real, const D: usize> Default for UnifiedNoiseParams<T, D> {
    fn default() -> Self {
        Self {
            freq: [T::ONE; D],
            offset: [T::ZERO; D],
            jitter: T::ONE,
            outmin: T::ZERO,
            outmax: T::ONE,
            clampoutput: true,
            octaves: 3,
            lacunarity: T::TWO,
            diminish: T::HALF,
            noise_type: 0,
            style: 0,
        }
    }
}

/// `(jitter - 1) * 90000`: the rotation (degrees) the graph applies.
#[inline(always)]
fn cell_jitter_mult<T: Real>(jitter: T) -> T {
    (jitter - T::ONE) * T::lit(90000.0)
}

/// `unifiednoise2d` (`NG_unifiednoise2d_float`).
///
/// With `o = texcoord * freq + offset` and `m = (jitter - 1) * 90000`:
/// type `<= 0`: `perlin2(rotate2d(o, m)) * 0.5 + 0.5`; 1: `cell_float2(rotate2d(o, m))`;
/// 2: `worley2(o, jitter, style)` (one feature, metric 0);
/// 3: `fbm3((o.x, o.y, m), octaves, lacunarity, diminish) * 1`; otherwise 0.
/// The result goes through [`range_unit`]`(v, outmin, outmax, clampoutput)`.
/// Only the selected branch is evaluated (the graph's branches have no side effects).
pub fn unifiednoise2d<T: Real>(texcoord: [T; 2], params: &UnifiedNoiseParams<T, 2>) -> T {
    let p = params;
    let f = [0, 1].map(|i| texcoord[i] * p.freq[i]);
    let o = [0, 1].map(|i| f[i] + p.offset[i]);
    let m = cell_jitter_mult(p.jitter);
    let v = match p.noise_type {
        i32::MIN..=0 => noise2d_float(T::HALF, T::HALF, rotate2d(o, m)),
        1 => cellnoise2d_float(rotate2d(o, m)),
        2 => worleynoise2d_float(o, p.jitter, p.style),
        3 => fractal3d_float(T::ONE, p.octaves, p.lacunarity, p.diminish, [o[0], o[1], m]),
        _ => T::ZERO,
    };
    range_unit(v, p.outmin, p.outmax, p.clampoutput)
}

/// The fixed rotation axis of `unifiednoise3d`, before normalisation.
pub const UNIFIEDNOISE3D_AXIS: [f64; 3] = [0.1, 1.0, 0.0];

/// `unifiednoise3d` (`NG_unifiednoise3d_float`).
///
/// With `o = position * freq + offset`, `m = (jitter - 1) * 90000` and
/// `r = rotate3d(o, m, (0.1, 1, 0))`: type `<= 0`: `perlin3(r) * 0.5 + 0.5`;
/// 1: `cell_float3(r)`; 2: `worley3(o, jitter, style)` (one feature, metric 0);
/// 3: `fbm3(r, octaves, lacunarity, diminish) * 1`; otherwise 0; then
/// [`range_unit`]`(v, outmin, outmax, clampoutput)`.
pub fn unifiednoise3d<T: Real>(position: [T; 3], params: &UnifiedNoiseParams<T, 3>) -> T {
    let p = params;
    let f = [0, 1, 2].map(|i| position[i] * p.freq[i]);
    let o = [0, 1, 2].map(|i| f[i] + p.offset[i]);
    let m = cell_jitter_mult(p.jitter);
    let axis = UNIFIEDNOISE3D_AXIS.map(T::lit);
    let v = match p.noise_type {
        i32::MIN..=0 => noise3d_float(T::HALF, T::HALF, rotate3d(o, m, axis)),
        1 => cellnoise3d_float(rotate3d(o, m, axis)),
        2 => worleynoise3d_float(o, p.jitter, p.style),
        3 => fractal3d_float(
            T::ONE,
            p.octaves,
            p.lacunarity,
            p.diminish,
            rotate3d(o, m, axis),
        ),
        _ => T::ZERO,
    };
    range_unit(v, p.outmin, p.outmax, p.clampoutput)
}
