//! The cmlib color-space transforms (`mxjit_runtime::cm`) against the reference.
//!
//! `tests/data/cm_golden.tsv` is the reference oracle's transform of 29 colors for every cmlib
//! name and a list of candidate aliases (`scripts/make_cm_golden.py` regenerates it). Checked
//! here: every row in f32 and f64 (bit for bit where no `pow` is involved, else within
//! [`TOL`] of the row's magnitude), the alias table against the names the reference
//! transformed, the inverse over a sweep, `convert`, and non-finite inputs.

use mxjit_runtime::cm::{convert, from_lin_rec709, to_lin_rec709, ColorSpace};
use mxjit_runtime::Real;

/// Relative tolerance against the reference where `pow` is involved (llvmpipe's `pow` is an
/// approximation of a few ulp): the error divided by the channel's magnitude (per-channel
/// spaces) or the largest channel's (spaces with a matrix, which mixes the channels).
const TOL: f64 = 4e-6;

struct Row {
    name: String,
    input: [String; 3],
    reference: [f32; 3],
    transform: String,
}

fn golden() -> Vec<Row> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/cm_golden.tsv");
    let text = std::fs::read_to_string(path).expect("tests/data/cm_golden.tsv");
    let mut rows = Vec::new();
    for line in text.lines().filter(|l| !l.starts_with('#')).skip(1) {
        let f: Vec<&str> = line.split('\t').collect();
        assert_eq!(f.len(), 8, "bad golden row: {line}");
        let num = |s: &str| -> f32 { s.parse().unwrap_or_else(|_| panic!("bad number {s}")) };
        rows.push(Row {
            name: f[0].to_string(),
            input: [f[1].to_string(), f[2].to_string(), f[3].to_string()],
            reference: [num(f[4]), num(f[5]), num(f[6])],
            transform: f[7].to_string(),
        });
    }
    assert!(
        rows.len() >= 400,
        "golden file has only {} rows",
        rows.len()
    );
    rows
}

fn same_f32(a: f32, b: f32) -> bool {
    a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan()) || (a == 0.0 && b == 0.0)
}

/// Distance in ulps between two finite f32 (on the ordered integer line).
fn ulps(a: f32, b: f32) -> u64 {
    let key = |x: f32| {
        let i = x.to_bits() as i32;
        i64::from(if i < 0 { i32::MIN - i } else { i })
    };
    (key(a) - key(b)).unsigned_abs()
}

/// Spaces whose transform mixes the channels with a matrix.
fn has_matrix(cs: ColorSpace) -> bool {
    use ColorSpace::*;
    matches!(
        cs,
        Acescg | G22Ap1 | LinAdobergb | Adobergb | LinDisplayp3 | SrgbDisplayp3
    )
}

/// True when the reference result of channel `i` involves no `pow` (or only `pow(0, g)`),
/// so the f32 result must be the reference's bit for bit.
fn exact_expected(cs: ColorSpace, x: [f32; 3], i: usize) -> bool {
    use ColorSpace::*;
    match cs {
        LinRec709 | Acescg | LinAdobergb | LinDisplayp3 => true,
        G18Rec709 | G22Rec709 | Rec709Display => x[i].is_nan() || x[i] <= 0.0,
        G22Ap1 | Adobergb => x.iter().all(|v| v.is_nan() || *v <= 0.0),
        SrgbTexture => x[i].is_nan() || x[i] <= 0.04045,
        SrgbDisplayp3 => x.iter().all(|v| v.is_nan() || *v <= 0.04045),
    }
}

#[derive(Default)]
struct Stats {
    rows: usize,
    exact: usize,
    max_rel: f64,
    max_abs: f64,
    max_ulps: u64,
    worst: String,
    worst_ulps: String,
}

#[test]
fn golden_rows_f32_and_f64() {
    let rows = golden();
    let mut s32 = Stats::default();
    let mut s64 = Stats::default();
    let mut identity_rows = 0;
    for row in &rows {
        let x: [f32; 3] = core::array::from_fn(|i| row.input[i].parse().unwrap());
        let r = row.reference;
        let cs = match ColorSpace::parse(&row.name) {
            Some(cs) => cs,
            None => {
                // Not a space mxjit knows: the reference must have left the value alone.
                assert_eq!(row.transform, "-", "{}: reference transformed it", row.name);
                for i in 0..3 {
                    assert!(same_f32(x[i], r[i]), "{} {:?}: {r:?}", row.name, row.input);
                }
                identity_rows += 1;
                continue;
            }
        };
        if cs == ColorSpace::LinRec709 {
            assert_eq!(row.transform, "-", "{}", row.name);
        } else {
            assert_eq!(
                row.transform,
                format!("{}_to_lin_rec709", cs.name()),
                "{} parses to {cs:?}",
                row.name
            );
        }
        let got = to_lin_rec709(cs, x);
        let got64 = to_lin_rec709(cs, x.map(f64::from));
        let scale_of = |i: usize| -> f64 {
            if has_matrix(cs) {
                r.iter()
                    .filter(|v| v.is_finite())
                    .fold(0.0f64, |m, v| m.max(f64::from(v.abs())))
            } else {
                f64::from(r[i].abs())
            }
        };
        s32.rows += 1;
        s64.rows += 1;
        for i in 0..3 {
            let what = format!("{} {:?} channel {i}", row.name, row.input);
            // f32.
            if exact_expected(cs, x, i) || !r[i].is_finite() {
                assert!(
                    same_f32(got[i], r[i]),
                    "{what}: f32 {} vs reference {}",
                    got[i],
                    r[i]
                );
                s32.exact += 1;
            } else {
                let err = (f64::from(got[i]) - f64::from(r[i])).abs();
                let rel = err / scale_of(i).max(f64::from(f32::MIN_POSITIVE));
                assert!(
                    rel <= TOL,
                    "{what}: f32 {} vs reference {} (rel {rel:e})",
                    got[i],
                    r[i]
                );
                let u = ulps(got[i], r[i]);
                if rel > s32.max_rel {
                    s32.max_rel = rel;
                    s32.worst = format!("{what}: {} vs {} ({u} ulp)", got[i], r[i]);
                }
                s32.max_abs = s32.max_abs.max(err);
                if u > s32.max_ulps {
                    s32.max_ulps = u;
                    s32.worst_ulps = format!("{what}: {} vs {} (rel {rel:.1e})", got[i], r[i]);
                }
            }
            // f64: the same formula without f32 rounding. Where the reference overflowed (an
            // f32 effect) the f64 result is only required to be beyond f32's range or equal.
            if !r[i].is_finite() {
                let g = got64[i];
                let beyond = !g.is_finite() || g.abs() > f64::from(f32::MAX);
                let mixes = has_matrix(cs) && x.iter().any(|v| v.abs() > 1e29);
                assert!(beyond || mixes, "{what}: f64 {g} vs reference {}", r[i]);
                continue;
            }
            let err = (got64[i] - f64::from(r[i])).abs();
            let rel = err / scale_of(i).max(f64::from(f32::MIN_POSITIVE));
            if err == 0.0 {
                s64.exact += 1;
            }
            assert!(
                rel <= TOL,
                "{what}: f64 {} vs reference {} (rel {rel:e})",
                got64[i],
                r[i]
            );
            if rel > s64.max_rel {
                s64.max_rel = rel;
                s64.worst = format!("{what}: {} vs {}", got64[i], r[i]);
            }
            s64.max_abs = s64.max_abs.max(err);
        }
    }
    assert!(
        identity_rows > 0,
        "no untransformed names in the golden file"
    );
    println!(
        "f32: {} rows, {} channels bit-exact, others max rel {:e} ({}), max abs {:e}, max {} ulp ({})",
        s32.rows, s32.exact, s32.max_rel, s32.worst, s32.max_abs, s32.max_ulps, s32.worst_ulps
    );
    println!(
        "f64: {} rows, {} channels equal, max rel {:e}, max abs {:e}; worst {}",
        s64.rows, s64.exact, s64.max_rel, s64.max_abs, s64.worst
    );
}

/// Every name the golden file has: canonical and alias names parse to the space whose
/// transform the reference inserted; the others are the ones the reference left alone.
#[test]
fn parse_agrees_with_the_reference() {
    let rows = golden();
    let mut names: Vec<(&str, &str)> = rows
        .iter()
        .map(|r| (r.name.as_str(), r.transform.as_str()))
        .collect();
    names.sort();
    names.dedup();
    for cs in ColorSpace::ALL {
        assert!(
            names.iter().any(|(n, _)| *n == cs.name()),
            "{} not in golden",
            cs.name()
        );
    }
    for (alias, _) in ColorSpace::ALIASES {
        assert!(
            names.iter().any(|(n, _)| n == alias),
            "{alias} not in golden"
        );
    }
    for (name, transform) in names {
        match ColorSpace::parse(name) {
            Some(ColorSpace::LinRec709) => assert_eq!(transform, "-"),
            Some(cs) => assert_eq!(transform, format!("{}_to_lin_rec709", cs.name()), "{name}"),
            None => assert_eq!(transform, "-", "{name}: the reference transforms it"),
        }
    }
}

#[test]
fn parse_names_and_aliases() {
    assert_eq!(ColorSpace::ALL.len(), 11);
    for (k, &cs) in ColorSpace::ALL.iter().enumerate() {
        assert_eq!(ColorSpace::parse(cs.name()), Some(cs));
        assert!(ColorSpace::ALL[..k]
            .iter()
            .all(|&o| o != cs && o.name() != cs.name()));
    }
    let table = [
        ("gamma18", ColorSpace::G18Rec709),
        ("gamma22", ColorSpace::G22Rec709),
        ("gamma24", ColorSpace::Rec709Display),
        ("lin_ap1", ColorSpace::Acescg),
    ];
    assert_eq!(ColorSpace::ALIASES, &table);
    for (alias, cs) in table {
        assert_eq!(ColorSpace::parse(alias), Some(cs));
    }
    for bad in [
        "", "none", "ACEScg", "lin_srgb", "g18_ap1", " acescg", "acescg ",
    ] {
        assert_eq!(ColorSpace::parse(bad), None, "{bad:?}");
    }
}

/// A sweep of channel values: 0, tiny, both sides of the sRGB threshold, up to 100, and
/// negatives.
fn sweep() -> Vec<f64> {
    let mut v = vec![
        0.0, 1e-6, 0.003, 0.0031308, 0.04, 0.04045, 0.0405, 0.18, 0.5, 1.0,
    ];
    let mut x = 1e-5f64;
    while x < 100.0 {
        v.push(x);
        x *= 1.07;
    }
    let neg: Vec<f64> = v.iter().step_by(3).map(|x| -x).collect();
    v.extend(neg);
    v
}

fn triples() -> Vec<[f64; 3]> {
    let s = sweep();
    let n = s.len();
    let mut t: Vec<[f64; 3]> = (0..n)
        .map(|i| [s[i], s[(i * 7 + 3) % n], s[(i * 13 + 5) % n]])
        .collect();
    t.extend(s.iter().map(|&x| [x, x, x]));
    t
}

/// `from_lin_rec709` undoes `to_lin_rec709`. Checked in linear light for every space
/// (`to_lin(from_lin(to_lin(x))) == to_lin(x)` within `tol` of the row's magnitude) and in
/// the encoded space where the inverse is well conditioned (the others have `pow(y, 1/g)`
/// after a matrix, whose slope is unbounded at 0).
fn round_trip<T: Real>(tol: f64) -> usize {
    use ColorSpace::*;
    let mut checks = 0;
    for &cs in ColorSpace::ALL {
        for x in triples() {
            let xt = x.map(T::lit);
            let y = to_lin_rec709(cs, xt);
            let back = from_lin_rec709(cs, y);
            let y2 = to_lin_rec709(cs, back);
            let ymax = y.iter().fold(0.0f64, |m, v| m.max(v.to_f64().abs()));
            for i in 0..3 {
                let (a, b) = (y[i].to_f64(), y2[i].to_f64());
                let scale = if has_matrix(cs) { ymax } else { a.abs() };
                // sRGB's non-injective window (see from_lin_rec709): 2e-6 in the encoding,
                // its decoded difference is below 2e-7.
                let allow = tol * scale
                    + 2e-7 * f64::from(u8::from(cs == SrgbTexture || cs == SrgbDisplayp3));
                assert!(
                    (a - b).abs() <= allow,
                    "{cs:?} {x:?}: lin {y:?} -> {back:?} -> {y2:?}"
                );
                checks += 1;
            }
            let xin = xt.map(|v| v.to_f64());
            let xmax = xin.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            let grey = x[0] == x[1] && x[1] == x[2];
            for i in 0..3 {
                let b = back[i].to_f64();
                let (want, allow) = match cs {
                    LinRec709 => (xin[i], 0.0),
                    Acescg | LinAdobergb | LinDisplayp3 => (xin[i], tol * xmax),
                    G18Rec709 | G22Rec709 | Rec709Display => (xin[i].max(0.0), tol * xin[i].abs()),
                    SrgbTexture => (xin[i], tol * xin[i].abs() + 2e-6),
                    // The matrix error (tol of the largest linear channel) through the
                    // encoding's slope (at most 12.92).
                    SrgbDisplayp3 => (xin[i], 13.0 * tol * ymax.max(xmax) + 2e-6),
                    G22Ap1 | Adobergb if grey => (xin[i].max(0.0), 2.0 * tol * xin[i].abs()),
                    G22Ap1 | Adobergb => continue,
                };
                assert!(
                    (b - want).abs() <= allow,
                    "{cs:?} {x:?}: -> {y:?} -> {back:?}, channel {i} want {want}"
                );
                checks += 1;
            }
        }
    }
    checks
}

#[test]
fn round_trip_f32() {
    let n = round_trip::<f32>(4e-6);
    println!("f32 round trip: {n} checks");
}

#[test]
fn round_trip_f64() {
    let n = round_trip::<f64>(1e-12);
    println!("f64 round trip: {n} checks");
}

const SPECIAL: [f32; 12] = [
    f32::NAN,
    f32::INFINITY,
    f32::NEG_INFINITY,
    0.0,
    -0.0,
    1e-45,
    -1e-40,
    0.5,
    -0.5,
    3e38,
    -3e38,
    f32::MAX,
];

/// Every combination of special values in every space, both directions and through
/// `convert` between every pair: nothing panics, and `convert` is the identity, bit for bit,
/// between equal spaces and otherwise the composition.
#[test]
fn special_inputs_never_panic() {
    let mut n = 0;
    for &a in &SPECIAL {
        for &b in &SPECIAL {
            for &c in &SPECIAL {
                let x = [a, b, c];
                for &from in ColorSpace::ALL {
                    for &to in ColorSpace::ALL {
                        let got = convert(from, to, x);
                        let want = if from == to {
                            x
                        } else {
                            from_lin_rec709(to, to_lin_rec709(from, x))
                        };
                        assert!(
                            (0..3).all(|i| got[i].to_bits() == want[i].to_bits()),
                            "{from:?}->{to:?} {x:?}: {got:?} vs {want:?}"
                        );
                        n += 1;
                    }
                }
                let x64 = x.map(f64::from);
                for &cs in ColorSpace::ALL {
                    let _ = from_lin_rec709(cs, to_lin_rec709(cs, x64));
                }
            }
        }
    }
    // NaN payloads and signs survive the identity conversions.
    let odd = [
        f32::from_bits(0x7fc0_1234),
        f32::from_bits(0xffa0_0001),
        -0.0,
    ];
    for &cs in ColorSpace::ALL {
        let got = convert(cs, cs, odd);
        assert!((0..3).all(|i| got[i].to_bits() == odd[i].to_bits()));
    }
    let got = to_lin_rec709(ColorSpace::LinRec709, odd);
    assert!((0..3).all(|i| got[i].to_bits() == odd[i].to_bits()));
    let got = from_lin_rec709(ColorSpace::LinRec709, odd);
    assert!((0..3).all(|i| got[i].to_bits() == odd[i].to_bits()));
    assert_eq!(n, 12 * 12 * 12 * 11 * 11);
}

/// The documented results for negative and non-finite channels (module documentation).
fn documented<T: Real>() {
    use ColorSpace::*;
    let nan = T::lit(f64::NAN);
    let inf = T::lit(f64::INFINITY);
    let (half, neg) = (T::HALF, -T::lit(0.25));
    let bits_eq =
        |a: [T; 3], b: [T; 3]| (0..3).all(|i| a[i] == b[i] || (a[i].is_nan() && b[i].is_nan()));
    for cs in [G18Rec709, G22Rec709, Rec709Display] {
        let y = to_lin_rec709(cs, [nan, -inf, neg]);
        assert!(bits_eq(y, [T::ZERO; 3]), "{cs:?}: {y:?}");
        let y = to_lin_rec709(cs, [inf, T::ZERO, T::ONE]);
        assert!(bits_eq(y, [inf, T::ZERO, T::ONE]), "{cs:?}: {y:?}");
        let x = from_lin_rec709(cs, [nan, -inf, inf]);
        assert!(bits_eq(x, [T::ZERO, T::ZERO, inf]), "{cs:?}: {x:?}");
    }
    // A NaN channel reaches exactly the outputs whose coefficient for it is nonzero.
    let reaches: [(ColorSpace, [[bool; 3]; 3]); 4] = [
        (Acescg, [[true; 3]; 3]),
        (
            LinAdobergb,
            [
                [true, false, false],
                [true, true, true],
                [false, false, true],
            ],
        ),
        (LinDisplayp3, [[true; 3], [true; 3], [false, false, true]]),
        (SrgbDisplayp3, [[true; 3], [true; 3], [false, false, true]]),
    ];
    for (cs, reach) in reaches {
        for k in 0..3 {
            let mut x = [half; 3];
            x[k] = nan;
            let y = to_lin_rec709(cs, x);
            for i in 0..3 {
                assert_eq!(y[i].is_nan(), reach[k][i], "{cs:?}: NaN in {k} -> {y:?}");
            }
            x[k] = inf;
            let y = to_lin_rec709(cs, x);
            for i in 0..3 {
                assert_eq!(
                    !y[i].is_finite(),
                    reach[k][i],
                    "{cs:?}: inf in {k} -> {y:?}"
                );
            }
            x[k] = nan;
            if cs != SrgbDisplayp3 {
                // The inverses have their zeros in the same places.
                let x = from_lin_rec709(cs, x);
                for i in 0..3 {
                    assert_eq!(
                        x[i].is_nan(),
                        reach[k][i],
                        "{cs:?} inverse: NaN in {k} -> {x:?}"
                    );
                }
            }
        }
    }
    for cs in [Acescg, LinAdobergb, LinDisplayp3] {
        // Linear: negatives go through the matrix (the transform is odd-symmetric).
        let x = [neg, half, T::lit(0.125)];
        let y = to_lin_rec709(cs, x);
        let yn = to_lin_rec709(cs, x.map(|v| -v));
        assert!(bits_eq(yn, y.map(|v| -v)), "{cs:?}: {y:?} {yn:?}");
    }
    for cs in [G22Ap1, Adobergb] {
        for k in 0..3 {
            for special in [nan, -inf, neg] {
                let mut x = [half, T::lit(0.75), T::lit(0.125)];
                let want = {
                    let mut z = x;
                    z[k] = T::ZERO;
                    to_lin_rec709(cs, z)
                };
                x[k] = special;
                assert!(
                    bits_eq(to_lin_rec709(cs, x), want),
                    "{cs:?} {k} {special:?}"
                );
            }
        }
    }
    for (x, want) in [
        (nan, nan),
        (inf, inf),
        (-inf, -inf),
        (neg, neg / T::lit(12.92)),
    ] {
        let y = to_lin_rec709(SrgbTexture, [x, half, x]);
        assert!(
            y[0] == want || (y[0].is_nan() && want.is_nan()),
            "srgb {x:?}: {y:?}"
        );
        assert!(
            y[2] == want || (y[2].is_nan() && want.is_nan()),
            "srgb {x:?}: {y:?}"
        );
    }
    let e = from_lin_rec709(SrgbTexture, [nan, inf, -inf]);
    assert!(
        e[0].is_nan() && e[1] == inf && e[2] == -inf,
        "srgb encode: {e:?}"
    );
    let e = from_lin_rec709(SrgbTexture, [neg, T::ZERO, -T::ZERO]);
    assert!(bits_eq(e, [neg * T::lit(12.92), T::ZERO, T::ZERO]));
    // Overflow of finite inputs: f32 only (the module documentation's thresholds).
    let big = to_lin_rec709(SrgbTexture, [T::lit(1.3e16), T::lit(1e15), T::lit(-1e30)]);
    if core::mem::size_of::<T>() == 4 {
        assert!(big[0] == inf && big[1].is_finite(), "{big:?}");
    } else {
        assert!(big.iter().all(|v| v.is_finite()), "{big:?}");
    }
    assert!(big[2] == T::lit(-1e30) / T::lit(12.92));
}

#[test]
fn documented_special_results_f32() {
    documented::<f32>();
}

#[test]
fn documented_special_results_f64() {
    documented::<f64>();
}
