//! A hindcast time series: `time,hs_m,tp_s` or a provider's columns, binned to the
//! Kvitebjørn grid by month (the rules in the parent module's docs).

use std::collections::BTreeMap;

use crate::domain::calendar::{civil_from_days, days_from_civil, days_in_month};
use crate::input::columns::{place_header, Column, HeaderError};
use crate::metocean::scatter::{grid_cell_centre, ScatterCell, ScatterDiagram};

use super::*;

/// Read a hindcast time series (the `input::site` module docs).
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

/// The hindcast's columns (the `input::site` module docs), and their places in
/// [`HINDCAST_COLUMNS`].
const H_TIME: usize = 0;
const H_DATE: usize = 1;
const H_YEAR: usize = 2;
const H_MONTH: usize = 3;
const H_DAY: usize = 4;
const H_HOUR: usize = 5;
const H_MINUTE: usize = 6;
const H_HS: usize = 7;
const H_TP: usize = 8;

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

const TIME_EXPECTED: &str = "an ISO 8601 time such as 2001-01-01T00:00:00Z, 2001-01-01T00:00 or 2001-01-01 00:00 (whole seconds; no zone means UTC)";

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

/// An ISO 8601 date-time (the `input::site` module docs) → (seconds since
/// 1970-01-01T00:00:00Z, UTC month).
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
    use crate::input::site::err;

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
}
