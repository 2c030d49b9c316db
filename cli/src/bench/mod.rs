//! Error against run time (`mxjit bench`): every evaluation mode of a graph, timed on one
//! thread over a fixed set of shading points and measured against the f64 interpreter.
//!
//! # Modes
//!
//! [`Mode`]: `interp64` (the yardstick), `interp32`, `jit-none` (Cranelift without
//! optimisation), `jit` (optimised, precise math: the host's libm through runtime calls),
//! `jit-fast` ([`OptLevel::Fast`]: inline polynomial approximations, see
//! `mxjit_runtime::approx`), `jit-batch` and `jit-fast-batch` (the same code evaluating
//! each chunk through `CompiledMaterial::eval_batch`: four points per call in f32x4
//! vectors), `jit-soa` (the same as `jit-batch` through `CompiledMaterial::eval_soa`: the
//! chunk's points as arrays of the context words the material reads, made before the clock
//! starts, and the results as arrays), `jit-trilinear` (`jit` with the store's cheaper
//! trilinear texture filter instead of the reference-matching EWA:
//! `StoreOptions::trilinear`), `jit-bake` (`mxjit bake`'s loop, `bake::bake_compiled`, on a
//! pool of one thread over the points as a square image, its allocation included; graphs of
//! one output that the bake writes straight into the image; on Linux the pool's thread and
//! the bench thread are pinned to one CPU for its passes), and `rust`, the hand-written
//! Rust of [`peers`] for the graphs that have one.
//!
//! # Points
//!
//! [`point`]: the pixels of a square bake (`ShadingContext::bake_pixel_quad`, the bake
//! convention of `mxjit bake` and the reference), [`BenchOptions::points`] of them
//! (default 65,536: 256 x 256), the same for every mode and graph.
//!
//! # Measures
//!
//! Per graph and mode ([`ModeResult`]):
//!
//! - **compile ms**: the median over [`BenchOptions::runs`] of compiling the built IR
//!   (`CompiledMaterial::compile_bound`) for the JIT modes, of binding an interpreter
//!   (`Interp::with_store`) for the interpreters, 0 for the peer. The IR build, common to
//!   every mode, is [`GraphResult::build_ms`].
//! - **ns per sample**: evaluation of every point on the calling thread, in chunks of 1024
//!   points whose contexts are made before the clock starts, writing every output lane to
//!   a result buffer; one warm-up pass and [`BenchOptions::runs`] timed passes per mode,
//!   the modes taking turns pass by pass (so that a change in the machine's state, such as
//!   another process or the clock frequency, falls on every mode alike), and the median.
//! - **errors** ([`ErrorStats`]) against `Interp::<f64>`'s lanes, kept in f64: the largest
//!   absolute difference, the RMS difference, the largest distance in f32 units in the last
//!   place to the f64 value rounded to f32, and the count of lanes where the f64 value is
//!   finite and the mode's is not. Lanes where the f64 value is not finite are left out of
//!   the first three (counted in [`ErrorStats::ref_nonfinite`]). Integer and boolean lanes
//!   compare as numbers. `interp64`'s own row measures its rounding to f32 (the results
//!   are f32 buffers in every mode): at most half an ulp.

pub mod peers;

use std::sync::Arc;
use std::time::Instant;

use mxjit_runtime::ShadingContext;

use crate::diff::ulp_distance;
use mxjit::codegen::{CompiledMaterial, OptLevel};
use mxjit::document::Document;
use mxjit::interp::{Interp, V};
use mxjit::ir::{BuildOptions, Graph, Request};
use mxjit::library::Library;
use mxjit::texture::TextureStore;
use mxjit::types::Type;

/// An evaluation mode.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// `Interp::<f64>`: the yardstick.
    Interp64,
    /// `Interp::<f32>`.
    Interp32,
    /// The JIT at [`OptLevel::None`].
    JitNone,
    /// The JIT at [`OptLevel::Speed`].
    Jit,
    /// The JIT at [`OptLevel::Fast`].
    JitFast,
    /// The JIT at [`OptLevel::Speed`], batched (`eval_batch`).
    JitBatch,
    /// The JIT at [`OptLevel::Fast`], batched.
    JitFastBatch,
    /// The JIT at [`OptLevel::Speed`] on structures of arrays (`eval_soa`).
    JitSoa,
    /// The JIT at [`OptLevel::Speed`] with trilinear texture filtering.
    JitTrilinear,
    /// The JIT at [`OptLevel::Speed`] through the bake's loop (`bake::bake_compiled`, what
    /// `mxjit bake` runs) on a pool of one thread, the points as a square image (graphs of
    /// one output that the bake writes straight into its image).
    JitBake,
    /// The hand-written Rust of [`peers`] (graphs without one skip it).
    Rust,
}

impl Mode {
    /// Every mode, in the order of the report.
    pub const ALL: [Mode; 11] = [
        Mode::Interp64,
        Mode::Interp32,
        Mode::JitNone,
        Mode::Jit,
        Mode::JitFast,
        Mode::JitBatch,
        Mode::JitFastBatch,
        Mode::JitSoa,
        Mode::JitTrilinear,
        Mode::JitBake,
        Mode::Rust,
    ];

    /// The mode's name on the command line and in reports.
    pub fn name(self) -> &'static str {
        match self {
            Mode::Interp64 => "interp64",
            Mode::Interp32 => "interp32",
            Mode::JitNone => "jit-none",
            Mode::Jit => "jit",
            Mode::JitFast => "jit-fast",
            Mode::JitBatch => "jit-batch",
            Mode::JitFastBatch => "jit-fast-batch",
            Mode::JitSoa => "jit-soa",
            Mode::JitTrilinear => "jit-trilinear",
            Mode::JitBake => "jit-bake",
            Mode::Rust => "rust",
        }
    }

    /// Parses a mode name (`interp` is also accepted for `interp32`).
    pub fn parse(s: &str) -> Option<Mode> {
        if s == "interp" {
            return Some(Mode::Interp32);
        }
        Mode::ALL.into_iter().find(|m| m.name() == s)
    }

    fn opt(self) -> Option<OptLevel> {
        match self {
            Mode::JitNone => Some(OptLevel::None),
            Mode::Jit | Mode::JitBatch | Mode::JitSoa | Mode::JitTrilinear | Mode::JitBake => {
                Some(OptLevel::Speed)
            }
            Mode::JitFast | Mode::JitFastBatch => Some(OptLevel::Fast),
            _ => None,
        }
    }
}

/// What to measure.
#[derive(Clone, Debug)]
pub struct BenchOptions {
    /// Shading points (default 65,536); rounded up to a square bake.
    pub points: usize,
    /// Timed runs per mode, after one warm-up run (default 5); the median is reported.
    pub runs: usize,
    /// Modes, in report order (`interp64`'s values are computed in any case: they are the
    /// reference).
    pub modes: Vec<Mode>,
    /// IR build options (default: folded, color-managed, as `mxjit bake` builds).
    pub build: BuildOptions,
}

impl Default for BenchOptions {
    fn default() -> Self {
        BenchOptions {
            points: 65_536,
            runs: 5,
            modes: Mode::ALL.to_vec(),
            build: BuildOptions::default(),
        }
    }
}

/// Errors of one mode against `Interp::<f64>`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ErrorStats {
    /// Largest |mode - f64| over lanes whose f64 value is finite (and the mode's too).
    pub max_abs: f64,
    /// Root mean square of the same differences.
    pub rms: f64,
    /// Largest distance in f32 ulps to the f64 value rounded to f32.
    pub max_ulp: u64,
    /// Lanes where the f64 value is finite and the mode's is not.
    pub nonfinite: usize,
    /// Lanes where the f64 value is not finite (left out of the above).
    pub ref_nonfinite: usize,
    /// Lanes compared (points x lanes, less the left-out ones).
    pub compared: usize,
    /// Where `max_abs` is reached: (point index, output name, lane within the output).
    pub worst: Option<(usize, String, usize)>,
}

/// One mode on one graph.
#[derive(Clone, Debug)]
pub struct ModeResult {
    /// The mode.
    pub mode: Mode,
    /// Median compile (or bind) time, ms.
    pub compile_ms: f64,
    /// Median evaluation time per shading point, ns.
    pub ns_per_sample: f64,
    /// Every timed run's ns per sample.
    pub ns_runs: Vec<f64>,
    /// Errors against `Interp::<f64>`.
    pub err: ErrorStats,
}

/// One graph: its size and every mode's result.
#[derive(Clone, Debug)]
pub struct GraphResult {
    /// The graph's name (the document's file stem).
    pub name: String,
    /// The outputs measured (the renderable elements, as `mxjit bake` picks them).
    pub outputs: Vec<String>,
    /// Nodes in the IR after folding and dead-node elimination.
    pub ir_nodes: usize,
    /// Result lanes per point.
    pub lanes: usize,
    /// Shading points.
    pub points: usize,
    /// IR build time (load excluded), ms.
    pub build_ms: f64,
    /// The modes measured, in [`BenchOptions::modes`] order (`rust` only if there is a
    /// peer).
    pub modes: Vec<ModeResult>,
}

impl GraphResult {
    /// The result of `mode`, if it was measured.
    pub fn mode(&self, mode: Mode) -> Option<&ModeResult> {
        self.modes.iter().find(|m| m.mode == mode)
    }
}

/// The side of the square bake of `points` shading points.
pub fn side(points: usize) -> usize {
    let mut s = (points as f64).sqrt() as usize;
    while s * s < points {
        s += 1;
    }
    s.max(1)
}

/// Shading point `i` of a bench with bake side `side` (row-major pixels).
pub fn point(i: usize, side: usize) -> ShadingContext {
    ShadingContext::bake_pixel_quad(i % side, i / side, side, side)
}

/// How each result lane reads as a number.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Lane {
    /// A float (a boolean is 0.0 or 1.0).
    Float,
    /// An integer's i32 bits.
    Int,
}

/// The lanes of each output in the compiled layout (`OutputSlot`'s documentation).
fn lane_layout(g: &Graph) -> Vec<(String, Vec<Lane>)> {
    g.outputs
        .iter()
        .map(|o| {
            let lanes = match &o.ty {
                Type::Integer => vec![Lane::Int],
                Type::Boolean => vec![Lane::Float],
                t if t.is_shader() => vec![Lane::Float; 6],
                t => vec![Lane::Float; t.lanes().unwrap_or(0)],
            };
            (o.name.clone(), lanes)
        })
        .collect()
}

/// Writes interpreter results as the JIT's words ([`V::output_words`]; a value-less shader
/// or a string as zeros over its lanes).
fn write_words<R: mxjit_runtime::Real>(
    vs: &[V<'_, R>],
    layout: &[(String, Vec<Lane>)],
    out: &mut [f32],
) {
    let mut k = 0;
    for (v, (_, lanes)) in vs.iter().zip(layout) {
        let n = lanes.len();
        match v.output_words() {
            Some(w) if w.len() == n => out[k..k + n].copy_from_slice(&w),
            _ => out[k..k + n].fill(0.0),
        }
        k += n;
    }
}

/// Writes `Interp::<f64>`'s results unrounded ([`V::lanes_f64`]: integers as their value).
fn write_f64(vs: &[V<'_, f64>], g: &Graph, layout: &[(String, Vec<Lane>)], out: &mut [f64]) {
    let mut k = 0;
    for ((v, o), (_, lanes)) in vs.iter().zip(&g.outputs).zip(layout) {
        let n = lanes.len();
        match v.lanes_f64(&o.ty) {
            Some(w) if w.len() == n => out[k..k + n].copy_from_slice(&w),
            _ => out[k..k + n].fill(0.0),
        }
        k += n;
    }
}

/// One mode's evaluator of a graph: `eval` writes every output's lanes in the compiled
/// layout (`CompiledMaterial::outputs`).
pub enum Evaluator<'g> {
    /// `Interp::<f64>` (results rounded to f32) and the graph's lane layout.
    Interp64(Interp<'g, f64>, Vec<(String, Vec<Lane>)>),
    /// `Interp::<f32>` and the graph's lane layout.
    Interp32(Interp<'g, f32>, Vec<(String, Vec<Lane>)>),
    /// A JIT mode's compiled material.
    Jit(CompiledMaterial),
    /// A batched JIT mode's compiled material.
    JitBatch(CompiledMaterial),
    /// The structure-of-arrays mode's compiled material (timed by `time_pass`).
    JitSoa(CompiledMaterial),
    /// The bake mode's compiled material and its pool of one thread (timed by `time_pass`).
    JitBake(CompiledMaterial, rayon::ThreadPool),
    /// A hand-written peer.
    Rust(fn(&ShadingContext, &mut [f32])),
}

impl<'g> Evaluator<'g> {
    /// The evaluator of `mode` for graph `g` (named `name`: the peer's key), binding its
    /// textures through `store`; `None` for [`Mode::Rust`] when the graph has no peer.
    pub fn new(
        mode: Mode,
        name: &str,
        g: &'g Graph,
        store: &Arc<TextureStore>,
    ) -> Result<Option<Evaluator<'g>>, String> {
        Ok(Some(match mode {
            Mode::Interp64 => Evaluator::Interp64(
                Interp::with_store(g, store).map_err(|e| e.to_string())?,
                lane_layout(g),
            ),
            Mode::Interp32 => Evaluator::Interp32(
                Interp::with_store(g, store).map_err(|e| e.to_string())?,
                lane_layout(g),
            ),
            Mode::JitNone
            | Mode::Jit
            | Mode::JitFast
            | Mode::JitBatch
            | Mode::JitFastBatch
            | Mode::JitSoa
            | Mode::JitTrilinear
            | Mode::JitBake => {
                let opt = mode.opt().unwrap_or(OptLevel::Speed);
                let trilinear;
                let store = if mode == Mode::JitTrilinear {
                    trilinear = TextureStore::new(mxjit::texture::StoreOptions {
                        trilinear: true,
                        ..store.options().clone()
                    });
                    &trilinear
                } else {
                    store
                };
                let bound = mxjit::texture::bind(g, store).map_err(|e| e.to_string())?;
                let cm =
                    CompiledMaterial::compile_bound(g, opt, &bound).map_err(|e| e.to_string())?;
                if matches!(mode, Mode::JitBatch | Mode::JitFastBatch) {
                    Evaluator::JitBatch(cm)
                } else if mode == Mode::JitSoa {
                    Evaluator::JitSoa(cm)
                } else if mode == Mode::JitBake {
                    if cm.outputs().len() != 1 || !crate::bake::writes_directly(&cm, 0) {
                        return Ok(None);
                    }
                    let pool = rayon::ThreadPoolBuilder::new()
                        .num_threads(1)
                        .build()
                        .map_err(|e| format!("no thread pool: {e}"))?;
                    Evaluator::JitBake(cm, pool)
                } else {
                    Evaluator::Jit(cm)
                }
            }
            Mode::Rust => match peers::peer(name) {
                Some(p) => Evaluator::Rust(p.eval),
                None => return Ok(None),
            },
        }))
    }

    /// Evaluates at `ctx` into `out` (the graph's lanes long).
    pub fn eval(&mut self, ctx: &ShadingContext, out: &mut [f32]) {
        match self {
            Evaluator::Interp64(it, l) => write_words(&it.eval(ctx), l, out),
            Evaluator::Interp32(it, l) => write_words(&it.eval(ctx), l, out),
            Evaluator::Jit(cm)
            | Evaluator::JitBatch(cm)
            | Evaluator::JitSoa(cm)
            | Evaluator::JitBake(cm, _) => cm.eval_into(ctx, out),
            Evaluator::Rust(f) => f(ctx, out),
        }
    }

    /// Evaluates at every point of `ctxs` into `out` (`lanes` per point): the batched
    /// modes in one `eval_batch` call, the others point by point.
    pub fn eval_chunk(&mut self, ctxs: &[ShadingContext], lanes: usize, out: &mut [f32]) {
        if let Evaluator::JitBatch(cm) = self {
            return cm.eval_batch(ctxs, out);
        }
        if lanes == 0 {
            for c in ctxs {
                self.eval(c, &mut []);
            }
        } else {
            for (c, o) in ctxs.iter().zip(out.chunks_exact_mut(lanes)) {
                self.eval(c, o);
            }
        }
    }
}

/// Evaluates every point once with `ev` into `out` (`lanes` per point); returns the ns
/// per sample. The contexts of each chunk of 1024 points are made before the clock starts;
/// for `jit-soa` so are the chunk's arrays, and the results are put back in point order after
/// it stops.
fn time_pass(n: usize, side: usize, lanes: usize, ev: &mut Evaluator, out: &mut [f32]) -> f64 {
    if let Evaluator::JitBake(cm, pool) = ev {
        // The whole square, as `mxjit bake --threads 1` bakes it (its image included), on
        // the CPU the other modes run on: the pool's thread is pinned to the bench thread's
        // CPU for the pass, and the bench thread with it (both restored after).
        let pin = affinity::Pin::here();
        let t = Instant::now();
        let px = pool.install(|| {
            let _worker = pin.as_ref().map(affinity::Pin::join);
            crate::bake::bake_compiled(cm, 0, side, side, true, &|_| {})
        });
        let ns = t.elapsed().as_nanos();
        drop(pin);
        let m = px.len().min(out.len());
        out[..m].copy_from_slice(&px[..m]);
        return ns as f64 / n as f64;
    }
    const CHUNK: usize = 1024;
    let mut ctxs: Vec<ShadingContext> = Vec::with_capacity(CHUNK);
    let mut ns = 0u128;
    for start in (0..n).step_by(CHUNK) {
        let end = (start + CHUNK).min(n);
        ctxs.clear();
        ctxs.extend((start..end).map(|i| point(i, side)));
        let buf = &mut out[start * lanes..end * lanes];
        if let Evaluator::JitSoa(cm) = ev {
            let fields: Vec<_> = cm.context_reads().fields().collect();
            let arrays: Vec<Vec<f32>> = fields
                .iter()
                .map(|&(f, c)| ctxs.iter().map(|x| x.get(f, c).unwrap_or(0.0)).collect())
                .collect();
            let mut points = mxjit_runtime::SoaPoints::new(ctxs.len(), ctxs[0].clone());
            for (&(f, c), a) in fields.iter().zip(&arrays) {
                points.set(f, c, a);
            }
            let mut soa = vec![0f32; buf.len()];
            let t = Instant::now();
            cm.eval_soa(&points, &mut soa);
            ns += t.elapsed().as_nanos();
            let m = ctxs.len();
            for (i, o) in buf.chunks_exact_mut(lanes.max(1)).enumerate() {
                for (l, x) in o.iter_mut().enumerate() {
                    *x = soa[l * m + i];
                }
            }
            continue;
        }
        let t = Instant::now();
        ev.eval_chunk(&ctxs, lanes, buf);
        ns += t.elapsed().as_nanos();
    }
    ns as f64 / n as f64
}

/// Pinning threads to one CPU for a pass of `jit-bake` (Linux; elsewhere nothing is
/// pinned). On a VM whose CPUs run at different speeds, a pool thread on another CPU than
/// the bench thread's would time the bake on another machine, in effect.
mod affinity {
    /// A thread pinned to one CPU, and its mask before; dropping it restores the mask.
    pub struct Pin {
        #[cfg(target_os = "linux")]
        cpu: usize,
        #[cfg(target_os = "linux")]
        before: libc::cpu_set_t,
    }

    impl Pin {
        /// Pins the calling thread to the CPU it runs on; `None` where that cannot be done.
        pub fn here() -> Option<Pin> {
            #[cfg(target_os = "linux")]
            {
                // SAFETY: sched_getcpu has no preconditions.
                let cpu = usize::try_from(unsafe { libc::sched_getcpu() }).ok()?;
                Pin::to(cpu)
            }
            #[cfg(not(target_os = "linux"))]
            {
                None
            }
        }

        /// Pins the calling thread to the CPU of `self`.
        pub fn join(&self) -> Option<Pin> {
            #[cfg(target_os = "linux")]
            {
                Pin::to(self.cpu)
            }
            #[cfg(not(target_os = "linux"))]
            {
                None
            }
        }

        #[cfg(target_os = "linux")]
        fn to(cpu: usize) -> Option<Pin> {
            let size = core::mem::size_of::<libc::cpu_set_t>();
            // SAFETY: cpu_set_t is plain bits (all zeros is the empty set); the calls read
            // and write the calling thread's mask (pid 0) through sets of `size` bytes.
            unsafe {
                let mut before: libc::cpu_set_t = core::mem::zeroed();
                if libc::sched_getaffinity(0, size, &mut before) != 0 {
                    return None;
                }
                let mut only: libc::cpu_set_t = core::mem::zeroed();
                libc::CPU_SET(cpu, &mut only);
                (libc::sched_setaffinity(0, size, &only) == 0).then_some(Pin { cpu, before })
            }
        }
    }

    impl Drop for Pin {
        fn drop(&mut self) {
            #[cfg(target_os = "linux")]
            // SAFETY: as in `Pin::to`. (The callers drop a pin on the thread that made it,
            // whose mask it restores.)
            unsafe {
                libc::sched_setaffinity(0, core::mem::size_of::<libc::cpu_set_t>(), &self.before);
            }
        }
    }
}

/// The median of `xs` (0 for none).
pub fn median(xs: &[f64]) -> f64 {
    let mut v: Vec<f64> = xs.iter().copied().filter(|x| !x.is_nan()).collect();
    if v.is_empty() {
        return 0.0;
    }
    v.sort_by(f64::total_cmp);
    let m = v.len() / 2;
    if v.len() % 2 == 1 {
        v[m]
    } else {
        0.5 * (v[m - 1] + v[m])
    }
}

/// Errors of `got` (f32 words in the compiled layout) against `reference`.
fn errors(got: &[f32], reference: &[f64], layout: &[(String, Vec<Lane>)]) -> ErrorStats {
    let kinds: Vec<(usize, usize, Lane)> = layout
        .iter()
        .enumerate()
        .flat_map(|(o, (_, ls))| ls.iter().enumerate().map(move |(l, k)| (o, l, *k)))
        .collect();
    let lanes = kinds.len();
    let mut s = ErrorStats::default();
    if lanes == 0 {
        return s;
    }
    let mut sum2 = 0.0f64;
    let mut worst = None;
    for (i, (g, r)) in got.iter().zip(reference).enumerate() {
        let (o, l, kind) = kinds[i % lanes];
        let x = match kind {
            Lane::Float => *g as f64,
            Lane::Int => g.to_bits() as i32 as f64,
        };
        if !r.is_finite() {
            s.ref_nonfinite += 1;
            continue;
        }
        if !x.is_finite() {
            s.nonfinite += 1;
            continue;
        }
        let d = (x - r).abs();
        sum2 += d * d;
        s.compared += 1;
        let ulp = match kind {
            Lane::Float => ulp_distance(*g, *r as f32),
            Lane::Int => d as u64,
        };
        s.max_ulp = s.max_ulp.max(ulp);
        if d > s.max_abs || worst.is_none() {
            if d > s.max_abs {
                s.max_abs = d;
            }
            worst = Some((i / lanes, o, l));
        }
    }
    if s.compared > 0 {
        s.rms = (sum2 / s.compared as f64).sqrt();
    }
    s.worst = worst.map(|(p, o, l)| (p, layout[o].0.clone(), l));
    s
}

/// Measures every mode of [`BenchOptions::modes`] on the renderable outputs of `doc`
/// (named `name` in the report), reading textures through `store`.
pub fn bench_document(
    name: &str,
    doc: &Arc<Document>,
    lib: &Library,
    store: &Arc<TextureStore>,
    opts: &BenchOptions,
) -> Result<GraphResult, String> {
    let t0 = Instant::now();
    let g = mxjit::ir::build(lib, doc, &Request::All, &opts.build).map_err(|e| e.to_string())?;
    let build_ms = t0.elapsed().as_secs_f64() * 1e3;
    bench_graph(name, &g, build_ms, store, opts)
}

/// [`bench_document`] of an already-built graph (`build_ms` is reported as given).
pub fn bench_graph(
    name: &str,
    g: &Graph,
    build_ms: f64,
    store: &Arc<TextureStore>,
    opts: &BenchOptions,
) -> Result<GraphResult, String> {
    // A texture graph whose files are missing would time its nodes' defaults.
    let bound = mxjit::texture::bind(g, store).map_err(|e| e.to_string())?;
    if let Some(f) = bound
        .iter()
        .flat_map(|t| t.files.iter())
        .find_map(|b| b.missing_file())
    {
        return Err(format!(
            "{name}: texture file {} does not exist; not timing the nodes' defaults (add its folder with --path)",
            f.display()
        ));
    }
    let layout = lane_layout(g);
    let lanes: usize = layout.iter().map(|(_, l)| l.len()).sum();
    let side = side(opts.points);
    let n = side * side;
    let runs = opts.runs.max(1);

    // The reference, untimed.
    let mut it64 = Interp::<f64>::with_store(g, store).map_err(|e| e.to_string())?;
    let mut reference = vec![0.0f64; n * lanes];
    if lanes > 0 {
        for (i, r) in reference.chunks_exact_mut(lanes).enumerate() {
            write_f64(&it64.eval(&point(i, side)), g, &layout, r);
        }
    }

    // Every mode's evaluator, compiled (or bound) `runs` times for the median.
    let mut evs = vec![];
    for &mode in &opts.modes {
        let mut ms = vec![];
        let mut ev = None;
        for _ in 0..runs {
            let t = Instant::now();
            ev = Evaluator::new(mode, name, g, store)?;
            ms.push(t.elapsed().as_secs_f64() * 1e3);
            if ev.is_none() {
                break;
            }
        }
        let Some(ev) = ev else { continue };
        if let Evaluator::Jit(cm) | Evaluator::JitBatch(cm) = &ev {
            if cm.lanes() != lanes {
                return Err(format!(
                    "{name}: the JIT writes {} lanes, the layout has {lanes}",
                    cm.lanes()
                ));
            }
        }
        let compile_ms = if mode == Mode::Rust { 0.0 } else { median(&ms) };
        evs.push((mode, compile_ms, ev, vec![0.0f32; n * lanes.max(1)], vec![]));
    }
    // Runs interleave the modes (a warm-up pass, then `runs` timed passes of each in turn),
    // so that a change of machine state affects every mode alike.
    for run in 0..=runs {
        for (_, _, ev, out, times) in evs.iter_mut() {
            let ns = time_pass(n, side, lanes, ev, out);
            if run > 0 {
                times.push(ns);
            }
        }
    }
    let modes = evs
        .into_iter()
        .map(|(mode, compile_ms, _, got, ns_runs)| ModeResult {
            mode,
            compile_ms,
            ns_per_sample: median(&ns_runs),
            err: errors(&got, &reference, &layout),
            ns_runs,
        })
        .collect();
    Ok(GraphResult {
        name: name.to_string(),
        outputs: layout.iter().map(|(n, _)| n.clone()).collect(),
        ir_nodes: g.nodes.len(),
        lanes,
        points: n,
        build_ms,
        modes,
    })
}

/// Per mode over `results`: the median over graphs of the max absolute error and of the ns
/// per sample, and the number of graphs.
pub fn summary(results: &[GraphResult]) -> Vec<(Mode, f64, f64, usize)> {
    Mode::ALL
        .into_iter()
        .filter_map(|m| {
            let rs: Vec<&ModeResult> = results.iter().filter_map(|g| g.mode(m)).collect();
            if rs.is_empty() {
                return None;
            }
            let errs: Vec<f64> = rs.iter().map(|r| r.err.max_abs).collect();
            let ns: Vec<f64> = rs.iter().map(|r| r.ns_per_sample).collect();
            Some((m, median(&errs), median(&ns), rs.len()))
        })
        .collect()
}

/// The report as a text table: a row per graph and mode, then the per-mode summary.
pub fn table(results: &[GraphResult]) -> String {
    let mut rows = vec![vec![
        "graph".to_string(),
        "mode".into(),
        "compile ms".into(),
        "ns/sample".into(),
        "vs jit".into(),
        "max abs".into(),
        "rms".into(),
        "max ulp".into(),
        "non-finite".into(),
    ]];
    for g in results {
        let jit = g.mode(Mode::Jit).map(|m| m.ns_per_sample);
        for m in &g.modes {
            rows.push(vec![
                g.name.clone(),
                m.mode.name().into(),
                format!("{:.2}", m.compile_ms),
                format!("{:.1}", m.ns_per_sample),
                jit.map(|j| format!("{:.2}x", m.ns_per_sample / j))
                    .unwrap_or_default(),
                format!("{:.2e}", m.err.max_abs),
                format!("{:.2e}", m.err.rms),
                m.err.max_ulp.to_string(),
                m.err.nonfinite.to_string(),
            ]);
        }
    }
    let mut s = render(&rows);
    s.push('\n');
    let mut sum = vec![vec![
        "mode".to_string(),
        "graphs".into(),
        "median max abs".into(),
        "median ns/sample".into(),
    ]];
    for (m, e, ns, count) in summary(results) {
        sum.push(vec![
            m.name().into(),
            count.to_string(),
            format!("{e:.2e}"),
            format!("{ns:.1}"),
        ]);
    }
    s.push_str(&render(&sum));
    s
}

fn render(rows: &[Vec<String>]) -> String {
    let cols = rows.iter().map(Vec::len).max().unwrap_or(0);
    let width: Vec<usize> = (0..cols)
        .map(|c| {
            rows.iter()
                .filter_map(|r| r.get(c))
                .map(String::len)
                .max()
                .unwrap_or(0)
        })
        .collect();
    let mut s = String::new();
    for r in rows {
        let line: Vec<String> = r
            .iter()
            .enumerate()
            .map(|(c, x)| format!("{x:<w$}", w = width[c]))
            .collect();
        s.push_str(line.join("  ").trim_end());
        s.push('\n');
    }
    s
}

/// The report as JSON: `{"points", "runs", "graphs": [{"name", "outputs", "ir_nodes",
/// "lanes", "build_ms", "modes": [{"mode", "compile_ms", "ns_per_sample", "ns_runs",
/// "max_abs", "rms", "max_ulp", "nonfinite", "ref_nonfinite", "compared", "worst"}]}],
/// "summary": [{"mode", "graphs", "median_max_abs", "median_ns_per_sample"}]}` (a
/// non-finite number as `null`).
pub fn json(results: &[GraphResult], runs: usize) -> String {
    use serde_json::{json, Value};
    let points = results.first().map(|g| g.points).unwrap_or(0);
    let graphs: Vec<Value> = results
        .iter()
        .map(|g| {
            let modes: Vec<Value> = g
                .modes
                .iter()
                .map(|m| {
                    json!({
                        "mode": m.mode.name(),
                        "compile_ms": m.compile_ms,
                        "ns_per_sample": m.ns_per_sample,
                        "ns_runs": m.ns_runs,
                        "max_abs": m.err.max_abs,
                        "rms": m.err.rms,
                        "max_ulp": m.err.max_ulp,
                        "nonfinite": m.err.nonfinite,
                        "ref_nonfinite": m.err.ref_nonfinite,
                        "compared": m.err.compared,
                        "worst": m.err.worst.as_ref().map(|(p, o, l)| {
                            json!({"point": p, "output": o, "lane": l})
                        }),
                    })
                })
                .collect();
            json!({
                "name": g.name,
                "outputs": g.outputs,
                "ir_nodes": g.ir_nodes,
                "lanes": g.lanes,
                "build_ms": g.build_ms,
                "modes": modes,
            })
        })
        .collect();
    let summary: Vec<Value> = summary(results)
        .into_iter()
        .map(|(m, e, ns, count)| {
            json!({
                "mode": m.name(),
                "graphs": count,
                "median_max_abs": e,
                "median_ns_per_sample": ns,
            })
        })
        .collect();
    crate::report::to_text(&json!({
        "points": points,
        "runs": runs,
        "graphs": graphs,
        "summary": summary,
    }))
}
