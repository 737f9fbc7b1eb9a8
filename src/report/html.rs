//! The self-contained HTML report: `templates/report.html.j2` rendered with minijinja over
//! the [`StudyResult`], charts inlined as SVG, CSS inlined, no external URL. Auto-escaping is
//! on for every value, so names from the study render as text.

use std::collections::BTreeMap;

use minijinja::{AutoEscape, Environment, Error, ErrorKind, Value};

use super::charts::Chart;
use crate::study::StudyResult;
use crate::units::{display, N_PER_LBF};

pub const TEMPLATE: &str = include_str!("../../templates/report.html.j2");
pub const CSS: &str = include_str!("../../templates/report.css");
pub const SCORING_JS: &str = include_str!("../../templates/scoring.js");

/// `value|u(unit, digits)`: an SI value shown in `unit` with `digits` decimals; null is
/// "no limit" (an unbounded window or an absent requirement).
pub(crate) fn unit_filter(value: Value, unit: &str, digits: usize) -> Result<String, Error> {
    if value.is_none() || value.is_undefined() {
        return Ok("no limit".to_string());
    }
    let v = f64::try_from(value.clone()).map_err(|_| {
        Error::new(
            ErrorKind::InvalidOperation,
            format!("u: {value} is not a number"),
        )
    })?;
    let shown = match unit {
        "m" | "s" | "N" | "N/m" | "N·m" | "rad" | "rpm" | "m/s" | "-" => v,
        "kN" | "kN·m" => v / 1e3,
        "klbf" => v / N_PER_LBF / 1e3,
        "kft·lbf" => display::kft_lbf(v),
        "ft" => display::ft(v),
        "in" => display::inch(v),
        "GPa" => v / 1e9,
        "%" => v * 100.0,
        "rev" => v / (2.0 * std::f64::consts::PI),
        other => {
            return Err(Error::new(
                ErrorKind::InvalidOperation,
                format!("u: unknown display unit {other:?}"),
            ))
        }
    };
    let s = format!("{shown:.digits$}");
    // no "-0.0"
    Ok(
        if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') {
            s[1..].to_string()
        } else {
            s
        },
    )
}

/// The template environment with the report's filter.
pub fn environment() -> Result<Environment<'static>, String> {
    let mut env = Environment::new();
    env.set_auto_escape_callback(|_| AutoEscape::Html);
    env.set_undefined_behavior(minijinja::UndefinedBehavior::Strict);
    env.add_filter("u", unit_filter);
    env.add_template("report.html", TEMPLATE)
        .map_err(|e| format!("template report.html: {e:#}"))?;
    Ok(env)
}

/// The study file as RON, for the inputs section.
fn study_ron(result: &StudyResult) -> String {
    let config =
        ron::ser::PrettyConfig::new().extensions(ron::extensions::Extensions::IMPLICIT_SOME);
    ron::ser::to_string_pretty(&result.inputs.file, config)
        .unwrap_or_else(|e| format!("(cannot show the study file: {e})"))
}

/// Render the HTML report.
pub fn render(result: &StudyResult, charts: &[Chart]) -> Result<String, String> {
    let env = environment()?;
    let charts: BTreeMap<&str, &Chart> = charts.iter().map(|c| (c.id.as_str(), c)).collect();
    let tmpl = env.get_template("report.html").map_err(|e| e.to_string())?;
    tmpl.render(minijinja::context! {
        r => Value::from_serialize(result),
        charts => Value::from_serialize(&charts),
        css => CSS,
        scoring_js => SCORING_JS,
        study_ron => study_ron(result),
    })
    .map_err(|e| format!("rendering report.html: {e:#}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_unit_filter_converts_and_marks_unbounded_values() {
        assert_eq!(
            unit_filter(Value::from(904_100.0), "kN", 1).unwrap(),
            "904.1"
        );
        // 1 klbf = 1000 lbf = 4448.2216 N
        assert_eq!(
            unit_filter(Value::from(4448.2216152605), "klbf", 3).unwrap(),
            "1.000"
        );
        assert_eq!(unit_filter(Value::from(0.3048), "ft", 2).unwrap(), "1.00");
        assert_eq!(unit_filter(Value::from(()), "s", 2).unwrap(), "no limit");
        assert_eq!(unit_filter(Value::from(-0.0001), "m", 1).unwrap(), "0.0");
        assert!(unit_filter(Value::from(1.0), "furlong", 1).is_err());
    }
}
