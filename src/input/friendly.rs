//! What the RON reader's errors mean to the person who wrote the file: an unknown field with
//! the nearest name ("did you mean `plastic_viscosity`?"), a missing section with where it
//! goes and an example, a bare number where a quantity is expected with the unit it most
//! likely has ("write it with its unit, e.g. "1.45 sg""), an unknown option with the ones
//! there are. No message names a type of the program (`HydraulicsFile`): a section is named
//! by its path in the file.

use ron::error::Error as RonError;

use super::envelope;

/// Edit distance (Levenshtein, with a swap of two neighbours counting one) of `a` and `b`,
/// compared without case.
pub fn distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.to_lowercase().chars().collect();
    let b: Vec<char> = b.to_lowercase().chars().collect();
    let (n, m) = (a.len(), b.len());
    let mut d = vec![vec![0usize; m + 1]; n + 1];
    for (i, row) in d.iter_mut().enumerate() {
        row[0] = i;
    }
    for (j, cell) in d[0].iter_mut().enumerate() {
        *cell = j;
    }
    for i in 1..=n {
        for j in 1..=m {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            d[i][j] = (d[i - 1][j] + 1)
                .min(d[i][j - 1] + 1)
                .min(d[i - 1][j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                d[i][j] = d[i][j].min(d[i - 2][j - 2] + 1);
            }
        }
    }
    d[n][m]
}

/// The name of `names` nearest to `found`: within a third of its length in edits (at least
/// two), or one that starts with it or it starts with (`plastic_visc`, `youngs`).
///
/// # Examples
///
/// ```
/// use stickslip::input::friendly::nearest;
/// let names = ["plastic_viscosity", "yield_point", "mud_density"];
/// assert_eq!(nearest("plastic_visc", &names), Some("plastic_viscosity"));
/// assert_eq!(nearest("yeild_point", &names), Some("yield_point"));
/// assert_eq!(nearest("porosity", &names), None);
/// ```
pub fn nearest<'a>(found: &str, names: &[&'a str]) -> Option<&'a str> {
    let f = found.to_lowercase();
    let by_edits = names
        .iter()
        .map(|n| (distance(found, n), *n))
        .min_by_key(|(d, _)| *d)
        .filter(|(d, _)| *d <= (found.chars().count() / 3).max(2))
        .map(|(_, n)| n);
    by_edits.or_else(|| {
        names.iter().copied().find(|n| {
            f.len() >= 3 && (n.to_lowercase().starts_with(&f) || f.starts_with(&n.to_lowercase()))
        })
    })
}

/// `the study` for the top of a study, `` `Weights(…)` `` for the top of another file,
/// `` `hydraulics` `` for a section.
pub fn section_name(path: &str, text: &str) -> String {
    if !path.is_empty() {
        return format!("`{path}`");
    }
    match root_name(text) {
        Some("Study") | None => "the study".into(),
        Some(name) => format!("`{name}(…)`"),
    }
}

/// The name before the first `(` of a RON text, past comments and white space.
fn root_name(text: &str) -> Option<&str> {
    let code = text
        .lines()
        .map(str::trim_start)
        .find(|l| !l.is_empty() && !l.starts_with("//"))?;
    let end = code.find('(')?;
    let name = code[..end].trim();
    (!name.is_empty() && name.chars().all(|c| c.is_alphanumeric() || c == '_')).then_some(name)
}

/// An example of each section and field a study must have, and the field before it, so
/// that a missing one can be shown where it goes.
fn required_example(field: &str) -> Option<(&'static str, &'static str)> {
    Some(match field {
        "name" => ("name: \"My well\"", ""),
        "well" => (
            "well: JShape(kick_off: \"1000 m\", build_rate: \"2 deg/30 m\", sail_angle: \"80 deg\", total_depth: \"18000 ft\")",
            "name",
        ),
        "string" => (
            "string: [(name: \"DP\", length: \"rest\", od: \"5.5 in\", id: \"4.778 in\", weight: \"32.59 kg/m\", contact_od: \"7 in\")]",
            "well",
        ),
        "steel" => (
            "steel: (youngs_modulus: \"207 GPa\", shear_modulus: \"79.3 GPa\", density: \"7850 kg/m3\")",
            "string",
        ),
        "friction" => ("friction: 0.25", "steel"),
        "step" => ("step: \"1 m\"", "gravity"),
        "heave" => ("heave: (height: \"3 m\", period: \"12 s\")", "step"),
        "restore_fraction" => ("restore_fraction: 0.666667", "heave"),
        "youngs_modulus" => ("youngs_modulus: \"207 GPa\"", ""),
        "shear_modulus" => ("shear_modulus: \"79.3 GPa\"", "youngs_modulus"),
        "height" => ("height: \"3 m\"", ""),
        "period" => ("period: \"12 s\"", "height"),
        "length" => ("length: \"300 ft\"", "name"),
        "od" => ("od: \"5.5 in\"", "length"),
        "id" => ("id: \"4.778 in\"", "od"),
        "weight" => ("weight: \"32.59 kg/m\"", "id"),
        "file" => ("file: \"survey.csv\"", ""),
        "kick_off" => ("kick_off: \"1000 m\"", ""),
        "build_rate" => ("build_rate: \"2 deg/30 m\"", "kick_off"),
        "sail_angle" => ("sail_angle: \"80 deg\"", "build_rate"),
        "total_depth" => ("total_depth: \"18000 ft\"", "sail_angle"),
        _ => return None,
    })
}

/// Units to try, in order, for a bare number in a field whose envelope row is in `unit`:
/// the row's unit, then the others people write for the same quantity.
fn units_like(unit: &str) -> &'static [&'static str] {
    match unit {
        "ppg" | "kg/m3" | "sg" => &["sg", "ppg", "kg/m3"],
        "m" | "ft" => &["m", "ft"],
        "in" => &["in", "mm"],
        "psi" | "bar" => &["psi", "bar"],
        "GPa" => &["GPa"],
        "s" | "min" => &["s", "min"],
        "h" => &["h", "min"],
        "deg" => &["deg"],
        "deg/30 m" => &["deg/30 m", "deg/100 ft"],
        "kg/m" => &["kg/m", "lb/ft"],
        "kN*m" | "kft*lbf" => &["N*m", "ft*lbf"],
        "rpm" => &["rpm"],
        "gpm" => &["gpm", "L/min"],
        "cP" => &["cP"],
        "lbf/100ft2" => &["lbf/100ft2"],
        "m/s" => &["m/s"],
        "m/s^2" => &["m/s^2"],
        "kg" => &["kg"],
        "kW" => &["kW", "hp"],
        _ => &[],
    }
}

/// The unit a bare `number` in `field` most likely has: the first of the units people write
/// for that quantity in which the number is plausible (`mud_density: 1.45` → sg, as 1.45 ppg
/// is no mud), else the envelope row's own.
pub fn likely_unit(field: &str, number: f64) -> Option<String> {
    let row = envelope::lookup(field)?;
    if row.unit.label.is_empty() {
        return None;
    }
    let kind = kind_of(row.unit.label)?;
    let candidates = units_like(row.unit.label);
    for u in candidates {
        if let Ok(si) = crate::units::parse_quantity(&format!("{number} {u}"), kind) {
            if row.plausible_contains(si) {
                return Some(u.to_string());
            }
        }
    }
    Some(
        candidates
            .first()
            .copied()
            .unwrap_or(row.unit.label)
            .to_string(),
    )
}

/// The kind of quantity an envelope row's unit measures.
fn kind_of(unit: &str) -> Option<crate::units::Kind> {
    use crate::units::Kind;
    [
        Kind::Length,
        Kind::Density,
        Kind::Pressure,
        Kind::Time,
        Kind::Angle,
        Kind::Curvature,
        Kind::LinearDensity,
        Kind::Torque,
        Kind::RotationalSpeed,
        Kind::Flow,
        Kind::Viscosity,
        Kind::Velocity,
        Kind::Acceleration,
        Kind::Mass,
        Kind::Power,
    ]
    .into_iter()
    .find(|&k| crate::units::parse_quantity(&format!("1 {unit}"), k).is_ok())
}

/// The number written at byte `pos` of `text`, if one starts there.
fn number_at(text: &str, pos: usize) -> Option<&str> {
    let rest = text.get(pos..)?;
    let rest = rest.trim_start();
    let end = rest
        .find(|c: char| !(c.is_ascii_digit() || matches!(c, '.' | '-' | '+' | 'e' | 'E' | '_')))
        .unwrap_or(rest.len());
    let n = &rest[..end];
    n.parse::<f64>().ok().map(|_| n)
}

/// What went wrong, as the user would say it (module docs). `text` is the RON read, `pos`
/// the byte offset of the error in it, `path` the dotted path of the value there.
pub fn message(code: &RonError, text: &str, pos: Option<usize>, path: &str) -> String {
    match code {
        RonError::NoSuchStructField {
            expected, found, ..
        } => {
            let container = path
                .strip_suffix(found.as_str())
                .map(|p| p.trim_end_matches('.'))
                .unwrap_or(path);
            let mut m = format!("{} has no field `{found}`", section_name(container, text));
            if let Some(n) = nearest(found, expected) {
                m.push_str(&format!(": did you mean `{n}`?"));
            }
            let list: Vec<String> = expected.iter().map(|f| format!("`{f}`")).collect();
            m.push_str(&format!(" (expected one of: {})", list.join(", ")));
            m
        }
        RonError::MissingStructField { field, .. } => {
            let mut m = format!("{} is missing `{field}`", section_name(path, text));
            match required_example(field) {
                Some((example, after)) => {
                    m.push_str(": add it");
                    if !after.is_empty() {
                        m.push_str(&format!(" after `{after}`"));
                    }
                    m.push_str(&format!(", e.g. `{example}`"));
                }
                None => m.push_str(": add it with its value"),
            }
            m
        }
        RonError::NoSuchEnumVariant {
            expected, found, ..
        } => {
            let mut m = format!("`{found}` is not an option here");
            if let Some(n) = nearest(found, expected) {
                m.push_str(&format!(": did you mean `{n}`?"));
            }
            let list: Vec<String> = expected.iter().map(|f| format!("`{f}`")).collect();
            m.push_str(&format!(" (expected one of: {})", list.join(", ")));
            m
        }
        RonError::DuplicateStructField { field, .. } => {
            format!("`{field}` is given twice in {}", section_name(path, text))
        }
        RonError::ExpectedString | RonError::ExpectedStringEnd => {
            let number = pos.and_then(|p| number_at(text, p));
            match number {
                Some(n) => {
                    let unit = n
                        .parse::<f64>()
                        .ok()
                        .and_then(|v| likely_unit(path, v))
                        .unwrap_or_else(|| "m".into());
                    let what = if path.is_empty() {
                        String::new()
                    } else {
                        format!("`{path}` = {n}: ")
                    };
                    format!(
                        "{what}a quantity is expected, with its unit in quotes: write it with its unit, e.g. \"{n} {unit}\""
                    )
                }
                None => "expected a quoted value with its unit, e.g. \"13000 ft\"".into(),
            }
        }
        RonError::InvalidValueForType { expected, found } => {
            format!("expected {}, found {found}", plain_type(expected))
        }
        other => {
            let m = other.to_string();
            let lower = m.to_ascii_lowercase();
            if lower.starts_with("expected float") || lower.starts_with("expected integer") {
                "expected a number".into()
            } else {
                m
            }
        }
    }
}

/// serde's "struct HydraulicsFile", "a sequence" as a person says it.
fn plain_type(expected: &str) -> String {
    if expected.starts_with("struct ") || expected.starts_with("tuple struct ") {
        "a section in parentheses, `(field: value, …)`".into()
    } else if expected.starts_with("enum ") {
        "one of its options".into()
    } else if expected.contains("sequence") {
        "a list in brackets, `[…]`".into()
    } else if expected.contains("map") {
        "a map in braces, `{\"name\": value}`".into()
    } else {
        expected.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distances() {
        assert_eq!(distance("kitten", "sitting"), 3);
        assert_eq!(distance("frction", "friction"), 1);
        assert_eq!(distance("yeild", "yield"), 1);
        assert_eq!(distance("", "abc"), 3);
    }

    #[test]
    fn bare_numbers_get_the_plausible_unit() {
        // 1.45 ppg is no mud, 1.45 sg is
        assert_eq!(likely_unit("mud_density", 1.45).as_deref(), Some("sg"));
        assert_eq!(likely_unit("mud_density", 12.1).as_deref(), Some("ppg"));
        assert_eq!(
            likely_unit("well.total_depth", 5200.0).as_deref(),
            Some("m")
        );
        assert_eq!(likely_unit("friction", 0.2), None);
    }
}
