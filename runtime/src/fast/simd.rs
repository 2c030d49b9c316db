//! The SIMD hash steps (Bob Jenkins' lookup3 `bjfinal`, rotations) shared by the fast
//! Perlin and Worley paths: the scalar integer operations of [`crate::hash`], lane for lane.

/// SSE2 (the x86_64 baseline).
#[cfg(target_arch = "x86_64")]
pub(crate) mod sse {
    use core::arch::x86_64::*;

    /// `x.rotate_left(K)` per lane (`R == 32 - K`).
    #[inline(always)]
    pub(crate) fn rotl<const K: i32, const R: i32>(x: __m128i) -> __m128i {
        // SAFETY: SSE2 is part of the x86_64 baseline; these intrinsics touch no memory.
        unsafe { _mm_or_si128(_mm_slli_epi32::<K>(x), _mm_srli_epi32::<R>(x)) }
    }

    /// `x.rotate_left(16)` per lane: swapping the 16-bit halves of each 32-bit lane is two
    /// shuffles instead of two shifts and an or.
    #[inline(always)]
    pub(crate) fn rotl16(x: __m128i) -> __m128i {
        // SAFETY: SSE2 is part of the x86_64 baseline; these intrinsics touch no memory.
        unsafe { _mm_shufflehi_epi16::<0b10_11_00_01>(_mm_shufflelo_epi16::<0b10_11_00_01>(x)) }
    }

    /// [`crate::hash::bjfinal`] per lane.
    #[inline(always)]
    pub(crate) fn bjfinal(mut a: __m128i, b: __m128i, mut c: __m128i) -> __m128i {
        // SAFETY: SSE2 is part of the x86_64 baseline; these intrinsics touch no memory.
        unsafe {
            c = _mm_xor_si128(c, b);
            c = _mm_sub_epi32(c, rotl::<14, 18>(b));
            a = _mm_xor_si128(a, c);
            a = _mm_sub_epi32(a, rotl::<11, 21>(c));
        }
        bjfinal_rest(a, b, c)
    }

    /// The steps of `bjfinal` after the second (`a ^= c; a -= rotl(c, 11)`); returns `c`.
    #[inline(always)]
    pub(crate) fn bjfinal_rest(mut a: __m128i, mut b: __m128i, mut c: __m128i) -> __m128i {
        // SAFETY: SSE2 is part of the x86_64 baseline; these intrinsics touch no memory.
        unsafe {
            b = _mm_xor_si128(b, a);
            b = _mm_sub_epi32(b, rotl::<25, 7>(a));
            c = _mm_xor_si128(c, b);
            c = _mm_sub_epi32(c, rotl16(b));
            a = _mm_xor_si128(a, c);
            a = _mm_sub_epi32(a, rotl::<4, 28>(c));
            b = _mm_xor_si128(b, a);
            b = _mm_sub_epi32(b, rotl::<14, 18>(a));
            c = _mm_xor_si128(c, b);
            c = _mm_sub_epi32(c, rotl::<24, 8>(b));
        }
        c
    }

    /// [`crate::hash::floor_i32`] per lane: `floor(x)` as an integer, saturating (NaN
    /// gives 0, values at or above 2^31 `i32::MAX`, below -2^31 `i32::MIN`), without a
    /// libm `floor` call.
    ///
    /// In range the truncation is exact, and one less where it is above `x` (negative
    /// non-integers), as [`crate::fast::perlin::floorfrac_f32`].
    #[inline(always)]
    pub(crate) fn floor_i32(x: __m128) -> __m128i {
        // SAFETY: SSE2 is part of the x86_64 baseline; these intrinsics touch no memory.
        unsafe {
            let hi = _mm_set1_ps(2_147_483_648.0);
            let in_range = _mm_castps_si128(_mm_and_ps(
                _mm_cmpge_ps(x, _mm_set1_ps(-2_147_483_648.0)),
                _mm_cmplt_ps(x, hi),
            ));
            let t = _mm_cvttps_epi32(x);
            // `t - 1` where the truncation is above x (the mask is -1).
            let above = _mm_castps_si128(_mm_cmpgt_ps(_mm_cvtepi32_ps(t), x));
            let i_in = _mm_add_epi32(t, above);
            let big = _mm_castps_si128(_mm_cmpge_ps(x, hi));
            let nan = _mm_castps_si128(_mm_cmpunord_ps(x, x));
            let sat = _mm_or_si128(
                _mm_and_si128(big, _mm_set1_epi32(i32::MAX)),
                _mm_andnot_si128(big, _mm_set1_epi32(i32::MIN)),
            );
            let sat = _mm_andnot_si128(nan, sat);
            _mm_or_si128(
                _mm_and_si128(in_range, i_in),
                _mm_andnot_si128(in_range, sat),
            )
        }
    }

    /// `bits_to_01::<f32>(h)` per lane: `(h as f32) / 4294967296.0`.
    ///
    /// `h as f32` rounds the full 32-bit value to nearest even. The two 16-bit halves
    /// convert exactly, `hi * 65536` is exact (16 significant bits), and the one rounding is
    /// the final addition of the exact parts, whose exact sum is `h`: so the sum is
    /// `h as f32`. `f32::from_u32(0xffff_ffff)` is `2^32`, and dividing by a power of two
    /// is exact unless the quotient is subnormal; it is 0 or at least `2^-32`, so the
    /// division equals the exact multiplication by `2^-32`.
    #[inline(always)]
    pub(crate) fn bits_to_01(h: __m128i) -> __m128 {
        // SAFETY: SSE2 is part of the x86_64 baseline; these intrinsics touch no memory.
        unsafe {
            let hi = _mm_cvtepi32_ps(_mm_srli_epi32::<16>(h));
            let lo = _mm_cvtepi32_ps(_mm_and_si128(h, _mm_set1_epi32(0xffff)));
            let f = _mm_add_ps(_mm_mul_ps(hi, _mm_set1_ps(65536.0)), lo);
            _mm_mul_ps(f, _mm_set1_ps(1.0 / 4_294_967_296.0))
        }
    }

    /// [`crate::noise::cell_float2`] per lane (the `cellnoise2d` node).
    #[inline(always)]
    pub(crate) fn cell_float2(x: __m128, y: __m128) -> __m128 {
        // SAFETY: SSE2 is part of the x86_64 baseline; these intrinsics touch no memory.
        unsafe {
            let s = _mm_set1_epi32(crate::hash::hash_seed(2) as i32);
            let a = _mm_add_epi32(s, floor_i32(x));
            let b = _mm_add_epi32(s, floor_i32(y));
            bits_to_01(bjfinal(a, b, s))
        }
    }

    /// [`crate::noise::cell_float3`] per lane (the `cellnoise3d` node).
    #[inline(always)]
    pub(crate) fn cell_float3(x: __m128, y: __m128, z: __m128) -> __m128 {
        // SAFETY: SSE2 is part of the x86_64 baseline; these intrinsics touch no memory.
        unsafe {
            let s = _mm_set1_epi32(crate::hash::hash_seed(3) as i32);
            let a = _mm_add_epi32(s, floor_i32(x));
            let b = _mm_add_epi32(s, floor_i32(y));
            let c = _mm_add_epi32(s, floor_i32(z));
            bits_to_01(bjfinal(a, b, c))
        }
    }
}

/// AVX2 (detected at run time by the callers).
#[cfg(target_arch = "x86_64")]
pub(crate) mod avx2 {
    use core::arch::x86_64::*;

    /// `x.rotate_left(K)` per lane (`R == 32 - K`).
    #[inline]
    #[target_feature(enable = "avx2")]
    pub(crate) fn rotl<const K: i32, const R: i32>(x: __m256i) -> __m256i {
        _mm256_or_si256(_mm256_slli_epi32::<K>(x), _mm256_srli_epi32::<R>(x))
    }

    /// `x.rotate_left(8 * K)` per lane for `K` in 1..=3: one byte shuffle (`vpshufb`;
    /// destination byte `j` of each lane takes source byte `(j - K) mod 4`).
    #[inline]
    #[target_feature(enable = "avx2")]
    pub(crate) fn rotl_bytes<const K: i8>(x: __m256i) -> __m256i {
        let i = |j: i8| (j & !3) | ((j - K) & 3);
        #[rustfmt::skip]
        let ctl = _mm256_setr_epi8(
            i(0), i(1), i(2), i(3), i(4), i(5), i(6), i(7),
            i(8), i(9), i(10), i(11), i(12), i(13), i(14), i(15),
            i(0), i(1), i(2), i(3), i(4), i(5), i(6), i(7),
            i(8), i(9), i(10), i(11), i(12), i(13), i(14), i(15),
        );
        _mm256_shuffle_epi8(x, ctl)
    }

    /// [`crate::hash::bjfinal`] per lane.
    #[inline]
    #[target_feature(enable = "avx2")]
    pub(crate) fn bjfinal(mut a: __m256i, b: __m256i, mut c: __m256i) -> __m256i {
        c = _mm256_xor_si256(c, b);
        c = _mm256_sub_epi32(c, rotl::<14, 18>(b));
        a = _mm256_xor_si256(a, c);
        a = _mm256_sub_epi32(a, rotl::<11, 21>(c));
        bjfinal_rest(a, b, c)
    }

    /// The steps of `bjfinal` after the second (`a ^= c; a -= rotl(c, 11)`); returns `c`.
    #[inline]
    #[target_feature(enable = "avx2")]
    pub(crate) fn bjfinal_rest(mut a: __m256i, mut b: __m256i, mut c: __m256i) -> __m256i {
        b = _mm256_xor_si256(b, a);
        b = _mm256_sub_epi32(b, rotl::<25, 7>(a));
        c = _mm256_xor_si256(c, b);
        c = _mm256_sub_epi32(c, rotl_bytes::<2>(b));
        a = _mm256_xor_si256(a, c);
        a = _mm256_sub_epi32(a, rotl::<4, 28>(c));
        b = _mm256_xor_si256(b, a);
        b = _mm256_sub_epi32(b, rotl::<14, 18>(a));
        c = _mm256_xor_si256(c, b);
        _mm256_sub_epi32(c, rotl_bytes::<3>(b))
    }
}
