//! The rotating iron roughneck (thesis section 7.3): barrel slips in the kelly bushing turn
//! the string from the RKB while a torque tong locked to them breaks out and makes up the
//! connection, so the string never stops.

use serde::{Deserialize, Serialize};

use super::model::{
    floor_hazards, Answer, Capacity, CapexItem, CapexLine, Capital, ConceptDetail, ConceptModel,
    ConnectionStep, Context, Deliverable, Evaluation, ReviewQuestion, SpeedLimit, SpeedReference,
    StepName,
};
use super::{Check, CheckKind, ConceptError};
pub use crate::domain::concepts::IrnSettings;
use crate::domain::concepts::{ConceptSettings, RotationPattern};

use crate::units::RAD_PER_S_PER_RPM as RPM;

/// The steps of the rotating IRN's connection (section 7.3, tripping out then back in).
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum StepKind {
    TopDriveRotation,
    SpinUpRkb,
    SetSlips,
    BreakOut,
    SpinOut,
    RackBack,
    SpinUpTopDrive,
    SpinIn,
    MakeUp,
    PullSlips,
}

/// One step of the connection sequence.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Step {
    pub step: StepKind,
    pub top_drive_rpm: Option<f64>,
    pub rkb_rpm: f64,
    /// how long it takes [s]; `None` where the step is the conventional one, unchanged
    pub duration_s: Option<f64>,
    /// time this step adds to a conventional connection [s]
    pub added_s: f64,
}

/// Time [s] to spin a connection `turns` turns out or in with a speed difference
/// `speed_difference` [rad/s] between top drive and RKB: turns / Δn.
pub fn spin_time(turns: f64, speed_difference: f64) -> f64 {
    if speed_difference <= 0.0 {
        f64::INFINITY
    } else {
        turns * 2.0 * std::f64::consts::PI / speed_difference
    }
}

/// The timed sequence of section 7.3 at operating speed `speed` [rad/s]. The added time is
/// `transition` [s] (seamless top drive ↔ RKB hand-over, Table 10: 5 s each stand, half at
/// each hand-over), `make_up` [s] (rotating tong make-up, Table 10: 10 s each stand) and the
/// slower spins: spinning out and in at the speed difference takes `turns / Δn` each, against
/// `turns / n_conventional` today ([`spin_time`]). Table 10's 15 s leaves the spins out; with
/// 6 turns, Δn = 20 rpm and 60 rpm today they add 2 × (18 − 6) = 24 s. The other steps are
/// the conventional ones.
///
/// # Examples
///
/// ```
/// use stickslip::concepts::rotating_irn::sequence;
/// use stickslip::domain::concepts::IrnSettings;
/// use stickslip::units::RAD_PER_S_PER_RPM as RPM;
/// let s = IrnSettings {
///     rkb_max_speed: 250.0 * RPM, rkb_max_torque: 54_000.0, rkb_power: 745_700.0,
///     tong_make_up: 108_000.0, tong_break_out: 108_000.0,
///     spin_speed_difference: 20.0 * RPM, thread_turns: 6.0,
///     conventional_spin_speed: 60.0 * RPM, top_drive_max_speed: 250.0 * RPM,
///     mass: 1000.0, installation: 4.0 * 3600.0,
///     capex_usd: 0.0, development_usd: 0.0, failure_probability: 0.0, failure_recovery: 0.0,
/// };
/// let added: f64 = sequence(&s, 141.0 * RPM, 5.0, 10.0).iter().map(|x| x.added_s).sum();
/// // 5 s of hand-overs + 10 s make-up + 2 × (6/20 − 6/60) min = 15 + 24 s
/// assert!((added - 39.0).abs() < 1e-9);
/// ```
pub fn sequence(settings: &IrnSettings, speed: f64, transition: f64, make_up: f64) -> Vec<Step> {
    let n = speed / RPM;
    let dn = settings.spin_speed_difference / RPM;
    let spin = spin_time(settings.thread_turns, settings.spin_speed_difference);
    let spin_added =
        (spin - spin_time(settings.thread_turns, settings.conventional_spin_speed)).max(0.0);
    let s = |step: StepKind, td: Option<f64>, duration: Option<f64>, added: f64| Step {
        step,
        top_drive_rpm: td,
        rkb_rpm: n,
        duration_s: duration,
        added_s: added,
    };
    vec![
        s(StepKind::TopDriveRotation, Some(n), None, 0.0),
        s(
            StepKind::SpinUpRkb,
            Some(n),
            Some(transition / 2.0),
            transition / 2.0,
        ),
        s(StepKind::SetSlips, Some(n), None, 0.0),
        s(StepKind::BreakOut, Some(n), None, 0.0),
        s(StepKind::SpinOut, Some(n - dn), Some(spin), spin_added),
        s(StepKind::RackBack, None, None, 0.0),
        s(
            StepKind::SpinUpTopDrive,
            Some(n),
            Some(transition / 2.0),
            transition / 2.0,
        ),
        s(StepKind::SpinIn, Some(n + dn), Some(spin), spin_added),
        s(StepKind::MakeUp, Some(n), Some(make_up), make_up),
        s(StepKind::PullSlips, Some(n), None, 0.0),
    ]
}

/// The rotating IRN evaluated for one study.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct RotatingIrnResult {
    pub operating_rpm: f64,
    pub rkb_torque_nm: f64,
    pub rkb_power_w: f64,
    pub spin_speed_difference_rpm: f64,
    pub spin_time_s: f64,
    pub mass_kg: f64,
    pub installation_hours: f64,
    pub sequence: Vec<Step>,
    pub added_seconds_per_connection: f64,
    pub checks: Vec<Check>,
}

/// Evaluate the rotating IRN: RKB speed against the minimum RPM `min_speed` [rad/s], RKB
/// torque and power against the surface torque `surface_torque` [N·m], the tong against the
/// connection's make-up torque `make_up_torque` [N·m] (break-out sized for the full MUT,
/// which covers the 80–90 % of section 7.1.2), and the top drive's speed for the spin-in.
pub fn evaluate(
    settings: &IrnSettings,
    surface_torque: f64,
    min_speed: f64,
    make_up_torque: f64,
    transition: f64,
    make_up: f64,
) -> RotatingIrnResult {
    let speed = min_speed;
    let seq = sequence(settings, speed, transition, make_up);
    let added: f64 = seq.iter().map(|s| s.added_s).sum();
    let power = surface_torque * speed;
    let checks = vec![
        Check::new(CheckKind::RkbSpeed, speed, settings.rkb_max_speed),
        // the tong makes up against the barrel slips: the RKB reacts the make-up torque on
        // top of the string's own torque (section 7.3)
        Check::new(
            CheckKind::RkbTorque,
            make_up_torque + surface_torque,
            settings.rkb_max_torque,
        ),
        Check::new(CheckKind::RkbPower, power, settings.rkb_power),
        Check::new(CheckKind::TongMakeUp, make_up_torque, settings.tong_make_up),
        Check::new(
            CheckKind::TongBreakOut,
            make_up_torque,
            settings.tong_break_out,
        ),
        Check::new(
            CheckKind::TopDriveSpinInSpeed,
            speed + settings.spin_speed_difference,
            settings.top_drive_max_speed,
        ),
    ];
    RotatingIrnResult {
        operating_rpm: speed / RPM,
        rkb_torque_nm: surface_torque,
        rkb_power_w: power,
        spin_speed_difference_rpm: settings.spin_speed_difference / RPM,
        spin_time_s: spin_time(settings.thread_turns, settings.spin_speed_difference),
        mass_kg: settings.mass,
        installation_hours: settings.installation / 3600.0,
        sequence: seq,
        added_seconds_per_connection: added,
        checks,
    }
}

/// The name of the concept.
pub const NAME: &str = "Rotating IRN";

/// The rotating IRN as a concept ([`super::BUILT_IN`]): the rotary turns the string in the
/// slips while the rotating tong breaks out and makes up the connection; installed once on
/// the drill floor.
pub struct RotatingIrn;

impl ConceptModel for RotatingIrn {
    fn name(&self) -> &str {
        NAME
    }

    fn pattern(&self, _: &ConceptSettings) -> RotationPattern {
        RotationPattern::Continuous
    }

    fn evaluate(&self, x: &Context) -> Result<Evaluation, ConceptError> {
        let s = x.settings;
        let irn = &s.irn;
        let surface_torque = x.requirements.surface_torque_nm;
        let r = evaluate(
            irn,
            surface_torque,
            x.requirement.speed,
            s.make_up_torque,
            s.connection.transition,
            s.connection.irn_make_up,
        );
        // the RKB's speed, capped by its power at the surface torque and by the top drive's
        // spin-in margin
        let check = |check| SpeedLimit::Check { check };
        let deliverable = Deliverable::lowest(
            &[
                (irn.rkb_max_speed, check(CheckKind::RkbSpeed)),
                (
                    irn.rkb_power / surface_torque.max(1e-9),
                    check(CheckKind::RkbPower),
                ),
                (
                    irn.top_drive_max_speed - irn.spin_speed_difference,
                    check(CheckKind::TopDriveSpinInSpeed),
                ),
            ],
            SpeedReference::Rotary,
        );
        let sequence = r
            .sequence
            .iter()
            .filter(|step| step.added_s > 0.0)
            .map(|step| ConnectionStep {
                step: StepName::RotatingIrn { step: step.step },
                added_s: step.added_s,
            })
            .collect();
        let make_up = x.requirements.make_up_torque_nm;
        Ok(Evaluation {
            checks: r.checks.clone(),
            capacity: Capacity {
                speed_rpm: irn.rkb_max_speed / RPM,
                torque_nm: irn.rkb_max_torque,
                power_w: Some(irn.rkb_power),
            },
            deliverable,
            sequence,
            // installed once on the drill floor: not per trip
            installation_s_per_trip: 0.0,
            capital: Capital {
                items: vec![CapexLine::new(
                    CapexItem::RotatingKellyBushing,
                    irn.capex_usd,
                    1,
                )],
                development_usd: Some(irn.development_usd),
            },
            mass_kg: r.mass_kg,
            reliability_per_connection: Some(1.0 - irn.failure_probability),
            failure_recovery_s: Some(irn.failure_recovery),
            review: std::iter::once(ReviewQuestion::IrnMakeUpReaction {
                make_up_torque_nm: make_up,
                string_torque_nm: surface_torque,
                rkb_max_torque_nm: irn.rkb_max_torque,
                answer: Answer::from_pass(make_up + surface_torque <= irn.rkb_max_torque),
            })
            .chain(floor_hazards(
                RotationPattern::Continuous,
                true,
                x.requirement.speed / RPM,
                surface_torque,
            ))
            .collect(),
            detail: ConceptDetail::RotatingIrn(r),
        })
    }
}
