//! The HSV conversions and the random nodes, written once in `mxjit::sem` (what the
//! interpreter runs, and the JIT emits as CLIF): reference values and cases, the
//! reference renderer's pixels, f64 against f32, and finite results for extreme inputs.

use mxjit::sem::adjust::{hsvtorgb, rgbtohsv};
use mxjit::sem::procedural::{
    randomcolor_float, randomcolor_integer, randomfloat_float, randomfloat_integer,
};
use mxjit::sem::Scalar;
use mxjit_runtime::noise::cell_float2;
use mxjit_runtime::{Real, ShadingContext};

/// `f` with the interpreter's instructions in precision `R`.
fn with<R: Real, T>(f: impl FnOnce(&mut Scalar<'_, R>) -> T) -> T {
    let ctx = ShadingContext::default();
    f(&mut Scalar::new(&ctx, None))
}

fn h2r<R: Real>(c: [R; 3]) -> [R; 3] {
    with(|o| hsvtorgb(o, c))
}

fn r2h<R: Real>(c: [R; 3]) -> [R; 3] {
    with(|o| rgbtohsv(o, c))
}

fn rf<R: Real>(input: R, min: R, max: R, seed: i32) -> R {
    with(|o| randomfloat_float(o, input, min, max, seed))
}

fn rfi<R: Real>(input: i32, min: R, max: R, seed: i32) -> R {
    with(|o| randomfloat_integer(o, input, min, max, seed))
}

fn rc<R: Real>(input: R, ranges: [R; 6], seed: i32) -> [R; 3] {
    with(|o| randomcolor_float(o, input, ranges, seed))
}

fn rci<R: Real>(input: i32, ranges: [R; 6], seed: i32) -> [R; 3] {
    with(|o| randomcolor_integer(o, input, ranges, seed))
}

/// The reference bake `adjustment/hsvtorgb.mtlx` (rgbtohsv then hsvtorgb of
/// (0.2, 0.2, 0.8)) returns the input exactly.
#[test]
fn hsv_reference_bake() {
    let c = [0.2f32, 0.2, 0.8];
    assert_eq!(h2r(r2h(c)), c);
}

#[test]
fn hsv_roundtrip_and_cases() {
    assert_eq!(h2r([0.3f32, 0.00005, 0.7]), [0.7, 0.7, 0.7]);
    assert_eq!(h2r([0.0f32, 1.0, 1.0]), [1.0, 0.0, 0.0]);
    assert_eq!(h2r([1.0f32 / 3.0, 1.0, 1.0])[1], 1.0);
    assert_eq!(r2h([0.0f32, 0.0, 0.0]), [0.0, 0.0, 0.0]);
    assert_eq!(r2h([1.0f32, 0.0, 0.0]), [0.0, 1.0, 1.0]);
    // Magenta: h = (g - b)/delta / 6 = -1/6 -> 5/6.
    let m = r2h([1.0f32, 0.0, 1.0]);
    assert!((m[0] - 5.0 / 6.0).abs() < 1e-7 && m[1] == 1.0 && m[2] == 1.0);
    // A hue of -1e-10 makes `6 (h - floor(h))` exactly 6.0 in f32. The reference takes
    // that as the (v, p, q) sextant, magenta (1, 0.5, 1); it wraps to sextant 0 here, the
    // colour of hue 0 (docs/semantics.md, fixed instabilities).
    assert_eq!(h2r([-1e-10f32, 0.5, 1.0]), [1.0, 0.5, 0.5]);
    assert_eq!(h2r([0.0f32, 0.5, 1.0]), [1.0, 0.5, 0.5]);
    let mut seed = 7u64;
    for _ in 0..500 {
        let c = [0, 1, 2].map(|_| {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 40) as f32 / (1u64 << 24) as f32
        });
        let back = h2r(r2h(c));
        for k in 0..3 {
            assert!((back[k] - c[k]).abs() < 1e-5, "{c:?} -> {back:?}");
        }
    }
}

#[test]
fn random_nodes() {
    let r = rf(0.25f32, 0.0, 1.0, 3);
    assert_eq!(r, cell_float2([1024.0f32, 3.0]));
    let r = rfi(17, -2.0f32, 2.0, -4);
    assert_eq!(r, -2.0 + cell_float2([17.0f32, -4.0]) * 4.0);
    // Clamped to [min, max] even when the cell value is 1.0.
    assert!(rfi(5, 0.0f32, 0.5, 9) <= 0.5);
    let c = rc(0.5f32, [0.0, 1.0, 0.825, 1.0, 1.0, 1.0], 0);
    let h = rf(0.5f32, 0.0, 1.0, 414);
    let s = 0.825 + rf(0.5f32, 0.0, 1.0, 1523) * (1.0 - 0.825);
    let v = 1.0 + rf(0.5f32, 0.0, 1.0, 1814) * 0.0;
    assert_eq!(c, h2r([h, s, v]));
    assert_eq!(
        rci(3, [0.0f32, 1.0, 0.0, 1.0, 0.0, 1.0], 11),
        rc(3.0f32, [0.0, 1.0, 0.0, 1.0, 0.0, 1.0], 11)
    );
}

/// Pixels of the reference renderer's 32 x 32 bake of `tests/data/oracle_runtime.mtlx`
/// (MaterialX 1.39.5's GLSL on Mesa llvmpipe, `shared/oracle/mxref.py bake --size 32`;
/// pixel (col, row) has uv = ((col + 0.5)/32, 1 - (row + 0.5)/32)), outputs as RGBA.
#[rustfmt::skip]
const PIXELS: &[(&str, u32, u32, [f32; 4])] = &[
    ("o_h2r", 0, 0, [0.7, 0.6569336, 0.0109375, 1.0]),
    ("o_h2r", 3, 27, [0.0765625, 0.3493164, 0.7, 1.0]),
    ("o_h2r", 7, 11, [0.1640625, 0.39853516, 0.7, 1.0]),
    ("o_h2r", 12, 30, [0.2734375, 0.6200195, 0.7, 1.0]),
    ("o_h2r", 16, 16, [0.7, 0.67880857, 0.3609375, 1.0]),
    ("o_h2r", 21, 5, [0.5420898, 0.4703125, 0.7, 1.0]),
    ("o_h2r", 26, 19, [0.7, 0.64736325, 0.5796875, 1.0]),
    ("o_h2r", 31, 31, [0.7, 0.6890625, 0.6993164, 1.0]),
    ("o_r2h", 0, 0, [0.3994624, 0.984127, 0.984375, 1.0]),
    ("o_r2h", 3, 27, [0.17728238, 0.5508772, 0.890625, 1.0]),
    ("o_r2h", 7, 11, [0.35, 0.53061223, 0.765625, 1.0]),
    ("o_r2h", 12, 30, [0.06308851, 0.58032787, 0.953125, 1.0]),
    ("o_r2h", 16, 16, [0.12162162, 0.22424242, 0.515625, 1.0]),
    ("o_r2h", 21, 5, [0.55251145, 0.5703125, 0.4, 1.0]),
    ("o_r2h", 26, 19, [0.91309524, 0.71794873, 0.609375, 1.0]),
    ("o_r2h", 31, 31, [0.933871, 0.984127, 0.984375, 1.0]),
    ("o_rc", 0, 0, [0.22379011, 0.6308518, 0.080316134, 1.0]),
    ("o_rc", 3, 27, [0.007071874, 0.008266937, 0.649114, 1.0]),
    ("o_rc", 7, 11, [0.21738668, 0.102514416, 0.035784934, 1.0]),
    ("o_rc", 12, 30, [0.11796275, 0.03280487, 0.30109754, 1.0]),
    ("o_rc", 16, 16, [0.9442976, 0.054070093, 0.948911, 1.0]),
    ("o_rc", 21, 5, [0.022497568, 0.24056965, 0.009566568, 1.0]),
    ("o_rc", 26, 19, [0.6387417, 0.018828455, 0.31026825, 1.0]),
    ("o_rc", 31, 31, [0.6184206, 0.75054747, 0.033587024, 1.0]),
    ("o_rci", 0, 0, [1.0, 0.85435367, 0.453358, 1.0]),
    ("o_rci", 3, 27, [1.0, 0.62404495, 0.05918342, 1.0]),
    ("o_rci", 7, 11, [1.0, 0.13897204, 0.5010596, 1.0]),
    ("o_rci", 12, 30, [0.86345464, 1.0, 0.69011176, 1.0]),
    ("o_rci", 16, 16, [0.53465664, 1.0, 0.46353173, 1.0]),
    ("o_rci", 21, 5, [0.6620044, 1.0, 0.8646374, 1.0]),
    ("o_rci", 26, 19, [1.0, 0.7328922, 0.31300694, 1.0]),
    ("o_rci", 31, 31, [1.0, 0.27544588, 0.38559985, 1.0]),
    ("o_rf", 0, 0, [-0.8075465, -0.8075465, -0.8075465, 1.0]),
    ("o_rf", 3, 27, [-0.010898173, -0.010898173, -0.010898173, 1.0]),
    ("o_rf", 7, 11, [1.422395, 1.422395, 1.422395, 1.0]),
    ("o_rf", 12, 30, [1.1954229, 1.1954229, 1.1954229, 1.0]),
    ("o_rf", 16, 16, [1.81756, 1.81756, 1.81756, 1.0]),
    ("o_rf", 21, 5, [-0.08084494, -0.08084494, -0.08084494, 1.0]),
    ("o_rf", 26, 19, [2.818184, 2.818184, 2.818184, 1.0]),
    ("o_rf", 31, 31, [1.2944462, 1.2944462, 1.2944462, 1.0]),
    ("o_rfi", 0, 0, [0.42458957, 0.42458957, 0.42458957, 1.0]),
    ("o_rfi", 3, 27, [0.33688316, 0.33688316, 0.33688316, 1.0]),
    ("o_rfi", 7, 11, [0.3062193, 0.3062193, 0.3062193, 1.0]),
    ("o_rfi", 12, 30, [0.56635755, 0.56635755, 0.56635755, 1.0]),
    ("o_rfi", 16, 16, [0.6180412, 0.6180412, 0.6180412, 1.0]),
    ("o_rfi", 21, 5, [0.69287384, 0.69287384, 0.69287384, 1.0]),
    ("o_rfi", 26, 19, [0.9887709, 0.9887709, 0.9887709, 1.0]),
    ("o_rfi", 31, 31, [0.7303313, 0.7303313, 0.7303313, 1.0]),
];

#[test]
fn reference_pixels_bit_for_bit() {
    for &(name, row, col, want) in PIXELS {
        let n = 32.0f32;
        let u = (col as f32 + 0.5) / n;
        let v = 1.0 - (row as f32 + 0.5) / n;
        let ui = (u * 32.0).floor() as i32;
        let got = match name {
            "o_rf" => vec![rf(u * 10.0, -1.0, 3.0, 7)],
            "o_rfi" => vec![rfi(ui, 0.0, 1.0, -3)],
            "o_rc" => rc(u * 10.0, [0.0, 1.0, 0.825, 1.0, 0.2, 1.0], 5).to_vec(),
            "o_rci" => rci(ui, [0.0, 1.0, 0.1, 1.0, 1.0, 1.0], 2).to_vec(),
            "o_h2r" => h2r([u * 10.0, v, 0.7]).to_vec(),
            "o_r2h" => r2h([u, v, 0.4]).to_vec(),
            _ => panic!("no evaluator for {name}"),
        };
        let got = match got.len() {
            1 => [got[0], got[0], got[0], 1.0],
            _ => [got[0], got[1], got[2], 1.0],
        };
        assert_eq!(got, want, "{name} ({row}, {col})");
    }
}

/// Uniform in [lo, hi), quantised to multiples of 2^-14 (exact in both precisions).
fn next(seed: &mut u64, lo: f32, hi: f32) -> f32 {
    *seed = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    let u = (*seed >> 40) as f32 / (1u64 << 24) as f32;
    ((lo + (hi - lo) * u) * 16384.0).round() / 16384.0
}

#[test]
fn f64_agrees_with_f32() {
    let mut seed = 0x5eed;
    let close = |what: &str, a: &[f32], b: &[f64]| {
        for (x, y) in a.iter().zip(b) {
            assert!(
                (f64::from(*x) - y).abs() <= 1e-5,
                "{what}: f32 {a:?} vs f64 {b:?}"
            );
        }
    };
    for _ in 0..300 {
        let c = [0; 3].map(|_| next(&mut seed, 0.0, 1.0));
        let w = c.map(f64::from);
        close("hsvtorgb", &h2r(c), &h2r(w));
        close("rgbtohsv", &r2h(c), &r2h(w));
        let x = next(&mut seed, -50.0, 50.0);
        let s = (seed % 1000) as i32 - 500;
        let ranges = [0.0, 1.0, 0.825, 1.0, 0.5, 1.0];
        // The cell of `x * 4096` is the same in both precisions for these `x`.
        close(
            "randomcolor",
            &rc(x, ranges, s),
            &rc(f64::from(x), ranges.map(f64::from), s),
        );
        close(
            "randomfloat",
            &[rf(x, -1.0, 2.0, s)],
            &[rf(f64::from(x), -1.0, 2.0, s)],
        );
    }
}

fn extreme_results_are_finite<R: Real>() {
    let bad = [
        1e7,
        -1e7,
        1e7 + 0.5,
        1e30,
        -1e30,
        3e9,
        -3e9,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NAN,
        f64::MAX,
        0.5,
    ];
    let (zero, one, half) = (R::ZERO, R::ONE, R::HALF);
    for x in bad.map(R::lit) {
        let v = rf(x, zero, one, 3);
        assert!(v.is_finite(), "randomfloat({x:?}) = {v:?}");
        let c = rc(x, [zero, one, R::lit(0.8), one, half, one], 5);
        assert!(
            c.iter().all(|v| v.is_finite()),
            "randomcolor({x:?}) = {c:?}"
        );
    }
    for i in [i32::MIN, -1, 0, 1 << 24, (1 << 24) + 1, i32::MAX] {
        let v = rfi(i, zero, one, i32::MAX);
        assert!(v.is_finite(), "randomfloat({i}) = {v:?}");
        let c = rci(i, [zero, one, zero, one, zero, one], i32::MIN);
        assert!(c.iter().all(|v| v.is_finite()), "randomcolor({i}) = {c:?}");
    }
}

#[test]
fn random_nodes_are_finite_for_extreme_inputs() {
    extreme_results_are_finite::<f32>();
    extreme_results_are_finite::<f64>();
}
