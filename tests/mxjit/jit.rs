//! JIT against the f32 interpreter: every probe compiles and gives bit-identical results
//! (NaN equals NaN) at every pixel of a 16 x 16 bake.

use std::sync::Arc;

use mxjit::codegen::{CompiledMaterial, OptLevel};
use mxjit::interp::Interp;
use mxjit::ir::{self, Request};
use mxjit::library::Library;
use mxjit_runtime::ShadingContext;

use crate::common::same_bits as same;

/// The IR of probe document `f`, unfolded (the evaluators, not the folder, compute it).
fn unfolded(f: &std::path::Path) -> ir::Graph {
    let doc = Arc::new(mxjit::front::load_file(f, &Default::default()).unwrap());
    let lib = Library::stdlib().for_document(&doc).unwrap();
    let opts = ir::BuildOptions {
        fold: false,
        ..Default::default()
    };
    ir::build(&lib, &doc, &Request::All, &opts).unwrap()
}

#[test]
fn compiled_probes_match_the_interpreter_bit_for_bit() {
    let files = crate::common::probe_documents();
    let (mut compiled, mut mismatches, mut failed) = (0, vec![], vec![]);
    for f in &files {
        let g = unfolded(f);
        let cm = match CompiledMaterial::compile(&g, OptLevel::Speed) {
            Ok(cm) => cm,
            Err(e) => {
                failed.push(format!("{}: {e}", f.display()));
                continue;
            }
        };
        compiled += 1;
        let mut it = Interp::<f32>::new(&g).unwrap();
        let mut buf = vec![0f32; cm.lanes()];
        for row in 0..16 {
            for col in 0..16 {
                let ctx = ShadingContext::bake_pixel(col, row, 16, 16);
                cm.eval_into(&ctx, &mut buf);
                let want = it.eval(&ctx);
                for (slot, w) in cm.outputs().iter().zip(&want) {
                    let Some(w) = w.output_words() else {
                        continue;
                    };
                    let got = &buf[slot.offset..slot.offset + slot.lanes];
                    if !got.iter().zip(&w).all(|(a, b)| same(*a, *b)) {
                        mismatches.push(format!(
                            "{}: {} at ({col}, {row}): jit {got:?}, interp {w:?}",
                            f.display(),
                            slot.name
                        ));
                    }
                }
            }
        }
    }
    println!(
        "jit: {compiled} of {} probes compiled, {} mismatching pixels",
        files.len(),
        mismatches.len(),
    );
    assert!(
        failed.is_empty(),
        "{} probes failed to compile: {failed:#?}",
        failed.len()
    );
    assert!(
        mismatches.is_empty(),
        "{}",
        mismatches[..mismatches.len().min(20)].join("\n")
    );
    assert_eq!(compiled, files.len(), "every probe compiles");
}

#[test]
fn compiled_material_is_send_sync_and_evaluates_context_reads() {
    fn assert_send_sync<T: Send + Sync>() {}
    assert_send_sync::<CompiledMaterial>();
    let text = r#"<?xml version="1.0"?><materialx version="1.39">
      <position name="p" type="vector3"><input name="space" type="string" value="world" /></position>
      <add name="a" type="vector3"><input name="in1" type="vector3" nodename="p" /><input name="in2" type="float" value="0.5" /></add>
      <divide name="d" type="float"><input name="in1" type="float" value="1" /><input name="in2" type="float" value="0" /></divide>
      <output name="out" type="vector3" nodename="a" />
      <output name="safe" type="float" nodename="d" />
    </materialx>"#;
    let doc = Arc::new(mxjit::front::load_str(text, "t.mtlx", &Default::default()).unwrap());
    let lib = Library::stdlib().for_document(&doc).unwrap();
    let opts = ir::BuildOptions {
        fold: false,
        ..Default::default()
    };
    let g = ir::build(&lib, &doc, &Request::All, &opts).unwrap();
    let cm = CompiledMaterial::compile(&g, OptLevel::None).unwrap();
    let ctx = ShadingContext {
        position_world: [1.0, 2.0, 3.0],
        ..Default::default()
    };
    let mut out = [0f32; 4];
    // Evaluate from another thread: the closure is Send + Sync.
    let cm2 = cm.clone();
    let handle = std::thread::spawn(move || {
        let mut o = [0f32; 4];
        cm2.eval_into(&ctx, &mut o);
        o
    });
    out.copy_from_slice(&handle.join().unwrap());
    assert_eq!(out, [1.5, 2.5, 3.5, 0.0]);
}

/// Compiling, evaluating and dropping other materials never changes a compiled one, and a
/// clone keeps the code alive after the original drops.
#[test]
fn compiled_materials_are_independent() {
    let doc_for = |k: f32| {
        let text = format!(
            r#"<?xml version="1.0"?><materialx version="1.39">
              <texcoord name="uv" type="vector2" />
              <multiply name="m" type="vector2"><input name="in1" type="vector2" nodename="uv" /><input name="in2" type="float" value="{k}" /></multiply>
              <noise2d name="n" type="float"><input name="texcoord" type="vector2" nodename="m" /></noise2d>
              <output name="out" type="float" nodename="n" />
            </materialx>"#
        );
        let doc = Arc::new(mxjit::front::load_str(&text, "t.mtlx", &Default::default()).unwrap());
        let lib = Library::stdlib().for_document(&doc).unwrap();
        let g = ir::build(&lib, &doc, &Request::All, &Default::default()).unwrap();
        CompiledMaterial::compile(&g, OptLevel::Speed).unwrap()
    };
    let ctx = ShadingContext::bake(0.3, 0.7);
    let eval = |cm: &CompiledMaterial| {
        let mut o = [0f32; 1];
        cm.eval_into(&ctx, &mut o);
        o[0]
    };
    let a = doc_for(3.0);
    let before = eval(&a);
    for k in 0..20 {
        let b = doc_for(5.0 + k as f32);
        assert_ne!(eval(&b).to_bits(), before.to_bits());
        drop(b);
        assert_eq!(eval(&a).to_bits(), before.to_bits());
    }
    let kept = a.clone();
    drop(a);
    assert_eq!(eval(&kept).to_bits(), before.to_bits());
}

/// A parameter value of the wrong type or lane count is an error, never a write past the
/// parameter.
#[test]
fn set_param_checks_type_and_lanes() {
    use mxjit::types::{Type, Value};
    let text = r#"<?xml version="1.0"?><materialx version="1.39">
      <multiply name="m" type="color3"><input name="in1" type="color3" value="1, 2, 3" /><input name="in2" type="float" value="2" /></multiply>
      <output name="out" type="color3" nodename="m" />
    </materialx>"#;
    let doc = Arc::new(mxjit::front::load_str(text, "t.mtlx", &Default::default()).unwrap());
    let lib = Library::stdlib().for_document(&doc).unwrap();
    let opts = ir::BuildOptions {
        params: vec!["m/in1".into(), "m/in2".into()],
        ..Default::default()
    };
    let g = ir::build(&lib, &doc, &Request::All, &opts).unwrap();
    let mut cm = CompiledMaterial::compile(&g, OptLevel::Speed).unwrap();
    let i1 = g.params.iter().position(|p| p.name == "m/in1").unwrap();
    let i2 = g.params.iter().position(|p| p.name == "m/in2").unwrap();
    assert!(cm
        .set_param(i1, &Value::Floats(Type::Color3, vec![1.0]))
        .is_err());
    assert!(cm
        .set_param(i1, &Value::Floats(Type::Float, vec![1.0]))
        .is_err());
    assert!(cm.set_param(i2, &Value::Integer(3)).is_err());
    assert!(cm
        .set_param(9, &Value::Floats(Type::Float, vec![1.0]))
        .is_err());
    cm.set_param(i1, &Value::Floats(Type::Color3, vec![0.5, 1.0, 1.5]))
        .unwrap();
    cm.set_param(i2, &Value::Floats(Type::Float, vec![4.0]))
        .unwrap();
    let mut out = [0f32; 3];
    cm.eval_into(&ShadingContext::default(), &mut out);
    assert_eq!(out, [2.0, 4.0, 6.0]);
}

/// A context per point that varies every field a graph may read: a pixel of a bake, with
/// point `i` of a batch also taking turns at extreme texture coordinates, positions and
/// frames while the others stay ordinary.
fn batch_contexts(n: usize, seed: usize) -> Vec<ShadingContext> {
    let extremes = [
        f32::NAN,
        f32::INFINITY,
        -f32::INFINITY,
        1e38,
        -1e-45,
        0.0,
        -0.0,
        3.5e-39,
    ];
    (0..n)
        .map(|i| {
            let (col, row) = ((i * 7 + seed) % 16, (i * 3 + seed / 16) % 16);
            let mut c = ShadingContext::bake_pixel(col, row, 16, 16);
            if (i + seed).is_multiple_of(3) {
                let x = extremes[(i + seed) % extremes.len()];
                c.texcoord[0][(i / 3) % 2] = x;
                c.position_object[i % 3] = x;
                c.position_world[(i + 1) % 3] = x;
                c.normal_world[i % 3] = x;
                c.frame = x;
            }
            c
        })
        .collect()
}

#[test]
fn batches_give_every_point_the_scalar_bits() {
    let files = crate::common::probe_documents();
    let mut mismatches = vec![];
    let mut batched = 0;
    for f in &files {
        let g = unfolded(f);
        for opt in [OptLevel::Speed, OptLevel::Fast] {
            let cm = CompiledMaterial::compile(&g, opt)
                .unwrap_or_else(|e| panic!("{}: {e}", f.display()));
            batched += cm.has_batch_function() as usize;
            let lanes = cm.lanes();
            let long = if opt == OptLevel::Speed { 4096 } else { 64 };
            for (n, seed) in [(1, 0), (3, 5), (4, 17), (5, 2), (17, 9), (long, 1)] {
                let ctxs = batch_contexts(n, seed);
                let mut got = vec![0f32; n * lanes];
                cm.eval_batch(&ctxs, &mut got);
                let mut want = vec![0f32; lanes];
                for (i, c) in ctxs.iter().enumerate() {
                    cm.eval_into(c, &mut want);
                    let g = &got[i * lanes..(i + 1) * lanes];
                    if !g.iter().zip(&want).all(|(a, b)| same(*a, *b)) {
                        mismatches.push(format!(
                            "{} ({opt:?}): batch of {n}, point {i}: batch {g:?}, scalar {want:?}",
                            f.display()
                        ));
                    }
                }
            }
        }
    }
    println!(
        "batch: {batched} of {} compiled probes have a batch function, {} mismatching points",
        2 * files.len(),
        mismatches.len()
    );
    assert!(
        mismatches.is_empty(),
        "{}",
        mismatches[..mismatches.len().min(20)].join("\n")
    );
}

/// `CompiledMaterial::context_reads` holds every context word and the named properties the
/// code reads: on every probe (both opt levels), setting every other word to NaN or to 7
/// (and dropping the named properties when it says none are read) changes no bit of any
/// point, in the scalar and the batch function.
#[test]
fn context_reads_hold_every_field_a_material_reads() {
    let files = crate::common::probe_documents();
    let (mut checked, mut words, mut mismatches) = (0, 0u64, vec![]);
    for f in &files {
        let g = unfolded(f);
        for opt in [OptLevel::Speed, OptLevel::Fast] {
            let cm = CompiledMaterial::compile(&g, opt)
                .unwrap_or_else(|e| panic!("{}: {e}", f.display()));
            let reads = cm.context_reads();
            words += reads.words() as u64;
            let lanes = cm.lanes();
            let ctxs: Vec<ShadingContext> = batch_contexts(9, 4)
                .into_iter()
                .map(|mut c| {
                    c.geomprops = crate::jit_extreme::geomprops(0.25);
                    c
                })
                .collect();
            let mut want = vec![0f32; ctxs.len() * lanes];
            cm.eval_batch(&ctxs, &mut want);
            for poison in [f32::NAN, 7.0] {
                let poisoned: Vec<ShadingContext> = ctxs
                    .iter()
                    .map(|c| {
                        let mut c = c.clone();
                        c.set_unread(&reads, poison);
                        c
                    })
                    .collect();
                let mut got = vec![0f32; ctxs.len() * lanes];
                cm.eval_batch(&poisoned, &mut got);
                let mut one = vec![0f32; lanes];
                for (i, c) in poisoned.iter().enumerate() {
                    cm.eval_into(c, &mut one);
                    let w = &want[i * lanes..(i + 1) * lanes];
                    let b = &got[i * lanes..(i + 1) * lanes];
                    let ok = |x: &[f32]| x.iter().zip(w).all(|(a, b)| same(*a, *b));
                    if !ok(&one) || !ok(b) {
                        mismatches.push(format!(
                            "{} ({opt:?}), unread = {poison}, point {i}: {w:?}, scalar {one:?}, batch {b:?}",
                            f.display()
                        ));
                    }
                }
            }
            checked += 1;
        }
    }
    println!(
        "context reads: {checked} compiled probes, {words} context words read in all, {} mismatching points",
        mismatches.len()
    );
    assert!(
        mismatches.is_empty(),
        "{}",
        mismatches[..mismatches.len().min(20)].join("\n")
    );
}

/// `eval_soa` gives every point of a structure of arrays the bits `eval_batch` gives its
/// context, on every probe at both opt levels and several lengths, whether the arrays hold
/// every word of the contexts or only those the material reads (the rest from the base).
#[test]
fn soa_points_get_the_batch_bits() {
    use mxjit_runtime::{Field, SoaPoints};
    let files = crate::common::probe_documents();
    let mut mismatches = vec![];
    for f in &files {
        let g = unfolded(f);
        for opt in [OptLevel::Speed, OptLevel::Fast] {
            let cm = CompiledMaterial::compile(&g, opt)
                .unwrap_or_else(|e| panic!("{}: {e}", f.display()));
            let reads = cm.context_reads();
            let lanes = cm.lanes();
            for (n, seed) in [(1, 3), (4, 8), (7, 1), (17, 6)] {
                let ctxs: Vec<ShadingContext> = batch_contexts(n, seed)
                    .into_iter()
                    .map(|mut c| {
                        c.geomprops = crate::jit_extreme::geomprops(0.5);
                        c
                    })
                    .collect();
                let mut want = vec![0f32; n * lanes];
                cm.eval_batch(&ctxs, &mut want);
                let every: Vec<(Field, usize)> = Field::all()
                    .flat_map(|f| (0..f.words()).map(move |c| (f, c)))
                    .collect();
                let read: Vec<(Field, usize)> = reads.fields().collect();
                for (which, words) in [("every word", &every), ("the words read", &read)] {
                    let arrays: Vec<Vec<f32>> = words
                        .iter()
                        .map(|&(f, c)| ctxs.iter().map(|x| x.get(f, c).unwrap()).collect())
                        .collect();
                    // The base differs from every point in every word it is not given.
                    let mut base = ShadingContext::filled(-3.0);
                    base.geomprops = ctxs[0].geomprops.clone();
                    let mut points = SoaPoints::new(n, base);
                    for (&(f, c), a) in words.iter().zip(&arrays) {
                        points.set(f, c, a);
                    }
                    let mut got = vec![0f32; n * lanes];
                    cm.eval_soa(&points, &mut got);
                    for i in 0..n {
                        let w = &want[i * lanes..(i + 1) * lanes];
                        let s: Vec<f32> = (0..lanes).map(|l| got[l * n + i]).collect();
                        if !s.iter().zip(w).all(|(a, b)| same(*a, *b)) {
                            mismatches.push(format!(
                                "{} ({opt:?}), {which}, {n} points, point {i}: soa {s:?}, batch {w:?}",
                                f.display()
                            ));
                        }
                    }
                }
            }
        }
    }
    assert!(
        mismatches.is_empty(),
        "{} mismatching points:\n{}",
        mismatches.len(),
        mismatches[..mismatches.len().min(20)].join("\n")
    );
}

/// `min`, `max` and `clamp` with one operand a folded constant (the single `minss`/`maxss`
/// lowering for nonzero constant numbers, the NaN-tested one otherwise) and with both
/// operands read from the context, at every pair of special values: the scalar function,
/// the batch function and interp32 give the same bits (NaN equals NaN).
#[test]
fn min_max_clamp_keep_their_nan_and_signed_zero_rules() {
    let specials = [
        0.0f32,
        -0.0,
        1.0,
        -1.0,
        0.5,
        1e-45,
        -1e-45,
        3e38,
        f32::INFINITY,
        f32::NEG_INFINITY,
        f32::NAN,
    ];
    // A constant `name` of value `c` as nodes that fold to it (a document cannot write
    // Inf or NaN): exp(1000) is Inf, times -1 is -Inf, times 0 is NaN.
    let konst = |name: &str, c: f32| -> String {
        let big = format!(
            r#"<exp name="{name}_e" type="float"><input name="in" type="float" value="1000" /></exp>"#
        );
        let times = |k: &str| {
            format!(
                r#"{big}<multiply name="{name}" type="float"><input name="in1" type="float" nodename="{name}_e" /><input name="in2" type="float" value="{k}" /></multiply>"#
            )
        };
        if c.is_nan() {
            times("0")
        } else if c == f32::INFINITY {
            times("1")
        } else if c == f32::NEG_INFINITY {
            times("-1")
        } else {
            format!(
                r#"<constant name="{name}" type="float"><input name="value" type="float" value="{c:e}" /></constant>"#
            )
        }
    };
    // x is the position's x, y its y, c a folded constant.
    let mut graphs = vec![];
    for op in ["min", "max"] {
        graphs.push(format!(
            r#"<{op} name="n" type="float"><input name="in1" type="float" nodename="x" /><input name="in2" type="float" nodename="y" /></{op}>"#
        ));
        for c in specials {
            for (in1, in2) in [("x", "c"), ("c", "x")] {
                graphs.push(format!(
                    r#"{}<{op} name="n" type="float"><input name="in1" type="float" nodename="{in1}" /><input name="in2" type="float" nodename="{in2}" /></{op}>"#,
                    konst("c", c)
                ));
            }
        }
    }
    for lo in specials {
        for hi in [0.0f32, -0.0, 1.0, f32::NAN, f32::INFINITY] {
            graphs.push(format!(
                r#"{}{}<clamp name="n" type="float"><input name="in" type="float" nodename="x" /><input name="low" type="float" nodename="lo" /><input name="high" type="float" nodename="hi" /></clamp>"#,
                konst("lo", lo),
                konst("hi", hi)
            ));
        }
    }
    let ctxs: Vec<ShadingContext> = specials
        .iter()
        .flat_map(|&x| {
            specials.iter().map(move |&y| ShadingContext {
                position_object: [x, y, 0.0],
                ..Default::default()
            })
        })
        .collect();
    let mut bad = vec![];
    for node in &graphs {
        let text = format!(
            r#"<?xml version="1.0"?><materialx version="1.39">
              <position name="p" type="vector3" />
              <extract name="x" type="float"><input name="in" type="vector3" nodename="p" /><input name="index" type="integer" value="0" /></extract>
              <extract name="y" type="float"><input name="in" type="vector3" nodename="p" /><input name="index" type="integer" value="1" /></extract>
              {node}
              <output name="out" type="float" nodename="n" />
            </materialx>"#
        );
        let doc = Arc::new(mxjit::front::load_str(&text, "t.mtlx", &Default::default()).unwrap());
        let lib = Library::stdlib().for_document(&doc).unwrap();
        let g = ir::build(&lib, &doc, &Request::All, &Default::default()).unwrap();
        let mut it = Interp::<f32>::new(&g).unwrap();
        for opt in [OptLevel::None, OptLevel::Speed] {
            let cm = CompiledMaterial::compile(&g, opt).unwrap();
            let mut batch = vec![0f32; ctxs.len()];
            cm.eval_batch(&ctxs, &mut batch);
            for (c, b) in ctxs.iter().zip(&batch) {
                let want = match it.eval(c)[0] {
                    mxjit::interp::V::F { l, .. } => l[0],
                    ref v => panic!("{node}: {v:?}"),
                };
                let mut s = [0f32];
                cm.eval_into(c, &mut s);
                if !same(s[0], want) || !same(*b, want) {
                    bad.push(format!(
                        "{node} ({opt:?}) at x={:?} y={:?}: scalar {:?}, batch {b:?}, interp32 {want:?}",
                        c.position_object[0], c.position_object[1], s[0]
                    ));
                }
            }
        }
    }
    assert!(bad.is_empty(), "{}", bad[..bad.len().min(20)].join("\n"));
}
