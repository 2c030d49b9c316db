//! Color management in the IR: a color input value (or a color texture's file) that names a
//! `colorspace` is converted to the document's working color space, as the reference's
//! default color management system inserts a cmlib transform.
//!
//! The reference data is runtime/tests/data/cm_golden.tsv (the oracle with MaterialX's
//! DefaultColorManagementSystem, one constant per row whose value input has
//! `colorspace=<name>`; scripts/make_cm_golden.py). Every row is rebuilt here as a document
//! and evaluated by the interpreter (folded: the builder's constant transform) and by the
//! JIT (unfolded: the transform node calls the runtime's `mxr_cm_convert` entry).

use std::sync::Arc;

use mxjit::codegen::{CompiledMaterial, OptLevel};
use mxjit::interp::Interp;
use mxjit::ir::{build, BuildOptions, Request};
use mxjit::library::Library;
use mxjit::ShadingContext;

/// As runtime/tests/runtime/cm.rs: llvmpipe's `pow` is a few ulp off, so rows with a transfer
/// function are held to 4e-6 of the row's largest channel.
const TOL: f64 = 4e-6;

struct Row {
    name: String,
    input: [String; 3],
    reference: [f32; 3],
    transform: String,
}

fn golden() -> Vec<Row> {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/runtime/tests/data/cm_golden.tsv"
    );
    let text = std::fs::read_to_string(path).expect("runtime/tests/data/cm_golden.tsv");
    text.lines()
        .filter(|l| !l.starts_with('#'))
        .skip(1)
        .map(|l| {
            let f: Vec<&str> = l.split('\t').collect();
            let num = |s: &str| -> f32 { s.parse().expect("number") };
            Row {
                name: f[0].into(),
                input: [f[1].into(), f[2].into(), f[3].into()],
                reference: [num(f[4]), num(f[5]), num(f[6])],
                transform: f[7].into(),
            }
        })
        .collect()
}

fn doc(row: &Row, working: &str) -> String {
    format!(
        r#"<?xml version="1.0"?>
<materialx version="1.39" colorspace="{working}">
  <constant name="c" type="color3">
    <input name="value" type="color3" value="{}, {}, {}" colorspace="{}" />
  </constant>
  <output name="o" type="color3" nodename="c" />
</materialx>"#,
        row.input[0], row.input[1], row.input[2], row.name
    )
}

fn eval(text: &str, fold: bool, jit: bool) -> [f32; 3] {
    static BASE: std::sync::OnceLock<Library> = std::sync::OnceLock::new();
    let doc = Arc::new(mxjit::front::load_str(text, "cm.mtlx", &Default::default()).unwrap());
    let lib = BASE
        .get_or_init(Library::stdlib)
        .for_document(&doc)
        .unwrap();
    let opts = BuildOptions {
        fold,
        ..Default::default()
    };
    let g = build(&lib, &doc, &Request::Paths(vec!["o".into()]), &opts).unwrap();
    let ctx = ShadingContext::default();
    if jit {
        let cm = CompiledMaterial::compile(&g, OptLevel::Speed).unwrap();
        let mut out = vec![0.0; cm.lanes()];
        cm.eval_into(&ctx, &mut out);
        [out[0], out[1], out[2]]
    } else {
        let mut it = Interp::<f32>::new(&g).unwrap();
        let v = it.eval(&ctx);
        [v[0].lane(0), v[0].lane(1), v[0].lane(2)]
    }
}

#[test]
fn value_colorspaces_match_the_reference() {
    let rows = golden();
    let (mut checked, mut identity, mut worst) = (0, 0, (0.0f64, String::new()));
    for row in &rows {
        let text = doc(row, "lin_rec709");
        let folded = eval(&text, true, false);
        let jit = eval(&text, false, true);
        assert_eq!(
            folded.map(f32::to_bits),
            jit.map(f32::to_bits),
            "{} {:?}: folded {folded:?} but the JIT gives {jit:?}",
            row.name,
            row.input
        );
        if row.transform == "-" {
            // Names the reference leaves alone (unknown, lin_rec709 itself) stay as they are.
            let input: Vec<f32> = row.input.iter().map(|s| s.parse().unwrap()).collect();
            assert_eq!(folded.to_vec(), input, "{} should not transform", row.name);
            identity += 1;
            continue;
        }
        let scale = row
            .reference
            .iter()
            .map(|x| x.abs() as f64)
            .filter(|x| x.is_finite())
            .fold(1e-30, f64::max);
        for (k, (&got, &want)) in folded.iter().zip(&row.reference).enumerate() {
            let (got, want) = (got as f64, want as f64);
            if want.is_nan() || !want.is_finite() {
                assert!(
                    got.is_nan() == want.is_nan() && (got.is_nan() || got == want),
                    "{} {:?} channel {k}: got {got} want {want}",
                    row.name,
                    row.input
                );
                continue;
            }
            let e = (got - want).abs() / scale;
            if e > worst.0 {
                worst = (e, format!("{} {:?}", row.name, row.input));
            }
            assert!(
                e <= TOL,
                "{} {:?} channel {k}: got {got} want {want} (error {e:e} of the row's magnitude)",
                row.name,
                row.input
            );
        }
        checked += 1;
    }
    println!(
        "colorspace: {checked} transformed rows within {TOL:e} (worst {:.2e}: {}), {identity} rows left alone",
        worst.0, worst.1
    );
    assert!(checked > 300 && identity > 300);
}

/// Another working color space: the value is converted to lin_rec709 and on to it.
#[test]
fn working_color_space_is_the_documents() {
    let row = Row {
        name: "srgb_texture".into(),
        input: ["0.5".into(), "0.25".into(), "0.75".into()],
        reference: [0.0; 3],
        transform: String::new(),
    };
    let got = eval(&doc(&row, "acescg"), true, false);
    use mxjit_runtime::cm::{convert, ColorSpace};
    let want = convert(
        ColorSpace::SrgbTexture,
        ColorSpace::Acescg,
        [0.5f32, 0.25, 0.75],
    );
    assert_eq!(got, want);
    // The same space as the document's: untouched.
    let same = eval(&doc(&row, "srgb_texture"), true, false);
    assert_eq!(same, [0.5, 0.25, 0.75]);
}

/// The cmlib nodes used directly in a document (tests/data/cmlib/cmlib.mtlx, baked by the
/// reference at 16 x 16 by scripts/make_cmlib_golden.py): every one of the 20 nodedefs,
/// compiled by the JIT and interpreted in f32, within 1e-5 of the reference (relative to
/// max(1, |reference|)), and the JIT equal to the interpreter.
#[test]
fn cmlib_nodes_match_the_reference() {
    use crate::common::golden::{read_exr, rel_err};
    let dir = std::path::Path::new(crate::ROOT).join("tests/data/cmlib");
    let doc =
        Arc::new(mxjit::front::load_file(&dir.join("cmlib.mtlx"), &Default::default()).unwrap());
    let lib = Library::stdlib().for_document(&doc).unwrap();
    let paths: Vec<String> = mxjit::library::cmlib::nodedefs()
        .iter()
        .map(|nd| format!("cm/{}", nd.name))
        .collect();
    let built = mxjit::ir::build_each(&lib, &doc, &paths, &BuildOptions::default());
    let mut worst = 0f64;
    for (path, g) in paths.iter().zip(built.graphs) {
        let g = g.unwrap_or_else(|e| panic!("{path}: {e}"));
        let nd = path.trim_start_matches("cm/");
        let (n, golden) = read_exr(&dir.join(format!("golden/cm__{nd}.exr"))).unwrap();
        let cm = CompiledMaterial::compile(&g, OptLevel::Speed).unwrap();
        let mut it = Interp::<f32>::new(&g).unwrap();
        let mut buf = vec![0f32; cm.lanes()];
        for row in 0..n {
            for col in 0..n {
                let ctx = ShadingContext::bake_pixel(col, row, n, n);
                cm.eval_into(&ctx, &mut buf);
                let words = it.eval(&ctx)[0].output_words().unwrap();
                assert_eq!(
                    buf.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
                    words.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
                    "{path} at ({col}, {row})"
                );
                let want = golden[row * n + col];
                let lanes = if nd.ends_with("color4") { 4 } else { 3 };
                for k in 0..lanes {
                    let e = rel_err(buf[k] as f64, want[k] as f64);
                    worst = worst.max(e);
                    assert!(
                        e <= 1e-5,
                        "{path} at ({col}, {row}) lane {k}: {} vs {}",
                        buf[k],
                        want[k]
                    );
                }
            }
        }
    }
    println!("cmlib: 20 nodedefs at 16 x 16 within {worst:.2e} of the reference");
}
