//! The environment: a constant color or a latitude-longitude map, with its importance
//! sampling.
//!
//! Mapping (y up): a direction `d` is first rotated by `-rotation` degrees about +y, then
//! `u = 0.5 + atan2(d.x, -d.z) / 2pi` (the image's middle column looks down -z, +x is a
//! quarter to the right) and `v = acos(d.y) / pi` (row 0 is straight up). Texels are
//! looked up without filtering (nearest texel), so the sampled density matches the
//! radiance exactly. A map is sampled from the piecewise-constant distribution of texel
//! luminance times `sin(theta)` of the texel's row (a marginal CDF over rows, a
//! conditional one over each row's columns), uniformly within the chosen texel; its solid
//! angle pdf is `pdf(u, v) / (2 pi^2 sin(theta))`. A constant environment is sampled
//! uniformly over the sphere.

use std::f32::consts::PI;
use std::path::Path;

use glam::{vec3, Vec3};

use super::math::luminance;

/// A piecewise-constant 1D distribution.
#[derive(Clone, Debug)]
struct Distribution1D {
    /// Cumulative weights, `cdf[0] = 0`, `cdf[n] = 1`.
    cdf: Vec<f32>,
    /// Weights normalised to a density over [0, 1] (`w_i * n / sum`).
    pdf: Vec<f32>,
    sum: f64,
}

impl Distribution1D {
    fn new(w: &[f32]) -> Distribution1D {
        let n = w.len();
        let sum: f64 = w.iter().map(|&x| x as f64).sum();
        let mut cdf = Vec::with_capacity(n + 1);
        cdf.push(0.0);
        let mut acc = 0f64;
        for &x in w {
            acc += x as f64;
            cdf.push(if sum > 0.0 { (acc / sum) as f32 } else { 0.0 });
        }
        if let Some(last) = cdf.last_mut() {
            *last = 1.0;
        }
        let pdf = w
            .iter()
            .map(|&x| {
                if sum > 0.0 {
                    (x as f64 * n as f64 / sum) as f32
                } else {
                    0.0
                }
            })
            .collect();
        Distribution1D { cdf, pdf, sum }
    }

    /// A continuous sample in [0, 1) and its bin.
    fn sample(&self, u: f32) -> (f32, usize) {
        let n = self.pdf.len();
        // The last bin whose cdf <= u, skipping zero-weight bins.
        let mut i = self.cdf.partition_point(|&c| c <= u).saturating_sub(1);
        i = i.min(n - 1);
        while i + 1 < n && self.pdf[i] == 0.0 {
            i += 1;
        }
        let (c0, c1) = (self.cdf[i], self.cdf[i + 1]);
        let frac = if c1 > c0 {
            ((u - c0) / (c1 - c0)).clamp(0.0, 1.0)
        } else {
            0.5
        };
        let x = ((i as f32 + frac) / n as f32).min(1.0 - f32::EPSILON / 2.0);
        (x, i)
    }
}

/// The environment's radiance source.
#[derive(Clone, Debug)]
enum Source {
    Constant(Vec3),
    Map {
        width: usize,
        height: usize,
        texels: Vec<Vec3>,
        marginal: Distribution1D,
        rows: Vec<Distribution1D>,
    },
}

/// The scene's environment (black when the scene has none).
#[derive(Clone, Debug)]
pub(crate) struct Environment {
    source: Source,
    /// Rotation about +y (radians; sine and cosine).
    rot: (f32, f32),
    black: bool,
}

impl Default for Environment {
    fn default() -> Self {
        Environment::constant(Vec3::ZERO)
    }
}

impl Environment {
    /// A constant environment.
    pub fn constant(c: Vec3) -> Environment {
        // `Vec3::max` takes `Vec3::ZERO` where `c` is NaN.
        let c = c.max(Vec3::ZERO);
        Environment {
            black: c == Vec3::ZERO || !c.is_finite(),
            source: Source::Constant(if c.is_finite() { c } else { Vec3::ZERO }),
            rot: (0.0, 1.0),
        }
    }

    /// A latlong map of `width` x `height` texels (row 0 the top), scaled by `intensity`,
    /// rotated by `rotation_deg` about +y.
    pub fn map(
        width: usize,
        height: usize,
        texels: Vec<Vec3>,
        intensity: f32,
        rotation_deg: f32,
    ) -> Environment {
        let texels: Vec<Vec3> = texels
            .into_iter()
            .map(|t| {
                let t = t * intensity;
                if t.is_finite() {
                    t.max(Vec3::ZERO)
                } else {
                    Vec3::ZERO
                }
            })
            .collect();
        let mut rows = Vec::with_capacity(height);
        let mut row_weights = Vec::with_capacity(height);
        for y in 0..height {
            let sin_t = (PI * (y as f32 + 0.5) / height as f32).sin();
            let w: Vec<f32> = texels[y * width..(y + 1) * width]
                .iter()
                .map(|t| luminance(*t).max(0.0) * sin_t)
                .collect();
            let d = Distribution1D::new(&w);
            row_weights.push(d.sum as f32);
            rows.push(d);
        }
        let marginal = Distribution1D::new(&row_weights);
        let black = marginal.sum <= 0.0;
        let th = (rotation_deg as f64).to_radians();
        Environment {
            source: Source::Map {
                width,
                height,
                texels,
                marginal,
                rows,
            },
            rot: (th.sin() as f32, th.cos() as f32),
            black,
        }
    }

    /// Loads a latlong map: `.exr` through the exr crate (its first RGBA layer), anything
    /// else (Radiance `.hdr`) through image.
    pub fn load(path: &Path, intensity: f32, rotation_deg: f32) -> Result<Environment, String> {
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .unwrap_or("")
            .to_ascii_lowercase();
        let (w, h, texels) = if ext == "exr" {
            use exr::prelude::*;
            let img = read_first_rgba_layer_from_file(
                path,
                |res: Vec2<usize>, _| (res.0, vec![Vec3::ZERO; res.0 * res.1]),
                |px: &mut (usize, Vec<Vec3>),
                 pos: Vec2<usize>,
                 (r, g, b, _a): (f32, f32, f32, f32)| {
                    let w = px.0;
                    px.1[pos.1 * w + pos.0] = vec3(r, g, b);
                },
            )
            .map_err(|e| e.to_string())?;
            let size = img.layer_data.size;
            (size.0, size.1, img.layer_data.channel_data.pixels.1)
        } else {
            let img = image::ImageReader::open(path)
                .map_err(|e| e.to_string())?
                .with_guessed_format()
                .map_err(|e| e.to_string())?
                .decode()
                .map_err(|e| e.to_string())?
                .into_rgb32f();
            let (w, h) = (img.width() as usize, img.height() as usize);
            let texels = img.pixels().map(|p| vec3(p.0[0], p.0[1], p.0[2])).collect();
            (w, h, texels)
        };
        if w == 0 || h == 0 {
            return Err("the image is empty".into());
        }
        Ok(Environment::map(w, h, texels, intensity, rotation_deg))
    }

    /// Whether the environment is black everywhere (it is then not sampled).
    pub fn is_black(&self) -> bool {
        self.black
    }

    fn to_local(&self, d: Vec3) -> Vec3 {
        // Rotation by -rot about +y.
        let (s, c) = self.rot;
        vec3(c * d.x - s * d.z, d.y, s * d.x + c * d.z)
    }

    fn to_world(&self, d: Vec3) -> Vec3 {
        let (s, c) = self.rot;
        vec3(c * d.x + s * d.z, d.y, -s * d.x + c * d.z)
    }

    /// (u, v) of a local direction.
    fn uv(d: Vec3) -> (f32, f32) {
        let u = 0.5 + d.x.atan2(-d.z) / (2.0 * PI);
        let v = d.y.clamp(-1.0, 1.0).acos() / PI;
        (u, v)
    }

    fn texel(width: usize, height: usize, u: f32, v: f32) -> (usize, usize) {
        let x = ((u * width as f32).floor() as isize).rem_euclid(width as isize) as usize;
        let y = ((v * height as f32) as usize).min(height - 1);
        (x, y)
    }

    /// The radiance arriving along `-dir` (seen looking along `dir`).
    pub fn radiance(&self, dir: Vec3) -> Vec3 {
        match &self.source {
            Source::Constant(c) => *c,
            Source::Map {
                width,
                height,
                texels,
                ..
            } => {
                let (u, v) = Self::uv(self.to_local(dir));
                let (x, y) = Self::texel(*width, *height, u, v);
                texels[y * width + x]
            }
        }
    }

    /// The solid-angle pdf of [`Environment::sample`] choosing `dir`.
    pub fn pdf(&self, dir: Vec3) -> f32 {
        if self.black {
            return 0.0;
        }
        match &self.source {
            Source::Constant(_) => 1.0 / (4.0 * PI),
            Source::Map {
                width,
                height,
                marginal,
                rows,
                ..
            } => {
                let d = self.to_local(dir);
                let sin_t = (1.0 - d.y * d.y).max(0.0).sqrt();
                if sin_t < 1e-6 {
                    return 0.0;
                }
                let (u, v) = Self::uv(d);
                let (x, y) = Self::texel(*width, *height, u, v);
                marginal.pdf[y] * rows[y].pdf[x] / (2.0 * PI * PI * sin_t)
            }
        }
    }

    /// A direction toward the environment, its radiance and its pdf (`None` where the
    /// sample is degenerate).
    pub fn sample(&self, u: (f32, f32)) -> Option<(Vec3, Vec3, f32)> {
        if self.black {
            return None;
        }
        match &self.source {
            Source::Constant(c) => {
                let z = 1.0 - 2.0 * u.0;
                let r = (1.0 - z * z).max(0.0).sqrt();
                let phi = 2.0 * PI * u.1;
                Some((vec3(r * phi.cos(), r * phi.sin(), z), *c, 1.0 / (4.0 * PI)))
            }
            Source::Map { marginal, rows, .. } => {
                let (v, y) = marginal.sample(u.0);
                let (uu, _) = rows[y].sample(u.1);
                let theta = v * PI;
                let phi = (uu - 0.5) * 2.0 * PI;
                let (st, ct) = theta.sin_cos();
                let (sp, cp) = phi.sin_cos();
                let dir = self.to_world(vec3(st * sp, ct, -st * cp));
                // The texel and pdf of the direction itself (the same functions that
                // evaluate directions found by BSDF sampling).
                let pdf = self.pdf(dir);
                if !(pdf > 0.0 && pdf.is_finite()) {
                    return None;
                }
                Some((dir, self.radiance(dir), pdf))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::Pcg32;

    fn test_map() -> Environment {
        let (w, h) = (16, 8);
        let texels = (0..w * h)
            .map(|i| {
                let (x, y) = (i % w, i / w);
                if x == 3 && y == 2 {
                    vec3(50.0, 40.0, 30.0)
                } else {
                    vec3(0.1 + x as f32 * 0.01, 0.2, 0.3 + y as f32 * 0.05)
                }
            })
            .collect();
        Environment::map(w, h, texels, 1.5, 30.0)
    }

    /// The pdf integrates to 1, samples have the pdf `pdf()` gives and the radiance
    /// `radiance()` gives, and the importance-sampled integral of the radiance matches the
    /// uniformly sampled one.
    #[test]
    fn map_sampling_is_consistent() {
        let env = test_map();
        let mut rng = Pcg32::new(5, 9);
        let n = 400_000;
        let (mut pdf_int, mut rad_u) = (0f64, 0f64);
        for _ in 0..n {
            let (a, b) = rng.next_2d();
            let z = 1.0 - 2.0 * a;
            let r = (1.0 - z * z).max(0.0).sqrt();
            let phi = 2.0 * PI * b;
            let d = vec3(r * phi.cos(), r * phi.sin(), z);
            pdf_int += env.pdf(d) as f64 * 4.0 * std::f64::consts::PI;
            rad_u += luminance(env.radiance(d)) as f64 * 4.0 * std::f64::consts::PI;
        }
        pdf_int /= n as f64;
        rad_u /= n as f64;
        let mut rad_i = 0f64;
        let mut none = 0;
        for _ in 0..n {
            // No sample within 1e-6 radian of a pole (where sin(theta) is 0).
            let Some((d, l, pdf)) = env.sample(rng.next_2d()) else {
                none += 1;
                continue;
            };
            assert!(
                (env.pdf(d) - pdf).abs() <= 1e-3 * pdf,
                "{} {pdf}",
                env.pdf(d)
            );
            assert_eq!(env.radiance(d), l);
            rad_i += (luminance(l) / pdf) as f64;
        }
        rad_i /= n as f64;
        assert!(none < 10, "{none} samples failed");
        assert!((pdf_int - 1.0).abs() < 0.01, "pdf integral {pdf_int}");
        assert!((rad_i - rad_u).abs() < 0.01 * rad_u, "{rad_i} vs {rad_u}");
    }

    #[test]
    fn mapping_directions() {
        // The middle of the image looks down -z; row 0 is up.
        let (u, v) = Environment::uv(Vec3::NEG_Z);
        assert!((u - 0.5).abs() < 1e-6 && (v - 0.5).abs() < 1e-6);
        let (_, v) = Environment::uv(Vec3::Y);
        assert!(v.abs() < 1e-6);
        let (u, _) = Environment::uv(Vec3::X);
        assert!((u - 0.75).abs() < 1e-6);
        let env = test_map();
        let d = vec3(0.3, -0.4, 0.5).normalize_or(Vec3::ZERO);
        assert!((env.to_world(env.to_local(d)) - d).length() < 1e-6);
    }
}
