//! The [`Real`] trait: the float arithmetic the noise code is generic over.
//!
//! Every algorithm in this crate is written once, generic over `T: Real`, and
//! instantiated for `f32` (the reference-exact precision that matches the GLSL
//! sources bit for bit) and for `f64` (the interpreter's high-precision mode).
//! Integer lattice coordinates and hash values are `i32`/`u32` in both modes.

use core::fmt::Debug;
use core::ops::{Add, Div, Mul, Neg, Sub};

mod sealed {
    pub trait Sealed {}
    impl Sealed for f32 {}
    impl Sealed for f64 {}
}

/// A floating-point type the runtime functions can compute in: `f32` or `f64`.
///
/// The trait is sealed; it exists only so that each algorithm has one source.
/// All methods have the IEEE / Rust standard-library meaning of the same name,
/// except where documented.
pub trait Real:
    sealed::Sealed
    + Copy
    + PartialOrd
    + PartialEq
    + Debug
    + Default
    + Send
    + Sync
    + 'static
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// `0.0`.
    const ZERO: Self;
    /// `1.0`.
    const ONE: Self;
    /// `0.5`.
    const HALF: Self;
    /// `2.0`.
    const TWO: Self;
    /// π rounded to this precision (GLSL `M_PI` as a float literal).
    const PI: Self;

    /// Converts a literal constant, rounding to nearest (used for the
    /// constants that appear in the reference sources, such as `0.6616`).
    fn lit(v: f64) -> Self;
    /// Converts an integer, rounding to nearest (GLSL `float(int)`).
    fn from_i32(v: i32) -> Self;
    /// Converts an unsigned integer, rounding to nearest (GLSL `float(uint)`).
    fn from_u32(v: u32) -> Self;
    /// Widens to `f64` (exact).
    fn to_f64(self) -> f64;
    /// Converts to `i32` with Rust `as` semantics: truncates toward zero,
    /// saturates at `i32::MIN`/`i32::MAX` and maps NaN to 0. Never UB.
    fn to_i32_sat(self) -> i32;
    /// Largest integer not greater than `self`.
    fn floor(self) -> Self;
    /// Smallest integer not less than `self`.
    fn ceil(self) -> Self;
    /// Integer part, rounding toward zero.
    fn trunc(self) -> Self;
    /// Square root (NaN for negative inputs).
    fn sqrt(self) -> Self;
    /// Absolute value.
    fn abs(self) -> Self;
    /// Sine (radians).
    fn sin(self) -> Self;
    /// Cosine (radians).
    fn cos(self) -> Self;
    /// True if neither infinite nor NaN.
    fn is_finite(self) -> bool;
    /// Tangent (radians).
    fn tan(self) -> Self;
    /// Arcsine (NaN outside [-1, 1]).
    fn asin(self) -> Self;
    /// Arccosine (NaN outside [-1, 1]).
    fn acos(self) -> Self;
    /// Four-quadrant arctangent of `self / x` (`self` is y).
    fn atan2(self, x: Self) -> Self;
    /// e^self.
    fn exp(self) -> Self;
    /// Natural logarithm.
    fn ln(self) -> Self;
    /// self^y (IEEE `pow`).
    fn powf(self, y: Self) -> Self;
    /// Rounds half away from zero.
    fn round(self) -> Self;
    /// Rounds half to even.
    fn round_even(self) -> Self;
    /// True for NaN.
    fn is_nan(self) -> bool;
    /// The largest finite value.
    const MAX: Self;
    /// The smallest positive normal value.
    const MIN_POSITIVE: Self;
}

macro_rules! impl_real {
    ($t:ident, $pi:expr) => {
        impl Real for $t {
            const ZERO: Self = 0.0;
            const ONE: Self = 1.0;
            const HALF: Self = 0.5;
            const TWO: Self = 2.0;
            const PI: Self = $pi;

            #[inline(always)]
            fn lit(v: f64) -> Self {
                v as $t
            }
            #[inline(always)]
            fn from_i32(v: i32) -> Self {
                v as $t
            }
            #[inline(always)]
            fn from_u32(v: u32) -> Self {
                v as $t
            }
            #[inline(always)]
            fn to_f64(self) -> f64 {
                self as f64
            }
            #[inline(always)]
            fn to_i32_sat(self) -> i32 {
                self as i32
            }
            #[inline(always)]
            fn floor(self) -> Self {
                $t::floor(self)
            }
            #[inline(always)]
            fn ceil(self) -> Self {
                $t::ceil(self)
            }
            #[inline(always)]
            fn trunc(self) -> Self {
                $t::trunc(self)
            }
            #[inline(always)]
            fn sqrt(self) -> Self {
                $t::sqrt(self)
            }
            #[inline(always)]
            fn abs(self) -> Self {
                $t::abs(self)
            }
            #[inline(always)]
            fn sin(self) -> Self {
                $t::sin(self)
            }
            #[inline(always)]
            fn cos(self) -> Self {
                $t::cos(self)
            }
            #[inline(always)]
            fn is_finite(self) -> bool {
                $t::is_finite(self)
            }
            #[inline(always)]
            fn tan(self) -> Self {
                $t::tan(self)
            }
            #[inline(always)]
            fn asin(self) -> Self {
                $t::asin(self)
            }
            #[inline(always)]
            fn acos(self) -> Self {
                $t::acos(self)
            }
            #[inline(always)]
            fn atan2(self, x: Self) -> Self {
                $t::atan2(self, x)
            }
            #[inline(always)]
            fn exp(self) -> Self {
                $t::exp(self)
            }
            #[inline(always)]
            fn ln(self) -> Self {
                $t::ln(self)
            }
            #[inline(always)]
            fn powf(self, y: Self) -> Self {
                $t::powf(self, y)
            }
            #[inline(always)]
            fn round(self) -> Self {
                $t::round(self)
            }
            #[inline(always)]
            fn round_even(self) -> Self {
                $t::round_ties_even(self)
            }
            #[inline(always)]
            fn is_nan(self) -> bool {
                $t::is_nan(self)
            }
            const MAX: Self = $t::MAX;
            const MIN_POSITIVE: Self = $t::MIN_POSITIVE;
        }
    };
}

impl_real!(f32, core::f32::consts::PI);
impl_real!(f64, core::f64::consts::PI);

/// `min(x, y)` as the reference renderer (Mesa llvmpipe) computes it: IEEE `minNum`, the
/// non-NaN operand when one is NaN (GLSL leaves NaN undefined).
#[inline(always)]
pub fn glsl_min<T: Real>(x: T, y: T) -> T {
    if x.is_nan() || y < x {
        y
    } else {
        x
    }
}

/// `max(x, y)` as llvmpipe computes it: IEEE `maxNum`, the non-NaN operand when one is NaN.
#[inline(always)]
pub fn glsl_max<T: Real>(x: T, y: T) -> T {
    if x.is_nan() || x < y {
        y
    } else {
        x
    }
}

/// `clamp(x, lo, hi)` = `min(max(x, lo), hi)` with the min/max above: NaN gives `lo`, and
/// `lo > hi` (undefined in GLSL) gives `hi`, as llvmpipe does.
#[inline(always)]
pub fn glsl_clamp<T: Real>(x: T, lo: T, hi: T) -> T {
    glsl_min(glsl_max(x, lo), hi)
}
