//! The one way in: a study file (RON, and the CSV files it names) → `--set` overrides →
//! serde (`deny_unknown_fields`) → every section checked against its physical envelope →
//! a [`crate::domain::Study`] in SI.
//!
//! The whole file is checked when it is loaded, and every error it has is reported in one
//! run, each with its line and column (or the `--set` that caused it), the field, the value
//! and what was expected ([`check::Diagnostics`]). Values that are legal but unusual are
//! warnings ([`Loaded::warnings`]).

pub mod catalog;
pub mod check;
pub mod columns;
pub mod concepts;
pub mod defaults;
pub mod envelope;
pub mod friendly;
pub mod hydraulics;
pub mod operability;
pub mod operating_envelope;
pub mod schema;
pub mod scoring;
pub mod sensitivity;
pub mod simulation;
pub mod site;
pub mod study;
pub mod survey;
pub mod tree;
pub mod vibration;
pub mod witsml;

use std::path::{Path, PathBuf};

use serde::de::DeserializeOwned;

pub use check::{Diagnostic, Diagnostics, Severity, SourceMap};
pub use schema::StudyFile;

use crate::domain::Study;

/// The embedded default study, what `stickslip report` runs without a study file
/// (`concepts/default.ron`): the thesis's well and string with the settings a drilling
/// engineer would defend (93 ft stands, the BHA off bottom, a drilling semi's heave RAO,
/// open-hole friction), each with its reason ([`DEFAULT_STUDY_REASONS`]).
pub const DEFAULT_STUDY: &str = DEFAULT_STUDY_FILE;
pub const DEFAULT_STUDY_LABEL: &str = "embedded default study (concepts/default.ron)";

/// The thesis's base case exactly as published (Table 1, 18,000 ft, 3 m / 12 s wave): the
/// verification runs it, so every published number is reproduced and checked.
pub const THESIS_STUDY: &str = include_str!("../../concepts/thesis-base.ron");
pub const THESIS_STUDY_LABEL: &str = "the thesis base case (concepts/thesis-base.ron)";

/// Why the default study sets what it sets where the thesis's base case differs: (field,
/// reason with its source). The report lists them beside both values.
pub const DEFAULT_STUDY_REASONS: &[(&str, &str)] = &[
    ("friction", "open hole with water-based mud runs 0.25–0.40 (Johancsik, Friesen & Dawson 1984, SPE-11380); 0.25 is its low end, and the sensitivity shows the decision from Table 1's 0.18 to 0.40"),
    ("concepts.connection.stand_length", "a triple stand of range-2 joints, about 93 ft (IADC Drilling Manual); the thesis's chapter 8 counts single 30 ft joints as stands"),
    ("concepts.connection.lost_time_per_event", "only the user's records know it: without it the answer is the break-even lost time per event"),
    ("vibration.bit", "in the slips the string hangs off bottom: the bit is free with the BHA's inertia, not prescribed as while drilling (thesis eq. 6.39)"),
    ("vibration.excitations_per_rotation", "off bottom nothing at the bit excites the string; rotation-synchronous excitation (mass imbalance, bent pipe, tool joints on the wall) comes once per turn (Dareing 1984, JPT 36(4)); the thesis's 0.25 assumes one bit stick every fourth turn while drilling"),
    ("operability.rao", "a drilling semi's heave RAO from a published hydrodynamic analysis: the MSS semisub WAMIT data set (Fossen, Marine Systems Simulator; WAMIT v6.314, CeSOS NTNU 2008), 10 % of critical heave damping added (Fossen 2000), 20–30 s from a column-and-pontoon model of the same hull; 0.41 m/m at 12 s, against the one-degree-of-freedom idealisation's 0.51"),
    ("sensitivity.friction", "from Table 1's 0.18, which reproduces the thesis, to 0.40, the top of open hole with water-based mud (Johancsik et al. 1984)"),
];

/// The default study's reason for `field`, when it has one.
pub fn default_study_reason(field: &str) -> Option<&'static str> {
    DEFAULT_STUDY_REASONS
        .iter()
        .find(|(f, _)| *f == field)
        .map(|(_, r)| *r)
}

/// The thesis's ERD example well (section 7.1.1: 8 km tangent at 70 deg).
pub const ERD_STUDY: &str = include_str!("../../concepts/erd-8km.ron");

/// A concept defined from data: the base case with hypothetical rotating slips
/// (`concepts.custom`).
pub const ROTATING_SLIPS_STUDY: &str = include_str!("../../concepts/rotating-slips.ron");

/// The default study as a file (`concepts/default.ron`): the thesis's well and string with
/// the settings a drilling engineer would defend, each with its reason.
pub const DEFAULT_STUDY_FILE: &str = include_str!("../../concepts/default.ron");

/// The default study's vessel: the MSS semisub's heave RAO with its citation
/// (`concepts/vessels/mss-semisub-heave.csv`, named by `concepts/default.ron`).
pub const DEFAULT_VESSEL_RAO: &str = include_str!("../../concepts/vessels/mss-semisub-heave.csv");

/// Files `stickslip init` writes: (relative path, contents).
pub const EMBEDDED_FILES: &[(&str, &str)] = &[
    ("thesis-base.ron", THESIS_STUDY),
    ("default.ron", DEFAULT_STUDY_FILE),
    ("vessels/mss-semisub-heave.csv", DEFAULT_VESSEL_RAO),
    ("criteria.ron", scoring::DEFAULT_CRITERIA),
    ("erd-8km.ron", ERD_STUDY),
    ("rotating-slips.ron", ROTATING_SLIPS_STUDY),
    ("catalog/motors.ron", catalog::MOTORS_RON),
    ("catalog/pumps.ron", catalog::PUMPS_RON),
];

/// What can be wrong with an input.
#[derive(Debug, thiserror::Error)]
pub enum InputError {
    /// one or more problems in a file or on the command line
    #[error("{0}")]
    Diagnostics(Diagnostics),
    #[error("cannot read {path}: {message}")]
    Io { path: String, message: String },
}

impl From<Diagnostics> for InputError {
    fn from(d: Diagnostics) -> Self {
        InputError::Diagnostics(d)
    }
}

impl InputError {
    /// One error about `field` = `value` of `origin`.
    pub fn field(
        origin: &str,
        field: &str,
        value: impl std::fmt::Display,
        expected: impl Into<String>,
    ) -> InputError {
        let c = check::Checker::new(origin, None);
        c.error::<()>(field, value, expected);
        match c.finish::<()>(None) {
            Err(d) => InputError::Diagnostics(d),
            Ok(_) => InputError::Io {
                path: origin.into(),
                message: "unreadable".into(),
            },
        }
    }

    /// One error about `origin` as a whole.
    pub fn invalid(origin: &str, message: impl Into<String>) -> InputError {
        InputError::field(origin, "", "", message)
    }

    /// An error caused by the command-line argument `arg` (`--set`, `--weight` …).
    pub fn argument(arg: &str, message: impl Into<String>) -> InputError {
        InputError::Diagnostics(Diagnostics {
            origin: "the command line".into(),
            errors: vec![Diagnostic {
                severity: Severity::Error,
                origin: "the command line".into(),
                field: String::new(),
                value: String::new(),
                expected: message.into(),
                location: None,
                override_arg: Some(arg.to_string()),
            }],
            warnings: Vec::new(),
        })
    }

    /// The diagnostics, when the error has any.
    pub fn diagnostics(&self) -> Option<&Diagnostics> {
        match self {
            InputError::Diagnostics(d) => Some(d),
            InputError::Io { .. } => None,
        }
    }
}

/// A loaded study: the checked domain value and what it came from.
#[derive(Clone, Debug)]
pub struct Loaded {
    pub study: Study,
    /// the file after `--set`, units as the user wrote them
    pub file: StudyFile,
    /// the file name, or the embedded default
    pub origin: String,
    /// the study file's folder, for files named relative to it
    pub base_dir: Option<PathBuf>,
    /// values that are legal but outside their plausible range
    pub warnings: Vec<Diagnostic>,
}

/// The files named inside a study that are read: the survey or trajectory always (the
/// well is every command's), the others only by the commands that use them, so that a bad
/// hindcast header does not stop `mechanics`. A file not read is not checked either; its
/// section's other fields are.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Reads {
    /// `operability.scatter` or `operability.hindcast` (otherwise the embedded site stands
    /// in, unused)
    pub site: bool,
    /// `operability.rao`, the vessel's one RAO (otherwise the one-degree-of-freedom model)
    pub vessel: bool,
    /// `concepts.pdm_tool.motor_catalog` and `pump_catalog` (otherwise the embedded ones)
    pub catalogs: bool,
    /// `scoring.criteria` (otherwise the embedded criteria, and its weights are not checked)
    pub criteria: bool,
}

impl Reads {
    /// Every file the study names.
    pub const ALL: Reads = Reads {
        site: true,
        vessel: true,
        catalogs: true,
        criteria: true,
    };
    /// The well and the string only.
    pub const WELL: Reads = Reads {
        site: false,
        vessel: false,
        catalogs: false,
        criteria: false,
    };
}

/// Where a study comes from.
pub enum Source<'a> {
    /// the embedded default study
    Default,
    /// the thesis's base case ([`THESIS_STUDY`])
    Thesis,
    File(&'a Path),
}

/// Read a file as text, or say which file could not be read.
pub fn read_file(path: &Path) -> Result<String, InputError> {
    std::fs::read_to_string(path).map_err(|e| InputError::Io {
        path: path.display().to_string(),
        message: e.to_string(),
    })
}

/// Read, override, deserialize and check a study, and every file it names.
pub fn load(source: Source<'_>, overrides: &[String]) -> Result<Loaded, InputError> {
    load_reading(source, overrides, Reads::ALL)
}

/// [`load`], reading only the files `reads` names.
pub fn load_reading(
    source: Source<'_>,
    overrides: &[String],
    reads: Reads,
) -> Result<Loaded, InputError> {
    match source {
        Source::Default => {
            load_text_reading(DEFAULT_STUDY, DEFAULT_STUDY_LABEL, None, overrides, reads)
        }
        Source::Thesis => {
            load_text_reading(THESIS_STUDY, THESIS_STUDY_LABEL, None, overrides, reads)
        }
        Source::File(p) => {
            let text = read_file(p)?;
            load_text_reading(
                &text,
                &p.display().to_string(),
                p.parent().map(Path::to_path_buf),
                overrides,
                reads,
            )
        }
    }
}

/// [`load`] for callers that only need the domain value.
pub fn load_study(source: Source<'_>, overrides: &[String]) -> Result<Study, InputError> {
    load(source, overrides).map(|l| l.study)
}

/// Load a study from text. `base_dir` is where relative file names in it are looked for.
pub fn load_text(
    text: &str,
    origin: &str,
    base_dir: Option<PathBuf>,
    overrides: &[String],
) -> Result<Loaded, InputError> {
    load_text_reading(text, origin, base_dir, overrides, Reads::ALL)
}

/// [`load_text`], reading only the files `reads` names.
pub fn load_text_reading(
    text: &str,
    origin: &str,
    base_dir: Option<PathBuf>,
    overrides: &[String],
    reads: Reads,
) -> Result<Loaded, InputError> {
    let map = SourceMap::new(text, overrides);
    let edited = apply_overrides(text, origin, overrides)?;
    let file: StudyFile = parse_ron(&edited, origin, &map)?;
    let (study, warnings) = study::check_reading(&file, origin, base_dir.as_deref(), &map, reads)?;
    Ok(Loaded {
        study,
        file,
        origin: origin.to_string(),
        base_dir,
        warnings,
    })
}

/// Apply `--set PATH=VALUE` overrides to RON text (returns the edited text).
pub fn apply_overrides(
    text: &str,
    origin: &str,
    overrides: &[String],
) -> Result<String, InputError> {
    if overrides.is_empty() {
        return Ok(text.to_string());
    }
    let map = SourceMap::new(text, &[]);
    let mut root =
        tree::parse(text).map_err(|e| syntax_error(origin, &map, e.line, e.column, &e.message))?;
    for arg in overrides {
        let (path, value) = arg.split_once('=').ok_or_else(|| {
            InputError::argument(
                &format!("--set {arg}"),
                "expected PATH=VALUE, e.g. --set well.total_depth=\"13000 ft\"",
            )
        })?;
        tree::set_path(&mut root, path.trim(), value)
            .map_err(|message| InputError::argument(&format!("--set {arg}"), message))?;
    }
    Ok(root.to_ron())
}

/// RON with `implicit_some`, so optional fields are written plainly (`azimuth: "30 deg"`).
pub fn ron_options() -> ron::Options {
    ron::Options::default().with_default_extension(ron::extensions::Extensions::IMPLICIT_SOME)
}

fn syntax_error(
    origin: &str,
    map: &SourceMap,
    line: usize,
    column: usize,
    message: &str,
) -> InputError {
    let text_line = map_line(map, line);
    InputError::Diagnostics(Diagnostics {
        origin: origin.to_string(),
        errors: vec![Diagnostic {
            severity: Severity::Error,
            origin: origin.to_string(),
            field: String::new(),
            value: String::new(),
            expected: message.to_string(),
            location: Some(check::Location {
                line,
                column,
                source_line: text_line,
                width: 1,
            }),
            override_arg: None,
        }],
        warnings: Vec::new(),
    })
}

fn map_line(map: &SourceMap, line: usize) -> String {
    map.line(line).unwrap_or_default()
}

/// Deserialize RON `text` (the user's file, or the file after `--set`) into `T`. A serde
/// error points at the user's line and column, or names the `--set` that caused it.
pub fn parse_ron<T: DeserializeOwned>(
    text: &str,
    origin: &str,
    map: &SourceMap,
) -> Result<T, InputError> {
    let e = match ron_options().from_str::<T>(text) {
        Ok(v) => return Ok(v),
        Err(e) => e,
    };
    // where is the error in `text`, and which value is it?
    let edited = SourceMap::new(text, &[]);
    let pos = edited.offset(e.position.line, e.position.col);
    let path = pos
        .and_then(|p| edited.path_at(p))
        .unwrap_or("")
        .to_string();
    let message = friendly::message(&e.code, text, pos, &path);
    if let Some(arg) = map.override_of(&path).filter(|_| !path.is_empty()) {
        // name what the user wrote: `--set friction=nan: expected a number, got nan`
        let written = arg.split_once('=').map_or("", |(_, v)| v.trim());
        return Err(InputError::argument(
            arg,
            format!("{message}, got {written}"),
        ));
    }
    // a missing field is pointed at where its section begins, with the message saying
    // where in it the field goes
    if let ron::error::Error::MissingStructField { .. } = e.code {
        if let Some(l) = map.locate(&path) {
            return Err(syntax_error(origin, map, l.line, l.column, &message));
        }
    }
    if text == map.text() {
        return Err(syntax_error(
            origin,
            map,
            e.position.line,
            e.position.col,
            &message,
        ));
    }
    // the edited text differs from the user's: point at the same value in the user's file
    match map.locate(&path) {
        Some(l) => Err(syntax_error(origin, map, l.line, l.column, &message)),
        None => Err(InputError::invalid(origin, message)),
    }
}

/// The text of a file named inside a study: relative to the study's folder, or, for a study
/// without a folder (the embedded default), the embedded copy of a file it names
/// ([`EMBEDDED_FILES`], as `stickslip init` writes them beside it), so that the default study
/// runs the same from any working directory. Returns the path it read (or stands for) too.
pub fn read_named(base_dir: Option<&Path>, name: &str) -> (PathBuf, std::io::Result<String>) {
    let resolved = resolve(base_dir, name);
    if base_dir.is_none() {
        let wanted = name.trim_start_matches("./");
        if let Some((_, text)) = EMBEDDED_FILES.iter().find(|(p, _)| *p == wanted) {
            return (resolved, Ok((*text).to_string()));
        }
    }
    let text = std::fs::read_to_string(&resolved);
    (resolved, text)
}

/// A file named inside a study, relative to the study's folder.
pub fn resolve(base_dir: Option<&Path>, name: &str) -> PathBuf {
    match base_dir {
        Some(d) if Path::new(name).is_relative() => d.join(name),
        _ => PathBuf::from(name),
    }
}
