//! The appendix: every verification row, the string-length and wave sweeps, and every point
//! of the RPM sweep.

use minijinja::context;

use super::{Chapter, Content, Context, Part};
use crate::present::document::{c, empty, num_col, text_col, verdict, Row, RowKind, Table};
use crate::present::units::{self, Quantity as Q};
use crate::present::{tables, text};

pub const VERIFICATION_ROWS: Chapter = Chapter {
    name: "verification-rows",
    part: Part::Appendix,
    template: include_str!("../../../templates/chapters/verification-rows.md.j2"),
    includes: &[],
    build: verification_rows,
};

pub const LENGTH_SWEEP: Chapter = Chapter {
    name: "length-sweep",
    part: Part::Appendix,
    template: include_str!("../../../templates/chapters/length-sweep.md.j2"),
    includes: &[],
    build: length_sweep,
};

pub const WAVE_SWEEP: Chapter = Chapter {
    name: "wave-sweep",
    part: Part::Appendix,
    template: include_str!("../../../templates/chapters/wave-sweep.md.j2"),
    includes: &[],
    build: wave_sweep,
};

pub const RPM_SWEEP: Chapter = Chapter {
    name: "rpm-sweep",
    part: Part::Appendix,
    template: include_str!("../../../templates/chapters/rpm-sweep.md.j2"),
    includes: &[],
    build: rpm_sweep,
};

fn verification_rows(cx: &Context) -> Result<Content, String> {
    let v = &cx.result.validation;
    let mut tb = Table::new(
        "validation-table",
        Vec::new(),
        vec![
            text_col("Source"),
            text_col("Quantity"),
            text_col("At"),
            num_col("Thesis"),
            num_col("This model"),
            num_col("Exact windows"),
            num_col("Difference"),
            num_col("Tolerance"),
            text_col("Unit"),
            num_col("Agrees"),
        ],
    );
    let four = |v: Option<f64>, none: &str| v.map_or(none.to_string(), |v| units::fixed(v, 4));
    for row in &v.rows {
        let diff = match (row.difference, row.difference_percent) {
            (Some(d), Some(p)) => format!("{} ({} %)", units::fixed(d, 4), units::fixed(p, 2)),
            (Some(d), None) => units::fixed(d, 4),
            _ => String::new(),
        };
        tb.push_row(Row {
            cells: vec![
                c(text::thesis_source(row.source)),
                c(text::validation_quantity(row.quantity)),
                c(text::validation_at(row)),
                c(four(row.thesis, "no upper limit")),
                c(four(row.ours, "unbounded")),
                c(four(row.exact, "")),
                c(diff),
                c(units::fixed(row.tolerance, 4)),
                c(row.unit.clone()),
                verdict(row.agrees),
            ],
            kind: if row.agrees {
                RowKind::Body
            } else {
                RowKind::Fail
            },
            screen_only: false,
        });
    }
    let mut content = Content::new();
    content.table(tb);
    Ok(content.with_values(context! {}))
}

fn length_sweep(cx: &Context) -> Result<Content, String> {
    let mut content = Content::new();
    content.table(tables::length_sweep(&cx.result.length_sweep, cx.units));
    Ok(content.with_values(context! {}))
}

fn wave_sweep(cx: &Context) -> Result<Content, String> {
    let sweeps = &cx.result.wave_sweeps;
    let lengths: Vec<f64> = sweeps
        .first()
        .map(|w| w.rows.iter().map(|r| r.length_m).collect())
        .unwrap_or_default();
    let mut columns = vec![text_col("Wave (height / period)")];
    columns.extend(lengths.iter().map(|l| num_col(cx.decimals(*l, Q::Length))));
    let mut tb = Table::new("wave-sweep", Vec::new(), columns);
    for w in sweeps {
        let mut cells = vec![c(format!(
            "{} / {}",
            cx.decimals(w.height_m, Q::Displacement),
            cx.decimals(w.period_s, Q::Time)
        ))];
        for k in 0..lengths.len() {
            cells.push(c(w
                .rows
                .get(k)
                .and_then(|r| r.windows.t1.min_rpm)
                .map_or("none required".into(), |v| units::fixed(v, 0))));
        }
        tb.push(cells);
    }
    let mut content = Content::new();
    content.table(tb);
    Ok(content.with_values(context! {}))
}

fn rpm_sweep(cx: &Context) -> Result<Content, String> {
    let mut content = Content::new();
    let Some(sw) = cx.result.dynamic.sweep.as_ref() else {
        content.absent("rpm-sweep");
        return Ok(content.with_values(context! {}));
    };
    let mut tb = Table::new(
        "rpm-sweep",
        Vec::new(),
        vec![
            text_col("Rotation pattern"),
            num_col("Top-drive speed [rpm]"),
            num_col("Axial slips"),
            num_col("Slips per cycle"),
            num_col(cx.header("Largest BHA speed", Q::Velocity)),
        ],
    );
    for p in &sw.patterns {
        for (k, q) in p.points.iter().enumerate() {
            tb.push(vec![
                if k == 0 {
                    c(text::pattern_name(&p.pattern, &p.concepts))
                } else {
                    empty()
                },
                c(units::fixed(q.rpm, 1)),
                c(q.axial_slips.to_string()),
                c(units::fixed(q.slips_per_cycle, 2)),
                c(cx.number(q.max_bha_axial_velocity_m_s, Q::Velocity)),
            ]);
        }
    }
    content.table(tb);
    Ok(content.with_values(context! {}))
}
