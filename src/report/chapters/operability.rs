//! Operability at the site: the share of the year each concept connects without axial
//! stick-slip, against doing nothing, and against the speed a tool delivers.

use minijinja::context;

use super::{Chapter, Content, Context, Part};
use crate::present::document::{c, num_col, text_col, wrap_col, Table};
use crate::present::text;
use crate::present::units;
use crate::report::plot::{Legend, Line, Plot};
use crate::results::operability::OperabilityResult;

pub const CHAPTER: Chapter = Chapter {
    name: "operability",
    part: Part::Body,
    template: include_str!("../../../templates/chapters/operability.md.j2"),
    includes: &[],
    build,
};

fn table(o: &OperabilityResult) -> Table {
    let hindcast = o.hours.is_some();
    let mut columns = vec![
        text_col("Concept"),
        num_col("Speed delivered [rpm]"),
        num_col("Share of the year [%]"),
        wrap_col("Fails whatever the sea"),
    ];
    if hindcast {
        columns.push(num_col("Mean wait per operation [h]"));
        columns.push(num_col("Waiting saved per well [h]"));
        columns.push(num_col("Saved per well [USD]"));
    }
    let mut tb = Table::new("operability-table", Vec::new(), columns);
    let mut base = vec![
        c("Do nothing (no rotation in the slips)"),
        c("0"),
        c(units::sig3(o.no_rotation_operability * 100.0)),
        c("–"),
    ];
    if hindcast {
        base.push(c(o.no_rotation_mean_wait_h.map_or("–".into(), units::sig3)));
        base.push(c("0"));
        base.push(c("0"));
    }
    tb.push(base);
    for cs in &o.concepts {
        let fails: Vec<&str> = cs
            .failing_sea_independent_checks
            .iter()
            .map(|k| text::check_label(*k))
            .collect();
        let mut cells = vec![
            c(cs.name.clone()),
            c(units::sig3(cs.rpm_capacity)),
            c(units::sig3(cs.operability * 100.0)),
            c(if fails.is_empty() {
                "–".to_string()
            } else {
                fails.join(", ")
            }),
        ];
        if hindcast {
            let opt = |v: Option<f64>| v.map_or("–".into(), units::sig3);
            cells.push(c(opt(cs.mean_wait_h)));
            cells.push(c(opt(cs.wait_saved_h_per_well)));
            cells.push(c(opt(cs.wait_saved_usd_per_well)));
        }
        tb.push(cells);
    }
    tb
}

/// The monthly shares: a row per month the site has, a column for no rotation and one per
/// concept; `None` for a site without months (a scatter diagram of the whole year).
fn monthly(o: &OperabilityResult) -> Option<Table> {
    if o.no_rotation_monthly.is_empty() {
        return None;
    }
    let mut columns = vec![text_col("Month"), num_col("No rotation [%]")];
    columns.extend(
        o.concepts
            .iter()
            .map(|k| num_col(format!("{} [%]", k.name))),
    );
    let mut tb = Table::new("operability-monthly", Vec::new(), columns);
    let share = |list: &[crate::metocean::operability::MonthlyOperability], m: u8| {
        list.iter()
            .find(|x| x.month == m)
            .map_or_else(|| "–".into(), |x| units::sig3(x.operability * 100.0))
    };
    for row in &o.no_rotation_monthly {
        let mut cells = vec![
            c(text::MONTHS
                .get(usize::from(row.month).saturating_sub(1))
                .copied()
                .unwrap_or("?")),
            c(units::sig3(row.operability * 100.0)),
        ];
        cells.extend(o.concepts.iter().map(|k| c(share(&k.monthly, row.month))));
        tb.push(cells);
    }
    Some(tb)
}

/// The share of the year against the speed delivered, each concept's speed a dashed line
/// named in the legend (labels on the lines would overlap where two concepts deliver nearly
/// the same speed).
fn chart(o: &OperabilityResult) -> Result<Option<String>, String> {
    if o.operability_vs_rpm.is_empty() {
        return Ok(None);
    }
    let mut plot = Plot::new(
        "Rotary speed delivered [rpm]",
        "Share of the year operable [%]",
    )
    .line(Line::new(
        "share operable",
        o.operability_vs_rpm
            .iter()
            .map(|p| (p.rpm, p.operability * 100.0))
            .collect(),
        0,
    ))
    .y_max(Some(100.0))
    .legend(Legend::LowerRight);
    for (i, c) in o
        .concepts
        .iter()
        .filter(|c| c.rpm_capacity.is_finite())
        .enumerate()
    {
        plot = plot.line(
            Line::new(
                format!("{}: {} rpm", c.name, units::sig3(c.rpm_capacity)),
                vec![(c.rpm_capacity, 0.0), (c.rpm_capacity, 100.0)],
                i + 1,
            )
            .dashed(),
        );
    }
    plot.svg().map(Some)
}

fn build(cx: &Context) -> Result<Content, String> {
    let o = &cx.result.operability;
    let mut content = Content::new();
    content.table(table(o));
    match monthly(o) {
        Some(tb) => content.table(tb),
        None => content.absent("operability-monthly"),
    }
    content.chart("operability-rpm", chart(o))?;
    Ok(content.with_values(context! {
        setting => text::operability_setting(o, cx.units),
        findings => text::operability_findings(o, cx.units),
    }))
}
