//! Key results: the findings in one list, each concept's margins, and the headline numbers
//! with their keys in `study.json`.

use minijinja::context;

use super::{Chapter, Content, Context, Part};
use crate::present::document::{c, code, num_col, text_col, verdict, wrap_col, Cell, Table};
use crate::present::text;

pub const CHAPTER: Chapter = Chapter {
    name: "key-results",
    part: Part::Body,
    template: include_str!("../../../templates/chapters/key-results.md.j2"),
    includes: &[],
    build,
};

/// Each concept as sized: the check it has least margin on and the checks it fails.
pub fn margins_table(cx: &Context, id: &str) -> Table {
    let mut tb = Table::new(
        id,
        Vec::new(),
        vec![
            text_col("Concept"),
            num_col("Passes every check"),
            num_col("Smallest margin"),
            text_col("on check"),
            wrap_col("Failed checks"),
        ],
    );
    for concept in &cx.result.concepts.concepts {
        let small = concept.smallest_margin();
        let failed: Vec<&str> = concept
            .failed()
            .map(|k| text::check_label(k.kind))
            .collect();
        tb.push(vec![
            c(concept.name.clone()),
            verdict(concept.feasible),
            c(small.map_or("–".into(), |k| text::margin(k.margin))),
            c(small.map_or("", |k| text::check_label(k.kind))),
            c(if failed.is_empty() {
                "none".to_string()
            } else {
                failed.join(", ")
            }),
        ]);
    }
    tb
}

fn build(cx: &Context) -> Result<Content, String> {
    let r = cx.result;
    let m = &r.mechanics;
    let mut content = Content::new();
    content.table(margins_table(cx, "concept-margins"));
    let mut keys = Table::new(
        "key-numbers",
        Vec::new(),
        vec![
            text_col("Quantity"),
            num_col("Value"),
            text_col("study.json key"),
        ],
    );
    for k in &r.summary.key_numbers {
        let (label, q) = text::key_label(k.id);
        keys.push(vec![
            c(label),
            c(k.value.map_or("none required".into(), |v| cx.both(v, q))),
            Cell::new(vec![code(k.id.path())]),
        ]);
    }
    content.table(keys);
    let findings: Vec<String> = m
        .findings
        .iter()
        .filter(|f| !text::is_validity_finding(f))
        .map(|f| text::mechanics_finding(f, cx.units))
        .chain(
            r.concepts
                .findings
                .iter()
                .map(|f| text::concept_finding(f, cx.units)),
        )
        .collect();
    Ok(content.with_values(context! {
        answer => text::mechanics_answer(m),
        method => text::method_label(r.scoring.method),
        window_regime => text::window_regime(m.window_regime),
        findings => findings,
    }))
}
