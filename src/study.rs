//! The single orchestrator: a checked [`Study`] → one serialisable [`StudyResult`].
//!
//! Every layer runs here once, in order (mechanics, sweeps, later vibration, concepts and
//! scoring), and its result is stored unchanged. The renderers (`crate::report`) only read a
//! `StudyResult`; `study.json` is that same value, so every number the report shows can be
//! exported and traced back to a key.

pub mod motor;
pub mod sweep;
pub mod table9;
pub mod validation;

use serde::{Deserialize, Serialize};

use crate::input::{Study, StudyFile, WindowMethod};
use crate::mechanics::heave::{displacement, WindowRegime};
use crate::mechanics::string::Section;
use crate::mechanics::{self, LengthRow, MechanicsResult, ProfileRow, WaveSweep};
pub use motor::MotorCurves;
pub use sweep::RpmSweep;
pub use table9::Table9;
pub use validation::Validation;

/// Version of the `study.json` layout; bump on a breaking change of a key.
pub const FORMAT_VERSION: u32 = 1;

/// The question every report answers.
pub const QUESTION: &str = "Can the drill string be kept rotating while it hangs in the slips during a connection on a heaving rig, \
and what top-drive speed does that take?";

/// Everything a report shows, in SI units.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct StudyResult {
    pub format_version: u32,
    /// "stickslip 0.1.0"
    pub generator: String,
    pub question: String,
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
    /// `stickslip vibration --json --response` (issue 3), stored as its JSON contract
    #[serde(default)]
    pub vibration: Option<serde_json::Value>,
    /// natural frequencies over the length sweep: `{length_m, length_ft, modes_rpm, analytic_rpm}`
    /// per length (Fig. 30, Table 9)
    #[serde(default)]
    pub vibration_vs_length: Option<serde_json::Value>,
    /// `stickslip concepts --json` (issue 4)
    #[serde(default)]
    pub concepts: Option<serde_json::Value>,
    /// `stickslip score --json` with the report's weights (issue 5)
    #[serde(default)]
    pub scoring: Option<serde_json::Value>,
    /// each concept's rotation pattern through the time-domain simulator (issue 7)
    #[serde(default)]
    pub dynamic: Option<DynamicChecks>,
    /// the PDM tool's catalogue motor as curves with the chosen operating point (section 7.1.1)
    #[serde(default)]
    pub pdm_motor: Option<MotorCurves>,
    /// thesis Table 9 beside this model (thesis Table 8 data on the embedded base case)
    #[serde(default)]
    pub table9: Option<Table9>,
}

/// The concepts' rotation patterns run through `stickslip simulate` at the required RPM.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct DynamicChecks {
    /// surface speed: the quasi-static minimum RPM for T1 (eq. 5.30) [rpm]
    pub rpm: Option<f64>,
    /// simulated time per case [s]
    pub duration_s: f64,
    pub cases: Vec<DynamicCheck>,
    /// why there are no cases, when there are none
    pub note: Option<String>,
    /// each rotation pattern over top-drive speed, beside eq. 5.30 (coarser elements)
    #[serde(default)]
    pub sweep: Option<RpmSweep>,
    /// why there is no sweep, when there is none
    #[serde(default)]
    pub sweep_note: Option<String>,
}

/// One rotation pattern, simulated (keys as `stickslip simulate --json`).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct DynamicCheck {
    pub pattern: String,
    /// the concepts that turn the string this way
    pub concepts: Vec<String>,
    pub surface_rpm: f64,
    pub heave_cycles: f64,
    pub axial_slips: usize,
    pub slips_per_cycle: f64,
    pub max_bha_axial_velocity_m_s: f64,
    pub bit_stick_fraction: f64,
    pub max_bit_rpm: f64,
}

/// Simulate no rotation, continuous rotation at the minimum RPM (PDM tool, rotating IRN) and
/// the swivel sub's stop of `stop_s` [s] at mean sea level, three heave periods each.
fn dynamic_checks(study: &Study, min_rpm: Option<f64>, stop_s: f64) -> DynamicChecks {
    use crate::simulation::{self, Rotation, RunSpec, Sea, StopPhase};
    use rayon::prelude::*;
    let duration = 3.0 * study.heave.period;
    let none = |note: String| DynamicChecks {
        rpm: min_rpm,
        duration_s: duration,
        cases: Vec::new(),
        note: Some(note),
        sweep: None,
        sweep_note: None,
    };
    let Some(rpm) = min_rpm else {
        return none(
            "no minimum RPM (the T1 window is unbounded): nothing to check dynamically".into(),
        );
    };
    let settings = match simulation::settings(study) {
        Ok(s) => s,
        Err(e) => return none(format!("simulation settings: {e}")),
    };
    let speed = rpm * crate::units::RAD_PER_S_PER_RPM;
    let cases: Vec<(&str, Vec<String>, Rotation)> = vec![
        ("no rotation", Vec::new(), Rotation::None),
        (
            "continuous at the minimum RPM",
            vec!["PDM tool".into(), "Rotating IRN".into()],
            Rotation::Constant { speed },
        ),
        (
            "minimum RPM with the swivel sub's stop at mean sea level",
            vec!["Swivel sub".into()],
            Rotation::Stop {
                speed,
                length: stop_s,
                phase: StopPhase::MeanSeaLevel,
            },
        ),
    ];
    let runs: Vec<Result<DynamicCheck, String>> = cases
        .into_par_iter()
        .map(|(pattern, concepts, rotation)| {
            let spec = RunSpec {
                duration,
                rotation,
                sea: Sea::Regular(study.heave),
            };
            let r = simulation::simulate(study, &settings, &spec).map_err(|e| e.to_string())?;
            Ok(DynamicCheck {
                pattern: pattern.to_string(),
                concepts,
                surface_rpm: r.surface_rpm,
                heave_cycles: r.heave_cycles,
                axial_slips: r.axial_slips,
                slips_per_cycle: r.slips_per_cycle,
                max_bha_axial_velocity_m_s: r.max_bha_axial_velocity_m_s,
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
            note: None,
            sweep: None,
            sweep_note: None,
        },
        Err(e) => none(format!("the simulator could not run this study: {e}")),
    }
}

/// What the report changes in the study's own settings.
#[derive(Clone, Debug, Default)]
pub struct RunOptions {
    /// `--weight NAME=W` for the scoring, as `stickslip score` takes them
    pub weights: Vec<String>,
    /// folder of the study file, for relative paths inside it (criteria file)
    pub base_dir: Option<std::path::PathBuf>,
}

/// The study's inputs as read and as used.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Inputs {
    pub name: String,
    /// file name, or the embedded default
    pub origin: String,
    /// the study file after `--set` overrides, units as the user wrote them
    pub file: StudyFile,
    pub well_kind: String,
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
    pub gravity_m_s2: f64,
    pub step_m: f64,
    pub heave_height_m: f64,
    pub heave_period_s: f64,
    pub restore_fraction: f64,
    pub window_method: WindowMethod,
    pub sweep_lengths_m: Vec<f64>,
    pub sweep_waves: Vec<WaveInput>,
    /// modelling assumptions the numbers rest on
    pub assumptions: Vec<String>,
}

#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct WaveInput {
    pub height_m: f64,
    pub period_s: f64,
}

/// The answer in a few lines, and the numbers it rests on.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Summary {
    /// one-sentence answer to [`QUESTION`]
    pub recommendation: String,
    pub findings: Vec<String>,
    pub key_numbers: Vec<KeyNumber>,
    /// layers not (yet) part of this report
    pub not_covered: Vec<String>,
}

/// A headline number and where it lives in `study.json`.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct KeyNumber {
    pub label: String,
    /// SI value; `None` = unbounded / no requirement
    pub value: Option<f64>,
    /// SI unit of `value`
    pub unit: String,
    /// dotted path of the value in `study.json`
    pub key: String,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Profile {
    pub stride_nodes: usize,
    pub rows: Vec<ProfileRow>,
}

/// Heave over two periods and where the windows sit on it.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct HeaveTrace {
    pub amplitude_m: f64,
    pub period_s: f64,
    pub critical_displacement_m: f64,
    pub samples: Vec<HeaveSample>,
    pub windows: Vec<WindowMark>,
}

#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub struct HeaveSample {
    pub time_s: f64,
    pub displacement_m: f64,
}

/// A critical window drawn on the heave curve: the string sticks at `start`, and the BHA
/// slips when the rig has moved x_crit away, at `end`.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct WindowMark {
    /// "T1" or "T2"
    pub label: String,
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
    "scoring",
    "dynamic check and rpm sweep",
];

/// Run every layer for `study`. `progress(stage)` is called before each of [`STAGES`].
/// Errors are the message of the layer that failed (a user-input problem of the study).
pub fn run(study: &Study, progress: &mut dyn FnMut(&str)) -> Result<StudyResult, String> {
    run_with(study, &RunOptions::default(), progress)
}

fn json_of<T: Serialize>(layer: &str, value: &T) -> Result<serde_json::Value, String> {
    serde_json::to_value(value).map_err(|e| format!("internal: {layer} result to JSON: {e}"))
}

/// [`run`] with the report's options.
pub fn run_with(
    study: &Study,
    options: &RunOptions,
    progress: &mut dyn FnMut(&str),
) -> Result<StudyResult, String> {
    progress(STAGES[0]);
    let mechanics = mechanics::analyse(study)?;
    progress(STAGES[1]);
    let full_profile = mechanics::profile(study)?;
    progress(STAGES[2]);
    let length_sweep = mechanics::sweep_lengths(study).map_err(|e| format!("length sweep: {e}"))?;
    progress(STAGES[3]);
    let wave_sweeps = mechanics::sweep_waves(study).map_err(|e| format!("wave sweep: {e}"))?;
    progress(STAGES[4]);
    let validation = validation::against_thesis()?;
    progress(STAGES[5]);
    let (vibration, vibration_vs_length) = {
        use crate::mechanics::vibration::study as vib;
        let settings = vib::settings(study).map_err(|e| e.to_string())?;
        let options = vib::VibrationOptions {
            response: true,
            shape_rpm: mechanics.min_rpm_t1,
        };
        let r = vib::analyse(study, &settings, options)?;
        let mut by_length = Vec::new();
        for row in &length_sweep {
            let at = vib::analyse(
                &study.with_total_depth(row.length_m)?,
                &settings,
                vib::VibrationOptions::default(),
            )?;
            by_length.push(serde_json::json!({
                "length_m": row.length_m,
                "length_ft": row.length_ft,
                "modes_rpm": at.modes.iter().map(|m| m.rpm).collect::<Vec<f64>>(),
                "analytic_rpm": at.analytic_rpm,
            }));
        }
        (
            json_of("vibration", &r)?,
            serde_json::Value::Array(by_length),
        )
    };
    progress(STAGES[6]);
    let catalogs = crate::concepts::catalog::Catalogs::embedded().map_err(|e| e.to_string())?;
    let concept_results = {
        let settings = crate::concepts::settings(study).map_err(|e| e.to_string())?;
        crate::concepts::evaluate_with(study, &mechanics, &catalogs, &settings)
            .map_err(|e| e.to_string())?
    };
    let concepts = json_of("concepts", &concept_results)?;
    progress(STAGES[7]);
    let scoring = json_of("scoring", &score(study, options, &concept_results)?)?;
    progress(STAGES[8]);
    // the check (3 cases) leaves a core idle on 2 cores: run the sweep beside it
    let stop_s = concept_results.swivel_sub.activation_stop_s;
    let (mut dynamic, swept) = rayon::join(
        || dynamic_checks(study, mechanics.min_rpm_t1, stop_s),
        || sweep::rpm_sweep(study, &mechanics, stop_s),
    );
    match swept {
        Ok(s) => dynamic.sweep = Some(s),
        Err(e) => dynamic.sweep_note = Some(format!("no RPM sweep: {e}")),
    }
    let pdm_motor = {
        let sizing = &concept_results.pdm_tool.sizing;
        catalogs
            .motor(&sizing.motor)
            .ok()
            .map(|m| motor::curves(m, sizing))
    };
    let table9 = table9::table9()?;

    let profile = decimate(full_profile, 600);
    let heave = heave_trace(study, &mechanics);
    let inputs = inputs(study, &mechanics, &profile);
    let summary = summary(&mechanics, &length_sweep, &scoring, &concepts);
    Ok(StudyResult {
        format_version: FORMAT_VERSION,
        generator: format!("stickslip {}", env!("CARGO_PKG_VERSION")),
        question: QUESTION.to_string(),
        inputs,
        summary,
        mechanics,
        profile,
        heave,
        length_sweep,
        wave_sweeps,
        validation,
        vibration: Some(vibration),
        vibration_vs_length: Some(vibration_vs_length),
        concepts: Some(concepts),
        scoring: Some(scoring),
        dynamic: Some(dynamic),
        pdm_motor,
        table9: Some(table9),
    })
}

/// The scoring as `stickslip score` computes it: the study's criteria, weights, method and
/// Monte-Carlo settings, then `--weight` overrides.
fn score(
    study: &Study,
    options: &RunOptions,
    concepts: &crate::concepts::ConceptResults,
) -> Result<crate::scoring::ScoreResult, String> {
    use crate::scoring::{self, MonteCarloSettings, ScoreSettings, ScoreTable, WeightDistribution};
    let settings =
        scoring::from_study(study, options.base_dir.as_deref(), None).map_err(|e| e.to_string())?;
    let names = settings.criteria.criterion_names();
    let mut weights = settings.weights.clone();
    let pairs = options
        .weights
        .iter()
        .map(|a| scoring::parse_weight_arg(a))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| e.to_string())?;
    scoring::apply_named_weights(
        &mut weights,
        &names,
        pairs.iter().map(|(n, w)| (n.as_str(), *w)),
        "--weight",
    )
    .map_err(|e| e.to_string())?;
    if weights.iter().all(|w| *w == 0.0) {
        return Err("all criterion weights are zero: give at least one criterion a weight above 0 (e.g. --weight cost=1)".into());
    }
    // derived criteria read the concept models' numbers, as `stickslip score` does
    let mut notes = Vec::new();
    let wants_models = settings
        .criteria
        .criteria
        .iter()
        .any(|c| c.derived.as_ref().is_some_and(|d| d.enabled));
    let inputs = if wants_models {
        scoring::concept_inputs(concepts)
    } else {
        std::collections::BTreeMap::new()
    };
    let table = ScoreTable::build(&settings.criteria, &inputs, false, &mut notes)
        .map_err(|e| e.to_string())?;
    let distribution = match settings.spread {
        Some(spread) => WeightDistribution::AroundWeights { spread },
        None => WeightDistribution::UniformSimplex,
    };
    let score_settings = ScoreSettings {
        method: settings.method,
        weights,
        monte_carlo: (settings.samples > 0).then_some(MonteCarloSettings {
            samples: settings.samples,
            seed: settings.seed,
            distribution,
        }),
    };
    let mut result = scoring::score(&table, &score_settings, &|_| {})?;
    result.notes.splice(0..0, notes);
    Ok(result)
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
    if let (true, Some(t1)) = (slipping, m.t1_s) {
        let start = wave.period - t1 / 2.0;
        windows.push(WindowMark {
            label: "T1".into(),
            start_s: start,
            end_s: start + t1,
            start_m: displacement(&wave, start, 0.0),
            end_m: displacement(&wave, start + t1, 0.0),
        });
    }
    if let (true, Some(t2)) = (slipping && x < a, m.t2_s) {
        let start = (1.0 - x / a).asin() / w;
        windows.push(WindowMark {
            label: "T2".into(),
            start_s: start,
            end_s: start + t2,
            start_m: displacement(&wave, start, 0.0),
            end_m: displacement(&wave, start + t2, 0.0),
        });
    }
    HeaveTrace {
        amplitude_m: a,
        period_s: wave.period,
        critical_displacement_m: x,
        samples,
        windows,
    }
}

fn inputs(study: &Study, m: &MechanicsResult, profile: &Profile) -> Inputs {
    let well_kind = match &study.file.well {
        crate::input::schema::WellFile::JShape { .. } => {
            "J-shape (vertical, constant build, tangent)"
        }
        crate::input::schema::WellFile::Survey { .. } => "survey (minimum curvature)",
    };
    Inputs {
        name: study.name.clone(),
        origin: study.origin.clone(),
        file: study.file.clone(),
        well_kind: well_kind.to_string(),
        total_depth_m: study.total_depth,
        kick_off_md_m: m.kick_off_md_m,
        end_of_build_md_m: m.end_of_build_md_m,
        max_inclination_deg: profile.rows.iter().map(|r| r.inclination_deg).fold(0.0, f64::max),
        sections: m.sections.clone(),
        youngs_modulus_pa: study.steel.youngs_modulus,
        shear_modulus_pa: study.steel.shear_modulus,
        steel_density_kg_m3: study.steel.density,
        friction: study.friction,
        buoyancy_factor: study.buoyancy_factor,
        gravity_m_s2: study.gravity,
        step_m: study.step,
        heave_height_m: study.heave.height,
        heave_period_s: study.heave.period,
        restore_fraction: study.restore_fraction,
        window_method: study.windows,
        sweep_lengths_m: study.sweep_lengths.clone(),
        sweep_waves: study.sweep_waves.iter().map(|w| WaveInput { height_m: w.height, period_s: w.period }).collect(),
        assumptions: vec![
            "Soft-string torque & drag (Johancsik, eqs. 4.3-4.9): no bending stiffness, friction on |N|, one friction factor axially and tangentially.".into(),
            "The string hangs in the slips off bottom: no weight or torque on bit.".into(),
            "Regular sinusoidal heave (eq. 5.22); the rig's own dynamics are ignored.".into(),
            "x_crit = mu*sum|N| / k with k = E*A/L of the top section over the whole length, as the thesis does (eq. 5.17).".into(),
            "The string is axially stuck while the surface torque builds up; the twist of eq. 5.28 is then released at the top-drive speed (eq. 5.30).".into(),
        ],
    }
}

fn summary(
    m: &MechanicsResult,
    sweep: &[LengthRow],
    scoring: &serde_json::Value,
    concepts: &serde_json::Value,
) -> Summary {
    let rpm1 = m.min_rpm_t1;
    let mechanics_answer = match (m.window_regime, rpm1) {
        (WindowRegime::NoWallContact, _) => "No wall contact: nothing to stick on, no minimum top-drive speed.".to_string(),
        (WindowRegime::NoAxialSlip, _) => format!(
            "The heave cannot compress the string past its critical displacement ({:.2} m against a {:.1} m wave height): no axial stick-slip, no minimum speed.",
            m.critical_displacement_m, m.heave_height_m
        ),
        (_, Some(rpm)) => format!(
            "Keep the string turning at {rpm:.0} rpm or more at the top: that restores {:.0} % of the {:.1} rad twist within T1 = {:.2} s, the fastest window in which the heave can break the BHA loose.",
            m.restore_fraction * 100.0,
            m.twist_rad,
            m.t1_s.unwrap_or(f64::NAN)
        ),
        (_, None) => "No finite window: no minimum top-drive speed.".to_string(),
    };
    // the trade study scores preferences; the concept models say what the tools can do
    let list = concepts["concepts"].as_array().cloned().unwrap_or_default();
    let feasible: Vec<&str> = list
        .iter()
        .filter(|c| c["feasible"].as_bool() == Some(true))
        .filter_map(|c| c["name"].as_str())
        .collect();
    let failed_checks = |name: &str| -> Vec<String> {
        list.iter()
            .find(|c| c["name"].as_str() == Some(name))
            .and_then(|c| c["checks"].as_array())
            .map(|checks| {
                checks
                    .iter()
                    .filter(|k| k["pass"].as_bool() == Some(false))
                    .filter_map(|k| k["name"].as_str().map(str::to_string))
                    .collect()
            })
            .unwrap_or_default()
    };
    let recommendation = match scoring["recommendation"].as_str() {
        Some(best) => {
            let failed = failed_checks(best);
            if failed.is_empty() || list.is_empty() {
                format!("Recommended concept: {best} (ranked first by the trade study, and it passes every check). {mechanics_answer}")
            } else {
                let alternative = match feasible.as_slice() {
                    [] => "no concept passes every check as sized".to_string(),
                    [one] => format!("the only concept that passes every check is {one}"),
                    many => format!("the concepts that pass every check are {}", many.join(", ")),
                };
                format!(
                    "The trade study ranks {best} first, but as sized it fails {} ({}); {alternative}. {mechanics_answer}",
                    if failed.len() == 1 { "one check".to_string() } else { format!("{} checks", failed.len()) },
                    failed.join(", ")
                )
            }
        }
        None => mechanics_answer,
    };
    let mut findings = Vec::new();
    if let Some(best) = scoring["recommendation"].as_str() {
        let method = scoring["method"].as_str().unwrap_or("");
        findings.push(format!(
            "Trade study ({method}): {best} ranks first; the full ranking is {}.",
            scoring["ranking"]
                .as_array()
                .map(|r| r
                    .iter()
                    .filter_map(|c| c.as_str())
                    .collect::<Vec<_>>()
                    .join(" > "))
                .unwrap_or_default()
        ));
    }
    if let (Some(best), Some(probabilities), Some(concepts)) = (
        scoring["recommendation"].as_str(),
        scoring["rank_probabilities"].as_array(),
        scoring["concepts"].as_array(),
    ) {
        if let Some(k) = concepts.iter().position(|c| c.as_str() == Some(best)) {
            if let Some(p) = probabilities
                .get(k)
                .and_then(|row| row.get(0))
                .and_then(|p| p.as_f64())
            {
                findings.push(format!("Robustness: with the weights drawn at random (Monte-Carlo), {best} ranks first in {:.0} % of the draws; section 7 gives the weight-stability limits.", p * 100.0));
            }
        }
    }
    findings.push(format!("Window regime: {}.", m.window_regime.describe()));
    if let Some(rpm2) = m.min_rpm_t2 {
        findings.push(format!(
            "Over a crest or trough (T2 = {:.2} s) {rpm2:.0} rpm suffices.",
            m.t2_s.unwrap_or(f64::NAN)
        ));
    } else if m.window_regime == WindowRegime::T2Unbounded {
        findings.push("x_crit is larger than the heave amplitude: over a crest the BHA can stay stuck, so T2 sets no requirement.".into());
    }
    findings.push(format!(
        "Rotation at 100 rpm removes {:.0} % of the axial drag at peak heave velocity (section 2.6.2, Fig. 5).",
        m.drag_reduction_at_100_rpm * 100.0
    ));
    let limited: Vec<&LengthRow> = sweep.iter().filter(|r| r.min_rpm_t1.is_some()).collect();
    if let (Some(first), Some(last)) = (limited.first(), limited.last()) {
        if limited.len() > 1 {
            findings.push(format!(
                "Across the length sweep the T1 requirement goes from {:.0} rpm at {:.0} m to {:.0} rpm at {:.0} m.",
                first.min_rpm_t1.unwrap_or(f64::NAN),
                first.length_m,
                last.min_rpm_t1.unwrap_or(f64::NAN),
                last.length_m
            ));
        }
    }
    findings.extend(m.notes.iter().skip(1).cloned());
    let kn = |label: &str, value: Option<f64>, unit: &str, key: &str| KeyNumber {
        label: label.into(),
        value,
        unit: unit.into(),
        key: key.into(),
    };
    let key_numbers = vec![
        kn(
            "Hook load, hoisting",
            Some(m.surface_tension_hoist_n),
            "N",
            "mechanics.surface_tension_hoist_n",
        ),
        kn(
            "Surface torque (thesis basis)",
            Some(m.surface_torque_nm),
            "N·m",
            "mechanics.surface_torque_nm",
        ),
        kn(
            "Surface torque, off-bottom rotation",
            Some(m.surface_torque_rotating_nm),
            "N·m",
            "mechanics.surface_torque_rotating_nm",
        ),
        kn(
            "Total axial drag",
            Some(m.total_drag_n),
            "N",
            "mechanics.total_drag_n",
        ),
        kn(
            "Critical displacement x_crit",
            Some(m.critical_displacement_m),
            "m",
            "mechanics.critical_displacement_m",
        ),
        kn(
            "Heave amplitude",
            Some(m.heave_height_m / 2.0),
            "m",
            "heave.amplitude_m",
        ),
        kn("T1 (fastest window)", m.t1_s, "s", "mechanics.t1_s"),
        kn("T2 (slowest window)", m.t2_s, "s", "mechanics.t2_s"),
        kn(
            "Twist at surface torque",
            Some(m.twist_rad),
            "rad",
            "mechanics.twist_rad",
        ),
        kn(
            "Minimum speed for T1",
            m.min_rpm_t1,
            "rpm",
            "mechanics.min_rpm_t1",
        ),
        kn(
            "Minimum speed for T2",
            m.min_rpm_t2,
            "rpm",
            "mechanics.min_rpm_t2",
        ),
        kn(
            "Axial drag removed at 100 rpm",
            Some(m.drag_reduction_at_100_rpm),
            "-",
            "mechanics.drag_reduction_at_100_rpm",
        ),
    ];
    Summary {
        recommendation,
        findings,
        key_numbers,
        not_covered: Vec::new(),
    }
}
