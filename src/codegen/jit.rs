//! Cranelift: the only module that imports it. IR to CLIF, one function per compiled graph,
//! values scalarized per lane (`Lanes`), runtime calls through the runtime's symbol table.

use cranelift_codegen::ir::condcodes::{FloatCC, IntCC};
use cranelift_codegen::ir::{
    types, AbiParam, InstBuilder, MemFlagsData, StackSlot, StackSlotData, StackSlotKind, Value,
};
use cranelift_codegen::settings::{self, Configurable};
use cranelift_frontend::{FunctionBuilder, FunctionBuilderContext};
use cranelift_jit::{JITBuilder, JITModule};
use cranelift_module::{Linkage, Module};

use super::{CodegenError, ContextLayout, OptLevel, OutputSlot};
use crate::ir::{Expr, Geom, Graph, Handle, Space};
use crate::ops::Op;
use crate::texture::Bindings;
use crate::types::{Type, Value as MxValue};
use mxjit_runtime::ContextReads;

/// How one value is laid out in words (parameters, results): a float-based value is its
/// lanes as f32 bits; an integer its i32 bits; a boolean 0 or 1; a shader its color then
/// transparency (six f32 words); strings and no value take no words (strings are
/// compile-time data).
#[derive(Clone, Debug, PartialEq)]
pub(super) enum Kind {
    /// `n` f32 lanes.
    F(u8),
    /// An i32.
    I,
    /// A boolean (0 or 1).
    B,
    /// A compile-time string.
    S(String),
    /// A surface shader (color, transparency).
    Shader,
    /// No value.
    Null,
}

impl Kind {
    /// Words the value takes.
    pub(super) fn words(&self) -> usize {
        match self {
            Kind::F(n) => *n as usize,
            Kind::I | Kind::B => 1,
            Kind::Shader => 6,
            Kind::S(_) | Kind::Null => 0,
        }
    }

    /// The layout of a value of type `ty`.
    pub(super) fn of_result(ty: &Type) -> Kind {
        match ty {
            Type::Integer => Kind::I,
            Type::Boolean => Kind::B,
            t if t.is_shader() => Kind::Shader,
            t => match t.lanes() {
                Some(n) => Kind::F(n as u8),
                None => Kind::Null,
            },
        }
    }
}

/// One entry of the table of host data the generated code reads through its fourth
/// argument (`sites`): a texture node's bound files or a geometric property's name. The
/// code loads `ptr` and `len` at the entry's offset, so it never holds a host address
/// (code generation stays deterministic).
#[repr(C)]
#[derive(Debug)]
pub(super) struct Site {
    ptr: *const u8,
    len: usize,
}

/// What a [`Site`] points into, owned with the code.
#[derive(Debug)]
pub(super) enum SiteData {
    /// A geometric property's name.
    Name(Box<str>),
    /// A texture node's bound files.
    Texture(std::sync::Arc<crate::texture::NodeTextures>),
}

/// The sites of one function and the data they point into.
#[derive(Debug, Default)]
pub(super) struct Sites {
    pub(super) table: Vec<Site>,
    data: Vec<SiteData>,
}

// SAFETY: a site points into immutable data owned by the same `Sites` (a boxed string or an
// `Arc`'s allocation), which moves with it and is never written.
unsafe impl Send for Sites {}
// SAFETY: as above; the pointees are `Sync` (`str`, `NodeTextures`).
unsafe impl Sync for Sites {}

impl Sites {
    /// Adds a site; its index.
    fn push(&mut self, d: SiteData) -> usize {
        let site = match &d {
            SiteData::Name(s) => Site {
                ptr: s.as_ptr(),
                len: s.len(),
            },
            SiteData::Texture(t) => Site {
                ptr: std::sync::Arc::as_ptr(t) as *const u8,
                len: 0,
            },
        };
        self.table.push(site);
        self.data.push(d);
        self.table.len() - 1
    }
}

/// How an IR value lives in CLIF: one SSA value per lane (f32 lanes, an i32, a boolean as
/// i8 0/1, a shader's color and transparency as six f32), or a compile-time string.
#[derive(Clone, Debug)]
enum Lanes {
    F(Vec<Value>),
    I(Value),
    B(Value),
    Str(String),
    Shader(Vec<Value>),
    Null,
}

/// One argument of a runtime node entry: lane `i` of float argument `k`, integer argument
/// `k`, or boolean argument `k` (passed as an i32 0 or 1).
#[derive(Clone, Copy, Debug)]
enum Arg {
    F(usize, usize),
    I(usize),
    B(usize),
}

impl Arg {
    fn index(&self) -> usize {
        match self {
            Arg::F(k, _) | Arg::I(k) | Arg::B(k) => *k,
        }
    }
}

/// The lowering state passed to every lowering function.
struct FunctionCx<'a, 'b> {
    b: FunctionBuilder<'b>,
    module: &'a mut JITModule,
    /// Runtime functions already imported into this function.
    imports: std::collections::HashMap<&'static str, cranelift_codegen::ir::FuncRef>,
    graph: &'a Graph,
    vals: Vec<Lanes>,
    ctx_ptr: Value,
    params_ptr: Value,
    sites_ptr: Value,
    /// Word offset of each run-time parameter in the parameter buffer.
    param_offsets: &'a [usize],
    layout: &'a ContextLayout,
    /// The host data the code reads ([`Site`]).
    sites: &'a mut Sites,
    /// The graph's bound texture files.
    textures: &'a Bindings,
    /// The bound files of the node being lowered (texture nodes only).
    node_tex: Option<std::sync::Arc<crate::texture::NodeTextures>>,
    /// How each op node was lowered, in node order.
    lowered: Vec<(Op, crate::registry::Lowering)>,
    /// The runtime node entry the node being lowered called.
    entry: Option<&'static str>,
    /// The frame buffers of runtime calls: packed float arguments, and results.
    arg_slot: StackSlot,
    out_slot: StackSlot,
    /// Inline approximations of transcendental functions ([`OptLevel::Fast`]).
    fast: bool,
    /// Emit them on 128-bit vectors ([`ClifOps`]).
    wide: bool,
    /// The batch function: every value is a vector of four shading points' values (f32x4
    /// lanes, i32x4 integers, i32x4 masks for booleans); see [`lower`].
    batch: bool,
    /// The batch function's four shading contexts (`ctx_ptr` is one of them while a lane is
    /// lowered alone).
    ctx_ptrs: Vec<Value>,
    /// The batch function's array of the four context pointers (its first argument).
    ctx_array: Value,
    /// The context words and properties the code reads.
    reads: ContextReads,
}

/// [`mxjit_runtime::approx::Ops`] as CLIF instructions: the fast-math approximations
/// emitted inline, instruction for instruction as the runtime evaluates them.
///
/// With `wide` (x86-64 with SSE4.1 and FMA, and other targets) every value lives in lane 0 of
/// a 128-bit vector (f32x4, i32x4 and i32x4 masks): the same IEEE operations on the same
/// lane, so the same bits, but a select is a branch-free bit blend (`bitselect`) of a compare
/// mask instead of a conditional branch, which mispredicts on the quadrant, exponent and
/// octant selects of random inputs. Without `wide` the values are scalars (`select`).
struct ClifOps<'x, 'b> {
    b: &'x mut FunctionBuilder<'b>,
    wide: bool,
}

impl<'x, 'b> ClifOps<'x, 'b> {
    /// Runs `f` on `args` (f32 scalars) and returns its f32 result: in lane 0 of vectors when
    /// `wide`.
    fn run<const N: usize>(
        b: &'x mut FunctionBuilder<'b>,
        wide: bool,
        args: [Value; N],
        f: impl FnOnce(&mut ClifOps<'x, 'b>, [Value; N]) -> Value,
    ) -> Value {
        let args = if wide {
            args.map(|a| b.ins().scalar_to_vector(types::F32X4, a))
        } else {
            args
        };
        let mut o = ClifOps { b, wide };
        let r = f(&mut o, args);
        if wide {
            o.b.ins().extractlane(r, 0)
        } else {
            r
        }
    }

    /// Runs `f` on f32x4 vectors `args` (every lane computed): the batch function's form.
    fn run_vec<const N: usize>(
        b: &'x mut FunctionBuilder<'b>,
        args: [Value; N],
        f: impl FnOnce(&mut ClifOps<'x, 'b>, [Value; N]) -> Value,
    ) -> Value {
        f(&mut ClifOps { b, wide: true }, args)
    }

    fn splat(&mut self, ty: types::Type, bits: u32) -> Value {
        let data: Vec<u8> = (0..4).flat_map(|_| bits.to_le_bytes()).collect();
        let h = self.b.func.dfg.constants.insert(data.into());
        self.b.ins().vconst(ty, h)
    }

    fn itype(&self) -> types::Type {
        if self.wide {
            types::I32X4
        } else {
            types::I32
        }
    }

    fn ftype(&self) -> types::Type {
        if self.wide {
            types::F32X4
        } else {
            types::F32
        }
    }

    /// An integer compare against 0 as a B (a mask when wide).
    fn icmp0(&mut self, cc: IntCC, a: Value) -> Value {
        if self.wide {
            let z = self.splat(types::I32X4, 0);
            self.b.ins().icmp(cc, a, z)
        } else {
            self.b.ins().icmp_imm_s(cc, a, 0)
        }
    }
}

impl mxjit_runtime::approx::Ops for ClifOps<'_, '_> {
    type F = Value;
    type I = Value;
    type B = Value;
    fn c(&mut self, x: f32) -> Value {
        if self.wide {
            self.splat(types::F32X4, x.to_bits())
        } else {
            self.b.ins().f32const(x)
        }
    }
    fn ic(&mut self, x: i32) -> Value {
        if self.wide {
            self.splat(types::I32X4, x as u32)
        } else {
            self.b.ins().iconst(types::I32, x as i64)
        }
    }
    fn add(&mut self, a: Value, b: Value) -> Value {
        self.b.ins().fadd(a, b)
    }
    fn sub(&mut self, a: Value, b: Value) -> Value {
        self.b.ins().fsub(a, b)
    }
    fn mul(&mut self, a: Value, b: Value) -> Value {
        self.b.ins().fmul(a, b)
    }
    fn div(&mut self, a: Value, b: Value) -> Value {
        self.b.ins().fdiv(a, b)
    }
    fn fma(&mut self, a: Value, b: Value, c: Value) -> Value {
        self.b.ins().fma(a, b, c)
    }
    fn neg(&mut self, a: Value) -> Value {
        self.b.ins().fneg(a)
    }
    fn abs(&mut self, a: Value) -> Value {
        self.b.ins().fabs(a)
    }
    fn sqrt(&mut self, a: Value) -> Value {
        self.b.ins().sqrt(a)
    }
    fn nearest(&mut self, a: Value) -> Value {
        self.b.ins().nearest(a)
    }
    fn floor(&mut self, a: Value) -> Value {
        self.b.ins().floor(a)
    }
    fn min(&mut self, a: Value, b: Value) -> Value {
        self.b.ins().fmin(a, b)
    }
    fn max(&mut self, a: Value, b: Value) -> Value {
        self.b.ins().fmax(a, b)
    }
    fn lt(&mut self, a: Value, b: Value) -> Value {
        self.b.ins().fcmp(FloatCC::LessThan, a, b)
    }
    fn eq(&mut self, a: Value, b: Value) -> Value {
        self.b.ins().fcmp(FloatCC::Equal, a, b)
    }
    fn ne(&mut self, a: Value, b: Value) -> Value {
        self.b.ins().fcmp(FloatCC::NotEqual, a, b)
    }
    fn and(&mut self, a: Value, b: Value) -> Value {
        self.b.ins().band(a, b)
    }
    fn select(&mut self, c: Value, a: Value, b: Value) -> Value {
        if self.wide {
            let m = self.b.ins().bitcast(types::F32X4, MemFlagsData::new(), c);
            self.b.ins().bitselect(m, a, b)
        } else {
            self.b.ins().select(c, a, b)
        }
    }
    fn bits(&mut self, a: Value) -> Value {
        let t = self.itype();
        self.b.ins().bitcast(t, MemFlagsData::new(), a)
    }
    fn float_of_bits(&mut self, a: Value) -> Value {
        let t = self.ftype();
        self.b.ins().bitcast(t, MemFlagsData::new(), a)
    }
    fn iadd(&mut self, a: Value, b: Value) -> Value {
        self.b.ins().iadd(a, b)
    }
    fn isub(&mut self, a: Value, b: Value) -> Value {
        self.b.ins().isub(a, b)
    }
    fn iand(&mut self, a: Value, b: Value) -> Value {
        self.b.ins().band(a, b)
    }
    fn ior(&mut self, a: Value, b: Value) -> Value {
        self.b.ins().bor(a, b)
    }
    fn ixor(&mut self, a: Value, b: Value) -> Value {
        self.b.ins().bxor(a, b)
    }
    fn shl(&mut self, a: Value, s: u8) -> Value {
        self.b.ins().ishl_imm_u(a, s as i64)
    }
    fn sshr(&mut self, a: Value, s: u8) -> Value {
        self.b.ins().sshr_imm_u(a, s as i64)
    }
    fn inz(&mut self, a: Value) -> Value {
        self.icmp0(IntCC::NotEqual, a)
    }
    fn ineg(&mut self, a: Value) -> Value {
        self.icmp0(IntCC::SignedLessThan, a)
    }
    fn to_int(&mut self, a: Value) -> Value {
        let t = self.itype();
        self.b.ins().fcvt_to_sint_sat(t, a)
    }
    fn to_float(&mut self, a: Value) -> Value {
        let t = self.ftype();
        self.b.ins().fcvt_from_sint(t, a)
    }
}

/// Whether the ISA runs [`ClifOps`] on vectors: x86-64 with SSE4.1 (`roundps`) and FMA
/// (`vfmadd`), or any other target (whose vector units have both).
/// [`crate::sem::Ops`] as scalar CLIF instructions: node semantics written once, emitted
/// here as the interpreter evaluates them (f32 lanes, i32 integers, `i8` conditions; the
/// functions CLIF lacks, such as atan2, are calls of the runtime's entries for
/// `Real`'s functions).
struct ClifSem<'c, 'a, 'b> {
    cx: &'c mut FunctionCx<'a, 'b>,
    /// The first failed runtime import (reported after the lowering).
    error: Option<CodegenError>,
    /// The op is approximated (fast mode and an approximated op): the transcendental
    /// functions are `mxjit_runtime::approx`'s, emitted inline.
    approx: bool,
}

impl ClifSem<'_, '_, '_> {
    /// In the batch function, runs `f` once per shading point on that point's lanes of
    /// `args` (vectors) with the scalar instructions and that point's context, and gathers
    /// its scalar results into vectors; otherwise runs `f` on `args`. Runtime calls and
    /// context reads go through it, so each point gets exactly the scalar code's bits.
    fn lanewise(
        &mut self,
        args: &[Value],
        mut f: impl FnMut(&mut Self, &[Value]) -> Vec<Value>,
    ) -> Vec<Value> {
        if !self.cx.batch {
            return f(self, args);
        }
        let mut per: Vec<Vec<Value>> = Vec::with_capacity(4);
        let saved = self.cx.ctx_ptr;
        self.cx.batch = false;
        for k in 0..4 {
            self.cx.ctx_ptr = self.cx.ctx_ptrs[k];
            let a: Vec<Value> = args
                .iter()
                .map(|v| self.cx.b.ins().extractlane(*v, k as u8))
                .collect();
            per.push(f(self, &a));
        }
        self.cx.batch = true;
        self.cx.ctx_ptr = saved;
        let n = per[0].len();
        (0..n)
            .map(|i| {
                let l: [Value; 4] = core::array::from_fn(|k| per[k][i]);
                self.cx.gather(l)
            })
            .collect()
    }

    /// [`ClifSem::lanewise`] for code that calls the runtime: in the batch function `f` is
    /// lowered once, in a loop over the four points ([`FunctionCx::lane_loop`]), so that a
    /// call is one call site and not four. `args` are f32x4 or i32x4 (integer) vectors.
    fn lanewise_calls(
        &mut self,
        args: &[Value],
        mut f: impl FnMut(&mut Self, &[Value]) -> Vec<Value>,
    ) -> Vec<Value> {
        if !self.cx.batch {
            return f(self, args);
        }
        let kinds: Vec<(Value, LaneKind)> = args
            .iter()
            .map(|v| {
                let k = if self.cx.b.func.dfg.value_type(*v) == types::F32X4 {
                    LaneKind::F
                } else {
                    LaneKind::I
                };
                (*v, k)
            })
            .collect();
        let (lp, lane) = self.cx.lane_loop_begin(&kinds);
        let r = f(self, &lane);
        self.cx.lane_loop_end(lp, &r)
    }

    /// A transcendental function of `args`: for an approximated op fast mode's inline
    /// approximation `approx` (on all four lanes in the batch function, in lane 0 of a
    /// vector when `wide`), otherwise the runtime entry `sym` (once per point in the batch
    /// function).
    fn transcendental<const N: usize>(
        &mut self,
        args: [Value; N],
        sym: &str,
        approx: impl for<'x, 'y> FnOnce(&mut ClifOps<'x, 'y>, [Value; N]) -> Value,
    ) -> Value {
        if self.approx {
            if self.cx.batch {
                return ClifOps::run_vec(&mut self.cx.b, args, approx);
            }
            let wide = self.cx.wide;
            return ClifOps::run(&mut self.cx.b, wide, args, approx);
        }
        if self.cx.batch {
            // A libm call has few arguments and one result: four unrolled calls, with the
            // lanes in registers, run faster than a loop through the frame.
            return self.lanewise(&args, |o, a| vec![o.call(sym, a)])[0];
        }
        self.call(sym, &args)
    }

    /// `f` of the value of `a` as a constant, when `a` is a constant now: a subexpression
    /// of constants (a rotation's sine, a turn count) is computed once, at compile time, by
    /// the same IEEE operation or runtime function the code would run, so the bits are
    /// those of the code (the interpreter computes them so too).
    fn fold1(&mut self, a: Value, f: impl FnOnce(f32) -> f32) -> Option<Value> {
        let x = known_f32(&self.cx.b, a)?;
        let v = self.cx.b.ins().f32const(f(x));
        Some(self.cx.splat_if_batch(v))
    }

    /// [`ClifSem::fold1`] of two arguments.
    fn fold2(&mut self, a: Value, b: Value, f: impl FnOnce(f32, f32) -> f32) -> Option<Value> {
        let (x, y) = (known_f32(&self.cx.b, a)?, known_f32(&self.cx.b, b)?);
        let v = self.cx.b.ins().f32const(f(x, y));
        Some(self.cx.splat_if_batch(v))
    }

    /// A condition known now (a constant: an `i8` in the scalar function, a uniform i32x4
    /// mask in the batch function).
    fn known_b(&self, c: Value) -> Option<bool> {
        known_i32(&self.cx.b, c).map(|x| x != 0)
    }

    /// The condition `x` as a constant.
    fn bconst(&mut self, x: bool) -> Value {
        if self.cx.batch {
            let v = self.cx.b.ins().iconst(types::I32, if x { -1 } else { 0 });
            return self.cx.splat_if_batch(v);
        }
        self.cx.b.ins().iconst(types::I8, i64::from(x))
    }

    /// `c ? a : b` when it is known now: `c` a constant, or `a` and `b` the same value.
    /// Compile-time conditions (a ramp's or a shape's constant type, a compare of constants)
    /// then leave no select: Cranelift folds those of scalars, not those of vectors.
    fn known_select(&self, c: Value, a: Value, b: Value) -> Option<Value> {
        let b_ = &self.cx.b;
        let same_const = match (known_f32(b_, a), known_f32(b_, b)) {
            (Some(x), Some(y)) => x.to_bits() == y.to_bits(),
            _ => {
                matches!((known_i32(b_, a), known_i32(b_, b)), (Some(x), Some(y)) if x == y)
                    && b_.func.dfg.value_type(a) == b_.func.dfg.value_type(b)
            }
        };
        if a == b || same_const {
            return Some(a);
        }
        self.known_b(c).map(|x| if x { a } else { b })
    }

    /// A float compare, computed now when both operands are constants (IEEE: false with NaN).
    fn fcmp(&mut self, cc: FloatCC, a: Value, b: Value, f: fn(f32, f32) -> bool) -> Value {
        if let (Some(x), Some(y)) = (known_f32(&self.cx.b, a), known_f32(&self.cx.b, b)) {
            return self.bconst(f(x, y));
        }
        self.cx.b.ins().fcmp(cc, a, b)
    }

    /// An integer compare, computed now when both operands are constants.
    fn icmp(&mut self, cc: IntCC, a: Value, b: Value, f: fn(i32, i32) -> bool) -> Value {
        if let (Some(x), Some(y)) = (known_i32(&self.cx.b, a), known_i32(&self.cx.b, b)) {
            return self.bconst(f(x, y));
        }
        self.cx.b.ins().icmp(cc, a, b)
    }

    fn call(&mut self, sym: &str, args: &[Value]) -> Value {
        match self.cx.lib_call(sym, args) {
            Ok(v) => v[0],
            Err(e) => {
                self.error.get_or_insert(e);
                self.cx.b.ins().f32const(0.0)
            }
        }
    }

    /// Calls entry `sym`, which writes `N` floats through a final out pointer (the frame's
    /// result buffer), and reads them back.
    fn call_out<const N: usize>(&mut self, sym: &str, args: &[Value]) -> [Value; N] {
        let ptr = self.cx.module.target_config().pointer_type();
        let out = self.cx.b.ins().stack_addr(ptr, self.cx.out_slot, 0);
        let mut all = args.to_vec();
        all.push(out);
        if let Err(e) = self.cx.lib_call(sym, &all) {
            self.error.get_or_insert(e);
        }
        core::array::from_fn(|k| self.cx.load_f32(out, k * 4))
    }
}

impl crate::sem::Ops for ClifSem<'_, '_, '_> {
    type F = Value;
    type I = Value;
    type B = Value;
    fn c(&mut self, x: f64) -> Value {
        let v = self.cx.b.ins().f32const(x as f32);
        self.cx.splat_if_batch(v)
    }
    fn ic(&mut self, x: i32) -> Value {
        let v = self.cx.b.ins().iconst(types::I32, x as i64);
        self.cx.splat_if_batch(v)
    }
    fn known_int(&self, a: Value) -> Option<i32> {
        known_i32(&self.cx.b, a)
    }
    fn add(&mut self, a: Value, b: Value) -> Value {
        if let Some(v) = self.fold2(a, b, |x, y| x + y) {
            return v;
        }
        self.cx.b.ins().fadd(a, b)
    }
    fn sub(&mut self, a: Value, b: Value) -> Value {
        if let Some(v) = self.fold2(a, b, |x, y| x - y) {
            return v;
        }
        self.cx.b.ins().fsub(a, b)
    }
    fn mul(&mut self, a: Value, b: Value) -> Value {
        if let Some(v) = self.fold2(a, b, |x, y| x * y) {
            return v;
        }
        self.cx.b.ins().fmul(a, b)
    }
    fn div(&mut self, a: Value, b: Value) -> Value {
        if let Some(v) = self.fold2(a, b, |x, y| x / y) {
            return v;
        }
        // A divisor of ±2^k is a multiplication by its reciprocal, which is exact: the
        // exact quotient and the exact product are one number, rounded once (and a NaN is
        // quieted as by the division).
        if let Some(y) = known_f32(&self.cx.b, b) {
            let r = 1.0 / y;
            if y.is_normal() && (y.to_bits() & 0x007f_ffff) == 0 && r * y == 1.0 {
                let c = self.c(f64::from(r));
                return self.cx.b.ins().fmul(a, c);
            }
        }
        self.cx.b.ins().fdiv(a, b)
    }
    fn abs(&mut self, a: Value) -> Value {
        if let Some(v) = self.fold1(a, f32::abs) {
            return v;
        }
        self.cx.b.ins().fabs(a)
    }
    fn sqrt(&mut self, a: Value) -> Value {
        if let Some(v) = self.fold1(a, f32::sqrt) {
            return v;
        }
        self.cx.b.ins().sqrt(a)
    }
    fn floor(&mut self, a: Value) -> Value {
        if let Some(v) = self.fold1(a, f32::floor) {
            return v;
        }
        self.cx.b.ins().floor(a)
    }
    fn atan2(&mut self, y: Value, x: Value) -> Value {
        if !self.approx {
            if let Some(v) = self.fold2(y, x, |y, x| {
                mxjit_runtime::abi::f32_entries::mxr_atan2(y, x)
            }) {
                return v;
            }
        }
        self.transcendental([y, x], "mxr_atan2_f32", |o, [y, x]| {
            mxjit_runtime::approx::atan2(o, y, x)
        })
    }
    fn pow(&mut self, x: Value, y: Value) -> Value {
        if !self.approx {
            if let Some(v) = self.fold2(x, y, |x, y| mxjit_runtime::abi::f32_entries::mxr_pow(x, y))
            {
                return v;
            }
        }
        self.transcendental([x, y], "mxr_pow_f32", |o, [x, y]| {
            mxjit_runtime::approx::pow(o, x, y)
        })
    }
    fn pow_pos(&mut self, x: Value, y: Value) -> Value {
        if !self.approx {
            if let Some(v) = self.fold2(x, y, |x, y| mxjit_runtime::abi::f32_entries::mxr_pow(x, y))
            {
                return v;
            }
        }
        self.transcendental([x, y], "mxr_pow_f32", |o, [x, y]| {
            mxjit_runtime::approx::pow_abs(o, x, y)
        })
    }
    fn func(&mut self, f: crate::sem::Func, x: Value) -> Value {
        use crate::sem::Func;
        use mxjit_runtime::approx;
        if !self.approx {
            use mxjit_runtime::abi::f32_entries as e;
            let g = match f {
                Func::Sin => e::mxr_sin,
                Func::Cos => e::mxr_cos,
                Func::Tan => e::mxr_tan,
                Func::Exp => e::mxr_exp,
                Func::Ln => e::mxr_ln,
                Func::Asin => e::mxr_asin,
                Func::Acos => e::mxr_acos,
            };
            if let Some(v) = self.fold1(x, |x| g(x)) {
                return v;
            }
        }
        let sym = match f {
            Func::Sin => "mxr_sin_f32",
            Func::Cos => "mxr_cos_f32",
            Func::Tan => "mxr_tan_f32",
            Func::Exp => "mxr_exp_f32",
            Func::Ln => "mxr_ln_f32",
            Func::Asin => "mxr_asin_f32",
            Func::Acos => "mxr_acos_f32",
        };
        self.transcendental([x], sym, |o, [x]| match f {
            Func::Sin => approx::sin(o, x),
            Func::Cos => approx::cos(o, x),
            Func::Tan => approx::tan(o, x),
            Func::Exp => approx::exp(o, x),
            Func::Ln => approx::ln(o, x),
            Func::Asin => approx::asin(o, x),
            Func::Acos => approx::acos(o, x),
        })
    }
    fn neg(&mut self, a: Value) -> Value {
        if let Some(v) = self.fold1(a, |x| -x) {
            return v;
        }
        self.cx.b.ins().fneg(a)
    }
    fn ceil(&mut self, a: Value) -> Value {
        if let Some(v) = self.fold1(a, f32::ceil) {
            return v;
        }
        self.cx.b.ins().ceil(a)
    }
    fn trunc(&mut self, a: Value) -> Value {
        if let Some(v) = self.fold1(a, f32::trunc) {
            return v;
        }
        self.cx.b.ins().trunc(a)
    }
    fn round_even(&mut self, a: Value) -> Value {
        if let Some(v) = self.fold1(a, f32::round_ties_even) {
            return v;
        }
        self.cx.b.ins().nearest(a)
    }
    fn known_f(&self, a: Value) -> Option<f64> {
        known_f32(&self.cx.b, a).map(f64::from)
    }
    fn or(&mut self, a: Value, b: Value) -> Value {
        match (self.known_b(a), self.known_b(b)) {
            (Some(x), Some(y)) => return self.bconst(x || y),
            (Some(true), _) | (_, Some(false)) => return a,
            (Some(false), _) | (_, Some(true)) => return b,
            _ => {}
        }
        self.cx.b.ins().bor(a, b)
    }
    fn xor(&mut self, a: Value, b: Value) -> Value {
        if let (Some(x), Some(y)) = (self.known_b(a), self.known_b(b)) {
            return self.bconst(x != y);
        }
        self.cx.b.ins().bxor(a, b)
    }
    fn bselect(&mut self, c: Value, a: Value, b: Value) -> Value {
        if let Some(v) = self.known_select(c, a, b) {
            return v;
        }
        if self.cx.batch {
            return self.cx.b.ins().bitselect(c, a, b);
        }
        self.cx.b.ins().select(c, a, b)
    }
    fn iadd(&mut self, a: Value, b: Value) -> Value {
        self.cx.b.ins().iadd(a, b)
    }
    fn isub(&mut self, a: Value, b: Value) -> Value {
        self.cx.b.ins().isub(a, b)
    }
    fn ctx_matrix(&mut self, m: crate::sem::CtxMatrix) -> [Value; 16] {
        if self.cx.batch {
            let r = self.lanewise(&[], |o, _| o.ctx_matrix(m).to_vec());
            return core::array::from_fn(|k| r[k]);
        }
        let off = match m {
            crate::sem::CtxMatrix::ObjectToWorld => self.cx.layout.object_to_world,
            crate::sem::CtxMatrix::WorldToObject => self.cx.layout.world_to_object,
        };
        let ctx = self.cx.ctx_ptr;
        core::array::from_fn(|k| self.cx.ctx_load(ctx, off + 4 * k))
    }
    fn texture(&mut self, t: crate::sem::Tex, floats: &[Value], int: Value) -> [Value; 4] {
        use crate::sem::Tex;
        if self.cx.batch {
            let mut args = floats.to_vec();
            args.push(int);
            let r = self.lanewise_calls(&args, |o, a| {
                let (f, i) = a.split_at(a.len() - 1);
                o.texture(t, f, i[0]).to_vec()
            });
            return core::array::from_fn(|k| r[k]);
        }
        let cx = &mut *self.cx;
        let ptr = cx.module.target_config().pointer_type();
        let tex = match cx.node_tex.clone() {
            Some(t) => {
                let k = cx.sites.push(SiteData::Texture(t));
                let at = (k * std::mem::size_of::<Site>()) as i32;
                cx.b.ins()
                    .load(ptr, MemFlagsData::trusted(), cx.sites_ptr, at)
            }
            None => cx.b.ins().iconst(ptr, 0),
        };
        let args = cx.b.ins().stack_addr(ptr, cx.arg_slot, 0);
        for (k, x) in floats.iter().enumerate() {
            cx.b.ins()
                .store(MemFlagsData::trusted(), *x, args, (4 * k) as i32);
        }
        let out = cx.b.ins().stack_addr(ptr, cx.out_slot, 0);
        let r = match t {
            Tex::Image => {
                let frame = cx.ctx_load(cx.ctx_ptr, cx.layout.frame);
                cx.lib_call("mxr_image_f32", &[tex, frame, int, args, out])
            }
            Tex::HexTiledImage => cx.lib_call("mxr_hextiledimage_f32", &[tex, args, out]),
            Tex::HexTiledNormalMap => {
                cx.lib_call("mxr_hextilednormalmap_f32", &[tex, int, args, out])
            }
        };
        if let Err(e) = r {
            self.error.get_or_insert(e);
        }
        let n = if t == Tex::HexTiledNormalMap { 3 } else { 4 };
        let zero = self.cx.b.ins().f32const(0.0);
        core::array::from_fn(|k| {
            if k < n {
                self.cx.load_f32(out, 4 * k)
            } else {
                zero
            }
        })
    }
    fn cm_convert(&mut self, from: Value, to: Value, rgb: [Value; 3]) -> [Value; 3] {
        let r = self.lanewise_calls(&[from, to, rgb[0], rgb[1], rgb[2]], |o, a| {
            o.call_out::<3>("mxr_cm_convert_f32", a).to_vec()
        });
        [r[0], r[1], r[2]]
    }
    fn ctx_read(&mut self, f: crate::sem::CtxField) -> crate::sem::Lanes<Self> {
        use crate::sem::CtxField as C;
        if self.cx.batch {
            return self
                .lanewise(&[], |o, _| o.ctx_read(f).into_vec())
                .into_iter()
                .collect();
        }
        let l = self.cx.layout;
        let pick = |w: bool, obj: usize, world: usize| if w { world } else { obj };
        let (off, n) = match f {
            C::Position(w) => (pick(w, l.position_object, l.position_world), 3),
            C::Normal(w) => (pick(w, l.normal_object, l.normal_world), 3),
            C::Tangent(w) => (pick(w, l.tangent_object, l.tangent_world), 3),
            C::Bitangent(w) => (pick(w, l.bitangent_object, l.bitangent_world), 3),
            C::Texcoord(i) => (
                l.texcoord + i.min(mxjit_runtime::context::MAX_TEXCOORDS - 1) * 12,
                3,
            ),
            C::GeomColor(i) => (
                l.geomcolor + i.min(mxjit_runtime::context::MAX_GEOMCOLORS - 1) * 16,
                4,
            ),
            C::Frame => (l.frame, 1),
            C::Time => (l.time, 1),
        };
        let ctx = self.cx.ctx_ptr;
        (0..n).map(|k| self.cx.ctx_load(ctx, off + 4 * k)).collect()
    }
    fn geomprop(&mut self, name: &str, ty: &Type) -> Option<(Value, crate::sem::Val<Self>)> {
        use crate::sem::Val;
        if self.cx.batch {
            // found, then the value's words (a boolean as its condition).
            let mut kind = None;
            let r = self.lanewise(&[], |o, _| match o.geomprop(name, ty) {
                Some((found, Val::F(l))) => {
                    kind = Some(0);
                    std::iter::once(found).chain(l).collect()
                }
                Some((found, Val::I(i))) => {
                    kind = Some(1);
                    vec![found, i]
                }
                Some((found, Val::B(b))) => {
                    kind = Some(2);
                    vec![found, b]
                }
                _ => vec![],
            });
            return match kind? {
                0 => Some((r[0], Val::F(r[1..].iter().copied().collect()))),
                1 => Some((r[0], Val::I(r[1]))),
                _ => Some((r[0], Val::B(r[1]))),
            };
        }
        match self.cx.geomprop(name, ty) {
            Ok(Some((found, v))) => Some((
                found,
                match v {
                    Lanes::I(i) => Val::I(i),
                    Lanes::B(b) => Val::B(b),
                    Lanes::F(l) => Val::F(l.into_iter().collect()),
                    _ => return None,
                },
            )),
            Ok(None) => None,
            Err(e) => {
                self.error.get_or_insert(e);
                None
            }
        }
    }
    fn pow2_scale(&mut self, a: Value) -> Value {
        if self.cx.batch {
            return self.lanewise(&[a], |o, x| vec![o.pow2_scale(x[0])])[0];
        }
        // The exponent field e of the finite a >= 0: 2^-(e - 127) clamped to exponents
        // [-126, 126] has the field 254 - e clamped to [1, 253]; a subnormal (e = 0) gives
        // 2^126 as floor(log2 a) < -126 does, and 0 gives 1.
        let b = &mut self.cx.b;
        let bits = b.ins().bitcast(types::I32, MemFlagsData::new(), a);
        let e = b.ins().ushr_imm_u(bits, 23);
        let e = b.ins().band_imm_u(e, 0xff);
        let k = b.ins().iconst(types::I32, 254);
        let f = b.ins().isub(k, e);
        let (lo, hi) = (
            b.ins().iconst(types::I32, 1),
            b.ins().iconst(types::I32, 253),
        );
        let f = b.ins().smax(f, lo);
        let f = b.ins().smin(f, hi);
        let f = b.ins().ishl_imm_u(f, 23);
        let s = b.ins().bitcast(types::F32, MemFlagsData::new(), f);
        let zero = b.ins().f32const(0.0);
        let one = b.ins().f32const(1.0);
        let z = b.ins().fcmp(FloatCC::Equal, a, zero);
        b.ins().select(z, one, s)
    }
    fn cell_noise2(&mut self, p: [Value; 2]) -> Value {
        // The cellnoise2d node's entries: four points per call in the batch function.
        let r = if self.cx.batch {
            self.cx.wide_call("mxr_cellnoise2d_float_x4", &p, 1)
        } else {
            self.cx.lib_call("mxr_cellnoise2d_float_f32", &p)
        };
        match r {
            Ok(v) => v[0],
            Err(e) => {
                self.error.get_or_insert(e);
                self.c(0.0)
            }
        }
    }
    fn min(&mut self, a: Value, b: Value) -> Value {
        let sel = if self.cx.batch {
            vselect
        } else {
            scalar_select
        };
        min_max_with(&mut self.cx.b, a, b, true, sel)
    }
    fn max(&mut self, a: Value, b: Value) -> Value {
        let sel = if self.cx.batch {
            vselect
        } else {
            scalar_select
        };
        min_max_with(&mut self.cx.b, a, b, false, sel)
    }
    fn lt(&mut self, a: Value, b: Value) -> Value {
        self.fcmp(FloatCC::LessThan, a, b, |x, y| x < y)
    }
    fn le(&mut self, a: Value, b: Value) -> Value {
        self.fcmp(FloatCC::LessThanOrEqual, a, b, |x, y| x <= y)
    }
    fn gt(&mut self, a: Value, b: Value) -> Value {
        self.fcmp(FloatCC::GreaterThan, a, b, |x, y| x > y)
    }
    fn ge(&mut self, a: Value, b: Value) -> Value {
        self.fcmp(FloatCC::GreaterThanOrEqual, a, b, |x, y| x >= y)
    }
    fn eq(&mut self, a: Value, b: Value) -> Value {
        self.fcmp(FloatCC::Equal, a, b, |x, y| x == y)
    }
    fn finite(&mut self, a: Value) -> Value {
        if let Some(x) = known_f32(&self.cx.b, a) {
            return self.bconst(x.is_finite());
        }
        let m = self.cx.b.ins().fabs(a);
        let inf = self.c(f64::INFINITY);
        self.cx.b.ins().fcmp(FloatCC::LessThan, m, inf)
    }
    fn ieq(&mut self, a: Value, b: Value) -> Value {
        self.icmp(IntCC::Equal, a, b, |x, y| x == y)
    }
    fn ilt(&mut self, a: Value, b: Value) -> Value {
        self.icmp(IntCC::SignedLessThan, a, b, |x, y| x < y)
    }
    fn ige(&mut self, a: Value, b: Value) -> Value {
        self.icmp(IntCC::SignedGreaterThanOrEqual, a, b, |x, y| x >= y)
    }
    fn to_float(&mut self, a: Value) -> Value {
        let ty = if self.cx.batch {
            types::F32X4
        } else {
            types::F32
        };
        self.cx.b.ins().fcvt_from_sint(ty, a)
    }
    fn to_int(&mut self, a: Value) -> Value {
        let ty = if self.cx.batch {
            types::I32X4
        } else {
            types::I32
        };
        self.cx.b.ins().fcvt_to_sint_sat(ty, a)
    }
    fn iselect(&mut self, c: Value, a: Value, b: Value) -> Value {
        if let Some(v) = self.known_select(c, a, b) {
            return v;
        }
        if self.cx.batch {
            return self.cx.b.ins().bitselect(c, a, b);
        }
        self.cx.b.ins().select(c, a, b)
    }
    fn and(&mut self, a: Value, b: Value) -> Value {
        match (self.known_b(a), self.known_b(b)) {
            (Some(x), Some(y)) => return self.bconst(x && y),
            (Some(false), _) | (_, Some(true)) => return a,
            (Some(true), _) | (_, Some(false)) => return b,
            _ => {}
        }
        self.cx.b.ins().band(a, b)
    }
    fn not(&mut self, a: Value) -> Value {
        if let Some(x) = self.known_b(a) {
            return self.bconst(!x);
        }
        if self.cx.batch {
            // Conditions are i32x4 masks.
            return self.cx.b.ins().bnot(a);
        }
        // Conditions are i8 0 or 1.
        self.cx.b.ins().bxor_imm_u(a, 1)
    }
    fn select(&mut self, c: Value, a: Value, b: Value) -> Value {
        if let Some(v) = self.known_select(c, a, b) {
            return v;
        }
        if self.cx.batch {
            return vselect(&mut self.cx.b, c, a, b);
        }
        self.cx.b.ins().select(c, a, b)
    }
}

fn wide_ops(isa: &dyn cranelift_codegen::isa::TargetIsa) -> bool {
    if isa.name() != "x64" {
        return true;
    }
    let flags = isa.isa_flags();
    let on = |name: &str| {
        flags
            .iter()
            .any(|f| f.name == name && f.as_bool().unwrap_or(false))
    };
    on("has_sse41") && on("has_fma")
}

/// Lane-wise `c ? x : y` of f32x4 values for an i32x4 compare mask `c`.
fn vselect(b: &mut FunctionBuilder, c: Value, x: Value, y: Value) -> Value {
    use cranelift_codegen::ir::{Opcode, ValueDef};
    let flags = MemFlagsData::new();
    // Cranelift's x64 backend selects with one `blendv` when the mask is visibly a compare
    // (`icmp`, `fcmp` or a bitcast `fcmp`), and with three logic instructions otherwise; an
    // integer compare's mask is used as it is, on the operands' bits (bitcasts are free).
    let icmp = match b.func.dfg.value_def(c) {
        ValueDef::Result(inst, _) => b.func.dfg.insts[inst].opcode() == Opcode::Icmp,
        _ => false,
    };
    if icmp && b.func.dfg.value_type(x) == types::F32X4 {
        let xi = b.ins().bitcast(types::I32X4, flags, x);
        let yi = b.ins().bitcast(types::I32X4, flags, y);
        let r = b.ins().bitselect(c, xi, yi);
        return b.ins().bitcast(types::F32X4, flags, r);
    }
    let m = b.ins().bitcast(types::F32X4, flags, c);
    b.ins().bitselect(m, x, y)
}

/// The functions fast mode approximates inline ([`mxjit_runtime::approx`]): the registry's
/// `approximated` ops.
fn approximated(op: Op) -> bool {
    op.info().approximated
}

/// How fast mode on vectors lowers a graph: each node's depth (1 + its deepest argument's;
/// 0 for leaves), the approximated function of each node that has one (a float-based
/// type), and the lowering order: by depth, then node order.
struct ApproxPlan {
    depth: Vec<u32>,
    kind: Vec<Option<Op>>,
    order: Vec<usize>,
}

impl ApproxPlan {
    /// The plan, or `None` when no two approximated lanes share a function and a depth (the
    /// node order is then kept: it keeps fewer values live).
    fn of(graph: &Graph) -> Option<ApproxPlan> {
        let n = graph.nodes.len();
        let mut depth = vec![0u32; n];
        let mut kind = vec![None; n];
        let mut lanes: std::collections::HashMap<(u32, Op), usize> = Default::default();
        for (i, node) in graph.nodes.iter().enumerate() {
            let args = node.expr.args();
            depth[i] = args
                .iter()
                .map(|a| depth[a.0 as usize] + 1)
                .max()
                .unwrap_or(0);
            if let Expr::Op { op, .. } = &node.expr {
                let floats = args
                    .iter()
                    .all(|a| graph.nodes[a.0 as usize].ty.lanes().is_some());
                if approximated(*op) && floats {
                    if let Some(l) = node.ty.lanes() {
                        kind[i] = Some(*op);
                        *lanes.entry((depth[i], *op)).or_default() += l;
                    }
                }
            }
        }
        if !lanes.values().any(|&l| l >= 2) {
            return None;
        }
        let mut order: Vec<usize> = (0..n).collect();
        order.sort_by_key(|&i| (depth[i], i));
        Some(ApproxPlan { depth, kind, order })
    }
}

/// A finished module: machine code for one function that stays valid while this lives.
pub(super) struct Code {
    module: Option<JITModule>,
    pub(super) entry: *const u8,
    /// The batch function (four points per call, on every ISA):
    /// `fn(ctxs: *const *const ShadingContext, params, outs: *const *mut f32, sites)`.
    pub(super) entry4: *const u8,
    /// The host data the code reads; it receives a pointer to the table.
    pub(super) sites: Sites,
    /// How each op node was lowered, in node order.
    pub(super) lowered: Vec<(Op, crate::registry::Lowering)>,
    /// The context words and properties the functions read.
    pub(super) reads: ContextReads,
}

impl Drop for Code {
    fn drop(&mut self) {
        if let Some(m) = self.module.take() {
            // SAFETY: `Code` is the only owner of the module and of `entry`; once it drops
            // nothing can call into the code any more.
            unsafe { m.free_memory() };
        }
    }
}

/// The value of `v` when it is an `f32const` (so that guards a constant cannot need are not
/// emitted).
fn known_f32(b: &FunctionBuilder, v: Value) -> Option<f32> {
    use cranelift_codegen::ir::{InstructionData, Opcode, ValueDef};
    match b.func.dfg.value_def(v) {
        ValueDef::Result(inst, 0) => match b.func.dfg.insts[inst] {
            // A batch function's constants are splats or vector constants.
            InstructionData::Unary {
                opcode: Opcode::Splat,
                arg,
            } => known_f32(b, arg),
            InstructionData::UnaryConst {
                opcode: Opcode::Vconst,
                constant_handle,
            } if b.func.dfg.value_type(v) == types::F32X4 => {
                uniform_lanes(b, constant_handle).map(f32::from_bits)
            }
            InstructionData::UnaryIeee32 {
                opcode: Opcode::F32const,
                imm,
            } => Some(f32::from_bits(imm.bits())),
            _ => None,
        },
        _ => None,
    }
}

/// The lane bits of a 128-bit vector constant whose four 32-bit lanes are equal.
fn uniform_lanes(b: &FunctionBuilder, h: cranelift_codegen::ir::Constant) -> Option<u32> {
    let d = b.func.dfg.constants.get(h).as_slice();
    if d.len() != 16 {
        return None;
    }
    let lane = |k: usize| u32::from_le_bytes([d[4 * k], d[4 * k + 1], d[4 * k + 2], d[4 * k + 3]]);
    (1..4).all(|k| lane(k) == lane(0)).then(|| lane(0))
}

/// The value of `v` when it is an `iconst`.
fn known_i32(b: &FunctionBuilder, v: Value) -> Option<i32> {
    use cranelift_codegen::ir::{InstructionData, Opcode, ValueDef};
    match b.func.dfg.value_def(v) {
        ValueDef::Result(inst, 0) => match b.func.dfg.insts[inst] {
            InstructionData::Unary {
                opcode: Opcode::Splat,
                arg,
            } => known_i32(b, arg),
            InstructionData::UnaryConst {
                opcode: Opcode::Vconst,
                constant_handle,
            } if b.func.dfg.value_type(v) == types::I32X4 => {
                uniform_lanes(b, constant_handle).map(|x| x as i32)
            }
            InstructionData::UnaryImm {
                opcode: Opcode::Iconst,
                imm,
            } => Some(imm.bits() as i32),
            _ => None,
        },
        _ => None,
    }
}

/// True when `v` is a constant that is not NaN.
fn known_number(b: &FunctionBuilder, v: Value) -> bool {
    known_f32(b, v).is_some_and(|x| !x.is_nan())
}

/// minNum/maxNum, the non-NaN operand as llvmpipe gives it: `y` when
/// `isnan(x) | (y < x)` (min) or `isnan(x) | (x < y)` (max), else `x`; the NaN test is left
/// out when `x` is a constant number. `sel` is the select (scalar or lane-wise).
///
/// Emitted as `isnan(x) ? y : (lt ? y : x)`, the same value: the inner select is the shape
/// Cranelift's x64 backend lowers to one `minss`/`minps` (`y < x ? y : x`) or
/// `maxss`/`maxps` (`x < y ? y : x`), whose NaN rule (the second operand, `x`) is ours
/// when only `y` is NaN; the outer select gives `y` when `x` is.
///
/// With `y` a nonzero constant number, `minss x, y` (`x < y ? x : y`, NaN gives `y`) or
/// `maxss x, y` alone is the same value: the operands differ where it takes the other one
/// only when `x == y`, which for `y != 0` means the same bits.
fn min_max_with(b: &mut FunctionBuilder, x: Value, y: Value, min: bool, sel: Select) -> Value {
    if known_f32(b, y).is_some_and(|c| !c.is_nan() && c != 0.0) {
        let lt = if min {
            b.ins().fcmp(FloatCC::LessThan, x, y)
        } else {
            b.ins().fcmp(FloatCC::LessThan, y, x)
        };
        return sel(b, lt, x, y);
    }
    let lt = if min {
        b.ins().fcmp(FloatCC::LessThan, y, x)
    } else {
        b.ins().fcmp(FloatCC::LessThan, x, y)
    };
    let m = sel(b, lt, y, x);
    if known_number(b, x) {
        return m;
    }
    let x_nan = b.ins().fcmp(FloatCC::Unordered, x, x);
    sel(b, x_nan, y, m)
}

/// What a batch vector's lanes are, in a loop over the points ([`FunctionCx::lane_loop_begin`]).
#[derive(Clone, Copy)]
enum LaneKind {
    /// f32x4: f32 lanes.
    F,
    /// i32x4: i32 lanes.
    I,
    /// i32x4 masks: boolean conditions.
    B,
}

/// An open loop over the batch function's four points: the point index `k` (a parameter of
/// the loop block `head`), its byte offset `4k` in a slot of vectors, the block after the
/// loop, and the context pointer to restore.
struct LaneLoop {
    k: Value,
    lane_off: Value,
    head: cranelift_codegen::ir::Block,
    exit: cranelift_codegen::ir::Block,
    ctx: Value,
}

/// A frame slot of `n` 16-byte vectors (at least one), 16-byte aligned.
fn vector_slot(b: &mut FunctionBuilder, n: usize) -> StackSlot {
    b.create_sized_stack_slot(StackSlotData::new(
        StackSlotKind::ExplicitSlot,
        (16 * n.max(1)) as u32,
        4,
    ))
}

/// The noise nodes: [`noise_entry`] gives their runtime node entries.
fn is_noise_node(op: Op) -> bool {
    matches!(
        op,
        Op::Noise2d
            | Op::Noise3d
            | Op::Fractal2d
            | Op::Fractal3d
            | Op::CellNoise2d
            | Op::CellNoise3d
            | Op::WorleyNoise2d
            | Op::WorleyNoise3d
    )
}

/// The scalar node entry of a noise op of type `ty` (`mxr_<node>_<variant>_f32`), the
/// arguments it takes in order (from the node's arguments) and its number of results.
fn noise_entry(op: Op, ty: &Type) -> Result<(String, Vec<Arg>, usize), CodegenError> {
    let n = ty.lanes().ok_or_else(|| err("noise of a non-float type"))?;
    let variant = match n {
        1 => "float",
        2 => "vector2",
        3 => "vector3",
        _ => "vector4",
    };
    let amp: Vec<Arg> = (0..n).map(|i| Arg::F(0, i)).collect();
    let (cat, recipe): (&str, Vec<Arg>) = match op {
        Op::Noise2d | Op::Noise3d => {
            let d = if op == Op::Noise2d { 2 } else { 3 };
            let mut r = amp;
            r.push(Arg::F(1, 0));
            r.extend((0..d).map(|i| Arg::F(2, i)));
            (if d == 2 { "noise2d" } else { "noise3d" }, r)
        }
        Op::Fractal2d | Op::Fractal3d => {
            let d = if op == Op::Fractal2d { 2 } else { 3 };
            let mut r = amp;
            r.extend([Arg::I(1), Arg::F(2, 0), Arg::F(3, 0)]);
            r.extend((0..d).map(|i| Arg::F(4, i)));
            (if d == 2 { "fractal2d" } else { "fractal3d" }, r)
        }
        Op::CellNoise2d => ("cellnoise2d", vec![Arg::F(0, 0), Arg::F(0, 1)]),
        Op::CellNoise3d => (
            "cellnoise3d",
            vec![Arg::F(0, 0), Arg::F(0, 1), Arg::F(0, 2)],
        ),
        _ => {
            let d = if op == Op::WorleyNoise2d { 2 } else { 3 };
            let mut r: Vec<Arg> = (0..d).map(|i| Arg::F(0, i)).collect();
            r.extend([Arg::F(1, 0), Arg::I(2)]);
            (
                if d == 2 {
                    "worleynoise2d"
                } else {
                    "worleynoise3d"
                },
                r,
            )
        }
    };
    let variant = if matches!(op, Op::CellNoise2d | Op::CellNoise3d) {
        "float"
    } else {
        variant
    };
    Ok((format!("mxr_{cat}_{variant}_f32"), recipe, n))
}

/// `c ? x : y`: [`scalar_select`] or [`vselect`].
type Select = fn(&mut FunctionBuilder, Value, Value, Value) -> Value;

/// `select` of scalars.
fn scalar_select(b: &mut FunctionBuilder, c: Value, x: Value, y: Value) -> Value {
    b.ins().select(c, x, y)
}

fn err(msg: impl Into<String>) -> CodegenError {
    CodegenError {
        message: msg.into(),
    }
}

/// The word layout of a value of type `ty`.
fn kind_of(ty: &Type) -> Kind {
    Kind::of_result(ty)
}

/// Words of the frame's buffer for packed float arguments (the largest texture entry's).
const ARG_WORDS: usize = mxjit_runtime::texture::node::HEXTILED_NORMAL_ARGS;
/// Words of the frame's result buffer (the largest runtime entry's result).
const OUT_WORDS: usize = 16;

/// The target ISA for `opt`, with the verifier on in debug builds.
fn isa(
    opt: OptLevel,
) -> Result<std::sync::Arc<dyn cranelift_codegen::isa::TargetIsa>, CodegenError> {
    let mut flags = settings::builder();
    let level = match opt {
        OptLevel::None => "none",
        OptLevel::Speed | OptLevel::Fast => "speed",
    };
    let verifier = if cfg!(debug_assertions) {
        "true"
    } else {
        "false"
    };
    for (k, v) in [("opt_level", level), ("enable_verifier", verifier)] {
        flags.set(k, v).map_err(|e| err(e.to_string()))?;
    }
    let host = cranelift_native::builder().map_err(|e| err(e.to_string()))?;
    let builder = match super::current_isa() {
        super::Isa::Host => host,
        // The target's default flags: no optional feature.
        super::Isa::Baseline => {
            cranelift_codegen::isa::lookup(host.triple().clone()).map_err(|e| err(e.to_string()))?
        }
    };
    builder
        .finish(settings::Flags::new(flags))
        .map_err(|e| err(e.to_string()))
}

/// A module with every runtime symbol registered.
fn new_module(opt: OptLevel) -> Result<JITModule, CodegenError> {
    let mut jb = JITBuilder::with_isa(isa(opt)?, cranelift_module::default_libcall_names());
    for s in mxjit_runtime::SYMBOLS {
        jb.symbol(s.name, s.addr);
    }
    Ok(JITModule::new(jb))
}

/// A lowered function: its CLIF, its sites and the names of the functions it imports.
struct Lowered {
    ctx: cranelift_codegen::Context,
    lowered: Vec<(Op, crate::registry::Lowering)>,
    imports: Vec<(cranelift_codegen::ir::FuncRef, &'static str)>,
    /// The context words and properties the function reads.
    reads: ContextReads,
}

/// Lowers `graph` into the CLIF of `extern "C" fn(ctx: *const ShadingContext, params: *const
/// u32, out: *mut u32, sites: *const Site)` that writes every output's words at its slot;
/// `param_offsets` gives each parameter's first word. Returns the function and its sites
/// (indexed by the code through `sites`).
// (The graph's layout, its bindings and the two mode switches are all the lowering needs.)
#[allow(clippy::too_many_arguments)]
fn lower(
    module: &mut JITModule,
    graph: &Graph,
    slots: &[OutputSlot],
    param_offsets: &[usize],
    layout: &ContextLayout,
    textures: &Bindings,
    fast: bool,
    batch: bool,
    sites: &mut Sites,
    mut part: Option<Part<'_>>,
) -> Result<Lowered, CodegenError> {
    let ptr = module.target_config().pointer_type();
    // A part of a large graph also receives the buffer of values crossing parts.
    let mut ctx = pointer_function(module, if part.is_some() { 5 } else { 4 });
    let mut fbc = FunctionBuilderContext::new();
    let mut b = FunctionBuilder::new(&mut ctx.func, &mut fbc);
    let p = enter(&mut b);
    let slot = |b: &mut FunctionBuilder, words: usize| {
        b.create_sized_stack_slot(StackSlotData::new(
            StackSlotKind::ExplicitSlot,
            (words * 4) as u32,
            2,
        ))
    };
    let arg_slot = slot(&mut b, ARG_WORDS);
    let out_slot = slot(&mut b, OUT_WORDS);
    let frontend = module.isa().frontend_config();
    let wide = wide_ops(module.isa());
    // The batch function's arguments are arrays of four context and four result pointers.
    let (ctx_ptrs, out_ptrs): (Vec<Value>, Vec<Value>) = if batch {
        let load = |b: &mut FunctionBuilder, base: Value, k: usize| {
            b.ins().load(
                ptr,
                MemFlagsData::trusted(),
                base,
                (k * ptr.bytes() as usize) as i32,
            )
        };
        (
            (0..4).map(|k| load(&mut b, p[0], k)).collect(),
            (0..4).map(|k| load(&mut b, p[2], k)).collect(),
        )
    } else {
        (vec![p[0]], vec![p[2]])
    };
    let mut fx = FunctionCx {
        b,
        module,
        imports: Default::default(),
        graph,
        vals: Vec::with_capacity(graph.nodes.len()),
        ctx_ptr: ctx_ptrs[0],
        params_ptr: p[1],
        sites_ptr: p[3],
        param_offsets,
        layout,
        sites,
        node_tex: None,
        lowered: vec![],
        entry: None,
        textures,
        arg_slot,
        out_slot,
        fast,
        wide,
        batch,
        ctx_ptrs,
        ctx_array: p[0],
        reads: ContextReads::default(),
    };
    // Fast mode on vectors: approximated nodes of one function at one depth are lowered
    // together, four lanes per vector ([`FunctionCx::lower_approx_group`]), in an order by
    // depth that makes them adjacent. Every other mode lowers in node order.
    let n = graph.nodes.len();
    let plan = if fast && wide && !batch && part.is_none() {
        ApproxPlan::of(graph)
    } else {
        None
    };
    let order: Vec<usize> = match (&plan, &part) {
        (Some(p), _) => p.order.clone(),
        (None, Some(pt)) => (pt.start..pt.end).collect(),
        (None, None) => (0..n).collect(),
    };
    let buf = part.as_ref().map(|_| p[4]);
    fx.vals = vec![Lanes::Null; n];
    let mut done = vec![false; n];
    for (pos, &i) in order.iter().enumerate() {
        if done[i] {
            continue;
        }
        if let (Some(pt), Some(buf)) = (part.as_mut(), buf) {
            for &a in graph.nodes[i].expr.args() {
                pt.load(&mut fx, buf, a.0 as usize);
            }
        }
        fx.b.set_srcloc(cranelift_codegen::ir::SourceLoc::new(i as u32));
        if let Some(p) = &plan {
            if let Some(op) = p.kind[i] {
                let group: Vec<usize> = order[pos..]
                    .iter()
                    .copied()
                    .take_while(|&j| p.depth[j] == p.depth[i])
                    .filter(|&j| !done[j] && p.kind[j] == Some(op))
                    .collect();
                let vs = fx.lower_approx_group(op, &group)?;
                for (j, v) in group.into_iter().zip(vs) {
                    fx.vals[j] = v;
                    done[j] = true;
                }
                continue;
            }
        }
        fx.vals[i] = fx.lower_node(Handle(i as u32))?;
        done[i] = true;
        if let (Some(pt), Some(buf)) = (part.as_mut(), buf) {
            pt.store(&mut fx, buf, i);
        }
    }
    fx.b.set_srcloc(cranelift_codegen::ir::SourceLoc::default());
    // Only the last part of a large graph writes the outputs.
    let write_outputs = match part.as_mut() {
        Some(pt) if pt.end < n => false,
        Some(pt) => {
            if let Some(buf) = buf {
                for o in &graph.outputs {
                    pt.load(&mut fx, buf, o.value.0 as usize);
                }
            }
            true
        }
        None => true,
    };
    // The batch function stores each point's words at its own result pointer.
    let points = if write_outputs { out_ptrs.len() } else { 0 };
    for (point, &out_ptr) in out_ptrs.iter().take(points).enumerate() {
        for (o, slot) in graph.outputs.iter().zip(slots) {
            let v = fx.vals[o.value.0 as usize].clone();
            let v = if points > 1 { fx.lane_of(&v, point) } else { v };
            let words = fx.words(&v);
            for k in 0..slot.lanes {
                let off = ((slot.offset + k) * 4) as i32;
                let w = match words.get(k) {
                    Some(w) => *w,
                    None => fx.b.ins().iconst(types::I32, 0),
                };
                fx.b.ins().store(MemFlagsData::trusted(), w, out_ptr, off);
            }
        }
    }
    fx.b.ins().return_(&[]);
    let imports = fx.imports.iter().map(|(n, f)| (*f, *n)).collect();
    fx.b.finalize(frontend);
    let lowered = std::mem::take(&mut fx.lowered);
    let reads = fx.reads;
    Ok(Lowered {
        ctx,
        lowered,
        imports,
        reads,
    })
}

/// Graphs of more nodes than this are compiled as several functions ([`Part`]).
const PART_NODES: usize = 4096;
/// The nodes of one part, about.
const PART_SIZE: usize = 1024;

/// How a value crossing parts was lowered: its lanes' kind and each word's CLIF type (or a
/// compile-time string, which needs no buffer).
#[derive(Clone)]
enum Crossing {
    Words(u8, Vec<types::Type>, usize),
    Str(String),
}

/// The values that cross the parts of a large graph: per node, where its words are in the
/// buffer the parts share (16 bytes a word, a frame slot of the calling function).
struct Boundary {
    /// Per node: the last node that uses it (`usize::MAX` for an output).
    last_use: Vec<usize>,
    crossing: Vec<Option<Crossing>>,
    /// Bytes used.
    size: usize,
}

impl Boundary {
    fn new(graph: &Graph) -> Boundary {
        let n = graph.nodes.len();
        let mut last_use = vec![0; n];
        for (i, node) in graph.nodes.iter().enumerate() {
            for a in node.expr.args() {
                let j = a.0 as usize;
                last_use[j] = last_use[j].max(i);
            }
        }
        for o in &graph.outputs {
            last_use[o.value.0 as usize] = usize::MAX;
        }
        Boundary {
            last_use,
            crossing: vec![None; n],
            size: 0,
        }
    }
}

/// Nodes `start..end` of a graph of more than [`PART_NODES`] nodes, lowered as a function of
/// their own: `fn(ctx, params, out, sites, buf)`. Cranelift's register allocator takes
/// superlinear time in the size of one function (a 100k-node random graph took 47 ms per
/// 1k nodes against 21 at 1k), so [`compile`] calls the parts in order from a small
/// function of the usual signature. A value a later part uses is stored to `buf` when it is
/// computed and loaded where a later part first uses it; the last part writes the
/// outputs. The values, and so the results, are the same.
struct Part<'b> {
    start: usize,
    end: usize,
    boundary: &'b mut Boundary,
}

impl Part<'_> {
    /// After node `i` is lowered: stores its words to `buf` if a later part uses it.
    fn store(&mut self, fx: &mut FunctionCx, buf: Value, i: usize) {
        if self.boundary.last_use[i] < self.end {
            return;
        }
        let (tag, words) = match &fx.vals[i] {
            Lanes::F(l) => (0, l.clone()),
            Lanes::Shader(l) => (1, l.clone()),
            Lanes::I(v) => (2, vec![*v]),
            Lanes::B(v) => (3, vec![*v]),
            Lanes::Str(t) => {
                self.boundary.crossing[i] = Some(Crossing::Str(t.clone()));
                return;
            }
            Lanes::Null => return,
        };
        let at = self.boundary.size;
        let mut tys = Vec::with_capacity(words.len());
        for (k, w) in words.iter().enumerate() {
            tys.push(fx.b.func.dfg.value_type(*w));
            fx.b.ins()
                .store(MemFlagsData::trusted(), *w, buf, (at + 16 * k) as i32);
        }
        self.boundary.size += 16 * words.len();
        self.boundary.crossing[i] = Some(Crossing::Words(tag, tys, at));
    }

    /// Before node `j` of an earlier part is used here: loads its words from `buf` (once
    /// per part).
    fn load(&mut self, fx: &mut FunctionCx, buf: Value, j: usize) {
        if j >= self.start || !matches!(fx.vals[j], Lanes::Null) {
            return;
        }
        fx.vals[j] = match &self.boundary.crossing[j] {
            Some(Crossing::Str(t)) => Lanes::Str(t.clone()),
            Some(Crossing::Words(tag, tys, at)) => {
                let w: Vec<Value> = tys
                    .iter()
                    .enumerate()
                    .map(|(k, ty)| {
                        fx.b.ins()
                            .load(*ty, MemFlagsData::trusted(), buf, (at + 16 * k) as i32)
                    })
                    .collect();
                match tag {
                    0 => Lanes::F(w),
                    1 => Lanes::Shader(w),
                    2 => Lanes::I(w[0]),
                    _ => Lanes::B(w[0]),
                }
            }
            None => Lanes::Null,
        };
    }
}

/// The parts of `graph` ([`Part`]): `None` for a graph of at most [`PART_NODES`] nodes,
/// else consecutive ranges of about [`PART_SIZE`] nodes.
fn parts_of(graph: &Graph) -> Option<Vec<(usize, usize)>> {
    let n = graph.nodes.len();
    if n <= PART_NODES {
        return None;
    }
    let k = n.div_ceil(PART_SIZE);
    let size = n.div_ceil(k);
    Some(
        (0..k)
            .map(|p| (p * size, ((p + 1) * size).min(n)))
            .collect(),
    )
}

/// A context for a function of `n` pointer parameters and no results (the graph
/// functions' signatures).
fn pointer_function(module: &JITModule, n: usize) -> cranelift_codegen::Context {
    let ptr = module.target_config().pointer_type();
    let mut ctx = module.make_context();
    ctx.func.signature.params = vec![AbiParam::new(ptr); n];
    ctx
}

/// Creates the entry block of the function `b` builds, with its parameters, switches to
/// it and returns the parameters.
fn enter(b: &mut FunctionBuilder) -> Vec<Value> {
    let block = b.create_block();
    b.append_block_params_for_function_params(block);
    b.switch_to_block(block);
    b.seal_block(block);
    b.block_params(block).to_vec()
}

/// Declares the function of `ctx` as `name` in `module`, compiles it and clears `ctx`.
fn define_function(
    module: &mut JITModule,
    name: &str,
    linkage: Linkage,
    ctx: &mut cranelift_codegen::Context,
) -> Result<cranelift_module::FuncId, CodegenError> {
    let id = module
        .declare_function(name, linkage, &ctx.func.signature)
        .map_err(|e| err(e.to_string()))?;
    module
        .define_function(id, ctx)
        .map_err(|e| err(format!("{e:?}")))?;
    module.clear_context(ctx);
    Ok(id)
}

/// Compiles `graph` (see [`lower`]) into native code.
pub(super) fn compile(
    graph: &Graph,
    slots: &[OutputSlot],
    param_offsets: &[usize],
    layout: &ContextLayout,
    opt: OptLevel,
    textures: &Bindings,
) -> Result<Code, CodegenError> {
    let mut module = new_module(opt)?;
    let mut sites = Sites::default();
    let fast = opt == OptLevel::Fast;
    let parts = parts_of(graph);
    let define = |module: &mut JITModule,
                  sites: &mut Sites,
                  name: &str,
                  batch: bool|
     -> Result<_, CodegenError> {
        let mut lower_part = |module: &mut JITModule, part: Option<Part<'_>>| {
            lower(
                module,
                graph,
                slots,
                param_offsets,
                layout,
                textures,
                fast,
                batch,
                sites,
                part,
            )
        };
        let Some(parts) = &parts else {
            let mut l = lower_part(module, None)?;
            let id = define_function(module, name, Linkage::Export, &mut l.ctx)?;
            return Ok((id, l.lowered, l.reads));
        };
        // A large graph: each part its own function, then one that calls them in order.
        let mut boundary = Boundary::new(graph);
        let (mut lowered, mut reads, mut ids) = (vec![], ContextReads::default(), vec![]);
        for (k, &(start, end)) in parts.iter().enumerate() {
            let part = Part {
                start,
                end,
                boundary: &mut boundary,
            };
            let mut l = lower_part(module, Some(part))?;
            let part_name = format!("{name}_part{k}");
            ids.push(define_function(
                module,
                &part_name,
                Linkage::Local,
                &mut l.ctx,
            )?);
            lowered.extend(l.lowered);
            reads = reads.union(l.reads);
        }
        let ptr = module.target_config().pointer_type();
        let mut ctx = pointer_function(module, 4);
        let mut fbc = FunctionBuilderContext::new();
        let mut b = FunctionBuilder::new(&mut ctx.func, &mut fbc);
        let mut args = enter(&mut b);
        let buf = b.create_sized_stack_slot(StackSlotData::new(
            StackSlotKind::ExplicitSlot,
            boundary.size.max(16) as u32,
            4,
        ));
        args.push(b.ins().stack_addr(ptr, buf, 0));
        for id in ids {
            let f = module.declare_func_in_func(id, b.func);
            b.ins().call(f, &args);
        }
        b.ins().return_(&[]);
        b.finalize(module.isa().frontend_config());
        let id = define_function(module, name, Linkage::Export, &mut ctx)?;
        Ok((id, lowered, reads))
    };
    let (id, lowered, mut reads) = define(&mut module, &mut sites, "mxjit_graph", false)?;
    // The batch function, on every ISA: without SSE4.1 and FMA (the x86-64 baseline)
    // Cranelift rounds and fuses vectors through libm per lane, the same bits.
    let (id4, _, reads4) = define(&mut module, &mut sites, "mxjit_graph4", true)?;
    reads = reads.union(reads4);
    module
        .finalize_definitions()
        .map_err(|e| err(e.to_string()))?;
    let entry = module.get_finalized_function(id);
    let entry4 = module.get_finalized_function(id4);
    Ok(Code {
        module: Some(module),
        entry,
        entry4,
        sites,
        lowered,
        reads,
    })
}

/// The CLIF of `graph` as [`compile`] hands it to Cranelift (before Cranelift's own
/// optimisation), with a comment naming the IR node before each node's instructions.
pub(super) fn clif_text(
    graph: &Graph,
    slots: &[OutputSlot],
    param_offsets: &[usize],
    layout: &ContextLayout,
    batch: bool,
) -> Result<String, CodegenError> {
    let mut module = new_module(OptLevel::None)?;
    // Bindings only reach the sites' data, never the code: none are needed for the text.
    let l = lower(
        &mut module,
        graph,
        slots,
        param_offsets,
        layout,
        &Bindings::default(),
        false,
        batch,
        &mut Sites::default(),
        None,
    )?;
    let mut w = NodeComments {
        graph,
        last: std::cell::Cell::new(None),
    };
    let mut text = String::new();
    cranelift_codegen::write::decorate_function(&mut w, &mut text, &l.ctx.func)
        .map_err(|e| err(e.to_string()))?;
    // Name the imported functions (the module numbers them).
    let mut out = String::with_capacity(text.len());
    for line in text.lines() {
        out.push_str(line);
        let name = l
            .imports
            .iter()
            .find(|(f, _)| line.trim_start().strip_prefix(&format!("{f} = ")).is_some());
        if let Some((_, n)) = name {
            out.push_str("  ; ");
            out.push_str(n);
        }
        out.push('\n');
    }
    Ok(out)
}

/// Writes `; %N name (op)` before the first instruction of each IR node (its source
/// location is the node's index).
struct NodeComments<'g> {
    graph: &'g Graph,
    last: std::cell::Cell<Option<u32>>,
}

impl cranelift_codegen::write::FuncWriter for NodeComments<'_> {
    fn write_block_header(
        &mut self,
        w: &mut dyn std::fmt::Write,
        func: &cranelift_codegen::ir::Function,
        block: cranelift_codegen::ir::Block,
        indent: usize,
    ) -> std::fmt::Result {
        // Source locations carry node indices; they are shown as comments, so no column
        // for them.
        let _ = indent;
        cranelift_codegen::write::PlainWriter.write_block_header(w, func, block, 4)
    }

    fn write_instruction(
        &mut self,
        w: &mut dyn std::fmt::Write,
        func: &cranelift_codegen::ir::Function,
        aliases: &cranelift_codegen::entity::SecondaryMap<Value, Vec<Value>>,
        inst: cranelift_codegen::ir::Inst,
        indent: usize,
    ) -> std::fmt::Result {
        let _ = indent;
        let indent = 4;
        let loc = func.srcloc(inst);
        if !loc.is_default() && self.last.get() != Some(loc.bits()) {
            self.last.set(Some(loc.bits()));
            if let Some(n) = self.graph.nodes.get(loc.bits() as usize) {
                let what = match &n.expr {
                    Expr::Op { op, .. } => op.name().to_string(),
                    Expr::Const(_) => "const".into(),
                    Expr::Param(_) => "param".into(),
                    Expr::Geom(_) => "geom".into(),
                    _ => "".into(),
                };
                writeln!(w, "{:indent$}; %{} {} ({what})", "", loc.bits(), n.name)?;
            }
        }
        // The plain writer, without the `@srcloc` prefix the comment replaces.
        let mut line = String::new();
        cranelift_codegen::write::PlainWriter
            .write_instruction(&mut line, func, aliases, inst, indent)?;
        match line.trim_start().strip_prefix('@') {
            Some(rest) => {
                let rest = rest.split_once(char::is_whitespace).map_or("", |r| r.1);
                write!(w, "{:indent$}{}", "", rest.trim_start())
            }
            None => w.write_str(&line),
        }
    }
}

impl<'a, 'b> FunctionCx<'a, 'b> {
    /// The function `name` (registered with the module), imported into this function once.
    fn import(
        &mut self,
        name: &'static str,
        params: &[types::Type],
        returns: &[types::Type],
    ) -> Result<cranelift_codegen::ir::FuncRef, CodegenError> {
        if let Some(f) = self.imports.get(name) {
            return Ok(*f);
        }
        let mut sig = self.module.make_signature();
        sig.params = params.iter().map(|t| AbiParam::new(*t)).collect();
        sig.returns = returns.iter().map(|t| AbiParam::new(*t)).collect();
        let id = self
            .module
            .declare_function(name, Linkage::Import, &sig)
            .map_err(|e| err(e.to_string()))?;
        let f = self.module.declare_func_in_func(id, self.b.func);
        self.imports.insert(name, f);
        Ok(f)
    }

    /// Calls the runtime entry `name` (from the runtime's symbol table) with `args`; returns
    /// its results.
    fn lib_call(&mut self, name: &str, args: &[Value]) -> Result<Vec<Value>, CodegenError> {
        let sym = mxjit_runtime::lookup(name)
            .ok_or_else(|| err(format!("runtime symbol {name} does not exist")))?;
        let ptr = self.module.target_config().pointer_type();
        let abi = |t: &mxjit_runtime::AbiType| match t {
            mxjit_runtime::AbiType::F32 => types::F32,
            mxjit_runtime::AbiType::F64 => types::F64,
            mxjit_runtime::AbiType::I32 => types::I32,
            mxjit_runtime::AbiType::I64 => types::I64,
            mxjit_runtime::AbiType::Ptr => ptr,
        };
        let params: Vec<types::Type> = sym.params.iter().map(abi).collect();
        let returns: Vec<types::Type> = sym.returns.iter().map(abi).collect();
        let fref = self.import(sym.name, &params, &returns)?;
        let call = self.b.ins().call(fref, args);
        Ok(self.b.inst_results(call).to_vec())
    }

    fn f32const(&mut self, x: f32) -> Value {
        self.b.ins().f32const(x)
    }

    fn load_f32(&mut self, base: Value, offset: usize) -> Value {
        self.b
            .ins()
            .load(types::F32, MemFlagsData::trusted(), base, offset as i32)
    }

    /// The context word at byte `offset` of `ctx` (a shading context), recorded in
    /// [`FunctionCx::reads`]: every read of a context field goes through here.
    fn ctx_load(&mut self, ctx: Value, offset: usize) -> Value {
        self.reads.insert(offset);
        self.load_f32(ctx, offset)
    }

    fn arg(&self, h: Handle) -> &Lanes {
        &self.vals[h.0 as usize]
    }

    /// A value as output words: f32 lanes, i32 bits, a boolean as 1.0 or 0.0, a shader's six
    /// lanes; strings and no value give none.
    fn words(&mut self, v: &Lanes) -> Vec<Value> {
        match v {
            Lanes::F(l) | Lanes::Shader(l) => l.clone(),
            Lanes::I(i) => vec![*i],
            Lanes::B(b) => {
                let one = self.f32const(1.0);
                let zero = self.f32const(0.0);
                vec![self.b.ins().select(*b, one, zero)]
            }
            Lanes::Str(_) | Lanes::Null => vec![],
        }
    }

    /// Loads a value of layout `kind` from word `off` of `base + 0`.
    fn load_words(&mut self, kind: &Kind, base: Value, off: usize) -> Lanes {
        let f = |fx: &mut Self, k: usize| fx.load_f32(base, (off + k) * 4);
        match kind {
            Kind::F(n) => Lanes::F((0..*n as usize).map(|k| f(self, k)).collect()),
            Kind::Shader => Lanes::Shader((0..6).map(|k| f(self, k)).collect()),
            Kind::I => Lanes::I(self.b.ins().load(
                types::I32,
                MemFlagsData::trusted(),
                base,
                (off * 4) as i32,
            )),
            Kind::B => {
                let w =
                    self.b
                        .ins()
                        .load(types::I32, MemFlagsData::trusted(), base, (off * 4) as i32);
                Lanes::B(self.b.ins().icmp_imm_u(IntCC::NotEqual, w, 0))
            }
            Kind::S(s) => Lanes::Str(s.clone()),
            Kind::Null => Lanes::Null,
        }
    }

    /// `v` splatted to a vector in the batch function (a condition as an i32 mask), else
    /// `v`.
    fn splat_if_batch(&mut self, v: Value) -> Value {
        if !self.batch {
            return v;
        }
        // Constants become vector constants (loaded from the constant pool, no shuffle).
        let ty = self.b.func.dfg.value_type(v);
        let bits = match ty {
            types::F32 => known_f32(&self.b, v).map(f32::to_bits),
            types::I32 => known_i32(&self.b, v).map(|x| x as u32),
            _ => None,
        };
        if let Some(bits) = bits {
            let vty = if ty == types::F32 {
                types::F32X4
            } else {
                types::I32X4
            };
            let data: Vec<u8> = (0..4).flat_map(|_| bits.to_le_bytes()).collect();
            let h = self.b.func.dfg.constants.insert(data.into());
            return self.b.ins().vconst(vty, h);
        }
        match ty {
            types::F32 => self.b.ins().splat(types::F32X4, v),
            types::I8 => {
                let m = self.b.ins().bmask(types::I32, v);
                self.b.ins().splat(types::I32X4, m)
            }
            _ => self.b.ins().splat(types::I32X4, v),
        }
    }

    /// The vector of four points' scalars (f32 lanes, i32 integers, i8 conditions as i32
    /// masks).
    fn gather(&mut self, l: [Value; 4]) -> Value {
        let ty = self.b.func.dfg.value_type(l[0]);
        let (vty, l) = match ty {
            types::F32 => (types::F32X4, l),
            types::I8 => (types::I32X4, l.map(|v| self.b.ins().bmask(types::I32, v))),
            _ => (types::I32X4, l),
        };
        let mut v = self.b.ins().scalar_to_vector(vty, l[0]);
        for (k, x) in l.iter().enumerate().skip(1) {
            v = self.b.ins().insertlane(v, *x, k as u8);
        }
        v
    }

    /// A scalar value as the batch function's (every point the same).
    fn broadcast(&mut self, v: Lanes) -> Lanes {
        match v {
            Lanes::F(l) => Lanes::F(l.into_iter().map(|x| self.splat_if_batch(x)).collect()),
            Lanes::Shader(l) => {
                Lanes::Shader(l.into_iter().map(|x| self.splat_if_batch(x)).collect())
            }
            Lanes::I(x) => Lanes::I(self.splat_if_batch(x)),
            Lanes::B(x) => Lanes::B(self.splat_if_batch(x)),
            other => other,
        }
    }

    /// Point `k`'s scalar value of a batch value.
    fn lane_of(&mut self, v: &Lanes, k: usize) -> Lanes {
        let k = k as u8;
        match v {
            Lanes::F(l) => Lanes::F(l.iter().map(|x| self.b.ins().extractlane(*x, k)).collect()),
            Lanes::Shader(l) => {
                Lanes::Shader(l.iter().map(|x| self.b.ins().extractlane(*x, k)).collect())
            }
            Lanes::I(x) => Lanes::I(self.b.ins().extractlane(*x, k)),
            Lanes::B(x) => {
                let m = self.b.ins().extractlane(*x, k);
                Lanes::B(self.b.ins().icmp_imm_u(IntCC::NotEqual, m, 0))
            }
            other => other.clone(),
        }
    }

    /// The batch value of four points' scalar values of one shape.
    fn gather_lanes(&mut self, l: [Lanes; 4]) -> Result<Lanes, CodegenError> {
        let pick =
            |l: &[Lanes; 4], f: &dyn Fn(&Lanes) -> Option<Vec<Value>>| -> Option<Vec<[Value; 4]>> {
                let v: Vec<Vec<Value>> = l.iter().map(f).collect::<Option<_>>()?;
                (0..v[0].len())
                    .map(|i| {
                        v.iter()
                            .all(|x| x.len() == v[0].len())
                            .then(|| core::array::from_fn(|k| v[k][i]))
                    })
                    .collect()
            };
        Ok(match &l[0] {
            Lanes::F(_) | Lanes::Shader(_) => {
                let shader = matches!(l[0], Lanes::Shader(_));
                let cols = pick(&l, &|x| match x {
                    Lanes::F(v) | Lanes::Shader(v) => Some(v.clone()),
                    _ => None,
                })
                .ok_or_else(|| err("batch: points of different shapes"))?;
                let v: Vec<Value> = cols.into_iter().map(|c| self.gather(c)).collect();
                if shader {
                    Lanes::Shader(v)
                } else {
                    Lanes::F(v)
                }
            }
            Lanes::I(_) | Lanes::B(_) => {
                let b = matches!(l[0], Lanes::B(_));
                let c = pick(&l, &|x| match x {
                    Lanes::I(v) | Lanes::B(v) => Some(vec![*v]),
                    _ => None,
                })
                .ok_or_else(|| err("batch: points of different shapes"))?;
                let v = self.gather(c[0]);
                if b {
                    Lanes::B(v)
                } else {
                    Lanes::I(v)
                }
            }
            other => other.clone(),
        })
    }

    /// Opens a loop over the batch function's four points (see [`LaneLoop`]): stores the
    /// vectors `args` in a frame slot, and returns the loop with the current point's lanes of
    /// them (f32, i32, or a boolean condition), loaded in the loop. While the loop is open
    /// the instructions are scalar and `ctx_ptr` is the current point's context.
    fn lane_loop_begin(&mut self, args: &[(Value, LaneKind)]) -> (LaneLoop, Vec<Value>) {
        let ptr = self.module.target_config().pointer_type();
        let args_slot = vector_slot(&mut self.b, args.len());
        for (i, (v, _)) in args.iter().enumerate() {
            self.b
                .ins()
                .stack_store(ptr, *v, args_slot, (16 * i) as i32);
        }
        let head = self.b.create_block();
        let k = self.b.append_block_param(head, types::I32);
        let exit = self.b.create_block();
        let zero = self.b.ins().iconst(types::I32, 0);
        self.b.ins().jump(head, &[zero.into()]);
        self.b.switch_to_block(head);
        let k_ptr = self.b.ins().uextend(ptr, k);
        // Lane k of the slot's vectors is 4k bytes in; context pointer k is 8k into the array.
        let lane_off = self.b.ins().ishl_imm_u(k_ptr, 2);
        let base = self.b.ins().stack_addr(ptr, args_slot, 0);
        let at = self.b.ins().iadd(base, lane_off);
        let flags = MemFlagsData::trusted();
        let lane: Vec<Value> = args
            .iter()
            .enumerate()
            .map(|(i, (_, kind))| {
                let off = (16 * i) as i32;
                match kind {
                    LaneKind::F => self.b.ins().load(types::F32, flags, at, off),
                    LaneKind::I => self.b.ins().load(types::I32, flags, at, off),
                    LaneKind::B => {
                        let m = self.b.ins().load(types::I32, flags, at, off);
                        self.b.ins().icmp_imm_u(IntCC::NotEqual, m, 0)
                    }
                }
            })
            .collect();
        let ctx_off = self.b.ins().imul_imm_u(k_ptr, ptr.bytes() as i64);
        let ctx_at = self.b.ins().iadd(self.ctx_array, ctx_off);
        let ctx = self.b.ins().load(ptr, flags, ctx_at, 0);
        let lp = LaneLoop {
            k,
            lane_off,
            exit,
            head,
            ctx: self.ctx_ptr,
        };
        self.batch = false;
        self.ctx_ptr = ctx;
        (lp, lane)
    }

    /// Closes the loop of [`FunctionCx::lane_loop_begin`]: stores the point's scalar
    /// `results` (f32, i32 or boolean conditions) as lane k of a frame slot, branches back
    /// for the next point, and after the fourth returns the results as vectors (f32x4,
    /// i32x4, i32x4 masks).
    fn lane_loop_end(&mut self, lp: LaneLoop, results: &[Value]) -> Vec<Value> {
        let ptr = self.module.target_config().pointer_type();
        let flags = MemFlagsData::trusted();
        let out_slot = vector_slot(&mut self.b, results.len());
        let base = self.b.ins().stack_addr(ptr, out_slot, 0);
        let at = self.b.ins().iadd(base, lp.lane_off);
        let mut tys = Vec::with_capacity(results.len());
        for (j, v) in results.iter().enumerate() {
            let (v, ty) = match self.b.func.dfg.value_type(*v) {
                types::F32 => (*v, types::F32X4),
                types::I8 => (self.b.ins().bmask(types::I32, *v), types::I32X4),
                _ => (*v, types::I32X4),
            };
            self.b.ins().store(flags, v, at, (16 * j) as i32);
            tys.push(ty);
        }
        let next = self.b.ins().iadd_imm_u(lp.k, 1);
        let more = self.b.ins().icmp_imm_u(IntCC::UnsignedLessThan, next, 4);
        self.b
            .ins()
            .brif(more, lp.head, &[next.into()], lp.exit, &[]);
        self.b.seal_block(lp.head);
        self.b.switch_to_block(lp.exit);
        self.b.seal_block(lp.exit);
        self.batch = true;
        self.ctx_ptr = lp.ctx;
        tys.into_iter()
            .enumerate()
            .map(|(j, ty)| self.b.ins().stack_load(ptr, ty, out_slot, (16 * j) as i32))
            .collect()
    }

    /// The values of `args` with their slots, to restore after lowering them lane by lane
    /// ([`FunctionCx::per_point`], [`FunctionCx::per_point_calls`]).
    fn saved_args(&self, args: &[Handle]) -> Vec<(usize, Lanes)> {
        args.iter()
            .map(|a| (a.0 as usize, self.vals[a.0 as usize].clone()))
            .collect()
    }

    /// [`FunctionCx::per_point`] for code that calls the runtime: in the batch function `f`
    /// is lowered once, in a loop over the four points ([`FunctionCx::lane_loop_begin`]),
    /// with the values of `args` as that point's lanes. One call site instead of four: less
    /// code to compile, and the values live across the calls are saved once.
    fn per_point_calls(
        &mut self,
        args: &[Handle],
        mut f: impl FnMut(&mut Self) -> Result<Lanes, CodegenError>,
    ) -> Result<Lanes, CodegenError> {
        if !self.batch {
            return f(self);
        }
        let saved = self.saved_args(args);
        // The arguments' vectors, flat, and where each value's lanes are among them.
        let mut flat: Vec<(Value, LaneKind)> = vec![];
        for (_, v) in &saved {
            match v {
                Lanes::F(l) | Lanes::Shader(l) => flat.extend(l.iter().map(|x| (*x, LaneKind::F))),
                Lanes::I(x) => flat.push((*x, LaneKind::I)),
                Lanes::B(x) => flat.push((*x, LaneKind::B)),
                _ => {}
            }
        }
        let (lp, lane) = self.lane_loop_begin(&flat);
        let mut next = lane.into_iter();
        let mut take = |n: usize| -> Vec<Value> { next.by_ref().take(n).collect() };
        for (i, v) in &saved {
            self.vals[*i] = match v {
                Lanes::F(l) => Lanes::F(take(l.len())),
                Lanes::Shader(l) => Lanes::Shader(take(l.len())),
                Lanes::I(_) => Lanes::I(take(1)[0]),
                Lanes::B(_) => Lanes::B(take(1)[0]),
                other => other.clone(),
            };
        }
        let r = f(self);
        // Close the loop whatever `f` gave, so that the builder is left consistent.
        let (shape, words): (Option<&Lanes>, Vec<Value>) = match &r {
            Ok(l @ (Lanes::F(v) | Lanes::Shader(v))) => (Some(l), v.clone()),
            Ok(l @ (Lanes::I(x) | Lanes::B(x))) => (Some(l), vec![*x]),
            _ => (None, vec![]),
        };
        let shape = shape.map(|l| match l {
            Lanes::F(_) => 0,
            Lanes::Shader(_) => 1,
            Lanes::I(_) => 2,
            _ => 3,
        });
        let vs = self.lane_loop_end(lp, &words);
        for (i, v) in saved {
            self.vals[i] = v;
        }
        let r = r?;
        Ok(match shape {
            Some(0) => Lanes::F(vs),
            Some(1) => Lanes::Shader(vs),
            Some(2) => Lanes::I(vs[0]),
            Some(3) => Lanes::B(vs[0]),
            _ => {
                return Err(err(format!(
                    "batch: a runtime call gave a value of no lanes ({r:?})"
                )))
            }
        })
    }

    /// In the batch function, lowers `f` once per point with the scalar instructions, that
    /// point's lanes of the values of `args` and that point's context, and gathers the
    /// results; otherwise lowers `f`.
    fn per_point(
        &mut self,
        args: &[Handle],
        mut f: impl FnMut(&mut Self) -> Result<Lanes, CodegenError>,
    ) -> Result<Lanes, CodegenError> {
        if !self.batch {
            return f(self);
        }
        let saved = self.saved_args(args);
        let ctx = self.ctx_ptr;
        let mut out: Vec<Lanes> = Vec::with_capacity(4);
        self.batch = false;
        for k in 0..4 {
            for (i, v) in &saved {
                self.vals[*i] = self.lane_of(v, k);
            }
            self.ctx_ptr = self.ctx_ptrs[k];
            let r = f(self);
            if r.is_err() {
                self.batch = true;
            }
            out.push(r?);
        }
        self.batch = true;
        self.ctx_ptr = ctx;
        for (i, v) in saved {
            self.vals[i] = v;
        }
        let l: [Lanes; 4] = out.try_into().map_err(|_| err("batch: four points"))?;
        self.gather_lanes(l)
    }

    /// Lane `i` of a float value; one-lane values broadcast (FA variants).
    fn lane(&self, v: &Lanes, i: usize) -> Value {
        match v {
            Lanes::F(l) if l.len() == 1 => l[0],
            Lanes::F(l) => l[i],
            _ => unreachable!("lane() of a non-float value is rejected by the caller"),
        }
    }

    fn lower_node(&mut self, h: Handle) -> Result<Lanes, CodegenError> {
        let node = &self.graph.nodes[h.0 as usize];
        let ty = node.ty.clone();
        match &node.expr {
            Expr::Const(v) => {
                let c = self.constant(v)?;
                Ok(self.broadcast(c))
            }
            Expr::Null => Ok(Lanes::Null),
            Expr::Param(i) => {
                let p = &self.graph.params[*i as usize];
                // Strings are fixed at build time; other parameters are read from the buffer.
                let kind = match &p.default {
                    MxValue::Str(_, s) => Kind::S(s.clone()),
                    _ => kind_of(&p.ty),
                };
                let base = self.param_offsets[*i as usize];
                let v = self.load_words(&kind, self.params_ptr, base);
                Ok(self.broadcast(v))
            }
            Expr::Geom(g) => {
                let g = g.clone();
                self.per_point(&[], |fx| Ok(fx.geom(&g, &ty)))
            }
            Expr::Op {
                op, args, output, ..
            } => {
                self.node_tex = self.textures.get(h.0 as usize).cloned();
                let v = self.native(*op, &ty, args, *output, &node.name);
                self.node_tex = None;
                v
            }
            // The host evaluates an opaque shader's inputs; the shader itself has no value.
            Expr::Opaque { .. } => Ok(Lanes::Null),
        }
    }

    /// Lowers the nodes of `group` (each approximated with `op` in fast mode; their
    /// arguments are lowered) together: every lane of every node is one site, the sites go
    /// four at a time through one vector evaluation of the op's `sem` function, guards
    /// included ([`FunctionCx::sem_on_vectors`]; lane k of the vectors holds site k). Each
    /// lane computes exactly what a node lowered alone computes.
    fn lower_approx_group(&mut self, op: Op, group: &[usize]) -> Result<Vec<Lanes>, CodegenError> {
        struct Site {
            node: usize,
            raw: Vec<Value>,
        }
        let mut sites = vec![];
        let mut lanes_of = vec![];
        for (gi, &j) in group.iter().enumerate() {
            let node = &self.graph.nodes[j];
            let n = node.ty.lanes().unwrap_or(1);
            let name = node.name.clone();
            let args: Vec<Lanes> = node
                .expr
                .args()
                .to_vec()
                .into_iter()
                .map(|a| self.floats_of(a, &name))
                .collect::<Result<_, _>>()?;
            lanes_of.push(n);
            for l in 0..n {
                let raw: Vec<Value> = args.iter().map(|a| self.lane(a, l)).collect();
                sites.push(Site { node: gi, raw });
            }
        }
        let mut results: Vec<Vec<Value>> =
            lanes_of.iter().map(|&n| Vec::with_capacity(n)).collect();
        for chunk in sites.chunks(4) {
            let arity = chunk[0].raw.len();
            let mut raw = Vec::with_capacity(arity);
            for a in 0..arity {
                let mut v = self.b.ins().scalar_to_vector(types::F32X4, chunk[0].raw[a]);
                for (k, site) in chunk.iter().enumerate().skip(1) {
                    v = self.b.ins().insertlane(v, site.raw[a], k as u8);
                }
                raw.push(v);
            }
            // The op's own `sem` function on the vectors, as the batch function evaluates it:
            // guards and approximation written once.
            let r = self.sem_on_vectors(op, &raw)?;
            for (k, site) in chunk.iter().enumerate() {
                let x = self.b.ins().extractlane(r, k as u8);
                results[site.node].push(x);
            }
        }
        Ok(results.into_iter().map(Lanes::F).collect())
    }

    /// The approximated math op `op` of one-lane float arguments held in f32x4 vectors
    /// (each lane its own site): [`crate::sem::math::eval`] through [`ClifSem`] in batch
    /// form, with fast mode's approximations.
    fn sem_on_vectors(&mut self, op: Op, raw: &[Value]) -> Result<Value, CodegenError> {
        use crate::sem::{Arg, Args, Val};
        let args: Vec<Arg<'_, ClifSem>> = raw
            .iter()
            .map(|v| Arg::F(core::slice::from_ref(v)))
            .collect();
        let batch = self.batch;
        self.batch = true;
        let mut o = ClifSem {
            cx: self,
            error: None,
            approx: true,
        };
        let out = crate::sem::math::eval(
            &mut o,
            op,
            &Type::Float,
            &Args {
                args: &args,
                output: 0,
            },
        );
        let out = match out {
            Some(Val::F(l)) if l.len() == 1 => Some(l[0]),
            _ => None,
        };
        o.cx.batch = batch;
        if let Some(e) = o.error.take() {
            return Err(e);
        }
        out.ok_or_else(|| err(format!("{}: no vector lowering", op.name())))
    }

    fn constant(&mut self, v: &MxValue) -> Result<Lanes, CodegenError> {
        Ok(match v {
            MxValue::Floats(_, l) => Lanes::F(l.iter().map(|x| self.f32const(*x)).collect()),
            MxValue::Integer(i) => Lanes::I(self.b.ins().iconst(types::I32, *i as i64)),
            MxValue::Boolean(b) => Lanes::B(self.b.ins().iconst(types::I8, *b as i64)),
            MxValue::Str(_, s) => Lanes::Str(s.clone()),
            _ => Lanes::Null,
        })
    }

    fn geom(&mut self, g: &Geom, ty: &Type) -> Lanes {
        let l = self.layout;
        let pick = |s: &Space, obj: usize, world: usize| match s {
            Space::World => world,
            _ => obj,
        };
        let (off, n) = match g {
            Geom::Position(s) => (pick(s, l.position_object, l.position_world), 3),
            Geom::Normal(s) => (pick(s, l.normal_object, l.normal_world), 3),
            Geom::Tangent(s, _) => (pick(s, l.tangent_object, l.tangent_world), 3),
            Geom::Bitangent(s, _) => (pick(s, l.bitangent_object, l.bitangent_world), 3),
            Geom::Texcoord(i) => {
                let i = (*i as usize).min(mxjit_runtime::context::MAX_TEXCOORDS - 1);
                (l.texcoord + i * 12, ty.lanes().unwrap_or(2).min(3))
            }
            Geom::GeomColor(i) => {
                let i = (*i as usize).min(mxjit_runtime::context::MAX_GEOMCOLORS - 1);
                (l.geomcolor + i * 16, ty.lanes().unwrap_or(3).min(4))
            }
            Geom::Frame => (l.frame, 1),
            Geom::Time => (l.time, 1),
            Geom::TexcoordDeriv(a) => {
                // (du, dv) of the footprint; a vector3 reads (du, dv, 0).
                let off = l.footprint + (*a as usize & 1) * 8;
                let ctx = self.ctx_ptr;
                let mut lanes: Vec<Value> =
                    (0..2).map(|k| self.ctx_load(ctx, off + k * 4)).collect();
                if ty.lanes() == Some(3) {
                    lanes.push(self.f32const(0.0));
                }
                return Lanes::F(lanes);
            }
            Geom::PositionDeriv(s, a) => {
                let w = matches!(s, Space::World) as usize;
                (l.position_derivs + (2 * w + (*a as usize & 1)) * 12, 3)
            }
        };
        // Sets past the context's arrays read as zeros, as the interpreter does.
        let out_of_range = match g {
            Geom::Texcoord(i) => *i as usize >= mxjit_runtime::context::MAX_TEXCOORDS,
            Geom::GeomColor(i) => *i as usize >= mxjit_runtime::context::MAX_GEOMCOLORS,
            _ => false,
        };
        let ctx = self.ctx_ptr;
        Lanes::F(
            (0..n)
                .map(|k| {
                    if out_of_range {
                        self.f32const(0.0)
                    } else {
                        self.ctx_load(ctx, off + k * 4)
                    }
                })
                .collect(),
        )
    }

    /// `geompropvalue`'s read of property `name` as a value of type `ty` through the
    /// runtime's `mxr_geomprop` entry: (found, the value; zeros when not found).
    fn geomprop(&mut self, name: &str, ty: &Type) -> Result<Option<(Value, Lanes)>, CodegenError> {
        let (kind, lanes) = match ty {
            Type::Integer => (1, 1),
            Type::Boolean => (2, 1),
            t => match t.lanes().filter(|&n| n <= 4) {
                Some(n) => (0, n),
                None => return Ok(None),
            },
        };
        let ptr = self.module.target_config().pointer_type();
        let k = self.sites.push(SiteData::Name(name.into()));
        let at = (k * std::mem::size_of::<Site>()) as i32;
        let sp = self.sites_ptr;
        let name_ptr = self.b.ins().load(ptr, MemFlagsData::trusted(), sp, at);
        let len = self
            .b
            .ins()
            .load(types::I64, MemFlagsData::trusted(), sp, at + 8);
        let kind_v = self.b.ins().iconst(types::I32, kind);
        let lanes_v = self.b.ins().iconst(types::I32, lanes as i64);
        let out = self.b.ins().stack_addr(ptr, self.out_slot, 0);
        let ctx = self.ctx_ptr;
        self.reads.geomprops = true;
        let found = self.lib_call("mxr_geomprop", &[ctx, name_ptr, len, kind_v, lanes_v, out])?[0];
        let found = self.b.ins().icmp_imm_u(IntCC::NotEqual, found, 0);
        let word = |fx: &mut Self| fx.b.ins().load(types::I32, MemFlagsData::trusted(), out, 0);
        let v = match kind {
            1 => Lanes::I(word(self)),
            2 => {
                let w = word(self);
                Lanes::B(self.b.ins().icmp_imm_u(IntCC::NotEqual, w, 0))
            }
            _ => Lanes::F((0..lanes).map(|k| self.load_f32(out, 4 * k)).collect()),
        };
        Ok(Some((found, v)))
    }

    fn floats_of(&self, h: Handle, name: &str) -> Result<Lanes, CodegenError> {
        match self.arg(h) {
            v @ Lanes::F(_) => Ok(v.clone()),
            _ => Err(err(format!(
                "{name}: a non-float argument is not compiled yet"
            ))),
        }
    }

    /// A family written in [`crate::sem`]: `f` gets the [`ClifSem`] instructions, the
    /// output's lane count and the arguments (float lanes, integers, booleans), as the
    /// interpreter's `sem_eval` gives them to [`crate::sem::Scalar`].
    fn sem_eval(
        &mut self,
        ty: &Type,
        args: &[Handle],
        name: &str,
        output: u32,
        approx: bool,
        f: impl for<'x> FnOnce(
            &mut ClifSem<'x, 'a, 'b>,
            usize,
            &crate::sem::Args<'_, ClifSem<'x, 'a, 'b>>,
        ) -> Option<crate::sem::Val<ClifSem<'x, 'a, 'b>>>,
    ) -> Result<Lanes, CodegenError> {
        use crate::sem::{Arg, Val};
        let n = ty.lanes().unwrap_or(1);
        let vals: Vec<Lanes> = args.iter().map(|a| self.arg(*a).clone()).collect();
        let mut o = ClifSem {
            cx: self,
            error: None,
            approx,
        };
        let mut sem_args = Vec::with_capacity(vals.len());
        for v in &vals {
            sem_args.push(match v {
                Lanes::F(l) => Arg::F(&l[..]),
                Lanes::I(i) => Arg::I(*i),
                Lanes::B(b) => Arg::B(*b),
                Lanes::Str(s) => Arg::S(s),
                Lanes::Shader(l) => Arg::F(&l[..]),
                Lanes::Null => Arg::Null,
            });
        }
        let out = f(
            &mut o,
            n,
            &crate::sem::Args {
                args: &sem_args,
                output,
            },
        );
        if let Some(e) = o.error {
            return Err(e);
        }
        match out {
            Some(Val::F(l)) if ty.is_shader() && l.len() == 6 => Ok(Lanes::Shader(l.into_vec())),
            Some(Val::F(l)) => Ok(Lanes::F(l.into_vec())),
            Some(Val::I(i)) => Ok(Lanes::I(i)),
            Some(Val::B(b)) => Ok(Lanes::B(b)),
            Some(Val::Null) => Ok(Lanes::Null),
            Some(Val::Arg(i)) => vals
                .get(i)
                .cloned()
                .ok_or_else(|| err(format!("{name}: no argument {i}"))),
            None => Err(err(format!("{name}: no value"))),
        }
    }

    /// In the batch function, the call of `op`'s four-point entry (`mxr_<node>_<variant>_x4`,
    /// [`mxjit_runtime::fast::x4`]; the noise nodes) where the runtime has one: the
    /// arguments' vectors in the scalar entry's order go to [`FunctionCx::wide_call`].
    /// `None` when not in the batch function or when there is no such entry (the op then
    /// runs per point).
    fn four_point_entry(
        &mut self,
        op: Op,
        ty: &Type,
        args: &[Handle],
    ) -> Result<Option<Lanes>, CodegenError> {
        if !self.batch {
            return Ok(None);
        }
        let (sym, recipe, n) = match op {
            op if is_noise_node(op) => noise_entry(op, ty)?,
            _ => return Ok(None),
        };
        let wide = format!("{}_x4", sym.strip_suffix("_f32").unwrap_or(&sym));
        let Some(entry) = mxjit_runtime::lookup(&wide) else {
            return Ok(None);
        };
        let mut vals = Vec::with_capacity(recipe.len());
        for r in &recipe {
            vals.push(match (r, self.arg(args[r.index()]).clone()) {
                (Arg::F(_, i), Lanes::F(l)) if l.len() == 1 || *i < l.len() => {
                    self.lane(&Lanes::F(l), *i)
                }
                (Arg::I(_), Lanes::I(v)) => v,
                _ => return Err(err(format!("{wide}: unexpected argument kinds"))),
            });
        }
        Ok(Some(Lanes::F(self.wide_call(entry.name, &vals, n)?)))
    }

    /// Calls the four-point entry `sym` (`mxjit_runtime::fast::x4`'s layout): the vectors
    /// `args` are stored in a frame slot in order, one call evaluates the four points, and
    /// its `n` result words are loaded as vectors.
    fn wide_call(
        &mut self,
        sym: &str,
        args: &[Value],
        n: usize,
    ) -> Result<Vec<Value>, CodegenError> {
        let entry = mxjit_runtime::lookup(sym)
            .ok_or_else(|| err(format!("runtime symbol {sym} does not exist")))?;
        let ptr = self.module.target_config().pointer_type();
        let in_slot = vector_slot(&mut self.b, args.len());
        for (w, v) in args.iter().enumerate() {
            self.b.ins().stack_store(ptr, *v, in_slot, (16 * w) as i32);
        }
        let out_slot = vector_slot(&mut self.b, n);
        let inp = self.b.ins().stack_addr(ptr, in_slot, 0);
        let out = self.b.ins().stack_addr(ptr, out_slot, 0);
        self.lib_call(entry.name, &[inp, out])?;
        self.entry = Some(entry.name);
        Ok((0..n)
            .map(|k| {
                self.b
                    .ins()
                    .stack_load(ptr, types::F32X4, out_slot, (16 * k) as i32)
            })
            .collect())
    }

    /// Calls the runtime node entry `sym` with the arguments `recipe` picks from `args`; a
    /// one-value result is returned, otherwise the entry writes `n` values through a final
    /// out pointer (the frame's result buffer).
    fn node_entry(
        &mut self,
        sym: &str,
        args: &[Handle],
        recipe: &[Arg],
        n: usize,
    ) -> Result<Lanes, CodegenError> {
        let mut vals = Vec::with_capacity(recipe.len() + 1);
        for r in recipe {
            vals.push(match (r, self.arg(args[r.index()]).clone()) {
                (Arg::F(_, i), Lanes::F(l)) if l.len() == 1 || *i < l.len() => {
                    self.lane(&Lanes::F(l), *i)
                }
                (Arg::I(_), Lanes::I(v)) => v,
                (Arg::B(_), Lanes::B(v)) => self.b.ins().uextend(types::I32, v),
                _ => return Err(err(format!("{sym}: unexpected argument kinds"))),
            });
        }
        let entry = mxjit_runtime::lookup(sym)
            .ok_or_else(|| err(format!("runtime symbol {sym} does not exist")))?;
        self.entry = Some(entry.name);
        if entry.returns.is_empty() {
            let ptr = self.module.target_config().pointer_type();
            let out = self.b.ins().stack_addr(ptr, self.out_slot, 0);
            vals.push(out);
            self.lib_call(sym, &vals)?;
            Ok(Lanes::F(
                (0..n).map(|k| self.load_f32(out, k * 4)).collect(),
            ))
        } else {
            Ok(Lanes::F(self.lib_call(sym, &vals)?))
        }
    }

    /// The CLIF of `op`: its `sem` family's function through [`ClifSem`], or a call of the
    /// runtime's node entry. An op with neither is an error (never a silent fallback).
    fn native(
        &mut self,
        op: Op,
        ty: &Type,
        args: &[Handle],
        output: u32,
        name: &str,
    ) -> Result<Lanes, CodegenError> {
        use crate::registry::Lowering;
        use crate::sem;
        let approx = self.fast && approximated(op) && ty.lanes().is_some();
        let v = match op.info().lowering {
            Lowering::Native(f) => {
                let v = self.sem_eval(ty, args, name, output, approx, |o, _, a| {
                    sem::eval(o, op, ty, a)
                })?;
                self.lowered.push((op, Lowering::Native(f)));
                return Ok(v);
            }
            Lowering::Runtime(_) => match self.four_point_entry(op, ty, args)? {
                Some(v) => v,
                None => {
                    self.per_point_calls(args, |fx| fx.runtime_entry(op, ty, args, output, name))?
                }
            },
            Lowering::Expanded => {
                return Err(err(format!(
                    "{name}: {} is expanded by the IR builder and cannot be compiled",
                    op.name()
                )))
            }
        };
        let sym = self
            .entry
            .take()
            .ok_or_else(|| err(format!("{name}: {} called no runtime entry", op.name())))?;
        self.lowered.push((op, Lowering::Runtime(sym)));
        Ok(v)
    }

    /// The call of a `Runtime` op's node entry (the registry's stem, the variant's suffix).
    fn runtime_entry(
        &mut self,
        op: Op,
        ty: &Type,
        args: &[Handle],
        output: u32,
        name: &str,
    ) -> Result<Lanes, CodegenError> {
        match op {
            // The noise nodes call the runtime's node entries, the functions the interpreter
            // calls (one source of semantics), with the arguments in the entry's order.
            op if is_noise_node(op) => {
                let (sym, recipe, n) = noise_entry(op, ty)?;
                self.node_entry(&sym, args, &recipe, n)
            }
            // flake2d/flake3d call the runtime's node entry (the function the interpreter
            // calls), which writes id, rand, presence and flakenormal to the frame's result
            // buffer; the node's output picks one.
            Op::Flake2d | Op::Flake3d => {
                let d = if op == Op::Flake2d { 2 } else { 3 };
                let mut vals = Vec::with_capacity(19);
                for (k, lanes) in [(0, 1), (1, 1), (2, 1), (3, d), (4, 3), (5, 3), (6, 3)] {
                    let l = self.floats_of(args[k], name)?;
                    for i in 0..lanes {
                        vals.push(self.lane(&l, i));
                    }
                }
                let ptr = self.module.target_config().pointer_type();
                for off in [0, 4, 8, 12] {
                    vals.push(self.b.ins().stack_addr(ptr, self.out_slot, off));
                }
                let sym = format!("mxr_flake{d}d_f32");
                self.lib_call(&sym, &vals)?;
                self.entry = mxjit_runtime::lookup(&sym).map(|s| s.name);
                let base = self.b.ins().stack_addr(ptr, self.out_slot, 0);
                Ok(match output {
                    0 => Lanes::I(
                        self.b
                            .ins()
                            .load(types::I32, MemFlagsData::trusted(), base, 0),
                    ),
                    1 => Lanes::F(vec![self.load_f32(base, 4)]),
                    2 => Lanes::F(vec![self.load_f32(base, 8)]),
                    _ => Lanes::F((0..3).map(|k| self.load_f32(base, 12 + 4 * k)).collect()),
                })
            }
            Op::UnifiedNoise2d | Op::UnifiedNoise3d => {
                let d = if op == Op::UnifiedNoise2d { 2 } else { 3 };
                let mut recipe = vec![];
                for k in 0..3 {
                    recipe.extend((0..d).map(|i| Arg::F(k, i)));
                }
                recipe.extend([
                    Arg::F(3, 0),
                    Arg::F(4, 0),
                    Arg::F(5, 0),
                    Arg::B(6),
                    Arg::I(7),
                    Arg::F(8, 0),
                    Arg::F(9, 0),
                    Arg::I(10),
                    Arg::I(11),
                ]);
                self.node_entry(&format!("mxr_unifiednoise{d}d_f32"), args, &recipe, 1)
            }
            _ => Err(err(format!(
                "{name}: {} ({ty}) is not compiled yet",
                op.name()
            ))),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_baseline_isa_has_no_optional_feature() {
        let base =
            super::super::with_isa(super::super::Isa::Baseline, || isa(OptLevel::Fast)).unwrap();
        let host = isa(OptLevel::Fast).unwrap();
        if cfg!(target_arch = "x86_64") {
            let on = |i: &dyn cranelift_codegen::isa::TargetIsa, name: &str| {
                i.isa_flags()
                    .iter()
                    .any(|f| f.name == name && f.as_bool().unwrap_or(false))
            };
            for f in ["has_sse41", "has_avx", "has_fma"] {
                assert!(!on(&*base, f), "baseline {f}");
            }
            assert!(!wide_ops(&*base));
            let host_wide =
                std::is_x86_feature_detected!("sse4.1") && std::is_x86_feature_detected!("fma");
            assert_eq!(wide_ops(&*host), host_wide);
        }
    }
}
