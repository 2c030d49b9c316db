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
    // The sextant's permutation, chosen by selects rather than a six-way branch (a hue
    // that varies from point to point mispredicts it): per sextant 0..5 (any other `hi`
    // as 5) `[v, t, p]`, `[q, v, p]`, `[p, v, t]`, `[p, q, v]`, `[t, p, v]`, `[v, p, q]`.
    let pick = |c: bool, a: T, b: T| if c { a } else { b };
    let r = pick(hi == 1, q, pick(hi == 2 || hi == 3, p, pick(hi == 4, t, v)));
    let g = pick(hi == 0, t, pick(hi == 1 || hi == 2, v, pick(hi == 3, q, p)));
    let b = pick(
        hi == 0 || hi == 1,
        p,
        pick(hi == 2, t, pick(hi == 3 || hi == 4, v, q)),
    );
    [r, g, b]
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

#[cfg(test)]
mod tests {
    use super::*;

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
                    let got = hsvtorgb([h, s, v]);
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
}
