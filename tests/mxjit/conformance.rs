//! Agreement of the f32 interpreter with the reference bakes of the MaterialX test suite
//! (../shared/reference/testsuite-bakes: every renderable output of ../shared/testsuite/stdlib
//! baked by the reference oracle at 32 x 32). Skipped with a message when ../shared is absent.
//!
//! Every output the reference baked with status `ok` is built and evaluated at each pixel of
//! the bake convention (../shared/oracle/README.md; uv = ((col + 0.5) / 32, 1 - (row + 0.5) / 32),
//! `ShadingContext::bake(u, v)` with the footprint of one pixel, as in tests/mxjit/probes.rs) and
//! compared with the reference EXR: max |got - ref| / max(1, |ref|) over pixels and channels
//! (NaN equals only NaN) must not exceed the largest tolerance (tests/probes/tolerances.tsv)
//! of the node categories in the output's graph.
//!
//! Pixel mapping: float, boolean, integer (x, x, x, 1); vector2 (x, y, 0, 1); vector3/color3
//! (x, y, z, 1); vector4/color4 (x, y, z, w). Surface shaders and materials: the reference
//! renders the closure's emitted color, opaque: (color, 1), transparency not shown. Evidence:
//! shader/surface.mtlx bakes `unlit_mtrl2` (opacity = 1 - checker2, emission = checker1) as rgb
//! = checker1 * opacity and alpha 1 everywhere, and `unlit_mtrl3` (transmission 0.7 blue in one
//! quadrant) as rgb = checker1 with alpha 1, unchanged by the transmission: the GLSL generator's
//! default (no hwTransparency) writes `vec4(surface.color, 1.0)`. The interpreter's
//! `V::Shader { color, .. }` therefore maps to (color, 1). A material or surface shader with no
//! shader at all (`V::Null` from an unconnected surfaceshader input, no opaque node in the
//! graph) is the zero closure: materials/surfacematerial_interface_input bakes (0, 0, 0, 1).
//!
//! Skipped (counted and listed, not failed): outputs the reference could not bake (index.json
//! status error: structs, geomcolor, geompropvalue, a second texture-coordinate set), outputs
//! whose graph has a texture or convolution node (a later issue), matrix outputs (the
//! reference bake of a matrix is not a defined pixel value: it renders black) and shaders
//! from other libraries (standard_surface: opaque, their inputs go to the host).

use std::collections::HashMap;

use crate::common::golden::{hex_seam_blocks, read_exr, read_tolerances, rel_err};
use std::path::{Path, PathBuf};
use std::sync::Arc;

use mxjit::front::{load_file, LoadOptions};
use mxjit::interp::Interp;
use mxjit::ir::{build, BuildOptions, Expr, Graph, Request};
use mxjit::library::Library;
use mxjit::ops::Op;
use mxjit::texture::{StoreOptions, TextureStore};
use mxjit::types::Type;
use mxjit_runtime::ShadingContext;

const N: usize = 32;

/// Reference bugs: outputs whose reference bake is wrong, with the evidence. Each entry is
/// (document relative to testsuite/stdlib without .mtlx, output path). Empty: no reference
/// bug has been established.
const REFERENCE_BUGS: &[(&str, &str)] = &[];

/// Outputs whose graphs amplify texel differences past the texture tolerance, with the
/// tolerance that follows: (document, output, tolerance, reason).
const AMPLIFIED: &[(&str, &str, f64, &str)] = &[
    (
        "color_management/color3_vec3_cm_test",
        "normalmap_cm/out",
        4.8e-2,
        "normalmap decodes 2 x - 1 and scales x and y by 1.5: a texel difference grows 3x (3 x 1.6e-2)",
    ),
    (
        "texture/hextiled",
        "hextilednormalmap_vector3_output",
        0.25,
        "the node normalizes 2 c - 1 of grid.png's texels, many near (0.5, 0.5, 0.5): near-zero vectors amplify texel differences without bound (6 of the 256 pixels compared exceed 4/255, by up to 0.21)",
    ),
];

/// Outputs where mxjit deliberately differs from the reference, with the evidence; they are
/// compared and reported but do not fail the test. (document, output prefix, reason)
const DIVERGENCES: &[(&str, &str, &str)] = &[
    (
        "convolution/blur",
        "blur_",
        "the reference's blur is a pass-through: 1.39.5 has no GLSL blur and NG_blur_* is a constant of `in` (its bake of blur_float equals image_float exactly); mxjit blurs (docs/semantics.md)",
    ),
    (
        "texture/hextiled",
        "hextiled",
        "llvmpipe's anisotropic path ignores textureGrad's gradients and takes the footprint from the 2 x 2 quad's differences of the tile coordinates, which jump where the quad's pixels fall in different hex tiles: the reference blurs those lookups to coarse mip levels (pixels in quads across a seam are left out of the comparison; the blur spreads past them). mxjit uses the gradients the shader passes",
    ),
    (
        "units/tiledimage_unit",
        "tiled_unit_image2v_output",
        "filtertype closest: with anisotropy on, llvmpipe filters every lookup by EWA whatever the filter (lp_build_sample_general); mxjit reads the nearest texel",
    ),
    (
        "units/tiledimage_unit",
        "tiled_unit_image3_output",
        "filtertype closest (see tiled_unit_image2v_output)",
    ),
    (
        "units/tiledimage_unit",
        "tiled_unit_image4v_output",
        "filtertype closest (see tiled_unit_image2v_output)",
    ),
];

fn shared() -> Option<PathBuf> {
    let p = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../shared"));
    if p.join("reference/testsuite-bakes").is_dir() {
        Some(p)
    } else {
        eprintln!("skipped: ../shared not present (conformance needs ../shared/reference/testsuite-bakes)");
        None
    }
}

fn index_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(rd) = std::fs::read_dir(dir) else {
        return;
    };
    let mut entries: Vec<PathBuf> = rd.filter_map(|e| e.ok().map(|e| e.path())).collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            index_files(&p, out);
        } else if p.file_name().is_some_and(|n| n == "index.json") {
            out.push(p);
        }
    }
}

enum Verdict {
    Skip(String),
    /// Max error, tolerance, RMS error, a note.
    Match(f64, f64, f64, String),
    Mismatch(String),
}

/// The tolerance of a graph: the largest of its op categories (1e-5 for unlisted ones).
fn graph_tolerance(g: &Graph, tols: &HashMap<String, f64>) -> f64 {
    g.nodes
        .iter()
        .filter_map(|n| match &n.expr {
            Expr::Op { op, .. } => Some(tols.get(op.name()).copied().unwrap_or(1e-5)),
            _ => None,
        })
        .fold(1e-5, f64::max)
}

fn check_output(
    lib: &Library,
    doc: &Arc<mxjit::document::Document>,
    key: &str,
    exr: &Path,
    tols: &HashMap<String, f64>,
    store: &Arc<TextureStore>,
) -> Verdict {
    let g = match build(
        lib,
        doc,
        &Request::Paths(vec![key.to_string()]),
        // The reference bakes come from a generator without a color management system:
        // compare untransformed texture values (the transforms are tested in runtime/tests/runtime/cm.rs).
        &BuildOptions {
            color_management: false,
            ..BuildOptions::default()
        },
    ) {
        Ok(g) => g,
        Err(e) => return Verdict::Mismatch(format!("build: {e}")),
    };
    let ty = g.outputs[0].ty.clone();
    if matches!(ty, Type::Matrix33 | Type::Matrix44) {
        return Verdict::Skip(format!("{ty} output (no defined pixel value)"));
    }
    if matches!(
        ty,
        Type::DisplacementShader | Type::VolumeShader | Type::LightShader
    ) {
        return Verdict::Skip(format!("{ty} output"));
    }
    let opaque = g.nodes.iter().find_map(|n| match &n.expr {
        Expr::Opaque { nodedef, .. } => Some(nodedef.to_string()),
        _ => None,
    });
    let tol = AMPLIFIED
        .iter()
        .find(|(d, o, _, _)| exr.parent().is_some_and(|p| p.ends_with(d)) && *o == key)
        .map_or_else(|| graph_tolerance(&g, tols), |a| a.2);
    let mut it = match Interp::<f32>::with_store(&g, store) {
        Ok(i) => i,
        Err(e) => return Verdict::Mismatch(format!("interp: {e}")),
    };
    let (w, golden) = match read_exr(exr) {
        Ok(r) => r,
        Err(e) => return Verdict::Mismatch(e),
    };
    if w != N || golden.len() != N * N {
        return Verdict::Mismatch(format!("reference image is not {N} x {N}"));
    }
    let mut max = 0.0f64;
    let mut sq = 0.0f64;
    let mut first = None;
    let hextiled = g.nodes.iter().any(|n| {
        matches!(
            n.expr,
            Expr::Op {
                op: Op::HexTiledImage | Op::HexTiledNormalMap,
                ..
            }
        )
    });
    let mut seams = 0;
    // Pixels in 4 x 4 blocks across a hex-tile seam, where the reference's footprint comes
    // from the quad's jumping coordinates (crate::common::golden::hex_seam_blocks).
    let seam_blocks = hex_seam_blocks(N);
    for row in 0..N {
        for col in 0..N {
            if hextiled && seam_blocks[row / 4 * (N / 4) + col / 4] {
                seams += 1;
                continue;
            }
            // The GPU's coarse quad derivatives (heighttonormal sees the difference).
            let ctx = ShadingContext::bake_pixel_quad(col, row, N, N);
            let out = it.eval(&ctx);
            let got = match (out[0].bake_rgba(), &opaque) {
                (Some(px), _) => px,
                (None, Some(nd)) => return Verdict::Skip(format!("through opaque shader {nd}")),
                // No shader at all (an unconnected surfaceshader input): the reference renders
                // the zero closure, black and opaque.
                (None, None) if matches!(ty, Type::SurfaceShader | Type::Material) => {
                    [0.0, 0.0, 0.0, 1.0]
                }
                (None, None) => {
                    return Verdict::Mismatch(format!("no pixel value ({ty}) at ({col},{row})"))
                }
            };
            let want = golden[row * N + col].map(|x| x as f64);
            let e = (0..4).map(|c| rel_err(got[c], want[c])).fold(0.0, f64::max);
            if e > tol && first.is_none() {
                first = Some((col, row, got, want));
            }
            max = max.max(e);
            sq += e * e;
        }
    }
    match first {
        None => Verdict::Match(
            max,
            tol,
            (sq / (N * N - seams) as f64).sqrt(),
            if seams > 0 {
                format!(" ({seams} pixels in 4 x 4 blocks across a hex-tile seam left out)")
            } else {
                String::new()
            },
        ),
        Some((col, row, got, want)) => Verdict::Mismatch(format!(
            "max err {max:.3e} (tol {tol:e}); first at pixel ({col},{row}) uv=({}, {}): got {got:?} ref {want:?}",
            (col as f32 + 0.5) / N as f32,
            1.0 - (row as f32 + 0.5) / N as f32
        )),
    }
}

#[test]
fn testsuite_bakes_match_the_interpreter() {
    let Some(shared) = shared() else { return };
    let bakes = shared.join("reference/testsuite-bakes/stdlib");
    let suite = shared.join("testsuite/stdlib");
    let tols: HashMap<String, f64> =
        read_tolerances(&Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/probes/tolerances.tsv"))
            .into_iter()
            .map(|(cat, (_, tol))| (cat, tol))
            .collect();
    let opts = LoadOptions::default();
    let mut base = Library::stdlib();
    base.add_folder(&shared.join("reference/pbr"), &opts)
        .expect("reference/pbr library");
    // Image paths in the testsuite resolve against testsuite/ (as MXREF_IMAGE_PATH does for
    // the oracle); one store for every document, so each file is decoded once.
    let store = TextureStore::new(StoreOptions {
        search_paths: vec![shared.join("testsuite")],
        ..Default::default()
    });
    let mut files = vec![];
    index_files(&bakes, &mut files);
    assert!(!files.is_empty(), "no index.json under {}", bakes.display());

    let mut matched = 0;
    let mut total = 0;
    let mut mismatches: Vec<String> = vec![];
    let mut allowed: Vec<String> = vec![];
    let mut skipped: Vec<String> = vec![];
    let mut textured: Vec<String> = vec![];
    let mut diverged: Vec<String> = vec![];
    let mut worst: (f64, String) = (0.0, String::new());
    for idx in &files {
        let dir = idx.parent().unwrap();
        let rel = dir
            .strip_prefix(&bakes)
            .unwrap()
            .to_string_lossy()
            .replace('\\', "/");
        let index: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(idx).unwrap())
            .unwrap_or_else(|e| panic!("{}: {e}", idx.display()));
        let Some(entries) = index.as_object() else {
            panic!("{}: not an object", idx.display())
        };
        let doc_path = suite.join(format!("{rel}.mtlx"));
        let loaded = load_file(&doc_path, &opts)
            .map(Arc::new)
            .map_err(|e| e.to_string())
            .and_then(|doc| {
                base.for_document(&doc)
                    .map(|lib| (doc, lib))
                    .map_err(|e| e.to_string())
            });
        for (key, v) in entries {
            let name = format!("{rel}: {key}");
            if v["status"].as_str() != Some("ok") {
                let why = v["error"].as_str().unwrap_or("");
                let why = why.lines().next().unwrap_or("");
                skipped.push(format!("{name}: reference error ({why})"));
                continue;
            }
            let exr = dir.join(format!("{}.exr", key.replace('/', "__")));
            let verdict = match &loaded {
                Ok((doc, lib)) => check_output(lib, doc, key, &exr, &tols, &store),
                Err(e) => Verdict::Mismatch(format!("load: {e}")),
            };
            match verdict {
                Verdict::Skip(why) => skipped.push(format!("{name}: {why}")),
                Verdict::Match(err, tol, rms, note) => {
                    total += 1;
                    matched += 1;
                    if tol > 1e-3 {
                        textured.push(format!(
                            "{name}: max {err:.2e}, rms {rms:.2e} (tol {tol:e}){note}"
                        ));
                    }
                    if err / tol > worst.0 {
                        worst = (err / tol, format!("{name} ({err:.2e} of tol {tol:e})"));
                    }
                }
                Verdict::Mismatch(why) => {
                    total += 1;
                    let divergence = DIVERGENCES
                        .iter()
                        .find(|(d, o, _)| *d == rel && key.starts_with(o));
                    if let Some((_, _, reason)) = divergence {
                        diverged.push(format!("{name}: {why}\n      because {reason}"));
                    } else if REFERENCE_BUGS.contains(&(rel.as_str(), key.as_str())) {
                        allowed.push(format!("{name}: {why}"));
                    } else {
                        mismatches.push(format!("{name}: {why}"));
                    }
                }
            }
        }
    }
    println!("skipped {} outputs:", skipped.len());
    for s in &skipped {
        println!("  {s}");
    }
    if !allowed.is_empty() {
        println!("reference bugs (allowed, see REFERENCE_BUGS):");
        for s in &allowed {
            println!("  {s}");
        }
    }
    println!("texture outputs ({}):", textured.len());
    for s in &textured {
        println!("  {s}");
    }
    println!("documented divergences ({}):", diverged.len());
    for s in &diverged {
        println!("  {s}");
    }
    if !mismatches.is_empty() {
        println!("mismatches:");
        for s in &mismatches {
            println!("  {s}");
        }
    }
    println!("closest match to its tolerance: {}", worst.1);
    println!(
        "conformance: matched {matched} / {total} outputs ({} allowed reference bugs, {} skipped)",
        allowed.len(),
        skipped.len()
    );
    assert!(
        mismatches.is_empty(),
        "{} outputs do not match the reference",
        mismatches.len()
    );
}
