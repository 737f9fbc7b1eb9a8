//! What the answer depends on: each uncertain input at the ends of its range, the tornado
//! of the required speed, and the ends that change the answer (which the executive summary
//! condenses).

use minijinja::context;
use serde::Serialize;

use super::{Chapter, Content, Context, Part};
use crate::present::document::{c, num_col, text_col, wrap_col, Table};
use crate::present::text;
use crate::present::units;
use crate::report::plot::Bars;
use crate::results::sensitivity::{Input, Outcome, SensitivityResult};

pub const CHAPTER: Chapter = Chapter {
    name: "sensitivity",
    part: Part::Body,
    template: include_str!("../../../templates/chapters/sensitivity.md.j2"),
    includes: &[],
    build,
};

/// The smallest margin of `name` in `o`, with its binding check, for a table cell.
fn margin_cell(o: &Outcome, name: &str) -> String {
    match o.concepts.iter().find(|c| c.name == name) {
        Some(co) => match (co.smallest_margin, co.binding_check) {
            (Some(m), Some(k)) => format!("{} ({})", text::margin(Some(m)), text::check_label(k)),
            (m, _) => text::margin(m),
        },
        None => "–".into(),
    }
}

fn rpm_text(v: Option<f64>) -> String {
    v.map_or("none required".into(), units::sig3)
}

/// Each end of each input: (input, "low" | "high", its outcome, its value).
fn ends(sr: &SensitivityResult) -> Vec<(Input, &'static str, &Outcome, Option<f64>)> {
    let mut out = Vec::new();
    for io in &sr.outputs {
        let range = sr.inputs.iter().find(|r| r.name == io.input);
        out.push((io.input, "low", &io.low, range.map(|r| r.low)));
        out.push((io.input, "high", &io.high, range.map(|r| r.high)));
    }
    out
}

fn table(cx: &Context) -> Table {
    let sr = &cx.result.sensitivity;
    let names: Vec<String> = sr.base.concepts.iter().map(|c| c.name.clone()).collect();
    let mut columns = vec![
        text_col("Input"),
        text_col("End"),
        num_col("Value"),
        num_col("Required speed [rpm]"),
    ];
    for n in &names {
        columns.push(wrap_col(&format!("{n}: smallest margin")));
    }
    columns.push(text_col("Ranked first"));
    let mut tb = Table::new("sensitivity-table", Vec::new(), columns);
    let first = |o: &Outcome| o.ranking.first().cloned().unwrap_or_else(|| "–".into());
    let mut base = vec![
        c("as given"),
        c("–"),
        c("–"),
        c(rpm_text(sr.base.required_rpm)),
    ];
    base.extend(names.iter().map(|n| c(margin_cell(&sr.base, n))));
    base.push(c(first(&sr.base)));
    tb.push(base);
    for (input, end, o, v) in ends(sr) {
        let mut cells = vec![
            c(text::sensitivity_input(input).0),
            c(end),
            c(v.map_or("–".into(), |v| {
                text::sensitivity_value(input, v, cx.units)
            })),
            c(rpm_text(o.required_rpm)),
        ];
        cells.extend(names.iter().map(|n| c(margin_cell(o, n))));
        cells.push(c(first(o)));
        tb.push(cells);
    }
    tb
}

/// The tornado of the required speed over the slip interval, widest swing on top.
fn tornado(sr: &SensitivityResult) -> Result<Option<String>, String> {
    let Some(base) = sr.base.required_rpm else {
        return Ok(None);
    };
    let mut rows: Vec<(String, f64, f64)> = sr
        .outputs
        .iter()
        .map(|io| {
            let lo = io.low.required_rpm.unwrap_or(0.0);
            let hi = io.high.required_rpm.unwrap_or(0.0);
            (text::sensitivity_input(io.input).0.to_string(), lo, hi)
        })
        .collect();
    rows.sort_by(|a, b| (b.2 - b.1).abs().total_cmp(&(a.2 - a.1).abs()));
    let top = rows
        .iter()
        .flat_map(|r| [r.1, r.2])
        .chain([base])
        .fold(0.0_f64, f64::max);
    let mut bars = Bars {
        x_label: "Required speed over the slip interval [rpm]".into(),
        x_range: (0.0, top * 1.1),
        mark_label: "as given".into(),
        ..Bars::default()
    };
    for (i, (name, lo, hi)) in rows.iter().enumerate() {
        bars.categories.push(name.clone());
        // the low end's bar from the base to the low value, the high end's from the base
        // to the high value, each in its colour
        bars.segments.push((i, lo.min(base), lo.max(base), 0));
        bars.segments.push((i, hi.min(base), hi.max(base), 1));
        bars.marks.push((i, base));
    }
    bars.legend.push(("input at the low end".into(), 0));
    bars.legend.push(("input at the high end".into(), 1));
    bars.svg().map(Some)
}

/// One part of what an end of a range changes.
#[derive(Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
enum Change {
    /// another concept ranks first
    RanksFirst { concept: String, instead: String },
    /// a concept that passes fails the check
    Fails {
        concept: String,
        check: Option<&'static str>,
    },
    /// a concept that fails passes every check
    Passes { concept: String },
    /// the required speed moves by more than a tenth
    Speed { now: f64, before: f64 },
}

/// An end of a range that changes the answer: the concept ranked first, a concept's
/// feasibility, or the required speed by more than a tenth.
#[derive(Serialize)]
pub struct Turn {
    input: &'static str,
    end: &'static str,
    /// the input's value at that end, in the report's units
    value: Option<String>,
    changes: Vec<Change>,
}

/// Every end of a range that changes the answer (the sensitivity chapter's list).
pub fn turns(cx: &Context) -> Vec<Turn> {
    let sr = &cx.result.sensitivity;
    let first = sr.base.ranking.first();
    let mut out = Vec::new();
    for (input, end, o, v) in ends(sr) {
        let mut changes = Vec::new();
        if let (Some(b), Some(f)) = (first, o.ranking.first()) {
            if b != f {
                changes.push(Change::RanksFirst {
                    concept: f.clone(),
                    instead: b.clone(),
                });
            }
        }
        for co in &o.concepts {
            if let Some(b) = sr.base.concepts.iter().find(|c| c.name == co.name) {
                if b.feasible && !co.feasible {
                    changes.push(Change::Fails {
                        concept: co.name.clone(),
                        check: co.binding_check.map(text::check_label),
                    });
                } else if !b.feasible && co.feasible {
                    changes.push(Change::Passes {
                        concept: co.name.clone(),
                    });
                }
            }
        }
        if let (Some(b), Some(r)) = (sr.base.required_rpm, o.required_rpm) {
            if b > 0.0 && (r / b - 1.0).abs() > 0.1 {
                changes.push(Change::Speed { now: r, before: b });
            }
        }
        if !changes.is_empty() {
            out.push(Turn {
                input: text::sensitivity_input(input).0,
                end,
                value: v.map(|v| text::sensitivity_value(input, v, cx.units)),
                changes,
            });
        }
    }
    out
}

/// A concept whose feasibility turns at some ends of the ranges.
#[derive(Serialize)]
pub struct Flip {
    concept: String,
    /// it passes at these ends (else it fails there)
    feasible: bool,
    /// "friction factor 0.35" or, where it fails, "friction factor 0.35 (power)"
    ends: Vec<String>,
}

/// The span of the required speed over the ends of the ranges.
#[derive(Serialize)]
pub struct Span {
    base: f64,
    low: f64,
    low_at: String,
    high: f64,
    high_at: String,
}

/// The ends that change the decision, condensed for the executive summary: where a concept
/// that passes fails, where one that fails passes, and the span of the speed needed.
pub fn decision_turns(cx: &Context) -> (Vec<Flip>, Option<Span>) {
    let sr = &cx.result.sensitivity;
    let mut flips: Vec<Flip> = Vec::new();
    let mut lowest: Option<(f64, String)> = None;
    let mut highest: Option<(f64, String)> = None;
    for (input, _, o, v) in ends(sr) {
        let name = text::sensitivity_input(input).0;
        let at = v.map_or(name.to_string(), |v| {
            format!("{name} {}", text::sensitivity_value(input, v, cx.units))
        });
        for co in &o.concepts {
            let Some(b) = sr.base.concepts.iter().find(|c| c.name == co.name) else {
                continue;
            };
            if b.feasible == co.feasible {
                continue;
            }
            let end = if co.feasible {
                at.clone()
            } else {
                format!(
                    "{at} ({})",
                    co.binding_check.map_or("a check", text::check_label)
                )
            };
            match flips
                .iter_mut()
                .find(|f| f.concept == co.name && f.feasible == co.feasible)
            {
                Some(f) => f.ends.push(end),
                None => flips.push(Flip {
                    concept: co.name.clone(),
                    feasible: co.feasible,
                    ends: vec![end],
                }),
            }
        }
        let r = o.required_rpm.unwrap_or(0.0);
        if lowest.as_ref().is_none_or(|(v, _)| r < *v) {
            lowest = Some((r, at.clone()));
        }
        if highest.as_ref().is_none_or(|(v, _)| r > *v) {
            highest = Some((r, at.clone()));
        }
    }
    let span = match (sr.base.required_rpm, lowest, highest) {
        (Some(base), Some((low, low_at)), Some((high, high_at))) => Some(Span {
            base,
            low,
            low_at,
            high,
            high_at,
        }),
        _ => None,
    };
    (flips, span)
}

fn build(cx: &Context) -> Result<Content, String> {
    let mut content = Content::new();
    content.chart("sensitivity-tornado", tornado(&cx.result.sensitivity))?;
    content.table(table(cx));
    Ok(content.with_values(context! { turns => turns(cx) }))
}
