//! Fuzz target `loader`: see `mxjit::fuzzing::loader`.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    mxjit::fuzzing::loader(data);
});
