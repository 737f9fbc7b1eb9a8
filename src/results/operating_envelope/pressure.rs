//! The pressure limit of the envelope: the largest heave at the study's period for which the
//! surge and swab of the string hanging in the slips keep the bottom-hole pressure inside the
//! pore–fracture window.
//!
//! With the bit at a depth above TD the string displaces the mud of the annulus above the
//! bit, and the mud below it passes the pressure change on to the bottom of the hole, where
//! the window is given: the BHP is the static BHP at TD (back pressure + ρ·g·TVD of TD) plus
//! the dynamic pressure at the bit of the string of that length.
//!
//! * The steady surge and swab at the heave's peak speed π·H/T (Burkhardt's effective
//!   velocity, [`crate::hydraulics::steady`]): the largest speed v* inside the window is
//!   bisected, and the heave limit at period T is v*·T/π — exactly, since the steady answer
//!   depends on the speed alone.
//! * The transient ([`crate::hydraulics::transient`]) driven by the simulator's node
//!   velocities of the pattern: the heave at which the BHP leaves the window is found by
//!   the secant method on the smaller margin, from the study's heave and a first guess that
//!   scales the study heave's dynamic pressure linearly; a few connections each. Where the
//!   transient runs it decides (the better model: it has the mud's compressibility and the
//!   string's stick phases and slips); elsewhere the steady answer stands.

use crate::domain::hydraulics::Hydraulics;
use crate::domain::{Study, Wave};
use crate::hydraulics::connection::{self, VelocityRecord};
use crate::hydraulics::steady::Model;
use crate::hydraulics::transient::VelocitySign;
use crate::simulation::{self, RunSpec, Sea};

use super::bridge::{simulator_rotation, Pattern};
use super::search::DepthModel;

/// The pressure window at the bottom of the hole and which of its sides the study gives.
#[derive(Clone, Debug)]
pub struct Window {
    pub hydraulics: Hydraulics,
    /// back pressure + ρ·g·TVD at TD [Pa]
    pub static_bhp_pa: f64,
    pub pore_given: bool,
    pub fracture_given: bool,
}

impl Window {
    /// The study's window, `None` when it gives neither side (the defaults are placeholders
    /// and veto nothing, as in [`crate::results::operability::window_given`]).
    pub fn of(study: &Study) -> Option<Window> {
        let (pore_given, fracture_given) = crate::results::operability::window_given(study);
        if !(pore_given || fracture_given) {
            return None;
        }
        let h = study.hydraulics.hydraulics.clone();
        let tvd = connection::tvd_at_bit(study);
        let static_bhp_pa = h.back_pressure_pa
            + crate::hydraulics::margins::hydrostatic_pressure(
                h.mud_density_kg_m3,
                study.gravity,
                tvd,
            );
        Some(Window {
            hydraulics: h,
            static_bhp_pa,
            pore_given,
            fracture_given,
        })
    }

    /// The smaller margin [Pa] with the dynamic pressure between `min_pa` and `max_pa` [Pa]:
    /// fracture − max BHP and min BHP − pore, of the sides given; positive inside.
    pub fn margin(&self, min_pa: f64, max_pa: f64) -> f64 {
        let h = &self.hydraulics;
        let surge = if self.fracture_given {
            h.fracture_pressure_pa_at_bit - (self.static_bhp_pa + max_pa)
        } else {
            f64::INFINITY
        };
        let swab = if self.pore_given {
            self.static_bhp_pa + min_pa - h.pore_pressure_pa_at_bit
        } else {
            f64::INFINITY
        };
        surge.min(swab)
    }
}

/// The steady model of the string at one bit depth (its hole and mud, the study's pipe end).
pub fn steady_model(cut: &Study) -> Result<Model, String> {
    connection::model(cut, cut.hydraulics.hydraulics.pipe_end).map_err(|e| e.to_string())
}

/// The fastest pipe speed [m/s] whose steady surge and swab keep the BHP inside `window`
/// (0 when the static BHP is outside already; `None` when it stays inside up to 50 m/s),
/// bisected to 0.1 % of the speed.
pub fn steady_speed_limit(model: &Model, window: &Window) -> Result<Option<f64>, String> {
    let inside = |v: f64| -> Result<bool, String> {
        let r = model.steady(v).map_err(|e| e.to_string())?;
        let (lo, hi) = if r.surge_pressure_pa >= r.swab_pressure_pa {
            (r.swab_pressure_pa, r.surge_pressure_pa)
        } else {
            (r.surge_pressure_pa, r.swab_pressure_pa)
        };
        Ok(window.margin(lo, hi) > 0.0)
    };
    if window.margin(0.0, 0.0) <= 0.0 {
        return Ok(Some(0.0));
    }
    let (mut lo, mut hi) = (0.0, 0.5);
    while inside(hi)? {
        lo = hi;
        hi *= 2.0;
        if hi > 50.0 {
            return Ok(None);
        }
    }
    while hi - lo > 1e-3 * hi {
        let mid = 0.5 * (lo + hi);
        if inside(mid)? {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(Some(lo))
}

/// The transient limit of one pattern at one depth.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TransientLimit {
    /// the largest heave found inside the window [m]; `None`: inside up to the cap
    pub max_heave_m: Option<f64>,
    /// connections simulated (and transients run)
    pub runs: usize,
}

/// The dynamic-pressure extremes at the bit (min, max) [Pa] of one connection of `pattern`
/// at `rpm` [rpm] in `wave` at the depth of `d`, driven by the simulator's node velocities;
/// `None` when the simulator's self-checks stop the run.
fn transient_extremes(
    d: &DepthModel,
    model: &Model,
    pattern: &Pattern,
    rpm: f64,
    wave: Wave,
    duration: f64,
) -> Result<Option<(f64, f64)>, String> {
    let spec = RunSpec::new(
        duration + 3.0 * (d.settings.output_interval + d.dt),
        simulator_rotation(pattern, rpm * crate::units::RAD_PER_S_PER_RPM),
        Sea::Regular(wave),
    );
    let options = simulation::RunOptions {
        node_velocities: true,
    };
    let r = match simulation::run_model_with(
        &d.model,
        &d.settings,
        &spec,
        d.dt,
        &d.cut.name,
        options,
    ) {
        Ok(r) => r,
        Err(simulation::SimulationError::Diverged { .. }) => return Ok(None),
        Err(e) => return Err(e.to_string()),
    };
    let nv = r
        .node_velocities
        .ok_or_else(|| "the simulator kept no node velocities".to_string())?;
    let record = VelocityRecord::from_node_major(
        &nv.node_md_m,
        &nv.time_s,
        &nv.velocity_m_s,
        VelocitySign::PositiveDown,
    )
    .ok_or_else(|| "the simulator's node velocities are not an even record".to_string())?;
    let statistics_from = wave.period.min(0.25 * duration);
    let t = connection::connection_bhp(
        &d.cut,
        model,
        &record.view(),
        duration,
        statistics_from,
        crate::results::hydraulics::TRACE_INTERVAL_S,
    )
    .map_err(|e| e.to_string())?;
    Ok(Some((t.min_pa, t.max_pa)))
}

/// The largest heave [m] at the period of `wave` for which the transient BHP of `pattern`
/// at `rpm` [rpm] stays inside `window`, searched from the study's heave `wave.height` up
/// to `cap` [m] (secant on the smaller margin, at most six connections, to `resolution`
/// [m]). `Ok(None)` in the limit: inside the window up to the cap.
#[allow(clippy::too_many_arguments)]
pub fn transient_limit(
    d: &DepthModel,
    model: &Model,
    window: &Window,
    pattern: &Pattern,
    rpm: f64,
    wave: Wave,
    duration: f64,
    cap: f64,
    resolution: f64,
) -> Result<TransientLimit, String> {
    let mut runs = 0;
    let mut margin = |height: f64| -> Result<Option<f64>, String> {
        runs += 1;
        let w = Wave { height, ..wave };
        Ok(transient_extremes(d, model, pattern, rpm, w, duration)?
            .map(|(lo, hi)| window.margin(lo, hi)))
    };
    let static_margin = window.margin(0.0, 0.0);
    if static_margin <= 0.0 {
        return Ok(TransientLimit {
            max_heave_m: Some(0.0),
            runs,
        });
    }
    // (heave, margin) inside and outside the window
    let mut inside: Option<(f64, f64)> = None;
    let mut outside: Option<(f64, f64)> = None;
    let h0 = wave.height;
    let mut next = match margin(h0)? {
        // the simulator could not run the study's heave: try half of it
        None => {
            outside = Some((h0, -static_margin));
            0.5 * h0
        }
        Some(m) => {
            if m > 0.0 {
                inside = Some((h0, m));
            } else {
                outside = Some((h0, m));
            }
            // the dynamic pressure scaled with the heave to the nearer side of the window
            let used = static_margin - m;
            if used > 0.0 {
                h0 * static_margin / used
            } else {
                cap
            }
        }
    };
    for _ in 0..5 {
        next = next.clamp(resolution, cap);
        if let (Some((a, _)), Some((b, _))) = (inside, outside) {
            if (b - a).abs() <= resolution.max(0.02 * a) {
                break;
            }
            next = next.clamp(a.min(b), a.max(b));
        }
        match margin(next)? {
            Some(m) if m > 0.0 => {
                if inside.is_none_or(|(a, _)| next > a) {
                    inside = Some((next, m));
                }
                if next >= cap - 1e-12 {
                    return Ok(TransientLimit {
                        max_heave_m: None,
                        runs,
                    });
                }
            }
            Some(m) => {
                if outside.is_none_or(|(b, _)| next < b) {
                    outside = Some((next, m));
                }
            }
            None => {
                if outside.is_none_or(|(b, _)| next < b) {
                    outside = Some((next, -static_margin));
                }
            }
        }
        next = match (inside, outside) {
            // regula falsi between the bracket's ends
            (Some((a, ma)), Some((b, mb))) => a + (b - a) * ma / (ma - mb),
            // no heave inside yet: halve
            (None, Some((b, _))) => 0.5 * b,
            // no heave outside yet: double
            (Some((a, _)), None) => 2.0 * a,
            (None, None) => 0.5 * h0,
        };
    }
    Ok(TransientLimit {
        max_heave_m: Some(inside.map_or(0.0, |(a, _)| a)),
        runs,
    })
}
