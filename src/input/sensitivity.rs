//! The `sensitivity: (...)` section of a study file: the low and high value of each
//! uncertain input the sensitivity study varies, with sourced defaults.

use serde::{Deserialize, Serialize};

use super::check::Checker;
use crate::domain::sensitivity::{SensitivitySettings, Span};
use crate::domain::Study;
use crate::units::Kind;

/// `sensitivity: (...)` as written in the study file; every field optional.
#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SensitivityFile {
    /// Friction factor (low, high). Default (0.15, 0.40): cased hole with oil-based mud
    /// (Aadnøy et al. 2010, SPE-118997: 0.1–0.3) to open hole with water-based mud
    /// (Johancsik et al. 1984, SPE-11380: 0.25–0.40).
    #[serde(default)]
    pub friction: Option<(f64, f64)>,
    /// Restored share of twist f (low, high). Default (1/3, 1): from the share the thesis
    /// assumes is lost to the next stick (section 5.2.3) to all of it.
    #[serde(default)]
    pub restore_fraction: Option<(f64, f64)>,
    /// Heave height (low, high). Default the study's ± 1 m (Table 7's waves are 2–4 m).
    #[serde(default)]
    pub heave_height: Option<(String, String)>,
    /// Heave period (low, high). Default the study's ± 4 s (Table 7: 8–16 s).
    #[serde(default)]
    pub heave_period: Option<(String, String)>,
    /// Bit depth (low, high). Default 80 % and 110 % of the study's total depth (a
    /// connection is made all along the trip; deeper is a longer well).
    #[serde(default)]
    pub bit_depth: Option<(String, String)>,
    /// Stand length (low, high). Default ("30 ft", "93 ft"): the thesis's single joint to a
    /// triple stand.
    #[serde(default)]
    pub stand_length: Option<(String, String)>,
    /// Vary the torque basis (off-bottom rotation against hoisting). Default true.
    #[serde(default)]
    pub torque_basis: Option<bool>,
}

fn span(c: &Checker, field: &str, low: Option<f64>, high: Option<f64>) -> Option<Span> {
    let (low, high) = (low?, high?);
    if low > high {
        return c.error(
            field,
            format!("({low}, {high})"),
            "expected (low, high) with low ≤ high",
        );
    }
    Some(Span { low, high })
}

fn quantities(
    c: &Checker,
    field: &str,
    v: &Option<(String, String)>,
    kind: Kind,
    envelope: &str,
    default: (f64, f64),
) -> Option<Span> {
    match v {
        None => Some(Span {
            low: default.0,
            high: default.1,
        }),
        Some((a, b)) => {
            let check = |i: usize, t: &str| {
                let q = c.quantity(&format!("{field}.{i}"), t, kind)?;
                match super::envelope::lookup(envelope) {
                    Some(r) => c.in_range(&format!("{field}.{i}"), q, &format!("\"{t}\""), r),
                    None => Some(q),
                }
            };
            let (lo, hi) = (check(0, a), check(1, b));
            span(c, field, lo, hi)
        }
    }
}

fn numbers(
    c: &Checker,
    field: &str,
    v: Option<(f64, f64)>,
    envelope: &str,
    default: (f64, f64),
) -> Option<Span> {
    let (a, b) = v.unwrap_or(default);
    let check = |i: usize, x: f64| match super::envelope::lookup(envelope) {
        Some(r) => c.in_range(&format!("{field}.{i}"), x, &x.to_string(), r),
        None => Some(x),
    };
    let (lo, hi) = (check(0, a), check(1, b));
    span(c, field, lo, hi)
}

/// Check the `sensitivity` section against the study's own heave and depth (`base`, the
/// core of the study already checked).
pub fn check(
    c: &Checker,
    file: Option<&SensitivityFile>,
    heave_height: f64,
    heave_period: f64,
    total_depth: f64,
) -> Option<SensitivitySettings> {
    let default = SensitivityFile::default();
    let f = file.unwrap_or(&default);
    let friction = numbers(
        c,
        "sensitivity.friction",
        f.friction,
        "friction",
        (0.15, 0.40),
    );
    let restore = numbers(
        c,
        "sensitivity.restore_fraction",
        f.restore_fraction,
        "restore_fraction",
        (1.0 / 3.0, 1.0),
    );
    let height = quantities(
        c,
        "sensitivity.heave_height",
        &f.heave_height,
        Kind::Length,
        "heave.height",
        (
            (heave_height - 1.0).max(0.5 * heave_height),
            heave_height + 1.0,
        ),
    );
    let period = quantities(
        c,
        "sensitivity.heave_period",
        &f.heave_period,
        Kind::Time,
        "heave.period",
        (
            (heave_period - 4.0).max(0.5 * heave_period).max(1.0),
            (heave_period + 4.0).min(40.0),
        ),
    );
    let depth = quantities(
        c,
        "sensitivity.bit_depth",
        &f.bit_depth,
        Kind::Length,
        "well.total_depth",
        (0.8 * total_depth, 1.1 * total_depth),
    );
    let stand = quantities(
        c,
        "sensitivity.stand_length",
        &f.stand_length,
        Kind::Length,
        "concepts.connection.stand_length",
        (30.0 * crate::units::M_PER_FT, 93.0 * crate::units::M_PER_FT),
    );
    Some(SensitivitySettings {
        friction: friction?,
        restore_fraction: restore?,
        heave_height: height?,
        heave_period: period?,
        bit_depth: depth?,
        stand_length: stand?,
        torque_basis: f.torque_basis.unwrap_or(true),
    })
}

/// The default bit-depth range, 80–110 % of TD, cut to the well: an end the well cannot
/// reach (a J-shaped well cannot end inside its build) moves to TD.
pub fn fit_default_depths(study: &mut Study) {
    let td = study.total_depth;
    let fits = |md: f64| study.with_total_depth(md).is_ok();
    let (low, high) = (
        study.sensitivity.bit_depth.low,
        study.sensitivity.bit_depth.high,
    );
    let (low, high) = (
        if fits(low) { low } else { td },
        if fits(high) { high } else { td },
    );
    study.sensitivity.bit_depth.low = low;
    study.sensitivity.bit_depth.high = high;
}

/// The bit-depth range must fit the well (a J-shaped well cannot end inside its build) and
/// the string (the fixed sections must fit).
pub fn check_in_study(c: &Checker, study: &Study) {
    for (i, md) in [
        study.sensitivity.bit_depth.low,
        study.sensitivity.bit_depth.high,
    ]
    .into_iter()
    .enumerate()
    {
        if let Err(m) = study.with_total_depth(md) {
            c.error::<()>(
                &format!("sensitivity.bit_depth.{i}"),
                format!("{md:.1} m"),
                m.to_string(),
            );
        }
    }
}
