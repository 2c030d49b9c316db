//! The hand-written Rust peers (`mxjit_cli::bench::peers`) against the JIT and the f64
//! interpreter.
//!
//! For each peer, its graph (benches/graphs/STEM.mtlx) is built with `Request::All` and
//! compiled with `OptLevel::Speed`; the peer, the JIT and `Interp::<f64>` are evaluated at
//! every pixel of a 64 x 64 bake (`ShadingContext::bake_pixel_quad`), at 256 random points
//! (texture coordinates in [0, 1], positions in [-2, 2]^3, random unit normals; fixed seed)
//! and at a few extreme points (`ShadingContext::filled`).
//!
//! Tolerance against the JIT: none. The peers repeat the JIT's precise lowering operation for
//! operation (the same IEEE f32 operations in the same order, the same libm functions, the
//! same runtime noise functions), so every lane must have the JIT's bits; a NaN lane must be
//! a NaN (NaN payloads are not compared: which operand's payload an x86 instruction
//! propagates depends on the operand order the compiler picked).
//!
//! Against `Interp::<f64>` (an independent evaluation of the graph, so this checks that the
//! peer is the graph's math and its layout): the largest absolute difference at the
//! ordinary points must stay under [`F64_TOL`]; it is printed with the largest distance in
//! f32 ulps (to the f64 value rounded to f32), like the JIT's.

use std::path::PathBuf;
use std::sync::Arc;

use mxjit::codegen::{CompiledMaterial, OptLevel};
use mxjit::interp::Interp;
use mxjit::ir::{self, Request};
use mxjit::library::Library;
use mxjit::ShadingContext;
use mxjit_cli::bench::peers::{peer, Peer, PEERS};
use mxjit_cli::diff::ulp_distance;

/// Side of the bake grid.
const GRID: usize = 64;
/// Random points.
const RANDOM: usize = 256;
/// The largest absolute difference of a peer (or the JIT) from `Interp::<f64>` at the
/// ordinary points: the graphs' outputs are O(1) (clamped to [0, 1], or noise of amplitude
/// about 1.5 plus a few grading chains), and f32 evaluation of them is good to about 1e-5;
/// 1e-3 leaves room for error growth through `pow`/`exp` while still failing for any wrong
/// constant, operand or lane order.
const F64_TOL: f64 = 1e-3;

/// The graphs every peer must have.
const GRAPHS: [&str; 3] = ["arithmetic", "noise", "trig"];

/// The points: the 64 x 64 bake, then the random points; then the extreme points, after
/// index `ordinary` (the returned count of ordinary points).
fn points() -> (Vec<ShadingContext>, usize) {
    let mut pts = Vec::with_capacity(GRID * GRID + RANDOM + 8);
    for row in 0..GRID {
        for col in 0..GRID {
            pts.push(ShadingContext::bake_pixel_quad(col, row, GRID, GRID));
        }
    }
    let mut rng = mxjit_cli::diff::SplitMix(0x5eed_0007);
    for _ in 0..RANDOM {
        let mut c = ShadingContext::default();
        let uv = [rng.range(0.0, 1.0), rng.range(0.0, 1.0)];
        let p = [0; 3].map(|_| rng.range(-2.0, 2.0));
        let n = rng.unit_vector();
        for t in c.texcoord.iter_mut() {
            *t = [uv[0], uv[1], 0.0];
        }
        c.position_object = p;
        c.position_world = p;
        c.normal_object = n;
        c.normal_world = n;
        pts.push(c);
    }
    let ordinary = pts.len();
    for x in [
        0.0,
        -0.0,
        1.0,
        -1.0,
        1e-38,
        1e30,
        -1e30,
        f32::INFINITY,
        f32::NEG_INFINITY,
        f32::NAN,
    ] {
        pts.push(ShadingContext::filled(x));
    }
    (pts, ordinary)
}

/// The worst differences found for one peer.
#[derive(Default)]
struct Worst {
    abs: f64,
    ulp: u64,
}

impl Worst {
    fn add(&mut self, got: f32, want: f64) {
        if want.is_finite() {
            self.abs = self.abs.max((got as f64 - want).abs());
            self.ulp = self.ulp.max(ulp_distance(got, want as f32));
        }
    }
}

fn graph_path(stem: &str) -> PathBuf {
    PathBuf::from(crate::ROOT)
        .join("benches/graphs")
        .join(format!("{stem}.mtlx"))
}

/// Checks one peer; returns a line of its differences.
fn check(p: &Peer, pts: &[ShadingContext], ordinary: usize) -> String {
    let path = graph_path(p.graph);
    let doc = Arc::new(mxjit::front::load_file(&path, &Default::default()).expect("load"));
    let lib = Library::stdlib().for_document(&doc).expect("library");
    let g = ir::build(&lib, &doc, &Request::All, &Default::default()).expect("build");
    let cm = CompiledMaterial::compile(&g, OptLevel::Speed).expect("compile");
    let mut it = Interp::<f64>::new(&g).expect("interpreter");
    let lanes = cm.lanes();
    assert!(lanes > 0, "{}: no lanes", p.graph);

    // The peer writes exactly the compiled lane count: a longer buffer keeps its sentinel
    // past `lanes`, and a buffer one lane short is left untouched.
    let sentinel = f32::from_bits(0x7fa5_a5a5);
    let mut probe = vec![sentinel; lanes + 4];
    (p.eval)(&pts[0], &mut probe);
    let written = probe
        .iter()
        .take_while(|x| x.to_bits() != sentinel.to_bits())
        .count();
    assert_eq!(written, lanes, "{}: lanes the peer writes", p.graph);
    assert!(
        probe[lanes..]
            .iter()
            .all(|x| x.to_bits() == sentinel.to_bits()),
        "{}: the peer writes past its lanes",
        p.graph
    );
    let mut short = vec![sentinel; lanes - 1];
    (p.eval)(&pts[0], &mut short);
    assert!(
        short.iter().all(|x| x.to_bits() == sentinel.to_bits()),
        "{}: the peer wrote into a short buffer",
        p.graph
    );

    let mut got = vec![0f32; lanes];
    let mut jit = vec![0f32; lanes];
    let mut want = vec![0f64; lanes];
    let (mut vs_jit, mut vs_f64, mut jit_vs_f64) =
        (Worst::default(), Worst::default(), Worst::default());
    let mut exact = 0usize;
    for (k, ctx) in pts.iter().enumerate() {
        got.fill(f32::NAN);
        (p.eval)(ctx, &mut got);
        cm.eval_into(ctx, &mut jit);
        for (i, (a, b)) in got.iter().zip(&jit).enumerate() {
            let same = a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan());
            assert!(
                same,
                "{}: point {k} lane {i}: peer {a:e} ({:#010x}), JIT {b:e} ({:#010x})",
                p.graph,
                a.to_bits(),
                b.to_bits()
            );
            exact += 1;
            vs_jit.add(*a, *b as f64);
        }
        if k >= ordinary {
            continue;
        }
        // The interpreter's outputs, laid out as the compiled slots say.
        let vals = it.eval(ctx);
        assert_eq!(vals.len(), cm.outputs().len(), "{}: outputs", p.graph);
        for (slot, v) in cm.outputs().iter().zip(&vals) {
            let l = v.lanes();
            assert_eq!(l.len(), slot.lanes, "{}: {} lanes", p.graph, slot.name);
            want[slot.offset..slot.offset + slot.lanes].copy_from_slice(l);
        }
        for i in 0..lanes {
            vs_f64.add(got[i], want[i]);
            jit_vs_f64.add(jit[i], want[i]);
            assert!(
                want[i].is_finite() && (got[i] as f64 - want[i]).abs() <= F64_TOL,
                "{}: point {k} lane {i}: peer {}, interp64 {}",
                p.graph,
                got[i],
                want[i]
            );
        }
    }
    format!(
        "{:>10}: {lanes} lanes, {} points ({ordinary} ordinary), {exact} lanes bit-equal to \
         the JIT (max abs {:e}, {} ulp); vs interp64 at the ordinary points: peer max abs \
         {:.3e}, {} ulp; JIT max abs {:.3e}, {} ulp",
        p.graph,
        pts.len(),
        vs_jit.abs,
        vs_jit.ulp,
        vs_f64.abs,
        vs_f64.ulp,
        jit_vs_f64.abs,
        jit_vs_f64.ulp
    )
}

#[test]
fn every_benchmark_graph_has_a_peer() {
    for g in GRAPHS {
        let p = peer(g).unwrap_or_else(|| panic!("no peer for {g}"));
        assert_eq!(p.graph, g);
        assert!(graph_path(g).is_file(), "{g}: no benches/graphs/{g}.mtlx");
    }
    assert!(peer("no-such-graph").is_none());
    let mut names: Vec<_> = PEERS.iter().map(|p| p.graph).collect();
    names.sort_unstable();
    names.dedup();
    assert_eq!(names.len(), PEERS.len(), "duplicate peers");
}

#[test]
fn peers_match_the_jit_bit_for_bit() {
    let (pts, ordinary) = points();
    for p in PEERS {
        let line = check(p, &pts, ordinary);
        println!("{line}");
    }
}
