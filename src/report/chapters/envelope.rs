//! The operating envelope: per bit depth of the trip, the surface speed the connection
//! simulator needs per rotation pattern (eq. 5.30 beside it, as the thesis's criterion),
//! each concept's deliverable speed, torsion and heave limit, and operability over a trip
//! and a well weighted by the connections at each depth. The decision reads it.

use minijinja::context;

use super::{Chapter, Content, Context, Part};
use crate::present::document::{c, num_col, text_col, wrap_col, Table};
use crate::present::operating_envelope as words;
use crate::present::text;
use crate::present::units::{prose, Quantity as Q};
use crate::results::operating_envelope::{OperatingEnvelope, PressureCheck};

pub const CHAPTER: Chapter = Chapter {
    name: "envelope",
    part: Part::Body,
    template: include_str!("../../../templates/chapters/envelope.md.j2"),
    includes: &[],
    build,
};

/// The requirement per bit depth: eq. 5.30, the simulated speed per pattern, the
/// resonance bands, the heave limits without rotation and of the bottom-hole pressure.
fn requirement_table(env: &OperatingEnvelope, cx: &Context) -> Table {
    let patterns = env.rotating_patterns();
    let mut columns = vec![
        text_col(&format!("Bit depth [{}]", cx.symbol(Q::Length))),
        num_col("Eq. 5.30 (thesis)"),
    ];
    for p in &patterns {
        columns.push(num_col(format!("Simulated: {}", words::pattern_short(p))));
    }
    columns.push(wrap_col(&format!(
        "Resonance bands (f_e = {})",
        env.excitations_per_rotation
    )));
    columns.push(num_col(format!(
        "No-rotation heave limit [{}]",
        cx.symbol(Q::Displacement)
    )));
    columns.push(num_col(format!(
        "BHP heave limit [{}]",
        cx.symbol(Q::Displacement)
    )));
    let mut tb = Table::new("envelope-requirement", Vec::new(), columns);
    for d in &env.depths {
        let mut row = vec![
            c(cx.number(d.bit_md_m, Q::Length)),
            c(d.quasi_static_rpm
                .map_or_else(|| "none needed".into(), |r| format!("{r:.0} rpm"))),
        ];
        for p in &patterns {
            row.push(c(d
                .patterns
                .iter()
                .find(|q| q.name == p.name())
                .map(|q| words::requirement_cell(q.status, q.min_rpm, env.rpm_max))
                .unwrap_or_default()));
        }
        row.push(c(words::bands_cell(&d.resonance_bands_rpm)));
        row.push(c(format!(
            "{}{}",
            if d.no_rotation_heave_limit_capped {
                "≥ "
            } else {
                ""
            },
            cx.number(d.no_rotation_max_heave_m, Q::Displacement)
        )));
        row.push(c(match (&env.pressure_check, d.bhp_limit_heave_m) {
            (PressureCheck::NoWindow, _) => "no window".to_string(),
            (_, Some(h)) => cx.number(h, Q::Displacement),
            (_, None) => "none".to_string(),
        }));
        tb.push(row);
    }
    tb
}

/// Each concept at each depth: its speed against the requirement, torsion, heave limit.
fn concepts_table(env: &OperatingEnvelope, cx: &Context) -> Table {
    let columns = vec![
        text_col(&format!("Bit depth [{}]", cx.symbol(Q::Length))),
        text_col("Concept"),
        num_col("Deliverable [rpm]"),
        text_col("Meets the requirement"),
        num_col("Bit stuck [%]"),
        num_col("Peak bit [rpm]"),
        num_col(format!("Peak torque / make-up [{}]", cx.symbol(Q::Torque))),
        num_col(format!("Heave limit [{}]", cx.symbol(Q::Displacement))),
        text_col("Limited by"),
        num_col("Operable [%]"),
        num_col("Eq. 5.30 [%]"),
    ];
    let mut tb = Table::new("envelope-concepts", Vec::new(), columns);
    for d in &env.depths {
        for k in &d.concepts {
            tb.push(vec![
                c(cx.number(d.bit_md_m, Q::Length)),
                c(k.name.clone()),
                c(format!("{:.0}", k.deliverable_rpm)),
                c(if k.meets_requirement { "yes" } else { "no" }),
                c(k.bit_stuck_share
                    .map_or_else(|| "–".into(), |s| format!("{:.0}", s * 100.0))),
                c(k.peak_bit_rpm
                    .map_or_else(|| "–".into(), |r| format!("{r:.0}"))),
                c(k.peak_torque_nm.map_or_else(
                    || "–".into(),
                    |q| {
                        format!(
                            "{} / {}",
                            cx.number(q, Q::Torque),
                            cx.number(k.make_up_torque_nm, Q::Torque)
                        )
                    },
                )),
                c(format!(
                    "{}{}",
                    if k.heave_limit_capped { "≥ " } else { "" },
                    cx.number(k.max_heave_m, Q::Displacement)
                )),
                c(words::limited_by_label(k.limited_by)),
                c(format!("{:.1}", k.operability * 100.0)),
                c(format!("{:.1}", k.operability_eq530 * 100.0)),
            ]);
        }
    }
    tb
}

/// Operability over a trip and a well on the envelope, beside eq. 5.30's.
fn operability_table(env: &OperatingEnvelope) -> Table {
    let o = &env.operability;
    let columns = vec![
        text_col(""),
        num_col("Trip [%]"),
        num_col("Trip, eq. 5.30 [%]"),
        num_col("Well [%]"),
        num_col("Well, eq. 5.30 [%]"),
        num_col("Stick-slip events per well"),
        text_col("Used on"),
    ];
    let pct = |v: f64| format!("{:.1}", v * 100.0);
    let mut tb = Table::new("envelope-operability", Vec::new(), columns);
    tb.push(vec![
        c("No rotation (today's practice)"),
        c(pct(o.no_rotation.trip)),
        c(pct(o.no_rotation.trip_eq530)),
        c(pct(o.no_rotation.well)),
        c(pct(o.no_rotation.well_eq530)),
        c(format!("{:.1}", o.no_rotation.events_per_well)),
        c("–"),
    ]);
    for k in &o.concepts {
        tb.push(vec![
            c(k.name.clone()),
            c(pct(k.shares.trip)),
            c(pct(k.shares.trip_eq530)),
            c(pct(k.shares.well)),
            c(pct(k.shares.well_eq530)),
            c(format!("{:.1}", k.shares.events_per_well)),
            c(match (k.on_drilling, k.on_trips) {
                (true, true) => "drilling and trips",
                (true, false) => "drilling connections",
                (false, true) => "trips",
                (false, false) => "nowhere",
            }),
        ]);
    }
    tb
}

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
    content.table(requirement_table(env, cx));
    content.table(concepts_table(env, cx));
    content.table(operability_table(env));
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
