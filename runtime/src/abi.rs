//! The C ABI of the runtime: every `extern "C"` entry that generated code may
//! call, and the symbol table the JIT registers.
//!
//! The entries, their machine signatures ([`AbiType`] lists) and the rows of
//! [`SYMBOLS`] are all expanded from the single `entries!` invocation at the
//! bottom of this file, so they cannot drift apart.
//!
//! * Entries in the `real` group are generic in the precision `R` and expand
//!   twice: into [`f32_entries`] (symbol suffix `_f32`, the reference-exact
//!   precision) and into [`f64_entries`] (suffix `_f64`). Only the float
//!   arithmetic changes; integer parameters stay `i32`.
//! * Entries in the `fixed` group expand once, into [`fixed_entries`], with no
//!   suffix.
//!
//! Conventions: vector inputs are passed as consecutive scalar parameters in
//! nodedef input order; vector results are written through a trailing
//! `out: *mut R` pointer to as many consecutive values as the result has
//! components (unaligned pointers are fine); booleans are `i32` (nonzero is
//! true). Entries with pointer parameters are `unsafe extern "C"`; the others
//! are safe `extern "C"` functions. Every entry just calls the safe generic
//! Rust function of the same meaning.

use crate::cm::convert_indexed;
use crate::context::ShadingContext;
use crate::fast::Fast;
use crate::flake::{flake2d, flake3d, Flake};
use crate::hash::{hash1, hash2, hash3, hash4, hash5};
use crate::nodes::*;
use crate::noise::*;
use crate::texture::node::{
    hextiled_image, hextiled_normal, image, NodeTextures, HEXTILED_IMAGE_ARGS,
    HEXTILED_NORMAL_ARGS, IMAGE_ARGS,
};

/// The machine-level type of one parameter or result of an entry.
///
/// The compiler maps these to Cranelift types (`F32`→`f32`, `F64`→`f64`,
/// `I32`→`i32`, `I64`→`i64`, `Ptr`→the target pointer type).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum AbiType {
    /// 32-bit IEEE float.
    F32,
    /// 64-bit IEEE float.
    F64,
    /// 32-bit integer (signed or unsigned; also booleans as 0/1).
    I32,
    /// 64-bit integer.
    I64,
    /// A data pointer of the target's pointer width.
    Ptr,
}

/// One row of the symbol table: an `extern "C"` entry and its signature.
#[derive(Clone, Copy, Debug)]
pub struct Symbol {
    /// The symbol name the JIT registers (e.g. `mxr_perlin3_f32`).
    pub name: &'static str,
    /// The address of the `extern "C"` function (never null).
    pub addr: *const u8,
    /// Parameter types, in order.
    pub params: &'static [AbiType],
    /// Result types: empty (results written through pointers) or one scalar.
    pub returns: &'static [AbiType],
}

// SAFETY: `addr` points at immutable machine code of a function with 'static
// lifetime; sharing or sending the address between threads is harmless.
unsafe impl Sync for Symbol {}
// SAFETY: as above.
unsafe impl Send for Symbol {}

/// Maps a Rust parameter/result type of an entry to its [`AbiType`].
pub(crate) trait AbiTy {
    const ABI: AbiType;
}

macro_rules! abi_ty {
    ($($t:ty => $a:ident),* $(,)?) => {
        $(impl AbiTy for $t { const ABI: AbiType = AbiType::$a; })*
    };
}

abi_ty! {
    f32 => F32,
    f64 => F64,
    i32 => I32,
    u32 => I32,
    i64 => I64,
    u64 => I64,
    *mut f32 => Ptr,
    *mut f64 => Ptr,
    *mut i32 => Ptr,
    *mut u32 => Ptr,
    *const f32 => Ptr,
    *const f64 => Ptr,
    *const u8 => Ptr,
    *const NodeTextures => Ptr,
    *const ShadingContext => Ptr,
}

/// Looks up a symbol-table row by name.
pub fn lookup(name: &str) -> Option<&'static Symbol> {
    SYMBOLS.iter().find(|s| s.name == name)
}

/// Writes `v` to `out[0..N]`.
///
/// # Safety
/// `out` must be valid for writes of `N` values of `T` (alignment not needed).
#[inline(always)]
unsafe fn store<T: Copy, const N: usize>(out: *mut T, v: [T; N]) {
    for (i, x) in v.into_iter().enumerate() {
        // SAFETY: guaranteed by the caller.
        unsafe { out.add(i).write_unaligned(x) }
    }
}

/// Writes the four outputs of a flake node.
///
/// # Safety
/// `id`, `rand` and `presence` must be valid for one write each and `normal`
/// for three (alignment not needed).
#[inline(always)]
unsafe fn store_flake<T: Copy>(
    f: Flake<T>,
    id: *mut i32,
    rand: *mut T,
    presence: *mut T,
    normal: *mut T,
) {
    // SAFETY: guaranteed by the caller.
    unsafe {
        id.write_unaligned(f.id);
        rand.write_unaligned(f.rand);
        presence.write_unaligned(f.presence);
        store(normal, f.flakenormal);
    }
}

/// Expands one entry: a safe or unsafe `extern "C"` function.
macro_rules! entry_fn {
    (safe, $sfx:literal, [$(#[$m:meta])*] $name:ident ($($p:ident : $t:ty),*) ($($ret:ty)?) $body:block) => {
        $(#[$m])*
        #[doc = ""]
        #[doc = concat!("Symbol name: `", stringify!($name), $sfx, "`.")]
        #[allow(clippy::too_many_arguments)]
        pub extern "C" fn $name($($p: $t),*) $(-> $ret)? $body
    };
    (unsafe, $sfx:literal, [$(#[$m:meta])*] $name:ident ($($p:ident : $t:ty),*) ($($ret:ty)?) $body:block) => {
        $(#[$m])*
        #[doc = ""]
        #[doc = concat!("Symbol name: `", stringify!($name), $sfx, "`.")]
        #[doc = ""]
        #[doc = "# Safety"]
        #[doc = ""]
        #[doc = "Every pointer parameter must be valid for writes of as many values of its"]
        #[doc = "pointee type as that output has components (alignment is not required)."]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn $name($($p: $t),*) $(-> $ret)? $body
    };
}

/// Expands one symbol-table row as a `const`.
macro_rules! entry_sym {
    ($sfx:literal, $name:ident ($($t:ty),*) ($($ret:ty)?)) => {
        #[doc = concat!("Symbol-table row of `", stringify!($name), $sfx, "`.")]
        #[allow(non_upper_case_globals)]
        pub const $name: crate::abi::Symbol = crate::abi::Symbol {
            name: concat!(stringify!($name), $sfx),
            addr: super::$name as *const u8,
            params: &[$(<$t as crate::abi::AbiTy>::ABI),*],
            returns: &[$(<$ret as crate::abi::AbiTy>::ABI)?],
        };
    };
}

/// The one list of entries (see the module docs).
macro_rules! entries {
    (
        real {
            $( $(#[$rm:meta])* $rkw:ident fn $rname:ident ( $( $rp:ident : $rt:ty ),* $(,)? )
                $( -> $rret:ty )? $rbody:block )*
        }
        fixed {
            $( $(#[$fm:meta])* $fkw:ident fn $fname:ident ( $( $fp:ident : $ft:ty ),* $(,)? )
                $( -> $fret:ty )? $fbody:block )*
        }
    ) => {
        /// The `real` entries in `f32`, the reference-exact precision
        /// (symbol suffix `_f32`).
        pub mod f32_entries {
            #[allow(unused_imports)]
            use super::*;
            /// The precision of this module's entries.
            pub type R = f32;
            $( entry_fn!($rkw, "_f32", [$(#[$rm])*] $rname ($($rp : $rt),*) ($($rret)?) $rbody); )*
            /// Symbol-table rows of this module's entries, one `const` per entry.
            pub mod sym {
                #[allow(unused_imports)]
                use super::*;
                $( entry_sym!("_f32", $rname ($($rt),*) ($($rret)?)); )*
            }
        }

        /// The `real` entries in `f64`, for the interpreter's high-precision
        /// mode (symbol suffix `_f64`).
        pub mod f64_entries {
            #[allow(unused_imports)]
            use super::*;
            /// The precision of this module's entries.
            pub type R = f64;
            $( entry_fn!($rkw, "_f64", [$(#[$rm])*] $rname ($($rp : $rt),*) ($($rret)?) $rbody); )*
            /// Symbol-table rows of this module's entries, one `const` per entry.
            pub mod sym {
                #[allow(unused_imports)]
                use super::*;
                $( entry_sym!("_f64", $rname ($($rt),*) ($($rret)?)); )*
            }
        }

        /// Precision-independent entries (no symbol suffix).
        pub mod fixed_entries {
            #[allow(unused_imports)]
            use super::*;
            $( entry_fn!($fkw, "", [$(#[$fm])*] $fname ($($fp : $ft),*) ($($fret)?) $fbody); )*
            /// Symbol-table rows of this module's entries, one `const` per entry.
            pub mod sym {
                #[allow(unused_imports)]
                use super::*;
                $( entry_sym!("", $fname ($($ft),*) ($($fret)?)); )*
            }
        }

        /// Every entry of the runtime: each `real` entry in `f32` then `f64`,
        /// followed by the `fixed` entries.
        pub static SYMBOLS: &[Symbol] = &[
            $( f32_entries::sym::$rname, f64_entries::sym::$rname, )*
            $( fixed_entries::sym::$fname, )*
        ];
    };
}

entries! {
    real {
        // --- Perlin --------------------------------------------------------
        /// [`perlin2`] at `(x, y)`.
        safe fn mxr_perlin2(x: R, y: R) -> R { perlin2([x, y]) }
        /// [`perlin3`] at `(x, y, z)`.
        safe fn mxr_perlin3(x: R, y: R, z: R) -> R { perlin3([x, y, z]) }
        /// [`perlin2_vec3`] at `(x, y)`; writes 3 values.
        unsafe fn mxr_perlin2_vec3(x: R, y: R, out: *mut R) {
            unsafe { store(out, perlin2_vec3([x, y])) }
        }
        /// [`perlin3_vec3`] at `(x, y, z)`; writes 3 values.
        unsafe fn mxr_perlin3_vec3(x: R, y: R, z: R, out: *mut R) {
            unsafe { store(out, perlin3_vec3([x, y, z])) }
        }

        // --- cell noise ------------------------------------------------------
        /// [`cell_float1`].
        safe fn mxr_cell_float1(x: R) -> R { cell_float1(x) }
        /// [`cell_float2`].
        safe fn mxr_cell_float2(x: R, y: R) -> R { cell_float2([x, y]) }
        /// [`cell_float3`].
        safe fn mxr_cell_float3(x: R, y: R, z: R) -> R { cell_float3([x, y, z]) }
        /// [`cell_float4`].
        safe fn mxr_cell_float4(x: R, y: R, z: R, w: R) -> R { cell_float4([x, y, z, w]) }
        /// [`cell_vec3_1`]; writes 3 values.
        unsafe fn mxr_cell_vec3_1(x: R, out: *mut R) {
            unsafe { store(out, cell_vec3_1(x)) }
        }
        /// [`cell_vec3_2`]; writes 3 values.
        unsafe fn mxr_cell_vec3_2(x: R, y: R, out: *mut R) {
            unsafe { store(out, cell_vec3_2([x, y])) }
        }
        /// [`cell_vec3_3`]; writes 3 values.
        unsafe fn mxr_cell_vec3_3(x: R, y: R, z: R, out: *mut R) {
            unsafe { store(out, cell_vec3_3([x, y, z])) }
        }
        /// [`cell_vec3_4`]; writes 3 values.
        unsafe fn mxr_cell_vec3_4(x: R, y: R, z: R, w: R, out: *mut R) {
            unsafe { store(out, cell_vec3_4([x, y, z, w])) }
        }

        // --- fbm ---------------------------------------------------------------
        /// [`fbm2`].
        safe fn mxr_fbm2(x: R, y: R, octaves: i32, lacunarity: R, diminish: R) -> R {
            fbm2([x, y], octaves, lacunarity, diminish)
        }
        /// [`fbm3`].
        safe fn mxr_fbm3(x: R, y: R, z: R, octaves: i32, lacunarity: R, diminish: R) -> R {
            fbm3([x, y, z], octaves, lacunarity, diminish)
        }
        /// [`fbm2_vec3`]; writes 3 values.
        unsafe fn mxr_fbm2_vec3(x: R, y: R, octaves: i32, lacunarity: R, diminish: R, out: *mut R) {
            unsafe { store(out, fbm2_vec3([x, y], octaves, lacunarity, diminish)) }
        }
        /// [`fbm3_vec3`]; writes 3 values.
        unsafe fn mxr_fbm3_vec3(
            x: R, y: R, z: R, octaves: i32, lacunarity: R, diminish: R, out: *mut R
        ) {
            unsafe { store(out, fbm3_vec3([x, y, z], octaves, lacunarity, diminish)) }
        }

        // --- noise2d / noise3d nodes ------------------------------------------------
        /// The `noise2d` float node ([`noise2d_float`]).
        safe fn mxr_noise2d_float(amplitude: R, pivot: R, x: R, y: R) -> R {
            noise2d_float(amplitude, pivot, [x, y])
        }
        /// The `noise2d` vector2 node ([`noise2d_vector2`]); writes 2 values.
        unsafe fn mxr_noise2d_vector2(ax: R, ay: R, pivot: R, x: R, y: R, out: *mut R) {
            unsafe { store(out, noise2d_vector2([ax, ay], pivot, [x, y])) }
        }
        /// The `noise2d` vector3 node ([`noise2d_vector3`]); writes 3 values.
        unsafe fn mxr_noise2d_vector3(ax: R, ay: R, az: R, pivot: R, x: R, y: R, out: *mut R) {
            unsafe { store(out, noise2d_vector3([ax, ay, az], pivot, [x, y])) }
        }
        /// The `noise2d` vector4 node ([`noise2d_vector4`]); writes 4 values.
        unsafe fn mxr_noise2d_vector4(
            ax: R, ay: R, az: R, aw: R, pivot: R, x: R, y: R, out: *mut R
        ) {
            unsafe { store(out, noise2d_vector4([ax, ay, az, aw], pivot, [x, y])) }
        }
        /// The `noise3d` float node ([`noise3d_float`]).
        safe fn mxr_noise3d_float(amplitude: R, pivot: R, x: R, y: R, z: R) -> R {
            noise3d_float_with::<R, Fast>(amplitude, pivot, [x, y, z])
        }
        /// The `noise3d` vector2 node ([`noise3d_vector2`]); writes 2 values.
        unsafe fn mxr_noise3d_vector2(ax: R, ay: R, pivot: R, x: R, y: R, z: R, out: *mut R) {
            unsafe { store(out, noise3d_vector2_with::<R, Fast>([ax, ay], pivot, [x, y, z])) }
        }
        /// The `noise3d` vector3 node ([`noise3d_vector3`]); writes 3 values.
        unsafe fn mxr_noise3d_vector3(
            ax: R, ay: R, az: R, pivot: R, x: R, y: R, z: R, out: *mut R
        ) {
            unsafe { store(out, noise3d_vector3_with::<R, Fast>([ax, ay, az], pivot, [x, y, z])) }
        }
        /// The `noise3d` vector4 node ([`noise3d_vector4`]); writes 4 values.
        unsafe fn mxr_noise3d_vector4(
            ax: R, ay: R, az: R, aw: R, pivot: R, x: R, y: R, z: R, out: *mut R
        ) {
            unsafe { store(out, noise3d_vector4_with::<R, Fast>([ax, ay, az, aw], pivot, [x, y, z])) }
        }

        // --- fractal2d / fractal3d nodes ------------------------------------------
        /// The `fractal2d` float node ([`fractal2d_float`]).
        safe fn mxr_fractal2d_float(
            amplitude: R, octaves: i32, lacunarity: R, diminish: R, x: R, y: R
        ) -> R {
            fractal2d_float(amplitude, octaves, lacunarity, diminish, [x, y])
        }
        /// The `fractal2d` vector2 node ([`fractal2d_vector2`]); writes 2 values.
        unsafe fn mxr_fractal2d_vector2(
            ax: R, ay: R, octaves: i32, lacunarity: R, diminish: R, x: R, y: R, out: *mut R
        ) {
            unsafe { store(out, fractal2d_vector2([ax, ay], octaves, lacunarity, diminish, [x, y])) }
        }
        /// The `fractal2d` vector3 node ([`fractal2d_vector3`]); writes 3 values.
        unsafe fn mxr_fractal2d_vector3(
            ax: R, ay: R, az: R, octaves: i32, lacunarity: R, diminish: R, x: R, y: R, out: *mut R
        ) {
            unsafe {
                store(out, fractal2d_vector3([ax, ay, az], octaves, lacunarity, diminish, [x, y]))
            }
        }
        /// The `fractal2d` vector4 node ([`fractal2d_vector4`]); writes 4 values.
        unsafe fn mxr_fractal2d_vector4(
            ax: R, ay: R, az: R, aw: R, octaves: i32, lacunarity: R, diminish: R, x: R, y: R,
            out: *mut R
        ) {
            unsafe {
                store(
                    out,
                    fractal2d_vector4([ax, ay, az, aw], octaves, lacunarity, diminish, [x, y]),
                )
            }
        }
        /// The `fractal3d` float node ([`fractal3d_float`]).
        safe fn mxr_fractal3d_float(
            amplitude: R, octaves: i32, lacunarity: R, diminish: R, x: R, y: R, z: R
        ) -> R {
            fractal3d_float_with::<R, Fast>(amplitude, octaves, lacunarity, diminish, [x, y, z])
        }
        /// The `fractal3d` vector2 node ([`fractal3d_vector2`]); writes 2 values.
        unsafe fn mxr_fractal3d_vector2(
            ax: R, ay: R, octaves: i32, lacunarity: R, diminish: R, x: R, y: R, z: R, out: *mut R
        ) {
            unsafe {
                store(out, fractal3d_vector2_with::<R, Fast>([ax, ay], octaves, lacunarity, diminish, [x, y, z]))
            }
        }
        /// The `fractal3d` vector3 node ([`fractal3d_vector3`]); writes 3 values.
        unsafe fn mxr_fractal3d_vector3(
            ax: R, ay: R, az: R, octaves: i32, lacunarity: R, diminish: R, x: R, y: R, z: R,
            out: *mut R
        ) {
            unsafe {
                store(
                    out,
                    fractal3d_vector3_with::<R, Fast>([ax, ay, az], octaves, lacunarity, diminish, [x, y, z]),
                )
            }
        }
        /// The `fractal3d` vector4 node ([`fractal3d_vector4`]); writes 4 values.
        unsafe fn mxr_fractal3d_vector4(
            ax: R, ay: R, az: R, aw: R, octaves: i32, lacunarity: R, diminish: R, x: R, y: R,
            z: R, out: *mut R
        ) {
            unsafe {
                store(
                    out,
                    fractal3d_vector4_with::<R, Fast>([ax, ay, az, aw], octaves, lacunarity, diminish, [x, y, z]),
                )
            }
        }

        // --- cellnoise / worleynoise nodes --------------------------------------
        /// The `cellnoise2d` node ([`cellnoise2d_float`]).
        safe fn mxr_cellnoise2d_float(x: R, y: R) -> R { cellnoise2d_float([x, y]) }
        /// The `cellnoise3d` node ([`cellnoise3d_float`]).
        safe fn mxr_cellnoise3d_float(x: R, y: R, z: R) -> R { cellnoise3d_float([x, y, z]) }
        /// The `worleynoise2d` float node ([`worleynoise2d_float`]).
        safe fn mxr_worleynoise2d_float(x: R, y: R, jitter: R, style: i32) -> R {
            worleynoise2d_float([x, y], jitter, style)
        }
        /// The `worleynoise2d` vector2 node ([`worleynoise2d_vector2`]); writes 2 values.
        unsafe fn mxr_worleynoise2d_vector2(x: R, y: R, jitter: R, style: i32, out: *mut R) {
            unsafe { store(out, worleynoise2d_vector2([x, y], jitter, style)) }
        }
        /// The `worleynoise2d` vector3 node ([`worleynoise2d_vector3`]); writes 3 values.
        unsafe fn mxr_worleynoise2d_vector3(x: R, y: R, jitter: R, style: i32, out: *mut R) {
            unsafe { store(out, worleynoise2d_vector3([x, y], jitter, style)) }
        }
        /// The `worleynoise3d` float node ([`worleynoise3d_float`]).
        safe fn mxr_worleynoise3d_float(x: R, y: R, z: R, jitter: R, style: i32) -> R {
            worleynoise3d_float_with::<R, Fast>([x, y, z], jitter, style)
        }
        /// The `worleynoise3d` vector2 node ([`worleynoise3d_vector2`]); writes 2 values.
        unsafe fn mxr_worleynoise3d_vector2(
            x: R, y: R, z: R, jitter: R, style: i32, out: *mut R
        ) {
            unsafe { store(out, worleynoise3d_vector2_with::<R, Fast>([x, y, z], jitter, style)) }
        }
        /// The `worleynoise3d` vector3 node ([`worleynoise3d_vector3`]); writes 3 values.
        unsafe fn mxr_worleynoise3d_vector3(
            x: R, y: R, z: R, jitter: R, style: i32, out: *mut R
        ) {
            unsafe { store(out, worleynoise3d_vector3_with::<R, Fast>([x, y, z], jitter, style)) }
        }

        // --- flake nodes -------------------------------------------------------------
        /// The `flake2d` node ([`flake2d`]): writes `id`, `rand`, `presence` (one
        /// value each) and `flakenormal` (3 values).
        unsafe fn mxr_flake2d(
            size: R, roughness: R, coverage: R, x: R, y: R,
            nx: R, ny: R, nz: R, tx: R, ty: R, tz: R, bx: R, by: R, bz: R,
            out_id: *mut i32, out_rand: *mut R, out_presence: *mut R, out_normal: *mut R
        ) {
            let f = flake2d(
                size, roughness, coverage, [x, y], [nx, ny, nz], [tx, ty, tz], [bx, by, bz],
            );
            unsafe { store_flake(f, out_id, out_rand, out_presence, out_normal) }
        }
        /// The `flake3d` node ([`flake3d`]): writes `id`, `rand`, `presence` (one
        /// value each) and `flakenormal` (3 values).
        unsafe fn mxr_flake3d(
            size: R, roughness: R, coverage: R, x: R, y: R, z: R,
            nx: R, ny: R, nz: R, tx: R, ty: R, tz: R, bx: R, by: R, bz: R,
            out_id: *mut i32, out_rand: *mut R, out_presence: *mut R, out_normal: *mut R
        ) {
            let f = flake3d(
                size, roughness, coverage, [x, y, z], [nx, ny, nz], [tx, ty, tz], [bx, by, bz],
            );
            unsafe { store_flake(f, out_id, out_rand, out_presence, out_normal) }
        }

        // --- textures and colour spaces -------------------------------------------------
        /// The `image` node ([`image`]): `tex` is the node's bound files (null: none),
        /// `frame` the context's frame, `args` its [`IMAGE_ARGS`] floats; writes 4 values.
        unsafe fn mxr_image(
            tex: *const NodeTextures, frame: R, frameoffset: i32, args: *const R, out: *mut R
        ) {
            // SAFETY: the caller passes live bindings (or null) and IMAGE_ARGS floats.
            let (tex, a) = unsafe { (tex.as_ref(), &*(args as *const [R; IMAGE_ARGS])) };
            let frame = crate::Real::to_f64(frame) as f32;
            unsafe { store(out, image(tex, frame, frameoffset, a)) }
        }
        /// The `hextiledimage` node ([`hextiled_image`]): `args` its
        /// [`HEXTILED_IMAGE_ARGS`] floats; writes 4 values.
        unsafe fn mxr_hextiledimage(tex: *const NodeTextures, args: *const R, out: *mut R) {
            // SAFETY: as mxr_image.
            let (tex, a) = unsafe { (tex.as_ref(), &*(args as *const [R; HEXTILED_IMAGE_ARGS])) };
            unsafe { store(out, hextiled_image(tex, a)) }
        }
        /// The `hextilednormalmap` node ([`hextiled_normal`]): `args` its
        /// [`HEXTILED_NORMAL_ARGS`] floats; writes 3 values.
        unsafe fn mxr_hextilednormalmap(
            tex: *const NodeTextures, flip_g: i32, args: *const R, out: *mut R
        ) {
            // SAFETY: as mxr_image.
            let (tex, a) = unsafe { (tex.as_ref(), &*(args as *const [R; HEXTILED_NORMAL_ARGS])) };
            unsafe { store(out, hextiled_normal(tex, flip_g != 0, a)) }
        }
        /// The inserted colour-space transform ([`convert_indexed`]); writes 3 values.
        unsafe fn mxr_cm_convert(from: i32, to: i32, r: R, g: R, b: R, out: *mut R) {
            unsafe { store(out, convert_indexed(from, to, [r, g, b])) }
        }

        // --- unifiednoise --------------------------------------------------------------
        /// The `unifiednoise2d` node ([`unifiednoise2d`]); `clampoutput` is 0/nonzero.
        safe fn mxr_unifiednoise2d(
            x: R, y: R, freqx: R, freqy: R, offsetx: R, offsety: R, jitter: R,
            outmin: R, outmax: R, clampoutput: i32, octaves: i32, lacunarity: R, diminish: R,
            noise_type: i32, style: i32
        ) -> R {
            let params = UnifiedNoiseParams {
                freq: [freqx, freqy],
                offset: [offsetx, offsety],
                jitter,
                outmin,
                outmax,
                clampoutput: clampoutput != 0,
                octaves,
                lacunarity,
                diminish,
                noise_type,
                style,
            };
            unifiednoise2d([x, y], &params)
        }
        /// The `unifiednoise3d` node ([`unifiednoise3d`]); `clampoutput` is 0/nonzero.
        safe fn mxr_unifiednoise3d(
            x: R, y: R, z: R, freqx: R, freqy: R, freqz: R, offsetx: R, offsety: R, offsetz: R,
            jitter: R, outmin: R, outmax: R, clampoutput: i32, octaves: i32, lacunarity: R,
            diminish: R, noise_type: i32, style: i32
        ) -> R {
            let params = UnifiedNoiseParams {
                freq: [freqx, freqy, freqz],
                offset: [offsetx, offsety, offsetz],
                jitter,
                outmin,
                outmax,
                clampoutput: clampoutput != 0,
                octaves,
                lacunarity,
                diminish,
                noise_type,
                style,
            };
            unifiednoise3d([x, y, z], &params)
        }

        // --- math the instruction set lacks (the interpreter calls the same functions) ----
        /// Sine ([`Real::sin`](crate::Real::sin)).
        safe fn mxr_sin(x: R) -> R { crate::Real::sin(x) }
        /// Cosine ([`Real::cos`](crate::Real::cos)).
        safe fn mxr_cos(x: R) -> R { crate::Real::cos(x) }
        /// Tangent ([`Real::tan`](crate::Real::tan)).
        safe fn mxr_tan(x: R) -> R { crate::Real::tan(x) }
        /// e^x ([`Real::exp`](crate::Real::exp)).
        safe fn mxr_exp(x: R) -> R { crate::Real::exp(x) }
        /// x^y ([`Real::powf`](crate::Real::powf)).
        safe fn mxr_pow(x: R, y: R) -> R { crate::Real::powf(x, y) }
        /// Arc sine ([`Real::asin`](crate::Real::asin)).
        safe fn mxr_asin(x: R) -> R { crate::Real::asin(x) }
        /// Arc cosine ([`Real::acos`](crate::Real::acos)).
        safe fn mxr_acos(x: R) -> R { crate::Real::acos(x) }
        /// atan2(y, x) ([`Real::atan2`](crate::Real::atan2)).
        safe fn mxr_atan2(y: R, x: R) -> R { crate::Real::atan2(y, x) }
        /// Natural logarithm ([`Real::ln`](crate::Real::ln)).
        safe fn mxr_ln(x: R) -> R { crate::Real::ln(x) }
    }
    fixed {
        // --- four-point noise entries of the batch function ----------------------
        // `args`: word w of the `_f32` entry's parameters in lanes 4w..4w+4 (integers as
        // bits); `out`: result word k in lanes 4k..4k+4 ([`crate::fast::x4`]).
        /// `cellnoise2d` of four points ([`crate::fast::x4::cellnoise2d_float`]).
        unsafe fn mxr_cellnoise2d_float_x4(args: *const f32, out: *mut f32) {
            unsafe { crate::fast::x4::cellnoise2d_float(args, out) }
        }
        /// `cellnoise3d` of four points ([`crate::fast::x4::cellnoise3d_float`]).
        unsafe fn mxr_cellnoise3d_float_x4(args: *const f32, out: *mut f32) {
            unsafe { crate::fast::x4::cellnoise3d_float(args, out) }
        }
        /// `noise2d` float of four points ([`crate::fast::x4::noise2d_float`]).
        unsafe fn mxr_noise2d_float_x4(args: *const f32, out: *mut f32) {
            unsafe { crate::fast::x4::noise2d_float(args, out) }
        }
        /// `noise2d` vector3 of four points ([`crate::fast::x4::noise2d_vector3`]).
        unsafe fn mxr_noise2d_vector3_x4(args: *const f32, out: *mut f32) {
            unsafe { crate::fast::x4::noise2d_vector3(args, out) }
        }
        /// `noise2d` vector2 of four points ([`crate::fast::x4::noise2d_vector2`]).
        unsafe fn mxr_noise2d_vector2_x4(args: *const f32, out: *mut f32) {
            unsafe { crate::fast::x4::noise2d_vector2(args, out) }
        }
        /// `noise2d` vector4 of four points ([`crate::fast::x4::noise2d_vector4`]).
        unsafe fn mxr_noise2d_vector4_x4(args: *const f32, out: *mut f32) {
            unsafe { crate::fast::x4::noise2d_vector4(args, out) }
        }
        /// `fractal2d` vector2 of four points ([`crate::fast::x4::fractal2d_vector2`]).
        unsafe fn mxr_fractal2d_vector2_x4(args: *const f32, out: *mut f32) {
            unsafe { crate::fast::x4::fractal2d_vector2(args, out) }
        }
        /// `fractal2d` vector4 of four points ([`crate::fast::x4::fractal2d_vector4`]).
        unsafe fn mxr_fractal2d_vector4_x4(args: *const f32, out: *mut f32) {
            unsafe { crate::fast::x4::fractal2d_vector4(args, out) }
        }
        /// `noise3d` vector2 of four points ([`crate::fast::x4::noise3d_vector2`]).
        unsafe fn mxr_noise3d_vector2_x4(args: *const f32, out: *mut f32) {
            unsafe { crate::fast::x4::noise3d_vector2(args, out) }
        }
        /// `noise3d` vector4 of four points ([`crate::fast::x4::noise3d_vector4`]).
        unsafe fn mxr_noise3d_vector4_x4(args: *const f32, out: *mut f32) {
            unsafe { crate::fast::x4::noise3d_vector4(args, out) }
        }
        /// `fractal3d` vector2 of four points ([`crate::fast::x4::fractal3d_vector2`]).
        unsafe fn mxr_fractal3d_vector2_x4(args: *const f32, out: *mut f32) {
            unsafe { crate::fast::x4::fractal3d_vector2(args, out) }
        }
        /// `fractal3d` vector4 of four points ([`crate::fast::x4::fractal3d_vector4`]).
        unsafe fn mxr_fractal3d_vector4_x4(args: *const f32, out: *mut f32) {
            unsafe { crate::fast::x4::fractal3d_vector4(args, out) }
        }
        /// `fractal2d` float of four points ([`crate::fast::x4::fractal2d_float`]).
        unsafe fn mxr_fractal2d_float_x4(args: *const f32, out: *mut f32) {
            unsafe { crate::fast::x4::fractal2d_float(args, out) }
        }
        /// `fractal2d` vector3 of four points ([`crate::fast::x4::fractal2d_vector3`]).
        unsafe fn mxr_fractal2d_vector3_x4(args: *const f32, out: *mut f32) {
            unsafe { crate::fast::x4::fractal2d_vector3(args, out) }
        }
        /// `noise3d` float of four points ([`crate::fast::x4::noise3d_float`]).
        unsafe fn mxr_noise3d_float_x4(args: *const f32, out: *mut f32) {
            unsafe { crate::fast::x4::noise3d_float(args, out) }
        }
        /// `noise3d` vector3 of four points ([`crate::fast::x4::noise3d_vector3`]).
        unsafe fn mxr_noise3d_vector3_x4(args: *const f32, out: *mut f32) {
            unsafe { crate::fast::x4::noise3d_vector3(args, out) }
        }
        /// `fractal3d` float of four points ([`crate::fast::x4::fractal3d_float`]).
        unsafe fn mxr_fractal3d_float_x4(args: *const f32, out: *mut f32) {
            unsafe { crate::fast::x4::fractal3d_float(args, out) }
        }
        /// `fractal3d` vector3 of four points ([`crate::fast::x4::fractal3d_vector3`]).
        unsafe fn mxr_fractal3d_vector3_x4(args: *const f32, out: *mut f32) {
            unsafe { crate::fast::x4::fractal3d_vector3(args, out) }
        }
        /// `worleynoise2d` float of four points ([`crate::fast::x4::worleynoise2d`]).
        unsafe fn mxr_worleynoise2d_float_x4(args: *const f32, out: *mut f32) {
            unsafe { crate::fast::x4::worleynoise2d::<1>(args, out) }
        }
        /// `worleynoise2d` vector2 of four points ([`crate::fast::x4::worleynoise2d`]).
        unsafe fn mxr_worleynoise2d_vector2_x4(args: *const f32, out: *mut f32) {
            unsafe { crate::fast::x4::worleynoise2d::<2>(args, out) }
        }
        /// `worleynoise2d` vector3 of four points ([`crate::fast::x4::worleynoise2d`]).
        unsafe fn mxr_worleynoise2d_vector3_x4(args: *const f32, out: *mut f32) {
            unsafe { crate::fast::x4::worleynoise2d::<3>(args, out) }
        }
        /// `worleynoise3d` float of four points ([`crate::fast::x4::worleynoise3d`]).
        unsafe fn mxr_worleynoise3d_float_x4(args: *const f32, out: *mut f32) {
            unsafe { crate::fast::x4::worleynoise3d::<1>(args, out) }
        }
        /// `worleynoise3d` vector2 of four points ([`crate::fast::x4::worleynoise3d`]).
        unsafe fn mxr_worleynoise3d_vector2_x4(args: *const f32, out: *mut f32) {
            unsafe { crate::fast::x4::worleynoise3d::<2>(args, out) }
        }
        /// `worleynoise3d` vector3 of four points ([`crate::fast::x4::worleynoise3d`]).
        unsafe fn mxr_worleynoise3d_vector3_x4(args: *const f32, out: *mut f32) {
            unsafe { crate::fast::x4::worleynoise3d::<3>(args, out) }
        }
        /// `geompropvalue` ([`ShadingContext::geomprop_words`]): property `name` (`len`
        /// UTF-8 bytes) of `ctx` as `kind` with `lanes`; writes 4 words and returns 1 when
        /// the context has it, else 0 (and zeros).
        unsafe fn mxr_geomprop(
            ctx: *const ShadingContext, name: *const u8, len: i64, kind: i32, lanes: i32,
            out: *mut u32
        ) -> i32 {
            // SAFETY: the caller passes a live context and a string of `len` bytes.
            let (ctx, name) = unsafe {
                (&*ctx, std::slice::from_raw_parts(name, len.max(0) as usize))
            };
            let w = std::str::from_utf8(name)
                .ok()
                .and_then(|n| ctx.geomprop_words(n, kind, lanes.max(0) as usize));
            unsafe { store(out, w.unwrap_or([0; 4])) };
            w.is_some() as i32
        }
        /// [`hash1`] (result bits as `u32`).
        safe fn mxr_hash1(x: i32) -> u32 { hash1(x) }
        /// [`hash2`].
        safe fn mxr_hash2(x: i32, y: i32) -> u32 { hash2(x, y) }
        /// [`hash3`].
        safe fn mxr_hash3(x: i32, y: i32, z: i32) -> u32 { hash3(x, y, z) }
        /// [`hash4`].
        safe fn mxr_hash4(x: i32, y: i32, z: i32, w: i32) -> u32 { hash4(x, y, z, w) }
        /// [`hash5`].
        safe fn mxr_hash5(x: i32, y: i32, z: i32, w: i32, v: i32) -> u32 {
            hash5(x, y, z, w, v)
        }
    }
}
