//! JIT benchmarks. `cargo bench --bench jit` (a filter argument runs only the criterion
//! benchmarks and custom sections whose names contain it).
//!
//! - compile latency (custom measurement, printed as a table): `CompiledMaterial::compile`
//!   (OptLevel::Speed) of the already-built IR, and IR build + compile, for every output of
//!   every ../shared/testsuite document that compiles (one graph per output, folded as a user
//!   would; skipped with a message when ../shared is absent) and every tests/probes/*.mtlx
//!   probe; median of 5 runs each, then count, median, p90, max and the slowest 5 over the set.
//! - scaling (custom): load, IR build and compile of synthetic graphs of 1k, 10k and 100k
//!   nodes: `synth::chain_doc` and a random DAG of arithmetic with a few noise nodes
//!   ([`dag_doc`]), in ms and ms per 1k nodes.
//! - throughput (criterion, plus a custom summary with the interp/jit ratio): single-thread
//!   evaluation over 4096 shading points (a 64 x 64 bake) of the JIT and of `Interp::<f32>`
//!   on benches/graphs/{arithmetic,math,noise,conditional}.mtlx (arithmetic: color3 grading
//!   chains, no transcendental calls; math: sin, pow, sqrt, normalize in a latency-bound
//!   chain). The JIT is checked bit for bit
//!   against the interpreter on those points first.
//!
//! Under `cargo test --benches` (no `--bench` argument) criterion runs each benchmark once
//! and the custom sections run on a small subset, once, so that the target stays quick.

use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::{Duration, Instant};

use criterion::{BenchmarkId, Criterion, SamplingMode, Throughput};
use mxjit::codegen::{CompiledMaterial, OptLevel};
use mxjit::document::Document;
use mxjit::front::{load_file, load_str, LoadOptions};
use mxjit::interp::{Interp, V};
use mxjit::ir::{self, BuildOptions, Expr, Graph, Request};
use mxjit::library::Library;
use mxjit_cli::synth::chain_doc;
use mxjit_runtime::ShadingContext;

const MANIFEST: &str = env!("CARGO_MANIFEST_DIR");

/// The throughput graphs: (name, file under benches/graphs).
const GRAPHS: &[(&str, &str)] = &[
    ("arithmetic", "arithmetic.mtlx"),
    ("math", "math.mtlx"),
    ("noise", "noise.mtlx"),
    ("conditional", "conditional.mtlx"),
];

/// Side of the bake of the throughput set (64 x 64 = 4096 points).
const SIDE: usize = 64;

struct Args {
    /// `cargo bench`: full measurements. Otherwise (cargo test --benches) a quick pass.
    bench: bool,
    filter: Option<String>,
}

impl Args {
    fn parse() -> Args {
        let args: Vec<String> = std::env::args().skip(1).collect();
        let bench = args.iter().any(|a| a == "--bench") && !args.iter().any(|a| a == "--test");
        // The first positional argument (criterion's filter); options that take a value are
        // not used with this bench.
        let filter = args.iter().find(|a| !a.starts_with('-')).cloned();
        Args { bench, filter }
    }

    fn runs(&self, section: &str) -> bool {
        self.filter.as_deref().is_none_or(|f| section.contains(f))
    }
}

fn loaded(path: &Path, base: &Library) -> Option<(Arc<Document>, Library)> {
    let doc = Arc::new(load_file(path, &LoadOptions::default()).ok()?);
    let lib = base.for_document(&doc).ok()?;
    Some((doc, lib))
}

fn build(lib: &Library, doc: &Arc<Document>, req: &Request) -> Graph {
    ir::build(lib, doc, req, &BuildOptions::default()).expect("IR build")
}

fn ops(g: &Graph) -> usize {
    g.nodes
        .iter()
        .filter(|n| matches!(n.expr, Expr::Op { .. }))
        .count()
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

fn time<T>(f: impl FnOnce() -> T) -> (f64, T) {
    let t = Instant::now();
    let r = f();
    (ms(t.elapsed()), r)
}

// ------------------------------------------------------------------ compile latency

/// One graph of the compile-latency set.
struct Item {
    name: String,
    doc: Arc<Document>,
    lib: Library,
    req: Request,
}

struct Timed {
    name: String,
    nodes: usize,
    compile: f64,
    build_compile: f64,
}

/// Every output of every test-suite document that builds and compiles, one graph each.
fn testsuite_items(limit: usize) -> Option<(Vec<Item>, usize)> {
    let shared = Path::new(MANIFEST).join("../shared");
    let suite = shared.join("testsuite/stdlib");
    if !suite.is_dir() || !shared.join("reference/pbr").is_dir() {
        println!("compile latency: ../shared not present, the test-suite set is skipped");
        return None;
    }
    let stdlib = Library::stdlib();
    let mut pbr = Library::stdlib();
    pbr.add_folder(&shared.join("reference/pbr"), &LoadOptions::default())
        .expect("reference/pbr");
    let files = mxjit::front::mtlx_files(&suite).unwrap();
    let (mut items, mut rejected) = (vec![], 0);
    for f in files {
        let rel = f.strip_prefix(&suite).unwrap().display().to_string();
        let opts = LoadOptions::default();
        let base = if mxjit::check(&f, &stdlib, &opts).is_ok() {
            &stdlib
        } else if mxjit::check(&f, &pbr, &opts).is_ok() {
            &pbr
        } else {
            rejected += 1; // struct documents
            continue;
        };
        let Some((doc, lib)) = loaded(&f, base) else {
            rejected += 1;
            continue;
        };
        for r in mxjit::resolve::renderables(&doc) {
            let req = Request::Paths(vec![r.path.clone()]);
            let g = build(&lib, &doc, &req);
            if CompiledMaterial::compile(&g, OptLevel::Speed).is_err() {
                rejected += 1; // texture and convolution nodes
                continue;
            }
            items.push(Item {
                name: format!("{rel}: {}", r.path),
                doc: doc.clone(),
                lib: lib.clone(),
                req,
            });
            if items.len() >= limit {
                return Some((items, rejected));
            }
        }
    }
    Some((items, rejected))
}

fn probe_items(limit: usize) -> (Vec<Item>, usize) {
    let dir = Path::new(MANIFEST).join("tests/probes");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "mtlx"))
        .collect();
    files.sort();
    let stdlib = Library::stdlib();
    let (mut items, mut rejected) = (vec![], 0);
    for f in files.into_iter().take(limit) {
        let Some((doc, lib)) = loaded(&f, &stdlib) else {
            rejected += 1;
            continue;
        };
        let g = build(&lib, &doc, &Request::All);
        if CompiledMaterial::compile(&g, OptLevel::Speed).is_err() {
            rejected += 1;
            continue;
        }
        items.push(Item {
            name: f.file_name().unwrap().to_string_lossy().into_owned(),
            doc,
            lib,
            req: Request::All,
        });
    }
    (items, rejected)
}

fn measure(items: &[Item], runs: usize) -> Vec<Timed> {
    items
        .iter()
        .map(|it| {
            let g = build(&it.lib, &it.doc, &it.req);
            let mut c: Vec<f64> = (0..runs)
                .map(|_| {
                    let (t, cm) = time(|| CompiledMaterial::compile(&g, OptLevel::Speed));
                    drop(black_box(cm));
                    t
                })
                .collect();
            let mut bc: Vec<f64> = (0..runs)
                .map(|_| {
                    let (t, cm) = time(|| {
                        let g = build(&it.lib, &it.doc, &it.req);
                        CompiledMaterial::compile(&g, OptLevel::Speed)
                    });
                    drop(black_box(cm));
                    t
                })
                .collect();
            Timed {
                name: it.name.clone(),
                nodes: g.nodes.len(),
                compile: median(&mut c),
                build_compile: median(&mut bc),
            }
        })
        .collect()
}

fn summarize(set: &str, timed: &[Timed]) {
    if timed.is_empty() {
        println!("{set:<10} nothing compiled");
        return;
    }
    for (what, get) in [
        ("compile", (|t: &Timed| t.compile) as fn(&Timed) -> f64),
        ("build+compile", |t: &Timed| t.build_compile),
    ] {
        let mut v: Vec<f64> = timed.iter().map(get).collect();
        v.sort_by(f64::total_cmp);
        let q = |p: f64| v[((v.len() - 1) as f64 * p).round() as usize];
        println!(
            "{set:<10} {what:<14} {:>5} {:>9.3} {:>9.3} {:>9.3} {:>9.3}",
            v.len(),
            q(0.5),
            q(0.9),
            v[v.len() - 1],
            v.iter().sum::<f64>()
        );
    }
    let mut by: Vec<&Timed> = timed.iter().collect();
    by.sort_by(|a, b| b.compile.total_cmp(&a.compile));
    println!("  slowest compiles of {set}:");
    for t in by.iter().take(5) {
        println!(
            "    {:>8.3} ms compile, {:>8.3} ms build+compile, {:>5} IR nodes  {}",
            t.compile, t.build_compile, t.nodes, t.name
        );
    }
}

fn compile_latency(a: &Args) {
    // Quick pass under cargo test: a few graphs of each set, one run.
    let (limit, runs) = if a.bench { (usize::MAX, 5) } else { (3, 1) };
    println!("\n== compile latency (OptLevel::Speed; median of {runs} runs per graph, ms) ==");
    let suite = testsuite_items(limit);
    let (probes, probes_rejected) = probe_items(limit);
    let ts = suite
        .as_ref()
        .map(|(items, _)| measure(items, runs))
        .unwrap_or_default();
    let ps = measure(&probes, runs);
    println!(
        "{:<10} {:<14} {:>5} {:>9} {:>9} {:>9} {:>9}",
        "set", "what", "count", "median", "p90", "max", "sum"
    );
    if let Some((_, rejected)) = &suite {
        summarize("testsuite", &ts);
        println!("  ({rejected} test-suite outputs or documents do not compile: textures, convolution, structs)");
    }
    summarize("probes", &ps);
    if probes_rejected > 0 {
        println!("  ({probes_rejected} probes do not compile)");
    }
    let all: Vec<Timed> = ts.into_iter().chain(ps).collect();
    summarize("all", &all);
    let slow: Vec<&Timed> = all.iter().filter(|t| t.compile > 20.0).collect();
    println!("graphs whose compile takes more than 20 ms: {}", slow.len());
}

// ------------------------------------------------------------------ scaling

/// A small deterministic generator (xorshift64*), so that the DAG is the same every run.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

/// A random DAG of about `n` float nodes: node i uses node i - 1 (so every node is live)
/// and a random earlier node, mostly one of the last 64 and sometimes any; arithmetic
/// (add, subtract, multiply, divide, min, max, mix, clamp, sin, sqrt) with a noise3d every
/// 97 nodes and a 3-octave fractal3d every 499, all fed by texcoord so nothing folds.
pub fn dag_doc(n: usize, seed: u64) -> String {
    let mut rng = Rng(seed | 1);
    let mut s = String::from("<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n");
    s.push_str("  <texcoord name=\"tc\" type=\"vector2\" />\n");
    s.push_str("  <extract name=\"x\" type=\"float\"><input name=\"in\" type=\"vector2\" nodename=\"tc\" /><input name=\"index\" type=\"integer\" value=\"0\" /></extract>\n");
    s.push_str("  <extract name=\"y\" type=\"float\"><input name=\"in\" type=\"vector2\" nodename=\"tc\" /><input name=\"index\" type=\"integer\" value=\"1\" /></extract>\n");
    let name = |i: usize| -> String {
        if i == 0 {
            "x".into()
        } else {
            format!("n{}", i - 1)
        }
    };
    let f =
        |n: &str, src: &str| format!("<input name=\"{n}\" type=\"float\" nodename=\"{src}\" />");
    let v = |n: &str, x: f64| format!("<input name=\"{n}\" type=\"float\" value=\"{x}\" />");
    // Nodes are numbered 1..=n (node 0 is x); `i` makes node n{i-1}.
    let mut i = 1;
    while i <= n {
        let prev = name(i - 1);
        let other = if rng.below(10) == 0 {
            name(rng.below(i))
        } else {
            name(i - 1 - rng.below(i.min(64)))
        };
        let me = name(i);
        if i % 97 == 0 || i % 499 == 0 {
            // A position from three live values, then a noise of it.
            let p = format!("p{i}");
            s.push_str(&format!(
                "  <combine3 name=\"{p}\" type=\"vector3\">{}{}{}</combine3>\n",
                f("in1", &prev),
                f("in2", &other),
                f("in3", "y")
            ));
            let pos = format!("<input name=\"position\" type=\"vector3\" nodename=\"{p}\" />");
            if i % 499 == 0 {
                s.push_str(&format!(
                    "  <fractal3d name=\"{me}\" type=\"float\"><input name=\"octaves\" type=\"integer\" value=\"3\" />{pos}</fractal3d>\n"
                ));
            } else {
                s.push_str(&format!(
                    "  <noise3d name=\"{me}\" type=\"float\">{pos}</noise3d>\n"
                ));
            }
            i += 1;
            continue;
        }
        let k = (rng.below(1000) as f64) / 500.0 - 1.0;
        let body = match rng.below(10) {
            0 => ("add", format!("{}{}", f("in1", &prev), f("in2", &other))),
            1 => (
                "subtract",
                format!("{}{}", f("in1", &prev), f("in2", &other)),
            ),
            2 => (
                "multiply",
                format!("{}{}", f("in1", &prev), f("in2", &other)),
            ),
            3 => ("divide", format!("{}{}", f("in1", &prev), f("in2", &other))),
            4 => ("min", format!("{}{}", f("in1", &prev), v("in2", k))),
            5 => ("max", format!("{}{}", f("in1", &prev), f("in2", &other))),
            6 => (
                "mix",
                format!("{}{}{}", f("fg", &prev), f("bg", &other), f("mix", "y")),
            ),
            7 => (
                "clamp",
                format!(
                    "{}{}{}",
                    f("in", &prev),
                    v("low", k - 1.0),
                    v("high", k + 1.0)
                ),
            ),
            8 => ("sin", f("in", &prev)),
            _ => ("sqrt", f("in", &prev)),
        };
        s.push_str(&format!(
            "  <{c} name=\"{me}\" type=\"float\">{b}</{c}>\n",
            c = body.0,
            b = body.1
        ));
        i += 1;
    }
    s.push_str(&format!(
        "  <output name=\"out\" type=\"float\" nodename=\"{}\" />\n</materialx>\n",
        name(n)
    ));
    s
}

fn scaling(a: &Args) {
    let sizes: &[usize] = if a.bench {
        &[1_000, 10_000, 100_000]
    } else {
        &[1_000]
    };
    println!("\n== scaling: synthetic graphs (ms; median of 3 runs below 100k, 1 run at 100k and under cargo test) ==");
    println!(
        "{:<6} {:>7} {:>8} {:>8} {:>8} {:>10} {:>10} {:>13} {:>10}",
        "graph",
        "nodes",
        "IR nodes",
        "load",
        "build",
        "compile",
        "per 1k",
        "compile none",
        "per 1k"
    );
    let stdlib = Library::stdlib();
    for &n in sizes {
        for kind in ["chain", "dag"] {
            let text = if kind == "chain" {
                chain_doc(n)
            } else {
                dag_doc(n, 0x5eed)
            };
            let runs = if !a.bench || n >= 100_000 { 1 } else { 3 };
            let (mut tl, mut tb, mut tc, mut tn) = (vec![], vec![], vec![], vec![]);
            let mut ir_nodes = 0;
            for _ in 0..runs {
                let (t, doc) = time(|| {
                    Arc::new(load_str(&text, "synth.mtlx", &LoadOptions::default()).unwrap())
                });
                tl.push(t);
                let lib = stdlib.for_document(&doc).unwrap();
                let (t, g) = time(|| build(&lib, &doc, &Request::Paths(vec!["out".into()])));
                tb.push(t);
                ir_nodes = g.nodes.len();
                let (t, cm) = time(|| CompiledMaterial::compile(&g, OptLevel::Speed).unwrap());
                tc.push(t);
                drop(cm);
                let (t, cm) = time(|| CompiledMaterial::compile(&g, OptLevel::None).unwrap());
                tn.push(t);
                drop(cm);
            }
            let (c, none) = (median(&mut tc), median(&mut tn));
            println!(
                "{kind:<6} {n:>7} {ir_nodes:>8} {:>8.1} {:>8.1} {c:>10.1} {:>10.2} {none:>13.1} {:>10.2}",
                median(&mut tl),
                median(&mut tb),
                c / n as f64 * 1e3,
                none / n as f64 * 1e3,
            );
        }
    }
}

// ------------------------------------------------------------------ throughput

struct Bench {
    name: &'static str,
    graph: Graph,
    doc_nodes: usize,
    unfolded_nodes: usize,
}

fn throughput_graphs() -> Vec<Bench> {
    let stdlib = Library::stdlib();
    GRAPHS
        .iter()
        .map(|(name, file)| {
            let path = Path::new(MANIFEST).join("benches/graphs").join(file);
            let (doc, lib) = loaded(&path, &stdlib).unwrap_or_else(|| panic!("{file}"));
            let graph = build(&lib, &doc, &Request::All);
            let unfolded = ir::build(
                &lib,
                &doc,
                &Request::All,
                &BuildOptions {
                    fold: false,
                    ..Default::default()
                },
            )
            .unwrap();
            Bench {
                name,
                graph,
                doc_nodes: mxjit::resolve::node_instances(&doc).len(),
                unfolded_nodes: unfolded.nodes.len(),
            }
        })
        .collect()
}

fn points() -> Vec<ShadingContext> {
    (0..SIDE * SIDE)
        .map(|i| ShadingContext::bake_pixel(i % SIDE, i / SIDE, SIDE, SIDE))
        .collect()
}

fn same(a: f32, b: f32) -> bool {
    (a.is_nan() && b.is_nan()) || a.to_bits() == b.to_bits()
}

/// The JIT agrees with the interpreter bit for bit at every point (the figures are
/// meaningless otherwise).
fn check_agreement(b: &Bench, cm: &CompiledMaterial, pts: &[ShadingContext]) {
    let mut it = Interp::<f32>::new(&b.graph).unwrap();
    let mut buf = vec![0f32; cm.lanes()];
    for (i, ctx) in pts.iter().enumerate() {
        cm.eval_into(ctx, &mut buf);
        for (slot, w) in cm.outputs().iter().zip(it.eval(ctx)) {
            let want: Vec<f32> = match w {
                V::F { .. } => w.lanes().to_vec(),
                V::I(i) => vec![f32::from_bits(i as u32)],
                V::B(b) => vec![b as u8 as f32],
                _ => continue,
            };
            let got = &buf[slot.offset..slot.offset + slot.lanes];
            assert!(
                got.len() == want.len() && got.iter().zip(&want).all(|(a, b)| same(*a, *b)),
                "{}: JIT and interpreter differ at point {i}: {got:?} vs {want:?}",
                b.name
            );
        }
    }
}

fn jit_pass(cm: &CompiledMaterial, pts: &[ShadingContext], buf: &mut [f32]) {
    for ctx in pts {
        cm.eval_into(ctx, buf);
        black_box(&buf[0]);
    }
}

fn interp_pass(it: &mut Interp<'_, f32>, pts: &[ShadingContext]) {
    for ctx in pts {
        black_box(it.eval(ctx));
    }
}

fn throughput_summary(a: &Args, benches: &[Bench], pts: &[ShadingContext]) {
    let passes = if a.bench { 15 } else { 1 };
    println!(
        "\n== throughput: single thread, {} points, ns per sample (median of {passes} passes) ==",
        pts.len()
    );
    println!(
        "{:<12} {:>9} {:>9} {:>9} {:>6} {:>10} {:>10} {:>8} {:>11}",
        "graph", "doc nodes", "IR nodes", "unfolded", "ops", "jit", "interp", "ratio", "compile ms"
    );
    for b in benches {
        let (tc, cm) = time(|| CompiledMaterial::compile(&b.graph, OptLevel::Speed).unwrap());
        let mut buf = vec![0f32; cm.lanes()];
        let mut it = Interp::<f32>::new(&b.graph).unwrap();
        let per = |t: f64| t * 1e6 / pts.len() as f64;
        let mut j: Vec<f64> = (0..passes)
            .map(|_| per(time(|| jit_pass(&cm, pts, &mut buf)).0))
            .collect();
        let mut i: Vec<f64> = (0..passes)
            .map(|_| per(time(|| interp_pass(&mut it, pts)).0))
            .collect();
        let (j, i) = (median(&mut j), median(&mut i));
        println!(
            "{:<12} {:>9} {:>9} {:>9} {:>6} {j:>10.1} {i:>10.1} {:>8.1} {tc:>11.2}",
            b.name,
            b.doc_nodes,
            b.graph.nodes.len(),
            b.unfolded_nodes,
            ops(&b.graph),
            i / j
        );
    }
}

fn criterion_benches(c: &mut Criterion, benches: &[Bench], pts: &[ShadingContext]) {
    let mut eval = c.benchmark_group("eval");
    eval.throughput(Throughput::Elements(pts.len() as u64));
    // Each pass takes milliseconds: flat sampling, so that 20 samples fit the time.
    eval.sampling_mode(SamplingMode::Flat);
    eval.warm_up_time(Duration::from_secs(1));
    eval.measurement_time(Duration::from_secs(4));
    eval.sample_size(20);
    for b in benches {
        let cm = CompiledMaterial::compile(&b.graph, OptLevel::Speed).unwrap();
        let mut buf = vec![0f32; cm.lanes()];
        eval.bench_function(BenchmarkId::new("jit", b.name), |bch| {
            bch.iter(|| jit_pass(&cm, pts, &mut buf))
        });
        let mut it = Interp::<f32>::new(&b.graph).unwrap();
        eval.bench_function(BenchmarkId::new("interp", b.name), |bch| {
            bch.iter(|| interp_pass(&mut it, pts))
        });
    }
    eval.finish();
    let mut comp = c.benchmark_group("compile");
    comp.sampling_mode(SamplingMode::Flat);
    comp.warm_up_time(Duration::from_secs(1));
    comp.measurement_time(Duration::from_secs(4));
    comp.sample_size(10);
    for b in benches {
        comp.bench_function(b.name, |bch| {
            bch.iter(|| CompiledMaterial::compile(&b.graph, OptLevel::Speed).unwrap())
        });
    }
    for n in [1_000usize, 10_000] {
        let doc = Arc::new(load_str(&chain_doc(n), "chain.mtlx", &LoadOptions::default()).unwrap());
        let lib = Library::stdlib().for_document(&doc).unwrap();
        let g = build(&lib, &doc, &Request::Paths(vec!["out".into()]));
        comp.throughput(Throughput::Elements(n as u64));
        comp.bench_with_input(BenchmarkId::new("chain", n), &g, |bch, g| {
            bch.iter(|| CompiledMaterial::compile(g, OptLevel::Speed).unwrap())
        });
    }
    comp.finish();
}

fn main() {
    let a = Args::parse();
    let benches = throughput_graphs();
    let pts = points();
    for b in &benches {
        let cm = CompiledMaterial::compile(&b.graph, OptLevel::Speed).unwrap();
        check_agreement(b, &cm, &pts);
    }
    let mut c = Criterion::default().configure_from_args();
    criterion_benches(&mut c, &benches, &pts);
    if a.runs("compile_latency") {
        compile_latency(&a);
    }
    if a.runs("scaling") {
        scaling(&a);
    }
    if a.runs("throughput") {
        throughput_summary(&a, &benches, &pts);
    }
    c.final_summary();
}
