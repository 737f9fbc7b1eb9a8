//! The study file's `envelope: (...)` section and its checks into
//! [`crate::domain::operating_envelope::OperatingEnvelopeSettings`]: how the operating
//! envelope per bit depth is searched. Every field is optional. (The physical range of
//! every input, this section's included, is [`super::envelope`].)

use serde::{Deserialize, Serialize};

use super::check::Checker;
use crate::domain::operating_envelope::{
    OperatingEnvelopeSettings, DEFAULT_EXCITATIONS_PER_ROTATION, DEFAULT_HEAVE_RESOLUTION_M,
    DEFAULT_MAX_BIT_STUCK_SHARE, DEFAULT_RPM_MAX, DEFAULT_RPM_RESOLUTION, DEFAULT_RPM_SCAN_STEP,
    DEFAULT_STEP_M,
};
use crate::units::Kind;

/// `envelope: (...)` as written in the study file.
#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct EnvelopeFile {
    /// Spacing of the bit depths from the slip interval's top to TD (TD is always one);
    /// default "500 m".
    #[serde(default)]
    pub step: Option<String>,
    /// Width to which the simulated speed requirement is refined; default "5 rpm".
    #[serde(default)]
    pub rpm_resolution: Option<String>,
    /// The fastest surface speed searched; default "300 rpm".
    #[serde(default)]
    pub rpm_max: Option<String>,
    /// Spacing of the first scan over speed; default "20 rpm".
    #[serde(default)]
    pub rpm_scan_step: Option<String>,
    /// Width to which a heave limit is refined; default "0.1 m".
    #[serde(default)]
    pub heave_resolution: Option<String>,
    /// Torsional excitations per turn of the string for the resonance bands; default 1 (once
    /// per turn: mass imbalance, a bent BHA, whirl — Spanos et al. 2003).
    #[serde(default)]
    pub excitations_per_rotation: Option<f64>,
    /// Share of the connection the bit may stand still at a concept's speed; default 0.01
    /// (recurring stops are torsional stick-slip, one brief stop is not).
    #[serde(default)]
    pub max_bit_stuck_share: Option<f64>,
}

fn shown_length(v: &Option<String>, m: f64) -> String {
    v.as_deref()
        .map(|t| format!("\"{t}\""))
        .unwrap_or_else(|| format!("the default {} m", super::check::format_number(m)))
}

fn speed(c: &Checker, field: &str, v: &Option<String>, default_rpm: f64) -> Option<f64> {
    match v {
        Some(t) => c.measure(field, t, Kind::RotationalSpeed),
        None => Some(default_rpm * crate::units::RAD_PER_S_PER_RPM),
    }
}

/// Check the `envelope` section (absent: every default) for a well of total depth
/// `total_depth` [m], when that is known.
pub fn check(
    c: &Checker,
    file: Option<&EnvelopeFile>,
    total_depth: Option<f64>,
) -> Option<OperatingEnvelopeSettings> {
    let default = EnvelopeFile::default();
    let f = file.unwrap_or(&default);
    let step = match &f.step {
        Some(t) => c.measure("envelope.step", t, Kind::Length),
        None => Some(DEFAULT_STEP_M),
    };
    if let (Some(dx), Some(td)) = (step, total_depth) {
        if td / dx > 1000.0 {
            c.error::<()>(
                "envelope.step",
                shown_length(&f.step, dx),
                format!(
                    "gives more than 1,000 bit depths over the {td:.1} m well: use a longer step"
                ),
            );
        }
    }
    let resolution = speed(
        c,
        "envelope.rpm_resolution",
        &f.rpm_resolution,
        DEFAULT_RPM_RESOLUTION,
    );
    let rpm_max = speed(c, "envelope.rpm_max", &f.rpm_max, DEFAULT_RPM_MAX);
    let scan = speed(
        c,
        "envelope.rpm_scan_step",
        &f.rpm_scan_step,
        DEFAULT_RPM_SCAN_STEP,
    );
    let heave_resolution = match &f.heave_resolution {
        Some(t) => c.measure("envelope.heave_resolution", t, Kind::Length),
        None => Some(DEFAULT_HEAVE_RESOLUTION_M),
    };
    let excitations = c.number(
        "envelope.excitations_per_rotation",
        f.excitations_per_rotation
            .unwrap_or(DEFAULT_EXCITATIONS_PER_ROTATION),
    );
    let stuck = c.number(
        "envelope.max_bit_stuck_share",
        f.max_bit_stuck_share.unwrap_or(DEFAULT_MAX_BIT_STUCK_SHARE),
    );
    let rpm = |w: f64| w / crate::units::RAD_PER_S_PER_RPM;
    // the orders between the speeds: resolution ≤ scan step ≤ top of the search
    let shown = |v: &Option<String>, w: f64| {
        v.as_deref()
            .map(|t| format!("\"{t}\""))
            .unwrap_or_else(|| format!("the default {} rpm", super::check::format_number(rpm(w))))
    };
    if let (Some(r), Some(s)) = (resolution, scan) {
        if s < r * (1.0 - 1e-12) {
            c.error::<()>(
                "envelope.rpm_scan_step",
                shown(&f.rpm_scan_step, s),
                format!(
                    "must not be finer than `envelope.rpm_resolution` ({} rpm): the scan is refined down to the resolution",
                    super::check::format_number(rpm(r))
                ),
            );
        }
    }
    if let (Some(s), Some(m)) = (scan, rpm_max) {
        if s > m * (1.0 + 1e-12) {
            c.error::<()>(
                "envelope.rpm_scan_step",
                shown(&f.rpm_scan_step, s),
                format!(
                    "must not exceed `envelope.rpm_max` ({} rpm): the scan would not reach a speed",
                    super::check::format_number(rpm(m))
                ),
            );
        }
    }
    if let (Some(r), Some(m)) = (resolution, rpm_max) {
        if m / r > 10_000.0 {
            c.error::<()>(
                "envelope.rpm_resolution",
                shown(&f.rpm_resolution, r),
                "gives more than 10,000 speeds up to `envelope.rpm_max`: use a coarser resolution",
            );
        }
    }
    Some(OperatingEnvelopeSettings {
        step: step?,
        rpm_resolution: resolution?,
        rpm_max: rpm_max?,
        rpm_scan_step: scan?,
        heave_resolution: heave_resolution?,
        excitations_per_rotation: excitations?,
        max_bit_stuck_share: stuck?,
    })
}
