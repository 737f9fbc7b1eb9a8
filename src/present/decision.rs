//! The decision in words: every sentence the summary says about the verdict, written from
//! the one typed [`Decision`] (`StudyResult.assessment.decision`), so that no two of them
//! can disagree — the same concept, the same speed, the same break-even everywhere.
//!
//! Money is shown as the decision can back it: two significant figures in kUSD or MUSD,
//! lost time per event in minutes below an hour.

use crate::concepts::{CheckKind, FloorHazard};
use crate::results::assessment::basis::BasisSource;
use crate::results::assessment::{
    CostBenefit, Decision, Measurement, MeasurementMethod, NotWorthReason, Remedy, Verdict,
};

use super::text;
use super::units::{self, Quantity as Q, UnitSystem};

/// An amount of money to the precision a decision can back: "0.60 MUSD", "52 kUSD",
/// "-10 kUSD", "800 USD".
///
/// # Examples
///
/// ```
/// use stickslip::present::decision::money;
/// assert_eq!(money(602_000.0), "0.60 MUSD");
/// assert_eq!(money(3_928_000.0), "3.9 MUSD");
/// assert_eq!(money(-10_400.0), "-10 kUSD");
/// assert_eq!(money(52_083.0), "52 kUSD");
/// ```
pub fn money(usd: f64) -> String {
    if !usd.is_finite() {
        return "–".into();
    }
    let a = usd.abs();
    let sign = if usd < 0.0 { "-" } else { "" };
    if a >= 1e6 {
        let m = a / 1e6;
        if m < 1.0 - 5e-3 {
            format!("{sign}{m:.2} MUSD")
        } else {
            format!("{sign}{} MUSD", two_significant(m))
        }
    } else if a >= 1e5 {
        format!("{sign}{:.2} MUSD", a / 1e6)
    } else if a >= 1e3 {
        format!("{sign}{} kUSD", two_significant(a / 1e3))
    } else {
        format!("{sign}{} USD", two_significant(a))
    }
}

/// Two significant figures, no trailing zeros after the point: 3.9, 52, 0.6.
fn two_significant(v: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    let digits = v.abs().log10().floor() as i32;
    let decimals = (1 - digits).max(0) as usize;
    let scale = 10f64.powi(digits - 1);
    let rounded = (v / scale).round() * scale;
    format!("{rounded:.decimals$}")
}

/// A lost time per event: minutes below an hour ("12 min"), hours above ("3.2 h").
///
/// # Examples
///
/// ```
/// use stickslip::present::decision::lost_time;
/// assert_eq!(lost_time(0.2), "12 min");
/// assert_eq!(lost_time(3.24), "3.2 h");
/// ```
pub fn lost_time(hours: f64) -> String {
    if !hours.is_finite() {
        "–".into()
    } else if hours < 1.0 {
        format!("{:.0} min", hours * 60.0)
    } else if hours < 10.0 {
        format!("{hours:.1} h")
    } else {
        format!("{hours:.0} h")
    }
}

/// The verdict in one sentence, the headline of the summary.
pub fn headline(d: &Decision) -> String {
    match &d.verdict {
        Verdict::Pilot {
            concept,
            net_usd_per_well,
        } => format!(
            "Decision: pilot the {concept}; with the lost time per event this study gives it saves {} per well, capital included.",
            money(*net_usd_per_well)
        ),
        Verdict::PilotIfLostTimeExceeds {
            concept,
            lost_time_h,
        } => format!(
            "Decision: the {concept} is worth a pilot if a stick-slip event in the slips costs more than {} of rig time — less than the {} any event that stops a connection costs.",
            lost_time(*lost_time_h),
            lost_time(d.lost_time_scale.noticed_h)
        ),
        Verdict::MeasureFirst {
            concept,
            lost_time_h,
        } => format!(
            "Decision: measure first. The {concept} is worth a pilot only if a stick-slip event in the slips costs more than {} of rig time, and nothing in this study says whether it does.",
            lost_time(*lost_time_h)
        ),
        Verdict::NoConceptFeasible => {
            "Decision: no concept passes every check at the speed it would have to hold, so none is ready for a pilot.".into()
        }
        Verdict::NotWorthIt { concept, reason } => match reason {
            NotWorthReason::NoRotationNeeded => {
                "Decision: no rotation is needed; at the study's heave the string in the slips does not slip at any bit depth of the trip.".into()
            }
            NotWorthReason::AvoidsNoEvents => format!(
                "Decision: not worth a pilot; {} avoids no stick-slip event that today's practice has.",
                concept.as_deref().map_or("no concept".into(), |c| format!("the {c}"))
            ),
            NotWorthReason::BreakEvenAbovePlausible {
                break_even_h,
                plausible_max_h,
            } => format!(
                "Decision: not worth a pilot; {} pays only if a stick-slip event costs more than {}, more than the {} an event plausibly costs.",
                concept.as_deref().map_or("no concept".into(), |c| format!("the {c}")),
                lost_time(*break_even_h),
                lost_time(*plausible_max_h)
            ),
            NotWorthReason::CostsMoreThanItSaves { net_usd_per_well } => format!(
                "Decision: not worth a pilot; with the lost time per event this study gives, {} costs {} more per well than it saves, capital included.",
                concept.as_deref().map_or("no concept".into(), |c| format!("the {c}")),
                money(-net_usd_per_well)
            ),
        },
    }
}

/// What a measurement method yields.
pub fn method(m: MeasurementMethod) -> &'static str {
    match m {
        MeasurementMethod::DailyReportSearch => {
            "a search of the daily drilling reports for heave-related lost time at connections"
        }
        MeasurementMethod::RigSensorData => {
            "the rig's sensor record of slips status, hookload and heave at each connection"
        }
        MeasurementMethod::DownholeMemorySubs => {
            "downhole memory pressure and accelerometer subs in the BHA, which show whether and how hard the BHA slips at each connection"
        }
    }
}

/// What the measurement takes and is worth.
pub fn measurement(m: &Measurement) -> String {
    let methods: Vec<&str> = m.methods.iter().map(|&k| method(k)).collect();
    format!(
        "The measurement: {}. It is worth the decision: above {} per event a pilot gains {} per well for every further hour an event costs; below it a pilot loses up to {} per well.",
        methods.join("; "),
        lost_time(m.flips_at_lost_time_h),
        money(m.usd_per_well_per_hour),
        money(m.at_risk_usd_per_well)
    )
}

/// The condition sentences after the headline: the speed and the checks, the claim of being
/// the only feasible concept (only where it is true), operability, the measurement.
pub fn conditions(d: &Decision, u: UnitSystem) -> Vec<String> {
    let mut out = Vec::new();
    if let (Some(c), Some(rpm)) = (d.verdict.concept(), d.recommended_rpm) {
        let all_pass = d.checks_at_recommended_speed.iter().all(|k| k.pass);
        if all_pass && !d.checks_at_recommended_speed.is_empty() {
            let only = if d.only_feasible {
                "; it is the only concept that passes every check"
            } else {
                ""
            };
            let delivers = d
                .deliverable_rpm
                .map_or("–".into(), |r| units::prose(r, Q::Rpm, u));
            let checks = match d.checks_at_recommended_speed.len() {
                1 => "its one check".to_string(),
                n => format!("all {n} of its checks"),
            };
            out.push(match d.basis {
                BasisSource::Envelope => format!(
                    "The connection simulator finds the {c}'s rotation free of axial stick-slip at every bit depth of the trip from {} (it delivers {delivers}), and the {c} passes {checks} at that speed{only}.",
                    units::prose(rpm, Q::Rpm, u),
                ),
                BasisSource::QuasiStatic => format!(
                    "The {c} turns the string at {} or more where it is used (it delivers {delivers}) and passes {checks} there{only}.",
                    units::prose(rpm, Q::Rpm, u),
                ),
            });
        }
    }
    if let (Some(op), Some(_)) = (d.operability, d.verdict.concept()) {
        let (op, base) = (
            units::prose(op, Q::Fraction, u),
            units::prose(d.baseline_operability, Q::Fraction, u),
        );
        out.push(match d.basis {
            BasisSource::Envelope => format!(
                "Over the well's drilling and trip connections at the site it connects without stick-slip in {op} of them, against {base} for today's practice (no rotation in the slips)."
            ),
            BasisSource::QuasiStatic => format!(
                "It connects without stick-slip in {op} of the year's sea states, against {base} for today's practice (no rotation in the slips)."
            ),
        });
    }
    if let (Some(x), None) = (d.break_even_lost_time_h, d.lost_time_per_event_h) {
        if d.verdict.concept().is_some()
            && !matches!(
                d.verdict,
                Verdict::MeasureFirst { .. } | Verdict::PilotIfLostTimeExceeds { .. }
            )
        {
            out.push(format!(
                "Its break-even is {} of rig time per stick-slip event.",
                lost_time(x)
            ));
        }
    }
    if let Some(m) = &d.measurement {
        out.push(measurement(m));
    }
    out
}

/// Every sentence of the decision, headline first.
pub fn sentences(d: &Decision, u: UnitSystem) -> Vec<String> {
    let mut out = vec![headline(d)];
    out.extend(conditions(d, u));
    out
}

/// What a remedy would take, for the check `kind`.
pub fn remedy(kind: CheckKind, r: &Remedy, u: UnitSystem) -> String {
    match r {
        Remedy::MoreCapacity { factor } => format!(
            "{:.0} % more {}",
            (factor - 1.0) * 100.0,
            text::check_label(kind)
        ),
        Remedy::ShorterStop { max_stop_s } => {
            format!(
                "a stop shorter than {}",
                units::prose(*max_stop_s, Q::Time, u)
            )
        }
        Remedy::FasterRestore { restore_rpm } => format!(
            "restoring the twist at {}",
            units::prose(*restore_rpm, Q::Rpm, u)
        ),
        Remedy::NoneWithinRatings => "nothing within its ratings".into(),
    }
}

/// One concept's money in a line: cost per well and its parts, the break-even, the net.
pub fn cost_line(c: &CostBenefit) -> String {
    let capex: f64 = c.capex_usd;
    let mut s = format!(
        "{}: {} per well — {} of connection time and installation and {} of its own failures over {} trips, and {} of capital ({} to buy, {} to develop{}) over {} wells",
        c.name,
        money(c.cost_usd_per_well),
        money(c.added_cost_per_trip_usd * c.trips_per_well),
        money(c.failure_cost_usd_per_trip * c.trips_per_well),
        units::sig3(c.trips_per_well),
        money(c.capital_usd_per_well),
        money(capex),
        money(c.development_usd),
        if c.development_given { "" } else { ", not given" },
        units::sig3(c.wells)
    );
    match (c.break_even_lost_time_h, c.net_usd_per_well) {
        (_, Some(net)) => s.push_str(&format!("; net {} per well", money(net))),
        (Some(x), None) => s.push_str(&format!(
            "; it breaks even at {} per stick-slip event",
            lost_time(x)
        )),
        (None, None) => s.push_str("; it avoids no stick-slip event"),
    }
    s.push('.');
    s
}

/// A drill-floor hazard as a question for the pilot's hazard review.
pub fn hazard(h: FloorHazard, rpm: f64, torque_nm: f64, u: UnitSystem) -> String {
    let at = units::prose(rpm, Q::Rpm, u);
    let torque = units::prose(torque_nm, Q::Torque, u);
    match h {
        FloorHazard::TurningStringInSlips => format!(
            "The string turns in the rotary at {at} while the crew works beside it: how is the red zone kept clear, and what stops the rotation if someone is caught?"
        ),
        FloorHazard::SlipsOnRotatingPipe => format!(
            "The slips are set and pulled on pipe turning at {at}: can they be set without shock loading, and what holds the string if they slip on it?"
        ),
        FloorHazard::StabbingOntoTurningBox => format!(
            "The stand is stabbed onto a box turning at {at}: how is a cross-threaded or damaged stab seen and prevented?"
        ),
        FloorHazard::SlipDieDamage => format!(
            "The slip dies carry the hook load and {torque} of torque on a turning string: how deep do the die marks go, and how often must the pipe body be inspected?"
        ),
        FloorHazard::MakeUpTorqueAccuracy => format!(
            "The connection is made up while the string turns at {at}: how does the tong tell the make-up torque the joint gets from the torque it reacts through the string?"
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn money_keeps_two_figures() {
        assert_eq!(money(744_000.0), "0.74 MUSD");
        assert_eq!(money(12_500_000.0), "13 MUSD");
        assert_eq!(money(950.0), "950 USD");
        assert_eq!(money(0.0), "0 USD");
    }
}
