//! Rig heave and the critical time windows (thesis section 5.2.2).
//!
//! Heave is Y(t) = A·sin(ωt + ϕ) (eq. 5.22), Y′ = Aω·cos(ωt + ϕ) (5.23),
//! Y″ = −Aω²·sin(ωt + ϕ) (5.24). With the string stuck, the BHA slips once the rig has moved
//! x_crit away from where it stuck.
//!
//! * **T1**, the fastest window, is centred on mean sea level: from Y = −x/2 to Y = +x/2,
//!   so T1 = 2·asin(x / 2A) / ω, finite while x < 2A.
//! * **T2**, the slowest, sticks at Y = A − x on the way up, passes the crest and slips at
//!   Y = A − 2x on the way down: T2 = (π − asin(1 − 2x/A) − asin(1 − x/A)) / ω, finite while
//!   x < A.
//!
//! Three regimes follow: x < A (both finite), A ≤ x < 2A (T2 unbounded: the BHA can stay
//! stuck over a crest), x ≥ 2A (no axial slip possible: T1 unbounded too).

use serde::{Deserialize, Serialize};

use crate::domain::Wave;

/// Y(t) [m] for `wave`, time `t` [s], phase `phase` [rad] (eq. 5.22).
pub fn displacement(wave: &Wave, t: f64, phase: f64) -> f64 {
    wave.amplitude() * (wave.angular_frequency() * t + phase).sin()
}

/// Y′(t) [m/s] (eq. 5.23).
pub fn velocity(wave: &Wave, t: f64, phase: f64) -> f64 {
    let w = wave.angular_frequency();
    wave.amplitude() * w * (w * t + phase).cos()
}

/// Y″(t) [m/s²] (eq. 5.24).
pub fn acceleration(wave: &Wave, t: f64, phase: f64) -> f64 {
    let w = wave.angular_frequency();
    -wave.amplitude() * w * w * (w * t + phase).sin()
}

/// Peak heave velocity Aω [m/s].
pub fn peak_velocity(wave: &Wave) -> f64 {
    wave.amplitude() * wave.angular_frequency()
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WindowRegime {
    /// x_crit < A: both windows finite, axial slip every heave cycle
    BothFinite,
    /// A ≤ x_crit < 2A: T2 unbounded, the BHA can stay stuck over a crest or trough
    T2Unbounded,
    /// x_crit ≥ 2A: the rig cannot move the string x_crit: no axial slip
    NoAxialSlip,
    /// no wall contact, so nothing to stick on (x_crit = 0)
    NoWallContact,
}

impl WindowRegime {
    pub fn describe(self) -> &'static str {
        match self {
            WindowRegime::BothFinite => {
                "x_crit < A: both windows finite, the BHA slips every heave cycle"
            }
            WindowRegime::T2Unbounded => {
                "A <= x_crit < 2A: T2 unbounded, the BHA can stay stuck over a crest or trough"
            }
            WindowRegime::NoAxialSlip => {
                "x_crit >= 2A: the heave cannot compress the string enough, no axial slip"
            }
            WindowRegime::NoWallContact => "no wall contact: no friction to stick on",
        }
    }
}

/// Critical windows; `None` where a window is unbounded.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct HeaveWindows {
    /// [s]
    pub t1: Option<f64>,
    /// [s]
    pub t2: Option<f64>,
    pub regime: WindowRegime,
}

/// Regime of critical displacement `x_crit` [m] under a wave of amplitude `amplitude` [m].
pub fn regime(x_crit: f64, amplitude: f64) -> WindowRegime {
    if x_crit <= 0.0 {
        WindowRegime::NoWallContact
    } else if x_crit < amplitude {
        WindowRegime::BothFinite
    } else if x_crit < 2.0 * amplitude {
        WindowRegime::T2Unbounded
    } else {
        WindowRegime::NoAxialSlip
    }
}

/// Exact critical windows for critical displacement `x_crit` [m] (closed form, module docs).
///
/// # Examples
///
/// The thesis's 3 m / 12 s wave (A = 1.5 m, ω = 2π/12 rad/s) against x_crit = A: T1 =
/// 2·asin(1/2)/ω = (π/3)/(π/6) = 2 s, and T2 is unbounded (the BHA can stay stuck over a
/// crest, A ≤ x_crit < 2A).
///
/// ```
/// use stickslip::domain::Wave;
/// use stickslip::mechanics::heave::{heave_windows, WindowRegime};
/// let w = heave_windows(1.5, &Wave { height: 3.0, period: 12.0 });
/// assert!((w.t1.unwrap() - 2.0).abs() < 1e-12);
/// assert_eq!(w.t2, None);
/// assert_eq!(w.regime, WindowRegime::T2Unbounded);
/// ```
pub fn heave_windows(x_crit: f64, wave: &Wave) -> HeaveWindows {
    let a = wave.amplitude();
    let w = wave.angular_frequency();
    let regime = regime(x_crit, a);
    let t1 = match regime {
        WindowRegime::NoWallContact => Some(0.0),
        WindowRegime::BothFinite | WindowRegime::T2Unbounded => {
            Some(2.0 * (x_crit / (2.0 * a)).asin() / w)
        }
        WindowRegime::NoAxialSlip => None,
    };
    let t2 = match regime {
        WindowRegime::NoWallContact => Some(0.0),
        WindowRegime::BothFinite => Some(
            (std::f64::consts::PI - (1.0 - 2.0 * x_crit / a).asin() - (1.0 - x_crit / a).asin())
                / w,
        ),
        _ => None,
    };
    HeaveWindows { t1, t2, regime }
}

/// The thesis's windows (appendix H, "HeaveMotion"): the heave sampled every 0.05 s over
/// 30 s and the window edges taken as the first samples within 0.1 m (T1) or 0.05 m (T2)
/// of the target heights after a quarter / half / three-quarter / five-quarter period. Kept
/// to reproduce Table 5 digit for digit; it biases T1 upward for short strings (+24 % at
/// 8,000 ft) and fails for long periods (it only looks 30 s ahead).
pub fn thesis_grid_windows(x_crit: f64, wave: &Wave) -> HeaveWindows {
    const INTERVAL: f64 = 0.05;
    const MAX_TIME: f64 = 30.0;
    let a = wave.amplitude();
    let period = wave.period;
    let steps = (MAX_TIME / INTERVAL).round() as usize;
    let times: Vec<f64> = (0..=steps).map(|k| k as f64 * INTERVAL).collect();
    let h: Vec<f64> = times.iter().map(|&t| displacement(wave, t, 0.0)).collect();
    let first_after = |pred: &dyn Fn(f64) -> bool, after: f64| -> Option<f64> {
        times
            .iter()
            .zip(&h)
            .find(|(&t, &y)| pred(y) && t > after)
            .map(|(&t, _)| t)
    };
    let regime = regime(x_crit, a);
    if regime == WindowRegime::NoWallContact {
        return HeaveWindows {
            t1: Some(0.0),
            t2: Some(0.0),
            regime,
        };
    }
    let dl = x_crit;
    // Rectangle 1, worst case: |dL/2 − h| < 0.1 after T/4, then |dL/2 + h| < 0.1 after T/2
    let x1 = first_after(&|y| (dl / 2.0 - y).abs() < 0.1, 0.25 * period);
    let end1 = first_after(&|y| (dl / 2.0 + y).abs() < 0.1, 0.5 * period);
    let w1 = match (x1, end1) {
        (Some(s), Some(e)) => Some(e - s),
        _ => None,
    };
    // Rectangle 2, best case: |max(h) − dL − h| < 0.05 after 3T/4, |max(h) − 2dL − h| < 0.05 after 5T/4
    let hmax = h.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let x2 = first_after(&|y| (hmax - dl - y).abs() < 0.05, 0.75 * period);
    let end2 = first_after(&|y| (hmax - 2.0 * dl - y).abs() < 0.05, 1.25 * period);
    let w2 = match (x2, end2) {
        (Some(s), Some(e)) => Some(e - s),
        _ => None,
    };
    // round away the grid's floating-point noise (times are multiples of 0.05 s)
    let clean = |v: Option<f64>| v.map(|t| (t / INTERVAL).round() * INTERVAL);
    match regime {
        WindowRegime::BothFinite => HeaveWindows {
            t1: clean(w1),
            t2: clean(w2),
            regime,
        },
        WindowRegime::T2Unbounded => HeaveWindows {
            t1: clean(w1),
            t2: None,
            regime,
        },
        _ => HeaveWindows {
            t1: None,
            t2: None,
            regime,
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const WAVE: Wave = Wave {
        height: 3.0,
        period: 12.0,
    };

    #[test]
    fn exact_windows_satisfy_their_definitions() {
        let x = 0.75;
        let w = heave_windows(x, &WAVE);
        let t1 = w.t1.unwrap();
        // Y(t1/2) − Y(−t1/2) = x
        assert!(
            (displacement(&WAVE, t1 / 2.0, 0.0) - displacement(&WAVE, -t1 / 2.0, 0.0) - x).abs()
                < 1e-12
        );
        let t2 = w.t2.unwrap();
        let phi1 = (1.0 - x / 1.5).asin() / WAVE.angular_frequency();
        assert!((displacement(&WAVE, phi1, 0.0) - (1.5 - x)).abs() < 1e-12);
        assert!((displacement(&WAVE, phi1 + t2, 0.0) - (1.5 - 2.0 * x)).abs() < 1e-12);
        assert!(velocity(&WAVE, phi1 + t2, 0.0) < 0.0);
    }

    #[test]
    fn regimes() {
        assert_eq!(heave_windows(1.6, &WAVE).regime, WindowRegime::T2Unbounded);
        assert_eq!(heave_windows(1.6, &WAVE).t2, None);
        assert_eq!(heave_windows(3.0, &WAVE).t1, None);
        // at x = A, T2 → period/2 + ... limit: finite branch ends at x → A with T2 → T·(π/2+π/2)/2π·... just check continuity of T1
        let a = heave_windows(1.4999999, &WAVE).t1.unwrap();
        let b = heave_windows(1.5, &WAVE).t1.unwrap();
        assert!((a - b).abs() < 1e-6);
    }
}
