//! The path tracer with mxjit materials (`mxjit_render::bind`): a small scene against its
//! committed image, the JIT's render against the interpreter's, and a scene that binds 2 of
//! the 20 materials of examples/scenes/materials.mtlx compiling and decoding only theirs.
//!
//! The committed image (tests/data/render/small.png, 64 x 64, 4 samples, seed 7) is written
//! by this test when `MXJIT_UPDATE_RENDER=1` is set. The comparison allows 8-bit sRGB
//! channels to differ by at most 3 levels, in at most 0.5 % of the channels (the renderer's
//! own math calls the host's libm, whose last bits may differ between platforms), and by
//! 0.5 levels on average.

use std::path::{Path, PathBuf};

use mxjit::library::Library;
use mxjit_render::bind::{Engine, Materials};
use mxjit_render::{load_scene_str, render, RenderOptions, RenderOutput};

fn root() -> PathBuf {
    PathBuf::from(crate::ROOT)
}

/// A scene over the material library, at `size` x `size` pixels.
fn scene_text(size: usize, samples: u32, materials: &[(&str, &str)], objects: &str) -> String {
    let mut s = format!(
        "camera position 0 1.4 4.2  look_at 0 0.5 0  fov 36  width {size}  height {size}\n\
         samples {samples}\nseed 7\nmax_depth 4\nenvironment color 0.5 0.5 0.55\n\
         light quad size 2 2 radiance 5 5 5 rotate 1 0 0 90 translate -1 3.5 1\n"
    );
    for (name, m) in materials {
        s.push_str(&format!("material {name} materials.mtlx {m}\n"));
    }
    s.push_str(objects);
    s
}

fn render_with(text: &str, engine: Engine) -> (RenderOutput, mxjit_render::bind::Summary) {
    render_opts(text, engine, false)
}

fn render_opts(
    text: &str,
    engine: Engine,
    per_hit_shading: bool,
) -> (RenderOutput, mxjit_render::bind::Summary) {
    let path = root().join("examples/scenes/test.scene");
    let mut mats = Materials::new(Library::stdlib(), engine, vec![]);
    let scene = load_scene_str(text, &path, &mut |doc: &Path, name: &str| {
        mats.load(doc, name)
    })
    .unwrap_or_else(|e| panic!("{e}"));
    let out = render(
        &scene,
        &RenderOptions {
            threads: Some(2),
            per_hit_shading,
            ..Default::default()
        },
    );
    (out, mats.summary())
}

const SMALL_OBJECTS: &str = "quad material floor size 6 6 rotate 1 0 0 -90\n\
    sphere material marble radius 0.45 translate -0.55 0.45 0\n\
    sphere material gold radius 0.45 translate 0.55 0.45 0\n";

fn small(size: usize, samples: u32) -> String {
    scene_text(
        size,
        samples,
        &[
            ("floor", "M_checker_pbr"),
            ("marble", "M_marble_pbr"),
            ("gold", "M_gold"),
        ],
        SMALL_OBJECTS,
    )
}

#[test]
fn a_small_scene_matches_its_committed_image() {
    let (out, summary) = render_with(&small(64, 4), Engine::Jit);
    assert_eq!(summary.materials_compiled, 3);
    assert_eq!(out.stats.nonfinite_samples, 0);
    let got = out.to_srgb8();
    let file = root().join("render/tests/data/small.png");
    if std::env::var_os("MXJIT_UPDATE_RENDER").is_some() {
        std::fs::create_dir_all(file.parent().unwrap()).unwrap();
        out.write_png(&file).unwrap();
    }
    let want = image::open(&file)
        .unwrap_or_else(|e| panic!("{}: {e} (MXJIT_UPDATE_RENDER=1 writes it)", file.display()))
        .to_rgb8();
    assert_eq!((want.width(), want.height()), (64, 64));
    let want = want.into_raw();
    assert_eq!(want.len(), got.len());
    let diffs: Vec<i32> = got
        .iter()
        .zip(&want)
        .map(|(a, b)| (*a as i32 - *b as i32).abs())
        .collect();
    let over = diffs.iter().filter(|d| **d > 3).count();
    let mean = diffs.iter().sum::<i32>() as f64 / diffs.len() as f64;
    println!(
        "small render against the committed image: mean {mean:.3} levels, max {}, {over} channels over 3",
        diffs.iter().max().unwrap()
    );
    assert!(
        over * 200 <= diffs.len(),
        "{over} channels differ by more than 3 levels"
    );
    assert!(mean <= 0.5, "mean difference {mean} levels");
    // The image is not trivial: the three materials show.
    let distinct: std::collections::HashSet<&[u8]> = got.chunks(3).collect();
    assert!(distinct.len() > 500, "{} distinct colours", distinct.len());
}

#[test]
fn the_jit_and_the_interpreter_render_the_same_image() {
    let text = small(24, 2);
    let (jit, _) = render_with(&text, Engine::Jit);
    let (interp, _) = render_with(&text, Engine::Interp);
    let same = jit
        .pixels
        .iter()
        .zip(&interp.pixels)
        .all(|(a, b)| a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits()));
    assert!(same, "the JIT's and the interpreter's renders differ");
    assert_eq!(jit.stats.shade_calls, interp.stats.shade_calls);
}

/// A tile's first hits shaded together (`Shade::shade_batch`, the compiled materials' batch
/// function) give the image of every hit shaded alone, bit for bit, with as many shading
/// calls.
#[test]
fn batched_first_hits_render_the_per_hit_image() {
    let text = small(24, 2);
    let (batched, _) = render_opts(&text, Engine::Jit, false);
    let (per_hit, _) = render_opts(&text, Engine::Jit, true);
    let same = batched
        .pixels
        .iter()
        .zip(&per_hit.pixels)
        .all(|(a, b)| a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits()));
    assert!(same, "batched and per-hit shading render different images");
    assert_eq!(batched.stats.shade_calls, per_hit.stats.shade_calls);
    assert_eq!(batched.pixels.len(), 24 * 24);
}

#[test]
fn a_scene_binding_2_of_20_materials_compiles_2_and_decodes_only_their_textures() {
    let text = scene_text(
        16,
        1,
        &[
            ("paper", "M_colorcorrect_pbr"),
            ("blue", "M_blue"),
            ("spare", "M_hextiled_pbr"),
        ],
        "quad material paper size 6 6 rotate 1 0 0 -90\n\
         sphere material blue radius 0.6 translate 0 0.6 0\n",
    );
    let (out, s) = render_with(&text, Engine::Jit);
    println!("{}", mxjit_render::bind::summary_line(&s, &out.stats));
    assert_eq!(s.documents, 1);
    assert_eq!(s.materials_in_documents, 20);
    assert_eq!(
        s.materials_compiled, 2,
        "the declared but unused M_hextiled_pbr is not compiled"
    );
    // colorcorrect samples marbled_paper.png; hextiled's three pebble textures are not read.
    assert_eq!(s.textures_referenced, 4);
    assert_eq!(s.textures_decoded, 1);
    assert!(s.nodes_reached > 0 && s.nodes_reached < s.nodes_in_documents / 4);
    assert!(out.stats.shade_calls > 0);
}

#[test]
fn a_surface_unlit_material_renders_its_color_exactly() {
    let dir = std::env::temp_dir().join(format!("mxjit_render_unlit_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("unlit.mtlx"),
        r#"<?xml version="1.0"?>
<materialx version="1.39">
  <surface_unlit name="SR_flat" type="surfaceshader">
    <input name="emission" type="float" value="0.5" />
    <input name="emission_color" type="color3" value="0.25, 0.5, 0.75" />
  </surface_unlit>
  <surfacematerial name="M_flat" type="material">
    <input name="surfaceshader" type="surfaceshader" nodename="SR_flat" />
  </surfacematerial>
</materialx>
"#,
    )
    .unwrap();
    let text = "camera position 0 0 3 look_at 0 0 0 fov 30 width 8 height 8\n\
                samples 3\nseed 1\nenvironment color 1 1 1\n\
                light quad size 1 1 radiance 9 9 9 translate 0 0 5\n\
                material flat unlit.mtlx M_flat\n\
                quad material flat size 10 10\n";
    for engine in [Engine::Jit, Engine::Interp] {
        let mut mats = Materials::new(Library::stdlib(), engine, vec![]);
        let scene = load_scene_str(text, &dir.join("t.scene"), &mut |d: &Path, n: &str| {
            mats.load(d, n)
        })
        .unwrap();
        let out = render(&scene, &RenderOptions::default());
        // emission * emission_color, unaffected by the light and the sky.
        for p in &out.pixels {
            assert_eq!(*p, [0.125, 0.25, 0.375], "{engine:?}");
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}
