//! `stickslip sensitivity`: each uncertain input moved alone to the low and the high end of
//! its range, and what that does to the required rotary speed, each concept's smallest
//! margin and operability, and the model-based ranking.

use std::fmt::Write as _;

use clap::Args;

use super::output::Table;
use super::{emit, emitln, to_json, CliError, StudyArgs, UnitSystem};
use crate::concepts::CheckKind;
use crate::input::Loaded;
use crate::present::text;
use crate::present::units::show;
use crate::present::Quantity;
use crate::results::sensitivity::{self, ConceptOutcome, Input, Outcome, SensitivityResult};

#[derive(Args, Debug)]
pub struct SensitivityArgs {
    #[command(flatten)]
    pub study: StudyArgs,
    #[command(flatten)]
    pub catalogs: super::concepts::CatalogArgs,
    /// Print the result as JSON (SI; `inputs`: name, low, high; `outputs`: per input the
    /// deciding quantities at low and at high).
    #[arg(long)]
    pub json: bool,
}

pub fn run_sensitivity(a: &SensitivityArgs, units: UnitSystem) -> Result<(), CliError> {
    let loaded = a.catalogs.over(&a.study)?.load()?;
    let r = sensitivity::run(&loaded.study).map_err(CliError::Study)?;
    if a.json {
        return emitln(&to_json(&r)?);
    }
    emit(&render(&loaded, &r, units))
}

fn rpm(v: Option<f64>) -> String {
    v.map_or_else(|| "none required".into(), |x| format!("{x:.0} rpm"))
}

fn ranking(o: &Outcome) -> String {
    o.ranking.join(" > ")
}

/// The human output: the ranges, then one table per deciding quantity, the inputs ordered
/// by how far they move the required speed.
pub fn render(loaded: &Loaded, r: &SensitivityResult, units: UnitSystem) -> String {
    let mut out = format!(
        "{} — sensitivity of the answer to the uncertain inputs\n({})\n\n",
        loaded.study.name, loaded.origin
    );
    let mut ranges = Table::new(["input", "study", "low", "high"]);
    for i in &r.inputs {
        ranges.row([
            text::sensitivity_input(i.name).0.to_string(),
            text::sensitivity_value(i.name, i.base, units),
            text::sensitivity_value(i.name, i.low, units),
            text::sensitivity_value(i.name, i.high, units),
        ]);
    }
    out.push_str(&ranges.render());
    let _ = writeln!(
        out,
        "\nRequired rotary speed over the slip interval (study: {}; at TD {}):",
        rpm(r.base.required_rpm),
        rpm(r.base.min_rpm_t1_at_td)
    );
    let mut order: Vec<usize> = (0..r.outputs.len()).collect();
    let swing = |i: usize| {
        let o = &r.outputs[i];
        (o.high.required_rpm.unwrap_or(0.0) - o.low.required_rpm.unwrap_or(0.0)).abs()
    };
    order.sort_by(|&a, &b| swing(b).total_cmp(&swing(a)));
    let mut t = Table::new(["input", "at low", "at high", "at TD, low", "at TD, high"]);
    for &i in &order {
        let o = &r.outputs[i];
        t.row([
            text::sensitivity_input(o.input).0.to_string(),
            rpm(o.low.required_rpm),
            rpm(o.high.required_rpm),
            rpm(o.low.min_rpm_t1_at_td),
            rpm(o.high.min_rpm_t1_at_td),
        ]);
    }
    out.push_str(&t.render());
    let names: Vec<&str> = r.base.concepts.iter().map(|c| c.name.as_str()).collect();
    let _ = writeln!(
        out,
        "\nSmallest margin of each concept's checks (study: {}):",
        r.base
            .concepts
            .iter()
            .map(|c| format!("{} {}", c.name, text::margin(c.smallest_margin)))
            .collect::<Vec<_>>()
            .join(", ")
    );
    let mut head = vec!["input".to_string()];
    head.extend(names.iter().map(|n| n.to_string()));
    let mut m = Table::new([
        "input",
        "concept",
        "at low",
        "binding check",
        "at high",
        "binding check",
    ]);
    let mut op = Table::new(head.clone());
    let mut cost = Table::new(head);
    let mut power_notes = Vec::new();
    let binding = |c: &Option<ConceptOutcome>| match c {
        Some(c) => (
            text::margin(c.smallest_margin),
            c.binding_check
                .map_or_else(String::new, |k| text::check_label(k).to_string()),
        ),
        None => ("–".into(), String::new()),
    };
    for &i in &order {
        let o = &r.outputs[i];
        let label = text::sensitivity_input(o.input).0.to_string();
        let mut op_row = vec![label.clone()];
        let mut cost_row = vec![label.clone()];
        for name in &names {
            let pick = |x: &Outcome| x.concepts.iter().find(|c| c.name == *name).cloned();
            let (lo, hi) = (pick(&o.low), pick(&o.high));
            let ((lm, lk), (hm, hk)) = (binding(&lo), binding(&hi));
            m.row([label.clone(), name.to_string(), lm, lk, hm, hk]);
            let usd = |c: &Option<ConceptOutcome>| {
                show(
                    c.as_ref().map_or(f64::NAN, |c| c.added_cost_per_trip_usd),
                    Quantity::Usd,
                    units,
                )
            };
            cost_row.push(format!("{} / {}", usd(&lo), usd(&hi)));
            if o.input == Input::TorqueBasis {
                let power = |c: &Option<ConceptOutcome>| {
                    c.as_ref()
                        .and_then(|c| c.margins.iter().find(|m| m.kind == CheckKind::Power))
                        .map(|m| text::margin(m.margin))
                };
                if let (Some(a), Some(b)) = (power(&lo), power(&hi)) {
                    power_notes.push(format!(
                        "{name}: power margin {a} against the off-bottom rotating torque, {b} against the hoisting torque"
                    ));
                }
            }
            op_row.push(format!(
                "{:.1} / {:.1} %",
                100.0 * lo.map_or(0.0, |c| c.operability),
                100.0 * hi.map_or(0.0, |c| c.operability)
            ));
        }
        op.row(op_row);
        cost.row(cost_row);
    }
    out.push_str(&m.render());
    for n in &power_notes {
        let _ = writeln!(out, "  {n}");
    }
    let _ = writeln!(out, "\nAdded cost per trip at low / high:");
    out.push_str(&cost.render());
    let _ = writeln!(
        out,
        "\nOperability at the site at low / high (from the site's sea states and the vessel: the study's regular heave does not enter it):"
    );
    out.push_str(&op.render());
    let _ = writeln!(out, "\nModel-based ranking (study: {}):", ranking(&r.base));
    let mut k = Table::new(["input", "at low", "at high"]);
    for &i in &order {
        let o = &r.outputs[i];
        k.row([
            text::sensitivity_input(o.input).0.to_string(),
            ranking(&o.low),
            ranking(&o.high),
        ]);
    }
    out.push_str(&k.render());
    out
}
