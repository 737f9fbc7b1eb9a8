//! The operating envelope per bit depth (`stickslip envelope`, `study.json` → `envelope`):
//! what it takes, by the product's best physics, to keep a string hanging in the slips free
//! of axial stick-slip at every bit depth of a trip, and which concept delivers it.
//!
//! Not to be confused with [`crate::input::envelope`], the *physical input envelope* (the hard
//! and plausible range of every input).
//!
//! At each bit depth from the slip interval's top to TD (every `envelope.step`, and TD) the
//! string is the study's string of that length ([`crate::domain::Study::with_bit_depth`]),
//! and on it:
//!
//! 1. **the simulated requirement** of every rotation pattern a concept uses: the lowest
//!    surface speed above which the connection simulator finds no axial slip over one
//!    connection (the study's time in slips, [`crate::results::hydraulics::connection_duration`])
//!    at the study's regular heave ([`search::Runner::requirement`]); eq. 5.30 beside it
//!    (`mechanics.min_rpm_t1` of that length, the thesis's criterion);
//! 2. **the torsional check** at each concept's deliverable speed: the share of the time the
//!    bit stands still, its peak speed, the peak torque at the weakest connection against
//!    its make-up torque; and the chapter-6 forced-resonance bands with the BHA off bottom
//!    (free, with its inertia) at the envelope's excitation order;
//! 3. **the pressure limit** of each pattern: the largest heave keeping the bottom-hole
//!    pressure inside the pore–fracture window ([`pressure`]);
//! 4. **per concept**: its deliverable speed there, whether it meets the requirement, its
//!    heave limit (no axial slip at its speed *and* the BHP inside the window) at the study's
//!    period and as a curve over the site's heave periods, and what limits it;
//! 5. **operability on the envelope** ([`site`]), per depth and weighted by the drilling and
//!    trip connections each depth sees, with eq. 5.30's beside it.
//!
//! The simulations run on the RPM sweep's coarse elements
//! ([`crate::results::hydraulics::driver_settings`]: 100 m, the collars as one), in parallel
//! (rayon); each distinct connection runs once ([`search::Runner`]). The stick-slip
//! heave-limit curves are simulated at every period ([`site::LimitCurve`]), and so is the
//! pressure limit of the pattern that binds at the study's period.

pub mod bridge;
pub mod pressure;
pub mod search;
pub mod site;
pub mod summary;

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

pub use bridge::Pattern;
use bridge::{concept_profile, concepts_at_depth, simulated_start};
use search::{DepthModel, Runner};
pub use search::{HeaveLimit, Requirement, Status};
use site::{ConceptAtDepth, CurvePoint, DepthAtSite, LimitCurve};

use crate::concepts::{CheckKind, ConceptResults};
use crate::domain::concepts::TrappedTorque;
use crate::domain::operability::CriticalBasis;
use crate::domain::Study;
use crate::mechanics::vibration::analysis as vib;
use crate::mechanics::MechanicsResult;
use crate::metocean::operability::{heave_of_states, Criterion, StateHeave};
use crate::units::RAD_PER_S_PER_RPM as RPM;

/// Points of a heave-limit curve over the site's heave periods (the study's period among
/// them, or beside them).
pub const CURVE_PERIODS: usize = 5;

/// The heave searches stop at the design heave this share of the site's year stays below
/// (and at least twice the study's heave): the rarest storms of a scatter diagram would
/// otherwise send the simulator to heaves no string in the slips survives elastically, for
/// a thousandth of the year. A sea state above a limit found at the top counts as not
/// operable.
pub const CAP_QUANTILE: f64 = 0.999;

/// The design heave (crest to trough, 2a) [m] that the share `q` of the states'
/// probability stays at or below.
pub fn design_heave_quantile(states: &[StateHeave], q: f64) -> f64 {
    let mut h: Vec<(f64, f64)> = states
        .iter()
        .filter(|s| s.state.probability > 0.0)
        .map(|s| (2.0 * s.design.amplitude_m, s.state.probability))
        .collect();
    h.sort_by(|a, b| a.0.total_cmp(&b.0));
    let total: f64 = h.iter().map(|x| x.1).sum();
    let mut sum = 0.0;
    for (height, p) in &h {
        sum += p;
        if sum >= q * total {
            return *height;
        }
    }
    h.last().map_or(0.0, |x| x.0)
}

/// The operating envelope of a study (SI; speeds in rpm, the keys say so).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct OperatingEnvelope {
    /// the study's regular heave, crest to trough [m]
    pub heave_height_m: f64,
    /// [s]
    pub heave_period_s: f64,
    /// the simulated requirement is refined to this width [rpm]
    pub rpm_resolution: f64,
    /// the fastest surface speed searched [rpm]
    pub rpm_max: f64,
    /// spacing of the first scan over speed [rpm]
    pub rpm_scan_step: f64,
    /// spacing of the bit depths [m]
    pub step_m: f64,
    /// a heave limit is refined to this width [m]
    pub heave_resolution_m: f64,
    /// the top of every heave search [m]: the design heave 99.9 % of the site's year stays
    /// below ([`CAP_QUANTILE`]), and at least twice the study's heave
    pub heave_search_max_m: f64,
    /// simulated time per connection [s]
    pub duration_s: f64,
    /// excitations per turn of the string of the resonance bands [-]
    pub excitations_per_rotation: f64,
    /// the study's connection practice: the string's torque when the slips are set
    pub trapped_torque: TrappedTorque,
    /// the top of the slip interval, where the depths start [m]
    pub interval_top_md_m: f64,
    /// the periods of every heave-limit curve [s]: spread over the site's zero-crossing
    /// periods (1st to 99th percentile), and the study's
    pub curve_periods_s: Vec<f64>,
    /// whether the pressure window was applied
    pub pressure_check: PressureCheck,
    /// drilling and trip connections per well, and which concepts apply to each
    pub connections: Connections,
    pub depths: Vec<DepthEnvelope>,
    /// the site's sea states on the envelope, for the whole trip and well
    pub operability: EnvelopeOperability,
    /// connections simulated for the search (each distinct one once)
    pub runs: usize,
    /// of those, runs the simulator's self-checks stopped (counted as slipping)
    pub diverged_runs: usize,
    /// connections simulated for the pressure transient
    pub pressure_runs: usize,
    /// the answer over all depths: what the executive summary's speed and decision read
    pub summary: summary::EnvelopeSummary,
}

impl OperatingEnvelope {
    /// The rotation patterns the envelope simulated (no rotation left out), in the order of
    /// its depths' entries: the columns of its requirement table.
    pub fn rotating_patterns(&self) -> Vec<Pattern> {
        self.depths
            .first()
            .map(|d| {
                d.patterns
                    .iter()
                    .filter(|p| p.pattern.rotates())
                    .map(|p| p.pattern)
                    .collect()
            })
            .unwrap_or_default()
    }
}

/// Whether the pressure limit was applied, and why not.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum PressureCheck {
    /// the study gives a side of the window; the transient decides where it runs
    Applied,
    /// the study gives neither a pore nor a fracture pressure (the defaults are placeholders)
    NoWindow,
}

/// Where a connection count comes from.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum CountSource {
    /// the study gives it
    Study,
    /// one per stand drilled through the envelope's depths
    StandsDrilled,
    /// the trips per well × the stands of the envelope's depths
    TripsTimesStands,
}

/// The connections per well over the envelope's depths.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Connections {
    pub drilling_per_well: f64,
    pub drilling_from: CountSource,
    pub trip_per_well: f64,
    pub trip_from: CountSource,
    /// the concepts used on drilling connections
    pub drilling_concepts: Vec<String>,
    /// the concepts used on trip connections (the string on elevators, the top drive off it)
    pub trip_concepts: Vec<String>,
}

/// The envelope at one bit depth.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct DepthEnvelope {
    /// [m]
    pub bit_md_m: f64,
    /// eq. 5.30 with the exact windows (`mechanics.min_rpm_t1` at this length) [rpm]; `None`
    /// where no rotation is needed
    pub quasi_static_rpm: Option<f64>,
    /// the chapter-6 forced-resonance bands, BHA off bottom [rpm]
    pub resonance_bands_rpm: Vec<[f64; 2]>,
    pub patterns: Vec<PatternEnvelope>,
    pub concepts: Vec<ConceptEnvelope>,
    /// eq. 5.17 (lumped) and the distributed-contact x_crit [m]
    pub critical_displacement_m: f64,
    pub critical_displacement_distributed_m: f64,
    /// the largest heave without an axial slip and without rotation, at the study's period [m]
    pub no_rotation_max_heave_m: f64,
    /// no slip without rotation up to the top of the search
    pub no_rotation_heave_limit_capped: bool,
    /// the heave at which the BHP leaves the window in any pattern, at the study's period
    /// [m]; `None` without a window, or inside it up to the search's top
    pub bhp_limit_heave_m: Option<f64>,
    /// off-bottom surface torque (hoisting) of the string [N·m]
    pub surface_torque_nm: f64,
    /// drilling and trip connections per well this depth stands for [-]
    pub drilling_connections: f64,
    pub trip_connections: f64,
    /// shares of the site's sea states operable without rotation [-]
    pub no_rotation_operability: f64,
    pub no_rotation_operability_eq530: f64,
    /// share of the site's sea states whose design heave puts the BHP outside the window [-]
    pub pressure_limited_share: f64,
    /// the lumped model: elements and their longest length [m]
    pub elements: usize,
    pub element_length_m: f64,
}

/// One rotation pattern at one depth.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct PatternEnvelope {
    /// `none`, `continuous`, `stop_restore`, `downhole`
    pub name: String,
    pub pattern: Pattern,
    /// the lowest surface speed above which no axial slip occurs [rpm]; `None` unless found
    pub min_rpm: Option<f64>,
    pub status: Status,
    /// the speed just below `min_rpm` that slips [rpm]
    pub slipping_below_rpm: Option<f64>,
    /// the pressure-limited heave at the study's period [m]: the transient where it runs,
    /// else the steady; `None` without a window, or inside it up to the search's top
    pub max_heave_m: Option<f64>,
    /// the steady surge and swab's own limit [m]
    pub steady_max_heave_m: Option<f64>,
    /// the simulator-driven transient's own limit [m]
    pub transient_max_heave_m: Option<f64>,
    /// why the transient could not run (the steady limit stands then)
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub transient_failed: Option<String>,
    /// the surface speed the transient ran at [rpm]
    pub transient_rpm: Option<f64>,
    /// the start the simulator gave this pattern for the study's trapped torque
    pub simulated_start: TrappedTorque,
    /// the concepts that turn the string this way
    pub concepts: Vec<String>,
}

/// What limits a concept at a depth.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum LimitedBy {
    /// an axial slip at a heave inside the BHP's window
    StickSlip,
    /// the BHP leaves the window before the string slips
    Pressure,
    /// the torsional check fails at its speed (the concept falls back to no rotation)
    Torsion,
    /// it cannot deliver the speed required, or fails a check that does not depend on the
    /// sea (it falls back to no rotation)
    Capacity,
}

/// One concept at one depth (the JSON contract's names first).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct ConceptEnvelope {
    pub name: String,
    /// the name of its rotation pattern
    pub pattern: String,
    /// the fastest surface speed it delivers here, from every capacity check [rpm]
    pub deliverable_rpm: f64,
    /// its speed meets the simulated requirement of its pattern at the study's heave
    pub meets_requirement: bool,
    /// share of the connection the bit stands still at its speed [-]; `None` without rotation
    pub bit_stuck_share: Option<f64>,
    /// the bit's peak speed at its speed [rpm]
    pub peak_bit_rpm: Option<f64>,
    /// the bit's peak speed over the surface speed [-]
    pub peak_bit_ratio: Option<f64>,
    /// its heave limit at the study's period [m]
    pub max_heave_m: f64,
    /// [[period_s, max_heave_m], …] over the site's heave periods
    pub heave_limit_curve: Vec<[f64; 2]>,
    pub limited_by: LimitedBy,
    /// the peak torque at the weakest connection at its speed [N·m]
    pub peak_torque_nm: Option<f64>,
    /// the weakest connection's make-up torque [N·m]
    pub make_up_torque_nm: f64,
    /// the torsional check: the bit stands still no longer than allowed and the peak torque
    /// stays within the make-up torque
    pub torsion_pass: bool,
    /// the checks it fails that do not depend on the sea
    pub failing_checks: Vec<CheckKind>,
    /// its own limit from the simulator at its speed (before the pressure) [m]
    pub stick_slip_max_heave_m: f64,
    /// the search found no slip up to its top
    pub heave_limit_capped: bool,
    /// shares of the site's sea states operable at this depth [-]
    pub operability: f64,
    pub operability_eq530: f64,
}

/// Operability over the whole trip and well, depths weighted by their connections.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct EnvelopeOperability {
    /// sea states of the site with a probability
    pub sea_states: usize,
    pub no_rotation: Shares,
    pub concepts: Vec<ConceptShares>,
    /// share of the trip's connections in sea states whose BHP leaves the window [-]
    pub pressure_limited_trip: f64,
}

/// Operable shares [-] and stick-slip events per well.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Shares {
    /// over a trip's connections (the depths weighted by their trip connections)
    pub trip: f64,
    /// over the well's drilling and trip connections
    pub well: f64,
    /// the same by eq. 5.30
    pub trip_eq530: f64,
    pub well_eq530: f64,
    /// connections per well in a sea state that slips (or leaves the BHP's window)
    pub events_per_well: f64,
}

/// One concept's shares, where it applies (no rotation where it does not).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct ConceptShares {
    pub name: String,
    pub on_drilling: bool,
    pub on_trips: bool,
    #[serde(flatten)]
    pub shares: Shares,
    /// no rotation's events per well minus its own
    pub events_avoided_per_well: f64,
}

/// The bit depths: the slip interval's top `top` [m] (no shallower than the string's fixed
/// sections allow) to TD every `step` [m], and TD.
pub fn bit_depths(study: &Study, top: f64, step: f64) -> Vec<f64> {
    let td = study.total_depth;
    let start = top.max(study.fixed_string_length() + study.step).min(td);
    let mut out = Vec::new();
    let mut k = 0usize;
    loop {
        let d = start + k as f64 * step;
        if d >= td - 1e-6 * td.max(1.0) {
            break;
        }
        out.push(d);
        k += 1;
    }
    out.push(td);
    out
}

/// The lumped model of `study` with the bit at `md` [m], on the envelope's coarse elements.
pub fn depth_model(study: &Study, md: f64) -> Result<DepthModel, String> {
    let cut = if (md - study.total_depth).abs() < 1e-9 {
        study.clone()
    } else {
        study.with_bit_depth(md).map_err(|e| e.to_string())?
    };
    let settings = crate::results::hydraulics::driver_settings(&cut)?;
    let (model, dt) = crate::simulation::prepare(&cut, &settings).map_err(|e| e.to_string())?;
    Ok(DepthModel {
        cut,
        settings,
        model,
        dt,
    })
}

/// Per-depth data before the simulator runs.
struct DepthData {
    mech: MechanicsResult,
    bands: Vec<[f64; 2]>,
    steady: Option<crate::hydraulics::steady::Model>,
}

/// The envelope's forced-resonance bands at one length: the study's vibration settings with
/// the bit free (the BHA off bottom with its lumped inertia, the study's when it gives one),
/// the envelope's excitation order and `rpm_max` [rpm] as the top — what `stickslip
/// vibration` gives with those settings.
pub fn vibration_settings(study: &Study) -> crate::domain::vibration::VibrationSettings {
    let mut v = study.vibration.clone();
    let inertia = match v.bit {
        vib::BitCondition::FreeWithBhaInertia { inertia } => inertia,
        vib::BitCondition::Prescribed => 0.0,
    };
    v.bit = vib::BitCondition::FreeWithBhaInertia { inertia };
    v.excitations_per_rotation = study.operating_envelope.excitations_per_rotation;
    v.rpm_max = study.operating_envelope.rpm_max / RPM;
    v
}

fn resonance_bands(cut: &Study) -> Result<Vec<[f64; 2]>, String> {
    let settings = vibration_settings(cut);
    let string = vib::torsional_string(cut, &settings, &settings.damping.damping_n_s)
        .map_err(|e| e.to_string())?;
    let (modes, _) = vib::modes(&string, &settings);
    let (bands, _) = vib::bands(
        &modes,
        settings.rpm_min,
        settings.rpm_max,
        settings.resonance_margin,
    );
    Ok(bands.iter().map(|b| [b.from_rpm, b.to_rpm]).collect())
}

/// The connections per well each depth stands for: `total` spread over the depths by the
/// share of [top, TD] nearest each.
fn spread(depths: &[f64], top: f64, total: f64) -> Vec<f64> {
    let n = depths.len();
    let bottom = depths.last().copied().unwrap_or(top);
    let span = (bottom - top).max(1e-9);
    (0..n)
        .map(|i| {
            let lo = if i == 0 {
                top
            } else {
                0.5 * (depths[i - 1] + depths[i])
            };
            let hi = if i + 1 == n {
                bottom
            } else {
                0.5 * (depths[i] + depths[i + 1])
            };
            if n == 1 {
                total
            } else {
                total * (hi - lo).max(0.0) / span
            }
        })
        .collect()
}

/// The envelope of `study` with its mechanics `mech` and concept results `concepts`.
/// `tick(runs)` is called after every simulated connection.
pub fn run(
    study: &Study,
    mech: &MechanicsResult,
    concepts: &ConceptResults,
    tick: &(dyn Fn(usize) + Sync),
) -> Result<OperatingEnvelope, String> {
    let settings = &study.operating_envelope;
    let wave0 = study.heave;
    let duration = crate::results::hydraulics::connection_duration(study);
    let top = concepts.interval.top_md_m;
    let depths = bit_depths(study, top, settings.step);
    let window = pressure::Window::of(study);

    // each depth's string, mechanics, bands and lumped model
    let prepared: Vec<Result<(DepthModel, DepthData), String>> = depths
        .par_iter()
        .map(|&md| {
            let dm = depth_model(study, md)?;
            let mech = if (md - study.total_depth).abs() < 1e-9 {
                mech.clone()
            } else {
                crate::mechanics::analyse(&dm.cut).map_err(|e| e.to_string())?
            };
            let bands = resonance_bands(&dm.cut)?;
            let steady = match &window {
                Some(_) => Some(pressure::steady_model(&dm.cut)?),
                None => None,
            };
            Ok((
                dm,
                DepthData {
                    mech,
                    bands,
                    steady,
                },
            ))
        })
        .collect();
    let (models, data): (Vec<DepthModel>, Vec<DepthData>) = prepared
        .into_iter()
        .collect::<Result<Vec<_>, _>>()?
        .into_iter()
        .unzip();
    let runner = Runner::new(models, duration, tick);

    // the sea states, for the top of the heave searches and the curves
    let op = &study.operability;
    let site_states = crate::results::operability::sea_states(op);
    let states: Vec<StateHeave> = heave_of_states(&site_states, &op.rao, op.time_in_slips_s);
    let cap =
        (design_heave_quantile(&states, CAP_QUANTILE).max(2.0 * wave0.height) * 2.0).ceil() / 2.0;
    let all_periods = site::curve_periods(&states, CURVE_PERIODS, wave0.period);

    // the patterns: no rotation, then each concept's, once
    let profiles: Vec<_> = concepts.concepts.iter().map(concept_profile).collect();
    let mut patterns = vec![Pattern::None];
    for p in &profiles {
        if !patterns.iter().any(|q| q.key() == p.pattern.key()) {
            patterns.push(p.pattern);
        }
    }
    let res = settings.rpm_resolution / RPM;
    let scan = settings.rpm_scan_step / RPM;
    let rpm_max = settings.rpm_max / RPM;

    // 1. the simulated requirement, every depth × rotating pattern
    let jobs: Vec<(usize, usize)> = (0..depths.len())
        .flat_map(|d| (1..patterns.len()).map(move |p| (d, p)))
        .collect();
    let zero: Vec<search::Outcome> = (0..depths.len())
        .into_par_iter()
        .map(|d| runner.run(d, &Pattern::None, 0.0, wave0))
        .collect::<Result<_, _>>()?;
    let found: Vec<Requirement> = jobs
        .par_iter()
        .map(|&(d, p)| runner.requirement(d, &patterns[p], wave0, res, scan, rpm_max))
        .collect::<Result<_, _>>()?;
    let requirement = |d: usize, p: usize| -> Requirement {
        if p == 0 {
            return Requirement {
                status: if zero[d].slip_free() {
                    Status::NoneNeeded
                } else {
                    Status::NotReached
                },
                min_rpm: None,
                slipping_below_rpm: None,
            };
        }
        found[d * (patterns.len() - 1) + (p - 1)]
    };
    let pattern_index = |pat: &Pattern| {
        patterns
            .iter()
            .position(|q| q.key() == pat.key())
            .unwrap_or(0)
    };

    // 2. each concept at each depth: speed, torsion at the study's heave
    let make_up = study.concepts.make_up_torque;
    struct Checked {
        rpm: f64,
        failing: Vec<CheckKind>,
        torsion: Option<search::Outcome>,
    }
    let checked: Vec<Vec<Checked>> = (0..depths.len())
        .into_par_iter()
        .map(|d| {
            let cut = &runner.depths[d].cut;
            let at = concepts_at_depth(study, mech, concepts, cut, &data[d].mech)?;
            at.into_iter()
                .zip(&profiles)
                .map(|(a, prof)| {
                    let torsion = if a.rpm > 0.0 && prof.pattern.rotates() {
                        Some(runner.run(d, &prof.pattern, a.rpm, wave0)?)
                    } else {
                        None
                    };
                    Ok(Checked {
                        rpm: a.rpm,
                        failing: a.failing,
                        torsion,
                    })
                })
                .collect::<Result<Vec<_>, String>>()
        })
        .collect::<Result<_, _>>()?;
    let torsion_pass = |o: &search::Outcome| {
        o.bit_stuck_share <= settings.max_bit_stuck_share + 1e-12
            && o.peak_torque_nm.is_none_or(|q| q <= make_up)
    };

    // 3. the stick-slip heave limits over the periods: no rotation, then each concept that
    //    can turn the string there
    let hres = settings.heave_resolution;
    let to_curve = |points: Vec<(f64, HeaveLimit)>| LimitCurve {
        points: points
            .into_iter()
            .map(|(t, l)| CurvePoint {
                period_s: t,
                heave_m: l.max_heave_m,
                capped: l.capped,
            })
            .collect(),
    };
    let none_curves: Vec<LimitCurve> = (0..depths.len())
        .into_par_iter()
        .map(|d| {
            // the quasi-static bound 2a ≤ x_crit; no wall contact, no drag: no slip at all
            let m = &data[d].mech;
            let guess = if m.total_drag_n > 0.0 {
                m.critical_displacement_distributed_m.min(cap)
            } else {
                cap
            };
            let known = zero[d].slip_free().then_some(wave0.height);
            runner
                .heave_limit_curve(
                    d,
                    &Pattern::None,
                    0.0,
                    &all_periods,
                    wave0.period,
                    guess,
                    known,
                    cap,
                    hres,
                )
                .map(to_curve)
        })
        .collect::<Result<_, _>>()?;
    let concept_jobs: Vec<(usize, usize)> = (0..depths.len())
        .flat_map(|d| (0..concepts.concepts.len()).map(move |k| (d, k)))
        .collect();
    let concept_curves: Vec<Option<LimitCurve>> = concept_jobs
        .par_iter()
        .map(|&(d, k)| {
            let c = &checked[d][k];
            let prof = &profiles[k];
            let Some(t) = c.torsion else {
                return Ok(None);
            };
            if !c.failing.is_empty() || !torsion_pass(&t) {
                return Ok(None);
            }
            let req = requirement(d, pattern_index(&prof.pattern));
            let known = t.slip_free().then_some(wave0.height);
            let guess = match req.min_rpm {
                Some(m) if m > 0.0 => wave0.height * c.rpm / m,
                _ => 1.25 * wave0.height,
            }
            .max(none_curves[d].at(wave0.period));
            runner
                .heave_limit_curve(
                    d,
                    &prof.pattern,
                    c.rpm,
                    &all_periods,
                    wave0.period,
                    guess,
                    known,
                    cap,
                    hres,
                )
                .map(|p| Some(to_curve(p)))
        })
        .collect::<Result<_, _>>()?;

    // 4. the pressure limits
    let mut pressure_runs = 0usize;
    struct PressureLimits {
        /// the steady limit [m]; `None`: none up to the search's top
        steady: Option<f64>,
        /// the transient's: `Ok(None)` none up to the top; `Err` it could not run
        transient: Result<Option<f64>, String>,
        rpm: Option<f64>,
    }
    let pressure_limits: Vec<Vec<PressureLimits>> = match &window {
        None => (0..depths.len())
            .map(|_| {
                patterns
                    .iter()
                    .map(|_| PressureLimits {
                        steady: None,
                        transient: Ok(None),
                        rpm: None,
                    })
                    .collect()
            })
            .collect(),
        Some(w) => {
            let jobs: Vec<(usize, usize)> = (0..depths.len())
                .flat_map(|d| (0..patterns.len()).map(move |p| (d, p)))
                .collect();
            let done: Vec<(PressureLimits, usize)> = jobs
                .par_iter()
                .map(|&(d, p)| {
                    let model = data[d].steady.as_ref().ok_or("no steady model")?;
                    let steady = pressure::steady_speed_limit(model, w)?
                        .map(|v| v * wave0.period / std::f64::consts::PI)
                        .filter(|h| *h < cap);
                    // the speed the pattern runs at: its requirement, else its fastest concept
                    let rpm = if p == 0 {
                        0.0
                    } else {
                        requirement(d, p).min_rpm.unwrap_or_else(|| {
                            profiles
                                .iter()
                                .zip(&checked[d])
                                .filter(|(pr, _)| pr.pattern.key() == patterns[p].key())
                                .map(|(_, c)| c.rpm)
                                .fold(0.0, f64::max)
                                .max(if requirement(d, p).status == Status::NotReached {
                                    rpm_max
                                } else {
                                    0.0
                                })
                        })
                    };
                    let t = pressure::transient_limit(
                        &runner.depths[d],
                        model,
                        w,
                        &patterns[p],
                        rpm,
                        wave0,
                        duration,
                        cap,
                        hres,
                    );
                    let runs = t.as_ref().map_or(0, |t| t.runs);
                    Ok((
                        PressureLimits {
                            steady,
                            transient: t.map(|t| t.max_heave_m),
                            rpm: (p > 0).then_some(rpm),
                        },
                        runs,
                    ))
                })
                .collect::<Result<_, String>>()?;
            let mut out: Vec<Vec<PressureLimits>> = Vec::new();
            for (k, (l, n)) in done.into_iter().enumerate() {
                pressure_runs += n;
                if k % patterns.len() == 0 {
                    out.push(Vec::new());
                }
                if let Some(last) = out.last_mut() {
                    last.push(l);
                }
            }
            out
        }
    };
    // the pattern's limit: the transient where it ran to a limit or the cap, else the steady
    let pattern_pressure = |d: usize, p: usize| -> Option<f64> {
        let l = &pressure_limits[d][p];
        match (&window, &l.transient) {
            (None, _) => None,
            (Some(_), Ok(t)) => *t,
            (Some(_), Err(_)) => l.steady,
        }
    };

    // the BHP limit over the curve's periods: the pattern that binds at the study's period,
    // simulated at each period (the transient does not follow the heave speed: the mud's
    // compressibility weighs more at short periods), the steady answer where it cannot run
    let bhp_curves: Vec<Option<LimitCurve>> = match &window {
        None => vec![None; depths.len()],
        Some(w) => {
            let done: Vec<(Option<LimitCurve>, usize)> = (0..depths.len())
                .into_par_iter()
                .map(|d| -> Result<(Option<LimitCurve>, usize), String> {
                    let binding = (0..patterns.len())
                        .filter_map(|p| pattern_pressure(d, p).map(|h| (p, h)))
                        .min_by(|a, b| a.1.total_cmp(&b.1));
                    let Some((p, h0)) = binding else {
                        return Ok((None, 0));
                    };
                    let model = data[d].steady.as_ref().ok_or("no steady model")?;
                    let steady0 = pressure_limits[d][p].steady;
                    let rpm = pressure_limits[d][p].rpm.unwrap_or(0.0);
                    let mut runs = 0;
                    let mut points = Vec::with_capacity(all_periods.len());
                    for &t in &all_periods {
                        let h = if (t - wave0.period).abs() < 1e-9 {
                            Some(h0)
                        } else {
                            let guess = (h0 * t / wave0.period).clamp(hres, cap);
                            let wave = crate::domain::Wave {
                                height: guess,
                                period: t,
                            };
                            match pressure::transient_limit(
                                &runner.depths[d],
                                model,
                                w,
                                &patterns[p],
                                rpm,
                                wave,
                                duration,
                                cap,
                                hres,
                            ) {
                                Ok(l) => {
                                    runs += l.runs;
                                    l.max_heave_m
                                }
                                Err(_) => steady0.map(|v| v * t / wave0.period),
                            }
                        };
                        points.push(match h {
                            Some(h) => CurvePoint {
                                period_s: t,
                                heave_m: h,
                                capped: false,
                            },
                            None => CurvePoint {
                                period_s: t,
                                heave_m: cap,
                                capped: true,
                            },
                        });
                    }
                    Ok((Some(LimitCurve { points }), runs))
                })
                .collect::<Result<_, String>>()?;
            done.into_iter()
                .map(|(c, n)| {
                    pressure_runs += n;
                    c
                })
                .collect()
        }
    };

    // 5. assemble, depth by depth
    let c = &study.concepts.connection;
    let stands =
        crate::concepts::connection::connections(study.total_depth - top, c.stand_length) as f64;
    let (drilling_total, drilling_from) = match c.drilling_connections {
        Some(n) => (n as f64, CountSource::Study),
        None => (stands, CountSource::StandsDrilled),
    };
    let (trip_total, trip_from) = match c.trip_connections {
        Some(n) => (n as f64, CountSource::Study),
        None => (op.trips_per_well * stands, CountSource::TripsTimesStands),
    };
    let drilling_per_depth = spread(&depths, top, drilling_total);
    let trip_per_depth = spread(&depths, top, trip_total);
    let names: Vec<String> = concepts.concepts.iter().map(|c| c.name.clone()).collect();
    let drilling_concepts = c.drilling_concepts.clone().unwrap_or_else(|| names.clone());
    let trip_concepts = c.trip_concepts.clone().unwrap_or_else(|| {
        names
            .iter()
            .zip(&profiles)
            .filter(|(_, p)| !p.needs_top_drive)
            .map(|(n, _)| n.clone())
            .collect()
    });

    let mut out_depths = Vec::with_capacity(depths.len());
    let mut depth_shares = Vec::with_capacity(depths.len());
    let criterion_basis = op.basis;
    for (d, &md) in depths.iter().enumerate() {
        let m = &data[d].mech;
        let none_curve = &none_curves[d];
        let bhp: Option<f64> = (0..patterns.len())
            .filter_map(|p| pattern_pressure(d, p))
            .fold(None, |a: Option<f64>, h| Some(a.map_or(h, |a| a.min(h))));
        let bhp_curve = bhp_curves[d].as_ref();
        let pattern_rows: Vec<PatternEnvelope> = patterns
            .iter()
            .enumerate()
            .map(|(p, pat)| {
                let r = requirement(d, p);
                let l = &pressure_limits[d][p];
                PatternEnvelope {
                    name: pat.name().to_string(),
                    pattern: *pat,
                    min_rpm: r.min_rpm,
                    status: r.status,
                    slipping_below_rpm: r.slipping_below_rpm,
                    max_heave_m: pattern_pressure(d, p),
                    steady_max_heave_m: l.steady,
                    transient_max_heave_m: l.transient.clone().ok().flatten(),
                    transient_failed: l.transient.clone().err(),
                    transient_rpm: l.rpm,
                    simulated_start: simulated_start(pat, c.trapped_torque),
                    concepts: names
                        .iter()
                        .zip(&profiles)
                        .filter(|(_, pr)| pr.pattern.key() == pat.key())
                        .map(|(n, _)| n.clone())
                        .collect(),
                }
            })
            .collect();
        let mut at_site = Vec::with_capacity(concepts.concepts.len());
        let mut concept_rows = Vec::with_capacity(concepts.concepts.len());
        for (k, prof) in profiles.iter().enumerate() {
            let ch = &checked[d][k];
            let req = requirement(d, pattern_index(&prof.pattern));
            let meets = match req.status {
                Status::NoneNeeded => true,
                Status::Found => req.min_rpm.is_some_and(|r| ch.rpm >= r - 1e-9),
                Status::NotReached => false,
            };
            let torsion_ok = ch.torsion.as_ref().is_none_or(torsion_pass);
            let own = concept_curves[d * concepts.concepts.len() + k].as_ref();
            let feasible = ch.failing.is_empty() && ch.rpm > 0.0;
            let stick: &LimitCurve = own.unwrap_or(none_curve);
            let limit_at = |t: f64| match bhp_curve {
                Some(b) => stick.at(t).min(b.at(t)),
                None => stick.at(t),
            };
            let max_heave = limit_at(wave0.period);
            let limited_by = if !feasible || !meets {
                LimitedBy::Capacity
            } else if !torsion_ok {
                LimitedBy::Torsion
            } else if bhp.is_some_and(|b| b <= stick.at(wave0.period)) {
                LimitedBy::Pressure
            } else {
                LimitedBy::StickSlip
            };
            at_site.push(ConceptAtDepth {
                stick_slip: stick,
                deliverable_rpm: ch.rpm,
                feasible,
                pattern: prof.pattern,
            });
            concept_rows.push(ConceptEnvelope {
                name: names[k].clone(),
                pattern: prof.pattern.name().to_string(),
                deliverable_rpm: ch.rpm,
                meets_requirement: meets,
                bit_stuck_share: ch.torsion.map(|t| t.bit_stuck_share),
                peak_bit_rpm: ch.torsion.map(|t| t.max_bit_rpm),
                peak_bit_ratio: ch.torsion.map(|t| t.max_bit_rpm / ch.rpm),
                max_heave_m: max_heave,
                heave_limit_curve: all_periods.iter().map(|&t| [t, limit_at(t)]).collect(),
                limited_by,
                peak_torque_nm: ch.torsion.and_then(|t| t.peak_torque_nm),
                make_up_torque_nm: make_up,
                torsion_pass: torsion_ok,
                failing_checks: ch.failing.clone(),
                stick_slip_max_heave_m: stick.at(wave0.period),
                heave_limit_capped: stick.point(wave0.period).is_some_and(|p| p.capped),
                operability: 0.0,
                operability_eq530: 0.0,
            });
        }
        let x_crit = match criterion_basis {
            CriticalBasis::Lumped => m.critical_displacement_m,
            CriticalBasis::Distributed => m.critical_displacement_distributed_m,
        };
        let criterion = Criterion {
            x_crit_m: if m.total_drag_n > 0.0 { x_crit } else { 0.0 },
            twist_rad: m.twist_rad,
            restore_fraction: study.restore_fraction,
            window_method: study.windows,
        };
        let shares = site::shares(
            &states,
            &DepthAtSite {
                none: none_curve,
                pressure: bhp_curve,
                criterion,
            },
            &at_site,
        );
        for (row, (s, s530)) in concept_rows
            .iter_mut()
            .zip(shares.concepts.iter().zip(&shares.concepts_eq530))
        {
            row.operability = *s;
            row.operability_eq530 = *s530;
        }
        let dm = &runner.depths[d];
        out_depths.push(DepthEnvelope {
            bit_md_m: md,
            quasi_static_rpm: m.windows.t1.min_rpm,
            resonance_bands_rpm: data[d].bands.clone(),
            patterns: pattern_rows,
            concepts: concept_rows,
            critical_displacement_m: m.critical_displacement_m,
            critical_displacement_distributed_m: m.critical_displacement_distributed_m,
            no_rotation_max_heave_m: none_curve.at(wave0.period),
            no_rotation_heave_limit_capped: none_curve
                .point(wave0.period)
                .is_some_and(|p| p.capped),
            bhp_limit_heave_m: bhp,
            surface_torque_nm: m.surface_torque_nm,
            drilling_connections: drilling_per_depth[d],
            trip_connections: trip_per_depth[d],
            no_rotation_operability: shares.no_rotation,
            no_rotation_operability_eq530: shares.no_rotation_eq530,
            pressure_limited_share: shares.pressure_limited,
            elements: dm.model.len(),
            element_length_m: dm.settings.element_length,
        });
        depth_shares.push(shares);
    }

    // 6. the whole trip and well
    let trip_weight: f64 = trip_per_depth.iter().sum();
    let well_weight: f64 = trip_weight + drilling_per_depth.iter().sum::<f64>();
    let weighted = |f: &dyn Fn(usize, bool) -> f64| -> (f64, f64, f64) {
        // (trip share, well share, events per well)
        let mut trip = 0.0;
        let mut well = 0.0;
        let mut events = 0.0;
        for d in 0..depths.len() {
            let on_trip = f(d, true);
            let on_drill = f(d, false);
            trip += trip_per_depth[d] * on_trip;
            well += trip_per_depth[d] * on_trip + drilling_per_depth[d] * on_drill;
            events +=
                trip_per_depth[d] * (1.0 - on_trip) + drilling_per_depth[d] * (1.0 - on_drill);
        }
        (
            if trip_weight > 0.0 {
                trip / trip_weight
            } else {
                0.0
            },
            if well_weight > 0.0 {
                well / well_weight
            } else {
                0.0
            },
            events,
        )
    };
    let shares_of = |sim: &dyn Fn(usize, bool) -> f64, eq: &dyn Fn(usize, bool) -> f64| {
        let (trip, well, events) = weighted(sim);
        let (trip_eq530, well_eq530, _) = weighted(eq);
        Shares {
            trip,
            well,
            trip_eq530,
            well_eq530,
            events_per_well: events,
        }
    };
    let none_shares = shares_of(&|d, _| depth_shares[d].no_rotation, &|d, _| {
        depth_shares[d].no_rotation_eq530
    });
    let concept_shares: Vec<ConceptShares> = names
        .iter()
        .enumerate()
        .map(|(k, name)| {
            let on_drilling = drilling_concepts.contains(name);
            let on_trips = trip_concepts.contains(name);
            let applies = move |trip: bool| if trip { on_trips } else { on_drilling };
            let sim = |d: usize, trip: bool| {
                if applies(trip) {
                    depth_shares[d].concepts[k]
                } else {
                    depth_shares[d].no_rotation
                }
            };
            let eq = |d: usize, trip: bool| {
                if applies(trip) {
                    depth_shares[d].concepts_eq530[k]
                } else {
                    depth_shares[d].no_rotation_eq530
                }
            };
            let shares = shares_of(&sim, &eq);
            ConceptShares {
                name: name.clone(),
                on_drilling,
                on_trips,
                events_avoided_per_well: none_shares.events_per_well - shares.events_per_well,
                shares,
            }
        })
        .collect();
    let pressure_limited_trip = if trip_weight > 0.0 {
        (0..depths.len())
            .map(|d| trip_per_depth[d] * depth_shares[d].pressure_limited)
            .sum::<f64>()
            / trip_weight
    } else {
        0.0
    };

    let mut env = OperatingEnvelope {
        heave_height_m: wave0.height,
        heave_period_s: wave0.period,
        rpm_resolution: res,
        rpm_max,
        rpm_scan_step: scan,
        step_m: settings.step,
        heave_resolution_m: hres,
        heave_search_max_m: cap,
        duration_s: duration,
        excitations_per_rotation: settings.excitations_per_rotation,
        trapped_torque: c.trapped_torque,
        interval_top_md_m: top,
        curve_periods_s: all_periods,
        pressure_check: if window.is_some() {
            PressureCheck::Applied
        } else {
            PressureCheck::NoWindow
        },
        connections: Connections {
            drilling_per_well: drilling_total,
            drilling_from,
            trip_per_well: trip_total,
            trip_from,
            drilling_concepts,
            trip_concepts,
        },
        depths: out_depths,
        operability: EnvelopeOperability {
            sea_states: states.iter().filter(|s| s.state.probability > 0.0).count(),
            no_rotation: none_shares,
            concepts: concept_shares,
            pressure_limited_trip,
        },
        runs: runner.runs(),
        diverged_runs: runner.diverged(),
        pressure_runs,
        summary: Default::default(),
    };
    env.summary = summary::summarise(&env);
    Ok(env)
}
