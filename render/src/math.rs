//! Small vector and matrix types of the renderer (f32; row vectors as the shading context
//! has them).

use std::ops::{Add, AddAssign, Div, Index, Mul, MulAssign, Neg, Sub};

/// A 3-component vector (a point, a direction or an RGB color).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct V3 {
    pub x: f32,
    pub y: f32,
    pub z: f32,
}

#[inline]
pub(crate) const fn v3(x: f32, y: f32, z: f32) -> V3 {
    V3 { x, y, z }
}

impl V3 {
    pub const ZERO: V3 = v3(0.0, 0.0, 0.0);
    pub const ONE: V3 = v3(1.0, 1.0, 1.0);

    #[inline]
    pub fn from_array(a: [f32; 3]) -> V3 {
        v3(a[0], a[1], a[2])
    }
    #[inline]
    pub fn to_array(self) -> [f32; 3] {
        [self.x, self.y, self.z]
    }
    #[inline]
    pub fn splat(s: f32) -> V3 {
        v3(s, s, s)
    }
    #[inline]
    pub fn dot(self, o: V3) -> f32 {
        self.x * o.x + self.y * o.y + self.z * o.z
    }
    #[inline]
    pub fn cross(self, o: V3) -> V3 {
        v3(
            self.y * o.z - self.z * o.y,
            self.z * o.x - self.x * o.z,
            self.x * o.y - self.y * o.x,
        )
    }
    #[inline]
    pub fn length_sq(self) -> f32 {
        self.dot(self)
    }
    #[inline]
    pub fn length(self) -> f32 {
        self.length_sq().sqrt()
    }
    /// The unit vector along `self`; `None` for a zero, tiny or non-finite vector.
    #[inline]
    pub fn try_normalize(self) -> Option<V3> {
        let l = self.length();
        if l > 1e-30 && l.is_finite() {
            Some(self * (1.0 / l))
        } else {
            None
        }
    }
    /// The unit vector along `self`, or `fallback` where it has none.
    #[inline]
    pub fn normalize_or(self, fallback: V3) -> V3 {
        self.try_normalize().unwrap_or(fallback)
    }
    #[inline]
    pub fn mul_elem(self, o: V3) -> V3 {
        v3(self.x * o.x, self.y * o.y, self.z * o.z)
    }
    #[inline]
    pub fn min_elem(self, o: V3) -> V3 {
        v3(self.x.min(o.x), self.y.min(o.y), self.z.min(o.z))
    }
    #[inline]
    pub fn max_elem(self, o: V3) -> V3 {
        v3(self.x.max(o.x), self.y.max(o.y), self.z.max(o.z))
    }
    #[inline]
    pub fn max_component(self) -> f32 {
        self.x.max(self.y).max(self.z)
    }
    #[cfg(test)]
    pub fn abs(self) -> V3 {
        v3(self.x.abs(), self.y.abs(), self.z.abs())
    }
    /// Rec. 709 luminance.
    #[inline]
    pub fn luminance(self) -> f32 {
        0.2126 * self.x + 0.7152 * self.y + 0.0722 * self.z
    }
    #[inline]
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.z.is_finite()
    }
    #[inline]
    pub fn is_zero(self) -> bool {
        self.x == 0.0 && self.y == 0.0 && self.z == 0.0
    }
    /// An orthonormal pair (t, b) with t x b = self (self a unit vector; Duff et al. 2017).
    pub fn frame(self) -> (V3, V3) {
        let n = self;
        let sign = 1f32.copysign(n.z);
        let a = -1.0 / (sign + n.z);
        let b = n.x * n.y * a;
        let t = v3(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x);
        let bt = v3(b, sign + n.y * n.y * a, -n.y);
        (t, bt)
    }
}

impl Index<usize> for V3 {
    type Output = f32;
    #[inline]
    fn index(&self, i: usize) -> &f32 {
        match i {
            0 => &self.x,
            1 => &self.y,
            _ => &self.z,
        }
    }
}

impl Add for V3 {
    type Output = V3;
    #[inline]
    fn add(self, o: V3) -> V3 {
        v3(self.x + o.x, self.y + o.y, self.z + o.z)
    }
}
impl AddAssign for V3 {
    #[inline]
    fn add_assign(&mut self, o: V3) {
        *self = *self + o;
    }
}
impl Sub for V3 {
    type Output = V3;
    #[inline]
    fn sub(self, o: V3) -> V3 {
        v3(self.x - o.x, self.y - o.y, self.z - o.z)
    }
}
impl Mul<f32> for V3 {
    type Output = V3;
    #[inline]
    fn mul(self, s: f32) -> V3 {
        v3(self.x * s, self.y * s, self.z * s)
    }
}
impl Mul<V3> for f32 {
    type Output = V3;
    #[inline]
    fn mul(self, v: V3) -> V3 {
        v * self
    }
}
impl MulAssign<f32> for V3 {
    #[inline]
    fn mul_assign(&mut self, s: f32) {
        *self = *self * s;
    }
}
impl Div<f32> for V3 {
    type Output = V3;
    #[inline]
    fn div(self, s: f32) -> V3 {
        self * (1.0 / s)
    }
}
impl Neg for V3 {
    type Output = V3;
    #[inline]
    fn neg(self) -> V3 {
        v3(-self.x, -self.y, -self.z)
    }
}

/// An affine transform as a 4x4 matrix, row-major, acting on row vectors (`p' = p * M`,
/// the translation in the last row), the convention of `ShadingContext`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Mat4 {
    pub m: [[f32; 4]; 4],
}

impl Mat4 {
    pub const IDENTITY: Mat4 = Mat4 {
        m: [
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ],
    };

    pub fn translate(t: V3) -> Mat4 {
        let mut r = Mat4::IDENTITY;
        r.m[3] = [t.x, t.y, t.z, 1.0];
        r
    }

    pub fn scale(s: V3) -> Mat4 {
        let mut r = Mat4::IDENTITY;
        r.m[0][0] = s.x;
        r.m[1][1] = s.y;
        r.m[2][2] = s.z;
        r
    }

    /// Rotation by `degrees` about the unit `axis`, counter-clockwise looking down the axis
    /// toward the origin (right-handed).
    pub fn rotate(axis: V3, degrees: f32) -> Mat4 {
        let a = axis;
        let th = (degrees as f64).to_radians();
        let (s, c) = (th.sin() as f32, th.cos() as f32);
        let t = 1.0 - c;
        // The column-vector matrix R (p' = R p), transposed for row vectors.
        let r = [
            [
                t * a.x * a.x + c,
                t * a.x * a.y - s * a.z,
                t * a.x * a.z + s * a.y,
            ],
            [
                t * a.x * a.y + s * a.z,
                t * a.y * a.y + c,
                t * a.y * a.z - s * a.x,
            ],
            [
                t * a.x * a.z - s * a.y,
                t * a.y * a.z + s * a.x,
                t * a.z * a.z + c,
            ],
        ];
        let mut m = Mat4::IDENTITY;
        for (i, row) in r.iter().enumerate() {
            for (j, &x) in row.iter().enumerate() {
                m.m[j][i] = x;
            }
        }
        m
    }

    /// `self * o`: applies `self` first, then `o`.
    pub fn then(&self, o: &Mat4) -> Mat4 {
        let mut r = [[0f32; 4]; 4];
        for (i, row) in r.iter_mut().enumerate() {
            for (j, x) in row.iter_mut().enumerate() {
                let mut acc = 0f64;
                for k in 0..4 {
                    acc += self.m[i][k] as f64 * o.m[k][j] as f64;
                }
                *x = acc as f32;
            }
        }
        Mat4 { m: r }
    }

    #[inline]
    pub fn point(&self, p: V3) -> V3 {
        let m = &self.m;
        v3(
            p.x * m[0][0] + p.y * m[1][0] + p.z * m[2][0] + m[3][0],
            p.x * m[0][1] + p.y * m[1][1] + p.z * m[2][1] + m[3][1],
            p.x * m[0][2] + p.y * m[1][2] + p.z * m[2][2] + m[3][2],
        )
    }

    #[inline]
    pub fn vector(&self, v: V3) -> V3 {
        let m = &self.m;
        v3(
            v.x * m[0][0] + v.y * m[1][0] + v.z * m[2][0],
            v.x * m[0][1] + v.y * m[1][1] + v.z * m[2][1],
            v.x * m[0][2] + v.y * m[1][2] + v.z * m[2][2],
        )
    }

    /// A normal transformed by the transform whose inverse `self` is: `n * inverse^T`
    /// (not normalised).
    #[inline]
    pub fn normal_by_inverse(&self, n: V3) -> V3 {
        let m = &self.m;
        v3(
            m[0][0] * n.x + m[0][1] * n.y + m[0][2] * n.z,
            m[1][0] * n.x + m[1][1] * n.y + m[1][2] * n.z,
            m[2][0] * n.x + m[2][1] * n.y + m[2][2] * n.z,
        )
    }

    /// The 16 entries, row-major.
    pub fn to_row_major(self) -> [f32; 16] {
        let mut r = [0f32; 16];
        for i in 0..4 {
            for j in 0..4 {
                r[i * 4 + j] = self.m[i][j];
            }
        }
        r
    }
}

/// A transform with its inverse (built together from the operations, so the inverse is
/// exact up to rounding).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Transform {
    pub to_world: Mat4,
    pub to_object: Mat4,
}

impl Default for Transform {
    fn default() -> Self {
        Transform {
            to_world: Mat4::IDENTITY,
            to_object: Mat4::IDENTITY,
        }
    }
}

impl Transform {
    /// Appends an operation applied after the ones so far (`m`, with inverse `inv`).
    pub fn then(&self, m: Mat4, inv: Mat4) -> Transform {
        Transform {
            to_world: self.to_world.then(&m),
            to_object: inv.then(&self.to_object),
        }
    }
}

/// An axis-aligned bounding box.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Aabb {
    pub min: V3,
    pub max: V3,
}

impl Aabb {
    pub const EMPTY: Aabb = Aabb {
        min: v3(f32::INFINITY, f32::INFINITY, f32::INFINITY),
        max: v3(f32::NEG_INFINITY, f32::NEG_INFINITY, f32::NEG_INFINITY),
    };

    #[inline]
    pub fn union(&self, o: &Aabb) -> Aabb {
        Aabb {
            min: self.min.min_elem(o.min),
            max: self.max.max_elem(o.max),
        }
    }
    #[inline]
    pub fn grow(&self, p: V3) -> Aabb {
        Aabb {
            min: self.min.min_elem(p),
            max: self.max.max_elem(p),
        }
    }
    #[inline]
    pub fn centroid(&self) -> V3 {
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
pub(crate) fn offset_ray_origin(p: V3, n: V3) -> V3 {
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
    v3(off(p.x, n.x), off(p.y, n.y), off(p.z, n.z))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn transform_inverse() {
        let t = Transform::default()
            .then(
                Mat4::scale(v3(2.0, 3.0, 0.5)),
                Mat4::scale(v3(0.5, 1.0 / 3.0, 2.0)),
            )
            .then(
                Mat4::rotate(v3(0.0, 1.0, 0.0), 30.0),
                Mat4::rotate(v3(0.0, 1.0, 0.0), -30.0),
            )
            .then(
                Mat4::translate(v3(1.0, 2.0, 3.0)),
                Mat4::translate(v3(-1.0, -2.0, -3.0)),
            );
        let p = v3(0.3, -0.7, 1.1);
        let q = t.to_object.point(t.to_world.point(p));
        assert!((p - q).length() < 1e-5, "{p:?} {q:?}");
        // Rotation about x by -90 degrees takes +z to +y.
        let r = Mat4::rotate(v3(1.0, 0.0, 0.0), -90.0).vector(v3(0.0, 0.0, 1.0));
        assert!((r - v3(0.0, 1.0, 0.0)).length() < 1e-6, "{r:?}");
        // About y by 90 degrees takes +x to -z.
        let r = Mat4::rotate(v3(0.0, 1.0, 0.0), 90.0).vector(v3(1.0, 0.0, 0.0));
        assert!((r - v3(0.0, 0.0, -1.0)).length() < 1e-6, "{r:?}");
    }

    #[test]
    fn frame_is_orthonormal() {
        for n in [
            v3(0.0, 0.0, 1.0),
            v3(0.0, 0.0, -1.0),
            v3(1.0, 2.0, 3.0).normalize_or(V3::ZERO),
        ] {
            let (t, b) = n.frame();
            assert!(t.dot(n).abs() < 1e-6 && b.dot(n).abs() < 1e-6 && t.dot(b).abs() < 1e-6);
            assert!((t.cross(b) - n).length() < 1e-5);
        }
    }
}
