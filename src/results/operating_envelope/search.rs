//! The searches behind the envelope, on the connection simulator: the lowest surface speed
//! above which a pattern has no axial slip ([`Runner::requirement`]) and the largest heave
//! without one at a given speed ([`Runner::heave_limit`]). Every run is one connection in a
//! regular heave; identical runs (the same bit depth, top rotation and wave) are simulated
//! once and remembered.

use std::collections::HashMap;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

use serde::{Deserialize, Serialize};

use super::bridge::{counted_slips, peak_connection_torque, simulator_rotation, Pattern};
use crate::domain::{Study, Wave};
use crate::simulation::lumped::LumpedString;
use crate::simulation::{self, Rotation, RunSpec, Sea, SimulationError, SimulationSettings};
use crate::units::RAD_PER_S_PER_RPM as RPM;

/// What one simulated connection says.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outcome {
    /// counted axial slips of the BHA after the start-up, each after a true stick
    /// ([`super::bridge::counted_slips`])
    pub slips: usize,
    /// share of the counted run with the bit turning slower than 1 % of the surface speed
    pub bit_stuck_share: f64,
    /// [rpm]
    pub max_bit_rpm: f64,
    /// [N·m], see [`super::bridge::peak_connection_torque`]
    pub peak_torque_nm: Option<f64>,
    /// a self-check of the simulator stopped the run (e.g. the string strained beyond its
    /// elastic limit at a large heave): counted as a slip, never as slip-free
    pub diverged: bool,
}

impl Outcome {
    /// No axial slip, and a run that finished.
    pub fn slip_free(&self) -> bool {
        !self.diverged && self.slips == 0
    }
}

/// One bit depth's lumped model, ready to run.
pub struct DepthModel {
    /// the study with the bit at this depth
    pub cut: Study,
    pub settings: SimulationSettings,
    pub model: LumpedString,
    /// [s]
    pub dt: f64,
}

type Key = (usize, u8, [u64; 3], u64, u64);

fn rotation_key(r: &Rotation) -> (u8, [u64; 3]) {
    match *r {
        Rotation::None => (0, [0; 3]),
        Rotation::Constant { speed } => (1, [speed.to_bits(), 0, 0]),
        Rotation::Stop {
            speed,
            length,
            phase,
        } => (
            2,
            [speed.to_bits(), length.to_bits(), phase.angle().to_bits()],
        ),
    }
}

/// Runs connections on the envelope's bit depths, each distinct one once.
pub struct Runner<'a> {
    pub depths: Vec<DepthModel>,
    /// simulated time per connection [s]
    pub duration: f64,
    cache: Mutex<HashMap<Key, Outcome>>,
    runs: AtomicUsize,
    tick: &'a (dyn Fn(usize) + Sync),
}

/// Whether a pattern needs rotation at a depth, and how much.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Status {
    /// no axial slip without rotation
    NoneNeeded,
    /// a lowest speed above which there is no slip, within the search
    Found,
    /// it still slips at the top of the search
    NotReached,
}

/// The simulated requirement of one pattern at one depth.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct Requirement {
    pub status: Status,
    /// the lowest surface speed above which no run slips [rpm]; `None` unless found
    pub min_rpm: Option<f64>,
    /// the speed just below it that slips [rpm]
    pub slipping_below_rpm: Option<f64>,
}

/// A heave limit from the simulator.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct HeaveLimit {
    /// the largest heave (crest to trough) simulated without an axial slip [m]
    pub max_heave_m: f64,
    /// no slip even at the top of the search: the limit is at least `max_heave_m`
    pub capped: bool,
}

impl<'a> Runner<'a> {
    /// A runner over `depths`, connections of `duration` [s]; `tick(runs)` is called after
    /// every simulated connection with the number so far.
    pub fn new(depths: Vec<DepthModel>, duration: f64, tick: &'a (dyn Fn(usize) + Sync)) -> Self {
        Runner {
            depths,
            duration,
            cache: Mutex::new(HashMap::new()),
            runs: AtomicUsize::new(0),
            tick,
        }
    }

    /// Distinct connections simulated (two threads may run the same one at once; it counts
    /// once).
    pub fn runs(&self) -> usize {
        self.cache.lock().map_or(0, |c| c.len())
    }

    /// Distinct connections the simulator's self-checks stopped.
    pub fn diverged(&self) -> usize {
        self.cache
            .lock()
            .map_or(0, |c| c.values().filter(|o| o.diverged).count())
    }

    /// One connection at depth `depth` with `pattern` at `rpm` [rpm] in `wave`.
    pub fn run(
        &self,
        depth: usize,
        pattern: &Pattern,
        rpm: f64,
        wave: Wave,
    ) -> Result<Outcome, String> {
        let rotation = simulator_rotation(pattern, rpm * RPM);
        let (kind, params) = rotation_key(&rotation);
        let key = (
            depth,
            kind,
            params,
            wave.height.to_bits(),
            wave.period.to_bits(),
        );
        if let Some(o) = self.cache.lock().ok().and_then(|c| c.get(&key).copied()) {
            return Ok(o);
        }
        let d = &self.depths[depth];
        let spec = RunSpec::new(self.duration, rotation, Sea::Regular(wave));
        let outcome = match simulation::run_model(&d.model, &d.settings, &spec, d.dt, &d.cut.name) {
            Ok(r) => Outcome {
                slips: counted_slips(&r, &d.settings),
                bit_stuck_share: r.bit_stick_fraction,
                max_bit_rpm: r.max_bit_rpm,
                peak_torque_nm: peak_connection_torque(&r),
                diverged: false,
            },
            Err(SimulationError::Diverged { .. }) => Outcome {
                slips: 0,
                bit_stuck_share: 0.0,
                max_bit_rpm: 0.0,
                peak_torque_nm: None,
                diverged: true,
            },
            Err(e) => {
                return Err(format!(
                    "the simulator at {:.0} m bit depth: {e}",
                    d.cut.total_depth
                ))
            }
        };
        if let Ok(mut c) = self.cache.lock() {
            c.insert(key, outcome);
        }
        let n = self.runs.fetch_add(1, Ordering::Relaxed) + 1;
        (self.tick)(n);
        Ok(outcome)
    }

    /// The lowest surface speed [rpm] above which `pattern` has no axial slip at depth
    /// `depth` in `wave`: without rotation first (no slip: `NoneNeeded`); then a scan every
    /// `scan` [rpm] from `top` [rpm] down to the highest slipping speed (slips need not fall
    /// with speed, so the scan runs from the top and the slip-free tail is what counts); the
    /// step from the slip to the tail bisected to `resolution` [rpm]; then verified: the
    /// speed one resolution above the answer is run too, and where it slips the search goes
    /// on above it.
    pub fn requirement(
        &self,
        depth: usize,
        pattern: &Pattern,
        wave: Wave,
        resolution: f64,
        scan: f64,
        top: f64,
    ) -> Result<Requirement, String> {
        let slips = |rpm: f64| -> Result<bool, String> {
            Ok(!self.run(depth, pattern, rpm, wave)?.slip_free())
        };
        if !slips(0.0)? {
            return Ok(Requirement {
                status: Status::NoneNeeded,
                min_rpm: None,
                slipping_below_rpm: None,
            });
        }
        let not_reached = Requirement {
            status: Status::NotReached,
            min_rpm: None,
            slipping_below_rpm: None,
        };
        let n = ((top / scan) - 1e-9).ceil().max(1.0) as usize;
        let grid = |k: usize| (k as f64 * scan).min(top);
        let mut clean = None;
        let mut low = 0.0;
        for k in (1..=n).rev() {
            let r = grid(k);
            if slips(r)? {
                low = r;
                break;
            }
            clean = Some(r);
        }
        let Some(mut high) = clean else {
            return Ok(not_reached);
        };
        loop {
            while high - low > resolution * (1.0 + 1e-9) {
                let mid = 0.5 * (low + high);
                if slips(mid)? {
                    low = mid;
                } else {
                    high = mid;
                }
            }
            let above = high + resolution;
            if above > top * (1.0 + 1e-12) || !slips(above)? {
                break;
            }
            // a slip just above: the slip-free tail starts higher, below the next scanned
            // speed (every scanned speed above the tail's start is slip-free)
            low = above;
            high = grid((above / scan).ceil() as usize).max(above);
            if high <= above {
                return Ok(not_reached);
            }
        }
        Ok(Requirement {
            status: Status::Found,
            min_rpm: Some(high),
            slipping_below_rpm: Some(low),
        })
    }

    /// The largest heave (crest to trough) [m] without an axial slip for `pattern` at `rpm`
    /// [rpm] and heave period `period` [s], at depth `depth`: from `guess` [m] up or down
    /// by a quarter at a time until a slip-free and a slipping heave bracket the limit, then
    /// bisected to `resolution` [m]. `known` [m] is a heave already known to be slip-free;
    /// `cap` [m] is the top of the search.
    #[allow(clippy::too_many_arguments)]
    pub fn heave_limit(
        &self,
        depth: usize,
        pattern: &Pattern,
        rpm: f64,
        period: f64,
        guess: f64,
        known: Option<f64>,
        cap: f64,
        resolution: f64,
    ) -> Result<HeaveLimit, String> {
        let ok = |height: f64| -> Result<bool, String> {
            Ok(self
                .run(depth, pattern, rpm, Wave { height, period })?
                .slip_free())
        };
        let mut lo = known.unwrap_or(0.0).min(cap);
        if lo >= cap - 1e-12 {
            return Ok(HeaveLimit {
                max_heave_m: cap,
                capped: true,
            });
        }
        let mut h = guess.max(lo + resolution).min(cap);
        let hi;
        if ok(h)? {
            // up until a slip, or the top of the search
            loop {
                lo = h;
                if h >= cap - 1e-12 {
                    return Ok(HeaveLimit {
                        max_heave_m: cap,
                        capped: true,
                    });
                }
                h = (1.25 * h).min(cap);
                if !ok(h)? {
                    hi = h;
                    break;
                }
            }
        } else {
            // down until slip-free (or the known slip-free heave)
            let mut top = h;
            loop {
                let next = h / 1.25;
                if next <= lo + resolution {
                    break;
                }
                h = next;
                if ok(h)? {
                    lo = h;
                    break;
                }
                top = h;
            }
            hi = top;
        }
        let mut hi = hi;
        while hi - lo > resolution * (1.0 + 1e-9) {
            let mid = 0.5 * (lo + hi);
            if ok(mid)? {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        Ok(HeaveLimit {
            max_heave_m: lo,
            capped: false,
        })
    }

    /// The heave limit of `pattern` at `rpm` [rpm] at each of `periods` [s] (ascending, the
    /// study's among them): [`Runner::heave_limit`] at each, from the study's period
    /// `period0` [s] outward, each search starting from its neighbour's limit (at the top
    /// again where the neighbour's was there). `guess0` and `known0` [m] are the first search's.
    #[allow(clippy::too_many_arguments)]
    pub fn heave_limit_curve(
        &self,
        depth: usize,
        pattern: &Pattern,
        rpm: f64,
        periods: &[f64],
        period0: f64,
        guess0: f64,
        known0: Option<f64>,
        cap: f64,
        resolution: f64,
    ) -> Result<Vec<(f64, HeaveLimit)>, String> {
        let start = periods
            .iter()
            .position(|t| (t - period0).abs() < 1e-9)
            .ok_or("the study's period is not among the curve's")?;
        let mut out: Vec<Option<HeaveLimit>> = vec![None; periods.len()];
        let l0 = self.heave_limit(
            depth, pattern, rpm, period0, guess0, known0, cap, resolution,
        )?;
        out[start] = Some(l0);
        for order in [false, true] {
            let mut last = l0;
            let indices: Vec<usize> = if order {
                (start + 1..periods.len()).collect()
            } else {
                (0..start).rev().collect()
            };
            for k in indices {
                let guess = if last.capped {
                    cap
                } else {
                    last.max_heave_m.max(resolution)
                };
                let l = self.heave_limit(
                    depth, pattern, rpm, periods[k], guess, None, cap, resolution,
                )?;
                out[k] = Some(l);
                last = l;
            }
        }
        Ok(periods
            .iter()
            .zip(out)
            .map(|(t, l)| {
                (
                    *t,
                    l.unwrap_or(HeaveLimit {
                        max_heave_m: 0.0,
                        capped: false,
                    }),
                )
            })
            .collect())
    }
}
