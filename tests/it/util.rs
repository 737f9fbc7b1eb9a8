//! Helpers every area of the integration tests shares: running the binary, its JSON and its
//! errors, the thesis base case (its file and its result, computed once), and scratch
//! directories that clean up after themselves.

use std::ffi::OsStr;
use std::ops::Deref;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::OnceLock;

use stickslip::input::{self, Loaded, Source};
use stickslip::results::{self, StudyResult};

/// The `stickslip` binary of this build.
pub fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_stickslip"))
}

/// Run the binary in `dir` and return the raw output.
pub fn output<S: AsRef<OsStr>>(args: &[S], dir: &Path) -> Output {
    match bin().args(args).current_dir(dir).output() {
        Ok(o) => o,
        Err(e) => panic!("cannot start {}: {e}", env!("CARGO_BIN_EXE_stickslip")),
    }
}

/// Exit code, stdout and stderr of the binary run in `dir`.
pub fn stickslip_in<S: AsRef<OsStr>>(args: &[S], dir: &Path) -> (i32, String, String) {
    split(output(args, dir))
}

/// Exit code, stdout and stderr of the binary run in the crate's root.
pub fn stickslip<S: AsRef<OsStr>>(args: &[S]) -> (i32, String, String) {
    stickslip_in(args, Path::new(env!("CARGO_MANIFEST_DIR")))
}

/// Exit code (−1 for a signal), stdout and stderr as text.
pub fn split(o: Output) -> (i32, String, String) {
    (
        o.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&o.stdout).to_string(),
        String::from_utf8_lossy(&o.stderr).to_string(),
    )
}

/// `stickslip ARGS --json` in `dir`: exit code 0 and the parsed output.
pub fn json(args: &[&str], dir: &Path) -> serde_json::Value {
    let mut all = args.to_vec();
    all.push("--json");
    let (code, out, err) = stickslip_in(&all, dir);
    assert_eq!(code, 0, "stickslip {}: {err}", all.join(" "));
    match serde_json::from_str(&out) {
        Ok(v) => v,
        Err(e) => panic!("stickslip {}: not JSON ({e}): {out}", all.join(" ")),
    }
}

/// A JSON number, or a failure that shows the value.
pub fn num(v: &serde_json::Value) -> f64 {
    match v.as_f64() {
        Some(x) => x,
        None => panic!("not a number: {v}"),
    }
}

/// `stickslip ARGS` in `dir` fails as a user's mistake must: exit code 1, nothing on stdout,
/// and every one of `needles` on stderr. Returns stderr.
pub fn fails(args: &[&str], dir: &Path, needles: &[&str]) -> String {
    let (code, out, err) = stickslip_in(args, dir);
    let what = args.join(" ");
    assert_eq!(code, 1, "stickslip {what}: exit {code}: {err}");
    assert!(out.is_empty(), "stickslip {what}: printed {out}");
    for n in needles {
        assert!(err.contains(n), "stickslip {what}: `{n}` not in:\n{err}");
    }
    err
}

/// The thesis base case's study file, `concepts/thesis-base.ron` (Table 1: 18,000 ft, a
/// 3 m / 12 s wave). Every test that asserts a number of the thesis reads this file, not
/// the embedded default study, which need not stay the thesis's.
pub fn thesis_path() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("concepts/thesis-base.ron")
}

/// [`thesis_path`] as text, for a command line.
pub fn thesis_arg() -> String {
    thesis_path().display().to_string()
}

/// `args` with the thesis base case's file as the study: its path after them (a command's
/// study is a positional argument, anywhere after the subcommand).
pub fn on_thesis(args: &[&str]) -> Vec<String> {
    let mut all: Vec<String> = args.iter().map(|a| a.to_string()).collect();
    all.push(thesis_arg());
    all
}

/// The text of the thesis base case's study file.
pub const THESIS_BASE: &str = include_str!("../../concepts/thesis-base.ron");

/// The thesis base case loaded from its file with `--set` overrides `sets`.
pub fn thesis_loaded(sets: &[&str]) -> Loaded {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    match input::load(Source::File(&thesis_path()), &sets) {
        Ok(l) => l,
        Err(e) => panic!("the thesis base case does not load with {sets:?}: {e}"),
    }
}

/// The thesis base case's domain value with `--set` overrides `sets`.
pub fn thesis_study(sets: &[&str]) -> stickslip::domain::Study {
    thesis_loaded(sets).study
}

/// The whole result of the thesis base case (every layer, ~30 s in a debug build), computed
/// once for the whole test binary.
pub fn thesis_result() -> &'static StudyResult {
    static RESULT: OnceLock<StudyResult> = OnceLock::new();
    RESULT.get_or_init(|| match results::run(&thesis_loaded(&[]), &mut |_| {}) {
        Ok(r) => r,
        Err(e) => panic!("the thesis base case does not run: {e}"),
    })
}

/// A fresh, empty directory of its own for a test, deleted with everything in it when the
/// value goes out of scope (also when the test fails). Set `STICKSLIP_KEEP_SCRATCH=1` to
/// keep them for a look. Derefs to its [`Path`].
#[derive(Debug)]
pub struct Scratch(PathBuf);

impl Deref for Scratch {
    type Target = Path;
    fn deref(&self) -> &Path {
        &self.0
    }
}

impl AsRef<Path> for Scratch {
    fn as_ref(&self) -> &Path {
        &self.0
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        if std::env::var_os("STICKSLIP_KEEP_SCRATCH").is_none() {
            // already gone is fine: some tests remove it themselves
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }
}

/// A new empty directory for the test `name` (module docs of [`Scratch`]): the process id
/// and a counter keep every call apart, across the parallel tests of this binary and across
/// runs.
pub fn scratch(name: &str) -> Scratch {
    static COUNTER: AtomicUsize = AtomicUsize::new(0);
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    let d = std::env::temp_dir().join(format!("stickslip-it-{}-{n}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    if let Err(e) = std::fs::create_dir_all(&d) {
        panic!("cannot create {}: {e}", d.display());
    }
    Scratch(d)
}

/// A new scratch directory for `name` holding `files` (name relative to it, text).
pub fn scratch_with(name: &str, files: &[(&str, &str)]) -> Scratch {
    let d = scratch(name);
    for (f, text) in files {
        let p = d.join(f);
        if let Some(parent) = p.parent() {
            if let Err(e) = std::fs::create_dir_all(parent) {
                panic!("cannot create {}: {e}", parent.display());
            }
        }
        if let Err(e) = std::fs::write(&p, text) {
            panic!("cannot write {}: {e}", p.display());
        }
    }
    d
}
