//! The vectors, matrices, transforms, rotations, reflect/refract, place2d, normalmap.
//!
//! MaterialX matrices are row-major with row vectors (`v' = v * M`); the reference GLSL
//! receives the transposed matrices, so its `mx_matrix_mul(mat, v)` is `v * M` here and
//! `mx_matrix_mul(in2, in1)` is `in1 * in2`. Nodes that are nodegraphs in the reference
//! (distance, reflect, refract, place2d) follow the nodegraph's node math in its order.
//! Degenerate inputs follow docs/semantics.md.

use super::{safe_div, safe_sqrt, select_n, Args, CtxMatrix, Func, Lanes, Ops, Val};
use crate::ops::Op;
use crate::types::Type;

/// Evaluates `op`, one of this family's ops (the registry's `Native` entries of the family) for output type `ty`; `None` for another op or arguments of
/// the wrong kind.
pub fn eval<O: Ops>(o: &mut O, op: Op, ty: &Type, a: &Args<'_, O>) -> Option<Val<O>> {
    let l = |i: usize| a.lanes(i);
    let dim = match ty {
        Type::Matrix33 => Some(3),
        Type::Matrix44 => Some(4),
        _ => None,
    };
    let one = |x| Some(Val::F(smallvec::smallvec![x]));
    let three = |x: [O::F; 3]| Some(Val::F(Lanes::<O>::from_slice(&x)));
    match op {
        Op::Normalize => {
            let v = l(0)?;
            Some(Val::F(Lanes::<O>::from_slice(
                &normalize(o, v)?[..v.len().min(4)],
            )))
        }
        Op::Magnitude => one(length(o, l(0)?)),
        // NG_distance: magnitude(in1 - in2).
        Op::Distance => {
            let (x, y) = (l(0)?, l(1)?);
            let d: Lanes<O> = x.iter().zip(y).map(|(p, q)| o.sub(*p, *q)).collect();
            one(length(o, &d))
        }
        Op::DotProduct => one(dot(o, l(0)?, l(1)?)),
        Op::CrossProduct => {
            let (x, y) = (v3(o, l(0)?), v3(o, l(1)?));
            three(cross(o, x, y))
        }
        Op::TransformPoint | Op::TransformVector | Op::TransformNormal => {
            let v = v3(o, l(0)?);
            three(transform(o, op, v, a.str(1)?, a.str(2)?))
        }
        Op::TransformMatrix => transform_matrix(o, l(0)?, l(1)?).map(Val::F),
        // creatematrix: the inputs are the rows; vector3 rows of a matrix44 get a 0 column
        // and the last row a 1.
        Op::CreateMatrix => {
            let n = dim?;
            let mut out = Lanes::<O>::new();
            for idx in 0..n * n {
                let (i, j) = (idx / n, idx % n);
                let row = a.lanes(i).unwrap_or(&[]);
                out.push(match row.get(j) {
                    Some(x) => *x,
                    None if i == n - 1 && j == n - 1 => o.c(1.0),
                    None => o.c(0.0),
                });
            }
            Some(Val::F(out))
        }
        Op::Transpose => {
            let (n, m) = (dim?, l(0)?);
            if m.len() != n * n {
                return None;
            }
            Some(Val::F((0..n * n).map(|i| m[(i % n) * n + i / n]).collect()))
        }
        Op::Determinant => match l(0)? {
            m if m.len() == 9 => one(det33(o, m)),
            m if m.len() == 16 => one(det44(o, m)),
            _ => None,
        },
        Op::InvertMatrix => inverse(o, dim?, l(0)?).map(Val::F),
        Op::Rotate2d => {
            let v = l(0)?;
            if v.len() < 2 {
                return None;
            }
            let r = rotate2d(o, [v[0], v[1]], a.x(1, 0)?);
            Some(Val::F(Lanes::<O>::from_slice(&r)))
        }
        Op::Rotate3d => {
            let (v, axis) = (v3(o, l(0)?), v3(o, l(2)?));
            three(rotate3d(o, v, a.x(1, 0)?, axis))
        }
        Op::Reflect => {
            let (i, n) = (v3(o, l(0)?), v3(o, l(1)?));
            three(reflect(o, i, n))
        }
        Op::Refract => {
            let (i, n) = (v3(o, l(0)?), v3(o, l(1)?));
            three(refract(o, i, n, a.x(2, 0)?))
        }
        Op::Place2d => place2d(o, a).map(|r| Val::F(Lanes::<O>::from_slice(&r))),
        Op::NormalMap => three(normalmap(o, a)?),
        _ => None,
    }
}

/// The first three lanes (missing lanes 0).
fn v3<O: Ops>(o: &mut O, l: &[O::F]) -> [O::F; 3] {
    core::array::from_fn(|i| l.get(i).copied().unwrap_or_else(|| o.c(0.0)))
}

/// GLSL `dot` as llvmpipe sums it: the lane products added from the last lane down,
/// `((w*w' + z*z') + y*y') + x*x'` (checked bit for bit against the reference).
pub fn dot<O: Ops>(o: &mut O, a: &[O::F], b: &[O::F]) -> O::F {
    let n = a.len().min(b.len());
    if n == 0 {
        return o.c(0.0);
    }
    let mut s = o.mul(a[n - 1], b[n - 1]);
    for i in (0..n - 1).rev() {
        let p = o.mul(a[i], b[i]);
        s = o.add(s, p);
    }
    s
}

/// For a vector `v` whose squared length `d` left the range of normal f32 values, the
/// squares underflowed (`d` below the smallest normal f32, the zero vector included) or
/// overflowed (`d` infinite while every lane is finite): then `need` holds, `v` times the
/// power of two `s` has a squared length in range and a length times `u` undoes it (both
/// exact). Otherwise the reference's formula applies unchanged (docs/semantics.md).
/// Gives `(need, s, u)`.
fn rescale<O: Ops>(o: &mut O, v: &[O::F], d: O::F) -> (O::B, O::F, O::F) {
    let tiny = o.c(f32::MIN_POSITIVE as f64);
    let inf = o.c(f64::INFINITY);
    let small = o.lt(d, tiny);
    let mut big = o.eq(d, inf);
    for x in v {
        let f = o.finite(*x);
        big = o.and(big, f);
    }
    let need = o.or(small, big);
    let (up, down) = (o.c(2f64.powi(125)), o.c(2f64.powi(-126)));
    let (un_up, un_down) = (o.c(2f64.powi(-125)), o.c(2f64.powi(126)));
    let s = o.select(small, up, down);
    let u = o.select(small, un_up, un_down);
    (need, s, u)
}

/// GLSL `length(v) = sqrt(dot(v, v))`, computed on the vector scaled by a power of two
/// when the squares underflow or overflow ([`rescale`]).
pub fn length<O: Ops>(o: &mut O, v: &[O::F]) -> O::F {
    let d = dot(o, v, v);
    let (need, s, u) = rescale(o, v, d);
    let w: Lanes<O> = v.iter().map(|x| o.mul(*x, s)).collect();
    let dw = dot(o, &w, &w);
    let r = o.sqrt(dw);
    let scaled = o.mul(r, u);
    let plain = o.sqrt(d);
    o.select(need, scaled, plain)
}

/// GLSL `normalize(v) = v * inversesqrt(dot(v, v))` of up to 4 lanes (the rest 0); the
/// zero vector gives 0. When the squares underflow or overflow, the vector is first scaled
/// by a power of two ([`rescale`]), which leaves its direction exact.
pub fn normalize<O: Ops>(o: &mut O, v: &[O::F]) -> Option<[O::F; 4]> {
    let n = v.len().min(4);
    if n == 0 {
        return None;
    }
    let v = &v[..n];
    let d = dot(o, v, v);
    let (need, s, _) = rescale(o, v, d);
    let w: Lanes<O> = v.iter().map(|x| o.mul(*x, s)).collect();
    let dw = dot(o, &w, &w);
    let d = o.select(need, dw, d);
    let (zero, one) = (o.c(0.0), o.c(1.0));
    let is_zero = o.eq(d, zero);
    let r = o.sqrt(d);
    let inv = o.div(one, r);
    let mut out = [zero; 4];
    for k in 0..n {
        let x = o.select(need, w[k], v[k]);
        let m = o.mul(x, inv);
        out[k] = o.select(is_zero, zero, m);
    }
    Some(out)
}

fn normalize3<O: Ops>(o: &mut O, v: [O::F; 3]) -> [O::F; 3] {
    let n = normalize(o, &v).expect("three lanes");
    [n[0], n[1], n[2]]
}

/// GLSL `cross(a, b)`.
fn cross<O: Ops>(o: &mut O, a: [O::F; 3], b: [O::F; 3]) -> [O::F; 3] {
    [(1, 2), (2, 0), (0, 1)].map(|(i, j)| {
        let p = o.mul(a[i], b[j]);
        let q = o.mul(a[j], b[i]);
        o.sub(p, q)
    })
}

/// transformpoint/vector/normal as the reference's HwTransformNode: object (or model) to
/// world uses the object-to-world matrix, world to object the world-to-object matrix, any
/// other pair none. A point is `(p, 1) * M`, a vector `(v, 0) * M`; a normal is `(n, 0)`
/// times the inverse transpose (`W2O^T` from object, `O2W^T` from world) and is then
/// normalized, also when no matrix applies.
fn transform<O: Ops>(o: &mut O, op: Op, v: [O::F; 3], from: &str, to: &str) -> [O::F; 3] {
    let object = |s: &str| s == "object" || s == "model";
    let to_world = object(from) && to == "world";
    let to_object = from == "world" && object(to);
    let transpose =
        |m: [O::F; 16]| -> [O::F; 16] { core::array::from_fn(|i| m[(i % 4) * 4 + i / 4]) };
    let m = match op {
        Op::TransformNormal if to_world => Some(transpose(o.ctx_matrix(CtxMatrix::WorldToObject))),
        Op::TransformNormal if to_object => Some(transpose(o.ctx_matrix(CtxMatrix::ObjectToWorld))),
        _ if to_world => Some(o.ctx_matrix(CtxMatrix::ObjectToWorld)),
        _ if to_object => Some(o.ctx_matrix(CtxMatrix::WorldToObject)),
        _ => None,
    };
    let mut r = v;
    if let Some(m) = m {
        // Lane j = v.x*m[0][j] + v.y*m[1][j] + v.z*m[2][j] (+ m[3][j] for a point; the
        // homogeneous 0 of a vector contributes nothing).
        for (j, out) in r.iter_mut().enumerate() {
            let p0 = o.mul(v[0], m[j]);
            let p1 = o.mul(v[1], m[4 + j]);
            let s = o.add(p0, p1);
            let p2 = o.mul(v[2], m[8 + j]);
            let mut s = o.add(s, p2);
            if op == Op::TransformPoint {
                s = o.add(s, m[12 + j]);
            }
            *out = s;
        }
    }
    if op == Op::TransformNormal {
        r = normalize3(o, r);
    }
    r
}

/// transformmatrix: `v * M`; vector2 with matrix33 and vector3 with matrix44 are
/// homogeneous (`(v, 1) * M`, leading lanes kept). Lane j of `v * M` is `sum_i v[i] *
/// m[i][j]` in i order (the reference's `mx_matrix_mul(mat, v)`); the trailing 1 of a
/// homogeneous vector multiplies exactly, so its lane ends with `+ m[n-1][j]`.
fn transform_matrix<O: Ops>(o: &mut O, v: &[O::F], m: &[O::F]) -> Option<Lanes<O>> {
    let n = match m.len() {
        9 => 3,
        16 => 4,
        _ => return None,
    };
    let k = v.len();
    if k == 0 || k > n {
        return None;
    }
    // Homogeneous: lanes past the vector's are 1.
    let one = o.c(1.0);
    let h: [O::F; 4] = core::array::from_fn(|i| v.get(i).copied().unwrap_or(one));
    let terms = if k == n { n } else { n - 1 };
    let mut out = Lanes::<O>::new();
    for j in 0..k.min(n) {
        let mut s = o.mul(h[0], m[j]);
        for i in 1..terms {
            let p = o.mul(h[i], m[i * n + j]);
            s = o.add(s, p);
        }
        if k < n {
            s = o.add(s, m[(n - 1) * n + j]);
        }
        out.push(s);
    }
    Some(out)
}

/// `m[r][c]` of a row-major `n` x `n` matrix.
#[inline(always)]
fn at<F: Copy>(m: &[F], n: usize, r: usize, c: usize) -> F {
    m[r * n + c]
}

/// `a*x - b*y`.
fn d2<O: Ops>(o: &mut O, a: O::F, x: O::F, b: O::F, y: O::F) -> O::F {
    let p = o.mul(a, x);
    let q = o.mul(b, y);
    o.sub(p, q)
}

/// `a*x - b*y + c*z`.
fn t3<O: Ops>(o: &mut O, a: O::F, x: O::F, b: O::F, y: O::F, c: O::F, z: O::F) -> O::F {
    let s = d2(o, a, x, b, y);
    let r = o.mul(c, z);
    o.add(s, r)
}

/// GLSL `determinant` of a 3x3 matrix as Mesa expands it (cofactors of row 0).
pub fn det33<O: Ops>(o: &mut O, m: &[O::F]) -> O::F {
    let e = |r, c| at(m, 3, r, c);
    let f1 = d2(o, e(1, 1), e(2, 2), e(1, 2), e(2, 1));
    let f2 = d2(o, e(1, 0), e(2, 2), e(1, 2), e(2, 0));
    let f3 = d2(o, e(1, 0), e(2, 1), e(1, 1), e(2, 0));
    t3(o, e(0, 0), f1, e(0, 1), f2, e(0, 2), f3)
}

/// GLSL `determinant` of a 4x4 matrix as Mesa expands it (2x2 minors of rows 2-3, then
/// cofactors of row 1, dotted with row 0).
pub fn det44<O: Ops>(o: &mut O, m: &[O::F]) -> O::F {
    let e = |r, c| at(m, 4, r, c);
    let s0 = d2(o, e(2, 2), e(3, 3), e(3, 2), e(2, 3));
    let s1 = d2(o, e(2, 1), e(3, 3), e(3, 1), e(2, 3));
    let s2 = d2(o, e(2, 1), e(3, 2), e(3, 1), e(2, 2));
    let s3 = d2(o, e(2, 0), e(3, 3), e(3, 0), e(2, 3));
    let s4 = d2(o, e(2, 0), e(3, 2), e(3, 0), e(2, 2));
    let s5 = d2(o, e(2, 0), e(3, 1), e(3, 0), e(2, 1));
    let a0 = t3(o, e(1, 1), s0, e(1, 2), s1, e(1, 3), s2);
    let a1 = t3(o, e(1, 0), s0, e(1, 2), s3, e(1, 3), s4);
    let a1 = o.neg(a1);
    let a2 = t3(o, e(1, 0), s1, e(1, 1), s3, e(1, 3), s5);
    let a3 = t3(o, e(1, 0), s2, e(1, 1), s4, e(1, 2), s5);
    let a3 = o.neg(a3);
    dot(o, &m[0..4], &[a0, a1, a2, a3])
}

/// GLSL `inverse` of a 3x3 row-major matrix (adjugate / determinant, Mesa's expansion),
/// with the determinant.
fn inverse33<O: Ops>(o: &mut O, m: &[O::F]) -> ([O::F; 9], O::F) {
    let e = |r, c| at(m, 3, r, c);
    // In Mesa's terms m[c][r] of the GLSL (transposed) matrix is e(c, r) here.
    let f11_22_21_12 = d2(o, e(1, 1), e(2, 2), e(2, 1), e(1, 2));
    let f10_22_20_12 = d2(o, e(1, 0), e(2, 2), e(2, 0), e(1, 2));
    let f10_21_20_11 = d2(o, e(1, 0), e(2, 1), e(2, 0), e(1, 1));
    let det = t3(
        o,
        e(0, 0),
        f11_22_21_12,
        e(0, 1),
        f10_22_20_12,
        e(0, 2),
        f10_21_20_11,
    );
    // adj[c][r] (GLSL column c, row r) is stored at row c, column r.
    let a1 = d2(o, e(0, 1), e(2, 2), e(2, 1), e(0, 2));
    let a2 = d2(o, e(0, 1), e(1, 2), e(1, 1), e(0, 2));
    let a4 = d2(o, e(0, 0), e(2, 2), e(2, 0), e(0, 2));
    let a5 = d2(o, e(0, 0), e(1, 2), e(1, 0), e(0, 2));
    let a7 = d2(o, e(0, 0), e(2, 1), e(2, 0), e(0, 1));
    let a8 = d2(o, e(0, 0), e(1, 1), e(1, 0), e(0, 1));
    let adj = [
        f11_22_21_12,
        o.neg(a1),
        a2,
        o.neg(f10_22_20_12),
        a4,
        o.neg(a5),
        f10_21_20_11,
        o.neg(a7),
        a8,
    ];
    (adj.map(|x| o.div(x, det)), det)
}

/// One entry of a 4x4 adjugate: where it goes, whether it is negated, the row and columns
/// of its three entries and the indices of the 2x2 minors they multiply.
type Cofactor = (usize, bool, usize, [usize; 3], [usize; 3]);

/// GLSL `inverse` of a 4x4 row-major matrix (Mesa's expansion), with the determinant.
fn inverse44<O: Ops>(o: &mut O, m: &[O::F]) -> ([O::F; 16], O::F) {
    let e = |r, c| at(m, 4, r, c);
    let pairs = [
        (2, 2, 3, 3, 3, 2, 2, 3),
        (2, 1, 3, 3, 3, 1, 2, 3),
        (2, 1, 3, 2, 3, 1, 2, 2),
        (2, 0, 3, 3, 3, 0, 2, 3),
        (2, 0, 3, 2, 3, 0, 2, 2),
        (2, 0, 3, 1, 3, 0, 2, 1),
        (1, 2, 3, 3, 3, 2, 1, 3),
        (1, 1, 3, 3, 3, 1, 1, 3),
        (1, 1, 3, 2, 3, 1, 1, 2),
        (1, 0, 3, 3, 3, 0, 1, 3),
        (1, 0, 3, 2, 3, 0, 1, 2),
        (1, 1, 3, 3, 3, 1, 1, 3),
        (1, 0, 3, 1, 3, 0, 1, 1),
        (1, 2, 2, 3, 2, 2, 1, 3),
        (1, 1, 2, 3, 2, 1, 1, 3),
        (1, 1, 2, 2, 2, 1, 1, 2),
        (1, 0, 2, 3, 2, 0, 1, 3),
        (1, 0, 2, 2, 2, 0, 1, 2),
        (1, 0, 2, 1, 2, 0, 1, 1),
    ];
    let sf: [O::F; 19] = core::array::from_fn(|k| {
        let (a, b, c, d, f, g, h, i) = pairs[k];
        d2(o, e(a, b), e(c, d), e(f, g), e(h, i))
    });
    // adj[c][r]: GLSL column c, row r; stored at row c, column r. Each entry is
    // `s * t3(row r entries, sf...)` with `s` its sign.
    #[rustfmt::skip]
    let plan: [Cofactor; 16] = [
        (0, false, 1, [1, 2, 3], [0, 1, 2]),
        (4, true, 1, [0, 2, 3], [0, 3, 4]),
        (8, false, 1, [0, 1, 3], [1, 3, 5]),
        (12, true, 1, [0, 1, 2], [2, 4, 5]),
        (1, true, 0, [1, 2, 3], [0, 1, 2]),
        (5, false, 0, [0, 2, 3], [0, 3, 4]),
        (9, true, 0, [0, 1, 3], [1, 3, 5]),
        (13, false, 0, [0, 1, 2], [2, 4, 5]),
        (2, false, 0, [1, 2, 3], [6, 7, 8]),
        (6, true, 0, [0, 2, 3], [6, 9, 10]),
        (10, false, 0, [0, 1, 3], [11, 9, 12]),
        (14, true, 0, [0, 1, 2], [8, 10, 12]),
        (3, true, 0, [1, 2, 3], [13, 14, 15]),
        (7, false, 0, [0, 2, 3], [13, 16, 17]),
        (11, true, 0, [0, 1, 3], [14, 16, 18]),
        (15, false, 0, [0, 1, 2], [15, 17, 18]),
    ];
    let mut adj = [sf[0]; 16];
    for (at_k, negate, row, c, s) in plan {
        let v = t3(
            o,
            e(row, c[0]),
            sf[s[0]],
            e(row, c[1]),
            sf[s[1]],
            e(row, c[2]),
            sf[s[2]],
        );
        adj[at_k] = if negate { o.neg(v) } else { v };
    }
    // Mesa sums the determinant as m00*a0 + (m01*a4 + (m02*a8 + m03*a12)).
    let p3 = o.mul(e(0, 3), adj[12]);
    let p2 = o.mul(e(0, 2), adj[8]);
    let s = o.add(p2, p3);
    let p1 = o.mul(e(0, 1), adj[4]);
    let s = o.add(p1, s);
    let p0 = o.mul(e(0, 0), adj[0]);
    let det = o.add(p0, s);
    (adj.map(|x| o.div(x, det)), det)
}

/// The inverse of an `n` x `n` row-major matrix as the reference GLSL `inverse()` computes
/// it (adjugate divided by the determinant), after scaling each row by a power of two that
/// brings its largest finite magnitude into [1, 2) ([`Ops::pow2_scale`]); a singular matrix
/// (the scaled determinant is 0) gives the identity (OSL/Imath `inverse()`).
///
/// The scaling is exact unless it makes an entry subnormal (one 2^126 or more below its
/// row's largest), and every term of the expansion is a product of entries of distinct
/// rows, so wherever neither the plain expansion nor the scaling overflows or underflows
/// the result is bit for bit the reference's. Where it would, the scaled one does not: for
/// `diag(1e20, 1e20, 1e-20)` the cofactor `1e40` overflowed f32, and for `diag(1e25, 1e25,
/// 1e-25, 1e-25)` the determinant underflowed to 0 (an identity "inverse").
pub fn inverse<O: Ops>(o: &mut O, n: usize, m: &[O::F]) -> Option<Lanes<O>> {
    if m.len() < n * n || !(n == 3 || n == 4) {
        return None;
    }
    let zero = o.c(0.0);
    let mut d = [zero; 4];
    let mut ms = [zero; 16];
    for r in 0..n {
        let mut big = zero;
        for c in 0..n {
            let x = m[r * n + c];
            let ax = o.abs(x);
            let f = o.finite(x);
            let gt = o.gt(ax, big);
            let take = o.and(f, gt);
            big = o.select(take, ax, big);
        }
        d[r] = o.pow2_scale(big);
        for c in 0..n {
            ms[r * n + c] = o.mul(m[r * n + c], d[r]);
        }
    }
    let (r, det): (Lanes<O>, O::F) = if n == 3 {
        let (r, det) = inverse33(o, &ms[..9]);
        (Lanes::<O>::from_slice(&r), det)
    } else {
        let (r, det) = inverse44(o, &ms[..16]);
        (Lanes::<O>::from_slice(&r), det)
    };
    let singular = o.eq(det, zero);
    let one = o.c(1.0);
    // M = D^-1 M', so M^-1 = M'^-1 D: column j times d[j].
    let mut out = Lanes::<O>::new();
    for k in 0..n * n {
        let v = o.mul(r[k], d[k % n]);
        let id = if k / n == k % n { one } else { zero };
        out.push(o.select(singular, id, v));
    }
    Some(out)
}

/// GLSL `radians` of an angle in degrees less its whole turns, `a - 360 trunc(a / 360)`:
/// exactly `a` below one turn (the reference's result), and for larger angles the same
/// angle, reduced exactly before `radians` rounds it (docs/semantics.md: rotating by 1e7
/// degrees in f32 would otherwise be off by 3e-3).
fn reduced_radians<O: Ops>(o: &mut O, a: O::F) -> O::F {
    let turn = o.c(360.0);
    let q = o.div(a, turn);
    let t = o.trunc(q);
    let w = o.mul(t, turn);
    let r = o.sub(a, w);
    let k = o.c(core::f64::consts::PI / 180.0);
    o.mul(r, k)
}

/// mx_rotate_vector2: `(c*x + s*y, -s*x + c*y)`, angle in degrees (whole turns removed
/// first, [`reduced_radians`]). A reduced angle of exactly 0 gives `v` itself: the formula
/// would give `v` too (up to the sign of a zero lane) but for an infinite lane, whose
/// product with `sin 0 = 0` is NaN in the other lane.
fn rotate2d<O: Ops>(o: &mut O, v: [O::F; 2], amount: O::F) -> [O::F; 2] {
    let r = reduced_radians(o, amount);
    let (sa, ca) = (o.func(Func::Sin, r), o.func(Func::Cos, r));
    let c0 = o.mul(ca, v[0]);
    let s1 = o.mul(sa, v[1]);
    let r0 = o.add(c0, s1);
    let nsa = o.neg(sa);
    let s0 = o.mul(nsa, v[0]);
    let c1 = o.mul(ca, v[1]);
    let r1 = o.add(s0, c1);
    let zero = o.c(0.0);
    let z = o.eq(r, zero);
    select_n(o, z, v, [r0, r1])
}

/// mx_rotate_vector3: Rodrigues with `axis = normalize(axis)` (a zero axis gives 0),
/// `v*c + cross(v, axis)*s + axis*dot(axis, v)*(1-c)`, angle in degrees (whole turns
/// removed first, [`reduced_radians`]). A reduced angle of exactly 0 gives `v`, as in
/// [`rotate2d`].
fn rotate3d<O: Ops>(o: &mut O, v: [O::F; 3], amount: O::F, axis: [O::F; 3]) -> [O::F; 3] {
    let axis = normalize3(o, axis);
    let r = reduced_radians(o, amount);
    let (s, c) = (o.func(Func::Sin, r), o.func(Func::Cos, r));
    let one = o.c(1.0);
    let oc = o.sub(one, c);
    let x = cross(o, v, axis);
    let d = dot(o, &axis, &v);
    let rot = core::array::from_fn(|i| {
        let p = o.mul(v[i], c);
        let q = o.mul(x[i], s);
        let t = o.add(p, q);
        let ad = o.mul(axis[i], d);
        let u = o.mul(ad, oc);
        o.add(t, u)
    });
    let zero = o.c(0.0);
    let z = o.eq(r, zero);
    select_n(o, z, v, rot)
}

/// NG_reflect_vector3: `in - normal * (dot(normal, in) * 2)`.
fn reflect<O: Ops>(o: &mut O, i: [O::F; 3], n: [O::F; 3]) -> [O::F; 3] {
    let d = dot(o, &n, &i);
    let two = o.c(2.0);
    let d2 = o.mul(d, two);
    core::array::from_fn(|k| {
        let p = o.mul(n[k], d2);
        o.sub(i[k], p)
    })
}

/// NG_refract_vector3: `k = 1 - ior^2 * (1 - dot(in, n)^2)`; `0 > k` gives 0, else
/// `in*ior - n*(ior*dot + sqrt(k))`.
fn refract<O: Ops>(o: &mut O, i: [O::F; 3], n: [O::F; 3], ior: O::F) -> [O::F; 3] {
    let d = dot(o, &i, &n);
    let (zero, one) = (o.c(0.0), o.c(1.0));
    let ii = o.mul(ior, ior);
    let dd = o.mul(d, d);
    let q = o.sub(one, dd);
    let p = o.mul(ii, q);
    let k = o.sub(one, p);
    let tir = o.gt(zero, k);
    let id = o.mul(ior, d);
    let sk = safe_sqrt(o, k);
    let f = o.add(id, sk);
    let r = core::array::from_fn(|c| {
        let a = o.mul(i[c], ior);
        let b = o.mul(n[c], f);
        o.sub(a, b)
    });
    select_n(o, tir, [zero; 3], r)
}

/// NG_place2d_vector2. operationorder 0 (or less): `rotate((t - pivot) / scale) - offset +
/// pivot`; 1: `rotate(t - pivot - offset) / scale + pivot`; other values select the
/// reference switch's unconnected inputs, (0, 0). An order known now lowers one formula.
fn place2d<O: Ops>(o: &mut O, a: &Args<'_, O>) -> Option<[O::F; 2]> {
    let v2 = |i: usize| a.v::<2>(i);
    let (t, pivot, scale, offset) = (v2(0)?, v2(1)?, v2(2)?, v2(4)?);
    let rot = a.x(3, 0)?;
    let which = a.int(5)?;
    let sub = |o: &mut O, x: [O::F; 2], y: [O::F; 2]| [o.sub(x[0], y[0]), o.sub(x[1], y[1])];
    let add = |o: &mut O, x: [O::F; 2], y: [O::F; 2]| [o.add(x[0], y[0]), o.add(x[1], y[1])];
    let div =
        |o: &mut O, x: [O::F; 2], y: [O::F; 2]| [safe_div(o, x[0], y[0]), safe_div(o, x[1], y[1])];
    let p = sub(o, t, pivot);
    let first = |o: &mut O| {
        let q = div(o, p, scale);
        let q = rotate2d(o, q, rot);
        let q = sub(o, q, offset);
        add(o, q, pivot)
    };
    let second = |o: &mut O| {
        let q = sub(o, p, offset);
        let q = rotate2d(o, q, rot);
        let q = div(o, q, scale);
        add(o, q, pivot)
    };
    Some(match o.known_int(which) {
        Some(w) if w <= 0 => first(o),
        Some(1) => second(o),
        Some(_) => [o.c(0.0), o.c(0.0)],
        None => {
            let (f, g) = (first(o), second(o));
            let zero = o.c(0.0);
            let (c0, c1) = (o.ic(0), o.ic(1));
            let gt0 = o.ilt(c0, which);
            let le0 = o.not(gt0);
            let is1 = o.ieq(which, c1);
            let r = select_n(o, is1, g, [zero; 2]);
            select_n(o, le0, f, r)
        }
    })
}

/// mx_normalmap_vector2: `v = dot(v, v) == 0 ? (0, 0, 1) : v*2 - 1`, then
/// `normalize(T*v.x*s.x + B*v.y*s.y + N*v.z)`. For `ND_normalmap_float` the reference
/// passes `vec2(scale)`, and its compiler (Mesa NIR) factors the shared scale out of the
/// sum: `normalize((T*v.x + B*v.y)*s + N*v.z)`, which is what it computes (checked bit for
/// bit), so that is the float variant's formula.
fn normalmap<O: Ops>(o: &mut O, a: &Args<'_, O>) -> Option<[O::F; 3]> {
    let v = v3(o, a.lanes(0)?);
    let s = a.lanes(1)?;
    let (n, t, b) = (v3(o, a.lanes(2)?), v3(o, a.lanes(3)?), v3(o, a.lanes(4)?));
    let (zero, one, two) = (o.c(0.0), o.c(1.0), o.c(2.0));
    let dd = dot(o, &v, &v);
    let flat = o.eq(dd, zero);
    let m = v.map(|x| {
        let y = o.mul(x, two);
        o.sub(y, one)
    });
    let v = select_n(o, flat, [zero, zero, one], m);
    let r: [O::F; 3] = if s.len() == 1 {
        let s = s[0];
        core::array::from_fn(|i| {
            let p = o.mul(t[i], v[0]);
            let q = o.mul(b[i], v[1]);
            let u = o.add(p, q);
            let us = o.mul(u, s);
            let w = o.mul(n[i], v[2]);
            o.add(us, w)
        })
    } else {
        let (sx, sy) = (s[0], *s.get(1)?);
        core::array::from_fn(|i| {
            let p = o.mul(t[i], v[0]);
            let p = o.mul(p, sx);
            let q = o.mul(b[i], v[1]);
            let q = o.mul(q, sy);
            let u = o.add(p, q);
            let w = o.mul(n[i], v[2]);
            o.add(u, w)
        })
    };
    Some(normalize3(o, r))
}
