//! Time stepping of the lumped string: symplectic (semi-implicit) Euler, i.e. leapfrog with
//! the velocities at half steps, with the damping and the wall friction applied implicitly
//! in the velocity update.
//!
//! ```text
//! v* = (vₙ + Δt·F(uₙ)/m) / (1 + Δt·c)        elastic force explicit, damping implicit
//! vₙ₊₁ = friction(v*)                          Karnopp stick / implicit slide (friction.rs)
//! uₙ₊₁ = uₙ + Δt·vₙ₊₁
//! ```
//!
//! and the same for the rotations. Axial displacement u is positive down the hole (along
//! measured depth), so the top follows u_top = −Y(t). Displacements are measured from the
//! frictionless static equilibrium of the hanging string, so gravity and the static tension
//! drop out of the (linear) equations. Without friction and damping the scheme conserves
//! exactly (to round-off) the discrete energy
//! Eₙ = ½·Σ m·vₙ·vₙ₊₁ + ½·Σ k·(Δuₙ)² (+ the torsional terms), where vₙ is the velocity that
//! led to uₙ; its ordinary energy ½·Σ m·v² + ½·Σ k·Δu² differs from it by O((ω·Δt)²) and
//! oscillates without drift. Stable for Δt < 2/ω_max ([`LumpedString::stability_limit`]).

use super::friction::{contact_update, FrictionLaw, NodeMasses};
use super::lumped::LumpedString;

/// State and coefficients of one simulation.
#[derive(Clone, Debug)]
pub struct Integrator<'a> {
    pub model: &'a LumpedString,
    pub law: FrictionLaw,
    /// [s]
    pub dt: f64,
    /// mass-proportional axial damping rate c = 2·ζ·ω₁ [1/s]
    pub axial_damping: f64,
    /// torsional damping rate [1/s]
    pub torsional_damping: f64,
    /// axial displacement of each free node, positive down [m]
    pub u: Vec<f64>,
    /// [m/s]
    pub v: Vec<f64>,
    /// rotation [rad]
    pub phi: Vec<f64>,
    /// [rad/s]
    pub omega: Vec<f64>,
    /// Karnopp stick state of each node after the last step
    pub stuck: Vec<bool>,
    /// external axial force on each node [N] (tests: pulses, rigid-body loads)
    pub external_force: Option<Vec<f64>>,
    /// spring force of the top spring at the start of the last step (tension positive) [N]
    pub top_tension: f64,
    /// torque of the top spring at the start of the last step [N·m]
    pub top_torque: f64,
    masses: Vec<NodeMasses>,
    /// Δt/m and Δt/I, cached for `step_dt`
    step_per_mass: Vec<f64>,
    step_per_inertia: Vec<f64>,
    step_dt: f64,
}

impl<'a> Integrator<'a> {
    /// At rest in the reference state.
    pub fn new(
        model: &'a LumpedString,
        law: FrictionLaw,
        dt: f64,
        axial_damping: f64,
        torsional_damping: f64,
    ) -> Self {
        let n = model.len();
        let masses = (0..n)
            .map(|i| {
                NodeMasses::new(
                    model.mass[i],
                    if model.contact_radius[i] > 0.0 {
                        model.inertia[i] / model.contact_radius[i].powi(2)
                    } else {
                        0.0
                    },
                )
            })
            .collect();
        Integrator {
            model,
            law,
            dt,
            axial_damping,
            torsional_damping,
            u: vec![0.0; n],
            v: vec![0.0; n],
            phi: vec![0.0; n],
            omega: vec![0.0; n],
            stuck: vec![false; n],
            external_force: None,
            top_tension: 0.0,
            top_torque: 0.0,
            masses,
            step_per_mass: Vec::new(),
            step_per_inertia: Vec::new(),
            step_dt: f64::NAN,
        }
    }

    /// One step from tₙ to tₙ₊₁ with the top at `top_u` [m] and `top_phi` [rad] at tₙ.
    /// Returns the discrete energy Eₙ (module docs) when `track_energy`, else 0.
    pub fn step(&mut self, top_u: f64, top_phi: f64, track_energy: bool) -> f64 {
        let m = self.model;
        let n = m.len();
        let dt = self.dt;
        let damp_a = 1.0 / (1.0 + dt * self.axial_damping);
        let damp_t = 1.0 / (1.0 + dt * self.torsional_damping);
        let mut energy = 0.0;
        let coulomb = self.law.is_coulomb();
        if self.step_per_mass.len() != n || self.step_dt != dt {
            self.step_per_mass = m.mass.iter().map(|x| dt / x).collect();
            self.step_per_inertia = m.inertia.iter().map(|x| dt / x).collect();
            self.step_dt = dt;
        }
        // spring above node i at tₙ: tension k·(uᵢ − u_above), torque kt·(φ_above − φᵢ)
        let mut tension_above = m.axial_stiffness[0] * (self.u[0] - top_u);
        let mut torque_above = m.torsional_stiffness[0] * (top_phi - self.phi[0]);
        self.top_tension = tension_above;
        self.top_torque = torque_above;
        if track_energy {
            energy += 0.5 * tension_above * tension_above / m.axial_stiffness[0]
                + 0.5 * torque_above * torque_above / m.torsional_stiffness[0];
        }
        for i in 0..n {
            let (tension_below, torque_below) = if i + 1 < n {
                (
                    m.axial_stiffness[i + 1] * (self.u[i + 1] - self.u[i]),
                    m.torsional_stiffness[i + 1] * (self.phi[i] - self.phi[i + 1]),
                )
            } else {
                (0.0, 0.0)
            };
            let mut force = tension_below - tension_above;
            if let Some(f) = &self.external_force {
                force += f[i];
            }
            let torque = torque_above - torque_below;
            let mut v_new = (self.v[i] + force * self.step_per_mass[i]) * damp_a;
            let mut w_new = (self.omega[i] + torque * self.step_per_inertia[i]) * damp_t;
            let normal = m.normal_force[i];
            let mut stuck = false;
            if normal > 0.0 {
                let r = m.contact_radius[i];
                let previous_speed = if coulomb {
                    0.0
                } else {
                    (self.v[i] * self.v[i] + (self.omega[i] * r).powi(2)).sqrt()
                };
                let c = contact_update(
                    &self.law,
                    v_new,
                    w_new * r,
                    &self.masses[i],
                    normal,
                    previous_speed,
                    dt,
                );
                v_new = c.axial_velocity;
                w_new = if r > 0.0 {
                    c.tangential_velocity / r
                } else {
                    w_new
                };
                stuck = c.stuck;
            }
            if track_energy {
                energy += 0.5 * m.mass[i] * self.v[i] * v_new
                    + 0.5 * m.inertia[i] * self.omega[i] * w_new;
                if i + 1 < n {
                    energy += 0.5 * tension_below * tension_below / m.axial_stiffness[i + 1]
                        + 0.5 * torque_below * torque_below / m.torsional_stiffness[i + 1];
                }
            }
            self.v[i] = v_new;
            self.omega[i] = w_new;
            self.stuck[i] = stuck;
            self.u[i] += dt * v_new;
            self.phi[i] += dt * w_new;
            tension_above = tension_below;
            torque_above = torque_below;
        }
        energy
    }

    /// Ordinary mechanical energy ½·Σ m·v² + ½·Σ I·ω² + spring energy [J] with the top at
    /// `top_u`, `top_phi`.
    pub fn energy(&self, top_u: f64, top_phi: f64) -> f64 {
        let m = self.model;
        let mut e = 0.0;
        for i in 0..m.len() {
            let (above_u, above_phi) = if i == 0 {
                (top_u, top_phi)
            } else {
                (self.u[i - 1], self.phi[i - 1])
            };
            e += 0.5 * m.mass[i] * self.v[i].powi(2) + 0.5 * m.inertia[i] * self.omega[i].powi(2);
            e += 0.5 * m.axial_stiffness[i] * (self.u[i] - above_u).powi(2)
                + 0.5 * m.torsional_stiffness[i] * (self.phi[i] - above_phi).powi(2);
        }
        e
    }
}
