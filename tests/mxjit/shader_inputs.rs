//! `BuildOptions::shader_inputs`: a material whose surface shader is opaque (the embedded
//! pbr interfaces) hands the shader's evaluated inputs to the host as outputs named
//! `<material>/<input>`, with the nodedef's defaults and geometric properties for the inputs
//! the document leaves out; the JIT and the interpreter agree on them.

use std::sync::Arc;

use mxjit::codegen::{CompiledMaterial, OptLevel};
use mxjit::front::load_str;
use mxjit::interp::Interp;
use mxjit::ir::{build, BuildOptions, Request};
use mxjit::library::Library;
use mxjit::types::Value;
use mxjit_runtime::ShadingContext;

const DOC: &str = r#"<?xml version="1.0"?>
<materialx version="1.39">
  <constant name="tint" type="color3"><input name="value" type="color3" value="0.25, 0.5, 0.75" /></constant>
  <standard_surface name="SR" type="surfaceshader">
    <input name="base_color" type="color3" nodename="tint" />
    <input name="metalness" type="float" value="0.7" />
  </standard_surface>
  <surfacematerial name="M" type="material">
    <input name="surfaceshader" type="surfaceshader" nodename="SR" />
  </surfacematerial>
  <constant name="unused" type="float"><input name="value" type="float" value="3" /></constant>
</materialx>
"#;

fn graph(shader_inputs: bool) -> mxjit::ir::Graph {
    let doc = Arc::new(load_str(DOC, "t.mtlx", &Default::default()).unwrap());
    let lib = Library::stdlib().for_document(&doc).unwrap();
    let opts = BuildOptions {
        shader_inputs,
        ..Default::default()
    };
    build(&lib, &doc, &Request::Paths(vec!["M".into()]), &opts).unwrap()
}

fn value(vals: &[Option<Value>], g: &mxjit::ir::Graph, name: &str) -> Vec<f32> {
    let k = g
        .outputs
        .iter()
        .position(|o| o.name == name)
        .unwrap_or_else(|| panic!("no output {name}"));
    match &vals[k] {
        Some(Value::Floats(_, l)) => l.clone(),
        other => panic!("{name}: {other:?}"),
    }
}

#[test]
fn the_shader_inputs_are_outputs_with_defaults_and_geometry() {
    let plain = graph(false);
    assert_eq!(
        plain.outputs.len(),
        1,
        "only the material without the option"
    );
    let g = graph(true);
    let names: Vec<&str> = g.outputs.iter().map(|o| o.name.as_str()).collect();
    assert_eq!(names[0], "M");
    for n in [
        "M/base_color",
        "M/metalness",
        "M/specular_roughness",
        "M/normal",
        "M/opacity",
    ] {
        assert!(names.contains(&n), "{n} missing from {names:?}");
    }
    // Closures and strings are not handed over; every output has lanes.
    assert!(g.outputs[1..].iter().all(|o| o.ty.lanes().is_some()
        || o.ty == mxjit::types::Type::Integer
        || o.ty == mxjit::types::Type::Boolean));
    let ctx = ShadingContext {
        normal_world: [0.0, 1.0, 0.0],
        ..ShadingContext::default()
    };
    let cm = CompiledMaterial::compile(&g, OptLevel::Speed).unwrap();
    let jit = cm.eval(&ctx);
    assert_eq!(value(&jit, &g, "M/base_color"), vec![0.25, 0.5, 0.75]);
    assert_eq!(value(&jit, &g, "M/metalness"), vec![0.7]);
    // The nodedef's defaults and its Nworld geometric property.
    assert_eq!(value(&jit, &g, "M/specular_roughness"), vec![0.2]);
    assert_eq!(value(&jit, &g, "M/normal"), vec![0.0, 1.0, 0.0]);
    assert_eq!(value(&jit, &g, "M/opacity"), vec![1.0, 1.0, 1.0]);
    // The interpreter gives the same values.
    let mut it = Interp::<f32>::new(&g).unwrap();
    let iv: Vec<Option<Value>> = it
        .eval(&ctx)
        .iter()
        .zip(&g.outputs)
        .map(|(v, o)| v.to_value(&o.ty))
        .collect();
    for (k, o) in g.outputs.iter().enumerate().skip(1) {
        assert_eq!(iv[k], jit[k], "{}", o.name);
    }
    // The unused constant is not in the graph.
    assert!(g.nodes.iter().all(|n| !n.name.contains("unused")));
}
