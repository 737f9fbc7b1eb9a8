//! What the decision rests on: for each concept the speed it is recommended for, its checks
//! at that speed, and the stick-slip events it avoids against today's practice — from the
//! best physics the study has run. [`basis`] is the one place that chooses that physics;
//! everything the decision, the money and the harm say is read from its answer.
//!
//! The best physics is the operating envelope ([`from_envelope`]): the connection simulator
//! at every bit depth of the trip, each concept turning the string its own way, and the
//! site's sea states weighted by the connections each depth stands for. Only where there is
//! no envelope (the simulator failed, or a study that runs without it, as the sensitivity
//! study's many re-runs do) the decision falls back to the thesis's quasi-static criterion
//! ([`quasi_static`]), and says so (`basis.source`).

use serde::{Deserialize, Serialize};

use crate::concepts::{Check, ConceptResults};
use crate::domain::Study;
use crate::mechanics::MechanicsResult;
use crate::results::operability::OperabilityResult;
use crate::results::operating_envelope::{OperatingEnvelope, Status};
use crate::units::RAD_PER_S_PER_RPM as RPM;

use super::Layers;

/// Which model gives the speeds and the events.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum BasisSource {
    /// the quasi-static criterion (eq. 5.30) over the slip interval, the concepts' checks at
    /// that speed, and the events from operability at the site (x_crit against each sea
    /// state's design heave)
    QuasiStatic,
    /// the operating envelope: the simulated requirement of each concept's rotation pattern
    /// over the trip's bit depths, the concepts' checks at the highest of it (the simulator
    /// ran the swivel sub's stop and restore itself, so the thesis's time budget for it is
    /// not one of them), and the events over the well's connections at the site
    Envelope,
}

/// One concept on the decision's basis.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct ConceptBasis {
    pub name: String,
    /// the speed it is recommended for: the highest its requirement reaches over the bit
    /// depths where it is used [rpm]; `None`: no rotation is needed
    pub recommended_rpm: Option<f64>,
    /// the fastest it turns the string as sized [rpm]
    pub deliverable_rpm: f64,
    /// every check at the recommended speed
    pub checks: Vec<Check>,
    /// every check passes at the recommended speed
    pub feasible: bool,
    /// the share of the year it connects without stick-slip, never below today's [-]
    pub operability: f64,
    /// connections per trip it turns
    pub connections_per_trip: u32,
    /// stick-slip events it avoids per trip against today's practice
    pub events_avoided_per_trip: f64,
    /// … per well
    pub events_avoided_per_well: f64,
    /// the bit depths where its rotation does not keep the string free of axial stick-slip
    /// at the study's heave, or fails the simulator's torsional check [m] (the envelope's
    /// basis only)
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub short_at_md_m: Vec<f64>,
}

/// The decision's basis: today's practice and every concept against it.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Basis {
    pub source: BasisSource,
    /// some bit depth of the trip needs rotation at the study's heave
    pub rotation_needed: bool,
    /// the share of the year a connection without rotation is free of stick-slip [-]
    pub baseline_operability: f64,
    /// connections per trip in the slip interval
    pub baseline_connections_per_trip: u32,
    /// stick-slip events per trip with today's practice
    pub baseline_events_per_trip: f64,
    /// … per well
    pub baseline_events_per_well: f64,
    pub trips_per_well: f64,
    pub concepts: Vec<ConceptBasis>,
}

impl Basis {
    /// A concept by name.
    pub fn concept(&self, name: &str) -> Option<&ConceptBasis> {
        self.concepts.iter().find(|c| c.name == name)
    }
}

/// The decision's basis for a finished study: the operating envelope where it ran, else the
/// quasi-static criterion.
pub fn basis(x: &Layers) -> Basis {
    match x.envelope {
        Some(env) => from_envelope(x.study, x.mechanics, x.concepts, x.operability, env),
        None => quasi_static(x.mechanics, x.concepts, x.operability),
    }
}

/// The operating envelope's basis. For each concept: the speed its rotation pattern needs at
/// the bit depth that needs the most (where the simulator finds no axial slip above it), its
/// model's checks at that speed with the study's torque (each concept evaluated again with
/// that speed as the requirement; the sea-dependent time budget is left out, because the
/// simulator ran the very stop and restore it approximates), the bit depths where it falls
/// short (not slip-free at its speed, or failing the torsional check), and the events it
/// avoids over the well's drilling and trip connections where it is used (the envelope's
/// operability at the site). Events per trip are the well's over its trips.
pub fn from_envelope(
    study: &Study,
    mechanics: &MechanicsResult,
    concepts: &ConceptResults,
    operability: &OperabilityResult,
    env: &OperatingEnvelope,
) -> Basis {
    let trips = operability.trips_per_well.max(f64::MIN_POSITIVE);
    let n = crate::concepts::connection::connections(
        concepts.interval.length_m,
        concepts.stand_length_m,
    );
    let none = &env.operability.no_rotation;
    let rotation_needed = env.depths.iter().any(|d| {
        d.patterns
            .iter()
            .any(|p| !p.pattern.rotates() && p.status != Status::NoneNeeded)
    });
    // each concept's model at a speed, once per speed
    let mut at_speed: Vec<(u64, Option<ConceptResults>)> = Vec::new();
    let mut evaluate = |rpm: f64| -> Option<ConceptResults> {
        let key = rpm.to_bits();
        if let Some((_, r)) = at_speed.iter().find(|(k, _)| *k == key) {
            return r.clone();
        }
        let mut settings = study.concepts.clone();
        settings.required_speed = Some(rpm * RPM);
        let r = crate::concepts::evaluate_with(study, mechanics, &study.catalogs, &settings).ok();
        at_speed.push((key, r.clone()));
        r
    };
    let concepts_out = concepts
        .concepts
        .iter()
        .map(|c| {
            let mut required: Option<f64> = None;
            for d in &env.depths {
                let pattern = d
                    .patterns
                    .iter()
                    .find(|p| p.concepts.iter().any(|n| n == &c.name));
                match pattern.map(|p| (p.status, p.min_rpm)) {
                    Some((Status::Found, Some(r))) => {
                        required = Some(required.map_or(r, |q: f64| q.max(r)));
                    }
                    Some((Status::NotReached, _)) => {
                        required = Some(required.map_or(env.rpm_max, |q: f64| q.max(env.rpm_max)));
                    }
                    _ => {}
                }
            }
            // the depths where it falls short: the envelope's own summary of them
            let short: Vec<f64> = env
                .summary
                .concepts
                .iter()
                .find(|s| s.name == c.name)
                .map(|s| s.short_at_md_m.clone())
                .unwrap_or_default();
            let evaluated = required.filter(|r| *r > 0.0).and_then(&mut evaluate);
            let model = evaluated
                .as_ref()
                .and_then(|r| r.concept(&c.name))
                .unwrap_or(c);
            let checks: Vec<Check> = model
                .checks
                .iter()
                .filter(|k| !k.kind.depends_on_sea())
                .cloned()
                .collect();
            let shares = env.operability.concepts.iter().find(|s| s.name == c.name);
            let avoided = shares.map_or(0.0, |s| s.events_avoided_per_well.max(0.0));
            ConceptBasis {
                name: c.name.clone(),
                recommended_rpm: required.filter(|_| rotation_needed),
                deliverable_rpm: model.deliverable.rpm,
                feasible: checks.iter().all(|k| k.pass) && short.is_empty(),
                checks,
                operability: shares.map_or(none.well, |s| s.shares.well.max(none.well)),
                connections_per_trip: c.connections_with_tool,
                events_avoided_per_trip: avoided / trips,
                events_avoided_per_well: avoided,
                short_at_md_m: short,
            }
        })
        .collect();
    Basis {
        source: BasisSource::Envelope,
        rotation_needed,
        baseline_operability: none.well,
        baseline_connections_per_trip: n,
        baseline_events_per_trip: none.events_per_well / trips,
        baseline_events_per_well: none.events_per_well,
        trips_per_well: operability.trips_per_well,
        concepts: concepts_out,
    }
}

/// eq. 5.30 over the slip interval: each concept's checks as its model evaluated them at the
/// study's requirement, and the events from operability at the site (the sensitivity study
/// decides on this basis at the ends of its ranges).
pub fn quasi_static(
    mechanics: &MechanicsResult,
    concepts: &ConceptResults,
    operability: &OperabilityResult,
) -> Basis {
    let trips = operability.trips_per_well;
    let n = crate::concepts::connection::connections(
        concepts.interval.length_m,
        concepts.stand_length_m,
    );
    let base_op = operability.no_rotation_operability;
    let events = n as f64 * (1.0 - base_op);
    let required = concepts.requirements.required_rpm;
    let rotation_needed =
        mechanics.windows.t1.min_rpm.is_some() || concepts.requirements.interval_max_rpm.is_some();
    let concepts = concepts
        .concepts
        .iter()
        .map(|c| {
            let site = operability.concepts.iter().find(|s| s.name == c.name);
            let op = site.map_or(base_op, |s| s.operability.max(base_op));
            let avoided = c.connections_with_tool as f64 * (op - base_op);
            ConceptBasis {
                name: c.name.clone(),
                recommended_rpm: (rotation_needed && required > 0.0).then_some(required),
                deliverable_rpm: c.deliverable.rpm,
                checks: c.checks.clone(),
                feasible: c.feasible,
                operability: op,
                connections_per_trip: c.connections_with_tool,
                events_avoided_per_trip: avoided,
                events_avoided_per_well: avoided * trips,
                short_at_md_m: Vec::new(),
            }
        })
        .collect();
    Basis {
        source: BasisSource::QuasiStatic,
        rotation_needed,
        baseline_operability: base_op,
        baseline_connections_per_trip: n,
        baseline_events_per_trip: events,
        baseline_events_per_well: events * trips,
        trips_per_well: trips,
        concepts,
    }
}
