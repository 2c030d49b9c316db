//! The renderer's math beyond glam: luminance, transforms with their inverses, bounding
//! boxes, sRGB encoding and ray-origin offsets. Points, directions and RGB colors are
//! [`glam::Vec3`]; transforms are [`glam::Affine3A`] (column vectors, `p' = M p`).
//!
//! Directions are normalised with `Vec3::try_normalize` (`None`) and `Vec3::normalize_or`
//! (a fallback), never with `Vec3::normalize` (NaN for a zero vector; clippy.toml
//! disallows it). Both give up exactly where a guard of "length above 1e-30 and finite"
//! would: an f32 squared length is 0 or at least 2^-149, so the length is 0 or above
//! 3.7e-23, and glam's test (a finite, positive reciprocal of the length) rejects just 0,
//! infinity (the squared length overflowed) and NaN (`normalisation_guards` checks it).

use glam::{vec3, Affine3A, Mat3, Mat4, Vec3};

/// Rec. 709 luminance of a linear RGB color.
#[inline]
pub(crate) fn luminance(c: Vec3) -> f32 {
    0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z
}

/// Rotation by `degrees` about the unit `axis`, counter-clockwise looking down the axis
/// toward the origin (right-handed). The sine and cosine are computed in f64 (a quarter
/// turn's cosine rounds to 6e-17, where f32's `to_radians` and `cos` give -4e-8).
pub(crate) fn rotation(axis: Vec3, degrees: f32) -> Affine3A {
    let a = axis;
    let th = (degrees as f64).to_radians();
    let (s, c) = (th.sin() as f32, th.cos() as f32);
    let t = 1.0 - c;
    Affine3A::from_mat3(Mat3::from_cols(
        vec3(
            t * a.x * a.x + c,
            t * a.x * a.y + s * a.z,
            t * a.x * a.z - s * a.y,
        ),
        vec3(
            t * a.x * a.y - s * a.z,
            t * a.y * a.y + c,
            t * a.y * a.z + s * a.x,
        ),
        vec3(
            t * a.x * a.z + s * a.y,
            t * a.y * a.z - s * a.x,
            t * a.z * a.z + c,
        ),
    ))
}

/// An object's transform with its inverse (built together from the scene's operations, so
/// the inverse is exact up to rounding).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Transform {
    pub to_world: Affine3A,
    pub to_object: Affine3A,
}

impl Transform {
    /// Appends an operation applied after the ones so far (`m`, with inverse `inv`); the
    /// products are computed in f64 and rounded once.
    pub fn then(&self, m: Affine3A, inv: Affine3A) -> Transform {
        Transform {
            to_world: (m.as_daffine3() * self.to_world.as_daffine3()).as_affine3a(),
            to_object: (self.to_object.as_daffine3() * inv.as_daffine3()).as_affine3a(),
        }
    }

    /// An object-space normal in world space: by the inverse transpose (not normalised).
    #[inline]
    pub fn normal_to_world(&self, n: Vec3) -> Vec3 {
        self.to_object.matrix3.transpose() * n
    }

    /// A world-space normal in object space: by the transpose (not normalised).
    #[inline]
    pub fn normal_to_object(&self, n: Vec3) -> Vec3 {
        self.to_world.matrix3.transpose() * n
    }
}

/// The 16 entries of `m` as the shading context holds a matrix: row-major, acting on row
/// vectors (`p' = p M`, the translation in the last row). That matrix is the transpose of
/// glam's column-vector one, so its rows are glam's columns.
pub(crate) fn row_major_row_vectors(m: &Affine3A) -> [f32; 16] {
    Mat4::from(*m).to_cols_array()
}

/// An axis-aligned bounding box.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Aabb {
    pub min: Vec3,
    pub max: Vec3,
}

impl Aabb {
    pub const EMPTY: Aabb = Aabb {
        min: Vec3::INFINITY,
        max: Vec3::NEG_INFINITY,
    };

    // `Vec3::min` and `max` take the argument's component where the comparison is false
    // (a NaN on either side): with the new coordinates as the receiver, a NaN among them
    // leaves the box's (as `f32::min` and `max` would), so a box never holds a NaN.

    #[inline]
    pub fn union(&self, o: &Aabb) -> Aabb {
        Aabb {
            min: o.min.min(self.min),
            max: o.max.max(self.max),
        }
    }
    #[inline]
    pub fn grow(&self, p: Vec3) -> Aabb {
        Aabb {
            min: p.min(self.min),
            max: p.max(self.max),
        }
    }
    #[inline]
    pub fn centroid(&self) -> Vec3 {
        (self.min + self.max) * 0.5
    }
    /// Half the surface area (for SAH costs); 0 for an empty box.
    #[inline]
    pub fn half_area(&self) -> f32 {
        let d = self.max - self.min;
        if d.x < 0.0 || d.y < 0.0 || d.z < 0.0 {
            0.0
        } else {
            d.x * d.y + d.y * d.z + d.z * d.x
        }
    }
}

/// sRGB encoding of a linear value in [0, 1].
pub(crate) fn srgb_encode(x: f32) -> f32 {
    let x = x.clamp(0.0, 1.0);
    if x <= 0.003_130_8 {
        12.92 * x
    } else {
        1.055 * x.powf(1.0 / 2.4) - 0.055
    }
}

/// Moves a ray origin `p` off the surface with geometric normal `n` (unit, pointing to the
/// side the ray leaves to) by a few ulps of its coordinates (Wächter and Binder, "A Fast
/// and Robust Method for Avoiding Self-Intersection", Ray Tracing Gems, 2019).
pub(crate) fn offset_ray_origin(p: Vec3, n: Vec3) -> Vec3 {
    const ORIGIN: f32 = 1.0 / 32.0;
    const FLOAT_SCALE: f32 = 1.0 / 65536.0;
    const INT_SCALE: f32 = 256.0;
    let off = |p: f32, n: f32| -> f32 {
        let of_i = (INT_SCALE * n) as i32;
        let bits = p.to_bits() as i32;
        let moved = f32::from_bits((bits + if p < 0.0 { -of_i } else { of_i }) as u32);
        if p.abs() < ORIGIN {
            p + FLOAT_SCALE * n
        } else {
            moved
        }
    };
    vec3(off(p.x, n.x), off(p.y, n.y), off(p.z, n.z))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn transform_inverse() {
        let t = Transform::default()
            .then(
                Affine3A::from_scale(vec3(2.0, 3.0, 0.5)),
                Affine3A::from_scale(vec3(0.5, 1.0 / 3.0, 2.0)),
            )
            .then(
                rotation(vec3(0.0, 1.0, 0.0), 30.0),
                rotation(vec3(0.0, 1.0, 0.0), -30.0),
            )
            .then(
                Affine3A::from_translation(vec3(1.0, 2.0, 3.0)),
                Affine3A::from_translation(vec3(-1.0, -2.0, -3.0)),
            );
        let p = vec3(0.3, -0.7, 1.1);
        let q = t.to_object.transform_point3(t.to_world.transform_point3(p));
        assert!((p - q).length() < 1e-5, "{p:?} {q:?}");
        // The scale applies first: (1, 0, 0) becomes (2, 0, 0), then turns toward -z.
        let x = t.to_world.transform_vector3(Vec3::X);
        let want = vec3(2.0 * 30f32.to_radians().cos(), 0.0, -2.0 * 0.5);
        assert!((x - want).length() < 1e-5, "{x:?}");
        // Rotation about x by -90 degrees takes +z to +y.
        let r = rotation(Vec3::X, -90.0).transform_vector3(Vec3::Z);
        assert!((r - Vec3::Y).length() < 1e-6, "{r:?}");
        // About y by 90 degrees takes +x to -z.
        let r = rotation(Vec3::Y, 90.0).transform_vector3(Vec3::X);
        assert!((r - Vec3::NEG_Z).length() < 1e-6, "{r:?}");
        // Normals go by the inverse transpose: the transformed xy plane's normal is
        // orthogonal to it, and goes back to +z.
        let n = t.normal_to_world(Vec3::Z);
        assert!(n.dot(t.to_world.transform_vector3(Vec3::X)).abs() < 1e-5);
        assert!(n.dot(t.to_world.transform_vector3(Vec3::Y)).abs() < 1e-5);
        let n_obj = t.normal_to_object(n);
        assert!((n_obj.normalize_or(Vec3::ZERO) - Vec3::Z).length() < 1e-5);
    }

    /// The shading context's matrices: row-major, row vectors, the translation in the last
    /// row.
    #[test]
    fn shading_context_matrix_layout() {
        let t = Transform::default()
            .then(
                Affine3A::from_scale(vec3(2.0, 3.0, 4.0)),
                Affine3A::from_scale(vec3(0.5, 1.0 / 3.0, 0.25)),
            )
            .then(
                Affine3A::from_translation(vec3(5.0, 6.0, 7.0)),
                Affine3A::from_translation(vec3(-5.0, -6.0, -7.0)),
            );
        let m = row_major_row_vectors(&t.to_world);
        #[rustfmt::skip]
        let want = [
            2.0, 0.0, 0.0, 0.0,
            0.0, 3.0, 0.0, 0.0,
            0.0, 0.0, 4.0, 0.0,
            5.0, 6.0, 7.0, 1.0,
        ];
        assert_eq!(m, want);
        let p = vec3(0.5, -1.0, 2.0);
        let column = |i: usize| [m[i], m[4 + i], m[8 + i], m[12 + i]];
        let pm = (0..3).map(|i| {
            let c = column(i);
            p.x * c[0] + p.y * c[1] + p.z * c[2] + c[3]
        });
        for (a, b) in pm.zip(t.to_world.transform_point3(p).to_array()) {
            assert_eq!(a, b);
        }
    }

    /// glam's orthonormal pair (Duff et al. 2017) has t x b = n, which the tangent frames
    /// rely on.
    #[test]
    fn frame_is_orthonormal() {
        for n in [
            vec3(0.0, 0.0, 1.0),
            vec3(0.0, 0.0, -1.0),
            vec3(1.0, 0.0, -0.0),
            vec3(1.0, 2.0, 3.0).normalize_or(Vec3::ZERO),
            vec3(0.3, -0.2, -1e-4).normalize_or(Vec3::ZERO),
        ] {
            let (t, b) = n.any_orthonormal_pair();
            assert!(t.dot(n).abs() < 1e-6 && b.dot(n).abs() < 1e-6 && t.dot(b).abs() < 1e-6);
            assert!((t.cross(b) - n).length() < 1e-5);
        }
    }

    /// The guards every normalisation relies on: `None` (the fallback) for zero, for
    /// vectors whose squared length underflows or overflows, and for non-finite ones.
    #[test]
    fn normalisation_guards() {
        let none = [
            Vec3::ZERO,
            Vec3::splat(-0.0),
            Vec3::splat(1e-30),
            vec3(0.0, 1e-23, 0.0),
            vec3(f32::INFINITY, 0.0, 0.0),
            vec3(f32::NAN, 1.0, 0.0),
            Vec3::splat(f32::MAX),
            vec3(2e19, 0.0, 0.0),
        ];
        for v in none {
            assert_eq!(v.try_normalize(), None, "{v:?}");
            assert_eq!(v.normalize_or(Vec3::X), Vec3::X, "{v:?}");
        }
        // The smallest and largest lengths that normalise (squared: the smallest subnormal
        // and just below f32::MAX) give finite unit vectors.
        for v in [
            vec3(0.0, f32::from_bits(1).sqrt(), 0.0),
            vec3(0.0, 1.8e19, 0.0),
        ] {
            let u = v.try_normalize().unwrap();
            assert!(
                u.is_finite() && (u.length() - 1.0).abs() < 1e-5,
                "{v:?} {u:?}"
            );
            assert_eq!(v.normalize_or(Vec3::X), u);
        }
        assert_eq!(vec3(0.0, 1e-10, 0.0).try_normalize(), Some(Vec3::Y));
        assert_eq!(vec3(0.0, -3.0, 0.0).normalize_or(Vec3::X), Vec3::NEG_Y);
    }
}
