//! 3D Worley noise in f32 with the 27 neighbour cells hashed and measured eight at a time
//! (AVX2, detected at run time) or four at a time (SSE2) on x86_64; the scalar function
//! elsewhere. Bit-identical to [`crate::noise::worley3`]`::<f32, N>`: the same integer hash,
//! the same IEEE operations in the same order (no FMA, no reassociation).
//!
//! The scalar loop keeps the `N` smallest distances with a strict-`<` insertion cascade
//! and takes `minpos` from the cell that last lowered the minimum. Here the distances are
//! all computed first; a branch-free min/max network keeps the `N` smallest per lane and
//! then merges the lanes, and `minpos` comes from the first cell in scan order with the
//! smallest distance. That is the same result: the cascade keeps the `N` smallest of the
//! non-NaN distances and the initial `1e6` values (distances are never `-0`, so values
//! that compare equal have equal bits), and a strict `<` against the running minimum
//! holds last at the first cell reaching the overall minimum, if that is below `1e6`.

#[cfg(not(target_arch = "x86_64"))]
use crate::noise;

/// Bit-identical to `crate::noise::worley3::<f32, N>` for every input.
///
/// `N` (1, 2 or 3) features; `style == 1` returns cell noise of the nearest feature point,
/// any other style the `N` smallest distances; metrics 0 Euclidean, 1 squared, 2 Manhattan,
/// 3 Chebyshev (any other value behaves like 1). See [`crate::noise::worley3`].
#[inline]
pub fn worley3_f32<const N: usize>(p: [f32; 3], jitter: f32, style: i32, metric: i32) -> [f32; N] {
    const { assert!(N >= 1 && N <= 3) };
    #[cfg(target_arch = "x86_64")]
    {
        // `is_x86_feature_detected!` reads a cached bit set after the first call (one
        // relaxed atomic load).
        if std::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2 (checked above).
            return unsafe { avx2::worley3::<N>(p, jitter, style, metric) };
        }
        sse::worley3::<N>(p, jitter, style, metric)
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        noise::worley3::<f32, N>(p, jitter, style, metric)
    }
}

/// [`worley3_f32`] of four points (`p[axis][point]`, results `[feature][point]`), lane for
/// lane: with AVX2, points that share a cell and a jitter hash its 27 feature points once.
#[inline]
pub fn worley3_x4_f32<const N: usize>(
    p: [[f32; 4]; 3],
    jitter: [f32; 4],
    style: [i32; 4],
    metric: i32,
) -> [[f32; 4]; N] {
    const { assert!(N >= 1 && N <= 3) };
    #[cfg(target_arch = "x86_64")]
    {
        if std::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2 (checked above).
            return unsafe { avx2::worley3_x4::<N>(p, jitter, style, metric) };
        }
    }
    crate::fast::perlin::per_point(p, |l, q| worley3_f32::<N>(q, jitter[l], style[l], metric))
}

#[cfg(target_arch = "x86_64")]
mod sse {
    use core::arch::x86_64::*;

    use crate::hash::{self, hash3, hash_seed};
    use crate::noise::{WORLEY_CHEBYSHEV, WORLEY_EUCLIDEAN, WORLEY_MANHATTAN, WORLEY_STYLE_SOLID};

    pub(super) use crate::fast::perlin::floorfrac_f32;
    use crate::fast::simd::sse::{bits_to_01, bjfinal_rest, rotl, rotl16};

    /// The neighbour offsets `(x, y, z)` of the 27 cells in the scalar scan order (x outer,
    /// z inner), four per batch (`[batch][axis][lane]`); the 28th entry pads the last batch
    /// (its lane is masked).
    const fn scan_offsets() -> [[[i32; 4]; 3]; 7] {
        let mut t = [[[0i32; 4]; 3]; 7];
        let mut i = 0;
        while i < 27 {
            let (b, l) = (i / 4, i % 4);
            t[b][0][l] = (i / 9) as i32 - 1;
            t[b][1][l] = ((i / 3) % 3) as i32 - 1;
            t[b][2][l] = (i % 3) as i32 - 1;
            i += 1;
        }
        t
    }

    /// [`scan_offsets`], evaluated once.
    static OFFSETS: [[[i32; 4]; 3]; 7] = scan_offsets();

    /// `bjmix(a, b, c)` ([`crate::hash::bjmix`]) per lane, wrapping like the scalar code.
    #[inline(always)]
    fn bjmix(a: &mut __m128i, b: &mut __m128i, c: &mut __m128i) {
        // SAFETY: SSE2 is part of the x86_64 baseline; these intrinsics touch no memory.
        unsafe {
            *a = _mm_sub_epi32(*a, *c);
            *a = _mm_xor_si128(*a, rotl::<4, 28>(*c));
            *c = _mm_add_epi32(*c, *b);
            *b = _mm_sub_epi32(*b, *a);
            *b = _mm_xor_si128(*b, rotl::<6, 26>(*a));
            *a = _mm_add_epi32(*a, *c);
            *c = _mm_sub_epi32(*c, *b);
            *c = _mm_xor_si128(*c, rotl::<8, 24>(*b));
            *b = _mm_add_epi32(*b, *a);
            *a = _mm_sub_epi32(*a, *c);
            *a = _mm_xor_si128(*a, rotl16(*c));
            *c = _mm_add_epi32(*c, *b);
            *b = _mm_sub_epi32(*b, *a);
            *b = _mm_xor_si128(*b, rotl::<19, 13>(*a));
            *a = _mm_add_epi32(*a, *c);
            *c = _mm_sub_epi32(*c, *b);
            *c = _mm_xor_si128(*c, rotl::<4, 28>(*b));
            *b = _mm_add_epi32(*b, *a);
        }
    }

    /// `[bjfinal(a + k, b, c) for k = 0, 1, 2]` ([`crate::hash::bjfinal`]) per lane, as
    /// `cell_vec3_3` computes them. The first step (`c ^= b; c -= rotl(b, 14)`) does not
    /// involve `a`, nor does `rotl(c, 11)` of the second, so the three share them.
    #[inline(always)]
    fn bjfinal3(a: __m128i, b: __m128i, c: __m128i) -> [__m128i; 3] {
        // SAFETY: SSE2 is part of the x86_64 baseline; these intrinsics touch no memory.
        unsafe {
            let c = _mm_sub_epi32(_mm_xor_si128(c, b), rotl::<14, 18>(b));
            let rc = rotl::<11, 21>(c);
            let a0 = _mm_sub_epi32(_mm_xor_si128(a, c), rc);
            let a1 = _mm_add_epi32(a, _mm_set1_epi32(1));
            let a1 = _mm_sub_epi32(_mm_xor_si128(a1, c), rc);
            let a2 = _mm_add_epi32(a, _mm_set1_epi32(2));
            let a2 = _mm_sub_epi32(_mm_xor_si128(a2, c), rc);
            [
                bjfinal_rest(a0, b, c),
                bjfinal_rest(a1, b, c),
                bjfinal_rest(a2, b, c),
            ]
        }
    }

    /// `floor_i32(f32::from_i32(k))` per lane: the lattice key `cell_vec3_3` derives from
    /// the float cell coordinate the scalar loop builds.
    ///
    /// `cvtdq2ps` rounds to nearest even (the default MXCSR, which Rust assumes), exactly
    /// like `k as f32`. The result is an integer-valued float in `[-2^31, 2^31]` (rounding
    /// is monotonic and both ends are representable), so `floor` is the identity on it and
    /// `as i32` is exact except at `2^31`, which saturates to `i32::MAX`. `cvttps2dq` is
    /// exact on the same range and returns `0x8000_0000` at `2^31`; xoring those lanes with
    /// all ones turns that into `0x7fff_ffff`. (NaN and values below `-2^31` cannot occur.)
    #[inline(always)]
    pub(super) fn lattice_key(k: __m128i) -> __m128i {
        // SAFETY: SSE2 is part of the x86_64 baseline; these intrinsics touch no memory.
        unsafe {
            let f = _mm_cvtepi32_ps(k);
            let t = _mm_cvttps_epi32(f);
            let over = _mm_castps_si128(_mm_cmpge_ps(f, _mm_set1_ps(2_147_483_648.0)));
            _mm_xor_si128(t, over)
        }
    }

    /// `glsl_max(x, y)` ([`crate::real::glsl_max`]) per lane: `y` when `x` is NaN or
    /// `x < y`, else `x` (`maxps` differs when only `y` is NaN, so blend explicitly).
    #[inline(always)]
    fn glsl_max(x: __m128, y: __m128) -> __m128 {
        // SAFETY: SSE2 is part of the x86_64 baseline; these intrinsics touch no memory.
        unsafe {
            let take_y = _mm_or_ps(_mm_cmpunord_ps(x, x), _mm_cmplt_ps(x, y));
            _mm_or_ps(_mm_and_ps(take_y, y), _mm_andnot_ps(take_y, x))
        }
    }

    /// `f32::abs` per lane (clears the sign bit, NaN included).
    #[inline(always)]
    fn abs(x: __m128) -> __m128 {
        // SAFETY: SSE2 is part of the x86_64 baseline; these intrinsics touch no memory.
        unsafe { _mm_and_ps(x, _mm_castsi128_ps(_mm_set1_epi32(0x7fff_ffff))) }
    }

    /// The four lanes of `v`.
    #[inline(always)]
    fn lanes(v: __m128) -> [f32; 4] {
        let mut out = [0f32; 4];
        // SAFETY: SSE2 is part of the x86_64 baseline; `out` holds four f32 (unaligned store).
        unsafe { _mm_storeu_ps(out.as_mut_ptr(), v) };
        out
    }

    /// Loads four offsets.
    #[inline(always)]
    fn load(v: &[i32; 4]) -> __m128i {
        // SAFETY: SSE2 is part of the x86_64 baseline; `v` is 16 readable bytes (unaligned
        // load).
        unsafe { _mm_loadu_si128(v.as_ptr().cast()) }
    }

    /// One axis of the feature-point offsets of four cells from their hash `h`:
    /// `jittered` (`(o - 0.5) * jitter + 0.5`), `cellpos = float(offset) + off` and
    /// `diff = cellpos - local`, in the scalar order.
    #[inline(always)]
    fn axis_diff(h: __m128i, offset: __m128i, local: __m128, jitter: __m128) -> __m128 {
        // SAFETY: SSE2 is part of the x86_64 baseline; these intrinsics touch no memory.
        unsafe {
            let half = _mm_set1_ps(0.5);
            let o = bits_to_01(h);
            let off = _mm_add_ps(_mm_mul_ps(_mm_sub_ps(o, half), jitter), half);
            // `cvtdq2ps` of -1, 0, 1 is exact, as `f32::from_i32`.
            let cellpos = _mm_add_ps(_mm_cvtepi32_ps(offset), off);
            _mm_sub_ps(cellpos, local)
        }
    }

    /// The scan over the 27 cells with metric `M` (`WORLEY_MANHATTAN`, `WORLEY_CHEBYSHEV`,
    /// or anything else for the sum of squares): the sorted distances and `minpos`.
    ///
    /// (Plain code rather than `array::map`, whose closures are not reliably inlined.)
    #[inline(always)]
    fn scan<const N: usize, const M: i32>(
        c: [i32; 3],
        local: [f32; 3],
        jitter: f32,
    ) -> ([f32; N], [f32; 3]) {
        // SAFETY: SSE2 is part of the x86_64 baseline; these intrinsics touch no memory.
        let (seed, jit, cx, cy, cz, lx, ly, lz) = unsafe {
            (
                _mm_set1_epi32(hash_seed(4) as i32),
                _mm_set1_ps(jitter),
                _mm_set1_epi32(c[0]),
                _mm_set1_epi32(c[1]),
                _mm_set1_epi32(c[2]),
                _mm_set1_ps(local[0]),
                _mm_set1_ps(local[1]),
                _mm_set1_ps(local[2]),
            )
        };
        // The distances and offsets of all 28 lanes, and per lane position the `N` smallest
        // distances over the batches, with NaN, padding and everything above `1e6` replaced
        // by `1e6` (branch-free, so the batches overlap in the pipeline).
        // SAFETY: SSE2 is part of the x86_64 baseline; these intrinsics touch no memory.
        let big = unsafe { _mm_set1_ps(1e6) };
        let mut small = [big; N];
        let mut dists = [big; 7];
        let mut diffs = [[[0f32; 4]; 3]; 7];
        for (batch, offsets) in OFFSETS.iter().enumerate() {
            let (ox, oy, oz) = (load(&offsets[0]), load(&offsets[1]), load(&offsets[2]));
            // SAFETY: SSE2 is part of the x86_64 baseline; these intrinsics touch no memory.
            let (dist, dx, dy, dz) = unsafe {
                // cell_vec3_3 of the float cell `float(offset + c)` (wrapping add): 4-key
                // seed, one bjmix, then bjfinal(a + k, b, c) for the axes k = 0, 1, 2.
                let mut a = _mm_add_epi32(seed, lattice_key(_mm_add_epi32(ox, cx)));
                let mut b = _mm_add_epi32(seed, lattice_key(_mm_add_epi32(oy, cy)));
                let mut cc = _mm_add_epi32(seed, lattice_key(_mm_add_epi32(oz, cz)));
                bjmix(&mut a, &mut b, &mut cc);
                let [hx, hy, hz] = bjfinal3(a, b, cc);
                let dx = axis_diff(hx, ox, lx, jit);
                let dy = axis_diff(hy, oy, ly, jit);
                let dz = axis_diff(hz, oz, lz, jit);
                let dist = match M {
                    WORLEY_MANHATTAN => _mm_add_ps(_mm_add_ps(abs(dx), abs(dy)), abs(dz)),
                    WORLEY_CHEBYSHEV => glsl_max(glsl_max(abs(dx), abs(dy)), abs(dz)),
                    _ => _mm_add_ps(
                        _mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)),
                        _mm_mul_ps(dz, dz),
                    ),
                };
                (dist, dx, dy, dz)
            };
            // SAFETY: SSE2 is part of the x86_64 baseline; these intrinsics touch no memory.
            let clamped = unsafe {
                // `minps` returns its second operand when either is NaN.
                let clamped = _mm_min_ps(dist, big);
                if batch == 6 {
                    // Lanes 0..3 from `clamped`, the padding lane from `big`.
                    let keep = _mm_castsi128_ps(_mm_setr_epi32(-1, -1, -1, 0));
                    _mm_or_ps(_mm_and_ps(keep, clamped), _mm_andnot_ps(keep, big))
                } else {
                    clamped
                }
            };
            keep_smallest(&mut small, clamped);
            dists[batch] = dist;
            diffs[batch] = [lanes(dx), lanes(dy), lanes(dz)];
        }
        // Merge the lane positions (pairs, then neighbours): every lane then holds the `N`
        // smallest of all 27 cells.
        let mut other = [big; N];
        for k in 0..N {
            // SAFETY: SSE2 is part of the x86_64 baseline; these intrinsics touch no memory.
            other[k] = unsafe { _mm_shuffle_ps::<0b01_00_11_10>(small[k], small[k]) };
        }
        for &o in &other {
            keep_smallest(&mut small, o);
        }
        for k in 0..N {
            // SAFETY: SSE2 is part of the x86_64 baseline; these intrinsics touch no memory.
            other[k] = unsafe { _mm_shuffle_ps::<0b10_11_00_01>(small[k], small[k]) };
        }
        for &o in &other {
            keep_smallest(&mut small, o);
        }
        let mut sqdist = [1e6f32; N];
        for k in 0..N {
            // SAFETY: SSE2 is part of the x86_64 baseline; these intrinsics touch no memory.
            sqdist[k] = unsafe { _mm_cvtss_f32(small[k]) };
        }
        let minpos = first_nearest(&dists, small[0], sqdist[0], &diffs);
        (sqdist, minpos)
    }

    /// `minpos` of the scalar cascade, which sets it whenever a distance is strictly below
    /// the running minimum (which starts at 1e6): the offset of the first cell in scan
    /// order whose distance (in `dists`) equals the smallest one `min` (`nearest` in every
    /// lane), if that is below 1e6, else zero. (The padding lane is ignored.)
    #[inline(always)]
    fn first_nearest(
        dists: &[__m128; 7],
        nearest: __m128,
        min: f32,
        diffs: &[[[f32; 4]; 3]; 7],
    ) -> [f32; 3] {
        if min < 1e6 {
            let mut first = 0u32;
            for (batch, &dist) in dists.iter().enumerate() {
                // SAFETY: SSE2 is part of the x86_64 baseline; these intrinsics touch no
                // memory.
                let eq = unsafe { _mm_movemask_ps(_mm_cmpeq_ps(dist, nearest)) } as u32;
                first |= eq << (4 * batch);
            }
            let cell = (first & 0x07ff_ffff).trailing_zeros() as usize;
            let diff = &diffs[cell / 4];
            let l = cell % 4;
            [diff[0][l], diff[1][l], diff[2][l]]
        } else {
            [0.0; 3]
        }
    }

    /// Per lane, inserts `x` into the ascending `small` and drops the largest: `small`
    /// keeps the `N` smallest values seen, as the scalar cascade. No lane is NaN and
    /// distances are never `-0` (they are sums of squares or absolute values, or maxima
    /// of absolute values), so `minps` / `maxps` only select, and equal values have equal
    /// bits.
    #[inline(always)]
    fn keep_smallest<const N: usize>(small: &mut [__m128; N], mut x: __m128) {
        for s in small.iter_mut() {
            // SAFETY: SSE2 is part of the x86_64 baseline; these intrinsics touch no memory.
            unsafe {
                let lo = _mm_min_ps(*s, x);
                x = _mm_max_ps(*s, x);
                *s = lo;
            }
        }
    }

    /// [`crate::noise::worley3`] for f32 (one copy of the scan per metric kind).
    pub(super) fn worley3<const N: usize>(
        p: [f32; 3],
        jitter: f32,
        style: i32,
        metric: i32,
    ) -> [f32; N] {
        let (cx, lx) = floorfrac_f32(p[0]);
        let (cy, ly) = floorfrac_f32(p[1]);
        let (cz, lz) = floorfrac_f32(p[2]);
        let (c, local) = ([cx, cy, cz], [lx, ly, lz]);
        let (sqdist, minpos) = match metric {
            WORLEY_MANHATTAN => scan::<N, WORLEY_MANHATTAN>(c, local, jitter),
            WORLEY_CHEBYSHEV => scan::<N, WORLEY_CHEBYSHEV>(c, local, jitter),
            _ => scan::<N, WORLEY_EUCLIDEAN>(c, local, jitter),
        };
        finish(p, style, metric, sqdist, minpos)
    }

    /// The end of [`crate::noise::worley3`] after the scan: cell noise of the nearest
    /// feature point for the solid style, else the distances (square roots for the
    /// Euclidean metric).
    #[inline(always)]
    pub(super) fn finish<const N: usize>(
        p: [f32; 3],
        style: i32,
        metric: i32,
        sqdist: [f32; N],
        minpos: [f32; 3],
    ) -> [f32; N] {
        if style == WORLEY_STYLE_SOLID {
            // `noise::cell_float3(q)` / `noise::cell_vec3_3(q)`, with `floor_i32` as the
            // integer part of `floorfrac_f32` (equal for every f32, and no libm `floor`).
            let q = [minpos[0] + p[0], minpos[1] + p[1], minpos[2] + p[2]];
            let [x, y, z] = q.map(|v| floorfrac_f32(v).0);
            let mut out = [0f32; N];
            if N == 1 {
                out[0] = hash::bits_to_01::<f32>(hash3(x, y, z));
            } else {
                let s = hash_seed(4);
                let (mut a, mut b, mut c) = (
                    s.wrapping_add(x as u32),
                    s.wrapping_add(y as u32),
                    s.wrapping_add(z as u32),
                );
                hash::bjmix(&mut a, &mut b, &mut c);
                for (k, o) in out.iter_mut().enumerate() {
                    *o = hash::bits_to_01::<f32>(hash::bjfinal(a.wrapping_add(k as u32), b, c));
                }
            }
            out
        } else if metric == WORLEY_EUCLIDEAN {
            sqdist.map(f32::sqrt)
        } else {
            sqdist
        }
    }

    #[cfg(test)]
    mod tests {
        use super::*;
        use crate::fast::worley::tests::{floats, ints, Rng};

        fn lane_i(v: __m128i) -> [i32; 4] {
            let mut out = [0i32; 4];
            // SAFETY: SSE2 is part of the x86_64 baseline; `out` is 16 writable bytes.
            unsafe { _mm_storeu_si128(out.as_mut_ptr().cast(), v) };
            out
        }

        fn splat_i(x: i32) -> __m128i {
            // SAFETY: SSE2 is part of the x86_64 baseline; no memory is touched.
            unsafe { _mm_set1_epi32(x) }
        }

        fn splat_f(x: f32) -> __m128 {
            // SAFETY: SSE2 is part of the x86_64 baseline; no memory is touched.
            unsafe { _mm_set1_ps(x) }
        }

        #[test]
        fn floorfrac_matches_the_scalar_one() {
            let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
            for _ in 0..200_000 {
                let x = rng.coord();
                let (a, fa) = floorfrac_f32(x);
                let (b, fb) = crate::hash::floorfrac(x);
                assert!(
                    a == b && fa.to_bits() == fb.to_bits(),
                    "{x:e}: ({a}, {fa:e}) vs ({b}, {fb:e})"
                );
            }
        }

        #[test]
        fn lattice_key_and_bits_to_01_match_the_scalar_ones() {
            let mut rng = Rng(0x0bad_5eed_1234_5678);
            for h in ints(&mut rng) {
                let k = h as i32;
                let key = lane_i(lattice_key(splat_i(k)))[0];
                assert_eq!(key, crate::hash::floor_i32(k as f32), "lattice_key({k})");
                let f = lanes(bits_to_01(splat_i(k)))[0];
                let g = crate::hash::bits_to_01::<f32>(h);
                assert_eq!(
                    f.to_bits(),
                    g.to_bits(),
                    "bits_to_01({h:#x}): {f:e} vs {g:e}"
                );
            }
        }

        #[test]
        fn hashes_match_the_scalar_ones() {
            let mut rng = Rng(0x5151_7777_aaaa_0001);
            for _ in 0..50_000 {
                let [mut a, mut b, mut c] = [0, 1, 2].map(|_| (rng.next() >> 32) as u32);
                let [mut va, mut vb, mut vc] = [a, b, c].map(|x| splat_i(x as i32));
                bjmix(&mut va, &mut vb, &mut vc);
                crate::hash::bjmix(&mut a, &mut b, &mut c);
                let mixed = [va, vb, vc].map(|v| lane_i(v)[3] as u32);
                assert_eq!(mixed, [a, b, c]);
                for (k, h) in bjfinal3(va, vb, vc).into_iter().enumerate() {
                    let f = lane_i(h)[2] as u32;
                    assert_eq!(f, crate::hash::bjfinal(a.wrapping_add(k as u32), b, c));
                }
            }
        }

        #[test]
        fn glsl_max_and_abs_match_the_scalar_ones() {
            let vals = floats(&mut Rng(0x7777_1234_0000_ffff));
            for &x in &vals {
                let a = lanes(abs(splat_f(x)))[0];
                assert_eq!(a.to_bits(), x.abs().to_bits(), "abs({x:e})");
                for &y in &vals {
                    let m = lanes(glsl_max(splat_f(x), splat_f(y)))[0];
                    let s = crate::real::glsl_max(x, y);
                    assert_eq!(m.to_bits(), s.to_bits(), "glsl_max({x:e}, {y:e})");
                }
            }
        }
    }
}

/// Eight cells per AVX2 instruction: the 27 cells in four batches (the last five lanes of
/// the fourth are padding and masked). The scalar parts (`floorfrac`, the
/// finish) are the SSE2 path's.
#[cfg(target_arch = "x86_64")]
mod avx2 {
    use core::arch::x86_64::*;

    use super::sse::{self, floorfrac_f32};
    use crate::fast::perlin::{lane, per_point};
    use crate::fast::simd::avx2::{bjfinal_rest, rotl, rotl_bytes};
    use crate::hash::hash_seed;
    use crate::noise::{WORLEY_CHEBYSHEV, WORLEY_EUCLIDEAN, WORLEY_MANHATTAN};

    /// The neighbour index (offset + 1, in `0..=2`) of each cell per axis in the scalar scan
    /// order (x outer, z inner), eight per batch (`[batch][axis][lane]`); lanes 27..32 pad
    /// (index 0, masked).
    const fn scan_indices() -> [[[i32; 8]; 3]; 4] {
        let mut t = [[[0i32; 8]; 3]; 4];
        let mut i = 0;
        while i < 27 {
            let (b, l) = (i / 8, i % 8);
            t[b][0][l] = (i / 9) as i32;
            t[b][1][l] = ((i / 3) % 3) as i32;
            t[b][2][l] = (i % 3) as i32;
            i += 1;
        }
        t
    }

    /// The offsets `f32::from_i32(index - 1)` (exact: -1, 0 or 1) of [`scan_indices`].
    const fn scan_offsets() -> [[[f32; 8]; 3]; 4] {
        let idx = scan_indices();
        let mut t = [[[0f32; 8]; 3]; 4];
        let mut i = 0;
        while i < 4 * 3 * 8 {
            let (b, axis, l) = (i / 24, (i / 8) % 3, i % 8);
            t[b][axis][l] = (idx[b][axis][l] - 1) as f32;
            i += 1;
        }
        t
    }

    /// [`scan_indices`], evaluated once.
    static INDICES: [[[i32; 8]; 3]; 4] = scan_indices();

    /// [`scan_offsets`], evaluated once.
    static OFFSETS: [[[f32; 8]; 3]; 4] = scan_offsets();

    /// `bjmix(a, b, c)` ([`crate::hash::bjmix`]) per lane, wrapping like the scalar code.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn bjmix(a: &mut __m256i, b: &mut __m256i, c: &mut __m256i) {
        *a = _mm256_sub_epi32(*a, *c);
        *a = _mm256_xor_si256(*a, rotl::<4, 28>(*c));
        *c = _mm256_add_epi32(*c, *b);
        *b = _mm256_sub_epi32(*b, *a);
        *b = _mm256_xor_si256(*b, rotl::<6, 26>(*a));
        *a = _mm256_add_epi32(*a, *c);
        *c = _mm256_sub_epi32(*c, *b);
        *c = _mm256_xor_si256(*c, rotl_bytes::<1>(*b));
        *b = _mm256_add_epi32(*b, *a);
        *a = _mm256_sub_epi32(*a, *c);
        *a = _mm256_xor_si256(*a, rotl_bytes::<2>(*c));
        *c = _mm256_add_epi32(*c, *b);
        *b = _mm256_sub_epi32(*b, *a);
        *b = _mm256_xor_si256(*b, rotl::<19, 13>(*a));
        *a = _mm256_add_epi32(*a, *c);
        *c = _mm256_sub_epi32(*c, *b);
        *c = _mm256_xor_si256(*c, rotl::<4, 28>(*b));
        *b = _mm256_add_epi32(*b, *a);
    }

    /// `[bjfinal(a + k, b, c) for k = 0, 1, 2]` ([`crate::hash::bjfinal`]) per lane, sharing
    /// the steps that do not involve `a` (see the SSE2 `bjfinal3`).
    #[inline]
    #[target_feature(enable = "avx2")]
    fn bjfinal3(a: __m256i, b: __m256i, c: __m256i) -> [__m256i; 3] {
        let c = _mm256_sub_epi32(_mm256_xor_si256(c, b), rotl::<14, 18>(b));
        let rc = rotl::<11, 21>(c);
        let a0 = _mm256_sub_epi32(_mm256_xor_si256(a, c), rc);
        let a1 = _mm256_add_epi32(a, _mm256_set1_epi32(1));
        let a1 = _mm256_sub_epi32(_mm256_xor_si256(a1, c), rc);
        let a2 = _mm256_add_epi32(a, _mm256_set1_epi32(2));
        let a2 = _mm256_sub_epi32(_mm256_xor_si256(a2, c), rc);
        [
            bjfinal_rest(a0, b, c),
            bjfinal_rest(a1, b, c),
            bjfinal_rest(a2, b, c),
        ]
    }

    /// `bits_to_01::<f32>(h)` per lane: `(h as f32) / 4294967296.0`.
    ///
    /// The 16-bit halves are put in the mantissas of `2^23` (`lo`: `2^23 + h_lo`) and
    /// `2^39` (`hi`: `2^39 + h_hi * 2^16`), both exact. `hi - (2^39 + 2^23)` is
    /// `(h_hi - 128) * 2^16`, exact (at most 16 significant bits); adding `lo` gives the
    /// exact sum `h` rounded once to nearest even, which is `h as f32`. The scaling by
    /// `2^-32` is exact as in the SSE2 `bits_to_01`.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn bits_to_01(h: __m256i) -> __m256 {
        let lo = _mm256_blend_epi16::<0b1010_1010>(h, _mm256_set1_epi32(0x4b00_0000));
        let hi = _mm256_blend_epi16::<0b1010_1010>(
            _mm256_srli_epi32::<16>(h),
            _mm256_set1_epi32(0x5300_0000),
        );
        let hi = _mm256_sub_ps(
            _mm256_castsi256_ps(hi),
            _mm256_set1_ps(549_764_202_496.0), // 2^39 + 2^23
        );
        let f = _mm256_add_ps(hi, _mm256_castsi256_ps(lo));
        _mm256_mul_ps(f, _mm256_set1_ps(1.0 / 4_294_967_296.0))
    }

    /// `glsl_max(x, y)` ([`crate::real::glsl_max`]) per lane: `y` when `x` is NaN or
    /// `x < y`, else `x`.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn glsl_max(x: __m256, y: __m256) -> __m256 {
        // The ordered `<` is false when `y` is NaN, as the scalar `<`; `blendv` selects by
        // the sign bit of the all-ones / all-zeros mask.
        let take_y = _mm256_or_ps(
            _mm256_cmp_ps::<_CMP_UNORD_Q>(x, x),
            _mm256_cmp_ps::<_CMP_LT_OQ>(x, y),
        );
        _mm256_blendv_ps(x, y, take_y)
    }

    /// `f32::abs` per lane (clears the sign bit, NaN included).
    #[inline]
    #[target_feature(enable = "avx2")]
    fn abs(x: __m256) -> __m256 {
        _mm256_and_ps(x, _mm256_castsi256_ps(_mm256_set1_epi32(0x7fff_ffff)))
    }

    /// Loads eight i32.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn load_i(v: &[i32; 8]) -> __m256i {
        // SAFETY: `v` is 32 readable bytes (unaligned load).
        unsafe { _mm256_loadu_si256(v.as_ptr().cast()) }
    }

    /// Loads eight f32.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn load_f(v: &[f32; 8]) -> __m256 {
        // SAFETY: `v` is 32 readable bytes (unaligned load).
        unsafe { _mm256_loadu_ps(v.as_ptr()) }
    }

    /// The eight lanes of `v`.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn lanes(v: __m256) -> [f32; 8] {
        let mut out = [0f32; 8];
        // SAFETY: `out` is 32 writable bytes (unaligned store).
        unsafe { _mm256_storeu_ps(out.as_mut_ptr(), v) };
        out
    }

    /// `seed + floor_i32(f32::from_i32(ci + d))` for the neighbours `d = -1, 0, 1` in lanes
    /// 0..3 (wrapping adds, as the scalar code): the `cell_vec3_3` inputs of one axis, for
    /// [`_mm256_permutevar8x32_epi32`] to spread over the cells.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn neighbour_keys(ci: i32, seed: i32) -> __m256i {
        let k = _mm_setr_epi32(ci.wrapping_sub(1), ci, ci.wrapping_add(1), ci);
        let k = _mm_add_epi32(sse::lattice_key(k), _mm_set1_epi32(seed));
        _mm256_castsi128_si256(k)
    }

    /// One axis of the feature points of eight cells from their hash `h`: `jittered`
    /// (`(o - 0.5) * jitter + 0.5`) and `cellpos = float(offset) + off`, in the scalar
    /// order (the scan then takes `diff = cellpos - local`).
    #[inline]
    #[target_feature(enable = "avx2")]
    fn axis_point(h: __m256i, offset: __m256, jitter: __m256) -> __m256 {
        let half = _mm256_set1_ps(0.5);
        let o = bits_to_01(h);
        let off = _mm256_add_ps(_mm256_mul_ps(_mm256_sub_ps(o, half), jitter), half);
        _mm256_add_ps(offset, off)
    }

    /// The feature points (`cellpos`, relative to cell `c`) of the 27 cells around `c` in
    /// scan order, eight per batch (`[batch][axis]`; lanes 27..32 pad).
    #[inline]
    #[target_feature(enable = "avx2")]
    fn cell_points(c: [i32; 3], jitter: f32) -> [[__m256; 3]; 4] {
        let seed = hash_seed(4) as i32;
        let (kx, ky, kz) = (
            neighbour_keys(c[0], seed),
            neighbour_keys(c[1], seed),
            neighbour_keys(c[2], seed),
        );
        let jit = _mm256_set1_ps(jitter);
        let mut pts = [[_mm256_setzero_ps(); 3]; 4];
        for (batch, pt) in pts.iter_mut().enumerate() {
            let (idx, off) = (&INDICES[batch], &OFFSETS[batch]);
            // cell_vec3_3 of the float cell `float(offset + c)`: 4-key seed, one bjmix,
            // then bjfinal(a + k, b, c) for the axes k = 0, 1, 2.
            let mut a = _mm256_permutevar8x32_epi32(kx, load_i(&idx[0]));
            let mut b = _mm256_permutevar8x32_epi32(ky, load_i(&idx[1]));
            let mut cc = _mm256_permutevar8x32_epi32(kz, load_i(&idx[2]));
            bjmix(&mut a, &mut b, &mut cc);
            let [hx, hy, hz] = bjfinal3(a, b, cc);
            *pt = [
                axis_point(hx, load_f(&off[0]), jit),
                axis_point(hy, load_f(&off[1]), jit),
                axis_point(hz, load_f(&off[2]), jit),
            ];
        }
        pts
    }

    /// The scan over the 27 cells with metric `M` (as the SSE2 `scan`).
    #[inline]
    #[target_feature(enable = "avx2")]
    fn scan<const N: usize, const M: i32>(
        c: [i32; 3],
        local: [f32; 3],
        jitter: f32,
    ) -> ([f32; N], [f32; 3]) {
        let pts = cell_points(c, jitter);
        let (lx, ly, lz) = (
            _mm256_set1_ps(local[0]),
            _mm256_set1_ps(local[1]),
            _mm256_set1_ps(local[2]),
        );
        // The distances and offsets of all 32 lanes, and per lane position the `N` smallest
        // distances over the batches, with NaN, padding and everything above `1e6` replaced
        // by `1e6` (branch-free).
        let big = _mm256_set1_ps(1e6);
        let mut small = [big; N];
        let mut dists = [big; 4];
        let mut diffs = [[[0f32; 8]; 3]; 4];
        for (batch, pt) in pts.iter().enumerate() {
            let dx = _mm256_sub_ps(pt[0], lx);
            let dy = _mm256_sub_ps(pt[1], ly);
            let dz = _mm256_sub_ps(pt[2], lz);
            let dist = match M {
                WORLEY_MANHATTAN => _mm256_add_ps(_mm256_add_ps(abs(dx), abs(dy)), abs(dz)),
                WORLEY_CHEBYSHEV => glsl_max(glsl_max(abs(dx), abs(dy)), abs(dz)),
                _ => _mm256_add_ps(
                    _mm256_add_ps(_mm256_mul_ps(dx, dx), _mm256_mul_ps(dy, dy)),
                    _mm256_mul_ps(dz, dz),
                ),
            };
            // `minps` returns its second operand when either is NaN.
            let mut clamped = _mm256_min_ps(dist, big);
            if batch == 3 {
                clamped = _mm256_blend_ps::<0b0000_0111>(big, clamped);
            }
            keep_smallest(&mut small, clamped);
            dists[batch] = dist;
            diffs[batch] = [lanes(dx), lanes(dy), lanes(dz)];
        }
        // Merge the lane positions (halves, then pairs, then neighbours): every lane then
        // holds the `N` smallest of all 27 cells.
        let mut other = [big; N];
        for k in 0..N {
            other[k] = _mm256_permute2f128_ps::<0x01>(small[k], small[k]);
        }
        for &o in &other {
            keep_smallest(&mut small, o);
        }
        for k in 0..N {
            other[k] = _mm256_permute_ps::<0b01_00_11_10>(small[k]);
        }
        for &o in &other {
            keep_smallest(&mut small, o);
        }
        for k in 0..N {
            other[k] = _mm256_permute_ps::<0b10_11_00_01>(small[k]);
        }
        for &o in &other {
            keep_smallest(&mut small, o);
        }
        let mut sqdist = [1e6f32; N];
        for k in 0..N {
            sqdist[k] = _mm256_cvtss_f32(small[k]);
        }
        // The scalar cascade sets `minpos` whenever a distance is strictly below the
        // running minimum (which starts at 1e6): at the first cell in scan order with the
        // smallest distance, if that is below 1e6.
        let mut minpos = [0f32; 3];
        if sqdist[0] < 1e6 {
            let mut first = 0u32;
            for (batch, &dist) in dists.iter().enumerate() {
                let eq = _mm256_movemask_ps(_mm256_cmp_ps::<_CMP_EQ_OQ>(dist, small[0])) as u32;
                first |= eq << (8 * batch);
            }
            let cell = (first & 0x07ff_ffff).trailing_zeros() as usize;
            let (batch, l) = (cell / 8, cell % 8);
            let diff = &diffs[batch];
            minpos = [diff[0][l], diff[1][l], diff[2][l]];
        }
        (sqdist, minpos)
    }

    /// [`crate::noise::worley3`] of four points (`p[axis][point]`), lane for lane. When
    /// the four share a cell and a jitter, the 27 feature points are hashed once and each
    /// point runs the scalar scan's strict-`<` insertion cascade on them, four points per
    /// instruction; otherwise each point takes [`worley3`].
    ///
    /// # Safety
    ///
    /// The CPU must support AVX2.
    #[target_feature(enable = "avx2")]
    pub(super) unsafe fn worley3_x4<const N: usize>(
        p: [[f32; 4]; 3],
        jitter: [f32; 4],
        style: [i32; 4],
        metric: i32,
    ) -> [[f32; 4]; N] {
        let mut cells = [[0i32; 3]; 4];
        let mut local = [[0f32; 4]; 3];
        for l in 0..4 {
            for a in 0..3 {
                let (i, f) = floorfrac_f32(p[a][l]);
                cells[l][a] = i;
                local[a][l] = f;
            }
        }
        let shared =
            (1..4).all(|l| cells[l] == cells[0] && jitter[l].to_bits() == jitter[0].to_bits());
        if !shared {
            // SAFETY: the CPU has AVX2 (this function's contract).
            return per_point(p, |l, q| unsafe {
                worley3::<N>(q, jitter[l], style[l], metric)
            });
        }
        let pts = cell_points(cells[0], jitter[0]);
        let (sqdist, minpos) = match metric {
            WORLEY_MANHATTAN => scan_x4::<N, WORLEY_MANHATTAN>(&pts, &local),
            WORLEY_CHEBYSHEV => scan_x4::<N, WORLEY_CHEBYSHEV>(&pts, &local),
            _ => scan_x4::<N, WORLEY_EUCLIDEAN>(&pts, &local),
        };
        per_point(p, |l, q| {
            sse::finish(q, style[l], metric, lane(&sqdist, l), lane(&minpos, l))
        })
    }

    /// The scalar scan of [`crate::noise::worley3`] over the feature points `pts` of one
    /// cell, for four points' offsets `local` in it (`[axis][point]`), with metric `M`:
    /// the `N` smallest distances and the offset of the nearest, per point.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn scan_x4<const N: usize, const M: i32>(
        pts: &[[__m256; 3]; 4],
        local: &[[f32; 4]; 3],
    ) -> ([[f32; 4]; N], [[f32; 4]; 3]) {
        let mut flat = [[[0f32; 8]; 3]; 4];
        for (f, v) in flat.iter_mut().zip(pts) {
            *f = [lanes(v[0]), lanes(v[1]), lanes(v[2])];
        }
        // SAFETY: each array holds four f32 (unaligned loads).
        let (lx, ly, lz) = unsafe {
            (
                _mm_loadu_ps(local[0].as_ptr()),
                _mm_loadu_ps(local[1].as_ptr()),
                _mm_loadu_ps(local[2].as_ptr()),
            )
        };
        let abs = |x: __m128| _mm_and_ps(x, _mm_castsi128_ps(_mm_set1_epi32(0x7fff_ffff)));
        // `glsl_max(x, y)`: `y` when `x` is NaN or `x < y`.
        let max = |x: __m128, y: __m128| {
            let take_y = _mm_or_ps(_mm_cmpunord_ps(x, x), _mm_cmplt_ps(x, y));
            _mm_blendv_ps(x, y, take_y)
        };
        let mut d = [_mm_set1_ps(1e6); N];
        let mut minpos = [_mm_setzero_ps(); 3];
        for i in 0..27 {
            let (b, l) = (i / 8, i % 8);
            let dx = _mm_sub_ps(_mm_set1_ps(flat[b][0][l]), lx);
            let dy = _mm_sub_ps(_mm_set1_ps(flat[b][1][l]), ly);
            let dz = _mm_sub_ps(_mm_set1_ps(flat[b][2][l]), lz);
            let dist = match M {
                WORLEY_MANHATTAN => _mm_add_ps(_mm_add_ps(abs(dx), abs(dy)), abs(dz)),
                WORLEY_CHEBYSHEV => max(max(abs(dx), abs(dy)), abs(dz)),
                _ => _mm_add_ps(
                    _mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)),
                    _mm_mul_ps(dz, dz),
                ),
            };
            // The cascade: `dist` goes before the first `d[k]` it is strictly below (an
            // ordered `<`: never for NaN), the later ones move down. `d` stays sorted and
            // free of NaN, so `lt[k - 1]` implies `lt[k]`.
            let lt: [__m128; N] = core::array::from_fn(|k| _mm_cmplt_ps(dist, d[k]));
            for k in (1..N).rev() {
                d[k] = _mm_blendv_ps(d[k], _mm_blendv_ps(dist, d[k - 1], lt[k - 1]), lt[k]);
            }
            d[0] = _mm_blendv_ps(d[0], dist, lt[0]);
            minpos = [
                _mm_blendv_ps(minpos[0], dx, lt[0]),
                _mm_blendv_ps(minpos[1], dy, lt[0]),
                _mm_blendv_ps(minpos[2], dz, lt[0]),
            ];
        }
        let four = |v: __m128| {
            let mut o = [0f32; 4];
            // SAFETY: `o` holds four f32 (unaligned store).
            unsafe { _mm_storeu_ps(o.as_mut_ptr(), v) };
            o
        };
        (
            core::array::from_fn(|k| four(d[k])),
            [four(minpos[0]), four(minpos[1]), four(minpos[2])],
        )
    }

    /// The SSE2 `keep_smallest` for eight lanes.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn keep_smallest<const N: usize>(small: &mut [__m256; N], mut x: __m256) {
        for s in small.iter_mut() {
            let lo = _mm256_min_ps(*s, x);
            x = _mm256_max_ps(*s, x);
            *s = lo;
        }
    }

    /// [`crate::noise::worley3`] for f32, eight cells per instruction.
    ///
    /// # Safety
    ///
    /// The CPU must support AVX2.
    #[target_feature(enable = "avx2")]
    pub(super) unsafe fn worley3<const N: usize>(
        p: [f32; 3],
        jitter: f32,
        style: i32,
        metric: i32,
    ) -> [f32; N] {
        let (cx, lx) = floorfrac_f32(p[0]);
        let (cy, ly) = floorfrac_f32(p[1]);
        let (cz, lz) = floorfrac_f32(p[2]);
        let (c, local) = ([cx, cy, cz], [lx, ly, lz]);
        let (sqdist, minpos) = match metric {
            WORLEY_MANHATTAN => scan::<N, WORLEY_MANHATTAN>(c, local, jitter),
            WORLEY_CHEBYSHEV => scan::<N, WORLEY_CHEBYSHEV>(c, local, jitter),
            _ => scan::<N, WORLEY_EUCLIDEAN>(c, local, jitter),
        };
        sse::finish(p, style, metric, sqdist, minpos)
    }

    #[cfg(test)]
    mod tests {
        use super::*;
        use crate::fast::worley::tests::{floats, has_avx2, ints, Rng};

        #[target_feature(enable = "avx2")]
        fn lane_i(v: __m256i) -> [i32; 8] {
            let mut out = [0i32; 8];
            // SAFETY: `out` is 32 writable bytes (unaligned store).
            unsafe { _mm256_storeu_si256(out.as_mut_ptr().cast(), v) };
            out
        }

        /// Eight different values, so a lane mix-up shows.
        #[target_feature(enable = "avx2")]
        fn load_u(v: [u32; 8]) -> __m256i {
            load_i(&v.map(|x| x as i32))
        }

        #[target_feature(enable = "avx2")]
        fn rotations_bits_to_01_and_keys() -> usize {
            let mut rng = Rng(0x0bad_5eed_8765_4321);
            let vals = ints(&mut rng);
            let mut n = 0;
            for chunk in vals.chunks_exact(8) {
                let h: [u32; 8] = chunk.try_into().unwrap();
                let v = load_u(h);
                let f = lanes(bits_to_01(v));
                let r = [
                    lane_i(rotl_bytes::<1>(v)),
                    lane_i(rotl_bytes::<2>(v)),
                    lane_i(rotl_bytes::<3>(v)),
                ];
                for l in 0..8 {
                    let g = crate::hash::bits_to_01::<f32>(h[l]);
                    assert_eq!(f[l].to_bits(), g.to_bits(), "bits_to_01({:#x})", h[l]);
                    for (k, r) in r.iter().enumerate() {
                        let want = h[l].rotate_left(8 * (k as u32 + 1));
                        assert_eq!(r[l] as u32, want, "rotl({:#x}, {})", h[l], 8 * (k + 1));
                    }
                    n += 1;
                }
            }
            for &h in &vals {
                let ci = h as i32;
                let seed = hash_seed(4);
                let k = lane_i(neighbour_keys(ci, seed as i32));
                for d in 0..3 {
                    let cell = ci.wrapping_add(d - 1) as f32;
                    let want = seed.wrapping_add(crate::hash::floor_i32(cell) as u32);
                    assert_eq!(k[d as usize] as u32, want, "neighbour_keys({ci})[{d}]");
                }
            }
            n
        }

        #[test]
        fn rotations_bits_to_01_and_keys_match_the_scalar_ones() {
            if has_avx2("rotations_bits_to_01_and_keys_match_the_scalar_ones") {
                // SAFETY: the CPU has AVX2.
                let n = unsafe { rotations_bits_to_01_and_keys() };
                println!("avx2 bits_to_01 / rotations: {n} values");
            }
        }

        #[target_feature(enable = "avx2")]
        fn hashes() {
            let mut rng = Rng(0x5151_7777_aaaa_0002);
            for _ in 0..10_000 {
                let mut abc = [[0u32; 8]; 3];
                for x in abc.iter_mut().flatten() {
                    *x = (rng.next() >> 32) as u32;
                }
                let [mut va, mut vb, mut vc] = abc.map(|v| load_u(v));
                bjmix(&mut va, &mut vb, &mut vc);
                let h = bjfinal3(va, vb, vc).map(|v| lane_i(v));
                let [va, vb, vc] = [va, vb, vc].map(|v| lane_i(v));
                for l in 0..8 {
                    let [mut a, mut b, mut c] = [abc[0][l], abc[1][l], abc[2][l]];
                    crate::hash::bjmix(&mut a, &mut b, &mut c);
                    assert_eq!([va[l], vb[l], vc[l]].map(|x| x as u32), [a, b, c]);
                    for (k, h) in h.iter().enumerate() {
                        let want = crate::hash::bjfinal(a.wrapping_add(k as u32), b, c);
                        assert_eq!(h[l] as u32, want);
                    }
                }
            }
        }

        #[test]
        fn hashes_match_the_scalar_ones() {
            if has_avx2("avx2 hashes_match_the_scalar_ones") {
                // SAFETY: the CPU has AVX2.
                unsafe { hashes() };
            }
        }

        #[target_feature(enable = "avx2")]
        fn glsl_max_and_abs() {
            let vals = floats(&mut Rng(0x7777_1234_0000_fffe));
            for &x in &vals {
                let a = lanes(abs(_mm256_set1_ps(x)))[5];
                assert_eq!(a.to_bits(), x.abs().to_bits(), "abs({x:e})");
                for &y in &vals {
                    let m = lanes(glsl_max(_mm256_set1_ps(x), _mm256_set1_ps(y)))[6];
                    let s = crate::real::glsl_max(x, y);
                    assert_eq!(m.to_bits(), s.to_bits(), "glsl_max({x:e}, {y:e})");
                }
            }
        }

        #[test]
        fn glsl_max_and_abs_match_the_scalar_ones() {
            if has_avx2("avx2 glsl_max_and_abs_match_the_scalar_ones") {
                // SAFETY: the CPU has AVX2.
                unsafe { glsl_max_and_abs() };
            }
        }
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::noise;

    /// Same bits, or both NaN.
    fn same(a: f32, b: f32) -> bool {
        a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
    }

    /// xorshift64*: deterministic, no dependency.
    pub(crate) struct Rng(pub(crate) u64);

    impl Rng {
        pub(crate) fn next(&mut self) -> u64 {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
        }

        fn pick<T: Copy>(&mut self, xs: &[T]) -> T {
            xs[(self.next() >> 33) as usize % xs.len()]
        }

        /// Uniform in `[-scale, scale)`.
        fn uniform(&mut self, scale: f32) -> f32 {
            ((self.next() >> 40) as f32 / 16_777_216.0 - 0.5) * 2.0 * scale
        }

        /// A coordinate: special values, integers and half-integers (distance ties), the
        /// edges of the i32 lattice, random bit patterns, and uniform values at several
        /// scales.
        pub(crate) fn coord(&mut self) -> f32 {
            const SPECIAL: [f32; 22] = [
                0.0,
                -0.0,
                0.5,
                -0.5,
                1.0,
                -1.0,
                1e-45,
                -1e-45,
                1.1e-38,
                -3e-39,
                f32::INFINITY,
                f32::NEG_INFINITY,
                f32::NAN,
                f32::MAX,
                f32::MIN,
                2_147_483_648.0,
                -2_147_483_648.0,
                2_147_483_520.0,
                -2_147_483_904.0,
                4_294_967_296.0,
                16_777_217.0,
                -8_388_607.5,
            ];
            let r = self.next();
            match r % 10 {
                0 => SPECIAL[(r >> 8) as usize % SPECIAL.len()],
                1 => f32::from_bits((r >> 16) as u32),
                // Integers and half-integers: with jitter 0 many cells tie exactly.
                2 => ((r >> 20) % 64) as f32 * 0.5 - 16.0,
                // Within a few hundred ulps of +-2^31 (the saturation edge).
                3 => {
                    let e = f32::from_bits(0x4f00_0000 + ((r >> 20) % 512) as u32 - 256);
                    if r & (1 << 10) != 0 {
                        -e
                    } else {
                        e
                    }
                }
                _ => {
                    let scale = [1e-3f32, 1.0, 10.0, 1e3, 1e5, 1e7][(r >> 8) as usize % 6];
                    self.uniform(scale)
                }
            }
        }

        fn jitter(&mut self) -> f32 {
            let r = self.next();
            match r % 12 {
                0 => 0.0,
                1 | 2 => 1.0,
                3 => 0.5,
                4 => 10.0,
                5 => -1.0,
                6 => f32::NAN,
                7 => f32::INFINITY,
                8 => f32::NEG_INFINITY,
                9 => f32::from_bits((r >> 16) as u32),
                10 => self.pick(&[-0.0, 1e-45, 3e38, -1e30, 1e-30]),
                _ => self.uniform(2.0),
            }
        }
    }

    /// The integer values the helpers are checked on: the ends of the range, around
    /// 0, 2^24 (where f32 rounding starts) and 2^31, and random ones.
    pub(crate) fn ints(rng: &mut Rng) -> Vec<u32> {
        let mut v = Vec::new();
        for centre in [
            0u32,
            1 << 24,
            1 << 31,
            3 << 30,
            1 << 30,
            0u32.wrapping_sub(1 << 24),
        ] {
            for d in 0..600u32 {
                v.push(centre.wrapping_add(d).wrapping_sub(300));
            }
        }
        v.extend((0..100_000).map(|_| (rng.next() >> 32) as u32));
        v
    }

    /// The float values the lane helpers are checked on: signed zeros, subnormals,
    /// infinities, NaNs (both signs and a signalling one), and random coordinates.
    pub(crate) fn floats(rng: &mut Rng) -> Vec<f32> {
        let mut vals = vec![
            0.0,
            -0.0,
            1.0,
            -1.0,
            1e-45,
            -1e-45,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::NAN,
            -f32::NAN,
            f32::from_bits(0x7f80_0001),
            f32::MAX,
        ];
        vals.extend((0..200).map(|_| rng.coord()));
        vals
    }

    /// Whether the AVX2 path can be run here (printed once per test that needs it).
    pub(crate) fn has_avx2(test: &str) -> bool {
        #[cfg(target_arch = "x86_64")]
        let yes = std::is_x86_feature_detected!("avx2");
        #[cfg(not(target_arch = "x86_64"))]
        let yes = false;
        if !yes {
            println!("{test}: this CPU has no AVX2, the AVX2 path is NOT compared");
        }
        yes
    }

    /// Comparisons made: through the dispatcher ([`worley3_f32`]), the SSE2 path and the
    /// AVX2 path, each against the scalar function.
    #[derive(Default)]
    struct Counts {
        dispatch: usize,
        sse2: usize,
        avx2: usize,
    }

    impl Counts {
        fn report(&self) -> String {
            format!(
                "{} via the dispatcher, {} via SSE2, {} via AVX2",
                self.dispatch, self.sse2, self.avx2
            )
        }
    }

    /// Compares one input for `N` features through every path.
    fn check<const N: usize>(
        n: &mut Counts,
        avx2: bool,
        p: [f32; 3],
        jitter: f32,
        style: i32,
        metric: i32,
    ) {
        let b = noise::worley3::<f32, N>(p, jitter, style, metric);
        let cmp = |path: &str, a: [f32; N]| {
            assert!(
                a.iter().zip(&b).all(|(x, y)| same(*x, *y)),
                "worley3::<{N}>({p:?}, jitter {jitter:e}, style {style}, metric {metric}): \
                 {path} {a:?}, scalar {b:?}"
            );
        };
        cmp("dispatch", worley3_f32::<N>(p, jitter, style, metric));
        n.dispatch += 1;
        #[cfg(target_arch = "x86_64")]
        {
            cmp("SSE2", sse::worley3::<N>(p, jitter, style, metric));
            n.sse2 += 1;
            if avx2 {
                // SAFETY: the caller checked that the CPU has AVX2.
                cmp("AVX2", unsafe {
                    avx2::worley3::<N>(p, jitter, style, metric)
                });
                n.avx2 += 1;
            }
        }
        #[cfg(not(target_arch = "x86_64"))]
        let _ = avx2;
    }

    fn check_all_n(n: &mut Counts, avx2: bool, p: [f32; 3], jitter: f32, style: i32, metric: i32) {
        check::<1>(n, avx2, p, jitter, style, metric);
        check::<2>(n, avx2, p, jitter, style, metric);
        check::<3>(n, avx2, p, jitter, style, metric);
    }

    const STYLES: [i32; 4] = [0, 1, 2, -1];
    const METRICS: [i32; 7] = [0, 1, 2, 3, 7, -1, i32::MIN];

    #[test]
    fn worley3_matches_the_scalar_one_on_random_inputs() {
        let avx2 = has_avx2("worley3_matches_the_scalar_one_on_random_inputs");
        let mut rng = Rng(0x1234_5678_9abc_def1);
        let inputs = 200_000;
        let mut n = Counts::default();
        for _ in 0..inputs {
            let p = [rng.coord(), rng.coord(), rng.coord()];
            let jitter = rng.jitter();
            let style = rng.pick(&STYLES);
            let metric = rng.pick(&METRICS);
            check_all_n(&mut n, avx2, p, jitter, style, metric);
        }
        println!(
            "worley3_f32: {inputs} random inputs, comparisons (N = 1, 2, 3): {}",
            n.report()
        );
    }

    /// Every jitter / style / metric combination on points where distances tie (lattice
    /// points and half-points with jitter 0 put the feature points at the cell centres), so
    /// the first cell in scan order must win, and on points near the lattice edges.
    #[test]
    fn worley3_matches_the_scalar_one_on_ties_and_edges() {
        const JITTERS: [f32; 9] = [
            0.0,
            1.0,
            0.5,
            10.0,
            -1.0,
            f32::NAN,
            f32::INFINITY,
            -0.0,
            0.75,
        ];
        let coords = [
            0.0,
            -0.0,
            0.5,
            -0.5,
            1.0,
            -3.0,
            2.5,
            1e-45,
            2_147_483_520.0,
            -2_147_483_648.0,
            2_147_483_648.0,
            f32::NAN,
            f32::NEG_INFINITY,
        ];
        let avx2 = has_avx2("worley3_matches_the_scalar_one_on_ties_and_edges");
        let mut n = Counts::default();
        for &x in &coords {
            for &y in &coords[..7] {
                for &z in &coords[..5] {
                    for &jitter in &JITTERS {
                        for &style in &STYLES[..2] {
                            for &metric in &METRICS[..5] {
                                check_all_n(&mut n, avx2, [x, y, z], jitter, style, metric);
                            }
                        }
                    }
                }
            }
        }
        println!("worley3_f32: tie/edge comparisons: {}", n.report());
    }
}
