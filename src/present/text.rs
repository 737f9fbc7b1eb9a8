//! The sentences: every typed fact of a result put into words, once, for the command line,
//! the HTML and the PDF alike.

use super::units::{prose, show, Quantity as Q, UnitSystem};
use crate::concepts::pdm_tool::{SearchFailure, SizingWarning};
use crate::concepts::rotating_irn::StepKind;
use crate::concepts::swivel_sub::IntervalEnd;
use crate::concepts::{
    Answer, CheckKind, ConceptDetail, ConceptFinding, SpeedLimit, SpeedReference, SpeedSource,
    StepName, TorqueSource,
};
use crate::domain::hydraulics::{HydraulicsDefault, PipeEnd};
use crate::hydraulics::steady::SteadyResult;
use crate::hydraulics::Hydraulics;
use crate::mechanics::heave::WindowRegime;
use crate::mechanics::{MechanicsFinding, MechanicsResult, PointLabel};
use crate::results::hydraulics::{HydraulicsFinding, HydraulicsResult, PatternBhp, VelocityDriver};
use crate::results::sweep::{at as sweep_at, RpmSweep};
use crate::results::{KeyId, RotationPattern, Skipped, Window};
use crate::scoring::ScoringNote;
use crate::units::RAD_PER_S_PER_RPM;

/// The question every report answers.
pub const QUESTION: &str = "Can the drill string be kept rotating while it hangs in the slips during a connection on a heaving rig, \
and what rotary speed does that take?";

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

/// The name of a point of the string (Table 2).
pub fn point_label(p: &PointLabel) -> String {
    match p {
        PointLabel::Surface => "Surface".into(),
        PointLabel::Kop => "KOP".into(),
        PointLabel::Eob => "EOB".into(),
        PointLabel::TopOfBha => "Top of BHA".into(),
        PointLabel::TopOf { section } => format!("Top of {section}"),
        PointLabel::Td => "TD".into(),
    }
}

/// The window regime in words.
pub fn window_regime(r: WindowRegime) -> &'static str {
    match r {
        WindowRegime::BothFinite => {
            "x_crit < A: both windows finite, the BHA slips every heave cycle"
        }
        WindowRegime::T2Unbounded => {
            "A ≤ x_crit < 2A: T2 unbounded, the BHA can stay stuck over a crest or trough"
        }
        WindowRegime::NoAxialSlip => {
            "x_crit ≥ 2A: the heave cannot compress the string enough, no axial slip"
        }
        WindowRegime::NoWallContact => "no wall contact: no friction to stick on",
    }
}

/// The window regime for a manager: no model symbols.
pub fn window_regime_plain(r: WindowRegime) -> &'static str {
    match r {
        WindowRegime::BothFinite => "the bottom of the string breaks loose twice every heave cycle",
        WindowRegime::T2Unbounded => {
            "the bottom of the string breaks loose as the rig passes mean sea level, and may stay stuck over a crest"
        }
        WindowRegime::NoAxialSlip => "the heave cannot break the bottom of the string loose",
        WindowRegime::NoWallContact => "the string does not touch the wall",
    }
}

/// A mechanics finding as a sentence.
pub fn mechanics_finding(f: &MechanicsFinding, units: UnitSystem) -> String {
    match f {
        MechanicsFinding::GridWindowDiffers {
            t1_grid_s,
            t1_exact_s,
        } => format!(
            "The thesis's 0.05 s grid search gives T1 = {t1_grid_s:.2} s against the exact {t1_exact_s:.3} s ({:+.1} %); its minimum RPM is off by the inverse ratio.",
            (t1_grid_s / t1_exact_s - 1.0) * 100.0
        ),
        MechanicsFinding::LoweringCompression {
            from_md_m,
            to_md_m,
            min_tension_n,
        } => format!(
            "Lowering puts the string in compression between {} and {} MD (down to {}): where μ·sin θ > cos θ the string cannot slide down under its own weight, and the soft-string model (no buckling, no bending stiffness) is outside its validity there.",
            show(*from_md_m, Q::Length, units),
            show(*to_md_m, Q::Length, units),
            show(*min_tension_n, Q::Force, units)
        ),
        MechanicsFinding::SeriesStiffness {
            thesis_n_per_m,
            series_n_per_m,
            critical_displacement_series_m,
        } => format!(
            "x_crit uses the thesis's stiffness (top section's area over the whole length, {thesis_n_per_m:.0} N/m); the whole tapered string in series is {series_n_per_m:.0} N/m and gives x_crit = {critical_displacement_series_m:.3} m."
        ),
        MechanicsFinding::CriticalDisplacementBeyondStretch {
            critical_displacement_m,
            stretch_m,
        } => format!(
            "x_crit = {critical_displacement_m:.3} m is more than the {stretch_m:.3} m of top travel that unloads the static hook load (T₀/k): the drag exceeds the string's weight, so the top would go into compression before the BHA breaks loose — outside the quasi-static model's validity."
        ),
        MechanicsFinding::NoRequirement { regime } => format!(
            "No speed requirement: {}.",
            window_regime(*regime)
        ),
    }
}

/// Is a mechanics finding about the model's validity (shown as a warning)?
pub fn is_validity_finding(f: &MechanicsFinding) -> bool {
    matches!(
        f,
        MechanicsFinding::LoweringCompression { .. }
            | MechanicsFinding::CriticalDisplacementBeyondStretch { .. }
            | MechanicsFinding::NoRequirement { .. }
    )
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

/// A scoring note as a sentence.
pub fn scoring_note(n: &ScoringNote) -> String {
    match n {
        ScoringNote::IndifferentCriterion { criterion, score } => format!(
            "every concept scores {score} on \"{criterion}\": that criterion cannot change the ranking"
        ),
        ScoringNote::TopsisZeroNorm { criterion } => format!(
            "TOPSIS: every concept scores 0 on \"{criterion}\" (vector norm 0): left out of the distances"
        ),
        ScoringNote::TopsisAllTied => "TOPSIS: every concept is both ideal and anti-ideal on every weighted criterion (distances all 0): closeness set to 0.5 for all, a tie".into(),
        ScoringNote::WeightedProductZero { concept, criterion } => format!(
            "weighted product: {concept} scores 0 on \"{criterion}\" (weight > 0), so its product is 0"
        ),
        ScoringNote::Tie { first, second, score } => format!(
            "{first} and {second} tie ({score:.4}); the ranking keeps the file order"
        ),
        ScoringNote::SingleConcept { concept } => {
            format!("only one concept ({concept}): it ranks first under any weights")
        }
        ScoringNote::MonteCarloTies { ties, samples } => format!(
            "Monte-Carlo: {ties} of {samples} draws had a tie for first place, counted for the concept listed first"
        ),
        ScoringNote::MonteCarloZeroSpread => {
            "Monte-Carlo spread 0: every draw uses the set weights".into()
        }
        ScoringNote::DerivedMissing { criterion, input, missing } => format!(
            "\"{criterion}\": derived from `{input}` but no number for {}; the subjective scores are used",
            missing.join(", ")
        ),
        ScoringNote::ModelsUnavailable { reason } => format!(
            "the concept models could not be evaluated ({reason}); derived criteria without --input numbers keep their subjective scores"
        ),
        ScoringNote::AhpInconsistent { ratio, limit } => format!(
            "AHP consistency ratio {ratio:.3} is above Saaty's limit of {limit}: the pairwise comparisons contradict each other; revise them before trusting the weights"
        ),
        ScoringNote::AhpNotCompared { criteria } => format!(
            "AHP: criteria not in the comparison get weight 0: {}",
            criteria.join(", ")
        ),
    }
}

/// The aggregation method's name.
pub fn method_label(m: crate::scoring::Method) -> &'static str {
    use crate::scoring::Method;
    match m {
        Method::WeightedSum => "weighted sum",
        Method::WeightedProduct => "weighted product",
        Method::Topsis => "TOPSIS",
    }
}

/// What the method does to the scores.
pub fn method_normalisation(m: crate::scoring::Method) -> &'static str {
    use crate::scoring::Method;
    match m {
        Method::WeightedSum => "none: raw 0-10 scores, score = sum of w_i * s_ij with the weights summing to 1 (the weighted mean score)",
        Method::WeightedProduct => "none: raw 0-10 scores, score = product of s_ij ^ w_i with the weights summing to 1 (the weighted geometric mean); a 0 on a weighted criterion gives 0",
        Method::Topsis => "vector normalisation r_ij = s_ij / sqrt(sum over concepts of s_ij^2), weighted v_ij = w_i * r_ij; ideal = best v per criterion, anti-ideal = worst; score = closeness D- / (D+ + D-) in [0, 1] (Euclidean distances)",
    }
}

/// A rotation pattern's name.
pub fn pattern_label(p: &RotationPattern) -> String {
    match p {
        RotationPattern::NoRotation => "no rotation".into(),
        RotationPattern::Continuous => "continuous rotation".into(),
        RotationPattern::Stop { stop_s } => format!("stop of {stop_s:.1} s at mean sea level"),
        RotationPattern::Downhole { .. } => "downhole rotation".into(),
    }
}

/// A rotation pattern with the concepts that turn the string that way ("continuous
/// rotation (PDM tool, Rotating IRN)"), for tables and legends.
pub fn pattern_name(p: &RotationPattern, concepts: &[String]) -> String {
    if concepts.is_empty() {
        pattern_label(p)
    } else {
        format!("{} ({})", pattern_label(p), concepts.join(", "))
    }
}

/// Why a time-domain check did not run.
pub fn skipped(s: &Skipped) -> String {
    match s {
        Skipped::NoRequirement => {
            "no minimum RPM (the T1 window is unbounded): nothing to check dynamically".into()
        }
        Skipped::SimulatorFailed { reason } => {
            format!("the simulator could not run this study: {reason}")
        }
    }
}

/// A window's name.
pub fn window_label(w: Window) -> &'static str {
    match w {
        Window::T1 => "T1",
        Window::T2 => "T2",
    }
}

/// A headline number's label and its quantity.
pub fn key_label(k: KeyId) -> (&'static str, Q) {
    match k {
        KeyId::HookLoadHoisting => ("Hook load, hoisting", Q::Force),
        KeyId::SurfaceTorque => ("Surface torque (thesis basis)", Q::Torque),
        KeyId::SurfaceTorqueRotating => ("Surface torque, off-bottom rotation", Q::Torque),
        KeyId::TotalDrag => ("Total axial drag", Q::Force),
        KeyId::CriticalDisplacement => ("Critical displacement x_crit", Q::Length),
        KeyId::HeaveAmplitude => ("Heave amplitude", Q::Length),
        KeyId::T1 => ("T1 (fastest window)", Q::Time),
        KeyId::T2 => ("T2 (slowest window)", Q::Time),
        KeyId::Twist => ("Twist at surface torque", Q::Angle),
        KeyId::MinRpmT1 => ("Minimum speed for T1", Q::Rpm),
        KeyId::MinRpmT2 => ("Minimum speed for T2", Q::Rpm),
        KeyId::DragReductionAt100Rpm => ("Axial drag removed at 100 rpm", Q::Fraction),
    }
}

/// The mechanics core's answer in one sentence.
pub fn mechanics_answer(m: &MechanicsResult) -> String {
    match (m.window_regime, m.windows.t1.min_rpm) {
        (WindowRegime::NoWallContact, _) => {
            "No wall contact: nothing to stick on, no minimum rotary speed.".to_string()
        }
        (WindowRegime::NoAxialSlip, _) => format!(
            "The heave cannot compress the string past its critical displacement ({:.2} m against a {:.1} m wave height): no axial stick-slip, no minimum speed.",
            m.critical_displacement_m, m.heave_height_m
        ),
        (_, Some(rpm)) => format!(
            "Keep the string turning at {rpm:.0} rpm or more at the top: that restores {:.0} % of the {:.1} rad twist within T1 = {:.2} s, the fastest window in which the heave can break the BHA loose.",
            m.restore_fraction * 100.0,
            m.twist_rad,
            m.windows.t1.duration_s.unwrap_or(f64::NAN)
        ),
        (_, None) => "No finite window: no minimum rotary speed.".to_string(),
    }
}

/// The time-domain sweep against eq. 5.30, in sentences: per pattern where slipping stops
/// against eq. 5.30's T1 speed; then T2 and the slip rate without rotation against the
/// quasi-static count.
pub fn sweep_findings(s: &RpmSweep, m: &MechanicsResult) -> Vec<String> {
    let mut out = Vec::new();
    let res = s.resolution_rpm;
    if let Some(zero) = s.patterns.first().and_then(|p| p.points.first()) {
        let expected = s.quasi_static_slips_per_cycle;
        let verdict = if (zero.slips_per_cycle - expected).abs() <= 0.25 * expected.max(1.0) {
            "agrees with"
        } else {
            "differs from"
        };
        out.push(format!(
            "Without rotation the simulated BHA slips {:.2} times per heave cycle ({} slips in {:.2} counted cycles, fastest {:.2} m/s); this {verdict} the quasi-static picture of section 5.2 ({expected:.0} per cycle: {}).",
            zero.slips_per_cycle,
            zero.axial_slips,
            s.heave_cycles,
            zero.max_bha_axial_velocity_m_s,
            window_regime(m.window_regime)
        ));
    }
    for p in &s.patterns {
        let who = pattern_name(&p.pattern, &p.concepts);
        let sentence = match (p.highest_slipping_rpm, p.simulated_min_rpm, s.quasi_static_min_rpm_t1) {
            (None, _, None) => format!("{who}: no axial slip at any swept speed, and eq. 5.30 sets no requirement: they agree."),
            (None, _, Some(q)) => format!("{who}: no axial slip at any swept speed, not even without rotation, although eq. 5.30 asks for {q:.0} rpm: they disagree."),
            (Some(h), None, q) => {
                let last = p.points.last().map_or(0.0, |r| r.slips_per_cycle);
                format!(
                    "{who}: the BHA still slips at {h:.0} rpm, the top of the sweep ({last:.2} per cycle){}.",
                    q.map(|q| format!("; eq. 5.30's {q:.0} rpm (T1) is not enough")).unwrap_or_default()
                )
            }
            (Some(h), Some(low), None) => format!("{who}: the simulated BHA stops slipping between {h:.0} and {low:.0} rpm, although eq. 5.30 sets no requirement: they disagree."),
            (Some(h), Some(low), Some(q)) => {
                let slipping = sweep_at(&p.points, h).map_or(0.0, |r| r.slips_per_cycle);
                let head = format!("{who}: the simulated BHA stops slipping between {h:.0} rpm ({slipping:.2} slips per cycle) and {low:.0} rpm");
                if q > low + res {
                    format!("{head}; eq. 5.30 asks for {q:.0} rpm (T1), {:.0} rpm ({:.0} %) more: the quasi-static criterion is on the safe side here, by more than the sweep's {res:.0} rpm resolution.", q - low, 100.0 * (q - low) / low)
                } else if q <= h {
                    let at_q = sweep_at(&p.points, q).map_or(0.0, |r| r.slips_per_cycle);
                    format!("{head}; at eq. 5.30's {q:.0} rpm (T1) it still slips {at_q:.2} times per cycle: the quasi-static criterion is not enough for this pattern.")
                } else {
                    format!("{head}; eq. 5.30's {q:.0} rpm (T1) lies in the same interval: they agree within the sweep's {res:.0} rpm resolution.")
                }
            }
        };
        out.push(sentence);
    }
    match s.quasi_static_min_rpm_t2 {
        Some(q2) => {
            let against: Vec<String> = s
                .patterns
                .iter()
                .filter_map(|p| {
                    let low = p.simulated_min_rpm?;
                    let side = if q2 + res < low {
                        "below"
                    } else if q2 > low + res {
                        "above"
                    } else {
                        "within the resolution of"
                    };
                    Some(format!(
                        "{side} the {low:.0} rpm from which {} stops slipping",
                        pattern_label(&p.pattern)
                    ))
                })
                .collect();
            out.push(format!(
                "Over a crest (T2 = {:.2} s) eq. 5.30 asks for {q2:.0} rpm: {}.",
                m.windows.t2.duration_s.unwrap_or(f64::NAN),
                if against.is_empty() {
                    "no simulated threshold to set it against".to_string()
                } else {
                    against.join("; ")
                }
            ));
        }
        None if m.window_regime == WindowRegime::T2Unbounded => out.push(format!(
            "Eq. 5.30 sets no T2 requirement: x_crit = {:.2} m is not below the amplitude A = {:.2} m, so the BHA may stay stuck over a crest and only the T1 line (the passage through mean sea level) is drawn.",
            m.critical_displacement_m,
            0.5 * m.heave_height_m
        )),
        None => {}
    }
    out
}

/// A number in prose with its unit, three significant figures.
pub fn amount(v: f64, q: Q, units: UnitSystem) -> String {
    prose(v, q, units)
}

/// rad/s as rpm, for prose.
pub fn rpm_of(speed: f64) -> f64 {
    speed / RAD_PER_S_PER_RPM
}

/// The well's geometry in words.
pub fn well_kind(k: crate::domain::WellKind) -> &'static str {
    match k {
        crate::domain::WellKind::JShape => "J-shape (vertical, constant build, tangent)",
        crate::domain::WellKind::Survey => "survey (minimum curvature)",
    }
}

/// How the windows were found.
pub fn window_method(m: crate::domain::WindowMethod) -> &'static str {
    match m {
        crate::domain::WindowMethod::Exact => "exact (closed form)",
        crate::domain::WindowMethod::ThesisGrid => "the thesis's 0.05 s grid search",
    }
}

/// The vibration model's bit boundary in words.
pub fn bit_condition(b: &crate::domain::vibration::BitCondition) -> &'static str {
    match b {
        crate::domain::vibration::BitCondition::Prescribed => "prescribed bit rotation",
        crate::domain::vibration::BitCondition::FreeWithBhaInertia { .. } => {
            "free bit with the BHA's inertia"
        }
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

// ---------------------------------------------------------------------------------------
// Surge and swab in the slips (`stickslip surge`, the report's hydraulics chapter)
// ---------------------------------------------------------------------------------------

/// The thesis's figure (section 2.4.2, citing Wijning 2019): "typical North Sea heave
/// conditions of 3.5 meters can result in downhole pressure fluctuations of up to 30 bar".
pub const THESIS_SURGE_PA: f64 = 30e5;
/// The heave of that figure [m].
pub const THESIS_SURGE_HEAVE_M: f64 = 3.5;

/// A pipe end in words.
pub fn pipe_end_label(e: PipeEnd) -> &'static str {
    match e {
        PipeEnd::Closed => "closed end (float valve)",
        PipeEnd::Open => "open end",
    }
}

/// Where the transient's pipe motion came from.
pub fn velocity_driver(d: VelocityDriver) -> &'static str {
    match d {
        VelocityDriver::RigidHeave => {
            "a rigid string at the rig floor's heave speed (the simulator could not run the patterns; the fallback note says why)"
        }
        VelocityDriver::Simulator => {
            "the connection simulator's axial node velocities (stick phases, slips and stretch included)"
        }
    }
}

/// Where the shear-wave speed comes from.
pub fn wave_speed_source(s: crate::domain::vibration::WaveSpeedSource) -> &'static str {
    match s {
        crate::domain::vibration::WaveSpeedSource::Study => "vibration.shear_wave_speed",
        crate::domain::vibration::WaveSpeedSource::Steel => "√(G/ρ) of the study's steel",
    }
}

/// The closed form beside the modes.
pub fn analytic_formula(f: crate::mechanics::vibration::analysis::AnalyticFormula) -> &'static str {
    use crate::mechanics::vibration::analysis::AnalyticFormula;
    match f {
        AnalyticFormula::FixedFixed => "eq. 6.61, n·c/(2L)·60/f_e (both ends fixed)",
        AnalyticFormula::FreeFixed => "(2n − 1)·c/(4L)·60/f_e (free bit, fixed top)",
    }
}

/// What the vibration numbers rest on, beyond the numbers themselves.
pub fn vibration_notes(v: &crate::mechanics::vibration::analysis::VibrationResult) -> Vec<String> {
    let mut notes = Vec::new();
    if v.thesis_defaults {
        notes.push("The study has no vibration section: the thesis's Table 8 applies (f_e = 0.25, the rig's inertia and stiffness, a prescribed bit, 0–300 rpm, damping 5 lbf·ft·s/ft on the lowest section and 0.5 on the others, c = √(G/ρ)).".to_string());
    }
    notes.push("The frequency response is the envelope, the largest |θ(x)|/θ₀ over the string; the thesis's Figs. 26–29 plot Re[θ(x)e^{iωt}] at one instant instead, which collapses at damped resonances (its unexplained dip, section 6.3.1).".to_string());
    if !v.rig_modes.is_empty() {
        let rpm: Vec<String> = v
            .rig_modes
            .iter()
            .map(|m| format!("{:.1} rpm", m.rpm))
            .collect();
        notes.push(format!(
            "Below {:.0} rpm the rig itself turns on the slips' stiffness ({}); these rig modes are left out of the string's modes.",
            crate::mechanics::vibration::analysis::RIG_MODE_RPM,
            rpm.join(", ")
        ));
    }
    if !v.min_rpm.within_rpm_range {
        notes.push(format!(
            "The minimum speed for T1 lies outside the analysed range {:.0}–{:.0} rpm: its resonance was not checked.",
            v.rpm_min, v.rpm_max
        ));
    }
    notes
}

/// Where the thesis prints a number.
pub fn thesis_source(s: crate::results::validation::ThesisSource) -> &'static str {
    use crate::results::validation::ThesisSource as S;
    match s {
        S::Table2 => "Table 2",
        S::Eq5_17 => "eq. 5.17",
        S::Eq5_21 => "eq. 5.21",
        S::Table5 => "Table 5",
        S::AppendixK => "appendix K",
        S::Eqs5_31To5_33 => "eqs. 5.31–5.33",
        S::Fig5 => "Fig. 5",
    }
}

/// What a verification row compares, in words.
pub fn validation_quantity(q: crate::results::validation::Quantity) -> &'static str {
    use crate::results::validation::Quantity as V;
    match q {
        V::AxialTension => "axial tension",
        V::Torque => "torque",
        V::NormalForceAbove => "normal force above",
        V::NormalForceBelow => "normal force below",
        V::TotalDrag => "total drag μ·Σ|N|",
        V::AxialStiffness => "axial stiffness k",
        V::CriticalDisplacement => "x_crit",
        V::SurfaceTorque => "surface torque",
        V::CriticalDisplacementTorqueMethod => "x_crit from the torque",
        V::T1 => "T1",
        V::T2 => "T2",
        V::Twist => "twist",
        V::Rpm1 => "RPM1",
        V::Rpm2 => "RPM2",
        V::DragReductionAt100Rpm => "drag removed at 100 rpm",
    }
}

/// Where in the thesis a verification row's number stands: its point or string length.
pub fn validation_at(row: &crate::results::validation::ValidationRow) -> String {
    match (&row.point, row.length_ft) {
        (Some(p), _) => point_label(p),
        (None, Some(ft)) => format!("{} ft", super::units::sig3(ft)),
        (None, None) => String::new(),
    }
}

/// A thesis error and what this program does instead.
#[derive(Clone, Debug, PartialEq)]
pub struct Correction {
    pub topic: &'static str,
    /// where in the thesis
    pub location: &'static str,
    pub thesis: String,
    pub product: String,
}

/// The thesis errors this program corrects, with the numbers of `c` (the embedded base
/// case).
pub fn corrections(
    c: &crate::results::validation::Corrections,
    units: UnitSystem,
) -> Vec<Correction> {
    let fix = |topic, location, thesis: &str, product: &str| Correction {
        topic,
        location,
        thesis: thesis.to_string(),
        product: product.to_string(),
    };
    let mut list = Vec::new();
    if let (Some(grid), Some(exact)) = (c.t1_grid_8000ft_s, c.t1_exact_8000ft_s) {
        list.push(Correction {
            topic: "Grid-search windows",
            location: "appendix H, Table 5",
            thesis: format!("T1 and T2 found on a 0.05 s grid with ±0.1 m / ±0.05 m tolerances: T1 = {grid:.2} s at 8,000 ft."),
            product: format!(
                "Closed-form windows by default: T1 = {exact:.3} s at 8,000 ft ({:+.0} % in the thesis); the grid search stays available as windows: ThesisGrid.",
                (grid / exact - 1.0) * 100.0
            ),
        });
    }
    let rpm: Vec<String> = c
        .rpm1_exact_by_length
        .iter()
        .map(|(_, r)| r.map_or("none".to_string(), |r| format!("{r:.0}")))
        .collect();
    let lengths: Vec<String> = c
        .rpm1_exact_by_length
        .iter()
        .map(|(ft, _)| format!("{:.0}", ft / 1000.0))
        .collect();
    list.push(Correction {
        topic: "False RPM maximum near 10,000 ft",
        location: "section 5.3.3, Figs. 20–22",
        thesis: "The required RPM peaks near 10,000 ft, \"the reason for this is not yet understood\".".into(),
        product: format!(
            "An artefact of the grid search's bias on short strings: with exact windows RPM1 falls with length ({} rpm at {} kft).",
            rpm.join(", "),
            lengths.join(", ")
        ),
    });
    list.push(fix(
        "T1 at 22,000 ft",
        "Table 5 against appendices J and K",
        "Table 5 prints \"No upper limit\" for T1 at 22,000 ft while appendices J and K compute RPM1 there with T1 = 5.35 s.",
        "x_crit ≥ 2A at 22,000 ft: no axial slip, so no T1 and no speed requirement (JSON null, \"none required\").",
    ));
    list.push(fix(
        "Radius of curvature",
        "Table 1, appendix F",
        "ROC = 860 m beside a build rate of 2 deg/30 m (which is ROC = 859.4 m).",
        "The build rate is used throughout (end of build at 2200.0 m instead of 2200.8 m).",
    ));
    list.push(fix(
        "RPM2 formula",
        "eq. 5.33",
        "RPM2 is printed with 60/T1 while the number uses T2 = 5.00 s.",
        "RPM2 = f·(θ/2π)·60/T2.",
    ));
    list.push(fix(
        "Damped-response dip",
        "section 6.3.1, appendix L",
        "The damped frequency response dips at resonance, which the thesis could not explain: its script evaluates Re[θ(x)·e^{iωt*}] at the one instant the bit peaks, missing the response that lags by 90 deg.",
        "The response is the envelope, the largest |θ(x)|/θ₀ over the string.",
    ));
    list.push(fix(
        "Parenthesis in b1",
        "appendix L, eq. 6.55",
        "atan(r)·tan(…) where eq. 6.55 has atan(r·tan(…)).",
        "The boundary conditions are solved as one complex linear system, no chain of arctangents.",
    ));
    list.push(fix(
        "Mixed units in the vibration scripts",
        "appendices L and M",
        "in⁴ and psi mixed with ft-based lengths and damping, which scales the damping term by 1/144.",
        "SI throughout, with the damping factors converted explicitly.",
    ));
    list.push(fix(
        "Hz that are per-minute counts",
        "section 6.2.2",
        "\"The 1st mode of resonance is 22.75 Hz which corresponds to a rotary speed of 91 RPM\": 22.75 is a count per minute, not Hz.",
        "Frequencies in Hz, speeds in rpm at the excitation ratio f_e (eq. 6.62).",
    ));
    list.push(fix(
        "Rig inertia",
        "section 6.3.2 against appendices L and M",
        "The rig's mass moment of inertia estimated in section 6.3.2 differs about 4 times from the value the scripts use (M = 5e9/32.1741 lb·ft·s²).",
        "The inertia is a study input (vibration.top_inertia), shown in the report.",
    ));
    if let Some(comp) = &c.lowering_compression {
        list.push(Correction {
            topic: "Compression when lowering",
            location: "section 4.2, Fig. 9",
            thesis: "Only the hoisting case is shown; at an 80 deg sail cos 80° < 0.18·sin 80°, so the lowering case puts the tangent in compression.".into(),
            product: format!(
                "Reported: lowering compresses the string between {} and {} MD, down to {}.",
                show(comp.shallowest_md_m, Q::Length, units),
                show(comp.deepest_md_m, Q::Length, units),
                show(comp.min_tension_n, Q::Force, units)
            ),
        });
    }
    list
}

/// The concepts that turn the string one way, for prose.
pub fn pattern_concepts(names: &[String]) -> String {
    match names.len() {
        0 => "today's practice".into(),
        1 => names[0].clone(),
        _ => format!(
            "{} and {}",
            names[..names.len() - 1].join(", "),
            names[names.len() - 1]
        ),
    }
}

/// A signed pressure ("+12.3 bar", "−4.5 bar").
fn signed_pressure(v: f64, units: UnitSystem) -> String {
    let s = show(v.abs(), Q::Pressure, units);
    if v < 0.0 {
        format!("−{s}")
    } else {
        format!("+{s}")
    }
}

/// A surge-and-swab finding as a sentence.
pub fn hydraulics_finding(f: &HydraulicsFinding, units: UnitSystem) -> String {
    match f {
        HydraulicsFinding::StaticOutsideWindow {
            static_bhp_pa,
            pore_pa,
            fracture_pa,
        } => format!(
            "The mud column alone puts {} on the bottom of the hole, outside the window from the pore pressure {} to the fracture pressure {}: the well is not balanced before the string moves.",
            show(*static_bhp_pa, Q::Pressure, units),
            show(*pore_pa, Q::Pressure, units),
            show(*fracture_pa, Q::Pressure, units)
        ),
        HydraulicsFinding::LeavesWindow {
            pattern,
            concepts,
            surge_margin_pa,
            swab_margin_pa,
        } => {
            let side = match (*surge_margin_pa <= 0.0, *swab_margin_pa <= 0.0) {
                (true, true) => format!(
                    "above the fracture pressure by {} and below the pore pressure by {}",
                    show(-surge_margin_pa, Q::Pressure, units),
                    show(-swab_margin_pa, Q::Pressure, units)
                ),
                (true, false) => format!(
                    "above the fracture pressure by {} (surge: losses, then a kick)",
                    show(-surge_margin_pa, Q::Pressure, units)
                ),
                _ => format!(
                    "below the pore pressure by {} (swab: an influx)",
                    show(-swab_margin_pa, Q::Pressure, units)
                ),
            };
            format!(
                "With {} ({}) the bottom-hole pressure goes {side}.",
                pattern_phrase(pattern),
                pattern_concepts(concepts)
            )
        }
        HydraulicsFinding::SteadyLeavesWindow {
            pipe_end,
            surge_margin_pa,
            swab_margin_pa,
        } => format!(
            "The steady estimate at the peak heave speed ({}) leaves the window: surge margin {}, swab margin {}.",
            pipe_end_label(*pipe_end),
            signed_pressure(*surge_margin_pa, units),
            signed_pressure(*swab_margin_pa, units)
        ),
        HydraulicsFinding::TransientBelowSteady {
            steady_range_pa,
            transient_range_pa,
            round_trip_s,
            heave_period_s,
        } => format!(
            "Over a connection the bottom-hole pressure swings by {} without rotation, against {} between the steady swab and surge at the peak heave speed: the mud is compressible, and a pressure wave takes {round_trip_s:.1} s to run to the bit and back, {:.0} % of the {heave_period_s:.0} s heave period, so the column never reaches the steady state the textbook surge formula assumes.",
            show(*transient_range_pa, Q::Pressure, units),
            show(*steady_range_pa, Q::Pressure, units),
            100.0 * round_trip_s / heave_period_s
        ),
        HydraulicsFinding::Turbulent {
            pipe_end,
            from_md_m,
            to_md_m,
            reynolds_number,
        } => format!(
            "At the peak heave speed ({}) the annular flow is turbulent from {} to {} (Reynolds number {reynolds_number:.0}): the turbulent law sets the gradient there.",
            pipe_end_label(*pipe_end),
            show(*from_md_m, Q::Length, units),
            show(*to_md_m, Q::Length, units)
        ),
        HydraulicsFinding::RotationChangesRange {
            pattern,
            concepts,
            range_pa,
            no_rotation_range_pa,
        } => {
            let change = no_rotation_range_pa - range_pa;
            let verb = if change >= 0.0 { "narrows" } else { "widens" };
            format!(
                "{} ({}) {verb} the bottom-hole pressure range from {} without rotation to {}, by {}.",
                capitalise(&pattern_phrase(pattern)),
                pattern_concepts(concepts),
                show(*no_rotation_range_pa, Q::Pressure, units),
                show(*range_pa, Q::Pressure, units),
                show(change.abs(), Q::Pressure, units)
            )
        }
        HydraulicsFinding::RigidPipeDriver => "The transient followed a rigid string at the rig floor's heave speed, so the rotation patterns give the same bottom-hole pressure here; what rotation buys shows once the connection simulator's node velocities, with their stick phases and sudden slips, drive it.".into(),
        HydraulicsFinding::OpenEndUnavailable { reason } => {
            format!("No open-end estimate: {reason}.")
        }
    }
}

/// A rotation pattern inside a sentence ("no rotation", "a stop of 1.0 s at mean sea level").
pub fn pattern_phrase(p: &RotationPattern) -> String {
    match p {
        RotationPattern::Stop { .. } => format!("a {}", pattern_label(p)),
        _ => pattern_label(p),
    }
}

fn capitalise(s: &str) -> String {
    let mut c = s.chars();
    match c.next() {
        Some(f) => f.to_uppercase().collect::<String>() + c.as_str(),
        None => String::new(),
    }
}

/// A field the study left out, as a sentence with the value used.
pub fn hydraulics_default(d: &HydraulicsDefault, h: &Hydraulics, units: UnitSystem) -> String {
    use crate::domain::hydraulics::{
        DEFAULT_FRACTURE_MARGIN_KG_M3, DEFAULT_HOLE_CLEARANCE_M, DEFAULT_SWAB_MARGIN_KG_M3,
    };
    match d {
        HydraulicsDefault::Hole {
            largest_contact_od_m,
        } => {
            let (d, to) = h
                .hole
                .last()
                .map_or((f64::NAN, f64::NAN), |x| (x.diameter_m, x.to_md_m));
            format!(
                "Hole: one {} interval from the surface to {}, the smallest standard bit size at least {} larger than the string's largest contact diameter ({}), as the thesis's base case pairs 7 in collars and tool joints with an 8.5 in hole; no casing or riser is modelled above it, whose wider annulus would lower the surge.",
                show(d, Q::Diameter, units),
                show(to, Q::Length, units),
                show(DEFAULT_HOLE_CLEARANCE_M, Q::Diameter, units),
                show(*largest_contact_od_m, Q::Diameter, units)
            )
        }
        HydraulicsDefault::MudDensity => format!(
            "Mud density: the study's own mud, {} (the one its torque and drag use).",
            show(h.mud_density_kg_m3, Q::Density, units)
        ),
        HydraulicsDefault::PlasticViscosity => format!(
            "Plastic viscosity: {}, typical of oil- and synthetic-based muds (15–35 cP, Rigzone).",
            show(h.plastic_viscosity_pa_s, Q::Viscosity, units)
        ),
        HydraulicsDefault::YieldPoint => format!(
            "Yield point: {:.1} lbf/100 ft² ({:.2} Pa), typical of oil- and synthetic-based muds (10–25 lbf/100 ft², Rigzone).",
            h.yield_point_pa / crate::units::PA_PER_LBF_PER_100FT2,
            h.yield_point_pa
        ),
        HydraulicsDefault::BulkModulus => format!(
            "Compressibility: bulk modulus {} (speed of sound {:.0} m/s), an 80/20 oil-based mud weighted with barite by Turri's (2003) mixture rule; the hole and the pipe are taken as rigid.",
            show(h.bulk_modulus_pa, Q::Modulus, units),
            h.wave_speed_m_s()
        ),
        HydraulicsDefault::PipeEnd => {
            "Pipe end: closed, a float valve in the string (the larger surge of the two).".into()
        }
        HydraulicsDefault::PorePressure => format!(
            "Pore pressure: {} at the bit, the mud weight less {} (the swab criterion of casing-seat design, Ghalambor & Guo 2005) — a placeholder for the well's own.",
            show(h.pore_pressure_pa_at_bit, Q::Pressure, units),
            show(DEFAULT_SWAB_MARGIN_KG_M3, Q::Density, UnitSystem::Oilfield)
        ),
        HydraulicsDefault::FracturePressure => format!(
            "Fracture pressure: {} at the bit, the mud weight plus {} (surge criterion 0.3 ppg and safety factor 0.2 ppg, Ghalambor & Guo 2005) — a placeholder for the well's own.",
            show(h.fracture_pressure_pa_at_bit, Q::Pressure, units),
            show(DEFAULT_FRACTURE_MARGIN_KG_M3, Q::Density, UnitSystem::Oilfield)
        ),
        HydraulicsDefault::BackPressure => {
            "Back pressure: none, the returns open during the connection.".into()
        }
    }
}

/// Every assumption of the surge-and-swab numbers in words: the model's, then the fields
/// the study left out.
pub fn hydraulics_assumptions(r: &HydraulicsResult, units: UnitSystem) -> Vec<String> {
    let h = &r.settings.hydraulics;
    let rheology = match h.power_law {
        Some(p) => format!(
            "a power-law mud (n = {:.2}, K = {:.3} Pa·sⁿ)",
            p.n, p.k_pa_sn
        ),
        None => "a Bingham-plastic mud".into(),
    };
    let mut out = vec![
        format!(
            "Steady surge and swab: the annulus as a slot with {rheology} (Bourgoyne et al. 1986, eq. 4.77c; a turbulent law where the Reynolds number passes the Hedström-number limit), the mud dragged along by Burkhardt's (1961) clinging constant from the laminar concentric-annulus solution, summed over the annular intervals; the pipe at the peak heave speed π·H/T = {}.",
            show(r.peak_heave_speed_m_s, Q::Velocity, units)
        ),
        "Open end: the displaced mud splits between the bore and the annulus so that both lose the same pressure; the bit nozzles are left out.".into(),
        format!(
            "Transient: the annulus as 1-D compressible flow by the method of characteristics (Wylie & Streeter; Lubinski et al. 1977) on cells of {}, the mud at rest when the connection starts; the pressure wave travels at {:.0} m/s, {:.1} s from the surface to the bit and back.",
            show(r.settings.cell_length_m, Q::Length, units),
            r.wave_speed_m_s,
            r.round_trip_s
        ),
        format!(
            "The connection: {:.0} s of the study's {:.1} m / {:.0} s heave ({} heave periods), the first {:.0} s left out as start-up; the pipe motion is {}.",
            r.duration_s,
            r.heave_height_m,
            r.heave_period_s,
            (r.duration_s / r.heave_period_s).round(),
            r.statistics_from_s,
            velocity_driver(r.driver)
        ),
        "Tool joints are not separate restrictions: the annulus of each interval lies between the hole and the pipe body; the contact diameter only has to fit the hole.".into(),
        format!(
            "Bottom-hole pressure = back pressure + ρ·g·TVD + the surge or swab; TVD of the bit {}; the sharpest rate of change is taken over 0.1 s.",
            show(r.tvd_at_bit_m, Q::Length, units)
        ),
        "The connection starts from rest at a crest, so the pipe first moves down: the mud's yield stress holds part of that first surge in the column, and the swings sit above the static pressure for many heave periods (on the base case 20 periods move them by 2 bar); their range hardly changes.".into(),
    ];
    out.extend(
        r.settings
            .defaults
            .iter()
            .map(|d| hydraulics_default(d, h, units)),
    );
    out
}

/// The steady answer of one pipe end in a sentence.
pub fn steady_sentence(s: &SteadyResult, units: UnitSystem) -> String {
    let laminar = s
        .intervals
        .iter()
        .all(|i| i.regime == crate::hydraulics::laws::Regime::Laminar);
    format!(
        "{}, pipe at {}: the mud pushes {} onto the bit as the pipe moves down (surge) and pulls {} off it as it moves up (swab), summed over {} annular interval{}{}.",
        capitalise(pipe_end_label(s.pipe_end)),
        show(s.pipe_speed_m_s.abs(), Q::Velocity, units),
        show(s.surge_pressure_pa, Q::Pressure, units),
        show(-s.swab_pressure_pa, Q::Pressure, units),
        s.intervals.len(),
        if s.intervals.len() == 1 { "" } else { "s" },
        if laminar { ", all laminar" } else { "" }
    )
}

/// One pattern's connection in a sentence.
pub fn pattern_bhp_sentence(p: &PatternBhp, units: UnitSystem) -> String {
    let m = &p.margins;
    let verdict = if m.inside_window {
        "inside the window"
    } else {
        "OUTSIDE the window"
    };
    let rate = m
        .max_rate_pa_per_s
        .map(|r| format!(", changing by up to {}", show(r, Q::PressureRate, units)))
        .unwrap_or_default();
    format!(
        "{} ({}): the bottom-hole pressure runs from {} to {} (range {}{rate}); margin {} to the fracture and {} to the pore pressure — {verdict}.",
        capitalise(&pattern_phrase(&p.pattern)),
        pattern_concepts(&p.concepts),
        show(m.bhp_min_pa, Q::Pressure, units),
        show(m.bhp_max_pa, Q::Pressure, units),
        show(m.bhp_range_pa, Q::Pressure, units),
        signed_pressure(m.surge_margin_pa, units),
        signed_pressure(m.swab_margin_pa, units)
    )
}

/// The chapter's answer in one sentence: which concepts keep the bottom-hole pressure inside
/// the window over a connection.
pub fn surge_answer(r: &HydraulicsResult, units: UnitSystem) -> String {
    let window = format!(
        "between the pore pressure {} and the fracture pressure {}",
        prose(r.pore_pressure_pa, Q::Pressure, units),
        prose(r.fracture_pressure_pa, Q::Pressure, units)
    );
    let inside: Vec<&PatternBhp> = r
        .patterns
        .iter()
        .filter(|p| p.margins.inside_window)
        .collect();
    if inside.len() == r.patterns.len() {
        let widest = r
            .patterns
            .iter()
            .map(|p| p.margins.bhp_range_pa)
            .fold(0.0, f64::max);
        format!(
            "Every rotation pattern keeps the bottom-hole pressure {window}; it swings by at most {} over a connection.",
            prose(widest, Q::Pressure, units)
        )
    } else if inside.is_empty() {
        format!(
            "No rotation pattern keeps the bottom-hole pressure {window} over a connection: the heave alone is too much for this window, whatever the tool."
        )
    } else {
        let names: Vec<String> = inside
            .iter()
            .map(|p| {
                format!(
                    "{} ({})",
                    pattern_phrase(&p.pattern),
                    pattern_concepts(&p.concepts)
                )
            })
            .collect();
        format!(
            "Only {} keep{} the bottom-hole pressure {window} over a connection.",
            names.join(" and "),
            if names.len() == 1 { "s" } else { "" }
        )
    }
}

/// This study's numbers beside the thesis's "up to 30 bar" for a 3.5 m heave.
pub fn thesis_surge_comparison(r: &HydraulicsResult, units: UnitSystem) -> String {
    let steady = r
        .steady_for_study()
        .map(|s| show(s.surge_pressure_pa, Q::Pressure, units))
        .unwrap_or_else(|| "–".into());
    let transient = r
        .patterns
        .iter()
        .find(|p| p.pattern == RotationPattern::NoRotation)
        .map(|p| {
            format!(
                "{} to {} about the static pressure",
                signed_pressure(p.margins.bhp_min_pa - r.static_bhp_pa, units),
                signed_pressure(p.margins.bhp_max_pa - r.static_bhp_pa, units)
            )
        })
        .unwrap_or_else(|| "–".into());
    let same_heave = (r.heave_height_m - THESIS_SURGE_HEAVE_M).abs() < 1e-9;
    let heave = if same_heave {
        format!("the same {:.1} m heave", r.heave_height_m)
    } else {
        format!(
            "this study's {:.1} m heave (the surge grows with the heave speed; set heave.height to 3.5 m to compare like with like)",
            r.heave_height_m
        )
    };
    let below = r
        .findings
        .iter()
        .any(|f| matches!(f, HydraulicsFinding::TransientBelowSteady { .. }));
    let why = if below {
        format!(
            "The steady formula overstates a heave-driven surge in a long well: the pressure wave needs {:.1} s to reach the bit and come back, and the heave turns before the column has settled.",
            r.round_trip_s
        )
    } else {
        match r.driver {
            VelocityDriver::Simulator => format!(
                "Here the transient swing is not below the steady range: the string's own motion in the slips (its stick phases and sudden slips) drives the mud as well as the heave, and the pressure wave's round trip to the bit takes {:.1} s of the {:.0} s heave period.",
                r.round_trip_s, r.heave_period_s
            ),
            VelocityDriver::RigidHeave => format!(
                "Here the transient swing is not below the steady range: the pressure wave's round trip to the bit takes only {:.1} s of the {:.0} s heave period, so the column follows the heave.",
                r.round_trip_s, r.heave_period_s
            ),
        }
    };
    format!(
        "The thesis cites up to {} of downhole pressure fluctuation for a 3.5 m North Sea heave (Wijning 2019, from Troll measurements). For {heave} with a {:.0} s period, the steady surge at the peak speed is {steady} and the transient bottom-hole pressure over a connection without rotation moves {transient}. {why} The measured figure belongs to other wells, muds and hole sizes.",
        show(THESIS_SURGE_PA, Q::Pressure, units),
        r.heave_period_s
    )
}

/// What the operability analysis assumed: the site, the vessel, the stay in slips, the
/// window, the basis — in words, for every output.
pub fn operability_setting(
    r: &crate::results::operability::OperabilityResult,
    units: UnitSystem,
) -> Vec<String> {
    use crate::domain::operability::{CriticalBasis, RaoSource};
    use crate::domain::sea::Rao;
    use crate::results::operability::SiteKind;
    let mut out = Vec::new();
    out.push(match r.site.kind {
        SiteKind::Kvitebjorn => format!(
            "Site: the Kvitebjørn field, northern North Sea — the joint Hs–Tp model of Johannessen & Nygaard (2000), all year, {} cells of 0.5 m × 1 s.",
            r.site.cells
        ),
        SiteKind::Scatter => format!(
            "Site: the scatter diagram {} ({} cells{}).",
            r.site.file.as_deref().unwrap_or(""),
            r.site.cells,
            if r.site.has_months { ", per month" } else { "" }
        ),
        SiteKind::Hindcast => format!(
            "Site: the hindcast {} ({:.0} hours, {} cells{}).",
            r.site.file.as_deref().unwrap_or(""),
            r.hours.unwrap_or(0.0),
            r.site.cells,
            if r.site.has_months { ", per month" } else { "" }
        ),
    });
    out.push(match (&r.rao.rao, r.rao.source) {
        (Rao::OneDof { natural_period_s, damping_ratio }, source) => format!(
            "Vessel: {} — a one-degree-of-freedom heave model, natural period {natural_period_s:.1} s, damping ratio {damping_ratio:.2} (a {:.1} m/m peak). An idealisation: it has no heave cancellation, so it over-predicts the response to short waves; give the rig's RAO table (operability.rao) for a real answer.",
            if source == RaoSource::DefaultSemi {
                "the default harsh-environment semi-submersible"
            } else {
                "the study's model"
            },
            1.0 / (2.0 * damping_ratio)
        ),
        (Rao::Table(points), _) => format!(
            "Vessel: the heave RAO table {} ({} periods from {:.1} to {:.1} s, linear between, constant beyond).",
            r.rao.file.as_deref().unwrap_or(""),
            points.len(),
            points.first().map_or(0.0, |p| p.0),
            points.last().map_or(0.0, |p| p.0)
        ),
    });
    out.push(format!(
        "Each connection keeps the string in slips for {:.0} s (an assumption); the design heave is the most probable largest amplitude of the heave cycles in that time. A trip needs a window of {:.0} h of operable sea (an assumption).",
        r.time_in_slips_s, r.window_h
    ));
    out.push(match r.basis {
        CriticalBasis::Lumped => format!(
            "The BHA slips when twice the design amplitude exceeds x_crit = {} (eq. 5.17, all drag lumped at the bit, the thesis's basis); with the drag spread along the string x_crit is {}.",
            show(r.critical_displacement_m, Q::Displacement, units),
            show(r.critical_displacement_other_basis_m, Q::Displacement, units)
        ),
        CriticalBasis::Distributed => format!(
            "The BHA slips when twice the design amplitude exceeds x_crit = {} (the drag spread along the string); the thesis's lumped eq. 5.17 gives {}.",
            show(r.critical_displacement_m, Q::Displacement, units),
            show(r.critical_displacement_other_basis_m, Q::Displacement, units)
        ),
    });
    out
}

/// The speed that makes `share` of the year operable, from the curve [rpm].
pub fn rpm_for_share(
    r: &crate::results::operability::OperabilityResult,
    share: f64,
) -> Option<f64> {
    r.operability_vs_rpm
        .iter()
        .find(|p| p.operability >= share)
        .map(|p| p.rpm)
}

/// The operability analysis's findings in sentences.
pub fn operability_findings(
    r: &crate::results::operability::OperabilityResult,
    units: UnitSystem,
) -> Vec<String> {
    let mut out = Vec::new();
    match rpm_for_share(r, 0.95) {
        _ if r.no_rotation_operability >= 0.95 => out.push(format!(
            "Without rotation the string already connects without axial stick-slip in {:.1} % of the year's sea states: no rotary speed is needed to reach 95 %.",
            100.0 * r.no_rotation_operability
        )),
        Some(rpm) => out.push(format!(
            "A tool that turns the string at {rpm:.0} rpm connects without axial stick-slip in {:.1} % of the year's sea states, the slowest speed that reaches 95 %.",
            100.0
                * r.operability_vs_rpm
                    .iter()
                    .find(|p| p.rpm == rpm)
                    .map_or(0.95, |p| p.operability)
        )),
        None => out.push(format!(
            "No rotary speed up to {:.0} rpm makes 95 % of the year operable.",
            r.operability_vs_rpm.last().map_or(0.0, |p| p.rpm)
        )),
    }
    for c in &r.concepts {
        if !c.failing_sea_independent_checks.is_empty() {
            let fails: Vec<&str> = c
                .failing_sea_independent_checks
                .iter()
                .map(|k| check_label(*k))
                .collect();
            out.push(format!(
                "{} fails {} whatever the sea: it is operable only where no rotation is needed.",
                c.name,
                fails.join(", ")
            ));
        }
        if let (Some(h), Some(usd)) = (c.wait_saved_h_per_well, c.wait_saved_usd_per_well) {
            out.push(format!(
                "{} saves {h:.1} h of waiting on weather per well ({} trips), worth {} at the rig rate.",
                c.name,
                r.trips_per_well,
                show(usd, Q::Usd, units)
            ));
        }
    }
    for s in r.spot_checks.iter().filter(|s| !s.agrees) {
        out.push(format!(
            "The simulator disagrees with the quasi-static criterion for {} at Hs {:.2} m, Tp {:.1} s: the criterion calls the sea state {}, and {:.0} % of {} simulated connections slip. A finding, not noise: the criterion lumps the drag at the bit and takes one design cycle.",
            s.concept,
            s.hs_m,
            s.tp_s,
            if s.operable { "operable" } else { "not operable" },
            100.0 * s.connections_with_slip,
            s.connections
        ));
    }
    if let Some(skipped) = &r.spot_check_skipped {
        use crate::results::operability::SpotCheckSkipped;
        out.push(match skipped {
            SpotCheckSkipped::Off => {
                "No time-domain spot check (operability.spot_check_connections: 0).".into()
            }
            SpotCheckSkipped::SimulatorFailed { reason } => {
                format!("The time-domain spot check could not run: {reason}")
            }
        });
    }
    out
}

/// The name of an input the sensitivity study varies, and how its values are shown.
pub fn sensitivity_input(i: crate::results::sensitivity::Input) -> (&'static str, Q) {
    use crate::results::sensitivity::Input;
    match i {
        Input::Friction => ("friction factor μ", Q::Ratio),
        Input::RestoreFraction => ("restored share of twist f", Q::Ratio),
        Input::TorqueBasis => ("torque basis", Q::Ratio),
        Input::HeaveHeight => ("heave height", Q::Displacement),
        Input::HeavePeriod => ("heave period", Q::Time),
        Input::BitDepth => ("bit depth", Q::Length),
        Input::StandLength => ("stand length", Q::Length),
    }
}

/// One end of an input's range as the reader reads it; the torque basis is a choice, not a
/// number.
pub fn sensitivity_value(
    i: crate::results::sensitivity::Input,
    v: f64,
    units: UnitSystem,
) -> String {
    use crate::results::sensitivity::Input;
    match i {
        Input::TorqueBasis if v < 0.5 => "off-bottom rotation".into(),
        Input::TorqueBasis => "hoisting".into(),
        Input::Friction | Input::RestoreFraction => format!("{v:.2}"),
        _ => amount(v, sensitivity_input(i).1, units),
    }
}

/// Month names for the monthly tables (the command line's and the report's), January first.
pub const MONTHS: [&str; 12] = [
    "Jan", "Feb", "Mar", "Apr", "May", "Jun", "Jul", "Aug", "Sep", "Oct", "Nov", "Dec",
];
