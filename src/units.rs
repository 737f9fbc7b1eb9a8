//! Quantities with units, as users write them in study files: `"300 ft"`, `"7 in"`,
//! `"5 1/2 in"`, `"174.11 kg/m"`, `"2 deg/30 m"`, `"1.554e8 lbf*ft*s^2"`.
//!
//! Everything inside the crate is SI (m, kg, s, N, N·m, Pa, rad). This module is the one
//! place that knows oilfield units: it parses a number followed by a unit expression built
//! from the table in [`unit_table`] with `*`, `·`, `/`, `^n` and shorthand powers (`m3`),
//! checks the dimension the field expects, and scales to SI. Angles are dimensionless (SI
//! convention), but a field that expects an angle still insists on an explicit unit.
//!
//! Mud properties: a viscosity is its own [`Kind::Viscosity`] (`"30 cP"`, `"0.03 Pa*s"`); a
//! yield point is a stress and is read as a [`Kind::Pressure`], which it is dimensionally
//! (`"15 lbf/100ft2"` = 7.18 Pa); a density may be `"ppg"` (lbm/US gal) or `"sg"` (specific
//! gravity against water at 4 °C, 1 sg = 1000 kg/m³ = 8.345 ppg; the oilfield shorthand
//! 8.33 ppg = 1 sg is 0.2 % lower); a pressure gradient is a [`Kind::PressureGradient`]
//! (`"0.52 psi/ft"`, `"11.8 kPa/m"`).

use std::fmt;

/// Dimension exponents of (length, mass, time).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Dim(pub i8, pub i8, pub i8);

impl Dim {
    const NONE: Dim = Dim(0, 0, 0);
    fn mul(self, o: Dim) -> Dim {
        Dim(self.0 + o.0, self.1 + o.1, self.2 + o.2)
    }
    fn pow(self, p: i8) -> Dim {
        Dim(self.0 * p, self.1 * p, self.2 * p)
    }
}

/// What a field holds: its dimension and the words used in error messages.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Kind {
    Length,
    Angle,
    Curvature,
    LinearDensity,
    Force,
    Torque,
    Pressure,
    Time,
    Density,
    Acceleration,
    Velocity,
    /// rotational inertia [kg·m²]
    Inertia,
    /// torsional spring stiffness [N·m/rad]
    TorsionalStiffness,
    /// torsional viscous damping per unit length [N·s] (N·m per (rad/s) per m)
    TorsionalDamping,
    /// volumetric flow [m³/s]
    Flow,
    /// power [W]
    Power,
    /// volume [m³]
    Volume,
    /// rotational speed [rad/s]
    RotationalSpeed,
    /// mass [kg]
    Mass,
    /// motor speed per unit flow [rad/m³] (a PDM's "speed to flow ratio", e.g. 0.27 rev/gal)
    SpeedPerFlow,
    /// dynamic viscosity [Pa·s]
    Viscosity,
    /// pressure per length [Pa/m]
    PressureGradient,
}

impl Kind {
    pub fn dim(self) -> Dim {
        match self {
            Kind::Length => Dim(1, 0, 0),
            Kind::Angle => Dim::NONE,
            Kind::Curvature => Dim(-1, 0, 0),
            Kind::LinearDensity => Dim(-1, 1, 0),
            Kind::Force => Dim(1, 1, -2),
            Kind::Torque => Dim(2, 1, -2),
            Kind::Pressure => Dim(-1, 1, -2),
            Kind::Time => Dim(0, 0, 1),
            Kind::Density => Dim(-3, 1, 0),
            Kind::Acceleration => Dim(1, 0, -2),
            Kind::Velocity => Dim(1, 0, -1),
            Kind::Inertia => Dim(2, 1, 0),
            Kind::TorsionalStiffness => Dim(2, 1, -2),
            Kind::TorsionalDamping => Dim(1, 1, -1),
            Kind::Flow => Dim(3, 0, -1),
            Kind::Power => Dim(2, 1, -3),
            Kind::Volume => Dim(3, 0, 0),
            Kind::RotationalSpeed => Dim(0, 0, -1),
            Kind::Mass => Dim(0, 1, 0),
            Kind::SpeedPerFlow => Dim(-3, 0, 0),
            Kind::Viscosity => Dim(-1, 1, -1),
            Kind::PressureGradient => Dim(-2, 1, -2),
        }
    }

    /// A few units a user may write for this kind, for error messages.
    pub fn examples(self) -> &'static str {
        match self {
            Kind::Length => {
                "a length such as \"300 ft\", \"7 in\", \"5 1/2 in\", \"91.4 m\" or \"178 mm\""
            }
            Kind::Angle => "an angle such as \"80 deg\" or \"1.396 rad\"",
            Kind::Curvature => {
                "a build rate such as \"2 deg/30 m\", \"3 deg/100 ft\" or \"0.00116 rad/m\""
            }
            Kind::LinearDensity => "a weight per length such as \"174.11 kg/m\" or \"21.9 lb/ft\"",
            Kind::Force => "a force such as \"250 kN\", \"56 klbf\" or \"1000 N\"",
            Kind::Torque => "a torque such as \"22.4 kN*m\", \"16500 ft*lbf\" or \"59090 Nm\"",
            Kind::Pressure => "a pressure or stress such as \"200 GPa\", \"545 psi\", \"35 bar\" or \"15 lbf/100ft2\"",
            Kind::Time => "a time such as \"12 s\" or \"2 min\"",
            Kind::Density => "a density such as \"1400 kg/m3\", \"11.7 ppg\" or \"1.4 sg\"",
            Kind::Acceleration => "an acceleration such as \"9.81 m/s^2\"",
            Kind::Velocity => "a velocity such as \"3170 m/s\" or \"10400 ft/s\"",
            Kind::Inertia => {
                "a rotational inertia such as \"1.554e8 lbf*ft*s^2\" or \"500 kg*m^2\""
            }
            Kind::TorsionalStiffness => {
                "a torsional stiffness such as \"250000 ft*lbf/rad\" or \"3.4e5 N*m/rad\""
            }
            Kind::TorsionalDamping => {
                "a torsional damping (torque per length per angular velocity) such as \"5 lbf*ft*s/ft\" or \"22.2 N*m*s/m\""
            }
            Kind::Flow => "a flow rate such as \"285 gpm\", \"0.018 m3/s\" or \"1080 L/min\"",
            Kind::Power => "a power such as \"47 kW\", \"1600 hp\" or \"1.19e6 W\"",
            Kind::Volume => "a volume such as \"5.57 gal\" or \"0.021 m3\"",
            Kind::RotationalSpeed => "a rotational speed such as \"140 rpm\" or \"14.7 rad/s\"",
            Kind::Mass => "a mass such as \"3500 kg\" or \"7700 lb\"",
            Kind::SpeedPerFlow => {
                "a speed-to-flow ratio such as \"0.27 rev/gal\" or \"0.07 rev/L\""
            }
            Kind::Viscosity => "a viscosity such as \"30 cP\", \"30 mPa*s\" or \"0.03 Pa*s\"",
            Kind::PressureGradient => {
                "a pressure gradient such as \"0.52 psi/ft\", \"11.8 kPa/m\" or \"0.118 bar/m\""
            }
        }
    }
}

impl fmt::Display for Kind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = match self {
            Kind::Length => "length",
            Kind::Angle => "angle",
            Kind::Curvature => "build rate (angle per length)",
            Kind::LinearDensity => "weight per length",
            Kind::Force => "force",
            Kind::Torque => "torque",
            Kind::Pressure => "pressure",
            Kind::Time => "time",
            Kind::Density => "density",
            Kind::Acceleration => "acceleration",
            Kind::Velocity => "velocity",
            Kind::Inertia => "rotational inertia",
            Kind::TorsionalStiffness => "torsional stiffness",
            Kind::TorsionalDamping => "torsional damping",
            Kind::Flow => "flow rate",
            Kind::Power => "power",
            Kind::Volume => "volume",
            Kind::RotationalSpeed => "rotational speed",
            Kind::Mass => "mass",
            Kind::SpeedPerFlow => "speed-to-flow ratio (revolutions per volume)",
            Kind::Viscosity => "viscosity",
            Kind::PressureGradient => "pressure gradient",
        };
        f.write_str(s)
    }
}

/// Exact conversion factors (NIST SP 811, appendix B).
pub const M_PER_FT: f64 = 0.3048;
pub const M_PER_IN: f64 = 0.0254;
pub const KG_PER_LB: f64 = 0.453_592_37;
pub const STANDARD_GRAVITY: f64 = 9.806_65;
pub const N_PER_LBF: f64 = KG_PER_LB * STANDARD_GRAVITY;
pub const PA_PER_PSI: f64 = N_PER_LBF / (M_PER_IN * M_PER_IN);
pub const M3_PER_GAL: f64 = 3.785_411_784e-3;
pub const NM_PER_FTLBF: f64 = N_PER_LBF * M_PER_FT;
/// One revolution per minute in rad/s (2π/60).
pub const RAD_PER_S_PER_RPM: f64 = 2.0 * std::f64::consts::PI / 60.0;
pub const W_PER_HP: f64 = 745.699_871_582_270_2;
pub const KG_M3_PER_PPG: f64 = KG_PER_LB / M3_PER_GAL;
/// One specific gravity: water at 4 °C, 1000 kg/m³.
pub const KG_M3_PER_SG: f64 = 1000.0;
/// One centipoise in Pa·s.
pub const PA_S_PER_CP: f64 = 1e-3;
/// One lbf/100 ft² (the oilfield unit of yield point and gel strength) in Pa:
/// 4.448 222 N / 9.290 304 m² = 0.478 803 Pa.
pub const PA_PER_LBF_PER_100FT2: f64 = N_PER_LBF / (100.0 * M_PER_FT * M_PER_FT);

/// The units a study file may use: name, factor to SI, dimension, and whether it is an angle
/// (angles are dimensionless but an angle field insists on seeing one).
fn unit_table(name: &str) -> Option<(f64, Dim, bool)> {
    use std::f64::consts::PI;
    let l = Dim(1, 0, 0);
    let m = Dim(0, 1, 0);
    let t = Dim(0, 0, 1);
    let force = Dim(1, 1, -2);
    let pressure = Dim(-1, 1, -2);
    let power = Dim(2, 1, -3);
    let vol = Dim(3, 0, 0);
    let flow = Dim(3, 0, -1);
    let u = match name {
        "m" => (1.0, l, false),
        "mm" => (1e-3, l, false),
        "cm" => (1e-2, l, false),
        "km" => (1e3, l, false),
        "ft" | "feet" | "foot" => (M_PER_FT, l, false),
        "in" | "inch" | "inches" | "\"" => (M_PER_IN, l, false),
        "kg" => (1.0, m, false),
        "g" => (1e-3, m, false),
        "t" | "tonne" => (1e3, m, false),
        "lb" | "lbm" | "lbs" => (KG_PER_LB, m, false),
        "s" | "sec" => (1.0, t, false),
        "ms" => (1e-3, t, false),
        "min" => (60.0, t, false),
        "h" | "hr" => (3600.0, t, false),
        "N" => (1.0, force, false),
        "kN" => (1e3, force, false),
        "MN" => (1e6, force, false),
        "lbf" => (N_PER_LBF, force, false),
        "klbf" | "kip" | "kips" => (1e3 * N_PER_LBF, force, false),
        "Nm" => (1.0, Dim(2, 1, -2), false),
        "kNm" => (1e3, Dim(2, 1, -2), false),
        "ftlbf" | "lbfft" => (NM_PER_FTLBF, Dim(2, 1, -2), false),
        "Pa" => (1.0, pressure, false),
        "kPa" => (1e3, pressure, false),
        "MPa" => (1e6, pressure, false),
        "mPa" => (1e-3, pressure, false),
        "GPa" => (1e9, pressure, false),
        "bar" => (1e5, pressure, false),
        "psi" => (PA_PER_PSI, pressure, false),
        "ksi" => (1e3 * PA_PER_PSI, pressure, false),
        "rad" => (1.0, Dim::NONE, true),
        "deg" | "°" => (PI / 180.0, Dim::NONE, true),
        "rev" => (2.0 * PI, Dim::NONE, true),
        "rpm" => (RAD_PER_S_PER_RPM, Dim(0, 0, -1), true),
        "W" => (1.0, power, false),
        "kW" => (1e3, power, false),
        "MW" => (1e6, power, false),
        "hp" => (W_PER_HP, power, false),
        "J" => (1.0, Dim(2, 1, -2), false),
        "gal" => (M3_PER_GAL, vol, false),
        "bbl" => (158.987_294_928e-3, vol, false),
        "L" | "l" => (1e-3, vol, false),
        "gpm" => (M3_PER_GAL / 60.0, flow, false),
        "ppg" => (KG_M3_PER_PPG, Dim(-3, 1, 0), false),
        "sg" => (KG_M3_PER_SG, Dim(-3, 1, 0), false),
        "cP" | "cp" => (PA_S_PER_CP, Dim(-1, 1, -1), false),
        "P" => (0.1, Dim(-1, 1, -1), false),
        // cycles per second, of a wave or a shaft: 2π rad/s
        "Hz" => (2.0 * PI, Dim(0, 0, -1), true),
        _ => return None,
    };
    Some(u)
}

/// The names of [`unit_table`] that are also read in another case (`SG`, `PPG`, `FT`,
/// `Deg`, `KN`). Left out are those where the other case is another unit, or a prefix
/// away from one: `MN`/`mN`, `MW`/`mW`, `MPa`/`mPa`, `ms`/`Ms`, `g`/`G`, `t`/`T`, `P`/`p`.
const UNIT_NAMES: &[&str] = &[
    "m", "mm", "cm", "km", "ft", "feet", "foot", "in", "inch", "inches", "kg", "tonne", "lb",
    "lbm", "lbs", "s", "sec", "min", "h", "hr", "N", "kN", "lbf", "klbf", "kip", "kips", "Nm",
    "kNm", "ftlbf", "lbfft", "Pa", "kPa", "GPa", "bar", "psi", "ksi", "rad", "deg", "rev", "rpm",
    "W", "kW", "hp", "J", "gal", "bbl", "L", "gpm", "ppg", "sg", "cP", "Hz",
];

/// A unit by its name as written, or in another case where only one unit answers to it
/// (`SG`, `PPG`, `FT`, `Deg`; not `MPA`, which could be `MPa` or `mPa`).
fn unit_lookup(name: &str) -> Result<(f64, Dim, bool), QuantityError> {
    if let Some(u) = unit_table(name) {
        return Ok(u);
    }
    let lower = name.to_lowercase();
    let mut hits: Vec<&str> = UNIT_NAMES
        .iter()
        .copied()
        .filter(|n| n.to_lowercase() == lower)
        .collect();
    hits.dedup();
    match hits.as_slice() {
        [one] => unit_table(one).ok_or_else(|| QuantityError::UnknownUnit(name.to_string())),
        _ => Err(QuantityError::UnknownUnit(name.to_string())),
    }
}

/// Why a quantity could not be read. The caller adds the field path.
#[derive(Debug, Clone, PartialEq)]
pub enum QuantityError {
    Empty,
    NoNumber,
    NotFinite,
    MissingUnit(Kind),
    UnknownUnit(String),
    Syntax(String),
    WrongDimension { kind: Kind, found: String },
}

impl fmt::Display for QuantityError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            QuantityError::Empty => write!(f, "the value is empty"),
            QuantityError::NoNumber => write!(f, "it does not start with a number"),
            QuantityError::NotFinite => write!(f, "the number is not finite"),
            QuantityError::MissingUnit(k) => write!(f, "it has no unit; expected {}", k.examples()),
            QuantityError::UnknownUnit(u) => write!(
                f,
                "unknown unit `{u}` (known: m mm cm km ft in kg lb s min h N kN lbf klbf Nm ft*lbf Pa mPa kPa MPa GPa bar psi rad deg rev rpm Hz W kW hp gal bbl L gpm kg/m3 ppg sg cP P, combined with * / ^; case matters only where it tells units apart, as in MPa and mPa)"
            ),
            QuantityError::Syntax(s) => write!(f, "cannot read the unit expression: {s}"),
            QuantityError::WrongDimension { kind, found } => {
                write!(f, "it is a {found}, but a {kind} is expected: {}", kind.examples())
            }
        }
    }
}

/// Name of a dimension for messages ("a length", "a force"…), or its exponents.
fn describe_dim(d: Dim, angle: bool) -> String {
    for k in [
        Kind::Length,
        Kind::Curvature,
        Kind::LinearDensity,
        Kind::Force,
        Kind::Torque,
        Kind::Pressure,
        Kind::Time,
        Kind::Density,
        Kind::Acceleration,
        Kind::Velocity,
        Kind::Inertia,
        Kind::TorsionalDamping,
        Kind::Flow,
        Kind::Power,
        Kind::Volume,
        Kind::Mass,
        Kind::Viscosity,
        Kind::PressureGradient,
    ] {
        if k.dim() == d {
            return k.to_string();
        }
    }
    if d == Dim::NONE {
        return if angle {
            "angle".into()
        } else {
            "pure number".into()
        };
    }
    if d == Dim(0, 0, -1) {
        return "rotational speed or frequency".into();
    }
    format!("quantity of dimension m^{} kg^{} s^{}", d.0, d.1, d.2)
}

/// Split the leading number (with an optional `N/M` fraction after a space, as in
/// `"5 1/2 in"`) from the unit text.
fn split_number(text: &str) -> Result<(f64, &str), QuantityError> {
    let s = text.trim();
    if s.is_empty() {
        return Err(QuantityError::Empty);
    }
    let bytes = s.as_bytes();
    let mut end = 0;
    // sign, digits, point, exponent
    if end < bytes.len() && (bytes[end] == b'-' || bytes[end] == b'+') {
        end += 1;
    }
    let digits_start = end;
    while end < bytes.len() && (bytes[end].is_ascii_digit() || bytes[end] == b'.') {
        end += 1;
    }
    if end == digits_start {
        // maybe "NaN" or "inf"
        let lower = s.to_ascii_lowercase();
        if lower.starts_with("nan") || lower.trim_start_matches(['-', '+']).starts_with("inf") {
            return Err(QuantityError::NotFinite);
        }
        return Err(QuantityError::NoNumber);
    }
    if end < bytes.len() && (bytes[end] == b'e' || bytes[end] == b'E') {
        let mut e = end + 1;
        if e < bytes.len() && (bytes[e] == b'-' || bytes[e] == b'+') {
            e += 1;
        }
        let exp_digits = e;
        while e < bytes.len() && bytes[e].is_ascii_digit() {
            e += 1;
        }
        if e > exp_digits {
            end = e;
        }
    }
    let mut value: f64 = s[..end].parse().map_err(|_| QuantityError::NoNumber)?;
    let mut rest = &s[end..];
    // mixed fraction "5 1/2 in"
    let trimmed = rest.trim_start();
    if trimmed.len() < rest.len() {
        let fb = trimmed.as_bytes();
        let mut i = 0;
        while i < fb.len() && fb[i].is_ascii_digit() {
            i += 1;
        }
        if i > 0 && i < fb.len() && fb[i] == b'/' {
            let mut j = i + 1;
            while j < fb.len() && fb[j].is_ascii_digit() {
                j += 1;
            }
            if j > i + 1 && (j == fb.len() || !fb[j].is_ascii_alphanumeric() && fb[j] != b'.') {
                let num: f64 = trimmed[..i].parse().map_err(|_| QuantityError::NoNumber)?;
                let den: f64 = trimmed[i + 1..j]
                    .parse()
                    .map_err(|_| QuantityError::NoNumber)?;
                if den == 0.0 {
                    return Err(QuantityError::Syntax(
                        "a fraction with a zero denominator".into(),
                    ));
                }
                value = if value < 0.0 {
                    value - num / den
                } else {
                    value + num / den
                };
                rest = &trimmed[j..];
            }
        }
    }
    if !value.is_finite() {
        return Err(QuantityError::NotFinite);
    }
    Ok((value, rest))
}

#[derive(Debug, Clone, PartialEq)]
enum Token {
    Ident(String),
    Number(f64),
    Mul,
    Div,
    Pow,
}

fn tokenize(unit: &str) -> Result<Vec<Token>, QuantityError> {
    let mut out = Vec::new();
    let chars: Vec<char> = unit.chars().collect();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        if c.is_whitespace() {
            i += 1;
            continue;
        }
        match c {
            '*' | '·' | '⋅' | '×' => {
                out.push(Token::Mul);
                i += 1;
            }
            '/' => {
                out.push(Token::Div);
                i += 1;
            }
            '^' => {
                out.push(Token::Pow);
                i += 1;
            }
            '-' if !out.is_empty()
                && matches!(out.last(), Some(Token::Ident(_)))
                && i + 1 < chars.len()
                && chars[i + 1].is_alphabetic() =>
            {
                // "ft-lbf"
                out.push(Token::Mul);
                i += 1;
            }
            c if c.is_ascii_digit() || c == '.' || c == '-' => {
                let start = i;
                i += 1;
                while i < chars.len()
                    && (chars[i].is_ascii_digit()
                        || chars[i] == '.'
                        || chars[i] == 'e' && i + 1 < chars.len() && chars[i + 1].is_ascii_digit())
                {
                    i += 1;
                }
                let s: String = chars[start..i].iter().collect();
                let v: f64 = s
                    .parse()
                    .map_err(|_| QuantityError::Syntax(format!("`{s}` is not a number")))?;
                out.push(Token::Number(v));
            }
            c if c.is_alphabetic() || c == '°' || c == '"' || c == '²' || c == '³' => {
                let start = i;
                i += 1;
                while i < chars.len() && (chars[i].is_alphabetic()) {
                    i += 1;
                }
                let name: String = chars[start..i].iter().collect();
                out.push(Token::Ident(name));
                // shorthand powers: m3, ft2, m², m³
                let mut p = String::new();
                while i < chars.len() && chars[i].is_ascii_digit() {
                    p.push(chars[i]);
                    i += 1;
                }
                if i < chars.len() && (chars[i] == '²' || chars[i] == '³') {
                    p.push(if chars[i] == '²' { '2' } else { '3' });
                    i += 1;
                }
                if !p.is_empty() {
                    let v: f64 = p.parse().map_err(|_| QuantityError::Syntax(p.clone()))?;
                    out.push(Token::Pow);
                    out.push(Token::Number(v));
                }
            }
            other => {
                return Err(QuantityError::Syntax(format!(
                    "unexpected character `{other}`"
                )))
            }
        }
    }
    Ok(out)
}

/// Evaluate a unit expression to (factor to SI, dimension, has an angle unit).
/// Grammar: `term ('/' term)*`, `term = factor (('*'|' ') factor)*`, `factor = number | ident ['^' int]`.
/// Everything after a `/` up to the next `/` is the denominator: `deg/30 m` = deg / (30 m).
fn eval_unit(unit: &str) -> Result<(f64, Dim, bool), QuantityError> {
    let tokens = tokenize(unit)?;
    let mut factor = 1.0;
    let mut dim = Dim::NONE;
    let mut angle = false;
    let mut sign: i8 = 1;
    let mut i = 0;
    let mut expect_factor = true;
    while i < tokens.len() {
        match &tokens[i] {
            Token::Div => {
                if expect_factor {
                    return Err(QuantityError::Syntax("`/` without a unit before it".into()));
                }
                sign = -1;
                expect_factor = true;
                i += 1;
            }
            Token::Mul => {
                if expect_factor {
                    return Err(QuantityError::Syntax("`*` without a unit before it".into()));
                }
                expect_factor = true;
                i += 1;
            }
            Token::Pow => return Err(QuantityError::Syntax("`^` without a unit before it".into())),
            Token::Number(v) => {
                if *v == 0.0 {
                    return Err(QuantityError::Syntax("a zero inside the unit".into()));
                }
                factor *= if sign > 0 { *v } else { 1.0 / v };
                expect_factor = false;
                i += 1;
            }
            Token::Ident(name) => {
                let (f, d, a) = unit_lookup(name)?;
                let mut p: i8 = 1;
                if i + 1 < tokens.len() && tokens[i + 1] == Token::Pow {
                    match tokens.get(i + 2) {
                        Some(Token::Number(v)) if v.fract() == 0.0 && v.abs() <= 4.0 => {
                            p = *v as i8;
                            i += 2;
                        }
                        _ => {
                            return Err(QuantityError::Syntax(
                                "`^` must be followed by a whole power from -4 to 4".into(),
                            ))
                        }
                    }
                }
                let p = p * sign;
                factor *= f.powi(p as i32);
                dim = dim.mul(d.pow(p));
                angle |= a;
                expect_factor = false;
                i += 1;
            }
        }
    }
    if expect_factor && !tokens.is_empty() {
        return Err(QuantityError::Syntax(
            "the unit ends with an operator".into(),
        ));
    }
    Ok((factor, dim, angle))
}

/// Parse `text` as a quantity of `kind` and return it in SI.
///
/// ```
/// use stickslip::units::{parse_quantity, Kind};
/// assert!((parse_quantity("300 ft", Kind::Length).unwrap() - 91.44).abs() < 1e-12);
/// assert!((parse_quantity("5 1/2 in", Kind::Length).unwrap() - 0.1397).abs() < 1e-12);
/// ```
pub fn parse_quantity(text: &str, kind: Kind) -> Result<f64, QuantityError> {
    let (value, unit) = split_number(text)?;
    let unit = unit.trim();
    if unit.is_empty() {
        return Err(QuantityError::MissingUnit(kind));
    }
    let (factor, dim, angle) = eval_unit(unit)?;
    // Torque and energy share a dimension, so do torsional stiffness and torque: accepted.
    if dim != kind.dim() {
        return Err(QuantityError::WrongDimension {
            kind,
            found: describe_dim(dim, angle),
        });
    }
    if kind == Kind::Angle && !angle {
        return Err(QuantityError::MissingUnit(kind));
    }
    let v = value * factor;
    if !v.is_finite() {
        return Err(QuantityError::NotFinite);
    }
    Ok(v)
}

/// Oilfield and SI display helpers, used only at the edges (CLI tables, reports).
pub mod display {
    use super::*;
    pub fn ft(m: f64) -> f64 {
        m / M_PER_FT
    }
    pub fn inch(m: f64) -> f64 {
        m / M_PER_IN
    }
    pub fn klbf(n: f64) -> f64 {
        n / N_PER_LBF / 1e3
    }
    pub fn kft_lbf(nm: f64) -> f64 {
        nm / NM_PER_FTLBF / 1e3
    }
    pub fn lb_per_ft(kg_per_m: f64) -> f64 {
        kg_per_m / KG_PER_LB * M_PER_FT
    }
    pub fn psi(pa: f64) -> f64 {
        pa / PA_PER_PSI
    }
    pub fn gpm(m3s: f64) -> f64 {
        m3s / M3_PER_GAL * 60.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(s: &str, k: Kind) -> f64 {
        parse_quantity(s, k).unwrap()
    }

    #[test]
    fn lengths_and_fractions() {
        // exact definitions: 1 ft = 0.3048 m, 1 in = 0.0254 m
        assert_eq!(q("300 ft", Kind::Length), 300.0 * 0.3048);
        assert!((q("2 1/4 in", Kind::Length) - 2.25 * 0.0254).abs() < 1e-15);
        assert!((q("4.778in", Kind::Length) - 4.778 * 0.0254).abs() < 1e-15);
        assert!((q("18000 ft", Kind::Length) - 5486.4).abs() < 1e-9);
        assert_eq!(q("1 km", Kind::Length), 1000.0);
    }

    #[test]
    fn units_in_another_case_where_only_one_unit_answers() {
        assert_eq!(q("1.45 SG", Kind::Density), q("1.45 sg", Kind::Density));
        assert_eq!(q("12 PPG", Kind::Density), q("12 ppg", Kind::Density));
        assert_eq!(q("300 FT", Kind::Length), 300.0 * 0.3048);
        assert_eq!(q("80 Deg", Kind::Angle), q("80 deg", Kind::Angle));
        assert_eq!(q("30 CP", Kind::Viscosity), 0.030);
        assert_eq!(q("250 KN", Kind::Force), 250e3);
        // MPa and mPa differ by 10⁹: `MPA` is refused, not guessed
        assert!(matches!(
            parse_quantity("20 MPA", Kind::Pressure),
            Err(QuantityError::UnknownUnit(_))
        ));
        assert_eq!(q("20 MPa", Kind::Pressure), 20e6);
        // a hertz is a cycle per second: 2π rad/s
        assert!((q("0.1 Hz", Kind::RotationalSpeed) - 0.2 * std::f64::consts::PI).abs() < 1e-15);
    }

    #[test]
    fn compound_units() {
        let br = q("2 deg/30 m", Kind::Curvature);
        assert!((br - 2.0_f64.to_radians() / 30.0).abs() < 1e-15);
        let br100 = q("3 deg/100 ft", Kind::Curvature);
        assert!((br100 - 3.0_f64.to_radians() / 30.48).abs() < 1e-15);
        // 1 lb/ft = 1.488164 kg/m
        assert!((q("1 lb/ft", Kind::LinearDensity) - 1.488_163_94).abs() < 1e-8);
        // 1 lbf*ft*s^2 = 1.355818 kg m^2
        assert!((q("1 lbf*ft*s^2", Kind::Inertia) - 1.355_817_948).abs() < 1e-8);
        assert!((q("1 ft-lbf", Kind::Torque) - 1.355_817_948).abs() < 1e-8);
        assert!((q("250000 ft*lbf/rad", Kind::TorsionalStiffness) - 338_954.487).abs() < 1e-2);
        assert!((q("1 psi", Kind::Pressure) - 6_894.757_293).abs() < 1e-5);
        assert!((q("1 ppg", Kind::Density) - 119.826_427).abs() < 1e-5);
        assert_eq!(q("1.4 sg", Kind::Density), 1400.0);
        assert_eq!(q("1400 kg/m3", Kind::Density), 1400.0);
        assert_eq!(q("1400 kg/m^3", Kind::Density), 1400.0);
        assert!((q("1 gpm", Kind::Flow) - 6.309_019_64e-5).abs() < 1e-12);
        assert!((q("60 rpm", Kind::RotationalSpeed) - 2.0 * std::f64::consts::PI).abs() < 1e-12);
        assert_eq!(q("200 GPa", Kind::Pressure), 200e9);
        assert_eq!(q("22.4 kN*m", Kind::Torque), 22_400.0);
        assert_eq!(q("22.4 kN·m", Kind::Torque), 22_400.0);
        assert_eq!(q("59090 Nm", Kind::Torque), 59_090.0);
        // torque per length per angular velocity: lbf*ft*s/ft = lbf*s (eq. 6.35's γ)
        assert!((q("1 lbf*ft*s/ft", Kind::TorsionalDamping) - N_PER_LBF).abs() < 1e-12);
        assert!((q("22.2 N*m*s/m", Kind::TorsionalDamping) - 22.2).abs() < 1e-12);
    }

    #[test]
    fn errors() {
        assert_eq!(
            parse_quantity("300", Kind::Length),
            Err(QuantityError::MissingUnit(Kind::Length))
        );
        assert!(matches!(
            parse_quantity("300 furlong", Kind::Length),
            Err(QuantityError::UnknownUnit(_))
        ));
        assert!(matches!(
            parse_quantity("300 kg", Kind::Length),
            Err(QuantityError::WrongDimension { .. })
        ));
        assert!(matches!(
            parse_quantity("NaN m", Kind::Length),
            Err(QuantityError::NotFinite)
        ));
        assert!(matches!(
            parse_quantity("", Kind::Length),
            Err(QuantityError::Empty)
        ));
        assert!(matches!(
            parse_quantity("ft", Kind::Length),
            Err(QuantityError::NoNumber)
        ));
        assert!(matches!(
            parse_quantity("80", Kind::Angle),
            Err(QuantityError::MissingUnit(_))
        ));
        assert!(matches!(
            parse_quantity("1e400 m", Kind::Length),
            Err(QuantityError::NotFinite)
        ));
        assert!(matches!(
            parse_quantity("3 m/", Kind::Length),
            Err(QuantityError::Syntax(_))
        ));
    }

    #[test]
    fn negative_values_parse_and_are_checked_by_the_caller() {
        assert_eq!(q("-3 m", Kind::Length), -3.0);
    }

    #[test]
    fn viscosities() {
        // 1 cP = 1 mPa·s = 1e-3 Pa·s; 1 P = 100 cP = 0.1 Pa·s
        assert!((q("30 cP", Kind::Viscosity) - 0.030).abs() < 1e-15);
        assert!((q("30 cp", Kind::Viscosity) - 0.030).abs() < 1e-15);
        assert!((q("30 mPa*s", Kind::Viscosity) - 0.030).abs() < 1e-15);
        assert!((q("30 mPa·s", Kind::Viscosity) - 0.030).abs() < 1e-15);
        assert!((q("0.03 Pa*s", Kind::Viscosity) - 0.030).abs() < 1e-15);
        assert!((q("0.03 Pa·s", Kind::Viscosity) - 0.030).abs() < 1e-15);
        assert!((q("0.3 P", Kind::Viscosity) - 0.030).abs() < 1e-15);
        // a viscosity is not a pressure
        assert!(matches!(
            parse_quantity("30 cP", Kind::Pressure),
            Err(QuantityError::WrongDimension { .. })
        ));
        assert!(matches!(
            parse_quantity("30 Pa", Kind::Viscosity),
            Err(QuantityError::WrongDimension { .. })
        ));
    }

    #[test]
    fn yield_point_as_a_pressure() {
        // 1 lbf/100 ft² = 4.448 222 N / (100 · 0.092 903 04 m²) = 0.478 803 Pa; 15 → 7.182 04 Pa
        assert!((PA_PER_LBF_PER_100FT2 - 0.478_803).abs() < 1e-6);
        for text in [
            "15 lbf/100ft2",
            "15 lbf/100ft^2",
            "15 lbf/100 ft2",
            "15 lbf/100 ft^2",
        ] {
            let p = parse_quantity(text, Kind::Pressure);
            assert!(
                matches!(p, Ok(x) if (x - 7.182_04).abs() < 1e-5),
                "{text}: {p:?}"
            );
        }
        // the mPa prefix: 1000 mPa = 1 Pa
        assert!((q("1000 mPa", Kind::Pressure) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn mud_densities() {
        // 1 ppg = 0.453 592 37 kg / 3.785 411 784e-3 m³ = 119.826 427 kg/m³
        assert!((q("11.7 ppg", Kind::Density) - 11.7 * 119.826_427).abs() < 1e-4);
        // 1 sg = 1000 kg/m³ (water at 4 °C); 8.345 ppg ≈ 1 sg
        assert_eq!(q("1.45 sg", Kind::Density), 1450.0);
        assert!((q("8.345 ppg", Kind::Density) - 1000.0).abs() < 0.05);
    }

    #[test]
    fn pressure_gradients() {
        // 1 psi/ft = 6894.757 Pa / 0.3048 m = 22 620.59 Pa/m; 0.052 psi/ft per ppg
        assert!((q("1 psi/ft", Kind::PressureGradient) - 22_620.59).abs() < 0.01);
        assert!((q("0.52 psi/ft", Kind::PressureGradient) - 0.52 * 22_620.59).abs() < 0.01);
        assert_eq!(q("11.8 kPa/m", Kind::PressureGradient), 11_800.0);
        assert!((q("0.118 bar/m", Kind::PressureGradient) - 11_800.0).abs() < 1e-9);
        assert!(matches!(
            parse_quantity("0.52 psi", Kind::PressureGradient),
            Err(QuantityError::WrongDimension { .. })
        ));
    }
}
