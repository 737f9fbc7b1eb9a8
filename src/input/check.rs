//! Checking what the user wrote: every problem of a file is collected (like a compiler),
//! each as a [`Diagnostic`] naming the field, the value as written, what was expected, and
//! where it is — the line and column in the user's file with the line itself for a caret,
//! or the `--set` override that put it there.
//!
//! A [`Checker`] is handed to every section's validation. Its methods return `Option`:
//! `None` means "this field is wrong and has been reported", so the caller can go on
//! checking the other fields and only combine the values at the end.

use std::cell::RefCell;
use std::fmt;

use serde::{Deserialize, Serialize};

use super::envelope::{self, Range};
use super::tree::{self, Span};
use crate::units::{parse_quantity, Kind};

/// Error or warning.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Severity {
    Error,
    Warning,
    /// what the reader did with a file that the user should know (the columns it ignored)
    Note,
}

/// Where a diagnostic points in the user's text.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Location {
    /// 1-based
    pub line: usize,
    /// 1-based, in characters
    pub column: usize,
    /// the line as written, for the caret
    pub source_line: String,
    /// how many characters to underline
    pub width: usize,
}

/// One problem in what the user wrote.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Diagnostic {
    pub severity: Severity,
    /// the file (or "embedded default study") the value came from
    pub origin: String,
    /// dotted path of the field (`string.1.od`), or the flag (`--duration`); empty for the
    /// file as a whole
    pub field: String,
    /// the value as the user wrote it; empty when the problem is a missing value
    pub value: String,
    /// what was expected
    pub expected: String,
    pub location: Option<Location>,
    /// the `--set PATH=VALUE` that put the value there
    pub override_arg: Option<String>,
}

impl fmt::Display for Diagnostic {
    /// `origin:line:column: `field` = value: expected`, then the line with a caret.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(arg) = &self.override_arg {
            write!(f, "{arg}: ")?;
            let set = arg.strip_prefix("--set ").unwrap_or(arg);
            if !self.field.is_empty() && !set.starts_with(&format!("{}=", self.field)) {
                write!(f, "`{}` ", self.field)?;
            }
            if self.value.is_empty() {
                return write!(f, "{}", self.expected);
            }
            return write!(f, "{}, got {}", self.expected, self.value);
        }
        write!(f, "{}", self.origin)?;
        if let Some(l) = &self.location {
            write!(f, ":{}:{}", l.line, l.column)?;
        }
        write!(f, ": ")?;
        match (self.field.is_empty(), self.value.is_empty()) {
            (true, _) => write!(f, "{}", self.expected)?,
            (false, true) => write!(f, "`{}`: {}", self.field, self.expected)?,
            (false, false) => write!(f, "`{}` = {}: {}", self.field, self.value, self.expected)?,
        }
        if let Some(l) = &self.location {
            let number = l.line.to_string();
            let pad = " ".repeat(number.len());
            let indent: String = l
                .source_line
                .chars()
                .take(l.column.saturating_sub(1))
                .map(|c| if c == '\t' { '\t' } else { ' ' })
                .collect();
            write!(
                f,
                "\n{pad} |\n{number} | {}\n{pad} | {indent}{}",
                l.source_line.trim_end(),
                "^".repeat(l.width.max(1))
            )?;
        }
        Ok(())
    }
}

/// Every error of one file (at least one), and the warnings found on the way.
#[derive(Clone, Debug, PartialEq)]
pub struct Diagnostics {
    pub origin: String,
    pub errors: Vec<Diagnostic>,
    pub warnings: Vec<Diagnostic>,
}

impl fmt::Display for Diagnostics {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.errors.len() == 1 {
            return write!(f, "{}", self.errors[0]);
        }
        write!(f, "{} errors in {}", self.errors.len(), self.origin)?;
        for (i, e) in self.errors.iter().enumerate() {
            write!(f, "\n\nerror {}/{}: {e}", i + 1, self.errors.len())?;
        }
        Ok(())
    }
}

/// The user's text with the place of every value, and the overrides applied to it.
#[derive(Clone, Debug, Default)]
pub struct SourceMap {
    text: String,
    spans: Vec<Span>,
    /// (dotted path, the whole `PATH=VALUE` argument)
    overrides: Vec<(String, String)>,
}

impl SourceMap {
    /// Index `text` (the file as the user wrote it, before `--set`); `overrides` are the
    /// `--set` arguments as given.
    pub fn new(text: &str, overrides: &[String]) -> SourceMap {
        let spans = tree::parse_with_spans(text)
            .map(|(_, s)| s)
            .unwrap_or_default();
        let overrides = overrides
            .iter()
            .filter_map(|a| {
                a.split_once('=')
                    .map(|(p, _)| (p.trim().to_string(), format!("--set {a}")))
            })
            .collect();
        SourceMap {
            text: text.to_string(),
            spans,
            overrides,
        }
    }

    /// The text as the user wrote it.
    pub fn text(&self) -> &str {
        &self.text
    }

    /// Line `line` (1-based) of the text.
    pub fn line(&self, line: usize) -> Option<String> {
        self.text
            .lines()
            .nth(line.checked_sub(1)?)
            .map(str::to_string)
    }

    /// Byte offset of 1-based `line` and `column` (characters).
    pub fn offset(&self, line: usize, column: usize) -> Option<usize> {
        let mut start = 0;
        for (i, l) in self.text.split_inclusive('\n').enumerate() {
            if i + 1 == line {
                let within: usize = l
                    .chars()
                    .take(column.saturating_sub(1))
                    .map(char::len_utf8)
                    .sum();
                return Some(start + within);
            }
            start += l.len();
        }
        None
    }

    /// The `--set` that wrote `field` (the override of `field` itself or of a parent).
    pub fn override_of(&self, field: &str) -> Option<&str> {
        self.overrides
            .iter()
            .rev()
            .find(|(p, _)| field == p || field.starts_with(&format!("{p}.")))
            .map(|(_, a)| a.as_str())
    }

    /// Where `field` is written (or its nearest written parent).
    pub fn locate(&self, field: &str) -> Option<Location> {
        let mut path = field;
        loop {
            if let Some(s) = self.spans.iter().find(|s| s.path == path) {
                return Some(self.location(s.start, s.end));
            }
            match path.rsplit_once('.') {
                Some((parent, _)) => path = parent,
                None => return None,
            }
        }
    }

    /// The location of byte range `start..end` (the first line of it).
    pub fn location(&self, start: usize, end: usize) -> Location {
        let (line, column) = tree::line_column(&self.text, start);
        let source_line = self.text.lines().nth(line - 1).unwrap_or("").to_string();
        let on_line = self
            .text
            .get(start..end.max(start))
            .map(|t| t.lines().next().unwrap_or("").chars().count())
            .unwrap_or(1);
        Location {
            line,
            column,
            source_line,
            width: on_line.max(1),
        }
    }

    /// The innermost value's path at byte offset `pos` (for errors serde reports by position).
    pub fn path_at(&self, pos: usize) -> Option<&str> {
        self.spans
            .iter()
            .filter(|s| s.start <= pos && pos <= s.end)
            .min_by_key(|s| s.end - s.start)
            .map(|s| s.path.as_str())
    }
}

/// Collects the diagnostics of one file.
pub struct Checker<'a> {
    origin: &'a str,
    map: Option<&'a SourceMap>,
    errors: RefCell<Vec<Diagnostic>>,
    warnings: RefCell<Vec<Diagnostic>>,
}

impl<'a> Checker<'a> {
    pub fn new(origin: &'a str, map: Option<&'a SourceMap>) -> Checker<'a> {
        Checker {
            origin,
            map,
            errors: RefCell::new(Vec::new()),
            warnings: RefCell::new(Vec::new()),
        }
    }

    pub fn origin(&self) -> &str {
        self.origin
    }

    fn diagnostic(
        &self,
        severity: Severity,
        field: &str,
        value: String,
        expected: String,
    ) -> Diagnostic {
        let override_arg = self
            .map
            .and_then(|m| m.override_of(field))
            .map(str::to_string);
        let location = match (&override_arg, self.map) {
            (None, Some(m)) if !field.is_empty() && !field.starts_with('-') => m.locate(field),
            _ => None,
        };
        Diagnostic {
            severity,
            origin: self.origin.to_string(),
            field: field.to_string(),
            value,
            expected,
            location,
            override_arg,
        }
    }

    /// Report `field` = `value` as wrong; always `None`, to end a check with.
    pub fn error<T>(
        &self,
        field: &str,
        value: impl fmt::Display,
        expected: impl Into<String>,
    ) -> Option<T> {
        let d = self.diagnostic(Severity::Error, field, value.to_string(), expected.into());
        self.errors.borrow_mut().push(d);
        None
    }

    /// Report a problem of the file as a whole (no single field).
    pub fn invalid<T>(&self, message: impl Into<String>) -> Option<T> {
        self.error("", "", message)
    }

    /// Record a warning: legal but unusual.
    pub fn warn(&self, field: &str, value: impl fmt::Display, note: impl Into<String>) {
        let d = self.diagnostic(Severity::Warning, field, value.to_string(), note.into());
        self.warnings.borrow_mut().push(d);
    }

    /// Record a note: what was done with what the user wrote (columns a reader ignored).
    pub fn note(&self, field: &str, value: impl fmt::Display, note: impl Into<String>) {
        let d = self.diagnostic(Severity::Note, field, value.to_string(), note.into());
        self.warnings.borrow_mut().push(d);
    }

    /// Take over the warnings of a file checked on its own (a catalogue, a criteria file)
    /// so that they reach the user with this checker's.
    pub fn absorb(&self, warnings: Vec<Diagnostic>) {
        self.warnings.borrow_mut().extend(warnings);
    }

    /// Has anything been reported as an error so far?
    pub fn failed(&self) -> bool {
        !self.errors.borrow().is_empty()
    }

    /// A quantity with a unit, e.g. `"13000 ft"` as a [`Kind::Length`], in SI.
    pub fn quantity(&self, field: &str, text: &str, kind: Kind) -> Option<f64> {
        match parse_quantity(text, kind) {
            Ok(v) => Some(v),
            Err(e) => self.error(field, format!("\"{text}\""), e.to_string()),
        }
    }

    /// A quantity checked against the envelope of `field` (see [`super::envelope`]).
    pub fn measure(&self, field: &str, text: &str, kind: Kind) -> Option<f64> {
        let v = self.quantity(field, text, kind)?;
        self.in_envelope(field, v, &format!("\"{text}\""))
    }

    /// A plain number checked against the envelope of `field`.
    pub fn number(&self, field: &str, v: f64) -> Option<f64> {
        self.in_envelope(field, v, &format_number(v))
    }

    /// A count checked against the envelope of `field`.
    pub fn count(&self, field: &str, n: u64) -> Option<u64> {
        self.in_envelope(field, n as f64, &n.to_string()).map(|_| n)
    }

    /// `v` [SI] against the hard range of `field` (error) and its plausible range (warning).
    /// A field with no envelope entry only has to be finite.
    pub fn in_envelope(&self, field: &str, v: f64, shown: &str) -> Option<f64> {
        let Some(range) = envelope::lookup(field) else {
            if !v.is_finite() {
                return self.error(field, shown, "expected a finite number");
            }
            return Some(v);
        };
        self.in_range(field, v, shown, range)
    }

    /// `v` [SI] against `range`.
    pub fn in_range(&self, field: &str, v: f64, shown: &str, range: &Range) -> Option<f64> {
        if !v.is_finite() || !range.hard_contains(v) {
            return self.error(field, shown, range.outside(v));
        }
        if !range.plausible_contains(v) {
            self.warn(
                field,
                shown,
                format!(
                    "is unusual: the plausible range is {} ({})",
                    range.describe_plausible(),
                    range.source
                ),
            );
        }
        Some(v)
    }

    /// The diagnostics so far; `Err` when any error was reported.
    pub fn finish<T>(self, value: Option<T>) -> Result<(T, Vec<Diagnostic>), Diagnostics> {
        let errors = self.errors.into_inner();
        let warnings = self.warnings.into_inner();
        match value {
            Some(v) if errors.is_empty() => Ok((v, warnings)),
            _ => {
                let errors = if errors.is_empty() {
                    // a value was dropped without a message: say so rather than nothing
                    vec![Diagnostic {
                        severity: Severity::Error,
                        origin: self.origin.to_string(),
                        field: String::new(),
                        value: String::new(),
                        expected: "the study could not be checked (a field was rejected without a message: please report this)".into(),
                        location: None,
                        override_arg: None,
                    }]
                } else {
                    errors
                };
                Err(Diagnostics {
                    origin: self.origin.to_string(),
                    errors,
                    warnings,
                })
            }
        }
    }
}

/// A number as a person would write it back (no trailing `.0` noise for integers).
pub fn format_number(v: f64) -> String {
    if v.is_finite() && v == v.trunc() && v.abs() < 1e15 {
        format!("{}", v as i64)
    } else {
        format!("{v}")
    }
}
