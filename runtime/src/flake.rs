//! Flake noise (`lib/mx_flake.glsl`, nodes `flake2d` / `flake3d`).

use crate::hash::bits_to_01;
use crate::noise::{cell_float3, cell_float4, cell_hash3_4, cell_vec3_3};
use crate::real::{glsl_clamp, Real};

/// The outputs of the `flake2d` / `flake3d` nodes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Flake<T> {
    /// Pseudo-random label of the selected flake, `int(rand * 16777215)`
    /// evaluated in `f32` (as the reference) in every precision, so it is the
    /// same in `f32` and `f64` modes (0 when there is no flake).
    pub id: i32,
    /// Random value of the flake in `[0, 1]` (0 when there is no flake).
    pub rand: T,
    /// Priority of the selected flake in `(0, 1]` (0 when there is no flake).
    pub presence: T,
    /// The flake normal (the input `normal`, unchanged, when there is no flake).
    pub flakenormal: [T; 3],
}

/// `mx_rotate_flake`: James Arvo's "Fast Random Rotation Matrices" applied to
/// `p`, with the random triple `i` (GLSL column-major `mat3 * vec3`).
pub fn rotate_flake<T: Real>(p: [T; 3], i: [T; 3]) -> [T; 3] {
    let theta = T::PI * T::TWO * i[0];
    let phi = T::PI * T::TWO * i[1];
    let z = i[2] * T::TWO;

    let r = z.sqrt();
    let vx = phi.sin() * r;
    let vy = phi.cos() * r;
    let vz = (T::TWO - z).sqrt();

    let s_theta = theta.sin();
    let c_theta = theta.cos();
    let sx = vx * c_theta - vy * s_theta;
    let sy = vx * s_theta + vy * c_theta;

    // Columns of the GLSL mat3 constructor.
    let c0 = [vx * sx - c_theta, vx * sy - s_theta, vx * vz];
    let c1 = [vy * sx + s_theta, vy * sy - c_theta, vy * vz];
    let c2 = [vz * sx, vz * sy, T::ONE - z];
    [0, 1, 2].map(|k| c0[k] * p[0] + c1[k] * p[1] + c2[k] * p[2])
}

/// `mx_flake_density_to_probability`: the rational fit mapping flake coverage
/// to the per-cell flake probability.
pub fn flake_density_to_probability<T: Real>(x: T) -> T {
    let (a, b, c, d) = (
        T::lit(-26.197_718_08),
        T::lit(26.396_638_35),
        T::lit(85.538_570_17),
        T::lit(-102.350_694_32),
    );
    let (e, f) = (T::lit(-101.426_348_62), T::lit(118.450_822_88));
    let xx = x * x;
    (a * xx + b * x) / (c * xx * x + d * xx + e * x + f)
}

#[inline(always)]
fn dot3<T: Real>(a: [T; 3], b: [T; 3]) -> T {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// `mx_flake`: 3D flake noise at `position`.
///
/// Scans the 3×3×3 cells around `floor(position / size)`; a cell holds a flake
/// when `cell_float3(cell) <= probability(clamp(coverage, 0, 1))`, and the flake
/// (a randomly rotated cube of half-size `1.5 / sqrt(3)`) with the highest
/// priority `cell_float4(cell, 3)` that contains the point wins. The normal is
/// GGX-sampled with `roughness` around `normal` in the `tangent`/`bitangent`
/// frame and normalised as `v / length(v)`.
///
/// As in the reference, when the sampled `xi1` is exactly 1.0 (bits01 can
/// return 1.0; probability about 2^-25 per flake) `tan θ` is infinite and the
/// normal is NaN. A `position / size` lane that is NaN, infinite or of magnitude
/// 2^31 or more gives no flake.
pub fn flake3d<T: Real>(
    size: T,
    roughness: T,
    coverage: T,
    position: [T; 3],
    normal: [T; 3],
    tangent: [T; 3],
    bitangent: [T; 3],
) -> Flake<T> {
    let probability = flake_density_to_probability(glsl_clamp(coverage, T::ZERO, T::ONE));
    let flake_diameter = T::lit(1.5) / T::lit(3.0).sqrt();
    let reach2 = flake_diameter * flake_diameter * T::lit(3.0);

    let pp = position.map(|x| x / size);
    let no_flake = Flake {
        id: 0,
        rand: T::ZERO,
        presence: T::ZERO,
        flakenormal: normal,
    };
    // Lattice coordinates that are NaN, infinite or beyond the i32 range (size 0 among
    // them) name no cell: no flake. Without this test f32 and f64 disagree there (a tiny
    // size overflows `position / size` to infinity in f32, whose cell offsets are NaN, and
    // not in f64, whose cells all round to the same huge value).
    let limit = T::lit(2147483648.0);
    if !pp.iter().all(|x| x.abs() < limit) {
        return no_flake;
    }
    let base = pp.map(|x| x.floor());

    let mut flake_priority = T::ZERO;
    let mut flake_cell = [T::ZERO; 3];
    for i in -1i32..2 {
        for j in -1i32..2 {
            for k in -1i32..2 {
                let off = [T::from_i32(i), T::from_i32(j), T::from_i32(k)];
                let cell = [0, 1, 2].map(|n| base[n] + off[n]);
                let d = [0, 1, 2].map(|n| pp[n] - cell[n] - T::HALF);
                if dot3(d, d) >= reach2 {
                    continue;
                }
                if cell_float3(cell) > probability {
                    continue;
                }
                let priority = cell_float4([cell[0], cell[1], cell[2], T::lit(3.0)]);
                if priority < flake_priority {
                    continue;
                }
                let rot = cell_vec3_3(cell);
                let d = rotate_flake(d, rot);
                if d[0].abs() <= flake_diameter
                    && d[1].abs() <= flake_diameter
                    && d[2].abs() <= flake_diameter
                {
                    flake_priority = priority;
                    flake_cell = cell;
                }
            }
        }
    }

    if flake_priority <= T::ZERO {
        return no_flake;
    }

    let bits = cell_hash3_4([flake_cell[0], flake_cell[1], flake_cell[2], T::TWO]);
    let [xi0, xi1, rand] = bits.map(bits_to_01::<T>);
    // The id is an integer label: it is computed with the reference's f32
    // formula in every precision, so f32 and f64 modes give the same id.
    let id = (bits_to_01::<f32>(bits[2]) * 16_777_215.0f32) as i32;

    let phi = T::PI * T::TWO * xi0;
    let tan_theta = roughness * roughness * xi1.sqrt() / (T::ONE - xi1).sqrt();
    let sin_theta = tan_theta / (T::ONE + tan_theta * tan_theta).sqrt();
    let cos_theta = (T::ONE - sin_theta * sin_theta).sqrt();

    let (cp, sp) = (phi.cos(), phi.sin());
    let n = [0, 1, 2].map(|c| {
        tangent[c] * cp * sin_theta + bitangent[c] * sp * sin_theta + normal[c] * cos_theta
    });
    let len = dot3(n, n).sqrt();
    Flake {
        id,
        rand,
        presence: flake_priority,
        flakenormal: n.map(|x| x / len),
    }
}

/// `mx_flake2d`: [`flake3d`] at `(texcoord.x, texcoord.y, 0)`.
pub fn flake2d<T: Real>(
    size: T,
    roughness: T,
    coverage: T,
    texcoord: [T; 2],
    normal: [T; 3],
    tangent: [T; 3],
    bitangent: [T; 3],
) -> Flake<T> {
    flake3d(
        size,
        roughness,
        coverage,
        [texcoord[0], texcoord[1], T::ZERO],
        normal,
        tangent,
        bitangent,
    )
}
