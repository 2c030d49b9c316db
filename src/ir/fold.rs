//! Constant folding at node creation.
//!
//! Pass-through nodes forward their input; conditionals whose selector is constant forward the
//! branch taken (so the other branch is never compiled, even when it is not constant); any
//! other pure op with constant arguments is evaluated by the f32 interpreter's own code, so a
//! folded value is exactly what evaluation would give.

use super::{Expr, Graph, Handle};
use crate::ops::Op;
use crate::types::{Type, Value};

pub(super) enum Folded {
    /// The node is this constant.
    Const(Value),
    /// The node is this existing node.
    Forward(Handle),
    /// Not folded.
    No,
}

fn konst(g: &Graph, h: Handle) -> Option<&Value> {
    match &g.node(h).expr {
        Expr::Const(v) => Some(v),
        _ => None,
    }
}

/// A selector value as f64 (float or integer or boolean), for conditionals.
fn scalar(g: &Graph, h: Handle) -> Option<f64> {
    match konst(g, h)? {
        Value::Floats(Type::Float, l) => Some(l[0] as f64),
        Value::Integer(i) => Some(*i as f64),
        Value::Boolean(b) => Some(*b as u8 as f64),
        _ => None,
    }
}

pub(super) fn fold(
    op: Op,
    _nodedef: &str,
    output: u32,
    ty: &Type,
    args: &[Handle],
    g: &Graph,
) -> Folded {
    let r = match op {
        // Pass-through nodes.
        Op::Constant | Op::Dot => return Folded::Forward(args[0]),
        Op::IfGreater | Op::IfGreaterEq | Op::IfEqual if args.len() == 4 => {
            let (Some(a), Some(b)) = (scalar(g, args[0]), scalar(g, args[1])) else {
                return Folded::No;
            };
            if a.is_nan() || b.is_nan() {
                return Folded::No;
            }
            let take_first = match op {
                Op::IfGreater => a > b,
                Op::IfGreaterEq => a >= b,
                _ => a == b,
            };
            return Folded::Forward(if take_first { args[2] } else { args[3] });
        }
        Op::Switch if args.len() == 11 => {
            let Some(w) = scalar(g, args[10]) else {
                return Folded::No;
            };
            if w.is_nan() {
                return Folded::No;
            }
            // The reference chain: which < 1 gives in1, [k, k+1) gives in(k+1), >= 10 gives 0.
            if w < 1.0 {
                return Folded::Forward(args[0]);
            }
            if w < 10.0 {
                return Folded::Forward(args[w.floor() as usize]);
            }
            Value::zero(ty)
        }
        _ => evaluate(op, output, ty, args, g),
    };
    match r {
        Some(v) => Folded::Const(v),
        None => Folded::No,
    }
}

/// Ops whose result depends on the shading point, not only on their arguments (the
/// registry's `reads_context`).
fn reads_context(op: Op) -> bool {
    op.info().reads_context
}

/// Folds any other op whose arguments are all constants by running the f32 interpreter's
/// own implementation of it, so the folded value is exactly what evaluation would give.
fn evaluate(op: Op, output: u32, ty: &Type, args: &[Handle], g: &Graph) -> Option<Value> {
    use crate::interp::{ops, V};
    // Texture lookups read files (and image frames the context): never folded.
    if reads_context(op) || crate::texture::reads_files(op) || !ops::supported(op) || ty.is_shader()
    {
        return None;
    }
    let mut vals: Vec<V<'_, f32>> = Vec::with_capacity(args.len());
    for a in args {
        let v = konst(g, *a)?;
        if matches!(
            v,
            Value::FloatArray(..) | Value::IntegerArray(_) | Value::StringArray(..)
        ) {
            return None;
        }
        vals.push(V::from_value(v));
    }
    let ctx = mxjit_runtime::ShadingContext::default();
    let vals: Vec<&V<'_, f32>> = vals.iter().collect();
    let cx = ops::Cx {
        args: &vals,
        ty,
        output,
        ctx: &ctx,
        tex: None,
    };
    let v = ops::eval(op, &cx);
    match v {
        V::Null | V::Shader { .. } => None,
        v => v.to_value(ty),
    }
}
