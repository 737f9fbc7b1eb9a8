//! Fuzz the study loader: arbitrary bytes as a study file, and as a `--set PATH=VALUE` on the
//! embedded study; a study that loads must analyse to sensible numbers. The body and the whole
//! list of invariants are `stickslip::fuzzing::load_study`, which the stable test suite also
//! runs on every seed and on mutations of it (`tests/it/fuzzing.rs`).
//!
//! From the repository root, with a nightly toolchain and cargo-fuzz:
//!
//! ```text
//! cargo +nightly fuzz run load_study fuzz/corpus/load_study fuzz/seeds/load_study
//! ```
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Err(v) = stickslip::fuzzing::load_study(data) {
        panic!("{v}");
    }
});
