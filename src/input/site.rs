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

use super::columns::{missing_error, place_header, Column, Delimiter, HeaderError, Placed};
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
            delimiter: header.delimiter,
            header_line: header.line,
        };
        row.delimited()?;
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
            unplaced: Vec::new(),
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
/// // a provider's file: `;`, a date and an hour column, units in brackets, extra columns
/// let text = "year;month;day;hour;Hs [m];Tp [s];Tm02 [s];dir [deg]\n\
///             2001;1;1;0;1,3;7,2;5,9;250\n2001;1;1;1;1,4;7,9;6,1;255\n";
/// let h = stickslip::input::site::parse_hindcast(text).unwrap();
/// assert_eq!(h.value.step_s, 3600.0);
/// assert!(h.warnings[0].message.contains("`Tm02 [s]`, `dir [deg]`"));
/// ```
pub fn parse_hindcast(text: &str) -> Result<Parsed<Hindcast>, SiteError> {
    let mut lines = Lines::new(text);
    let header = lines.header(
        "a header naming a time (`time`, `datetime`, `date`, `timestamp`, or `year,month,day,hour`), `hs` and `tp` columns",
    )?;
    let delimiter = header.delimiter;
    let cells: Vec<&str> = header.names.iter().map(String::as_str).collect();
    let placed =
        place_header(&cells, &HINDCAST_COLUMNS, &[false; 9]).map_err(|e| header.placing(e))?;
    let at = |k: usize| placed.found[k].as_ref().map(|f| f.at);
    let hs_c = match &placed.found[H_HS] {
        Some(f) => (f.at, f.scale),
        None => return Err(header.placing(header.missing_column(&placed, &HINDCAST_COLUMNS[H_HS]))),
    };
    let tp_c = match &placed.found[H_TP] {
        Some(f) => (f.at, f.scale),
        None => return Err(header.placing(header.missing_column(&placed, &HINDCAST_COLUMNS[H_TP]))),
    };
    let clock = match (at(H_TIME), at(H_DATE), at(H_YEAR)) {
        (Some(t), Some(d), _) => Clock::DateAndTime(d, t),
        (Some(t), None, _) | (None, Some(t), None) => Clock::Iso(t),
        (None, _, Some(y)) => {
            let parts = [H_MONTH, H_DAY, H_HOUR].map(at);
            if let Some(k) = parts.iter().position(Option::is_none) {
                let name = ["month", "day", "hour"][k];
                return Err(header.placing(HeaderError {
                    at: placed.width,
                    value: header.text.trim().to_string(),
                    expected: format!(
                        "a `{name}` column beside `year`: separate date columns are `year,month,day,hour` (and an optional `minute`)"
                    ),
                    missing: Some(["month", "day", "hour"][k]),
                    unplaced: placed.ignored.iter().map(|(_, t)| t.clone()).collect(),
                }));
            }
            Clock::Parts {
                year: y,
                month: parts[0].unwrap_or(0),
                day: parts[1].unwrap_or(0),
                hour: parts[2].unwrap_or(0),
                minute: at(H_MINUTE),
            }
        }
        (None, _, None) => {
            return Err(header.placing(header.missing_column(&placed, &HINDCAST_COLUMNS[H_TIME])));
        }
    };
    let time_c = clock.first();
    let mut warnings = Vec::new();
    if let Some(n) = placed.note() {
        warnings.push(SiteWarning {
            line: header.line,
            message: n,
        });
    }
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
            delimiter,
            header_line: header.line,
        };
        row.delimited()?;
        let (t, month, raw) = clock.read(&row)?;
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
        let hs = row.number(hs_c.0, "a significant wave height in metres of at least 0")? * hs_c.1;
        if hs < 0.0 {
            return Err(row.error(hs_c.0, "a significant wave height in metres of at least 0"));
        }
        // a calm record (H_s = 0) is allowed; the upper end is the sea's hard range
        row.within(hs_c.0, hs.max(f64::MIN_POSITIVE), HS_FIELD)?;
        let tp = row.number(tp_c.0, "a peak period in seconds greater than 0")? * tp_c.1;
        if tp <= 0.0 {
            return Err(row.error(tp_c.0, "a peak period in seconds greater than 0"));
        }
        row.within(tp_c.0, tp, TP_FIELD)?;
        previous = Some((t, line, raw));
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
            value: fields_text(text, line, time_c, delimiter),
            expected: "at least two rows, to fix the record's step".into(),
            missing: false,
            unplaced: Vec::new(),
        });
    }
    let step = rows
        .windows(2)
        .map(|w| w[1].0 - w[0].0)
        .min()
        .unwrap_or(1)
        .max(1);
    let t0 = rows[0].0;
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
                    value: fields_text(text, line, time_c, delimiter),
                    expected: format!(
                        "a time a whole number of {step} s steps after the previous row (line {pline}); the record's step is its shortest interval"
                    ),
                    missing: false,
                    unplaced: Vec::new(),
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
        unplaced: Vec::new(),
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

/// Read a heave RAO table (module docs), with a single heading or none.
///
/// # Examples
///
/// ```
/// let text = "period_s,heave_rao\n5,0.02\n10,0.15\n20,1.8\n";
/// let rao = stickslip::input::site::parse_rao(text).unwrap().value;
/// assert!((rao.amplitude(15.0) - 0.975).abs() < 1e-12);
/// // by frequency: 2π/10 rad/s is a 10 s wave
/// let text = "omega [rad/s],heave [m/m]\n0.314159265358979,1.8\n0.628318530717959,0.15\n";
/// let rao = stickslip::input::site::parse_rao(text).unwrap().value;
/// assert!((rao.amplitude(10.0) - 0.15).abs() < 1e-9);
/// ```
pub fn parse_rao(text: &str) -> Result<Parsed<Rao>, SiteError> {
    parse_rao_at(text, None)
}

/// Read a heave RAO table for the wave heading `heading` [rad] (module docs): a table with
/// a heading column needs one named when it holds more than one; a heading named for a
/// table without that column is noted and has no effect.
pub fn parse_rao_at(text: &str, heading: Option<f64>) -> Result<Parsed<Rao>, SiteError> {
    let mut lines = Lines::new(text);
    let header = lines.header(
        "a header naming the wave period (`period_s`, `period [s]`) or frequency (`frequency [rad/s]`, `frequency [Hz]`) and the heave ratio (`heave_rao`)",
    )?;
    let delimiter = header.delimiter;
    let cells: Vec<&str> = header.names.iter().map(String::as_str).collect();
    let placed = place_header(&cells, &RAO_COLUMNS, &[false; 4]).map_err(|e| header.placing(e))?;
    let found = |k: usize| {
        placed.found[k]
            .as_ref()
            .map(|f| (f.at, f.scale, f.unit.clone()))
    };
    let (x_c, x_scale, x_unit, by_frequency) = match (found(R_PERIOD), found(R_FREQUENCY)) {
        (Some(_), Some(f)) => {
            return Err(header.error(f.0, "a period or a frequency column, not both"))
        }
        (Some((c, k, u)), None) => (c, k, u, false),
        (None, Some((c, k, u))) => (c, k, u, true),
        (None, None) => {
            return Err(header.placing(header.missing_column(&placed, &RAO_COLUMNS[R_PERIOD])))
        }
    };
    let Some((r_c, ..)) = found(R_RATIO) else {
        return Err(header.placing(header.missing_column(&placed, &RAO_COLUMNS[R_RATIO])));
    };
    let heading_c = found(R_HEADING);
    let mut warnings = Vec::new();
    if let Some(n) = placed.note() {
        warnings.push(SiteWarning {
            line: header.line,
            message: n,
        });
    }
    if heading.is_some() && heading_c.is_none() {
        warnings.push(SiteWarning {
            line: header.line,
            message: "the table has no heading column: the study's `operability.rao_heading` has no effect".into(),
        });
    }
    let names = header.names.clone();
    let x_what = if by_frequency {
        format!("a wave frequency in {x_unit} greater than 0")
    } else {
        format!("a wave period in {x_unit} greater than 0")
    };
    // per heading [rad] (0 without a heading column): its first line, (period [s], ratio)
    // and the previous row's abscissa as written with its line
    let mut tables: Vec<HeadingTable> = Vec::new();
    let mut fields: Vec<&str> = Vec::new();
    while let Some(line) = lines.next_row(&mut fields) {
        let row = Row {
            line,
            fields: &fields,
            names: &names,
            delimiter,
            header_line: header.line,
        };
        row.delimited()?;
        let x = row.number(x_c, &x_what)?;
        if x <= 0.0 {
            return Err(row.error(x_c, &x_what));
        }
        let h = match &heading_c {
            Some((c, scale, _)) => {
                let v = row.number(*c, "a wave heading (an angle)")? * scale;
                v.rem_euclid(2.0 * std::f64::consts::PI)
            }
            None => 0.0,
        };
        let k = match tables.iter().position(|t| angle_close(t.0, h)) {
            Some(k) => k,
            None => {
                tables.push((h, line, Vec::new(), None));
                tables.len() - 1
            }
        };
        if let Some((px, pl)) = tables[k].3 {
            if x <= px {
                let what = if by_frequency { "frequency" } else { "period" };
                let of_heading = if heading_c.is_some() {
                    format!(" of the same heading ({:.1} deg)", h.to_degrees())
                } else {
                    String::new()
                };
                return Err(row.error(
                    x_c,
                    &format!(
                        "a {what} greater than {px} {x_unit} (line {pl}{of_heading}): {what}s must increase strictly"
                    ),
                ));
            }
        }
        let r = row.number(r_c, "a heave ratio (m/m) of at least 0")?;
        if r < 0.0 {
            return Err(row.error(r_c, "a heave ratio (m/m) of at least 0"));
        }
        let period = if by_frequency {
            2.0 * std::f64::consts::PI / (x * x_scale)
        } else {
            x * x_scale
        };
        tables[k].3 = Some((x, line));
        tables[k].2.push((period, r));
    }
    if tables.is_empty() {
        return Err(lines.no_rows(&header));
    }
    let list = |tables: &[HeadingTable]| {
        tables
            .iter()
            .map(|t| crate::input::check::format_number((t.0.to_degrees() * 1e6).round() / 1e6))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let chosen = match (heading, tables.len()) {
        (_, 1) if heading_c.is_none() => 0,
        (None, 1) => 0,
        (None, _) => {
            let (c, ..) = heading_c.clone().unwrap_or((0, 1.0, String::new()));
            return Err(SiteError {
                line: header.line,
                column: c + 1,
                field: names.get(c).cloned().unwrap_or_default(),
                value: String::new(),
                expected: format!(
                    "one heading: the table has {} ({} deg); name the one to use with the study's `operability.rao_heading`, e.g. \"180 deg\"",
                    tables.len(),
                    list(&tables)
                ),
                missing: false,
                unplaced: Vec::new(),
            });
        }
        (Some(h), _) => {
            let wanted = h.rem_euclid(2.0 * std::f64::consts::PI);
            match tables.iter().position(|t| angle_close(t.0, wanted)) {
                Some(k) => k,
                None => {
                    let (c, ..) = heading_c.clone().unwrap_or((0, 1.0, String::new()));
                    return Err(SiteError {
                        line: header.line,
                        column: c + 1,
                        field: names.get(c).cloned().unwrap_or_default(),
                        value: format!("{} deg", crate::input::check::format_number(wanted.to_degrees())),
                        expected: format!(
                            "the heading `operability.rao_heading` names, which the table does not have: its headings are {} deg",
                            list(&tables)
                        ),
                        missing: false,
                        unplaced: Vec::new(),
                    });
                }
            }
        }
    };
    let mut points = std::mem::take(&mut tables[chosen].2);
    if by_frequency {
        points.reverse();
    }
    let rao = Rao::table(points).map_err(|e| SiteError {
        line: header.line,
        column: x_c + 1,
        field: names.get(x_c).cloned().unwrap_or_default(),
        value: String::new(),
        expected: e.to_string(),
        missing: false,
        unplaced: Vec::new(),
    })?;
    Ok(Parsed {
        value: rao,
        warnings,
    })
}

/// One heading's rows of an RAO table: the heading [rad], its first line, its points
/// (period [s], ratio) and the previous row's abscissa as written with its line.
type HeadingTable = (f64, usize, Vec<(f64, f64)>, Option<(f64, usize)>);

/// Two headings [rad, in 0..2π) within a millionth of a degree, across north too.
fn angle_close(a: f64, b: f64) -> bool {
    let d = (a - b).rem_euclid(2.0 * std::f64::consts::PI);
    d.min(2.0 * std::f64::consts::PI - d) < 1e-6f64.to_radians()
}

/// The hindcast's columns (module docs), and their places in [`HINDCAST_COLUMNS`].
const H_TIME: usize = 0;
const H_DATE: usize = 1;
const H_YEAR: usize = 2;
const H_MONTH: usize = 3;
const H_DAY: usize = 4;
const H_HOUR: usize = 5;
const H_MINUTE: usize = 6;
const H_HS: usize = 7;
const H_TP: usize = 8;
const fn plain(key: &'static str, what: &'static str, names: &'static [&'static str]) -> Column {
    Column {
        key,
        what,
        names,
        unit: None,
        unit_required: false,
    }
}
const HINDCAST_COLUMNS: [Column; 9] = [
    plain(
        "time",
        "the time of the sea state, ISO 8601; or `year,month,day,hour` columns",
        &[
            "time",
            "datetime",
            "date_time",
            "timestamp",
            "time_utc",
            "datetime_utc",
            "valid_time",
            "utc",
        ],
    ),
    plain("date", "the date, or the date and time", &["date"]),
    plain("year", "the year", &["year", "yyyy", "yr"]),
    plain("month", "the month 1–12", &["month", "mon"]),
    plain("day", "the day of the month", &["day", "dd"]),
    plain("hour", "the hour 0–23", &["hour", "hh", "hr"]),
    plain("minute", "the minute 0–59", &["minute", "minutes"]),
    Column {
        key: "hs_m",
        what: "the significant wave height",
        names: &[
            "hs",
            "hm0",
            "swh",
            "hsig",
            "significant_wave_height",
            "significant_height",
        ],
        unit: Some((crate::units::Kind::Length, "m")),
        unit_required: false,
    },
    Column {
        key: "tp_s",
        what: "the spectral peak period",
        names: &["tp", "tpeak", "peak_period", "tp_peak", "wave_peak_period"],
        unit: Some((crate::units::Kind::Time, "s")),
        unit_required: false,
    },
];

/// The RAO table's columns (module docs), and their places in [`RAO_COLUMNS`].
const R_PERIOD: usize = 0;
const R_FREQUENCY: usize = 1;
const R_RATIO: usize = 2;
const R_HEADING: usize = 3;
const RAO_COLUMNS: [Column; 4] = [
    Column {
        key: "period_s",
        what: "the wave period",
        names: &["period", "wave_period", "t"],
        unit: Some((crate::units::Kind::Time, "s")),
        unit_required: false,
    },
    Column {
        key: "frequency",
        what: "the wave frequency",
        names: &[
            "frequency",
            "freq",
            "omega",
            "angular_frequency",
            "wave_frequency",
        ],
        unit: Some((crate::units::Kind::RotationalSpeed, "rad/s")),
        unit_required: true,
    },
    Column {
        key: "heave_rao",
        what: "the heave per wave amplitude, m/m",
        names: &[
            "heave_rao",
            "rao",
            "heave",
            "heave_ratio",
            "heave_amplitude",
            "rao_heave",
            "amplitude",
        ],
        unit: None,
        unit_required: false,
    },
    Column {
        key: "heading",
        what: "the wave heading",
        names: &[
            "heading",
            "wave_heading",
            "direction",
            "wave_direction",
            "dir",
            "beta",
        ],
        unit: Some((crate::units::Kind::Angle, "deg")),
        unit_required: false,
    },
];

/// How the hindcast gives its times: one ISO column, a date column and a time column, or
/// the parts in columns of their own (0-based cell positions).
enum Clock {
    Iso(usize),
    DateAndTime(usize, usize),
    Parts {
        year: usize,
        month: usize,
        day: usize,
        hour: usize,
        minute: Option<usize>,
    },
}

impl Clock {
    /// The cell errors about the time point at.
    fn first(&self) -> usize {
        match self {
            Clock::Iso(c) | Clock::DateAndTime(c, _) => *c,
            Clock::Parts { year, .. } => *year,
        }
    }

    /// (seconds since 1970 UTC, UTC month, the time as written) of a row.
    fn read(&self, row: &Row) -> Result<(i64, u8, String), SiteError> {
        match *self {
            Clock::Iso(c) => {
                let raw = row.cell(c)?;
                let (t, m) = parse_time(raw).ok_or_else(|| row.error(c, TIME_EXPECTED))?;
                Ok((t, m, raw.to_string()))
            }
            Clock::DateAndTime(d, t) => {
                let date = row.cell(d)?;
                let time = row.cell(t)?;
                let joined = format!("{date}T{time}");
                let (s, m) = parse_time(&joined).ok_or_else(|| {
                    row.error(
                        t,
                        "a time of day such as 06:00 or 06:00:00 beside a date such as 2001-01-01 (UTC unless an offset is given)",
                    )
                })?;
                Ok((s, m, format!("{date} {time}")))
            }
            Clock::Parts {
                year,
                month,
                day,
                hour,
                minute,
            } => {
                let int = |c: usize, lo: i64, hi: i64, what: &str| -> Result<i64, SiteError> {
                    let v = row.cell(c)?;
                    match v.parse::<i64>() {
                        Ok(n) if (lo..=hi).contains(&n) => Ok(n),
                        _ => Err(row.error(c, &format!("{what} from {lo} to {hi}"))),
                    }
                };
                let y = int(year, 1, 9999, "a year")?;
                let mo = int(month, 1, 12, "a month")?;
                let d = int(day, 1, 31, "a day of the month")?;
                let h = int(hour, 0, 23, "an hour")?;
                let mi = match minute {
                    Some(c) => int(c, 0, 59, "a minute")?,
                    None => 0,
                };
                let text = format!("{y:04}-{mo:02}-{d:02}T{h:02}:{mi:02}");
                let (s, m) = parse_time(&text).ok_or_else(|| {
                    row.error(day, &format!("a day that month has ({text} is no date)"))
                })?;
                Ok((s, m, text))
            }
        }
    }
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
        // an extra column is a note, not an error
        let p = parse_hindcast(
            "time,hs_m,tp_s,dir\n2001-01-01T00:00Z,1,7,270\n2001-01-01T01:00Z,1,7,275\n",
        )
        .unwrap();
        assert_eq!(p.warnings[0].message, "ignored the column `dir` (not used)");
        // no time column: what the reader could not place is named
        let e = err(parse_hindcast("when,hs,tp\n2001-01-01T00:00Z,1,7\n"));
        assert!(e.missing, "{e}");
        assert_eq!(e.field, "time");
        assert!(e.to_string().contains("`when` could not be placed"), "{e}");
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
        let e = err(parse_rao("periode,heave_rao\n5,0.1\n"));
        assert_eq!((e.line, e.field.as_str(), e.missing), (1, "period_s", true));
        assert!(
            e.to_string().contains("`periode` could not be placed"),
            "{e}"
        );
        // a frequency needs its unit
        let e = err(parse_rao("frequency,heave_rao\n0.5,0.1\n"));
        assert_eq!((e.line, e.column, e.value.as_str()), (1, 1, "frequency"));
        assert!(e.expected.contains("[Hz]"), "{e}");
        // a period and a frequency
        let e = err(parse_rao("period_s,frequency [Hz],heave_rao\n5,0.2,0.1\n"));
        assert_eq!((e.line, e.column), (1, 2));
        let e = err(parse_rao(""));
        assert_eq!(e.field, "header");
        let e = err(parse_rao(h));
        assert_eq!(e.field, "rows");
    }

    #[test]
    fn provider_hindcasts() {
        // the same three hours written five ways
        let iso = "time,hs_m,tp_s\n2001-01-01T00:00Z,1.3,7.2\n2001-01-01T01:00Z,1.4,7.9\n2001-01-01T02:00Z,2.6,9.1\n";
        let want = parse_hindcast(iso).unwrap().value;
        for text in [
            "datetime;Hs [m];Tp [s];Tm02 [s]\n2001-01-01 00:00;1,3;7,2;5,6\n2001-01-01 01:00;1,4;7,9;5,8\n2001-01-01 02:00;2,6;9,1;6,9\n",
            "timestamp\ths\ttp\n2001-01-01T00:00:00Z\t1.3\t7.2\n2001-01-01T01:00:00Z\t1.4\t7.9\n2001-01-01T02:00:00Z\t2.6\t9.1\n",
            "year,month,day,hour,hs,tp,wind_speed [m/s]\n2001,1,1,0,1.3,7.2,9\n2001,1,1,1,1.4,7.9,10\n2001,1,1,2,2.6,9.1,12\n",
            "date,time,Hm0 (m),Tp (s)\n2001-01-01,00:00,1.3,7.2\n2001-01-01,01:00,1.4,7.9\n2001-01-01,02:00,2.6,9.1\n",
            "DATE,HS,TP\n2001-01-01 00:00,1.3,7.2\n2001-01-01 01:00,1.4,7.9\n2001-01-01 02:00,2.6,9.1\n",
        ] {
            let got = parse_hindcast(text).unwrap_or_else(|e| panic!("{text:?}: {e}"));
            assert_eq!(got.value, want, "{text:?}");
        }
        // H_s in feet: 4.2651 ft = 1.3 m
        let ft = "time,hs [ft],tp\n2001-01-01T00:00Z,4.26509,7.2\n2001-01-01T01:00Z,4.59318,7.9\n2001-01-01T02:00Z,8.53018,9.1\n";
        assert_eq!(parse_hindcast(ft).unwrap().value.states, want.states);
        // a semicolon file whose rows slipped into commas is a delimiter problem
        let e = err(parse_hindcast("time;hs;tp\n2001-01-01T00:00Z,1.3,7.2\n"));
        assert_eq!((e.line, e.column), (2, 1));
        assert!(
            e.expected.contains("`;` (semicolon)") && e.expected.contains("`,` (comma)"),
            "{e}"
        );
        // date parts: a month out of range, a day the month has not
        let e = err(parse_hindcast(
            "year,month,day,hour,hs,tp\n2001,13,1,0,1,7\n",
        ));
        assert_eq!((e.line, e.column, e.value.as_str()), (2, 2, "13"));
        let e = err(parse_hindcast(
            "year,month,day,hour,hs,tp\n2001,2,30,0,1,7\n",
        ));
        assert_eq!((e.line, e.column), (2, 3));
        let e = err(parse_hindcast("year,month,hour,hs,tp\n2001,2,0,1,7\n"));
        assert_eq!(e.field, "day");
    }

    #[test]
    fn rao_by_frequency_and_heading() {
        // the table of `rao_table` by frequency in Hz and rad/s: f = 1/T, ω = 2π/T
        let by_period = parse_rao("period_s,heave_rao\n5,0.02\n10,0.15\n20,1.8\n30,1.1\n")
            .unwrap()
            .value;
        let hz =
            "frequency [Hz],heave [m/m]\n0.0333333333333333,1.1\n0.05,1.8\n0.1,0.15\n0.2,0.02\n";
        let rad = format!(
            "omega_rad_s,rao\n{},1.1\n{},1.8\n{},0.15\n{},0.02\n",
            2.0 * std::f64::consts::PI / 30.0,
            2.0 * std::f64::consts::PI / 20.0,
            2.0 * std::f64::consts::PI / 10.0,
            2.0 * std::f64::consts::PI / 5.0
        );
        for text in [hz.to_string(), rad] {
            let r = parse_rao(&text).unwrap().value;
            for t in [4.0, 5.0, 7.5, 10.0, 15.0, 25.0, 30.0, 60.0] {
                assert!(
                    (r.amplitude(t) - by_period.amplitude(t)).abs() < 1e-9,
                    "{text}: {t} s"
                );
            }
        }
        // headings: the one the study names
        let text = "heading_deg,period_s,heave_rao\n0,10,0.2\n0,20,1.2\n180,10,0.3\n180,20,1.4\n";
        let at = |h: f64| parse_rao_at(text, Some(h.to_radians()));
        assert!((at(180.0).unwrap().value.amplitude(15.0) - 0.85).abs() < 1e-12);
        assert!((at(0.0).unwrap().value.amplitude(15.0) - 0.7).abs() < 1e-12);
        assert!((at(360.0).unwrap().value.amplitude(15.0) - 0.7).abs() < 1e-12);
        let e = err(at(90.0));
        assert_eq!((e.line, e.column, e.value.as_str()), (1, 1, "90 deg"));
        assert!(e.expected.contains("0, 180 deg"), "{e}");
        let e = err(parse_rao(text));
        assert!(e.expected.contains("operability.rao_heading"), "{e}");
        // a heading for a table without one is a note
        let p = parse_rao_at("period_s,heave_rao\n5,0.1\n", Some(1.0)).unwrap();
        assert!(p.warnings[0].message.contains("no heading column"), "{p:?}");
        // frequencies must increase within a heading
        let e = err(parse_rao("frequency [Hz],heave_rao\n0.1,0.2\n0.05,0.9\n"));
        assert_eq!((e.line, e.column, e.value.as_str()), (3, 1, "0.05"));
        assert!(e.expected.contains("greater than 0.1 Hz (line 2)"), "{e}");
        let e = err(parse_rao("frequency [Hz],heave_rao\n0,0.2\n"));
        assert!(e.expected.contains("greater than 0"), "{e}");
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
