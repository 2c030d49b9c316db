//! Inputs with a geometric default (`defaultgeomprop`) take the geometric property whenever
//! they are unconnected, whatever literal value the instance writes, as MaterialX's shader
//! generation does: for every stdlib nodedef with such an input, tests/data/geomprop holds a
//! document with one node whose geometric inputs are absent and one whose geometric inputs
//! carry literals, and the reference's bakes of both (scripts/make_geomprop_golden.py; the
//! reference gives the two the same bits). Both outputs, built and compiled by mxjit, must
//! match the reference's bake, and the literal must be reported once as a note.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use crate::common::golden::{hex_seam_blocks, read_exr, read_tolerances, rel_err};
use mxjit::diag::Severity;
use mxjit::front::{load_file, LoadOptions};
use mxjit::ir::{build_each, BuildOptions};
use mxjit::library::Library;
use mxjit::texture::{StoreOptions, TextureStore};
use mxjit::types::Type;
use mxjit::{CompiledMaterial, OptLevel, ShadingContext};

fn dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/geomprop")
}

/// The bake convention's RGBA of an output's words.
fn rgba(ty: &Type, w: &[f32]) -> [f32; 4] {
    match ty {
        Type::Float => [w[0], w[0], w[0], 1.0],
        Type::Vector2 => [w[0], w[1], 0.0, 1.0],
        Type::Vector3 | Type::Color3 => [w[0], w[1], w[2], 1.0],
        Type::Vector4 | Type::Color4 => [w[0], w[1], w[2], w[3]],
        other => panic!("unexpected output type {other}"),
    }
}

#[test]
fn unconnected_geometric_inputs_ignore_literals_as_the_reference_does() {
    let index = std::fs::read_to_string(dir().join("index.tsv")).expect("index.tsv");
    let tolerances =
        read_tolerances(&Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/probes/tolerances.tsv"));
    let stdlib = Library::stdlib();
    let mut failures = vec![];
    let mut checked = 0;
    for line in index.lines().filter(|l| !l.starts_with('#')) {
        let f: Vec<&str> = line.split('\t').collect();
        let (nodedef, size, status) = (f[0], f[1].parse::<usize>().unwrap(), f[3]);
        assert_eq!(status, "ok", "{nodedef}: the reference did not bake it");
        let path = dir().join(format!("{nodedef}.mtlx"));
        let doc = Arc::new(load_file(&path, &LoadOptions::default()).unwrap());
        let lib = stdlib.for_document(&doc).unwrap();
        let paths = [
            "geomprop/absent".to_string(),
            "geomprop/literal".to_string(),
        ];
        let built = build_each(&lib, &doc, &paths, &BuildOptions::default());
        // Each literal (one per geometric input of n_literal) is noted once.
        let notes: Vec<_> = built
            .warnings
            .iter()
            .filter(|d| d.severity == Severity::Note && d.path.starts_with("geomprop/n_literal/"))
            .collect();
        let literals = f[2].split(',').count();
        if notes.len() != literals {
            failures.push(format!(
                "{nodedef}: {} notes for {literals} literals: {notes:?}",
                notes.len()
            ));
        }
        let store = TextureStore::new(StoreOptions::default());
        let category = lib.get(lib.by_name(nodedef).unwrap()).node.clone();
        let tol = tolerances.get(&category).map(|t| t.1).unwrap_or(1.6e-2);
        // Texture bakes are texel-exact in their interior only (the script's notes); the
        // hex-tiled nodes are compared outside the 4 x 4 blocks at tile seams, where the
        // reference samples a coarse mip level (`hex_seam_blocks`).
        let margin = usize::from(size > 8);
        let seams = category
            .starts_with("hextiled")
            .then(|| hex_seam_blocks(size));
        let skip = |col: usize, row: usize| {
            seams
                .as_ref()
                .is_some_and(|s| s[row / 4 * (size / 4) + col / 4])
        };
        for (p, g) in paths.iter().zip(built.graphs) {
            let g = g.unwrap_or_else(|e| panic!("{nodedef} {p}: {e}"));
            let bound = mxjit::texture::bind(&g, &store).unwrap();
            let cm = CompiledMaterial::compile_bound(&g, OptLevel::Speed, &bound).unwrap();
            let out = p.rsplit('/').next().unwrap();
            let (w, golden) =
                read_exr(&dir().join(format!("golden/{nodedef}__{out}.exr"))).unwrap();
            assert_eq!(w, size, "{nodedef}");
            let mut buf = vec![0f32; cm.lanes()];
            let mut worst = (0f64, 0, 0);
            let mut compared = 0;
            for row in margin..size - margin {
                for col in (margin..size - margin).filter(|c| !skip(*c, row)) {
                    cm.eval_into(
                        &ShadingContext::bake_pixel_quad(col, row, size, size),
                        &mut buf,
                    );
                    let got = rgba(&g.outputs[0].ty, &buf);
                    compared += 1;
                    for k in 0..4 {
                        let e = rel_err(got[k] as f64, golden[row * size + col][k] as f64);
                        if e > worst.0 {
                            worst = (e, col, row);
                        }
                    }
                }
            }
            assert!(
                compared >= size * size / 4,
                "{nodedef}: {compared} pixels compared"
            );
            if worst.0 > tol {
                failures.push(format!(
                    "{nodedef} {out}: error {:e} > {tol:e} at pixel {:?}",
                    worst.0,
                    (worst.1, worst.2)
                ));
            }
            checked += 1;
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert_eq!(checked, 2 * 124, "two outputs of each of the 124 nodedefs");
}
