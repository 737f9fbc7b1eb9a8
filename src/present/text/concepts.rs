//! A concept's checks, findings, connection steps, speed and detail in words.

use crate::concepts::pdm_tool::{SearchFailure, SizingWarning};
use crate::concepts::rotating_irn::StepKind;
use crate::concepts::swivel_sub::IntervalEnd;
use crate::concepts::{
    Answer, CheckKind, ConceptDetail, ConceptFinding, SpeedLimit, SpeedReference, SpeedSource,
    StepName, TorqueSource,
};
use crate::present::units::{show, Quantity as Q, UnitSystem};
use crate::results::RotationPattern;

use super::pattern_label;

/// A check's name as a person reads it.
pub fn check_label(kind: CheckKind) -> &'static str {
    match kind {
        CheckKind::Power => "power",
        CheckKind::OutputTorque => "output torque",
        CheckKind::OutputSpeed => "output speed",
        CheckKind::BreakoutTorque => "breakout torque",
        CheckKind::PumpFlow => "pump flow (all pumps)",
        CheckKind::StandpipePressure => "standpipe pressure",
        CheckKind::PumpSpeed => "pump speed (per pump)",
        CheckKind::PumpPower => "pump input power (per pump)",
        CheckKind::LockedTorque => "locked torque",
        CheckKind::ActivationTimeBudget => "activation time budget",
        CheckKind::RkbSpeed => "RKB speed",
        CheckKind::RkbTorque => "RKB torque",
        CheckKind::RkbPower => "RKB power",
        CheckKind::TongMakeUp => "tong make-up",
        CheckKind::TongBreakOut => "tong break-out",
        CheckKind::TopDriveSpinInSpeed => "top drive spin-in speed",
        CheckKind::Speed => "speed",
        CheckKind::Torque => "torque",
    }
}

/// The quantity a check's requirement and capacity are.
pub fn check_quantity(kind: CheckKind) -> Q {
    match kind {
        CheckKind::Power | CheckKind::PumpPower | CheckKind::RkbPower => Q::Power,
        CheckKind::OutputTorque
        | CheckKind::BreakoutTorque
        | CheckKind::LockedTorque
        | CheckKind::RkbTorque
        | CheckKind::TongMakeUp
        | CheckKind::TongBreakOut
        | CheckKind::Torque => Q::Torque,
        CheckKind::OutputSpeed
        | CheckKind::RkbSpeed
        | CheckKind::TopDriveSpinInSpeed
        | CheckKind::Speed => Q::AngularSpeed,
        CheckKind::PumpFlow => Q::Flow,
        CheckKind::StandpipePressure => Q::Pressure,
        CheckKind::PumpSpeed => Q::StrokeRate,
        CheckKind::ActivationTimeBudget => Q::Time,
    }
}

/// A margin as "+12.3 %".
pub fn margin(m: Option<f64>) -> String {
    match m {
        Some(m) => format!("{:+.1} %", m * 100.0),
        None => "–".into(),
    }
}

/// How an end of the slip interval was set.
pub fn interval_end(e: IntervalEnd) -> &'static str {
    match e {
        IntervalEnd::KickOff => "kick-off point",
        IntervalEnd::CriticalDisplacement => "x_crit = 2A",
        IntervalEnd::TotalDepth => "total depth",
        IntervalEnd::Setting => "study setting",
    }
}

/// Where the tools' requirement comes from.
pub fn requirement_source(t: TorqueSource, s: SpeedSource, units: UnitSystem) -> String {
    let torque = match t {
        TorqueSource::Setting => "torque from concepts.required_torque".to_string(),
        TorqueSource::Mechanics { md_m } => format!(
            "torque from the mechanics core at {} MD",
            show(md_m, Q::Length, units)
        ),
    };
    let speed = match s {
        SpeedSource::Setting => "speed from concepts.required_rpm".to_string(),
        SpeedSource::IntervalMaximum { md_m } => format!(
            "speed: the largest minimum RPM for T1 over the slip interval (bit at {})",
            show(md_m, Q::Length, units)
        ),
        SpeedSource::MinimumRpmT1 => "speed: the minimum RPM for T1".into(),
        SpeedSource::NoRequirement => {
            "no minimum RPM (no stick-slip window): no speed requirement".into()
        }
    };
    format!("{torque}; {speed}")
}

/// A concept finding as a sentence.
pub fn concept_finding(f: &ConceptFinding, units: UnitSystem) -> String {
    match f {
        ConceptFinding::SizedForTotalDepthOnly {
            sized_rpm,
            interval_max_rpm,
            at_md_m,
        } => format!(
            "Sized for {sized_rpm:.1} rpm at TD; shallower in the slip interval the minimum RPM rises to {interval_max_rpm:.1} rpm (bit at {}): set concepts.requirement_basis: interval to size for the whole trip.",
            show(*at_md_m, Q::Length, units)
        ),
    }
}

/// A sizing warning as a sentence.
pub fn sizing_warning(w: &SizingWarning, units: UnitSystem) -> String {
    match w {
        SizingWarning::ValveLife {
            pump,
            per_pump_m3_s,
            limit_m3_s,
        } => format!(
            "{} per pump is over the {} above which the {pump} table warns of reduced valve life",
            show(*per_pump_m3_s, Q::Flow, units),
            show(*limit_m3_s, Q::Flow, units)
        ),
        SizingWarning::MotorFlowOutOfRange {
            motor,
            motor_flow_m3_s,
        } => format!(
            "{} per motor is outside the {motor}'s range",
            show(*motor_flow_m3_s, Q::Flow, units)
        ),
    }
}

/// Why no PDM configuration is feasible, with the numbers.
pub fn search_failure(f: &SearchFailure, units: UnitSystem) -> String {
    let best = margin(f.best_margin);
    let why = match f.limiting_factor {
        CheckKind::Power => {
            let basis = if f.power_from_interval {
                "the largest torque × minimum RPM over the slip interval".to_string()
            } else {
                format!(
                    "{} at {}",
                    show(f.required_torque_nm, Q::Torque, units),
                    show(f.required_speed_rad_s, Q::AngularSpeed, units)
                )
            };
            format!(
                "the tool must deliver {} ({basis}), but at most {} motors of {} give {} (best margin {best}); no gear ratio or arrangement changes power",
                show(f.required_power_w, Q::Power, units),
                f.max_motors,
                show(f.motor_power_w, Q::Power, units),
                show(
                    f.max_motors as f64 * f.motor_power_w * f.gear_efficiency,
                    Q::Power,
                    units
                ),
            )
        }
        CheckKind::OutputTorque => format!(
            "{} is needed (best margin {best})",
            show(f.required_torque_nm, Q::Torque, units)
        ),
        CheckKind::OutputSpeed => format!(
            "{} is needed but the fastest motor turns {} at its maximum flow and the gear only slows it (best margin {best})",
            show(f.required_speed_rad_s, Q::AngularSpeed, units),
            show(f.fastest_motor_speed_rad_s, Q::AngularSpeed, units)
        ),
        CheckKind::BreakoutTorque => format!(
            "the tool's reaction torque exceeds {:.0} % of the {} make-up torque of the connections above it (best margin {best})",
            f.breakout_fraction * 100.0,
            show(f.make_up_torque_nm, Q::Torque, units)
        ),
        CheckKind::PumpFlow => format!("the pumps cannot deliver the flow (best margin {best})"),
        CheckKind::StandpipePressure => {
            format!("the standpipe pressure exceeds every liner's rating (best margin {best})")
        }
        CheckKind::PumpSpeed => {
            format!("the pumps would run over their rated speed (best margin {best})")
        }
        _ => format!(
            "the pumps would draw more than their rated input power (best margin {best})"
        ),
    };
    if f.fails_everywhere {
        let mut text = format!(
            "every one of the {} configurations fails the {} check: {why}",
            f.evaluated,
            check_label(f.limiting_factor)
        );
        if !f.also_everywhere.is_empty() {
            let others: Vec<&str> = f.also_everywhere.iter().map(|k| check_label(*k)).collect();
            text.push_str(&format!(
                "; every configuration also fails: {}",
                others.join(", ")
            ));
        }
        text
    } else {
        format!(
            "no single check fails everywhere, but no configuration passes all of them; the {} check fails most often ({} of {})",
            check_label(f.limiting_factor),
            f.failed_by,
            f.evaluated
        )
    }
}

/// A step of the rotating IRN's connection.
pub fn irn_step(s: StepKind) -> &'static str {
    match s {
        StepKind::TopDriveRotation => "top drive rotation",
        StepKind::SpinUpRkb => {
            "spin up RKB and barrel to the top-drive speed (seamless transition)"
        }
        StepKind::SetSlips => "set slips, decrease hook load",
        StepKind::BreakOut => "break out the upper stand with the rotating tong",
        StepKind::SpinOut => "slow the top drive to unscrew the stand",
        StepKind::RackBack => "rack the stand back, return the top drive",
        StepKind::SpinUpTopDrive => "spin the top drive up to the RKB speed (seamless transition)",
        StepKind::SpinIn => "speed the top drive up to stab and spin in",
        StepKind::MakeUp => "match speeds and make up with the rotating tong",
        StepKind::PullSlips => "increase hook load, pull slips",
    }
}

/// A step a concept adds to a connection.
pub fn connection_step(s: &StepName) -> String {
    match s {
        StepName::Transition => "seamless top drive ↔ RKB transition (thesis Table 10)".into(),
        StepName::SwivelActivation => {
            "activate and deactivate the swivel sub (thesis Table 10)".into()
        }
        StepName::RotatingIrn { step } => irn_step(*step).into(),
        StepName::Named { text } => text.clone(),
    }
}

/// Where a concept's deliverable speed is measured.
pub fn speed_reference(r: SpeedReference) -> &'static str {
    match r {
        SpeedReference::TopDrive => "by the top drive",
        SpeedReference::Rotary => "at the rotary",
        SpeedReference::ToolOutput => "at the tool's output shaft",
    }
}

/// What limits a concept's deliverable speed.
pub fn speed_limit(l: SpeedLimit) -> String {
    match l {
        SpeedLimit::Check { check } => format!("its {}", check_label(check)),
        SpeedLimit::TopDriveRating => "the top drive's rated speed".into(),
    }
}

/// What the model says of a review question.
pub fn answer(a: Answer) -> &'static str {
    match a {
        Answer::Passes => "the model says it passes",
        Answer::Fails => "the model says it fails",
        Answer::Open => "open: a question for the pilot",
    }
}

/// What the numbers of one concept say, in sentences: its deliverable speed, then its own
/// detail (the PDM stack and its pumps and runs, the swivel sub's count and activation
/// budget, the rotating IRN's spin times, a custom concept's basis).
pub fn concept_details(
    c: &crate::concepts::Concept,
    r: &crate::concepts::ConceptResults,
    restore_fraction: f64,
    units: UnitSystem,
) -> Vec<String> {
    let mut out = Vec::new();
    let l = |v: f64| show(v, Q::Length, units);
    let pattern = match c.pattern {
        RotationPattern::Downhole { depth_m } => format!("downhole rotation from {}", l(depth_m)),
        p => pattern_label(&p),
    };
    out.push(format!(
        "Delivers up to {:.0} rpm {} (limited by {}); {pattern}, capacity {} at {:.0} rpm{}.",
        c.deliverable.rpm,
        speed_reference(c.deliverable.reference),
        speed_limit(c.deliverable.limited_by),
        show(c.capacity.torque_nm, Q::Torque, units),
        c.capacity.speed_rpm,
        c.capacity
            .power_w
            .map(|p| format!(", {}", show(p, Q::Power, units)))
            .unwrap_or_default()
    ));
    match &c.detail {
        ConceptDetail::PdmTool(pdm) => {
            let s = &pdm.sizing;
            out.push(format!(
                "{} x {} in {} on a {:.2}:1 planetary ({} per motor); pumps: {} x {} with {} liners at {:.0} spm.",
                s.motors,
                s.motor,
                s.arrangement.as_str(),
                s.gear_ratio,
                show(s.motor_flow_m3_s, Q::Flow, units),
                s.pumps,
                s.pump,
                show(s.liner_m, Q::Diameter, units),
                s.spm
            ));
            if let Some(found) = &pdm.search {
                match &found.failure {
                    Some(f) => out.push(format!(
                        "No configuration is feasible: {}.",
                        search_failure(f, units)
                    )),
                    None => out.push(format!(
                        "{} of {} configurations searched are feasible; the one shown has the largest smallest margin.",
                        found.feasible, found.evaluated
                    )),
                }
            }
            out.extend(s.warnings.iter().map(|w| sizing_warning(w, units)));
            out.push(format!(
                "The tool turns only the string below it and covers {} of string per run: {} runs over the {} slip interval, {:.0} min each to make up and test (thesis Table 10).",
                l(r.requirements.install_depth_m),
                pdm.runs_per_trip,
                l(r.interval.length_m),
                c.installation_hours_per_trip * 60.0 / pdm.runs_per_trip.max(1) as f64
            ));
        }
        ConceptDetail::SwivelSub(sw) => {
            out.push(format!(
                "{} subs: one per {} stand from {} ({}) to {} ({}).",
                sw.subs,
                l(sw.stand_length_m),
                l(r.interval.top_md_m),
                interval_end(r.interval.top_from),
                l(r.interval.bottom_md_m),
                interval_end(r.interval.bottom_from)
            ));
            out.push(format!(
                "Activation at mean sea level: {:.1} s stop + {:.2} s to restore {:.0} % of the {:.1} rad twist at {:.1} rpm, against T/4 = {:.2} s ({:+.2} s to spare).",
                sw.activation_stop_s,
                sw.restore_time_s,
                restore_fraction * 100.0,
                sw.twist_rad,
                sw.operating_rpm,
                sw.time_budget_s,
                sw.time_to_spare_s
            ));
            out.push(format!(
                "Bearing friction torque {} under one stand ({}).",
                show(sw.bearing_friction_torque_nm, Q::Torque, units),
                show(sw.bearing_load_n, Q::Force, units)
            ));
        }
        ConceptDetail::RotatingIrn(irn) => {
            out.push(format!(
                "Spin-out and spin-in at {:.0} rpm speed difference take {:.1} s each.",
                irn.spin_speed_difference_rpm, irn.spin_time_s
            ));
            out.push(format!(
                "One-off installation on the drill floor: {:.1} h (thesis Table 10), not counted per trip.",
                irn.installation_hours
            ));
        }
        ConceptDetail::Custom(d) => {
            out.push(format!(
                "Defined in the study from data (hypothetical until proven): checked against {}{} and {:.1} rpm.",
                show(d.torque_nm, Q::Torque, units),
                d.torque_md_m
                    .map(|md| format!(" at {}", l(md)))
                    .unwrap_or_else(|| " at the surface".into()),
                d.required_rpm
            ));
            let steps: Vec<String> = c
                .sequence
                .iter()
                .map(|s| format!("{} {:.1} s", connection_step(&s.step), s.added_s))
                .collect();
            if !steps.is_empty() {
                out.push(format!("Added per connection: {}.", steps.join(" + ")));
            }
            out.push(format!(
                "Capital cost {}.",
                show(c.capex_usd, Q::Usd, units)
            ));
            if let Some(rel) = c.reliability_per_connection {
                out.push(format!(
                    "Reliability per connection {rel}: {:.3} over the {} connections of the slip interval.",
                    crate::concepts::series_reliability(c.connections_with_tool, 1.0 - rel),
                    c.connections_with_tool
                ));
            }
            if let Some(src) = &d.source {
                out.push(format!("Source: {src}"));
            }
        }
        ConceptDetail::None => {}
    }
    out
}
