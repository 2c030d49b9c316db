//! Node semantics, one file per node family. Each family lists the ops it implements
//! (`OPS`) and evaluates them (`eval`). The policy for degenerate inputs is in
//! docs/semantics.md: where the reference GLSL result is defined it is matched (same formula,
//! same operation order, f32 arithmetic); elsewhere the result is finite and documented,
//! following OSL's safe math where it has a rule; nothing traps or panics.

mod procedural;

use mxjit_runtime::{Real, ShadingContext};

use super::value::V;
use crate::ops::Op;
use crate::types::Type;

/// What an op sees: its arguments (in nodedef input order) and their types, its output
/// type and output index, and the shading context.
pub(crate) struct Cx<'a, 'g, R: Real> {
    /// Arguments in nodedef input order (borrowed from the interpreter's slots: a value is
    /// up to 16 lanes, and copying each node's arguments was a fifth of its time).
    pub args: &'a [&'a V<'g, R>],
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
    /// Lane count of the output (1 for non-float outputs).
    pub fn n(&self) -> usize {
        self.ty.lanes().unwrap_or(1)
    }
}

/// Evaluates an op of a family written in [`crate::sem`] ([`crate::sem::eval`]) with the
/// [`Scalar`](crate::sem::Scalar) instructions at the context's shading point. A shader
/// value is six lanes (color, transparency) there.
pub(super) fn sem<'g, R: Real>(op: Op, cx: &Cx<'_, 'g, R>) -> V<'g, R> {
    use crate::sem::Arg;
    // Shader arguments as six contiguous lanes.
    let mut shaders: smallvec::SmallVec<[[R; 6]; 2]> = smallvec::SmallVec::new();
    for a in cx.args {
        if let V::Shader {
            color,
            transparency,
        } = *a
        {
            let mut l = [R::ZERO; 6];
            l[..3].copy_from_slice(color);
            l[3..].copy_from_slice(transparency);
            shaders.push(l);
        }
    }
    let mut next = 0;
    // On the stack for up to 8 arguments (nothing is initialized beyond those used).
    let buf: smallvec::SmallVec<[Arg<'_, crate::sem::Scalar<'_, R>>; 8]> = cx
        .args
        .iter()
        .map(|a| match *a {
            V::I(i) => Arg::I(*i),
            V::B(b) => Arg::B(*b),
            V::S(s) => Arg::S(s),
            V::Null => Arg::Null,
            V::Shader { .. } => {
                next += 1;
                Arg::F(&shaders[next - 1][..])
            }
            V::F { .. } => Arg::F(a.lanes()),
        })
        .collect();
    let args = crate::sem::Args {
        args: &buf,
        output: cx.output,
    };
    let mut o = crate::sem::Scalar::new(cx.ctx, cx.tex);
    match crate::sem::eval(&mut o, op, cx.ty, &args) {
        Some(crate::sem::Val::F(l)) if cx.ty.is_shader() && l.len() == 6 => V::Shader {
            color: [l[0], l[1], l[2]],
            transparency: [l[3], l[4], l[5]],
        },
        Some(crate::sem::Val::F(l)) => V::f(&l),
        Some(crate::sem::Val::I(i)) => V::I(i),
        Some(crate::sem::Val::B(b)) => V::B(b),
        Some(crate::sem::Val::Arg(i)) => cx.args.get(i).map_or(V::Null, |v| **v),
        Some(crate::sem::Val::Null) | None => V::Null,
    }
}

/// True when the interpreter implements `op`.
pub(crate) fn supported(op: Op) -> bool {
    family::<f32>(op).is_some()
}

/// A family's evaluator.
pub(crate) type EvalFn<R> = for<'a, 'b, 'g> fn(Op, &'b Cx<'a, 'g, R>) -> V<'g, R>;

/// The evaluator of the family that implements `op` (what [`eval`] dispatches to), for
/// callers that evaluate the same op many times, as the registry declares it: [`sem`] for
/// the families written in [`crate::sem`], `procedural` for the runtime's node functions.
pub(crate) fn family<R: Real>(op: Op) -> Option<EvalFn<R>> {
    if crate::sem::family(op).is_some() {
        return Some(sem);
    }
    matches!(op.info().lowering, crate::registry::Lowering::Runtime(_))
        .then_some(procedural::eval as EvalFn<R>)
}

/// Evaluates `op`.
pub(crate) fn eval<'g, R: Real>(op: Op, cx: &Cx<'_, 'g, R>) -> V<'g, R> {
    match family::<R>(op) {
        Some(f) => f(op, cx),
        None => V::Null,
    }
}
