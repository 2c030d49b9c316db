//! The compiler library's integration tests, one test binary with a module per subject
//! (each test binary links Cranelift; one binary keeps builds and the target folder small).

#[path = "../common/mod.rs"]
mod common;

mod geomprop;
mod values;
