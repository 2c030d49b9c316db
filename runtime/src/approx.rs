//! Fast f32 approximations of the transcendental functions, for the JIT's `fast` math mode.
//!
//! Each function is written once, generic over [`Ops`]: the instructions it may use (IEEE
//! add, multiply, divide, square root, fused multiply-add, round-to-nearest-even, compares,
//! selects and integer bit operations, with Cranelift's semantics). [`Scalar`] evaluates
//! them on `f32` directly, and the JIT implements [`Ops`] by emitting the same CLIF
//! instructions, so JIT code and these functions give the same bits for every input (the
//! fused multiply-adds are correctly rounded on every CPU: a hardware FMA or the libm
//! `fmaf` the JIT falls back to). Results are identical across CPUs; they are not those of
//! the precise functions.
//!
//! The methods: sin and cos reduce by π with the magic-number rounding (1.5 * 2^23 added
//! rounds to an integer whose parity is then the sign), three-part Cody-Waite, and a
//! degree-9 odd minimax polynomial on [-π/2, π/2]; tan is their quotient. exp reduces by ln 2
//! (Cephes' two-part constant) with a degree-6 minimax polynomial and builds 2^(k-1) from the
//! rounded sum's bits. ln splits x = 2^e m with m in [2/3, 4/3) by integer arithmetic on the
//! bits and uses a degree-9 minimax polynomial of ln(1 + f); pow is e^(y ln |x|). atan2
//! divides the smaller magnitude by the larger and uses a degree-15 odd minimax polynomial
//! on [0, 1]; asin and acos are Cephes' asinf and acosf. The minimax fits are Lawson's
//! algorithm (weighted least squares) in f64, the coefficients rounded to f32. Polynomials
//! of degree 6 and more are evaluated in Estrin's scheme (shorter dependency chains). There
//! is no branch: every case is computed and selected. The measured maximum errors (against
//! f64, tests below; docs/accuracy.md) are:
//!
//! | function | domain | measured max error | bound the test asserts |
//! |---|---|---|---|
//! | sin, cos | \|x\| <= 1e4 | 1.3e-7 absolute | 1.5e-7 |
//! | tan | \|x\| <= 1e4 where \|tan\| <= 1e3 | 2.3e-7 relative | 2.5e-7 |
//! | exp | -86.9 <= x <= 88.7 | 1.1e-7 relative | 1.2e-7 |
//! | ln | [1e-30, 1e30] | 1.2e-7 relative (4.0e-6 absolute, half an ulp of 69) | 1.3e-7 |
//! | pow | x in (0, 4], y in [-8, 8], x^y <= 1e4 | 3.1e-6 relative | 3.5e-6 |
//! | atan2 | \|(y, x)\| in [1e-10, 1e10] | 3.0e-7 absolute | 3e-7 |
//! | asin, acos | [-1, 1] | 1.6e-7, 3.0e-7 absolute | 3e-7 |
//!
//! (`cargo test -p mxjit-runtime approx -- --nocapture` prints the measured figures: 2M
//! points per function, 800k for pow and 2M for atan2.) pow's error is that of e^(y ln x):
//! the rounding of y ln x, about |y ln x| ulps relative.
//!
//! Outside those domains: sin/cos/tan lose accuracy as |x| grows (the reduction carries
//! about 2^-70 π per step) and are computed at 0 beyond |x| = 1.3e7 (about 2^22 π, where
//! consecutive f32 values are whole radians apart), NaN for ±Inf and NaN; exp gives +Inf
//! above 88.72, flushes results below 2^-125 (x < -86.9) to 0 and gives NaN for NaN; ln
//! gives -Inf at 0, NaN below 0 and for NaN, +Inf at +Inf, and scales subnormals into the
//! normal range first; atan2 follows `atan2`'s signs and limits (±0 and ±Inf included),
//! with atan2(±0, ±0) = ±0 or ±π as IEEE gives it.

/// The instructions the approximations use, with Cranelift's semantics.
pub trait Ops {
    /// A float value.
    type F: Copy;
    /// A 32-bit integer value.
    type I: Copy;
    /// A condition.
    type B: Copy;
    /// A float constant.
    fn c(&mut self, x: f32) -> Self::F;
    /// An integer constant.
    fn ic(&mut self, x: i32) -> Self::I;
    /// a + b.
    fn add(&mut self, a: Self::F, b: Self::F) -> Self::F;
    /// a - b.
    fn sub(&mut self, a: Self::F, b: Self::F) -> Self::F;
    /// a * b.
    fn mul(&mut self, a: Self::F, b: Self::F) -> Self::F;
    /// a / b.
    fn div(&mut self, a: Self::F, b: Self::F) -> Self::F;
    /// a * b + c, rounded once.
    fn fma(&mut self, a: Self::F, b: Self::F, c: Self::F) -> Self::F;
    /// -a.
    fn neg(&mut self, a: Self::F) -> Self::F;
    /// |a|.
    fn abs(&mut self, a: Self::F) -> Self::F;
    /// The square root.
    fn sqrt(&mut self, a: Self::F) -> Self::F;
    /// Round to nearest, ties to even.
    fn nearest(&mut self, a: Self::F) -> Self::F;
    /// Round down.
    fn floor(&mut self, a: Self::F) -> Self::F;
    /// The smaller (NaN if either is NaN; -0 below +0).
    fn min(&mut self, a: Self::F, b: Self::F) -> Self::F;
    /// The larger (NaN if either is NaN; +0 above -0).
    fn max(&mut self, a: Self::F, b: Self::F) -> Self::F;
    /// a < b (false with NaN).
    fn lt(&mut self, a: Self::F, b: Self::F) -> Self::B;
    /// a == b (false with NaN).
    fn eq(&mut self, a: Self::F, b: Self::F) -> Self::B;
    /// a != b (true with NaN).
    fn ne(&mut self, a: Self::F, b: Self::F) -> Self::B;
    /// Both.
    fn and(&mut self, a: Self::B, b: Self::B) -> Self::B;
    /// c ? a : b.
    fn select(&mut self, c: Self::B, a: Self::F, b: Self::F) -> Self::F;
    /// The float's bits.
    fn bits(&mut self, a: Self::F) -> Self::I;
    /// The float with these bits.
    fn float_of_bits(&mut self, a: Self::I) -> Self::F;
    /// Wrapping a + b.
    fn iadd(&mut self, a: Self::I, b: Self::I) -> Self::I;
    /// Wrapping a - b.
    fn isub(&mut self, a: Self::I, b: Self::I) -> Self::I;
    /// a & b.
    fn iand(&mut self, a: Self::I, b: Self::I) -> Self::I;
    /// a | b.
    fn ior(&mut self, a: Self::I, b: Self::I) -> Self::I;
    /// a ^ b.
    fn ixor(&mut self, a: Self::I, b: Self::I) -> Self::I;
    /// a << s (s < 32).
    fn shl(&mut self, a: Self::I, s: u8) -> Self::I;
    /// a >> s, arithmetic (s < 32).
    fn sshr(&mut self, a: Self::I, s: u8) -> Self::I;
    /// a != 0.
    fn inz(&mut self, a: Self::I) -> Self::B;
    /// a < 0.
    fn ineg(&mut self, a: Self::I) -> Self::B;
    /// The integer nearest towards zero, saturating (NaN gives 0).
    fn to_int(&mut self, a: Self::F) -> Self::I;
    /// The integer as a float.
    fn to_float(&mut self, a: Self::I) -> Self::F;
}

/// [`Ops`] on `f32`, evaluated directly.
#[derive(Clone, Copy, Debug, Default)]
pub struct Scalar;

impl Ops for Scalar {
    type F = f32;
    type I = i32;
    type B = bool;
    fn c(&mut self, x: f32) -> f32 {
        x
    }
    fn ic(&mut self, x: i32) -> i32 {
        x
    }
    fn add(&mut self, a: f32, b: f32) -> f32 {
        a + b
    }
    fn sub(&mut self, a: f32, b: f32) -> f32 {
        a - b
    }
    fn mul(&mut self, a: f32, b: f32) -> f32 {
        a * b
    }
    fn div(&mut self, a: f32, b: f32) -> f32 {
        a / b
    }
    fn fma(&mut self, a: f32, b: f32, c: f32) -> f32 {
        a.mul_add(b, c)
    }
    fn neg(&mut self, a: f32) -> f32 {
        -a
    }
    fn abs(&mut self, a: f32) -> f32 {
        a.abs()
    }
    fn sqrt(&mut self, a: f32) -> f32 {
        a.sqrt()
    }
    fn nearest(&mut self, a: f32) -> f32 {
        a.round_ties_even()
    }
    fn floor(&mut self, a: f32) -> f32 {
        a.floor()
    }
    fn min(&mut self, a: f32, b: f32) -> f32 {
        if a.is_nan() || b.is_nan() {
            f32::NAN
        } else if a == b {
            if a.is_sign_negative() {
                a
            } else {
                b
            }
        } else if a < b {
            a
        } else {
            b
        }
    }
    fn max(&mut self, a: f32, b: f32) -> f32 {
        if a.is_nan() || b.is_nan() {
            f32::NAN
        } else if a == b {
            if a.is_sign_positive() {
                a
            } else {
                b
            }
        } else if a > b {
            a
        } else {
            b
        }
    }
    fn lt(&mut self, a: f32, b: f32) -> bool {
        a < b
    }
    fn eq(&mut self, a: f32, b: f32) -> bool {
        a == b
    }
    fn ne(&mut self, a: f32, b: f32) -> bool {
        a != b
    }
    fn and(&mut self, a: bool, b: bool) -> bool {
        a && b
    }
    fn select(&mut self, c: bool, a: f32, b: f32) -> f32 {
        if c {
            a
        } else {
            b
        }
    }
    fn bits(&mut self, a: f32) -> i32 {
        a.to_bits() as i32
    }
    fn float_of_bits(&mut self, a: i32) -> f32 {
        f32::from_bits(a as u32)
    }
    fn iadd(&mut self, a: i32, b: i32) -> i32 {
        a.wrapping_add(b)
    }
    fn isub(&mut self, a: i32, b: i32) -> i32 {
        a.wrapping_sub(b)
    }
    fn iand(&mut self, a: i32, b: i32) -> i32 {
        a & b
    }
    fn ior(&mut self, a: i32, b: i32) -> i32 {
        a | b
    }
    fn ixor(&mut self, a: i32, b: i32) -> i32 {
        a ^ b
    }
    fn shl(&mut self, a: i32, s: u8) -> i32 {
        a.wrapping_shl(s as u32)
    }
    fn sshr(&mut self, a: i32, s: u8) -> i32 {
        a.wrapping_shr(s as u32)
    }
    fn inz(&mut self, a: i32) -> bool {
        a != 0
    }
    fn ineg(&mut self, a: i32) -> bool {
        a < 0
    }
    fn to_int(&mut self, a: f32) -> i32 {
        a as i32
    }
    fn to_float(&mut self, a: i32) -> f32 {
        a as f32
    }
}

/// 1.5 * 2^23: adding it rounds an f32 of magnitude below 2^22 to the nearest integer
/// (ties to even), which then sits in the low mantissa bits of the sum.
const MAGIC: f32 = 12_582_912.0;

/// π split for the Cody-Waite reduction: the f32 nearest, then the remainders.
const PI3: [f32; 3] = [std::f32::consts::PI, -8.742_278e-8, -3.430_249e-15];

/// Beyond this |x| (about 2^22 π) the reduction's quotient no longer fits the mantissa;
/// sin and cos are computed at 0 there (and at NaN for ±Inf). f32 arguments that large
/// are whole multiples of 1 radian apart, so their sine carries no information.
const TRIG_MAX: f32 = 1.3e7;

/// sin(r) on [-π/2, π/2]: r + r^3 (c3 + c5 r^2 + c7 r^4 + c9 r^6), a minimax fit (Lawson's
/// algorithm on absolute error, coefficients rounded to f32).
fn sin_poly<O: Ops>(o: &mut O, r: O::F) -> O::F {
    let s = o.mul(r, r);
    let q = horner(
        o,
        s,
        &[
            2.600_054_6e-6,
            -1.980_661_5e-4,
            8.333_017e-3,
            -1.666_665_7e-1,
        ],
    );
    let rs = o.mul(r, s);
    o.fma(rs, q, r)
}

/// x with the arguments beyond [`TRIG_MAX`] replaced by 0 (NaN and ±Inf by NaN).
fn trig_arg<O: Ops>(o: &mut O, x: O::F) -> O::F {
    let ax = o.abs(x);
    let max = o.c(TRIG_MAX);
    let big = o.lt(max, ax);
    let zero = o.c(0.0);
    let x0 = o.mul(x, zero);
    o.select(big, x0, x)
}

/// x - kπ for an integer-valued k (three-part Cody-Waite, exact to about 2^-70 k).
fn reduce_pi<O: Ops>(o: &mut O, x: O::F, k: O::F) -> O::F {
    let nk = o.neg(k);
    let [a, b, c] = PI3.map(|p| o.c(p));
    let r = o.fma(nk, a, x);
    let r = o.fma(nk, b, r);
    o.fma(nk, c, r)
}

/// `v` with its sign flipped when the integer in the low mantissa bits of `t` (a sum with
/// [`MAGIC`]) is odd.
fn flip_if_odd<O: Ops>(o: &mut O, v: O::F, t: O::F) -> O::F {
    let tb = o.bits(t);
    let sign = o.shl(tb, 31);
    let vb = o.bits(v);
    let vb = o.ixor(vb, sign);
    o.float_of_bits(vb)
}

/// sin(x) = (-1)^k sin(x - kπ), k the integer nearest x/π.
pub fn sin<O: Ops>(o: &mut O, x: O::F) -> O::F {
    let x = trig_arg(o, x);
    let inv_pi = o.c(std::f32::consts::FRAC_1_PI);
    let magic = o.c(MAGIC);
    let t = o.fma(x, inv_pi, magic);
    let k = o.sub(t, magic);
    let r = reduce_pi(o, x, k);
    let s = sin_poly(o, r);
    flip_if_odd(o, s, t)
}

/// cos(x) = (-1)^q sin(x - (q - 1/2)π), q the integer nearest x/π + 1/2.
pub fn cos<O: Ops>(o: &mut O, x: O::F) -> O::F {
    let x = trig_arg(o, x);
    let inv_pi = o.c(std::f32::consts::FRAC_1_PI);
    let half = o.c(0.5);
    let magic = o.c(MAGIC);
    let t = o.fma(x, inv_pi, half);
    let t = o.add(t, magic);
    let q = o.sub(t, magic);
    let j = o.sub(q, half);
    let r = reduce_pi(o, x, j);
    let s = sin_poly(o, r);
    flip_if_odd(o, s, t)
}

/// tan(x) = sin(x) / cos(x).
pub fn tan<O: Ops>(o: &mut O, x: O::F) -> O::F {
    let s = sin(o, x);
    let c = cos(o, x);
    o.div(s, c)
}

/// a_0 + z (a_1 + z (... a_n)) for coefficients highest first: `cs[0]` multiplies z^n.
fn horner<O: Ops>(o: &mut O, z: O::F, cs: &[f32]) -> O::F {
    let mut p = o.c(cs[0]);
    for &k in &cs[1..] {
        let k = o.c(k);
        p = o.fma(p, z, k);
    }
    p
}

/// The same polynomial as [`horner`] (coefficients highest first) in Estrin's scheme:
/// pairs a_2i + a_2i+1 z, then pairs of those with z^2, and so on, a dependency chain of
/// about log2(n) multiply-adds instead of n. `zz` is z^2.
fn estrin<O: Ops>(o: &mut O, z: O::F, zz: O::F, cs: &[f32]) -> O::F {
    let mut terms: Vec<O::F> = cs
        .rchunks(2)
        .map(|pair| match pair {
            [hi, lo] => {
                let (hi, lo) = (o.c(*hi), o.c(*lo));
                o.fma(hi, z, lo)
            }
            [only] => o.c(*only),
            _ => unreachable!("rchunks(2) gives one or two"),
        })
        .collect();
    let mut x = zz;
    while terms.len() > 1 {
        terms = terms
            .chunks(2)
            .map(|pair| match pair {
                [lo, hi] => o.fma(*hi, x, *lo),
                [only] => *only,
                _ => unreachable!("chunks(2) gives one or two"),
            })
            .collect();
        if terms.len() > 1 {
            x = o.mul(x, x);
        }
    }
    terms[0]
}

/// Above this e^x overflows (ln of the largest f32).
const EXP_HI: f32 = 88.722_84;
/// Below this e^x is under 2^-125 and is flushed to 0 (the scale 2^(k-1) must be a normal
/// float).
const EXP_LO: f32 = -86.9;

/// e^x = 2^k e^r, k the integer nearest x log2(e), r = x - k ln 2 in [-ln2/2, ln2/2], e^r =
/// 1 + r + r^2 (a0 + a1 r + ... + a4 r^4) (a minimax fit of relative error).
///
/// Results below 2^-125 (x < -86.9) are flushed to 0; above ln(f32::MAX) they are +Inf;
/// NaN stays NaN.
pub fn exp<O: Ops>(o: &mut O, x: O::F) -> O::F {
    let log2e = o.c(std::f32::consts::LOG2_E);
    let magic = o.c(MAGIC);
    let t = o.fma(x, log2e, magic);
    let k = o.sub(t, magic);
    let nk = o.neg(k);
    // ln 2 = C1 + C2 (Cephes): C1 has trailing zero bits, so k C1 is exact.
    let (c1, c2) = (o.c(0.693_359_4), o.c(-2.121_944_4e-4));
    let r = o.fma(nk, c1, x);
    let r = o.fma(nk, c2, r);
    let rr = o.mul(r, r);
    let p = estrin(
        o,
        r,
        rr,
        &[
            1.381_446_7e-3,
            8.368_781e-3,
            4.166_839_3e-2,
            1.666_652e-1,
            4.999_999_4e-1,
        ],
    );
    let e = o.fma(rr, p, r);
    let one = o.c(1.0);
    let e = o.add(e, one);
    // 2^(k-1) from k in the low bits of t (a sum with MAGIC, whose low 22 mantissa bits
    // are 0): the exponent field k - 1 + 127; then the factor 2.
    let tb = o.bits(t);
    let bias = o.ic(126);
    let sb = o.iadd(tb, bias);
    let sb = o.shl(sb, 23);
    let scale = o.float_of_bits(sb);
    let e = o.mul(e, scale);
    let e = o.add(e, e);
    let (lo, hi) = (o.c(EXP_LO), o.c(EXP_HI));
    let inf = o.c(f32::INFINITY);
    let over = o.lt(hi, x);
    let e = o.select(over, inf, e);
    let under = o.lt(x, lo);
    let zero = o.c(0.0);
    o.select(under, zero, e)
}

/// ln(x) for x >= 0 (and NaN): x = 2^e m with m in [2/3, 4/3), ln x = e ln 2 + ln(1 + f),
/// f = m - 1, ln(1 + f) = f + f^2 P(f) (P of degree 7, a minimax fit of absolute error).
/// Subnormals are scaled into the normal range first; ln(0) = -Inf, ln(+Inf) = +Inf.
fn ln_nonneg<O: Ops>(o: &mut O, x: O::F) -> O::F {
    let tiny = o.c(f32::MIN_POSITIVE);
    let small = o.lt(x, tiny);
    let scale = o.c(8_388_608.0);
    let xs = o.mul(x, scale);
    let xs = o.select(small, xs, x);
    let m23 = o.c(-23.0);
    let zero = o.c(0.0);
    let eadj = o.select(small, m23, zero);
    // e = floor(log2(xs / (2/3))): the bits of xs less those of 2/3, shifted.
    let b = o.bits(xs);
    let two_thirds = o.ic(0x3f2a_aaab);
    let i = o.isub(b, two_thirds);
    let eb = o.sshr(i, 23);
    let es = o.shl(eb, 23);
    let mb = o.isub(b, es);
    let m = o.float_of_bits(mb);
    let one = o.c(1.0);
    let f = o.sub(m, one);
    let ff = o.mul(f, f);
    let p = estrin(
        o,
        f,
        ff,
        &[
            1.459_294_4e-1,
            -1.563_629_5e-1,
            1.386_523_4e-1,
            -1.636_396_8e-1,
            2.002_057_6e-1,
            -2.501_108_3e-1,
            3.333_299_2e-1,
            -4.999_987_8e-1,
        ],
    );
    let y = o.fma(ff, p, f);
    let e = o.to_float(eb);
    let e = o.add(e, eadj);
    let ln2 = o.c(std::f32::consts::LN_2);
    let y = o.fma(e, ln2, y);
    // 0 gives -Inf; +Inf and NaN give themselves.
    let is_zero = o.eq(x, zero);
    let ninf = o.c(f32::NEG_INFINITY);
    let y = o.select(is_zero, ninf, y);
    let inf = o.c(f32::INFINITY);
    let finite = o.lt(x, inf);
    o.select(finite, y, x)
}

/// ln(x): [`ln_nonneg`], NaN below 0.
pub fn ln<O: Ops>(o: &mut O, x: O::F) -> O::F {
    let y = ln_nonneg(o, x);
    let zero = o.c(0.0);
    let neg = o.lt(x, zero);
    let nan = o.c(f32::NAN);
    o.select(neg, nan, y)
}

/// |x|^y = e^(y ln |x|): [`pow`] without the sign of negative bases (what it gives for
/// every x when y is not an integer).
pub fn pow_abs<O: Ops>(o: &mut O, x: O::F, y: O::F) -> O::F {
    let ax = o.abs(x);
    let l = ln_nonneg(o, ax);
    let t = o.mul(y, l);
    exp(o, t)
}

/// x^y for x > 0 as e^(y ln x); for x < 0 the power of |x|, negated for odd integer y (the
/// caller applies its node's guards for zero and negative bases).
pub fn pow<O: Ops>(o: &mut O, x: O::F, y: O::F) -> O::F {
    let p = pow_abs(o, x, y);
    // Odd integer y: floor(y / 2) * 2 != y and floor(y) == y.
    let half = o.c(0.5);
    let h = o.mul(y, half);
    let fh = o.floor(h);
    let odd = o.ne(fh, h);
    let fy = o.floor(y);
    let int = o.eq(fy, y);
    let odd_int = o.and(odd, int);
    let zero = o.c(0.0);
    let neg = o.lt(x, zero);
    let flip = o.and(neg, odd_int);
    let np = o.neg(p);
    o.select(flip, np, p)
}

/// atan2(y, x): t = min(|x|, |y|) / max(|x|, |y|) in [0, 1], atan(t) = t + t^3 Q(t^2) (Q of
/// degree 6, a minimax fit of absolute error), then the octant: π/2 - a when |y| > |x|,
/// π - a for a negative x (-0 included), the sign of y.
pub fn atan2<O: Ops>(o: &mut O, y: O::F, x: O::F) -> O::F {
    let ax = o.abs(x);
    let ay = o.abs(y);
    let steep = o.lt(ax, ay);
    let mx = o.select(steep, ay, ax);
    let mn = o.select(steep, ax, ay);
    let t = o.div(mn, mx);
    // Equal magnitudes (both infinite too) give 1; both zero give 0.
    let one = o.c(1.0);
    let same = o.eq(mn, mx);
    let t = o.select(same, one, t);
    let zero = o.c(0.0);
    let z0 = o.eq(mx, zero);
    let t = o.select(z0, zero, t);
    let z = o.mul(t, t);
    let zz = o.mul(z, z);
    let p = estrin(
        o,
        z,
        zz,
        &[
            -4.355_400_3e-3,
            2.304_011_8e-2,
            -5.777_356_4e-2,
            9.794_233e-2,
            -1.397_658_1e-1,
            1.996_270_4e-1,
            -3.333_166e-1,
        ],
    );
    let tz = o.mul(t, z);
    let a = o.fma(tz, p, t);
    // Octant fixes.
    let hp = o.c(std::f32::consts::FRAC_PI_2);
    let ha = o.sub(hp, a);
    let a = o.select(steep, ha, a);
    let pi = o.c(std::f32::consts::PI);
    let xb = o.bits(x);
    let xneg = o.ineg(xb);
    let pa = o.sub(pi, a);
    let a = o.select(xneg, pa, a);
    let yb = o.bits(y);
    let yneg = o.ineg(yb);
    let na = o.neg(a);
    let a = o.select(yneg, na, a);
    // NaN in, NaN out.
    let xn = o.ne(x, x);
    let a = o.select(xn, x, a);
    let yn = o.ne(y, y);
    o.select(yn, y, a)
}

/// asin of s in [-1/2, 1/2] given z = s^2 (or of sqrt(z) for s = sqrt(z)): s + s z P(z),
/// Cephes' asinf polynomial.
fn asin_poly<O: Ops>(o: &mut O, s: O::F, z: O::F) -> O::F {
    let p = horner(
        o,
        z,
        &[
            4.216_32e-2,
            2.418_131_2e-2,
            4.547_002_6e-2,
            7.495_300_3e-2,
            1.666_675_2e-1,
        ],
    );
    let sz = o.mul(s, z);
    o.fma(sz, p, s)
}

/// For |x| > 1/2 (`big`): z = (1 - |x|) / 2 and s = sqrt(z); else z = x^2 and s = x.
fn asin_arg<O: Ops>(o: &mut O, x: O::F) -> (O::B, O::F, O::F) {
    let a = o.abs(x);
    let half = o.c(0.5);
    let big = o.lt(half, a);
    let one = o.c(1.0);
    let d = o.sub(one, a);
    let zb = o.mul(d, half);
    let sb = o.sqrt(zb);
    let zs = o.mul(x, x);
    let z = o.select(big, zb, zs);
    let s = o.select(big, sb, x);
    (big, s, z)
}

/// asin(x) (Cephes asinf): for |x| > 1/2, π/2 - 2 asin(sqrt((1 - |x|) / 2)) with the sign
/// of x. NaN outside [-1, 1].
pub fn asin<O: Ops>(o: &mut O, x: O::F) -> O::F {
    let (big, s, z) = asin_arg(o, x);
    let r = asin_poly(o, s, z);
    let hp = o.c(std::f32::consts::FRAC_PI_2);
    let m2 = o.c(-2.0);
    let rb = o.fma(m2, r, hp);
    // The upper range computed |asin|: give it x's sign.
    let xb = o.bits(x);
    let xneg = o.ineg(xb);
    let nrb = o.neg(rb);
    let rb = o.select(xneg, nrb, rb);
    o.select(big, rb, r)
}

/// acos(x) (Cephes acosf): 2 asin(sqrt((1 - x) / 2)) above 1/2, π - that below -1/2,
/// π/2 - asin(x) between. NaN outside [-1, 1].
pub fn acos<O: Ops>(o: &mut O, x: O::F) -> O::F {
    let (big, s, z) = asin_arg(o, x);
    let r = asin_poly(o, s, z);
    let hp = o.c(std::f32::consts::FRAC_PI_2);
    let mid = o.sub(hp, r);
    let r2 = o.add(r, r);
    let pi = o.c(std::f32::consts::PI);
    let low = o.sub(pi, r2);
    let xb = o.bits(x);
    let xneg = o.ineg(xb);
    let b = o.select(xneg, low, r2);
    o.select(big, b, mid)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Max abs and rel error of `f` against `g` over `n` points spread over [lo, hi]
    /// (uniformly, or log-uniformly when `log`).
    fn err1(
        f: impl Fn(f32) -> f32,
        g: impl Fn(f64) -> f64,
        lo: f64,
        hi: f64,
        n: usize,
        log: bool,
    ) -> (f64, f64) {
        let (mut abs, mut rel) = (0f64, 0f64);
        for i in 0..=n {
            let t = i as f64 / n as f64;
            let x = if log {
                (lo.ln() + t * (hi.ln() - lo.ln())).exp()
            } else {
                lo + t * (hi - lo)
            } as f32;
            let (got, want) = (f(x) as f64, g(x as f64));
            let d = (got - want).abs();
            abs = abs.max(d);
            if want != 0.0 {
                rel = rel.max(d / want.abs());
            }
        }
        (abs, rel)
    }

    fn s(f: fn(&mut Scalar, f32) -> f32) -> impl Fn(f32) -> f32 {
        move |x| f(&mut Scalar, x)
    }

    #[test]
    fn documented_error_bounds_hold() {
        let n = 2_000_000;
        let (a, _) = err1(s(sin), f64::sin, -1e4, 1e4, n, false);
        println!("sin |x|<=1e4: abs {a:.2e}");
        assert!(a <= 1.5e-7, "sin {a:e}");
        let (a, _) = err1(s(cos), f64::cos, -1e4, 1e4, n, false);
        println!("cos |x|<=1e4: abs {a:.2e}");
        assert!(a <= 1.5e-7, "cos {a:e}");
        let (_, r) = err1(
            |x| {
                let v = tan(&mut Scalar, x);
                if v.abs() > 1e3 {
                    (x as f64).tan() as f32
                } else {
                    v
                }
            },
            f64::tan,
            -1e4,
            1e4,
            n,
            false,
        );
        println!("tan: rel {r:.2e}");
        assert!(r <= 2.5e-7, "tan {r:e}");
        let (_, r) = err1(s(exp), f64::exp, -86.9, 88.7, n, false);
        println!("exp: rel {r:.2e}");
        assert!(r <= 1.2e-7, "exp {r:e}");
        let (a, r) = err1(s(ln), f64::ln, 1e-30, 1e30, n, true);
        println!("ln: abs {a:.2e} rel {r:.2e}");
        assert!(r <= 1.3e-7, "ln {r:e}");
        let (a, _) = err1(
            s(ln),
            f64::ln,
            1.0 / std::f64::consts::E,
            std::f64::consts::E,
            n,
            false,
        );
        assert!(a <= 1.2e-7, "ln near 1 {a:e}");
        // pow over a grid of (x, y).
        let mut r = 0f64;
        for i in 1..=2000 {
            for j in 0..=400 {
                let (x, y) = (i as f32 * 0.002, -8.0 + j as f32 * 0.04);
                let want = (x as f64).powf(y as f64);
                if want <= 1e4 {
                    let got = pow(&mut Scalar, x, y) as f64;
                    r = r.max((got - want).abs() / want);
                }
            }
        }
        println!("pow: rel {r:.2e}");
        assert!(r <= 3.5e-6, "pow {r:e}");
        // atan2 over a polar grid.
        let mut a = 0f64;
        for i in 0..1000 {
            for j in 0..2000 {
                let rr = 10f64.powf(-10.0 + 20.0 * i as f64 / 999.0);
                let th = -std::f64::consts::PI + 2.0 * std::f64::consts::PI * j as f64 / 1999.0;
                let (y, x) = ((rr * th.sin()) as f32, (rr * th.cos()) as f32);
                let got = atan2(&mut Scalar, y, x) as f64;
                a = a.max((got - (y as f64).atan2(x as f64)).abs());
            }
        }
        println!("atan2: abs {a:.2e}");
        assert!(a <= 3e-7, "atan2 {a:e}");
        let (a, _) = err1(s(asin), f64::asin, -1.0, 1.0, n, false);
        println!("asin: abs {a:.2e}");
        assert!(a <= 3e-7, "asin {a:e}");
        let (a, _) = err1(s(acos), f64::acos, -1.0, 1.0, n, false);
        println!("acos: abs {a:.2e}");
        assert!(a <= 3e-7, "acos {a:e}");
    }

    #[test]
    fn special_values() {
        let o = &mut Scalar;
        for f in [sin, cos, tan] {
            assert!(f(o, f32::INFINITY).is_nan());
            assert!(f(o, f32::NAN).is_nan());
        }
        assert_eq!(sin(o, 0.0), 0.0);
        assert_eq!(cos(o, 0.0), 1.0);
        assert_eq!(exp(o, 0.0), 1.0);
        assert_eq!(exp(o, 100.0), f32::INFINITY);
        assert_eq!(exp(o, -200.0), 0.0);
        assert!(exp(o, f32::NAN).is_nan());
        // Results below 2^-125 are flushed to 0.
        assert_eq!(exp(o, -100.0), 0.0);
        assert!(exp(o, -86.8) > 0.0);
        assert_eq!(ln(o, 1.0), 0.0);
        assert_eq!(ln(o, 0.0), f32::NEG_INFINITY);
        assert!(ln(o, -1.0).is_nan());
        assert!(ln(o, f32::NAN).is_nan());
        assert_eq!(ln(o, f32::INFINITY), f32::INFINITY);
        let d = ln(o, 1e-45) as f64 - (1e-45f32 as f64).ln();
        assert!(d.abs() < 1e-5, "ln of a subnormal {d:e}");
        assert_eq!(pow(o, -2.0, 3.0), -8.0);
        assert!((pow(o, -2.0, 2.0) - 4.0).abs() < 1e-6);
        assert_eq!(atan2(o, 0.0, 0.0), 0.0);
        assert_eq!(atan2(o, 0.0, -0.0), std::f32::consts::PI);
        let q = atan2(o, f32::INFINITY, f32::INFINITY);
        assert!((q - std::f32::consts::FRAC_PI_4).abs() < 1e-7, "{q}");
        assert_eq!(atan2(o, 1.0, f32::INFINITY), 0.0);
        assert!(atan2(o, f32::NAN, 1.0).is_nan());
        assert!(asin(o, 1.5).is_nan());
        assert!((asin(o, 1.0) - std::f32::consts::FRAC_PI_2).abs() < 1e-7);
        assert!((acos(o, -1.0) - std::f32::consts::PI).abs() < 1e-6);
    }
}
