//! Texture nodes (`image`, `hextiledimage`, `hextilednormalmap`), `heighttonormal` and the
//! color-space transform the builder inserts after color textures. Lookups go through the
//! node's bound files (`crate::texture`) and the runtime's sampler
//! (`mxjit_runtime::texture`), shared with the JIT, which runs this code as a host kernel.
//!
//! Texture nodes carry two arguments after their nodedef inputs: the screen derivatives of
//! their coordinate input (see ir/build/derive.rs). A node whose file is empty, missing or
//! unreadable gives its `default` input exactly (the reference substitutes a 1 x 1 RGBA8
//! image of the default, so it quantizes the default to 8 bits and clamps it to [0, 1]).

use mxjit_runtime::cm::{self, ColorSpace};
use mxjit_runtime::texture::{hextile, Sampler, Texture};
use mxjit_runtime::Real;

use super::Cx;
use crate::interp::value::V;
use crate::ops::Op;

/// The ops this family implements.
pub(super) const OPS: &[Op] = &[
    Op::Image,
    Op::HexTiledImage,
    Op::HexTiledNormalMap,
    Op::HeightToNormal,
    Op::ColorTransform,
];

/// Evaluates one of [`OPS`].
pub(super) fn eval<'g, R: Real>(op: Op, cx: &Cx<'_, 'g, R>) -> V<'g, R> {
    match op {
        Op::Image => image(cx),
        Op::HexTiledImage => hextiled(cx),
        Op::HexTiledNormalMap => hextiled_normal(cx),
        Op::HeightToNormal => height_to_normal(cx),
        Op::ColorTransform => color_transform(cx),
        _ => V::Null,
    }
}

fn v2<R: Real>(v: &V<'_, R>) -> [R; 2] {
    [v.lane(0), v.lane(1)]
}

fn v3<R: Real>(v: &V<'_, R>) -> [R; 3] {
    [v.lane(0), v.lane(1), v.lane(2)]
}

/// A value as RGBA: its lanes, then zeros, alpha 1.
fn rgba<R: Real>(v: &V<'_, R>, n: usize) -> [R; 4] {
    std::array::from_fn(|k| {
        if k < n {
            v.lane(k)
        } else if k == 3 {
            R::lit(1.0)
        } else {
            R::lit(0.0)
        }
    })
}

/// Looks up file `i` of the node at `uv` (tile selection, frame) and calls `f` with the
/// texture and the coordinates within the tile; `None` when there is no texture.
fn lookup<R: Real, T>(
    cx: &Cx<'_, '_, R>,
    i: usize,
    uv: [R; 2],
    frame: i32,
    f: impl FnOnce(&Texture, [R; 2]) -> T,
) -> Option<T> {
    let b = cx.tex?.files.get(i)?;
    b.with([uv[0].to_f64(), uv[1].to_f64()], frame, |t, origin| {
        t.map(|t| f(t, [uv[0] - R::lit(origin[0]), uv[1] - R::lit(origin[1])]))
    })
}

/// `image`: file, layer, default, texcoord, uaddressmode, vaddressmode, filtertype,
/// framerange, frameoffset, frameendaction; then d(texcoord)/dx, d(texcoord)/dy.
fn image<'g, R: Real>(cx: &Cx<'_, 'g, R>) -> V<'g, R> {
    let n = cx.n();
    let default = *cx.a(2);
    // The string inputs (address modes, filter, frame range and end action) were parsed
    // when the node was bound.
    let Some(tex) = cx.tex else {
        return default;
    };
    let Some(frame) = tex.frames.frame(cx.ctx.frame, cx.a(8).int()) else {
        return default;
    };
    let sampler = tex.sampler;
    let border = rgba(&default, n);
    let (dx, dy) = (v2(cx.a(10)), v2(cx.a(11)));
    match lookup(cx, 0, v2(cx.a(3)), frame, |t, uv| {
        t.sample(uv, dx, dy, &sampler, border)
    }) {
        Some(c) => V::from_fn(n, |k| c[k]),
        None => default,
    }
}

/// The tiling inputs (args 3 to 10) both hex-tiled nodes share.
fn hex_tiling<R: Real>(cx: &Cx<'_, '_, R>) -> hextile::HexTiling<R> {
    hextile::HexTiling {
        tiling: v2(cx.a(3)),
        rotation: cx.a(4).x(),
        rotation_range: v2(cx.a(5)),
        scale: cx.a(6).x(),
        scale_range: v2(cx.a(7)),
        offset: cx.a(8).x(),
        offset_range: v2(cx.a(9)),
        falloff: cx.a(10).x(),
    }
}

/// `hextiledimage`: file, default, texcoord, tiling, rotation, rotationrange, scale,
/// scalerange, offset, offsetrange, falloff, falloffcontrast, lumacoeffs; then the
/// texcoord derivatives. Sampled with the reference's defaults (periodic, linear).
fn hextiled<'g, R: Real>(cx: &Cx<'_, 'g, R>) -> V<'g, R> {
    let n = cx.n();
    let default = *cx.a(1);
    let tc = v2(cx.a(2));
    let r = lookup(cx, 0, tc, 0, |t, uv| {
        let s = Sampler::default();
        let mut sample =
            |st: [R; 2], dx: [R; 2], dy: [R; 2]| t.sample_st(st, dx, dy, &s, [R::lit(0.0); 4]);
        hextile::hextiledimage(
            &mut sample,
            uv,
            v2(cx.a(13)),
            v2(cx.a(14)),
            &hex_tiling(cx),
            cx.a(11).x(),
            v3(cx.a(12)),
        )
    });
    match r {
        Some(c) => V::from_fn(n, |k| c[k]),
        None => default,
    }
}

/// `hextilednormalmap`: file, default, texcoord, tiling, rotation, rotationrange, scale,
/// scalerange, offset, offsetrange, falloff, strength, flip_g, normal, tangent,
/// bitangent; then the texcoord derivatives. Without a texture the body runs on the
/// `default` texel (as the reference's 1 x 1 default image).
fn hextiled_normal<'g, R: Real>(cx: &Cx<'_, 'g, R>) -> V<'g, R> {
    let tc = v2(cx.a(2));
    let body = |sample: &mut dyn FnMut([R; 2], [R; 2], [R; 2]) -> [R; 4], uv: [R; 2]| {
        hextile::hextilednormalmap(
            sample,
            uv,
            v2(cx.a(16)),
            v2(cx.a(17)),
            &hex_tiling(cx),
            cx.a(11).x(),
            cx.a(12).bool(),
            v3(cx.a(13)),
            v3(cx.a(14)),
            v3(cx.a(15)),
        )
    };
    let r = lookup(cx, 0, tc, 0, |t, uv| {
        let s = Sampler::default();
        let mut sample =
            |st: [R; 2], dx: [R; 2], dy: [R; 2]| t.sample_st(st, dx, dy, &s, [R::lit(0.0); 4]);
        body(&mut sample, uv)
    });
    let c = r.unwrap_or_else(|| {
        let d = rgba(cx.a(1), 3);
        body(&mut |_, _, _| d, tc)
    });
    V::f(&c)
}

/// `heighttonormal` (`mx_heighttonormal_vector3`): in, scale, texcoord; then the height at
/// the next pixel in x and in y and the texcoord derivatives. The screen-space gradient
/// of the height (scaled by `scale / 16`, parity with a Sobel filter) and of the texture
/// coordinates give a normal, encoded to [0, 1]; with no footprint (or a degenerate one)
/// it is the flat (0.5, 0.5, 1).
fn height_to_normal<'g, R: Real>(cx: &Cx<'_, 'g, R>) -> V<'g, R> {
    let h = cx.a(0).x();
    let scale = cx.a(1).x();
    let sobel = R::lit(1.0 / 16.0);
    let dhdx = (cx.a(3).x() - h) * scale * sobel;
    let dhdy = (cx.a(4).x() - h) * scale * sobel;
    let (dx, dy) = (v2(cx.a(5)), v2(cx.a(6)));
    let t = [dx[0], dx[1], dhdx];
    let b = [dy[0], dy[1], dhdy];
    let mut n = [
        t[1] * b[2] - b[1] * t[2],
        t[2] * b[0] - b[2] * t[0],
        t[0] * b[1] - b[0] * t[1],
    ];
    let dot = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    let eps = R::lit(1e-8);
    if dot < eps * eps || dot.is_nan() {
        n = [R::lit(0.0), R::lit(0.0), R::lit(1.0)];
    } else if n[2] < R::lit(0.0) {
        n = n.map(|x| x * R::lit(-1.0));
    }
    // Huge footprints overflow the squared length: normalize the vector scaled by its
    // largest component instead (ordinary inputs keep the reference's arithmetic).
    if !dot.is_finite() && !dot.is_nan() {
        let m = n
            .iter()
            .fold(R::lit(0.0), |m, x| crate::interp::ops::max_abs(m, *x));
        n = if m.is_finite() && m > R::lit(0.0) {
            n.map(|x| x / m)
        } else {
            [R::lit(0.0), R::lit(0.0), R::lit(1.0)]
        };
    }
    let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    let half = R::lit(0.5);
    V::from_fn(3, |k| n[k] / len * half + half)
}

/// The inserted color-space transform: in (color3 or color4), from, to (indices into
/// `ColorSpace::ALL`). Alpha is kept.
fn color_transform<'g, R: Real>(cx: &Cx<'_, 'g, R>) -> V<'g, R> {
    let c = *cx.a(0);
    let space = |i: i32| ColorSpace::ALL.get(i.max(0) as usize).copied();
    let (Some(from), Some(to)) = (space(cx.a(1).int()), space(cx.a(2).int())) else {
        return c;
    };
    let rgb = cm::convert(from, to, [c.lane(0), c.lane(1), c.lane(2)]);
    V::from_fn(cx.n(), |k| if k < 3 { rgb[k] } else { c.lane(k) })
}
