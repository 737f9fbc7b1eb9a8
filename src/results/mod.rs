//! The one orchestrator: a checked [`Study`] → one typed, serialisable [`StudyResult`].
//!
//! Every layer runs here once, in order (mechanics, sweeps, vibration, concepts, scoring,
//! the time-domain checks), and its result is stored unchanged. The renderers
//! ([`crate::report`]) only read a `StudyResult`; `study.json` is that same value and reads
//! back into it, so every number the report shows can be exported and traced to a key.

pub mod assessment;
pub mod differences;
pub mod hydraulics;
pub mod keys;
pub mod motor;
pub mod operability;
pub mod operating_envelope;
pub mod sensitivity;
pub mod sweep;
pub mod table9;
pub mod validation;

use serde::{Deserialize, Serialize};

use crate::concepts::{self, ConceptResults};
use crate::domain::string::Section;
use crate::domain::{Study, WellKind, WindowMethod};
use crate::input::StudyFile;
use crate::mechanics::heave::{displacement, WindowRegime};
use crate::mechanics::vibration::analysis::{self as vib, VibrationResult};
use crate::mechanics::{self, LengthRow, MechanicsResult, ProfileRow, WaveSweep};
use crate::scoring::{self, ScoreResult, ScoringExtras};
pub use keys::{KeyId, KeyNumber};
pub use motor::MotorCurves;
pub use sweep::RpmSweep;
pub use table9::Table9;
pub use validation::Validation;

/// Version of the `study.json` layout; bumped on a breaking change of a key.
///
/// 2: every part typed (no free-form JSON inside); SI values throughout (the PDM sizing's
/// flows, pressures and liner, the motor curves, the checks' requirement and capacity);
/// findings, notes and labels are typed facts instead of sentences; `connections_with_tool`
/// beside `connections_per_trip`.
///
/// 3: concepts as models: each entry of `concepts.concepts` carries its `pattern`,
/// `capacity`, `deliverable` speed, `sequence`, `capex_usd`, `reliability_per_connection`,
/// `review` and its own `detail` (the PDM sizing, the swivel subs, the IRN's sequence), in
/// place of the fixed `concepts.pdm_tool`, `.swivel_sub` and `.rotating_irn`; the mechanics'
/// windows are `windows`, `windows_exact` and `windows_thesis_grid` (`t1`/`t2` with
/// `duration_s` and `min_rpm`) in place of twelve flat fields; `assessment.reliability` per
/// concept in place of `assessment.swivel_string`; the simulated patterns name their
/// concepts. Format 4: `assessment.decision` is the one typed verdict (`verdict.kind`
/// `pilot`, `pilot_if_lost_time_exceeds`, `measure_first`, `no_concept_feasible`,
/// `not_worth_it`) in place of `not_needed`/`pilot`/`feasible_but_costly`/`none_feasible`;
/// `cost_benefit` is per well with capital, development and failure cost, `net_usd_per_well`
/// `null` without a user lost time per event; `payback_wells` replaces `payback_trips`.
pub const FORMAT_VERSION: u32 = 4;

/// Everything a report shows, in SI units.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct StudyResult {
    pub format_version: u32,
    /// "stickslip 0.1.0"
    pub generator: String,
    pub inputs: Inputs,
    pub summary: Summary,
    /// `stickslip mechanics` for the study as given
    pub mechanics: MechanicsResult,
    /// `stickslip profile`, every `profile_stride_nodes`-th node (and the bit)
    pub profile: Profile,
    /// two heave periods with the critical windows placed on the curve (Figs. 11, 12, 16)
    pub heave: HeaveTrace,
    /// `stickslip sweep lengths` (Table 5, Figs. 18, 20)
    pub length_sweep: Vec<LengthRow>,
    /// `stickslip sweep waves` (Table 7, Figs. 21, 22)
    pub wave_sweeps: Vec<WaveSweep>,
    /// the embedded thesis base case beside the thesis's published numbers
    pub validation: Validation,
    /// `stickslip vibration --json --response`
    pub vibration: VibrationResult,
    /// natural frequencies over the length sweep (Fig. 30)
    pub vibration_vs_length: Vec<ModesAtLength>,
    /// `stickslip concepts --json`
    pub concepts: ConceptResults,
    /// `stickslip score --json` with the report's weights: the thesis's subjective scores
    pub scoring: ScoreResult,
    /// the same criteria with every number the models supply: derived criteria on, plus
    /// feasibility and operability (the model-based ranking beside the thesis's)
    pub scoring_models: ScoreResult,
    /// `stickslip operability --json`: the site's sea states, the vessel, each concept's share
    /// of the year and the waiting on weather it saves
    pub operability: crate::results::operability::OperabilityResult,
    /// `stickslip sensitivity --json`: each uncertain input at the ends of its range
    pub sensitivity: sensitivity::SensitivityResult,
    /// each concept's rotation pattern through the time-domain simulator
    pub dynamic: DynamicChecks,
    /// the PDM tool's catalogue motor as curves with the chosen operating point (section 7.1.1)
    pub pdm_motor: Option<MotorCurves>,
    /// thesis Table 9 beside this model (thesis Table 8 data on the embedded base case)
    pub table9: Table9,
    /// `stickslip surge --json`: surge and swab in the slips, the BHP per rotation pattern
    pub hydraulics: hydraulics::HydraulicsResult,
    /// the decision: speed band, cost–benefit against today's practice, reliability,
    /// assumptions, review questions
    pub assessment: assessment::Assessment,
    /// `stickslip envelope --json`: the operating envelope per bit depth from the
    /// simulator (speed requirement, torsion, pressure and heave limits, operability)
    #[serde(default)]
    pub envelope: Option<operating_envelope::OperatingEnvelope>,
    /// why there is no envelope, when there is none
    #[serde(default)]
    pub envelope_skipped: Option<Skipped>,
}

/// The natural frequencies of the string at one length of the sweep.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct ModesAtLength {
    pub length_m: f64,
    pub length_ft: f64,
    pub modes_rpm: Vec<f64>,
    pub analytic_rpm: Vec<f64>,
}

pub use crate::concepts::{PatternGroup, RotationPattern};

/// The concepts' rotation patterns run through `stickslip simulate` at the required RPM.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct DynamicChecks {
    /// surface speed: the quasi-static minimum RPM for T1 (eq. 5.30) [rpm]
    pub rpm: Option<f64>,
    /// simulated time per case [s]
    pub duration_s: f64,
    pub cases: Vec<DynamicCheck>,
    /// why there are no cases, when there are none
    pub skipped: Option<Skipped>,
    /// each rotation pattern over top-drive speed, beside eq. 5.30 (coarser elements)
    pub sweep: Option<RpmSweep>,
    /// why there is no sweep, when there is none
    pub sweep_skipped: Option<Skipped>,
}

/// Why a time-domain check did not run.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Skipped {
    /// no minimum RPM (the T1 window is unbounded): nothing to check
    NoRequirement,
    /// the simulator could not run this study
    SimulatorFailed { reason: String },
}

/// One rotation pattern, simulated (keys as `stickslip simulate --json`).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct DynamicCheck {
    pub pattern: RotationPattern,
    /// the concepts whose pattern the simulator runs this way
    #[serde(default)]
    pub concepts: Vec<String>,
    pub surface_rpm: f64,
    pub heave_cycles: f64,
    pub axial_slips: usize,
    pub slips_per_cycle: f64,
    pub max_bha_axial_velocity_m_s: f64,
    /// largest BHA axial acceleration (the velocity change over the simulator's averaging
    /// window) [m/s²]
    pub max_bha_axial_acceleration_m_s2: f64,
    /// the largest elastic energy one counted slip released [J]; 0 without a slip
    pub max_slip_energy_j: f64,
    pub bit_stick_fraction: f64,
    pub max_bit_rpm: f64,
}

/// Simulate each distinct rotation pattern of the study's concepts (`groups`, no rotation
/// first; [`crate::concepts::pattern_groups`]) at the minimum RPM, three heave periods each.
fn dynamic_checks(study: &Study, min_rpm: Option<f64>, groups: &[PatternGroup]) -> DynamicChecks {
    use crate::simulation::{self, RunSpec, Sea};
    use rayon::prelude::*;
    let duration = 3.0 * study.heave.period;
    let none = |skipped: Skipped| DynamicChecks {
        rpm: min_rpm,
        duration_s: duration,
        cases: Vec::new(),
        skipped: Some(skipped),
        sweep: None,
        sweep_skipped: None,
    };
    let Some(rpm) = min_rpm else {
        return none(Skipped::NoRequirement);
    };
    let cases: Vec<(RotationPattern, Vec<String>, simulation::Rotation)> = groups
        .iter()
        .map(|g| {
            let at = if g.pattern == RotationPattern::NoRotation {
                0.0
            } else {
                rpm
            };
            (
                g.pattern,
                g.concepts.clone(),
                hydraulics::simulator_rotation(&g.pattern, at),
            )
        })
        .collect();
    let runs: Vec<Result<DynamicCheck, String>> = cases
        .into_par_iter()
        .map(|(pattern, concepts, rotation)| {
            let spec = RunSpec {
                duration,
                rotation,
                sea: Sea::Regular(study.heave),
                drive_md: None,
                trapped_torque: Default::default(),
            };
            let r =
                simulation::simulate(study, &study.simulation, &spec).map_err(|e| e.to_string())?;
            Ok(DynamicCheck {
                pattern,
                concepts,
                surface_rpm: r.surface_rpm,
                heave_cycles: r.heave_cycles,
                axial_slips: r.axial_slips,
                slips_per_cycle: r.slips_per_cycle,
                max_bha_axial_velocity_m_s: r.max_bha_axial_velocity_m_s,
                max_bha_axial_acceleration_m_s2: r.max_bha_axial_acceleration_m_s2,
                max_slip_energy_j: r.max_slip_energy_j,
                bit_stick_fraction: r.bit_stick_fraction,
                max_bit_rpm: r.max_bit_rpm,
            })
        })
        .collect();
    match runs.into_iter().collect::<Result<Vec<_>, _>>() {
        Ok(cases) => DynamicChecks {
            rpm: min_rpm,
            duration_s: duration,
            cases,
            skipped: None,
            sweep: None,
            sweep_skipped: None,
        },
        Err(reason) => none(Skipped::SimulatorFailed { reason }),
    }
}

/// What the report changes in the study's own settings.
#[derive(Clone, Debug, Default)]
pub struct RunOptions {
    /// `--weight NAME=W` for the scoring, already parsed and applied by the caller to
    /// `study.scoring` — kept here for the record of what the report was asked
    pub weights: Vec<(String, f64)>,
}

/// The study's inputs as read and as used.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Inputs {
    pub name: String,
    /// file name, or the embedded default
    pub origin: String,
    /// the study file after `--set` overrides, units as the user wrote them
    pub file: StudyFile,
    pub well_kind: WellKind,
    pub total_depth_m: f64,
    pub kick_off_md_m: f64,
    pub end_of_build_md_m: f64,
    /// largest inclination along the well [deg]
    pub max_inclination_deg: f64,
    pub sections: Vec<Section>,
    pub youngs_modulus_pa: f64,
    pub shear_modulus_pa: f64,
    pub steel_density_kg_m3: f64,
    pub friction: f64,
    pub buoyancy_factor: f64,
    /// the mud density the buoyancy factor implies (or the one given) [kg/m³]
    pub mud_density_kg_m3: f64,
    pub gravity_m_s2: f64,
    pub step_m: f64,
    pub heave_height_m: f64,
    pub heave_period_s: f64,
    pub restore_fraction: f64,
    pub window_method: WindowMethod,
    pub sweep_lengths_m: Vec<f64>,
    pub sweep_waves: Vec<WaveInput>,
    /// values that are legal but outside their plausible range
    pub warnings: Vec<crate::input::Diagnostic>,
    /// the settings that differ from the thesis's base case, each with both values and why
    #[serde(default)]
    pub differences_from_thesis: Vec<differences::SettingDifference>,
}

#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct WaveInput {
    pub height_m: f64,
    pub period_s: f64,
}

/// The answer's facts and the numbers it rests on; the presentation layer writes the words.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Summary {
    /// the concept the trade study ranks first
    pub ranked_first: Option<String>,
    /// the checks the first-ranked concept fails as sized
    pub ranked_first_fails: Vec<concepts::CheckKind>,
    /// the concepts that pass every check
    pub feasible: Vec<String>,
    /// share of the Monte-Carlo draws in which the first-ranked concept ranks first
    pub first_rank_probability: Option<f64>,
    /// the headline numbers, each with its key in `study.json`
    pub key_numbers: Vec<KeyNumber>,
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Profile {
    pub stride_nodes: usize,
    pub rows: Vec<ProfileRow>,
}

/// Heave over two periods and where the windows sit on it.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct HeaveTrace {
    pub amplitude_m: f64,
    pub period_s: f64,
    pub critical_displacement_m: f64,
    pub samples: Vec<HeaveSample>,
    pub windows: Vec<WindowMark>,
}

#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct HeaveSample {
    pub time_s: f64,
    pub displacement_m: f64,
}

/// Which critical window.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
pub enum Window {
    /// the fastest: centred on the passage through mean sea level
    T1,
    /// the slowest: over a crest or trough
    T2,
}

/// A critical window drawn on the heave curve: the string sticks at `start`, and the BHA
/// slips when the rig has moved x_crit away, at `end`.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct WindowMark {
    pub window: Window,
    pub start_s: f64,
    pub end_s: f64,
    pub start_m: f64,
    pub end_m: f64,
}

/// Stages of [`run`], for a progress bar.
pub const STAGES: &[&str] = &[
    "mechanics",
    "profile",
    "length sweep",
    "wave sweeps",
    "validation",
    "vibration",
    "concepts",
    "hydraulics",
    "operability",
    "scoring",
    "sensitivity",
    "dynamic check and rpm sweep",
    "operating envelope",
];

/// The orchestrator could not finish: the layer that failed, its error, and whether the
/// study is the user's to fix or the program has a bug.
#[derive(Debug, thiserror::Error)]
#[error("{layer}: {source}")]
pub struct RunError {
    pub layer: &'static str,
    pub fault: Fault,
    pub source: Box<dyn std::error::Error + Send + Sync>,
}

/// Whose a [`RunError`] is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fault {
    /// the study as given cannot be analysed (a geometry the model does not take, a
    /// setting outside the model's validity): the user's to fix
    Study,
    /// something the program guarantees failed (the embedded study, a model invariant)
    Bug,
}

impl RunError {
    /// Is this the user's to fix, rather than a bug?
    pub fn is_user_error(&self) -> bool {
        self.fault == Fault::Study
    }
}

fn layer<T, E>(name: &'static str, fault: Fault, r: Result<T, E>) -> Result<T, RunError>
where
    E: Into<Box<dyn std::error::Error + Send + Sync>>,
{
    r.map_err(|e| RunError {
        layer: name,
        fault,
        source: e.into(),
    })
}

/// A scoring's error, the user's or a bug as the scoring layer says.
fn scored<T>(r: Result<T, scoring::ScoringError>) -> Result<T, RunError> {
    r.map_err(|e| RunError {
        layer: "scoring",
        fault: if e.is_user_error() {
            Fault::Study
        } else {
            Fault::Bug
        },
        source: Box::new(e),
    })
}

/// Run every layer for a loaded study. `progress(stage)` is called before each of [`STAGES`].
pub fn run(
    loaded: &crate::input::Loaded,
    progress: &mut dyn FnMut(&str),
) -> Result<StudyResult, RunError> {
    let study = &loaded.study;
    progress(STAGES[0]);
    let mechanics = layer("mechanics", Fault::Study, mechanics::analyse(study))?;
    progress(STAGES[1]);
    let full_profile = layer("profile", Fault::Study, mechanics::profile(study))?;
    progress(STAGES[2]);
    let length_sweep = layer(
        "length sweep",
        Fault::Study,
        mechanics::sweep_lengths(study),
    )?;
    progress(STAGES[3]);
    let wave_sweeps = layer("wave sweep", Fault::Study, mechanics::sweep_waves(study))?;
    progress(STAGES[4]);
    // the embedded thesis study: it always loads and runs, or the program is broken
    let thesis_base = layer(
        "validation",
        Fault::Bug,
        crate::input::load_study(crate::input::Source::Thesis, &[]),
    )?;
    let validation = layer(
        "validation",
        Fault::Bug,
        validation::against_thesis(&thesis_base),
    )?;
    progress(STAGES[5]);
    let options = vib::VibrationOptions {
        response: true,
        shape_rpm: mechanics.windows.t1.min_rpm,
    };
    let vibration = layer(
        "vibration",
        Fault::Study,
        vib::analyse(study, &study.vibration, options),
    )?;
    let mut vibration_vs_length = Vec::new();
    for row in &length_sweep {
        let cut = layer(
            "vibration",
            Fault::Study,
            study.with_total_depth(row.length_m),
        )?;
        let at = layer(
            "vibration",
            Fault::Study,
            vib::analyse(&cut, &study.vibration, vib::VibrationOptions::default()),
        )?;
        vibration_vs_length.push(ModesAtLength {
            length_m: row.length_m,
            length_ft: row.length_ft,
            modes_rpm: at.modes.iter().map(|m| m.rpm).collect(),
            analytic_rpm: at.analytic_rpm,
        });
    }
    progress(STAGES[6]);
    let concepts = layer(
        "concepts",
        Fault::Study,
        concepts::evaluate(study, &mechanics),
    )?;
    let groups = concepts::pattern_groups(&concepts.patterns());
    progress(STAGES[7]);
    let hydraulics = layer(
        "hydraulics",
        Fault::Study,
        hydraulics::hydraulics(study, mechanics.windows.t1.min_rpm, &groups),
    )?;
    progress(STAGES[8]);
    let operability = layer(
        "operability",
        Fault::Study,
        crate::results::operability::analyse(study, &mechanics, &concepts),
    )?;
    progress(STAGES[9]);
    let numbers = model_numbers(&concepts, &operability, Some(&hydraulics));
    let scoring = scored(scoring::score_study(
        &study.scoring,
        Ok(numbers.clone()),
        &ScoringExtras::default(),
        &|_| {},
    ))?;
    let scoring_models = scored(scoring::score_study(
        &model_based(&study.scoring, operability.no_rotation_operability),
        Ok(numbers),
        &ScoringExtras::default(),
        &|_| {},
    ))?;
    progress(STAGES[10]);
    let sensitivity = layer("sensitivity", Fault::Study, sensitivity::run(study))?;
    progress(STAGES[11]);
    // the check (3 cases) leaves a core idle on 2 cores: run the sweep beside it
    let (mut dynamic, swept) = rayon::join(
        || dynamic_checks(study, mechanics.windows.t1.min_rpm, &groups),
        || sweep::rpm_sweep(study, &mechanics, &groups),
    );
    match swept {
        Ok(s) => dynamic.sweep = Some(s),
        Err(reason) => dynamic.sweep_skipped = Some(Skipped::SimulatorFailed { reason }),
    }
    let pdm_motor = concepts.pdm_tool().and_then(|pdm| {
        study
            .catalogs
            .motor(&pdm.sizing.motor)
            .ok()
            .map(|m| motor::curves(m, &pdm.sizing))
    });
    progress(STAGES[12]);
    let (envelope, envelope_skipped) =
        match operating_envelope::run(study, &mechanics, &concepts, &|_| {}) {
            Ok(e) => (Some(e), None),
            Err(reason) => (None, Some(Skipped::SimulatorFailed { reason })),
        };
    let table9 = layer("table 9", Fault::Bug, table9::table9(&thesis_base))?;
    let assessment = assessment::assess(&assessment::Layers {
        study,
        file: &loaded.file,
        mechanics: &mechanics,
        vibration: &vibration,
        concepts: &concepts,
        operability: &operability,
        scoring: &scoring,
        scoring_models: &scoring_models,
        sensitivity: &sensitivity,
        dynamic: &dynamic,
        hydraulics: &hydraulics,
        envelope: envelope.as_ref(),
    });

    let profile = decimate(full_profile, 600);
    let heave = heave_trace(study, &mechanics);
    let mut inputs = inputs(loaded, &mechanics, &profile);
    inputs.differences_from_thesis = differences::differences(
        study,
        &loaded.file,
        loaded.origin == crate::input::DEFAULT_STUDY_LABEL,
        &thesis_base,
    );
    let summary = summary(&mechanics, &scoring, &concepts);
    Ok(StudyResult {
        format_version: FORMAT_VERSION,
        generator: format!("stickslip {}", env!("CARGO_PKG_VERSION")),
        inputs,
        summary,
        mechanics,
        profile,
        heave,
        length_sweep,
        wave_sweeps,
        validation,
        vibration,
        vibration_vs_length,
        concepts,
        scoring,
        scoring_models,
        operability,
        sensitivity,
        dynamic,
        pdm_motor,
        table9,
        hydraulics,
        assessment,
        envelope,
        envelope_skipped,
    })
}

/// The concept models' numbers that derived criteria read (`feasible.<concept>`,
/// `operability.<concept>`, `bhp_range_bar.<concept>` …): the concepts, their operability
/// at the site and, when given, the bottom-hole pressure of their rotation patterns. The
/// one assembly of them for the study, `stickslip score` and the sensitivity study.
pub fn model_numbers(
    concepts: &ConceptResults,
    operability: &crate::results::operability::OperabilityResult,
    hydraulics: Option<&hydraulics::HydraulicsResult>,
) -> std::collections::BTreeMap<String, f64> {
    let mut numbers = scoring::concept_inputs(concepts);
    numbers.extend(operability::operability_inputs(operability));
    if let Some(h) = hydraulics {
        numbers.extend(scoring::pressure_inputs(&hydraulics::concept_pressures(h)));
    }
    numbers
}

/// Keep about `target` rows: every k-th node, always the last (the bit).
fn decimate(rows: Vec<ProfileRow>, target: usize) -> Profile {
    let stride = rows.len().div_ceil(target.max(1)).max(1);
    let last = rows.len().saturating_sub(1);
    let rows = rows
        .into_iter()
        .enumerate()
        .filter(|(i, _)| i % stride == 0 || *i == last)
        .map(|(_, r)| r)
        .collect();
    Profile {
        stride_nodes: stride,
        rows,
    }
}

/// Heave Y(t) = A·sin(ωt) over two periods (eq. 5.22) with the chosen windows placed where
/// they occur: T1 centred on the up-crossing of mean sea level in the second period, T2
/// starting where the rising rig is x_crit below the crest (section 5.2.2, Fig. 16).
fn heave_trace(study: &Study, m: &MechanicsResult) -> HeaveTrace {
    let wave = study.heave;
    let a = wave.amplitude();
    let w = wave.angular_frequency();
    let x = m.critical_displacement_m;
    let n = 400;
    let samples = (0..=n)
        .map(|i| {
            let t = 2.0 * wave.period * i as f64 / n as f64;
            HeaveSample {
                time_s: t,
                displacement_m: displacement(&wave, t, 0.0),
            }
        })
        .collect();
    let mut windows = Vec::new();
    let slipping = matches!(
        m.window_regime,
        WindowRegime::BothFinite | WindowRegime::T2Unbounded
    );
    let mark = |window, start: f64, length: f64| WindowMark {
        window,
        start_s: start,
        end_s: start + length,
        start_m: displacement(&wave, start, 0.0),
        end_m: displacement(&wave, start + length, 0.0),
    };
    if let (true, Some(t1)) = (slipping, m.windows.t1.duration_s) {
        windows.push(mark(Window::T1, wave.period - t1 / 2.0, t1));
    }
    if let (true, Some(t2)) = (slipping && x < a, m.windows.t2.duration_s) {
        windows.push(mark(Window::T2, (1.0 - x / a).asin() / w, t2));
    }
    HeaveTrace {
        amplitude_m: a,
        period_s: wave.period,
        critical_displacement_m: x,
        samples,
        windows,
    }
}

fn inputs(loaded: &crate::input::Loaded, m: &MechanicsResult, profile: &Profile) -> Inputs {
    let study = &loaded.study;
    Inputs {
        name: study.name.clone(),
        origin: loaded.origin.clone(),
        file: loaded.file.clone(),
        well_kind: study.well_kind,
        total_depth_m: study.total_depth,
        kick_off_md_m: m.kick_off_md_m,
        end_of_build_md_m: m.end_of_build_md_m,
        max_inclination_deg: profile
            .rows
            .iter()
            .map(|r| r.inclination_deg)
            .fold(0.0, f64::max),
        sections: m.sections.clone(),
        youngs_modulus_pa: study.steel.youngs_modulus,
        shear_modulus_pa: study.steel.shear_modulus,
        steel_density_kg_m3: study.steel.density,
        friction: study.friction,
        buoyancy_factor: study.buoyancy_factor,
        mud_density_kg_m3: study.mud_density,
        gravity_m_s2: study.gravity,
        step_m: study.step,
        heave_height_m: study.heave.height,
        heave_period_s: study.heave.period,
        restore_fraction: study.restore_fraction,
        window_method: study.windows,
        sweep_lengths_m: study.sweeps.lengths.clone(),
        sweep_waves: study
            .sweeps
            .waves
            .iter()
            .map(|w| WaveInput {
                height_m: w.height,
                period_s: w.period,
            })
            .collect(),
        warnings: loaded.warnings.clone(),
        differences_from_thesis: Vec::new(),
    }
}

fn summary(m: &MechanicsResult, scoring: &ScoreResult, concepts: &ConceptResults) -> Summary {
    let ranked_first = scoring.ranking.first().cloned();
    let ranked_first_fails = ranked_first
        .as_deref()
        .and_then(|name| concepts.concept(name))
        .map(|c| c.failed().map(|k| k.kind).collect())
        .unwrap_or_default();
    let feasible = concepts
        .concepts
        .iter()
        .filter(|c| c.feasible)
        .map(|c| c.name.clone())
        .collect();
    let first_rank_probability = ranked_first.as_ref().and_then(|best| {
        let k = scoring.concepts.iter().position(|c| c == best)?;
        scoring.rank_probabilities.get(k)?.first().copied()
    });
    Summary {
        ranked_first,
        ranked_first_fails,
        feasible,
        first_rank_probability,
        key_numbers: keys::key_numbers(m),
    }
}

/// The name of the criterion that carries a model's number beside the user's criterion
/// `criterion`, from the derived input `input`: "Safety (model: window_margin_bar)".
pub fn twin_name(criterion: &str, input: &str) -> String {
    format!("{criterion} (model: {input})")
}

/// The study's criteria with what only the models can score added beside them. A criterion
/// the user scored keeps the user's scores; where the criteria file says a model number can
/// score it (`derived`), that number becomes a criterion of its own beside it
/// ([`twin_name`]), and the two share the criterion's weight half and half, so the model's
/// number neither replaces the user's score nor counts twice. Feasibility
/// (`feasible.<c>`: 0 → 0, 1 → 10) and operability at the site (`operability.<c>`: today's
/// no-rotation share `no_rotation` → 0, a whole year → 10 — a linear scale, so a concept
/// scores by how much of the weather it wins back) are added with weight 1, like the
/// thesis's criteria.
pub fn model_based(
    settings: &crate::domain::scoring::ScoringSettings,
    no_rotation: f64,
) -> crate::domain::scoring::ScoringSettings {
    use crate::domain::scoring::{Criterion, Derived, LinearScale};
    let mut s = settings.clone();
    let m = s.criteria.concepts.len();
    let mut twins: Vec<(Criterion, f64)> = Vec::new();
    for (cr, w) in s.criteria.criteria.iter_mut().zip(s.weights.iter_mut()) {
        if let Some(d) = cr.derived.take() {
            *w /= 2.0;
            cr.weight /= 2.0;
            twins.push((
                Criterion {
                    name: twin_name(&cr.name, &d.input),
                    weight: cr.weight,
                    scores: cr.scores.clone(),
                    comments: vec![String::new(); m],
                    derived: Some(Derived { enabled: true, ..d }),
                },
                *w,
            ));
        }
    }
    for (c, w) in twins {
        s.criteria.criteria.push(c);
        s.weights.push(w);
    }
    for (name, input, scale) in [
        (
            "Feasibility (model)",
            "feasible",
            LinearScale {
                input: (0.0, 1.0),
                score: (0.0, 10.0),
            },
        ),
        (
            "Operability (model)",
            "operability",
            LinearScale {
                input: (no_rotation.min(1.0 - 1e-9), 1.0),
                score: (0.0, 10.0),
            },
        ),
    ] {
        s.criteria.criteria.push(Criterion {
            name: name.into(),
            weight: 1.0,
            scores: vec![5.0; m],
            comments: vec![String::new(); m],
            derived: Some(Derived {
                input: input.into(),
                scale,
                enabled: true,
            }),
        });
        s.weights.push(1.0);
    }
    s.samples = 0;
    s
}
