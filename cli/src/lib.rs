//! The tools of the `mxjit` command line, as a library: what the binary (src/main.rs) runs,
//! and what the project's tests, benchmarks and fuzz targets use.
//!
//! - [`bake`]: baking outputs to images on all cores (rayon), by the JIT or an interpreter;
//!   `images` writes them as EXR or PNG.
//! - [`diff`]: the JIT against the f32 and f64 interpreters at random and extreme points.
//! - [`bench`]: every evaluation mode of a graph timed and measured against f64.
//! - [`stability`]: the numerical stability case table and the special-value sweep.
//! - `repl`: the live-editing session; `plot` the error-against-time plot (these two and
//!   `images` need the default feature `cli`).
//! - [`synth`]: synthetic documents (benchmarks, scale tests) and the pieces random-document
//!   generators write with.
//! - `fuzzing` (feature `fuzzing`): the bodies of the fuzz targets.
//!
//! Everything here uses only the public API of [`mxjit`] (and [`mxjit_render`] for
//! `mxjit render`).
#![deny(missing_docs)]

pub mod bake;
pub mod bench;
pub mod diff;
#[cfg(feature = "fuzzing")]
pub mod fuzzing;
#[cfg(feature = "cli")]
pub mod images;
#[cfg(feature = "cli")]
pub mod plot;
#[cfg(feature = "cli")]
pub mod repl;
pub mod report;
pub mod stability;
pub mod synth;
