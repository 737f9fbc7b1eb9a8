//! The integrator's inner loops ([`super::integrator`] module docs): branch-free passes
//! over structure-of-arrays data, written so that the compiler puts several nodes in one
//! vector register, and compiled twice, for the baseline x86-64 (SSE2, two nodes per
//! instruction) and for AVX2 with FMA (four), the latter chosen at run time where the
//! processor has it. No pass contracts a multiply and an add or reorders a sum across the
//! vector lanes, so both builds give the same bits.

use std::sync::atomic::{AtomicBool, Ordering};

use super::friction::CoulombNode;
use super::integrator::{Coefficients, PeakTorque};

/// Whether the AVX2 builds may run (the tests switch them off to compare the bits).
static WIDE: AtomicBool = AtomicBool::new(true);

/// Let the kernels use their AVX2 builds where the processor has them (the default), or
/// not.
#[cfg(test)]
pub(crate) fn use_wide(on: bool) {
    WIDE.store(on, Ordering::Relaxed);
}

/// Define `$name` as `$body` (an `#[inline(always)]` function of the same arguments),
/// compiled a second time with AVX2 and FMA and called so where the processor has them.
macro_rules! dispatch {
    ($(#[$meta:meta])* $vis:vis fn $name:ident($($arg:ident: $ty:ty),* $(,)?) $(-> $ret:ty)? = $body:ident;) => {
        $(#[$meta])*
        $vis fn $name($($arg: $ty),*) $(-> $ret)? {
            #[cfg(target_arch = "x86_64")]
            {
                #[target_feature(enable = "avx2,fma")]
                unsafe fn wide($($arg: $ty),*) $(-> $ret)? {
                    $body($($arg),*)
                }
                if WIDE.load(Ordering::Relaxed)
                    && std::is_x86_feature_detected!("avx2")
                    && std::is_x86_feature_detected!("fma")
                {
                    // SAFETY: the processor has AVX2 and FMA (checked just above)
                    return unsafe { wide($($arg),*) };
                }
            }
            $body($($arg),*)
        }
    };
}

dispatch! {
    /// The spring loads of a chain: `out[0] = sign·k[0]·(x[0] − top)`,
    /// `out[i] = sign·k[i]·(x[i] − x[i−1])`, `out[n] = 0`; `sign` +1 for the axial
    /// tensions, −1 for the torques. `out` is one longer than `k` and `x`.
    pub(super) fn spring_loads(k: &[f64], x: &[f64], top: f64, sign: f64, out: &mut [f64]) = spring_loads_body;
}

#[inline(always)]
fn spring_loads_body(k: &[f64], x: &[f64], top: f64, sign: f64, out: &mut [f64]) {
    let n = x.len();
    if n == 0 {
        if let Some(o) = out.first_mut() {
            *o = 0.0;
        }
        return;
    }
    let (k, out) = (&k[..n], &mut out[..n + 1]);
    out[0] = sign * k[0] * (x[0] - top);
    let (above, below, k1) = (&x[..n - 1], &x[1..n], &k[1..n]);
    let rest = &mut out[1..n];
    for i in 0..n - 1 {
        rest[i] = sign * k1[i] * (below[i] - above[i]);
    }
    out[n] = 0.0;
}

/// The inputs of the Coulomb contact pass, one slice per quantity, all of one length.
struct CoulombArrays<'a> {
    trial_v: &'a [f64],
    trial_w: &'a [f64],
    radius: &'a [f64],
    contact_mass: &'a [f64],
    tangential_mass: &'a [f64],
    static_impulse2: &'a [f64],
    eps_axial: &'a [f64],
    eps_tangential: &'a [f64],
    contact: &'a [f64],
}

/// The Coulomb contact of every node without a branch: the stick test and the sliding
/// expansion with its Newton step ([`CoulombNode::update`]'s fast path) for every node, then
/// a select. Writes the end velocities and a flag per node: 0 free or sliding, 1 stuck, 2
/// near sticking or without a contact radius (to be solved exactly by the caller).
#[inline(always)]
fn coulomb_contacts(
    a: &CoulombArrays<'_>,
    new_v: &mut [f64],
    new_w: &mut [f64],
    flags: &mut [f64],
) {
    let n = a.trial_v.len();
    let (trial_v, trial_w) = (&a.trial_v[..n], &a.trial_w[..n]);
    let (radius, ma_s, mt_s) = (
        &a.radius[..n],
        &a.contact_mass[..n],
        &a.tangential_mass[..n],
    );
    let (s2_s, ea_s, et_s) = (
        &a.static_impulse2[..n],
        &a.eps_axial[..n],
        &a.eps_tangential[..n],
    );
    let contact = &a.contact[..n];
    let (new_v, new_w, flags) = (&mut new_v[..n], &mut new_w[..n], &mut flags[..n]);
    for i in 0..n {
        let (va, wa) = (trial_v[i], trial_w[i]);
        let vt = wa * radius[i];
        let (ma, mt) = (ma_s[i], mt_s[i]);
        let (stop_a, stop_t) = (ma * va, mt * vt);
        let stuck = stop_a * stop_a + stop_t * stop_t <= s2_s[i];
        let (ea, et) = (ea_s[i], et_s[i]);
        let (va2, vt2) = (va * va, vt * vt);
        let w2 = va2 + vt2;
        let largest = if ea > et { ea } else { et };
        let w = w2.sqrt();
        let inverse_w2 = 1.0 / w2;
        let (pa, pt) = (va2 * inverse_w2, vt2 * inverse_w2);
        let mean = pa * ea + pt * et;
        let (da, dt) = (ea - mean, et - mean);
        let s0 = w - mean + 1.5 * w * inverse_w2 * (pa * da * da + pt * dt * dt);
        let (xa, xt) = (s0 + ea, s0 + et);
        let p = va2 * xt * xt + vt2 * xa * xa - xa * xa * xt * xt;
        let slope = 2.0 * (va2 * xt + vt2 * xa - xa * xt * (xa + xt));
        let s = s0 - p / slope;
        let (xa, xt) = (s + ea, s + et);
        let scale = s / (xa * xt);
        let touching = contact[i] > 0.0;
        let sliding = touching && !stuck;
        new_v[i] = if sliding {
            va * xt * scale
        } else if touching {
            0.0
        } else {
            va
        };
        new_w[i] = if sliding {
            wa * xa * scale
        } else if touching {
            0.0
        } else {
            wa
        };
        let refine = sliding && (largest * largest > 9e-4 * w2 || mt == 0.0);
        flags[i] = if refine {
            2.0
        } else if touching && stuck {
            1.0
        } else {
            0.0
        };
    }
}

/// The free nodes' state and the step's scratch arrays for [`free_nodes`], each slice
/// from the first torsionally free node `start` on (`tension` and `torque` one longer).
pub(super) struct FreeNodes<'a> {
    pub dt: f64,
    pub damp_a: f64,
    pub damp_t: f64,
    pub tension: &'a [f64],
    pub torque: &'a [f64],
    pub c: &'a Coefficients,
    pub start: usize,
    pub u: &'a mut [f64],
    pub v: &'a mut [f64],
    pub phi: &'a mut [f64],
    pub w: &'a mut [f64],
    pub trial_v: &'a mut [f64],
    pub trial_w: &'a mut [f64],
    pub new_v: &'a mut [f64],
    pub new_w: &'a mut [f64],
    pub flags: &'a mut [f64],
    pub stuck: &'a mut [bool],
    /// each node's friction and damping term of the step
    pub friction: &'a mut [f64],
    pub damping: &'a mut [f64],
}

dispatch! {
    /// The Coulomb step of the free nodes without an external force: the trial
    /// velocities, the branch-free contact, the exact solve of the nodes it leaves, the
    /// losses and the new state. Returns the step's friction and damping terms
    /// Σ impulse·(vₙ + vₙ₊₁) [J] (the integrator's ledger halves them).
    pub(super) fn free_nodes(f: FreeNodes<'_>) -> (f64, f64) = free_nodes_body;
}

#[inline(always)]
fn free_nodes_body(f: FreeNodes<'_>) -> (f64, f64) {
    let n = f.v.len();
    let c = f.c;
    let s = f.start;
    let (spm, spi) = (&c.step_per_mass[s..s + n], &c.step_per_inertia[s..s + n]);
    let (t_above, t_below) = (&f.tension[..n], &f.tension[1..n + 1]);
    let (q_above, q_below) = (&f.torque[..n], &f.torque[1..n + 1]);
    let (v, w) = (&mut f.v[..n], &mut f.w[..n]);
    let (trial_v, trial_w) = (&mut f.trial_v[..n], &mut f.trial_w[..n]);
    let (damp_a, damp_t) = (f.damp_a, f.damp_t);
    for i in 0..n {
        trial_v[i] = (v[i] + (t_below[i] - t_above[i]) * spm[i]) * damp_a;
        trial_w[i] = (w[i] + (q_above[i] - q_below[i]) * spi[i]) * damp_t;
    }
    let (new_v, new_w, flags) = (&mut f.new_v[..n], &mut f.new_w[..n], &mut f.flags[..n]);
    coulomb_contacts(
        &CoulombArrays {
            trial_v,
            trial_w,
            radius: &c.radius[s..s + n],
            contact_mass: &c.contact_mass[s..s + n],
            tangential_mass: &c.tangential_mass[s..s + n],
            static_impulse2: &c.static_impulse2[s..s + n],
            eps_axial: &c.eps_axial[s..s + n],
            eps_tangential: &c.eps_tangential[s..s + n],
            contact: &c.contact_flag[s..s + n],
        },
        new_v,
        new_w,
        flags,
    );
    let stuck = &mut f.stuck[..n];
    let coulomb: &[CoulombNode] = &c.coulomb[s..s + n];
    let (radius, inverse_radius) = (&c.radius[s..s + n], &c.inverse_radius[s..s + n]);
    for i in 0..n {
        // 0: free or sliding, 1: stuck, 2: near sticking or without a radius, solve exactly
        stuck[i] = flags[i] == 1.0;
        if flags[i] == 2.0 {
            let update = coulomb[i].update(trial_v[i], trial_w[i] * radius[i]);
            new_v[i] = update.axial_velocity;
            if radius[i] > 0.0 {
                new_w[i] = update.tangential_velocity * inverse_radius[i];
            }
            stuck[i] = update.stuck;
        }
    }
    let (cm, ci) = (&c.contact_mass[s..s + n], &c.contact_inertia[s..s + n]);
    let (dm, di) = (&c.damping_mass[s..s + n], &c.damping_inertia[s..s + n]);
    let (u, phi) = (&mut f.u[..n], &mut f.phi[..n]);
    let dt = f.dt;
    let (friction, damping) = (&mut f.friction[..n], &mut f.damping[..n]);
    for i in 0..n {
        let (v_new, w_new) = (new_v[i], new_w[i]);
        let (v_sum, w_sum) = (v[i] + v_new, w[i] + w_new);
        friction[i] = cm[i] * (trial_v[i] - v_new) * v_sum + ci[i] * (trial_w[i] - w_new) * w_sum;
        damping[i] = dm[i] * v_new * v_sum + di[i] * w_new * w_sum;
        v[i] = v_new;
        w[i] = w_new;
        u[i] += dt * v_new;
        phi[i] += dt * w_new;
    }
    (lane_sum(friction), lane_sum(damping))
}

/// Σ x in four lanes (element i in lane i mod 4, the lanes added pairwise at the end), a
/// fixed order that a vector unit can follow.
#[inline(always)]
fn lane_sum(x: &[f64]) -> f64 {
    let mut lanes = [0.0f64; 4];
    let mut chunks = x.chunks_exact(4);
    for chunk in &mut chunks {
        for (lane, value) in lanes.iter_mut().zip(chunk) {
            *lane += value;
        }
    }
    for (lane, value) in lanes.iter_mut().zip(chunks.remainder()) {
        *lane += value;
    }
    (lanes[0] + lanes[1]) + (lanes[2] + lanes[3])
}

dispatch! {
    /// Keep the largest |torque| of each element and at each node (the mean of the
    /// elements above and below it) from the first torsionally free node `start` on;
    /// above it every element and node carries the drive's `reaction` torque. `torque` is
    /// one longer than the peaks.
    pub(super) fn track_peaks(peak: &mut PeakTorque, torque: &[f64], start: usize, reaction: f64) = track_peaks_body;
}

#[inline(always)]
fn track_peaks_body(peak: &mut PeakTorque, torque: &[f64], start: usize, reaction: f64) {
    let n = peak.elements.len();
    let (elements, nodes) = (&mut peak.elements[start..n], &mut peak.nodes[start..n]);
    let (above, below) = (&torque[start..n], &torque[start + 1..n + 1]);
    for i in 0..n - start {
        let (e, m) = (above[i].abs(), (0.5 * (above[i] + below[i])).abs());
        elements[i] = if e > elements[i] { e } else { elements[i] };
        nodes[i] = if m > nodes[i] { m } else { nodes[i] };
    }
    let reaction = reaction.abs();
    for p in peak.elements[..start]
        .iter_mut()
        .chain(peak.nodes[..start].iter_mut())
    {
        *p = if reaction > *p { reaction } else { *p };
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input::{load_study, Source};
    use crate::simulation::{simulate, Rotation, RunSpec, Sea};

    #[test]
    fn the_wide_and_the_baseline_builds_give_the_same_bits() {
        // Neither build contracts a multiply-add or reorders a sum across vector lanes, so a
        // base-case connection (sliding at 140 rpm, stick-slip without rotation) must come
        // out bit for bit the same from both (on a processor without AVX2 both are the
        // baseline, trivially).
        let study = load_study(Source::Default, &[]).unwrap();
        for rpm in [0.0, 140.0] {
            let rotation = if rpm > 0.0 {
                Rotation::Constant {
                    speed: rpm * std::f64::consts::PI / 30.0,
                }
            } else {
                Rotation::None
            };
            let spec = RunSpec::new(30.0, rotation, Sea::Regular(study.heave));
            use_wide(true);
            let wide = simulate(&study, &study.simulation, &spec).unwrap();
            use_wide(false);
            let baseline = simulate(&study, &study.simulation, &spec).unwrap();
            use_wide(true);
            assert_eq!(
                serde_json::to_string(&wide).unwrap(),
                serde_json::to_string(&baseline).unwrap(),
                "{rpm} rpm"
            );
            assert_eq!(wide.series, baseline.series, "{rpm} rpm");
        }
    }

    #[test]
    fn spring_loads_of_a_chain() {
        // out[0] = k0·(x0 − top), out[i] = k_i·(x_i − x_{i−1}), out[n] = 0, and the sign
        let (k, x) = ([2.0, 3.0, 4.0], [1.0, 1.5, 3.5]);
        let mut out = [9.0; 4];
        spring_loads(&k, &x, 0.5, 1.0, &mut out);
        assert_eq!(out, [1.0, 1.5, 8.0, 0.0]);
        spring_loads(&k, &x, 0.5, -1.0, &mut out);
        assert_eq!(out, [-1.0, -1.5, -8.0, 0.0]);
        let mut empty = [9.0];
        spring_loads(&[], &[], 0.5, 1.0, &mut empty);
        assert_eq!(empty, [0.0]);
    }
}
