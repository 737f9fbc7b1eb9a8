//! The settings of a study that differ from the thesis's base case, each with both values
//! and why it differs: the default study's own reason ([`crate::input::DEFAULT_STUDY_REASONS`]),
//! the study file's choice, or the program's default where the thesis sets the value and the
//! study leaves it out. The report lists them, so a reader sees what the answer rests on
//! beyond the thesis.

use serde::{Deserialize, Serialize};

use crate::domain::operability::RaoSource;
use crate::domain::vibration::BitCondition;
use crate::domain::Study;
use crate::units::Kind;

/// One setting's value, typed.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum SettingValue {
    /// a number, SI, with its dimension (`None`: a plain number)
    Quantity { value: f64, unit: Option<Kind> },
    /// a range (low, high), SI
    Range {
        low: f64,
        high: f64,
        unit: Option<Kind>,
    },
    /// the bit in the torsional model
    Bit { bit: BitCondition },
    /// the vessel's heave RAO, with its table's file when it comes from one
    Vessel {
        source: RaoSource,
        file: Option<String>,
    },
    /// the study leaves it out and the program has no default
    NotGiven,
}

/// Why a setting differs from the thesis's.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum DifferenceReason {
    /// the embedded default study's reason, with its source
    DefaultStudy { reason: String },
    /// the study file sets it
    Study,
    /// the thesis's file sets it and this study leaves it to the program's default
    ProgramDefault { source: String },
}

/// One setting that differs from the thesis.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct SettingDifference {
    /// the study-file field (dotted path)
    pub setting: String,
    pub thesis: SettingValue,
    pub study: SettingValue,
    pub reason: DifferenceReason,
}

fn q(value: f64, unit: Option<Kind>) -> SettingValue {
    SettingValue::Quantity { value, unit }
}

/// The settings compared, each read from a checked study.
type Reader = fn(&Study) -> SettingValue;

const SETTINGS: &[(&str, Reader)] = &[
    ("well.total_depth", |s| q(s.total_depth, Some(Kind::Length))),
    ("friction", |s| q(s.friction, None)),
    ("buoyancy_factor", |s| q(s.buoyancy_factor, None)),
    ("heave.height", |s| q(s.heave.height, Some(Kind::Length))),
    ("heave.period", |s| q(s.heave.period, Some(Kind::Time))),
    ("restore_fraction", |s| q(s.restore_fraction, None)),
    ("concepts.connection.stand_length", |s| {
        q(s.concepts.connection.stand_length, Some(Kind::Length))
    }),
    ("concepts.connection.lost_time_per_event", |s| {
        match s.concepts.connection.lost_time_per_event {
            Some(v) => q(v, Some(Kind::Time)),
            None => SettingValue::NotGiven,
        }
    }),
    ("concepts.connection.rig_rate_usd_per_day", |s| {
        q(s.concepts.connection.rig_rate_usd_per_day, None)
    }),
    ("concepts.economics.wells", |s| {
        q(s.concepts.economics.wells, None)
    }),
    ("vibration.bit", |s| SettingValue::Bit {
        bit: s.vibration.bit,
    }),
    ("vibration.excitations_per_rotation", |s| {
        q(s.vibration.excitations_per_rotation, None)
    }),
    ("operability.rao", |s| SettingValue::Vessel {
        source: s.operability.rao_source,
        file: s.operability.rao_file.clone(),
    }),
    ("operability.trips_per_well", |s| {
        q(s.operability.trips_per_well, None)
    }),
    ("sensitivity.friction", |s| SettingValue::Range {
        low: s.sensitivity.friction.low,
        high: s.sensitivity.friction.high,
        unit: None,
    }),
];

fn same(a: &SettingValue, b: &SettingValue) -> bool {
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-9 * x.abs().max(y.abs()).max(1.0);
    match (a, b) {
        (SettingValue::Quantity { value: x, .. }, SettingValue::Quantity { value: y, .. }) => {
            close(*x, *y)
        }
        (
            SettingValue::Range {
                low: a0, high: a1, ..
            },
            SettingValue::Range {
                low: b0, high: b1, ..
            },
        ) => close(*a0, *b0) && close(*a1, *b1),
        _ => a == b,
    }
}

/// The dotted `field` of the study file as written, when it is set.
fn written_at<'a>(file: &'a serde_json::Value, field: &str) -> Option<&'a serde_json::Value> {
    let mut v = file;
    for part in field.split('.') {
        match v.get(part) {
            Some(next) if !next.is_null() => v = next,
            _ => return None,
        }
    }
    Some(v)
}

/// Is the dotted `field` set in the study file as written?
fn given(file: &serde_json::Value, field: &str) -> bool {
    written_at(file, field).is_some()
}

/// The default study's file as written (`concepts/default.ron`), to tell a study that keeps
/// one of its settings — a copy `stickslip init` wrote, or the file itself — from one that
/// sets its own.
fn default_written() -> serde_json::Value {
    let text = crate::input::DEFAULT_STUDY_FILE;
    let map = crate::input::SourceMap::new(text, &[]);
    crate::input::parse_ron::<crate::input::StudyFile>(text, "concepts/default.ron", &map)
        .ok()
        .and_then(|f| serde_json::to_value(f).ok())
        .unwrap_or(serde_json::Value::Null)
}

/// The settings of `study` (loaded from `file`, `is_default`: the embedded default study)
/// that differ from the thesis's base case `thesis`. A setting the study keeps at the default
/// study's value, as written, carries the default study's reason.
pub fn differences(
    study: &Study,
    file: &crate::input::StudyFile,
    is_default: bool,
    thesis: &Study,
) -> Vec<SettingDifference> {
    let written = serde_json::to_value(file).unwrap_or(serde_json::Value::Null);
    let default = default_written();
    // the study keeps the default study's value of `f` as written
    let keeps_default = |f: &str| {
        written_at(&written, f).is_some() && written_at(&written, f) == written_at(&default, f)
    };
    // `well.total_depth` sits inside the well's variant in the file
    let field_given = |f: &str| match f {
        "well.total_depth" => true,
        "operability.rao" => {
            given(&written, "operability.rao")
                || given(&written, "operability.natural_period")
                || given(&written, "operability.damping_ratio")
        }
        _ => given(&written, f),
    };
    SETTINGS
        .iter()
        .filter_map(|(setting, read)| {
            let (a, b) = (read(thesis), read(study));
            if same(&a, &b) {
                return None;
            }
            let reason = match crate::input::default_study_reason(setting) {
                Some(r) if is_default || keeps_default(setting) => DifferenceReason::DefaultStudy {
                    reason: r.to_string(),
                },
                _ if field_given(setting) => DifferenceReason::Study,
                _ => DifferenceReason::ProgramDefault {
                    source: crate::input::envelope::lookup(setting)
                        .map(|r| r.source.to_string())
                        .unwrap_or_default(),
                },
            };
            Some(SettingDifference {
                setting: setting.to_string(),
                thesis: a,
                study: b,
                reason,
            })
        })
        .collect()
}
