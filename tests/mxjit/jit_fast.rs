//! `OptLevel::Fast`: the inline approximations give exactly the bits of
//! `mxjit_runtime::approx` (behind the nodes' guards) for ordinary and extreme inputs, stay
//! within their documented errors of the precise JIT, and every probe compiles in that mode
//! and agrees with `OptLevel::Speed` on every output that has no approximated node.

use std::sync::Arc;

use mxjit::codegen::{self, CompiledMaterial, Isa, OptLevel};
use mxjit::ir::{self, Request};
use mxjit::library::Library;
use mxjit::types::{Type, Value};
use mxjit_runtime::approx::{self, Scalar};
use mxjit_runtime::ShadingContext;

use crate::common::same_bits as same;

/// A one-node float graph `category(in1[, in2])` with its inputs as parameters.
fn compile(category: &str, inputs: &[&str], opt: OptLevel) -> CompiledMaterial {
    let ins: String = inputs
        .iter()
        .map(|i| format!("<input name=\"{i}\" type=\"float\" value=\"0.5\" />"))
        .collect();
    let text = format!(
        "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n  <{category} name=\"n\" type=\"float\">{ins}</{category}>\n  <output name=\"out\" type=\"float\" nodename=\"n\" />\n</materialx>\n"
    );
    let doc = Arc::new(mxjit::front::load_str(&text, "fast.mtlx", &Default::default()).unwrap());
    let lib = Library::stdlib().for_document(&doc).unwrap();
    let opts = ir::BuildOptions {
        params: inputs.iter().map(|i| format!("n/{i}")).collect(),
        ..Default::default()
    };
    let g = ir::build(&lib, &doc, &Request::All, &opts).unwrap();
    CompiledMaterial::compile(&g, opt).unwrap()
}

/// `k` nodes `category(in1[, in2])` side by side (one depth: the fast JIT evaluates them
/// together, four lanes per vector), outputs `out0`.. and every input a parameter.
fn compile_batch(category: &str, inputs: &[&str], k: usize) -> CompiledMaterial {
    let mut nodes = String::new();
    let mut params = vec![];
    for j in 0..k {
        let ins: String = inputs
            .iter()
            .map(|i| format!("<input name=\"{i}\" type=\"float\" value=\"0.5\" />"))
            .collect();
        nodes.push_str(&format!(
            "  <{category} name=\"n{j}\" type=\"float\">{ins}</{category}>\n  <output name=\"out{j}\" type=\"float\" nodename=\"n{j}\" />\n"
        ));
        params.extend(inputs.iter().map(|i| format!("n{j}/{i}")));
    }
    let text =
        format!("<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n{nodes}</materialx>\n");
    let doc = Arc::new(mxjit::front::load_str(&text, "batch.mtlx", &Default::default()).unwrap());
    let lib = Library::stdlib().for_document(&doc).unwrap();
    let opts = ir::BuildOptions {
        params,
        ..Default::default()
    };
    let g = ir::build(&lib, &doc, &Request::All, &opts).unwrap();
    CompiledMaterial::compile(&g, OptLevel::Fast).unwrap()
}

/// `approx::pow` behind power's guards (as the precise lowering): y == 0 gives 1, x == 0 or
/// a negative x with a non-integer y give 0.
fn guarded_pow(o: &mut Scalar, x: f32, y: f32) -> f32 {
    if y == 0.0 {
        1.0
    } else if x == 0.0 || (x < 0.0 && y.floor() != y) {
        0.0
    } else {
        approx::pow(o, x, y)
    }
}

fn run(cm: &mut CompiledMaterial, args: &[f32]) -> f32 {
    for (k, a) in args.iter().enumerate() {
        cm.set_param(k, &Value::Floats(Type::Float, vec![*a]))
            .unwrap();
    }
    let mut buf = [0f32];
    cm.eval_into(&ShadingContext::default(), &mut buf);
    buf[0]
}

/// Ordinary and extreme inputs.
fn inputs() -> Vec<f32> {
    let mut v: Vec<f32> = mxjit_cli::diff::EXTREMES.to_vec();
    v.extend([
        f32::MAX,
        f32::MIN,
        f32::MIN_POSITIVE,
        1e-30,
        88.7,
        89.0,
        -103.0,
        -104.0,
    ]);
    for i in 0..=400 {
        let t = -10.0 + i as f32 * 0.05;
        v.push(t);
        v.push(t * 1000.0);
        v.push(t * 0.1 + 0.001);
    }
    v
}

#[test]
fn inline_approximations_equal_the_runtime_bit_for_bit() {
    check_inline("host");
}

/// The same on the baseline ISA (x86-64: SSE2 only), where the approximations are emitted
/// on scalars with branches for selects and libm calls for fma, floor and nearest.
#[test]
fn inline_approximations_equal_the_runtime_bit_for_bit_on_the_baseline_isa() {
    codegen::with_isa(Isa::Baseline, || check_inline("baseline"));
}

fn check_inline(isa: &str) {
    let o = &mut Scalar;
    let ln_floor = (f32::MIN_POSITIVE as f64).ln() as f32;
    // GLSL clamp as the interpreter and the precise lowering compute it: max(NaN, -1) is -1.
    let clamp = |x: f32| if x.is_nan() { -1.0 } else { x.clamp(-1.0, 1.0) };
    type Ref = Box<dyn Fn(&mut Scalar, f32, f32) -> f32>;
    let cases: Vec<(&str, &[&str], Ref)> = vec![
        ("sin", &["in"], Box::new(|o, x, _| approx::sin(o, x))),
        ("cos", &["in"], Box::new(|o, x, _| approx::cos(o, x))),
        ("tan", &["in"], Box::new(|o, x, _| approx::tan(o, x))),
        ("exp", &["in"], Box::new(|o, x, _| approx::exp(o, x))),
        (
            "ln",
            &["in"],
            Box::new(move |o, x, _| if x <= 0.0 { ln_floor } else { approx::ln(o, x) }),
        ),
        (
            "asin",
            &["in"],
            Box::new(move |o, x, _| approx::asin(o, clamp(x))),
        ),
        (
            "acos",
            &["in"],
            Box::new(move |o, x, _| approx::acos(o, clamp(x))),
        ),
        (
            "atan2",
            &["iny", "inx"],
            Box::new(|o, y, x| {
                if y == 0.0 && x == 0.0 {
                    0.0
                } else {
                    approx::atan2(o, y, x)
                }
            }),
        ),
        ("power", &["in1", "in2"], Box::new(guarded_pow)),
    ];
    let xs = inputs();
    let mut checked = 0;
    // Six nodes at one depth: one vector of four sites and one of two.
    const K: usize = 6;
    for (category, ins, reference) in &cases {
        let mut cm = compile_batch(category, ins, K);
        assert_eq!(cm.lanes(), K);
        let mut buf = [0f32; K];
        for start in (0..xs.len()).step_by(K) {
            let args: Vec<(f32, f32)> = (0..K)
                .map(|j| {
                    let a = xs[(start + j) % xs.len()];
                    (a, xs[(start * 7 + j * 13) % xs.len()])
                })
                .collect();
            let mut k = 0;
            for &(a, b) in &args {
                for v in [a, b].into_iter().take(ins.len()) {
                    cm.set_param(k, &Value::Floats(Type::Float, vec![v]))
                        .unwrap();
                    k += 1;
                }
            }
            cm.eval_into(&ShadingContext::default(), &mut buf);
            for (j, &(a, b)) in args.iter().enumerate() {
                let want = reference(o, a, b);
                assert!(
                    same(buf[j], want),
                    "batched {category} #{j}({a:e}, {b:e}): jit {:e}, runtime {want:e}",
                    buf[j]
                );
                checked += 1;
            }
        }
    }
    for (category, ins, reference) in &cases {
        let mut cm = compile(category, ins, OptLevel::Fast);
        let pairs: Vec<(f32, f32)> = if ins.len() == 1 {
            xs.iter().map(|&x| (x, 0.0)).collect()
        } else {
            let few: Vec<f32> = xs.iter().step_by(7).copied().collect();
            few.iter()
                .flat_map(|&a| few.iter().map(move |&b| (a, b)))
                .collect()
        };
        for (a, b) in pairs {
            let got = run(&mut cm, &[a, b][..ins.len()]);
            let want = reference(o, a, b);
            assert!(
                same(got, want),
                "{category}({a:e}, {b:e}): jit {got:e}, runtime {want:e}"
            );
            checked += 1;
        }
    }
    eprintln!("jit_fast ({isa} ISA): {checked} evaluations equal the runtime's approximations");
}

#[test]
fn fast_stays_within_the_documented_errors_of_precise() {
    // (node, inputs, argument range, bound on |fast - precise| / max(1, |precise|)).
    let cases: [(&str, &[&str], f32, f32, f64); 8] = [
        ("sin", &["in"], -1e4, 1e4, 2e-7),
        ("cos", &["in"], -1e4, 1e4, 2e-7),
        ("exp", &["in"], -80.0, 80.0, 2e-7),
        ("ln", &["in"], 1e-6, 1e6, 2e-7),
        ("asin", &["in"], -1.0, 1.0, 4e-7),
        ("acos", &["in"], -1.0, 1.0, 4e-7),
        ("atan2", &["iny", "inx"], -10.0, 10.0, 4e-7),
        ("power", &["in1", "in2"], 0.01, 4.0, 4e-6),
    ];
    for (category, ins, lo, hi, bound) in cases {
        let (mut fast, mut precise) = (
            compile(category, ins, OptLevel::Fast),
            compile(category, ins, OptLevel::Speed),
        );
        let mut worst = 0f64;
        for i in 0..=2000 {
            let a = lo + (hi - lo) * i as f32 / 2000.0;
            let b = if category == "power" {
                -4.0 + 8.0 * ((i * 7919) % 2001) as f32 / 2000.0
            } else {
                lo + (hi - lo) * ((i * 7919) % 2001) as f32 / 2000.0
            };
            let args = [a, b];
            let (f, p) = (
                run(&mut fast, &args[..ins.len()]),
                run(&mut precise, &args[..ins.len()]),
            );
            if p.abs() > 1e4 {
                continue;
            }
            let e = (f as f64 - p as f64).abs() / (p as f64).abs().max(1.0);
            worst = worst.max(e);
        }
        eprintln!("{category}: fast against precise at most {worst:.2e}");
        assert!(worst <= bound, "{category}: {worst:e} > {bound:e}");
    }
}

#[test]
fn every_probe_compiles_fast_and_agrees_where_nothing_is_approximated() {
    let files = crate::common::probe_documents();
    let (mut compiled, mut equal, mut differing) = (0, 0, 0);
    for f in &files {
        let doc = Arc::new(mxjit::front::load_file(f, &Default::default()).unwrap());
        let lib = Library::stdlib().for_document(&doc).unwrap();
        let g = ir::build(&lib, &doc, &Request::All, &Default::default()).unwrap();
        let precise = CompiledMaterial::compile(&g, OptLevel::Speed)
            .unwrap_or_else(|e| panic!("{}: {e}", f.display()));
        let fast = CompiledMaterial::compile(&g, OptLevel::Fast)
            .unwrap_or_else(|e| panic!("{}: {e}", f.display()));
        compiled += 1;
        let approximated = g.nodes.iter().any(|n| match &n.expr {
            ir::Expr::Op { op, .. } => op.info().approximated,
            _ => false,
        });
        let (mut a, mut b) = (vec![0f32; fast.lanes()], vec![0f32; precise.lanes()]);
        let mut all_same = true;
        for row in 0..8 {
            for col in 0..8 {
                let ctx = ShadingContext::bake_pixel(col, row, 8, 8);
                fast.eval_into(&ctx, &mut a);
                precise.eval_into(&ctx, &mut b);
                all_same &= a.iter().zip(&b).all(|(x, y)| same(*x, *y));
            }
        }
        if !approximated {
            assert!(
                all_same,
                "{}: no approximated node, yet Fast differs",
                f.display()
            );
            equal += 1;
        } else {
            differing += (!all_same) as usize;
        }
    }
    eprintln!(
        "jit_fast: {compiled} probes compiled in both modes; {equal} without approximated nodes equal bit for bit; {differing} with them differ somewhere"
    );
    assert!(compiled > 600, "{compiled}");
}

/// Every probe compiled for the baseline ISA gives the host ISA's bits, precise and fast, at
/// ordinary and extreme shading points, in its scalar and its batch function.
#[test]
fn the_baseline_isa_gives_the_host_isa_bits() {
    let files = crate::common::probe_documents();
    let mut points: Vec<ShadingContext> = (0..16)
        .map(|i| ShadingContext::bake_pixel(i % 4, i / 4, 4, 4))
        .collect();
    points.extend(
        mxjit_cli::diff::EXTREMES
            .iter()
            .map(|&x| ShadingContext::filled(x)),
    );
    let mut compiled = 0;
    for f in &files {
        let doc = Arc::new(mxjit::front::load_file(f, &Default::default()).unwrap());
        let lib = Library::stdlib().for_document(&doc).unwrap();
        let g = ir::build(&lib, &doc, &Request::All, &Default::default()).unwrap();
        for opt in [OptLevel::Speed, OptLevel::Fast] {
            let Ok(host) = CompiledMaterial::compile(&g, opt) else {
                continue;
            };
            let base = codegen::with_isa(Isa::Baseline, || CompiledMaterial::compile(&g, opt))
                .unwrap_or_else(|e| panic!("{}: baseline {opt:?}: {e}", f.display()));
            assert!(
                base.has_batch_function(),
                "{}: no baseline batch function",
                f.display()
            );
            let (mut a, mut b) = (vec![0f32; host.lanes()], vec![0f32; base.lanes()]);
            // The baseline batch function too, over every point at once (a partial batch
            // at the end).
            let mut batch = vec![0f32; points.len() * base.lanes()];
            base.eval_batch(&points, &mut batch);
            for (i, ctx) in points.iter().enumerate() {
                host.eval_into(ctx, &mut a);
                base.eval_into(ctx, &mut b);
                let c = &batch[i * base.lanes()..][..base.lanes()];
                for (k, ((x, y), z)) in a.iter().zip(&b).zip(c).enumerate() {
                    assert!(
                        same(*x, *y) && same(*x, *z),
                        "{} {opt:?} lane {k}: host {x:e}, baseline {y:e}, baseline batch {z:e}",
                        f.display()
                    );
                }
            }
            compiled += 1;
        }
    }
    eprintln!(
        "jit_fast: {compiled} probe compiles give the same bits on the host and baseline ISAs"
    );
    assert!(compiled > 1200, "{compiled}");
}

/// power with constant exponents (the fast JIT specialises non-integer ones, one node alone
/// and six side by side) gives the bits of the guards around `approx::pow`.
#[test]
fn constant_exponents_equal_the_runtime_bit_for_bit() {
    let o = &mut Scalar;
    let reference = guarded_pow;
    let all = [1.66f32, -0.37, 2.0, 3.0, 0.0, 1e-3, -2.5, 7.25];
    // Six non-integer exponents: the whole vector takes the specialised path.
    let nonint = [1.66f32, -0.37, 1e-3, -2.5, 7.25, 0.5];
    let xs = inputs();
    let mut checked = 0;
    for (k, exps) in [(1usize, &all[..]), (6, &all[..]), (6, &nonint[..])] {
        for (start, _) in exps.iter().enumerate() {
            let es: Vec<f32> = (0..k).map(|j| exps[(start + j) % exps.len()]).collect();
            let mut nodes = String::new();
            let mut params = vec![];
            for (j, e) in es.iter().enumerate() {
                nodes.push_str(&format!(
                    "  <power name=\"n{j}\" type=\"float\"><input name=\"in1\" type=\"float\" value=\"0.5\" /><input name=\"in2\" type=\"float\" value=\"{e}\" /></power>\n  <output name=\"out{j}\" type=\"float\" nodename=\"n{j}\" />\n"
                ));
                params.push(format!("n{j}/in1"));
            }
            let text = format!(
                "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n{nodes}</materialx>\n"
            );
            let doc =
                Arc::new(mxjit::front::load_str(&text, "pow.mtlx", &Default::default()).unwrap());
            let lib = Library::stdlib().for_document(&doc).unwrap();
            let opts = ir::BuildOptions {
                params,
                ..Default::default()
            };
            let g = ir::build(&lib, &doc, &Request::All, &opts).unwrap();
            let mut cm = CompiledMaterial::compile(&g, OptLevel::Fast).unwrap();
            let mut buf = vec![0f32; k];
            for (i, _) in xs.iter().enumerate().step_by(3) {
                let args: Vec<f32> = (0..k).map(|j| xs[(i + j * 5) % xs.len()]).collect();
                for (j, a) in args.iter().enumerate() {
                    cm.set_param(j, &Value::Floats(Type::Float, vec![*a]))
                        .unwrap();
                }
                cm.eval_into(&ShadingContext::default(), &mut buf);
                for j in 0..k {
                    let want = reference(o, args[j], es[j]);
                    assert!(
                        same(buf[j], want),
                        "power({:e}, {}) of {k}: jit {:e}, runtime {want:e}",
                        args[j],
                        es[j],
                        buf[j]
                    );
                    checked += 1;
                }
            }
        }
    }
    eprintln!("jit_fast: {checked} powers with constant exponents equal the runtime's");
}
