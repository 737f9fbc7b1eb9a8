//! The optional `simulation: (...)` section of a study file, its validation into SI
//! [`SimulationSettings`], and the run specification (duration, rotation, sea) that the
//! command line adds.
//!
//! Every field is optional. The defaults reduce the friction law to the thesis's Coulomb
//! model (section 2.6.1, eq. 2.1): μ_s = μ_k = the study's `friction`, no viscous term.

use serde::{Deserialize, Serialize};

use crate::input::{Checker, InputError, Study, Wave};
use crate::units::Kind;

/// Which soft-string normal forces the contact uses (mechanics core, eqs. 4.5–4.6).
#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, Eq)]
pub enum NormalForceCase {
    /// Normal forces of the hoisting case: the thesis's basis for x_crit and the surface torque.
    #[default]
    Hoisting,
    /// Normal forces of the static (no axial friction) tension profile.
    Static,
}

/// JONSWAP sea state as written in the study file.
#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct JonswapFile {
    /// Significant wave height Hs = 4·√m0 (default "3 m").
    #[serde(default)]
    pub significant_height: Option<String>,
    /// Spectral peak period Tp (default "12 s").
    #[serde(default)]
    pub peak_period: Option<String>,
    /// Peak enhancement factor γ (default 3.3, the JONSWAP mean).
    #[serde(default)]
    pub gamma: Option<f64>,
    /// Seed of the random phases (default 1).
    #[serde(default)]
    pub seed: Option<u64>,
    /// Number of harmonic components (default 200).
    #[serde(default)]
    pub components: Option<usize>,
}

/// The `simulation: (...)` section.
#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SimulationFile {
    /// Length of one lumped element (default "10 m"); each section is cut into equal elements
    /// no longer than this.
    #[serde(default)]
    pub element_length: Option<String>,
    /// Static friction factor μ_s (default: the study's `friction`).
    #[serde(default)]
    pub static_friction: Option<f64>,
    /// Kinetic friction factor μ_k (default: μ_s, the thesis's Coulomb model).
    #[serde(default)]
    pub kinetic_friction: Option<f64>,
    /// Stribeck velocity v_s (default "0.05 m/s").
    #[serde(default)]
    pub stribeck_velocity: Option<String>,
    /// Stribeck exponent δ (default 2, Gaussian).
    #[serde(default)]
    pub stribeck_exponent: Option<f64>,
    /// Viscous term of the friction factor per sliding speed [s/m] (default 0).
    #[serde(default)]
    pub viscous_friction_s_per_m: Option<f64>,
    /// Axial damping ratio ζ of the first axial mode (mass-proportional, default 0.01).
    #[serde(default)]
    pub axial_damping_ratio: Option<f64>,
    /// Torsional damping ratio ζ of the first torsional mode (default 0.01).
    #[serde(default)]
    pub torsional_damping_ratio: Option<f64>,
    /// Integration step; default 0.9 × the stability limit.
    #[serde(default)]
    pub time_step: Option<String>,
    /// Sampling interval of the time series (default "0.05 s").
    #[serde(default)]
    pub output_interval: Option<String>,
    /// Which soft-string normal forces to use (default `Hoisting`).
    #[serde(default)]
    pub normal_forces: Option<NormalForceCase>,
    /// BHA speed an axial slip must reach to count as one (default "0.1 m/s").
    #[serde(default)]
    pub slip_velocity: Option<String>,
    /// BHA speed under which it counts as axially at rest (default "0.01 m/s").
    #[serde(default)]
    pub rest_velocity: Option<String>,
    /// How long the BHA must rest before a motion counts as a slip (default "0.2 s").
    #[serde(default)]
    pub min_stick_time: Option<String>,
    /// Irregular-sea defaults for `--sea jonswap`.
    #[serde(default)]
    pub jonswap: Option<JonswapFile>,
    /// Heave response amplitude operator: (wave period, rig heave / wave elevation), sorted
    /// by period; linear between points, constant beyond. Default: 1 everywhere.
    #[serde(default)]
    pub rao: Vec<(String, f64)>,
}

/// JONSWAP sea state in SI.
#[derive(Clone, Copy, Debug, Serialize, PartialEq)]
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

/// The checked `simulation` settings, SI.
#[derive(Clone, Debug, Serialize, PartialEq)]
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
    /// (period [s], ratio [-]) sorted by period
    pub rao: Vec<(f64, f64)>,
}

impl SimulationSettings {
    /// Defaults for a study friction factor `friction` [-].
    pub fn defaults(friction: f64) -> Self {
        SimulationSettings {
            element_length: 10.0,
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
            rao: Vec::new(),
        }
    }
}

/// Validate the study's `simulation` section (absent: defaults).
pub fn settings(study: &Study) -> Result<SimulationSettings, InputError> {
    let c = Checker {
        origin: &study.origin,
    };
    let mut s = SimulationSettings::defaults(study.friction);
    let Some(f) = &study.file.simulation else {
        return Ok(s);
    };
    if let Some(t) = &f.element_length {
        s.element_length = c.positive("simulation.element_length", t, Kind::Length)?;
    }
    if let Some(m) = f.static_friction {
        s.static_friction = c.number_in("simulation.static_friction", m, 0.0, 1.5, false)?;
        s.kinetic_friction = s.static_friction;
    }
    if let Some(m) = f.kinetic_friction {
        s.kinetic_friction = c.number_in("simulation.kinetic_friction", m, 0.0, 1.5, false)?;
    }
    if s.kinetic_friction > s.static_friction {
        return Err(c.field_error(
            "simulation.kinetic_friction",
            s.kinetic_friction,
            format!("must not exceed the static friction factor μ_s = {} (dry friction: static ≥ kinetic, thesis section 2.6.1)", s.static_friction),
        ));
    }
    if let Some(t) = &f.stribeck_velocity {
        s.stribeck_velocity = c.positive("simulation.stribeck_velocity", t, Kind::Velocity)?;
    }
    if let Some(d) = f.stribeck_exponent {
        s.stribeck_exponent = c.number_in("simulation.stribeck_exponent", d, 0.0, 10.0, true)?;
    }
    if let Some(v) = f.viscous_friction_s_per_m {
        s.viscous_friction_s_per_m =
            c.number_in("simulation.viscous_friction_s_per_m", v, 0.0, 100.0, false)?;
    }
    if let Some(z) = f.axial_damping_ratio {
        s.axial_damping_ratio =
            c.number_in("simulation.axial_damping_ratio", z, 0.0, 1.0, false)?;
    }
    if let Some(z) = f.torsional_damping_ratio {
        s.torsional_damping_ratio =
            c.number_in("simulation.torsional_damping_ratio", z, 0.0, 1.0, false)?;
    }
    if let Some(t) = &f.time_step {
        s.time_step = Some(c.positive("simulation.time_step", t, Kind::Time)?);
    }
    if let Some(t) = &f.output_interval {
        s.output_interval = c.positive("simulation.output_interval", t, Kind::Time)?;
    }
    if let Some(n) = f.normal_forces {
        s.normal_forces = n;
    }
    if let Some(t) = &f.slip_velocity {
        s.slip_velocity = c.positive("simulation.slip_velocity", t, Kind::Velocity)?;
    }
    if let Some(t) = &f.rest_velocity {
        s.rest_velocity = c.positive("simulation.rest_velocity", t, Kind::Velocity)?;
    }
    if s.rest_velocity >= s.slip_velocity {
        return Err(c.field_error(
            "simulation.rest_velocity",
            format!("{} m/s", s.rest_velocity),
            format!("must be below slip_velocity ({} m/s)", s.slip_velocity),
        ));
    }
    if let Some(t) = &f.min_stick_time {
        s.min_stick_time = c.non_negative("simulation.min_stick_time", t, Kind::Time)?;
    }
    if let Some(j) = &f.jonswap {
        if let Some(h) = &j.significant_height {
            s.jonswap.significant_height =
                c.positive("simulation.jonswap.significant_height", h, Kind::Length)?;
        }
        if let Some(t) = &j.peak_period {
            s.jonswap.peak_period = c.positive("simulation.jonswap.peak_period", t, Kind::Time)?;
        }
        if let Some(g) = j.gamma {
            s.jonswap.gamma = check_gamma(&c, "simulation.jonswap.gamma", g)?;
        }
        if let Some(seed) = j.seed {
            s.jonswap.seed = seed;
        }
        if let Some(n) = j.components {
            if !(10..=5000).contains(&n) {
                return Err(c.field_error(
                    "simulation.jonswap.components",
                    n,
                    "expected 10 to 5000 harmonic components",
                ));
            }
            s.jonswap.components = n;
        }
    }
    let mut last = 0.0;
    for (i, (period, ratio)) in f.rao.iter().enumerate() {
        let field = format!("simulation.rao.{i}");
        let p = c.positive(&format!("{field}.0"), period, Kind::Time)?;
        if p <= last {
            return Err(c.field_error(
                &format!("{field}.0"),
                format!("\"{period}\""),
                format!(
                    "the RAO table must be sorted by increasing period: this row follows {last} s"
                ),
            ));
        }
        if !(ratio.is_finite() && *ratio >= 0.0) {
            return Err(c.field_error(
                &format!("{field}.1"),
                ratio,
                "expected a heave response ratio ≥ 0",
            ));
        }
        last = p;
        s.rao.push((p, *ratio));
    }
    Ok(s)
}

/// γ must be ≥ 1 (γ = 1 is Pierson–Moskowitz).
pub fn check_gamma(c: &Checker<'_>, field: &str, gamma: f64) -> Result<f64, InputError> {
    if !(gamma.is_finite() && (1.0..=20.0).contains(&gamma)) {
        return Err(c.field_error(field, gamma, "expected a peak enhancement factor γ from 1 (Pierson–Moskowitz) to 20 (JONSWAP mean 3.3)"));
    }
    Ok(gamma)
}

/// Where in the heave cycle a rotation stop is centred.
#[derive(Clone, Copy, Debug, Serialize, PartialEq)]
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
#[derive(Clone, Copy, Debug, Serialize, PartialEq)]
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
#[derive(Clone, Copy, Debug, Serialize, PartialEq)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum Sea {
    /// the study's regular wave (eq. 5.22), starting at a crest
    Regular(Wave),
    /// irregular sea from a JONSWAP spectrum through the RAO
    Jonswap(Jonswap),
}

/// One run: how long, how the top drive turns, what the sea does.
#[derive(Clone, Copy, Debug, Serialize, PartialEq)]
pub struct RunSpec {
    /// simulated time [s]
    pub duration: f64,
    pub rotation: Rotation,
    pub sea: Sea,
}

/// Check a run specification; `field` names use the command-line flags.
pub fn check_run(spec: &RunSpec, origin: &str) -> Result<(), InputError> {
    let c = Checker { origin };
    if !(spec.duration.is_finite() && spec.duration > 0.0) {
        return Err(c.field_error(
            "--duration",
            format!("{} s", spec.duration),
            "must be greater than zero",
        ));
    }
    if spec.duration > 48.0 * 3600.0 {
        return Err(c.field_error(
            "--duration",
            format!("{} s", spec.duration),
            "is longer than 48 h: simulate shorter connections",
        ));
    }
    match spec.rotation {
        Rotation::None => {}
        Rotation::Constant { speed } | Rotation::Stop { speed, .. }
            if !(speed.is_finite() && speed >= 0.0) =>
        {
            return Err(c.field_error(
                "--rpm",
                format!("{} rpm", speed * 30.0 / std::f64::consts::PI),
                "must not be negative",
            ));
        }
        _ => {}
    }
    if let Rotation::Stop { length, .. } = spec.rotation {
        if !(length.is_finite() && length > 0.0) {
            return Err(c.field_error(
                "--rotation",
                format!("stop:{length}s"),
                "the stop must last longer than zero",
            ));
        }
        if length >= spec.duration {
            return Err(c.field_error(
                "--rotation",
                format!("stop:{length}s"),
                format!(
                    "the stop is longer than the run ({} s): give a longer --duration",
                    spec.duration
                ),
            ));
        }
    }
    if let Sea::Jonswap(j) = spec.sea {
        if !(j.significant_height.is_finite() && j.significant_height > 0.0) {
            return Err(c.field_error(
                "--hs",
                format!("{} m", j.significant_height),
                "the significant wave height must be greater than zero",
            ));
        }
        if !(j.peak_period.is_finite() && j.peak_period > 0.0) {
            return Err(c.field_error(
                "--tp",
                format!("{} s", j.peak_period),
                "the peak period must be greater than zero",
            ));
        }
        check_gamma(&c, "--gamma", j.gamma)?;
    }
    Ok(())
}
