//! Node semantics written once. Each op's computation is a generic function over [`Ops`],
//! the instructions it may use (IEEE arithmetic, compares, selects): the interpreter runs
//! it with [`Scalar`] on `f32` or `f64` lanes, and codegen emits the same instructions as
//! CLIF (`codegen::jit::ClifSem`), so the JIT's f32 code gives the interpreter's f32 bits by
//! construction, as `mxjit_runtime::approx::Ops` does for the fast approximations.
//!
//! The functions follow the reference GLSL's formulas in their operation order (no fused
//! multiply-add); a branch of the reference is a [`Ops::select`] of both sides, which is the
//! same value because the functions have no side effects and no operation traps (a division
//! by zero on the side not taken is an IEEE value, dropped by the select).
//!
//! Families written here: [`math`], [`linalg`], [`conditional`], [`channel`],
//! [`compositing`], [`adjust`], [`procedural`] (ramps, splits, shapes, random), [`shader`],
//! [`geometric`] and [`texture`]; which op belongs to which is its registry entry
//! (`crate::registry`). The noise and flake nodes are the runtime's functions, called by
//! the interpreter and, through their `abi.rs` entries, by the JIT; the random nodes are
//! [`procedural`]'s over the runtime's cell hash ([`Ops::cell_noise2`]). In the JIT's
//! batch function the same functions are emitted on f32x4 vectors of four points.

pub mod adjust;
pub mod channel;
pub mod compositing;
pub mod conditional;
pub mod geometric;
pub mod linalg;
pub mod math;
pub mod procedural;
pub mod shader;
pub mod texture;

use mxjit_runtime::real::{glsl_max, glsl_min};

use crate::ops::Op;
use crate::types::Type;

/// The node families written here.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Family {
    /// [`math`]
    Math,
    /// [`linalg`]
    Linalg,
    /// [`conditional`]
    Conditional,
    /// [`channel`]
    Channel,
    /// [`compositing`]
    Compositing,
    /// [`adjust`]
    Adjust,
    /// [`procedural`]
    Procedural,
    /// [`shader`]
    Shader,
    /// [`geometric`]
    Geometric,
    /// [`texture`]
    Texture,
}

/// The family written here that `op` belongs to (its registry entry,
/// [`crate::registry`]).
pub fn family(op: Op) -> Option<Family> {
    match op.info().lowering {
        crate::registry::Lowering::Native(f) => Some(f),
        _ => None,
    }
}

/// Evaluates `op` with output type `ty` through its family; `None` for an op of no
/// family, or arguments of the wrong kind.
///
/// A shader-typed result (`mix` and `convert` of shaders too) is [`shader::eval`]'s.
pub fn eval<O: Ops>(o: &mut O, op: Op, ty: &Type, a: &Args<'_, O>) -> Option<Val<O>> {
    // The pass-through nodes, of every type.
    if matches!(op, Op::Dot | Op::Constant) {
        return Some(Val::Arg(0));
    }
    if ty.is_shader() {
        return shader::eval(o, op, ty, a);
    }
    match family(op)? {
        Family::Math => math::eval(o, op, ty, a),
        Family::Linalg => linalg::eval(o, op, ty, a),
        Family::Conditional => conditional::eval(o, op, ty, a),
        Family::Channel => channel::eval(o, op, ty, a),
        Family::Compositing => compositing::eval(o, op, ty.lanes()?, a).map(Val::F),
        Family::Adjust => adjust::eval(o, op, ty.lanes()?, a).map(Val::F),
        Family::Procedural => procedural::eval(o, op, ty.lanes()?, a).map(Val::F),
        Family::Shader => shader::eval(o, op, ty, a),
        Family::Geometric => geometric::eval(o, op, ty, a),
        Family::Texture => texture::eval(o, op, ty, a),
    }
}
use mxjit_runtime::Real;

/// The instructions node semantics use.
pub trait Ops: Sized {
    /// A float lane.
    type F: Copy;
    /// A 32-bit integer.
    type I: Copy;
    /// A condition.
    type B: Copy;
    /// A float constant, rounded from `x` to the lane's precision (as `Real::lit`).
    fn c(&mut self, x: f64) -> Self::F;
    /// An integer constant.
    fn ic(&mut self, x: i32) -> Self::I;
    /// The value of `a` when it is known now (always in the interpreter; a constant in
    /// codegen): lets a function pick a lane at compile time instead of selecting among
    /// all, with the same result.
    fn known_int(&self, a: Self::I) -> Option<i32>;
    /// a + b.
    fn add(&mut self, a: Self::F, b: Self::F) -> Self::F;
    /// a - b.
    fn sub(&mut self, a: Self::F, b: Self::F) -> Self::F;
    /// a * b.
    fn mul(&mut self, a: Self::F, b: Self::F) -> Self::F;
    /// a / b (IEEE: a zero divisor gives an infinity or NaN).
    fn div(&mut self, a: Self::F, b: Self::F) -> Self::F;
    /// |a|.
    fn abs(&mut self, a: Self::F) -> Self::F;
    /// The IEEE square root (NaN below 0).
    fn sqrt(&mut self, a: Self::F) -> Self::F;
    /// Round down.
    fn floor(&mut self, a: Self::F) -> Self::F;
    /// `atan2(y, x)` (the runtime's libm function, `Real::atan2`).
    fn atan2(&mut self, y: Self::F, x: Self::F) -> Self::F;
    /// `x^y` (the runtime's libm function, `Real::powf`).
    fn pow(&mut self, x: Self::F, y: Self::F) -> Self::F;
    /// The runtime's `noise::cell_float2` (the `cellnoise2d` node): the hash of the cell
    /// of `p`, in `[0, 1]`.
    fn cell_noise2(&mut self, p: [Self::F; 2]) -> Self::F;
    /// GLSL `min` as llvmpipe computes it (IEEE minNum: the non-NaN operand).
    fn min(&mut self, a: Self::F, b: Self::F) -> Self::F;
    /// GLSL `max` as llvmpipe computes it (IEEE maxNum: the non-NaN operand).
    fn max(&mut self, a: Self::F, b: Self::F) -> Self::F;
    /// a < b (false with NaN).
    fn lt(&mut self, a: Self::F, b: Self::F) -> Self::B;
    /// a <= b (false with NaN).
    fn le(&mut self, a: Self::F, b: Self::F) -> Self::B;
    /// a > b (false with NaN).
    fn gt(&mut self, a: Self::F, b: Self::F) -> Self::B;
    /// a >= b (false with NaN).
    fn ge(&mut self, a: Self::F, b: Self::F) -> Self::B;
    /// a == b (false with NaN; -0 equals +0).
    fn eq(&mut self, a: Self::F, b: Self::F) -> Self::B;
    /// a is neither infinite nor NaN.
    fn finite(&mut self, a: Self::F) -> Self::B;
    /// Integer a == b.
    fn ieq(&mut self, a: Self::I, b: Self::I) -> Self::B;
    /// Integer a < b (signed).
    fn ilt(&mut self, a: Self::I, b: Self::I) -> Self::B;
    /// Integer a >= b (signed).
    fn ige(&mut self, a: Self::I, b: Self::I) -> Self::B;
    /// The integer as a float (rounded to nearest).
    fn to_float(&mut self, a: Self::I) -> Self::F;
    /// The float as an integer: towards zero, saturating, NaN giving 0 (Rust's `as`).
    fn to_int(&mut self, a: Self::F) -> Self::I;
    /// `c ? a : b` of integers.
    fn iselect(&mut self, c: Self::B, a: Self::I, b: Self::I) -> Self::I;
    /// Both.
    fn and(&mut self, a: Self::B, b: Self::B) -> Self::B;
    /// Not.
    fn not(&mut self, a: Self::B) -> Self::B;
    /// c ? a : b.
    fn select(&mut self, c: Self::B, a: Self::F, b: Self::F) -> Self::F;
    /// -a (flips the sign bit: -(+0) is -0).
    fn neg(&mut self, a: Self::F) -> Self::F;
    /// Round up.
    fn ceil(&mut self, a: Self::F) -> Self::F;
    /// Round towards zero.
    fn trunc(&mut self, a: Self::F) -> Self::F;
    /// Round to nearest, halves to even.
    fn round_even(&mut self, a: Self::F) -> Self::F;
    /// The value of `a` when it is known now (always in the interpreter; a constant in
    /// codegen), for choosing between formulas of equal value.
    fn known_f(&self, a: Self::F) -> Option<f64>;
    /// A transcendental function of the runtime (`Real::sin` and the others, libm); an
    /// op whose registry entry says "approximated" gets the fast mode's inline
    /// approximation (`mxjit_runtime::approx`) in codegen instead.
    fn func(&mut self, f: Func, a: Self::F) -> Self::F;
    /// `x^y` for `x > 0` (other `x` may give any value): the same function as
    /// [`Ops::pow`], whose approximation skips the sign of negative bases.
    fn pow_pos(&mut self, x: Self::F, y: Self::F) -> Self::F;
    /// Either.
    fn or(&mut self, a: Self::B, b: Self::B) -> Self::B;
    /// Exactly one.
    fn xor(&mut self, a: Self::B, b: Self::B) -> Self::B;
    /// `c ? a : b` of conditions.
    fn bselect(&mut self, c: Self::B, a: Self::B, b: Self::B) -> Self::B;
    /// Wrapping integer a + b.
    fn iadd(&mut self, a: Self::I, b: Self::I) -> Self::I;
    /// Wrapping integer a - b.
    fn isub(&mut self, a: Self::I, b: Self::I) -> Self::I;
    /// A row-major matrix of the shading context.
    fn ctx_matrix(&mut self, m: CtxMatrix) -> [Self::F; 16];
    /// A texture node's lookup through its bound files: `floats` packed as
    /// `mxjit_runtime::texture::node` gives them for `t`, `int` the image's
    /// `frameoffset` or the normal map's `flip_g` (0 or 1). Four lanes (a normal map's
    /// fourth is any value).
    fn texture(&mut self, t: Tex, floats: &[Self::F], int: Self::I) -> [Self::F; 4];
    /// The runtime's `cm::convert_indexed` (the inserted color-space transform).
    fn cm_convert(&mut self, from: Self::I, to: Self::I, rgb: [Self::F; 3]) -> [Self::F; 3];
    /// A field of the shading context, its lanes.
    fn ctx_read(&mut self, f: CtxField) -> Lanes<Self>;
    /// The named geometric property `name` of the shading context as a value of type
    /// `ty`: (whether it is there with that type, its value; any value of the type when it
    /// is not). `None` for a type no property can have.
    fn geomprop(&mut self, name: &str, ty: &Type) -> Option<(Self::B, Val<Self>)>;
    /// For a finite `a > 0`, `2^-e` with `e = floor(log2 a)` clamped to [-126, 126] (a
    /// power of two that brings `a` into [1, 2) and is a normal f32); 1 for `a = 0`.
    fn pow2_scale(&mut self, a: Self::F) -> Self::F;
}

/// The one-argument transcendental functions of [`Ops::func`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Func {
    /// sine (radians)
    Sin,
    /// cosine
    Cos,
    /// tangent
    Tan,
    /// e^x
    Exp,
    /// natural log (NaN below 0, -inf at 0)
    Ln,
    /// arc sine (NaN outside [-1, 1])
    Asin,
    /// arc cosine
    Acos,
}

/// The texture lookups of [`Ops::texture`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tex {
    /// `mxjit_runtime::texture::node::image`.
    Image,
    /// `mxjit_runtime::texture::node::hextiled_image`.
    HexTiledImage,
    /// `mxjit_runtime::texture::node::hextiled_normal`.
    HexTiledNormalMap,
}

/// `world` or `object`.
fn pick<'a>(world: bool, object: &'a [f32; 3], w: &'a [f32; 3]) -> &'a [f32] {
    if world {
        w
    } else {
        object
    }
}

/// The fields of the shading context (a space's variant: `true` for world space).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CtxField {
    /// Position.
    Position(bool),
    /// Shading normal.
    Normal(bool),
    /// Tangent.
    Tangent(bool),
    /// Bitangent.
    Bitangent(bool),
    /// Texture coordinates of a set (three lanes; the set must be below
    /// `MAX_TEXCOORDS`).
    Texcoord(usize),
    /// Geometric color of a set (four lanes; the set must be below `MAX_GEOMCOLORS`).
    GeomColor(usize),
    /// The frame number.
    Frame,
    /// The time in seconds.
    Time,
}

/// The matrices of the shading context.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CtxMatrix {
    /// `ShadingContext::object_to_world`.
    ObjectToWorld,
    /// `ShadingContext::world_to_object`.
    WorldToObject,
}

/// An argument of a node: float lanes (one lane broadcasts), an integer or a boolean.
pub enum Arg<'a, O: Ops> {
    /// Float lanes.
    F(&'a [O::F]),
    /// An integer.
    I(O::I),
    /// A boolean.
    B(O::B),
    /// A string (a compile-time constant).
    S(&'a str),
    /// No value (an unconnected or opaque shader).
    Null,
}

impl<O: Ops> Clone for Arg<'_, O> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<O: Ops> Copy for Arg<'_, O> {}

impl<'a, O: Ops> Arg<'a, O> {
    /// Lane `i` (a one-lane value broadcasts); `None` for a non-float argument.
    pub fn lane(&self, i: usize) -> Option<O::F> {
        match self {
            Arg::F(l) if l.len() == 1 => Some(l[0]),
            Arg::F(l) => l.get(i).copied(),
            _ => None,
        }
    }
}

/// What a family's `eval` gets: the instructions, the output's lane count and the
/// arguments in nodedef input order. The accessors give `None` for an argument of the wrong
/// kind (the IR is typed, so only a malformed graph meets that).
pub struct Args<'a, O: Ops> {
    /// The arguments.
    pub args: &'a [Arg<'a, O>],
    /// Which output of a multi-output node is wanted.
    pub output: u32,
}

/// Float lanes of a value, inline up to four (no allocation for scalars, vectors and
/// colors).
pub type Lanes<O> = smallvec::SmallVec<[<O as Ops>::F; 4]>;

/// A node's value: float lanes (a surface shader's are its color then transparency), an
/// integer, a boolean or no value.
pub enum Val<O: Ops> {
    /// Float lanes.
    F(Lanes<O>),
    /// An integer.
    I(O::I),
    /// A boolean.
    B(O::B),
    /// No value.
    Null,
    /// Argument `i` itself, of any type (a pass-through: `dot`, `constant`, a string
    /// property's default).
    Arg(usize),
}

impl<'a, O: Ops> Args<'a, O> {
    /// Lane `k` of float argument `i`.
    pub fn x(&self, i: usize, k: usize) -> Option<O::F> {
        self.args.get(i)?.lane(k)
    }
    /// Lanes 0..N of float argument `i`.
    pub fn v<const N: usize>(&self, i: usize) -> Option<[O::F; N]> {
        let a = self.args.get(i)?;
        let first = a.lane(0)?;
        let mut ok = true;
        let out = core::array::from_fn(|k| {
            a.lane(k).unwrap_or_else(|| {
                ok = false;
                first
            })
        });
        ok.then_some(out)
    }
    /// Lane `i` of float arguments 0..K.
    pub fn at<const K: usize>(&self, i: usize) -> Option<[O::F; K]> {
        let first = self.x(0, i)?;
        let mut ok = true;
        let out = core::array::from_fn(|k| {
            self.x(k, i).unwrap_or_else(|| {
                ok = false;
                first
            })
        });
        ok.then_some(out)
    }
    /// Integer argument `i`.
    pub fn int(&self, i: usize) -> Option<O::I> {
        match self.args.get(i)? {
            Arg::I(v) => Some(*v),
            _ => None,
        }
    }
    /// Argument `i` as a float (an integer converted, a boolean as 1 or 0, lane 0 of
    /// lanes), as MaterialX's conversions read a scalar.
    pub fn scalar(&self, o: &mut O, i: usize) -> Option<O::F> {
        Some(match self.args.get(i)? {
            Arg::F(l) => *l.first()?,
            Arg::I(v) => o.to_float(*v),
            Arg::B(b) => {
                let (one, zero) = (o.c(1.0), o.c(0.0));
                o.select(*b, one, zero)
            }
            Arg::S(_) | Arg::Null => return None,
        })
    }
    /// Boolean argument `i`.
    pub fn bool(&self, i: usize) -> Option<O::B> {
        match self.args.get(i)? {
            Arg::B(v) => Some(*v),
            _ => None,
        }
    }
    /// String argument `i`.
    pub fn str(&self, i: usize) -> Option<&'a str> {
        match self.args.get(i)? {
            Arg::S(s) => Some(s),
            _ => None,
        }
    }
    /// The float lanes of argument `i`.
    pub fn lanes(&self, i: usize) -> Option<&'a [O::F]> {
        match self.args.get(i)? {
            Arg::F(l) => Some(l),
            _ => None,
        }
    }
}

/// [`Ops`] evaluated directly on `R` lanes: the interpreter's instructions, at the
/// shading point the context reads see.
pub struct Scalar<'c, R> {
    ctx: &'c mxjit_runtime::ShadingContext,
    tex: Option<&'c mxjit_runtime::texture::NodeTextures>,
    _r: std::marker::PhantomData<R>,
}

impl<'c, R> Scalar<'c, R> {
    /// The instructions at shading point `ctx`, for a node with the bound texture files
    /// `tex` (texture nodes only).
    pub fn new(
        ctx: &'c mxjit_runtime::ShadingContext,
        tex: Option<&'c mxjit_runtime::texture::NodeTextures>,
    ) -> Self {
        Scalar {
            ctx,
            tex,
            _r: std::marker::PhantomData,
        }
    }
}

impl<R: Real> Ops for Scalar<'_, R> {
    type F = R;
    type I = i32;
    type B = bool;
    fn c(&mut self, x: f64) -> R {
        R::lit(x)
    }
    fn ic(&mut self, x: i32) -> i32 {
        x
    }
    fn known_int(&self, a: i32) -> Option<i32> {
        Some(a)
    }
    fn add(&mut self, a: R, b: R) -> R {
        a + b
    }
    fn sub(&mut self, a: R, b: R) -> R {
        a - b
    }
    fn mul(&mut self, a: R, b: R) -> R {
        a * b
    }
    fn div(&mut self, a: R, b: R) -> R {
        a / b
    }
    fn abs(&mut self, a: R) -> R {
        a.abs()
    }
    fn sqrt(&mut self, a: R) -> R {
        a.sqrt()
    }
    fn floor(&mut self, a: R) -> R {
        a.floor()
    }
    fn atan2(&mut self, y: R, x: R) -> R {
        y.atan2(x)
    }
    fn pow(&mut self, x: R, y: R) -> R {
        x.powf(y)
    }
    fn cell_noise2(&mut self, p: [R; 2]) -> R {
        mxjit_runtime::noise::cell_float2(p)
    }
    fn min(&mut self, a: R, b: R) -> R {
        glsl_min(a, b)
    }
    fn max(&mut self, a: R, b: R) -> R {
        glsl_max(a, b)
    }
    fn lt(&mut self, a: R, b: R) -> bool {
        a < b
    }
    fn le(&mut self, a: R, b: R) -> bool {
        a <= b
    }
    fn gt(&mut self, a: R, b: R) -> bool {
        a > b
    }
    fn ge(&mut self, a: R, b: R) -> bool {
        a >= b
    }
    fn eq(&mut self, a: R, b: R) -> bool {
        a == b
    }
    fn finite(&mut self, a: R) -> bool {
        a.is_finite()
    }
    fn ieq(&mut self, a: i32, b: i32) -> bool {
        a == b
    }
    fn ilt(&mut self, a: i32, b: i32) -> bool {
        a < b
    }
    fn ige(&mut self, a: i32, b: i32) -> bool {
        a >= b
    }
    fn to_float(&mut self, a: i32) -> R {
        R::from_i32(a)
    }
    fn to_int(&mut self, a: R) -> i32 {
        a.to_i32_sat()
    }
    fn iselect(&mut self, c: bool, a: i32, b: i32) -> i32 {
        if c {
            a
        } else {
            b
        }
    }
    fn and(&mut self, a: bool, b: bool) -> bool {
        a && b
    }
    fn not(&mut self, a: bool) -> bool {
        !a
    }
    fn select(&mut self, c: bool, a: R, b: R) -> R {
        if c {
            a
        } else {
            b
        }
    }
    fn neg(&mut self, a: R) -> R {
        -a
    }
    fn ceil(&mut self, a: R) -> R {
        a.ceil()
    }
    fn trunc(&mut self, a: R) -> R {
        a.trunc()
    }
    fn round_even(&mut self, a: R) -> R {
        a.round_even()
    }
    fn known_f(&self, a: R) -> Option<f64> {
        Some(a.to_f64())
    }
    fn func(&mut self, f: Func, a: R) -> R {
        match f {
            Func::Sin => a.sin(),
            Func::Cos => a.cos(),
            Func::Tan => a.tan(),
            Func::Exp => a.exp(),
            Func::Ln => a.ln(),
            Func::Asin => a.asin(),
            Func::Acos => a.acos(),
        }
    }
    fn pow_pos(&mut self, x: R, y: R) -> R {
        x.powf(y)
    }
    fn or(&mut self, a: bool, b: bool) -> bool {
        a || b
    }
    fn xor(&mut self, a: bool, b: bool) -> bool {
        a != b
    }
    fn bselect(&mut self, c: bool, a: bool, b: bool) -> bool {
        if c {
            a
        } else {
            b
        }
    }
    fn iadd(&mut self, a: i32, b: i32) -> i32 {
        a.wrapping_add(b)
    }
    fn isub(&mut self, a: i32, b: i32) -> i32 {
        a.wrapping_sub(b)
    }
    fn pow2_scale(&mut self, a: R) -> R {
        let big = a.to_f64();
        if big > 0.0 {
            let e = (big.log2().floor() as i32).clamp(-126, 126);
            R::lit(2f64.powi(-e))
        } else {
            R::ONE
        }
    }
    fn ctx_matrix(&mut self, m: CtxMatrix) -> [R; 16] {
        let m = match m {
            CtxMatrix::ObjectToWorld => &self.ctx.object_to_world,
            CtxMatrix::WorldToObject => &self.ctx.world_to_object,
        };
        m.map(|x| R::lit(x as f64))
    }
    fn ctx_read(&mut self, f: CtxField) -> Lanes<Self> {
        let c = self.ctx;
        let l: &[f32] = match f {
            CtxField::Position(w) => pick(w, &c.position_object, &c.position_world),
            CtxField::Normal(w) => pick(w, &c.normal_object, &c.normal_world),
            CtxField::Tangent(w) => pick(w, &c.tangent_object, &c.tangent_world),
            CtxField::Bitangent(w) => pick(w, &c.bitangent_object, &c.bitangent_world),
            CtxField::Texcoord(i) => &c.texcoord[i.min(c.texcoord.len() - 1)],
            CtxField::GeomColor(i) => &c.geomcolor[i.min(c.geomcolor.len() - 1)],
            CtxField::Frame => core::slice::from_ref(&c.frame),
            CtxField::Time => core::slice::from_ref(&c.time),
        };
        l.iter().map(|x| R::lit(*x as f64)).collect()
    }
    fn geomprop(&mut self, name: &str, ty: &Type) -> Option<(bool, Val<Self>)> {
        let (kind, lanes) = match ty {
            Type::Integer => (1, 1),
            Type::Boolean => (2, 1),
            t => (0, t.lanes().filter(|&n| n <= 4)?),
        };
        let w = self.ctx.geomprop_words(name, kind, lanes);
        let found = w.is_some();
        let w = w.unwrap_or([0; 4]);
        Some((
            found,
            match kind {
                1 => Val::I(w[0] as i32),
                2 => Val::B(w[0] != 0),
                _ => Val::F(
                    w[..lanes]
                        .iter()
                        .map(|x| R::lit(f32::from_bits(*x) as f64))
                        .collect(),
                ),
            },
        ))
    }
    fn texture(&mut self, t: Tex, floats: &[R], int: i32) -> [R; 4] {
        use mxjit_runtime::texture::node;
        let pad = |v: [R; 3]| [v[0], v[1], v[2], R::ZERO];
        match t {
            Tex::Image => match floats.try_into() {
                Ok(a) => node::image(self.tex, self.ctx.frame, int, a),
                Err(_) => [R::ZERO; 4],
            },
            Tex::HexTiledImage => match floats.try_into() {
                Ok(a) => node::hextiled_image(self.tex, a),
                Err(_) => [R::ZERO; 4],
            },
            Tex::HexTiledNormalMap => match floats.try_into() {
                Ok(a) => pad(node::hextiled_normal(self.tex, int != 0, a)),
                Err(_) => [R::ZERO; 4],
            },
        }
    }
    fn cm_convert(&mut self, from: i32, to: i32, rgb: [R; 3]) -> [R; 3] {
        mxjit_runtime::cm::convert_indexed(from, to, rgb)
    }
}

/// A lane-wise function of two or three float lanes.
pub type Lane2<O> = fn(&mut O, <O as Ops>::F, <O as Ops>::F) -> <O as Ops>::F;
/// See [`Lane2`].
pub type Lane3<O> = fn(&mut O, <O as Ops>::F, <O as Ops>::F, <O as Ops>::F) -> <O as Ops>::F;
/// Four lanes (a color4).
pub type Four<O> = [<O as Ops>::F; 4];

/// GLSL `mix(x, y, a)` as llvmpipe evaluates it: `x + a * (y - x)`.
pub fn mix<O: Ops>(o: &mut O, x: O::F, y: O::F, a: O::F) -> O::F {
    let d = o.sub(y, x);
    let t = o.mul(a, d);
    o.add(x, t)
}

/// `(m * v) + ((1 - m) * bg)`: the blend of a compositing result `v` over `bg` by `m`.
pub fn blend<O: Ops>(o: &mut O, v: O::F, bg: O::F, m: O::F) -> O::F {
    let one = o.c(1.0);
    let mv = o.mul(m, v);
    let k = o.sub(one, m);
    let kb = o.mul(k, bg);
    o.add(mv, kb)
}

/// `select` of two lane arrays.
pub fn select_n<O: Ops, const N: usize>(
    o: &mut O,
    c: O::B,
    a: [O::F; N],
    b: [O::F; N],
) -> [O::F; N] {
    core::array::from_fn(|k| o.select(c, a[k], b[k]))
}

/// Saturation to [0, 1] with NaN giving 0 (the builtin `smoothstep`'s clamp).
pub fn saturate<O: Ops>(o: &mut O, t: O::F) -> O::F {
    let (zero, one) = (o.c(0.0), o.c(1.0));
    let below1 = o.lt(t, one);
    let inner = o.select(below1, t, one);
    let above0 = o.gt(t, zero);
    o.select(above0, inner, zero)
}

/// The GLSL builtin `smoothstep(e0, e1, x)`; `e0 == e1` is the hard step `x > e0 ? 1 : 0`,
/// which is what IEEE division gives the reference there.
pub fn smoothstep<O: Ops>(o: &mut O, e0: O::F, e1: O::F, x: O::F) -> O::F {
    let (zero, one) = (o.c(0.0), o.c(1.0));
    let d = o.sub(e1, e0);
    let n = o.sub(x, e0);
    let pos = o.gt(n, zero);
    let step = o.select(pos, one, zero);
    let q = o.div(n, d);
    let sat = saturate(o, q);
    let flat = o.eq(d, zero);
    let t = o.select(flat, step, sat);
    hermite(o, t)
}

/// The smoothstep polynomial as llvmpipe computes it: `t * (t * (3 - 2t))`.
pub fn hermite<O: Ops>(o: &mut O, t: O::F) -> O::F {
    let (two, three) = (o.c(2.0), o.c(3.0));
    let t2 = o.mul(two, t);
    let u = o.sub(three, t2);
    let v = o.mul(t, u);
    o.mul(t, v)
}

/// GLSL `clamp(x, lo, hi) = min(max(x, lo), hi)` with the min/max of [`Ops`]: NaN gives
/// `lo`, `lo > hi` gives `hi`, as llvmpipe does.
///
/// With `lo` a number known now, `m = max(x, lo)` is not NaN and `min(m, hi)` is
/// `hi < m ? hi : m`, one compare fewer.
pub fn clamp<O: Ops>(o: &mut O, x: O::F, lo: O::F, hi: O::F) -> O::F {
    let m = o.max(x, lo);
    if o.known_f(lo).is_some_and(|v| !v.is_nan()) {
        let c = o.lt(hi, m);
        o.select(c, hi, m)
    } else {
        o.min(m, hi)
    }
}

/// Division with the OSL rule `a / 0 = 0` (GLSL leaves it undefined).
/// A divisor known now needs no guard.
pub fn safe_div<O: Ops>(o: &mut O, a: O::F, b: O::F) -> O::F {
    match o.known_f(b) {
        Some(0.0) => o.c(0.0),
        Some(_) => o.div(a, b),
        None => {
            let zero = o.c(0.0);
            let q = o.div(a, b);
            let z = o.eq(b, zero);
            o.select(z, zero, q)
        }
    }
}

/// GLSL `mod(x, y) = x - y * floor(x / y)`; `y = 0` gives `x` (OSL), the same value as
/// `x - y * floor(safe_div(x, y))`, the math family's `modulo`.
/// A divisor known now needs no guard.
pub fn fmod<O: Ops>(o: &mut O, x: O::F, y: O::F) -> O::F {
    let known = o.known_f(y);
    if known == Some(0.0) {
        return x;
    }
    let q = o.div(x, y);
    let f = o.floor(q);
    let p = o.mul(y, f);
    let r = o.sub(x, p);
    if known.is_some() {
        return r;
    }
    let zero = o.c(0.0);
    let z = o.eq(y, zero);
    o.select(z, x, r)
}

/// `sqrt` with the OSL rule `sqrt(x < 0) = 0`.
pub fn safe_sqrt<O: Ops>(o: &mut O, x: O::F) -> O::F {
    let zero = o.c(0.0);
    let r = o.sqrt(x);
    let neg = o.lt(x, zero);
    o.select(neg, zero, r)
}

/// GLSL `atan(y, x)` with `atan(0, 0) = 0`.
pub fn safe_atan2<O: Ops>(o: &mut O, y: O::F, x: O::F) -> O::F {
    let zero = o.c(0.0);
    let a = o.atan2(y, x);
    let y0 = o.eq(y, zero);
    let x0 = o.eq(x, zero);
    let both = o.and(y0, x0);
    o.select(both, zero, a)
}

/// GLSL `sign`: -1, 0 or 1; NaN (and -0) give +0, as the reference computes it.
pub fn sign<O: Ops>(o: &mut O, x: O::F) -> O::F {
    let (zero, one, minus1) = (o.c(0.0), o.c(1.0), o.c(-1.0));
    let neg = o.lt(x, zero);
    let r = o.select(neg, minus1, zero);
    let pos = o.gt(x, zero);
    o.select(pos, one, r)
}

/// `pow` with OIIO's `safe_pow` guards: `y == 0` gives 1, then `x == 0` gives 0, then
/// `x < 0` with a non-integer `y` gives 0; otherwise IEEE `pow`.
///
/// With `y` a finite non-integer known now the guards reduce to `x <= 0` giving 0 (NaN
/// `x` passes to `pow`), and the power is [`Ops::pow_pos`]; with `y = 1` known now, to
/// `x == 0` giving 0.
pub fn safe_pow<O: Ops>(o: &mut O, x: O::F, y: O::F) -> O::F {
    if o.known_f(y) == Some(1.0) {
        // `pow(x, 1)` is `x` for every `x` (a correctly rounded power of an exact
        // result), so only the `x == 0` guard is left.
        let zero = o.c(0.0);
        let x0 = o.eq(x, zero);
        return o.select(x0, zero, x);
    }
    if o.known_f(y)
        .is_some_and(|e| e.is_finite() && e.floor() != e)
    {
        let zero = o.c(0.0);
        let p = o.pow_pos(x, y);
        let le = o.le(x, zero);
        return o.select(le, zero, p);
    }
    let (zero, one) = (o.c(0.0), o.c(1.0));
    let p = o.pow(x, y);
    let xneg = o.lt(x, zero);
    let fy = o.floor(y);
    let yint = o.eq(fy, y);
    let ynonint = o.not(yint);
    let bad = o.and(xneg, ynonint);
    let r = o.select(bad, zero, p);
    let x0 = o.eq(x, zero);
    let r = o.select(x0, zero, r);
    let y0 = o.eq(y, zero);
    o.select(y0, one, r)
}

/// GLSL `mix(x, y, a)` in Mesa's strict lowering, `x * (1 - a) + y * a`, which llvmpipe
/// uses when several lanes share both `x` and `a` (checked bit for bit against the
/// reference).
pub fn mix_strict<O: Ops>(o: &mut O, x: O::F, y: O::F, a: O::F) -> O::F {
    let one = o.c(1.0);
    let k = o.sub(one, a);
    let xk = o.mul(x, k);
    let ya = o.mul(y, a);
    o.add(xk, ya)
}
