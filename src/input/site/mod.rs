//! Site files (CSV): a scatter diagram, a hindcast time series, a heave RAO table.
//!
//! Common rules: the first line that is neither blank nor a `#` comment is the header;
//! header names are matched after trimming whitespace, in any order, each once, and a name
//! the format does not know is an error; blank and `#` lines are skipped everywhere; cells
//! are separated by commas and trimmed; numbers must be finite (`NaN`, `inf` are errors).
//! Every error names the 1-based line and column (the cell's position in its row) of the
//! offending cell, the column's name, the value and what was expected; the caller adds the
//! file name. The parsers take text, not files, and never panic on any input.
//!
//! * Scatter: `hs_m,tp_s,probability` or `hs_m,tp_s,occurrences`, optionally `month`
//!   (1–12); rows in any order, each (H_s, T_p[, month]) once. Probabilities (or counts) are
//!   normalised per month where months are given, over the file otherwise; probabilities that
//!   do not add up to 1 (within 0.1 %) are normalised with a warning.
//! * Hindcast: `time,hs_m,tp_s`, times in ISO 8601 (`2001-01-01T00:00:00Z`,
//!   `2001-01-01T00:00`, `2001-01-01 00:00`, an offset `+01:00` is applied; no zone means
//!   UTC), strictly increasing, whole seconds. The step is the shortest interval between
//!   rows; every interval must be a whole number of steps, and one of more than one step is
//!   a gap, reported as a warning (no weather window spans it). Each row is binned to the
//!   cell of the Kvitebjørn grid it falls in (H_s cells [k·0.5, (k+1)·0.5) m, T_p cells
//!   [j, j+1) s, each represented by its centre; T_p below 2 s or above 26 s makes cells
//!   that grid does not have), giving the scatter diagram by month (its UTC calendar month)
//!   and the step-by-step record for persistence.
//! * RAO: `period_s,heave_rao`, periods > 0 strictly increasing, ratios ≥ 0.

pub use crate::domain::sea::Hindcast;
use serde::{Deserialize, Serialize};

use super::columns::{missing_error, Column, Delimiter, HeaderError, Placed};

mod hindcast;
mod rao;
mod scatter;

pub use hindcast::parse_hindcast;
pub use rao::{parse_rao, parse_rao_at};
pub use scatter::parse_scatter;

/// A bad cell in a site file, or a column the header lacks.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq, thiserror::Error)]
pub struct SiteError {
    /// 1-based line
    pub line: usize,
    /// 1-based position of the cell in its row (for a missing column: one past the header's
    /// last, where it would go)
    pub column: usize,
    /// the column's name (or `header`, `rows`); for a missing column, the missing one's name
    pub field: String,
    /// the cell as written (for a missing column: the header line)
    pub value: String,
    pub expected: String,
    /// the header has no column `field`: there is no cell to point at
    #[serde(default)]
    pub missing: bool,
    /// for a missing column: the header's cells no column took, as written
    #[serde(default)]
    pub unplaced: Vec<String>,
}

impl std::fmt::Display for SiteError {
    /// `line 3, column 1: `hs_m` = "-1": expected …`, or for a missing column
    /// `line 1: no `tp_s` column in the header "hs_m,probability"`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.missing {
            write!(
                f,
                "line {}: no `{}` column in the header \"{}\"{}",
                self.line,
                self.field,
                self.value,
                self.unplaced_note()
            )
        } else {
            write!(
                f,
                "line {}, column {}: `{}` = \"{}\": expected {}",
                self.line, self.column, self.field, self.value, self.expected
            )
        }
    }
}

impl SiteError {
    /// For a missing column: which of the header's cells could not be placed.
    fn unplaced_note(&self) -> String {
        if self.unplaced.is_empty() {
            return String::new();
        }
        let cells: Vec<String> = self.unplaced.iter().map(|c| format!("`{c}`")).collect();
        format!(
            " ({} could not be placed: {})",
            cells.join(", "),
            self.expected
        )
    }

    /// The message with the file in front, one line: `f.csv:3: column 1 (`hs_m`) = "-1":
    /// expected …`, or `f.csv:1: no `tp_s` column in the header "hs_m,probability"`.
    pub fn in_file(&self, file: &str) -> String {
        if self.missing {
            format!(
                "{file}:{}: no `{}` column in the header \"{}\"{}",
                self.line,
                self.field,
                self.value,
                self.unplaced_note()
            )
        } else {
            format!(
                "{file}:{}: column {} (`{}`) = \"{}\": expected {}",
                self.line, self.column, self.field, self.value, self.expected
            )
        }
    }
}

/// Something the reader accepted but the user should know.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
pub struct SiteWarning {
    /// 1-based line
    pub line: usize,
    pub message: String,
}

/// A parsed file and its warnings.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
pub struct Parsed<T> {
    pub value: T,
    pub warnings: Vec<SiteWarning>,
}

/// The envelope rows whose hard ranges bound the sea states of a site file: a significant
/// wave height above 40 m or a peak period outside 1–40 s is no sea (module
/// [`super::envelope`] gives the sources).
const HS_FIELD: &str = "simulation.jonswap.significant_height";
const TP_FIELD: &str = "simulation.jonswap.peak_period";

/// A column without a unit, by its key, its meaning and the names tools write it as.
const fn plain(key: &'static str, what: &'static str, names: &'static [&'static str]) -> Column {
    Column {
        key,
        what,
        names,
        unit: None,
        unit_required: false,
    }
}

/// The header line.
struct Header<'a> {
    line: usize,
    text: &'a str,
    names: Vec<String>,
    delimiter: Delimiter,
}

impl Header<'_> {
    /// A header that [`place_header`] could not read, as a site error.
    fn placing(&self, e: HeaderError) -> SiteError {
        match e.missing {
            Some(key) => SiteError {
                line: self.line,
                column: self.names.len() + 1,
                field: key.into(),
                value: self.text.trim().to_string(),
                expected: e.expected,
                missing: true,
                unplaced: e.unplaced,
            },
            None => SiteError {
                line: self.line,
                column: e.at + 1,
                field: "header".into(),
                value: e.value,
                expected: e.expected,
                missing: false,
                unplaced: Vec::new(),
            },
        }
    }

    /// The error for column `column` missing from the header that gave `placed`.
    fn missing_column(&self, placed: &Placed, column: &Column) -> HeaderError {
        let cells: Vec<&str> = self.names.iter().map(String::as_str).collect();
        missing_error(&cells, column, &placed.ignored)
    }

    /// Position of each of `known` in the header (None if absent); unknown or repeated
    /// names are errors.
    fn columns(&self, known: &[&str]) -> Result<Vec<Option<usize>>, SiteError> {
        let mut at = vec![None; known.len()];
        for (c, name) in self.names.iter().enumerate() {
            match known.iter().position(|k| k == name) {
                Some(k) => {
                    if at[k].is_some() {
                        return Err(self.error(c, "each column name once"));
                    }
                    at[k] = Some(c);
                }
                None => {
                    let list = known
                        .iter()
                        .map(|k| format!("`{k}`"))
                        .collect::<Vec<_>>()
                        .join(", ");
                    return Err(self.error(c, &format!("a column name out of {list}")));
                }
            }
        }
        Ok(at)
    }

    /// The position of a required column found by [`Header::columns`].
    fn need(&self, at: Option<usize>, name: &str) -> Result<usize, SiteError> {
        at.ok_or_else(|| self.missing(name, &format!("a `{name}` column")))
    }

    fn error(&self, column: usize, expected: &str) -> SiteError {
        SiteError {
            line: self.line,
            column: column + 1,
            field: "header".into(),
            value: self.names.get(column).cloned().unwrap_or_default(),
            expected: expected.into(),
            missing: false,
            unplaced: Vec::new(),
        }
    }

    /// The header lacks the column `name` (for one of several: `a` or `b`, as it reads
    /// between backticks); `expected` says what would do.
    fn missing(&self, name: &str, expected: &str) -> SiteError {
        SiteError {
            line: self.line,
            column: self.names.len() + 1,
            field: name.into(),
            value: self.text.trim().to_string(),
            expected: expected.into(),
            missing: true,
            unplaced: Vec::new(),
        }
    }
}

/// Lines of a file, skipping blank and `#` lines.
struct Lines<'a> {
    iter: std::iter::Enumerate<std::str::Split<'a, char>>,
    last_line: usize,
    /// the header's delimiter, once the header is read
    delimiter: Delimiter,
}

impl<'a> Lines<'a> {
    fn new(text: &'a str) -> Lines<'a> {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        Lines {
            iter: text.split('\n').enumerate(),
            last_line: 0,
            delimiter: Delimiter::Comma,
        }
    }

    /// The next line with content: (1-based number, text without the line ending).
    fn next_content(&mut self) -> Option<(usize, &'a str)> {
        for (k, raw) in self.iter.by_ref() {
            let line = raw.strip_suffix('\r').unwrap_or(raw);
            self.last_line = k + 1;
            let t = line.trim();
            if t.is_empty() || t.starts_with('#') {
                continue;
            }
            return Some((k + 1, line));
        }
        None
    }

    fn header(&mut self, expected: &str) -> Result<Header<'a>, SiteError> {
        match self.next_content() {
            Some((line, text)) => {
                let delimiter = Delimiter::detect(text);
                self.delimiter = delimiter;
                Ok(Header {
                    line,
                    text,
                    names: delimiter
                        .split(text)
                        .iter()
                        .map(|s| s.to_string())
                        .collect(),
                    delimiter,
                })
            }
            None => Err(SiteError {
                line: self.last_line.max(1),
                column: 1,
                field: "header".into(),
                value: String::new(),
                expected: format!("{expected}; the file is empty"),
                missing: false,
                unplaced: Vec::new(),
            }),
        }
    }

    /// Fill `fields` with the next data row's cells; its line number.
    fn next_row(&mut self, fields: &mut Vec<&'a str>) -> Option<usize> {
        let (line, text) = self.next_content()?;
        fields.clear();
        fields.extend(text.split(self.delimiter.char()).map(str::trim));
        Some(line)
    }

    /// No data rows: reported on the line after the header, where they should begin.
    fn no_rows(&self, header: &Header) -> SiteError {
        SiteError {
            line: header.line + 1,
            column: 1,
            field: "rows".into(),
            value: String::new(),
            expected: "at least one data row after the header".into(),
            missing: false,
            unplaced: Vec::new(),
        }
    }
}

/// One data row.
struct Row<'r, 'a> {
    line: usize,
    fields: &'r [&'a str],
    names: &'r [String],
    delimiter: Delimiter,
    header_line: usize,
}

impl<'a> Row<'_, 'a> {
    /// The cell of column `c`; a short or long row is an error.
    fn cell(&self, c: usize) -> Result<&'a str, SiteError> {
        let n = self.names.len();
        if self.fields.len() > n {
            return Err(SiteError {
                line: self.line,
                column: n + 1,
                field: "(no column)".into(),
                value: self.fields[n].to_string(),
                expected: format!("{n} cells, as many as the header has"),
                missing: false,
                unplaced: Vec::new(),
            });
        }
        match self.fields.get(c) {
            Some(v) => Ok(v),
            None => Err(SiteError {
                line: self.line,
                column: self.fields.len() + 1,
                field: self.names.get(c).cloned().unwrap_or_default(),
                value: String::new(),
                expected: format!(
                    "a value for `{}` ({n} cells, as many as the header has)",
                    self.names.get(c).map_or("", String::as_str)
                ),
                missing: false,
                unplaced: Vec::new(),
            }),
        }
    }

    fn number(&self, c: usize, expected: &str) -> Result<f64, SiteError> {
        let v = self.cell(c)?;
        match self.delimiter.number(v) {
            Some(x) => Ok(x),
            None => Err(self.error(c, &format!("{expected} (a finite number)"))),
        }
    }

    /// A row of one cell where the header has several, separated by another delimiter
    /// than the header's, is a delimiter problem and said so.
    fn delimited(&self) -> Result<(), SiteError> {
        if self.fields.len() == 1 && self.names.len() > 1 {
            if let Some(other) = self.delimiter.other_in(self.fields[0]) {
                return Err(self.error(
                    0,
                    &format!(
                        "cells separated by {} as in the header (line {}); this row uses {}",
                        self.delimiter.name(),
                        self.header_line,
                        other.name()
                    ),
                ));
            }
        }
        Ok(())
    }

    /// `v` [SI] of column `c` inside the hard range of the envelope's `field`.
    fn within(&self, c: usize, v: f64, field: &str) -> Result<f64, SiteError> {
        match super::envelope::lookup(field) {
            Some(r) if !r.hard_contains(v) => {
                Err(self.error(c, &format!("{} ({})", r.describe_hard(), r.source)))
            }
            _ => Ok(v),
        }
    }

    fn month(&self, c: usize) -> Result<u8, SiteError> {
        let v = self.cell(c)?;
        match v.parse::<u8>() {
            Ok(m) if (1..=12).contains(&m) => Ok(m),
            _ => Err(self.error(c, "a month number from 1 to 12")),
        }
    }

    fn error(&self, c: usize, expected: &str) -> SiteError {
        SiteError {
            line: self.line,
            column: c + 1,
            field: self.names.get(c).cloned().unwrap_or_default(),
            value: self.fields.get(c).map_or(String::new(), |s| s.to_string()),
            expected: expected.into(),
            missing: false,
            unplaced: Vec::new(),
        }
    }
}

/// Cell `c` of line `line` of `text`, for messages after the rows were read.
fn fields_text(text: &str, line: usize, c: usize, delimiter: Delimiter) -> String {
    text.split('\n')
        .nth(line.saturating_sub(1))
        .and_then(|l| l.split(delimiter.char()).nth(c))
        .map_or(String::new(), |s| s.trim().to_string())
}

/// The error of a parse that should fail (the tests of every format).
#[cfg(test)]
fn err<T: std::fmt::Debug>(r: Result<T, SiteError>) -> SiteError {
    match r {
        Err(e) => e,
        Ok(v) => panic!("expected an error, got {v:?}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(300))]
        #[test]
        fn parsers_never_panic(text in "\\PC*") {
            let _ = parse_scatter(&text);
            let _ = parse_hindcast(&text);
            let _ = parse_rao(&text);
        }

        #[test]
        fn parsers_never_panic_on_csv_like_input(
            header in proptest::sample::select(vec![
                "hs_m,tp_s,probability", "hs_m,tp_s,occurrences,month", "time,hs_m,tp_s",
                "period_s,heave_rao",
            ]),
            rows in proptest::collection::vec("[-0-9.eE:TZ+ ,a-z#]{0,40}", 0..8),
        ) {
            let text = format!("{header}\n{}", rows.join("\n"));
            let _ = parse_scatter(&text);
            let _ = parse_hindcast(&text);
            let _ = parse_rao(&text);
        }
    }
}
