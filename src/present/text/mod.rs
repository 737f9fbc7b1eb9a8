//! The sentences: every typed fact of a result put into words, once, for the command line,
//! the HTML and the PDF alike.
//!
//! One file per topic (the concepts, the mechanics core, the rotation patterns, scoring,
//! the thesis's numbers, surge and swab, operability, sensitivity); every item is
//! re-exported here, so a caller names it `present::text::X` whichever file holds it.

use super::units::{prose, Quantity as Q, UnitSystem};
use crate::units::RAD_PER_S_PER_RPM;

mod concepts;
mod hydraulics;
mod mechanics;
mod operability;
mod patterns;
mod scoring;
mod sensitivity;
mod validation;

pub use concepts::*;
pub use hydraulics::*;
pub use mechanics::*;
pub use operability::*;
pub use patterns::*;
pub use scoring::*;
pub use sensitivity::*;
pub use validation::*;

/// The question every report answers.
pub const QUESTION: &str = "Can the drill string be kept rotating while it hangs in the slips during a connection on a heaving rig, \
and what rotary speed does that take?";

/// A number in prose with its unit, three significant figures.
pub fn amount(v: f64, q: Q, units: UnitSystem) -> String {
    prose(v, q, units)
}

/// rad/s as rpm, for prose.
pub fn rpm_of(speed: f64) -> f64 {
    speed / RAD_PER_S_PER_RPM
}
