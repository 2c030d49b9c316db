//! The verified test vectors of `shared/notes/reference-semantics.md`
//! section b, reproduced exactly in `f32`, plus structural identities of the
//! reference algorithms.

use mxjit_runtime::hash::*;
use mxjit_runtime::nodes::*;
use mxjit_runtime::noise::*;

/// Asserts `got` is exactly the `f32` nearest to the decimal `text`.
#[track_caller]
fn assert_exact(got: f32, text: &str) {
    let want: f32 = text.parse().unwrap();
    assert_eq!(
        got.to_bits(),
        want.to_bits(),
        "got {got:.10e} ({:#010x}), want {text} = {want:.10e} ({:#010x})",
        got.to_bits(),
        want.to_bits()
    );
}

#[test]
fn hash_vectors() {
    assert_eq!(hash1(0), 0x9519_dc65);
    assert_eq!(hash2(0, 0), 0xdc3d_74f9);
    assert_eq!(hash2(1, 2), 0x1037_cb9d);
    assert_eq!(hash3(1, 2, 3), 0xb8d1_7a0a);
    assert_eq!(hash4(1, 2, 3, 4), 0x0584_dec1);
    assert_eq!(hash2(-1, -1), 0xfa8c_6941);
}

#[test]
fn hash_seeds() {
    let want = [
        0xdead_bf00u32,
        0xdead_bf04,
        0xdead_bf08,
        0xdead_bf0c,
        0xdead_bf10,
    ];
    for (n, w) in (1..=5).zip(want) {
        assert_eq!(hash_seed(n), w);
    }
}

/// Every printed decimal below has 9 significant digits except
/// `cellnoise2d(0.5, 0.5) = 0.86031276` (8); all of them, including that
/// one, identify the exact f32 result (checked bit for bit, no ulp slack).
#[test]
fn cellnoise_vectors() {
    assert_exact(cellnoise2d_float([0.5f32, 0.5]), "0.86031276");
    assert_exact(cellnoise2d_float([-0.5f32, 2.5]), "0.712282538");
    assert_exact(cellnoise3d_float([0.5f32, 0.5, 0.5]), "0.611067653");
    // The same values from the hashes: bits01(h) = f32(h) * 2^-32.
    assert_eq!(
        cell_float2([0.5f32, 0.5]),
        hash2(0, 0) as f32 / 4294967296.0
    );
    assert_eq!(
        cell_float2([-0.5f32, 2.5]),
        hash2(-1, 2) as f32 / 4294967296.0
    );
}

#[test]
fn perlin_vectors() {
    assert_exact(perlin2([0.3f32, 0.7]), "0.0407436788");
    assert_exact(perlin2([1.5f32, -2.25]), "-0.222417772");
    assert_exact(perlin3([0.3f32, 0.7, 1.1]), "-0.143472284");
    assert_exact(perlin3([-1.25f32, 2.5, 0.75]), "0.426074684");
}

#[test]
fn bits_to_01_reaches_one() {
    assert_eq!(bits_to_01::<f32>(0), 0.0);
    assert_eq!(bits_to_01::<f32>(u32::MAX), 1.0);
    assert_eq!(bits_to_01::<f32>(u32::MAX - 127), 1.0);
    assert!(bits_to_01::<f32>(u32::MAX - 128) < 1.0);
    assert_eq!(bits_to_01::<f64>(u32::MAX), 1.0);
    assert!(bits_to_01::<f64>(u32::MAX - 1) < 1.0);
}

#[test]
fn floorfrac_in_and_out_of_range() {
    assert_eq!(floorfrac(-0.25f32), (-1, 0.75));
    assert_eq!(floorfrac(3.5f32), (3, 0.5));
    // A tiny negative value has fraction exactly 1.0 in f32, as in the reference.
    assert_eq!(floorfrac(-1e-10f32), (-1, 1.0));
    assert_eq!(floorfrac(f32::NAN), (0, 0.0));
    assert_eq!(floorfrac(f32::INFINITY), (i32::MAX, 0.0));
    assert_eq!(floorfrac(f32::NEG_INFINITY), (i32::MIN, 0.0));
    assert_eq!(floorfrac(1e30f32), (i32::MAX, 0.0));
    assert_eq!(floorfrac(-2147483648.0f32), (i32::MIN, 0.0));
    assert_eq!(floorfrac(2147483648.0f32), (i32::MAX, 0.0));
    assert_eq!(floorfrac(5e6f32 + 0.5), (5_000_000, 0.5));
    // Above 2^24 every f32 is an integer.
    assert_eq!(floorfrac(1e7f32 + 0.5), (10_000_000, 0.0));
    assert_eq!(floorfrac(-2147483000.5f64), (-2147483001, 0.5));
    assert_eq!(floor_i32(f32::NAN), 0);
    assert_eq!(floor_i32(-1e30f32), i32::MIN);
}

#[test]
fn cell_vec3_equals_wider_hashes() {
    for &(x, y, z, w) in &[(0, 0, 0, 0), (1, -2, 3, 7), (-5, 9, 123456, -77)] {
        let p3 = [x as f32 + 0.25, y as f32 + 0.5, z as f32 + 0.75];
        let v3 = cell_vec3_3(p3);
        let v4 = cell_vec3_4([p3[0], p3[1], p3[2], w as f32 + 0.5]);
        let v2 = cell_vec3_2([p3[0], p3[1]]);
        let v1 = cell_vec3_1(p3[0]);
        for k in 0..3 {
            assert_eq!(v3[k], bits_to_01::<f32>(hash4(x, y, z, k as i32)));
            assert_eq!(v4[k], bits_to_01::<f32>(hash5(x, y, z, w, k as i32)));
            assert_eq!(v2[k], bits_to_01::<f32>(hash3(x, y, k as i32)));
            assert_eq!(v1[k], bits_to_01::<f32>(hash2(x, k as i32)));
        }
        assert_eq!(cell_float1(p3[0]), bits_to_01::<f32>(hash1(x)));
        assert_eq!(
            cell_float4([p3[0], p3[1], p3[2], w as f32]),
            bits_to_01::<f32>(hash4(x, y, z, w))
        );
    }
}

/// Every decimal constant taken from the reference sources converts to the
/// same f32 through `Real::lit` (f64 -> f32) as by direct parsing (no double
/// rounding).
#[test]
fn constants_round_once() {
    let consts = [
        "0.6616",
        "0.9820",
        "0.0001",
        "413.3",
        "1522.4",
        "1813.8",
        "0.1",
        "-26.19771808",
        "26.39663835",
        "85.53857017",
        "-102.35069432",
        "-101.42634862",
        "118.45082288",
        "16777215.0",
        "90000",
        "4096",
        "1e6",
    ];
    for c in consts {
        let via64 = c.parse::<f64>().unwrap() as f32;
        assert_eq!(via64.to_bits(), c.parse::<f32>().unwrap().to_bits(), "{c}");
    }
    // radians(): pi/180 folded in f64 then rounded equals the f32 quotient.
    assert_eq!(
        (std::f64::consts::PI / 180.0) as f32,
        std::f32::consts::PI / 180.0
    );
    // The flake half-size `const float flake_diameter = 1.5 / sqrt(3.0)` is
    // 1 ulp larger when evaluated in f32 (as the runtime does, and as Mesa's
    // GLSL constant folder does for float operations) than when folded in f64
    // and rounded once.
    let fd32 = 1.5f32 / 3f32.sqrt();
    assert_eq!(
        fd32.to_bits(),
        ((1.5f64 / 3f64.sqrt()) as f32).to_bits() + 1
    );
}

#[test]
fn fbm_structure() {
    let p = [0.37f32, -4.2];
    assert_eq!(fbm2(p, 0, 2.0, 0.5), 0.0);
    assert_eq!(fbm2(p, -5, 2.0, 0.5), 0.0);
    assert_eq!(fbm2(p, 1, 2.0, 0.5), perlin2(p));
    let two = perlin2(p) + 0.5 * perlin2([p[0] * 2.0, p[1] * 2.0]);
    assert_eq!(fbm2(p, 2, 2.0, 0.5), two);
    // Vector variants and the 193 offsets.
    let v2 = fbm2_vec2(p, 3, 2.0, 0.5);
    assert_eq!(v2[0], fbm2(p, 3, 2.0, 0.5));
    assert_eq!(v2[1], fbm2([p[0] + 19.0, p[1] + 193.0], 3, 2.0, 0.5));
    let q = [0.37f32, -4.2, 1.9];
    let v4 = fbm3_vec4(q, 3, 2.0, 0.5);
    assert_eq!(&v4[..3], &fbm3_vec3(q, 3, 2.0, 0.5)[..]);
    assert_eq!(
        v4[3],
        fbm3([q[0] + 19.0, q[1] + 193.0, q[2] + 17.0], 3, 2.0, 0.5)
    );
    // The early exit at amplitude 0 gives the same bits as the full loop.
    assert_eq!(fbm3(q, 1000, 2.0, 0.0), perlin3(q));
}

#[test]
fn noise_node_structure() {
    let p = [1.3f32, 2.9];
    let v = perlin2_vec3(p);
    assert_eq!(noise2d_float(4.0, 0.5, p), perlin2(p) * 4.0 + 0.5);
    assert_eq!(
        noise2d_vector2([2.0, 3.0], 0.0, p),
        [v[0] * 2.0, v[1] * 3.0]
    );
    let n4 = noise2d_vector4([1.0; 4], 0.0, p);
    assert_eq!(n4[3], perlin2([p[0] + 19.0, p[1] + 73.0]));
    let q = [1.3f32, 2.9, -0.4];
    let n4 = noise3d_vector4([1.0; 4], 0.0, q);
    assert_eq!(&n4[..3], &perlin3_vec3(q)[..]);
    assert_eq!(n4[3], perlin3([q[0] + 19.0, q[1] + 73.0, q[2] + 29.0]));
    assert_eq!(
        fractal3d_float(2.0, 3, 2.0, 0.5, q),
        fbm3(q, 3, 2.0, 0.5) * 2.0
    );
}

/// Brute-force Worley over the 3x3 neighbourhood, written independently of
/// the library's insertion cascade (sort of all nine distances).
fn worley2_bruteforce(p: [f32; 2], jitter: f32) -> [f32; 3] {
    let (cx, fx) = floorfrac(p[0]);
    let (cy, fy) = floorfrac(p[1]);
    let mut d = Vec::new();
    for x in -1..=1 {
        for y in -1..=1 {
            let off = cell_vec3_2([(x + cx) as f32, (y + cy) as f32]);
            let ox = (off[0] - 0.5) * jitter + 0.5;
            let oy = (off[1] - 0.5) * jitter + 0.5;
            let dx = x as f32 + ox - fx;
            let dy = y as f32 + oy - fy;
            d.push(dx * dx + dy * dy);
        }
    }
    d.sort_by(|a, b| a.partial_cmp(b).unwrap());
    [d[0].sqrt(), d[1].sqrt(), d[2].sqrt()]
}

#[test]
fn worley_structure() {
    for &(p, j) in &[
        ([0.3f32, 0.8], 1.0f32),
        ([-7.7, 3.1], 0.8),
        ([100.5, -0.01], 0.0),
    ] {
        let v3 = worleynoise2d_vector3(p, j, 0);
        assert_eq!(v3, worley2_bruteforce(p, j));
        assert_eq!(worleynoise2d_vector2(p, j, 0), [v3[0], v3[1]]);
        assert_eq!(worleynoise2d_float(p, j, 0), v3[0]);
        assert!(v3[0] <= v3[1] && v3[1] <= v3[2]);
        let sq = worley2::<f32, 3>(p, j, 0, WORLEY_DISTANCE2);
        assert_eq!(sq.map(f32::sqrt), v3);
    }
    // Jitter 0: feature points are cell centres.
    assert_eq!(worleynoise2d_float([0.5f32, 0.5], 0.0, 0), 0.0);
    assert_eq!(worleynoise3d_float([2.5f32, -3.5, 0.5], 0.0, 0), 0.0);
    // Solid style at a cell centre with jitter 0 is that cell's noise.
    assert_eq!(
        worleynoise3d_vector3([2.5f32, -3.5, 0.5], 0.0, 1),
        cell_vec3_3([2.5f32, -3.5, 0.5])
    );
    assert_eq!(
        worleynoise2d_float([2.5f32, -3.5], 0.0, 1),
        cell_float2([2.5f32, -3.5])
    );
}

#[test]
fn unifiednoise_matches_node_composition() {
    let p2 = [0.3f32, 0.7];
    let mut u = UnifiedNoiseParams::<f32, 2>::default();
    // Defaults: Perlin, freq 1, offset 0, jitter 1 (no rotation), range [0, 1] clamped.
    assert_eq!(
        unifiednoise2d(p2, &u),
        (perlin2(p2) * 0.5 + 0.5).clamp(0.0, 1.0)
    );
    u.noise_type = 1;
    assert_eq!(unifiednoise2d(p2, &u), cell_float2(p2));
    u.noise_type = 2;
    assert_eq!(unifiednoise2d(p2, &u), worleynoise2d_float(p2, 1.0, 0));
    u.noise_type = 3;
    u.clampoutput = false;
    assert_eq!(unifiednoise2d(p2, &u), fbm3([0.3, 0.7, 0.0], 3, 2.0, 0.5));
    u.noise_type = 4;
    assert_eq!(unifiednoise2d(p2, &u), 0.0);
    u.noise_type = -3;
    u.outmin = 2.0;
    u.outmax = 4.0;
    assert_eq!(
        unifiednoise2d(p2, &u),
        2.0 + (perlin2(p2) * 0.5 + 0.5) * 2.0
    );

    // Jitter != 1 rotates the coordinates by (jitter - 1) * 90000 degrees.
    let mut u = UnifiedNoiseParams::<f32, 2> {
        jitter: 0.5,
        freq: [2.0, 3.0],
        offset: [0.25, -1.0],
        noise_type: 1,
        ..Default::default()
    };
    let o = [0.3 * 2.0 + 0.25, 0.7 * 3.0 - 1.0];
    assert_eq!(unifiednoise2d(p2, &u), cell_float2(rotate2d(o, -45000.0)));
    u.noise_type = 3;
    u.clampoutput = false;
    assert_eq!(
        unifiednoise2d(p2, &u),
        fbm3([o[0], o[1], -45000.0], 3, 2.0, 0.5)
    );

    let p3 = [0.3f32, 0.7, 1.1];
    let u = UnifiedNoiseParams::<f32, 3>::default();
    assert_eq!(unifiednoise3d(p3, &u), perlin3(p3) * 0.5 + 0.5);
    let u = UnifiedNoiseParams::<f32, 3> {
        noise_type: 2,
        style: 1,
        jitter: 0.7,
        ..Default::default()
    };
    assert_eq!(unifiednoise3d(p3, &u), worleynoise3d_float(p3, 0.7, 1));
}

#[test]
fn rotations() {
    assert_eq!(rotate2d([1.0f32, 2.0], 0.0), [1.0, 2.0]);
    let r = rotate2d([1.0f32, 0.0], 90.0);
    assert!(r[0].abs() < 1e-7 && (r[1] + 1.0).abs() < 1e-7, "{r:?}");
    assert_eq!(
        rotate3d([1.0f32, 2.0, 3.0], 0.0, [0.1, 1.0, 0.0]),
        [1.0, 2.0, 3.0]
    );
    let r = rotate3d([1.0f64, 0.0, 0.0], 90.0, [0.0, 1.0, 0.0]);
    assert!(
        r[0].abs() < 1e-12 && r[1].abs() < 1e-12 && (r[2] - 1.0).abs() < 1e-12,
        "{r:?}"
    );
}
