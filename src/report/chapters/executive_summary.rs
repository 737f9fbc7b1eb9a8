//! The executive summary: the question, the decision and the answer in plain words, the
//! numbers that carry it and what would change it. Before the contents, unnumbered.

use minijinja::context;
use serde::Serialize;

use super::{sensitivity, Chapter, Content, Context, Part};
use crate::concepts::{Check, CheckKind, Concept, ConceptDetail};
use crate::present::units::{self, Quantity as Q};
use crate::present::{self, text};
use crate::results::assessment::{Remedy, Verdict};
use crate::results::RotationPattern;

pub const CHAPTER: Chapter = Chapter {
    name: "executive-summary",
    part: Part::Front,
    template: include_str!("../../../templates/chapters/executive-summary.md.j2"),
    includes: &[],
    build,
};

/// A failed check and what it would take, for the template's words.
#[derive(Serialize)]
struct Failure {
    label: &'static str,
    kind: CheckKind,
    /// a speed check
    speed: bool,
    /// the PDM tool's power: only more or stronger motors give more
    downhole_power: bool,
    need: String,
    has: String,
    /// how much more capacity it takes: "12 %"
    more: String,
    /// the decision's remedies for this check, in words (only those possible: no stop
    /// shorter than nothing, no speed above the top drive's rating)
    remedies: Vec<String>,
    /// no remedy fits within the ratings
    no_remedy: bool,
}

fn failure(cx: &Context, concept: &Concept, k: &Check) -> Failure {
    let q = text::check_quantity(k.kind);
    let remedies: Vec<&Remedy> = cx
        .result
        .assessment
        .decision
        .fixes
        .iter()
        .filter(|f| f.concept == concept.name && f.check == k.kind)
        .flat_map(|f| f.remedies.iter())
        .collect();
    let no_remedy = remedies.contains(&&Remedy::NoneWithinRatings);
    Failure {
        label: text::check_label(k.kind),
        kind: k.kind,
        speed: k.kind.is_speed(),
        downhole_power: k.kind == CheckKind::Power
            && matches!(concept.detail, ConceptDetail::PdmTool(_)),
        need: cx.prose(k.requirement, q),
        has: cx.prose(k.capacity, q),
        more: if k.capacity > 0.0 {
            format!("{:.0} %", (k.requirement / k.capacity - 1.0) * 100.0)
        } else {
            "a capacity above zero".into()
        },
        remedies: if no_remedy {
            Vec::new()
        } else {
            remedies
                .iter()
                .map(|r| present::decision::remedy(k.kind, r, cx.units))
                .collect()
        },
        no_remedy,
    }
}

/// The criterion whose weight need change least (relatively) to put another concept first.
#[derive(Serialize)]
struct Flip {
    criterion: String,
    /// "more" or "less"
    direction: &'static str,
    bound: f64,
    weight: f64,
    winner: String,
}

fn nearest_flip(cx: &Context) -> Option<Flip> {
    let sc = &cx.result.scoring;
    let mut nearest: Option<(f64, Flip)> = None;
    for st in &sc.stability {
        let raw = sc.criteria.iter().find(|c| c.name == st.criterion)?.weight;
        let mut consider = |factor: f64, flip: Flip| {
            if factor.is_finite() && factor > 0.0 && nearest.as_ref().is_none_or(|n| factor < n.0) {
                nearest = Some((factor, flip));
            }
        };
        if let (Some(up), Some(who)) = (st.upper_raw_weight, st.winner_above.as_ref()) {
            if raw > 0.0 && up > raw {
                consider(
                    up / raw,
                    Flip {
                        criterion: st.criterion.clone(),
                        direction: "more",
                        bound: up,
                        weight: raw,
                        winner: who.clone(),
                    },
                );
            }
        }
        if let (Some(low), Some(who)) = (st.lower_raw_weight, st.winner_below.as_ref()) {
            if low > 0.0 && low < raw {
                consider(
                    raw / low,
                    Flip {
                        criterion: st.criterion.clone(),
                        direction: "less",
                        bound: low,
                        weight: raw,
                        winner: who.clone(),
                    },
                );
            }
        }
    }
    nearest.map(|n| n.1)
}

/// Where the time-domain simulation puts the speed against the simple calculation.
#[derive(Serialize)]
struct Simulated {
    /// "below" (on the safe side), "above" (use the higher speed), "slips" (at every speed)
    verdict: &'static str,
    simulated_rpm: Option<f64>,
    quasi_static_rpm: f64,
    /// how far below, as a share of the quasi-static speed
    below: Option<f64>,
    max_rpm: f64,
}

fn simulated(cx: &Context) -> Option<Simulated> {
    let sw = cx.result.dynamic.sweep.as_ref()?;
    let q = sw.quasi_static_min_rpm_t1?;
    let p = sw
        .patterns
        .iter()
        .find(|p| p.pattern == RotationPattern::Continuous)?;
    Some(Simulated {
        verdict: match p.simulated_min_rpm {
            Some(low) if low < q => "below",
            Some(_) => "above",
            None => "slips",
        },
        simulated_rpm: p.simulated_min_rpm,
        quasi_static_rpm: q,
        below: p.simulated_min_rpm.map(|low| 1.0 - low / q),
        max_rpm: sw.max_rpm,
    })
}

fn build(cx: &Context) -> Result<Content, String> {
    let r = cx.result;
    let m = &r.mechanics;
    let sum = &r.summary;
    let concepts = &r.concepts;
    let by_name = |n: &str| concepts.concept(n);
    let best = sum.ranked_first.as_deref().and_then(by_name);
    // the concept the decision names, when it passes every check and is worth it
    let decision = &r.assessment.decision;
    let pilot: Option<&Concept> = decision
        .verdict
        .concept()
        .filter(|_| !matches!(decision.verdict, Verdict::NotWorthIt { .. }))
        .filter(|n| decision.feasible.iter().any(|f| f == n))
        .and_then(by_name);
    let pilot_is_best = match (pilot, sum.ranked_first.as_deref()) {
        (Some(p), Some(b)) => p.name.eq_ignore_ascii_case(b),
        _ => false,
    };
    // the concepts that fall short, except the first ranked when the answer names it
    // feasibility and the failed checks are the decision's basis's (the operating envelope
    // where it ran), not the concept models' at the thesis's speed
    let basis = &r.assessment.basis;
    let on_basis = |c: &Concept| basis.concept(&c.name);
    let failing_others: Vec<&Concept> = concepts
        .concepts
        .iter()
        .filter(|c| !on_basis(c).map_or(c.feasible, |b| b.feasible))
        .filter(|c| {
            !sum.ranked_first
                .as_deref()
                .is_some_and(|b| b.eq_ignore_ascii_case(&c.name) && pilot.is_some())
        })
        .collect();
    let failures: std::collections::BTreeMap<&str, Vec<Failure>> = concepts
        .concepts
        .iter()
        .map(|c| {
            (
                c.name.as_str(),
                match on_basis(c) {
                    Some(b) => b
                        .checks
                        .iter()
                        .filter(|k| !k.pass)
                        .map(|k| failure(cx, c, k))
                        .collect(),
                    None => c.failed().map(|k| failure(cx, c, k)).collect(),
                },
            )
        })
        .collect();

    let mut content = Content::new();
    let mut rows: Vec<(&str, String)> = Vec::new();
    // the simulator's requirement first: the best physics decides
    // the decision's concept and speed where it names one, else the envelope's pick
    let envelope = r.envelope.as_ref().map(|e| &e.summary);
    let named = decision
        .recommended_rpm
        .zip(decision.verdict.concept())
        .filter(|_| decision.basis == crate::results::assessment::basis::BasisSource::Envelope);
    if let Some((rpm, concept)) = named.or_else(|| {
        envelope.and_then(|s| s.best_concept_required_rpm.zip(s.best_concept.as_deref()))
    }) {
        rows.push((
            "Speed the simulator needs at the most demanding bit depth",
            format!("{} ({concept}'s rotation)", cx.prose(rpm, Q::Rpm)),
        ));
    }
    if let Some(rpm) = m.windows.t1.min_rpm {
        rows.push((
            "The thesis's rule of thumb with the bit at total depth",
            cx.prose(rpm, Q::Rpm),
        ));
    }
    if let Some(t1) = m.windows.t1.duration_s {
        rows.push((
            "Time the heave needs to break the string loose",
            cx.prose(t1, Q::Time),
        ));
    }
    if let Some(b) = &r.assessment.speed_band.recommended {
        rows.push((
            "Speed band over the whole slip interval (the thesis's rule of thumb)",
            format!("{}–{} rpm", units::sig3(b.low_rpm), units::sig3(b.high_rpm)),
        ));
    }
    if let Some(n) = decision.net_usd_per_well {
        rows.push((
            "Net saving per well against today's practice",
            present::decision::money(n),
        ));
    }
    if let (Some(b), None) = (
        decision.break_even_lost_time_h,
        decision.lost_time_per_event_h,
    ) {
        rows.push((
            "Break-even rig time per stick-slip event",
            present::decision::lost_time(b),
        ));
    }
    if let (Some(p), Some(cost)) = (pilot, decision.cost_usd_per_well) {
        rows.push((
            "Cost of the concept the decision names, per well, capital included",
            format!("{} ({})", present::decision::money(cost), p.name),
        ));
    }
    if rows.is_empty() {
        content.absent("carrying-numbers");
    } else {
        content.key_values("carrying-numbers", rows);
    }
    let (flips, span) = sensitivity::decision_turns(cx);
    Ok(content.with_values(context! {
        question => text::QUESTION,
        // the operating envelope's answer: the speed the simulator needs per bit depth, the
        // concept that leaves the fewest connections to stick-slip (empty without one)
        envelope_answer => r
            .envelope
            .as_ref()
            .map(|e| {
                // the requirement per rotation pattern, which the decision above rests on;
                // the chapter has the rest
                crate::present::operating_envelope::answer_plain(e, cx.units)
                    .into_iter()
                    .take(1)
                    .collect::<Vec<_>>()
            })
            .unwrap_or_default(),
        well_kind => text::well_kind(r.inputs.well_kind),
        pilot => pilot,
        best => best,
        pilot_is_best => pilot_is_best,
        only_feasible => decision.only_feasible,
        none_feasible => decision.feasible.is_empty(),
        // the decision's sentences, headline first (the presentation layer's words of the
        // one typed decision, so that no two disagree)
        decision_sentences => present::decision::sentences(decision, cx.units),
        failing_others => failing_others,
        failures => failures,
        // by concept name: the bit depths where its rotation leaves the string slipping or
        // fails the torsional check (the envelope's basis)
        short_depths => concepts
            .concepts
            .iter()
            .map(|c| {
                (
                    c.name.as_str(),
                    on_basis(c)
                        .map(|b| {
                            b.short_at_md_m
                                .iter()
                                .map(|&md| cx.prose(md, Q::Length))
                                .collect::<Vec<_>>()
                        })
                        .unwrap_or_default(),
                )
            })
            .collect::<std::collections::BTreeMap<_, _>>(),
        nearest_flip => nearest_flip(cx),
        simulated => simulated(cx),
        decision_flips => flips,
        speed_span => span,
    }))
}
