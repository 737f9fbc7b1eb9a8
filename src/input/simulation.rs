//! The `simulation: (...)` section of a study file, its checks into
//! [`crate::domain::simulation::SimulationSettings`], the run specification the command line
//! adds (duration, rotation, sea), and the checks that need the simulator's own model (the
//! element length against the string, the time step against the stability limit).

use serde::{Deserialize, Serialize};

use super::check::Checker;
use super::InputError;
use crate::domain::simulation::{NormalForceCase, Rotation, RunSpec, Sea, SimulationSettings};
use crate::domain::Study;
use crate::units::{Kind, RAD_PER_S_PER_RPM};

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
    /// Length of one lumped element (default "50 m"); each section is cut into equal elements
    /// no longer than this, a section shorter than half of it merged with a neighbour.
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
    /// Not here: the vessel's one RAO is `operability.rao` (or its one-degree-of-freedom
    /// model), which the simulator's irregular sea reads too. Accepted only to say so.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub rao: Vec<(String, f64)>,
}

/// Check the `simulation` section (absent: defaults) for a study friction factor `friction`.
pub fn check(
    c: &Checker,
    file: Option<&SimulationFile>,
    friction: f64,
) -> Option<SimulationSettings> {
    let mut s = SimulationSettings::defaults(friction);
    let Some(f) = file else {
        return Some(s);
    };
    let mut ok = true;
    let mut set = |slot: &mut f64, v: Option<f64>| match v {
        Some(v) => *slot = v,
        None => ok = false,
    };
    if let Some(t) = &f.element_length {
        set(
            &mut s.element_length,
            c.measure("simulation.element_length", t, Kind::Length),
        );
    }
    if let Some(m) = f.static_friction {
        set(
            &mut s.static_friction,
            c.number("simulation.static_friction", m),
        );
        s.kinetic_friction = s.static_friction;
    }
    if let Some(m) = f.kinetic_friction {
        set(
            &mut s.kinetic_friction,
            c.number("simulation.kinetic_friction", m),
        );
    }
    if let Some(t) = &f.stribeck_velocity {
        set(
            &mut s.stribeck_velocity,
            c.measure("simulation.stribeck_velocity", t, Kind::Velocity),
        );
    }
    if let Some(d) = f.stribeck_exponent {
        set(
            &mut s.stribeck_exponent,
            c.number("simulation.stribeck_exponent", d),
        );
    }
    if let Some(v) = f.viscous_friction_s_per_m {
        set(
            &mut s.viscous_friction_s_per_m,
            c.number("simulation.viscous_friction_s_per_m", v),
        );
    }
    if let Some(z) = f.axial_damping_ratio {
        set(
            &mut s.axial_damping_ratio,
            c.number("simulation.axial_damping_ratio", z),
        );
    }
    if let Some(z) = f.torsional_damping_ratio {
        set(
            &mut s.torsional_damping_ratio,
            c.number("simulation.torsional_damping_ratio", z),
        );
    }
    if let Some(t) = &f.time_step {
        let mut dt = 0.0;
        set(&mut dt, c.measure("simulation.time_step", t, Kind::Time));
        s.time_step = Some(dt);
    }
    if let Some(t) = &f.output_interval {
        set(
            &mut s.output_interval,
            c.measure("simulation.output_interval", t, Kind::Time),
        );
    }
    if let Some(n) = f.normal_forces {
        s.normal_forces = n;
    }
    if let Some(t) = &f.slip_velocity {
        set(
            &mut s.slip_velocity,
            c.measure("simulation.slip_velocity", t, Kind::Velocity),
        );
    }
    if let Some(t) = &f.rest_velocity {
        set(
            &mut s.rest_velocity,
            c.measure("simulation.rest_velocity", t, Kind::Velocity),
        );
    }
    if let Some(t) = &f.min_stick_time {
        set(
            &mut s.min_stick_time,
            c.measure("simulation.min_stick_time", t, Kind::Time),
        );
    }
    if let Some(j) = &f.jonswap {
        if let Some(h) = &j.significant_height {
            set(
                &mut s.jonswap.significant_height,
                c.measure("simulation.jonswap.significant_height", h, Kind::Length),
            );
        }
        if let Some(t) = &j.peak_period {
            set(
                &mut s.jonswap.peak_period,
                c.measure("simulation.jonswap.peak_period", t, Kind::Time),
            );
        }
        if let Some(g) = j.gamma {
            set(
                &mut s.jonswap.gamma,
                c.number("simulation.jonswap.gamma", g),
            );
        }
        if let Some(seed) = j.seed {
            s.jonswap.seed = seed;
        }
        if let Some(n) = j.components {
            match c.count("simulation.jonswap.components", n as u64) {
                Some(_) => s.jonswap.components = n,
                None => ok = false,
            }
        }
    }
    if !f.rao.is_empty() {
        c.error::<()>(
            "simulation.rao",
            format!("{} rows", f.rao.len()),
            "the vessel has one RAO, which the simulator, operability and the envelope all read: give it as `operability.rao` (a CSV table by period or by frequency) or as `operability.natural_period` and `damping_ratio`",
        );
        ok = false;
    }
    if s.kinetic_friction > s.static_friction {
        return c.error(
            "simulation.kinetic_friction",
            s.kinetic_friction,
            format!("must not exceed the static friction factor μ_s = {} (dry friction: static ≥ kinetic, thesis section 2.6.1)", s.static_friction),
        );
    }
    if s.rest_velocity >= s.slip_velocity {
        return c.error(
            "simulation.rest_velocity",
            format!("{} m/s", s.rest_velocity),
            format!("must be below slip_velocity ({} m/s)", s.slip_velocity),
        );
    }
    ok.then_some(s)
}

/// The checks that need the simulator's model of this study: an element no longer than the
/// string (a section shorter than the element length is one element, or merged with a
/// neighbour: `simulation::lumped::element_layout`), and a given time step below the
/// stability limit.
pub fn check_model(c: &Checker, study: &Study) {
    let s = &study.simulation;
    if study.sections().is_err() {
        return;
    }
    let dl = s.element_length;
    let value = format!("\"{dl} m\"");
    if dl > study.total_depth {
        c.error::<()>(
            "simulation.element_length",
            &value,
            format!(
                "is longer than the string ({:.1} m): use at most {:.1} m",
                study.total_depth, study.total_depth
            ),
        );
        return;
    }
    if let Some(dt) = s.time_step {
        match crate::simulation::stability_limit(study) {
            Ok((limit, elements, wave_speed)) if dt > limit => {
                c.error::<()>(
                    "simulation.time_step",
                    format!("\"{dt} s\""),
                    format!(
                        "is above the stability limit {limit:.3e} s of {elements} elements (axial wave speed {wave_speed:.0} m/s over the shortest element): use at most \"{limit:.3e} s\", e.g. \"{:.3e} s\", or longer elements",
                        crate::simulation::STEP_SAFETY * limit
                    ),
                );
            }
            Ok(_) => {}
            Err(e) => {
                c.invalid::<()>(format!("the simulator cannot model this study: {e}"));
            }
        }
    }
}

/// Check a run specification (the command line's `--duration`, `--rpm`, `--rotation`,
/// `--hs`, `--tp`, `--gamma`).
pub fn check_run(spec: &RunSpec, origin: &str) -> Result<(), InputError> {
    let c = Checker::new(origin, None);
    if !(spec.duration.is_finite() && spec.duration > 0.0) {
        c.error::<()>(
            "--duration",
            format!("{} s", spec.duration),
            "must be greater than zero",
        );
    } else if spec.duration > 48.0 * 3600.0 {
        c.error::<()>(
            "--duration",
            format!("{} s", spec.duration),
            "is longer than 48 h: simulate shorter connections",
        );
    }
    let speed = spec.rotation.speed();
    if !(speed.is_finite() && speed >= 0.0) {
        c.error::<()>(
            "--rpm",
            format!("{} rpm", speed / RAD_PER_S_PER_RPM),
            "must not be negative",
        );
    } else if speed > 1000.0 * RAD_PER_S_PER_RPM {
        c.error::<()>(
            "--rpm",
            format!("{} rpm", speed / RAD_PER_S_PER_RPM),
            "is above 1000 rpm: no top drive turns a drill string that fast",
        );
    }
    if let Rotation::Stop { length, .. } = spec.rotation {
        if !(length.is_finite() && length > 0.0) {
            c.error::<()>(
                "--rotation",
                format!("stop:{length}s"),
                "the stop must last longer than zero",
            );
        } else if length >= spec.duration {
            c.error::<()>(
                "--rotation",
                format!("stop:{length}s"),
                format!(
                    "the stop is longer than the run ({} s): give a longer --duration",
                    spec.duration
                ),
            );
        }
    }
    let sea: Vec<(&str, &str, f64, String)> = match spec.sea {
        Sea::Jonswap(j) => vec![
            (
                "--hs",
                "simulation.jonswap.significant_height",
                j.significant_height,
                format!("{} m", j.significant_height),
            ),
            (
                "--tp",
                "simulation.jonswap.peak_period",
                j.peak_period,
                format!("{} s", j.peak_period),
            ),
            (
                "--gamma",
                "simulation.jonswap.gamma",
                j.gamma,
                j.gamma.to_string(),
            ),
        ],
        Sea::Regular(_) => Vec::new(),
    };
    for (flag, key, v, shown) in sea {
        if let Some(r) = super::envelope::lookup(key) {
            c.in_range(flag, v, &shown, r);
        }
    }
    c.finish(Some(())).map(|_| ()).map_err(InputError::from)
}
