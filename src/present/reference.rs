//! The study-file reference's table of physical envelopes, written from the one table in
//! [`crate::input::envelope`] (`stickslip reference` prints it; the book includes it and a
//! test keeps the two equal).

use crate::input::defaults::{self, Default, DEFAULTS};
use crate::input::envelope::{self, Bound, ENVELOPE};

fn bound(b: Bound, low: bool) -> String {
    let n = crate::input::check::format_number;
    match (b, low) {
        (Bound::Closed(v), true) => format!("[{}", n(v)),
        (Bound::Open(v), true) => format!("({}", n(v)),
        (Bound::Closed(v), false) => format!("{}]", n(v)),
        (Bound::Open(v), false) => format!("{})", n(v)),
        (Bound::Unbounded, true) => "(−∞".into(),
        (Bound::Unbounded, false) => "∞)".into(),
    }
}

/// A default for the table: the value as written, or the rule in words.
fn default_cell(field: &str) -> String {
    match defaults::lookup(field).map(|d| d.default) {
        Some(Default::Value(v)) => format!("`{}`", v.replace('|', "/")),
        Some(Default::Rule { rule, .. }) => rule.replace('|', "/"),
        None => "required".into(),
    }
}

/// The envelope as a Markdown table: field, unit, default, hard range (an error outside),
/// plausible range (a warning outside), source; then the optional fields without a range
/// and their defaults.
pub fn envelope_markdown() -> String {
    let n = crate::input::check::format_number;
    let mut out = String::from(
        "| field | unit | default | hard range (error outside) | plausible range (warning outside) | source |\n|---|---|---|---|---|---|\n",
    );
    for r in ENVELOPE {
        let unit = if r.unit.label.is_empty() {
            "–"
        } else {
            r.unit.label
        };
        out.push_str(&format!(
            "| `{}` | {} | {} | {}, {} | {} to {} | {} |\n",
            r.field,
            unit,
            default_cell(r.field),
            bound(r.hard_low, true),
            bound(r.hard_high, false),
            n(r.plausible.0),
            n(r.plausible.1),
            r.source.replace('|', "/")
        ));
    }
    out.push_str("\nOptional fields without a range, and their defaults:\n\n| field | default | source |\n|---|---|---|\n");
    for d in DEFAULTS
        .iter()
        .filter(|d| envelope::lookup(d.field).is_none())
    {
        out.push_str(&format!(
            "| `{}` | {} | {} |\n",
            d.field,
            default_cell(d.field),
            d.source.replace('|', "/")
        ));
    }
    out
}

/// Why `stickslip reference FIELD` found no field.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct UnknownField(pub String);

/// The field a user names: its dotted path (`string.0.od` finds `string.*.od`), or the
/// one field whose path ends in it (`stand_length`), ignoring case.
pub fn find_field(name: &str) -> Result<&'static str, UnknownField> {
    let all = defaults::fields();
    let wanted = name.trim().to_lowercase();
    if let Some(r) = envelope::lookup(&wanted) {
        return Ok(r.field);
    }
    if let Some(f) = all.iter().find(|f| f.to_lowercase() == wanted) {
        return Ok(f);
    }
    let mut ends: Vec<&&str> = all
        .iter()
        .filter(|f| f.to_lowercase().ends_with(&format!(".{wanted}")))
        .collect();
    // a field before the sensitivity range of it (`stand_length` is the connection's)
    if ends.len() > 1 {
        let own: Vec<&&str> = ends
            .iter()
            .copied()
            .filter(|f| !f.starts_with("sensitivity."))
            .collect();
        if own.len() == 1 {
            ends = own;
        }
    }
    match ends.as_slice() {
        [one] => Ok(one),
        [] => {
            let last: Vec<&str> = all
                .iter()
                .map(|f| f.rsplit('.').next().unwrap_or(f))
                .collect();
            let hint = crate::input::friendly::nearest(&wanted, &last)
                .and_then(|n| all.iter().find(|f| f.ends_with(n)))
                .map(|f| format!(": did you mean `{f}`?"))
                .unwrap_or_default();
            Err(UnknownField(format!(
                "no study field `{name}`{hint} (`stickslip reference` lists them all)"
            )))
        }
        many => Err(UnknownField(format!(
            "`{name}` is more than one field: {}",
            many.iter()
                .map(|f| format!("`{f}`"))
                .collect::<Vec<_>>()
                .join(", ")
        ))),
    }
}

/// One field's entry: unit, default, hard and plausible range, what it means, source.
///
/// # Examples
///
/// ```
/// let text = stickslip::present::reference::field_entry("stand_length").unwrap();
/// assert!(text.starts_with("concepts.connection.stand_length\n"));
/// assert!(text.contains("default:    \"93 ft\" (a triple stand"));
/// ```
pub fn field_entry(name: &str) -> Result<String, UnknownField> {
    let field = find_field(name)?;
    let n = crate::input::check::format_number;
    let mut out = format!("{field}\n");
    let row = envelope::lookup(field);
    if let Some(r) = row {
        let unit = if r.unit.label.is_empty() {
            "none (a plain number)".to_string()
        } else {
            r.unit.label.to_string()
        };
        out.push_str(&format!("  unit:       {unit}\n"));
    }
    match defaults::lookup(field) {
        Some(d) => out.push_str(&format!("  default:    {}\n", defaults::describe(d))),
        None => out.push_str("  default:    none: the study must give it\n"),
    }
    if let Some(r) = row {
        let u = if r.unit.label.is_empty() {
            String::new()
        } else {
            format!(" {}", r.unit.label)
        };
        out.push_str(&format!(
            "  hard range: {}, {}{u} (an error outside)\n",
            bound(r.hard_low, true),
            bound(r.hard_high, false)
        ));
        out.push_str(&format!(
            "  plausible:  {} to {}{u} (a warning outside)\n",
            n(r.plausible.0),
            n(r.plausible.1)
        ));
        if !r.hint.is_empty() {
            out.push_str(&format!("  meaning:    {}\n", r.hint));
        }
        out.push_str(&format!("  source:     {}\n", r.source));
    }
    Ok(out)
}
