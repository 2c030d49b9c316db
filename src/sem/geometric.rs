//! The geometric and application nodes the IR did not lower to shading-context reads
//! (`ir::Geom`): a texture-coordinate or geometric-color set chosen at run time, a
//! geometric property read by name, and the others for completeness.

use super::{Arg, Args, CtxField, Lanes, Ops, Val};
use crate::ops::Op;
use crate::types::Type;
use mxjit_runtime::context::{MAX_GEOMCOLORS, MAX_TEXCOORDS};

/// Evaluates `op`, one of this family's ops (the registry's `Native` entries of the family) for output type `ty`; `None` for another op or arguments of
/// the wrong kind.
pub fn eval<O: Ops>(o: &mut O, op: Op, ty: &Type, a: &Args<'_, O>) -> Option<Val<O>> {
    // Any space but `world` is object space.
    let world = || a.str(0).is_some_and(|s| s == "world");
    let field = match op {
        Op::Position => CtxField::Position(world()),
        Op::Normal => CtxField::Normal(world()),
        Op::Tangent => CtxField::Tangent(world()),
        Op::Bitangent => CtxField::Bitangent(world()),
        Op::Frame => CtxField::Frame,
        Op::Time => CtxField::Time,
        // The set chosen by the index; sets past the context's arrays (and negative
        // indices) read as zeros.
        Op::Texcoord | Op::GeomColor => {
            let n = ty.lanes()?;
            let index = a.int(0)?;
            let (sets, f): (usize, fn(usize) -> CtxField) = if op == Op::Texcoord {
                (MAX_TEXCOORDS, CtxField::Texcoord)
            } else {
                (MAX_GEOMCOLORS, CtxField::GeomColor)
            };
            let zero = o.c(0.0);
            if let Some(i) = o.known_int(index) {
                let l = match usize::try_from(i).ok().filter(|&i| i < sets) {
                    Some(i) => o.ctx_read(f(i)),
                    None => (0..n).map(|_| zero).collect(),
                };
                return Some(Val::F(l.into_iter().take(n).collect()));
            }
            let mut acc: Lanes<O> = (0..n).map(|_| zero).collect();
            for i in 0..sets {
                let l = o.ctx_read(f(i));
                let k = o.ic(i as i32);
                let take = o.ieq(index, k);
                for (v, x) in acc.iter_mut().zip(l) {
                    *v = o.select(take, x, *v);
                }
            }
            return Some(Val::F(acc));
        }
        // The property when the context has it with the output's type, else `default`.
        Op::GeomPropValue | Op::GeomPropValueUniform => {
            // String properties are never read (a shading context does not outlive the
            // call that reads it).
            if ty.is_string() {
                return Some(Val::Arg(1));
            }
            let (found, v) = o.geomprop(a.str(0)?, ty)?;
            let d = a.args.get(1)?;
            return Some(match (v, d) {
                (Val::I(x), Arg::I(y)) => Val::I(o.iselect(found, x, *y)),
                (Val::B(x), Arg::B(y)) => Val::B(o.bselect(found, x, *y)),
                (Val::F(l), d) => {
                    let mut out = Lanes::<O>::new();
                    for (k, x) in l.into_iter().enumerate() {
                        out.push(o.select(found, x, d.lane(k)?));
                    }
                    Val::F(out)
                }
                _ => return None,
            });
        }
        _ => return None,
    };
    Some(Val::F(o.ctx_read(field)))
}
