//! The `vibration: (...)` section of a study file and its checks into
//! [`crate::domain::vibration::VibrationSettings`]. Without the section the thesis's Table 8
//! applies: f_e = 0.25, M_θ, k_θ, a prescribed bit, 0–300 RPM, γ = 5 lbf·ft·s/ft on the
//! lowest section and 0.5 on the others, c = √(G/ρ).

use serde::{Deserialize, Serialize};

use super::check::Checker;
use crate::domain::string::Section;
use crate::domain::vibration::{
    BitCondition, DampingCase, TopCondition, VibrationSettings, WaveSpeedSource,
    THESIS_COLLAR_DAMPING, THESIS_PIPE_DAMPING, THESIS_TOP_INERTIA, THESIS_TOP_STIFFNESS,
};
use crate::domain::Steel;
use crate::units::{parse_quantity, Kind};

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
    #[serde(alias = "prescribed")]
    Prescribed,
    #[serde(alias = "free_with_bha_inertia")]
    FreeWithBhaInertia,
}

/// The thesis's spelling of γ's unit, `lbf*ft*s/ft^2` (Table 8: "lb ft²/s rad",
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
) -> Option<Vec<f64>> {
    let mut out = vec![0.0; sections.len()];
    let mut ok = true;
    for (i, (name, value)) in entries.iter().enumerate() {
        let at = format!("{field}.{i}.1");
        let gamma = match parse_quantity(&thesis_damping_spelling(value), Kind::TorsionalDamping) {
            Ok(g) => c.in_envelope(&at, g, &format!("\"{value}\"")),
            Err(e) => c.error(
                &at,
                format!("\"{value}\""),
                format!("{e} (eq. 6.35's γ multiplies the angular velocity θ_t, so it is a torque per length per rad/s, e.g. \"5 lbf*ft*s/ft\" or \"22.2 N*s\")"),
            ),
        };
        let Some(gamma) = gamma else {
            ok = false;
            continue;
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
            c.error::<()>(
                &format!("{field}.{i}.0"),
                format!("\"{name}\""),
                format!(
                    "is not a string section; the sections are {}",
                    names.join(", ")
                ),
            );
            ok = false;
        }
    }
    ok.then_some(out)
}

/// The thesis's Table 8 settings for `sections` of `steel`.
pub fn thesis_defaults(sections: &[Section], steel: &Steel) -> VibrationSettings {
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
    VibrationSettings {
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
        shear_wave_speed: (steel.shear_modulus / steel.density).sqrt(),
        shear_wave_speed_source: WaveSpeedSource::Steel,
        from_study: false,
    }
}

/// Check the `vibration` section for the study's resolved `sections` of `steel`.
pub fn check(
    c: &Checker,
    file: Option<&VibrationFile>,
    sections: &[Section],
    steel: &Steel,
) -> Option<VibrationSettings> {
    let Some(file) = file else {
        return Some(thesis_defaults(sections, steel));
    };
    let fe = c.number(
        "vibration.excitations_per_rotation",
        file.excitations_per_rotation,
    );
    let damping =
        damping_per_section(c, "vibration.damping", &file.damping, sections).map(|d| DampingCase {
            name: "study damping".into(),
            damping_n_s: d,
        });
    let response_cases = match &file.response_cases {
        None => damping.as_ref().map(|d| {
            vec![
                DampingCase {
                    name: "undamped".into(),
                    damping_n_s: vec![0.0; sections.len()],
                },
                d.clone(),
            ]
        }),
        Some(cases) if cases.is_empty() => c.error(
            "vibration.response_cases",
            "[]",
            "expected at least one damping case, e.g. [(name: \"undamped\", damping: [])]",
        ),
        Some(cases) => cases
            .iter()
            .enumerate()
            .map(|(i, case)| {
                damping_per_section(
                    c,
                    &format!("vibration.response_cases.{i}.damping"),
                    &case.damping,
                    sections,
                )
                .map(|d| DampingCase {
                    name: case.name.clone(),
                    damping_n_s: d,
                })
            })
            .collect::<Vec<_>>()
            .into_iter()
            .collect(),
    };
    let top = if file.top_fixed {
        Some(TopCondition::Fixed)
    } else {
        let inertia = c.measure("vibration.top_inertia", &file.top_inertia, Kind::Inertia);
        let stiffness = c.measure(
            "vibration.top_stiffness",
            &file.top_stiffness,
            Kind::TorsionalStiffness,
        );
        inertia
            .zip(stiffness)
            .map(|(inertia, stiffness)| TopCondition::Rig { inertia, stiffness })
    };
    let bha_inertia = match &file.bha_inertia {
        Some(t) => c.measure("vibration.bha_inertia", t, Kind::Inertia),
        None => Some(0.0),
    };
    let bit = match file.bit {
        BitFile::Prescribed => {
            if file.bha_inertia.is_some() {
                c.error("vibration.bha_inertia", format!("\"{}\"", file.bha_inertia.clone().unwrap_or_default()), "only applies with `bit: FreeWithBhaInertia` (a prescribed bit's motion is given)")
            } else {
                Some(BitCondition::Prescribed)
            }
        }
        BitFile::FreeWithBhaInertia => match top {
            Some(TopCondition::Rig { stiffness: 0.0, .. }) => c.error(
                "vibration.top_stiffness",
                format!("\"{}\"", file.top_stiffness),
                "must be greater than zero with a free bit, or set `top_fixed: true`: otherwise the whole string turns freely",
            ),
            _ => bha_inertia.map(|inertia| BitCondition::FreeWithBhaInertia { inertia }),
        },
    };
    let rpm_min = c.number("vibration.rpm_min", file.rpm_min);
    let rpm_max = c
        .number("vibration.rpm_max", file.rpm_max)
        .and_then(|hi| match rpm_min {
            Some(lo) if hi <= lo => c.error(
                "vibration.rpm_max",
                hi,
                format!("the RPM range is empty or reversed: expected more than rpm_min ({lo})"),
            ),
            _ => Some(hi),
        });
    let rpm_step = c.number("vibration.rpm_step", file.rpm_step.unwrap_or(1.0));
    if let (Some(lo), Some(hi), Some(step)) = (rpm_min, rpm_max, rpm_step) {
        if (hi - lo) / step > 1.0e6 {
            c.error::<()>(
                "vibration.rpm_step",
                step,
                "gives more than a million response points: use a larger step",
            );
        }
    }
    let points = c
        .count("vibration.points", file.points.unwrap_or(1000) as u64)
        .map(|n| n as usize);
    let resonance_margin = c.number(
        "vibration.resonance_margin",
        file.resonance_margin.unwrap_or(0.1),
    );
    let (shear_wave_speed, source) = match &file.shear_wave_speed {
        Some(t) => (
            c.measure("vibration.shear_wave_speed", t, Kind::Velocity),
            WaveSpeedSource::Study,
        ),
        None => (
            Some((steel.shear_modulus / steel.density).sqrt()),
            WaveSpeedSource::Steel,
        ),
    };
    Some(VibrationSettings {
        excitations_per_rotation: fe?,
        damping: damping?,
        response_cases: response_cases?,
        top: top?,
        bit: bit?,
        rpm_min: rpm_min?,
        rpm_max: rpm_max?,
        rpm_step: rpm_step?,
        points: points?,
        resonance_margin: resonance_margin?,
        shear_wave_speed: shear_wave_speed?,
        shear_wave_speed_source: source,
        from_study: true,
    })
}

#[cfg(test)]
mod spelling_tests {
    use super::thesis_damping_spelling;

    #[test]
    fn the_issue_spelling_of_table_8_damping_is_lbf_ft_s_per_ft() {
        // Table 8 writes γ per "ft^2": torque per rad/s per foot of string
        assert_eq!(thesis_damping_spelling("5 lbf*ft*s/ft^2"), "5 lbf*ft*s/ft");
        assert_eq!(
            thesis_damping_spelling("0.5 lbf * ft * s / ft^2"),
            "0.5 lbf*ft*s/ft"
        );
        assert_eq!(thesis_damping_spelling("22 N*s"), "22 N*s");
    }
}
