//! The study in words: the report's title (the study and its well) and the settings that
//! differ from the thesis's base case, with both values and the reason.

use crate::domain::operability::RaoSource;
use crate::domain::vibration::BitCondition;
use crate::domain::WellKind;
use crate::results::differences::{DifferenceReason, SettingDifference, SettingValue};
use crate::results::Inputs;
use crate::units::Kind;

use super::units::{self, Quantity as Q, UnitSystem};

/// The report's title: the study's name and its well — "Default study — J-shaped well,
/// 18,000 ft MD, 80° inclination".
pub fn title(i: &Inputs, u: UnitSystem) -> String {
    let well = match i.well_kind {
        WellKind::JShape => "J-shaped well",
        WellKind::Survey => "well from a survey",
    };
    format!(
        "{} — {well}, {} MD, {:.0}° inclination",
        i.name,
        units::prose(i.total_depth_m, Q::Length, u),
        i.max_inclination_deg
    )
}

fn quantity(kind: Option<Kind>) -> Q {
    match kind {
        Some(Kind::Length) => Q::Length,
        Some(Kind::Time) => Q::Time,
        Some(Kind::Torque) => Q::Torque,
        Some(Kind::Pressure) => Q::Pressure,
        Some(Kind::Density) => Q::Density,
        Some(Kind::RotationalSpeed) => Q::AngularSpeed,
        _ => Q::Ratio,
    }
}

/// A setting's value as a person reads it.
pub fn value(v: &SettingValue, u: UnitSystem) -> String {
    match v {
        SettingValue::Quantity { value, unit } => units::prose(*value, quantity(*unit), u),
        SettingValue::Range { low, high, unit } => format!(
            "{} to {}",
            units::prose(*low, quantity(*unit), u),
            units::prose(*high, quantity(*unit), u)
        ),
        SettingValue::Bit { bit } => match bit {
            BitCondition::Prescribed => "prescribed (drilling, eq. 6.39)".into(),
            BitCondition::FreeWithBhaInertia { .. } => {
                "free, with the BHA's inertia (off bottom)".into()
            }
        },
        SettingValue::Vessel { source, file } => match (source, file) {
            (RaoSource::DefaultSemi, _) => {
                "the program's one-degree-of-freedom semi-submersible (T_n 20 s, ζ 0.25)".into()
            }
            (RaoSource::OneDof, _) => "a one-degree-of-freedom model".into(),
            (RaoSource::Table, Some(f)) => format!("the RAO table {f}"),
            (RaoSource::Table, None) => "the study's RAO table".into(),
        },
        SettingValue::NotGiven => "not given".into(),
    }
}

/// Why a setting differs, as a person reads it.
pub fn reason(r: &DifferenceReason) -> String {
    match r {
        DifferenceReason::DefaultStudy { reason } => reason.clone(),
        DifferenceReason::Study => "set by this study".into(),
        DifferenceReason::ProgramDefault { source } if source.trim().is_empty() => {
            "the program's default".into()
        }
        DifferenceReason::ProgramDefault { source } => format!("the program's default: {source}"),
    }
}

/// One difference as a table row: setting, thesis, this study, why.
pub fn difference_row(d: &SettingDifference, u: UnitSystem) -> [String; 4] {
    [
        d.setting.clone(),
        value(&d.thesis, u),
        value(&d.study, u),
        reason(&d.reason),
    ]
}
