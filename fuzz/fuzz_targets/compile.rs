//! Fuzz target `compile`: see `mxjit_cli::fuzzing::compile`.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    mxjit_cli::fuzzing::compile(data);
});
