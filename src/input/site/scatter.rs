//! A scatter diagram: `hs_m,tp_s,probability` or `hs_m,tp_s,occurrences`, optionally
//! `month` (the rules in the parent module's docs).

use std::collections::BTreeMap;
use std::fmt::Write as _;

use crate::metocean::scatter::{ScatterCell, ScatterDiagram, ScatterError};

use super::*;

/// Read a scatter diagram (the `input::site` module docs).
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input::site::err;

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
}
