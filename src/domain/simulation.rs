//! The connection simulator's checked settings and the run specification, SI. Every
//! setting has a default; with none given the friction law is the thesis's Coulomb model
//! (section 2.6.1, eq. 2.1): μ_s = μ_k = the study's `friction`, no viscous term.

use serde::{Deserialize, Serialize};

use super::Wave;

/// Which soft-string normal forces the contact uses (mechanics core, eqs. 4.5–4.6).
#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, Eq)]
pub enum NormalForceCase {
    /// Normal forces of the hoisting case: the thesis's basis for x_crit and the surface torque.
    #[default]
    #[serde(alias = "hoisting")]
    Hoisting,
    /// Normal forces of the static (no axial friction) tension profile.
    #[serde(alias = "static")]
    Static,
}

/// JONSWAP sea state in SI.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct Jonswap {
    /// Hs [m]
    pub significant_height: f64,
    /// Tp [s]
    pub peak_period: f64,
    /// γ [-]
    pub gamma: f64,
    pub seed: u64,
    pub components: usize,
}

/// The default length of the simulator's lumped elements [m]: against a reference at
/// 5 m elements and a quarter of the 10 m elements' time step, the base case's slips per
/// cycle at 0–200 rpm are the same, its peak BHA speed within 0.15 % and its first slip
/// within 0.05 % (the accuracy contract allows 2 % and 1 %), and a 1000 m string still has 20
/// elements (docs/src/simulator.md, "Convergence").
pub const DEFAULT_ELEMENT_LENGTH: f64 = 50.0;

/// The checked `simulation` settings, SI.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct SimulationSettings {
    /// [m]
    pub element_length: f64,
    pub static_friction: f64,
    pub kinetic_friction: f64,
    /// [m/s]
    pub stribeck_velocity: f64,
    pub stribeck_exponent: f64,
    /// [s/m]
    pub viscous_friction_s_per_m: f64,
    pub axial_damping_ratio: f64,
    pub torsional_damping_ratio: f64,
    /// [s]; `None`: derived from the stability limit
    pub time_step: Option<f64>,
    /// [s]
    pub output_interval: f64,
    pub normal_forces: NormalForceCase,
    /// [m/s]
    pub slip_velocity: f64,
    /// [m/s]
    pub rest_velocity: f64,
    /// [s]
    pub min_stick_time: f64,
    pub jonswap: Jonswap,
    /// the vessel's one heave RAO, the study's (`operability.rao` or its model), through
    /// which the irregular sea reaches the rig floor
    pub rao: super::sea::Rao,
}

impl SimulationSettings {
    /// Defaults for a study friction factor `friction` [-]. The element length,
    /// [`DEFAULT_ELEMENT_LENGTH`], comes from the convergence study of the book's simulator
    /// chapter.
    pub fn defaults(friction: f64) -> Self {
        SimulationSettings {
            element_length: DEFAULT_ELEMENT_LENGTH,
            static_friction: friction,
            kinetic_friction: friction,
            stribeck_velocity: 0.05,
            stribeck_exponent: 2.0,
            viscous_friction_s_per_m: 0.0,
            axial_damping_ratio: 0.01,
            torsional_damping_ratio: 0.01,
            time_step: None,
            output_interval: 0.05,
            normal_forces: NormalForceCase::Hoisting,
            slip_velocity: 0.1,
            rest_velocity: 0.01,
            min_stick_time: 0.2,
            jonswap: Jonswap {
                significant_height: 3.0,
                peak_period: 12.0,
                gamma: 3.3,
                seed: 1,
                components: 200,
            },
            // the default vessel until the study's RAO is set (input does)
            rao: super::sea::Rao::OneDof {
                natural_period_s: 20.0,
                damping_ratio: 0.25,
            },
        }
    }
}

/// Where in the heave cycle a rotation stop is centred.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
#[serde(rename_all = "snake_case")]
pub enum StopPhase {
    /// rig passing mean sea level going up (phase 0 of eq. 5.22)
    MeanSeaLevel,
    /// rig at a crest (phase 90°)
    Crest,
    /// rig passing mean sea level going down (phase 180°)
    MeanSeaLevelDown,
    /// rig at a trough (phase 270°)
    Trough,
}

impl StopPhase {
    /// Phase of eq. 5.22 [rad].
    pub fn angle(self) -> f64 {
        use std::f64::consts::PI;
        match self {
            StopPhase::MeanSeaLevel => 0.0,
            StopPhase::Crest => 0.5 * PI,
            StopPhase::MeanSeaLevelDown => PI,
            StopPhase::Trough => 1.5 * PI,
        }
    }
}

/// Top-drive rotation during the connection.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
#[serde(rename_all = "snake_case", tag = "pattern")]
pub enum Rotation {
    /// no rotation
    None,
    /// constant speed [rad/s]
    Constant { speed: f64 },
    /// constant speed with one stop of `length` [s] centred on `phase` of the heave
    Stop {
        speed: f64,
        length: f64,
        phase: StopPhase,
    },
}

impl Rotation {
    /// Surface speed outside stops [rad/s].
    pub fn speed(&self) -> f64 {
        match *self {
            Rotation::None => 0.0,
            Rotation::Constant { speed } | Rotation::Stop { speed, .. } => speed,
        }
    }
}

/// Rig heave source.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum Sea {
    /// the study's regular wave (eq. 5.22), starting at a crest
    Regular(Wave),
    /// irregular sea from a JONSWAP spectrum through the RAO
    Jonswap(Jonswap),
}

/// The start state of a run whose rotation pattern does not turn the string
/// ([`Rotation::None`]): what the string carries when the slips are set.
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum TrappedTorque {
    /// the string is untwisted at rest: the torque of the rotation before the slips were
    /// set has been released (the top turned back, or the string allowed to unwind)
    #[default]
    Released,
    /// the string is at rest but still twisted by the kinetic wall-friction torque of
    /// off-bottom rotation, μ_k·Σ N·r of the string below each element (the torque a string
    /// carries when the slips are set straight after rotating off bottom)
    Kept,
}

/// One run: how long, how the string is turned and from where, what the sea does.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct RunSpec {
    /// simulated time [s]
    pub duration: f64,
    pub rotation: Rotation,
    pub sea: Sea,
    /// measured depth at which the rotation is applied [m]: `None` (or 0) at the top, in
    /// the slips (top drive, rotating IRN); a depth for a downhole drive such as the PDM tool
    /// at its install depth, which turns the node nearest that depth and holds every node
    /// above it torsionally (the string above hangs in the slips without turning and carries
    /// the drive's reaction torque)
    #[serde(default)]
    pub drive_md: Option<f64>,
    /// start state when the rotation pattern is [`Rotation::None`]; a rotating run always
    /// starts from the steady off-bottom rotating state
    #[serde(default)]
    pub trapped_torque: TrappedTorque,
}

impl RunSpec {
    /// A run of `duration` [s] turned by `rotation` at the top, in `sea`, started with the
    /// trapped torque released.
    pub fn new(duration: f64, rotation: Rotation, sea: Sea) -> Self {
        RunSpec {
            duration,
            rotation,
            sea,
            drive_md: None,
            trapped_torque: TrappedTorque::Released,
        }
    }

    /// The same run with the rotation applied at measured depth `md` [m].
    pub fn driven_at(self, md: f64) -> Self {
        RunSpec {
            drive_md: Some(md),
            ..self
        }
    }

    /// The same run started with `trapped_torque`.
    pub fn with_trapped_torque(self, trapped_torque: TrappedTorque) -> Self {
        RunSpec {
            trapped_torque,
            ..self
        }
    }
}
