//! The header of a CSV file as people's tools write it: planning-tool survey exports
//! (`MD (m),Incl (deg),Azim (deg),TVD (m)`), metocean providers' hindcasts
//! (`datetime;Hs [m];Tp [s];Tm02 [s];dir [deg]`), RAO tables by period or frequency.
//!
//! * **Delimiter**: the first of `,`, `;` and tab that splits the header into the most
//!   cells; the rows must use the same one. With `;` or tab a decimal comma is read as a
//!   point (`1,25` is 1.25).
//! * **A header cell** is a name and an optional unit: `md [ft]`, `MD (m)`, `Hs [m]`, or a
//!   unit after the last underscore that leaves a known name (`hs_m`, `tp_s`, `md_ft`,
//!   `frequency_rad_s` for rad/s, `frequency_hz`). Names are matched ignoring case, spaces,
//!   `_`, `-` and `.` (`Measured Depth` is `measured_depth`); quotes around a cell are
//!   dropped. Units are read as in the study file ([`crate::units`]), case-insensitively
//!   where that is unambiguous.
//! * **Columns**: each format lists the names it knows for each of its columns
//!   ([`Column`]); a column it does not know is ignored and named in a note, so that an
//!   export with `TVD`, `DLS` or `Tm02` reads as it is. A known column given twice is an
//!   error, and so is a required one that is missing: the message lists the cells it could
//!   not place.

use crate::units::{parse_quantity, Kind};

/// A cell separator.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Delimiter {
    Comma,
    Semicolon,
    Tab,
}

impl Delimiter {
    pub fn char(self) -> char {
        match self {
            Delimiter::Comma => ',',
            Delimiter::Semicolon => ';',
            Delimiter::Tab => '\t',
        }
    }

    /// As a person says it.
    pub fn name(self) -> &'static str {
        match self {
            Delimiter::Comma => "`,` (comma)",
            Delimiter::Semicolon => "`;` (semicolon)",
            Delimiter::Tab => "a tab",
        }
    }

    /// The delimiter of a header line: the one of `,`, `;`, tab that gives the most cells
    /// (comma on a tie, and for a single cell).
    ///
    /// # Examples
    ///
    /// ```
    /// use stickslip::input::columns::Delimiter;
    /// assert_eq!(Delimiter::detect("time;Hs [m];Tp [s]"), Delimiter::Semicolon);
    /// assert_eq!(Delimiter::detect("md,inc,azi"), Delimiter::Comma);
    /// ```
    pub fn detect(header: &str) -> Delimiter {
        let count = |c: char| header.matches(c).count();
        let mut best = (Delimiter::Comma, count(','));
        for d in [Delimiter::Semicolon, Delimiter::Tab] {
            let n = count(d.char());
            if n > best.1 {
                best = (d, n);
            }
        }
        best.0
    }

    /// The other delimiter a row uses instead of this one, if any: a row of one cell that
    /// holds another separator.
    pub fn other_in(self, row: &str) -> Option<Delimiter> {
        [Delimiter::Comma, Delimiter::Semicolon, Delimiter::Tab]
            .into_iter()
            .filter(|&d| d != self)
            .find(|d| row.contains(d.char()))
    }

    /// The cells of a line, trimmed.
    pub fn split(self, line: &str) -> Vec<&str> {
        line.split(self.char()).map(str::trim).collect()
    }

    /// A number as written in a cell: a decimal comma is a point when the cells are not
    /// comma-separated.
    pub fn number(self, cell: &str) -> Option<f64> {
        let v = if self != Delimiter::Comma && cell.contains(',') && !cell.contains('.') {
            cell.replace(',', ".").parse::<f64>().ok()
        } else {
            cell.parse::<f64>().ok()
        };
        v.filter(|x| x.is_finite())
    }
}

/// A header cell: as written, its name normalised (lower case, words joined by `_`), and
/// its unit when it gives one.
#[derive(Clone, Debug, PartialEq)]
pub struct HeaderCell {
    pub text: String,
    pub name: String,
    pub unit: Option<String>,
    /// a bracket or parenthesis opened and not closed at the end (`md [ft`)
    pub unclosed: Option<char>,
}

/// Lower case, `_` between words: `Measured Depth` → `measured_depth`, `N/S` → `n_s`.
pub fn normalise(name: &str) -> String {
    let mut out = String::new();
    for c in name.trim().chars() {
        if c.is_alphanumeric() {
            out.extend(c.to_lowercase());
        } else if !out.ends_with('_') && !out.is_empty() {
            out.push('_');
        }
    }
    while out.ends_with('_') {
        out.pop();
    }
    out
}

/// Split a header cell into its name and a unit in brackets or parentheses at its end.
///
/// # Examples
///
/// ```
/// use stickslip::input::columns::split_cell;
/// let c = split_cell("MD (m)");
/// assert_eq!((c.name.as_str(), c.unit.as_deref()), ("md", Some("m")));
/// let c = split_cell("\"Hs [m]\"");
/// assert_eq!((c.name.as_str(), c.unit.as_deref()), ("hs", Some("m")));
/// assert_eq!(split_cell("hs_m").unit, None); // a suffix is matched against the names
/// ```
pub fn split_cell(cell: &str) -> HeaderCell {
    let text = cell.trim().trim_matches('"').trim().to_string();
    for (open, close) in [('[', ']'), ('(', ')')] {
        if let (Some(o), true) = (text.rfind(open), text.ends_with(close)) {
            let unit = text[o + open.len_utf8()..text.len() - close.len_utf8()].trim();
            let name = normalise(&text[..o]);
            if !name.is_empty() {
                return HeaderCell {
                    name,
                    unit: (!unit.is_empty()).then(|| unit.to_string()),
                    text,
                    unclosed: None,
                };
            }
        }
    }
    let unclosed = [('[', ']'), ('(', ')')]
        .into_iter()
        .find(|(o, _)| text.contains(*o))
        .map(|(_, c)| c);
    HeaderCell {
        name: normalise(&text),
        unit: None,
        text,
        unclosed,
    }
}

/// A column a format knows: the names it goes by and the kind and default unit of its
/// values (`None` for a plain number or a text such as a time).
#[derive(Clone, Copy, Debug)]
pub struct Column {
    /// the name messages use (`md`, `hs_m`)
    pub key: &'static str,
    /// what it holds, for messages (`measured depth`)
    pub what: &'static str,
    /// normalised names it goes by
    pub names: &'static [&'static str],
    /// the kind of its unit, and the unit when the header gives none
    pub unit: Option<(Kind, &'static str)>,
    /// the header must give a unit (a frequency: rad/s or Hz)
    pub unit_required: bool,
}

/// A column found in the header.
#[derive(Clone, Debug, PartialEq)]
pub struct Found {
    /// 0-based cell position
    pub at: usize,
    /// SI size of one of the column's units (1 without a unit)
    pub scale: f64,
    /// the unit as the header gives it, or the default
    pub unit: String,
}

/// Why a header cannot be read.
#[derive(Clone, Debug, PartialEq)]
pub struct HeaderError {
    /// 0-based cell position (one past the last for a missing column)
    pub at: usize,
    /// the cell as written, or the whole header for a missing column
    pub value: String,
    pub expected: String,
    /// the column that is missing (`md`), for a missing column
    pub missing: Option<&'static str>,
    /// the header's cells no column took, as written
    pub unplaced: Vec<String>,
}

/// The header's cells placed on a format's columns.
#[derive(Clone, Debug, PartialEq)]
pub struct Placed {
    /// per column of the format, in its order
    pub found: Vec<Option<Found>>,
    /// cells no column took, as written, with their 0-based position
    pub ignored: Vec<(usize, String)>,
    pub width: usize,
}

impl Placed {
    /// The note for the ignored cells, when there are any.
    pub fn note(&self) -> Option<String> {
        if self.ignored.is_empty() {
            return None;
        }
        let names: Vec<String> = self.ignored.iter().map(|(_, t)| format!("`{t}`")).collect();
        Some(format!(
            "ignored the column{} {} (not used)",
            if names.len() == 1 { "" } else { "s" },
            names.join(", ")
        ))
    }
}

fn unit_scale(column: &Column, unit: &str) -> Result<f64, String> {
    let Some((kind, _)) = column.unit else {
        return Err(format!("`{}` takes no unit", column.key));
    };
    parse_quantity(&format!("1 {unit}"), kind)
        .map_err(|e| format!("a {kind} unit for `{}` ({e})", column.key,))
}

/// Which column `cell` is, and its unit: the name itself, or a name followed by `_unit`.
fn place(columns: &[Column], cell: &HeaderCell) -> Option<(usize, Option<String>)> {
    if let Some(k) = columns
        .iter()
        .position(|c| c.names.contains(&cell.name.as_str()))
    {
        return Some((k, cell.unit.clone()));
    }
    if cell.unit.is_some() {
        return None;
    }
    // `hs_m`, `md_ft`, `frequency_rad_s`: a known name, then a unit with `_` for `/`
    for (i, _) in cell.name.match_indices('_') {
        let (name, unit) = (&cell.name[..i], cell.name[i + 1..].replace('_', "/"));
        if let Some(k) = columns.iter().position(|c| c.names.contains(&name)) {
            if columns[k].unit.is_some() && unit_scale(&columns[k], &unit).is_ok() {
                return Some((k, Some(unit)));
            }
        }
    }
    None
}

/// The error for `column` missing from the header `cells`, of which `ignored` (position,
/// text) could not be placed: it points at the first of those, or past the header.
pub fn missing_error(cells: &[&str], column: &Column, ignored: &[(usize, String)]) -> HeaderError {
    let unplaced: Vec<String> = ignored.iter().map(|(_, t)| format!("`{t}`")).collect();
    let names: Vec<String> = column
        .names
        .iter()
        .take(4)
        .map(|n| format!("`{n}`"))
        .collect();
    let mut expected = format!(
        "a column for `{}` ({}), named {}",
        column.key,
        column.what,
        names.join(", ")
    );
    if let Some((_, unit)) = column.unit {
        expected.push_str(&format!(
            ", with its unit in brackets if not {unit} (`{} [{unit}]`)",
            column.names[0]
        ));
    }
    if !unplaced.is_empty() {
        expected.push_str(&format!(
            "; the header's {} could not be placed",
            unplaced.join(", ")
        ));
    }
    if cells.len() == 1 {
        expected.push_str("; the header is one cell: separate the columns by `,`, `;` or a tab");
    }
    let (at, value) = match ignored.first() {
        Some((at, t)) => (*at, t.clone()),
        None => (cells.len(), cells.join(",")),
    };
    HeaderError {
        at,
        value,
        expected,
        missing: Some(column.key),
        unplaced: ignored.iter().map(|(_, t)| t.clone()).collect(),
    }
}

/// Place the header's cells on `columns`. Unknown cells are ignored; a column twice, a bad
/// unit or a missing required column (`required[k]`) is an error.
pub fn place_header(
    cells: &[&str],
    columns: &[Column],
    required: &[bool],
) -> Result<Placed, HeaderError> {
    let mut found: Vec<Option<Found>> = vec![None; columns.len()];
    let mut ignored = Vec::new();
    for (at, raw) in cells.iter().enumerate() {
        let cell = split_cell(raw);
        if cell.text.is_empty() {
            // a trailing delimiter
            continue;
        }
        if let Some(close) = cell.unclosed {
            let name = cell.name.split('_').next().unwrap_or_default().to_string();
            return Err(HeaderError {
                at,
                value: cell.text,
                expected: format!(
                    "a name with its unit closed by `{close}` at the end, e.g. `{name} {}m{close}`",
                    if close == ']' { '[' } else { '(' }
                ),
                missing: None,
                unplaced: Vec::new(),
            });
        }
        let Some((k, unit)) = place(columns, &cell) else {
            ignored.push((at, cell.text.clone()));
            continue;
        };
        let column = &columns[k];
        if found[k].is_some() {
            return Err(HeaderError {
                at,
                value: cell.text,
                expected: format!(
                    "each column once: `{}` ({}) is already there",
                    column.key, column.what
                ),
                missing: None,
                unplaced: Vec::new(),
            });
        }
        let (scale, unit) = match (unit, column.unit) {
            (Some(u), Some(_)) => (
                unit_scale(column, &u).map_err(|expected| HeaderError {
                    at,
                    value: cell.text.clone(),
                    expected,
                    missing: None,
                    unplaced: Vec::new(),
                })?,
                u,
            ),
            // a ratio's m/m, a time's UTC: an annotation that changes nothing
            (Some(u), None)
                if matches!(
                    u.to_ascii_lowercase().as_str(),
                    "m/m" | "-" | "1" | "utc" | "gmt" | "z"
                ) =>
            {
                (1.0, String::new())
            }
            (Some(u), None) => {
                return Err(HeaderError {
                    at,
                    value: cell.text,
                    expected: format!(
                        "`{}` without a unit (it is {}), not `{u}`",
                        column.key, column.what
                    ),
                    missing: None,
                    unplaced: Vec::new(),
                })
            }
            (None, Some((kind, default))) => {
                if column.unit_required {
                    return Err(HeaderError {
                        at,
                        value: cell.text,
                        expected: format!(
                            "`{}` with its unit, e.g. `{} [rad/s]` or `{} [Hz]`: a {kind} without one is ambiguous",
                            column.key, column.key, column.key
                        ),
                        missing: None,
                        unplaced: Vec::new(),
                    });
                }
                let scale = unit_scale(column, default).map_err(|expected| HeaderError {
                    at,
                    value: cell.text.clone(),
                    expected,
                    missing: None,
                    unplaced: Vec::new(),
                })?;
                (scale, default.to_string())
            }
            (None, None) => (1.0, String::new()),
        };
        found[k] = Some(Found { at, scale, unit });
    }
    for (k, column) in columns.iter().enumerate() {
        if found[k].is_none() && required.get(k).copied().unwrap_or(false) {
            return Err(missing_error(cells, column, &ignored));
        }
    }
    Ok(Placed {
        found,
        ignored,
        width: cells.len(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const MD: Column = Column {
        key: "md",
        what: "measured depth",
        names: &["md", "measured_depth"],
        unit: Some((Kind::Length, "m")),
        unit_required: false,
    };
    const INC: Column = Column {
        key: "inc",
        what: "inclination",
        names: &["inc", "incl", "inclination"],
        unit: Some((Kind::Angle, "deg")),
        unit_required: false,
    };

    #[test]
    fn names_units_and_extra_columns() {
        let p = place_header(
            &["MD (ft)", "Incl (deg)", "TVD (m)", "DLS (deg/30m)"],
            &[MD, INC],
            &[true, true],
        )
        .unwrap();
        let md = p.found[0].as_ref().unwrap();
        assert_eq!((md.at, md.unit.as_str()), (0, "ft"));
        assert!((md.scale - 0.3048).abs() < 1e-15);
        assert!((p.found[1].as_ref().unwrap().scale - 1f64.to_radians()).abs() < 1e-15);
        assert_eq!(
            p.note().as_deref(),
            Some("ignored the columns `TVD (m)`, `DLS (deg/30m)` (not used)")
        );
        // a suffix unit, any case, spaces
        let p = place_header(
            &["Measured Depth [FT]", "inc_rad"],
            &[MD, INC],
            &[true, true],
        )
        .unwrap();
        assert!((p.found[0].as_ref().unwrap().scale - 0.3048).abs() < 1e-15);
        assert_eq!(p.found[1].as_ref().unwrap().scale, 1.0);
        assert_eq!(p.note(), None);
    }

    #[test]
    fn header_errors_name_the_cell() {
        let e = place_header(&["md", "md [ft]"], &[MD, INC], &[true, true]).unwrap_err();
        assert_eq!((e.at, e.value.as_str()), (1, "md [ft]"));
        let e = place_header(&["md (furlong)", "inc"], &[MD, INC], &[true, true]).unwrap_err();
        assert!(e.expected.contains("length unit"), "{e:?}");
        let e = place_header(&["Depth", "inc"], &[MD, INC], &[true, true]).unwrap_err();
        assert_eq!(e.missing, Some("md"));
        assert!(e.expected.contains("`Depth` could not be placed"), "{e:?}");
    }

    #[test]
    fn delimiters_and_decimal_commas() {
        assert_eq!(Delimiter::detect("a\tb\tc"), Delimiter::Tab);
        assert_eq!(Delimiter::detect("one"), Delimiter::Comma);
        assert_eq!(Delimiter::Semicolon.number("1,25"), Some(1.25));
        assert_eq!(Delimiter::Comma.number("1,25"), None);
        assert_eq!(Delimiter::Tab.number("NaN"), None);
        assert_eq!(
            Delimiter::Semicolon.other_in("2001-01-01,1.2,8"),
            Some(Delimiter::Comma)
        );
        assert_eq!(normalise(" N/S (m) "), "n_s_m");
    }
}
