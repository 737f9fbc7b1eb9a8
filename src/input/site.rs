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

use std::collections::BTreeMap;
use std::fmt::Write as _;

pub use crate::domain::sea::Hindcast;
use serde::{Deserialize, Serialize};

use crate::domain::calendar::{civil_from_days, days_from_civil, days_in_month};
use crate::metocean::rao::Rao;
use crate::metocean::scatter::{grid_cell_centre, ScatterCell, ScatterDiagram, ScatterError};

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
}

impl std::fmt::Display for SiteError {
    /// `line 3, column 1: `hs_m` = "-1": expected …`, or for a missing column
    /// `line 1: no `tp_s` column in the header "hs_m,probability"`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.missing {
            write!(
                f,
                "line {}: no `{}` column in the header \"{}\"",
                self.line, self.field, self.value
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
    /// The message with the file in front, one line: `f.csv:3: column 1 (`hs_m`) = "-1":
    /// expected …`, or `f.csv:1: no `tp_s` column in the header "hs_m,probability"`.
    pub fn in_file(&self, file: &str) -> String {
        if self.missing {
            format!(
                "{file}:{}: no `{}` column in the header \"{}\"",
                self.line, self.field, self.value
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

/// Read a scatter diagram (module docs).
///
/// # Examples
///
/// ```
/// let text = "# Hs, Tp, share\nhs_m,tp_s,probability\n1.25,7.5,0.75\n3.25,9.5,0.25\n";
/// let d = stickslip::input::site::parse_scatter(text).unwrap().value;
/// assert_eq!(d.cells().len(), 2);
/// assert_eq!(d.cells()[1].probability, 0.25);
/// ```
pub fn parse_scatter(text: &str) -> Result<Parsed<ScatterDiagram>, SiteError> {
    let mut lines = Lines::new(text);
    let header = lines.header(
        "a header such as `hs_m,tp_s,probability` or `hs_m,tp_s,occurrences` (with an optional `month` column)",
    )?;
    let cols = header.columns(&["hs_m", "tp_s", "probability", "occurrences", "month"])?;
    let hs_c = header.need(cols[0], "hs_m")?;
    let tp_c = header.need(cols[1], "tp_s")?;
    let (w_c, counts) = match (cols[2], cols[3]) {
        (Some(p), None) => (p, false),
        (None, Some(o)) => (o, true),
        (Some(_), Some(o)) => {
            return Err(header.error(
                o,
                "a single weight column: `probability` or `occurrences`, not both",
            ))
        }
        (None, None) => {
            return Err(header.missing(
                "probability` or `occurrences",
                "a `probability` or `occurrences` column",
            ))
        }
    };
    let month_c = cols[4];
    let names = header.names.clone();
    let mut cells: Vec<ScatterCell> = Vec::new();
    let mut cell_lines: Vec<usize> = Vec::new();
    let mut seen: BTreeMap<(u64, u64, u8), usize> = BTreeMap::new();
    let mut fields: Vec<&str> = Vec::new();
    while let Some(line) = lines.next_row(&mut fields) {
        let row = Row {
            line,
            fields: &fields,
            names: &names,
        };
        let hs = row.number(hs_c, "a significant wave height in metres greater than 0")?;
        if hs <= 0.0 {
            return Err(row.error(hs_c, "a significant wave height in metres greater than 0"));
        }
        row.within(hs_c, hs, HS_FIELD)?;
        let tp = row.number(tp_c, "a peak period in seconds greater than 0")?;
        if tp <= 0.0 {
            return Err(row.error(tp_c, "a peak period in seconds greater than 0"));
        }
        row.within(tp_c, tp, TP_FIELD)?;
        let what = if counts {
            "a number of occurrences of at least 0"
        } else {
            "a probability of at least 0"
        };
        let w = row.number(w_c, what)?;
        if w < 0.0 {
            return Err(row.error(w_c, what));
        }
        let month = match month_c {
            Some(c) => Some(row.month(c)?),
            None => None,
        };
        let key = (hs.to_bits(), tp.to_bits(), month.unwrap_or(0));
        if let Some(&first) = seen.get(&key) {
            return Err(row.error(
                hs_c,
                &format!(
                    "each (hs_m, tp_s{}) cell once; this one is already on line {first}",
                    if month.is_some() { ", month" } else { "" }
                ),
            ));
        }
        seen.insert(key, line);
        cells.push(ScatterCell {
            hs_m: hs,
            tp_s: tp,
            probability: w,
            month,
        });
        cell_lines.push(line);
    }
    if cells.is_empty() {
        return Err(lines.no_rows(&header));
    }
    let mut warnings = Vec::new();
    if !counts {
        let mut totals: BTreeMap<u8, f64> = BTreeMap::new();
        for c in &cells {
            *totals.entry(c.month.unwrap_or(0)).or_insert(0.0) += c.probability;
        }
        for (m, t) in totals {
            if t > 0.0 && (t - 1.0).abs() > 1e-3 {
                let mut message = format!("the probabilities add up to {t}");
                if m > 0 {
                    let _ = write!(message, " in month {m}");
                }
                message.push_str("; normalised to 1");
                warnings.push(SiteWarning {
                    line: header.line,
                    message,
                });
            }
        }
    }
    let weight_name = if counts { "occurrences" } else { "probability" };
    let diagram = ScatterDiagram::from_weights(cells).map_err(|e| {
        let last = cell_lines.last().copied().unwrap_or(header.line);
        let (line, field, value, expected) = match &e {
            ScatterError::ZeroTotal(what) => (
                last,
                weight_name,
                "0".to_string(),
                format!("weights that add up to more than zero ({what} adds up to zero)"),
            ),
            other => (last, weight_name, String::new(), other.to_string()),
        };
        SiteError {
            line,
            column: w_c + 1,
            field: field.into(),
            value,
            expected,
            missing: false,
        }
    })?;
    Ok(Parsed {
        value: diagram,
        warnings,
    })
}

/// Read a hindcast time series (module docs).
///
/// # Examples
///
/// ```
/// let text = "time,hs_m,tp_s\n2001-01-01T00:00:00Z,1.3,7.2\n2001-01-01T01:00:00Z,1.4,7.9\n\
///             2001-01-01T03:00:00Z,1.8,8.1\n";
/// let h = stickslip::input::site::parse_hindcast(text).unwrap();
/// assert_eq!(h.value.step_s, 3600.0);
/// assert_eq!(h.value.index, vec![0, 1, 3]);
/// assert_eq!(h.warnings.len(), 1); // the missing 02:00 row
/// ```
pub fn parse_hindcast(text: &str) -> Result<Parsed<Hindcast>, SiteError> {
    let mut lines = Lines::new(text);
    let header = lines.header("a header `time,hs_m,tp_s`")?;
    let cols = header.columns(&["time", "hs_m", "tp_s"])?;
    let time_c = header.need(cols[0], "time")?;
    let hs_c = header.need(cols[1], "hs_m")?;
    let tp_c = header.need(cols[2], "tp_s")?;
    let names = header.names.clone();
    // (time [s], line, hs, tp, month)
    let mut rows: Vec<(i64, usize, f64, f64, u8)> = Vec::new();
    let mut fields: Vec<&str> = Vec::new();
    let mut previous: Option<(i64, usize, String)> = None;
    while let Some(line) = lines.next_row(&mut fields) {
        let row = Row {
            line,
            fields: &fields,
            names: &names,
        };
        let raw = row.cell(time_c)?;
        let (t, month) = parse_time(raw).ok_or_else(|| row.error(time_c, TIME_EXPECTED))?;
        if let Some((pt, pl, ptext)) = &previous {
            if t <= *pt {
                return Err(row.error(
                    time_c,
                    &format!(
                        "a time after {ptext} (line {pl}): times must increase, without repeats"
                    ),
                ));
            }
        }
        let hs = row.number(hs_c, "a significant wave height in metres of at least 0")?;
        if hs < 0.0 {
            return Err(row.error(hs_c, "a significant wave height in metres of at least 0"));
        }
        // a calm record (H_s = 0) is allowed; the upper end is the sea's hard range
        row.within(hs_c, hs.max(f64::MIN_POSITIVE), HS_FIELD)?;
        let tp = row.number(tp_c, "a peak period in seconds greater than 0")?;
        if tp <= 0.0 {
            return Err(row.error(tp_c, "a peak period in seconds greater than 0"));
        }
        row.within(tp_c, tp, TP_FIELD)?;
        previous = Some((t, line, raw.to_string()));
        rows.push((t, line, hs, tp, month));
    }
    if rows.is_empty() {
        return Err(lines.no_rows(&header));
    }
    if rows.len() < 2 {
        let (_, line, ..) = rows[0];
        return Err(SiteError {
            line,
            column: time_c + 1,
            field: "time".into(),
            value: fields_text(text, line, time_c),
            expected: "at least two rows, to fix the record's step".into(),
            missing: false,
        });
    }
    let step = rows
        .windows(2)
        .map(|w| w[1].0 - w[0].0)
        .min()
        .unwrap_or(1)
        .max(1);
    let t0 = rows[0].0;
    let mut warnings = Vec::new();
    let mut states: Vec<(f64, f64)> = Vec::new();
    let mut state_of: BTreeMap<(u64, u64), u32> = BTreeMap::new();
    let mut index = Vec::with_capacity(rows.len());
    let mut state = Vec::with_capacity(rows.len());
    let mut months = Vec::with_capacity(rows.len());
    let mut counts: BTreeMap<(u32, u8), f64> = BTreeMap::new();
    for (k, &(t, line, hs, tp, month)) in rows.iter().enumerate() {
        if k > 0 {
            let (pt, pline, ..) = rows[k - 1];
            let d = t - pt;
            if d % step != 0 {
                return Err(SiteError {
                    line,
                    column: time_c + 1,
                    field: "time".into(),
                    value: fields_text(text, line, time_c),
                    expected: format!(
                        "a time a whole number of {step} s steps after the previous row (line {pline}); the record's step is its shortest interval"
                    ),
                    missing: false,
                });
            }
            if d > step {
                warnings.push(SiteWarning {
                    line,
                    message: format!(
                        "gap: {} missing step(s) of {step} s between line {pline} and line {line}; no weather window spans it",
                        d / step - 1
                    ),
                });
            }
        }
        let (h, p) = grid_cell_centre(hs, tp);
        let key = (h.to_bits(), p.to_bits());
        let next = states.len() as u32;
        let id = *state_of.entry(key).or_insert(next);
        if id == next {
            states.push((h, p));
        }
        index.push(((t - t0) / step) as u64);
        state.push(id);
        months.push(month);
        *counts.entry((id, month)).or_insert(0.0) += 1.0;
    }
    let cells: Vec<ScatterCell> = counts
        .iter()
        .map(|(&(id, month), &n)| {
            let (h, p) = states[id as usize];
            ScatterCell {
                hs_m: h,
                tp_s: p,
                probability: n,
                month: Some(month),
            }
        })
        .collect();
    let scatter = ScatterDiagram::from_weights(cells).map_err(|e| SiteError {
        line: header.line,
        column: 1,
        field: "time".into(),
        value: String::new(),
        expected: e.to_string(),
        missing: false,
    })?;
    Ok(Parsed {
        value: Hindcast {
            start_unix_s: t0,
            step_s: step as f64,
            states,
            index,
            state,
            month: months,
            scatter,
        },
        warnings,
    })
}

/// Read a heave RAO table (module docs).
///
/// # Examples
///
/// ```
/// let text = "period_s,heave_rao\n5,0.02\n10,0.15\n20,1.8\n";
/// let rao = stickslip::input::site::parse_rao(text).unwrap().value;
/// assert!((rao.amplitude(15.0) - 0.975).abs() < 1e-12);
/// ```
pub fn parse_rao(text: &str) -> Result<Parsed<Rao>, SiteError> {
    let mut lines = Lines::new(text);
    let header = lines.header("a header `period_s,heave_rao`")?;
    let cols = header.columns(&["period_s", "heave_rao"])?;
    let p_c = header.need(cols[0], "period_s")?;
    let r_c = header.need(cols[1], "heave_rao")?;
    let names = header.names.clone();
    let mut points: Vec<(f64, f64)> = Vec::new();
    let mut previous: Option<(f64, usize)> = None;
    let mut fields: Vec<&str> = Vec::new();
    while let Some(line) = lines.next_row(&mut fields) {
        let row = Row {
            line,
            fields: &fields,
            names: &names,
        };
        let p = row.number(p_c, "a wave period in seconds greater than 0")?;
        if p <= 0.0 {
            return Err(row.error(p_c, "a wave period in seconds greater than 0"));
        }
        if let Some((pp, pl)) = previous {
            if p <= pp {
                return Err(row.error(
                    p_c,
                    &format!(
                        "a period greater than {pp} s (line {pl}): periods must increase strictly"
                    ),
                ));
            }
        }
        let r = row.number(r_c, "a heave ratio (m/m) of at least 0")?;
        if r < 0.0 {
            return Err(row.error(r_c, "a heave ratio (m/m) of at least 0"));
        }
        previous = Some((p, line));
        points.push((p, r));
    }
    if points.is_empty() {
        return Err(lines.no_rows(&header));
    }
    let rao = Rao::table(points).map_err(|e| SiteError {
        line: header.line,
        column: 1,
        field: "period_s".into(),
        value: String::new(),
        expected: e.to_string(),
        missing: false,
    })?;
    Ok(Parsed {
        value: rao,
        warnings: Vec::new(),
    })
}

/// The envelope rows whose hard ranges bound the sea states of a site file: a significant
/// wave height above 40 m or a peak period outside 1–40 s is no sea (module
/// [`super::envelope`] gives the sources).
const HS_FIELD: &str = "simulation.jonswap.significant_height";
const TP_FIELD: &str = "simulation.jonswap.peak_period";

const TIME_EXPECTED: &str = "an ISO 8601 time such as 2001-01-01T00:00:00Z, 2001-01-01T00:00 or 2001-01-01 00:00 (whole seconds; no zone means UTC)";

/// The header line.
struct Header<'a> {
    line: usize,
    text: &'a str,
    names: Vec<String>,
}

impl Header<'_> {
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
        }
    }
}

/// Lines of a file, skipping blank and `#` lines.
struct Lines<'a> {
    iter: std::iter::Enumerate<std::str::Split<'a, char>>,
    last_line: usize,
}

impl<'a> Lines<'a> {
    fn new(text: &'a str) -> Lines<'a> {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        Lines {
            iter: text.split('\n').enumerate(),
            last_line: 0,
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
            Some((line, text)) => Ok(Header {
                line,
                text,
                names: text.split(',').map(|s| s.trim().to_string()).collect(),
            }),
            None => Err(SiteError {
                line: self.last_line.max(1),
                column: 1,
                field: "header".into(),
                value: String::new(),
                expected: format!("{expected}; the file is empty"),
                missing: false,
            }),
        }
    }

    /// Fill `fields` with the next data row's cells; its line number.
    fn next_row(&mut self, fields: &mut Vec<&'a str>) -> Option<usize> {
        let (line, text) = self.next_content()?;
        fields.clear();
        fields.extend(text.split(',').map(str::trim));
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
        }
    }
}

/// One data row.
struct Row<'r, 'a> {
    line: usize,
    fields: &'r [&'a str],
    names: &'r [String],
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
            }),
        }
    }

    fn number(&self, c: usize, expected: &str) -> Result<f64, SiteError> {
        let v = self.cell(c)?;
        match v.parse::<f64>() {
            Ok(x) if x.is_finite() => Ok(x),
            _ => Err(self.error(c, &format!("{expected} (a finite number)"))),
        }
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
        }
    }
}

/// Cell `c` of line `line` of `text`, for messages after the rows were read.
fn fields_text(text: &str, line: usize, c: usize) -> String {
    text.split('\n')
        .nth(line.saturating_sub(1))
        .and_then(|l| l.split(',').nth(c))
        .map_or(String::new(), |s| s.trim().to_string())
}

/// An ISO 8601 date-time (module docs) → (seconds since 1970-01-01T00:00:00Z, UTC month).
fn parse_time(s: &str) -> Option<(i64, u8)> {
    let b = s.as_bytes();
    let digits = |from: usize, n: usize| -> Option<i64> {
        let part = b.get(from..from + n)?;
        if !part.iter().all(u8::is_ascii_digit) {
            return None;
        }
        Some(
            part.iter()
                .fold(0i64, |acc, &d| acc * 10 + i64::from(d - b'0')),
        )
    };
    let year = digits(0, 4)?;
    if b.get(4) != Some(&b'-') || b.get(7) != Some(&b'-') {
        return None;
    }
    let month = digits(5, 2)?;
    let day = digits(8, 2)?;
    if !matches!(b.get(10), Some(b'T' | b't' | b' ')) {
        return None;
    }
    let hour = digits(11, 2)?;
    if b.get(13) != Some(&b':') {
        return None;
    }
    let minute = digits(14, 2)?;
    let mut k = 16;
    let mut second = 0;
    if b.get(k) == Some(&b':') {
        second = digits(17, 2)?;
        k = 19;
    }
    let offset = match b.get(k) {
        None => 0,
        Some(b'Z' | b'z') if k + 1 == b.len() => 0,
        Some(&sign @ (b'+' | b'-')) => {
            let oh = digits(k + 1, 2)?;
            let om = match b.len() - (k + 3) {
                0 => 0,
                2 => digits(k + 3, 2)?,
                3 if b[k + 3] == b':' => digits(k + 4, 2)?,
                _ => return None,
            };
            if oh > 23 || om > 59 {
                return None;
            }
            let o = oh * 3600 + om * 60;
            if sign == b'+' {
                o
            } else {
                -o
            }
        }
        _ => return None,
    };
    if !(1..=12).contains(&month)
        || day < 1
        || day > days_in_month(year, month)
        || hour > 23
        || minute > 59
        || second > 59
    {
        return None;
    }
    let local = days_from_civil(year, month, day) * 86_400 + hour * 3600 + minute * 60 + second;
    let utc = local - offset;
    let (_, m, _) = civil_from_days(utc.div_euclid(86_400));
    Some((utc, m as u8))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn err<T: std::fmt::Debug>(r: Result<T, SiteError>) -> SiteError {
        match r {
            Err(e) => e,
            Ok(v) => panic!("expected an error, got {v:?}"),
        }
    }

    #[test]
    fn scatter_with_probabilities_comments_and_any_row_order() {
        let text = "\u{feff}# site X\n\n hs_m , tp_s ,probability\r\n3.25,9.5,0.25\r\n# calm\n1.25,7.5,0.75\n";
        let p = parse_scatter(text).unwrap();
        assert!(p.warnings.is_empty());
        let c = p.value.cells();
        assert_eq!(c.len(), 2);
        assert_eq!((c[0].hs_m, c[0].tp_s, c[0].probability), (3.25, 9.5, 0.25));
        assert_eq!((c[1].hs_m, c[1].tp_s, c[1].probability), (1.25, 7.5, 0.75));
        assert!(!p.value.has_months());
    }

    #[test]
    fn scatter_with_occurrences_and_months() {
        // January 30 + 10, July 60: within-month 0.75 / 0.25 / 1, month shares 0.4 / 0.6
        let text = "month,tp_s,hs_m,occurrences\n1,7.5,1.25,30\n1,9.5,3.25,10\n7,7.5,1.25,60\n";
        let p = parse_scatter(text).unwrap();
        assert!(p.warnings.is_empty());
        let d = p.value;
        assert_eq!(d.month_weights(), &[(1, 0.4), (7, 0.6)]);
        assert_eq!(d.cells()[0].probability, 0.75);
        assert_eq!(d.cells()[2].month, Some(7));
    }

    #[test]
    fn scatter_percentages_are_normalised_with_a_warning() {
        let p = parse_scatter("hs_m,tp_s,probability\n1,6,20\n2,8,80\n").unwrap();
        assert_eq!(p.value.cells()[0].probability, 0.2);
        assert_eq!(p.warnings.len(), 1);
        assert!(
            p.warnings[0].message.contains("add up to 100"),
            "{:?}",
            p.warnings
        );
    }

    #[test]
    fn scatter_bad_inputs_name_line_column_value_and_expectation() {
        // negative Hs: line 3, column 1
        let e = err(parse_scatter("hs_m,tp_s,probability\n1,6,0.5\n-1,6,0.5\n"));
        assert_eq!(
            (e.line, e.column, e.field.as_str(), e.value.as_str()),
            (3, 1, "hs_m", "-1")
        );
        assert!(e.expected.contains("greater than 0"), "{e}");
        // a probability that is not a number
        let e = err(parse_scatter("hs_m,tp_s,probability\n1,6,abc\n"));
        assert_eq!(
            (e.line, e.column, e.field.as_str(), e.value.as_str()),
            (2, 3, "probability", "abc")
        );
        assert!(e.expected.contains("finite number"), "{e}");
        // NaN and inf
        let e = err(parse_scatter("hs_m,tp_s,probability\n1,NaN,0.5\n"));
        assert_eq!((e.line, e.column, e.field.as_str()), (2, 2, "tp_s"));
        let e = err(parse_scatter("hs_m,tp_s,probability\ninf,6,0.5\n"));
        assert_eq!((e.line, e.column, e.value.as_str()), (2, 1, "inf"));
        // negative probability
        // beyond the sea's hard range: H_s above 40 m, T_p outside 1–40 s
        let e = err(parse_scatter("hs_m,tp_s,probability\n1,6,0.5\n1e9,6,0.5\n"));
        assert_eq!((e.line, e.column, e.value.as_str()), (3, 1, "1e9"));
        assert!(e.expected.contains("(0, 40] m"), "{e}");
        let e = err(parse_scatter("hs_m,tp_s,probability\n1,0.5,1\n"));
        assert_eq!((e.line, e.column, e.field.as_str()), (2, 2, "tp_s"));
        assert!(e.expected.contains("[1, 40] s"), "{e}");
        let e = err(parse_hindcast(
            "time,hs_m,tp_s\n2001-01-01T00:00Z,41,7\n2001-01-01T01:00Z,1,7\n",
        ));
        assert_eq!((e.line, e.column, e.value.as_str()), (2, 2, "41"));
        let e = err(parse_hindcast(
            "time,hs_m,tp_s\n2001-01-01T00:00Z,0,7\n2001-01-01T01:00Z,1,45\n",
        ));
        assert_eq!((e.line, e.column, e.value.as_str()), (3, 3, "45"));
        let e = err(parse_scatter("hs_m,tp_s,probability\n1,6,-0.1\n"));
        assert_eq!((e.column, e.field.as_str()), (3, "probability"));
        // missing column in the header: named, with no cell to point at
        let e = err(parse_scatter("hs_m,probability\n1,0.5\n"));
        assert_eq!((e.line, e.field.as_str(), e.missing), (1, "tp_s", true));
        assert!(e.expected.contains("`tp_s`"), "{e}");
        assert_eq!(
            e.to_string(),
            "line 1: no `tp_s` column in the header \"hs_m,probability\""
        );
        assert_eq!(
            e.in_file("s.csv"),
            "s.csv:1: no `tp_s` column in the header \"hs_m,probability\""
        );
        // a cell's error keeps its column
        let e = err(parse_scatter("hs_m,tp_s,probability\n-1,6,1\n"));
        assert!(!e.missing);
        assert_eq!(
            e.in_file("s.csv"),
            "s.csv:2: column 1 (`hs_m`) = \"-1\": expected a significant wave height in metres greater than 0"
        );
        // no weight column
        let e = err(parse_scatter("hs_m,tp_s\n1,6\n"));
        assert!(
            e.expected.contains("probability") && e.expected.contains("occurrences"),
            "{e}"
        );
        assert_eq!(
            e.to_string(),
            "line 1: no `probability` or `occurrences` column in the header \"hs_m,tp_s\""
        );
        // both weight columns
        let e = err(parse_scatter(
            "hs_m,tp_s,probability,occurrences\n1,6,0.5,3\n",
        ));
        assert_eq!((e.line, e.column), (1, 4));
        // unknown column
        let e = err(parse_scatter(
            "hs_m,tp_s,probability,direction\n1,6,0.5,270\n",
        ));
        assert_eq!(
            (e.line, e.column, e.field.as_str(), e.value.as_str()),
            (1, 4, "header", "direction")
        );
        assert!(e.expected.contains("`month`"), "{e}");
        // repeated column
        let e = err(parse_scatter("hs_m,tp_s,hs_m,probability\n"));
        assert_eq!((e.line, e.column), (1, 3));
        // a missing cell in a row
        let e = err(parse_scatter("hs_m,tp_s,probability\n1,6\n"));
        assert_eq!(
            (e.line, e.column, e.field.as_str(), e.value.as_str()),
            (2, 3, "probability", "")
        );
        // an extra cell
        let e = err(parse_scatter("hs_m,tp_s,probability\n1,6,0.5,9\n"));
        assert_eq!((e.line, e.column, e.value.as_str()), (2, 4, "9"));
        // an empty cell
        let e = err(parse_scatter("hs_m,tp_s,probability\n1,,0.5\n"));
        assert_eq!((e.line, e.column, e.value.as_str()), (2, 2, ""));
        // months: out of range, not a whole number, missing
        let e = err(parse_scatter("hs_m,tp_s,probability,month\n1,6,1,13\n"));
        assert_eq!(
            (e.line, e.column, e.field.as_str(), e.value.as_str()),
            (2, 4, "month", "13")
        );
        let e = err(parse_scatter("hs_m,tp_s,probability,month\n1,6,1,1.5\n"));
        assert_eq!(e.value, "1.5");
        let e = err(parse_scatter("hs_m,tp_s,probability,month\n1,6,1,\n"));
        assert_eq!((e.column, e.value.as_str()), (4, ""));
        // a repeated cell
        let e = err(parse_scatter(
            "hs_m,tp_s,probability\n1,6,0.5\n2,6,0.2\n1,6,0.3\n",
        ));
        assert_eq!(e.line, 4);
        assert!(e.expected.contains("line 2"), "{e}");
        // all weights zero
        let e = err(parse_scatter("hs_m,tp_s,occurrences\n1,6,0\n2,7,0\n"));
        assert_eq!((e.line, e.column, e.field.as_str()), (3, 3, "occurrences"));
        // empty file, comments only, header only
        let e = err(parse_scatter(""));
        assert_eq!((e.line, e.column, e.field.as_str()), (1, 1, "header"));
        assert!(e.expected.contains("empty"), "{e}");
        let e = err(parse_scatter("# nothing\n\n"));
        assert_eq!(e.field, "header");
        let e = err(parse_scatter("hs_m,tp_s,probability\n# no rows\n"));
        assert_eq!((e.line, e.field.as_str()), (2, "rows"));
        // the message reads as one line naming everything
        let e = err(parse_scatter("hs_m,tp_s,probability\n1,6,abc\n"));
        assert_eq!(
            e.to_string(),
            "line 2, column 3: `probability` = \"abc\": expected a probability of at least 0 (a finite number)"
        );
    }

    #[test]
    fn iso_times() {
        // 2001-01-01T00:00:00Z = 978307200 s (31 years of 365 days + 8 leap days, ×86400)
        assert_eq!(parse_time("2001-01-01T00:00:00Z"), Some((978_307_200, 1)));
        assert_eq!(parse_time("2001-01-01T00:00"), Some((978_307_200, 1)));
        assert_eq!(parse_time("2001-01-01 00:00"), Some((978_307_200, 1)));
        assert_eq!(parse_time("1970-01-01T00:00:00Z"), Some((0, 1)));
        // an offset: 01:00+01:00 is 00:00Z
        assert_eq!(
            parse_time("2001-01-01T01:00:00+01:00"),
            Some((978_307_200, 1))
        );
        // and moves the month: 2001-02-01T00:30+01:00 is 2001-01-31T23:30Z, January
        assert_eq!(parse_time("2001-02-01T00:30+01:00").map(|t| t.1), Some(1));
        // leap day 2000-02-29 exists, 2001-02-29 and 1900-02-29 do not
        assert!(parse_time("2000-02-29T12:00").is_some());
        assert_eq!(parse_time("2001-02-29T12:00"), None);
        assert_eq!(parse_time("1900-02-29T12:00"), None);
        for bad in [
            "2001-13-01T00:00",
            "2001-01-32T00:00",
            "2001-01-01T24:00",
            "2001-01-01T00:60",
            "2001-01-01T00:00:60",
            "2001-1-1T00:00",
            "01-01-2001 00:00",
            "2001-01-01",
            "2001-01-01T00:00Zjunk",
            "2001-01-01T00:00:00.5Z",
            "",
            "2001-01-01T00:00+25:00",
            "２００１-01-01T00:00",
        ] {
            assert_eq!(parse_time(bad), None, "{bad}");
        }
        // the date arithmetic itself is tested in domain::calendar
    }

    #[test]
    fn hindcast_binning_months_gaps_and_record() {
        let text = "time,hs_m,tp_s\n\
                    2001-01-31T22:00:00Z,1.30,7.2\n\
                    2001-01-31T23:00:00Z,1.49,7.99\n\
                    # a missing hour at midnight\n\
                    2001-02-01T01:00:00Z,3.10,10.5\n\
                    2001-02-01T02:00:00Z,0.00,3.0\n";
        let p = parse_hindcast(text).unwrap();
        let h = &p.value;
        assert_eq!(h.step_s, 3600.0);
        assert_eq!(h.start_unix_s, 978_307_200 + 30 * 86_400 + 22 * 3600);
        assert_eq!(h.index, vec![0, 1, 3, 4]);
        assert_eq!(h.month, vec![1, 1, 2, 2]);
        // bins: 1.30 → [1.0, 1.5) centre 1.25, 7.2 → [7, 8) centre 7.5; 1.49/7.99 the same
        // cell; 3.10/10.5 → 3.25/10.5; 0.0/3.0 → 0.25/3.5
        assert_eq!(h.states, vec![(1.25, 7.5), (3.25, 10.5), (0.25, 3.5)]);
        assert_eq!(h.state, vec![0, 0, 1, 2]);
        // the gap is a warning on the row after it
        assert_eq!(p.warnings.len(), 1);
        assert_eq!(p.warnings[0].line, 5);
        assert!(
            p.warnings[0].message.contains("1 missing step"),
            "{:?}",
            p.warnings
        );
        // scatter by month: January one cell (2 rows), February two cells (1 row each)
        let d = &h.scatter;
        assert_eq!(d.month_weights(), &[(1, 0.5), (2, 0.5)]);
        let feb: Vec<_> = d.cells().iter().filter(|c| c.month == Some(2)).collect();
        assert_eq!(feb.len(), 2);
        assert!(feb.iter().all(|c| c.probability == 0.5));
        // the persistence record: cells operable when Hs < 2 m
        let r = h.record(|hs, _| hs < 2.0);
        assert_eq!(r.operable, vec![true, true, false, true]);
        assert_eq!(r.index, h.index);
    }

    #[test]
    fn hindcast_three_hourly_with_an_offset_step() {
        // 3-hourly, the shortest interval fixes the step; 6 h is one gap of one step
        let text =
            "hs_m,tp_s,time\n1,7,2001-01-01 00:00\n1,7,2001-01-01 03:00\n1,7,2001-01-01 09:00\n";
        let p = parse_hindcast(text).unwrap();
        assert_eq!(p.value.step_s, 10_800.0);
        assert_eq!(p.value.index, vec![0, 1, 3]);
        assert_eq!(p.warnings.len(), 1);
    }

    #[test]
    fn hindcast_bad_inputs() {
        let h = "time,hs_m,tp_s\n";
        // time going backwards
        let e = err(parse_hindcast(&format!(
            "{h}2001-01-01T01:00Z,1,7\n2001-01-01T00:00Z,1,7\n"
        )));
        assert_eq!(
            (e.line, e.column, e.field.as_str(), e.value.as_str()),
            (3, 1, "time", "2001-01-01T00:00Z")
        );
        assert!(e.expected.contains("line 2"), "{e}");
        // a repeated time
        let e = err(parse_hindcast(&format!(
            "{h}2001-01-01T00:00Z,1,7\n2001-01-01T00:00Z,1,7\n"
        )));
        assert_eq!(e.line, 3);
        assert!(e.expected.contains("without repeats"), "{e}");
        // a time off the step
        let e = err(parse_hindcast(&format!(
            "{h}2001-01-01T00:00Z,1,7\n2001-01-01T01:00Z,1,7\n2001-01-01T02:30Z,1,7\n"
        )));
        assert_eq!(
            (e.line, e.column, e.value.as_str()),
            (4, 1, "2001-01-01T02:30Z")
        );
        assert!(e.expected.contains("3600 s"), "{e}");
        // not a time
        let e = err(parse_hindcast(&format!("{h}yesterday,1,7\n")));
        assert_eq!((e.line, e.column, e.value.as_str()), (2, 1, "yesterday"));
        assert!(e.expected.contains("ISO 8601"), "{e}");
        // negative Hs, NaN Tp, zero Tp
        let e = err(parse_hindcast(&format!("{h}2001-01-01T00:00Z,-0.5,7\n")));
        assert_eq!(
            (e.line, e.column, e.field.as_str(), e.value.as_str()),
            (2, 2, "hs_m", "-0.5")
        );
        let e = err(parse_hindcast(&format!("{h}2001-01-01T00:00Z,1,nan\n")));
        assert_eq!((e.column, e.field.as_str()), (3, "tp_s"));
        let e = err(parse_hindcast(&format!("{h}2001-01-01T00:00Z,1,0\n")));
        assert_eq!((e.column, e.value.as_str()), (3, "0"));
        // one row cannot fix a step
        let e = err(parse_hindcast(&format!("{h}2001-01-01T00:00Z,1,7\n")));
        assert_eq!((e.line, e.column), (2, 1));
        assert!(e.expected.contains("two rows"), "{e}");
        // header problems
        let e = err(parse_hindcast("time,hs_m\n2001-01-01T00:00Z,1\n"));
        assert_eq!((e.line, e.field.as_str(), e.missing), (1, "tp_s", true));
        let e = err(parse_hindcast("time,hs_m,tp_s,dir\n"));
        assert_eq!((e.column, e.value.as_str()), (4, "dir"));
        let e = err(parse_hindcast(""));
        assert_eq!(e.field, "header");
        let e = err(parse_hindcast(h));
        assert_eq!(e.field, "rows");
    }

    #[test]
    fn rao_table() {
        let p = parse_rao("# semi\nperiod_s,heave_rao\n5,0.02\n10,0.15\n20,1.8\n30,1.1\n").unwrap();
        assert!(!p.value.is_idealisation());
        // 25 s: halfway from 1.8 to 1.1 = 1.45
        assert!((p.value.amplitude(25.0) - 1.45).abs() < 1e-12);
        assert_eq!(p.value.amplitude(100.0), 1.1);
        // column order is free
        let q = parse_rao("heave_rao,period_s\n0.02,5\n0.15,10\n").unwrap();
        assert!((q.value.amplitude(7.5) - 0.085).abs() < 1e-12);
    }

    #[test]
    fn rao_bad_inputs() {
        let h = "period_s,heave_rao\n";
        // out of order
        let e = err(parse_rao(&format!("{h}5,0.1\n10,0.2\n8,0.3\n")));
        assert_eq!(
            (e.line, e.column, e.field.as_str(), e.value.as_str()),
            (4, 1, "period_s", "8")
        );
        assert!(e.expected.contains("greater than 10 s (line 3)"), "{e}");
        // repeated period
        let e = err(parse_rao(&format!("{h}5,0.1\n5,0.2\n")));
        assert_eq!(e.line, 3);
        // negative ratio, zero period, not a number
        let e = err(parse_rao(&format!("{h}5,-0.1\n")));
        assert_eq!(
            (e.column, e.field.as_str(), e.value.as_str()),
            (2, "heave_rao", "-0.1")
        );
        let e = err(parse_rao(&format!("{h}0,0.1\n")));
        assert_eq!((e.column, e.value.as_str()), (1, "0"));
        let e = err(parse_rao(&format!("{h}5,x\n")));
        assert_eq!(e.value, "x");
        let e = err(parse_rao(&format!("{h}5,inf\n")));
        assert_eq!(e.value, "inf");
        // header
        let e = err(parse_rao("period,heave_rao\n5,0.1\n"));
        assert_eq!((e.line, e.column, e.value.as_str()), (1, 1, "period"));
        let e = err(parse_rao(""));
        assert_eq!(e.field, "header");
        let e = err(parse_rao(h));
        assert_eq!(e.field, "rows");
    }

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
