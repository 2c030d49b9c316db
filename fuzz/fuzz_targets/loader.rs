//! Fuzz target `loader`: see `mxjit_cli::fuzzing::loader`.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    mxjit_cli::fuzzing::loader(data);
});
