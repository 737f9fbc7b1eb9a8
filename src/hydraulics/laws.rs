//! Flow laws of drilling mud in a concentric annulus (as a narrow slot) and in a pipe: the
//! frictional pressure gradient for a given mean velocity, the Reynolds-number switch between
//! laminar and turbulent flow, and Burkhardt's clinging constant for a moving inner pipe.
//!
//! Sources, cited as \[ADE\] and \[GL\] below:
//! * Bourgoyne, Millheim, Chenevert & Young (1986), *Applied Drilling Engineering*, SPE
//!   Textbook Series vol. 2, chapter 4: the slot approximation of the annulus, the Bingham
//!   and power-law gradients, the equivalent diameter 0.816·(D − d), Blasius' turbulent law and
//!   the Hedström-number criterion.
//! * Guo & Liu (2011), *Applied Drilling Circulation Systems*, Gulf Professional Publishing,
//!   §2: the same equations in field units, eqs. 2.57–2.61 (constants 1,000 and 200 for the
//!   laminar annulus, 1,396 for the turbulent annulus, 1,500, 225 and 1,800 for the pipe), and
//!   eqs. 2.80–2.83 (Burkhardt's effective velocity, clinging-constant correlations).
//! * Burkhardt (1961), "Wave Surge Pressures Caused by Pipe Movement", J. Pet. Tech.
//! * Hanks (1963), "The laminar–turbulent transition for fluids with a yield stress", AIChE J.
//!   9(3): the critical Reynolds number of a Bingham plastic from its Hedström number.
//! * Dodge & Metzner (1959), AIChE J. 5(2): turbulent friction factor of power-law fluids.
//!
//! Every gradient here is the SI form of the field-unit equation, derived from the same slot
//! or pipe solution, so the constants are exact instead of rounded (1/997.5 instead of
//! 1/1000); the tests compare each with the field-unit form.
//!
//! Sign convention: every gradient is an odd function of the velocity; a positive velocity
//! (mud moving up, relative to the walls) gives a positive gradient (pressure rising
//! downward).

use serde::{Deserialize, Serialize};

/// Equivalent diameter of a slot of gap Δ = D − d for the Reynolds number and the turbulent
/// law: d_e = √(2/3)·Δ = 0.8165·Δ, from equating the laminar Newtonian slot gradient
/// 48·μ·v/Δ² with the pipe gradient 32·μ·v/d_e² (\[ADE\] ch. 4 quotes 0.816).
pub const SLOT_EQUIVALENT_DIAMETER_FACTOR: f64 = 0.816_496_580_927_726;

/// Critical Reynolds number of a Newtonian fluid (the Hanks criterion at zero Hedström
/// number) [-].
pub const NEWTONIAN_CRITICAL_REYNOLDS: f64 = 2100.0;

/// Laminar flow or turbulent flow.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq, Eq)]
pub enum Regime {
    Laminar,
    Turbulent,
}

/// Rheological model of the mud.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq)]
pub enum Rheology {
    /// τ = τy + μp·γ̇: plastic viscosity μp [Pa·s], yield point τy [Pa]
    Bingham {
        plastic_viscosity_pa_s: f64,
        yield_point_pa: f64,
    },
    /// τ = K·γ̇ⁿ: flow behaviour index n [-], consistency K [Pa·sⁿ]
    PowerLaw { n: f64, k_pa_sn: f64 },
}

/// A mud: density and rheology.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq)]
pub struct Fluid {
    /// [kg/m³]
    pub density_kg_m3: f64,
    pub rheology: Rheology,
}

/// Clinging constant of a concentric annulus in laminar Newtonian flow, the mean mud velocity
/// dragged along by an inner pipe moving at unit speed with no pressure gradient:
/// K_c = −1/(2·ln α) − α²/(1 − α²), α = d/D, from the Couette profile
/// u(r) = v_p·ln(r/R)/ln(α) integrated over the annulus. It tends to 0.5 as α → 1 (slot) and
/// agrees within 0.02 with Burkhardt's (1961) laminar chart as fitted by \[GL\] eq. 2.81,
/// K_c = 0.275·α + 0.25, for α from 0.4 to 0.9. `diameter_ratio` α = d/D [-], in (0, 1).
///
/// # Examples
/// ```
/// // 5.5 in pipe in an 8.5 in hole: α = 0.6471, ln α = −0.43532,
/// // K_c = 1/0.87064 − 0.41869/0.58131 = 1.14859 − 0.72024 = 0.42835
/// let k = stickslip::hydraulics::laws::clinging_constant_laminar(5.5 / 8.5);
/// assert!((k - 0.42835).abs() < 1e-4);
/// ```
pub fn clinging_constant_laminar(diameter_ratio: f64) -> f64 {
    let a = diameter_ratio;
    let a2 = a * a;
    -1.0 / (2.0 * a.ln()) - a2 / (1.0 - a2)
}

/// Clinging constant in turbulent flow, Burkhardt's (1961) turbulent chart as fitted by \[GL\]
/// eq. 2.82: K_c = 0.1·α + 0.41. `diameter_ratio` α = d/D [-].
pub fn clinging_constant_turbulent(diameter_ratio: f64) -> f64 {
    0.1 * diameter_ratio + 0.41
}

/// Mean annular mud velocity of a closed-end pipe, effective for friction (Burkhardt 1961;
/// \[ADE\] ch. 4 surge and swab; \[GL\] eqs. 2.80 and 2.83 with the sign turned so that a pipe
/// moving down gives mud moving up): v_a = v_p·(d²/(D² − d²) + K_c). `pipe_speed_m_s` v_p,
/// positive down [m/s]; `pipe_od_m` d [m]; `hole_diameter_m` D [m]; `clinging` K_c [-].
/// Returns v_a, positive up [m/s].
///
/// # Examples
/// ```
/// // 1 m/s, 5.5 in in 8.5 in, K_c = 0.45: 30.25/(72.25 − 30.25) + 0.45 = 0.72024 + 0.45
/// let v = stickslip::hydraulics::laws::closed_end_annular_velocity(1.0, 5.5, 8.5, 0.45);
/// assert!((v - 1.17024).abs() < 1e-5);
/// ```
pub fn closed_end_annular_velocity(
    pipe_speed_m_s: f64,
    pipe_od_m: f64,
    hole_diameter_m: f64,
    clinging: f64,
) -> f64 {
    let d2 = pipe_od_m * pipe_od_m;
    pipe_speed_m_s * (d2 / (hole_diameter_m * hole_diameter_m - d2) + clinging)
}

/// Laminar frictional gradient of a Bingham plastic in an annulus taken as a narrow slot
/// (\[ADE\] ch. 4; \[GL\] eq. 2.59, field units dp/dL [psi/ft] = μp·v/(1000·Δ²) + τy/(200·Δ) with
/// μp [cP], v [ft/s], τy [lbf/100 ft²], Δ [in]): in SI
/// dp/dL = 48·μp·v/Δ² + 6·τy/Δ [Pa/m], the slot of height Δ/2 (12·μ·v/h² + 3·τy/h).
/// `velocity_m_s` mean velocity v [m/s] (sign carried), `gap_m` Δ = D − d [m],
/// `plastic_viscosity_pa_s` μp [Pa·s], `yield_point_pa` τy [Pa].
///
/// # Examples
/// ```
/// // v = 1 m/s, Δ = 3 in = 0.0762 m, μp = 0.030 Pa·s, τy = 7.182 Pa:
/// // 48·0.030·1/0.0762² + 6·7.182/0.0762 = 248.00 + 565.51 = 813.51 Pa/m
/// let g = stickslip::hydraulics::laws::bingham_annulus_laminar_gradient(1.0, 0.0762, 0.030, 7.182);
/// assert!((g - 813.51).abs() < 0.01);
/// ```
pub fn bingham_annulus_laminar_gradient(
    velocity_m_s: f64,
    gap_m: f64,
    plastic_viscosity_pa_s: f64,
    yield_point_pa: f64,
) -> f64 {
    if velocity_m_s == 0.0 {
        return 0.0;
    }
    48.0 * plastic_viscosity_pa_s * velocity_m_s / (gap_m * gap_m)
        + 6.0 * yield_point_pa / gap_m * velocity_m_s.signum()
}

/// Laminar frictional gradient of a Bingham plastic in a pipe (\[ADE\] ch. 4; \[GL\] eq. 2.58,
/// field units μp·v/(1500·d²) + τy/(225·d)): in SI dp/dL = 32·μp·v/d² + (16/3)·τy/d [Pa/m].
/// `velocity_m_s` v [m/s], `diameter_m` d [m], `plastic_viscosity_pa_s` μp [Pa·s],
/// `yield_point_pa` τy [Pa].
pub fn bingham_pipe_laminar_gradient(
    velocity_m_s: f64,
    diameter_m: f64,
    plastic_viscosity_pa_s: f64,
    yield_point_pa: f64,
) -> f64 {
    if velocity_m_s == 0.0 {
        return 0.0;
    }
    32.0 * plastic_viscosity_pa_s * velocity_m_s / (diameter_m * diameter_m)
        + 16.0 / 3.0 * yield_point_pa / diameter_m * velocity_m_s.signum()
}

/// Turbulent frictional gradient from Blasius' smooth-pipe law f = 0.0791·Re^−0.25 with the
/// plastic (or Newtonian) viscosity (\[ADE\] ch. 4; \[GL\] eq. 2.61 for the annulus,
/// dp/dL [psi/ft] = ρ^0.75·v^1.75·μp^0.25/(1396·Δ^1.25) with ρ [lbm/gal], and eq. 2.60 for the
/// pipe with 1800·d^1.25): dp/dL = 2·f·ρ·v²/d_e = 0.1582·ρ^0.75·v^1.75·μ^0.25/d_e^1.25 [Pa/m].
/// `velocity_m_s` v [m/s], `equivalent_diameter_m` d_e (pipe: its diameter; annulus:
/// [`SLOT_EQUIVALENT_DIAMETER_FACTOR`]·Δ) [m], `density_kg_m3` ρ, `viscosity_pa_s` μ [Pa·s].
///
/// # Examples
/// ```
/// // ρ = 1000, v = 2 m/s, μ = 0.001 Pa·s, d = 0.1 m: Re = 200 000,
/// // f = 0.0791/200000^0.25 = 0.0791/21.147 = 0.0037405, 2·f·1000·2²/0.1 = 299.24 Pa/m
/// let g = stickslip::hydraulics::laws::turbulent_gradient(2.0, 0.1, 1000.0, 0.001);
/// assert!((g - 299.24).abs() < 0.05);
/// ```
pub fn turbulent_gradient(
    velocity_m_s: f64,
    equivalent_diameter_m: f64,
    density_kg_m3: f64,
    viscosity_pa_s: f64,
) -> f64 {
    let v = velocity_m_s.abs();
    0.1582 * density_kg_m3.powf(0.75) * v.powf(1.75) * viscosity_pa_s.powf(0.25)
        / equivalent_diameter_m.powf(1.25)
        * velocity_m_s.signum()
}

/// Reynolds number ρ·v·d_e/μ [-] (\[ADE\] ch. 4: for the annulus 757·ρ·v·Δ/μ in field units,
/// 757 = 928·0.816). `velocity_m_s` v [m/s], `equivalent_diameter_m` d_e [m],
/// `density_kg_m3` ρ, `viscosity_pa_s` μ (the plastic viscosity for a Bingham plastic).
pub fn reynolds_number(
    velocity_m_s: f64,
    equivalent_diameter_m: f64,
    density_kg_m3: f64,
    viscosity_pa_s: f64,
) -> f64 {
    density_kg_m3 * velocity_m_s.abs() * equivalent_diameter_m / viscosity_pa_s
}

/// Hedström number He = ρ·τy·d_e²/μp² [-] (\[ADE\] ch. 4: 37,100·ρ·τy·d²/μp² for a pipe and
/// 24,700·ρ·τy·Δ²/μp² for the annulus in field units, 24,700 = 37,100·0.816²).
/// `density_kg_m3` ρ, `yield_point_pa` τy [Pa], `equivalent_diameter_m` d_e [m],
/// `plastic_viscosity_pa_s` μp [Pa·s].
pub fn hedstrom_number(
    density_kg_m3: f64,
    yield_point_pa: f64,
    equivalent_diameter_m: f64,
    plastic_viscosity_pa_s: f64,
) -> f64 {
    density_kg_m3 * yield_point_pa * equivalent_diameter_m * equivalent_diameter_m
        / (plastic_viscosity_pa_s * plastic_viscosity_pa_s)
}

/// Critical Reynolds number of a Bingham plastic from Hanks' (1963) criterion, the curve of
/// \[ADE\]'s chart of critical Reynolds number against Hedström number: the critical ratio
/// x_c = τy/τ_w solves x_c/(1 − x_c)³ = He/16 800, then
/// Re_c = He/(8·x_c)·(1 − 4·x_c/3 + x_c⁴/3). Re_c → 2100 as He → 0. `hedstrom` He [-].
///
/// # Examples
/// ```
/// // x_c = 1/2: He = 16800·0.5/0.125 = 67 200, Re_c = 67200/4·(1 − 2/3 + 1/48) = 5950
/// let re = stickslip::hydraulics::laws::critical_reynolds_hanks(67_200.0);
/// assert!((re - 5950.0).abs() < 0.01);
/// ```
pub fn critical_reynolds_hanks(hedstrom: f64) -> f64 {
    if hedstrom.is_nan() || hedstrom <= 0.0 {
        return NEWTONIAN_CRITICAL_REYNOLDS;
    }
    let target = hedstrom / 16_800.0;
    // x/(1 − x)³ rises monotonically from 0 to ∞ on [0, 1): bisection
    let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid / (1.0 - mid).powi(3) < target {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo <= 1e-15 * hi {
            break;
        }
    }
    let x = 0.5 * (lo + hi);
    hedstrom / (8.0 * x) * (1.0 - 4.0 * x / 3.0 + x.powi(4) / 3.0)
}

/// Laminar frictional gradient of a power-law fluid in an annulus taken as a slot (\[ADE\]
/// ch. 4, field units dp/dL = K·v^n·((2 + 1/n)/0.0208)^n/(144 000·Δ^(1+n))): in SI
/// dp/dL = (4·K/Δ)·((2 + 1/n)·4·v/Δ)^n [Pa/m], wall shear rate (2 + 1/n)·2·v/h of a slot of
/// height h = Δ/2. `velocity_m_s` v [m/s], `gap_m` Δ [m], `n` [-], `k_pa_sn` K [Pa·sⁿ].
pub fn power_law_annulus_laminar_gradient(
    velocity_m_s: f64,
    gap_m: f64,
    n: f64,
    k_pa_sn: f64,
) -> f64 {
    let shear_rate = (2.0 + 1.0 / n) * 4.0 * velocity_m_s.abs() / gap_m;
    4.0 * k_pa_sn / gap_m * shear_rate.powf(n) * velocity_m_s.signum()
}

/// Laminar frictional gradient of a power-law fluid in a pipe (\[ADE\] ch. 4, field units
/// K·v^n·((3 + 1/n)/0.0416)^n/(144 000·d^(1+n))): in SI dp/dL = (4·K/d)·((3 + 1/n)·2·v/d)^n
/// [Pa/m]. `velocity_m_s` v [m/s], `diameter_m` d [m], `n` [-], `k_pa_sn` K [Pa·sⁿ].
pub fn power_law_pipe_laminar_gradient(
    velocity_m_s: f64,
    diameter_m: f64,
    n: f64,
    k_pa_sn: f64,
) -> f64 {
    let shear_rate = (3.0 + 1.0 / n) * 2.0 * velocity_m_s.abs() / diameter_m;
    4.0 * k_pa_sn / diameter_m * shear_rate.powf(n) * velocity_m_s.signum()
}

/// Laminar limit of the generalised Reynolds number of a power-law fluid, 3470 − 1370·n
/// (API RP 13D) [-].
pub fn power_law_critical_reynolds(n: f64) -> f64 {
    3470.0 - 1370.0 * n
}

/// Fanning friction factor of a power-law fluid in turbulent flow, Dodge & Metzner (1959):
/// 1/√f = (4/n^0.75)·log10(Re·f^(1 − n/2)) − 0.4/n^1.2, solved by fixed-point iteration on
/// 1/√f. `reynolds` generalised (Metzner–Reed) Reynolds number [-], `n` [-].
pub fn dodge_metzner_friction_factor(reynolds: f64, n: f64) -> f64 {
    let a = 4.0 / n.powf(0.75);
    let b = 0.4 / n.powf(1.2);
    let log_re = reynolds.log10();
    // x = 1/√f; f^(1 − n/2) = x^(n − 2)
    let mut x: f64 = 10.0;
    for _ in 0..50 {
        let next = a * (log_re + (n - 2.0) * x.log10()) - b;
        if (next - x).abs() < 1e-12 * x {
            x = next;
            break;
        }
        x = next;
    }
    1.0 / (x * x)
}

/// Whether a flow law describes an annulus or a pipe bore.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq)]
pub enum Conduit {
    /// between a hole of diameter D and a pipe of outside diameter d [m]
    Annulus {
        hole_diameter_m: f64,
        pipe_od_m: f64,
    },
    /// inside a pipe of diameter d [m]
    Pipe { diameter_m: f64 },
}

/// A flow law for one conduit and one mud, its constants worked out once.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq)]
pub struct FlowLaw {
    pub conduit: Conduit,
    pub fluid: Fluid,
    /// gap D − d (annulus) or diameter (pipe) [m]
    pub gap_m: f64,
    /// equivalent diameter for the Reynolds number and the turbulent law [m]
    pub equivalent_diameter_m: f64,
    /// critical Reynolds number (Hanks for a Bingham plastic, 3470 − 1370·n for a power law)
    pub critical_reynolds: f64,
    /// clinging constant in laminar and turbulent flow (1 for a pipe bore: its mud moves
    /// relative to the wall that surrounds it)
    pub clinging_laminar: f64,
    pub clinging_turbulent: f64,
    /// cross-section [m²]
    pub area_m2: f64,
    /// Bingham plastic: the laminar gradient is `laminar_slope`·v + `yield_gradient`·sign(v)
    /// (48·μp/Δ² and 6·τy/Δ in the annulus, 32·μp/d² and (16/3)·τy/d in a pipe) [Pa·s/m²],
    /// [Pa/m]; zero for a power law
    pub laminar_slope: f64,
    pub yield_gradient_pa_per_m: f64,
    /// Bingham plastic: Re = `reynolds_factor`·|v| (ρ·d_e/μp) [s/m]
    pub reynolds_factor: f64,
    /// Bingham plastic: turbulent gradient `turbulent_factor`·|v|^1.75
    /// (0.1582·ρ^0.75·μp^0.25/d_e^1.25)
    pub turbulent_factor: f64,
}

/// Flow state of a conduit at one effective velocity.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq)]
pub struct FlowState {
    /// clinging constant used [-]
    pub clinging: f64,
    /// effective mean velocity, positive up, relative to a still wall [m/s]
    pub effective_velocity_m_s: f64,
    /// Reynolds number at the laminar effective velocity [-]
    pub reynolds: f64,
    pub regime: Regime,
    /// frictional gradient, positive for flow up (pressure rising downward) [Pa/m]
    pub gradient_pa_per_m: f64,
}

impl FlowLaw {
    /// The annulus between a hole of diameter `hole_diameter_m` D and a pipe of outside
    /// diameter `pipe_od_m` d [m] (requires d < D).
    pub fn annulus(fluid: Fluid, hole_diameter_m: f64, pipe_od_m: f64) -> Self {
        let gap = hole_diameter_m - pipe_od_m;
        let alpha = pipe_od_m / hole_diameter_m;
        let de = SLOT_EQUIVALENT_DIAMETER_FACTOR * gap;
        let (k_lam, k_turb) = if alpha > 0.0 {
            (
                clinging_constant_laminar(alpha),
                clinging_constant_turbulent(alpha),
            )
        } else {
            (0.0, 0.0)
        };
        FlowLaw {
            conduit: Conduit::Annulus {
                hole_diameter_m,
                pipe_od_m,
            },
            fluid,
            gap_m: gap,
            equivalent_diameter_m: de,
            critical_reynolds: critical_reynolds(fluid, de),
            clinging_laminar: k_lam,
            clinging_turbulent: k_turb,
            area_m2: std::f64::consts::FRAC_PI_4
                * (hole_diameter_m * hole_diameter_m - pipe_od_m * pipe_od_m),
            laminar_slope: 0.0,
            yield_gradient_pa_per_m: 0.0,
            reynolds_factor: 0.0,
            turbulent_factor: 0.0,
        }
        .with_bingham_factors()
    }

    /// The bore of a pipe of inside diameter `diameter_m` [m].
    pub fn pipe(fluid: Fluid, diameter_m: f64) -> Self {
        FlowLaw {
            conduit: Conduit::Pipe { diameter_m },
            fluid,
            gap_m: diameter_m,
            equivalent_diameter_m: diameter_m,
            critical_reynolds: critical_reynolds(fluid, diameter_m),
            clinging_laminar: 1.0,
            clinging_turbulent: 1.0,
            area_m2: std::f64::consts::FRAC_PI_4 * diameter_m * diameter_m,
            laminar_slope: 0.0,
            yield_gradient_pa_per_m: 0.0,
            reynolds_factor: 0.0,
            turbulent_factor: 0.0,
        }
        .with_bingham_factors()
    }

    /// Work out the Bingham-plastic factors once (the gradients of
    /// [`bingham_annulus_laminar_gradient`], [`bingham_pipe_laminar_gradient`] and
    /// [`turbulent_gradient`] as slope, offset and factor).
    fn with_bingham_factors(mut self) -> Self {
        if let Rheology::Bingham {
            plastic_viscosity_pa_s,
            yield_point_pa,
        } = self.fluid.rheology
        {
            let (slope, offset) = match self.conduit {
                Conduit::Annulus { .. } => (48.0, 6.0),
                Conduit::Pipe { .. } => (32.0, 16.0 / 3.0),
            };
            let g = self.gap_m;
            let de = self.equivalent_diameter_m;
            let rho = self.fluid.density_kg_m3;
            self.laminar_slope = slope * plastic_viscosity_pa_s / (g * g);
            self.yield_gradient_pa_per_m = offset * yield_point_pa / g;
            self.reynolds_factor = rho * de / plastic_viscosity_pa_s;
            self.turbulent_factor =
                0.1582 * rho.powf(0.75) * plastic_viscosity_pa_s.powf(0.25) / de.powf(1.25);
        }
        self
    }

    /// Laminar gradient at mean velocity `v` relative to still walls [m/s] → [Pa/m].
    #[inline]
    pub fn laminar_gradient(&self, v: f64) -> f64 {
        match (self.conduit, self.fluid.rheology) {
            (_, Rheology::Bingham { .. }) => {
                if v > 0.0 {
                    self.laminar_slope * v + self.yield_gradient_pa_per_m
                } else if v < 0.0 {
                    self.laminar_slope * v - self.yield_gradient_pa_per_m
                } else {
                    0.0
                }
            }
            (Conduit::Annulus { .. }, Rheology::PowerLaw { n, k_pa_sn }) => {
                power_law_annulus_laminar_gradient(v, self.gap_m, n, k_pa_sn)
            }
            (Conduit::Pipe { .. }, Rheology::PowerLaw { n, k_pa_sn }) => {
                power_law_pipe_laminar_gradient(v, self.gap_m, n, k_pa_sn)
            }
        }
    }

    /// Reynolds number at mean velocity `v` [m/s]: with the plastic viscosity for a Bingham
    /// plastic, with the effective viscosity that makes the Newtonian laminar law give the
    /// power-law laminar gradient for a power-law fluid (for a pipe this is the Metzner–Reed
    /// Reynolds number).
    #[inline]
    pub fn reynolds(&self, v: f64) -> f64 {
        let rho = self.fluid.density_kg_m3;
        match self.fluid.rheology {
            Rheology::Bingham { .. } => self.reynolds_factor * v.abs(),
            Rheology::PowerLaw { .. } => {
                let va = v.abs();
                if va == 0.0 {
                    return 0.0;
                }
                let mu_eff = self.effective_viscosity(va);
                reynolds_number(va, self.equivalent_diameter_m, rho, mu_eff)
            }
        }
    }

    /// Viscosity of the Newtonian fluid with this conduit's laminar gradient at speed `v` > 0.
    fn effective_viscosity(&self, v: f64) -> f64 {
        let g = self.laminar_gradient(v);
        let factor = match self.conduit {
            Conduit::Annulus { .. } => 48.0,
            Conduit::Pipe { .. } => 32.0,
        };
        g * self.gap_m * self.gap_m / (factor * v)
    }

    /// Turbulent gradient at mean velocity `v` [m/s] → [Pa/m]: Blasius with the plastic
    /// viscosity for a Bingham plastic, Dodge–Metzner for a power-law fluid.
    pub fn turbulent_gradient(&self, v: f64) -> f64 {
        let rho = self.fluid.density_kg_m3;
        match self.fluid.rheology {
            Rheology::Bingham { .. } => {
                // |v|^1.75 = |v|·√|v|·∜|v|
                let a = v.abs();
                let r = a.sqrt();
                self.turbulent_factor * a * r * r.sqrt() * v.signum()
            }
            Rheology::PowerLaw { n, .. } => {
                if v == 0.0 {
                    return 0.0;
                }
                let f = dodge_metzner_friction_factor(self.reynolds(v), n);
                2.0 * f * rho * v * v.abs() / self.equivalent_diameter_m
            }
        }
    }

    /// Regime at mean velocity `v` [m/s]: turbulent above the critical Reynolds number.
    #[inline]
    pub fn regime(&self, v: f64) -> Regime {
        if self.reynolds(v) > self.critical_reynolds {
            Regime::Turbulent
        } else {
            Regime::Laminar
        }
    }

    /// Gradient in a given regime [Pa/m]; in turbulent flow the larger of the turbulent and
    /// the laminar gradient, so the gradient never drops where the regime changes.
    #[inline]
    pub fn gradient_in(&self, regime: Regime, v: f64) -> f64 {
        let laminar = self.laminar_gradient(v);
        match regime {
            Regime::Laminar => laminar,
            Regime::Turbulent => {
                let turbulent = self.turbulent_gradient(v);
                if turbulent.abs() > laminar.abs() {
                    turbulent
                } else {
                    laminar
                }
            }
        }
    }

    /// The part of the gradient that does not vanish as the velocity goes to zero, the
    /// yield-stress term [Pa/m]: 6·τy/Δ in the annulus, (16/3)·τy/d in a pipe, 0 for a power
    /// law. The laminar gradient is this plus a term that grows from zero with the velocity.
    #[inline]
    pub fn yield_gradient(&self) -> f64 {
        self.yield_gradient_pa_per_m
    }

    /// Flow with the inner wall moving: `mean_velocity_up_m_s` mean mud velocity in the
    /// ground frame, positive up [m/s]; `pipe_speed_down_m_s` pipe speed, positive down [m/s].
    /// Effective velocity v_e = u + K_c·v_p (Burkhardt 1961, \[GL\] eq. 2.80); the regime is
    /// decided at the laminar K_c and, if turbulent, v_e is taken again with the turbulent K_c.
    #[inline]
    pub fn with_moving_wall(
        &self,
        mean_velocity_up_m_s: f64,
        pipe_speed_down_m_s: f64,
    ) -> FlowState {
        let v_lam = mean_velocity_up_m_s + self.clinging_laminar * pipe_speed_down_m_s;
        let reynolds = self.reynolds(v_lam);
        let regime = if reynolds > self.critical_reynolds {
            Regime::Turbulent
        } else {
            Regime::Laminar
        };
        let clinging = match regime {
            Regime::Laminar => self.clinging_laminar,
            Regime::Turbulent => self.clinging_turbulent,
        };
        let v = mean_velocity_up_m_s + clinging * pipe_speed_down_m_s;
        FlowState {
            clinging,
            effective_velocity_m_s: v,
            reynolds,
            regime,
            gradient_pa_per_m: self.gradient_in(regime, v),
        }
    }
}

/// Critical Reynolds number of `fluid` in a conduit of equivalent diameter `de` [m].
fn critical_reynolds(fluid: Fluid, de: f64) -> f64 {
    match fluid.rheology {
        Rheology::Bingham {
            plastic_viscosity_pa_s,
            yield_point_pa,
        } => critical_reynolds_hanks(hedstrom_number(
            fluid.density_kg_m3,
            yield_point_pa,
            de,
            plastic_viscosity_pa_s,
        )),
        Rheology::PowerLaw { n, .. } => power_law_critical_reynolds(n),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::units::{KG_M3_PER_PPG, M_PER_FT, M_PER_IN, PA_PER_PSI};

    /// psi/ft in Pa/m: 6894.757/0.3048 = 22 620.59
    const PA_M_PER_PSI_FT: f64 = PA_PER_PSI / M_PER_FT;
    /// lbf/100 ft² in Pa
    const PA_PER_YP: f64 = 0.478_803;

    #[test]
    fn bingham_annulus_against_the_field_unit_equation() {
        // ADE / Guo & Liu eq. 2.59: dp/dL [psi/ft] = PV·v/(1000·Δ²) + YP/(200·Δ)
        // PV = 30 cP, YP = 15 lbf/100 ft², v = 3 ft/s, D = 8.5 in, d = 5.5 in, Δ = 3 in:
        // 30·3/(1000·9) + 15/(200·3) = 0.010 000 + 0.025 000 = 0.035 000 psi/ft
        let field: f64 = 30.0 * 3.0 / (1000.0 * 9.0) + 15.0 / (200.0 * 3.0);
        assert!((field - 0.035).abs() < 1e-12);
        let si = bingham_annulus_laminar_gradient(
            3.0 * M_PER_FT,
            3.0 * M_PER_IN,
            0.030,
            15.0 * PA_PER_YP,
        );
        // SI: 48·0.030·0.9144/0.0762² + 6·7.18204/0.0762 = 226.77 + 565.51 = 792.28 Pa/m
        // = 0.035025 psi/ft; the field constants are rounded (997.5 → 1000, 199.9 → 200)
        assert!((si - 792.28).abs() < 0.01, "{si}");
        assert!(
            (si / PA_M_PER_PSI_FT - field).abs() / field < 0.003,
            "{}",
            si / PA_M_PER_PSI_FT
        );
    }

    #[test]
    fn bingham_pipe_against_the_field_unit_equation() {
        // Guo & Liu eq. 2.58: dp/dL [psi/ft] = PV·v/(1500·d²) + YP/(225·d)
        // PV 30 cP, YP 15, v = 5 ft/s, d = 4.778 in:
        // 30·5/(1500·22.829) + 15/(225·4.778) = 0.0043803 + 0.0139530 = 0.0183333 psi/ft
        let d: f64 = 4.778;
        let field = 30.0 * 5.0 / (1500.0 * d * d) + 15.0 / (225.0 * d);
        let si =
            bingham_pipe_laminar_gradient(5.0 * M_PER_FT, d * M_PER_IN, 0.030, 15.0 * PA_PER_YP);
        assert!((si / PA_M_PER_PSI_FT - field).abs() / field < 0.003);
    }

    #[test]
    fn turbulent_annulus_against_the_field_unit_equation() {
        // Guo & Liu eq. 2.61: dp/dL [psi/ft] = ρ^0.75·v^1.75·μp^0.25/(1396·Δ^1.25)
        // ρ = 12 lbm/gal, v = 10 ft/s, μp = 30 cP, Δ = 3 in:
        // 12^0.75 = 6.4474, 10^1.75 = 56.234, 30^0.25 = 2.3403, 3^1.25 = 3.9482
        // 6.4474·56.234·2.3403/(1396·3.9482) = 848.52/5511.7 = 0.153 95 psi/ft
        let field =
            12f64.powf(0.75) * 10f64.powf(1.75) * 30f64.powf(0.25) / (1396.0 * 3f64.powf(1.25));
        assert!((field - 0.15395).abs() < 1e-4, "{field}");
        let si = turbulent_gradient(
            10.0 * M_PER_FT,
            SLOT_EQUIVALENT_DIAMETER_FACTOR * 3.0 * M_PER_IN,
            12.0 * KG_M3_PER_PPG,
            0.030,
        );
        assert!(
            (si / PA_M_PER_PSI_FT - field).abs() / field < 0.005,
            "{}",
            si / PA_M_PER_PSI_FT
        );
    }

    #[test]
    fn turbulent_pipe_against_the_field_unit_equation() {
        // Guo & Liu eq. 2.60: ρ^0.75·v^1.75·μp^0.25/(1800·d^1.25), ρ = 12, v = 10, μp = 30,
        // d = 4.778 in: 4.778^1.25 = 7.0643, 848.52/(1800·7.0643) = 0.066 73 psi/ft
        let field =
            12f64.powf(0.75) * 10f64.powf(1.75) * 30f64.powf(0.25) / (1800.0 * 4.778f64.powf(1.25));
        let si = turbulent_gradient(
            10.0 * M_PER_FT,
            4.778 * M_PER_IN,
            12.0 * KG_M3_PER_PPG,
            0.030,
        );
        assert!((si / PA_M_PER_PSI_FT - field).abs() / field < 0.005);
    }

    #[test]
    fn annulus_reynolds_and_hedstrom_against_the_field_unit_forms() {
        // ADE: N_Re = 757·ρ·v·Δ/μp, N_He = 24 700·ρ·τy·Δ²/μp² (ρ lbm/gal, v ft/s, Δ in, μp cP)
        // ρ = 12, v = 3, Δ = 3, μp = 30: 757·12·3·3/30 = 2725.2; τy = 15: 24700·12·15·9/900 = 44 460
        let de = SLOT_EQUIVALENT_DIAMETER_FACTOR * 3.0 * M_PER_IN;
        let re = reynolds_number(3.0 * M_PER_FT, de, 12.0 * KG_M3_PER_PPG, 0.030);
        assert!((re - 2725.2).abs() / 2725.2 < 0.002, "{re}");
        let he = hedstrom_number(12.0 * KG_M3_PER_PPG, 15.0 * PA_PER_YP, de, 0.030);
        assert!((he - 44_460.0).abs() / 44_460.0 < 0.002, "{he}");
    }

    #[test]
    fn hanks_criterion() {
        // Newtonian limit: He → 0 gives Re_c → 16800/8 = 2100
        assert!((critical_reynolds_hanks(1e-6) - 2100.0).abs() < 0.01);
        assert_eq!(critical_reynolds_hanks(0.0), 2100.0);
        // x_c = 0.5 (see the doc example): He = 67 200 → Re_c = 5950
        assert!((critical_reynolds_hanks(67_200.0) - 5950.0).abs() < 0.01);
        // x_c = 0.2: He = 16800·0.2/0.512 = 6562.5, Re_c = 6562.5/1.6·(1 − 0.26667 + 0.000533)
        // = 4101.56·0.733867 = 3010.0
        assert!((critical_reynolds_hanks(6562.5) - 3010.0).abs() < 0.1);
    }

    #[test]
    fn clinging_constant_against_burkhardt_and_the_slot_limit() {
        // Guo & Liu eq. 2.81 fit of Burkhardt's laminar chart: K = 0.275·α + 0.25
        for alpha in [0.4, 0.5, 0.6, 0.647, 0.7, 0.8, 0.9] {
            let k = clinging_constant_laminar(alpha);
            let chart = 0.275 * alpha + 0.25;
            assert!((k - chart).abs() < 0.02, "α = {alpha}: {k} vs {chart}");
        }
        // A typical ratio, 5.5 in in 8.5 in (chart 0.4279): α = 11/17, the closed form in
        // exact terms 1/(2·ln(17/11)) − 121/168, evaluated to 40 digits (mpmath) as
        // 0.428 347 348 401 441 54. The f64 evaluation is one logarithm, two divisions and a
        // subtraction of terms below 1.2, each rounded to half an ulp (≤ 1.3e-16): 1e-15
        // holds it with room.
        let k = clinging_constant_laminar(5.5 / 8.5);
        assert!((k - 0.428_347_348_401_441_5).abs() < 1e-15, "{k}");
        // α → 1, the slot: with x = 1 − α the closed form expands as
        // 1/2 − x/6 − x²/12 − 2x³/45 − x⁴/40 − … (the series of −1/(2·ln(1 − x)) −
        // (1 − x)²/(1 − (1 − x)²)), so at x = 1e-4 it is 0.499 983 332 499 955 56 with a
        // truncation below 3e-18. The f64 form cancels two terms of 1/(2x) = 5000: α² rounds
        // to ±1.1e-16, which moves α²/(1 − α²) by up to 1.1e-16/(2x)² = 2.8e-9; the rest (the
        // logarithm's half ulp on 5000, 1 − α² exact by Sterbenz) is below 1e-12: 3e-9.
        let x: f64 = 1e-4;
        let series = 0.5 - x / 6.0 - x * x / 12.0 - 2.0 * x.powi(3) / 45.0;
        let k = clinging_constant_laminar(1.0 - x);
        assert!((k - series).abs() < 3e-9, "{k} against {series}");
        // turbulent fit, eq. 2.82: 0.1·0.647 + 0.41 = 0.4747
        assert!((clinging_constant_turbulent(0.647) - 0.4747).abs() < 1e-4);
    }

    #[test]
    fn power_law_reduces_to_newtonian_at_n_one() {
        // n = 1, K = μ: (4μ/Δ)·(3·4·v/Δ) = 48·μ·v/Δ², and (4μ/d)·(4·2·v/d) = 32·μ·v/d²
        let (v, gap, mu) = (0.8, 0.05, 0.02);
        let slot = power_law_annulus_laminar_gradient(v, gap, 1.0, mu);
        assert!((slot - 48.0 * mu * v / (gap * gap)).abs() < 1e-9);
        let pipe = power_law_pipe_laminar_gradient(v, gap, 1.0, mu);
        assert!((pipe - 32.0 * mu * v / (gap * gap)).abs() < 1e-9);
        // Dodge–Metzner at n = 1 is von Kármán–Nikuradse: at Re = 1e5, f = 0.004 50
        // (1/√f = 4·log10(1e5·√f) − 0.4: √f = 0.06708 → 4·log10(6708) − 0.4 = 14.907 = 1/0.06708)
        let f = dodge_metzner_friction_factor(1e5, 1.0);
        assert!((f - 0.0045).abs() < 0.00002, "{f}");
    }

    #[test]
    fn power_law_annulus_against_the_field_unit_equation() {
        // ADE field units: dp/dL [psi/ft] = K·v^n·((2 + 1/n)/0.0208)^n/(144 000·Δ^(1+n)),
        // K in eq. cP (1 eq. cP = 0.001 Pa·sⁿ). n = 0.7, K = 500 eq. cP, v = 3 ft/s, Δ = 3 in:
        // 3^0.7 = 2.1577; (3.4286/0.0208)^0.7 = 164.84^0.7 = 35.640; 3^1.7 = 6.4730
        // 500·2.1577·35.640/(144000·6.4730) = 38 449/932 110 = 0.041 25 psi/ft
        let n: f64 = 0.7;
        let field = 500.0 * 3f64.powf(n) * ((2.0 + 1.0 / n) / 0.0208).powf(n)
            / (144_000.0 * 3f64.powf(1.0 + n));
        assert!((field - 0.04125).abs() < 1e-4, "{field}");
        let si = power_law_annulus_laminar_gradient(3.0 * M_PER_FT, 3.0 * M_PER_IN, n, 0.5);
        assert!(
            (si / PA_M_PER_PSI_FT - field).abs() / field < 0.01,
            "{}",
            si / PA_M_PER_PSI_FT
        );
    }

    #[test]
    fn reynolds_switch() {
        let fluid = Fluid {
            density_kg_m3: 1400.0,
            rheology: Rheology::Bingham {
                plastic_viscosity_pa_s: 0.030,
                yield_point_pa: 7.182,
            },
        };
        let law = FlowLaw::annulus(fluid, 8.5 * M_PER_IN, 5.5 * M_PER_IN);
        // d_e = 0.8165·0.0762 = 0.062217 m; He = 1400·7.182·0.062217²/0.03² = 43 247
        let he = 1400.0 * 7.182 * 0.062217f64.powi(2) / 0.03f64.powi(2);
        assert!((he - 43_247.0).abs() < 5.0, "{he}");
        let re_c = critical_reynolds_hanks(he);
        assert!((law.critical_reynolds - re_c).abs() < 1e-4 * re_c);
        // the speed at which Re = Re_c: v_c = Re_c·μp/(ρ·d_e)
        let v_c = re_c * 0.030 / (1400.0 * 0.062217);
        assert_eq!(law.regime(0.99 * v_c), Regime::Laminar);
        assert_eq!(law.regime(1.01 * v_c), Regime::Turbulent);
        // at 3·v_c the turbulent law governs and matches Blasius with μp
        let v = 3.0 * v_c;
        let g = law.gradient_in(law.regime(v), v);
        let blasius = 0.1582 * 1400f64.powf(0.75) * v.powf(1.75) * 0.03f64.powf(0.25)
            / 0.062217f64.powf(1.25);
        assert!((g - blasius).abs() / blasius < 1e-4, "{g} vs {blasius}");
        // below v_c the laminar slot law: 48·μp·v/Δ² + 6·τy/Δ
        let v = 0.5 * v_c;
        let lam = 48.0 * 0.03 * v / 0.0762f64.powi(2) + 6.0 * 7.182 / 0.0762;
        assert!((law.gradient_in(law.regime(v), v) - lam).abs() < 1e-6);
    }

    #[test]
    fn flow_law_factors_match_the_equations() {
        // the precomputed slope, offset and factors give the documented functions' values
        let fluid = Fluid {
            density_kg_m3: 1400.0,
            rheology: Rheology::Bingham {
                plastic_viscosity_pa_s: 0.030,
                yield_point_pa: 7.182,
            },
        };
        let annulus = FlowLaw::annulus(fluid, 0.2159, 0.1397);
        let pipe = FlowLaw::pipe(fluid, 0.1214);
        for v in [-2.0, -0.3, 0.01, 0.7, 4.0] {
            let a = bingham_annulus_laminar_gradient(v, 0.0762, 0.030, 7.182);
            assert!((annulus.laminar_gradient(v) - a).abs() < 1e-9 * a.abs());
            let p = bingham_pipe_laminar_gradient(v, 0.1214, 0.030, 7.182);
            assert!((pipe.laminar_gradient(v) - p).abs() < 1e-9 * p.abs());
            let de = SLOT_EQUIVALENT_DIAMETER_FACTOR * 0.0762;
            let t = turbulent_gradient(v, de, 1400.0, 0.030);
            assert!((annulus.turbulent_gradient(v) - t).abs() < 1e-9 * t.abs());
            let re = reynolds_number(v, de, 1400.0, 0.030);
            assert!((annulus.reynolds(v) - re).abs() < 1e-9 * re);
        }
        assert_eq!(annulus.laminar_gradient(0.0), 0.0);
    }

    #[test]
    fn gradients_are_odd() {
        let fluid = Fluid {
            density_kg_m3: 1400.0,
            rheology: Rheology::PowerLaw {
                n: 0.6,
                k_pa_sn: 0.8,
            },
        };
        for law in [
            FlowLaw::annulus(fluid, 0.2159, 0.1397),
            FlowLaw::pipe(fluid, 0.12),
        ] {
            for v in [0.01, 0.5, 3.0, 20.0] {
                let r = law.regime(v);
                assert_eq!(law.gradient_in(r, -v), -law.gradient_in(r, v));
                assert!(law.gradient_in(r, v) > 0.0);
            }
        }
    }
}
