//! Time stepping of the lumped string: symplectic (semi-implicit) Euler, i.e. leapfrog with
//! the velocities at half steps, the elastic forces explicit and the damping and the wall
//! friction implicit at the end of the step, as an impulse per node. The friction is the
//! velocity-level (Moreau–Jean) time stepping of Coulomb friction: the wall's impulse over a
//! step is the one that satisfies the friction law at the end velocity, stick included
//! (Moreau 1988, "Unilateral contact and dry friction in finite freedom dynamics", CISM
//! Courses 302; Jean 1999, "The non-smooth contact dynamics method", Comput. Methods Appl.
//! Mech. Engrg. 177:235–257; Acary & Brogliato 2008, *Numerical Methods for Nonsmooth
//! Dynamical Systems*, Springer LNACM 35, ch. 10). With the elastic forces explicit the
//! contact problem of a step decouples into one small problem per node (its Delassus
//! operator is the diagonal mass), which [`super::friction`] solves exactly.
//!
//! ```text
//! vₑ = vₙ + Δt·F(uₙ)/m                             elastic force explicit
//! m·(vₙ₊₁ − vₑ) = Δt·f_ext − Δt·c·m·vₙ₊₁ + P       damping at the end velocity, P the wall's impulse
//! uₙ₊₁ = uₙ + Δt·vₙ₊₁
//! ```
//!
//! so with m̃ = m·(1 + c·Δt) and the trial velocity v* = (m·vₑ + Δt·f_ext)/m̃ the node
//! solves m̃·(vₙ₊₁ − v*) = P with P in the friction cone of radius μ·N·Δt: it sticks
//! (vₙ₊₁ = 0) when |m̃·v*| ≤ μ_s·N·Δt, so a node breaks loose at exactly μ_s·N; the same for
//! the rotations with Ĩ = I·(1 + c_t·Δt), the axial and tangential impulses sharing one
//! cone (friction.rs). Axial displacement u is positive down the hole (along measured
//! depth), so the top follows u_top = −Y(t). Displacements are measured from the
//! frictionless static equilibrium of the hanging string, so gravity and the static tension
//! drop out of the (linear) equations, and every energy below is that of the motion about
//! the static equilibrium.
//!
//! The rotation is prescribed at the top (the slips' node, above the first free node) or,
//! for a downhole drive ([`Integrator::set_drive`]), at a node d: the nodes above it are
//! held torsionally (φ = ω = 0), node d turns at the prescribed angle, and the elements
//! from the top to d carry no twist (the drive's housing hangs on the held string, which
//! takes its reaction torque to the slips).
//!
//! # Energy ledger
//!
//! The stored energy of the scheme at tₙ is
//!
//! ```text
//! Eₙ = ½·Σ m·vₙ·vₑ,ₙ + ½·Σ k·(Δuₙ)²  (+ the torsional terms of the torsionally free nodes)
//! ```
//!
//! with vₙ the velocity that led to uₙ and vₑ,ₙ = vₙ + Δt·F(uₙ)/m. For a quadratic spring
//! energy V the scheme satisfies exactly (to round-off; the proof multiplies the velocity
//! update by ½(vₙ + vₙ₊₁) and uses V(xₙ₊₁) − V(xₙ) = ½·Δx·(∇Vₙ + ∇Vₙ₊₁))
//!
//! ```text
//! Eₙ₊₁ − Eₙ = W_top,n→n+1 + Δt·G·½(vₙ + vₙ₊₁)
//! W_top     = −½(Tₙ + Tₙ₊₁)·(u_top,n+1 − u_top,n) + ½(Qₙ + Qₙ₊₁)·(φ_top,n+1 − φ_top,n)
//! ```
//!
//! where T is the tension of the top spring, Q the torque of the spring below the
//! prescribed rotation, and G = m·(vₙ₊₁ − vₑ)/Δt the non-elastic force of the step
//! (external, damping −c·m·vₙ₊₁ and friction P/Δt), whose work is taken with the step's mean
//! velocity. [`EnergyLedger`] sums these terms: the work of the prescribed top (heave and
//! drive), the work of the external forces, and the losses to damping and friction, so that
//! Eₙ − E₀ = heave + rotary + external − damping − friction. Without friction and damping
//! the scheme thus conserves Eₙ; the ordinary energy ½·Σ m·v² + ½·Σ k·Δu² differs from it
//! by O((ω·Δt)²) and oscillates without drift.
//!
//! Eₙ is bounded below by the ordinary energy: with r = Δt/Δt_lim
//! ([`LumpedString::stability_limit`], the Gershgorin bound 2/√λ_G),
//! Eₙ ≥ ½·Σ m·v̄² + (1 − r²)·V ≥ 0 for every state (v̄ the mean of vₙ and vₑ,ₙ; Cauchy–Schwarz
//! over each node's springs gives |F|²_{M⁻¹} ≤ 2·λ_G·V). So for r < 1 the motion cannot grow
//! unless the top or a loss term supplies the energy, which is what the simulator checks.
//! Stable for Δt < 2/ω_max.
//!
//! # The inner loop
//!
//! A step is two passes over structure-of-arrays data: the spring forces of every element
//! from the positions at tₙ (a loop without branches), then the node update, whose only
//! branch is the contact's (free nodes take none; a stuck node leaves after the stick
//! test). The per-node constants (Δt/m, Δt/I, m̃, Ĩ/r², the friction impulses) are computed
//! once per time step length.

use super::friction::{
    contact_update, prescribed_contact_update, CoulombNode, FrictionLaw, NodeMasses,
};
use super::kernels::{free_nodes, spring_loads, track_peaks, FreeNodes};
use super::lumped::LumpedString;

/// Energy that crossed the string's boundary or left it, summed over the steps taken (module
/// docs). All [J]; the work terms are positive when done on the string, the losses positive
/// when dissipated.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EnergyLedger {
    /// work of the prescribed top's axial motion (the heave, through the slips)
    pub heave_work: f64,
    /// work of the prescribed rotation (the top drive, or a downhole drive)
    pub rotary_work: f64,
    /// work of [`Integrator::external_force`]
    pub external_work: f64,
    /// energy taken by the mass-proportional damping
    pub damping_loss: f64,
    /// energy taken by the wall friction
    pub friction_loss: f64,
}

impl EnergyLedger {
    /// Net energy put into the string: work in minus losses [J].
    pub fn net_input(&self) -> f64 {
        self.heave_work + self.rotary_work + self.external_work
            - self.damping_loss
            - self.friction_loss
    }

    /// Sum of the magnitudes of every term [J]: the energy throughput that round-off errors
    /// scale with.
    pub fn throughput(&self) -> f64 {
        self.heave_work.abs()
            + self.rotary_work.abs()
            + self.external_work.abs()
            + self.damping_loss.abs()
            + self.friction_loss.abs()
    }
}

/// Top position and spring loads at the start of a step, for the work of the next.
#[derive(Clone, Copy, Debug)]
struct TopState {
    u: f64,
    phi: f64,
    tension: f64,
    torque: f64,
}

/// The largest |torque| over the steps tracked [N·m].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PeakTorque {
    /// of each element (element i above free node i): its spring's torque
    pub elements: Vec<f64>,
    /// at each free node: the mean of the torques of the elements above and below it, the
    /// second-order estimate of the torque at the node's depth (a section's top connection)
    pub nodes: Vec<f64>,
}

/// The nodes' constants for one time step length, damping and friction law, as one array
/// per quantity (module docs), and what they were computed for.
#[derive(Clone, Debug, Default)]
pub(super) struct Coefficients {
    pub(super) dt: f64,
    pub(super) axial_damping: f64,
    pub(super) torsional_damping: f64,
    pub(super) law: Option<FrictionLaw>,
    /// Δt/m, Δt/I
    pub(super) step_per_mass: Vec<f64>,
    pub(super) step_per_inertia: Vec<f64>,
    /// c·Δt·m, c_t·Δt·I: the damping impulse per end velocity
    pub(super) damping_mass: Vec<f64>,
    pub(super) damping_inertia: Vec<f64>,
    /// m̃ = m·(1 + c·Δt) and Ĩ = I·(1 + c_t·Δt): the masses of the contact problem
    pub(super) contact_mass: Vec<f64>,
    pub(super) contact_inertia: Vec<f64>,
    /// Ĩ/r², the tangential mass at the contact radius (0 without a radius)
    pub(super) tangential_mass: Vec<f64>,
    /// wall contact radius [m] and 1/r (0 without a radius)
    pub(super) radius: Vec<f64>,
    pub(super) inverse_radius: Vec<f64>,
    /// wall contact force [N]
    pub(super) normal: Vec<f64>,
    /// whether the node touches the wall, and the same as 1.0 or 0.0
    pub(super) contact: Vec<bool>,
    pub(super) contact_flag: Vec<f64>,
    /// the Coulomb impulses of each node (μ_k, [`CoulombNode`])
    pub(super) coulomb: Vec<CoulombNode>,
    /// (μ·N·Δt)² and μ·N·Δt/m̃, μ·N·Δt/(Ĩ/r²) of the Coulomb law, one array each
    pub(super) static_impulse2: Vec<f64>,
    pub(super) eps_axial: Vec<f64>,
    pub(super) eps_tangential: Vec<f64>,
}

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
    /// speed of the prescribed rotation during the next step [rad/s]: the tangential
    /// velocity of a downhole drive node's contact (unused when the top is driven)
    pub drive_speed: f64,
    /// spring force of the top spring at the start of the last step (tension positive) [N]
    pub top_tension: f64,
    /// torque the prescribed rotation delivered at the start of the last step [N·m]: the
    /// top spring's with the top driven; with a downhole drive the torque of the element
    /// below the drive plus the drive node's wall friction, which the held string above
    /// carries to the slips
    pub top_torque: f64,
    /// axial spring energy ½·Σ k·Δu² at the start of the last step that tracked energy [J]
    pub axial_strain_energy: f64,
    /// work and losses of the steps before the last one, plus the top's work up to the
    /// start of the last step: with the energy the last step returned, Eₙ − E₀ =
    /// `ledger.net_input()` (module docs)
    pub ledger: EnergyLedger,
    /// the last step's own damping, friction and external work, booked at the next step
    pending: EnergyLedger,
    last_top: Option<TopState>,
    /// the torsionally prescribed node of a downhole drive (`None`: the top)
    drive: Option<usize>,
    /// largest |torque| of each element and at each node since [`Integrator::track_torque`]
    /// was switched on [N·m]; `None` while not tracking
    peak_torque: Option<PeakTorque>,
    coefficients: Coefficients,
    /// spring tension and torque of each element at the start of the step, and a zero
    /// below the bit
    tension: Vec<f64>,
    torque: Vec<f64>,
    /// the step's trial velocities v*, ω* and end velocities of each node
    trial_v: Vec<f64>,
    trial_w: Vec<f64>,
    new_v: Vec<f64>,
    new_w: Vec<f64>,
    /// the branch-free pass's verdict per node: 0 free or sliding, 1 stuck, 2 to refine
    flags: Vec<f64>,
    /// each node's friction and damping term of the step
    friction_terms: Vec<f64>,
    damping_terms: Vec<f64>,
}

impl<'a> Integrator<'a> {
    /// At rest in the reference state, driven at the top.
    pub fn new(
        model: &'a LumpedString,
        law: FrictionLaw,
        dt: f64,
        axial_damping: f64,
        torsional_damping: f64,
    ) -> Self {
        let n = model.len();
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
            drive_speed: 0.0,
            top_tension: 0.0,
            top_torque: 0.0,
            axial_strain_energy: 0.0,
            ledger: EnergyLedger::default(),
            pending: EnergyLedger::default(),
            last_top: None,
            drive: None,
            peak_torque: None,
            coefficients: Coefficients {
                dt: f64::NAN,
                ..Coefficients::default()
            },
            tension: vec![0.0; n + 1],
            torque: vec![0.0; n + 1],
            trial_v: vec![0.0; n],
            trial_w: vec![0.0; n],
            new_v: vec![0.0; n],
            new_w: vec![0.0; n],
            flags: vec![0.0; n],
            friction_terms: vec![0.0; n],
            damping_terms: vec![0.0; n],
        }
    }

    /// Apply the prescribed rotation at free node `node` (a downhole drive) instead of the
    /// top: the nodes above it are held torsionally, and their rotation is set to zero.
    /// `None` drives the top again. Call before the first step.
    pub fn set_drive(&mut self, node: Option<usize>) {
        let node = node.filter(|&d| d < self.model.len());
        self.drive = node;
        if let Some(d) = node {
            for i in 0..d {
                self.phi[i] = 0.0;
                self.omega[i] = 0.0;
            }
        }
    }

    /// The torsionally prescribed node of a downhole drive, if any.
    pub fn drive(&self) -> Option<usize> {
        self.drive
    }

    /// Start (`true`) or stop keeping the largest |torque| of each element, every step.
    pub fn track_torque(&mut self, on: bool) {
        if on {
            if self.peak_torque.is_none() {
                let n = self.model.len();
                self.peak_torque = Some(PeakTorque {
                    elements: vec![0.0; n],
                    nodes: vec![0.0; n],
                });
            }
        } else {
            self.peak_torque = None;
        }
    }

    /// The largest |torque| of each element and at each node over the steps tracked; the
    /// held elements and nodes above a downhole drive carry its reaction torque.
    pub fn peak_torque(&self) -> Option<&PeakTorque> {
        self.peak_torque.as_ref()
    }

    /// First torsionally free node.
    fn torsion_start(&self) -> usize {
        self.drive.map_or(0, |d| d + 1)
    }

    fn prepare(&mut self) {
        let c = &self.coefficients;
        if c.dt == self.dt
            && c.axial_damping == self.axial_damping
            && c.torsional_damping == self.torsional_damping
            && c.law == Some(self.law)
            && c.step_per_mass.len() == self.model.len()
        {
            return;
        }
        let m = self.model;
        let n = m.len();
        let dt = self.dt;
        let (ca, ct) = (self.axial_damping, self.torsional_damping);
        let mut c = Coefficients {
            dt,
            axial_damping: ca,
            torsional_damping: ct,
            law: Some(self.law),
            ..Coefficients::default()
        };
        for i in 0..n {
            let r = m.contact_radius[i];
            let contact_mass = m.mass[i] * (1.0 + ca * dt);
            let contact_inertia = m.inertia[i] * (1.0 + ct * dt);
            let tangential_mass = if r > 0.0 {
                contact_inertia / (r * r)
            } else {
                0.0
            };
            let coulomb = CoulombNode::new(
                self.law.kinetic_friction,
                m.normal_force[i],
                NodeMasses::new(contact_mass, tangential_mass),
                dt,
            );
            c.step_per_mass.push(dt / m.mass[i]);
            c.step_per_inertia.push(dt / m.inertia[i]);
            c.damping_mass.push(ca * dt * m.mass[i]);
            c.damping_inertia.push(ct * dt * m.inertia[i]);
            c.contact_mass.push(contact_mass);
            c.contact_inertia.push(contact_inertia);
            c.tangential_mass.push(tangential_mass);
            c.radius.push(r);
            c.inverse_radius.push(if r > 0.0 { 1.0 / r } else { 0.0 });
            c.normal.push(m.normal_force[i]);
            c.contact.push(m.normal_force[i] > 0.0);
            c.contact_flag
                .push(if m.normal_force[i] > 0.0 { 1.0 } else { 0.0 });
            c.static_impulse2.push(coulomb.static_impulse2);
            c.eps_axial.push(coulomb.eps_axial);
            c.eps_tangential.push(coulomb.eps_tangential);
            c.coulomb.push(coulomb);
        }
        self.coefficients = c;
        for scratch in [
            &mut self.trial_v,
            &mut self.trial_w,
            &mut self.new_v,
            &mut self.new_w,
        ] {
            scratch.resize(n, 0.0);
        }
        self.flags.resize(n, 0.0);
        self.friction_terms.resize(n, 0.0);
        self.damping_terms.resize(n, 0.0);
    }

    /// One step from tₙ to tₙ₊₁ with the top at `top_u` [m] and the prescribed rotation
    /// (of the top, or of the drive node) at `top_phi` [rad] at tₙ. Returns the stored
    /// energy Eₙ [J] (module docs) when `track_energy`, else 0. The ledger is kept on every
    /// step.
    pub fn step(&mut self, top_u: f64, top_phi: f64, track_energy: bool) -> f64 {
        self.prepare();
        let m = self.model;
        let n = m.len();
        let dt = self.dt;
        let damp_a = 1.0 / (1.0 + dt * self.axial_damping);
        let damp_t = 1.0 / (1.0 + dt * self.torsional_damping);
        let coulomb = self.law.is_coulomb();
        let start = self.torsion_start();
        if let Some(d) = self.drive {
            self.phi[d] = top_phi;
            self.omega[d] = self.drive_speed;
        }
        // pass 1: the spring loads at tₙ, tension k·(uᵢ − u_above), torque kt·(φ_above − φᵢ)
        // (the prescribed angle above the first free node: the top's, or the drive node's)
        spring_loads(&m.axial_stiffness, &self.u, top_u, 1.0, &mut self.tension);
        for t in self.torque[..start].iter_mut() {
            *t = 0.0;
        }
        spring_loads(
            &m.torsional_stiffness[start..],
            &self.phi[start..],
            top_phi,
            -1.0,
            &mut self.torque[start..],
        );
        let tension_top = self.tension[0];
        let torque_top = if start < n { self.torque[start] } else { 0.0 };
        // the top's work from the last step's start to this one (trapezoid, module docs) and
        // the last step's own terms
        if let Some(last) = self.last_top {
            self.ledger.heave_work -= 0.5 * (last.tension + tension_top) * (top_u - last.u);
            self.ledger.rotary_work += 0.5 * (last.torque + torque_top) * (top_phi - last.phi);
        }
        self.last_top = Some(TopState {
            u: top_u,
            phi: top_phi,
            tension: tension_top,
            torque: torque_top,
        });
        self.ledger.external_work += self.pending.external_work;
        self.ledger.damping_loss += self.pending.damping_loss;
        self.ledger.friction_loss += self.pending.friction_loss;
        // this step's terms, each summed as impulse·(vₙ + vₙ₊₁) and halved at the end
        let (mut external, mut damping, mut friction) = (0.0, 0.0, 0.0);
        let mut kinetic = 0.0;
        let mut strain = 0.0;
        if track_energy {
            for i in 0..n {
                let stretch = self.tension[i] / m.axial_stiffness[i];
                strain += self.tension[i] * stretch;
            }
            self.axial_strain_energy = 0.5 * strain;
            for i in start..n {
                let twist = self.torque[i] / m.torsional_stiffness[i];
                strain += self.torque[i] * twist;
            }
        }
        let c = &self.coefficients;
        let external_force = self.external_force.as_deref();
        let (tension, torque) = (&self.tension[..n + 1], &self.torque[..n + 1]);
        let (us, vs) = (&mut self.u[..n], &mut self.v[..n]);
        let (phis, ws) = (&mut self.phi[..n], &mut self.omega[..n]);
        let stucks = &mut self.stuck[..n];
        let law = &self.law;
        // pass 2a: the nodes whose rotation is prescribed (held above a downhole drive, and
        // the drive itself): axial motion only
        let mut drive_friction_torque = 0.0;
        for i in 0..start {
            let v_old = vs[i];
            let v_elastic = v_old + (tension[i + 1] - tension[i]) * c.step_per_mass[i];
            let mut v_loaded = v_elastic;
            if let Some(f) = external_force {
                v_loaded += f[i] * c.step_per_mass[i];
            }
            let v_trial = v_loaded * damp_a;
            let (mut v_new, mut stuck) = (v_trial, false);
            if c.contact[i] {
                let w = ws[i] * c.radius[i];
                let previous_speed = if coulomb {
                    0.0
                } else {
                    (v_old * v_old + w * w).sqrt()
                };
                let (update, tangential) = prescribed_contact_update(
                    law,
                    v_trial,
                    w,
                    c.contact_mass[i],
                    c.normal[i],
                    previous_speed,
                    dt,
                );
                v_new = update.axial_velocity;
                stuck = update.stuck;
                if Some(i) == self.drive {
                    drive_friction_torque = -tangential * c.radius[i];
                }
            }
            let v_sum = v_old + v_new;
            friction += c.contact_mass[i] * (v_trial - v_new) * v_sum;
            damping += c.damping_mass[i] * v_new * v_sum;
            if let Some(f) = external_force {
                external += dt * f[i] * v_sum;
            }
            if track_energy {
                kinetic += m.mass[i] * v_old * v_elastic;
            }
            vs[i] = v_new;
            stucks[i] = stuck;
            us[i] += dt * v_new;
            if Some(i) == self.drive {
                phis[i] += dt * ws[i];
            }
        }
        // the free nodes
        let (trial_v, trial_w) = (&mut self.trial_v[..n], &mut self.trial_w[..n]);
        let (new_v, new_w) = (&mut self.new_v[..n], &mut self.new_w[..n]);
        if track_energy {
            for i in start..n {
                let v_elastic = vs[i] + (tension[i + 1] - tension[i]) * c.step_per_mass[i];
                let w_elastic = ws[i] + (torque[i] - torque[i + 1]) * c.step_per_inertia[i];
                kinetic += m.mass[i] * vs[i] * v_elastic + m.inertia[i] * ws[i] * w_elastic;
            }
        }
        if coulomb && external_force.is_none() {
            // the fast path: branch-free passes over the arrays (module docs), the few
            // contacts near sticking solved exactly in between
            let flags = &mut self.flags[..n];
            let (f, d) = free_nodes(FreeNodes {
                dt,
                damp_a,
                damp_t,
                tension: &tension[start..],
                torque: &torque[start..],
                c,
                start,
                u: &mut us[start..],
                v: &mut vs[start..],
                phi: &mut phis[start..],
                w: &mut ws[start..],
                trial_v: &mut trial_v[start..],
                trial_w: &mut trial_w[start..],
                new_v: &mut new_v[start..],
                new_w: &mut new_w[start..],
                flags: &mut flags[start..],
                stuck: &mut stucks[start..],
                friction: &mut self.friction_terms[start..n],
                damping: &mut self.damping_terms[start..n],
            });
            friction += f;
            damping += d;
        } else {
            for i in start..n {
                let (v_old, w_old) = (vs[i], ws[i]);
                let mut v_loaded = v_old + (tension[i + 1] - tension[i]) * c.step_per_mass[i];
                if let Some(f) = external_force {
                    v_loaded += f[i] * c.step_per_mass[i];
                }
                let v_trial = v_loaded * damp_a;
                let w_trial =
                    (w_old + (torque[i] - torque[i + 1]) * c.step_per_inertia[i]) * damp_t;
                let (mut v_new, mut w_new, mut stuck) = (v_trial, w_trial, false);
                if c.contact[i] {
                    let r = c.radius[i];
                    let update = if coulomb {
                        c.coulomb[i].update(v_trial, w_trial * r)
                    } else {
                        let previous_speed = (v_old * v_old + (w_old * r).powi(2)).sqrt();
                        contact_update(
                            law,
                            v_trial,
                            w_trial * r,
                            &c.coulomb[i].masses,
                            c.normal[i],
                            previous_speed,
                            dt,
                        )
                    };
                    v_new = update.axial_velocity;
                    if r > 0.0 {
                        w_new = update.tangential_velocity * c.inverse_radius[i];
                    }
                    stuck = update.stuck;
                }
                let (v_sum, w_sum) = (v_old + v_new, w_old + w_new);
                friction += c.contact_mass[i] * (v_trial - v_new) * v_sum
                    + c.contact_inertia[i] * (w_trial - w_new) * w_sum;
                damping += c.damping_mass[i] * v_new * v_sum + c.damping_inertia[i] * w_new * w_sum;
                if let Some(f) = external_force {
                    external += dt * f[i] * v_sum;
                }
                vs[i] = v_new;
                ws[i] = w_new;
                stucks[i] = stuck;
                us[i] += dt * v_new;
                phis[i] += dt * w_new;
            }
        }
        self.top_tension = tension_top;
        self.top_torque = torque_top + drive_friction_torque;
        if let Some(peak) = self.peak_torque.as_mut() {
            track_peaks(peak, &self.torque, start, self.top_torque);
        }
        self.pending = EnergyLedger {
            external_work: 0.5 * external,
            damping_loss: 0.5 * damping,
            friction_loss: 0.5 * friction,
            ..EnergyLedger::default()
        };
        if track_energy {
            0.5 * (kinetic + strain)
        } else {
            0.0
        }
    }

    /// The stored energy Eₙ [J] of the current state with the top at `top_u`, `top_phi`
    /// (the position the next step would start from), and the ledger completed to that
    /// instant, so that Eₙ − E₀ = ledger.net_input(). Does not change the state.
    pub fn balance(&self, top_u: f64, top_phi: f64) -> (f64, EnergyLedger) {
        let m = self.model;
        let n = m.len();
        let dt = self.dt;
        let start = self.torsion_start();
        let mut ledger = self.ledger;
        let tension_top = m.axial_stiffness[0] * (self.u[0] - top_u);
        let torque_top = if start < n {
            m.torsional_stiffness[start] * (top_phi - self.phi[start])
        } else {
            0.0
        };
        if let Some(last) = self.last_top {
            ledger.heave_work -= 0.5 * (last.tension + tension_top) * (top_u - last.u);
            ledger.rotary_work += 0.5 * (last.torque + torque_top) * (top_phi - last.phi);
        }
        ledger.external_work += self.pending.external_work;
        ledger.damping_loss += self.pending.damping_loss;
        ledger.friction_loss += self.pending.friction_loss;
        let tension = |i: usize| {
            if i >= n {
                0.0
            } else if i == 0 {
                tension_top
            } else {
                m.axial_stiffness[i] * (self.u[i] - self.u[i - 1])
            }
        };
        let torque = |i: usize| {
            if i >= n || i < start {
                0.0
            } else if i == start {
                torque_top
            } else {
                m.torsional_stiffness[i] * (self.phi[i - 1] - self.phi[i])
            }
        };
        let mut energy = 0.0;
        for i in 0..n {
            let force = tension(i + 1) - tension(i);
            let v_elastic = self.v[i] + dt * force / m.mass[i];
            energy += 0.5 * m.mass[i] * self.v[i] * v_elastic;
            energy += 0.5 * tension(i).powi(2) / m.axial_stiffness[i];
            if i >= start {
                let q = torque(i) - torque(i + 1);
                let w_elastic = self.omega[i] + dt * q / m.inertia[i];
                energy += 0.5 * m.inertia[i] * self.omega[i] * w_elastic;
                energy += 0.5 * torque(i).powi(2) / m.torsional_stiffness[i];
            }
        }
        (energy, ledger)
    }

    /// Ordinary mechanical energy ½·Σ m·v² + ½·Σ I·ω² + spring energy [J] with the top at
    /// `top_u`, `top_phi`, of the torsionally free part for the rotations.
    pub fn energy(&self, top_u: f64, top_phi: f64) -> f64 {
        let m = self.model;
        let start = self.torsion_start();
        let mut e = 0.0;
        for i in 0..m.len() {
            let above_u = if i == 0 { top_u } else { self.u[i - 1] };
            e += 0.5 * m.mass[i] * self.v[i].powi(2)
                + 0.5 * m.axial_stiffness[i] * (self.u[i] - above_u).powi(2);
            if i >= start {
                let above_phi = if i == start { top_phi } else { self.phi[i - 1] };
                e += 0.5 * m.inertia[i] * self.omega[i].powi(2)
                    + 0.5 * m.torsional_stiffness[i] * (self.phi[i] - above_phi).powi(2);
            }
        }
        e
    }
}
