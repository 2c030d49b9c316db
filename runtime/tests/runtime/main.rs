//! The runtime's integration tests: one test binary with a module per subject.

mod cm;
mod decode;
mod oracle;
mod precision;
mod robustness;
mod symbols;
mod vectors;
