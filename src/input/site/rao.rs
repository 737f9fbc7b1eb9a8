//! A heave RAO table: by period or frequency, with a single heading or none (the rules
//! in the parent module's docs).

use crate::input::columns::{place_header, Column};
use crate::metocean::rao::Rao;

use super::*;

/// Read a heave RAO table (the `input::site` module docs), with a single heading or none.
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

/// Read a heave RAO table for the wave heading `heading` [rad] (the `input::site` module
/// docs): a table with a heading column needs one named when it holds more than one; a
/// heading named for a table without that column is noted and has no effect.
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

/// The RAO table's columns (the `input::site` module docs), and their places in [`RAO_COLUMNS`].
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input::site::err;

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
}
