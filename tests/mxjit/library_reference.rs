//! Checks the project's embedded stdlib (`mxjit::library::stdlib`).
//!
//! * `embedded_library_invariants` needs nothing outside the crate: counts, names, types,
//!   defaults that fit their ports, and a few spot checks.
//! * `matches_reference_stdlib` reads the MaterialX 1.39 reference `stdlib_defs.mtlx` (from
//!   `../shared`, skipped when absent) with its own small quick-xml reader, converts every
//!   `<nodedef>` to the same `NodeDef` shape and compares it with the embedded definitions:
//!   names, order, interface (node, nodegroup, version, ports with types, parsed defaults and
//!   interface attributes) and UI metadata. It also compares the geompropdefs and units.

use std::collections::{BTreeMap, HashMap, HashSet};

use mxjit::library::nodedef::{DefOrigin, NodeDef, PortDef};
use mxjit::library::stdlib;
use mxjit::types::{Type, Value};
use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;

const REFERENCE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../shared/reference/stdlib/stdlib_defs.mtlx"
);

// ------------------------------------------------------------------------------------------
// Reference reader
// ------------------------------------------------------------------------------------------

/// A geompropdef as read: (name, type, geomprop, space, index).
type GeomProp = (String, String, String, Option<String>, Option<u32>);

/// What the test reads from the reference file.
#[derive(Default)]
struct Reference {
    nodedefs: Vec<NodeDef>,
    geompropdefs: Vec<GeomProp>,
    /// (unittype, unit, scale)
    units: Vec<(String, String, f64)>,
}

fn attributes(e: &BytesStart) -> Vec<(String, String)> {
    e.attributes()
        .map(|a| {
            let a = a.expect("well-formed attribute");
            (
                String::from_utf8_lossy(a.key.as_ref()).into_owned(),
                a.unescape_value().expect("valid escapes").into_owned(),
            )
        })
        .collect()
}

fn take(attrs: &mut Vec<(String, String)>, key: &str) -> Option<String> {
    let i = attrs.iter().position(|(k, _)| k == key)?;
    Some(attrs.remove(i).1)
}

/// A `value`/`default` text as a parsed value. Empty text on a type without value syntax
/// (shaders) means "no value"; any other text that does not parse (the flake nodes'
/// `default="Nworld"` on a vector3 output) is kept as metadata under its attribute name.
fn parse_value(
    ty: &Type,
    key: &str,
    text: &str,
    meta: &mut Vec<(String, String)>,
) -> Option<Value> {
    match Value::parse(ty, text) {
        Ok(v) => Some(v),
        Err(_) if text.trim().is_empty() => None,
        Err(_) => {
            meta.push((key.to_string(), text.to_string()));
            None
        }
    }
}

fn to_port(mut attrs: Vec<(String, String)>, output: bool) -> PortDef {
    let name = take(&mut attrs, "name").expect("port name");
    let ty = Type::from_name(&take(&mut attrs, "type").expect("port type"));
    let mut p = PortDef::new(&name, ty.clone());
    for (k, v) in attrs {
        match k.as_str() {
            "value" if !output => p.value = parse_value(&ty, &k, &v, &mut p.meta),
            "default" if output => p.value = parse_value(&ty, &k, &v, &mut p.meta),
            "uniform" => p.uniform = v == "true",
            "defaultgeomprop" => p.defaultgeomprop = Some(v),
            "defaultinput" => p.defaultinput = Some(v),
            "enum" => p.enum_names = Some(v),
            "enumvalues" => p.enum_values = Some(v),
            "unittype" => p.unittype = Some(v),
            "unit" => p.unit = Some(v),
            "colorspace" => p.colorspace = Some(v),
            _ => p.meta.push((k, v)),
        }
    }
    p
}

fn to_nodedef(mut attrs: Vec<(String, String)>) -> NodeDef {
    let name = take(&mut attrs, "name").expect("nodedef name");
    let node = take(&mut attrs, "node").expect("nodedef node");
    let nodegroup = take(&mut attrs, "nodegroup").unwrap_or_default();
    let version = take(&mut attrs, "version");
    let isdefaultversion = take(&mut attrs, "isdefaultversion").as_deref() == Some("true");
    let target = take(&mut attrs, "target");
    NodeDef {
        name,
        node,
        nodegroup,
        version,
        isdefaultversion,
        target,
        inputs: vec![],
        outputs: vec![],
        meta: attrs,
        origin: DefOrigin::Builtin,
    }
}

fn read_reference(text: &str) -> Reference {
    let mut reader = Reader::from_str(text);
    let mut out = Reference::default();
    let mut current: Option<NodeDef> = None;
    let mut unittype = String::new();
    loop {
        let event = reader.read_event().expect("reference parses as XML");
        let (e, empty) = match &event {
            Event::Start(e) => (e, false),
            Event::Empty(e) => (e, true),
            Event::End(e) => {
                if e.local_name().as_ref() == b"nodedef" {
                    out.nodedefs.push(current.take().expect("open nodedef"));
                }
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let mut attrs = attributes(e);
        match e.local_name().as_ref() {
            b"nodedef" => {
                let nd = to_nodedef(attrs);
                if empty {
                    out.nodedefs.push(nd);
                } else {
                    current = Some(nd);
                }
            }
            tag @ (b"input" | b"output") => {
                if let Some(nd) = current.as_mut() {
                    let p = to_port(attrs, tag == b"output");
                    if tag == b"output" {
                        nd.outputs.push(p);
                    } else {
                        nd.inputs.push(p);
                    }
                }
            }
            b"geompropdef" => out.geompropdefs.push((
                take(&mut attrs, "name").unwrap(),
                take(&mut attrs, "type").unwrap(),
                take(&mut attrs, "geomprop").unwrap(),
                take(&mut attrs, "space"),
                take(&mut attrs, "index").map(|s| s.parse().unwrap()),
            )),
            b"unitdef" => unittype = take(&mut attrs, "unittype").unwrap_or_default(),
            b"unit" => out.units.push((
                unittype.clone(),
                take(&mut attrs, "name").unwrap(),
                take(&mut attrs, "scale").unwrap().parse().unwrap(),
            )),
            _ => {}
        }
    }
    out
}

// ------------------------------------------------------------------------------------------
// Comparison
// ------------------------------------------------------------------------------------------

fn show(v: &Option<impl std::fmt::Display>) -> String {
    match v {
        Some(v) => format!("'{v}'"),
        None => "(none)".to_string(),
    }
}

/// UI range attributes hold values of the port's type; compare them as parsed values so that
/// "0" and "0.0" (or "0,0" and "0, 0") are the same.
fn meta_value_eq(key: &str, ty: &Type, a: &str, b: &str) -> bool {
    if a == b {
        return true;
    }
    if matches!(key, "uimin" | "uimax" | "uisoftmin" | "uisoftmax") {
        if let (Ok(x), Ok(y)) = (Value::parse(ty, a), Value::parse(ty, b)) {
            return x == y;
        }
    }
    false
}

/// Metadata is compared as a map (attribute order carries no meaning).
fn compare_meta(
    what: &str,
    ty: &Type,
    ours: &[(String, String)],
    theirs: &[(String, String)],
    diffs: &mut Vec<String>,
) {
    let a: BTreeMap<&str, &str> = ours.iter().map(|(k, v)| (k.as_str(), v.as_str())).collect();
    let b: BTreeMap<&str, &str> = theirs
        .iter()
        .map(|(k, v)| (k.as_str(), v.as_str()))
        .collect();
    if a.len() != ours.len() {
        diffs.push(format!("{what}: duplicate metadata keys in {ours:?}"));
    }
    let keys: std::collections::BTreeSet<&str> = a.keys().chain(b.keys()).copied().collect();
    for k in keys {
        match (a.get(k), b.get(k)) {
            (Some(x), Some(y)) if meta_value_eq(k, ty, x, y) => {}
            (x, y) => diffs.push(format!(
                "{what}: {k} is {} here, {} in the reference",
                show(&x),
                show(&y)
            )),
        }
    }
}

fn compare_ports(
    kind: &str,
    ours: &[PortDef],
    theirs: &[PortDef],
    iface: &mut Vec<String>,
    meta: &mut Vec<String>,
) {
    let names = |ps: &[PortDef]| ps.iter().map(|p| p.name.clone()).collect::<Vec<_>>();
    if names(ours) != names(theirs) {
        iface.push(format!(
            "{kind}s are {:?} here, {:?} in the reference",
            names(ours),
            names(theirs)
        ));
        return;
    }
    for (a, b) in ours.iter().zip(theirs) {
        let what = format!("{kind} '{}'", a.name);
        let mut field = |f: &str, x: String, y: String| {
            if x != y {
                iface.push(format!("{what}: {f} is {x} here, {y} in the reference"));
            }
        };
        field("type", a.ty.to_string(), b.ty.to_string());
        if a.value != b.value {
            field("value", format!("{:?}", a.value), format!("{:?}", b.value));
        }
        field("uniform", a.uniform.to_string(), b.uniform.to_string());
        field(
            "defaultgeomprop",
            show(&a.defaultgeomprop),
            show(&b.defaultgeomprop),
        );
        field("defaultinput", show(&a.defaultinput), show(&b.defaultinput));
        field("enum", show(&a.enum_names), show(&b.enum_names));
        field("enumvalues", show(&a.enum_values), show(&b.enum_values));
        field("unittype", show(&a.unittype), show(&b.unittype));
        field("unit", show(&a.unit), show(&b.unit));
        field("colorspace", show(&a.colorspace), show(&b.colorspace));
        compare_meta(&what, &a.ty, &a.meta, &b.meta, meta);
    }
}

/// (interface differences, metadata differences) between two nodedefs of the same name.
fn compare_nodedef(
    ours: &NodeDef,
    theirs: &NodeDef,
    origin: &DefOrigin,
) -> (Vec<String>, Vec<String>) {
    let mut iface = vec![];
    let mut meta = vec![];
    let mut field = |f: &str, x: String, y: String| {
        if x != y {
            iface.push(format!("{f} is {x} here, {y} in the reference"));
        }
    };
    field("node", ours.node.clone(), theirs.node.clone());
    field(
        "nodegroup",
        ours.nodegroup.clone(),
        theirs.nodegroup.clone(),
    );
    field("version", show(&ours.version), show(&theirs.version));
    field(
        "isdefaultversion",
        ours.isdefaultversion.to_string(),
        theirs.isdefaultversion.to_string(),
    );
    field("target", show(&ours.target), show(&theirs.target));
    if ours.origin != *origin {
        iface.push(format!("origin is {:?}, not {origin:?}", ours.origin));
    }
    compare_ports("input", &ours.inputs, &theirs.inputs, &mut iface, &mut meta);
    compare_ports(
        "output",
        &ours.outputs,
        &theirs.outputs,
        &mut iface,
        &mut meta,
    );
    compare_meta(
        "nodedef",
        &Type::String,
        &ours.meta,
        &theirs.meta,
        &mut meta,
    );
    (iface, meta)
}

#[test]
fn matches_reference_stdlib() {
    let Ok(text) = std::fs::read_to_string(REFERENCE) else {
        println!("skipped: ../shared not present ({REFERENCE} cannot be read)");
        return;
    };
    let reference = read_reference(&text);
    let ours = stdlib::nodedefs();

    let ref_names: Vec<&str> = reference.nodedefs.iter().map(|n| n.name.as_str()).collect();
    let our_names: Vec<&str> = ours.iter().map(|n| n.name.as_str()).collect();
    let ref_set: HashSet<&str> = ref_names.iter().copied().collect();
    let our_map: HashMap<&str, &NodeDef> = ours.iter().map(|n| (n.name.as_str(), n)).collect();

    let missing: Vec<&str> = ref_names
        .iter()
        .copied()
        .filter(|n| !our_map.contains_key(n))
        .collect();
    let extra: Vec<&str> = our_names
        .iter()
        .copied()
        .filter(|n| !ref_set.contains(n))
        .collect();
    for n in &missing {
        println!("missing: {n}");
    }
    for n in &extra {
        println!("extra: {n}");
    }

    let mut iface_count = 0;
    let mut meta_count = 0;
    for theirs in &reference.nodedefs {
        let Some(ours) = our_map.get(theirs.name.as_str()) else {
            continue;
        };
        let (iface, meta) = compare_nodedef(ours, theirs, &DefOrigin::Builtin);
        for d in &iface {
            println!("interface: {}: {d}", theirs.name);
        }
        for d in &meta {
            println!("metadata: {}: {d}", theirs.name);
        }
        iface_count += iface.len();
        meta_count += meta.len();
    }

    // Order: the common names must come in the same sequence.
    let common_ref: Vec<&str> = ref_names
        .iter()
        .copied()
        .filter(|n| our_map.contains_key(n))
        .collect();
    let common_ours: Vec<&str> = our_names
        .iter()
        .copied()
        .filter(|n| ref_set.contains(n))
        .collect();
    let mut order_count = 0;
    for (i, (a, b)) in common_ours.iter().zip(&common_ref).enumerate() {
        if a != b {
            if order_count < 20 {
                println!("order: position {i} is {a} here, {b} in the reference");
            }
            order_count += 1;
        }
    }
    let dup_count = our_names.len() - our_map.len();
    if dup_count > 0 {
        println!("{dup_count} duplicate nodedef names in the embedded library");
    }

    // Geompropdefs and units.
    let mut other = 0;
    let geoms: Vec<GeomProp> = stdlib::geompropdefs()
        .into_iter()
        .map(|g| (g.name, g.ty.to_string(), g.geomprop, g.space, g.index))
        .collect();
    if geoms != reference.geompropdefs {
        println!(
            "geompropdefs differ:\n  here      {geoms:?}\n  reference {:?}",
            reference.geompropdefs
        );
        other += 1;
    }
    let units: Vec<_> = stdlib::units()
        .iter()
        .map(|(t, n, s)| (t.to_string(), n.to_string(), *s))
        .collect();
    if units != reference.units {
        println!(
            "units differ:\n  here      {units:?}\n  reference {:?}",
            reference.units
        );
        other += 1;
    }

    println!(
        "{} reference nodedefs, {} missing, {} extra, {} interface differences, \
         order differences {}, {} metadata differences",
        ref_names.len(),
        missing.len(),
        extra.len(),
        iface_count,
        order_count,
        meta_count
    );
    assert_eq!(
        ref_names.len(),
        703,
        "the reference should hold 703 nodedefs"
    );
    assert!(
        missing.is_empty()
            && extra.is_empty()
            && iface_count == 0
            && order_count == 0
            && meta_count == 0
            && dup_count == 0
            && other == 0,
        "the embedded stdlib differs from the reference (see the lines above)"
    );
}

// ------------------------------------------------------------------------------------------
// Invariants of the embedded library (no reference file needed)
// ------------------------------------------------------------------------------------------

fn floats(ty: Type, lanes: &[f32]) -> Option<Value> {
    Some(Value::Floats(ty, lanes.to_vec()))
}

#[test]
fn embedded_library_invariants() {
    let defs = stdlib::nodedefs();
    assert_eq!(defs.len(), 703);
    let mut names = HashSet::new();
    let geoms: HashSet<String> = stdlib::geompropdefs().into_iter().map(|g| g.name).collect();
    assert_eq!(geoms.len(), 9);
    for nd in &defs {
        assert!(names.insert(nd.name.clone()), "duplicate {}", nd.name);
        assert!(nd.name.starts_with("ND_"), "{}", nd.name);
        assert_eq!(nd.origin, DefOrigin::Builtin, "{}", nd.name);
        assert!(
            !nd.node.is_empty() && !nd.nodegroup.is_empty(),
            "{}",
            nd.name
        );
        assert!(!nd.outputs.is_empty(), "{} has no output", nd.name);
        for p in nd.inputs.iter().chain(&nd.outputs) {
            let at = format!("{}.{}", nd.name, p.name);
            assert!(
                !matches!(p.ty, Type::Custom(_) | Type::Multioutput),
                "{at}: unknown type {}",
                p.ty
            );
            if let Some(v) = &p.value {
                assert_eq!(v.ty(), p.ty, "{at}: default of the wrong type");
            }
            if let Some(g) = &p.defaultgeomprop {
                assert!(geoms.contains(g), "{at}: unknown geomprop {g}");
            }
            if let Some(i) = &p.defaultinput {
                // Same type, except the integer rounding nodes, which pass their float in.
                let input = nd.input(i).unwrap_or_else(|| panic!("{at}: no input {i}"));
                let rounding = ["floor", "ceil", "round"].contains(&nd.node.as_str());
                assert!(
                    input.ty == p.ty || rounding,
                    "{at}: defaultinput of another type"
                );
            }
        }
        let mut ports = HashSet::new();
        for p in nd.inputs.iter().chain(&nd.outputs) {
            assert!(ports.insert(&p.name), "{}: port {} twice", nd.name, p.name);
        }
    }

    let get = |n: &str| {
        defs.iter()
            .find(|d| d.name == n)
            .unwrap_or_else(|| panic!("{n} missing"))
    };

    let image = get("ND_image_color3");
    assert_eq!(image.node, "image");
    assert_eq!(image.nodegroup, "texture2d");
    let names: Vec<&str> = image.inputs.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "file",
            "layer",
            "default",
            "texcoord",
            "uaddressmode",
            "vaddressmode",
            "filtertype",
            "framerange",
            "frameoffset",
            "frameendaction"
        ]
    );
    let file = image.input("file").unwrap();
    assert_eq!(file.ty, Type::Filename);
    assert!(file.uniform);
    assert_eq!(file.value, Some(Value::Str(Type::Filename, String::new())));
    assert_eq!(
        image.input("default").unwrap().value,
        floats(Type::Color3, &[0.0, 0.0, 0.0])
    );
    let tc = image.input("texcoord").unwrap();
    assert_eq!(tc.ty, Type::Vector2);
    assert_eq!(tc.value, None);
    assert_eq!(tc.defaultgeomprop.as_deref(), Some("UV0"));
    let ua = image.input("uaddressmode").unwrap();
    assert_eq!(
        ua.value,
        Some(Value::Str(Type::String, "periodic".to_string()))
    );
    assert_eq!(
        ua.enum_names.as_deref(),
        Some("constant,clamp,periodic,mirror")
    );
    assert_eq!(
        image.input("filtertype").unwrap().value,
        Some(Value::Str(Type::String, "linear".to_string()))
    );
    assert_eq!(
        image.input("frameoffset").unwrap().value,
        Some(Value::Integer(0))
    );
    assert_eq!(image.ty(), Type::Color3);

    let fa = get("ND_add_color3FA");
    assert_eq!(fa.input("in1").unwrap().ty, Type::Color3);
    assert_eq!(fa.input("in2").unwrap().ty, Type::Float);
    assert_eq!(
        fa.output("out").unwrap().defaultinput.as_deref(),
        Some("in1")
    );

    let m = get("ND_multiply_matrix33");
    let ident = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
    assert_eq!(
        m.input("in2").unwrap().value,
        floats(Type::Matrix33, &ident)
    );

    let conv = get("ND_convert_color3_vector3");
    assert_eq!(conv.input("in").unwrap().ty, Type::Color3);
    assert_eq!(conv.ty(), Type::Vector3);

    let sep = get("ND_separate3_color3");
    let outs: Vec<&str> = sep.outputs.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(outs, ["outr", "outg", "outb"]);
    assert_eq!(sep.ty(), Type::Multioutput);
    assert!(sep.outputs.iter().all(|p| p.ty == Type::Float));

    let shader = get("ND_convert_float_surfaceshader");
    assert_eq!(shader.version.as_deref(), Some("1.0"));
    assert!(shader.isdefaultversion);

    // Library order: the first match wins, so the plain variants come before the FA ones.
    let pos = |n: &str| defs.iter().position(|d| d.name == n).unwrap();
    assert!(pos("ND_add_color3") < pos("ND_add_color3FA"));
    assert!(pos("ND_surfacematerial") == 0);

    let units = stdlib::units();
    assert!(units.contains(&("distance", "meter", 1.0)));
    assert!(units.contains(&("angle", "degree", 1.0)));
}

const REFERENCE_CMLIB: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../shared/reference/cmlib/cmlib_defs.mtlx"
);

/// The embedded cmlib nodedefs against the reference's cmlib_defs.mtlx: the same names in
/// the same order, and no interface or metadata difference.
#[test]
fn matches_reference_cmlib() {
    let Ok(text) = std::fs::read_to_string(REFERENCE_CMLIB) else {
        println!("skipped: ../shared not present ({REFERENCE_CMLIB} cannot be read)");
        return;
    };
    let reference = read_reference(&text);
    let ours = mxjit::library::cmlib::nodedefs();
    let names = |l: &[NodeDef]| l.iter().map(|n| n.name.clone()).collect::<Vec<_>>();
    assert_eq!(names(&ours), names(&reference.nodedefs));
    let mut diffs = vec![];
    for (o, t) in ours.iter().zip(&reference.nodedefs) {
        let (iface, meta) = compare_nodedef(o, t, &DefOrigin::Cmlib);
        diffs.extend(
            iface
                .into_iter()
                .chain(meta)
                .map(|d| format!("{}: {d}", o.name)),
        );
    }
    println!(
        "cmlib: {} nodedefs, {} differences",
        ours.len(),
        diffs.len()
    );
    assert!(diffs.is_empty(), "{diffs:#?}");
}
