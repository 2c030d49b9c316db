//! Fuzz target `differential`: see `mxjit::fuzzing::differential`.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    mxjit::fuzzing::differential(data);
});
