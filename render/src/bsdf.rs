//! The example's BSDF: a Lambert diffuse lobe plus a GGX microfacet specular lobe.
//!
//! With metalness `m`, base color `c`, specular weight `s`, `F0 = ((ior-1)/(ior+1))^2`, the
//! half vector `h` of the outgoing and incoming directions and Schlick's approximation
//! `S(f0, x) = f0 + (1 - f0)(1 - x)^5`:
//!
//! * the dielectric Fresnel is `Fd(x) = s * S(F0, x)` (a scalar), the metal's is
//!   `Fm(x) = S(c, x)` (base color as F0);
//! * `f = (1 - m)(1 - Fd(n.wo)) c / pi + D G2 ((1 - m) Fd(wo.h) + m Fm(wo.h)) / (4 |n.wo| |n.wi|)`
//!
//! (the diffuse lobe keeps what the dielectric's specular reflection at `n.wo` leaves: with
//! `wo.h` there instead, the sum gained up to 2 % energy at grazing angles; this form stays
//! within 1 % of energy conservation in the unit tests)
//! with the GGX distribution `D` of `alpha = max(roughness^2, 1e-3)` and the height-correlated
//! Smith masking-shadowing `G2`. Sampling picks the specular lobe with a probability
//! estimated from the lobes' Fresnel weights at `n.wo` (the diffuse lobe otherwise); the
//! specular lobe samples the distribution of visible normals (Heitz 2018), the diffuse lobe
//! the cosine; every pdf is the mixture of both, so a sample's weight is `f |n.wi| / pdf`.
//! The BSDF reflects only: directions below the geometric or the shading surface give 0.

use std::f32::consts::{FRAC_1_PI, PI};

use glam::{vec3, Vec3};

use super::math::luminance;
use super::SurfaceInputs;

/// A sampled direction.
#[derive(Clone, Copy, Debug)]
pub(crate) struct BsdfSample {
    /// The incoming direction (world space, unit).
    pub wi: Vec3,
    /// `f |n.wi| / pdf`.
    pub weight: Vec3,
    /// The mixture pdf of `wi` (solid angle).
    pub pdf: f32,
    /// Whether the specular lobe was sampled.
    pub specular: bool,
}

/// The BSDF at one shading point, in the shading frame.
#[derive(Clone, Debug)]
pub(crate) struct Bsdf {
    t: Vec3,
    b: Vec3,
    n: Vec3,
    ng: Vec3,
    base: Vec3,
    metal: f32,
    spec_w: f32,
    f0_d: f32,
    /// GGX alpha.
    pub alpha: f32,
    /// The probability of sampling the specular lobe (for the current `wo`).
    p_spec: f32,
    /// The outgoing direction in the local frame.
    wo_local: Vec3,
}

#[inline]
fn schlick_w(x: f32) -> f32 {
    let m = (1.0 - x).clamp(0.0, 1.0);
    let m2 = m * m;
    m2 * m2 * m
}

impl Bsdf {
    /// The BSDF of `si` at a point with geometric normal `ng` and shading normal `ns` (both
    /// unit, `ng` on the side of `wo`), seen from the unit direction `wo` (pointing away
    /// from the surface).
    pub fn new(si: &SurfaceInputs, ng: Vec3, ns: Vec3, wo: Vec3) -> Bsdf {
        let mut n = ns;
        // A shading normal facing away from the viewer is bent until it faces it.
        let c = n.dot(wo);
        if c < 1e-3 {
            n = (n - wo * (c - 1e-3)).normalize_or(ng);
        }
        let (t, b) = n.any_orthonormal_pair();
        let clamp01 = |x: f32| {
            if x.is_finite() {
                x.clamp(0.0, 1.0)
            } else {
                0.0
            }
        };
        let base = si
            .base_color
            .map(|x| if x.is_finite() { x.max(0.0) } else { 0.0 });
        let base = Vec3::from_array(base);
        let metal = clamp01(si.metalness);
        let spec_w = clamp01(si.specular);
        let ior = if si.ior.is_finite() { si.ior } else { 1.5 };
        let r = (ior - 1.0) / (ior + 1.0);
        let f0_d = if r.is_finite() { (r * r).min(1.0) } else { 1.0 };
        let rough = clamp01(si.roughness);
        let alpha = (rough * rough).max(1e-3);
        let wo_local = vec3(wo.dot(t), wo.dot(b), wo.dot(n));
        let mut bsdf = Bsdf {
            t,
            b,
            n,
            ng,
            base,
            metal,
            spec_w,
            f0_d,
            alpha,
            p_spec: 0.5,
            wo_local,
        };
        let cos_o = wo_local.z.max(0.0);
        let fd = bsdf.spec_w * (bsdf.f0_d + (1.0 - bsdf.f0_d) * schlick_w(cos_o));
        let fm = base + (Vec3::ONE - base) * schlick_w(cos_o);
        let ws = ((1.0 - metal) * fd + metal * luminance(fm)).max(0.0);
        let wd = ((1.0 - metal) * (1.0 - fd) * luminance(base)).max(0.0);
        bsdf.p_spec = if ws + wd > 0.0 {
            let p = ws / (ws + wd);
            if ws > 0.0 && wd > 0.0 {
                p.clamp(0.05, 0.95)
            } else {
                p
            }
        } else {
            0.5
        };
        bsdf
    }

    /// The shading normal used (after bending toward the viewer).
    pub fn normal(&self) -> Vec3 {
        self.n
    }

    fn to_local(&self, w: Vec3) -> Vec3 {
        vec3(w.dot(self.t), w.dot(self.b), w.dot(self.n))
    }

    fn to_world(&self, w: Vec3) -> Vec3 {
        self.t * w.x + self.b * w.y + self.n * w.z
    }

    /// GGX D for a local unit half vector.
    fn d(&self, h: Vec3) -> f32 {
        if h.z <= 0.0 {
            return 0.0;
        }
        let a2 = self.alpha * self.alpha;
        let k = (h.x * h.x + h.y * h.y) / a2 + h.z * h.z;
        1.0 / (PI * a2 * k * k)
    }

    /// Smith's Lambda for a local unit direction.
    fn lambda(&self, w: Vec3) -> f32 {
        let z2 = w.z * w.z;
        if z2 <= 0.0 {
            return f32::INFINITY;
        }
        let t2 = (w.x * w.x + w.y * w.y) / z2;
        0.5 * ((1.0 + self.alpha * self.alpha * t2).sqrt() - 1.0)
    }

    fn fresnel(&self, cos_h: f32) -> (f32, Vec3) {
        let w = schlick_w(cos_h);
        let fd = self.spec_w * (self.f0_d + (1.0 - self.f0_d) * w);
        let fm = self.base + (Vec3::ONE - self.base) * w;
        (fd, fm)
    }

    /// The BSDF value `f` (without the cosine) and the mixture pdf of sampling `wi`.
    pub fn eval(&self, wi: Vec3) -> (Vec3, f32) {
        if wi.dot(self.ng) <= 0.0 {
            return (Vec3::ZERO, 0.0);
        }
        let wo = self.wo_local;
        let wl = self.to_local(wi);
        if wl.z <= 0.0 || wo.z <= 0.0 {
            return (Vec3::ZERO, 0.0);
        }
        let Some(h) = (wo + wl).try_normalize() else {
            return (Vec3::ZERO, 0.0);
        };
        let cos_h = wo.dot(h).max(0.0);
        let (fd, fm) = self.fresnel(cos_h);
        let (fd_o, _) = self.fresnel(wo.z);
        let diffuse = self.base * ((1.0 - self.metal) * (1.0 - fd_o) * FRAC_1_PI);
        let d = self.d(h);
        let g2 = 1.0 / (1.0 + self.lambda(wo) + self.lambda(wl));
        let f_spec = (Vec3::splat((1.0 - self.metal) * fd) + fm * self.metal)
            * (d * g2 / (4.0 * wo.z * wl.z));
        let f = diffuse + f_spec;
        let pdf_spec = d / (4.0 * (1.0 + self.lambda(wo)) * wo.z);
        let pdf_diff = wl.z * FRAC_1_PI;
        let pdf = self.p_spec * pdf_spec + (1.0 - self.p_spec) * pdf_diff;
        if !f.is_finite() || !pdf.is_finite() {
            return (Vec3::ZERO, 0.0);
        }
        (f, pdf)
    }

    /// Samples an incoming direction with two uniform numbers for the direction and one
    /// for the lobe; `None` where the sample falls below the surface.
    pub fn sample(&self, lobe: f32, u: (f32, f32)) -> Option<BsdfSample> {
        let wo = self.wo_local;
        if wo.z <= 0.0 {
            return None;
        }
        let specular = lobe < self.p_spec;
        let wl = if specular {
            let h = sample_vndf(wo, self.alpha, u);
            let wl = h * (2.0 * wo.dot(h)) - wo;
            if wl.z <= 0.0 {
                return None;
            }
            wl
        } else {
            let r = u.0.sqrt();
            let phi = 2.0 * PI * u.1;
            vec3(r * phi.cos(), r * phi.sin(), (1.0 - u.0).max(0.0).sqrt())
        };
        let wi = self.to_world(wl).normalize_or(self.n);
        let (f, pdf) = self.eval(wi);
        if pdf <= 0.0 {
            return None;
        }
        let weight = f * (wi.dot(self.n).max(0.0) / pdf);
        if !weight.is_finite() {
            return None;
        }
        Some(BsdfSample {
            wi,
            weight,
            pdf,
            specular,
        })
    }
}

/// Heitz 2018, "Sampling the GGX Distribution of Visible Normals" (isotropic alpha).
fn sample_vndf(wo: Vec3, alpha: f32, u: (f32, f32)) -> Vec3 {
    let vh = vec3(alpha * wo.x, alpha * wo.y, wo.z).normalize_or(Vec3::Z);
    let lensq = vh.x * vh.x + vh.y * vh.y;
    let t1 = if lensq > 0.0 {
        vec3(-vh.y, vh.x, 0.0) * (1.0 / lensq.sqrt())
    } else {
        Vec3::X
    };
    let t2 = vh.cross(t1);
    let r = u.0.sqrt();
    let phi = 2.0 * PI * u.1;
    let p1 = r * phi.cos();
    let mut p2 = r * phi.sin();
    let s = 0.5 * (1.0 + vh.z);
    p2 = (1.0 - s) * (1.0 - p1 * p1).max(0.0).sqrt() + s * p2;
    let nh = t1 * p1 + t2 * p2 + vh * (1.0 - p1 * p1 - p2 * p2).max(0.0).sqrt();
    vec3(alpha * nh.x, alpha * nh.y, nh.z.max(0.0)).normalize_or(Vec3::Z)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::Pcg32;

    fn inputs(base: f32, metal: f32, rough: f32, spec: f32) -> SurfaceInputs {
        SurfaceInputs {
            base_color: [base; 3],
            metalness: metal,
            roughness: rough,
            specular: spec,
            ior: 1.5,
            ..SurfaceInputs::default()
        }
    }

    /// Integrates the pdf over the hemisphere (uniform sampling) and compares the
    /// directional albedo estimated by uniform sampling with the one from importance
    /// sampling: both estimate the same integral, so they must agree.
    #[test]
    fn pdf_normalised_and_sampling_consistent() {
        let n = Vec3::Z;
        for &(base, metal, rough, spec) in &[
            (0.5, 0.0, 0.5, 0.0),
            (0.8, 0.0, 0.3, 1.0),
            (0.9, 1.0, 0.4, 1.0),
            (0.5, 0.5, 0.7, 0.5),
            (0.2, 0.0, 0.9, 1.0),
            (1.0, 0.0, 1.0, 1.0),
        ] {
            for &cos_o in &[1.0f32, 0.5, 0.2, 0.05] {
                let wo = vec3((1.0 - cos_o * cos_o).sqrt(), 0.0, cos_o);
                let bsdf = Bsdf::new(&inputs(base, metal, rough, spec), n, n, wo);
                let mut rng = Pcg32::new(7, 11);
                // Jittered-stratified uniform hemisphere samples (a sharp lobe at grazing
                // angles needs many).
                let grid = 600;
                let count = 200_000;
                let (mut pdf_int, mut alb_u) = (0f64, 0f64);
                for i in 0..grid * grid {
                    let (j1, j2) = rng.next_2d();
                    let u1 = ((i / grid) as f32 + j1) / grid as f32;
                    let u2 = ((i % grid) as f32 + j2) / grid as f32;
                    let z = u1;
                    let r = (1.0 - z * z).max(0.0).sqrt();
                    let phi = 2.0 * PI * u2;
                    let wi = vec3(r * phi.cos(), r * phi.sin(), z);
                    let (f, pdf) = bsdf.eval(wi);
                    pdf_int += pdf as f64 * 2.0 * std::f64::consts::PI;
                    alb_u += (luminance(f) * z) as f64 * 2.0 * std::f64::consts::PI;
                }
                pdf_int /= (grid * grid) as f64;
                alb_u /= (grid * grid) as f64;
                let mut alb_i = 0f64;
                for _ in 0..count {
                    let lobe = rng.next_f32();
                    if let Some(s) = bsdf.sample(lobe, rng.next_2d()) {
                        alb_i += luminance(s.weight) as f64;
                    }
                }
                alb_i /= count as f64;
                let case =
                    format!("base {base} metal {metal} rough {rough} spec {spec} cos {cos_o}");
                // The specular lobe's reflections below the horizon are lost (VNDF samples
                // reflect there), so the pdf integrates to at most 1.
                assert!(
                    pdf_int < 1.02 && pdf_int > 0.85,
                    "{case}: pdf integral {pdf_int}"
                );
                assert!(alb_u <= 1.01, "{case}: albedo {alb_u}");
                assert!(
                    (alb_u - alb_i).abs() < 0.02 * alb_u.max(0.1),
                    "{case}: uniform {alb_u} vs importance {alb_i}"
                );
            }
        }
    }

    /// A white metal mirror (roughness 0, alpha 1e-3) reflects nearly everything, with
    /// sample weights G2 / G1 close to 1.
    #[test]
    fn near_mirror() {
        let n = Vec3::Z;
        for cos_o in [1.0f32, 0.5, 0.1] {
            let wo = vec3((1.0 - cos_o * cos_o).sqrt(), 0.0, cos_o);
            let bsdf = Bsdf::new(&inputs(1.0, 1.0, 0.0, 1.0), n, n, wo);
            let mut rng = Pcg32::new(3, 4);
            let (mut sum, mut near) = (0f64, 0);
            for _ in 0..10_000 {
                let lobe = rng.next_f32();
                let Some(s) = bsdf.sample(lobe, rng.next_2d()) else {
                    continue;
                };
                let mirror = vec3(-wo.x, -wo.y, wo.z);
                // GGX has long tails: P(tan theta_h > t) = 1 / (1 + t^2 / alpha^2), so 0.04 %
                // of the samples are more than 0.1 from the mirror direction.
                near += usize::from((s.wi - mirror).length() < 0.1);
                sum += luminance(s.weight) as f64;
            }
            let mean = sum / 10_000.0;
            assert!(near > 9_900, "cos {cos_o}: {near}");
            assert!(mean > 0.97 && mean < 1.0001, "cos {cos_o}: {mean}");
        }
    }

    #[test]
    fn lambert_albedo() {
        let n = Vec3::Z;
        let wo = vec3(0.0, 0.6, 0.8);
        let bsdf = Bsdf::new(&inputs(0.5, 0.0, 0.5, 0.0), n, n, wo);
        let mut rng = Pcg32::new(3, 5);
        for _ in 0..1000 {
            let lobe = rng.next_f32();
            let s = bsdf.sample(lobe, rng.next_2d()).unwrap();
            // Cosine sampling of a pure Lambert lobe: every weight is the albedo.
            assert!(
                (s.weight - Vec3::splat(0.5)).abs().max_element() < 1e-4,
                "{s:?}"
            );
        }
    }
}
