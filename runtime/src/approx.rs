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
//! The polynomials are Cephes' single-precision minimax polynomials (sinf, cosf, expf,
//! logf, atanf) evaluated with FMA after a Cody-Waite range reduction. The measured maximum
//! errors (against f64, tests below; docs/accuracy.md) are:
//!
//! | function | domain | measured max error | bound the test asserts |
//! |---|---|---|---|
//! | sin, cos | \|x\| <= 1e4 | 9.3e-8 absolute | 1e-7 |
//! | tan | \|x\| <= 1e4 where \|tan\| <= 1e3 | 2.3e-7 relative | 2.5e-7 |
//! | exp | -87 <= x <= 88 | 8.3e-8 relative | 1e-7 |
//! | ln | [1e-30, 1e30] | 7.8e-8 relative (1.2e-7 absolute on [1/e, e]) | 1e-7, 1.2e-7 |
//! | pow | x in (0, 4], y in [-8, 8], x^y <= 1e4 | 3.1e-6 relative | 3.5e-6 |
//! | atan2 | \|(y, x)\| in [1e-10, 1e10] | 2.6e-7 absolute | 3e-7 |
//! | asin, acos | [-1, 1] | 1.6e-7, 2.9e-7 absolute | 3e-7 |
//!
//! (`cargo test -p mxjit-runtime approx -- --nocapture` prints the measured figures: 2M
//! points per function, 800k for pow and 2M for atan2.) pow's error is that of e^(y ln x):
//! the rounding of y ln x, about |y ln x| ulps relative.
//!
//! Outside those domains: sin/cos/tan lose accuracy as |x| grows (the reduction carries
//! about 2^-48 of π/2 per step), and give NaN for ±Inf and NaN; exp gives +Inf above
//! 88.72, 0 below -103.9 and NaN for NaN; ln gives -Inf at 0, NaN below 0 and for NaN,
//! +Inf at +Inf; atan2 follows `atan2`'s signs and limits (±0 and ±Inf included), with
//! atan2(±0, ±0) = ±0 or ±π as IEEE gives it.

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

/// π/2 split for the Cody-Waite reduction: the f32 nearest, then the remainders.
const PIO2: [f32; 3] = [1.570_796_4, -4.371_139e-8, -1.715_124_6e-15];

/// sin(x) and cos(x).
pub fn sin_cos<O: Ops>(o: &mut O, x: O::F) -> (O::F, O::F) {
    let two_over_pi = o.c(std::f32::consts::FRAC_2_PI);
    let t = o.mul(x, two_over_pi);
    let k = o.nearest(t);
    let nk = o.neg(k);
    let (p1, p2, p3) = (o.c(PIO2[0]), o.c(PIO2[1]), o.c(PIO2[2]));
    let r = o.fma(nk, p1, x);
    let r = o.fma(nk, p2, r);
    let r = o.fma(nk, p3, r);
    let z = o.mul(r, r);
    // Cephes sinf: r + r z (s1 + z (s2 + z s3)).
    let s = horner(o, z, &[-1.951_529_6e-4, 8.332_161e-3, -1.666_665_5e-1]);
    let rz = o.mul(r, z);
    let s = o.fma(rz, s, r);
    // Cephes cosf: 1 - z/2 + z^2 (c1 + z (c2 + z c3)).
    let c = horner(o, z, &[2.443_315_7e-5, -1.388_731_6e-3, 4.166_664_6e-2]);
    let zz = o.mul(z, z);
    let half = o.c(-0.5);
    let one = o.c(1.0);
    let c0 = o.fma(half, z, one);
    let c = o.fma(zz, c, c0);
    // The quadrant: k mod 4.
    let q = o.to_int(k);
    let three = o.ic(3);
    let q = o.iand(q, three);
    let one_i = o.ic(1);
    let odd = o.iand(q, one_i);
    let odd = o.inz(odd);
    let sin = o.select(odd, c, s);
    let cos = o.select(odd, s, c);
    let two = o.ic(2);
    let sin_neg = o.iand(q, two);
    let sin_neg = o.inz(sin_neg);
    let q1 = o.iadd(q, one_i);
    let cos_neg = o.iand(q1, two);
    let cos_neg = o.inz(cos_neg);
    let ns = o.neg(sin);
    let nc = o.neg(cos);
    (o.select(sin_neg, ns, sin), o.select(cos_neg, nc, cos))
}

/// sin(x).
pub fn sin<O: Ops>(o: &mut O, x: O::F) -> O::F {
    sin_cos(o, x).0
}

/// cos(x).
pub fn cos<O: Ops>(o: &mut O, x: O::F) -> O::F {
    sin_cos(o, x).1
}

/// tan(x) = sin(x) / cos(x).
pub fn tan<O: Ops>(o: &mut O, x: O::F) -> O::F {
    let (s, c) = sin_cos(o, x);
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

/// e^x.
///
/// The clamps to the finite range are selects at the end, off the critical path.
pub fn exp<O: Ops>(o: &mut O, x: O::F) -> O::F {
    let log2e = o.c(std::f32::consts::LOG2_E);
    let t = o.mul(x, log2e);
    let k = o.nearest(t);
    let nk = o.neg(k);
    // ln 2 = C1 + C2 (Cephes).
    let (c1, c2) = (o.c(0.693_359_4), o.c(-2.121_944_4e-4));
    let r = o.fma(nk, c1, x);
    let r = o.fma(nk, c2, r);
    // Cephes' degree-5 polynomial in a shorter dependency chain than Horner's:
    // (a0 + a1 r) + r^2 ((a2 + a3 r) + r^2 (a4 + a5 r)).
    let [a5, a4, a3, a2, a1, a0] = [
        1.987_569_1e-4,
        1.398_199_9e-3,
        8.333_452e-3,
        4.166_579_6e-2,
        1.666_666_5e-1,
        0.5, // Cephes 5.0000001201e-1, the same f32
    ]
    .map(|c| o.c(c));
    let rr = o.mul(r, r);
    let q0 = o.fma(a1, r, a0);
    let q1 = o.fma(a3, r, a2);
    let q2 = o.fma(a5, r, a4);
    let q = o.fma(q2, rr, q1);
    let p = o.fma(q, rr, q0);
    let e = o.fma(p, rr, r);
    let one = o.c(1.0);
    let e = o.add(e, one);
    // 2^k as two factors, so that k down to -150 stays representable.
    let ki = o.to_int(k);
    let k1 = o.sshr(ki, 1);
    let k2 = o.isub(ki, k1);
    let bias = o.ic(127);
    let s1 = o.iadd(k1, bias);
    let s1 = o.shl(s1, 23);
    let s1 = o.float_of_bits(s1);
    let s2 = o.iadd(k2, bias);
    let s2 = o.shl(s2, 23);
    let s2 = o.float_of_bits(s2);
    let e = o.mul(e, s1);
    let e = o.mul(e, s2);
    // Out of range: +Inf above ln(f32::MAX), 0 below -103.97; NaN stays NaN.
    let (lo, hi) = (o.c(-103.972_08), o.c(88.722_84));
    let inf = o.c(f32::INFINITY);
    let over = o.lt(hi, x);
    let e = o.select(over, inf, e);
    let under = o.lt(x, lo);
    let zero = o.c(0.0);
    let e = o.select(under, zero, e);
    let nan = o.ne(x, x);
    o.select(nan, x, e)
}

/// ln(x).
pub fn ln<O: Ops>(o: &mut O, x: O::F) -> O::F {
    // Subnormals are scaled into the normal range first.
    let tiny = o.c(f32::MIN_POSITIVE);
    let small = o.lt(x, tiny);
    let scale = o.c(8_388_608.0);
    let xs = o.mul(x, scale);
    let xs = o.select(small, xs, x);
    let m23 = o.c(-23.0);
    let zero = o.c(0.0);
    let eadj = o.select(small, m23, zero);
    let b = o.bits(xs);
    let eb = o.sshr(b, 23);
    let ff = o.ic(0xff);
    let eb = o.iand(eb, ff);
    let bias = o.ic(127);
    let eb = o.isub(eb, bias);
    let e = o.to_float(eb);
    let e = o.add(e, eadj);
    let mm = o.ic(0x007f_ffff);
    let mb = o.iand(b, mm);
    let one_bits = o.ic(0x3f80_0000);
    let mb = o.ior(mb, one_bits);
    let m = o.float_of_bits(mb);
    // m in [1, 2); above sqrt(2) use m / 2 and e + 1, so that f = m - 1 is in
    // [sqrt(1/2) - 1, sqrt(2) - 1].
    let sqrt2 = o.c(std::f32::consts::SQRT_2);
    let big = o.lt(sqrt2, m);
    let half = o.c(0.5);
    let mh = o.mul(m, half);
    let m = o.select(big, mh, m);
    let one = o.c(1.0);
    let e1 = o.add(e, one);
    let e = o.select(big, e1, e);
    let f = o.sub(m, one);
    let z = o.mul(f, f);
    let p = horner(
        o,
        f,
        &[
            7.037_683_6e-2,
            -1.151_461e-1,
            1.167_699_9e-1,
            -1.242_014_1e-1,
            1.424_932_3e-1,
            -1.666_805_8e-1,
            2.000_071_4e-1,
            -2.499_999_4e-1,
            3.333_333e-1,
        ],
    );
    let fz = o.mul(f, z);
    let y = o.mul(fz, p);
    let c2 = o.c(-2.121_944_4e-4);
    let y = o.fma(e, c2, y);
    let mhalf = o.c(-0.5);
    let y = o.fma(mhalf, z, y);
    let r = o.add(f, y);
    let c1 = o.c(0.693_359_4);
    let r = o.fma(e, c1, r);
    // Special values.
    let inf = o.c(f32::INFINITY);
    let is_inf = o.eq(x, inf);
    let r = o.select(is_inf, inf, r);
    let is_zero = o.eq(x, zero);
    let ninf = o.c(f32::NEG_INFINITY);
    let r = o.select(is_zero, ninf, r);
    let neg = o.lt(x, zero);
    let nan = o.c(f32::NAN);
    let r = o.select(neg, nan, r);
    let is_nan = o.ne(x, x);
    o.select(is_nan, x, r)
}

/// x^y for x > 0 as e^(y ln x); for x < 0 the power of |x|, negated for odd integer y (the
/// caller applies its node's guards for zero and negative bases).
pub fn pow<O: Ops>(o: &mut O, x: O::F, y: O::F) -> O::F {
    let ax = o.abs(x);
    let l = ln(o, ax);
    let t = o.mul(y, l);
    let p = exp(o, t);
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

/// atan2(y, x).
pub fn atan2<O: Ops>(o: &mut O, y: O::F, x: O::F) -> O::F {
    let ax = o.abs(x);
    let ay = o.abs(y);
    let mx = o.max(ax, ay);
    let mn = o.min(ax, ay);
    let t = o.div(mn, mx);
    // Equal magnitudes (both infinite too) give 1; both zero give 0.
    let one = o.c(1.0);
    let same = o.eq(mn, mx);
    let t = o.select(same, one, t);
    let zero = o.c(0.0);
    let z0 = o.eq(mx, zero);
    let t = o.select(z0, zero, t);
    // Cephes atanf on [0, 1]: above tan(pi/8) use (t - 1) / (t + 1) and add pi/4.
    let tp8 = o.c(0.414_213_57);
    let upper = o.lt(tp8, t);
    let tm = o.sub(t, one);
    let tpl = o.add(t, one);
    let tr = o.div(tm, tpl);
    let t = o.select(upper, tr, t);
    let qp = o.c(std::f32::consts::FRAC_PI_4);
    let off = o.select(upper, qp, zero);
    let z = o.mul(t, t);
    let p = horner(
        o,
        z,
        &[
            8.053_744_5e-2,
            -1.387_768_6e-1,
            1.997_771_1e-1,
            -3.333_295e-1,
        ],
    );
    let tz = o.mul(t, z);
    let a = o.fma(tz, p, t);
    let a = o.add(a, off);
    // Octant fixes.
    let hp = o.c(std::f32::consts::FRAC_PI_2);
    let steep = o.lt(ax, ay);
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

/// asin(x) = atan2(x, sqrt((1 - x)(1 + x))).
pub fn asin<O: Ops>(o: &mut O, x: O::F) -> O::F {
    let one = o.c(1.0);
    let a = o.sub(one, x);
    let b = o.add(one, x);
    let ab = o.mul(a, b);
    let c = o.sqrt(ab);
    atan2(o, x, c)
}

/// acos(x) = atan2(sqrt((1 - x)(1 + x)), x).
pub fn acos<O: Ops>(o: &mut O, x: O::F) -> O::F {
    let one = o.c(1.0);
    let a = o.sub(one, x);
    let b = o.add(one, x);
    let ab = o.mul(a, b);
    let s = o.sqrt(ab);
    atan2(o, s, x)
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
        assert!(a <= 1e-7, "sin {a:e}");
        let (a, _) = err1(s(cos), f64::cos, -1e4, 1e4, n, false);
        println!("cos |x|<=1e4: abs {a:.2e}");
        assert!(a <= 1e-7, "cos {a:e}");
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
        let (_, r) = err1(s(exp), f64::exp, -87.0, 88.0, n, false);
        println!("exp: rel {r:.2e}");
        assert!(r <= 1e-7, "exp {r:e}");
        let (a, r) = err1(s(ln), f64::ln, 1e-30, 1e30, n, true);
        println!("ln: abs {a:.2e} rel {r:.2e}");
        assert!(r <= 1e-7, "ln {r:e}");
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
        assert!(exp(o, -100.0) > 0.0, "subnormal results");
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
