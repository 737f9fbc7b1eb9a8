//! Money: each concept's cost against its benefit, per trip and per well, against today's
//! practice (no rotation in the slips).
//!
//! The cost is known: the time a concept adds to each connection and its installation, the
//! rig time its own failures cost (expected failures × time to recover), and its capital —
//! purchase and development — amortised over the wells it serves. The benefit is the
//! stick-slip events it avoids times the rig time one event costs, which only the user's
//! records know (`concepts.connection.lost_time_per_event`). Without it the answer is the
//! break-even: the lost time per event above which the concept pays for itself.

use serde::{Deserialize, Serialize};

use crate::concepts::{CapexLine, Concept};
use crate::results::operability::ConceptSite;

use super::basis::ConceptBasis;

/// What the benefit is counted from.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum BenefitBasis {
    /// the baseline makes its connections and loses time per stick-slip event
    StickSlipEvents,
    /// the baseline waits on weather for a window (a hindcast gives the waits)
    WaitingOnWeather,
}

/// The numbers the money of every concept shares.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Economics {
    /// [USD/day]
    pub rig_rate_usd_per_day: f64,
    /// the user's lost time per event [s]; `None`: not given
    pub lost_time_per_event_s: Option<f64>,
    /// wells the capital is amortised over
    pub wells: f64,
    pub trips_per_well: f64,
}

impl Economics {
    fn rate_per_h(&self) -> f64 {
        self.rig_rate_usd_per_day / 24.0
    }
}

/// One concept's cost against its benefit, against the baseline. Money in USD, time in
/// hours where the name says `_h`.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct CostBenefit {
    pub name: String,
    /// it passes every check at the speed it is recommended for
    pub feasible: bool,
    /// the share of the year it connects without stick-slip, never below the baseline's
    /// (a concept that cannot rotate the string leaves today's practice) [-]
    pub operability: f64,
    /// connections per trip it turns
    pub connections_with_tool: u32,
    /// stick-slip events it avoids per trip
    pub events_avoided_per_trip: f64,
    /// … per well
    pub events_avoided_per_well: f64,
    /// … × the user's lost time per event [h]; `None` without it
    pub lost_time_saved_h_per_trip: Option<f64>,
    /// waiting on weather saved per trip, with a hindcast [h]
    pub wait_saved_h_per_trip: Option<f64>,
    pub basis: BenefitBasis,
    /// the saved hours of `basis` at the rig rate [USD]; `None`: the events basis without a
    /// lost time per event
    pub benefit_per_trip_usd: Option<f64>,
    /// … per well [USD]
    pub benefit_per_well_usd: Option<f64>,
    /// its added connection time and installation at the rig rate [USD]
    pub added_cost_per_trip_usd: f64,
    /// of which installation [h]
    pub installation_hours_per_trip: f64,
    /// failures of the concept itself expected per trip: connections × (1 − reliability per
    /// connection); `None` where the concept gives no reliability
    pub expected_failures_per_trip: Option<f64>,
    /// rig time to recover from one failure [h]; `None` where the concept gives none
    pub failure_recovery_h: Option<f64>,
    /// expected failures × recovery at the rig rate [USD]
    pub failure_cost_usd_per_trip: f64,
    /// purchase: the sum of `capex` [USD]
    pub capex_usd: f64,
    /// what is bought, line by line (the swivel subs: unit cost × subs)
    pub capex: Vec<CapexLine>,
    /// development and certification before the first well [USD] (0 where not given)
    pub development_usd: f64,
    /// `false`: a concept defined from data without `development_usd`, costed as none
    pub development_given: bool,
    /// wells the capital is amortised over
    pub wells: f64,
    /// trips per well the operating cost is counted over
    pub trips_per_well: f64,
    /// (capex + development) / wells [USD]
    pub capital_usd_per_well: f64,
    /// (added + failure cost per trip) × trips per well [USD]
    pub operating_cost_usd_per_well: f64,
    /// operating cost and capital per well [USD]
    pub cost_usd_per_well: f64,
    /// benefit − cost per trip (capital per trip included) [USD]; `None` without a benefit
    pub net_per_trip_usd: Option<f64>,
    /// benefit − cost per well [USD]; `None` without a benefit (no lost time per event)
    pub net_usd_per_well: Option<f64>,
    /// the lost time per event at which benefit equals cost per well, capital included [h];
    /// `None`: it avoids no event
    pub break_even_lost_time_h: Option<f64>,
    /// … with the operating cost alone, as if the capital were spent [h]
    pub break_even_operating_lost_time_h: Option<f64>,
    /// wells until the net operating benefit pays the capital back; `None`: no benefit, or
    /// none left after the operating cost
    pub payback_wells: Option<f64>,
}

/// The money of concept `c` (its model's answer), on its decision basis `b`, at its site
/// `site`, with the shared numbers `e`.
///
/// # Examples
///
/// The break-even by hand: 1,000 USD/h of rig rate, 10 events avoided per well, and a
/// cost per well of 5,000 USD break even at 5,000 / (1,000 × 10) = 0.5 h per event.
///
/// ```
/// // the formula the function applies, written out
/// let (rate_h, events, cost) = (1_000.0, 10.0, 5_000.0);
/// assert_eq!(cost / (rate_h * events), 0.5);
/// ```
pub fn cost_benefit(
    c: &Concept,
    b: &ConceptBasis,
    site: Option<&ConceptSite>,
    e: &Economics,
) -> CostBenefit {
    let rate_h = e.rate_per_h();
    let trips = e.trips_per_well.max(0.0);
    let wells = e.wells.max(1e-12);
    let lost_h = e.lost_time_per_event_s.map(|s| s / 3600.0);
    let saved_h = lost_h.map(|l| b.events_avoided_per_trip * l);
    let wait = site
        .and_then(|s| s.wait_saved_h_per_well)
        .map(|h| (h / trips.max(1e-12)).max(0.0));
    let (basis, benefit_h_per_trip) = match wait {
        Some(w) => (BenefitBasis::WaitingOnWeather, Some(w)),
        None => (BenefitBasis::StickSlipEvents, saved_h),
    };
    let benefit_trip = benefit_h_per_trip.map(|h| h * rate_h);
    let expected_failures = c
        .reliability_per_connection
        .map(|r| c.connections_with_tool as f64 * (1.0 - r));
    let recovery_h = c.failure_recovery_s.map(|s| s / 3600.0);
    let failure_cost = match (expected_failures, recovery_h) {
        (Some(n), Some(h)) => n * h * rate_h,
        _ => 0.0,
    };
    let capex = c.capex_usd;
    let development = c.development_usd.unwrap_or(0.0);
    let capital_per_well = (capex + development) / wells;
    let operating_per_well = (c.added_cost_per_trip_usd + failure_cost) * trips;
    let cost_per_well = operating_per_well + capital_per_well;
    let benefit_well = benefit_trip.map(|v| v * trips);
    let net_well = benefit_well.map(|v| v - cost_per_well);
    let per_event_well = rate_h * b.events_avoided_per_well;
    let break_even = |cost: f64| (per_event_well > 0.0).then(|| cost / per_event_well);
    CostBenefit {
        name: c.name.clone(),
        feasible: b.feasible,
        operability: b.operability,
        connections_with_tool: b.connections_per_trip,
        events_avoided_per_trip: b.events_avoided_per_trip,
        events_avoided_per_well: b.events_avoided_per_well,
        lost_time_saved_h_per_trip: saved_h,
        wait_saved_h_per_trip: wait,
        basis,
        benefit_per_trip_usd: benefit_trip,
        benefit_per_well_usd: benefit_well,
        added_cost_per_trip_usd: c.added_cost_per_trip_usd,
        installation_hours_per_trip: c.installation_hours_per_trip,
        expected_failures_per_trip: expected_failures,
        failure_recovery_h: recovery_h,
        failure_cost_usd_per_trip: failure_cost,
        capex_usd: capex,
        capex: c.capex.clone(),
        development_usd: development,
        development_given: c.development_usd.is_some(),
        wells: e.wells,
        trips_per_well: trips,
        capital_usd_per_well: capital_per_well,
        operating_cost_usd_per_well: operating_per_well,
        cost_usd_per_well: cost_per_well,
        net_per_trip_usd: net_well.map(|v| v / trips.max(1e-12)),
        net_usd_per_well: net_well,
        break_even_lost_time_h: break_even(cost_per_well),
        break_even_operating_lost_time_h: break_even(operating_per_well),
        payback_wells: benefit_well.and_then(|v| {
            let left = v - operating_per_well;
            (left > 0.0).then(|| (capex + development) / left)
        }),
    }
}
