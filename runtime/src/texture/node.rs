//! The texture nodes' lookups, written once for the interpreter (which calls these
//! functions) and the JIT (which calls the `mxr_image`, `mxr_hextiledimage` and
//! `mxr_hextilednormalmap` entries of `abi.rs` that wrap them).
//!
//! Each function takes the node's bound files ([`NodeTextures`], `None` when the node has
//! none) and its float arguments packed in one array, in the order the constants below
//! give. A node whose file is empty, missing or unreadable gives its `default` input
//! exactly (the reference substitutes a 1 x 1 RGBA8 image of the default, so it quantizes
//! the default to 8 bits and clamps it to [0, 1]).

use super::hextile::{self, HexTiling};
use super::{Binding, Frames, Sampler, Texture};
use crate::Real;

/// The bound files of one texture node, and its string inputs parsed once.
#[derive(Debug)]
pub struct NodeTextures {
    /// One binding per file input, in nodedef order.
    pub files: Vec<Binding>,
    /// Address modes and filter (`image`'s inputs; the defaults for the hex-tiled nodes).
    pub sampler: Sampler,
    /// `framerange` and `frameendaction` (`image`).
    pub frames: Frames,
}

/// Floats of [`image`]: `texcoord` (2), its screen derivatives in x (2) and y (2), then
/// `default` as RGBA (4: its lanes, then zeros, alpha 1).
pub const IMAGE_ARGS: usize = 10;

/// Floats of [`hextiled_image`]: `texcoord` (2), `tiling` (2), `rotation`,
/// `rotationrange` (2), `scale`, `scalerange` (2), `offset`, `offsetrange` (2), `falloff`,
/// `falloffcontrast`, `lumacoeffs` (3), the texcoord derivatives (2 + 2), `default` as
/// RGBA (4).
pub const HEXTILED_IMAGE_ARGS: usize = 26;

/// Floats of [`hextiled_normal`]: `texcoord` (2), `tiling` (2), `rotation`,
/// `rotationrange` (2), `scale`, `scalerange` (2), `offset`, `offsetrange` (2), `falloff`,
/// `strength`, `normal` (3), `tangent` (3), `bitangent` (3), the texcoord derivatives (2 +
/// 2), `default` (3).
pub const HEXTILED_NORMAL_ARGS: usize = 31;

/// Looks up file `i` of the node at `uv` (tile selection, frame) and calls `f` with the
/// texture and the coordinates within the tile; `None` when there is no texture.
fn lookup<R: Real, T>(
    tex: Option<&NodeTextures>,
    i: usize,
    uv: [R; 2],
    frame: i32,
    f: impl FnOnce(&Texture, [R; 2]) -> T,
) -> Option<T> {
    let b = tex?.files.get(i)?;
    b.with([uv[0].to_f64(), uv[1].to_f64()], frame, |t, origin| {
        t.map(|t| f(t, [uv[0] - R::lit(origin[0]), uv[1] - R::lit(origin[1])]))
    })
}

fn v2<R: Real>(a: &[R], i: usize) -> [R; 2] {
    [a[i], a[i + 1]]
}

fn v3<R: Real>(a: &[R], i: usize) -> [R; 3] {
    [a[i], a[i + 1], a[i + 2]]
}

/// `image` ([`IMAGE_ARGS`]) at context frame `frame` with `frameoffset`: the texel
/// filtered over the footprint with the node's address modes and filter, `default` outside
/// the frame range or without a texture.
pub fn image<R: Real>(
    tex: Option<&NodeTextures>,
    frame: f32,
    frameoffset: i32,
    a: &[R; IMAGE_ARGS],
) -> [R; 4] {
    let default = [a[6], a[7], a[8], a[9]];
    let Some(t) = tex else {
        return default;
    };
    let Some(frame) = t.frames.frame(frame, frameoffset) else {
        return default;
    };
    let sampler = t.sampler;
    let (dx, dy) = (v2(a, 2), v2(a, 4));
    lookup(tex, 0, v2(a, 0), frame, |t, uv| {
        t.sample(uv, dx, dy, &sampler, default)
    })
    .unwrap_or(default)
}

/// The tiling inputs starting at float `i` that both hex-tiled nodes share.
fn hex_tiling<R: Real>(a: &[R], i: usize) -> HexTiling<R> {
    HexTiling {
        tiling: v2(a, i),
        rotation: a[i + 2],
        rotation_range: v2(a, i + 3),
        scale: a[i + 5],
        scale_range: v2(a, i + 6),
        offset: a[i + 8],
        offset_range: v2(a, i + 9),
        falloff: a[i + 11],
    }
}

/// `hextiledimage` ([`HEXTILED_IMAGE_ARGS`]), sampled with the reference's defaults
/// (periodic, linear); `default` without a texture.
pub fn hextiled_image<R: Real>(tex: Option<&NodeTextures>, a: &[R; HEXTILED_IMAGE_ARGS]) -> [R; 4] {
    let default = [a[22], a[23], a[24], a[25]];
    lookup(tex, 0, v2(a, 0), 0, |t, uv| {
        let s = Sampler {
            trilinear: tex.is_some_and(|t| t.sampler.trilinear),
            ..Sampler::default()
        };
        let mut sample =
            |st: [R; 2], dx: [R; 2], dy: [R; 2]| t.sample_st(st, dx, dy, &s, [R::lit(0.0); 4]);
        hextile::hextiledimage(
            &mut sample,
            uv,
            v2(a, 18),
            v2(a, 20),
            &hex_tiling(a, 2),
            a[14],
            v3(a, 15),
        )
    })
    .unwrap_or(default)
}

/// `hextilednormalmap` ([`HEXTILED_NORMAL_ARGS`]) with `flip_g`. Without a texture the
/// body runs on the `default` texel (as the reference's 1 x 1 default image).
pub fn hextiled_normal<R: Real>(
    tex: Option<&NodeTextures>,
    flip_g: bool,
    a: &[R; HEXTILED_NORMAL_ARGS],
) -> [R; 3] {
    let tc = v2(a, 0);
    let body = |sample: &mut dyn FnMut([R; 2], [R; 2], [R; 2]) -> [R; 4], uv: [R; 2]| {
        hextile::hextilednormalmap(
            sample,
            uv,
            v2(a, 24),
            v2(a, 26),
            &hex_tiling(a, 2),
            a[14],
            flip_g,
            v3(a, 15),
            v3(a, 18),
            v3(a, 21),
        )
    };
    let r = lookup(tex, 0, tc, 0, |t, uv| {
        let s = Sampler {
            trilinear: tex.is_some_and(|t| t.sampler.trilinear),
            ..Sampler::default()
        };
        let mut sample =
            |st: [R; 2], dx: [R; 2], dy: [R; 2]| t.sample_st(st, dx, dy, &s, [R::lit(0.0); 4]);
        body(&mut sample, uv)
    });
    r.unwrap_or_else(|| {
        let d = [a[28], a[29], a[30], R::lit(1.0)];
        body(&mut |_, _, _| d, tc)
    })
}
