//! The scalar math: arithmetic, trigonometry, exp/ln/pow, rounding, min/max/clamp.
//!
//! Formulas follow the reference GLSL (stdlib_genglsl_impl.mtlx inline templates) and, for
//! the nodes that are nodegraphs in the reference (safepower, trianglewave,
//! mincomponent/maxcomponent), the nodegraph's node math in its order. Degenerate inputs
//! follow docs/semantics.md.

use mxjit_runtime::real::{glsl_clamp, glsl_max, glsl_min};
use mxjit_runtime::Real;

use super::Cx;
use crate::interp::value::V;
use crate::ops::Op;
use crate::types::Type;

/// The ops this family implements.
pub(super) const OPS: &[Op] = &[
    Op::Add,
    Op::Subtract,
    Op::Multiply,
    Op::Divide,
    Op::Modulo,
    Op::Fract,
    Op::Invert,
    Op::AbsVal,
    Op::Sign,
    Op::Floor,
    Op::Ceil,
    Op::Round,
    Op::Power,
    Op::SafePower,
    Op::Sin,
    Op::Cos,
    Op::Tan,
    Op::Asin,
    Op::Acos,
    Op::Atan2,
    Op::Sqrt,
    Op::Ln,
    Op::Exp,
    Op::Clamp,
    Op::TriangleWave,
    Op::Min,
    Op::Max,
    Op::MinComponent,
    Op::MaxComponent,
    Op::Dot,
];

/// Evaluates one of [`OPS`].
pub(super) fn eval<'g, R: Real>(op: Op, cx: &Cx<'_, 'g, R>) -> V<'g, R> {
    if crate::sem::math::OPS.contains(&op) {
        return super::sem_eval(cx, |o, n, args| {
            crate::sem::math::eval(o, op, n, args).map(crate::sem::Val::F)
        });
    }
    let int2 = |f: fn(i32, i32) -> i32| match (cx.a(0), cx.a(1)) {
        (V::I(a), V::I(b)) => V::I(f(*a, *b)),
        _ => V::Null,
    };
    match op {
        Op::Add if *cx.ty == Type::Integer => int2(i32::wrapping_add),
        Op::Subtract if *cx.ty == Type::Integer => int2(i32::wrapping_sub),
        Op::Add => cx.map2(|a, b| a + b),
        Op::Subtract => cx.map2(|a, b| a - b),
        Op::Multiply => match matrix_dim(cx.ty) {
            Some(n) => matmul(n, cx.a(0).lanes(), cx.a(1).lanes()),
            None => cx.map2(|a, b| a * b),
        },
        Op::Divide => match matrix_dim(cx.ty) {
            Some(n) => matmul(n, cx.a(0).lanes(), &inverse(n, cx.a(1).lanes())),
            None => cx.map2(safe_div),
        },
        Op::Modulo => cx.map2(modulo),
        Op::Fract => cx.map1(|x| x - x.floor()),
        Op::Invert => {
            // `amount - in`; `amount` (argument 1) may be a float (FA).
            let (x, amount) = (cx.a(0), cx.a(1));
            cx.map(|i| amount.lane(i) - x.lane(i))
        }
        Op::AbsVal => cx.map1(R::abs),
        Op::Sign => cx.map1(sign),
        Op::Floor => rounding(cx, R::floor),
        Op::Ceil => rounding(cx, R::ceil),
        Op::Round => rounding(cx, glsl_round),
        Op::Power => cx.map2(safe_pow),
        // NG_safepower: sign(in1) * power(absval(in1), in2).
        Op::Sin => cx.map1(R::sin),
        Op::Cos => cx.map1(R::cos),
        Op::Tan => cx.map1(R::tan),
        Op::Asin => cx.map1(|x| glsl_clamp(x, -R::ONE, R::ONE).asin()),
        Op::Acos => cx.map1(|x| glsl_clamp(x, -R::ONE, R::ONE).acos()),
        Op::Atan2 => cx.map2(|y, x| {
            if y == R::ZERO && x == R::ZERO {
                R::ZERO
            } else {
                y.atan2(x)
            }
        }),
        Op::Sqrt => cx.map1(safe_sqrt),
        Op::Ln => cx.map1(safe_ln),
        Op::Exp => cx.map1(R::exp),
        Op::Clamp => cx.map3(glsl_clamp),
        Op::Min => cx.map2(glsl_min),
        Op::Max => cx.map2(glsl_max),
        Op::Dot => *cx.a(0),
        _ => V::Null,
    }
}

/// The side of a square matrix type.
pub(super) fn matrix_dim(ty: &Type) -> Option<usize> {
    match ty {
        Type::Matrix33 => Some(3),
        Type::Matrix44 => Some(4),
        _ => None,
    }
}

/// `a / b`, 0 where `b` is 0 (OSL `safe_div`).
pub(super) fn safe_div<R: Real>(a: R, b: R) -> R {
    if b == R::ZERO {
        R::ZERO
    } else {
        a / b
    }
}

/// GLSL `mod(a, b) = a - b * floor(a / b)` with the division of [`safe_div`]: `mod(a, 0) = a`
/// (OSL's `mod`).
pub(super) fn modulo<R: Real>(a: R, b: R) -> R {
    a - b * safe_div(a, b).floor()
}

/// GLSL `sign`: -1, 0 or 1; NaN (and -0) give +0, as the reference computes it.
pub(super) fn sign<R: Real>(x: R) -> R {
    if x > R::ZERO {
        R::ONE
    } else if x < R::ZERO {
        -R::ONE
    } else {
        R::ZERO
    }
}

/// GLSL `round` as llvmpipe computes it: halves round to even.
fn glsl_round<R: Real>(x: R) -> R {
    x.round_even()
}

/// `pow` with OIIO's `safe_pow` guards: `y == 0` gives 1, then `x == 0` gives 0, then
/// `x < 0` with a non-integer `y` gives 0; otherwise IEEE `pow`.
pub(super) fn safe_pow<R: Real>(x: R, y: R) -> R {
    if y == R::ZERO {
        R::ONE
    } else if x == R::ZERO || (x < R::ZERO && y.floor() != y) {
        R::ZERO
    } else {
        x.powf(y)
    }
}

/// `sqrt`, 0 for negative inputs (OSL `safe_sqrt`).
pub(super) fn safe_sqrt<R: Real>(x: R) -> R {
    if x < R::ZERO {
        R::ZERO
    } else {
        x.sqrt()
    }
}

/// Natural log; `x <= 0` gives `ln(FLT_MIN)` (OSL `safe_log`) in both precisions.
fn safe_ln<R: Real>(x: R) -> R {
    if x <= R::ZERO {
        R::lit(f32::MIN_POSITIVE as f64).ln()
    } else {
        x.ln()
    }
}

/// floor/ceil/round: lane-wise, or to an integer (`ND_floor_integer`: `int(floor(x))`,
/// NaN gives 0, out of range saturates).
fn rounding<'g, R: Real>(cx: &Cx<'_, 'g, R>, f: fn(R) -> R) -> V<'g, R> {
    if *cx.ty == Type::Integer {
        V::I(f(cx.a(0).x()).to_i32_sat())
    } else {
        cx.map1(f)
    }
}

/// The MaterialX matrix product `a * b` of two `n` x `n` row-major matrices (the reference's
/// `mx_matrix_mul(in2, in1)` on the transposed GLSL matrices): `r[i][j] = sum_k a[i][k] *
/// b[k][j]`, summed in k order.
pub(super) fn matmul<'g, R: Real>(n: usize, a: &[R], b: &[R]) -> V<'g, R> {
    if a.len() < n * n || b.len() < n * n {
        return V::Null;
    }
    V::from_fn(n * n, |idx| {
        let (i, j) = (idx / n, idx % n);
        let mut s = a[i * n] * b[j];
        for k in 1..n {
            s = s + a[i * n + k] * b[k * n + j];
        }
        s
    })
}

/// The inverse of an `n` x `n` row-major matrix as the reference GLSL `inverse()` computes
/// it (adjugate divided by the determinant), after scaling each row by a power of two that
/// brings its largest finite magnitude into [1, 2); a singular matrix (the scaled
/// determinant is 0) gives the identity (OSL/Imath `inverse()`).
///
/// The scaling is exact unless it makes an entry subnormal (one 2^126 or more below its
/// row's largest), and every term of the expansion is a product of entries of distinct
/// rows, so wherever neither the plain expansion nor the scaling overflows or underflows
/// the result is bit for bit the reference's. Where it would, the scaled one does not: for
/// `diag(1e20, 1e20, 1e-20)` the cofactor `1e40` overflowed f32, and for `diag(1e25, 1e25,
/// 1e-25, 1e-25)` the determinant underflowed to 0 (an identity "inverse").
pub(super) fn inverse<R: Real>(n: usize, m: &[R]) -> [R; 16] {
    let mut out = [R::ZERO; 16];
    if m.len() < n * n {
        return out;
    }
    let mut d = [R::ONE; 4];
    let mut ms = [R::ZERO; 16];
    for r in 0..n {
        let big = (0..n)
            .map(|c| m[r * n + c].to_f64().abs())
            .filter(|x| x.is_finite())
            .fold(0.0, f64::max);
        if big > 0.0 {
            // 2^-e with e the exponent of `big`, kept where f32 holds 2^-e as a normal
            // number (a subnormal row is scaled up by 2^126 at most).
            let e = (big.log2().floor() as i32).clamp(-126, 126);
            d[r] = R::lit(2f64.powi(-e));
        }
        for c in 0..n {
            ms[r * n + c] = m[r * n + c] * d[r];
        }
    }
    let r = if n == 3 {
        super::linalg::inverse33(&ms[..9])
    } else {
        super::linalg::inverse44(&ms[..16])
    };
    match r {
        // M = D^-1 M', so M^-1 = M'^-1 D: column j times d[j].
        Some(r) => (0..n * n).for_each(|k| out[k] = r[k] * d[k % n]),
        None => (0..n).for_each(|i| out[i * n + i] = R::ONE),
    }
    out
}
