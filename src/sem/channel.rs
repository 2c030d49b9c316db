//! The channel nodes: extract, convert, combine, separate.
//!
//! Convert follows the reference nodegraphs: a float (or a boolean or integer, through
//! float) broadcasts to every channel, alpha included; widening pads 0, except the fourth
//! channel, which is 1; narrowing keeps the leading channels; to an integer a float goes
//! towards zero (saturating; NaN gives 0), to a boolean anything non-zero is true. The
//! surfaceshader variants (`surface_unlit` of the colour) are the interpreter's
//! (`interp::ops::channel`). Degenerate inputs are in docs/semantics.md.

use super::{Arg, Args, Lanes, Ops, Val};
use crate::ops::Op;
use crate::types::Type;

/// Evaluates `op`, one of this family's ops (the registry's `Native` entries of the family) with output type `ty`; `None` for another op, a shader
/// output, or an argument of the wrong kind.
pub fn eval<O: Ops>(o: &mut O, op: Op, ty: &Type, a: &Args<'_, O>) -> Option<Val<O>> {
    let lanes = |i: usize| match a.args.get(i) {
        Some(Arg::F(l)) => Some(*l),
        _ => None,
    };
    Some(Val::F(match op {
        Op::Extract => {
            // `in[index]`: a channel of a colour or vector, a row of a matrix (MaterialX
            // matrices are row-major); an index outside the value gives 0 (a zero row).
            let v = lanes(0)?;
            let index = a.int(1)?;
            let width = match v.len() {
                9 => 3,
                16 => 4,
                _ => 1,
            };
            let zero = o.c(0.0);
            if let Some(i) = o.known_int(index) {
                let row = usize::try_from(i).ok().filter(|r| r * width < v.len());
                return Some(Val::F(
                    (0..width)
                        .map(|k| row.map_or(zero, |r| v[r * width + k]))
                        .collect(),
                ));
            }
            (0..width)
                .map(|k| {
                    let mut r = zero;
                    for row in (0..v.len() / width).rev() {
                        let ri = o.ic(row as i32);
                        let is = o.ieq(index, ri);
                        r = o.select(is, v[row * width + k], r);
                    }
                    r
                })
                .collect()
        }
        Op::Convert => match ty {
            // float(bool), float(int).
            Type::Float => smallvec::smallvec![a.scalar(o, 0)?],
            // NG_convert_boolean_integer: ifequal(in, true) ? 1 : 0.
            Type::Integer => {
                return Some(Val::I(match a.args.first()? {
                    Arg::B(b) => {
                        let (one, zero) = (o.ic(1), o.ic(0));
                        o.iselect(*b, one, zero)
                    }
                    Arg::I(i) => *i,
                    Arg::F(l) => o.to_int(*l.first()?),
                    Arg::S(_) | Arg::Null => return None,
                }))
            }
            // NG_convert_integer_boolean: not(ifequal(in, 0)).
            Type::Boolean => {
                return Some(Val::B(match a.args.first()? {
                    Arg::I(i) => {
                        let zero = o.ic(0);
                        let z = o.ieq(*i, zero);
                        o.not(z)
                    }
                    Arg::B(b) => *b,
                    Arg::F(l) => {
                        let zero = o.c(0.0);
                        let z = o.eq(*l.first()?, zero);
                        o.not(z)
                    }
                    Arg::S(_) | Arg::Null => return None,
                }))
            }
            ty => widen(o, a, ty.lanes()?)?,
        },
        Op::Combine2 | Op::Combine3 | Op::Combine4 => {
            // The lanes of the inputs in order (combine2_color4CF, _vector4VF, _vector4VV
            // concatenate a color3/vector3/vector2 with the rest).
            let mut out = smallvec::smallvec![];
            for i in 0..a.args.len() {
                out.extend_from_slice(lanes(i)?);
            }
            out.truncate(ty.lanes()?);
            out
        }
        Op::Separate2 | Op::Separate3 | Op::Separate4 => {
            let v = lanes(0)?;
            smallvec::smallvec![match v.get(a.output as usize) {
                Some(x) => *x,
                None => o.c(0.0),
            }]
        }
        _ => return None,
    }))
}

/// The reference conversion of argument 0 to `n` channels: a scalar (float, integer,
/// boolean) broadcasts; otherwise leading channels are kept and missing ones are 0, except
/// the fourth, which is 1.
fn widen<O: Ops>(o: &mut O, a: &Args<'_, O>, n: usize) -> Option<Lanes<O>> {
    let src: &[O::F] = match a.args.first()? {
        Arg::F(l) if l.len() > 1 => l,
        _ => {
            let x = a.scalar(o, 0)?;
            return Some(smallvec::smallvec![x; n]);
        }
    };
    let (zero, one) = (o.c(0.0), o.c(1.0));
    Some(
        (0..n)
            .map(|k| {
                if k < src.len() {
                    src[k]
                } else if k == 3 {
                    one
                } else {
                    zero
                }
            })
            .collect(),
    )
}
