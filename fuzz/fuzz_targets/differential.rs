//! Fuzz target `differential`: see `mxjit_cli::fuzzing::differential`.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    mxjit_cli::fuzzing::differential(data);
});
