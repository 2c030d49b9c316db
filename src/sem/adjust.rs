//! The adjustment nodes: contrast, remap, range, smoothstep, luminance, the HSV conversions,
//! hsvadjust, saturate and colorcorrect.
//!
//! Contrast, range, the vector smoothsteps, hsvadjust, saturate and colorcorrect are
//! nodegraphs in the reference; their math is reproduced here node by node, in the graphs'
//! order, with the math family's division, power and sign (so range degenerates exactly as
//! its remap/divide/power/sign nodes would). The HSV conversions are `mx_hsv.glsl`'s, their
//! branches as selects (shared with randomcolor). Degenerate inputs are in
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
            let c = rgbtohsv(o, rgb(0)?);
            finish(c, alpha(0)?)
        }
        Op::HsvToRgb => {
            let c = hsvtorgb(o, rgb(0)?);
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

/// The `range` node with `inlow = 0`, `inhigh = 1` and `gamma = 1`, as the random
/// nodegraphs instantiate it, clamped to `[outlow, outhigh]` when `doclamp`.
pub fn range_unit<O: Ops>(o: &mut O, x: O::F, outlow: O::F, outhigh: O::F, doclamp: bool) -> O::F {
    let (zero, one) = (o.c(0.0), o.c(1.0));
    let r = Remap {
        inlow: zero,
        inhigh: one,
        outlow,
        outhigh,
    };
    let v = range(o, x, &r, one);
    if doclamp {
        clamp(o, v, outlow, outhigh)
    } else {
        v
    }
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

/// `mx_hsvtorgb`: HSV (hue in turns) to RGB, Foley & van Dam, the sextant's branch as
/// selects (a hue that varies from point to point would mispredict a six-way branch).
///
/// `s < 0.0001` gives grey `(v, v, v)`. Otherwise `h = 6 * fract(hue)`, its sextant
/// `hi = int(h)` and `f = h - hi`. When `fract` rounds up to 1 (a hue in `[-2^-25, 0)` in
/// f32), `h` is 6, which the reference takes as sextant 5 with `f = 0`, magenta for red;
/// here it wraps to sextant 0 (`h = 0`), the colour of the hue it is within one rounding
/// of. A NaN or infinite hue takes sextant 0 with a NaN `f`.
pub fn hsvtorgb<O: Ops>(o: &mut O, hsv: [O::F; 3]) -> [O::F; 3] {
    let [h, s, v] = hsv;
    let (one, six) = (o.c(1.0), o.c(6.0));
    let fl = o.floor(h);
    let fr = o.sub(h, fl);
    let h = o.mul(six, fr);
    let wraps = o.ge(h, six);
    let hm = o.sub(h, six);
    let h = o.select(wraps, hm, h);
    let hi = o.to_int(h);
    let hf = o.to_float(hi);
    let f = o.sub(h, hf);
    let one_s = o.sub(one, s);
    let p = o.mul(v, one_s);
    let sf = o.mul(s, f);
    let one_sf = o.sub(one, sf);
    let q = o.mul(v, one_sf);
    let one_f = o.sub(one, f);
    let s1f = o.mul(s, one_f);
    let one_s1f = o.sub(one, s1f);
    let t = o.mul(v, one_s1f);
    // The sextant's permutation per sextant 0..5 (any other `hi` as 5): `[v, t, p]`,
    // `[q, v, p]`, `[p, v, t]`, `[p, q, v]`, `[t, p, v]`, `[v, p, q]`.
    let is: [O::B; 5] = core::array::from_fn(|k| {
        let c = o.ic(k as i32);
        o.ieq(hi, c)
    });
    let r = o.select(is[4], t, v);
    let s23 = o.or(is[2], is[3]);
    let r = o.select(s23, p, r);
    let r = o.select(is[1], q, r);
    let g = o.select(is[3], q, p);
    let s12 = o.or(is[1], is[2]);
    let g = o.select(s12, v, g);
    let g = o.select(is[0], t, g);
    let b = o.select(is[2], t, q);
    let s34 = o.or(is[3], is[4]);
    let b = o.select(s34, v, b);
    let s01 = o.or(is[0], is[1]);
    let b = o.select(s01, p, b);
    let small = o.c(0.0001);
    let grey = o.lt(s, small);
    [r, g, b].map(|x| o.select(grey, v, x))
}

/// `mx_rgbtohsv`: RGB to HSV (hue in turns, in `[0, 1)` for valid input), its branches
/// as selects.
pub fn rgbtohsv<O: Ops>(o: &mut O, c: [O::F; 3]) -> [O::F; 3] {
    let [r, g, b] = c;
    let (zero, one, two, four) = (o.c(0.0), o.c(1.0), o.c(2.0), o.c(4.0));
    let gb = o.min(g, b);
    let mincomp = o.min(r, gb);
    let gb = o.max(g, b);
    let maxcomp = o.max(r, gb);
    let delta = o.sub(maxcomp, mincomp);
    let pos = o.gt(maxcomp, zero);
    let dm = o.div(delta, maxcomp);
    let s = o.select(pos, dm, zero);
    // Hue by the largest channel: red, else green, else blue.
    let d = o.sub(g, b);
    let hr = o.div(d, delta);
    let d = o.sub(b, r);
    let q = o.div(d, delta);
    let hg = o.add(two, q);
    let d = o.sub(r, g);
    let q = o.div(d, delta);
    let hb = o.add(four, q);
    let gmax = o.ge(g, maxcomp);
    let h = o.select(gmax, hg, hb);
    let rmax = o.ge(r, maxcomp);
    let h = o.select(rmax, hr, h);
    let six = o.c(6.0);
    let sixth = o.div(one, six);
    let h = o.mul(h, sixth);
    let neg = o.lt(h, zero);
    let h1 = o.add(h, one);
    let h = o.select(neg, h1, h);
    let grey = o.le(s, zero);
    let h = o.select(grey, zero, h);
    [h, s, maxcomp]
}

/// NG_hsvadjust_color3 / color4 on `(rgb, alpha)`; returns `(rgb, alpha)`.
fn hsvadjust<O: Ops>(o: &mut O, c: [O::F; 3], alpha: O::F, amount: [O::F; 3]) -> ([O::F; 3], O::F) {
    let (z, one) = (o.c(0.0), o.c(1.0));
    let hsv = rgbtohsv(o, c);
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
    (hsvtorgb(o, [tmp[0], tmp[1], tmp[2]]), tmp[3])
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

#[cfg(test)]
mod tests {
    use super::{hsvtorgb, rgbtohsv};
    use crate::sem::Scalar;
    use mxjit_runtime::ShadingContext;

    /// The permutation as `mx_hsv.glsl` writes it, a branch per sextant.
    fn sextant(hi: i32, v: f32, p: f32, q: f32, t: f32) -> [f32; 3] {
        match hi {
            0 => [v, t, p],
            1 => [q, v, p],
            2 => [p, v, t],
            3 => [p, q, v],
            4 => [t, p, v],
            _ => [v, p, q],
        }
    }

    #[test]
    fn hsvtorgb_picks_the_sextants_permutation() {
        let ctx = ShadingContext::default();
        let hues = [
            -1.5f32,
            -0.2,
            0.0,
            0.1,
            0.2,
            0.35,
            0.5,
            0.7,
            0.9,
            0.999_999_94,
            1.0,
            7.3,
        ];
        let hues = hues.into_iter().chain([f32::NAN, f32::INFINITY, 1e30]);
        for h in hues {
            for s in [0.0f32, 0.00005, 0.3, 1.0, 2.0] {
                for v in [0.0f32, 0.5, 1.0, -1.0] {
                    let got = hsvtorgb(&mut Scalar::<f32>::new(&ctx, None), [h, s, v]);
                    let want = if s < 0.0001 {
                        [v, v, v]
                    } else {
                        let x = 6.0 * (h - h.floor());
                        let x = if x >= 6.0 { x - 6.0 } else { x };
                        let hi = x.trunc() as i32;
                        let f = x - hi as f32;
                        let (p, q, t) =
                            (v * (1.0 - s), v * (1.0 - s * f), v * (1.0 - s * (1.0 - f)));
                        sextant(hi, v, p, q, t)
                    };
                    assert_eq!(
                        got.map(f32::to_bits),
                        want.map(f32::to_bits),
                        "hsvtorgb({h}, {s}, {v})"
                    );
                }
            }
        }
    }

    /// `mx_rgbtohsv` as `mx_hsv.glsl` writes it, with its branches.
    fn rgbtohsv_branches(c: [f32; 3]) -> [f32; 3] {
        let [r, g, b] = c;
        // GLSL min and max as llvmpipe computes them: the non-NaN operand.
        let min = |a: f32, b: f32| if b < a || a.is_nan() { b } else { a };
        let max = |a: f32, b: f32| if b > a || a.is_nan() { b } else { a };
        let mincomp = min(r, min(g, b));
        let maxcomp = max(r, max(g, b));
        let delta = maxcomp - mincomp;
        let s = if maxcomp > 0.0 { delta / maxcomp } else { 0.0 };
        let h = if s <= 0.0 {
            0.0
        } else {
            let h = if r >= maxcomp {
                (g - b) / delta
            } else if g >= maxcomp {
                2.0 + (b - r) / delta
            } else {
                4.0 + (r - g) / delta
            };
            let h = h * (1.0 / 6.0);
            if h < 0.0 {
                h + 1.0
            } else {
                h
            }
        };
        [h, s, maxcomp]
    }

    #[test]
    fn rgbtohsv_takes_the_branch_of_the_largest_channel() {
        let ctx = ShadingContext::default();
        let xs = [
            0.0f32,
            -0.0,
            0.25,
            0.5,
            1.0,
            2.0,
            -1.0,
            1e-40,
            3e38,
            f32::INFINITY,
            f32::NAN,
        ];
        for r in xs {
            for g in xs {
                for b in xs {
                    let got = rgbtohsv(&mut Scalar::<f32>::new(&ctx, None), [r, g, b]);
                    let want = rgbtohsv_branches([r, g, b]);
                    let same =
                        |x: f32, y: f32| x.to_bits() == y.to_bits() || (x.is_nan() && y.is_nan());
                    assert!(
                        (0..3).all(|k| same(got[k], want[k])),
                        "rgbtohsv({r}, {g}, {b}): {got:?} against {want:?}"
                    );
                }
            }
        }
    }
}
