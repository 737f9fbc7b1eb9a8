//! Fuzz the heave RAO CSV reader: a table's amplitude is its own value at its periods and
//! finite and non-negative at any period. The body and the whole list of invariants are
//! `stickslip::fuzzing::rao_csv`, which the stable test suite also runs on every seed and on
//! mutations of it (`tests/it/fuzzing.rs`).
//!
//! From the repository root, with a nightly toolchain and cargo-fuzz:
//!
//! ```text
//! cargo +nightly fuzz run rao_csv fuzz/corpus/rao_csv fuzz/seeds/rao_csv
//! ```
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Err(v) = stickslip::fuzzing::rao_csv(data) {
        panic!("{v}");
    }
});
