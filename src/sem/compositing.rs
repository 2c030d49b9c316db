//! The compositing nodes: premult/unpremult, the blend modes, the Porter-Duff operators,
//! inside/outside and mix (the float-based types; the surface shader mix is the same
//! [`super::mix`] on the shader's color and transparency lanes).
//!
//! Formulas are the reference's inline GLSL and `mx_*.glsl` files in their operation order;
//! overlay is its reference nodegraph. Degenerate inputs are in docs/semantics.md.

use super::{blend, mix, Args, Four, Lane2, Lane3, Lanes, Ops};
use crate::ops::Op;

/// `M_FLOAT_EPS` of `lib/mx_math.glsl`, as the reference's f32 literal: the f64
/// evaluator compares against the same number as the f32 ones, so that an input of
/// "1e-8" (f32 9.99999994e-9) is guarded in neither precision rather than in f64 only.
const EPS: f64 = 1e-8f32 as f64;

/// Evaluates `op`, one of this family's ops (the registry's `Native` entries of the family) on its arguments (float lanes; a one-lane argument
/// broadcasts), giving `n` output lanes. `None` for an op of another family or an argument
/// of the wrong kind.
pub fn eval<O: Ops>(o: &mut O, op: Op, n: usize, a: &Args<'_, O>) -> Option<Lanes<O>> {
    let map3 = |o: &mut O, f: Lane3<O>| -> Option<Lanes<O>> {
        (0..n)
            .map(|i| Some(f(o, a.x(0, i)?, a.x(1, i)?, a.x(2, i)?)))
            .collect()
    };
    let map2 = |o: &mut O, f: Lane2<O>| -> Option<Lanes<O>> {
        (0..n).map(|i| Some(f(o, a.x(0, i)?, a.x(1, i)?))).collect()
    };
    Some(match op {
        Op::Premult => premult(o, a.v(0)?).into_iter().collect(),
        Op::Unpremult => unpremult(o, a.v(0)?).into_iter().collect(),
        Op::Plus => map3(o, plus)?,
        Op::Minus => map3(o, minus)?,
        Op::Difference => map3(o, difference)?,
        Op::Screen => map3(o, screen)?,
        Op::Burn => map3(o, burn)?,
        Op::Dodge => map3(o, dodge)?,
        Op::Overlay => map3(o, overlay)?,
        Op::Mix => map3(o, |o, fg, bg, m| mix(o, bg, fg, m))?,
        Op::Inside => map2(o, |o, x, mask| o.mul(x, mask))?,
        Op::Outside => map2(o, |o, x, mask| {
            let one = o.c(1.0);
            let k = o.sub(one, mask);
            o.mul(x, k)
        })?,
        Op::In | Op::Mask | Op::Out | Op::Matte | Op::Over | Op::DisjointOver => {
            let (fg, bg, m) = (a.v(0)?, a.v(1)?, a.x(2, 0)?);
            match op {
                Op::In => porter_duff(o, fg, bg, m, |o, fg, bg, k| o.mul(fg[k], bg[3])),
                Op::Mask => porter_duff(o, fg, bg, m, |o, fg, bg, k| o.mul(bg[k], fg[3])),
                Op::Out => porter_duff(o, fg, bg, m, |o, fg, bg, k| {
                    let one = o.c(1.0);
                    let t = o.sub(one, bg[3]);
                    o.mul(fg[k], t)
                }),
                Op::Matte => matte(o, fg, bg, m),
                Op::Over => over(o, fg, bg, m),
                _ => disjointover(o, fg, bg, m),
            }
            .into_iter()
            .collect()
        }
        _ => return None,
    })
}

fn premult<O: Ops>(o: &mut O, c: [O::F; 4]) -> [O::F; 4] {
    let a = c[3];
    [o.mul(c[0], a), o.mul(c[1], a), o.mul(c[2], a), a]
}

/// `rgb / a`; `a == 0` gives rgb 0 (docs/semantics.md).
fn unpremult<O: Ops>(o: &mut O, c: [O::F; 4]) -> [O::F; 4] {
    let a = c[3];
    let zero = o.c(0.0);
    let is_zero = o.eq(a, zero);
    let d = |o: &mut O, x: O::F| {
        let q = o.div(x, a);
        o.select(is_zero, zero, q)
    };
    [d(o, c[0]), d(o, c[1]), d(o, c[2]), a]
}

fn plus<O: Ops>(o: &mut O, fg: O::F, bg: O::F, m: O::F) -> O::F {
    let v = o.add(bg, fg);
    blend(o, v, bg, m)
}

fn minus<O: Ops>(o: &mut O, fg: O::F, bg: O::F, m: O::F) -> O::F {
    let v = o.sub(bg, fg);
    blend(o, v, bg, m)
}

fn difference<O: Ops>(o: &mut O, fg: O::F, bg: O::F, m: O::F) -> O::F {
    let d = o.sub(bg, fg);
    let v = o.abs(d);
    blend(o, v, bg, m)
}

/// `1 - (1 - fg) (1 - bg)`.
fn screen<O: Ops>(o: &mut O, fg: O::F, bg: O::F, m: O::F) -> O::F {
    let one = o.c(1.0);
    let a = o.sub(one, fg);
    let b = o.sub(one, bg);
    let p = o.mul(a, b);
    let v = o.sub(one, p);
    blend(o, v, bg, m)
}

/// `1 - (1 - bg) / fg`; 0 where `|fg| < M_FLOAT_EPS`.
fn burn<O: Ops>(o: &mut O, fg: O::F, bg: O::F, m: O::F) -> O::F {
    let (one, eps, zero) = (o.c(1.0), o.c(EPS), o.c(0.0));
    let t = o.sub(one, bg);
    let q = o.div(t, fg);
    let v = o.sub(one, q);
    let r = blend(o, v, bg, m);
    let afg = o.abs(fg);
    let small = o.lt(afg, eps);
    o.select(small, zero, r)
}

/// `bg / (1 - fg)`; 0 where `|1 - fg| < M_FLOAT_EPS`.
fn dodge<O: Ops>(o: &mut O, fg: O::F, bg: O::F, m: O::F) -> O::F {
    let (one, eps, zero) = (o.c(1.0), o.c(EPS), o.c(0.0));
    let d = o.sub(one, fg);
    let v = o.div(bg, d);
    let r = blend(o, v, bg, m);
    let ad = o.abs(d);
    let small = o.lt(ad, eps);
    o.select(small, zero, r)
}

/// NG_overlay_float, node by node.
fn overlay<O: Ops>(o: &mut O, fg: O::F, bg: O::F, m: O::F) -> O::F {
    let (one, two, half) = (o.c(1.0), o.c(2.0), o.c(0.5));
    let p = o.mul(fg, bg);
    let upper = o.mul(p, two);
    let a = o.sub(one, bg);
    let b = o.sub(one, fg);
    let ab = o.mul(a, b);
    let ab2 = o.mul(ab, two);
    let lower = o.sub(one, ab2);
    let high = o.ge(bg, half);
    let sel = o.select(high, lower, upper);
    mix(o, bg, sel, m)
}

/// The in/mask/out template: `(f(fg, bg) * mix) + (bg * (1 - mix))` on the four lanes.
fn porter_duff<O: Ops>(
    o: &mut O,
    fg: [O::F; 4],
    bg: [O::F; 4],
    m: O::F,
    f: fn(&mut O, &Four<O>, &Four<O>, usize) -> O::F,
) -> [O::F; 4] {
    let one = o.c(1.0);
    core::array::from_fn(|k| {
        let v = f(o, &fg, &bg, k);
        let vm = o.mul(v, m);
        let k1 = o.sub(one, m);
        let b = o.mul(bg[k], k1);
        o.add(vm, b)
    })
}

/// `mx_matte`: fg over bg by fg's alpha, then mixed with bg by `m`.
fn matte<O: Ops>(o: &mut O, fg: [O::F; 4], bg: [O::F; 4], m: O::F) -> [O::F; 4] {
    let one = o.c(1.0);
    let fa = fg[3];
    let ka = o.sub(one, fa);
    let top: [O::F; 4] = core::array::from_fn(|k| {
        if k < 3 {
            let a = o.mul(fg[k], fa);
            let b = o.mul(bg[k], ka);
            o.add(a, b)
        } else {
            let b = o.mul(bg[3], ka);
            o.add(fa, b)
        }
    });
    let km = o.sub(one, m);
    core::array::from_fn(|k| {
        let a = o.mul(top[k], m);
        let b = o.mul(bg[k], km);
        o.add(a, b)
    })
}

/// `(fg + bg (1 - fg.a)) m + bg (1 - m)`.
fn over<O: Ops>(o: &mut O, fg: [O::F; 4], bg: [O::F; 4], m: O::F) -> [O::F; 4] {
    let one = o.c(1.0);
    let ka = o.sub(one, fg[3]);
    let km = o.sub(one, m);
    core::array::from_fn(|k| {
        let t = o.mul(bg[k], ka);
        let s = o.add(fg[k], t);
        let a = o.mul(s, m);
        let b = o.mul(bg[k], km);
        o.add(a, b)
    })
}

/// `mx_disjointover_color4`.
fn disjointover<O: Ops>(o: &mut O, fg: [O::F; 4], bg: [O::F; 4], m: O::F) -> [O::F; 4] {
    let (one, eps, zero) = (o.c(1.0), o.c(EPS), o.c(0.0));
    let summed = o.add(fg[3], bg[3]);
    let fits = o.le(summed, one);
    let abg = o.abs(bg[3]);
    let tiny = o.lt(abg, eps);
    let t = o.sub(one, fg[3]);
    let x = o.div(t, bg[3]);
    let rgb: [O::F; 3] = core::array::from_fn(|k| {
        let sum = o.add(fg[k], bg[k]);
        let bx = o.mul(bg[k], x);
        let scaled = o.add(fg[k], bx);
        let scaled = o.select(tiny, zero, scaled);
        o.select(fits, sum, scaled)
    });
    let a = o.min(summed, one);
    let km = o.sub(one, m);
    core::array::from_fn(|k| {
        let v = if k < 3 { rgb[k] } else { a };
        let vm = o.mul(v, m);
        let b = o.mul(km, bg[k]);
        o.add(vm, b)
    })
}
