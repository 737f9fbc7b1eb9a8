//! The analysis behind `stickslip vibration` for a study: natural frequencies, the eq. 6.61
//! check, resonance bands against the mechanics core's minimum RPM, frequency response and
//! shapes. The settings are the study's ([`crate::domain::vibration::VibrationSettings`]).

use serde::{Deserialize, Serialize};

use super::{
    analytic_rpm_fixed_fixed, analytic_rpm_free_fixed, excitation_angular_frequency, rpm_of,
    TorsionalSection, TorsionalString, VibrationError,
};
pub use crate::domain::vibration::{
    BitCondition, DampingCase, TopCondition, VibrationSettings, WaveSpeedSource,
};
use crate::domain::Study;

/// The torsional model of a study's string: each resolved section (bit upward) with
/// J G = polar moment [m⁴] × the steel's G [Pa], `damping` γ [N·s] per section, the
/// settings' c [m/s] and end conditions.
pub fn torsional_string(
    study: &Study,
    settings: &VibrationSettings,
    damping: &[f64],
) -> Result<TorsionalString, VibrationError> {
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
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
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
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct RpmBand {
    pub from_rpm: f64,
    pub to_rpm: f64,
    /// the string mode a resonance band surrounds (None for a resonance-free band)
    pub mode: Option<usize>,
}

/// The link to chapter 5: is the minimum RPM against axial stick-slip resonant?
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct MinRpmCheck {
    /// `mechanics::analyse(study).windows.t1.min_rpm` (None: no limit)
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
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct ResponseCurve {
    pub case: String,
    /// γ per section [N·s]
    pub damping_n_s: Vec<f64>,
    pub rpm: Vec<f64>,
    pub max_amplitude: Vec<f64>,
}

/// One damping case's amplitude along the string at one RPM.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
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
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct SectionRow {
    pub name: String,
    pub length_m: f64,
    pub polar_moment_m4: f64,
    pub torsional_rigidity_n_m2: f64,
    pub damping_n_s: f64,
}

/// The result of `stickslip vibration` (SI; stable names, other tools read them).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct VibrationResult {
    pub study: String,
    pub total_depth_m: f64,
    pub excitations_per_rotation: f64,
    pub shear_wave_speed_m_s: f64,
    pub shear_wave_speed_source: WaveSpeedSource,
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
    pub analytic_formula: AnalyticFormula,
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
    /// the study has no `vibration` section: the thesis's Table 8 applies
    pub thesis_defaults: bool,
}

/// The closed form set beside the modes.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum AnalyticFormula {
    /// eq. 6.61: n c / (2 L) · 60 / f_e (both ends fixed)
    FixedFixed,
    /// (2n − 1) c / (4 L) · 60 / f_e (free bit, fixed top)
    FreeFixed,
}

/// An undamped mode shape, scaled to max |θ| = 1.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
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

/// A mode below this RPM in which the rig turns is the rig's own.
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
/// the chapter-5 minimum-RPM check (`mechanics::analyse(study).windows.t1.min_rpm`) and, on request,
/// the frequency response and the amplitude along the string for each damping case.
pub fn analyse(
    study: &Study,
    settings: &VibrationSettings,
    options: VibrationOptions,
) -> Result<VibrationResult, VibrationError> {
    let sections = study.sections()?;
    let string = torsional_string(study, settings, &settings.damping.damping_n_s)?;
    let (modes, rig_modes) = modes(&string, settings);
    let fe = settings.excitations_per_rotation;
    let total = string.length();
    let (analytic_rpm, analytic_formula): (Vec<f64>, AnalyticFormula) = match settings.bit {
        BitCondition::Prescribed => (
            (1..=modes.len())
                .map(|n| analytic_rpm_fixed_fixed(n, settings.shear_wave_speed, total, fe))
                .collect(),
            AnalyticFormula::FixedFixed,
        ),
        BitCondition::FreeWithBhaInertia { .. } => (
            (1..=modes.len())
                .map(|n| analytic_rpm_free_fixed(n, settings.shear_wave_speed, total, fe))
                .collect(),
            AnalyticFormula::FreeFixed,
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
        mechanics.windows.t1.min_rpm,
        &modes,
        &resonance_bands,
        &resonance_free_bands,
        settings.resonance_margin,
        settings.rpm_min,
        settings.rpm_max,
    );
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
                .map_err(|e| VibrationError::DampingCase {
                    case: case.name.clone(),
                    rpm: None,
                    source: Box::new(e),
                })?;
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
                    .map_err(|e| VibrationError::DampingCase {
                        case: case.name.clone(),
                        rpm: Some(rpm),
                        source: Box::new(e),
                    })?;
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
        shear_wave_speed_source: settings.shear_wave_speed_source,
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
        analytic_formula,
        rig_modes,
        resonance_margin: settings.resonance_margin,
        resonance_bands,
        resonance_free_bands,
        min_rpm,
        response,
        shape,
        mode_shapes,
        thesis_defaults: !settings.from_study,
    })
}
