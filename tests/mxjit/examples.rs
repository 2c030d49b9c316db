//! The example materials (`examples/materials/*.mtlx`): every document loads, passes
//! `mxjit check`, follows the layout a host relies on, and evaluates to sensible values.
//!
//! For each document NAME.mtlx:
//! - it starts (after the XML declaration) with a comment saying what it shows;
//! - its only renderable element is the material `M_NAME` (a `surfacematerial` whose
//!   surface shader is a `surface_unlit`), and its nodegraph `NG_NAME` has a color3 output
//!   `base_color` (optional outputs: `roughness` and `metalness` float, `normal` vector3);
//! - every output a host may evaluate (`resolve::outputs`: the material and each nodegraph
//!   output) is built into one graph, textures bound through a store whose search path is
//!   examples/materials, compiled with the JIT and evaluated with the f32 interpreter on a
//!   16 x 16 grid of bake pixels (`ShadingContext::bake_pixel`): the JIT equals the
//!   interpreter bit for bit, every word is finite, no output is the same at every pixel (a
//!   material that bakes to a flat colour is a bug), and no texture file failed to load;
//! - values are in range: `base_color` in [0, 1], `roughness` and `metalness` in [0, 1],
//!   `normal` of unit length (within 1e-3) facing the surface side (z > 0 in the bake).
//!
//! The textures the materials read (examples/materials/textures, written by
//! `cargo run --example make_textures`) are checked to be small: at most 256 x 256 pixels
//! and 64 KiB each.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use mxjit::codegen::{CompiledMaterial, OptLevel};
use mxjit::front::{load_file, LoadOptions};
use mxjit::interp::Interp;
use mxjit::ir::{self, BuildOptions, Request};
use mxjit::library::Library;
use mxjit::texture::{StoreOptions, TextureStore};
use mxjit::types::Type;
use mxjit_runtime::ShadingContext;

/// Bake grid side.
const N: usize = 16;

fn dir() -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/examples/materials"))
}

fn documents() -> Vec<PathBuf> {
    let docs: Vec<PathBuf> = std::fs::read_dir(dir())
        .expect("examples/materials")
        .map(|e| e.expect("a directory entry").path())
        .filter(|p| p.extension().is_some_and(|x| x == "mtlx"))
        .collect();
    let mut docs = docs;
    docs.sort();
    docs
}

fn stem(p: &Path) -> String {
    p.file_stem().unwrap().to_string_lossy().into_owned()
}

#[test]
fn there_are_at_least_eight_materials() {
    let names: Vec<String> = documents().iter().map(|p| stem(p)).collect();
    assert!(names.len() >= 8, "{names:?}");
}

#[test]
fn each_document_starts_with_a_comment() {
    for p in documents() {
        let text = std::fs::read_to_string(&p).unwrap();
        let rest = text.trim_start();
        let rest = match rest.strip_prefix("<?xml") {
            Some(r) => r.split_once("?>").map_or("", |(_, r)| r).trim_start(),
            None => rest,
        };
        let comment = rest
            .strip_prefix("<!--")
            .and_then(|r| r.split_once("-->"))
            .map(|(c, _)| c.trim());
        assert!(
            comment.is_some_and(|c| c.len() >= 40 && c.contains("Shows:")),
            "{}: must start with a comment saying what it shows (with a \"Shows:\" list)",
            p.display()
        );
    }
}

#[test]
fn mxjit_check_accepts_every_material() {
    let lib = Library::stdlib();
    for d in documents() {
        let opts = LoadOptions {
            use_env_search_path: false,
            ..Default::default()
        };
        let s = mxjit::check(&d, &lib, &opts).unwrap_or_else(|e| panic!("{e}"));
        assert!(s.ir_nodes > 0, "{}", d.display());
        assert!(s.warnings.is_empty(), "{}: {:?}", d.display(), s.warnings);
    }
}

#[test]
fn textures_are_small() {
    let tex = dir().join("textures");
    let mut n = 0;
    for e in std::fs::read_dir(&tex).expect("examples/materials/textures") {
        let p = e.unwrap().path();
        let bytes = std::fs::metadata(&p).unwrap().len();
        assert!(bytes <= 64 * 1024, "{}: {bytes} bytes", p.display());
        let img = image::open(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
        assert!(
            img.width() <= 256 && img.height() <= 256,
            "{}: {} x {}",
            p.display(),
            img.width(),
            img.height()
        );
        n += 1;
    }
    assert!(n > 0, "no textures in {}", tex.display());
}

/// Per output: word-wise minimum and maximum over the grid.
type Range = (Vec<f32>, Vec<f32>);

#[test]
fn materials_evaluate_jit_equals_interpreter() {
    let t0 = std::time::Instant::now();
    let store = Arc::new(TextureStore::new(StoreOptions {
        search_paths: vec![dir()],
        ..Default::default()
    }));
    let mut failures: Vec<String> = vec![];
    let mut compared = 0usize;
    for p in documents() {
        let name = stem(&p);
        let label = p.display().to_string();
        let doc = Arc::new(load_file(&p, &LoadOptions::default()).unwrap());
        let lib = Library::stdlib().for_document(&doc).unwrap();

        // Layout: one renderable material M_NAME over surface_unlit; NG_NAME/base_color.
        let renderables: Vec<(String, Type)> = mxjit::resolve::renderables(&doc)
            .into_iter()
            .map(|r| (r.path, r.ty))
            .collect();
        assert_eq!(
            renderables,
            vec![(format!("M_{name}"), Type::Material)],
            "{label}: renderable elements"
        );
        let table = mxjit::resolve::resolve_table(&lib, &doc);
        let category = |path: &str| {
            table
                .iter()
                .find(|r| r.0 == path)
                .map(|r| r.1.clone())
                .unwrap_or_default()
        };
        assert_eq!(category(&format!("M_{name}")), "surfacematerial", "{label}");
        assert_eq!(category(&format!("SR_{name}")), "surface_unlit", "{label}");
        // The material's shader is SR_NAME, and its emission colour is NG_NAME/base_color.
        let root = mxjit::document::Document::ROOT;
        let input = |node: &str, input: &str| {
            let n = doc
                .child(root, node)
                .unwrap_or_else(|| panic!("{label}: no {node}"));
            let i = doc
                .child(n, input)
                .unwrap_or_else(|| panic!("{label}: no {node}/{input}"));
            let e = doc.get(i);
            let a = |k: &str| e.attr(k).unwrap_or("").to_string();
            (a("nodename"), a("nodegraph"), a("output"))
        };
        assert_eq!(
            input(&format!("M_{name}"), "surfaceshader").0,
            format!("SR_{name}"),
            "{label}"
        );
        assert_eq!(
            input(&format!("SR_{name}"), "emission_color"),
            (
                String::new(),
                format!("NG_{name}"),
                "base_color".to_string()
            ),
            "{label}"
        );
        assert!(
            table.iter().all(|r| r.3.is_some()),
            "{label}: nodes without a stdlib nodedef: {:?}",
            table.iter().filter(|r| r.3.is_none()).collect::<Vec<_>>()
        );
        let outputs: Vec<(String, Type)> = mxjit::resolve::outputs(&doc)
            .into_iter()
            .map(|r| (r.path, r.ty))
            .collect();
        let ng = format!("NG_{name}/");
        assert!(
            outputs.contains(&(format!("{ng}base_color"), Type::Color3)),
            "{label}: no color3 output {ng}base_color in {outputs:?}"
        );
        for (o, ty) in &outputs {
            let want = match o.strip_prefix(&ng) {
                Some("base_color") => Type::Color3,
                Some("roughness" | "metalness") => Type::Float,
                Some("normal") => Type::Vector3,
                Some(other) => panic!("{label}: unexpected output {other}"),
                None => Type::Material,
            };
            assert_eq!(*ty, want, "{label}: {o}");
        }

        // Every output in one graph.
        let paths: Vec<String> = outputs.iter().map(|o| o.0.clone()).collect();
        let g = ir::build(&lib, &doc, &Request::Paths(paths), &BuildOptions::default())
            .unwrap_or_else(|e| panic!("{label}: {e}"));
        let mut it = Interp::<f32>::with_store(&g, &store).unwrap();
        let bound = mxjit::texture::bind(&g, &store).unwrap();
        let cm = CompiledMaterial::compile_bound(&g, OptLevel::Speed, &bound)
            .unwrap_or_else(|e| panic!("{label}: {e}"));
        assert_eq!(cm.outputs().len(), g.outputs.len(), "{label}");
        let mut buf = vec![0f32; cm.lanes()];
        let mut ranges: BTreeMap<String, Range> = BTreeMap::new();
        for row in 0..N {
            for col in 0..N {
                let ctx = ShadingContext::bake_pixel(col, row, N, N);
                buf.fill(f32::from_bits(0x7fc0_dead));
                cm.eval_into(&ctx, &mut buf);
                let want = it.eval(&ctx);
                for (slot, w) in cm.outputs().iter().zip(&want) {
                    let got = &buf[slot.offset..slot.offset + slot.lanes];
                    let w = w.output_words().unwrap_or_default();
                    compared += 1;
                    let at = format!("{label}: {} at ({col}, {row})", slot.name);
                    if got.len() != w.len()
                        || got.iter().zip(&w).any(|(a, b)| a.to_bits() != b.to_bits())
                    {
                        failures.push(format!("{at}: jit {got:?}, interp {w:?}"));
                        continue;
                    }
                    if got.iter().any(|x| !x.is_finite()) {
                        failures.push(format!("{at}: not finite: {got:?}"));
                        continue;
                    }
                    let short = slot.name.strip_prefix(&ng).unwrap_or("");
                    let bad = match short {
                        "base_color" | "roughness" | "metalness" => {
                            got.iter().any(|x| !(0.0..=1.0).contains(x))
                        }
                        "normal" => {
                            let len = got.iter().map(|x| x * x).sum::<f32>().sqrt();
                            (len - 1.0).abs() > 1e-3 || got[2] <= 0.0
                        }
                        _ => false,
                    };
                    if bad {
                        failures.push(format!("{at}: out of range: {got:?}"));
                    }
                    let r = ranges
                        .entry(slot.name.clone())
                        .or_insert_with(|| (got.to_vec(), got.to_vec()));
                    for (k, x) in got.iter().enumerate() {
                        r.0[k] = r.0[k].min(*x);
                        r.1[k] = r.1[k].max(*x);
                    }
                }
            }
        }
        for (o, (lo, hi)) in &ranges {
            if lo == hi {
                failures.push(format!("{label}: {o} is constant over the bake: {lo:?}"));
            }
        }
        for w in store.warnings() {
            failures.push(format!("{label}: texture warning: {w}"));
        }
    }
    let stats = store.stats();
    assert_eq!(stats.failed, 0, "{stats:?}");
    assert!(stats.decoded > 0, "no texture was decoded: {stats:?}");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    println!(
        "{compared} output-pixel comparisons over {} documents in {:.2} s",
        documents().len(),
        t0.elapsed().as_secs_f64()
    );
}
