//! Load time (parse, upgrade, index) and IR build time for 1k, 10k and 100k-node documents.
//! `cargo bench --bench load`.

use std::sync::Arc;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use mxjit::front::{load_str, LoadOptions};
use mxjit::ir::{self, BuildOptions, Request};
use mxjit::library::Library;
use mxjit_cli::synth::chain_doc;

fn bench(c: &mut Criterion) {
    let lib = Library::stdlib();
    let mut load = c.benchmark_group("load");
    load.sample_size(10);
    for n in [1_000usize, 10_000, 100_000] {
        let text = chain_doc(n);
        load.throughput(Throughput::Elements(n as u64));
        load.bench_with_input(BenchmarkId::from_parameter(n), &text, |b, t| {
            b.iter(|| load_str(t, "chain.mtlx", &LoadOptions::default()).unwrap())
        });
    }
    load.finish();
    let mut build = c.benchmark_group("load+build");
    build.sample_size(10);
    for n in [1_000usize, 10_000, 100_000] {
        let text = chain_doc(n);
        build.throughput(Throughput::Elements(n as u64));
        build.bench_with_input(BenchmarkId::from_parameter(n), &text, |b, t| {
            b.iter(|| {
                let doc = Arc::new(load_str(t, "chain.mtlx", &LoadOptions::default()).unwrap());
                let l = lib.for_document(&doc).unwrap();
                ir::build(&l, &doc, &Request::All, &BuildOptions::default()).unwrap()
            })
        });
    }
    build.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
