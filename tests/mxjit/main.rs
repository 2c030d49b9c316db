//! The compiler library's integration tests: one test binary with a module per subject. (Each
//! test binary links Cranelift; one binary keeps the build and the target folder small.)
//! ARCHITECTURE.md's code map says what each module checks.

#[path = "../common/mod.rs"]
mod common;

/// The repository's root (the shared test helpers of tests/common read their data from it).
pub const ROOT: &str = env!("CARGO_MANIFEST_DIR");

mod bench_graphs;
mod colorspace;
mod conformance;
mod diagnostics;
mod examples;
mod fuzz;
mod geomprop;
mod interp_adjust;
mod interp_channel;
mod interp_compositing;
mod interp_conditional;
mod interp_math;
mod interp_procedural;
mod jit;
mod jit_extreme;
mod jit_fast;
mod jit_random;
mod jit_testsuite;
mod library_reference;
mod limits;
mod oracle_textures;
mod pbr_interfaces;
mod probes;
mod reference;
mod registry;
mod scale;
mod sem_random_hsv;
mod shader_inputs;
mod snapshots;
mod textures;
mod upgrade;
mod values;
