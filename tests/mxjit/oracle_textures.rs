//! Texture sampling against the reference oracle (issue 5), three tests:
//!
//! - `textures_match_the_oracle_at_the_image_size`: the outputs of
//!   ../shared/testsuite/stdlib/texture/image.mtlx and units/tiledimage_unit.mtlx (grid.png,
//!   640 x 640) baked by the oracle (../shared/oracle/mxref.py: MaterialX 1.39.5 GLSL on Mesa
//!   llvmpipe) at 640 x 640, compared pixel for pixel with mxjit (most of the notes below);
//! - `hextiled_matches_the_oracle_outside_seam_blocks`: texture/hextiled.mtlx at 256 x 256,
//!   without color management, leaving out the 4 x 4 pixel blocks that contain a 2 x 2 quad
//!   across a hex-tile seam (see [`hex_seam_blocks`]); hextiledimage outputs may have at
//!   most 0.01 % of the compared pixels over the tolerance; hextilednormalmap is reported
//!   only (it normalizes `2 c - 1` of near-0.5 texels, which amplifies texel differences);
//! - `color_managed_images_match_the_oracle_with_its_cms`: a generated document (written to
//!   `target/oracle-cache/cms/`) with one grid.png `<image type="color3">` per color space of
//!   [`CM_SPACES`] on its file input, document colorspace lin_rec709, baked at 32 x 32 by the
//!   oracle run through scripts/mxref_cms.py (MaterialX's DefaultColorManagementSystem on its
//!   generators) and compared with mxjit built with color management: every pixel within the
//!   tolerance. It also checks that the oracle's transforms took effect (each output differs
//!   from out_lin_rec709 somewhere by more than the tolerance).
//!
//! The last two evaluate through [`compare_document`]: the JIT at every compared pixel with
//! `ShadingContext::bake_pixel_quad`, the interpreter on the `INTERP_STRIDE` lattice (bit for
//! bit equal to the JIT).
//!
//! Skipped with one printed line when the oracle is absent: it needs the oracle's Python
//! (`MXREF_PYTHON`, else /opt/mxref/bin/python), `xvfb-run` on the PATH and ../shared.
//!
//! **Cache.** The oracle's bakes (about 17 s per document) are kept in
//! `target/oracle-cache/<document relative to testsuite/stdlib>/<size>/` (an `index.json`
//! and one EXR per output, as mxref.py writes them). A folder is reused when its index.json
//! is newer than the document, than mxref.py and (for a bake with the CMS) than
//! scripts/mxref_cms.py; otherwise the document is baked again into a temporary sibling
//! folder that then replaces it, so an interrupted bake never leaves a folder that looks
//! complete. Delete target/oracle-cache to force a new bake.
//!
//! **Evaluation.** Every output of a document is built into one graph without color
//! management (`BuildOptions::color_management: false`: the oracle's generator has no
//! color management system, so the document's `srgb_texture` is not applied there either),
//! with image paths resolving against ../shared/testsuite (the oracle runs with
//! `MXREF_IMAGE_PATH` set to it). The JIT evaluates every pixel with
//! `ShadingContext::bake_pixel_quad` (the GPU's coarse 2 x 2 quad derivatives, footprint
//! one pixel); the f32 interpreter evaluates every `INTERP_STRIDE`-th pixel of a lattice
//! (the dev-profile interpreter is the slow part) and must give the JIT's words bit for
//! bit there.
//!
//! **Comparison.** Per output: the largest absolute difference over pixels and RGBA
//! channels (NaN equal only to NaN), the RMS difference, the number of pixels whose largest
//! channel difference exceeds the texture tolerance of tests/probes/tolerances.tsv (4/255),
//! and the worst pixel.
//!
//! **Mip level at an exact power-of-two footprint.** tiledimage_unit repeats the image
//! twice over the bake: the footprint is exactly 2 texels, `lod = 0.5 log2(pmin^2)` is 1
//! up to the last bits of the texture-coordinate differences, and llvmpipe truncates it
//! (anisotropic path): level 0 or level 1 depending on how its rasterizer's interpolated
//! coordinates, and `t = 1 - v` computed from them, round. mxjit's bake coordinates round
//! differently, so about 12 % of the pixels take the other level. A pixel over the tolerance that matches when mxjit evaluates it with the
//! footprint scaled by 1 -+ 2^-10 (the two levels around the boundary) is counted as a
//! level-boundary pixel, not failed. A second table evaluates every output at the oracle's
//! own shading points: the texture coordinates the oracle's rasterizer interpolates (an
//! oracle bake of `texcoord`, cached as above under `texcoord/`) with footprints that are
//! their exact differences across the quad; it is reported, not asserted.
//!
//! Outputs in [`DIVERGENCES`] are reported, not failed; every other pixel of every other
//! output must match the oracle within the tolerance, at its level or the neighbouring one.
//! `MXJIT_ORACLE_DUMP=DIR` also writes mxjit's nominal bakes as DIR/<document>/<output>.exr
//! (the oracle's layout) for inspection.

use crate::common::golden::{hex_seam_blocks, read_exr, read_tolerances};

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Arc;
use std::time::{Instant, SystemTime};

use mxjit::codegen::{CompiledMaterial, OptLevel};
use mxjit::front::{load_file, LoadOptions};
use mxjit::interp::Interp;
use mxjit::ir::{build, BuildOptions, Request};
use mxjit::library::Library;
use mxjit::texture::{StoreOptions, TextureStore};
use mxjit_runtime::ShadingContext;

/// The bake size: grid.png's own size, so one pixel is one texel of level 0.
const SIZE: usize = 640;

/// The interpreter checks the JIT at pixels with `(7 col + 3 row + 5 (col / 2)) %
/// INTERP_STRIDE == 0`: one pixel in 16, in every column and every row, equally many at
/// each of the four positions in a 2 x 2 quad.
const INTERP_STRIDE: usize = 16;

/// The footprint scale that moves a lod sitting on an integer to either side of it.
const NUDGE: f32 = 1.0 / 1024.0;

/// The documents, relative to testsuite/stdlib.
const DOCUMENTS: &[&str] = &["texture/image", "units/tiledimage_unit"];

/// Outputs where mxjit deliberately differs from the reference: (document, output, reason).
/// Compared and reported; they do not fail the test.
const DIVERGENCES: &[(&str, &str, &str)] = &[
    (
        "units/tiledimage_unit",
        "tiled_unit_image3_output",
        "filtertype closest: with anisotropy on, llvmpipe filters every lookup by EWA whatever the filter (lp_build_sample_general calls lp_build_sample_aniso for any min filter): the oracle's closest bakes equal its linear ones; mxjit reads the nearest texel",
    ),
    (
        "units/tiledimage_unit",
        "tiled_unit_image4v_output",
        "filtertype closest (see tiled_unit_image3_output)",
    ),
    (
        "units/tiledimage_unit",
        "tiled_unit_image2v_output",
        "filtertype closest (see tiled_unit_image3_output)",
    ),
];

/// The texture-coordinate document whose oracle bake gives the rasterizer's coordinates.
const TEXCOORD_DOC: &str = r#"<?xml version="1.0"?>
<materialx version="1.39">
  <texcoord name="tc" type="vector2" />
  <output name="texcoord_output" type="vector2" nodename="tc" />
</materialx>
"#;

/// Where the oracle and its inputs are.
struct Oracle {
    python: PathBuf,
    xvfb: PathBuf,
    mxref: PathBuf,
    shared: PathBuf,
    cache: PathBuf,
}

/// The oracle, or why it is absent.
fn oracle() -> Result<Oracle, String> {
    let shared = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../shared"));
    let mxref = shared.join("oracle/mxref.py");
    if !mxref.is_file() || !shared.join("testsuite/stdlib").is_dir() {
        return Err(format!(
            "{} (../shared/oracle/mxref.py and ../shared/testsuite) not present",
            shared.display()
        ));
    }
    let python = std::env::var_os("MXREF_PYTHON")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from("/opt/mxref/bin/python"));
    if !python.is_file() {
        return Err(format!(
            "no oracle Python at {} (set MXREF_PYTHON)",
            python.display()
        ));
    }
    let xvfb = std::env::var_os("PATH")
        .and_then(|p| {
            std::env::split_paths(&p)
                .map(|d| d.join("xvfb-run"))
                .find(|f| f.is_file())
        })
        .ok_or("xvfb-run is not on the PATH")?;
    // CARGO_TARGET_TMPDIR is <target>/tmp: the cache lives next to it, in <target>.
    let tmp = Path::new(env!("CARGO_TARGET_TMPDIR"));
    let cache = tmp.parent().unwrap_or(tmp).join("oracle-cache");
    Ok(Oracle {
        python,
        xvfb,
        mxref,
        shared,
        cache,
    })
}

fn mtime(p: &Path) -> Option<SystemTime> {
    std::fs::metadata(p).and_then(|m| m.modified()).ok()
}

/// The cache folder `key/<size>` of document `doc`, baked by the oracle at `size` x `size`
/// unless a fresh one exists; with `cms`, the oracle runs through scripts/mxref_cms.py (its
/// generators get MaterialX's DefaultColorManagementSystem). Returns the folder and whether
/// it was baked now.
fn baked(
    o: &Oracle,
    key: &str,
    doc: &Path,
    size: usize,
    cms: bool,
) -> Result<(PathBuf, bool), String> {
    let dir = o.cache.join(key).join(size.to_string());
    let shim = Path::new(env!("CARGO_MANIFEST_DIR")).join("scripts/mxref_cms.py");
    if cms && !shim.is_file() {
        return Err(format!("{} not present", shim.display()));
    }
    let inputs = [
        Some(doc),
        Some(o.mxref.as_path()),
        cms.then_some(shim.as_path()),
    ];
    let newest_input = inputs.into_iter().flatten().filter_map(mtime).max();
    if let (Some(idx), Some(input)) = (mtime(&dir.join("index.json")), newest_input) {
        if idx > input {
            return Ok((dir, false));
        }
    }
    let tmp = dir.with_extension(format!("tmp-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&tmp);
    std::fs::create_dir_all(&tmp).map_err(|e| format!("{}: {e}", tmp.display()))?;
    let out = Command::new(&o.xvfb)
        .arg("-a")
        .arg(&o.python)
        .args(cms.then_some(&shim))
        .arg(&o.mxref)
        .arg("bake")
        .arg(doc)
        .arg("--size")
        .arg(size.to_string())
        .arg("--outdir")
        .arg(&tmp)
        .env("MXREF_IMAGE_PATH", o.shared.join("testsuite"))
        .output()
        .map_err(|e| format!("running {}: {e}", o.xvfb.display()))?;
    if !out.status.success() || !tmp.join("index.json").is_file() {
        let _ = std::fs::remove_dir_all(&tmp);
        return Err(format!(
            "oracle bake of {} failed ({}):\n{}",
            doc.display(),
            out.status,
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::rename(&tmp, &dir)
        .map_err(|e| format!("{} -> {}: {e}", tmp.display(), dir.display()))?;
    Ok((dir, true))
}

/// The texture coordinates the oracle's rasterizer gives each pixel (rows top to bottom).
fn oracle_texcoords(o: &Oracle) -> Result<Vec<[f32; 2]>, String> {
    let doc = o.cache.join("texcoord/texcoord.mtlx");
    // Written only when it changes, so that its time stamp keeps the bake fresh.
    if std::fs::read_to_string(&doc).ok().as_deref() != Some(TEXCOORD_DOC) {
        std::fs::create_dir_all(o.cache.join("texcoord")).map_err(|e| e.to_string())?;
        std::fs::write(&doc, TEXCOORD_DOC).map_err(|e| format!("{}: {e}", doc.display()))?;
    }
    let (dir, _) = baked(o, "texcoord", &doc, SIZE, false)?;
    let (w, px) = read_exr(&dir.join("texcoord_output.exr"))?;
    if w != SIZE || px.len() != SIZE * SIZE {
        return Err(format!("{}: not {SIZE} x {SIZE}", dir.display()));
    }
    Ok(px.iter().map(|p| [p[0], p[1]]).collect())
}

/// One output's comparison with the oracle.
#[derive(Default)]
struct Stats {
    max: f64,
    sum_sq: f64,
    samples: usize,
    over: usize,
    /// (col, row, channel, got, reference) of the largest difference.
    worst: Option<(usize, usize, usize, f32, f32)>,
}

impl Stats {
    /// Adds pixel (col, row); returns whether it is over `tol`.
    fn add(&mut self, col: usize, row: usize, px: [f32; 4], reference: [f32; 4], tol: f64) -> bool {
        let mut pixel_max = 0.0f64;
        for c in 0..4 {
            let d = abs_diff(px[c], reference[c]);
            if d > self.max || self.worst.is_none() {
                self.max = self.max.max(d);
                self.worst = Some((col, row, c, px[c], reference[c]));
            }
            self.sum_sq += d * d;
            pixel_max = pixel_max.max(d);
        }
        self.samples += 4;
        let over = pixel_max > tol;
        self.over += over as usize;
        over
    }

    fn rms(&self) -> f64 {
        (self.sum_sq / self.samples.max(1) as f64).sqrt()
    }

    fn worst(&self) -> String {
        self.worst
            .map_or(String::new(), |(col, row, c, got, want)| {
                format!(
                    "worst ({col}, {row}) {}: mxjit {got} oracle {want}",
                    ["R", "G", "B", "A"][c]
                )
            })
    }
}

/// |got - reference| with NaN equal only to NaN and infinities only to themselves.
fn abs_diff(got: f32, reference: f32) -> f64 {
    if got.is_nan() || reference.is_nan() {
        return if got.is_nan() && reference.is_nan() {
            0.0
        } else {
            f64::INFINITY
        };
    }
    if got == reference {
        return 0.0;
    }
    (got as f64 - reference as f64).abs()
}

fn within(px: [f32; 4], reference: [f32; 4], tol: f64) -> bool {
    (0..4).all(|c| abs_diff(px[c], reference[c]) <= tol)
}

/// The bake pixel of an output's words (float, boolean, integer: x x x 1; vector2: x y 0
/// 1; three lanes: x y z 1; four: x y z w), as the oracle writes it.
fn rgba(words: &[f32]) -> Option<[f32; 4]> {
    Some(match *words {
        [x] => [x, x, x, 1.0],
        [x, y] => [x, y, 0.0, 1.0],
        [x, y, z] => [x, y, z, 1.0],
        [x, y, z, w] => [x, y, z, w],
        _ => return None,
    })
}

/// `ctx` with its screen footprint (texture coordinates and positions) scaled by `k`.
fn scaled(mut ctx: ShadingContext, k: f32) -> ShadingContext {
    ctx.footprint = ctx.footprint.map(|x| x * k);
    for d in ctx.position_derivs.iter_mut() {
        *d = d.map(|x| x * k);
    }
    ctx
}

/// The shading point of pixel (col, row) at the oracle's own coordinates `tc`: its
/// texture coordinates, and footprints that are the exact differences to its quad
/// partners' (column `col ^ 1`, row `row ^ 1`), so that the shifted instances of the
/// graph read exactly the partners' coordinates.
fn oracle_point(tc: &[[f32; 2]], col: usize, row: usize) -> ShadingContext {
    let at = |c: usize, r: usize| tc[r * SIZE + c];
    let me = at(col, row);
    let (x, y) = (at(col ^ 1, row), at(col, row ^ 1));
    let mut ctx = ShadingContext::bake(me[0], me[1]);
    ctx.footprint = [x[0] - me[0], x[1] - me[1], y[0] - me[0], y[1] - me[1]];
    ctx.position_derivs = ShadingContext::bake_pixel_quad(col, row, SIZE, SIZE).position_derivs;
    ctx
}

#[test]
fn textures_match_the_oracle_at_the_image_size() {
    let o = match oracle() {
        Ok(o) => o,
        Err(why) => {
            eprintln!("skipped: the reference oracle is absent: {why}");
            return;
        }
    };
    let t_all = Instant::now();
    let tol =
        read_tolerances(&Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/probes/tolerances.tsv"))
            .get("image")
            .expect("tolerances.tsv lists image")
            .1;
    let tc = oracle_texcoords(&o);
    if let Err(e) = &tc {
        println!("no table at the oracle's shading points: {e}");
    }
    let store = TextureStore::new(StoreOptions {
        search_paths: vec![o.shared.join("testsuite")],
        ..Default::default()
    });
    let opts = LoadOptions::default();
    let mut failures: Vec<String> = vec![];
    let mut nominal_lines: Vec<String> = vec![];
    let mut oracle_lines: Vec<String> = vec![];
    for rel in DOCUMENTS {
        let doc_path = o
            .shared
            .join("testsuite/stdlib")
            .join(format!("{rel}.mtlx"));
        let t0 = Instant::now();
        let (dir, fresh) = baked(&o, rel, &doc_path, SIZE, false).unwrap_or_else(|e| panic!("{e}"));
        println!(
            "{rel}: oracle bake {} ({:.1} s) in {}",
            if fresh { "made" } else { "reused" },
            t0.elapsed().as_secs_f64(),
            dir.display()
        );
        let doc = Arc::new(load_file(&doc_path, &opts).unwrap_or_else(|e| panic!("{e}")));
        let lib = Library::stdlib()
            .for_document(&doc)
            .unwrap_or_else(|e| panic!("{e}"));
        let g = build(
            &lib,
            &doc,
            &Request::All,
            &BuildOptions {
                color_management: false,
                ..Default::default()
            },
        )
        .unwrap_or_else(|e| panic!("{rel}: {e}"));
        assert!(!g.outputs.is_empty(), "{rel}: no outputs");
        let mut it = Interp::<f32>::with_store(&g, &store).unwrap_or_else(|e| panic!("{rel}: {e}"));
        let bound = mxjit::texture::bind(&g, &store).unwrap_or_else(|e| panic!("{rel}: {e}"));
        let cm = CompiledMaterial::compile_bound(&g, OptLevel::Speed, &bound)
            .unwrap_or_else(|e| panic!("{rel}: {e}"));
        assert_eq!(cm.outputs().len(), g.outputs.len(), "{rel}: output slots");
        let slots = cm.outputs().to_vec();
        let golden: Vec<Vec<[f32; 4]>> = g
            .outputs
            .iter()
            .map(|out| {
                let exr = dir.join(format!("{}.exr", out.name.replace('/', "__")));
                let (w, px) = read_exr(&exr).unwrap_or_else(|e| {
                    panic!(
                        "{rel}: {e} (the oracle's index: {})",
                        dir.join("index.json").display()
                    )
                });
                assert!(
                    w == SIZE && px.len() == SIZE * SIZE,
                    "{}: not {SIZE} x {SIZE}",
                    exr.display()
                );
                px
            })
            .collect();
        let divergent: Vec<bool> = g
            .outputs
            .iter()
            .map(|out| {
                DIVERGENCES
                    .iter()
                    .any(|(d, n, _)| d == rel && *n == out.name)
            })
            .collect();
        let mut buf = vec![0f32; cm.lanes()];
        // The RGBA pixel of every output at `ctx` (JIT), `None` for an output of no pixel.
        let jit = |ctx: &ShadingContext, buf: &mut Vec<f32>| -> Vec<Option<[f32; 4]>> {
            buf.fill(f32::from_bits(0x7fc0_dead));
            cm.eval_into(ctx, buf);
            slots
                .iter()
                .map(|s| rgba(&buf[s.offset..s.offset + s.lanes]))
                .collect()
        };
        // MXJIT_ORACLE_DUMP=DIR: write mxjit's bakes too (DIR/<document>/<output>.exr).
        let dump = std::env::var_os("MXJIT_ORACLE_DUMP").map(|d| PathBuf::from(d).join(rel));
        let mut mine: Vec<Vec<[f32; 4]>> = match &dump {
            Some(_) => g
                .outputs
                .iter()
                .map(|_| vec![[0.0; 4]; SIZE * SIZE])
                .collect(),
            None => vec![],
        };

        // Nominal pass: bake_pixel_quad at every pixel, the interpreter on the lattice.
        let mut stats: Vec<Stats> = g.outputs.iter().map(|_| Stats::default()).collect();
        let mut over: Vec<Vec<usize>> = vec![vec![]; g.outputs.len()];
        let mut jit_mismatch: Vec<(usize, Option<String>)> = vec![(0, None); g.outputs.len()];
        let mut interp_pixels = 0;
        let t1 = Instant::now();
        for row in 0..SIZE {
            for col in 0..SIZE {
                let ctx = ShadingContext::bake_pixel_quad(col, row, SIZE, SIZE);
                let px = jit(&ctx, &mut buf);
                if (7 * col + 3 * row + 5 * (col / 2)) % INTERP_STRIDE == 0 {
                    interp_pixels += 1;
                    let want = it.eval(&ctx);
                    for (k, s) in slots.iter().enumerate() {
                        let got = &buf[s.offset..s.offset + s.lanes];
                        let w = want[k].output_words();
                        let same = w.as_ref().is_some_and(|w| {
                            w.len() == got.len()
                                && w.iter().zip(got).all(|(a, b)| a.to_bits() == b.to_bits())
                        });
                        if !same {
                            let m = &mut jit_mismatch[k];
                            m.0 += 1;
                            m.1.get_or_insert_with(|| {
                                format!("at ({col}, {row}): jit {got:?}, interpreter {w:?}")
                            });
                        }
                    }
                }
                for (k, p) in px.iter().enumerate() {
                    let Some(p) = *p else { continue };
                    if let Some(m) = mine.get_mut(k) {
                        m[row * SIZE + col] = p;
                    }
                    if stats[k].add(col, row, p, golden[k][row * SIZE + col], tol) {
                        over[k].push(row * SIZE + col);
                    }
                }
            }
        }
        let t_nominal = t1.elapsed().as_secs_f64();
        for s in &slots {
            if !(1..=4).contains(&s.lanes) {
                failures.push(format!("{rel}: {}: {} lanes, no pixel", s.name, s.lanes));
            }
        }

        // Pixels over the tolerance: evaluated again on both sides of the level boundary.
        let t2 = Instant::now();
        let mut boundary = vec![0usize; g.outputs.len()];
        let mut unexplained: Vec<Option<String>> = vec![None; g.outputs.len()];
        let mut pixels: Vec<usize> = over
            .iter()
            .zip(&divergent)
            .filter(|(_, d)| !**d)
            .flat_map(|(v, _)| v.iter().copied())
            .collect();
        pixels.sort_unstable();
        pixels.dedup();
        for &i in &pixels {
            let (col, row) = (i % SIZE, i / SIZE);
            let ctx = ShadingContext::bake_pixel_quad(col, row, SIZE, SIZE);
            let lo = jit(&scaled(ctx.clone(), 1.0 - NUDGE), &mut buf);
            let hi = jit(&scaled(ctx, 1.0 + NUDGE), &mut buf);
            for k in 0..g.outputs.len() {
                if divergent[k] || over[k].binary_search(&i).is_err() {
                    continue;
                }
                let reference = golden[k][i];
                let ok = |p: &Option<[f32; 4]>| p.is_some_and(|p| within(p, reference, tol));
                if ok(&lo[k]) || ok(&hi[k]) {
                    boundary[k] += 1;
                } else {
                    unexplained[k].get_or_insert_with(|| {
                        format!(
                            "({col}, {row}): mxjit {:?} (footprint x{}: {:?}, x{}: {:?}), oracle {reference:?}",
                            interp_pixel(&mut it, col, row, k),
                            1.0 - NUDGE,
                            lo[k],
                            1.0 + NUDGE,
                            hi[k]
                        )
                    });
                }
            }
        }
        let t_boundary = t2.elapsed().as_secs_f64();

        // At the oracle's own shading points (reported only).
        let t3 = Instant::now();
        if let Ok(tc) = &tc {
            let mut at_oracle: Vec<Stats> = g.outputs.iter().map(|_| Stats::default()).collect();
            for row in 0..SIZE {
                for col in 0..SIZE {
                    let px = jit(&oracle_point(tc, col, row), &mut buf);
                    for (k, p) in px.iter().enumerate() {
                        if let Some(p) = *p {
                            at_oracle[k].add(col, row, p, golden[k][row * SIZE + col], tol);
                        }
                    }
                }
            }
            for (k, out) in g.outputs.iter().enumerate() {
                let s = &at_oracle[k];
                oracle_lines.push(format!(
                    "{rel}: {:<26} max {:.3e}  rms {:.3e}  over: {:>6} px  {}",
                    out.name,
                    s.max,
                    s.rms(),
                    s.over,
                    s.worst()
                ));
            }
        }
        println!(
            "{rel}: {} outputs; JIT at {SIZE} x {SIZE} pixels {t_nominal:.1} s (with the interpreter at {interp_pixels} of them), {} pixels on both sides of the level boundary {t_boundary:.1} s, at the oracle's shading points {:.1} s",
            g.outputs.len(),
            pixels.len(),
            t3.elapsed().as_secs_f64()
        );

        if let Some(d) = &dump {
            std::fs::create_dir_all(d).unwrap_or_else(|e| panic!("{}: {e}", d.display()));
            for (out, px) in g.outputs.iter().zip(&mine) {
                let p = d.join(format!("{}.exr", out.name.replace('/', "__")));
                exr::prelude::write_rgba_file(&p, SIZE, SIZE, |x, y| {
                    let [r, g, b, a] = px[y * SIZE + x];
                    (r, g, b, a)
                })
                .unwrap_or_else(|e| panic!("{}: {e}", p.display()));
            }
            println!("{rel}: mxjit's bakes written to {}", d.display());
        }
        for (k, out) in g.outputs.iter().enumerate() {
            let s = &stats[k];
            nominal_lines.push(format!(
                "{rel}: {:<26} max {:.3e}  rms {:.3e}  over: {:>6} px ({:>6} at the level boundary)  {}{}",
                out.name,
                s.max,
                s.rms(),
                s.over,
                boundary[k],
                s.worst(),
                if divergent[k] { "  [documented divergence]" } else { "" }
            ));
            if let Some(first) = &unexplained[k] {
                failures.push(format!(
                    "{rel}: {}: {} pixels differ from the oracle by more than {tol:e} at both levels around the footprint's (max {:.3e}); first {first}",
                    out.name,
                    s.over - boundary[k],
                    s.max
                ));
            }
            if let (n, Some(first)) = &jit_mismatch[k] {
                failures.push(format!(
                    "{rel}: {}: JIT and interpreter differ at {n} of {interp_pixels} pixels, first {first}",
                    out.name
                ));
            }
        }
    }
    println!(
        "tolerance {tol:e}; per output: max |mxjit - oracle| over pixels and channels, RMS over pixels and channels, pixels over the tolerance"
    );
    println!("at bake_pixel_quad (the asserted comparison):");
    for l in &nominal_lines {
        println!("  {l}");
    }
    if !oracle_lines.is_empty() {
        println!("at the oracle's own shading points (its rasterizer's texture coordinates and their quad differences; not asserted):");
        for l in &oracle_lines {
            println!("  {l}");
        }
    }
    for (d, name, why) in DIVERGENCES {
        println!("  divergence {d}: {name}: {why}");
    }
    println!("total {:.1} s", t_all.elapsed().as_secs_f64());
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The interpreter's pixel of output `k` at (col, row) (for failure messages).
fn interp_pixel(it: &mut Interp<'_, f32>, col: usize, row: usize, k: usize) -> Option<[f64; 4]> {
    it.eval(&ShadingContext::bake_pixel_quad(col, row, SIZE, SIZE))
        .get(k)
        .and_then(|v| v.bake_rgba())
}

/// One output's comparison with the oracle over the compared pixels of a bake.
struct OutputCmp {
    name: String,
    stats: Stats,
    /// Pixels compared and left out.
    compared: usize,
    left_out: usize,
    /// Compared pixels whose largest channel difference exceeds 0.1.
    over_tenth: usize,
    /// Interpreter pixels whose words differ from the JIT's, and the first of them.
    jit_mismatch: (usize, Option<String>),
}

/// Compares every output of the document `doc_path` with the oracle's bake of it in `dir`
/// at `size` x `size`: the graph is built with or without color management, the JIT
/// evaluates every pixel with `include(col, row)` at `ShadingContext::bake_pixel_quad`, and
/// the f32 interpreter those of them on the `INTERP_STRIDE` lattice, which must give the
/// JIT's words bit for bit. Returns the outputs' comparisons and the interpreter's pixels.
fn compare_document(
    store: &Arc<TextureStore>,
    doc_path: &Path,
    dir: &Path,
    size: usize,
    color_management: bool,
    tol: f64,
    include: &dyn Fn(usize, usize) -> bool,
) -> Result<(Vec<OutputCmp>, usize), String> {
    let name = doc_path.display();
    let doc = Arc::new(load_file(doc_path, &LoadOptions::default()).map_err(|e| e.to_string())?);
    let lib = Library::stdlib()
        .for_document(&doc)
        .map_err(|e| e.to_string())?;
    let g = build(
        &lib,
        &doc,
        &Request::All,
        &BuildOptions {
            color_management,
            ..Default::default()
        },
    )
    .map_err(|e| format!("{name}: {e}"))?;
    if g.outputs.is_empty() {
        return Err(format!("{name}: no outputs"));
    }
    let mut it = Interp::<f32>::with_store(&g, store).map_err(|e| format!("{name}: {e}"))?;
    let bound = mxjit::texture::bind(&g, store).map_err(|e| format!("{name}: {e}"))?;
    let cm = CompiledMaterial::compile_bound(&g, OptLevel::Speed, &bound)
        .map_err(|e| format!("{name}: {e}"))?;
    if cm.outputs().len() != g.outputs.len() {
        return Err(format!("{name}: {} output slots", cm.outputs().len()));
    }
    let slots = cm.outputs().to_vec();
    let mut golden = vec![];
    for out in &g.outputs {
        let exr = dir.join(format!("{}.exr", out.name.replace('/', "__")));
        let (w, px) = read_exr(&exr).map_err(|e| {
            format!(
                "{name}: {e} (the oracle's index: {})",
                dir.join("index.json").display()
            )
        })?;
        if w != size || px.len() != size * size {
            return Err(format!("{}: not {size} x {size}", exr.display()));
        }
        golden.push(px);
    }
    let mut res: Vec<OutputCmp> = g
        .outputs
        .iter()
        .map(|out| OutputCmp {
            name: out.name.clone(),
            stats: Stats::default(),
            compared: 0,
            left_out: 0,
            over_tenth: 0,
            jit_mismatch: (0, None),
        })
        .collect();
    let mut buf = vec![0f32; cm.lanes()];
    let mut interp_pixels = 0;
    for row in 0..size {
        for col in 0..size {
            if !include(col, row) {
                res.iter_mut().for_each(|r| r.left_out += 1);
                continue;
            }
            let ctx = ShadingContext::bake_pixel_quad(col, row, size, size);
            buf.fill(f32::from_bits(0x7fc0_dead));
            cm.eval_into(&ctx, &mut buf);
            let want = ((7 * col + 3 * row + 5 * (col / 2)) % INTERP_STRIDE == 0).then(|| {
                interp_pixels += 1;
                it.eval(&ctx)
            });
            for (k, s) in slots.iter().enumerate() {
                let got = &buf[s.offset..s.offset + s.lanes];
                let r = &mut res[k];
                if let Some(want) = &want {
                    let w = want[k].output_words();
                    let same = w.as_ref().is_some_and(|w| {
                        w.len() == got.len()
                            && w.iter().zip(got).all(|(a, b)| a.to_bits() == b.to_bits())
                    });
                    if !same {
                        r.jit_mismatch.0 += 1;
                        r.jit_mismatch.1.get_or_insert_with(|| {
                            format!("at ({col}, {row}): jit {got:?}, interpreter {w:?}")
                        });
                    }
                }
                let p = rgba(got)
                    .ok_or_else(|| format!("{name}: {}: {} lanes, no pixel", s.name, s.lanes))?;
                let reference = golden[k][row * size + col];
                r.compared += 1;
                r.stats.add(col, row, p, reference, tol);
                r.over_tenth += !within(p, reference, 0.1) as usize;
            }
        }
    }
    Ok((res, interp_pixels))
}

/// The tolerance for texture lookups against the oracle (tests/probes/tolerances.tsv: 4/255).
fn texture_tolerance() -> f64 {
    read_tolerances(&Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/probes/tolerances.tsv"))
        .get("image")
        .expect("tolerances.tsv lists image")
        .1
}

/// The hextiled document's bake size.
const HEX_SIZE: usize = 256;

#[test]
fn hextiled_matches_the_oracle_outside_seam_blocks() {
    let o = match oracle() {
        Ok(o) => o,
        Err(why) => {
            eprintln!("skipped: the reference oracle is absent: {why}");
            return;
        }
    };
    let t_all = Instant::now();
    let tol = texture_tolerance();
    let rel = "texture/hextiled";
    let doc_path = o.shared.join(format!("testsuite/stdlib/{rel}.mtlx"));
    let t0 = Instant::now();
    let (dir, fresh) = baked(&o, rel, &doc_path, HEX_SIZE, false).unwrap_or_else(|e| panic!("{e}"));
    println!(
        "{rel}: oracle bake {} ({:.1} s) in {}",
        if fresh { "made" } else { "reused" },
        t0.elapsed().as_secs_f64(),
        dir.display()
    );
    let store = TextureStore::new(StoreOptions {
        search_paths: vec![o.shared.join("testsuite")],
        ..Default::default()
    });
    assert_eq!(HEX_SIZE % 4, 0, "whole 4 x 4 blocks");
    let seams = hex_seam_blocks(HEX_SIZE);
    let include = |col: usize, row: usize| !seams[row / 4 * (HEX_SIZE / 4) + col / 4];
    let t1 = Instant::now();
    // The document's colorspace is srgb_texture for both the file and the working space.
    let (res, interp_pixels) =
        compare_document(&store, &doc_path, &dir, HEX_SIZE, false, tol, &include)
            .unwrap_or_else(|e| panic!("{e}"));
    println!(
        "{rel}: {} outputs, JIT at {HEX_SIZE} x {HEX_SIZE} pixels outside the seam blocks (interpreter at {interp_pixels} of them) {:.1} s",
        res.len(),
        t1.elapsed().as_secs_f64()
    );
    println!("tolerance {tol:e}; per output: pixels compared / left out (4 x 4 blocks across a hex-tile seam), max |mxjit - oracle| over pixels and channels, RMS, pixels over the tolerance (and over 0.1)");
    let mut failures = vec![];
    for r in &res {
        let s = &r.stats;
        let asserted = r.name.starts_with("hextiledimage");
        println!(
            "  {:<34} {:>6} / {:>5} px  max {:.3e}  rms {:.3e}  over: {:>4} px (over 0.1: {:>4})  {}{}",
            r.name,
            r.compared,
            r.left_out,
            s.max,
            s.rms(),
            s.over,
            r.over_tenth,
            s.worst(),
            if asserted { "" } else { "  [reported only]" }
        );
        // At most 0.01 % of the compared pixels over the tolerance.
        if asserted && s.over * 10_000 > r.compared {
            failures.push(format!(
                "{}: {} of {} pixels over {tol:e} (at most 0.01 % allowed); {}",
                r.name,
                s.over,
                r.compared,
                s.worst()
            ));
        }
        if r.compared < HEX_SIZE * HEX_SIZE / 2 {
            failures.push(format!(
                "{}: only {} of {} pixels compared",
                r.name,
                r.compared,
                HEX_SIZE * HEX_SIZE
            ));
        }
        if let (n, Some(first)) = &r.jit_mismatch {
            failures.push(format!(
                "{}: JIT and interpreter differ at {n} of {interp_pixels} pixels, first {first}",
                r.name
            ));
        }
    }
    println!(
        "  hextilednormalmap: reported only: it normalizes 2 c - 1 of near-0.5 texels, amplifying the texel differences"
    );
    let names: Vec<&str> = res.iter().map(|r| r.name.as_str()).collect();
    for want in [
        "hextiledimage_color4_output",
        "hextiledimage_color3_output",
        "hextilednormalmap_vector3_output",
    ] {
        if !names.contains(&want) {
            failures.push(format!("no output {want} (outputs: {names:?})"));
        }
    }
    println!("total {:.1} s", t_all.elapsed().as_secs_f64());
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The color spaces of the color-managed image test (the file input's `colorspace`).
const CM_SPACES: &[&str] = &[
    "lin_rec709",
    "gamma18",
    "gamma22",
    "gamma24",
    "acescg",
    "g22_ap1",
    "srgb_texture",
    "adobergb",
    "lin_adobergb",
    "lin_displayp3",
    "srgb_displayp3",
];

/// The color-managed image test's bake size.
const CM_SIZE: usize = 32;

/// One `<image type="color3">` of grid.png per space of [`CM_SPACES`], its file input
/// tagged with the space, in a lin_rec709 document.
fn cm_document() -> String {
    let mut s = String::from(
        "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\" colorspace=\"lin_rec709\">\n",
    );
    for name in CM_SPACES {
        s += &format!(
            "  <image name=\"img_{name}\" type=\"color3\">\n    <input name=\"file\" type=\"filename\" value=\"resources/Images/grid.png\" colorspace=\"{name}\" />\n  </image>\n  <output name=\"out_{name}\" type=\"color3\" nodename=\"img_{name}\" />\n"
        );
    }
    s + "</materialx>\n"
}

#[test]
fn color_managed_images_match_the_oracle_with_its_cms() {
    let o = match oracle() {
        Ok(o) => o,
        Err(why) => {
            eprintln!("skipped: the reference oracle is absent: {why}");
            return;
        }
    };
    let t_all = Instant::now();
    let tol = texture_tolerance();
    let folder = o.cache.join("cms");
    let doc_path = folder.join("color_managed_images.mtlx");
    let text = cm_document();
    // Written only when it changes, so that its time stamp keeps the bake fresh.
    if std::fs::read_to_string(&doc_path).ok().as_deref() != Some(text.as_str()) {
        std::fs::create_dir_all(&folder).unwrap_or_else(|e| panic!("{}: {e}", folder.display()));
        std::fs::write(&doc_path, &text).unwrap_or_else(|e| panic!("{}: {e}", doc_path.display()));
    }
    let t0 = Instant::now();
    let (dir, fresh) = baked(&o, "cms", &doc_path, CM_SIZE, true).unwrap_or_else(|e| panic!("{e}"));
    println!(
        "color-managed images: oracle bake with the DefaultColorManagementSystem {} ({:.1} s) in {}",
        if fresh { "made" } else { "reused" },
        t0.elapsed().as_secs_f64(),
        dir.display()
    );
    let store = TextureStore::new(StoreOptions {
        search_paths: vec![o.shared.join("testsuite")],
        ..Default::default()
    });
    let (res, interp_pixels) =
        compare_document(&store, &doc_path, &dir, CM_SIZE, true, tol, &|_, _| true)
            .unwrap_or_else(|e| panic!("{e}"));
    println!("tolerance {tol:e} at every pixel; per output: max |mxjit - oracle| over pixels and channels, RMS, pixels over the tolerance (interpreter at {interp_pixels} pixels)");
    let mut failures = vec![];
    for r in &res {
        let s = &r.stats;
        println!(
            "  {:<20} max {:.3e}  rms {:.3e}  over: {:>3} px  {}",
            r.name,
            s.max,
            s.rms(),
            s.over,
            s.worst()
        );
        if s.over > 0 || r.compared != CM_SIZE * CM_SIZE {
            failures.push(format!(
                "{}: {} of {} pixels over {tol:e}; {}",
                r.name,
                s.over,
                r.compared,
                s.worst()
            ));
        }
        if let (n, Some(first)) = &r.jit_mismatch {
            failures.push(format!(
                "{}: JIT and interpreter differ at {n} of {interp_pixels} pixels, first {first}",
                r.name
            ));
        }
    }
    for name in CM_SPACES {
        if !res.iter().any(|r| r.name == format!("out_{name}")) {
            failures.push(format!("no output out_{name}"));
        }
    }
    // The oracle applied its transforms: without them every output would bake as
    // out_lin_rec709 (and the comparison above would not check them).
    let oracle_bake = |name: &str| read_exr(&dir.join(format!("out_{name}.exr"))).map(|(_, px)| px);
    if let Ok(untransformed) = oracle_bake("lin_rec709") {
        for name in &CM_SPACES[1..] {
            let Ok(px) = oracle_bake(name) else { continue };
            if px
                .iter()
                .zip(&untransformed)
                .all(|(a, b)| within(*a, *b, tol))
            {
                failures.push(format!(
                    "the oracle's out_{name} is out_lin_rec709 within {tol:e}: its color management was not applied"
                ));
            }
        }
    }
    println!("total {:.1} s", t_all.elapsed().as_secs_f64());
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
