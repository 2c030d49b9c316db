//! Huge, infinite and NaN coordinates give finite results (and never panic)
//! for every noise function, in both precisions; fractal noise with 1000
//! octaves runs.

use mxjit_runtime::flake::{flake2d, flake3d};
use mxjit_runtime::nodes::*;
use mxjit_runtime::noise::*;
use mxjit_runtime::Real;

fn bad<T: Real>() -> Vec<T> {
    [
        1e7,
        -1e7,
        1e7 + 0.5,
        1e30,
        -1e30,
        3e9,
        -3e9,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NAN,
        f64::MAX,
        0.5,
    ]
    .into_iter()
    .map(T::lit)
    .collect()
}

#[track_caller]
fn finite<T: Real>(what: &str, p: &[T], v: &[T]) {
    assert!(v.iter().all(|x| x.is_finite()), "{what}{p:?} = {v:?}");
}

fn check_all<T: Real>() {
    let vals = bad::<T>();
    let one = T::ONE;
    let half = T::HALF;
    let n = [T::ZERO, T::ZERO, one];
    let t = [one, T::ZERO, T::ZERO];
    let b = [T::ZERO, one, T::ZERO];
    for &x in &vals {
        finite("cell_float1", &[x], &[cell_float1(x)]);
        finite("cell_vec3_1", &[x], &cell_vec3_1(x));
        for &y in &vals {
            let p = [x, y];
            finite("perlin2", &p, &[perlin2(p)]);
            finite("perlin2_vec3", &p, &perlin2_vec3(p));
            finite("cell_float2", &p, &[cell_float2(p)]);
            finite("cell_vec3_2", &p, &cell_vec3_2(p));
            finite("fbm2", &p, &[fbm2(p, 3, T::TWO, half)]);
            finite("fbm2_vec4", &p, &fbm2_vec4(p, 3, T::TWO, half));
            finite("noise2d_vector4", &p, &noise2d_vector4([one; 4], half, p));
            finite(
                "fractal2d_vector4",
                &p,
                &fractal2d_vector4([one; 4], 3, T::TWO, half, p),
            );
            for style in [0, 1] {
                finite("worley2", &p, &worleynoise2d_vector3(p, one, style));
                finite("worley2 f", &p, &[worleynoise2d_float(p, half, style)]);
                finite(
                    "worley2 v2",
                    &p,
                    &worleynoise2d_vector2(p, T::lit(0.8), style),
                );
            }
            for m in 0..4 {
                finite("worley2 metric", &p, &worley2::<T, 3>(p, one, 0, m));
            }
            let f = flake2d(T::lit(0.01), T::lit(0.1), half, p, n, t, b);
            finite("flake2d", &p, &[f.rand, f.presence]);
            finite("flake2d n", &p, &f.flakenormal);
            for ty in -1..=4 {
                let u = UnifiedNoiseParams::<T, 2> {
                    noise_type: ty,
                    ..Default::default()
                };
                finite("unifiednoise2d", &p, &[unifiednoise2d(p, &u)]);
                let u = UnifiedNoiseParams::<T, 2> {
                    noise_type: ty,
                    jitter: T::lit(0.3),
                    ..Default::default()
                };
                finite("unifiednoise2d j", &p, &[unifiednoise2d(p, &u)]);
            }
            for &z in &vals {
                let q = [x, y, z];
                finite("perlin3", &q, &[perlin3(q)]);
                finite("perlin3_vec3", &q, &perlin3_vec3(q));
                finite("cell_float3", &q, &[cell_float3(q)]);
                finite("cell_vec3_3", &q, &cell_vec3_3(q));
                finite("cell_float4", &q, &[cell_float4([x, y, z, x])]);
                finite("cell_vec3_4", &q, &cell_vec3_4([x, y, z, y]));
                finite("fbm3", &q, &[fbm3(q, 3, T::TWO, half)]);
                finite("fbm3_vec4", &q, &fbm3_vec4(q, 3, T::TWO, half));
                finite("noise3d_vector4", &q, &noise3d_vector4([one; 4], half, q));
                for style in [0, 1] {
                    finite("worley3", &q, &worleynoise3d_vector3(q, one, style));
                    finite(
                        "worley3 f",
                        &q,
                        &[worleynoise3d_float(q, T::lit(0.6), style)],
                    );
                }
                let f = flake3d(T::lit(0.01), T::lit(0.1), half, q, n, t, b);
                finite("flake3d", &q, &[f.rand, f.presence]);
                finite("flake3d n", &q, &f.flakenormal);
                for ty in [0, 1, 2, 3] {
                    let u = UnifiedNoiseParams::<T, 3> {
                        noise_type: ty,
                        jitter: T::lit(0.3),
                        ..Default::default()
                    };
                    finite("unifiednoise3d", &q, &[unifiednoise3d(q, &u)]);
                }
            }
        }
    }
}

#[test]
fn non_finite_and_huge_coordinates_f32() {
    check_all::<f32>();
}

#[test]
fn non_finite_and_huge_coordinates_f64() {
    check_all::<f64>();
}

#[test]
fn saturated_lattice_is_constant() {
    // Out of the i32 range the lattice saturates and the fraction is 0:
    // every such coordinate maps to the same value.
    assert_eq!(perlin2([1e30f32, 0.25]), perlin2([f32::INFINITY, 0.25]));
    assert_eq!(cell_float2([1e30f32, 0.25]), cell_float2([3e9f32, 0.75]));
    assert_eq!(cell_float2([f32::NAN, 0.25]), cell_float2([0.0f32, 0.25]));
    assert_eq!(perlin3([f32::NAN; 3]), 0.0);
}

#[test]
fn many_octaves() {
    let p2 = [0.3f32, 0.7];
    let p3 = [0.3f32, 0.7, 1.1];
    // Default lacunarity/diminish: the amplitude underflows to 0 (early exit).
    assert!(fbm2(p2, 1000, 2.0, 0.5).is_finite());
    assert!(fbm3_vec3(p3, 1000, 2.0, 0.5).iter().all(|x| x.is_finite()));
    // No underflow: all 1000 octaves run (coordinates overflow to inf, where
    // the noise is 0).
    assert!(fbm3(p3, 1000, 2.0, 1.0).is_finite());
    assert!(fbm2_vec3(p2, 1000, 1.0, 0.999)
        .iter()
        .all(|x| x.is_finite()));
    assert!(fbm3(p3.map(f64::from), 1000, 2.0, 1.0).is_finite());
    assert!(fractal3d_vector4([1.0f32; 4], 1000, 1.5, 0.9, p3)
        .iter()
        .all(|x| x.is_finite()));
    let u = UnifiedNoiseParams::<f32, 3> {
        noise_type: 3,
        octaves: 1000,
        ..Default::default()
    };
    assert!(unifiednoise3d(p3, &u).is_finite());
}
