//! What a concept is to the workbench: a [`ConceptModel`] that, given what the string needs
//! ([`Context`]), answers every question the layers above ask of a concept — how it turns
//! the string ([`RotationPattern`]), its checks against the requirement, its speed and
//! torque capacities, the fastest speed its checks allow and which check limits it
//! ([`Deliverable`]), the steps it adds to a connection ([`ConnectionStep`]), installation,
//! capital cost, mass, reliability per connection, the questions a pilot review asks
//! ([`ReviewQuestion`]) and its own typed detail for its report section
//! ([`ConceptDetail`]).
//!
//! [`registry`] lists the concepts of a study: the built-in models of [`BUILT_IN`], one
//! unit struct per concept in its own file (as ripgrep lists its flags), then the concepts
//! the study defines from data (`concepts.custom`, [`super::custom`]). Nothing above this
//! layer tells concepts apart by name: it reads these answers.

use serde::{Deserialize, Serialize};

use super::pdm_tool::{PdmToolResult, Requirement};
use super::rotating_irn::{RotatingIrnResult, StepKind as IrnStepKind};
use super::swivel_sub::{SlipInterval, StringReliability, SwivelSubResult};
use super::{Check, CheckKind, ConceptError, Requirements};
use crate::domain::catalog::Catalogs;
use crate::domain::concepts::ConceptSettings;
pub use crate::domain::concepts::RotationPattern;
use crate::domain::Study;
use crate::mechanics::MechanicsResult;

/// A tool concept: one implementation per concept, listed once in [`BUILT_IN`].
pub trait ConceptModel: Sync {
    /// The name shown everywhere and scored by the criteria file (compared
    /// case-insensitively).
    fn name(&self) -> &str;
    /// How it turns the string through a connection, from the settings alone.
    fn pattern(&self, settings: &ConceptSettings) -> RotationPattern;
    /// Everything it answers for one study.
    fn evaluate(&self, x: &Context) -> Result<Evaluation, ConceptError>;
}

/// The built-in concepts, in the thesis's order (chapter 7). Adding a modelled concept is
/// its file in `src/concepts/` and one line here.
pub static BUILT_IN: &[&dyn ConceptModel] = &[
    &super::pdm_tool::PdmTool,
    &super::swivel_sub::SwivelSub,
    &super::rotating_irn::RotatingIrn,
];

/// The concepts of a study with concept settings `settings`: the built-in ones, then the
/// study's own (`concepts.custom`), in the file's order.
pub fn registry(settings: &ConceptSettings) -> Vec<&dyn ConceptModel> {
    BUILT_IN
        .iter()
        .copied()
        .chain(settings.custom.iter().map(|c| c as &dyn ConceptModel))
        .collect()
}

/// The names of the built-in concepts.
pub fn built_in_names() -> Vec<&'static str> {
    BUILT_IN.iter().map(|m| m.name()).collect()
}

/// What a model is evaluated against: the study, the mechanics core's answer, and the
/// requirement every concept shares.
pub struct Context<'a> {
    pub study: &'a Study,
    pub mechanics: &'a MechanicsResult,
    pub catalogs: &'a Catalogs,
    pub settings: &'a ConceptSettings,
    /// torque at the PDM tool's install depth, speed and power the tools must deliver
    pub requirement: &'a Requirement,
    pub requirements: &'a Requirements,
    pub interval: &'a SlipInterval,
    /// [m]
    pub stand_length: f64,
    /// connections of the slip interval, where a tool is used
    pub connections_with_tool: u32,
}

/// What one model answers; [`super::evaluate_with`] adds the name, the pattern and the
/// per-trip numbers to make a [`super::Concept`].
#[derive(Clone, Debug, PartialEq)]
pub struct Evaluation {
    pub checks: Vec<Check>,
    pub capacity: Capacity,
    pub deliverable: Deliverable,
    /// the steps it adds to each connection
    pub sequence: Vec<ConnectionStep>,
    /// installation per trip [s]
    pub installation_s_per_trip: f64,
    /// [USD]; `None` where the concept gives none
    pub capex_usd: Option<f64>,
    /// gross weight [kg]
    pub mass_kg: f64,
    /// probability that one connection runs without a failure of the concept [-]; `None`
    /// where the concept gives none
    pub reliability_per_connection: Option<f64>,
    pub review: Vec<ReviewQuestion>,
    pub detail: ConceptDetail,
}

/// The largest speed, torque and power a concept turns the string with, as sized.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct Capacity {
    /// [rpm]
    pub speed_rpm: f64,
    /// [N·m]
    pub torque_nm: f64,
    /// [W]; `None` where the concept does not bring its own power (the swivel sub: the top
    /// drive's)
    pub power_w: Option<f64>,
}

/// Which speed a concept's number is: where the top drive is off the string, the rotary
/// (RKB) or the tool's output turns it.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum SpeedReference {
    /// the top drive turns the string (swivel sub: the top drive stays on the string)
    TopDrive,
    /// the rotating kelly bushing in the rotary table (rotating IRN), or another device at
    /// the rig floor
    Rotary,
    /// a downhole tool's output shaft, turning the string below the tool
    ToolOutput,
}

/// What sets a concept's deliverable speed.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum SpeedLimit {
    /// one of its own checks: its speed, or its power at the required torque
    Check { check: CheckKind },
    /// the top drive's rated speed (`concepts.rotating_irn.top_drive_max_speed`)
    TopDriveRating,
}

/// The fastest the concept turns the string as sized: the highest speed its checks allow.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct Deliverable {
    /// [rpm]
    pub rpm: f64,
    pub limited_by: SpeedLimit,
    pub reference: SpeedReference,
}

impl Deliverable {
    /// The lowest of `(speed [rad/s], limit)` candidates, not below 0, in rpm.
    pub fn lowest(candidates: &[(f64, SpeedLimit)], reference: SpeedReference) -> Deliverable {
        let (speed, limited_by) = candidates
            .iter()
            .copied()
            .fold(None::<(f64, SpeedLimit)>, |best, (v, l)| match best {
                Some((b, _)) if b <= v => best,
                _ => Some((v, l)),
            })
            .unwrap_or((0.0, SpeedLimit::TopDriveRating));
        Deliverable {
            rpm: speed.max(0.0) / crate::units::RAD_PER_S_PER_RPM,
            limited_by,
            reference,
        }
    }
}

/// A step a concept adds to a connection.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum StepName {
    /// the seamless hand-over between top drive and RKB or tool (Table 10)
    Transition,
    /// activating and deactivating the swivel sub (Table 10)
    SwivelActivation,
    /// a step of the rotating IRN's sequence (section 7.3)
    RotatingIrn { step: IrnStepKind },
    /// a step a study names (a custom concept's sequence)
    Named { text: String },
}

/// One step of a connection and the time it adds [s].
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct ConnectionStep {
    pub step: StepName,
    /// [s]
    pub added_s: f64,
}

/// Whether the model answers a review question.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Answer {
    Passes,
    Fails,
    /// the model cannot answer it: a question for the pilot
    Open,
}

impl Answer {
    /// [`Answer::Passes`] when `ok`, else [`Answer::Fails`].
    pub fn from_pass(ok: bool) -> Answer {
        if ok {
            Answer::Passes
        } else {
            Answer::Fails
        }
    }
}

/// Bore of a standard 18-3/4 in subsea BOP stack [m] (API Spec 16A size class), the
/// narrowest opening a tool run below the rotary table and the diverter passes.
pub const BOP_BORE_M: f64 = 18.75 * 0.0254;

/// A question a pilot review asks of a concept, with what the model says.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(tag = "question", rename_all = "snake_case")]
pub enum ReviewQuestion {
    /// where the PDM tool's flow comes from while the top drive is off the string: the
    /// rig's pumps, through a circulation path the concept does not yet define
    PdmFlowSource {
        flow_m3_s: f64,
        pumps: u32,
        standpipe_pressure_pa: f64,
        answer: Answer,
    },
    /// the motors side by side around the string: estimated outer diameter against the
    /// BOP bore (the tightest of rotary table, diverter and BOP)
    PdmOuterDiameter {
        motor_od_m: Option<f64>,
        motors: u32,
        pipe_od_m: Option<f64>,
        estimated_od_m: Option<f64>,
        bop_bore_m: f64,
        answer: Answer,
    },
    /// the tool's housing carries the hook load below it; no rating is given yet
    PdmTensileLoad { hook_load_n: f64, answer: Answer },
    /// the thesis's mass, against the motors it needs
    PdmMass {
        thesis_mass_kg: f64,
        motors: u32,
        answer: Answer,
    },
    /// every sub is a leak and failure point
    SwivelLeakPoints {
        reliability: StringReliability,
        answer: Answer,
    },
    /// making up on a string turning in the slips: the RKB reacts the make-up torque on
    /// top of the string's torque
    IrnMakeUpReaction {
        make_up_torque_nm: f64,
        string_torque_nm: f64,
        rkb_max_torque_nm: f64,
        answer: Answer,
    },
    /// a rotating string in the slips with people near the rotary: red-zone exposure
    IrnRedZone { answer: Answer },
    /// a concept defined from data: its capacities, times, cost and reliability are the
    /// study's claims, which no model checks
    ClaimedNumbers {
        source: Option<String>,
        answer: Answer,
    },
}

/// A concept's own numbers behind its report section.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum ConceptDetail {
    /// the stack evaluated and, when no stack is fixed, the search behind it
    PdmTool(Box<PdmToolResult>),
    SwivelSub(SwivelSubResult),
    RotatingIrn(RotatingIrnResult),
    /// a concept defined from data
    Custom(CustomDetail),
    /// a concept with nothing to show beyond what every concept answers (its checks,
    /// capacities, deliverable speed, sequence, cost, mass and reliability)
    None,
}

/// What a concept defined from data was checked against.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct CustomDetail {
    /// where the study says its numbers come from
    pub source: Option<String>,
    /// the torque it must turn the string against: the surface torque, or the torque at its
    /// depth for a downhole concept [N·m]
    pub torque_nm: f64,
    /// the depth that torque is taken at [m]; `None`: the surface
    pub torque_md_m: Option<f64>,
    /// the speed it must hold [rpm]
    pub required_rpm: f64,
}

/// One rotation pattern the simulator runs and the concepts it stands for.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct PatternGroup {
    pub pattern: RotationPattern,
    /// the concepts whose pattern the simulator runs this way (empty for no rotation)
    pub concepts: Vec<String>,
}

/// The distinct patterns the simulator runs for concepts that turn the string with
/// `patterns` (name, pattern), each as [`RotationPattern::simulated`]: no rotation first,
/// then in the concepts' order.
pub fn pattern_groups(patterns: &[(String, RotationPattern)]) -> Vec<PatternGroup> {
    let mut groups = vec![PatternGroup {
        pattern: RotationPattern::NoRotation,
        concepts: Vec::new(),
    }];
    for (name, p) in patterns {
        let p = p.simulated();
        match groups.iter_mut().find(|g| g.pattern == p) {
            Some(g) => g.concepts.push(name.clone()),
            None => groups.push(PatternGroup {
                pattern: p,
                concepts: vec![name.clone()],
            }),
        }
    }
    groups
}

/// Each concept of a study with concept settings `settings` and its pattern, from the
/// settings alone (no evaluation).
pub fn patterns(settings: &ConceptSettings) -> Vec<(String, RotationPattern)> {
    registry(settings)
        .iter()
        .map(|m| (m.name().to_string(), m.pattern(settings)))
        .collect()
}

/// (1 − p)ⁿ: the probability that none of `n` independent parts fails, each with
/// probability `p` [-].
///
/// # Examples
///
/// ```
/// // 491 swivel subs at 1e-3 each: e^(491·ln 0.999) = 0.612
/// let r = stickslip::concepts::series_reliability(491, 1e-3);
/// assert!((r - 0.6119).abs() < 1e-4);
/// ```
pub fn series_reliability(n: u32, p: f64) -> f64 {
    (1.0 - p).powf(n as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn downhole_and_continuous_share_one_simulated_pattern() {
        let named = |n: &str, p| (n.to_string(), p);
        let groups = pattern_groups(&[
            named("A", RotationPattern::Downhole { depth_m: 100.0 }),
            named("B", RotationPattern::Stop { stop_s: 1.0 }),
            named("C", RotationPattern::Continuous),
            named("D", RotationPattern::Stop { stop_s: 2.0 }),
        ]);
        let got: Vec<(RotationPattern, Vec<String>)> = groups
            .into_iter()
            .map(|g| (g.pattern, g.concepts))
            .collect();
        assert_eq!(
            got,
            vec![
                (RotationPattern::NoRotation, vec![]),
                (RotationPattern::Continuous, vec!["A".into(), "C".into()]),
                (RotationPattern::Stop { stop_s: 1.0 }, vec!["B".into()]),
                (RotationPattern::Stop { stop_s: 2.0 }, vec!["D".into()]),
            ]
        );
    }

    #[test]
    fn the_lowest_candidate_sets_the_speed() {
        use crate::units::RAD_PER_S_PER_RPM as RPM;
        let d = Deliverable::lowest(
            &[
                (
                    250.0 * RPM,
                    SpeedLimit::Check {
                        check: CheckKind::RkbSpeed,
                    },
                ),
                (
                    200.0 * RPM,
                    SpeedLimit::Check {
                        check: CheckKind::RkbPower,
                    },
                ),
            ],
            SpeedReference::Rotary,
        );
        assert!((d.rpm - 200.0).abs() < 1e-9);
        assert_eq!(
            d.limited_by,
            SpeedLimit::Check {
                check: CheckKind::RkbPower
            }
        );
    }
}
