//! Surge and swab in the slips for a study: the steady answer at the peak heave speed
//! (closed and open end), the bottom-hole pressure (BHP) of one connection for each rotation
//! pattern of the time-domain check (no rotation, continuous at the required speed, the
//! swivel sub's stop) against the pore and fracture pressures, and the typed findings.
//!
//! The transient of a pattern is driven by the connection simulator's axial node velocities
//! of the same pattern ([`simulator_record`]: the stick phases, the sudden slips and the
//! stretch of the string), on the RPM sweep's coarse elements
//! ([`super::sweep::SWEEP_ELEMENT_LENGTH`]) so that it stays affordable, over the study's
//! time in slips ([`connection_duration`]). When the simulator cannot run a pattern, every
//! pattern falls back to a rigid string at the rig floor's heave speed
//! ([`VelocityDriver::RigidHeave`], the same for every pattern, so that the patterns stay
//! comparable), and [`HydraulicsResult::driver_fallback`] says why.

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use super::{PatternGroup, RotationPattern, Skipped};
use crate::domain::hydraulics::HydraulicsSettings;
use crate::domain::Study;
use crate::hydraulics::connection::{self, VelocityRecord};
use crate::hydraulics::laws::Regime;
use crate::hydraulics::margins::{self, PatternMargins};
use crate::hydraulics::steady::SteadyResult;
use crate::hydraulics::transient::VelocitySign;
use crate::hydraulics::{HydraulicsError, PipeEnd};
use crate::simulation::{self, Rotation, RunSpec, Sea, SimulationSettings, StopPhase};

/// Spacing of the stored BHP history [s].
pub const TRACE_INTERVAL_S: f64 = 0.1;

/// Spacing of the rigid-heave velocity record [s] (the simulator's default output interval).
pub const RECORD_INTERVAL_S: f64 = 0.05;

/// Heave periods per connection at least: the time-domain check's three, the first left out
/// of the statistics as start-up ([`connection_duration`]).
pub const HEAVE_PERIODS: f64 = 3.0;

/// A transient range below this share of the steady one is reported as
/// [`HydraulicsFinding::TransientBelowSteady`] [-].
pub const TRANSIENT_BELOW_STEADY: f64 = 0.8;

/// Where the transient's pipe motion comes from.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum VelocityDriver {
    /// a rigid string at the rig floor's heave speed: no stick phases, no slips, the same for
    /// every rotation pattern
    RigidHeave,
    /// the connection simulator's axial node velocities for the pattern
    Simulator,
}

/// The BHP over the connection, every [`TRACE_INTERVAL_S`].
#[derive(Clone, Debug, Default, Serialize, Deserialize, PartialEq)]
pub struct BhpTrace {
    /// [s]
    pub time_s: Vec<f64>,
    /// back pressure + hydrostatic + dynamic [Pa]
    pub bhp_pa: Vec<f64>,
}

/// One rotation pattern's connection (the margins' keys are the JSON contract's).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct PatternBhp {
    /// `name` ("no_rotation", "continuous", "stop"), BHP extremes, range, sharpest rate,
    /// margins, inside the window
    #[serde(flatten)]
    pub margins: PatternMargins,
    pub pattern: RotationPattern,
    /// the concepts that turn the string this way
    pub concepts: Vec<String>,
    /// [rpm]
    pub surface_rpm: f64,
    /// where this pattern's pipe motion came from
    #[serde(default = "rigid")]
    pub driver: VelocityDriver,
    pub trace: BhpTrace,
    /// transient grid: cells, their length [m], the time step [s], the rate window [s]
    pub cells: usize,
    pub cell_length_m: f64,
    pub time_step_s: f64,
    pub rate_window_s: f64,
}

/// A fact about the BHP worth a sentence ([`crate::present::text::hydraulics_finding`]).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum HydraulicsFinding {
    /// the mud column alone is outside the window
    StaticOutsideWindow {
        static_bhp_pa: f64,
        pore_pa: f64,
        fracture_pa: f64,
    },
    /// a pattern's BHP leaves the window (a margin ≤ 0)
    LeavesWindow {
        pattern: RotationPattern,
        /// the concepts that turn the string this way
        #[serde(default)]
        concepts: Vec<String>,
        surge_margin_pa: f64,
        swab_margin_pa: f64,
    },
    /// the steady estimate at the peak heave speed leaves the window
    SteadyLeavesWindow {
        pipe_end: PipeEnd,
        surge_margin_pa: f64,
        swab_margin_pa: f64,
    },
    /// the transient range without rotation is well below the steady surge-to-swab range: the
    /// mud is compressible and a pressure wave needs `round_trip_s` to run down the string
    /// and back, a large part of the heave period
    TransientBelowSteady {
        steady_range_pa: f64,
        transient_range_pa: f64,
        round_trip_s: f64,
        heave_period_s: f64,
    },
    /// the annular flow is turbulent at the peak heave speed in an interval
    Turbulent {
        pipe_end: PipeEnd,
        from_md_m: f64,
        to_md_m: f64,
        reynolds_number: f64,
    },
    /// a rotating pattern against no rotation
    RotationChangesRange {
        pattern: RotationPattern,
        /// the concepts that turn the string this way
        #[serde(default)]
        concepts: Vec<String>,
        range_pa: f64,
        no_rotation_range_pa: f64,
    },
    /// the transient followed a rigid string: the patterns cannot differ
    RigidPipeDriver,
    /// the open-end steady answer could not be computed
    OpenEndUnavailable { reason: String },
}

/// Surge and swab of a study (`stickslip surge --json`).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct HydraulicsResult {
    /// the settings used (SI) and the fields that took their defaults
    pub settings: HydraulicsSettings,
    /// [m]
    pub bit_md_m: f64,
    /// [m]
    pub tvd_at_bit_m: f64,
    /// speed of sound in the mud √(K/ρ) [m/s]
    pub wave_speed_m_s: f64,
    /// 2·MD/c: a pressure wave from the surface to the bit and back [s]
    pub round_trip_s: f64,
    /// ρ·g·TVD [Pa]
    pub hydrostatic_pa: f64,
    /// back pressure + hydrostatic [Pa]
    pub static_bhp_pa: f64,
    /// [Pa]
    pub pore_pressure_pa: f64,
    /// [Pa]
    pub fracture_pressure_pa: f64,
    /// [m]
    pub heave_height_m: f64,
    /// [s]
    pub heave_period_s: f64,
    /// π·H/T [m/s]
    pub peak_heave_speed_m_s: f64,
    /// at the peak heave speed: closed end, then open end (when the string has a bore)
    pub steady: Vec<SteadyResult>,
    /// the BHP between the steady swab and surge, per entry of `steady`
    pub steady_margins: Vec<PatternMargins>,
    /// [`VelocityDriver::Simulator`] when every pattern ran on the simulator's node
    /// velocities, else [`VelocityDriver::RigidHeave`] (every pattern then falls back)
    pub driver: VelocityDriver,
    /// why the simulator could not drive the transient, when it could not
    #[serde(default)]
    pub driver_fallback: Option<String>,
    /// simulated connection [s]
    pub duration_s: f64,
    /// the statistics leave out the time before this [s]
    pub statistics_from_s: f64,
    /// no rotation, continuous rotation, the swivel sub's stop
    pub patterns: Vec<PatternBhp>,
    /// why only the no-rotation pattern ran, when so
    pub skipped: Option<Skipped>,
    pub findings: Vec<HydraulicsFinding>,
}

impl HydraulicsResult {
    /// The steady answer for the study's own pipe end.
    pub fn steady_for_study(&self) -> Option<&SteadyResult> {
        let end = self.settings.hydraulics.pipe_end;
        self.steady.iter().find(|s| s.pipe_end == end)
    }

    /// The pattern that `concept` turns the string with.
    pub fn pattern_of(&self, concept: &str) -> Option<&PatternBhp> {
        self.patterns
            .iter()
            .find(|p| p.concepts.iter().any(|c| c == concept))
    }
}

/// The JSON name of a pattern.
pub fn pattern_key(p: &RotationPattern) -> &'static str {
    match p {
        RotationPattern::NoRotation => "no_rotation",
        RotationPattern::Continuous => "continuous",
        RotationPattern::Stop { .. } => "stop",
        RotationPattern::Downhole { .. } => "downhole",
    }
}

fn rigid() -> VelocityDriver {
    VelocityDriver::RigidHeave
}

/// The connection the transient follows [s]: the study's time in slips
/// (`operability.time_in_slips`, default 2 min), and at least [`HEAVE_PERIODS`] heave
/// periods (the first is left out of the statistics as start-up).
pub fn connection_duration(study: &Study) -> f64 {
    study
        .operability
        .time_in_slips_s
        .max(HEAVE_PERIODS * study.heave.period)
}

/// The simulator's rotation for `pattern` at `surface_rpm` [rpm]: none, constant, or the
/// swivel sub's stop centred on the rig rising through mean sea level (as the time-domain
/// check runs it); a stop of no length is continuous rotation. A pattern runs as
/// [`RotationPattern::simulated`] says (downhole rotation as continuous at the top).
pub fn simulator_rotation(pattern: &RotationPattern, surface_rpm: f64) -> Rotation {
    let speed = surface_rpm * crate::units::RAD_PER_S_PER_RPM;
    match pattern.simulated() {
        _ if surface_rpm <= 0.0 => Rotation::None,
        RotationPattern::NoRotation => Rotation::None,
        RotationPattern::Continuous | RotationPattern::Downhole { .. } => {
            Rotation::Constant { speed }
        }
        RotationPattern::Stop { stop_s } if stop_s <= 0.0 => Rotation::Constant { speed },
        RotationPattern::Stop { stop_s } => Rotation::Stop {
            speed,
            length: stop_s,
            phase: StopPhase::MeanSeaLevel,
        },
    }
}

/// The simulator settings that drive the transient: the study's, with elements of
/// [`super::sweep::SWEEP_ELEMENT_LENGTH`] (or the shortest section, if shorter; or the
/// study's own length, if coarser) and the time step derived for them, as the RPM sweep.
pub fn driver_settings(study: &Study) -> Result<SimulationSettings, String> {
    let mut settings = study.simulation.clone();
    let shortest = study
        .sections()
        .map_err(|e| e.to_string())?
        .iter()
        .map(|s| s.length)
        .fold(f64::INFINITY, f64::min);
    settings.element_length = settings
        .element_length
        .max(super::sweep::SWEEP_ELEMENT_LENGTH.min(shortest));
    settings.time_step = None;
    Ok(settings)
}

/// The connection simulator's axial node velocities (positive down) of one `pattern` at
/// `surface_rpm` [rpm] in the study's regular heave, covering at least `duration_s` [s]
/// (the run goes on for a few output samples more, so that the record reaches the end).
/// `Err` with the simulator's reason when it cannot run or diverges.
pub fn simulator_record(
    study: &Study,
    pattern: &RotationPattern,
    surface_rpm: f64,
    duration_s: f64,
) -> Result<VelocityRecord, String> {
    let settings = driver_settings(study)?;
    let (model, dt) = simulation::prepare(study, &settings).map_err(|e| e.to_string())?;
    let spec = RunSpec {
        duration: duration_s + 3.0 * (settings.output_interval + dt),
        rotation: simulator_rotation(pattern, surface_rpm),
        sea: Sea::Regular(study.heave),
        drive_md: None,
        trapped_torque: Default::default(),
    };
    let options = simulation::RunOptions {
        node_velocities: true,
    };
    let r = simulation::run_model_with(&model, &settings, &spec, dt, &study.name, options)
        .map_err(|e| e.to_string())?;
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
    let samples = record.values_m_s.len() / record.node_md_m.len().max(1);
    let record_s = samples.saturating_sub(1) as f64 * record.sample_interval_s;
    if record_s < duration_s {
        return Err(format!(
            "the simulator's record ({record_s} s) is shorter than the connection ({duration_s} s)"
        ));
    }
    Ok(record)
}

/// The pipe motion of every pattern's connection of `duration_s` [s]: the simulator's node
/// records, or, when any of them cannot be made, a rigid string at the rig floor's regular
/// heave for all of them with the simulator's reason.
pub fn pattern_records(
    study: &Study,
    patterns: &[(RotationPattern, f64)],
    duration_s: f64,
) -> (Vec<VelocityRecord>, VelocityDriver, Option<String>) {
    let runs: Vec<Result<VelocityRecord, String>> = patterns
        .par_iter()
        .map(|(pattern, rpm)| simulator_record(study, pattern, *rpm, duration_s))
        .collect();
    match runs.into_iter().collect::<Result<Vec<_>, _>>() {
        Ok(records) => (records, VelocityDriver::Simulator, None),
        Err(reason) => {
            let rigid = connection::rigid_heave_record(
                &study.heave,
                study.total_depth,
                duration_s,
                RECORD_INTERVAL_S,
            );
            (
                vec![rigid; patterns.len()],
                VelocityDriver::RigidHeave,
                Some(reason),
            )
        }
    }
}

/// Surge and swab of `study`: the steady answer at its peak heave speed, and one connection
/// per rotation pattern of `groups` (no rotation first; the distinct patterns of the
/// study's concepts, [`crate::concepts::pattern_groups`]) — no rotation alone when there is
/// no required speed `min_rpm` [rpm], else each rotating pattern at it — driven by the
/// simulator's node velocities ([`pattern_records`]).
pub fn hydraulics(
    study: &Study,
    min_rpm: Option<f64>,
    groups: &[PatternGroup],
) -> Result<HydraulicsResult, HydraulicsError> {
    let settings = study.hydraulics.clone();
    let h = &settings.hydraulics;
    let tvd = connection::tvd_at_bit(study);
    let g = study.gravity;
    let hydrostatic = margins::hydrostatic_pressure(h.mud_density_kg_m3, g, tvd);
    let static_bhp = h.back_pressure_pa + hydrostatic;
    let mut findings = Vec::new();
    if static_bhp <= h.pore_pressure_pa_at_bit || static_bhp >= h.fracture_pressure_pa_at_bit {
        findings.push(HydraulicsFinding::StaticOutsideWindow {
            static_bhp_pa: static_bhp,
            pore_pa: h.pore_pressure_pa_at_bit,
            fracture_pa: h.fracture_pressure_pa_at_bit,
        });
    }

    let mut steady = Vec::new();
    for s in connection::steady_at_peak_heave(study)? {
        match s {
            Ok(s) => steady.push(s),
            Err(e) => findings.push(HydraulicsFinding::OpenEndUnavailable {
                reason: e.to_string(),
            }),
        }
    }
    let steady_margins: Vec<PatternMargins> = steady
        .iter()
        .map(|s| {
            let name = match s.pipe_end {
                PipeEnd::Closed => "steady_closed_end",
                PipeEnd::Open => "steady_open_end",
            };
            margins::from_steady(name, h, s, tvd, g)
        })
        .collect();

    // the connection, per pattern
    let duration = connection_duration(study);
    let statistics_from = study.heave.period.min(0.25 * duration);
    let mut patterns = vec![(RotationPattern::NoRotation, 0.0)];
    let mut concepts: Vec<Vec<String>> = vec![Vec::new()];
    let skipped = match min_rpm {
        Some(rpm) => {
            for g in groups
                .iter()
                .filter(|g| g.pattern != RotationPattern::NoRotation)
            {
                patterns.push((g.pattern, rpm));
                concepts.push(g.concepts.clone());
            }
            None
        }
        None => Some(Skipped::NoRequirement),
    };
    let model = connection::model(study, h.pipe_end)?;
    let (records, driver, driver_fallback) = pattern_records(study, &patterns, duration);
    let runs: Vec<Result<PatternBhp, HydraulicsError>> = patterns
        .into_par_iter()
        .zip(concepts)
        .zip(records.par_iter())
        .map(|(((pattern, rpm), concepts), record)| {
            let r = connection::connection_bhp(
                study,
                &model,
                &record.view(),
                duration,
                statistics_from,
                TRACE_INTERVAL_S,
            )?;
            let static_pa = h.back_pressure_pa + r.hydrostatic_pa;
            Ok(PatternBhp {
                margins: margins::from_transient(pattern_key(&pattern), h, &r),
                pattern,
                concepts,
                surface_rpm: rpm,
                driver,
                trace: BhpTrace {
                    time_s: r.time_s.clone(),
                    bhp_pa: r.bit_pressure_pa.iter().map(|p| static_pa + p).collect(),
                },
                cells: r.cells,
                cell_length_m: r.cell_length_m,
                time_step_s: r.time_step_s,
                rate_window_s: r.rate_window_s,
            })
        })
        .collect();
    let patterns = runs.into_iter().collect::<Result<Vec<_>, _>>()?;

    let result = HydraulicsResult {
        bit_md_m: study.total_depth,
        tvd_at_bit_m: tvd,
        wave_speed_m_s: model.wave_speed_m_s,
        round_trip_s: 2.0 * study.total_depth / model.wave_speed_m_s,
        hydrostatic_pa: hydrostatic,
        static_bhp_pa: static_bhp,
        pore_pressure_pa: h.pore_pressure_pa_at_bit,
        fracture_pressure_pa: h.fracture_pressure_pa_at_bit,
        heave_height_m: study.heave.height,
        heave_period_s: study.heave.period,
        peak_heave_speed_m_s: connection::peak_heave_speed(&study.heave),
        steady,
        steady_margins,
        driver,
        driver_fallback,
        duration_s: duration,
        statistics_from_s: statistics_from,
        patterns,
        skipped,
        findings,
        settings,
    };
    Ok(with_findings(result))
}

/// Add the findings that compare the parts of `r`.
fn with_findings(mut r: HydraulicsResult) -> HydraulicsResult {
    let end = r.settings.hydraulics.pipe_end;
    let mut more = Vec::new();
    if let Some((s, m)) = r
        .steady
        .iter()
        .zip(&r.steady_margins)
        .find(|(s, _)| s.pipe_end == end)
    {
        if !m.inside_window {
            more.push(HydraulicsFinding::SteadyLeavesWindow {
                pipe_end: end,
                surge_margin_pa: m.surge_margin_pa,
                swab_margin_pa: m.swab_margin_pa,
            });
        }
        for i in s.intervals.iter().filter(|i| i.regime == Regime::Turbulent) {
            more.push(HydraulicsFinding::Turbulent {
                pipe_end: end,
                from_md_m: i.from_md_m,
                to_md_m: i.to_md_m,
                reynolds_number: i.reynolds_number,
            });
        }
        let still = r
            .patterns
            .iter()
            .find(|p| p.pattern == RotationPattern::NoRotation);
        if let Some(p) = still {
            let steady_range = m.bhp_range_pa;
            if p.margins.bhp_range_pa < TRANSIENT_BELOW_STEADY * steady_range {
                more.push(HydraulicsFinding::TransientBelowSteady {
                    steady_range_pa: steady_range,
                    transient_range_pa: p.margins.bhp_range_pa,
                    round_trip_s: r.round_trip_s,
                    heave_period_s: r.heave_period_s,
                });
            }
        }
    }
    for p in r.patterns.iter().filter(|p| !p.margins.inside_window) {
        more.push(HydraulicsFinding::LeavesWindow {
            pattern: p.pattern,
            concepts: p.concepts.clone(),
            surge_margin_pa: p.margins.surge_margin_pa,
            swab_margin_pa: p.margins.swab_margin_pa,
        });
    }
    match r.driver {
        VelocityDriver::RigidHeave => more.push(HydraulicsFinding::RigidPipeDriver),
        VelocityDriver::Simulator => {
            if let Some(still) = r
                .patterns
                .iter()
                .find(|p| p.pattern == RotationPattern::NoRotation)
            {
                for p in r
                    .patterns
                    .iter()
                    .filter(|p| p.pattern != RotationPattern::NoRotation)
                {
                    more.push(HydraulicsFinding::RotationChangesRange {
                        pattern: p.pattern,
                        concepts: p.concepts.clone(),
                        range_pa: p.margins.bhp_range_pa,
                        no_rotation_range_pa: still.margins.bhp_range_pa,
                    });
                }
            }
        }
    }
    r.findings.extend(more);
    r
}

/// Each concept's BHP numbers from the pattern it turns the string with, for the trade
/// study's derived criteria ([`crate::scoring::concept_inputs`]).
pub fn concept_pressures(r: &HydraulicsResult) -> Vec<crate::scoring::ConceptPressure> {
    r.patterns
        .iter()
        .flat_map(|p| {
            p.concepts
                .iter()
                .map(move |c| crate::scoring::ConceptPressure {
                    concept: c.clone(),
                    bhp_range_pa: p.margins.bhp_range_pa,
                    surge_margin_pa: p.margins.surge_margin_pa,
                    swab_margin_pa: p.margins.swab_margin_pa,
                })
        })
        .collect()
}
