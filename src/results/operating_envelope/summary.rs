//! The envelope's answer in numbers (`envelope.summary` in `study.json` and
//! `stickslip envelope --json`): what the executive summary's speed and decision are read
//! from. Per rotation pattern the highest simulated requirement over the trip's bit depths,
//! eq. 5.30 beside it as the thesis's criterion, per concept whether it serves every depth,
//! and the concept that leaves the fewest connections per well to axial stick-slip.

use serde::{Deserialize, Serialize};

use super::{OperatingEnvelope, Status};

/// The envelope's answer over all its bit depths.
#[derive(Clone, Debug, Default, Serialize, Deserialize, PartialEq)]
pub struct EnvelopeSummary {
    /// each rotating pattern's requirement over the depths
    pub patterns: Vec<PatternSummary>,
    /// eq. 5.30 at TD [rpm], the thesis's criterion (`null` where it needs no rotation)
    pub quasi_static_rpm_at_td: Option<f64>,
    /// eq. 5.30's lowest and highest over the depths [rpm] (`null` where no depth needs one)
    pub quasi_static_rpm_range: Option<[f64; 2]>,
    /// each concept over the depths
    pub concepts: Vec<ConceptSummary>,
    /// the concept that avoids the most stick-slip events per well (drilling and trip
    /// connections, each where it applies); `null` where none avoids any
    pub best_concept: Option<String>,
    /// that concept's pattern's highest simulated requirement [rpm]: the speed the decision
    /// quotes (`null` where it is not reached or not needed)
    pub best_concept_required_rpm: Option<f64>,
    /// the smallest heave at the study's period at which the BHP leaves the window, over
    /// the depths and patterns [m] (`null` without a window or inside it at every depth)
    pub bhp_limit_heave_m: Option<f64>,
    /// the bit depth of that heave [m]
    pub bhp_limit_at_md_m: Option<f64>,
}

/// One rotating pattern over the depths.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct PatternSummary {
    pub name: String,
    /// `not_reached` where any depth is not reached, `found` where any depth needs a speed,
    /// `none_needed` where no depth does
    pub status: Status,
    /// the highest `min_rpm` over the depths where it is found [rpm]
    pub required_rpm: Option<f64>,
    /// the bit depth of that requirement [m]
    pub required_at_md_m: Option<f64>,
    /// the shallowest depth whose requirement is not reached [m]
    pub not_reached_from_md_m: Option<f64>,
}

/// One concept over the depths.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct ConceptSummary {
    pub name: String,
    pub pattern: String,
    /// it meets the simulated requirement and passes the torsional check at every depth
    pub serves_every_depth: bool,
    /// the bit depths where it does not [m]
    pub short_at_md_m: Vec<f64>,
    /// its lowest deliverable speed over the depths [rpm]
    pub min_deliverable_rpm: Option<f64>,
    /// operable share of a trip's and of the well's connections [-] (eq. 5.30's beside)
    pub trip_share: f64,
    pub well_share: f64,
    pub trip_share_eq530: f64,
    pub well_share_eq530: f64,
    /// whether it applies on trips and on drilling connections
    pub on_trips: bool,
    pub on_drilling: bool,
    /// stick-slip events per well it avoids against no rotation
    pub events_avoided_per_well: f64,
}

/// The summary of an envelope whose depths and operability are computed.
pub fn summarise(env: &OperatingEnvelope) -> EnvelopeSummary {
    let mut patterns: Vec<PatternSummary> = Vec::new();
    for d in &env.depths {
        for p in d.patterns.iter().filter(|p| p.pattern.rotates()) {
            let s = match patterns.iter_mut().position(|s| s.name == p.name) {
                Some(k) => &mut patterns[k],
                None => {
                    patterns.push(PatternSummary {
                        name: p.name.clone(),
                        status: Status::NoneNeeded,
                        required_rpm: None,
                        required_at_md_m: None,
                        not_reached_from_md_m: None,
                    });
                    patterns.last_mut().expect("just pushed")
                }
            };
            match (p.status, p.min_rpm) {
                (Status::NotReached, _) => {
                    s.status = Status::NotReached;
                    if s.not_reached_from_md_m.is_none() {
                        s.not_reached_from_md_m = Some(d.bit_md_m);
                    }
                }
                (Status::Found, Some(r)) => {
                    if s.status == Status::NoneNeeded {
                        s.status = Status::Found;
                    }
                    if s.required_rpm.is_none_or(|b| r > b) {
                        s.required_rpm = Some(r);
                        s.required_at_md_m = Some(d.bit_md_m);
                    }
                }
                _ => {}
            }
        }
    }
    let qs: Vec<f64> = env
        .depths
        .iter()
        .filter_map(|d| d.quasi_static_rpm)
        .collect();
    let quasi_static_rpm_range = (!qs.is_empty()).then(|| {
        [
            qs.iter().copied().fold(f64::INFINITY, f64::min),
            qs.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        ]
    });
    let quasi_static_rpm_at_td = env.depths.last().and_then(|d| d.quasi_static_rpm);

    let mut concepts: Vec<ConceptSummary> = Vec::new();
    for shares in &env.operability.concepts {
        let rows: Vec<_> = env
            .depths
            .iter()
            .filter_map(|d| {
                d.concepts
                    .iter()
                    .find(|c| c.name == shares.name)
                    .map(|c| (d.bit_md_m, c))
            })
            .collect();
        let short_at_md_m: Vec<f64> = rows
            .iter()
            .filter(|(_, c)| !c.meets_requirement || !c.torsion_pass)
            .map(|(md, _)| *md)
            .collect();
        concepts.push(ConceptSummary {
            name: shares.name.clone(),
            pattern: rows
                .first()
                .map_or_else(String::new, |(_, c)| c.pattern.clone()),
            serves_every_depth: !rows.is_empty() && short_at_md_m.is_empty(),
            short_at_md_m,
            min_deliverable_rpm: rows.iter().map(|(_, c)| c.deliverable_rpm).reduce(f64::min),
            trip_share: shares.shares.trip,
            well_share: shares.shares.well,
            trip_share_eq530: shares.shares.trip_eq530,
            well_share_eq530: shares.shares.well_eq530,
            on_trips: shares.on_trips,
            on_drilling: shares.on_drilling,
            events_avoided_per_well: shares.events_avoided_per_well,
        });
    }
    // the decision: the most events avoided per well; a tie goes to the concept that serves
    // every depth, then to the study's order
    let best = concepts
        .iter()
        .filter(|c| c.events_avoided_per_well > 1e-9)
        .fold(None::<&ConceptSummary>, |best, c| match best {
            None => Some(c),
            Some(b) => {
                let better = c.events_avoided_per_well > b.events_avoided_per_well + 1e-9
                    || ((c.events_avoided_per_well - b.events_avoided_per_well).abs() <= 1e-9
                        && c.serves_every_depth
                        && !b.serves_every_depth);
                Some(if better { c } else { b })
            }
        });
    let best_concept = best.map(|b| b.name.clone());
    let best_concept_required_rpm = best.and_then(|b| {
        patterns
            .iter()
            .find(|p| p.name == b.pattern)
            .and_then(|p| p.required_rpm)
    });
    let bhp = env
        .depths
        .iter()
        .filter_map(|d| d.bhp_limit_heave_m.map(|h| (h, d.bit_md_m)))
        .fold(None::<(f64, f64)>, |m, x| match m {
            Some(m) if m.0 <= x.0 => Some(m),
            _ => Some(x),
        });
    EnvelopeSummary {
        patterns,
        quasi_static_rpm_at_td,
        quasi_static_rpm_range,
        concepts,
        best_concept,
        best_concept_required_rpm,
        bhp_limit_heave_m: bhp.map(|b| b.0),
        bhp_limit_at_md_m: bhp.map(|b| b.1),
    }
}
