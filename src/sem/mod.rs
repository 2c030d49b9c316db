//! Node semantics written once. Each op's computation is a generic function over [`Ops`],
//! the instructions it may use (IEEE arithmetic, compares, selects): the interpreter runs
//! it with [`Scalar`] on `f32` or `f64` lanes, and codegen emits the same instructions as
//! CLIF (`codegen::jit::ClifSem`), so the JIT's f32 code gives the interpreter's f32 bits by
//! construction, as `mxjit_runtime::approx::Ops` does for the fast approximations.
//!
//! The functions follow the reference GLSL's formulas in their operation order (no fused
//! multiply-add); a branch of the reference is a [`Ops::select`] of both sides, which is the
//! same value because the functions have no side effects and no operation traps (a division
//! by zero on the side not taken is an IEEE value, dropped by the select).
//!
//! Families written here: [`compositing`]. The other families are still the interpreter's
//! own code (`interp::ops`), which the JIT lowers natively or calls as a host kernel.

pub mod compositing;

use mxjit_runtime::real::{glsl_max, glsl_min};
use mxjit_runtime::Real;

/// The instructions node semantics use.
pub trait Ops {
    /// A float lane.
    type F: Copy;
    /// A condition.
    type B: Copy;
    /// A float constant, rounded from `x` to the lane's precision (as `Real::lit`).
    fn c(&mut self, x: f64) -> Self::F;
    /// a + b.
    fn add(&mut self, a: Self::F, b: Self::F) -> Self::F;
    /// a - b.
    fn sub(&mut self, a: Self::F, b: Self::F) -> Self::F;
    /// a * b.
    fn mul(&mut self, a: Self::F, b: Self::F) -> Self::F;
    /// a / b (IEEE: a zero divisor gives an infinity or NaN).
    fn div(&mut self, a: Self::F, b: Self::F) -> Self::F;
    /// |a|.
    fn abs(&mut self, a: Self::F) -> Self::F;
    /// GLSL `min` as llvmpipe computes it (IEEE minNum: the non-NaN operand).
    fn min(&mut self, a: Self::F, b: Self::F) -> Self::F;
    /// GLSL `max` as llvmpipe computes it (IEEE maxNum: the non-NaN operand).
    fn max(&mut self, a: Self::F, b: Self::F) -> Self::F;
    /// a < b (false with NaN).
    fn lt(&mut self, a: Self::F, b: Self::F) -> Self::B;
    /// a <= b (false with NaN).
    fn le(&mut self, a: Self::F, b: Self::F) -> Self::B;
    /// a >= b (false with NaN).
    fn ge(&mut self, a: Self::F, b: Self::F) -> Self::B;
    /// a == b (false with NaN; -0 equals +0).
    fn eq(&mut self, a: Self::F, b: Self::F) -> Self::B;
    /// c ? a : b.
    fn select(&mut self, c: Self::B, a: Self::F, b: Self::F) -> Self::F;
}

/// [`Ops`] evaluated directly on `R` lanes: the interpreter's instructions.
pub struct Scalar<R>(std::marker::PhantomData<R>);

impl<R> Default for Scalar<R> {
    fn default() -> Self {
        Scalar(std::marker::PhantomData)
    }
}

impl<R: Real> Ops for Scalar<R> {
    type F = R;
    type B = bool;
    fn c(&mut self, x: f64) -> R {
        R::lit(x)
    }
    fn add(&mut self, a: R, b: R) -> R {
        a + b
    }
    fn sub(&mut self, a: R, b: R) -> R {
        a - b
    }
    fn mul(&mut self, a: R, b: R) -> R {
        a * b
    }
    fn div(&mut self, a: R, b: R) -> R {
        a / b
    }
    fn abs(&mut self, a: R) -> R {
        a.abs()
    }
    fn min(&mut self, a: R, b: R) -> R {
        glsl_min(a, b)
    }
    fn max(&mut self, a: R, b: R) -> R {
        glsl_max(a, b)
    }
    fn lt(&mut self, a: R, b: R) -> bool {
        a < b
    }
    fn le(&mut self, a: R, b: R) -> bool {
        a <= b
    }
    fn ge(&mut self, a: R, b: R) -> bool {
        a >= b
    }
    fn eq(&mut self, a: R, b: R) -> bool {
        a == b
    }
    fn select(&mut self, c: bool, a: R, b: R) -> R {
        if c {
            a
        } else {
            b
        }
    }
}

/// A lane-wise function of one, two or three float lanes.
pub type Lane1<O> = fn(&mut O, <O as Ops>::F) -> <O as Ops>::F;
/// See [`Lane1`].
pub type Lane2<O> = fn(&mut O, <O as Ops>::F, <O as Ops>::F) -> <O as Ops>::F;
/// See [`Lane1`].
pub type Lane3<O> = fn(&mut O, <O as Ops>::F, <O as Ops>::F, <O as Ops>::F) -> <O as Ops>::F;
/// Four lanes (a color4).
pub type Four<O> = [<O as Ops>::F; 4];

/// GLSL `mix(x, y, a)` as llvmpipe evaluates it: `x + a * (y - x)`.
pub fn mix<O: Ops>(o: &mut O, x: O::F, y: O::F, a: O::F) -> O::F {
    let d = o.sub(y, x);
    let t = o.mul(a, d);
    o.add(x, t)
}

/// `(m * v) + ((1 - m) * bg)`: the blend of a compositing result `v` over `bg` by `m`.
pub fn blend<O: Ops>(o: &mut O, v: O::F, bg: O::F, m: O::F) -> O::F {
    let one = o.c(1.0);
    let mv = o.mul(m, v);
    let k = o.sub(one, m);
    let kb = o.mul(k, bg);
    o.add(mv, kb)
}
