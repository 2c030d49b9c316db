//! Runtime helpers for mxjit: functions that generated code and the interpreter call.
//!
//! This crate depends on nothing of the compiler.
#![deny(missing_docs)]
