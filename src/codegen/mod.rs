//! Native code for IR graphs (Cranelift, in `jit.rs`, the only module that imports it).
//!
//! Every op compiles as its registry entry declares (`crate::registry`): the `sem`
//! family's function as native CLIF, or a call of the runtime's node entry; there is no
//! other lowering, and an op without one is a [`CodegenError`] naming the node. Each graph
//! gets a scalar function and a batch function for four points per call. Results are bit-identical to the f32 interpreter (tests/mxjit/jit*.rs).

mod jit;

use std::mem::offset_of;
use std::sync::Arc;

use mxjit_runtime::ShadingContext;

use crate::ir::Graph;
use crate::types::{Type, Value};

/// Cranelift's optimisation level for generated code.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum OptLevel {
    /// No optimisation (fastest compile).
    None,
    /// Optimise for speed (the default). Transcendental functions call the runtime's
    /// precise ones (the interpreter's).
    #[default]
    Speed,
    /// [`OptLevel::Speed`], with sin, cos, tan, exp, ln, pow, atan2, asin and acos nodes
    /// lowered to inline polynomial approximations that use fused multiply-adds
    /// (`mxjit_runtime::approx`, which documents their measured errors). Results are the
    /// same on every CPU, but not the interpreter's.
    Fast,
}

/// Which CPU features generated code may use.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Isa {
    /// Every feature of the host CPU Cranelift detects (on x86-64: SSE4.1, AVX, AVX2, FMA,
    /// ...), the default.
    #[default]
    Host,
    /// The target's baseline: on x86-64 SSE2 only (no SSE4.1, AVX or FMA: rounding and fused
    /// multiply-adds become calls to libm's `floorf`, `nearbyintf`, `fmaf`, ...). Results are
    /// the same bits as with [`Isa::Host`].
    Baseline,
}

thread_local! {
    static ISA: std::cell::Cell<Isa> = const { std::cell::Cell::new(Isa::Host) };
}

/// Runs `f` with every compile on the calling thread targeting `isa` (then restores the
/// previous choice).
pub fn with_isa<T>(isa: Isa, f: impl FnOnce() -> T) -> T {
    let old = ISA.with(|c| c.replace(isa));
    struct Restore(Isa);
    impl Drop for Restore {
        fn drop(&mut self) {
            ISA.with(|c| c.set(self.0));
        }
    }
    let _restore = Restore(old);
    f()
}

/// The ISA compiles on the calling thread target ([`with_isa`]).
pub fn current_isa() -> Isa {
    ISA.with(|c| c.get())
}

/// Why a graph could not be compiled.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{message}")]
pub struct CodegenError {
    /// What is not supported or went wrong.
    pub message: String,
}

/// Byte offsets of the `ShadingContext` fields generated code reads.
#[derive(Clone, Debug)]
pub(crate) struct ContextLayout {
    position_object: usize,
    position_world: usize,
    normal_object: usize,
    normal_world: usize,
    tangent_object: usize,
    tangent_world: usize,
    bitangent_object: usize,
    bitangent_world: usize,
    texcoord: usize,
    geomcolor: usize,
    frame: usize,
    time: usize,
    footprint: usize,
    position_derivs: usize,
    object_to_world: usize,
    world_to_object: usize,
}

impl ContextLayout {
    fn of_shading_context() -> ContextLayout {
        ContextLayout {
            position_object: offset_of!(ShadingContext, position_object),
            position_world: offset_of!(ShadingContext, position_world),
            normal_object: offset_of!(ShadingContext, normal_object),
            normal_world: offset_of!(ShadingContext, normal_world),
            tangent_object: offset_of!(ShadingContext, tangent_object),
            tangent_world: offset_of!(ShadingContext, tangent_world),
            bitangent_object: offset_of!(ShadingContext, bitangent_object),
            bitangent_world: offset_of!(ShadingContext, bitangent_world),
            texcoord: offset_of!(ShadingContext, texcoord),
            geomcolor: offset_of!(ShadingContext, geomcolor),
            frame: offset_of!(ShadingContext, frame),
            time: offset_of!(ShadingContext, time),
            footprint: offset_of!(ShadingContext, footprint),
            position_derivs: offset_of!(ShadingContext, position_derivs),
            object_to_world: offset_of!(ShadingContext, object_to_world),
            world_to_object: offset_of!(ShadingContext, world_to_object),
        }
    }
}

/// Where one output's lanes go in the result buffer.
#[derive(Clone, Debug, PartialEq)]
pub struct OutputSlot {
    /// The output's name (element path).
    pub name: String,
    /// Its type.
    pub ty: Type,
    /// First lane in the buffer.
    pub offset: usize,
    /// Lanes it writes: a float-based type its lanes; an integer one lane holding its i32
    /// bits (`f32::to_bits`); a boolean one lane, 1.0 or 0.0; a shader or material six
    /// lanes, its emitted color then its transparency; other types none.
    pub lanes: usize,
}

type Entry = unsafe extern "C" fn(*const ShadingContext, *const u32, *mut f32, *const jit::Site);
/// The batch function: four context pointers, the parameters, four result pointers.
type Entry4 = unsafe extern "C" fn(
    *const *const ShadingContext,
    *const u32,
    *const *mut f32,
    *const jit::Site,
);

/// A compiled graph: native code that evaluates every output at a shading point. The code
/// is freed when the last clone drops.
#[derive(Clone)]
pub struct CompiledMaterial {
    code: Arc<jit::Code>,
    slots: Vec<OutputSlot>,
    lanes: usize,
    /// Run-time parameter words (f32 bits, i32 bits, booleans 0/1), in `Graph::params`
    /// order.
    params: Vec<u32>,
    /// First word of each parameter.
    param_offsets: Vec<usize>,
    param_types: Vec<Type>,
}

// SAFETY: the machine code is immutable after finalization and reads only its arguments;
// the module is freed once, when the last `Arc` drops.
unsafe impl Send for jit::Code {}
// SAFETY: as above; calling the entry from several threads at once is sound.
unsafe impl Sync for jit::Code {}

impl CompiledMaterial {
    /// Compiles every output of `graph`.
    pub fn compile(graph: &Graph, opt: OptLevel) -> Result<CompiledMaterial, CodegenError> {
        let store = crate::texture::TextureStore::new(Default::default());
        let textures = crate::texture::bind(graph, &store).map_err(|e| CodegenError {
            message: e.to_string(),
        })?;
        Self::compile_bound(graph, opt, &textures)
    }

    /// Compiles `graph` with its texture nodes bound to files of a shared store
    /// ([`crate::texture::bind`]).
    pub fn compile_bound(
        graph: &Graph,
        opt: OptLevel,
        textures: &crate::texture::Bindings,
    ) -> Result<CompiledMaterial, CodegenError> {
        let l = Layout::of(graph);
        let code = jit::compile(
            graph,
            &l.slots,
            &l.param_offsets,
            &ContextLayout::of_shading_context(),
            opt,
            textures,
        )?;
        Ok(CompiledMaterial {
            code: Arc::new(code),
            slots: l.slots,
            lanes: l.lanes,
            params: l.params,
            param_offsets: l.param_offsets,
            param_types: graph.params.iter().map(|p| p.ty.clone()).collect(),
        })
    }

    /// Sets run-time parameter `index` (see [`crate::ir::Param`]) to `value`: the next
    /// evaluation uses it, with no recompile. String parameters are fixed at compile time.
    pub fn set_param(&mut self, index: usize, value: &Value) -> Result<(), CodegenError> {
        let ty = self.param_types.get(index).ok_or_else(|| CodegenError {
            message: format!("no parameter {index}"),
        })?;
        if value.ty() != *ty || matches!(value, Value::Str(..)) {
            return Err(CodegenError {
                message: format!(
                    "parameter {index} is {ty}; {} cannot be set at run time",
                    value.ty()
                ),
            });
        }
        let words = param_words(value);
        let want = jit::Kind::of_result(ty).words();
        if words.len() != want {
            return Err(CodegenError {
                message: format!(
                    "parameter {index} is {ty} ({want} lanes); the value has {}",
                    words.len()
                ),
            });
        }
        let off = self.param_offsets[index];
        self.params[off..off + want].copy_from_slice(&words);
        Ok(())
    }

    /// Evaluates at `ctx` and returns each output as a typed value (allocates; see
    /// [`CompiledMaterial::eval_into`] for the allocation-free form). A shader or material
    /// output is a `vector4` of its color and the first lane of its transparency, as the
    /// interpreter's `to_value` gives it; types with no lanes give `None`.
    pub fn eval(&self, ctx: &ShadingContext) -> Vec<Option<Value>> {
        let mut buf = vec![0f32; self.lanes];
        self.eval_into(ctx, &mut buf);
        self.slots
            .iter()
            .map(|s| {
                let l = &buf[s.offset..s.offset + s.lanes];
                Some(match &s.ty {
                    Type::Integer => Value::Integer(l[0].to_bits() as i32),
                    Type::Boolean => Value::Boolean(l[0] != 0.0),
                    t if t.is_shader() => Value::Floats(Type::Vector4, l[..4].to_vec()),
                    t if t.lanes().is_some() => Value::Floats(t.clone(), l.to_vec()),
                    _ => return None,
                })
            })
            .collect()
    }

    /// Evaluates at every point of `ctxs`; the results of point `i` go to
    /// `out[i * lanes()..(i + 1) * lanes()]`. Does not allocate. Four points per call of
    /// the batch function (f32x4 vectors; on an ISA without vector rounding or FMA,
    /// Cranelift calls libm for those per lane); every point gets
    /// [`CompiledMaterial::eval_into`]'s bits.
    ///
    /// # Panics
    /// If `out` is shorter than `ctxs.len() * lanes()`.
    pub fn eval_batch(&self, ctxs: &[ShadingContext], out: &mut [f32]) {
        assert!(
            out.len() >= ctxs.len() * self.lanes,
            "result buffer too short"
        );
        let entry4 = self.code.entry4;
        // Four points per call; a last partial group repeats its last point (its lanes
        // compute and store that point's values again, at the same place).
        let base = out.as_mut_ptr();
        for (g, group) in ctxs.chunks(4).enumerate() {
            let last = group.len() - 1;
            let ctx: [*const ShadingContext; 4] =
                core::array::from_fn(|k| &group[k.min(last)] as *const _);
            // SAFETY: point g*4 + k < ctxs.len() has `lanes` floats at that offset of `out`
            // (checked above).
            let outs: [*mut f32; 4] =
                core::array::from_fn(|k| unsafe { base.add((g * 4 + k.min(last)) * self.lanes) });
            // SAFETY: `entry4` has the `Entry4` signature (built in jit.rs); it reads the four
            // contexts' fixed-layout fields and `params`, and writes `lanes` floats at each
            // result pointer.
            unsafe {
                let f: Entry4 = std::mem::transmute::<*const u8, Entry4>(entry4);
                f(
                    ctx.as_ptr(),
                    self.params.as_ptr(),
                    outs.as_ptr(),
                    self.code.sites.table.as_ptr(),
                );
            }
        }
    }

    /// Evaluates at every point of `points`, a structure of arrays, into `out` as one too:
    /// lane `l` of point `i` goes to `out[l * points.len() + i]`. Point `i` is
    /// `points.point(i)`, and gets its bits from [`CompiledMaterial::eval_batch`]: four
    /// points' contexts are filled, in four reused contexts, with only the words the
    /// material reads ([`CompiledMaterial::context_reads`]). Allocates once per call: the
    /// four contexts (clones of `points.base`), the list of arrays read, a group's results.
    ///
    /// # Panics
    /// If `out` is shorter than `points.len() * lanes()`.
    pub fn eval_soa(&self, points: &mxjit_runtime::SoaPoints, out: &mut [f32]) {
        let n = points.len();
        assert!(out.len() >= n * self.lanes, "result buffer too short");
        let all = mxjit_runtime::ContextReads::ALL;
        let points = points.only(&self.code.reads);
        let mut ctxs: [ShadingContext; 4] = core::array::from_fn(|_| points.base.clone());
        let mut words = vec![0f32; 4 * self.lanes];
        for start in (0..n).step_by(4) {
            let m = (n - start).min(4);
            for (k, c) in ctxs[..m].iter_mut().enumerate() {
                points.write_point(start + k, &all, c);
            }
            self.eval_batch(&ctxs[..m], &mut words[..m * self.lanes]);
            for (k, w) in words[..m * self.lanes]
                .chunks_exact(self.lanes.max(1))
                .enumerate()
            {
                for (l, x) in w.iter().enumerate() {
                    out[l * n + start + k] = *x;
                }
            }
        }
    }

    /// The parts of a [`ShadingContext`] the material reads (recorded as its code was
    /// generated): a host that fills contexts for this material need only set these, and a
    /// field outside them never changes a result.
    pub fn context_reads(&self) -> mxjit_runtime::ContextReads {
        self.code.reads
    }

    /// Whether the material has the batch function (four points per call) that
    /// [`CompiledMaterial::eval_batch`] uses: every compiled material has, on every ISA.
    pub fn has_batch_function(&self) -> bool {
        !self.code.entry4.is_null()
    }

    /// How each op node of the graph was lowered, in node order: its `sem` family
    /// (native CLIF) or the runtime entry it calls (the full symbol).
    pub fn lowerings(&self) -> &[(crate::ops::Op, crate::registry::Lowering)] {
        &self.code.lowered
    }

    /// The outputs and where their lanes go.
    pub fn outputs(&self) -> &[OutputSlot] {
        &self.slots
    }

    /// Lanes of the result buffer.
    pub fn lanes(&self) -> usize {
        self.lanes
    }

    /// Evaluates at `ctx` into `out` (at least [`CompiledMaterial::lanes`] long); does not
    /// allocate.
    ///
    /// # Panics
    /// If `out` is shorter than [`CompiledMaterial::lanes`].
    pub fn eval_into(&self, ctx: &ShadingContext, out: &mut [f32]) {
        assert!(out.len() >= self.lanes, "result buffer too short");
        // SAFETY: `entry` has the `Entry` signature (built in jit.rs); it reads the context's
        // fixed-layout fields, `params.len()` floats and writes `lanes` floats to `out`.
        unsafe {
            let f: Entry = std::mem::transmute::<*const u8, Entry>(self.code.entry);
            f(
                ctx,
                self.params.as_ptr(),
                out.as_mut_ptr(),
                self.code.sites.table.as_ptr(),
            );
        }
    }
}

/// Where a graph's outputs and parameters live in the result and parameter buffers.
struct Layout {
    slots: Vec<OutputSlot>,
    lanes: usize,
    params: Vec<u32>,
    param_offsets: Vec<usize>,
}

impl Layout {
    fn of(graph: &Graph) -> Layout {
        let mut slots = vec![];
        let mut offset = 0;
        for o in &graph.outputs {
            let lanes = jit::Kind::of_result(&o.ty).words();
            slots.push(OutputSlot {
                name: o.name.clone(),
                ty: o.ty.clone(),
                offset,
                lanes,
            });
            offset += lanes;
        }
        let (mut params, mut param_offsets) = (vec![], vec![]);
        for p in &graph.params {
            param_offsets.push(params.len());
            params.extend(param_words(&p.default));
        }
        Layout {
            slots,
            lanes: offset,
            params,
            param_offsets,
        }
    }
}

/// The CLIF that [`CompiledMaterial::compile`] hands to Cranelift for `graph` (before
/// Cranelift's optimisation), with a `; %N name (op)` comment before each IR node's
/// instructions.
pub fn clif_text(graph: &Graph) -> Result<String, CodegenError> {
    clif_of(graph, false)
}

/// [`clif_text`] of the batch function (four points per call, f32x4 vectors; see
/// `CompiledMaterial::eval_batch`).
pub fn clif_text_batch(graph: &Graph) -> Result<String, CodegenError> {
    clif_of(graph, true)
}

fn clif_of(graph: &Graph, batch: bool) -> Result<String, CodegenError> {
    let l = Layout::of(graph);
    let cl = ContextLayout::of_shading_context();
    jit::clif_text(graph, &l.slots, &l.param_offsets, &cl, batch)
}

/// A parameter value as words (f32 bits, i32 bits, booleans 0/1; strings none).
fn param_words(v: &Value) -> Vec<u32> {
    match v {
        Value::Floats(_, l) => l.iter().map(|x| x.to_bits()).collect(),
        Value::Integer(i) => vec![*i as u32],
        Value::Boolean(b) => vec![*b as u32],
        _ => vec![],
    }
}
