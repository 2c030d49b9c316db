//! Resident memory across compile/drop cycles (issue 10, part 4): `cargo bench --bench memory`.
//!
//! Compiles every material of the example scene (examples/scenes/materials.mtlx, with their
//! shader inputs and textures, as the path tracer does) round robin: each cycle builds the
//! IR, binds the textures, compiles with Cranelift, evaluates 16 points and drops the
//! closure. After a warm-up of 500 cycles (lazy statics, allocator pools, the textures'
//! decoding), resident memory (VmRSS) is read, then 10,000 more cycles run and it is read
//! again; the growth must stay under 10 MB (the exit status is 1 otherwise). A line every
//! 1,000 cycles shows the trend. `MXJIT_MEMORY_CYCLES` overrides the 10,000.

use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;

use mxjit::front::{load_file, LoadOptions};
use mxjit::ir::BuildOptions;
use mxjit::library::Library;
use mxjit::texture::{StoreOptions, TextureStore};
use mxjit::{CompileOptions, OptLevel, ShadingContext};

/// VmRSS of this process, in bytes.
fn rss() -> u64 {
    let status = std::fs::read_to_string("/proc/self/status").expect("/proc/self/status");
    let kb: u64 = status
        .lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
        .expect("VmRSS");
    kb * 1024
}

fn mb(b: i64) -> f64 {
    b as f64 / (1024.0 * 1024.0)
}

fn main() {
    // `cargo bench` passes `--bench`; `cargo test --benches` runs it as a quick check.
    let quick = !std::env::args().any(|a| a == "--bench");
    let cycles: usize = std::env::var("MXJIT_MEMORY_CYCLES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(if quick { 200 } else { 10_000 });
    let warmup = if quick { 50 } else { 500 };
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let doc_path = root.join("examples/scenes/materials.mtlx");
    let doc = Arc::new(load_file(&doc_path, &LoadOptions::default()).unwrap());
    let lib = Library::stdlib().for_document(&doc).unwrap();
    let paths: Vec<String> = mxjit::resolve::renderables(&doc)
        .into_iter()
        .map(|r| r.path)
        .collect();
    let store = TextureStore::new(StoreOptions {
        search_paths: vec![root.join("examples/materials")],
        ..Default::default()
    });
    let opts = CompileOptions {
        build: BuildOptions {
            shader_inputs: true,
            ..Default::default()
        },
        opt: OptLevel::Speed,
        textures: Some(store.clone()),
    };
    let points: Vec<ShadingContext> = (0..16)
        .map(|i| ShadingContext::bake_pixel(i % 4, i / 4, 4, 4))
        .collect();
    let mut sink = 0f32;
    let mut cycle = |i: usize| {
        let p = paths[i % paths.len()].as_str();
        let cm = mxjit::compile(&doc, &lib, &[p], &opts).unwrap().remove(0);
        let mut out = vec![0f32; cm.lanes() * points.len()];
        cm.eval_batch(&points, &mut out);
        sink += out.iter().filter(|x| x.is_finite()).sum::<f32>();
    };
    for i in 0..warmup {
        cycle(i);
    }
    let before = rss();
    let t0 = Instant::now();
    println!(
        "memory: {} materials, {warmup} warm-up cycles, RSS {:.1} MB",
        paths.len(),
        mb(before as i64)
    );
    for i in 0..cycles {
        cycle(warmup + i);
        if (i + 1) % 1000 == 0 {
            println!(
                "  after {:>6} cycles: RSS {:.1} MB ({:+.2} MB)",
                i + 1,
                mb(rss() as i64),
                mb(rss() as i64 - before as i64)
            );
        }
    }
    let after = rss();
    let growth = after as i64 - before as i64;
    let secs = t0.elapsed().as_secs_f64();
    println!(
        "memory: {cycles} compile/evaluate/drop cycles in {secs:.1} s ({:.2} ms each): RSS {:.1} MB -> {:.1} MB, growth {:+.2} MB (limit 10 MB); store holds {} texture bytes (checksum {sink})",
        secs * 1e3 / cycles as f64,
        mb(before as i64),
        mb(after as i64),
        mb(growth),
        store.stats().bytes,
    );
    if !quick && growth >= 10 << 20 {
        eprintln!("memory: FAIL: RSS grew by {:.2} MB", mb(growth));
        std::process::exit(1);
    }
}
