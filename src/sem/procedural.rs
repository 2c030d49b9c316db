//! The procedural patterns: the ramps (`ramplr`, `ramptb`, `ramp4`, `ramp`,
//! `ramp_gradient`), the splits (`splitlr`, `splittb`), the shapes (`checkerboard`,
//! `line`, `circle`, `cloverleaf`, `hexagon`, `grid`, `crosshatch`, `tiledcircles`,
//! `tiledcloverleafs`, `tiledhexagons`) and the random nodes (`randomfloat`,
//! `randomcolor`).
//!
//! The reference implements them as nodegraphs (stdlib_ng.mtlx); each function is its
//! graph node by node, in the graph's operation order, with the graph's literal constants
//! and the arithmetic of the reference renderer (Mesa llvmpipe, checked against the
//! oracle): `mix(x, y, t)` is `x + t*(y - x)`; `min`, `max` and `clamp` return the other
//! operand when one is NaN (so `clamp(NaN, lo, hi)` is `lo`, and `lo > hi` gives `hi`); the
//! builtin `smoothstep` is `t*(t*(3 - 2t))` with `t = clamp((x - e0)/(e1 - e0), 0, 1)`
//! saturating NaN to 0; `mod(x, y) = x - y*floor(x/y)`. Where the reference GLSL is
//! undefined (a division by zero, `sqrt` of a negative number, `atan(0, 0)`) the OSL
//! safe-math value is used (docs/semantics.md). The graphs' `ifgreater`/`switch` nodes
//! are selects of both sides.

use super::adjust::{hsvtorgb, range_unit};
use super::{
    clamp, fmod, mix, safe_atan2, safe_div, safe_sqrt, select_n, smoothstep, Args, Lanes, Ops,
};
use crate::ops::Op;

/// Evaluates `op`, one of this family's ops (the registry's `Native` entries of the family), giving `n` output lanes; `None` for an op of another family
/// or an argument of the wrong kind.
pub fn eval<O: Ops>(o: &mut O, op: Op, n: usize, a: &Args<'_, O>) -> Option<Lanes<O>> {
    let (zero, one) = (o.c(0.0), o.c(1.0));
    let lanes = |o: &mut O, f: &mut dyn FnMut(&mut O, usize) -> Option<O::F>| {
        (0..n).map(|i| f(o, i)).collect::<Option<Lanes<O>>>()
    };
    Some(match op {
        Op::RampLr => {
            // mix(valuel, valuer, clamp(texcoord.x, 0, 1))
            let t = clamp(o, a.x(2, 0)?, zero, one);
            lanes(o, &mut |o, i| Some(mix(o, a.x(0, i)?, a.x(1, i)?, t)))?
        }
        Op::RampTb => {
            // mix(valueb, valuet, clamp(texcoord.y, 0, 1))
            let t = clamp(o, a.x(2, 1)?, zero, one);
            lanes(o, &mut |o, i| Some(mix(o, a.x(1, i)?, a.x(0, i)?, t)))?
        }
        Op::Ramp4 => {
            // NG_ramp4_*: clamp(texcoord) gives s, t; mix(bl..br, tl..tr by s) by t.
            let s = clamp(o, a.x(4, 0)?, zero, one);
            let t = clamp(o, a.x(4, 1)?, zero, one);
            lanes(o, &mut |o, i| {
                let top = mix(o, a.x(0, i)?, a.x(1, i)?, s);
                let bot = mix(o, a.x(2, i)?, a.x(3, i)?, s);
                Some(mix(o, bot, top, t))
            })?
        }
        // Arguments 4 and 5 are the screen derivatives of `texcoord` (ir/build/derive.rs).
        Op::SplitLr => {
            let s = aastep(o, a.x(2, 0)?, a.x(3, 0)?, a.x(4, 0)?, a.x(5, 0)?);
            lanes(o, &mut |o, i| Some(mix(o, a.x(0, i)?, a.x(1, i)?, s)))?
        }
        Op::SplitTb => {
            let s = aastep(o, a.x(2, 0)?, a.x(3, 1)?, a.x(4, 1)?, a.x(5, 1)?);
            lanes(o, &mut |o, i| Some(mix(o, a.x(1, i)?, a.x(0, i)?, s)))?
        }
        Op::RampGradient => {
            let g = Gradient {
                x: a.x(0, 0)?,
                interval1: a.x(1, 0)?,
                interval2: a.x(2, 0)?,
                color1: a.v(3)?,
                color2: a.v(4)?,
                interpolation: a.int(5)?,
                prev: a.v(6)?,
                interval_num: a.int(7)?,
                num_intervals: a.int(8)?,
            };
            ramp_gradient(o, g).into_iter().collect()
        }
        Op::Ramp => ramp(o, a)?.into_iter().collect(),
        Op::Checkerboard => checkerboard(o, a)?.into_iter().collect(),
        Op::Line => smallvec::smallvec![line(o, a.v(0)?, a.v(1)?, a.x(2, 0)?, a.v(3)?, a.v(4)?)],
        Op::Circle => smallvec::smallvec![circle(o, a.v(0)?, a.v(1)?, a.x(2, 0)?)],
        Op::Cloverleaf => smallvec::smallvec![cloverleaf(o, a.v(0)?, a.v(1)?, a.x(2, 0)?)],
        Op::Hexagon => smallvec::smallvec![hexagon(o, a.v(0)?, a.v(1)?, a.x(2, 0)?)],
        Op::Grid => smallvec::smallvec![grid(o, a)?; 3],
        Op::Crosshatch => smallvec::smallvec![crosshatch(o, a)?; 3],
        Op::TiledCircles => smallvec::smallvec![tiled(o, a, &TILED_CIRCLES, circle_at_origin)?; 3],
        Op::TiledCloverleafs => {
            smallvec::smallvec![tiled(o, a, &TILED_CLOVERLEAFS, cloverleaf_at_origin)?; 3]
        }
        Op::TiledHexagons => {
            smallvec::smallvec![tiled(o, a, &TILED_CIRCLES, hexagon_at_origin)?; 3]
        }
        Op::RandomFloat => {
            let (min, max, seed) = (a.x(1, 0)?, a.x(2, 0)?, a.int(3)?);
            smallvec::smallvec![match a.int(0) {
                Some(i) => randomfloat_integer(o, i, min, max, seed),
                None => randomfloat_float(o, a.x(0, 0)?, min, max, seed),
            }]
        }
        Op::RandomColor => {
            let mut r = [zero; 6];
            for (k, x) in r.iter_mut().enumerate() {
                *x = a.x(k + 1, 0)?;
            }
            let seed = a.int(7)?;
            match a.int(0) {
                Some(i) => randomcolor_integer(o, i, r, seed),
                None => randomcolor_float(o, a.x(0, 0)?, r, seed),
            }
            .into_iter()
            .collect()
        }
        _ => return None,
    })
}

/// `randomfloat` with a float input (`NG_randomfloat_float`):
/// `range(cellnoise2d((in * 4096, float(seed))), 0, 1 -> min, max, clamp = true)`.
pub fn randomfloat_float<O: Ops>(o: &mut O, input: O::F, min: O::F, max: O::F, seed: O::I) -> O::F {
    let k = o.c(4096.0);
    let x = o.mul(input, k);
    random_cell(o, x, min, max, seed)
}

/// `randomfloat` with an integer input (`NG_randomfloat_integer`):
/// `range(cellnoise2d((float(in), float(seed))), 0, 1 -> min, max, clamp = true)`;
/// `float(in)` rounds in f32 for `|in| > 2^24`, as in the reference.
pub fn randomfloat_integer<O: Ops>(
    o: &mut O,
    input: O::I,
    min: O::F,
    max: O::F,
    seed: O::I,
) -> O::F {
    let x = o.to_float(input);
    random_cell(o, x, min, max, seed)
}

/// `range(cellnoise2d((x, float(seed))), 0, 1 -> min, max, clamp = true)`.
fn random_cell<O: Ops>(o: &mut O, x: O::F, min: O::F, max: O::F, seed: O::I) -> O::F {
    let s = o.to_float(seed);
    let c = o.cell_noise2([x, s]);
    range_unit(o, c, min, max, true)
}

/// `randomcolor` with a float input (`NG_randomcolor_float`): the hue, saturation and
/// brightness seeds are `int(ceil(float(seed) + k))` for `k = 413.3, 1522.4, 1813.8`;
/// each channel is `range(randomfloat(in, 0, 1, seed_k), 0, 1 -> low, high, clamp =
/// false)`, and the result is `hsvtorgb` of the three. `ranges` are huelow, huehigh,
/// saturationlow, saturationhigh, brightnesslow and brightnesshigh.
pub fn randomcolor_float<O: Ops>(
    o: &mut O,
    input: O::F,
    ranges: [O::F; 6],
    seed: O::I,
) -> [O::F; 3] {
    let (zero, one) = (o.c(0.0), o.c(1.0));
    let s = o.to_float(seed);
    let hsv: [O::F; 3] = core::array::from_fn(|ch| {
        let k = o.c([413.3, 1522.4, 1813.8][ch]);
        let sk = o.add(s, k);
        let sk = o.ceil(sk);
        let sk = o.to_int(sk);
        let r = randomfloat_float(o, input, zero, one, sk);
        range_unit(o, r, ranges[2 * ch], ranges[2 * ch + 1], false)
    });
    hsvtorgb(o, hsv)
}

/// `randomcolor` with an integer input (`NG_randomcolor_integer`): [`randomcolor_float`]
/// of `float(in)`.
pub fn randomcolor_integer<O: Ops>(
    o: &mut O,
    input: O::I,
    ranges: [O::F; 6],
    seed: O::I,
) -> [O::F; 3] {
    let x = o.to_float(input);
    randomcolor_float(o, x, ranges, seed)
}

/// `mx_smoothstep_float`: 1 at or above `high`, 0 at or below `low`, else the builtin.
fn mx_smoothstep<O: Ops>(o: &mut O, x: O::F, low: O::F, high: O::F) -> O::F {
    let (zero, one) = (o.c(0.0), o.c(1.0));
    let s = smoothstep(o, low, high, x);
    let below = o.le(x, low);
    let r = o.select(below, zero, s);
    let above = o.ge(x, high);
    o.select(above, one, r)
}

/// `mx_aastep(center, value)` with the screen derivatives `dx`, `dy` of `value` (from the
/// context's footprint through the texcoord subgraph): `smoothstep(c - w, c + w, v)` with
/// `w = length(dx, dy) * 0.70710678`. Without a footprint it is the hard step `v > c`.
/// A non-finite `value` gives 0: the reference's screen-space derivative of a non-finite
/// value is NaN, and so is its `smoothstep`, which saturates to 0.
fn aastep<O: Ops>(o: &mut O, center: O::F, value: O::F, dx: O::F, dy: O::F) -> O::F {
    let zero = o.c(0.0);
    let xx = o.mul(dx, dx);
    let yy = o.mul(dy, dy);
    let l2 = o.add(xx, yy);
    let l = o.sqrt(l2);
    let k = o.c(core::f64::consts::FRAC_1_SQRT_2);
    let w = o.mul(l, k);
    let lo = o.sub(center, w);
    let hi = o.add(center, w);
    let s = smoothstep(o, lo, hi, value);
    let fin = o.finite(value);
    o.select(fin, s, zero)
}

fn dot2<O: Ops>(o: &mut O, a: [O::F; 2], b: [O::F; 2]) -> O::F {
    let x = o.mul(a[0], b[0]);
    let y = o.mul(a[1], b[1]);
    o.add(x, y)
}

fn sub2<O: Ops>(o: &mut O, a: [O::F; 2], b: [O::F; 2]) -> [O::F; 2] {
    [o.sub(a[0], b[0]), o.sub(a[1], b[1])]
}

fn scale2<O: Ops>(o: &mut O, a: [O::F; 2], k: O::F) -> [O::F; 2] {
    [o.mul(a[0], k), o.mul(a[1], k)]
}

fn length2<O: Ops>(o: &mut O, a: [O::F; 2]) -> O::F {
    let d = dot2(o, a, a);
    o.sqrt(d)
}

/// `ifgreater(value1, value2, 0, 1)`: 0 when `value1 > value2`, else 1.
fn le01<O: Ops>(o: &mut O, v1: O::F, v2: O::F) -> O::F {
    let (zero, one) = (o.c(0.0), o.c(1.0));
    let gt = o.gt(v1, v2);
    o.select(gt, zero, one)
}

// --- ramp ----------------------------------------------------------------------------------

/// The inputs of one `ramp_gradient`.
struct Gradient<O: Ops> {
    x: O::F,
    interval1: O::F,
    interval2: O::F,
    color1: [O::F; 4],
    color2: [O::F; 4],
    interpolation: O::I,
    prev: [O::F; 4],
    interval_num: O::I,
    num_intervals: O::I,
}

/// `NG_ramp_gradient`: one control interval of a `ramp`.
fn ramp_gradient<O: Ops>(o: &mut O, g: Gradient<O>) -> [O::F; 4] {
    let zero = o.c(0.0);
    // interpolation_selector: switch(interpolation; linear_remap, smoothstep)
    let c = clamp(o, g.x, g.interval1, g.interval2);
    // remap(c, interval1, interval2, 0, 1)
    let d = o.sub(c, g.interval1);
    let one_minus_zero = {
        let one = o.c(1.0);
        o.sub(one, zero)
    };
    let num = o.mul(d, one_minus_zero);
    let den = o.sub(g.interval2, g.interval1);
    let q = safe_div(o, num, den);
    let linear = o.add(zero, q);
    let smooth = mx_smoothstep(o, g.x, g.interval1, g.interval2);
    let i1 = o.ic(1);
    let is_linear = o.ilt(g.interpolation, i1);
    let s = o.select(is_linear, linear, smooth);
    let mixed: [O::F; 4] = core::array::from_fn(|k| mix(o, g.color1[k], g.color2[k], s));
    // step_ifgreater: interval2 > x ? color1 : color2
    let gt = o.gt(g.interval2, g.x);
    let stepped = select_n(o, gt, g.color1, g.color2);
    // interpolation_selector2: switch(interpolation; mix3, mix3, step_ifgreater) (0 beyond)
    let i2 = o.ic(2);
    let is_step = o.ieq(g.interpolation, i2);
    let beyond = select_n(o, is_step, stepped, [zero; 4]);
    let is_mix = o.ilt(g.interpolation, i2);
    let chosen = select_n(o, is_mix, mixed, beyond);
    // ifgreater3: x > interval1 ? interpolation_selector2 : prev_color
    let above = o.gt(g.x, g.interval1);
    let r = select_n(o, above, chosen, g.prev);
    // ifgreatereq(interval_num, num_intervals, prev_color, ifgreater3)
    let past = o.ige(g.interval_num, g.num_intervals);
    select_n(o, past, g.prev, r)
}

/// `NG_ramp`: the ramp coordinate chosen by `type`, then nine chained gradients.
#[allow(clippy::approx_constant)] // 6.28319 is the reference graph's constant, not 2π.
fn ramp<O: Ops>(o: &mut O, a: &Args<'_, O>) -> Option<[O::F; 4]> {
    let tc: [O::F; 2] = a.v(0)?;
    let (ty, interpolation, num_intervals) = (a.int(1)?, a.int(2)?, a.int(3)?);
    let (zero, half, two) = (o.c(0.0), o.c(0.5), o.c(2.0));
    let sh = [o.sub(tc[0], half), o.sub(tc[1], half)];
    // ramp_type_selector: switch(type; texcoord.x, radial, circular, box) (0 beyond)
    let radial = |o: &mut O| {
        let at = safe_atan2(o, sh[0], sh[1]);
        let k = o.c(6.28319);
        let q = o.div(at, k);
        o.add(q, half)
    };
    let circular = |o: &mut O| {
        let k = o.c(1.414);
        let v = scale2(o, sh, k);
        length2(o, v)
    };
    let boxed = |o: &mut O| {
        let ab = [o.abs(sh[0]), o.abs(sh[1])];
        let m = [o.mul(ab[0], two), o.mul(ab[1], two)];
        let wider = o.gt(ab[0], ab[1]);
        o.select(wider, m[0], m[1])
    };
    // A type known now computes its coordinate alone (no arc tangent for the others).
    let x = match o.known_int(ty) {
        Some(t) if t < 1 => tc[0],
        Some(1) => radial(o),
        Some(2) => circular(o),
        Some(3) => boxed(o),
        Some(_) => zero,
        None => {
            let (radial, circular, boxed) = (radial(o), circular(o), boxed(o));
            let (i1, i2, i3) = (o.ic(1), o.ic(2), o.ic(3));
            let is3 = o.ieq(ty, i3);
            let r = o.select(is3, boxed, zero);
            let is2 = o.ieq(ty, i2);
            let r = o.select(is2, circular, r);
            let is1 = o.ieq(ty, i1);
            let r = o.select(is1, radial, r);
            let le0 = o.ilt(ty, i1);
            o.select(le0, tc[0], r)
        }
    };
    let mut prev: [O::F; 4] = a.v(5)?;
    for k in 1..=9usize {
        let g = Gradient {
            x,
            interval1: a.x(4 + 2 * (k - 1), 0)?,
            interval2: a.x(4 + 2 * k, 0)?,
            color1: a.v(5 + 2 * (k - 1))?,
            color2: a.v(5 + 2 * k)?,
            interpolation,
            prev,
            interval_num: o.ic(k as i32),
            num_intervals,
        };
        prev = ramp_gradient(o, g);
    }
    Some(prev)
}

// --- shapes --------------------------------------------------------------------------------

/// `texcoord * uvtiling - uvoffset`.
fn tiled_coord<O: Ops>(
    o: &mut O,
    a: &Args<'_, O>,
    tc: usize,
    tiling: usize,
    offset: usize,
) -> Option<[O::F; 2]> {
    let t: [O::F; 2] = a.v(tc)?;
    let s: [O::F; 2] = a.v(tiling)?;
    let f: [O::F; 2] = a.v(offset)?;
    let x = o.mul(t[0], s[0]);
    let y = o.mul(t[1], s[1]);
    Some([o.sub(x, f[0]), o.sub(y, f[1])])
}

/// `NG_checkerboard_color3`.
fn checkerboard<O: Ops>(o: &mut O, a: &Args<'_, O>) -> Option<[O::F; 3]> {
    let s = tiled_coord(o, a, 4, 2, 3)?;
    let f = [o.floor(s[0]), o.floor(s[1])];
    let one = o.c(1.0);
    let d = dot2(o, f, [one, one]);
    let two = o.c(2.0);
    let m = fmod(o, d, two);
    let (c1, c2): ([O::F; 3], [O::F; 3]) = (a.v(0)?, a.v(1)?);
    Some(core::array::from_fn(|i| mix(o, c2[i], c1[i], m)))
}

/// `NG_line_float`: 1 within `radius` of the segment `point1`–`point2` (relative to
/// `center`), else 0.
fn line<O: Ops>(
    o: &mut O,
    tc: [O::F; 2],
    center: [O::F; 2],
    radius: O::F,
    p1: [O::F; 2],
    p2: [O::F; 2],
) -> O::F {
    let (zero, one) = (o.c(0.0), o.c(1.0));
    let delta = sub2(o, tc, center);
    let pa = sub2(o, delta, p1);
    let ba = sub2(o, p2, p1);
    let n = dot2(o, pa, ba);
    let d2 = dot2(o, ba, ba);
    let q = safe_div(o, n, d2);
    let h = clamp(o, q, zero, one);
    let bh = scale2(o, ba, h);
    let v = sub2(o, pa, bh);
    let d = length2(o, v);
    le01(o, d, radius)
}

/// `NG_circle_float`.
fn circle<O: Ops>(o: &mut O, tc: [O::F; 2], center: [O::F; 2], radius: O::F) -> O::F {
    let delta = sub2(o, tc, center);
    let d = dot2(o, delta, delta);
    let r2 = o.mul(radius, radius);
    le01(o, d, r2)
}

fn circle_at_origin<O: Ops>(o: &mut O, p: [O::F; 2], r: O::F) -> O::F {
    let zero = o.c(0.0);
    circle(o, p, [zero; 2], r)
}

/// `NG_cloverleaf_float`: four circles of `radius` around the doubled coordinates.
fn cloverleaf<O: Ops>(o: &mut O, tc: [O::F; 2], center: [O::F; 2], radius: O::F) -> O::F {
    let sd = [o.add(tc[0], tc[0]), o.add(tc[1], tc[1])];
    let cd = [o.add(center[0], center[0]), o.add(center[1], center[1])];
    let sa = [o.add(sd[0], radius), o.add(sd[1], radius)];
    let ss = [o.sub(sd[0], radius), o.sub(sd[1], radius)];
    let c1 = circle(o, [sa[0], sd[1]], cd, radius);
    let c2 = circle(o, [ss[0], sd[1]], cd, radius);
    let c3 = circle(o, [sd[0], ss[1]], cd, radius);
    let c4 = circle(o, [sd[0], sa[1]], cd, radius);
    let m1 = o.max(c1, c2);
    let m2 = o.max(c3, c4);
    o.max(m1, m2)
}

fn cloverleaf_at_origin<O: Ops>(o: &mut O, p: [O::F; 2], r: O::F) -> O::F {
    let zero = o.c(0.0);
    cloverleaf(o, p, [zero; 2], r)
}

/// `NG_hexagon_float` (Inigo Quilez's hexagon distance, as the graph composes it).
fn hexagon<O: Ops>(o: &mut O, tc: [O::F; 2], center: [O::F; 2], radius: O::F) -> O::F {
    let (zero, one, two) = (o.c(0.0), o.c(1.0), o.c(2.0));
    let k = [o.c(-0.866025), o.c(0.5), o.c(0.57735)];
    let minus1 = o.c(-1.0);
    let mk = k.map(|x| o.mul(x, minus1));
    let delta = sub2(o, tc, center);
    let p = [o.abs(delta[1]), o.abs(delta[0])];
    let kz_r = o.mul(k[2], radius);
    let minus_kz_r = o.mul(mk[2], radius);
    let mkx_ky = [mk[0], k[1]];
    let kxy = [k[0], k[1]];
    // p - 2 * min(dot(k, p), 0) * k: a reflection across the line normal to k.
    let fold = |o: &mut O, k: [O::F; 2], p: [O::F; 2]| {
        let d = dot2(o, k, p);
        let m = o.min(d, zero);
        let x = o.mul(k[0], m);
        let y = o.mul(k[1], m);
        let s = [o.mul(x, two), o.mul(y, two)];
        sub2(o, p, s)
    };
    let p1 = fold(o, kxy, p);
    let p2 = fold(o, mkx_ky, p1);
    let c = clamp(o, p2[0], minus_kz_r, kz_r);
    let p3 = sub2(o, p2, [c, radius]);
    let dd = dot2(o, p3, [one, one]);
    let d = safe_sqrt(o, dd);
    le01(o, d, zero)
}

fn hexagon_at_origin<O: Ops>(o: &mut O, p: [O::F; 2], r: O::F) -> O::F {
    let zero = o.c(0.0);
    hexagon(o, p, [zero; 2], r)
}

/// The shared start of `grid` and `crosshatch`: `(subX_1, subY_1)`, the cell
/// coordinates mapped to [-1, 1], with the staggered row shift.
fn line_cell<O: Ops>(o: &mut O, a: &Args<'_, O>) -> Option<[O::F; 2]> {
    let tb = tiled_coord(o, a, 0, 1, 2)?;
    let (zero, half, one, two) = (o.c(0.0), o.c(0.5), o.c(1.0), o.c(2.0));
    let mod_y = fmod(o, tb[1], one);
    let mod_y_row = fmod(o, tb[1], two);
    let mody_2 = o.mul(mod_y, two);
    let odd = o.gt(mod_y_row, one);
    let shift = o.select(odd, half, zero);
    let shift_x = o.add(tb[0], shift);
    let stagger = a.bool(4)?;
    let x = o.select(stagger, shift_x, tb[0]);
    let mx = fmod(o, x, one);
    let modx_2 = o.mul(mx, two);
    Some([o.sub(modx_2, one), o.sub(mody_2, one)])
}

/// `NG_grid_color3` (the gray level).
fn grid<O: Ops>(o: &mut O, a: &Args<'_, O>) -> Option<O::F> {
    let one = o.c(1.0);
    let size = o.sub(one, a.x(3, 0)?);
    let s = line_cell(o, a)?;
    let ax = o.abs(s[0]);
    let xd = le01(o, ax, size);
    let ay = o.abs(s[1]);
    let yd = le01(o, ay, size);
    let m = o.min(xd, yd);
    Some(o.sub(one, m))
}

/// `NG_crosshatch_color3` (the gray level).
fn crosshatch<O: Ops>(o: &mut O, a: &Args<'_, O>) -> Option<O::F> {
    let s = line_cell(o, a)?;
    let t = a.x(3, 0)?;
    let (zero, one, minus1) = (o.c(0.0), o.c(1.0), o.c(-1.0));
    let l1 = line(o, s, [zero; 2], t, [one, one], [minus1, minus1]);
    let l2 = line(o, s, [zero; 2], t, [minus1, one], [one, minus1]);
    let c = o.max(l1, l2);
    Some(o.max(c, c))
}

/// A shape of a tiled pattern: its value at a coordinate for a radius.
type Shape<O> = fn(&mut O, [<O as Ops>::F; 2], <O as Ops>::F) -> <O as Ops>::F;

/// The constants of a tiled pattern: the staggered row period, the row-shift threshold and
/// the row height.
struct Tiling {
    period: f64,
    threshold: f64,
    row: f64,
}

const TILED_CIRCLES: Tiling = Tiling {
    period: 1.73205,
    threshold: 0.866025,
    row: 0.866025,
};

const TILED_CLOVERLEAFS: Tiling = Tiling {
    period: 1.0,
    threshold: 0.5,
    row: 0.5,
};

/// `NG_tiledcircles_color3`, `NG_tiledcloverleafs_color3` and `NG_tiledhexagons_color3`
/// (the gray level), with `shape(texcoord, radius)` centred at the origin.
fn tiled<O: Ops>(o: &mut O, a: &Args<'_, O>, k: &Tiling, shape: Shape<O>) -> Option<O::F> {
    let tb = tiled_coord(o, a, 0, 1, 2)?;
    let size = a.x(3, 0)?;
    let (zero, half, one, two) = (o.c(0.0), o.c(0.5), o.c(1.0), o.c(2.0));
    // staggered
    let (period, threshold, row) = (o.c(k.period), o.c(k.threshold), o.c(k.row));
    let stagg_y = fmod(o, tb[1], period);
    let shifted = o.gt(stagg_y, threshold);
    let delta_x = o.select(shifted, half, zero);
    let sx = o.add(tb[0], delta_x);
    let mod_x = fmod(o, sx, one);
    let mod_y = fmod(o, tb[1], row);
    let hs = o.div(size, two);
    let s1 = shape(o, [mod_x, mod_y], hs);
    let omx = o.sub(one, mod_x);
    let s2 = shape(o, [omx, mod_y], hs);
    let mxh = o.sub(mod_x, half);
    let rmy = o.sub(row, mod_y);
    let s3 = shape(o, [mxh, rmy], hs);
    let m12 = o.max(s1, s2);
    let staggered = o.max(m12, s3);
    // plain
    let m = [fmod(o, tb[0], one), fmod(o, tb[1], one)];
    let r0 = o.mul(m[0], two);
    let r1 = o.mul(m[1], two);
    let recenter = [o.sub(r0, one), o.sub(r1, one)];
    let plain = shape(o, recenter, size);
    let stagger = a.bool(4)?;
    Some(o.select(stagger, staggered, plain))
}
