//! 3D Perlin noise in f32 with the eight lattice corners hashed and graded four at a time
//! (SSE2 on x86_64; the scalar functions elsewhere). Bit-identical to
//! [`crate::noise::perlin3`] and [`crate::noise::perlin3_vec3`]: the same integer hash, the
//! same gradient choice, the same IEEE operations in the same order (no FMA); only the
//! lanes run side by side.

#[cfg(any(test, not(target_arch = "x86_64")))]
use crate::noise;

/// `floorfrac` ([`crate::hash::floorfrac`]) for f32 without a libm `floor` call.
///
/// In range (`-2^31 <= x < 2^31`), `floor(x)` is `trunc(x)` less one when the truncation
/// is above `x` (negative non-integers), and truncation of an in-range f32 is exact in
/// i32 and back in f32. Outside the range (and for NaN, where no comparison holds) the
/// scalar function returns `(floor(x) as i32, 0)`; there `x` is already an integer or
/// infinite, so `floor(x) == x` and `x as i32` saturates the same way.
#[inline(always)]
pub fn floorfrac_f32(x: f32) -> (i32, f32) {
    if (-2_147_483_648.0..2_147_483_648.0).contains(&x) {
        let t = x as i32;
        let i = if (t as f32) > x { t - 1 } else { t };
        (i, x - i as f32)
    } else {
        (x as i32, 0.0)
    }
}

/// [`crate::noise::perlin3`] for f32.
#[inline]
pub fn perlin3_f32(p: [f32; 3]) -> f32 {
    #[cfg(target_arch = "x86_64")]
    {
        sse::perlin3(p)
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        noise::perlin3(p)
    }
}

/// [`crate::noise::perlin3_vec3`] for f32.
#[inline]
pub fn perlin3_vec3_f32(p: [f32; 3]) -> [f32; 3] {
    #[cfg(target_arch = "x86_64")]
    {
        sse::perlin3_vec3(p)
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        noise::perlin3_vec3(p)
    }
}

/// [`crate::noise::fbm3_vec3`] for f32. With AVX2 (detected at run time) eight octaves
/// are evaluated side by side, one per lane, and then summed in octave order exactly as the
/// scalar loop sums them (the same positions, amplitudes, octave clamp, skipped zero terms
/// and early stop); otherwise the
/// loop calls [`perlin3_vec3_f32`] per octave.
#[inline]
pub fn fbm3_vec3_f32(p: [f32; 3], octaves: i32, lacunarity: f32, diminish: f32) -> [f32; 3] {
    #[cfg(target_arch = "x86_64")]
    {
        if std::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2 (checked above).
            return unsafe { avx2::fbm3_vec3(p, octaves, lacunarity, diminish) };
        }
    }
    fbm3_vec3_by_octave(p, octaves, lacunarity, diminish)
}

/// The scalar fbm loop ([`crate::noise::fbm3_vec3`]) over [`perlin3_vec3_f32`].
pub fn fbm3_vec3_by_octave(p: [f32; 3], octaves: i32, lacunarity: f32, diminish: f32) -> [f32; 3] {
    let (mut p, mut result, mut amplitude, mut i) = (p, [0f32; 3], 1f32, 0);
    let octaves = octaves.min(crate::noise::MAX_OCTAVES);
    while i < octaves {
        let n = perlin3_vec3_f32(p);
        for c in 0..3 {
            // As the scalar loop: a zero noise value adds nothing.
            if n[c] != 0.0 {
                result[c] += amplitude * n[c];
            }
        }
        amplitude *= diminish;
        p = [p[0] * lacunarity, p[1] * lacunarity, p[2] * lacunarity];
        if amplitude == 0.0 {
            break;
        }
        i += 1;
    }
    result
}

/// Four points in structure-of-arrays form: `[axis][point]` for positions, `[channel][point]`
/// for results.
pub type X4 = [f32; 4];

/// Loads four f32 into an SSE register (x86_64 only).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn load4(v: &X4) -> core::arch::x86_64::__m128 {
    // SAFETY: SSE2 is part of the x86_64 baseline; `v` holds four f32 (unaligned load).
    unsafe { core::arch::x86_64::_mm_loadu_ps(v.as_ptr()) }
}

/// The four lanes of an SSE register (x86_64 only).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn store4(v: core::arch::x86_64::__m128) -> X4 {
    let mut out = [0f32; 4];
    // SAFETY: SSE2 is part of the x86_64 baseline; `out` holds four f32 (unaligned store).
    unsafe { core::arch::x86_64::_mm_storeu_ps(out.as_mut_ptr(), v) };
    out
}

/// Whether `x` is one value (bits) in every lane.
#[inline(always)]
fn uniform<T: Copy + PartialEq>(x: [T; 4]) -> bool {
    x.iter().all(|v| *v == x[0])
}

/// Whether the fbm parameters are one value in every lane (then the fbm loop runs four
/// points at a time).
#[inline(always)]
fn uniform_fbm(octaves: [i32; 4], lacunarity: X4, diminish: X4) -> bool {
    uniform(octaves) && uniform(lacunarity.map(f32::to_bits)) && uniform(diminish.map(f32::to_bits))
}

/// Lane `l` of channel vectors `v`: point `l`'s values.
#[inline(always)]
pub(crate) fn lane<const N: usize>(v: &[X4; N], l: usize) -> [f32; N] {
    core::array::from_fn(|c| v[c][l])
}

/// Channel vectors of the four points' values `v`.
#[inline(always)]
pub(crate) fn channels<const N: usize>(v: [[f32; N]; 4]) -> [X4; N] {
    core::array::from_fn(|c| core::array::from_fn(|l| v[l][c]))
}

/// `f(l, point l)` for the four points of `p`, as channel vectors.
#[inline(always)]
pub(crate) fn per_point<const D: usize, const C: usize>(
    p: [X4; D],
    f: impl Fn(usize, [f32; D]) -> [f32; C],
) -> [X4; C] {
    channels(core::array::from_fn(|l| f(l, lane(&p, l))))
}

/// Whether the four-point AVX2 kernels can run.
#[inline(always)]
fn wide() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::is_x86_feature_detected!("avx2")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// Runs an AVX2 kernel over the points `p` (x86_64 only; the callers check [`wide`]).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn kernel<const D: usize, const C: usize>(
    p: [X4; D],
    k: impl FnOnce([core::arch::x86_64::__m128; D]) -> [core::arch::x86_64::__m128; C],
) -> [X4; C] {
    k(core::array::from_fn(|a| load4(&p[a]))).map(store4)
}

/// [`crate::noise::perlin3`] of four points, lane for lane (with AVX2 the corners of
/// points that share a cell are hashed once).
#[inline]
pub fn perlin3_x4(p: [X4; 3]) -> X4 {
    #[cfg(target_arch = "x86_64")]
    if wide() {
        // SAFETY: the CPU has AVX2 (checked above).
        return kernel(p, |[x, y, z]| [unsafe { avx2::perlin3_x4(x, y, z) }])[0];
    }
    per_point(p, |_, q| [perlin3_f32(q)])[0]
}

/// [`crate::noise::perlin3_vec3`] of four points, lane for lane.
#[inline]
pub fn perlin3_vec3_x4(p: [X4; 3]) -> [X4; 3] {
    #[cfg(target_arch = "x86_64")]
    if wide() {
        // SAFETY: the CPU has AVX2 (checked above).
        return kernel(p, |[x, y, z]| unsafe { avx2::perlin3_vec3_x4(x, y, z) });
    }
    per_point(p, |_, q| perlin3_vec3_f32(q))
}

/// [`crate::noise::perlin2`] of four points, lane for lane.
#[inline]
pub fn perlin2_x4(p: [X4; 2]) -> X4 {
    #[cfg(target_arch = "x86_64")]
    if wide() {
        // SAFETY: the CPU has AVX2 (checked above).
        return kernel(p, |[x, y]| [unsafe { avx2::perlin2_x4(x, y) }])[0];
    }
    per_point(p, |_, q| [crate::noise::perlin2(q)])[0]
}

/// [`crate::noise::perlin2_vec3`] of four points, lane for lane.
#[inline]
pub fn perlin2_vec3_x4(p: [X4; 2]) -> [X4; 3] {
    #[cfg(target_arch = "x86_64")]
    if wide() {
        // SAFETY: the CPU has AVX2 (checked above).
        return kernel(p, |[x, y]| unsafe { avx2::perlin2_vec3_x4(x, y) });
    }
    per_point(p, |_, q| crate::noise::perlin2_vec3(q))
}

/// [`crate::noise::fbm3`] of four points, lane for lane: with AVX2 and the same `octaves`,
/// `lacunarity` and `diminish` (bits) in every lane, the octaves run four points at a time
/// through [`perlin3_x4`]'s kernel; otherwise point by point.
#[inline]
pub fn fbm3_x4(p: [X4; 3], octaves: [i32; 4], lacunarity: X4, diminish: X4) -> X4 {
    #[cfg(target_arch = "x86_64")]
    if wide() && uniform_fbm(octaves, lacunarity, diminish) {
        return kernel(p, |q| {
            // SAFETY: the CPU has AVX2 (checked above).
            unsafe {
                avx2::fbm_x4(q, octaves[0], lacunarity[0], diminish[0], |[x, y, z]| {
                    [avx2::perlin3_x4(x, y, z)]
                })
            }
        })[0];
    }
    per_point(p, |l, q| {
        [crate::noise::fbm3_with::<f32, super::Fast>(
            q,
            octaves[l],
            lacunarity[l],
            diminish[l],
        )]
    })[0]
}

/// [`crate::noise::fbm3_vec3`] of four points, lane for lane (as [`fbm3_x4`]).
#[inline]
pub fn fbm3_vec3_x4(p: [X4; 3], octaves: [i32; 4], lacunarity: X4, diminish: X4) -> [X4; 3] {
    #[cfg(target_arch = "x86_64")]
    if wide() && uniform_fbm(octaves, lacunarity, diminish) {
        return kernel(p, |q| {
            // SAFETY: the CPU has AVX2 (checked above).
            unsafe {
                avx2::fbm_x4(q, octaves[0], lacunarity[0], diminish[0], |[x, y, z]| {
                    avx2::perlin3_vec3_x4(x, y, z)
                })
            }
        });
    }
    per_point(p, |l, q| {
        fbm3_vec3_f32(q, octaves[l], lacunarity[l], diminish[l])
    })
}

/// [`crate::noise::fbm2`] of four points, lane for lane (as [`fbm3_x4`]).
#[inline]
pub fn fbm2_x4(p: [X4; 2], octaves: [i32; 4], lacunarity: X4, diminish: X4) -> X4 {
    #[cfg(target_arch = "x86_64")]
    if wide() && uniform_fbm(octaves, lacunarity, diminish) {
        return kernel(p, |q| {
            // SAFETY: the CPU has AVX2 (checked above).
            unsafe {
                avx2::fbm_x4(q, octaves[0], lacunarity[0], diminish[0], |[x, y]| {
                    [avx2::perlin2_x4(x, y)]
                })
            }
        })[0];
    }
    per_point(p, |l, q| {
        [crate::noise::fbm2(
            q,
            octaves[l],
            lacunarity[l],
            diminish[l],
        )]
    })[0]
}

/// [`crate::noise::fbm2_vec3`] of four points, lane for lane (as [`fbm3_x4`]).
#[inline]
pub fn fbm2_vec3_x4(p: [X4; 2], octaves: [i32; 4], lacunarity: X4, diminish: X4) -> [X4; 3] {
    #[cfg(target_arch = "x86_64")]
    if wide() && uniform_fbm(octaves, lacunarity, diminish) {
        return kernel(p, |q| {
            // SAFETY: the CPU has AVX2 (checked above).
            unsafe {
                avx2::fbm_x4(q, octaves[0], lacunarity[0], diminish[0], |[x, y]| {
                    avx2::perlin2_vec3_x4(x, y)
                })
            }
        });
    }
    per_point(p, |l, q| {
        crate::noise::fbm2_vec3(q, octaves[l], lacunarity[l], diminish[l])
    })
}

/// Eight octaves per AVX2 instruction: lane `k` of a batch is octave `i + k`.
#[cfg(target_arch = "x86_64")]
pub mod avx2 {
    use core::arch::x86_64::*;

    use crate::fast::simd::avx2::bjfinal;
    use crate::hash::hash_seed;

    /// The scalar normalisation factor (`T::lit(0.9820)`).
    const SCALE3D: f32 = 0.9820f64 as f32;

    /// `mask ? b : a` bitwise.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn blend(mask: __m256i, a: __m256i, b: __m256i) -> __m256i {
        _mm256_or_si256(_mm256_and_si256(mask, b), _mm256_andnot_si256(mask, a))
    }

    /// [`crate::noise::gradient3`] per lane, on the float bits, of the low four bits of
    /// `hash` (the higher ones are ignored, as the scalar `hash & 15` does).
    ///
    /// Each bit is shifted to the sign position, which is all `blendv` reads: `u` is `y`
    /// when bit 3 is set (h >= 8); `v` is `y` when bits 3 and 2 are clear (h < 4), else
    /// `x` when bits 3 and 2 are set and bit 0 is clear (h is 12 or 14), else `z`; bits 0
    /// and 1 flip the signs of `u` and `v`.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn gradient3(hash: __m256i, x: __m256i, y: __m256i, z: __m256i) -> __m256 {
        let f = _mm256_castsi256_ps;
        let (b0, b1) = (_mm256_slli_epi32::<31>(hash), _mm256_slli_epi32::<30>(hash));
        let (b2, b3) = (_mm256_slli_epi32::<29>(hash), _mm256_slli_epi32::<28>(hash));
        let u = _mm256_blendv_ps(f(x), f(y), f(b3));
        let is12or14 = _mm256_andnot_si256(b0, _mm256_and_si256(b3, b2));
        let xz = _mm256_blendv_ps(f(z), f(x), f(is12or14));
        let v = _mm256_blendv_ps(f(y), xz, f(_mm256_or_si256(b3, b2)));
        let sign = _mm256_set1_epi32(i32::MIN);
        // `b0` has bit 0 in the sign position and zeros below it.
        let u = _mm256_xor_ps(u, f(b0));
        let v = _mm256_xor_ps(v, f(_mm256_and_si256(b1, sign)));
        _mm256_add_ps(u, v)
    }

    /// [`super::floorfrac_f32`] per lane.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn floorfrac(x: __m256) -> (__m256i, __m256) {
        let lo = _mm256_set1_ps(-2_147_483_648.0);
        let hi = _mm256_set1_ps(2_147_483_648.0);
        let in_range = _mm256_and_ps(
            _mm256_cmp_ps::<_CMP_GE_OQ>(x, lo),
            _mm256_cmp_ps::<_CMP_LT_OQ>(x, hi),
        );
        let t = _mm256_cvttps_epi32(x);
        let above = _mm256_cmp_ps::<_CMP_GT_OQ>(_mm256_cvtepi32_ps(t), x);
        // `t - 1` where the truncation is above x (the mask is -1).
        let i_in = _mm256_add_epi32(t, _mm256_castps_si256(above));
        let frac = _mm256_sub_ps(x, _mm256_cvtepi32_ps(i_in));
        // Out of range: Rust's saturating `as` (NaN gives 0).
        let big = _mm256_castps_si256(_mm256_cmp_ps::<_CMP_GE_OQ>(x, hi));
        let nan = _mm256_castps_si256(_mm256_cmp_ps::<_CMP_UNORD_Q>(x, x));
        let sat = blend(
            big,
            _mm256_set1_epi32(i32::MIN),
            _mm256_set1_epi32(i32::MAX),
        );
        let sat = _mm256_andnot_si256(nan, sat);
        let m = _mm256_castps_si256(in_range);
        (blend(m, sat, i_in), _mm256_and_ps(in_range, frac))
    }

    /// [`crate::noise::fade`] per lane: `t*t*t*(t*(t*6 - 15) + 10)` in that order.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn fade(t: __m256) -> __m256 {
        let t3 = _mm256_mul_ps(_mm256_mul_ps(t, t), t);
        let inner = _mm256_sub_ps(_mm256_mul_ps(t, _mm256_set1_ps(6.0)), _mm256_set1_ps(15.0));
        _mm256_mul_ps(
            t3,
            _mm256_add_ps(_mm256_mul_ps(t, inner), _mm256_set1_ps(10.0)),
        )
    }

    /// [`crate::noise::perlin3_vec3`] of eight points, lane for lane; channel vectors.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn perlin3_vec3(px: __m256, py: __m256, pz: __m256) -> [__m256; 3] {
        let (x, fx) = floorfrac(px);
        let (y, fy) = floorfrac(py);
        let (z, fz) = floorfrac(pz);
        let one_i = _mm256_set1_epi32(1);
        let one = _mm256_set1_ps(1.0);
        let (x1, y1, z1) = (
            _mm256_add_epi32(x, one_i),
            _mm256_add_epi32(y, one_i),
            _mm256_add_epi32(z, one_i),
        );
        let (gx, gy, gz) = (
            _mm256_sub_ps(fx, one),
            _mm256_sub_ps(fy, one),
            _mm256_sub_ps(fz, one),
        );
        let s = _mm256_set1_epi32(hash_seed(3) as i32);
        let mut g = [[_mm256_setzero_ps(); 3]; 8];
        for (k, gk) in g.iter_mut().enumerate() {
            let (cx, ox) = if k & 1 == 0 { (x, fx) } else { (x1, gx) };
            let (cy, oy) = if k & 2 == 0 { (y, fy) } else { (y1, gy) };
            let (cz, oz) = if k & 4 == 0 { (z, fz) } else { (z1, gz) };
            let h = bjfinal(
                _mm256_add_epi32(s, cx),
                _mm256_add_epi32(s, cy),
                _mm256_add_epi32(s, cz),
            );
            let (ox, oy, oz) = (
                _mm256_castps_si256(ox),
                _mm256_castps_si256(oy),
                _mm256_castps_si256(oz),
            );
            // Channel c's gradient reads bits 8c..8c+4 (its slice's low four bits).
            gk[0] = gradient3(h, ox, oy, oz);
            gk[1] = gradient3(_mm256_srli_epi32::<8>(h), ox, oy, oz);
            gk[2] = gradient3(_mm256_srli_epi32::<16>(h), ox, oy, oz);
        }
        let (u, v, w) = (fade(fx), fade(fy), fade(fz));
        let (s1, t1, r1) = (
            _mm256_sub_ps(one, u),
            _mm256_sub_ps(one, v),
            _mm256_sub_ps(one, w),
        );
        let mut out = [_mm256_setzero_ps(); 3];
        for (c, o) in out.iter_mut().enumerate() {
            let vv = |k: usize| g[k][c];
            let l = |a: usize, b: usize| {
                _mm256_add_ps(_mm256_mul_ps(vv(a), s1), _mm256_mul_ps(vv(b), u))
            };
            // r1 * (t1 * l01 + t * l23) + r * (t1 * l45 + t * l67), as trilerp.
            let lo = _mm256_add_ps(_mm256_mul_ps(t1, l(0, 1)), _mm256_mul_ps(v, l(2, 3)));
            let hi = _mm256_add_ps(_mm256_mul_ps(t1, l(4, 5)), _mm256_mul_ps(v, l(6, 7)));
            let tri = _mm256_add_ps(_mm256_mul_ps(r1, lo), _mm256_mul_ps(w, hi));
            *o = _mm256_mul_ps(_mm256_set1_ps(SCALE3D), tri);
        }
        out
    }

    /// [`super::fbm3_vec3_f32`] with eight octaves per batch.
    ///
    /// # Safety
    /// The CPU must support AVX2.
    #[target_feature(enable = "avx2")]
    // `k` is the octave: it picks the same lane of every channel.
    #[allow(clippy::needless_range_loop)]
    pub unsafe fn fbm3_vec3(p: [f32; 3], octaves: i32, lacunarity: f32, diminish: f32) -> [f32; 3] {
        let (mut p, mut result, mut amplitude, mut i) = (p, [0f32; 3], 1f32, 0);
        let octaves = octaves.min(crate::noise::MAX_OCTAVES);
        while i < octaves {
            // The positions of the next eight octaves, multiplied as the scalar loop does.
            let mut q = [[0f32; 8]; 3];
            let mut r = p;
            for k in 0..8 {
                for (qd, rd) in q.iter_mut().zip(r) {
                    qd[k] = rd;
                }
                r = [r[0] * lacunarity, r[1] * lacunarity, r[2] * lacunarity];
            }
            // SAFETY: each array holds eight f32 (unaligned loads and stores).
            let n = unsafe {
                let v = perlin3_vec3(
                    _mm256_loadu_ps(q[0].as_ptr()),
                    _mm256_loadu_ps(q[1].as_ptr()),
                    _mm256_loadu_ps(q[2].as_ptr()),
                );
                let mut n = [[0f32; 8]; 3];
                for c in 0..3 {
                    _mm256_storeu_ps(n[c].as_mut_ptr(), v[c]);
                }
                n
            };
            // The scalar loop's steps, octave by octave.
            for k in 0..8 {
                for c in 0..3 {
                    if n[c][k] != 0.0 {
                        result[c] += amplitude * n[c][k];
                    }
                }
                amplitude *= diminish;
                p = [p[0] * lacunarity, p[1] * lacunarity, p[2] * lacunarity];
                if amplitude == 0.0 {
                    return result;
                }
                i += 1;
                if i >= octaves {
                    return result;
                }
            }
        }
        result
    }

    /// The lattice of four points in the layout of the four-point functions: lane `l` is
    /// point `l & 3` at z-layer `l >> 2` of its cell (layer 0 is the cell's lower z, layer
    /// 1 its upper), so that four vectors hold the eight corners of all four points.
    struct Cell4 {
        /// Integer cell coordinates (`z` is the layer's: `z + 1` in lanes 4..8).
        x: __m256i,
        y: __m256i,
        z: __m256i,
        /// Fractional offsets from the lower corner and from the upper one (`f - 1`).
        fx: __m256,
        gx: __m256,
        fy: __m256,
        gy: __m256,
        /// The layer's z offset (`fz` in lanes 0..4, `fz - 1` in lanes 4..8).
        oz: __m256,
        /// The fade weights of x and y, `1 - ` them, and the z weight of the layer's term
        /// (`1 - w` in lanes 0..4, `w` in lanes 4..8).
        u: __m256,
        s1: __m256,
        v: __m256,
        t1: __m256,
        r: __m256,
        /// Whether all four points lie in one cell (then the corners are hashed once).
        same: bool,
    }

    /// [`Cell4`] of the points `(px, py, pz)` (one per lane).
    #[inline]
    #[target_feature(enable = "avx2")]
    fn cell4(px: __m128, py: __m128, pz: __m128) -> Cell4 {
        let dup = |v: __m128| _mm256_set_m128(v, v);
        let (x, fx) = floorfrac(dup(px));
        let (y, fy) = floorfrac(dup(py));
        let (z, fz) = floorfrac(dup(pz));
        let upper = _mm256_setr_epi32(0, 0, 0, 0, -1, -1, -1, -1);
        let one = _mm256_set1_ps(1.0);
        let (gx, gy, gz) = (
            _mm256_sub_ps(fx, one),
            _mm256_sub_ps(fy, one),
            _mm256_sub_ps(fz, one),
        );
        let oz = _mm256_blendv_ps(fz, gz, _mm256_castsi256_ps(upper));
        let (u, v, w) = (fade(fx), fade(fy), fade(fz));
        let r1 = _mm256_sub_ps(one, w);
        let r = _mm256_blendv_ps(r1, w, _mm256_castsi256_ps(upper));
        // All lanes equal lane 0 in x, y and z.
        let first = |k: __m256i| _mm256_permutevar8x32_epi32(k, _mm256_setzero_si256());
        let eq = _mm256_and_si256(
            _mm256_and_si256(
                _mm256_cmpeq_epi32(x, first(x)),
                _mm256_cmpeq_epi32(y, first(y)),
            ),
            _mm256_cmpeq_epi32(z, first(z)),
        );
        let same = _mm256_movemask_epi8(eq) == -1;
        Cell4 {
            x,
            y,
            // `z - (-1)` is the wrapping `z + 1` of the upper layer.
            z: _mm256_sub_epi32(z, upper),
            fx,
            gx,
            fy,
            gy,
            oz,
            u,
            s1: _mm256_sub_ps(one, u),
            v,
            t1: _mm256_sub_ps(one, v),
            r,
            same,
        }
    }

    /// The `hash3` of the corners of [`Cell4`]: vector `j` holds corner `j` (the x bit is
    /// bit 0 of `j`, the y bit bit 1) of each point's layer. When the points share a cell its
    /// eight corners are hashed in one vector and spread to the layout.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn corner_hashes(c: &Cell4) -> [__m256i; 4] {
        let s = _mm256_set1_epi32(hash_seed(3) as i32);
        let mut h = [_mm256_setzero_si256(); 4];
        if c.same {
            // Lane k is corner k of the one cell (z here is lane 0's lower layer).
            let zero = _mm256_setzero_si256();
            let bx = _mm256_permutevar8x32_epi32(c.x, zero);
            let by = _mm256_permutevar8x32_epi32(c.y, zero);
            let bz = _mm256_permutevar8x32_epi32(c.z, zero);
            let kx = _mm256_add_epi32(bx, _mm256_setr_epi32(0, 1, 0, 1, 0, 1, 0, 1));
            let ky = _mm256_add_epi32(by, _mm256_setr_epi32(0, 0, 1, 1, 0, 0, 1, 1));
            let kz = _mm256_add_epi32(bz, _mm256_setr_epi32(0, 0, 0, 0, 1, 1, 1, 1));
            let h8 = bjfinal(
                _mm256_add_epi32(s, kx),
                _mm256_add_epi32(s, ky),
                _mm256_add_epi32(s, kz),
            );
            for (j, hj) in h.iter_mut().enumerate() {
                let (lo, hi) = (j as i32, j as i32 + 4);
                *hj = _mm256_permutevar8x32_epi32(
                    h8,
                    _mm256_setr_epi32(lo, lo, lo, lo, hi, hi, hi, hi),
                );
            }
        } else {
            let one = _mm256_set1_epi32(1);
            let (x1, y1) = (_mm256_add_epi32(c.x, one), _mm256_add_epi32(c.y, one));
            let kz = _mm256_add_epi32(s, c.z);
            for (j, hj) in h.iter_mut().enumerate() {
                let kx = if j & 1 == 0 { c.x } else { x1 };
                let ky = if j & 2 == 0 { c.y } else { y1 };
                *hj = bjfinal(_mm256_add_epi32(s, kx), _mm256_add_epi32(s, ky), kz);
            }
        }
        h
    }

    /// The trilinear interpolation of the four corner gradients `g` of [`Cell4`]'s layout,
    /// in [`crate::noise::trilerp`]'s order, scaled: one value per point.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn trilerp4(c: &Cell4, g: [__m256; 4]) -> __m128 {
        let l = |a: __m256, b: __m256| _mm256_add_ps(_mm256_mul_ps(a, c.s1), _mm256_mul_ps(b, c.u));
        // Lanes 0..4: t1 * l01 + t * l23 of the lower layer; lanes 4..8: of the upper.
        let layer = _mm256_add_ps(
            _mm256_mul_ps(c.t1, l(g[0], g[1])),
            _mm256_mul_ps(c.v, l(g[2], g[3])),
        );
        // r1 * lower + r * upper.
        let m = _mm256_mul_ps(c.r, layer);
        let tri = _mm_add_ps(_mm256_castps256_ps128(m), _mm256_extractf128_ps::<1>(m));
        _mm_mul_ps(_mm_set1_ps(SCALE3D), tri)
    }

    /// The offsets of corner `j` of [`Cell4`]'s layout, as float bits.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn corner_offsets(c: &Cell4, j: usize) -> (__m256i, __m256i, __m256i) {
        let ox = if j & 1 == 0 { c.fx } else { c.gx };
        let oy = if j & 2 == 0 { c.fy } else { c.gy };
        (
            _mm256_castps_si256(ox),
            _mm256_castps_si256(oy),
            _mm256_castps_si256(c.oz),
        )
    }

    /// [`crate::noise::perlin3`] of four points, lane for lane.
    #[inline]
    #[target_feature(enable = "avx2")]
    pub(crate) fn perlin3_x4(px: __m128, py: __m128, pz: __m128) -> __m128 {
        let c = cell4(px, py, pz);
        let h = corner_hashes(&c);
        let mut g = [_mm256_setzero_ps(); 4];
        for (j, gj) in g.iter_mut().enumerate() {
            let (ox, oy, oz) = corner_offsets(&c, j);
            *gj = gradient3(h[j], ox, oy, oz);
        }
        trilerp4(&c, g)
    }

    /// [`crate::noise::perlin3_vec3`] of four points, lane for lane; channel vectors.
    #[inline]
    #[target_feature(enable = "avx2")]
    pub(crate) fn perlin3_vec3_x4(px: __m128, py: __m128, pz: __m128) -> [__m128; 3] {
        let c = cell4(px, py, pz);
        let h = corner_hashes(&c);
        let mut g = [[_mm256_setzero_ps(); 4]; 3];
        for j in 0..4 {
            let (ox, oy, oz) = corner_offsets(&c, j);
            // Channel c's gradient reads bits 8c..8c+4 (its slice's low four bits).
            g[0][j] = gradient3(h[j], ox, oy, oz);
            g[1][j] = gradient3(_mm256_srli_epi32::<8>(h[j]), ox, oy, oz);
            g[2][j] = gradient3(_mm256_srli_epi32::<16>(h[j]), ox, oy, oz);
        }
        [trilerp4(&c, g[0]), trilerp4(&c, g[1]), trilerp4(&c, g[2])]
    }

    /// The fbm loop ([`crate::noise::fbm3_vec3`]'s) of four points with the same
    /// `octaves`, `lacunarity` and `diminish`, over `noise`: lane for lane the scalar
    /// loop's positions, amplitudes, skipped zero terms and early stop.
    #[inline]
    #[target_feature(enable = "avx2")]
    pub(crate) fn fbm_x4<const D: usize, const C: usize>(
        p: [__m128; D],
        octaves: i32,
        lacunarity: f32,
        diminish: f32,
        noise: impl Fn([__m128; D]) -> [__m128; C],
    ) -> [__m128; C] {
        let (mut p, mut result, mut amplitude, mut i) = (p, [_mm_setzero_ps(); C], 1f32, 0);
        let octaves = octaves.min(crate::noise::MAX_OCTAVES);
        let lac = _mm_set1_ps(lacunarity);
        while i < octaves {
            let n = noise(p);
            let amp = _mm_set1_ps(amplitude);
            for c in 0..C {
                // `n != 0` (true for NaN, as the scalar `!=`) selects the sum.
                let add = _mm_add_ps(result[c], _mm_mul_ps(amp, n[c]));
                let nonzero = _mm_cmpneq_ps(n[c], _mm_setzero_ps());
                result[c] = _mm_blendv_ps(result[c], add, nonzero);
            }
            amplitude *= diminish;
            for x in p.iter_mut() {
                *x = _mm_mul_ps(*x, lac);
            }
            if amplitude == 0.0 {
                break;
            }
            i += 1;
        }
        result
    }

    /// The 2D normalisation factor exactly as the scalar code rounds it (`T::lit(0.6616)`).
    const SCALE2D: f32 = 0.6616f64 as f32;

    /// [`crate::noise::gradient2`] per lane of the low three bits of `hash` (as
    /// [`gradient3`], through the sign bit): `u` is `y` and `v` is `2x` when bit 2 is set,
    /// else `x` and `2y`; bits 0 and 1 flip their signs.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn gradient2(hash: __m256i, x: __m256, y: __m256) -> __m256 {
        let f = _mm256_castsi256_ps;
        let (b0, b1, b2) = (
            _mm256_slli_epi32::<31>(hash),
            _mm256_slli_epi32::<30>(hash),
            _mm256_slli_epi32::<29>(hash),
        );
        let u = _mm256_blendv_ps(x, y, f(b2));
        let v = _mm256_mul_ps(_mm256_set1_ps(2.0), _mm256_blendv_ps(y, x, f(b2)));
        let u = _mm256_xor_ps(u, f(b0));
        let v = _mm256_xor_ps(v, f(_mm256_and_si256(b1, _mm256_set1_epi32(i32::MIN))));
        _mm256_add_ps(u, v)
    }

    /// The lattice of four 2D points: lane `l` is point `l & 3` at y-layer `l >> 2` (as
    /// [`Cell4`] in z), so that two vectors hold the four corners of all four points.
    struct Cell2 {
        x: __m256i,
        /// The layer's y (`y + 1` in lanes 4..8).
        y: __m256i,
        fx: __m256,
        gx: __m256,
        /// The layer's y offset (`fy` in lanes 0..4, `fy - 1` in lanes 4..8).
        oy: __m256,
        u: __m256,
        s1: __m256,
        /// The y weight of the layer's term (`1 - v` in lanes 0..4, `v` in lanes 4..8).
        t: __m256,
        same: bool,
    }

    #[inline]
    #[target_feature(enable = "avx2")]
    fn cell2(px: __m128, py: __m128) -> Cell2 {
        let dup = |v: __m128| _mm256_set_m128(v, v);
        let (x, fx) = floorfrac(dup(px));
        let (y, fy) = floorfrac(dup(py));
        let upper = _mm256_setr_epi32(0, 0, 0, 0, -1, -1, -1, -1);
        let one = _mm256_set1_ps(1.0);
        let (gx, gy) = (_mm256_sub_ps(fx, one), _mm256_sub_ps(fy, one));
        let (u, v) = (fade(fx), fade(fy));
        let t1 = _mm256_sub_ps(one, v);
        let first = |k: __m256i| _mm256_permutevar8x32_epi32(k, _mm256_setzero_si256());
        let eq = _mm256_and_si256(
            _mm256_cmpeq_epi32(x, first(x)),
            _mm256_cmpeq_epi32(y, first(y)),
        );
        Cell2 {
            x,
            y: _mm256_sub_epi32(y, upper),
            fx,
            gx,
            oy: _mm256_blendv_ps(fy, gy, _mm256_castsi256_ps(upper)),
            u,
            s1: _mm256_sub_ps(one, u),
            t: _mm256_blendv_ps(t1, v, _mm256_castsi256_ps(upper)),
            same: _mm256_movemask_epi8(eq) == -1,
        }
    }

    /// The `hash2` of the corners of [`Cell2`]: vector `j` holds corner `j` (the x bit) of
    /// each point's layer; points that share a cell hash its four corners once.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn corner_hashes2(c: &Cell2) -> [__m256i; 2] {
        let s = _mm256_set1_epi32(hash_seed(2) as i32);
        if c.same {
            let zero = _mm256_setzero_si256();
            let bx = _mm256_permutevar8x32_epi32(c.x, zero);
            let by = _mm256_permutevar8x32_epi32(c.y, zero);
            let kx = _mm256_add_epi32(bx, _mm256_setr_epi32(0, 1, 0, 1, 0, 1, 0, 1));
            let ky = _mm256_add_epi32(by, _mm256_setr_epi32(0, 0, 1, 1, 0, 0, 1, 1));
            let h4 = bjfinal(_mm256_add_epi32(s, kx), _mm256_add_epi32(s, ky), s);
            [
                _mm256_permutevar8x32_epi32(h4, _mm256_setr_epi32(0, 0, 0, 0, 2, 2, 2, 2)),
                _mm256_permutevar8x32_epi32(h4, _mm256_setr_epi32(1, 1, 1, 1, 3, 3, 3, 3)),
            ]
        } else {
            let x1 = _mm256_add_epi32(c.x, _mm256_set1_epi32(1));
            let ky = _mm256_add_epi32(s, c.y);
            [
                bjfinal(_mm256_add_epi32(s, c.x), ky, s),
                bjfinal(_mm256_add_epi32(s, x1), ky, s),
            ]
        }
    }

    /// [`crate::noise::bilerp`] of the two corner gradients of [`Cell2`]'s layout, scaled.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn bilerp4(c: &Cell2, g0: __m256, g1: __m256) -> __m128 {
        // Lanes 0..4: v0 * s1 + v1 * s (layer 0); lanes 4..8: v2 * s1 + v3 * s.
        let l = _mm256_add_ps(_mm256_mul_ps(g0, c.s1), _mm256_mul_ps(g1, c.u));
        let m = _mm256_mul_ps(c.t, l);
        let b = _mm_add_ps(_mm256_castps256_ps128(m), _mm256_extractf128_ps::<1>(m));
        _mm_mul_ps(_mm_set1_ps(SCALE2D), b)
    }

    /// [`crate::noise::perlin2`] of four points, lane for lane.
    #[inline]
    #[target_feature(enable = "avx2")]
    pub(crate) fn perlin2_x4(px: __m128, py: __m128) -> __m128 {
        let c = cell2(px, py);
        let h = corner_hashes2(&c);
        bilerp4(&c, gradient2(h[0], c.fx, c.oy), gradient2(h[1], c.gx, c.oy))
    }

    /// [`crate::noise::perlin2_vec3`] of four points, lane for lane; channel vectors.
    #[inline]
    #[target_feature(enable = "avx2")]
    pub(crate) fn perlin2_vec3_x4(px: __m128, py: __m128) -> [__m128; 3] {
        let c = cell2(px, py);
        let h = corner_hashes2(&c);
        // Channel c's gradient reads bits 8c..8c+3 (its slice's low three bits).
        let g = |h: __m256i, ox: __m256| {
            [
                gradient2(h, ox, c.oy),
                gradient2(_mm256_srli_epi32::<8>(h), ox, c.oy),
                gradient2(_mm256_srli_epi32::<16>(h), ox, c.oy),
            ]
        };
        let (g0, g1) = (g(h[0], c.fx), g(h[1], c.gx));
        [
            bilerp4(&c, g0[0], g1[0]),
            bilerp4(&c, g0[1], g1[1]),
            bilerp4(&c, g0[2], g1[2]),
        ]
    }
}

#[cfg(target_arch = "x86_64")]
mod sse {
    use core::arch::x86_64::*;

    use super::floorfrac_f32;
    use crate::fast::simd::sse::bjfinal;
    use crate::hash::hash_seed;
    use crate::noise::{fade, trilerp};

    /// `mask ? b : a` bitwise.
    #[inline(always)]
    fn blend(mask: __m128i, a: __m128i, b: __m128i) -> __m128i {
        // SAFETY: SSE2 is part of the x86_64 baseline.
        unsafe { _mm_or_si128(_mm_and_si128(mask, b), _mm_andnot_si128(mask, a)) }
    }

    /// `gradient3(h, x, y, z)` ([`crate::noise::gradient3`]) per lane, on the float bits.
    #[inline(always)]
    fn gradient3(hash: __m128i, x: __m128i, y: __m128i, z: __m128i) -> __m128 {
        // SAFETY: SSE2 is part of the x86_64 baseline.
        unsafe {
            let h = _mm_and_si128(hash, _mm_set1_epi32(15));
            let lt8 = _mm_cmplt_epi32(h, _mm_set1_epi32(8));
            let lt4 = _mm_cmplt_epi32(h, _mm_set1_epi32(4));
            let is12or14 = _mm_or_si128(
                _mm_cmpeq_epi32(h, _mm_set1_epi32(12)),
                _mm_cmpeq_epi32(h, _mm_set1_epi32(14)),
            );
            let u = blend(lt8, y, x);
            let v = blend(lt4, blend(is12or14, z, x), y);
            // `-u` when h & 1, `-v` when h & 2: the sign bit flips, as Rust's negation.
            let sign = _mm_set1_epi32(i32::MIN);
            let one = _mm_set1_epi32(1);
            let two = _mm_set1_epi32(2);
            let neg_u = _mm_cmpeq_epi32(_mm_and_si128(h, one), one);
            let neg_v = _mm_cmpeq_epi32(_mm_and_si128(h, two), two);
            let u = _mm_xor_si128(u, _mm_and_si128(neg_u, sign));
            let v = _mm_xor_si128(v, _mm_and_si128(neg_v, sign));
            _mm_add_ps(_mm_castsi128_ps(u), _mm_castsi128_ps(v))
        }
    }

    /// The corner hashes and offsets of one z-layer of the cell: lanes (x, y), (x1, y),
    /// (x, y1), (x1, y1), the reference's corner order.
    struct Layer {
        hash: __m128i,
        x: __m128i,
        y: __m128i,
        z: __m128i,
    }

    /// Both z-layers of the cell of `p` and the fade weights.
    #[inline(always)]
    fn cell(p: [f32; 3]) -> ([Layer; 2], [f32; 3]) {
        let (x, fx) = floorfrac_f32(p[0]);
        let (y, fy) = floorfrac_f32(p[1]);
        let (z, fz) = floorfrac_f32(p[2]);
        let (x1, y1, z1) = (x.wrapping_add(1), y.wrapping_add(1), z.wrapping_add(1));
        let (gx, gy, gz) = (fx - 1.0, fy - 1.0, fz - 1.0);
        let s = hash_seed(3) as i32;
        // SAFETY: SSE2 is part of the x86_64 baseline.
        let layers = unsafe {
            let a = _mm_add_epi32(_mm_set1_epi32(s), _mm_setr_epi32(x, x1, x, x1));
            let b = _mm_add_epi32(_mm_set1_epi32(s), _mm_setr_epi32(y, y, y1, y1));
            let ox = _mm_castps_si128(_mm_setr_ps(fx, gx, fx, gx));
            let oy = _mm_castps_si128(_mm_setr_ps(fy, fy, gy, gy));
            let layer = |zi: i32, oz: f32| Layer {
                hash: bjfinal(a, b, _mm_add_epi32(_mm_set1_epi32(s), _mm_set1_epi32(zi))),
                x: ox,
                y: oy,
                z: _mm_castps_si128(_mm_set1_ps(oz)),
            };
            [layer(z, fz), layer(z1, gz)]
        };
        (layers, [fade(fx), fade(fy), fade(fz)])
    }

    /// The 3D normalisation factor exactly as the scalar code rounds it (`T::lit(0.9820)`).
    const SCALE3D: f32 = 0.9820f64 as f32;

    #[inline(always)]
    fn lanes(v: __m128) -> [f32; 4] {
        let mut out = [0f32; 4];
        // SAFETY: SSE2 is part of the x86_64 baseline; `out` holds four f32.
        unsafe { _mm_storeu_ps(out.as_mut_ptr(), v) };
        out
    }

    /// The eight corner gradients of the whole hash, in corner order.
    #[inline(always)]
    fn grads(layers: &[Layer; 2]) -> [f32; 8] {
        let (a, b) = (
            lanes(gradient3(
                layers[0].hash,
                layers[0].x,
                layers[0].y,
                layers[0].z,
            )),
            lanes(gradient3(
                layers[1].hash,
                layers[1].x,
                layers[1].y,
                layers[1].z,
            )),
        );
        [a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3]]
    }

    pub(super) fn perlin3(p: [f32; 3]) -> f32 {
        let (layers, [u, v, w]) = cell(p);
        SCALE3D * trilerp(grads(&layers), u, v, w)
    }

    /// The gradients of hash slice `shift` of one layer.
    #[inline(always)]
    fn layer_grads(l: &Layer, shift: i32) -> __m128 {
        // SAFETY: SSE2 is part of the x86_64 baseline.
        let h = unsafe {
            _mm_and_si128(
                _mm_srl_epi32(l.hash, _mm_cvtsi32_si128(shift)),
                _mm_set1_epi32(0xFF),
            )
        };
        gradient3(h, l.x, l.y, l.z)
    }

    /// The three channels' trilinear interpolation at once: the gradients are transposed so
    /// that each vector holds one corner's (channel 0, 1, 2, unused) values, then
    /// [`trilerp`]'s expression runs lane for lane in its own order.
    pub(super) fn perlin3_vec3(p: [f32; 3]) -> [f32; 3] {
        let (layers, [u, v, w]) = cell(p);
        // SAFETY: SSE2 is part of the x86_64 baseline.
        unsafe {
            let zero = _mm_setzero_ps();
            // Corner-major vectors for one layer (corners k0..k0+3).
            let corners = |l: &Layer| {
                let (g0, g1, g2) = (layer_grads(l, 0), layer_grads(l, 8), layer_grads(l, 16));
                let t0 = _mm_unpacklo_ps(g0, g1);
                let t1 = _mm_unpacklo_ps(g2, zero);
                let t2 = _mm_unpackhi_ps(g0, g1);
                let t3 = _mm_unpackhi_ps(g2, zero);
                [
                    _mm_movelh_ps(t0, t1),
                    _mm_movehl_ps(t1, t0),
                    _mm_movelh_ps(t2, t3),
                    _mm_movehl_ps(t3, t2),
                ]
            };
            let [v0, v1, v2, v3] = corners(&layers[0]);
            let [v4, v5, v6, v7] = corners(&layers[1]);
            let one = 1.0f32;
            let (s, t, r) = (_mm_set1_ps(u), _mm_set1_ps(v), _mm_set1_ps(w));
            let (s1, t1, r1) = (
                _mm_set1_ps(one - u),
                _mm_set1_ps(one - v),
                _mm_set1_ps(one - w),
            );
            let (add, mul) = (
                |a: __m128, b: __m128| _mm_add_ps(a, b),
                |a: __m128, b: __m128| _mm_mul_ps(a, b),
            );
            // r1 * (t1 * (v0 * s1 + v1 * s) + t * (v2 * s1 + v3 * s))
            //   + r * (t1 * (v4 * s1 + v5 * s) + t * (v6 * s1 + v7 * s))
            let lo = add(
                mul(t1, add(mul(v0, s1), mul(v1, s))),
                mul(t, add(mul(v2, s1), mul(v3, s))),
            );
            let hi = add(
                mul(t1, add(mul(v4, s1), mul(v5, s))),
                mul(t, add(mul(v6, s1), mul(v7, s))),
            );
            let out = lanes(mul(_mm_set1_ps(SCALE3D), add(mul(r1, lo), mul(r, hi))));
            [out[0], out[1], out[2]]
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn same(a: f32, b: f32) -> bool {
        a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
    }

    /// xorshift64*: deterministic, no dependency.
    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> u64 {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
        }
        fn coord(&mut self) -> f32 {
            const SPECIAL: [f32; 14] = [
                0.0,
                -0.0,
                1.0,
                -1.0,
                1e-45,
                -1e-38,
                f32::INFINITY,
                f32::NEG_INFINITY,
                f32::NAN,
                2_147_483_648.0,
                -2_147_483_648.0,
                2_147_483_520.0,
                -2_147_483_904.0,
                16_777_217.0,
            ];
            let r = self.next();
            match r % 8 {
                0 => SPECIAL[(r >> 8) as usize % SPECIAL.len()],
                1 => f32::from_bits((r >> 16) as u32),
                _ => {
                    let scale = [1e-3f32, 1.0, 10.0, 1e3, 1e5, 1e7][(r >> 8) as usize % 6];
                    ((r >> 32) as u32 as f32 / 4294967296.0 - 0.5) * 2.0 * scale
                }
            }
        }
    }

    #[test]
    fn fbm3_vec3_matches_the_scalar_one() {
        let mut rng = Rng(0x0bad_5eed_1234_5678);
        let params = [
            0.0f32,
            -0.0,
            0.5,
            1.0,
            2.0,
            -2.0,
            1e-3,
            1e6,
            f32::NAN,
            f32::INFINITY,
        ];
        for n in 0..60_000 {
            let p = [rng.coord(), rng.coord(), rng.coord()];
            let octaves = [0, 1, 2, 3, 6, 7, 8, 9, 16, 17, -1, 40][n % 12];
            let (lac, dim) = if n % 3 == 0 {
                (2.0, 0.5)
            } else {
                (
                    params[(rng.next() % 10) as usize],
                    params[(rng.next() % 10) as usize],
                )
            };
            let want = noise::fbm3_vec3(p, octaves, lac, dim);
            let got = [
                fbm3_vec3_f32(p, octaves, lac, dim),
                fbm3_vec3_by_octave(p, octaves, lac, dim),
            ];
            for g in got {
                assert!(
                    g.iter().zip(&want).all(|(x, y)| same(*x, *y)),
                    "{p:?} {octaves} {lac} {dim}: {g:?} vs {want:?}"
                );
            }
        }
    }

    #[test]
    fn floorfrac_matches_the_scalar_one() {
        let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
        for _ in 0..1_000_000 {
            let x = rng.coord();
            let (a, fa) = floorfrac_f32(x);
            let (b, fb) = crate::hash::floorfrac(x);
            assert!(
                a == b && same(fa, fb),
                "{x:e}: ({a}, {fa:e}) vs ({b}, {fb:e})"
            );
        }
    }

    #[test]
    fn perlin3_matches_the_scalar_one() {
        let mut rng = Rng(0x1234_5678_9abc_def1);
        for _ in 0..300_000 {
            let p = [rng.coord(), rng.coord(), rng.coord()];
            let (a, b) = (perlin3_f32(p), noise::perlin3(p));
            assert!(same(a, b), "{p:?}: {a:e} vs {b:e}");
            let (a, b) = (perlin3_vec3_f32(p), noise::perlin3_vec3(p));
            assert!(
                a.iter().zip(&b).all(|(x, y)| same(*x, *y)),
                "{p:?}: {a:?} vs {b:?}"
            );
        }
    }
}
