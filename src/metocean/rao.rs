//! Vessel heave response amplitude operator: rig-floor heave amplitude per wave amplitude
//! [m/m] against wave period.
//!
//! Two forms, read one way by the spectral statistics ([`super::spectrum`]) and by the
//! time-domain simulator's irregular sea (`simulation::sea`):
//!
//! * a table of (period, ratio), linear in period between points and constant beyond the
//!   first and last points (a measured or computed RAO, e.g. from a diffraction code);
//! * a one-degree-of-freedom oscillator |H| = 1/√((1 − r²)² + (2ζr)²), r = T_n/T, the
//!   mass–spring–damper response to a wave force that follows the wave elevation. An
//!   idealisation: it has no cancellation periods, no coupling with pitch and roll, and
//!   linear damping where a semi's heave damping is mostly viscous (Faltinsen 1990, *Sea
//!   Loads on Ships and Offshore Structures*, ch. 7). It is what a concept study can use
//!   before the rig's own RAO is known.

pub use crate::domain::sea::Rao;

/// Natural heave period of the default semi-submersible [s]. Drilling semis are designed
/// with the heave natural period above the wave-energy band (Faltinsen 1990, *Sea Loads on
/// Ships and Offshore Structures*), about 20 s or more; DNV-RP-C205 (2010) Table 7-1 lists
/// 20–50 s as typical for semi-submersibles. For scale, the floating-wind OC4-DeepCwind semi
/// has 17.3 s (0.0578 Hz, Robertson et al. 2014, OC4 Phase II results, Fig. 3).
pub const SEMI_HEAVE_NATURAL_PERIOD_S: f64 = 20.0;

/// Heave damping ratio ζ of the default semi-submersible [-]: 0.25, a resonant peak of
/// 1/(2ζ) = 2.0 m/m at the natural period. An engineering choice, not a fitted value:
/// semi heave RAOs peak at about 1.5–3 m/m near resonance, set by viscous (drag) damping
/// of the pontoons and heave plates, which a linear ζ only mimics. Replace it with the
/// rig's RAO table when one is available.
pub const SEMI_HEAVE_DAMPING_RATIO: f64 = 0.25;

impl Default for Rao {
    /// The 1-DOF harsh-environment semi-submersible: T_n = [`SEMI_HEAVE_NATURAL_PERIOD_S`],
    /// ζ = [`SEMI_HEAVE_DAMPING_RATIO`].
    fn default() -> Self {
        Rao::OneDof {
            natural_period_s: SEMI_HEAVE_NATURAL_PERIOD_S,
            damping_ratio: SEMI_HEAVE_DAMPING_RATIO,
        }
    }
}

/// Why an RAO cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RaoError {
    #[error("the RAO table is empty")]
    Empty,
    #[error("RAO point {index}: period {period} s is not a finite number greater than zero")]
    BadPeriod { index: usize, period: f64 },
    #[error("RAO point {index}: period {period} s does not follow {previous} s (periods must increase strictly)")]
    NotIncreasing {
        index: usize,
        period: f64,
        previous: f64,
    },
    #[error("RAO point {index}: ratio {ratio} is not a finite number of at least zero")]
    BadRatio { index: usize, ratio: f64 },
    #[error("natural period {0} s is not a finite number greater than zero")]
    BadNaturalPeriod(f64),
    #[error("damping ratio {0} is not a finite number greater than zero")]
    BadDampingRatio(f64),
}

impl Rao {
    /// A checked table: at least one point, finite periods > 0 strictly increasing, finite
    /// ratios ≥ 0. `points`: (period [s], ratio [m/m]).
    pub fn table(points: Vec<(f64, f64)>) -> Result<Rao, RaoError> {
        if points.is_empty() {
            return Err(RaoError::Empty);
        }
        for (index, &(period, ratio)) in points.iter().enumerate() {
            if !(period.is_finite() && period > 0.0) {
                return Err(RaoError::BadPeriod { index, period });
            }
            if index > 0 {
                let previous = points[index - 1].0;
                if period <= previous {
                    return Err(RaoError::NotIncreasing {
                        index,
                        period,
                        previous,
                    });
                }
            }
            if !(ratio.is_finite() && ratio >= 0.0) {
                return Err(RaoError::BadRatio { index, ratio });
            }
        }
        Ok(Rao::Table(points))
    }

    /// A checked 1-DOF RAO: `natural_period_s` T_n [s] > 0, `damping_ratio` ζ [-] > 0 (ζ = 0
    /// would be infinite at resonance).
    pub fn one_dof(natural_period_s: f64, damping_ratio: f64) -> Result<Rao, RaoError> {
        if !(natural_period_s.is_finite() && natural_period_s > 0.0) {
            return Err(RaoError::BadNaturalPeriod(natural_period_s));
        }
        if !(damping_ratio.is_finite() && damping_ratio > 0.0) {
            return Err(RaoError::BadDampingRatio(damping_ratio));
        }
        Ok(Rao::OneDof {
            natural_period_s,
            damping_ratio,
        })
    }

    /// The rig follows the wave: a ratio of 1 at every period.
    pub fn unity() -> Rao {
        Rao::Table(vec![(1.0, 1.0)])
    }

    /// Heave amplitude per wave amplitude [m/m] at wave period `period` [s].
    ///
    /// # Examples
    ///
    /// ```
    /// use stickslip::metocean::rao::Rao;
    /// // at resonance |H| = 1/(2ζ): ζ = 0.25 gives 2 m/m
    /// let rao = Rao::OneDof { natural_period_s: 20.0, damping_ratio: 0.25 };
    /// assert!((rao.amplitude(20.0) - 2.0).abs() < 1e-12);
    /// // a table is linear between its points: halfway from 0.2 to 0.6 is 0.4
    /// let table = Rao::Table(vec![(10.0, 0.2), (20.0, 0.6)]);
    /// assert!((table.amplitude(15.0) - 0.4).abs() < 1e-12);
    /// ```
    pub fn amplitude(&self, period: f64) -> f64 {
        match self {
            Rao::Table(points) => table_amplitude(points, period),
            Rao::OneDof {
                natural_period_s,
                damping_ratio,
            } => one_dof_squared(natural_period_s / period, *damping_ratio).sqrt(),
        }
    }

    /// Whether this RAO is an idealisation (the 1-DOF model) rather than the rig's own table.
    pub fn is_idealisation(&self) -> bool {
        matches!(self, Rao::OneDof { .. })
    }
}

/// |H|² of the 1-DOF oscillator at frequency ratio `r` = T_n/T [-], damping ratio `zeta` [-]:
/// 1/((1 − r²)² + (2ζr)²). 1 at r = 0 (very long waves), 0 as r → ∞.
#[inline]
pub fn one_dof_squared(r: f64, zeta: f64) -> f64 {
    let a = 1.0 - r * r;
    let b = 2.0 * zeta * r;
    1.0 / (a * a + b * b)
}

/// Ratio [m/m] at `period` [s] from `points` (period [s], ratio [m/m]) sorted by period:
/// linear between points, the end values beyond the ends, 1 for an empty table. O(log n).
pub fn table_amplitude(points: &[(f64, f64)], period: f64) -> f64 {
    match points {
        [] => 1.0,
        [(_, r)] => *r,
        [first, .., last] => {
            if period <= first.0 {
                return first.1;
            }
            if period >= last.0 {
                return last.1;
            }
            // first index with a period ≥ `period`: 1 ≤ k ≤ len − 1 here
            let k = points.partition_point(|p| p.0 < period);
            let (p0, r0) = points[k - 1];
            let (p1, r1) = points[k];
            // the weight first: (r1 − r0)·(period − p0) can overflow for a ratio near f64::MAX
            // where the interpolated value itself is finite
            let w = (period - p0) / (p1 - p0);
            r0 * (1.0 - w) + r1 * w
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_dof_limits_and_resonance() {
        let rao = Rao::default();
        assert!(rao.is_idealisation());
        // resonance: r = 1, |H| = 1/(2ζ) = 1/(2·0.25) = 2
        assert!((rao.amplitude(20.0) - 2.0).abs() < 1e-12);
        // long waves: T = 2000 s, r = 0.01: |H| = 1/√((1 − 1e-4)² + (0.005)²)
        //  = 1/√(0.99980001 + 0.000025) = 1.0000875 (by hand)
        assert!((rao.amplitude(2000.0) - 1.000_087_5).abs() < 1e-7);
        assert!((rao.amplitude(1e9) - 1.0).abs() < 1e-12);
        // short waves: T = 10 s, r = 2: |H| = 1/√((1 − 4)² + (2·0.25·2)²) = 1/√10 = 0.316228
        assert!((rao.amplitude(10.0) - 0.316_227_8).abs() < 1e-7);
        // and it dies away, |H| ~ 1/r² = 1/2500 at T = 0.4 s
        assert!((rao.amplitude(0.4) * 2500.0 - 1.0).abs() < 1e-3);
        // ζ = 0.1: peak 5
        let light = Rao::one_dof(18.0, 0.1).unwrap();
        assert!((light.amplitude(18.0) - 5.0).abs() < 1e-12);
    }

    #[test]
    fn table_interpolates_linearly_and_clamps() {
        let rao = Rao::table(vec![(5.0, 0.1), (10.0, 0.3), (20.0, 1.5), (30.0, 1.0)]).unwrap();
        assert!(!rao.is_idealisation());
        // inside: 12.5 s is a quarter of the way from 10 to 20 s: 0.3 + 0.25·1.2 = 0.6
        assert!((rao.amplitude(12.5) - 0.6).abs() < 1e-12);
        // falling segment: 25 s is halfway from 1.5 to 1.0: 1.25
        assert!((rao.amplitude(25.0) - 1.25).abs() < 1e-12);
        // on the points themselves
        assert_eq!(rao.amplitude(10.0), 0.3);
        assert_eq!(rao.amplitude(20.0), 1.5);
        // beyond the ends: the end values
        assert_eq!(rao.amplitude(1.0), 0.1);
        assert_eq!(rao.amplitude(5.0), 0.1);
        assert_eq!(rao.amplitude(30.0), 1.0);
        assert_eq!(rao.amplitude(400.0), 1.0);
        // one point: constant; no points: 1
        assert_eq!(table_amplitude(&[(12.0, 0.7)], 3.0), 0.7);
        assert_eq!(table_amplitude(&[], 3.0), 1.0);
        assert_eq!(Rao::unity().amplitude(7.3), 1.0);
    }

    #[test]
    fn bad_tables_and_oscillators_are_refused() {
        assert_eq!(Rao::table(vec![]), Err(RaoError::Empty));
        assert!(matches!(
            Rao::table(vec![(10.0, 0.1), (10.0, 0.2)]),
            Err(RaoError::NotIncreasing { index: 1, .. })
        ));
        assert!(matches!(
            Rao::table(vec![(10.0, 0.1), (8.0, 0.2)]),
            Err(RaoError::NotIncreasing { index: 1, .. })
        ));
        assert!(matches!(
            Rao::table(vec![(10.0, -0.1)]),
            Err(RaoError::BadRatio { index: 0, .. })
        ));
        assert!(matches!(
            Rao::table(vec![(f64::NAN, 0.1)]),
            Err(RaoError::BadPeriod { index: 0, .. })
        ));
        assert!(matches!(
            Rao::table(vec![(0.0, 0.1)]),
            Err(RaoError::BadPeriod { index: 0, .. })
        ));
        assert_eq!(Rao::one_dof(20.0, 0.0), Err(RaoError::BadDampingRatio(0.0)));
        assert_eq!(
            Rao::one_dof(-1.0, 0.2),
            Err(RaoError::BadNaturalPeriod(-1.0))
        );
    }
}
