//! Texture nodes (`image`, `hextiledimage`, `hextilednormalmap`), `heighttonormal` and the
//! color-space transform the builder inserts after color textures. Lookups go through the
//! node's bound files and the runtime's sampler ([`Ops::texture`]:
//! `mxjit_runtime::texture::node`, which the interpreter calls and the JIT calls through
//! its `abi.rs` entries).
//!
//! Texture nodes carry two arguments after their nodedef inputs: the screen derivatives of
//! their coordinate input (see ir/build/derive.rs).

use super::{Arg, Args, Lanes, Ops, Tex, Val};
use crate::ops::Op;
use crate::types::Type;

/// Lane `k` of argument `i`: a one-lane argument broadcasts, missing lanes are 0.
fn lane<O: Ops>(o: &mut O, a: &Args<'_, O>, i: usize, k: usize) -> O::F {
    match a.args.get(i).and_then(|v| v.lane(k)) {
        Some(x) => x,
        None => o.c(0.0),
    }
}

/// Lanes 0..n of argument `i` ([`lane`]) appended to `out`.
fn push<O: Ops>(o: &mut O, out: &mut Vec<O::F>, a: &Args<'_, O>, i: usize, n: usize) {
    for k in 0..n {
        let x = lane(o, a, i, k);
        out.push(x);
    }
}

/// Argument `i` of `n` lanes as RGBA: its lanes, then zeros, alpha 1.
fn rgba<O: Ops>(o: &mut O, out: &mut Vec<O::F>, a: &Args<'_, O>, i: usize, n: usize) {
    for k in 0..4 {
        let x = if k < n {
            lane(o, a, i, k)
        } else if k == 3 {
            o.c(1.0)
        } else {
            o.c(0.0)
        };
        out.push(x);
    }
}

/// The hex-tiling inputs 3 to 10 (tiling to falloff).
fn tiling<O: Ops>(o: &mut O, out: &mut Vec<O::F>, a: &Args<'_, O>) {
    for (i, n) in [
        (3, 2),
        (4, 1),
        (5, 2),
        (6, 1),
        (7, 2),
        (8, 1),
        (9, 2),
        (10, 1),
    ] {
        push(o, out, a, i, n);
    }
}

/// Evaluates `op`, one of this family's ops (the registry's `Native` entries of the family) for output type `ty`; `None` for another op or arguments of
/// the wrong kind.
pub fn eval<O: Ops>(o: &mut O, op: Op, ty: &Type, a: &Args<'_, O>) -> Option<Val<O>> {
    let n = ty.lanes()?;
    let mut f = Vec::with_capacity(32);
    let out = match op {
        // image: file, layer, default, texcoord, uaddressmode, vaddressmode, filtertype,
        // framerange, frameoffset, frameendaction; then d(texcoord)/dx, d(texcoord)/dy.
        // The string inputs were parsed when the node was bound.
        Op::Image => {
            push(o, &mut f, a, 3, 2);
            push(o, &mut f, a, 10, 2);
            push(o, &mut f, a, 11, 2);
            rgba(o, &mut f, a, 2, n);
            let frameoffset = a.int(8)?;
            o.texture(Tex::Image, &f, frameoffset)
        }
        // hextiledimage: file, default, texcoord, tiling, rotation, rotationrange, scale,
        // scalerange, offset, offsetrange, falloff, falloffcontrast, lumacoeffs; then the
        // texcoord derivatives.
        Op::HexTiledImage => {
            push(o, &mut f, a, 2, 2);
            tiling(o, &mut f, a);
            push(o, &mut f, a, 11, 1);
            push(o, &mut f, a, 12, 3);
            push(o, &mut f, a, 13, 2);
            push(o, &mut f, a, 14, 2);
            rgba(o, &mut f, a, 1, n);
            let zero = o.ic(0);
            o.texture(Tex::HexTiledImage, &f, zero)
        }
        // hextilednormalmap: file, default, texcoord, tiling, rotation, rotationrange,
        // scale, scalerange, offset, offsetrange, falloff, strength, flip_g, normal,
        // tangent, bitangent; then the texcoord derivatives.
        Op::HexTiledNormalMap => {
            push(o, &mut f, a, 2, 2);
            tiling(o, &mut f, a);
            push(o, &mut f, a, 11, 1);
            for i in [13, 14, 15] {
                push(o, &mut f, a, i, 3);
            }
            push(o, &mut f, a, 16, 2);
            push(o, &mut f, a, 17, 2);
            push(o, &mut f, a, 1, 3);
            let flip = a.bool(12)?;
            let (one, zero) = (o.ic(1), o.ic(0));
            let flip = o.iselect(flip, one, zero);
            o.texture(Tex::HexTiledNormalMap, &f, flip)
        }
        Op::HeightToNormal => {
            let r = height_to_normal(o, a)?;
            return Some(Val::F(Lanes::<O>::from_slice(&r)));
        }
        // The inserted color-space transform: in (color3 or color4), from, to (indices
        // into `ColorSpace::ALL`). Alpha is kept.
        Op::ColorTransform => {
            let c = match a.args.first()? {
                Arg::F(l) => *l,
                _ => return None,
            };
            let rgb = [0, 1, 2].map(|k| c.get(k).copied());
            let rgb = [rgb[0]?, rgb[1]?, rgb[2]?];
            let (from, to) = (a.int(1)?, a.int(2)?);
            let r = o.cm_convert(from, to, rgb);
            let mut out = Lanes::<O>::from_slice(&r[..n.min(3)]);
            out.extend(c.iter().take(n).skip(3).copied());
            return Some(Val::F(out));
        }
        _ => return None,
    };
    Some(Val::F(out[..n.min(4)].iter().copied().collect()))
}

/// `heighttonormal` (`mx_heighttonormal_vector3`): in, scale, texcoord; then the height at
/// the next pixel in x and in y and the texcoord derivatives. The screen-space gradient
/// of the height (scaled by `scale / 16`, parity with a Sobel filter) and of the texture
/// coordinates give a normal, encoded to [0, 1]; with no footprint (or a degenerate one)
/// it is the flat (0.5, 0.5, 1). Huge footprints overflow the squared length: the vector
/// scaled by its largest component is normalized instead (ordinary inputs keep the
/// reference's arithmetic).
fn height_to_normal<O: Ops>(o: &mut O, a: &Args<'_, O>) -> Option<[O::F; 3]> {
    let (h, scale) = (a.x(0, 0)?, a.x(1, 0)?);
    let (hx, hy) = (a.x(3, 0)?, a.x(4, 0)?);
    let (dx, dy) = (a.v::<2>(5)?, a.v::<2>(6)?);
    let sobel = o.c(1.0 / 16.0);
    let grad = |o: &mut O, g: O::F| {
        let d = o.sub(g, h);
        let s = o.mul(d, scale);
        o.mul(s, sobel)
    };
    let (dhdx, dhdy) = (grad(o, hx), grad(o, hy));
    let t = [dx[0], dx[1], dhdx];
    let b = [dy[0], dy[1], dhdy];
    let cr = |o: &mut O, i: usize, j: usize| {
        let p = o.mul(t[i], b[j]);
        let q = o.mul(b[i], t[j]);
        o.sub(p, q)
    };
    let n = [cr(o, 1, 2), cr(o, 2, 0), cr(o, 0, 1)];
    let sq = |o: &mut O, n: [O::F; 3]| {
        let a0 = o.mul(n[0], n[0]);
        let a1 = o.mul(n[1], n[1]);
        let s = o.add(a0, a1);
        let a2 = o.mul(n[2], n[2]);
        o.add(s, a2)
    };
    let dot = sq(o, n);
    let (zero, one, minus1) = (o.c(0.0), o.c(1.0), o.c(-1.0));
    let flat_n = [zero, zero, one];
    let eps = o.c(1e-8);
    let eps2 = o.mul(eps, eps);
    let small = o.lt(dot, eps2);
    let num = o.eq(dot, dot);
    let nan = o.not(num);
    let flat = o.or(small, nan);
    let down = o.lt(n[2], zero);
    let flipped = n.map(|x| o.mul(x, minus1));
    let n1 = super::select_n(o, down, flipped, n);
    let n1 = super::select_n(o, flat, flat_n, n1);
    // The squared length overflowed: scale by the largest magnitude (NaN lanes ignored).
    let inf = o.c(f64::INFINITY);
    let over = o.eq(dot, inf);
    let mut m = zero;
    for x in n1 {
        let ax = o.abs(x);
        let g = o.gt(ax, m);
        m = o.select(g, ax, m);
    }
    let fin = o.finite(m);
    let pos = o.gt(m, zero);
    let ok = o.and(fin, pos);
    let scaled = n1.map(|x| o.div(x, m));
    let scaled = super::select_n(o, ok, scaled, flat_n);
    let n2 = super::select_n(o, over, scaled, n1);
    let l2 = sq(o, n2);
    let len = o.sqrt(l2);
    let half = o.c(0.5);
    Some(n2.map(|x| {
        let q = o.div(x, len);
        let p = o.mul(q, half);
        o.add(p, half)
    }))
}
