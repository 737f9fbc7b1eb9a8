//! The `concepts: (...)` section of a study file and its checks into
//! [`crate::domain::concepts::ConceptSettings`]. Every field is optional; the defaults are
//! the thesis's numbers where it gives them, and stated assumptions where it does not.

use serde::{Deserialize, Serialize};

use super::check::Checker;
use crate::domain::catalog::Catalogs;
use crate::domain::concepts::{
    Arrangement, ConceptSettings, ConnectionSettings, CustomConcept, CustomStep, EconomicsSettings,
    IrnSettings, PdmSettings, RequirementBasis, RotationPattern, SwivelSettings, TrappedTorque,
    DEFAULT_GEAR_RATIOS,
};
use crate::domain::scoring::{concept_slug, name_key};
use crate::domain::Study;
use crate::units::{Kind, M3_PER_GAL, M_PER_IN};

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
    /// how capital and development are amortised
    #[serde(default)]
    pub economics: EconomicsFile,
    #[serde(default)]
    pub pdm_tool: PdmToolFile,
    #[serde(default)]
    pub swivel_sub: SwivelSubFile,
    #[serde(default)]
    pub rotating_irn: RotatingIrnFile,
    /// concepts defined from data, after the built-in ones
    #[serde(default)]
    pub custom: Vec<CustomConceptFile>,
}

/// How a custom concept turns the string: `continuous`, `stop_restore(stop: "2 s")` or
/// `downhole`.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum PatternFile {
    /// from the rig floor, without a stop
    Continuous,
    /// from the rig floor, with one stop at mean sea level, then the twist restored
    StopRestore { stop: String },
    /// from a tool in the string (at `install_depth`)
    Downhole,
}

/// One step a custom concept adds to a connection.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct StepFile {
    pub step: String,
    pub time: String,
}

/// `concepts.custom: [(...)]`: a concept defined from data. Every number is required: the
/// program has none of its own for a concept it does not model.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct CustomConceptFile {
    pub name: String,
    pub pattern: PatternFile,
    /// the fastest it turns the string
    pub max_rpm: String,
    /// the largest torque it turns the string against
    pub max_torque: String,
    /// the power it delivers to the string
    pub power: String,
    /// the steps it adds to each connection, each with the time it adds
    pub sequence: Vec<StepFile>,
    pub installation_per_trip: String,
    pub capex_usd: f64,
    /// development and certification before the first well (default: not given, costed as
    /// none)
    #[serde(default)]
    pub development_usd: Option<f64>,
    /// probability that one connection runs without a failure of the concept
    pub reliability_per_connection: f64,
    /// rig time to recover from one failure of the concept (default: not given, costed as
    /// none)
    #[serde(default)]
    pub failure_recovery: Option<String>,
    pub mass: String,
    /// depth of a downhole concept (default: the PDM tool's `install_depth`)
    #[serde(default)]
    pub install_depth: Option<String>,
    /// one score per criterion of the criteria file, by criterion name, unless the criteria
    /// file scores the concept itself
    #[serde(default)]
    pub scores: Vec<(String, f64)>,
    /// where the numbers come from
    #[serde(default)]
    pub source: Option<String>,
}

#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ConnectionFile {
    /// default 93 ft, a triple stand (the thesis's own study sets chapter 8's 30 ft)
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
    /// rig time lost to one axial stick-slip event in the slips, from your own records; no
    /// default: without it the answer is the break-even lost time per event
    #[serde(default)]
    pub lost_time_per_event: Option<String>,
    /// `released` (default: the driller bleeds the top drive's torque off before the slips
    /// are set) or `kept` (the string keeps its twist)
    #[serde(default)]
    pub trapped_torque: Option<TrappedTorque>,
    /// drilling connections per well in the slip interval (default: one per stand drilled
    /// through it)
    #[serde(default)]
    pub drilling_connections: Option<u32>,
    /// trip connections per well in the slip interval (default: `operability.trips_per_well`
    /// × the stands of the interval)
    #[serde(default)]
    pub trip_connections: Option<u32>,
    /// the concepts used on drilling connections, by name (default: every concept)
    #[serde(default)]
    pub drilling_concepts: Option<Vec<String>>,
    /// the concepts used on trip connections, by name (default: those that turn the string
    /// without the top drive: on a trip the string runs on elevators)
    #[serde(default)]
    pub trip_concepts: Option<Vec<String>>,
}

/// `concepts.economics: (...)`.
#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct EconomicsFile {
    /// wells over which capital and development are amortised (default 10, an assumption)
    #[serde(default)]
    pub wells: Option<f64>,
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
    /// the rig's motor catalogue, a RON file in the format of `concepts/catalog/motors.ron`,
    /// relative to the study file (default: the embedded Navi-Drill catalogue)
    #[serde(default)]
    pub motor_catalog: Option<String>,
    /// the rig's pump catalogue, a RON file in the format of `concepts/catalog/pumps.ron`,
    /// relative to the study file (default: the embedded NOV 12-P-160)
    #[serde(default)]
    pub pump_catalog: Option<String>,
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
    /// purchase of one tool once developed (default 500,000 USD, an assumption)
    #[serde(default)]
    pub capex_usd: Option<f64>,
    /// development and certification (default 5,000,000 USD, an assumption)
    #[serde(default)]
    pub development_usd: Option<f64>,
    /// probability that the tool fails at one connection (default 0.001, an assumption)
    #[serde(default)]
    pub failure_probability: Option<f64>,
    /// rig time to recover from one failure (default 4 h, an assumption)
    #[serde(default)]
    pub failure_recovery: Option<String>,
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
    /// default 0.001 per sub and trip (an assumption)
    #[serde(default)]
    pub failure_probability: Option<f64>,
    /// development and certification (default 1,000,000 USD, an assumption)
    #[serde(default)]
    pub development_usd: Option<f64>,
    /// rig time to recover from one failed sub (default 6 h, an assumption)
    #[serde(default)]
    pub failure_recovery: Option<String>,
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
    /// default 60 rpm (an assumption: a spinner or top drive spinning in a free stand)
    #[serde(default)]
    pub conventional_spin_speed: Option<String>,
    #[serde(default)]
    pub top_drive_max_speed: Option<String>,
    /// Table 10: 1000 kg
    #[serde(default)]
    pub mass: Option<String>,
    /// Table 10: 4 hours
    #[serde(default)]
    pub installation: Option<String>,
    /// purchase of the rotating kelly bushing and the rotating tong once developed (default
    /// 3,000,000 USD, an assumption)
    #[serde(default)]
    pub capex_usd: Option<f64>,
    /// development and certification (default 5,000,000 USD, an assumption)
    #[serde(default)]
    pub development_usd: Option<f64>,
    /// probability that the RKB or the tong fails at one connection (default 0.001, an
    /// assumption)
    #[serde(default)]
    pub failure_probability: Option<f64>,
    /// rig time to recover from one failure (default 1 h, an assumption)
    #[serde(default)]
    pub failure_recovery: Option<String>,
}

/// Wells over which capital and development are amortised when the study does not say
/// (`concepts.economics.wells`): an assumption, a rig's campaign of about two years.
pub const DEFAULT_WELLS: f64 = 10.0;

/// A quantity with a default, checked against its envelope.
fn q(c: &Checker, field: &str, v: &Option<String>, kind: Kind, default: &str) -> Option<f64> {
    c.measure(field, v.as_deref().unwrap_or(default), kind)
}

/// An optional quantity: `Some(None)` when absent, `None` when wrong.
fn opt(c: &Checker, field: &str, v: &Option<String>, kind: Kind) -> Option<Option<f64>> {
    match v {
        Some(t) => c.measure(field, t, kind).map(Some),
        None => Some(None),
    }
}

/// An optional plain number against its envelope.
fn num(c: &Checker, field: &str, v: Option<f64>, default: f64) -> Option<f64> {
    c.number(field, v.unwrap_or(default))
}

/// An optional count against its envelope: `Some(None)` when absent.
fn count(c: &Checker, field: &str, v: Option<u32>) -> Option<Option<u32>> {
    match v {
        Some(n) => c.count(field, n as u64).map(|_| Some(n)),
        None => Some(None),
    }
}

/// A list of concept names (`concepts.connection.drilling_concepts` …): each must name one
/// of the `known` concepts, the built-in ones and the study's own (case-insensitive, kept as
/// the concept spells it); `Some(None)` when absent, `None` when a name is unknown.
fn concept_names(
    c: &Checker,
    field: &str,
    names: Option<&[String]>,
    known: &[String],
) -> Option<Option<Vec<String>>> {
    let Some(names) = names else {
        return Some(None);
    };
    let mut out = Vec::with_capacity(names.len());
    let mut ok = true;
    for (i, name) in names.iter().enumerate() {
        match known.iter().find(|k| k.eq_ignore_ascii_case(name.trim())) {
            Some(k) if out.contains(&k.to_string()) => {
                ok = false;
                c.error::<()>(
                    &format!("{field}.{i}"),
                    format!("\"{name}\""),
                    "is listed twice",
                );
            }
            Some(k) => out.push(k.to_string()),
            None => {
                ok = false;
                c.error::<()>(
                    &format!("{field}.{i}"),
                    format!("\"{name}\""),
                    format!(
                        "is not a concept; the concepts are {}",
                        known
                            .iter()
                            .map(|k| format!("\"{k}\""))
                            .collect::<Vec<_>>()
                            .join(", ")
                    ),
                );
            }
        }
    }
    ok.then_some(Some(out))
}

/// Check a `concepts` section (absent: all defaults).
pub fn check(c: &Checker, file: Option<&ConceptsFile>) -> Option<ConceptSettings> {
    let default = ConceptsFile::default();
    let file = file.unwrap_or(&default);
    let make_up_torque = q(
        c,
        "concepts.make_up_torque",
        &file.make_up_torque,
        Kind::Torque,
        "59090 N*m",
    );
    let breakout_fraction = num(c, "concepts.breakout_fraction", file.breakout_fraction, 0.8);

    let cf = &file.connection;
    let connection = (|| {
        let stand_length = q(
            c,
            "concepts.connection.stand_length",
            &cf.stand_length,
            Kind::Length,
            "93 ft",
        );
        let rig_rate = num(
            c,
            "concepts.connection.rig_rate_usd_per_day",
            cf.rig_rate_usd_per_day,
            500_000.0,
        );
        let transition = q(
            c,
            "concepts.connection.transition",
            &cf.transition,
            Kind::Time,
            "5 s",
        );
        let swivel_activation = q(
            c,
            "concepts.connection.swivel_activation",
            &cf.swivel_activation,
            Kind::Time,
            "10 s",
        );
        let irn_make_up = q(
            c,
            "concepts.connection.irn_make_up",
            &cf.irn_make_up,
            Kind::Time,
            "10 s",
        );
        let lost_time_per_event = opt(
            c,
            "concepts.connection.lost_time_per_event",
            &cf.lost_time_per_event,
            Kind::Time,
        );
        let drilling_connections = count(
            c,
            "concepts.connection.drilling_connections",
            cf.drilling_connections,
        );
        let trip_connections = count(
            c,
            "concepts.connection.trip_connections",
            cf.trip_connections,
        );
        let known: Vec<String> = crate::concepts::built_in_names()
            .iter()
            .map(|n| n.to_string())
            .chain(file.custom.iter().map(|k| k.name.trim().to_string()))
            .collect();
        let drilling_concepts = concept_names(
            c,
            "concepts.connection.drilling_concepts",
            cf.drilling_concepts.as_deref(),
            &known,
        );
        let trip_concepts = concept_names(
            c,
            "concepts.connection.trip_concepts",
            cf.trip_concepts.as_deref(),
            &known,
        );
        Some(ConnectionSettings {
            trapped_torque: cf.trapped_torque.unwrap_or_default(),
            drilling_connections: drilling_connections?,
            trip_connections: trip_connections?,
            drilling_concepts: drilling_concepts?,
            trip_concepts: trip_concepts?,
            lost_time_per_event: lost_time_per_event?,
            stand_length: stand_length?,
            rig_rate_usd_per_day: rig_rate?,
            transition: transition?,
            swivel_activation: swivel_activation?,
            irn_make_up: irn_make_up?,
        })
    })();

    let economics = num(
        c,
        "concepts.economics.wells",
        file.economics.wells,
        DEFAULT_WELLS,
    )
    .map(|wells| EconomicsSettings { wells });

    let pf = &file.pdm_tool;
    let pdm = (|| {
        let gear_efficiency = num(
            c,
            "concepts.pdm_tool.gear_efficiency",
            pf.gear_efficiency,
            1.0,
        );
        let gear_ratio = match pf.gear_ratio {
            Some(i) => c.number("concepts.pdm_tool.gear_ratio", i).map(Some),
            None => Some(None),
        };
        let gear_ratios = match &pf.gear_ratios {
            Some(v) if v.is_empty() => c.error(
                "concepts.pdm_tool.gear_ratios",
                "[]",
                "give at least one gear ratio, e.g. [1, 2, 4]",
            ),
            Some(v) => v
                .iter()
                .enumerate()
                .map(|(k, &i)| c.number(&format!("concepts.pdm_tool.gear_ratios.{k}"), i))
                .collect::<Vec<_>>()
                .into_iter()
                .collect::<Option<Vec<f64>>>(),
            None => Some(DEFAULT_GEAR_RATIOS.to_vec()),
        };
        let spm = match pf.spm {
            Some(s) => c.number("concepts.pdm_tool.spm", s).map(Some),
            None => Some(None),
        };
        let spm_step = num(c, "concepts.pdm_tool.spm_step", pf.spm_step, 1.0);
        let install_depth = q(
            c,
            "concepts.pdm_tool.install_depth",
            &pf.install_depth,
            Kind::Length,
            "100 m",
        );
        let circulating_loss = q(
            c,
            "concepts.pdm_tool.circulating_loss",
            &pf.circulating_loss,
            Kind::Pressure,
            "2000 psi",
        );
        let motors = count(c, "concepts.pdm_tool.motors", pf.motors);
        let max_motors = count(c, "concepts.pdm_tool.max_motors", pf.max_motors);
        let flow = opt(c, "concepts.pdm_tool.flow", &pf.flow, Kind::Flow);
        let flow_step = q(
            c,
            "concepts.pdm_tool.flow_step",
            &pf.flow_step,
            Kind::Flow,
            "10 gpm",
        );
        let pumps = count(c, "concepts.pdm_tool.pumps", pf.pumps);
        let pumps_available = count(c, "concepts.pdm_tool.pumps_available", pf.pumps_available);
        let liner = opt(c, "concepts.pdm_tool.liner", &pf.liner, Kind::Length);
        let installation_per_run = q(
            c,
            "concepts.pdm_tool.installation_per_run",
            &pf.installation_per_run,
            Kind::Time,
            "10 min",
        );
        let mass = q(c, "concepts.pdm_tool.mass", &pf.mass, Kind::Mass, "200 kg");
        let capex_usd = num(c, "concepts.pdm_tool.capex_usd", pf.capex_usd, 500_000.0);
        let development_usd = num(
            c,
            "concepts.pdm_tool.development_usd",
            pf.development_usd,
            5_000_000.0,
        );
        let failure_probability = num(
            c,
            "concepts.pdm_tool.failure_probability",
            pf.failure_probability,
            1e-3,
        );
        let failure_recovery = q(
            c,
            "concepts.pdm_tool.failure_recovery",
            &pf.failure_recovery,
            Kind::Time,
            "4 h",
        );
        if pf.motors.is_some() != pf.gear_ratio.is_some() {
            c.invalid::<()>("a fixed PDM stack needs both `concepts.pdm_tool.motors` and `concepts.pdm_tool.gear_ratio` (--motors N --ratio I); give neither to search the design space");
        }
        Some(PdmSettings {
            install_depth: install_depth?,
            circulating_loss: circulating_loss?,
            gear_efficiency: gear_efficiency?,
            motor: pf.motor.clone(),
            motors: motors?,
            arrangement: pf.arrangement,
            gear_ratio: gear_ratio?,
            flow: flow?,
            max_motors: max_motors?.unwrap_or(6),
            gear_ratios: gear_ratios?,
            flow_step: flow_step?,
            pump: pf.pump.clone(),
            pumps: pumps?,
            pumps_available: pumps_available?.unwrap_or(3),
            liner: liner?,
            spm: spm?,
            spm_step: spm_step?,
            installation_per_run: installation_per_run?,
            mass: mass?,
            capex_usd: capex_usd?,
            development_usd: development_usd?,
            failure_probability: failure_probability?,
            failure_recovery: failure_recovery?,
        })
    })();

    let sf = &file.swivel_sub;
    let swivel = (|| {
        let locked_torque_rating = match &sf.locked_torque_rating {
            Some(t) => c.measure("concepts.swivel_sub.locked_torque_rating", t, Kind::Torque),
            None => make_up_torque,
        };
        let activation_stop = q(
            c,
            "concepts.swivel_sub.activation_stop",
            &sf.activation_stop,
            Kind::Time,
            "1 s",
        );
        let bearing_friction = num(
            c,
            "concepts.swivel_sub.bearing_friction",
            sf.bearing_friction,
            0.1,
        );
        let bearing_diameter = q(
            c,
            "concepts.swivel_sub.bearing_diameter",
            &sf.bearing_diameter,
            Kind::Length,
            "5 in",
        );
        let unit_mass = q(
            c,
            "concepts.swivel_sub.unit_mass",
            &sf.unit_mass,
            Kind::Mass,
            "30 kg",
        );
        let unit_cost_usd = num(
            c,
            "concepts.swivel_sub.unit_cost_usd",
            sf.unit_cost_usd,
            8000.0,
        );
        let failure_probability = num(
            c,
            "concepts.swivel_sub.failure_probability",
            sf.failure_probability,
            1e-3,
        );
        let development_usd = num(
            c,
            "concepts.swivel_sub.development_usd",
            sf.development_usd,
            1_000_000.0,
        );
        let failure_recovery = q(
            c,
            "concepts.swivel_sub.failure_recovery",
            &sf.failure_recovery,
            Kind::Time,
            "6 h",
        );
        Some(SwivelSettings {
            development_usd: development_usd?,
            failure_recovery: failure_recovery?,
            failure_probability: failure_probability?,
            locked_torque_rating: locked_torque_rating?,
            locked_torque_rating_given: sf.locked_torque_rating.is_some(),
            activation_stop: activation_stop?,
            operating_speed: None,
            bearing_friction: bearing_friction?,
            bearing_diameter: bearing_diameter?,
            unit_mass: unit_mass?,
            unit_cost_usd: unit_cost_usd?,
        })
    })();

    let rf = &file.rotating_irn;
    let irn = (|| {
        let f = |name: &str| format!("concepts.rotating_irn.{name}");
        let rkb_max_speed = q(
            c,
            &f("rkb_max_speed"),
            &rf.rkb_max_speed,
            Kind::RotationalSpeed,
            "250 rpm",
        );
        let rkb_max_torque = q(
            c,
            &f("rkb_max_torque"),
            &rf.rkb_max_torque,
            Kind::Torque,
            "40000 ft*lbf",
        );
        let rkb_power = q(c, &f("rkb_power"), &rf.rkb_power, Kind::Power, "1000 hp");
        let tong_make_up = q(
            c,
            &f("tong_make_up"),
            &rf.tong_make_up,
            Kind::Torque,
            "80000 ft*lbf",
        );
        let tong_break_out = q(
            c,
            &f("tong_break_out"),
            &rf.tong_break_out,
            Kind::Torque,
            "80000 ft*lbf",
        );
        let spin_speed_difference = q(
            c,
            &f("spin_speed_difference"),
            &rf.spin_speed_difference,
            Kind::RotationalSpeed,
            "20 rpm",
        );
        let thread_turns = num(c, &f("thread_turns"), rf.thread_turns, 6.0);
        let conventional_spin_speed = q(
            c,
            &f("conventional_spin_speed"),
            &rf.conventional_spin_speed,
            Kind::RotationalSpeed,
            "60 rpm",
        );
        let top_drive_max_speed = q(
            c,
            &f("top_drive_max_speed"),
            &rf.top_drive_max_speed,
            Kind::RotationalSpeed,
            "250 rpm",
        );
        let mass = q(c, &f("mass"), &rf.mass, Kind::Mass, "1000 kg");
        let installation = q(c, &f("installation"), &rf.installation, Kind::Time, "4 h");
        let capex_usd = num(c, &f("capex_usd"), rf.capex_usd, 3_000_000.0);
        let development_usd = num(c, &f("development_usd"), rf.development_usd, 5_000_000.0);
        let failure_probability = num(c, &f("failure_probability"), rf.failure_probability, 1e-3);
        let failure_recovery = q(
            c,
            &f("failure_recovery"),
            &rf.failure_recovery,
            Kind::Time,
            "1 h",
        );
        Some(IrnSettings {
            rkb_max_speed: rkb_max_speed?,
            rkb_max_torque: rkb_max_torque?,
            rkb_power: rkb_power?,
            tong_make_up: tong_make_up?,
            tong_break_out: tong_break_out?,
            spin_speed_difference: spin_speed_difference?,
            thread_turns: thread_turns?,
            conventional_spin_speed: conventional_spin_speed?,
            top_drive_max_speed: top_drive_max_speed?,
            mass: mass?,
            installation: installation?,
            capex_usd: capex_usd?,
            development_usd: development_usd?,
            failure_probability: failure_probability?,
            failure_recovery: failure_recovery?,
        })
    })();

    let interval_top = opt(c, "concepts.interval_top", &file.interval_top, Kind::Length);
    let interval_bottom = opt(
        c,
        "concepts.interval_bottom",
        &file.interval_bottom,
        Kind::Length,
    );
    if let (Some(Some(a)), Some(Some(b))) = (interval_top, interval_bottom) {
        if b < a {
            c.error::<()>(
                "concepts.interval_bottom",
                format!("\"{}\"", file.interval_bottom.clone().unwrap_or_default()),
                "must not be shallower than concepts.interval_top",
            );
        }
    }
    let required_torque = opt(
        c,
        "concepts.required_torque",
        &file.required_torque,
        Kind::Torque,
    );
    let required_speed = opt(
        c,
        "concepts.required_rpm",
        &file.required_rpm,
        Kind::RotationalSpeed,
    );
    let custom = check_custom(c, &file.custom, pdm.as_ref().map(|p| p.install_depth));
    Some(ConceptSettings {
        requirement_basis: file.requirement_basis.unwrap_or_default(),
        required_torque: required_torque?,
        required_speed: required_speed?,
        make_up_torque: make_up_torque?,
        breakout_fraction: breakout_fraction?,
        interval_top: interval_top?,
        interval_bottom: interval_bottom?,
        connection: connection?,
        economics: economics?,
        pdm: pdm?,
        swivel: swivel?,
        irn: irn?,
        custom: custom?,
    })
}

/// Check the concepts a study defines from data: a name of its own, every number against
/// its envelope. `pdm_depth` [m] is the PDM tool's install depth, the default depth of a
/// downhole concept.
fn check_custom(
    c: &Checker,
    file: &[CustomConceptFile],
    pdm_depth: Option<f64>,
) -> Option<Vec<CustomConcept>> {
    let built_in = crate::concepts::built_in_names();
    let checked: Vec<Option<CustomConcept>> = file
        .iter()
        .enumerate()
        .map(|(k, cf)| {
            let f = |name: &str| format!("concepts.custom.{k}.{name}");
            let name = cf.name.trim();
            let name_ok = if concept_slug(name).is_empty() {
                c.error::<()>(
                    &f("name"),
                    format!("\"{}\"", cf.name),
                    "give the concept a name with a letter or digit, e.g. \"Rotating slips\"",
                );
                false
            } else if let Some(b) = built_in
                .iter()
                .find(|b| name_key(b) == name_key(name) || concept_slug(b) == concept_slug(name))
            {
                c.error::<()>(
                    &f("name"),
                    format!("\"{}\"", cf.name),
                    format!("is the built-in concept \"{b}\": give a custom concept a name of its own"),
                );
                false
            } else if let Some(j) = file[..k]
                .iter()
                .position(|o| concept_slug(&o.name) == concept_slug(name))
            {
                c.error::<()>(
                    &f("name"),
                    format!("\"{}\"", cf.name),
                    format!("repeats concepts.custom.{j}.name (\"{}\"): every concept needs a name of its own", file[j].name),
                );
                false
            } else {
                true
            };
            let pattern = match &cf.pattern {
                PatternFile::Continuous => Some(RotationPattern::Continuous),
                PatternFile::StopRestore { stop } => c
                    .measure(&f("pattern.stop"), stop, Kind::Time)
                    .map(|stop_s| RotationPattern::Stop { stop_s }),
                PatternFile::Downhole => match &cf.install_depth {
                    Some(d) => c
                        .measure(&f("install_depth"), d, Kind::Length)
                        .map(|depth_m| RotationPattern::Downhole { depth_m }),
                    None => pdm_depth.map(|depth_m| RotationPattern::Downhole { depth_m }),
                },
            };
            if cf.install_depth.is_some() && cf.pattern != PatternFile::Downhole {
                c.error::<()>(
                    &f("install_depth"),
                    format!("\"{}\"", cf.install_depth.clone().unwrap_or_default()),
                    "applies to a downhole concept only (pattern: downhole)",
                );
            }
            let max_speed = c.measure(&f("max_rpm"), &cf.max_rpm, Kind::RotationalSpeed);
            let max_torque = c.measure(&f("max_torque"), &cf.max_torque, Kind::Torque);
            let power = c.measure(&f("power"), &cf.power, Kind::Power);
            let sequence: Vec<Option<CustomStep>> = cf
                .sequence
                .iter()
                .enumerate()
                .map(|(j, st)| {
                    let time = c.measure(&f(&format!("sequence.{j}.time")), &st.time, Kind::Time);
                    if st.step.trim().is_empty() {
                        return c.error(
                            &f(&format!("sequence.{j}.step")),
                            "\"\"",
                            "say what the step is, e.g. \"set the rotating slips\"",
                        );
                    }
                    Some(CustomStep {
                        step: st.step.trim().to_string(),
                        time: time?,
                    })
                })
                .collect();
            let installation = c.measure(
                &f("installation_per_trip"),
                &cf.installation_per_trip,
                Kind::Time,
            );
            let capex = c.number(&f("capex_usd"), cf.capex_usd);
            let reliability = c.number(
                &f("reliability_per_connection"),
                cf.reliability_per_connection,
            );
            let development = match cf.development_usd {
                Some(v) => c.number(&f("development_usd"), v).map(Some),
                None => Some(None),
            };
            let recovery = opt(c, &f("failure_recovery"), &cf.failure_recovery, Kind::Time);
            let mass = c.measure(&f("mass"), &cf.mass, Kind::Mass);
            if !name_ok {
                return None;
            }
            Some(CustomConcept {
                name: name.to_string(),
                pattern: pattern?,
                max_speed: max_speed?,
                max_torque: max_torque?,
                power: power?,
                sequence: sequence.into_iter().collect::<Option<Vec<_>>>()?,
                installation_per_trip: installation?,
                capex_usd: capex?,
                development_usd: development?,
                reliability_per_connection: reliability?,
                failure_recovery: recovery?,
                mass: mass?,
                source: cf.source.clone().filter(|s| !s.trim().is_empty()),
            })
        })
        .collect();
    checked.into_iter().collect()
}

/// Checks of the concept settings against the rest of the study: the PDM tool sits in the
/// string, and the fixed motor, pump, liner and flow exist in the catalogues.
pub fn check_in_study(c: &Checker, study: &Study, catalogs_read: bool) {
    let s = &study.concepts;
    if s.pdm.install_depth > study.total_depth {
        c.error::<()>(
            "concepts.pdm_tool.install_depth",
            format!("{:.1} m", s.pdm.install_depth),
            format!(
                "is deeper than the string ({:.1} m): the tool must sit in the string",
                study.total_depth
            ),
        );
    }
    for (k, cc) in s.custom.iter().enumerate() {
        if let RotationPattern::Downhole { depth_m } = cc.pattern {
            if depth_m > study.total_depth {
                c.error::<()>(
                    &format!("concepts.custom.{k}.install_depth"),
                    format!("{depth_m:.1} m"),
                    format!(
                        "is deeper than the string ({:.1} m): a downhole concept must sit in the string",
                        study.total_depth
                    ),
                );
            }
        }
    }
    // the names against the catalogues only where the study's own were read
    if catalogs_read {
        check_against_catalogs(c, s, &study.catalogs);
    }
}

/// The chosen motor and pump exist, the liner is in every chosen pump's table, and a fixed
/// flow lies in every chosen motor's range (an error, not clamped: the data sheet says
/// nothing outside it). `--motor`, `--liner`, `--flow` change these after loading, so the
/// command line calls this again.
pub fn check_against_catalogs(c: &Checker, s: &ConceptSettings, cat: &Catalogs) {
    let motors: Vec<_> = match &s.pdm.motor {
        Some(n) => match cat.motor(n) {
            Ok(m) => vec![m],
            Err(e) => {
                c.error::<()>(
                    "concepts.pdm_tool.motor (--motor)",
                    format!("\"{n}\""),
                    e.to_string(),
                );
                Vec::new()
            }
        },
        None => cat.motors.iter().collect(),
    };
    let pumps: Vec<_> = match &s.pdm.pump {
        Some(n) => match cat.pump(n) {
            Ok(p) => vec![p],
            Err(e) => {
                c.error::<()>(
                    "concepts.pdm_tool.pump (--pump)",
                    format!("\"{n}\""),
                    e.to_string(),
                );
                Vec::new()
            }
        },
        None => cat.pumps.iter().collect(),
    };
    if let Some(d) = s.pdm.liner {
        for p in &pumps {
            if let Err(m) = p.liner(d) {
                c.error::<()>(
                    "concepts.pdm_tool.liner (--liner)",
                    format!("{:.3} in", d / M_PER_IN),
                    m.to_string(),
                );
            }
        }
    }
    if let Some(q) = s.pdm.flow {
        let gpm = |q: f64| q / M3_PER_GAL * 60.0;
        // a fixed stack uses the first chosen motor; a search must fit every motor searched
        let checked = if s.pdm.motors.is_some() {
            &motors[..motors.len().min(1)]
        } else {
            &motors[..]
        };
        for m in checked {
            if q < m.flow_min * (1.0 - 1e-9) || q > m.flow_max * (1.0 + 1e-9) {
                c.error::<()>(
                    "concepts.pdm_tool.flow (--flow)",
                    format!("{:.0} gpm", gpm(q)),
                    format!("is outside the {}'s flow range {:.0} to {:.0} gpm (an error, not clamped: the data sheet says nothing outside it)", m.name, gpm(m.flow_min), gpm(m.flow_max)),
                );
            }
        }
    }
}
