//! Surge and swab in the slips: the bottom-hole pressure each rotation pattern leaves the
//! well with, against the pore and fracture pressures.

use minijinja::context;

use super::{Chapter, Content, Context, Part};
use crate::present::document::{c, num_col, text_col, verdict, Table};
use crate::present::text;
use crate::present::units::Quantity as Q;
use crate::report::plot::{Legend, Line, Plot};

pub const CHAPTER: Chapter = Chapter {
    name: "surge-swab",
    part: Part::Body,
    template: include_str!("../../../templates/chapters/surge-swab.md.j2"),
    includes: &[],
    build,
};

fn table(cx: &Context) -> Table {
    let h = &cx.result.hydraulics;
    let p = |v: f64| cx.number(v, Q::Pressure);
    let mut tb = Table::new(
        "surge-table",
        Vec::new(),
        vec![
            text_col("Pattern"),
            num_col(cx.header("Lowest BHP", Q::Pressure)),
            num_col(cx.header("Highest BHP", Q::Pressure)),
            num_col(cx.header("Swing", Q::Pressure)),
            num_col(cx.header("Swab margin", Q::Pressure)),
            num_col(cx.header("Surge margin", Q::Pressure)),
            num_col("Inside the window"),
        ],
    );
    for pb in &h.patterns {
        let m = &pb.margins;
        tb.push(vec![
            c(format!(
                "{} ({})",
                text::pattern_phrase(&pb.pattern),
                text::pattern_concepts(&pb.concepts)
            )),
            c(p(m.bhp_min_pa)),
            c(p(m.bhp_max_pa)),
            c(p(m.bhp_range_pa)),
            c(p(m.swab_margin_pa)),
            c(p(m.surge_margin_pa)),
            verdict(m.inside_window),
        ]);
    }
    for m in &h.steady_margins {
        tb.push(vec![
            c(format!(
                "steady estimate at the peak heave speed, {}",
                m.name.trim_start_matches("steady_").replace('_', " ")
            )),
            c(p(m.bhp_min_pa)),
            c(p(m.bhp_max_pa)),
            c(p(m.bhp_range_pa)),
            c(p(m.swab_margin_pa)),
            c(p(m.surge_margin_pa)),
            verdict(m.inside_window),
        ]);
    }
    tb
}

/// The bottom-hole pressure over a connection per rotation pattern.
fn chart(cx: &Context) -> Result<Option<String>, String> {
    let h = &cx.result.hydraulics;
    if h.patterns.is_empty() {
        return Ok(None);
    }
    let ax = cx.axes();
    let lines = h.patterns.iter().enumerate().map(|(i, pb)| {
        let pts: Vec<(f64, f64)> = pb
            .trace
            .time_s
            .iter()
            .zip(&pb.trace.bhp_pa)
            .map(|(t, p)| (*t, ax.v(*p, Q::Pressure)))
            .collect();
        let line = Line::new(text::pattern_name(&pb.pattern, &pb.concepts), pts, i);
        if i > 0 {
            line.dashed()
        } else {
            line
        }
    });
    Plot::new("Time [s]", ax.label("Bottom-hole pressure", Q::Pressure))
        .lines(lines)
        .hline(ax.v(h.pore_pressure_pa, Q::Pressure), "pore")
        .hline(ax.v(h.fracture_pressure_pa, Q::Pressure), "fracture")
        .free_y()
        .legend(Legend::LowerRight)
        .svg()
        .map(Some)
}

fn build(cx: &Context) -> Result<Content, String> {
    let h = &cx.result.hydraulics;
    let u = cx.units;
    let mut content = Content::new();
    content.table(table(cx));
    content.chart("surge-bhp", chart(cx))?;
    let mut findings: Vec<String> = h
        .findings
        .iter()
        .map(|f| text::hydraulics_finding(f, u))
        .collect();
    findings.push(text::thesis_surge_comparison(h, u));
    Ok(content.with_values(context! {
        answer => text::surge_answer(h, u),
        skipped => h.skipped.as_ref().map(text::skipped),
        findings => findings,
        assumptions => text::hydraulics_assumptions(h, u),
    }))
}
