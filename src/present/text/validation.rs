//! The thesis's numbers beside this program's: where the thesis prints them, what a row
//! compares, and the thesis errors this program corrects.

use crate::present::units::{show, Quantity as Q, UnitSystem};

use super::point_label;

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
        (None, Some(ft)) => format!("{} ft", crate::present::units::sig3(ft)),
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
