//! The decision a reader takes from the study: one recommended speed band over the slip
//! interval, a cost–benefit line per concept against today's practice (no rotation in the
//! slips), each concept's reliability over a trip, the assumptions that shape the answer
//! with their sources, the questions a pilot review asks of each concept (its model's), and
//! the verdict.
//!
//! Everything here is numbers and typed facts read from the finished layers (mechanics,
//! vibration, concepts, operability, sensitivity, the simulator's sweep); the words are the
//! presentation layer's.

use serde::{Deserialize, Serialize};

pub use crate::concepts::pdm_tool::ring_outer_diameter;
pub use crate::concepts::swivel_sub::StringReliability;
pub use crate::concepts::{series_reliability, Answer, ReviewQuestion, SpeedReference, BOP_BORE_M};
use crate::concepts::{CheckKind, ConceptResults};
use crate::domain::Study;
use crate::mechanics::vibration::analysis::VibrationResult;
use crate::mechanics::MechanicsResult;
use crate::results::operability::OperabilityResult;
use crate::scoring::ScoreResult;
use crate::units::{Kind, RAD_PER_S_PER_RPM as RPM};

use super::sensitivity::{Input, SensitivityResult};
use super::{DynamicChecks, RotationPattern};

/// The name of today's practice in every table: no rotation in the slips, wait on weather.
pub const BASELINE: &str = "No rotation (today)";

/// A range of rotary speed [rpm].
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct RpmRange {
    pub low_rpm: f64,
    pub high_rpm: f64,
}

/// One concept's deliverable speed against the band.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct ConceptSpeed {
    pub name: String,
    pub reference: SpeedReference,
    /// the fastest speed it delivers as sized [rpm]
    pub deliverable_rpm: f64,
    /// it reaches the recommended band's lower end
    pub reaches_band: bool,
}

/// One recommended band of rotary speed for the whole slip interval.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct SpeedBand {
    /// eq. 5.30 with the bit at TD [rpm]; `None`: the heave never reaches x_crit
    pub td_required_rpm: Option<f64>,
    /// the largest eq. 5.30 speed over the bit depths of the slip interval [rpm]
    pub interval_required_rpm: Option<f64>,
    /// … at this bit depth [m]
    pub interval_required_md_m: Option<f64>,
    /// the quasi-static requirement the band starts from: the interval's, else TD's [rpm]
    pub required_rpm: Option<f64>,
    /// the lowest swept speed from which the simulator (continuous rotation, bit at TD)
    /// shows no axial slip [rpm]; `None`: no sweep, or it slips at every swept speed
    pub simulated_slip_free_rpm: Option<f64>,
    /// the simulator confirms the requirement: no slip at or above `td_required_rpm`
    pub simulator_confirms: Option<bool>,
    /// torsional resonance bands of the string at TD (chapter 6) [rpm]: the string is
    /// longest there and its lowest modes are lowest
    pub resonance_bands: Vec<RpmRange>,
    /// the top of the band: the top drive's rated speed [rpm]
    pub upper_rpm: f64,
    /// [required, upper] without the resonance bands
    pub clear: Vec<RpmRange>,
    /// the lowest clear range: the least power that keeps the string out of stick-slip
    pub recommended: Option<RpmRange>,
    pub concepts: Vec<ConceptSpeed>,
}

/// Today's practice over one trip.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Baseline {
    /// connections over the slip interval per trip
    pub interval_connections: u32,
    /// share of the year a connection without rotation is free of axial stick-slip, at the
    /// site [-]
    pub operability: f64,
    /// connections per trip expected to stick-slip: interval connections × (1 − operability)
    pub events_per_trip: f64,
    /// … × lost time per event [h]
    pub lost_hours_per_trip: f64,
    /// … at the rig rate [USD]
    pub lost_usd_per_trip: f64,
    /// mean wait for a window, with a hindcast [h]
    pub mean_wait_h: Option<f64>,
}

/// What the benefit is counted from.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum BenefitBasis {
    /// the baseline makes its connections and loses time per stick-slip event
    StickSlipEvents,
    /// the baseline waits on weather for a window (a hindcast gives the waits)
    WaitingOnWeather,
}

/// One concept's cost against its benefit, per trip, against the baseline.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct CostBenefit {
    pub name: String,
    pub feasible: bool,
    /// the share of the year it connects without stick-slip, never below the baseline's
    /// (a concept that cannot rotate the string leaves today's practice) [-]
    pub operability: f64,
    /// connections per trip it turns
    pub connections_with_tool: u32,
    /// stick-slip events it avoids per trip: connections with tool × (its − baseline's
    /// operability)
    pub events_avoided_per_trip: f64,
    /// … × lost time per event [h]
    pub lost_time_saved_h_per_trip: f64,
    /// waiting on weather saved per trip, with a hindcast [h]
    pub wait_saved_h_per_trip: Option<f64>,
    pub basis: BenefitBasis,
    /// the saved hours of `basis` at the rig rate [USD]
    pub benefit_per_trip_usd: f64,
    /// its added connection time and installation at the rig rate [USD]
    pub added_cost_per_trip_usd: f64,
    /// of which installation [h]
    pub installation_hours_per_trip: f64,
    pub net_per_trip_usd: f64,
    /// the lost time per event at which it breaks even (events basis) [h]; `None`: it
    /// avoids no event
    pub break_even_lost_time_h: Option<f64>,
    /// its purchase and fit-out, when the concept gives one [USD]
    #[serde(default)]
    pub capex_usd: Option<f64>,
    /// trips until the net benefit pays the capital back; `None`: no capital given, or no
    /// net benefit
    #[serde(default)]
    pub payback_trips: Option<f64>,
}

/// One concept's reliability over a trip, from its reliability per connection.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct ConceptReliability {
    pub name: String,
    /// probability that one connection runs without a failure of the concept [-]
    pub per_connection: f64,
    /// connections per trip it is used at (the slip interval's)
    pub connections: u32,
    /// no failure over the trip: rⁿ [-]
    pub trip_reliability: f64,
    /// expected failures per trip: n·(1 − r)
    pub expected_failures_per_trip: f64,
}

/// Where an assumption's value comes from.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum AssumptionSource {
    /// the study file sets it
    Study,
    /// the program's default, with the envelope's source for it
    Default { source: String },
}

/// A chapter that uses other constants than the study, to reproduce the thesis.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum AssumptionNote {
    /// Table 9's reproduction uses the thesis's G = 11.2e6 psi
    Table9ShearModulus { thesis_pa: f64 },
    /// the buoyancy factor implies this mud density
    ImpliedMudDensity,
    /// the PDM tool is installed in the riser: below the rotary table, above the BOP
    InstalledInRiser,
}

/// One input that shapes the answer.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Assumption {
    /// the study-file field (dotted path, as in the study-file reference)
    pub field: String,
    /// SI
    pub value: f64,
    /// its dimension; `None`: a plain number
    pub kind: Option<Kind>,
    pub source: AssumptionSource,
    pub note: Option<AssumptionNote>,
}

/// One concept's review.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct ConceptReview {
    pub name: String,
    pub questions: Vec<ReviewQuestion>,
}

/// A failing check and what it takes to pass it.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Fix {
    pub concept: String,
    pub check: CheckKind,
    /// in the check's unit
    pub requirement: f64,
    pub capacity: f64,
    /// capacity / requirement − 1
    pub margin: Option<f64>,
}

/// An end of a sensitivity range that changes the decision.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct AnswerChange {
    pub input: Input,
    /// `true`: the high end of the range
    pub high: bool,
    /// the input's value there (SI)
    pub value: Option<f64>,
    /// the first feasible concept of the model-based ranking there
    pub first_feasible: Option<String>,
    /// the required speed there [rpm]
    pub required_rpm: Option<f64>,
}

/// A concept's deliverable speed below the recommended band.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct SpeedShortfall {
    pub concept: String,
    pub deliverable_rpm: f64,
    pub needed_rpm: f64,
}

/// The verdict.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Verdict {
    /// the design heave never reaches x_crit: no rotation is needed
    NotNeeded,
    /// the concept is feasible and pays for itself per trip
    Pilot { concept: String },
    /// the concept is feasible but costs more per trip than it saves
    FeasibleButCostly { concept: String },
    /// no concept passes its checks
    NoneFeasible,
}

/// The decision and its conditions.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Decision {
    pub verdict: Verdict,
    /// the speed it must hold over the slip interval [rpm]
    pub band: Option<RpmRange>,
    /// its net benefit per trip [USD]
    pub net_per_trip_usd: Option<f64>,
    /// its share of the year without stick-slip against the baseline's [-]
    pub operability: Option<f64>,
    /// it reaches the recommended band's lower end (`None`: no band or no concept)
    pub reaches_band: Option<bool>,
    /// when it does not: the speed it delivers as rated and the band's lower end it needs,
    /// the design change that comes with the verdict
    pub speed_shortfall: Option<SpeedShortfall>,
    pub baseline_operability: f64,
    /// what the infeasible concepts need
    pub fixes: Vec<Fix>,
    /// the ends of the sensitivity ranges where the first feasible concept changes
    pub changes: Vec<AnswerChange>,
}

/// Which way a harm measure moved against no rotation.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Change {
    /// lower by more than [`HARM_TOLERANCE`]
    Lower,
    /// within [`HARM_TOLERANCE`]
    Same,
    Higher,
}

/// A harm measure counts as changed when it moves by more than this share of the
/// no-rotation value (the simulator's own sampling scatter is a few per cent).
pub const HARM_TOLERANCE: f64 = 0.05;

fn change(value: f64, baseline: f64) -> Change {
    let scale = baseline.abs().max(f64::MIN_POSITIVE);
    if value < baseline - HARM_TOLERANCE * scale {
        Change::Lower
    } else if value > baseline + HARM_TOLERANCE * scale {
        Change::Higher
    } else {
        Change::Same
    }
}

/// What a concept's verdict on harm rests on.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum HarmVerdict {
    /// fewer slips and less energy per slip, and the bottom-hole pressure no worse
    Reduces,
    /// some measures fall, others do not (e.g. fewer slips at the same peak BHA speed)
    Partly,
    /// nothing falls
    DoesNotReduce,
    /// no time-domain check ran
    NotSimulated,
}

/// One concept's harm measures in the time-domain check, against no rotation.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct ConceptHarm {
    pub name: String,
    pub pattern: RotationPattern,
    /// the time-domain check's measures; `None`: it did not run
    pub measures: Option<BaselineHarm>,
    pub slips: Change,
    pub peak_speed: Change,
    pub peak_acceleration: Change,
    pub slip_energy: Change,
    pub bhp_range: Option<Change>,
    pub verdict: HarmVerdict,
}

/// One rotation pattern's harm measures (no rotation's is the reference of every
/// [`ConceptHarm`]).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct BaselineHarm {
    pub axial_slips: usize,
    pub max_bha_axial_velocity_m_s: f64,
    pub max_bha_axial_acceleration_m_s2: f64,
    pub max_slip_energy_j: f64,
    pub bhp_range_pa: Option<f64>,
}

/// Harm in the time-domain check: the baseline's measures and each concept's against them.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Harm {
    pub baseline: Option<BaselineHarm>,
    pub concepts: Vec<ConceptHarm>,
}

fn harm(x: &Layers) -> Harm {
    let cases = &x.dynamic.cases;
    let of = |p: &RotationPattern| cases.iter().find(|c| &c.pattern == p);
    let bhp_of = |p: &RotationPattern| {
        x.hydraulics
            .patterns
            .iter()
            .find(|b| &b.pattern == p)
            .map(|b| b.margins.bhp_range_pa)
    };
    let none_case = of(&RotationPattern::NoRotation);
    let none_bhp = bhp_of(&RotationPattern::NoRotation);
    let concepts = x
        .concepts
        .concepts
        .iter()
        .map(|c| {
            let pattern = c.pattern.simulated();
            let case = of(&pattern);
            let bhp = x
                .hydraulics
                .patterns
                .iter()
                .find(|b| b.concepts.iter().any(|n| n == &c.name))
                .map(|b| b.margins.bhp_range_pa);
            match (case, none_case) {
                (Some(k), Some(n)) => {
                    let slips = change(k.axial_slips as f64, n.axial_slips as f64);
                    let peak_speed =
                        change(k.max_bha_axial_velocity_m_s, n.max_bha_axial_velocity_m_s);
                    let peak_acceleration = change(
                        k.max_bha_axial_acceleration_m_s2,
                        n.max_bha_axial_acceleration_m_s2,
                    );
                    let slip_energy = change(k.max_slip_energy_j, n.max_slip_energy_j);
                    let bhp_range = bhp.zip(none_bhp).map(|(b, n)| change(b, n));
                    let all = [slips, peak_speed, peak_acceleration, slip_energy];
                    let verdict = if slips == Change::Lower
                        && slip_energy == Change::Lower
                        && bhp_range != Some(Change::Higher)
                    {
                        HarmVerdict::Reduces
                    } else if all.contains(&Change::Lower) || bhp_range == Some(Change::Lower) {
                        HarmVerdict::Partly
                    } else {
                        HarmVerdict::DoesNotReduce
                    };
                    ConceptHarm {
                        name: c.name.clone(),
                        pattern: k.pattern,
                        measures: Some(BaselineHarm {
                            axial_slips: k.axial_slips,
                            max_bha_axial_velocity_m_s: k.max_bha_axial_velocity_m_s,
                            max_bha_axial_acceleration_m_s2: k.max_bha_axial_acceleration_m_s2,
                            max_slip_energy_j: k.max_slip_energy_j,
                            bhp_range_pa: bhp,
                        }),
                        slips,
                        peak_speed,
                        peak_acceleration,
                        slip_energy,
                        bhp_range,
                        verdict,
                    }
                }
                _ => ConceptHarm {
                    name: c.name.clone(),
                    pattern,
                    measures: None,
                    slips: Change::Same,
                    peak_speed: Change::Same,
                    peak_acceleration: Change::Same,
                    slip_energy: Change::Same,
                    bhp_range: None,
                    verdict: HarmVerdict::NotSimulated,
                },
            }
        })
        .collect();
    Harm {
        baseline: none_case.map(|n| BaselineHarm {
            axial_slips: n.axial_slips,
            max_bha_axial_velocity_m_s: n.max_bha_axial_velocity_m_s,
            max_bha_axial_acceleration_m_s2: n.max_bha_axial_acceleration_m_s2,
            max_slip_energy_j: n.max_slip_energy_j,
            bhp_range_pa: none_bhp,
        }),
        concepts,
    }
}

/// `StudyResult.assessment`.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Assessment {
    pub decision: Decision,
    pub baseline: Baseline,
    pub speed_band: SpeedBand,
    pub cost_benefit: Vec<CostBenefit>,
    /// every concept that gives a reliability per connection, over a trip
    pub reliability: Vec<ConceptReliability>,
    pub assumptions: Vec<Assumption>,
    pub review: Vec<ConceptReview>,
    /// slips, peak BHA speed and acceleration, energy per slip and BHP range per concept
    pub harm: Harm,
}

/// The layers' results an assessment reads.
pub struct Layers<'a> {
    pub study: &'a Study,
    /// the study file as written, to tell given values from defaults
    pub file: &'a crate::input::StudyFile,
    pub mechanics: &'a MechanicsResult,
    pub vibration: &'a VibrationResult,
    pub concepts: &'a ConceptResults,
    pub operability: &'a OperabilityResult,
    pub scoring_models: &'a ScoreResult,
    pub sensitivity: &'a SensitivityResult,
    pub dynamic: &'a DynamicChecks,
    pub hydraulics: &'a super::hydraulics::HydraulicsResult,
}

/// `[low, high]` without `bands`, in increasing order.
pub fn subtract_bands(low: f64, high: f64, bands: &[RpmRange]) -> Vec<RpmRange> {
    let mut sorted: Vec<RpmRange> = bands.to_vec();
    sorted.sort_by(|a, b| a.low_rpm.total_cmp(&b.low_rpm));
    let mut out = Vec::new();
    let mut from = low;
    for b in sorted {
        if b.high_rpm <= from || b.low_rpm >= high {
            continue;
        }
        if b.low_rpm > from {
            out.push(RpmRange {
                low_rpm: from,
                high_rpm: b.low_rpm,
            });
        }
        from = from.max(b.high_rpm);
    }
    if from < high {
        out.push(RpmRange {
            low_rpm: from,
            high_rpm: high,
        });
    }
    out
}

fn speed_band(x: &Layers) -> SpeedBand {
    let td = x.mechanics.windows.t1.min_rpm;
    let req = &x.concepts.requirements;
    let interval = req.interval_max_rpm;
    let required = interval.or(td);
    let simulated = x.dynamic.sweep.as_ref().and_then(|s| {
        s.patterns
            .iter()
            .find(|p| matches!(p.pattern, RotationPattern::Continuous))
            .and_then(|p| p.simulated_min_rpm)
    });
    let resonance_bands: Vec<RpmRange> = x
        .vibration
        .resonance_bands
        .iter()
        .map(|b| RpmRange {
            low_rpm: b.from_rpm,
            high_rpm: b.to_rpm,
        })
        .collect();
    let upper = x.study.concepts.irn.top_drive_max_speed / RPM;
    let clear = match required {
        Some(r) if r < upper => subtract_bands(r, upper, &resonance_bands),
        Some(_) => Vec::new(),
        None => Vec::new(),
    };
    let recommended = clear.first().copied();
    let concepts = x
        .operability
        .concepts
        .iter()
        .map(|c| ConceptSpeed {
            name: c.name.clone(),
            reference: x
                .concepts
                .concept(&c.name)
                .map_or(SpeedReference::TopDrive, |k| k.deliverable.reference),
            deliverable_rpm: c.rpm_capacity,
            reaches_band: recommended.is_some_and(|b| c.rpm_capacity >= b.low_rpm),
        })
        .collect();
    SpeedBand {
        td_required_rpm: td,
        interval_required_rpm: interval,
        interval_required_md_m: req.interval_max_rpm_md_m,
        required_rpm: required,
        simulated_slip_free_rpm: simulated,
        simulator_confirms: match (td, simulated) {
            (Some(t), Some(s)) => Some(s <= t),
            _ => None,
        },
        resonance_bands,
        upper_rpm: upper,
        clear,
        recommended,
        concepts,
    }
}

fn interval_connections(c: &ConceptResults) -> u32 {
    crate::concepts::connection::connections(c.interval.length_m, c.stand_length_m)
}

fn baseline(x: &Layers) -> Baseline {
    let n = interval_connections(x.concepts);
    let op = x.operability.no_rotation_operability;
    let events = n as f64 * (1.0 - op);
    let lost_h = events * x.study.concepts.connection.lost_time_per_event / 3600.0;
    Baseline {
        interval_connections: n,
        operability: op,
        events_per_trip: events,
        lost_hours_per_trip: lost_h,
        lost_usd_per_trip: lost_h * x.concepts.rig_rate_usd_per_day / 24.0,
        mean_wait_h: x.operability.no_rotation_mean_wait_h,
    }
}

fn cost_benefit(x: &Layers, base: &Baseline) -> Vec<CostBenefit> {
    let rate_h = x.concepts.rig_rate_usd_per_day / 24.0;
    let lost = x.study.concepts.connection.lost_time_per_event / 3600.0;
    let trips = x.operability.trips_per_well.max(1e-12);
    x.concepts
        .concepts
        .iter()
        .map(|c| {
            let site = x.operability.concepts.iter().find(|s| s.name == c.name);
            let op = site.map_or(base.operability, |s| s.operability.max(base.operability));
            let avoided = c.connections_with_tool as f64 * (op - base.operability);
            let saved_h = avoided * lost;
            let wait = site
                .and_then(|s| s.wait_saved_h_per_well)
                .map(|h| (h / trips).max(0.0));
            let (basis, hours) = match wait {
                Some(w) => (BenefitBasis::WaitingOnWeather, w),
                None => (BenefitBasis::StickSlipEvents, saved_h),
            };
            let benefit = hours * rate_h;
            CostBenefit {
                name: c.name.clone(),
                feasible: c.feasible,
                operability: op,
                connections_with_tool: c.connections_with_tool,
                events_avoided_per_trip: avoided,
                lost_time_saved_h_per_trip: saved_h,
                wait_saved_h_per_trip: wait,
                basis,
                benefit_per_trip_usd: benefit,
                added_cost_per_trip_usd: c.added_cost_per_trip_usd,
                installation_hours_per_trip: c.installation_hours_per_trip,
                net_per_trip_usd: benefit - c.added_cost_per_trip_usd,
                break_even_lost_time_h: (avoided > 0.0)
                    .then(|| c.added_cost_per_trip_usd / (rate_h * avoided)),
                capex_usd: c.capex_usd,
                payback_trips: c.capex_usd.and_then(|k| {
                    let net = benefit - c.added_cost_per_trip_usd;
                    (net > 0.0).then(|| k / net)
                }),
            }
        })
        .collect()
}

fn reliability(x: &Layers) -> Vec<ConceptReliability> {
    x.concepts
        .concepts
        .iter()
        .filter_map(|c| {
            let r = c.reliability_per_connection?;
            let n = c.connections_with_tool;
            Some(ConceptReliability {
                name: c.name.clone(),
                per_connection: r,
                connections: n,
                trip_reliability: series_reliability(n, 1.0 - r),
                expected_failures_per_trip: n as f64 * (1.0 - r),
            })
        })
        .collect()
}

/// Is the dotted `field` set in the study file as written?
fn given(file: &serde_json::Value, field: &str) -> bool {
    let mut v = file;
    for part in field.split('.') {
        match v.get(part) {
            Some(next) if !next.is_null() => v = next,
            _ => return false,
        }
    }
    true
}

fn assumptions(x: &Layers) -> Vec<Assumption> {
    let s = x.study;
    let c = &s.concepts;
    let sim = &s.simulation;
    let file = serde_json::to_value(x.file).unwrap_or(serde_json::Value::Null);
    let hole = s.hydraulics.hydraulics.hole.first().map(|h| h.diameter_m);
    let mut rows: Vec<(&str, f64, Option<Kind>, Option<AssumptionNote>)> = vec![
        ("friction", s.friction, None, None),
        ("restore_fraction", s.restore_fraction, None, None),
        ("buoyancy_factor", s.buoyancy_factor, None, None),
        (
            "mud_density",
            s.mud_density,
            Some(Kind::Density),
            (!given(&file, "mud_density")).then_some(AssumptionNote::ImpliedMudDensity),
        ),
        (
            "steel.shear_modulus",
            s.steel.shear_modulus,
            Some(Kind::Pressure),
            Some(AssumptionNote::Table9ShearModulus {
                thesis_pa: 11.2e6 * crate::units::PA_PER_PSI,
            }),
        ),
        ("heave.height", s.heave.height, Some(Kind::Length), None),
        ("heave.period", s.heave.period, Some(Kind::Time), None),
        (
            "concepts.pdm_tool.install_depth",
            c.pdm.install_depth,
            Some(Kind::Length),
            Some(AssumptionNote::InstalledInRiser),
        ),
        (
            "concepts.connection.stand_length",
            c.connection.stand_length,
            Some(Kind::Length),
            None,
        ),
        (
            "concepts.connection.rig_rate_usd_per_day",
            c.connection.rig_rate_usd_per_day,
            None,
            None,
        ),
        (
            "concepts.connection.lost_time_per_event",
            c.connection.lost_time_per_event,
            Some(Kind::Time),
            None,
        ),
        (
            "concepts.swivel_sub.failure_probability",
            c.swivel.failure_probability,
            None,
            None,
        ),
        (
            "concepts.rotating_irn.conventional_spin_speed",
            c.irn.conventional_spin_speed,
            Some(Kind::RotationalSpeed),
            None,
        ),
        (
            "simulation.static_friction",
            sim.static_friction,
            None,
            None,
        ),
        (
            "simulation.kinetic_friction",
            sim.kinetic_friction,
            None,
            None,
        ),
        (
            "simulation.axial_damping_ratio",
            sim.axial_damping_ratio,
            None,
            None,
        ),
        (
            "simulation.torsional_damping_ratio",
            sim.torsional_damping_ratio,
            None,
            None,
        ),
        (
            "vibration.excitations_per_rotation",
            s.vibration.excitations_per_rotation,
            None,
            None,
        ),
        (
            "operability.time_in_slips",
            s.operability.time_in_slips_s,
            Some(Kind::Time),
            None,
        ),
        (
            "operability.trips_per_well",
            s.operability.trips_per_well,
            None,
            None,
        ),
    ];
    if let Some(d) = hole {
        rows.push(("hydraulics.hole", d, Some(Kind::Length), None));
    }
    rows.into_iter()
        .map(|(field, value, kind, note)| Assumption {
            field: field.to_string(),
            value,
            kind,
            source: if given(&file, field) {
                AssumptionSource::Study
            } else {
                AssumptionSource::Default {
                    source: crate::input::envelope::lookup(field)
                        .map(|r| r.source.to_string())
                        .unwrap_or_default(),
                }
            },
            note,
        })
        .collect()
}

fn review(x: &Layers) -> Vec<ConceptReview> {
    x.concepts
        .concepts
        .iter()
        .map(|c| ConceptReview {
            name: c.name.clone(),
            questions: c.review.clone(),
        })
        .collect()
}

/// The first feasible concept of a model-based ranking.
fn first_feasible(ranking: &[String], feasible: &dyn Fn(&str) -> bool) -> Option<String> {
    ranking.iter().find(|n| feasible(n)).cloned()
}

fn decision(x: &Layers, band: &SpeedBand, costs: &[CostBenefit], base: &Baseline) -> Decision {
    let feasible = |n: &str| x.concepts.concept(n).is_some_and(|c| c.feasible);
    let first = first_feasible(&x.scoring_models.ranking, &feasible);
    let verdict =
        if x.mechanics.windows.t1.min_rpm.is_none() && band.interval_required_rpm.is_none() {
            Verdict::NotNeeded
        } else {
            match &first {
                None => Verdict::NoneFeasible,
                Some(n) => {
                    let net = costs
                        .iter()
                        .find(|c| &c.name == n)
                        .map(|c| c.net_per_trip_usd);
                    if net.is_some_and(|v| v > 0.0) {
                        Verdict::Pilot { concept: n.clone() }
                    } else {
                        Verdict::FeasibleButCostly { concept: n.clone() }
                    }
                }
            }
        };
    let chosen = costs.iter().find(|c| Some(&c.name) == first.as_ref());
    let fixes = x
        .concepts
        .concepts
        .iter()
        .filter(|c| !c.feasible)
        .flat_map(|c| {
            c.failed().map(|k| Fix {
                concept: c.name.clone(),
                check: k.kind,
                requirement: k.requirement,
                capacity: k.capacity,
                margin: k.margin,
            })
        })
        .collect();
    let ranges = &x.sensitivity.inputs;
    let mut changes = Vec::new();
    for o in &x.sensitivity.outputs {
        let range = ranges.iter().find(|r| r.name == o.input);
        for (high, end) in [(false, &o.low), (true, &o.high)] {
            let feasible_there = |n: &str| {
                end.concepts
                    .iter()
                    .any(|c| c.name.eq_ignore_ascii_case(n) && c.feasible)
            };
            let there = first_feasible(&end.ranking, &feasible_there);
            if there != first {
                changes.push(AnswerChange {
                    input: o.input,
                    high,
                    value: range.map(|r| if high { r.high } else { r.low }),
                    first_feasible: there,
                    required_rpm: end.required_rpm,
                });
            }
        }
    }
    let speed_shortfall = band.recommended.and_then(|b| {
        let n = first.as_ref()?;
        let c = band.concepts.iter().find(|c| &c.name == n)?;
        (!c.reaches_band).then(|| SpeedShortfall {
            concept: n.clone(),
            deliverable_rpm: c.deliverable_rpm,
            needed_rpm: b.low_rpm,
        })
    });
    Decision {
        speed_shortfall,
        verdict,
        band: band.recommended,
        net_per_trip_usd: chosen.map(|c| c.net_per_trip_usd),
        operability: chosen.map(|c| c.operability),
        reaches_band: band.recommended.and(first.as_ref()).and_then(|n| {
            band.concepts
                .iter()
                .find(|c| &c.name == n)
                .map(|c| c.reaches_band)
        }),
        baseline_operability: base.operability,
        fixes,
        changes,
    }
}

/// Assess a finished study.
pub fn assess(x: &Layers) -> Assessment {
    let speed_band = speed_band(x);
    let baseline = baseline(x);
    let cost_benefit = cost_benefit(x, &baseline);
    let reliability = reliability(x);
    let review = review(x);
    let decision = decision(x, &speed_band, &cost_benefit, &baseline);
    Assessment {
        decision,
        baseline,
        speed_band,
        cost_benefit,
        reliability,
        assumptions: assumptions(x),
        review,
        harm: harm(x),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bands_are_cut_out_of_the_range() {
        let b = |l, h| RpmRange {
            low_rpm: l,
            high_rpm: h,
        };
        // 141–250 rpm without 120–155 and 200–210: 155–200 and 210–250
        let clear = subtract_bands(141.0, 250.0, &[b(200.0, 210.0), b(120.0, 155.0)]);
        assert_eq!(clear, vec![b(155.0, 200.0), b(210.0, 250.0)]);
        assert!(subtract_bands(141.0, 250.0, &[b(100.0, 300.0)]).is_empty());
    }

    #[test]
    fn neighbours_touch_when_the_ring_is_crowded() {
        // 12 motors of 4.75 in: d / (2 sin 15°) = 9.18 in > (5.5 + 4.75)/2
        let od = ring_outer_diameter(12, 4.75, 5.5);
        let r = 4.75 / (2.0 * (std::f64::consts::PI / 12.0).sin());
        assert!((od - (2.0 * r + 4.75)).abs() < 1e-12);
    }
}
