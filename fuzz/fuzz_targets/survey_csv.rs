//! Fuzz the survey CSV reader: stations from the surface with measured depths strictly
//! increasing, and a trajectory that answers at every depth. The body and the whole list of
//! invariants are `stickslip::fuzzing::survey_csv`, which the stable test suite also runs on
//! every seed and on mutations of it (`tests/it/fuzzing.rs`).
//!
//! From the repository root, with a nightly toolchain and cargo-fuzz:
//!
//! ```text
//! cargo +nightly fuzz run survey_csv fuzz/corpus/survey_csv fuzz/seeds/survey_csv
//! ```
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Err(v) = stickslip::fuzzing::survey_csv(data) {
        panic!("{v}");
    }
});
