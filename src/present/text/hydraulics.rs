//! Surge and swab in the slips (`stickslip surge`, the report's hydraulics chapter) in words.

use crate::domain::hydraulics::{HydraulicsDefault, PipeEnd};
use crate::hydraulics::steady::SteadyResult;
use crate::hydraulics::Hydraulics;
use crate::present::units::{prose, show, Quantity as Q, UnitSystem};
use crate::results::hydraulics::{HydraulicsFinding, HydraulicsResult, PatternBhp, VelocityDriver};
use crate::results::RotationPattern;

use super::{pattern_concepts, pattern_phrase};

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
