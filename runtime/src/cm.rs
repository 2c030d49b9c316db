//! Color management: the reference's cmlib color-space transforms.
//!
//! MaterialX's default color management (`libraries/cmlib`, used by its code generators through
//! `DefaultColorManagementSystem`) converts from eleven source spaces to the working space
//! `lin_rec709`. Each transform is a nodegraph in `cmlib_ng.mtlx`; [`to_lin_rec709`] repeats
//! that nodegraph's formula in its operation order, as the reference GLSL (Mesa llvmpipe, f32)
//! evaluates it. [`from_lin_rec709`] is the inverse, which cmlib does not have (derived here,
//! see its documentation), and [`convert`] goes between any two spaces through `lin_rec709`.
//! Only RGB is transformed: callers keep alpha unchanged (the cmlib color4 nodegraphs pass it
//! through).
//!
//! # Constants as the reference uses them
//!
//! The reference GLSL generator prints every float constant with 6 digits after the decimal
//! point, so the cmlib matrices reach the shader rounded to 6 decimals (`1.705050992658`
//! becomes `1.705051`, `-2.50233861e-16` becomes `-0.000000`). The matrices below are those
//! rounded values, in both precisions: the f32 instantiation then reproduces the reference to
//! float rounding (the matrix-only transforms bit for bit), and the f64 one computes the same
//! formula exactly. The full-precision nodegraph values are given in comments; the largest
//! difference is 4.2e-7 per coefficient. (The same printing rounds color values written in a
//! document to 6 decimals before the reference transforms them: 1e-7 reaches it as 0.)
//!
//! # The formulas (`to_lin_rec709`)
//!
//! * `gamma(x, g) = pow(max(x, 0), g)` per channel: `g18_rec709` (g = 1.8), `g22_rec709` (2.2),
//!   `rec709_display` (2.4).
//! * `matrix(c, M)`: the nodegraph's `transformmatrix` of a vector3 by a matrix33, which the
//!   reference computes as GLSL `mat3(M) * c` (the document's row-major values are the columns):
//!   `out[i] = (M[0][i]*r + M[1][i]*g) + M[2][i]*b`, summed in that order, no fused
//!   multiply-add, and without the terms whose coefficient is 0 (the shader compiler folds
//!   `x * 0.0` away; `lin_adobergb` and `lin_displayp3` have such zeros). `acescg`,
//!   `lin_adobergb` and `lin_displayp3` are this alone.
//! * `g22_ap1 = matrix(gamma(c, 2.2), ACESCG)`; `adobergb = matrix(gamma(c, 563/256),
//!   LIN_ADOBERGB)`; `srgb_displayp3 = matrix(srgb_texture(c), LIN_DISPLAYP3)`.
//! * `srgb_texture`, per channel: `x > 0.04045 ? pow(max(x + 0.055, 0) / 1.055, 2.4) :
//!   x / 12.92`. The nodegraph writes it as `mix(x / 12.92, pow(..), isAbove)` with
//!   `isAbove = ifgreater(x, 0.04045, 1, 0)`; the reference's compiler turns a mix whose
//!   weight is a 0/1 condition into a select, so the result is exactly one of the two
//!   segments: `scripts/make_cm_golden.py` checks on every run that the reference returns the
//!   power segment exactly where `lin + 1 * (pw - lin)` would round differently (and a first
//!   experiment found the same on 78 of 78 such inputs). The divisions are true divisions,
//!   not multiplications by the reciprocal (golden rows where the two differ).
//!
//! `max` is IEEE `maxNum` as on llvmpipe (see [`glsl_max`]): a NaN channel gives 0. All of this
//! was checked bit for bit against the reference on random colors (`pow` aside: llvmpipe's is
//! an approximation, a few ulp from the correctly rounded one used here).
//!
//! # Negative and non-finite inputs (to `lin_rec709`)
//!
//! | space | negative channel | NaN channel | +inf channel | -inf channel |
//! |---|---|---|---|---|
//! | `lin_rec709` | unchanged | unchanged | unchanged | unchanged |
//! | `g18_rec709`, `g22_rec709`, `rec709_display` | 0 | 0 | +inf | 0 |
//! | `acescg`, `lin_adobergb`, `lin_displayp3` | linear: enters the matrix | NaN in every output that weighs the channel | ±inf or NaN (inf - inf) in every output that weighs it | same |
//! | `g22_ap1`, `adobergb` | 0 before the matrix | 0 before the matrix | +inf before the matrix | 0 before the matrix |
//! | `srgb_texture` | `x / 12.92` (the linear segment continues below 0) | NaN | +inf | -inf |
//! | `srgb_displayp3` | `x / 12.92` before the matrix | NaN before the matrix | +inf before the matrix | -inf before the matrix |
//!
//! Every output weighs every channel except: `lin_adobergb` (and `adobergb`) green is green
//! alone, red ignores blue and blue ignores red; `lin_displayp3` (and `srgb_displayp3`) red and
//! green ignore blue. Finite inputs can overflow to ±inf in f32 (as in the reference):
//! `srgb_texture` above about 1.2e16, the gamma spaces above `f32::MAX^(1/g)`, the matrices near
//! `f32::MAX`. In f64 they do not. Nothing here panics for any input.

use crate::real::{glsl_max, Real};

/// A color space of the reference's default color management (cmlib): every space cmlib
/// converts from, plus the working space `lin_rec709`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ColorSpace {
    /// `lin_rec709`: linear Rec.709 / sRGB primaries, D65; the working space.
    LinRec709,
    /// `g18_rec709`: Rec.709 primaries, pure gamma 1.8 (alias `gamma18`).
    G18Rec709,
    /// `g22_rec709`: Rec.709 primaries, pure gamma 2.2 (alias `gamma22`).
    G22Rec709,
    /// `rec709_display`: Rec.709 primaries, pure gamma 2.4 (alias `gamma24`).
    Rec709Display,
    /// `acescg`: linear ACES AP1 primaries (alias `lin_ap1`).
    Acescg,
    /// `g22_ap1`: ACES AP1 primaries, pure gamma 2.2.
    G22Ap1,
    /// `srgb_texture`: the sRGB transfer function (IEC 61966-2-1), Rec.709 primaries.
    SrgbTexture,
    /// `lin_adobergb`: linear Adobe RGB (1998) primaries.
    LinAdobergb,
    /// `adobergb`: Adobe RGB (1998), gamma 563/256.
    Adobergb,
    /// `lin_displayp3`: linear Display P3 primaries.
    LinDisplayp3,
    /// `srgb_displayp3`: Display P3 primaries with the sRGB transfer function.
    SrgbDisplayp3,
}

impl ColorSpace {
    /// Every color space, `lin_rec709` first, then in `cmlib_defs.mtlx` order.
    pub const ALL: &'static [ColorSpace] = &[
        ColorSpace::LinRec709,
        ColorSpace::G18Rec709,
        ColorSpace::G22Rec709,
        ColorSpace::Rec709Display,
        ColorSpace::Acescg,
        ColorSpace::G22Ap1,
        ColorSpace::SrgbTexture,
        ColorSpace::LinAdobergb,
        ColorSpace::Adobergb,
        ColorSpace::SrgbDisplayp3,
        ColorSpace::LinDisplayp3,
    ];

    /// The names the reference accepts besides the canonical ones, and the space each means
    /// (`DefaultColorManagementSystem` maps them before choosing the cmlib nodedef; checked
    /// with the reference: each inserts the same transform as its canonical name).
    pub const ALIASES: &'static [(&'static str, ColorSpace)] = &[
        ("gamma18", ColorSpace::G18Rec709),
        ("gamma22", ColorSpace::G22Rec709),
        ("gamma24", ColorSpace::Rec709Display),
        ("lin_ap1", ColorSpace::Acescg),
    ];

    /// The space a `colorspace` attribute names: a canonical cmlib name or one of
    /// [`ColorSpace::ALIASES`], case-sensitively, as the reference matches them. `None` for
    /// every other name, which the reference leaves untransformed: `"none"` (no conversion,
    /// by the specification), the empty string, and unknown names (the reference warns
    /// "Unsupported color space transform" and bakes the value unchanged; this includes
    /// specification names without a cmlib transform, `lin_srgb` and `g18_ap1`, and case
    /// variants such as `ACEScg`).
    pub fn parse(name: &str) -> Option<ColorSpace> {
        if let Some(&cs) = ColorSpace::ALL.iter().find(|cs| cs.name() == name) {
            return Some(cs);
        }
        ColorSpace::ALIASES
            .iter()
            .find(|(alias, _)| *alias == name)
            .map(|&(_, cs)| cs)
    }

    /// The canonical cmlib name (`cmlib_defs.mtlx`: `ND_<name>_to_lin_rec709_*`).
    pub fn name(self) -> &'static str {
        match self {
            ColorSpace::LinRec709 => "lin_rec709",
            ColorSpace::G18Rec709 => "g18_rec709",
            ColorSpace::G22Rec709 => "g22_rec709",
            ColorSpace::Rec709Display => "rec709_display",
            ColorSpace::Acescg => "acescg",
            ColorSpace::G22Ap1 => "g22_ap1",
            ColorSpace::SrgbTexture => "srgb_texture",
            ColorSpace::LinAdobergb => "lin_adobergb",
            ColorSpace::Adobergb => "adobergb",
            ColorSpace::LinDisplayp3 => "lin_displayp3",
            ColorSpace::SrgbDisplayp3 => "srgb_displayp3",
        }
    }
}

/// A 3x3 matrix in the document's row-major order: `m[3 * j + i]` weighs input channel `j`
/// in output channel `i`.
type Mat3 = [f64; 9];

/// `NG_acescg_to_lin_rec709_color3`, as the reference renders it (6 decimals). Nodegraph:
/// 1.705050992658, -0.130256417507, -0.024003356805, -0.621792120657, 1.140804736575,
/// -0.128968976065, -0.083258872001, -0.010548319068, 1.15297233287.
const ACESCG: Mat3 = [
    1.705051, -0.130256, -0.024003, -0.621792, 1.140805, -0.128969, -0.083259, -0.010548, 1.152972,
];

/// `NG_lin_adobergb_to_lin_rec709_color3`, as rendered. Nodegraph: 1.39835574e+00,
/// -2.50233861e-16, 2.77555756e-17, -3.98355744e-01, 1.00000000e+00, -4.29289893e-02, 0, 0,
/// 1.04292899e+00. The tiny entries print as `-0.000000` and `0.000000`: signed zeros.
const LIN_ADOBERGB: Mat3 = [
    1.398356, -0.0, 0.0, -0.398356, 1.0, -0.042929, 0.0, 0.0, 1.042929,
];

/// `NG_lin_displayp3_to_lin_rec709_color3` (and `srgb_displayp3`), as rendered. Nodegraph:
/// 1.22493029, -0.04205868, -0.01964128, -0.22492968, 1.04205894, -0.07864794, 0.00000006,
/// -0.00000001, 1.09828925.
const LIN_DISPLAYP3: Mat3 = [
    1.224930, -0.042059, -0.019641, -0.224930, 1.042059, -0.078648, 0.0, -0.0, 1.098289,
];

/// The inverse of a 3x3 matrix (adjugate over determinant, in f64 at compile time). The
/// three matrices here are far from singular (determinants 1.91, 1.46, 1.36).
const fn inverse(m: Mat3) -> Mat3 {
    let [a, b, c, d, e, f, g, h, i] = m;
    let (ca, cb, cc) = (e * i - f * h, f * g - d * i, d * h - e * g);
    let det = a * ca + b * cb + c * cc;
    [
        ca / det,
        (c * h - b * i) / det,
        (b * f - c * e) / det,
        cb / det,
        (a * i - c * g) / det,
        (c * d - a * f) / det,
        cc / det,
        (b * g - a * h) / det,
        (a * e - b * d) / det,
    ]
}

const ACESCG_INV: Mat3 = inverse(ACESCG);
const LIN_ADOBERGB_INV: Mat3 = inverse(LIN_ADOBERGB);
const LIN_DISPLAYP3_INV: Mat3 = inverse(LIN_DISPLAYP3);

/// `mat3(m) * c` as the reference computes it: `(m0i*r + m1i*g) + m2i*b`, products rounded,
/// no fused multiply-add, and the terms whose coefficient is zero (either sign) left out, as
/// the reference's shader compiler folds `x * 0.0` to 0 and `y + 0.0` to `y` for the constant
/// matrix (so a NaN or infinite channel reaches only the outputs that weigh it).
#[inline]
fn matrix<T: Real>(c: [T; 3], m: &Mat3) -> [T; 3] {
    core::array::from_fn(|i| {
        let mut acc: Option<T> = None;
        for (j, &cj) in c.iter().enumerate() {
            let k = m[3 * j + i];
            if k != 0.0 {
                let t = T::lit(k) * cj;
                acc = Some(match acc {
                    Some(a) => a + t,
                    None => t,
                });
            }
        }
        acc.unwrap_or(T::ZERO)
    })
}

/// `pow(max(x, 0), g)` per channel (NaN and negatives give 0).
#[inline]
fn gamma<T: Real>(c: [T; 3], g: T) -> [T; 3] {
    c.map(|x| glsl_max(x, T::ZERO).powf(g))
}

/// `NG_srgb_texture_to_lin_rec709_color3` for one channel (see the module documentation).
#[inline]
fn srgb_decode<T: Real>(x: T) -> T {
    let lin = x / T::lit(12.92);
    let pw = (glsl_max(x + T::lit(0.055), T::ZERO) / T::lit(1.055)).powf(T::lit(2.4));
    if x > T::lit(0.04045) {
        pw
    } else {
        lin
    }
}

/// The inverse of [`srgb_decode`]: `y * 12.92` for `y <= 0.04045 / 12.92` (NaN included),
/// else `1.055 * pow(y, 1/2.4) - 0.055`.
#[inline]
fn srgb_encode<T: Real>(y: T) -> T {
    if y > T::lit(0.04045) / T::lit(12.92) {
        T::lit(1.055) * y.powf(T::lit(1.0 / 2.4)) - T::lit(0.055)
    } else {
        y * T::lit(12.92)
    }
}

/// The exponent of `adobergb`: the nodegraph's `divide` of 563 by 256 (exact).
#[inline]
fn adobe_gamma<T: Real>() -> T {
    T::lit(563.0) / T::lit(256.0)
}

/// Converts `rgb` from `cs` to `lin_rec709` with the cmlib nodegraph of `cs`
/// (`NG_<cs>_to_lin_rec709_color3`), in its operation order; `lin_rec709` returns `rgb`
/// unchanged. See the module documentation for the formulas and for negative and non-finite
/// inputs. In f32 the result is the reference's up to llvmpipe's `pow` (a few ulp); the
/// matrix-only spaces and the linear segment of `srgb_texture` match it bit for bit.
pub fn to_lin_rec709<T: Real>(cs: ColorSpace, rgb: [T; 3]) -> [T; 3] {
    match cs {
        ColorSpace::LinRec709 => rgb,
        ColorSpace::G18Rec709 => gamma(rgb, T::lit(1.8)),
        ColorSpace::G22Rec709 => gamma(rgb, T::lit(2.2)),
        ColorSpace::Rec709Display => gamma(rgb, T::lit(2.4)),
        ColorSpace::Acescg => matrix(rgb, &ACESCG),
        ColorSpace::G22Ap1 => matrix(gamma(rgb, T::lit(2.2)), &ACESCG),
        ColorSpace::SrgbTexture => rgb.map(srgb_decode),
        ColorSpace::LinAdobergb => matrix(rgb, &LIN_ADOBERGB),
        ColorSpace::Adobergb => matrix(gamma(rgb, adobe_gamma()), &LIN_ADOBERGB),
        ColorSpace::LinDisplayp3 => matrix(rgb, &LIN_DISPLAYP3),
        ColorSpace::SrgbDisplayp3 => matrix(rgb.map(srgb_decode), &LIN_DISPLAYP3),
    }
}

/// Converts `rgb` from `lin_rec709` to `cs`: the inverse of [`to_lin_rec709`], which cmlib
/// does not define. Each step of the forward transform is undone in reverse order:
///
/// * a matrix by its inverse, computed in f64 from the matrix as the reference uses it (so
///   the round trip is exact up to rounding) and applied in the same order as the forward;
/// * `pow(max(x, 0), g)` by `pow(max(y, 0), 1/g)`: negative channels (and NaN) give 0, which
///   the forward maps back to 0, the nearest value it can produce; +inf stays +inf;
/// * `srgb_texture` by the sRGB encoding, `y * 12.92` for `y <= 0.04045 / 12.92` (negative
///   values, NaN and -inf included: the linear segment continues below 0, so negatives round
///   trip), else `1.055 * pow(y, 1/2.4) - 0.055` (+inf gives +inf).
///
/// The sRGB decoding is not one-to-one just above its threshold: the power segment starts at
/// 0.0031306684 at x = 0.04045, below where the linear one ends (0.0031308050), so the inputs
/// in (0.04045, 0.0404518] decode to values that the linear segment also yields, and encode
/// back to (0.0404482, 0.04045]: a round-trip error below 2e-6 there, exact to rounding
/// elsewhere. Values outside the target gamut (negative after the inverse matrix) are clamped
/// to 0 by the gamma spaces (`g22_ap1`, `adobergb`), kept by the others.
pub fn from_lin_rec709<T: Real>(cs: ColorSpace, rgb: [T; 3]) -> [T; 3] {
    match cs {
        ColorSpace::LinRec709 => rgb,
        ColorSpace::G18Rec709 => gamma(rgb, T::lit(1.0 / 1.8)),
        ColorSpace::G22Rec709 => gamma(rgb, T::lit(1.0 / 2.2)),
        ColorSpace::Rec709Display => gamma(rgb, T::lit(1.0 / 2.4)),
        ColorSpace::Acescg => matrix(rgb, &ACESCG_INV),
        ColorSpace::G22Ap1 => gamma(matrix(rgb, &ACESCG_INV), T::lit(1.0 / 2.2)),
        ColorSpace::SrgbTexture => rgb.map(srgb_encode),
        ColorSpace::LinAdobergb => matrix(rgb, &LIN_ADOBERGB_INV),
        ColorSpace::Adobergb => gamma(matrix(rgb, &LIN_ADOBERGB_INV), T::lit(256.0 / 563.0)),
        ColorSpace::LinDisplayp3 => matrix(rgb, &LIN_DISPLAYP3_INV),
        ColorSpace::SrgbDisplayp3 => matrix(rgb, &LIN_DISPLAYP3_INV).map(srgb_encode),
    }
}

/// The color-space transform the builder inserts after color textures: `from` and `to`
/// index [`ColorSpace::ALL`] (negative indices are 0); an index past it leaves `rgb` as it
/// is.
pub fn convert_indexed<T: Real>(from: i32, to: i32, rgb: [T; 3]) -> [T; 3] {
    let space = |i: i32| ColorSpace::ALL.get(i.max(0) as usize).copied();
    match (space(from), space(to)) {
        (Some(f), Some(t)) => convert(f, t, rgb),
        _ => rgb,
    }
}

/// Converts `rgb` from `from` to `to`: `rgb` itself, bit for bit, when the spaces are equal;
/// otherwise `from_lin_rec709(to, to_lin_rec709(from, rgb))`.
pub fn convert<T: Real>(from: ColorSpace, to: ColorSpace, rgb: [T; 3]) -> [T; 3] {
    if from == to {
        return rgb;
    }
    from_lin_rec709(to, to_lin_rec709(from, rgb))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each matrix constant is the f32 that the reference's GLSL literal (the value printed
    /// with 6 decimals) parses to, with no double rounding through f64.
    #[test]
    fn constants_are_the_printed_literals() {
        for m in [&ACESCG, &LIN_ADOBERGB, &LIN_DISPLAYP3] {
            for &v in m.iter() {
                let printed = format!("{v:.6}");
                assert_eq!(
                    printed.parse::<f64>().ok(),
                    Some(v),
                    "{v} has more than 6 decimals"
                );
                assert_eq!(printed.parse::<f32>().ok(), Some(v as f32));
            }
        }
        for v in [12.92, 0.055, 1.055, 2.4, 0.04045, 1.8, 2.2] {
            assert_eq!(format!("{v:.6}").parse::<f32>().ok(), Some(f32::lit(v)));
        }
    }

    #[test]
    fn inverses_are_inverses() {
        for (m, inv) in [
            (ACESCG, ACESCG_INV),
            (LIN_ADOBERGB, LIN_ADOBERGB_INV),
            (LIN_DISPLAYP3, LIN_DISPLAYP3_INV),
        ] {
            for i in 0..3 {
                for j in 0..3 {
                    let p: f64 = (0..3).map(|k| m[3 * i + k] * inv[3 * k + j]).sum();
                    let want = if i == j { 1.0 } else { 0.0 };
                    assert!((p - want).abs() < 1e-14, "{i}{j}: {p}");
                }
            }
        }
    }
}
