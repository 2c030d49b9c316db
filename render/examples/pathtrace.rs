//! A CPU path tracer whose surfaces are MaterialX materials compiled by mxjit.
//!
//! ```text
//! cargo run --release --example pathtrace -- examples/scenes/spheres.scene spheres.png [SAMPLES]
//! ```
//!
//! The scene file (format: `mxjit_render::scene`) binds materials of .mtlx documents to
//! spheres, quads and OBJ meshes. Each material an object uses is compiled once
//! (`mxjit_render::bind::Materials`: one native closure per material, built with
//! `BuildOptions::shader_inputs` so that the inputs of its standard_surface, open_pbr_surface,
//! gltf_pbr or UsdPreviewSurface are its outputs) and called at every hit with a
//! `ShadingContext` filled from the hit; the renderer (`mxjit_render`: BVH, next-event
//! estimation with multiple importance sampling, Russian roulette, rayon tiles) feeds the
//! values to its own diffuse plus GGX BSDF. `mxjit render SCENE` is the same with options.

use std::path::PathBuf;
use std::process::ExitCode;

use mxjit::library::Library;
use mxjit_render::bind::{render_file, summary_line, Engine, Materials};
use mxjit_render::RenderOptions;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (Some(scene), Some(out)) = (args.first(), args.get(1)) else {
        eprintln!("usage: pathtrace SCENE OUT.png|OUT.exr [SAMPLES]");
        return ExitCode::FAILURE;
    };
    let samples = args.get(2).and_then(|s| s.parse().ok());
    let scene = PathBuf::from(scene);
    let out_path = PathBuf::from(out);
    let mut materials = Materials::new(Library::stdlib(), Engine::Jit, vec![]);
    let opts = RenderOptions {
        samples,
        ..Default::default()
    };
    let (img, summary) = match render_file(&scene, &mut materials, &opts) {
        Ok(x) => x,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::FAILURE;
        }
    };
    let written = if out_path.extension().is_some_and(|e| e == "exr") {
        img.write_exr(&out_path)
    } else {
        img.write_png(&out_path)
    };
    if let Err(e) = written {
        eprintln!("error: {e}");
        return ExitCode::FAILURE;
    }
    println!(
        "{} x {}, {} spp, {:.2} s: {}",
        img.width,
        img.height,
        img.stats.samples_per_pixel,
        img.stats.wall_time.as_secs_f64(),
        out_path.display()
    );
    println!("{}", summary_line(&summary, &img.stats));
    ExitCode::SUCCESS
}
