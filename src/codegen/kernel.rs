//! Host kernels: ops that codegen does not lower to CLIF run the interpreter's own f32 op
//! code, called from the generated function. Results are bit-identical to the interpreter
//! by construction (one source of semantics), nothing allocates and nothing panics: the
//! arguments are marshalled through a word buffer in the generated function's frame.
//!
//! Word layout of a value (shared with jit.rs): a float-based value is its lanes as f32
//! bits; an integer its i32 bits; a boolean 0 or 1; a shader its color then transparency
//! (six f32 words); strings and no-value take no words (strings are compile-time data
//! kept here).

use std::mem::MaybeUninit;

use mxjit_runtime::ShadingContext;

use crate::interp::ops::{self, Cx};
use crate::interp::V;
use crate::ops::Op;
use crate::types::Type;

/// Most arguments a kernel takes (the largest stdlib nodedef has fewer inputs).
pub(super) const MAX_ARGS: usize = 32;

/// How one value is laid out in words.
#[derive(Clone, Debug, PartialEq)]
pub(super) enum Kind {
    /// `n` f32 lanes.
    F(u8),
    /// An i32.
    I,
    /// A boolean (0 or 1).
    B,
    /// A compile-time string.
    S(String),
    /// A surface shader (color, transparency).
    Shader,
    /// No value.
    Null,
}

impl Kind {
    /// Words the value takes.
    pub(super) fn words(&self) -> usize {
        match self {
            Kind::F(n) => *n as usize,
            Kind::I | Kind::B => 1,
            Kind::Shader => 6,
            Kind::S(_) | Kind::Null => 0,
        }
    }

    /// The layout of an op's result of type `ty`.
    pub(super) fn of_result(ty: &Type) -> Kind {
        match ty {
            Type::Integer => Kind::I,
            Type::Boolean => Kind::B,
            t if t.is_shader() => Kind::Shader,
            t => match t.lanes() {
                Some(n) => Kind::F(n as u8),
                None => Kind::Null,
            },
        }
    }
}

/// One kernel call site: the op, its argument layouts and types, its result type.
#[derive(Debug)]
pub(super) struct KernelNode {
    pub(super) op: Op,
    /// The interpreter family's evaluator for `op`.
    pub(super) eval: ops::EvalFn<f32>,
    pub(super) ty: Type,
    pub(super) output: u32,
    /// Argument layouts, each at a word offset of the argument buffer.
    pub(super) args: Vec<(Kind, usize)>,
    /// Words of the argument buffer the layouts cover.
    pub(super) arg_words: usize,
    /// The result's layout (`Kind::of_result(ty)`).
    pub(super) result: Kind,
    /// The node's bound texture files (texture nodes only).
    pub(super) tex: Option<std::sync::Arc<crate::texture::NodeTextures>>,
}

/// Reads a value of layout `kind` from `words`.
fn read<'k>(kind: &'k Kind, words: &[u32]) -> V<'k, f32> {
    match kind {
        Kind::F(n) => V::from_fn(*n as usize, |i| f32::from_bits(words[i])),
        Kind::I => V::I(words[0] as i32),
        Kind::B => V::B(words[0] != 0),
        Kind::S(s) => V::S(s),
        Kind::Shader => {
            let w = |i: usize| f32::from_bits(words[i]);
            V::Shader {
                color: [w(0), w(1), w(2)],
                transparency: [w(3), w(4), w(5)],
            }
        }
        Kind::Null => V::Null,
    }
}

/// Writes `v` as a result of layout `kind`; missing lanes and mismatched values give 0.
fn write(kind: &Kind, v: &V<'_, f32>, out: &mut [u32]) {
    out.fill(0);
    match (kind, v) {
        (Kind::F(_), V::F { .. }) => {
            for (o, x) in out.iter_mut().zip(v.lanes()) {
                *o = x.to_bits();
            }
        }
        (Kind::I, V::I(i)) => out[0] = *i as u32,
        (Kind::B, V::B(b)) => out[0] = *b as u32,
        (
            Kind::Shader,
            V::Shader {
                color,
                transparency,
            },
        ) => {
            for (o, x) in out.iter_mut().zip(color.iter().chain(transparency)) {
                *o = x.to_bits();
            }
        }
        _ => {}
    }
}

/// The kernel's signature.
pub(super) type KernelFn =
    unsafe extern "C" fn(*const KernelNode, *const ShadingContext, *const u32, *mut u32);

/// Evaluates `node` on the argument words at `args` into the result words at `out`.
///
/// # Safety
/// `node` points to a live `KernelNode`; `args` holds the words of its argument layouts;
/// `out` has room for the result's words; `ctx` points to a live `ShadingContext`.
pub(super) unsafe extern "C" fn kernel_f32(
    node: *const KernelNode,
    ctx: *const ShadingContext,
    args: *const u32,
    out: *mut u32,
) {
    // SAFETY: guaranteed by the caller (the generated code passes its own buffers).
    let (node, ctx) = unsafe { (&*node, &*ctx) };
    // SAFETY: the buffer holds every argument's words.
    let words = unsafe { std::slice::from_raw_parts(args, node.arg_words) };
    let n = node.args.len().min(MAX_ARGS);
    let mut vals = [const { MaybeUninit::<V<'_, f32>>::uninit() }; MAX_ARGS];
    for (i, (kind, off)) in node.args.iter().take(n).enumerate() {
        vals[i].write(read(kind, &words[*off..]));
    }
    // SAFETY: the first `n` elements were written above; `MaybeUninit<T>` has `T`'s layout.
    let vals = unsafe { std::slice::from_raw_parts(vals.as_ptr() as *const V<'_, f32>, n) };
    let cx = Cx {
        args: vals,
        ty: &node.ty,
        output: node.output,
        ctx,
        tex: node.tex.as_deref(),
    };
    let v = (node.eval)(node.op, &cx);
    // SAFETY: the caller reserved the result's words.
    let out = unsafe { std::slice::from_raw_parts_mut(out, node.result.words()) };
    write(&node.result, &v, out);
}
