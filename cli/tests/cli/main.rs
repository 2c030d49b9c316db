//! The command line's and its tools' tests (bake, diff, bench, stability, repl, the `mxjit`
//! binary): one test binary with a module per subject.

#[path = "../../../tests/common/mod.rs"]
mod common;

/// The repository's root: the test documents, probes and examples live there.
pub const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/..");

mod bench;
mod cli;
mod concurrency;
mod determinism;
mod diff;
mod peers;
mod repl;
mod stability;
