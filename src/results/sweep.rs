//! The report's RPM sweep: each concept's rotation pattern through the time-domain
//! simulator (`crate::simulation`, the engine of `stickslip simulate --sweep-rpm`) over a
//! ladder of top-drive speeds, beside the quasi-static minimum RPM of eq. 5.30.
//!
//! Resolution, chosen for cost (the whole report has a 1.5 s budget in release on 2 cores):
//!
//! * elements of [`SWEEP_ELEMENT_LENGTH`] or the shortest section if that is shorter (or the
//!   study's own length when that is coarser): the shortest element sets the time step. For the
//!   base case (the 91.44 m collars as one element, 60 elements, 16.3 ms) the slips per cycle
//!   are those of the 10 m elements of the time-domain check and the largest BHA speed is within
//!   0.2 % of it (measured with continuous rotation at 20–220 rpm), at about 1/40 of the cost;
//! * three heave periods per case (the first one is start-up and not counted), as the check;
//! * speeds every [`RPM_STEP`] rpm from 0 to at least [`MIN_TOP_RPM`] (1.25 × the eq. 5.30
//!   speeds, at most [`MAX_TOP_RPM`]), plus the exact eq. 5.30 speeds, then the speed at which slipping stops is bisected down to [`RESOLUTION_RPM`].

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use super::{PatternGroup, RotationPattern};
use crate::domain::Study;
use crate::mechanics::heave::WindowRegime;
use crate::mechanics::MechanicsResult;
use crate::simulation::{self, RunSpec, Sea};

/// Element length of the sweep [m] (the time-domain check uses the study's, default 10 m).
pub const SWEEP_ELEMENT_LENGTH: f64 = 100.0;
/// Coarse speed step [rpm].
pub const RPM_STEP: f64 = 20.0;
/// The sweep runs to at least this speed, and to 1.25 × the eq. 5.30 speeds [rpm].
pub const MIN_TOP_RPM: f64 = 240.0;
/// The sweep never runs above this speed [rpm].
pub const MAX_TOP_RPM: f64 = 400.0;
/// The speed at which the simulated BHA stops slipping is bisected to this width [rpm].
pub const RESOLUTION_RPM: f64 = 5.0;
/// Simulated heave periods per case.
pub const HEAVE_PERIODS: f64 = 3.0;

/// One swept speed of one rotation pattern (keys as `stickslip simulate --sweep-rpm --json`).
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct SweepRow {
    /// top-drive speed outside a stop [rpm]
    pub rpm: f64,
    pub axial_slips: usize,
    pub slips_per_cycle: f64,
    /// largest BHA axial speed after the start-up [m/s]
    pub max_bha_axial_velocity_m_s: f64,
}

/// One concept's way of turning the string, swept over speed.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct SweepPattern {
    /// continuous rotation, or a stop centred on the rig rising through mean sea level
    pub pattern: RotationPattern,
    /// the concepts whose pattern the simulator runs this way
    #[serde(default)]
    pub concepts: Vec<String>,
    /// by increasing rpm
    pub points: Vec<SweepRow>,
    /// lowest swept speed from which on no axial slip occurred [rpm]; `None`: it still slips
    /// at the top of the sweep
    pub simulated_min_rpm: Option<f64>,
    /// highest swept speed with an axial slip [rpm]; `None`: no slip at any speed
    pub highest_slipping_rpm: Option<f64>,
}

/// The sweep of every rotation pattern, with the numbers it was run at.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct RpmSweep {
    /// lumped element length [m] and element count
    pub element_length_m: f64,
    pub elements: usize,
    pub time_step_s: f64,
    /// simulated time per case [s]
    pub duration_s: f64,
    /// heave cycles counted per case (after the first period)
    pub heave_cycles: f64,
    /// coarse speed step [rpm]
    pub rpm_step: f64,
    /// width to which the no-slip threshold is bisected [rpm]
    pub resolution_rpm: f64,
    /// top of the sweep [rpm]
    pub max_rpm: f64,
    /// simulations run
    pub runs: usize,
    /// eq. 5.30 with T1 and T2 (mechanics), `None` = no requirement
    pub quasi_static_min_rpm_t1: Option<f64>,
    pub quasi_static_min_rpm_t2: Option<f64>,
    /// what eq. 5.30 expects without rotation: slips per heave cycle (2 while x_crit < 2A)
    pub quasi_static_slips_per_cycle: f64,
    pub patterns: Vec<SweepPattern>,
}

/// Sweep each rotating pattern of `groups` (the distinct patterns of the study's concepts,
/// [`crate::concepts::pattern_groups`]: continuous rotation, a stop at mean sea level, …)
/// over speed, for `study` with its mechanics result `m`.
pub fn rpm_sweep(
    study: &Study,
    m: &MechanicsResult,
    groups: &[PatternGroup],
) -> Result<RpmSweep, String> {
    let mut settings = study.simulation.clone();
    let shortest = study
        .sections()
        .map_err(|e| e.to_string())?
        .iter()
        .map(|s| s.length)
        .fold(f64::INFINITY, f64::min);
    settings.element_length = settings
        .element_length
        .max(SWEEP_ELEMENT_LENGTH.min(shortest));
    // the study's time step is for its own (finer) elements; derive one for these
    settings.time_step = None;
    let (model, dt) = simulation::prepare(study, &settings).map_err(|e| e.to_string())?;
    let duration = HEAVE_PERIODS * study.heave.period;
    let q1 = m.windows.t1.min_rpm;
    let q2 = m.windows.t2.min_rpm;
    let top = [q1, q2]
        .into_iter()
        .flatten()
        .map(|q| 1.25 * q)
        .fold(MIN_TOP_RPM, f64::max);
    // capped, so a short string's high eq. 5.30 speed cannot make the sweep expensive
    let max_rpm = ((top / RPM_STEP).ceil() * RPM_STEP).min(MAX_TOP_RPM);
    let rotating: Vec<&PatternGroup> = groups
        .iter()
        .filter(|g| g.pattern != RotationPattern::NoRotation)
        .collect();
    let patterns: Vec<RotationPattern> = rotating.iter().map(|g| g.pattern).collect();
    // each row with the heave cycles the simulator counted (the same for every run)
    let run = |pattern: &RotationPattern, rpm: f64| -> Result<(SweepRow, f64), String> {
        let spec = RunSpec {
            duration,
            rotation: super::hydraulics::simulator_rotation(pattern, rpm),
            sea: Sea::Regular(study.heave),
            drive_md: None,
            trapped_torque: Default::default(),
        };
        let r = simulation::run_model(&model, &settings, &spec, dt, &study.name)
            .map_err(|e| e.to_string())?;
        let row = SweepRow {
            rpm,
            axial_slips: r.axial_slips,
            slips_per_cycle: r.slips_per_cycle,
            max_bha_axial_velocity_m_s: r.max_bha_axial_velocity_m_s,
        };
        Ok((row, r.heave_cycles))
    };
    let mut heave_cycles = 0.0;
    let mut runs = 0;
    // round 0: the coarse ladder and the exact eq. 5.30 speeds, 0 rpm once for both patterns
    let mut ladder: Vec<f64> = (1..)
        .map(|k| k as f64 * RPM_STEP)
        .take_while(|r| *r <= max_rpm + 1e-9)
        .collect();
    ladder.extend(
        [q1, q2]
            .into_iter()
            .flatten()
            .filter(|q| *q > 0.0 && *q <= max_rpm),
    );
    let mut jobs: Vec<(Option<usize>, f64)> = vec![(None, 0.0)];
    for k in 0..patterns.len() {
        jobs.extend(ladder.iter().map(|&r| (Some(k), r)));
    }
    let mut points: Vec<Vec<SweepRow>> = vec![Vec::new(); patterns.len()];
    for _round in 0..8 {
        if jobs.is_empty() {
            break;
        }
        let done: Result<Vec<_>, String> = jobs
            .par_iter()
            .map(|&(k, rpm)| {
                let pattern = k.map_or(RotationPattern::NoRotation, |k| patterns[k]);
                run(&pattern, rpm).map(|row| (k, row))
            })
            .collect();
        runs += jobs.len();
        for (k, (row, cycles)) in done? {
            heave_cycles = cycles;
            match k {
                None => points.iter_mut().for_each(|p| p.push(row)),
                Some(k) => points[k].push(row),
            }
        }
        for p in points.iter_mut() {
            p.sort_by(|a, b| a.rpm.total_cmp(&b.rpm));
            p.dedup_by(|a, b| (a.rpm - b.rpm).abs() < 1e-9);
        }
        // bisect where slipping stops, one speed per pattern per round
        jobs = points
            .iter()
            .enumerate()
            .filter_map(|(k, p)| match threshold(p) {
                (Some(high), Some(low)) if low - high > RESOLUTION_RPM + 1e-9 => {
                    Some((Some(k), 0.5 * (high + low)))
                }
                _ => None,
            })
            .collect();
    }
    let patterns: Vec<SweepPattern> = rotating
        .into_iter()
        .zip(points)
        .map(|(group, points)| {
            let (highest_slipping_rpm, simulated_min_rpm) = threshold(&points);
            SweepPattern {
                pattern: group.pattern,
                concepts: group.concepts.clone(),
                points,
                simulated_min_rpm,
                highest_slipping_rpm,
            }
        })
        .collect();
    let quasi_static_slips_per_cycle = match m.window_regime {
        WindowRegime::BothFinite | WindowRegime::T2Unbounded => 2.0,
        WindowRegime::NoAxialSlip | WindowRegime::NoWallContact => 0.0,
    };
    Ok(RpmSweep {
        element_length_m: settings.element_length,
        elements: model.len(),
        time_step_s: dt,
        duration_s: duration,
        heave_cycles,
        rpm_step: RPM_STEP,
        resolution_rpm: RESOLUTION_RPM,
        max_rpm,
        runs,
        quasi_static_min_rpm_t1: q1,
        quasi_static_min_rpm_t2: q2,
        quasi_static_slips_per_cycle,
        patterns,
    })
}

/// (highest speed with a slip, lowest speed of the slip-free tail above it) of sorted points.
pub fn threshold(points: &[SweepRow]) -> (Option<f64>, Option<f64>) {
    let high = points
        .iter()
        .rev()
        .find(|p| p.axial_slips > 0)
        .map(|p| p.rpm);
    let low = match high {
        Some(h) => points.iter().find(|p| p.rpm > h).map(|p| p.rpm),
        None => points.first().map(|p| p.rpm),
    };
    (high, low)
}

/// The slips per cycle at the swept speed closest to `rpm`.
pub fn at(points: &[SweepRow], rpm: f64) -> Option<&SweepRow> {
    points
        .iter()
        .min_by(|a, b| (a.rpm - rpm).abs().total_cmp(&(b.rpm - rpm).abs()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rows(slips: &[(f64, usize)]) -> Vec<SweepRow> {
        slips
            .iter()
            .map(|&(rpm, axial_slips)| SweepRow {
                rpm,
                axial_slips,
                slips_per_cycle: axial_slips as f64 / 2.0,
                max_bha_axial_velocity_m_s: 1.0,
            })
            .collect()
    }

    #[test]
    fn the_threshold_is_where_the_slip_free_tail_starts() {
        // a slip-free speed below a slipping one does not count: the tail starts above 60
        let p = rows(&[
            (0.0, 4),
            (20.0, 4),
            (40.0, 0),
            (60.0, 1),
            (80.0, 0),
            (100.0, 0),
        ]);
        assert_eq!(threshold(&p), (Some(60.0), Some(80.0)));
        assert_eq!(threshold(&rows(&[(0.0, 0), (20.0, 0)])), (None, Some(0.0)));
        assert_eq!(threshold(&rows(&[(0.0, 3), (20.0, 1)])), (Some(20.0), None));
        assert_eq!(at(&p, 58.0).map(|r| r.rpm), Some(60.0));
    }
}
