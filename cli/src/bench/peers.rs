//! Hand-written Rust peers of benchmark graphs (benches/graphs): the same math as the graph,
//! written directly as a Rust programmer would, calling the same runtime functions the JIT
//! calls: the practical ceiling for scalar code.
//!
//! Each peer repeats the JIT's precise lowering (`OptLevel::Speed`) operation for operation,
//! so its lanes are the JIT's bit for bit (cli/tests/cli/peers.rs): IEEE f32 arithmetic in the
//! graph's order (no FMA, no reassociation, no division turned into a multiplication),
//! `min`/`max`/`clamp` as [`glsl_min`]/[`glsl_max`]/[`glsl_clamp`], `mix(fg, bg, m)` as
//! `bg + m * (fg - bg)`, `dotproduct` as `(a.z * b.z + a.y * b.y) + a.x * b.x`, the guards
//! of `power`, `sqrt`, `ln`, `atan2`, `asin` and `acos` of docs/semantics.md, the host's
//! `sinf`/`cosf`/`tanf`/`expf`/`powf`/... through the `f32` methods (what the runtime's
//! `mxr_*_f32` entries and the interpreter call), and the noise nodes through the safe
//! generic functions behind the runtime's `extern "C"` node entries, with the same
//! [`Fast`] leaves. Nothing allocates.

use mxjit_runtime::fast::Fast;
use mxjit_runtime::nodes::{
    fractal3d_vector3_with, noise3d_vector3_with, worleynoise3d_float_with,
};
use mxjit_runtime::real::{glsl_clamp, glsl_max, glsl_min};

use mxjit::ShadingContext;

/// A hand-written Rust evaluation of one benchmark graph.
#[derive(Clone, Copy, Debug)]
pub struct Peer {
    /// The graph's file stem under benches/graphs (e.g. "noise").
    pub graph: &'static str,
    /// Evaluates the graph's renderable outputs at `ctx`, writing them in the compiled
    /// layout: the same lanes, in the same order, as `CompiledMaterial::eval_into` of the
    /// graph built with `Request::All`. Writes nothing when the buffer is shorter than the
    /// graph's lane count (never panics); lanes past it are left alone.
    pub eval: fn(&ShadingContext, &mut [f32]),
}

/// The peers.
pub const PEERS: &[Peer] = &[
    Peer {
        graph: "arithmetic",
        eval: arithmetic,
    },
    Peer {
        graph: "noise",
        eval: noise,
    },
    Peer {
        graph: "trig",
        eval: trig,
    },
];

/// The peer of a graph, by file stem.
pub fn peer(graph: &str) -> Option<&'static Peer> {
    PEERS.iter().find(|p| p.graph == graph)
}

// --- shared formulas ------------------------------------------------------------------------

/// `mix(fg, bg, m)` as the JIT lowers it (llvmpipe's GLSL `mix`): `bg + m * (fg - bg)`.
#[inline(always)]
fn mix(fg: f32, bg: f32, m: f32) -> f32 {
    bg + m * (fg - bg)
}

/// `power` with OIIO `safe_pow` guards: `y == 0` gives 1, then `x == 0` or a negative `x` with a
/// non-integer `y` gives 0, else IEEE `powf`.
#[inline(always)]
fn power(x: f32, y: f32) -> f32 {
    if y == 0.0 {
        1.0
    } else if x == 0.0 || (x < 0.0 && y.floor() != y) {
        0.0
    } else {
        x.powf(y)
    }
}

/// `sqrt`, 0 for negative inputs.
#[inline(always)]
fn sqrt(x: f32) -> f32 {
    if x < 0.0 {
        0.0
    } else {
        x.sqrt()
    }
}

/// Natural log; `x <= 0` gives `ln(FLT_MIN)`.
#[inline(always)]
fn ln(x: f32) -> f32 {
    if x <= 0.0 {
        f32::MIN_POSITIVE.ln()
    } else {
        x.ln()
    }
}

/// `atan2(y, x)`; `atan2(0, 0)` is 0.
#[inline(always)]
fn atan2(y: f32, x: f32) -> f32 {
    if y == 0.0 && x == 0.0 {
        0.0
    } else {
        y.atan2(x)
    }
}

/// `asin` of the input clamped to [-1, 1].
#[inline(always)]
fn asin(x: f32) -> f32 {
    glsl_clamp(x, -1.0, 1.0).asin()
}

/// `acos` of the input clamped to [-1, 1].
#[inline(always)]
fn acos(x: f32) -> f32 {
    glsl_clamp(x, -1.0, 1.0).acos()
}

/// `clamp(x, 0, 1)` (the float `clamp` node's defaults).
#[inline(always)]
fn saturate(x: f32) -> f32 {
    glsl_clamp(x, 0.0, 1.0)
}

/// `dotproduct` of two vector3s in the JIT's order: `(a.z * b.z + a.y * b.y) + a.x * b.x`.
#[inline(always)]
fn dot3(a: [f32; 3], b: [f32; 3]) -> f32 {
    (a[2] * b[2] + a[1] * b[1]) + a[0] * b[0]
}

// --- arithmetic.mtlx --------------------------------------------------------------------------

/// The constants of one of arithmetic.mtlx's eight color-grading chains `c{k}_*`.
struct Chain {
    /// `c{k}_1`: the color added to `base * u`.
    add: [f32; 3],
    /// `c{k}_5`: the floor of `max`.
    floor: f32,
    /// `c{k}_7`: the `invert` amount.
    amount: f32,
    /// `c{k}_8`: the divisor.
    div: f32,
    /// `c{k}_12`: the gain.
    gain: f32,
}

/// The chains, in the graph's summation order.
const CHAINS: [Chain; 8] = [
    Chain {
        add: [0.100, 0.130, 0.070],
        floor: 0.000,
        amount: 1.000,
        div: 1.500,
        gain: 0.800,
    },
    Chain {
        add: [0.170, 0.221, 0.119],
        floor: 0.010,
        amount: 1.050,
        div: 1.600,
        gain: 0.820,
    },
    Chain {
        add: [0.240, 0.312, 0.168],
        floor: 0.020,
        amount: 1.100,
        div: 1.700,
        gain: 0.840,
    },
    Chain {
        add: [0.310, 0.403, 0.217],
        floor: 0.030,
        amount: 1.150,
        div: 1.800,
        gain: 0.860,
    },
    Chain {
        add: [0.380, 0.494, 0.266],
        floor: 0.040,
        amount: 1.200,
        div: 1.900,
        gain: 0.880,
    },
    Chain {
        add: [0.450, 0.585, 0.315],
        floor: 0.050,
        amount: 1.250,
        div: 2.000,
        gain: 0.900,
    },
    Chain {
        add: [0.520, 0.676, 0.364],
        floor: 0.060,
        amount: 1.300,
        div: 2.100,
        gain: 0.920,
    },
    Chain {
        add: [0.590, 0.767, 0.413],
        floor: 0.070,
        amount: 1.350,
        div: 2.200,
        gain: 0.940,
    },
];

/// `c{k}_3`'s bounds (the same in every chain).
const CHAIN_LOW: [f32; 3] = [0.02, 0.01, 0.03];
/// See [`CHAIN_LOW`].
const CHAIN_HIGH: [f32; 3] = [0.97, 0.98, 0.96];

/// One lane of chain `c` (every node of a chain is lane-wise): `b` is the lane of `base`
/// (the position), `bu` the lane of `base * u` (`c{k}_0`, the same node in every chain).
#[inline(always)]
fn chain_lane(c: &Chain, i: usize, b: f32, bu: f32, u: f32, v: f32) -> f32 {
    let x = bu + c.add[i]; // c_1 add
    let x = mix(x, b, v); // c_2 mix(fg = c_1, bg = base, v)
    let x = glsl_clamp(x, CHAIN_LOW[i], CHAIN_HIGH[i]); // c_3
    let x = x - v; // c_4
    let x = glsl_max(x, c.floor); // c_5
    let x = x * x; // c_6
    let x = c.amount - x; // c_7 invert
    let x = x / c.div; // c_8 (a constant non-zero divisor: no guard)
    let x = glsl_min(x, b); // c_9
    let x = mix(x, x, u); // c_10 (not an identity for -0, inf or NaN)
    let x = x + u; // c_11
    let x = x * c.gain; // c_12
    let x = saturate(x); // c_13
    let x = b - x; // c_14
    x * v // c_15
}

/// arithmetic.mtlx: `out` (color3), lanes 0..3.
fn arithmetic(ctx: &ShadingContext, out: &mut [f32]) {
    let [o0, o1, o2, ..] = out else {
        return;
    };
    let base = ctx.position_object;
    let [u, v, _] = ctx.texcoord[0];
    let lane = |i: usize| {
        let (b, bu) = (base[i], base[i] * u);
        // sum0 = c0 + c1, sum1 = sum0 + c2, ...: a left fold from chain 0.
        let mut s = chain_lane(&CHAINS[0], i, b, bu, u, v);
        for c in &CHAINS[1..] {
            s += chain_lane(c, i, b, bu, u, v);
        }
        s
    };
    *o0 = lane(0);
    *o1 = lane(1);
    *o2 = lane(2);
}

// --- noise.mtlx -------------------------------------------------------------------------------

/// noise.mtlx: `out` (color3), lanes 0..3: `fractal3d(4 p) + noise3d(q) * worleynoise3d(q)` with
/// `q = 4 p + (0.31, 1.7, -2.3)`.
fn noise(ctx: &ShadingContext, out: &mut [f32]) {
    let [o0, o1, o2, ..] = out else {
        return;
    };
    let p = ctx.position_object;
    let scaled = [p[0] * 4.0, p[1] * 4.0, p[2] * 4.0];
    let offset = [scaled[0] + 0.31, scaled[1] + 1.7, scaled[2] + -2.3];
    let cells = worleynoise3d_float_with::<f32, Fast>(offset, 0.9, 0);
    let grain = noise3d_vector3_with::<f32, Fast>([0.5, 0.5, 0.5], 0.5, offset);
    let fractal = fractal3d_vector3_with::<f32, Fast>([1.0, 0.8, 0.6], 6, 2.1, 0.55, scaled);
    *o0 = fractal[0] + grain[0] * cells;
    *o1 = fractal[1] + grain[1] * cells;
    *o2 = fractal[2] + grain[2] * cells;
}

// --- trig.mtlx --------------------------------------------------------------------------------

/// One of trig.mtlx's plane waves `w{k}_*`.
struct Wave {
    /// `w{k}_dot`'s direction.
    dir: [f32; 3],
    /// `w{k}_freq`.
    freq: f32,
    /// `w{k}_shear`: the factor of `u`.
    shear: f32,
    /// `w{k}_pow`'s exponent.
    exponent: f32,
}

/// The waves, by index (w7's exponent 3.14 is the graph's value, not π).
#[allow(clippy::approx_constant)]
const WAVES: [Wave; 8] = [
    Wave {
        dir: [-0.352, -0.698, 0.302],
        freq: 3.58,
        shear: 0.29,
        exponent: 1.66,
    },
    Wave {
        dir: [-0.884, 0.015, -0.925],
        freq: 6.47,
        shear: -3.44,
        exponent: 0.86,
    },
    Wave {
        dir: [-0.151, 0.654, -0.752],
        freq: 4.79,
        shear: 1.02,
        exponent: 3.35,
    },
    Wave {
        dir: [0.154, -0.207, 0.953],
        freq: 3.37,
        shear: 2.87,
        exponent: 1.44,
    },
    Wave {
        dir: [-0.711, -0.764, -0.383],
        freq: 9.53,
        shear: -2.55,
        exponent: 2.29,
    },
    Wave {
        dir: [0.278, -0.255, 0.095],
        freq: 3.5,
        shear: -3.52,
        exponent: 1.2,
    },
    Wave {
        dir: [0.361, -0.145, -0.372],
        freq: 7.68,
        shear: -0.37,
        exponent: 1.47,
    },
    Wave {
        dir: [0.589, 0.398, -0.512],
        freq: 7.6,
        shear: 0.2,
        exponent: 3.14,
    },
];

/// Wave `w`: its `sin`, its `cos` and its `power` (the term the accumulators sum).
#[inline(always)]
fn wave(w: &Wave, p: [f32; 3], u: f32, v: f32) -> (f32, f32, f32) {
    let phase = dot3(p, w.dir) * w.freq + u * w.shear;
    let s = phase.sin();
    let c = (phase * 0.73 + v).cos();
    let biased = (s * c) * 0.5 + 0.5;
    (s, c, power(biased, w.exponent))
}

/// trig.mtlx: `base_color` (color3) in lanes 0..3, then `roughness` (float) in lane 3.
fn trig(ctx: &ShadingContext, out: &mut [f32]) {
    let [o0, o1, o2, o3, ..] = out else {
        return;
    };
    let p = ctx.position_object;
    let [u, v, _] = ctx.texcoord[0];
    let (w0_sin, _, w0) = wave(&WAVES[0], p, u, v);
    let (_, w1_cos, w1) = wave(&WAVES[1], p, u, v);
    let (_, _, w2) = wave(&WAVES[2], p, u, v);
    let (_, _, w3) = wave(&WAVES[3], p, u, v);
    let (_, _, w4) = wave(&WAVES[4], p, u, v);
    let (_, _, w5) = wave(&WAVES[5], p, u, v);
    let (_, _, w6) = wave(&WAVES[6], p, u, v);
    let (_, _, w7) = wave(&WAVES[7], p, u, v);
    let acc0 = (w0 + w3) + w6;
    let acc1 = (w1 + w4) + w7;
    let acc2 = w2 + w5;

    // The polar part, around (0.5, 0.5) in texture space.
    let (du, dv) = (u - 0.5, v - 0.5);
    let angle = atan2(dv, du);
    let r = sqrt(du * du + dv * dv);
    let spiral = (angle * 5.0 + r * 20.0).sin();
    let falloff = (r * -3.0).exp();
    let log_acc = ln(acc0 + 1.0);
    let asin_s = asin(w0_sin * 0.9);
    let acos_c = acos(w1_cos * 0.9);
    let tan_r = (r * 1.1).tan();
    let exp_spiral = spiral.exp();
    let pow_fall = power(falloff, acc1 + 0.5);

    *o0 = saturate(acc0 * 0.3 + log_acc * 0.2);
    *o1 = saturate((acc1 * 0.25 + asin_s * 0.15) + pow_fall * 0.3);
    *o2 = saturate((acc2 * 0.3 + acos_c * 0.1) + exp_spiral * 0.08);
    *o3 = saturate(mix(falloff, tan_r * 0.4, (spiral + 1.0) * 0.5));
}
