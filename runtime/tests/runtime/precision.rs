//! The f64 instantiations agree with the reference-exact f32 ones within 1e-5
//! (absolute) on a few hundred pseudo-random points.

use mxjit_runtime::flake::flake3d;
use mxjit_runtime::nodes::*;
use mxjit_runtime::noise::*;

/// A tiny deterministic PRNG (SplitMix64).
struct Rng(u64);

impl Rng {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    /// Uniform in [lo, hi), quantised to multiples of 2^-14. Widening to f64
    /// is exact, and so (for |x| < 2^9) are the f32 additions of the channel
    /// offsets (19, 73, 193, ...) and the lacunarity-2 scalings, so the two
    /// precisions see the same inputs at every octave and only the internal
    /// arithmetic differs. (Without this, the f32 rounding of `p + 193` alone,
    /// amplified by lacunarity^3 and the gradient slope, reaches ~1e-5.)
    fn f(&mut self, lo: f32, hi: f32) -> f32 {
        let u = (self.next_u64() >> 40) as f32 / (1u64 << 24) as f32;
        let x = lo + (hi - lo) * u;
        (x * 16384.0).round() / 16384.0
    }
}

const TOL: f64 = 1e-5;

#[track_caller]
fn close(what: &str, p: &[f32], a: &[f32], b: &[f64]) {
    for (x, y) in a.iter().zip(b) {
        assert!(
            (f64::from(*x) - y).abs() <= TOL,
            "{what} at {p:?}: f32 {a:?} vs f64 {b:?}"
        );
    }
}

fn w2(p: [f32; 2]) -> [f64; 2] {
    p.map(f64::from)
}

fn w3(p: [f32; 3]) -> [f64; 3] {
    p.map(f64::from)
}

#[test]
fn f64_agrees_with_f32() {
    let mut r = Rng(0x5eed);
    for _ in 0..300 {
        let p2 = [r.f(-50.0, 50.0), r.f(-50.0, 50.0)];
        let p3 = [r.f(-50.0, 50.0), r.f(-50.0, 50.0), r.f(-50.0, 50.0)];
        let (d2, d3) = (w2(p2), w3(p3));

        close("perlin2", &p2, &[perlin2(p2)], &[perlin2(d2)]);
        close("perlin3", &p3, &[perlin3(p3)], &[perlin3(d3)]);
        close("perlin2_vec3", &p2, &perlin2_vec3(p2), &perlin2_vec3(d2));
        close("perlin3_vec3", &p3, &perlin3_vec3(p3), &perlin3_vec3(d3));
        close("cell2", &p2, &[cell_float2(p2)], &[cell_float2(d2)]);
        close("cell3", &p3, &[cell_float3(p3)], &[cell_float3(d3)]);
        close("cell_vec3_3", &p3, &cell_vec3_3(p3), &cell_vec3_3(d3));
        close(
            "fbm2_vec4",
            &p2,
            &fbm2_vec4(p2, 4, 2.0, 0.5),
            &fbm2_vec4(d2, 4, 2.0, 0.5),
        );
        close(
            "fbm3_vec4",
            &p3,
            &fbm3_vec4(p3, 4, 2.0, 0.5),
            &fbm3_vec4(d3, 4, 2.0, 0.5),
        );
        close(
            "noise3d_vector4",
            &p3,
            &noise3d_vector4([4.0; 4], 0.5, p3),
            &noise3d_vector4([4.0; 4], 0.5, d3),
        );
        let j = r.f(0.0, 1.0);
        let jd = f64::from(j);
        for style in [0, 1] {
            close(
                "worley2",
                &p2,
                &worleynoise2d_vector3(p2, j, style),
                &worleynoise2d_vector3(d2, jd, style),
            );
            close(
                "worley3",
                &p3,
                &worleynoise3d_vector3(p3, j, style),
                &worleynoise3d_vector3(d3, jd, style),
            );
        }

        let size = r.f(0.05, 0.5);
        let (n, t, b) = ([0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
        let f = flake3d(size, 0.3, 0.8, p3, n, t, b);
        let g = flake3d(
            f64::from(size),
            0.3,
            0.8,
            d3,
            n.map(f64::from),
            t.map(f64::from),
            b.map(f64::from),
        );
        assert_eq!(f.id, g.id, "flake id at {p3:?}");
        close("flake", &p3, &[f.rand, f.presence], &[g.rand, g.presence]);
        close("flake n", &p3, &f.flakenormal, &g.flakenormal);

        for ty in 0..4 {
            let u = UnifiedNoiseParams::<f32, 2> {
                noise_type: ty,
                freq: [2.0, 3.0],
                ..Default::default()
            };
            let ud = UnifiedNoiseParams::<f64, 2> {
                noise_type: ty,
                freq: [2.0, 3.0],
                ..Default::default()
            };
            close(
                "unified2",
                &p2,
                &[unifiednoise2d(p2, &u)],
                &[unifiednoise2d(d2, &ud)],
            );
            let u = UnifiedNoiseParams::<f32, 3> {
                noise_type: ty,
                ..Default::default()
            };
            let ud = UnifiedNoiseParams::<f64, 3> {
                noise_type: ty,
                ..Default::default()
            };
            close(
                "unified3",
                &p3,
                &[unifiednoise3d(p3, &u)],
                &[unifiednoise3d(d3, &ud)],
            );
        }
    }
}
