//! Torque & drag: the soft-string model, tension, normal force and torque along the string,
//! and the thesis's Table 2 points.

use minijinja::context;

use super::{Chapter, Content, Context, Part};
use crate::mechanics::ProfileRow;
use crate::present::document::{c, num_col, text_col, Table};
use crate::present::text;
use crate::present::units::Quantity as Q;
use crate::report::plot::{Axes, Line, Plot};
use crate::results::StudyResult;

pub const CHAPTER: Chapter = Chapter {
    name: "torque-drag",
    part: Part::Body,
    template: include_str!("../../../templates/chapters/torque-drag.md.j2"),
    includes: &[],
    build,
};

/// Kick-off, end of build and the top of the BHA as labelled depths for a chart.
pub fn depth_markers(r: &StudyResult, ax: Axes) -> Vec<(f64, String)> {
    let m = &r.mechanics;
    let mut v = Vec::new();
    if m.kick_off_md_m > 0.0 && m.kick_off_md_m < m.total_depth_m {
        v.push((ax.v(m.kick_off_md_m, Q::Length), "KOP".to_string()));
    }
    if m.end_of_build_md_m > m.kick_off_md_m && m.end_of_build_md_m < m.total_depth_m {
        v.push((ax.v(m.end_of_build_md_m, Q::Length), "EOB".to_string()));
    }
    if m.top_of_bha_md_m > 0.0 && m.top_of_bha_md_m < m.total_depth_m {
        v.push((ax.v(m.top_of_bha_md_m, Q::Length), "Top of BHA".to_string()));
    }
    v
}

fn charts(cx: &Context, content: &mut Content) -> Result<(), String> {
    let r = cx.result;
    let ax = cx.axes();
    let along = |f: &dyn Fn(&ProfileRow) -> f64| -> Vec<(f64, f64)> {
        r.profile
            .rows
            .iter()
            .map(|row| (ax.v(row.md_m, Q::Length), f(row)))
            .collect()
    };
    let markers = depth_markers(r, ax);
    let depth = ax.label("Measured depth", Q::Length);
    let force = |v: f64| ax.v(v, Q::Force);
    let tension = Plot::new(&depth, ax.label("Tension", Q::Force))
        .line(Line::new(
            "hoisting",
            along(&|row| force(row.tension_hoist_n)),
            0,
        ))
        .line(Line::new(
            "static",
            along(&|row| force(row.tension_static_n)),
            2,
        ))
        .line(Line::new("lowering", along(&|row| force(row.tension_lower_n)), 1).dashed())
        .vlines(markers.clone());
    content.chart("tension", tension.svg().map(Some))?;
    let per_length = |v: f64| ax.v(v, Q::ForcePerLength);
    let normal = Plot::new(&depth, ax.label("Normal force", Q::ForcePerLength))
        .line(Line::new(
            "hoisting",
            along(&|row| per_length(row.normal_force_n_per_m)),
            0,
        ))
        .line(
            Line::new(
                "static",
                along(&|row| per_length(row.normal_force_static_n_per_m)),
                2,
            )
            .dashed(),
        )
        .vlines(markers.clone())
        .free_y();
    content.chart("normal", normal.svg().map(Some))?;
    let torque = |v: f64| ax.v(v, Q::Torque);
    let torque_plot = Plot::new(&depth, ax.label("Torque", Q::Torque))
        .line(Line::new(
            "thesis basis (hoisting N)",
            along(&|row| torque(row.torque_nm)),
            0,
        ))
        .line(
            Line::new(
                "off-bottom rotation (static N)",
                along(&|row| torque(row.torque_rotating_nm)),
                2,
            )
            .dashed(),
        )
        .vlines(markers);
    content.chart("torque", torque_plot.svg().map(Some))
}

fn build(cx: &Context) -> Result<Content, String> {
    let m = &cx.result.mechanics;
    let mut content = Content::new();
    content.equation_plain(
        "eq-4-3",
        "4.3",
        "F_m = F_(m-1) + w_b cos macron(theta) plus.minus mu N",
        "<i>F</i><sub><i>m</i></sub> = <i>F</i><sub><i>m</i>−1</sub> + <i>w</i><sub>b</sub> cos <i>θ̄</i> ± <i>μ</i><i>N</i>",
    );
    content.equation_plain(
        "eq-4-4",
        "4.4",
        "M_m = M_(m-1) + mu r N",
        "<i>M</i><sub><i>m</i></sub> = <i>M</i><sub><i>m</i>−1</sub> + <i>μ</i><i>r</i><i>N</i>",
    );
    content.equation_plain(
        "eq-4-5",
        "4.5",
        "N = sqrt((F_(m-1) Delta phi sin macron(theta))^2 + (w_b sin macron(theta) + F_(m-1) Delta theta)^2)",
        "<i>N</i> = √[(<i>F</i><sub><i>m</i>−1</sub> Δ<i>φ</i> sin <i>θ̄</i>)² + (<i>w</i><sub>b</sub> sin <i>θ̄</i> + <i>F</i><sub><i>m</i>−1</sub> Δ<i>θ</i>)²]",
    );
    charts(cx, &mut content)?;
    let mut tb = Table::new(
        "table2",
        Vec::new(),
        vec![
            text_col("Point"),
            num_col(cx.header("MD", Q::Length)),
            num_col(cx.header("Tension", Q::Force)),
            num_col(format!("[{}]", cx.symbol_other(Q::Force))),
            num_col(cx.header("Torque", Q::Torque)),
            num_col(format!("[{}]", cx.symbol_other(Q::Torque))),
            num_col(cx.header("Normal force above", Q::ForcePerLength)),
            num_col(cx.header("below", Q::ForcePerLength)),
        ],
    );
    for p in &m.key_points {
        let per_length =
            |v: Option<f64>| v.map_or("–".into(), |v| cx.number(v, Q::ForcePerLength));
        tb.push(vec![
            c(text::point_label(&p.label)),
            c(cx.number(p.md_m, Q::Length)),
            c(cx.number(p.tension_n, Q::Force)),
            c(cx.number_other(p.tension_n, Q::Force)),
            c(cx.number(p.torque_nm, Q::Torque)),
            c(cx.number_other(p.torque_nm, Q::Torque)),
            c(per_length(p.normal_above_n_per_m)),
            c(per_length(p.normal_below_n_per_m)),
        ]);
    }
    content.table(tb);
    Ok(content.with_values(context! {}))
}
