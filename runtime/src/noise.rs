//! Perlin gradient noise, cell noise, fractal Brownian motion and Worley noise
//! (`lib/mx_noise.glsl`).
//!
//! Every function keeps the exact operation order of the reference GLSL, so the
//! `f32` instantiation reproduces it up to the reference's own float rounding.
//! Vectors are plain arrays (`[T; 2]`, `[T; 3]`, `[T; 4]`).
//!
//! Out-of-range coordinates (NaN, infinities, `|x| >= 2^31`) follow
//! [`floorfrac`] / [`floor_i32`]: the lattice index saturates and the
//! fractional part is 0, so every function here returns a finite value for
//! every coordinate. Lattice neighbours (`X + 1`) wrap around like GLSL `int`.

use crate::hash::{
    bits_to_01, bjfinal, bjmix, floor_i32, floorfrac, hash1, hash2, hash3, hash4, hash_seed,
    hash_vec3_2, hash_vec3_3,
};
use crate::real::{glsl_max, Real};

// ---------------------------------------------------------------------------
// Perlin building blocks
// ---------------------------------------------------------------------------

/// `a.map(f)` as a plain loop: array `map` is not reliably inlined, and these run once per
/// lattice corner. Same values, same order.
#[inline(always)]
pub(crate) fn amap<A: Copy, B: Copy + Default, const N: usize>(
    a: [A; N],
    mut f: impl FnMut(A) -> B,
) -> [B; N] {
    let mut out = [B::default(); N];
    for i in 0..N {
        out[i] = f(a[i]);
    }
    out
}

/// `mx_fade`: `t*t*t*(t*(t*6 - 15) + 10)`, in exactly that order.
#[inline(always)]
pub fn fade<T: Real>(t: T) -> T {
    t * t * t * (t * (t * T::lit(6.0) - T::lit(15.0)) + T::lit(10.0))
}

#[inline(always)]
fn negate_if<T: Real>(v: T, b: bool) -> T {
    if b {
        -v
    } else {
        v
    }
}

/// `mx_gradient_float(uint, float, float)`: one of the 8 directions
/// `(±1, ±2)`, `(±2, ±1)` chosen by `hash & 7`, dotted with `(x, y)`.
#[inline(always)]
pub fn gradient2<T: Real>(hash: u32, x: T, y: T) -> T {
    let h = hash & 7;
    let u = if h < 4 { x } else { y };
    let v = T::TWO * if h < 4 { y } else { x };
    negate_if(u, h & 1 != 0) + negate_if(v, h & 2 != 0)
}

/// `mx_gradient_float(uint, float, float, float)`: cube-edge directions
/// chosen by `hash & 15`, dotted with `(x, y, z)`.
#[inline(always)]
pub fn gradient3<T: Real>(hash: u32, x: T, y: T, z: T) -> T {
    let h = hash & 15;
    let u = if h < 8 { x } else { y };
    let v = if h < 4 {
        y
    } else if h == 12 || h == 14 {
        x
    } else {
        z
    };
    negate_if(u, h & 1 != 0) + negate_if(v, h & 2 != 0)
}

/// `mx_bilerp`: `(1-t)*(v0*s1 + v1*s) + t*(v2*s1 + v3*s)` with `s1 = 1-s`.
#[inline(always)]
pub fn bilerp<T: Real>(v0: T, v1: T, v2: T, v3: T, s: T, t: T) -> T {
    let s1 = T::ONE - s;
    (T::ONE - t) * (v0 * s1 + v1 * s) + t * (v2 * s1 + v3 * s)
}

/// `mx_trilerp` over the 8 corners in x-fastest order.
#[inline(always)]
pub fn trilerp<T: Real>(v: [T; 8], s: T, t: T, r: T) -> T {
    let s1 = T::ONE - s;
    let t1 = T::ONE - t;
    let r1 = T::ONE - r;
    r1 * (t1 * (v[0] * s1 + v[1] * s) + t * (v[2] * s1 + v[3] * s))
        + r * (t1 * (v[4] * s1 + v[5] * s) + t * (v[6] * s1 + v[7] * s))
}

/// The 2D gradient normalisation factor (`0.6616 * v`).
#[inline(always)]
fn scale2d<T: Real>(v: T) -> T {
    T::lit(0.6616) * v
}

/// The 3D gradient normalisation factor (`0.9820 * v`).
#[inline(always)]
fn scale3d<T: Real>(v: T) -> T {
    T::lit(0.9820) * v
}

/// Lattice cell and fractional offsets of a 2D point.
#[inline(always)]
pub(crate) fn lattice2<T: Real>(p: [T; 2]) -> ([i32; 2], [T; 2]) {
    let (x, fx) = floorfrac(p[0]);
    let (y, fy) = floorfrac(p[1]);
    ([x, y], [fx, fy])
}

/// Lattice cell and fractional offsets of a 3D point.
#[inline(always)]
fn lattice3<T: Real>(p: [T; 3]) -> ([i32; 3], [T; 3]) {
    let (x, fx) = floorfrac(p[0]);
    let (y, fy) = floorfrac(p[1]);
    let (z, fz) = floorfrac(p[2]);
    ([x, y, z], [fx, fy, fz])
}

/// The 4 corner keys and offsets of a 2D cell, in the reference order.
#[inline(always)]
fn corners2<T: Real>(c: [i32; 2], f: [T; 2]) -> [([i32; 2], [T; 2]); 4] {
    let [x, y] = c;
    let [fx, fy] = f;
    let (x1, y1) = (x.wrapping_add(1), y.wrapping_add(1));
    let (gx, gy) = (fx - T::ONE, fy - T::ONE);
    [
        ([x, y], [fx, fy]),
        ([x1, y], [gx, fy]),
        ([x, y1], [fx, gy]),
        ([x1, y1], [gx, gy]),
    ]
}

/// The 8 corner keys and offsets of a 3D cell, x fastest, then y, then z.
#[inline(always)]
fn corners3<T: Real>(c: [i32; 3], f: [T; 3]) -> [([i32; 3], [T; 3]); 8] {
    let [x, y, z] = c;
    let [fx, fy, fz] = f;
    let (x1, y1, z1) = (x.wrapping_add(1), y.wrapping_add(1), z.wrapping_add(1));
    let (gx, gy, gz) = (fx - T::ONE, fy - T::ONE, fz - T::ONE);
    [
        ([x, y, z], [fx, fy, fz]),
        ([x1, y, z], [gx, fy, fz]),
        ([x, y1, z], [fx, gy, fz]),
        ([x1, y1, z], [gx, gy, fz]),
        ([x, y, z1], [fx, fy, gz]),
        ([x1, y, z1], [gx, fy, gz]),
        ([x, y1, z1], [fx, gy, gz]),
        ([x1, y1, z1], [gx, gy, gz]),
    ]
}

// ---------------------------------------------------------------------------
// Perlin noise
// ---------------------------------------------------------------------------

/// 2D signed Perlin noise (`mx_perlin_noise_float(vec2)`), about `[-1, 1]`.
pub fn perlin2<T: Real>(p: [T; 2]) -> T {
    let (c, f) = lattice2(p);
    let u = fade(f[0]);
    let v = fade(f[1]);
    let g = amap(corners2(c, f), |(k, o)| {
        gradient2(hash2(k[0], k[1]), o[0], o[1])
    });
    scale2d(bilerp(g[0], g[1], g[2], g[3], u, v))
}

/// 3D signed Perlin noise (`mx_perlin_noise_float(vec3)`), about `[-1, 1]`.
pub fn perlin3<T: Real>(p: [T; 3]) -> T {
    let (c, f) = lattice3(p);
    let u = fade(f[0]);
    let v = fade(f[1]);
    let w = fade(f[2]);
    let g = amap(corners3(c, f), |(k, o)| {
        gradient3(hash3(k[0], k[1], k[2]), o[0], o[1], o[2])
    });
    scale3d(trilerp(g, u, v, w))
}

/// 2D vector Perlin noise (`mx_perlin_noise_vec3(vec2)`): one gradient per
/// channel from the 8-bit slices of the corner hash.
pub fn perlin2_vec3<T: Real>(p: [T; 2]) -> [T; 3] {
    let (c, f) = lattice2(p);
    let u = fade(f[0]);
    let v = fade(f[1]);
    let g = amap(corners2(c, f), |(k, o)| {
        amap(hash_vec3_2(k[0], k[1]), |h| gradient2(h, o[0], o[1]))
    });
    amap([0, 1, 2], |i| {
        scale2d(bilerp(g[0][i], g[1][i], g[2][i], g[3][i], u, v))
    })
}

/// 3D vector Perlin noise (`mx_perlin_noise_vec3(vec3)`).
pub fn perlin3_vec3<T: Real>(p: [T; 3]) -> [T; 3] {
    let (c, f) = lattice3(p);
    let u = fade(f[0]);
    let v = fade(f[1]);
    let w = fade(f[2]);
    let g = amap(corners3(c, f), |(k, o)| {
        amap(hash_vec3_3(k[0], k[1], k[2]), |h| {
            gradient3(h, o[0], o[1], o[2])
        })
    });
    amap([0, 1, 2], |i| {
        scale3d(trilerp(amap(g, |corner| corner[i]), u, v, w))
    })
}

// ---------------------------------------------------------------------------
// Cell noise
// ---------------------------------------------------------------------------

/// `mx_cell_noise_float(float)`: `bits01(hash1(floor p))`, in `[0, 1]`.
pub fn cell_float1<T: Real>(p: T) -> T {
    bits_to_01(hash1(floor_i32(p)))
}

/// `mx_cell_noise_float(vec2)` (the `cellnoise2d` node): `bits01(hash2)`.
pub fn cell_float2<T: Real>(p: [T; 2]) -> T {
    bits_to_01(hash2(floor_i32(p[0]), floor_i32(p[1])))
}

/// `mx_cell_noise_float(vec3)` (the `cellnoise3d` node): `bits01(hash3)`.
pub fn cell_float3<T: Real>(p: [T; 3]) -> T {
    bits_to_01(hash3(floor_i32(p[0]), floor_i32(p[1]), floor_i32(p[2])))
}

/// `mx_cell_noise_float(vec4)`: `bits01(hash4)`.
pub fn cell_float4<T: Real>(p: [T; 4]) -> T {
    bits_to_01(hash4(
        floor_i32(p[0]),
        floor_i32(p[1]),
        floor_i32(p[2]),
        floor_i32(p[3]),
    ))
}

/// `mx_cell_noise_vec3(float)`: `bits01(hash2(ix, k))` for `k = 0, 1, 2`.
pub fn cell_vec3_1<T: Real>(p: T) -> [T; 3] {
    let ix = floor_i32(p);
    [0, 1, 2].map(|k| bits_to_01(hash2(ix, k)))
}

/// `mx_cell_noise_vec3(vec2)`: `bits01(hash3(ix, iy, k))` for `k = 0, 1, 2`.
pub fn cell_vec3_2<T: Real>(p: [T; 2]) -> [T; 3] {
    let (ix, iy) = (floor_i32(p[0]), floor_i32(p[1]));
    [0, 1, 2].map(|k| bits_to_01(hash3(ix, iy, k)))
}

/// `mx_cell_noise_vec3(vec3)`: 4-key seed, one `bjmix`, then
/// `bits01(bjfinal(a + k, b, c))` for `k = 0, 1, 2` (equal to `hash4(.., k)`).
pub fn cell_vec3_3<T: Real>(p: [T; 3]) -> [T; 3] {
    let s = hash_seed(4);
    let mut a = s.wrapping_add(floor_i32(p[0]) as u32);
    let mut b = s.wrapping_add(floor_i32(p[1]) as u32);
    let mut c = s.wrapping_add(floor_i32(p[2]) as u32);
    bjmix(&mut a, &mut b, &mut c);
    amap([0u32, 1, 2], |k| {
        bits_to_01(bjfinal(a.wrapping_add(k), b, c))
    })
}

/// `mx_cell_noise_vec3(vec4)`: 5-key seed, one `bjmix`, `a += iw`, then
/// `bits01(bjfinal(a, b + k, c))` for `k = 0, 1, 2` (equal to `hash5(.., k)`).
pub fn cell_vec3_4<T: Real>(p: [T; 4]) -> [T; 3] {
    cell_hash3_4(p).map(bits_to_01)
}

/// The three raw hashes behind [`cell_vec3_4`] (before `bits_to_01`).
pub fn cell_hash3_4<T: Real>(p: [T; 4]) -> [u32; 3] {
    let s = hash_seed(5);
    let mut a = s.wrapping_add(floor_i32(p[0]) as u32);
    let mut b = s.wrapping_add(floor_i32(p[1]) as u32);
    let mut c = s.wrapping_add(floor_i32(p[2]) as u32);
    bjmix(&mut a, &mut b, &mut c);
    a = a.wrapping_add(floor_i32(p[3]) as u32);
    amap([0u32, 1, 2], |k| bjfinal(a, b.wrapping_add(k), c))
}

// ---------------------------------------------------------------------------
// Fractal Brownian motion
// ---------------------------------------------------------------------------

/// The 3D noise leaves that the fbm and node functions are built from: the scalar generic
/// functions ([`Scalar`]), or an implementation with the same bits for every input
/// ([`crate::fast::Fast`], which the JIT's entries use).
pub trait Leaves<T: Real> {
    /// [`perlin3`].
    fn perlin3(p: [T; 3]) -> T;
    /// [`perlin3_vec3`].
    fn perlin3_vec3(p: [T; 3]) -> [T; 3];
    /// [`worley3`].
    fn worley3<const N: usize>(p: [T; 3], jitter: T, style: i32, metric: i32) -> [T; N];
    /// [`fbm3_vec3`]: by default the fbm loop over [`Leaves::perlin3_vec3`].
    #[inline(always)]
    fn fbm3_vec3(p: [T; 3], octaves: i32, lacunarity: T, diminish: T) -> [T; 3] {
        fbm_loop(p, octaves, lacunarity, diminish, Self::perlin3_vec3)
    }
}

/// The scalar generic leaves (the reference; the interpreter's).
pub struct Scalar;

impl<T: Real> Leaves<T> for Scalar {
    #[inline(always)]
    fn perlin3(p: [T; 3]) -> T {
        perlin3(p)
    }
    #[inline(always)]
    fn perlin3_vec3(p: [T; 3]) -> [T; 3] {
        perlin3_vec3(p)
    }
    #[inline(always)]
    fn worley3<const N: usize>(p: [T; 3], jitter: T, style: i32, metric: i32) -> [T; N] {
        worley3(p, jitter, style, metric)
    }
}

/// The most octaves one fractal noise evaluation runs (see [`fbm_loop`]). In
/// f32 with `|diminish| <= 0.5` the amplitude reaches exactly 0 within 150
/// octaves, so the clamp changes nothing (in f64 it takes up to 1075 octaves,
/// and the terms cut are below 2^-1024). Above 0.5 the f32 amplitude sticks at
/// the smallest subnormal (0.6 * 2^-149 rounds back to 2^-149) or grows, and
/// without the clamp the loop would run all `octaves`. For `|diminish| < 1`
/// the terms left out are below `|diminish|^1024` each (2^-155 for 0.9), so
/// only a `diminish` within about 0.01 of 1, or above 1, changes the result
/// noticeably (the reference sums every octave; at `octaves = 2^31 - 1` that
/// takes hours per shading point).
pub const MAX_OCTAVES: i32 = 1024;

/// Shared fbm loop: `Σ_{i<octaves} amp_i * noise(p_i)` with `amp_0 = 1`,
/// `amp *= diminish` and `p *= lacunarity` after each octave.
///
/// `octaves <= 0` gives 0, and `octaves` is clamped to [`MAX_OCTAVES`], so that
/// one evaluation costs at most that many noise calls whatever the document
/// says (the reference loops `octaves` times: with `octaves = 2^31 - 1` and a
/// `diminish` whose repeated products never reach 0, e.g. 1, that is hours per
/// shading point). The loop also stops early once the amplitude is exactly 0:
/// every later term would be `±0` (noise values are always finite), and adding
/// `±0` to the running sum (which starts at `+0` and so is never `-0`) changes
/// nothing, so the result is bit-identical to running all octaves.
#[inline(always)]
fn fbm_loop<T: Real, const D: usize, const C: usize>(
    mut p: [T; D],
    octaves: i32,
    lacunarity: T,
    diminish: T,
    noise: impl Fn([T; D]) -> [T; C],
) -> [T; C] {
    let mut result = [T::ZERO; C];
    let mut amplitude = T::ONE;
    let mut i = 0;
    let octaves = octaves.min(MAX_OCTAVES);
    while i < octaves {
        let n = noise(p);
        for c in 0..C {
            // A zero noise value adds nothing (the sum starts at +0, so adding ±0 never
            // changes it); skipping it keeps an infinite amplitude (a `diminish` above 1
            // after some 128 octaves in f32) from giving `inf * 0 = NaN` where f64 stays
            // finite, e.g. at integer coordinates, where Perlin noise is 0.
            if n[c] != T::ZERO {
                result[c] = result[c] + amplitude * n[c];
            }
        }
        amplitude = amplitude * diminish;
        p = amap(p, |x| x * lacunarity);
        if amplitude == T::ZERO {
            break;
        }
        i += 1;
    }
    result
}

/// `mx_fractal2d_noise_float`: scalar 2D fbm of [`perlin2`].
pub fn fbm2<T: Real>(p: [T; 2], octaves: i32, lacunarity: T, diminish: T) -> T {
    fbm_loop(p, octaves, lacunarity, diminish, |q| [perlin2(q)])[0]
}

/// `mx_fractal3d_noise_float`: scalar 3D fbm of [`perlin3`].
pub fn fbm3<T: Real>(p: [T; 3], octaves: i32, lacunarity: T, diminish: T) -> T {
    fbm3_with::<T, Scalar>(p, octaves, lacunarity, diminish)
}

/// [`fbm3`] with the 3D noise leaves of `L` (the same values for every `L`).
pub fn fbm3_with<T: Real, L: Leaves<T>>(p: [T; 3], octaves: i32, lacunarity: T, diminish: T) -> T {
    fbm_loop(p, octaves, lacunarity, diminish, |q| [L::perlin3(q)])[0]
}

/// `mx_fractal2d_noise_vec3`: vector 2D fbm of [`perlin2_vec3`].
pub fn fbm2_vec3<T: Real>(p: [T; 2], octaves: i32, lacunarity: T, diminish: T) -> [T; 3] {
    fbm_loop(p, octaves, lacunarity, diminish, perlin2_vec3)
}

/// `mx_fractal3d_noise_vec3`: vector 3D fbm of [`perlin3_vec3`].
pub fn fbm3_vec3<T: Real>(p: [T; 3], octaves: i32, lacunarity: T, diminish: T) -> [T; 3] {
    fbm3_vec3_with::<T, Scalar>(p, octaves, lacunarity, diminish)
}

/// [`fbm3_vec3`] with the 3D noise leaves of `L` (the same values for every `L`).
pub fn fbm3_vec3_with<T: Real, L: Leaves<T>>(
    p: [T; 3],
    octaves: i32,
    lacunarity: T,
    diminish: T,
) -> [T; 3] {
    L::fbm3_vec3(p, octaves, lacunarity, diminish)
}

/// The offset of the second scalar channel of the 2D fractal vector outputs.
pub const FRACTAL2D_OFFSET: [f64; 2] = [19.0, 193.0];
/// The offset of the second scalar channel of the 3D fractal vector outputs.
pub const FRACTAL3D_OFFSET: [f64; 3] = [19.0, 193.0, 17.0];

/// `p + o` per coordinate (`o` rounded to `T`): the shifted point of a vector noise's
/// extra channel (the constants above and the nodes' `NOISE*_W_OFFSET`).
#[inline(always)]
pub fn offset<T: Real, const D: usize>(p: [T; D], o: [f64; D]) -> [T; D] {
    core::array::from_fn(|i| p[i] + T::lit(o[i]))
}

/// `mx_fractal2d_noise_vec2`: `(fbm2(p), fbm2(p + (19, 193)))`.
pub fn fbm2_vec2<T: Real>(p: [T; 2], octaves: i32, lacunarity: T, diminish: T) -> [T; 2] {
    let q = offset(p, FRACTAL2D_OFFSET);
    [
        fbm2(p, octaves, lacunarity, diminish),
        fbm2(q, octaves, lacunarity, diminish),
    ]
}

/// `mx_fractal2d_noise_vec4`: `(fbm2_vec3(p), fbm2(p + (19, 193)))`.
pub fn fbm2_vec4<T: Real>(p: [T; 2], octaves: i32, lacunarity: T, diminish: T) -> [T; 4] {
    let c = fbm2_vec3(p, octaves, lacunarity, diminish);
    let q = offset(p, FRACTAL2D_OFFSET);
    let f = fbm2(q, octaves, lacunarity, diminish);
    [c[0], c[1], c[2], f]
}

/// `mx_fractal3d_noise_vec2`: `(fbm3(p), fbm3(p + (19, 193, 17)))`.
pub fn fbm3_vec2<T: Real>(p: [T; 3], octaves: i32, lacunarity: T, diminish: T) -> [T; 2] {
    fbm3_vec2_with::<T, Scalar>(p, octaves, lacunarity, diminish)
}

/// [`fbm3_vec2`] with the 3D noise leaves of `L` (the same values for every `L`).
pub fn fbm3_vec2_with<T: Real, L: Leaves<T>>(
    p: [T; 3],
    octaves: i32,
    lacunarity: T,
    diminish: T,
) -> [T; 2] {
    let q = offset(p, FRACTAL3D_OFFSET);
    [
        fbm3_with::<T, L>(p, octaves, lacunarity, diminish),
        fbm3_with::<T, L>(q, octaves, lacunarity, diminish),
    ]
}

/// `mx_fractal3d_noise_vec4`: `(fbm3_vec3(p), fbm3(p + (19, 193, 17)))`.
pub fn fbm3_vec4<T: Real>(p: [T; 3], octaves: i32, lacunarity: T, diminish: T) -> [T; 4] {
    fbm3_vec4_with::<T, Scalar>(p, octaves, lacunarity, diminish)
}

/// [`fbm3_vec4`] with the 3D noise leaves of `L` (the same values for every `L`).
pub fn fbm3_vec4_with<T: Real, L: Leaves<T>>(
    p: [T; 3],
    octaves: i32,
    lacunarity: T,
    diminish: T,
) -> [T; 4] {
    let c = fbm3_vec3_with::<T, L>(p, octaves, lacunarity, diminish);
    let q = offset(p, FRACTAL3D_OFFSET);
    let f = fbm3_with::<T, L>(q, octaves, lacunarity, diminish);
    [c[0], c[1], c[2], f]
}

// ---------------------------------------------------------------------------
// Worley noise
// ---------------------------------------------------------------------------

/// Worley distance metric: Euclidean (the only one stdlib uses; the result is
/// the square root of the squared distance).
pub const WORLEY_EUCLIDEAN: i32 = 0;
/// Worley distance metric: squared Euclidean distance.
pub const WORLEY_DISTANCE2: i32 = 1;
/// Worley distance metric: Manhattan distance.
pub const WORLEY_MANHATTAN: i32 = 2;
/// Worley distance metric: Chebyshev distance.
pub const WORLEY_CHEBYSHEV: i32 = 3;

/// Worley style: distance(s) to the nearest feature point(s).
pub const WORLEY_STYLE_DISTANCE: i32 = 0;
/// Worley style: cell noise of the nearest feature point ("solid" cells).
pub const WORLEY_STYLE_SOLID: i32 = 1;

/// `(off - 0.5) * jitter + 0.5`, per component.
#[inline(always)]
fn jittered<T: Real, const D: usize>(off: [T; D], jitter: T) -> [T; D] {
    amap(off, |o| (o - T::HALF) * jitter + T::HALF)
}

/// Keeps the `N` smallest distances with the reference's strict-`<`
/// insertion cascade; returns true when `dist` became the nearest.
#[inline(always)]
fn insert_sorted<T: Real, const N: usize>(d: &mut [T; N], dist: T) -> bool {
    for k in 0..N {
        if dist < d[k] {
            for j in (k + 1..N).rev() {
                d[j] = d[j - 1];
            }
            d[k] = dist;
            return k == 0;
        }
    }
    false
}

/// The final mapping of the sorted squared distances: `sqrt` for metric 0.
#[inline(always)]
fn finish_distances<T: Real, const N: usize>(d: [T; N], metric: i32) -> [T; N] {
    if metric == WORLEY_EUCLIDEAN {
        amap(d, |x| x.sqrt())
    } else {
        d
    }
}

/// 2D Worley noise (`mx_worley_noise_{float,vec2,vec3}(vec2, ...)`) with
/// `N = 1, 2, 3` features.
///
/// Scans the 3×3 cells around `p`. Each feature point is
/// `cell_vec3_2(cell).xy`, jittered as `(off - 0.5) * jitter + 0.5`. Distances
/// start at the sentinel `1e6`. `style == 1` returns cell noise at the nearest
/// feature point (`cell_float2` for `N = 1`, `cell_vec3_2(..)[..N]`
/// otherwise); any other style returns the `N` smallest distances (with `sqrt`
/// for `metric == 0`). Metrics: 0 Euclidean, 1 squared, 2 Manhattan,
/// 3 Chebyshev (anything else behaves like 0/1 before the final `sqrt`).
pub fn worley2<T: Real, const N: usize>(p: [T; 2], jitter: T, style: i32, metric: i32) -> [T; N] {
    const { assert!(N >= 1 && N <= 3) };
    let (c, local) = lattice2(p);
    let (sqdist, minpos) = worley2_scan(&worley2_points(c, jitter), local, metric);
    worley2_finish(p, style, metric, sqdist, minpos)
}

/// The feature points of [`worley2`]'s 3×3 cells around lattice cell `c` (x outer, y
/// inner), relative to `c`: `float(offset) + jittered(cell_vec3_2(float(c + offset)).xy)`.
/// They depend on the cell and the jitter alone, so points that share both share them.
pub fn worley2_points<T: Real>(c: [i32; 2], jitter: T) -> [[T; 2]; 9] {
    let mut pts = [[T::ZERO; 2]; 9];
    for (k, pt) in pts.iter_mut().enumerate() {
        let (x, y) = (k as i32 / 3 - 1, k as i32 % 3 - 1);
        let cell = [
            T::from_i32(x.wrapping_add(c[0])),
            T::from_i32(y.wrapping_add(c[1])),
        ];
        let tmp = cell_vec3_2(cell);
        let off = jittered([tmp[0], tmp[1]], jitter);
        *pt = [T::from_i32(x) + off[0], T::from_i32(y) + off[1]];
    }
    pts
}

/// [`worley2`]'s scan of the feature points `pts` from the offset `local` in the cell: the
/// `N` smallest distances (the strict-`<` cascade from the sentinel `1e6`) and the offset
/// of the nearest point.
pub fn worley2_scan<T: Real, const N: usize>(
    pts: &[[T; 2]; 9],
    local: [T; 2],
    metric: i32,
) -> ([T; N], [T; 2]) {
    let mut sqdist = [T::lit(1e6); N];
    let mut minpos = [T::ZERO; 2];
    for pt in pts {
        let diff = [pt[0] - local[0], pt[1] - local[1]];
        let dist = match metric {
            WORLEY_MANHATTAN => diff[0].abs() + diff[1].abs(),
            WORLEY_CHEBYSHEV => glsl_max(diff[0].abs(), diff[1].abs()),
            _ => diff[0] * diff[0] + diff[1] * diff[1],
        };
        if insert_sorted(&mut sqdist, dist) {
            minpos = diff;
        }
    }
    (sqdist, minpos)
}

/// The end of [`worley2`]: cell noise of the nearest feature point for the solid style,
/// else the distances (square roots for the Euclidean metric).
pub fn worley2_finish<T: Real, const N: usize>(
    p: [T; 2],
    style: i32,
    metric: i32,
    sqdist: [T; N],
    minpos: [T; 2],
) -> [T; N] {
    if style == WORLEY_STYLE_SOLID {
        let q = [minpos[0] + p[0], minpos[1] + p[1]];
        let mut out = [T::ZERO; N];
        if N == 1 {
            out[0] = cell_float2(q);
        } else {
            let v = cell_vec3_2(q);
            out.copy_from_slice(&v[..N]);
        }
        out
    } else {
        finish_distances(sqdist, metric)
    }
}

/// 3D Worley noise (`mx_worley_noise_{float,vec2,vec3}(vec3, ...)`) with
/// `N = 1, 2, 3` features.
///
/// As [`worley2`] over the 3×3×3 neighbourhood (x outer, z inner), with
/// feature points `cell_vec3_3(cell)` and, for `style == 1`, `cell_float3` /
/// `cell_vec3_3` of the nearest feature point.
pub fn worley3<T: Real, const N: usize>(p: [T; 3], jitter: T, style: i32, metric: i32) -> [T; N] {
    const { assert!(N >= 1 && N <= 3) };
    let ([cx, cy, cz], local) = lattice3(p);
    let mut sqdist = [T::lit(1e6); N];
    let mut minpos = [T::ZERO; 3];
    for x in -1i32..=1 {
        for y in -1i32..=1 {
            for z in -1i32..=1 {
                let cell = [
                    T::from_i32(x.wrapping_add(cx)),
                    T::from_i32(y.wrapping_add(cy)),
                    T::from_i32(z.wrapping_add(cz)),
                ];
                let off = jittered(cell_vec3_3(cell), jitter);
                let cellpos = [
                    T::from_i32(x) + off[0],
                    T::from_i32(y) + off[1],
                    T::from_i32(z) + off[2],
                ];
                let diff = amap([0, 1, 2], |i| cellpos[i] - local[i]);
                let dist = match metric {
                    WORLEY_MANHATTAN => diff[0].abs() + diff[1].abs() + diff[2].abs(),
                    WORLEY_CHEBYSHEV => {
                        glsl_max(glsl_max(diff[0].abs(), diff[1].abs()), diff[2].abs())
                    }
                    _ => diff[0] * diff[0] + diff[1] * diff[1] + diff[2] * diff[2],
                };
                if insert_sorted(&mut sqdist, dist) {
                    minpos = diff;
                }
            }
        }
    }
    if style == WORLEY_STYLE_SOLID {
        let q = amap([0, 1, 2], |i| minpos[i] + p[i]);
        let mut out = [T::ZERO; N];
        if N == 1 {
            out[0] = cell_float3(q);
        } else {
            let v = cell_vec3_3(q);
            out.copy_from_slice(&v[..N]);
        }
        out
    } else {
        finish_distances(sqdist, metric)
    }
}
