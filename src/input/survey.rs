//! Directional survey CSV, as planning tools export it: a header that names the measured
//! depth, inclination and azimuth columns in any order — `md,inc,azi`, `MD (m),Incl (deg),
//! Azim (deg),TVD (m)`, `md [ft]`, `Measured Depth [ft]`, `inc_rad` — with units in
//! brackets, parentheses or after an underscore (defaults m, deg, deg), cells separated by
//! `,`, `;` or tabs (the header's decides, [`super::columns`]). Other columns (TVD, N/S,
//! E/W, DLS, tool face) are ignored and named in a note. Blank lines and lines starting
//! with `#` are skipped, a byte-order mark and `\r\n` line ends are accepted.
//!
//! Every row has a finite number in each of the three columns; measured depths are at least
//! 0, increase strictly and stay within the hard range of `well.total_depth`; inclinations
//! are 0–180°; azimuths are any finite angle (359° and −1° are the same direction, and an
//! azimuth on a vertical station means nothing). An error names the 1-based line and column
//! (the cell's position in its row) of the offending cell, the column, the value as written
//! and what was expected; the caller adds the file name ([`SurveyError::at`]). The reader
//! takes text, not a file, and never panics.

use crate::domain::well::Station;
use crate::units::Kind;

use super::columns::{place_header, Column, Delimiter};
use super::envelope;
use super::site::SiteWarning;

/// A bad cell (or header) in a survey file.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("line {line}, column {column}: {}", self.what())]
pub struct SurveyError {
    /// 1-based line
    pub line: usize,
    /// 1-based position of the cell in its row
    pub column: usize,
    /// the column's name (`md`, `inc`, `azi`), or `header`, or `rows`
    pub field: String,
    /// the cell as written (empty for a missing one)
    pub value: String,
    pub expected: String,
}

impl SurveyError {
    /// The message with the file in front, as compilers write it: `file:line:column: …`.
    pub fn at(&self, file: &str) -> String {
        format!("{file}:{}:{}: {}", self.line, self.column, self.what())
    }

    fn what(&self) -> String {
        if self.value.is_empty() {
            format!("`{}`: expected {}", self.field, self.expected)
        } else {
            format!(
                "`{}` = \"{}\": expected {}",
                self.field, self.value, self.expected
            )
        }
    }
}

const HEADER: &str = "a header naming `md`, `inc` and `azi` (e.g. `MD (m),Incl (deg),Azim (deg)` or `md [ft],inc,azi`)";

/// The survey's columns: measured depth, inclination, azimuth (module docs).
const COLUMNS: [Column; 3] = [
    Column {
        key: "md",
        what: "measured depth",
        names: &["md", "measured_depth", "depth_md", "mdepth"],
        unit: Some((Kind::Length, "m")),
        unit_required: false,
    },
    Column {
        key: "inc",
        what: "inclination",
        names: &["inc", "incl", "inclination", "inclin"],
        unit: Some((Kind::Angle, "deg")),
        unit_required: false,
    },
    Column {
        key: "azi",
        what: "azimuth",
        names: &[
            "azi",
            "azim",
            "azimuth",
            "az",
            "azimuth_grid",
            "azimuth_true",
        ],
        unit: Some((Kind::Angle, "deg")),
        unit_required: false,
    },
];

/// Parse survey text into stations in SI (m, rad) (module docs). A survey that starts below
/// the surface gets a vertical station at MD 0 prepended.
///
/// # Examples
///
/// ```
/// let s = stickslip::input::survey::parse_survey("md [ft],inc,azi\n0,0,0\n1000,10,45\n").unwrap();
/// assert!((s[1].md - 304.8).abs() < 1e-9);
/// let e = stickslip::input::survey::parse_survey("md,inc,azi\n0,0,0\n100,190,0\n").unwrap_err();
/// assert_eq!((e.line, e.column, e.value.as_str()), (3, 2, "190"));
/// assert!(e.at("x.csv").starts_with("x.csv:3:2: `inc` = \"190\""));
/// ```
pub fn parse_survey(text: &str) -> Result<Vec<Station>, SurveyError> {
    parse_survey_noted(text).map(|(s, _)| s)
}

/// [`parse_survey`] with its notes: the columns it ignored (`TVD (m)`, `DLS`), by line.
pub fn parse_survey_noted(text: &str) -> Result<(Vec<Station>, Vec<SiteWarning>), SurveyError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let last_line = text.lines().count().max(1);
    let mut lines = text
        .split('\n')
        .map(|l| l.strip_suffix('\r').unwrap_or(l))
        .enumerate()
        .map(|(k, l)| (k + 1, l))
        .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'));
    let Some((header_line, header)) = lines.next() else {
        return Err(SurveyError {
            line: last_line.max(1),
            column: 1,
            field: "header".into(),
            value: String::new(),
            expected: format!("{HEADER} and stations; the file is empty"),
        });
    };
    let delimiter = Delimiter::detect(header);
    let cells = delimiter.split(header);
    let placed = place_header(&cells, &COLUMNS, &[true, true, true]).map_err(|e| SurveyError {
        line: header_line,
        column: e.at + 1,
        field: "header".into(),
        value: e.value,
        expected: match e.missing {
            Some(_) => format!("{}: {HEADER}", e.expected),
            None => e.expected,
        },
    })?;
    let mut notes = Vec::new();
    if let Some(n) = placed.note() {
        notes.push(SiteWarning {
            line: header_line,
            message: n,
        });
    }
    // (position in the row, SI scale) of md, inc, azi
    let col: Vec<(usize, f64)> = placed
        .found
        .iter()
        .map(|f| f.as_ref().map_or((0, 1.0), |f| (f.at, f.scale)))
        .collect();
    let width = placed.width;
    let names_of = |c: usize| -> &'static str {
        col.iter()
            .position(|&(at, _)| at == c)
            .map_or("(no column)", |k| COLUMNS[k].key)
    };
    let listed: Vec<String> = cells
        .iter()
        .map(|c| c.trim_matches('"').to_string())
        .collect();
    let md_range = envelope::lookup("well.total_depth");
    let mut stations: Vec<Station> = Vec::new();
    let mut previous_line = 0;
    for (line, row) in lines {
        let cells: Vec<&str> = delimiter.split(row);
        let error = |c: usize, expected: String| SurveyError {
            line,
            column: c + 1,
            field: names_of(c).into(),
            value: cells.get(c).map_or(String::new(), |s| s.to_string()),
            expected,
        };
        if cells.len() == 1 && width > 1 {
            if let Some(other) = delimiter.other_in(row) {
                return Err(error(
                    0,
                    format!(
                        "cells separated by {} as in the header (line {header_line}); this row uses {}",
                        delimiter.name(),
                        other.name()
                    ),
                ));
            }
        }
        if cells.len() > width {
            return Err(error(
                width,
                format!(
                    "{width} cells ({}), as many as the header has",
                    listed.join(", ")
                ),
            ));
        }
        let mut parsed = [0.0; 3];
        for (k, &(c, scale)) in col.iter().enumerate() {
            let Some(v) = cells.get(c) else {
                return Err(error(
                    cells.len(),
                    format!(
                        "a value for `{}` ({width} cells: {}, as many as the header has)",
                        COLUMNS[k].key,
                        listed.join(", ")
                    ),
                ));
            };
            match delimiter.number(v) {
                Some(x) => parsed[k] = x * scale,
                None => return Err(error(c, "a finite number".into())),
            }
        }
        let [md, inc, azimuth] = parsed;
        if md < 0.0 {
            return Err(error(col[0].0, "a measured depth of at least 0".into()));
        }
        if let Some(r) = md_range {
            if !r.hard_contains(md.max(f64::MIN_POSITIVE)) {
                return Err(error(
                    col[0].0,
                    format!(
                        "a measured depth within the hard range of `well.total_depth`, {}",
                        r.describe_hard()
                    ),
                ));
            }
        }
        if !(0.0..=std::f64::consts::PI * (1.0 + 1e-12)).contains(&inc) {
            return Err(error(col[1].0, "an inclination from 0 to 180 deg".into()));
        }
        if let Some(prev) = stations.last() {
            if md <= prev.md {
                return Err(error(
                    col[0].0,
                    format!(
                        "a measured depth greater than the previous station's ({:.3} m, line {previous_line}): depths must increase strictly",
                        prev.md
                    ),
                ));
            }
        }
        previous_line = line;
        stations.push(Station {
            md,
            inclination: inc.min(std::f64::consts::PI),
            azimuth,
        });
    }
    let stations = finish(stations, header_line, previous_line)?;
    Ok((stations, notes))
}

/// The stations of a survey read in order: at least one, a vertical station at MD 0 put in
/// front of a survey that starts below the surface, and more than the surface alone.
/// `header_line` and `last_line` place the errors.
pub fn finish(
    mut stations: Vec<Station>,
    header_line: usize,
    last_line: usize,
) -> Result<Vec<Station>, SurveyError> {
    if stations.is_empty() {
        return Err(SurveyError {
            line: header_line + 1,
            column: 1,
            field: "rows".into(),
            value: String::new(),
            expected: "at least one station after the header".into(),
        });
    }
    if stations[0].md > 0.0 {
        let azimuth = stations[0].azimuth;
        stations.insert(
            0,
            Station {
                md: 0.0,
                inclination: 0.0,
                azimuth,
            },
        );
    }
    if stations.len() < 2 {
        return Err(SurveyError {
            line: last_line,
            column: 1,
            field: "md".into(),
            value: "0".into(),
            expected: "a second station below the surface: a survey at MD 0 alone has no length"
                .into(),
        });
    }
    Ok(stations)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn err(text: &str) -> SurveyError {
        match parse_survey(text) {
            Err(e) => e,
            Ok(s) => panic!("expected an error for {text:?}, got {s:?}"),
        }
    }

    #[test]
    fn units_in_brackets() {
        let s = parse_survey("md [ft],inc,azi\n0,0,0\n1000,10,45\n").unwrap();
        assert_eq!(s.len(), 2);
        assert!((s[1].md - 304.8).abs() < 1e-9);
        assert!((s[1].inclination - 10f64.to_radians()).abs() < 1e-12);
        let s =
            parse_survey("\u{feff}MD [m] , inc [rad], azi [deg]\r\n# note\r\n\r\n10,0.5,90\r\n")
                .unwrap();
        assert_eq!(s.len(), 2, "a vertical station at MD 0 is prepended");
        assert_eq!((s[0].md, s[0].inclination), (0.0, 0.0));
        assert_eq!(s[1].inclination, 0.5);
    }

    #[test]
    fn every_error_names_line_column_field_and_value() {
        // (text, (line, column, field, value), a word of the expectation)
        type Case<'a> = (&'a str, (usize, usize, &'a str, &'a str), &'a str);
        let cases: [Case; 14] = [
            (
                "md,inc,azi\n0,0,0\n100,10,0\n100,12,0\n",
                (4, 1, "md", "100"),
                "increase strictly",
            ),
            (
                "md,inc,azi\n0,0,0\n100,190,0\n",
                (3, 2, "inc", "190"),
                "0 to 180",
            ),
            (
                "md,inc,azi\n0,0,0\n100,-1,0\n",
                (3, 2, "inc", "-1"),
                "0 to 180",
            ),
            ("depth,inc,azi\n0,0,0\n", (1, 1, "header", "depth"), "`md`"),
            (
                "md,inc\n0,0\n",
                (1, 3, "header", "md,inc"),
                "a column for `azi`",
            ),
            ("md [ft,inc,azi\n0,0,0\n", (1, 1, "header", "md [ft"), "`]`"),
            (
                "md [kg],inc,azi\n0,0,0\n",
                (1, 1, "header", "md [kg]"),
                "length unit",
            ),
            ("", (1, 1, "header", ""), "empty"),
            ("# only a comment\n\n", (2, 1, "header", ""), "empty"),
            (
                "md,inc,azi\n# none\n",
                (2, 1, "rows", ""),
                "at least one station",
            ),
            ("md,inc,azi\n0,0,x\n", (2, 3, "azi", "x"), "finite number"),
            (
                "md,inc,azi\n0,0,0\n100,inf,0\n",
                (3, 2, "inc", "inf"),
                "finite",
            ),
            (
                "md,inc,azi\n0,0,0\n-5,0,0\n",
                (3, 1, "md", "-5"),
                "at least 0",
            ),
            (
                "md,inc,azi\n0,0,0\n1e6,0,0\n",
                (3, 1, "md", "1e6"),
                "hard range",
            ),
        ];
        for (text, (line, column, field, value), needle) in cases {
            let e = err(text);
            assert_eq!(
                (e.line, e.column, e.field.as_str(), e.value.as_str()),
                (line, column, field, value),
                "{text:?}: {e}"
            );
            assert!(e.expected.contains(needle), "{text:?}: {e}");
        }
    }

    #[test]
    fn short_and_long_rows() {
        let e = err("md,inc,azi\n0,0,0\n100,10\n");
        assert_eq!((e.line, e.column, e.field.as_str()), (3, 3, "azi"));
        assert!(e.expected.contains("a value for `azi`"), "{e}");
        let e = err("md,inc,azi\n0,0,0\n100,10,0,7\n");
        assert_eq!((e.line, e.column, e.value.as_str()), (3, 4, "7"));
        assert!(e.expected.contains("3 cells"), "{e}");
        assert_eq!(
            e.at("x.csv"),
            "x.csv:3:4: `(no column)` = \"7\": expected 3 cells (md, inc, azi), as many as the header has"
        );
    }

    #[test]
    fn planning_tool_exports() {
        // extra columns ignored with a note, units in parentheses, any order, `;` and tabs
        let (s, notes) = parse_survey_noted(
            "Incl (deg),MD (ft),Azim (deg),TVD (ft),DLS (deg/100ft)\n0,0,0,0,0\n10,1000,45,995,1\n",
        )
        .unwrap();
        assert!((s[1].md - 304.8).abs() < 1e-9);
        assert!((s[1].inclination - 10f64.to_radians()).abs() < 1e-12);
        assert_eq!(notes.len(), 1);
        assert!(
            notes[0].message.contains("`TVD (ft)`, `DLS (deg/100ft)`"),
            "{notes:?}"
        );
        let semi = parse_survey("md [m];inc;azi\n0;0;0\n100,5;2,5;30\n").unwrap();
        assert_eq!(semi[1].md, 100.5);
        assert!((semi[1].inclination - 2.5f64.to_radians()).abs() < 1e-12);
        let tab = parse_survey("md\tinc\tazi\n0\t0\t0\n100\t5\t30\n").unwrap();
        assert_eq!(tab[1].md, 100.0);
        // a row in another delimiter than the header's
        let e = err("md;inc;azi\n0;0;0\n100,5,30\n");
        assert_eq!((e.line, e.column), (3, 1));
        assert!(e.expected.contains("`;` (semicolon)"), "{e}");
        // an unplaced column is named
        let e = err("Depth,Incl,Azim\n0,0,0\n");
        assert_eq!((e.line, e.column, e.value.as_str()), (1, 1, "Depth"));
        assert!(e.expected.contains("`Depth` could not be placed"), "{e}");
    }

    #[test]
    fn a_lone_surface_station_has_no_length() {
        let e = err("md,inc,azi\n0,0,0\n");
        assert_eq!((e.line, e.field.as_str()), (2, "md"));
    }
}
