//! Geometry: spheres, parallelograms (quads and quad lights) and triangle meshes, their
//! ray intersection, their surface frames at a hit, and the BVH over all of them.
//!
//! * A sphere is intersected in object space (the ray is taken through the object's
//!   inverse transform without renormalising, so `t` is the world ray's), with the
//!   numerically careful quadratic of Haines et al. ("Precision Improvements for Ray /
//!   Sphere Intersection", Ray Tracing Gems, 2019); any affine transform works (an
//!   ellipsoid under non-uniform scale).
//! * Triangles and parallelograms use Möller-Trumbore (a parallelogram accepts both
//!   barycentrics in [0, 1]); they are stored in world space.
//! * Secondary rays start at [`offset_ray_origin`](super::math::offset_ray_origin) of the
//!   hit point, so no `t` epsilon is needed.
//! * The BVH is built with a binned surface-area heuristic (16 bins per axis, leaves of at
//!   most 4 primitives) and traversed front to back with a stack.

use std::f32::consts::PI;

use glam::{vec3, Vec3};

use super::math::{Aabb, Transform};

/// A ray with its reciprocal direction.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Ray {
    pub o: Vec3,
    pub d: Vec3,
    pub inv_d: Vec3,
}

impl Ray {
    pub fn new(o: Vec3, d: Vec3) -> Ray {
        Ray {
            o,
            d,
            inv_d: d.recip(),
        }
    }
}

/// An object's shape.
#[derive(Clone, Debug)]
pub(crate) enum Shape {
    /// A sphere of this radius about the object-space origin.
    Sphere { radius: f32 },
    /// A parallelogram: corner `p0` and edges `e1` (u) and `e2` (v), world space.
    Quad {
        p0: Vec3,
        e1: Vec3,
        e2: Vec3,
        n: Vec3,
    },
    /// A triangle mesh in world space.
    Mesh(Mesh),
}

/// A triangle mesh in world space (normals unit length; both optional per mesh).
#[derive(Clone, Debug, Default)]
pub(crate) struct Mesh {
    pub positions: Vec<Vec3>,
    pub normals: Option<Vec<Vec3>>,
    pub uvs: Option<Vec<[f32; 2]>>,
    pub tris: Vec<[u32; 3]>,
}

/// A shaded object.
#[derive(Clone, Debug)]
pub(crate) struct Object {
    pub shape: Shape,
    pub xf: Transform,
    /// Index into the scene's shaders.
    pub shader: usize,
}

/// A quad area light.
#[derive(Clone, Debug)]
pub(crate) struct QuadLight {
    pub p0: Vec3,
    pub e1: Vec3,
    pub e2: Vec3,
    /// The emitting side's unit normal.
    pub n: Vec3,
    pub area: f32,
    pub radiance: Vec3,
    pub two_sided: bool,
}

impl QuadLight {
    /// The radiance leaving the light toward `-dir` (a ray with direction `dir` hits it).
    pub fn emitted(&self, dir: Vec3) -> Vec3 {
        if self.two_sided || self.n.dot(dir) < 0.0 {
            self.radiance
        } else {
            Vec3::ZERO
        }
    }
}

/// What a BVH leaf refers to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Prim {
    /// Object `0` (a sphere or a quad).
    Object(u32),
    /// Triangle `1` of mesh object `0`.
    Tri(u32, u32),
    /// Quad light `0`.
    Light(u32),
}

/// The nearest hit of a ray.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Hit {
    pub t: f32,
    pub prim: Prim,
    /// Barycentrics (triangles) or the parallelogram's (u, v).
    pub b1: f32,
    pub b2: f32,
}

/// Möller-Trumbore; `quad` accepts the parallelogram.
#[inline]
fn intersect_tri(
    ray: &Ray,
    p0: Vec3,
    e1: Vec3,
    e2: Vec3,
    quad: bool,
    tmax: f32,
) -> Option<(f32, f32, f32)> {
    let pv = ray.d.cross(e2);
    let det = e1.dot(pv);
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    let inv = 1.0 / det;
    let tv = ray.o - p0;
    let u = tv.dot(pv) * inv;
    if !(0.0..=1.0).contains(&u) {
        return None;
    }
    let qv = tv.cross(e1);
    let v = ray.d.dot(qv) * inv;
    if v < 0.0 || (if quad { v > 1.0 } else { u + v > 1.0 }) {
        return None;
    }
    let t = e2.dot(qv) * inv;
    if t > 0.0 && t < tmax {
        Some((t, u, v))
    } else {
        None
    }
}

/// The sphere's nearest root in (0, tmax) of the object-space ray (o, d).
#[inline]
fn intersect_sphere(o: Vec3, d: Vec3, r: f32, tmax: f32) -> Option<f32> {
    let a = d.dot(d);
    if a == 0.0 {
        return None;
    }
    let b = o.dot(d);
    let c = o.dot(o) - r * r;
    let l = o - d * (b / a);
    let disc = a * (r * r - l.dot(l));
    if disc < 0.0 {
        return None;
    }
    let q = -(b + disc.sqrt().copysign(b));
    let (mut t0, mut t1) = (q / a, if q != 0.0 { c / q } else { q / a });
    if t0 > t1 {
        std::mem::swap(&mut t0, &mut t1);
    }
    if t0 > 0.0 && t0 < tmax {
        Some(t0)
    } else if t1 > 0.0 && t1 < tmax {
        Some(t1)
    } else {
        None
    }
}

/// The surface at a hit, with everything the shading context and the BSDF need (world
/// space unless named `_obj`).
#[derive(Clone, Debug)]
pub(crate) struct SurfacePoint {
    pub p: Vec3,
    pub p_obj: Vec3,
    /// The geometric normal (unit; outward for spheres, the transformed +z for quads, the
    /// side of the interpolated normals for meshes that have them).
    pub ng: Vec3,
    /// The interpolated shading normal (unit).
    pub ns: Vec3,
    pub n_obj: Vec3,
    pub uv: [f32; 2],
    pub dpdu: Vec3,
    pub dpdv: Vec3,
    pub tangent: Vec3,
    pub bitangent: Vec3,
    pub tangent_obj: Vec3,
    pub bitangent_obj: Vec3,
}

/// All the geometry of a scene with its BVH.
#[derive(Clone, Debug, Default)]
pub(crate) struct Geometry {
    pub objects: Vec<Object>,
    pub lights: Vec<QuadLight>,
    prims: Vec<Prim>,
    nodes: Vec<Node>,
}

#[derive(Clone, Copy, Debug)]
struct Node {
    bounds: Aabb,
    /// Leaf: the first primitive; interior: the left child (the right one follows it).
    first: u32,
    /// Primitives of a leaf; 0 for an interior node.
    count: u32,
}

const BINS: usize = 16;
const MAX_LEAF: usize = 4;
const MAX_DEPTH: usize = 56;

impl Geometry {
    /// Builds the BVH over the objects and lights.
    pub fn new(objects: Vec<Object>, lights: Vec<QuadLight>) -> Geometry {
        let mut prims = vec![];
        for (i, o) in objects.iter().enumerate() {
            match &o.shape {
                Shape::Mesh(m) => {
                    prims.extend((0..m.tris.len() as u32).map(|t| Prim::Tri(i as u32, t)))
                }
                _ => prims.push(Prim::Object(i as u32)),
            }
        }
        prims.extend((0..lights.len() as u32).map(Prim::Light));
        let mut g = Geometry {
            objects,
            lights,
            prims: vec![],
            nodes: vec![],
        };
        let bounds: Vec<Aabb> = prims.iter().map(|p| g.prim_bounds(*p)).collect();
        let centroids: Vec<Vec3> = bounds.iter().map(|b| b.centroid()).collect();
        let mut order: Vec<u32> = (0..prims.len() as u32).collect();
        if !prims.is_empty() {
            g.nodes.push(Node {
                bounds: Aabb::EMPTY,
                first: 0,
                count: 0,
            });
            g.build(0, &mut order, 0, &bounds, &centroids, 0);
        }
        g.prims = order.iter().map(|&i| prims[i as usize]).collect();
        g
    }

    /// The number of primitives (triangles, spheres, quads, lights).
    pub fn prim_count(&self) -> usize {
        self.prims.len()
    }

    fn prim_bounds(&self, p: Prim) -> Aabb {
        match p {
            Prim::Object(i) => {
                let o = &self.objects[i as usize];
                match &o.shape {
                    Shape::Sphere { radius } => {
                        let mut b = Aabb::EMPTY;
                        for k in 0..8 {
                            let c = vec3(
                                if k & 1 == 0 { -radius } else { *radius },
                                if k & 2 == 0 { -radius } else { *radius },
                                if k & 4 == 0 { -radius } else { *radius },
                            );
                            b = b.grow(o.xf.to_world.transform_point3(c));
                        }
                        b
                    }
                    Shape::Quad { p0, e1, e2, .. } => Aabb::EMPTY
                        .grow(*p0)
                        .grow(*p0 + *e1)
                        .grow(*p0 + *e2)
                        .grow(*p0 + *e1 + *e2),
                    Shape::Mesh(_) => Aabb::EMPTY,
                }
            }
            Prim::Tri(i, t) => {
                let Shape::Mesh(m) = &self.objects[i as usize].shape else {
                    return Aabb::EMPTY;
                };
                let [a, b, c] = m.tris[t as usize];
                Aabb::EMPTY
                    .grow(m.positions[a as usize])
                    .grow(m.positions[b as usize])
                    .grow(m.positions[c as usize])
            }
            Prim::Light(i) => {
                let l = &self.lights[i as usize];
                Aabb::EMPTY
                    .grow(l.p0)
                    .grow(l.p0 + l.e1)
                    .grow(l.p0 + l.e2)
                    .grow(l.p0 + l.e1 + l.e2)
            }
        }
    }

    /// Builds node `ni` at `depth` over `order[..]` (starting at primitive `offset`).
    #[allow(clippy::needless_range_loop)] // `axis` indexes vectors' components
    fn build(
        &mut self,
        ni: usize,
        order: &mut [u32],
        offset: usize,
        bounds: &[Aabb],
        cent: &[Vec3],
        depth: usize,
    ) {
        let mut bb = Aabb::EMPTY;
        let mut cb = Aabb::EMPTY;
        for &i in order.iter() {
            bb = bb.union(&bounds[i as usize]);
            cb = cb.grow(cent[i as usize]);
        }
        self.nodes[ni].bounds = bb;
        let n = order.len();
        let make_leaf = |nodes: &mut Vec<Node>| {
            nodes[ni].first = offset as u32;
            nodes[ni].count = n as u32;
        };
        // The depth bound keeps traversal within its fixed stack.
        if n <= MAX_LEAF || depth >= MAX_DEPTH {
            return make_leaf(&mut self.nodes);
        }
        // Binned SAH over the axes with a centroid extent.
        let mut best: Option<(f32, usize, usize)> = None; // (cost, axis, split bin)
        for axis in 0..3 {
            let (lo, hi) = (cb.min[axis], cb.max[axis]);
            if hi - lo <= 0.0 || !(hi - lo).is_finite() {
                continue;
            }
            let scale = BINS as f32 / (hi - lo);
            let mut counts = [0usize; BINS];
            let mut boxes = [Aabb::EMPTY; BINS];
            for &i in order.iter() {
                let b = (((cent[i as usize][axis] - lo) * scale) as usize).min(BINS - 1);
                counts[b] += 1;
                boxes[b] = boxes[b].union(&bounds[i as usize]);
            }
            let mut right_area = [0f32; BINS];
            let mut right_count = [0usize; BINS];
            let (mut acc, mut cnt) = (Aabb::EMPTY, 0);
            for b in (1..BINS).rev() {
                acc = acc.union(&boxes[b]);
                cnt += counts[b];
                right_area[b] = acc.half_area();
                right_count[b] = cnt;
            }
            let (mut acc, mut cnt) = (Aabb::EMPTY, 0);
            for b in 1..BINS {
                acc = acc.union(&boxes[b - 1]);
                cnt += counts[b - 1];
                if cnt == 0 || right_count[b] == 0 {
                    continue;
                }
                let cost = acc.half_area() * cnt as f32 + right_area[b] * right_count[b] as f32;
                if best.is_none_or(|(c, _, _)| cost < c) {
                    best = Some((cost, axis, b));
                }
            }
        }
        let mid = match best {
            Some((cost, axis, bin)) => {
                let leaf_cost = bb.half_area() * n as f32;
                // Traversal costs about as much as one intersection.
                if cost + bb.half_area() >= leaf_cost && n <= 2 * MAX_LEAF {
                    return make_leaf(&mut self.nodes);
                }
                let (lo, hi) = (cb.min[axis], cb.max[axis]);
                let scale = BINS as f32 / (hi - lo);
                let mut l = 0;
                for k in 0..n {
                    let i = order[k] as usize;
                    let b = (((cent[i][axis] - lo) * scale) as usize).min(BINS - 1);
                    if b < bin {
                        order.swap(k, l);
                        l += 1;
                    }
                }
                l
            }
            None => n / 2, // all centroids coincide: split in the middle
        };
        let mid = if mid == 0 || mid == n { n / 2 } else { mid };
        let left = self.nodes.len();
        let blank = Node {
            bounds: Aabb::EMPTY,
            first: 0,
            count: 0,
        };
        self.nodes.push(blank);
        self.nodes.push(blank);
        self.nodes[ni].first = left as u32;
        self.nodes[ni].count = 0;
        let (lo, hi) = order.split_at_mut(mid);
        self.build(left, lo, offset, bounds, cent, depth + 1);
        self.build(left + 1, hi, offset + mid, bounds, cent, depth + 1);
    }

    #[inline]
    fn slab(b: &Aabb, ray: &Ray, tmax: f32) -> Option<f32> {
        let t0 = (b.min - ray.o) * ray.inv_d;
        let t1 = (b.max - ray.o) * ray.inv_d;
        // Per axis with `f32::min` and `max`, which ignore a NaN (0 * inf: the ray lies in
        // a slab's plane); `Vec3::min` and `max` pass on their argument's.
        let tn = [t0.x.min(t1.x), t0.y.min(t1.y), t0.z.min(t1.z)];
        let tf = [t0.x.max(t1.x), t0.y.max(t1.y), t0.z.max(t1.z)];
        let near = tn[0].max(tn[1]).max(tn[2]).max(0.0);
        // Slightly widened far bound (conservative against rounding).
        let far = tf[0].min(tf[1]).min(tf[2]).min(tmax) * (1.0 + 4.0 * f32::EPSILON);
        if near <= far {
            Some(near)
        } else {
            None
        }
    }

    fn intersect_prim(&self, p: Prim, ray: &Ray, tmax: f32) -> Option<Hit> {
        match p {
            Prim::Object(i) => {
                let o = &self.objects[i as usize];
                match &o.shape {
                    Shape::Sphere { radius } => {
                        let ro = o.xf.to_object.transform_point3(ray.o);
                        let rd = o.xf.to_object.transform_vector3(ray.d);
                        intersect_sphere(ro, rd, *radius, tmax).map(|t| Hit {
                            t,
                            prim: p,
                            b1: 0.0,
                            b2: 0.0,
                        })
                    }
                    Shape::Quad { p0, e1, e2, .. } => intersect_tri(ray, *p0, *e1, *e2, true, tmax)
                        .map(|(t, b1, b2)| Hit { t, prim: p, b1, b2 }),
                    Shape::Mesh(_) => None,
                }
            }
            Prim::Tri(i, t) => {
                let Shape::Mesh(m) = &self.objects[i as usize].shape else {
                    return None;
                };
                let [a, b, c] = m.tris[t as usize];
                let p0 = m.positions[a as usize];
                let e1 = m.positions[b as usize] - p0;
                let e2 = m.positions[c as usize] - p0;
                intersect_tri(ray, p0, e1, e2, false, tmax).map(|(t, b1, b2)| Hit {
                    t,
                    prim: p,
                    b1,
                    b2,
                })
            }
            Prim::Light(i) => {
                let l = &self.lights[i as usize];
                intersect_tri(ray, l.p0, l.e1, l.e2, true, tmax).map(|(t, b1, b2)| Hit {
                    t,
                    prim: p,
                    b1,
                    b2,
                })
            }
        }
    }

    /// The nearest hit in (0, tmax).
    pub fn intersect(&self, ray: &Ray, tmax: f32) -> Option<Hit> {
        if self.nodes.is_empty() {
            return None;
        }
        let mut best: Option<Hit> = None;
        let mut tmax = tmax;
        let mut stack = [0u32; 64];
        let mut sp = 0usize;
        Self::slab(&self.nodes[0].bounds, ray, tmax)?;
        let mut ni = 0usize;
        loop {
            let node = self.nodes[ni];
            if node.count > 0 {
                for k in node.first..node.first + node.count {
                    if let Some(h) = self.intersect_prim(self.prims[k as usize], ray, tmax) {
                        tmax = h.t;
                        best = Some(h);
                    }
                }
            } else {
                let (l, r) = (node.first as usize, node.first as usize + 1);
                let hl = Self::slab(&self.nodes[l].bounds, ray, tmax);
                let hr = Self::slab(&self.nodes[r].bounds, ray, tmax);
                match (hl, hr) {
                    (Some(a), Some(b)) => {
                        let (near, far) = if a <= b { (l, r) } else { (r, l) };
                        stack[sp] = far as u32;
                        sp += 1;
                        ni = near;
                        continue;
                    }
                    (Some(_), None) => {
                        ni = l;
                        continue;
                    }
                    (None, Some(_)) => {
                        ni = r;
                        continue;
                    }
                    (None, None) => {}
                }
            }
            // Pop the next node still in front of the nearest hit.
            loop {
                if sp == 0 {
                    return best;
                }
                sp -= 1;
                let cand = stack[sp] as usize;
                if Self::slab(&self.nodes[cand].bounds, ray, tmax).is_some() {
                    ni = cand;
                    break;
                }
            }
        }
    }

    /// The surface at a hit on an object (not a light).
    pub fn surface(&self, ray: &Ray, hit: &Hit) -> Option<(usize, SurfacePoint)> {
        let (oi, tri) = match hit.prim {
            Prim::Object(i) => (i as usize, None),
            Prim::Tri(i, t) => (i as usize, Some(t as usize)),
            Prim::Light(_) => return None,
        };
        let o = &self.objects[oi];
        let xf = &o.xf;
        let sp = match &o.shape {
            Shape::Sphere { radius } => {
                let r = *radius;
                let ro = xf.to_object.transform_point3(ray.o);
                let rd = xf.to_object.transform_vector3(ray.d);
                let mut po = ro + rd * hit.t;
                // Back onto the sphere.
                po = po.normalize_or(Vec3::Z) * r;
                let n_obj = po * r.recip();
                let p = xf.to_world.transform_point3(po);
                let ng = xf.normal_to_world(n_obj).normalize_or(n_obj);
                let theta = (-po.y / r).clamp(-1.0, 1.0).acos();
                let mut phi = (-po.z).atan2(po.x);
                if phi < 0.0 {
                    phi += 2.0 * PI;
                }
                let uv = [phi / (2.0 * PI), theta / PI];
                let (st, ct) = theta.sin_cos();
                let (sp, cp) = phi.sin_cos();
                // At a pole dP/du is 0 and the tangent frame is arbitrary.
                let dpdu_o = vec3(-r * st * sp, 0.0, -r * st * cp) * (2.0 * PI);
                let dpdv_o = vec3(r * ct * cp, r * st, -r * ct * sp) * PI;
                let dpdu = xf.to_world.transform_vector3(dpdu_o);
                let dpdv = xf.to_world.transform_vector3(dpdv_o);
                frame(p, po, ng, ng, n_obj, uv, dpdu, dpdv, xf, false)
            }
            Shape::Quad { p0, e1, e2, n } => {
                let p = *p0 + *e1 * hit.b1 + *e2 * hit.b2;
                let po = xf.to_object.transform_point3(p);
                let n_obj = Vec3::Z;
                frame(p, po, *n, *n, n_obj, [hit.b1, hit.b2], *e1, *e2, xf, false)
            }
            Shape::Mesh(m) => {
                let [a, b, c] = m.tris[tri?];
                let (a, b, c) = (a as usize, b as usize, c as usize);
                let (b1, b2) = (hit.b1, hit.b2);
                let b0 = 1.0 - b1 - b2;
                let (p0, p1, p2) = (m.positions[a], m.positions[b], m.positions[c]);
                let p = p0 * b0 + p1 * b1 + p2 * b2;
                let e1 = p1 - p0;
                let e2 = p2 - p0;
                let mut ng = e1.cross(e2).normalize_or(Vec3::Z);
                let ns = match &m.normals {
                    Some(ns) => {
                        let n = (ns[a] * b0 + ns[b] * b1 + ns[c] * b2).normalize_or(ng);
                        if n.dot(ng) < 0.0 {
                            ng = -ng;
                        }
                        n
                    }
                    None => ng,
                };
                // Without (or with degenerate) uvs: uv (0, 0), no uv derivatives and an
                // arbitrary tangent frame.
                let (uv, dpdu, dpdv) = match &m.uvs {
                    Some(uvs) => {
                        let (t0, t1, t2) = (uvs[a], uvs[b], uvs[c]);
                        let uv = [
                            t0[0] * b0 + t1[0] * b1 + t2[0] * b2,
                            t0[1] * b0 + t1[1] * b1 + t2[1] * b2,
                        ];
                        let (du1, dv1) = (t1[0] - t0[0], t1[1] - t0[1]);
                        let (du2, dv2) = (t2[0] - t0[0], t2[1] - t0[1]);
                        let det = du1 * dv2 - dv1 * du2;
                        let inv = 1.0 / det;
                        let dpdu = (e1 * dv2 - e2 * dv1) * inv;
                        let dpdv = (e2 * du1 - e1 * du2) * inv;
                        if det != 0.0 && dpdu.is_finite() && dpdv.is_finite() {
                            (uv, dpdu, dpdv)
                        } else {
                            (uv, Vec3::ZERO, Vec3::ZERO)
                        }
                    }
                    None => ([0.0, 0.0], Vec3::ZERO, Vec3::ZERO),
                };
                let po = xf.to_object.transform_point3(p);
                let n_obj = xf.normal_to_object(ns).normalize_or(ns);
                frame(p, po, ng, ns, n_obj, uv, dpdu, dpdv, xf, true)
            }
        };
        Some((oi, sp))
    }
}

/// Completes a surface point: the tangent is `dpdu` made orthogonal to the shading normal
/// (an arbitrary frame where `dpdu` has no direction), the bitangent `ns x tangent` (with
/// `handed`, flipped to the side of `dpdv`, as mirrored uvs need).
#[allow(clippy::too_many_arguments)]
fn frame(
    p: Vec3,
    p_obj: Vec3,
    ng: Vec3,
    ns: Vec3,
    n_obj: Vec3,
    uv: [f32; 2],
    dpdu: Vec3,
    dpdv: Vec3,
    xf: &Transform,
    handed: bool,
) -> SurfacePoint {
    let (t, b) = match (dpdu - ns * ns.dot(dpdu)).try_normalize() {
        Some(t) => {
            let mut b = ns.cross(t);
            if handed && b.dot(dpdv) < 0.0 {
                b = -b;
            }
            (t, b)
        }
        None => ns.any_orthonormal_pair(),
    };
    let tangent_obj = xf.to_object.transform_vector3(t).normalize_or(Vec3::X);
    let bitangent_obj = xf.to_object.transform_vector3(b).normalize_or(Vec3::Y);
    SurfacePoint {
        p,
        p_obj,
        ng,
        ns,
        n_obj,
        uv,
        dpdu,
        dpdv,
        tangent: t,
        bitangent: b,
        tangent_obj,
        bitangent_obj,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::Pcg32;

    /// The BVH finds the same nearest hits as testing every primitive.
    #[test]
    fn bvh_matches_brute_force() {
        let mut rng = Pcg32::new(1, 2);
        let mut m = Mesh::default();
        for _ in 0..300 {
            let c = vec3(rng.next_f32(), rng.next_f32(), rng.next_f32()) * 10.0;
            let base = m.positions.len() as u32;
            for _ in 0..3 {
                m.positions
                    .push(c + vec3(rng.next_f32(), rng.next_f32(), rng.next_f32()));
            }
            m.tris.push([base, base + 1, base + 2]);
        }
        let objects = vec![
            Object {
                shape: Shape::Mesh(m),
                xf: Transform::default(),
                shader: 0,
            },
            Object {
                shape: Shape::Sphere { radius: 2.0 },
                xf: Transform::default(),
                shader: 0,
            },
        ];
        let g = Geometry::new(objects, vec![]);
        for _ in 0..2000 {
            let o = vec3(rng.next_f32(), rng.next_f32(), rng.next_f32()) * 14.0 - Vec3::splat(2.0);
            let d = (vec3(rng.next_f32(), rng.next_f32(), rng.next_f32()) - Vec3::splat(0.5))
                .normalize_or(Vec3::X);
            let ray = Ray::new(o, d);
            let fast = g.intersect(&ray, f32::INFINITY).map(|h| (h.t, h.prim));
            let mut slow: Option<(f32, Prim)> = None;
            for &p in &g.prims {
                if let Some(h) = g.intersect_prim(p, &ray, slow.map_or(f32::INFINITY, |s| s.0)) {
                    slow = Some((h.t, h.prim));
                }
            }
            assert_eq!(fast, slow);
        }
    }
}
