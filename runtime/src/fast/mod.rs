//! Fast f32 paths of the noise functions: SSE2 Perlin (four lattice corners per
//! instruction), AVX2 fbm (eight octaves per instruction) and SSE2/AVX2 Worley (four or eight
//! cells per instruction), AVX2 chosen at run time. Each is bit-identical to the
//! scalar generic function it replaces (tested here over random and extreme inputs, and
//! end to end by the JIT's differential tests). The JIT's node entries (abi.rs) use them
//! through [`Fast`]; the interpreter keeps the scalar functions as the reference. [`x4`]
//! has the four-point entries of the JIT's batch function for the 3D noise nodes, over the
//! four-point Perlin and Worley functions.

pub mod perlin;
mod simd;
pub mod worley;
pub mod x4;

use crate::noise::{self, Leaves};

/// The fast leaves: SSE2 Perlin and Worley noise in f32 ([`perlin`], [`worley`]); the scalar
/// functions in f64. The same bits as [`noise::Scalar`] for every input.
pub struct Fast;

impl Leaves<f32> for Fast {
    #[inline(always)]
    fn perlin3(p: [f32; 3]) -> f32 {
        perlin::perlin3_f32(p)
    }
    #[inline(always)]
    fn perlin3_vec3(p: [f32; 3]) -> [f32; 3] {
        perlin::perlin3_vec3_f32(p)
    }
    #[inline(always)]
    fn worley3<const N: usize>(p: [f32; 3], jitter: f32, style: i32, metric: i32) -> [f32; N] {
        worley::worley3_f32(p, jitter, style, metric)
    }
    #[inline(always)]
    fn fbm3_vec3(p: [f32; 3], octaves: i32, lacunarity: f32, diminish: f32) -> [f32; 3] {
        perlin::fbm3_vec3_f32(p, octaves, lacunarity, diminish)
    }
}

impl Leaves<f64> for Fast {
    #[inline(always)]
    fn perlin3(p: [f64; 3]) -> f64 {
        noise::perlin3(p)
    }
    #[inline(always)]
    fn perlin3_vec3(p: [f64; 3]) -> [f64; 3] {
        noise::perlin3_vec3(p)
    }
    #[inline(always)]
    fn worley3<const N: usize>(p: [f64; 3], jitter: f64, style: i32, metric: i32) -> [f64; N] {
        noise::worley3(p, jitter, style, metric)
    }
}
