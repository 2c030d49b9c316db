//! The smallest complete use of mxjit: load a document, pick materials or outputs, compile
//! one native closure each, and evaluate it at shading points.
//!
//! ```text
//! cargo run --example jit_minimal                      # the built-in document below
//! cargo run --example jit_minimal -- DOC.mtlx [PATH]   # a file; PATH: a material or output
//! ```

use std::sync::Arc;
use std::time::Instant;

use mxjit::library::Library;
use mxjit::{front, resolve, CompileOptions, CompiledMaterial, ShadingContext};

/// A checker that darkens with a noise: a material over surface_unlit, and its pattern as a
/// separate output.
const DOC: &str = r#"<?xml version="1.0"?>
<materialx version="1.39">
  <nodegraph name="pattern">
    <texcoord name="uv" type="vector2" />
    <checkerboard name="check" type="color3">
      <input name="texcoord" type="vector2" nodename="uv" />
      <input name="uvtiling" type="vector2" value="8, 8" />
    </checkerboard>
    <position name="p" type="vector3" />
    <noise3d name="n" type="float">
      <input name="position" type="vector3" nodename="p" />
      <input name="amplitude" type="float" value="0.25" />
      <input name="pivot" type="float" value="0.75" />
    </noise3d>
    <multiply name="shade" type="color3">
      <input name="in1" type="color3" nodename="check" />
      <input name="in2" type="float" nodename="n" />
    </multiply>
    <output name="out" type="color3" nodename="shade" />
  </nodegraph>
  <surface_unlit name="unlit" type="surfaceshader">
    <input name="emission_color" type="color3" nodegraph="pattern" output="out" />
  </surface_unlit>
  <surfacematerial name="checker_mtl" type="material">
    <input name="surfaceshader" type="surfaceshader" nodename="unlit" />
  </surfacematerial>
</materialx>
"#;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    // 1. Load: the document (includes merged, older versions upgraded) and its library.
    let doc = Arc::new(match args.first() {
        Some(path) => front::load_file(path.as_ref(), &Default::default())?,
        None => front::load_str(DOC, "jit_minimal.mtlx", &Default::default())?,
    });
    let lib = Library::stdlib().for_document(&doc)?;

    // 2. Select: the paths named on the command line, or every renderable element.
    let paths: Vec<String> = match args.get(1) {
        Some(p) => vec![p.clone()],
        None => resolve::renderables(&doc)
            .into_iter()
            .map(|r| r.path)
            .collect(),
    };
    let names: Vec<&str> = paths.iter().map(String::as_str).collect();

    // 3. Compile: one closure per path, holding only the nodes that path reaches.
    let t = Instant::now();
    let compiled: Vec<CompiledMaterial> =
        mxjit::compile(&doc, &lib, &names, &CompileOptions::default())?;
    println!(
        "compiled {} closures in {:.2} ms",
        compiled.len(),
        t.elapsed().as_secs_f64() * 1e3
    );

    // 4. Evaluate: typed values at a few points, then a whole row without allocating.
    for (path, cm) in names.iter().zip(&compiled) {
        println!("{path}:");
        for slot in cm.outputs() {
            println!("  output {} ({}), {} lanes", slot.name, slot.ty, slot.lanes);
        }
        for (u, v) in [(0.06, 0.06), (0.19, 0.06), (0.5, 0.5)] {
            let ctx = ShadingContext::bake(u, v);
            println!("  at uv ({u}, {v}): {:?}", cm.eval(&ctx));
        }
        let row: Vec<ShadingContext> = (0..256)
            .map(|i| ShadingContext::bake((i as f32 + 0.5) / 256.0, 0.5))
            .collect();
        let mut out = vec![0f32; row.len() * cm.lanes()];
        let t = Instant::now();
        cm.eval_batch(&row, &mut out);
        println!(
            "  256 points in {:.1} us; lanes of the last: {:?}",
            t.elapsed().as_secs_f64() * 1e6,
            &out[out.len() - cm.lanes()..]
        );
    }

    // The closures are Send + Sync: evaluate one from several threads.
    if let Some(cm) = compiled.first() {
        std::thread::scope(|s| {
            for k in 0..2 {
                s.spawn(move || {
                    let mut buf = vec![0f32; cm.lanes()];
                    cm.eval_into(
                        &ShadingContext::bake(0.06 + 0.125 * k as f32, 0.06),
                        &mut buf,
                    );
                    println!("thread {k}: {buf:?}");
                });
            }
        });
    }
    Ok(())
}
