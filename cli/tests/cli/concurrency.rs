//! Compiling and evaluating from several threads at once (issue 10, part 4): 2 threads x
//! 1,000 compile / evaluate / drop cycles over the example materials' shader inputs (the
//! path tracer's view, `BuildOptions::shader_inputs`), every result bit for bit the
//! single-threaded one, and one texture store shared by every compile.

use std::path::PathBuf;
use std::sync::Arc;

use mxjit::codegen::{CompiledMaterial, OptLevel};
use mxjit::front::{load_file, LoadOptions};
use mxjit::ir::{build, BuildOptions, Graph, Request};
use mxjit::library::Library;
use mxjit::texture::{StoreOptions, TextureStore};
use mxjit_runtime::ShadingContext;

const CYCLES_PER_THREAD: usize = 1000;

fn graphs() -> Vec<(String, Graph)> {
    let root = PathBuf::from(crate::ROOT);
    let doc_path = root.join("examples/scenes/materials.mtlx");
    let doc = Arc::new(load_file(&doc_path, &LoadOptions::default()).unwrap());
    let lib = Library::stdlib().for_document(&doc).unwrap();
    let opts = BuildOptions {
        shader_inputs: true,
        ..Default::default()
    };
    mxjit::resolve::renderables(&doc)
        .into_iter()
        .map(|r| {
            let g = build(&lib, &doc, &Request::Paths(vec![r.path.clone()]), &opts).unwrap();
            (r.path, g)
        })
        .collect()
}

fn points() -> Vec<ShadingContext> {
    (0..8)
        .map(|k| {
            let (u, v) = ((k as f32 + 0.5) / 8.0, (k as f32 * 3.0 + 0.25) / 8.0 % 1.0);
            ShadingContext::bake(u, v)
        })
        .collect()
}

/// Every output word of `g` at every point, as bits.
fn run(g: &Graph, store: &Arc<TextureStore>, pts: &[ShadingContext]) -> Vec<u32> {
    let bound = mxjit::texture::bind(g, store).unwrap();
    let cm = CompiledMaterial::compile_bound(g, OptLevel::Speed, &bound).unwrap();
    let mut out = vec![0f32; cm.lanes() * pts.len()];
    cm.eval_batch(pts, &mut out);
    out.into_iter().map(f32::to_bits).collect()
}

#[test]
fn two_threads_compile_evaluate_and_drop_a_thousand_materials_each() {
    let graphs = Arc::new(graphs());
    assert!(graphs.len() >= 12, "{} materials", graphs.len());
    let root = PathBuf::from(crate::ROOT);
    let store = TextureStore::new(StoreOptions {
        search_paths: vec![root.join("examples/materials")],
        ..Default::default()
    });
    let pts = Arc::new(points());
    // The single-threaded results.
    let want: Arc<Vec<Vec<u32>>> =
        Arc::new(graphs.iter().map(|(_, g)| run(g, &store, &pts)).collect());
    let handles: Vec<_> = (0..2)
        .map(|t| {
            let (graphs, want, pts, store) =
                (graphs.clone(), want.clone(), pts.clone(), store.clone());
            std::thread::spawn(move || {
                let mut wrong = vec![];
                for i in 0..CYCLES_PER_THREAD {
                    // The threads walk the materials in different orders.
                    let k = (i * (2 * t + 1) + t) % graphs.len();
                    if run(&graphs[k].1, &store, &pts) != want[k] {
                        wrong.push(format!("thread {t} cycle {i}: {}", graphs[k].0));
                    }
                }
                wrong
            })
        })
        .collect();
    let wrong: Vec<String> = handles
        .into_iter()
        .flat_map(|h| h.join().unwrap())
        .collect();
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
    // One store for every compile: each texture file decoded once.
    let st = store.stats();
    assert!(st.decoded <= st.bound && st.failed == 0, "{st:?}");
}

#[test]
fn bakes_are_bit_identical_with_one_and_two_threads() {
    use mxjit_cli::bake::{bake, BakeOptions};
    let root = PathBuf::from(crate::ROOT);
    let mut baked = 0;
    for e in std::fs::read_dir(root.join("examples/materials")).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_none_or(|x| x != "mtlx") {
            continue;
        }
        let doc = Arc::new(load_file(&p, &LoadOptions::default()).unwrap());
        let lib = Library::stdlib().for_document(&doc).unwrap();
        let paths: Vec<String> = mxjit::resolve::renderables(&doc)
            .into_iter()
            .map(|r| r.path)
            .collect();
        let store = TextureStore::new(StoreOptions::default());
        let run = |threads| {
            let opts = BakeOptions {
                width: 32,
                height: 32,
                threads,
                ..Default::default()
            };
            bake(&doc, &lib, &paths, &opts, &store, &|_| {}).outputs
        };
        let (one, two) = (run(1), run(2));
        for (a, b) in one.iter().zip(&two) {
            assert!(a.ok() && b.ok(), "{}: {} / {}", a.name, a.status, b.status);
            let same = a.pixels.len() == b.pixels.len()
                && a.pixels
                    .iter()
                    .zip(&b.pixels)
                    .all(|(x, y)| x.to_bits() == y.to_bits());
            assert!(same, "{}: 1 and 2 threads differ", a.name);
            baked += 1;
        }
    }
    assert!(baked >= 8, "{baked} outputs baked");
}
