//! The motor and pump catalogues as RON files (`concepts/catalog/*.ron`), checked into
//! [`crate::domain::catalog`] values. The shipped files are embedded; a user file in the
//! same format replaces them (`--motors FILE`, `--pumps FILE`).

use std::path::Path;

use serde::{Deserialize, Serialize};

use super::check::{Checker, Diagnostic, SourceMap};
use super::{parse_ron, read_file, InputError};
use crate::domain::catalog::{displacement_per_stroke, Catalogs, Liner, Motor, Pump};
use crate::units::{Kind, M3_PER_GAL};

/// The shipped motor catalogue (Baker Hughes Navi-Drill handbook, thesis appendix E).
pub const MOTORS_RON: &str = include_str!("../../concepts/catalog/motors.ron");
/// The shipped pump catalogue (NOV 12-P-160 table, thesis appendix E).
pub const PUMPS_RON: &str = include_str!("../../concepts/catalog/pumps.ron");
pub const MOTORS_LABEL: &str = "embedded motor catalogue (concepts/catalog/motors.ron)";
pub const PUMPS_LABEL: &str = "embedded pump catalogue (concepts/catalog/pumps.ron)";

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

/// The shipped catalogues.
pub fn embedded() -> Result<Catalogs, InputError> {
    Ok(Catalogs {
        motors: parse_motors(MOTORS_RON, MOTORS_LABEL)?,
        pumps: parse_pumps(PUMPS_RON, PUMPS_LABEL)?,
    })
}

/// The catalogues a study sizes with: the files its `concepts.pdm_tool.motor_catalog` and
/// `pump_catalog` name (relative to the study's folder), each in the format of the shipped
/// one, or the shipped ones. `read` false: the shipped ones, the study's files unread (a
/// command that sizes nothing).
pub fn of_study(
    c: &Checker,
    concepts: Option<&super::concepts::ConceptsFile>,
    base_dir: Option<&Path>,
    read: bool,
) -> Option<Catalogs> {
    let pdm = concepts.map(|f| &f.pdm_tool);
    let one =
        |field: &str, name: Option<&String>, shipped: &str, label: &str, kind: bool| match name
            .filter(|_| read)
        {
            None => {
                let parsed = if kind {
                    parse_motors_warned(shipped, label).map(|(m, _)| (Some(m), None))
                } else {
                    parse_pumps_warned(shipped, label).map(|(p, _)| (None, Some(p)))
                };
                match parsed {
                    Ok(v) => Some(v),
                    Err(e) => c.invalid(format!("the embedded catalogue: {e}")),
                }
            }
            Some(p) => {
                let resolved = super::resolve(base_dir, p);
                let text = match std::fs::read_to_string(&resolved) {
                    Ok(t) => t,
                    Err(e) => {
                        return c.error(
                            field,
                            format!("\"{p}\""),
                            format!("cannot read {}: {e}", resolved.display()),
                        )
                    }
                };
                let origin = resolved.display().to_string();
                let parsed = if kind {
                    parse_motors_warned(&text, &origin).map(|(m, w)| ((Some(m), None), w))
                } else {
                    parse_pumps_warned(&text, &origin).map(|(p, w)| ((None, Some(p)), w))
                };
                match parsed {
                    Ok((v, warnings)) => {
                        c.absorb(warnings);
                        Some(v)
                    }
                    Err(e) => c.error(field, format!("\"{p}\""), e.to_string()),
                }
            }
        };
    let motors = one(
        "concepts.pdm_tool.motor_catalog",
        pdm.and_then(|p| p.motor_catalog.as_ref()),
        MOTORS_RON,
        MOTORS_LABEL,
        true,
    );
    let pumps = one(
        "concepts.pdm_tool.pump_catalog",
        pdm.and_then(|p| p.pump_catalog.as_ref()),
        PUMPS_RON,
        PUMPS_LABEL,
        false,
    );
    Some(Catalogs {
        motors: motors?.0?,
        pumps: pumps?.1?,
    })
}

/// The shipped catalogues, each replaced by a user file when given.
pub fn load(motors: Option<&Path>, pumps: Option<&Path>) -> Result<Catalogs, InputError> {
    load_warned(motors, pumps).map(|(c, _)| c)
}

/// [`load`] with the user files' values that are outside their plausible range.
pub fn load_warned(
    motors: Option<&Path>,
    pumps: Option<&Path>,
) -> Result<(Catalogs, Vec<Diagnostic>), InputError> {
    let (motors, mut warnings) = match motors {
        Some(p) => parse_motors_warned(&read_file(p)?, &p.display().to_string())?,
        None => parse_motors_warned(MOTORS_RON, MOTORS_LABEL)?,
    };
    let (pumps, more) = match pumps {
        Some(p) => parse_pumps_warned(&read_file(p)?, &p.display().to_string())?,
        None => parse_pumps_warned(PUMPS_RON, PUMPS_LABEL)?,
    };
    warnings.extend(more);
    Ok((Catalogs { motors, pumps }, warnings))
}

/// Parse and check a motor catalogue; every motor's every error at once.
pub fn parse_motors(text: &str, origin: &str) -> Result<Vec<Motor>, InputError> {
    parse_motors_warned(text, origin).map(|(m, _)| m)
}

/// [`parse_motors`] with the values that are legal but outside their plausible range.
pub fn parse_motors_warned(
    text: &str,
    origin: &str,
) -> Result<(Vec<Motor>, Vec<Diagnostic>), InputError> {
    let map = SourceMap::new(text, &[]);
    let file: MotorCatalogFile = parse_ron(text, origin, &map)?;
    let c = Checker::new(origin, Some(&map));
    let motors = if file.motors.is_empty() {
        c.invalid("`motors` is empty: give at least one motor")
    } else {
        let checked: Vec<Option<Motor>> = file
            .motors
            .iter()
            .enumerate()
            .map(|(i, m)| check_motor(&c, i, m))
            .collect();
        checked.into_iter().collect()
    };
    Ok(c.finish(motors)?)
}

fn check_motor(c: &Checker, i: usize, m: &MotorFile) -> Option<Motor> {
    let f = |name: &str| format!("motors.{i}.{name}");
    let name = if m.name.trim().is_empty() {
        c.error(&f("name"), "\"\"", "a motor needs a name")
    } else {
        Some(m.name.clone())
    };
    let od = c.measure(&f("od"), &m.od, Kind::Length);
    let flow_min = c.measure(&f("flow_min"), &m.flow_min, Kind::Flow);
    let flow_max = c.measure(&f("flow_max"), &m.flow_max, Kind::Flow);
    if let (Some(lo), Some(hi)) = (flow_min, flow_max) {
        if hi <= lo {
            c.error::<()>(
                &f("flow_max"),
                format!("\"{}\"", m.flow_max),
                format!("must be larger than flow_min ({})", m.flow_min),
            );
        }
    }
    let speed_per_flow = c
        .quantity(&f("speed_to_flow"), &m.speed_to_flow, Kind::SpeedPerFlow)
        .and_then(|v| {
            if v > 0.0 {
                Some(v)
            } else {
                c.error(&f("speed_to_flow"), format!("\"{}\"", m.speed_to_flow), "must be greater than zero: a motor that does not turn with flow cannot drive the string (e.g. \"0.27 rev/gal\")")
            }
        });
    let speed_droop = match m.speed_droop {
        Some(d) => c.number(&f("speed_droop"), d),
        None => Some(0.0),
    };
    let no_load_pressure_drop = c
        .quantity(
            &f("no_load_pressure_drop"),
            &m.no_load_pressure_drop,
            Kind::Pressure,
        )
        .and_then(|v| {
            if v >= 0.0 {
                Some(v)
            } else {
                c.error(
                    &f("no_load_pressure_drop"),
                    format!("\"{}\"", m.no_load_pressure_drop),
                    "must not be negative",
                )
            }
        });
    let operating_flow = c.measure(&f("operating_flow"), &m.operating_flow, Kind::Flow);
    if let (Some(q), Some(lo), Some(hi)) = (operating_flow, flow_min, flow_max) {
        if q < lo * (1.0 - 1e-9) || q > hi * (1.0 + 1e-9) {
            c.error::<()>(
                &f("operating_flow"),
                format!("\"{}\"", m.operating_flow),
                format!(
                    "must lie in the motor's flow range {} to {}",
                    m.flow_min, m.flow_max
                ),
            );
        }
    }
    let positive = |field: &str, text: &str, kind: Kind| {
        c.quantity(field, text, kind).and_then(|v| {
            if v > 0.0 {
                c.in_envelope(field, v, &format!("\"{text}\""))
            } else {
                c.error(
                    field,
                    format!("\"{text}\""),
                    format!("must be greater than zero ({})", kind.examples()),
                )
            }
        })
    };
    let operational_pressure = positive(
        &f("operational.differential_pressure"),
        &m.operational.differential_pressure,
        Kind::Pressure,
    );
    let operational_torque = positive(
        &f("operational.torque"),
        &m.operational.torque,
        Kind::Torque,
    );
    let maximum_pressure = positive(
        &f("maximum.differential_pressure"),
        &m.maximum.differential_pressure,
        Kind::Pressure,
    );
    let maximum_torque = positive(&f("maximum.torque"), &m.maximum.torque, Kind::Torque);
    if let (Some(op), Some(mx)) = (operational_pressure, maximum_pressure) {
        if mx < op {
            c.error::<()>(
                &f("maximum.differential_pressure"),
                format!("\"{}\"", m.maximum.differential_pressure),
                "must not be below the operational differential pressure",
            );
        }
    }
    let operational_power = match &m.operational.power {
        Some(p) => positive(&f("operational.power"), p, Kind::Power),
        // P = T·ω at the operating point when the data sheet gives no power
        None => match (
            operational_torque,
            speed_per_flow,
            operating_flow,
            speed_droop,
        ) {
            (Some(t), Some(k), Some(q), Some(d)) => Some(t * k * q * (1.0 - d)),
            _ => None,
        },
    };
    let mass = match &m.mass {
        Some(t) => c.measure(&f("mass"), t, Kind::Mass).map(Some),
        None => Some(None),
    };
    Some(Motor {
        name: name?,
        source: m.source.clone(),
        od: od?,
        flow_min: flow_min?,
        flow_max: flow_max?,
        speed_per_flow: speed_per_flow?,
        speed_droop: speed_droop?,
        no_load_pressure_drop: no_load_pressure_drop?,
        operating_flow: operating_flow?,
        operational_pressure: operational_pressure?,
        operational_torque: operational_torque?,
        operational_power: operational_power?,
        maximum_pressure: maximum_pressure?,
        maximum_torque: maximum_torque?,
        mass: mass?,
    })
}

/// Parse and check a pump catalogue; every pump's every error at once.
pub fn parse_pumps(text: &str, origin: &str) -> Result<Vec<Pump>, InputError> {
    parse_pumps_warned(text, origin).map(|(p, _)| p)
}

/// [`parse_pumps`] with the values that are legal but outside their plausible range.
pub fn parse_pumps_warned(
    text: &str,
    origin: &str,
) -> Result<(Vec<Pump>, Vec<Diagnostic>), InputError> {
    let map = SourceMap::new(text, &[]);
    let file: PumpCatalogFile = parse_ron(text, origin, &map)?;
    let c = Checker::new(origin, Some(&map));
    let pumps = if file.pumps.is_empty() {
        c.invalid("`pumps` is empty: give at least one pump")
    } else {
        let checked: Vec<Option<Pump>> = file
            .pumps
            .iter()
            .enumerate()
            .map(|(i, p)| check_pump(&c, i, p))
            .collect();
        checked.into_iter().collect()
    };
    Ok(c.finish(pumps)?)
}

fn check_pump(c: &Checker, i: usize, p: &PumpFile) -> Option<Pump> {
    let f = |name: &str| format!("pumps.{i}.{name}");
    let cylinders = if p.cylinders == 0 {
        c.error(&f("cylinders"), 0, "a pump needs at least one cylinder")
    } else {
        c.count(&f("cylinders"), p.cylinders as u64)
            .map(|_| p.cylinders)
    };
    let stroke = c.measure(&f("stroke"), &p.stroke, Kind::Length);
    let rated_input_power = c
        .quantity(&f("rated_input_power"), &p.rated_input_power, Kind::Power)
        .and_then(|v| {
            if v > 0.0 {
                Some(v)
            } else {
                c.error(
                    &f("rated_input_power"),
                    format!("\"{}\"", p.rated_input_power),
                    "must be greater than zero",
                )
            }
        });
    let rated_spm = c.number(&f("rated_spm"), p.rated_spm);
    let mechanical_efficiency = c.number(&f("mechanical_efficiency"), p.mechanical_efficiency);
    let volumetric_efficiency = c.number(&f("volumetric_efficiency"), p.volumetric_efficiency);
    let valve_life_flow = match &p.valve_life_flow {
        Some(t) => c
            .quantity(&f("valve_life_flow"), t, Kind::Flow)
            .and_then(|v| {
                if v > 0.0 {
                    Some(Some(v))
                } else {
                    c.error(
                        &f("valve_life_flow"),
                        format!("\"{t}\""),
                        "must be greater than zero",
                    )
                }
            }),
        None => Some(None),
    };
    let liners = if p.liners.is_empty() {
        c.error(&f("liners"), "[]", "give at least one liner")
    } else {
        let checked: Vec<Option<Liner>> = p
            .liners
            .iter()
            .enumerate()
            .map(|(j, l)| {
                let g = |name: &str| format!("pumps.{i}.liners.{j}.{name}");
                let diameter = c.measure(&g("diameter"), &l.diameter, Kind::Length);
                let volume_per_stroke = c
                    .quantity(&g("volume_per_stroke"), &l.volume_per_stroke, Kind::Volume)
                    .and_then(|v| if v > 0.0 { Some(v) } else { c.error(&g("volume_per_stroke"), format!("\"{}\"", l.volume_per_stroke), "must be greater than zero") });
                let max_discharge_pressure = c.measure(
                    &g("max_discharge_pressure"),
                    &l.max_discharge_pressure,
                    Kind::Pressure,
                );
                // A tabulated volume far from n·(π/4)·D²·L is a typo (or a wrong unit).
                if let (Some(n), Some(d), Some(s), Some(v)) = (cylinders, diameter, stroke, volume_per_stroke) {
                    let expected = displacement_per_stroke(n, d, s);
                    if (v / expected - 1.0).abs() > 0.05 {
                        c.error::<()>(
                            &g("volume_per_stroke"),
                            format!("\"{}\"", l.volume_per_stroke),
                            format!("differs by more than 5 % from {n} x (pi/4) x D^2 x stroke = {:.3} gal: check the liner, stroke and unit", expected / M3_PER_GAL),
                        );
                    }
                }
                Some(Liner {
                    diameter: diameter?,
                    volume_per_stroke: volume_per_stroke?,
                    max_discharge_pressure: max_discharge_pressure?,
                })
            })
            .collect();
        checked.into_iter().collect()
    };
    Some(Pump {
        name: p.name.clone(),
        source: p.source.clone(),
        cylinders: cylinders?,
        stroke: stroke?,
        rated_input_power: rated_input_power?,
        rated_spm: rated_spm?,
        mechanical_efficiency: mechanical_efficiency?,
        volumetric_efficiency: volumetric_efficiency?,
        valve_life_flow: valve_life_flow?,
        liners: liners?,
    })
}
