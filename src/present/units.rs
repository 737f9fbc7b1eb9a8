//! The one unit-display table: an SI value of a [`Quantity`] shown in a person's
//! [`UnitSystem`]. The command line, the HTML and the PDF all format numbers here.

use crate::units::{
    KG_M3_PER_PPG, KG_PER_LB, M3_PER_GAL, M_PER_FT, M_PER_IN, NM_PER_FTLBF, N_PER_LBF, PA_PER_PSI,
    RAD_PER_S_PER_RPM,
};

/// Which units a person reads first.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum UnitSystem {
    /// ft, in, klbf, kft·lbf, psi, gpm, ppg, hp (the thesis's and the US drilling units)
    #[default]
    Oilfield,
    /// m, mm, kN, kN·m, MPa, L/s, kg/m³, kW
    Si,
    /// the Norwegian shelf's: m, mm, kN, kN·m, bar, l/min, sg, kW
    Metric,
}

/// What a number is, which decides its unit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    /// a length or depth [m]
    Length,
    /// a small length: a displacement, a stretch, a wave height [m]
    Displacement,
    /// a pipe or hole diameter [m]
    Diameter,
    /// [N]
    Force,
    /// [N·m]
    Torque,
    /// [Pa]
    Pressure,
    /// [m³/s]
    Flow,
    /// [kg/m³]
    Density,
    /// [W]
    Power,
    /// [m/s]
    Velocity,
    /// [m/s²]
    Acceleration,
    /// [s]
    Time,
    /// [h]
    Hours,
    /// [rad]
    Angle,
    /// [deg] (already in degrees)
    Degrees,
    /// [rad/s]
    AngularSpeed,
    /// [rpm] (already in rpm)
    Rpm,
    /// [-] shown as a percentage
    Fraction,
    /// [-] shown as it is
    Ratio,
    /// [N/m] axial stiffness
    Stiffness,
    /// [N/m] normal force per length
    ForcePerLength,
    /// [kg/m]
    LinearDensity,
    /// [kg]
    Mass,
    /// [USD]
    Usd,
    /// [Pa·s]
    Viscosity,
    /// [strokes/min]
    StrokeRate,
    /// [Pa] elastic moduli
    Modulus,
    /// [Pa/m] pressure gradients
    PressureGradient,
    /// [Pa/s] rates of change of a pressure
    PressureRate,
}

/// A unit for display: its symbol and how many SI units one of it is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Unit {
    pub symbol: &'static str,
    pub si: f64,
    /// decimals in tables
    pub decimals: usize,
}

const fn u(symbol: &'static str, si: f64, decimals: usize) -> Unit {
    Unit {
        symbol,
        si,
        decimals,
    }
}

/// The unit of `q` in `system`.
pub fn unit(q: Quantity, system: UnitSystem) -> Unit {
    use Quantity as Q;
    use UnitSystem::{Metric, Oilfield, Si};
    match (q, system) {
        (Q::Length, Oilfield) => u("ft", M_PER_FT, 0),
        (Q::Length, _) => u("m", 1.0, 1),
        (Q::Displacement, Oilfield) => u("ft", M_PER_FT, 2),
        (Q::Displacement, _) => u("m", 1.0, 3),
        (Q::Diameter, Oilfield) => u("in", M_PER_IN, 3),
        (Q::Diameter, _) => u("mm", 1e-3, 1),
        (Q::Force, Oilfield) => u("klbf", 1e3 * N_PER_LBF, 1),
        (Q::Force, _) => u("kN", 1e3, 1),
        (Q::Torque, Oilfield) => u("kft·lbf", 1e3 * NM_PER_FTLBF, 2),
        (Q::Torque, _) => u("kN·m", 1e3, 2),
        (Q::Pressure, Oilfield) => u("psi", PA_PER_PSI, 0),
        (Q::Pressure, Si) => u("MPa", 1e6, 2),
        (Q::Pressure, Metric) => u("bar", 1e5, 1),
        (Q::Flow, Oilfield) => u("gpm", M3_PER_GAL / 60.0, 0),
        (Q::Flow, Si) => u("L/s", 1e-3, 1),
        (Q::Flow, Metric) => u("l/min", 1e-3 / 60.0, 0),
        (Q::Density, Oilfield) => u("ppg", KG_M3_PER_PPG, 2),
        (Q::Density, Si) => u("kg/m³", 1.0, 0),
        (Q::Density, Metric) => u("sg", 1000.0, 2),
        // the thesis, the motor and pump data sheets and the Norwegian shelf give kW
        (Q::Power, _) => u("kW", 1e3, 1),
        (Q::Velocity, Oilfield) => u("ft/s", M_PER_FT, 2),
        (Q::Velocity, _) => u("m/s", 1.0, 3),
        (Q::Acceleration, Oilfield) => u("ft/s²", M_PER_FT, 2),
        (Q::Acceleration, _) => u("m/s²", 1.0, 2),
        (Q::Time, _) => u("s", 1.0, 2),
        (Q::Hours, _) => u("h", 1.0, 1),
        (Q::Angle, _) => u("rad", 1.0, 2),
        (Q::Degrees, _) => u("deg", 1.0, 1),
        (Q::AngularSpeed, _) => u("rpm", RAD_PER_S_PER_RPM, 0),
        (Q::Rpm, _) => u("rpm", 1.0, 0),
        (Q::Fraction, _) => u("%", 0.01, 1),
        (Q::Ratio, _) => u("", 1.0, 3),
        (Q::Stiffness, Oilfield) => u("klbf/ft", 1e3 * N_PER_LBF / M_PER_FT, 3),
        (Q::Stiffness, _) => u("kN/m", 1e3, 2),
        (Q::ForcePerLength, Oilfield) => u("lbf/ft", N_PER_LBF / M_PER_FT, 1),
        (Q::ForcePerLength, _) => u("N/m", 1.0, 0),
        (Q::LinearDensity, Oilfield) => u("lb/ft", KG_PER_LB / M_PER_FT, 2),
        (Q::LinearDensity, _) => u("kg/m", 1.0, 2),
        (Q::Mass, Oilfield) => u("lb", KG_PER_LB, 0),
        (Q::Mass, _) => u("kg", 1.0, 0),
        (Q::Usd, _) => u("USD", 1.0, 0),
        (Q::Viscosity, Si) => u("mPa·s", 1e-3, 1),
        (Q::Viscosity, _) => u("cP", 1e-3, 1),
        (Q::StrokeRate, _) => u("spm", 1.0, 0),
        (Q::Modulus, Oilfield) => u("Mpsi", 1e6 * PA_PER_PSI, 2),
        (Q::Modulus, _) => u("GPa", 1e9, 1),
        (Q::PressureGradient, Oilfield) => u("psi/ft", PA_PER_PSI / M_PER_FT, 3),
        (Q::PressureGradient, Si) => u("kPa/m", 1e3, 2),
        (Q::PressureGradient, Metric) => u("bar/m", 1e5, 4),
        (Q::PressureRate, Oilfield) => u("psi/s", PA_PER_PSI, 0),
        (Q::PressureRate, Si) => u("MPa/s", 1e6, 3),
        (Q::PressureRate, Metric) => u("bar/s", 1e5, 2),
    }
}

/// The other system a value is shown beside: SI for oilfield readers, oilfield otherwise.
pub fn secondary(system: UnitSystem) -> UnitSystem {
    match system {
        UnitSystem::Oilfield => UnitSystem::Si,
        UnitSystem::Si | UnitSystem::Metric => UnitSystem::Oilfield,
    }
}

/// `v` with `decimals` decimals, without a "-0".
pub fn fixed(v: f64, decimals: usize) -> String {
    let s = format!("{v:.decimals$}");
    if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') {
        s[1..].to_string()
    } else {
        s
    }
}

/// `v` to three significant figures (integers as they are above 1000), thousands grouped
/// with a thin space: the precision the inputs support, for prose and summary tables.
pub fn sig3(v: f64) -> String {
    if !v.is_finite() {
        return "–".into();
    }
    if v == 0.0 {
        return "0".into();
    }
    let magnitude = v.abs().log10().floor() as i32;
    let decimals = (2 - magnitude).max(0) as usize;
    let rounded = if magnitude >= 3 {
        let k = 10f64.powi(magnitude - 2);
        (v / k).round() * k
    } else {
        v
    };
    group(&fixed(rounded, decimals))
}

/// Thousands grouped with a comma ("12,345.6").
pub fn group(number: &str) -> String {
    let (sign, rest) = match number.strip_prefix('-') {
        Some(r) => ("-", r),
        None => ("", number),
    };
    let (int, frac) = match rest.split_once('.') {
        Some((i, f)) => (i, Some(f)),
        None => (rest, None),
    };
    if int.len() <= 4 {
        return number.to_string();
    }
    let mut out = String::new();
    for (k, c) in int.chars().enumerate() {
        if k > 0 && (int.len() - k) % 3 == 0 {
            out.push(',');
        }
        out.push(c);
    }
    match frac {
        Some(f) => format!("{sign}{out}.{f}"),
        None => format!("{sign}{out}"),
    }
}

/// The number of `v` [SI] in the unit of `q` in `system`, with the table's decimals.
pub fn number(v: f64, q: Quantity, system: UnitSystem) -> String {
    let un = unit(q, system);
    fixed(v / un.si, un.decimals)
}

/// `v` [SI] as "value unit" with the unit table's decimals and thousands grouped
/// ("203.3 klbf", "32,474 lb"), or "–" when undefined: table cells and key values.
pub fn grouped(v: f64, q: Quantity, system: UnitSystem) -> String {
    if !v.is_finite() {
        return "–".into();
    }
    let un = unit(q, system);
    let n = group(&fixed(v / un.si, un.decimals));
    match un.symbol {
        "" => n,
        "%" => format!("{n} %"),
        symbol => format!("{n} {symbol}"),
    }
}

/// `v` [SI] as "value unit" in `system` ("203.3 klbf"), or "–" when undefined.
pub fn show(v: f64, q: Quantity, system: UnitSystem) -> String {
    if !v.is_finite() {
        return "–".into();
    }
    let un = unit(q, system);
    let n = fixed(v / un.si, un.decimals);
    if un.symbol.is_empty() {
        n
    } else if un.symbol == "%" {
        format!("{n} %")
    } else {
        format!("{n} {}", un.symbol)
    }
}

/// `v` [SI] to three significant figures with its unit, for prose ("203 klbf").
pub fn prose(v: f64, q: Quantity, system: UnitSystem) -> String {
    if !v.is_finite() {
        return "–".into();
    }
    let un = unit(q, system);
    let n = sig3(v / un.si);
    if un.symbol.is_empty() {
        n
    } else if un.symbol == "%" {
        format!("{n} %")
    } else {
        format!("{n} {}", un.symbol)
    }
}

/// `v` in `system` with the other system beside it: "203.3 klbf (904.1 kN)". Quantities
/// with one unit everywhere (s, rpm, %) show once.
pub fn pair(v: f64, q: Quantity, system: UnitSystem) -> String {
    let a = show(v, q, system);
    let b = show(v, q, secondary(system));
    if a == b {
        a
    } else {
        format!("{a} ({b})")
    }
}

/// An optional value: "none required" when there is no requirement or bound.
pub fn show_opt(v: Option<f64>, q: Quantity, system: UnitSystem) -> String {
    match v {
        Some(v) => show(v, q, system),
        None => "none required".into(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_converts_with_the_exact_factors() {
        // 1 klbf = 1000 lbf = 4448.2216 N (NIST SP 811)
        assert_eq!(
            show(4_448.221_615_260_5, Quantity::Force, UnitSystem::Oilfield),
            "1.0 klbf"
        );
        // 904.2 kN / 4448.2216 N/klbf = 203.27 klbf
        assert_eq!(
            pair(904_200.0, Quantity::Force, UnitSystem::Oilfield),
            "203.3 klbf (904.2 kN)"
        );
        // 1 bar = 1e5 Pa; 30 bar = 435.1 psi
        assert_eq!(
            show(30e5, Quantity::Pressure, UnitSystem::Metric),
            "30.0 bar"
        );
        assert_eq!(
            show(30e5, Quantity::Pressure, UnitSystem::Oilfield),
            "435 psi"
        );
        // 1000 l/min = 1/60 m³/s = 264.2 gpm
        assert_eq!(
            show(1.0 / 60.0, Quantity::Flow, UnitSystem::Metric),
            "1000 l/min"
        );
        assert_eq!(
            show(1.0 / 60.0, Quantity::Flow, UnitSystem::Oilfield),
            "264 gpm"
        );
        // 1413 kg/m³ = 1.41 sg = 11.79 ppg
        assert_eq!(
            show(1413.0, Quantity::Density, UnitSystem::Metric),
            "1.41 sg"
        );
        assert_eq!(
            show(1413.0, Quantity::Density, UnitSystem::Oilfield),
            "11.79 ppg"
        );
        assert_eq!(show(0.25, Quantity::Fraction, UnitSystem::Si), "25.0 %");
        assert_eq!(show(-0.0001, Quantity::Length, UnitSystem::Si), "0.0 m");
        assert_eq!(
            show_opt(None, Quantity::Rpm, UnitSystem::Si),
            "none required"
        );
    }

    #[test]
    fn three_significant_figures() {
        assert_eq!(sig3(141.03), "141");
        assert_eq!(sig3(1.8421), "1.84");
        assert_eq!(sig3(0.012345), "0.0123");
        assert_eq!(sig3(904_123.0), "904,000");
        assert_eq!(sig3(52_083.3), "52,100");
        assert_eq!(sig3(2.5), "2.50");
        assert_eq!(group("1234567.5"), "1,234,567.5");
        assert_eq!(group("1234"), "1234");
    }
}
