//! The fuzz targets on stable: every seed of `fuzz/seeds/TARGET/` and a few hundred
//! proptest mutations of each seed through the target's body
//! ([`stickslip::fuzzing::TARGETS`]), which checks the reader's invariants (the module docs
//! of `stickslip::fuzzing` list them) — the same functions cargo-fuzz runs on nightly. Also
//! arbitrary text and survey-shaped CSV through `parse_survey`, and the fuzz crate's list of
//! targets against the library's.
//!
//! A failure prints the input that broke the invariant; once fixed, add it to
//! `fuzz/seeds/TARGET/` so that it stays checked.

use std::path::{Path, PathBuf};

use proptest::prelude::*;
use proptest::test_runner::{Config, TestCaseError, TestRunner};
use stickslip::fuzzing::{self, Checked, Outcome, TARGETS};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The target's body by name.
fn target(name: &str) -> fn(&[u8]) -> Checked {
    match TARGETS.iter().find(|(n, _)| *n == name) {
        Some((_, f)) => *f,
        None => panic!("no fuzz target {name}"),
    }
}

/// Every seed of `target`: (path, bytes), sorted by name.
fn seeds(target: &str) -> Vec<(PathBuf, Vec<u8>)> {
    let dir = root().join("fuzz/seeds").join(target);
    let entries = match std::fs::read_dir(&dir) {
        Ok(e) => e,
        Err(e) => panic!("{}: {e}", dir.display()),
    };
    let mut out: Vec<(PathBuf, Vec<u8>)> = entries
        .map(|e| {
            let p = match e {
                Ok(e) => e.path(),
                Err(e) => panic!("{}: {e}", dir.display()),
            };
            match std::fs::read(&p) {
                Ok(bytes) => (p, bytes),
                Err(e) => panic!("{}: {e}", p.display()),
            }
        })
        .collect();
    out.sort();
    assert!(!out.is_empty(), "{}: no seeds", dir.display());
    out
}

#[test]
fn the_fuzz_crate_has_a_binary_for_each_target_and_the_seeds_a_folder() {
    let manifest = std::fs::read_to_string(root().join("fuzz/Cargo.toml")).unwrap();
    let bins: Vec<&str> = manifest
        .lines()
        .filter_map(|l| l.strip_prefix("name = \""))
        .filter_map(|l| l.strip_suffix('"'))
        .filter(|n| *n != "stickslip-fuzz")
        .collect();
    let names: Vec<&str> = TARGETS.iter().map(|(n, _)| *n).collect();
    assert_eq!(
        bins, names,
        "fuzz/Cargo.toml's [[bin]]s against stickslip::fuzzing::TARGETS"
    );
    for name in &names {
        let body =
            std::fs::read_to_string(root().join(format!("fuzz/fuzz_targets/{name}.rs"))).unwrap();
        assert!(
            body.contains(&format!("stickslip::fuzzing::{name}(data)")),
            "fuzz/fuzz_targets/{name}.rs does not run stickslip::fuzzing::{name}"
        );
    }
    let mut folders: Vec<String> = std::fs::read_dir(root().join("fuzz/seeds"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
        .collect();
    folders.sort();
    let mut sorted: Vec<String> = names.iter().map(|n| n.to_string()).collect();
    sorted.sort();
    assert_eq!(folders, sorted, "fuzz/seeds/ has a folder per target");
}

#[test]
fn every_seed_keeps_its_targets_invariants_and_each_target_accepts_a_seed() {
    for (name, f) in TARGETS {
        let mut accepted = 0;
        for (path, bytes) in seeds(name) {
            match f(&bytes) {
                Ok(Outcome::Accepted) => accepted += 1,
                Ok(Outcome::Refused) => {}
                Ok(Outcome::NotText) => panic!("{}: a seed that is not UTF-8", path.display()),
                Err(v) => panic!("{}: {v}", path.display()),
            }
        }
        // a target whose seeds are all refused never reaches its deeper invariants
        assert!(accepted > 0, "{name}: no seed is accepted");
    }
}

/// One edit of a seed.
#[derive(Clone, Debug)]
enum Edit {
    /// replace `cut` bytes at `at` (as fractions of the text) with `text`
    Splice { at: f64, cut: usize, text: String },
    /// repeat line `k` (modulo the line count)
    Repeat(usize),
    /// delete line `k`
    Delete(usize),
    /// swap lines `a` and `b`
    Swap(usize, usize),
}

/// What an edit inserts: the characters the formats are made of (digits, signs, separators,
/// exponents, the letters of `NaN`, `inf`, units and months, line ends, `#` and a BOM), or
/// any text at all.
fn insertion() -> impl Strategy<Value = String> {
    prop_oneof![
        4 => "[0-9.,eE+\\- \\n\\r#:TZ()\"=a-z_\u{feff}]{0,6}",
        1 => "\\PC{0,4}",
        1 => prop_oneof![
            Just("NaN".to_string()),
            Just("inf".to_string()),
            Just("-0".to_string()),
            Just("1e308".to_string()),
            Just("1e-320".to_string()),
            Just(",,".to_string()),
            Just("\n\n".to_string()),
            Just("99999999999999999999".to_string()),
        ],
    ]
}

fn edit() -> impl Strategy<Value = Edit> {
    prop_oneof![
        6 => (0.0f64..=1.0, 0usize..8, insertion()).prop_map(|(at, cut, text)| Edit::Splice { at, cut, text }),
        1 => (0usize..64).prop_map(Edit::Repeat),
        1 => (0usize..64).prop_map(Edit::Delete),
        1 => (0usize..64, 0usize..64).prop_map(|(a, b)| Edit::Swap(a, b)),
    ]
}

/// `seed` with `edits` applied in turn (on character boundaries).
fn mutate(seed: &str, edits: &[Edit]) -> String {
    let mut text = seed.to_string();
    for e in edits {
        match e {
            Edit::Splice {
                at,
                cut,
                text: insert,
            } => {
                let mut p = ((text.len() as f64) * at) as usize;
                p = p.min(text.len());
                while !text.is_char_boundary(p) {
                    p -= 1;
                }
                let mut end = (p + cut).min(text.len());
                while !text.is_char_boundary(end) {
                    end += 1;
                }
                text.replace_range(p..end, insert);
            }
            Edit::Repeat(k) | Edit::Delete(k) => {
                let mut lines: Vec<&str> = text.split_inclusive('\n').collect();
                if lines.is_empty() {
                    continue;
                }
                let k = k % lines.len();
                if matches!(e, Edit::Repeat(_)) {
                    lines.insert(k, lines[k]);
                } else {
                    lines.remove(k);
                }
                text = lines.concat();
            }
            Edit::Swap(a, b) => {
                let mut lines: Vec<&str> = text.split_inclusive('\n').collect();
                if lines.is_empty() {
                    continue;
                }
                let n = lines.len();
                lines.swap(a % n, b % n);
                text = lines.concat();
            }
        }
    }
    text
}

/// `cases` mutations of every seed of `name` through its body: no violation and no panic.
fn mutations_of_every_seed(name: &str, cases: u32) {
    let f = target(name);
    for (path, bytes) in seeds(name) {
        let seed = String::from_utf8_lossy(&bytes).to_string();
        let mut runner = TestRunner::new(Config {
            cases,
            failure_persistence: None,
            ..Config::default()
        });
        let strategy = proptest::collection::vec(edit(), 1..5);
        let result = runner.run(&strategy, |edits| {
            let text = mutate(&seed, &edits);
            match f(text.as_bytes()) {
                Ok(_) => Ok(()),
                Err(v) => Err(TestCaseError::fail(format!("{v}\ninput: {text:?}"))),
            }
        });
        if let Err(e) = result {
            panic!("{}: {e}", path.display());
        }
    }
}

#[test]
fn mutated_study_files_and_overrides() {
    // each accepted study is analysed: fewer cases than for the readers alone
    mutations_of_every_seed("load_study", 128);
}

#[test]
fn mutated_scatter_diagrams() {
    mutations_of_every_seed("scatter_csv", 300);
}

#[test]
fn mutated_hindcasts() {
    mutations_of_every_seed("hindcast_csv", 300);
}

#[test]
fn mutated_rao_tables() {
    mutations_of_every_seed("rao_csv", 300);
}

#[test]
fn mutated_surveys() {
    mutations_of_every_seed("survey_csv", 300);
}

/// A header `parse_survey` may know: its three columns with and without units, in any
/// order, or something else.
fn survey_header() -> impl Strategy<Value = String> {
    prop_oneof![
        Just("md,inc,azi".to_string()),
        Just("md [ft],inc [deg],azi [deg]".to_string()),
        Just("md [m],inc [rad],azi [grad]".to_string()),
        Just("azi,md,inc".to_string()),
        Just("md,inc".to_string()),
        "[a-z \\[\\],]{0,24}",
    ]
}

/// A row of survey numbers: mostly increasing-looking depths and angles in range, with
/// signs, exponents, blanks and the odd word.
fn survey_cell() -> impl Strategy<Value = String> {
    prop_oneof![
        6 => (0.0f64..10_000.0).prop_map(|x| format!("{x}")),
        3 => (0.0f64..360.0).prop_map(|x| format!("{x:.2}")),
        1 => "-?[0-9]{0,4}(\\.[0-9]{0,3})?(e-?[0-9]{1,3})?",
        1 => prop_oneof![Just("NaN".to_string()), Just(String::new()), Just("abc".to_string())],
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, failure_persistence: None, ..ProptestConfig::default() })]

    /// Any text at all as a survey: an error that points into it, or stations that keep
    /// every invariant.
    #[test]
    fn parse_survey_takes_any_text(text in "\\PC{0,400}") {
        if let Err(v) = fuzzing::survey_csv(text.as_bytes()) {
            return Err(TestCaseError::fail(format!("{v}\ninput: {text:?}")));
        }
    }

    /// Any bytes at all.
    #[test]
    fn parse_survey_takes_any_bytes(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        prop_assert!(fuzzing::survey_csv(&bytes).is_ok(), "{:?}", String::from_utf8_lossy(&bytes));
    }

    /// Survey-shaped text: a header, then rows of numbers, blank lines and comments, with
    /// `\n` or `\r\n` line ends; the stations it gives keep every invariant.
    #[test]
    fn parse_survey_takes_any_survey_shaped_csv(
        header in survey_header(),
        rows in proptest::collection::vec(
            prop_oneof![
                8 => proptest::collection::vec(survey_cell(), 1..5).prop_map(|c| c.join(",")),
                1 => Just(String::new()),
                1 => Just("# a comment".to_string()),
            ],
            0..12,
        ),
        crlf in any::<bool>(),
    ) {
        let end = if crlf { "\r\n" } else { "\n" };
        let mut text = header;
        for r in rows {
            text.push_str(end);
            text.push_str(&r);
        }
        if let Err(v) = fuzzing::survey_csv(text.as_bytes()) {
            return Err(TestCaseError::fail(format!("{v}\ninput: {text:?}")));
        }
    }
}

#[test]
fn a_well_formed_survey_is_accepted_with_its_stations() {
    // the parse-anything tests mean something only if the reader accepts what it should:
    // a survey from 0 m, depths in feet converted (1000 ft = 304.8 m)
    let text = "md [ft],inc [deg],azi [deg]\n0,0,0\n1000,10,45\n2000,20,45\n";
    assert_eq!(fuzzing::survey_csv(text.as_bytes()), Ok(Outcome::Accepted));
    let s = stickslip::input::survey::parse_survey(text).unwrap();
    assert!(
        (s[1].md - 304.8).abs() < 1e-9 && (s[2].inclination - 20f64.to_radians()).abs() < 1e-12
    );
}
