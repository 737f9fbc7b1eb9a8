//! The study file as the user writes it: RON, `deny_unknown_fields`, every dimensional
//! value a string with its unit. [`super::study::check`] turns it into a checked, SI
//! [`crate::domain::Study`]. Each layer's own section lives beside its checks
//! ([`super::concepts`], [`super::simulation`], [`super::vibration`], [`super::scoring`]).

use serde::{Deserialize, Serialize};

use crate::domain::WindowMethod;

#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields, rename = "Study")]
pub struct StudyFile {
    /// Shown in reports and output headers.
    pub name: String,
    pub well: WellFile,
    /// Sections from the bit upward; the last may have `length: "rest"`.
    pub string: Vec<SectionFile>,
    pub steel: SteelFile,
    /// Friction factor μ, the same for axial and tangential sliding (thesis Table 1: 0.18).
    pub friction: f64,
    /// Buoyancy factor (0, 1]; give this or `mud_density`, not both.
    #[serde(default)]
    pub buoyancy_factor: Option<f64>,
    /// Mud density; the buoyancy factor is then 1 − ρ_mud / ρ_steel.
    #[serde(default)]
    pub mud_density: Option<String>,
    /// Gravitational acceleration (thesis: 9.81 m/s²).
    #[serde(default = "default_gravity")]
    pub gravity: String,
    /// Calculation step along the string (thesis: 1 m).
    pub step: String,
    pub heave: WaveFile,
    /// Eq. 5.30: share of the twist restored each stick-slip cycle (thesis: 2/3).
    pub restore_fraction: f64,
    /// How T1/T2 are found: `Exact` (closed form, default) or `ThesisGrid` (the thesis's
    /// 0.05 s grid search, to reproduce its tables).
    #[serde(default)]
    pub windows: WindowMethod,
    #[serde(default)]
    pub sweeps: SweepsFile,
    /// Dynamic connection simulator settings (`stickslip simulate`); all optional.
    #[serde(default)]
    pub simulation: Option<super::simulation::SimulationFile>,
    /// Settings of the tool concepts (chapter 7–8); every field optional.
    #[serde(default)]
    pub concepts: Option<super::concepts::ConceptsFile>,
    /// Torsional vibration (chapter 6); optional, thesis Table 8 defaults when absent.
    #[serde(default)]
    pub vibration: Option<super::vibration::VibrationFile>,
    /// Trade-study scoring: criteria file, concept names, weights, method, Monte-Carlo.
    #[serde(default)]
    pub scoring: Option<super::scoring::ScoringFile>,
    /// Surge and swab in the slips: hole profile, mud, pipe end, pore and fracture
    /// pressure at the bit; every field optional.
    #[serde(default)]
    pub hydraulics: Option<super::hydraulics::HydraulicsFile>,
    /// Operability at a site: sea states, the vessel's heave RAO, time in slips, window.
    #[serde(default)]
    pub operability: Option<super::operability::OperabilityFile>,
    /// Ranges of the uncertain inputs the sensitivity study varies.
    #[serde(default)]
    pub sensitivity: Option<super::sensitivity::SensitivityFile>,
    /// How the operating envelope per bit depth is searched (`stickslip envelope`): the
    /// depth step, the speed resolution and range, the excitation order; every field optional.
    #[serde(default)]
    pub envelope: Option<super::operating_envelope::EnvelopeFile>,
}

fn default_gravity() -> String {
    "9.81 m/s^2".to_string()
}

#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub enum WellFile {
    /// Vertical to `kick_off`, constant `build_rate` to `sail_angle`, then a tangent to
    /// `total_depth` (all measured depths).
    #[serde(alias = "j_shape")]
    JShape {
        kick_off: String,
        build_rate: String,
        sail_angle: String,
        total_depth: String,
        /// Azimuth of the build and tangent (no effect on a planar well; default 0 deg).
        #[serde(default)]
        azimuth: Option<String>,
    },
    /// A CSV survey naming its `md`, `inc` and `azi` columns (a planning tool's export:
    /// `MD (m),Incl (deg),Azim (deg),TVD (m)`; units in brackets or parentheses, default
    /// m, deg, deg; other columns ignored), interpolated by minimum curvature.
    #[serde(alias = "survey")]
    Survey {
        file: String,
        /// Bit depth; default the last station. Deeper than the last station extends the
        /// last direction as a straight tangent.
        #[serde(default)]
        total_depth: Option<String>,
    },
    /// A WITSML 1.4.1.1 `<trajectory>` or 2.0 `<Trajectory>` file, its stations' `md`,
    /// `incl` and `azi` in the units of their `uom` attributes, interpolated by minimum
    /// curvature as a survey.
    #[serde(alias = "witsml")]
    Witsml {
        file: String,
        /// Bit depth; default the last station (as for `Survey`).
        #[serde(default)]
        total_depth: Option<String>,
    },
}

#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SectionFile {
    pub name: String,
    /// A length, or `"rest"` for the last section.
    pub length: String,
    pub od: String,
    pub id: String,
    /// Linear weight in air (mass per length).
    pub weight: String,
    /// Diameter that touches the wall: the tool-joint OD for drill pipe, the OD for collars.
    /// Default: `od`.
    #[serde(default)]
    pub contact_od: Option<String>,
    /// Make-up torque of the section's connections (e.g. "30000 ft*lbf" for 5 in NC50).
    /// Default: `concepts.make_up_torque`.
    #[serde(default)]
    pub make_up_torque: Option<String>,
}

#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SteelFile {
    pub youngs_modulus: String,
    pub shear_modulus: String,
    #[serde(default = "default_steel_density")]
    pub density: String,
}

fn default_steel_density() -> String {
    "7850 kg/m3".to_string()
}

#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct WaveFile {
    /// Crest-to-trough height (twice the amplitude).
    pub height: String,
    pub period: String,
}

#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SweepsFile {
    /// String lengths for `sweep lengths` (Table 5); vertical and build fixed, tangent varies.
    #[serde(default)]
    pub lengths: Vec<String>,
    /// Waves as (height, period) for `sweep waves` (Table 7).
    #[serde(default)]
    pub waves: Vec<(String, String)>,
}
