//! The thesis: the verification of this program against the thesis's published numbers,
//! and what the thesis got wrong with what this program does instead.

use minijinja::context;
use serde::Serialize;

use super::{Chapter, Content, Context, Part};
use crate::present::document::{c, num_col, row, text_col, wrap_col, RowKind, Table};
use crate::present::text;
use crate::present::units::{self, Quantity as Q};
use crate::report::plot::{Line, Plot};
use crate::results::validation::{Quantity as VQuantity, ThesisSource, ValidationRow};

pub const VERIFICATION: Chapter = Chapter {
    name: "verification",
    part: Part::Body,
    template: include_str!("../../../templates/chapters/verification.md.j2"),
    includes: &[],
    build: verification,
};

pub const ERRORS: Chapter = Chapter {
    name: "thesis-errors",
    part: Part::Body,
    template: include_str!("../../../templates/chapters/thesis-errors.md.j2"),
    includes: &[],
    build: errors,
};

/// The sources of the thesis in the summary's order.
const SOURCES: [ThesisSource; 7] = [
    ThesisSource::Table2,
    ThesisSource::Eq5_17,
    ThesisSource::Eq5_21,
    ThesisSource::Table5,
    ThesisSource::AppendixK,
    ThesisSource::Eqs5_31To5_33,
    ThesisSource::Fig5,
];

fn summary_table(rows: &[ValidationRow]) -> Table {
    let mut tb = Table::new(
        "verification-summary",
        Vec::new(),
        vec![
            text_col("Source"),
            num_col("Numbers"),
            num_col("Agree"),
            num_col("Tolerance [% of the thesis value]"),
            num_col("Largest difference [% of the thesis value]"),
        ],
    );
    for src in SOURCES {
        let rows: Vec<_> = rows.iter().filter(|r| r.source == src).collect();
        if rows.is_empty() {
            continue;
        }
        let rel: Vec<f64> = rows
            .iter()
            .filter_map(|r| {
                let th = r.thesis?;
                (th != 0.0).then(|| r.tolerance / th.abs() * 100.0)
            })
            .collect();
        let lo = rel.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = rel.iter().copied().fold(0.0, f64::max);
        let worst = rows
            .iter()
            .filter_map(|r| r.difference_percent)
            .map(f64::abs)
            .fold(0.0, f64::max);
        let agree = rows.iter().filter(|r| r.agrees).count();
        let mut line = row(vec![
            c(text::thesis_source(src)),
            c(rows.len().to_string()),
            c(agree.to_string()),
            c(if rel.is_empty() {
                "–".into()
            } else if (hi - lo).abs() < 0.005 {
                units::fixed(hi, 2)
            } else {
                format!("{}–{}", units::fixed(lo, 2), units::fixed(hi, 2))
            }),
            c(units::fixed(worst, 2)),
        ]);
        if agree < rows.len() {
            line.kind = RowKind::Fail;
        }
        tb.push_row(line);
    }
    tb
}

/// Table 5's x_crit: the thesis's points beside this model's line.
fn table5_chart(cx: &Context) -> Result<Option<String>, String> {
    let ax = cx.axes();
    let table5 = |f: &dyn Fn(&ValidationRow) -> Option<f64>| -> Vec<(f64, f64)> {
        cx.result
            .validation
            .rows
            .iter()
            .filter(|row| {
                row.source == ThesisSource::Table5
                    && row.quantity == VQuantity::CriticalDisplacement
            })
            .filter_map(|row| Some((ax.length_ft(row.length_ft?), ax.v(f(row)?, Q::Displacement))))
            .collect()
    };
    Plot::new(
        ax.label("String length", Q::Length),
        ax.label("x_crit", Q::Displacement),
    )
    .line(Line::new("this model", table5(&|row| row.ours), 0))
    .line(
        Line::new("thesis Table 5", table5(&|row| row.thesis), 1)
            .markers()
            .width(0),
    )
    .svg()
    .map(Some)
}

/// A published number outside its tolerance.
#[derive(Serialize)]
struct Disagreement {
    source: &'static str,
    quantity: &'static str,
    at: String,
    thesis: Option<String>,
    ours: Option<String>,
}

fn verification(cx: &Context) -> Result<Content, String> {
    let v = &cx.result.validation;
    let mut content = Content::new();
    content.chart("validation-xcrit", table5_chart(cx))?;
    content.table(summary_table(&v.rows));
    let disagreeing: Vec<Disagreement> = v
        .rows
        .iter()
        .filter(|r| !r.agrees)
        .map(|r| Disagreement {
            source: text::thesis_source(r.source),
            quantity: text::validation_quantity(r.quantity),
            at: text::validation_at(r),
            thesis: r.thesis.map(|v| units::fixed(v, 4)),
            ours: r.ours.map(|v| units::fixed(v, 4)),
        })
        .collect();
    Ok(content.with_values(context! { disagreeing => disagreeing }))
}

fn errors(cx: &Context) -> Result<Content, String> {
    let mut tb = Table::new(
        "corrections",
        Vec::new(),
        vec![
            wrap_col("Topic"),
            wrap_col("Where"),
            wrap_col("Thesis"),
            wrap_col("This program"),
        ],
    );
    for cr in text::corrections(&cx.result.validation.corrections, cx.units) {
        tb.push(vec![
            c(cr.topic),
            c(cr.location),
            c(cr.thesis),
            c(cr.product),
        ]);
    }
    let cr = &cx.result.concepts;
    let per_trip = cr.concepts.first().map(|k| k.connections_per_trip);
    tb.push(vec![
        c("Connections per trip"),
        c("chapter 8"),
        c("600 connections for 18,000 ft in \"30 ft stands\": 30 ft is one joint of drill pipe, and a stand is three joints, about 90–95 ft, which gives about 200 connections."),
        c(format!(
            "Connections counted in stands of {} (concepts.connection.stand_length){}.",
            cx.prose(cr.stand_length_m, Q::Length),
            per_trip.map_or(String::new(), |n| format!(
                ": {n} connections per trip to {}",
                cx.prose(cx.result.inputs.total_depth_m, Q::Length)
            ))
        )),
    ]);
    let mut content = Content::new();
    content.table(tb);
    Ok(content.with_values(context! {}))
}
