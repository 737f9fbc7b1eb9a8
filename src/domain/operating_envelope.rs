//! The operating envelope's checked settings (the study file's `envelope` section), SI. Not
//! to be confused with [`crate::input::envelope`], the *physical input envelope* (the hard
//! and plausible range of every input): this is how the operating limits per bit depth are
//! searched.

use serde::{Deserialize, Serialize};

use crate::units::RAD_PER_S_PER_RPM;

/// Default spacing of the bit depths [m].
pub const DEFAULT_STEP_M: f64 = 500.0;
/// Default width of the simulated speed requirement [rpm].
pub const DEFAULT_RPM_RESOLUTION: f64 = 5.0;
/// Default top of the speed search [rpm]: the fastest top drives and rotary tables turn at
/// 250–300 rpm.
pub const DEFAULT_RPM_MAX: f64 = 300.0;
/// Default spacing of the first scan over speed [rpm]: four times the resolution, so that
/// two bisections reach it; slip-free islands narrower than this can be missed by the scan
/// (the verification around the answer catches those next to it).
pub const DEFAULT_RPM_SCAN_STEP: f64 = 20.0;
/// Default width of a heave limit [m].
pub const DEFAULT_HEAVE_RESOLUTION_M: f64 = 0.1;
/// Default excitations per turn of the string for the resonance bands: once per turn.
pub const DEFAULT_EXCITATIONS_PER_ROTATION: f64 = 1.0;
/// Default share of a connection the bit may stand still at a concept's speed: 1 %, about a
/// second of a two-minute connection. A bit that keeps stopping while the top turns is in
/// full torsional stick-slip (Kyllingstad & Halsey 1988); one brief stop — the swivel sub's
/// deliberate stop at activation, which the bit follows — is not.
pub const DEFAULT_MAX_BIT_STUCK_SHARE: f64 = 0.01;

/// How the operating envelope is searched (all SI).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct OperatingEnvelopeSettings {
    /// spacing of the bit depths from the slip interval's top to TD [m]
    pub step: f64,
    /// the simulated requirement is refined to this width [rad/s]
    pub rpm_resolution: f64,
    /// the fastest surface speed searched [rad/s]
    pub rpm_max: f64,
    /// spacing of the first scan over speed [rad/s]
    pub rpm_scan_step: f64,
    /// a heave limit is refined to this width [m]
    pub heave_resolution: f64,
    /// excitations per turn of the string for the forced-resonance bands [-]
    pub excitations_per_rotation: f64,
    /// share of the connection the bit may stand still at a concept's speed before the
    /// torsional check fails [-]
    pub max_bit_stuck_share: f64,
}

impl Default for OperatingEnvelopeSettings {
    fn default() -> Self {
        OperatingEnvelopeSettings {
            step: DEFAULT_STEP_M,
            rpm_resolution: DEFAULT_RPM_RESOLUTION * RAD_PER_S_PER_RPM,
            rpm_max: DEFAULT_RPM_MAX * RAD_PER_S_PER_RPM,
            rpm_scan_step: DEFAULT_RPM_SCAN_STEP * RAD_PER_S_PER_RPM,
            heave_resolution: DEFAULT_HEAVE_RESOLUTION_M,
            excitations_per_rotation: DEFAULT_EXCITATIONS_PER_ROTATION,
            max_bit_stuck_share: DEFAULT_MAX_BIT_STUCK_SHARE,
        }
    }
}
