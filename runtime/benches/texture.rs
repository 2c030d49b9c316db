//! Texture lookups (runtime/src/texture/sample.rs) per call over 1024 fixed points on a
//! 512 x 512 RGBA texture held as f32: level 0 (no footprint) with each filter, and with a
//! footprint of 1, 4 and 16 texels (llvmpipe's EWA) and a 16:1 anisotropic one; `/u8` rows
//! read the same texture held as 8-bit integers (an 8-bit file's level 0).
//! `cargo bench -p mxjit-runtime --bench texture`.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use mxjit_runtime::texture::{Address, Filter, Sampler, Texels, Texture};

const N: usize = 512;

/// A 512 x 512 RGBA texture held as f32, or as 8-bit integers (as an 8-bit file is).
fn texture(u8_storage: bool) -> Texture {
    let mut t = Vec::with_capacity(N * N * 4);
    for y in 0..N {
        for x in 0..N {
            let v = ((x * 7 + y * 13) % 256) as u8;
            t.extend_from_slice(&[v, 255 - v, (x % 17 * 15) as u8, 255]);
        }
    }
    let texels = if u8_storage {
        Texels::U8(t)
    } else {
        Texels::F32(t.iter().map(|&v| v as f32 / 255.0).collect())
    };
    Texture::from_texels(N, N, 4, texels).expect("a valid texture")
}

/// 1024 points in [0, 1)^2 (a fixed xorshift sequence).
fn points() -> Vec<[f32; 2]> {
    let mut s = 0x9e37_79b9_7f4a_7c15u64;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 40) as f32 / (1u64 << 24) as f32
    };
    (0..1024).map(|_| [next(), next()]).collect()
}

fn bench(c: &mut Criterion) {
    let (tex32, tex8) = (texture(false), texture(true));
    let pts = points();
    let mut g = c.benchmark_group("texture");
    g.throughput(Throughput::Elements(pts.len() as u64));
    let mut run = |name: &str, filter: Filter, dx: [f32; 2], dy: [f32; 2]| {
        let tex = if name.ends_with("/u8") { &tex8 } else { &tex32 };
        let s = Sampler {
            u: Address::Periodic,
            v: Address::Periodic,
            filter,
            trilinear: false,
        };
        // Build the mip chain outside the timing.
        tex.sample([0.5f32, 0.5], dx, dy, &s, [0.0; 4]);
        g.bench_function(name, |b| {
            b.iter(|| {
                pts.iter()
                    .map(|p| tex.sample(black_box(*p), dx, dy, &s, [0.0; 4])[0])
                    .sum::<f32>()
            })
        });
    };
    let z = [0.0f32; 2];
    let px = 1.0 / N as f32;
    run("level0/closest", Filter::Closest, z, z);
    run("level0/linear", Filter::Linear, z, z);
    run("level0/cubic", Filter::Cubic, z, z);
    run(
        "footprint_1_texel/linear",
        Filter::Linear,
        [px, 0.0],
        [0.0, px],
    );
    run(
        "footprint_4_texels/linear",
        Filter::Linear,
        [4.0 * px, 0.0],
        [0.0, 4.0 * px],
    );
    run(
        "footprint_16_texels/linear",
        Filter::Linear,
        [16.0 * px, 0.0],
        [0.0, 16.0 * px],
    );
    run(
        "footprint_16x1_anisotropic/linear",
        Filter::Linear,
        [16.0 * px, 0.0],
        [0.0, px],
    );
    run("level0/linear/u8", Filter::Linear, z, z);
    run(
        "footprint_1_texel/linear/u8",
        Filter::Linear,
        [px, 0.0],
        [0.0, px],
    );
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
