//! `stickslip surge`: surge and swab with the string in the slips — the steady answer per
//! annular interval at the peak heave speed, and the bottom-hole pressure over a connection
//! per rotation pattern against the pore and fracture pressures.

use std::fmt::Write as _;

use clap::Args;

use super::output::Table;
use super::{emit, emitln, to_json, CliError, StudyArgs, UnitSystem};
use crate::hydraulics::laws::Regime;
use crate::input::Loaded;
use crate::present::units::{fixed, pair, show};
use crate::present::{text, Quantity as Q};
use crate::results::hydraulics::{self, HydraulicsResult};

#[derive(Args, Debug)]
pub struct SurgeArgs {
    #[command(flatten)]
    pub study: StudyArgs,
    /// Print every number as one JSON object (SI units).
    #[arg(long)]
    pub json: bool,
}

/// `stickslip surge`.
pub fn run_surge(a: &SurgeArgs, units: UnitSystem) -> Result<(), CliError> {
    let loaded = a.study.load_reading(crate::input::Reads::WELL)?;
    let study = &loaded.study;
    let mech = crate::mechanics::analyse(study)?;
    let groups = crate::concepts::pattern_groups(&crate::concepts::patterns(&study.concepts));
    let r = hydraulics::hydraulics(study, mech.windows.t1.min_rpm, &groups)
        .map_err(|e| CliError::Study(e.to_string()))?;
    if a.json {
        return emitln(&to_json(&r)?);
    }
    emit(&render_surge(&loaded, &r, units))
}

/// The human output of `stickslip surge`.
pub fn render_surge(loaded: &Loaded, r: &HydraulicsResult, units: UnitSystem) -> String {
    let h = &r.settings.hydraulics;
    let mut out = format!(
        "{} — surge and swab in the slips\n({})\n\n",
        loaded.study.name, loaded.origin
    );
    let hole: Vec<String> = h
        .hole
        .iter()
        .map(|i| {
            format!(
                "{} to {}",
                show(i.diameter_m, Q::Diameter, units),
                show(i.to_md_m, Q::Length, units)
            )
        })
        .collect();
    let rheology = match h.power_law {
        Some(p) => format!("power law n = {:.2}, K = {:.3} Pa·sⁿ", p.n, p.k_pa_sn),
        None => format!(
            "PV {}, YP {:.1} lbf/100ft²",
            show(h.plastic_viscosity_pa_s, Q::Viscosity, units),
            h.yield_point_pa / crate::units::PA_PER_LBF_PER_100FT2
        ),
    };
    let _ = writeln!(
        out,
        "Hole {}; mud {}, {rheology}; {}; speed of sound {:.0} m/s.",
        hole.join(", "),
        pair(h.mud_density_kg_m3, Q::Density, units),
        text::pipe_end_label(h.pipe_end),
        r.wave_speed_m_s
    );
    let _ = writeln!(
        out,
        "At the bit ({} MD, {} TVD): static BHP {} (back pressure {}); pore pressure {}, fracture pressure {}.\n",
        show(r.bit_md_m, Q::Length, units),
        show(r.tvd_at_bit_m, Q::Length, units),
        pair(r.static_bhp_pa, Q::Pressure, units),
        show(h.back_pressure_pa, Q::Pressure, units),
        pair(r.pore_pressure_pa, Q::Pressure, units),
        pair(r.fracture_pressure_pa, Q::Pressure, units)
    );

    let _ = writeln!(
        out,
        "Steady surge and swab at the peak heave speed π·H/T = {} of the {:.1} m / {:.0} s heave:",
        pair(r.peak_heave_speed_m_s, Q::Velocity, units),
        r.heave_height_m,
        r.heave_period_s
    );
    let mut t = Table::new([
        "pipe end", "from", "to", "hole", "pipe OD", "K_c", "v_a", "Re", "regime", "gradient", "Δp",
    ]);
    for s in &r.steady {
        let end = match s.pipe_end {
            crate::hydraulics::PipeEnd::Closed => "closed",
            crate::hydraulics::PipeEnd::Open => "open",
        };
        for i in &s.intervals {
            t.row([
                end.to_string(),
                show(i.from_md_m, Q::Length, units),
                show(i.to_md_m, Q::Length, units),
                show(i.hole_diameter_m, Q::Diameter, units),
                show(i.pipe_od_m, Q::Diameter, units),
                fixed(i.clinging_constant, 3),
                show(i.annular_velocity_m_s, Q::Velocity, units),
                format!("{:.0}", i.reynolds_number),
                match i.regime {
                    Regime::Laminar => "laminar".into(),
                    Regime::Turbulent => "turbulent".into(),
                },
                show(i.gradient_pa_per_m, Q::PressureGradient, units),
                show(
                    i.gradient_pa_per_m * (i.to_md_m - i.from_md_m),
                    Q::Pressure,
                    units,
                ),
            ]);
        }
    }
    out.push_str(&t.render());
    for s in &r.steady {
        let _ = writeln!(out, "{}", text::steady_sentence(s, units));
    }
    out.push('\n');

    let cells = r
        .patterns
        .first()
        .map(|p| {
            format!(
                "{} cells of {}",
                p.cells,
                show(p.cell_length_m, Q::Length, units)
            )
        })
        .unwrap_or_default();
    let _ = writeln!(
        out,
        "Bottom-hole pressure over a connection ({:.0} s, statistics from {:.0} s; transient, {cells}; driven by {}):",
        r.duration_s,
        r.statistics_from_s,
        text::velocity_driver(r.driver)
    );
    let mut t = Table::new([
        "pattern",
        "concepts",
        "rpm",
        "BHP min",
        "BHP max",
        "range",
        "max rate",
        "surge margin",
        "swab margin",
        "window",
    ]);
    for p in &r.patterns {
        let m = &p.margins;
        t.row([
            text::pattern_label(&p.pattern),
            text::pattern_concepts(&p.concepts),
            format!("{:.0}", p.surface_rpm),
            show(m.bhp_min_pa, Q::Pressure, units),
            show(m.bhp_max_pa, Q::Pressure, units),
            show(m.bhp_range_pa, Q::Pressure, units),
            m.max_rate_pa_per_s
                .map(|v| show(v, Q::PressureRate, units))
                .unwrap_or_else(|| "–".into()),
            show(m.surge_margin_pa, Q::Pressure, units),
            show(m.swab_margin_pa, Q::Pressure, units),
            if m.inside_window {
                "inside".into()
            } else {
                "OUTSIDE".into()
            },
        ]);
    }
    for m in &r.steady_margins {
        let name = if m.name.ends_with("open_end") {
            "steady, open end"
        } else {
            "steady, closed end"
        };
        t.row([
            name.to_string(),
            "peak speed both ways".into(),
            "–".into(),
            show(m.bhp_min_pa, Q::Pressure, units),
            show(m.bhp_max_pa, Q::Pressure, units),
            show(m.bhp_range_pa, Q::Pressure, units),
            "–".into(),
            show(m.surge_margin_pa, Q::Pressure, units),
            show(m.swab_margin_pa, Q::Pressure, units),
            if m.inside_window {
                "inside".into()
            } else {
                "OUTSIDE".into()
            },
        ]);
    }
    out.push_str(&t.render());
    if let Some(s) = &r.skipped {
        let _ = writeln!(out, "Rotating patterns not run: {}.", text::skipped(s));
    }
    let _ = writeln!(out, "\n{}", text::surge_answer(r, units));

    if !r.findings.is_empty() {
        out.push_str("\nFindings:\n");
        for f in &r.findings {
            let _ = writeln!(out, "  - {}", text::hydraulics_finding(f, units));
        }
    }
    out.push_str("\nAssumptions:\n");
    for a in text::hydraulics_assumptions(r, units) {
        let _ = writeln!(out, "  - {a}");
    }
    let _ = writeln!(out, "\n{}", text::thesis_surge_comparison(r, units));
    out
}
