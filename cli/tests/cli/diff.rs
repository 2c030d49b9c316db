//! `mxjit_cli::diff`: the JIT against the f32 and f64 interpreters over random and extreme
//! shading points (src/diff.rs).
//!
//! Documents are written here (a math graph of every lane kind, noise, a texture read from
//! a PNG written into a temporary folder, named geometric properties), plus graphs that must
//! fail the f64 comparison (catastrophic cancellation, f32 overflow) to show that it can.
//! The last test diffs every ../shared/testsuite/stdlib document (skipped with a message
//! when ../shared is absent): every output must match the f32 interpreter; what the f64
//! comparison gives is printed.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

use mxjit::document::Document;
use mxjit::front::{load_file, load_str, LoadOptions};
use mxjit::ir::BuildOptions;
use mxjit::library::Library;
use mxjit::texture::{StoreOptions, TextureStore};
use mxjit::types::Type;
use mxjit_cli::diff::{self, DiffOptions, OutputDiff};

/// A fresh folder under the system's temp dir, removed on drop.
struct TempDir(PathBuf);

impl TempDir {
    fn new(tag: &str) -> TempDir {
        static N: AtomicUsize = AtomicUsize::new(0);
        let p = std::env::temp_dir().join(format!(
            "mxjit-diff-{}-{}-{tag}",
            std::process::id(),
            N.fetch_add(1, Ordering::Relaxed)
        ));
        let _ = std::fs::remove_dir_all(&p);
        std::fs::create_dir_all(&p).expect("create a temp folder");
        TempDir(p)
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn mtlx(body: &str) -> String {
    format!("<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n{body}\n</materialx>\n")
}

/// Diffs `paths` (default: every renderable output) of a document given as text.
fn run(body: &str, paths: &[&str], opts: &DiffOptions) -> Vec<OutputDiff> {
    let doc = Arc::new(load_str(&mtlx(body), "diff.mtlx", &Default::default()).expect("load"));
    run_doc(&doc, paths, &TextureStore::new(Default::default()), opts)
}

fn run_doc(
    doc: &Arc<Document>,
    paths: &[&str],
    store: &Arc<TextureStore>,
    opts: &DiffOptions,
) -> Vec<OutputDiff> {
    let lib = Library::stdlib().for_document(doc).expect("library");
    let paths: Vec<String> = if paths.is_empty() {
        mxjit::resolve::renderables(doc)
            .into_iter()
            .map(|r| r.path)
            .collect()
    } else {
        paths.iter().map(|p| p.to_string()).collect()
    };
    diff::diff(doc, &lib, &paths, store, opts)
}

fn opts(points: usize) -> DiffOptions {
    DiffOptions {
        points,
        ..Default::default()
    }
}

fn get<'a>(d: &'a [OutputDiff], name: &str) -> &'a OutputDiff {
    d.iter()
        .find(|o| o.name == name)
        .unwrap_or_else(|| panic!("no output {name} in {d:#?}"))
}

/// Extreme points of the default options: the default context and two per value.
const EXTREME_POINTS: usize = 1 + 2 * diff::EXTREMES.len();

const MATH: &str = r#"
  <texcoord name="uv" type="vector2" />
  <extract name="u" type="float"><input name="in" type="vector2" nodename="uv" /><input name="index" type="integer" value="0" /></extract>
  <extract name="v" type="float"><input name="in" type="vector2" nodename="uv" /><input name="index" type="integer" value="1" /></extract>
  <sin name="s" type="float"><input name="in" type="float" nodename="u" /></sin>
  <divide name="d" type="float"><input name="in1" type="float" nodename="s" /><input name="in2" type="float" nodename="v" /></divide>
  <position name="p" type="vector3" />
  <normalize name="n" type="vector3"><input name="in" type="vector3" nodename="p" /></normalize>
  <multiply name="u8" type="float"><input name="in1" type="float" nodename="u" /><input name="in2" type="float" value="8" /></multiply>
  <floor name="fi" type="integer"><input name="in" type="float" nodename="u8" /></floor>
  <ifgreater name="gt" type="boolean"><input name="value1" type="float" nodename="u" /><input name="value2" type="float" nodename="v" /></ifgreater>
  <normal name="nrm" type="vector3" />
  <creatematrix name="m" type="matrix33"><input name="in1" type="vector3" nodename="p" /><input name="in2" type="vector3" nodename="nrm" /><input name="in3" type="vector3" nodename="n" /></creatematrix>
  <constant name="str" type="string"><input name="value" type="string" value="hello" /></constant>
  <output name="o_div" type="float" nodename="d" />
  <output name="o_norm" type="vector3" nodename="n" />
  <output name="o_floor" type="integer" nodename="fi" />
  <output name="o_gt" type="boolean" nodename="gt" />
  <output name="o_mat" type="matrix33" nodename="m" />
  <output name="o_str" type="string" nodename="str" />"#;

#[test]
fn math_graph_matches_both_interpreters() {
    let o = opts(200);
    let paths = ["o_div", "o_norm", "o_floor", "o_gt", "o_mat", "o_str"];
    let d = run(MATH, &paths, &o);
    assert_eq!(d.len(), paths.len());
    for (name, lanes) in [
        ("o_div", 1),
        ("o_norm", 3),
        ("o_floor", 1),
        ("o_gt", 1),
        ("o_mat", 9),
    ] {
        let x = get(&d, name);
        assert_eq!(x.status, "ok", "{x:#?}");
        assert!(x.pass && x.pass32 && x.pass64, "{x:#?}");
        let (s32, s64, sx) = (&x.vs_interp32, &x.vs_interp64, &x.vs_interp64_extreme);
        assert_eq!(s32.points, 200 + EXTREME_POINTS, "{name}");
        assert_eq!(s32.lanes, s32.points * lanes, "{name}");
        assert_eq!((s64.points, sx.points), (200, EXTREME_POINTS), "{name}");
        assert_eq!((s32.max_ulp, s32.max_abs), (0, 0.0), "{name}");
        assert!(s32.worst.is_empty(), "{name}: {}", s32.worst);
        assert!(s64.max_rel <= o.f64_tol, "{name}");
    }
    // sin and division round in f32: the f64 comparison sees a difference, a small one.
    let div = &get(&d, "o_div").vs_interp64;
    assert!(div.max_rel > 0.0 && div.max_rel < 1e-5, "{div:#?}");
    assert!(
        div.max_ulp >= 1 && div.worst.starts_with("random "),
        "{div:#?}"
    );
    // Integers and booleans are exact in f64 too (u * 8 is exact in both).
    for name in ["o_floor", "o_gt"] {
        let s = &get(&d, name).vs_interp64;
        assert_eq!((s.exact_mismatch, s.max_abs), (0, 0.0), "{name}");
    }
    // At the extreme points the division gives NaN and Inf in both interpreters alike.
    let sx = &get(&d, "o_div").vs_interp64_extreme;
    assert_eq!(sx.nonfinite_jit + sx.nonfinite_ref, 0, "{sx:#?}");
    let s = get(&d, "o_str");
    assert!(s.pass && s.status.starts_with("not compared"), "{s:#?}");
    assert_eq!(s.ty, Some(Type::String));
    let t = diff::table(&d);
    assert_eq!(
        t.lines().last(),
        Some("6 outputs: 5 pass, 0 fail, 1 not compared"),
        "{t}"
    );
}

#[test]
fn unfolded_math_graph_matches_both_interpreters() {
    // Unfolded, the constants' arithmetic runs in the JIT and the interpreters too.
    let o = DiffOptions {
        points: 100,
        build: BuildOptions {
            fold: false,
            ..Default::default()
        },
        ..Default::default()
    };
    let d = run(MATH, &[], &o);
    assert!(d.len() >= 5, "{d:#?}");
    for x in &d {
        assert!(x.pass, "{}: {x:#?}", x.name);
    }
}

#[test]
fn noise_graph_matches_both_interpreters() {
    let body = r#"
  <texcoord name="uv" type="vector2" />
  <multiply name="uv8" type="vector2"><input name="in1" type="vector2" nodename="uv" /><input name="in2" type="float" value="8" /></multiply>
  <noise2d name="n2" type="float"><input name="texcoord" type="vector2" nodename="uv8" /></noise2d>
  <fractal3d name="f3" type="float"><input name="octaves" type="integer" value="5" /></fractal3d>
  <cellnoise2d name="c2" type="float"><input name="texcoord" type="vector2" nodename="uv8" /></cellnoise2d>
  <worleynoise3d name="w3" type="float" />
  <output name="o_noise" type="float" nodename="n2" />
  <output name="o_fractal" type="float" nodename="f3" />
  <output name="o_cell" type="float" nodename="c2" />
  <output name="o_worley" type="float" nodename="w3" />"#;
    let d = run(body, &[], &opts(300));
    assert_eq!(d.len(), 4, "{d:#?}");
    for x in &d {
        assert_eq!(x.status, "ok", "{x:#?}");
        assert!(x.pass32, "{}: {:#?}", x.name, x.vs_interp32);
        assert_eq!(x.vs_interp32.max_ulp, 0);
        println!(
            "{}: vs f64 max rel {:.2e}, max ulp {}",
            x.name, x.vs_interp64.max_rel, x.vs_interp64.max_ulp
        );
        assert!(x.pass64, "{}: {:#?}", x.name, x.vs_interp64);
    }
}

/// Writes an 8 x 8 RGB PNG: a gradient with a checker on top.
fn png(path: &Path) {
    let (w, h) = (8u32, 8u32);
    let mut bytes = vec![];
    for y in 0..h {
        for x in 0..w {
            let check = if (x + y) % 2 == 0 { 40 } else { 0 };
            bytes.extend([
                (x * 30 + check) as u8,
                (y * 30) as u8,
                (200 - x * 10 - y * 10) as u8,
            ]);
        }
    }
    image::save_buffer_with_format(
        path,
        &bytes,
        w,
        h,
        image::ExtendedColorType::Rgb8,
        image::ImageFormat::Png,
    )
    .expect("write the png");
}

#[test]
fn texture_graph_reads_through_the_store() {
    let dir = TempDir::new("tex");
    png(&dir.0.join("tex.png"));
    let doc_path = dir.0.join("tex.mtlx");
    let body = r#"
  <image name="img" type="color3"><input name="file" type="filename" value="tex.png" /></image>
  <image name="clamped" type="color3">
    <input name="file" type="filename" value="tex.png" />
    <input name="uaddressmode" type="string" value="clamp" />
    <input name="filtertype" type="string" value="cubic" />
  </image>
  <output name="o_img" type="color3" nodename="img" />
  <output name="o_clamped" type="color3" nodename="clamped" />"#;
    std::fs::write(&doc_path, mtlx(body)).expect("write the document");
    let doc = Arc::new(load_file(&doc_path, &LoadOptions::default()).expect("load"));
    let store = TextureStore::new(StoreOptions::default());
    let d = run_doc(&doc, &[], &store, &opts(200));
    assert_eq!(d.len(), 2, "{d:#?}");
    for x in &d {
        assert_eq!(x.status, "ok", "{x:#?}");
        assert!(x.pass32, "{}: {:#?}", x.name, x.vs_interp32);
        assert!(x.pass64, "{}: {:#?}", x.name, x.vs_interp64);
    }
    let s = store.stats();
    assert_eq!((s.decoded, s.failed), (1, 0), "{s:?}: the png is read once");
    assert!(store.warnings().is_empty(), "{:?}", store.warnings());
}

/// (x + 1e8) - 1e8 in f32 keeps only multiples of 8 of x (the spacing of f32 at 1e8): x is
/// lost (0 or 8 instead of a value in [-0.25, 1.25]), while f64 gives x back.
const CANCEL: &str = r#"
  <texcoord name="uv" type="vector2" />
  <extract name="u" type="float"><input name="in" type="vector2" nodename="uv" /><input name="index" type="integer" value="0" /></extract>
  <add name="big" type="float"><input name="in1" type="float" nodename="u" /><input name="in2" type="float" value="1e8" /></add>
  <subtract name="back" type="float"><input name="in1" type="float" nodename="big" /><input name="in2" type="float" value="1e8" /></subtract>
  <multiply name="huge" type="float"><input name="in1" type="float" nodename="u" /><input name="in2" type="float" value="1e30" /></multiply>
  <multiply name="huge2" type="float"><input name="in1" type="float" nodename="huge" /><input name="in2" type="float" value="1e30" /></multiply>
  <divide name="over" type="float"><input name="in1" type="float" nodename="huge2" /><input name="in2" type="float" value="1e30" /></divide>
  <output name="o_cancel" type="float" nodename="back" />
  <output name="o_overflow" type="float" nodename="over" />"#;

#[test]
fn f64_comparison_fails_on_cancellation_and_overflow() {
    let o = opts(200);
    let d = run(CANCEL, &[], &o);
    let c = get(&d, "o_cancel");
    assert_eq!(c.status, "ok");
    // The JIT is still the f32 interpreter's bits.
    assert!(c.pass32, "{:#?}", c.vs_interp32);
    assert!(!c.pass64 && !c.pass, "{c:#?}");
    let s = &c.vs_interp64;
    assert!(s.max_rel > 0.1 && s.max_abs > 0.1, "{s:#?}");
    assert_eq!(s.nonfinite_jit, 0);
    assert!(s.worst.starts_with("random "), "{}", s.worst);

    // u * 1e30 * 1e30 overflows f32 (Inf) where f64 keeps u * 1e30 finite after the division.
    let v = get(&d, "o_overflow");
    assert!(v.pass32, "{:#?}", v.vs_interp32);
    assert!(!v.pass64, "{v:#?}");
    assert!(v.vs_interp64.nonfinite_jit > 0, "{:#?}", v.vs_interp64);
    assert!(
        v.vs_interp64.worst.contains("inf (0x"),
        "{}",
        v.vs_interp64.worst
    );

    let t = diff::table(&d);
    println!("{t}");
    assert!(t.contains("o_cancel: vs interp64: worst at random "), "{t}");
    assert!(t.contains("lanes not finite in the JIT only"), "{t}");
    assert_eq!(t.lines().last(), Some("2 outputs: 0 pass, 2 fail"), "{t}");

    // The tolerance decides: a loose one passes the cancellation, not the overflow.
    let loose = DiffOptions {
        f64_tol: 10.0,
        ..o.clone()
    };
    let d = run(CANCEL, &[], &loose);
    assert!(get(&d, "o_cancel").pass, "{:#?}", get(&d, "o_cancel"));
    assert!(!get(&d, "o_overflow").pass);

    // Without random points nothing is compared with f64, and nothing fails.
    let none = DiffOptions { points: 0, ..o };
    let d = run(CANCEL, &[], &none);
    assert!(
        d.iter().all(|x| x.pass && x.vs_interp64.points == 0),
        "{d:#?}"
    );
    assert!(d
        .iter()
        .all(|x| x.vs_interp64_extreme.points == EXTREME_POINTS));
}

#[test]
fn named_geometric_properties_are_set() {
    // With the property missing the node gives its default 0 and (0 + 1e8) - 1e8 = 0 in
    // both precisions; the random values in [0, 1] that diff sets are cancelled in f32.
    let body = r#"
  <geompropvalue name="gp" type="float"><input name="geomprop" type="string" value="wetness" /><input name="default" type="float" value="0" /></geompropvalue>
  <add name="big" type="float"><input name="in1" type="float" nodename="gp" /><input name="in2" type="float" value="1e8" /></add>
  <subtract name="back" type="float"><input name="in1" type="float" nodename="big" /><input name="in2" type="float" value="1e8" /></subtract>
  <geompropvalue name="gi" type="integer"><input name="geomprop" type="string" value="id" /><input name="default" type="integer" value="0" /></geompropvalue>
  <output name="o_float" type="float" nodename="back" />
  <output name="o_int" type="integer" nodename="gi" />"#;
    let d = run(body, &[], &opts(100));
    let f = get(&d, "o_float");
    assert!(f.pass32 && !f.pass64, "{f:#?}");
    let i = get(&d, "o_int");
    assert!(i.pass, "{i:#?}");
}

#[test]
fn errors_are_failures_with_their_status_and_json_is_valid() {
    let d = run(MATH, &["o_div", "no\"such\\output"], &opts(10));
    assert_eq!(d.len(), 2);
    let bad = &d[1];
    assert_eq!(bad.name, "no\"such\\output");
    assert!(
        bad.status.starts_with("error:") && !bad.pass && bad.ty.is_none(),
        "{bad:#?}"
    );
    let j = diff::json(&d);
    let v: serde_json::Value = serde_json::from_str(&j).unwrap_or_else(|e| panic!("{e}:\n{j}"));
    assert_eq!(v["outputs"][1]["name"], "no\"such\\output", "{j}");
    assert_eq!(
        v["summary"],
        serde_json::json!({"outputs": 2, "pass": 1, "fail": 1, "not_compared": 0}),
        "{j}"
    );
    let t = diff::table(&d);
    assert!(t.contains("no\"such\\output: error:"), "{t}");
    assert_eq!(t.lines().last(), Some("2 outputs: 1 pass, 1 fail"), "{t}");

    // Failing comparisons: escaped worst-point descriptions, non-finite numbers as null.
    let d = run(CANCEL, &[], &opts(20));
    let j = diff::json(&d);
    serde_json::from_str::<serde_json::Value>(&j).unwrap_or_else(|e| panic!("{e}:\n{j}"));
    assert!(
        j.contains(r#""pass": false"#) && j.contains(r#""type": "float""#),
        "{j}"
    );
}

#[test]
fn table_columns_are_aligned() {
    let d = run(MATH, &[], &opts(20));
    let t = diff::table(&d);
    let lines: Vec<&str> = t.lines().collect();
    let header = lines[0];
    let rows = &lines[1..=d.len()];
    for col in ["type", "points", "f32 ulp", "f64 rel", "result"] {
        let at = header
            .find(col)
            .unwrap_or_else(|| panic!("no {col} in {header}"));
        for r in rows {
            let before = &r[at - 2..at];
            assert!(
                before == "  " && !r[at..].starts_with(' '),
                "column {col} not at {at} in\n{t}"
            );
        }
    }
    for x in &d {
        assert!(
            rows.iter().any(|r| r.starts_with(&format!("{} ", x.name))),
            "{t}"
        );
    }
}

#[test]
fn seeds_change_the_points_not_the_verdict() {
    let a = run(MATH, &["o_div"], &opts(50));
    let b = run(MATH, &["o_div"], &opts(50));
    assert_eq!(a, b, "the same seed gives the same diff");
    let c = run(
        MATH,
        &["o_div"],
        &DiffOptions {
            points: 50,
            seed: 12345,
            ..Default::default()
        },
    );
    assert!(c[0].pass);
    assert_ne!(a[0].vs_interp64.worst, c[0].vs_interp64.worst);
}

// ---------------------------------------------------------------------------------------------
// Every testsuite document
// ---------------------------------------------------------------------------------------------

fn shared() -> Option<PathBuf> {
    let p = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../shared"));
    if p.join("testsuite/stdlib").is_dir() && p.join("reference/pbr").is_dir() {
        Some(p)
    } else {
        eprintln!(
            "skipped: ../shared not present (the testsuite diff needs ../shared/testsuite/stdlib and ../shared/reference/pbr)"
        );
        None
    }
}

#[test]
fn every_testsuite_output_passes_diff() {
    let Some(shared) = shared() else { return };
    let t0 = std::time::Instant::now();
    let opts = LoadOptions::default();
    let mut pbr = Library::stdlib();
    pbr.add_folder(&shared.join("reference/pbr"), &opts)
        .expect("reference/pbr library");
    let suite = shared.join("testsuite/stdlib");
    let files = mxjit::front::mtlx_files(&suite).expect("testsuite documents");
    assert!(!files.is_empty());
    let store = TextureStore::new(StoreOptions {
        search_paths: vec![shared.join("testsuite")],
        ..Default::default()
    });
    let dopts = DiffOptions {
        points: 300,
        ..Default::default()
    };
    let (mut all, mut skipped) = (vec![], vec![]);
    for f in &files {
        let rel = f.strip_prefix(&suite).unwrap().display().to_string();
        // With the pbr interfaces as `--library` (some documents' renderables reach
        // standard_surface; the stdlib nodes resolve the same with or without them).
        if let Err(e) = mxjit::check(f, &pbr, &opts) {
            let why = e.to_string();
            let why = if why.contains("struct type") {
                "struct types are not supported".to_string()
            } else {
                why
            };
            skipped.push(format!("{rel} ({why})"));
            continue;
        }
        let base = &pbr;
        let doc = Arc::new(load_file(f, &opts).expect("load"));
        let lib = base.for_document(&doc).expect("library");
        let paths: Vec<String> = mxjit::resolve::renderables(&doc)
            .into_iter()
            .map(|r| r.path)
            .collect();
        for d in diff::diff(&doc, &lib, &paths, &store, &dopts) {
            all.push((rel.clone(), d));
        }
    }
    let fail32: Vec<_> = all
        .iter()
        .filter(|(_, d)| !d.pass32 && d.status == "ok" || d.status.starts_with("error"))
        .collect();
    let fail64: Vec<_> = all
        .iter()
        .filter(|(_, d)| d.status == "ok" && !d.pass64)
        .collect();
    let compared = all.iter().filter(|(_, d)| d.status == "ok").count();
    println!(
        "testsuite diff: {} documents ({} skipped: {skipped:?}), {} outputs ({compared} compared), {} + {EXTREME_POINTS} points, {:.1} s",
        files.len(),
        skipped.len(),
        all.len(),
        dopts.points,
        t0.elapsed().as_secs_f64()
    );
    for (rel, d) in all.iter().filter(|(_, d)| d.status != "ok") {
        println!("  {rel}: {}: {}", d.name, d.status);
    }
    let worst64 = all
        .iter()
        .filter(|(_, d)| d.status == "ok" && d.pass64)
        .max_by(|a, b| a.1.vs_interp64.max_rel.total_cmp(&b.1.vs_interp64.max_rel));
    if let Some((rel, d)) = worst64 {
        println!(
            "largest f64 difference of a passing output: {rel}: {}: {:.2e} ({})",
            d.name, d.vs_interp64.max_rel, d.vs_interp64.worst
        );
    }
    println!("{} outputs fail the f64 comparison:", fail64.len());
    for (rel, d) in &fail64 {
        let s = &d.vs_interp64;
        println!(
            "  {rel}: {} ({}): max rel {:.2e}, nonfinite_jit {}, exact {}; worst at {}",
            d.name,
            d.ty.as_ref().map_or("-".into(), |t| t.to_string()),
            s.max_rel,
            s.nonfinite_jit,
            s.exact_mismatch,
            s.worst
        );
    }
    for (rel, d) in fail32.iter().take(20) {
        println!("FAIL {rel}: {}: {} {:#?}", d.name, d.status, d.vs_interp32);
    }
    assert!(compared > 100, "only {compared} outputs compared");
    assert!(
        fail32.is_empty(),
        "{} outputs differ from the f32 interpreter",
        fail32.len()
    );
    // `mxjit diff` passes everywhere: the f64 interpreter computes what the reference
    // defines by f32 rounding (the hex-tile hash) in f32 too.
    let beyond: Vec<_> = fail64
        .iter()
        .map(|(rel, d)| format!("{rel}: {}", d.name))
        .collect();
    assert!(
        beyond.is_empty(),
        "outputs beyond the f64 tolerance: {beyond:?}"
    );
}
