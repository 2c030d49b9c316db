//! Numerical stability cases (`mxjit stability`, tests/stability): one node under stiff
//! (ill-conditioned) or extreme inputs, evaluated by `Interp::<f64>`, `Interp::<f32>` and the
//! JIT, and judged against an analytic value or the f64 result.
//!
//! # The case table
//!
//! A text file of tab-separated lines (`#` starts a comment line; blank lines are skipped):
//!
//! ```text
//! name  kind  nodedef  inputs  expect  tol  [status]
//! ```
//!
//! - `kind`: `stiff` (ill-conditioned: the answer is well defined but naive f32 arithmetic
//!   loses it) or `extreme` (NaN, infinities, huge, tiny or subnormal inputs).
//! - `nodedef`: the variant under test, e.g. `ND_normalize_vector3`.
//! - `inputs`: `name=value;name=value...`, a value being comma-separated lanes parsed as Rust
//!   parses f32 (`inf`, `-inf`, `NaN`, `1e-45` included), an integer, or `true`/`false`.
//!   Inputs left out take the nodedef default. Every given input is a run-time parameter, so
//!   the evaluators and not the IR folder compute the case.
//! - `expect`: `f64` (the f64 interpreter's result is the reference), `finite` (the f64
//!   result is the reference and must be finite), or literal lanes (an analytic value).
//! - `tol`: `abs:X`, `rel:X` (relative to the reference's magnitude, at least 1e-30 per
//!   lane) or `ulp:N` (f32 units in the last place).
//! - `status`: empty or `stable` (the default: the case must pass), or `unstable` (a known
//!   failure that docs/semantics.md records; the test then requires it to fail, so that a
//!   fix must update the table).
//!
//! # Judging
//!
//! Each of `Interp::<f32>` and the JIT ([`OptLevel::Speed`]) passes when every lane is within
//! the tolerance of the reference and no lane is NaN or infinite where the reference is
//! finite (counted separately as non-finite). Where a reference lane is not finite the f32
//! lane must be the same non-finite value (NaN, or the same infinity). With a literal
//! expectation the f64 interpreter must meet its finite lanes too.

pub mod sweep;

use std::sync::Arc;

use mxjit_runtime::ShadingContext;

use mxjit::codegen::{CompiledMaterial, OptLevel};
use mxjit::interp::Interp;
use mxjit::ir::{BuildOptions, Request};
use mxjit::library::nodedef::PortDef;
use mxjit::library::Library;
use mxjit::types::{Type, Value};

/// What a case exercises.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Ill-conditioned but well-defined inputs.
    Stiff,
    /// NaN, infinite, huge, tiny or subnormal inputs.
    Extreme,
}

/// The reference of a case.
#[derive(Clone, Debug, PartialEq)]
pub enum Expect {
    /// The f64 interpreter's result.
    F64,
    /// The f64 interpreter's result, which must be finite.
    Finite,
    /// Analytic lanes.
    Lanes(Vec<f64>),
}

/// How close a lane must be.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Tol {
    /// |got - ref| <= x.
    Abs(f64),
    /// |got - ref| <= x max(|ref|, 1e-30).
    Rel(f64),
    /// At most n f32 ulps from the reference rounded to f32.
    Ulp(u64),
}

/// One case of the table.
#[derive(Clone, Debug)]
pub struct Case {
    /// Its name.
    pub name: String,
    /// Stiff or extreme.
    pub kind: Kind,
    /// The nodedef under test.
    pub nodedef: String,
    /// (input name, value text).
    pub inputs: Vec<(String, String)>,
    /// The reference.
    pub expect: Expect,
    /// The tolerance.
    pub tol: Tol,
    /// True for a known failure (`unstable`).
    pub unstable: bool,
    /// Line in the table (1-based).
    pub line: usize,
}

/// The elements that make input `port` of the one-node document's node `n` a run-time
/// parameter holding `value` at first: (a `constant` node line, or nothing; the `<input>`).
/// An unconnected input with a geometric default reads the shading context whatever value
/// it holds, so such an input gets its value through a constant node `c_<input>`.
pub(crate) fn param_input(port: &PortDef, value: &str) -> (String, String) {
    let (name, ty) = (&port.name, &port.ty);
    if port.defaultgeomprop.is_some() {
        (
            format!("  <constant name=\"c_{name}\" type=\"{ty}\"><input name=\"value\" type=\"{ty}\" value=\"{value}\" /></constant>\n"),
            format!("<input name=\"{name}\" type=\"{ty}\" nodename=\"c_{name}\" />"),
        )
    } else {
        (
            String::new(),
            format!("<input name=\"{name}\" type=\"{ty}\" value=\"{value}\" />"),
        )
    }
}

/// The element path of the parameter [`param_input`] makes for `port`.
pub(crate) fn param_path(port: &PortDef) -> String {
    match port.defaultgeomprop {
        Some(_) => format!("c_{}/value", port.name),
        None => format!("n/{}", port.name),
    }
}

/// Parses a case table; errors name the line.
pub fn parse(text: &str, file: &str) -> Result<Vec<Case>, String> {
    let mut cases = vec![];
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        let l = raw.trim_end();
        if l.trim().is_empty() || l.trim_start().starts_with('#') {
            continue;
        }
        let bad = |col: usize, msg: String| format!("{file}:{line}:{col}: {msg}");
        let f: Vec<&str> = l.split('\t').collect();
        if f.len() < 6 || f.len() > 7 {
            return Err(bad(
                1,
                format!("expected 6 or 7 tab-separated fields, found {}", f.len()),
            ));
        }
        let col = |k: usize| 1 + f[..k].iter().map(|s| s.len() + 1).sum::<usize>();
        let kind = match f[1] {
            "stiff" => Kind::Stiff,
            "extreme" => Kind::Extreme,
            k => {
                return Err(bad(
                    col(1),
                    format!("kind {k:?}: expected stiff or extreme"),
                ))
            }
        };
        let mut inputs = vec![];
        for part in f[3].split(';').filter(|p| !p.trim().is_empty()) {
            let Some((n, v)) = part.split_once('=') else {
                return Err(bad(col(3), format!("input {part:?}: expected name=value")));
            };
            inputs.push((n.trim().to_string(), v.trim().to_string()));
        }
        let expect = match f[4] {
            "f64" => Expect::F64,
            "finite" => Expect::Finite,
            lanes => Expect::Lanes(
                lanes
                    .split(',')
                    .map(|x| x.trim().parse::<f64>())
                    .collect::<Result<_, _>>()
                    .map_err(|e| bad(col(4), format!("expect {lanes:?}: {e}")))?,
            ),
        };
        let tol = match f[5].split_once(':') {
            Some(("abs", x)) => x.parse().map(Tol::Abs).ok(),
            Some(("rel", x)) => x.parse().map(Tol::Rel).ok(),
            Some(("ulp", x)) => x.parse().map(Tol::Ulp).ok(),
            _ => None,
        }
        .ok_or_else(|| {
            bad(
                col(5),
                format!("tol {:?}: expected abs:X, rel:X or ulp:N", f[5]),
            )
        })?;
        let unstable = match f.get(6).copied().unwrap_or("") {
            "" | "stable" => false,
            "unstable" => true,
            s => {
                return Err(bad(
                    col(6),
                    format!("status {s:?}: expected stable or unstable"),
                ))
            }
        };
        cases.push(Case {
            name: f[0].to_string(),
            kind,
            nodedef: f[2].to_string(),
            inputs,
            expect,
            tol,
            unstable,
            line,
        });
    }
    Ok(cases)
}

/// A case's result.
#[derive(Clone, Debug)]
pub struct Outcome {
    /// The case.
    pub case: Case,
    /// The reference lanes.
    pub reference: Vec<f64>,
    /// `Interp::<f32>`'s lanes.
    pub interp32: Vec<f64>,
    /// The JIT's lanes.
    pub jit: Vec<f64>,
    /// The largest error of the two f32 engines, in the tolerance's unit (absolute,
    /// relative or ulps).
    pub error: f64,
    /// Some engine gave a non-finite lane where the reference is finite.
    pub nonfinite: bool,
    /// Every engine met the tolerance (and the f64 interpreter a literal expectation).
    pub pass: bool,
    /// Why the case could not run, if it could not.
    pub failure: Option<String>,
}

/// A case's input value of type `ty`.
fn value(ty: &Type, text: &str) -> Result<Value, String> {
    match ty {
        Type::Integer => text
            .parse::<i32>()
            .map(Value::Integer)
            .map_err(|e| format!("{text:?}: {e}")),
        Type::Boolean => match text {
            "true" => Ok(Value::Boolean(true)),
            "false" => Ok(Value::Boolean(false)),
            _ => Err(format!("{text:?}: expected true or false")),
        },
        t => {
            let n = t
                .lanes()
                .ok_or_else(|| format!("inputs of type {t} are not supported"))?;
            let l: Vec<f32> = text
                .split(',')
                .map(|x| x.trim().parse::<f32>())
                .collect::<Result<_, _>>()
                .map_err(|e| format!("{text:?}: {e}"))?;
            let l = if l.len() == 1 { vec![l[0]; n] } else { l };
            if l.len() != n {
                return Err(format!("{text:?}: {} lanes for a {t}", l.len()));
            }
            Ok(Value::Floats(t.clone(), l))
        }
    }
}

/// The error of `got` against `r` in the unit of `tol`.
fn lane_error(tol: Tol, got: f64, r: f64) -> f64 {
    match tol {
        Tol::Abs(_) => (got - r).abs(),
        Tol::Rel(_) => (got - r).abs() / r.abs().max(1e-30),
        Tol::Ulp(_) => crate::diff::ulp_distance(got as f32, r as f32) as f64,
    }
}

fn within(tol: Tol, e: f64) -> bool {
    match tol {
        Tol::Abs(x) | Tol::Rel(x) => e <= x,
        Tol::Ulp(n) => e <= n as f64,
    }
}

/// Judges `got` against `reference`: (max error, non-finite where finite, pass).
fn judge(tol: Tol, got: &[f64], reference: &[f64]) -> (f64, bool, bool) {
    if got.len() != reference.len() {
        return (f64::INFINITY, false, false);
    }
    let (mut err, mut nonfinite, mut pass) = (0f64, false, true);
    for (&g, &r) in got.iter().zip(reference) {
        if !r.is_finite() {
            let same = (r.is_nan() && g.is_nan()) || g == r;
            pass &= same;
            continue;
        }
        if !g.is_finite() {
            nonfinite = true;
            pass = false;
            continue;
        }
        let e = lane_error(tol, g, r);
        err = err.max(e);
        pass &= within(tol, e);
    }
    (err, nonfinite, pass)
}

/// Runs one case.
pub fn run_case(case: &Case, lib: &Library) -> Outcome {
    let fail = |msg: String| Outcome {
        case: case.clone(),
        reference: vec![],
        interp32: vec![],
        jit: vec![],
        error: f64::INFINITY,
        nonfinite: false,
        pass: false,
        failure: Some(msg),
    };
    let Some(nd) = lib.nodedefs().iter().find(|n| n.name == case.nodedef) else {
        return fail(format!("no nodedef {}", case.nodedef));
    };
    let mut ins = String::new();
    let mut consts = String::new();
    let mut params = vec![];
    let mut values = vec![];
    for (name, text) in &case.inputs {
        let Some(port) = nd.input(name) else {
            return fail(format!("{} has no input {name}", nd.name));
        };
        match value(&port.ty, text) {
            Ok(v) => values.push(v),
            Err(e) => return fail(format!("input {name}: {e}")),
        }
        let zero = match &port.ty {
            Type::Integer => "0".to_string(),
            Type::Boolean => "false".to_string(),
            t => vec!["0"; t.lanes().unwrap_or(1)].join(", "),
        };
        let (constant, input) = param_input(port, &zero);
        consts.push_str(&constant);
        ins.push_str(&input);
        params.push(param_path(port));
    }
    let ty = nd.ty();
    let text = format!(
        "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n{consts}  <{node} name=\"n\" type=\"{ty}\" nodedef=\"{nd}\">{ins}</{node}>\n  <output name=\"out\" type=\"{ty}\" nodename=\"n\" />\n</materialx>\n",
        node = nd.node,
        nd = nd.name
    );
    let built = (|| -> Result<_, String> {
        let doc = Arc::new(
            mxjit::front::load_str(&text, &case.name, &Default::default())
                .map_err(|e| e.to_string())?,
        );
        let lib = lib.for_document(&doc).map_err(|e| e.to_string())?;
        let opts = BuildOptions {
            params: params.clone(),
            ..Default::default()
        };
        mxjit::ir::build(&lib, &doc, &Request::All, &opts).map_err(|e| e.to_string())
    })();
    let g = match built {
        Ok(g) => g,
        Err(e) => return fail(e),
    };
    // The graph's parameters are in its own order: set each by its element path.
    let mut indexed = vec![];
    for (((name, _), v), path) in case.inputs.iter().zip(values).zip(&params) {
        match g.params.iter().position(|p| &p.name == path) {
            Some(k) => indexed.push((k, v)),
            None => return fail(format!("input {name} is not a parameter of the graph")),
        }
    }
    let values = indexed;
    let ctx = ShadingContext::default();
    let r64 = interp_lanes::<f64>(&g, &values, &ty, &ctx);
    let r32 = interp_lanes::<f32>(&g, &values, &ty, &ctx);
    let jit = (|| -> Result<Vec<f64>, String> {
        let mut cm = CompiledMaterial::compile(&g, OptLevel::Speed).map_err(|e| e.to_string())?;
        for (k, v) in &values {
            cm.set_param(*k, v).map_err(|e| e.to_string())?;
        }
        let v = cm.eval(&ctx).into_iter().next().flatten();
        Ok(match v {
            Some(Value::Floats(_, l)) => l.iter().map(|x| *x as f64).collect(),
            Some(Value::Integer(i)) => vec![i as f64],
            Some(Value::Boolean(b)) => vec![b as u8 as f64],
            _ => vec![],
        })
    })();
    let (r64, r32, jit) = match (r64, r32, jit) {
        (Ok(a), Ok(b), Ok(c)) => (a, b, c),
        (Err(e), _, _) | (_, Err(e), _) | (_, _, Err(e)) => return fail(e),
    };
    let (reference, f64_ok) = match &case.expect {
        Expect::F64 => (r64.clone(), true),
        Expect::Finite => (r64.clone(), r64.iter().all(|x| x.is_finite())),
        Expect::Lanes(l) => {
            // The f64 interpreter meets the finite expected lanes (where f32 overflows,
            // f64 legitimately does not).
            let ok = r64.len() == l.len()
                && r64.iter().zip(l).all(|(&g, &r)| {
                    !r.is_finite()
                        || (g.is_finite() && within(case.tol, lane_error(case.tol, g, r)))
                });
            (l.clone(), ok)
        }
    };
    let (e32, nf32, ok32) = judge(case.tol, &r32, &reference);
    let (ej, nfj, okj) = judge(case.tol, &jit, &reference);
    Outcome {
        case: case.clone(),
        reference,
        interp32: r32,
        jit,
        error: e32.max(ej),
        nonfinite: nf32 || nfj,
        pass: f64_ok && ok32 && okj,
        failure: None,
    }
}

/// The lanes of `Interp::<R>` on `g` with its parameters set to `values`.
fn interp_lanes<R: mxjit_runtime::Real>(
    g: &mxjit::ir::Graph,
    values: &[(usize, Value)],
    ty: &Type,
    ctx: &ShadingContext,
) -> Result<Vec<f64>, String> {
    let mut it = Interp::<R>::new(g).map_err(|e| e.to_string())?;
    for (k, v) in values {
        it.set_param(*k, v).map_err(|e| e.to_string())?;
    }
    Ok(it
        .eval(ctx)
        .first()
        .and_then(|v| v.lanes_f64(ty))
        .unwrap_or_default())
}

/// Runs every case.
pub fn run(cases: &[Case], lib: &Library) -> Vec<Outcome> {
    cases.iter().map(|c| run_case(c, lib)).collect()
}

fn fmt_lanes(l: &[f64]) -> String {
    if l.is_empty() {
        return "-".into();
    }
    l.iter()
        .map(|x| format!("{:.7e}", x))
        .collect::<Vec<_>>()
        .join(",")
}

/// `N cases: P pass, F fail, K non-finite where finite expected`, over the table's cases
/// and, when given, the sweep's points (a point passes when it breaks no rule).
pub fn summary(outcomes: &[Outcome], sweep: Option<&sweep::Sweep>) -> String {
    let (mut n, mut pass, mut nonfinite) = (
        outcomes.len(),
        outcomes.iter().filter(|o| o.pass).count(),
        outcomes.iter().filter(|o| o.nonfinite).count(),
    );
    if let Some(sw) = sweep {
        // A nodedef that could not be swept and a stale NaN-absorbing row count as one
        // failed case each.
        n += sw.points + sw.unbuilt.len() + sw.stale_rows.len();
        pass += (sw.points + sw.unbuilt.len()).saturating_sub(sw.failed_points);
        nonfinite += sw.nonfinite_points;
    }
    format!(
        "{n} cases: {pass} pass, {} fail, {nonfinite} non-finite where finite expected",
        n - pass
    )
}

/// The outcomes as a table (case, kind, reference, interp32, jit, error, pass), the
/// table's summary line, and, when given, the sweep's problems and summary followed by the
/// summary line of both.
pub fn table(outcomes: &[Outcome], sweep: Option<&sweep::Sweep>) -> String {
    let mut s = String::from("case\tkind\treference\tinterp32\tjit\terror\tpass\n");
    for o in outcomes {
        let kind = match o.case.kind {
            Kind::Stiff => "stiff",
            Kind::Extreme => "extreme",
        };
        let pass = match (&o.failure, o.pass) {
            (Some(e), _) => format!("error: {e}"),
            (None, true) => "pass".into(),
            (None, false) if o.nonfinite => "FAIL (non-finite)".into(),
            (None, false) => "FAIL".into(),
        };
        s.push_str(&format!(
            "{}\t{kind}\t{}\t{}\t{}\t{:.2e}\t{pass}{}\n",
            o.case.name,
            fmt_lanes(&o.reference),
            fmt_lanes(&o.interp32),
            fmt_lanes(&o.jit),
            o.error,
            if o.case.unstable {
                " (known unstable)"
            } else {
                ""
            }
        ));
    }
    s.push_str(&format!("table: {}\n", summary(outcomes, None)));
    if let Some(sw) = sweep {
        s.push_str(&sweep::report(sw));
        s.push_str(&summary(outcomes, Some(sw)));
        s.push('\n');
    }
    s
}

/// The outcomes as JSON: `{"cases": [{"name", "kind", "nodedef", "line", "unstable",
/// "reference", "interp32", "jit", "error", "nonfinite", "pass", "failure"}], "sweep":
/// {"nodedefs", "points", "failed_points", "nonfinite_points", "absorbed", "stale_rows",
/// "problems": [{"nodedef", "point", "rule", "detail"}], "summary"}, "summary"}` (non-finite
/// numbers as the strings "nan", "inf" and "-inf"; "sweep" only when the sweep ran).
pub fn json(outcomes: &[Outcome], sweep: Option<&sweep::Sweep>) -> String {
    use serde_json::{json, Value};
    let num = |x: f64| -> Value {
        if x.is_nan() {
            "nan".into()
        } else if x.is_infinite() {
            if x > 0.0 { "inf" } else { "-inf" }.into()
        } else {
            x.into()
        }
    };
    let arr = |l: &[f64]| Value::Array(l.iter().map(|x| num(*x)).collect());
    let cases: Vec<Value> = outcomes
        .iter()
        .map(|o| {
            json!({
                "name": o.case.name,
                "kind": match o.case.kind {
                    Kind::Stiff => "stiff",
                    Kind::Extreme => "extreme",
                },
                "nodedef": o.case.nodedef,
                "line": o.case.line,
                "unstable": o.case.unstable,
                "reference": arr(&o.reference),
                "interp32": arr(&o.interp32),
                "jit": arr(&o.jit),
                "error": num(o.error),
                "nonfinite": o.nonfinite,
                "pass": o.pass,
                "failure": o.failure,
            })
        })
        .collect();
    let mut report = json!({ "cases": cases });
    if let Some(sw) = sweep {
        let problems: Vec<Value> = sw
            .problems
            .iter()
            .map(|p| {
                json!({
                    "nodedef": p.nodedef,
                    "point": p.point,
                    "rule": p.rule.to_string(),
                    "detail": p.detail,
                })
            })
            .collect();
        report["sweep"] = json!({
            "nodedefs": sw.nodedefs,
            "points": sw.points,
            "failed_points": sw.failed_points,
            "nonfinite_points": sw.nonfinite_points,
            "absorbed": sw.absorbed.len(),
            "stale_rows": sw.stale_rows.len(),
            "problems": problems,
            "summary": sw.summary(),
        });
    }
    report["summary"] = summary(outcomes, sweep).into();
    crate::report::to_text(&report)
}
