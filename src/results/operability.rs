//! Operability of a study's concepts at its site: every sea state of the site through the
//! vessel's RAO to a design heave, the mechanics core's criterion on it, each concept's
//! deliverable speed and sea-state-dependent checks, the persistence of a hindcast, the
//! waiting on weather each concept saves, and a time-domain spot check at the edge of each
//! concept's operable region.
//!
//! Conventions (they are how a result can be checked by hand):
//!
//! * a sea state is operable for a concept when no rotation is needed (x_crit ≥ 2a), or the
//!   concept delivers the required speed and passes every check there; a concept that fails
//!   a check that does not depend on the sea (torque, tong capacity, pumps) is operable only
//!   where no rotation is needed;
//! * and, for every concept and for no rotation alike, only when the bottom-hole pressure
//!   stays inside the pore–fracture window: the steady surge and swab
//!   ([`crate::hydraulics::steady`], the study's hole, mud and pipe end) at the state's design
//!   heave peak speed v = a·2π/T_z (the design amplitude a moving harmonically at the heave's
//!   zero-crossing period) on top of the static BHP must stay above the pore and below the
//!   fracture pressure ([`pressure_check`]), on the sides of the window the study gives
//!   itself (the default window is a placeholder and vetoes nothing). The steady estimate follows a rigid pipe, so it
//!   is the same for every concept: rotation does not enter it; what a concept loses to it
//!   is the share of the states it would otherwise work in (`pressure_limited_share`). The
//!   operability-against-speed curve is the stick-slip criterion alone;
//! * a concept's deliverable speed is the fastest it turns the string as sized, as its
//!   model says ([`crate::concepts::Deliverable`]): the PDM stack's output speed (capped
//!   where its rated power runs out at the required torque), the rotating IRN's RKB speed
//!   (capped by its power and by the top drive's spin-in margin), the top-drive speed the
//!   swivel sub passes through, a custom concept's speed (capped by its power);
//! * a concept that stops and restores (the swivel sub, a custom `stop_restore`) has its
//!   activation budget re-evaluated per sea state with the state's T_z: stop + restore time
//!   at the deliverable speed ≤ T_z/4;
//! * mean waits come from a hindcast's record (W consecutive operable hours, [`crate::metocean::persistence`]),
//!   and the waiting on weather a concept saves per well is (no-rotation wait − its wait) ×
//!   trips per well, costed at the rig rate.

use std::collections::{BTreeMap, HashMap};

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::concepts::{CheckKind, Concept, ConceptResults};
use crate::domain::operability::{CriticalBasis, OperabilitySettings, RaoSource, Site};
use crate::domain::Study;
use crate::mechanics::MechanicsResult;
use crate::metocean::operability::{
    assess, heave_of_states, limiting_hs, monthly_operability_by, operability_vs_rpm,
    AssessedState, Criterion, LimitingHs, MonthlyOperability, OperabilityPoint, Requirement,
    SeaState,
};
use crate::metocean::persistence::{mean_wait, Record};
use crate::metocean::rao::Rao;
use crate::metocean::scatter::kvitebjorn;
use crate::metocean::spectrum::dnv_gamma;
use crate::units::RAD_PER_S_PER_RPM;

/// Which kind of site.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum SiteKind {
    Kvitebjorn,
    Scatter,
    Hindcast,
}

/// The site as analysed.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct SiteSummary {
    pub kind: SiteKind,
    /// the CSV file, for a scatter or a hindcast
    pub file: Option<String>,
    /// sea-state cells (per month where months are given)
    pub cells: usize,
    pub has_months: bool,
}

/// The vessel's RAO as used, and a curve of it for the report.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct RaoSummary {
    pub source: RaoSource,
    pub rao: Rao,
    pub file: Option<String>,
    /// a one-degree-of-freedom model: no heave cancellation, so it over-predicts the
    /// response to short waves
    pub idealisation: bool,
    /// (wave period [s], heave per wave amplitude [m/m]) from 2 to 40 s
    pub curve: Vec<(f64, f64)>,
}

/// One sea state with its heave and requirement (the `sea_states` of the JSON contract).
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct SeaStateRow {
    pub hs_m: f64,
    pub tp_s: f64,
    /// all-year probability [-]
    pub probability: f64,
    pub month: Option<u8>,
    pub gamma: f64,
    /// 4√m₀ of the rig's heave [m]
    pub heave_significant_m: f64,
    /// T_z of the rig's heave [s]
    pub heave_tz_s: f64,
    /// the most probable largest heave amplitude of the stay in slips [m]
    pub design_amplitude_m: f64,
    /// the rotary speed the criterion asks for [rpm]; `None` when no rotation is needed (or
    /// the thesis grid finds no window: see `requirement`)
    pub required_rpm: Option<f64>,
    pub requirement: Requirement,
    /// design heave peak speed a·2π/T_z [m/s]
    #[serde(default)]
    pub design_heave_speed_m_s: f64,
    /// the steady surge at that speed, the study's pipe end (the swab is its negative) [Pa]
    #[serde(default)]
    pub steady_surge_pa: f64,
    /// static BHP ± the steady surge stays inside the sides of the pore–fracture window
    /// the study gives (true when it gives neither: the check is then not applied)
    #[serde(default = "inside")]
    pub pressure_inside_window: bool,
}

fn inside() -> bool {
    true
}

/// A concept at the site (the `concepts` of the JSON contract).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct ConceptSite {
    pub name: String,
    /// the fastest rotary speed it delivers as sized [rpm]
    pub rpm_capacity: f64,
    /// the checks that do not depend on the sea and fail (then operable only where no
    /// rotation is needed)
    pub failing_sea_independent_checks: Vec<CheckKind>,
    /// all-year share of sea states operable (stick-slip and pressure) [-]
    pub operability: f64,
    /// all-year share of sea states the stick-slip criterion allows but the bottom-hole
    /// pressure leaves the window in [-]
    #[serde(default)]
    pub pressure_limited_share: f64,
    /// the same with the other critical-displacement basis [-]
    pub operability_other_basis: f64,
    pub monthly: Vec<MonthlyOperability>,
    /// the largest operable H_s per T_p column
    pub limiting_hs_m: Vec<LimitingHs>,
    /// mean wait per operation for a window, with a hindcast [h]
    pub mean_wait_h: Option<f64>,
    /// waiting on weather saved per well against no rotation, with a hindcast [h]
    pub wait_saved_h_per_well: Option<f64>,
    /// … at the rig rate [USD]
    pub wait_saved_usd_per_well: Option<f64>,
}

/// The quasi-static verdict against the simulator at one sea state.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct SpotCheck {
    pub concept: String,
    pub hs_m: f64,
    pub tp_s: f64,
    pub probability: f64,
    /// the quasi-static criterion calls the state operable for the concept
    pub operable: bool,
    pub connections: usize,
    /// share of the simulated connections with an axial slip at the BHA [-]
    pub connections_with_slip: f64,
    /// the simulator agrees: no slip where operable, a slip where not
    pub agrees: bool,
}

/// Why the spot check did not run.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum SpotCheckSkipped {
    /// turned off (`operability.spot_check_connections: 0`)
    Off,
    /// the simulator could not run the study
    SimulatorFailed { reason: String },
}

/// Operability of every concept at the study's site.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct OperabilityResult {
    pub site: SiteSummary,
    pub rao: RaoSummary,
    pub time_in_slips_s: f64,
    pub window_h: f64,
    pub basis: CriticalBasis,
    /// x_crit of the basis used, and of the other one [m]
    pub critical_displacement_m: f64,
    pub critical_displacement_other_basis_m: f64,
    pub twist_rad: f64,
    pub restore_fraction: f64,
    pub sea_states: Vec<SeaStateRow>,
    /// share of sea states that need no rotation and keep the BHP inside the window:
    /// today's practice [-]
    pub no_rotation_operability: f64,
    /// share of sea states that need no rotation but leave the BHP outside the window [-]
    #[serde(default)]
    pub no_rotation_pressure_limited_share: f64,
    /// why the pressure check did not run (every state then counts as inside the window)
    #[serde(default)]
    pub pressure_check_skipped: Option<String>,
    pub no_rotation_monthly: Vec<MonthlyOperability>,
    /// operability against the rotary speed delivered, 0–400 rpm
    pub operability_vs_rpm: Vec<OperabilityPoint>,
    pub concepts: Vec<ConceptSite>,
    /// hours of the hindcast record
    pub hours: Option<f64>,
    /// mean wait per operation without rotation, with a hindcast [h]
    pub no_rotation_mean_wait_h: Option<f64>,
    pub trips_per_well: f64,
    pub rig_rate_usd_per_day: f64,
    pub spot_checks: Vec<SpotCheck>,
    pub spot_check_skipped: Option<SpotCheckSkipped>,
}

/// Why operability cannot be computed.
#[derive(Debug, thiserror::Error)]
pub enum OperabilityError {
    #[error("persistence: {0}")]
    Persistence(String),
}

/// The checks of `c` that do not depend on the sea and fail. Speed and power are not among
/// them: they set the deliverable speed instead.
pub fn failing_sea_independent_checks(c: &Concept) -> Vec<CheckKind> {
    c.checks
        .iter()
        .filter(|k| !(k.kind.is_speed() || k.kind.is_power() || k.kind.depends_on_sea()))
        .filter(|k| !k.pass)
        .map(|k| k.kind)
        .collect()
}

/// The sea states of the site with their γ.
pub fn sea_states(settings: &OperabilitySettings) -> Vec<SeaState> {
    let gamma = |hs: f64, tp: f64| settings.gamma.unwrap_or_else(|| dnv_gamma(hs, tp));
    match &settings.site {
        Site::Kvitebjorn => kvitebjorn().sea_states(gamma),
        Site::Scatter { diagram, .. } => diagram.sea_states(gamma),
        Site::Hindcast { hindcast, .. } => hindcast.scatter.sea_states(gamma),
    }
}

/// The RAO over 2–40 s, for a chart.
fn rao_curve(rao: &Rao) -> Vec<(f64, f64)> {
    (0..=152)
        .map(|k| {
            let t = 2.0 + 0.25 * k as f64;
            (t, rao.amplitude(t))
        })
        .collect()
}

/// The RAO as the simulator's table: the 1-DOF model sampled every 0.1 s from 1 to 60 s
/// (linear between the samples: under 0.1 % from the model on the base case's spectrum).
pub fn rao_table(rao: &Rao) -> Vec<(f64, f64)> {
    match rao {
        Rao::Table(t) => t.clone(),
        Rao::OneDof { .. } => (10..=600)
            .map(|k| {
                let t = 0.1 * k as f64;
                (t, rao.amplitude(t))
            })
            .collect(),
    }
}

/// Operability of a concept: whether each assessed state is operable.
struct Judge {
    rpm: f64,
    sea_ok: bool,
    /// a concept that stops and restores: stop + restore time at the deliverable speed
    /// [s], against T_z/4
    activation_s: Option<f64>,
    /// how the simulator turns the string for the concept
    pattern: crate::concepts::RotationPattern,
}

impl Judge {
    fn operable(&self, s: &AssessedState) -> bool {
        match s.requirement {
            Requirement::NoRotation => true,
            Requirement::Undetermined => false,
            Requirement::MinimumRpm(r) => {
                self.sea_ok
                    && r <= self.rpm
                    && self
                        .activation_s
                        .is_none_or(|t| t <= s.heave.zero_crossing_period_s / 4.0)
            }
        }
    }
}

fn share(states: &[AssessedState], ok: impl Fn(&AssessedState) -> bool) -> f64 {
    states
        .iter()
        .filter(|s| ok(s))
        .map(|s| s.state.probability)
        // from +0: an empty f64 sum is −0, which would print as "-0.0 %"
        .fold(0.0, |a, p| a + p)
}

/// The limiting H_s per T_p column for a judged concept (as [`limiting_hs`] does for a speed).
fn limits(states: &[AssessedState], ok: impl Fn(&AssessedState) -> bool) -> Vec<LimitingHs> {
    // the same column logic with the concept's judgement: mark states as "met at 1 rpm"
    let marked: Vec<AssessedState> = states
        .iter()
        .map(|s| AssessedState {
            requirement: if ok(s) {
                Requirement::NoRotation
            } else {
                Requirement::Undetermined
            },
            ..*s
        })
        .collect();
    limiting_hs(&marked, 0.0)
}

fn key(hs: f64, tp: f64) -> (u64, u64) {
    (hs.to_bits(), tp.to_bits())
}

/// The hindcast's mean wait for a window of `window_s` with the cells `operable` says.
fn wait(
    settings: &OperabilitySettings,
    operable: &HashMap<(u64, u64), bool>,
) -> Result<Option<f64>, OperabilityError> {
    let Site::Hindcast { hindcast, .. } = &settings.site else {
        return Ok(None);
    };
    let record: Record =
        hindcast.record(|hs, tp| operable.get(&key(hs, tp)).copied().unwrap_or(false));
    let steps = record.window_steps(settings.window_s / 3600.0);
    let p = mean_wait(&record, steps).map_err(|e| OperabilityError::Persistence(e.to_string()))?;
    Ok(p.mean_wait_h)
}

/// The bottom-hole pressure of one sea state by the steady surge and swab.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct StatePressure {
    /// design heave peak speed a·2π/T_z [m/s]
    pub peak_speed_m_s: f64,
    /// steady surge at that speed [Pa] (the swab is its negative)
    pub surge_pa: f64,
    /// static BHP + surge < fracture and static BHP − surge > pore
    pub inside_window: bool,
}

/// Design heave peak speed v = a·ω = a·2π/T_z [m/s] of a harmonic heave of the design
/// amplitude `amplitude_m` a [m] at the zero-crossing period `tz_s` T_z [s]; 0 for a
/// non-positive period.
///
/// # Examples
/// ```
/// // 1.75 m at 12 s: 1.75·2π/12 = 0.916298 m/s (the thesis's 3.5 m / 12 s heave)
/// let v = stickslip::results::operability::design_heave_speed(1.75, 12.0);
/// assert!((v - 0.916298).abs() < 1e-6);
/// ```
pub fn design_heave_speed(amplitude_m: f64, tz_s: f64) -> f64 {
    if tz_s > 0.0 {
        amplitude_m * 2.0 * std::f64::consts::PI / tz_s
    } else {
        0.0
    }
}

/// Which sides of the pressure window the study gives itself: (pore, fracture). The
/// defaults are placeholders (mud weight − 0.3 ppg, + 0.5 ppg) and do not veto a sea state.
pub fn window_given(study: &Study) -> (bool, bool) {
    use crate::domain::hydraulics::HydraulicsDefault;
    let d = &study.hydraulics.defaults;
    (
        !d.contains(&HydraulicsDefault::PorePressure),
        !d.contains(&HydraulicsDefault::FracturePressure),
    )
}

/// The steady pressure check of each of `states` for `study` (its hole, mud, pipe end and
/// window; [`crate::hydraulics::margins::from_steady`]): the BHP between the static BHP −
/// surge and + surge at each state's design heave peak speed, against the sides of the window
/// the study gives ([`window_given`]). `Err` when the study gives neither side, or its string
/// does not make a hydraulic model.
pub fn pressure_check(
    study: &Study,
    states: &[AssessedState],
) -> Result<Vec<StatePressure>, String> {
    use crate::hydraulics::{connection, margins};
    let (pore_given, fracture_given) = window_given(study);
    if !(pore_given || fracture_given) {
        return Err(
            "the study gives neither a pore nor a fracture pressure, and the placeholder window is not applied"
                .into(),
        );
    }
    let h = &study.hydraulics.hydraulics;
    let model = connection::model(study, h.pipe_end).map_err(|e| e.to_string())?;
    let tvd = connection::tvd_at_bit(study);
    states
        .iter()
        .map(|s| {
            let v = design_heave_speed(s.design.amplitude_m, s.heave.zero_crossing_period_s);
            let r = model.steady(v).map_err(|e| e.to_string())?;
            let m = margins::from_steady("sea_state", h, &r, tvd, study.gravity);
            Ok(StatePressure {
                peak_speed_m_s: v,
                surge_pa: r.surge_pressure_pa,
                inside_window: (!fracture_given || m.surge_margin_pa > 0.0)
                    && (!pore_given || m.swab_margin_pa > 0.0),
            })
        })
        .collect()
}

/// Operability of every concept of `concepts` at the study's site, with the mechanics
/// result `mech` of the study. `progress` is called per sea-state block and spot check.
pub fn analyse(
    study: &Study,
    mech: &MechanicsResult,
    concepts: &ConceptResults,
) -> Result<OperabilityResult, OperabilityError> {
    let settings = &study.operability;
    let states = sea_states(settings);
    let heave = heave_of_states(&states, &settings.rao, settings.time_in_slips_s);
    let (x_used, x_other) = match settings.basis {
        CriticalBasis::Lumped => (
            mech.critical_displacement_m,
            mech.critical_displacement_distributed_m,
        ),
        CriticalBasis::Distributed => (
            mech.critical_displacement_distributed_m,
            mech.critical_displacement_m,
        ),
    };
    let criterion = |x: f64| Criterion {
        x_crit_m: if mech.total_drag_n > 0.0 { x } else { 0.0 },
        twist_rad: mech.twist_rad,
        restore_fraction: study.restore_fraction,
        window_method: study.windows,
    };
    let assessed = assess(&heave, &criterion(x_used));
    let assessed_other = assess(&heave, &criterion(x_other));
    let (pressure, pressure_check_skipped) = match pressure_check(study, &assessed) {
        Ok(p) => (Some(p), None),
        Err(reason) => (None, Some(reason)),
    };
    // the window depends on the heave only: the same per (H_s, T_p) for either basis
    let mut inside_window: HashMap<(u64, u64), bool> = HashMap::new();
    if let Some(p) = &pressure {
        for (s, p) in assessed.iter().zip(p) {
            inside_window.insert(key(s.state.hs_m, s.state.tp_s), p.inside_window);
        }
    }
    let in_window = |s: &AssessedState| {
        inside_window
            .get(&key(s.state.hs_m, s.state.tp_s))
            .copied()
            .unwrap_or(true)
    };

    let none = Judge {
        rpm: 0.0,
        sea_ok: false,
        activation_s: None,
        pattern: crate::concepts::RotationPattern::NoRotation,
    };
    let mut operable_none: HashMap<(u64, u64), bool> = HashMap::new();
    for s in &assessed {
        operable_none.insert(
            key(s.state.hs_m, s.state.tp_s),
            none.operable(s) && in_window(s),
        );
    }
    let no_rotation_mean_wait_h = wait(settings, &operable_none)?;
    let rate = concepts.rig_rate_usd_per_day;

    let judges: Vec<(String, Judge)> = concepts
        .concepts
        .iter()
        .map(|c| {
            let speed = c.deliverable.rpm * RAD_PER_S_PER_RPM;
            let failing = failing_sea_independent_checks(c);
            let activation_s = c.pattern.stop_s().map(|stop| {
                stop + if speed > 0.0 {
                    study.restore_fraction * mech.twist_rad / speed
                } else {
                    f64::INFINITY
                }
            });
            (
                c.name.clone(),
                Judge {
                    rpm: c.deliverable.rpm,
                    sea_ok: failing.is_empty(),
                    activation_s,
                    pattern: c.pattern.simulated(),
                },
            )
        })
        .collect();

    let mut sites = Vec::new();
    for ((name, judge), c) in judges.iter().zip(&concepts.concepts) {
        let mut operable: HashMap<(u64, u64), bool> = HashMap::new();
        let ok = |s: &AssessedState| judge.operable(s) && in_window(s);
        for s in &assessed {
            operable.insert(key(s.state.hs_m, s.state.tp_s), ok(s));
        }
        let mean_wait_h = wait(settings, &operable)?;
        let saved = match (no_rotation_mean_wait_h, mean_wait_h) {
            (Some(a), Some(b)) => Some((a - b) * settings.trips_per_well),
            _ => None,
        };
        sites.push(ConceptSite {
            name: name.clone(),
            rpm_capacity: judge.rpm,
            failing_sea_independent_checks: failing_sea_independent_checks(c),
            operability: share(&assessed, ok),
            pressure_limited_share: share(&assessed, |s| judge.operable(s) && !in_window(s)),
            operability_other_basis: share(&assessed_other, ok),
            monthly: monthly_operability_by(&assessed, ok),
            limiting_hs_m: limits(&assessed, ok),
            mean_wait_h,
            wait_saved_h_per_well: saved,
            wait_saved_usd_per_well: saved.map(|h| h / 24.0 * rate),
        });
    }

    let (spot_checks, spot_check_skipped) = if settings.spot_check_connections == 0 {
        (Vec::new(), Some(SpotCheckSkipped::Off))
    } else {
        match spot_check(study, &assessed, &judges, settings) {
            Ok(s) => (s, None),
            Err(reason) => (
                Vec::new(),
                Some(SpotCheckSkipped::SimulatorFailed { reason }),
            ),
        }
    };

    let sea_rows = assessed
        .iter()
        .enumerate()
        .map(|(k, s)| SeaStateRow {
            hs_m: s.state.hs_m,
            tp_s: s.state.tp_s,
            probability: s.state.probability,
            month: s.state.month,
            gamma: s.state.gamma,
            heave_significant_m: s.heave.significant_heave_m,
            heave_tz_s: s.heave.zero_crossing_period_s,
            design_amplitude_m: s.design.amplitude_m,
            required_rpm: match s.requirement {
                Requirement::MinimumRpm(r) => Some(r),
                _ => None,
            },
            requirement: s.requirement,
            design_heave_speed_m_s: design_heave_speed(
                s.design.amplitude_m,
                s.heave.zero_crossing_period_s,
            ),
            steady_surge_pa: pressure.as_ref().map_or(0.0, |p| p[k].surge_pa),
            pressure_inside_window: in_window(s),
        })
        .collect();
    let (site, hours) = match &settings.site {
        Site::Kvitebjorn => (
            SiteSummary {
                kind: SiteKind::Kvitebjorn,
                file: None,
                cells: states.len(),
                has_months: false,
            },
            None,
        ),
        Site::Scatter { file, diagram } => (
            SiteSummary {
                kind: SiteKind::Scatter,
                file: Some(file.clone()),
                cells: diagram.cells().len(),
                has_months: diagram.has_months(),
            },
            None,
        ),
        Site::Hindcast { file, hindcast } => (
            SiteSummary {
                kind: SiteKind::Hindcast,
                file: Some(file.clone()),
                cells: hindcast.scatter.cells().len(),
                has_months: hindcast.scatter.has_months(),
            },
            Some(hindcast.index.len() as f64 * hindcast.step_s / 3600.0),
        ),
    };
    Ok(OperabilityResult {
        site,
        rao: RaoSummary {
            source: settings.rao_source,
            rao: settings.rao.clone(),
            file: settings.rao_file.clone(),
            idealisation: settings.rao.is_idealisation(),
            curve: rao_curve(&settings.rao),
        },
        time_in_slips_s: settings.time_in_slips_s,
        window_h: settings.window_s / 3600.0,
        basis: settings.basis,
        critical_displacement_m: x_used,
        critical_displacement_other_basis_m: x_other,
        twist_rad: mech.twist_rad,
        restore_fraction: study.restore_fraction,
        sea_states: sea_rows,
        no_rotation_operability: share(&assessed, |s| none.operable(s) && in_window(s)),
        no_rotation_pressure_limited_share: share(&assessed, |s| none.operable(s) && !in_window(s)),
        pressure_check_skipped,
        no_rotation_monthly: monthly_operability_by(&assessed, |s| {
            none.operable(s) && in_window(s)
        }),
        operability_vs_rpm: operability_vs_rpm(
            &assessed,
            &crate::metocean::operability::default_rpm_grid(),
        ),
        concepts: sites,
        hours,
        no_rotation_mean_wait_h,
        trips_per_well: settings.trips_per_well,
        rig_rate_usd_per_day: rate,
        spot_checks,
        spot_check_skipped,
    })
}

/// The sea states at the edge of a concept's operable region: in the T_p column whose edge
/// cell is most probable, the largest operable H_s (just inside) and the cell above it (just
/// outside).
fn edge(states: &[AssessedState], judge: &Judge) -> Option<(AssessedState, AssessedState)> {
    let mut best: Option<(f64, AssessedState, AssessedState)> = None;
    for s in states.iter().filter(|s| judge.operable(s)) {
        let above = states
            .iter()
            .filter(|o| o.state.tp_s == s.state.tp_s && o.state.hs_m > s.state.hs_m)
            .min_by(|a, b| a.state.hs_m.total_cmp(&b.state.hs_m));
        if let Some(o) = above.filter(|o| !judge.operable(o)) {
            let p = s.state.probability + o.state.probability;
            if best.as_ref().is_none_or(|b| p > b.0) {
                best = Some((p, *s, *o));
            }
        }
    }
    best.map(|(_, a, b)| (a, b))
}

/// Each concept's pattern through the simulator in the irregular sea just inside and just
/// outside its operable region, `settings.spot_check_connections` seeded connections each.
fn spot_check(
    study: &Study,
    states: &[AssessedState],
    judges: &[(String, Judge)],
    settings: &OperabilitySettings,
) -> Result<Vec<SpotCheck>, String> {
    use crate::simulation::{self, Jonswap, Rotation, RunSpec, Sea, StopPhase};
    let mut sim = study.simulation.clone();
    // the report's coarse elements (see results::sweep): a spot check, not a study
    let shortest = study
        .sections()
        .map_err(|e| e.to_string())?
        .iter()
        .map(|s| s.length)
        .fold(f64::INFINITY, f64::min);
    sim.element_length = sim
        .element_length
        .max(super::sweep::SWEEP_ELEMENT_LENGTH.min(shortest));
    sim.time_step = None;
    sim.rao = settings.rao.clone();
    let jobs: Vec<(String, AssessedState, bool, Rotation)> = judges
        .iter()
        .filter_map(|(name, judge)| {
            let (inside, outside) = edge(states, judge)?;
            let speed = judge.rpm * RAD_PER_S_PER_RPM;
            let rotation = if let Some(stop) = judge.pattern.stop_s() {
                Rotation::Stop {
                    speed,
                    length: stop.max(0.1),
                    phase: StopPhase::MeanSeaLevel,
                }
            } else if speed > 0.0 && judge.sea_ok {
                Rotation::Constant { speed }
            } else {
                Rotation::None
            };
            Some(vec![
                (name.clone(), inside, true, rotation),
                (name.clone(), outside, false, rotation),
            ])
        })
        .flatten()
        .collect();
    jobs.par_iter()
        .map(|(name, s, operable, rotation)| {
            let sea = Jonswap {
                significant_height: s.state.hs_m,
                peak_period: s.state.tp_s,
                gamma: s.state.gamma,
                seed: 1,
                components: sim.jonswap.components,
            };
            let spec = RunSpec {
                duration: settings.time_in_slips_s.max(2.0 * s.state.tp_s),
                rotation: *rotation,
                sea: Sea::Jonswap(sea),
                drive_md: None,
                trapped_torque: Default::default(),
            };
            let r = simulation::connections(
                study,
                &sim,
                &spec,
                settings.spot_check_connections,
                &|| {},
            )
            .map_err(|e| e.to_string())?;
            let slipping = r.connections_with_slip;
            Ok(SpotCheck {
                concept: name.clone(),
                hs_m: s.state.hs_m,
                tp_s: s.state.tp_s,
                probability: s.state.probability,
                operable: *operable,
                connections: settings.spot_check_connections,
                connections_with_slip: slipping,
                agrees: if *operable {
                    slipping == 0.0
                } else {
                    slipping > 0.0
                },
            })
        })
        .collect()
}

/// The operability numbers under the names derived criteria look up, per concept slug:
/// `operability.<c>` (all-year share of sea states operable, 0–1), and with a hindcast
/// `wait_saved_h.<c>` and `wait_saved_usd.<c>` (waiting on weather saved per well against no
/// rotation).
pub fn operability_inputs(op: &OperabilityResult) -> BTreeMap<String, f64> {
    let mut out = BTreeMap::new();
    for c in &op.concepts {
        let slug = crate::domain::scoring::concept_slug(&c.name);
        out.insert(format!("operability.{slug}"), c.operability);
        if let Some(h) = c.wait_saved_h_per_well {
            out.insert(format!("wait_saved_h.{slug}"), h);
        }
        if let Some(u) = c.wait_saved_usd_per_well {
            out.insert(format!("wait_saved_usd.{slug}"), u);
        }
    }
    out
}
