//! The special-value sweep: every nodedef of a library, as a one-node document whose every
//! numeric input is a run-time parameter, evaluated by `Interp::<f64>`, `Interp::<f32>` and
//! the JIT with its inputs set to NaN, ±inf, ±0 and ±subnormal (one input at a time, then all
//! together), its integer inputs to `i32::MIN`, `i32::MAX`, -1 and 0, and the shading context
//! filled with each special value.
//!
//! Each point is judged by the rules of docs/semantics.md ("The special-value sweep"):
//!
//! - **S1** nothing traps or panics (a JIT trap would end the process; a panic of either
//!   engine is caught and reported);
//! - **S2** the JIT gives `Interp::<f32>`'s bits (NaN equals any NaN);
//! - **S3** the f32 interpreter and the f64 interpreter agree on the class of every lane
//!   (NaN, +inf, -inf, finite), except where the f64 value lies beyond the f32 range and the
//!   f32 lane is the infinity of its sign (f32 overflow); integer and boolean lanes are equal;
//! - **S4** finite inputs (±0, subnormals, integers) give no NaN, in either precision;
//! - **S5** a NaN in one input (the others at their defaults) leaves NaN in some output lane,
//!   unless the nodedef's node and input are listed in the NaN-absorbing table of
//!   docs/semantics.md, whose result column documents the value (the sweep checks the
//!   listing, not the value); every listed pair that is an input of its node must be met.

use std::collections::BTreeSet;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::Arc;

use mxjit_runtime::ShadingContext;

use mxjit::codegen::{CompiledMaterial, OptLevel};
use mxjit::interp::Interp;
use mxjit::ir::{BuildOptions, Graph, Request};
use mxjit::library::nodedef::NodeDef;
use mxjit::library::Library;
use mxjit::types::{Type, Value};

/// docs/semantics.md, whose NaN-absorbing table the sweep judges rule S5 by.
pub const SEMANTICS_MD: &str = include_str!("../../../docs/semantics.md");

/// The float values every numeric input and the context take.
pub const SPECIALS: [(&str, f32); 7] = [
    ("nan", f32::NAN),
    ("+inf", f32::INFINITY),
    ("-inf", f32::NEG_INFINITY),
    ("+0", 0.0),
    ("-0", -0.0),
    ("+sub", 1e-45),
    ("-sub", -1e-45),
];

/// The values every integer input takes.
pub const INT_SPECIALS: [i32; 4] = [i32::MIN, i32::MAX, -1, 0];

/// One row of the NaN-absorbing table: a NaN in input `input` of a `node` node may give a
/// result without NaN.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct Absorbing {
    /// The node category (`clamp`).
    pub node: String,
    /// The input (`in`).
    pub input: String,
}

/// Reads the NaN-absorbing table of docs/semantics.md: the rows of the first table after a
/// heading `## NaN-absorbing inputs`, `| nodes | inputs | result | reason |`, nodes and
/// inputs comma-separated lists of names (a row stands for every pair).
pub fn absorbing_table(semantics_md: &str) -> Result<Vec<Absorbing>, String> {
    let mut rows = vec![];
    let mut in_section = false;
    let mut seen_table = false;
    for (i, l) in semantics_md.lines().enumerate() {
        if l.starts_with("## ") {
            if in_section && seen_table {
                break;
            }
            in_section = l.trim() == "## NaN-absorbing inputs";
            continue;
        }
        if !in_section {
            continue;
        }
        let t = l.trim();
        if !t.starts_with('|') {
            if seen_table && !t.is_empty() {
                break;
            }
            continue;
        }
        let cells: Vec<&str> = t.trim_matches('|').split('|').map(|c| c.trim()).collect();
        if !seen_table {
            seen_table = true; // the header row
            continue;
        }
        if cells
            .iter()
            .all(|c| c.chars().all(|ch| ch == '-' || ch == ':'))
        {
            continue;
        }
        if cells.len() < 4 {
            return Err(format!(
                "docs/semantics.md:{}: expected | node | inputs | result | reason |",
                i + 1
            ));
        }
        let names = |cell: &str| -> Result<Vec<String>, String> {
            cell.split(',')
                .map(|n| {
                    let n = n.trim().trim_matches('`');
                    if n.is_empty() {
                        Err(format!("docs/semantics.md:{}: empty name", i + 1))
                    } else {
                        Ok(n.to_string())
                    }
                })
                .collect()
        };
        for node in names(cells[0])? {
            for input in names(cells[1])? {
                rows.push(Absorbing {
                    node: node.clone(),
                    input,
                });
            }
        }
    }
    if rows.is_empty() {
        return Err("docs/semantics.md has no NaN-absorbing inputs table".into());
    }
    Ok(rows)
}

/// How a parameter of a one-node sweep document is set (also used by tests/mxjit/jit_extreme.rs).
#[derive(Clone, Debug)]
pub enum ParamKind {
    /// A float-based value of this type and lane count, every lane set alike.
    Floats(Type, usize),
    /// An integer.
    Int,
    /// A boolean.
    Bool,
}

/// One input of the node under test made a run-time parameter.
#[derive(Clone, Debug)]
pub struct ParamSpec {
    /// The input's name on the node.
    pub input: String,
    /// How it is set.
    pub kind: ParamKind,
    /// Its value at the ordinary point.
    pub ordinary: Value,
}

/// A rule broken at one point.
#[derive(Clone, Debug)]
pub struct Problem {
    /// The nodedef.
    pub nodedef: String,
    /// The point (`one:in=nan`, `all=+inf`, `ctx=-sub`, `ordinary`).
    pub point: String,
    /// The rule (`S1`..`S5`).
    pub rule: &'static str,
    /// What happened.
    pub detail: String,
}

/// The sweep's result.
#[derive(Clone, Debug, Default)]
pub struct Sweep {
    /// Nodedefs swept.
    pub nodedefs: usize,
    /// Nodedefs whose one-node document could not be built or compiled, with the error
    /// (each is also a problem of rule S1).
    pub unbuilt: Vec<(String, String)>,
    /// Points evaluated (each by three engines).
    pub points: usize,
    /// Points at which some rule broke.
    pub failed_points: usize,
    /// Points at which an f32 engine gave NaN or an infinity where f64 is finite (not an
    /// f32 overflow).
    pub nonfinite_points: usize,
    /// Every broken rule.
    pub problems: Vec<Problem>,
    /// (node, input) pairs at which a NaN input gave a result without NaN.
    pub absorbed: BTreeSet<Absorbing>,
    /// Pairs of the NaN-absorbing table that no point met although the node has the input,
    /// and pairs whose node no nodedef has.
    pub stale_rows: Vec<Absorbing>,
}

impl Sweep {
    /// `sweep: N nodedefs, P points (3 engines each): ...` with the count of problems by rule.
    pub fn summary(&self) -> String {
        let by = |r: &str| self.problems.iter().filter(|p| p.rule == r).count();
        format!(
            "sweep: {} nodedefs, {} points (3 engines each): {} failed; S1 trap/panic/unbuilt {}, S2 jit != interp32 {}, S3 f32/f64 class {}, S4 NaN from finite inputs {}, S5 undocumented NaN absorption {}; {} stale NaN-absorbing rows",
            self.nodedefs,
            self.points,
            self.failed_points,
            by("S1"),
            by("S2"),
            by("S3"),
            by("S4"),
            by("S5"),
            self.stale_rows.len(),
        )
    }
}

fn param_kind(ty: &Type) -> Option<ParamKind> {
    match ty {
        Type::Integer => Some(ParamKind::Int),
        Type::Boolean => Some(ParamKind::Bool),
        t => t.lanes().map(|n| ParamKind::Floats(t.clone(), n)),
    }
}

/// An input's value at the ordinary point: its default, 0.5 lanes for a geometric property,
/// or zero.
fn ordinary(p: &mxjit::library::nodedef::PortDef, kind: &ParamKind) -> Value {
    match (&p.value, kind) {
        (Some(v), _) => v.clone(),
        (None, ParamKind::Floats(t, n)) => Value::Floats(
            t.clone(),
            vec![
                if p.defaultgeomprop.is_some() {
                    0.5
                } else {
                    0.0
                };
                *n
            ],
        ),
        (None, ParamKind::Int) => Value::Integer(0),
        (None, ParamKind::Bool) => Value::Boolean(false),
    }
}

/// The special values of an input of this kind: (name, value, finite).
fn specials(kind: &ParamKind) -> Vec<(String, Value, bool)> {
    match kind {
        ParamKind::Floats(t, n) => SPECIALS
            .iter()
            .map(|(name, x)| {
                (
                    name.to_string(),
                    Value::Floats(t.clone(), vec![*x; *n]),
                    x.is_finite(),
                )
            })
            .collect(),
        ParamKind::Int => INT_SPECIALS
            .iter()
            .map(|i| (i.to_string(), Value::Integer(*i), true))
            .collect(),
        ParamKind::Bool => [false, true]
            .iter()
            .map(|b| (b.to_string(), Value::Boolean(*b), true))
            .collect(),
    }
}

fn placeholder(ty: &Type) -> String {
    match ty {
        Type::Integer => "0".into(),
        Type::Boolean => "false".into(),
        t => vec!["0"; t.lanes().unwrap_or(1)].join(", "),
    }
}

/// The one-node document of `nd` with every numeric input given (as a placeholder to be
/// overridden by its parameter), and its parameters. The inputs of `fixed` are given their
/// value and are not parameters (for inputs the builder needs constant: blur's `size`
/// decides its kernel).
fn document(nd: &NodeDef, fixed: &[(String, Value)]) -> (String, Vec<ParamSpec>) {
    let mut ins = String::new();
    let mut consts = String::new();
    let mut specs = vec![];
    for p in &nd.inputs {
        let Some(kind) = param_kind(&p.ty) else {
            continue;
        };
        if let Some((_, v)) = fixed.iter().find(|(n, _)| *n == p.name) {
            ins.push_str(&format!(
                "<input name=\"{}\" type=\"{}\" value=\"{v}\" />",
                p.name, p.ty
            ));
            continue;
        }
        let (constant, input) = super::param_input(p, &placeholder(&p.ty));
        consts.push_str(&constant);
        ins.push_str(&input);
        let ordinary = ordinary(p, &kind);
        specs.push(ParamSpec {
            input: p.name.clone(),
            kind,
            ordinary,
        });
    }
    let ty = nd.ty();
    let mut outs = String::new();
    if nd.outputs.len() == 1 {
        outs.push_str(&format!(
            "  <output name=\"out\" type=\"{ty}\" nodename=\"n\" />\n"
        ));
    } else {
        for o in &nd.outputs {
            outs.push_str(&format!(
                "  <output name=\"out_{0}\" type=\"{1}\" nodename=\"n\" output=\"{0}\" />\n",
                o.name, o.ty
            ));
        }
    }
    let text = format!(
        "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n{consts}  <{node} name=\"n\" type=\"{ty}\" nodedef=\"{nd}\">{ins}</{node}>\n{outs}</materialx>\n",
        node = nd.node,
        nd = nd.name
    );
    (text, specs)
}

/// One point: parameter values and a context.
struct Point {
    name: String,
    values: Vec<Value>,
    ctx: ShadingContext,
    /// Every special value of the point is finite (rule S4 applies).
    finite: bool,
    /// The input set to NaN alone (rule S5 applies).
    nan_input: Option<String>,
}

fn points(specs: &[ParamSpec]) -> Vec<Point> {
    let ordinary: Vec<Value> = specs.iter().map(|s| s.ordinary.clone()).collect();
    let mut pts = vec![Point {
        name: "ordinary".into(),
        values: ordinary.clone(),
        ctx: ShadingContext::default(),
        finite: true,
        nan_input: None,
    }];
    for (k, s) in specs.iter().enumerate() {
        for (name, v, finite) in specials(&s.kind) {
            let mut values = ordinary.clone();
            values[k] = v;
            let nan = name == "nan";
            pts.push(Point {
                name: format!("one:{}={name}", s.input),
                values,
                ctx: ShadingContext::default(),
                finite,
                nan_input: nan.then(|| s.input.clone()),
            });
        }
    }
    for (name, x) in SPECIALS {
        let mut any = false;
        let values: Vec<Value> = specs
            .iter()
            .map(|s| match &s.kind {
                ParamKind::Floats(t, n) => {
                    any = true;
                    Value::Floats(t.clone(), vec![x; *n])
                }
                _ => s.ordinary.clone(),
            })
            .collect();
        if any {
            pts.push(Point {
                name: format!("all={name}"),
                values,
                ctx: ShadingContext::default(),
                finite: x.is_finite(),
                nan_input: None,
            });
        }
        pts.push(Point {
            name: format!("ctx={name}"),
            values: ordinary.clone(),
            ctx: ShadingContext::filled(x),
            finite: x.is_finite(),
            nan_input: None,
        });
    }
    pts
}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Class {
    Nan,
    PosInf,
    NegInf,
    Finite,
}

fn class(x: f64) -> Class {
    if x.is_nan() {
        Class::Nan
    } else if x == f64::INFINITY {
        Class::PosInf
    } else if x == f64::NEG_INFINITY {
        Class::NegInf
    } else {
        Class::Finite
    }
}

fn same_bits(a: f32, b: f32) -> bool {
    (a.is_nan() && b.is_nan()) || a.to_bits() == b.to_bits()
}

type Lanes = Vec<Option<Vec<f64>>>;

/// Runs the sweep over every nodedef of `lib`, judging NaN absorption by `table`.
pub fn run(lib: &Library, table: &[Absorbing]) -> Sweep {
    run_only(lib, table, |_| true)
}

/// Runs the sweep over the nodedefs of `lib` that `keep` accepts (rows of `table` for
/// other nodes are reported stale).
pub fn run_only(lib: &Library, table: &[Absorbing], keep: impl Fn(&NodeDef) -> bool) -> Sweep {
    let mut sw = Sweep::default();
    for nd in lib.nodedefs().iter().filter(|nd| keep(nd)) {
        if nd.origin != mxjit::library::nodedef::DefOrigin::Builtin {
            // The embedded pbr shader interfaces are opaque: the host evaluates them, and
            // their inputs reach it as they are (`BuildOptions::shader_inputs`).
            continue;
        }
        sw.nodedefs += 1;
        let r = catch_unwind(AssertUnwindSafe(|| sweep_nodedef(lib, nd, table, &mut sw)));
        if r.is_err() {
            // Counted as a nodedef that could not be swept (one failed case).
            sw.failed_points += 1;
            sw.unbuilt.push((nd.name.clone(), "panicked".into()));
            sw.problems.push(Problem {
                nodedef: nd.name.clone(),
                point: "-".into(),
                rule: "S1",
                detail: "panicked".into(),
            });
        }
    }
    // A row names several nodes and inputs; a pair that is not an input of the node is not
    // a claim, but a node no nodedef has is a typo.
    let swept: Vec<&Arc<NodeDef>> = lib
        .nodedefs()
        .iter()
        .filter(|nd| keep(nd) && nd.origin == mxjit::library::nodedef::DefOrigin::Builtin)
        .collect();
    let exists = |r: &Absorbing| {
        swept
            .iter()
            .any(|nd| nd.node == r.node && nd.input(&r.input).is_some())
    };
    let known_node = |r: &Absorbing| swept.iter().any(|nd| nd.node == r.node);
    sw.stale_rows = table
        .iter()
        .filter(|r| !sw.absorbed.contains(r) && (exists(r) || !known_node(r)))
        .cloned()
        .collect();
    sw
}

/// The element path of the parameter that sets `input` of node `n` in [`document`].
fn param_path(nd: &NodeDef, input: &str) -> String {
    match nd.input(input) {
        Some(p) => super::param_path(p),
        None => format!("n/{input}"),
    }
}

/// Builds `nd`'s document with the inputs of `fixed` constant and every other numeric input
/// a parameter.
fn build(
    lib: &Library,
    nd: &NodeDef,
    fixed: &[(String, Value)],
) -> Result<(Graph, Vec<ParamSpec>), String> {
    let (text, specs) = document(nd, fixed);
    let doc = Arc::new(
        mxjit::front::load_str(&text, &nd.name, &Default::default()).map_err(|e| e.to_string())?,
    );
    let lib = lib.for_document(&doc).map_err(|e| e.to_string())?;
    let opts = BuildOptions {
        params: specs.iter().map(|s| param_path(nd, &s.input)).collect(),
        // `fixed` values may be non-finite.
        nonfinite_literals: true,
        ..Default::default()
    };
    let g = mxjit::ir::build(&lib, &doc, &Request::All, &opts).map_err(|e| e.to_string())?;
    Ok((g, specs))
}

/// Sweeps `nd`. When its document does not build with every input a parameter, the first
/// input that builds as a constant is held constant: at its default for the full sweep, and
/// at each special value for one more point apiece (one compile each).
fn sweep_nodedef(lib: &Library, nd: &NodeDef, table: &[Absorbing], sw: &mut Sweep) {
    if build(lib, nd, &[]).is_ok() {
        return sweep_graph(lib, nd, table, sw, &[], None);
    }
    for p in &nd.inputs {
        let Some(kind) = param_kind(&p.ty) else {
            continue;
        };
        let fixed = vec![(p.name.clone(), ordinary(p, &kind))];
        if build(lib, nd, &fixed).is_err() {
            continue;
        }
        sweep_graph(lib, nd, table, sw, &fixed, None);
        for (name, v, finite) in specials(&kind) {
            let fixed = vec![(p.name.clone(), v)];
            let point = Point {
                name: format!("const:{}={name}", p.name),
                values: vec![],
                ctx: ShadingContext::default(),
                finite,
                nan_input: (name == "nan").then(|| p.name.clone()),
            };
            sweep_graph(lib, nd, table, sw, &fixed, Some(point));
        }
        return;
    }
    // Report the error of the plain document.
    sweep_graph(lib, nd, table, sw, &[], None)
}

/// Sweeps one build of `nd`: at every point of [`points`], or only at `only` (whose values
/// are replaced by the ordinary ones).
fn sweep_graph(
    lib: &Library,
    nd: &NodeDef,
    table: &[Absorbing],
    sw: &mut Sweep,
    fixed: &[(String, Value)],
    only: Option<Point>,
) {
    let unbuilt = |sw: &mut Sweep, e: String| {
        sw.failed_points += 1;
        sw.problems.push(Problem {
            nodedef: nd.name.clone(),
            point: "-".into(),
            rule: "S1",
            detail: format!("could not build or compile: {e}"),
        });
        sw.unbuilt.push((nd.name.clone(), e));
    };
    let (g, specs) = match build(lib, nd, fixed) {
        Ok(x) => x,
        Err(e) => return unbuilt(sw, e),
    };
    let mut cm = match CompiledMaterial::compile(&g, OptLevel::Speed) {
        Ok(c) => c,
        Err(e) => return unbuilt(sw, e.to_string()),
    };
    let (mut i64, mut i32) = match (Interp::<f64>::new(&g), Interp::<f32>::new(&g)) {
        (Ok(a), Ok(b)) => (a, b),
        (Err(e), _) | (_, Err(e)) => return unbuilt(sw, e.to_string()),
    };
    let types: Vec<Type> = g.outputs.iter().map(|o| o.ty.clone()).collect();
    // The graph's parameter index of each spec (its parameters are in its own order).
    let mut index = vec![];
    for s in &specs {
        match g
            .params
            .iter()
            .position(|p| p.name == param_path(nd, &s.input))
        {
            Some(k) => index.push(k),
            None => return unbuilt(sw, format!("input {} is not a parameter", s.input)),
        }
    }
    let mut buf = vec![0f32; cm.lanes()];
    let pts = match only {
        None => points(&specs),
        Some(p) => vec![Point {
            values: specs.iter().map(|s| s.ordinary.clone()).collect(),
            ..p
        }],
    };
    for pt in pts {
        sw.points += 1;
        let mut problems = vec![];
        let mut set_err = None;
        for (&k, v) in index.iter().zip(&pt.values) {
            if let Err(e) = i64.set_param(k, v) {
                set_err = Some(e.to_string());
            }
            if let Err(e) = i32.set_param(k, v) {
                set_err = Some(e.to_string());
            }
            if let Err(e) = cm.set_param(k, v) {
                set_err = Some(e.to_string());
            }
        }
        if let Some(e) = set_err {
            problems.push(("S1", format!("set_param: {e}")));
        }
        let v64 = i64.eval(&pt.ctx);
        let v32 = i32.eval(&pt.ctx);
        let l64: Lanes = v64
            .iter()
            .zip(&types)
            .map(|(v, t)| v.lanes_f64(t))
            .collect();
        let l32: Lanes = v32
            .iter()
            .zip(&types)
            .map(|(v, t)| v.lanes_f64(t))
            .collect();
        cm.eval_into(&pt.ctx, &mut buf);
        // S2: the JIT's words against the f32 interpreter's.
        for (slot, w) in cm.outputs().iter().zip(&v32) {
            let Some(w) = w.output_words() else { continue };
            let got = &buf[slot.offset..slot.offset + slot.lanes];
            // An integer's word holds its bits, which may look like a NaN: compare bits.
            let same = |a: f32, b: f32| {
                if slot.ty == Type::Integer {
                    a.to_bits() == b.to_bits()
                } else {
                    same_bits(a, b)
                }
            };
            if got.len() != w.len() || !got.iter().zip(&w).all(|(a, b)| same(*a, *b)) {
                problems.push(("S2", format!("{}: jit {got:?}, interp32 {w:?}", slot.name)));
            }
        }
        // S3 and S4.
        let mut nonfinite = false;
        for (((a, b), t), o) in l64.iter().zip(&l32).zip(&types).zip(&g.outputs) {
            let (Some(a), Some(b)) = (a, b) else { continue };
            if a.len() != b.len() {
                problems.push((
                    "S3",
                    format!("{}: f64 has {} lanes, f32 {}", o.name, a.len(), b.len()),
                ));
                continue;
            }
            let exact = matches!(t, Type::Integer | Type::Boolean);
            for (k, (&x, &y)) in a.iter().zip(b).enumerate() {
                if exact {
                    if x != y {
                        problems.push((
                            "S3",
                            format!(
                                "{} lane {k}: f64 {x}, f32 {y} (integer lanes differ)",
                                o.name
                            ),
                        ));
                    }
                    continue;
                }
                let (cx, cy) = (class(x), class(y));
                let overflow =
                    cx == Class::Finite && (x as f32).is_infinite() && y == (x as f32) as f64;
                if cx != cy && !overflow {
                    nonfinite |= cx == Class::Finite;
                    problems.push(("S3", format!("{} lane {k}: f64 {x:e}, f32 {y:e}", o.name)));
                }
                if pt.finite && (x.is_nan() || y.is_nan()) {
                    problems.push((
                        "S4",
                        format!(
                            "{} lane {k}: f64 {x:e}, f32 {y:e} from finite inputs",
                            o.name
                        ),
                    ));
                }
            }
        }
        // S5: a NaN input absorbed.
        if let Some(input) = &pt.nan_input {
            let has_lanes = l64
                .iter()
                .any(|l| l.as_ref().is_some_and(|l| !l.is_empty()));
            let any_nan = l64
                .iter()
                .chain(&l32)
                .flatten()
                .any(|l| l.iter().any(|x| x.is_nan()));
            if has_lanes && !any_nan {
                let row = Absorbing {
                    node: nd.node.clone(),
                    input: input.clone(),
                };
                if !table.contains(&row) {
                    problems.push((
                        "S5",
                        format!(
                            "NaN in {input} gives no NaN ({}); not in the NaN-absorbing table",
                            l64.iter()
                                .flatten()
                                .map(|l| format!("{l:?}"))
                                .collect::<Vec<_>>()
                                .join(", ")
                        ),
                    ));
                }
                sw.absorbed.insert(row);
            }
        }
        if !problems.is_empty() {
            sw.failed_points += 1;
            sw.nonfinite_points += nonfinite as usize;
            for (rule, detail) in problems {
                sw.problems.push(Problem {
                    nodedef: nd.name.clone(),
                    point: pt.name.clone(),
                    rule,
                    detail,
                });
            }
        }
    }
}

/// The problems, one per line, then the summary.
pub fn report(sw: &Sweep) -> String {
    let mut s = String::new();
    for p in &sw.problems {
        s.push_str(&format!(
            "{}\t{}\t{}\t{}\n",
            p.nodedef, p.point, p.rule, p.detail
        ));
    }
    for r in &sw.stale_rows {
        s.push_str(&format!(
            "stale NaN-absorbing row: {} {} (no point absorbs a NaN there)\n",
            r.node, r.input
        ));
    }
    s.push_str(&sw.summary());
    s.push('\n');
    s
}
