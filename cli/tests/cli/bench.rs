//! `mxjit_cli::bench` and `mxjit bench`: every mode is measured, the error columns mean what
//! they say (bit-identical modes have identical errors, an overflow is counted as
//! non-finite), jit-fast keeps the trig graph's outputs within 1e-5, and the command writes
//! its table, JSON and plot.

use std::path::Path;
use std::process::Command;
use std::sync::Arc;

use mxjit::front::{load_file, load_str, LoadOptions};
use mxjit::library::Library;
use mxjit::texture::{StoreOptions, TextureStore};
use mxjit_cli::bench::{bench_document, BenchOptions, Mode};

const MANIFEST: &str = crate::ROOT;

fn store() -> Arc<TextureStore> {
    TextureStore::new(StoreOptions::default())
}

fn opts(points: usize) -> BenchOptions {
    BenchOptions {
        points,
        runs: 1,
        ..Default::default()
    }
}

#[test]
fn every_mode_on_the_trig_graph() {
    let path = Path::new(MANIFEST).join("benches/graphs/trig.mtlx");
    let doc = Arc::new(load_file(&path, &LoadOptions::default()).unwrap());
    let lib = Library::stdlib().for_document(&doc).unwrap();
    let r = bench_document("trig", &doc, &lib, &store(), &opts(1024)).unwrap();
    assert_eq!(r.points, 1024);
    assert_eq!(r.lanes, 4, "base_color and roughness");
    let modes: Vec<Mode> = r.modes.iter().map(|m| m.mode).collect();
    let want: Vec<Mode> = Mode::ALL
        .into_iter()
        .filter(|m| *m != Mode::JitBake)
        .collect();
    assert_eq!(
        modes, want,
        "trig has a peer: every mode but jit-bake, which bakes graphs of one output"
    );
    for m in &r.modes {
        assert!(m.ns_per_sample > 0.0, "{:?}", m.mode);
        assert_eq!(m.err.nonfinite, 0, "{:?}", m.mode);
        assert_eq!(m.err.compared, 1024 * 4, "{:?}", m.mode);
    }
    let e = |m: Mode| r.mode(m).unwrap().err.clone();
    // The f64 interpreter's own row is its rounding to f32: never an ulp off.
    assert_eq!(e(Mode::Interp64).max_ulp, 0);
    assert!(e(Mode::Interp64).max_abs < 6e-8);
    // The JIT modes and the peer give the f32 interpreter's bits: the same errors.
    for m in [Mode::JitNone, Mode::Jit, Mode::JitBatch, Mode::Rust] {
        assert_eq!(e(m), e(Mode::Interp32), "{m:?}");
    }
    // Batched fast mode gives fast mode's bits.
    assert_eq!(e(Mode::JitFastBatch), e(Mode::JitFast));
    // The acceptance bound of jit-fast on outputs in [0, 1].
    let fast = e(Mode::JitFast);
    println!(
        "trig at 1024 points: jit max abs {:.2e}, jit-fast {:.2e}",
        e(Mode::Jit).max_abs,
        fast.max_abs
    );
    assert!(fast.max_abs <= 1e-5, "jit-fast {:e}", fast.max_abs);
    assert!(fast.max_abs > 0.0);
}

#[test]
fn the_bake_mode_gives_the_batch_modes_bits() {
    // One color3 output: the bake writes the batch function's results into its image.
    let path = Path::new(MANIFEST).join("benches/graphs/noise.mtlx");
    let doc = Arc::new(load_file(&path, &LoadOptions::default()).unwrap());
    let lib = Library::stdlib().for_document(&doc).unwrap();
    let o = BenchOptions {
        modes: vec![Mode::JitBatch, Mode::JitBake],
        ..opts(1000)
    };
    let r = bench_document("noise", &doc, &lib, &store(), &o).unwrap();
    // 1000 points are the pixels of a 32 x 32 image.
    assert_eq!(r.points, 1024);
    let e = |m: Mode| r.mode(m).unwrap().err.clone();
    assert_eq!(e(Mode::JitBake), e(Mode::JitBatch));
    assert_eq!(e(Mode::JitBake).compared, 1024 * 3);
    assert!(r.mode(Mode::JitBake).unwrap().ns_per_sample > 0.0);
}

#[test]
fn an_f32_overflow_counts_as_non_finite() {
    // (u + 1) * 1e30 * 1e30 / 1e30 overflows in f32 (Inf), not in f64.
    let text = r#"<?xml version="1.0"?>
<materialx version="1.39">
  <texcoord name="tc" type="vector2" />
  <extract name="u" type="float"><input name="in" type="vector2" nodename="tc" /><input name="index" type="integer" value="0" /></extract>
  <add name="u1" type="float"><input name="in1" type="float" nodename="u" /><input name="in2" type="float" value="1" /></add>
  <multiply name="a" type="float"><input name="in1" type="float" nodename="u1" /><input name="in2" type="float" value="1e30" /></multiply>
  <multiply name="b" type="float"><input name="in1" type="float" nodename="a" /><input name="in2" type="float" value="1e30" /></multiply>
  <divide name="c" type="float"><input name="in1" type="float" nodename="b" /><input name="in2" type="float" value="1e30" /></divide>
  <output name="out" type="float" nodename="c" />
</materialx>
"#;
    let doc = Arc::new(load_str(text, "overflow.mtlx", &LoadOptions::default()).unwrap());
    let lib = Library::stdlib().for_document(&doc).unwrap();
    let o = BenchOptions {
        modes: vec![Mode::Interp64, Mode::Interp32, Mode::Jit],
        ..opts(64)
    };
    let r = bench_document("overflow", &doc, &lib, &store(), &o).unwrap();
    assert_eq!(
        r.mode(Mode::Rust).map(|m| m.mode),
        None,
        "no peer, no rust row"
    );
    let jit = &r.mode(Mode::Jit).unwrap().err;
    assert_eq!(jit.nonfinite, 64, "every point overflows in f32");
    assert_eq!(jit.compared, 0);
    assert_eq!(r.mode(Mode::Interp64).unwrap().err.nonfinite, 0);
}

#[test]
fn the_command_writes_its_table_json_and_plot() {
    let dir = std::env::temp_dir().join(format!("mxjit-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (json, svg) = (dir.join("b.json"), dir.join("b.svg"));
    let doc = Path::new(MANIFEST).join("benches/graphs/noise.mtlx");
    let out = Command::new(env!("CARGO_BIN_EXE_mxjit"))
        .args([
            "bench",
            doc.to_str().unwrap(),
            "--points",
            "256",
            "--runs",
            "1",
        ])
        .args(["--modes", "interp64,jit,jit-fast,rust"])
        .arg("--json")
        .arg(&json)
        .arg("--plot")
        .arg(&svg)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(stdout.starts_with("graph "), "{stdout}");
    for m in ["interp64", "jit", "jit-fast", "rust"] {
        assert!(
            stdout
                .lines()
                .any(|l| l.starts_with("noise") && l.split_whitespace().nth(1) == Some(m)),
            "{m} row: {stdout}"
        );
    }
    assert!(stdout.contains("median max abs"), "{stdout}");
    let j = std::fs::read_to_string(&json).unwrap();
    assert!(
        j.contains("\"points\": 256") && j.contains("\"mode\": \"jit-fast\""),
        "{j}"
    );
    assert!(j.contains("\"summary\""), "{j}");
    let s = std::fs::read_to_string(&svg).unwrap();
    assert!(s.contains("<svg") && s.contains("jit-fast") && s.contains("noise"));
    // A bad mode is an error that names it.
    let bad = Command::new(env!("CARGO_BIN_EXE_mxjit"))
        .args(["bench", doc.to_str().unwrap(), "--modes", "jit,turbo"])
        .output()
        .unwrap();
    assert!(!bad.status.success());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("turbo"));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_graph_whose_texture_files_are_missing_is_not_timed() {
    let doc = Path::new(MANIFEST).join("benches/graphs/texture.mtlx");
    let run = |cwd: &Path| {
        Command::new(env!("CARGO_BIN_EXE_mxjit"))
            .current_dir(cwd)
            .args(["bench", doc.to_str().unwrap(), "--modes", "jit"])
            .args(["--points", "64", "--runs", "1"])
            .output()
            .unwrap()
    };
    // From the repository root the example textures are on the search path, also for a
    // document given explicitly.
    let ok = run(Path::new(MANIFEST));
    assert!(
        ok.status.success(),
        "{}",
        String::from_utf8_lossy(&ok.stderr)
    );
    assert!(String::from_utf8_lossy(&ok.stdout).contains("texture  jit"));
    // Elsewhere they are not found: an error naming the file, no row.
    let bad = run(&std::env::temp_dir());
    let err = String::from_utf8_lossy(&bad.stderr);
    assert!(!bad.status.success());
    assert!(
        err.contains("does not exist") && err.contains(".png") && err.contains("--path"),
        "{err}"
    );
    assert!(!String::from_utf8_lossy(&bad.stdout).contains("texture  jit"));
}
