//! One connection in the time domain: the run loop around the [`Integrator`], its start
//! state, the slip detector, the self-checks and the result types.

use serde::{Deserialize, Serialize};

use super::friction::FrictionLaw;
use super::integrator::{EnergyLedger, Integrator};
use super::lumped::LumpedString;
use super::sea::{Heave, HeaveSteps};
use super::{
    bha_speed_bound, damping_rate, friction_law, Divergence, Loss, NonFiniteQuantity, Rotation,
    RunSpec, Sea, SimulationError, SimulationSettings, StopPhase, TrappedTorque,
    ACCELERATION_WINDOW_S, ELASTIC_STRAIN_LIMIT, ENERGY_TOLERANCE, SCHEME, SPEED_BOUND_FACTOR,
};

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
    /// where the energy went ([`super::integrator`] module docs)
    pub energy: EnergyBalance,
    /// measured depth of the node the rotation was applied at [m]; `None`: the top
    #[serde(default)]
    pub drive_md_m: Option<f64>,
    /// the start state without rotation ([`TrappedTorque`])
    #[serde(default)]
    pub trapped_torque: TrappedTorque,
    /// the largest |torque| of each string section over the counted part of the run (after
    /// `settle_s`), the maximum at every step over the section's elements and its top
    /// connection (the mean of the elements above and below the node there) [N·m]; the
    /// string above a downhole drive carries its reaction torque. From the bit upward, as
    /// the study lists the sections.
    #[serde(default)]
    pub max_torque_by_section: Vec<SectionTorque>,
    /// axial velocity of every node at every sample, when asked for ([`RunOptions`])
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub node_velocities: Option<NodeVelocities>,
    #[serde(skip)]
    pub series: TimeSeries,
}

/// The largest |torque| one string section carried over a run.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct SectionTorque {
    /// the section's name in the study
    pub name: String,
    /// [N·m]
    pub max_torque_nm: f64,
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
            let mut samples = HeaveSteps::starting_at(heave, earliest - 2.0 * dt, dt);
            let (mut y0, mut y1) = (samples.next_value(), samples.next_value());
            while t < duration {
                let y2 = samples.next_value();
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

/// The free node a rotation applied at measured depth `md` [m] turns: the node nearest
/// that depth, or `None` when the top (MD 0, in the slips) is nearer.
pub fn drive_node(model: &LumpedString, md: f64) -> Option<usize> {
    let mut best: Option<usize> = None;
    let mut distance = md.abs();
    for (i, &node) in model.node_md.iter().enumerate() {
        if (node - md).abs() < distance {
            distance = (node - md).abs();
            best = Some(i);
        }
    }
    best
}

/// The torque of each element of a string turning steadily at `speed` [rad/s] (or, with
/// `speed` 0, at rest after turning) off bottom, from the bit up to the first torsionally
/// free node `start`: each element carries the wall friction μ·N·r of every node below it,
/// μ = μ(ω·r) while turning and μ_k at rest, and while turning the mass-proportional damping
/// c_t·I·ω of those nodes [N·m]. Elements above `start` carry none.
fn steady_torques(
    model: &LumpedString,
    law: &FrictionLaw,
    speed: f64,
    torsional_damping: f64,
    start: usize,
) -> Vec<f64> {
    let n = model.len();
    let mut torques = vec![0.0; n];
    let mut torque = 0.0;
    for i in (start..n).rev() {
        let r = model.contact_radius[i];
        let mu = if speed > 0.0 {
            law.sliding(speed * r)
        } else {
            law.kinetic_friction
        };
        torque += mu * r * model.normal_force[i] + torsional_damping * model.inertia[i] * speed;
        torques[i] = torque;
    }
    torques
}

/// [`super::run_model`] with `options`. The run checks itself as it goes and stops with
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
///
/// The start state: axially at rest at the top's position; with rotation, every node
/// below the drive turning at its speed and twisted by the steady off-bottom torque
/// ([`steady_torques`]); without rotation untwisted ([`TrappedTorque::Released`]) or
/// twisted by the kinetic friction torque at rest ([`TrappedTorque::Kept`]).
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
    if let Some(md) = spec.drive_md {
        if !(md.is_finite() && md >= 0.0 && md <= model.length * (1.0 + 1e-12)) {
            return Err(SimulationError::DriveDepth {
                md,
                length: model.length,
            });
        }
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
    let drive = spec.drive_md.and_then(|md| drive_node(model, md));
    sim.set_drive(drive);
    let start = drive.map_or(0, |d| d + 1);
    // start: at rest axially at the top's position; rotating steadily below the drive when
    // it turns, or at rest with the torque kept
    let mut heave_steps = HeaveSteps::new(&heave, dt);
    let mut y = heave_steps.next_value();
    let u0 = -y;
    sim.u.iter_mut().for_each(|u| *u = u0);
    if speed > 0.0 || spec.trapped_torque == TrappedTorque::Kept {
        let torques = steady_torques(model, &law, speed, torsional_damping, start);
        let mut phi = 0.0;
        let below = torques[start..n]
            .iter()
            .zip(&model.torsional_stiffness[start..n]);
        for ((q, k), (p, w)) in
            below.zip(sim.phi[start..n].iter_mut().zip(&mut sim.omega[start..n]))
        {
            phi -= q / k;
            *p = phi;
            *w = speed;
        }
    }
    if let Some(d) = drive {
        sim.omega[d] = speed;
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
    let mut last_heave = y;
    // self-checks
    let mut stored_start = 0.0;
    let mut rig_speed: f64 = 0.0;
    let mut max_strain: f64 = 0.0;
    let mut speed_bound = settings.slip_velocity;
    // windowed BHA acceleration: the bit velocity of the last `window` steps
    let window = ((ACCELERATION_WINDOW_S / dt).round() as usize).max(1);
    let mut history = vec![0.0f64; window];
    let mut max_acceleration: f64 = 0.0;
    let mut tracking_torque = false;
    for k in 0..steps {
        let t = k as f64 * dt;
        // the heave at the end of this step
        let y_next = heave_steps.next_value();
        if t >= settle && last_heave < 0.0 && y >= 0.0 {
            up_crossings += 1;
        }
        rig_speed = rig_speed.max((y - last_heave).abs() / dt);
        last_heave = y;
        let top_phi = top.angle(t);
        sim.drive_speed = top.speed_at(t);
        if !tracking_torque && t >= settle {
            sim.track_torque(true);
            tracking_torque = true;
        }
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
                    let now = axial_strain_energy(&sim, -y_next);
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
                    axial_strain_energy(&sim, -y_next)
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
                nv.velocity_m_s[0].push((y - y_next) / dt);
                for (column, v) in nv.velocity_m_s[1..].iter_mut().zip(&sim.v) {
                    column.push(*v);
                }
            }
        }
        y = y_next;
    }
    let t_end = steps as f64 * dt;
    let top_end = -y;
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
    let mut max_torque_by_section: Vec<SectionTorque> = model
        .section_names
        .iter()
        .map(|name| SectionTorque {
            name: name.clone(),
            max_torque_nm: 0.0,
        })
        .collect();
    if let Some(peak) = sim.peak_torque() {
        for (p, &(lowest, highest)) in peak.elements.iter().zip(&model.element_sections) {
            for section in lowest..=highest {
                if let Some(s) = max_torque_by_section.get_mut(section) {
                    s.max_torque_nm = s.max_torque_nm.max(*p);
                }
            }
        }
        // at a section's top connection: the node there (the mean of the elements above
        // and below it)
        for (s, node) in max_torque_by_section
            .iter_mut()
            .zip(&model.section_top_node)
        {
            if let Some(p) = node.and_then(|j| peak.nodes.get(j)) {
                s.max_torque_nm = s.max_torque_nm.max(*p);
            }
        }
    }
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
        drive_md_m: drive.map(|d| model.node_md[d]),
        trapped_torque: spec.trapped_torque,
        max_torque_by_section,
        node_velocities,
        series,
    })
}
