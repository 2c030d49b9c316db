//! Fuzz target `compile`: see `mxjit::fuzzing::compile`.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    mxjit::fuzzing::compile(data);
});
