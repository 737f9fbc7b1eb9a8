//! The operability analysis in words: its setting and findings, and the month names of
//! the monthly tables.

use crate::present::units::{show, Quantity as Q, UnitSystem};

use super::check_label;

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

/// Month names for the monthly tables (the command line's and the report's), January first.
pub const MONTHS: [&str; 12] = [
    "Jan", "Feb", "Mar", "Apr", "May", "Jun", "Jul", "Aug", "Sep", "Oct", "Nov", "Dec",
];
