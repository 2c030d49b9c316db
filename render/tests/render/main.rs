//! The path tracer's tests: one test binary with a module per subject.

/// The repository's root: the example scenes and materials live there.
pub const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/..");

mod core;
mod materials;
