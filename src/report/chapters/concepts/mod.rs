//! The concepts: what the mechanics asks of a tool, the speed band, connection time and
//! cost, one section per concept (each drawn by its module in [`SECTIONS`], its words in
//! `templates/chapters/concepts/NAME.md.j2`), the time-domain check of each rotation pattern
//! with the RPM sweep, and cost against benefit.

mod custom;
mod dynamic;
mod pdm_tool;
mod rotating_irn;
mod swivel_sub;

use minijinja::context;
use serde::Serialize;

use super::{Chapter, Content, Context, Part};
use crate::concepts::{Concept, ConceptDetail};
use crate::present::document::{c, num_col, text_col, verdict, Table};
use crate::present::text;
use crate::present::units::{self, Quantity as Q};
use crate::report::plot::Bars;
use crate::results::assessment::{BenefitBasis, BASELINE};

pub const CHAPTER: Chapter = Chapter {
    name: "concepts",
    part: Part::Body,
    template: include_str!("../../../../templates/chapters/concepts.md.j2"),
    includes: &[
        (
            "chapters/concepts/pdm-tool.md.j2",
            include_str!("../../../../templates/chapters/concepts/pdm-tool.md.j2"),
        ),
        (
            "chapters/concepts/swivel-sub.md.j2",
            include_str!("../../../../templates/chapters/concepts/swivel-sub.md.j2"),
        ),
        (
            "chapters/concepts/rotating-irn.md.j2",
            include_str!("../../../../templates/chapters/concepts/rotating-irn.md.j2"),
        ),
        (
            "chapters/concepts/custom.md.j2",
            include_str!("../../../../templates/chapters/concepts/custom.md.j2"),
        ),
        (
            "chapters/concepts/review.md.j2",
            include_str!("../../../../templates/chapters/concepts/review.md.j2"),
        ),
        (
            "chapters/concepts/dynamic.md.j2",
            include_str!("../../../../templates/chapters/concepts/dynamic.md.j2"),
        ),
    ],
    build,
};

/// One kind of concept section: its template and what it builds. A concept gets the first
/// section of [`SECTIONS`] that draws its model's detail ([`ConceptDetail`]); the last one,
/// [`custom::SECTION`], draws any concept from what every concept model answers.
pub struct ConceptSection {
    /// the section's template: `chapters/concepts/NAME.md.j2`
    pub name: &'static str,
    /// whether it draws a concept with this detail
    pub draws: fn(&ConceptDetail) -> bool,
    /// the section's id: its `name` for a built-in concept's, else `concept-` and the
    /// concept's slug
    pub own_id: bool,
    /// the section's blocks and charts into the chapter's, and its values
    pub build: fn(&Context, &Concept, &mut Content) -> Result<minijinja::Value, String>,
}

/// The concepts' sections, the first that draws a concept's detail drawing it.
pub const SECTIONS: &[ConceptSection] = &[
    pdm_tool::SECTION,
    swivel_sub::SECTION,
    rotating_irn::SECTION,
    custom::SECTION,
];

/// One concept's section as its template reads it.
#[derive(Serialize)]
struct SectionValues {
    /// the template to include
    template: String,
    /// the concept's name, its section's id and its checks table's id
    name: String,
    id: String,
    checks: String,
    /// the concept as the results hold it (`detail`: its model's own numbers)
    concept: Concept,
    /// the questions a pilot review asks (`assessment.review`), if any
    review: Vec<crate::results::assessment::ReviewQuestion>,
    /// the presentation layer's words of each review question that has them (a drill-floor
    /// hazard), by the question's index in `review`
    review_words: Vec<Option<String>>,
    /// what the section's module adds
    values: minijinja::Value,
}

/// Each requirement of `concept` against its capacity.
fn checks_table(cx: &Context, id: &str, concept: &Concept) -> Table {
    let mut tb = crate::present::tables::checks(&concept.checks, cx.units);
    tb.id = id.to_string();
    tb
}

fn summary_table(cx: &Context) -> Table {
    let cr = &cx.result.concepts;
    let mut tb = Table::new(
        "concept-summary",
        Vec::new(),
        vec![
            text_col("Concept"),
            num_col("Passes every check"),
            num_col("Added per connection [s]"),
            num_col("Connections with the tool / per trip"),
            num_col("Added per trip [h]"),
            num_col("Cost per trip [USD]"),
            num_col("Installation per trip [h]"),
            num_col(cx.header("Gross weight", Q::Mass)),
        ],
    );
    tb.push(vec![
        c("Do nothing (no rotation in the slips)"),
        c("– (leaves axial stick-slip)"),
        c("0"),
        c(format!(
            "0 / {}",
            cr.concepts.first().map_or(0, |k| k.connections_per_trip)
        )),
        c("0"),
        c("0"),
        c("0"),
        c("–"),
    ]);
    for concept in &cr.concepts {
        tb.push(vec![
            c(concept.name.clone()),
            verdict(concept.feasible),
            c(units::sig3(concept.added_seconds_per_connection)),
            c(format!(
                "{} / {}",
                concept.connections_with_tool, concept.connections_per_trip
            )),
            c(units::sig3(concept.added_hours_per_trip)),
            c(units::sig3(concept.added_cost_per_trip_usd)),
            c(units::sig3(concept.installation_hours_per_trip)),
            c(cx.number(concept.gross_weight_kg, Q::Mass)),
        ]);
    }
    tb
}

/// The speed band and what each concept delivers, as bars on one speed axis.
fn speed_band_chart(cx: &Context) -> Result<Option<String>, String> {
    let b = &cx.result.assessment.speed_band;
    if b.upper_rpm <= 0.0 {
        return Ok(None);
    }
    let mut bars = Bars {
        x_label: "Rotary speed [rpm]".into(),
        x_range: (0.0, b.upper_rpm * 1.15),
        mark_label: "speed required over the slip interval".into(),
        ..Bars::default()
    };
    bars.categories.push("the string".into());
    for rb in &b.resonance_bands {
        bars.segments
            .push((0, rb.low_rpm, rb.high_rpm.min(b.upper_rpm * 1.15), 1));
    }
    for cl in b
        .clear
        .iter()
        .filter(|cl| b.recommended.as_ref() != Some(*cl))
    {
        bars.segments.push((0, cl.low_rpm, cl.high_rpm, 2));
    }
    if let Some(rec) = &b.recommended {
        bars.segments.push((0, rec.low_rpm, rec.high_rpm, 0));
    }
    if let Some(req) = b.required_rpm {
        bars.marks.push((0, req));
    }
    for (i, c) in b.concepts.iter().enumerate() {
        bars.categories.push(format!(
            "{} ({} rpm)",
            c.name,
            units::sig3(c.deliverable_rpm)
        ));
        bars.segments.push((i + 1, 0.0, c.deliverable_rpm, 3));
        if let Some(req) = b.required_rpm {
            bars.marks.push((i + 1, req));
        }
    }
    bars.legend.push(("recommended band".into(), 0));
    bars.legend.push(("torsional resonance".into(), 1));
    bars.legend.push(("clear of resonance".into(), 2));
    bars.legend
        .push(("speed the concept delivers as sized".into(), 3));
    bars.svg().map(Some)
}

/// Cost against benefit per trip, against today's practice.
fn cost_benefit_table(cx: &Context) -> Table {
    let a = &cx.result.assessment;
    let bl = &a.baseline;
    let mut tb = Table::new(
        "cost-benefit-table",
        Vec::new(),
        vec![
            text_col("Concept"),
            num_col("Passes every check"),
            num_col("Share of the year [%]"),
            num_col("Events avoided"),
            num_col("Benefit [USD]"),
            num_col("Added cost [USD]"),
            num_col("Net [USD]"),
            num_col("Break-even lost time [h]"),
        ],
    );
    tb.push(vec![
        c(BASELINE),
        c("–"),
        c(units::sig3(bl.operability * 100.0)),
        c("0"),
        c("0"),
        c("0"),
        c(bl.lost_usd_per_trip
            .map_or("–".into(), |v| format!("-{}", units::sig3(v)))),
        c("–"),
    ]);
    for cb in &a.cost_benefit {
        tb.push(vec![
            c(format!(
                "{}{}",
                cb.name,
                if cb.basis == BenefitBasis::WaitingOnWeather {
                    " (waiting saved)"
                } else {
                    ""
                }
            )),
            verdict(cb.feasible),
            c(units::sig3(cb.operability * 100.0)),
            c(units::sig3(cb.events_avoided_per_trip)),
            c(cb.benefit_per_trip_usd.map_or("–".into(), units::sig3)),
            c(units::sig3(
                cb.added_cost_per_trip_usd + cb.failure_cost_usd_per_trip,
            )),
            c(cb.net_per_trip_usd.map_or("–".into(), units::sig3)),
            c(cb.break_even_lost_time_h.map_or("–".into(), units::sig3)),
        ]);
    }
    tb
}

fn build(cx: &Context) -> Result<Content, String> {
    let r = cx.result;
    let q = &r.concepts.requirements;
    let mut content = Content::new();
    content.chart("speed-band", speed_band_chart(cx))?;
    content.equation_plain(
        "eq-connection-cost",
        "ch. 8",
        "n = ceil(L / L_s), quad t_\"trip\" = (n t_c) / 3600 \" h\", quad \"cost\" = t_\"trip\" / 24 dot R",
        "<i>n</i> = ⌈<i>L</i>/<i>L</i><sub>s</sub>⌉,&emsp;<i>t</i><sub>trip</sub> = <i>n t</i><sub>c</sub>/3600 h,&emsp;cost = (<i>t</i><sub>trip</sub>/24)·<i>R</i>",
    );
    content.table(summary_table(cx));
    let mut sections = Vec::new();
    for concept in &r.concepts.concepts {
        let Some(section) = SECTIONS.iter().find(|s| (s.draws)(&concept.detail)) else {
            continue;
        };
        let id = if section.own_id {
            section.name.to_string()
        } else {
            // kebab-case as every id of the report
            let slug = crate::domain::scoring::concept_slug(&concept.name);
            format!("concept-{}", slug.replace('_', "-"))
        };
        let checks = format!("checks-{id}");
        content.table(checks_table(cx, &checks, concept));
        let values = (section.build)(cx, concept, &mut content)?;
        let review = r
            .assessment
            .review
            .iter()
            .find(|rv| rv.name == concept.name)
            .map(|rv| rv.questions.clone())
            .unwrap_or_default();
        let review_words = review
            .iter()
            .map(|q| match q {
                crate::results::assessment::ReviewQuestion::DrillFloorHazard {
                    hazard,
                    rpm,
                    torque_nm,
                    ..
                } => Some(crate::present::decision::hazard(
                    *hazard, *rpm, *torque_nm, cx.units,
                )),
                _ => None,
            })
            .collect();
        sections.push(SectionValues {
            template: format!("chapters/concepts/{}.md.j2", section.name),
            name: concept.name.clone(),
            id,
            checks,
            concept: concept.clone(),
            review,
            review_words,
            values,
        });
    }
    let dynamic = dynamic::build(cx, &mut content)?;
    content.table(cost_benefit_table(cx));
    let band = &r.assessment.speed_band;
    Ok(content.with_values(context! {
        requirement_source => text::requirement_source(q.torque_source, q.speed_source, cx.units),
        interval_top => text::interval_end(r.concepts.interval.top_from),
        interval_bottom => text::interval_end(r.concepts.interval.bottom_from),
        resonance_bands => band
            .resonance_bands
            .iter()
            .map(|b| format!("{}–{} rpm", units::sig3(b.low_rpm), units::sig3(b.high_rpm)))
            .collect::<Vec<_>>(),
        concept_sections => sections,
        // each concept's money in a line: cost per well and its parts, the break-even, the net
        cost_lines => r
            .assessment
            .cost_benefit
            .iter()
            .map(crate::present::decision::cost_line)
            .collect::<Vec<_>>(),
        // today's practice: hours and money lost per trip, only with a lost time per event
        baseline_loss => match (r.assessment.baseline.lost_hours_per_trip, r.assessment.baseline.lost_usd_per_trip) {
            (Some(h), Some(usd)) => Some(format!(
                "{} h lost per trip, {} at the rig rate",
                units::sig3(h),
                crate::present::decision::money(usd)
            )),
            _ => None,
        },
        time_domain => dynamic,
    }))
}
