//! The embedded interfaces of the pbr surface shaders (`src/library/pbr.rs`):
//! `standard_surface` (1.0.1 and 1.0.0), `open_pbr_surface`, `gltf_pbr`, `UsdPreviewSurface`.
//!
//! * Without ../shared: the nodedefs are in `Library::stdlib()`, opaque, well formed; a
//!   small document per shader (a constant node and a nodegraph output feeding the shader, a
//!   `surfacematerial` on it) checks, builds and compiles with the stdlib alone, and its IR
//!   holds an `Expr::Opaque` node for the shader whose argument names are the nodedef's
//!   inputs, unconnected geometric inputs reading the shading context.
//! * With ../shared (skipped with a message when absent): the reference's nodedefs of the
//!   four shaders, read with the project's own loader (`front::load_file`,
//!   `Library::for_document`, which also applies `inherit`), equal the embedded ones: node,
//!   nodegroup, version, inputs in order with types, defaults, `uniform`, `defaultgeomprop`,
//!   `enum`/`enumvalues`, and outputs. UI metadata is not embedded and not compared.
//! * Every example material and every reference testsuite document that uses one of the
//!   shaders still checks.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use mxjit::front::{self, LoadOptions};
use mxjit::ir::{self, Expr, Geom, Graph, Request, Space};
use mxjit::library::nodedef::{DefOrigin, NodeDef, PortDef};
use mxjit::library::{Impl, Library};
use mxjit::types::{Type, Value};

/// (nodedef, node, reference file).
const SHADERS: [(&str, &str, &str); 5] = [
    (
        "ND_standard_surface_surfaceshader",
        "standard_surface",
        "standard_surface.mtlx",
    ),
    (
        "ND_standard_surface_surfaceshader_100",
        "standard_surface",
        "standard_surface.mtlx",
    ),
    (
        "ND_open_pbr_surface_surfaceshader",
        "open_pbr_surface",
        "open_pbr_surface.mtlx",
    ),
    ("ND_gltf_pbr_surfaceshader", "gltf_pbr", "gltf_pbr.mtlx"),
    (
        "ND_UsdPreviewSurface_surfaceshader",
        "UsdPreviewSurface",
        "usd_preview_surface.mtlx",
    ),
];

fn shared() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared")
}

fn nodedef<'l>(lib: &'l Library, name: &str) -> &'l Arc<NodeDef> {
    let id = lib
        .by_name(name)
        .unwrap_or_else(|| panic!("{name} is not in the library"));
    lib.get(id)
}

// ------------------------------------------------------------------------------------------
// Without ../shared
// ------------------------------------------------------------------------------------------

#[test]
fn the_embedded_shaders_are_opaque_and_well_formed() {
    let lib = Library::stdlib();
    for (name, node, _) in SHADERS {
        let id = lib
            .by_name(name)
            .unwrap_or_else(|| panic!("{name} missing"));
        let nd = lib.get(id);
        assert_eq!(nd.node, node, "{name}");
        assert_eq!(nd.nodegroup, "pbr", "{name}");
        assert_eq!(nd.origin, DefOrigin::Pbr, "{name}");
        assert!(
            matches!(lib.implementation(id), Some(Impl::Opaque)),
            "{name} is not opaque"
        );
        assert_eq!(nd.outputs.len(), 1, "{name}");
        assert_eq!(nd.outputs[0].name, "out", "{name}");
        assert_eq!(nd.outputs[0].ty, Type::SurfaceShader, "{name}");
        assert_eq!(nd.ty(), Type::SurfaceShader, "{name}");
        assert!(nd.version.is_some(), "{name} has no version");
        assert!(nd.inputs.len() >= 15, "{name}: {} inputs", nd.inputs.len());
        let mut seen = std::collections::HashSet::new();
        for p in &nd.inputs {
            let at = format!("{name}.{}", p.name);
            assert!(seen.insert(p.name.as_str()), "{at} twice");
            if let Some(v) = &p.value {
                assert_eq!(v.ty(), p.ty, "{at}: default of the wrong type");
            }
            if let Some(g) = &p.defaultgeomprop {
                assert!(
                    lib.geompropdefs.contains_key(g),
                    "{at}: unknown geomprop {g}"
                );
                assert!(p.value.is_none(), "{at}: a value and a defaultgeomprop");
            }
            assert!(
                p.value.is_some()
                    || p.defaultgeomprop.is_some()
                    || p.name == "attenuation_distance",
                "{at} has no default"
            );
        }
    }
    // Resolution order: the default version of standard_surface first.
    let names: Vec<&str> = lib
        .by_category("standard_surface")
        .iter()
        .map(|id| lib.get(*id).name.as_str())
        .collect();
    assert_eq!(
        names,
        [
            "ND_standard_surface_surfaceshader",
            "ND_standard_surface_surfaceshader_100"
        ]
    );
    let v101 = nodedef(&lib, "ND_standard_surface_surfaceshader");
    let v100 = nodedef(&lib, "ND_standard_surface_surfaceshader_100");
    assert_eq!(v101.version.as_deref(), Some("1.0.1"));
    assert!(v101.isdefaultversion);
    assert_eq!(v100.version.as_deref(), Some("1.0.0"));
    assert!(!v100.isdefaultversion);
    // 1.0.1 differs from 1.0.0 only in the base defaults.
    let differing: Vec<&str> = v101
        .inputs
        .iter()
        .zip(&v100.inputs)
        .filter(|(a, b)| a != b)
        .map(|(a, _)| a.name.as_str())
        .collect();
    assert_eq!(v101.inputs.len(), v100.inputs.len());
    assert_eq!(differing, ["base", "base_color"]);
    let base = v101.input("base").unwrap();
    assert_eq!(base.value, Some(Value::Floats(Type::Float, vec![1.0])));
    let normal = v101.input("normal").unwrap();
    assert_eq!(normal.ty, Type::Vector3);
    assert_eq!(normal.defaultgeomprop.as_deref(), Some("Nworld"));
    let tangent = v101.input("tangent").unwrap();
    assert_eq!(tangent.defaultgeomprop.as_deref(), Some("Tworld"));

    let gltf = nodedef(&lib, "ND_gltf_pbr_surfaceshader");
    let mode = gltf.input("alpha_mode").unwrap();
    assert!(mode.uniform);
    assert_eq!(mode.ty, Type::Integer);
    assert_eq!(mode.enum_names.as_deref(), Some("OPAQUE, MASK, BLEND"));
    assert_eq!(mode.enum_values.as_deref(), Some("0, 1, 2"));
    assert!(!gltf.input("thickness").unwrap().uniform);
    let usd = nodedef(&lib, "ND_UsdPreviewSurface_surfaceshader");
    let n = usd.input("normal").unwrap();
    assert_eq!(
        n.value,
        Some(Value::Floats(Type::Vector3, vec![0.0, 0.0, 1.0]))
    );
    assert_eq!(n.defaultgeomprop, None);
}

/// One shader under test in a document: (node, nodedef, input fed by a constant node (a
/// color3), input fed by a nodegraph output (a float), an input left unconnected that
/// defaults to `Nworld`, if the shader has one).
struct Case {
    node: &'static str,
    nodedef: &'static str,
    color: &'static str,
    float: &'static str,
    normal: Option<&'static str>,
}

const CASES: [Case; 4] = [
    Case {
        node: "standard_surface",
        nodedef: "ND_standard_surface_surfaceshader",
        color: "base_color",
        float: "specular_roughness",
        normal: Some("normal"),
    },
    Case {
        node: "open_pbr_surface",
        nodedef: "ND_open_pbr_surface_surfaceshader",
        color: "base_color",
        float: "specular_roughness",
        normal: Some("geometry_normal"),
    },
    Case {
        node: "gltf_pbr",
        nodedef: "ND_gltf_pbr_surfaceshader",
        color: "base_color",
        float: "roughness",
        normal: Some("normal"),
    },
    Case {
        node: "UsdPreviewSurface",
        nodedef: "ND_UsdPreviewSurface_surfaceshader",
        color: "diffuseColor",
        float: "roughness",
        normal: None,
    },
];

fn document(c: &Case) -> String {
    format!(
        r#"<?xml version="1.0"?>
<materialx version="1.39">
  <nodegraph name="NG_rough">
    <texcoord name="uv" type="vector2" />
    <extract name="u" type="float">
      <input name="in" type="vector2" nodename="uv" />
      <input name="index" type="integer" value="0" />
    </extract>
    <multiply name="m" type="float">
      <input name="in1" type="float" nodename="u" />
      <input name="in2" type="float" value="0.5" />
    </multiply>
    <output name="out" type="float" nodename="m" />
  </nodegraph>
  <constant name="tint" type="color3">
    <input name="value" type="color3" value="0.25, 0.5, 0.75" />
  </constant>
  <{node} name="shader" type="surfaceshader">
    <input name="{color}" type="color3" nodename="tint" />
    <input name="{float}" type="float" nodegraph="NG_rough" output="out" />
  </{node}>
  <surfacematerial name="M_test" type="material">
    <input name="surfaceshader" type="surfaceshader" nodename="shader" />
  </surfacematerial>
</materialx>
"#,
        node = c.node,
        color = c.color,
        float = c.float,
    )
}

/// The opaque node of nodedef `name` in `g`: (its argument names, its argument handles).
fn opaque<'g>(g: &'g Graph, name: &str) -> (&'g [String], &'g [ir::Handle]) {
    let found: Vec<_> = g
        .nodes
        .iter()
        .filter_map(|n| match &n.expr {
            Expr::Opaque {
                nodedef,
                names,
                args,
            } if &**nodedef == name => Some((&**names, args.as_slice())),
            _ => None,
        })
        .collect();
    assert_eq!(found.len(), 1, "{name}: {} opaque nodes", found.len());
    found[0]
}

#[test]
fn documents_using_the_shaders_build_with_the_stdlib_alone() {
    let stdlib = Library::stdlib();
    let opts = LoadOptions::default();
    let tmp = std::env::temp_dir().join(format!("mxjit_pbr_interfaces_{}", std::process::id()));
    std::fs::create_dir_all(&tmp).unwrap();
    for c in &CASES {
        let text = document(c);
        let doc = Arc::new(front::load_str(&text, &format!("{}.mtlx", c.node), &opts).unwrap());
        let lib = stdlib.for_document(&doc).unwrap();
        let nd = nodedef(&lib, c.nodedef).clone();

        // The resolver picks the embedded nodedef.
        let table = mxjit::resolve::resolve_table(&lib, &doc);
        let row = table
            .iter()
            .find(|r| r.0 == "shader")
            .unwrap_or_else(|| panic!("{}: no row for the shader in {table:?}", c.node));
        assert_eq!(row.3.as_deref(), Some(c.nodedef), "{}", c.node);

        // `mxjit check` (the command line's path through a file).
        let file = tmp.join(format!("{}.mtlx", c.node));
        std::fs::write(&file, &text).unwrap();
        mxjit::check(&file, &stdlib, &opts)
            .unwrap_or_else(|e| panic!("{}: check failed: {e}", c.node));

        for fold in [true, false] {
            let bo = ir::BuildOptions {
                fold,
                ..Default::default()
            };
            let g = ir::build(&lib, &doc, &Request::Paths(vec!["M_test".into()]), &bo)
                .unwrap_or_else(|e| panic!("{} (fold {fold}): {e}", c.node));
            assert_eq!(g.outputs.len(), 1);
            assert_eq!(g.outputs[0].ty, Type::Material);
            let (names, args) = opaque(&g, c.nodedef);
            let want: Vec<&str> = nd.inputs.iter().map(|p| p.name.as_str()).collect();
            let got: Vec<&str> = names.iter().map(|s| s.as_str()).collect();
            assert_eq!(got, want, "{}: opaque argument names", c.node);
            assert_eq!(args.len(), names.len(), "{}", c.node);
            let arg = |input: &str| {
                let i = names.iter().position(|n| n == input).unwrap();
                g.node(args[i])
            };
            // Argument types are the input types.
            for (p, a) in nd.inputs.iter().zip(args) {
                assert_eq!(g.node(*a).ty, p.ty, "{}.{}", c.node, p.name);
            }
            // The constant node's value reaches the shader (folded or through the constant).
            let color = arg(c.color);
            if fold {
                match &color.expr {
                    Expr::Const(v) => assert_eq!(
                        v,
                        &Value::Floats(Type::Color3, vec![0.25, 0.5, 0.75]),
                        "{}",
                        c.node
                    ),
                    e => panic!("{}: {} is {e:?}", c.node, c.color),
                }
            }
            // The nodegraph output varies with the texture coordinates: not a constant.
            let rough = arg(c.float);
            assert!(
                !matches!(rough.expr, Expr::Const(_)),
                "{}: {} folded to {:?}",
                c.node,
                c.float,
                rough.expr
            );
            // An unconnected input takes its nodedef default.
            let unconnected = nd
                .inputs
                .iter()
                .find(|p| p.ty == Type::Float && p.name != c.float && p.value.is_some())
                .unwrap();
            if fold {
                match &arg(&unconnected.name).expr {
                    Expr::Const(v) => assert_eq!(Some(v), unconnected.value.as_ref()),
                    e => panic!("{}: {} is {e:?}", c.node, unconnected.name),
                }
            }
            // `defaultgeomprop="Nworld"` reads the world-space normal.
            if let Some(n) = c.normal {
                assert!(
                    matches!(arg(n).expr, Expr::Geom(Geom::Normal(Space::World))),
                    "{}: {n} is {:?}",
                    c.node,
                    arg(n).expr
                );
            }
        }

        // And it compiles.
        let compiled = mxjit::compile(&doc, &lib, &["M_test"], &Default::default())
            .unwrap_or_else(|e| panic!("{}: compile: {e}", c.node));
        assert_eq!(compiled.len(), 1);
    }
    std::fs::remove_dir_all(&tmp).ok();
}

#[test]
fn the_version_attribute_picks_the_standard_surface_variant() {
    let text = r#"<?xml version="1.0"?>
<materialx version="1.39">
  <standard_surface name="new" type="surfaceshader" />
  <standard_surface name="old" type="surfaceshader" version="1.0.0" />
  <standard_surface name="named" type="surfaceshader" nodedef="ND_standard_surface_surfaceshader_100" />
  <surfacematerial name="M_new" type="material">
    <input name="surfaceshader" type="surfaceshader" nodename="new" />
  </surfacematerial>
  <surfacematerial name="M_old" type="material">
    <input name="surfaceshader" type="surfaceshader" nodename="old" />
  </surfacematerial>
</materialx>
"#;
    let doc = Arc::new(front::load_str(text, "versions.mtlx", &Default::default()).unwrap());
    let lib = Library::stdlib().for_document(&doc).unwrap();
    let table = mxjit::resolve::resolve_table(&lib, &doc);
    let chosen = |path: &str| {
        table
            .iter()
            .find(|r| r.0 == path)
            .and_then(|r| r.3.clone())
            .unwrap_or_else(|| panic!("{path} unresolved in {table:?}"))
    };
    assert_eq!(chosen("new"), "ND_standard_surface_surfaceshader");
    assert_eq!(chosen("old"), "ND_standard_surface_surfaceshader_100");
    assert_eq!(chosen("named"), "ND_standard_surface_surfaceshader_100");
    for (m, nd, base) in [
        ("M_new", "ND_standard_surface_surfaceshader", 1.0),
        ("M_old", "ND_standard_surface_surfaceshader_100", 0.8),
    ] {
        let g = ir::build(
            &lib,
            &doc,
            &Request::Paths(vec![m.into()]),
            &Default::default(),
        )
        .unwrap_or_else(|e| panic!("{m}: {e}"));
        let (names, args) = opaque(&g, nd);
        let i = names.iter().position(|n| n == "base").unwrap();
        match &g.node(args[i]).expr {
            Expr::Const(v) => assert_eq!(v, &Value::Floats(Type::Float, vec![base]), "{m}"),
            e => panic!("{m}: base is {e:?}"),
        }
    }
}

// ------------------------------------------------------------------------------------------
// Against the reference (../shared)
// ------------------------------------------------------------------------------------------

/// The interface attributes of a port, as text, one difference per field.
fn compare_ports(what: &str, ours: &[PortDef], theirs: &[PortDef], diffs: &mut Vec<String>) {
    let names = |ps: &[PortDef]| ps.iter().map(|p| p.name.clone()).collect::<Vec<_>>();
    if names(ours) != names(theirs) {
        diffs.push(format!(
            "{what}s are {:?} here, {:?} in the reference",
            names(ours),
            names(theirs)
        ));
        return;
    }
    for (a, b) in ours.iter().zip(theirs) {
        let mut field = |f: &str, x: String, y: String| {
            if x != y {
                diffs.push(format!(
                    "{what} '{}': {f} is {x} here, {y} in the reference",
                    a.name
                ));
            }
        };
        field("type", a.ty.to_string(), b.ty.to_string());
        field("value", format!("{:?}", a.value), format!("{:?}", b.value));
        field("uniform", a.uniform.to_string(), b.uniform.to_string());
        field(
            "defaultgeomprop",
            format!("{:?}", a.defaultgeomprop),
            format!("{:?}", b.defaultgeomprop),
        );
        field(
            "defaultinput",
            format!("{:?}", a.defaultinput),
            format!("{:?}", b.defaultinput),
        );
        field(
            "enum",
            format!("{:?}", a.enum_names),
            format!("{:?}", b.enum_names),
        );
        field(
            "enumvalues",
            format!("{:?}", a.enum_values),
            format!("{:?}", b.enum_values),
        );
        field(
            "unittype",
            format!("{:?}", a.unittype),
            format!("{:?}", b.unittype),
        );
        field("unit", format!("{:?}", a.unit), format!("{:?}", b.unit));
        field(
            "colorspace",
            format!("{:?}", a.colorspace),
            format!("{:?}", b.colorspace),
        );
        // What the embedded interface leaves out must be UI metadata only.
        for (k, _) in &b.meta {
            let ui = k.starts_with("ui") || matches!(k.as_str(), "doc" | "hint");
            if !ui {
                diffs.push(format!(
                    "{what} '{}': reference attribute {k} is not embedded",
                    a.name
                ));
            }
        }
    }
}

fn compare_nodedef(ours: &NodeDef, theirs: &NodeDef) -> Vec<String> {
    let mut diffs = vec![];
    let mut field = |f: &str, x: String, y: String| {
        if x != y {
            diffs.push(format!("{f} is {x} here, {y} in the reference"));
        }
    };
    field("node", ours.node.clone(), theirs.node.clone());
    field(
        "nodegroup",
        ours.nodegroup.clone(),
        theirs.nodegroup.clone(),
    );
    field(
        "version",
        format!("{:?}", ours.version),
        format!("{:?}", theirs.version),
    );
    field(
        "isdefaultversion",
        ours.isdefaultversion.to_string(),
        theirs.isdefaultversion.to_string(),
    );
    field(
        "target",
        format!("{:?}", ours.target),
        format!("{:?}", theirs.target),
    );
    compare_ports("input", &ours.inputs, &theirs.inputs, &mut diffs);
    compare_ports("output", &ours.outputs, &theirs.outputs, &mut diffs);
    for (k, v) in &theirs.meta {
        let ui = k.starts_with("ui") || k == "doc";
        if !ui {
            diffs.push(format!(
                "nodedef attribute {k}=\"{v}\" of the reference is not embedded"
            ));
        }
    }
    diffs
}

#[test]
fn embedded_interfaces_match_the_reference() {
    let dir = shared().join("reference/pbr");
    if !dir.is_dir() {
        println!(
            "skipped: ../shared not present ({} is not a directory)",
            dir.display()
        );
        return;
    }
    let ours = Library::stdlib();
    let opts = LoadOptions::default();
    let mut files: Vec<&str> = SHADERS.iter().map(|s| s.2).collect();
    files.dedup();
    let mut diffs = vec![];
    let mut compared = 0;
    for file in files {
        let doc = Arc::new(front::load_file(&dir.join(file), &opts).unwrap());
        // The project's loader, with `inherit` applied (standard_surface 1.0.1 inherits the
        // 1.0.0 inputs).
        let theirs = Library::default().for_document(&doc).unwrap();
        // Every surface shader of the file is embedded.
        for nd in theirs.nodedefs() {
            let shader = nd.outputs.iter().any(|o| o.ty == Type::SurfaceShader);
            if shader && !SHADERS.iter().any(|s| s.0 == nd.name) {
                diffs.push(format!("{file}: {} is not embedded", nd.name));
            }
        }
        for (name, _, _) in SHADERS.iter().filter(|s| s.2 == file) {
            let Some(t) = theirs.by_name(name) else {
                diffs.push(format!("{file}: the reference has no {name}"));
                continue;
            };
            let t = theirs.get(t);
            assert!(
                !t.meta.iter().any(|(k, _)| k == "inherit"),
                "{name}: inherit not applied"
            );
            for d in compare_nodedef(nodedef(&ours, name), t) {
                diffs.push(format!("{name}: {d}"));
            }
            compared += 1;
        }
    }
    for d in &diffs {
        println!("{d}");
    }
    println!(
        "{compared} nodedefs compared with the reference, {} differences",
        diffs.len()
    );
    assert_eq!(compared, SHADERS.len());
    assert!(
        diffs.is_empty(),
        "the embedded interfaces differ (see above)"
    );

    // With `--library reference/pbr` the embedded definitions stay first and opaque.
    let mut lib = Library::stdlib();
    lib.add_folder(&dir, &opts).unwrap();
    for (name, _, _) in SHADERS {
        let id = lib.by_name(name).unwrap();
        assert_eq!(lib.get(id).origin, DefOrigin::Pbr, "{name}");
        assert!(
            matches!(lib.implementation(id), Some(Impl::Opaque)),
            "{name}"
        );
    }
}

// ------------------------------------------------------------------------------------------
// Documents that use the shaders
// ------------------------------------------------------------------------------------------

fn uses_a_shader(text: &str) -> bool {
    CASES
        .iter()
        .any(|c| text.contains(&format!("<{} ", c.node)))
}

#[test]
fn example_materials_using_the_shaders_still_check() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/materials");
    let Ok(entries) = std::fs::read_dir(&dir) else {
        println!("no examples/materials");
        return;
    };
    let lib = Library::stdlib();
    let mut checked = 0;
    for e in entries {
        let p = e.unwrap().path();
        if p.extension().is_none_or(|x| x != "mtlx") {
            continue;
        }
        let text = std::fs::read_to_string(&p).unwrap();
        if !uses_a_shader(&text) {
            continue;
        }
        mxjit::check(&p, &lib, &LoadOptions::default())
            .unwrap_or_else(|e| panic!("{}: {e}", p.display()));
        checked += 1;
    }
    println!("{checked} example materials use a pbr shader and check with the stdlib alone");
}

#[test]
fn testsuite_documents_using_the_shaders_still_check() {
    let suite = shared().join("testsuite/stdlib");
    let pbr_dir = shared().join("reference/pbr");
    if !suite.is_dir() || !pbr_dir.is_dir() {
        println!(
            "skipped: ../shared not present (needs {} and {})",
            suite.display(),
            pbr_dir.display()
        );
        return;
    }
    let opts = LoadOptions::default();
    let stdlib = Library::stdlib();
    let mut with_pbr = Library::stdlib();
    with_pbr.add_folder(&pbr_dir, &opts).unwrap();
    let files = front::mtlx_files(&suite).unwrap();
    let (mut alone, mut needs_pbr, mut failures) = (0, vec![], vec![]);
    for f in &files {
        let text = std::fs::read_to_string(f).unwrap();
        if !uses_a_shader(&text) {
            continue;
        }
        let rel = f.strip_prefix(&suite).unwrap().display().to_string();
        match mxjit::check(f, &stdlib, &opts) {
            Ok(_) => alone += 1,
            Err(e) => match mxjit::check(f, &with_pbr, &opts) {
                Ok(_) => needs_pbr.push(format!("{rel}: {e}")),
                Err(e) => failures.push(format!("{rel}: {e}")),
            },
        }
    }
    for n in &needs_pbr {
        println!("needs --library reference/pbr: {n}");
    }
    println!(
        "{} testsuite documents use a pbr shader: {alone} check with the stdlib alone, {} more with --library reference/pbr, {} fail",
        alone + needs_pbr.len() + failures.len(),
        needs_pbr.len(),
        failures.len()
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert!(alone > 0, "no testsuite document uses the shaders");
}
