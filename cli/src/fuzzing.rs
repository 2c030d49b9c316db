//! The bodies of the fuzz targets (feature `fuzzing`).
//!
//! `fuzz/` (cargo fuzz, nightly) wraps each function in a libFuzzer target of the same name;
//! tests/mxjit/fuzz.rs runs the kept crash inputs (`fuzz/regressions/<target>/`) and a seeded
//! sample of generated inputs through them on stable, so every crash the fuzzers found stays
//! a regression test. A target returns normally for any input; a panic, an abort, a trap or a
//! memory error is a finding.
//!
//! - [`loader`]: arbitrary bytes as a .mtlx document. A document that fails to load, resolve
//!   or build must fail with a diagnostic that names the file and a line (`fuzz.mtlx:L:C:`).
//!   One that loads is resolved and its IR built ([`mxjit::ir::Request::All`]).
//! - [`compile`]: a structured random document through [`arbitrary`]: instances of any
//!   nodedef of the library (textures, convolutions and shader interfaces too), inputs left
//!   to their defaults, set to valid or malformed values, connected to earlier nodes of any
//!   type, kept as run-time parameters, bound to interface names that may not exist; inside
//!   a nodegraph or at the top level, sometimes behind a functional nodegraph. What builds is
//!   compiled (`OptLevel` none, speed or fast; the host or the baseline ISA) and evaluated at
//!   a random shading point by the JIT and the interpreter; errors must carry a position as
//!   in [`loader`].
//! - [`differential`]: a well-typed random graph of native ops (no texture or convolution
//!   nodes) fed from the geometry, and random shading points: the JIT (none or speed, host or
//!   baseline ISA) must give the f32 interpreter's bits (NaN equals NaN) for every output,
//!   before and after its run-time parameters change.

use std::fmt::Write as _;
use std::sync::{Arc, OnceLock};

use arbitrary::{Result as ArbResult, Unstructured};

use crate::synth::{output_tag, port, split_menu};
use mxjit::codegen::{with_isa, CompiledMaterial, Isa, OptLevel};
use mxjit::diag;
use mxjit::front::{self, LoadOptions};
use mxjit::interp::Interp;
use mxjit::ir::{self, BuildOptions, Request};
use mxjit::library::nodedef::{NodeDef, PortDef};
use mxjit::library::{Impl, Library};
use mxjit::ops::Op;
use mxjit::texture::{self, TextureStore};
use mxjit::types::{Type, Value};
use mxjit_runtime::ShadingContext;

/// The name documents are loaded under; every diagnostic must name it.
pub const FILE: &str = "fuzz.mtlx";

/// Limits that keep one fuzz input's work small (a fuzzer looks for crashes, not for slow
/// inputs, which the limits of the real options bound anyway).
fn load_options() -> LoadOptions {
    LoadOptions {
        use_env_search_path: false,
        max_file_bytes: 1 << 20,
        ..Default::default()
    }
}

fn build_options(params: Vec<String>, fold: bool) -> BuildOptions {
    BuildOptions {
        params,
        fold,
        max_nodes: 20_000,
        max_nesting: 64,
        // The generators write non-finite values too.
        nonfinite_literals: true,
        ..Default::default()
    }
}

/// A fresh texture store (one per input, so nothing carries over between inputs) that may
/// open nothing outside the working folder's `fuzz-textures` (which does not exist): texture
/// nodes bind, fail to decode and give their defaults.
fn store() -> Arc<TextureStore> {
    TextureStore::new(texture::StoreOptions {
        search_paths: vec!["fuzz-textures".into()],
        ..Default::default()
    })
}

/// The library, built once per process.
fn stdlib() -> &'static Library {
    static LIB: OnceLock<Library> = OnceLock::new();
    LIB.get_or_init(Library::stdlib)
}

/// Panics unless every diagnostic of `e` names [`FILE`] or the built-in library with a
/// line: bad input must get an error that says where.
fn check_error(e: &diag::Error, text: &str) {
    for d in &e.diagnostics {
        let file = &*d.span.file;
        // The built-in library and its texture graphs have spans of their own.
        let placed = (file == FILE && d.span.line >= 1) || file.starts_with("<builtin");
        assert!(
            placed && !d.message.is_empty() && !d.message.starts_with("internal"),
            "a diagnostic without a position: {d}\n--- document ---\n{text}"
        );
    }
}

/// Loads, resolves and builds `text`; `Some` with the document, its library and graph when
/// all of it succeeds.
fn front_to_ir(text: &str, req: &Request, opts: &BuildOptions) -> Option<ir::Graph> {
    let doc = match front::load_str(text, FILE, &load_options()) {
        Ok(d) => Arc::new(d),
        Err(e) => {
            check_error(&e, text);
            return None;
        }
    };
    let lib = match stdlib().for_document(&doc) {
        Ok(l) => l,
        Err(e) => {
            check_error(&e, text);
            return None;
        }
    };
    match ir::build(&lib, &doc, req, opts) {
        Ok(g) => {
            assert_eq!(g.validate(), Ok(()), "invalid IR\n--- document ---\n{text}");
            Some(g)
        }
        Err(e) => {
            check_error(&e, text);
            None
        }
    }
}

/// How far an input got.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Reached {
    /// The generator ran out of bytes, or the bytes are not UTF-8.
    Nothing,
    /// Refused with a placed diagnostic (load, resolve, IR build or texture binding).
    Refused,
    /// The IR was built (and, for [`compile`], the JIT refused it with a message).
    Built,
    /// Compiled and evaluated.
    Evaluated,
}

/// Fuzz target `loader`: arbitrary bytes as a document.
pub fn loader(data: &[u8]) -> Reached {
    let Ok(text) = std::str::from_utf8(data) else {
        return Reached::Nothing;
    };
    let Some(g) = front_to_ir(text, &Request::All, &build_options(vec![], true)) else {
        return Reached::Refused;
    };
    match texture::bind(&g, &store()) {
        Ok(_) => Reached::Built,
        Err(e) => {
            check_error(&e, text);
            Reached::Refused
        }
    }
}

// ------------------------------------------------------------------------------------------
// Random documents
// ------------------------------------------------------------------------------------------

/// Every nodedef of the library (what [`compile`] instantiates).
fn all_defs() -> &'static [Arc<NodeDef>] {
    static ALL: OnceLock<Vec<Arc<NodeDef>>> = OnceLock::new();
    ALL.get_or_init(|| stdlib().nodedefs().to_vec())
}

/// Native ops other than textures and convolutions whose one-node documents the
/// interpreter accepts (what [`differential`] instantiates); found once per process.
fn native_defs() -> &'static [Arc<NodeDef>] {
    static NATIVE: OnceLock<Vec<Arc<NodeDef>>> = OnceLock::new();
    NATIVE.get_or_init(|| {
        let lib = stdlib();
        all_defs()
            .iter()
            .filter(|nd| {
                let Some(Impl::Native(op)) =
                    lib.by_name(&nd.name).and_then(|id| lib.implementation(id))
                else {
                    return false;
                };
                if Op::TEXTURE_AND_CONVOLUTION.contains(&op) {
                    return false;
                }
                let text = one_node_doc(nd);
                let req =
                    Request::Paths((0..nd.outputs.len()).map(|k| format!("ng/o{k}")).collect());
                front_to_ir(&text, &req, &build_options(vec![], false))
                    .is_some_and(|g| Interp::<f32>::new(&g).is_ok())
            })
            .cloned()
            .collect()
    })
}

fn one_node_doc(nd: &NodeDef) -> String {
    let mut t = String::from("<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n");
    t += "<nodegraph name=\"ng\">\n";
    let _ = writeln!(
        t,
        "<{} name=\"n\" type=\"{}\" nodedef=\"{}\" />",
        nd.node,
        nd.ty().name(),
        nd.name
    );
    for (k, o) in nd.outputs.iter().enumerate() {
        let _ = writeln!(t, "{}", output_tag(k, &o.ty, "n", port(nd, &o.name)));
    }
    t += "</nodegraph>\n</materialx>\n";
    t
}

/// Geometry the random nodes can read: name, element text, type.
const GEOMETRY: &[(&str, &str, &str)] = &[
    ("g_uv", "<texcoord name=\"g_uv\" type=\"vector2\" />", "vector2"),
    (
        "g_pw",
        "<position name=\"g_pw\" type=\"vector3\"><input name=\"space\" type=\"string\" value=\"world\" /></position>",
        "vector3",
    ),
    (
        "g_n",
        "<normal name=\"g_n\" type=\"vector3\"><input name=\"space\" type=\"string\" value=\"object\" /></normal>",
        "vector3",
    ),
    ("g_t", "<time name=\"g_t\" type=\"float\" />", "float"),
    (
        "g_u",
        "<extract name=\"g_u\" type=\"float\"><input name=\"in\" type=\"vector2\" nodename=\"g_uv\" /><input name=\"index\" type=\"integer\" value=\"0\" /></extract>",
        "float",
    ),
    (
        "g_c3",
        "<convert name=\"g_c3\" type=\"color3\"><input name=\"in\" type=\"vector3\" nodename=\"g_pw\" /></convert>",
        "color3",
    ),
    (
        "g_c4",
        "<convert name=\"g_c4\" type=\"color4\"><input name=\"in\" type=\"vector3\" nodename=\"g_n\" /></convert>",
        "color4",
    ),
    (
        "g_v4",
        "<convert name=\"g_v4\" type=\"vector4\"><input name=\"in\" type=\"vector3\" nodename=\"g_pw\" /></convert>",
        "vector4",
    ),
    (
        "g_i",
        "<floor name=\"g_i\" type=\"integer\"><input name=\"in\" type=\"float\" nodename=\"g_u\" /></floor>",
        "integer",
    ),
    (
        "g_b",
        "<ifgreater name=\"g_b\" type=\"boolean\"><input name=\"value1\" type=\"float\" nodename=\"g_u\" /><input name=\"value2\" type=\"float\" value=\"0.5\" /></ifgreater>",
        "boolean",
    ),
];

/// Floats the generator favours: the special values of issue 8's sweep and ordinary ones.
const SPECIAL_F32: &[f32] = &[
    0.0,
    -0.0,
    1.0,
    -1.0,
    0.5,
    2.0,
    f32::NAN,
    f32::INFINITY,
    f32::NEG_INFINITY,
    f32::MAX,
    f32::MIN_POSITIVE,
    1e-45,
    -1e-45,
    1e-38,
    1e30,
    -1e30,
    3.0e9,
    1e7,
];

fn f32_value(u: &mut Unstructured) -> ArbResult<f32> {
    Ok(if u.ratio(1, 2)? {
        *u.choose(SPECIAL_F32)?
    } else {
        f32::from_bits(u.arbitrary()?)
    })
}

fn i32_value(u: &mut Unstructured) -> ArbResult<i32> {
    Ok(match u.int_in_range(0..=3)? {
        0 => *u.choose(&[0, 1, -1, 2, 3, i32::MIN, i32::MAX])?,
        _ => u.int_in_range(-4..=12)?,
    })
}

const SPACES: &[&str] = &["model", "object", "world"];

/// A value text for input `p` (valid for its type), or `None` to leave it to its default.
fn value_text(u: &mut Unstructured, p: &PortDef) -> ArbResult<Option<String>> {
    if let Some(n) = p.ty.lanes() {
        let mut lanes = vec![];
        for _ in 0..n {
            lanes.push(format!("{:?}", f32_value(u)?));
        }
        return Ok(Some(lanes.join(", ")));
    }
    Ok(match &p.ty {
        Type::Integer => {
            if p.name == "octaves" {
                // A loop count: keep the work per input small.
                Some(u.int_in_range(-1..=8)?.to_string())
            } else if let Some(v) = p
                .enum_values
                .as_deref()
                .filter(|v| !split_menu(v).is_empty())
            {
                let m = split_menu(v);
                Some(if u.ratio(7, 8)? {
                    u.choose(&m)?.to_string()
                } else {
                    i32_value(u)?.to_string()
                })
            } else {
                Some(i32_value(u)?.to_string())
            }
        }
        Type::Boolean => Some(bool::to_string(&u.arbitrary()?)),
        Type::String => {
            if let Some(names) = p
                .enum_names
                .as_deref()
                .filter(|n| !split_menu(n).is_empty())
            {
                Some(u.choose(&split_menu(names))?.to_string())
            } else if p.name.ends_with("space") {
                Some(u.choose(SPACES)?.to_string())
            } else {
                None
            }
        }
        Type::Filename => Some(
            u.choose(&[
                "missing.png",
                "fuzz-textures/a.exr",
                "",
                "/etc/passwd",
                "../x.png",
            ])?
            .to_string(),
        ),
        _ => None,
    })
}

/// Malformed or surprising attribute values for [`compile`].
const JUNK: &[&str] = &[
    "",
    "abc",
    "1,",
    ",",
    "1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17",
    "1e99999",
    "-nan",
    "0x10",
    "true",
    "  1 ,\t2 ",
    "2147483648",
    "&amp;&lt;",
    "\u{1F600}",
];

const TYPES: &[&str] = &[
    "float",
    "color3",
    "color4",
    "vector2",
    "vector3",
    "vector4",
    "matrix33",
    "matrix44",
    "integer",
    "boolean",
    "string",
    "filename",
    "surfaceshader",
    "material",
    "BSDF",
    "floatarray",
    "nosuchtype",
    "",
];

fn attr_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// A random document and what to ask of it.
struct RandomDoc {
    text: String,
    params: Vec<String>,
    /// Output paths.
    outputs: Vec<String>,
}

/// Generates a document. `typed`: every connection has the right type, every value is
/// valid and nodes come from [`native_defs`]; otherwise anything goes.
fn random_doc(u: &mut Unstructured, typed: bool) -> ArbResult<RandomDoc> {
    let defs = if typed { native_defs() } else { all_defs() };
    let mut text = String::from("<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n");
    // Where the nodes go: a nodegraph (`ng/...`), or the top level; in `compile`, sometimes
    // the body of a functional nodegraph instantiated once at the top level.
    let layout = if typed { 0 } else { u.int_in_range(0..=2)? };
    let (prefix, scope) = match layout {
        0 => ("ng/", "ng"),
        1 => ("", ""),
        _ => ("", "NG_fuzz"),
    };
    let mut body = String::new();
    let mut avail: Vec<(String, Option<String>, Type)> = vec![];
    let mut read = vec![];
    for (name, elem, ty) in GEOMETRY {
        if typed || u.ratio(3, 4)? {
            body += elem;
            body += "\n";
            avail.push((name.to_string(), None, Type::from_name(ty)));
            read.push(true);
        }
    }
    let geometry = avail.len();
    let mut params = vec![];
    let n = u.int_in_range(1..=if typed { 40 } else { 24 })?;
    for i in 0..n {
        if u.is_empty() {
            break;
        }
        let nd = u.choose(defs)?.clone();
        let name = format!("n{i}");
        let ty_name = if typed || u.ratio(15, 16)? {
            nd.ty().name().to_string()
        } else {
            u.choose(TYPES)?.to_string()
        };
        let explicit_def = typed || u.ratio(3, 4)?;
        let _ = write!(
            body,
            "<{} name=\"{name}\" type=\"{}\"",
            nd.node,
            attr_escape(&ty_name)
        );
        if explicit_def {
            let _ = write!(body, " nodedef=\"{}\"", nd.name);
        }
        body += ">";
        for p in &nd.inputs {
            match u.int_in_range(0..=5)? {
                // The default.
                0 | 1 => {}
                // A constant.
                2 | 3 => {
                    let v = if !typed && u.ratio(1, 16)? {
                        Some(u.choose(JUNK)?.to_string())
                    } else {
                        value_text(u, p)?
                    };
                    if let Some(v) = v {
                        // Strings and filenames are not run-time parameters.
                        let settable =
                            p.ty.lanes().is_some() || matches!(p.ty, Type::Integer | Type::Boolean);
                        if (settable || !typed) && u.ratio(1, 3)? {
                            params.push(format!("{prefix}{name}/{}", p.name));
                        }
                        let _ = write!(
                            body,
                            "<input name=\"{}\" type=\"{}\" value=\"{}\" />",
                            p.name,
                            p.ty.name(),
                            attr_escape(&v)
                        );
                    }
                }
                // A connection to an earlier output.
                4 => {
                    // In `compile`, one connection in eight may have any type.
                    let any_type = !typed && u.ratio(1, 8)?;
                    let candidates: Vec<usize> = (0..avail.len())
                        .filter(|&k| any_type || avail[k].2 == p.ty)
                        .collect();
                    if candidates.is_empty() {
                        continue;
                    }
                    let k = *u.choose(&candidates)?;
                    read[k] = true;
                    let (src, port, _) = &avail[k];
                    let port = port
                        .as_ref()
                        .map(|p| format!(" output=\"{p}\""))
                        .unwrap_or_default();
                    let _ = write!(
                        body,
                        "<input name=\"{}\" type=\"{}\" nodename=\"{src}\"{port} />",
                        p.name,
                        p.ty.name()
                    );
                }
                // An interface name: the functional nodegraph's `in` (a float), or one
                // that does not exist.
                _ => {
                    if typed || (layout != 2 && u.ratio(3, 4)?) {
                        continue;
                    }
                    let iface = if p.ty == Type::Float && u.ratio(3, 4)? {
                        "in"
                    } else {
                        *u.choose(&["in", "amount", "nosuch", ""])?
                    };
                    let _ = write!(
                        body,
                        "<input name=\"{}\" type=\"{}\" interfacename=\"{iface}\" />",
                        p.name,
                        p.ty.name()
                    );
                }
            }
        }
        let _ = writeln!(body, "</{}>", nd.node);
        for o in &nd.outputs {
            avail.push((
                name.clone(),
                port(&nd, &o.name).map(String::from),
                o.ty.clone(),
            ));
            read.push(false);
        }
    }
    // Outputs: every node output nothing reads, and the last node's.
    let last = avail.len();
    let mut outs = vec![];
    for k in geometry..last {
        let is_last = avail[k].0 == avail[last - 1].0;
        if (!read[k] || is_last) && outs.len() < 16 {
            outs.push(k);
        }
    }
    let mut outputs = vec![];
    match layout {
        0 | 1 => {
            if layout == 0 {
                text += "<nodegraph name=\"ng\">\n";
            }
            text += &body;
            for (j, &k) in outs.iter().enumerate() {
                let (src, port, ty) = &avail[k];
                let _ = writeln!(text, "{}", output_tag(j, ty, src, port.as_deref()));
                outputs.push(format!("{prefix}o{j}"));
            }
            if layout == 0 {
                text += "</nodegraph>\n";
            }
        }
        _ => {
            // A functional nodegraph with one float input `in` and its first output, used
            // by one instance at the top level.
            let Some(&k) = outs.first() else {
                return Ok(RandomDoc {
                    text: text + "</materialx>\n",
                    params,
                    outputs,
                });
            };
            let ty = avail[k].2.clone();
            let _ = writeln!(
                text,
                "<nodedef name=\"ND_fuzz\" node=\"fuzznode\"><input name=\"in\" type=\"float\" value=\"0.25\" /><output name=\"out\" type=\"{}\" /></nodedef>",
                ty.name()
            );
            let _ = writeln!(text, "<nodegraph name=\"{scope}\" nodedef=\"ND_fuzz\">");
            text += &body;
            let (src, port, _) = &avail[k];
            let port = port
                .as_ref()
                .map(|p| format!(" output=\"{p}\""))
                .unwrap_or_default();
            let _ = writeln!(
                text,
                "<output name=\"out\" type=\"{}\" nodename=\"{src}\"{port} />\n</nodegraph>",
                ty.name()
            );
            let _ = writeln!(
                text,
                "<fuzznode name=\"top\" type=\"{}\"><input name=\"in\" type=\"float\" value=\"0.75\" /></fuzznode>",
                ty.name()
            );
            let _ = writeln!(
                text,
                "<output name=\"out\" type=\"{}\" nodename=\"top\" />",
                ty.name()
            );
            outputs.push("out".into());
            // Parameters of nodes inside a nodegraph implementation are not addressable.
            params.clear();
        }
    }
    text += "</materialx>\n";
    Ok(RandomDoc {
        text,
        params,
        outputs,
    })
}

/// A shading context from the fuzzer's bytes: a bake pixel, or every field filled.
fn random_context(u: &mut Unstructured) -> ArbResult<ShadingContext> {
    if u.ratio(1, 3)? {
        let col = u.int_in_range(0..=4)?;
        let row = u.int_in_range(0..=4)?;
        return Ok(ShadingContext::bake_pixel(col, row, 5, 5));
    }
    let mut c = ShadingContext::default();
    let identity = u.ratio(1, 2)?;
    for x in c.floats_mut(!identity) {
        *x = f32_value(u)?;
    }
    Ok(c)
}

/// Fuzz target `compile`: a structured random document, compiled and evaluated.
pub fn compile(data: &[u8]) -> Reached {
    let mut u = Unstructured::new(data);
    let Ok(doc) = random_doc(&mut u, false) else {
        return Reached::Nothing;
    };
    let fold = u.arbitrary().unwrap_or(true);
    let opt = *u
        .choose(&[OptLevel::None, OptLevel::Speed, OptLevel::Fast])
        .unwrap_or(&OptLevel::Speed);
    let isa = if u.ratio(1, 4).unwrap_or(false) {
        Isa::Baseline
    } else {
        Isa::Host
    };
    let req = if u.arbitrary().unwrap_or(false) {
        Request::All
    } else {
        Request::Paths(doc.outputs.clone())
    };
    let Some(g) = front_to_ir(&doc.text, &req, &build_options(doc.params.clone(), fold)) else {
        return Reached::Refused;
    };
    let bound = match texture::bind(&g, &store()) {
        Ok(b) => b,
        Err(e) => {
            check_error(&e, &doc.text);
            return Reached::Refused;
        }
    };
    let ctx = random_context(&mut u).unwrap_or_default();
    match with_isa(isa, || CompiledMaterial::compile_bound(&g, opt, &bound)) {
        Ok(cm) => {
            let mut buf = vec![0f32; cm.lanes()];
            cm.eval_into(&ctx, &mut buf);
            // The interpreter may refuse what the host evaluates (opaque shaders).
            if let Ok(mut it) = Interp::<f32>::with_store(&g, &store()) {
                let _ = it.eval(&ctx);
            }
            Reached::Evaluated
        }
        Err(e) => {
            assert!(
                !e.to_string().is_empty(),
                "an empty codegen error\n--- document ---\n{}",
                doc.text
            );
            Reached::Built
        }
    }
}

fn same(a: f32, b: f32) -> bool {
    (a.is_nan() && b.is_nan()) || a.to_bits() == b.to_bits()
}

/// A new value of the same type as `v`, from the fuzzer's bytes.
fn random_value(u: &mut Unstructured, v: &Value) -> ArbResult<Value> {
    Ok(match v {
        Value::Floats(t, l) => {
            let mut lanes = vec![];
            for _ in 0..l.len() {
                lanes.push(f32_value(u)?);
            }
            Value::Floats(t.clone(), lanes)
        }
        Value::Integer(_) => Value::Integer(i32_value(u)?.clamp(-1, 8)),
        Value::Boolean(_) => Value::Boolean(u.arbitrary()?),
        other => other.clone(),
    })
}

/// Fuzz target `differential`: the JIT against the f32 interpreter, bit for bit. Returns
/// the number of output values compared.
pub fn differential(data: &[u8]) -> usize {
    let mut u = Unstructured::new(data);
    let Ok(doc) = random_doc(&mut u, true) else {
        return 0;
    };
    let fold = u.arbitrary().unwrap_or(false);
    let opt = if u.arbitrary().unwrap_or(true) {
        OptLevel::Speed
    } else {
        OptLevel::None
    };
    let isa = if u.ratio(1, 4).unwrap_or(false) {
        Isa::Baseline
    } else {
        Isa::Host
    };
    let req = Request::Paths(doc.outputs.clone());
    let g = front_to_ir(&doc.text, &req, &build_options(doc.params.clone(), fold))
        .unwrap_or_else(|| panic!("a typed random document does not build:\n{}", doc.text));
    let Ok(mut it) = Interp::<f32>::new(&g) else {
        return 0;
    };
    let mut compared = 0;
    let mut cm = with_isa(isa, || CompiledMaterial::compile(&g, opt))
        .unwrap_or_else(|e| panic!("JIT compile error {e}\n--- document ---\n{}", doc.text));
    let mut buf = vec![0f32; cm.lanes()];
    let points = u.int_in_range(1..=4).unwrap_or(1);
    for round in 0..2 {
        if round == 1 {
            if g.params.is_empty() {
                break;
            }
            for (i, p) in g.params.iter().enumerate() {
                let Ok(v) = random_value(&mut u, &p.default) else {
                    break;
                };
                cm.set_param(i, &v).expect("JIT set_param");
                it.set_param(i, &v).expect("interp set_param");
            }
        }
        let ctxs: Vec<ShadingContext> = (0..points)
            .map(|_| random_context(&mut u).unwrap_or_default())
            .collect();
        // The batch function (four points per call) gives every point the scalar bits.
        let lanes = cm.lanes();
        let mut batch = vec![0f32; ctxs.len() * lanes];
        cm.eval_batch(&ctxs, &mut batch);
        for (i, ctx) in ctxs.iter().enumerate() {
            let ctx = ctx.clone();
            cm.eval_into(&ctx, &mut buf);
            let b = &batch[i * lanes..(i + 1) * lanes];
            assert!(
                b.iter().zip(&buf).all(|(a, b)| same(*a, *b)),
                "BATCH MISMATCH ({opt:?}, fold {fold}, round {round}) at point {i}:\n  \
                 batch  {b:?}\n  scalar {buf:?}\n--- document ---\n{}",
                doc.text
            );
            let want = it.eval(&ctx);
            assert_eq!(
                cm.outputs().len(),
                want.len(),
                "output counts\n{}",
                doc.text
            );
            for (slot, w) in cm.outputs().iter().zip(&want) {
                // A value-less shader (Null) is six zero words in the JIT's layout.
                let words = w.output_words().or_else(|| {
                    w.lanes_f64(&slot.ty)
                        .map(|l| l.into_iter().map(|x| x as f32).collect())
                });
                let Some(w) = words else {
                    assert_eq!(
                        slot.lanes, 0,
                        "{} ({}) has no words in the interpreter: {w:?}",
                        slot.name, slot.ty
                    );
                    continue;
                };
                let got = &buf[slot.offset..slot.offset + slot.lanes];
                assert!(
                    got.len() == w.len() && got.iter().zip(&w).all(|(a, b)| same(*a, *b)),
                    "MISMATCH ({opt:?}, fold {fold}, round {round}) at output {} ({}):\n  \
                     jit    {got:?}\n  interp {w:?}\n  context {ctx:?}\n--- document ---\n{}\
                     --- params ---\n{:?}",
                    slot.name,
                    slot.ty,
                    doc.text,
                    doc.params,
                );
                compared += 1;
            }
        }
    }
    compared
}
