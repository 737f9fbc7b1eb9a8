//! Torsional vibration of a tapered drill string: the Dareing & Livesay (1968) damped wave
//! model of the thesis's chapter 6, for any number of sections.
//!
//! Each section j (from the bit upward, local coordinate s ∈ [0, l_j]) obeys eq. 6.35,
//! `J G θ_xx = γ θ_t + ρ_θ θ_tt`; with θ(x, t) = θ̄(x) e^{iωt} (eq. 6.44) the amplitude
//! solves θ̄'' + η² θ̄ = 0 with η² = ω²/c² − iγω/(JG) (eq. 6.47), where ρ_θ = J G / c².
//! The sections are joined by continuity of angle and torque (eqs. 6.37, 6.38), the top
//! carries the rig's inertia and stiffness (eq. 6.36) and the bit is either driven
//! (eq. 6.39) or free with a lumped BHA inertia. All boundary conditions are solved as one
//! complex linear system (nalgebra LU with partial pivoting) — not by the thesis's chain of
//! complex arctangents (eqs. 6.53–6.56), which only exists for two sections.
//!
//! Units: SI throughout (m, N·m, rad, s). The thesis's scripts (appendices L, M) multiply
//! J in in⁴ by G in psi (lbf·in²) and divide the damping by it while lengths and c are in
//! ft, so their damping term is 1/144 of what their stated γ means; here γ is converted
//! properly and the README says how to reproduce the thesis's curves.

pub mod analysis;

pub use crate::domain::vibration::{BitCondition, TopCondition};

use nalgebra::{Complex, DMatrix, DVector};

/// A value of the torsional model ([`VibrationError`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    Length,
    TorsionalRigidity,
    Damping,
    ShearWaveSpeed,
    TopInertia,
    TopStiffness,
    BhaInertia,
    AngularFrequency,
}

impl Quantity {
    /// How the value reads in a message, with its unit and what is expected.
    fn expected(self) -> (&'static str, &'static str, &'static str) {
        match self {
            Quantity::Length => ("length", "m", "a length greater than zero"),
            Quantity::TorsionalRigidity => (
                "torsional rigidity J·G =",
                "N·m²",
                "a value greater than zero",
            ),
            Quantity::Damping => ("damping", "N·s", "zero or more"),
            Quantity::ShearWaveSpeed => ("shear-wave speed", "m/s", "a speed greater than zero"),
            Quantity::TopInertia => ("top inertia", "kg·m²", "zero or more"),
            Quantity::TopStiffness => ("top stiffness", "N·m/rad", "zero or more"),
            Quantity::BhaInertia => ("BHA inertia", "kg·m²", "zero or more"),
            Quantity::AngularFrequency => ("angular frequency", "rad/s", "zero or more"),
        }
    }
}

fn section_message(section: &str, quantity: Quantity, value: f64) -> String {
    let (what, unit, expected) = quantity.expected();
    format!("section `{section}` has {what} {value} {unit}: expected {expected}")
}

fn value_message(quantity: Quantity, value: f64) -> String {
    let (what, unit, expected) = quantity.expected();
    format!("{what} {value} {unit}: expected {expected}")
}

/// The torsional model cannot be built or solved.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum VibrationError {
    /// a section's length, rigidity or damping is outside what the model takes
    #[error("{}", section_message(.section, *.quantity, *.value))]
    Section {
        section: String,
        quantity: Quantity,
        value: f64,
    },
    /// another value is outside what the model takes
    #[error("{}", value_message(*.quantity, *.value))]
    Value { quantity: Quantity, value: f64 },
    #[error("a free bit under a top with zero stiffness turns freely (a rigid-body mode): give the top a stiffness or fix it")]
    RigidBodyMode,
    #[error("{given} damping factors for {sections} sections")]
    DampingCount { given: usize, sections: usize },
    #[error("the boundary conditions are singular at ω = {angular_frequency} rad/s (an undamped resonance hit exactly, or a rigid-body mode)")]
    Singular { angular_frequency: f64 },
    /// one damping case of the response failed
    #[error("damping case `{case}`{}: {source}", .rpm.map(|r| format!(" at {r} RPM")).unwrap_or_default())]
    DampingCase {
        case: String,
        rpm: Option<f64>,
        source: Box<VibrationError>,
    },
    #[error(transparent)]
    Geometry(#[from] crate::domain::GeometryError),
    #[error(transparent)]
    Mechanics(#[from] crate::mechanics::MechanicsError),
}
use serde::{Deserialize, Serialize};

/// Complex amplitude type.
pub type C64 = Complex<f64>;

const TWO_PI: f64 = 2.0 * std::f64::consts::PI;

/// One uniform section of the torsional model.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct TorsionalSection {
    pub name: String,
    /// l_j [m]
    pub length: f64,
    /// J_j·G, torsional rigidity [N·m²]
    pub torsional_rigidity: f64,
    /// γ_j, viscous damping: torque per length per angular velocity [N·m·s/m = N·s] (eq. 6.35)
    pub damping: f64,
}

/// A drill string for torsional analysis: sections from the bit upward, a shear-wave
/// speed c [m/s] and the two end conditions.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct TorsionalString {
    pub sections: Vec<TorsionalSection>,
    /// c_s [m/s]; ρ_θ = J G / c² per section
    pub shear_wave_speed: f64,
    pub top: TopCondition,
    pub bit: BitCondition,
}

/// ω = 2π f_e N / 60 [rad/s] (eq. 6.40). `rpm` [rev/min], `excitations_per_rotation` f_e [-].
pub fn excitation_angular_frequency(rpm: f64, excitations_per_rotation: f64) -> f64 {
    TWO_PI * excitations_per_rotation * rpm / 60.0
}

/// N = 60 f / f_e [rev/min] for an angular frequency ω [rad/s] (eq. 6.62 inverted).
pub fn rpm_of(angular_frequency: f64, excitations_per_rotation: f64) -> f64 {
    angular_frequency / TWO_PI * 60.0 / excitations_per_rotation
}

/// Eq. 6.61: RPM of the n-th standing wave of a uniform string of length `length` [m] fixed
/// at both ends, f = n c / (2 L), at f_e excitations per rotation. `shear_wave_speed` [m/s].
pub fn analytic_rpm_fixed_fixed(
    mode: usize,
    shear_wave_speed: f64,
    length: f64,
    excitations_per_rotation: f64,
) -> f64 {
    mode as f64 * shear_wave_speed / (2.0 * length) * 60.0 / excitations_per_rotation
}

/// The free–fixed counterpart of eq. 6.61 (free bit, fixed top): f = (2n − 1) c / (4 L)
/// (quarter-wave resonator). Same units as [`analytic_rpm_fixed_fixed`].
pub fn analytic_rpm_free_fixed(
    mode: usize,
    shear_wave_speed: f64,
    length: f64,
    excitations_per_rotation: f64,
) -> f64 {
    (2.0 * mode as f64 - 1.0) * shear_wave_speed / (4.0 * length) * 60.0 / excitations_per_rotation
}

/// η of eq. 6.47 for angular frequency ω [rad/s], c [m/s], γ [N·s] and J·G [N·m²]: the root
/// of η² = ω²/c² − iγω/(JG) with Re η ≥ 0 and Im η ≤ 0, so e^{−iηs} decays with s.
pub fn wavenumber(
    angular_frequency: f64,
    shear_wave_speed: f64,
    damping: f64,
    torsional_rigidity: f64,
) -> C64 {
    let k = angular_frequency / shear_wave_speed;
    let eta2 = C64::new(k * k, -damping * angular_frequency / torsional_rigidity);
    eta2.sqrt()
}

/// sin(z)/z, continuous at 0.
fn sinc(z: C64) -> C64 {
    if z.norm() < 1e-6 {
        C64::new(1.0, 0.0) - z * z / 6.0
    } else {
        z.sin() / z
    }
}

/// The basis functions a section's amplitude is written in, chosen for conditioning:
/// standing waves {cos ηs, sin(ηs)/(ηl)} (regular at ω = 0) while the damping grows a wave
/// by less than e over the section, else travelling waves {e^{−iηs}, e^{iη(s−l)}}, each
/// bounded by 1 on the section however strong the damping.
///
/// The top section carries the top condition (eq. 6.36) in its basis: one function ψ that
/// satisfies (k − Mω²) ψ(l) + J G ψ'(l) = 0 exactly (an impedance), so the rig's tiny angle
/// under its huge inertia is never the difference of two large numbers.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Basis {
    Standing,
    Travelling,
    /// ψ = a cos(η(s − l)) + b sin(η(s − l))/(ηl), with (k − Mω²) a + J G b / l = 0
    StandingTop {
        a: f64,
        b: f64,
    },
    /// ψ = e^{−iηs} + R e^{−iηl} e^{iη(s − l)}: the upgoing wave and its reflection R, with
    /// 1 + R and 1 − R in closed form for the values at the top
    TravellingTop {
        r: C64,
        one_plus_r: C64,
        one_minus_r: C64,
    },
}

#[derive(Clone, Copy, Debug)]
struct SectionWave {
    eta: C64,
    length: f64,
    rigidity: f64,
    basis: Basis,
}

impl SectionWave {
    /// `top`: the top condition when this is the top section.
    fn new(
        angular_frequency: f64,
        c: f64,
        section: &TorsionalSection,
        top: Option<TopCondition>,
    ) -> Self {
        let w = angular_frequency;
        let eta = wavenumber(w, c, section.damping, section.torsional_rigidity);
        let travelling = -eta.im * section.length > 1.0;
        let g = section.torsional_rigidity;
        let l = section.length;
        let basis = match (top, travelling) {
            (None, false) => Basis::Standing,
            (None, true) => Basis::Travelling,
            (Some(TopCondition::Fixed), false) => Basis::StandingTop { a: 0.0, b: 1.0 },
            (Some(TopCondition::Fixed), true) => Basis::TravellingTop {
                r: C64::new(-1.0, 0.0),
                one_plus_r: C64::new(0.0, 0.0),
                one_minus_r: C64::new(2.0, 0.0),
            },
            (Some(TopCondition::Rig { inertia, stiffness }), false) => {
                let spring = stiffness - inertia * w * w;
                let (a, b) = (g / l, -spring);
                let m = a.abs().max(b.abs());
                Basis::StandingTop { a: a / m, b: b / m }
            }
            (Some(TopCondition::Rig { inertia, stiffness }), true) => {
                let spring = C64::new(stiffness - inertia * w * w, 0.0);
                let impedance = C64::new(0.0, 1.0) * eta * g;
                let denominator = spring + impedance;
                Basis::TravellingTop {
                    r: (impedance - spring) / denominator,
                    one_plus_r: impedance * 2.0 / denominator,
                    one_minus_r: spring * 2.0 / denominator,
                }
            }
        };
        SectionWave {
            eta,
            length: l,
            rigidity: g,
            basis,
        }
    }

    /// (φ₁, φ₂, φ₁', φ₂') at local s [m]; derivatives per metre (φ₂ = 0 on the top section).
    fn eval(&self, s: f64) -> [C64; 4] {
        let i = C64::new(0.0, 1.0);
        let zero = C64::new(0.0, 0.0);
        let eta = self.eta;
        let l = self.length;
        match self.basis {
            Basis::Standing => {
                let z = eta * s;
                let cos = z.cos();
                let phi2 = sinc(z) * (s / l);
                [cos, phi2, -eta * z.sin(), cos / l]
            }
            Basis::Travelling => {
                let down = (-i * eta * s).exp();
                let up = (i * eta * (s - l)).exp();
                [down, up, -i * eta * down, i * eta * up]
            }
            Basis::StandingTop { a, b } => {
                let z = eta * (s - l);
                let cos = z.cos();
                let value = cos * a + sinc(z) * ((s - l) / l) * b;
                let slope = -eta * z.sin() * a + cos * (b / l);
                [value, zero, slope, zero]
            }
            Basis::TravellingTop {
                r,
                one_plus_r,
                one_minus_r,
            } => {
                let arrival = (-i * eta * l).exp();
                if s >= l {
                    return [
                        arrival * one_plus_r,
                        zero,
                        -i * eta * arrival * one_minus_r,
                        zero,
                    ];
                }
                let down = (-i * eta * s).exp();
                let reflected = r * arrival * (i * eta * (s - l)).exp();
                [
                    down + reflected,
                    zero,
                    -i * eta * down + i * eta * reflected,
                    zero,
                ]
            }
        }
    }

    /// θ(s) = P e^{iηs} + Q e^{−iηs} for coefficients (c₁, c₂), or None when the standing
    /// basis is too close to ω = 0 for that split to be accurate.
    fn exponential_split(&self, c: [C64; 2]) -> Option<(C64, C64)> {
        let i = C64::new(0.0, 1.0);
        let el = self.eta * self.length;
        match self.basis {
            Basis::Standing => {
                if el.norm() < 1e-4 {
                    return None;
                }
                // cos z = (e^{iz} + e^{−iz})/2, sin z/(ηl) = (e^{iz} − e^{−iz})/(2iηl)
                let half = c[0] * 0.5;
                let s = c[1] / (i * el * 2.0);
                Some((half + s, half - s))
            }
            Basis::Travelling => Some(((-i * el).exp() * c[1], c[0])),
            Basis::StandingTop { a, b } => {
                if el.norm() < 1e-4 {
                    return None;
                }
                let half = C64::new(a * 0.5, 0.0);
                let s = C64::new(b, 0.0) / (i * el * 2.0);
                Some((
                    c[0] * (half + s) * (-i * el).exp(),
                    c[0] * (half - s) * (i * el).exp(),
                ))
            }
            Basis::TravellingTop { r, .. } => Some((c[0] * r * (-i * el * 2.0).exp(), c[0])),
        }
    }
}

/// A solved forced response at one frequency: θ̄(x) per section.
#[derive(Clone, Debug)]
pub struct ForcedResponse {
    /// ω [rad/s]
    pub angular_frequency: f64,
    waves: Vec<SectionWave>,
    coefficients: Vec<[C64; 2]>,
    /// distance from the bit of each section's lower end [m]
    bottoms: Vec<f64>,
    total_length: f64,
    /// the amplitude that normalises |θ̄|: θ₀ = 1 rad for a prescribed bit, the static twist
    /// under the unit bit torque for a free bit [rad]
    pub reference_amplitude: f64,
    top: TopCondition,
    bit: BitCondition,
}

/// One boundary or joint condition and how well the solution meets it.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct BoundaryResidual {
    pub condition: String,
    /// |left − right| / (|left| + |right|), or the absolute residual when both are 0
    pub relative: f64,
}

fn relative(a: C64, b: C64) -> f64 {
    let scale = a.norm() + b.norm();
    let d = (a - b).norm();
    if scale > 0.0 {
        d / scale
    } else {
        d
    }
}

impl ForcedResponse {
    fn locate(&self, x: f64) -> (usize, f64) {
        let x = x.clamp(0.0, self.total_length);
        let mut j = self.bottoms.len() - 1;
        while j > 0 && x < self.bottoms[j] {
            j -= 1;
        }
        (j, (x - self.bottoms[j]).min(self.waves[j].length))
    }

    fn at(&self, j: usize, s: f64) -> (C64, C64) {
        let [p1, p2, d1, d2] = self.waves[j].eval(s);
        let [c1, c2] = self.coefficients[j];
        (
            c1 * p1 + c2 * p2,
            (c1 * d1 + c2 * d2) * self.waves[j].rigidity,
        )
    }

    /// θ̄(x) [rad] at distance x [m] from the bit (per unit excitation).
    pub fn angle(&self, x: f64) -> C64 {
        let (j, s) = self.locate(x);
        self.at(j, s).0
    }

    /// Torque amplitude J G θ̄'(x) [N·m] at distance x [m] from the bit.
    pub fn torque(&self, x: f64) -> C64 {
        let (j, s) = self.locate(x);
        self.at(j, s).1
    }

    /// Every boundary and joint condition's relative residual.
    pub fn residuals(&self) -> Vec<BoundaryResidual> {
        let w = self.angular_frequency;
        let mut out = Vec::new();
        let (theta0, torque0) = self.at(0, 0.0);
        match self.bit {
            BitCondition::Prescribed => out.push(BoundaryResidual {
                condition: "bit: θ(0) = θ₀ (eq. 6.39)".into(),
                relative: relative(theta0, C64::new(1.0, 0.0)),
            }),
            BitCondition::FreeWithBhaInertia { inertia } => out.push(BoundaryResidual {
                condition: "bit: −I_b ω² θ(0) − J G θ'(0) = T_bit".into(),
                relative: relative(-theta0 * (inertia * w * w) - torque0, C64::new(1.0, 0.0)),
            }),
        }
        for j in 0..self.waves.len() - 1 {
            let (theta_low, torque_low) = self.at(j, self.waves[j].length);
            let (theta_up, torque_up) = self.at(j + 1, 0.0);
            out.push(BoundaryResidual {
                condition: format!("joint {}: angle (eq. 6.37)", j + 1),
                relative: relative(theta_low, theta_up),
            });
            out.push(BoundaryResidual {
                condition: format!("joint {}: torque (eq. 6.38)", j + 1),
                relative: relative(torque_low, torque_up),
            });
        }
        let n = self.waves.len() - 1;
        let (theta_top, torque_top) = self.at(n, self.waves[n].length);
        match self.top {
            TopCondition::Fixed => out.push(BoundaryResidual {
                condition: "top: θ(L) = 0".into(),
                relative: theta_top.norm() / (theta0.norm().max(1e-300)),
            }),
            TopCondition::Rig { inertia, stiffness } => out.push(BoundaryResidual {
                condition: "top: (k − M ω²) θ(L) + J G θ'(L) = 0 (eq. 6.36)".into(),
                relative: relative(theta_top * (stiffness - inertia * w * w), -torque_top),
            }),
        }
        out
    }

    /// The largest relative residual of [`Self::residuals`].
    pub fn max_residual(&self) -> f64 {
        self.residuals()
            .iter()
            .map(|r| r.relative)
            .fold(0.0, f64::max)
    }

    /// |θ̄(x)| / θ_ref at `points` ≥ 2 evenly spaced points from the bit (x = 0) to the top
    /// (x = L), with their x [m]. This is the amplitude envelope: the largest |θ(x, t)| over
    /// a cycle, not its value at one instant.
    pub fn envelope(&self, points: usize) -> (Vec<f64>, Vec<f64>) {
        let mut x = Vec::with_capacity(points);
        let mut a = Vec::with_capacity(points);
        self.sample(points, |xi, theta| {
            x.push(xi);
            a.push(theta.norm() / self.reference_amplitude);
        });
        (x, a)
    }

    /// The same as [`Self::envelope`] but as Re[θ̄(x)·i]/θ_ref for a prescribed bit, i.e.
    /// the thesis's Re[θ(x) e^{iωt*}] at the instant t* the bit displacement peaks
    /// (appendices L, M) — the in-phase part only. Provided to show the thesis's error.
    pub fn thesis_instant(&self, points: usize) -> (Vec<f64>, Vec<f64>) {
        let mut x = Vec::with_capacity(points);
        let mut a = Vec::with_capacity(points);
        self.sample(points, |xi, theta| {
            x.push(xi);
            a.push(theta.re / self.reference_amplitude);
        });
        (x, a)
    }

    /// max over the string of |θ̄(x)| / θ_ref at `points` evenly spaced points (the ordinate
    /// of Figs. 28, 29, done right).
    pub fn max_amplitude(&self, points: usize) -> f64 {
        let mut best = 0.0f64;
        self.sample(points, |_, theta| {
            best = best.max(theta.norm_sqr());
        });
        best.sqrt() / self.reference_amplitude
    }

    /// Visit θ̄ at `points` evenly spaced x from 0 to L. Inside a section the exponentials
    /// are stepped by one complex multiplication per point.
    fn sample(&self, points: usize, mut visit: impl FnMut(f64, C64)) {
        let points = points.max(2);
        let dx = self.total_length / (points - 1) as f64;
        let i = C64::new(0.0, 1.0);
        let mut k = 0usize;
        for j in 0..self.waves.len() {
            let top = self.bottoms[j] + self.waves[j].length;
            let last_section = j + 1 == self.waves.len();
            let first = k;
            let mut count = 0usize;
            while k < points && (last_section || (k as f64 * dx) < top) {
                k += 1;
                count += 1;
            }
            if count == 0 {
                continue;
            }
            let s0 = first as f64 * dx - self.bottoms[j];
            match self.waves[j].exponential_split(self.coefficients[j]) {
                Some((p, q)) => {
                    let eta = self.waves[j].eta;
                    let step_up = (i * eta * dx).exp();
                    let step_down = (-i * eta * dx).exp();
                    let mut up = p * (i * eta * s0).exp();
                    let mut down = q * (-i * eta * s0).exp();
                    for n in 0..count {
                        visit((first + n) as f64 * dx, up + down);
                        up *= step_up;
                        down *= step_down;
                    }
                }
                None => {
                    for n in 0..count {
                        let x = (first + n) as f64 * dx;
                        visit(
                            x,
                            self.at(j, (x - self.bottoms[j]).clamp(0.0, self.waves[j].length))
                                .0,
                        );
                    }
                }
            }
        }
    }
}

/// A natural mode of the undamped string.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct NaturalMode {
    /// ω [rad/s]
    pub angular_frequency: f64,
    /// distance from the bit [m]
    pub x_m: Vec<f64>,
    /// θ(x), scaled so that max |θ| = 1 [-]
    pub angle: Vec<f64>,
    /// share of the mode's energy in each section [-] (sums to 1)
    pub energy_share: Vec<f64>,
    /// |θ(L)| / max |θ|: how much the rig itself turns [-]
    pub top_share: f64,
}

impl TorsionalString {
    /// A checked string: at least one section; every length, rigidity and c finite and > 0;
    /// damping, inertias and stiffness finite and ≥ 0; a free bit needs a top that holds.
    pub fn new(
        sections: Vec<TorsionalSection>,
        shear_wave_speed: f64,
        top: TopCondition,
        bit: BitCondition,
    ) -> Result<Self, VibrationError> {
        use VibrationError as E;
        if sections.is_empty() {
            return Err(E::Geometry(crate::domain::GeometryError::NoSections));
        }
        for s in &sections {
            let bad = |quantity: Quantity, value: f64| E::Section {
                section: s.name.clone(),
                quantity,
                value,
            };
            if !(s.length.is_finite() && s.length > 0.0) {
                return Err(bad(Quantity::Length, s.length));
            }
            if !(s.torsional_rigidity.is_finite() && s.torsional_rigidity > 0.0) {
                return Err(bad(Quantity::TorsionalRigidity, s.torsional_rigidity));
            }
            if !(s.damping.is_finite() && s.damping >= 0.0) {
                return Err(bad(Quantity::Damping, s.damping));
            }
        }
        if !(shear_wave_speed.is_finite() && shear_wave_speed > 0.0) {
            return Err(E::Value {
                quantity: Quantity::ShearWaveSpeed,
                value: shear_wave_speed,
            });
        }
        if let TopCondition::Rig { inertia, stiffness } = top {
            if !(inertia.is_finite() && inertia >= 0.0) {
                return Err(E::Value {
                    quantity: Quantity::TopInertia,
                    value: inertia,
                });
            }
            if !(stiffness.is_finite() && stiffness >= 0.0) {
                return Err(E::Value {
                    quantity: Quantity::TopStiffness,
                    value: stiffness,
                });
            }
        }
        if let BitCondition::FreeWithBhaInertia { inertia } = bit {
            if !(inertia.is_finite() && inertia >= 0.0) {
                return Err(E::Value {
                    quantity: Quantity::BhaInertia,
                    value: inertia,
                });
            }
            if let TopCondition::Rig { stiffness, .. } = top {
                if stiffness == 0.0 {
                    return Err(E::RigidBodyMode);
                }
            }
        }
        Ok(TorsionalString {
            sections,
            shear_wave_speed,
            top,
            bit,
        })
    }

    /// Total length L [m].
    pub fn length(&self) -> f64 {
        self.sections.iter().map(|s| s.length).sum()
    }

    /// The same string with other damping factors γ [N·s], one per section.
    pub fn with_damping(&self, damping: &[f64]) -> Result<Self, VibrationError> {
        if damping.len() != self.sections.len() {
            return Err(VibrationError::DampingCount {
                given: damping.len(),
                sections: self.sections.len(),
            });
        }
        let mut sections = self.sections.clone();
        for (s, &g) in sections.iter_mut().zip(damping) {
            s.damping = g;
        }
        TorsionalString::new(sections, self.shear_wave_speed, self.top, self.bit)
    }

    fn bottoms(&self) -> Vec<f64> {
        let mut x = 0.0;
        self.sections
            .iter()
            .map(|s| {
                let b = x;
                x += s.length;
                b
            })
            .collect()
    }

    /// Static twist [rad] under a unit torque at the bit: Σ l/(JG) + 1/k.
    fn static_compliance(&self) -> f64 {
        let string: f64 = self
            .sections
            .iter()
            .map(|s| s.length / s.torsional_rigidity)
            .sum();
        match self.top {
            TopCondition::Fixed => string,
            TopCondition::Rig { stiffness, .. } if stiffness > 0.0 => string + 1.0 / stiffness,
            TopCondition::Rig { .. } => string,
        }
    }

    /// The damped forced response at ω [rad/s] ≥ 0: a unit bit angle (prescribed bit,
    /// eq. 6.39) or a unit bit torque of 1 N·m (free bit). Solves the (2N − 1)-square system
    /// of the bit condition and eqs. 6.37–6.38 at every joint; eq. 6.36 at the top is built
    /// into the top section's basis (and checked by [`ForcedResponse::residuals`]).
    pub fn forced_response(
        &self,
        angular_frequency: f64,
    ) -> Result<ForcedResponse, VibrationError> {
        if !(angular_frequency.is_finite() && angular_frequency >= 0.0) {
            return Err(VibrationError::Value {
                quantity: Quantity::AngularFrequency,
                value: angular_frequency,
            });
        }
        let w = angular_frequency;
        let n = self.sections.len();
        let waves: Vec<SectionWave> = self
            .sections
            .iter()
            .enumerate()
            .map(|(j, s)| {
                SectionWave::new(
                    w,
                    self.shear_wave_speed,
                    s,
                    (j + 1 == n).then_some(self.top),
                )
            })
            .collect();
        // unknowns: two per section, one for the top section (its basis meets eq. 6.36)
        let size = 2 * n - 1;
        let column = |j: usize, k: usize| -> Option<usize> {
            if j + 1 == n && k == 1 {
                None
            } else {
                Some(2 * j + k)
            }
        };
        let mut a = DMatrix::<C64>::zeros(size, size);
        let mut b = DVector::<C64>::zeros(size);
        let zero = C64::new(0.0, 0.0);
        let put = |a: &mut DMatrix<C64>, row: usize, j: usize, k: usize, v: C64| {
            if let Some(c) = column(j, k) {
                a[(row, c)] = v;
            }
        };
        // row 0: the bit
        let [p1, p2, d1, d2] = waves[0].eval(0.0);
        match self.bit {
            BitCondition::Prescribed => {
                put(&mut a, 0, 0, 0, p1);
                put(&mut a, 0, 0, 1, p2);
            }
            BitCondition::FreeWithBhaInertia { inertia } => {
                let g = waves[0].rigidity;
                put(&mut a, 0, 0, 0, -p1 * (inertia * w * w) - d1 * g);
                put(&mut a, 0, 0, 1, -p2 * (inertia * w * w) - d2 * g);
            }
        }
        b[0] = C64::new(1.0, 0.0);
        // joints: angle (eq. 6.37) and torque (eq. 6.38)
        for j in 0..n - 1 {
            let [l1, l2, ld1, ld2] = waves[j].eval(waves[j].length);
            let [u1, u2, ud1, ud2] = waves[j + 1].eval(0.0);
            let (gl, gu) = (waves[j].rigidity, waves[j + 1].rigidity);
            let r = 1 + 2 * j;
            put(&mut a, r, j, 0, l1);
            put(&mut a, r, j, 1, l2);
            put(&mut a, r, j + 1, 0, -u1);
            put(&mut a, r, j + 1, 1, -u2);
            put(&mut a, r + 1, j, 0, ld1 * gl);
            put(&mut a, r + 1, j, 1, ld2 * gl);
            put(&mut a, r + 1, j + 1, 0, -ud1 * gu);
            put(&mut a, r + 1, j + 1, 1, -ud2 * gu);
        }
        // equilibrate rows so that pivoting compares like with like (angles vs torques)
        for row in 0..size {
            let scale = (0..size).map(|c| a[(row, c)].norm()).fold(0.0, f64::max);
            if scale > 0.0 {
                for c in 0..size {
                    a[(row, c)] /= scale;
                }
                b[row] /= scale;
            }
        }
        let x = a.lu().solve(&b).ok_or(VibrationError::Singular {
            angular_frequency: w,
        })?;
        if x.iter().any(|v| !v.re.is_finite() || !v.im.is_finite()) || x.iter().all(|v| *v == zero)
        {
            return Err(VibrationError::Singular {
                angular_frequency: w,
            });
        }
        let coefficients = (0..n)
            .map(|j| {
                [
                    column(j, 0).map_or(zero, |c| x[c]),
                    column(j, 1).map_or(zero, |c| x[c]),
                ]
            })
            .collect();
        let reference_amplitude = match self.bit {
            BitCondition::Prescribed => 1.0,
            BitCondition::FreeWithBhaInertia { .. } => self.static_compliance(),
        };
        Ok(ForcedResponse {
            angular_frequency: w,
            waves,
            coefficients,
            bottoms: self.bottoms(),
            total_length: self.length(),
            reference_amplitude,
            top: self.top,
            bit: self.bit,
        })
    }

    /// max over the string of |θ(x)|/θ_ref at each ω [rad/s], `points` along the string.
    pub fn frequency_response(
        &self,
        angular_frequencies: &[f64],
        points: usize,
    ) -> Result<Vec<f64>, VibrationError> {
        angular_frequencies
            .iter()
            .map(|&w| Ok(self.forced_response(w)?.max_amplitude(points)))
            .collect()
    }

    /// Undamped state (θ, T) [rad, N·m] at each section's lower end and at the top, for the
    /// homogeneous problem at ω [rad/s]: bit fixed (θ = 0, T = 1 N·m) for a prescribed bit,
    /// or free (θ = 1 rad, T = −I_b ω²) with BHA inertia. Real transfer matrices:
    /// θ(l) = θ cos κl + T sin(κl)/(JGκ), T(l) = −JGκ θ sin κl + T cos κl, κ = ω/c.
    fn undamped_states(&self, angular_frequency: f64) -> Vec<(f64, f64)> {
        let w = angular_frequency;
        let mut state = match self.bit {
            BitCondition::Prescribed => (0.0, 1.0),
            BitCondition::FreeWithBhaInertia { inertia } => (1.0, -inertia * w * w),
        };
        let mut out = Vec::with_capacity(self.sections.len() + 1);
        out.push(state);
        for s in &self.sections {
            let kappa = w / self.shear_wave_speed;
            let z = kappa * s.length;
            let (sin, cos) = z.sin_cos();
            let sin_over_kappa = if z.abs() < 1e-8 {
                s.length
            } else {
                sin / kappa
            };
            let (theta, torque) = state;
            state = (
                theta * cos + torque * sin_over_kappa / s.torsional_rigidity,
                -s.torsional_rigidity * kappa * theta * sin + torque * cos,
            );
            out.push(state);
        }
        out
    }

    /// The undamped top residual at ω [rad/s] for the homogeneous problem: θ(L) for a fixed
    /// top, (k − Mω²) θ(L) + T(L) under a rig. Its roots are the natural frequencies; it is
    /// an entire function of ω (no poles), so every sign change brackets a root.
    pub fn characteristic(&self, angular_frequency: f64) -> f64 {
        let w = angular_frequency;
        let (theta, torque) = *self.undamped_states(w).last().unwrap_or(&(0.0, 0.0));
        match self.top {
            TopCondition::Fixed => theta,
            TopCondition::Rig { inertia, stiffness } => {
                (stiffness - inertia * w * w) * theta + torque
            }
        }
    }

    /// All undamped natural angular frequencies in (0, ω_max] [rad/s], ascending: sign
    /// changes of [`Self::characteristic`] on a grid far finer than the mode spacing
    /// π c / L (1/64 of it, plus a geometric grid near 0 for the rig's own slow mode),
    /// each refined by Brent's method to 1e-13 relative.
    pub fn natural_frequencies(&self, max_angular_frequency: f64) -> Vec<f64> {
        if !(max_angular_frequency.is_finite() && max_angular_frequency > 0.0) {
            return Vec::new();
        }
        let spacing = std::f64::consts::PI * self.shear_wave_speed / self.length();
        let step = (spacing / 64.0).min(max_angular_frequency / 16.0);
        let mut grid = Vec::new();
        let mut w = step * 1e-6;
        while w < step {
            grid.push(w);
            w *= 1.5;
        }
        let count = (max_angular_frequency / step).ceil() as usize;
        for k in 1..=count {
            grid.push((k as f64 * step).min(max_angular_frequency));
        }
        let mut roots = Vec::new();
        let mut lo = grid[0];
        let mut f_lo = self.characteristic(lo);
        for &hi in &grid[1..] {
            if hi <= lo {
                continue;
            }
            let f_hi = self.characteristic(hi);
            if f_hi == 0.0 {
                roots.push(hi);
            } else if f_lo != 0.0 && (f_lo < 0.0) != (f_hi < 0.0) {
                roots.push(brent(|x| self.characteristic(x), lo, hi, f_lo, f_hi));
            }
            lo = hi;
            f_lo = f_hi;
        }
        roots
    }

    /// The undamped mode shape at a natural angular frequency ω [rad/s], sampled at
    /// `points` evenly spaced x, with each section's share of the energy. With ρ_θ = JG/c²
    /// the energy density ½JG(κ²θ² + θ'²) is constant along a section, so section j holds
    /// ½ J_jG κ² (θ_j² + (T_j/(J_jGκ))²) l_j exactly.
    pub fn mode_shape(&self, angular_frequency: f64, points: usize) -> NaturalMode {
        let w = angular_frequency;
        let states = self.undamped_states(w);
        let kappa = w / self.shear_wave_speed;
        let bottoms = self.bottoms();
        let points = points.max(2);
        let total = self.length();
        let dx = total / (points - 1) as f64;
        let mut x_m = Vec::with_capacity(points);
        let mut angle = Vec::with_capacity(points);
        for k in 0..points {
            let x = (k as f64 * dx).min(total);
            let mut j = bottoms.len() - 1;
            while j > 0 && x < bottoms[j] {
                j -= 1;
            }
            let s = x - bottoms[j];
            let (theta, torque) = states[j];
            let g = self.sections[j].torsional_rigidity;
            let z = kappa * s;
            let sin_over_kappa = if z.abs() < 1e-8 { s } else { z.sin() / kappa };
            x_m.push(x);
            angle.push(theta * z.cos() + torque * sin_over_kappa / g);
        }
        let energies: Vec<f64> = self
            .sections
            .iter()
            .zip(&states)
            .map(|(s, &(theta, torque))| {
                let g = s.torsional_rigidity;
                let slope = if kappa > 0.0 {
                    torque / (g * kappa)
                } else {
                    0.0
                };
                0.5 * g * kappa * kappa * (theta * theta + slope * slope) * s.length
            })
            .collect();
        let total_energy: f64 = energies.iter().sum();
        let energy_share = energies
            .iter()
            .map(|e| {
                if total_energy > 0.0 {
                    e / total_energy
                } else {
                    0.0
                }
            })
            .collect();
        let peak = angle.iter().fold(0.0f64, |m, a| m.max(a.abs()));
        let top_share = match self.top {
            TopCondition::Fixed => 0.0,
            TopCondition::Rig { .. } => {
                states.last().map(|s| s.0.abs()).unwrap_or(0.0) / peak.max(f64::MIN_POSITIVE)
            }
        };
        if peak > 0.0 {
            for a in &mut angle {
                *a /= peak;
            }
        }
        NaturalMode {
            angular_frequency: w,
            x_m,
            angle,
            energy_share,
            top_share: top_share.min(1.0),
        }
    }
}

/// Brent's method on [a, b] with f(a)·f(b) < 0 (Brent 1973, "Algorithms for Minimization
/// without Derivatives", ch. 4): bisection safeguarded inverse quadratic interpolation.
fn brent(f: impl Fn(f64) -> f64, a: f64, b: f64, fa: f64, fb: f64) -> f64 {
    let (mut a, mut b, mut fa, mut fb) = (a, b, fa, fb);
    let mut c = a;
    let mut fc = fa;
    let mut d = b - a;
    let mut e = d;
    for _ in 0..200 {
        if (fb > 0.0) == (fc > 0.0) {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol = 2.0 * f64::EPSILON * b.abs() + 1e-13 * b.abs().max(1e-300);
        let m = 0.5 * (c - b);
        if m.abs() <= tol || fb == 0.0 {
            return b;
        }
        if e.abs() >= tol && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * m * s;
                q = 1.0 - s;
            } else {
                let qa = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * m * qa * (qa - r) - (b - a) * (r - 1.0));
                q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < (3.0 * m * q - (tol * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = m;
                e = m;
            }
        } else {
            d = m;
            e = m;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol { d } else { tol.copysign(m) };
        fb = f(b);
    }
    b
}

#[cfg(test)]
mod tests;
