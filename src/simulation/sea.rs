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
