//! HSV colour conversions (`lib/mx_hsv.glsl`, a port of OSL `opcolor.cpp`).
//!
//! The color4 nodes apply these to `rgb` and pass alpha through.

use crate::real::{glsl_max, glsl_min, Real};

/// `mx_hsvtorgb`: HSV (hue in turns) to RGB, Foley & van Dam.
///
/// `s < 0.0001` gives `(v, v, v)`. Otherwise `h = 6 * (h - floor(h))`,
/// `hi = int(trunc(h))` (saturating; `hi >= 5` gives `(v, p, q)`).
///
/// One departure from the reference: where `h - floor(h)` rounds up to 1.0 (a hue
/// in [-2^-25, 0) in f32; for other hues the subtraction is exact), `h` is 6.0, which the reference
/// takes as sextant 5 with `f = 0`, magenta for red. Here it wraps to sextant 0
/// (`h = 0`), the colour of the hue it is within one rounding of.
pub fn hsvtorgb<T: Real>(hsv: [T; 3]) -> [T; 3] {
    let [h, s, v] = hsv;
    if s < T::lit(0.0001) {
        return [v, v, v];
    }
    let h = T::lit(6.0) * (h - h.floor());
    let h = if h >= T::lit(6.0) { h - T::lit(6.0) } else { h };
    let hi = h.trunc().to_i32_sat();
    let f = h - T::from_i32(hi);
    let p = v * (T::ONE - s);
    let q = v * (T::ONE - s * f);
    let t = v * (T::ONE - s * (T::ONE - f));
    match hi {
        0 => [v, t, p],
        1 => [q, v, p],
        2 => [p, v, t],
        3 => [p, q, v],
        4 => [t, p, v],
        _ => [v, p, q],
    }
}

/// `mx_rgbtohsv`: RGB to HSV (hue in turns, in `[0, 1)` for valid input).
pub fn rgbtohsv<T: Real>(c: [T; 3]) -> [T; 3] {
    let [r, g, b] = c;
    let mincomp = glsl_min(r, glsl_min(g, b));
    let maxcomp = glsl_max(r, glsl_max(g, b));
    let delta = maxcomp - mincomp;
    let v = maxcomp;
    let s = if maxcomp > T::ZERO {
        delta / maxcomp
    } else {
        T::ZERO
    };
    let h = if s <= T::ZERO {
        T::ZERO
    } else {
        let h = if r >= maxcomp {
            (g - b) / delta
        } else if g >= maxcomp {
            T::TWO + (b - r) / delta
        } else {
            T::lit(4.0) + (r - g) / delta
        };
        let h = h * (T::ONE / T::lit(6.0));
        if h < T::ZERO {
            h + T::ONE
        } else {
            h
        }
    };
    [h, s, v]
}
