//! Constant folding at node creation.
//!
//! Only folds whose result is exactly what the evaluators compute at run time are done: IEEE
//! f32 lane arithmetic that is exact by definition, pass-through nodes, channel moves, and
//! conditionals whose selector is constant (which also prunes the branch not taken, so its
//! subgraph is never compiled).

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

fn lanes(g: &Graph, h: Handle) -> Option<&[f32]> {
    konst(g, h).and_then(|v| v.floats())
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

fn lanewise(ty: &Type, a: &[f32], b: &[f32], f: impl Fn(f32, f32) -> f32) -> Option<Value> {
    let n = ty.lanes()?;
    if a.len() != n || !(b.len() == n || b.len() == 1) {
        return None;
    }
    let out: Vec<f32> = (0..n)
        .map(|i| f(a[i], if b.len() == 1 { b[0] } else { b[i] }))
        .collect();
    Some(Value::Floats(ty.clone(), out))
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
        Op::Add | Op::Subtract | Op::Multiply | Op::Divide
            if !matches!(ty, Type::Matrix33 | Type::Matrix44)
                || matches!(op, Op::Add | Op::Subtract) =>
        {
            let (Some(a), Some(b)) = (lanes(g, args[0]), lanes(g, args[1])) else {
                return Folded::No;
            };
            match op {
                Op::Add => lanewise(ty, a, b, |x, y| x + y),
                Op::Subtract => lanewise(ty, a, b, |x, y| x - y),
                Op::Multiply => lanewise(ty, a, b, |x, y| x * y),
                // Division by zero follows docs/semantics.md at run time; fold only
                // non-zero divisors, whose IEEE quotient is the same everywhere.
                _ if b.contains(&0.0) => None,
                _ => lanewise(ty, a, b, |x, y| x / y),
            }
        }
        Op::Combine2 | Op::Combine3 | Op::Combine4 => {
            let mut out = vec![];
            for a in args {
                match lanes(g, *a) {
                    Some(l) => out.extend_from_slice(l),
                    None => return Folded::No,
                }
            }
            (ty.lanes() == Some(out.len())).then(|| Value::Floats(ty.clone(), out))
        }
        // A matrix extract gives a row: left to the interpreter's implementation below.
        Op::Extract if !matches!(g.node(args[0]).ty, Type::Matrix33 | Type::Matrix44) => {
            match (lanes(g, args[0]), konst(g, args[1])) {
                (Some(l), Some(Value::Integer(i))) if *i >= 0 && (*i as usize) < l.len() => {
                    Some(Value::Floats(Type::Float, vec![l[*i as usize]]))
                }
                _ => None,
            }
        }
        Op::Separate2 | Op::Separate3 | Op::Separate4 => lanes(g, args[0])
            .and_then(|l| l.get(output as usize))
            .map(|x| Value::Floats(Type::Float, vec![*x])),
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

/// Ops whose result depends on the shading point, not only on their arguments.
fn reads_context(op: Op) -> bool {
    matches!(
        op,
        Op::Position
            | Op::Normal
            | Op::Tangent
            | Op::Bitangent
            | Op::Texcoord
            | Op::GeomColor
            | Op::GeomPropValue
            | Op::GeomPropValueUniform
            | Op::Frame
            | Op::Time
            | Op::SplitLr
            | Op::SplitTb
            | Op::TransformPoint
            | Op::TransformVector
            | Op::TransformNormal
    )
}

/// Folds any other op whose arguments are all constants by running the f32 interpreter's
/// own implementation of it, so the folded value is exactly what evaluation would give.
fn evaluate(op: Op, output: u32, ty: &Type, args: &[Handle], g: &Graph) -> Option<Value> {
    use crate::interp::{ops, V};
    if reads_context(op) || !ops::supported(op) || ty.is_shader() {
        return None;
    }
    let mut vals: Vec<V<'_, f32>> = Vec::with_capacity(args.len());
    let mut tys: Vec<&Type> = Vec::with_capacity(args.len());
    for a in args {
        let v = konst(g, *a)?;
        if matches!(
            v,
            Value::FloatArray(..) | Value::IntegerArray(_) | Value::StringArray(..)
        ) {
            return None;
        }
        vals.push(V::from_value(v));
        tys.push(&g.node(*a).ty);
    }
    let ctx = mxjit_runtime::ShadingContext::default();
    let cx = ops::Cx {
        args: &vals,
        tys: &tys,
        ty,
        output,
        ctx: &ctx,
    };
    let v = ops::eval(op, &cx);
    match v {
        V::Null | V::Shader { .. } => None,
        v => v.to_value(ty),
    }
}
