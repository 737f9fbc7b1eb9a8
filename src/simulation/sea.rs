//! Rig heave: the study's regular wave (thesis eq. 5.22) or an irregular sea synthesised from
//! a JONSWAP spectrum with seeded random phases, through the vessel's heave RAO (the
//! study's one RAO, [`crate::domain::simulation::SimulationSettings::rao`]).
//!
//! The spectrum and the RAO are the metocean module's ([`crate::metocean::spectrum`],
//! [`crate::metocean::rao`]), so the simulator and the operability statistics read one
//! spectrum and one RAO table the same way: JONSWAP after DNV-RP-C205 section 3.5.5,
//! normalised to 4·√m₀ = H_s over 0.2·ω_p … 10·ω_p; the RAO linear in period between table
//! points and constant beyond. The elevation is the sum of `components` harmonics at equal
//! spacing Δω between 0.5·ω_p and 5·ω_p, each of amplitude √(2·S(ωᵢ)·Δω) times the RAO at
//! its period, at a uniformly random phase (PCG-64 generator seeded with `seed`, so the same
//! seed gives the same sea on every platform).

use rand_core::{RngCore, SeedableRng};
use serde::{Deserialize, Serialize};

use crate::domain::simulation::{Jonswap, Sea};
use crate::domain::Wave;
use crate::metocean::rao::{table_amplitude, Rao};
use crate::metocean::spectrum::{self, sea_components};

pub use crate::metocean::spectrum::jonswap_shape;

/// One harmonic of the synthesised heave.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct Harmonic {
    /// [m]
    pub amplitude: f64,
    /// [rad/s]
    pub angular_frequency: f64,
    /// [rad]
    pub phase: f64,
}

fn spectrum_of(sea: &Jonswap) -> spectrum::Jonswap {
    spectrum::Jonswap::new(sea.significant_height, sea.peak_period, sea.gamma)
}

/// JONSWAP spectral density S(ω) [m²·s] for `sea` at `omega` [rad/s], normalised to
/// 4·√m₀ = H_s over 0.2·ω_p … 10·ω_p ([`crate::metocean::spectrum::Jonswap`]).
pub fn jonswap_density(sea: &Jonswap, omega: f64) -> f64 {
    spectrum_of(sea).density(omega)
}

/// Heave RAO at wave period `period` [s] from a table sorted by period (linear, constant
/// beyond the ends; empty table: 1) ([`crate::metocean::rao::table_amplitude`]).
pub fn rao_at(rao: &[(f64, f64)], period: f64) -> f64 {
    table_amplitude(rao, period)
}

/// The harmonics of a JONSWAP sea through the vessel's `rao` (module docs).
pub fn jonswap_harmonics(sea: &Jonswap, rao: &Rao) -> Vec<Harmonic> {
    let components = sea_components(&spectrum_of(sea), rao, 0.5, 5.0, sea.components);
    let mut rng = rand_pcg::Pcg64::seed_from_u64(sea.seed);
    components
        .into_iter()
        .map(|c| {
            let u = (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
            Harmonic {
                amplitude: c.amplitude,
                angular_frequency: c.angular_frequency,
                phase: 2.0 * std::f64::consts::PI * u,
            }
        })
        .collect()
}

/// A heave history Y(t) [m], positive up.
#[derive(Clone, Debug)]
pub enum Heave {
    /// Y = A·sin(ωt + π/2): eq. 5.22 started at a crest, so the string starts at rest
    Regular(Wave),
    /// Σ aᵢ·cos(ωᵢt + εᵢ), faded in over `ramp` [s] with a half-cosine
    Irregular { harmonics: Vec<Harmonic>, ramp: f64 },
}

impl Heave {
    /// The heave for a sea state through the vessel's `rao` (the RAO applies to the
    /// irregular sea only; the study's regular wave is already the rig's heave).
    pub fn new(sea: &Sea, rao: &Rao) -> Heave {
        match sea {
            Sea::Regular(w) => Heave::Regular(*w),
            Sea::Jonswap(j) => Heave::Irregular {
                harmonics: jonswap_harmonics(j, rao),
                ramp: j.peak_period,
            },
        }
    }

    /// Y(t) [m] at time `t` [s].
    pub fn displacement(&self, t: f64) -> f64 {
        match self {
            Heave::Regular(w) => {
                w.amplitude() * (w.angular_frequency() * t + 0.5 * std::f64::consts::PI).sin()
            }
            Heave::Irregular { harmonics, ramp } => {
                let y: f64 = harmonics
                    .iter()
                    .map(|h| h.amplitude * (h.angular_frequency * t + h.phase).cos())
                    .sum();
                if t < *ramp {
                    y * 0.5 * (1.0 - (std::f64::consts::PI * t / ramp).cos())
                } else {
                    y
                }
            }
        }
    }

    /// Heave phase of eq. 5.22 [rad] at `t` for the regular wave.
    pub fn regular_phase(&self, t: f64) -> Option<f64> {
        match self {
            Heave::Regular(w) => Some(w.angular_frequency() * t + 0.5 * std::f64::consts::PI),
            Heave::Irregular { .. } => None,
        }
    }

    /// A representative period [s]: the wave period, or Tp.
    pub fn period(&self) -> f64 {
        match self {
            Heave::Regular(w) => w.period,
            Heave::Irregular { ramp, .. } => *ramp,
        }
    }
}

/// Steps between two fresh evaluations of the irregular heave's phasors ([`HeaveSteps`]).
const RESYNC_STEPS: u64 = 4096;

/// The heave Y(k·Δt) [m] at the steps k = 0, 1, 2, … of a run, in order. The regular
/// wave is evaluated directly; the irregular sea turns each harmonic's phasor
/// aᵢ·exp(i(ωᵢt + εᵢ)) by exp(iωᵢΔt) per step (a complex multiplication instead of a
/// cosine, the cost that dominates a coarse model's step with 200 harmonics) and
/// evaluates the phasors afresh every 4096 steps, so that their round-off (about 10⁻¹⁶ of
/// the amplitude per step) cannot accumulate beyond about 10⁻¹³ of the amplitude.
#[derive(Clone, Debug)]
pub struct HeaveSteps<'a> {
    heave: &'a Heave,
    /// time of step 0 [s]
    t0: f64,
    dt: f64,
    k: u64,
    /// phasors at step k, and their turn per step
    re: Vec<f64>,
    im: Vec<f64>,
    turn_re: Vec<f64>,
    turn_im: Vec<f64>,
}

impl<'a> HeaveSteps<'a> {
    /// The steps of `heave` with time step `dt` [s], from t = 0.
    pub fn new(heave: &'a Heave, dt: f64) -> Self {
        Self::starting_at(heave, 0.0, dt)
    }

    /// The steps of `heave` at t₀ + k·Δt: from `t0` [s] with time step `dt` [s].
    pub fn starting_at(heave: &'a Heave, t0: f64, dt: f64) -> Self {
        let (turn_re, turn_im) = match heave {
            Heave::Irregular { harmonics, .. } => harmonics
                .iter()
                .map(|h| {
                    let (s, c) = (h.angular_frequency * dt).sin_cos();
                    (c, s)
                })
                .unzip(),
            Heave::Regular(_) => (Vec::new(), Vec::new()),
        };
        let mut steps = HeaveSteps {
            heave,
            t0,
            dt,
            k: 0,
            re: Vec::new(),
            im: Vec::new(),
            turn_re,
            turn_im,
        };
        steps.resync();
        steps
    }

    fn resync(&mut self) {
        if let Heave::Irregular { harmonics, .. } = self.heave {
            let t = self.t0 + self.k as f64 * self.dt;
            (self.re, self.im) = harmonics
                .iter()
                .map(|h| {
                    let (s, c) = (h.angular_frequency * t + h.phase).sin_cos();
                    (h.amplitude * c, h.amplitude * s)
                })
                .unzip();
        }
    }

    /// Y at the current step [m], then advance to the next.
    pub fn next_value(&mut self) -> f64 {
        let t = self.t0 + self.k as f64 * self.dt;
        let y = match self.heave {
            Heave::Regular(_) => self.heave.displacement(t),
            Heave::Irregular { ramp, .. } => {
                let y: f64 = self.re.iter().sum();
                let ramp = *ramp;
                // advance every phasor by one step
                for ((re, im), (c, s)) in self
                    .re
                    .iter_mut()
                    .zip(self.im.iter_mut())
                    .zip(self.turn_re.iter().zip(&self.turn_im))
                {
                    let r = *re * c - *im * s;
                    *im = *re * s + *im * c;
                    *re = r;
                }
                if t < ramp {
                    y * 0.5 * (1.0 - (std::f64::consts::PI * t / ramp).cos())
                } else {
                    y
                }
            }
        };
        self.k += 1;
        if self.k.is_multiple_of(RESYNC_STEPS) {
            self.resync();
        }
        y
    }
}

/// Significant height 4·σ [m] of samples `y` (zero-mean assumed, mean removed).
pub fn significant_height(y: &[f64]) -> f64 {
    let n = y.len() as f64;
    let mean = y.iter().sum::<f64>() / n;
    4.0 * (y.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n).sqrt()
}

/// Peak period [s] of samples `y` taken every `dt` [s]: the maximum of the periodogram
/// smoothed over `band` [rad/s], searched between `omega_lo` and `omega_hi` [rad/s] on
/// `points` frequencies (a direct DFT, O(samples × points)).
pub fn peak_period(
    y: &[f64],
    dt: f64,
    omega_lo: f64,
    omega_hi: f64,
    points: usize,
    band: f64,
) -> f64 {
    let n = y.len();
    let power: Vec<(f64, f64)> = (0..points)
        .map(|k| {
            let w = omega_lo + (omega_hi - omega_lo) * k as f64 / (points - 1) as f64;
            let (mut re, mut im) = (0.0, 0.0);
            let (sd, cd) = (w * dt).sin_cos();
            let (mut s, mut c) = (0.0f64, 1.0f64);
            for &v in y {
                re += v * c;
                im += v * s;
                let c2 = c * cd - s * sd;
                s = s * cd + c * sd;
                c = c2;
            }
            (w, (re * re + im * im) / n as f64)
        })
        .collect();
    let mut best = (0.0, f64::NEG_INFINITY);
    for &(w, _) in &power {
        let (sum, count) = power
            .iter()
            .filter(|(x, _)| (x - w).abs() <= band / 2.0)
            .fold((0.0, 0), |(s, c), (_, p)| (s + p, c + 1));
        let avg = sum / count as f64;
        if avg > best.1 {
            best = (w, avg);
        }
    }
    2.0 * std::f64::consts::PI / best.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stepped_heave_follows_the_direct_sum() {
        // The phasor recurrence must give the cosine sum of `displacement` at every step:
        // its round-off grows like √k·ε per step between the fresh evaluations every 4096
        // steps, so 1e-12 of the amplitude sum is a wide bound (measured ~1e-14).
        let sea = Jonswap {
            significant_height: 3.0,
            peak_period: 12.0,
            gamma: 3.3,
            seed: 7,
            components: 200,
        };
        let heave = Heave::new(&Sea::Jonswap(sea), &crate::metocean::rao::Rao::unity());
        let scale: f64 = match &heave {
            Heave::Irregular { harmonics, .. } => harmonics.iter().map(|h| h.amplitude).sum(),
            Heave::Regular(_) => unreachable!(),
        };
        let dt = 0.0163;
        let mut steps = HeaveSteps::new(&heave, dt);
        let mut worst: f64 = 0.0;
        for k in 0..10_000u64 {
            let direct = heave.displacement(k as f64 * dt);
            worst = worst.max((steps.next_value() - direct).abs() / scale);
        }
        assert!(worst < 1e-12, "{worst:e}");
        // the regular wave is evaluated directly
        let wave = Heave::Regular(Wave {
            height: 3.0,
            period: 12.0,
        });
        let mut steps = HeaveSteps::new(&wave, dt);
        for k in 0..100u64 {
            assert_eq!(steps.next_value(), wave.displacement(k as f64 * dt));
        }
    }
}
