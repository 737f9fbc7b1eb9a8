//! Operability on the envelope: a sea state of the site is operable for a concept at a bit
//! depth when its design heave (the most probable largest of the stay in the slips, at its
//! zero-crossing period, as in [`crate::results::operability`]) lies inside the concept's
//! heave limit there — no axial slip at the concept's speed, and the bottom-hole pressure
//! inside the window. A heave in which the BHP leaves the window is operable for no
//! concept and for no rotation alike, so it is never counted as gained. Eq. 5.30's verdict at
//! the same depth stands beside it (the thesis's criterion with the depth's x_crit and
//! twist), with the same pressure rule, so that only the stick-slip criterion differs.

use serde::{Deserialize, Serialize};

use super::bridge::Pattern;
use crate::metocean::operability::{requirement, Criterion, Requirement, StateHeave};

/// One simulated point of a heave-limit curve.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct CurvePoint {
    /// [s]
    pub period_s: f64,
    /// the largest heave without an axial slip [m]
    pub heave_m: f64,
    /// no slip up to the top of the search: the limit is at least `heave_m`
    pub capped: bool,
}

/// A heave limit simulated at several heave periods, linear between them and held beyond
/// the ends: the stick-slip limit of a pattern at a speed, or the heave at which the BHP
/// leaves the window. The limit is simulated at each point, not scaled from one: with
/// rotation it collapses where the heave period is near twice the string's first
/// torsional period (the wall friction's torque is modulated twice per heave cycle, as the
/// axial speed swings through zero), which no scaling law of one point shows.
#[derive(Clone, Debug, Default, Serialize, Deserialize, PartialEq)]
pub struct LimitCurve {
    /// by increasing period
    pub points: Vec<CurvePoint>,
}

impl LimitCurve {
    /// The neighbouring points of `period` [s] and the weight of the upper one.
    fn around(&self, period: f64) -> Option<(CurvePoint, CurvePoint, f64)> {
        let p = &self.points;
        let first = *p.first()?;
        let last = *p.last()?;
        if period <= first.period_s {
            return Some((first, first, 0.0));
        }
        if period >= last.period_s {
            return Some((last, last, 0.0));
        }
        let k = p.partition_point(|q| q.period_s <= period);
        let (a, b) = (p[k - 1], p[k]);
        let w = (period - a.period_s) / (b.period_s - a.period_s);
        Some((a, b, w))
    }

    /// The limit [m] at `period` [s] (a point at the top counts at the top).
    pub fn at(&self, period: f64) -> f64 {
        match self.around(period) {
            Some((a, b, w)) => a.heave_m + w * (b.heave_m - a.heave_m),
            None => 0.0,
        }
    }

    /// The limit at the point of `period` [s], if the curve has one there.
    pub fn point(&self, period: f64) -> Option<CurvePoint> {
        self.points
            .iter()
            .copied()
            .find(|p| (p.period_s - period).abs() < 1e-9)
    }

    /// Whether a heave of `height` [m] at `period` [s] lies inside the limit. Between two
    /// points at the top of the search there is no limit: the sea states above the top are
    /// at most [`super::CAP_QUANTILE`]'s remainder of the year.
    pub fn admits(&self, height: f64, period: f64) -> bool {
        match self.around(period) {
            Some((a, b, _)) if a.capped && b.capped => true,
            Some(_) => height <= self.at(period),
            None => false,
        }
    }
}

/// What one concept brings to the sea states at one depth.
#[derive(Clone, Copy, Debug)]
pub struct ConceptAtDepth<'a> {
    /// its heave limit (no slip at its speed; its fallback where it cannot turn the string)
    pub stick_slip: &'a LimitCurve,
    /// [rpm]
    pub deliverable_rpm: f64,
    /// passes the checks that do not depend on the sea
    pub feasible: bool,
    pub pattern: Pattern,
}

/// The sea states at one depth.
#[derive(Clone, Copy, Debug)]
pub struct DepthAtSite<'a> {
    pub none: &'a LimitCurve,
    /// the heave at which the BHP leaves the window (any pattern); `None`: no limit
    pub pressure: Option<&'a LimitCurve>,
    /// eq. 5.30's criterion at this depth
    pub criterion: Criterion,
}

/// Shares of the year at one depth [-].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct DepthShares {
    pub no_rotation: f64,
    pub no_rotation_eq530: f64,
    /// states whose design heave puts the BHP outside the window
    pub pressure_limited: f64,
    /// per concept, in order
    pub concepts: Vec<f64>,
    pub concepts_eq530: Vec<f64>,
}

/// Operable shares of the site's `states` at one depth for no rotation and each of
/// `concepts`.
pub fn shares(
    states: &[StateHeave],
    depth: &DepthAtSite<'_>,
    concepts: &[ConceptAtDepth],
) -> DepthShares {
    let mut out = DepthShares {
        concepts: vec![0.0; concepts.len()],
        concepts_eq530: vec![0.0; concepts.len()],
        ..DepthShares::default()
    };
    for s in states {
        let p = s.state.probability;
        if p <= 0.0 {
            continue;
        }
        let height = 2.0 * s.design.amplitude_m;
        let tz = s.heave.zero_crossing_period_s;
        let pressure_ok = depth.pressure.is_none_or(|m| m.admits(height, tz));
        if !pressure_ok {
            out.pressure_limited += p;
        }
        if pressure_ok && depth.none.admits(height, tz) {
            out.no_rotation += p;
        }
        let req = requirement(s.design.amplitude_m, tz, &depth.criterion);
        if pressure_ok && req.met_without_rotation() {
            out.no_rotation_eq530 += p;
        }
        for (k, c) in concepts.iter().enumerate() {
            if pressure_ok && c.stick_slip.admits(height, tz) {
                out.concepts[k] += p;
            }
            if pressure_ok && eq530_operable(&req, c, tz, &depth.criterion) {
                out.concepts_eq530[k] += p;
            }
        }
    }
    out
}

/// Eq. 5.30's verdict for a concept in one state: no rotation needed, or the concept passes
/// its sea-independent checks and delivers the minimum speed; a stop-and-restore pattern
/// must also stop and restore the twist within a quarter of the heave period (the swivel
/// sub's activation budget).
fn eq530_operable(
    req: &Requirement,
    c: &ConceptAtDepth<'_>,
    tz: f64,
    criterion: &Criterion,
) -> bool {
    match *req {
        Requirement::NoRotation => true,
        Requirement::Undetermined => false,
        Requirement::MinimumRpm(r) => {
            let speed = c.deliverable_rpm * crate::units::RAD_PER_S_PER_RPM;
            let budget = match c.pattern {
                Pattern::StopRestore { stop_s } if speed > 0.0 => {
                    stop_s + criterion.restore_fraction * criterion.twist_rad / speed <= tz / 4.0
                }
                Pattern::StopRestore { .. } => false,
                _ => true,
            };
            c.feasible && r <= c.deliverable_rpm && budget
        }
    }
}

/// The periods of a heave-limit curve: `count` (at least 5) evenly spread between the 1st
/// and the 99th percentile of the site's zero-crossing periods (weighted by probability; ±20 %
/// around a single one), with the study's `period0` [s] in place of the nearest where it lies
/// within 5 % of one, else beside them.
pub fn curve_periods(states: &[StateHeave], count: usize, period0: f64) -> Vec<f64> {
    let mut tz: Vec<(f64, f64)> = states
        .iter()
        .filter(|s| s.state.probability > 0.0)
        .map(|s| (s.heave.zero_crossing_period_s, s.state.probability))
        .filter(|(t, _)| t.is_finite() && *t > 0.0)
        .collect();
    tz.sort_by(|a, b| a.0.total_cmp(&b.0));
    let total: f64 = tz.iter().map(|x| x.1).sum();
    let quantile = |q: f64| {
        let mut sum = 0.0;
        for (t, p) in &tz {
            sum += p;
            if sum >= q * total {
                return Some(*t);
            }
        }
        tz.last().map(|x| x.0)
    };
    let (lo, hi) = match (quantile(0.01), quantile(0.99)) {
        (Some(lo), Some(hi)) if hi - lo > 1e-6 * hi => (lo, hi),
        (Some(t), _) => (0.8 * t, 1.2 * t),
        _ => (0.8 * period0, 1.2 * period0),
    };
    let n = count.max(5);
    let mut out: Vec<f64> = (0..n)
        .map(|k| lo + (hi - lo) * k as f64 / (n - 1) as f64)
        .collect();
    let nearest = out
        .iter()
        .enumerate()
        .min_by(|a, b| (a.1 - period0).abs().total_cmp(&(b.1 - period0).abs()))
        .map(|(k, t)| (k, *t));
    match nearest {
        Some((k, t)) if (t - period0).abs() <= 0.05 * period0 => out[k] = period0,
        _ => out.push(period0),
    }
    out.sort_by(f64::total_cmp);
    out
}
