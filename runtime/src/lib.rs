//! Runtime helpers for mxjit: the functions that generated code and the
//! interpreter call for the MaterialX stdlib nodes that are not plain
//! arithmetic (noise, hashing, flakes, colour-space conversion).
//!
//! This crate depends on nothing of the compiler nor on Cranelift; its only dependencies
//! are the `image` and `exr` decoders (default features `image-formats`, `openexr`).
//!
//! # Layout
//!
//! * [`real`]: the [`Real`] trait (`f32` and `f64`). Every algorithm is written
//!   once, generic over `T: Real`. The `f32` instantiation is the
//!   reference-exact one: it keeps the operation order of MaterialX's
//!   `libraries/stdlib/genglsl/lib/*.glsl` and uses 32-bit float arithmetic, so
//!   it reproduces the reference up to float rounding. The `f64` instantiation
//!   is the interpreter's high-precision mode; only the float arithmetic
//!   changes, integer lattice keys and hashes stay `i32`/`u32`.
//! * [`hash`]: Bob Jenkins' lookup3 hash as used by `mx_noise.glsl` / OSL,
//!   `bits_to_01`, and the saturating float→lattice conversions.
//! * [`noise`]: Perlin (2D/3D, float and vec3), cell noise (float/vec3 over
//!   1–4 dimensional inputs), fbm, and Worley noise.
//! * [`flake`]: `mx_flake.glsl` (`flake2d` / `flake3d`).
//! * [`nodes`]: node-level functions: the `noise2d/3d`, `fractal2d/3d`,
//!   `cellnoise2d/3d` and `worleynoise2d/3d` nodes, and the node graphs
//!   `unifiednoise2d/3d` as single functions.
//! * [`cm`]: the reference cmlib color spaces (to and from lin_rec709).
//! * [`texture`]: image decoding, mip chains and lookups with the reference's GL sampling
//!   semantics, the texture store shared by compiled materials, hex tiling, the blur kernel.
//! * [`abi`]: the `extern "C"` entries (`mxr_*_f32`, `mxr_*_f64`, `mxr_hash*`)
//!   and [`SYMBOLS`], the table the JIT registers. Entries, signatures
//!   ([`AbiType`]) and table rows come from one macro list, so they cannot drift.
//!
//! # Robustness
//!
//! No function here panics or has undefined behaviour for any input. Float→int
//! conversions saturate (NaN → 0). For coordinates outside the `i32` lattice
//! range (NaN, ±inf, `|x| >= 2^31`) the lattice index saturates and the
//! fractional part is taken as 0 (see [`hash::floorfrac`]), so all noise
//! functions return finite values there (GLSL leaves these cases undefined).
//! Lattice neighbours wrap like GLSL `int`. Fractal noise clamps `octaves` to
//! [`noise::MAX_OCTAVES`] (1024), so its cost is bounded; it stops early, with
//! an identical result, once the amplitude underflows to 0, and skips terms
//! whose noise value is 0.
#![deny(missing_docs)]

pub mod abi;
pub mod approx;
pub mod cm;
pub mod context;
pub mod fast;
pub mod flake;
pub mod hash;
pub mod nodes;
pub mod noise;
pub mod real;
pub mod texture;

pub use abi::{lookup, AbiType, Symbol, SYMBOLS};
pub use context::{ContextReads, Field, ShadingContext, SoaPoints};
pub use real::Real;
