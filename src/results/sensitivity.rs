//! What the answer depends on: each uncertain input moved alone to its low and its high
//! value (the study's `sensitivity` ranges), everything else as the study gives it, and the
//! quantities that decide the answer recomputed — the required rotary speed over the slip
//! interval (and at TD), each concept's smallest margin, its operability at the site, and
//! the model-based ranking. The tools are the study's design in every case: the PDM tool
//! keeps the stack and pumps sized for the study, so a case shows what that tool's margins
//! become, not a tool sized anew for it.

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::concepts::{self, CheckKind, ConceptResults};
use crate::domain::Study;
use crate::mechanics;
use crate::scoring::{self, ScoringExtras};

/// Which input is varied.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Input {
    Friction,
    RestoreFraction,
    /// low: off-bottom rotation (static normal forces); high: the thesis's hoisting basis
    TorqueBasis,
    HeaveHeight,
    HeavePeriod,
    BitDepth,
    StandLength,
}

/// One input's range.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct InputRange {
    pub name: Input,
    /// SI (torque basis: 0 = rotating, 1 = hoisting)
    pub base: f64,
    pub low: f64,
    pub high: f64,
}

/// A concept's numbers in one case.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct ConceptOutcome {
    pub name: String,
    pub feasible: bool,
    /// the smallest margin of its checks and which check it is
    pub smallest_margin: Option<f64>,
    pub binding_check: Option<CheckKind>,
    /// every check's margin, in the concept's order
    pub margins: Vec<CheckMargin>,
    /// share of the site's sea states it connects in [-]
    pub operability: f64,
    /// added cost per trip against no mitigation [USD]
    pub added_cost_per_trip_usd: f64,
}

/// One check's margin in one case.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct CheckMargin {
    pub kind: CheckKind,
    pub margin: Option<f64>,
}

/// The deciding quantities in one case.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Outcome {
    /// the largest minimum RPM for T1 over the slip interval's bit depths [rpm]
    pub required_rpm: Option<f64>,
    /// the minimum RPM for T1 with the bit at TD [rpm]
    pub min_rpm_t1_at_td: Option<f64>,
    pub concepts: Vec<ConceptOutcome>,
    /// the model-based ranking, best first
    pub ranking: Vec<String>,
}

/// One input at its two ends.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct InputOutcome {
    pub input: Input,
    pub low: Outcome,
    pub high: Outcome,
}

/// `stickslip sensitivity --json`.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct SensitivityResult {
    pub base: Outcome,
    pub inputs: Vec<InputRange>,
    pub outputs: Vec<InputOutcome>,
}

/// The study with one input set to `value`.
fn varied(study: &Study, input: Input, value: f64) -> Result<Study, String> {
    let mut s = study.clone();
    match input {
        Input::Friction => s.friction = value,
        Input::RestoreFraction => s.restore_fraction = value,
        Input::TorqueBasis => {}
        Input::HeaveHeight => s.heave.height = value,
        Input::HeavePeriod => s.heave.period = value,
        Input::BitDepth => s = study.with_total_depth(value).map_err(|e| e.to_string())?,
        Input::StandLength => s.concepts.connection.stand_length = value,
    }
    s.operability.spot_check_connections = 0;
    Ok(s)
}

/// Which torque the tools are sized for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TorqueBasis {
    /// as the study says (its `required_torque`, or the mechanics core's hoisting torque)
    Study,
    /// the surface torque of off-bottom rotation (static normal forces)
    Rotating,
    /// the surface torque while hoisting (the thesis's basis)
    Hoisting,
}

/// The PDM tool's settings fixed to the stack and pumps of `sizing` (the study's design), so
/// that a varied case checks that tool rather than sizing a new one.
fn fixed_stack(
    settings: &mut crate::domain::concepts::ConceptSettings,
    sizing: &concepts::pdm_tool::Sizing,
) {
    let p = &mut settings.pdm;
    p.motor = Some(sizing.motor.clone());
    p.motors = Some(sizing.motors);
    p.arrangement = Some(sizing.arrangement);
    p.gear_ratio = Some(sizing.gear_ratio);
    p.flow = Some(sizing.motor_flow_m3_s);
    p.pump = Some(sizing.pump.clone());
    p.pumps = Some(sizing.pumps);
    p.liner = Some(sizing.liner_m);
    p.spm = Some(sizing.spm);
}

/// The deciding quantities of `study` with the tools sized for `basis`.
pub fn outcome(study: &Study, basis: TorqueBasis) -> Result<Outcome, String> {
    outcome_of(study, basis, None)
}

/// [`outcome`], the PDM tool fixed to `design` (the study's sizing) when given.
fn outcome_of(
    study: &Study,
    basis: TorqueBasis,
    design: Option<&concepts::pdm_tool::Sizing>,
) -> Result<Outcome, String> {
    let mech = mechanics::analyse(study).map_err(|e| e.to_string())?;
    let mut settings = study.concepts.clone();
    if let Some(d) = design {
        fixed_stack(&mut settings, d);
    }
    match basis {
        TorqueBasis::Study => {}
        TorqueBasis::Rotating => settings.required_torque = Some(mech.surface_torque_rotating_nm),
        TorqueBasis::Hoisting => settings.required_torque = Some(mech.surface_torque_nm),
    }
    let results: ConceptResults = concepts::evaluate_with(study, &mech, &study.catalogs, &settings)
        .map_err(|e| e.to_string())?;
    let op =
        crate::results::operability::analyse(study, &mech, &results).map_err(|e| e.to_string())?;
    // the bottom-hole pressures are not re-run per end: criteria that read them keep
    // their subjective scores here
    let numbers = super::model_numbers(&results, &op, None);
    let ranking = scoring::score_study(
        &super::model_based(&study.scoring, op.no_rotation_operability),
        Ok(numbers),
        &ScoringExtras {
            force_derived: true,
            ..ScoringExtras::default()
        },
        &|_| {},
    )
    .map_err(|e| e.to_string())?
    .ranking;
    let concepts = results
        .concepts
        .iter()
        .map(|c| {
            let binding = c.smallest_margin();
            ConceptOutcome {
                name: c.name.clone(),
                feasible: c.feasible,
                smallest_margin: binding.and_then(|k| k.margin),
                binding_check: binding.map(|k| k.kind),
                margins: c
                    .checks
                    .iter()
                    .map(|k| CheckMargin {
                        kind: k.kind,
                        margin: k.margin,
                    })
                    .collect(),
                added_cost_per_trip_usd: c.added_cost_per_trip_usd,
                operability: op
                    .concepts
                    .iter()
                    .find(|o| o.name == c.name)
                    .map_or(0.0, |o| o.operability),
            }
        })
        .collect();
    Ok(Outcome {
        required_rpm: results.speed_envelope.max_rpm,
        min_rpm_t1_at_td: mech.windows.t1.min_rpm,
        concepts,
        ranking,
    })
}

/// Vary every input of the study's ranges alone, low and high, in parallel.
pub fn run(study: &Study) -> Result<SensitivityResult, String> {
    let r = &study.sensitivity;
    let mut inputs = vec![
        InputRange {
            name: Input::Friction,
            base: study.friction,
            low: r.friction.low,
            high: r.friction.high,
        },
        InputRange {
            name: Input::RestoreFraction,
            base: study.restore_fraction,
            low: r.restore_fraction.low,
            high: r.restore_fraction.high,
        },
    ];
    if r.torque_basis {
        inputs.push(InputRange {
            name: Input::TorqueBasis,
            base: 1.0,
            low: 0.0,
            high: 1.0,
        });
    }
    inputs.extend([
        InputRange {
            name: Input::HeaveHeight,
            base: study.heave.height,
            low: r.heave_height.low,
            high: r.heave_height.high,
        },
        InputRange {
            name: Input::HeavePeriod,
            base: study.heave.period,
            low: r.heave_period.low,
            high: r.heave_period.high,
        },
        InputRange {
            name: Input::BitDepth,
            base: study.total_depth,
            low: r.bit_depth.low,
            high: r.bit_depth.high,
        },
        InputRange {
            name: Input::StandLength,
            base: study.concepts.connection.stand_length,
            low: r.stand_length.low,
            high: r.stand_length.high,
        },
    ]);
    let mut quick = study.clone();
    quick.operability.spot_check_connections = 0;
    let base = outcome(&quick, TorqueBasis::Study)?;
    // the tool as the study designs it, kept in every case
    let mech = mechanics::analyse(&quick).map_err(|e| e.to_string())?;
    let design = concepts::evaluate(&quick, &mech)
        .map_err(|e| e.to_string())?
        .pdm_tool()
        .map(|p| p.sizing.clone());
    let cases: Vec<(usize, bool)> = (0..inputs.len())
        .flat_map(|i| [(i, false), (i, true)])
        .collect();
    let done: Vec<Outcome> = cases
        .par_iter()
        .map(|&(i, high)| {
            let range = &inputs[i];
            let value = if high { range.high } else { range.low };
            let s = varied(study, range.name, value)?;
            let basis = match (range.name, high) {
                (Input::TorqueBasis, false) => TorqueBasis::Rotating,
                (Input::TorqueBasis, true) => TorqueBasis::Hoisting,
                _ => TorqueBasis::Study,
            };
            outcome_of(&s, basis, design.as_ref())
        })
        .collect::<Result<_, String>>()?;
    let outputs = inputs
        .iter()
        .enumerate()
        .map(|(i, range)| InputOutcome {
            input: range.name,
            low: done[2 * i].clone(),
            high: done[2 * i + 1].clone(),
        })
        .collect();
    Ok(SensitivityResult {
        base,
        inputs,
        outputs,
    })
}
