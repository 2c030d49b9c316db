//! The adjustment nodes: contrast, remap, range, smoothstep, luminance, the HSV conversions,
//! hsvadjust, saturate and colorcorrect.
//!
//! Contrast, range, the vector smoothsteps, hsvadjust, saturate and colorcorrect are
//! nodegraphs in the reference; their math is reproduced here node by node, in the graphs'
//! order, with the math family's division, power and sign (so range degenerates exactly as
//! its remap/divide/power/sign nodes would). Degenerate inputs are in
//! docs/semantics.md.

use mxjit_runtime::color::{hsvtorgb, rgbtohsv};
use mxjit_runtime::real::glsl_clamp;
use mxjit_runtime::Real;

use super::math::{safe_div, safe_pow, sign};
use super::Cx;
use crate::interp::value::V;
use crate::ops::Op;

/// The ops this family implements.
pub(super) const OPS: &[Op] = &[
    Op::Contrast,
    Op::Remap,
    Op::Range,
    Op::Smoothstep,
    Op::Luminance,
    Op::RgbToHsv,
    Op::HsvToRgb,
    Op::HsvAdjust,
    Op::Saturate,
    Op::ColorCorrect,
];

/// The default `lumacoeffs` of `saturate` (ACEScg), used by colorcorrect's inner saturate.
const LUMA_DEFAULT: [f64; 3] = [0.2722287, 0.6740818, 0.0536895];

/// Evaluates one of [`OPS`].
pub(super) fn eval<'g, R: Real>(op: Op, cx: &Cx<'_, 'g, R>) -> V<'g, R> {
    match op {
        Op::Contrast => cx.map3(contrast),
        Op::Remap => {
            let (i, il, ih, ol, oh) = (cx.a(0), cx.a(1), cx.a(2), cx.a(3), cx.a(4));
            cx.map(|k| remap(i.lane(k), il.lane(k), ih.lane(k), ol.lane(k), oh.lane(k)))
        }
        Op::Range => {
            let (i, il, ih, g) = (cx.a(0), cx.a(1), cx.a(2), cx.a(3));
            let (ol, oh, clamp) = (cx.a(4), cx.a(5), cx.a(6).bool());
            cx.map(|k| {
                range(
                    i.lane(k),
                    il.lane(k),
                    ih.lane(k),
                    g.lane(k),
                    ol.lane(k),
                    oh.lane(k),
                    clamp,
                )
            })
        }
        Op::Smoothstep => cx.map3(smoothstep),
        Op::Luminance => {
            let c = cx.a(0);
            let l = luminance(rgb(c), rgb(cx.a(1)));
            with_alpha(cx, [l, l, l], c)
        }
        Op::RgbToHsv => with_alpha(cx, rgbtohsv(rgb(cx.a(0))), cx.a(0)),
        Op::HsvToRgb => with_alpha(cx, hsvtorgb(rgb(cx.a(0))), cx.a(0)),
        Op::HsvAdjust => {
            let amount = rgb(cx.a(1));
            let (c, a) = hsvadjust(rgb(cx.a(0)), cx.a(0).lane(3), amount);
            finish(cx, c, a)
        }
        Op::Saturate => {
            let c = cx.a(0);
            let amount = cx.a(1).x();
            let l = luminance(rgb(c), rgb(cx.a(2)));
            // NG: luminance (alpha passes), then mix(bg=gray, fg=in, amount). The grey
            // lanes share `bg` and `amount`, for which llvmpipe lowers mix to the strict
            // form; the alpha lane is the fast form.
            cx.map(|k| {
                if k < 3 {
                    mix_strict(l, c.lane(k), amount)
                } else {
                    mix(c.lane(3), c.lane(3), amount)
                }
            })
        }
        Op::ColorCorrect => {
            let c = cx.a(0);
            let p: [R; 8] = core::array::from_fn(|k| cx.a(k + 1).x());
            finish(cx, colorcorrect(rgb(c), p), c.lane(3))
        }
        _ => V::Null,
    }
}

/// The first three lanes.
fn rgb<R: Real>(v: &V<'_, R>) -> [R; 3] {
    [v.lane(0), v.lane(1), v.lane(2)]
}

/// `rgb` for a color3 output, `rgb` plus the input's alpha for a color4 output.
fn with_alpha<'g, R: Real>(cx: &Cx<'_, 'g, R>, c: [R; 3], input: &V<'_, R>) -> V<'g, R> {
    finish(cx, c, input.lane(3))
}

/// `c` (color3) or `(c, a)` (color4), by the output's lane count.
fn finish<'g, R: Real>(cx: &Cx<'_, 'g, R>, c: [R; 3], a: R) -> V<'g, R> {
    if cx.n() == 4 {
        V::f(&[c[0], c[1], c[2], a])
    } else {
        V::f(&c)
    }
}

use super::mix;

/// GLSL `mix(x, y, a)` in Mesa's strict lowering, `x * (1 - a) + y * a`, which llvmpipe
/// uses when several lanes share both `x` and `a` (saturate's grey lanes; checked bit for
/// bit against the reference).
fn mix_strict<R: Real>(x: R, y: R, a: R) -> R {
    x * (R::ONE - a) + y * a
}

/// NG_contrast: `(in - pivot) * amount + pivot`.
fn contrast<R: Real>(x: R, amount: R, pivot: R) -> R {
    (x - pivot) * amount + pivot
}

/// `outlow + (in - inlow) * (outhigh - outlow) / (inhigh - inlow)`.
fn remap<R: Real>(x: R, inlow: R, inhigh: R, outlow: R, outhigh: R) -> R {
    outlow + safe_div((x - inlow) * (outhigh - outlow), inhigh - inlow)
}

/// NG_range: remap to [0, 1], `pow(|x|, 1 / gamma) * sign(x)`, remap to
/// [outlow, outhigh], then clamp if asked.
fn range<R: Real>(x: R, inlow: R, inhigh: R, gamma: R, outlow: R, outhigh: R, doclamp: bool) -> R {
    let r1 = remap(x, inlow, inhigh, R::ZERO, R::ONE);
    let recip = safe_div(R::ONE, gamma);
    let g = safe_pow(r1.abs(), recip) * sign(r1);
    let r2 = remap(g, R::ZERO, R::ONE, outlow, outhigh);
    if doclamp {
        glsl_clamp(r2, outlow, outhigh)
    } else {
        r2
    }
}

/// `mx_smoothstep_float`: 1 at or above `high`, else 0 at or below `low`, else the GLSL
/// builtin as llvmpipe computes it, `t * (t * (3 - 2t))` with `t` saturated (NaN gives 0).
fn smoothstep<R: Real>(x: R, low: R, high: R) -> R {
    if x >= high {
        R::ONE
    } else if x <= low {
        R::ZERO
    } else {
        let t = (x - low) / (high - low);
        let t = if t > R::ZERO {
            if t > R::ONE {
                R::ONE
            } else {
                t
            }
        } else {
            R::ZERO
        };
        t * (t * (R::lit(3.0) - R::TWO * t))
    }
}

/// `dot(c, w)` in llvmpipe's order: `c.x*w.x + (c.y*w.y + c.z*w.z)`.
fn luminance<R: Real>(c: [R; 3], w: [R; 3]) -> R {
    c[0] * w[0] + (c[1] * w[1] + c[2] * w[2])
}

/// NG_hsvadjust_color3 / color4 on `(rgb, alpha)`; returns `(rgb, alpha)`.
fn hsvadjust<R: Real>(c: [R; 3], alpha: R, amount: [R; 3]) -> ([R; 3], R) {
    let (z, o) = (R::ZERO, R::ONE);
    let hsv = rgbtohsv(c);
    // color4 variant: camount = (amount, 1); hchans = camount * (1,0,0,0);
    // svchans = camount * (0,1,1,0) + (1,0,0,1); tmp = (hsv + hchans) * svchans.
    let cam = [amount[0], amount[1], amount[2], o];
    let inv = [hsv[0], hsv[1], hsv[2], alpha];
    let hmask = [o, z, z, z];
    let smask = [z, o, o, z];
    let sadd = [o, z, z, o];
    let tmp: [R; 4] = core::array::from_fn(|k| {
        let hchans = cam[k] * hmask[k];
        let svchans = cam[k] * smask[k] + sadd[k];
        (inv[k] + hchans) * svchans
    });
    (hsvtorgb([tmp[0], tmp[1], tmp[2]]), tmp[3])
}

/// NG_colorcorrect_color3; `p` is hue, saturation, gamma, lift, gain, contrast,
/// contrastpivot, exposure.
fn colorcorrect<R: Real>(c: [R; 3], p: [R; 8]) -> [R; 3] {
    let [hue, saturation, gamma, lift, gain, amount, pivot, exposure] = p;
    let (hsv, _) = hsvadjust(c, R::ONE, [hue, R::ONE, R::ONE]);
    let w = LUMA_DEFAULT.map(R::lit);
    let l = luminance(hsv, w);
    let sat = hsv.map(|x| mix_strict(l, x, saturation));
    let liftsub = R::ONE - lift;
    let exppwr = safe_pow(R::TWO, exposure);
    sat.map(|x| {
        let g = range(x, R::ZERO, R::ONE, gamma, R::ZERO, R::ONE, false);
        let gained = (g * liftsub + lift) * gain;
        contrast(gained, amount, pivot) * exppwr
    })
}
