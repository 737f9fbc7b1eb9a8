//! The tool concepts as models fed by the mechanics core: the three of thesis chapter 7 —
//! the downhole PDM tool with its mud pumps ([`pdm_tool`]), the swivel sub ([`swivel_sub`])
//! and the rotating iron roughneck ([`rotating_irn`]) — and any the study defines from data
//! ([`custom`]). Each is a [`ConceptModel`] in the [`registry`]: it answers "does it work,
//! with what margin, how fast can it turn the string, what does it add to a connection",
//! and [`connection`] turns that into time and cost per trip.
//!
//! [`evaluate`] is the entry point: `Study` + `MechanicsResult` → [`ConceptResults`].

pub mod connection;
pub mod custom;
pub mod model;
pub mod pdm_tool;
pub mod rotating_irn;
pub mod swivel_sub;

use serde::{Deserialize, Serialize};

use crate::domain::catalog::CatalogError;
pub use crate::domain::catalog::Catalogs;
pub use crate::domain::concepts::{
    Arrangement, ConceptSettings, IrnSettings, PdmSettings, RequirementBasis, RotationPattern,
    SwivelSettings,
};
use crate::domain::{GeometryError, Study};
use crate::mechanics::{MechanicsError, MechanicsResult};
pub use model::{
    built_in_names, pattern_groups, patterns, registry, series_reliability, Answer, Capacity,
    ConceptDetail, ConceptModel, ConnectionStep, Context, CustomDetail, Deliverable, Evaluation,
    PatternGroup, ReviewQuestion, SpeedLimit, SpeedReference, StepName, BOP_BORE_M, BUILT_IN,
};
pub use pdm_tool::size_pdm_tool;
use pdm_tool::{PdmToolResult, Requirement};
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
    /// a concept defined from data: its largest speed against the required speed
    Speed,
    /// … its largest torque against the torque it turns the string against
    Torque,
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
            CheckKind::OutputSpeed
                | CheckKind::RkbSpeed
                | CheckKind::TopDriveSpinInSpeed
                | CheckKind::Speed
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
            CheckKind::Speed => "speed",
            CheckKind::Torque => "torque",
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
            | CheckKind::TongBreakOut
            | CheckKind::Torque => SiUnit::NewtonMetre,
            CheckKind::OutputSpeed
            | CheckKind::RkbSpeed
            | CheckKind::TopDriveSpinInSpeed
            | CheckKind::Speed => SiUnit::RadianPerSecond,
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

/// One concept as its model answers it: the `stickslip concepts --json` contract (keep the
/// names).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Concept {
    pub name: String,
    /// how it turns the string through a connection
    pub pattern: RotationPattern,
    pub checks: Vec<Check>,
    pub feasible: bool,
    /// the largest speed, torque and power it turns the string with, as sized
    pub capacity: Capacity,
    /// the fastest it turns the string: the highest speed its checks allow, and which
    /// check limits it
    pub deliverable: Deliverable,
    /// the steps it adds to each connection; their sum is `added_seconds_per_connection`
    pub sequence: Vec<ConnectionStep>,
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
    /// purchase and fit-out [USD]; `None` where the concept gives none
    pub capex_usd: Option<f64>,
    /// probability that one connection runs without a failure of the concept [-]; `None`
    /// where the concept gives none
    pub reliability_per_connection: Option<f64>,
    /// the questions a pilot review asks of it, with what the model says
    pub review: Vec<ReviewQuestion>,
    /// its own numbers behind its report section (the PDM sizing, the subs, the IRN's
    /// sequence, a custom concept's basis)
    pub detail: ConceptDetail,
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
    /// the study's concepts in the registry's order: the built-in ones (PDM tool, swivel
    /// sub, rotating IRN), then the study's own
    pub concepts: Vec<Concept>,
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

    /// The PDM tool's sizing, when the study has the concept.
    pub fn pdm_tool(&self) -> Option<&PdmToolResult> {
        self.concepts.iter().find_map(|c| match &c.detail {
            ConceptDetail::PdmTool(d) => Some(d.as_ref()),
            _ => None,
        })
    }

    /// The swivel sub's numbers, when the study has the concept.
    pub fn swivel_sub(&self) -> Option<&SwivelSubResult> {
        self.concepts.iter().find_map(|c| match &c.detail {
            ConceptDetail::SwivelSub(d) => Some(d),
            _ => None,
        })
    }

    /// The rotating IRN's numbers, when the study has the concept.
    pub fn rotating_irn(&self) -> Option<&RotatingIrnResult> {
        self.concepts.iter().find_map(|c| match &c.detail {
            ConceptDetail::RotatingIrn(d) => Some(d),
            _ => None,
        })
    }

    /// Each concept's name and rotation pattern.
    pub fn patterns(&self) -> Vec<(String, RotationPattern)> {
        self.concepts
            .iter()
            .map(|c| (c.name.clone(), c.pattern))
            .collect()
    }
}

/// Bit depths sampled for [`speed_envelope`].
pub const ENVELOPE_SAMPLES: usize = 12;

/// The concept models could not be evaluated for this study.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ConceptError {
    #[error(transparent)]
    Mechanics(#[from] MechanicsError),
    #[error(transparent)]
    Geometry(#[from] GeometryError),
    #[error(transparent)]
    Catalog(#[from] CatalogError),
    #[error(transparent)]
    Pdm(#[from] pdm_tool::PdmError),
}

/// Torque [N·m] at measured depth `md` [m] on the mechanics core's hoisting profile.
pub fn torque_at_depth(study: &Study, md: f64) -> Result<f64, MechanicsError> {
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
            torque_at_depth(study, install)?,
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
        (None, None) => match mech.windows.t1.min_rpm {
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
            study.with_total_depth(md)?
        };
        let mech = crate::mechanics::analyse(&cut)?;
        let rpm = mech.windows.t1.min_rpm;
        // above the kick-off there is no friction: the torque there is the surface torque
        let torque = if install_depth <= mech.kick_off_md_m {
            mech.surface_torque_nm
        } else {
            torque_at_depth(&cut, install_depth.min(md))?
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
            )? {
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

/// Evaluate the study's concepts (the [`registry`]) for a study whose mechanics are
/// `mech`, with the study's concept settings and catalogues.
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
    let context = Context {
        study,
        mechanics: mech,
        catalogs: cat,
        settings: s,
        requirement: &req,
        requirements: &requirements,
        interval: &interval,
        stand_length: stand,
        connections_with_tool: with_tool,
    };
    let concepts = registry(s)
        .into_iter()
        .map(|model| {
            let e = model.evaluate(&context)?;
            Ok(concept(
                model.name(),
                model.pattern(s),
                e,
                per_trip,
                with_tool,
                s.connection.rig_rate_usd_per_day,
            ))
        })
        .collect::<Result<Vec<_>, ConceptError>>()?;
    Ok(ConceptResults {
        study: study.name.clone(),
        requirements,
        interval,
        speed_envelope: envelope,
        stand_length_m: stand,
        rig_rate_usd_per_day: s.connection.rig_rate_usd_per_day,
        concepts,
        findings,
    })
}

/// A concept from its model's answers, with its time and cost over a trip of
/// `connections_per_trip`, `connections_with_tool` of them in the slip interval.
fn concept(
    name: &str,
    pattern: RotationPattern,
    e: Evaluation,
    connections_per_trip: u32,
    connections_with_tool: u32,
    rig_rate_usd_per_day: f64,
) -> Concept {
    let seconds: f64 = e.sequence.iter().map(|s| s.added_s).sum();
    let installation_hours = e.installation_s_per_trip / 3600.0;
    let t = connection::trip_time(
        seconds,
        connections_with_tool,
        installation_hours,
        rig_rate_usd_per_day,
    );
    Concept {
        name: name.to_string(),
        pattern,
        feasible: e.checks.iter().all(|c| c.pass),
        checks: e.checks,
        capacity: e.capacity,
        deliverable: e.deliverable,
        sequence: e.sequence,
        added_seconds_per_connection: t.added_seconds_per_connection,
        connections_per_trip,
        connections_with_tool,
        added_hours_per_trip: t.added_hours_per_trip,
        added_cost_per_trip_usd: t.added_cost_per_trip_usd,
        installation_hours_per_trip: installation_hours,
        gross_weight_kg: e.mass_kg,
        capex_usd: e.capex_usd,
        reliability_per_connection: e.reliability_per_connection,
        review: e.review,
        detail: e.detail,
    }
}
