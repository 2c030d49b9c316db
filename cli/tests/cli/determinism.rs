//! Determinism (issue 10, part 3): every probe document baked by the JIT gives the same
//! bits, NaN payloads included, with the host's full ISA (SSE4.1, AVX, FMA where the CPU has
//! them) and with the baseline x86-64 ISA (SSE2 only), each on 1 and on 2 threads. A render
//! farm of mixed CPUs and thread counts makes no seams. The interpreter (f32), which builds
//! every pixel's whole context, bakes the same bits too: the JIT's bake sets only the context
//! fields the material reads (`CompiledMaterial::context_reads`).
//!
//! (tests/mxjit/jit_fast.rs checks the host and baseline ISAs at extreme shading points too, and
//! cli/tests/cli/concurrency.rs compiles from two threads at once.)

use std::sync::Arc;

use mxjit::codegen::Isa;
use mxjit::front::load_file;
use mxjit::library::Library;
use mxjit::texture::{StoreOptions, TextureStore};
use mxjit_cli::bake::{bake, BakeOptions, Engine};

#[test]
fn every_probe_bakes_the_same_bits_on_both_isas_and_thread_counts() {
    let files = crate::common::probe_documents();
    assert!(files.len() > 600, "{} probes", files.len());
    let configs = [
        (Isa::Host, 1, Engine::Jit),
        (Isa::Host, 2, Engine::Jit),
        (Isa::Baseline, 1, Engine::Jit),
        (Isa::Baseline, 2, Engine::Jit),
        (Isa::Host, 1, Engine::Interp),
    ];
    let (mut outputs, mut words) = (0usize, 0usize);
    for f in &files {
        let doc = Arc::new(load_file(f, &Default::default()).unwrap());
        let lib = Library::stdlib().for_document(&doc).unwrap();
        let paths: Vec<String> = mxjit::resolve::renderables(&doc)
            .into_iter()
            .map(|r| r.path)
            .collect();
        let store = TextureStore::new(StoreOptions {
            search_paths: vec![f.parent().unwrap().to_path_buf()],
            ..Default::default()
        });
        let runs: Vec<_> = configs
            .iter()
            .map(|&(isa, threads, engine)| {
                let opts = BakeOptions {
                    width: 12,
                    height: 12,
                    threads,
                    isa,
                    engine,
                    ..Default::default()
                };
                bake(&doc, &lib, &paths, &opts, &store, &|_| {}).outputs
            })
            .collect();
        for (k, first) in runs[0].iter().enumerate() {
            if !first.ok() {
                // Not bakeable (a closure or string output): the same status everywhere.
                for r in &runs[1..] {
                    assert_eq!(r[k].status, first.status, "{}", f.display());
                }
                continue;
            }
            for (r, cfg) in runs[1..].iter().zip(&configs[1..]) {
                let other = &r[k];
                assert!(other.ok(), "{} {cfg:?}: {}", f.display(), other.status);
                let diff = first
                    .pixels
                    .iter()
                    .zip(&other.pixels)
                    .position(|(a, b)| a.to_bits() != b.to_bits());
                assert!(
                    first.pixels.len() == other.pixels.len() && diff.is_none(),
                    "{} {}: {:?} differs from (Host, 1) at word {diff:?}",
                    f.display(),
                    first.name,
                    cfg
                );
            }
            outputs += 1;
            words += first.pixels.len();
        }
    }
    eprintln!(
        "determinism: {outputs} probe outputs ({words} words in all) identical on {} configurations",
        configs.len()
    );
    assert!(outputs > 600, "{outputs}");
}
