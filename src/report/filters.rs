//! The templates' filters: a quantity in SI shown in the report's unit system, with the
//! formatting of [`crate::present::units`] (the one place numbers are formatted).
//!
//! `{{ mechanics.critical_displacement_m | length }}` → "6.06 ft" (three significant
//! figures, what the inputs support); `| length("both")` → "6.06 ft (1.85 m)" (the other
//! unit system beside); `| length("decimals")` → "6.06 ft" with the unit table's decimals and
//! thousands grouped. A missing value (`none`) or a non-finite one is "–", or what
//! `missing="…"` says: `{{ mechanics.windows.t1.min_rpm | speed(missing="none required") }}`.

use minijinja::value::{Kwargs, Rest, Value, ValueKind};
use minijinja::{Environment, Error, ErrorKind};

use crate::present::text;
use crate::present::units::{self, Quantity as Q, UnitSystem};

/// Every quantity filter: its name and the quantity it shows.
pub const QUANTITIES: &[(&str, Q)] = &[
    ("length", Q::Length),
    ("displacement", Q::Displacement),
    ("diameter", Q::Diameter),
    ("force", Q::Force),
    ("torque", Q::Torque),
    ("pressure", Q::Pressure),
    ("flow", Q::Flow),
    ("density", Q::Density),
    ("power", Q::Power),
    ("velocity", Q::Velocity),
    ("acceleration", Q::Acceleration),
    ("time", Q::Time),
    ("hours", Q::Hours),
    ("angle", Q::Angle),
    ("degrees", Q::Degrees),
    // a rotary speed already in rpm (the `_rpm` fields)
    ("speed", Q::Rpm),
    // a rotary speed in rad/s
    ("angular_speed", Q::AngularSpeed),
    // a share [-] shown as a percentage
    ("percent", Q::Fraction),
    ("ratio", Q::Ratio),
    ("stiffness", Q::Stiffness),
    ("force_per_length", Q::ForcePerLength),
    ("linear_density", Q::LinearDensity),
    ("mass", Q::Mass),
    ("money", Q::Usd),
    ("viscosity", Q::Viscosity),
    ("modulus", Q::Modulus),
    ("pressure_gradient", Q::PressureGradient),
    ("pressure_rate", Q::PressureRate),
];

fn bad(msg: impl Into<String>) -> Error {
    Error::new(ErrorKind::InvalidOperation, msg.into())
}

/// A number, or `None` for none; an undefined value (a name the result does not have) and
/// anything else is an error.
fn number(value: &Value, filter: &str) -> Result<Option<f64>, Error> {
    match value.kind() {
        ValueKind::None => Ok(None),
        ValueKind::Undefined => Err(Error::new(
            ErrorKind::UndefinedError,
            format!("the filter `{filter}` got an undefined value"),
        )),
        ValueKind::Number => Ok(f64::try_from(value.clone()).ok()),
        other => Err(bad(format!(
            "the filter `{filter}` takes a number, not {other} ({value})"
        ))),
    }
}

/// What a missing value reads as: `missing="…"`, else "–".
fn none_text(kwargs: &Kwargs) -> Result<String, Error> {
    Ok(kwargs
        .get::<Option<String>>("missing")?
        .unwrap_or_else(|| "–".into()))
}

/// A quantity filter's arguments: an optional style and `missing="…"`.
fn options(rest: &[Value], filter: &str) -> Result<(Option<String>, String), Error> {
    let mut style = None;
    let mut missing = "–".to_string();
    for v in rest {
        if let Some(s) = v.as_str() {
            style = Some(s.to_string());
        } else {
            let kwargs = Kwargs::try_from(v.clone())
                .map_err(|_| bad(format!("`{filter}` takes a style and `missing=`, not {v}")))?;
            missing = none_text(&kwargs)?;
            kwargs.assert_all_used()?;
        }
    }
    Ok((style, missing))
}

/// `v` of `q` in `style`: "prose" (three significant figures), "both" (the other unit system
/// beside), "decimals" (the unit table's decimals, thousands grouped), "number" (that
/// number alone, for a column headed with its unit).
pub fn format(v: f64, q: Q, style: &str, units: UnitSystem) -> Result<String, String> {
    if !v.is_finite() {
        return Ok("–".into());
    }
    Ok(match style {
        "prose" => units::prose(v, q, units),
        "both" => {
            let a = units::prose(v, q, units);
            let b = units::prose(v, q, units::secondary(units));
            if a == b {
                a
            } else {
                format!("{a} ({b})")
            }
        }
        "decimals" => units::grouped(v, q, units),
        "number" => units::group(&units::number(v, q, units)),
        other => {
            return Err(format!(
                "unknown style {other:?} (prose, both, decimals, number)"
            ))
        }
    })
}

/// Add every filter of the report's templates to `env`, numbers shown in `units`.
pub fn add(env: &mut Environment<'_>, units: UnitSystem) {
    for &(name, q) in QUANTITIES {
        env.add_filter(
            name,
            move |value: Value, rest: Rest<Value>| -> Result<Value, Error> {
                // `length` of a list, a map or a text is its count, as Jinja's own `length`
                if name == "length"
                    && matches!(
                        value.kind(),
                        ValueKind::Seq | ValueKind::Map | ValueKind::String
                    )
                {
                    return value
                        .len()
                        .map(Value::from)
                        .ok_or_else(|| bad(format!("`length` of {value}")));
                }
                let (style, none) = options(&rest, name)?;
                match number(&value, name)? {
                    None => Ok(Value::from(none)),
                    Some(v) => format(v, q, style.as_deref().unwrap_or("prose"), units)
                        .map(Value::from)
                        .map_err(|e| bad(format!("`{name}`: {e}"))),
                }
            },
        );
    }
    // the symbol of a quantity's unit: {{ "torque" | unit }} → "kft·lbf"
    env.add_filter("unit", move |name: String| -> Result<String, Error> {
        QUANTITIES
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, q)| units::unit(*q, units).symbol.to_string())
            .ok_or_else(|| bad(format!("`unit`: no quantity {name:?}")))
    });
    // a plain number to three significant figures, thousands grouped
    env.add_filter(
        "sig3",
        |value: Value, kwargs: Kwargs| -> Result<String, Error> {
            let none = none_text(&kwargs)?;
            kwargs.assert_all_used()?;
            Ok(number(&value, "sig3")?.map_or(none, units::sig3))
        },
    );
    // a plain number with `decimals` decimals (no "-0")
    env.add_filter(
        "fixed",
        |value: Value, decimals: usize, kwargs: Kwargs| -> Result<String, Error> {
            let none = none_text(&kwargs)?;
            kwargs.assert_all_used()?;
            Ok(number(&value, "fixed")?.map_or(none, |v| units::fixed(v, decimals)))
        },
    );
    // thousands grouped: 32474 → "32,474"
    env.add_filter(
        "group",
        |value: Value, kwargs: Kwargs| -> Result<String, Error> {
            let none = none_text(&kwargs)?;
            kwargs.assert_all_used()?;
            Ok(number(&value, "group")?.map_or(none, |v| units::group(&format!("{v}"))))
        },
    );
    // a check's margin (capacity / requirement − 1) as "+12 %", "none" when unbounded
    env.add_filter("margin", |value: Value| -> Result<String, Error> {
        Ok(text::margin(number(&value, "margin")?))
    });
    // the first letter upper case
    env.add_filter("sentence", |value: String| -> String {
        let mut c = value.chars();
        match c.next() {
            Some(f) => f.to_uppercase().collect::<String>() + c.as_str(),
            None => value,
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    fn render(src: &str, units: UnitSystem) -> Result<String, Error> {
        let mut env = Environment::new();
        env.set_undefined_behavior(minijinja::UndefinedBehavior::Strict);
        add(&mut env, units);
        env.render_str(
            src,
            minijinja::context! { x => 1.8424, rpm => 141.2, none_value => () },
        )
    }

    #[test]
    fn quantities_in_the_unit_system() {
        // 1.8424 m = 6.0446 ft; 0.3048 m per ft exactly
        assert_eq!(
            render("{{ x | length }}", UnitSystem::Oilfield).unwrap(),
            "6.04 ft"
        );
        assert_eq!(
            render("{{ x | length }}", UnitSystem::Si).unwrap(),
            "1.84 m"
        );
        assert_eq!(
            render("{{ x | displacement('both') }}", UnitSystem::Oilfield).unwrap(),
            "6.04 ft (1.84 m)"
        );
        assert_eq!(
            render("{{ x | displacement('decimals') }}", UnitSystem::Oilfield).unwrap(),
            "6.04 ft"
        );
        assert_eq!(
            render("{{ rpm | speed }}", UnitSystem::Metric).unwrap(),
            "141 rpm"
        );
        assert_eq!(
            render("{{ 0.125 | percent }}", UnitSystem::Si).unwrap(),
            "12.5 %"
        );
        assert_eq!(
            render("{{ 32474 | group }}", UnitSystem::Si).unwrap(),
            "32,474"
        );
        assert_eq!(
            render("{{ 2.5 | fixed(2) }}", UnitSystem::Si).unwrap(),
            "2.50"
        );
        assert_eq!(
            render("{{ 'torque' | unit }}", UnitSystem::Oilfield).unwrap(),
            "kft·lbf"
        );
    }

    #[test]
    fn a_missing_value_says_so() {
        assert_eq!(
            render("{{ none_value | speed }}", UnitSystem::Si).unwrap(),
            "–"
        );
        assert_eq!(
            render(
                "{{ none_value | speed(missing='none required') }}",
                UnitSystem::Si
            )
            .unwrap(),
            "none required"
        );
    }

    #[test]
    fn an_undefined_value_is_an_error() {
        let e = render("{{ nothing | length }}", UnitSystem::Si).unwrap_err();
        assert_eq!(e.kind(), ErrorKind::UndefinedError, "{e}");
    }

    #[test]
    fn a_wrong_argument_is_an_error() {
        let e = render("{{ true | length }}", UnitSystem::Si).unwrap_err();
        assert!(e.to_string().contains("takes a number"), "{e}");
        // a list's length is its count, as in Jinja
        assert_eq!(
            render("{{ [1, 2] | length }}", UnitSystem::Si).unwrap(),
            "2"
        );
        let e = render("{{ x | length('loud') }}", UnitSystem::Si).unwrap_err();
        assert!(e.to_string().contains("unknown style"), "{e}");
        let e = render("{{ x | length(nothing=1) }}", UnitSystem::Si).unwrap_err();
        assert!(e.to_string().contains("nothing"), "{e}");
    }
}
