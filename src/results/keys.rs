//! The report's headline numbers, each tied to the place in `study.json` it is read from.
//! [`KeyId::path`] is the dotted path; a test resolves every path in a real `study.json`,
//! so a renamed field fails the build's tests instead of showing `?` in a report.

use serde::{Deserialize, Serialize};

use crate::mechanics::MechanicsResult;

/// A headline number of the summary.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum KeyId {
    HookLoadHoisting,
    SurfaceTorque,
    SurfaceTorqueRotating,
    TotalDrag,
    CriticalDisplacement,
    HeaveAmplitude,
    T1,
    T2,
    Twist,
    MinRpmT1,
    MinRpmT2,
    DragReductionAt100Rpm,
}

impl KeyId {
    /// Every key, in the order the summary lists them.
    pub const ALL: [KeyId; 12] = [
        KeyId::HookLoadHoisting,
        KeyId::SurfaceTorque,
        KeyId::SurfaceTorqueRotating,
        KeyId::TotalDrag,
        KeyId::CriticalDisplacement,
        KeyId::HeaveAmplitude,
        KeyId::T1,
        KeyId::T2,
        KeyId::Twist,
        KeyId::MinRpmT1,
        KeyId::MinRpmT2,
        KeyId::DragReductionAt100Rpm,
    ];

    /// The dotted path of the value in `study.json`.
    pub fn path(self) -> &'static str {
        match self {
            KeyId::HookLoadHoisting => "mechanics.surface_tension_hoist_n",
            KeyId::SurfaceTorque => "mechanics.surface_torque_nm",
            KeyId::SurfaceTorqueRotating => "mechanics.surface_torque_rotating_nm",
            KeyId::TotalDrag => "mechanics.total_drag_n",
            KeyId::CriticalDisplacement => "mechanics.critical_displacement_m",
            KeyId::HeaveAmplitude => "heave.amplitude_m",
            KeyId::T1 => "mechanics.windows.t1.duration_s",
            KeyId::T2 => "mechanics.windows.t2.duration_s",
            KeyId::Twist => "mechanics.twist_rad",
            KeyId::MinRpmT1 => "mechanics.windows.t1.min_rpm",
            KeyId::MinRpmT2 => "mechanics.windows.t2.min_rpm",
            KeyId::DragReductionAt100Rpm => "mechanics.drag_reduction_at_100_rpm",
        }
    }

    /// The value in the mechanics result (SI; `None`: unbounded or no requirement).
    pub fn value(self, m: &MechanicsResult) -> Option<f64> {
        match self {
            KeyId::HookLoadHoisting => Some(m.surface_tension_hoist_n),
            KeyId::SurfaceTorque => Some(m.surface_torque_nm),
            KeyId::SurfaceTorqueRotating => Some(m.surface_torque_rotating_nm),
            KeyId::TotalDrag => Some(m.total_drag_n),
            KeyId::CriticalDisplacement => Some(m.critical_displacement_m),
            KeyId::HeaveAmplitude => Some(m.heave_height_m / 2.0),
            KeyId::T1 => m.windows.t1.duration_s,
            KeyId::T2 => m.windows.t2.duration_s,
            KeyId::Twist => Some(m.twist_rad),
            KeyId::MinRpmT1 => m.windows.t1.min_rpm,
            KeyId::MinRpmT2 => m.windows.t2.min_rpm,
            KeyId::DragReductionAt100Rpm => Some(m.drag_reduction_at_100_rpm),
        }
    }
}

/// A headline number and where it lives in `study.json`.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct KeyNumber {
    pub id: KeyId,
    /// SI value; `None` = unbounded / no requirement
    pub value: Option<f64>,
    /// dotted path of the value in `study.json`
    pub key: String,
}

/// Every headline number of a mechanics result.
pub fn key_numbers(m: &MechanicsResult) -> Vec<KeyNumber> {
    KeyId::ALL
        .iter()
        .map(|&id| KeyNumber {
            id,
            value: id.value(m),
            key: id.path().to_string(),
        })
        .collect()
}
