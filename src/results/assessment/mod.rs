//! The decision a reader takes from the study: the verdict and everything it rests on (one
//! typed [`Decision`], [`decision`]), on the basis of the best physics the study ran
//! ([`basis`]); cost against benefit per concept, per trip and per well, with the
//! break-even lost time per event ([`money`]); the thesis's speed band (eq. 5.30) beside
//! it; each concept's reliability over a trip; the trade study beside the model-based
//! ranking ([`ranking`]); harm as numbers ([`harm`]); the assumptions that shape the answer
//! with their sources; the questions a pilot review asks of each concept.
//!
//! Everything here is numbers and typed facts read from the finished layers (mechanics,
//! vibration, concepts, operability, sensitivity, the simulator's sweep); the words are the
//! presentation layer's.

pub mod basis;
pub mod decision;
pub mod harm;
pub mod money;
pub mod ranking;

use serde::{Deserialize, Serialize};

pub use basis::{Basis, BasisSource, ConceptBasis};
pub use decision::{
    Decision, Fix, LostTimeScale, Measurement, MeasurementMethod, NotWorthReason, Remedy, Verdict,
    LOST_TIME_SCALE,
};
pub use harm::{
    BaselineHarm, Change, ConceptHarm, ConceptHarmNumbers, Harm, HarmAtDepth, HarmNumbers,
    HarmVerdict, HARM_TOLERANCE,
};
pub use money::{BenefitBasis, CostBenefit, Economics};
pub use ranking::RankingComparison;

pub use crate::concepts::pdm_tool::ring_outer_diameter;
pub use crate::concepts::swivel_sub::StringReliability;
use crate::concepts::ConceptResults;
pub use crate::concepts::{series_reliability, Answer, ReviewQuestion, SpeedReference, BOP_BORE_M};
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

/// An end of a sensitivity range that changes the decision.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct AnswerChange {
    pub input: Input,
    /// `true`: the high end of the range
    pub high: bool,
    /// the input's value there (SI)
    pub value: Option<f64>,
    /// the verdict there (on the quasi-static basis the sensitivity study runs)
    pub verdict: Verdict,
    /// the required speed there [rpm]
    pub required_rpm: Option<f64>,
}

/// Today's practice: no rotation in the slips.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Baseline {
    /// connections over the slip interval per trip
    pub interval_connections: u32,
    /// share of the year a connection without rotation is free of axial stick-slip, at the
    /// site [-]
    pub operability: f64,
    /// connections per trip expected to stick-slip
    pub events_per_trip: f64,
    /// … per well
    pub events_per_well: f64,
    /// … × the user's lost time per event [h]; `None` without it
    pub lost_hours_per_trip: Option<f64>,
    /// … at the rig rate [USD]
    pub lost_usd_per_trip: Option<f64>,
    /// mean wait for a window, with a hindcast [h]
    pub mean_wait_h: Option<f64>,
}

/// `StudyResult.assessment`.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Assessment {
    pub decision: Decision,
    /// what the decision rests on: each concept's recommended speed, its checks there and
    /// the events it avoids
    pub basis: Basis,
    pub baseline: Baseline,
    /// the thesis's criterion (eq. 5.30) as a band over the slip interval
    pub speed_band: SpeedBand,
    pub cost_benefit: Vec<CostBenefit>,
    /// the trade study beside the model-based ranking
    pub ranking: RankingComparison,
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
    /// the trade study: the user's scores
    pub scoring: &'a ScoreResult,
    pub scoring_models: &'a ScoreResult,
    pub sensitivity: &'a SensitivityResult,
    pub dynamic: &'a DynamicChecks,
    pub hydraulics: &'a super::hydraulics::HydraulicsResult,
    /// the operating envelope, the decision's basis where it ran
    pub envelope: Option<&'a super::operating_envelope::OperatingEnvelope>,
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

fn baseline(x: &Layers, b: &Basis) -> Baseline {
    let lost_h = x
        .study
        .concepts
        .connection
        .lost_time_per_event
        .map(|s| b.baseline_events_per_trip * s / 3600.0);
    Baseline {
        interval_connections: b.baseline_connections_per_trip,
        operability: b.baseline_operability,
        events_per_trip: b.baseline_events_per_trip,
        events_per_well: b.baseline_events_per_well,
        lost_hours_per_trip: lost_h,
        lost_usd_per_trip: lost_h.map(|h| h * x.concepts.rig_rate_usd_per_day / 24.0),
        mean_wait_h: x.operability.no_rotation_mean_wait_h,
    }
}

/// The numbers every concept's money shares, from the study.
pub fn economics(study: &Study, trips_per_well: f64) -> Economics {
    let c = &study.concepts;
    Economics {
        rig_rate_usd_per_day: c.connection.rig_rate_usd_per_day,
        lost_time_per_event_s: c.connection.lost_time_per_event,
        wells: c.economics.wells,
        trips_per_well,
    }
}

/// Every concept's money on the decision's basis.
pub fn costs(
    concepts: &ConceptResults,
    operability: &OperabilityResult,
    b: &Basis,
    e: &Economics,
) -> Vec<CostBenefit> {
    concepts
        .concepts
        .iter()
        .filter_map(|c| {
            let cb = b.concept(&c.name)?;
            let site = operability.concepts.iter().find(|s| s.name == c.name);
            Some(money::cost_benefit(c, cb, site, e))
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
    // the user's own lost time per event: without it the answer is the break-even
    if let Some(l) = c.connection.lost_time_per_event {
        rows.push((
            "concepts.connection.lost_time_per_event",
            l,
            Some(Kind::Time),
            None,
        ));
    }
    let money: [(&str, f64, Option<Kind>); 13] = [
        ("concepts.economics.wells", c.economics.wells, None),
        ("concepts.pdm_tool.capex_usd", c.pdm.capex_usd, None),
        (
            "concepts.pdm_tool.development_usd",
            c.pdm.development_usd,
            None,
        ),
        (
            "concepts.pdm_tool.failure_probability",
            c.pdm.failure_probability,
            None,
        ),
        (
            "concepts.pdm_tool.failure_recovery",
            c.pdm.failure_recovery,
            Some(Kind::Time),
        ),
        (
            "concepts.swivel_sub.unit_cost_usd",
            c.swivel.unit_cost_usd,
            None,
        ),
        (
            "concepts.swivel_sub.development_usd",
            c.swivel.development_usd,
            None,
        ),
        (
            "concepts.swivel_sub.failure_recovery",
            c.swivel.failure_recovery,
            Some(Kind::Time),
        ),
        ("concepts.rotating_irn.capex_usd", c.irn.capex_usd, None),
        (
            "concepts.rotating_irn.development_usd",
            c.irn.development_usd,
            None,
        ),
        (
            "concepts.rotating_irn.failure_probability",
            c.irn.failure_probability,
            None,
        ),
        (
            "concepts.rotating_irn.failure_recovery",
            c.irn.failure_recovery,
            Some(Kind::Time),
        ),
        (
            "concepts.rotating_irn.rkb_max_torque",
            c.irn.rkb_max_torque,
            Some(Kind::Torque),
        ),
    ];
    rows.extend(money.into_iter().map(|(f, v, k)| (f, v, k, None)));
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

fn decision(x: &Layers, b: &Basis, costs: &[CostBenefit]) -> Decision {
    let verdict = decision::verdict(b, costs);
    let named = verdict.concept().and_then(|n| b.concept(n));
    let cost = verdict
        .concept()
        .and_then(|n| costs.iter().find(|c| c.name == n));
    let feasible: Vec<String> = b
        .concepts
        .iter()
        .filter(|c| c.feasible)
        .map(|c| c.name.clone())
        .collect();
    let top_rpm = x.study.concepts.irn.top_drive_max_speed / RPM;
    let fixes = x
        .concepts
        .concepts
        .iter()
        .filter_map(|c| Some((c, b.concept(&c.name)?)))
        .filter(|(_, k)| !k.feasible)
        .flat_map(|(c, k)| {
            k.checks.iter().filter(|k| !k.pass).map(move |k| Fix {
                concept: c.name.clone(),
                check: k.kind,
                requirement: k.requirement,
                capacity: k.capacity,
                margin: k.margin,
                remedies: decision::remedies(c, k, top_rpm),
            })
        })
        .collect();
    let conditional = matches!(
        verdict,
        Verdict::MeasureFirst { .. } | Verdict::PilotIfLostTimeExceeds { .. }
    );
    let base = &x.sensitivity.base.verdict;
    let ranges = &x.sensitivity.inputs;
    let mut changes = Vec::new();
    for o in &x.sensitivity.outputs {
        let range = ranges.iter().find(|r| r.name == o.input);
        for (high, end) in [(false, &o.low), (true, &o.high)] {
            let same = std::mem::discriminant(&end.verdict) == std::mem::discriminant(base)
                && end.verdict.concept() == base.concept();
            if !same {
                changes.push(AnswerChange {
                    input: o.input,
                    high,
                    value: range.map(|r| if high { r.high } else { r.low }),
                    verdict: end.verdict.clone(),
                    required_rpm: end.required_rpm,
                });
            }
        }
    }
    Decision {
        basis: b.source,
        recommended_rpm: named.and_then(|n| n.recommended_rpm),
        deliverable_rpm: named.map(|n| n.deliverable_rpm),
        checks_at_recommended_speed: named.map(|n| n.checks.clone()).unwrap_or_default(),
        only_feasible: named.is_some_and(|n| n.feasible && feasible.len() == 1),
        feasible,
        lost_time_per_event_h: x
            .study
            .concepts
            .connection
            .lost_time_per_event
            .map(|s| s / 3600.0),
        lost_time_scale: LOST_TIME_SCALE,
        break_even_lost_time_h: cost.and_then(|c| c.break_even_lost_time_h),
        net_usd_per_well: cost.and_then(|c| c.net_usd_per_well),
        net_per_trip_usd: cost.and_then(|c| c.net_per_trip_usd),
        cost_usd_per_well: cost.map(|c| c.cost_usd_per_well),
        operability: named.map(|n| n.operability),
        baseline_operability: b.baseline_operability,
        baseline_events_per_well: b.baseline_events_per_well,
        measurement: cost
            .filter(|_| conditional)
            .and_then(|c| decision::measurement(c, x.concepts.rig_rate_usd_per_day)),
        fixes,
        changes,
        verdict,
    }
}

/// Assess a finished study.
pub fn assess(x: &Layers) -> Assessment {
    let speed_band = speed_band(x);
    let basis = basis::basis(x);
    let baseline = baseline(x, &basis);
    let e = economics(x.study, basis.trips_per_well);
    let cost_benefit = costs(x.concepts, x.operability, &basis, &e);
    let decision = decision(x, &basis, &cost_benefit);
    Assessment {
        decision,
        basis,
        baseline,
        speed_band,
        cost_benefit,
        ranking: ranking::compare(x.scoring, x.scoring_models, &x.study.scoring),
        reliability: reliability(x),
        assumptions: assumptions(x),
        review: review(x),
        harm: harm::harm(x),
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
