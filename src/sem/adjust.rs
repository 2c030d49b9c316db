//! The adjustment nodes: contrast, remap, range, smoothstep, luminance, the HSV conversions,
//! hsvadjust, saturate and colorcorrect.
//!
//! Contrast, range, the vector smoothsteps, hsvadjust, saturate and colorcorrect are
//! nodegraphs in the reference; their math is reproduced here node by node, in the graphs'
//! order, with the math family's division, power and sign (so range degenerates exactly as
//! its remap/divide/power/sign nodes would). The HSV conversions are the runtime's
//! (`mxjit_runtime::color`, shared with randomcolor). Degenerate inputs are in
//! docs/semantics.md.

use super::{
    clamp, hermite, mix, mix_strict, safe_div, safe_pow, saturate, sign, Args, Lanes, Ops,
};
use crate::ops::Op;

/// The default `lumacoeffs` of `saturate` (ACEScg), used by colorcorrect's inner saturate.
const LUMA_DEFAULT: [f64; 3] = [0.2722287, 0.6740818, 0.0536895];

/// Evaluates `op`, one of this family's ops (the registry's `Native` entries of the family), giving `n` output lanes; `None` for an op of another family
/// or an argument of the wrong kind.
pub fn eval<O: Ops>(o: &mut O, op: Op, n: usize, a: &Args<'_, O>) -> Option<Lanes<O>> {
    let rgb = |i: usize| a.v::<3>(i);
    // `c` (color3) or `(c, alpha)` (color4), by the output's lane count.
    let finish = |c: [O::F; 3], alpha: O::F| -> Lanes<O> {
        if n == 4 {
            smallvec::smallvec![c[0], c[1], c[2], alpha]
        } else {
            c.into_iter().collect()
        }
    };
    // The alpha of a color4 input (unused for color3).
    let alpha = |i: usize| a.x(i, 3).or(a.x(i, 0));
    Some(match op {
        Op::Contrast => (0..n)
            .map(|k| Some(contrast(o, a.x(0, k)?, a.x(1, k)?, a.x(2, k)?)))
            .collect::<Option<Lanes<O>>>()?,
        Op::Remap => (0..n)
            .map(|k| {
                let r = Remap {
                    inlow: a.x(1, k)?,
                    inhigh: a.x(2, k)?,
                    outlow: a.x(3, k)?,
                    outhigh: a.x(4, k)?,
                };
                Some(remap(o, a.x(0, k)?, &r))
            })
            .collect::<Option<Lanes<O>>>()?,
        Op::Range => {
            let doclamp = a.bool(6)?;
            (0..n)
                .map(|k| {
                    let r = range(
                        o,
                        a.x(0, k)?,
                        &Remap {
                            inlow: a.x(1, k)?,
                            inhigh: a.x(2, k)?,
                            outlow: a.x(4, k)?,
                            outhigh: a.x(5, k)?,
                        },
                        a.x(3, k)?,
                    );
                    let c = clamp(o, r, a.x(4, k)?, a.x(5, k)?);
                    Some(o.select(doclamp, c, r))
                })
                .collect::<Option<Lanes<O>>>()?
        }
        Op::Smoothstep => (0..n)
            .map(|k| Some(mx_smoothstep(o, a.x(0, k)?, a.x(1, k)?, a.x(2, k)?)))
            .collect::<Option<Lanes<O>>>()?,
        Op::Luminance => {
            let l = luminance(o, rgb(0)?, rgb(1)?);
            finish([l, l, l], alpha(0)?)
        }
        Op::RgbToHsv => {
            let c = o.rgbtohsv(rgb(0)?);
            finish(c, alpha(0)?)
        }
        Op::HsvToRgb => {
            let c = o.hsvtorgb(rgb(0)?);
            finish(c, alpha(0)?)
        }
        Op::HsvAdjust => {
            let (c, al) = hsvadjust(o, rgb(0)?, alpha(0)?, rgb(1)?);
            finish(c, al)
        }
        Op::Saturate => {
            let c: [O::F; 3] = rgb(0)?;
            let amount = a.x(1, 0)?;
            let l = luminance(o, c, rgb(2)?);
            // NG: luminance (alpha passes), then mix(bg=gray, fg=in, amount). The grey
            // lanes share `bg` and `amount`, for which llvmpipe lowers mix to the strict
            // form; the alpha lane is the fast form.
            let grey: [O::F; 3] = core::array::from_fn(|k| mix_strict(o, l, c[k], amount));
            let al = alpha(0)?;
            let am = mix(o, al, al, amount);
            finish(grey, am)
        }
        Op::ColorCorrect => {
            let c = rgb(0)?;
            let mut p = [c[0]; 8];
            for (k, x) in p.iter_mut().enumerate() {
                *x = a.x(k + 1, 0)?;
            }
            let c = colorcorrect(o, c, p);
            finish(c, alpha(0)?)
        }
        _ => return None,
    })
}

/// NG_contrast: `(in - pivot) * amount + pivot`.
fn contrast<O: Ops>(o: &mut O, x: O::F, amount: O::F, pivot: O::F) -> O::F {
    let d = o.sub(x, pivot);
    let m = o.mul(d, amount);
    o.add(m, pivot)
}

/// The bounds of a remap.
struct Remap<F> {
    inlow: F,
    inhigh: F,
    outlow: F,
    outhigh: F,
}

/// `outlow + (in - inlow) * (outhigh - outlow) / (inhigh - inlow)`.
fn remap<O: Ops>(o: &mut O, x: O::F, r: &Remap<O::F>) -> O::F {
    let d = o.sub(x, r.inlow);
    let w = o.sub(r.outhigh, r.outlow);
    let num = o.mul(d, w);
    let den = o.sub(r.inhigh, r.inlow);
    let q = safe_div(o, num, den);
    o.add(r.outlow, q)
}

/// NG_range without its clamp: remap to [0, 1], `pow(|x|, 1 / gamma) * sign(x)`, remap to
/// [outlow, outhigh].
fn range<O: Ops>(o: &mut O, x: O::F, r: &Remap<O::F>, gamma: O::F) -> O::F {
    let (zero, one) = (o.c(0.0), o.c(1.0));
    let r1 = remap(
        o,
        x,
        &Remap {
            inlow: r.inlow,
            inhigh: r.inhigh,
            outlow: zero,
            outhigh: one,
        },
    );
    let recip = safe_div(o, one, gamma);
    let ar = o.abs(r1);
    let p = safe_pow(o, ar, recip);
    let s = sign(o, r1);
    let g = o.mul(p, s);
    remap(
        o,
        g,
        &Remap {
            inlow: zero,
            inhigh: one,
            outlow: r.outlow,
            outhigh: r.outhigh,
        },
    )
}

/// `mx_smoothstep_float`: 1 at or above `high`, else 0 at or below `low`, else the GLSL
/// builtin as llvmpipe computes it, `t * (t * (3 - 2t))` with `t` saturated (NaN gives 0).
fn mx_smoothstep<O: Ops>(o: &mut O, x: O::F, low: O::F, high: O::F) -> O::F {
    let (zero, one) = (o.c(0.0), o.c(1.0));
    let d = o.sub(x, low);
    let w = o.sub(high, low);
    let q = o.div(d, w);
    let t = saturate(o, q);
    let s = hermite(o, t);
    let below = o.le(x, low);
    let r = o.select(below, zero, s);
    let above = o.ge(x, high);
    o.select(above, one, r)
}

/// `dot(c, w)` in llvmpipe's order: `c.x*w.x + (c.y*w.y + c.z*w.z)`.
fn luminance<O: Ops>(o: &mut O, c: [O::F; 3], w: [O::F; 3]) -> O::F {
    let x = o.mul(c[0], w[0]);
    let y = o.mul(c[1], w[1]);
    let z = o.mul(c[2], w[2]);
    let yz = o.add(y, z);
    o.add(x, yz)
}

/// NG_hsvadjust_color3 / color4 on `(rgb, alpha)`; returns `(rgb, alpha)`.
fn hsvadjust<O: Ops>(o: &mut O, c: [O::F; 3], alpha: O::F, amount: [O::F; 3]) -> ([O::F; 3], O::F) {
    let (z, one) = (o.c(0.0), o.c(1.0));
    let hsv = o.rgbtohsv(c);
    // color4 variant: camount = (amount, 1); hchans = camount * (1,0,0,0);
    // svchans = camount * (0,1,1,0) + (1,0,0,1); tmp = (hsv + hchans) * svchans.
    let cam = [amount[0], amount[1], amount[2], one];
    let inv = [hsv[0], hsv[1], hsv[2], alpha];
    let hmask = [one, z, z, z];
    let smask = [z, one, one, z];
    let sadd = [one, z, z, one];
    let tmp: [O::F; 4] = core::array::from_fn(|k| {
        let hchans = o.mul(cam[k], hmask[k]);
        let sv = o.mul(cam[k], smask[k]);
        let svchans = o.add(sv, sadd[k]);
        let s = o.add(inv[k], hchans);
        o.mul(s, svchans)
    });
    (o.hsvtorgb([tmp[0], tmp[1], tmp[2]]), tmp[3])
}

/// NG_colorcorrect_color3; `p` is hue, saturation, gamma, lift, gain, contrast,
/// contrastpivot, exposure.
fn colorcorrect<O: Ops>(o: &mut O, c: [O::F; 3], p: [O::F; 8]) -> [O::F; 3] {
    let [hue, saturation, gamma, lift, gain, amount, pivot, exposure] = p;
    let (zero, one, two) = (o.c(0.0), o.c(1.0), o.c(2.0));
    let (hsv, _) = hsvadjust(o, c, one, [hue, one, one]);
    let w = LUMA_DEFAULT.map(|x| o.c(x));
    let l = luminance(o, hsv, w);
    let sat = hsv.map(|x| mix_strict(o, l, x, saturation));
    let liftsub = o.sub(one, lift);
    let exppwr = safe_pow(o, two, exposure);
    let unit = Remap {
        inlow: zero,
        inhigh: one,
        outlow: zero,
        outhigh: one,
    };
    sat.map(|x| {
        let g = range(o, x, &unit, gamma);
        let gl = o.mul(g, liftsub);
        let gl = o.add(gl, lift);
        let gained = o.mul(gl, gain);
        let ct = contrast(o, gained, amount, pivot);
        o.mul(ct, exppwr)
    })
}
