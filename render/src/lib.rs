//! mxjit-render: a small CPU path tracer (BVH, next-event estimation with MIS) whose surfaces
//! a host shades, and [`bind`], how a renderer uses mxjit's public API to shade them.
//!
//! The host implements [`Shade`](crate::Shade) (for instance by evaluating a
//! compiled MaterialX material at the [`ShadingContext`](mxjit::ShadingContext) the
//! renderer fills) and returns the inputs of the renderer's BSDF,
//! [`SurfaceInputs`](crate::SurfaceInputs);
//! [`load_scene`](crate::load_scene) reads a scene file and asks the host for each
//! material it uses; [`render()`](crate::render()) renders it.
//!
//! ```no_run
//! use std::path::Path;
//! use std::sync::Arc;
//! use mxjit_render::{self as render, RenderOptions, Shade, SurfaceInputs};
//! use mxjit::ShadingContext;
//!
//! struct Grey;
//! impl Shade for Grey {
//!     fn shade(&self, _ctx: &ShadingContext) -> SurfaceInputs {
//!         SurfaceInputs { base_color: [0.5; 3], ..SurfaceInputs::default() }
//!     }
//! }
//!
//! let scene = render::load_scene(Path::new("scene.txt"), &mut |_doc, _material| {
//!     Ok(Arc::new(Grey) as Arc<dyn Shade>)
//! })
//! .unwrap();
//! let out = render::render(&scene, &RenderOptions::default());
//! out.write_exr(Path::new("out.exr")).unwrap();
//! println!("{:?} in {} shade calls", out.stats.wall_time, out.stats.shade_calls);
//! ```
//!
//! # What it does
//!
//! * Scenes: [`scene`](crate::scene) documents the file format (camera, materials,
//!   spheres, quads, OBJ meshes, quad area lights, an environment; transforms; samples,
//!   seed, depth).
//! * Geometry: a BVH (binned SAH) over all primitives; Möller-Trumbore triangles and
//!   parallelograms, numerically careful ray-sphere intersection in object space, ray
//!   origins offset off the surface by a few ulps (no self-intersection epsilon).
//! * Integration: unidirectional path tracing with next-event estimation at every
//!   scattering vertex, combined with BSDF sampling by multiple importance sampling (power
//!   heuristic), for the quad lights and the environment (a map is importance sampled by
//!   its luminance times sin(theta)); one light source per vertex is chosen with equal
//!   probability among the quad lights and the environment. Russian roulette from the
//!   third bounce on (survival probability `min(max(throughput), 0.95)`).
//! * The BSDF (module `bsdf`): Lambert diffuse plus GGX specular (height-correlated Smith
//!   G2, Schlick Fresnel, sampling of visible normals), the lobes picked by their
//!   estimated Fresnel weights; see [`SurfaceInputs`](crate::SurfaceInputs) for the
//!   parameters.
//! * Surfaces: a material's `opacity` is stochastic (a ray passes with probability
//!   `1 - opacity`; shadow rays are attenuated by `1 - opacity` of each surface they cross,
//!   which shades those surfaces too); `unlit` surfaces show their `emission` and end the
//!   path; other surfaces add their `emission` (at full weight: only quad lights and the
//!   environment are light-sampled, so their hits are MIS-weighted and surface emission
//!   is not) and scatter. Quad lights are pure emitters: a path that hits one ends there.
//!   All surfaces are two-sided: a back-side hit shades with the normals flipped toward
//!   the viewer (the shading context keeps the unflipped, outward normal).
//! * Pixels: box-filtered, jittered samples; each sample's random numbers come from a
//!   PCG32 seeded by (seed, pixel index, sample index), so an image is bit-identical for
//!   any number of threads. Tiles of 16 x 16 pixels run on a rayon pool.
//!
//! # The shading context
//!
//! At every hit the renderer fills: positions, shading normals, tangents and bitangents in
//! object and world space (the object's transform), texture coordinates (every set holds
//! the surface's (u, v, 0); the [`scene`](crate::scene) docs give the uv of each
//! shape), `frame` and `time` 0, `object_to_world` and `world_to_object` (row-major, row
//! vectors, as the context documents), no geometric colors or named properties, and the
//! footprint:
//!
//! * At a camera ray's hit (and along straight continuations through transparent
//!   surfaces) the rays through the film positions one pixel to the right (x) and one pixel
//!   down (y) of the sample are intersected with the hit's tangent plane; their offsets
//!   from the hit are `position_derivs` (dP/dx, dP/dy, in object then world space), and
//!   `footprint` = (du/dx, dv/dx, du/dy, dv/dy) are these offsets expressed in dP/du and
//!   dP/dv (least squares on the tangent plane). Image y grows downward.
//! * After a bounce the footprint is a cone: its width at the hit is the width at the
//!   previous vertex plus the path's spread angle times the distance; the spread starts
//!   at the angle of one pixel and grows at each bounce by 0.5 radian for a diffuse sample
//!   and by `min(2 alpha, 0.5)` for a specular one (a heuristic: no curvature). dP/dx and
//!   dP/dy are then the width along the tangent and the bitangent (isotropic).
//! * Shadow rays shade the surfaces they cross with the same cone footprint.

pub mod bind;
pub mod scene;

mod bsdf;
mod env;
mod geom;
mod integrator;
mod math;
mod rng;

use std::path::Path;
use std::time::Duration;

pub use scene::{load_scene, load_scene_str, MaterialLoader, Scene, SceneError, SceneMaterial};

/// What a material gives at a hit: the inputs of the example's BSDF.
///
/// [`Default`] is a grey (0.8) dielectric: metalness 0, roughness 0.5, specular 1, ior 1.5,
/// the interpolated normal, no emission, opaque, lit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfaceInputs {
    /// Diffuse albedo / metal F0 (linear RGB).
    pub base_color: [f32; 3],
    /// 0 dielectric .. 1 metal.
    pub metalness: f32,
    /// Perceptual specular roughness; GGX alpha = roughness^2 (clamped to >= 1e-3).
    pub roughness: f32,
    /// Dielectric specular weight (0..1; it scales the dielectric Fresnel).
    pub specular: f32,
    /// Dielectric F0 = ((ior-1)/(ior+1))^2.
    pub ior: f32,
    /// World-space shading normal (normalised by the renderer); `None`: the geometric or
    /// interpolated normal.
    pub normal: Option<[f32; 3]>,
    /// Emitted radiance (linear RGB).
    pub emission: [f32; 3],
    /// Coverage 0..1 (stochastic: a ray passes with probability 1 - opacity).
    pub opacity: f32,
    /// `surface_unlit`: the pixel sees `emission` only, no BSDF, no lights.
    pub unlit: bool,
}

impl Default for SurfaceInputs {
    fn default() -> Self {
        SurfaceInputs {
            base_color: [0.8; 3],
            metalness: 0.0,
            roughness: 0.5,
            specular: 1.0,
            ior: 1.5,
            normal: None,
            emission: [0.0; 3],
            opacity: 1.0,
            unlit: false,
        }
    }
}

/// A material as the renderer sees it: called at every hit, from many threads at once.
pub trait Shade: Send + Sync {
    /// The BSDF inputs at the shading point `ctx`.
    fn shade(&self, ctx: &mxjit::ShadingContext) -> SurfaceInputs;

    /// The BSDF inputs at every point of `ctxs` into `out` (as long): what the renderer
    /// calls for the camera rays' first hits of a tile. It must give each point
    /// [`Shade::shade`]'s result; the default calls it point by point, a compiled material
    /// evaluates four points per call (`CompiledMaterial::eval_batch`).
    fn shade_batch(&self, ctxs: &[mxjit::ShadingContext], out: &mut [SurfaceInputs]) {
        for (c, o) in ctxs.iter().zip(out) {
            *o = self.shade(c);
        }
    }
}

/// How to render (every field optional).
#[derive(Clone, Copy, Default)]
pub struct RenderOptions<'a> {
    /// Worker threads (`None` or 0: rayon's default, one per core).
    pub threads: Option<usize>,
    /// Samples per pixel, overriding the scene's `samples`.
    pub samples: Option<u32>,
    /// The seed, overriding the scene's `seed`.
    pub seed: Option<u64>,
    /// Called after each finished tile with (tiles done, tiles in all), from the worker
    /// threads.
    pub progress: Option<&'a (dyn Fn(usize, usize) + Sync)>,
    /// Shade every hit alone ([`Shade::shade`]). By default the first hits of a tile's
    /// camera rays of one sample are shaded together, material by material
    /// ([`Shade::shade_batch`]); the image is the same bits either way.
    pub per_hit_shading: bool,
}

impl std::fmt::Debug for RenderOptions<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RenderOptions")
            .field("threads", &self.threads)
            .field("samples", &self.samples)
            .field("seed", &self.seed)
            .field("progress", &self.progress.is_some())
            .field("per_hit_shading", &self.per_hit_shading)
            .finish()
    }
}

/// What a render measured.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RenderStats {
    /// Wall time of the whole render (tiles and assembling the image).
    pub wall_time: Duration,
    /// Time spent inside [`Shade::shade`], summed over threads (an `Instant` around each
    /// call).
    pub shade_time: Duration,
    /// Calls of [`Shade::shade`] (camera paths and shadow rays).
    pub shade_calls: u64,
    /// Samples per pixel rendered.
    pub samples_per_pixel: u32,
    /// Threads of the pool that rendered.
    pub threads: usize,
    /// Samples whose radiance was not finite (dropped: they count as black).
    pub nonfinite_samples: u64,
}

/// A rendered image: linear RGB, row-major, row 0 the top.
#[derive(Clone, Debug, PartialEq)]
pub struct RenderOutput {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// `width * height` linear RGB pixels.
    pub pixels: Vec<[f32; 3]>,
    /// What the render measured.
    pub stats: RenderStats,
}

impl RenderOutput {
    /// The pixel at column `x`, row `y` (row 0 the top).
    pub fn pixel(&self, x: usize, y: usize) -> [f32; 3] {
        self.pixels[y * self.width + x]
    }

    /// Writes the image as an OpenEXR file of 32-bit float R, G, B (linear).
    pub fn write_exr(&self, path: &Path) -> Result<(), String> {
        let w = self.width;
        exr::prelude::write_rgb_file(path, self.width, self.height, |x, y| {
            let p = self.pixels[y * w + x];
            (p[0], p[1], p[2])
        })
        .map_err(|e| format!("{}: {e}", path.display()))
    }

    /// The image as 8-bit sRGB (clamped to [0, 1], then encoded; NaN as 0).
    pub fn to_srgb8(&self) -> Vec<u8> {
        self.pixels
            .iter()
            .flat_map(|p| {
                p.map(|x| {
                    let x = if x.is_nan() { 0.0 } else { x };
                    (math::srgb_encode(x) * 255.0 + 0.5) as u8
                })
            })
            .collect()
    }

    /// Writes the image as an 8-bit sRGB PNG ([`RenderOutput::to_srgb8`]).
    pub fn write_png(&self, path: &Path) -> Result<(), String> {
        use image::codecs::png::PngEncoder;
        use image::ImageEncoder;
        let err = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
        let file = std::fs::File::create(path).map_err(|e| err(&e))?;
        PngEncoder::new(std::io::BufWriter::new(file))
            .write_image(
                &self.to_srgb8(),
                self.width as u32,
                self.height as u32,
                image::ExtendedColorType::Rgb8,
            )
            .map_err(|e| err(&e))
    }
}

/// Renders `scene`: see the [module docs](self) for what it computes. Deterministic: the
/// image depends on the scene, the samples and the seed only, not on the thread count.
pub fn render(scene: &Scene, opts: &RenderOptions) -> RenderOutput {
    integrator::render(scene, opts)
}
