//! The path tracer: camera rays, shading contexts with ray-differential footprints, next
//! event estimation with multiple importance sampling, Russian roulette, stochastic
//! opacity; tiles on a rayon pool.

use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use mxjit::runtime::context::MAX_TEXCOORDS;
use mxjit::ShadingContext;
use rayon::prelude::*;

use super::bsdf::Bsdf;
use super::geom::{Hit, Object, Prim, Ray, SurfacePoint};
use glam::Vec3;

use super::math::{offset_ray_origin, row_major_row_vectors};
use super::rng::Pcg32;
use super::scene::Scene;
use super::{RenderOptions, RenderOutput, RenderStats, Shade, SurfaceInputs};

/// Tiles are this many pixels square.
pub(crate) const TILE: usize = 16;
/// A path passes through at most this many surfaces (stochastic opacity) per segment, and
/// a shadow ray through at most this many; past it the path ends (the shadow ray is
/// blocked).
const MAX_PASSES: usize = 64;
/// Russian roulette starts after this many bounces.
const RR_DEPTH: u32 = 3;
/// The cone spread (radians) a diffuse bounce adds to a path's footprint; a specular one
/// adds `min(2 alpha, DIFFUSE_SPREAD)`.
const DIFFUSE_SPREAD: f32 = 0.5;

/// The camera: a pinhole at `pos` looking along `fwd`.
#[derive(Clone, Debug)]
pub(crate) struct Camera {
    pub pos: Vec3,
    pub fwd: Vec3,
    pub right: Vec3,
    pub up: Vec3,
    /// tan(vertical fov / 2).
    pub tan_half: f32,
}

impl Camera {
    /// The unit direction through film position (`fx`, `fy`) in pixels (row 0 the top).
    pub fn dir(&self, fx: f32, fy: f32, w: usize, h: usize) -> Vec3 {
        let aspect = w as f32 / h as f32;
        let sx = (2.0 * fx / w as f32 - 1.0) * self.tan_half * aspect;
        let sy = (1.0 - 2.0 * fy / h as f32) * self.tan_half;
        (self.fwd + self.right * sx + self.up * sy).normalize_or(self.fwd)
    }
}

/// How large a path's footprint is: the camera's differential rays (primary rays and
/// straight continuations of them) and a cone (width at the ray origin, spread angle).
#[derive(Clone, Copy, Debug)]
struct Footprint {
    /// Origin and direction of the rays one pixel right and one pixel down.
    diff: Option<(Vec3, Vec3, Vec3, Vec3)>,
    width: f32,
    spread: f32,
}

/// dP/dx and dP/dy as (du/dx, dv/dx) and (du/dy, dv/dy): least squares on the tangent plane.
fn uv_derivs(dpdu: Vec3, dpdv: Vec3, dpdx: Vec3, dpdy: Vec3) -> [f32; 4] {
    let (a, b, c) = (dpdu.dot(dpdu), dpdu.dot(dpdv), dpdv.dot(dpdv));
    let det = a * c - b * b;
    if det.abs() <= 1e-30 || !det.is_finite() {
        return [0.0; 4];
    }
    let inv = 1.0 / det;
    let solve = |d: Vec3| {
        let (p, q) = (dpdu.dot(d), dpdv.dot(d));
        ((c * p - b * q) * inv, (a * q - b * p) * inv)
    };
    let (dudx, dvdx) = solve(dpdx);
    let (dudy, dvdy) = solve(dpdy);
    let r = [dudx, dvdx, dudy, dvdy];
    if r.iter().all(|x| x.is_finite()) {
        r
    } else {
        [0.0; 4]
    }
}

/// The power heuristic (beta = 2) weight of `a` against `b`.
#[inline]
fn power_heuristic(a: f32, b: f32) -> f32 {
    let (a2, b2) = (a * a, b * b);
    if a2 + b2 > 0.0 && (a2 + b2).is_finite() {
        a2 / (a2 + b2)
    } else if a.is_infinite() {
        1.0
    } else {
        0.0
    }
}

/// Makes a material's answer safe to use: non-finite values to defaults, the normal unit.
fn sanitize(mut si: SurfaceInputs) -> SurfaceInputs {
    let fin = |x: f32, d: f32| if x.is_finite() { x } else { d };
    si.emission = si.emission.map(|x| fin(x, 0.0).max(0.0));
    si.opacity = fin(si.opacity, 1.0).clamp(0.0, 1.0);
    si.normal = si
        .normal
        .and_then(|n| Vec3::from_array(n).try_normalize())
        .map(|n| n.to_array());
    si
}

/// One thread's tracer with its statistics.
struct Tracer<'a> {
    scene: &'a Scene,
    shade_time: Duration,
    shade_calls: u64,
}

/// A light sample toward the shading point.
struct LightSample {
    wi: Vec3,
    radiance: Vec3,
    /// The solid-angle pdf including the light's selection probability.
    pdf: f32,
    dist: f32,
}

/// A camera ray's first surface hit, shaded with the tile's other first hits of its
/// material ([`Tracer::shade_first_hits`]).
struct First {
    hit: Hit,
    sp: SurfacePoint,
    si: SurfaceInputs,
}

impl<'a> Tracer<'a> {
    fn shade(&mut self, shader: &dyn Shade, ctx: &ShadingContext) -> SurfaceInputs {
        let t = Instant::now();
        let si = shader.shade(ctx);
        self.shade_time += t.elapsed();
        self.shade_calls += 1;
        sanitize(si)
    }

    /// The object, surface point and shading context of `hit` of `ray` on a surface (`None`
    /// for a light or a hit with no surface).
    fn hit_context(
        &self,
        ray: &Ray,
        hit: &Hit,
        fp: &Footprint,
    ) -> Option<(usize, SurfacePoint, ShadingContext)> {
        let g = &self.scene.geometry;
        if let Prim::Light(_) = hit.prim {
            return None;
        }
        let (oi, sp) = g.surface(ray, hit)?;
        let (dpdx, dpdy) = Self::position_derivs(fp, hit.t, &sp);
        let ctx = Self::context(&g.objects[oi], &sp, dpdx, dpdy);
        Some((oi, sp, ctx))
    }

    /// The first hits of camera rays `rays` (ray and footprint), each shaded: the hits of
    /// one material go to its [`Shade::shade_batch`] together, in ray order. `None` where
    /// a ray hits no surface ([`Tracer::trace`] then starts from the ray itself).
    fn shade_first_hits(&mut self, rays: &[(Ray, Footprint)]) -> Vec<Option<First>> {
        let scene = self.scene;
        let g = &scene.geometry;
        let mut firsts: Vec<Option<First>> = Vec::with_capacity(rays.len());
        // Per shader: the contexts, and which ray each is.
        let mut groups: Vec<(Vec<ShadingContext>, Vec<usize>)> =
            (0..scene.shaders.len()).map(|_| (vec![], vec![])).collect();
        for (k, (ray, fp)) in rays.iter().enumerate() {
            let first = g.intersect(ray, f32::INFINITY).and_then(|hit| {
                let (object, sp, ctx) = self.hit_context(ray, &hit, fp)?;
                let group = &mut groups[g.objects[object].shader];
                group.0.push(ctx);
                group.1.push(k);
                Some(First {
                    hit,
                    sp,
                    si: SurfaceInputs::default(),
                })
            });
            firsts.push(first);
        }
        let mut out = vec![];
        for (shader, (ctxs, rays)) in scene.shaders.iter().zip(&groups) {
            if ctxs.is_empty() {
                continue;
            }
            out.clear();
            out.resize(ctxs.len(), SurfaceInputs::default());
            let t = Instant::now();
            shader.shade_batch(ctxs, &mut out);
            self.shade_time += t.elapsed();
            self.shade_calls += ctxs.len() as u64;
            for (&k, si) in rays.iter().zip(&out) {
                if let Some(f) = &mut firsts[k] {
                    f.si = sanitize(*si);
                }
            }
        }
        firsts
    }

    /// The shading context of a surface point with position derivatives `dpdx`, `dpdy`.
    fn context(obj: &Object, sp: &SurfacePoint, dpdx: Vec3, dpdy: Vec3) -> ShadingContext {
        let xf = &obj.xf;
        let uvw = [sp.uv[0], sp.uv[1], 0.0];
        ShadingContext {
            position_object: sp.p_obj.to_array(),
            position_world: sp.p.to_array(),
            normal_object: sp.n_obj.to_array(),
            normal_world: sp.ns.to_array(),
            tangent_object: sp.tangent_obj.to_array(),
            tangent_world: sp.tangent.to_array(),
            bitangent_object: sp.bitangent_obj.to_array(),
            bitangent_world: sp.bitangent.to_array(),
            texcoord: [uvw; MAX_TEXCOORDS],
            frame: 0.0,
            time: 0.0,
            object_to_world: row_major_row_vectors(&xf.to_world),
            world_to_object: row_major_row_vectors(&xf.to_object),
            footprint: uv_derivs(sp.dpdu, sp.dpdv, dpdx, dpdy),
            position_derivs: [
                xf.to_object.transform_vector3(dpdx).to_array(),
                xf.to_object.transform_vector3(dpdy).to_array(),
                dpdx.to_array(),
                dpdy.to_array(),
            ],
            ..ShadingContext::default()
        }
    }

    /// dP/dx, dP/dy at a hit at distance `t` along the ray: the differential rays traced to
    /// the hit's tangent plane, or the cone's width along the tangent and bitangent.
    fn position_derivs(fp: &Footprint, t: f32, sp: &SurfacePoint) -> (Vec3, Vec3) {
        if let Some((ox, dx, oy, dy)) = fp.diff {
            let n = sp.ng;
            let (ndx, ndy) = (n.dot(dx), n.dot(dy));
            if ndx.abs() > 1e-12 && ndy.abs() > 1e-12 {
                let tx = n.dot(sp.p - ox) / ndx;
                let ty = n.dot(sp.p - oy) / ndy;
                let px = ox + dx * tx - sp.p;
                let py = oy + dy * ty - sp.p;
                if px.is_finite() && py.is_finite() {
                    return (px, py);
                }
            }
        }
        let w = fp.width + fp.spread * t;
        (sp.tangent * w, sp.bitangent * w)
    }

    /// The fraction of light that passes from `o` along `d` up to `tmax`: lights block,
    /// objects let `1 - opacity` through (their materials are shaded for it).
    fn transmittance(&mut self, o: Vec3, d: Vec3, tmax: f32, fp_width: f32, spread: f32) -> f32 {
        let g = &self.scene.geometry;
        let (mut o, mut tmax, mut width) = (o, tmax, fp_width);
        let mut tr = 1.0f32;
        for _ in 0..MAX_PASSES {
            let ray = Ray::new(o, d);
            let Some(hit) = g.intersect(&ray, tmax) else {
                return tr;
            };
            let Some((oi, sp)) = g.surface(&ray, &hit) else {
                return 0.0; // a light
            };
            let obj = &g.objects[oi];
            let w = width + spread * hit.t;
            let ctx = Self::context(obj, &sp, sp.tangent * w, sp.bitangent * w);
            let si = self.shade(&*self.scene.shaders[obj.shader], &ctx);
            tr *= 1.0 - si.opacity;
            if tr <= 0.0 {
                return 0.0;
            }
            let side = if sp.ng.dot(d) > 0.0 { sp.ng } else { -sp.ng };
            o = offset_ray_origin(sp.p, side);
            tmax -= hit.t;
            width = w;
        }
        0.0
    }

    /// The number of light sources sampled by next-event estimation (quad lights and a
    /// non-black environment), each picked with equal probability.
    fn light_sources(&self) -> usize {
        self.scene.geometry.lights.len() + usize::from(!self.scene.env.is_black())
    }

    fn sample_light(&self, p: Vec3, rng: &mut Pcg32) -> Option<LightSample> {
        let n = self.light_sources();
        if n == 0 {
            return None;
        }
        let pick = ((rng.next_f32() * n as f32) as usize).min(n - 1);
        let u = rng.next_2d();
        let lights = &self.scene.geometry.lights;
        if pick < lights.len() {
            let l = &lights[pick];
            let q = l.p0 + l.e1 * u.0 + l.e2 * u.1;
            let to = q - p;
            let d2 = to.length_squared();
            let dist = d2.sqrt();
            if dist <= 0.0 || !dist.is_finite() {
                return None;
            }
            let wi = to * dist.recip();
            let radiance = l.emitted(wi);
            let cos_l = l.n.dot(wi).abs();
            if radiance == Vec3::ZERO || cos_l <= 0.0 {
                return None;
            }
            let pdf = d2 / (l.area * cos_l) / n as f32;
            Some(LightSample {
                wi,
                radiance,
                pdf,
                dist,
            })
        } else {
            let (wi, radiance, pdf) = self.scene.env.sample(u)?;
            Some(LightSample {
                wi,
                radiance,
                pdf: pdf / n as f32,
                dist: f32::INFINITY,
            })
        }
    }

    /// The radiance along one camera ray, whose first surface hit is `first` when it was
    /// shaded already.
    fn trace(
        &mut self,
        ray: Ray,
        mut fp: Footprint,
        rng: &mut Pcg32,
        mut first: Option<First>,
    ) -> Vec3 {
        let scene = self.scene;
        let g = &scene.geometry;
        let n_sources = self.light_sources() as f32;
        let mut radiance = Vec3::ZERO;
        let mut beta = Vec3::ONE;
        let mut ray = ray;
        // The pdf of the BSDF sample that spawned `ray` (None: a camera ray).
        let mut prev_pdf: Option<f32> = None;
        let mut depth = 0u32;
        let mut passes = 0usize;
        loop {
            let (hit, sp, si) = if let Some(f) = first.take() {
                (f.hit, f.sp, f.si)
            } else {
                let hit: Option<Hit> = g.intersect(&ray, f32::INFINITY);
                let Some(hit) = hit else {
                    let le = scene.env.radiance(ray.d);
                    if le != Vec3::ZERO {
                        let w = match prev_pdf {
                            Some(p) => power_heuristic(p, scene.env.pdf(ray.d) / n_sources),
                            None => 1.0,
                        };
                        radiance += beta * le * w;
                    }
                    break;
                };
                if let Prim::Light(li) = hit.prim {
                    let l = &g.lights[li as usize];
                    let le = l.emitted(ray.d);
                    if le != Vec3::ZERO {
                        let w = match prev_pdf {
                            Some(p) => {
                                let cos_l = l.n.dot(ray.d).abs();
                                let pdf_l = hit.t * hit.t / (l.area * cos_l) / n_sources;
                                power_heuristic(p, pdf_l)
                            }
                            None => 1.0,
                        };
                        radiance += beta * le * w;
                    }
                    break; // lights do not reflect
                }
                let Some((oi, sp, ctx)) = self.hit_context(&ray, &hit, &fp) else {
                    break;
                };
                let si = self.shade(&*scene.shaders[g.objects[oi].shader], &ctx);
                (hit, sp, si)
            };
            let wo = -ray.d;
            let front = sp.ng.dot(wo) >= 0.0;
            let ng = if front { sp.ng } else { -sp.ng };
            // Stochastic opacity: the ray passes with probability 1 - opacity.
            if si.opacity < 1.0 && rng.next_f32() >= si.opacity {
                passes += 1;
                if passes > MAX_PASSES {
                    break;
                }
                fp.width += fp.spread * hit.t;
                ray = Ray::new(offset_ray_origin(sp.p, -ng), ray.d);
                continue;
            }
            passes = 0;
            if si.unlit {
                radiance += beta * Vec3::from_array(si.emission);
                break;
            }
            // Emission of a surface that is not a light: no light sampling reaches it.
            radiance += beta * Vec3::from_array(si.emission);
            if depth >= scene.max_depth {
                break;
            }
            let ns = si.normal.map(Vec3::from_array).unwrap_or(sp.ns);
            let ns = if front { ns } else { -ns };
            let bsdf = Bsdf::new(&si, ng, ns, wo);
            let origin = offset_ray_origin(sp.p, ng);
            let width = fp.width + fp.spread * hit.t;

            // Next-event estimation.
            if let Some(ls) = self.sample_light(sp.p, rng) {
                let (f, bsdf_pdf) = bsdf.eval(ls.wi);
                if f != Vec3::ZERO {
                    let cos = ls.wi.dot(bsdf.normal()).max(0.0);
                    let tmax = if ls.dist.is_finite() {
                        ls.dist * (1.0 - 1e-4)
                    } else {
                        ls.dist
                    };
                    let contrib = beta * f * ls.radiance * (cos / ls.pdf);
                    if contrib != Vec3::ZERO && contrib.is_finite() {
                        let tr = self.transmittance(origin, ls.wi, tmax, width, fp.spread);
                        if tr > 0.0 {
                            radiance += contrib * (tr * power_heuristic(ls.pdf, bsdf_pdf));
                        }
                    }
                }
            }

            // The BSDF sample continues the path.
            let lobe = rng.next_f32();
            let u = rng.next_2d();
            let Some(s) = bsdf.sample(lobe, u) else {
                break;
            };
            beta *= s.weight;
            prev_pdf = Some(s.pdf);
            depth += 1;
            fp = Footprint {
                diff: None,
                width,
                spread: fp.spread
                    + if s.specular {
                        (2.0 * bsdf.alpha).min(DIFFUSE_SPREAD)
                    } else {
                        DIFFUSE_SPREAD
                    },
            };
            if depth >= RR_DEPTH {
                let p = beta.max_element().min(0.95);
                if p.is_nan() || p <= 0.0 || rng.next_f32() >= p {
                    break;
                }
                beta *= p.recip();
            }
            if beta == Vec3::ZERO || !beta.is_finite() {
                break;
            }
            ray = Ray::new(origin, s.wi);
        }
        radiance
    }
}

/// Renders `scene` (see [`super::render`]).
pub(crate) fn render(scene: &Scene, opts: &RenderOptions) -> RenderOutput {
    let start = Instant::now();
    let (w, h) = (scene.width, scene.height);
    let spp = opts.samples.unwrap_or(scene.samples).max(1);
    let seed = opts.seed.unwrap_or(scene.seed);
    let tiles: Vec<(usize, usize)> = (0..h.div_ceil(TILE))
        .flat_map(|ty| (0..w.div_ceil(TILE)).map(move |tx| (tx * TILE, ty * TILE)))
        .collect();
    let total = tiles.len();
    let done = AtomicUsize::new(0);
    let shade_ns = AtomicU64::new(0);
    let shade_calls = AtomicU64::new(0);
    let nonfinite = AtomicU64::new(0);
    let cam = &scene.camera;
    // The angle one pixel subtends at the image center.
    let spread0 = 2.0 * cam.tan_half / h as f32;

    let render_tile = |&(x0, y0): &(usize, usize)| -> Vec<[f32; 3]> {
        let mut tracer = Tracer {
            scene,
            shade_time: Duration::ZERO,
            shade_calls: 0,
        };
        let (x1, y1) = ((x0 + TILE).min(w), (y0 + TILE).min(h));
        let mut out = Vec::with_capacity((x1 - x0) * (y1 - y0));
        let mut bad = 0u64;
        // Sample by sample over the tile's pixels: the camera rays of one sample are shaded
        // at their first hits together ([`Tracer::shade_first_hits`]). Each sample has its
        // own generator and each pixel sums its samples in order, as one pixel at a time.
        let pixels: Vec<(usize, usize)> = (y0..y1)
            .flat_map(|y| (x0..x1).map(move |x| (x, y)))
            .collect();
        let mut sums = vec![[0f64; 3]; pixels.len()];
        for s in 0..spp {
            let mut rngs = Vec::with_capacity(pixels.len());
            let mut rays = Vec::with_capacity(pixels.len());
            for &(x, y) in &pixels {
                let pixel = (y * w + x) as u64;
                let mut rng = Pcg32::for_sample(seed, pixel, s as u64);
                let (jx, jy) = rng.next_2d();
                let (fx, fy) = (x as f32 + jx, y as f32 + jy);
                let d = cam.dir(fx, fy, w, h);
                let dx = cam.dir(fx + 1.0, fy, w, h);
                let dy = cam.dir(fx, fy + 1.0, w, h);
                let fp = Footprint {
                    diff: Some((cam.pos, dx, cam.pos, dy)),
                    width: 0.0,
                    spread: spread0,
                };
                rngs.push(rng);
                rays.push((Ray::new(cam.pos, d), fp));
            }
            let firsts: Vec<Option<First>> = if opts.per_hit_shading {
                rays.iter().map(|_| None).collect()
            } else {
                tracer.shade_first_hits(&rays)
            };
            for (((sum, rng), (ray, fp)), first) in
                sums.iter_mut().zip(&mut rngs).zip(rays).zip(firsts)
            {
                let l = tracer.trace(ray, fp, rng, first);
                if l.is_finite() {
                    sum[0] += l.x as f64;
                    sum[1] += l.y as f64;
                    sum[2] += l.z as f64;
                } else {
                    bad += 1;
                }
            }
        }
        let n = spp as f64;
        for sum in &sums {
            out.push([
                (sum[0] / n) as f32,
                (sum[1] / n) as f32,
                (sum[2] / n) as f32,
            ]);
        }
        shade_ns.fetch_add(tracer.shade_time.as_nanos() as u64, Ordering::Relaxed);
        shade_calls.fetch_add(tracer.shade_calls, Ordering::Relaxed);
        nonfinite.fetch_add(bad, Ordering::Relaxed);
        let k = done.fetch_add(1, Ordering::Relaxed) + 1;
        if let Some(p) = opts.progress {
            p(k, total);
        }
        out
    };

    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(opts.threads.unwrap_or(0))
        .build();
    let (results, threads): (Vec<Vec<[f32; 3]>>, usize) = match pool {
        Ok(pool) => (
            pool.install(|| tiles.par_iter().map(render_tile).collect()),
            pool.current_num_threads(),
        ),
        // No pool: render on this thread.
        Err(_) => (tiles.iter().map(render_tile).collect(), 1),
    };
    let mut pixels = vec![[0f32; 3]; w * h];
    for (&(x0, y0), tile) in tiles.iter().zip(&results) {
        let tw = (x0 + TILE).min(w) - x0;
        for (k, px) in tile.iter().enumerate() {
            pixels[(y0 + k / tw) * w + x0 + k % tw] = *px;
        }
    }
    RenderOutput {
        width: w,
        height: h,
        pixels,
        stats: RenderStats {
            wall_time: start.elapsed(),
            shade_time: Duration::from_nanos(shade_ns.load(Ordering::Relaxed)),
            shade_calls: shade_calls.load(Ordering::Relaxed),
            samples_per_pixel: spp,
            threads,
            nonfinite_samples: nonfinite.load(Ordering::Relaxed),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::vec3;

    #[test]
    fn uv_derivs_of_a_scaled_plane() {
        // u = x / 2, v = y / 4: dP/du = (2, 0, 0), dP/dv = (0, 4, 0).
        let f = uv_derivs(
            vec3(2.0, 0.0, 0.0),
            vec3(0.0, 4.0, 0.0),
            vec3(0.2, 0.4, 0.0),
            vec3(0.0, -0.8, 0.0),
        );
        let want = [0.1, 0.1, 0.0, -0.2];
        for (a, b) in f.iter().zip(want) {
            assert!((a - b).abs() < 1e-6, "{f:?}");
        }
    }
}
