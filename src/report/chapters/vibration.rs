//! Torsional vibration: the damped wave model, the modes and their resonance bands, the
//! frequency response and the amplitude along the string, and the thesis's Table 9.

use minijinja::context;

use super::axial::length_series;
use super::{Chapter, Content, Context, Part};
use crate::mechanics::vibration::analysis::{AnalyticFormula, VibrationResult};
use crate::mechanics::LengthRow;
use crate::present::document::{c, num_col, text_col, verdict, Table};
use crate::present::text;
use crate::present::units::{self, Quantity as Q};
use crate::report::plot::{Axes, Legend, Line, Plot};
use crate::results::table9::Table9Row;
use crate::results::{ModesAtLength, Table9};

pub const CHAPTER: Chapter = Chapter {
    name: "vibration",
    part: Part::Body,
    template: include_str!("../../../templates/chapters/vibration.md.j2"),
    includes: &[],
    build,
};

/// Is a damping case the undamped one (its resonances are unbounded)?
fn undamped(case: &str) -> bool {
    case.to_lowercase().starts_with("undamped")
}

/// Frequency response (`vibration.response`: per damping case, rpm and max amplitude).
fn response(v: &VibrationResult, min_rpm: Option<f64>) -> Result<Option<String>, String> {
    let curves = v.response.as_deref().unwrap_or(&[]);
    let lines = curves.iter().enumerate().map(|(k, c)| {
        let pts = c
            .rpm
            .iter()
            .copied()
            .zip(c.max_amplitude.iter().copied())
            .collect();
        Line::new(c.case.clone(), pts, k)
    });
    // the undamped resonances are unbounded: clip the axis at 1.5 x the damped maximum
    let damped_max = curves
        .iter()
        .filter(|c| !undamped(&c.case))
        .flat_map(|c| c.max_amplitude.iter().copied())
        .fold(0.0, f64::max);
    let mut plot = Plot::new("Top-drive speed [rpm]", "max |θ(x)| / θ0 [-]")
        .lines(lines)
        .y_max((damped_max > 0.0).then_some(1.5 * damped_max));
    if let Some(rpm) = min_rpm {
        plot = plot.vline(rpm, "RPM1");
    }
    plot.svg().map(Some)
}

/// Amplitude along the string at the required speed (the vibration layer's `shape`).
fn shape(
    v: &VibrationResult,
    ax: Axes,
    top_of_bha_md: f64,
    total_depth: f64,
) -> Result<Option<String>, String> {
    let Some(curves) = v.shape.as_ref().filter(|c| !c.is_empty()) else {
        return Ok(None);
    };
    let damped_max = curves
        .iter()
        .filter(|c| !undamped(&c.case))
        .flat_map(|c| c.amplitude.iter().copied())
        .fold(0.0, f64::max);
    let lines = curves.iter().enumerate().map(|(k, c)| {
        // x is measured from the bit; show it as measured depth
        let pts = c
            .x_m
            .iter()
            .zip(&c.amplitude)
            .map(|(x, a)| (ax.v(total_depth - x, Q::Length), *a))
            .collect();
        Line::new(c.case.clone(), pts, k)
    });
    Plot::new(ax.label("Measured depth", Q::Length), "|θ(x)| / θ0 [-]")
        .lines(lines)
        .vline(ax.v(top_of_bha_md, Q::Length), "Top of BHA")
        .y_max((damped_max > 0.0).then_some(1.5 * damped_max))
        .svg()
        .map(Some)
}

/// Natural frequencies (as top-drive RPM) vs string length with the analytic line, and the
/// minimum speed for T1 over the same lengths: where RPM1 crosses a mode (thesis Fig. 30).
fn modes_vs_length(
    rows: &[ModesAtLength],
    sweep: &[LengthRow],
    ax: Axes,
) -> Result<Option<String>, String> {
    if rows.is_empty() {
        return Ok(None);
    }
    let count = rows
        .iter()
        .map(|r| r.modes_rpm.len())
        .max()
        .unwrap_or(0)
        .min(6);
    let mut plot = Plot::new(ax.label("String length", Q::Length), "Speed [rpm]");
    for k in 0..count {
        let pick = |f: &dyn Fn(&ModesAtLength) -> Option<f64>| -> Vec<(f64, f64)> {
            rows.iter()
                .filter_map(|r| Some((ax.length_ft(r.length_ft), f(r)?)))
                .collect()
        };
        plot = plot
            .line(
                Line::new(
                    format!("mode {}", k + 1),
                    pick(&|r| r.modes_rpm.get(k).copied()),
                    1 + k,
                )
                .markers(),
            )
            .line(
                Line::new(
                    if k == 0 { "analytic (eq. 6.61)" } else { "" },
                    pick(&|r| r.analytic_rpm.get(k).copied()),
                    6,
                )
                .dashed()
                .width(1),
            );
    }
    plot.line(
        Line::new(
            "RPM1 (T1)",
            length_series(sweep, ax, |r| r.windows.t1.min_rpm),
            0,
        )
        .width(3),
    )
    .svg()
    .map(Some)
}

/// Thesis Table 9 beside this model and eq. 6.61, mode by mode.
fn table9_chart(t: &Table9, lengths: &[f64]) -> Result<Option<String>, String> {
    let mut plot = Plot::new("Mode [-]", "Speed [rpm]").legend(Legend::UpperLeft);
    for (k, &l) in lengths.iter().enumerate() {
        let rows: Vec<&Table9Row> = t.rows.iter().filter(|r| r.length_ft == l).collect();
        plot = plot
            .line(
                Line::new(
                    format!("{l:.0} ft: this model"),
                    rows.iter()
                        .filter_map(|r| Some((r.mode as f64, r.ours_rpm?)))
                        .collect(),
                    k,
                )
                .markers(),
            )
            .line(
                Line::new(
                    format!("{l:.0} ft: thesis Table 9"),
                    rows.iter().map(|r| (r.mode as f64, r.thesis_rpm)).collect(),
                    3 + k,
                )
                .width(0),
            )
            .line(
                Line::new(
                    if k == 0 { "analytic (eq. 6.61)" } else { "" },
                    rows.iter()
                        .filter_map(|r| Some((r.mode as f64, r.analytic_rpm?)))
                        .collect(),
                    6,
                )
                .dashed()
                .width(1),
            );
    }
    plot.svg().map(Some)
}

fn tables(cx: &Context, content: &mut Content) {
    let r = cx.result;
    let v = &r.vibration;
    let mut modes = Table::new(
        "modes",
        Vec::new(),
        vec![
            num_col("Mode"),
            num_col("Frequency [Hz]"),
            num_col("Speed [rpm]"),
            num_col("Analytic [rpm]"),
            text_col("Dominant section"),
        ],
    );
    for (k, md) in v.modes.iter().enumerate() {
        modes.push(vec![
            c(md.mode.to_string()),
            c(units::fixed(md.frequency_hz, 4)),
            c(units::fixed(md.rpm, 1)),
            c(v.analytic_rpm
                .get(k)
                .map_or(String::new(), |a| units::fixed(*a, 1))),
            c(md.dominant_section.clone()),
        ]);
    }
    content.table(modes);
    let mut tb = Table::new(
        "table9",
        Vec::new(),
        vec![
            num_col(cx.header("Length", Q::Length)),
            num_col("Mode"),
            num_col("Thesis [cps]"),
            num_col("This model [Hz]"),
            num_col("Thesis [rpm]"),
            num_col("This model [rpm]"),
            num_col("Difference [rpm]"),
            num_col("Eq. 6.61 [rpm]"),
            num_col("Agrees"),
        ],
    );
    for row in &r.table9.rows {
        let o = |v: Option<f64>, d: usize| v.map_or("–".into(), |v| units::fixed(v, d));
        tb.push(vec![
            c(cx.number(row.length_ft * crate::units::M_PER_FT, Q::Length)),
            c(row.mode.to_string()),
            c(units::fixed(row.thesis_hz, 2)),
            c(o(row.ours_hz, 4)),
            c(units::fixed(row.thesis_rpm, 0)),
            c(o(row.ours_rpm, 1)),
            c(o(row.difference_rpm, 1)),
            c(o(row.analytic_rpm, 1)),
            verdict(row.agrees),
        ]);
    }
    content.table(tb);
}

fn build(cx: &Context) -> Result<Content, String> {
    let r = cx.result;
    let v = &r.vibration;
    let ax = cx.axes();
    let mut content = Content::new();
    content.equation_plain(
        "eq-6-35",
        "6.35",
        "J G (partial^2 theta) / (partial x^2) = gamma (partial theta) / (partial t) + rho_theta (partial^2 theta) / (partial t^2)",
        "<i>JG</i> ∂²<i>θ</i>/∂<i>x</i>² = <i>γ</i> ∂<i>θ</i>/∂<i>t</i> + <i>ρ</i><sub><i>θ</i></sub> ∂²<i>θ</i>/∂<i>t</i>²",
    );
    // the closed form the modes are set beside, by the bit's condition
    match v.analytic_formula {
        AnalyticFormula::FixedFixed => content.equation_plain(
            "eq-modes-analytic",
            "6.61",
            "\"RPM\"_n = f_theta / f_e dot 60 = c_s / (2 L \\/ n) dot 1 / f_e dot 60",
            "RPM<sub><i>n</i></sub> = (<i>f</i><sub><i>θ</i></sub>/<i>f</i><sub>e</sub>)·60 = <i>c</i><sub>s</sub>/(2<i>L</i>/<i>n</i>)·60/<i>f</i><sub>e</sub>",
        ),
        AnalyticFormula::FreeFixed => content.equation_plain(
            "eq-modes-analytic",
            "free bit",
            "\"RPM\"_n = ((2n - 1) c_s) / (4 L) dot 1 / f_e dot 60",
            "RPM<sub><i>n</i></sub> = (2<i>n</i> − 1)<i>c</i><sub>s</sub>/(4<i>L</i>)·60/<i>f</i><sub>e</sub>",
        ),
    }
    content.chart(
        "vibration-response",
        response(v, r.mechanics.windows.t1.min_rpm),
    )?;
    content.chart(
        "vibration-shape",
        shape(
            v,
            ax,
            r.mechanics.top_of_bha_md_m,
            r.mechanics.total_depth_m,
        ),
    )?;
    content.chart(
        "modes-length",
        modes_vs_length(&r.vibration_vs_length, &r.length_sweep, ax),
    )?;
    let mut lengths: Vec<f64> = r.table9.rows.iter().map(|row| row.length_ft).collect();
    lengths.dedup();
    content.chart("table9", table9_chart(&r.table9, &lengths))?;
    tables(cx, &mut content);
    let rig_top = match v.top {
        crate::domain::vibration::TopCondition::Fixed => None,
        crate::domain::vibration::TopCondition::Rig { inertia, stiffness } => {
            Some(context! { inertia => inertia, stiffness => stiffness })
        }
    };
    let bands: Vec<String> = v
        .resonance_bands
        .iter()
        .map(|b| {
            format!(
                "{:.0}–{:.0} rpm (mode {})",
                b.from_rpm,
                b.to_rpm,
                b.mode.map_or("?".into(), |k| k.to_string())
            )
        })
        .collect();
    Ok(content.with_values(context! {
        bit_condition => text::bit_condition(&v.bit),
        wave_speed_source => text::wave_speed_source(v.shear_wave_speed_source),
        analytic_formula => text::analytic_formula(v.analytic_formula),
        rig_top => rig_top,
        bands => bands,
        notes => text::vibration_notes(v),
        shape_rpm => v.shape.as_ref().and_then(|c| c.first()).map_or(0.0, |c| c.rpm),
        table9_lengths => lengths.iter().map(|l| units::sig3(*l)).collect::<Vec<_>>(),
    }))
}
