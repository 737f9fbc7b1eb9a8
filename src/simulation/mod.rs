//! Dynamic connection simulator: the string in the slips on a heaving rig, in the
//! time domain, with stick-slip wall friction. It tests the thesis's quasi-static criterion
//! (minimum RPM, eq. 5.30) against a model without its assumptions (section 5.2.3: rotation
//! stops at 1/3 of the twist, one stick-slip cycle every fifth rotation, the string axially
//! stuck while torque builds up, static friction only, all drag lumped at the bit).
//!
//! * [`lumped`]: the string as lumped elements with axial and torsional springs and inertia,
//!   wall contact from the soft-string normal forces of the mechanics core.
//! * [`friction`]: Stribeck + viscous friction against the contact velocity vector, with
//!   true (Karnopp-type) sticking.
//! * [`integrator`]: symplectic Euler with implicit damping and friction; step from the
//!   stability limit (for a uniform string the element's wave travel time Δl/c).
//! * [`sea`]: regular wave (eq. 5.22) or JONSWAP irregular sea with seeded phases and an RAO.
//! * the settings and the run specification are domain types
//!   ([`crate::domain::simulation`]); [`crate::input::simulation`] checks them.
//!
//! The top node is held by the slips and follows the heave; its rotation is prescribed
//! (constant RPM, one stop of given length centred on a heave phase, or none). With rotation
//! the run starts from the steady off-bottom rotating state (every node turning at the surface
//! speed, twisted by the kinetic friction torque); the regular heave starts at a crest, the
//! irregular one fades in over one peak period, so no start-up shock is counted.
//!
//! A run checks itself as it goes ([`run_model_with`]): the time step against the stability
//! limit, every value for being finite, the energy ledger (work of the heave and the top
//! drive = stored change + friction and damping losses, [`ENERGY_TOLERANCE`]), the strain
//! against the elastic limit ([`ELASTIC_STRAIN_LIMIT`]) and the BHA speed against what the
//! elastic string allows ([`bha_speed_bound`]). A failed check ends the run with
//! [`SimulationError::Diverged`], which says what, when and what to change; no result exists.
//!
//! Beside the slip count a run measures the harm a slip does: the BHA's peak speed, its
//! peak acceleration (over [`ACCELERATION_WINDOW_S`]) and the elastic energy each slip
//! releases ([`SlipEvent::slip_energy_j`]); on request ([`RunOptions`]) it keeps the axial
//! velocity of every node for the surge/swab layer ([`NodeVelocities`]).

pub mod friction;
pub mod integrator;
mod kernels;
pub mod lumped;
mod run;
pub mod sea;

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

pub use crate::domain::simulation::{
    Jonswap, NormalForceCase, Rotation, RunSpec, Sea, SimulationSettings, StopPhase, TrappedTorque,
};
use friction::FrictionLaw;
use lumped::{LumpedString, ModelError};
pub use run::{
    run_model_with, EnergyBalance, NodeVelocities, RunOptions, RunResult, SectionTorque, SlipEvent,
    TimeSeries,
};

use crate::domain::Study;

/// Name of the integration scheme, as printed in the output.
pub const SCHEME: &str = "symplectic Euler (leapfrog), elastic forces explicit; damping and wall friction implicit as end-of-step impulses (Moreau–Jean), Karnopp stick";

/// Share of the stability limit used when no time step is given.
pub const STEP_SAFETY: f64 = 0.9;

/// Errors of the simulation layer. All but [`SimulationError::Model`] are the user's to fix
/// (exit code 1).
#[derive(Debug, thiserror::Error)]
pub enum SimulationError {
    /// the lumped model cannot be built for this study
    #[error("{0}")]
    Model(String),
    /// a given time step above the stability limit
    #[error("`simulation.time_step` = \"{time_step} s\": is above the stability limit {limit:.3e} s of {elements} elements (axial wave speed {wave_speed:.0} m/s over the shortest element): use at most \"{limit:.3e} s\", or longer elements")]
    UnstableStep {
        time_step: f64,
        limit: f64,
        elements: usize,
        wave_speed: f64,
    },
    /// the rotation stop cannot be placed inside the run
    #[error("`--rotation` = stop:{length}s: a stop centred on the first {phase:?} after {earliest:.1} s does not end within the run ({duration} s): give a longer --duration")]
    StopOutsideRun {
        length: f64,
        phase: StopPhase,
        earliest: f64,
        duration: f64,
    },
    /// a drive depth outside the string
    #[error("`drive_md` = {md} m: expected a measured depth from 0 m (the top) to the bit at {length:.1} m")]
    DriveDepth { md: f64, length: f64 },
    /// several connections need an irregular sea
    #[error("--connections needs an irregular sea: add --sea jonswap")]
    NeedsIrregularSea,
    #[error("`--connections` = 0: expected at least one connection")]
    NoConnections,
    /// a self-check failed during the run ([`Divergence`]); no result exists
    #[error("the simulation diverged at t = {at_s:.3} s: {what}; {hint}")]
    Diverged {
        what: Divergence,
        /// simulated time of the failed check [s]
        at_s: f64,
        /// what to change
        hint: String,
    },
}

impl SimulationError {
    /// Is this the user's to fix (a setting or a flag), rather than a bug?
    pub fn is_user_error(&self) -> bool {
        !matches!(self, SimulationError::Model(_))
    }
}

/// Relative tolerance of the energy ledger: |Eₙ − E₀ − (work in − losses)| and any negative
/// loss must stay below this share of the energy throughput (|E₀| + |Eₙ| + Σ|ledger terms|).
/// The ledger identity is exact in exact arithmetic ([`integrator`] module docs); round-off
/// over 10⁵–10⁶ steps leaves about 10⁻¹² of the throughput, so 10⁻⁶ is passed only by an
/// energy source the scheme does not contain (a negative friction factor or damping ratio,
/// a broken friction update, overflow).
pub const ENERGY_TOLERANCE: f64 = 1e-6;

/// Largest axial strain a drill string can carry elastically [-]: the highest yield strength
/// of drill-pipe steels, 1.2 GPa (API Spec 5DP grade S-135 allows up to 165 ksi = 1.14 GPa;
/// proprietary 150–165 ksi grades reach about 1.2 GPa), over E = 200 GPa. The simulator's
/// strain is the motion's, about the static hanging state, so the static strain comes on top:
/// this is a bound on the linear-elastic model's validity, not a design check.
pub const ELASTIC_STRAIN_LIMIT: f64 = 1.2e9 / 200e9;

/// Factor on the elastic speed bound of the BHA ([`bha_speed_bound`]), for what the bound's
/// derivation leaves out: a string's impedance steps (a wave passing into a lighter section
/// gains up to 2·Z₁/(Z₁ + Z₂) < 2 in velocity), the lumped masses' dispersion.
pub const SPEED_BOUND_FACTOR: f64 = 2.0;

/// Window of the BHA's mean acceleration (`max_bha_axial_acceleration_m_s2`) [s]: the
/// velocity change over 20 ms, what an accelerometer with a 50 Hz bandwidth reads. A
/// Karnopp stick stops a node within one step, so the acceleration of a single step is a
/// property of the step length, not of the string; the windowed one converges as Δt → 0.
pub const ACCELERATION_WINDOW_S: f64 = 0.02;

/// The largest BHA axial speed [m/s] the elastic string allows (module docs of
/// [`Divergence::BhaSpeed`]): `factor`·(v_rig + c·ε) with `rig_speed` v_rig the peak rig
/// speed so far [m/s], `wave_speed` c the largest axial wave speed [m/s] and `strain` ε
/// the largest axial strain of the string so far [-].
///
/// For a uniform bar, u(x, t) = f(x − ct) + g(x + ct), the Riemann invariants w± = v ± c·ε
/// travel unchanged along the characteristics. Friction and mass-proportional damping oppose
/// v, so they can only shrink the larger of |w₊|, |w₋| (at v = 0 the stick keeps both); a
/// free end reflects an invariant with its magnitude. At the top, where v = v_rig, the
/// reflected invariant is v_rig ∓ c·ε_top. From a state at rest the largest |w| anywhere is
/// therefore at most max(v_rig + c·ε), and |v| = |w₊ + w₋|/2 ≤ max |w|: the BHA can
/// outrun the rig by no more than the speed c·ε an elastic release of the largest strain
/// gives (e.g. 0.79 m/s + 5057 m/s × 2·10⁻⁴ ≈ 1.8 m/s for the thesis base case).
///
/// ```
/// use stickslip::simulation::bha_speed_bound;
/// assert!((bha_speed_bound(0.785, 5057.0, 2e-4, 1.0) - 1.7964).abs() < 1e-9);
/// ```
pub fn bha_speed_bound(rig_speed: f64, wave_speed: f64, strain: f64, factor: f64) -> f64 {
    factor * (rig_speed + wave_speed * strain)
}

/// Which self-check of a run failed ([`SimulationError::Diverged`]).
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum Divergence {
    /// the time step is above the model's stability limit (the Gershgorin bound 2/ω_max)
    TimeStep { time_step_s: f64, limit_s: f64 },
    /// a velocity, displacement or energy became NaN or infinite
    NonFinite { quantity: NonFiniteQuantity },
    /// the stored energy is not the work done on the string minus its losses
    EnergyBalance { residual_j: f64, throughput_j: f64 },
    /// damping or friction gave energy to the string instead of taking it
    NegativeLoss {
        loss: Loss,
        energy_j: f64,
        throughput_j: f64,
    },
    /// the BHA moves faster than the elastic string allows ([`bha_speed_bound`])
    BhaSpeed { speed_m_s: f64, bound_m_s: f64 },
    /// an element is strained beyond [`ELASTIC_STRAIN_LIMIT`]: the linear elastic model no
    /// longer holds
    Strain {
        strain: f64,
        limit: f64,
        /// measured depth of the element's lower end [m]
        md_m: f64,
    },
}

/// A quantity of [`Divergence::NonFinite`].
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum NonFiniteQuantity {
    BhaVelocity,
    Energy,
    Strain,
}

/// A loss term of [`Divergence::NegativeLoss`].
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Loss {
    Damping,
    Friction,
}

impl std::fmt::Display for Divergence {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match *self {
            Divergence::TimeStep {
                time_step_s,
                limit_s,
            } => write!(
                f,
                "the time step {time_step_s:.3e} s is above the stability limit {limit_s:.3e} s"
            ),
            Divergence::NonFinite { quantity } => {
                let q = match quantity {
                    NonFiniteQuantity::BhaVelocity => "the BHA velocity",
                    NonFiniteQuantity::Energy => "the string's energy",
                    NonFiniteQuantity::Strain => "the string's strain",
                };
                write!(f, "{q} is not a finite number")
            }
            Divergence::EnergyBalance {
                residual_j,
                throughput_j,
            } => write!(
                f,
                "the stored energy differs by {residual_j:.3e} J from the work done on the string minus its losses (more than {ENERGY_TOLERANCE:e} of the {throughput_j:.3e} J that passed through it)"
            ),
            Divergence::NegativeLoss {
                loss,
                energy_j,
                throughput_j,
            } => {
                let l = match loss {
                    Loss::Damping => "damping",
                    Loss::Friction => "friction",
                };
                write!(
                    f,
                    "{l} gave the string {:.3e} J instead of taking energy (of {throughput_j:.3e} J that passed through it)",
                    -energy_j
                )
            }
            Divergence::BhaSpeed {
                speed_m_s,
                bound_m_s,
            } => write!(
                f,
                "the BHA moves at {speed_m_s:.3} m/s, faster than the elastic string allows ({bound_m_s:.3} m/s: {SPEED_BOUND_FACTOR} × (peak rig speed + wave speed × largest strain))"
            ),
            Divergence::Strain { strain, limit, md_m } => write!(
                f,
                "the axial strain {strain:.2e} at {md_m:.0} m MD is beyond the elastic limit {limit:.1e} of drill-pipe steel (1.2 GPa / 200 GPa)"
            ),
        }
    }
}

impl Divergence {
    /// What to change, in a sentence for the user.
    fn hint(&self) -> String {
        match self {
            Divergence::TimeStep { limit_s, .. } => format!(
                "use a time step of at most {limit_s:.3e} s (leave `simulation.time_step` unset for {STEP_SAFETY} × the limit), or longer elements"
            ),
            Divergence::NonFinite { .. } | Divergence::BhaSpeed { .. } => "use shorter elements (`simulation.element_length`) or a shorter `simulation.time_step`, and check the friction and damping settings".into(),
            Divergence::EnergyBalance { .. } | Divergence::NegativeLoss { .. } => "check that the friction factors (μ_s ≥ μ_k ≥ 0, viscous ≥ 0) and the damping ratios (≥ 0) are physical, and use a shorter `simulation.time_step`".into(),
            Divergence::Strain { .. } => "the heave moves the rig too far or too fast for a string in the slips to stay elastic: check `heave.height` and `heave.period` (or the sea state and its RAO)".into(),
        }
    }

    fn at(self, at_s: f64) -> SimulationError {
        SimulationError::Diverged {
            hint: self.hint(),
            what: self,
            at_s,
        }
    }
}

fn model_error(e: ModelError) -> SimulationError {
    SimulationError::Model(e.to_string())
}

/// The stability limit of the study's lumped model [s], its number of elements and its
/// axial wave speed [m/s].
pub fn stability_limit(study: &Study) -> Result<(f64, usize, f64), SimulationError> {
    let model = LumpedString::from_study(study, &study.simulation).map_err(model_error)?;
    Ok((model.stability_limit(), model.len(), model.axial_wave_speed))
}

/// Set up and check: lumped model and time step.
pub fn prepare(
    study: &Study,
    settings: &SimulationSettings,
) -> Result<(LumpedString, f64), SimulationError> {
    let model = LumpedString::from_study(study, settings).map_err(model_error)?;
    let limit = model.stability_limit();
    let dt = match settings.time_step {
        Some(dt) if dt > limit => {
            return Err(SimulationError::UnstableStep {
                time_step: dt,
                limit,
                elements: model.len(),
                wave_speed: model.axial_wave_speed,
            })
        }
        Some(dt) => dt,
        None => STEP_SAFETY * limit,
    };
    Ok((model, dt))
}

/// Run one connection for a study.
pub fn simulate(
    study: &Study,
    settings: &SimulationSettings,
    spec: &RunSpec,
) -> Result<RunResult, SimulationError> {
    let (model, dt) = prepare(study, settings)?;
    run_model(&model, settings, spec, dt, &study.name)
}

/// First-mode damping rate 2·ζ·ω₁ [1/s] with ω₁ = π·c/(2L) of a fixed–free uniform bar.
pub(crate) fn damping_rate(ratio: f64, wave_speed: f64, length: f64) -> f64 {
    2.0 * ratio * std::f64::consts::PI * wave_speed / (2.0 * length)
}

/// Friction law of the settings.
pub fn friction_law(settings: &SimulationSettings) -> FrictionLaw {
    FrictionLaw {
        static_friction: settings.static_friction,
        kinetic_friction: settings.kinetic_friction,
        stribeck_velocity: settings.stribeck_velocity,
        stribeck_exponent: settings.stribeck_exponent,
        viscous: settings.viscous_friction_s_per_m,
    }
}

/// Run one connection on a built model with time step `dt` [s].
pub fn run_model(
    model: &LumpedString,
    settings: &SimulationSettings,
    spec: &RunSpec,
    dt: f64,
    study_name: &str,
) -> Result<RunResult, SimulationError> {
    run_model_with(model, settings, spec, dt, study_name, RunOptions::default())
}

/// Run one connection for a study, recording what `options` ask for beyond the ordinary
/// result (the node velocities for the surge/swab layer).
pub fn simulate_with(
    study: &Study,
    settings: &SimulationSettings,
    spec: &RunSpec,
    options: RunOptions,
) -> Result<RunResult, SimulationError> {
    let (model, dt) = prepare(study, settings)?;
    run_model_with(&model, settings, spec, dt, &study.name, options)
}

/// One case of the RPM sweep.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct SweepPoint {
    pub rpm: f64,
    pub slips_per_cycle: f64,
    pub axial_slips: usize,
    pub max_bha_axial_velocity_m_s: f64,
    pub max_bha_deceleration_m_s2: f64,
    pub bit_stick_fraction: f64,
    pub max_bit_rpm: f64,
    /// [`RunResult::max_bha_axial_acceleration_m_s2`] [m/s²]
    pub max_bha_axial_acceleration_m_s2: f64,
    /// [`RunResult::max_slip_energy_j`] [J]
    pub max_slip_energy_j: f64,
}

/// `stickslip simulate --sweep-rpm`: slips per heave cycle vs RPM beside eq. 5.30.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct SweepResult {
    pub study: String,
    pub scheme: String,
    pub elements: usize,
    pub time_step_s: f64,
    pub duration_s: f64,
    pub heave_cycles: f64,
    pub sweep: Vec<SweepPoint>,
    /// eq. 5.30 with T1 (mechanics core), `None` when T1 is unbounded
    pub quasi_static_min_rpm_t1: Option<f64>,
    pub quasi_static_min_rpm_t2: Option<f64>,
    /// eq. 5.17 [m]
    pub quasi_static_critical_displacement_m: f64,
    /// lowest swept RPM from which on no axial slip occurred, if any
    pub simulated_min_rpm: Option<f64>,
}

/// Sweep constant top-drive speeds `rpms` [rpm] (in parallel, rayon); `progress` is called
/// once per finished case. The rotation pattern of `spec` is kept (a stop stays a stop),
/// only its speed changes.
pub fn sweep_rpm(
    study: &Study,
    settings: &SimulationSettings,
    spec: &RunSpec,
    rpms: &[f64],
    progress: &(dyn Fn() + Sync),
) -> Result<SweepResult, SimulationError> {
    let (model, dt) = prepare(study, settings)?;
    let mechanics =
        crate::mechanics::analyse(study).map_err(|e| SimulationError::Model(e.to_string()))?;
    let results: Vec<Result<RunResult, SimulationError>> = rpms
        .par_iter()
        .map(|&rpm| {
            let speed = rpm * crate::units::RAD_PER_S_PER_RPM;
            let rotation = match spec.rotation {
                Rotation::Stop { length, phase, .. } if rpm > 0.0 => Rotation::Stop {
                    speed,
                    length,
                    phase,
                },
                _ if rpm > 0.0 => Rotation::Constant { speed },
                _ => Rotation::None,
            };
            let r = run_model(
                &model,
                settings,
                &RunSpec { rotation, ..*spec },
                dt,
                &study.name,
            );
            progress();
            r
        })
        .collect();
    let mut sweep = Vec::with_capacity(rpms.len());
    let mut heave_cycles = 0.0;
    for (r, &rpm) in results.into_iter().zip(rpms) {
        let r = r?;
        heave_cycles = r.heave_cycles;
        sweep.push(SweepPoint {
            rpm,
            slips_per_cycle: r.slips_per_cycle,
            axial_slips: r.axial_slips,
            max_bha_axial_velocity_m_s: r.max_bha_axial_velocity_m_s,
            max_bha_deceleration_m_s2: r.max_bha_deceleration_m_s2,
            bit_stick_fraction: r.bit_stick_fraction,
            max_bit_rpm: r.max_bit_rpm,
            max_bha_axial_acceleration_m_s2: r.max_bha_axial_acceleration_m_s2,
            max_slip_energy_j: r.max_slip_energy_j,
        });
    }
    let mut simulated_min_rpm = None;
    for p in sweep.iter().rev() {
        if p.axial_slips == 0 {
            simulated_min_rpm = Some(p.rpm);
        } else {
            break;
        }
    }
    Ok(SweepResult {
        study: study.name.clone(),
        scheme: SCHEME.to_string(),
        elements: model.len(),
        time_step_s: dt,
        duration_s: spec.duration,
        heave_cycles,
        sweep,
        quasi_static_min_rpm_t1: mechanics.windows.t1.min_rpm,
        quasi_static_min_rpm_t2: mechanics.windows.t2.min_rpm,
        quasi_static_critical_displacement_m: mechanics.critical_displacement_m,
        simulated_min_rpm,
    })
}

/// Statistics over many irregular-sea connections (`--connections N`).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct ConnectionsResult {
    pub study: String,
    pub scheme: String,
    pub elements: usize,
    pub time_step_s: f64,
    pub connections: usize,
    pub first_seed: u64,
    pub heave_cycles: f64,
    pub axial_slips: usize,
    pub slips_per_cycle: f64,
    /// share of connections with at least one axial slip
    pub connections_with_slip: f64,
    pub max_bha_axial_velocity_m_s: f64,
    /// median over connections of each one's largest BHA speed [m/s]
    pub median_max_bha_axial_velocity_m_s: f64,
    pub bit_stick_fraction: f64,
    pub max_bit_rpm: f64,
    /// largest [`RunResult::max_bha_axial_acceleration_m_s2`] of the connections [m/s²]
    pub max_bha_axial_acceleration_m_s2: f64,
    /// largest [`RunResult::max_slip_energy_j`] of the connections [J]
    pub max_slip_energy_j: f64,
}

/// Run `count` connections with seeds `seed`, `seed + 1`, … in parallel (rayon).
pub fn connections(
    study: &Study,
    settings: &SimulationSettings,
    spec: &RunSpec,
    count: usize,
    progress: &(dyn Fn() + Sync),
) -> Result<ConnectionsResult, SimulationError> {
    let Sea::Jonswap(sea) = spec.sea else {
        return Err(SimulationError::NeedsIrregularSea);
    };
    if count == 0 {
        return Err(SimulationError::NoConnections);
    }
    let (model, dt) = prepare(study, settings)?;
    let runs: Vec<Result<RunResult, SimulationError>> = (0..count)
        .into_par_iter()
        .map(|k| {
            let sea_k = Jonswap {
                seed: sea.seed.wrapping_add(k as u64),
                ..sea
            };
            let r = run_model(
                &model,
                settings,
                &RunSpec {
                    sea: Sea::Jonswap(sea_k),
                    ..*spec
                },
                dt,
                &study.name,
            );
            progress();
            r
        })
        .collect();
    let runs: Vec<RunResult> = runs.into_iter().collect::<Result<_, _>>()?;
    let cycles: f64 = runs.iter().map(|r| r.heave_cycles).sum();
    let slips: usize = runs.iter().map(|r| r.axial_slips).sum();
    let mut maxima: Vec<f64> = runs.iter().map(|r| r.max_bha_axial_velocity_m_s).collect();
    maxima.sort_by(f64::total_cmp);
    let median = if maxima.len() % 2 == 1 {
        maxima[maxima.len() / 2]
    } else {
        0.5 * (maxima[maxima.len() / 2 - 1] + maxima[maxima.len() / 2])
    };
    Ok(ConnectionsResult {
        study: study.name.clone(),
        scheme: SCHEME.to_string(),
        elements: model.len(),
        time_step_s: dt,
        connections: count,
        first_seed: sea.seed,
        heave_cycles: cycles,
        axial_slips: slips,
        slips_per_cycle: if cycles > 0.0 {
            slips as f64 / cycles
        } else {
            0.0
        },
        connections_with_slip: runs.iter().filter(|r| r.axial_slips > 0).count() as f64
            / count as f64,
        max_bha_axial_velocity_m_s: maxima.last().copied().unwrap_or(0.0),
        median_max_bha_axial_velocity_m_s: median,
        bit_stick_fraction: runs.iter().map(|r| r.bit_stick_fraction).sum::<f64>() / count as f64,
        max_bit_rpm: runs.iter().map(|r| r.max_bit_rpm).fold(0.0, f64::max),
        max_bha_axial_acceleration_m_s2: runs
            .iter()
            .map(|r| r.max_bha_axial_acceleration_m_s2)
            .fold(0.0, f64::max),
        max_slip_energy_j: runs.iter().map(|r| r.max_slip_energy_j).fold(0.0, f64::max),
    })
}
