//! Native code for IR graphs (Cranelift, in `jit.rs`, the only module that imports it).
//!
//! Work in progress (issue 4): the lowering covers constants, run-time parameters,
//! shading-context reads and a first set of lane-wise ops; any other op is a clear
//! [`CodegenError`], never wrong code. Results are bit-identical to the f32 interpreter for
//! every op it compiles (tests/jit.rs).

mod jit;

use std::mem::offset_of;
use std::sync::Arc;

use mxjit_runtime::ShadingContext;

use crate::ir::Graph;
use crate::types::Type;

/// Cranelift's optimisation level for generated code.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum OptLevel {
    /// No optimisation (fastest compile).
    None,
    /// Optimise for speed (the default).
    #[default]
    Speed,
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
    /// Lanes it writes (integers and booleans write one f32).
    pub lanes: usize,
}

type Entry = unsafe extern "C" fn(*const ShadingContext, *const f32, *mut f32);

/// A compiled graph: native code that evaluates every output at a shading point. The code
/// is freed when the last clone drops.
#[derive(Clone)]
pub struct CompiledMaterial {
    code: Arc<jit::Code>,
    slots: Vec<OutputSlot>,
    lanes: usize,
    params: Vec<f32>,
}

// SAFETY: the machine code is immutable after finalization and reads only its arguments;
// the module is freed once, when the last `Arc` drops.
unsafe impl Send for jit::Code {}
// SAFETY: as above; calling the entry from several threads at once is sound.
unsafe impl Sync for jit::Code {}

impl CompiledMaterial {
    /// Compiles every output of `graph`.
    pub fn compile(graph: &Graph, opt: OptLevel) -> Result<CompiledMaterial, CodegenError> {
        let mut slots = vec![];
        let mut offset = 0;
        for o in &graph.outputs {
            let lanes = match &o.ty {
                Type::Integer | Type::Boolean => 1,
                t => t.lanes().ok_or_else(|| CodegenError {
                    message: format!("output {} of type {t} is not compiled yet", o.name),
                })?,
            };
            slots.push(OutputSlot {
                name: o.name.clone(),
                ty: o.ty.clone(),
                offset,
                lanes,
            });
            offset += lanes;
        }
        let params = graph
            .params
            .iter()
            .flat_map(|p| p.default.floats().map(|l| l.to_vec()).unwrap_or_default())
            .collect();
        let code = jit::compile(graph, &slots, &ContextLayout::of_shading_context(), opt)?;
        Ok(CompiledMaterial {
            code: Arc::new(code),
            slots,
            lanes: offset,
            params,
        })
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
    pub fn eval_into(&self, ctx: &ShadingContext, out: &mut [f32]) {
        assert!(out.len() >= self.lanes, "result buffer too short");
        // SAFETY: `entry` has the `Entry` signature (built in jit.rs); it reads the context's
        // fixed-layout fields, `params.len()` floats and writes `lanes` floats to `out`.
        unsafe {
            let f: Entry = std::mem::transmute(self.code.entry);
            f(ctx, self.params.as_ptr(), out.as_mut_ptr());
        }
    }
}
