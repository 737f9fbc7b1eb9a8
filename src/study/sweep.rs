//! The report's RPM sweep (issue 7): each concept's rotation pattern through the time-domain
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

use crate::input::Study;
use crate::mechanics::heave::WindowRegime;
use crate::mechanics::MechanicsResult;
use crate::simulation::{self, Rotation, RunSpec, Sea, StopPhase};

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
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct SweepPattern {
    /// "continuous rotation" or "stop of 1.0 s at mean sea level"
    pub pattern: String,
    /// the concepts that turn the string this way
    pub concepts: Vec<String>,
    /// length of the stop, centred on the rig rising through mean sea level [s]
    pub stop_s: Option<f64>,
    /// by increasing rpm
    pub points: Vec<SweepRow>,
    /// lowest swept speed from which on no axial slip occurred [rpm]; `None`: it still slips
    /// at the top of the sweep
    pub simulated_min_rpm: Option<f64>,
    /// highest swept speed with an axial slip [rpm]; `None`: no slip at any speed
    pub highest_slipping_rpm: Option<f64>,
}

/// The sweep of every rotation pattern, with the numbers it was run at.
#[derive(Clone, Debug, Serialize, Deserialize)]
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
    /// where the simulation and eq. 5.30 agree and where not, written from the numbers
    pub findings: Vec<String>,
}

/// Sweep continuous rotation (PDM tool, rotating IRN) and the swivel sub's stop of `stop_s`
/// [s] at mean sea level over speed, for `study` with its mechanics result `m`.
pub fn rpm_sweep(study: &Study, m: &MechanicsResult, stop_s: f64) -> Result<RpmSweep, String> {
    let mut settings = simulation::settings(study).map_err(|e| e.to_string())?;
    let shortest = study
        .sections()?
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
    let q1 = m.min_rpm_t1;
    let q2 = m.min_rpm_t2;
    let top = [q1, q2]
        .into_iter()
        .flatten()
        .map(|q| 1.25 * q)
        .fold(MIN_TOP_RPM, f64::max);
    // capped, so a short string's high eq. 5.30 speed cannot make the sweep expensive
    let max_rpm = ((top / RPM_STEP).ceil() * RPM_STEP).min(MAX_TOP_RPM);
    let patterns: [(String, Vec<String>, Option<f64>); 2] = [
        (
            "continuous rotation".into(),
            vec!["PDM tool".into(), "Rotating IRN".into()],
            None,
        ),
        (
            format!("stop of {stop_s:.1} s at mean sea level"),
            vec!["Swivel sub".into()],
            Some(stop_s),
        ),
    ];
    let rotation = |stop: Option<f64>, rpm: f64| {
        let speed = rpm * crate::units::RAD_PER_S_PER_RPM;
        match stop {
            _ if rpm <= 0.0 => Rotation::None,
            None => Rotation::Constant { speed },
            Some(length) => Rotation::Stop {
                speed,
                length,
                phase: StopPhase::MeanSeaLevel,
            },
        }
    };
    // each row with the heave cycles the simulator counted (the same for every run)
    let run = |stop: Option<f64>, rpm: f64| -> Result<(SweepRow, f64), String> {
        let spec = RunSpec {
            duration,
            rotation: rotation(stop, rpm),
            sea: Sea::Regular(study.heave),
        };
        let r = simulation::run_model(&model, &settings, &spec, dt, &study.name, &study.origin)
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
            .map(|&(k, rpm)| run(k.and_then(|k| patterns[k].2), rpm).map(|row| (k, row)))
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
    let patterns: Vec<SweepPattern> = patterns
        .into_iter()
        .zip(points)
        .map(|((pattern, concepts, stop_s), points)| {
            let (highest_slipping_rpm, simulated_min_rpm) = threshold(&points);
            SweepPattern {
                pattern,
                concepts,
                stop_s,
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
    let mut sweep = RpmSweep {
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
        findings: Vec::new(),
    };
    sweep.findings = findings(&sweep, m);
    Ok(sweep)
}

/// (highest speed with a slip, lowest speed of the slip-free tail above it) of sorted points.
fn threshold(points: &[SweepRow]) -> (Option<f64>, Option<f64>) {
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
fn at(points: &[SweepRow], rpm: f64) -> Option<&SweepRow> {
    points
        .iter()
        .min_by(|a, b| (a.rpm - rpm).abs().total_cmp(&(b.rpm - rpm).abs()))
}

/// Sentences from the numbers: per pattern, where slipping stops against eq. 5.30's T1
/// speed; then T2 and the slip rate without rotation against the quasi-static count.
fn findings(s: &RpmSweep, m: &MechanicsResult) -> Vec<String> {
    let mut out = Vec::new();
    let res = s.resolution_rpm;
    if let Some(zero) = s.patterns.first().and_then(|p| p.points.first()) {
        let expected = s.quasi_static_slips_per_cycle;
        let verdict = if (zero.slips_per_cycle - expected).abs() <= 0.25 * expected.max(1.0) {
            "agrees with"
        } else {
            "differs from"
        };
        out.push(format!(
            "Without rotation the simulated BHA slips {:.2} times per heave cycle ({} slips in {:.2} counted cycles, fastest {:.2} m/s); this {verdict} the quasi-static picture of section 5.2 ({expected:.0} per cycle: {}).",
            zero.slips_per_cycle,
            zero.axial_slips,
            s.heave_cycles,
            zero.max_bha_axial_velocity_m_s,
            m.window_regime.describe()
        ));
    }
    for p in &s.patterns {
        let who = format!("{} ({})", p.pattern, p.concepts.join(", "));
        let sentence = match (p.highest_slipping_rpm, p.simulated_min_rpm, s.quasi_static_min_rpm_t1) {
            (None, _, None) => format!("{who}: no axial slip at any swept speed, and eq. 5.30 sets no requirement: they agree."),
            (None, _, Some(q)) => format!("{who}: no axial slip at any swept speed, not even without rotation, although eq. 5.30 asks for {q:.0} rpm: they disagree."),
            (Some(h), None, q) => {
                let last = p.points.last().map_or(0.0, |r| r.slips_per_cycle);
                format!(
                    "{who}: the BHA still slips at {h:.0} rpm, the top of the sweep ({last:.2} per cycle){}.",
                    q.map(|q| format!("; eq. 5.30's {q:.0} rpm (T1) is not enough")).unwrap_or_default()
                )
            }
            (Some(h), Some(low), None) => format!("{who}: the simulated BHA stops slipping between {h:.0} and {low:.0} rpm, although eq. 5.30 sets no requirement: they disagree."),
            (Some(h), Some(low), Some(q)) => {
                let slipping = at(&p.points, h).map_or(0.0, |r| r.slips_per_cycle);
                let head = format!("{who}: the simulated BHA stops slipping between {h:.0} rpm ({slipping:.2} slips per cycle) and {low:.0} rpm");
                if q > low + res {
                    format!("{head}; eq. 5.30 asks for {q:.0} rpm (T1), {:.0} rpm ({:.0} %) more: the quasi-static criterion is on the safe side here, by more than the sweep's {res:.0} rpm resolution.", q - low, 100.0 * (q - low) / low)
                } else if q <= h {
                    let at_q = at(&p.points, q).map_or(0.0, |r| r.slips_per_cycle);
                    format!("{head}; at eq. 5.30's {q:.0} rpm (T1) it still slips {at_q:.2} times per cycle: the quasi-static criterion is not enough for this pattern.")
                } else {
                    format!("{head}; eq. 5.30's {q:.0} rpm (T1) lies in the same interval: they agree within the sweep's {res:.0} rpm resolution.")
                }
            }
        };
        out.push(sentence);
    }
    match s.quasi_static_min_rpm_t2 {
        Some(q2) => {
            let against: Vec<String> = s
                .patterns
                .iter()
                .filter_map(|p| {
                    let low = p.simulated_min_rpm?;
                    let side = if q2 + res < low {
                        "below"
                    } else if q2 > low + res {
                        "above"
                    } else {
                        "within the resolution of"
                    };
                    Some(format!("{side} the {low:.0} rpm from which {} stops slipping", p.pattern))
                })
                .collect();
            out.push(format!(
                "Over a crest (T2 = {:.2} s) eq. 5.30 asks for {q2:.0} rpm: {}.",
                m.t2_s.unwrap_or(f64::NAN),
                if against.is_empty() {
                    "no simulated threshold to set it against".to_string()
                } else {
                    against.join("; ")
                }
            ));
        }
        None if m.window_regime == WindowRegime::T2Unbounded => out.push(format!(
            "Eq. 5.30 sets no T2 requirement: x_crit = {:.2} m is not below the amplitude A = {:.2} m, so the BHA may stay stuck over a crest and only the T1 line (the passage through mean sea level) is drawn.",
            m.critical_displacement_m,
            0.5 * m.heave_height_m
        )),
        None => {}
    }
    out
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
