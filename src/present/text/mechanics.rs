//! The mechanics core in words: points of the string, windows, findings, the sweep against
//! eq. 5.30, the well and the torsional vibration model.

use crate::mechanics::heave::WindowRegime;
use crate::mechanics::{MechanicsFinding, MechanicsResult, PointLabel};
use crate::present::units::{show, Quantity as Q, UnitSystem};
use crate::results::sweep::{at as sweep_at, RpmSweep};
use crate::results::{KeyId, Window};

use super::{pattern_label, pattern_name};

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
