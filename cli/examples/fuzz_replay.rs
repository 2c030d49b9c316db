//! Replays fuzz inputs through a target of `mxjit_cli::fuzzing` on stable, with backtraces:
//! `cargo run --example fuzz_replay -- <loader|compile|differential> <file or folder>...`.
//!
//! Prints how far the inputs got (`Reached`; for `differential`, how many output values were
//! compared) and names every input that panics. Use it on a crash artifact, or on a corpus
//! to see what share of it reaches the JIT.

use std::collections::BTreeMap;
use std::path::PathBuf;

use mxjit_cli::fuzzing::{self, Reached};

fn main() -> std::process::ExitCode {
    let mut args = std::env::args().skip(1);
    let Some(target) = args.next() else {
        eprintln!("usage: fuzz_replay <loader|compile|differential> <file or folder>...");
        return std::process::ExitCode::FAILURE;
    };
    let run: fn(&[u8]) -> (Reached, usize) = match target.as_str() {
        "loader" => |d| (fuzzing::loader(d), 0),
        "compile" => |d| (fuzzing::compile(d), 0),
        "differential" => |d| {
            let n = fuzzing::differential(d);
            (
                if n > 0 {
                    Reached::Evaluated
                } else {
                    Reached::Nothing
                },
                n,
            )
        },
        other => {
            eprintln!("unknown target {other}");
            return std::process::ExitCode::FAILURE;
        }
    };
    let mut files: Vec<PathBuf> = vec![];
    for a in args {
        let p = PathBuf::from(a);
        if p.is_dir() {
            let mut inner: Vec<PathBuf> = std::fs::read_dir(&p)
                .expect("read_dir")
                .map(|e| e.expect("entry").path())
                .filter(|p| p.is_file())
                .collect();
            inner.sort();
            files.extend(inner);
        } else {
            files.push(p);
        }
    }
    let mut reached: BTreeMap<Reached, usize> = BTreeMap::new();
    let (mut compared, mut panics) = (0, vec![]);
    for f in &files {
        let data = std::fs::read(f).expect("read");
        match std::panic::catch_unwind(|| run(&data)) {
            Ok((r, n)) => {
                *reached.entry(r).or_default() += 1;
                compared += n;
            }
            Err(_) => panics.push(f.display().to_string()),
        }
    }
    println!(
        "{target}: {} inputs: {reached:?}{}; {} panicked",
        files.len(),
        if target == "differential" {
            format!(", {compared} output values compared")
        } else {
            String::new()
        },
        panics.len()
    );
    for p in &panics {
        println!("  panicked: {p}");
    }
    if panics.is_empty() {
        std::process::ExitCode::SUCCESS
    } else {
        std::process::ExitCode::FAILURE
    }
}
