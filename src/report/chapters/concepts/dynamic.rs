//! The time-domain check of each rotation pattern at the minimum speed, the harm against no
//! rotation, and the RPM sweep against eq. 5.30.

use minijinja::{context, Value};
use serde::Serialize;

use crate::present::document::{c, num_col, text_col, Table};
use crate::present::text;
use crate::present::units::{self, Quantity as Q};
use crate::report::chapters::{Content, Context};
use crate::report::plot::{Axes, Legend, Line, Plot};
use crate::results::assessment::{Change, HarmVerdict};
use crate::results::sweep::{RpmSweep, SweepRow};
use crate::results::Skipped;

fn cases_table(cx: &Context) -> Table {
    let mut tb = Table::new(
        "dynamic-table",
        Vec::new(),
        vec![
            text_col("Rotation pattern"),
            num_col("Surface speed [rpm]"),
            num_col("Heave cycles"),
            num_col("Axial slips"),
            num_col("Slips per cycle"),
            num_col(cx.header("Largest BHA speed", Q::Velocity)),
            num_col(cx.header("Largest BHA acceleration", Q::Acceleration)),
            num_col("Largest slip energy [J]"),
            num_col("Bit stuck [%]"),
            num_col("Largest bit speed [rpm]"),
        ],
    );
    for case in &cx.result.dynamic.cases {
        tb.push(vec![
            c(text::pattern_name(&case.pattern, &case.concepts)),
            c(units::fixed(case.surface_rpm, 1)),
            c(units::fixed(case.heave_cycles, 1)),
            c(case.axial_slips.to_string()),
            c(units::fixed(case.slips_per_cycle, 2)),
            c(cx.number(case.max_bha_axial_velocity_m_s, Q::Velocity)),
            c(cx.number(case.max_bha_axial_acceleration_m_s2, Q::Acceleration)),
            c(units::sig3(case.max_slip_energy_j)),
            c(units::fixed(case.bit_stick_fraction * 100.0, 0)),
            c(units::fixed(case.max_bit_rpm, 0)),
        ]);
    }
    tb
}

/// The sweep's slips per heave cycle and largest BHA speed vs top-drive speed for each
/// rotation pattern, eq. 5.30's speeds as vertical lines. `peak_heave` is the rig's peak
/// heave speed Aω [m/s].
fn sweep_charts(sw: &RpmSweep, peak_heave: f64, ax: Axes) -> Result<(String, String), String> {
    let mut vlines = Vec::new();
    if let Some(q) = sw.quasi_static_min_rpm_t1 {
        vlines.push((q, format!("eq. 5.30, T1: {q:.0} rpm")));
    }
    if let Some(q) = sw.quasi_static_min_rpm_t2 {
        vlines.push((q, format!("eq. 5.30, T2: {q:.0} rpm")));
    }
    // one line per rotation pattern (the first solid, the others dashed) of `value` vs rpm
    let lines = |value: &dyn Fn(&SweepRow) -> f64| -> Vec<Line> {
        sw.patterns
            .iter()
            .enumerate()
            .map(|(k, p)| {
                let line = Line::new(
                    text::pattern_name(&p.pattern, &p.concepts),
                    p.points.iter().map(|r| (r.rpm, value(r))).collect(),
                    k,
                )
                .markers();
                if k > 0 {
                    line.dashed()
                } else {
                    line
                }
            })
            .collect()
    };
    let slips = Plot::new("Top-drive speed [rpm]", "Axial slips per heave cycle [-]")
        .lines(lines(&|r| r.slips_per_cycle))
        .vlines(vlines.clone())
        .hline(
            sw.quasi_static_slips_per_cycle,
            format!(
                " quasi-static, no rotation: {:.0}",
                sw.quasi_static_slips_per_cycle
            ),
        )
        .legend(Legend::MiddleRight);
    let velocity = Plot::new(
        "Top-drive speed [rpm]",
        ax.label("Largest BHA axial speed", Q::Velocity),
    )
    .lines(lines(&|r| ax.v(r.max_bha_axial_velocity_m_s, Q::Velocity)))
    .vlines(vlines)
    .hline(
        ax.v(peak_heave, Q::Velocity),
        format!(" peak heave speed {}", ax.show(peak_heave, Q::Velocity)),
    )
    .legend(Legend::LowerRight);
    Ok((slips.svg()?, velocity.svg()?))
}

/// One concept's harm against no rotation, in the words of the template.
#[derive(Serialize)]
struct Harm {
    name: String,
    verdict: HarmVerdict,
    slips: Change,
    peak_speed: Change,
    peak_acceleration: Change,
    slip_energy: Change,
    bhp_range: Option<Change>,
}

pub fn build(cx: &Context, content: &mut Content) -> Result<Value, String> {
    let r = cx.result;
    let d = &r.dynamic;
    if d.cases.is_empty() {
        content.absent("dynamic-table");
    } else {
        content.table(cases_table(cx));
    }
    let harm: Vec<Harm> = r
        .assessment
        .harm
        .concepts
        .iter()
        .map(|h| Harm {
            name: h.name.clone(),
            verdict: h.verdict,
            slips: h.slips,
            peak_speed: h.peak_speed,
            peak_acceleration: h.peak_acceleration,
            slip_energy: h.slip_energy,
            bhp_range: h.bhp_range,
        })
        .collect();
    let mut sweep = context! {};
    match &d.sweep {
        Some(sw) => {
            let (slips, velocity) =
                sweep_charts(sw, r.mechanics.peak_heave_velocity_m_s, cx.axes())?;
            content.chart("rpm-sweep-slips", Ok(Some(slips)))?;
            content.chart("rpm-sweep-velocity", Ok(Some(velocity)))?;
            let lowest: Vec<String> = sw
                .patterns
                .iter()
                .map(|p| {
                    format!(
                        "{} {}",
                        text::pattern_label(&p.pattern),
                        p.simulated_min_rpm
                            .map_or("above the sweep".into(), |v| format!("{v:.1} rpm"))
                    )
                })
                .collect();
            sweep = context! {
                sweep_findings => text::sweep_findings(sw, &r.mechanics),
                sweep_lowest => lowest,
                element_length => cx.decimals(sw.element_length_m, Q::Length),
                element_length_chart => cx.axes().show(sw.element_length_m, Q::Length),
            };
        }
        None => {
            content.chart("rpm-sweep-slips", Ok(None))?;
            content.chart("rpm-sweep-velocity", Ok(None))?;
        }
    }
    Ok(context! {
        skipped => d.skipped.as_ref().map(text::skipped),
        sweep_skipped => d.sweep_skipped.as_ref().map(|why| match why {
            Skipped::NoRequirement => text::skipped(why),
            Skipped::SimulatorFailed { reason } => reason.clone(),
        }),
        harm => harm,
        ..sweep,
    })
}
