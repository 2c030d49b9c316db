//! The math nodes in the interpreter: [`crate::sem::math`] evaluated on `R` lanes.

use mxjit_runtime::Real;

use super::Cx;
use crate::interp::value::V;
use crate::ops::Op;

/// The ops this family implements.
pub(super) const OPS: &[Op] = crate::sem::math::OPS;

/// Evaluates one of [`OPS`].
pub(super) fn eval<'g, R: Real>(op: Op, cx: &Cx<'_, 'g, R>) -> V<'g, R> {
    super::sem_eval(cx, |o, _, args| crate::sem::math::eval(o, op, cx.ty, args))
}
