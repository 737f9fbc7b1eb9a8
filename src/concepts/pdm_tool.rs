//! The downhole PDM tool (thesis section 7.1): N positive displacement motors in parallel or
//! in series driving a planetary stage, fed by the rig's mud pumps through a continuous
//! circulation system.
//!
//! Motor model (section 7.1.1): torque ∝ differential pressure, speed ∝ flow (optionally
//! drooping with load). Stack: parallel = same Δp, flow × N; series = same flow, Δp × N.
//! Planetary stage of ratio i and efficiency η: torque × i × η, speed ÷ i.

use serde::{Deserialize, Serialize};

use super::model::{
    Answer, Capacity, ConceptDetail, ConceptModel, ConnectionStep, Context, Deliverable,
    Evaluation as ConceptEvaluation, ReviewQuestion, SpeedLimit, SpeedReference, StepName,
    BOP_BORE_M,
};
use super::{Check, CheckKind, ConceptError};
use crate::domain::catalog::{CatalogError, Catalogs};
pub use crate::domain::catalog::{Liner, Motor, Pump};
pub use crate::domain::concepts::Arrangement;
use crate::domain::concepts::{ConceptSettings, PdmSettings, RotationPattern};

use crate::units::RAD_PER_S_PER_RPM as RPM;

/// Torque of one motor at differential pressure `differential_pressure` [Pa] [N·m]:
/// proportional to Δp through the catalogue's operational point (section 7.1.1, first bullet).
pub fn motor_torque(motor: &Motor, differential_pressure: f64) -> f64 {
    motor.operational_torque * differential_pressure / motor.operational_pressure
}

/// Differential pressure [Pa] at which one motor gives `torque` [N·m]: the inverse of
/// [`motor_torque`] (section 7.1.1, torque proportional to Δp).
pub fn differential_pressure_for_torque(motor: &Motor, torque: f64) -> f64 {
    torque / motor.operational_torque * motor.operational_pressure
}

/// Speed of one motor [rad/s] at flow `flow` [m³/s] and differential pressure
/// `differential_pressure` [Pa]: speed-to-flow ratio × flow (section 7.1.1, second bullet),
/// less the optional droop, a share `speed_droop` of the speed at the operational Δp.
pub fn motor_speed(motor: &Motor, flow: f64, differential_pressure: f64) -> f64 {
    motor.speed_per_flow
        * flow
        * (1.0 - motor.speed_droop * differential_pressure / motor.operational_pressure)
}

/// The PDM tool cannot be sized.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PdmError {
    #[error("no pump to choose from")]
    NoPump,
    #[error("the design space is empty (no motor, pump, gear ratio or arrangement)")]
    EmptyDesignSpace,
    #[error(transparent)]
    Catalog(#[from] CatalogError),
}

/// What a motor stack with its planetary stage delivers.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct ToolOutput {
    /// output torque at the motors' operational Δp [N·m]
    pub torque: f64,
    /// output speed [rad/s]
    pub speed: f64,
    /// rated power output of the stack after the gear [W]
    pub power_capacity: f64,
    /// flow through one motor [m³/s]
    pub motor_flow: f64,
    /// flow the pumps must deliver [m³/s]
    pub total_flow: f64,
    /// pressure drop across the tool at the operational Δp, no-load drop included [Pa]
    pub pressure_drop: f64,
}

/// Output of `motors` motors in `arrangement` on a planetary stage of ratio `gear_ratio`
/// [-] (≥ 1) and efficiency `gear_efficiency` [-], each motor at flow `motor_flow` [m³/s]
/// and loaded to its operational differential pressure (section 7.1.1):
///
/// - torque  T = N · T_op · i · η
/// - speed   n = k · Q · (1 − droop) / i
/// - power   P = N · P_rated · η
/// - flow    parallel N · Q, series Q
/// - Δp_tool parallel Δp_op + Δp_no-load, series N · (Δp_op + Δp_no-load)
pub fn tool_output(
    motor: &Motor,
    motors: u32,
    arrangement: Arrangement,
    gear_ratio: f64,
    gear_efficiency: f64,
    motor_flow: f64,
) -> ToolOutput {
    let n = motors as f64;
    let dp = motor.operational_pressure;
    let per_motor_drop = dp + motor.no_load_pressure_drop;
    let (total_flow, pressure_drop) = match arrangement {
        Arrangement::Parallel => (n * motor_flow, per_motor_drop),
        Arrangement::Series => (motor_flow, n * per_motor_drop),
    };
    ToolOutput {
        torque: n * motor_torque(motor, dp) * gear_ratio * gear_efficiency,
        speed: motor_speed(motor, motor_flow, dp) / gear_ratio,
        power_capacity: n * motor.operational_power * gear_efficiency,
        motor_flow,
        total_flow,
        pressure_drop,
    }
}

/// Flow of `count` pumps with liner `liner` at `spm` strokes per minute [m³/s]:
/// count · V_stroke · spm / 60 · η_vol (the table's basis: 100 % volumetric efficiency).
pub fn pump_flow(pump: &Pump, liner: &Liner, spm: f64, count: u32) -> f64 {
    count as f64 * liner.volume_per_stroke * spm / 60.0 * pump.volumetric_efficiency
}

/// Input power one pump draws [W] to deliver `flow` [m³/s] at `pressure` [Pa]:
/// hydraulic power p·Q over the mechanical efficiency (the table's 90 % basis).
pub fn pump_input_power(pump: &Pump, pressure: f64, flow: f64) -> f64 {
    pressure * flow / pump.mechanical_efficiency
}

/// The pumps chosen for a flow and standpipe pressure.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct PumpSetup {
    pub pump: String,
    pub count: u32,
    /// [m]
    pub liner: f64,
    pub spm: f64,
    /// delivered flow, all pumps [m³/s]
    pub flow: f64,
    /// [Pa]
    pub max_pressure: f64,
    /// input power per pump [W]
    pub input_power: f64,
    pub rated_spm: f64,
    /// [W]
    pub rated_input_power: f64,
    /// flow per pump above which the valves wear faster [m³/s]
    pub valve_life_flow: Option<f64>,
}

/// How pumps may be chosen.
#[derive(Clone, Debug, PartialEq)]
pub struct PumpChoice {
    /// a fixed pump count, or `None` for the fewest of `available` that work
    pub count: Option<u32>,
    pub available: u32,
    /// a fixed liner diameter [m]
    pub liner: Option<f64>,
    /// a fixed pump speed [spm]
    pub spm: Option<f64>,
    /// pump speed is rounded up to a multiple of this [spm]
    pub spm_step: f64,
}

/// Margins of the four pump checks (flow, pressure, speed, power): capacity/requirement − 1.
fn pump_margins(setup: &PumpSetup, flow_needed: f64, pressure: f64) -> [f64; 4] {
    [
        setup.flow / flow_needed - 1.0,
        setup.max_pressure / pressure - 1.0,
        setup.rated_spm / setup.spm - 1.0,
        setup.rated_input_power / setup.input_power - 1.0,
    ]
}

fn setup_for(pump: &Pump, liner: &Liner, count: u32, spm: f64, pressure: f64) -> PumpSetup {
    let flow = pump_flow(pump, liner, spm, count);
    PumpSetup {
        pump: pump.name.clone(),
        count,
        liner: liner.diameter,
        spm,
        flow,
        max_pressure: liner.max_discharge_pressure,
        input_power: pump_input_power(pump, pressure, flow / count as f64),
        rated_spm: pump.rated_spm,
        rated_input_power: pump.rated_input_power,
        valve_life_flow: pump.valve_life_flow,
    }
}

/// Choose pumps for `flow_needed` [m³/s] at standpipe pressure `pressure` [Pa] from `pumps`:
/// every pump model, count (fixed, or 1..=available) and liner (fixed or every liner), with
/// the speed (fixed, or the flow needed rounded up to `spm_step`). The choice: a setup that
/// passes all four checks (flow, pressure, speed, power) and has headroom — pressure, speed
/// and power above their limits and the flow per pump within the valve-life limit — with
/// the fewest pumps, then the largest smallest margin; a setup that passes at a limit (a
/// pump at its rated speed) only when none has headroom, as a driller runs the rig's third
/// pump rather than two at their rating; when none passes, the largest smallest margin.
/// Returns the setup and its four margins. Errors when a fixed liner is not in a table.
pub fn choose_pumps(
    pumps: &[&Pump],
    flow_needed: f64,
    pressure: f64,
    choice: &PumpChoice,
) -> Result<(PumpSetup, [f64; 4]), PdmError> {
    // (setup, margins, rank key)
    type Candidate = (PumpSetup, [f64; 4], (bool, bool, i64, f64));
    let mut best: Option<Candidate> = None;
    let counts: Vec<u32> = match choice.count {
        Some(n) => vec![n],
        None => (1..=choice.available.max(1)).collect(),
    };
    for pump in pumps {
        let liners: Vec<&Liner> = match choice.liner {
            Some(d) => vec![pump.liner(d)?],
            None => pump.liners.iter().collect(),
        };
        for &count in &counts {
            for liner in &liners {
                let spm = match choice.spm {
                    Some(s) => s,
                    None => {
                        let per_stroke = count as f64 * liner.volume_per_stroke / 60.0
                            * pump.volumetric_efficiency;
                        let raw = flow_needed / per_stroke;
                        ((raw / choice.spm_step) - 1e-9).ceil().max(1.0) * choice.spm_step
                    }
                };
                let setup = setup_for(pump, liner, count, spm, pressure);
                let m = pump_margins(&setup, flow_needed, pressure);
                let worst = m.iter().copied().fold(f64::INFINITY, f64::min);
                let ok = worst >= 0.0;
                // headroom: every limit but the flow (its margin is the speed rounding) above
                // the requirement, and the valves inside their life
                let within_valve_life = setup
                    .valve_life_flow
                    .is_none_or(|l| setup.flow / count as f64 <= l * (1.0 + 1e-9));
                let headroom = ok && m[1..].iter().all(|&x| x > 1e-9) && within_valve_life;
                // rank: feasible first, with headroom first, then fewer pumps (feasible only),
                // then the worst margin
                let key = (ok, headroom, if ok { -(count as i64) } else { 0 }, worst);
                let better = best.as_ref().is_none_or(|(_, _, k)| key > *k);
                if better {
                    best = Some((setup, m, key));
                }
            }
        }
    }
    best.map(|(s, m, _)| (s, m)).ok_or(PdmError::NoPump)
}

/// What the tool must deliver at its install depth (fed by the mechanics core).
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct Requirement {
    /// torque at the install depth [N·m]
    pub torque: f64,
    /// minimum speed [rad/s] (0: no requirement)
    pub speed: f64,
    /// power the tool must deliver [W] when it is not torque × speed (an envelope over bit
    /// depths pairs each depth's torque with its own speed)
    pub power_demand: Option<f64>,
}

impl Requirement {
    /// Torque [N·m] and speed [rad/s], power = torque × speed.
    pub fn new(torque: f64, speed: f64) -> Requirement {
        Requirement {
            torque,
            speed,
            power_demand: None,
        }
    }

    /// [W]
    pub fn power(&self) -> f64 {
        self.power_demand.unwrap_or(self.torque * self.speed)
    }
}

/// A motor stack to evaluate.
#[derive(Clone, Debug, PartialEq)]
pub struct Stack<'a> {
    pub motor: &'a Motor,
    pub motors: u32,
    pub arrangement: Arrangement,
    pub gear_ratio: f64,
    pub gear_efficiency: f64,
    /// flow through each motor [m³/s]
    pub motor_flow: f64,
}

/// Limits around the tool that are not the motors' or pumps'.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ToolLimits {
    /// frictional pressure loss of the rest of the circulating system [Pa]
    pub circulating_loss: f64,
    /// make-up torque of the connections above the tool [N·m]
    pub make_up_torque: f64,
    /// break-out torque as a share of the make-up torque [-] (section 7.1.2: 0.8–0.9)
    pub breakout_fraction: f64,
}

/// The PDM checks, in the order a blocking limit is reported: power first (no gear ratio or
/// arrangement changes it), then torque and speed (traded by the gear), the connections
/// above the tool, then the pumps.
pub const PDM_CHECKS: [CheckKind; 8] = [
    CheckKind::Power,
    CheckKind::OutputTorque,
    CheckKind::OutputSpeed,
    CheckKind::BreakoutTorque,
    CheckKind::PumpFlow,
    CheckKind::StandpipePressure,
    CheckKind::PumpSpeed,
    CheckKind::PumpPower,
];

/// Margins of the eight checks of [`PDM_CHECKS`] (capacity/requirement − 1; +∞ where the
/// requirement is zero) and the values behind them.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Evaluation {
    output: ToolOutput,
    standpipe_pressure: f64,
    margins: [f64; 8],
}

fn margin(capacity: f64, requirement: f64) -> f64 {
    if requirement <= 0.0 {
        f64::INFINITY
    } else {
        capacity / requirement - 1.0
    }
}

fn evaluate_stack(
    stack: &Stack,
    req: &Requirement,
    limits: &ToolLimits,
    pump_margins: Option<[f64; 4]>,
) -> Evaluation {
    let out = tool_output(
        stack.motor,
        stack.motors,
        stack.arrangement,
        stack.gear_ratio,
        stack.gear_efficiency,
        stack.motor_flow,
    );
    let pm = pump_margins.unwrap_or([f64::INFINITY; 4]);
    Evaluation {
        output: out,
        standpipe_pressure: out.pressure_drop + limits.circulating_loss,
        margins: [
            margin(out.power_capacity, req.power()),
            margin(out.torque, req.torque),
            margin(out.speed, req.speed),
            margin(limits.breakout_fraction * limits.make_up_torque, out.torque),
            pm[0],
            pm[1],
            pm[2],
            pm[3],
        ],
    }
}

/// One sized configuration: the `stickslip pump-size --json` contract, SI.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Sizing {
    pub motor: String,
    pub motors: u32,
    pub arrangement: Arrangement,
    pub gear_ratio: f64,
    pub gear_efficiency: f64,
    pub output_torque_nm: f64,
    pub output_rpm: f64,
    /// flow through each motor [m³/s]
    pub motor_flow_m3_s: f64,
    /// flow through the tool [m³/s]
    pub total_flow_m3_s: f64,
    /// the tool's pressure drop plus the rest of the circulating system [Pa]
    pub standpipe_pressure_pa: f64,
    pub pump: String,
    pub pumps: u32,
    /// [m]
    pub liner_m: f64,
    /// pump speed [strokes per minute]
    pub spm: f64,
    /// flow the pumps deliver [m³/s]
    pub pump_flow_m3_s: f64,
    /// output torque × output speed at the operating point [W]
    pub power_w: f64,
    pub required_torque_nm: f64,
    pub required_rpm: f64,
    pub required_power_w: f64,
    /// rated power of the stack after the gear [W]
    pub power_capacity_w: f64,
    pub feasible: bool,
    /// the check with the smallest margin: what fails, or what binds first
    pub limiting_factor: CheckKind,
    /// the smallest margin of the checks (pump flow only when it fails: its margin is spm rounding)
    pub min_margin: Option<f64>,
    pub checks: Vec<Check>,
    pub warnings: Vec<SizingWarning>,
}

/// Something about a sized configuration a designer should know although it passes.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum SizingWarning {
    /// the flow per pump is above the table's valve-life limit
    ValveLife {
        pump: String,
        per_pump_m3_s: f64,
        limit_m3_s: f64,
    },
    /// the flow per motor is outside the motor's range
    MotorFlowOutOfRange { motor: String, motor_flow_m3_s: f64 },
}

/// The binding check and its margin: the smallest margin of all checks, except that the
/// pump-flow margin counts only when it fails (the pump speed is chosen to just meet the
/// flow, so that margin is rounding, not headroom). Ranks configurations and names the
/// limiting factor.
fn binding(margins: &[f64; 8]) -> (usize, f64) {
    let mut best = (0, f64::INFINITY);
    for (k, &m) in margins.iter().enumerate() {
        if k == 4 && m >= 0.0 {
            continue;
        }
        if m < best.1 {
            best = (k, m);
        }
    }
    best
}

fn sizing(
    stack: &Stack,
    req: &Requirement,
    limits: &ToolLimits,
    pumps: &PumpSetup,
    ev: &Evaluation,
) -> Sizing {
    let out = &ev.output;
    let values = [
        (req.power(), out.power_capacity),
        (req.torque, out.torque),
        (req.speed, out.speed),
        (out.torque, limits.breakout_fraction * limits.make_up_torque),
        (out.total_flow, pumps.flow),
        (ev.standpipe_pressure, pumps.max_pressure),
        (pumps.spm, pumps.rated_spm),
        (pumps.input_power, pumps.rated_input_power),
    ];
    let checks = PDM_CHECKS
        .iter()
        .zip(values)
        .map(|(&kind, (requirement, capacity))| Check::new(kind, requirement, capacity))
        .collect();
    let (worst_i, worst) = binding(&ev.margins);
    let mut warnings = Vec::new();
    if let Some(limit) = pumps.valve_life_flow {
        let per_pump = pumps.flow / pumps.count as f64;
        if per_pump > limit {
            warnings.push(SizingWarning::ValveLife {
                pump: pumps.pump.clone(),
                per_pump_m3_s: per_pump,
                limit_m3_s: limit,
            });
        }
    }
    if stack.motor_flow > stack.motor.flow_max * (1.0 + 1e-9)
        || stack.motor_flow < stack.motor.flow_min * (1.0 - 1e-9)
    {
        warnings.push(SizingWarning::MotorFlowOutOfRange {
            motor: stack.motor.name.clone(),
            motor_flow_m3_s: stack.motor_flow,
        });
    }
    Sizing {
        motor: stack.motor.name.clone(),
        motors: stack.motors,
        arrangement: stack.arrangement,
        gear_ratio: stack.gear_ratio,
        gear_efficiency: stack.gear_efficiency,
        output_torque_nm: out.torque,
        output_rpm: out.speed / RPM,
        motor_flow_m3_s: out.motor_flow,
        total_flow_m3_s: out.total_flow,
        standpipe_pressure_pa: ev.standpipe_pressure,
        pump: pumps.pump.clone(),
        pumps: pumps.count,
        liner_m: pumps.liner,
        spm: pumps.spm,
        pump_flow_m3_s: pumps.flow,
        power_w: out.torque * out.speed,
        required_torque_nm: req.torque,
        required_rpm: req.speed / RPM,
        required_power_w: req.power(),
        power_capacity_w: out.power_capacity,
        feasible: worst >= 0.0,
        limiting_factor: PDM_CHECKS[worst_i],
        min_margin: worst.is_finite().then_some(worst),
        checks,
        warnings,
    }
}

/// Size one given stack: its output, the pumps it needs, and all eight checks.
pub fn size_stack(
    stack: &Stack,
    req: &Requirement,
    limits: &ToolLimits,
    pumps: &[&Pump],
    choice: &PumpChoice,
) -> Result<Sizing, PdmError> {
    let out = tool_output(
        stack.motor,
        stack.motors,
        stack.arrangement,
        stack.gear_ratio,
        stack.gear_efficiency,
        stack.motor_flow,
    );
    let pressure = out.pressure_drop + limits.circulating_loss;
    let (setup, pm) = choose_pumps(pumps, out.total_flow, pressure, choice)?;
    let ev = evaluate_stack(stack, req, limits, Some(pm));
    Ok(sizing(stack, req, limits, &setup, &ev))
}

/// The design space [`search`] walks.
#[derive(Clone, Debug, PartialEq)]
pub struct DesignSpace<'a> {
    pub motors: Vec<&'a Motor>,
    pub pumps: Vec<&'a Pump>,
    /// 1..=max_motors
    pub max_motors: u32,
    pub arrangements: Vec<Arrangement>,
    pub gear_ratios: Vec<f64>,
    pub gear_efficiency: f64,
    /// motor flows from each motor's minimum to its maximum in this step [m³/s]
    pub flow_step: f64,
    /// search only this motor flow [m³/s]
    pub fixed_flow: Option<f64>,
    pub pump_choice: PumpChoice,
}

/// How often a check fails over the design space, and its best margin.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct CheckTally {
    pub check: CheckKind,
    pub failed_by: usize,
    pub best_margin: Option<f64>,
}

/// The result of a design-space search.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Search {
    pub evaluated: usize,
    pub feasible: usize,
    /// the best feasible configurations, best first (by smallest margin)
    pub ranked: Vec<Sizing>,
    /// the best configuration, or the closest to feasible when none is
    pub best: Sizing,
    /// when nothing is feasible: why
    pub failure: Option<SearchFailure>,
    pub tally: Vec<CheckTally>,
}

/// Why no configuration of the design space is feasible, with the numbers behind it.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct SearchFailure {
    /// the check every configuration fails (power first), or, when none fails everywhere,
    /// the one that fails most often
    pub limiting_factor: CheckKind,
    /// does every configuration fail `limiting_factor`?
    pub fails_everywhere: bool,
    /// the other checks every configuration fails
    pub also_everywhere: Vec<CheckKind>,
    /// configurations that fail `limiting_factor`
    pub failed_by: usize,
    pub evaluated: usize,
    /// the best margin of `limiting_factor` over the space
    pub best_margin: Option<f64>,
    /// the requirement [N·m], [rad/s], [W]
    pub required_torque_nm: f64,
    pub required_speed_rad_s: f64,
    pub required_power_w: f64,
    /// the power demand is the interval's largest torque × minimum RPM
    pub power_from_interval: bool,
    /// the most motors searched and the largest rated power of one motor [W]
    pub max_motors: u32,
    pub motor_power_w: f64,
    pub gear_efficiency: f64,
    /// the fastest motor at its maximum flow [rad/s]
    pub fastest_motor_speed_rad_s: f64,
    /// break-out share and the connections' make-up torque [N·m]
    pub breakout_fraction: f64,
    pub make_up_torque_nm: f64,
}

/// Motor flows from `flow_min` to `flow_max` [m³/s] in `step`, both ends included.
fn flows(motor: &Motor, step: f64) -> Vec<f64> {
    let mut v = Vec::new();
    let mut q = motor.flow_min;
    while q < motor.flow_max - 1e-12 {
        v.push(q);
        q += step;
    }
    v.push(motor.flow_max);
    if !v.iter().any(|&x| (x - motor.operating_flow).abs() < 1e-12) {
        v.push(motor.operating_flow);
    }
    v
}

/// Search motor model, count, arrangement, gear ratio and motor flow; for each, choose the
/// pumps. Lists the feasible configurations ranked by their smallest margin (at most
/// `keep`), or names the limit that makes every configuration infeasible.
pub fn search(
    space: &DesignSpace,
    req: &Requirement,
    limits: &ToolLimits,
    keep: usize,
) -> Result<Search, PdmError> {
    if space.motors.is_empty()
        || space.pumps.is_empty()
        || space.gear_ratios.is_empty()
        || space.arrangements.is_empty()
        || space.max_motors == 0
    {
        return Err(PdmError::EmptyDesignSpace);
    }
    let mut evaluated = 0usize;
    let mut failed = [0usize; 8];
    let mut best_margin = [f64::NEG_INFINITY; 8];
    // (worst margin, stack, setup, evaluation); kept sorted descending, feasible only
    type Entry<'m> = (f64, Stack<'m>, PumpSetup, Evaluation);
    let mut feasible: Vec<Entry> = Vec::new();
    let mut feasible_count = 0usize;
    let mut closest: Option<Entry> = None;
    for &motor in &space.motors {
        let qs = match space.fixed_flow {
            Some(q) => vec![q],
            None => flows(motor, space.flow_step),
        };
        for q in qs {
            for n in 1..=space.max_motors {
                for &arrangement in &space.arrangements {
                    // the pumps do not depend on the gear ratio
                    let probe = tool_output(motor, n, arrangement, 1.0, space.gear_efficiency, q);
                    let pressure = probe.pressure_drop + limits.circulating_loss;
                    let (setup, pm) =
                        choose_pumps(&space.pumps, probe.total_flow, pressure, &space.pump_choice)?;
                    for &i in &space.gear_ratios {
                        let stack = Stack {
                            motor,
                            motors: n,
                            arrangement,
                            gear_ratio: i,
                            gear_efficiency: space.gear_efficiency,
                            motor_flow: q,
                        };
                        let ev = evaluate_stack(&stack, req, limits, Some(pm));
                        evaluated += 1;
                        for (k, &m) in ev.margins.iter().enumerate() {
                            if m < 0.0 {
                                failed[k] += 1;
                            }
                            best_margin[k] = best_margin[k].max(m);
                        }
                        let worst = binding(&ev.margins).1;
                        if worst >= 0.0 {
                            feasible_count += 1;
                            if feasible.len() < keep || feasible.last().is_some_and(|e| worst > e.0)
                            {
                                let pos = feasible.partition_point(|e| e.0 >= worst);
                                feasible.insert(pos, (worst, stack.clone(), setup.clone(), ev));
                                feasible.truncate(keep.max(1));
                            }
                        } else if closest.as_ref().is_none_or(|e| worst > e.0) {
                            closest = Some((worst, stack, setup.clone(), ev));
                        }
                    }
                }
            }
        }
    }
    let ranked: Vec<Sizing> = feasible
        .iter()
        .map(|(_, s, p, ev)| sizing(s, req, limits, p, ev))
        .collect();
    let tally: Vec<CheckTally> = (0..8)
        .map(|k| CheckTally {
            check: PDM_CHECKS[k],
            failed_by: failed[k],
            best_margin: best_margin[k].is_finite().then_some(best_margin[k]),
        })
        .collect();
    let (best, failure) = match ranked.first() {
        Some(b) => (b.clone(), None),
        None => {
            let (_, s, p, ev) = closest.ok_or(PdmError::EmptyDesignSpace)?;
            let best = sizing(&s, req, limits, &p, &ev);
            let everywhere: Vec<usize> = (0..8).filter(|&k| failed[k] == evaluated).collect();
            let k = match everywhere.first() {
                Some(&k) => k,
                None => (0..8).max_by_key(|&k| failed[k]).unwrap_or(0),
            };
            let failure = SearchFailure {
                limiting_factor: PDM_CHECKS[k],
                fails_everywhere: !everywhere.is_empty(),
                also_everywhere: everywhere.iter().skip(1).map(|&j| PDM_CHECKS[j]).collect(),
                failed_by: failed[k],
                evaluated,
                best_margin: best_margin[k].is_finite().then_some(best_margin[k]),
                required_torque_nm: req.torque,
                required_speed_rad_s: req.speed,
                required_power_w: req.power(),
                power_from_interval: req.power_demand.is_some(),
                max_motors: space.max_motors,
                motor_power_w: space
                    .motors
                    .iter()
                    .map(|m| m.operational_power)
                    .fold(0.0, f64::max),
                gear_efficiency: space.gear_efficiency,
                fastest_motor_speed_rad_s: space
                    .motors
                    .iter()
                    .map(|m| m.speed_per_flow * m.flow_max)
                    .fold(0.0, f64::max),
                breakout_fraction: limits.breakout_fraction,
                make_up_torque_nm: limits.make_up_torque,
            };
            (best, Some(failure))
        }
    };
    Ok(Search {
        evaluated,
        feasible: feasible_count,
        ranked,
        best,
        failure,
        tally,
    })
}

/// Motors and pumps the settings allow (input has checked the names).
fn chosen<'a>(
    cat: &'a Catalogs,
    s: &PdmSettings,
) -> Result<(Vec<&'a Motor>, Vec<&'a Pump>), CatalogError> {
    let motors = match &s.motor {
        Some(n) => vec![cat.motor(n)?],
        None => cat.motors.iter().collect(),
    };
    let pumps = match &s.pump {
        Some(n) => vec![cat.pump(n)?],
        None => cat.pumps.iter().collect(),
    };
    Ok((motors, pumps))
}

/// Size the PDM tool: the fixed stack when the settings give motors and a gear ratio (each
/// motor at its catalogue operating flow unless `flow` is set), otherwise the design-space
/// search. `keep`: ranked configurations kept.
pub fn size_pdm_tool(
    cat: &Catalogs,
    s: &ConceptSettings,
    req: &Requirement,
    keep: usize,
) -> Result<(Sizing, Option<Search>), ConceptError> {
    let (motors, pumps) = chosen(cat, &s.pdm)?;
    let limits = ToolLimits {
        circulating_loss: s.pdm.circulating_loss,
        make_up_torque: s.make_up_torque,
        breakout_fraction: s.breakout_fraction,
    };
    let choice = PumpChoice {
        count: s.pdm.pumps,
        available: s.pdm.pumps_available.max(s.pdm.pumps.unwrap_or(1)),
        liner: s.pdm.liner,
        spm: s.pdm.spm,
        spm_step: s.pdm.spm_step,
    };
    match (s.pdm.motors, s.pdm.gear_ratio, motors.first()) {
        (Some(n), Some(i), Some(&motor)) => {
            let flow = s.pdm.flow.unwrap_or(motor.operating_flow);
            let stack = Stack {
                motor,
                motors: n,
                arrangement: s.pdm.arrangement.unwrap_or(Arrangement::Parallel),
                gear_ratio: i,
                gear_efficiency: s.pdm.gear_efficiency,
                motor_flow: flow,
            };
            let sizing = size_stack(&stack, req, &limits, &pumps, &choice)?;
            Ok((sizing, None))
        }
        _ => {
            let arrangements = match s.pdm.arrangement {
                Some(a) => vec![a],
                None => vec![Arrangement::Parallel, Arrangement::Series],
            };
            let space = DesignSpace {
                motors,
                pumps,
                max_motors: s.pdm.max_motors,
                arrangements,
                gear_ratios: s.pdm.gear_ratios.clone(),
                gear_efficiency: s.pdm.gear_efficiency,
                flow_step: s.pdm.flow_step,
                fixed_flow: s.pdm.flow,
                pump_choice: choice,
            };
            let found = search(&space, req, &limits, keep)?;
            Ok((found.best.clone(), Some(found)))
        }
    }
}

/// The name of the concept.
pub const NAME: &str = "PDM tool";

/// The PDM tool as a concept ([`super::BUILT_IN`]): it turns the string below its install
/// depth from downhole, so the top stands still; each run covers the install depth of
/// string and is made up and tested each run.
pub struct PdmTool;

/// The PDM tool: the stack evaluated and, when no stack is fixed, the search behind it.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct PdmToolResult {
    pub sizing: Sizing,
    pub search: Option<Search>,
    /// runs of the tool per trip: the tool covers its install depth of string each run
    pub runs_per_trip: u32,
}

/// Ranked configurations kept from a design-space search.
const KEEP: usize = 10;

impl ConceptModel for PdmTool {
    fn name(&self) -> &str {
        NAME
    }

    fn pattern(&self, s: &ConceptSettings) -> RotationPattern {
        RotationPattern::Downhole {
            depth_m: s.pdm.install_depth,
        }
    }

    fn evaluate(&self, x: &Context) -> Result<ConceptEvaluation, ConceptError> {
        let s = x.settings;
        let (sizing, search) = size_pdm_tool(x.catalogs, s, x.requirement, KEEP)?;
        let runs = if s.pdm.install_depth > 0.0 {
            super::connection::connections(x.interval.length_m, s.pdm.install_depth)
        } else {
            0
        };
        // the stack's output speed, capped where its rated power runs out at the torque
        let torque = x.requirements.torque_at_install_depth_nm.max(1e-9);
        let deliverable = Deliverable::lowest(
            &[
                (
                    sizing.output_rpm * RPM,
                    SpeedLimit::Check {
                        check: CheckKind::OutputSpeed,
                    },
                ),
                (
                    sizing.power_capacity_w / torque,
                    SpeedLimit::Check {
                        check: CheckKind::Power,
                    },
                ),
            ],
            SpeedReference::ToolOutput,
        );
        let review = review(x, &sizing);
        Ok(ConceptEvaluation {
            checks: sizing.checks.clone(),
            capacity: Capacity {
                speed_rpm: sizing.output_rpm,
                torque_nm: sizing.output_torque_nm,
                power_w: Some(sizing.power_capacity_w),
            },
            deliverable,
            sequence: vec![ConnectionStep {
                step: StepName::Transition,
                added_s: s.connection.transition,
            }],
            installation_s_per_trip: runs as f64 * s.pdm.installation_per_run,
            capex_usd: None,
            mass_kg: s.pdm.mass,
            reliability_per_connection: None,
            review,
            detail: ConceptDetail::PdmTool(Box::new(PdmToolResult {
                sizing,
                search,
                runs_per_trip: runs,
            })),
        })
    }
}

/// The pilot review's questions of the PDM tool: its flow, its outer diameter against the
/// BOP bore, its tensile load and its mass.
fn review(x: &Context, sizing: &Sizing) -> Vec<ReviewQuestion> {
    let motor_od = x.catalogs.motor(&sizing.motor).map(|m| m.od).ok();
    let install = x.settings.pdm.install_depth;
    let pipe_od = x
        .mechanics
        .sections
        .iter()
        .find(|s| s.top_md <= install && install <= s.bottom_md)
        .or(x.mechanics.sections.first())
        .map(|s| s.od);
    let od = motor_od
        .zip(pipe_od)
        .map(|(d, p)| ring_outer_diameter(sizing.motors, d, p));
    vec![
        ReviewQuestion::PdmFlowSource {
            flow_m3_s: sizing.total_flow_m3_s,
            pumps: sizing.pumps,
            standpipe_pressure_pa: sizing.standpipe_pressure_pa,
            answer: Answer::Open,
        },
        ReviewQuestion::PdmOuterDiameter {
            motor_od_m: motor_od,
            motors: sizing.motors,
            pipe_od_m: pipe_od,
            estimated_od_m: od,
            bop_bore_m: BOP_BORE_M,
            answer: od.map_or(Answer::Open, |od| Answer::from_pass(od < BOP_BORE_M)),
        },
        ReviewQuestion::PdmTensileLoad {
            hook_load_n: x.mechanics.surface_tension_hoist_n,
            answer: Answer::Open,
        },
        ReviewQuestion::PdmMass {
            thesis_mass_kg: x.settings.pdm.mass,
            motors: sizing.motors,
            answer: Answer::Open,
        },
    ]
}

/// Outer diameter [m] of `n` motors of diameter `d` [m] set side by side on one circle
/// around a pipe of diameter `pipe` [m]: the circle's radius R is the larger of
/// (pipe + d)/2 (the motors touch the pipe) and d / (2 sin(π/n)) (neighbours touch), and
/// the tool is 2R + d across (housing wall left out, so a lower bound).
///
/// # Examples
///
/// ```
/// use stickslip::concepts::pdm_tool::ring_outer_diameter;
/// // 5 motors of 4.75 in around 5.5 in pipe: R = max(5.125, 4.04) in, OD = 15.0 in
/// let od = ring_outer_diameter(5, 4.75, 5.5);
/// assert!((od - 15.0).abs() < 1e-9);
/// ```
pub fn ring_outer_diameter(n: u32, d: f64, pipe: f64) -> f64 {
    let neighbours = if n >= 2 {
        d / (2.0 * (std::f64::consts::PI / n as f64).sin())
    } else {
        0.0
    };
    let r = ((pipe + d) / 2.0).max(neighbours);
    2.0 * r + d
}
#[cfg(test)]
mod tests {
    use super::*;

    /// A triplex with one 6 in liner of 0.01 m³ per stroke (all cylinders), rated 105 spm and
    /// 1.2 MW, efficiencies 1, valve life above 0.0125 m³/s per pump.
    fn rig_pump() -> Pump {
        Pump {
            name: "rig pump".into(),
            source: "test".into(),
            cylinders: 3,
            stroke: 0.3,
            rated_input_power: 1.2e6,
            rated_spm: 105.0,
            mechanical_efficiency: 1.0,
            volumetric_efficiency: 1.0,
            valve_life_flow: Some(0.0125),
            liners: vec![Liner {
                diameter: 6.0 * crate::units::M_PER_IN,
                volume_per_stroke: 0.01,
                max_discharge_pressure: 7500.0 * crate::units::PA_PER_PSI,
            }],
        }
    }

    #[test]
    fn the_pumps_run_with_margin_when_the_rig_has_one_more() {
        // Two pumps give the flow at exactly their rated 105 spm: 2 · 0.01 m³ · 105/60 =
        // 0.035 m³/s, 0 % speed margin and 0.0175 m³/s per pump, above the valve-life
        // limit. The rig's third pump gives it at 70 spm (+50 %), 0.01167 m³/s per pump,
        // within valve life. A driller runs all three: the configuration with margin wins
        // over the fewest pumps.
        let pump = rig_pump();
        let choice = PumpChoice {
            count: None,
            available: 3,
            liner: None,
            spm: None,
            spm_step: 1.0,
        };
        let flow = 2.0 * 0.01 * 105.0 / 60.0;
        let (setup, margins) = choose_pumps(&[&pump], flow, 20e6, &choice).unwrap();
        assert_eq!(setup.count, 3, "{setup:?}");
        assert_eq!(setup.spm, 70.0);
        // speed margin 105/70 − 1 = 0.5
        assert!((margins[2] - 0.5).abs() < 1e-12, "{margins:?}");
        // with only two pumps on the rig the zero-margin setup is still the answer
        let two = PumpChoice {
            available: 2,
            ..choice
        };
        let (setup, margins) = choose_pumps(&[&pump], flow, 20e6, &two).unwrap();
        assert_eq!((setup.count, setup.spm), (2, 105.0));
        assert!(margins[2].abs() < 1e-12);
    }
}
