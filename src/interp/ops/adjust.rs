//! The adjustment nodes in the interpreter: [`crate::sem::adjust`] evaluated on `R` lanes.

use mxjit_runtime::Real;

use super::Cx;
use crate::interp::value::V;
use crate::ops::Op;

/// The ops this family implements.
pub(super) const OPS: &[Op] = crate::sem::adjust::OPS;

/// Evaluates one of [`OPS`].
pub(super) fn eval<'g, R: Real>(op: Op, cx: &Cx<'_, 'g, R>) -> V<'g, R> {
    super::sem_eval(cx, |o, n, args| {
        crate::sem::adjust::eval(o, op, n, args).map(crate::sem::Val::F)
    })
}
