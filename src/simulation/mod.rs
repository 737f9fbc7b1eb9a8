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
pub mod lumped;
pub mod sea;

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

pub use crate::domain::simulation::{
    Jonswap, NormalForceCase, Rotation, RunSpec, Sea, SimulationSettings, StopPhase,
};
use friction::FrictionLaw;
use integrator::{EnergyLedger, Integrator};
use lumped::{LumpedString, ModelError};
use sea::Heave;

use crate::domain::Study;

/// Name of the integration scheme, as printed in the output.
pub const SCHEME: &str = "symplectic Euler (leapfrog), implicit mass-proportional damping, Karnopp stick / implicit slide friction";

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

/// One axial slip of the BHA: motion after at least `min_stick_time` at rest that reaches
/// `slip_velocity`.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct SlipEvent {
    /// [s]
    pub start_s: f64,
    /// [s]
    pub end_s: f64,
    /// axial travel of the BHA during the slip, positive up [m]
    pub size_m: f64,
    /// largest axial speed, signed (positive up) [m/s]
    pub peak_velocity_m_s: f64,
    /// largest deceleration while slipping [m/s²]
    pub peak_deceleration_m_s2: f64,
    /// elastic energy the slip released: the largest fall of the string's axial strain
    /// energy ½·Σ k·Δu² (about its static state) during the slip, from a peak to a later
    /// minimum [J]. It is what drives the BHA, and leaves as kinetic energy, friction heat
    /// and waves. For a mass m on a spring k with friction μ_s·N / μ_k·N dragged at speed V
    /// it is 2·μ_k·N·√(A² + (V/ω)²), A = (μ_s − μ_k)·N/k, ω = √(k/m).
    pub slip_energy_j: f64,
}

/// Time series sampled every `output_interval`.
#[derive(Clone, Debug, Default, Serialize, Deserialize, PartialEq)]
pub struct TimeSeries {
    pub time_s: Vec<f64>,
    /// rig heave Y, positive up [m]
    pub heave_m: Vec<f64>,
    /// top rotation [rev]
    pub top_rotation_rev: Vec<f64>,
    /// top speed [rpm]
    pub top_rpm: Vec<f64>,
    /// BHA axial position relative to its start, positive up [m]
    pub bha_position_m: Vec<f64>,
    /// positive up [m/s]
    pub bha_velocity_m_s: Vec<f64>,
    pub bit_rpm: Vec<f64>,
    /// torque of the top element [N·m]
    pub surface_torque_nm: Vec<f64>,
    /// force on the slips: static hanging tension + the top spring's change [N]
    pub top_force_n: Vec<f64>,
}

/// Result of one run (`stickslip simulate`). Key names are stable: the report reads them.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct RunResult {
    pub study: String,
    pub scheme: String,
    pub elements: usize,
    /// longest element [m]
    pub element_length_m: f64,
    pub time_step_s: f64,
    pub stability_limit_s: f64,
    pub axial_wave_speed_m_s: f64,
    pub torsional_wave_speed_m_s: f64,
    pub steps: u64,
    pub duration_s: f64,
    /// start-up left out of the statistics (first heave period, at most a quarter of the run) [s]
    pub settle_s: f64,
    pub rotation: Rotation,
    pub sea: Sea,
    pub friction: FrictionLaw,
    /// Σ N of the lumped contact [N]
    pub total_normal_force_n: f64,
    pub surface_rpm: f64,
    pub heave_cycles: f64,
    pub axial_slips: usize,
    pub slips_per_cycle: f64,
    pub max_bha_axial_velocity_m_s: f64,
    pub max_bha_deceleration_m_s2: f64,
    /// share of the run with the bit turning slower than 1 % of the surface speed (0.1 rpm
    /// without rotation)
    pub bit_stick_fraction: f64,
    pub max_bit_rpm: f64,
    /// max bit rpm over surface rpm (Cayeux et al. report up to 2.5, thesis section 3.2.1)
    pub max_bit_rpm_ratio: Option<f64>,
    /// start and end of the rotation stop [s]
    pub stop_window_s: Option<(f64, f64)>,
    pub slip_events: Vec<SlipEvent>,
    /// largest BHA axial acceleration, the velocity change over [`ACCELERATION_WINDOW_S`]
    /// (after the start-up) [m/s²]
    pub max_bha_axial_acceleration_m_s2: f64,
    /// largest `slip_energy_j` of the counted slips, 0 without one [J]
    pub max_slip_energy_j: f64,
    /// largest axial strain of any element over the run (about the static state) [-]
    pub max_axial_strain: f64,
    /// the BHA speed bound at the end of the run ([`bha_speed_bound`] with
    /// [`SPEED_BOUND_FACTOR`]) [m/s]
    pub bha_speed_bound_m_s: f64,
    /// where the energy went ([`integrator`] module docs)
    pub energy: EnergyBalance,
    /// axial velocity of every node at every sample, when asked for ([`RunOptions`])
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub node_velocities: Option<NodeVelocities>,
    #[serde(skip)]
    pub series: TimeSeries,
}

/// The energy balance of one run, of the motion about the static hanging state [J]:
/// `heave_work_j + top_drive_work_j = stored_end_j − stored_start_j + friction_loss_j +
/// damping_loss_j + residual_j`, with the residual at round-off ([`ENERGY_TOLERANCE`]).
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize, PartialEq)]
pub struct EnergyBalance {
    /// work of the slips on the string as the rig heaves [J]
    pub heave_work_j: f64,
    /// work of the top drive's torque [J]
    pub top_drive_work_j: f64,
    /// the scheme's stored (kinetic + strain) energy at the start [J]
    pub stored_start_j: f64,
    /// … and at the end [J]
    pub stored_end_j: f64,
    /// energy dissipated by the wall friction [J]
    pub friction_loss_j: f64,
    /// energy dissipated by the damping [J]
    pub damping_loss_j: f64,
    /// work in − (stored change + losses) [J]
    pub residual_j: f64,
}

impl EnergyBalance {
    fn new(stored_start: f64, stored_end: f64, ledger: &EnergyLedger) -> Self {
        EnergyBalance {
            heave_work_j: ledger.heave_work,
            top_drive_work_j: ledger.rotary_work,
            stored_start_j: stored_start,
            stored_end_j: stored_end,
            friction_loss_j: ledger.friction_loss,
            damping_loss_j: ledger.damping_loss,
            residual_j: ledger.net_input() - (stored_end - stored_start),
        }
    }
}

/// Axial velocities of the string over a run, for the surge/swab layer's annulus model: SI,
/// sampled at the output interval like [`TimeSeries`].
#[derive(Clone, Debug, Default, Serialize, Deserialize, PartialEq)]
pub struct NodeVelocities {
    /// measured depth of each node, the top (in the slips, MD 0) first, the bit last [m]
    pub node_md_m: Vec<f64>,
    /// sample times [s]
    pub time_s: Vec<f64>,
    /// `velocity_m_s[node][sample]`: axial velocity, positive down the hole (into the well,
    /// the direction that surges), over the step that starts at the sample time [m/s]
    pub velocity_m_s: Vec<Vec<f64>>,
}

/// What a run records beyond the ordinary result.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RunOptions {
    /// record [`NodeVelocities`] (nodes × samples; about 10 MB for the base case's 120 s)
    pub node_velocities: bool,
}

/// Top rotation schedule.
#[derive(Clone, Copy, Debug)]
struct TopRotation {
    speed: f64,
    stop: Option<(f64, f64)>,
}

impl TopRotation {
    fn angle(&self, t: f64) -> f64 {
        let stopped = match self.stop {
            Some((a, b)) => (t.min(b) - a).max(0.0),
            None => 0.0,
        };
        self.speed * (t - stopped)
    }
    fn speed_at(&self, t: f64) -> f64 {
        match self.stop {
            Some((a, b)) if t >= a && t < b => 0.0,
            _ => self.speed,
        }
    }
}

/// Where the stop goes: centred on the first occurrence of `phase` at least half a stop
/// after the first heave period (the start-up left out of the statistics), so the whole stop
/// is counted; [start, end] [s].
fn schedule_stop(
    heave: &Heave,
    phase: StopPhase,
    length: f64,
    duration: f64,
) -> Result<(f64, f64), SimulationError> {
    use std::f64::consts::PI;
    let earliest = heave.period() + 0.5 * length;
    let centre = match heave {
        Heave::Regular(w) => {
            let omega = w.angular_frequency();
            // phase(t) = ωt + π/2 ≡ θ (mod 2π)
            let base = phase.angle() - 0.5 * PI;
            let k = ((omega * earliest - base) / (2.0 * PI)).ceil();
            Some((base + 2.0 * PI * k) / omega)
        }
        Heave::Irregular { .. } => {
            let dt = 0.01;
            let mut t = earliest;
            let mut found = None;
            let (mut y0, mut y1) = (heave.displacement(t - 2.0 * dt), heave.displacement(t - dt));
            while t < duration {
                let y2 = heave.displacement(t);
                let hit = match phase {
                    StopPhase::MeanSeaLevel => y1 < 0.0 && y2 >= 0.0,
                    StopPhase::MeanSeaLevelDown => y1 > 0.0 && y2 <= 0.0,
                    StopPhase::Crest => y1 > y0 && y1 >= y2 && y1 > 0.0,
                    StopPhase::Trough => y1 < y0 && y1 <= y2 && y1 < 0.0,
                };
                if hit {
                    found = Some(t - dt);
                    break;
                }
                (y0, y1) = (y1, y2);
                t += dt;
            }
            found
        }
    };
    match centre {
        Some(tc) if tc + 0.5 * length <= duration => Ok((tc - 0.5 * length, tc + 0.5 * length)),
        _ => Err(SimulationError::StopOutsideRun {
            length,
            phase,
            earliest,
            duration,
        }),
    }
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
fn damping_rate(ratio: f64, wave_speed: f64, length: f64) -> f64 {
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

/// Axial strain energy ½·Σ k·Δu² [J] of the string with the top at `top_u` [m].
fn axial_strain_energy(sim: &Integrator<'_>, top_u: f64) -> f64 {
    let m = sim.model;
    let mut above = top_u;
    let mut e = 0.0;
    for (u, k) in sim.u.iter().zip(&m.axial_stiffness) {
        e += 0.5 * k * (u - above).powi(2);
        above = *u;
    }
    e
}

/// Follow a slip's axial strain energy `energy` [J]: `peak` is its largest value so far,
/// `slip_energy_j` its largest fall from a peak.
fn fall(event: &mut SlipEvent, peak: &mut f64, energy: f64) {
    *peak = peak.max(energy);
    event.slip_energy_j = event.slip_energy_j.max(*peak - energy);
}

/// Largest |Δu/Δl| over the elements with the top at `top_u` [m], and the measured depth
/// of that element's lower end [m].
fn largest_strain(sim: &Integrator<'_>, top_u: f64, inverse_length: &[f64]) -> (f64, f64) {
    let mut above = top_u;
    let (mut worst, mut at) = (0.0f64, 0usize);
    for (i, (u, inv)) in sim.u.iter().zip(inverse_length).enumerate() {
        let strain = ((u - above) * inv).abs();
        // a NaN strain is taken, so that it is reported
        if strain > worst || strain.is_nan() {
            worst = strain;
            at = i;
            if strain.is_nan() {
                break;
            }
        }
        above = *u;
    }
    (worst, sim.model.node_md.get(at).copied().unwrap_or(0.0))
}

/// Check the energy ledger at `t` [s]: `stored` Eₙ, `stored_start` E₀ (module docs of
/// [`integrator`], tolerance [`ENERGY_TOLERANCE`]).
fn check_energy(
    stored: f64,
    stored_start: f64,
    ledger: &EnergyLedger,
    t: f64,
) -> Result<(), SimulationError> {
    let residual = stored - stored_start - ledger.net_input();
    let throughput = stored.abs() + stored_start.abs() + ledger.throughput();
    if !(residual.is_finite() && throughput.is_finite()) {
        return Err(Divergence::NonFinite {
            quantity: NonFiniteQuantity::Energy,
        }
        .at(t));
    }
    let allowed = ENERGY_TOLERANCE * throughput;
    for (loss, energy) in [
        (Loss::Friction, ledger.friction_loss),
        (Loss::Damping, ledger.damping_loss),
    ] {
        if energy < -allowed {
            return Err(Divergence::NegativeLoss {
                loss,
                energy_j: energy,
                throughput_j: throughput,
            }
            .at(t));
        }
    }
    if residual.abs() > allowed {
        return Err(Divergence::EnergyBalance {
            residual_j: residual,
            throughput_j: throughput,
        }
        .at(t));
    }
    Ok(())
}

/// [`run_model`] with `options`. The run checks itself as it goes and stops with
/// [`SimulationError::Diverged`] when
///
/// * the time step is above the model's stability limit (before the first step);
/// * the BHA velocity (every step) or the stored energy or a strain (every output sample
///   and at the end) is not finite;
/// * the energy ledger does not close or a loss turns into a source ([`ENERGY_TOLERANCE`],
///   every output sample and at the end);
/// * an element's strain exceeds [`ELASTIC_STRAIN_LIMIT`] (every output sample);
/// * the BHA moves faster than [`bha_speed_bound`] × [`SPEED_BOUND_FACTOR`] with the peak rig
///   speed so far and the largest strain so far (every step; the strain of the top element
///   every step, of all elements every output sample), and never below `slip_velocity`.
pub fn run_model_with(
    model: &LumpedString,
    settings: &SimulationSettings,
    spec: &RunSpec,
    dt: f64,
    study_name: &str,
    options: RunOptions,
) -> Result<RunResult, SimulationError> {
    let limit = model.stability_limit();
    if !(dt > 0.0 && dt <= limit) {
        return Err(Divergence::TimeStep {
            time_step_s: dt,
            limit_s: limit,
        }
        .at(0.0));
    }
    let heave = Heave::new(&spec.sea, &settings.rao);
    let law = friction_law(settings);
    let speed = spec.rotation.speed();
    let stop = match spec.rotation {
        Rotation::Stop { length, phase, .. } => {
            Some(schedule_stop(&heave, phase, length, spec.duration)?)
        }
        _ => None,
    };
    let top = TopRotation { speed, stop };
    let axial_damping = damping_rate(
        settings.axial_damping_ratio,
        model.axial_wave_speed,
        model.length,
    );
    let torsional_damping = damping_rate(
        settings.torsional_damping_ratio,
        model.torsional_wave_speed,
        model.length,
    );
    let mut sim = Integrator::new(model, law, dt, axial_damping, torsional_damping);
    let n = model.len();
    // start: at rest axially at the top's position; rotating steadily when the top turns
    let u0 = -heave.displacement(0.0);
    sim.u.iter_mut().for_each(|u| *u = u0);
    if speed > 0.0 {
        let mut torque = 0.0;
        let mut torques = vec![0.0; n];
        for i in (0..n).rev() {
            let r = model.contact_radius[i];
            torque += law.sliding(speed * r) * r * model.normal_force[i]
                + torsional_damping * model.inertia[i] * speed;
            torques[i] = torque;
        }
        let mut phi = 0.0;
        for ((angle, torque), stiffness) in sim
            .phi
            .iter_mut()
            .zip(&torques)
            .zip(&model.torsional_stiffness)
        {
            phi -= torque / stiffness;
            *angle = phi;
        }
        sim.omega.iter_mut().for_each(|w| *w = speed);
    }

    let steps = (spec.duration / dt).ceil() as u64;
    let record_every = ((settings.output_interval / dt).round() as u64).max(1);
    let mut series = TimeSeries::default();
    let bit = n - 1;
    let bit_u0 = sim.u[bit];
    // 1/Δl per element, for the strains
    let inverse_length: Vec<f64> = model
        .node_md
        .iter()
        .scan(0.0, |above, &md| {
            let l = md - *above;
            *above = md;
            Some(1.0 / l)
        })
        .collect();
    let top_compliance = 1.0 / (model.axial_stiffness[0] / inverse_length[0]);
    let mut node_velocities = options.node_velocities.then(|| NodeVelocities {
        node_md_m: std::iter::once(0.0)
            .chain(model.node_md.iter().copied())
            .collect(),
        time_s: Vec::new(),
        velocity_m_s: vec![Vec::new(); n + 1],
    });
    let stick_threshold = if speed > 0.0 {
        0.01 * speed
    } else {
        0.1 * crate::units::RAD_PER_S_PER_RPM
    };
    let mut stick_steps = 0u64;
    let mut max_bit_omega: f64 = 0.0;
    let mut max_velocity: f64 = 0.0;
    let mut events = Vec::new();
    // slip detector state
    let mut rest_since: Option<f64> = Some(0.0);
    // the open motion, whether it followed at least `min_stick_time` at rest, and the peak
    // of its axial strain energy so far (its fall from the peak is in `slip_energy_j`)
    let mut open: Option<(SlipEvent, bool, f64)> = None;
    let mut up_crossings = 0usize;
    // statistics leave out the start-up: the first heave period (at most a quarter of the run)
    let settle = heave.period().min(0.25 * spec.duration);
    let mut counted_steps = 0u64;
    let mut last_heave = heave.displacement(0.0);
    // self-checks
    let mut stored_start = 0.0;
    let mut rig_speed: f64 = 0.0;
    let mut max_strain: f64 = 0.0;
    let mut speed_bound = settings.slip_velocity;
    // windowed BHA acceleration: the bit velocity of the last `window` steps
    let window = ((ACCELERATION_WINDOW_S / dt).round() as usize).max(1);
    let mut history = vec![0.0f64; window];
    let mut max_acceleration: f64 = 0.0;
    for k in 0..steps {
        let t = k as f64 * dt;
        let y = if k == 0 {
            last_heave
        } else {
            heave.displacement(t)
        };
        if t >= settle && last_heave < 0.0 && y >= 0.0 {
            up_crossings += 1;
        }
        rig_speed = rig_speed.max((y - last_heave).abs() / dt);
        last_heave = y;
        let top_phi = top.angle(t);
        let sample = k % record_every == 0;
        if sample {
            let (strain, md) = largest_strain(&sim, -y, &inverse_length);
            if !strain.is_finite() {
                return Err(Divergence::NonFinite {
                    quantity: NonFiniteQuantity::Strain,
                }
                .at(t));
            }
            if strain > ELASTIC_STRAIN_LIMIT {
                return Err(Divergence::Strain {
                    strain,
                    limit: ELASTIC_STRAIN_LIMIT,
                    md_m: md,
                }
                .at(t));
            }
            max_strain = max_strain.max(strain);
        }
        let slipping = matches!(open, Some((_, true, _)));
        let v_before = sim.v[bit];
        let stored = sim.step(-y, top_phi, sample || slipping);
        if k == 0 {
            stored_start = stored;
        }
        if sample {
            check_energy(stored, stored_start, &sim.ledger, t)?;
        }
        if let Some((e, true, peak)) = open.as_mut() {
            fall(e, peak, sim.axial_strain_energy);
        }
        max_strain = max_strain.max((sim.top_tension * top_compliance).abs());
        speed_bound = speed_bound.max(bha_speed_bound(
            rig_speed,
            model.axial_wave_speed,
            max_strain,
            SPEED_BOUND_FACTOR,
        ));
        let t_new = t + dt;
        let v = -sim.v[bit];
        if !v.is_finite() {
            return Err(Divergence::NonFinite {
                quantity: NonFiniteQuantity::BhaVelocity,
            }
            .at(t_new));
        }
        let speed_bha = v.abs();
        if speed_bha > speed_bound {
            return Err(Divergence::BhaSpeed {
                speed_m_s: speed_bha,
                bound_m_s: speed_bound,
            }
            .at(t_new));
        }
        let counted = t_new > settle;
        let accel = (-(sim.v[bit]) + v_before) / dt;
        let deceleration = if v_before != 0.0 {
            accel * v_before.signum()
        } else {
            0.0
        };
        let slot = (k as usize) % window;
        if counted && k as usize >= window {
            max_acceleration =
                max_acceleration.max((v - history[slot]).abs() / (window as f64 * dt));
        }
        history[slot] = v;
        let w_bit = sim.omega[bit].abs();
        if counted {
            counted_steps += 1;
            max_velocity = max_velocity.max(speed_bha);
            max_bit_omega = max_bit_omega.max(w_bit);
            if w_bit < stick_threshold {
                stick_steps += 1;
            }
        }
        // slip events
        if speed_bha < settings.rest_velocity {
            if let Some((mut e, rested, mut peak)) = open.take() {
                e.end_s = t_new;
                e.size_m = -(sim.u[bit] - bit_u0) - e.size_m;
                if rested {
                    let now = axial_strain_energy(&sim, -heave.displacement(t_new));
                    fall(&mut e, &mut peak, now);
                    events.push(e);
                }
            }
            if rest_since.is_none() {
                rest_since = Some(t_new);
            }
        } else {
            if open.is_none() {
                let rested = rest_since
                    .map(|s| t_new - s >= settings.min_stick_time)
                    .unwrap_or(false);
                let position = -(sim.u[bit] - bit_u0);
                // the strain energy at the slip's start: its first peak
                let start_energy = if rested {
                    axial_strain_energy(&sim, -heave.displacement(t_new))
                } else {
                    0.0
                };
                open = Some((
                    SlipEvent {
                        start_s: t,
                        end_s: t_new,
                        size_m: position,
                        peak_velocity_m_s: 0.0,
                        peak_deceleration_m_s2: 0.0,
                        slip_energy_j: 0.0,
                    },
                    rested,
                    start_energy,
                ));
                rest_since = None;
            }
            if let Some((e, _, _)) = open.as_mut() {
                if speed_bha > e.peak_velocity_m_s.abs() {
                    e.peak_velocity_m_s = v;
                }
                e.peak_deceleration_m_s2 = e.peak_deceleration_m_s2.max(deceleration);
            }
        }
        if sample {
            series.time_s.push(t);
            series.heave_m.push(y);
            series
                .top_rotation_rev
                .push(top_phi / (2.0 * std::f64::consts::PI));
            series
                .top_rpm
                .push(top.speed_at(t) * 60.0 / (2.0 * std::f64::consts::PI));
            series.bha_position_m.push(-(sim.u[bit] - bit_u0));
            series.bha_velocity_m_s.push(v);
            series
                .bit_rpm
                .push(sim.omega[bit] * 60.0 / (2.0 * std::f64::consts::PI));
            series.surface_torque_nm.push(sim.top_torque);
            series
                .top_force_n
                .push(model.static_top_tension + sim.top_tension);
            if let Some(nv) = node_velocities.as_mut() {
                nv.time_s.push(t);
                nv.velocity_m_s[0].push((y - heave.displacement(t_new)) / dt);
                for (column, v) in nv.velocity_m_s[1..].iter_mut().zip(&sim.v) {
                    column.push(*v);
                }
            }
        }
    }
    let t_end = steps as f64 * dt;
    let top_end = -heave.displacement(t_end);
    if let Some((mut e, rested, mut peak)) = open.take() {
        e.end_s = t_end;
        e.size_m = -(sim.u[bit] - bit_u0) - e.size_m;
        if rested {
            let now = axial_strain_energy(&sim, top_end);
            fall(&mut e, &mut peak, now);
            events.push(e);
        }
    }
    let (stored_end, ledger) = sim.balance(top_end, top.angle(t_end));
    check_energy(stored_end, stored_start, &ledger, t_end)?;
    let (strain, md) = largest_strain(&sim, top_end, &inverse_length);
    if !strain.is_finite() {
        return Err(Divergence::NonFinite {
            quantity: NonFiniteQuantity::Strain,
        }
        .at(t_end));
    }
    if strain > ELASTIC_STRAIN_LIMIT {
        return Err(Divergence::Strain {
            strain,
            limit: ELASTIC_STRAIN_LIMIT,
            md_m: md,
        }
        .at(t_end));
    }
    max_strain = max_strain.max(strain);
    // a motion counts as a slip once it reaches slip_velocity
    events.retain(|e| e.peak_velocity_m_s.abs() >= settings.slip_velocity && e.start_s >= settle);
    let max_deceleration = events
        .iter()
        .map(|e| e.peak_deceleration_m_s2)
        .fold(0.0, f64::max);
    let max_slip_energy = events.iter().map(|e| e.slip_energy_j).fold(0.0, f64::max);
    let heave_cycles = match heave {
        Heave::Regular(w) => (spec.duration - settle) / w.period,
        Heave::Irregular { .. } => up_crossings as f64,
    };
    let rpm = |w: f64| w * 60.0 / (2.0 * std::f64::consts::PI);
    let axial_slips = events.len();
    Ok(RunResult {
        study: study_name.to_string(),
        scheme: SCHEME.to_string(),
        elements: n,
        element_length_m: inverse_length.iter().map(|x| 1.0 / x).fold(0.0, f64::max),
        time_step_s: dt,
        stability_limit_s: limit,
        axial_wave_speed_m_s: model.axial_wave_speed,
        torsional_wave_speed_m_s: model.torsional_wave_speed,
        steps,
        duration_s: spec.duration,
        settle_s: settle,
        rotation: spec.rotation,
        sea: spec.sea,
        friction: law,
        total_normal_force_n: model.total_normal_force(),
        surface_rpm: rpm(speed),
        heave_cycles,
        axial_slips,
        slips_per_cycle: if heave_cycles > 0.0 {
            axial_slips as f64 / heave_cycles
        } else {
            0.0
        },
        max_bha_axial_velocity_m_s: max_velocity,
        max_bha_deceleration_m_s2: max_deceleration,
        bit_stick_fraction: stick_steps as f64 / counted_steps.max(1) as f64,
        max_bit_rpm: rpm(max_bit_omega),
        max_bit_rpm_ratio: if speed > 0.0 {
            Some(max_bit_omega / speed)
        } else {
            None
        },
        stop_window_s: stop,
        slip_events: events,
        max_bha_axial_acceleration_m_s2: max_acceleration,
        max_slip_energy_j: max_slip_energy,
        max_axial_strain: max_strain,
        bha_speed_bound_m_s: speed_bound,
        energy: EnergyBalance::new(stored_start, stored_end, &ledger),
        node_velocities,
        series,
    })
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
