//! The verdict: one typed [`Decision`] per study, from which every sentence of the summary
//! is written, so that no two of them can disagree.
//!
//! A concept is a candidate when it passes every check at the speed it is recommended for
//! (the decision's [`super::basis`]). The break-even lost time per event is the headline:
//! without the user's own lost time the verdict is conditional on it; with it, the net
//! benefit per well decides.

use serde::{Deserialize, Serialize};

use crate::concepts::{Check, CheckKind, Concept, RotationPattern};

use super::basis::{Basis, BasisSource};
use super::money::{BenefitBasis, CostBenefit};

/// Where a break-even lost time per event falls: the least an event in the slips plausibly
/// costs, and the most.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct LostTimeScale {
    /// below this any event that is noticed costs more [h]: 15 min, the driller stops the
    /// connection to check the slips, the dies and the string after a jolt (an assumption of
    /// this program)
    pub noticed_h: f64,
    /// above this no event plausibly costs as much [h]: 12 h, about a trip to change a BHA
    /// tool a jolt damaged (the plausible top of `concepts.connection.lost_time_per_event`)
    pub plausible_max_h: f64,
}

/// The scale a break-even is read against.
pub const LOST_TIME_SCALE: LostTimeScale = LostTimeScale {
    noticed_h: 0.25,
    plausible_max_h: 12.0,
};

/// Why a feasible concept, or none, is not worth a pilot.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum NotWorthReason {
    /// no bit depth of the trip needs rotation at the study's heave
    NoRotationNeeded,
    /// it passes its checks but avoids no stick-slip event (today's practice already
    /// connects in every sea state it can help in)
    AvoidsNoEvents,
    /// it pays only if an event costs more than any event plausibly costs
    BreakEvenAbovePlausible {
        break_even_h: f64,
        plausible_max_h: f64,
    },
    /// with the user's lost time per event it costs more per well than it saves
    CostsMoreThanItSaves { net_usd_per_well: f64 },
}

/// The verdict (`assessment.decision.verdict`, `kind` and `concept` are the contract).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Verdict {
    /// with the user's lost time per event it pays for itself per well
    Pilot {
        concept: String,
        net_usd_per_well: f64,
    },
    /// without the user's lost time: it pays if an event costs more than `lost_time_h`,
    /// which is less than any noticed event costs
    PilotIfLostTimeExceeds { concept: String, lost_time_h: f64 },
    /// without the user's lost time: it pays if an event costs more than `lost_time_h`,
    /// inside the range events plausibly cost, so the measurement decides
    MeasureFirst { concept: String, lost_time_h: f64 },
    /// no concept passes every check at the speed it is recommended for
    NoConceptFeasible,
    /// the reason, and the concept it is about when there is one
    NotWorthIt {
        concept: Option<String>,
        reason: NotWorthReason,
    },
}

impl Verdict {
    /// The concept the verdict names.
    pub fn concept(&self) -> Option<&str> {
        match self {
            Verdict::Pilot { concept, .. }
            | Verdict::PilotIfLostTimeExceeds { concept, .. }
            | Verdict::MeasureFirst { concept, .. } => Some(concept),
            Verdict::NotWorthIt { concept, .. } => concept.as_deref(),
            Verdict::NoConceptFeasible => None,
        }
    }

    /// Does the verdict recommend a pilot (outright or on the stated condition)?
    pub fn recommends_pilot(&self) -> bool {
        matches!(
            self,
            Verdict::Pilot { .. } | Verdict::PilotIfLostTimeExceeds { .. }
        )
    }
}

/// A way to measure what an event costs, and what it tells.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum MeasurementMethod {
    /// downhole memory pressure and accelerometer subs in the BHA: whether the BHA slips in
    /// the slips, its accelerations and the pressure swings, per connection
    DownholeMemorySubs,
    /// the rig's own sensor record: slips status, hookload and heave per connection
    RigSensorData,
    /// a search of the daily drilling reports for heave-related lost time at connections
    DailyReportSearch,
}

/// Every method, cheapest first.
pub const MEASUREMENT_METHODS: [MeasurementMethod; 3] = [
    MeasurementMethod::DailyReportSearch,
    MeasurementMethod::RigSensorData,
    MeasurementMethod::DownholeMemorySubs,
];

/// What measuring the lost time per event takes and what it is worth.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Measurement {
    pub concept: String,
    /// the decision flips from no to a pilot above this lost time per event [h]
    pub flips_at_lost_time_h: f64,
    /// a pilot's net gain per well for every hour an event costs above the break-even:
    /// events avoided per well × rig rate [USD per well per hour]
    pub usd_per_well_per_hour: f64,
    /// what a pilot costs per well if events cost nothing: the loss a measurement can
    /// prevent [USD]
    pub at_risk_usd_per_well: f64,
    pub methods: Vec<MeasurementMethod>,
}

/// What a failing check would take.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Remedy {
    /// more capacity of the check's kind: `factor` × today's (the check's own unit)
    MoreCapacity { factor: f64 },
    /// a stop-and-restore concept: a shorter stop fits the budget (only when the restore
    /// alone leaves room) [s]
    ShorterStop { max_stop_s: f64 },
    /// … or restoring the twist faster: this speed, within the top drive's rating [rpm]
    FasterRestore { restore_rpm: f64 },
    /// nothing within the concept's ratings fits: the restore alone takes longer than the
    /// budget and restoring it in time needs a speed above the rating
    NoneWithinRatings,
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
    /// what would make it pass, each possible on its own
    pub remedies: Vec<Remedy>,
}

/// The remedies of a failing check `k` of concept `c`, `top_rpm` the fastest the rig turns
/// the string [rpm]. A remedy is offered only where it is possible: no stop shorter than
/// nothing, no speed above the rating.
pub fn remedies(c: &Concept, k: &Check, top_rpm: f64) -> Vec<Remedy> {
    if k.pass {
        return Vec::new();
    }
    if k.kind == CheckKind::ActivationTimeBudget {
        let stop = match c.pattern {
            RotationPattern::Stop { stop_s } => stop_s,
            _ => 0.0,
        };
        let budget = k.capacity;
        let restore = (k.requirement - stop).max(0.0);
        let mut out = Vec::new();
        if budget - restore > 0.0 && stop > 0.0 {
            out.push(Remedy::ShorterStop {
                max_stop_s: budget - restore,
            });
        }
        let speed = match &c.detail {
            crate::concepts::ConceptDetail::SwivelSub(sw) => Some(sw.operating_rpm),
            crate::concepts::ConceptDetail::Custom(d) => Some(d.required_rpm),
            _ => None,
        };
        if let Some(rpm) = speed.filter(|_| budget > stop && restore > 0.0) {
            // restore time = restored twist / speed: the speed that restores it in time
            let needed = rpm * restore / (budget - stop);
            if needed <= top_rpm {
                out.push(Remedy::FasterRestore {
                    restore_rpm: needed,
                });
            }
        }
        if out.is_empty() {
            out.push(Remedy::NoneWithinRatings);
        }
        return out;
    }
    if k.capacity > 0.0 {
        vec![Remedy::MoreCapacity {
            factor: k.requirement / k.capacity,
        }]
    } else {
        vec![Remedy::NoneWithinRatings]
    }
}

/// The decision and everything the summary says about it.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Decision {
    pub verdict: Verdict,
    /// which model the speeds and events come from
    pub basis: BasisSource,
    /// the speed the named concept is recommended for [rpm]
    pub recommended_rpm: Option<f64>,
    /// the fastest it turns the string as sized [rpm]; never below `recommended_rpm` when
    /// the verdict recommends it
    pub deliverable_rpm: Option<f64>,
    /// the named concept's checks at the speed it is recommended for
    pub checks_at_recommended_speed: Vec<Check>,
    /// the concepts that pass every check at the speed each is recommended for
    pub feasible: Vec<String>,
    /// the named concept is the only one of `feasible`
    pub only_feasible: bool,
    /// the user's lost time per event [h]; `None`: not given, the answer is the break-even
    pub lost_time_per_event_h: Option<f64>,
    pub lost_time_scale: LostTimeScale,
    /// the named concept's break-even lost time per event, capital included [h]
    pub break_even_lost_time_h: Option<f64>,
    /// its net benefit per well with the user's lost time (or the hindcast's waits) [USD]
    pub net_usd_per_well: Option<f64>,
    /// … per trip [USD]
    pub net_per_trip_usd: Option<f64>,
    /// its cost per well, capital included [USD]
    pub cost_usd_per_well: Option<f64>,
    /// its share of the year without stick-slip [-]
    pub operability: Option<f64>,
    pub baseline_operability: f64,
    /// stick-slip events per well of today's practice on the decision's basis
    pub baseline_events_per_well: f64,
    /// what measuring the lost time per event takes and is worth, when the verdict hangs on
    /// it
    pub measurement: Option<Measurement>,
    /// what the concepts that fail a check would need
    pub fixes: Vec<Fix>,
    /// the ends of the sensitivity ranges where the verdict changes
    pub changes: Vec<super::AnswerChange>,
}

/// The verdict from the decision's basis and the concepts' money. `lost_time_given`: the
/// user set the lost time per event.
pub fn verdict(basis: &Basis, costs: &[CostBenefit]) -> Verdict {
    if !basis.rotation_needed {
        return Verdict::NotWorthIt {
            concept: None,
            reason: NotWorthReason::NoRotationNeeded,
        };
    }
    let feasible: Vec<&CostBenefit> = costs.iter().filter(|c| c.feasible).collect();
    if feasible.is_empty() {
        return Verdict::NoConceptFeasible;
    }
    let avoiding: Vec<&CostBenefit> = feasible
        .iter()
        .copied()
        .filter(|c| c.events_avoided_per_well > 0.0 || c.basis == BenefitBasis::WaitingOnWeather)
        .collect();
    if avoiding.is_empty() {
        return Verdict::NotWorthIt {
            concept: Some(feasible[0].name.clone()),
            reason: NotWorthReason::AvoidsNoEvents,
        };
    }
    // a known benefit (the user's lost time, or the hindcast's waits): the best net decides
    if let Some(best) = avoiding
        .iter()
        .filter(|c| c.net_usd_per_well.is_some())
        .max_by(|a, b| {
            a.net_usd_per_well
                .unwrap_or(f64::NEG_INFINITY)
                .total_cmp(&b.net_usd_per_well.unwrap_or(f64::NEG_INFINITY))
        })
    {
        let net = best.net_usd_per_well.unwrap_or(f64::NEG_INFINITY);
        return if net > 0.0 {
            Verdict::Pilot {
                concept: best.name.clone(),
                net_usd_per_well: net,
            }
        } else {
            Verdict::NotWorthIt {
                concept: Some(best.name.clone()),
                reason: NotWorthReason::CostsMoreThanItSaves {
                    net_usd_per_well: net,
                },
            }
        };
    }
    // no lost time per event: the lowest break-even decides
    let Some((best, x)) = avoiding
        .iter()
        .filter_map(|c| c.break_even_lost_time_h.map(|x| (*c, x)))
        .min_by(|a, b| a.1.total_cmp(&b.1))
    else {
        return Verdict::NotWorthIt {
            concept: Some(avoiding[0].name.clone()),
            reason: NotWorthReason::AvoidsNoEvents,
        };
    };
    let s = LOST_TIME_SCALE;
    if x <= s.noticed_h {
        Verdict::PilotIfLostTimeExceeds {
            concept: best.name.clone(),
            lost_time_h: x,
        }
    } else if x <= s.plausible_max_h {
        Verdict::MeasureFirst {
            concept: best.name.clone(),
            lost_time_h: x,
        }
    } else {
        Verdict::NotWorthIt {
            concept: Some(best.name.clone()),
            reason: NotWorthReason::BreakEvenAbovePlausible {
                break_even_h: x,
                plausible_max_h: s.plausible_max_h,
            },
        }
    }
}

/// What measuring the lost time per event is worth for the concept `c`.
pub fn measurement(c: &CostBenefit, rig_rate_usd_per_day: f64) -> Option<Measurement> {
    let x = c.break_even_lost_time_h?;
    Some(Measurement {
        concept: c.name.clone(),
        flips_at_lost_time_h: x,
        usd_per_well_per_hour: c.events_avoided_per_well * rig_rate_usd_per_day / 24.0,
        at_risk_usd_per_well: c.cost_usd_per_well,
        methods: MEASUREMENT_METHODS.to_vec(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::concepts::SiUnit;

    fn cost(name: &str, feasible: bool, events: f64, cost_per_well: f64) -> CostBenefit {
        let rate_h = 1000.0;
        CostBenefit {
            name: name.into(),
            feasible,
            operability: 0.9,
            connections_with_tool: 100,
            events_avoided_per_trip: events,
            events_avoided_per_well: events,
            lost_time_saved_h_per_trip: None,
            wait_saved_h_per_trip: None,
            basis: BenefitBasis::StickSlipEvents,
            benefit_per_trip_usd: None,
            benefit_per_well_usd: None,
            added_cost_per_trip_usd: cost_per_well,
            installation_hours_per_trip: 0.0,
            expected_failures_per_trip: None,
            failure_recovery_h: None,
            failure_cost_usd_per_trip: 0.0,
            capex_usd: 0.0,
            capex: Vec::new(),
            development_usd: 0.0,
            development_given: true,
            wells: 1.0,
            trips_per_well: 1.0,
            capital_usd_per_well: 0.0,
            operating_cost_usd_per_well: cost_per_well,
            cost_usd_per_well: cost_per_well,
            net_per_trip_usd: None,
            net_usd_per_well: None,
            break_even_lost_time_h: (events > 0.0).then(|| cost_per_well / (rate_h * events)),
            break_even_operating_lost_time_h: None,
            payback_wells: None,
        }
    }

    fn basis(needed: bool) -> Basis {
        Basis {
            source: BasisSource::QuasiStatic,
            rotation_needed: needed,
            baseline_operability: 0.5,
            baseline_connections_per_trip: 100,
            baseline_events_per_trip: 50.0,
            baseline_events_per_well: 50.0,
            trips_per_well: 1.0,
            concepts: Vec::new(),
        }
    }

    #[test]
    fn the_break_even_reads_against_the_scale() {
        // 10 events avoided at 1,000 USD/h: 2,000 USD breaks even at 0.2 h (below 15 min),
        // 50,000 USD at 5 h, 200,000 USD at 20 h (above 12 h)
        let v = verdict(&basis(true), &[cost("A", true, 10.0, 2_000.0)]);
        assert_eq!(
            v,
            Verdict::PilotIfLostTimeExceeds {
                concept: "A".into(),
                lost_time_h: 0.2
            }
        );
        let v = verdict(&basis(true), &[cost("A", true, 10.0, 50_000.0)]);
        assert_eq!(
            v,
            Verdict::MeasureFirst {
                concept: "A".into(),
                lost_time_h: 5.0
            }
        );
        let v = verdict(&basis(true), &[cost("A", true, 10.0, 200_000.0)]);
        assert!(matches!(
            v,
            Verdict::NotWorthIt {
                reason: NotWorthReason::BreakEvenAbovePlausible { .. },
                ..
            }
        ));
    }

    #[test]
    fn an_infeasible_concept_is_never_named() {
        // B breaks even lower but fails a check: A is named
        let v = verdict(
            &basis(true),
            &[
                cost("A", true, 10.0, 50_000.0),
                cost("B", false, 10.0, 1_000.0),
            ],
        );
        assert_eq!(v.concept(), Some("A"));
        let v = verdict(&basis(true), &[cost("B", false, 10.0, 1_000.0)]);
        assert_eq!(v, Verdict::NoConceptFeasible);
        let v = verdict(&basis(false), &[cost("A", true, 10.0, 1_000.0)]);
        assert_eq!(v.concept(), None);
    }

    #[test]
    fn a_user_lost_time_decides_by_the_net() {
        let mut a = cost("A", true, 10.0, 50_000.0);
        // 10 events × 6 h × 1,000 USD/h = 60,000 USD against 50,000 USD
        a.net_usd_per_well = Some(60_000.0 - 50_000.0);
        let v = verdict(&basis(true), std::slice::from_ref(&a));
        assert_eq!(
            v,
            Verdict::Pilot {
                concept: "A".into(),
                net_usd_per_well: 10_000.0
            }
        );
        a.net_usd_per_well = Some(-1.0);
        assert!(matches!(
            verdict(&basis(true), &[a]),
            Verdict::NotWorthIt {
                reason: NotWorthReason::CostsMoreThanItSaves { .. },
                ..
            }
        ));
    }

    #[test]
    fn no_stop_shorter_than_nothing() {
        // a restore of 4 s against a 3 s budget: no stop fits, and restoring in time
        // (at 100 rpm × 4 / (3 − 1) = 200 rpm) is within a 250 rpm rating
        let c = Concept {
            name: "S".into(),
            pattern: RotationPattern::Stop { stop_s: 1.0 },
            checks: Vec::new(),
            feasible: false,
            capacity: crate::concepts::Capacity {
                speed_rpm: 250.0,
                torque_nm: 1.0,
                power_w: None,
            },
            deliverable: crate::concepts::Deliverable {
                rpm: 250.0,
                limited_by: crate::concepts::SpeedLimit::TopDriveRating,
                reference: crate::concepts::SpeedReference::TopDrive,
            },
            sequence: Vec::new(),
            added_seconds_per_connection: 0.0,
            connections_per_trip: 0,
            connections_with_tool: 0,
            added_hours_per_trip: 0.0,
            added_cost_per_trip_usd: 0.0,
            installation_hours_per_trip: 0.0,
            gross_weight_kg: 0.0,
            capex_usd: 0.0,
            capex: Vec::new(),
            development_usd: None,
            reliability_per_connection: None,
            failure_recovery_s: None,
            review: Vec::new(),
            detail: crate::concepts::ConceptDetail::Custom(crate::concepts::CustomDetail {
                source: None,
                torque_nm: 1.0,
                torque_md_m: None,
                required_rpm: 100.0,
            }),
        };
        let k = Check {
            kind: CheckKind::ActivationTimeBudget,
            requirement: 5.0,
            capacity: 3.0,
            unit: SiUnit::Second,
            margin: Some(3.0 / 5.0 - 1.0),
            pass: false,
        };
        let r = remedies(&c, &k, 250.0);
        assert_eq!(r, vec![Remedy::FasterRestore { restore_rpm: 200.0 }]);
        // with a 150 rpm rating nothing fits
        assert_eq!(remedies(&c, &k, 150.0), vec![Remedy::NoneWithinRatings]);
    }
}
