//! Four-point node entries for the JIT's batch function: `noise2d`, `noise3d`, `fractal2d`
//! and `fractal3d` in float, vector2, vector3 and vector4, and `worleynoise3d` in float,
//! vector2 and vector3, over four-point kernels; `worleynoise2d` (float, vector2, vector3)
//! with the feature points of a shared cell computed once; `cellnoise2d` and `cellnoise3d`
//! hashing the four cells in SSE2 vectors. Each evaluates four shading points per call,
//! each lane the bits of the scalar node entry ([`crate::abi`]) at that point.
//!
//! Layout (structure of arrays): word `w` of the scalar entry's parameter list is lanes
//! `args[4w..4w + 4]` (integers as their bits), and result word `k` is written to
//! `out[4k..4k + 4]`. The leaves are [`super::perlin`]'s and [`super::worley`]'s four-point
//! functions; the output mappings are the nodes' own ([`crate::nodes`]).

use super::perlin::{
    channels, fbm2_vec3_x4, fbm2_x4, fbm3_vec3_x4, fbm3_x4, lane, per_point, perlin2_vec3_x4,
    perlin2_x4, perlin3_vec3_x4, perlin3_x4, X4,
};
use super::worley::worley3_x4_f32;
use crate::nodes::{mad, scale, NOISE2D_W_OFFSET, NOISE3D_W_OFFSET};
use crate::noise::{offset, FRACTAL2D_OFFSET, FRACTAL3D_OFFSET, WORLEY_EUCLIDEAN};

/// Word `w` of `args`.
///
/// # Safety
///
/// `args` must be valid for reads of `4 * (w + 1)` f32.
#[inline(always)]
unsafe fn word(args: *const f32, w: usize) -> X4 {
    // SAFETY: the caller's contract.
    unsafe { core::ptr::read_unaligned(args.add(4 * w).cast::<X4>()) }
}

/// Word `w` of `args` as integers.
///
/// # Safety
///
/// As [`word`].
#[inline(always)]
unsafe fn int_word(args: *const f32, w: usize) -> [i32; 4] {
    // SAFETY: the caller's contract.
    unsafe { word(args, w) }.map(|x| x.to_bits() as i32)
}

/// Writes result words `v` (`[channel][point]`) to `out`.
///
/// # Safety
///
/// `out` must be valid for writes of `4 * N` f32.
#[inline(always)]
unsafe fn put<const N: usize>(out: *mut f32, v: [X4; N]) {
    // SAFETY: the caller's contract.
    unsafe { core::ptr::write_unaligned(out.cast::<[X4; N]>(), v) }
}

/// `noise2d` float (`mxr_noise2d_float_f32`: amplitude, pivot, texcoord).
///
/// # Safety
///
/// `args` must hold 4 words and `out` room for 1.
pub unsafe fn noise2d_float(args: *const f32, out: *mut f32) {
    // SAFETY: the caller's contract.
    unsafe {
        let (amp, pivot) = (word(args, 0), word(args, 1));
        let n = perlin2_x4([word(args, 2), word(args, 3)]);
        put(
            out,
            [core::array::from_fn(|l| mad([n[l]], [amp[l]], pivot[l])[0])],
        );
    }
}

/// `noise2d` vector3 (`mxr_noise2d_vector3_f32`: amplitude (3), pivot, texcoord).
///
/// # Safety
///
/// `args` must hold 6 words and `out` room for 3.
pub unsafe fn noise2d_vector3(args: *const f32, out: *mut f32) {
    // SAFETY: the caller's contract.
    unsafe {
        let amp = [word(args, 0), word(args, 1), word(args, 2)];
        let pivot = word(args, 3);
        let n = perlin2_vec3_x4([word(args, 4), word(args, 5)]);
        let v = core::array::from_fn(|l| mad(lane(&n, l), lane(&amp, l), pivot[l]));
        put(out, channels(v));
    }
}

/// `fractal2d` float (`mxr_fractal2d_float_f32`: amplitude, octaves, lacunarity,
/// diminish, texcoord).
///
/// # Safety
///
/// `args` must hold 6 words and `out` room for 1.
pub unsafe fn fractal2d_float(args: *const f32, out: *mut f32) {
    // SAFETY: the caller's contract.
    unsafe {
        let amp = word(args, 0);
        let (octaves, lac, dim) = (int_word(args, 1), word(args, 2), word(args, 3));
        let n = fbm2_x4([word(args, 4), word(args, 5)], octaves, lac, dim);
        put(out, [core::array::from_fn(|l| scale([n[l]], [amp[l]])[0])]);
    }
}

/// `fractal2d` vector3 (`mxr_fractal2d_vector3_f32`: amplitude (3), octaves, lacunarity,
/// diminish, texcoord).
///
/// # Safety
///
/// `args` must hold 8 words and `out` room for 3.
pub unsafe fn fractal2d_vector3(args: *const f32, out: *mut f32) {
    // SAFETY: the caller's contract.
    unsafe {
        let amp = [word(args, 0), word(args, 1), word(args, 2)];
        let (octaves, lac, dim) = (int_word(args, 3), word(args, 4), word(args, 5));
        let n = fbm2_vec3_x4([word(args, 6), word(args, 7)], octaves, lac, dim);
        let v = core::array::from_fn(|l| scale(lane(&n, l), lane(&amp, l)));
        put(out, channels(v));
    }
}

/// The four points `p` shifted by `o` ([`crate::noise::offset`] per point).
#[inline(always)]
fn shifted<const D: usize>(p: [X4; D], o: [f64; D]) -> [X4; D] {
    channels(core::array::from_fn(|l| offset(lane(&p, l), o)))
}

/// `noise2d` vector2 (`mxr_noise2d_vector2_f32`: amplitude (2), pivot, texcoord): the
/// first two channels of the vector3 noise.
///
/// # Safety
///
/// `args` must hold 5 words and `out` room for 2.
pub unsafe fn noise2d_vector2(args: *const f32, out: *mut f32) {
    // SAFETY: the caller's contract.
    unsafe {
        let amp = [word(args, 0), word(args, 1)];
        let pivot = word(args, 2);
        let n = perlin2_vec3_x4([word(args, 3), word(args, 4)]);
        let v = core::array::from_fn(|l| {
            let c = lane(&n, l);
            mad([c[0], c[1]], lane(&amp, l), pivot[l])
        });
        put(out, channels(v));
    }
}

/// `noise2d` vector4 (`mxr_noise2d_vector4_f32`: amplitude (4), pivot, texcoord): the
/// vector3 noise and the float noise at the shifted point ([`NOISE2D_W_OFFSET`]).
///
/// # Safety
///
/// `args` must hold 7 words and `out` room for 4.
pub unsafe fn noise2d_vector4(args: *const f32, out: *mut f32) {
    // SAFETY: the caller's contract.
    unsafe {
        let amp = [word(args, 0), word(args, 1), word(args, 2), word(args, 3)];
        let pivot = word(args, 4);
        let p = [word(args, 5), word(args, 6)];
        let n = perlin2_vec3_x4(p);
        let w = perlin2_x4(shifted(p, NOISE2D_W_OFFSET));
        let v = core::array::from_fn(|l| {
            let c = lane(&n, l);
            mad([c[0], c[1], c[2], w[l]], lane(&amp, l), pivot[l])
        });
        put(out, channels(v));
    }
}

/// `fractal2d` vector2 (`mxr_fractal2d_vector2_f32`: amplitude (2), octaves, lacunarity,
/// diminish, texcoord): the float fbm and the float fbm at the shifted point
/// ([`FRACTAL2D_OFFSET`]).
///
/// # Safety
///
/// `args` must hold 7 words and `out` room for 2.
pub unsafe fn fractal2d_vector2(args: *const f32, out: *mut f32) {
    // SAFETY: the caller's contract.
    unsafe {
        let amp = [word(args, 0), word(args, 1)];
        let (octaves, lac, dim) = (int_word(args, 2), word(args, 3), word(args, 4));
        let p = [word(args, 5), word(args, 6)];
        let a = fbm2_x4(p, octaves, lac, dim);
        let b = fbm2_x4(shifted(p, FRACTAL2D_OFFSET), octaves, lac, dim);
        let v = core::array::from_fn(|l| scale([a[l], b[l]], lane(&amp, l)));
        put(out, channels(v));
    }
}

/// `fractal2d` vector4 (`mxr_fractal2d_vector4_f32`: amplitude (4), octaves, lacunarity,
/// diminish, texcoord): the vector3 fbm and the float fbm at the shifted point
/// ([`FRACTAL2D_OFFSET`]).
///
/// # Safety
///
/// `args` must hold 9 words and `out` room for 4.
pub unsafe fn fractal2d_vector4(args: *const f32, out: *mut f32) {
    // SAFETY: the caller's contract.
    unsafe {
        let amp = [word(args, 0), word(args, 1), word(args, 2), word(args, 3)];
        let (octaves, lac, dim) = (int_word(args, 4), word(args, 5), word(args, 6));
        let p = [word(args, 7), word(args, 8)];
        let c = fbm2_vec3_x4(p, octaves, lac, dim);
        let w = fbm2_x4(shifted(p, FRACTAL2D_OFFSET), octaves, lac, dim);
        let v = core::array::from_fn(|l| {
            let x = lane(&c, l);
            scale([x[0], x[1], x[2], w[l]], lane(&amp, l))
        });
        put(out, channels(v));
    }
}

/// `noise3d` vector2 (`mxr_noise3d_vector2_f32`: amplitude (2), pivot, position): the
/// first two channels of the vector3 noise.
///
/// # Safety
///
/// `args` must hold 6 words and `out` room for 2.
pub unsafe fn noise3d_vector2(args: *const f32, out: *mut f32) {
    // SAFETY: the caller's contract.
    unsafe {
        let amp = [word(args, 0), word(args, 1)];
        let pivot = word(args, 2);
        let n = perlin3_vec3_x4([word(args, 3), word(args, 4), word(args, 5)]);
        let v = core::array::from_fn(|l| {
            let c = lane(&n, l);
            mad([c[0], c[1]], lane(&amp, l), pivot[l])
        });
        put(out, channels(v));
    }
}

/// `noise3d` vector4 (`mxr_noise3d_vector4_f32`: amplitude (4), pivot, position): the
/// vector3 noise and the float noise at the shifted point ([`NOISE3D_W_OFFSET`]).
///
/// # Safety
///
/// `args` must hold 8 words and `out` room for 4.
pub unsafe fn noise3d_vector4(args: *const f32, out: *mut f32) {
    // SAFETY: the caller's contract.
    unsafe {
        let amp = [word(args, 0), word(args, 1), word(args, 2), word(args, 3)];
        let pivot = word(args, 4);
        let p = [word(args, 5), word(args, 6), word(args, 7)];
        let n = perlin3_vec3_x4(p);
        let w = perlin3_x4(shifted(p, NOISE3D_W_OFFSET));
        let v = core::array::from_fn(|l| {
            let c = lane(&n, l);
            mad([c[0], c[1], c[2], w[l]], lane(&amp, l), pivot[l])
        });
        put(out, channels(v));
    }
}

/// `fractal3d` vector2 (`mxr_fractal3d_vector2_f32`: amplitude (2), octaves, lacunarity,
/// diminish, position): the float fbm and the float fbm at the shifted point
/// ([`FRACTAL3D_OFFSET`]).
///
/// # Safety
///
/// `args` must hold 8 words and `out` room for 2.
pub unsafe fn fractal3d_vector2(args: *const f32, out: *mut f32) {
    // SAFETY: the caller's contract.
    unsafe {
        let amp = [word(args, 0), word(args, 1)];
        let (octaves, lac, dim) = (int_word(args, 2), word(args, 3), word(args, 4));
        let p = [word(args, 5), word(args, 6), word(args, 7)];
        let a = fbm3_x4(p, octaves, lac, dim);
        let b = fbm3_x4(shifted(p, FRACTAL3D_OFFSET), octaves, lac, dim);
        let v = core::array::from_fn(|l| scale([a[l], b[l]], lane(&amp, l)));
        put(out, channels(v));
    }
}

/// `fractal3d` vector4 (`mxr_fractal3d_vector4_f32`: amplitude (4), octaves, lacunarity,
/// diminish, position): the vector3 fbm and the float fbm at the shifted point
/// ([`FRACTAL3D_OFFSET`]).
///
/// # Safety
///
/// `args` must hold 10 words and `out` room for 4.
pub unsafe fn fractal3d_vector4(args: *const f32, out: *mut f32) {
    // SAFETY: the caller's contract.
    unsafe {
        let amp = [word(args, 0), word(args, 1), word(args, 2), word(args, 3)];
        let (octaves, lac, dim) = (int_word(args, 4), word(args, 5), word(args, 6));
        let p = [word(args, 7), word(args, 8), word(args, 9)];
        let c = fbm3_vec3_x4(p, octaves, lac, dim);
        let w = fbm3_x4(shifted(p, FRACTAL3D_OFFSET), octaves, lac, dim);
        let v = core::array::from_fn(|l| {
            let x = lane(&c, l);
            scale([x[0], x[1], x[2], w[l]], lane(&amp, l))
        });
        put(out, channels(v));
    }
}

/// `noise3d` float (`mxr_noise3d_float_f32`: amplitude, pivot, position).
///
/// # Safety
///
/// `args` must hold 5 words and `out` room for 1.
pub unsafe fn noise3d_float(args: *const f32, out: *mut f32) {
    // SAFETY: the caller's contract.
    unsafe {
        let (amp, pivot) = (word(args, 0), word(args, 1));
        let n = perlin3_x4([word(args, 2), word(args, 3), word(args, 4)]);
        put(
            out,
            [core::array::from_fn(|l| mad([n[l]], [amp[l]], pivot[l])[0])],
        );
    }
}

/// `noise3d` vector3 (`mxr_noise3d_vector3_f32`: amplitude (3), pivot, position).
///
/// # Safety
///
/// `args` must hold 7 words and `out` room for 3.
pub unsafe fn noise3d_vector3(args: *const f32, out: *mut f32) {
    // SAFETY: the caller's contract.
    unsafe {
        let amp = [word(args, 0), word(args, 1), word(args, 2)];
        let pivot = word(args, 3);
        let n = perlin3_vec3_x4([word(args, 4), word(args, 5), word(args, 6)]);
        let v = core::array::from_fn(|l| mad(lane(&n, l), lane(&amp, l), pivot[l]));
        put(out, channels(v));
    }
}

/// `fractal3d` float (`mxr_fractal3d_float_f32`: amplitude, octaves, lacunarity,
/// diminish, position).
///
/// # Safety
///
/// `args` must hold 7 words and `out` room for 1.
pub unsafe fn fractal3d_float(args: *const f32, out: *mut f32) {
    // SAFETY: the caller's contract.
    unsafe {
        let amp = word(args, 0);
        let (octaves, lac, dim) = (int_word(args, 1), word(args, 2), word(args, 3));
        let n = fbm3_x4(
            [word(args, 4), word(args, 5), word(args, 6)],
            octaves,
            lac,
            dim,
        );
        put(out, [core::array::from_fn(|l| scale([n[l]], [amp[l]])[0])]);
    }
}

/// `fractal3d` vector3 (`mxr_fractal3d_vector3_f32`: amplitude (3), octaves, lacunarity,
/// diminish, position).
///
/// # Safety
///
/// `args` must hold 9 words and `out` room for 3.
pub unsafe fn fractal3d_vector3(args: *const f32, out: *mut f32) {
    // SAFETY: the caller's contract.
    unsafe {
        let amp = [word(args, 0), word(args, 1), word(args, 2)];
        let (octaves, lac, dim) = (int_word(args, 3), word(args, 4), word(args, 5));
        let n = fbm3_vec3_x4(
            [word(args, 6), word(args, 7), word(args, 8)],
            octaves,
            lac,
            dim,
        );
        let v = core::array::from_fn(|l| scale(lane(&n, l), lane(&amp, l)));
        put(out, channels(v));
    }
}

/// `worleynoise3d` with `N` features (`mxr_worleynoise3d_{float,vector2,vector3}_f32`:
/// position, jitter, style).
///
/// # Safety
///
/// `args` must hold 5 words and `out` room for `N`.
pub unsafe fn worleynoise3d<const N: usize>(args: *const f32, out: *mut f32) {
    // SAFETY: the caller's contract.
    unsafe {
        let p = [word(args, 0), word(args, 1), word(args, 2)];
        let v = worley3_x4_f32::<N>(p, word(args, 3), int_word(args, 4), WORLEY_EUCLIDEAN);
        put(out, v);
    }
}

/// `worleynoise2d` with `N` features (`mxr_worleynoise2d_{float,vector2,vector3}_f32`:
/// texcoord, jitter, style): points that share a cell and a jitter share its feature
/// points ([`crate::noise::worley2_points`], 27 hashes), then each point runs the scalar
/// scan and finish on them.
///
/// # Safety
///
/// `args` must hold 4 words and `out` room for `N`.
pub unsafe fn worleynoise2d<const N: usize>(args: *const f32, out: *mut f32) {
    use crate::noise::{lattice2, worley2_finish, worley2_points, worley2_scan};
    // SAFETY: the caller's contract.
    let (x, y, jitter, style) = unsafe {
        (
            word(args, 0),
            word(args, 1),
            word(args, 2),
            int_word(args, 3),
        )
    };
    let lat: [([i32; 2], [f32; 2]); 4] = core::array::from_fn(|l| lattice2([x[l], y[l]]));
    let shared = (1..4).all(|l| lat[l].0 == lat[0].0 && jitter[l].to_bits() == jitter[0].to_bits());
    let pts0 = shared.then(|| worley2_points(lat[0].0, jitter[0]));
    let v: [X4; N] = per_point([x, y], |l, q| {
        let pts = pts0.unwrap_or_else(|| worley2_points(lat[l].0, jitter[l]));
        let (d, m) = worley2_scan(&pts, lat[l].1, WORLEY_EUCLIDEAN);
        worley2_finish(q, style[l], WORLEY_EUCLIDEAN, d, m)
    });
    // SAFETY: the caller's contract.
    unsafe { put(out, v) }
}

/// `f` of each of four points: point `l`'s argument words (lane `l` of each of `A` words;
/// integers as their bits) in, its `R` result words out: the cell noises' entries with the
/// scalar node entry where there are no SSE2 vectors.
///
/// # Safety
///
/// `args` must hold `A` words and `out` room for `R`.
#[cfg(not(target_arch = "x86_64"))]
#[inline(always)]
unsafe fn each<const A: usize, const R: usize>(
    args: *const f32,
    out: *mut f32,
    f: impl Fn([f32; A]) -> [f32; R],
) {
    // SAFETY: the caller's contract.
    unsafe {
        let w: [X4; A] = core::array::from_fn(|k| word(args, k));
        put(out, per_point(w, |_, a| f(a)));
    }
}

/// `cellnoise2d` (`mxr_cellnoise2d_float_f32`: texcoord): the hash of the four cells in
/// SSE2 vectors.
///
/// # Safety
///
/// `args` must hold 2 words and `out` room for 1.
pub unsafe fn cellnoise2d_float(args: *const f32, out: *mut f32) {
    #[cfg(target_arch = "x86_64")]
    // SAFETY: the caller's contract.
    unsafe {
        use core::arch::x86_64::{_mm_loadu_ps, _mm_storeu_ps};
        let v = super::simd::sse::cell_float2(_mm_loadu_ps(args), _mm_loadu_ps(args.add(4)));
        _mm_storeu_ps(out, v);
    }
    #[cfg(not(target_arch = "x86_64"))]
    // SAFETY: the caller's contract.
    unsafe {
        use crate::abi::f32_entries::mxr_cellnoise2d_float as f;
        each(args, out, |[x, y]| [f(x, y)])
    }
}

/// `cellnoise3d` (`mxr_cellnoise3d_float_f32`: position): the hash of the four cells in
/// SSE2 vectors.
///
/// # Safety
///
/// `args` must hold 3 words and `out` room for 1.
pub unsafe fn cellnoise3d_float(args: *const f32, out: *mut f32) {
    #[cfg(target_arch = "x86_64")]
    // SAFETY: the caller's contract.
    unsafe {
        use core::arch::x86_64::{_mm_loadu_ps, _mm_storeu_ps};
        let v = super::simd::sse::cell_float3(
            _mm_loadu_ps(args),
            _mm_loadu_ps(args.add(4)),
            _mm_loadu_ps(args.add(8)),
        );
        _mm_storeu_ps(out, v);
    }
    #[cfg(not(target_arch = "x86_64"))]
    // SAFETY: the caller's contract.
    unsafe {
        use crate::abi::f32_entries::mxr_cellnoise3d_float as f;
        each(args, out, |[x, y, z]| [f(x, y, z)])
    }
}

#[cfg(test)]
mod tests {
    use super::X4;
    use crate::abi::{f32_entries as one, fixed_entries as four};
    use crate::fast::worley::tests::Rng;

    /// Same bits, or both NaN.
    fn same(a: f32, b: f32) -> bool {
        a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
    }

    /// A value in `[0, 1)`.
    fn unit(rng: &mut Rng) -> f32 {
        (rng.next() >> 40) as f32 / 16_777_216.0
    }

    /// Four positions (`[axis][point]`): independent (case 0), in one cell (1), one
    /// coordinate with small steps that may cross a cell face (2), or one point four
    /// times, special values included (3).
    fn positions(rng: &mut Rng, case: usize) -> [X4; 3] {
        core::array::from_fn(|_| match case {
            0 => core::array::from_fn(|_| rng.coord()),
            1 => {
                let c = [
                    (rng.next() % 64) as f32 - 32.0,
                    (rng.next() % 2000) as f32 * 1e3,
                ][(rng.next() % 2) as usize];
                core::array::from_fn(|_| c + unit(rng))
            }
            2 => {
                let (c, step) = (rng.coord(), [1e-3f32, 0.05, 0.3][(rng.next() % 3) as usize]);
                core::array::from_fn(|l| c + step * l as f32)
            }
            _ => [rng.coord(); 4],
        })
    }

    /// Four values of a parameter: one value in every lane (mostly), or four.
    fn param(rng: &mut Rng, values: &[f32]) -> X4 {
        let spread = rng.next().is_multiple_of(4);
        let mut pick = || values[(rng.next() >> 33) as usize % values.len()];
        if spread {
            core::array::from_fn(|_| pick())
        } else {
            [pick(); 4]
        }
    }

    /// `words` laid out as the four-point entries read them.
    fn args(words: &[X4]) -> Vec<f32> {
        words.iter().flatten().copied().collect()
    }

    /// Checks `got` (`[word][point]`, flat) against the scalar entry's results per point.
    fn check(what: &str, got: &[f32], want: impl Fn(usize) -> Vec<f32>, inputs: &[X4]) {
        for l in 0..4 {
            let w = want(l);
            for (k, x) in w.iter().enumerate() {
                let g = got[4 * k + l];
                assert!(
                    same(g, *x),
                    "{what} lane {l} word {k}: {g:e} vs {x:e}; inputs {inputs:?}"
                );
            }
        }
    }

    fn bits(x: [i32; 4]) -> X4 {
        x.map(|v| f32::from_bits(v as u32))
    }

    #[test]
    fn noise_and_fractal_entries_give_the_scalar_entries_bits() {
        let mut rng = Rng(0x5eed_0004_0003_0002);
        let amps = [1.0f32, 0.5, -2.0, 0.0, 1e30, f32::NAN];
        let lacs = [2.0f32, 2.1, 0.5, -1.0, 0.0, 1e6, f32::NAN, f32::INFINITY];
        let dims = [0.5f32, 0.55, 1.0, 0.0, -0.5, 2.0, f32::NAN];
        let octs = [0i32, 1, 3, 6, 9, -2, 40];
        for n in 0..40_000 {
            let [x, y, z] = positions(&mut rng, n % 4);
            let a: [X4; 3] = core::array::from_fn(|_| param(&mut rng, &amps));
            let pivot = param(&mut rng, &[0.5, 0.0, -1.0, f32::INFINITY]);
            let mut out = [0f32; 12];
            let inp = [a[0], pivot, x, y, z];
            // SAFETY: the buffers hold the words the entries read and write.
            unsafe { four::mxr_noise3d_float_x4(args(&inp).as_ptr(), out.as_mut_ptr()) };
            check(
                "noise3d float",
                &out,
                |l| vec![one::mxr_noise3d_float(a[0][l], pivot[l], x[l], y[l], z[l])],
                &inp,
            );
            let inp = [a[0], a[1], a[2], pivot, x, y, z];
            unsafe { four::mxr_noise3d_vector3_x4(args(&inp).as_ptr(), out.as_mut_ptr()) };
            check(
                "noise3d vector3",
                &out,
                |l| {
                    let mut r = [0f32; 3];
                    // SAFETY: `r` holds the three values the entry writes.
                    unsafe {
                        one::mxr_noise3d_vector3(
                            a[0][l],
                            a[1][l],
                            a[2][l],
                            pivot[l],
                            x[l],
                            y[l],
                            z[l],
                            r.as_mut_ptr(),
                        )
                    };
                    r.to_vec()
                },
                &inp,
            );
            let inp = [a[0], pivot, x, y];
            unsafe { four::mxr_noise2d_float_x4(args(&inp).as_ptr(), out.as_mut_ptr()) };
            check(
                "noise2d float",
                &out,
                |l| vec![one::mxr_noise2d_float(a[0][l], pivot[l], x[l], y[l])],
                &inp,
            );
            let inp = [a[0], a[1], a[2], pivot, x, y];
            unsafe { four::mxr_noise2d_vector3_x4(args(&inp).as_ptr(), out.as_mut_ptr()) };
            check(
                "noise2d vector3",
                &out,
                |l| {
                    let mut r = [0f32; 3];
                    // SAFETY: `r` holds the three values the entry writes.
                    unsafe {
                        one::mxr_noise2d_vector3(
                            a[0][l],
                            a[1][l],
                            a[2][l],
                            pivot[l],
                            x[l],
                            y[l],
                            r.as_mut_ptr(),
                        )
                    };
                    r.to_vec()
                },
                &inp,
            );
            let oct: [i32; 4] = if rng.next().is_multiple_of(4) {
                core::array::from_fn(|_| octs[(rng.next() >> 33) as usize % octs.len()])
            } else {
                [octs[(rng.next() >> 33) as usize % octs.len()]; 4]
            };
            let (lac, dim) = (param(&mut rng, &lacs), param(&mut rng, &dims));
            let inp = [a[0], bits(oct), lac, dim, x, y, z];
            unsafe { four::mxr_fractal3d_float_x4(args(&inp).as_ptr(), out.as_mut_ptr()) };
            check(
                "fractal3d float",
                &out,
                |l| {
                    vec![one::mxr_fractal3d_float(
                        a[0][l], oct[l], lac[l], dim[l], x[l], y[l], z[l],
                    )]
                },
                &inp,
            );
            let inp = [a[0], bits(oct), lac, dim, x, y];
            unsafe { four::mxr_fractal2d_float_x4(args(&inp).as_ptr(), out.as_mut_ptr()) };
            check(
                "fractal2d float",
                &out,
                |l| {
                    vec![one::mxr_fractal2d_float(
                        a[0][l], oct[l], lac[l], dim[l], x[l], y[l],
                    )]
                },
                &inp,
            );
            let inp = [a[0], a[1], a[2], bits(oct), lac, dim, x, y];
            unsafe { four::mxr_fractal2d_vector3_x4(args(&inp).as_ptr(), out.as_mut_ptr()) };
            check(
                "fractal2d vector3",
                &out,
                |l| {
                    let mut r = [0f32; 3];
                    // SAFETY: `r` holds the three values the entry writes.
                    unsafe {
                        one::mxr_fractal2d_vector3(
                            a[0][l],
                            a[1][l],
                            a[2][l],
                            oct[l],
                            lac[l],
                            dim[l],
                            x[l],
                            y[l],
                            r.as_mut_ptr(),
                        )
                    };
                    r.to_vec()
                },
                &inp,
            );
            let inp = [a[0], a[1], a[2], bits(oct), lac, dim, x, y, z];
            unsafe { four::mxr_fractal3d_vector3_x4(args(&inp).as_ptr(), out.as_mut_ptr()) };
            check(
                "fractal3d vector3",
                &out,
                |l| {
                    let mut r = [0f32; 3];
                    // SAFETY: `r` holds the three values the entry writes.
                    unsafe {
                        one::mxr_fractal3d_vector3(
                            a[0][l],
                            a[1][l],
                            a[2][l],
                            oct[l],
                            lac[l],
                            dim[l],
                            x[l],
                            y[l],
                            z[l],
                            r.as_mut_ptr(),
                        )
                    };
                    r.to_vec()
                },
                &inp,
            );
        }
    }

    #[test]
    fn vector2_and_vector4_entries_give_the_scalar_entries_bits() {
        let mut rng = Rng(0x5eed_0004_0003_0005);
        let amps = [1.0f32, 0.5, -2.0, 0.0, 1e30, f32::NAN];
        let lacs = [2.0f32, 2.1, 0.5, -1.0, 0.0, 1e6, f32::NAN, f32::INFINITY];
        let dims = [0.5f32, 0.55, 1.0, 0.0, -0.5, 2.0, f32::NAN];
        let octs = [0i32, 1, 3, 6, -2, 40];
        for n in 0..10_000 {
            let [x, y, z] = positions(&mut rng, n % 4);
            let a: [X4; 4] = core::array::from_fn(|_| param(&mut rng, &amps));
            let pivot = param(&mut rng, &[0.5, 0.0, -1.0, f32::INFINITY]);
            let oct: [i32; 4] = if rng.next().is_multiple_of(4) {
                core::array::from_fn(|_| octs[(rng.next() >> 33) as usize % octs.len()])
            } else {
                [octs[(rng.next() >> 33) as usize % octs.len()]; 4]
            };
            let (lac, dim) = (param(&mut rng, &lacs), param(&mut rng, &dims));
            let mut out = [0f32; 16];
            // The scalar entry's results at point `l` (`k` values through its out pointer).
            let one_point = |k: usize, f: &dyn Fn(*mut f32)| {
                let mut r = vec![0f32; k];
                f(r.as_mut_ptr());
                r
            };
            // SAFETY (every call below): the buffers hold the words the entries read and
            // write.
            let inp = [a[0], a[1], pivot, x, y];
            unsafe { four::mxr_noise2d_vector2_x4(args(&inp).as_ptr(), out.as_mut_ptr()) };
            check(
                "noise2d vector2",
                &out,
                |l| {
                    one_point(2, &|o| unsafe {
                        one::mxr_noise2d_vector2(a[0][l], a[1][l], pivot[l], x[l], y[l], o)
                    })
                },
                &inp,
            );
            let inp = [a[0], a[1], a[2], a[3], pivot, x, y];
            unsafe { four::mxr_noise2d_vector4_x4(args(&inp).as_ptr(), out.as_mut_ptr()) };
            check(
                "noise2d vector4",
                &out,
                |l| {
                    one_point(4, &|o| unsafe {
                        one::mxr_noise2d_vector4(
                            a[0][l], a[1][l], a[2][l], a[3][l], pivot[l], x[l], y[l], o,
                        )
                    })
                },
                &inp,
            );
            let inp = [a[0], a[1], pivot, x, y, z];
            unsafe { four::mxr_noise3d_vector2_x4(args(&inp).as_ptr(), out.as_mut_ptr()) };
            check(
                "noise3d vector2",
                &out,
                |l| {
                    one_point(2, &|o| unsafe {
                        one::mxr_noise3d_vector2(a[0][l], a[1][l], pivot[l], x[l], y[l], z[l], o)
                    })
                },
                &inp,
            );
            let inp = [a[0], a[1], a[2], a[3], pivot, x, y, z];
            unsafe { four::mxr_noise3d_vector4_x4(args(&inp).as_ptr(), out.as_mut_ptr()) };
            check(
                "noise3d vector4",
                &out,
                |l| {
                    one_point(4, &|o| unsafe {
                        one::mxr_noise3d_vector4(
                            a[0][l], a[1][l], a[2][l], a[3][l], pivot[l], x[l], y[l], z[l], o,
                        )
                    })
                },
                &inp,
            );
            let inp = [a[0], a[1], bits(oct), lac, dim, x, y];
            unsafe { four::mxr_fractal2d_vector2_x4(args(&inp).as_ptr(), out.as_mut_ptr()) };
            check(
                "fractal2d vector2",
                &out,
                |l| {
                    one_point(2, &|o| unsafe {
                        one::mxr_fractal2d_vector2(
                            a[0][l], a[1][l], oct[l], lac[l], dim[l], x[l], y[l], o,
                        )
                    })
                },
                &inp,
            );
            let inp = [a[0], a[1], a[2], a[3], bits(oct), lac, dim, x, y];
            unsafe { four::mxr_fractal2d_vector4_x4(args(&inp).as_ptr(), out.as_mut_ptr()) };
            check(
                "fractal2d vector4",
                &out,
                |l| {
                    one_point(4, &|o| unsafe {
                        one::mxr_fractal2d_vector4(
                            a[0][l], a[1][l], a[2][l], a[3][l], oct[l], lac[l], dim[l], x[l], y[l],
                            o,
                        )
                    })
                },
                &inp,
            );
            let inp = [a[0], a[1], bits(oct), lac, dim, x, y, z];
            unsafe { four::mxr_fractal3d_vector2_x4(args(&inp).as_ptr(), out.as_mut_ptr()) };
            check(
                "fractal3d vector2",
                &out,
                |l| {
                    one_point(2, &|o| unsafe {
                        one::mxr_fractal3d_vector2(
                            a[0][l], a[1][l], oct[l], lac[l], dim[l], x[l], y[l], z[l], o,
                        )
                    })
                },
                &inp,
            );
            let inp = [a[0], a[1], a[2], a[3], bits(oct), lac, dim, x, y, z];
            unsafe { four::mxr_fractal3d_vector4_x4(args(&inp).as_ptr(), out.as_mut_ptr()) };
            check(
                "fractal3d vector4",
                &out,
                |l| {
                    one_point(4, &|o| unsafe {
                        one::mxr_fractal3d_vector4(
                            a[0][l], a[1][l], a[2][l], a[3][l], oct[l], lac[l], dim[l], x[l], y[l],
                            z[l], o,
                        )
                    })
                },
                &inp,
            );
        }
    }

    #[test]
    fn cellnoise_entries_give_the_scalar_entries_bits() {
        let mut rng = Rng(0x5eed_0004_0003_0004);
        for n in 0..20_000 {
            let [x, y, z] = positions(&mut rng, n % 4);
            let mut out = [0f32; 4];
            let inp = [x, y];
            // SAFETY: the buffers hold the words the entries read and write.
            unsafe { four::mxr_cellnoise2d_float_x4(args(&inp).as_ptr(), out.as_mut_ptr()) };
            check(
                "cellnoise2d",
                &out,
                |l| vec![one::mxr_cellnoise2d_float(x[l], y[l])],
                &inp,
            );
            let inp = [x, y, z];
            // SAFETY: as above.
            unsafe { four::mxr_cellnoise3d_float_x4(args(&inp).as_ptr(), out.as_mut_ptr()) };
            check(
                "cellnoise3d",
                &out,
                |l| vec![one::mxr_cellnoise3d_float(x[l], y[l], z[l])],
                &inp,
            );
        }
    }

    #[test]
    fn worleynoise_entries_give_the_scalar_entries_bits() {
        let mut rng = Rng(0x5eed_0004_0003_0003);
        let jitters = [
            1.0f32,
            0.9,
            0.0,
            0.5,
            -1.0,
            2.0,
            1e-30,
            f32::NAN,
            f32::INFINITY,
        ];
        for n in 0..40_000 {
            let [x, y, z] = positions(&mut rng, n % 4);
            let jitter = param(&mut rng, &jitters);
            let style: [i32; 4] = if rng.next().is_multiple_of(4) {
                core::array::from_fn(|_| (rng.next() % 3) as i32)
            } else {
                [(rng.next() % 3) as i32; 4]
            };
            let inp = [x, y, z, jitter, bits(style)];
            let mut out = [0f32; 12];
            // SAFETY: the buffers hold the words the entries read and write.
            let inp2 = [x, y, jitter, bits(style)];
            // SAFETY: the buffers hold the words the entries read and write.
            unsafe { four::mxr_worleynoise2d_float_x4(args(&inp2).as_ptr(), out.as_mut_ptr()) };
            check(
                "worleynoise2d float",
                &out,
                |l| {
                    vec![one::mxr_worleynoise2d_float(
                        x[l], y[l], jitter[l], style[l],
                    )]
                },
                &inp2,
            );
            unsafe { four::mxr_worleynoise2d_vector2_x4(args(&inp2).as_ptr(), out.as_mut_ptr()) };
            check(
                "worleynoise2d vector2",
                &out,
                |l| {
                    let mut r = [0f32; 2];
                    // SAFETY: `r` holds the two values the entry writes.
                    unsafe {
                        one::mxr_worleynoise2d_vector2(
                            x[l],
                            y[l],
                            jitter[l],
                            style[l],
                            r.as_mut_ptr(),
                        )
                    };
                    r.to_vec()
                },
                &inp2,
            );
            unsafe { four::mxr_worleynoise2d_vector3_x4(args(&inp2).as_ptr(), out.as_mut_ptr()) };
            check(
                "worleynoise2d vector3",
                &out,
                |l| {
                    let mut r = [0f32; 3];
                    // SAFETY: `r` holds the three values the entry writes.
                    unsafe {
                        one::mxr_worleynoise2d_vector3(
                            x[l],
                            y[l],
                            jitter[l],
                            style[l],
                            r.as_mut_ptr(),
                        )
                    };
                    r.to_vec()
                },
                &inp2,
            );
            unsafe { four::mxr_worleynoise3d_float_x4(args(&inp).as_ptr(), out.as_mut_ptr()) };
            check(
                "worleynoise3d float",
                &out,
                |l| {
                    vec![one::mxr_worleynoise3d_float(
                        x[l], y[l], z[l], jitter[l], style[l],
                    )]
                },
                &inp,
            );
            unsafe { four::mxr_worleynoise3d_vector2_x4(args(&inp).as_ptr(), out.as_mut_ptr()) };
            check(
                "worleynoise3d vector2",
                &out,
                |l| {
                    let mut r = [0f32; 2];
                    // SAFETY: `r` holds the two values the entry writes.
                    unsafe {
                        one::mxr_worleynoise3d_vector2(
                            x[l],
                            y[l],
                            z[l],
                            jitter[l],
                            style[l],
                            r.as_mut_ptr(),
                        )
                    };
                    r.to_vec()
                },
                &inp,
            );
            unsafe { four::mxr_worleynoise3d_vector3_x4(args(&inp).as_ptr(), out.as_mut_ptr()) };
            check(
                "worleynoise3d vector3",
                &out,
                |l| {
                    let mut r = [0f32; 3];
                    // SAFETY: `r` holds the three values the entry writes.
                    unsafe {
                        one::mxr_worleynoise3d_vector3(
                            x[l],
                            y[l],
                            z[l],
                            jitter[l],
                            style[l],
                            r.as_mut_ptr(),
                        )
                    };
                    r.to_vec()
                },
                &inp,
            );
        }
    }
}
