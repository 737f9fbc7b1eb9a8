//! The three tool concepts of thesis chapter 7 as parametric models fed by the mechanics
//! core: the downhole PDM tool with its mud pumps ([`pdm_tool`]), the swivel sub
//! ([`swivel_sub`]) and the rotating iron roughneck ([`rotating_irn`]); each answers "does
//! it work, with what margin", and [`connection`] says what it costs in connection time.
//!
//! [`evaluate`] is the entry point: `Study` + `MechanicsResult` → [`ConceptResults`].

pub mod catalog;
pub mod connection;
pub mod pdm_tool;
pub mod rotating_irn;
pub mod swivel_sub;

use serde::{Deserialize, Serialize};

use crate::input::{Checker, InputError, Study};
use crate::mechanics::MechanicsResult;
use crate::units::Kind;
use catalog::Catalogs;
use pdm_tool::{
    Arrangement, DesignSpace, PumpChoice, Requirement, Search, Sizing, Stack, ToolLimits,
};
use rotating_irn::{IrnSettings, RotatingIrnResult};
use swivel_sub::{SlipInterval, SwivelSettings, SwivelSubResult};

use crate::units::RAD_PER_S_PER_RPM as RPM;

/// One requirement-against-capacity check; margin = capacity / requirement − 1.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Check {
    pub name: String,
    pub requirement: f64,
    pub capacity: f64,
    pub unit: String,
    /// `None` when the requirement is zero (nothing to meet)
    pub margin: Option<f64>,
    pub pass: bool,
}

impl Check {
    /// A check that passes when `requirement` ≤ `capacity` (both in `unit`).
    pub fn new(name: &str, requirement: f64, capacity: f64, unit: &str) -> Check {
        let margin = if requirement > 0.0 {
            Some(capacity / requirement - 1.0)
        } else {
            None
        };
        Check {
            name: name.to_string(),
            requirement,
            capacity,
            unit: unit.to_string(),
            margin,
            pass: requirement <= capacity,
        }
    }
}

// ---------------------------------------------------------------- the study file's section

/// `concepts: (...)` in the study file. Every field is optional; the defaults are the
/// thesis's numbers where it gives them, and stated assumptions where it does not.
#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ConceptsFile {
    /// where the speed requirement is taken: the study's TD (default) or the worst bit depth
    /// of the slip interval
    #[serde(default)]
    pub requirement_basis: Option<RequirementBasis>,
    /// torque the tools must deliver; default: the mechanics core's (at the PDM's install depth)
    #[serde(default)]
    pub required_torque: Option<String>,
    /// speed the tools must hold; default: the minimum RPM for T1
    #[serde(default)]
    pub required_rpm: Option<String>,
    /// make-up torque of the drill-pipe connections (thesis 7.1.2: 59,090 N·m)
    #[serde(default)]
    pub make_up_torque: Option<String>,
    /// break-out torque / make-up torque (thesis 7.1.2: 0.8–0.9; default 0.8)
    #[serde(default)]
    pub breakout_fraction: Option<f64>,
    /// top of the slip interval; default the kick-off point
    #[serde(default)]
    pub interval_top: Option<String>,
    /// bottom of the slip interval; default where x_crit reaches 2A, or TD
    #[serde(default)]
    pub interval_bottom: Option<String>,
    #[serde(default)]
    pub connection: ConnectionFile,
    #[serde(default)]
    pub pdm_tool: PdmToolFile,
    #[serde(default)]
    pub swivel_sub: SwivelSubFile,
    #[serde(default)]
    pub rotating_irn: RotatingIrnFile,
}

#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ConnectionFile {
    /// chapter 8: 30 ft
    #[serde(default)]
    pub stand_length: Option<String>,
    /// chapter 8: 500,000 USD/day
    #[serde(default)]
    pub rig_rate_usd_per_day: Option<f64>,
    /// Table 10: seamless top drive ↔ RKB transition, 5 s each stand (all three concepts)
    #[serde(default)]
    pub transition: Option<String>,
    /// Table 10: swivel activate/deactivate, 10 s each stand
    #[serde(default)]
    pub swivel_activation: Option<String>,
    /// Table 10: rotating-IRN make-up, 10 s each stand
    #[serde(default)]
    pub irn_make_up: Option<String>,
}

#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct PdmToolFile {
    /// measured depth of the tool (default 100 m: in the riser, section 7.1.2)
    #[serde(default)]
    pub install_depth: Option<String>,
    /// frictional pressure loss of the rest of the circulating system (default 2000 psi, an assumption)
    #[serde(default)]
    pub circulating_loss: Option<String>,
    /// planetary-stage efficiency (0, 1] (default 1: the thesis's example is lossless)
    #[serde(default)]
    pub gear_efficiency: Option<f64>,
    /// a fixed stack: motor name, count, arrangement, gear ratio, flow per motor
    #[serde(default)]
    pub motor: Option<String>,
    #[serde(default)]
    pub motors: Option<u32>,
    #[serde(default)]
    pub arrangement: Option<Arrangement>,
    #[serde(default)]
    pub gear_ratio: Option<f64>,
    #[serde(default)]
    pub flow: Option<String>,
    /// search bounds: most motors on the planetary (default 6), gear ratios, flow step
    #[serde(default)]
    pub max_motors: Option<u32>,
    #[serde(default)]
    pub gear_ratios: Option<Vec<f64>>,
    #[serde(default)]
    pub flow_step: Option<String>,
    /// pumps: model name, fixed count, how many the rig has (default 3), liner, speed
    #[serde(default)]
    pub pump: Option<String>,
    #[serde(default)]
    pub pumps: Option<u32>,
    #[serde(default)]
    pub pumps_available: Option<u32>,
    #[serde(default)]
    pub liner: Option<String>,
    #[serde(default)]
    pub spm: Option<f64>,
    /// pump speed rounding (default 1 spm)
    #[serde(default)]
    pub spm_step: Option<f64>,
    /// make up and test the tool, each run (Table 10: 10 min)
    #[serde(default)]
    pub installation_per_run: Option<String>,
    /// Table 10: downhole motor, 200 kg
    #[serde(default)]
    pub mass: Option<String>,
}

#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SwivelSubFile {
    /// default: the make-up torque
    #[serde(default)]
    pub locked_torque_rating: Option<String>,
    /// default 1 s (an assumption: "a matter of seconds", section 7.2)
    #[serde(default)]
    pub activation_stop: Option<String>,
    /// default 0.1 (plain bearing, an assumption)
    #[serde(default)]
    pub bearing_friction: Option<f64>,
    /// default 5 in (an assumption)
    #[serde(default)]
    pub bearing_diameter: Option<String>,
    /// Table 10: 30 kg
    #[serde(default)]
    pub unit_mass: Option<String>,
    /// default 8,000 USD (an assumption)
    #[serde(default)]
    pub unit_cost_usd: Option<f64>,
}

#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct RotatingIrnFile {
    #[serde(default)]
    pub rkb_max_speed: Option<String>,
    #[serde(default)]
    pub rkb_max_torque: Option<String>,
    #[serde(default)]
    pub rkb_power: Option<String>,
    #[serde(default)]
    pub tong_make_up: Option<String>,
    #[serde(default)]
    pub tong_break_out: Option<String>,
    /// section 7.3: 80 → 60 / 100 rpm, 20 rpm
    #[serde(default)]
    pub spin_speed_difference: Option<String>,
    #[serde(default)]
    pub thread_turns: Option<f64>,
    #[serde(default)]
    pub top_drive_max_speed: Option<String>,
    /// Table 10: 1000 kg
    #[serde(default)]
    pub mass: Option<String>,
    /// Table 10: 4 hours
    #[serde(default)]
    pub installation: Option<String>,
}

/// Where the speed requirement is taken.
#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum RequirementBasis {
    /// the minimum RPM for T1 of the study as given (bit at TD): the thesis's basis
    #[default]
    TotalDepth,
    /// the largest minimum RPM for T1 over the bit depths of the slip interval (the minimum
    /// RPM falls with string length, section 5.3.2, so shallower connections need more)
    Interval,
}

// ---------------------------------------------------------------- checked settings, SI

#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct ConnectionSettings {
    /// [m]
    pub stand_length: f64,
    pub rig_rate_usd_per_day: f64,
    /// [s]
    pub transition: f64,
    /// [s]
    pub swivel_activation: f64,
    /// [s]
    pub irn_make_up: f64,
}

#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct PdmSettings {
    /// [m]
    pub install_depth: f64,
    /// [Pa]
    pub circulating_loss: f64,
    pub gear_efficiency: f64,
    pub motor: Option<String>,
    pub motors: Option<u32>,
    pub arrangement: Option<Arrangement>,
    pub gear_ratio: Option<f64>,
    /// [m³/s]
    pub flow: Option<f64>,
    pub max_motors: u32,
    pub gear_ratios: Vec<f64>,
    /// [m³/s]
    pub flow_step: f64,
    pub pump: Option<String>,
    pub pumps: Option<u32>,
    pub pumps_available: u32,
    /// [m]
    pub liner: Option<f64>,
    pub spm: Option<f64>,
    pub spm_step: f64,
    /// [s]
    pub installation_per_run: f64,
    /// [kg]
    pub mass: f64,
}

/// All concept settings, checked, SI.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct ConceptSettings {
    pub requirement_basis: RequirementBasis,
    /// [N·m]
    pub required_torque: Option<f64>,
    /// [rad/s]
    pub required_speed: Option<f64>,
    /// [N·m]
    pub make_up_torque: f64,
    pub breakout_fraction: f64,
    /// [m]
    pub interval_top: Option<f64>,
    /// [m]
    pub interval_bottom: Option<f64>,
    pub connection: ConnectionSettings,
    pub pdm: PdmSettings,
    pub swivel: SwivelSettings,
    pub irn: IrnSettings,
}

/// Default planetary ratios searched (single planetary stages run ≈ 3–10; 1 = direct drive).
pub const DEFAULT_GEAR_RATIOS: [f64; 13] = [
    1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0, 6.0, 7.0, 8.0, 10.0,
];

fn opt_q(
    c: &Checker,
    field: &str,
    v: &Option<String>,
    kind: Kind,
    default: &str,
    positive: bool,
) -> Result<f64, InputError> {
    let text = v.as_deref().unwrap_or(default);
    if positive {
        c.positive(field, text, kind)
    } else {
        c.non_negative(field, text, kind)
    }
}

fn opt_some(
    c: &Checker,
    field: &str,
    v: &Option<String>,
    kind: Kind,
) -> Result<Option<f64>, InputError> {
    v.as_deref().map(|t| c.positive(field, t, kind)).transpose()
}

/// A gear ratio: a planetary stage reduces speed, so i ≥ 1.
pub fn check_gear_ratio(c: &Checker, field: &str, i: f64) -> Result<f64, InputError> {
    if !(i.is_finite() && i >= 1.0) {
        return Err(c.field_error(field, i, "expected a gear ratio of at least 1 (a planetary stage reduces speed: output = motor speed / ratio)"));
    }
    Ok(i)
}

/// Check the study's `concepts` section (absent: all defaults).
pub fn settings(study: &Study) -> Result<ConceptSettings, InputError> {
    let file = study.file.concepts.clone().unwrap_or_default();
    settings_from(&file, &study.origin)
}

/// Check a `concepts` section read from `origin`.
pub fn settings_from(file: &ConceptsFile, origin: &str) -> Result<ConceptSettings, InputError> {
    let c = Checker { origin };
    let make_up_torque = opt_q(
        &c,
        "concepts.make_up_torque",
        &file.make_up_torque,
        Kind::Torque,
        "59090 N*m",
        true,
    )?;
    let breakout_fraction = c.number_in(
        "concepts.breakout_fraction",
        file.breakout_fraction.unwrap_or(0.8),
        0.0,
        1.5,
        true,
    )?;

    let cf = &file.connection;
    let rig_rate = cf.rig_rate_usd_per_day.unwrap_or(500_000.0);
    if !(rig_rate.is_finite() && rig_rate >= 0.0) {
        return Err(c.field_error(
            "concepts.connection.rig_rate_usd_per_day",
            rig_rate,
            "expected a rig spread rate in USD per day, zero or more (thesis: 500000)",
        ));
    }
    let connection = ConnectionSettings {
        stand_length: opt_q(
            &c,
            "concepts.connection.stand_length",
            &cf.stand_length,
            Kind::Length,
            "30 ft",
            true,
        )?,
        rig_rate_usd_per_day: rig_rate,
        transition: opt_q(
            &c,
            "concepts.connection.transition",
            &cf.transition,
            Kind::Time,
            "5 s",
            false,
        )?,
        swivel_activation: opt_q(
            &c,
            "concepts.connection.swivel_activation",
            &cf.swivel_activation,
            Kind::Time,
            "10 s",
            false,
        )?,
        irn_make_up: opt_q(
            &c,
            "concepts.connection.irn_make_up",
            &cf.irn_make_up,
            Kind::Time,
            "10 s",
            false,
        )?,
    };

    let pf = &file.pdm_tool;
    let gear_efficiency = c.number_in(
        "concepts.pdm_tool.gear_efficiency",
        pf.gear_efficiency.unwrap_or(1.0),
        0.0,
        1.0,
        true,
    )?;
    let gear_ratio = pf
        .gear_ratio
        .map(|i| check_gear_ratio(&c, "concepts.pdm_tool.gear_ratio", i))
        .transpose()?;
    let gear_ratios = match &pf.gear_ratios {
        Some(v) => {
            if v.is_empty() {
                return Err(c.field_error(
                    "concepts.pdm_tool.gear_ratios",
                    "[]",
                    "give at least one gear ratio, e.g. [1, 2, 4]",
                ));
            }
            v.iter()
                .enumerate()
                .map(|(k, &i)| {
                    check_gear_ratio(&c, &format!("concepts.pdm_tool.gear_ratios.{k}"), i)
                })
                .collect::<Result<Vec<_>, _>>()?
        }
        None => DEFAULT_GEAR_RATIOS.to_vec(),
    };
    let count = |field: &str, v: Option<u32>| -> Result<Option<u32>, InputError> {
        match v {
            Some(0) => Err(c.field_error(field, 0, "expected at least 1")),
            Some(n) if n > 64 => Err(c.field_error(field, n, "expected at most 64")),
            other => Ok(other),
        }
    };
    let spm = match pf.spm {
        Some(s) if !(s.is_finite() && s > 0.0) => {
            return Err(c.field_error(
                "concepts.pdm_tool.spm",
                s,
                "expected a pump speed in strokes per minute greater than zero",
            ))
        }
        other => other,
    };
    let spm_step = pf.spm_step.unwrap_or(1.0);
    if !(spm_step.is_finite() && spm_step > 0.0) {
        return Err(c.field_error(
            "concepts.pdm_tool.spm_step",
            spm_step,
            "expected a step in strokes per minute greater than zero",
        ));
    }
    let pdm = PdmSettings {
        install_depth: opt_q(
            &c,
            "concepts.pdm_tool.install_depth",
            &pf.install_depth,
            Kind::Length,
            "100 m",
            false,
        )?,
        circulating_loss: opt_q(
            &c,
            "concepts.pdm_tool.circulating_loss",
            &pf.circulating_loss,
            Kind::Pressure,
            "2000 psi",
            false,
        )?,
        gear_efficiency,
        motor: pf.motor.clone(),
        motors: count("concepts.pdm_tool.motors", pf.motors)?,
        arrangement: pf.arrangement,
        gear_ratio,
        flow: opt_some(&c, "concepts.pdm_tool.flow", &pf.flow, Kind::Flow)?,
        max_motors: count("concepts.pdm_tool.max_motors", pf.max_motors)?.unwrap_or(6),
        gear_ratios,
        flow_step: opt_q(
            &c,
            "concepts.pdm_tool.flow_step",
            &pf.flow_step,
            Kind::Flow,
            "10 gpm",
            true,
        )?,
        pump: pf.pump.clone(),
        pumps: count("concepts.pdm_tool.pumps", pf.pumps)?,
        pumps_available: count("concepts.pdm_tool.pumps_available", pf.pumps_available)?
            .unwrap_or(3),
        liner: opt_some(&c, "concepts.pdm_tool.liner", &pf.liner, Kind::Length)?,
        spm,
        spm_step,
        installation_per_run: opt_q(
            &c,
            "concepts.pdm_tool.installation_per_run",
            &pf.installation_per_run,
            Kind::Time,
            "10 min",
            false,
        )?,
        mass: opt_q(
            &c,
            "concepts.pdm_tool.mass",
            &pf.mass,
            Kind::Mass,
            "200 kg",
            false,
        )?,
    };

    let sf = &file.swivel_sub;
    let bearing_friction = c.number_in(
        "concepts.swivel_sub.bearing_friction",
        sf.bearing_friction.unwrap_or(0.1),
        0.0,
        1.0,
        false,
    )?;
    let unit_cost = sf.unit_cost_usd.unwrap_or(8000.0);
    if !(unit_cost.is_finite() && unit_cost >= 0.0) {
        return Err(c.field_error(
            "concepts.swivel_sub.unit_cost_usd",
            unit_cost,
            "expected a cost in USD, zero or more",
        ));
    }
    let swivel = SwivelSettings {
        locked_torque_rating: match &sf.locked_torque_rating {
            Some(t) => c.positive("concepts.swivel_sub.locked_torque_rating", t, Kind::Torque)?,
            None => make_up_torque,
        },
        activation_stop: opt_q(
            &c,
            "concepts.swivel_sub.activation_stop",
            &sf.activation_stop,
            Kind::Time,
            "1 s",
            false,
        )?,
        operating_speed: None,
        bearing_friction,
        bearing_diameter: opt_q(
            &c,
            "concepts.swivel_sub.bearing_diameter",
            &sf.bearing_diameter,
            Kind::Length,
            "5 in",
            true,
        )?,
        unit_mass: opt_q(
            &c,
            "concepts.swivel_sub.unit_mass",
            &sf.unit_mass,
            Kind::Mass,
            "30 kg",
            false,
        )?,
        unit_cost_usd: unit_cost,
    };

    let rf = &file.rotating_irn;
    let thread_turns = rf.thread_turns.unwrap_or(6.0);
    if !(thread_turns.is_finite() && thread_turns > 0.0) {
        return Err(c.field_error(
            "concepts.rotating_irn.thread_turns",
            thread_turns,
            "expected a number of turns greater than zero",
        ));
    }
    let irn = IrnSettings {
        rkb_max_speed: opt_q(
            &c,
            "concepts.rotating_irn.rkb_max_speed",
            &rf.rkb_max_speed,
            Kind::RotationalSpeed,
            "250 rpm",
            true,
        )?,
        rkb_max_torque: opt_q(
            &c,
            "concepts.rotating_irn.rkb_max_torque",
            &rf.rkb_max_torque,
            Kind::Torque,
            "40000 ft*lbf",
            true,
        )?,
        rkb_power: opt_q(
            &c,
            "concepts.rotating_irn.rkb_power",
            &rf.rkb_power,
            Kind::Power,
            "1000 hp",
            true,
        )?,
        tong_make_up: opt_q(
            &c,
            "concepts.rotating_irn.tong_make_up",
            &rf.tong_make_up,
            Kind::Torque,
            "80000 ft*lbf",
            true,
        )?,
        tong_break_out: opt_q(
            &c,
            "concepts.rotating_irn.tong_break_out",
            &rf.tong_break_out,
            Kind::Torque,
            "80000 ft*lbf",
            true,
        )?,
        spin_speed_difference: opt_q(
            &c,
            "concepts.rotating_irn.spin_speed_difference",
            &rf.spin_speed_difference,
            Kind::RotationalSpeed,
            "20 rpm",
            true,
        )?,
        thread_turns,
        top_drive_max_speed: opt_q(
            &c,
            "concepts.rotating_irn.top_drive_max_speed",
            &rf.top_drive_max_speed,
            Kind::RotationalSpeed,
            "250 rpm",
            true,
        )?,
        mass: opt_q(
            &c,
            "concepts.rotating_irn.mass",
            &rf.mass,
            Kind::Mass,
            "1000 kg",
            false,
        )?,
        installation: opt_q(
            &c,
            "concepts.rotating_irn.installation",
            &rf.installation,
            Kind::Time,
            "4 h",
            false,
        )?,
    };

    let interval_top = file
        .interval_top
        .as_deref()
        .map(|t| c.non_negative("concepts.interval_top", t, Kind::Length))
        .transpose()?;
    let interval_bottom = opt_some(
        &c,
        "concepts.interval_bottom",
        &file.interval_bottom,
        Kind::Length,
    )?;
    if let (Some(a), Some(b)) = (interval_top, interval_bottom) {
        if b < a {
            return Err(c.field_error(
                "concepts.interval_bottom",
                format!("\"{}\"", file.interval_bottom.clone().unwrap_or_default()),
                "must not be shallower than concepts.interval_top",
            ));
        }
    }
    Ok(ConceptSettings {
        requirement_basis: file.requirement_basis.unwrap_or_default(),
        required_torque: opt_some(
            &c,
            "concepts.required_torque",
            &file.required_torque,
            Kind::Torque,
        )?,
        required_speed: file
            .required_rpm
            .as_deref()
            .map(|t| c.non_negative("concepts.required_rpm", t, Kind::RotationalSpeed))
            .transpose()?,
        make_up_torque,
        breakout_fraction,
        interval_top,
        interval_bottom,
        connection,
        pdm,
        swivel,
        irn,
    })
}

// ---------------------------------------------------------------- results

/// What the mechanics core asks of the tools.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Requirements {
    pub install_depth_m: f64,
    /// torque at the PDM tool's install depth [N·m] (thesis basis, hoisting)
    pub torque_at_install_depth_nm: f64,
    pub surface_torque_nm: f64,
    /// surface torque of pure off-bottom rotation (static normal forces) [N·m], for comparison
    pub surface_torque_rotating_nm: f64,
    /// the speed the tools must hold [rpm] (the minimum RPM for T1 unless overridden)
    pub required_rpm: f64,
    /// torque at the install depth × required speed [kW]
    pub power_kw: f64,
    pub twist_rad: f64,
    pub heave_period_s: f64,
    pub make_up_torque_nm: f64,
    /// where the speed requirement is taken
    pub basis: RequirementBasis,
    /// the largest minimum RPM for T1 over the slip interval's bit depths, when computed [rpm]
    pub interval_max_rpm: Option<f64>,
    /// the bit depth where it occurs [m]
    pub interval_max_rpm_md_m: Option<f64>,
    /// where the numbers came from
    pub source: String,
}

/// One concept's summary: the `stickslip concepts --json` contract (keep the names).
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Concept {
    pub name: String,
    pub checks: Vec<Check>,
    pub feasible: bool,
    pub added_seconds_per_connection: f64,
    pub connections_per_trip: u32,
    pub added_hours_per_trip: f64,
    pub added_cost_per_trip_usd: f64,
    /// installation time per trip (PDM: each run; IRN: one-off, not per trip) [h]
    pub installation_hours_per_trip: f64,
    pub gross_weight_kg: f64,
    pub notes: Vec<String>,
}

/// The PDM tool: the stack evaluated and, when no stack is fixed, the search behind it.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct PdmToolResult {
    pub sizing: Sizing,
    pub search: Option<Search>,
    /// runs of the tool per trip: the tool covers its install depth of string each run
    pub runs_per_trip: u32,
}

/// Everything the concept layer computes for a study.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct ConceptResults {
    pub study: String,
    pub requirements: Requirements,
    pub interval: SlipInterval,
    /// the minimum RPM for T1 over the slip interval's bit depths
    pub speed_envelope: SpeedEnvelope,
    pub stand_length_m: f64,
    pub rig_rate_usd_per_day: f64,
    /// the three concepts, in the thesis's order: PDM tool, swivel sub, rotating IRN
    pub concepts: Vec<Concept>,
    pub pdm_tool: PdmToolResult,
    pub swivel_sub: SwivelSubResult,
    pub rotating_irn: RotatingIrnResult,
}

impl Concept {
    /// A check by name ("power", "output torque", "locked torque", "RKB speed", …).
    pub fn check(&self, name: &str) -> Option<&Check> {
        self.checks
            .iter()
            .find(|c| c.name.eq_ignore_ascii_case(name))
    }

    /// The margin of a check by name (capacity / requirement − 1).
    pub fn margin(&self, name: &str) -> Option<f64> {
        self.check(name).and_then(|c| c.margin)
    }
}

impl ConceptResults {
    /// A concept by name ("PDM tool", "Swivel sub", "Rotating IRN"; case-insensitive).
    pub fn concept(&self, name: &str) -> Option<&Concept> {
        self.concepts
            .iter()
            .find(|c| c.name.eq_ignore_ascii_case(name))
    }
}

/// Bit depths sampled for [`speed_envelope`].
pub const ENVELOPE_SAMPLES: usize = 12;

pub const PDM_TOOL: &str = "PDM tool";
pub const SWIVEL_SUB: &str = "Swivel sub";
pub const ROTATING_IRN: &str = "Rotating IRN";

#[derive(Debug, thiserror::Error)]
pub enum ConceptError {
    #[error(transparent)]
    Input(#[from] InputError),
    #[error("{0}")]
    Model(String),
}

/// Torque [N·m] at measured depth `md` [m] on the mechanics core's hoisting profile.
pub fn torque_at_depth(study: &Study, md: f64) -> Result<f64, String> {
    let sol = crate::mechanics::solve(study)?;
    let g = &sol.grid.md;
    let i = g.partition_point(|&x| x < md);
    if i == 0 {
        return Ok(sol.hoisting.torque[0]);
    }
    if i >= g.len() {
        return Ok(*sol.hoisting.torque.last().unwrap_or(&0.0));
    }
    let (a, b) = (g[i - 1], g[i]);
    let w = if b > a { (md - a) / (b - a) } else { 0.0 };
    Ok(sol.hoisting.torque[i - 1] * (1.0 - w) + sol.hoisting.torque[i] * w)
}

/// The requirement the PDM tool sees, from the settings or the mechanics core.
pub fn requirement(
    study: &Study,
    mech: &MechanicsResult,
    s: &ConceptSettings,
    envelope: Option<&SpeedEnvelope>,
) -> Result<(Requirement, Requirements), ConceptError> {
    let c = Checker {
        origin: &study.origin,
    };
    if s.pdm.install_depth > study.total_depth {
        return Err(c
            .field_error(
                "concepts.pdm_tool.install_depth",
                format!("{:.1} m", s.pdm.install_depth),
                format!(
                    "is deeper than the string ({:.1} m): the tool must sit in the string",
                    study.total_depth
                ),
            )
            .into());
    }
    let (torque, source) = match s.required_torque {
        Some(t) => (t, "torque from concepts.required_torque".to_string()),
        None => (
            torque_at_depth(study, s.pdm.install_depth).map_err(ConceptError::Model)?,
            format!(
                "torque from the mechanics core at {:.0} m MD",
                s.pdm.install_depth
            ),
        ),
    };
    let interval_speed = match (s.requirement_basis, envelope) {
        (RequirementBasis::Interval, Some(e)) => Some(e),
        _ => None,
    };
    let (speed, speed_source) = match (s.required_speed, interval_speed) {
        (Some(w), _) => (w, "speed from concepts.required_rpm".to_string()),
        (None, Some(e)) => (
            e.max_rpm.unwrap_or(0.0) * RPM,
            format!(
                "speed: the largest minimum RPM for T1 over the slip interval (bit at {:.0} m)",
                e.at_md_m.unwrap_or(study.total_depth)
            ),
        ),
        (None, None) => match mech.min_rpm_t1 {
            Some(rpm) => (rpm * RPM, "speed: the minimum RPM for T1".to_string()),
            None => (
                0.0,
                "no minimum RPM (no stick-slip window): no speed requirement".to_string(),
            ),
        },
    };
    // the interval envelope pairs each depth's torque with its own speed
    let power_demand = match (s.required_speed, s.required_torque, interval_speed) {
        (None, None, Some(e)) => e.max_power_kw.map(|p| p * 1e3),
        _ => None,
    };
    let req = Requirement {
        torque,
        speed,
        power_demand,
    };
    Ok((
        req,
        Requirements {
            install_depth_m: s.pdm.install_depth,
            torque_at_install_depth_nm: torque,
            surface_torque_nm: s.required_torque.unwrap_or(mech.surface_torque_nm),
            surface_torque_rotating_nm: mech.surface_torque_rotating_nm,
            required_rpm: speed / RPM,
            power_kw: req.power() / 1e3,
            twist_rad: mech.twist_rad,
            heave_period_s: study.heave.period,
            make_up_torque_nm: s.make_up_torque,
            basis: s.requirement_basis,
            interval_max_rpm: envelope.and_then(|e| e.max_rpm),
            interval_max_rpm_md_m: envelope.and_then(|e| e.at_md_m),
            source: format!("{source}; {speed_source}"),
        },
    ))
}

/// The minimum RPM for T1 over the bit depths of the slip interval.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct SpeedEnvelope {
    /// the largest minimum RPM found [rpm]; `None` when no depth has a limit
    pub max_rpm: Option<f64>,
    /// the bit depth where it occurs [m]
    pub at_md_m: Option<f64>,
    /// the largest torque at the install depth × minimum RPM over the depths [kW]
    pub max_power_kw: Option<f64>,
    /// the bit depth where it occurs [m]
    pub max_power_md_m: Option<f64>,
    /// (bit depth [m], minimum RPM for T1 [rpm], torque at the install depth [N·m]) at each
    /// depth sampled
    pub samples: Vec<(f64, Option<f64>, f64)>,
}

/// Sample the minimum RPM for T1 (eq. 5.30, the mechanics core re-run with the string cut
/// to each bit depth, section 5.3.2) at `samples` depths evenly spread over the slip
/// interval, from the end of the build (a J-shaped well cannot end inside it) to its bottom.
pub fn speed_envelope(
    study: &Study,
    interval: &SlipInterval,
    install_depth: f64,
    samples: usize,
) -> Result<SpeedEnvelope, ConceptError> {
    let fixed: f64 = study
        .string
        .iter()
        .map(|sp| {
            if let crate::mechanics::string::StringLength::Fixed(l) = sp.length {
                l
            } else {
                0.0
            }
        })
        .sum();
    let lo = interval
        .top_md_m
        .max(study.trajectory.end_of_build_md())
        .max(fixed + study.step)
        .min(interval.bottom_md_m);
    let hi = interval.bottom_md_m;
    let n = samples.max(2);
    let mut out = Vec::with_capacity(n);
    let mut best: Option<(f64, f64)> = None;
    let mut best_power: Option<(f64, f64)> = None;
    for k in 0..n {
        let md = if hi > lo {
            lo + (hi - lo) * k as f64 / (n - 1) as f64
        } else {
            hi
        };
        let cut = if (md - study.total_depth).abs() < 1e-9 {
            study.clone()
        } else {
            study.with_total_depth(md).map_err(ConceptError::Model)?
        };
        let mech = crate::mechanics::analyse(&cut).map_err(ConceptError::Model)?;
        let rpm = mech.min_rpm_t1;
        // above the kick-off there is no friction: the torque there is the surface torque
        let torque = if install_depth <= mech.kick_off_md_m {
            mech.surface_torque_nm
        } else {
            torque_at_depth(&cut, install_depth.min(md)).map_err(ConceptError::Model)?
        };
        if let Some(r) = rpm {
            if best.is_none_or(|(b, _)| r > b) {
                best = Some((r, md));
            }
            let p = torque * r * RPM;
            if best_power.is_none_or(|(b, _)| p > b) {
                best_power = Some((p, md));
            }
        }
        out.push((md, rpm, torque));
        if hi <= lo {
            break;
        }
    }
    Ok(SpeedEnvelope {
        max_rpm: best.map(|b| b.0),
        at_md_m: best.map(|b| b.1),
        max_power_kw: best_power.map(|b| b.0 / 1e3),
        max_power_md_m: best_power.map(|b| b.1),
        samples: out,
    })
}

/// The slip interval: from the kick-off point (first wall contact) to where x_crit reaches
/// twice the heave amplitude, or TD; each end overridable.
pub fn slip_interval(
    study: &Study,
    mech: &MechanicsResult,
    s: &ConceptSettings,
) -> Result<SlipInterval, ConceptError> {
    let (top, top_from) = match s.interval_top {
        Some(t) => (t.min(study.total_depth), "study setting".to_string()),
        None => (mech.kick_off_md_m, "kick-off point".to_string()),
    };
    let (bottom, bottom_from, x_bottom) = match s.interval_bottom {
        Some(b) => (b.min(study.total_depth), "study setting".to_string(), None),
        None => {
            let limit = study.heave.height; // 2A
                                            // shortest string the well and string allow: past the build and the fixed sections
            let fixed: f64 = study
                .string
                .iter()
                .map(|sp| {
                    if let crate::mechanics::string::StringLength::Fixed(l) = sp.length {
                        l
                    } else {
                        0.0
                    }
                })
                .sum();
            let shallowest = study
                .trajectory
                .end_of_build_md()
                .max(fixed + study.step)
                .max(top)
                .min(study.total_depth);
            match swivel_sub::depth_where_critical_displacement_reaches(
                study, limit, shallowest, 1.0,
            )
            .map_err(ConceptError::Model)?
            {
                Some((d, x)) => (d, "x_crit = 2A".to_string(), Some(x)),
                None => (
                    study.total_depth,
                    "total depth".to_string(),
                    Some(mech.critical_displacement_m),
                ),
            }
        }
    };
    let bottom = bottom.max(top);
    Ok(SlipInterval {
        top_md_m: top,
        bottom_md_m: bottom,
        length_m: bottom - top,
        top_from,
        bottom_from,
        critical_displacement_at_bottom_m: x_bottom,
    })
}

/// Motors and pumps the settings allow.
fn chosen<'a>(
    cat: &'a Catalogs,
    s: &PdmSettings,
) -> Result<(Vec<&'a catalog::Motor>, Vec<&'a catalog::Pump>), String> {
    let motors = match &s.motor {
        Some(n) => vec![cat.motor(n)?],
        None => cat.motors.iter().collect(),
    };
    let pumps = match &s.pump {
        Some(n) => vec![cat.pump(n)?],
        None => cat.pumps.iter().collect(),
    };
    Ok((motors, pumps))
}

/// Size the PDM tool: the fixed stack when the settings give motors and a gear ratio (each
/// motor at its catalogue operating flow unless `flow` is set; a flow outside the motor's
/// range is an error), otherwise the design-space search. `keep`: ranked configurations kept.
pub fn size_pdm_tool(
    cat: &Catalogs,
    s: &ConceptSettings,
    req: &Requirement,
    origin: &str,
    keep: usize,
) -> Result<(Sizing, Option<Search>), ConceptError> {
    let c = Checker { origin };
    let (motors, pumps) = chosen(cat, &s.pdm).map_err(|m| c.invalid(m))?;
    let limits = ToolLimits {
        circulating_loss: s.pdm.circulating_loss,
        make_up_torque: s.make_up_torque,
        breakout_fraction: s.breakout_fraction,
    };
    let choice = PumpChoice {
        count: s.pdm.pumps,
        available: s.pdm.pumps_available.max(s.pdm.pumps.unwrap_or(1)),
        liner: s.pdm.liner,
        spm: s.pdm.spm,
        spm_step: s.pdm.spm_step,
    };
    if let Some(d) = s.pdm.liner {
        for p in &pumps {
            p.liner(d).map_err(|m| {
                c.field_error(
                    "concepts.pdm_tool.liner (--liner)",
                    format!("{:.3} in", d / crate::units::M_PER_IN),
                    m,
                )
            })?;
        }
    }
    match (s.pdm.motors, s.pdm.gear_ratio) {
        (Some(n), Some(i)) => {
            let motor = motors[0];
            let flow = s.pdm.flow.unwrap_or(motor.operating_flow);
            if flow < motor.flow_min * (1.0 - 1e-9) || flow > motor.flow_max * (1.0 + 1e-9) {
                let gpm = |q: f64| q / crate::units::M3_PER_GAL * 60.0;
                return Err(c
                    .field_error(
                        "concepts.pdm_tool.flow (--flow)",
                        format!("{:.0} gpm", gpm(flow)),
                        format!("is outside the {}'s flow range {:.0} to {:.0} gpm (an error, not clamped: the data sheet says nothing outside it)", motor.name, gpm(motor.flow_min), gpm(motor.flow_max)),
                    )
                    .into());
            }
            let stack = Stack { motor, motors: n, arrangement: s.pdm.arrangement.unwrap_or(Arrangement::Parallel), gear_ratio: i, gear_efficiency: s.pdm.gear_efficiency, motor_flow: flow };
            let sizing = pdm_tool::size_stack(&stack, req, &limits, &pumps, &choice).map_err(|m| c.invalid(m))?;
            Ok((sizing, None))
        }
        (Some(_), None) | (None, Some(_)) => Err(c.invalid("a fixed PDM stack needs both `motors` and `gear_ratio` (--motors N --ratio I); give neither to search the design space").into()),
        (None, None) => {
            let arrangements = match s.pdm.arrangement {
                Some(a) => vec![a],
                None => vec![Arrangement::Parallel, Arrangement::Series],
            };
            if let Some(q) = s.pdm.flow {
                // a fixed flow must fit every motor searched
                for m in &motors {
                    if q < m.flow_min * (1.0 - 1e-9) || q > m.flow_max * (1.0 + 1e-9) {
                        return Err(c.field_error("concepts.pdm_tool.flow (--flow)", format!("{:.0} gpm", q / crate::units::M3_PER_GAL * 60.0), format!("is outside the {}'s flow range", m.name)).into());
                    }
                }
            }
            let space = DesignSpace {
                motors,
                pumps,
                max_motors: s.pdm.max_motors,
                arrangements,
                gear_ratios: s.pdm.gear_ratios.clone(),
                gear_efficiency: s.pdm.gear_efficiency,
                flow_step: s.pdm.flow_step,
                fixed_flow: s.pdm.flow,
                pump_choice: choice,
            };
            let found = pdm_tool::search(&space, req, &limits, keep).map_err(ConceptError::Model)?;
            Ok((found.best.clone(), Some(found)))
        }
    }
}

#[allow(clippy::too_many_arguments)]
fn concept(
    name: &str,
    checks: Vec<Check>,
    seconds: f64,
    connections: u32,
    s: &ConceptSettings,
    installation_hours: f64,
    weight: f64,
    notes: Vec<String>,
) -> Concept {
    let t = connection::trip_time(seconds, connections, s.connection.rig_rate_usd_per_day);
    Concept {
        name: name.to_string(),
        feasible: checks.iter().all(|c| c.pass),
        checks,
        added_seconds_per_connection: t.added_seconds_per_connection,
        connections_per_trip: t.connections_per_trip,
        added_hours_per_trip: t.added_hours_per_trip,
        added_cost_per_trip_usd: t.added_cost_per_trip_usd,
        installation_hours_per_trip: installation_hours,
        gross_weight_kg: weight,
        notes,
    }
}

/// Evaluate the three concepts for a study whose mechanics are `mech`, with the motor and
/// pump catalogues `cat`.
pub fn evaluate(
    study: &Study,
    mech: &MechanicsResult,
    cat: &Catalogs,
) -> Result<ConceptResults, ConceptError> {
    let s = settings(study)?;
    evaluate_with(study, mech, cat, &s)
}

/// [`evaluate`] with settings already checked (the CLI adjusts them from flags).
pub fn evaluate_with(
    study: &Study,
    mech: &MechanicsResult,
    cat: &Catalogs,
    s: &ConceptSettings,
) -> Result<ConceptResults, ConceptError> {
    let interval = slip_interval(study, mech, s)?;
    let envelope = speed_envelope(study, &interval, s.pdm.install_depth, ENVELOPE_SAMPLES)?;
    let (req, requirements) = requirement(study, mech, s, Some(&envelope))?;
    let stand = s.connection.stand_length;
    let connections = connection::connections(interval.length_m, stand);
    let operating_speed = req.speed;
    // shallower connections need more speed than the study's TD (section 5.3.2)
    let envelope_note = match (envelope.max_rpm, envelope.at_md_m) {
        (Some(m), Some(at)) if s.requirement_basis == RequirementBasis::TotalDepth && s.required_speed.is_none() && m > req.speed / RPM * 1.001 => Some(format!(
            "Sized for {:.1} rpm at TD; shallower in the slip interval the minimum RPM rises to {m:.1} rpm (bit at {at:.0} m): set concepts.requirement_basis: interval to size for the whole trip.",
            req.speed / RPM
        )),
        _ => None,
    };

    // PDM tool
    let (sizing, search) = size_pdm_tool(cat, s, &req, &study.origin, 10)?;
    let runs = if s.pdm.install_depth > 0.0 {
        connection::connections(interval.length_m, s.pdm.install_depth)
    } else {
        0
    };
    let mut pdm_notes = vec![format!(
        "{} x {} in {} on a {:.2}:1 planetary ({:.0} gpm per motor); pumps: {} x {} with {:.3} in liners at {:.0} spm",
        sizing.motors,
        sizing.motor,
        sizing.arrangement.as_str(),
        sizing.gear_ratio,
        sizing.motor_flow_gpm,
        sizing.pumps,
        sizing.pump,
        sizing.liner_in,
        sizing.spm
    )];
    if let Some(found) = &search {
        match &found.reason {
            Some(r) => pdm_notes.push(format!("No configuration is feasible: {r}.")),
            None => pdm_notes.push(format!("{} of {} configurations searched are feasible; the one shown has the largest smallest margin.", found.feasible, found.evaluated)),
        }
    }
    pdm_notes.extend(sizing.warnings.iter().cloned());
    pdm_notes.push(format!(
        "The tool turns only the string below it and covers {:.0} m of string per run: {runs} runs over the {:.0} m slip interval, {:.0} min each to make up and test (Table 10).",
        s.pdm.install_depth,
        interval.length_m,
        s.pdm.installation_per_run / 60.0
    ));
    pdm_notes.extend(envelope_note.clone());
    let pdm_concept = concept(
        PDM_TOOL,
        sizing.checks.clone(),
        s.connection.transition,
        connections,
        s,
        runs as f64 * s.pdm.installation_per_run / 3600.0,
        s.pdm.mass,
        pdm_notes,
    );

    // Swivel sub
    let top = study.sections().map_err(ConceptError::Model)?;
    let top_section = top
        .last()
        .ok_or_else(|| ConceptError::Model("the string has no sections".into()))?;
    let stand_weight = top_section.weight_per_length * stand * study.gravity;
    let mut swivel_settings = s.swivel.clone();
    swivel_settings.operating_speed = Some(operating_speed);
    let swivel = swivel_sub::evaluate(
        &swivel_settings,
        interval.clone(),
        stand,
        stand_weight,
        requirements.surface_torque_nm,
        mech.twist_rad,
        study.restore_fraction,
        operating_speed,
        study.heave.period,
    );
    let mut swivel_notes = vec![
        format!(
            "{} subs: one per {:.1} m stand from {:.0} m ({}) to {:.0} m ({}).",
            swivel.subs, stand, interval.top_md_m, interval.top_from, interval.bottom_md_m, interval.bottom_from
        ),
        format!(
            "Activation at mean sea level: {:.1} s stop + {:.2} s to restore {:.0} % of the {:.1} rad twist at {:.1} rpm, against T/4 = {:.2} s ({:+.2} s to spare).",
            swivel.activation_stop_s,
            swivel.restore_time_s,
            study.restore_fraction * 100.0,
            swivel.twist_rad,
            swivel.operating_rpm,
            swivel.time_budget_s,
            swivel.time_to_spare_s
        ),
        format!("Bearing friction torque {:.1} N·m under one stand ({:.1} kN).", swivel.bearing_friction_torque_nm, swivel.bearing_load_n / 1e3),
    ];
    swivel_notes.extend(envelope_note.clone());
    let swivel_concept = concept(
        SWIVEL_SUB,
        swivel.checks.clone(),
        s.connection.swivel_activation + s.connection.transition,
        connections,
        s,
        0.0,
        swivel.total_mass_kg,
        swivel_notes,
    );

    // Rotating IRN
    let irn = rotating_irn::evaluate(
        &s.irn,
        requirements.surface_torque_nm,
        operating_speed,
        s.make_up_torque,
        s.connection.transition,
        s.connection.irn_make_up,
    );
    let mut irn_notes = vec![
        format!("Spin-out and spin-in at {:.0} rpm speed difference over {:.0} turns take {:.1} s each.", irn.spin_speed_difference_rpm, s.irn.thread_turns, irn.spin_time_s),
        format!("One-off installation on the drill floor: {:.1} h (Table 10), not counted per trip.", irn.installation_hours),
    ];
    irn_notes.extend(envelope_note.clone());
    let irn_concept = concept(
        ROTATING_IRN,
        irn.checks.clone(),
        irn.added_seconds_per_connection,
        connections,
        s,
        0.0,
        irn.mass_kg,
        irn_notes,
    );

    Ok(ConceptResults {
        study: study.name.clone(),
        requirements,
        interval,
        speed_envelope: envelope,
        stand_length_m: stand,
        rig_rate_usd_per_day: s.connection.rig_rate_usd_per_day,
        concepts: vec![pdm_concept, swivel_concept, irn_concept],
        pdm_tool: PdmToolResult {
            sizing,
            search,
            runs_per_trip: runs,
        },
        swivel_sub: swivel,
        rotating_irn: irn,
    })
}
