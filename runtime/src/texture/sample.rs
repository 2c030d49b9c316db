//! Mip chains and filtered lookups with the reference's OpenGL sampling semantics.
//!
//! The reference renders textures through OpenGL (Mesa llvmpipe): the image is uploaded top
//! row first, the shader reads `texture(sampler, (u, 1 - v))` (MaterialX's vertical flip),
//! mipmaps come from `glGenerateMipmap`, and the sampler state follows the node's inputs
//! (`uaddressmode`/`vaddressmode` and `filtertype`). [`Texture::sample`] reproduces that:
//!
//! * **Coordinates**: `s = u`, `t = 1 - v`; texel row 0 is the top row of the file.
//! * **Address modes** (GL wrap modes): `periodic` REPEAT, `clamp` CLAMP_TO_EDGE, `mirror`
//!   MIRRORED_REPEAT, `constant` CLAMP_TO_BORDER with the node's `default` as the border.
//! * **Filters**: `closest` is NEAREST (NEAREST_MIPMAP_NEAREST with a footprint), `linear`
//!   is bilinear (trilinear with a footprint), `cubic` is a true bicubic: the uniform cubic
//!   B-spline over 4 x 4 texels, as OpenImageIO (the reference's OSL path) filters `cubic`
//!   (the GL path of the reference treats cubic as linear).
//! * **Footprint**: with screen derivatives, `linear` and `cubic` lookups are the
//!   elliptical weighted average (Heckbert's EWA with a Gaussian) that llvmpipe computes
//!   for the reference, whose sampler asks for 16x anisotropic filtering: the level comes
//!   from the shorter screen axis of the footprint, the ellipse is widened by one texel,
//!   texels inside it are weighted by `exp(-2 r^2)`. `closest` reads the nearest texel of
//!   that level (the reference filters `closest` by EWA too; we keep it unfiltered).
//!   Without derivatives every filter reads level 0.
//! * **Channels**: a texture with fewer than four channels reads 0 in the missing colour
//!   channels and 1 in alpha (GL's rule for R and RG textures, and the specification's).
//!
//! Levels past 0 are built on first use, as a blit with a bilinear filter at the
//! destination texel centers (for even sizes the 2 x 2 box filter of `glGenerateMipmap`),
//! in f32 (the reference stores 8-bit levels in 8 bits; keeping f32 matched its bakes
//! better).
//!
//! Any coordinate gives an in-bounds result: NaN reads as coordinate 0, infinities and
//! coordinates past 2^31 texels saturate (and then wrap by the address mode; `constant`
//! gives the border).

use std::sync::OnceLock;

/// The largest anisotropy (major over minor axis) a footprint keeps.
const MAX_ANISOTROPY: f64 = 16.0;

/// Entries of the EWA weight table.
const WEIGHT_LUT_SIZE: usize = 1024;

/// `exp(-2 r2)` for `r2 = i / 1023`, rounded to six decimals as llvmpipe's table is.
fn weight_table() -> &'static [f32; WEIGHT_LUT_SIZE] {
    static TABLE: OnceLock<[f32; WEIGHT_LUT_SIZE]> = OnceLock::new();
    TABLE.get_or_init(|| {
        std::array::from_fn(|i| {
            let r2 = i as f32 / (WEIGHT_LUT_SIZE - 1) as f32;
            let w = (-2.0f32 * r2).exp() as f64;
            ((w * 1e6).round() / 1e6) as f32
        })
    })
}

use crate::real::Real;

/// A wrap mode (`uaddressmode`, `vaddressmode`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Address {
    /// Outside [0, 1] the lookup gives the node's `default` (GL CLAMP_TO_BORDER).
    Constant,
    /// The edge texels extend (CLAMP_TO_EDGE).
    Clamp,
    /// The texture repeats (REPEAT).
    Periodic,
    /// The texture repeats mirrored (MIRRORED_REPEAT).
    Mirror,
}

impl Address {
    /// Parses an address mode; an unknown or empty name is `periodic`, as the reference's
    /// GL texture handler maps unspecified modes to REPEAT.
    pub fn parse(s: &str) -> Address {
        match s {
            "constant" => Address::Constant,
            "clamp" => Address::Clamp,
            "mirror" => Address::Mirror,
            _ => Address::Periodic,
        }
    }

    /// The texel of a nearest fetch at normalized coordinate `c` on an axis of `n` texels
    /// (`nf` as a float), with llvmpipe's arithmetic (`lp_build_sample_wrap_nearest`):
    /// repeat takes the fraction of `c` for sizes that are not powers of two, clamp
    /// truncates, mirror folds with a round to even. `None` for the border.
    #[inline(always)]
    fn nearest<T: Real>(self, c: T, nf: T, n: i64) -> Option<usize> {
        if c.is_nan() {
            return self.wrap(0, n);
        }
        let lim = T::lit(1e9);
        let sat = |x: T| crate::real::glsl_clamp(x, -lim, lim).to_i32_sat() as i64;
        match self {
            Address::Periodic => {
                if n & (n - 1) == 0 {
                    Some((sat((c * nf).floor()) & (n - 1)) as usize)
                } else {
                    let f = c - c.floor();
                    let f = crate::real::glsl_min(f, T::lit(0.99999994));
                    let f = if f.is_nan() { T::lit(0.0) } else { f };
                    Some(sat((f * nf).trunc()).clamp(0, n - 1) as usize)
                }
            }
            Address::Clamp => Some(sat((c * nf).trunc()).clamp(0, n - 1) as usize),
            Address::Constant => self.wrap(sat((c * nf).floor()), n),
            Address::Mirror => {
                let h = c * T::lit(0.5);
                let m = (h - h.round_even()) * T::lit(2.0);
                let m = crate::real::glsl_max(m.abs(), T::lit(0.0));
                Some(sat((m * nf).trunc()).clamp(0, n - 1) as usize)
            }
        }
    }

    /// Maps texel index `i` of an axis with `n` texels into `0..n`; `None` for the border.
    #[inline(always)]
    fn wrap(self, i: i64, n: i64) -> Option<usize> {
        let r = match self {
            Address::Constant => {
                if i < 0 || i >= n {
                    return None;
                }
                i
            }
            Address::Clamp => i.clamp(0, n - 1),
            Address::Periodic => i.rem_euclid(n),
            Address::Mirror => {
                let m = i.rem_euclid(2 * n);
                if m >= n {
                    2 * n - 1 - m
                } else {
                    m
                }
            }
        };
        Some(r as usize)
    }
}

/// A filter (`filtertype`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Filter {
    /// Nearest texel.
    Closest,
    /// Bilinear (trilinear across levels).
    Linear,
    /// Bicubic B-spline (trilinear across levels).
    Cubic,
}

impl Filter {
    /// Parses a filter type; an unknown or empty name is `linear` (the nodedef default).
    pub fn parse(s: &str) -> Filter {
        match s {
            "closest" => Filter::Closest,
            "cubic" => Filter::Cubic,
            _ => Filter::Linear,
        }
    }
}

/// How a lookup filters and wraps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sampler {
    /// Wrap mode along u.
    pub u: Address,
    /// Wrap mode along v.
    pub v: Address,
    /// Filter.
    pub filter: Filter,
    /// Filter a footprint trilinearly (the filter at the two mip levels around the
    /// footprint's level of detail, blended) instead of the reference-matching elliptical
    /// weighted average: cheaper, and further from the reference
    /// ([`crate::texture::StoreOptions::trilinear`]).
    pub trilinear: bool,
}

impl Default for Sampler {
    fn default() -> Self {
        Sampler {
            u: Address::Periodic,
            v: Address::Periodic,
            filter: Filter::Linear,
            trilinear: false,
        }
    }
}

/// Texel values as a file stores them: 8-bit and 16-bit images keep their integers (a
/// quarter and a half of f32's memory), read as `v / 255` and `v / 65535`.
#[derive(Clone, Debug, PartialEq)]
pub enum Texels {
    /// 8-bit values.
    U8(Vec<u8>),
    /// 16-bit values.
    U16(Vec<u16>),
    /// Float values.
    F32(Vec<f32>),
}

impl Texels {
    /// Value `i` as f32 (integers normalized).
    #[inline]
    pub fn get(&self, i: usize) -> f32 {
        match self {
            Texels::U8(v) => v[..].at(i),
            Texels::U16(v) => v[..].at(i),
            Texels::F32(v) => v[..].at(i),
        }
    }

    /// Number of values.
    pub fn len(&self) -> usize {
        match self {
            Texels::U8(v) => v.len(),
            Texels::U16(v) => v.len(),
            Texels::F32(v) => v.len(),
        }
    }

    /// Whether there are no values.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Bytes held.
    pub fn bytes(&self) -> usize {
        match self {
            Texels::U8(v) => v.len(),
            Texels::U16(v) => v.len() * 2,
            Texels::F32(v) => v.len() * 4,
        }
    }
}

/// Texel storage read as f32, so that a lookup dispatches on the storage once, not per texel.
trait Values {
    fn at(&self, i: usize) -> f32;
}

/// `v as f32 / 255.0` for every 8-bit `v`: one load per channel instead of a division
/// (the same values; constant evaluation rounds as the machine does).
static U8_UNIT: [f32; 256] = {
    let mut t = [0f32; 256];
    let mut v = 0;
    while v < 256 {
        t[v] = v as f32 / 255.0;
        v += 1;
    }
    t
};

impl Values for [u8] {
    #[inline(always)]
    fn at(&self, i: usize) -> f32 {
        U8_UNIT[self[i] as usize]
    }
}

impl Values for [u16] {
    #[inline(always)]
    fn at(&self, i: usize) -> f32 {
        self[i] as f32 / 65535.0
    }
}

impl Values for [f32] {
    #[inline(always)]
    fn at(&self, i: usize) -> f32 {
        self[i]
    }
}

/// One mip level: `width x height` texels of `channels` interleaved values, row 0 at the
/// top. Level 0 keeps the file's storage; generated levels are f32.
#[derive(Clone, Debug, PartialEq)]
pub struct Level {
    /// Width in texels (at least 1).
    pub width: usize,
    /// Height in texels (at least 1).
    pub height: usize,
    /// Texel values, row-major.
    pub texels: Texels,
}

/// A decoded image and its mip chain (levels past 0 built on first use).
#[derive(Debug)]
pub struct Texture {
    channels: usize,
    base: Level,
    mips: OnceLock<Vec<Level>>,
}

impl Texture {
    /// A texture from level-0 f32 texels (`channels` interleaved values per texel, 1 to 4,
    /// row 0 at the top). Returns `None` for an empty image or a texel buffer of the wrong
    /// length.
    pub fn new(width: usize, height: usize, channels: usize, texels: Vec<f32>) -> Option<Texture> {
        Texture::from_texels(width, height, channels, Texels::F32(texels))
    }

    /// [`Texture::new`] with texels in any storage.
    pub fn from_texels(
        width: usize,
        height: usize,
        channels: usize,
        texels: Texels,
    ) -> Option<Texture> {
        if width == 0
            || height == 0
            || !(1..=4).contains(&channels)
            || width.checked_mul(height)?.checked_mul(channels)? != texels.len()
        {
            return None;
        }
        Some(Texture {
            channels,
            base: Level {
                width,
                height,
                texels,
            },
            mips: OnceLock::new(),
        })
    }

    /// Channels per texel (1 to 4).
    pub fn channels(&self) -> usize {
        self.channels
    }

    /// Level 0.
    pub fn base(&self) -> &Level {
        &self.base
    }

    /// Bytes held once the mip chain is built: level 0 in its storage plus every mip level
    /// (f32 texels, each level half the size of the one before, at least 1 x 1).
    pub fn full_bytes(&self) -> usize {
        let (mut w, mut h) = (self.base.width, self.base.height);
        let mut bytes = self.base.texels.bytes();
        while w > 1 || h > 1 {
            (w, h) = ((w / 2).max(1), (h / 2).max(1));
            bytes = bytes.saturating_add(w * h * self.channels * 4);
        }
        bytes
    }

    /// Bytes held: level 0 plus the mip levels built so far.
    pub fn bytes(&self) -> usize {
        let mips: usize = self
            .mips
            .get()
            .map(|m| m.iter().map(|l| l.texels.bytes()).sum())
            .unwrap_or(0);
        self.base.texels.bytes() + mips
    }

    /// Whether the mip levels have been built.
    pub fn has_mips(&self) -> bool {
        self.mips.get().is_some()
    }

    /// Levels 1.. (built on first call).
    fn mips(&self) -> &[Level] {
        self.mips.get_or_init(|| {
            let mut out: Vec<Level> = vec![];
            let mut prev = &self.base;
            let mut owned;
            while prev.width > 1 || prev.height > 1 {
                owned = downsample(prev, self.channels);
                out.push(owned);
                prev = out.last().expect("just pushed");
            }
            out
        })
    }

    fn level(&self, i: usize) -> &Level {
        if i == 0 {
            &self.base
        } else {
            let m = self.mips();
            &m[(i - 1).min(m.len().saturating_sub(1))]
        }
    }

    fn max_level(&self) -> usize {
        let (mut w, mut h, mut n) = (self.base.width, self.base.height, 0);
        while w > 1 || h > 1 {
            w = (w / 2).max(1);
            h = (h / 2).max(1);
            n += 1;
        }
        n
    }

    /// Filtered lookup at texture coordinates `uv` (MaterialX convention: v up) with the
    /// screen derivatives `duv_dx`, `duv_dy` of `uv` (all zero: level 0). `border` is the
    /// value outside [0, 1] for the `constant` address mode. Returns RGBA (see the module
    /// documentation for channel fill).
    pub fn sample<T: Real>(
        &self,
        uv: [T; 2],
        duv_dx: [T; 2],
        duv_dy: [T; 2],
        sampler: &Sampler,
        border: [T; 4],
    ) -> [T; 4] {
        // t = 1 - v. Its derivatives are differences of t, as a GPU takes them across the
        // quad from the coordinates the shader passes: (1 - (v + dv)) - (1 - v), which is
        // -dv except where 1 - v rounds; at a footprint on a power of two that rounding
        // decides the level (measured against the oracle at 640 x 640). The sign matters
        // for a rotated footprint's ellipse.
        let one = T::lit(1.0);
        let t = one - uv[1];
        let dt = |d: [T; 2]| [d[0], (one - (uv[1] + d[1])) - t];
        self.sample_st([uv[0], t], dt(duv_dx), dt(duv_dy), sampler, border)
    }

    /// [`Texture::sample`] at GL texture coordinates `st` (t = 0 at the top row), with
    /// their screen derivatives `dst_dx`, `dst_dy` (GLSL `textureGrad`).
    ///
    /// Lookups run in f32 in both precisions: which texels a lookup reads follows the
    /// reference's f32 index arithmetic (llvmpipe's wrap of `i / n`), so an f64 evaluation
    /// reads the same texels as an f32 one and differs only around the lookup.
    pub fn sample_st<T: Real>(
        &self,
        st: [T; 2],
        dst_dx: [T; 2],
        dst_dy: [T; 2],
        sampler: &Sampler,
        border: [T; 4],
    ) -> [T; 4] {
        let f = |v: [T; 2]| v.map(|x| x.to_f64() as f32);
        let b = border.map(|x| x.to_f64() as f32);
        self.sample_f32(f(st), f(dst_dx), f(dst_dy), sampler, b)
            .map(|x| T::lit(x as f64))
    }

    fn sample_f32(
        &self,
        st: [f32; 2],
        dst_dx: [f32; 2],
        dst_dy: [f32; 2],
        sampler: &Sampler,
        border: [f32; 4],
    ) -> [f32; 4] {
        #[cfg(target_arch = "x86_64")]
        if std::is_x86_feature_detected!("sse4.1") {
            // SAFETY: the CPU has SSE4.1 (checked just above).
            return unsafe { self.sample_f32_sse41(st, dst_dx, dst_dy, sampler, border) };
        }
        self.sample_f32_any(st, dst_dx, dst_dy, sampler, border)
    }

    /// [`Texture::sample_f32`] compiled with SSE4.1, whose `roundss` makes the floors of
    /// the coordinates one instruction each (without it they are calls); the same
    /// operations, so the same bits.
    ///
    /// # Safety
    /// The CPU must have SSE4.1.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "sse4.1")]
    unsafe fn sample_f32_sse41(
        &self,
        st: [f32; 2],
        dst_dx: [f32; 2],
        dst_dy: [f32; 2],
        sampler: &Sampler,
        border: [f32; 4],
    ) -> [f32; 4] {
        self.sample_f32_any(st, dst_dx, dst_dy, sampler, border)
    }

    #[inline(always)]
    fn sample_f32_any(
        &self,
        st: [f32; 2],
        dst_dx: [f32; 2],
        dst_dy: [f32; 2],
        sampler: &Sampler,
        border: [f32; 4],
    ) -> [f32; 4] {
        type T = f32;
        let zero = T::lit(0.0);
        let footprint = [dst_dx[0], dst_dx[1], dst_dy[0], dst_dy[1]];
        if footprint.iter().all(|d| *d == zero) {
            return self.sample_level(0, st, sampler, border);
        }
        // Non-finite derivatives read as no footprint.
        if footprint.iter().any(|d| !d.is_finite()) {
            return self.sample_level(0, st, sampler, border);
        }
        if sampler.trilinear && sampler.filter != Filter::Closest {
            return self.sample_trilinear(st, dst_dx, dst_dy, sampler, border);
        }
        let level = self.footprint_level(dst_dx, dst_dy);
        match sampler.filter {
            Filter::Closest => self.sample_level(level, st, sampler, border),
            Filter::Linear | Filter::Cubic => {
                self.sample_ewa(level, st, dst_dx, dst_dy, sampler, border)
            }
        }
    }

    /// Trilinear filtering (a GPU's without anisotropy): the level of detail is `log2` of
    /// the longer screen axis of the footprint in level-0 texels, clamped to the chain;
    /// the filter at the levels below and above it is blended by its fraction (level 0
    /// alone when it is at most 0).
    #[inline(always)]
    fn sample_trilinear(
        &self,
        st: [f32; 2],
        duv_dx: [f32; 2],
        duv_dy: [f32; 2],
        s: &Sampler,
        border: [f32; 4],
    ) -> [f32; 4] {
        let (w, h) = (self.base.width as f32, self.base.height as f32);
        let (sx, tx) = (duv_dx[0] * w, duv_dx[1] * h);
        let (sy, ty) = (duv_dy[0] * w, duv_dy[1] * h);
        let p2 = crate::real::glsl_max(sx * sx + tx * tx, sy * sy + ty * ty);
        let top = self.max_level();
        let lod = 0.5 * p2.log2();
        if lod.is_nan() || lod <= 0.0 {
            return self.sample_level(0, st, s, border);
        }
        if lod >= top as f32 {
            return self.sample_level(top, st, s, border);
        }
        let l0 = lod.floor();
        let t = lod - l0;
        let l0 = l0 as usize;
        let a = self.sample_level(l0, st, s, border);
        if t == 0.0 {
            return a;
        }
        let b = self.sample_level(l0 + 1, st, s, border);
        core::array::from_fn(|k| a[k] + t * (b[k] - a[k]))
    }

    /// The mip level of a footprint, as llvmpipe picks it with anisotropic filtering on:
    /// from the squared length of the shorter screen axis in level-0 texels, `pmin2` (at
    /// least 1/256 of the longer one's),
    /// `lod = 0.5 * log2(pmin2)` with the linear log2 approximation (exponent plus
    /// mantissa - 1, exact at powers of two), truncated toward zero and clamped to the
    /// chain.
    #[inline(always)]
    fn footprint_level<T: Real>(&self, duv_dx: [T; 2], duv_dy: [T; 2]) -> usize {
        let (w, h) = (
            T::from_u32(self.base.width as u32),
            T::from_u32(self.base.height as u32),
        );
        let (sx, tx) = (duv_dx[0] * w, duv_dx[1] * h);
        let (sy, ty) = (duv_dy[0] * w, duv_dy[1] * h);
        let px2 = sx * sx + tx * tx;
        let py2 = sy * sy + ty * ty;
        // At most 16x anisotropy, as the reference's sampler asks: a longer footprint takes a
        // coarser level (llvmpipe 22.3 means to clamp so but its comparison never fires;
        // the bakes never reach 16x, and the clamp bounds the EWA loop at grazing angles).
        let pmax2 = crate::real::glsl_max(px2, py2);
        let pmin2 = crate::real::glsl_max(
            crate::real::glsl_min(px2, py2),
            pmax2 / T::lit(MAX_ANISOTROPY * MAX_ANISOTROPY),
        );
        if pmin2.is_nan() || pmin2 <= T::lit(0.0) || !pmin2.is_finite() {
            return if pmin2.is_finite() || pmin2.is_nan() {
                0
            } else {
                self.max_level()
            };
        }
        let v = pmin2.to_f64();
        let e = v.log2().floor();
        let m = v / e.exp2();
        // The approximation in the lod's precision: (e - 1) + m with m in [1, 2).
        let approx = T::lit(e - 1.0) + T::lit(m);
        let lod = approx * T::lit(0.5);
        let l = lod.trunc().to_i32_sat().max(0) as usize;
        l.min(self.max_level())
    }

    /// Elliptical weighted average over level `li` (Heckbert's EWA, as llvmpipe filters
    /// with anisotropy on): the footprint's ellipse in the level's texels, widened by one
    /// texel in each direction (`A = vx^2 + vy^2 + 1`...), texels inside it weighted by
    /// the Gaussian `exp(-2 r^2)` from a 1024-entry table.
    #[inline(always)]
    fn sample_ewa<T: Real>(
        &self,
        li: usize,
        st: [T; 2],
        duv_dx: [T; 2],
        duv_dy: [T; 2],
        s: &Sampler,
        border: [T; 4],
    ) -> [T; 4] {
        let lvl = self.level(li);
        match &lvl.texels {
            Texels::U8(v) => self.sample_ewa_in(li, lvl, &v[..], st, duv_dx, duv_dy, s, border),
            Texels::U16(v) => self.sample_ewa_in(li, lvl, &v[..], st, duv_dx, duv_dy, s, border),
            Texels::F32(v) => self.sample_ewa_in(li, lvl, &v[..], st, duv_dx, duv_dy, s, border),
        }
    }

    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn sample_ewa_in<T: Real, S: Values + ?Sized>(
        &self,
        li: usize,
        lvl: &Level,
        data: &S,
        st: [T; 2],
        duv_dx: [T; 2],
        duv_dy: [T; 2],
        s: &Sampler,
        border: [T; 4],
    ) -> [T; 4] {
        let one = T::lit(1.0);
        let (w0, h0) = (
            T::from_u32(self.base.width as u32),
            T::from_u32(self.base.height as u32),
        );
        let scaling = one / T::from_u32(1u32 << li.min(31));
        let ux = duv_dx[0] * w0 * scaling;
        let uy = duv_dy[0] * w0 * scaling;
        let vx = duv_dx[1] * h0 * scaling;
        let vy = duv_dy[1] * h0 * scaling;
        let mut a = vx * vx + vy * vy + one;
        let mut b = (ux * vx + uy * vy) * T::lit(-2.0);
        let mut c = ux * ux + uy * uy + one;
        let f = a * c - b * b / T::lit(4.0);
        let d = T::lit(0.0) - b * b + a * c * T::lit(4.0);
        let box_u = T::lit(2.0) / d * (d * c * f).sqrt();
        let box_v = T::lit(2.0) / d * (a * d * f).sqrt();
        let form = T::lit((WEIGHT_LUT_SIZE - 1) as f64) / f;
        a = a * form;
        b = b * form;
        c = c * form;
        let ddq = a * T::lit(2.0);
        let tex_u = st[0] * (w0 * scaling) + T::lit(-0.5);
        let tex_v = st[1] * (h0 * scaling) + T::lit(-0.5);
        let lim = T::lit(1e9);
        let fl = |x: T| crate::real::glsl_clamp(x, -lim, lim).to_i32_sat() as i64;
        let u0 = fl((tex_u - box_u).floor());
        let u1 = fl((tex_u + box_u).ceil());
        let v0 = fl((tex_v - box_v).floor());
        let v1 = fl((tex_v + box_v).ceil());
        // A footprint can only be that wide through huge coordinates or derivatives: fall
        // back to one bilinear lookup rather than loop.
        if !(u1 - u0 <= 64 && v1 - v0 <= 64) || tex_u.is_nan() || tex_v.is_nan() {
            return self.sample_level(
                li,
                st,
                &Sampler {
                    filter: Filter::Linear,
                    ..*s
                },
                border,
            );
        }
        let (wl, hl) = (lvl.width as i64, lvl.height as i64);
        let (wd, hd) = (T::from_u32(wl as u32), T::from_u32(hl as u32));
        let uf = T::from_i32(u0 as i32) - tex_u;
        let dq_base = (uf * T::lit(2.0) + one) * a;
        let q_base = uf * uf * a;
        let table = weight_table();
        let mut acc = [T::lit(0.0); 4];
        let mut den = T::lit(0.0);
        // The nearest fetch at (u / width, v / height), as llvmpipe computes it: the column
        // of each u once per lookup, the row once per v (the same calls as per texel).
        // Each column's offset in a row (`x * channels`), and each row's (`y * width *
        // channels`): the texel's index is their sum.
        let ch = self.channels;
        let mut xs = [None; 65];
        for (x, u) in xs.iter_mut().zip(u0..=u1) {
            *x =
                s.u.nearest(T::from_i32(u as i32) / wd, wd, wl)
                    .map(|x| x * ch);
        }
        for v in v0..=v1 {
            let vf = T::from_i32(v as i32) - tex_v;
            let mut dq = vf * b + dq_base;
            let mut q = (c * vf + b * uf) * vf + q_base;
            let y = s.v.nearest(T::from_i32(v as i32) / hd, hd, hl);
            let row = y.map(|y| y * lvl.width * ch);
            for &x in &xs[..(u1 - u0 + 1) as usize] {
                let qi = q.to_i32_sat();
                if qi <= (WEIGHT_LUT_SIZE - 1) as i32 {
                    let wgt = T::lit(table[qi.max(0) as usize] as f64);
                    let t = self.texel_at(data, x.zip(row).map(|(x, row)| row + x), &border);
                    for k in 0..4 {
                        acc[k] = acc[k] + t[k] * wgt;
                    }
                    den = den + wgt;
                }
                q = q + dq;
                dq = dq + ddq;
            }
        }
        if den == T::lit(0.0) {
            return self.sample_level(
                li,
                st,
                &Sampler {
                    filter: Filter::Linear,
                    ..*s
                },
                border,
            );
        }
        acc.map(|x| x / den)
    }

    /// The texel whose first value is at `data[i]`, as RGBA (alpha 1 and missing colour
    /// channels 0); `border` where there is none (`i` is `None`: outside the image).
    #[inline(always)]
    fn texel_at<T: Real, S: Values + ?Sized>(
        &self,
        data: &S,
        i: Option<usize>,
        border: &[T; 4],
    ) -> [T; 4] {
        let Some(i) = i else {
            return *border;
        };
        let c = self.channels;
        std::array::from_fn(|k| {
            if k < c {
                T::lit(data.at(i + k) as f64)
            } else if k == 3 {
                T::lit(1.0)
            } else {
                T::lit(0.0)
            }
        })
    }

    /// The texel at column `x` and row `y` of `lvl` ([`Texture::texel_at`]).
    #[inline(always)]
    fn texel<T: Real, S: Values + ?Sized>(
        &self,
        lvl: &Level,
        data: &S,
        x: Option<usize>,
        y: Option<usize>,
        border: &[T; 4],
    ) -> [T; 4] {
        let i = x.zip(y).map(|(x, y)| (y * lvl.width + x) * self.channels);
        self.texel_at(data, i, border)
    }

    #[inline(always)]
    fn sample_level<T: Real>(&self, li: usize, st: [T; 2], s: &Sampler, border: [T; 4]) -> [T; 4] {
        let lvl = self.level(li);
        match &lvl.texels {
            Texels::U8(v) => self.sample_level_in(lvl, &v[..], st, s, border),
            Texels::U16(v) => self.sample_level_in(lvl, &v[..], st, s, border),
            Texels::F32(v) => self.sample_level_in(lvl, &v[..], st, s, border),
        }
    }

    #[inline(always)]
    fn sample_level_in<T: Real, S: Values + ?Sized>(
        &self,
        lvl: &Level,
        data: &S,
        st: [T; 2],
        s: &Sampler,
        border: [T; 4],
    ) -> [T; 4] {
        let (w, h) = (lvl.width as i64, lvl.height as i64);
        let u = st[0] * T::from_u32(w as u32);
        let v = st[1] * T::from_u32(h as u32);
        match s.filter {
            Filter::Closest => {
                let (x, _) = floor_frac(u);
                let (y, _) = floor_frac(v);
                self.texel(lvl, data, s.u.wrap(x, w), s.v.wrap(y, h), &border)
            }
            Filter::Linear => {
                let (x0, fx) = floor_frac(u - T::lit(0.5));
                let (y0, fy) = floor_frac(v - T::lit(0.5));
                let (xa, xb) = (s.u.wrap(x0, w), s.u.wrap(x0 + 1, w));
                let (ya, yb) = (s.v.wrap(y0, h), s.v.wrap(y0 + 1, h));
                let t00 = self.texel(lvl, data, xa, ya, &border);
                let t10 = self.texel(lvl, data, xb, ya, &border);
                let t01 = self.texel(lvl, data, xa, yb, &border);
                let t11 = self.texel(lvl, data, xb, yb, &border);
                // GL's lerp form, a + w * (b - a), as llvmpipe filters.
                std::array::from_fn(|k| {
                    let top = t00[k] + fx * (t10[k] - t00[k]);
                    let bot = t01[k] + fx * (t11[k] - t01[k]);
                    top + fy * (bot - top)
                })
            }
            Filter::Cubic => {
                let (x0, fx) = floor_frac(u - T::lit(0.5));
                let (y0, fy) = floor_frac(v - T::lit(0.5));
                let wx = bspline(fx);
                let wy = bspline(fy);
                let mut acc = [T::lit(0.0); 4];
                for (j, wyj) in wy.iter().enumerate() {
                    let y = s.v.wrap(y0 - 1 + j as i64, h);
                    let mut row = [T::lit(0.0); 4];
                    for (i, wxi) in wx.iter().enumerate() {
                        let x = s.u.wrap(x0 - 1 + i as i64, w);
                        let t = self.texel(lvl, data, x, y, &border);
                        for k in 0..4 {
                            row[k] = row[k] + *wxi * t[k];
                        }
                    }
                    for k in 0..4 {
                        acc[k] = acc[k] + *wyj * row[k];
                    }
                }
                acc
            }
        }
    }
}

/// Uniform cubic B-spline weights of the four texels around fraction `f`.
#[inline(always)]
fn bspline<T: Real>(f: T) -> [T; 4] {
    let one = T::lit(1.0);
    let sixth = T::lit(1.0 / 6.0);
    let g = one - f;
    let f2 = f * f;
    let f3 = f2 * f;
    [
        g * g * g * sixth,
        (T::lit(3.0) * f3 - T::lit(6.0) * f2 + T::lit(4.0)) * sixth,
        (T::lit(-3.0) * f3 + T::lit(3.0) * f2 + T::lit(3.0) * f + one) * sixth,
        f3 * sixth,
    ]
}

/// Floor and fraction of a texel coordinate, defined for every input: NaN gives (0, 0),
/// values past the i32 range saturate with fraction 0.
#[inline(always)]
fn floor_frac<T: Real>(x: T) -> (i64, T) {
    if x.is_nan() {
        return (0, T::lit(0.0));
    }
    let f = x.floor();
    let lim = T::lit(2147483647.0);
    if f.abs() >= lim {
        return (f.to_i32_sat() as i64, T::lit(0.0));
    }
    (f.to_i32_sat() as i64, x - f)
}

/// The next mip level of `src`: each destination texel is the bilinear lookup (clamp to
/// edge) at its center mapped into `src`; for even sizes the average of a 2 x 2 block.
fn downsample(src: &Level, c: usize) -> Level {
    let (w, h) = ((src.width / 2).max(1), (src.height / 2).max(1));
    let mut texels = vec![0.0f32; w * h * c];
    let sx = src.width as f64 / w as f64;
    let sy = src.height as f64 / h as f64;
    for y in 0..h {
        let fy = (y as f64 + 0.5) * sy - 0.5;
        let y0 = fy.floor();
        let ty = (fy - y0) as f32;
        let ya = (y0 as i64).clamp(0, src.height as i64 - 1) as usize;
        let yb = (y0 as i64 + 1).clamp(0, src.height as i64 - 1) as usize;
        for x in 0..w {
            let fx = (x as f64 + 0.5) * sx - 0.5;
            let x0 = fx.floor();
            let tx = (fx - x0) as f32;
            let xa = (x0 as i64).clamp(0, src.width as i64 - 1) as usize;
            let xb = (x0 as i64 + 1).clamp(0, src.width as i64 - 1) as usize;
            for k in 0..c {
                let t = |xx: usize, yy: usize| src.texels.get((yy * src.width + xx) * c + k);
                let top = (1.0 - tx) * t(xa, ya) + tx * t(xb, ya);
                let bot = (1.0 - tx) * t(xa, yb) + tx * t(xb, yb);
                texels[(y * w + x) * c + k] = (1.0 - ty) * top + ty * bot;
            }
        }
    }
    Level {
        width: w,
        height: h,
        texels: Texels::F32(texels),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_8_bit_table_holds_the_quotients() {
        for v in 0..=255u8 {
            let want = std::hint::black_box(v as f32) / std::hint::black_box(255.0f32);
            assert_eq!(U8_UNIT[v as usize].to_bits(), want.to_bits(), "{v}");
        }
    }

    fn checker(n: usize) -> Texture {
        let mut t = vec![];
        for y in 0..n {
            for x in 0..n {
                t.push(((x + y) % 2) as f32);
                t.push(x as f32);
                t.push(y as f32);
            }
        }
        Texture::new(n, n, 3, t).unwrap()
    }

    #[test]
    fn texel_centers_are_exact() {
        let t = checker(4);
        let s = Sampler::default();
        let z = [0.0f32; 2];
        for y in 0..4 {
            for x in 0..4 {
                let u = (x as f32 + 0.5) / 4.0;
                let v = 1.0 - (y as f32 + 0.5) / 4.0;
                let r = t.sample([u, v], z, z, &s, [0.0; 4]);
                assert_eq!(r, [((x + y) % 2) as f32, x as f32, y as f32, 1.0]);
            }
        }
    }

    #[test]
    fn address_modes() {
        assert_eq!(Address::Periodic.wrap(-1, 4), Some(3));
        assert_eq!(Address::Clamp.wrap(-7, 4), Some(0));
        assert_eq!(Address::Clamp.wrap(9, 4), Some(3));
        assert_eq!(Address::Mirror.wrap(4, 4), Some(3));
        assert_eq!(Address::Mirror.wrap(-1, 4), Some(0));
        assert_eq!(Address::Mirror.wrap(8, 4), Some(0));
        assert_eq!(Address::Constant.wrap(4, 4), None);
        assert_eq!(Address::Constant.wrap(0, 4), Some(0));
    }

    #[test]
    fn extreme_coordinates_stay_in_bounds() {
        let t = checker(5);
        let vals = [
            f32::NAN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            1e30,
            -1e30,
            3e9,
            -0.0,
            1.0,
            f32::MIN_POSITIVE,
        ];
        for filter in [Filter::Closest, Filter::Linear, Filter::Cubic] {
            for a in [
                Address::Constant,
                Address::Clamp,
                Address::Periodic,
                Address::Mirror,
            ] {
                let s = Sampler {
                    u: a,
                    v: a,
                    filter,
                    trilinear: false,
                };
                for &u in &vals {
                    for &v in &vals {
                        for &d in &[0.0f32, 0.01, 1e30, f32::NAN, f32::INFINITY] {
                            let r = t.sample([u, v], [d, 0.0], [0.0, d], &s, [0.25; 4]);
                            assert!(r.iter().all(|x| x.is_finite()), "{u} {v} {d} {r:?}");
                        }
                    }
                }
            }
        }
    }

    /// The SSE4.1 build of the sampler gives the other build's bits: every filter,
    /// address mode and the trilinear option, over coordinates and footprints that take
    /// every path (level 0, EWA, its fallbacks, extreme values).
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn the_sse41_sampler_gives_the_same_bits() {
        if !std::is_x86_feature_detected!("sse4.1") {
            eprintln!("skipped: this CPU has no SSE4.1");
            return;
        }
        let t = checker(37);
        let mut x = 0x2545_f491_4f6c_dd1du64;
        let mut next = move || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x >> 40) as f32 / (1u64 << 24) as f32
        };
        let specials = [f32::NAN, f32::INFINITY, -1e30, 3e9, -0.0, 0.0];
        let mut n = 0;
        for filter in [Filter::Closest, Filter::Linear, Filter::Cubic] {
            for a in [
                Address::Constant,
                Address::Clamp,
                Address::Periodic,
                Address::Mirror,
            ] {
                for trilinear in [false, true] {
                    let s = Sampler {
                        u: a,
                        v: Address::Periodic,
                        filter,
                        trilinear,
                    };
                    for k in 0..2000 {
                        let st = [next() * 3.0 - 1.0, next() * 3.0 - 1.0];
                        let scale = [0.0, 1e-3, 0.02, 0.3, 2.0][k % 5];
                        let dx = [(next() - 0.5) * scale, (next() - 0.5) * scale];
                        let dy = [(next() - 0.5) * scale, (next() - 0.5) * scale];
                        let (st, dx) = if k % 97 == 0 {
                            ([specials[k % 6], st[1]], [dx[0], specials[(k / 6) % 6]])
                        } else {
                            (st, dx)
                        };
                        let any = t.sample_f32_any(st, dx, dy, &s, [0.25; 4]);
                        // SAFETY: SSE4.1 is checked above.
                        let fast = unsafe { t.sample_f32_sse41(st, dx, dy, &s, [0.25; 4]) };
                        assert_eq!(
                            any.map(f32::to_bits),
                            fast.map(f32::to_bits),
                            "{st:?} {dx:?} {dy:?} {s:?}"
                        );
                        n += 1;
                    }
                }
            }
        }
        assert_eq!(n, 48_000);
    }

    #[test]
    fn mips_average_boxes() {
        let t = checker(8);
        let m = t.mips();
        assert_eq!(m.len(), 3);
        assert_eq!((m[0].width, m[0].height), (4, 4));
        // The checker channel averages to 0.5 on every level.
        let t0 = |i: usize| m[0].texels.get(i);
        assert!((0..m[0].texels.len()).step_by(3).all(|i| t0(i) == 0.5));
        // x averages pairs: 0.5, 2.5, 4.5, 6.5.
        assert_eq!(t0(1), 0.5);
        assert_eq!(t0(4), 2.5);
        assert_eq!(m[2].texels.len(), 3);
        // A footprint of 8 texels samples the last level.
        let r = t.sample(
            [0.3f32, 0.6],
            [1.0, 0.0],
            [0.0, 1.0],
            &Sampler::default(),
            [0.0; 4],
        );
        assert_eq!(r[0], 0.5);
        assert_eq!(r[1], 3.5);
    }

    #[test]
    fn fewer_channels_fill_zero_and_alpha_one() {
        let t = Texture::new(1, 1, 1, vec![0.7]).unwrap();
        let r = t.sample(
            [0.5f32, 0.5],
            [0.0; 2],
            [0.0; 2],
            &Sampler::default(),
            [0.0; 4],
        );
        assert_eq!(r, [0.7, 0.0, 0.0, 1.0]);
        let t = Texture::new(1, 1, 2, vec![0.7, 0.2]).unwrap();
        let r = t.sample(
            [0.5f32, 0.5],
            [0.0; 2],
            [0.0; 2],
            &Sampler::default(),
            [0.0; 4],
        );
        assert_eq!(r, [0.7, 0.2, 0.0, 1.0]);
    }

    #[test]
    fn bspline_weights_partition_unity() {
        for i in 0..=10 {
            let f = i as f64 / 10.0;
            let w = bspline(f);
            assert!((w.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        }
        // A constant texture stays constant under the cubic filter.
        let t = Texture::new(3, 3, 1, vec![0.25; 9]).unwrap();
        let s = Sampler {
            filter: Filter::Cubic,
            ..Sampler::default()
        };
        let r = t.sample([0.37f64, 0.81], [0.0; 2], [0.0; 2], &s, [0.0; 4]);
        assert!((r[0] - 0.25).abs() < 1e-12);
    }
}
