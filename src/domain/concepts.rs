//! The tool concepts' checked settings (thesis chapters 7 and 8), SI. Every field has a
//! default: the thesis's number where it gives one, a stated assumption where it does not
//! (see the study-file reference).

use serde::{Deserialize, Serialize};

/// Where the speed requirement is taken.
#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum RequirementBasis {
    /// the minimum RPM for T1 of the study as given (bit at TD): the thesis's basis
    #[default]
    #[serde(alias = "TotalDepth")]
    TotalDepth,
    /// the largest minimum RPM for T1 over the bit depths of the slip interval (the minimum
    /// RPM falls with string length, section 5.3.2, so shallower connections need more)
    #[serde(alias = "Interval")]
    Interval,
}

/// How the motors share the mud (section 7.1.1).
#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum Arrangement {
    /// Same differential pressure, flow × N.
    #[serde(alias = "Parallel")]
    Parallel,
    /// Same flow, differential pressure × N.
    #[serde(alias = "Series")]
    Series,
}

impl Arrangement {
    pub fn as_str(self) -> &'static str {
        match self {
            Arrangement::Parallel => "parallel",
            Arrangement::Series => "series",
        }
    }
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct ConnectionSettings {
    /// [m]
    pub stand_length: f64,
    pub rig_rate_usd_per_day: f64,
    /// [s]
    pub transition: f64,
    /// [s]
    pub swivel_activation: f64,
    /// [s]
    pub irn_make_up: f64,
    /// rig time lost to one axial stick-slip event in the slips [s]: only the user's
    /// non-productive-time records know it, so there is no default; `None`: the answer is
    /// given as the break-even lost time per event
    pub lost_time_per_event: Option<f64>,
    /// whether the string's torque is released before the slips are set
    pub trapped_torque: TrappedTorque,
    /// drilling connections per well in the slip interval; `None`: one per stand drilled
    /// through it (the interval over the stand length)
    pub drilling_connections: Option<u32>,
    /// trip connections per well in the slip interval; `None`: the trips per well
    /// (`operability.trips_per_well`) × the stands of the interval
    pub trip_connections: Option<u32>,
    /// the concepts used on drilling connections, by name; `None`: every concept
    pub drilling_concepts: Option<Vec<String>>,
    /// the concepts used on trip connections, by name; `None`: the concepts that turn the
    /// string without the top drive (on a trip the string runs on elevators)
    pub trip_concepts: Option<Vec<String>>,
}

/// How the capital is spread: the wells a tool serves before it is written off.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct EconomicsSettings {
    /// wells over which capital and development are amortised [-]
    pub wells: f64,
}

/// The string's torque when the slips are set: the top drive's torque bled off first
/// (`Released`, the drilling practice), or held in the string (`Kept`).
#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum TrappedTorque {
    /// the driller lets the string unwind before the slips are set
    #[default]
    Released,
    /// the string keeps the twist of the rotation before the connection
    Kept,
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct PdmSettings {
    /// [m]
    pub install_depth: f64,
    /// [Pa]
    pub circulating_loss: f64,
    pub gear_efficiency: f64,
    pub motor: Option<String>,
    pub motors: Option<u32>,
    pub arrangement: Option<Arrangement>,
    pub gear_ratio: Option<f64>,
    /// [m³/s]
    pub flow: Option<f64>,
    pub max_motors: u32,
    pub gear_ratios: Vec<f64>,
    /// [m³/s]
    pub flow_step: f64,
    pub pump: Option<String>,
    pub pumps: Option<u32>,
    pub pumps_available: u32,
    /// [m]
    pub liner: Option<f64>,
    pub spm: Option<f64>,
    pub spm_step: f64,
    /// [s]
    pub installation_per_run: f64,
    /// [kg]
    pub mass: f64,
    /// what it costs to buy, when developed [USD]
    pub capex_usd: f64,
    /// what it costs to develop and certify before the first well [USD]
    pub development_usd: f64,
    /// probability that the tool fails at one connection [-]
    pub failure_probability: f64,
    /// rig time to recover from one failure of the tool [s]
    pub failure_recovery: f64,
}

/// All concept settings, checked, SI.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct ConceptSettings {
    pub requirement_basis: RequirementBasis,
    /// [N·m]
    pub required_torque: Option<f64>,
    /// [rad/s]
    pub required_speed: Option<f64>,
    /// [N·m]
    pub make_up_torque: f64,
    pub breakout_fraction: f64,
    /// [m]
    pub interval_top: Option<f64>,
    /// [m]
    pub interval_bottom: Option<f64>,
    pub connection: ConnectionSettings,
    /// how capital and development are amortised (`concepts.economics`)
    pub economics: EconomicsSettings,
    pub pdm: PdmSettings,
    pub swivel: SwivelSettings,
    pub irn: IrnSettings,
    /// concepts the study defines from data (`concepts.custom`), after the built-in ones
    #[serde(default)]
    pub custom: Vec<CustomConcept>,
}

/// How a concept turns the string through a connection.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum RotationPattern {
    /// today's practice: the string stands still in the slips
    NoRotation,
    /// continuous rotation from the rig floor (the rotating IRN)
    Continuous,
    /// rotation from the rig floor with one stop of `stop_s` [s] centred on the rig rising
    /// through mean sea level, after which the twist is restored (the swivel sub's
    /// activation)
    Stop { stop_s: f64 },
    /// continuous rotation from a tool `depth_m` [m] below the rig floor, which turns only
    /// the string below it (the PDM tool)
    Downhole { depth_m: f64 },
}

impl RotationPattern {
    /// The stop's length [s], for the stop pattern.
    pub fn stop_s(&self) -> Option<f64> {
        match self {
            RotationPattern::Stop { stop_s } => Some(*stop_s),
            _ => None,
        }
    }

    /// The pattern the connection simulator runs for this one. The simulator turns the
    /// string at the rig floor only, so downhole rotation is simulated as continuous
    /// rotation at the top (the string above the tool turns too, which over-states what
    /// the tool does) — the one place to change once the simulator can apply rotation at a
    /// depth.
    pub fn simulated(self) -> RotationPattern {
        match self {
            RotationPattern::Downhole { .. } => RotationPattern::Continuous,
            p => p,
        }
    }
}

/// One step of a custom concept's connection: what is done and the time it adds [s].
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct CustomStep {
    pub step: String,
    /// [s]
    pub time: f64,
}

/// A concept defined from data in the study file (`concepts.custom`), SI. Every number is
/// the user's (a claim, not a model): its capacities, its connection steps, its cost, mass
/// and reliability.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct CustomConcept {
    pub name: String,
    /// continuous, stop and restore, or downhole (with its depth [m])
    pub pattern: RotationPattern,
    /// the fastest it turns the string [rad/s]
    pub max_speed: f64,
    /// the largest torque it turns the string against [N·m]
    pub max_torque: f64,
    /// the power it delivers to the string [W]
    pub power: f64,
    /// the steps it adds to each connection
    pub sequence: Vec<CustomStep>,
    /// installation and removal per trip [s]
    pub installation_per_trip: f64,
    /// purchase and fit-out [USD]
    pub capex_usd: f64,
    /// development and certification before the first well [USD]; `None`: not given
    pub development_usd: Option<f64>,
    /// probability that one connection runs without a failure of the concept [-]
    pub reliability_per_connection: f64,
    /// rig time to recover from one failure of the concept [s]; `None`: not given
    pub failure_recovery: Option<f64>,
    /// [kg]
    pub mass: f64,
    /// where the numbers come from, as the study gives it
    pub source: Option<String>,
}

/// Default planetary ratios searched (single planetary stages run ≈ 3–10; 1 = direct drive).
pub const DEFAULT_GEAR_RATIOS: [f64; 13] = [
    1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0, 6.0, 7.0, 8.0, 10.0,
];

/// Settings of the swivel sub (SI).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct SwivelSettings {
    /// torque the locked sub carries [N·m]
    pub locked_torque_rating: f64,
    /// the study gives the rating; otherwise it is the make-up torque of the weakest
    /// connection the subs sit in ([`crate::domain::Study::weakest_make_up_torque`])
    #[serde(default)]
    pub locked_torque_rating_given: bool,
    /// rotation stop at activation [s]
    pub activation_stop: f64,
    /// speed at which the twist is wound back [rad/s]; `None`: the minimum RPM for T1
    pub operating_speed: Option<f64>,
    /// bearing friction coefficient [-]
    pub bearing_friction: f64,
    /// mean bearing diameter [m]
    pub bearing_diameter: f64,
    /// [kg]
    pub unit_mass: f64,
    pub unit_cost_usd: f64,
    /// probability that one sub fails (leaks or stops swivelling) during one trip [-]
    pub failure_probability: f64,
    /// what it costs to develop and certify the sub before the first well [USD]
    pub development_usd: f64,
    /// rig time to recover from one failed sub [s]
    pub failure_recovery: f64,
}

/// Settings of the rotating IRN (SI).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct IrnSettings {
    /// [rad/s]
    pub rkb_max_speed: f64,
    /// [N·m]
    pub rkb_max_torque: f64,
    /// [W]
    pub rkb_power: f64,
    /// [N·m]
    pub tong_make_up: f64,
    /// [N·m]
    pub tong_break_out: f64,
    /// top-drive speed below/above the RKB to spin the stand out/in [rad/s] (thesis: 20 rpm)
    pub spin_speed_difference: f64,
    /// turns to spin a connection out or in [-]
    pub thread_turns: f64,
    /// speed of today's spin-out and spin-in, with the string not turning [rad/s]: the
    /// rotating IRN's slower spin at `spin_speed_difference` costs the difference
    pub conventional_spin_speed: f64,
    /// [rad/s]
    pub top_drive_max_speed: f64,
    /// [kg]
    pub mass: f64,
    /// one-off installation on the drill floor [s]
    pub installation: f64,
    /// what the rotating kelly bushing and the rotating tong cost to buy, when developed [USD]
    pub capex_usd: f64,
    /// what they cost to develop and certify before the first well [USD]
    pub development_usd: f64,
    /// probability that the RKB or the rotating tong fails at one connection [-]
    pub failure_probability: f64,
    /// rig time to recover from one failure (back to conventional slips) [s]
    pub failure_recovery: f64,
}
