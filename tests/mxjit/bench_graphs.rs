//! The benchmark set (benches/graphs/*.mtlx, issue 7): every document in the folder, listed
//! at run time, is loaded, built into one IR of all its outputs (`Request::All`: the
//! renderable material or outputs and every nodegraph output beside them), bound to a
//! texture store that searches examples/materials/textures (texture.mtlx names its files
//! bare), and compiled with `OptLevel::Speed` and `OptLevel::Fast`. Over a 32 x 32 grid of
//! `ShadingContext::bake_pixel_quad` points:
//!
//! - the Speed JIT equals `Interp::<f32>` bit for bit (NaN equals NaN) in every word of
//!   every output;
//! - every output word is finite, and every output varies over the grid (a graph that
//!   folded to a constant, or that reads nothing of the shading point, benchmarks nothing);
//! - the Fast JIT is finite everywhere and near Speed: within `FAST_TOL` (relative to
//!   max(1, |Speed|)) at `FAST_MIN_AGREEING` of the points at least (its approximations
//!   of sin, cos, pow ... may move a hard pattern edge by a pixel, nothing more).
//!
//! Size facts, asserted and printed (`cargo test --test mxjit bench_graphs:: -- --nocapture`):
//! arithmetic.mtlx keeps at least 100 math-group operations in its IR; material300.mtlx's
//! nodegraph has at least 300 nodes and its IR at least 250 operations after folding;
//! texture.mtlx binds at least 8 texture nodes and decodes its 3 files, each once. The
//! documents the set is made of must all be there.

use crate::common::same_bits;

use std::path::{Path, PathBuf};
use std::sync::Arc;

use mxjit::codegen::{CompiledMaterial, OptLevel};
use mxjit::document::Document;
use mxjit::front::{load_file, LoadOptions};
use mxjit::interp::{Interp, V};
use mxjit::ir::{self, Expr, Graph, Request};
use mxjit::library::Library;
use mxjit::texture::{StoreOptions, TextureStore};
use mxjit_runtime::ShadingContext;

/// Side of the evaluation grid.
const N: usize = 32;

/// The Fast JIT's words must be within this of Speed's, relative to max(1, |Speed|)...
const FAST_TOL: f64 = 1e-3;

/// ...at this fraction of the grid points at least.
const FAST_MIN_AGREEING: f64 = 0.97;

/// The documents of the set, which must all exist (others in the folder are checked too).
const EXPECTED: &[&str] = &[
    "arithmetic",
    "compositing",
    "conditional",
    "material300",
    "math",
    "noise",
    "pattern",
    "texture",
];

fn manifest() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The folder texture.mtlx's bare file names resolve in.
fn texture_dir() -> PathBuf {
    manifest().join("examples/materials/textures")
}

/// Every document of benches/graphs, sorted by name.
fn documents() -> Vec<PathBuf> {
    let mut files = mxjit::front::mtlx_files(&manifest().join("benches/graphs")).unwrap();
    files.sort();
    files
}

fn stem(p: &Path) -> String {
    p.file_stem().unwrap().to_string_lossy().into_owned()
}

fn store() -> Arc<TextureStore> {
    TextureStore::new(StoreOptions {
        search_paths: vec![texture_dir()],
        ..Default::default()
    })
}

/// A loaded document, its library and its folded `Request::All` graph.
struct Loaded {
    doc: Arc<Document>,
    lib: Library,
    graph: Graph,
}

fn load(path: &Path) -> Loaded {
    let doc = Arc::new(
        load_file(path, &LoadOptions::default()).unwrap_or_else(|e| panic!("{path:?}: {e}")),
    );
    let lib = Library::stdlib()
        .for_document(&doc)
        .unwrap_or_else(|e| panic!("{path:?}: {e}"));
    let graph = ir::build(&lib, &doc, &Request::All, &Default::default())
        .unwrap_or_else(|e| panic!("{path:?}: {e}"));
    Loaded { doc, lib, graph }
}

fn load_named(name: &str) -> Loaded {
    load(
        &manifest()
            .join("benches/graphs")
            .join(format!("{name}.mtlx")),
    )
}

/// IR nodes that are operations (not constants, parameters or shading-context reads).
fn ops(g: &Graph) -> usize {
    g.nodes
        .iter()
        .filter(|n| matches!(n.expr, Expr::Op { .. } | Expr::Opaque { .. }))
        .count()
}

/// IR operations whose nodedef is in `group` (its `nodegroup`).
fn ops_in_group(l: &Loaded, group: &str) -> usize {
    l.graph
        .nodes
        .iter()
        .filter(|n| match &n.expr {
            Expr::Op { nodedef, .. } => l
                .lib
                .by_name(nodedef)
                .is_some_and(|d| l.lib.get(d).nodegroup == group),
            _ => false,
        })
        .count()
}

/// Node instances directly inside the top-level nodegraph `name`.
fn nodegraph_nodes(doc: &Document, name: &str) -> usize {
    let ng = doc
        .children_of(Document::ROOT, "nodegraph")
        .find(|&g| doc.get(g).name == name)
        .unwrap_or_else(|| panic!("no nodegraph {name}"));
    doc.children(ng)
        .filter(|&c| mxjit::resolve::is_node_category(&doc.get(c).category))
        .count()
}

/// The grid, in row-major order.
fn grid() -> Vec<ShadingContext> {
    (0..N * N)
        .map(|i| ShadingContext::bake_pixel_quad(i % N, i / N, N, N))
        .collect()
}

/// The words of one evaluation of `cm` (poisoned first, so unwritten words show).
fn jit_words(cm: &CompiledMaterial, ctx: &ShadingContext, buf: &mut [f32]) {
    buf.fill(f32::from_bits(0x7fc0_dead));
    cm.eval_into(ctx, buf);
}

/// Checks one document; returns its failures.
fn check(path: &Path) -> Vec<String> {
    let name = stem(path);
    let mut fails = vec![];
    let l = load(path);
    let g = &l.graph;
    let store = store();
    let bound = mxjit::texture::bind(g, &store).unwrap_or_else(|e| panic!("{name}: bind: {e}"));
    let mut it =
        Interp::<f32>::with_store(g, &store).unwrap_or_else(|e| panic!("{name}: interp: {e}"));
    let speed = CompiledMaterial::compile_bound(g, OptLevel::Speed, &bound)
        .unwrap_or_else(|e| panic!("{name}: compile (Speed): {e}"));
    let fast = CompiledMaterial::compile_bound(g, OptLevel::Fast, &bound)
        .unwrap_or_else(|e| panic!("{name}: compile (Fast): {e}"));
    assert_eq!(
        speed.outputs().len(),
        g.outputs.len(),
        "{name}: output slots"
    );
    assert_eq!(fast.outputs(), speed.outputs(), "{name}: Fast output slots");
    assert!(!g.outputs.is_empty(), "{name}: no outputs");

    let pts = grid();
    let (mut sbuf, mut fbuf) = (vec![0f32; speed.lanes()], vec![0f32; fast.lanes()]);
    // Per output: the words at the first point, whether any point differed from them,
    // mismatches against the interpreter, non-finite words, points where Fast is far.
    let k = g.outputs.len();
    let mut first: Vec<Option<Vec<f32>>> = vec![None; k];
    let mut varies = vec![false; k];
    let mut mismatch = vec![0usize; k];
    let (mut nonfinite, mut fast_nonfinite) = (vec![0usize; k], vec![0usize; k]);
    let mut fast_far = vec![0usize; k];
    let mut fast_max = vec![0f64; k];
    for (i, ctx) in pts.iter().enumerate() {
        let (col, row) = (i % N, i / N);
        jit_words(&speed, ctx, &mut sbuf);
        jit_words(&fast, ctx, &mut fbuf);
        let want = it.eval(ctx);
        for (o, (slot, w)) in speed.outputs().iter().zip(&want).enumerate() {
            let got = &sbuf[slot.offset..slot.offset + slot.lanes];
            let fgot = &fbuf[slot.offset..slot.offset + slot.lanes];
            let label = format!("{name}: {} ({}) at ({col}, {row})", slot.name, slot.ty);
            let w = match w {
                V::Null if slot.ty.is_shader() => vec![0.0; slot.lanes],
                _ => w.output_words().unwrap_or_default(),
            };
            let same = !got.is_empty()
                && w.len() == got.len()
                && got.iter().zip(&w).all(|(a, b)| same_bits(*a, *b));
            if !same {
                if mismatch[o] == 0 {
                    fails.push(format!("{label}: jit {got:?}, interp {w:?}"));
                }
                mismatch[o] += 1;
            }
            if !got.iter().all(|x| x.is_finite()) {
                if nonfinite[o] == 0 {
                    fails.push(format!("{label}: not finite: {got:?}"));
                }
                nonfinite[o] += 1;
            }
            if !fgot.iter().all(|x| x.is_finite()) {
                if fast_nonfinite[o] == 0 {
                    fails.push(format!("{label}: Fast not finite: {fgot:?}"));
                }
                fast_nonfinite[o] += 1;
            }
            let far = got
                .iter()
                .zip(fgot)
                .map(|(s, f)| (*s as f64 - *f as f64).abs() / (*s as f64).abs().max(1.0))
                .fold(0.0, f64::max);
            fast_max[o] = fast_max[o].max(far);
            if far > FAST_TOL {
                fast_far[o] += 1;
            }
            match &first[o] {
                None => first[o] = Some(got.to_vec()),
                Some(f) => varies[o] |= !f.iter().zip(got).all(|(a, b)| same_bits(*a, *b)),
            }
        }
    }
    for (o, out) in g.outputs.iter().enumerate() {
        if mismatch[o] > 0 {
            fails.push(format!(
                "{name}: {}: {} of {} points differ from the interpreter",
                out.name,
                mismatch[o],
                N * N
            ));
        }
        for (n, what) in [(nonfinite[o], "Speed"), (fast_nonfinite[o], "Fast")] {
            if n > 0 {
                fails.push(format!(
                    "{name}: {}: {what} is not finite at {n} of {} points",
                    out.name,
                    N * N
                ));
            }
        }
        if !varies[o] {
            fails.push(format!("{name}: {} is constant over the grid", out.name));
        }
        let agreeing = 1.0 - fast_far[o] as f64 / (N * N) as f64;
        if agreeing < FAST_MIN_AGREEING {
            fails.push(format!(
                "{name}: {}: Fast is within {FAST_TOL} of Speed at only {:.1} % of the points",
                out.name,
                100.0 * agreeing
            ));
        }
        println!(
            "  {name}: {} ({}): Fast vs Speed max {:.2e}, {} of {} points over {FAST_TOL}",
            out.name,
            out.ty,
            fast_max[o],
            fast_far[o],
            N * N
        );
    }
    println!(
        "{name}: {} document nodes, IR {} nodes ({} operations, {} math), {} outputs, {} texture nodes bound",
        mxjit::resolve::node_instances(&l.doc).len(),
        g.nodes.len(),
        ops(g),
        ops_in_group(&l, "math"),
        g.outputs.len(),
        bound.len()
    );
    fails
}

#[test]
fn every_bench_graph_jit_equals_interp_finite_and_varying() {
    let files = documents();
    let names: Vec<String> = files.iter().map(|p| stem(p)).collect();
    for want in EXPECTED {
        assert!(
            names.iter().any(|n| n == want),
            "benches/graphs/{want}.mtlx is missing (found {names:?})"
        );
    }
    let mut fails = vec![];
    for f in &files {
        fails.extend(check(f));
    }
    println!("{} documents checked at {N} x {N} points", files.len());
    assert!(
        fails.is_empty(),
        "{} failures:\n{}",
        fails.len(),
        fails.join("\n")
    );
}

#[test]
fn arithmetic_keeps_100_math_operations() {
    let l = load_named("arithmetic");
    let math = ops_in_group(&l, "math");
    println!(
        "arithmetic: {math} math-group operations of {} in the IR",
        ops(&l.graph)
    );
    assert!(math >= 100, "arithmetic: {math} math operations in the IR");
}

#[test]
fn material300_has_300_nodes_and_keeps_250_operations() {
    let l = load_named("material300");
    let doc_nodes = nodegraph_nodes(&l.doc, "NG_material300");
    let unfolded = ir::build(
        &l.lib,
        &l.doc,
        &Request::All,
        &ir::BuildOptions {
            fold: false,
            ..Default::default()
        },
    )
    .unwrap();
    println!(
        "material300: {doc_nodes} nodes in NG_material300; IR {} nodes, {} operations (unfolded {} nodes, {} operations); outputs {:?}",
        l.graph.nodes.len(),
        ops(&l.graph),
        unfolded.nodes.len(),
        ops(&unfolded),
        l.graph.outputs.iter().map(|o| o.name.as_str()).collect::<Vec<_>>()
    );
    assert!(doc_nodes >= 300, "material300: {doc_nodes} nodegraph nodes");
    assert!(
        ops(&l.graph) >= 250,
        "material300: {} IR operations after folding",
        ops(&l.graph)
    );
    // The material is what renders; the nodegraph outputs it exposes are built too.
    let renderables: Vec<String> = mxjit::resolve::renderables(&l.doc)
        .into_iter()
        .map(|r| r.path)
        .collect();
    assert_eq!(renderables, ["M_material300"]);
    for out in ["base_color", "roughness", "normal"] {
        let path = format!("NG_material300/{out}");
        assert!(
            l.graph.outputs.iter().any(|o| o.name == path),
            "material300: {path} is not among the IR's outputs"
        );
    }
}

#[test]
fn texture_binds_8_nodes_and_decodes_its_3_files() {
    let l = load_named("texture");
    let store = store();
    let bound = mxjit::texture::bind(&l.graph, &store).unwrap();
    assert!(
        bound.len() >= 8,
        "texture: {} texture nodes bound",
        bound.len()
    );
    let before = store.stats();
    assert_eq!(
        before.decoded, 0,
        "texture: a file decoded before any lookup"
    );
    let cm = CompiledMaterial::compile_bound(&l.graph, OptLevel::Speed, &bound).unwrap();
    let mut buf = vec![0f32; cm.lanes()];
    for ctx in grid() {
        jit_words(&cm, &ctx, &mut buf);
    }
    let s = store.stats();
    println!(
        "texture: {} texture nodes bound, store {s:?}, warnings {:?}",
        bound.len(),
        store.warnings()
    );
    assert_eq!(s.bound, 3, "texture: distinct files bound");
    assert_eq!(s.opened, 3, "texture: files opened");
    assert_eq!(s.decoded, 3, "texture: files decoded");
    assert_eq!(s.failed, 0, "texture: files failed");
    assert!(store.warnings().is_empty(), "{:?}", store.warnings());
}
