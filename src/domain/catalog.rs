//! Motor and mud-pump catalogues, checked, SI. The data live in `concepts/catalog/*.ron`
//! (every number with its source); [`crate::input::catalog`] reads them.

use serde::{Deserialize, Serialize};

/// A positive displacement motor (section 7.1.1), SI.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Motor {
    pub name: String,
    pub source: String,
    /// outer diameter [m]
    pub od: f64,
    /// [m³/s]
    pub flow_min: f64,
    /// [m³/s]
    pub flow_max: f64,
    /// speed per flow at no load [rad/m³]
    pub speed_per_flow: f64,
    /// share of speed lost at the operational differential pressure [-]
    pub speed_droop: f64,
    /// [Pa]
    pub no_load_pressure_drop: f64,
    /// [m³/s]
    pub operating_flow: f64,
    /// continuous differential pressure limit [Pa]
    pub operational_pressure: f64,
    /// torque at the operational differential pressure [N·m]
    pub operational_torque: f64,
    /// rated power output [W]
    pub operational_power: f64,
    /// short-time differential pressure limit [Pa]
    pub maximum_pressure: f64,
    /// [N·m]
    pub maximum_torque: f64,
    /// [kg]
    pub mass: Option<f64>,
}

/// One liner of a pump table, SI.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Liner {
    /// [m]
    pub diameter: f64,
    /// tabulated volume per stroke (all cylinders) [m³]
    pub volume_per_stroke: f64,
    /// [Pa]
    pub max_discharge_pressure: f64,
}

/// A reciprocating mud pump, SI.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Pump {
    pub name: String,
    pub source: String,
    pub cylinders: u32,
    /// [m]
    pub stroke: f64,
    /// [W]
    pub rated_input_power: f64,
    /// [strokes/min]
    pub rated_spm: f64,
    pub mechanical_efficiency: f64,
    pub volumetric_efficiency: f64,
    /// flow per pump above which valve life suffers [m³/s]
    pub valve_life_flow: Option<f64>,
    pub liners: Vec<Liner>,
}

impl Pump {
    /// The liner of diameter `diameter` [m] (within 0.001 in), or an error listing the table.
    pub fn liner(&self, diameter: f64) -> Result<&Liner, CatalogError> {
        self.liners
            .iter()
            .find(|l| (l.diameter - diameter).abs() < 0.001 * crate::units::M_PER_IN)
            .ok_or_else(|| CatalogError::NoLiner {
                pump: self.name.clone(),
                diameter_m: diameter,
                liners_m: self.liners.iter().map(|l| l.diameter).collect(),
            })
    }
}

/// A name or size the catalogues do not hold.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum CatalogError {
    #[error("no motor `{name}` in the catalogue (it has: {})", .available.join(", "))]
    NoMotor {
        name: String,
        available: Vec<String>,
    },
    #[error("no pump `{name}` in the catalogue (it has: {})", .available.join(", "))]
    NoPump {
        name: String,
        available: Vec<String>,
    },
    #[error("the {pump} has no {:.3} in liner (its liners: {} in)", .diameter_m / crate::units::M_PER_IN, inches(.liners_m))]
    NoLiner {
        pump: String,
        diameter_m: f64,
        liners_m: Vec<f64>,
    },
}

/// Liner diameters [m] as a list in inches, rounded to 0.001 in.
fn inches(liners: &[f64]) -> String {
    liners
        .iter()
        .map(|d| format!("{}", (d / crate::units::M_PER_IN * 1000.0).round() / 1000.0))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Displacement of a single-acting pump per stroke (all cylinders):
/// V = n · (π/4) · D² · L  [m³]. `cylinders` n, `liner` D [m], `stroke` L [m].
/// (Standard reciprocating-pump displacement; the 12-P-160 table follows it within 0.1 %.)
pub fn displacement_per_stroke(cylinders: u32, liner: f64, stroke: f64) -> f64 {
    cylinders as f64 * std::f64::consts::PI / 4.0 * liner * liner * stroke
}

/// Both catalogues, checked.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Catalogs {
    pub motors: Vec<Motor>,
    pub pumps: Vec<Pump>,
}

impl Catalogs {
    pub fn motor(&self, name: &str) -> Result<&Motor, CatalogError> {
        self.motors
            .iter()
            .find(|m| m.name.eq_ignore_ascii_case(name))
            .ok_or_else(|| CatalogError::NoMotor {
                name: name.to_string(),
                available: self.motors.iter().map(|m| m.name.clone()).collect(),
            })
    }

    pub fn pump(&self, name: &str) -> Result<&Pump, CatalogError> {
        self.pumps
            .iter()
            .find(|m| m.name.eq_ignore_ascii_case(name))
            .ok_or_else(|| CatalogError::NoPump {
                name: name.to_string(),
                available: self.pumps.iter().map(|m| m.name.clone()).collect(),
            })
    }
}
