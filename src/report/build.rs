//! The report's words, written once: a [`StudyResult`] and its charts → one [`Document`]
//! that the HTML and the PDF renderers both write out. Numbers go through
//! [`crate::present::units`] (three significant figures in prose and summary tables, the unit
//! table's decimals in detailed tables, full precision in the verification appendix and
//! `study.json`); findings, labels and notes are [`crate::present::text`]'s sentences.

use crate::concepts::{Check, CheckKind, Concept, ConceptDetail};
use crate::mechanics::heave::WindowRegime;
use crate::present::document::{
    c, cite, code, emph, empty, math, num_col, row, strong, t, text_col, thesis_figure, verdict,
    wrap_col, xref, Block, Callout, CalloutKind, Cell, CodeBlock, Column, Document, Equation,
    Figure, Inline, KeyValue, Math, MathPart, Row, RowKind, Section, Table, Widget,
};
use crate::present::text;
use crate::present::units::{self, Quantity as Q, UnitSystem};
use crate::results::{RotationPattern, Skipped, StudyResult};
use crate::scoring::{Method, ScoreSource};

use super::charts::Chart;

/// Decimals of a method's score on the page (TOPSIS closeness is in [0, 1]).
pub fn score_decimals(method: Method) -> usize {
    match method {
        Method::Topsis => 4,
        Method::WeightedSum | Method::WeightedProduct => 3,
    }
}

/// The name of a unit system, for the reader.
fn system_name(u: UnitSystem) -> &'static str {
    match u {
        UnitSystem::Oilfield => "oilfield (ft, in, klbf, kft·lbf, psi, gpm, ppg)",
        UnitSystem::Si => "SI (m, mm, kN, kN·m, MPa, L/s, kg/m³)",
        UnitSystem::Metric => "metric (m, mm, kN, kN·m, bar, l/min, sg)",
    }
}

/// The result, its charts and the unit system, with the formatting shorthands every
/// section uses.
struct Ctx<'a> {
    r: &'a StudyResult,
    charts: &'a [Chart],
    u: UnitSystem,
}

impl Ctx<'_> {
    /// With the unit table's decimals, thousands grouped: "203.3 klbf", "32,474 lb".
    fn show(&self, v: f64, q: Q) -> String {
        if !v.is_finite() {
            return "–".into();
        }
        let n = self.num(v, q);
        match self.sym(q) {
            "" => n,
            "%" => format!("{n} %"),
            symbol => format!("{n} {symbol}"),
        }
    }
    /// Three significant figures: "203 klbf".
    fn prose(&self, v: f64, q: Q) -> String {
        units::prose(v, q, self.u)
    }
    /// Three significant figures, the other unit system beside: "203 klbf (904 kN)".
    fn both(&self, v: f64, q: Q) -> String {
        let a = self.prose(v, q);
        let b = units::prose(v, q, units::secondary(self.u));
        if a == b {
            a
        } else {
            format!("{a} ({b})")
        }
    }
    /// The number alone with the unit table's decimals, for a column headed with its unit.
    fn num(&self, v: f64, q: Q) -> String {
        if v.is_finite() {
            units::group(&units::number(v, q, self.u))
        } else {
            "–".into()
        }
    }
    /// The number in the other unit system.
    fn num2(&self, v: f64, q: Q) -> String {
        units::group(&units::number(v, q, units::secondary(self.u)))
    }
    fn sym(&self, q: Q) -> &'static str {
        units::unit(q, self.u).symbol
    }
    fn sym2(&self, q: Q) -> &'static str {
        units::unit(q, units::secondary(self.u)).symbol
    }
    /// "Name [unit]"
    fn head(&self, name: &str, q: Q) -> String {
        format!("{name} [{}]", self.sym(q))
    }
    fn opt(&self, v: Option<f64>, q: Q) -> String {
        match v {
            Some(v) => self.prose(v, q),
            None => "none required".into(),
        }
    }
    /// The chart `id` as a figure, when it was drawn.
    fn figure(&self, id: &str) -> Option<Block> {
        let chart = self.charts.iter().find(|c| c.id == id)?;
        Some(Block::Figure(Figure {
            id: chart.id.clone(),
            title: chart.title.clone(),
            caption: vec![t(chart.caption.clone())],
            number: 0,
        }))
    }
    fn figures(&self, s: &mut Section, ids: &[&str]) {
        for id in ids {
            if let Some(f) = self.figure(id) {
                s.push(f);
            }
        }
    }
}

/// Math with a value: `Markup` and `Value` parts.
fn parts(parts: &[(&'static str, Option<String>)]) -> Vec<MathPart> {
    let mut out = Vec::new();
    for (markup, value) in parts {
        if !markup.is_empty() {
            out.push(MathPart::Markup(markup));
        }
        if let Some(v) = value {
            out.push(MathPart::Value(v.clone()));
        }
    }
    out
}

fn eq(tag: &str, typst: Vec<MathPart>, html: Vec<MathPart>) -> Block {
    Block::Equation(Equation {
        tag: tag.to_string(),
        math: Math { typst, html },
    })
}

fn kv(id: &str, caption: &str, rows: Vec<(&str, String)>) -> Block {
    Block::KeyValue(KeyValue {
        id: id.to_string(),
        caption: vec![t(caption)],
        rows: rows
            .into_iter()
            .map(|(k, v)| (vec![t(k)], vec![t(v)]))
            .collect(),
        number: 0,
    })
}

/// Build the whole report.
pub fn build(r: &StudyResult, charts: &[Chart], units: UnitSystem) -> Result<Document, String> {
    let x = Ctx {
        r,
        charts,
        u: units,
    };
    let mut doc = Document::new(
        r.inputs.name.clone(),
        format!(
            "Heave-driven axial stick-slip during a connection · {} · study: {} · units: {}",
            r.generator,
            r.inputs.origin,
            system_name(units)
        ),
    );
    if let Some(w) = warnings(&x) {
        doc.top.push(w);
    }
    doc.front.push(executive_summary(&x));
    doc.body.push(key_results(&x));
    let mut inp = inputs(&x);
    let mut asm = Section::new(
        "assumptions-section",
        "The assumptions that shape the answer",
    );
    asm.push(assumptions_table(&x));
    inp.sub(asm);
    doc.body.push(inp);
    doc.body.push(torque_drag(&x));
    doc.body.push(axial(&x));
    doc.body.push(vibration(&x));
    doc.body.push(concepts(&x));
    doc.body.push(operability(&x));
    doc.body.push(surge_swab(&x));
    doc.body.push(scoring(&x));
    doc.body.push(sensitivity(&x));
    doc.body.push(verification(&x));
    doc.body.push(thesis_errors(&x));
    doc.appendix.push(appendix_verification(&x));
    doc.appendix.push(appendix_length_sweep(&x));
    doc.appendix.push(appendix_wave_sweeps(&x));
    if let Some(s) = appendix_rpm_sweep(&x) {
        doc.appendix.push(s);
    }
    doc.finish()
}

// ------------------------------------------------------------------ the top

/// Values outside their plausible range and the mechanics outside its validity.
fn warnings(x: &Ctx) -> Option<Block> {
    let mut items: Vec<Vec<Inline>> = Vec::new();
    for w in &x.r.inputs.warnings {
        let full = w.to_string();
        let first = full.lines().next().unwrap_or_default().to_string();
        items.push(vec![t(first)]);
    }
    for f in
        x.r.mechanics
            .findings
            .iter()
            .filter(|f| text::is_validity_finding(f))
    {
        items.push(vec![t(text::mechanics_finding(f, x.u))]);
    }
    if items.is_empty() {
        return None;
    }
    Some(Block::Callout(Callout {
        id: "warnings".into(),
        kind: CalloutKind::Warning,
        title: "Warnings".into(),
        blocks: vec![
            Block::Para(vec![t(
                "Read these before the numbers: values outside their plausible range, and where the model is outside its validity.",
            )]),
            Block::List(items),
        ],
    }))
}

/// What a failed check means and what it would take, in plain words.
fn gap(x: &Ctx, concept: &Concept, k: &Check) -> String {
    let q = text::check_quantity(k.kind);
    let need = x.prose(k.requirement, q);
    let has = x.prose(k.capacity, q);
    let more = if k.capacity > 0.0 {
        format!("{:.0} %", (k.requirement / k.capacity - 1.0) * 100.0)
    } else {
        "a capacity above zero".into()
    };
    match k.kind {
        CheckKind::ActivationTimeBudget => {
            let mut s = format!(
                "its stop and the twist restore take {need}, but only {has} (a quarter of the heave period) pass before the heave slows at the crest"
            );
            let ConceptDetail::SwivelSub(sw) = &concept.detail else {
                return s;
            };
            let room = sw.time_budget_s - sw.activation_stop_s;
            if room > 0.0 && sw.restore_time_s > 0.0 {
                // restore time = restored twist / speed: the speed that restores it in `room`
                let rpm = sw.operating_rpm * sw.restore_time_s / room;
                s.push_str(&format!(
                    "; it would take restoring the twist at {} instead of {}, or a stop shorter than {}",
                    x.prose(rpm, Q::Rpm),
                    x.prose(sw.operating_rpm, Q::Rpm),
                    x.prose((sw.time_budget_s - sw.restore_time_s).max(0.0), Q::Time)
                ));
            }
            s
        }
        CheckKind::Power if matches!(concept.detail, ConceptDetail::PdmTool(_)) => format!(
            "the string needs {need} and the sized stack delivers {has}: it would take {more} more power downhole, which only more or stronger motors give (no gear or arrangement changes power)"
        ),
        kind if kind.is_speed() => format!(
            "it turns the string at {has} where {need} is needed: it would take {more} more speed"
        ),
        kind => format!(
            "{} needs {need} against {has}: it would take {more} more",
            text::check_label(kind)
        ),
    }
}

/// "fails one check, the activation time budget: …": what fails and what it would take.
fn fails(x: &Ctx, concept: &Concept) -> String {
    let parts: Vec<String> = concept
        .failed()
        .map(|k| format!("{}: {}", text::check_label(k.kind), gap(x, concept, k)))
        .collect();
    let n = parts.len();
    format!(
        "fails {}, {}",
        if n == 1 {
            "one check".to_string()
        } else {
            format!("{n} checks")
        },
        parts.join("; ")
    )
}

fn executive_summary(x: &Ctx) -> Section {
    let r = x.r;
    let m = &r.mechanics;
    let sum = &r.summary;
    let mut s = Section::new("executive-summary", "Executive summary");
    s.para(vec![strong("The question. "), emph(text::QUESTION)]);

    // the speed
    let speed = match (m.window_regime, m.windows.t1.min_rpm) {
        (WindowRegime::NoWallContact, _) => {
            "The string does not touch the wall, so it cannot stick: no rotation is needed.".to_string()
        }
        (WindowRegime::NoAxialSlip, _) => format!(
            "In this sea state the heave ({} from crest to trough) cannot break the bottom of the string loose, so no rotation is needed.",
            x.prose(m.heave_height_m, Q::Displacement)
        ),
        (_, Some(rpm)) => {
            let mut s = format!(
                "Yes. With the bit at total depth, keep the string turning at {} or more at the top through the whole connection: as the rig passes mean sea level, the heave can break the bottom of the string loose within {}, and a slower string has not given back the twist that holds it by then.",
                x.prose(rpm, Q::Rpm),
                x.prose(m.windows.t1.duration_s.unwrap_or(f64::NAN), Q::Time)
            );
            let v = &r.vibration.min_rpm;
            if v.in_resonance_band && r.assessment.decision.band.is_none() {
                s.push_str(&format!(
                    " That speed makes the string resonate in torsion; the lowest speed above it that does not is {}.",
                    x.opt(v.lowest_resonance_free_rpm, Q::Rpm)
                ));
            }
            s
        }
        (_, None) => "The heave never breaks the bottom of the string loose fast enough to need a speed: no rotation is needed.".to_string(),
    };
    // the concept
    let concepts = &r.concepts;
    let by_name = |n: &str| concepts.concept(n);
    let pilot: Option<&Concept> = match sum.ranked_first.as_deref().and_then(by_name) {
        Some(best) if best.feasible => Some(best),
        _ => r
            .scoring
            .ranking
            .iter()
            .filter_map(|n| by_name(n))
            .find(|c| c.feasible)
            .or_else(|| concepts.concepts.iter().find(|c| c.feasible)),
    };
    let mut answer = vec![t(speed), t(" ")];
    match (pilot, sum.ranked_first.as_deref()) {
        (Some(p), Some(best)) if p.name.eq_ignore_ascii_case(best) => answer.push(t(format!(
            "{} is worth a pilot: the trade study ranks it first and, as sized, it passes every check.",
            p.name
        ))),
        (Some(p), best) => {
            let others = sum.feasible.len().saturating_sub(1);
            answer.push(t(format!(
                "{} is worth a pilot: {}.",
                p.name,
                if others == 0 {
                    "it is the only concept that passes every check as sized".to_string()
                } else {
                    "it passes every check as sized and ranks highest of those that do".to_string()
                }
            )));
            if let Some(best) = best.and_then(by_name) {
                answer.push(t(format!(
                    " The trade study ranks {} first, but as sized it {}.",
                    best.name,
                    fails(x, best)
                )));
            }
        }
        (None, _) => answer.push(t(
            "No concept passes every check as sized, so none is ready for a pilot as it stands.",
        )),
    }
    let decision = decision_sentences(x);
    let mut blocks = Vec::new();
    if let Some((first, rest)) = decision.split_first() {
        let mut d = vec![strong(first.clone())];
        for r in rest {
            d.push(t(format!(" {r}")));
        }
        blocks.push(Block::Para(d));
    }
    blocks.push(Block::Para(answer));
    if let Some(p) = pilot {
        blocks.push(Block::Para(vec![t(format!(
            "Under these conditions: this well ({} measured depth, {}, up to {:.0}° inclination), a regular heave of {} every {}, a rig rate of {} per day. The {} adds {} per connection on {} of the {} connections of a trip: {} and {} per trip.",
            x.prose(r.inputs.total_depth_m, Q::Length),
            text::well_kind(r.inputs.well_kind),
            r.inputs.max_inclination_deg,
            x.prose(r.inputs.heave_height_m, Q::Displacement),
            x.prose(r.inputs.heave_period_s, Q::Time),
            x.prose(concepts.rig_rate_usd_per_day, Q::Usd),
            p.name,
            x.prose(p.added_seconds_per_connection, Q::Time),
            p.connections_with_tool,
            p.connections_per_trip,
            x.prose(p.added_hours_per_trip, Q::Hours),
            x.prose(p.added_cost_per_trip_usd, Q::Usd),
        ))]));
    }
    let mut failing: Vec<Vec<Inline>> = Vec::new();
    for c in concepts.concepts.iter().filter(|c| !c.feasible) {
        let named = sum
            .ranked_first
            .as_deref()
            .is_some_and(|b| b.eq_ignore_ascii_case(&c.name) && pilot.is_some());
        if !named {
            failing.push(vec![t(format!("{} {}.", c.name, fails(x, c)))]);
        }
    }
    if !failing.is_empty() {
        blocks.push(Block::Para(vec![t(if failing.len() == 1 {
            "The other concept that falls short as sized:"
        } else {
            "The other concepts that fall short as sized:"
        })]));
        blocks.push(Block::List(failing));
    }
    s.push(Block::Callout(Callout {
        id: "answer".into(),
        kind: CalloutKind::Decision,
        title: "The answer".into(),
        blocks,
    }));

    // the numbers that carry it
    let mut rows: Vec<(&str, String)> = Vec::new();
    if let Some(rpm) = m.windows.t1.min_rpm {
        rows.push((
            "Speed the string must keep with the bit at total depth",
            x.prose(rpm, Q::Rpm),
        ));
    }
    if let Some(t1) = m.windows.t1.duration_s {
        rows.push((
            "Time the heave needs to break the string loose",
            x.prose(t1, Q::Time),
        ));
    }
    if let Some(b) = &r.assessment.decision.band {
        rows.push((
            "Speed band over the whole slip interval",
            format!("{}–{} rpm", units::sig3(b.low_rpm), units::sig3(b.high_rpm)),
        ));
    }
    if let Some(n) = r.assessment.decision.net_per_trip_usd {
        rows.push((
            "Net saving per trip against today's practice",
            x.prose(n, Q::Usd),
        ));
    }
    if let Some(p) = pilot {
        rows.push((
            "Cost of the recommended concept per trip",
            format!(
                "{} ({})",
                x.prose(p.added_cost_per_trip_usd, Q::Usd),
                p.name
            ),
        ));
    }
    if !rows.is_empty() {
        s.push(kv(
            "carrying-numbers",
            "The numbers that carry the answer (section 1 has more, each with its key in study.json).",
            rows,
        ));
    }

    // what would change it
    let mut change: Vec<Vec<Inline>> = Vec::new();
    if let (Some(best), Some(p)) = (sum.ranked_first.as_deref(), sum.first_rank_probability) {
        change.push(vec![t(format!(
            "The weights of the trade study: with the criteria weighted at random, {best} still ranks first in {} of the draws.",
            x.prose(p, Q::Fraction)
        ))]);
    }
    if let Some(sentence) = nearest_flip(x) {
        change.push(vec![t(sentence)]);
    }
    if r.assessment.speed_band.simulator_confirms.is_none() {
        if let Some(sentence) = simulated_margin(x) {
            change.push(vec![t(sentence)]);
        }
    }
    change.extend(decision_sensitivity(x).into_iter().map(|l| vec![t(l)]));
    if !change.is_empty() {
        s.para(vec![strong("What would change the answer.")]);
        s.push(Block::List(change));
    }
    s
}

/// The criterion whose weight need change least (relatively) to put another concept first.
fn nearest_flip(x: &Ctx) -> Option<String> {
    let sc = &x.r.scoring;
    let mut nearest: Option<(f64, String)> = None;
    for st in &sc.stability {
        let raw = sc.criteria.iter().find(|c| c.name == st.criterion)?.weight;
        let mut consider = |factor: f64, sentence: String| {
            if factor.is_finite() && factor > 0.0 && nearest.as_ref().is_none_or(|n| factor < n.0) {
                nearest = Some((factor, sentence));
            }
        };
        if let (Some(up), Some(who)) = (st.upper_raw_weight, st.winner_above.as_ref()) {
            if raw > 0.0 && up > raw {
                consider(
                    up / raw,
                    format!(
                        "The trade study's first place changes if \"{}\" weighs more than {} instead of {} (then {who} ranks first); no smaller change of one weight moves it.",
                        st.criterion,
                        units::sig3(up),
                        units::sig3(raw)
                    ),
                );
            }
        }
        if let (Some(low), Some(who)) = (st.lower_raw_weight, st.winner_below.as_ref()) {
            if low > 0.0 && low < raw {
                consider(
                    raw / low,
                    format!(
                        "The trade study's first place changes if \"{}\" weighs less than {} instead of {} (then {who} ranks first); no smaller change of one weight moves it.",
                        st.criterion,
                        units::sig3(low),
                        units::sig3(raw)
                    ),
                );
            }
        }
    }
    nearest.map(|n| n.1)
}

/// Where the time-domain simulation puts the speed against the simple calculation.
fn simulated_margin(x: &Ctx) -> Option<String> {
    let sw = x.r.dynamic.sweep.as_ref()?;
    let q = sw.quasi_static_min_rpm_t1?;
    let p = sw
        .patterns
        .iter()
        .find(|p| p.pattern == RotationPattern::Continuous)?;
    Some(match p.simulated_min_rpm {
        Some(low) if low < q => format!(
            "The dynamics: a time-domain simulation of the string in the slips stops slipping from {} of continuous rotation, {} below the {} of the simple calculation: that speed is on the safe side.",
            x.prose(low, Q::Rpm),
            x.prose(1.0 - low / q, Q::Fraction),
            x.prose(q, Q::Rpm)
        ),
        Some(low) => format!(
            "The dynamics: a time-domain simulation of the string in the slips needs {} of continuous rotation, more than the {} of the simple calculation: use the higher speed.",
            x.prose(low, Q::Rpm),
            x.prose(q, Q::Rpm)
        ),
        None => format!(
            "The dynamics: a time-domain simulation of the string in the slips still slips at the top of its speed sweep ({}): the {} of the simple calculation is not enough.",
            x.prose(sw.max_rpm, Q::Rpm),
            x.prose(q, Q::Rpm)
        ),
    })
}

// ------------------------------------------------------------------ 1 key results

fn key_results(x: &Ctx) -> Section {
    let r = x.r;
    let m = &r.mechanics;
    let mut s = Section::new("summary", "Key results");
    let mut findings: Vec<Vec<Inline>> = Vec::new();
    findings.push(vec![t(text::mechanics_answer(m))]);
    if !r.scoring.ranking.is_empty() {
        findings.push(vec![
            t(format!(
                "Trade study ({}): the ranking is {} (",
                text::method_label(r.scoring.method),
                r.scoring.ranking.join(" > ")
            )),
            xref("scoring"),
            t(")."),
        ]);
    }
    findings.push(vec![t(format!(
        "Window regime: {}.",
        text::window_regime(m.window_regime)
    ))]);
    if let Some(rpm2) = m.windows.t2.min_rpm {
        findings.push(vec![t(format!(
            "Over a crest or trough (T2 = {}) {} suffices.",
            x.prose(m.windows.t2.duration_s.unwrap_or(f64::NAN), Q::Time),
            x.prose(rpm2, Q::Rpm)
        ))]);
    } else if m.window_regime == WindowRegime::T2Unbounded {
        findings.push(vec![t(
            "x_crit is larger than the heave amplitude: over a crest the BHA can stay stuck, so T2 sets no requirement.",
        )]);
    }
    findings.push(vec![
        t(format!(
            "Rotation at 100 rpm removes {} of the axial drag at the peak heave velocity (thesis section 2.6.2, ",
            x.prose(m.drag_reduction_at_100_rpm, Q::Fraction)
        )),
        thesis_figure("5"),
        t(")."),
    ]);
    let v = &r.vibration.min_rpm;
    if v.in_resonance_band {
        findings.push(vec![
            t(format!(
                "The minimum speed for T1 lies in the resonance band of torsional mode {}; the lowest resonance-free speed above it is {} (",
                v.band_mode.map_or("?".into(), |k| k.to_string()),
                x.opt(v.lowest_resonance_free_rpm, Q::Rpm)
            )),
            xref("vibration"),
            t(")."),
        ]);
    }
    for f in m.findings.iter().filter(|f| !text::is_validity_finding(f)) {
        findings.push(vec![t(text::mechanics_finding(f, x.u))]);
    }
    for f in &r.concepts.findings {
        findings.push(vec![t(text::concept_finding(f, x.u))]);
    }
    s.push(Block::List(findings));

    let mut tb = Table::new(
        "concept-margins",
        vec![
            t("The three concepts as sized: the check each has least margin on, and the checks it fails ("),
            xref("concepts"),
            t(")."),
        ],
        vec![
            text_col("Concept"),
            num_col("Passes every check"),
            num_col("Smallest margin"),
            text_col("on check"),
            wrap_col("Failed checks"),
        ],
    );
    for concept in &r.concepts.concepts {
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
    s.push(Block::Table(tb));

    let mut keys = Table::new(
        "key-numbers",
        vec![t(
            "Key numbers of the mechanics, three significant figures; full precision under the key in study.json.",
        )],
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
            c(k.value.map_or("none required".into(), |v| x.both(v, q))),
            Cell::new(vec![code(k.id.path())]),
        ]);
    }
    s.push(Block::Table(keys));
    s
}

// ------------------------------------------------------------------ 2 inputs

fn inputs(x: &Ctx) -> Section {
    let r = x.r;
    let i = &r.inputs;
    let mut s = Section::new("inputs", "Inputs");
    let well = kv(
        "inputs-well",
        "The well.",
        vec![
            ("Trajectory", text::well_kind(i.well_kind).to_string()),
            ("Total depth (MD)", x.show(i.total_depth_m, Q::Length)),
            ("Kick-off point", x.show(i.kick_off_md_m, Q::Length)),
            ("End of build", x.show(i.end_of_build_md_m, Q::Length)),
            (
                "Largest inclination",
                x.show(i.max_inclination_deg, Q::Degrees),
            ),
            ("Friction factor", units::fixed(i.friction, 2)),
            ("Buoyancy factor", units::fixed(i.buoyancy_factor, 4)),
            ("Mud density", x.show(i.mud_density_kg_m3, Q::Density)),
            ("Calculation step", x.show(i.step_m, Q::Displacement)),
        ],
    );
    let sea = kv(
        "inputs-sea",
        "The sea state and the model.",
        vec![
            (
                "Wave height (crest to trough)",
                x.show(i.heave_height_m, Q::Displacement),
            ),
            ("Wave period", x.show(i.heave_period_s, Q::Time)),
            (
                "Peak heave velocity",
                x.show(r.mechanics.peak_heave_velocity_m_s, Q::Velocity),
            ),
            (
                "Restored share of the twist (eq. 5.30)",
                units::fixed(i.restore_fraction, 4),
            ),
            ("Windows", text::window_method(i.window_method).to_string()),
            ("Young's modulus E", x.show(i.youngs_modulus_pa, Q::Modulus)),
            ("Shear modulus G", x.show(i.shear_modulus_pa, Q::Modulus)),
            (
                "Steel density",
                units::pair(i.steel_density_kg_m3, Q::Density, x.u),
            ),
            ("Gravity", x.show(i.gravity_m_s2, Q::Acceleration)),
        ],
    );
    s.push(Block::Columns(vec![vec![well], vec![sea]]));

    let mut tb = Table::new(
        "string",
        vec![t("The drill string, from the bit upward.")],
        vec![
            text_col("Section"),
            num_col(x.head("Length", Q::Length)),
            num_col(x.head("OD", Q::Diameter)),
            num_col(x.head("ID", Q::Diameter)),
            num_col(x.head("Contact OD", Q::Diameter)),
            num_col(x.head("Weight in air", Q::LinearDensity)),
            num_col(x.head("Top MD", Q::Length)),
            num_col(x.head("Bottom MD", Q::Length)),
        ],
    );
    for sec in &i.sections {
        tb.push(vec![
            c(sec.name.clone()),
            c(x.num(sec.length, Q::Length)),
            c(x.num(sec.od, Q::Diameter)),
            c(x.num(sec.id, Q::Diameter)),
            c(x.num(sec.contact_od, Q::Diameter)),
            c(x.num(sec.weight_per_length, Q::LinearDensity)),
            c(x.num(sec.top_md, Q::Length)),
            c(x.num(sec.bottom_md, Q::Length)),
        ]);
    }
    s.push(Block::Table(tb));

    s.para(vec![strong("Assumptions.")]);
    s.push(Block::List(vec![
        vec![
            t("Soft-string torque and drag ("),
            cite("johancsik1984"),
            t("; thesis eqs. 4.3–4.9): no bending stiffness, friction on |N|, one friction factor axially and tangentially."),
        ],
        vec![t("The string hangs in the slips off bottom: no weight or torque on the bit.")],
        vec![t("A regular sinusoidal heave (eq. 5.22); the rig's own dynamics are ignored. Irregular seas (a JONSWAP spectrum, "), cite("hasselmann1973"), t(") are left to stickslip simulate.")],
        vec![t("x_crit = μ·Σ|N|/k with k = E·A/L of the top section over the whole length, as the thesis does (eq. 5.17); the tapered string in series is shown beside it.")],
        vec![t("The string is axially stuck while the surface torque builds up; the twist of eq. 5.28 is then given back at the top-drive speed (eq. 5.30).")],
    ]));
    s.para(vec![t(format!(
        "Units: {}. The model computes in SI; study.json and tables/*.csv hold every number in SI at full precision, under the key the tables name. Prose and summary tables give three significant figures, which is what the inputs support.",
        system_name(x.u)
    ))]);
    let config =
        ron::ser::PrettyConfig::new().extensions(ron::extensions::Extensions::IMPLICIT_SOME);
    let ron_text = ron::ser::to_string_pretty(&i.file, config)
        .unwrap_or_else(|e| format!("(the study file cannot be shown: {e})"));
    s.push(Block::Code(CodeBlock {
        summary: "The study file as read (after --set)".into(),
        text: ron_text,
    }));
    s
}

// ------------------------------------------------------------------ 3 torque & drag

fn torque_drag(x: &Ctx) -> Section {
    let r = x.r;
    let m = &r.mechanics;
    let mut s = Section::new("torque-drag", "Torque & drag");
    s.para(vec![
        t("Soft-string model ("),
        cite("johancsik1984"),
        t(format!(
            "; thesis eqs. 4.3–4.9) from the bit to the surface in {} steps. Element m carries the buoyed weight ",
            x.prose(r.inputs.step_m, Q::Displacement)
        )),
        math("w_b", "<i>w</i><sub>b</sub>"),
        t(", has the mean inclination "),
        math("macron(theta)", "<i>θ̄</i>"),
        t(", the inclination and azimuth changes "),
        math("Delta theta, Delta phi", "Δ<i>θ</i>, Δ<i>φ</i>"),
        t(" and the contact radius "),
        math("r", "<i>r</i>"),
        t("; "),
        math("F_(m-1), M_(m-1)", "<i>F</i><sub><i>m</i>−1</sub>, <i>M</i><sub><i>m</i>−1</sub>"),
        t(" are the tension and torque below it:"),
    ]);
    s.push(Block::Equation(Equation {
        tag: "4.3".into(),
        math: Math::plain(
            "F_m = F_(m-1) + w_b cos macron(theta) plus.minus mu N",
            "<i>F</i><sub><i>m</i></sub> = <i>F</i><sub><i>m</i>−1</sub> + <i>w</i><sub>b</sub> cos <i>θ̄</i> ± <i>μ</i><i>N</i>",
        ),
    }));
    s.push(Block::Equation(Equation {
        tag: "4.4".into(),
        math: Math::plain(
            "M_m = M_(m-1) + mu r N",
            "<i>M</i><sub><i>m</i></sub> = <i>M</i><sub><i>m</i>−1</sub> + <i>μ</i><i>r</i><i>N</i>",
        ),
    }));
    s.push(Block::Equation(Equation {
        tag: "4.5".into(),
        math: Math::plain(
            "N = sqrt((F_(m-1) Delta phi sin macron(theta))^2 + (w_b sin macron(theta) + F_(m-1) Delta theta)^2)",
            "<i>N</i> = √[(<i>F</i><sub><i>m</i>−1</sub> Δ<i>φ</i> sin <i>θ̄</i>)² + (<i>w</i><sub>b</sub> sin <i>θ̄</i> + <i>F</i><sub><i>m</i>−1</sub> Δ<i>θ</i>)²]",
        ),
    }));
    s.para(vec![t(format!(
        "With + hoisting, − lowering, and no friction term for the static string. The surface torque is {} on the thesis's basis (friction over the hoisting normal forces) and {} for pure off-bottom rotation (normal forces from the static tension); the hook load hoisting is {}.",
        x.both(m.surface_torque_nm, Q::Torque),
        x.both(m.surface_torque_rotating_nm, Q::Torque),
        x.both(m.surface_tension_hoist_n, Q::Force)
    ))]);
    x.figures(&mut s, &["tension", "normal", "torque"]);

    let mut tb = Table::new(
        "table2",
        vec![t("Key points of the string while hoisting, as the thesis's Table 2 lists them (the thesis's own numbers beside this model's are in "), xref("appendix-verification"), t(").")],
        vec![
            text_col("Point"),
            num_col(x.head("MD", Q::Length)),
            num_col(x.head("Tension", Q::Force)),
            num_col(format!("[{}]", x.sym2(Q::Force))),
            num_col(x.head("Torque", Q::Torque)),
            num_col(format!("[{}]", x.sym2(Q::Torque))),
            num_col(x.head("Normal force above", Q::ForcePerLength)),
            num_col(x.head("below", Q::ForcePerLength)),
        ],
    );
    for p in &m.key_points {
        let nf = |v: Option<f64>| v.map_or("–".into(), |v| x.num(v, Q::ForcePerLength));
        tb.push(vec![
            c(text::point_label(&p.label)),
            c(x.num(p.md_m, Q::Length)),
            c(x.num(p.tension_n, Q::Force)),
            c(x.num2(p.tension_n, Q::Force)),
            c(x.num(p.torque_nm, Q::Torque)),
            c(x.num2(p.torque_nm, Q::Torque)),
            c(nf(p.normal_above_n_per_m)),
            c(nf(p.normal_below_n_per_m)),
        ]);
    }
    s.push(Block::Table(tb));
    if m.lowering_compression.is_some() {
        s.push(Block::Note(vec![
            t("Lowering puts part of the string in compression, outside the soft-string model's validity: see the "),
            xref("warnings"),
            t("."),
        ]));
    }
    s
}

// ------------------------------------------------------------------ 4 axial stick-slip

fn axial(x: &Ctx) -> Section {
    let r = x.r;
    let m = &r.mechanics;
    let mut s = Section::new("axial", "Axial stick-slip");

    let mut a = Section::new("critical-displacement", "Critical displacement");
    a.para(vec![
        t("The string stays axially stuck until the heave has stretched it by the critical displacement: the summed static friction "),
        math("R_i = mu |N_i|", "<i>R</i><sub><i>i</i></sub> = <i>μ</i>|<i>N</i><sub><i>i</i></sub>|"),
        t(" over the axial stiffness of the top section over the whole length "),
        math("L_0", "<i>L</i><sub>0</sub>"),
        t(", as the thesis does, or from the surface torque "),
        math("M_s", "<i>M</i><sub>s</sub>"),
        t(" and the contact radius "),
        math("r", "<i>r</i>"),
        t(":"),
    ]);
    let k = x.show(m.axial_stiffness_n_per_m, Q::Stiffness);
    a.push(eq(
        "5.13",
        parts(&[("k = (E A) / L_0 = (E pi (\"OD\"^2 - \"ID\"^2)) / (4 L_0) =", Some(k.clone()))]),
        parts(&[("<i>k</i> = <i>EA</i>/<i>L</i><sub>0</sub> = <i>Eπ</i>(OD² − ID²)/(4<i>L</i><sub>0</sub>) = ", Some(k.clone()))]),
    ));
    let drag = x.show(m.total_drag_n, Q::Force);
    let xc = x.show(m.critical_displacement_m, Q::Displacement);
    a.push(eq(
        "5.17",
        parts(&[
            ("x_\"crit\" = (sum_(i=1)^n R_i) / k = mu / k sum_(i=1)^n |N_i| = (", Some(drag.clone())),
            (") / (", Some(k.clone())),
            (") =", Some(xc.clone())),
        ]),
        parts(&[
            ("<i>x</i><sub>crit</sub> = Σ<i>R</i><sub><i>i</i></sub>/<i>k</i> = (<i>μ</i>/<i>k</i>)·Σ|<i>N</i><sub><i>i</i></sub>| = ", Some(drag)),
            (" / ", Some(k)),
            (" = ", Some(xc)),
        ]),
    ));
    let xt = x.show(m.critical_displacement_torque_method_m, Q::Displacement);
    a.push(eq(
        "5.21",
        parts(&[("x_\"crit\" = M_s / (k r) = (M_s L_0) / (E A r) =", Some(xt.clone()))]),
        parts(&[("<i>x</i><sub>crit</sub> = <i>M</i><sub>s</sub>/(<i>kr</i>) = <i>M</i><sub>s</sub><i>L</i><sub>0</sub>/(<i>EAr</i>) = ", Some(xt))]),
    ));
    a.para(vec![t(format!(
        "With the whole tapered string in series (k = {}) x_crit = {}. The heave amplitude is A = {}.",
        x.show(m.axial_stiffness_series_n_per_m, Q::Stiffness),
        x.show(m.critical_displacement_series_m, Q::Displacement),
        x.show(r.heave.amplitude_m, Q::Displacement)
    ))]);
    s.sub(a);

    let mut w = Section::new("windows-section", "Windows");
    w.para(vec![t("The heave moves the string in the slips as")]);
    w.push(Block::Equation(Equation {
        tag: "5.22".into(),
        math: Math::plain(
            "Y(t) = A sin(omega t + phi), quad omega = (2 pi) / T_\"wave\"",
            "<i>Y</i>(<i>t</i>) = <i>A</i> sin(<i>ωt</i> + <i>φ</i>),&emsp;<i>ω</i> = 2π/<i>T</i><sub>wave</sub>",
        ),
    }));
    w.para(vec![
        t("The fastest window "),
        math("T_1", "<i>T</i><sub>1</sub>"),
        t(" is centred on mean sea level (from "),
        math(
            "Y = -x_\"crit\" \\/ 2",
            "<i>Y</i> = −<i>x</i><sub>crit</sub>/2",
        ),
        t(" to "),
        math(
            "Y = +x_\"crit\" \\/ 2",
            "<i>Y</i> = +<i>x</i><sub>crit</sub>/2",
        ),
        t("); the slowest, "),
        math("T_2", "<i>T</i><sub>2</sub>"),
        t(", sticks at "),
        math(
            "Y = A - x_\"crit\"",
            "<i>Y</i> = <i>A</i> − <i>x</i><sub>crit</sub>",
        ),
        t(" on the way up, passes the crest and slips at "),
        math(
            "Y = A - 2 x_\"crit\"",
            "<i>Y</i> = <i>A</i> − 2<i>x</i><sub>crit</sub>",
        ),
        t(". In closed form (this program; the thesis searched a 0.05 s grid):"),
    ]);
    w.push(Block::Equation(Equation {
        tag: "exact".into(),
        math: Math::plain(
            "T_1 = (2 arcsin(x_\"crit\" \\/ 2A)) / omega, quad T_2 = (pi - arcsin(1 - 2 x_\"crit\" \\/ A) - arcsin(1 - x_\"crit\" \\/ A)) / omega",
            "<i>T</i><sub>1</sub> = 2 arcsin(<i>x</i><sub>crit</sub>/2<i>A</i>)/<i>ω</i>,&emsp;<i>T</i><sub>2</sub> = [π − arcsin(1 − 2<i>x</i><sub>crit</sub>/<i>A</i>) − arcsin(1 − <i>x</i><sub>crit</sub>/<i>A</i>)]/<i>ω</i>",
        ),
    }));
    w.para(vec![
        t("finite while "),
        math("x_\"crit\" < 2A", "<i>x</i><sub>crit</sub> &lt; 2<i>A</i>"),
        t(" and "),
        math("x_\"crit\" < A", "<i>x</i><sub>crit</sub> &lt; <i>A</i>"),
        t(" respectively."),
    ]);
    x.figures(&mut w, &["heave"]);
    let mut tb = Table::new(
        "windows",
        vec![t(format!(
            "The critical windows and the minimum speed each asks for (eq. 5.30), exact and with the thesis's grid search; the study uses {}.",
            text::window_method(m.window_method)
        ))],
        vec![
            text_col("Window"),
            text_col("Method"),
            num_col("Length [s]"),
            num_col("Minimum speed [rpm]"),
        ],
    );
    let opt_s = |v: Option<f64>| v.map_or("unbounded".into(), |v| units::fixed(v, 3));
    let opt_rpm = |v: Option<f64>| v.map_or("none required".into(), |v| units::fixed(v, 0));
    // each window by the exact solution, then by the thesis's grid
    for (window, exact_s, exact_rpm, grid_s, grid_rpm) in [
        (
            "T1 (fastest, across mean sea level)",
            m.windows_exact.t1.duration_s,
            m.windows_exact.t1.min_rpm,
            m.windows_thesis_grid.t1.duration_s,
            m.windows_thesis_grid.t1.min_rpm,
        ),
        (
            "T2 (slowest, over a crest)",
            m.windows_exact.t2.duration_s,
            m.windows_exact.t2.min_rpm,
            m.windows_thesis_grid.t2.duration_s,
            m.windows_thesis_grid.t2.min_rpm,
        ),
    ] {
        tb.push(vec![
            c(window),
            c("exact"),
            c(opt_s(exact_s)),
            c(opt_rpm(exact_rpm)),
        ]);
        tb.push(vec![
            empty(),
            c("thesis grid"),
            c(opt_s(grid_s)),
            c(opt_rpm(grid_rpm)),
        ]);
    }
    w.push(Block::Table(tb));
    s.sub(w);

    let mut tw = Section::new("twist", "Twist and the minimum speed");
    tw.para(vec![
        t("The twist at the surface torque sums the element torques "),
        math("T_i", "<i>T</i><sub><i>i</i></sub>"),
        t(" over the polar moments "),
        math("J_k", "<i>J</i><sub><i>k</i></sub>"),
        t(" of their sections; the top drive must give back the share "),
        math("f", "<i>f</i>"),
        t(" of it (the thesis: two thirds) within the shortest window "),
        math("t_\"as,min\"", "<i>t</i><sub>as,min</sub>"),
        t(":"),
    ]);
    let twist = format!(
        "{} = {} turns",
        x.show(m.twist_rad, Q::Angle),
        units::fixed(m.twist_rad / std::f64::consts::TAU, 2)
    );
    tw.push(eq(
        "5.28",
        parts(&[("theta = integral_0^\"TD\" (T(x)) / (J(x) G(x)) dif x = sum_(i=1)^n (Delta L dot T_i) / (J_k dot G) =", Some(twist.clone()))]),
        parts(&[("<i>θ</i> = ∫<sub>0</sub><sup>TD</sup> <i>T</i>(<i>x</i>)/(<i>J</i>(<i>x</i>)<i>G</i>(<i>x</i>)) d<i>x</i> = Σ Δ<i>L</i>·<i>T</i><sub><i>i</i></sub>/(<i>J</i><sub><i>k</i></sub><i>G</i>) = ", Some(twist))]),
    ));
    let f = units::fixed(m.restore_fraction, 4);
    let rpm = x.opt(m.windows.t1.min_rpm, Q::Rpm);
    tw.push(eq(
        "5.30",
        parts(&[
            (
                "\"RPM\" > f dot (theta / (2 pi)) dot 60 / t_\"as,min\" =",
                Some(rpm.clone()),
            ),
            (", quad f =", Some(f.clone())),
        ]),
        parts(&[
            (
                "RPM > <i>f</i>·(<i>θ</i>/2π)·60/<i>t</i><sub>as,min</sub> = ",
                Some(rpm),
            ),
            (",&emsp;<i>f</i> = ", Some(f)),
        ]),
    ));
    s.sub(tw);

    let mut len = Section::new("string-length", "String length");
    len.para(vec![
        t("The same quantities over the string lengths of the sweep; every number is in "),
        xref("length-sweep"),
        t(" ("),
        xref("appendix-length-sweep"),
        t(")."),
    ]);
    x.figures(
        &mut len,
        &[
            "xcrit_length",
            "windows_length",
            "rpm_length",
            "twist_length",
        ],
    );
    s.sub(len);

    let mut wv = Section::new("waves", "Several waves");
    wv.para(vec![
        t("The minimum speed for each wave of the sweep; every number is in "),
        xref("wave-sweep"),
        t(" ("),
        xref("appendix-wave-sweeps"),
        t(")."),
    ]);
    x.figures(&mut wv, &["rpm_waves", "t1_waves"]);
    s.sub(wv);

    let mut dr = Section::new("drag-reduction-section", "Rotation reduces axial drag");
    dr.para(vec![
        t("Rotating the string turns the friction force towards the circumference, so less of it acts axially against the heave (thesis section 2.6.2, "),
        thesis_figure("5"),
        t(")."),
    ]);
    x.figures(&mut dr, &["drag_reduction"]);
    let mut tb = Table::new(
        "drag-reduction",
        vec![t("Share of the axial drag removed by rotation at the peak heave velocity, every 50 rpm (every point: tables/drag_reduction.csv).")],
        vec![num_col("Top-drive speed [rpm]"), num_col("Axial drag removed [%]")],
    );
    for p in m
        .drag_reduction_curve
        .iter()
        .filter(|p| (p.rpm / 50.0 - (p.rpm / 50.0).round()).abs() < 1e-9)
    {
        tb.push(vec![
            c(units::fixed(p.rpm, 0)),
            c(units::fixed(p.reduction * 100.0, 1)),
        ]);
    }
    dr.push(Block::Table(tb));
    s.sub(dr);
    s
}

// ------------------------------------------------------------------ 5 vibration

fn vibration(x: &Ctx) -> Section {
    let r = x.r;
    let v = &r.vibration;
    let mut s = Section::new("vibration", "Torsional vibration");
    s.para(vec![
        t("Damped torsional wave model over every string section ("),
        cite("dareing1968"),
        t("; thesis chapter 6), with the torsional rigidity "),
        math("J G", "<i>JG</i>"),
        t(", damping "),
        math("gamma", "<i>γ</i>"),
        t(" per length and inertia "),
        math("rho_theta = J G \\/ c^2", "<i>ρ</i><sub><i>θ</i></sub> = <i>JG</i>/<i>c</i>²"),
        t(format!(
            " per length; {}, excitation ratio f_e = {} per rotation, shear-wave speed c_s = {} ({}):",
            text::bit_condition(&v.bit),
            units::sig3(v.excitations_per_rotation),
            x.prose(v.shear_wave_speed_m_s, Q::Velocity),
            text::wave_speed_source(v.shear_wave_speed_source)
        )),
    ]);
    s.push(Block::Equation(Equation {
        tag: "6.35".into(),
        math: Math::plain(
            "J G (partial^2 theta) / (partial x^2) = gamma (partial theta) / (partial t) + rho_theta (partial^2 theta) / (partial t^2)",
            "<i>JG</i> ∂²<i>θ</i>/∂<i>x</i>² = <i>γ</i> ∂<i>θ</i>/∂<i>t</i> + <i>ρ</i><sub><i>θ</i></sub> ∂²<i>θ</i>/∂<i>t</i>²",
        ),
    }));
    match v.analytic_formula {
        crate::mechanics::vibration::analysis::AnalyticFormula::FixedFixed => {
            s.push(Block::Equation(Equation {
                tag: "6.61".into(),
                math: Math::plain(
                    "\"RPM\"_n = f_theta / f_e dot 60 = c_s / (2 L \\/ n) dot 1 / f_e dot 60",
                    "RPM<sub><i>n</i></sub> = (<i>f</i><sub><i>θ</i></sub>/<i>f</i><sub>e</sub>)·60 = <i>c</i><sub>s</sub>/(2<i>L</i>/<i>n</i>)·60/<i>f</i><sub>e</sub>",
                ),
            }))
        }
        crate::mechanics::vibration::analysis::AnalyticFormula::FreeFixed => {
            s.push(Block::Equation(Equation {
                tag: "free bit".into(),
                math: Math::plain(
                    "\"RPM\"_n = ((2n - 1) c_s) / (4 L) dot 1 / f_e dot 60",
                    "RPM<sub><i>n</i></sub> = (2<i>n</i> − 1)<i>c</i><sub>s</sub>/(4<i>L</i>)·60/<i>f</i><sub>e</sub>",
                ),
            }))
        }
    }
    let mr = &v.min_rpm;
    let verdict_text = match mr.min_rpm_t1 {
        None => "There is no minimum speed for T1, so nothing to check for resonance.".to_string(),
        Some(rpm) if mr.in_resonance_band => format!(
            "The minimum speed for T1, {}, lies in the resonance band of mode {}; the lowest resonance-free speed above it is {}.",
            x.prose(rpm, Q::Rpm),
            mr.band_mode.map_or("?".into(), |k| k.to_string()),
            x.opt(mr.lowest_resonance_free_rpm, Q::Rpm)
        ),
        Some(rpm) => format!(
            "The minimum speed for T1, {}, lies outside every resonance band (±{} around each mode).",
            x.prose(rpm, Q::Rpm),
            x.prose(v.resonance_margin, Q::Fraction)
        ),
    };
    let top = match v.top {
        crate::domain::vibration::TopCondition::Fixed => {
            "The top is held fixed (an infinitely stiff, heavy rig).".to_string()
        }
        crate::domain::vibration::TopCondition::Rig { inertia, stiffness } => format!(
            "At the top the rig turns on the stiffness of the slips and drill floor: its mass moment of inertia M_θ = {} kg·m² and stiffness k_θ = {} N·m/rad (vibration.top_inertia and vibration.top_stiffness; eq. 6.36).",
            units::sig3(inertia),
            units::sig3(stiffness)
        ),
    };
    s.para(vec![t(top), t(" "), t(verdict_text)]);
    x.figures(
        &mut s,
        &["vibration_response", "vibration_shape", "modes_length"],
    );

    let mut modes = Table::new(
        "modes",
        vec![t(format!(
            "The undamped natural modes of the string as top-drive speed, the analytic approximation beside ({}).",
            text::analytic_formula(v.analytic_formula)
        ))],
        vec![
            num_col("Mode"),
            num_col("Frequency [Hz]"),
            num_col("Speed [rpm]"),
            num_col("Analytic [rpm]"),
            text_col("Dominant section"),
        ],
    );
    for (k, md) in v.modes.iter().enumerate() {
        modes.push(vec![
            c(md.mode.to_string()),
            c(units::fixed(md.frequency_hz, 4)),
            c(units::fixed(md.rpm, 1)),
            c(v.analytic_rpm
                .get(k)
                .map_or(String::new(), |a| units::fixed(*a, 1))),
            c(md.dominant_section.clone()),
        ]);
    }
    s.push(Block::Table(modes));
    let bands: Vec<String> = v
        .resonance_bands
        .iter()
        .map(|b| {
            format!(
                "{:.0}–{:.0} rpm (mode {})",
                b.from_rpm,
                b.to_rpm,
                b.mode.map_or("?".into(), |k| k.to_string())
            )
        })
        .collect();
    s.push(Block::Note(vec![t(format!(
        "Resonance bands (±{}): {}.",
        x.prose(v.resonance_margin, Q::Fraction),
        if bands.is_empty() {
            "none in the analysed range".to_string()
        } else {
            bands.join(", ")
        }
    ))]));
    let notes: Vec<Vec<Inline>> = text::vibration_notes(v)
        .into_iter()
        .map(|n| vec![t(n)])
        .collect();
    s.push(Block::List(notes));

    let t9 = &r.table9;
    let mut sub = Section::new(
        "table9-section",
        "Modes against string length: the thesis's Table 9",
    );
    sub.para(vec![t(format!(
        "The thesis's Table 9 on its own base case, with the thesis's Table 8 shear modulus ({}) and wave speed ({}) instead of the study's; a row agrees within ±{}.",
        x.prose(t9.shear_modulus_pa, Q::Modulus),
        x.prose(t9.shear_wave_speed_m_s, Q::Velocity),
        x.prose(t9.tolerance_rpm, Q::Rpm)
    ))]);
    x.figures(&mut sub, &["table9"]);
    let mut tb = Table::new(
        "table9",
        vec![t("The thesis's Table 9 beside this model and eq. 6.61. The thesis's cps are its rounded RPM × f_e / 60.")],
        vec![
            num_col(x.head("Length", Q::Length)),
            num_col("Mode"),
            num_col("Thesis [cps]"),
            num_col("This model [Hz]"),
            num_col("Thesis [rpm]"),
            num_col("This model [rpm]"),
            num_col("Difference [rpm]"),
            num_col("Eq. 6.61 [rpm]"),
            num_col("Agrees"),
        ],
    );
    for row in &t9.rows {
        let o = |v: Option<f64>, d: usize| v.map_or("–".into(), |v| units::fixed(v, d));
        tb.push(vec![
            c(x.num(row.length_ft * crate::units::M_PER_FT, Q::Length)),
            c(row.mode.to_string()),
            c(units::fixed(row.thesis_hz, 2)),
            c(o(row.ours_hz, 4)),
            c(units::fixed(row.thesis_rpm, 0)),
            c(o(row.ours_rpm, 1)),
            c(o(row.difference_rpm, 1)),
            c(o(row.analytic_rpm, 1)),
            verdict(row.agrees),
        ]);
    }
    sub.push(Block::Table(tb));
    s.sub(sub);
    s
}

// ------------------------------------------------------------------ 6 concepts

fn checks_table(x: &Ctx, id: &str, concept: &Concept) -> Block {
    let mut tb = Table::new(
        id,
        vec![t(format!(
            "{}: each requirement against the capacity; margin = capacity / requirement − 1.",
            concept.name
        ))],
        vec![
            text_col("Check"),
            num_col("Requirement"),
            num_col("Capacity"),
            num_col("Margin"),
            num_col("Passes"),
        ],
    );
    for k in &concept.checks {
        let q = text::check_quantity(k.kind);
        let mut r = row(vec![
            c(text::check_label(k.kind)),
            c(x.show(k.requirement, q)),
            c(x.show(k.capacity, q)),
            c(text::margin(k.margin)),
            verdict(k.pass),
        ]);
        if !k.pass {
            r.kind = RowKind::Fail;
        }
        tb.push_row(r);
    }
    Block::Table(tb)
}

fn concepts(x: &Ctx) -> Section {
    let r = x.r;
    let cr = &r.concepts;
    let q = &cr.requirements;
    let mut s = Section::new("concepts", "Concepts");
    s.para(vec![t(format!(
        "What the mechanics asks of a tool: {} at the PDM tool's install depth of {}, a surface torque of {}, {} and {} ({}). Axial slip is possible with the bit between {} and {} MD (from the {} to the {}); stands of {}, a rig rate of {} per day.",
        x.prose(q.torque_at_install_depth_nm, Q::Torque),
        x.prose(q.install_depth_m, Q::Length),
        x.prose(q.surface_torque_nm, Q::Torque),
        x.prose(q.required_rpm, Q::Rpm),
        x.prose(q.power_w, Q::Power),
        text::requirement_source(q.torque_source, q.speed_source, x.u),
        x.prose(cr.interval.top_md_m, Q::Length),
        x.prose(cr.interval.bottom_md_m, Q::Length),
        text::interval_end(cr.interval.top_from),
        text::interval_end(cr.interval.bottom_from),
        x.prose(cr.stand_length_m, Q::Length),
        x.prose(cr.rig_rate_usd_per_day, Q::Usd),
    ))]);
    speed_band_block(x, &mut s);
    s.para(vec![
        t("Connection time and cost per trip (thesis chapter 8), for "),
        math("t_c", "<i>t</i><sub>c</sub>"),
        t(" seconds added on each of the "),
        math("n", "<i>n</i>"),
        t(" connections in the slip interval of length "),
        math("L", "<i>L</i>"),
        t(" in stands of "),
        math("L_s", "<i>L</i><sub>s</sub>"),
        t(", at the rig rate "),
        math("R", "<i>R</i>"),
        t(" per day:"),
    ]);
    s.push(Block::Equation(Equation {
        tag: "ch. 8".into(),
        math: Math::plain(
            "n = ceil(L / L_s), quad t_\"trip\" = (n t_c) / 3600 \" h\", quad \"cost\" = t_\"trip\" / 24 dot R",
            "<i>n</i> = ⌈<i>L</i>/<i>L</i><sub>s</sub>⌉,&emsp;<i>t</i><sub>trip</sub> = <i>n t</i><sub>c</sub>/3600 h,&emsp;cost = (<i>t</i><sub>trip</sub>/24)·<i>R</i>",
        ),
    }));
    let mut tb = Table::new(
        "concept-summary",
        vec![t("The three concepts: whether each passes every check, and what it costs in time, money and weight.")],
        vec![
            text_col("Concept"),
            num_col("Passes every check"),
            num_col("Added per connection [s]"),
            num_col("Connections with the tool / per trip"),
            num_col("Added per trip [h]"),
            num_col("Cost per trip [USD]"),
            num_col("Installation per trip [h]"),
            num_col(x.head("Gross weight", Q::Mass)),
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
            c(x.num(concept.gross_weight_kg, Q::Mass)),
        ]);
    }
    s.push(Block::Table(tb));

    for concept in &cr.concepts {
        let mut sub = match &concept.detail {
            ConceptDetail::PdmTool(pdm) => pdm_tool(x, concept, pdm),
            ConceptDetail::SwivelSub(sw) => swivel_sub(x, concept, sw),
            ConceptDetail::RotatingIrn(irn) => rotating_irn(x, concept, irn),
            ConceptDetail::Custom(d) => custom_concept(x, concept, Some(d)),
            ConceptDetail::None => custom_concept(x, concept, None),
        };
        review_block(x, &mut sub, &concept.name);
        s.sub(sub);
    }
    s.sub(dynamic_check(x));
    if let Some(sw) = rpm_sweep_section(x) {
        s.sub(sw);
    }
    s.sub(cost_benefit(x));
    s
}

fn pdm_tool(x: &Ctx, concept: &Concept, pdm: &crate::concepts::pdm_tool::PdmToolResult) -> Section {
    let r = x.r;
    let sz = &pdm.sizing;
    let mut s = Section::new("pdm-tool", "PDM tool and its pumps");
    s.para(vec![
        t(format!(
            "A downhole tool of positive-displacement motors below the slips turns the string under it while the top stands still (thesis section 7.1). Sized: {} × {} in {}, gear {}:1, {} per motor; mud from {} × {} at {} strokes per minute. Motor data: ",
            sz.motors,
            sz.motor,
            sz.arrangement.as_str(),
            units::fixed(sz.gear_ratio, 2),
            x.prose(sz.motor_flow_m3_s, Q::Flow),
            sz.pumps,
            sz.pump,
            units::fixed(sz.spm, 0)
        )),
        cite("navidrill2016"),
        t("; pump data: "),
        cite("nov12p160"),
        t("."),
    ]);
    if let Some(f) = pdm.search.as_ref().and_then(|s| s.failure.as_ref()) {
        s.push(Block::Callout(Callout {
            id: "pdm-search".into(),
            kind: CalloutKind::Note,
            title: "Why no configuration works".into(),
            blocks: vec![Block::Para(vec![t(format!(
                "Searched {} configurations of the catalogue: {}.",
                f.evaluated,
                text::search_failure(f, x.u)
            ))])],
        }));
    } else if let Some(search) = &pdm.search {
        s.para(vec![t(format!(
            "Searched {} configurations of the catalogue; {} pass every check, the one shown has the largest smallest margin.",
            search.evaluated, search.feasible
        ))]);
    }
    x.figures(&mut s, &["pdm_operating_point"]);
    s.push(kv(
        "pdm-sizing",
        "The sized PDM stack and its pumps (pump sizing).",
        vec![
            (
                "Motors",
                format!(
                    "{} × {} in {}, gear {}:1 (efficiency {})",
                    sz.motors,
                    sz.motor,
                    sz.arrangement.as_str(),
                    units::fixed(sz.gear_ratio, 2),
                    x.prose(sz.gear_efficiency, Q::Fraction)
                ),
            ),
            ("Output torque", x.show(sz.output_torque_nm, Q::Torque)),
            ("Output speed", x.show(sz.output_rpm, Q::Rpm)),
            (
                "Rated power after the gear",
                x.show(sz.power_capacity_w, Q::Power),
            ),
            ("Power at the operating point", x.show(sz.power_w, Q::Power)),
            (
                "Required (torque, speed, power)",
                format!(
                    "{}, {}, {}",
                    x.show(sz.required_torque_nm, Q::Torque),
                    x.show(sz.required_rpm, Q::Rpm),
                    x.show(sz.required_power_w, Q::Power)
                ),
            ),
            ("Flow per motor", x.show(sz.motor_flow_m3_s, Q::Flow)),
            ("Flow through the tool", x.show(sz.total_flow_m3_s, Q::Flow)),
            (
                "Pumps",
                format!(
                    "{} × {}, liner {}, {} spm",
                    sz.pumps,
                    sz.pump,
                    x.show(sz.liner_m, Q::Diameter),
                    units::fixed(sz.spm, 0)
                ),
            ),
            ("Pump flow", x.show(sz.pump_flow_m3_s, Q::Flow)),
            (
                "Standpipe pressure (tool and circulating system)",
                x.show(sz.standpipe_pressure_pa, Q::Pressure),
            ),
            (
                "Binding check",
                format!(
                    "{} ({})",
                    text::check_label(sz.limiting_factor),
                    text::margin(sz.min_margin)
                ),
            ),
            ("Runs of the tool per trip", pdm.runs_per_trip.to_string()),
        ],
    ));
    if !sz.warnings.is_empty() {
        s.push(Block::List(
            sz.warnings
                .iter()
                .map(|w| vec![t(text::sizing_warning(w, x.u))])
                .collect(),
        ));
    }
    if let Some(pm) = &r.pdm_motor {
        let mut sub = Section::new("pdm-motor-curves", "The catalogue motor");
        x.figures(&mut sub, &["pdm_motor_torque", "pdm_motor_speed"]);
        let mut tb = Table::new(
            "pdm-motor",
            vec![t(format!(
                "One {} ({} in {}, gear {}:1): the concept model's operating point, one motor's share of the string's requirement, and the catalogue's limits.",
                pm.motor,
                pm.motors,
                pm.arrangement.as_str(),
                units::fixed(pm.gear_ratio, 2)
            ))],
            vec![
                text_col("Point"),
                num_col(x.head("Differential pressure", Q::Pressure)),
                num_col(x.head("Torque", Q::Torque)),
                num_col("Speed [rpm]"),
                num_col(x.head("Power", Q::Power)),
                num_col(x.head("Flow", Q::Flow)),
            ],
        );
        for (name, p) in [
            ("Operating point (concept model)", &pm.operating),
            ("Required per motor (string)", &pm.required),
        ] {
            tb.push(vec![
                c(name),
                c(x.num(p.differential_pressure_pa, Q::Pressure)),
                c(x.num(p.torque_nm, Q::Torque)),
                c(units::fixed(p.rpm, 1)),
                c(x.num(p.power_w, Q::Power)),
                c(x.num(p.flow_m3_s, Q::Flow)),
            ]);
        }
        tb.push(vec![
            c("Operational limit (continuous)"),
            c(x.num(pm.operational_pressure_pa, Q::Pressure)),
            c(x.num(pm.operational_torque_nm, Q::Torque)),
            empty(),
            c(x.num(pm.operational_power_w, Q::Power)),
            c(format!(
                "{}–{}",
                x.num(pm.flow_min_m3_s, Q::Flow),
                x.num(pm.flow_max_m3_s, Q::Flow)
            )),
        ]);
        tb.push(vec![
            c("Maximum (short time)"),
            c(x.num(pm.maximum_pressure_pa, Q::Pressure)),
            c(x.num(pm.maximum_torque_nm, Q::Torque)),
            empty(),
            empty(),
            empty(),
        ]);
        sub.push(Block::Table(tb));
        // no-load speed per volume: rad/m³ as revolutions per gallon or per litre
        let (volume, per) = match x.u {
            UnitSystem::Oilfield => (crate::units::M3_PER_GAL, "gal"),
            UnitSystem::Si | UnitSystem::Metric => (1e-3, "l"),
        };
        let per_volume = pm.speed_per_flow_rad_per_m3 / std::f64::consts::TAU * volume;
        sub.para(vec![t(format!(
            "Motor model (thesis section 7.1.1): torque in proportion to the differential pressure, speed in proportion to the flow with a droop: k = {} rev/{per}, droop d = {}, no-load pressure drop {}. Source: {}.",
            units::sig3(per_volume),
            units::sig3(pm.speed_droop),
            x.show(pm.no_load_pressure_drop_pa, Q::Pressure),
            pm.source
        ))]);
        sub.push(Block::Equation(Equation {
            tag: "7.1.1".into(),
            math: Math::plain(
                "T = T_\"op\" (Delta p) / (Delta p_\"op\"), quad n = k Q (1 - d (Delta p) / (Delta p_\"op\"))",
                "<i>T</i> = <i>T</i><sub>op</sub>·Δ<i>p</i>/Δ<i>p</i><sub>op</sub>,&emsp;<i>n</i> = <i>kQ</i>(1 − <i>d</i>·Δ<i>p</i>/Δ<i>p</i><sub>op</sub>)",
            ),
        }));
        s.sub(sub);
    }
    s.push(checks_table(x, "checks-pdm", concept));
    s
}

fn swivel_sub(
    x: &Ctx,
    concept: &Concept,
    sw: &crate::concepts::swivel_sub::SwivelSubResult,
) -> Section {
    let mut s = Section::new("swivel-sub", "Swivel sub");
    s.para(vec![t(
        "A sub in each stand that unlocks while the string is in the slips, so the top drive keeps the string below turning; it is locked to carry the surface torque otherwise, and it must be activated with a stop that is timed at mean sea level (thesis section 7.2).",
    )]);
    s.push(kv(
        "swivel-numbers",
        "The swivel sub over the slip interval.",
        vec![
            (
                "Subs",
                format!(
                    "{} (the slip interval of {} over {} stands)",
                    sw.subs,
                    x.prose(sw.interval.length_m, Q::Length),
                    x.prose(sw.stand_length_m, Q::Length)
                ),
            ),
            (
                "Locked torque (the surface torque) against its rating",
                format!(
                    "{} against {}",
                    x.show(sw.locked_torque_nm, Q::Torque),
                    x.show(sw.locked_torque_rating_nm, Q::Torque)
                ),
            ),
            (
                "Time budget (a quarter heave period)",
                x.show(sw.time_budget_s, Q::Time),
            ),
            ("Activation stop", x.show(sw.activation_stop_s, Q::Time)),
            ("Operating speed", x.show(sw.operating_rpm, Q::Rpm)),
            ("Twist", x.show(sw.twist_rad, Q::Angle)),
            (
                "Time to restore the twist",
                x.show(sw.restore_time_s, Q::Time),
            ),
            ("Time to spare", x.show(sw.time_to_spare_s, Q::Time)),
            (
                "Bearing load (one stand in air)",
                x.show(sw.bearing_load_n, Q::Force),
            ),
            (
                "Bearing friction torque",
                x.show(sw.bearing_friction_torque_nm, Q::Torque),
            ),
            (
                "Mass",
                format!(
                    "{} each, {} in all",
                    x.show(sw.unit_mass_kg, Q::Mass),
                    x.show(sw.total_mass_kg, Q::Mass)
                ),
            ),
            (
                "Cost",
                format!(
                    "{} each, {} in all",
                    x.show(sw.unit_cost_usd, Q::Usd),
                    x.show(sw.total_cost_usd, Q::Usd)
                ),
            ),
        ],
    ));
    s.push(checks_table(x, "checks-swivel", concept));
    s
}

fn rotating_irn(
    x: &Ctx,
    concept: &Concept,
    irn: &crate::concepts::rotating_irn::RotatingIrnResult,
) -> Section {
    let mut s = Section::new("rotating-irn", "Rotating IRN");
    s.para(vec![t(format!(
        "An iron roughneck whose rotary kelly bushing (RKB) and tong turn with the string, so the string never stops while a stand is broken out and made up (thesis section 7.3). RKB torque {} and power {} at {}; spin-out and spin-in at a speed difference of {} take {}; {} to install, {} of equipment.",
        x.prose(irn.rkb_torque_nm, Q::Torque),
        x.prose(irn.rkb_power_w, Q::Power),
        x.prose(irn.operating_rpm, Q::Rpm),
        x.prose(irn.spin_speed_difference_rpm, Q::Rpm),
        x.prose(irn.spin_time_s, Q::Time),
        x.prose(irn.installation_hours, Q::Hours),
        x.prose(irn.mass_kg, Q::Mass),
    ))]);
    let mut tb = Table::new(
        "irn-sequence",
        vec![t(format!(
            "The rotating IRN's connection step by step; it adds {} per connection.",
            x.prose(irn.added_seconds_per_connection, Q::Time)
        ))],
        vec![
            wrap_col("Step"),
            num_col("Top drive [rpm]"),
            num_col("RKB [rpm]"),
            num_col("Duration [s]"),
            num_col("Added [s]"),
        ],
    );
    for step in &irn.sequence {
        tb.push(vec![
            c(text::irn_step(step.step)),
            c(step
                .top_drive_rpm
                .map_or("–".into(), |v| units::fixed(v, 0))),
            c(units::fixed(step.rkb_rpm, 0)),
            c(step
                .duration_s
                .map_or("as today".into(), |v| units::fixed(v, 1))),
            c(units::fixed(step.added_s, 1)),
        ]);
    }
    s.push(Block::Table(tb));
    s.push(checks_table(x, "checks-irn", concept));
    s
}

/// A concept without a section of its own (one the study defines from data, or a model
/// with no detail): what it claims, its connection steps and its checks.
fn custom_concept(
    x: &Ctx,
    concept: &Concept,
    d: Option<&crate::concepts::CustomDetail>,
) -> Section {
    let id = format!(
        "concept-{}",
        crate::domain::scoring::concept_slug(&concept.name)
    );
    let mut s = Section::new(&id, &concept.name);
    let basis = d.map_or(String::new(), |d| {
        format!(
            "; it must turn the string against {} at {}",
            x.prose(d.torque_nm, Q::Torque),
            x.prose(d.required_rpm, Q::Rpm)
        )
    });
    s.para(vec![t(format!(
        "{}: {}, up to {} and {}{}{basis}.",
        if d.is_some() {
            "A concept the study defines from data, hypothetical until a model or a trial stands behind its numbers"
        } else {
            "A concept model"
        },
        text::pattern_label(&concept.pattern),
        x.prose(concept.capacity.speed_rpm, Q::Rpm),
        x.prose(concept.capacity.torque_nm, Q::Torque),
        concept
            .capacity
            .power_w
            .map_or(String::new(), |p| format!(", {}", x.prose(p, Q::Power))),
    ))]);
    // its deliverable speed and its own lines, without the basis said above
    let details: Vec<String> =
        text::concept_details(concept, &x.r.concepts, x.r.inputs.restore_fraction, x.u)
            .into_iter()
            .enumerate()
            .filter(|(i, _)| !(d.is_some() && *i == 1))
            .map(|(_, l)| l)
            .collect();
    if !details.is_empty() {
        s.para(vec![t(details.join(" "))]);
    }
    s.push(checks_table(x, &format!("checks-{id}"), concept));
    s
}

fn dynamic_check(x: &Ctx) -> Section {
    let d = &x.r.dynamic;
    let mut s = Section::new(
        "dynamic-check",
        "Does the minimum speed prevent axial slip? The time-domain check",
    );
    let at = d.rpm.map_or(String::new(), |rpm| {
        format!(
            " at the minimum speed of eq. 5.30, {}",
            units::fixed(rpm, 1) + " rpm"
        )
    });
    s.para(vec![
        t("Each concept's way of turning the string, run through the connection simulator (stickslip simulate: a lumped string in the slips on the heaving rig with stick-slip friction at every element, "),
        cite("karnopp1985"),
        t(format!(
            ") for {} of the study's wave{at}. Where the simulation and eq. 5.30 disagree is the finding.",
            x.prose(d.duration_s, Q::Time)
        )),
    ]);
    if !d.cases.is_empty() {
        let mut tb = Table::new(
            "dynamic-table",
            vec![t("The rotation patterns simulated at the minimum speed.")],
            vec![
                text_col("Rotation pattern"),
                num_col("Surface speed [rpm]"),
                num_col("Heave cycles"),
                num_col("Axial slips"),
                num_col("Slips per cycle"),
                num_col(x.head("Largest BHA speed", Q::Velocity)),
                num_col(x.head("Largest BHA acceleration", Q::Acceleration)),
                num_col("Largest slip energy [J]"),
                num_col("Bit stuck [%]"),
                num_col("Largest bit speed [rpm]"),
            ],
        );
        for case in &d.cases {
            tb.push(vec![
                c(text::pattern_name(&case.pattern, &case.concepts)),
                c(units::fixed(case.surface_rpm, 1)),
                c(units::fixed(case.heave_cycles, 1)),
                c(case.axial_slips.to_string()),
                c(units::fixed(case.slips_per_cycle, 2)),
                c(x.num(case.max_bha_axial_velocity_m_s, Q::Velocity)),
                c(x.num(case.max_bha_axial_acceleration_m_s2, Q::Acceleration)),
                c(units::sig3(case.max_slip_energy_j)),
                c(units::fixed(case.bit_stick_fraction * 100.0, 0)),
                c(units::fixed(case.max_bit_rpm, 0)),
            ]);
        }
        s.push(Block::Table(tb));
    }
    if let Some(why) = &d.skipped {
        s.push(Block::Note(vec![t(text::skipped(why))]));
    }
    if let Some(h) = harm_list(x) {
        s.para(vec![strong("Harm against no rotation.")]);
        s.push(h);
    }
    s
}

fn rpm_sweep_section(x: &Ctx) -> Option<Section> {
    let d = &x.r.dynamic;
    let mut s = Section::new(
        "rpm-sweep-section",
        "Slips against top-drive speed: the simulator against eq. 5.30",
    );
    let Some(sw) = &d.sweep else {
        let why = d.sweep_skipped.as_ref()?;
        s.push(Block::Note(vec![t(format!(
            "No RPM sweep: {}",
            match why {
                Skipped::NoRequirement => text::skipped(why),
                Skipped::SimulatorFailed { reason } => reason.clone(),
            }
        ))]));
        return Some(s);
    };
    s.para(vec![t(format!(
        "Each rotation pattern swept over the top-drive speed with the same simulator, coarser for cost: {} elements of {} (the check above uses the study's element length), time step {} ms, {} per case of which {} heave cycles are counted, every {} up to {} plus the eq. 5.30 speeds, and the speed at which slipping stops bisected to {} ({} runs).",
        sw.elements,
        x.show(sw.element_length_m, Q::Length),
        units::fixed(sw.time_step_s * 1000.0, 2),
        x.prose(sw.duration_s, Q::Time),
        units::fixed(sw.heave_cycles, 2),
        x.prose(sw.rpm_step, Q::Rpm),
        x.prose(sw.max_rpm, Q::Rpm),
        x.prose(sw.resolution_rpm, Q::Rpm),
        sw.runs
    ))]);
    s.push(Block::List(
        text::sweep_findings(sw, &x.r.mechanics)
            .into_iter()
            .map(|f| vec![t(f)])
            .collect(),
    ));
    x.figures(&mut s, &["rpm_sweep_slips", "rpm_sweep_velocity"]);
    let lows: Vec<String> = sw
        .patterns
        .iter()
        .map(|p| {
            format!(
                "{} {}",
                text::pattern_label(&p.pattern),
                p.simulated_min_rpm
                    .map_or("above the sweep".into(), |v| format!("{v:.1} rpm"))
            )
        })
        .collect();
    s.push(Block::Note(vec![
        t(format!(
            "Quasi-static minimum speed (eq. 5.30): T1 {}, T2 {}. Simulated lowest slip-free speed: {}. Every swept point: ",
            sw.quasi_static_min_rpm_t1
                .map_or("none required".into(), |v| format!("{v:.1} rpm")),
            sw.quasi_static_min_rpm_t2
                .map_or("none required".into(), |v| format!("{v:.1} rpm")),
            lows.join("; ")
        )),
        xref("rpm-sweep"),
        t("."),
    ]));
    Some(s)
}

// ------------------------------------------------------------------ 7 scoring

fn scoring(x: &Ctx) -> Section {
    let r = x.r;
    let sc = &r.scoring;
    let thesis_criteria = r
        .inputs
        .file
        .scoring
        .as_ref()
        .and_then(|s| s.criteria.as_ref())
        .is_none();
    let decimals = score_decimals(sc.method);
    let mut s = Section::new("scoring", "Scoring");
    let mut intro = vec![t(format!(
        "Method: {}; normalisation: {}. Scale 0 (catastrophic) … 5 (neutral) … 10 (optimal), thesis Figure 35",
        text::method_label(sc.method),
        text::method_normalisation(sc.method)
    ))];
    if sc.method == Method::Topsis {
        intro.push(t("; TOPSIS after "));
        intro.push(cite("hwang1981"));
    }
    intro.push(t(". Ranked first: "));
    intro.push(Inline::Span {
        id: "rust-recommendation".into(),
        content: vec![strong(sc.recommendation.clone())],
    });
    intro.push(t(format!("; the ranking is {}.", sc.ranking.join(" > "))));
    s.para(intro);
    match sc.method {
        Method::WeightedSum => s.push(Block::Equation(Equation {
            tag: "sec. 7.4".into(),
            math: Math::plain(
                "S_j = sum_i w_i / (sum_k w_k) s_(i j)",
                "<i>S</i><sub><i>j</i></sub> = Σ<sub><i>i</i></sub> (<i>w</i><sub><i>i</i></sub>/Σ<sub><i>k</i></sub><i>w</i><sub><i>k</i></sub>) <i>s</i><sub><i>ij</i></sub>",
            ),
        })),
        Method::WeightedProduct => s.push(Block::Equation(Equation {
            tag: "weighted product".into(),
            math: Math::plain(
                "S_j = product_i s_(i j)^(w_i \\/ sum_k w_k)",
                "<i>S</i><sub><i>j</i></sub> = Π<sub><i>i</i></sub> <i>s</i><sub><i>ij</i></sub><sup><i>w</i><sub><i>i</i></sub>/Σ<i>w</i><sub><i>k</i></sub></sup>",
            ),
        })),
        Method::Topsis => s.push(Block::Equation(Equation {
            tag: "TOPSIS".into(),
            math: Math::plain(
                "S_j = D_j^- / (D_j^+ + D_j^-), quad D_j^(plus.minus) = sqrt(sum_i w_i^2 (r_i^(plus.minus) - r_(i j))^2), quad r_(i j) = s_(i j) / sqrt(sum_j s_(i j)^2)",
                "<i>S</i><sub><i>j</i></sub> = <i>D</i><sub><i>j</i></sub><sup>−</sup>/(<i>D</i><sub><i>j</i></sub><sup>+</sup> + <i>D</i><sub><i>j</i></sub><sup>−</sup>),&emsp;<i>D</i><sub><i>j</i></sub><sup>±</sup> = √Σ<sub><i>i</i></sub> <i>w</i><sub><i>i</i></sub>²(<i>r</i><sub><i>i</i></sub><sup>±</sup> − <i>r</i><sub><i>ij</i></sub>)²,&emsp;<i>r</i><sub><i>ij</i></sub> = <i>s</i><sub><i>ij</i></sub>/√Σ<sub><i>j</i></sub><i>s</i><sub><i>ij</i></sub>²",
            ),
        })),
    }
    s.push(Block::Screen(vec![Block::Para(vec![t(format!(
        "Move a weight: the page recomputes the {} score (weights normalised to sum 1, as stickslip score does) from the scores in the table.",
        text::method_label(sc.method)
    ))])]));

    let any_derived = sc.criteria.iter().any(|row| {
        row.sources
            .iter()
            .any(|s| !matches!(s, ScoreSource::Subjective))
    });
    let caption = if thesis_criteria {
        format!(
            "The thesis's Table 11 reproduced: the criteria of its Table 10 with the study's weights and the {} score{}.",
            text::method_label(sc.method),
            if any_derived { "; scores marked * are derived" } else { "" }
        )
    } else {
        format!(
            "The study's criteria with their weights and the {} score{}.",
            text::method_label(sc.method),
            if any_derived {
                "; scores marked * are derived"
            } else {
                ""
            }
        )
    };
    let mut columns = vec![
        text_col("Criterion"),
        Column {
            header: vec![t("Weight")],
            align: crate::present::document::Align::Center,
            wrap: false,
            screen_only: true,
        },
        num_col("Raw weight"),
        num_col("Normalised"),
    ];
    for concept in &sc.concepts {
        columns.push(num_col(concept.clone()));
    }
    let mut tb = Table::new("table11", vec![t(caption)], columns);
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
        decimals,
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
    s.push(Block::Table(tb));
    if any_derived {
        s.push(Block::Note(vec![t(
            "Scores marked * are derived from the concept models; the others are the thesis's subjective scores (Table 10).",
        )]));
        let mut items = Vec::new();
        for crit in &sc.criteria {
            for (j, source) in crit.sources.iter().enumerate() {
                if let ScoreSource::Derived {
                    input,
                    value,
                    subjective_score,
                } = source
                {
                    items.push(vec![t(format!(
                        "{}, {}: {} from {} = {} (thesis score {})",
                        crit.name,
                        sc.concepts.get(j).map_or("?", |s| s.as_str()),
                        units::fixed(crit.scores.get(j).copied().unwrap_or(f64::NAN), 1),
                        input,
                        units::fixed(*value, 1),
                        units::fixed(*subjective_score, 1)
                    ))]);
                }
            }
        }
        s.push(Block::List(items));
    }
    s.push(Block::Screen(vec![Block::Para(vec![
        t("Live ranking: "),
        Inline::Span {
            id: "live-ranking".into(),
            content: vec![],
        },
        t("; ranked first: "),
        Inline::Span {
            id: "live-recommendation".into(),
            content: vec![],
        },
        t("."),
    ])]));
    if let Some(ahp) = &sc.ahp {
        s.push(Block::Note(vec![
            t("Weights from pairwise comparisons (AHP, "),
            cite("saaty1980"),
            t(format!(
                "): consistency ratio {}{}.",
                units::fixed(ahp.result.consistency_ratio, 3),
                if ahp.result.inconsistent {
                    ", above Saaty's limit"
                } else {
                    ""
                }
            )),
        ]));
    }

    let mut st = Section::new("stability-section", "Weight stability");
    x.figures(&mut st, &["weight_stability"]);
    let mut tb = Table::new(
        "stability",
        vec![t(format!(
            "For each criterion, the normalised weights between which {} stays ranked first (the other weights keeping their ratios), and who leads beyond.",
            sc.recommendation
        ))],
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
    st.push(Block::Table(tb));
    s.sub(st);

    if !sc.rank_probabilities.is_empty() {
        let mut rp = Section::new("rank-probabilities-section", "Rank probabilities");
        x.figures(&mut rp, &["rank_probabilities"]);
        let ranks = sc
            .rank_probabilities
            .iter()
            .map(Vec::len)
            .max()
            .unwrap_or(0);
        let mut columns = vec![text_col("Concept")];
        for k in 0..ranks {
            columns.push(num_col(format!("Rank {}", k + 1)));
        }
        let samples = units::group(&sc.monte_carlo.as_ref().map_or(0, |m| m.samples).to_string());
        let mut tb = Table::new(
            "rank-probabilities",
            vec![t(format!(
                "Share of {samples} Monte-Carlo weight draws in which each concept takes each rank."
            ))],
            columns,
        );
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
        rp.push(Block::Table(tb));
        s.sub(rp);
    }
    if !sc.notes.is_empty() {
        s.push(Block::List(
            sc.notes
                .iter()
                .map(|n| vec![t(text::scoring_note(n))])
                .collect(),
        ));
    }
    s
}

// ------------------------------------------------------------------ 8, 9 the thesis

fn verification(x: &Ctx) -> Section {
    use crate::results::validation::ThesisSource;
    let v = &x.r.validation;
    let mut s = Section::new("validation", "Verification against the thesis");
    s.para(vec![
        t(format!(
            "The model run on the embedded thesis base case ({}), whatever the study: {} of {} numbers the thesis publishes are reproduced within their tolerance. This verifies the implementation against the thesis's own numbers; it is not a validation against field data, which neither the thesis nor this report has. A row's tolerance is the larger of half the last digit the thesis prints and a relative tolerance for the thesis's own rounding of its inputs (",
            v.study, v.agreeing, v.total
        )),
        xref("verification-summary"),
        t(" gives the range per source, as a share of the thesis's value); the windows use the thesis's grid search where the thesis did, the exact value beside it."),
    ]);
    x.figures(&mut s, &["validation_xcrit"]);
    let sources = [
        ThesisSource::Table2,
        ThesisSource::Eq5_17,
        ThesisSource::Eq5_21,
        ThesisSource::Table5,
        ThesisSource::AppendixK,
        ThesisSource::Eqs5_31To5_33,
        ThesisSource::Fig5,
    ];
    let mut tb = Table::new(
        "verification-summary",
        vec![
            t("The published numbers per source: how many agree and the tolerance they are held to, relative to the thesis's value; every row in "),
            xref("appendix-verification"),
            t("."),
        ],
        vec![
            text_col("Source"),
            num_col("Numbers"),
            num_col("Agree"),
            num_col("Tolerance [% of the thesis value]"),
            num_col("Largest difference [% of the thesis value]"),
        ],
    );
    for src in sources {
        let rows: Vec<_> = v.rows.iter().filter(|r| r.source == src).collect();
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
        let mut rw = row(vec![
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
            rw.kind = RowKind::Fail;
        }
        tb.push_row(rw);
    }
    s.push(Block::Table(tb));
    let disagreeing: Vec<_> = v.rows.iter().filter(|r| !r.agrees).collect();
    if !disagreeing.is_empty() {
        s.para(vec![t(format!(
            "{} numbers fall outside their tolerance: {}.",
            disagreeing.len(),
            disagreeing
                .iter()
                .map(|r| format!(
                    "{} {} {} (thesis {}, this model {})",
                    text::thesis_source(r.source),
                    text::validation_quantity(r.quantity),
                    text::validation_at(r),
                    r.thesis.map_or("none".into(), |v| units::fixed(v, 4)),
                    r.ours.map_or("none".into(), |v| units::fixed(v, 4)),
                ))
                .collect::<Vec<_>>()
                .join("; ")
        ))]);
    }
    s
}

fn thesis_errors(x: &Ctx) -> Section {
    let mut s = Section::new(
        "thesis-errors",
        "What the thesis got wrong, and what this program does instead",
    );
    s.para(vec![
        t("Where the thesis is wrong, the program follows the physics and shows the thesis's value beside it ("),
        cite("skrettingland2020"),
        t(")."),
    ]);
    let mut tb = Table::new(
        "corrections",
        vec![t("The thesis's errors and their corrections, with the numbers of the embedded base case.")],
        vec![
            wrap_col("Topic"),
            wrap_col("Where"),
            wrap_col("Thesis"),
            wrap_col("This program"),
        ],
    );
    for cr in text::corrections(&x.r.validation.corrections, x.u) {
        tb.push(vec![
            c(cr.topic),
            c(cr.location),
            c(cr.thesis),
            c(cr.product),
        ]);
    }
    let cr = &x.r.concepts;
    let per_trip = cr.concepts.first().map(|k| k.connections_per_trip);
    tb.push(vec![
        c("Connections per trip"),
        c("chapter 8"),
        c("600 connections for 18,000 ft in \"30 ft stands\": 30 ft is one joint of drill pipe, and a stand is three joints, about 90–95 ft, which gives about 200 connections."),
        c(format!(
            "Connections counted in stands of {} (concepts.connection.stand_length){}.",
            x.prose(cr.stand_length_m, Q::Length),
            per_trip.map_or(String::new(), |n| format!(
                ": {n} connections per trip to {}",
                x.prose(x.r.inputs.total_depth_m, Q::Length)
            ))
        )),
    ]);
    s.push(Block::Table(tb));
    s
}

// ------------------------------------------------------------------ appendix

fn appendix_verification(x: &Ctx) -> Section {
    let v = &x.r.validation;
    let mut s = Section::new("appendix-verification", "Verification rows");
    let mut tb = Table::new(
        "validation-table",
        vec![t(format!(
            "Every published number of the thesis beside this model, in the thesis's units, to four decimals ({} of {} agree).",
            v.agreeing, v.total
        ))],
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
    let f4 = |v: Option<f64>, none: &str| v.map_or(none.to_string(), |v| units::fixed(v, 4));
    for row in &v.rows {
        let diff = match (row.difference, row.difference_percent) {
            (Some(d), Some(p)) => format!("{} ({} %)", units::fixed(d, 4), units::fixed(p, 2)),
            (Some(d), None) => units::fixed(d, 4),
            _ => String::new(),
        };
        let mut rw = Row {
            cells: vec![
                c(text::thesis_source(row.source)),
                c(text::validation_quantity(row.quantity)),
                c(text::validation_at(row)),
                c(f4(row.thesis, "no upper limit")),
                c(f4(row.ours, "unbounded")),
                c(f4(row.exact, "")),
                c(diff),
                c(units::fixed(row.tolerance, 4)),
                c(row.unit.clone()),
                verdict(row.agrees),
            ],
            kind: RowKind::Body,
            screen_only: false,
        };
        if !row.agrees {
            rw.kind = RowKind::Fail;
        }
        tb.push_row(rw);
    }
    s.push(Block::Table(tb));
    s
}

fn appendix_length_sweep(x: &Ctx) -> Section {
    let mut s = Section::new("appendix-length-sweep", "The string-length sweep");
    let mut tb = Table::new(
        "length-sweep",
        vec![t(format!(
            "The mechanics over the string lengths of the sweep (thesis Table 5 and Fig. 20), wave {} / {}.",
            x.prose(x.r.inputs.heave_height_m, Q::Displacement),
            x.prose(x.r.inputs.heave_period_s, Q::Time)
        ))],
        vec![
            num_col(x.head("Length", Q::Length)),
            num_col(format!("[{}]", x.sym2(Q::Length))),
            num_col(x.head("x_crit", Q::Displacement)),
            num_col("T1 [s]"),
            num_col("T2 [s]"),
            num_col("Twist [rad]"),
            num_col("RPM1"),
            num_col("RPM2"),
            num_col("RPM1 thesis grid"),
        ],
    );
    let s3 = |v: Option<f64>| v.map_or("unbounded".into(), |v| units::fixed(v, 3));
    let r0 = |v: Option<f64>| v.map_or("none required".into(), |v| units::fixed(v, 0));
    for row in &x.r.length_sweep {
        tb.push(vec![
            c(x.num(row.length_m, Q::Length)),
            c(x.num2(row.length_m, Q::Length)),
            c(x.num(row.critical_displacement_m, Q::Displacement)),
            c(s3(row.windows.t1.duration_s)),
            c(s3(row.windows.t2.duration_s)),
            c(units::fixed(row.twist_rad, 2)),
            c(r0(row.windows.t1.min_rpm)),
            c(r0(row.windows.t2.min_rpm)),
            c(r0(row.windows_thesis_grid.t1.min_rpm)),
        ]);
    }
    s.push(Block::Table(tb));
    s
}

fn appendix_wave_sweeps(x: &Ctx) -> Section {
    let mut s = Section::new("appendix-wave-sweeps", "The wave sweep");
    let lengths: Vec<f64> =
        x.r.wave_sweeps
            .first()
            .map(|w| w.rows.iter().map(|r| r.length_m).collect())
            .unwrap_or_default();
    let mut columns = vec![text_col("Wave (height / period)")];
    for l in &lengths {
        columns.push(num_col(x.show(*l, Q::Length)));
    }
    let mut tb = Table::new(
        "wave-sweep",
        vec![t("The minimum speed for T1 [rpm] for each wave of the sweep over the string lengths (thesis Table 7 and Figs. 21, 22).")],
        columns,
    );
    for w in &x.r.wave_sweeps {
        let mut cells = vec![c(format!(
            "{} / {}",
            x.show(w.height_m, Q::Displacement),
            x.show(w.period_s, Q::Time)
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
    s.push(Block::Table(tb));
    s
}

fn appendix_rpm_sweep(x: &Ctx) -> Option<Section> {
    let sw = x.r.dynamic.sweep.as_ref()?;
    let mut s = Section::new("appendix-rpm-sweep", "The RPM sweep");
    let mut tb = Table::new(
        "rpm-sweep",
        vec![t("Every simulated point of the RPM sweep.")],
        vec![
            text_col("Rotation pattern"),
            num_col("Top-drive speed [rpm]"),
            num_col("Axial slips"),
            num_col("Slips per cycle"),
            num_col(x.head("Largest BHA speed", Q::Velocity)),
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
                c(x.num(q.max_bha_axial_velocity_m_s, Q::Velocity)),
            ]);
        }
    }
    s.push(Block::Table(tb));
    Some(s)
}

// ------------------------------------------------------------------ site, well, what it rests on

/// The share of the year each concept can make connections, against doing nothing.
fn operability(x: &Ctx) -> Section {
    let o = &x.r.operability;
    let mut s = Section::new("operability", "Operability: the share of the year");
    s.para(vec![t(
        "A concept is worth what it adds to the time a rig can make connections without axial stick-slip. Each sea state of the site is operable for a concept when its rig heave stays inside the heave windows at the speed the concept delivers as sized; a concept that fails a check that does not depend on the sea (its weight, its time budget) is operable only where no rotation is needed, which is the baseline of doing nothing.",
    )]);
    let setting = text::operability_setting(o, x.u);
    if !setting.is_empty() {
        s.push(Block::List(
            setting.into_iter().map(|l| vec![t(l)]).collect(),
        ));
    }
    let hindcast = o.hours.is_some();
    let mut cols = vec![
        text_col("Concept"),
        num_col("Speed delivered [rpm]"),
        num_col("Share of the year [%]"),
        wrap_col("Fails whatever the sea"),
    ];
    if hindcast {
        cols.push(num_col("Mean wait per operation [h]"));
        cols.push(num_col("Waiting saved per well [h]"));
        cols.push(num_col("Saved per well [USD]"));
    }
    let mut tb = Table::new(
        "operability-table",
        vec![t(
            "Share of the site's sea states in which each concept connects without axial stick-slip, against the do-nothing baseline (no rotation in the slips).",
        )],
        cols,
    );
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
            cells.push(c(cs.mean_wait_h.map_or("–".into(), units::sig3)));
            cells.push(c(cs.wait_saved_h_per_well.map_or("–".into(), units::sig3)));
            cells.push(c(cs
                .wait_saved_usd_per_well
                .map_or("–".into(), units::sig3)));
        }
        tb.push(cells);
    }
    s.push(Block::Table(tb));
    x.figures(&mut s, &["operability-rpm"]);
    let findings = text::operability_findings(o, x.u);
    if !findings.is_empty() {
        s.push(Block::List(
            findings.into_iter().map(|l| vec![t(l)]).collect(),
        ));
    }
    s
}

/// The bottom-hole pressure each rotation pattern leaves the well with.
fn surge_swab(x: &Ctx) -> Section {
    let h = &x.r.hydraulics;
    let mut s = Section::new("surge-swab", "Surge and swab in the slips");
    s.para(vec![t(format!(
        "While the string hangs in the slips it heaves with the rig, {} from crest to trough every {}, and pumps mud in and out of the well below it. The bottom-hole pressure must stay between the pore pressure ({}) and the fracture pressure ({}) at the bit ({} MD, {} TVD); the mud column alone gives {}.",
        x.prose(h.heave_height_m, Q::Displacement),
        x.prose(h.heave_period_s, Q::Time),
        x.prose(h.pore_pressure_pa, Q::Pressure),
        x.prose(h.fracture_pressure_pa, Q::Pressure),
        x.prose(h.bit_md_m, Q::Length),
        x.prose(h.tvd_at_bit_m, Q::Length),
        x.prose(h.static_bhp_pa, Q::Pressure),
    ))]);
    s.push(Block::Callout(Callout {
        id: "surge-answer".into(),
        kind: CalloutKind::Decision,
        title: "Bottom-hole pressure".into(),
        blocks: vec![Block::Para(vec![t(text::surge_answer(h, x.u))])],
    }));
    let p = |v: f64| x.num(v, Q::Pressure);
    let mut tb = Table::new(
        "surge-table",
        vec![t(
            "Bottom-hole pressure over a connection per rotation pattern (transient model) and the steady estimates at the peak heave speed, against the pore/fracture window; no rotation is the do-nothing baseline.",
        )],
        vec![
            text_col("Pattern"),
            num_col(x.head("Lowest BHP", Q::Pressure)),
            num_col(x.head("Highest BHP", Q::Pressure)),
            num_col(x.head("Swing", Q::Pressure)),
            num_col(x.head("Swab margin", Q::Pressure)),
            num_col(x.head("Surge margin", Q::Pressure)),
            num_col("Inside the window"),
        ],
    );
    for pb in &h.patterns {
        let m = &pb.margins;
        tb.push(vec![
            c(format!(
                "{} ({})",
                text::pattern_phrase(&pb.pattern),
                text::pattern_concepts(&pb.concepts)
            )),
            c(p(m.bhp_min_pa)),
            c(p(m.bhp_max_pa)),
            c(p(m.bhp_range_pa)),
            c(p(m.swab_margin_pa)),
            c(p(m.surge_margin_pa)),
            verdict(m.inside_window),
        ]);
    }
    for m in &h.steady_margins {
        tb.push(vec![
            c(format!(
                "steady estimate at the peak heave speed, {}",
                m.name.trim_start_matches("steady_").replace('_', " ")
            )),
            c(p(m.bhp_min_pa)),
            c(p(m.bhp_max_pa)),
            c(p(m.bhp_range_pa)),
            c(p(m.swab_margin_pa)),
            c(p(m.surge_margin_pa)),
            verdict(m.inside_window),
        ]);
    }
    s.push(Block::Table(tb));
    if let Some(why) = &h.skipped {
        s.push(Block::Note(vec![t(text::skipped(why))]));
    }
    x.figures(&mut s, &["surge-bhp"]);
    let mut list: Vec<Vec<Inline>> = h
        .findings
        .iter()
        .map(|f| vec![t(text::hydraulics_finding(f, x.u))])
        .collect();
    list.push(vec![t(text::thesis_surge_comparison(h, x.u))]);
    s.push(Block::List(list));
    let assumptions = text::hydraulics_assumptions(h, x.u);
    if !assumptions.is_empty() {
        s.para(vec![strong("What the pressures rest on.")]);
        s.push(Block::List(
            assumptions.into_iter().map(|l| vec![t(l)]).collect(),
        ));
    }
    s
}

/// A sensitivity input's value in the report's units.
fn sensitivity_value(x: &Ctx, i: crate::results::sensitivity::Input, v: f64) -> String {
    text::sensitivity_value(i, v, x.u)
}

/// The smallest margin of `name` in `o`, with its binding check, for a table cell.
fn margin_cell(o: &crate::results::sensitivity::Outcome, name: &str) -> String {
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

/// What the answer depends on: each uncertain input at the ends of its range.
fn sensitivity(x: &Ctx) -> Section {
    let sr = &x.r.sensitivity;
    let mut s = Section::new("sensitivity", "What the answer depends on");
    s.para(vec![t(format!(
        "Each uncertain input moved alone to the low and the high end of its range, everything else as the study gives it, and the whole study run again: the speed the string must keep over the slip interval (as given: {} rpm), each concept's smallest margin and the ranking at each end.",
        rpm_text(sr.base.required_rpm)
    ))]);
    x.figures(&mut s, &["sensitivity-tornado"]);
    let names: Vec<String> = sr.base.concepts.iter().map(|c| c.name.clone()).collect();
    let mut cols = vec![
        text_col("Input"),
        text_col("End"),
        num_col("Value"),
        num_col("Required speed [rpm]"),
    ];
    for n in &names {
        cols.push(wrap_col(&format!("{n}: smallest margin")));
    }
    cols.push(text_col("Ranked first"));
    let mut tb = Table::new(
        "sensitivity-table",
        vec![t(
            "Each input at the low and the high end of its range: the required speed, each concept's smallest margin (with the check that binds) and the concept ranked first.",
        )],
        cols,
    );
    let mut base = vec![
        c("as given"),
        c("–"),
        c("–"),
        c(rpm_text(sr.base.required_rpm)),
    ];
    for n in &names {
        base.push(c(margin_cell(&sr.base, n)));
    }
    base.push(c(sr
        .base
        .ranking
        .first()
        .cloned()
        .unwrap_or_else(|| "–".into())));
    tb.push(base);
    for out in &sr.outputs {
        let range = sr.inputs.iter().find(|r| r.name == out.input);
        for (end, o, v) in [
            ("low", &out.low, range.map(|r| r.low)),
            ("high", &out.high, range.map(|r| r.high)),
        ] {
            let mut cells = vec![
                c(text::sensitivity_input(out.input).0),
                c(end),
                c(v.map_or("–".into(), |v| sensitivity_value(x, out.input, v))),
                c(rpm_text(o.required_rpm)),
            ];
            for n in &names {
                cells.push(c(margin_cell(o, n)));
            }
            cells.push(c(o.ranking.first().cloned().unwrap_or_else(|| "–".into())));
            tb.push(cells);
        }
    }
    s.push(Block::Table(tb));
    let flips = sensitivity_changes(x);
    if !flips.is_empty() {
        s.para(vec![strong("What changes the answer.")]);
        s.push(Block::List(flips.into_iter().map(|l| vec![t(l)]).collect()));
    }
    s
}

/// The inputs whose ends change the concept ranked first, a concept's feasibility, or the
/// required speed by more than a tenth, as sentences (the executive summary and the
/// sensitivity chapter).
fn sensitivity_changes(x: &Ctx) -> Vec<String> {
    let sr = &x.r.sensitivity;
    let first = sr.base.ranking.first();
    let mut out = Vec::new();
    for io in &sr.outputs {
        let (name, _) = text::sensitivity_input(io.input);
        let range = sr.inputs.iter().find(|r| r.name == io.input);
        for (end, o, v) in [
            ("low", &io.low, range.map(|r| r.low)),
            ("high", &io.high, range.map(|r| r.high)),
        ] {
            let at = v.map_or(String::new(), |v| {
                format!(" ({})", sensitivity_value(x, io.input, v))
            });
            let mut parts = Vec::new();
            if let (Some(b), Some(f)) = (first, o.ranking.first()) {
                if b != f {
                    parts.push(format!("{f} ranks first instead of {b}"));
                }
            }
            for co in &o.concepts {
                if let Some(b) = sr.base.concepts.iter().find(|c| c.name == co.name) {
                    if b.feasible && !co.feasible {
                        parts.push(format!(
                            "{} fails {}",
                            co.name,
                            co.binding_check.map_or("a check", text::check_label)
                        ));
                    } else if !b.feasible && co.feasible {
                        parts.push(format!("{} passes every check", co.name));
                    }
                }
            }
            if let (Some(b), Some(r)) = (sr.base.required_rpm, o.required_rpm) {
                if b > 0.0 && (r / b - 1.0).abs() > 0.1 {
                    parts.push(format!(
                        "the required speed becomes {} rpm instead of {} rpm",
                        units::sig3(r),
                        units::sig3(b)
                    ));
                }
            }
            if !parts.is_empty() {
                out.push(format!(
                    "With the {name} at the {end} end of its range{at}: {}.",
                    parts.join("; ")
                ));
            }
        }
    }
    out
}

/// The ends of the sensitivity ranges that change the decision, condensed for the executive
/// summary: where a concept that passes fails, where one that fails passes, and the span of
/// the speed needed over the slip interval.
fn decision_sensitivity(x: &Ctx) -> Vec<String> {
    let sr = &x.r.sensitivity;
    let mut flips: Vec<(String, bool, Vec<String>)> = Vec::new();
    let mut lo_rpm: Option<(f64, String)> = None;
    let mut hi_rpm: Option<(f64, String)> = None;
    for io in &sr.outputs {
        let (name, _) = text::sensitivity_input(io.input);
        let range = sr.inputs.iter().find(|r| r.name == io.input);
        for (o, v) in [
            (&io.low, range.map(|r| r.low)),
            (&io.high, range.map(|r| r.high)),
        ] {
            let at = v.map_or(name.to_string(), |v| {
                format!("{name} {}", sensitivity_value(x, io.input, v))
            });
            for co in &o.concepts {
                let Some(b) = sr.base.concepts.iter().find(|c| c.name == co.name) else {
                    continue;
                };
                if b.feasible != co.feasible {
                    let entry = match flips
                        .iter_mut()
                        .find(|(n, f, _)| *n == co.name && *f == co.feasible)
                    {
                        Some(e) => e,
                        None => {
                            flips.push((co.name.clone(), co.feasible, Vec::new()));
                            let last = flips.len() - 1;
                            &mut flips[last]
                        }
                    };
                    entry.2.push(if co.feasible {
                        at.clone()
                    } else {
                        format!(
                            "{at} ({})",
                            co.binding_check.map_or("a check", text::check_label)
                        )
                    });
                }
            }
            let r = o.required_rpm.unwrap_or(0.0);
            if lo_rpm.as_ref().is_none_or(|(v, _)| r < *v) {
                lo_rpm = Some((r, at.clone()));
            }
            if hi_rpm.as_ref().is_none_or(|(v, _)| r > *v) {
                hi_rpm = Some((r, at.clone()));
            }
        }
    }
    let mut out = Vec::new();
    for (concept, feasible, ends) in &flips {
        out.push(if *feasible {
            format!(
                "{concept} would pass every check with the {}.",
                ends.join(", or the ")
            )
        } else {
            format!("{concept} would fail with the {}.", ends.join(", or the "))
        });
    }
    if let (Some(base), Some((lo, lo_name)), Some((hi, hi_name))) =
        (sr.base.required_rpm, lo_rpm, hi_rpm)
    {
        out.push(format!(
            "Over the uncertain inputs' ranges the speed needed over the whole slip interval ({} rpm as given) runs from {} rpm (with the {lo_name}) to {} rpm (with the {hi_name}); the sensitivity chapter has each input.",
            units::sig3(base),
            units::sig3(lo),
            units::sig3(hi),
        ));
    }
    out
}

// ------------------------------------------------------------------ the assessment

/// A study-file value of `kind` in the report's units; a plain number as it is.
fn assumption_value(x: &Ctx, v: f64, kind: Option<crate::units::Kind>) -> String {
    use crate::units::Kind as K;
    let q = match kind {
        None => return units::sig3(v),
        Some(K::Length) => Q::Length,
        Some(K::Force) => Q::Force,
        Some(K::Torque) => Q::Torque,
        Some(K::Pressure) => Q::Pressure,
        Some(K::Time) => Q::Time,
        Some(K::Density) => Q::Density,
        Some(K::Acceleration) => Q::Acceleration,
        Some(K::Velocity) => Q::Velocity,
        Some(K::Flow) => Q::Flow,
        Some(K::Power) => Q::Power,
        Some(K::RotationalSpeed) => Q::AngularSpeed,
        Some(K::Mass) => Q::Mass,
        Some(K::LinearDensity) => Q::LinearDensity,
        Some(K::Angle) => Q::Angle,
        // the rest in SI with its unit name
        Some(k) => return format!("{} ({k:?}, SI)", units::sig3(v)),
    };
    x.prose(v, q)
}

fn answer_word(a: crate::results::assessment::Answer) -> &'static str {
    use crate::results::assessment::Answer;
    match a {
        Answer::Passes => "the model says it passes",
        Answer::Fails => "the model says it fails",
        Answer::Open => "open: a question for the pilot",
    }
}

/// A review question and what the model says, as a sentence.
fn review_sentence(x: &Ctx, q: &crate::results::assessment::ReviewQuestion) -> String {
    use crate::results::assessment::ReviewQuestion as R;
    let opt_d = |v: Option<f64>| v.map_or("not given".to_string(), |v| x.prose(v, Q::Diameter));
    match q {
        R::PdmFlowSource {
            flow_m3_s,
            pumps,
            standpipe_pressure_pa,
            answer,
        } => format!(
            "Where does the tool's flow come from while the top drive is off the string? It needs {} from {pumps} pumps at {} standpipe pressure, through a circulation path the concept does not yet define ({}).",
            x.prose(*flow_m3_s, Q::Flow),
            x.prose(*standpipe_pressure_pa, Q::Pressure),
            answer_word(*answer)
        ),
        R::PdmOuterDiameter {
            motor_od_m,
            motors,
            pipe_od_m,
            estimated_od_m,
            bop_bore_m,
            answer,
        } => format!(
            "Does the tool pass the BOP? {motors} motors of {} side by side around pipe of {} give an outer diameter of about {}, against a bore of {} ({}).",
            opt_d(*motor_od_m),
            opt_d(*pipe_od_m),
            opt_d(*estimated_od_m),
            x.prose(*bop_bore_m, Q::Diameter),
            answer_word(*answer)
        ),
        R::PdmTensileLoad {
            hook_load_n,
            answer,
        } => format!(
            "Can the tool's housing carry the {} hook load below it? No rating is given yet ({}).",
            x.prose(*hook_load_n, Q::Force),
            answer_word(*answer)
        ),
        R::PdmMass {
            thesis_mass_kg,
            motors,
            answer,
        } => format!(
            "Is the thesis's mass of {} credible for {motors} motors ({})?",
            x.prose(*thesis_mass_kg, Q::Mass),
            answer_word(*answer)
        ),
        R::SwivelLeakPoints {
            reliability,
            answer,
        } => format!(
            "Every sub is a leak path and a part that can stop swivelling: {} subs at {} each per trip leave {} chance that none fails, {} failed subs expected per trip ({}).",
            reliability.subs,
            x.prose(reliability.failure_probability_per_sub, Q::Fraction),
            x.prose(reliability.string_reliability, Q::Fraction),
            units::sig3(reliability.expected_failures_per_trip),
            answer_word(*answer)
        ),
        R::IrnMakeUpReaction {
            make_up_torque_nm,
            string_torque_nm,
            rkb_max_torque_nm,
            answer,
        } => format!(
            "Making up on a string turning in the slips, the rotating kelly bushing reacts the make-up torque {} on top of the string's {}, against its rating of {} ({}).",
            x.prose(*make_up_torque_nm, Q::Torque),
            x.prose(*string_torque_nm, Q::Torque),
            x.prose(*rkb_max_torque_nm, Q::Torque),
            answer_word(*answer)
        ),
        R::IrnRedZone { answer } => format!(
            "A string turning in the slips with people near the rotary table: how is the red zone kept clear ({})?",
            answer_word(*answer)
        ),
        R::ClaimedNumbers { source, answer } => format!(
            "Its capacities, connection times, cost and reliability are the study's claims{}, which no model checks: who stands behind them ({})?",
            source.as_ref().map_or(String::new(), |s| format!(" ({s})")),
            answer_word(*answer)
        ),
    }
}

/// The review questions of `concept` as a titled list, when the assessment has any.
fn review_block(x: &Ctx, s: &mut Section, concept: &str) {
    let Some(rv) = x.r.assessment.review.iter().find(|r| r.name == concept) else {
        return;
    };
    if rv.questions.is_empty() {
        return;
    }
    s.para(vec![strong("Questions for a pilot review.")]);
    s.push(Block::List(
        rv.questions
            .iter()
            .map(|q| vec![t(review_sentence(x, q))])
            .collect(),
    ));
}

/// The decision in plain words, for the top of the executive summary.
fn decision_sentences(x: &Ctx) -> Vec<String> {
    use crate::results::assessment::Verdict;
    let d = &x.r.assessment.decision;
    let mut out = Vec::new();
    let band = d
        .band
        .as_ref()
        .map(|b| format!("{}–{} rpm", units::sig3(b.low_rpm), units::sig3(b.high_rpm)));
    match &d.verdict {
        Verdict::NotNeeded => out.push(
            "Decision: no rotation is needed; the design heave never breaks the bottom of the string loose.".into(),
        ),
        Verdict::Pilot { concept } => out.push(format!(
            "Decision: {concept} is worth a pilot{}{}.",
            band.as_ref()
                .map_or(String::new(), |b| format!(", turning the string at {b} over the whole slip interval")),
            d.net_per_trip_usd.map_or(String::new(), |n| format!(
                ", for a net saving of {} per trip against today's practice",
                x.prose(n, Q::Usd)
            ))
        )),
        Verdict::FeasibleButCostly { concept } => out.push(format!(
            "Decision: {concept} passes every check but costs more per trip than it saves{}; no concept is worth a pilot on cost.",
            d.net_per_trip_usd.map_or(String::new(), |n| format!(" (net {})", x.prose(n, Q::Usd)))
        )),
        Verdict::NoneFeasible => out.push(
            "Decision: no concept passes every check as sized, so none is worth a pilot until it is fixed.".into(),
        ),
    }
    if let Some(op) = d.operability {
        out.push(format!(
            "It connects without stick-slip in {} of the year's sea states, against {} for today's practice (no rotation in the slips).",
            x.prose(op, Q::Fraction),
            x.prose(d.baseline_operability, Q::Fraction)
        ));
    }
    if let Some(sf) = &d.speed_shortfall {
        out.push(format!(
            "Condition: {} delivers {} rpm as rated, below the {} rpm where the band clear of torsional resonance starts; it needs that speed, or the pilot runs inside a resonance band.",
            sf.concept,
            units::sig3(sf.deliverable_rpm),
            units::sig3(sf.needed_rpm)
        ));
    }
    out
}

/// One recommended speed band: the requirement, the resonance bands, the clear ranges, the
/// simulator's check and each concept's deliverable speed.
fn speed_band_block(x: &Ctx, s: &mut Section) {
    let b = &x.r.assessment.speed_band;
    let mut p = vec![t("The speed band for the whole slip interval: ")];
    p.push(t(match (b.interval_required_rpm, b.interval_required_md_m) {
        (Some(r), Some(md)) => format!(
            "the string must turn at {} rpm or more with the bit at {} (the most demanding depth of the interval; {} at TD)",
            units::sig3(r),
            x.prose(md, Q::Length),
            rpm_text(b.td_required_rpm)
        ),
        _ => format!("the requirement at TD is {}", x.opt(b.td_required_rpm, Q::Rpm)),
    }));
    p.push(t(format!(
        ", up to the top drive's rated {} rpm, outside the torsional resonance bands ({}). ",
        units::sig3(b.upper_rpm),
        if b.resonance_bands.is_empty() {
            "none below it".to_string()
        } else {
            b.resonance_bands
                .iter()
                .map(|r| format!("{}–{} rpm", units::sig3(r.low_rpm), units::sig3(r.high_rpm)))
                .collect::<Vec<_>>()
                .join(", ")
        }
    )));
    p.push(t(match &b.recommended {
        Some(r) => format!(
            "Recommended: {}–{} rpm. ",
            units::sig3(r.low_rpm),
            units::sig3(r.high_rpm)
        ),
        None => {
            "No clear range is left between the requirement and the top drive's rating. ".into()
        }
    }));
    p.push(t(match (b.simulated_slip_free_rpm, b.simulator_confirms) {
        (Some(v), Some(true)) => format!(
            "The time-domain simulation confirms the requirement: no axial slip from {} rpm of continuous rotation.",
            units::sig3(v)
        ),
        (Some(v), _) => format!(
            "The time-domain simulation does not confirm it: it slips until {} rpm.",
            units::sig3(v)
        ),
        (None, _) => "The time-domain sweep did not run or slips at every swept speed.".into(),
    }));
    s.para(p);
    x.figures(s, &["speed-band"]);
}

/// Cost against benefit per trip, against today's practice (closes the concepts chapter).
fn cost_benefit(x: &Ctx) -> Section {
    use crate::results::assessment::BenefitBasis;
    let a = &x.r.assessment;
    let bl = &a.baseline;
    let mut s = Section::new("cost-benefit", "Cost against benefit, per trip");
    s.para(vec![t(format!(
        "Today's practice leaves {} of the {} connections of the slip interval to stick-slip ({} of the year's sea states are free of it): {} h lost per trip, {} at the rig rate. Each concept's benefit is the stick-slip events it avoids (or, with a hindcast, the waiting on weather it saves), at the same rate; the break-even lost time is the time per event at which the benefit equals the added cost, so it says how wrong the lost time per event may be before the answer turns.",
        units::sig3(bl.events_per_trip),
        bl.interval_connections,
        x.prose(bl.operability, Q::Fraction),
        units::sig3(bl.lost_hours_per_trip),
        x.prose(bl.lost_usd_per_trip, Q::Usd),
    ))]);
    let mut tb = Table::new(
        "cost-benefit-table",
        vec![t(
            "Per trip against today's practice: operability, events avoided, benefit, added cost, net and the lost time per event at which each concept breaks even. A concept that fails a check is costed as sized but not recommended.",
        )],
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
        c(crate::results::assessment::BASELINE),
        c("–"),
        c(units::sig3(bl.operability * 100.0)),
        c("0"),
        c("0"),
        c("0"),
        c(format!("-{}", units::sig3(bl.lost_usd_per_trip))),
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
            c(units::sig3(cb.benefit_per_trip_usd)),
            c(units::sig3(cb.added_cost_per_trip_usd)),
            c(units::sig3(cb.net_per_trip_usd)),
            c(cb.break_even_lost_time_h.map_or("–".into(), units::sig3)),
        ]);
    }
    s.push(Block::Table(tb));
    for rel in &a.reliability {
        s.para(vec![t(format!(
            "{}: {} connections of the interval, each failing with probability {} per trip, give a reliability over the trip (1 − p)ⁿ of {} and {} failures expected per trip.",
            rel.name,
            rel.connections,
            x.prose(1.0 - rel.per_connection, Q::Fraction),
            x.prose(rel.trip_reliability, Q::Fraction),
            units::sig3(rel.expected_failures_per_trip)
        ))]);
    }
    s
}

/// The assumptions that shape the answer, each with its value and where it comes from.
fn assumptions_table(x: &Ctx) -> Block {
    use crate::results::assessment::{AssumptionNote, AssumptionSource};
    let mut tb = Table::new(
        "assumptions",
        vec![t(
            "The assumptions that shape the answer: each input, its value in this study and where it comes from.",
        )],
        vec![wrap_col("Item"), num_col("Value"), wrap_col("Source")],
    );
    for a in &x.r.assessment.assumptions {
        let mut source = match &a.source {
            AssumptionSource::Study => "the study file".to_string(),
            AssumptionSource::Default { source } if source.trim().is_empty() => {
                "the program's default".to_string()
            }
            AssumptionSource::Default { source } => format!("default: {source}"),
        };
        match a.note {
            Some(AssumptionNote::Table9ShearModulus { thesis_pa }) => source.push_str(&format!(
                "; Table 9's reproduction uses the thesis's {}",
                x.prose(thesis_pa, Q::Modulus)
            )),
            Some(AssumptionNote::ImpliedMudDensity) => {
                source.push_str("; the mud density the buoyancy factor implies")
            }
            Some(AssumptionNote::InstalledInRiser) => source
                .push_str("; installed in the riser, below the rotary table and above the BOP"),
            None => {}
        }
        tb.push(vec![
            Cell::new(vec![code(a.field.clone())]),
            c(assumption_value(x, a.value, a.kind)),
            c(source),
        ]);
    }
    Block::Table(tb)
}

/// Harm against no rotation per concept, from the time-domain check.
fn harm_list(x: &Ctx) -> Option<Block> {
    use crate::results::assessment::{Change, HarmVerdict};
    let h = &x.r.assessment.harm;
    if h.concepts.is_empty() {
        return None;
    }
    let word = |c: Change| match c {
        Change::Lower => "lower",
        Change::Same => "the same",
        Change::Higher => "higher",
    };
    Some(Block::List(
        h.concepts
            .iter()
            .map(|c| {
                let v = match c.verdict {
                    HarmVerdict::Reduces => "reduces the harm",
                    HarmVerdict::Partly => "reduces the harm only in part",
                    HarmVerdict::DoesNotReduce => "does not reduce the harm",
                    HarmVerdict::NotSimulated => "was not simulated",
                };
                vec![t(format!(
                    "{} {v} against no rotation: slips {}, peak BHA speed {}, peak BHA acceleration {}, largest slip energy {}{}.",
                    c.name,
                    word(c.slips),
                    word(c.peak_speed),
                    word(c.peak_acceleration),
                    word(c.slip_energy),
                    c.bhp_range
                        .map_or(String::new(), |b| format!(", bottom-hole pressure swing {}", word(b)))
                ))]
            })
            .collect(),
    ))
}
