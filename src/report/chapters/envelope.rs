//! The operating envelope: per bit depth of the trip, the surface speed the connection
//! simulator needs per rotation pattern (eq. 5.30 beside it, as the thesis's criterion),
//! each concept's deliverable speed, torsion and heave limit, and operability over a trip
//! and a well weighted by the connections at each depth. The decision reads it.

use minijinja::context;

use super::{Chapter, Content, Context, Part};
use crate::present::operating_envelope as words;
use crate::present::units::{prose, Quantity as Q};
use crate::present::{tables, text};

pub const CHAPTER: Chapter = Chapter {
    name: "envelope",
    part: Part::Body,
    template: include_str!("../../../templates/chapters/envelope.md.j2"),
    includes: &[],
    build,
};

fn build(cx: &Context) -> Result<Content, String> {
    let mut content = Content::new();
    let Some(env) = &cx.result.envelope else {
        content.absent("envelope-requirement");
        content.absent("envelope-concepts");
        content.absent("envelope-operability");
        content.chart("envelope-speed", Ok(None))?;
        content.chart("envelope-heave", Ok(None))?;
        let why = cx
            .result
            .envelope_skipped
            .as_ref()
            .map(text::skipped)
            .unwrap_or_default();
        return Ok(content.with_values(context! { answer => Vec::<String>::new(), skipped => why }));
    };
    content.table(tables::envelope_requirement(env, cx.units));
    content.table(tables::envelope_concepts(env, cx.units));
    content.table(tables::envelope_operability(env));
    let charts = words::charts(env, cx.units);
    for id in ["envelope-speed", "envelope-heave"] {
        let svg = charts.iter().find(|ch| ch.id == id).map(|ch| ch.svg());
        content.chart(id, svg.transpose())?;
    }
    let first = env.depths.first().map(|d| d.bit_md_m).unwrap_or(0.0);
    let last = env.depths.last().map(|d| d.bit_md_m).unwrap_or(0.0);
    Ok(content.with_values(context! {
        answer => words::answer(env, cx.units),
        skipped => "",
        from => prose(first, Q::Length, cx.units),
        to => prose(last, Q::Length, cx.units),
        depths => env.depths.len(),
        runs => env.runs,
        diverged => env.diverged_runs,
        pressure_runs => env.pressure_runs,
        resolution => env.rpm_resolution,
        design_heave => prose(env.heave_height_m, Q::Displacement, cx.units),
        design_period => env.heave_period_s,
        excitations => env.excitations_per_rotation,
    }))
}
