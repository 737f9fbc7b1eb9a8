//! Fuzz the scatter-diagram CSV reader: a diagram's probabilities add up to one per month (or
//! over the file). The body and the whole list of invariants are
//! `stickslip::fuzzing::scatter_csv`, which the stable test suite also runs on every seed and
//! on mutations of it (`tests/it/fuzzing.rs`).
//!
//! From the repository root, with a nightly toolchain and cargo-fuzz:
//!
//! ```text
//! cargo +nightly fuzz run scatter_csv fuzz/corpus/scatter_csv fuzz/seeds/scatter_csv
//! ```
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Err(v) = stickslip::fuzzing::scatter_csv(data) {
        panic!("{v}");
    }
});
