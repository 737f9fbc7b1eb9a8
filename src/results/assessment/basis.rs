//! What the decision rests on: for each concept the speed it is recommended for, its checks
//! at that speed, and the stick-slip events it avoids against today's practice — from the
//! best physics the study has run. [`basis`] is the one place that chooses that physics;
//! everything the decision, the money and the harm say is read from its answer.

use serde::{Deserialize, Serialize};

use crate::concepts::{Check, ConceptResults};
use crate::mechanics::MechanicsResult;
use crate::results::operability::OperabilityResult;

use super::Layers;

/// Which model gives the speeds and the events.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum BasisSource {
    /// the quasi-static criterion (eq. 5.30) over the slip interval, the concepts' checks at
    /// that speed, and the events from operability at the site (x_crit against each sea
    /// state's design heave)
    QuasiStatic,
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

/// The decision's basis for a finished study.
pub fn basis(x: &Layers) -> Basis {
    quasi_static(x.mechanics, x.concepts, x.operability)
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
