//! The vectors, matrices, transforms, rotations, reflect/refract, place2d, normalmap.
//!
//! MaterialX matrices are row-major with row vectors (`v' = v * M`); the reference GLSL
//! receives the transposed matrices, so its `mx_matrix_mul(mat, v)` is `v * M` here and
//! `mx_matrix_mul(in2, in1)` is `in1 * in2`. Nodes that are nodegraphs in the reference
//! (distance, reflect, refract, place2d) follow the nodegraph's node math in its order.
//! Degenerate inputs follow docs/semantics.md.

use mxjit_runtime::Real;

use super::math::{matrix_dim, safe_div, safe_sqrt};
use super::Cx;
use crate::interp::value::V;
use crate::ops::Op;

/// The ops this family implements.
pub(super) const OPS: &[Op] = &[
    Op::Normalize,
    Op::Magnitude,
    Op::Distance,
    Op::DotProduct,
    Op::CrossProduct,
    Op::TransformPoint,
    Op::TransformVector,
    Op::TransformNormal,
    Op::TransformMatrix,
    Op::CreateMatrix,
    Op::Transpose,
    Op::Determinant,
    Op::InvertMatrix,
    Op::Rotate2d,
    Op::Rotate3d,
    Op::Reflect,
    Op::Refract,
    Op::Place2d,
    Op::NormalMap,
];

/// Evaluates one of [`OPS`].
pub(super) fn eval<'g, R: Real>(op: Op, cx: &Cx<'_, 'g, R>) -> V<'g, R> {
    let l = |i: usize| cx.a(i).lanes();
    match op {
        Op::Normalize => V::f(&normalize(l(0))[..l(0).len().min(4)]),
        Op::Magnitude => V::scalar(length(l(0))),
        Op::Distance => {
            // NG_distance: magnitude(in1 - in2).
            let (a, b) = (l(0), l(1));
            let d = V::from_fn(a.len().min(b.len()), |i| a[i] - b[i]);
            V::scalar(length(d.lanes()))
        }
        Op::DotProduct => V::scalar(dot(l(0), l(1))),
        Op::CrossProduct => V::f(&cross(v3(l(0)), v3(l(1)))),
        Op::TransformPoint | Op::TransformVector | Op::TransformNormal => transform(op, cx),
        Op::TransformMatrix => transform_matrix(cx),
        Op::CreateMatrix => create_matrix(cx),
        Op::Transpose => match matrix_dim(cx.ty) {
            Some(n) if l(0).len() == n * n => V::from_fn(n * n, |i| l(0)[(i % n) * n + i / n]),
            _ => V::Null,
        },
        Op::Determinant => match l(0).len() {
            9 => V::scalar(det33(l(0))),
            16 => V::scalar(det44(l(0))),
            _ => V::Null,
        },
        Op::InvertMatrix => match matrix_dim(cx.ty) {
            Some(n) => V::f(&super::math::inverse(n, l(0))[..n * n]),
            None => V::Null,
        },
        Op::Rotate2d => {
            let v = l(0);
            if v.len() < 2 {
                return V::Null;
            }
            V::f(&rotate2d([v[0], v[1]], cx.a(1).x()))
        }
        Op::Rotate3d => V::f(&rotate3d(v3(l(0)), cx.a(1).x(), v3(l(2)))),
        Op::Reflect => V::f(&reflect(v3(l(0)), v3(l(1)))),
        Op::Refract => V::f(&refract(v3(l(0)), v3(l(1)), cx.a(2).x())),
        Op::Place2d => place2d(cx),
        Op::NormalMap => normalmap(cx),
        _ => V::Null,
    }
}

/// The first three lanes (missing lanes 0).
fn v3<R: Real>(l: &[R]) -> [R; 3] {
    [0, 1, 2].map(|i| l.get(i).copied().unwrap_or(R::ZERO))
}

/// GLSL `dot` as llvmpipe sums it: the lane products added from the last lane down,
/// `((w*w' + z*z') + y*y') + x*x'` (checked bit for bit against the reference).
pub(super) fn dot<R: Real>(a: &[R], b: &[R]) -> R {
    let n = a.len().min(b.len());
    if n == 0 {
        return R::ZERO;
    }
    let mut s = a[n - 1] * b[n - 1];
    for i in (0..n - 1).rev() {
        s = s + a[i] * b[i];
    }
    s
}

/// 2^125, 2^-125, 2^-126 and 2^126: exact scales for [`rescale`].
const SCALE_UP: f64 = 4.253_529_586_511_731e37;
const UNSCALE_UP: f64 = 2.350_988_701_644_575e-38;
const SCALE_DOWN: f64 = 1.175_494_350_822_287_5e-38;
const UNSCALE_DOWN: f64 = 8.507_059_173_023_462e37;

/// For a vector whose squared length `d` left the range of normal f32 values: the squares
/// underflowed (`d` below the smallest normal f32, the zero vector included) or overflowed
/// (`d` infinite while every lane is finite). Then `Some((s, u))`: the vector times the
/// power of two `s` has a squared length in range, and a length times `u` undoes it (both
/// exact). `None` otherwise: the reference's formula applies unchanged (docs/semantics.md).
pub(super) fn rescale<R: Real>(v: &[R], d: R) -> Option<(R, R)> {
    if d < R::lit(f32::MIN_POSITIVE as f64) {
        Some((R::lit(SCALE_UP), R::lit(UNSCALE_UP)))
    } else if d == R::lit(f64::INFINITY) && v.iter().all(|x| x.is_finite()) {
        Some((R::lit(SCALE_DOWN), R::lit(UNSCALE_DOWN)))
    } else {
        None
    }
}

/// GLSL `length(v) = sqrt(dot(v, v))`, computed on the vector scaled by a power of two
/// when the squares underflow or overflow ([`rescale`]).
pub(super) fn length<R: Real>(v: &[R]) -> R {
    let d = dot(v, v);
    match rescale(v, d) {
        Some((s, u)) => {
            let w: Vec<R> = v.iter().map(|x| *x * s).collect();
            dot(&w, &w).sqrt() * u
        }
        None => d.sqrt(),
    }
}

/// GLSL `normalize(v) = v * inversesqrt(dot(v, v))`; the zero vector gives 0. When the
/// squares underflow or overflow, the vector is first scaled by a power of two
/// ([`rescale`]), which leaves its direction exact.
pub(super) fn normalize<R: Real>(v: &[R]) -> [R; 4] {
    let mut out = [R::ZERO; 4];
    let mut w = [R::ZERO; 4];
    let n = v.len().min(4);
    w[..n].copy_from_slice(&v[..n]);
    let mut d = dot(&w[..n], &w[..n]);
    if let Some((s, _)) = rescale(&w[..n], d) {
        for x in w[..n].iter_mut() {
            *x = *x * s;
        }
        d = dot(&w[..n], &w[..n]);
    }
    if d == R::ZERO {
        return out;
    }
    let s = R::ONE / d.sqrt();
    for (o, x) in out.iter_mut().zip(&w[..n]) {
        *o = *x * s;
    }
    out
}

fn normalize3<R: Real>(v: [R; 3]) -> [R; 3] {
    let n = normalize(&v);
    [n[0], n[1], n[2]]
}

/// GLSL `cross(a, b)`.
fn cross<R: Real>(a: [R; 3], b: [R; 3]) -> [R; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// `v * M` for a row vector `v` of `n` lanes and an `n` x `n` row-major matrix: lane j is
/// `sum_i v[i] * m[i][j]` in i order (the reference's `mx_matrix_mul(mat, v)`).
fn vec_mat<R: Real>(v: &[R], m: &[R], n: usize) -> [R; 4] {
    let mut out = [R::ZERO; 4];
    for (j, o) in out.iter_mut().enumerate().take(n) {
        let mut s = v[0] * m[j];
        for i in 1..n {
            s = s + v[i] * m[i * n + j];
        }
        *o = s;
    }
    out
}

fn lit16<R: Real>(m: &[f32; 16]) -> [R; 16] {
    m.map(|x| R::lit(x as f64))
}

/// transformpoint/vector/normal as the reference's HwTransformNode: object (or model) to
/// world uses the object-to-world matrix, world to object the world-to-object matrix, any
/// other pair none. A point is `(p, 1) * M`, a vector `(v, 0) * M`; a normal is `(n, 0)`
/// times the inverse transpose (`W2O^T` from object, `O2W^T` from world) and is then
/// normalized, also when no matrix applies.
fn transform<'g, R: Real>(op: Op, cx: &Cx<'_, 'g, R>) -> V<'g, R> {
    let v = v3(cx.a(0).lanes());
    let (from, to) = (cx.a(1).str(), cx.a(2).str());
    let object = |s: &str| s == "object" || s == "model";
    let to_world = object(from) && to == "world";
    let to_object = from == "world" && object(to);
    let (o2w, w2o) = (&cx.ctx.object_to_world, &cx.ctx.world_to_object);
    let m: Option<[R; 16]> = match op {
        Op::TransformNormal if to_world => Some(transpose44(&lit16(w2o))),
        Op::TransformNormal if to_object => Some(transpose44(&lit16(o2w))),
        _ if to_world => Some(lit16(o2w)),
        _ if to_object => Some(lit16(w2o)),
        _ => None,
    };
    let mut r = v;
    if let Some(m) = m {
        // Lane j = v.x*m[0][j] + v.y*m[1][j] + v.z*m[2][j] (+ m[3][j] for a point; the
        // homogeneous 0 of a vector contributes nothing).
        for (j, o) in r.iter_mut().enumerate() {
            let mut s = v[0] * m[j] + v[1] * m[4 + j] + v[2] * m[8 + j];
            if op == Op::TransformPoint {
                s = s + m[12 + j];
            }
            *o = s;
        }
    }
    if op == Op::TransformNormal {
        r = normalize3(r);
    }
    V::f(&r)
}

fn transpose44<R: Real>(m: &[R; 16]) -> [R; 16] {
    core::array::from_fn(|i| m[(i % 4) * 4 + i / 4])
}

/// transformmatrix: `v * M`; vector2 with matrix33 and vector3 with matrix44 are
/// homogeneous (`(v, 1) * M`, leading lanes kept).
fn transform_matrix<'g, R: Real>(cx: &Cx<'_, 'g, R>) -> V<'g, R> {
    let (v, m) = (cx.a(0).lanes(), cx.a(1).lanes());
    let n = match m.len() {
        9 => 3,
        16 => 4,
        _ => return V::Null,
    };
    let k = v.len();
    if k == 0 || k > n {
        return V::Null;
    }
    let mut h = [R::ONE; 4];
    h[..k].copy_from_slice(v);
    if k == n {
        return V::f(&vec_mat(v, m, n)[..n]);
    }
    // Homogeneous: the trailing 1 multiplies exactly, so lane j ends with `+ m[n-1][j]`.
    V::from_fn(k, |j| {
        let mut s = h[0] * m[j];
        for i in 1..n - 1 {
            s = s + h[i] * m[i * n + j];
        }
        s + m[(n - 1) * n + j]
    })
}

/// creatematrix: the inputs are the rows; vector3 rows of a matrix44 get a 0 column and
/// the last row a 1.
fn create_matrix<'g, R: Real>(cx: &Cx<'_, 'g, R>) -> V<'g, R> {
    let n = match matrix_dim(cx.ty) {
        Some(n) => n,
        None => return V::Null,
    };
    V::from_fn(n * n, |idx| {
        let (i, j) = (idx / n, idx % n);
        let row = cx.args.get(i).map(|a| a.lanes()).unwrap_or(&[]);
        match row.get(j) {
            Some(x) => *x,
            None if i == n - 1 && j == n - 1 => R::ONE,
            None => R::ZERO,
        }
    })
}

/// `m[r][c]` of a row-major `n` x `n` matrix.
#[inline(always)]
fn at<R: Real>(m: &[R], n: usize, r: usize, c: usize) -> R {
    m[r * n + c]
}

/// GLSL `determinant` of a 3x3 matrix as Mesa expands it (cofactors of row 0).
pub(super) fn det33<R: Real>(m: &[R]) -> R {
    let e = |r, c| at(m, 3, r, c);
    let f1 = e(1, 1) * e(2, 2) - e(1, 2) * e(2, 1);
    let f2 = e(1, 0) * e(2, 2) - e(1, 2) * e(2, 0);
    let f3 = e(1, 0) * e(2, 1) - e(1, 1) * e(2, 0);
    e(0, 0) * f1 - e(0, 1) * f2 + e(0, 2) * f3
}

/// GLSL `determinant` of a 4x4 matrix as Mesa expands it (2x2 minors of rows 2-3, then
/// cofactors of row 1, dotted with row 0).
pub(super) fn det44<R: Real>(m: &[R]) -> R {
    let e = |r, c| at(m, 4, r, c);
    let s0 = e(2, 2) * e(3, 3) - e(3, 2) * e(2, 3);
    let s1 = e(2, 1) * e(3, 3) - e(3, 1) * e(2, 3);
    let s2 = e(2, 1) * e(3, 2) - e(3, 1) * e(2, 2);
    let s3 = e(2, 0) * e(3, 3) - e(3, 0) * e(2, 3);
    let s4 = e(2, 0) * e(3, 2) - e(3, 0) * e(2, 2);
    let s5 = e(2, 0) * e(3, 1) - e(3, 0) * e(2, 1);
    let adj = [
        e(1, 1) * s0 - e(1, 2) * s1 + e(1, 3) * s2,
        -(e(1, 0) * s0 - e(1, 2) * s3 + e(1, 3) * s4),
        e(1, 0) * s1 - e(1, 1) * s3 + e(1, 3) * s5,
        -(e(1, 0) * s2 - e(1, 1) * s4 + e(1, 2) * s5),
    ];
    dot(&m[0..4], &adj)
}

/// GLSL `inverse` of a 3x3 row-major matrix (adjugate / determinant, Mesa's expansion);
/// `None` when the determinant is 0.
pub(super) fn inverse33<R: Real>(m: &[R]) -> Option<[R; 16]> {
    let e = |r, c| at(m, 3, r, c);
    // In Mesa's terms m[c][r] of the GLSL (transposed) matrix is e(c, r) here.
    let f11_22_21_12 = e(1, 1) * e(2, 2) - e(2, 1) * e(1, 2);
    let f10_22_20_12 = e(1, 0) * e(2, 2) - e(2, 0) * e(1, 2);
    let f10_21_20_11 = e(1, 0) * e(2, 1) - e(2, 0) * e(1, 1);
    let det = e(0, 0) * f11_22_21_12 - e(0, 1) * f10_22_20_12 + e(0, 2) * f10_21_20_11;
    if det == R::ZERO {
        return None;
    }
    // adj[c][r] (GLSL column c, row r) is stored at row c, column r.
    let adj = [
        f11_22_21_12,
        -(e(0, 1) * e(2, 2) - e(2, 1) * e(0, 2)),
        e(0, 1) * e(1, 2) - e(1, 1) * e(0, 2),
        -f10_22_20_12,
        e(0, 0) * e(2, 2) - e(2, 0) * e(0, 2),
        -(e(0, 0) * e(1, 2) - e(1, 0) * e(0, 2)),
        f10_21_20_11,
        -(e(0, 0) * e(2, 1) - e(2, 0) * e(0, 1)),
        e(0, 0) * e(1, 1) - e(1, 0) * e(0, 1),
    ];
    let mut out = [R::ZERO; 16];
    for (o, a) in out.iter_mut().zip(adj) {
        *o = a / det;
    }
    Some(out)
}

/// GLSL `inverse` of a 4x4 row-major matrix (Mesa's expansion); `None` when the
/// determinant is 0.
pub(super) fn inverse44<R: Real>(m: &[R]) -> Option<[R; 16]> {
    let e = |r, c| at(m, 4, r, c);
    let sf = [
        e(2, 2) * e(3, 3) - e(3, 2) * e(2, 3),
        e(2, 1) * e(3, 3) - e(3, 1) * e(2, 3),
        e(2, 1) * e(3, 2) - e(3, 1) * e(2, 2),
        e(2, 0) * e(3, 3) - e(3, 0) * e(2, 3),
        e(2, 0) * e(3, 2) - e(3, 0) * e(2, 2),
        e(2, 0) * e(3, 1) - e(3, 0) * e(2, 1),
        e(1, 2) * e(3, 3) - e(3, 2) * e(1, 3),
        e(1, 1) * e(3, 3) - e(3, 1) * e(1, 3),
        e(1, 1) * e(3, 2) - e(3, 1) * e(1, 2),
        e(1, 0) * e(3, 3) - e(3, 0) * e(1, 3),
        e(1, 0) * e(3, 2) - e(3, 0) * e(1, 2),
        e(1, 1) * e(3, 3) - e(3, 1) * e(1, 3),
        e(1, 0) * e(3, 1) - e(3, 0) * e(1, 1),
        e(1, 2) * e(2, 3) - e(2, 2) * e(1, 3),
        e(1, 1) * e(2, 3) - e(2, 1) * e(1, 3),
        e(1, 1) * e(2, 2) - e(2, 1) * e(1, 2),
        e(1, 0) * e(2, 3) - e(2, 0) * e(1, 3),
        e(1, 0) * e(2, 2) - e(2, 0) * e(1, 2),
        e(1, 0) * e(2, 1) - e(2, 0) * e(1, 1),
    ];
    let t = |a: R, x: R, b: R, y: R, c: R, z: R| a * x - b * y + c * z;
    // adj[c][r]: GLSL column c, row r; stored at row c, column r.
    let mut adj = [R::ZERO; 16];
    adj[0] = t(e(1, 1), sf[0], e(1, 2), sf[1], e(1, 3), sf[2]);
    adj[4] = -t(e(1, 0), sf[0], e(1, 2), sf[3], e(1, 3), sf[4]);
    adj[8] = t(e(1, 0), sf[1], e(1, 1), sf[3], e(1, 3), sf[5]);
    adj[12] = -t(e(1, 0), sf[2], e(1, 1), sf[4], e(1, 2), sf[5]);
    adj[1] = -t(e(0, 1), sf[0], e(0, 2), sf[1], e(0, 3), sf[2]);
    adj[5] = t(e(0, 0), sf[0], e(0, 2), sf[3], e(0, 3), sf[4]);
    adj[9] = -t(e(0, 0), sf[1], e(0, 1), sf[3], e(0, 3), sf[5]);
    adj[13] = t(e(0, 0), sf[2], e(0, 1), sf[4], e(0, 2), sf[5]);
    adj[2] = t(e(0, 1), sf[6], e(0, 2), sf[7], e(0, 3), sf[8]);
    adj[6] = -t(e(0, 0), sf[6], e(0, 2), sf[9], e(0, 3), sf[10]);
    adj[10] = t(e(0, 0), sf[11], e(0, 1), sf[9], e(0, 3), sf[12]);
    adj[14] = -t(e(0, 0), sf[8], e(0, 1), sf[10], e(0, 2), sf[12]);
    adj[3] = -t(e(0, 1), sf[13], e(0, 2), sf[14], e(0, 3), sf[15]);
    adj[7] = t(e(0, 0), sf[13], e(0, 2), sf[16], e(0, 3), sf[17]);
    adj[11] = -t(e(0, 0), sf[14], e(0, 1), sf[16], e(0, 3), sf[18]);
    adj[15] = t(e(0, 0), sf[15], e(0, 1), sf[17], e(0, 2), sf[18]);
    // Mesa sums the determinant as m00*a0 + (m01*a4 + (m02*a8 + m03*a12)).
    let det = e(0, 0) * adj[0] + (e(0, 1) * adj[4] + (e(0, 2) * adj[8] + e(0, 3) * adj[12]));
    if det == R::ZERO {
        return None;
    }
    for a in adj.iter_mut() {
        *a = *a / det;
    }
    Some(adj)
}

/// GLSL `radians(deg)`.
fn radians<R: Real>(deg: R) -> R {
    deg * R::lit(core::f64::consts::PI / 180.0)
}

/// An angle in degrees less its whole turns, `a - 360 trunc(a / 360)`: exactly `a` below one
/// turn (the reference's result), and for larger angles the same angle, reduced exactly
/// before `radians` rounds it (docs/semantics.md: rotating by 1e7 degrees in f32 would
/// otherwise be off by 3e-3).
fn reduce_degrees<R: Real>(a: R) -> R {
    let turn = R::lit(360.0);
    a - (a / turn).trunc() * turn
}

/// mx_rotate_vector2: `(c*x + s*y, -s*x + c*y)`, angle in degrees (whole turns removed
/// first, [`reduce_degrees`]). A reduced angle of exactly 0 gives `v` itself: the formula
/// would give `v` too (up to the sign of a zero lane) but for an infinite lane, whose
/// product with `sin 0 = 0` is NaN in the other lane.
fn rotate2d<R: Real>(v: [R; 2], amount: R) -> [R; 2] {
    let r = radians(reduce_degrees(amount));
    if r == R::ZERO {
        return v;
    }
    let (sa, ca) = (r.sin(), r.cos());
    [ca * v[0] + sa * v[1], -sa * v[0] + ca * v[1]]
}

/// mx_rotate_vector3: Rodrigues with `axis = normalize(axis)` (a zero axis gives 0),
/// `v*c + cross(v, axis)*s + axis*dot(axis, v)*(1-c)`, angle in degrees (whole turns
/// removed first, [`reduce_degrees`]). A reduced angle of exactly 0 gives `v`, as in
/// [`rotate2d`].
fn rotate3d<R: Real>(v: [R; 3], amount: R, axis: [R; 3]) -> [R; 3] {
    let axis = normalize3(axis);
    let r = radians(reduce_degrees(amount));
    if r == R::ZERO {
        return v;
    }
    let (s, c) = (r.sin(), r.cos());
    let oc = R::ONE - c;
    let x = cross(v, axis);
    let d = dot(&axis, &v);
    core::array::from_fn(|i| v[i] * c + x[i] * s + axis[i] * d * oc)
}

/// NG_reflect_vector3: `in - normal * (dot(normal, in) * 2)`.
fn reflect<R: Real>(i: [R; 3], n: [R; 3]) -> [R; 3] {
    let d2 = dot(&n, &i) * R::TWO;
    core::array::from_fn(|k| i[k] - n[k] * d2)
}

/// NG_refract_vector3: `k = 1 - ior^2 * (1 - dot(in, n)^2)`; `0 > k` gives 0, else
/// `in*ior - n*(ior*dot + sqrt(k))`.
fn refract<R: Real>(i: [R; 3], n: [R; 3], ior: R) -> [R; 3] {
    let d = dot(&i, &n);
    let k = R::ONE - (ior * ior) * (R::ONE - d * d);
    if R::ZERO > k {
        return [R::ZERO; 3];
    }
    let f = ior * d + safe_sqrt(k);
    core::array::from_fn(|c| i[c] * ior - n[c] * f)
}

/// NG_place2d_vector2. operationorder 0 (or less): `rotate((t - pivot) / scale) - offset +
/// pivot`; 1: `rotate(t - pivot - offset) / scale + pivot`; other values select the
/// reference switch's unconnected inputs, (0, 0).
fn place2d<'g, R: Real>(cx: &Cx<'_, 'g, R>) -> V<'g, R> {
    let v2 = |i: usize| {
        let a = cx.a(i);
        [a.lane(0), a.lane(1)]
    };
    let (t, pivot, scale, offset) = (v2(0), v2(1), v2(2), v2(4));
    let rot = cx.a(3).x();
    let which = cx.a(5).int();
    let sub = |a: [R; 2], b: [R; 2]| [a[0] - b[0], a[1] - b[1]];
    let add = |a: [R; 2], b: [R; 2]| [a[0] + b[0], a[1] + b[1]];
    let div = |a: [R; 2], b: [R; 2]| [safe_div(a[0], b[0]), safe_div(a[1], b[1])];
    let p = sub(t, pivot);
    let r = match which {
        i32::MIN..=0 => add(sub(rotate2d(div(p, scale), rot), offset), pivot),
        1 => add(div(rotate2d(sub(p, offset), rot), scale), pivot),
        _ => [R::ZERO; 2],
    };
    V::f(&r)
}

/// mx_normalmap_vector2: `v = dot(v, v) == 0 ? (0, 0, 1) : v*2 - 1`, then
/// `normalize(T*v.x*s.x + B*v.y*s.y + N*v.z)`. For `ND_normalmap_float` the reference
/// passes `vec2(scale)`, and its compiler (Mesa NIR) factors the shared scale out of the
/// sum: `normalize((T*v.x + B*v.y)*s + N*v.z)`, which is what it computes (checked bit for
/// bit), so that is the float variant's formula.
fn normalmap<'g, R: Real>(cx: &Cx<'_, 'g, R>) -> V<'g, R> {
    let v = v3(cx.a(0).lanes());
    let s = cx.a(1);
    let (n, t, b) = (
        v3(cx.a(2).lanes()),
        v3(cx.a(3).lanes()),
        v3(cx.a(4).lanes()),
    );
    let v = if dot(&v, &v) == R::ZERO {
        [R::ZERO, R::ZERO, R::ONE]
    } else {
        v.map(|x| x * R::TWO - R::ONE)
    };
    let r: [R; 3] = if s.lanes().len() == 1 {
        let s = s.x();
        core::array::from_fn(|i| (t[i] * v[0] + b[i] * v[1]) * s + n[i] * v[2])
    } else {
        let (sx, sy) = (s.lane(0), s.lane(1));
        core::array::from_fn(|i| t[i] * v[0] * sx + b[i] * v[1] * sy + n[i] * v[2])
    };
    V::f(&normalize3(r))
}
