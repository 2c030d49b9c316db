//! Node semantics, one file per node family. Each family lists the ops it implements
//! (`OPS`) and evaluates them (`eval`). The policy for degenerate inputs is in
//! docs/semantics.md: where the reference GLSL result is defined it is matched (same formula,
//! same operation order, f32 arithmetic); elsewhere the result is finite and documented,
//! following OSL's safe math where it has a rule; nothing traps or panics.

mod adjust;
mod channel;
mod compositing;
mod conditional;
mod linalg;
mod math;
mod procedural;
mod shader;
mod texture;

use mxjit_runtime::{Real, ShadingContext};

use super::value::V;
use crate::ops::Op;
use crate::types::Type;

/// What an op sees: its arguments (in nodedef input order) and their types, its output
/// type and output index, and the shading context.
pub(crate) struct Cx<'a, 'g, R: Real> {
    /// Arguments in nodedef input order.
    pub args: &'a [V<'g, R>],
    /// The output type.
    pub ty: &'a Type,
    /// Which output of a multi-output node.
    pub output: u32,
    /// The shading point.
    pub ctx: &'a ShadingContext,
    /// The node's bound texture files (texture nodes only).
    pub tex: Option<&'a crate::texture::NodeTextures>,
}

impl<'a, 'g, R: Real> Cx<'a, 'g, R> {
    /// Argument `i`.
    pub fn a(&self, i: usize) -> &V<'g, R> {
        &self.args[i]
    }

    /// Lane count of the output (1 for non-float outputs).
    pub fn n(&self) -> usize {
        self.ty.lanes().unwrap_or(1)
    }
}

/// Evaluates a family written in [`crate::sem`]: `f` gets the
/// [`Scalar`](crate::sem::Scalar) instructions, the output's lane count and the arguments
/// (float lanes, integers, booleans), and gives the output (`None`: no value).
pub(super) fn sem_eval<'a, 'g, R: Real>(
    cx: &Cx<'a, 'g, R>,
    f: impl FnOnce(
        &mut crate::sem::Scalar<'a, R>,
        usize,
        &crate::sem::Args<'_, crate::sem::Scalar<'a, R>>,
    ) -> Option<crate::sem::Val<crate::sem::Scalar<'a, R>>>,
) -> V<'g, R> {
    use crate::sem::Arg;
    // On the stack for up to 8 arguments (nothing is initialized beyond those used).
    let buf: smallvec::SmallVec<[Arg<'_, crate::sem::Scalar<'a, R>>; 8]> = cx
        .args
        .iter()
        .map(|a| match a {
            V::I(i) => Arg::I(*i),
            V::B(b) => Arg::B(*b),
            V::S(s) => Arg::S(s),
            _ => Arg::F(a.lanes()),
        })
        .collect();
    let args = crate::sem::Args {
        args: &buf,
        output: cx.output,
    };
    match f(&mut crate::sem::Scalar::new(Some(cx.ctx)), cx.n(), &args) {
        Some(crate::sem::Val::F(l)) => V::f(&l),
        Some(crate::sem::Val::I(i)) => V::I(i),
        Some(crate::sem::Val::B(b)) => V::B(b),
        None => V::Null,
    }
}

/// The larger of `m` and `|x|` (NaN `x` ignored).
pub(super) fn max_abs<R: Real>(m: R, x: R) -> R {
    if x.abs() > m {
        x.abs()
    } else {
        m
    }
}

/// The ops whose value is their first argument, of any type (`dot`).
const PASS: &[Op] = &[Op::Dot];

fn pass<'g, R: Real>(_: Op, cx: &Cx<'_, 'g, R>) -> V<'g, R> {
    cx.args.first().copied().unwrap_or(V::Null)
}

/// True when the interpreter implements `op`.
pub(crate) fn supported(op: Op) -> bool {
    PASS.contains(&op)
        || math::OPS.contains(&op)
        || linalg::OPS.contains(&op)
        || adjust::OPS.contains(&op)
        || compositing::OPS.contains(&op)
        || conditional::OPS.contains(&op)
        || channel::OPS.contains(&op)
        || procedural::OPS.contains(&op)
        || shader::OPS.contains(&op)
        || texture::OPS.contains(&op)
}

/// A family's evaluator.
pub(crate) type EvalFn<R> = for<'a, 'b, 'g> fn(Op, &'b Cx<'a, 'g, R>) -> V<'g, R>;

/// The evaluator of the family that implements `op` (what [`eval`] dispatches to), for
/// callers that evaluate the same op many times.
pub(crate) fn family<R: Real>(op: Op) -> Option<EvalFn<R>> {
    let fams: [(&[Op], EvalFn<R>); 10] = [
        (PASS, pass),
        (math::OPS, math::eval),
        (linalg::OPS, linalg::eval),
        (adjust::OPS, adjust::eval),
        (compositing::OPS, compositing::eval),
        (conditional::OPS, conditional::eval),
        (channel::OPS, channel::eval),
        (procedural::OPS, procedural::eval),
        (shader::OPS, shader::eval),
        (texture::OPS, texture::eval),
    ];
    fams.into_iter()
        .find(|(ops, _)| ops.contains(&op))
        .map(|(_, f)| f)
}

/// Evaluates `op`.
pub(crate) fn eval<'g, R: Real>(op: Op, cx: &Cx<'_, 'g, R>) -> V<'g, R> {
    if PASS.contains(&op) {
        pass(op, cx)
    } else if math::OPS.contains(&op) {
        math::eval(op, cx)
    } else if linalg::OPS.contains(&op) {
        linalg::eval(op, cx)
    } else if adjust::OPS.contains(&op) {
        adjust::eval(op, cx)
    } else if compositing::OPS.contains(&op) {
        compositing::eval(op, cx)
    } else if conditional::OPS.contains(&op) {
        conditional::eval(op, cx)
    } else if channel::OPS.contains(&op) {
        channel::eval(op, cx)
    } else if procedural::OPS.contains(&op) {
        procedural::eval(op, cx)
    } else if shader::OPS.contains(&op) {
        shader::eval(op, cx)
    } else if texture::OPS.contains(&op) {
        texture::eval(op, cx)
    } else {
        V::Null
    }
}
