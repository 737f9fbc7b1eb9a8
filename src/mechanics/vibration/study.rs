//! The `vibration` section of the study file, its validation into SI settings, and the
//! analysis behind `stickslip vibration`: natural frequencies, the eq. 6.61 check,
//! resonance bands against the mechanics core's minimum RPM, frequency response and shapes.

use serde::{Deserialize, Serialize};

use super::{
    analytic_rpm_fixed_fixed, analytic_rpm_free_fixed, excitation_angular_frequency, rpm_of,
    BitCondition, TopCondition, TorsionalSection, TorsionalString,
};
use crate::input::{Checker, InputError, Study};
use crate::mechanics::string::Section;
use crate::units::{parse_quantity, Kind, M_PER_FT, NM_PER_FTLBF, N_PER_LBF};

/// `vibration: (...)` as written in the study file.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct VibrationFile {
    /// f_e, excitations per bit rotation (eq. 6.40; thesis 0.25).
    pub excitations_per_rotation: f64,
    /// γ per string section by name, as torque per length per angular velocity, e.g.
    /// `("DC", "5 lbf*ft*s/ft")` (= 5 lbf·s = 22.24 N·s). Sections not listed are undamped.
    #[serde(default)]
    pub damping: Vec<(String, String)>,
    /// The damping cases of `--response` and `--shape`. Default: undamped and `damping`.
    #[serde(default)]
    pub response_cases: Option<Vec<DampingCaseFile>>,
    /// M_θ, rig mass moment of inertia (Table 8: 1.554e8 lbf*ft*s^2).
    pub top_inertia: String,
    /// k_θ, slips and drill-floor torsional stiffness (Table 8: 250000 ft*lbf/rad).
    pub top_stiffness: String,
    /// `true`: θ(L) = 0 instead of the rig (top_inertia and top_stiffness then unused).
    #[serde(default)]
    pub top_fixed: bool,
    /// `Prescribed` (eq. 6.39, the thesis) or `FreeWithBhaInertia` (off bottom).
    #[serde(default)]
    pub bit: BitFile,
    /// Lumped inertia at the bit for `FreeWithBhaInertia`, beyond the sections' own
    /// (motor rotor, bit, stabilisers); default 0.
    #[serde(default)]
    pub bha_inertia: Option<String>,
    /// RPM range of the search and the response (default 0 to `rpm_max`).
    #[serde(default)]
    pub rpm_min: f64,
    pub rpm_max: f64,
    /// Response step [RPM] (default 1).
    #[serde(default)]
    pub rpm_step: Option<f64>,
    /// Points along the string for the envelope (default 1000, the thesis's).
    #[serde(default)]
    pub points: Option<usize>,
    /// Half-width of each resonance band as a fraction of the mode's RPM (default 0.1).
    #[serde(default)]
    pub resonance_margin: Option<f64>,
    /// c_s; default √(G/ρ) of the study's steel. The thesis uses "10400 ft/s".
    #[serde(default)]
    pub shear_wave_speed: Option<String>,
}

/// One damping case: a name and γ per section name.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct DampingCaseFile {
    pub name: String,
    #[serde(default)]
    pub damping: Vec<(String, String)>,
}

#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, Eq)]
pub enum BitFile {
    #[default]
    Prescribed,
    FreeWithBhaInertia,
}

/// A named set of γ [N·s], one per resolved section (bit upward).
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct DampingCase {
    pub name: String,
    /// γ per section [N·s]
    pub damping_n_s: Vec<f64>,
}

/// Checked vibration settings in SI.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct VibrationSettings {
    pub excitations_per_rotation: f64,
    /// the study's own damping case (`damping`)
    pub damping: DampingCase,
    pub response_cases: Vec<DampingCase>,
    pub top: TopCondition,
    pub bit: BitCondition,
    pub rpm_min: f64,
    pub rpm_max: f64,
    pub rpm_step: f64,
    pub points: usize,
    pub resonance_margin: f64,
    /// [m/s]
    pub shear_wave_speed: f64,
    /// "study" or "sqrt(G/rho)"
    pub shear_wave_speed_source: String,
    /// false when the study has no `vibration` section and the thesis defaults are used
    pub from_study: bool,
}

/// Table 8 rig inertia M_θ = 1.554e8 lbf·ft·s² (appendix M: 5e9/32.1741) in kg·m².
pub const THESIS_TOP_INERTIA: f64 = 1.554e8 * N_PER_LBF * M_PER_FT;
/// Table 8 rig stiffness k_θ = 250,000 ft·lbf/rad in N·m/rad.
pub const THESIS_TOP_STIFFNESS: f64 = 250_000.0 * NM_PER_FTLBF;
/// Table 8 damping of the collars, 5 lbf·ft·s/ft, in N·s (properly converted).
pub const THESIS_COLLAR_DAMPING: f64 = 5.0 * N_PER_LBF;
/// Table 8 damping of the pipe, 0.5 lbf·ft·s/ft, in N·s.
pub const THESIS_PIPE_DAMPING: f64 = 0.5 * N_PER_LBF;

/// The issue's and the thesis's spelling of γ's unit, `lbf*ft*s/ft^2` (Table 8: "lb ft²/s rad",
/// the nomenclature: "lb-ft/rad per sec/ft"), means torque (lbf·ft) per angular velocity (rad/s)
/// per foot of string: lbf·ft·s/ft. Read literally it would be per *linear* velocity, a
/// different dimension, so that one spelling is mapped to lbf·ft·s/ft before parsing.
fn thesis_damping_spelling(value: &str) -> String {
    let compact: String = value.chars().filter(|c| !c.is_whitespace()).collect();
    for spelling in [
        "lbf*ft*s/ft^2",
        "lbf·ft·s/ft²",
        "lbf*ft*s/ft2",
        "lb*ft*s/ft^2",
        "lbf·ft·s/ft^2",
    ] {
        if let Some(number) = compact.strip_suffix(spelling) {
            return format!("{number} lbf*ft*s/ft");
        }
    }
    value.to_string()
}

fn damping_per_section(
    c: &Checker,
    field: &str,
    entries: &[(String, String)],
    sections: &[Section],
) -> Result<Vec<f64>, InputError> {
    let mut out = vec![0.0; sections.len()];
    for (i, (name, value)) in entries.iter().enumerate() {
        let at = format!("{field}.{i}.1");
        let gamma = match parse_quantity(&thesis_damping_spelling(value), Kind::TorsionalDamping) {
            Ok(g) if g < 0.0 => return Err(c.field_error(&at, format!("\"{value}\""), "must not be negative")),
            Ok(g) => g,
            Err(e) => {
                return Err(c.field_error(
                    &at,
                    format!("\"{value}\""),
                    format!("{e} (eq. 6.35's γ multiplies the angular velocity θ_t, so it is a torque per length per rad/s, e.g. \"5 lbf*ft*s/ft\" or \"22.2 N*s\")"),
                ))
            }
        };
        let mut found = false;
        for (k, s) in sections.iter().enumerate() {
            if &s.name == name {
                out[k] = gamma;
                found = true;
            }
        }
        if !found {
            let names: Vec<&str> = sections.iter().map(|s| s.name.as_str()).collect();
            return Err(c.field_error(
                &format!("{field}.{i}.0"),
                format!("\"{name}\""),
                format!(
                    "is not a string section; the sections are {}",
                    names.join(", ")
                ),
            ));
        }
    }
    Ok(out)
}

/// Validate the study's `vibration` section (or take the thesis's Table 8 defaults when it
/// has none: f_e = 0.25, M_θ, k_θ, prescribed bit, 0–300 RPM, γ = 5 lbf·ft·s/ft on the
/// lowest section and 0.5 on the others, c = √(G/ρ)).
pub fn settings(study: &Study) -> Result<VibrationSettings, InputError> {
    let c = Checker {
        origin: &study.origin,
    };
    let sections = study.sections().map_err(|m| c.invalid(m))?;
    let Some(file) = &study.file.vibration else {
        let damping: Vec<f64> = (0..sections.len())
            .map(|k| {
                if k == 0 && sections.len() > 1 {
                    THESIS_COLLAR_DAMPING
                } else {
                    THESIS_PIPE_DAMPING
                }
            })
            .collect();
        let damping = DampingCase {
            name: "Table 8".into(),
            damping_n_s: damping,
        };
        return Ok(VibrationSettings {
            excitations_per_rotation: 0.25,
            response_cases: vec![
                DampingCase {
                    name: "undamped".into(),
                    damping_n_s: vec![0.0; sections.len()],
                },
                damping.clone(),
            ],
            damping,
            top: TopCondition::Rig {
                inertia: THESIS_TOP_INERTIA,
                stiffness: THESIS_TOP_STIFFNESS,
            },
            bit: BitCondition::Prescribed,
            rpm_min: 0.0,
            rpm_max: 300.0,
            rpm_step: 1.0,
            points: 1000,
            resonance_margin: 0.1,
            shear_wave_speed: (study.steel.shear_modulus / study.steel.density).sqrt(),
            shear_wave_speed_source: "sqrt(G/rho)".into(),
            from_study: false,
        });
    };
    let fe = file.excitations_per_rotation;
    if !(fe.is_finite() && fe > 0.0) {
        return Err(c.field_error(
            "vibration.excitations_per_rotation",
            fe,
            "expected a number greater than zero (f_e, excitations per bit rotation, e.g. 0.25)",
        ));
    }
    let damping = DampingCase {
        name: "study damping".into(),
        damping_n_s: damping_per_section(&c, "vibration.damping", &file.damping, &sections)?,
    };
    let response_cases = match &file.response_cases {
        None => vec![
            DampingCase {
                name: "undamped".into(),
                damping_n_s: vec![0.0; sections.len()],
            },
            damping.clone(),
        ],
        Some(cases) => {
            if cases.is_empty() {
                return Err(c.field_error(
                    "vibration.response_cases",
                    "[]",
                    "expected at least one damping case, e.g. [(name: \"undamped\", damping: [])]",
                ));
            }
            let mut out = Vec::new();
            for (i, case) in cases.iter().enumerate() {
                out.push(DampingCase {
                    name: case.name.clone(),
                    damping_n_s: damping_per_section(
                        &c,
                        &format!("vibration.response_cases.{i}.damping"),
                        &case.damping,
                        &sections,
                    )?,
                });
            }
            out
        }
    };
    let top = if file.top_fixed {
        TopCondition::Fixed
    } else {
        TopCondition::Rig {
            inertia: c.non_negative("vibration.top_inertia", &file.top_inertia, Kind::Inertia)?,
            stiffness: c.non_negative(
                "vibration.top_stiffness",
                &file.top_stiffness,
                Kind::TorsionalStiffness,
            )?,
        }
    };
    let bha_inertia = match &file.bha_inertia {
        Some(t) => c.non_negative("vibration.bha_inertia", t, Kind::Inertia)?,
        None => 0.0,
    };
    let bit = match file.bit {
        BitFile::Prescribed => {
            if file.bha_inertia.is_some() {
                return Err(c.field_error("vibration.bha_inertia", format!("\"{}\"", file.bha_inertia.clone().unwrap_or_default()), "only applies with `bit: FreeWithBhaInertia` (a prescribed bit's motion is given)"));
            }
            BitCondition::Prescribed
        }
        BitFile::FreeWithBhaInertia => {
            if let TopCondition::Rig { stiffness, .. } = top {
                if stiffness == 0.0 {
                    return Err(c.field_error("vibration.top_stiffness", format!("\"{}\"", file.top_stiffness), "must be greater than zero with a free bit, or set `top_fixed: true`: otherwise the whole string turns freely"));
                }
            }
            BitCondition::FreeWithBhaInertia {
                inertia: bha_inertia,
            }
        }
    };
    let rpm_min = file.rpm_min;
    if !(rpm_min.is_finite() && rpm_min >= 0.0) {
        return Err(c.field_error("vibration.rpm_min", rpm_min, "expected zero or more RPM"));
    }
    let rpm_max = file.rpm_max;
    if !(rpm_max.is_finite() && rpm_max > rpm_min) {
        return Err(c.field_error(
            "vibration.rpm_max",
            rpm_max,
            format!("the RPM range is empty or reversed: expected more than rpm_min ({rpm_min})"),
        ));
    }
    let rpm_step = file.rpm_step.unwrap_or(1.0);
    if !(rpm_step.is_finite() && rpm_step > 0.0) {
        return Err(c.field_error(
            "vibration.rpm_step",
            rpm_step,
            "expected a step greater than zero RPM",
        ));
    }
    if (rpm_max - rpm_min) / rpm_step > 1.0e6 {
        return Err(c.field_error(
            "vibration.rpm_step",
            rpm_step,
            "gives more than a million response points: use a larger step",
        ));
    }
    let points = file.points.unwrap_or(1000);
    if !(2..=1_000_000).contains(&points) {
        return Err(c.field_error(
            "vibration.points",
            points,
            "expected 2 to 1,000,000 points along the string",
        ));
    }
    let resonance_margin = file.resonance_margin.unwrap_or(0.1);
    if !(resonance_margin.is_finite() && (0.0..1.0).contains(&resonance_margin)) {
        return Err(c.field_error(
            "vibration.resonance_margin",
            resonance_margin,
            "expected a fraction of the mode's RPM in [0, 1), e.g. 0.1 for ±10 %",
        ));
    }
    let (shear_wave_speed, source) = match &file.shear_wave_speed {
        Some(t) => (
            c.positive("vibration.shear_wave_speed", t, Kind::Velocity)?,
            "study",
        ),
        None => (
            (study.steel.shear_modulus / study.steel.density).sqrt(),
            "sqrt(G/rho)",
        ),
    };
    Ok(VibrationSettings {
        excitations_per_rotation: fe,
        damping,
        response_cases,
        top,
        bit,
        rpm_min,
        rpm_max,
        rpm_step,
        points,
        resonance_margin,
        shear_wave_speed,
        shear_wave_speed_source: source.into(),
        from_study: true,
    })
}

/// The torsional model of a study's string: each resolved section (bit upward) with
/// J G = polar moment [m⁴] × the steel's G [Pa], `damping` γ [N·s] per section, the
/// settings' c [m/s] and end conditions.
pub fn torsional_string(
    study: &Study,
    settings: &VibrationSettings,
    damping: &[f64],
) -> Result<TorsionalString, String> {
    let sections = study.sections()?;
    let g = study.steel.shear_modulus;
    let list = sections
        .iter()
        .zip(damping)
        .map(|(s, &gamma)| TorsionalSection {
            name: s.name.clone(),
            length: s.length,
            torsional_rigidity: s.polar_moment() * g,
            damping: gamma,
        })
        .collect();
    TorsionalString::new(list, settings.shear_wave_speed, settings.top, settings.bit)
}

/// A natural mode as reported.
#[derive(Clone, Debug, Serialize)]
pub struct Mode {
    /// 1, 2, … (string modes and rig modes are numbered separately)
    pub mode: usize,
    pub frequency_hz: f64,
    /// at the study's f_e (eq. 6.62)
    pub rpm: f64,
    /// the section with the highest energy per unit length: where the mode lives
    /// ("rig" for a rig mode)
    pub dominant_section: String,
    /// that section's share of the mode's total energy [-]
    pub dominant_energy_share: f64,
}

/// An RPM interval.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct RpmBand {
    pub from_rpm: f64,
    pub to_rpm: f64,
    /// the string mode a resonance band surrounds (None for a resonance-free band)
    pub mode: Option<usize>,
}

/// The link to chapter 5: is the minimum RPM against axial stick-slip resonant?
#[derive(Clone, Debug, Serialize)]
pub struct MinRpmCheck {
    /// `mechanics::analyse(study).min_rpm_t1` (None: no limit)
    pub min_rpm_t1: Option<f64>,
    pub in_resonance_band: bool,
    /// the mode whose band it falls in
    pub band_mode: Option<usize>,
    /// the lowest RPM ≥ min_rpm_t1 outside every resonance band, within the RPM range
    pub lowest_resonance_free_rpm: Option<f64>,
    /// false when min_rpm_t1 lies outside [rpm_min, rpm_max], so it was not checked
    pub within_rpm_range: bool,
}

/// One damping case's frequency response: max over the string of |θ(x)|/θ₀.
#[derive(Clone, Debug, Serialize)]
pub struct ResponseCurve {
    pub case: String,
    /// γ per section [N·s]
    pub damping_n_s: Vec<f64>,
    pub rpm: Vec<f64>,
    pub max_amplitude: Vec<f64>,
}

/// One damping case's amplitude along the string at one RPM.
#[derive(Clone, Debug, Serialize)]
pub struct ShapeCurve {
    pub case: String,
    pub rpm: f64,
    /// distance from the bit [m]
    pub x_m: Vec<f64>,
    /// |θ(x)|/θ₀ (envelope)
    pub amplitude: Vec<f64>,
    /// largest relative boundary-condition residual of this solution
    pub max_boundary_residual: f64,
}

/// Section data as used by the model.
#[derive(Clone, Debug, Serialize)]
pub struct SectionRow {
    pub name: String,
    pub length_m: f64,
    pub polar_moment_m4: f64,
    pub torsional_rigidity_n_m2: f64,
    pub damping_n_s: f64,
}

/// The result of `stickslip vibration` (SI; stable names, other tools read them).
#[derive(Clone, Debug, Serialize)]
pub struct VibrationResult {
    pub study: String,
    pub total_depth_m: f64,
    pub excitations_per_rotation: f64,
    pub shear_wave_speed_m_s: f64,
    pub shear_wave_speed_source: String,
    pub bit: BitCondition,
    pub top: TopCondition,
    pub sections: Vec<SectionRow>,
    pub rpm_min: f64,
    pub rpm_max: f64,
    /// undamped natural modes of the string up to rpm_max (rig modes excluded)
    pub modes: Vec<Mode>,
    /// the analytic approximation beside each mode, same order: eq. 6.61 (n c / 2L) for a
    /// prescribed bit, (2n − 1) c / 4L for a free bit
    pub analytic_rpm: Vec<f64>,
    pub analytic_formula: String,
    /// modes below 5 RPM in which the rig itself turns (its inertia on its stiffness)
    pub rig_modes: Vec<Mode>,
    pub resonance_margin: f64,
    pub resonance_bands: Vec<RpmBand>,
    pub resonance_free_bands: Vec<RpmBand>,
    pub min_rpm: MinRpmCheck,
    /// with `--response`
    #[serde(skip_serializing_if = "Option::is_none")]
    pub response: Option<Vec<ResponseCurve>>,
    /// with `--shape`
    #[serde(skip_serializing_if = "Option::is_none")]
    pub shape: Option<Vec<ShapeCurve>>,
    /// undamped mode shape of each entry of `modes`, 101 points from the bit to the top
    pub mode_shapes: Vec<ModeShape>,
    pub notes: Vec<String>,
}

/// An undamped mode shape, scaled to max |θ| = 1.
#[derive(Clone, Debug, Serialize)]
pub struct ModeShape {
    pub mode: usize,
    /// distance from the bit [m]
    pub x_m: Vec<f64>,
    /// θ(x) / max |θ| [-]
    pub angle: Vec<f64>,
    /// share of the mode's energy per section, bit upward [-]
    pub energy_share: Vec<f64>,
}

/// What to compute beyond the modes.
#[derive(Clone, Copy, Debug, Default)]
pub struct VibrationOptions {
    pub response: bool,
    /// RPM for the amplitude along the string
    pub shape_rpm: Option<f64>,
}

/// A mode below this RPM in which the rig turns is the rig's own (issue 3).
pub const RIG_MODE_RPM: f64 = 5.0;

/// The undamped natural modes up to rpm_max / (1 − margin) [RPM at f_e], split into string
/// modes and rig modes (below [`RIG_MODE_RPM`] with the top turning ≥ half the largest
/// amplitude). Dominant section: the highest energy per unit length.
pub fn modes(string: &TorsionalString, settings: &VibrationSettings) -> (Vec<Mode>, Vec<Mode>) {
    let fe = settings.excitations_per_rotation;
    // search a little past rpm_max so a band reaching into the range is not missed
    let w_max =
        excitation_angular_frequency(settings.rpm_max / (1.0 - settings.resonance_margin), fe);
    let mut string_modes = Vec::new();
    let mut rig_modes = Vec::new();
    for w in string.natural_frequencies(w_max) {
        let shape = string.mode_shape(w, 400);
        // dominant: the section with the highest energy per unit length (where the mode lives)
        let k = (0..string.sections.len()).fold(0, |best, k| {
            if shape.energy_share[k] / string.sections[k].length
                > shape.energy_share[best] / string.sections[best].length
            {
                k
            } else {
                best
            }
        });
        let share = shape.energy_share[k];
        let rpm = rpm_of(w, fe);
        let m = Mode {
            mode: 0,
            frequency_hz: w / (2.0 * std::f64::consts::PI),
            rpm,
            dominant_section: string.sections[k].name.clone(),
            dominant_energy_share: share,
        };
        if rpm < RIG_MODE_RPM && shape.top_share >= 0.5 {
            rig_modes.push(Mode {
                mode: rig_modes.len() + 1,
                dominant_section: "rig".into(),
                ..m
            });
        } else {
            string_modes.push(Mode {
                mode: string_modes.len() + 1,
                ..m
            });
        }
    }
    (string_modes, rig_modes)
}

/// Resonance bands (mode RPM × (1 ± `margin`), clipped to [`rpm_min`, `rpm_max`] [RPM],
/// overlaps merged) and the resonance-free bands between them.
pub fn bands(
    modes: &[Mode],
    rpm_min: f64,
    rpm_max: f64,
    margin: f64,
) -> (Vec<RpmBand>, Vec<RpmBand>) {
    let mut resonant: Vec<RpmBand> = Vec::new();
    for m in modes {
        let lo = (m.rpm * (1.0 - margin)).max(rpm_min);
        let hi = (m.rpm * (1.0 + margin)).min(rpm_max);
        if hi < rpm_min || lo > rpm_max || hi < lo {
            continue;
        }
        match resonant.last_mut() {
            Some(last) if lo <= last.to_rpm => last.to_rpm = last.to_rpm.max(hi),
            _ => resonant.push(RpmBand {
                from_rpm: lo,
                to_rpm: hi,
                mode: Some(m.mode),
            }),
        }
    }
    let mut free = Vec::new();
    let mut start = rpm_min;
    for b in &resonant {
        if b.from_rpm > start {
            free.push(RpmBand {
                from_rpm: start,
                to_rpm: b.from_rpm,
                mode: None,
            });
        }
        start = start.max(b.to_rpm);
    }
    if start < rpm_max {
        free.push(RpmBand {
            from_rpm: start,
            to_rpm: rpm_max,
            mode: None,
        });
    }
    (resonant, free)
}

/// Where `rpm` [RPM] (the chapter-5 minimum) sits relative to the bands: inside a mode's
/// ±`margin` band, and the lowest resonance-free RPM at or above it within [rpm_min, rpm_max].
#[allow(clippy::too_many_arguments)]
pub fn check_rpm(
    rpm: Option<f64>,
    modes: &[Mode],
    resonant: &[RpmBand],
    free: &[RpmBand],
    margin: f64,
    rpm_min: f64,
    rpm_max: f64,
) -> MinRpmCheck {
    let Some(r) = rpm else {
        return MinRpmCheck {
            min_rpm_t1: None,
            in_resonance_band: false,
            band_mode: None,
            lowest_resonance_free_rpm: free.first().map(|b| b.from_rpm),
            within_rpm_range: true,
        };
    };
    if r < rpm_min || r > rpm_max {
        return MinRpmCheck {
            min_rpm_t1: Some(r),
            in_resonance_band: false,
            band_mode: None,
            lowest_resonance_free_rpm: if r < rpm_min {
                free.first().map(|b| b.from_rpm)
            } else {
                None
            },
            within_rpm_range: false,
        };
    }
    // the mode whose own band holds r (bands may be merged, so test each mode)
    let band_mode = modes
        .iter()
        .find(|m| r >= m.rpm * (1.0 - margin) && r <= m.rpm * (1.0 + margin))
        .map(|m| m.mode);
    let in_band = band_mode.is_some() || resonant.iter().any(|b| r >= b.from_rpm && r <= b.to_rpm);
    let lowest = if in_band {
        free.iter()
            .find(|b| b.to_rpm > r)
            .map(|b| b.from_rpm.max(r))
    } else {
        Some(r)
    };
    MinRpmCheck {
        min_rpm_t1: Some(r),
        in_resonance_band: in_band,
        band_mode,
        lowest_resonance_free_rpm: lowest,
        within_rpm_range: true,
    }
}

/// The RPM grid of the response: rpm_min, rpm_min + step, …, ≤ rpm_max.
pub fn rpm_grid(settings: &VibrationSettings) -> Vec<f64> {
    let n = ((settings.rpm_max - settings.rpm_min) / settings.rpm_step + 1e-9).floor() as usize;
    (0..=n)
        .map(|k| settings.rpm_min + k as f64 * settings.rpm_step)
        .collect()
}

/// Everything `stickslip vibration` reports: modes, eq. 6.61 beside them, rig modes, bands,
/// the chapter-5 minimum-RPM check (`mechanics::analyse(study).min_rpm_t1`) and, on request,
/// the frequency response and the amplitude along the string for each damping case.
pub fn analyse(
    study: &Study,
    settings: &VibrationSettings,
    options: VibrationOptions,
) -> Result<VibrationResult, String> {
    let sections = study.sections()?;
    let string = torsional_string(study, settings, &settings.damping.damping_n_s)?;
    let (modes, rig_modes) = modes(&string, settings);
    let fe = settings.excitations_per_rotation;
    let total = string.length();
    let (analytic_rpm, analytic_formula): (Vec<f64>, &str) = match settings.bit {
        BitCondition::Prescribed => (
            (1..=modes.len())
                .map(|n| analytic_rpm_fixed_fixed(n, settings.shear_wave_speed, total, fe))
                .collect(),
            "eq. 6.61: n c / (2 L) · 60 / f_e",
        ),
        BitCondition::FreeWithBhaInertia { .. } => (
            (1..=modes.len())
                .map(|n| analytic_rpm_free_fixed(n, settings.shear_wave_speed, total, fe))
                .collect(),
            "(2n − 1) c / (4 L) · 60 / f_e (free bit, fixed top)",
        ),
    };
    // bands from every mode found (up to rpm_max / (1 − margin)); report those ≤ rpm_max
    let (resonance_bands, resonance_free_bands) = bands(
        &modes,
        settings.rpm_min,
        settings.rpm_max,
        settings.resonance_margin,
    );
    let in_range: Vec<Mode> = modes
        .iter()
        .filter(|m| m.rpm <= settings.rpm_max)
        .cloned()
        .collect();
    let reported = in_range.len();
    let mode_shapes = in_range
        .iter()
        .map(|m| {
            let shape = string.mode_shape(2.0 * std::f64::consts::PI * m.frequency_hz, 101);
            ModeShape {
                mode: m.mode,
                x_m: shape.x_m,
                angle: shape.angle,
                energy_share: shape.energy_share,
            }
        })
        .collect();
    let mechanics = crate::mechanics::analyse(study)?;
    let min_rpm = check_rpm(
        mechanics.min_rpm_t1,
        &modes,
        &resonance_bands,
        &resonance_free_bands,
        settings.resonance_margin,
        settings.rpm_min,
        settings.rpm_max,
    );
    let mut notes = Vec::new();
    if !settings.from_study {
        notes.push("the study has no `vibration` section: thesis Table 8 defaults (f_e = 0.25, rig M_θ and k_θ, prescribed bit, 0–300 RPM, γ = 5 lbf·ft·s/ft on the lowest section and 0.5 on the others, c = √(G/ρ))".to_string());
    }
    notes.push("frequency response = envelope max over the string of |θ(x)|/θ₀; the thesis's Figs. 26–29 plot Re[θ(x)e^{iωt*}] at one instant instead, which collapses at damped resonances (its 'dip', section 6.3.1)".to_string());
    let response = if options.response {
        let rpms = rpm_grid(settings);
        let omegas: Vec<f64> = rpms
            .iter()
            .map(|&r| excitation_angular_frequency(r, fe))
            .collect();
        let mut curves = Vec::new();
        for case in &settings.response_cases {
            let s = string.with_damping(&case.damping_n_s)?;
            let amps = s
                .frequency_response(&omegas, settings.points)
                .map_err(|e| format!("damping case `{}`: {e}", case.name))?;
            curves.push(ResponseCurve {
                case: case.name.clone(),
                damping_n_s: case.damping_n_s.clone(),
                rpm: rpms.clone(),
                max_amplitude: amps,
            });
        }
        Some(curves)
    } else {
        None
    };
    let shape = match options.shape_rpm {
        Some(rpm) => {
            let w = excitation_angular_frequency(rpm, fe);
            let mut curves = Vec::new();
            for case in &settings.response_cases {
                let s = string.with_damping(&case.damping_n_s)?;
                let r = s
                    .forced_response(w)
                    .map_err(|e| format!("damping case `{}` at {rpm} RPM: {e}", case.name))?;
                let (x_m, amplitude) = r.envelope(settings.points);
                curves.push(ShapeCurve {
                    case: case.name.clone(),
                    rpm,
                    x_m,
                    amplitude,
                    max_boundary_residual: r.max_residual(),
                });
            }
            Some(curves)
        }
        None => None,
    };
    let g = study.steel.shear_modulus;
    Ok(VibrationResult {
        study: study.name.clone(),
        total_depth_m: study.total_depth,
        excitations_per_rotation: fe,
        shear_wave_speed_m_s: settings.shear_wave_speed,
        shear_wave_speed_source: settings.shear_wave_speed_source.clone(),
        bit: settings.bit,
        top: settings.top,
        sections: sections
            .iter()
            .zip(&settings.damping.damping_n_s)
            .map(|(s, &d)| SectionRow {
                name: s.name.clone(),
                length_m: s.length,
                polar_moment_m4: s.polar_moment(),
                torsional_rigidity_n_m2: s.polar_moment() * g,
                damping_n_s: d,
            })
            .collect(),
        rpm_min: settings.rpm_min,
        rpm_max: settings.rpm_max,
        modes: in_range,
        analytic_rpm: analytic_rpm.into_iter().take(reported).collect(),
        analytic_formula: analytic_formula.into(),
        rig_modes,
        resonance_margin: settings.resonance_margin,
        resonance_bands,
        resonance_free_bands,
        min_rpm,
        response,
        shape,
        mode_shapes,
        notes,
    })
}

#[cfg(test)]
mod spelling_tests {
    use super::thesis_damping_spelling;

    #[test]
    fn the_issue_spelling_of_table_8_damping_is_lbf_ft_s_per_ft() {
        // Issue 3 writes Table 8's γ as "5 lbf*ft*s/ft^2": torque per rad/s per foot of string
        assert_eq!(thesis_damping_spelling("5 lbf*ft*s/ft^2"), "5 lbf*ft*s/ft");
        assert_eq!(
            thesis_damping_spelling("0.5 lbf * ft * s / ft^2"),
            "0.5 lbf*ft*s/ft"
        );
        assert_eq!(thesis_damping_spelling("22 N*s"), "22 N*s");
    }
}
