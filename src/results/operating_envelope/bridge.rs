//! What the envelope needs of the concept models and of the simulator, each in one function.
//!
//! The concepts are models in one registry ([`crate::concepts::registry`]): each names its
//! rotation pattern and answers its deliverable speed and checks for a requirement, so the
//! envelope asks every model again with the torques of each bit depth
//! ([`concepts_at_depth`]). The simulator is being extended to turn the string from a depth
//! (the PDM tool's motor), to start with the trapped torque kept or released, and to report
//! the peak torque per string section. Until each lands, the closest behaviour of today
//! stands in for it here, in one function each, so that switching is a one-line change:
//!
//! | need | today | when it lands |
//! |---|---|---|
//! | rotation from below (PDM tool) | [`simulator_rotation`]: [`RotationPattern::simulated`], continuous rotation at the top | the simulator's rotation at a depth |
//! | the start state (trapped torque) | [`simulated_start`]: today's start (rotating patterns start turning with their friction torque in the string, no rotation at rest and untwisted) | the simulator's start state |
//! | peak torque at the weakest connection | [`peak_connection_torque`]: the torque of the top element, sampled at the output interval | the simulator's peak per section |
//! | an axial slip | [`counted_slips`]: the simulator's slip events that followed a true stick (the rig moved relative to the resting BHA) | the simulator's detector, once it tells a stick from a heave reversal |

use serde::{Deserialize, Serialize};

use crate::concepts::{registry, CheckKind, Concept, ConceptResults, Context, RotationPattern};
use crate::domain::concepts::TrappedTorque;
use crate::domain::Study;
use crate::mechanics::MechanicsResult;
use crate::simulation::{Rotation, RunResult, SimulationSettings, StopPhase};

/// A way of turning the string through a connection, as the envelope simulates it.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Pattern {
    /// today's practice: the string stands still in the slips
    None,
    /// continuous rotation from the top (the rotating IRN turns the string in the slips)
    Continuous,
    /// rotation from the top with one stop of `stop_s` [s] centred on the rig rising through
    /// mean sea level, then the twist restored (the swivel sub's activation)
    StopRestore { stop_s: f64 },
    /// the BHA turned from below by a motor at `install_md_m` [m] (the PDM tool); the string
    /// above it is held in the slips
    Downhole { install_md_m: f64 },
}

impl Pattern {
    /// The JSON name (`patterns[].name`, `concepts[].pattern`).
    pub fn name(&self) -> &'static str {
        match self {
            Pattern::None => "none",
            Pattern::Continuous => "continuous",
            Pattern::StopRestore { .. } => "stop_restore",
            Pattern::Downhole { .. } => "downhole",
        }
    }

    /// The envelope's pattern of a concept's [`RotationPattern`].
    pub fn of(p: &RotationPattern) -> Pattern {
        match *p {
            RotationPattern::NoRotation => Pattern::None,
            RotationPattern::Continuous => Pattern::Continuous,
            RotationPattern::Stop { stop_s } => Pattern::StopRestore { stop_s },
            RotationPattern::Downhole { depth_m } => Pattern::Downhole {
                install_md_m: depth_m,
            },
        }
    }

    /// The concepts' [`RotationPattern`] of this one.
    pub fn rotation_pattern(&self) -> RotationPattern {
        match *self {
            Pattern::None => RotationPattern::NoRotation,
            Pattern::Continuous => RotationPattern::Continuous,
            Pattern::StopRestore { stop_s } => RotationPattern::Stop { stop_s },
            Pattern::Downhole { install_md_m } => RotationPattern::Downhole {
                depth_m: install_md_m,
            },
        }
    }

    /// Does the pattern turn the string?
    pub fn rotates(&self) -> bool {
        !matches!(self, Pattern::None)
    }

    /// A key that tells patterns apart (their name and parameter), for caches.
    pub fn key(&self) -> (u8, u64) {
        match *self {
            Pattern::None => (0, 0),
            Pattern::Continuous => (1, 0),
            Pattern::StopRestore { stop_s } => (2, stop_s.to_bits()),
            Pattern::Downhole { install_md_m } => (3, install_md_m.to_bits()),
        }
    }
}

/// What the envelope needs to know of a concept beyond its checks.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConceptProfile {
    pub pattern: Pattern,
    /// the concept hands the rotation over to and from the top drive (and the RKB): on a trip
    /// the string runs on elevators with the top drive off it, so the concept cannot turn it
    pub needs_top_drive: bool,
}

/// The envelope's view of `c`: its pattern (the model's), and whether it needs the top
/// drive — from thesis chapter 7, every concept that turns the string from the rig floor
/// does: "seamless transition to and from top drive rotation is required in all three
/// solutions" (7.4); the swivel sub turns the string from the RKB after "a seamless
/// transition from top drive rotation to rotary kelly bushing (RKB) rotation" (7.2), and the
/// rotating IRN's top drive spins the stand out and in against the RKB (7.3). A downhole
/// tool turns only the string below it, driven by the mud, which a continuous circulation
/// system keeps flowing during the connection (7.1.2: "CCS is required to operate the tool
/// during drill pipe connections"; 7.4: it "does not require RKB"): the pumps, not the top
/// drive.
pub fn concept_profile(c: &Concept) -> ConceptProfile {
    ConceptProfile {
        pattern: Pattern::of(&c.pattern),
        needs_top_drive: !matches!(c.pattern, RotationPattern::Downhole { .. }),
    }
}

/// A concept at one bit depth: the fastest speed it delivers there [rpm] and the checks
/// that do not depend on the sea and fail.
#[derive(Clone, Debug, PartialEq)]
pub struct AtDepth {
    pub rpm: f64,
    pub failing: Vec<CheckKind>,
}

/// Every concept of the registry with the bit at the depth of `cut` (its mechanics
/// `mech_cut`), in the order of `concepts.concepts`: each model evaluated again for the
/// requirement the study's tools were sized for (so the PDM tool keeps its stack), with the
/// depth's surface torque and torque at the install depth in place of the study's (unless
/// the study fixes the torque). The deliverable speed comes from every capacity check —
/// the rated speed, the power cap at that torque, the spin-in margin — and the failing
/// checks are the sea-independent ones (speed and power set the speed instead).
pub fn concepts_at_depth(
    study: &Study,
    mech: &MechanicsResult,
    concepts: &ConceptResults,
    cut: &Study,
    mech_cut: &MechanicsResult,
) -> Result<Vec<AtDepth>, String> {
    let s = &study.concepts;
    let (req, mut requirements) =
        crate::concepts::requirement(study, mech, s, Some(&concepts.speed_envelope))
            .map_err(|e| e.to_string())?;
    if s.required_torque.is_none() {
        requirements.surface_torque_nm = mech_cut.surface_torque_nm;
        let install = s.pdm.install_depth.min(cut.total_depth);
        requirements.torque_at_install_depth_nm = if install <= mech_cut.kick_off_md_m {
            mech_cut.surface_torque_nm
        } else {
            crate::concepts::torque_at_depth(cut, install).map_err(|e| e.to_string())?
        };
    }
    let context = Context {
        study: cut,
        mechanics: mech_cut,
        catalogs: &study.catalogs,
        settings: s,
        requirement: &req,
        requirements: &requirements,
        interval: &concepts.interval,
        stand_length: concepts.stand_length_m,
        connections_with_tool: concepts
            .concepts
            .first()
            .map_or(0, |c| c.connections_with_tool),
    };
    registry(s)
        .iter()
        .map(|model| {
            let e = model.evaluate(&context).map_err(|e| e.to_string())?;
            Ok(AtDepth {
                rpm: e.deliverable.rpm,
                failing: e
                    .checks
                    .iter()
                    .filter(|k| {
                        !(k.kind.is_speed() || k.kind.is_power() || k.kind.depends_on_sea())
                    })
                    .filter(|k| !k.pass)
                    .map(|k| k.kind)
                    .collect(),
            })
        })
        .collect()
}

/// The simulator's rotation for `pattern` at surface speed `speed` [rad/s]: the concepts'
/// [`RotationPattern::simulated`], which runs the downhole pattern as continuous rotation at
/// the top until the simulator can turn the string from a depth.
pub fn simulator_rotation(pattern: &Pattern, speed: f64) -> Rotation {
    match pattern.rotation_pattern().simulated() {
        _ if speed <= 0.0 => Rotation::None,
        RotationPattern::NoRotation => Rotation::None,
        RotationPattern::Continuous | RotationPattern::Downhole { .. } => {
            Rotation::Constant { speed }
        }
        RotationPattern::Stop { stop_s } if stop_s <= 0.0 => Rotation::Constant { speed },
        RotationPattern::Stop { stop_s } => Rotation::Stop {
            speed,
            length: stop_s,
            phase: StopPhase::MeanSeaLevel,
        },
    }
}

/// The start state the simulator gives a run of `pattern` for the study's `trapped` torque:
/// today's start, whatever was asked (a rotating pattern starts turning with its kinetic
/// friction torque wound into the string, as if kept; no rotation starts at rest and
/// untwisted, as if released).
pub fn simulated_start(pattern: &Pattern, _trapped: TrappedTorque) -> TrappedTorque {
    if pattern.rotates() {
        TrappedTorque::Kept
    } else {
        TrappedTorque::Released
    }
}

/// The largest |torque| [N·m] at the weakest connection over the counted part of run `r`
/// (after its start-up): the torque of the top element, sampled every output interval,
/// until the simulator reports the peak per string section. The weakest connection is the
/// drill pipe's (the study's make-up torque is the drill pipe's), and the drill pipe
/// carries its largest torque at the top.
pub fn peak_connection_torque(r: &RunResult) -> Option<f64> {
    let s = &r.series;
    s.time_s
        .iter()
        .zip(&s.surface_torque_nm)
        .filter(|(t, _)| **t >= r.settle_s)
        .map(|(_, q)| q.abs())
        .fold(None, |m: Option<f64>, q| Some(m.map_or(q, |m| m.max(q))))
}

/// How many times farther than the BHA itself may creep while it counts as at rest for the
/// shortest stick (`rest_velocity` × `min_stick_time`) the rig must have moved against it
/// for a rest to be a stick: 10, 2 cm with the simulator's defaults.
pub const STICK_STRETCH_FACTOR: f64 = 10.0;

/// The axial slips of run `r` that followed a true stick: the simulator's slip events
/// (motion reaching `slip_velocity` after at least `min_stick_time` at rest) whose rest
/// before them saw the rig move at least [`STICK_STRETCH_FACTOR`] × `rest_velocity` ×
/// `min_stick_time` against the resting BHA (read from the run's output samples).
///
/// The simulator's own count also takes the BHA coming to rest with the rig at a heave
/// reversal, as a slow heave does (every reversal of a 0.45 m / 12 s heave rests the BHA for
/// 0.3 s and then moves it at 0.12 m/s: 17 "slips" of about 15 J on a frictionless
/// vertical string), whereas a stick holds the BHA while the rig stretches the string
/// (0.1 m before each 2 kJ slip at 7218 ft in the base case, 1.3 m before each 207 kJ slip
/// at TD). Until the simulator's detector tells the two apart, the envelope counts here.
pub fn counted_slips(r: &RunResult, settings: &SimulationSettings) -> usize {
    let s = &r.series;
    let threshold = STICK_STRETCH_FACTOR * settings.rest_velocity * settings.min_stick_time;
    let n = s.time_s.len();
    if n < 2 {
        return r.axial_slips;
    }
    r.slip_events
        .iter()
        .filter(|e| {
            // the last sample at or before the slip's start, then back over the rest
            let end = s
                .time_s
                .partition_point(|t| *t <= e.start_s)
                .saturating_sub(1);
            let mut start = end;
            while start > 0 && s.bha_velocity_m_s[start - 1].abs() < settings.rest_velocity {
                start -= 1;
            }
            let rig = s.heave_m[end] - s.heave_m[start];
            let bha = s.bha_position_m[end] - s.bha_position_m[start];
            // a rest shorter than a sample interval: trust the simulator
            end == start || (rig - bha).abs() >= threshold
        })
        .count()
}
