//! Version upgrade (`front::upgrade`): small documents of each older MaterialX version,
//! checked element by element after loading, the reference testsuite's upgrade documents
//! against the reference's node choices (skipped without ../shared), and the constructs that
//! cannot be upgraded.

use std::collections::BTreeMap;
use std::path::Path;
use std::sync::Arc;

use mxjit::diag::Error;
use mxjit::document::{Document, ElemId};
use mxjit::front::{load_file, load_str};
use mxjit::library::Library;
use mxjit::resolve;

// ------------------------------------------------------------------------------------------
// Helpers
// ------------------------------------------------------------------------------------------

fn load(text: &str) -> Document {
    match load_str(text, "upgrade.mtlx", &Default::default()) {
        Ok(d) => d,
        Err(e) => panic!("load failed:\n{e}"),
    }
}

fn load_err(text: &str) -> Error {
    match load_str(text, "upgrade.mtlx", &Default::default()) {
        Ok(d) => panic!("expected an error, got:\n{}", dump(&d)),
        Err(e) => e,
    }
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The document as indented XML (attributes in stored order), for failure messages.
fn dump(doc: &Document) -> String {
    fn walk(doc: &Document, id: ElemId, depth: usize, out: &mut String) {
        let e = doc.get(id);
        out.push_str(&"  ".repeat(depth));
        out.push('<');
        out.push_str(&e.category);
        for a in &e.attrs {
            out.push_str(&format!(" {}=\"{}\"", a.name, esc(&a.value)));
        }
        if e.children.is_empty() {
            out.push_str(" />\n");
        } else {
            out.push_str(">\n");
            for c in &e.children {
                walk(doc, *c, depth + 1, out);
            }
            out.push_str(&"  ".repeat(depth));
            out.push_str(&format!("</{}>\n", e.category));
        }
    }
    let mut out = String::new();
    walk(doc, Document::ROOT, 0, &mut out);
    out
}

/// The element at a path of names (`graph/node/input`).
fn find(doc: &Document, path: &str) -> Option<ElemId> {
    let mut cur = Document::ROOT;
    for name in path.split('/').filter(|n| !n.is_empty()) {
        cur = doc.child(cur, name)?;
    }
    Some(cur)
}

fn at(doc: &Document, path: &str) -> ElemId {
    find(doc, path).unwrap_or_else(|| panic!("no element {path} in\n{}", dump(doc)))
}

fn attr<'a>(doc: &'a Document, path: &str, name: &str) -> Option<&'a str> {
    doc.get(at(doc, path)).attr(name)
}

/// Asserts the category and attributes (name = value; `None` = absent) of an element.
#[track_caller]
fn check(doc: &Document, path: &str, category: &str, attrs: &[(&str, Option<&str>)]) {
    let id = at(doc, path);
    let e = doc.get(id);
    assert_eq!(e.category, category, "category of {path} in\n{}", dump(doc));
    for (k, v) in attrs {
        assert_eq!(e.attr(k), *v, "attribute {k} of {path} in\n{}", dump(doc));
    }
}

/// The names of an element's children, in order.
fn names(doc: &Document, path: &str) -> Vec<String> {
    let id = if path.is_empty() {
        Document::ROOT
    } else {
        at(doc, path)
    };
    doc.children(id).map(|c| doc.get(c).name.clone()).collect()
}

fn categories_in(doc: &Document) -> Vec<String> {
    doc.descendants(Document::ROOT)
        .into_iter()
        .map(|id| doc.get(id).category.clone())
        .collect()
}

// ------------------------------------------------------------------------------------------
// 1.22 – 1.26: opgraphs, shaders, materials, overrides
// ------------------------------------------------------------------------------------------

const V1_22: &str = r#"<?xml version="1.0"?>
<materialx version="1.22" require="matopgraph">
  <opgraph name="og">
    <constant name="c" type="vector">
      <parameter name="color" type="vector" value="1, 2, 3" />
    </constant>
    <constant name="f" type="float">
      <parameter name="color" type="float" value="0.25" />
    </constant>
    <output name="o" type="vector">
      <parameter name="in" type="opgraphnode" value="c" />
    </output>
    <output name="of" type="float">
      <parameter name="in" type="opgraphnode" value="f" />
    </output>
  </opgraph>
  <shader name="sh" shadertype="surface" shadername="standard_surface">
    <input name="normal" type="vector" graphname="og" graphoutput="o" />
    <input name="coat" type="float" value="0.3" />
    <parameter name="thin_walled" type="boolean" value="false" />
  </shader>
  <material name="mat">
    <shaderref name="sh" shadertype="surface" />
  </material>
  <add name="a" type="float">
    <input name="in1" type="float" graphname="og" graphoutput="of" />
  </add>
  <look name="lk">
    <assign name="mat" geom="/a" />
  </look>
</materialx>
"#;

#[test]
fn v1_22_opgraphs_shaders_and_materials() {
    let doc = load(V1_22);
    check(
        &doc,
        "",
        "materialx",
        &[("version", Some("1.39")), ("require", None)],
    );
    assert_eq!(doc.source_version, "1.22");
    // opgraph → nodegraph, vector → vector3, constant color → value, parameter → input.
    check(&doc, "og", "nodegraph", &[]);
    check(&doc, "og/c", "constant", &[("type", Some("vector3"))]);
    check(
        &doc,
        "og/c/value",
        "input",
        &[("type", Some("vector3")), ("value", Some("1, 2, 3"))],
    );
    // The opgraphnode parameter of an output is its connection.
    check(
        &doc,
        "og/o",
        "output",
        &[("type", Some("vector3")), ("nodename", Some("c"))],
    );
    assert!(names(&doc, "og/o").is_empty());
    // The shader is a node of its program, connected through the shaderref's bindings,
    // with its own values kept.
    check(
        &doc,
        "sh",
        "standard_surface",
        &[("type", Some("surfaceshader"))],
    );
    check(
        &doc,
        "sh/normal",
        "input",
        &[
            ("type", Some("vector3")),
            ("nodegraph", Some("og")),
            ("output", Some("o")),
            ("opgraph", None),
            ("graphoutput", None),
        ],
    );
    check(&doc, "sh/coat", "input", &[("value", Some("0.3"))]);
    check(
        &doc,
        "sh/thin_walled",
        "input",
        &[("type", Some("boolean")), ("value", Some("false"))],
    );
    // The material is a surfacematerial node connected to the shader node.
    check(
        &doc,
        "mat",
        "surfacematerial",
        &[("type", Some("material"))],
    );
    check(
        &doc,
        "mat/surfaceshader",
        "input",
        &[("type", Some("surfaceshader")), ("nodename", Some("sh"))],
    );
    // A graph connection on a plain node input.
    check(
        &doc,
        "a/in1",
        "input",
        &[("nodegraph", Some("og")), ("output", Some("of"))],
    );
    // assign → materialassign naming its material.
    check(
        &doc,
        "lk/mat",
        "materialassign",
        &[("material", Some("mat"))],
    );
    let cats = categories_in(&doc);
    for legacy in [
        "opgraph",
        "shader",
        "shaderref",
        "material",
        "parameter",
        "nodedef",
    ] {
        assert!(
            !cats.iter().any(|c| c == legacy),
            "{legacy} left in\n{}",
            dump(&doc)
        );
    }
}

const V1_25: &str = r#"<?xml version="1.0"?>
<materialx version="1.25">
  <shader name="ss" shadertype="surface" shaderprogram="standard_surface">
    <input name="base" type="float" value="1.0" publicname="base_public" />
    <input name="base_color" type="color3" value="0.8, 0.8, 0.8" publicname="color_public" />
    <parameter name="thin_walled" type="boolean" value="false" publicname="tw" />
    <input name="coat" type="float" value="0.1" />
  </shader>
  <material name="red">
    <shaderref name="ss" shadertype="surface" />
    <override name="color_public" type="color3" value="1, 0, 0" />
    <override name="tw" type="boolean" value="true" />
    <override name="nothing_public" type="float" value="3" />
  </material>
  <material name="plain">
    <materialinherit name="mi" material="red" />
    <shaderref name="ss" shadertype="surface" />
  </material>
  <shader name="lonely" shadertype="surface" shaderprogram="standard_surface">
    <input name="base" type="float" value="0.25" />
  </shader>
</materialx>
"#;

#[test]
fn v1_25_public_names_overrides_and_shared_shaders() {
    let doc = load(V1_25);
    // Each shaderref gives its own shader node: the second use of "ss" is "ss2".
    check(
        &doc,
        "ss",
        "standard_surface",
        &[("type", Some("surfaceshader"))],
    );
    check(
        &doc,
        "ss2",
        "standard_surface",
        &[("type", Some("surfaceshader"))],
    );
    // Overrides reach the inputs whose publicname they name; other values are the shader's.
    check(
        &doc,
        "ss/base_color",
        "input",
        &[("value", Some("1, 0, 0"))],
    );
    check(
        &doc,
        "ss/thin_walled",
        "input",
        &[("type", Some("boolean")), ("value", Some("true"))],
    );
    check(
        &doc,
        "ss/base",
        "input",
        &[("value", Some("1.0")), ("publicname", None)],
    );
    check(&doc, "ss/coat", "input", &[("value", Some("0.1"))]);
    check(
        &doc,
        "ss2/base_color",
        "input",
        &[("value", Some("0.8, 0.8, 0.8"))],
    );
    check(
        &doc,
        "ss2/thin_walled",
        "input",
        &[("value", Some("false"))],
    );
    check(
        &doc,
        "red/surfaceshader",
        "input",
        &[("nodename", Some("ss"))],
    );
    check(
        &doc,
        "plain",
        "surfacematerial",
        &[("type", Some("material")), ("inherit", Some("red"))],
    );
    check(
        &doc,
        "plain/surfaceshader",
        "input",
        &[("nodename", Some("ss2"))],
    );
    assert!(names(&doc, "red").iter().all(|n| n == "surfaceshader"));
    // A shader no material uses is a shader node of its own.
    check(
        &doc,
        "lonely",
        "standard_surface",
        &[("type", Some("surfaceshader"))],
    );
    check(&doc, "lonely/base", "input", &[("value", Some("0.25"))]);
    assert!(find(&doc, "lonely/out").is_none());
}

#[test]
fn v1_34_to_1_36_types_defaults_tokens_inheritance() {
    let doc = load(
        r#"<?xml version="1.0"?>
<materialx version="1.34">
  <nodedef name="ND_foo" node="foo" type="color3" defaultinput="a">
    <input name="a" type="color3" default="0.1, 0.2, 0.3" />
    <parameter name="m" type="matrix" value="1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1" />
  </nodedef>
  <image name="im" type="color3">
    <parameter name="file" type="filename" value="tex.%UDIM.png" />
  </image>
  <image name="im2" type="color3">
    <parameter name="file" type="filename" value="tex.%UVTILE.png" />
  </image>
  <geominfo name="gi" geom="/a">
    <geomattr name="g" type="geomname" value="*" />
  </geominfo>
  <look name="base" />
  <look name="derived">
    <lookinherit name="li" look="base" />
    <materialassign name="m1" geom="/a" />
  </look>
</materialx>
"#,
    );
    check(
        &doc,
        "ND_foo",
        "nodedef",
        &[("type", None), ("defaultinput", None)],
    );
    check(
        &doc,
        "ND_foo/out",
        "output",
        &[("type", Some("color3")), ("defaultinput", Some("a"))],
    );
    check(
        &doc,
        "ND_foo/a",
        "input",
        &[("value", Some("0.1, 0.2, 0.3")), ("default", None)],
    );
    check(
        &doc,
        "ND_foo/m",
        "input",
        &[("type", Some("matrix44")), ("uniform", Some("true"))],
    );
    check(
        &doc,
        "im/file",
        "input",
        &[("value", Some("tex.<UDIM>.png"))],
    );
    check(
        &doc,
        "im2/file",
        "input",
        &[("value", Some("tex.<UVTILE>.png"))],
    );
    check(&doc, "gi/g", "geomprop", &[("value", Some("/"))]);
    check(&doc, "derived", "look", &[("inherit", Some("base"))]);
    assert!(find(&doc, "derived/li").is_none());
    check(
        &doc,
        "derived/m1",
        "materialassign",
        &[("material", Some("m1"))],
    );
}

// ------------------------------------------------------------------------------------------
// 1.36 → 1.37: node renames
// ------------------------------------------------------------------------------------------

const V1_36: &str = r#"<?xml version="1.0"?>
<materialx version="1.36">
  <invert name="inv33" type="matrix33" />
  <invert name="invf" type="float"><input name="in" type="float" value="0.5" /></invert>
  <rotate name="r2" type="vector2"><input name="amount" type="float" value="30" /></rotate>
  <rotate name="r3" type="vector3">
    <parameter name="axis" type="vector3" value="0, 1, 0" />
  </rotate>
  <compare name="cmp" type="color3" nodedef="ND_compare_color3">
    <input name="intest" type="float" value="0.5" />
    <parameter name="cutoff" type="float" value="0.6" />
    <input name="in1" type="color3" value="1, 1, 1" />
    <input name="in2" type="color3" value="0, 0, 0" />
  </compare>
  <compare name="cmp1" type="float">
    <input name="in1" type="float" value="2" />
  </compare>
  <transformpoint name="tm" type="vector3">
    <input name="mat" type="matrix44" value="1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1" />
  </transformpoint>
  <transformnormal name="ts" type="vector3">
    <parameter name="fromspace" type="string" value="object" />
  </transformnormal>
  <combine name="cb2" type="color2">
    <input name="in1" type="float" value="0.5" /><input name="in2" type="float" value="1" />
  </combine>
  <combine name="cb3" type="color3">
    <input name="in1" type="float" /><input name="in2" type="float" /><input name="in3" type="float" />
  </combine>
  <combine name="cb4" type="vector4">
    <input name="in1" type="float" /><input name="in4" type="float" />
  </combine>
  <constant name="c2" type="color2"><parameter name="value" type="color2" value="0.1, 0.9" /></constant>
  <separate name="sep2" type="multioutput"><input name="in" type="color2" nodename="c2" /></separate>
  <separate name="sep3" type="multioutput"><input name="in" type="vector3" /></separate>
  <separate name="sep4" type="multioutput"><input name="in" type="color4" /></separate>
  <add name="add" type="float">
    <input name="in1" type="float" nodename="sep2" output="outa" />
    <input name="in2" type="float" nodename="sep2" output="outr" />
  </add>
  <geominfo name="gi"><geomattr name="surfid" type="integer" value="15" /></geominfo>
  <geomattrvalue name="gv" type="integer" attrname="surfid" />
  <output name="out" type="float" nodename="sep2" output="outa" />
</materialx>
"#;

#[test]
fn v1_36_node_renames() {
    let doc = load(V1_36);
    check(&doc, "inv33", "invertmatrix", &[]);
    check(&doc, "invf", "invert", &[]);
    check(&doc, "r2", "rotate2d", &[]);
    check(&doc, "r3", "rotate3d", &[]);
    check(&doc, "r3/axis", "input", &[("value", Some("0, 1, 0"))]);
    // compare → ifgreatereq: intest/cutoff are value1/value2, in1/in2 swap; the nodedef
    // attribute naming the old definition goes.
    check(&doc, "cmp", "ifgreatereq", &[("nodedef", None)]);
    check(&doc, "cmp/value1", "input", &[("value", Some("0.5"))]);
    check(&doc, "cmp/value2", "input", &[("value", Some("0.6"))]);
    check(&doc, "cmp/in1", "input", &[("value", Some("0, 0, 0"))]);
    check(&doc, "cmp/in2", "input", &[("value", Some("1, 1, 1"))]);
    check(&doc, "cmp1/in2", "input", &[("value", Some("2"))]);
    assert!(find(&doc, "cmp1/in1").is_none());
    check(&doc, "tm", "transformmatrix", &[]);
    check(&doc, "ts", "transformnormal", &[]);
    check(&doc, "cb2", "combine2", &[("type", Some("vector2"))]);
    check(&doc, "cb3", "combine3", &[]);
    check(&doc, "cb4", "combine4", &[]);
    check(&doc, "sep2", "separate2", &[]);
    check(&doc, "sep2/in", "input", &[("type", Some("vector2"))]);
    check(&doc, "sep3", "separate3", &[]);
    check(&doc, "sep4", "separate4", &[]);
    check(&doc, "c2", "constant", &[("type", Some("vector2"))]);
    // color2 separate outputs outr/outa are vector2's outx/outy.
    check(&doc, "add/in1", "input", &[("output", Some("outy"))]);
    check(&doc, "add/in2", "input", &[("output", Some("outx"))]);
    check(&doc, "out", "output", &[("output", Some("outy"))]);
    check(&doc, "gi/surfid", "geomprop", &[("value", Some("15"))]);
    check(
        &doc,
        "gv",
        "geompropvalue",
        &[("attrname", None), ("geomprop", None)],
    );
    check(
        &doc,
        "gv/geomprop",
        "input",
        &[("type", Some("string")), ("value", Some("surfid"))],
    );
}

// ------------------------------------------------------------------------------------------
// 1.37 → 1.38: materials, BSDFs, atan2, parameters
// ------------------------------------------------------------------------------------------

const V1_37: &str = r#"<?xml version="1.0"?>
<materialx version="1.37">
  <nodedef name="ND_mysurf" node="mysurf">
    <input name="tint" type="color3" value="1, 1, 1" />
    <parameter name="mode" type="integer" value="0" />
    <output name="out" type="surfaceshader" />
  </nodedef>
  <nodegraph name="NG_mysurf" nodedef="ND_mysurf">
    <diffuse_brdf name="diffuse" type="BSDF">
      <input name="color" type="color3" interfacename="tint" />
    </diffuse_brdf>
    <dielectric_btdf name="glass" type="BSDF">
      <input name="interior" type="VDF" />
    </dielectric_btdf>
    <dielectric_brdf name="coat" type="BSDF">
      <input name="base" type="BSDF" nodename="metal" />
    </dielectric_brdf>
    <conductor_brdf name="metal" type="BSDF">
      <input name="reflectivity" type="color3" interfacename="tint" />
      <input name="edge_color" type="color3" value="1, 1, 1" />
    </conductor_brdf>
    <sheen_brdf name="sheen" type="BSDF">
      <input name="base" type="BSDF" value="" />
    </sheen_brdf>
    <surface name="surf" type="surfaceshader">
      <input name="bsdf" type="BSDF" nodename="coat" />
    </surface>
    <output name="out" type="surfaceshader" nodename="surf" />
  </nodegraph>
  <atan2 name="at" type="float">
    <input name="in1" type="float" value="0.5" />
    <input name="in2" type="float" value="1.0" />
  </atan2>
  <material name="M">
    <shaderref name="SR" node="mysurf">
      <bindinput name="tint" type="color3" value="0.2, 0.2, 0.6" />
      <bindparam name="mode" type="integer" value="2" />
      <bindtoken name="tok" value="abc" />
    </shaderref>
    <shaderref name="DR" node="displacement" shadertype="displacement">
      <bindinput name="displacement" type="float" value="0.1" />
    </shaderref>
  </material>
  <look name="lk"><materialassign name="ma" material="M" geom="/a" /></look>
</materialx>
"#;

#[test]
fn v1_37_materials_bsdfs_and_atan2() {
    let doc = load(V1_37);
    // Nodedef parameters are uniform inputs.
    check(
        &doc,
        "ND_mysurf/mode",
        "input",
        &[("type", Some("integer")), ("uniform", Some("true"))],
    );
    // BSDF renames.
    check(&doc, "NG_mysurf/diffuse", "oren_nayar_diffuse_bsdf", &[]);
    check(&doc, "NG_mysurf/glass", "dielectric_bsdf", &[]);
    assert!(find(&doc, "NG_mysurf/glass/interior").is_none());
    check(
        &doc,
        "NG_mysurf/glass/scatter_mode",
        "input",
        &[("type", Some("string")), ("value", Some("T"))],
    );
    // A BSDF with a connected base becomes the top of a layer that takes its name.
    check(&doc, "NG_mysurf/coat", "layer", &[("type", Some("BSDF"))]);
    check(
        &doc,
        "NG_mysurf/coat/top",
        "input",
        &[("nodename", Some("coat__layer_top"))],
    );
    check(
        &doc,
        "NG_mysurf/coat/base",
        "input",
        &[("nodename", Some("metal"))],
    );
    check(&doc, "NG_mysurf/coat__layer_top", "dielectric_bsdf", &[]);
    assert!(find(&doc, "NG_mysurf/coat__layer_top/base").is_none());
    check(
        &doc,
        "NG_mysurf/surf/bsdf",
        "input",
        &[("nodename", Some("coat"))],
    );
    // An unconnected base is dropped without a layer.
    check(&doc, "NG_mysurf/sheen", "sheen_bsdf", &[]);
    assert!(find(&doc, "NG_mysurf/sheen/base").is_none());
    // conductor_brdf → conductor_bsdf fed by artistic_ior.
    check(&doc, "NG_mysurf/metal", "conductor_bsdf", &[]);
    check(
        &doc,
        "NG_mysurf/metal/ior",
        "input",
        &[
            ("type", Some("color3")),
            ("nodename", Some("metal__artistic_ior")),
            ("output", Some("ior")),
        ],
    );
    check(
        &doc,
        "NG_mysurf/metal/extinction",
        "input",
        &[
            ("nodename", Some("metal__artistic_ior")),
            ("output", Some("extinction")),
        ],
    );
    assert!(find(&doc, "NG_mysurf/metal/reflectivity").is_none());
    check(
        &doc,
        "NG_mysurf/metal__artistic_ior",
        "artistic_ior",
        &[("type", Some("multioutput"))],
    );
    check(
        &doc,
        "NG_mysurf/metal__artistic_ior/reflectivity",
        "input",
        &[("interfacename", Some("tint"))],
    );
    check(
        &doc,
        "NG_mysurf/metal__artistic_ior/edge_color",
        "input",
        &[("value", Some("1, 1, 1"))],
    );
    check(
        &doc,
        "NG_mysurf/metal__artistic_ior/ior",
        "output",
        &[("type", Some("color3"))],
    );
    // atan2: 1.38 swaps in1/in2, 1.39 names them iny/inx.
    check(&doc, "at/inx", "input", &[("value", Some("0.5"))]);
    check(&doc, "at/iny", "input", &[("value", Some("1.0"))]);
    // Materials: shader nodes of the shaderrefs, the material node named as the material.
    check(&doc, "SR", "mysurf", &[("type", Some("surfaceshader"))]);
    check(
        &doc,
        "SR/tint",
        "input",
        &[("value", Some("0.2, 0.2, 0.6"))],
    );
    check(&doc, "SR/mode", "input", &[("value", Some("2"))]);
    check(&doc, "SR/tok", "token", &[("value", Some("abc"))]);
    check(
        &doc,
        "DR",
        "displacement",
        &[("type", Some("displacementshader"))],
    );
    check(&doc, "M", "surfacematerial", &[("type", Some("material"))]);
    check(
        &doc,
        "M/surfaceshader",
        "input",
        &[("nodename", Some("SR"))],
    );
    check(
        &doc,
        "M/displacementshader",
        "input",
        &[
            ("type", Some("displacementshader")),
            ("nodename", Some("DR")),
        ],
    );
    check(&doc, "lk/ma", "materialassign", &[("material", Some("M"))]);
}

#[test]
fn v1_37_volume_material_and_library_shader() {
    let doc = load(
        r#"<?xml version="1.0"?>
<materialx version="1.37">
  <material name="V"><shaderref name="vol" node="volume" /></material>
  <material name="S"><shaderref name="std" nodedef="ND_standard_surface_surfaceshader" /></material>
  <material name="E" />
</materialx>
"#,
    );
    check(&doc, "vol", "volume", &[("type", Some("volumeshader"))]);
    check(&doc, "V", "volumematerial", &[("type", Some("material"))]);
    check(
        &doc,
        "V/volumeshader",
        "input",
        &[("nodename", Some("vol"))],
    );
    check(
        &doc,
        "std",
        "standard_surface",
        &[
            ("type", Some("surfaceshader")),
            ("nodedef", Some("ND_standard_surface_surfaceshader")),
        ],
    );
    // A material without shaders is still a (shaderless) material node.
    check(&doc, "E", "surfacematerial", &[("type", Some("material"))]);
    assert!(names(&doc, "E").is_empty());
}

// ------------------------------------------------------------------------------------------
// 1.38 → 1.39: swizzles, channels, normalmap, switch, thin film, subsurface
// ------------------------------------------------------------------------------------------

const V1_38_SWIZZLE: &str = r#"<?xml version="1.0"?>
<materialx version="1.38">
  <constant name="c3" type="color3" />
  <constant name="c4" type="color4" />
  <constant name="f" type="float" />
  <swizzle name="sv" type="color3" nodedef="ND_swizzle_color3_color3">
    <input name="in" type="color3" value="0.4, 0.5, 0.6" />
    <input name="channels" type="string" value="bgr" />
  </swizzle>
  <swizzle name="sk" type="color3">
    <input name="in" type="color3" nodename="c3" />
    <input name="channels" type="string" value="011" />
  </swizzle>
  <swizzle name="se" type="float">
    <input name="in" type="color4" nodename="c4" />
    <input name="channels" type="string" value="a" />
  </swizzle>
  <swizzle name="sc" type="color3">
    <input name="in" type="color4" nodename="c4" />
    <input name="channels" type="string" value="rgb" />
  </swizzle>
  <swizzle name="sf" type="vector3" nodedef="ND_swizzle_float_vector3">
    <input name="in" type="float" nodename="f" />
    <input name="channels" type="string" value="x1x" />
  </swizzle>
  <swizzle name="ss" type="vector4">
    <input name="in" type="color3" nodename="c3" />
    <input name="channels" type="string" value="bgr1" />
  </swizzle>
</materialx>
"#;

#[test]
fn v1_38_swizzle_nodes() {
    let doc = load(V1_38_SWIZZLE);
    // A value: the swizzled value as a constant (the nodedef follows).
    check(
        &doc,
        "sv",
        "constant",
        &[
            ("type", Some("color3")),
            ("nodedef", Some("ND_constant_color3")),
        ],
    );
    check(
        &doc,
        "sv/value",
        "input",
        &[("type", Some("color3")), ("value", Some("0.6, 0.5, 0.4"))],
    );
    assert_eq!(names(&doc, "sv"), ["value"]);
    // Only constant channels: a constant.
    check(&doc, "sk", "constant", &[]);
    check(&doc, "sk/value", "input", &[("value", Some("0, 1, 1"))]);
    // One channel: extract.
    check(&doc, "se", "extract", &[("type", Some("float"))]);
    check(
        &doc,
        "se/in",
        "input",
        &[("type", Some("color4")), ("nodename", Some("c4"))],
    );
    check(
        &doc,
        "se/index",
        "input",
        &[("type", Some("integer")), ("value", Some("3"))],
    );
    assert!(find(&doc, "se/channels").is_none());
    // A leading-channel pattern between types: convert.
    check(&doc, "sc", "convert", &[("type", Some("color3"))]);
    check(
        &doc,
        "sc/in",
        "input",
        &[("type", Some("color4")), ("nodename", Some("c4"))],
    );
    // From a float: combine of the float and constants.
    check(
        &doc,
        "sf",
        "combine3",
        &[("nodedef", Some("ND_combine3_vector3"))],
    );
    check(
        &doc,
        "sf/in1",
        "input",
        &[("type", Some("float")), ("nodename", Some("f"))],
    );
    check(
        &doc,
        "sf/in2",
        "input",
        &[("value", Some("1")), ("nodename", None)],
    );
    check(&doc, "sf/in3", "input", &[("nodename", Some("f"))]);
    assert!(find(&doc, "sf/in").is_none());
    // Otherwise separate + combine, the separate placed before the node.
    check(&doc, "ss", "combine4", &[("type", Some("vector4"))]);
    check(
        &doc,
        "separate",
        "separate3",
        &[("type", Some("multioutput"))],
    );
    check(
        &doc,
        "separate/in",
        "input",
        &[("type", Some("color3")), ("nodename", Some("c3"))],
    );
    for (i, out) in [
        (1, Some("outb")),
        (2, Some("outg")),
        (3, Some("outr")),
        (4, None),
    ] {
        let p = format!("ss/in{i}");
        check(
            &doc,
            &p,
            "input",
            &[("type", Some("float")), ("output", out)],
        );
    }
    check(&doc, "ss/in4", "input", &[("value", Some("1"))]);
    let order = names(&doc, "");
    let pos = |n: &str| order.iter().position(|x| x == n).unwrap();
    assert_eq!(pos("separate") + 1, pos("ss"));
    assert!(!categories_in(&doc).iter().any(|c| c == "swizzle"));
}

const V1_38_CHANNELS: &str = r#"<?xml version="1.0"?>
<materialx version="1.38">
  <nodegraph name="ng">
    <input name="uv" type="vector2" value="0.1, 0.2" />
    <constant name="f" type="float" />
    <constant name="c3" type="color3" />
    <separate3 name="sp" type="multioutput"><input name="in" type="color3" nodename="c3" /></separate3>
    <multiply name="m1" type="color3">
      <input name="in1" type="color3" nodename="f" channels="rrr" />
      <input name="in2" type="color3" nodename="c3" channels="bgr" />
    </multiply>
    <add name="a1" type="float">
      <input name="in1" type="float" nodename="c3" channels="g" />
      <input name="in2" type="float" nodename="f" channels="x" />
    </add>
    <add name="a2" type="vector3">
      <input name="in1" type="vector3" interfacename="uv" channels="xy0" />
      <input name="in2" type="vector3" nodename="sp" output="outg" channels="xxx" />
    </add>
    <output name="o" type="color3" nodename="c3" channels="rrb" />
  </nodegraph>
</materialx>
"#;

#[test]
fn v1_38_channels_attributes() {
    let doc = load(V1_38_CHANNELS);
    // float → color3 "rrr": a convert named swizzle, placed before the node.
    check(
        &doc,
        "ng/m1/in1",
        "input",
        &[("nodename", Some("swizzle")), ("channels", None)],
    );
    check(&doc, "ng/swizzle", "convert", &[("type", Some("color3"))]);
    check(
        &doc,
        "ng/swizzle/in",
        "input",
        &[("type", Some("float")), ("nodename", Some("f"))],
    );
    // color3 "bgr": separate3 + combine3.
    check(
        &doc,
        "ng/m1/in2",
        "input",
        &[("nodename", Some("swizzle2"))],
    );
    check(&doc, "ng/swizzle2", "combine3", &[]);
    check(
        &doc,
        "ng/swizzle2/in1",
        "input",
        &[("nodename", Some("separate")), ("output", Some("outb"))],
    );
    check(&doc, "ng/separate", "separate3", &[]);
    // color3 "g" into a float: extract index 1.
    check(
        &doc,
        "ng/a1/in1",
        "input",
        &[("nodename", Some("swizzle3"))],
    );
    check(&doc, "ng/swizzle3", "extract", &[]);
    check(&doc, "ng/swizzle3/index", "input", &[("value", Some("1"))]);
    // float to float: the value itself, no node.
    check(
        &doc,
        "ng/a1/in2",
        "input",
        &[("nodename", Some("f")), ("channels", None)],
    );
    // The type of an interface input comes from the graph's declaration; vector outputs.
    check(
        &doc,
        "ng/a2/in1",
        "input",
        &[("nodename", Some("swizzle4")), ("interfacename", None)],
    );
    check(
        &doc,
        "ng/swizzle4",
        "combine3",
        &[("type", Some("vector3"))],
    );
    check(
        &doc,
        "ng/swizzle4/in1",
        "input",
        &[("output", Some("outx"))],
    );
    check(
        &doc,
        "ng/swizzle4/in2",
        "input",
        &[("output", Some("outy"))],
    );
    check(&doc, "ng/swizzle4/in3", "input", &[("value", Some("0"))]);
    check(&doc, "ng/separate2", "separate2", &[]);
    check(
        &doc,
        "ng/separate2/in",
        "input",
        &[("type", Some("vector2")), ("interfacename", Some("uv"))],
    );
    // A multi-output's output is a float: "xxx" converts it.
    check(&doc, "ng/swizzle5", "convert", &[("type", Some("vector3"))]);
    check(
        &doc,
        "ng/swizzle5/in",
        "input",
        &[
            ("type", Some("float")),
            ("nodename", Some("sp")),
            ("output", Some("outg")),
        ],
    );
    // An output's channels.
    check(
        &doc,
        "ng/o",
        "output",
        &[("nodename", Some("swizzle6")), ("channels", None)],
    );
    check(&doc, "ng/swizzle6", "combine3", &[]);
    check(
        &doc,
        "ng/swizzle6/in3",
        "input",
        &[("output", Some("outb"))],
    );
    // New elements carry the span of what they came from.
    let port_line = doc.get(at(&doc, "ng/m1/in1")).span.line;
    assert_eq!(doc.get(at(&doc, "ng/swizzle")).span.line, port_line);
    assert_eq!(doc.get(at(&doc, "ng/swizzle/in")).span.line, port_line);
    assert!(!categories_in(&doc).iter().any(|c| c == "swizzle"));
}

#[test]
fn v1_37_channels_on_color2() {
    let doc = load(
        r#"<?xml version="1.0"?>
<materialx version="1.37">
  <constant name="c2" type="color2"><parameter name="value" type="color2" value="0.1, 0.9" /></constant>
  <add name="a" type="float"><input name="in1" type="float" nodename="c2" channels="a" /></add>
  <swizzle name="s" type="color3">
    <input name="in" type="color2" value="0.1, 0.2" />
    <parameter name="channels" type="string" value="rra" />
  </swizzle>
</materialx>
"#,
    );
    check(&doc, "a/in1", "input", &[("nodename", Some("swizzle"))]);
    check(&doc, "swizzle", "extract", &[]);
    check(&doc, "swizzle/in", "input", &[("type", Some("vector2"))]);
    check(&doc, "swizzle/index", "input", &[("value", Some("1"))]);
    check(
        &doc,
        "s/value",
        "input",
        &[("value", Some("0.1, 0.1, 0.2"))],
    );
}

#[test]
fn v1_38_normalmap_switch_thin_film_subsurface() {
    let doc = load(
        r#"<?xml version="1.0"?>
<materialx version="1.38">
  <image name="img" type="vector3" />
  <normalmap name="n1" type="vector3" nodedef="ND_normalmap">
    <input name="in" type="vector3" nodename="img" />
    <input name="space" type="string" value="tangent" />
  </normalmap>
  <normalmap name="n2" type="vector3" nodedef="ND_normalmap">
    <input name="in" type="vector3" nodename="img" />
    <input name="scale" type="float" value="2" />
    <input name="space" type="string" value="object" />
  </normalmap>
  <switch name="sw" type="float"><input name="which" type="integer" value="7" /></switch>
  <switch name="swf" type="float"><input name="which" type="float" value="4.5" /></switch>
  <nodegraph name="g">
    <thin_film_bsdf name="tf" type="BSDF"><input name="thickness" type="float" value="550" /></thin_film_bsdf>
    <dielectric_bsdf name="d" type="BSDF" />
    <generalized_schlick_bsdf name="gs" type="BSDF" />
    <mix name="mx" type="BSDF">
      <input name="fg" type="BSDF" nodename="d" />
      <input name="bg" type="BSDF" nodename="gs" />
    </mix>
    <layer name="ly" type="BSDF">
      <input name="top" type="BSDF" nodename="tf" />
      <input name="base" type="BSDF" nodename="mx" />
    </layer>
    <subsurface_bsdf name="sss" type="BSDF">
      <input name="radius" type="vector3" value="1, 0.5, 0.25" />
    </subsurface_bsdf>
    <surface name="s" type="surfaceshader"><input name="bsdf" type="BSDF" nodename="ly" /></surface>
    <output name="out" type="surfaceshader" nodename="s" />
  </nodegraph>
</materialx>
"#,
    );
    // Tangent space: the space input goes, the nodedef gets its 1.39 name.
    check(
        &doc,
        "n1",
        "normalmap",
        &[("nodedef", Some("ND_normalmap_float"))],
    );
    assert!(find(&doc, "n1/space").is_none());
    // Object space: normalize(in * 2 - 1).
    check(
        &doc,
        "n2",
        "normalize",
        &[
            ("type", Some("vector3")),
            ("nodedef", Some("ND_normalize_vector3")),
        ],
    );
    assert_eq!(names(&doc, "n2"), ["in"]);
    check(&doc, "n2/in", "input", &[("nodename", Some("subtract"))]);
    check(&doc, "subtract", "subtract", &[("type", Some("vector3"))]);
    check(
        &doc,
        "subtract/in1",
        "input",
        &[("nodename", Some("multiply"))],
    );
    check(
        &doc,
        "subtract/in2",
        "input",
        &[("type", Some("float")), ("value", Some("1"))],
    );
    check(&doc, "multiply", "multiply", &[("type", Some("vector3"))]);
    check(&doc, "multiply/in1", "input", &[("nodename", Some("img"))]);
    check(&doc, "multiply/in2", "input", &[("value", Some("2"))]);
    // switch: which beyond the old five inputs falls back to 0.
    check(&doc, "sw/which", "input", &[("value", Some("0"))]);
    check(&doc, "swf/which", "input", &[("value", Some("4.5"))]);
    // Thin film layer: parameters on the BSDFs below, the layer bypassed.
    assert!(find(&doc, "g/ly").is_none());
    assert!(find(&doc, "g/tf").is_none());
    check(&doc, "g/s/bsdf", "input", &[("nodename", Some("mx"))]);
    check(
        &doc,
        "g/d/thinfilm_thickness",
        "input",
        &[("value", Some("550"))],
    );
    check(&doc, "g/d/thinfilm_ior", "input", &[("value", Some("1.5"))]);
    check(
        &doc,
        "g/gs/thinfilm_thickness",
        "input",
        &[("value", Some("550"))],
    );
    // subsurface radius vector3 → color3 through a convert.
    check(
        &doc,
        "g/sss/radius",
        "input",
        &[
            ("type", Some("color3")),
            ("nodename", Some("convert")),
            ("value", None),
        ],
    );
    check(&doc, "g/convert", "convert", &[("type", Some("color3"))]);
    check(
        &doc,
        "g/convert/in",
        "input",
        &[("type", Some("vector3")), ("value", Some("1, 0.5, 0.25"))],
    );
}

#[test]
fn current_documents_are_untouched() {
    let text = r#"<?xml version="1.0"?>
<materialx version="1.39">
  <atan2 name="a" type="float"><input name="in1" type="float" value="1" /></atan2>
  <swizzle name="s" type="color3"><input name="channels" type="string" value="bgr" /></swizzle>
</materialx>
"#;
    let doc = load(text);
    check(&doc, "a/in1", "input", &[]);
    check(&doc, "s", "swizzle", &[]);
    let doc = load(&text.replace("1.39", "1.40"));
    check(&doc, "", "materialx", &[("version", Some("1.40"))]);
}

#[test]
fn included_content_is_upgraded_once() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("upgrade_include");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("lib139.mtlx"),
        r#"<?xml version="1.0"?>
<materialx version="1.39">
  <switch name="sw139" type="float"><input name="which" type="integer" value="7" /></switch>
</materialx>
"#,
    )
    .unwrap();
    std::fs::write(
        dir.join("lib137.mtlx"),
        r#"<?xml version="1.0"?>
<materialx version="1.37">
  <atan2 name="at137" type="float"><input name="in1" type="float" value="0.5" /></atan2>
</materialx>
"#,
    )
    .unwrap();
    let main = dir.join("main.mtlx");
    std::fs::write(
        &main,
        r#"<?xml version="1.0"?>
<materialx version="1.38">
  <xi:include href="lib139.mtlx" />
  <xi:include href="lib137.mtlx" />
  <switch name="sw138" type="float"><input name="which" type="integer" value="7" /></switch>
</materialx>
"#,
    )
    .unwrap();
    let doc = load_file(&main, &Default::default()).unwrap_or_else(|e| panic!("{e}"));
    // The 1.39 file's switch keeps its (valid) selector; the 1.38 one is reset.
    check(&doc, "sw139/which", "input", &[("value", Some("7"))]);
    check(&doc, "sw138/which", "input", &[("value", Some("0"))]);
    // The 1.37 file was upgraded on its own (1.38 swap, 1.39 rename), and only once.
    check(&doc, "at137/inx", "input", &[("value", Some("0.5"))]);
}

// ------------------------------------------------------------------------------------------
// What cannot be upgraded
// ------------------------------------------------------------------------------------------

#[track_caller]
fn assert_error(text: &str, path: &str, line: u32, words: &[&str]) {
    let e = load_err(text);
    let d = &e.diagnostics[0];
    assert_eq!(d.path, path, "{e}");
    assert_eq!(d.span.line, line, "{e}");
    for w in words {
        assert!(d.message.contains(w), "'{w}' not in: {e}");
    }
}

#[test]
fn unsupported_constructs_are_errors() {
    // A swizzle to a type 1.39 cannot express with extract/convert/combine.
    assert_error(
        r#"<?xml version="1.0"?>
<materialx version="1.38">
  <constant name="c" type="color3" />
  <swizzle name="s" type="integer">
    <input name="in" type="color3" nodename="c" />
    <input name="channels" type="string" value="r" />
  </swizzle>
</materialx>
"#,
        "s",
        4,
        &["swizzle", "integer"],
    );
    // A connected channels input.
    assert_error(
        r#"<?xml version="1.0"?>
<materialx version="1.38">
  <nodegraph name="g">
    <input name="ch" type="string" value="bgr" />
    <swizzle name="s" type="color3">
      <input name="in" type="color3" value="1, 2, 3" />
      <input name="channels" type="string" interfacename="ch" />
    </swizzle>
  </nodegraph>
</materialx>
"#,
        "g/s/channels",
        7,
        &["channels"],
    );
    // A material override of a value inside a node graph.
    assert_error(
        r#"<?xml version="1.0"?>
<materialx version="1.35">
  <nodegraph name="g">
    <constant name="c" type="float"><parameter name="value" type="float" value="1" publicname="pv" /></constant>
  </nodegraph>
  <material name="m">
    <override name="pv" type="float" value="2" />
  </material>
</materialx>
"#,
        "m/pv",
        7,
        &["override", "pv", "g/c/value"],
    );
    // separate without an input to give its width.
    assert_error(
        r#"<?xml version="1.0"?>
<materialx version="1.36">
  <separate name="sp" type="multioutput" />
</materialx>
"#,
        "sp",
        3,
        &["separate"],
    );
    // A shaderref that names no shader.
    assert_error(
        r#"<?xml version="1.0"?>
<materialx version="1.37">
  <material name="m">
    <shaderref name="sr" />
  </material>
</materialx>
"#,
        "m/sr",
        4,
        &["shaderref"],
    );
    // A light shader in a material.
    assert_error(
        r#"<?xml version="1.0"?>
<materialx version="1.37">
  <material name="m"><shaderref name="l" node="point_light" /></material>
</materialx>
"#,
        "m/l",
        3,
        &["lightshader", "material"],
    );
    // A thin film that is not the top of a layer.
    assert_error(
        r#"<?xml version="1.0"?>
<materialx version="1.38">
  <thin_film_bsdf name="tf" type="BSDF" />
</materialx>
"#,
        "tf",
        3,
        &["thin_film_bsdf"],
    );
    // A legacy shader type that has no 1.39 counterpart.
    assert_error(
        r#"<?xml version="1.0"?>
<materialx version="1.22">
  <shader name="sh" shadertype="hair" shadername="h" />
</materialx>
"#,
        "sh",
        3,
        &["shader type", "hair"],
    );
    // Versions before 1.22.
    let e = load_err("<materialx version=\"1.21\"><add name=\"a\" type=\"float\" /></materialx>");
    assert!(e.diagnostics[0].message.contains("1.21"), "{e}");
    let e = load_err("<materialx version=\"one\" />");
    assert!(e.diagnostics[0].message.contains("one"), "{e}");
}

// ------------------------------------------------------------------------------------------
// The reference testsuite's upgrade documents
// ------------------------------------------------------------------------------------------

const SHARED: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../shared");

/// nodedef-choices.tsv rows of one document: node path → (category, type, nodedef).
fn reference_choices(document: &str) -> BTreeMap<String, (String, String, String)> {
    let tsv = std::fs::read_to_string(format!("{SHARED}/reference/nodedef-choices.tsv"))
        .expect("nodedef-choices.tsv");
    tsv.lines()
        .filter_map(|l| {
            let f: Vec<&str> = l.split('\t').collect();
            (f.len() == 5 && f[0] == document).then(|| {
                (
                    f[1].to_string(),
                    (f[2].to_string(), f[3].to_string(), f[4].to_string()),
                )
            })
        })
        .collect()
}

#[test]
fn testsuite_upgrade_documents_match_the_reference() {
    let probe = format!("{SHARED}/testsuite/stdlib/upgrade/syntax_1_22.mtlx");
    if !Path::new(&probe).exists() {
        println!("skipped: {probe} not found (../shared is absent)");
        return;
    }
    let stdlib = Library::stdlib();
    let mut checked = 0;
    let mut resolved = 0;
    for document in [
        "stdlib/upgrade/syntax_1_22.mtlx",
        "stdlib/upgrade/syntax_1_25.mtlx",
        "stdlib/upgrade/syntax_1_36.mtlx",
        "stdlib/upgrade/syntax_1_37.mtlx",
        "stdlib/upgrade/syntax_1_38.mtlx",
        "stdlib/conditional/conditional_logic.mtlx",
        "stdlib/texture/udim.mtlx",
        "stdlib/structs/struct_texcoordGroup.mtlx",
    ] {
        let path = format!("{SHARED}/testsuite/{document}");
        if !Path::new(&path).exists() {
            println!("skipped: {path} not found");
            continue;
        }
        let doc = load_file(Path::new(&path), &Default::default())
            .unwrap_or_else(|e| panic!("{document}: {e}"));
        assert_eq!(attr(&doc, "", "version"), Some("1.39"), "{document}");
        let expected = reference_choices(document);
        assert!(!expected.is_empty(), "no reference rows for {document}");
        // The same node instances as the reference, of the same category and type.
        let nodes: BTreeMap<String, ElemId> = resolve::node_instances(&doc)
            .into_iter()
            .map(|id| (doc.path(id), id))
            .collect();
        let got: Vec<&String> = nodes.keys().collect();
        let want: Vec<&String> = expected.keys().collect();
        assert_eq!(got, want, "node instances of {document}:\n{}", dump(&doc));
        let doc = Arc::new(doc);
        let lib = stdlib.for_document(&doc).ok();
        for (p, (category, ty, nodedef)) in &expected {
            let id = nodes[p];
            let e = doc.get(id);
            assert_eq!(&e.category, category, "{document} {p}");
            assert_eq!(e.attr("type").unwrap_or("color3"), ty, "{document} {p}");
            // Where the nodedef is a stdlib one, resolution picks exactly it.
            if let Some(lib) = &lib {
                if lib.by_name(nodedef).is_some() {
                    let def = resolve::nodedef_for(lib, &doc, id)
                        .unwrap_or_else(|d| panic!("{document} {p}: {d}"));
                    assert_eq!(&lib.get(def).name, nodedef, "{document} {p}");
                    resolved += 1;
                }
            }
            checked += 1;
        }
    }
    println!("{checked} reference nodes checked, {resolved} resolved to their stdlib nodedef");
    assert!(checked > 0);
}
