//! The swivel sub (thesis section 7.2): a sub on top of each stand that, activated at the
//! rig floor, lets the RKB keep the string below turning while the stand above is broken
//! out or made up as usual.

use serde::{Deserialize, Serialize};

use super::model::{
    Answer, Capacity, ConceptDetail, ConceptModel, ConnectionStep, Context, Deliverable,
    Evaluation, ReviewQuestion, SpeedLimit, SpeedReference, StepName,
};
use super::{Check, CheckKind, ConceptError};
pub use crate::domain::concepts::SwivelSettings;
use crate::domain::concepts::{ConceptSettings, RotationPattern};
use crate::domain::{GeometryError, Study};
use crate::mechanics::MechanicsError;
use crate::units::RAD_PER_S_PER_RPM as RPM;

/// How an end of the slip interval was set.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum IntervalEnd {
    /// the kick-off point: where the string first touches the wall
    KickOff,
    /// where x_crit reaches twice the heave amplitude: deeper, the BHA stays put
    CriticalDisplacement,
    /// the study's total depth
    TotalDepth,
    /// `concepts.interval_top` / `concepts.interval_bottom`
    Setting,
}

/// Where axial slip is possible during a trip: bit depths from `top_md_m` to `bottom_md_m`.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct SlipInterval {
    /// where the string first has wall contact (the kick-off point) [m]
    pub top_md_m: f64,
    /// where x_crit reaches twice the heave amplitude, or TD [m]
    pub bottom_md_m: f64,
    pub length_m: f64,
    /// how the top was set
    pub top_from: IntervalEnd,
    /// how the bottom was set
    pub bottom_from: IntervalEnd,
    /// x_crit at the bottom of the interval [m]
    pub critical_displacement_at_bottom_m: Option<f64>,
}

/// x_crit [m] (eq. 5.17, the mechanics core's thesis-basis stiffness) for the study's well
/// and string cut or extended to bit depth `total_depth` [m].
pub fn critical_displacement_at(study: &Study, total_depth: f64) -> Result<f64, MechanicsError> {
    Ok(crate::mechanics::analyse(&study.with_total_depth(total_depth)?)?.critical_displacement_m)
}

/// The bit depth [m] at which x_crit reaches `limit` [m] (twice the heave amplitude: a longer
/// string keeps its BHA stationary, section 5.3.1), searched between `shallowest` and the
/// study's TD by bisection to `tolerance` [m]; `None` when x_crit stays below the limit down
/// to TD. x_crit grows with string length (more drag, softer string), so the root is unique.
pub fn depth_where_critical_displacement_reaches(
    study: &Study,
    limit: f64,
    shallowest: f64,
    tolerance: f64,
) -> Result<Option<(f64, f64)>, MechanicsError> {
    let td = study.total_depth;
    let at_td = critical_displacement_at(study, td)?;
    if at_td < limit {
        return Ok(None);
    }
    let mut lo = shallowest.min(td);
    let at_lo = critical_displacement_at(study, lo)?;
    if at_lo >= limit {
        return Ok(Some((lo, at_lo)));
    }
    let mut hi = td;
    let mut at_hi = at_td;
    while hi - lo > tolerance {
        let mid = 0.5 * (lo + hi);
        let x = critical_displacement_at(study, mid)?;
        if x >= limit {
            hi = mid;
            at_hi = x;
        } else {
            lo = mid;
        }
    }
    Ok(Some((hi, at_hi)))
}

/// Subs needed: one per stand whose connection falls in the interval, interval length /
/// stand length rounded up (section 7.2: "only necessary in the interval where axial stick
/// slip is a problem"). `interval_length` and `stand_length` [m].
pub fn subs_needed(interval_length: f64, stand_length: f64) -> u32 {
    super::connection::connections(interval_length, stand_length)
}

/// Time [s] to wind back the twist lost in a stop: the share `restore_fraction` of the
/// twist `twist` [rad] at `operating_speed` [rad/s] (eq. 5.30 turned around); 0 when the
/// speed is 0 (no requirement).
pub fn restore_time(twist: f64, restore_fraction: f64, operating_speed: f64) -> f64 {
    if operating_speed <= 0.0 {
        0.0
    } else {
        restore_fraction * twist / operating_speed
    }
}

/// Friction torque of the swivel's bearing [N·m]: μ_b · W · d_b / 2 for an axial load `load`
/// [N], bearing friction coefficient `friction` [-] and mean bearing diameter `diameter` [m]
/// (plain thrust bearing, Coulomb friction at the mean radius).
pub fn bearing_friction_torque(friction: f64, load: f64, diameter: f64) -> f64 {
    friction * load * diameter / 2.0
}

/// The swivel sub evaluated for one study.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct SwivelSubResult {
    pub subs: u32,
    pub stand_length_m: f64,
    pub interval: SlipInterval,
    /// the surface torque the locked sub carries [N·m]
    pub locked_torque_nm: f64,
    pub locked_torque_rating_nm: f64,
    /// T/4: from mean sea level to the crest [s]
    pub time_budget_s: f64,
    pub activation_stop_s: f64,
    pub operating_rpm: f64,
    pub twist_rad: f64,
    pub restore_time_s: f64,
    /// budget left after the stop and the restore [s]
    pub time_to_spare_s: f64,
    /// axial load on the bearing when active: one stand in air [N]
    pub bearing_load_n: f64,
    pub bearing_friction_torque_nm: f64,
    pub unit_mass_kg: f64,
    pub total_mass_kg: f64,
    pub unit_cost_usd: f64,
    pub total_cost_usd: f64,
    pub checks: Vec<Check>,
}

/// Evaluate the swivel sub: count over the slip interval, the locked torque against the
/// surface torque `surface_torque` [N·m], and the activation budget: a stop of
/// `activation_stop` timed at mean sea level plus the twist restore must fit in the T/4
/// before the heave slows at the crest (section 7.2, fifth note). `twist` [rad],
/// `min_speed` [rad/s] (the minimum RPM for T1), `heave_period` [s], `stand_length` [m],
/// `stand_weight` [N].
#[allow(clippy::too_many_arguments)]
pub fn evaluate(
    settings: &SwivelSettings,
    interval: SlipInterval,
    stand_length: f64,
    stand_weight: f64,
    surface_torque: f64,
    twist: f64,
    restore_fraction: f64,
    min_speed: f64,
    heave_period: f64,
) -> SwivelSubResult {
    let subs = subs_needed(interval.length_m, stand_length);
    let operating = settings.operating_speed.unwrap_or(min_speed);
    let restore = restore_time(twist, restore_fraction, operating);
    let budget = heave_period / 4.0;
    let needed = settings.activation_stop + restore;
    let bearing = bearing_friction_torque(
        settings.bearing_friction,
        stand_weight,
        settings.bearing_diameter,
    );
    let checks = vec![
        Check::new(
            CheckKind::LockedTorque,
            surface_torque,
            settings.locked_torque_rating,
        ),
        Check::new(CheckKind::ActivationTimeBudget, needed, budget),
    ];
    SwivelSubResult {
        subs,
        stand_length_m: stand_length,
        interval,
        locked_torque_nm: surface_torque,
        locked_torque_rating_nm: settings.locked_torque_rating,
        time_budget_s: budget,
        activation_stop_s: settings.activation_stop,
        operating_rpm: operating * 60.0 / (2.0 * std::f64::consts::PI),
        twist_rad: twist,
        restore_time_s: restore,
        time_to_spare_s: budget - needed,
        bearing_load_n: stand_weight,
        bearing_friction_torque_nm: bearing,
        unit_mass_kg: settings.unit_mass,
        total_mass_kg: subs as f64 * settings.unit_mass,
        unit_cost_usd: settings.unit_cost_usd,
        total_cost_usd: subs as f64 * settings.unit_cost_usd,
        checks,
    }
}

/// The name of the concept.
pub const NAME: &str = "Swivel sub";

/// The swivel sub as a concept ([`super::BUILT_IN`]): one sub per stand of the slip
/// interval; the top drive keeps turning the string through a connection but for the
/// activation stop, timed at mean sea level, after which the twist is restored.
pub struct SwivelSub;

/// The swivel-sub string's reliability: one sub per connection of the slip interval.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct StringReliability {
    pub subs: u32,
    /// per sub and trip [-]
    pub failure_probability_per_sub: f64,
    /// no sub fails over one trip: (1 − p)ⁿ [-]
    pub string_reliability: f64,
    /// expected failed subs per trip: n·p
    pub expected_failures_per_trip: f64,
}

/// A string that loses a sub on more than one trip in ten is not a string to pilot.
pub const STRING_RELIABILITY_TO_PILOT: f64 = 0.9;

impl ConceptModel for SwivelSub {
    fn name(&self) -> &str {
        NAME
    }

    fn pattern(&self, s: &ConceptSettings) -> RotationPattern {
        RotationPattern::Stop {
            stop_s: s.swivel.activation_stop,
        }
    }

    fn evaluate(&self, x: &Context) -> Result<Evaluation, ConceptError> {
        let (study, s) = (x.study, x.settings);
        let stand = x.stand_length;
        let sections = study.sections()?;
        let top_section = sections.last().ok_or(GeometryError::NoSections)?;
        let stand_weight = top_section.weight_per_length * stand * study.gravity;
        let operating_speed = x.requirement.speed;
        let mut settings = s.swivel.clone();
        settings.operating_speed = Some(operating_speed);
        // the locked sub holds at the make-up torque of the connection it sits in
        if !s.swivel.locked_torque_rating_given {
            settings.locked_torque_rating = study.weakest_make_up_torque(
                x.interval.top_md_m,
                x.interval.bottom_md_m,
                s.make_up_torque,
            );
        }
        let r = evaluate(
            &settings,
            x.interval.clone(),
            stand,
            stand_weight,
            x.requirements.surface_torque_nm,
            x.mechanics.twist_rad,
            study.restore_fraction,
            operating_speed,
            study.heave.period,
        );
        let p = s.swivel.failure_probability;
        let reliability = StringReliability {
            subs: r.subs,
            failure_probability_per_sub: p,
            string_reliability: super::series_reliability(r.subs, p),
            expected_failures_per_trip: r.subs as f64 * p,
        };
        let top_drive = s.irn.top_drive_max_speed;
        Ok(Evaluation {
            checks: r.checks.clone(),
            capacity: Capacity {
                speed_rpm: top_drive / RPM,
                torque_nm: r.locked_torque_rating_nm,
                power_w: None,
            },
            // the top drive turns the string: its rating is the limit
            deliverable: Deliverable::lowest(
                &[(top_drive, SpeedLimit::TopDriveRating)],
                SpeedReference::TopDrive,
            ),
            sequence: vec![
                ConnectionStep {
                    step: StepName::SwivelActivation,
                    added_s: s.connection.swivel_activation,
                },
                ConnectionStep {
                    step: StepName::Transition,
                    added_s: s.connection.transition,
                },
            ],
            installation_s_per_trip: 0.0,
            capex_usd: Some(r.total_cost_usd),
            mass_kg: r.total_mass_kg,
            // each sub is used at one connection per trip
            reliability_per_connection: Some(1.0 - p),
            review: vec![ReviewQuestion::SwivelLeakPoints {
                answer: Answer::from_pass(
                    reliability.string_reliability >= STRING_RELIABILITY_TO_PILOT,
                ),
                reliability,
            }],
            detail: ConceptDetail::SwivelSub(r),
        })
    }
}
