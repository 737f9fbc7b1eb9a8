//! Scoring: the trade study's Table 11 with a weight slider per criterion, the score
//! equation of its method, weight stability and the Monte-Carlo rank probabilities.

use minijinja::context;
use serde::Serialize;

use super::{Chapter, Content, Context, Part};
use crate::present::document::{
    c, empty, num_col, text_col, Align, Cell, Column, Inline, Row, RowKind, Table, Widget,
};
use crate::present::text;
use crate::present::units;
use crate::report::plot::Bars;
use crate::scoring::{Method, ScoreResult, ScoreSource};

pub const CHAPTER: Chapter = Chapter {
    name: "scoring",
    part: Part::Body,
    template: include_str!("../../../templates/chapters/scoring.md.j2"),
    includes: &[],
    build,
};

/// Decimals of a method's score on the page (TOPSIS closeness is in [0, 1]).
pub fn score_decimals(method: Method) -> usize {
    match method {
        Method::Topsis => 4,
        Method::WeightedSum | Method::WeightedProduct => 3,
    }
}

/// Table 11: each criterion with its weight slider, raw and normalised weight and each
/// concept's score; the totals, the score and the page's live score and rank.
fn table11(sc: &ScoreResult, thesis_criteria: bool) -> Table {
    let mut columns = vec![
        text_col("Criterion"),
        Column {
            header: vec![Inline::Text("Weight".into())],
            align: Align::Center,
            wrap: false,
            screen_only: true,
        },
        num_col("Raw weight"),
        num_col("Normalised"),
    ];
    columns.extend(sc.concepts.iter().map(|n| num_col(n.clone())));
    let mut tb = Table::new("table11", Vec::new(), columns);
    for (i, crit) in sc.criteria.iter().enumerate() {
        let mut cells = vec![
            c(crit.name.clone()),
            Cell::new(vec![Inline::Widget(Widget::Slider {
                index: i,
                criterion: crit.name.clone(),
                value: crit.weight,
                max: (crit.weight * 2.0).max(10.0),
                step: 0.5,
            })]),
            c(units::group(&format!("{}", crit.weight))).with_id(format!("w{i}")),
            c(units::fixed(crit.normalised_weight, 3)).with_id(format!("nw{i}")),
        ];
        for (score, source) in crit.scores.iter().zip(&crit.sources) {
            let mark = if matches!(source, ScoreSource::Subjective) {
                ""
            } else {
                "*"
            };
            cells.push(c(format!("{}{mark}", units::fixed(*score, 1))));
        }
        tb.push(cells);
    }
    let footer = |label: &str, values: &[f64], d: usize| -> Row {
        let mut cells = vec![c(label), empty(), empty(), empty()];
        cells.extend(values.iter().map(|v| c(units::fixed(*v, d))));
        Row {
            cells,
            kind: RowKind::Total,
            screen_only: false,
        }
    };
    if sc.method == Method::WeightedSum && thesis_criteria {
        tb.push_row(footer("Total (as thesis Table 11 sums it)", &sc.totals, 1));
    }
    tb.push_row(footer(
        &format!("Score ({})", text::method_label(sc.method)),
        &sc.scores,
        score_decimals(sc.method),
    ));
    let live = |label: &str, prefix: &str| -> Row {
        let mut cells = vec![c(label), empty(), empty(), empty()];
        cells.extend((0..sc.concepts.len()).map(|j| empty().with_id(format!("{prefix}{j}"))));
        Row {
            cells,
            kind: RowKind::Total,
            screen_only: true,
        }
    };
    tb.push_row(live("Score (live)", "live-score-"));
    tb.push_row(live("Rank (live)", "live-rank-"));
    tb
}

fn stability_table(sc: &ScoreResult) -> Table {
    let mut tb = Table::new(
        "stability",
        Vec::new(),
        vec![
            text_col("Criterion"),
            num_col("Weight"),
            num_col("Holds from"),
            num_col("to"),
            text_col("First below"),
            text_col("First above"),
        ],
    );
    for row in &sc.stability {
        tb.push(vec![
            c(row.criterion.clone()),
            c(units::fixed(row.weight, 3)),
            c(units::fixed(row.lower_weight, 3)),
            c(units::fixed(row.upper_weight, 3)),
            c(row.winner_below.clone().unwrap_or_default()),
            c(row.winner_above.clone().unwrap_or_default()),
        ]);
    }
    tb
}

fn rank_table(sc: &ScoreResult) -> Table {
    let ranks = sc
        .rank_probabilities
        .iter()
        .map(Vec::len)
        .max()
        .unwrap_or(0);
    let mut columns = vec![text_col("Concept")];
    columns.extend((0..ranks).map(|k| num_col(format!("Rank {}", k + 1))));
    let mut tb = Table::new("rank-probabilities", Vec::new(), columns);
    for (j, p) in sc.rank_probabilities.iter().enumerate() {
        let mut cells = vec![c(sc.concepts.get(j).cloned().unwrap_or_default())];
        cells.extend(
            p.iter()
                .map(|v| c(format!("{} %", units::fixed(v * 100.0, 1)))),
        );
        while cells.len() < ranks + 1 {
            cells.push(empty());
        }
        tb.push(cells);
    }
    tb
}

/// Weight stability (`scoring.stability`): per criterion the normalised-weight range over
/// which the first-ranked concept stays first, the current weight marked.
fn stability_chart(sc: &ScoreResult) -> Result<Option<String>, String> {
    if sc.stability.is_empty() {
        return Ok(None);
    }
    let mut bars = Bars {
        x_label: "Normalised criterion weight [-]".into(),
        x_range: (0.0, 1.0),
        mark_label: "current weight".into(),
        ..Bars::default()
    };
    for (i, row) in sc.stability.iter().enumerate() {
        bars.categories.push(row.criterion.clone());
        bars.segments
            .push((i, row.lower_weight, row.upper_weight, 0));
        bars.marks.push((i, row.weight));
    }
    bars.legend
        .push((format!("{} stays first", sc.recommendation), 0));
    bars.svg().map(Some)
}

/// Monte-Carlo rank probabilities (`scoring.rank_probabilities[concept][rank]`) as stacked bars.
fn rank_chart(sc: &ScoreResult) -> Result<Option<String>, String> {
    let p = &sc.rank_probabilities;
    if p.is_empty() {
        return Ok(None);
    }
    let mut bars = Bars {
        x_label: "Share of the Monte-Carlo weight draws [%]".into(),
        x_range: (0.0, 100.0),
        ..Bars::default()
    };
    let ranks = p.iter().map(Vec::len).max().unwrap_or(0);
    for (i, (row, name)) in p.iter().zip(&sc.concepts).enumerate() {
        bars.categories.push(name.clone());
        let mut from = 0.0;
        for (k, x) in row.iter().enumerate() {
            let share = x * 100.0;
            bars.segments.push((i, from, from + share, k));
            from += share;
        }
    }
    for k in 0..ranks {
        bars.legend.push((format!("rank {}", k + 1), k));
    }
    bars.svg().map(Some)
}

/// A score the concept models derive, with where it comes from.
#[derive(Serialize)]
struct Derived {
    criterion: String,
    concept: String,
    score: f64,
    input: String,
    value: f64,
    subjective_score: f64,
}

fn build(cx: &Context) -> Result<Content, String> {
    let r = cx.result;
    let sc = &r.scoring;
    // the thesis's criteria unless the study gives its own
    let thesis_criteria = r
        .inputs
        .file
        .scoring
        .as_ref()
        .and_then(|s| s.criteria.as_ref())
        .is_none();
    let mut content = Content::new();
    match sc.method {
        Method::WeightedSum => content.equation_plain(
            "eq-score",
            "sec. 7.4",
            "S_j = sum_i w_i / (sum_k w_k) s_(i j)",
            "<i>S</i><sub><i>j</i></sub> = Σ<sub><i>i</i></sub> (<i>w</i><sub><i>i</i></sub>/Σ<sub><i>k</i></sub><i>w</i><sub><i>k</i></sub>) <i>s</i><sub><i>ij</i></sub>",
        ),
        Method::WeightedProduct => content.equation_plain(
            "eq-score",
            "weighted product",
            "S_j = product_i s_(i j)^(w_i \\/ sum_k w_k)",
            "<i>S</i><sub><i>j</i></sub> = Π<sub><i>i</i></sub> <i>s</i><sub><i>ij</i></sub><sup><i>w</i><sub><i>i</i></sub>/Σ<i>w</i><sub><i>k</i></sub></sup>",
        ),
        Method::Topsis => content.equation_plain(
            "eq-score",
            "TOPSIS",
            "S_j = D_j^- / (D_j^+ + D_j^-), quad D_j^(plus.minus) = sqrt(sum_i w_i^2 (r_i^(plus.minus) - r_(i j))^2), quad r_(i j) = s_(i j) / sqrt(sum_j s_(i j)^2)",
            "<i>S</i><sub><i>j</i></sub> = <i>D</i><sub><i>j</i></sub><sup>−</sup>/(<i>D</i><sub><i>j</i></sub><sup>+</sup> + <i>D</i><sub><i>j</i></sub><sup>−</sup>),&emsp;<i>D</i><sub><i>j</i></sub><sup>±</sup> = √Σ<sub><i>i</i></sub> <i>w</i><sub><i>i</i></sub>²(<i>r</i><sub><i>i</i></sub><sup>±</sup> − <i>r</i><sub><i>ij</i></sub>)²,&emsp;<i>r</i><sub><i>ij</i></sub> = <i>s</i><sub><i>ij</i></sub>/√Σ<sub><i>j</i></sub><i>s</i><sub><i>ij</i></sub>²",
        ),
    }
    content.table(table11(sc, thesis_criteria));
    content.table(stability_table(sc));
    content.chart("weight-stability", stability_chart(sc))?;
    content.chart("rank-probabilities", rank_chart(sc))?;
    if sc.rank_probabilities.is_empty() {
        content.absent("rank-probabilities");
    } else {
        content.table(rank_table(sc));
    }
    let mut derived = Vec::new();
    for crit in &sc.criteria {
        for (j, source) in crit.sources.iter().enumerate() {
            if let ScoreSource::Derived {
                input,
                value,
                subjective_score,
            } = source
            {
                derived.push(Derived {
                    criterion: crit.name.clone(),
                    concept: sc.concepts.get(j).cloned().unwrap_or_else(|| "?".into()),
                    score: crit.scores.get(j).copied().unwrap_or(f64::NAN),
                    input: input.clone(),
                    value: *value,
                    subjective_score: *subjective_score,
                });
            }
        }
    }
    let any_derived = sc.criteria.iter().any(|row| {
        row.sources
            .iter()
            .any(|s| !matches!(s, ScoreSource::Subjective))
    });
    Ok(content.with_values(context! {
        method => text::method_label(sc.method),
        normalisation => text::method_normalisation(sc.method),
        topsis => sc.method == Method::Topsis,
        thesis_criteria => thesis_criteria,
        any_derived => any_derived,
        derived => derived,
        samples => units::group(&sc.monte_carlo.as_ref().map_or(0, |m| m.samples).to_string()),
        notes => sc.notes.iter().map(text::scoring_note).collect::<Vec<_>>(),
    }))
}
