//! Evaluation modes, error against run time (issue 7). `cargo bench --bench modes`.
//!
//! For every benches/graphs/*.mtlx (textures from examples/materials/textures) and every
//! mode of `mxjit_cli::bench::Mode` (interp64, interp32, jit-none, jit, jit-fast, and the
//! hand-written Rust peer where the graph has one):
//!
//! - first a table from `mxjit_cli::bench` over 4096 shading points (a 64 x 64 bake): compile
//!   ms, ns per sample (median of 3 runs) and the errors against interp64 (max abs, RMS,
//!   max ulp, non-finite where interp64 is finite). `mxjit bench` gives the same report
//!   over 65,536 points, with JSON and a plot;
//! - then criterion: `modes/<mode>/<graph>`, one evaluation of the 4096 points per
//!   iteration (throughput in elements = shading points), and `modes_compile/<mode>/<graph>`
//!   for the JIT modes.
//!
//! Under `cargo test --benches` criterion runs each benchmark once and the table uses 256
//! points and one run.

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Duration;

use criterion::{BenchmarkId, Criterion, SamplingMode, Throughput};
use mxjit::front::{load_file, LoadOptions};
use mxjit::ir::{BuildOptions, Graph, Request};
use mxjit::library::Library;
use mxjit::texture::{StoreOptions, TextureStore};
use mxjit_cli::bench::{self, BenchOptions, Evaluator, Mode};

/// The repository root (the benchmark set and the example textures live there).
const MANIFEST: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/..");

struct G {
    name: String,
    graph: Graph,
    store: Arc<TextureStore>,
}

fn graphs() -> Vec<G> {
    let dir = Path::new(MANIFEST).join("benches/graphs");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .expect("benches/graphs")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "mtlx"))
        .collect();
    files.sort();
    let base = Library::stdlib();
    files
        .iter()
        .map(|f| {
            let doc = Arc::new(load_file(f, &LoadOptions::default()).expect("load"));
            let lib = base.for_document(&doc).expect("library");
            let graph = mxjit::ir::build(&lib, &doc, &Request::All, &BuildOptions::default())
                .expect("IR build");
            let store = TextureStore::new(StoreOptions {
                search_paths: vec![Path::new(MANIFEST).join("examples/materials/textures")],
                ..Default::default()
            });
            G {
                name: f.file_stem().unwrap().to_string_lossy().into_owned(),
                graph,
                store,
            }
        })
        .collect()
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let full = args.iter().any(|a| a == "--bench") && !args.iter().any(|a| a == "--test");
    let gs = graphs();
    let (points, runs) = if full { (4096, 3) } else { (256, 1) };
    let opts = BenchOptions {
        points,
        runs,
        ..Default::default()
    };
    let results: Vec<_> = gs
        .iter()
        .map(|g| bench::bench_graph(&g.name, &g.graph, 0.0, &g.store, &opts).expect("bench"))
        .collect();
    println!("{}", bench::table(&results));

    let side = bench::side(points);
    let pts: Vec<_> = (0..side * side).map(|i| bench::point(i, side)).collect();
    let mut c = Criterion::default().configure_from_args();
    let mut group = c.benchmark_group("modes");
    group.throughput(Throughput::Elements(pts.len() as u64));
    group.sampling_mode(SamplingMode::Flat);
    group.warm_up_time(Duration::from_millis(500));
    group.measurement_time(Duration::from_secs(2));
    group.sample_size(10);
    for g in &gs {
        for mode in Mode::ALL {
            let Some(mut ev) = Evaluator::new(mode, &g.name, &g.graph, &g.store).expect("mode")
            else {
                continue;
            };
            let lanes = results
                .iter()
                .find(|r| r.name == g.name)
                .map_or(0, |r| r.lanes);
            let mut out = vec![0.0f32; lanes];
            group.bench_function(BenchmarkId::new(mode.name(), &g.name), |b| {
                b.iter(|| {
                    for p in &pts {
                        ev.eval(p, &mut out);
                    }
                    std::hint::black_box(&out);
                })
            });
        }
    }
    group.finish();
    let mut comp = c.benchmark_group("modes_compile");
    comp.sampling_mode(SamplingMode::Flat);
    comp.warm_up_time(Duration::from_millis(500));
    comp.measurement_time(Duration::from_secs(2));
    comp.sample_size(10);
    for g in &gs {
        for mode in [Mode::JitNone, Mode::Jit, Mode::JitFast] {
            comp.bench_function(BenchmarkId::new(mode.name(), &g.name), |b| {
                b.iter(|| Evaluator::new(mode, &g.name, &g.graph, &g.store).expect("compile"))
            });
        }
    }
    comp.finish();
    c.final_summary();
}
