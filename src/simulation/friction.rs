//! Wall friction at one contact node: a Stribeck curve with a viscous term (thesis section
//! 2.6.1, Fig. 2; its further work, chapter 10) acting against the contact point's velocity
//! *vector* (axial velocity and ω·r together, section 2.6.2, eq. 2.2), with true sticking.
//!
//! ```text
//! μ(s) = μ_k + (μ_s − μ_k)·exp(−(s/v_s)^δ) + μ_v·s,   s = √(v² + (ω·r)²)
//! ```
//!
//! Sticking is decided as in Karnopp's model (Karnopp 1985, ASME J. Dyn. Syst. 107:100–103),
//! here in its time-stepping form: after the elastic and damping forces of the step, the
//! friction force that would bring the contact point to rest within the step is
//! f_stick = −(m_a·v*, m_t·w*)/Δt, with m_a the node mass and m_t = I/r² the polar inertia
//! seen at the contact radius. If |f_stick| ≤ μ_s·N the node sticks (v = ω = 0 exactly);
//! otherwise it slides under a friction force of magnitude μ(s)·N opposed to the velocity at
//! the *end* of the step (implicit in direction, so rotation "rotates out" the axial drag
//! without the axial velocity chattering through zero). With the anisotropic masses the
//! end velocity solves wₖ = wₖ*·mₖ·s/(mₖ·s + a), a = Δt·μ·N, for the scalar s = |w|:
//! g(s) = Σ (mₖ·wₖ*/(mₖ·s + a))² − 1 = 0 is convex and decreasing, so Newton's method from
//! the lower bound s₀ = |w*| − a/min(mₖ) climbs monotonically to the root.

use serde::{Deserialize, Serialize};

/// Stribeck friction law (SI, see module docs).
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct FrictionLaw {
    /// μ_s [-]
    pub static_friction: f64,
    /// μ_k [-]
    pub kinetic_friction: f64,
    /// v_s [m/s]
    pub stribeck_velocity: f64,
    /// δ [-]
    pub stribeck_exponent: f64,
    /// μ_v [s/m]
    pub viscous: f64,
}

impl FrictionLaw {
    /// Coulomb friction with one factor `mu` [-] (the thesis's model, eq. 2.1).
    pub fn coulomb(mu: f64) -> Self {
        FrictionLaw {
            static_friction: mu,
            kinetic_friction: mu,
            stribeck_velocity: 1.0,
            stribeck_exponent: 2.0,
            viscous: 0.0,
        }
    }

    /// True when μ does not depend on the sliding speed (μ_s = μ_k, no viscous term).
    #[inline]
    pub fn is_coulomb(&self) -> bool {
        self.static_friction == self.kinetic_friction && self.viscous == 0.0
    }

    /// Sliding friction factor μ(s) [-] at sliding speed `speed` s [m/s].
    #[inline]
    pub fn sliding(&self, speed: f64) -> f64 {
        if self.is_coulomb() {
            return self.kinetic_friction;
        }
        let stribeck = if self.static_friction > self.kinetic_friction {
            (self.static_friction - self.kinetic_friction)
                * (-(speed / self.stribeck_velocity).powf(self.stribeck_exponent)).exp()
        } else {
            0.0
        };
        self.kinetic_friction + stribeck + self.viscous * speed
    }
}

/// Result of the contact update of one node.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactUpdate {
    /// axial velocity at the end of the step [m/s]
    pub axial_velocity: f64,
    /// tangential velocity ω·r at the end of the step [m/s]
    pub tangential_velocity: f64,
    /// true when the node sticks this step
    pub stuck: bool,
}

/// Masses of one contact node: axial m_a and tangential m_t = I/r² [kg], with inverses.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct NodeMasses {
    pub axial: f64,
    pub tangential: f64,
    pub inverse_axial: f64,
    pub inverse_tangential: f64,
}

impl NodeMasses {
    /// From the axial mass `axial` [kg] and the tangential mass `tangential` [kg] (0: no
    /// rotation at the contact).
    pub fn new(axial: f64, tangential: f64) -> Self {
        NodeMasses {
            axial,
            tangential,
            inverse_axial: 1.0 / axial,
            inverse_tangential: if tangential > 0.0 {
                1.0 / tangential
            } else {
                0.0
            },
        }
    }
}

/// Apply wall friction to one node (module docs). `axial_trial` v* and `tangential_trial`
/// w* [m/s] are the velocities after the step's other forces; `masses` m_a and m_t;
/// `normal_force` N [N]; `previous_speed` [m/s] is the sliding speed at the start of the
/// step, at which μ(s) is evaluated; `dt` [s].
///
/// While the friction impulse is small against the momentum (ε = a/m ≪ |w*|) the root is
/// taken from its expansion s = |w*| − ε̄ + 3/(2|w*|)·Σ pₖ(εₖ − ε̄)², pₖ = wₖ*²/|w*|²,
/// ε̄ = Σ pₖεₖ (error O(ε³/|w*|²), i.e. below 10⁻⁴ of the friction impulse while
/// ε/|w*| ≤ 10⁻²), refined by one Newton step on a division-free polynomial form (error
/// O((ε/|w*|)⁵) of the impulse, below 3·10⁻⁸ of it while ε/|w*| ≤ 3·10⁻²), and solved by
/// Newton's method to convergence when ε/|w*| > 3·10⁻² (near sticking).
#[inline]
pub fn contact_update(
    law: &FrictionLaw,
    axial_trial: f64,
    tangential_trial: f64,
    masses: &NodeMasses,
    normal_force: f64,
    previous_speed: f64,
    dt: f64,
) -> ContactUpdate {
    let stop_a = masses.axial * axial_trial;
    let stop_t = masses.tangential * tangential_trial;
    // |f_stick| ≤ μ_s·N, compared as momenta squared (no root, no division)
    let stop2 = stop_a * stop_a + stop_t * stop_t;
    let static_impulse = law.static_friction * normal_force * dt;
    if stop2 <= static_impulse * static_impulse {
        return ContactUpdate {
            axial_velocity: 0.0,
            tangential_velocity: 0.0,
            stuck: true,
        };
    }
    let mu = law.sliding(previous_speed);
    let limit = mu * normal_force;
    if mu > law.static_friction && stop2 <= (dt * limit).powi(2) {
        // the viscous term can exceed μ_s: it still cannot reverse the motion
        return ContactUpdate {
            axial_velocity: 0.0,
            tangential_velocity: 0.0,
            stuck: true,
        };
    }
    let a = dt * limit;
    let eps_a = a * masses.inverse_axial;
    if tangential_trial == 0.0 || masses.tangential == 0.0 {
        let s = axial_trial.abs() - eps_a;
        return ContactUpdate {
            axial_velocity: axial_trial.signum() * s,
            tangential_velocity: 0.0,
            stuck: false,
        };
    }
    let eps_t = a * masses.inverse_tangential;
    slide(axial_trial, tangential_trial, masses, a, eps_a, eps_t)
}

/// Coulomb friction (μ_s = μ_k, no viscous term, [`FrictionLaw::is_coulomb`]) at one node
/// with its constants for the time step computed once ([`CoulombNode::new`]): the same
/// update as [`contact_update`], without recomputing the impulses.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CoulombNode {
    /// the node's axial and tangential (effective) masses
    pub masses: NodeMasses,
    /// (μ·N·Δt)², the largest stopping impulse, squared [N²·s²]
    pub static_impulse2: f64,
    /// μ·N·Δt [N·s]
    pub impulse: f64,
    /// μ·N·Δt/m_a and μ·N·Δt/m_t [m/s]
    pub eps_axial: f64,
    pub eps_tangential: f64,
}

impl CoulombNode {
    /// For friction factor `mu`, normal force `normal_force` [N], `masses` and time step
    /// `dt` [s].
    pub fn new(mu: f64, normal_force: f64, masses: NodeMasses, dt: f64) -> Self {
        let impulse = mu * normal_force * dt;
        CoulombNode {
            masses,
            static_impulse2: impulse * impulse,
            impulse,
            eps_axial: impulse * masses.inverse_axial,
            eps_tangential: impulse * masses.inverse_tangential,
        }
    }

    /// [`contact_update`] for this node: `axial_trial` v* and `tangential_trial` w* [m/s].
    #[inline]
    pub fn update(&self, axial_trial: f64, tangential_trial: f64) -> ContactUpdate {
        let m = &self.masses;
        let stop_a = m.axial * axial_trial;
        let stop_t = m.tangential * tangential_trial;
        if stop_a * stop_a + stop_t * stop_t <= self.static_impulse2 {
            return ContactUpdate {
                axial_velocity: 0.0,
                tangential_velocity: 0.0,
                stuck: true,
            };
        }
        if tangential_trial == 0.0 || m.tangential == 0.0 {
            return ContactUpdate {
                axial_velocity: axial_trial.signum() * (axial_trial.abs() - self.eps_axial),
                tangential_velocity: 0.0,
                stuck: false,
            };
        }
        slide(
            axial_trial,
            tangential_trial,
            m,
            self.impulse,
            self.eps_axial,
            self.eps_tangential,
        )
    }
}

/// The sliding update of [`contact_update`]: the end velocity of a node sliding under the
/// friction impulse `a` [N·s], εₖ = a/mₖ [m/s] (module docs and [`contact_update`]).
#[inline]
fn slide(
    axial_trial: f64,
    tangential_trial: f64,
    masses: &NodeMasses,
    a: f64,
    eps_a: f64,
    eps_t: f64,
) -> ContactUpdate {
    if axial_trial == 0.0 {
        let s = tangential_trial.abs() - eps_t;
        return ContactUpdate {
            axial_velocity: 0.0,
            tangential_velocity: tangential_trial.signum() * s,
            stuck: false,
        };
    }
    let stop_a = masses.axial * axial_trial;
    let stop_t = masses.tangential * tangential_trial;
    let w2 = axial_trial * axial_trial + tangential_trial * tangential_trial;
    let largest = eps_a.max(eps_t);
    let s = if largest * largest <= 9e-4 * w2 {
        // ε/|w*| ≤ 3·10⁻²: the expansion, refined by a Newton step on the polynomial form
        // p(s) = w_a²·x_t² + w_t²·x_a² − x_a²·x_t² (xₖ = s + εₖ; no division in p or p′), which
        // takes the expansion's O(ε³/|w*|²) error to O(ε⁶/|w*|⁵)
        let w = w2.sqrt();
        let inverse_w2 = 1.0 / w2;
        let (va2, vt2) = (
            axial_trial * axial_trial,
            tangential_trial * tangential_trial,
        );
        let (pa, pt) = (va2 * inverse_w2, vt2 * inverse_w2);
        let mean = pa * eps_a + pt * eps_t;
        let (da, dt) = (eps_a - mean, eps_t - mean);
        let s = w - mean + 1.5 * w * inverse_w2 * (pa * da * da + pt * dt * dt);
        let (xa, xt) = (s + eps_a, s + eps_t);
        let p = va2 * xt * xt + vt2 * xa * xa - xa * xa * xt * xt;
        let slope = 2.0 * (va2 * xt + vt2 * xa - xa * xt * (xa + xt));
        s - p / slope
    } else {
        // near sticking: Newton's method on g(s) = Σ (mₖ·wₖ*/(mₖ·s + a))² − 1, convex and
        // decreasing, from the lower bound |w*| − max εₖ, climbs monotonically to the root
        let w = w2.sqrt();
        let mut s = (w - largest).max(0.0);
        for _ in 0..60 {
            let da = masses.axial * s + a;
            let dtn = masses.tangential * s + a;
            let inverse = 1.0 / (da * dtn);
            let ga = stop_a * dtn * inverse;
            let gt = stop_t * da * inverse;
            let g = ga * ga + gt * gt - 1.0;
            let slope =
                -2.0 * (masses.axial * ga * ga * dtn + masses.tangential * gt * gt * da) * inverse;
            let step = g / slope;
            s -= step;
            if step.abs() <= 1e-13 * w {
                break;
            }
        }
        s
    };
    // wₖ = wₖ*·s/(s + εₖ), one division for both
    let (da, dtn) = (s + eps_a, s + eps_t);
    let inverse = s / (da * dtn);
    ContactUpdate {
        axial_velocity: axial_trial * dtn * inverse,
        tangential_velocity: tangential_trial * da * inverse,
        stuck: false,
    }
}

/// Apply wall friction to a node whose rotation is prescribed (the drive node, or a node
/// held torsionally above a downhole drive): only the axial velocity is free. `axial_trial`
/// v* [m/s] is the axial velocity after the step's other forces, `tangential` w [m/s] the
/// prescribed tangential velocity ω·r of the contact point, `axial_mass` m [kg] the node's
/// (effective) axial mass, `normal_force` N [N], `previous_speed` [m/s] the sliding speed
/// at the start of the step (for μ(s)), `dt` [s]. Returns the contact update and the
/// tangential friction force on the node [N] (against w; the drive supplies it).
///
/// With w = 0 this is the one-dimensional Karnopp stick test and slide. With w ≠ 0 the
/// contact point always slides, and the axial velocity solves
/// m·(v − v*) = −Δt·μ·N·v/√(v² + w²): for s = |v|, f(s) = s·(1 + ε/√(s² + w²)) = |v*|,
/// ε = Δt·μ·N/m, f increasing and concave, so Newton's method from the lower bound
/// s₀ = |v*|/(1 + ε/|w|) climbs monotonically to the root (the axial drag of a turning
/// contact is the Fig. 5 share v/√(v² + w²) of μ·N, thesis section 2.6.2).
///
/// ```
/// use stickslip::simulation::friction::{prescribed_contact_update, FrictionLaw};
/// let law = FrictionLaw::coulomb(0.2);
/// // v* = 0.3 m/s, w = 0.4 m/s, ε = 0.01·0.2·500/10 = 0.1 m/s: v·(1 + 0.1/√(v² + 0.16)) = 0.3
/// let (c, tangential) = prescribed_contact_update(&law, 0.3, 0.4, 10.0, 500.0, 0.5, 0.01);
/// let v = c.axial_velocity;
/// assert!((v * (1.0 + 0.1 / (v * v + 0.16).sqrt()) - 0.3).abs() < 1e-12);
/// // the friction force has magnitude μ·N and points against (v, w)
/// let axial = 10.0 * (0.3 - v) / 0.01;
/// assert!((axial.hypot(tangential) - 100.0).abs() < 1e-9);
/// ```
#[inline]
pub fn prescribed_contact_update(
    law: &FrictionLaw,
    axial_trial: f64,
    tangential: f64,
    axial_mass: f64,
    normal_force: f64,
    previous_speed: f64,
    dt: f64,
) -> (ContactUpdate, f64) {
    let stop = axial_mass * axial_trial;
    if tangential == 0.0 {
        let static_impulse = law.static_friction * normal_force * dt;
        let mu = law.sliding(previous_speed);
        if stop.abs() <= static_impulse || stop.abs() <= dt * mu * normal_force {
            return (
                ContactUpdate {
                    axial_velocity: 0.0,
                    tangential_velocity: 0.0,
                    stuck: true,
                },
                0.0,
            );
        }
        let s = axial_trial.abs() - dt * mu * normal_force / axial_mass;
        return (
            ContactUpdate {
                axial_velocity: axial_trial.signum() * s,
                tangential_velocity: 0.0,
                stuck: false,
            },
            0.0,
        );
    }
    let mu = law.sliding(previous_speed);
    let limit = mu * normal_force;
    let eps = dt * limit / axial_mass;
    let w = tangential.abs();
    let target = axial_trial.abs();
    let mut s = target / (1.0 + eps / w);
    for _ in 0..50 {
        let root = (s * s + w * w).sqrt();
        let f = s * (1.0 + eps / root) - target;
        let slope = 1.0 + eps * w * w / (root * root * root);
        let step = f / slope;
        s -= step;
        if step.abs() <= 1e-14 * (target + w) {
            break;
        }
    }
    let s = s.max(0.0);
    let speed = (s * s + w * w).sqrt();
    (
        ContactUpdate {
            axial_velocity: axial_trial.signum() * s,
            tangential_velocity: tangential,
            stuck: false,
        },
        -limit * tangential / speed,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sticks_below_the_static_limit_and_slides_above() {
        let law = FrictionLaw::coulomb(0.3);
        // m v/dt = 100·0.001/0.001 = 100 N < 0.3·1000 N: sticks
        let u = contact_update(
            &law,
            0.001,
            0.0,
            &NodeMasses::new(100.0, 50.0),
            1000.0,
            0.0,
            0.001,
        );
        assert!(u.stuck && u.axial_velocity == 0.0);
        // 100·1/0.001 = 1e5 N > 300 N: slides, losing Δv = 300·0.001/100 = 0.003 m/s
        let u = contact_update(
            &law,
            1.0,
            0.0,
            &NodeMasses::new(100.0, 50.0),
            1000.0,
            1.0,
            0.001,
        );
        assert!(!u.stuck && (u.axial_velocity - 0.997).abs() < 1e-12);
    }

    #[test]
    fn friction_opposes_the_final_velocity_vector() {
        // equal masses: the direction is kept and the speed drops by a/m (hand calculation)
        let law = FrictionLaw::coulomb(0.2);
        let u = contact_update(
            &law,
            0.6,
            0.8,
            &NodeMasses::new(10.0, 10.0),
            500.0,
            1.0,
            0.01,
        );
        let drop = 0.01 * 0.2 * 500.0 / 10.0;
        assert!(
            (u.axial_velocity - 0.6 * (1.0 - drop)).abs() < 1e-9,
            "{u:?}"
        );
        assert!((u.tangential_velocity - 0.8 * (1.0 - drop)).abs() < 1e-9);
        // unequal masses: the friction impulse a must point against the end velocity
        let u = contact_update(
            &law,
            0.6,
            0.8,
            &NodeMasses::new(10.0, 3.0),
            500.0,
            1.0,
            0.01,
        );
        let (fa, ft) = (
            10.0 * (u.axial_velocity - 0.6),
            3.0 * (u.tangential_velocity - 0.8),
        );
        let cross = fa * u.tangential_velocity - ft * u.axial_velocity;
        assert!(cross.abs() < 1e-9 && fa < 0.0 && ft < 0.0);
        assert!((fa.hypot(ft) - 0.01 * 0.2 * 500.0).abs() < 1e-9);
    }

    #[test]
    fn expansion_and_newton_agree() {
        // the friction impulse must have magnitude a = Δt·μ·N and oppose the end velocity,
        // on the expansion path (ε/|w*| ≈ 0.004 and 0.015, refined by one polynomial Newton
        // step: error O((ε/|w*|)⁵) ≤ 1e-9) and the Newton path near sticking (ε/|w*| ≈ 0.06,
        // to convergence); tolerance 1e-7 of the impulse
        let law = FrictionLaw::coulomb(0.2);
        for (m_t, normal) in [(150.0, 2500.0), (150.0, 10_000.0), (150.0, 40_000.0)] {
            let m = NodeMasses::new(300.0, m_t);
            let (va, vt, dt) = (0.5, 1.3, 0.0016);
            let u = contact_update(&law, va, vt, &m, normal, 1.0, dt);
            let a = dt * 0.2 * normal;
            let (fa, ft) = (
                300.0 * (u.axial_velocity - va),
                m_t * (u.tangential_velocity - vt),
            );
            assert!(
                (fa.hypot(ft) / a - 1.0).abs() < 1e-7,
                "N {normal}: {} vs {a}",
                fa.hypot(ft)
            );
            let cross = (fa * u.tangential_velocity - ft * u.axial_velocity)
                / (a * u.axial_velocity.hypot(u.tangential_velocity));
            assert!(cross.abs() < 1e-7, "N {normal}: direction off by {cross}");
        }
    }

    #[test]
    fn stribeck_curve_limits() {
        let law = FrictionLaw {
            static_friction: 0.3,
            kinetic_friction: 0.2,
            stribeck_velocity: 0.1,
            stribeck_exponent: 2.0,
            viscous: 0.01,
        };
        assert!((law.sliding(0.0) - 0.3).abs() < 1e-15);
        // at s = v_s: 0.2 + 0.1·e^−1 + 0.001
        assert!((law.sliding(0.1) - (0.2 + 0.1 * (-1.0f64).exp() + 0.001)).abs() < 1e-15);
        assert!((law.sliding(10.0) - 0.3).abs() < 1e-12);
    }
}
