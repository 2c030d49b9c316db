//! JIT against the f32 interpreter at ordinary and extreme inputs, for every nodedef
//! variant's probe (tests/probes/index.tsv).
//!
//! For each probe document a variant is made in memory: every float-based, integer or
//! boolean input of the node under test (`probe/node`) gets a `value` (connections from the
//! texcoord-driven `p_*` nodes are replaced; string and filename inputs stay as they are;
//! inputs the probe leaves out get their nodedef default; inputs with a `defaultgeomprop`
//! stay as the probe has them, since an unconnected one reads the shading context whatever
//! value it holds). Those inputs are run-time
//! parameters (`BuildOptions::params`), the graph is built unfolded and compiled once, and
//! then JIT and `Interp::<f32>` are evaluated under many parameter settings:
//!
//! - `ordinary`: every parameter at its ordinary value (the probe's given value, 0.5 lanes
//!   for an input the probe connected, or the nodedef default);
//! - `all=x` for every x of [`XS`]: every parameter set to x in all lanes (integers `x as
//!   i32`, which saturates and covers 0, 1, -1, `i32::MIN`, `i32::MAX`; booleans `x != 0`);
//! - `one:in=x`: one parameter at a time set to each of its extreme values (floats [`XS`],
//!   integers [`INTS`], booleans false/true), the others ordinary;
//!
//! at the points of [`points`]: ordinary bake pixels, the default context, and the context
//! whose every field is x. Results must be bit-identical (NaN equals NaN); there are no ULP
//! tolerances.
//!
//! Each probe document is also evaluated as it is (no parameters; its inputs driven by the
//! texcoord-derived `p_*` nodes) at the same points, so that context reads (`Geom` nodes)
//! and the probe's input chain see the extreme contexts too. Nodedefs without a probe only
//! because the reference bake lacks vertex colors or named properties (`geomcolor`,
//! `geompropvalue`) get a synthesized one-node probe; the extreme contexts then carry named
//! properties `gp_<type>` of value x.

use std::collections::{HashMap, HashSet};
use std::fmt::Write as _;
use std::path::Path;
use std::sync::Arc;
use std::time::Instant;

use mxjit::codegen::{CompiledMaterial, OptLevel};
use mxjit::document::{Document, Element};
use mxjit::interp::{Interp, V};
use mxjit::ir::{self, Request};
use mxjit::library::Library;
use mxjit::types::{Type, Value};
use mxjit_runtime::context::{GeomProp, GeomPropValue};
use mxjit_runtime::ShadingContext;

/// The fixed float set: ordinary and extreme values (i32 min/max as floats too), the same
/// as `mxjit diff`'s extreme points.
const XS: [f32; 15] = mxjit_cli::diff::EXTREMES;

/// The fixed integer set.
const INTS: [i32; 5] = [0, 1, -1, i32::MIN, i32::MAX];

// A parameter of `probe/node` and how it is set from one number of the fixed sets: the
// special-value sweep's own types.
use mxjit_cli::stability::sweep::{ParamKind as Kind, ParamSpec};

fn set_from(kind: &Kind, x: f32) -> Value {
    match kind {
        Kind::Floats(t, n) => Value::Floats(t.clone(), vec![x; *n]),
        Kind::Int => Value::Integer(x as i32),
        Kind::Bool => Value::Boolean(x != 0.0),
    }
}

/// One-at-a-time values of a parameter, with the number that drives the extreme context.
fn extremes(kind: &Kind) -> Vec<(Value, f32)> {
    match kind {
        Kind::Floats(..) => XS.iter().map(|x| (set_from(kind, *x), *x)).collect(),
        Kind::Int => INTS
            .iter()
            .map(|i| (Value::Integer(*i), *i as f32))
            .collect(),
        Kind::Bool => vec![(Value::Boolean(false), 0.0), (Value::Boolean(true), 1.0)],
    }
}

/// The shading context whose every numeric field is `x`, with named properties of value x.
fn extreme_context(x: f32) -> ShadingContext {
    ShadingContext {
        geomprops: geomprops(x),
        ..ShadingContext::filled(x)
    }
}

/// Named properties `gp_<type>` of value `x` for the synthesized `geompropvalue` probes.
pub(crate) fn geomprops(x: f32) -> Vec<GeomProp> {
    let mut v = vec![
        ("integer", GeomPropValue::Integer(x as i32)),
        ("boolean", GeomPropValue::Boolean(x != 0.0)),
    ];
    for (ty, n) in [
        ("float", 1),
        ("vector2", 2),
        ("color3", 3),
        ("vector3", 3),
        ("color4", 4),
        ("vector4", 4),
    ] {
        v.push((ty, GeomPropValue::Floats(vec![x; n])));
    }
    v.into_iter()
        .map(|(ty, value)| GeomProp {
            name: format!("gp_{ty}"),
            value,
        })
        .collect()
}

/// The points of one setting: two ordinary bake pixels, the default context, and the
/// extreme context of `x` when the setting has one.
fn points(x: Option<f32>) -> Vec<(String, ShadingContext)> {
    let mut p = vec![
        (
            "bake_pixel(5,11)".to_string(),
            ShadingContext::bake_pixel(5, 11, 16, 16),
        ),
        (
            "bake_pixel(15,0)".to_string(),
            ShadingContext::bake_pixel(15, 0, 16, 16),
        ),
        ("default".to_string(), ShadingContext::default()),
    ];
    if let Some(x) = x {
        p.push((format!("ctx={}", show(x)), extreme_context(x)));
    }
    p
}

fn show(x: f32) -> String {
    format!("{x:e}")
}

fn show_value(v: &Value) -> String {
    match v {
        Value::Floats(_, l) => {
            if l.iter().all(|y| y.to_bits() == l[0].to_bits()) {
                format!("{}x{} ({:#010x})", show(l[0]), l.len(), l[0].to_bits())
            } else {
                format!("{l:?}")
            }
        }
        other => format!("{other:?}"),
    }
}

fn same(a: f32, b: f32) -> bool {
    (a.is_nan() && b.is_nan()) || a.to_bits() == b.to_bits()
}

/// The outputs where the JIT's words (`buf`) and the interpreter's values differ, as
/// messages with every lane's bits.
fn compare(
    cm: &CompiledMaterial,
    buf: &[f32],
    want: &[V<f32>],
    what: impl Fn() -> String,
) -> Vec<String> {
    let mut out = vec![];
    for (slot, w) in cm.outputs().iter().zip(want) {
        let Some(w) = w.output_words() else { continue };
        let got = &buf[slot.offset..slot.offset + slot.lanes];
        if got.len() != w.len() || !got.iter().zip(&w).all(|(a, b)| same(*a, *b)) {
            let mut m = format!("{}: {}: jit", what(), slot.name);
            for g in got {
                let _ = write!(m, " {g:e}({:#010x})", g.to_bits());
            }
            m.push_str(", interp");
            for g in &w {
                let _ = write!(m, " {g:e}({:#010x})", g.to_bits());
            }
            out.push(m);
        }
    }
    if cm.outputs().len() != want.len() {
        out.push(format!(
            "{}: {} JIT outputs, {} interpreter outputs",
            what(),
            cm.outputs().len(),
            want.len()
        ));
    }
    out
}

/// A probe made ready: the edited document's graph and its parameters.
struct Prepared {
    graph: ir::Graph,
    specs: Vec<ParamSpec>,
    /// `specs[k]` is `graph.params[index[k]]`.
    index: Vec<usize>,
}

/// Every output of the nodegraph `probe` (by path: `Request::All` leaves out outputs that
/// a material node drives, as MaterialX's renderable elements do).
fn outputs(doc: &Document) -> Result<Request, String> {
    let probe = doc
        .child(Document::ROOT, "probe")
        .ok_or("no nodegraph probe")?;
    let paths: Vec<String> = doc
        .children_of(probe, "output")
        .map(|o| doc.path(o))
        .collect();
    if paths.is_empty() {
        return Err("the probe has no outputs".into());
    }
    Ok(Request::Paths(paths))
}

/// Builds a probe document unchanged (no parameters), for the context sweep.
fn as_is(stdlib: &Library, doc: &Document) -> Result<Prepared, String> {
    let doc = Arc::new(doc.clone());
    let lib = stdlib.for_document(&doc).map_err(|e| e.to_string())?;
    let opts = ir::BuildOptions {
        fold: false,
        ..Default::default()
    };
    let graph = ir::build(&lib, &doc, &outputs(&doc)?, &opts).map_err(|e| e.to_string())?;
    Ok(Prepared {
        graph,
        specs: vec![],
        index: vec![],
    })
}

/// Edits `probe/node` of a probe document as the module documentation says and builds it.
fn prepare(stdlib: &Library, doc: &Document) -> Result<Prepared, String> {
    let mut doc = doc.clone();
    let probe = doc
        .child(Document::ROOT, "probe")
        .ok_or("no nodegraph probe")?;
    let node = doc.child(probe, "node").ok_or("no node probe/node")?;
    let nd_name = doc.get(node).attr("nodedef").ok_or("node has no nodedef")?;
    let nd = stdlib.get(stdlib.by_name(nd_name).ok_or("unknown nodedef")?);
    let mut specs = vec![];
    for port in &nd.inputs {
        // An input with a geometric default takes no literal (MaterialX gives it the
        // property whatever value it holds): it stays as the probe has it, and the context
        // sweep gives it extreme values.
        if port.defaultgeomprop.is_some() {
            continue;
        }
        let existing = doc.child(node, &port.name);
        let ty = existing
            .and_then(|e| doc.get(e).attr("type"))
            .map(Type::from_name)
            .unwrap_or_else(|| port.ty.clone());
        let kind = match &ty {
            Type::Integer => Kind::Int,
            Type::Boolean => Kind::Bool,
            t if t.lanes().is_some() => Kind::Floats(t.clone(), t.lanes().unwrap()),
            _ => continue, // strings, filenames, shaders: as the probe has them
        };
        let default = || {
            port.value
                .clone()
                .or_else(|| Value::zero(&ty))
                .expect("numeric types have a zero")
        };
        let ordinary = match existing {
            Some(e) => {
                let el = doc.get_mut(e);
                let connected = ["nodename", "output", "nodegraph", "interfacename"]
                    .iter()
                    .any(|a| el.remove_attr(a).is_some());
                let v = if connected {
                    match &kind {
                        Kind::Floats(..) => set_from(&kind, 0.5),
                        Kind::Int => Value::Integer(1),
                        Kind::Bool => Value::Boolean(true),
                    }
                } else {
                    match el.attr("value") {
                        Some(text) => Value::parse(&ty, text).map_err(|e| e.to_string())?,
                        None => default(),
                    }
                };
                el.set_attr("value", &v.to_string());
                v
            }
            None => {
                let v = default();
                let span = doc.get(node).span.clone();
                let mut el = Element {
                    category: "input".into(),
                    name: String::new(),
                    attrs: vec![],
                    children: vec![],
                    parent: None,
                    span,
                };
                el.set_attr("name", &port.name);
                el.set_attr("type", ty.name());
                el.set_attr("value", &v.to_string());
                doc.add_child(node, el);
                v
            }
        };
        specs.push(ParamSpec {
            input: port.name.clone(),
            kind,
            ordinary,
        });
    }
    doc.reindex();
    let doc = Arc::new(doc);
    let lib = stdlib.for_document(&doc).map_err(|e| e.to_string())?;
    let opts = ir::BuildOptions {
        fold: false,
        params: specs
            .iter()
            .map(|s| format!("probe/node/{}", s.input))
            .collect(),
        ..Default::default()
    };
    let graph = ir::build(&lib, &doc, &outputs(&doc)?, &opts).map_err(|e| e.to_string())?;
    let index = specs
        .iter()
        .map(|s| {
            let name = format!("probe/node/{}", s.input);
            graph
                .params
                .iter()
                .position(|p| p.name == name)
                .ok_or(format!("{name} is not a parameter of the built graph"))
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Prepared {
        graph,
        specs,
        index,
    })
}

/// One parameter setting: a label, the value of every spec, the extreme-context number.
struct Setting {
    label: String,
    values: Vec<Value>,
    x: Option<f32>,
}

fn settings(specs: &[ParamSpec]) -> Vec<Setting> {
    let ordinary: Vec<Value> = specs.iter().map(|s| s.ordinary.clone()).collect();
    let mut out = vec![Setting {
        label: "ordinary".into(),
        values: ordinary.clone(),
        x: None,
    }];
    for x in XS {
        out.push(Setting {
            label: format!("all={}", show(x)),
            values: specs.iter().map(|s| set_from(&s.kind, x)).collect(),
            x: Some(x),
        });
    }
    for (k, s) in specs.iter().enumerate() {
        for (v, x) in extremes(&s.kind) {
            let mut values = ordinary.clone();
            values[k] = v.clone();
            out.push(Setting {
                label: format!("one:{}={}", s.input, show_value(&v)),
                values,
                x: Some(x),
            });
        }
    }
    out
}

#[derive(Default)]
struct Tally {
    covered: Vec<String>,
    skipped: Vec<(String, String)>,
    settings: usize,
    evaluations: usize,
    mismatches: Vec<String>,
    failures: Vec<String>,
    /// Parameter passes whose JIT results were the same at every setting and point.
    constant: Vec<String>,
    /// As-is passes of that kind (probes with constant inputs and no context read).
    constant_as_is: usize,
}

/// Evaluates one built probe under every setting of its parameters; `Err` when the
/// interpreter does not support it (a skip).
fn run_graph(name: &str, p: &Prepared, t: &mut Tally) -> Result<(), String> {
    let mut it = Interp::<f32>::new(&p.graph).map_err(|e| format!("interpreter: {}", e.message))?;
    // Both optimisation levels: Cranelift's optimiser must not change a bit either.
    let mut cms = vec![];
    for opt in [OptLevel::Speed, OptLevel::None] {
        match CompiledMaterial::compile(&p.graph, opt) {
            Ok(cm) => cms.push((opt, cm)),
            Err(e) => {
                t.failures.push(format!("{name}: JIT ({opt:?}): {e}"));
                return Ok(());
            }
        }
    }
    let mut buf = vec![0f32; cms[0].1.lanes()];
    let mut distinct: HashSet<Vec<u32>> = HashSet::new();
    for s in settings(&p.specs) {
        for (k, v) in s.values.iter().enumerate() {
            for (_, cm) in &mut cms {
                cm.set_param(p.index[k], v).unwrap();
            }
            it.set_param(p.index[k], v).unwrap();
        }
        t.settings += 1;
        for (pname, ctx) in points(s.x) {
            t.evaluations += 1;
            let want = it.eval(&ctx);
            for (opt, cm) in &cms {
                cm.eval_into(&ctx, &mut buf);
                distinct.insert(buf.iter().map(|x| x.to_bits()).collect());
                let found = compare(cm, &buf, &want, || {
                    format!("{name} [{}] at {pname}, {opt:?}", s.label)
                });
                t.mismatches.extend(found);
            }
        }
    }
    if distinct.len() < 2 {
        if p.specs.is_empty() {
            t.constant_as_is += 1;
        } else {
            t.constant.push(name.to_string());
        }
    }
    Ok(())
}

/// Both passes of one probe document: the edited document with parameters, and the
/// document as it is (its texcoord-driven inputs and context reads) at every context.
fn run_probe(stdlib: &Library, name: &str, doc: &Document, t: &mut Tally) {
    let passes = [
        ("params", prepare(stdlib, doc)),
        ("as-is", as_is(stdlib, doc)),
    ];
    for (pass, built) in passes {
        let p = match built {
            Ok(p) => p,
            Err(e) => {
                t.failures.push(format!("{name} ({pass}): {e}"));
                return;
            }
        };
        if let Err(reason) = run_graph(&format!("{name} ({pass})"), &p, t) {
            t.skipped.push((name.into(), reason));
            return;
        }
    }
    t.covered.push(name.into());
}

/// A probe document for a nodedef the probe set leaves out only because the reference
/// bake has no vertex colors or named properties (`geomcolor`, `geompropvalue`): the
/// interpreter and the JIT read them from the shading context.
fn synthesized(nd: &str, node: &str) -> Option<Document> {
    let ty = nd.rsplit('_').next()?;
    let input = match node {
        "geomcolor" => r#"<input name="index" type="integer" value="0" />"#.to_string(),
        "geompropvalue" => format!(r#"<input name="geomprop" type="string" value="gp_{ty}" />"#),
        _ => return None,
    };
    let text = format!(
        r#"<?xml version="1.0"?><materialx version="1.39"><nodegraph name="probe">
             <{node} name="node" type="{ty}" nodedef="{nd}">{input}</{node}>
             <output name="out" type="{ty}" nodename="node" />
           </nodegraph></materialx>"#
    );
    Some(mxjit::front::load_str(&text, &format!("{nd}.mtlx"), &Default::default()).unwrap())
}

#[test]
fn every_probe_matches_the_interpreter_at_extreme_inputs() {
    let start = Instant::now();
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/probes");
    let index = std::fs::read_to_string(dir.join("index.tsv")).unwrap();
    let mut t = Tally::default();
    let mut listed: HashSet<String> = HashSet::new();
    let (mut jobs, mut synthesized_count) = (vec![], 0);
    for line in index.lines().filter(|l| !l.starts_with('#')) {
        let cols: Vec<&str> = line.split('\t').collect();
        let (nd, status) = (cols[0], cols.get(2).copied().unwrap_or(""));
        listed.insert(nd.to_string());
        let doc = if status == "probed" {
            let path = dir.join(format!("{nd}.mtlx"));
            mxjit::front::load_file(&path, &Default::default()).unwrap()
        } else if let Some(doc) = synthesized(nd, cols[1]) {
            synthesized_count += 1;
            doc
        } else {
            let reason = cols.get(4).copied().unwrap_or("not probed");
            t.skipped.push((nd.into(), format!("no probe: {reason}")));
            continue;
        };
        jobs.push((nd.to_string(), doc));
    }
    // Every probe document is listed in the index.
    for e in std::fs::read_dir(&dir).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "mtlx") {
            let stem = p.file_stem().unwrap().to_string_lossy().into_owned();
            assert!(listed.contains(&stem), "{stem} is not in index.tsv");
        }
    }

    // The probes are independent: a few workers, merged in index order.
    let stdlib = Library::stdlib();
    let workers = std::thread::available_parallelism().map_or(1, |n| n.get().min(4));
    let chunk = jobs.len().div_ceil(workers).max(1);
    let parts: Vec<Tally> = std::thread::scope(|sc| {
        let handles: Vec<_> = jobs
            .chunks(chunk)
            .map(|part| {
                let stdlib = &stdlib;
                sc.spawn(move || {
                    let mut t = Tally::default();
                    for (nd, doc) in part {
                        run_probe(stdlib, nd, doc, &mut t);
                    }
                    t
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for p in parts {
        t.covered.extend(p.covered);
        t.skipped.extend(p.skipped);
        t.settings += p.settings;
        t.evaluations += p.evaluations;
        t.mismatches.extend(p.mismatches);
        t.failures.extend(p.failures);
        t.constant.extend(p.constant);
        t.constant_as_is += p.constant_as_is;
    }

    let mut reasons: HashMap<&str, usize> = HashMap::new();
    for (_, r) in &t.skipped {
        *reasons.entry(r.as_str()).or_default() += 1;
    }
    let mut reasons: Vec<_> = reasons.into_iter().collect();
    reasons.sort();
    println!(
        "jit_extreme: {} nodedefs: {} probes covered ({} of them synthesized), {} skipped; \
         {} (probe pass x parameter setting) runs, {} evaluations (runs x points, each by \
         the interpreter and by the JIT at both optimisation levels), {} mismatches; {:.1} s with {} workers",
        listed.len(),
        t.covered.len(),
        synthesized_count,
        t.skipped.len(),
        t.settings,
        t.evaluations,
        t.mismatches.len(),
        start.elapsed().as_secs_f64(),
        workers
    );
    for (r, n) in &reasons {
        println!("  skipped {n}: {r}");
    }
    println!(
        "  {} as-is passes are constant (no context read reaches their outputs)",
        t.constant_as_is
    );
    assert!(t.failures.is_empty(), "{}", t.failures.join("\n"));
    assert!(
        t.mismatches.is_empty(),
        "{} mismatches; first ones:\n{}",
        t.mismatches.len(),
        t.mismatches[..t.mismatches.len().min(40)].join("\n")
    );
    // A parameter pass whose results never change means the edited inputs did not reach the
    // compiled code: the test would compare nothing.
    assert!(
        t.constant.is_empty(),
        "parameter passes with one result at every setting: {}",
        t.constant.join(", ")
    );
    assert!(
        t.covered.len() >= 650,
        "only {} probes covered",
        t.covered.len()
    );
}

/// The comparison above can fail: a parameter one ulp apart between the JIT and the
/// interpreter is reported, and equal ones are not.
#[test]
fn a_one_ulp_difference_is_a_mismatch() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/probes/ND_add_float.mtlx");
    let doc = mxjit::front::load_file(&path, &Default::default()).unwrap();
    let p = prepare(&Library::stdlib(), &doc).unwrap();
    assert_eq!(p.specs.len(), 2, "{:?}", p.specs);
    let mut cm = CompiledMaterial::compile(&p.graph, OptLevel::Speed).unwrap();
    let mut it = Interp::<f32>::new(&p.graph).unwrap();
    let ctx = ShadingContext::bake_pixel(5, 11, 16, 16);
    let mut buf = vec![0f32; cm.lanes()];
    let half = Value::Floats(Type::Float, vec![0.5]);
    let quarter = Value::Floats(Type::Float, vec![0.25]);
    let next = Value::Floats(Type::Float, vec![f32::from_bits(0.5f32.to_bits() + 1)]);
    for (k, v) in [(0, &half), (1, &quarter)] {
        cm.set_param(p.index[k], v).unwrap();
        it.set_param(p.index[k], v).unwrap();
    }
    cm.eval_into(&ctx, &mut buf);
    assert_eq!(
        compare(&cm, &buf, &it.eval(&ctx), || "equal".into()),
        Vec::<String>::new()
    );
    assert_eq!(buf[0], 0.75);
    it.set_param(p.index[0], &next).unwrap();
    cm.eval_into(&ctx, &mut buf);
    let found = compare(&cm, &buf, &it.eval(&ctx), || "one ulp".into());
    assert_eq!(found.len(), 1, "{found:?}");
    assert!(found[0].contains("jit 7.5e-1(0x3f400000)"), "{found:?}");
    assert!(found[0].contains("(0x3f400001)"), "{found:?}");
}
