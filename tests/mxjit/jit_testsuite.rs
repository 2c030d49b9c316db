//! The JIT against the f32 interpreter on every output of every document of the MaterialX
//! test suite (../shared/testsuite/stdlib), bit for bit (NaN equals NaN) at every pixel of a
//! 32 x 32 bake (`ShadingContext::bake_pixel`). Skipped with a message when ../shared is
//! absent.
//!
//! Documents are loaded as tests/mxjit/reference.rs and tests/mxjit/conformance.rs do (default load
//! options; a document is resolved against the stdlib alone, or with ../shared/reference/pbr
//! as `--library` when it needs it, as a user would). Each renderable output
//! (`resolve::outputs`) is built on its own (`Request::Paths`), folded as a user would
//! and unfolded, and each document's `Request::All` graph is built too (several outputs in
//! one compiled function), folded and unfolded. Every output of each graph is compared,
//! including the inputs of opaque shaders handed to the host.
//!
//! Word layout compared (`OutputSlot` docs): float-based types their lanes, integers their
//! i32 bits, booleans 1.0/0.0, surface shaders and materials color then transparency; a
//! shader-typed output with no value (`V::Null`: an opaque or unconnected shader) must be six
//! zero words (the zero closure: black, opaque).
//!
//! Skipped, counted by reason (not failed): struct documents (mxjit rejects struct types as
//! the reference's generators do), graphs with a texture or convolution node (the interpreter
//! does not implement them yet, so there is nothing to compare with), and outputs with no
//! lanes (strings). Anything else that does not build, does not compile, or differs is a
//! failure.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use mxjit::codegen::{CompiledMaterial, OptLevel};
use mxjit::document::Document;
use mxjit::front::{load_file, LoadOptions};
use mxjit::interp::{Interp, V};
use mxjit::ir::{self, BuildOptions, Expr, Graph, Request};
use mxjit::library::Library;
use mxjit::ops::Op;
use mxjit_runtime::ShadingContext;

const N: usize = 32;

/// Ops the interpreter leaves to a later issue.
const TEXTURE_AND_CONVOLUTION: &[Op] = Op::TEXTURE_AND_CONVOLUTION;

fn shared() -> Option<PathBuf> {
    let p = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../shared"));
    if p.join("testsuite/stdlib").is_dir() && p.join("reference/pbr").is_dir() {
        Some(p)
    } else {
        eprintln!(
            "skipped: ../shared not present (jit_testsuite needs ../shared/testsuite/stdlib and ../shared/reference/pbr)"
        );
        None
    }
}

fn documents(dir: &Path) -> Vec<PathBuf> {
    mxjit::front::mtlx_files(dir).unwrap()
}

fn same(a: f32, b: f32) -> bool {
    (a.is_nan() && b.is_nan()) || a.to_bits() == b.to_bits()
}

/// The words the JIT must write for an interpreter value in a slot of `lanes` words; `None`
/// for a value that has no words (a string).
fn expected_words(v: &V<'_, f32>, lanes: usize, shader_typed: bool) -> Option<Vec<f32>> {
    match v {
        V::Null if shader_typed => Some(vec![0.0; lanes]),
        _ => v.output_words(),
    }
}

#[derive(Default)]
struct Tally {
    /// The texture store every graph reads through (each file decoded once).
    store: Option<std::sync::Arc<mxjit::texture::TextureStore>>,
    /// Graphs with texture or convolution nodes among those compared.
    textured: usize,
    /// Graphs compiled and compared.
    graphs: usize,
    /// Output comparisons done (one per output of each compiled graph, the inputs handed to
    /// the host from opaque shaders included).
    compared: usize,
    /// Output-pixel comparisons.
    pixels: usize,
    /// Words compared.
    words: usize,
    /// Skipped graphs by reason, with their output count.
    skipped: BTreeMap<String, (usize, usize)>,
    /// Failures (build, compile, mismatch).
    failures: Vec<String>,
    /// Outputs with at least one mismatching pixel.
    mismatching_outputs: usize,
    /// Outputs not compared because their type has no words (strings), by type.
    wordless: BTreeMap<String, usize>,
}

impl Tally {
    fn skip(&mut self, why: impl Into<String>, outputs: usize) {
        let e = self.skipped.entry(why.into()).or_default();
        e.0 += 1;
        e.1 += outputs;
    }
}

/// Compiles `g` and compares every output with the interpreter over the bake.
fn compare(g: &Graph, label: &str, t: &mut Tally) {
    if g.nodes
        .iter()
        .any(|n| matches!(&n.expr, Expr::Op { op, .. } if TEXTURE_AND_CONVOLUTION.contains(op)))
    {
        t.textured += 1;
    }
    let store = t.store.clone().expect("a store");
    let mut it = match Interp::<f32>::with_store(g, &store) {
        Ok(i) => i,
        Err(e) => {
            t.failures.push(format!("{label}: interpreter: {e}"));
            return;
        }
    };
    let bound = match mxjit::texture::bind(g, &store) {
        Ok(b) => b,
        Err(e) => {
            t.failures.push(format!("{label}: bind: {e}"));
            return;
        }
    };
    let cm = match CompiledMaterial::compile_bound(g, OptLevel::Speed, &bound) {
        Ok(c) => c,
        Err(e) => {
            t.failures.push(format!("{label}: codegen: {e}"));
            return;
        }
    };
    if cm.outputs().len() != g.outputs.len() {
        t.failures.push(format!(
            "{label}: {} output slots for {} outputs",
            cm.outputs().len(),
            g.outputs.len()
        ));
        return;
    }
    t.graphs += 1;
    let mut buf = vec![0f32; cm.lanes()];
    // Per output: mismatching pixels and the first one; None once it has no words.
    let mut bad: Vec<(usize, Option<String>)> = vec![(0, None); g.outputs.len()];
    let mut wordless = vec![false; g.outputs.len()];
    for row in 0..N {
        for col in 0..N {
            let ctx = ShadingContext::bake_pixel(col, row, N, N);
            // Poison the buffer so a word the code does not write cannot pass by accident.
            buf.fill(f32::from_bits(0x7fc0_dead));
            cm.eval_into(&ctx, &mut buf);
            let want = it.eval(&ctx);
            for (k, (slot, w)) in cm.outputs().iter().zip(&want).enumerate() {
                let got = &buf[slot.offset..slot.offset + slot.lanes];
                let Some(w) = expected_words(w, slot.lanes, slot.ty.is_shader()) else {
                    if slot.lanes == 0 {
                        wordless[k] = true;
                    } else {
                        bad[k].0 += 1;
                        if bad[k].1.is_none() {
                            bad[k].1 = Some(format!(
                                "at ({col}, {row}): jit {got:?}, interp {w:?} (no words)"
                            ));
                        }
                    }
                    continue;
                };
                t.words += w.len();
                let ok = got.len() == w.len() && got.iter().zip(&w).all(|(a, b)| same(*a, *b));
                if !ok {
                    bad[k].0 += 1;
                    if bad[k].1.is_none() {
                        bad[k].1 = Some(format!(
                            "at ({col}, {row}): jit {got:?} (bits {:08x?}), interp {w:?} (bits {:08x?})",
                            got.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
                            w.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
                        ));
                    }
                }
            }
        }
    }
    // The batch function: every pixel of the bake in one eval_batch gives eval_into's bits.
    let ctxs: Vec<ShadingContext> = (0..N * N)
        .map(|i| ShadingContext::bake_pixel(i % N, i / N, N, N))
        .collect();
    let lanes = cm.lanes();
    let mut all = vec![f32::from_bits(0x7fc0_dead); ctxs.len() * lanes];
    cm.eval_batch(&ctxs, &mut all);
    for (i, c) in ctxs.iter().enumerate() {
        cm.eval_into(c, &mut buf);
        let got = &all[i * lanes..(i + 1) * lanes];
        if !got.iter().zip(&buf).all(|(a, b)| same(*a, *b)) {
            t.failures.push(format!(
                "{label}: batch at pixel {i}: batch {got:?}, scalar {buf:?}"
            ));
            break;
        }
    }
    for (k, o) in g.outputs.iter().enumerate() {
        if wordless[k] && bad[k].0 == 0 {
            *t.wordless.entry(o.ty.to_string()).or_default() += 1;
            continue;
        }
        t.compared += 1;
        t.pixels += N * N;
        if let (n, Some(first)) = &bad[k] {
            t.mismatching_outputs += 1;
            t.failures.push(format!(
                "{label}: output {} ({}): {n} of {} pixels differ; first {first}",
                o.name,
                o.ty,
                N * N
            ));
        }
    }
}

/// Which library a document checks with (stdlib alone, or with the pbr interfaces), or why
/// it is skipped (`Err(Ok(reason))`) or fails (`Err(Err(message))`).
fn choose_library<'l>(
    f: &Path,
    stdlib: &'l Library,
    pbr: &'l Library,
    opts: &LoadOptions,
) -> Result<(&'l Library, bool), Result<String, String>> {
    if mxjit::check(f, stdlib, opts).is_ok() {
        return Ok((stdlib, false));
    }
    match mxjit::check(f, pbr, opts) {
        Ok(_) => Ok((pbr, true)),
        Err(e) if e.to_string().contains("struct type") => {
            Err(Ok("struct document (struct types are not supported)".into()))
        }
        Err(e) => Err(Err(format!("does not check: {e}"))),
    }
}

#[test]
fn every_testsuite_output_jit_matches_the_interpreter() {
    let Some(shared) = shared() else { return };
    let t0 = std::time::Instant::now();
    let opts = LoadOptions::default();
    let stdlib = Library::stdlib();
    let mut pbr = Library::stdlib();
    pbr.add_folder(&shared.join("reference/pbr"), &opts)
        .expect("reference/pbr library");
    let suite = shared.join("testsuite/stdlib");
    let files = documents(&suite);
    assert!(!files.is_empty(), "no documents under {}", suite.display());

    // Image paths in the testsuite resolve against testsuite/; one store for every graph.
    let store = mxjit::texture::TextureStore::new(mxjit::texture::StoreOptions {
        search_paths: vec![shared.join("testsuite")],
        ..Default::default()
    });
    let mut per_output = Tally {
        store: Some(store.clone()),
        ..Default::default()
    };
    let mut whole = Tally {
        store: Some(store.clone()),
        ..Default::default()
    };
    let (mut docs_compared, mut docs_pbr, mut docs_skipped) = (0, 0, 0);
    let mut renderable_total = 0;
    for f in &files {
        let rel = f
            .strip_prefix(&suite)
            .unwrap()
            .to_string_lossy()
            .replace('\\', "/");
        let (base, needs_pbr) = match choose_library(f, &stdlib, &pbr, &opts) {
            Ok(l) => l,
            Err(Ok(why)) => {
                docs_skipped += 1;
                per_output.skip(why, 0);
                continue;
            }
            Err(Err(msg)) => {
                per_output.failures.push(format!("{rel}: {msg}"));
                continue;
            }
        };
        docs_compared += 1;
        docs_pbr += needs_pbr as usize;
        let doc: Arc<Document> = Arc::new(load_file(f, &opts).unwrap());
        let lib = base.for_document(&doc).unwrap();
        let paths: Vec<String> = mxjit::resolve::outputs(&doc)
            .into_iter()
            .map(|r| r.path)
            .collect();
        renderable_total += paths.len();
        for fold in [true, false] {
            let bo = BuildOptions {
                fold,
                ..Default::default()
            };
            let tag = if fold { "folded" } else { "unfolded" };
            for p in &paths {
                let label = format!("{rel}: {p} ({tag})");
                match ir::build(&lib, &doc, &Request::Paths(vec![p.clone()]), &bo) {
                    Ok(g) => compare(&g, &label, &mut per_output),
                    Err(e) => per_output.failures.push(format!("{label}: build: {e}")),
                }
            }
            let label = format!("{rel}: all outputs ({tag})");
            match ir::build(&lib, &doc, &Request::All, &bo) {
                Ok(g) => compare(&g, &label, &mut whole),
                Err(e) => whole.failures.push(format!("{label}: build: {e}")),
            }
        }
    }

    let print_tally = |name: &str, t: &Tally| {
        println!(
            "{name}: {} graphs compiled ({} with texture or convolution nodes), {} outputs compared bit for bit ({} output-pixels, {} words), {} mismatching, {} failures",
            t.graphs,
            t.textured,
            t.compared,
            t.pixels,
            t.words,
            t.mismatching_outputs,
            t.failures.len()
        );
        for (ty, n) in &t.wordless {
            println!("  not compared: {n} {ty} outputs (no words)");
        }
        for (why, (graphs, outputs)) in &t.skipped {
            println!("  skipped {graphs} graphs ({outputs} outputs): {why}");
        }
    };
    println!(
        "jit_testsuite: {} documents ({docs_compared} compared, {docs_pbr} of them with --library reference/pbr, {docs_skipped} skipped), {renderable_total} renderable outputs, each built folded and unfolded, {N} x {N} bake, {:.1} s",
        files.len(),
        t0.elapsed().as_secs_f64()
    );
    print_tally("one graph per output", &per_output);
    println!("texture store: {:?}", store.stats());
    print_tally("one graph per document (Request::All)", &whole);
    let failures: Vec<&String> = per_output.failures.iter().chain(&whole.failures).collect();
    for f in failures.iter().take(40) {
        println!("FAIL {f}");
    }
    assert!(
        failures.is_empty(),
        "{} failures (first: {})",
        failures.len(),
        failures[0]
    );
    assert!(
        per_output.compared > 0 && whole.compared > 0,
        "nothing was compared"
    );
}
