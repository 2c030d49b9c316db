//! Golden probes: every stdlib nodedef that can be evaluated in texture space, driven over a
//! 16 x 16 image and compared with the reference bake committed in tests/probes/golden.
//!
//! `scripts/make_probes.py` writes one document per nodedef (tests/probes/<NODEDEF>.mtlx, a
//! nodegraph `probe` with driven inputs), bakes it with the reference oracle and lists every
//! nodedef in tests/probes/index.tsv (probed / not-probed, with the reason). This test needs
//! only those committed files, so it never skips.
//!
//! Each probe output is built twice, folded (as hosts build it: constant inputs are computed
//! by the IR folder) and unfolded (the interpreter computes every node), and evaluated with the
//! f32 interpreter on both and the f64 interpreter on the unfolded one, at every pixel of the
//! bake convention (../shared/oracle/README.md): pixel (col, row) has uv = ((col + 0.5) / 16,
//! 1 - (row + 0.5) / 16), row 0 at the top. The shading context is `ShadingContext::bake(u, v)`
//! with the footprint of one pixel of the bake (du/dx = 1/16, dv/dy = -1/16), which is what
//! the reference's screen-space derivatives see for the raw texture coordinates (`splitlr` and
//! `splittb` filter their step by it). Values map to RGBA as the bake does: float, boolean and
//! integer (x, x, x, 1); vector2 (x, y, 0, 1); vector3/color3 (x, y, z, 1); vector4/color4
//! (x, y, z, w); a surface shader or material (color, 1) (the reference renders the closure's
//! emitted color, opaque: see tests/mxjit/conformance.rs).
//!
//! A value matches when |got - ref| <= tol * max(1, |ref|), NaN equals only NaN and an
//! infinity only itself; tol comes from tests/probes/tolerances.tsv by node category. f32 and
//! f64 must both match the golden, and must agree with each other within the same tolerance.

use std::collections::HashMap;

use crate::common::golden::{read_exr, read_tolerances, rel_err};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use mxjit::document::Document;
use mxjit::front::{load_file, LoadOptions};
use mxjit::interp::{Interp, V};
use mxjit::ir::{build, BuildOptions, Graph, Request};
use mxjit::library::Library;
use mxjit_runtime::{Real, ShadingContext};

const N: usize = 16;

/// Nodedefs every probe uses to drive its inputs: a failure here explains many others.
const HELPERS: &[&str] = &[
    "ND_texcoord_vector2",
    "ND_extract_vector2",
    "ND_multiply_float",
    "ND_add_float",
    "ND_combine2_vector2",
    "ND_combine3_color3",
    "ND_combine3_vector3",
    "ND_combine4_color4",
    "ND_combine4_vector4",
    "ND_creatematrix_vector3_matrix33",
    "ND_creatematrix_vector4_matrix44",
    "ND_extract_matrix33",
    "ND_extract_matrix44",
    "ND_surface_unlit",
];

fn probes_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/probes")
}

/// One row of index.tsv.
struct Entry {
    nodedef: String,
    node: String,
    probed: bool,
    outputs: Vec<String>,
}

fn read_index() -> Vec<Entry> {
    let text = std::fs::read_to_string(probes_dir().join("index.tsv")).expect("index.tsv");
    text.lines()
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .map(|l| {
            let f: Vec<&str> = l.split('\t').collect();
            assert!(f.len() >= 4, "malformed index.tsv line: {l}");
            Entry {
                nodedef: f[0].to_string(),
                node: f[1].to_string(),
                probed: f[2] == "probed",
                outputs: f[3]
                    .split(',')
                    .filter(|s| !s.is_empty())
                    .map(String::from)
                    .collect(),
            }
        })
        .collect()
}

fn show<R: Real>(v: &V<'_, R>) -> String {
    match v {
        V::F { .. } => {
            let l: Vec<String> = v
                .lanes()
                .iter()
                .map(|x| format!("{:e}", x.to_f64()))
                .collect();
            format!("({})", l.join(", "))
        }
        V::I(i) => format!("{i}"),
        V::B(b) => format!("{b}"),
        V::S(s) => format!("{s:?}"),
        V::Shader {
            color,
            transparency,
        } => format!(
            "shader(color {:?}, transparency {:?})",
            color.map(|x| x.to_f64()),
            transparency.map(|x| x.to_f64())
        ),
        V::Null => "null".into(),
    }
}

/// The probe node's inputs at one pixel: driven ones evaluated (f32), others as written.
fn describe_inputs(lib: &Library, doc: &Arc<Document>, ctx: &ShadingContext) -> String {
    let Some(ng) = doc.child(Document::ROOT, "probe") else {
        return String::new();
    };
    let Some(node) = doc.child(ng, "node") else {
        return String::new();
    };
    let mut parts = vec![];
    for id in doc.children(node) {
        let e = doc.get(id);
        if let Some(src) = e.attr_nonempty("nodename") {
            let req = Request::Paths(vec![format!("probe/{src}")]);
            let v = build(lib, doc, &req, &BuildOptions::default())
                .map_err(|e| e.to_string())
                .and_then(|g| {
                    let mut it = Interp::<f32>::new(&g).map_err(|e| e.to_string())?;
                    Ok(show(&it.eval(ctx)[0]))
                })
                .unwrap_or_else(|e| format!("<{e}>"));
            parts.push(format!("{}={v}", e.name));
        } else if let Some(v) = e.attr("value") {
            parts.push(format!("{}={v}", e.name));
        }
    }
    parts.join(" ")
}

/// The worst error of one output at one precision and where it first failed.
#[derive(Default)]
struct Check {
    max: f64,
    first: Option<(usize, usize, [f64; 4], [f64; 4])>,
}

impl Check {
    fn add(&mut self, col: usize, row: usize, got: [f64; 4], want: [f64; 4], tol: f64) {
        let e = (0..4).map(|c| rel_err(got[c], want[c])).fold(0.0, f64::max);
        self.max = self.max.max(e);
        if e > tol && self.first.is_none() {
            self.first = Some((col, row, got, want));
        }
    }
}

enum Outcome {
    /// The worst f32 error against the golden.
    Pass(f64),
    /// Failures per precision label ("f32", "f64", "f64-vs-f32"), as report lines.
    Fail(Vec<(&'static str, String)>),
}

/// Per output, the RGBA of every pixel (row-major), `None` where the value has no pixel form.
type Pixels = Vec<Vec<Option<[f64; 4]>>>;

/// The f32 (and, with `f64_too`, the f64) interpreter's pixels of every output of `g`.
fn evaluate(g: &Graph, f64_too: bool) -> Result<(Pixels, Pixels), String> {
    let mut i32_ = Interp::<f32>::new(g).map_err(|e| e.to_string())?;
    let mut i64_ = Interp::<f64>::new(g).map_err(|e| e.to_string())?;
    let mut r32 = vec![vec![]; g.outputs.len()];
    let mut r64 = vec![vec![]; g.outputs.len()];
    for row in 0..N {
        for col in 0..N {
            let ctx = ShadingContext::bake_pixel(col, row, N, N);
            for (k, v) in i32_.eval(&ctx).iter().enumerate() {
                r32[k].push(v.bake_rgba());
            }
            if f64_too {
                for (k, v) in i64_.eval(&ctx).iter().enumerate() {
                    r64[k].push(v.bake_rgba());
                }
            }
        }
    }
    Ok((r32, r64))
}

fn probe(lib: &Library, e: &Entry, tol: f64) -> Outcome {
    let dir = probes_dir();
    let fail = |msg: String| Outcome::Fail(vec![("f32", msg.clone()), ("f64", msg)]);
    let doc = match load_file(
        &dir.join(format!("{}.mtlx", e.nodedef)),
        &LoadOptions::default(),
    ) {
        Ok(d) => Arc::new(d),
        Err(err) => return fail(format!("load: {err}")),
    };
    let lib = match lib.for_document(&doc) {
        Ok(l) => l,
        Err(err) => return fail(format!("library: {err}")),
    };
    let paths = e.outputs.iter().map(|o| format!("probe/{o}")).collect();
    let req = Request::Paths(paths);
    // Folded (as a host builds it) and unfolded: constant inputs (integers, booleans) are
    // computed by the folder in the first and by the interpreter in the second.
    let unfolded = BuildOptions {
        fold: false,
        ..Default::default()
    };
    let (g, raw) = match (
        build(&lib, &doc, &req, &BuildOptions::default()),
        build(&lib, &doc, &req, &unfolded),
    ) {
        (Ok(g), Ok(raw)) => (g, raw),
        (Err(err), _) | (_, Err(err)) => return fail(format!("build: {err}")),
    };
    let (r32f, r32, r64) = match (evaluate(&g, false), evaluate(&raw, true)) {
        (Ok((r32f, _)), Ok((r32, r64))) => (r32f, r32, r64),
        (Err(err), _) | (_, Err(err)) => return fail(format!("interp: {err}")),
    };
    let mut fails = vec![];
    let mut worst = 0.0f64;
    for (k, o) in e.outputs.iter().enumerate() {
        let golden = match read_exr(&dir.join(format!("golden/{}__{o}.exr", e.nodedef))) {
            Ok((_, p)) if p.len() == N * N => p,
            Ok(_) => return fail(format!("{o}: golden is not {N} x {N}")),
            Err(err) => return fail(format!("{o}: {err}")),
        };
        let mut checks = [(); 4].map(|_| Check::default());
        let mut missing = None;
        for row in 0..N {
            for col in 0..N {
                let i = row * N + col;
                let want = golden[i].map(|x| x as f64);
                let (Some(af), Some(a), Some(b)) = (r32f[k][i], r32[k][i], r64[k][i]) else {
                    missing.get_or_insert((col, row));
                    continue;
                };
                checks[0].add(col, row, af, want, tol);
                checks[1].add(col, row, a, want, tol);
                checks[2].add(col, row, b, want, tol);
                checks[3].add(col, row, b, a, tol);
            }
        }
        if let Some((col, row)) = missing {
            let ctx = ShadingContext::bake_pixel(col, row, N, N);
            let msg = format!(
                "{o}: no pixel value (type {}) at ({col},{row}); inputs: {}",
                g.outputs[k].ty,
                describe_inputs(&lib, &doc, &ctx)
            );
            fails.push(("f32", msg.clone()));
            fails.push(("f64", msg));
            continue;
        }
        worst = worst.max(checks[0].max).max(checks[1].max);
        let labels = [
            ("f32", "folded f32"),
            ("f32", "unfolded f32"),
            ("f64", "unfolded f64"),
            ("f64-vs-f32", "unfolded f64 vs f32"),
        ];
        for ((label, what), c) in labels.into_iter().zip(&checks) {
            if let Some((col, row, got, want)) = c.first {
                let ctx = ShadingContext::bake_pixel(col, row, N, N);
                let against = if label == "f64-vs-f32" { "f32" } else { "ref" };
                let mut msg = String::new();
                let _ = write!(
                    msg,
                    "{o} ({what}): max err {:.3e} (tol {tol:e}); first at pixel ({col},{row}) \
                     uv=({}, {}): got {:?} {against} {:?}; inputs: {}",
                    c.max,
                    ctx.texcoord[0][0],
                    ctx.texcoord[0][1],
                    got,
                    want,
                    describe_inputs(&lib, &doc, &ctx)
                );
                fails.push((label, msg));
            }
        }
    }
    if fails.is_empty() {
        Outcome::Pass(worst)
    } else {
        Outcome::Fail(fails)
    }
}

#[test]
fn probes_match_the_reference_goldens() {
    let index = read_index();
    let tols = read_tolerances(&probes_dir().join("tolerances.tsv"));
    let base = Library::stdlib();
    // Every stdlib nodedef; the embedded pbr shader interfaces are opaque (the host's) and
    // have no probe.
    let stdlib = base
        .nodedefs()
        .iter()
        .filter(|nd| nd.origin == mxjit::library::nodedef::DefOrigin::Builtin)
        .count();
    assert_eq!(
        index.len(),
        stdlib,
        "index.tsv must list every stdlib nodedef (run scripts/make_probes.py)"
    );
    let mut expected: Vec<String> = index
        .iter()
        .filter(|e| e.probed)
        .flat_map(|e| {
            e.outputs
                .iter()
                .map(move |o| format!("{}__{o}.exr", e.nodedef))
        })
        .collect();
    expected.sort();
    let mut present: Vec<String> = std::fs::read_dir(probes_dir().join("golden"))
        .expect("tests/probes/golden")
        .filter_map(|f| f.ok().map(|f| f.file_name().to_string_lossy().into_owned()))
        .collect();
    present.sort();
    assert_eq!(
        present, expected,
        "tests/probes/golden must hold exactly the goldens of index.tsv (run scripts/make_probes.py)"
    );
    let mut probed = 0;
    let mut failing: HashMap<&'static str, Vec<String>> = HashMap::new();
    let mut report = String::new();
    let mut failed_nodedefs = vec![];
    let mut worst: HashMap<&str, (f64, String)> = HashMap::new();
    for e in &index {
        assert!(
            base.by_name(&e.nodedef).is_some(),
            "{} is in index.tsv but not in the library",
            e.nodedef
        );
        if !e.probed {
            continue;
        }
        probed += 1;
        let Some((class, tol)) = tols.get(&e.node) else {
            panic!("tolerances.tsv has no class for node category {}", e.node);
        };
        let lines = match probe(&base, e, *tol) {
            Outcome::Pass(err) => {
                let w = worst.entry(class.as_str()).or_insert((0.0, String::new()));
                if err >= w.0 {
                    *w = (err, e.nodedef.clone());
                }
                continue;
            }
            Outcome::Fail(lines) => lines,
        };
        {
            failed_nodedefs.push(e.nodedef.clone());
            for (label, msg) in lines {
                let list = failing.entry(label).or_default();
                if list.last() != Some(&e.nodedef) {
                    list.push(e.nodedef.clone());
                }
                let _ = writeln!(
                    report,
                    "  {} [{label}] ({}, {class}): {msg}",
                    e.nodedef, e.node
                );
            }
        }
    }
    let helpers: Vec<&String> = failed_nodedefs
        .iter()
        .filter(|n| HELPERS.contains(&n.as_str()))
        .collect();
    if !report.is_empty() {
        println!("failing probes:\n{report}");
    }
    if !helpers.is_empty() {
        println!("note: probe helper nodedefs fail, so probes that use them fail too: {helpers:?}");
    }
    let mut classes: Vec<_> = worst.iter().collect();
    classes.sort_by(|a, b| a.0.cmp(b.0));
    println!("largest f32 error of the passing probes, by tolerance class:");
    for (class, (err, nd)) in classes {
        println!("  {class}: {err:.3e} ({nd})");
    }
    let count = |l: &str| failing.get(l).map_or(0, |v| v.len());
    println!(
        "probes: {probed} probed / {} nodedefs, {} failing (f32), {} failing (f64)",
        index.len(),
        count("f32"),
        count("f64")
    );
    println!(
        "probes: {} with f64 and f32 disagreeing beyond the tolerance",
        count("f64-vs-f32")
    );
    assert!(
        failed_nodedefs.is_empty(),
        "{} probes fail: {failed_nodedefs:?}",
        failed_nodedefs.len()
    );
}
