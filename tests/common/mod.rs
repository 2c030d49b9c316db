//! The harness shared by the interpreter family tests (tests/mxjit/interp_*.rs): evaluate one
//! nodegraph output unfolded in f32 and f64 and compare bit for bit or with a tolerance.
#![allow(dead_code, unused_imports)]

pub mod golden;

pub use mxjit::interp::eval_str;
pub use mxjit::types::Value;
pub use mxjit_runtime::{Real, ShadingContext};

/// (name, output type, nodegraph body with an output `out`, expected lanes).
pub type Case = (&'static str, &'static str, &'static str, &'static [f64]);

pub fn doc(body: &str) -> String {
    format!(
        r#"<?xml version="1.0"?><materialx version="1.39"><nodegraph name="ng">{body}</nodegraph></materialx>"#
    )
}

/// Evaluates `ng/out` of a nodegraph body, unfolded, at the centre of the bake square.
pub fn eval<R: Real>(body: &str) -> Value {
    eval_str::<R>(&doc(body), "ng/out", &ShadingContext::bake(0.5, 0.5), false)
        .unwrap_or_else(|e| panic!("{e}\n{body}"))
        .unwrap_or_else(|| panic!("no value\n{body}"))
}

/// The lanes of a value (booleans 0/1, integers exact, shaders colour then transparency.x).
pub fn lanes(v: &Value) -> Vec<f64> {
    match v {
        Value::Floats(_, l) => l.iter().map(|x| *x as f64).collect(),
        Value::Integer(i) => vec![*i as f64],
        Value::Boolean(b) => vec![*b as u8 as f64],
        other => panic!("unexpected value {other:?}"),
    }
}

/// The lanes of `ng/out` in f32 and in f64.
pub fn both(body: &str) -> [Vec<f64>; 2] {
    [lanes(&eval::<f32>(body)), lanes(&eval::<f64>(body))]
}

pub fn same(a: f64, b: f64) -> bool {
    (a.is_nan() && b.is_nan()) || (a as f32).to_bits() == (b as f32).to_bits()
}

/// Checks `body` against exact lanes, bit for bit in f32 (NaN equals NaN), in both
/// precisions.
pub fn exact(body: &str, want: &[f64]) {
    for (p, got) in ["f32", "f64"].iter().zip(both(body)) {
        assert_eq!(got.len(), want.len(), "{p}: {got:?} vs {want:?}\n{body}");
        for (g, w) in got.iter().zip(want) {
            assert!(same(*g, *w), "{p}: got {got:?}, want {want:?}\n{body}");
        }
    }
}

/// Checks `body` in precision `R` against lanes computed in `R` (rounded to f32 as the
/// results are), bit for bit (NaN equals NaN).
#[allow(dead_code)]
pub fn check<R: Real>(body: &str, want: &[R]) {
    let got = lanes(&eval::<R>(body));
    let want: Vec<f64> = want.iter().map(|x| x.to_f64()).collect();
    assert_eq!(got.len(), want.len(), "{got:?} vs {want:?}\n{body}");
    for (g, w) in got.iter().zip(&want) {
        assert!(same(*g, *w), "got {got:?}, want {want:?}\n{body}");
    }
}

/// Checks oracle cases in both precisions within `tol * max(1, |ref|)`; surface shaders
/// compare their colour (what the reference bakes). Reports (does not fail on) f32 lanes
/// that are not bit-identical to the reference.
pub fn oracle(cases: &[Case], tol: f64) {
    let mut inexact = 0;
    for (name, ty, body, want) in cases {
        for (p, got) in ["f32", "f64"].iter().zip(both(body)) {
            let got = if *ty == "surfaceshader" {
                &got[..3]
            } else {
                &got[..]
            };
            assert_eq!(got.len(), want.len(), "{name} ({p}): {got:?} vs {want:?}");
            for (g, w) in got.iter().zip(want.iter()) {
                let ok = same(*g, *w) || (g - w).abs() <= tol * w.abs().max(1.0);
                assert!(ok, "{name} ({p}): got {got:?}, reference {want:?}");
                if *p == "f32" && !same(*g, *w) {
                    inexact += 1;
                    eprintln!("{name}: f32 {g} vs reference {w}");
                }
            }
        }
    }
    eprintln!(
        "{} cases, {inexact} f32 lanes not bit-identical",
        cases.len()
    );
}

/// The probe documents (tests/probes/*.mtlx), sorted.
pub fn probe_documents() -> Vec<std::path::PathBuf> {
    let dir = std::path::Path::new(crate::ROOT).join("tests/probes");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "mtlx"))
        .collect();
    files.sort();
    files
}

/// f32 bit equality, except that every NaN equals every NaN.
pub fn same_bits(a: f32, b: f32) -> bool {
    (a.is_nan() && b.is_nan()) || a.to_bits() == b.to_bits()
}
