//! mxjit: MaterialX standard-library node graphs compiled to native code.
#![deny(missing_docs)]

pub mod diag;
pub mod library;
pub mod types;
