//! Rotation patterns in words, for tables, legends and sentences, and why a time-domain
//! check did not run.

use crate::results::{RotationPattern, Skipped};

/// A rotation pattern's name.
pub fn pattern_label(p: &RotationPattern) -> String {
    match p {
        RotationPattern::NoRotation => "no rotation".into(),
        RotationPattern::Continuous => "continuous rotation".into(),
        RotationPattern::Stop { stop_s } => format!("stop of {stop_s:.1} s at mean sea level"),
        RotationPattern::Downhole { .. } => "downhole rotation".into(),
    }
}

/// A rotation pattern with the concepts that turn the string that way ("continuous
/// rotation (PDM tool, Rotating IRN)"), for tables and legends.
pub fn pattern_name(p: &RotationPattern, concepts: &[String]) -> String {
    if concepts.is_empty() {
        pattern_label(p)
    } else {
        format!("{} ({})", pattern_label(p), concepts.join(", "))
    }
}

/// Why a time-domain check did not run.
pub fn skipped(s: &Skipped) -> String {
    match s {
        Skipped::NoRequirement => {
            "no minimum RPM (the T1 window is unbounded): nothing to check dynamically".into()
        }
        Skipped::SimulatorFailed { reason } => {
            format!("the simulator could not run this study: {reason}")
        }
    }
}

/// The concepts that turn the string one way, for prose.
pub fn pattern_concepts(names: &[String]) -> String {
    match names.len() {
        0 => "today's practice".into(),
        1 => names[0].clone(),
        _ => format!(
            "{} and {}",
            names[..names.len() - 1].join(", "),
            names[names.len() - 1]
        ),
    }
}

/// A rotation pattern inside a sentence ("no rotation", "a stop of 1.0 s at mean sea level").
pub fn pattern_phrase(p: &RotationPattern) -> String {
    match p {
        RotationPattern::Stop { .. } => format!("a {}", pattern_label(p)),
        _ => pattern_label(p),
    }
}
