//! The fuzz targets on stable (issue 10, part 1): every kept input of
//! fuzz/regressions/<target>/ (the crashes the fuzzers found, after their fixes, and inputs
//! that exercise a fixed path), then a seeded sample of generated inputs through each target,
//! so a regression fails here without nightly or cargo fuzz. The long runs are
//! `cargo +nightly fuzz run <target>` (fuzz/README.md).

use std::path::Path;

use mxjit_cli::diff::SplitMix;
use mxjit_cli::fuzzing::{self, Reached};

fn kept(target: &str) -> Vec<(String, Vec<u8>)> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fuzz/regressions")
        .join(target);
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .filter(|p| p.is_file() && p.file_name().is_some_and(|n| n != "README.md"))
        .collect();
    files.sort();
    files
        .into_iter()
        .map(|p| (p.display().to_string(), std::fs::read(&p).unwrap()))
        .collect()
}

fn random_bytes(rng: &mut SplitMix, max_len: usize) -> Vec<u8> {
    let len = (rng.next_u64() as usize) % max_len;
    (0..len).map(|_| rng.next_u64() as u8).collect()
}

#[test]
fn loader_regressions_and_mutated_documents() {
    for (name, data) in kept("loader") {
        eprintln!("loader: {name}");
        fuzzing::loader(&data);
    }
    // Every committed test document, whole and mutated: truncated, a byte changed, a span
    // duplicated.
    let mut docs = vec![];
    for dir in ["tests/in", "examples/materials", "benches/graphs"] {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join(dir);
        for p in mxjit::front::mtlx_files(&dir).unwrap() {
            docs.push(std::fs::read(&p).unwrap());
        }
    }
    assert!(docs.len() > 10);
    let mut rng = SplitMix(10);
    let (mut built, mut runs) = (0, 0);
    for doc in &docs {
        built += (fuzzing::loader(doc) == Reached::Built) as usize;
        for _ in 0..8 {
            let mut d = doc.clone();
            let at = (rng.next_u64() as usize) % d.len().max(1);
            match rng.next_u64() % 3 {
                0 => d.truncate(at),
                1 => {
                    if let Some(b) = d.get_mut(at) {
                        *b = b" <>\"=/!-x0&"[(rng.next_u64() % 11) as usize];
                    }
                }
                _ => {
                    let end = (at + (rng.next_u64() as usize) % 64).min(d.len());
                    let span = d[at..end].to_vec();
                    d.splice(at..at, span);
                }
            }
            fuzzing::loader(&d);
            runs += 1;
        }
    }
    eprintln!("loader: {} documents built whole, {runs} mutations", built);
    assert!(built * 2 > docs.len(), "{built} of {} built", docs.len());
}

#[test]
fn compile_regressions_and_a_seeded_sample() {
    for (name, data) in kept("compile") {
        eprintln!("compile: {name}");
        fuzzing::compile(&data);
    }
    let mut rng = SplitMix(11);
    let mut reached = std::collections::BTreeMap::new();
    for _ in 0..300 {
        let data = random_bytes(&mut rng, 2048);
        *reached.entry(fuzzing::compile(&data)).or_insert(0) += 1;
    }
    eprintln!("compile: {reached:?}");
    // The generator must reach the JIT for a good share of inputs, and refuse some.
    assert!(
        reached.get(&Reached::Evaluated).copied().unwrap_or(0) >= 60,
        "{reached:?}"
    );
    assert!(
        reached.get(&Reached::Refused).copied().unwrap_or(0) >= 10,
        "{reached:?}"
    );
}

#[test]
fn differential_regressions_and_a_seeded_sample() {
    for (name, data) in kept("differential") {
        eprintln!("differential: {name}");
        fuzzing::differential(&data);
    }
    let mut rng = SplitMix(12);
    let (mut graphs, mut compared) = (0, 0);
    for _ in 0..300 {
        let data = random_bytes(&mut rng, 4096);
        let n = fuzzing::differential(&data);
        graphs += (n > 0) as usize;
        compared += n;
    }
    eprintln!("differential: {graphs} graphs compared, {compared} output values");
    assert!(
        graphs >= 200 && compared >= 2000,
        "{graphs} graphs, {compared} values"
    );
}
