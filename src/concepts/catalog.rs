//! Motor and mud-pump catalogues: RON data (`concepts/catalog/*.ron`), not constants in code.
//! The shipped files are embedded; a user file in the same format replaces them.
//! Every number carries its source in a comment in the data file.

use serde::{Deserialize, Serialize};

use crate::input::{Checker, InputError};
use crate::units::{Kind, M3_PER_GAL};

/// The shipped motor catalogue (Baker Hughes Navi-Drill handbook, thesis appendix E).
pub const MOTORS_RON: &str = include_str!("../../concepts/catalog/motors.ron");
/// The shipped pump catalogue (NOV 12-P-160 table, thesis appendix E).
pub const PUMPS_RON: &str = include_str!("../../concepts/catalog/pumps.ron");
pub const MOTORS_LABEL: &str = "embedded motor catalogue (concepts/catalog/motors.ron)";
pub const PUMPS_LABEL: &str = "embedded pump catalogue (concepts/catalog/pumps.ron)";

// ---------------------------------------------------------------- file format

#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields, rename = "MotorCatalog")]
pub struct MotorCatalogFile {
    pub motors: Vec<MotorFile>,
}

#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct MotorFile {
    pub name: String,
    #[serde(default)]
    pub source: String,
    pub od: String,
    pub flow_min: String,
    pub flow_max: String,
    pub speed_to_flow: String,
    #[serde(default)]
    pub speed_droop: Option<f64>,
    pub no_load_pressure_drop: String,
    pub operating_flow: String,
    pub operational: MotorLimitFile,
    pub maximum: MotorLimitFile,
    #[serde(default)]
    pub mass: Option<String>,
}

#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct MotorLimitFile {
    pub differential_pressure: String,
    pub torque: String,
    #[serde(default)]
    pub power: Option<String>,
}

#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields, rename = "PumpCatalog")]
pub struct PumpCatalogFile {
    pub pumps: Vec<PumpFile>,
}

#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct PumpFile {
    pub name: String,
    #[serde(default)]
    pub source: String,
    pub cylinders: u32,
    pub stroke: String,
    pub rated_input_power: String,
    pub rated_spm: f64,
    pub mechanical_efficiency: f64,
    pub volumetric_efficiency: f64,
    #[serde(default)]
    pub valve_life_flow: Option<String>,
    pub liners: Vec<LinerFile>,
}

#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct LinerFile {
    pub diameter: String,
    pub volume_per_stroke: String,
    pub max_discharge_pressure: String,
}

// ---------------------------------------------------------------- checked, SI

/// A positive displacement motor (section 7.1.1), SI.
#[derive(Clone, Debug, Serialize, PartialEq)]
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
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Liner {
    /// [m]
    pub diameter: f64,
    /// tabulated volume per stroke (all cylinders) [m³]
    pub volume_per_stroke: f64,
    /// [Pa]
    pub max_discharge_pressure: f64,
}

/// A reciprocating mud pump, SI.
#[derive(Clone, Debug, Serialize, PartialEq)]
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
    pub fn liner(&self, diameter: f64) -> Result<&Liner, String> {
        self.liners
            .iter()
            .find(|l| (l.diameter - diameter).abs() < 0.001 * crate::units::M_PER_IN)
            .ok_or_else(|| {
                let list: Vec<String> = self
                    .liners
                    .iter()
                    .map(|l| {
                        format!(
                            "{}",
                            (l.diameter / crate::units::M_PER_IN * 1000.0).round() / 1000.0
                        )
                    })
                    .collect();
                format!(
                    "the {} has no {:.3} in liner (its liners: {} in)",
                    self.name,
                    diameter / crate::units::M_PER_IN,
                    list.join(", ")
                )
            })
    }
}

/// Displacement of a single-acting pump per stroke (all cylinders):
/// V = n · (π/4) · D² · L  [m³]. `cylinders` n, `liner` D [m], `stroke` L [m].
/// (Standard reciprocating-pump displacement; the 12-P-160 table follows it within 0.1 %.)
pub fn displacement_per_stroke(cylinders: u32, liner: f64, stroke: f64) -> f64 {
    cylinders as f64 * std::f64::consts::PI / 4.0 * liner * liner * stroke
}

/// Both catalogues, checked.
#[derive(Clone, Debug, Serialize)]
pub struct Catalogs {
    pub motors: Vec<Motor>,
    pub pumps: Vec<Pump>,
}

impl Catalogs {
    /// The shipped catalogues.
    pub fn embedded() -> Result<Catalogs, InputError> {
        Ok(Catalogs {
            motors: parse_motors(MOTORS_RON, MOTORS_LABEL)?,
            pumps: parse_pumps(PUMPS_RON, PUMPS_LABEL)?,
        })
    }

    /// The shipped catalogues, each replaced by a user file when given.
    pub fn load(
        motors: Option<&std::path::Path>,
        pumps: Option<&std::path::Path>,
    ) -> Result<Catalogs, InputError> {
        let read = |p: &std::path::Path| {
            std::fs::read_to_string(p).map_err(|e| InputError::Io {
                path: p.display().to_string(),
                message: e.to_string(),
            })
        };
        let motors = match motors {
            Some(p) => parse_motors(&read(p)?, &p.display().to_string())?,
            None => parse_motors(MOTORS_RON, MOTORS_LABEL)?,
        };
        let pumps = match pumps {
            Some(p) => parse_pumps(&read(p)?, &p.display().to_string())?,
            None => parse_pumps(PUMPS_RON, PUMPS_LABEL)?,
        };
        Ok(Catalogs { motors, pumps })
    }

    pub fn motor(&self, name: &str) -> Result<&Motor, String> {
        self.motors
            .iter()
            .find(|m| m.name.eq_ignore_ascii_case(name))
            .ok_or_else(|| {
                let names: Vec<&str> = self.motors.iter().map(|m| m.name.as_str()).collect();
                format!(
                    "no motor `{name}` in the catalogue (it has: {})",
                    names.join(", ")
                )
            })
    }

    pub fn pump(&self, name: &str) -> Result<&Pump, String> {
        self.pumps
            .iter()
            .find(|m| m.name.eq_ignore_ascii_case(name))
            .ok_or_else(|| {
                let names: Vec<&str> = self.pumps.iter().map(|m| m.name.as_str()).collect();
                format!(
                    "no pump `{name}` in the catalogue (it has: {})",
                    names.join(", ")
                )
            })
    }
}

fn syntax(origin: &str, e: ron::error::SpannedError) -> InputError {
    InputError::Syntax {
        origin: origin.to_string(),
        line: e.position.line,
        column: e.position.col,
        message: e.code.to_string(),
    }
}

/// Parse and check a motor catalogue.
pub fn parse_motors(text: &str, origin: &str) -> Result<Vec<Motor>, InputError> {
    let file: MotorCatalogFile = crate::input::ron_options()
        .from_str(text)
        .map_err(|e| syntax(origin, e))?;
    let c = Checker { origin };
    if file.motors.is_empty() {
        return Err(c.invalid("`motors` is empty: give at least one motor"));
    }
    file.motors
        .iter()
        .enumerate()
        .map(|(i, m)| check_motor(&c, i, m))
        .collect()
}

fn check_motor(c: &Checker, i: usize, m: &MotorFile) -> Result<Motor, InputError> {
    let f = |name: &str| format!("motors.{i}.{name}");
    let od = c.positive(&f("od"), &m.od, Kind::Length)?;
    let flow_min = c.positive(&f("flow_min"), &m.flow_min, Kind::Flow)?;
    let flow_max = c.positive(&f("flow_max"), &m.flow_max, Kind::Flow)?;
    if flow_max <= flow_min {
        return Err(c.field_error(
            &f("flow_max"),
            format!("\"{}\"", m.flow_max),
            format!("must be larger than flow_min ({})", m.flow_min),
        ));
    }
    let speed_per_flow = c.quantity(&f("speed_to_flow"), &m.speed_to_flow, Kind::SpeedPerFlow)?;
    if speed_per_flow <= 0.0 {
        return Err(c.field_error(&f("speed_to_flow"), format!("\"{}\"", m.speed_to_flow), "must be greater than zero: a motor that does not turn with flow cannot drive the string (e.g. \"0.27 rev/gal\")"));
    }
    let speed_droop = match m.speed_droop {
        Some(d) => {
            if !(d.is_finite() && (0.0..1.0).contains(&d)) {
                return Err(c.field_error(
                    &f("speed_droop"),
                    d,
                    "expected a share of speed in [0, 1)",
                ));
            }
            d
        }
        None => 0.0,
    };
    let no_load_pressure_drop = c.non_negative(
        &f("no_load_pressure_drop"),
        &m.no_load_pressure_drop,
        Kind::Pressure,
    )?;
    let operating_flow = c.positive(&f("operating_flow"), &m.operating_flow, Kind::Flow)?;
    if operating_flow < flow_min * (1.0 - 1e-9) || operating_flow > flow_max * (1.0 + 1e-9) {
        return Err(c.field_error(
            &f("operating_flow"),
            format!("\"{}\"", m.operating_flow),
            format!(
                "must lie in the motor's flow range {} to {}",
                m.flow_min, m.flow_max
            ),
        ));
    }
    let operational_pressure = c.positive(
        &f("operational.differential_pressure"),
        &m.operational.differential_pressure,
        Kind::Pressure,
    )?;
    let operational_torque = c.positive(
        &f("operational.torque"),
        &m.operational.torque,
        Kind::Torque,
    )?;
    let maximum_pressure = c.positive(
        &f("maximum.differential_pressure"),
        &m.maximum.differential_pressure,
        Kind::Pressure,
    )?;
    let maximum_torque = c.positive(&f("maximum.torque"), &m.maximum.torque, Kind::Torque)?;
    if maximum_pressure < operational_pressure {
        return Err(c.field_error(
            &f("maximum.differential_pressure"),
            format!("\"{}\"", m.maximum.differential_pressure),
            "must not be below the operational differential pressure",
        ));
    }
    let operational_power = match &m.operational.power {
        Some(p) => c.positive(&f("operational.power"), p, Kind::Power)?,
        // P = T·ω at the operating point when the data sheet gives no power
        None => operational_torque * speed_per_flow * operating_flow * (1.0 - speed_droop),
    };
    let mass = match &m.mass {
        Some(t) => Some(c.positive(&f("mass"), t, Kind::Mass)?),
        None => None,
    };
    if m.name.trim().is_empty() {
        return Err(c.field_error(&f("name"), "\"\"", "a motor needs a name"));
    }
    Ok(Motor {
        name: m.name.clone(),
        source: m.source.clone(),
        od,
        flow_min,
        flow_max,
        speed_per_flow,
        speed_droop,
        no_load_pressure_drop,
        operating_flow,
        operational_pressure,
        operational_torque,
        operational_power,
        maximum_pressure,
        maximum_torque,
        mass,
    })
}

/// Parse and check a pump catalogue.
pub fn parse_pumps(text: &str, origin: &str) -> Result<Vec<Pump>, InputError> {
    let file: PumpCatalogFile = crate::input::ron_options()
        .from_str(text)
        .map_err(|e| syntax(origin, e))?;
    let c = Checker { origin };
    if file.pumps.is_empty() {
        return Err(c.invalid("`pumps` is empty: give at least one pump"));
    }
    file.pumps
        .iter()
        .enumerate()
        .map(|(i, p)| check_pump(&c, i, p))
        .collect()
}

fn check_pump(c: &Checker, i: usize, p: &PumpFile) -> Result<Pump, InputError> {
    let f = |name: &str| format!("pumps.{i}.{name}");
    if p.cylinders == 0 {
        return Err(c.field_error(&f("cylinders"), 0, "a pump needs at least one cylinder"));
    }
    let stroke = c.positive(&f("stroke"), &p.stroke, Kind::Length)?;
    let rated_input_power =
        c.positive(&f("rated_input_power"), &p.rated_input_power, Kind::Power)?;
    if !(p.rated_spm.is_finite() && p.rated_spm > 0.0) {
        return Err(c.field_error(
            &f("rated_spm"),
            p.rated_spm,
            "expected a pump speed in strokes per minute greater than zero",
        ));
    }
    let mechanical_efficiency = c.number_in(
        &f("mechanical_efficiency"),
        p.mechanical_efficiency,
        0.0,
        1.0,
        true,
    )?;
    let volumetric_efficiency = c.number_in(
        &f("volumetric_efficiency"),
        p.volumetric_efficiency,
        0.0,
        1.0,
        true,
    )?;
    let valve_life_flow = match &p.valve_life_flow {
        Some(t) => Some(c.positive(&f("valve_life_flow"), t, Kind::Flow)?),
        None => None,
    };
    if p.liners.is_empty() {
        return Err(c.field_error(&f("liners"), "[]", "give at least one liner"));
    }
    let mut liners = Vec::with_capacity(p.liners.len());
    for (j, l) in p.liners.iter().enumerate() {
        let g = |name: &str| format!("pumps.{i}.liners.{j}.{name}");
        let diameter = c.positive(&g("diameter"), &l.diameter, Kind::Length)?;
        let volume_per_stroke =
            c.positive(&g("volume_per_stroke"), &l.volume_per_stroke, Kind::Volume)?;
        let max_discharge_pressure = c.positive(
            &g("max_discharge_pressure"),
            &l.max_discharge_pressure,
            Kind::Pressure,
        )?;
        // A tabulated volume far from n·(π/4)·D²·L is a typo (or a wrong unit).
        let v = displacement_per_stroke(p.cylinders, diameter, stroke);
        if (volume_per_stroke / v - 1.0).abs() > 0.05 {
            return Err(c.field_error(
                &g("volume_per_stroke"),
                format!("\"{}\"", l.volume_per_stroke),
                format!("differs by more than 5 % from {} x (pi/4) x D^2 x stroke = {:.3} gal: check the liner, stroke and unit", p.cylinders, v / M3_PER_GAL),
            ));
        }
        liners.push(Liner {
            diameter,
            volume_per_stroke,
            max_discharge_pressure,
        });
    }
    Ok(Pump {
        name: p.name.clone(),
        source: p.source.clone(),
        cylinders: p.cylinders,
        stroke,
        rated_input_power,
        rated_spm: p.rated_spm,
        mechanical_efficiency,
        volumetric_efficiency,
        valve_life_flow,
        liners,
    })
}
