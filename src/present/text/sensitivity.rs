//! The sensitivity study's inputs and their ends as the reader reads them.

use crate::present::units::{Quantity as Q, UnitSystem};

use super::amount;

/// The name of an input the sensitivity study varies, and how its values are shown.
pub fn sensitivity_input(i: crate::results::sensitivity::Input) -> (&'static str, Q) {
    use crate::results::sensitivity::Input;
    match i {
        Input::Friction => ("friction factor μ", Q::Ratio),
        Input::RestoreFraction => ("restored share of twist f", Q::Ratio),
        Input::TorqueBasis => ("torque basis", Q::Ratio),
        Input::HeaveHeight => ("heave height", Q::Displacement),
        Input::HeavePeriod => ("heave period", Q::Time),
        Input::BitDepth => ("bit depth", Q::Length),
        Input::StandLength => ("stand length", Q::Length),
    }
}

/// One end of an input's range as the reader reads it; the torque basis is a choice, not a
/// number.
pub fn sensitivity_value(
    i: crate::results::sensitivity::Input,
    v: f64,
    units: UnitSystem,
) -> String {
    use crate::results::sensitivity::Input;
    match i {
        Input::TorqueBasis if v < 0.5 => "off-bottom rotation".into(),
        Input::TorqueBasis => "hoisting".into(),
        Input::Friction | Input::RestoreFraction => format!("{v:.2}"),
        _ => amount(v, sensitivity_input(i).1, units),
    }
}
