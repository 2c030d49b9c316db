//! Property-based random graphs: the JIT against the f32 interpreter.
//!
//! proptest generates random documents: one nodegraph of 1 to 60 nodes, each an instance of a
//! random stdlib nodedef that the interpreter implements (texture, convolution and bump nodes
//! excluded). Every input is left to its default, set to a random constant of its type
//! (ordinary values mixed with 0, -0, +-1, 1e-38, 1e-45, 1e30, +-inf, NaN, i32::MIN/MAX, ...;
//! enumerated strings only take their valid choices), kept as a run-time parameter, connected to
//! an earlier node's output of the same type, or fed from the geometry (texture coordinates,
//! positions, normal, time and what a few nodes derive from them, so that values vary per
//! shading point). The last few nodes and every node no other node reads go to outputs.
//!
//! Each document is built (without folding, and with folding in some cases), compiled at
//! `OptLevel::None` or `OptLevel::Speed` (alternately), and evaluated at bake pixels and at
//! extreme shading contexts (NaN, infinities, -0, denormals, huge values, named geometric
//! properties, random contexts), before and after changing the run-time parameters. The JIT
//! must give the interpreter's bits (NaN equals NaN) for every output. A document that does not
//! load, build, interpret or compile is a failure too (a generator bug or a compiler bug).
//!
//! A graph is a `Vec` of node recipes whose connections are indices taken modulo the earlier
//! outputs of the right type, so proptest's shrinking (fewer nodes, fewer set inputs, simpler
//! values) always yields valid, smaller documents; a failure reports the minimal document, the
//! shading point and both results. `MXJIT_RANDOM_CASES` overrides the number of cases.

use std::cell::{Cell, RefCell};
use std::collections::BTreeSet;
use std::fmt::Write as _;
use std::sync::{Arc, OnceLock};

use mxjit::codegen::{CompiledMaterial, OptLevel};
use mxjit::interp::Interp;
use mxjit::ir::{self, Request};
use mxjit::library::nodedef::NodeDef;
use mxjit::library::{is_closure, Impl, Library};
use mxjit::ops::Op;
use mxjit::types::{Type, Value};
use mxjit_cli::synth::{output_tag, port, split_menu};
use mxjit_runtime::context::{GeomProp, GeomPropValue};
use mxjit_runtime::ShadingContext;
use proptest::prelude::*;
use proptest::sample::{select, Index};
use proptest::test_runner::{Config, TestCaseError, TestError, TestRunner};

/// Cases per run: about 25 s in the dev profile on a shared 2-core machine (1000 cases took
/// 30 s at a load average of 3.5).
const CASES: u32 = 800;
/// Most random nodes in a graph.
const MAX_NODES: usize = 60;

// ------------------------------------------------------------------------------------------
// The nodedefs a graph is made of
// ------------------------------------------------------------------------------------------

/// Texture, convolution and bump nodes: not part of the random graphs (they need files and
/// constant kernel sizes; tests/mxjit/textures.rs and tests/mxjit/jit_testsuite.rs compare them).
const EXCLUDED: &[Op] = Op::TEXTURE_AND_CONVOLUTION;

struct Pool {
    lib: Library,
    defs: Vec<Arc<NodeDef>>,
    max_inputs: usize,
}

/// Every stdlib nodedef implemented by a native op that is not excluded and that the
/// interpreter accepts (checked on a one-node document per nodedef).
fn pool() -> &'static Pool {
    static POOL: OnceLock<Pool> = OnceLock::new();
    POOL.get_or_init(|| {
        let lib = Library::stdlib();
        let mut defs = vec![];
        let mut unbuildable = vec![];
        for (i, nd) in lib.nodedefs().iter().enumerate() {
            let id = lib.by_name(&nd.name).unwrap();
            assert_eq!(id.0 as usize, i);
            let Some(Impl::Native(op)) = lib.implementation(id) else {
                continue;
            };
            if EXCLUDED.contains(&op) {
                continue;
            }
            let mut text = String::from("<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n");
            text += "  <nodegraph name=\"ng\">\n";
            writeln!(text, "    {}", open_tag(nd, "n")).unwrap();
            text += "    </";
            text += &nd.node;
            text += ">\n";
            for (k, o) in nd.outputs.iter().enumerate() {
                writeln!(text, "    {}", output_tag(k, &o.ty, "n", port(nd, &o.name))).unwrap();
            }
            text += "  </nodegraph>\n</materialx>\n";
            let doc =
                Arc::new(mxjit::front::load_str(&text, "one.mtlx", &Default::default()).unwrap());
            let dlib = lib.for_document(&doc).unwrap();
            let opts = ir::BuildOptions {
                fold: false,
                ..Default::default()
            };
            let req = Request::Paths((0..nd.outputs.len()).map(|k| format!("ng/o{k}")).collect());
            match ir::build(&dlib, &doc, &req, &opts) {
                Ok(g) => {
                    if Interp::<f32>::new(&g).is_ok() {
                        defs.push(nd.clone());
                    }
                }
                Err(e) => unbuildable.push(format!("{}: {e}", nd.name)),
            }
        }
        assert!(
            unbuildable.is_empty(),
            "one-node documents that do not build:\n{}",
            unbuildable.join("\n")
        );
        let max_inputs = defs.iter().map(|d| d.inputs.len()).max().unwrap();
        Pool {
            lib,
            defs,
            max_inputs,
        }
    })
}

fn open_tag(nd: &NodeDef, name: &str) -> String {
    let ty = nd.ty();
    format!(
        "<{} name=\"{name}\" type=\"{}\" nodedef=\"{}\">",
        nd.node,
        ty.name(),
        nd.name
    )
}

// ------------------------------------------------------------------------------------------
// Geometry: fixed nodes the random ones can read (emitted only when used)
// ------------------------------------------------------------------------------------------

/// A geometry node: name, nodedef, inputs (name, type, value or `@node`).
type PreDef = (
    &'static str,
    &'static str,
    &'static [(&'static str, &'static str, &'static str)],
);

const PREAMBLE: &[PreDef] = &[
    ("g_uv", "ND_texcoord_vector2", &[]),
    ("g_uvw", "ND_texcoord_vector3", &[]),
    (
        "g_pw",
        "ND_position_vector3",
        &[("space", "string", "world")],
    ),
    (
        "g_po",
        "ND_position_vector3",
        &[("space", "string", "object")],
    ),
    ("g_n", "ND_normal_vector3", &[("space", "string", "world")]),
    ("g_t", "ND_time_float", &[]),
    (
        "g_u",
        "ND_extract_vector2",
        &[("in", "vector2", "@g_uv"), ("index", "integer", "0")],
    ),
    (
        "g_v",
        "ND_extract_vector2",
        &[("in", "vector2", "@g_uv"), ("index", "integer", "1")],
    ),
    (
        "g_c3",
        "ND_convert_vector3_color3",
        &[("in", "vector3", "@g_pw")],
    ),
    (
        "g_c4",
        "ND_convert_vector3_color4",
        &[("in", "vector3", "@g_po")],
    ),
    (
        "g_v4",
        "ND_convert_vector3_vector4",
        &[("in", "vector3", "@g_uvw")],
    ),
    (
        "g_u8",
        "ND_multiply_float",
        &[("in1", "float", "@g_u"), ("in2", "float", "8")],
    ),
    ("g_i", "ND_floor_integer", &[("in", "float", "@g_u8")]),
    (
        "g_b",
        "ND_ifgreater_boolean",
        &[("value1", "float", "@g_u"), ("value2", "float", "@g_v")],
    ),
    (
        "g_m3",
        "ND_creatematrix_vector3_matrix33",
        &[
            ("in1", "vector3", "@g_pw"),
            ("in2", "vector3", "@g_n"),
            ("in3", "vector3", "@g_uvw"),
        ],
    ),
    (
        "g_m4",
        "ND_creatematrix_vector3_matrix44",
        &[
            ("in1", "vector3", "@g_pw"),
            ("in2", "vector3", "@g_n"),
            ("in3", "vector3", "@g_uvw"),
            ("in4", "vector3", "@g_po"),
        ],
    ),
];

struct Pre {
    name: &'static str,
    ty: Type,
    xml: String,
    /// Geometry nodes it reads (earlier in [`PREAMBLE`]).
    deps: Vec<usize>,
}

fn preamble() -> &'static [Pre] {
    static PRE: OnceLock<Vec<Pre>> = OnceLock::new();
    PRE.get_or_init(|| {
        let lib = &pool().lib;
        let mut out: Vec<Pre> = vec![];
        for (name, def, inputs) in PREAMBLE {
            let nd = lib.get(lib.by_name(def).unwrap());
            let mut xml = open_tag(nd, name);
            let mut deps = vec![];
            for (input, ty, v) in inputs.iter() {
                match v.strip_prefix('@') {
                    Some(node) => {
                        deps.push(out.iter().position(|p| p.name == node).unwrap());
                        write!(
                            xml,
                            r#"<input name="{input}" type="{ty}" nodename="{node}" />"#
                        )
                    }
                    None => write!(xml, r#"<input name="{input}" type="{ty}" value="{v}" />"#),
                }
                .unwrap();
            }
            write!(xml, "</{}>", nd.node).unwrap();
            out.push(Pre {
                name,
                ty: nd.ty(),
                xml,
                deps,
            });
        }
        out
    })
}

// ------------------------------------------------------------------------------------------
// Recipes (what proptest generates and shrinks)
// ------------------------------------------------------------------------------------------

#[derive(Clone, Debug)]
struct ConstRecipe {
    /// Lanes, cycled to the input's lane count.
    floats: Vec<f32>,
    int: i32,
    boolean: bool,
    /// The choice among enumerated values.
    choice: Index,
    /// Keep the input as a run-time parameter.
    param: bool,
}

#[derive(Clone, Debug)]
enum InRecipe {
    Default,
    Const(ConstRecipe),
    /// An earlier node's output of the input's type, modulo their count (else as `Geom`).
    Connect(Index),
    /// A geometry output of the input's type, modulo their count (else as `Connect`).
    Geom(Index),
}

#[derive(Clone, Debug)]
struct NodeRecipe {
    def: Index,
    /// By input position; missing ones are defaults.
    inputs: Vec<InRecipe>,
}

#[derive(Clone, Debug)]
struct CtxRecipe {
    /// Cycled over every float field of the context.
    values: Vec<f32>,
    identity_transforms: bool,
    geomprops: bool,
}

#[derive(Clone, Debug)]
struct Case {
    nodes: Vec<NodeRecipe>,
    /// The last `last_outputs` nodes go to outputs (besides every node nothing reads).
    last_outputs: usize,
    /// `OptLevel::Speed` for the unfolded build (the folded one takes the other level).
    speed: bool,
    /// Also build, compile and compare with folding.
    also_fold: bool,
    contexts: Vec<CtxRecipe>,
}

const SPECIAL_F32: &[f32] = &[
    0.0,
    -0.0,
    1.0,
    -1.0,
    0.5,
    2.0,
    1e-38,
    -1e-38,
    1e-45,
    -1e-45,
    1e30,
    -1e30,
    f32::INFINITY,
    f32::NEG_INFINITY,
    f32::NAN,
    f32::MAX,
    f32::MIN,
    f32::MIN_POSITIVE,
    f32::EPSILON,
    16777216.0,
    0.99999994,
    3e9,
    -3e9,
];

const SPECIAL_I32: &[i32] = &[
    0,
    1,
    -1,
    2,
    i32::MIN,
    i32::MAX,
    i32::MIN + 1,
    i32::MAX - 1,
    16777217,
    -16777217,
];

fn f32s() -> impl Strategy<Value = f32> {
    prop_oneof![
        4 => -4.0f32..4.0,
        2 => (-4i32..=8).prop_map(|i| i as f32),
        3 => select(SPECIAL_F32),
        1 => -1.0e6f32..1.0e6,
        1 => any::<u32>().prop_map(f32::from_bits),
    ]
}

fn i32s() -> impl Strategy<Value = i32> {
    prop_oneof![
        4 => -4i32..=12,
        2 => select(SPECIAL_I32),
        1 => any::<i32>(),
    ]
}

fn const_recipe() -> impl Strategy<Value = ConstRecipe> {
    (
        prop::collection::vec(f32s(), 1..=16),
        i32s(),
        any::<bool>(),
        any::<Index>(),
        prop::bool::weighted(0.15),
    )
        .prop_map(|(floats, int, boolean, choice, param)| ConstRecipe {
            floats,
            int,
            boolean,
            choice,
            param,
        })
}

fn in_recipe() -> impl Strategy<Value = InRecipe> {
    prop_oneof![
        2 => Just(InRecipe::Default),
        3 => const_recipe().prop_map(InRecipe::Const),
        5 => any::<Index>().prop_map(InRecipe::Connect),
        2 => any::<Index>().prop_map(InRecipe::Geom),
    ]
}

fn node_recipe(max_inputs: usize) -> impl Strategy<Value = NodeRecipe> {
    (
        any::<Index>(),
        prop::collection::vec(in_recipe(), 0..=max_inputs),
    )
        .prop_map(|(def, inputs)| NodeRecipe { def, inputs })
}

fn ctx_recipe() -> impl Strategy<Value = CtxRecipe> {
    (
        prop::collection::vec(f32s(), 1..=24),
        any::<bool>(),
        any::<bool>(),
    )
        .prop_map(|(values, identity_transforms, geomprops)| CtxRecipe {
            values,
            identity_transforms,
            geomprops,
        })
}

fn case() -> impl Strategy<Value = Case> {
    (
        prop::collection::vec(node_recipe(pool().max_inputs), 1..=MAX_NODES),
        1usize..=4,
        any::<bool>(),
        prop::bool::weighted(0.4),
        prop::collection::vec(ctx_recipe(), 0..=3),
    )
        .prop_map(|(nodes, last_outputs, speed, also_fold, contexts)| Case {
            nodes,
            last_outputs,
            speed,
            also_fold,
            contexts,
        })
}

// ------------------------------------------------------------------------------------------
// From a recipe to a document
// ------------------------------------------------------------------------------------------

const SPACES: &[&str] = &["model", "object", "world"];
/// Names of the geometric properties the contexts may carry (and one they never do).
const GEOMPROPS: &[&str] = &[
    "gp_f", "gp_v2", "gp_c3", "gp_v4", "gp_i", "gp_b", "gp_s", "missing",
];

#[derive(Clone, Copy, PartialEq)]
enum Src {
    Pre(usize),
    Node(usize),
}

struct Avail {
    ty: Type,
    from: Src,
    port: Option<String>,
}

struct Rendered {
    text: String,
    /// Inputs kept as run-time parameters.
    params: Vec<String>,
    /// Nodes in the document (random and geometry).
    nodes: usize,
    outputs: usize,
    defs: Vec<usize>,
}

fn fmt_f32(x: f32) -> String {
    // Debug is the shortest text that parses back to the same bits ("-0.0", "1e-45", "inf",
    // "NaN").
    format!("{x:?}")
}

/// The value text of a constant for an input, or `None` to leave the input to its default.
fn const_text(p: &mxjit::library::nodedef::PortDef, c: &ConstRecipe) -> Option<String> {
    let ty = &p.ty;
    if let Some(n) = ty.lanes() {
        let lanes: Vec<String> = (0..n)
            .map(|k| fmt_f32(c.floats[k % c.floats.len()]))
            .collect();
        return Some(lanes.join(", "));
    }
    match ty {
        Type::Integer => {
            if p.name == "octaves" {
                // A loop count: keep it small (i32::MAX octaves with diminish 1 never ends).
                return Some((c.int.rem_euclid(10) - 1).to_string());
            }
            let menu: Option<Vec<String>> = match (&p.enum_values, &p.enum_names) {
                (Some(v), _) => Some(split_menu(v).into_iter().map(String::from).collect()),
                (None, Some(n)) => Some((0..split_menu(n).len()).map(|i| i.to_string()).collect()),
                (None, None) => None,
            };
            let menu = menu.filter(|m| !m.is_empty());
            match menu {
                // Mostly a valid choice; sometimes any integer (out-of-range selectors have
                // documented results).
                Some(m) => {
                    let k = c.choice.index(m.len() + 1);
                    Some(if k < m.len() {
                        m[k].clone()
                    } else {
                        c.int.to_string()
                    })
                }
                None => Some(c.int.to_string()),
            }
        }
        Type::Boolean => Some(c.boolean.to_string()),
        Type::String => {
            if let Some(names) = p.enum_names.as_deref() {
                let m = split_menu(names);
                Some(m[c.choice.index(m.len())].to_string())
            } else if p.name.ends_with("space") {
                Some(SPACES[c.choice.index(SPACES.len())].to_string())
            } else if p.name == "geomprop" {
                Some(GEOMPROPS[c.choice.index(GEOMPROPS.len())].to_string())
            } else {
                None
            }
        }
        _ => None,
    }
}

fn render(case: &Case) -> Rendered {
    let pool = pool();
    let pre = preamble();
    let mut avail: Vec<Avail> = pre
        .iter()
        .enumerate()
        .map(|(k, p)| Avail {
            ty: p.ty.clone(),
            from: Src::Pre(k),
            port: None,
        })
        .collect();
    let mut used_pre = vec![false; pre.len()];
    let mut consumed = vec![false; case.nodes.len()];
    let mut body = String::new();
    let mut params = vec![];
    let mut defs = vec![];
    let node_name = |f: Src| match f {
        Src::Pre(k) => pre[k].name.to_string(),
        Src::Node(i) => format!("n{i}"),
    };
    for (i, nr) in case.nodes.iter().enumerate() {
        let di = nr.def.index(pool.defs.len());
        defs.push(di);
        let nd = &pool.defs[di];
        let name = format!("n{i}");
        writeln!(body, "    {}", open_tag(nd, &name)).unwrap();
        for (j, p) in nd.inputs.iter().enumerate() {
            let r = nr.inputs.get(j).unwrap_or(&InRecipe::Default);
            let ty = p.ty.name();
            let pick = |idx: &Index, pre: bool| {
                let c: Vec<&Avail> = avail
                    .iter()
                    .filter(|a| a.ty == p.ty && matches!(a.from, Src::Pre(_)) == pre)
                    .collect();
                (!c.is_empty()).then(|| c[idx.index(c.len())])
            };
            // Strings and uniform inputs (geometry indices, spaces) are constants only.
            let connectable = (p.ty.lanes().is_some()
                || matches!(p.ty, Type::Integer | Type::Boolean)
                || p.ty.is_shader()
                || is_closure(&p.ty))
                && !p.uniform
                && p.name != "octaves";
            let src = match r {
                InRecipe::Default => None,
                InRecipe::Const(c) => const_text(p, c).map(|v| (Err(v), c.param)),
                InRecipe::Connect(idx) if connectable => pick(idx, false)
                    .or_else(|| pick(idx, true))
                    .map(|a| (Ok(a), false)),
                InRecipe::Geom(idx) if connectable => pick(idx, true)
                    .or_else(|| pick(idx, false))
                    .map(|a| (Ok(a), false)),
                InRecipe::Connect(_) | InRecipe::Geom(_) => None,
            };
            match src {
                None => {}
                Some((Err(value), param)) => {
                    writeln!(
                        body,
                        "      <input name=\"{}\" type=\"{ty}\" value=\"{value}\" />",
                        p.name
                    )
                    .unwrap();
                    if param
                        && (p.ty.lanes().is_some() || matches!(p.ty, Type::Integer | Type::Boolean))
                    {
                        params.push(format!("ng/{name}/{}", p.name));
                    }
                }
                Some((Ok(a), _)) => {
                    match a.from {
                        Src::Pre(k) => used_pre[k] = true,
                        Src::Node(n) => consumed[n] = true,
                    }
                    let port = a
                        .port
                        .as_ref()
                        .map(|o| format!(" output=\"{o}\""))
                        .unwrap_or_default();
                    writeln!(
                        body,
                        "      <input name=\"{}\" type=\"{ty}\" nodename=\"{}\"{port} />",
                        p.name,
                        node_name(a.from)
                    )
                    .unwrap();
                }
            }
        }
        writeln!(body, "    </{}>", nd.node).unwrap();
        for o in &nd.outputs {
            avail.push(Avail {
                ty: o.ty.clone(),
                from: Src::Node(i),
                port: port(nd, &o.name).map(String::from),
            });
        }
    }
    // Geometry nodes used, with what they read.
    for k in (0..pre.len()).rev() {
        if used_pre[k] {
            for &d in &pre[k].deps {
                used_pre[d] = true;
            }
        }
    }
    let mut text = String::from("<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n");
    text += "  <nodegraph name=\"ng\">\n";
    let mut nodes = case.nodes.len();
    for (k, p) in pre.iter().enumerate() {
        if used_pre[k] {
            writeln!(text, "    {}", p.xml).unwrap();
            nodes += 1;
        }
    }
    text += &body;
    let n = case.nodes.len();
    let mut outputs = 0;
    for (i, nr) in case.nodes.iter().enumerate() {
        if consumed[i] && i + case.last_outputs < n {
            continue;
        }
        let nd = &pool.defs[nr.def.index(pool.defs.len())];
        for o in &nd.outputs {
            writeln!(
                text,
                "    {}",
                output_tag(outputs, &o.ty, &format!("n{i}"), port(nd, &o.name))
            )
            .unwrap();
            outputs += 1;
        }
    }
    text += "  </nodegraph>\n</materialx>\n";
    Rendered {
        text,
        params,
        nodes,
        outputs,
        defs,
    }
}

// ------------------------------------------------------------------------------------------
// Shading contexts
// ------------------------------------------------------------------------------------------

/// Every float field of a context from `next`, in declaration order; the transforms too
/// unless `identity`.
fn filled_ctx(mut next: impl FnMut() -> f32, identity: bool) -> ShadingContext {
    let mut c = ShadingContext::default();
    c.floats_mut(!identity).for_each(|x| *x = next());
    c
}

fn with_geomprops(mut c: ShadingContext, mut next: impl FnMut() -> f32) -> ShadingContext {
    let mut floats = |name: &str, n: usize| GeomProp {
        name: name.into(),
        value: GeomPropValue::Floats((0..n).map(|_| next()).collect()),
    };
    c.geomprops = vec![
        floats("gp_f", 1),
        floats("gp_v2", 2),
        floats("gp_c3", 3),
        floats("gp_v4", 4),
        GeomProp {
            name: "gp_i".into(),
            value: GeomPropValue::Integer(-7),
        },
        GeomProp {
            name: "gp_b".into(),
            value: GeomPropValue::Boolean(true),
        },
        GeomProp {
            name: "gp_s".into(),
            value: GeomPropValue::String("abc".into()),
        },
    ];
    c
}

/// The fixed contexts every graph is evaluated at.
fn fixed_contexts() -> &'static [(String, ShadingContext)] {
    static CTX: OnceLock<Vec<(String, ShadingContext)>> = OnceLock::new();
    CTX.get_or_init(|| {
        let mut out = vec![];
        for (col, row) in [(0, 0), (2, 2), (4, 1), (1, 4), (3, 0)] {
            out.push((
                format!("ShadingContext::bake_pixel({col}, {row}, 5, 5)"),
                ShadingContext::bake_pixel(col, row, 5, 5),
            ));
        }
        out.push((
            "ShadingContext::default()".into(),
            ShadingContext::default(),
        ));
        for f in [
            f32::NAN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            -0.0,
            1e-45,
            -1e-38,
            1e30,
            -1e30,
            f32::MAX,
            -1.0,
        ] {
            out.push((
                format!("every field {f:?}, identity transforms"),
                filled_ctx(|| f, true),
            ));
        }
        for f in [f32::NAN, 1e30, -0.0] {
            out.push((
                format!("every field {f:?}, transforms too"),
                filled_ctx(|| f, false),
            ));
        }
        // An ordinary point with a non-trivial frame, transforms and named properties.
        let vals = [0.3f32, -0.7, 1.5, 0.25, -2.0, 0.9, 4.0, -0.125, 0.6];
        let mut k = 0;
        let mut next = || {
            k += 1;
            vals[k % vals.len()] * (1.0 + k as f32 / 16.0)
        };
        let c = filled_ctx(&mut next, false);
        out.push((
            "ordinary values, transforms, geomprops".into(),
            with_geomprops(c, &mut next),
        ));
        let c = ShadingContext::bake(0.375, 0.625);
        out.push((
            "ShadingContext::bake(0.375, 0.625) with geomprops NaN".into(),
            with_geomprops(c, || f32::NAN),
        ));
        out
    })
}

fn random_context(r: &CtxRecipe) -> ShadingContext {
    let mut k = 0;
    let mut next = || {
        let v = r.values[k % r.values.len()];
        k += 1;
        v
    };
    let c = filled_ctx(&mut next, r.identity_transforms);
    if r.geomprops {
        with_geomprops(c, next)
    } else {
        c
    }
}

// ------------------------------------------------------------------------------------------
// Running a case
// ------------------------------------------------------------------------------------------

fn same(a: f32, b: f32) -> bool {
    (a.is_nan() && b.is_nan()) || a.to_bits() == b.to_bits()
}

/// A different value of the same type, for changing run-time parameters.
fn other_value(v: &Value) -> Value {
    match v {
        Value::Floats(t, l) => Value::Floats(
            t.clone(),
            l.iter()
                .rev()
                .map(|x| if x.is_nan() { 0.75 } else { 0.5 - x })
                .collect(),
        ),
        Value::Integer(i) => Value::Integer(!*i),
        Value::Boolean(b) => Value::Boolean(!*b),
        v => v.clone(),
    }
}

#[derive(Default)]
struct Stats {
    graphs: usize,
    doc_nodes: usize,
    ir_nodes: usize,
    builds: usize,
    evaluations: usize,
    outputs_compared: usize,
    params: usize,
    defs: BTreeSet<usize>,
}

fn fail(r: &Rendered, what: String) -> TestCaseError {
    TestCaseError::fail(format!(
        "{what}\nrun-time parameters: {:?}\ndocument:\n{}",
        r.params, r.text
    ))
}

fn run_case(case: &Case, stats: &RefCell<Stats>) -> Result<(), TestCaseError> {
    let r = render(case);
    let doc = mxjit::front::load_str(&r.text, "random.mtlx", &Default::default()).map_err(|e| {
        fail(
            &r,
            format!("generator bug: the document does not load: {e}"),
        )
    })?;
    let doc = Arc::new(doc);
    let lib = pool()
        .lib
        .for_document(&doc)
        .map_err(|e| fail(&r, format!("generator bug: library: {e}")))?;
    let unfolded = if case.speed {
        OptLevel::Speed
    } else {
        OptLevel::None
    };
    let folded = if case.speed {
        OptLevel::None
    } else {
        OptLevel::Speed
    };
    let mut configs = vec![(false, unfolded)];
    if case.also_fold {
        configs.push((true, folded));
    }
    let mut contexts: Vec<(String, ShadingContext)> = fixed_contexts().to_vec();
    for c in &case.contexts {
        let ctx = random_context(c);
        contexts.push((format!("{ctx:?}"), ctx));
    }
    for (fold, opt) in configs {
        let cfg = format!("fold={fold}, {opt:?}");
        let opts = ir::BuildOptions {
            fold,
            params: r.params.clone(),
            nonfinite_literals: true,
            ..Default::default()
        };
        // Every output by path: `Request::All` skips nodegraph outputs of material nodes, as
        // MaterialX's `findRenderableElements` does.
        let req = Request::Paths((0..r.outputs).map(|k| format!("ng/o{k}")).collect());
        let g = ir::build(&lib, &doc, &req, &opts)
            .map_err(|e| fail(&r, format!("generator bug: IR build ({cfg}): {e}")))?;
        if g.outputs.len() != r.outputs {
            return Err(fail(
                &r,
                format!(
                    "IR ({cfg}) has {} outputs, the document {}",
                    g.outputs.len(),
                    r.outputs
                ),
            ));
        }
        let mut it = Interp::<f32>::new(&g)
            .map_err(|e| fail(&r, format!("generator bug: interpreter ({cfg}): {e}")))?;
        let mut cm = CompiledMaterial::compile(&g, opt)
            .map_err(|e| fail(&r, format!("JIT compile error ({cfg}): {e}")))?;
        let mut buf = vec![0f32; cm.lanes()];
        let rounds = if g.params.is_empty() { 1 } else { 2 };
        for round in 0..rounds {
            if round == 1 {
                for (i, p) in g.params.iter().enumerate() {
                    let v = other_value(&p.default);
                    cm.set_param(i, &v)
                        .map_err(|e| fail(&r, format!("JIT set_param {}: {e}", p.name)))?;
                    it.set_param(i, &v)
                        .map_err(|e| fail(&r, format!("interp set_param {}: {e}", p.name)))?;
                }
            }
            for (cname, ctx) in &contexts {
                cm.eval_into(ctx, &mut buf);
                let want = it.eval(ctx);
                let mut st = stats.borrow_mut();
                st.evaluations += 1;
                for (slot, w) in cm.outputs().iter().zip(&want) {
                    let Some(w) = w.output_words() else { continue };
                    st.outputs_compared += 1;
                    let got = &buf[slot.offset..slot.offset + slot.lanes];
                    if got.len() != w.len() || !got.iter().zip(&w).all(|(a, b)| same(*a, *b)) {
                        let pstate = if round == 0 {
                            "parameters at their document values".to_string()
                        } else {
                            "parameters changed by other_value()".to_string()
                        };
                        return Err(fail(
                            &r,
                            format!(
                                "MISMATCH ({cfg}, {pstate}) at output {} ({}) at {cname}:\n  \
                                 jit    {got:?}\n  interp {w:?}\n  \
                                 jit bits    {:08x?}\n  interp bits {:08x?}",
                                slot.name,
                                slot.ty,
                                got.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
                                w.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
                            ),
                        ));
                    }
                }
            }
            // The batch function gives every context the scalar function's bits.
            let ctxs: Vec<ShadingContext> = contexts.iter().map(|(_, c)| c.clone()).collect();
            let lanes = cm.lanes();
            let mut all = vec![0f32; ctxs.len() * lanes];
            cm.eval_batch(&ctxs, &mut all);
            for (i, c) in ctxs.iter().enumerate() {
                cm.eval_into(c, &mut buf);
                let got = &all[i * lanes..(i + 1) * lanes];
                if !got.iter().zip(&buf).all(|(a, b)| same(*a, *b)) {
                    return Err(fail(
                        &r,
                        format!(
                            "BATCH MISMATCH ({cfg}) at {}: batch {got:?}, scalar {buf:?}",
                            contexts[i].0
                        ),
                    ));
                }
            }
        }
        let mut st = stats.borrow_mut();
        st.builds += 1;
        st.ir_nodes += g.nodes.len();
        st.params += g.params.len();
    }
    let mut st = stats.borrow_mut();
    st.graphs += 1;
    st.doc_nodes += r.nodes;
    st.defs.extend(r.defs.iter().copied());
    Ok(())
}

/// The failure of a case, if any: its message, or a panic's.
fn failure(case: &Case) -> Option<String> {
    let stats = RefCell::new(Stats::default());
    match std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| run_case(case, &stats))) {
        Ok(Ok(())) => None,
        Ok(Err(TestCaseError::Fail(why))) => Some(why.message().to_string()),
        Ok(Err(e)) => Some(e.to_string()),
        Err(panic) => Some(
            panic
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_else(|| "panic".into()),
        ),
    }
}

/// Greedy minimisation after proptest's shrinking (whose vec shrinker deletes each element
/// once, before simplifying the others): deletes nodes, resets inputs to their defaults and
/// drops random contexts while the case still fails the same way, until nothing changes.
fn minimise(mut case: Case, mut why: String) -> (Case, String) {
    let kind = |s: &str| s.split(['(', ':', '\n']).next().unwrap_or("").to_string();
    let k = kind(&why);
    let attempt = |c: Case, case: &mut Case, why: &mut String| -> bool {
        match failure(&c) {
            Some(w) if kind(&w) == k => {
                *case = c;
                *why = w;
                true
            }
            _ => false,
        }
    };
    loop {
        let mut changed = false;
        let mut i = 0;
        while i < case.nodes.len() && case.nodes.len() > 1 {
            let mut c = case.clone();
            c.nodes.remove(i);
            if attempt(c, &mut case, &mut why) {
                changed = true;
            } else {
                i += 1;
            }
        }
        for i in 0..case.nodes.len() {
            for j in 0..case.nodes[i].inputs.len() {
                if !matches!(case.nodes[i].inputs[j], InRecipe::Default) {
                    let mut c = case.clone();
                    c.nodes[i].inputs[j] = InRecipe::Default;
                    changed |= attempt(c, &mut case, &mut why);
                }
            }
        }
        let mut i = 0;
        while i < case.contexts.len() {
            let mut c = case.clone();
            c.contexts.remove(i);
            if attempt(c, &mut case, &mut why) {
                changed = true;
            } else {
                i += 1;
            }
        }
        if case.also_fold {
            let mut c = case.clone();
            c.also_fold = false;
            changed |= attempt(c, &mut case, &mut why);
        }
        if !changed {
            return (case, why);
        }
    }
}

#[test]
fn random_graphs_match_the_interpreter_bit_for_bit() {
    let cases = std::env::var("MXJIT_RANDOM_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(CASES);
    let pool = pool();
    let config = Config {
        cases,
        failure_persistence: None,
        max_shrink_iters: 4096,
        ..Config::default()
    };
    let mut runner = TestRunner::new(config);
    let stats = RefCell::new(Stats::default());
    let shrinking = Cell::new(false);
    let start = std::time::Instant::now();
    let result = runner.run(&case(), |c| {
        let res = run_case(&c, &stats);
        if res.is_err() {
            shrinking.set(true);
        }
        res
    });
    let st = stats.borrow();
    println!(
        "jit_random: {} graphs passed{} ({} document nodes, {} IR nodes over {} builds, {} \
         run-time parameters, {} evaluations, {} outputs compared bit for bit; {} of {} \
         nodedefs used) in {:.1} s",
        st.graphs,
        if shrinking.get() {
            " (including shrinking runs)"
        } else {
            ""
        },
        st.doc_nodes,
        st.ir_nodes,
        st.builds,
        st.params,
        st.evaluations,
        st.outputs_compared,
        st.defs.len(),
        pool.defs.len(),
        start.elapsed().as_secs_f64()
    );
    match result {
        Ok(()) => {}
        Err(TestError::Fail(why, case)) => {
            let (_, why) = minimise(case, why.message().to_string());
            panic!("minimal failing case:\n{why}")
        }
        Err(TestError::Abort(why)) => panic!("proptest aborted: {why}"),
    }
    assert!(st.graphs >= cases as usize);
}
