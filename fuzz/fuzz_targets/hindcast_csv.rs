//! Fuzz the hindcast CSV reader: rows in step order, each with its state and month, and a
//! scatter diagram that adds up to one per month. The body and the whole list of invariants are
//! `stickslip::fuzzing::hindcast_csv`, which the stable test suite also runs on every seed and
//! on mutations of it (`tests/it/fuzzing.rs`).
//!
//! From the repository root, with a nightly toolchain and cargo-fuzz:
//!
//! ```text
//! cargo +nightly fuzz run hindcast_csv fuzz/corpus/hindcast_csv fuzz/seeds/hindcast_csv
//! ```
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Err(v) = stickslip::fuzzing::hindcast_csv(data) {
        panic!("{v}");
    }
});
