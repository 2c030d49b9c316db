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

    /// [`crate::noise::gradient3`] per lane, on the float bits.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn gradient3(hash: __m256i, x: __m256i, y: __m256i, z: __m256i) -> __m256 {
        let h = _mm256_and_si256(hash, _mm256_set1_epi32(15));
        let lt8 = _mm256_cmpgt_epi32(_mm256_set1_epi32(8), h);
        let lt4 = _mm256_cmpgt_epi32(_mm256_set1_epi32(4), h);
        let is12or14 = _mm256_or_si256(
            _mm256_cmpeq_epi32(h, _mm256_set1_epi32(12)),
            _mm256_cmpeq_epi32(h, _mm256_set1_epi32(14)),
        );
        let u = blend(lt8, y, x);
        let v = blend(lt4, blend(is12or14, z, x), y);
        let sign = _mm256_set1_epi32(i32::MIN);
        let one = _mm256_set1_epi32(1);
        let two = _mm256_set1_epi32(2);
        let neg_u = _mm256_cmpeq_epi32(_mm256_and_si256(h, one), one);
        let neg_v = _mm256_cmpeq_epi32(_mm256_and_si256(h, two), two);
        let u = _mm256_xor_si256(u, _mm256_and_si256(neg_u, sign));
        let v = _mm256_xor_si256(v, _mm256_and_si256(neg_v, sign));
        _mm256_add_ps(_mm256_castsi256_ps(u), _mm256_castsi256_ps(v))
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
            let byte = _mm256_set1_epi32(0xFF);
            gk[0] = gradient3(_mm256_and_si256(h, byte), ox, oy, oz);
            gk[1] = gradient3(
                _mm256_and_si256(_mm256_srli_epi32::<8>(h), byte),
                ox,
                oy,
                oz,
            );
            gk[2] = gradient3(
                _mm256_and_si256(_mm256_srli_epi32::<16>(h), byte),
                ox,
                oy,
                oz,
            );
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
