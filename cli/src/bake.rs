//! CPU texture baking with the reference oracle's convention (../shared/oracle/README.md).
//!
//! An output bakes to a W x H image: pixel (col, row) is shaded at
//! [`ShadingContext::bake_pixel_quad`]`(col, row, W, H)` (row 0 at the top, a footprint of
//! one pixel, derivatives across 2 x 2 pixel quads as a GPU and the reference's bakes have
//! them), or with [`BakeOptions::quad`] off at [`ShadingContext::bake_pixel`] (differences
//! to the next pixel right and down). The output's value is mapped to channels as the
//! oracle maps it:
//!
//! | type | channels |
//! |---|---|
//! | float, boolean, integer | RGBA `(x, x, x, 1)` |
//! | vector2 | `(x, y, 0, 1)` |
//! | vector3, color3 | `(x, y, z, 1)` |
//! | vector4, color4 | `(x, y, z, w)` |
//! | surfaceshader, material | `(r, g, b, 1)`: the shader's unlit color |
//! | matrix33, matrix44 | 9 or 16 channels `m00` .. `m33` (row-major) |
//!
//! In memory ([`Baked::pixels`]) a pixel holds only the type's own values ([`channels`]:
//! 1 for float, boolean and integer, 2, 3 or 4 for vectors and colors, 3 for shaders); the
//! image writers expand them to RGBA as above ([`rgba`]). A float output at 1024 x 1024
//! takes 4 MB instead of 16.
//!
//! A shader's unlit color is what mxjit evaluates for it: `surface_unlit`'s emitted color;
//! a shader node mxjit does not implement but was given an interface for (for instance the
//! pbr nodes loaded with `--library`) is handed to the host, and bakes as the zero closure,
//! black. mxjit does not light surfaces; the reference's bakes of lit shaders are renders
//! under its default lighting and are not comparable (its compare.py skips shader types).
//! The reference writes an image for matrix outputs with no values in it (0, 0, 0, 1); mxjit
//! writes the matrix.
//!
//! Pixels run in parallel on a rayon pool of [`BakeOptions::threads`] threads, a band of
//! rows at a time with the JIT (a row with the interpreters); the JIT's compiled material
//! is shared by all threads, the interpreters are one per rayon task.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Instant;

use mxjit_runtime::ShadingContext;
use rayon::prelude::*;

use mxjit::codegen::{CompiledMaterial, OptLevel};
use mxjit::document::Document;
use mxjit::interp::{Interp, V};
use mxjit::ir::{BuildOptions, Graph};
use mxjit::library::Library;
use mxjit::texture::TextureStore;
use mxjit::types::Type;

/// Which evaluator bakes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Engine {
    /// The Cranelift JIT (`OptLevel::Speed`).
    Jit,
    /// The JIT without optimisation (`OptLevel::None`).
    JitNone,
    /// The JIT with inline approximations of transcendental functions (`OptLevel::Fast`).
    JitFast,
    /// The f32 interpreter.
    Interp,
    /// The f64 interpreter.
    Interp64,
}

impl Engine {
    /// Parses `jit`, `jit-none`, `jit-fast`, `interp` or `interp64`.
    pub fn parse(s: &str) -> Option<Engine> {
        Some(match s {
            "jit" => Engine::Jit,
            "jit-none" => Engine::JitNone,
            "jit-fast" => Engine::JitFast,
            "interp" => Engine::Interp,
            "interp64" => Engine::Interp64,
            _ => return None,
        })
    }
}

/// How to bake.
#[derive(Clone, Debug)]
pub struct BakeOptions {
    /// Image width in pixels.
    pub width: usize,
    /// Image height in pixels.
    pub height: usize,
    /// The evaluator.
    pub engine: Engine,
    /// Threads of the pool (0: rayon's default, one per core).
    pub threads: usize,
    /// Quad derivatives ([`ShadingContext::bake_pixel_quad`], the default) instead of
    /// forward ones ([`ShadingContext::bake_pixel`]).
    pub quad: bool,
    /// IR build options.
    pub build: BuildOptions,
    /// The instruction set the JIT compiles for ([`mxjit::codegen::Isa`]; the results are
    /// the same bits with either).
    pub isa: mxjit::codegen::Isa,
}

impl Default for BakeOptions {
    fn default() -> Self {
        BakeOptions {
            width: 512,
            height: 512,
            engine: Engine::Jit,
            threads: 0,
            quad: true,
            build: BuildOptions::default(),
            isa: mxjit::codegen::Isa::Host,
        }
    }
}

/// One baked output.
#[derive(Clone, Debug)]
pub struct Baked {
    /// The output's element path.
    pub name: String,
    /// Its type.
    pub ty: Type,
    /// `ok`, or why it was not baked.
    pub status: String,
    /// Values per pixel ([`channels`] of the type; see the module docs).
    pub channels: usize,
    /// Pixels, rows top to bottom, `channels` values each (empty unless `status` is `ok`).
    pub pixels: Vec<f32>,
    /// Time to build the IR and compile (or bind, for the interpreters), in milliseconds.
    pub compile_ms: f64,
    /// Time to evaluate every pixel, in milliseconds.
    pub eval_ms: f64,
}

impl Baked {
    /// Whether the output was baked.
    pub fn ok(&self) -> bool {
        self.status == "ok"
    }
}

/// Values per pixel of an output type in [`Baked::pixels`] (`None`: not bakeable): the
/// type's own lanes (a boolean or integer as one float, a shader or material as its
/// color).
pub fn channels(ty: &Type) -> Option<usize> {
    match ty {
        Type::Matrix33 => Some(9),
        Type::Matrix44 => Some(16),
        Type::Integer | Type::Boolean | Type::Float => Some(1),
        Type::Vector2 => Some(2),
        Type::Vector3 | Type::Color3 | Type::SurfaceShader | Type::Material => Some(3),
        Type::Vector4 | Type::Color4 => Some(4),
        _ => None,
    }
}

/// The RGBA channels of a pixel's values `p` ([`channels`] of them, 1 to 4), as the module
/// docs map them: `(x, x, x, 1)`, `(x, y, 0, 1)`, `(x, y, z, 1)` or `(x, y, z, w)`.
pub fn rgba(p: &[f32]) -> [f32; 4] {
    match *p {
        [x] => [x, x, x, 1.0],
        [x, y] => [x, y, 0.0, 1.0],
        [x, y, z] => [x, y, z, 1.0],
        [x, y, z, w, ..] => [x, y, z, w],
        [] => [0.0, 0.0, 0.0, 1.0],
    }
}

/// The channels of an output (`out`: [`channels`] values) from its words in a compiled
/// material's layout ([`mxjit::codegen::OutputSlot`]); missing words read 0 (a shader with
/// no value is the zero closure).
pub fn to_channels(ty: &Type, words: &[f32], out: &mut [f32]) {
    to_channels_run(ty, words, words.len(), out);
}

/// [`to_channels`] of a run of pixels: pixel `i`'s words start at `words[i * stride..]`
/// and its channels at `out[i * channels..]`, for as many pixels as `out` holds. The type
/// is matched once per run.
pub fn to_channels_run(ty: &Type, words: &[f32], stride: usize, out: &mut [f32]) {
    /// Word `k` of a pixel's words `a` (0 if missing).
    #[inline(always)]
    fn w(a: &[f32], k: usize) -> f32 {
        a.get(k).copied().unwrap_or(0.0)
    }
    /// Each pixel's `N` channels from its words by `f`.
    #[inline(always)]
    fn each<const N: usize>(
        words: &[f32],
        stride: usize,
        out: &mut [f32],
        f: impl Fn(&[f32]) -> [f32; N],
    ) {
        for (i, px) in out.chunks_exact_mut(N).enumerate() {
            let a = words.get(i * stride..).unwrap_or(&[]);
            // Element by element: `copy_from_slice` of a run-time length is a `memcpy` call.
            for (o, x) in px.iter_mut().zip(f(a)) {
                *o = x;
            }
        }
    }
    match ty {
        Type::Integer => each(words, stride, out, |a| [w(a, 0).to_bits() as i32 as f32]),
        Type::Boolean | Type::Float => each(words, stride, out, |a| [w(a, 0)]),
        Type::Vector2 => each(words, stride, out, |a| [w(a, 0), w(a, 1)]),
        Type::Vector3 | Type::Color3 | Type::SurfaceShader | Type::Material => {
            each(words, stride, out, |a| [w(a, 0), w(a, 1), w(a, 2)])
        }
        Type::Vector4 | Type::Color4 => {
            each(words, stride, out, |a| [w(a, 0), w(a, 1), w(a, 2), w(a, 3)])
        }
        Type::Matrix33 => each(words, stride, out, |a| {
            core::array::from_fn::<_, 9, _>(|k| w(a, k))
        }),
        Type::Matrix44 => each(words, stride, out, |a| {
            core::array::from_fn::<_, 16, _>(|k| w(a, k))
        }),
        // Not bakeable ([`channels`]): one pixel of `out.len()` channels, its words.
        _ => {
            for (k, o) in out.iter_mut().enumerate() {
                *o = w(words, k);
            }
        }
    }
}

/// The pixels of output `slot` of a compiled material at `width` x `height` ([`channels`]
/// values each, rows top to bottom), shaded on the current rayon pool a band of [`BAND`]
/// rows per task through `CompiledMaterial::eval_batch` (four points per call), with quad
/// or forward derivatives (the module docs). A task keeps the contexts of [`BLOCK`]
/// columns: set for a block's first row (`ShadingContext::set_bake_run`), then only their
/// row's fields change (`ShadingContext::set_bake_row`), and of those only the ones the
/// material reads. `progress` is called with the number of rows after each band.
pub fn bake_compiled(
    cm: &CompiledMaterial,
    slot: usize,
    width: usize,
    height: usize,
    quad: bool,
    progress: &(dyn Fn(usize) + Sync),
) -> Vec<f32> {
    let s = &cm.outputs()[slot];
    let nch = channels(&s.ty).unwrap_or(4);
    let reads = cm.context_reads();
    let direct = writes_directly(cm, slot);
    let mut pixels = image_buffer(width * height * nch);
    let row_len = (width * nch).max(1);
    pixels
        .par_chunks_mut(row_len * BAND)
        .enumerate()
        .for_each_init(
            || {
                // A block of contexts made once per task, updated in place per pixel.
                let ctxs: Vec<ShadingContext> = (0..BLOCK.min(width))
                    .map(|c| pixel_context(c, 0, width, height, quad))
                    .collect();
                (ctxs, vec![0.0f32; cm.lanes() * BLOCK.min(width)])
            },
            |(ctxs, buf), (band, lines)| {
                let lanes = cm.lanes();
                let rows = lines.len() / row_len;
                for start in (0..width).step_by(BLOCK) {
                    let end = (start + BLOCK).min(width);
                    let ctxs = &mut ctxs[..end - start];
                    for r in 0..rows {
                        let row = band * BAND + r;
                        // Only the fields the material reads change from pixel to pixel,
                        // and from row to row only those of the row.
                        if r == 0 {
                            ShadingContext::set_bake_run(
                                ctxs, start, row, width, height, quad, &reads,
                            );
                        } else {
                            ShadingContext::set_bake_row(ctxs, row, height, quad, &reads);
                        }
                        let px = &mut lines[r * row_len + start * nch..r * row_len + end * nch];
                        if direct {
                            cm.eval_batch(ctxs, px);
                            continue;
                        }
                        cm.eval_batch(ctxs, &mut buf[..(end - start) * lanes]);
                        let words = buf.get(s.offset..).unwrap_or(&[]);
                        to_channels_run(&s.ty, words, lanes, px);
                    }
                }
                progress(rows);
            },
        );
    pixels
}

/// Whether [`bake_compiled`] writes output `slot`'s results straight into the image: the
/// material has this one output, whose words are its channels (floats, booleans as 0 or 1,
/// vectors and colors).
pub fn writes_directly(cm: &CompiledMaterial, slot: usize) -> bool {
    let Some(s) = cm.outputs().get(slot) else {
        return false;
    };
    channels(&s.ty) == Some(cm.lanes())
        && s.offset == 0
        && !matches!(
            s.ty,
            Type::Integer | Type::SurfaceShader | Type::Material | Type::Matrix33 | Type::Matrix44
        )
}

/// A zeroed buffer for an image of `len` floats. On Linux its 2 MiB-aligned interior is
/// advised to be backed by transparent huge pages (it is where the kernel's setting is
/// `madvise` or `always`), and a buffer of 2 MiB or more is then populated in one call
/// (`MADV_POPULATE_WRITE`) instead of a page fault per page on its first write. Written
/// for the first time, a fresh 16 MB image (four values a pixel at 1024 x 1024) otherwise
/// took 4096 page faults, measured at about 8 ns per pixel of a bake on one thread (56.7
/// against 48.2 ns per pixel for benches/graphs/arithmetic.mtlx, when images held RGBA);
/// with the faults taken one by one, a one-thread bake of a float noise2d graph at 1024 x
/// 1024 took 12.4 ms or, one run in two, 18 to 24 ms, and 11.3 to 12.1 ms populated.
pub fn image_buffer(len: usize) -> Vec<f32> {
    let v = vec![0.0f32; len];
    #[cfg(target_os = "linux")]
    {
        const HUGE: usize = 2 << 20;
        let start = v.as_ptr() as usize;
        let (a, b) = (
            start.next_multiple_of(HUGE),
            (start + 4 * len) / HUGE * HUGE,
        );
        if b > a {
            // SAFETY: [a, b) lies inside `v`'s allocation, which is this process's;
            // MADV_HUGEPAGE is advice on how it is backed and changes no contents. Its
            // result is ignored: without huge pages the buffer works the same.
            unsafe { libc::madvise(a as *mut libc::c_void, b - a, libc::MADV_HUGEPAGE) };
        }
        // Every page is then backed at once (Linux 5.14 and later; older kernels refuse
        // the advice and the pages fault in on first write, as before).
        let (p0, end) = (start / 4096 * 4096, start + 4 * len);
        if 4 * len >= HUGE {
            // SAFETY: [p0, end) covers `v`'s elements and at most the rest of the first
            // page, all mapped by this process's allocator; MADV_POPULATE_WRITE faults the
            // pages in as a write of their current contents would, and changes no contents.
            unsafe { libc::madvise(p0 as *mut libc::c_void, end - p0, libc::MADV_POPULATE_WRITE) };
        }
    }
    v
}

/// Rows per task of [`bake_compiled`].
const BAND: usize = 8;

/// Pixels per `eval_batch` call of [`bake_compiled`]: the columns whose contexts a task
/// keeps (100 KB of contexts).
const BLOCK: usize = 256;

/// The shading context of pixel (col, row) of a bake.
fn pixel_context(col: usize, row: usize, w: usize, h: usize, quad: bool) -> ShadingContext {
    if quad {
        ShadingContext::bake_pixel_quad(col, row, w, h)
    } else {
        ShadingContext::bake_pixel(col, row, w, h)
    }
}

/// What [`bake`] gives.
#[derive(Debug)]
pub struct Bakes {
    /// One bake per requested path, in order.
    pub outputs: Vec<Baked>,
    /// The document's warnings and notes (each once).
    pub warnings: Vec<mxjit::diag::Diagnostic>,
}

/// Bakes each path of `doc`, reading textures through `store`. The paths are built in one
/// build ([`mxjit::ir::build_each`]: what they share is built once), then each is compiled
/// and baked; a path that fails to build or compile is a failed [`Baked`] and the others
/// go on. `progress` is called with the number of rows just finished (from any thread), for
/// a progress bar.
pub fn bake(
    doc: &Arc<Document>,
    lib: &Library,
    paths: &[String],
    opts: &BakeOptions,
    store: &Arc<TextureStore>,
    progress: &(dyn Fn(usize) + Sync),
) -> Bakes {
    let t0 = Instant::now();
    let built = mxjit::ir::build_each(lib, doc, paths, &opts.build);
    // The shared build's time, charged in equal parts to the outputs' compile times.
    let build_ms = t0.elapsed().as_secs_f64() * 1e3 / paths.len().max(1) as f64;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(opts.threads)
        .build();
    let outputs = paths
        .iter()
        .zip(built.graphs)
        .map(|(p, g)| match (&pool, g) {
            (Ok(pool), Ok(g)) => {
                let mut b = pool.install(|| bake_graph(p, &g, opts, store, progress));
                b.compile_ms += build_ms;
                b
            }
            (_, Err(e)) => failed(p, Type::Float, format!("error: {e}")),
            (Err(e), _) => failed(p, Type::Float, format!("error: no thread pool: {e}")),
        })
        .collect();
    Bakes {
        outputs,
        warnings: built.warnings,
    }
}

fn failed(path: &str, ty: Type, status: String) -> Baked {
    Baked {
        name: path.to_string(),
        ty,
        status,
        channels: 0,
        pixels: vec![],
        compile_ms: 0.0,
        eval_ms: 0.0,
    }
}

/// Bakes the graph `g` of `path` (its one output).
fn bake_graph(
    path: &str,
    g: &Graph,
    opts: &BakeOptions,
    store: &Arc<TextureStore>,
    progress: &(dyn Fn(usize) + Sync),
) -> Baked {
    let t0 = Instant::now();
    let ty = g.outputs[0].ty.clone();
    let Some(nch) = channels(&ty) else {
        return failed(path, ty.clone(), format!("not bakeable: {ty} output"));
    };
    let (w, h) = (opts.width, opts.height);
    let mut pixels = vec![0.0f32; w * h * nch];
    let (compile_ms, t1) = match opts.engine {
        Engine::Jit | Engine::JitNone | Engine::JitFast => {
            let opt = match opts.engine {
                Engine::JitNone => OptLevel::None,
                Engine::JitFast => OptLevel::Fast,
                _ => OptLevel::Speed,
            };
            let cm = match mxjit::texture::bind(g, store)
                .map_err(|e| e.to_string())
                .and_then(|b| {
                    mxjit::codegen::with_isa(opts.isa, || {
                        CompiledMaterial::compile_bound(g, opt, &b)
                    })
                    .map_err(|e| e.to_string())
                }) {
                Ok(c) => c,
                Err(e) => return failed(path, ty, format!("error: {e}")),
            };
            let compile_ms = t0.elapsed().as_secs_f64() * 1e3;
            let t1 = Instant::now();
            pixels = bake_compiled(&cm, 0, w, h, opts.quad, progress);
            (compile_ms, t1)
        }
        Engine::Interp | Engine::Interp64 => {
            // One interpreter up front, to report a binding error once.
            if let Err(e) = Interp::<f32>::with_store(g, store) {
                return failed(path, ty, format!("error: {e}"));
            }
            let compile_ms = t0.elapsed().as_secs_f64() * 1e3;
            let t1 = Instant::now();
            let error = Mutex::new(None::<String>);
            let stop = AtomicBool::new(false);
            let f64_mode = opts.engine == Engine::Interp64;
            pixels.par_chunks_mut(w * nch).enumerate().for_each_init(
                || Interpreters::new(g, store, f64_mode),
                |it, (row, line)| {
                    if stop.load(Ordering::Relaxed) {
                        return;
                    }
                    match it {
                        Ok(it) => {
                            for (col, px) in line.chunks_exact_mut(nch).enumerate() {
                                let words = it.eval(&pixel_context(col, row, w, h, opts.quad));
                                to_channels(&ty, &words, px);
                            }
                            progress(1);
                        }
                        Err(e) => {
                            stop.store(true, Ordering::Relaxed);
                            if let Ok(mut slot) = error.lock() {
                                slot.get_or_insert_with(|| e.clone());
                            }
                        }
                    }
                },
            );
            if let Some(e) = error.into_inner().ok().flatten() {
                return failed(path, ty, format!("error: {e}"));
            }
            (compile_ms, t1)
        }
    };
    Baked {
        name: path.to_string(),
        ty,
        status: "ok".into(),
        channels: nch,
        pixels,
        compile_ms,
        eval_ms: t1.elapsed().as_secs_f64() * 1e3,
    }
}

/// An f32 or f64 interpreter of one graph, for one rayon task.
enum Interpreters<'g> {
    F32(Interp<'g, f32>),
    F64(Interp<'g, f64>),
}

impl<'g> Interpreters<'g> {
    fn new(g: &'g Graph, store: &Arc<TextureStore>, f64_mode: bool) -> Result<Self, String> {
        Ok(if f64_mode {
            Interpreters::F64(Interp::with_store(g, store).map_err(|e| e.to_string())?)
        } else {
            Interpreters::F32(Interp::with_store(g, store).map_err(|e| e.to_string())?)
        })
    }

    /// The first output's words in the compiled layout (a shader with no value: none).
    fn eval(&mut self, ctx: &ShadingContext) -> Vec<f32> {
        fn words<R: mxjit_runtime::Real>(v: &[V<'_, R>]) -> Vec<f32> {
            v.first().and_then(V::output_words).unwrap_or_default()
        }
        match self {
            Interpreters::F32(it) => words(&it.eval(ctx)),
            Interpreters::F64(it) => words(&it.eval(ctx)),
        }
    }
}

/// The file name the oracle gives an output's bake: the path with `/` replaced by `__`.
pub fn file_stem(output: &str) -> String {
    output.replace('/', "__")
}

/// The sRGB encoding of a linear value in [0, 1] (IEC 61966-2-1).
pub fn srgb_encode(x: f32) -> f32 {
    if x <= 0.003_130_8 {
        12.92 * x
    } else {
        1.055 * x.powf(1.0 / 2.4) - 0.055
    }
}

/// An output's pixels as 8-bit RGBA for a PNG: colors (color3, color4, shaders and
/// materials) sRGB-encoded, every other type's values as they are; each clamped to [0, 1]
/// (NaN gives 0) and rounded. Alpha is never encoded. `None` for matrices.
pub fn rgba8(b: &Baked) -> Option<Vec<u8>> {
    if !(1..=4).contains(&b.channels) {
        return None;
    }
    let color = matches!(
        b.ty,
        Type::Color3 | Type::Color4 | Type::SurfaceShader | Type::Material
    );
    let q = |x: f32| (x.clamp(0.0, 1.0) * 255.0).round() as u8; // NaN clamps to NaN, casts to 0
    Some(
        b.pixels
            .chunks_exact(b.channels)
            .flat_map(|p| {
                let p = rgba(p);
                let e = |x: f32| {
                    if color {
                        srgb_encode(x.clamp(0.0, 1.0))
                    } else {
                        x
                    }
                };
                [q(e(p[0])), q(e(p[1])), q(e(p[2])), q(p[3])]
            })
            .collect(),
    )
}

/// `{"output": {"type": ..., "status": "ok"}, ...}` as the oracle's index.json writes it
/// (a failed output has `"status": "error"` and the reason in `"error"`).
pub fn index_json(baked: &[Baked]) -> String {
    let mut index = serde_json::Map::new();
    for b in baked {
        let mut entry = serde_json::json!({
            "type": b.ty.name(),
            "status": if b.ok() { "ok" } else { "error" },
        });
        if !b.ok() {
            entry["error"] = b.status.clone().into();
        }
        index.insert(b.name.clone(), entry);
    }
    crate::report::to_text(&serde_json::Value::Object(index))
}
