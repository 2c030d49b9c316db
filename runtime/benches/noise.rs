//! The scalar noise functions (the interpreter's) against the fast f32 paths the JIT's node
//! entries use (runtime/src/fast: SSE2 Perlin, AVX2 fbm, SSE2/AVX2 Worley, chosen at run
//! time), per call over 1024 fixed points. `cargo bench -p mxjit-runtime --bench noise`.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use mxjit_runtime::fast::{perlin, worley};
use mxjit_runtime::noise;

/// 1024 points spread over a 100-unit cube (a fixed xorshift sequence).
fn points() -> Vec<[f32; 3]> {
    let mut s = 0x9e37_79b9_7f4a_7c15u64;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 40) as f32 / (1u64 << 24) as f32 * 100.0 - 50.0
    };
    (0..1024).map(|_| [next(), next(), next()]).collect()
}

fn bench(c: &mut Criterion) {
    let pts = points();
    let mut g = c.benchmark_group("noise");
    g.throughput(Throughput::Elements(pts.len() as u64));
    let mut run = |name: &str, f: &dyn Fn([f32; 3]) -> f32| {
        g.bench_function(name, |b| {
            b.iter(|| pts.iter().map(|p| f(black_box(*p))).sum::<f32>())
        });
    };
    run("perlin3_vec3/scalar", &|p| noise::perlin3_vec3(p)[2]);
    run("perlin3_vec3/fast", &|p| perlin::perlin3_vec3_f32(p)[2]);
    run("fbm3_vec3_6_octaves/scalar", &|p| {
        noise::fbm3_vec3(p, 6, 2.0, 0.5)[2]
    });
    run("fbm3_vec3_6_octaves/fast", &|p| {
        perlin::fbm3_vec3_f32(p, 6, 2.0, 0.5)[2]
    });
    run("worley3_f1/scalar", &|p| {
        noise::worley3::<f32, 1>(p, 1.0, 0, 0)[0]
    });
    run("worley3_f1/fast", &|p| {
        worley::worley3_f32::<1>(p, 1.0, 0, 0)[0]
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
