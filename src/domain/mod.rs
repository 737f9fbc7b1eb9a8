//! The domain layer: a study as checked, SI values, with no text formats and no units left
//! in it. Everything above reads these types; this layer depends only on [`crate::units`].
//!
//! [`crate::input`] is the one way in: it parses the RON study file (and the CSV files it
//! names), checks every field against its physical envelope and builds a [`Study`]. The
//! physics layers ([`crate::mechanics`], [`crate::concepts`], [`crate::simulation`],
//! [`crate::scoring`]) take a `&Study` and never
//! see the file it came from.
//!
//! * [`well`]: the trajectory (J-shape or minimum-curvature survey).
//! * [`string`]: the drill-string sections from the bit upward.
//! * [`concepts`], [`catalog`], [`simulation`], [`vibration`], [`scoring`]: each layer's
//!   checked settings.

pub mod calendar;
pub mod catalog;
pub mod concepts;
pub mod hydraulics;
pub mod operability;
pub mod operating_envelope;
pub mod scoring;
pub mod sea;
pub mod sensitivity;
pub mod simulation;
pub mod string;
pub mod vibration;
pub mod well;

use serde::{Deserialize, Serialize};

use string::{resolve_string, Section, SectionSpec, StringLength};
use well::Trajectory;

/// The well and the string do not make a string of the length asked for.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum GeometryError {
    /// the fixed sections leave nothing for the top section's `rest`
    #[error("the string sections below `{top}` total {fixed_m:.2} m ({:.0} ft), as long as or longer than the string ({length_m:.2} m, {:.0} ft): nothing is left for `{top}`", .fixed_m / crate::units::M_PER_FT, .length_m / crate::units::M_PER_FT)]
    NothingLeftForRest {
        top: String,
        fixed_m: f64,
        length_m: f64,
    },
    /// fixed sections only, and they do not add up to the string's length
    #[error("the string sections total {fixed_m:.2} m, {} than the well ({length_m:.2} m MD): give the top section `length: \"rest\"` or fix the lengths", longer_or_shorter(*.fixed_m, *.length_m))]
    LengthMismatch { fixed_m: f64, length_m: f64 },
    /// a J-shaped well cut above its end of build
    #[error("a string of {length_m:.1} m ends inside the build, which runs to {end_of_build_md_m:.1} m MD")]
    EndsInBuild {
        length_m: f64,
        end_of_build_md_m: f64,
    },
    /// no section at all
    #[error("the string has no sections")]
    NoSections,
    /// a bit deeper than the hole the study describes
    #[error("a bit at {bit_md_m:.1} m is below the study's hole, which ends at {hole_md_m:.1} m MD: the study does not describe a deeper well")]
    BelowHole { bit_md_m: f64, hole_md_m: f64 },
}

fn longer_or_shorter(fixed: f64, length: f64) -> &'static str {
    if fixed > length {
        "longer"
    } else {
        "shorter"
    }
}

/// Regular sinusoidal heave of the rig floor, eq. 5.22.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct Wave {
    /// crest to trough [m]
    pub height: f64,
    /// [s]
    pub period: f64,
}

impl Wave {
    /// A = H/2 [m]
    pub fn amplitude(&self) -> f64 {
        self.height / 2.0
    }
    /// ω = 2π/T [rad/s]
    pub fn angular_frequency(&self) -> f64 {
        2.0 * std::f64::consts::PI / self.period
    }
}

/// Elastic constants and density of the string's steel.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct Steel {
    /// E [Pa]
    pub youngs_modulus: f64,
    /// G [Pa]
    pub shear_modulus: f64,
    /// ρ [kg/m³]
    pub density: f64,
}

/// How the critical windows T1/T2 are found.
#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, Eq)]
pub enum WindowMethod {
    /// Closed form (eqs. 5.22–5.24 solved exactly).
    #[default]
    #[serde(alias = "exact")]
    Exact,
    /// Appendix H's 0.05 s grid search with its ±0.1 m / ±0.05 m tolerances.
    #[serde(alias = "thesis_grid")]
    ThesisGrid,
}

/// Where the well's geometry came from, for the reader.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum WellKind {
    /// vertical, constant build, tangent (section 4.1.1)
    JShape,
    /// a survey interpolated by minimum curvature
    Survey,
}

/// The sweeps of the mechanics core: string lengths (Table 5) and waves (Table 7).
#[derive(Clone, Debug, Default, Serialize, Deserialize, PartialEq)]
pub struct Sweeps {
    /// string lengths [m]
    pub lengths: Vec<f64>,
    pub waves: Vec<Wave>,
}

/// A checked study in SI units: what every analysis reads.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Study {
    pub name: String,
    pub well_kind: WellKind,
    pub trajectory: Trajectory,
    /// bit depth, measured [m]
    pub total_depth: f64,
    /// sections from the bit upward, the top one possibly "rest"
    pub string: Vec<SectionSpec>,
    pub steel: Steel,
    /// friction factor μ [-]
    pub friction: f64,
    /// buoyancy factor [-]
    pub buoyancy_factor: f64,
    /// mud density [kg/m³] (given, or implied by the buoyancy factor and the steel)
    pub mud_density: f64,
    /// [m/s²]
    pub gravity: f64,
    /// calculation step along the string [m]
    pub step: f64,
    pub heave: Wave,
    /// share of the twist restored each stick-slip cycle, f in eq. 5.30 [-]
    pub restore_fraction: f64,
    pub windows: WindowMethod,
    pub sweeps: Sweeps,
    pub concepts: concepts::ConceptSettings,
    pub catalogs: catalog::Catalogs,
    pub simulation: simulation::SimulationSettings,
    pub vibration: vibration::VibrationSettings,
    pub scoring: scoring::ScoringSettings,
    /// surge and swab: the hole, the mud and the pressure window at the bit
    pub hydraulics: hydraulics::HydraulicsSettings,
    pub operability: operability::OperabilitySettings,
    pub sensitivity: sensitivity::SensitivitySettings,
    /// how the operating envelope per bit depth is searched (the study file's `envelope`)
    pub operating_envelope: operating_envelope::OperatingEnvelopeSettings,
}

impl Study {
    /// The string resolved for this study's total depth.
    pub fn sections(&self) -> Result<Vec<Section>, GeometryError> {
        resolve_string(&self.string, self.total_depth)
    }

    /// Total length of the sections with a fixed length [m] (all but a "rest" section).
    pub fn fixed_string_length(&self) -> f64 {
        self.string
            .iter()
            .map(|s| match s.length {
                StringLength::Fixed(l) => l,
                StringLength::Rest => 0.0,
            })
            .sum()
    }

    /// The same study with another string length (vertical and build fixed, tangent varies).
    /// The pore and fracture pressures at the bit keep their equivalent mud weights (a
    /// pressure given at the bit, or a gradient, scales with the bit's true vertical
    /// depth), and a default hole runs to the bit; a hole list the study gives must reach
    /// the bit, as the loader requires of the study itself.
    pub fn with_total_depth(&self, total_depth: f64) -> Result<Study, GeometryError> {
        let trajectory = self.trajectory.with_total_depth(total_depth)?;
        self.ending_at(trajectory, total_depth)
    }

    /// The same study with the bit at `bit_depth` [m] on the same well path: the string of
    /// that length, as it hangs in the slips at one connection of a trip. It is
    /// [`Study::with_total_depth`] wherever that applies; unlike the thesis's length sweep the
    /// bit may also sit inside the build of a J-shaped well (the path is not cut there, the
    /// string only ends on it).
    pub fn with_bit_depth(&self, bit_depth: f64) -> Result<Study, GeometryError> {
        let trajectory = self
            .trajectory
            .with_total_depth(bit_depth)
            .unwrap_or_else(|_| self.trajectory.clone());
        self.ending_at(trajectory, bit_depth)
    }

    fn ending_at(
        &self,
        trajectory: well::Trajectory,
        total_depth: f64,
    ) -> Result<Study, GeometryError> {
        let mut s = self.clone();
        s.trajectory = trajectory;
        s.total_depth = total_depth;
        let h = &mut s.hydraulics;
        let default_hole = h
            .defaults
            .iter()
            .any(|d| matches!(d, hydraulics::HydraulicsDefault::Hole { .. }));
        if default_hole {
            // a default hole runs to the bit, wherever the bit is
            if let Some(last) = h.hydraulics.hole.last_mut() {
                last.to_md_m = total_depth;
            }
        } else if let Some(last) = h.hydraulics.hole.last() {
            if last.to_md_m < total_depth * (1.0 - 1e-9) {
                return Err(GeometryError::BelowHole {
                    bit_md_m: total_depth,
                    hole_md_m: last.to_md_m,
                });
            }
        }
        let (tvd_old, tvd_new) = (
            self.trajectory.tvd_at(self.total_depth),
            s.trajectory.tvd_at(total_depth),
        );
        if tvd_old > 0.0 && tvd_new > 0.0 {
            let k = tvd_new / tvd_old;
            h.hydraulics.pore_pressure_pa_at_bit *= k;
            h.hydraulics.fracture_pressure_pa_at_bit *= k;
        }
        resolve_string(&s.string, total_depth)?;
        Ok(s)
    }

    /// The make-up torque [N·m] of the weakest connection at the rotary table while the bit
    /// is anywhere from `shallow` to `deep` [m MD] on a trip: at bit depth L the connection
    /// there is the one L from the bit, so the sections whose place from the bit overlaps
    /// that range, each with its own `make_up_torque` or the study's `default`.
    ///
    /// # Examples
    ///
    /// ```
    /// let mut s = stickslip::input::load_study(stickslip::input::Source::Default, &[]).unwrap();
    /// // the collars' connections at 50 kN·m, the drill pipe's at the study's 59.09 kN·m
    /// s.string[0].make_up_torque = Some(50e3);
    /// // a bit 80 m deep has the collars (91.44 m) at the rotary table
    /// assert_eq!(s.weakest_make_up_torque(0.0, 80.0, 59_090.0), 50e3);
    /// // from 1000 m on only drill pipe passes it
    /// assert_eq!(s.weakest_make_up_torque(1000.0, 5000.0, 59_090.0), 59_090.0);
    /// ```
    pub fn weakest_make_up_torque(&self, shallow: f64, deep: f64, default: f64) -> f64 {
        let Ok(sections) = self.sections() else {
            return default;
        };
        let td = self.total_depth;
        sections
            .iter()
            .filter(|s| td - s.bottom_md <= deep && td - s.top_md >= shallow)
            .map(|s| s.make_up_torque.unwrap_or(default))
            .reduce(f64::min)
            .unwrap_or(default)
    }

    /// The vessel's one heave RAO, for operability and the simulator's irregular sea alike;
    /// `file` the table's file when it comes from one.
    pub fn set_vessel_rao(
        &mut self,
        rao: sea::Rao,
        source: operability::RaoSource,
        file: Option<String>,
    ) {
        self.simulation.rao = rao.clone();
        self.operability.rao = rao;
        self.operability.rao_source = source;
        self.operability.rao_file = file;
    }

    /// The same study in another regular wave.
    pub fn with_wave(&self, wave: Wave) -> Study {
        let mut s = self.clone();
        s.heave = wave;
        s
    }
}
