//! The three tool concepts of thesis chapter 7 as parametric models fed by the mechanics
//! core: the downhole PDM tool with its mud pumps ([`pdm_tool`]), the swivel sub
//! ([`swivel_sub`]) and the rotating iron roughneck ([`rotating_irn`]); each answers "does
//! it work, with what margin", and [`connection`] says what it costs in connection time.
//!
//! [`evaluate`] is the entry point: `Study` + `MechanicsResult` → [`ConceptResults`].

pub mod connection;
pub mod pdm_tool;
pub mod rotating_irn;
pub mod swivel_sub;

use serde::{Deserialize, Serialize};

pub use crate::domain::catalog::Catalogs;
pub use crate::domain::concepts::{
    Arrangement, ConceptSettings, IrnSettings, PdmSettings, RequirementBasis, SwivelSettings,
};
use crate::domain::Study;
use crate::mechanics::MechanicsResult;
use pdm_tool::{DesignSpace, PumpChoice, Requirement, Search, Sizing, Stack, ToolLimits};
use rotating_irn::RotatingIrnResult;
use swivel_sub::{SlipInterval, SwivelSubResult};

use crate::units::RAD_PER_S_PER_RPM as RPM;

/// What a check compares. The requirement and capacity of a check are in the SI unit of its
/// kind: W for powers, N·m for torques, rad/s for speeds, m³/s for flows, Pa for pressures,
/// s for times, and strokes per minute for the pump speed.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[serde(rename_all = "snake_case")]
pub enum CheckKind {
    /// PDM tool: power the stack delivers after the gear against torque × speed
    Power,
    OutputTorque,
    OutputSpeed,
    /// the tool's reaction torque against the break-out share of the make-up torque
    BreakoutTorque,
    PumpFlow,
    StandpipePressure,
    PumpSpeed,
    PumpPower,
    /// swivel sub: the surface torque the locked sub carries
    LockedTorque,
    /// swivel sub: stop + twist restore against T/4
    ActivationTimeBudget,
    /// rotating IRN
    RkbSpeed,
    RkbTorque,
    RkbPower,
    TongMakeUp,
    TongBreakOut,
    TopDriveSpinInSpeed,
}

impl CheckKind {
    /// Does the check depend on the sea state (re-evaluated per sea state by the
    /// operability layer)?
    pub fn depends_on_sea(self) -> bool {
        matches!(self, CheckKind::ActivationTimeBudget)
    }
    /// Is the check about power?
    pub fn is_power(self) -> bool {
        matches!(
            self,
            CheckKind::Power | CheckKind::PumpPower | CheckKind::RkbPower
        )
    }
    /// Is the check about the speed the concept delivers?
    pub fn is_speed(self) -> bool {
        matches!(
            self,
            CheckKind::OutputSpeed | CheckKind::RkbSpeed | CheckKind::TopDriveSpinInSpeed
        )
    }
    /// The identifier used in derived-criterion keys and the JSON (`output_torque`).
    pub fn key(self) -> &'static str {
        match self {
            CheckKind::Power => "power",
            CheckKind::OutputTorque => "output_torque",
            CheckKind::OutputSpeed => "output_speed",
            CheckKind::BreakoutTorque => "breakout_torque",
            CheckKind::PumpFlow => "pump_flow",
            CheckKind::StandpipePressure => "standpipe_pressure",
            CheckKind::PumpSpeed => "pump_speed",
            CheckKind::PumpPower => "pump_power",
            CheckKind::LockedTorque => "locked_torque",
            CheckKind::ActivationTimeBudget => "activation_time_budget",
            CheckKind::RkbSpeed => "rkb_speed",
            CheckKind::RkbTorque => "rkb_torque",
            CheckKind::RkbPower => "rkb_power",
            CheckKind::TongMakeUp => "tong_make_up",
            CheckKind::TongBreakOut => "tong_break_out",
            CheckKind::TopDriveSpinInSpeed => "top_drive_spin_in_speed",
        }
    }
}

/// The SI unit a check's requirement and capacity are in.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
pub enum SiUnit {
    #[serde(rename = "W")]
    Watt,
    #[serde(rename = "N·m")]
    NewtonMetre,
    #[serde(rename = "rad/s")]
    RadianPerSecond,
    #[serde(rename = "m³/s")]
    CubicMetrePerSecond,
    #[serde(rename = "Pa")]
    Pascal,
    #[serde(rename = "strokes/min")]
    StrokesPerMinute,
    #[serde(rename = "s")]
    Second,
}

impl CheckKind {
    /// The unit of the check's requirement and capacity.
    pub fn unit(self) -> SiUnit {
        match self {
            CheckKind::Power | CheckKind::PumpPower | CheckKind::RkbPower => SiUnit::Watt,
            CheckKind::OutputTorque
            | CheckKind::BreakoutTorque
            | CheckKind::LockedTorque
            | CheckKind::RkbTorque
            | CheckKind::TongMakeUp
            | CheckKind::TongBreakOut => SiUnit::NewtonMetre,
            CheckKind::OutputSpeed | CheckKind::RkbSpeed | CheckKind::TopDriveSpinInSpeed => {
                SiUnit::RadianPerSecond
            }
            CheckKind::PumpFlow => SiUnit::CubicMetrePerSecond,
            CheckKind::StandpipePressure => SiUnit::Pascal,
            CheckKind::PumpSpeed => SiUnit::StrokesPerMinute,
            CheckKind::ActivationTimeBudget => SiUnit::Second,
        }
    }
}

/// One requirement-against-capacity check; margin = capacity / requirement − 1.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Check {
    /// what is checked (`name` in the JSON)
    #[serde(rename = "name")]
    pub kind: CheckKind,
    /// in `unit`
    pub requirement: f64,
    pub capacity: f64,
    pub unit: SiUnit,
    /// `None` when the requirement is zero (nothing to meet)
    pub margin: Option<f64>,
    pub pass: bool,
}

impl Check {
    /// A check that passes when `requirement` ≤ `capacity` (both in the unit of `kind`).
    pub fn new(kind: CheckKind, requirement: f64, capacity: f64) -> Check {
        let margin = if requirement > 0.0 {
            Some(capacity / requirement - 1.0)
        } else {
            None
        };
        Check {
            kind,
            requirement,
            capacity,
            unit: kind.unit(),
            margin,
            pass: requirement <= capacity,
        }
    }
}

// ---------------------------------------------------------------- results

/// Where the torque requirement comes from.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum TorqueSource {
    /// `concepts.required_torque`
    Setting,
    /// the mechanics core's hoisting torque at the PDM tool's install depth
    Mechanics { md_m: f64 },
}

/// Where the speed requirement comes from.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum SpeedSource {
    /// `concepts.required_rpm`
    Setting,
    /// the largest minimum RPM for T1 over the slip interval (bit at `md_m`)
    IntervalMaximum { md_m: f64 },
    /// the minimum RPM for T1 of the study as given
    MinimumRpmT1,
    /// no stick-slip window: nothing to hold
    NoRequirement,
}

/// What the mechanics core asks of the tools.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Requirements {
    pub install_depth_m: f64,
    /// torque at the PDM tool's install depth [N·m] (thesis basis, hoisting)
    pub torque_at_install_depth_nm: f64,
    pub surface_torque_nm: f64,
    /// surface torque of pure off-bottom rotation (static normal forces) [N·m], for comparison
    pub surface_torque_rotating_nm: f64,
    /// the speed the tools must hold [rpm] (the minimum RPM for T1 unless overridden)
    pub required_rpm: f64,
    /// torque at the install depth × required speed [W]
    pub power_w: f64,
    pub twist_rad: f64,
    pub heave_period_s: f64,
    pub make_up_torque_nm: f64,
    /// where the speed requirement is taken
    pub basis: RequirementBasis,
    /// the largest minimum RPM for T1 over the slip interval's bit depths, when computed [rpm]
    pub interval_max_rpm: Option<f64>,
    /// the bit depth where it occurs [m]
    pub interval_max_rpm_md_m: Option<f64>,
    pub torque_source: TorqueSource,
    pub speed_source: SpeedSource,
}

/// A fact about the concepts that the numbers alone do not show.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum ConceptFinding {
    /// sized for the study's TD, but shallower in the slip interval the minimum RPM is higher
    SizedForTotalDepthOnly {
        sized_rpm: f64,
        interval_max_rpm: f64,
        at_md_m: f64,
    },
}

/// One concept's summary: the `stickslip concepts --json` contract (keep the names).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Concept {
    pub name: String,
    pub checks: Vec<Check>,
    pub feasible: bool,
    pub added_seconds_per_connection: f64,
    /// every connection of a trip: the string's length over the stand length (chapter 8)
    pub connections_per_trip: u32,
    /// the connections where the concept is used: the slip interval over the stand length
    pub connections_with_tool: u32,
    /// `added_seconds_per_connection` × `connections_with_tool` [h]
    pub added_hours_per_trip: f64,
    /// `added_hours_per_trip` and the installation per trip at the rig rate [USD]
    pub added_cost_per_trip_usd: f64,
    /// installation time per trip (PDM: each run; IRN: one-off, not per trip) [h]
    pub installation_hours_per_trip: f64,
    pub gross_weight_kg: f64,
}

/// The PDM tool: the stack evaluated and, when no stack is fixed, the search behind it.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct PdmToolResult {
    pub sizing: Sizing,
    pub search: Option<Search>,
    /// runs of the tool per trip: the tool covers its install depth of string each run
    pub runs_per_trip: u32,
}

/// Everything the concept layer computes for a study.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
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
    pub findings: Vec<ConceptFinding>,
}

impl Concept {
    /// A check by kind.
    pub fn check(&self, kind: CheckKind) -> Option<&Check> {
        self.checks.iter().find(|c| c.kind == kind)
    }

    /// The margin of a check (capacity / requirement − 1).
    pub fn margin(&self, kind: CheckKind) -> Option<f64> {
        self.check(kind).and_then(|c| c.margin)
    }

    /// The check with the smallest margin.
    pub fn smallest_margin(&self) -> Option<&Check> {
        self.checks
            .iter()
            .filter(|c| c.margin.is_some())
            .min_by(|a, b| a.margin.unwrap_or(0.0).total_cmp(&b.margin.unwrap_or(0.0)))
    }

    /// The checks it fails.
    pub fn failed(&self) -> impl Iterator<Item = &Check> {
        self.checks.iter().filter(|c| !c.pass)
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

/// The concept models could not be evaluated for this study.
#[derive(Debug, thiserror::Error)]
pub enum ConceptError {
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
    let install = s.pdm.install_depth.min(study.total_depth);
    let (torque, torque_source) = match s.required_torque {
        Some(t) => (t, TorqueSource::Setting),
        None => (
            torque_at_depth(study, install).map_err(ConceptError::Model)?,
            TorqueSource::Mechanics { md_m: install },
        ),
    };
    let interval_speed = match (s.requirement_basis, envelope) {
        (RequirementBasis::Interval, Some(e)) => Some(e),
        _ => None,
    };
    let (speed, speed_source) = match (s.required_speed, interval_speed) {
        (Some(w), _) => (w, SpeedSource::Setting),
        (None, Some(e)) => (
            e.max_rpm.unwrap_or(0.0) * RPM,
            SpeedSource::IntervalMaximum {
                md_m: e.at_md_m.unwrap_or(study.total_depth),
            },
        ),
        (None, None) => match mech.min_rpm_t1 {
            Some(rpm) => (rpm * RPM, SpeedSource::MinimumRpmT1),
            None => (0.0, SpeedSource::NoRequirement),
        },
    };
    // the interval envelope pairs each depth's torque with its own speed
    let power_demand = match (s.required_speed, s.required_torque, interval_speed) {
        (None, None, Some(e)) => e.max_power_w,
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
            power_w: req.power(),
            twist_rad: mech.twist_rad,
            heave_period_s: study.heave.period,
            make_up_torque_nm: s.make_up_torque,
            basis: s.requirement_basis,
            interval_max_rpm: envelope.and_then(|e| e.max_rpm),
            interval_max_rpm_md_m: envelope.and_then(|e| e.at_md_m),
            torque_source,
            speed_source,
        },
    ))
}

/// One bit depth of the [`SpeedEnvelope`].
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct EnvelopeSample {
    /// bit depth [m]
    pub md_m: f64,
    /// the minimum RPM for T1 there [rpm]; `None` when there is no limit
    pub min_rpm_t1: Option<f64>,
    /// torque at the install depth [N·m]
    pub torque_nm: f64,
}

/// The minimum RPM for T1 over the bit depths of the slip interval.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct SpeedEnvelope {
    /// the largest minimum RPM found [rpm]; `None` when no depth has a limit
    pub max_rpm: Option<f64>,
    /// the bit depth where it occurs [m]
    pub at_md_m: Option<f64>,
    /// the largest torque at the install depth × minimum RPM over the depths [W]
    pub max_power_w: Option<f64>,
    /// the bit depth where it occurs [m]
    pub max_power_md_m: Option<f64>,
    pub samples: Vec<EnvelopeSample>,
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
    let lo = interval
        .top_md_m
        .max(study.trajectory.end_of_build_md())
        .max(study.fixed_string_length() + study.step)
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
        out.push(EnvelopeSample {
            md_m: md,
            min_rpm_t1: rpm,
            torque_nm: torque,
        });
        if hi <= lo {
            break;
        }
    }
    Ok(SpeedEnvelope {
        max_rpm: best.map(|b| b.0),
        at_md_m: best.map(|b| b.1),
        max_power_w: best_power.map(|b| b.0),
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
    use swivel_sub::IntervalEnd;
    let (top, top_from) = match s.interval_top {
        Some(t) => (t.min(study.total_depth), IntervalEnd::Setting),
        None => (mech.kick_off_md_m, IntervalEnd::KickOff),
    };
    let (bottom, bottom_from, x_bottom) = match s.interval_bottom {
        Some(b) => (b.min(study.total_depth), IntervalEnd::Setting, None),
        None => {
            let limit = study.heave.height; // 2A
                                            // shortest string the well and string allow: past the build and the fixed sections
            let shallowest = study
                .trajectory
                .end_of_build_md()
                .max(study.fixed_string_length() + study.step)
                .max(top)
                .min(study.total_depth);
            match swivel_sub::depth_where_critical_displacement_reaches(
                study, limit, shallowest, 1.0,
            )
            .map_err(ConceptError::Model)?
            {
                Some((d, x)) => (d, IntervalEnd::CriticalDisplacement, Some(x)),
                None => (
                    study.total_depth,
                    IntervalEnd::TotalDepth,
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

/// Motors and pumps the settings allow (input has checked the names).
fn chosen<'a>(
    cat: &'a Catalogs,
    s: &PdmSettings,
) -> Result<(Vec<&'a Motor>, Vec<&'a Pump>), String> {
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

use pdm_tool::{Motor, Pump};

/// Size the PDM tool: the fixed stack when the settings give motors and a gear ratio (each
/// motor at its catalogue operating flow unless `flow` is set), otherwise the design-space
/// search. `keep`: ranked configurations kept.
pub fn size_pdm_tool(
    cat: &Catalogs,
    s: &ConceptSettings,
    req: &Requirement,
    keep: usize,
) -> Result<(Sizing, Option<Search>), ConceptError> {
    let (motors, pumps) = chosen(cat, &s.pdm).map_err(ConceptError::Model)?;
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
    match (s.pdm.motors, s.pdm.gear_ratio, motors.first()) {
        (Some(n), Some(i), Some(&motor)) => {
            let flow = s.pdm.flow.unwrap_or(motor.operating_flow);
            let stack = Stack {
                motor,
                motors: n,
                arrangement: s.pdm.arrangement.unwrap_or(Arrangement::Parallel),
                gear_ratio: i,
                gear_efficiency: s.pdm.gear_efficiency,
                motor_flow: flow,
            };
            let sizing = pdm_tool::size_stack(&stack, req, &limits, &pumps, &choice)
                .map_err(ConceptError::Model)?;
            Ok((sizing, None))
        }
        _ => {
            let arrangements = match s.pdm.arrangement {
                Some(a) => vec![a],
                None => vec![Arrangement::Parallel, Arrangement::Series],
            };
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
            let found =
                pdm_tool::search(&space, req, &limits, keep).map_err(ConceptError::Model)?;
            Ok((found.best.clone(), Some(found)))
        }
    }
}

#[allow(clippy::too_many_arguments)]
fn concept(
    name: &str,
    checks: Vec<Check>,
    seconds: f64,
    connections_per_trip: u32,
    connections_with_tool: u32,
    s: &ConceptSettings,
    installation_hours: f64,
    weight: f64,
) -> Concept {
    let t = connection::trip_time(
        seconds,
        connections_with_tool,
        installation_hours,
        s.connection.rig_rate_usd_per_day,
    );
    Concept {
        name: name.to_string(),
        feasible: checks.iter().all(|c| c.pass),
        checks,
        added_seconds_per_connection: t.added_seconds_per_connection,
        connections_per_trip,
        connections_with_tool,
        added_hours_per_trip: t.added_hours_per_trip,
        added_cost_per_trip_usd: t.added_cost_per_trip_usd,
        installation_hours_per_trip: installation_hours,
        gross_weight_kg: weight,
    }
}

/// Evaluate the three concepts for a study whose mechanics are `mech`, with the study's
/// concept settings and catalogues.
pub fn evaluate(study: &Study, mech: &MechanicsResult) -> Result<ConceptResults, ConceptError> {
    evaluate_with(study, mech, &study.catalogs, &study.concepts)
}

/// [`evaluate`] with other catalogues or settings (the command line adjusts them from flags).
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
    let per_trip = connection::connections(study.total_depth, stand);
    let with_tool = connection::connections(interval.length_m, stand);
    let operating_speed = req.speed;
    // shallower connections need more speed than the study's TD (section 5.3.2)
    let mut findings = Vec::new();
    if let (Some(m), Some(at)) = (envelope.max_rpm, envelope.at_md_m) {
        if s.requirement_basis == RequirementBasis::TotalDepth
            && s.required_speed.is_none()
            && m > req.speed / RPM * 1.001
        {
            findings.push(ConceptFinding::SizedForTotalDepthOnly {
                sized_rpm: req.speed / RPM,
                interval_max_rpm: m,
                at_md_m: at,
            });
        }
    }

    // PDM tool: each run covers the install depth of string; made up and tested each run
    let (sizing, search) = size_pdm_tool(cat, s, &req, 10)?;
    let runs = if s.pdm.install_depth > 0.0 {
        connection::connections(interval.length_m, s.pdm.install_depth)
    } else {
        0
    };
    let pdm_concept = concept(
        PDM_TOOL,
        sizing.checks.clone(),
        s.connection.transition,
        per_trip,
        with_tool,
        s,
        runs as f64 * s.pdm.installation_per_run / 3600.0,
        s.pdm.mass,
    );

    // Swivel sub
    let sections = study.sections().map_err(ConceptError::Model)?;
    let top_section = sections
        .last()
        .ok_or_else(|| ConceptError::Model("the string has no sections".into()))?;
    let stand_weight = top_section.weight_per_length * stand * study.gravity;
    let mut swivel_settings = s.swivel.clone();
    swivel_settings.operating_speed = Some(operating_speed);
    // the locked sub holds at the make-up torque of the connection it sits in
    if !s.swivel.locked_torque_rating_given {
        swivel_settings.locked_torque_rating =
            study.weakest_make_up_torque(interval.top_md_m, interval.bottom_md_m, s.make_up_torque);
    }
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
    let swivel_concept = concept(
        SWIVEL_SUB,
        swivel.checks.clone(),
        s.connection.swivel_activation + s.connection.transition,
        per_trip,
        with_tool,
        s,
        0.0,
        swivel.total_mass_kg,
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
    let irn_concept = concept(
        ROTATING_IRN,
        irn.checks.clone(),
        irn.added_seconds_per_connection,
        per_trip,
        with_tool,
        s,
        0.0,
        irn.mass_kg,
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
        findings,
    })
}
