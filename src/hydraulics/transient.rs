//! Transient surge and swab: the annulus (and, with an open end, the bore) as 1-D
//! compressible flow driven by the string's node velocities over time, solved by the method
//! of characteristics (Wylie & Streeter, *Fluid Transients*, ch. 3; the approach of
//! Lubinski, Hsu & Nolte (1977), "Transient pressure surges due to pipe movement in an oil
//! well", and of Mitchell's (1988) dynamic surge/swab model).
//!
//! Each channel (annulus, bore) carries the dynamic pressure p(z, t) on top of the
//! hydrostatic column and the volumetric flow Q(z, t), positive **down** in this module:
//!
//! ```text
//! momentum   ρ·∂u/∂t + ∂p/∂z = −f(u − K·V),    u = Q/A
//! mass       ∂p/∂t + ρ·c²·∂u/∂z = 0,           c = √(K_mud/ρ)
//! ```
//!
//! with V(z, t) the pipe speed (positive down) and f the steady model's frictional gradient
//! as a function of the effective velocity (Burkhardt's clinging constant K in the annulus,
//! K = 1 in the bore: friction acts on the mud's motion relative to the walls). Along
//! dz/dt = ±c the equations become p ± (ρc/A)·Q = const ∓ c·f·Δt.
//!
//! * **Friction**, split into the yield-stress part b·sign(w) (Bingham: 6·τy/Δ, taken at the
//!   new time level as a set-valued sign, so mud at rest stays at rest until the pressure
//!   difference over a cell exceeds the yield, with no chatter) and the rest R·w, R the
//!   secant (G(w) − b)/|w| of the steady gradient at the previous step's state, applied
//!   implicitly. In laminar Bingham flow R = 48·μp/Δ² exactly; in any steady state the
//!   scheme reproduces the steady gradients, so slow motion reproduces [`super::steady`].
//! * **Displacement**: the pipe enters the equations only where its cross-section changes
//!   along the string. At a node where the pipe's outside area steps by ΔA_d (a collar's
//!   shoulder) the annular flow jumps by V·ΔA_d; at the bit the closed end pushes
//!   Q = −V·A_d up the annulus (the bottom boundary moving with the bit, linearised about its
//!   mean depth). Open end: bore and annulus meet at the bit with one pressure and
//!   Q_annulus + Q_bore = −V·(A_d − A_i); steps of the inside diameter act on the bore.
//!   Below the bit the hole is taken as rigid and closed.
//! * **Top**: both channels open to the constant surface pressure (dynamic p = 0).
//! * **Grid**: N equal cells of Δz ≤ the requested cell length; hole and string changes are
//!   moved to the nearest node (each cell takes the geometry at its midpoint). The feet of
//!   the characteristics are interpolated linearly when the Courant number c·Δt/Δz is below 1;
//!   above 1 the scheme is unstable and refused ([`HydraulicsError::Cfl`]). At exactly 1 the
//!   characteristics are exact, but the grid splits into two interleaved sub-grids that only
//!   the friction couples, and where the yield stress switches on and off they drift apart
//!   into a zig-zag of period 2Δt that dominates |dp/dt|. The default Δt = 0.9·Δz/c couples
//!   them through the interpolation, which damps waves a few cells long and leaves the
//!   heave-period response alone (on the base case the extremes change by < 0.1 bar).
//! * **Rate**: the sharpest |dp/dt| is taken over a window τ (default 0.1 s), not between
//!   single steps: where the yield stress switches on and off along the string the bit
//!   pressure moves in step-sized jumps, so a one-step rate changes by ±10 % with the grid,
//!   while over 0.1 s it agrees within 2 % for 5 m to 40 m cells on the base case.
//! * **Wave speed**: c = √(K/ρ) of the mud; enter an effective bulk modulus in
//!   [`super::Hydraulics`] to include the compliance of the hole and the pipe.
//! * **Start**: mud at rest, no dynamic pressure. A record that starts with the pipe moving
//!   starts with a pressure step; leave it out with `statistics_from_s`.
//!
//! Work is O(cells × steps); the time loop allocates nothing.

use serde::{Deserialize, Serialize};

use super::laws::{FlowLaw, Rheology};
use super::steady::Model;
use super::{HydraulicsError, PipeEnd};

/// Default cell length [m]. On the thesis base case the simulator-driven bottom-hole pressure
/// range at 20 m cells lies 2.3–2.7 % above a 1.25 m-cell reference, against 0.1–0.3 % at
/// 10 m (`tests/it/surge.rs` pins both), at about a quarter of the 10 m cost; a 91 m collar
/// section is taken as 100 m.
pub const DEFAULT_CELL_LENGTH_M: f64 = crate::domain::hydraulics::DEFAULT_CELL_LENGTH_M;

/// Default window of the pressure rate [s] (module docs).
pub const DEFAULT_RATE_WINDOW_S: f64 = 0.1;

/// Default Courant number c·Δt/Δz [-] (module docs: below 1 to couple the sub-grids).
pub const DEFAULT_COURANT: f64 = 0.9;

/// Effective velocity below which the viscous part of the friction uses its slope at rest
/// [m/s].
pub const REST_VELOCITY_M_S: f64 = 1e-3;

/// Grid, time step, duration and output of a transient run.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
pub struct TransientSpec {
    /// longest cell Δz [m]; the string is cut into N = ⌈L/Δz⌉ equal cells
    pub cell_length_m: f64,
    /// time step Δt [s]; `None`: [`DEFAULT_COURANT`]·Δz/c
    pub time_step_s: Option<f64>,
    /// [s]
    pub duration_s: f64,
    /// minimum, maximum, range and rate are taken from this time on [s]
    pub statistics_from_s: f64,
    /// spacing of the stored history [s]; `None`: every step
    pub output_interval_s: Option<f64>,
    /// window τ of the rate |p(t) − p(t − τ)|/τ [s], rounded to whole steps (at least one)
    pub rate_window_s: f64,
}

impl TransientSpec {
    /// `duration_s` [s] with the default grid and time step, statistics over the whole
    /// run and every step stored.
    pub fn new(duration_s: f64) -> Self {
        TransientSpec {
            cell_length_m: DEFAULT_CELL_LENGTH_M,
            time_step_s: None,
            duration_s,
            statistics_from_s: 0.0,
            output_interval_s: None,
            rate_window_s: DEFAULT_RATE_WINDOW_S,
        }
    }
}

/// Sign convention of a velocity record.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq, Eq)]
pub enum VelocitySign {
    /// running in positive (this module's convention)
    PositiveDown,
    /// hoisting positive (the connection simulator's convention)
    PositiveUp,
}

/// Sampled axial velocities of the string's nodes.
#[derive(Clone, Copy, Debug)]
pub struct NodeVelocities<'a> {
    /// measured depth of each node, strictly increasing [m]
    pub node_md_m: &'a [f64],
    /// time between samples [s]; sample s is at s·interval
    pub sample_interval_s: f64,
    /// row-major: `values_m_s[s * nodes + i]` is node i at sample s [m/s]
    pub values_m_s: &'a [f64],
    pub sign: VelocitySign,
}

/// Result of a transient run.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
pub struct TransientResult {
    pub cells: usize,
    /// [m]
    pub cell_length_m: f64,
    /// [s]
    pub time_step_s: f64,
    /// c·Δt/Δz [-]
    pub courant_number: f64,
    /// [m/s]
    pub wave_speed_m_s: f64,
    pub steps: usize,
    /// ρ·g·TVD at the bit [Pa]
    pub hydrostatic_pa: f64,
    /// [s]
    pub time_s: Vec<f64>,
    /// dynamic pressure at the bit, on top of hydrostatic and back pressure [Pa]
    pub bit_pressure_pa: Vec<f64>,
    /// extremes of the dynamic pressure at the bit from `statistics_from_s` on [Pa]
    pub min_pa: f64,
    pub max_pa: f64,
    pub range_pa: f64,
    /// largest |p(t) − p(t − τ)|/τ from `statistics_from_s` on [Pa/s]
    pub max_rate_pa_per_s: f64,
    /// the rate window τ used, a whole number of steps [s]
    pub rate_window_s: f64,
}

/// Constants and friction linearisation of one grid segment.
#[derive(Clone, Copy, Debug, Default)]
struct Seg {
    area: f64,
    inv_area: f64,
    /// ρc/A [Pa·s/m³]
    impedance: f64,
    /// c·Δt·b [Pa]
    yield_term: f64,
    /// viscous slope at rest [Pa·s/m²]
    rest_slope: f64,
    /// from the previous step: viscous secant R [Pa·s/m²], clinging constant K, and the
    /// products R/A, R·K, A·K the node equations use
    slope: f64,
    clinging: f64,
    slope_per_area: f64,
    slope_clinging: f64,
    area_clinging: f64,
}

impl Seg {
    #[inline]
    fn set_friction(&mut self, slope: f64, clinging: f64) {
        self.slope = slope;
        self.clinging = clinging;
        self.slope_per_area = slope * self.inv_area;
        self.slope_clinging = slope * clinging;
        self.area_clinging = self.area * clinging;
    }
}

/// Dynamic pressure [Pa] and the flow just above and just below one node [m³/s].
#[derive(Clone, Copy, Debug, Default)]
struct Node {
    p: f64,
    q_up: f64,
    q_dn: f64,
}

/// One channel on the grid: per-segment constants and state, per-node state.
struct Channel {
    law: Vec<FlowLaw>,
    seg: Vec<Seg>,
    /// per node: the flow jump Q_up − Q_dn per unit pipe speed [m²]
    moving_step: Vec<f64>,
    now: Vec<Node>,
    next: Vec<Node>,
}

impl Channel {
    /// `laws` and `areas` per segment, `moving_area` the pipe-attached area per segment whose
    /// steps displace mud (annulus: +outside area; bore: −inside area), `rho_c` ρ·c.
    fn new(laws: Vec<FlowLaw>, areas: &[f64], moving_area: &[f64], rho_c: f64, cdt: f64) -> Self {
        let n = laws.len();
        let mut moving_step = vec![0.0; n + 1];
        for j in 1..n {
            moving_step[j] = moving_area[j] - moving_area[j - 1];
        }
        moving_step[n] = -moving_area[n - 1];
        let seg = laws
            .iter()
            .zip(areas)
            .map(|(l, &a)| {
                let rest_slope = ((l.laminar_gradient(REST_VELOCITY_M_S) - l.yield_gradient())
                    / REST_VELOCITY_M_S)
                    .max(0.0);
                let mut s = Seg {
                    area: a,
                    inv_area: 1.0 / a,
                    impedance: rho_c / a,
                    yield_term: cdt * l.yield_gradient(),
                    rest_slope,
                    ..Seg::default()
                };
                s.set_friction(rest_slope, l.clinging_laminar);
                s
            })
            .collect();
        Channel {
            law: laws,
            seg,
            moving_step,
            now: vec![Node::default(); n + 1],
            next: vec![Node::default(); n + 1],
        }
    }

    /// Friction secant and clinging constant of every segment from the current state with
    /// pipe speeds `v` at the nodes.
    fn update_friction(&mut self, v: &[f64]) {
        for (((seg, law), ends), speeds) in self
            .seg
            .iter_mut()
            .zip(&self.law)
            .zip(self.now.windows(2))
            .zip(v.windows(2))
        {
            let u = -0.5 * (ends[0].q_dn + ends[1].q_up) * seg.inv_area;
            let speed = 0.5 * (speeds[0] + speeds[1]);
            // laminar Bingham plastic: the secant of the viscous part is the constant slope
            if let Rheology::Bingham { .. } = law.fluid.rheology {
                let v_lam = u + law.clinging_laminar * speed;
                if law.reynolds_factor * v_lam.abs() <= law.critical_reynolds {
                    seg.set_friction(law.laminar_slope, law.clinging_laminar);
                    continue;
                }
            }
            let state = law.with_moving_wall(u, speed);
            let w = state.effective_velocity_m_s.abs();
            let slope = if w > REST_VELOCITY_M_S {
                ((state.gradient_pa_per_m.abs() - law.yield_gradient()) / w).max(0.0)
            } else {
                seg.rest_slope
            };
            seg.set_friction(slope, state.clinging);
        }
    }

    /// New state at the top node (p = 0) and the interior nodes; `v` pipe speeds at the new
    /// time level. Characteristics: C+ from above, p + B·Q = p_A + B·Q_A with the foot θ·Δz
    /// above; C− from below, p − B·Q = p_B − B·Q_B.
    fn step_upper_nodes(&mut self, v: &[f64], theta: f64, cdt: f64) {
        let now = &self.now;
        // top: 0 − B_d·Q = C− + c·Δt·(R_d·w_d + b_d·s_d), w_d = Q/A_d − K_d·V
        {
            let d = &self.seg[0];
            let (o, b) = (now[0], now[1]);
            let cb = o.p + theta * (b.p - o.p) - d.impedance * (o.q_dn + theta * (b.q_up - o.q_dn));
            let c0 = -cb + cdt * d.slope_clinging * v[0];
            let m = d.impedance + cdt * d.slope_per_area;
            let (q, _, _) = solve_with_yield(c0, m, d.yield_term, d.area_clinging * v[0], 0.0, 0.0);
            self.next[0] = Node {
                p: 0.0,
                q_up: q,
                q_dn: q,
            };
        }
        let interior = self.next[1..]
            .iter_mut()
            .zip(now.windows(3))
            .zip(self.seg.windows(2))
            .zip(&v[1..])
            .zip(&self.moving_step[1..]);
        for ((((next, w), segs), &vj), &step) in interior {
            let (a, o, b) = (w[0], w[1], w[2]);
            let (u, d) = (&segs[0], &segs[1]);
            let ca = o.p + theta * (a.p - o.p) + u.impedance * (o.q_up + theta * (a.q_dn - o.q_up));
            let cb = o.p + theta * (b.p - o.p) - d.impedance * (o.q_dn + theta * (b.q_up - o.q_dn));
            let s = vj * step;
            let c0 = ca - cb - u.impedance * s
                + cdt * ((u.slope_clinging + d.slope_clinging) * vj - u.slope_per_area * s);
            let m = u.impedance + d.impedance + cdt * (u.slope_per_area + d.slope_per_area);
            let (q, _, s_d) = solve_with_yield(
                c0,
                m,
                u.yield_term,
                u.area_clinging * vj - s,
                d.yield_term,
                d.area_clinging * vj,
            );
            let w_d = q * d.inv_area - d.clinging * vj;
            *next = Node {
                p: cb + cdt * d.slope * w_d + d.yield_term * s_d + d.impedance * q,
                q_up: q + s,
                q_dn: q,
            };
        }
    }

    /// The C+ characteristic at the bottom node in the form p = a − b·Q_up − yield·s with
    /// s = sign(Q_up − A·K·V): returns (a, B + cΔt·R/A, A·K·V, c·Δt·b).
    fn bottom_terms(&self, v_bit: f64, theta: f64, cdt: f64) -> (f64, f64, f64, f64) {
        let n = self.law.len();
        let u = &self.seg[n - 1];
        let (a, o) = (self.now[n - 1], self.now[n]);
        let ca = o.p + theta * (a.p - o.p) + u.impedance * (o.q_up + theta * (a.q_dn - o.q_up));
        (
            ca + cdt * u.slope_clinging * v_bit,
            u.impedance + cdt * u.slope_per_area,
            u.area_clinging * v_bit,
            u.yield_term,
        )
    }

    /// Flow jump at the bit per unit pipe speed [m²].
    fn bottom_step(&self) -> f64 {
        self.moving_step[self.law.len()]
    }

    /// Set the bottom node: pressure `p`, flow `q_up` arriving from above, none below.
    fn set_bottom(&mut self, p: f64, q_up: f64) {
        let n = self.law.len();
        self.next[n] = Node { p, q_up, q_dn: 0.0 };
    }

    fn swap(&mut self) {
        std::mem::swap(&mut self.now, &mut self.next);
    }
}

/// Root of g(Q) = c0 − m·Q − β1·σ(Q − q1) − β2·σ(Q − q2) with m > 0, β ≥ 0 and σ the
/// set-valued sign (σ(0) ∈ [−1, 1]): g decreases strictly, so the root is unique. Returns
/// Q and the two signs that make g(Q) = 0 (at a breakpoint the sign there takes the value in
/// [−1, 1] that balances; at a shared breakpoint both take the same value).
#[inline]
fn solve_with_yield(c0: f64, m: f64, b1: f64, q1: f64, b2: f64, q2: f64) -> (f64, f64, f64) {
    let inv_m = 1.0 / m;
    let clamp = |x: f64| x.clamp(-1.0, 1.0);
    let (lo, b_lo, hi, b_hi, swapped) = if q1 <= q2 {
        (q1, b1, q2, b2, false)
    } else {
        (q2, b2, q1, b1, true)
    };
    let order = |s_lo: f64, s_hi: f64| if swapped { (s_hi, s_lo) } else { (s_lo, s_hi) };
    // left of both breakpoints: both signs −1
    let q = (c0 + b_lo + b_hi) * inv_m;
    if q < lo {
        let (s1, s2) = order(-1.0, -1.0);
        return (q, s1, s2);
    }
    if lo == hi {
        let q = (c0 - b_lo - b_hi) * inv_m;
        if q > hi {
            let (s1, s2) = order(1.0, 1.0);
            return (q, s1, s2);
        }
        let total = b_lo + b_hi;
        let s = if total > 0.0 {
            clamp((c0 - m * lo) / total)
        } else {
            0.0
        };
        return (lo, s, s);
    }
    // just right of lo
    if c0 - m * lo - b_lo + b_hi <= 0.0 {
        let s_lo = if b_lo > 0.0 {
            clamp((c0 - m * lo + b_hi) / b_lo)
        } else {
            0.0
        };
        let (s1, s2) = order(s_lo, -1.0);
        return (lo, s1, s2);
    }
    // between the breakpoints: +1 at lo, −1 at hi
    let q = (c0 - b_lo + b_hi) * inv_m;
    if q < hi {
        let (s1, s2) = order(1.0, -1.0);
        return (q, s1, s2);
    }
    // just right of hi
    if c0 - m * hi - b_lo - b_hi <= 0.0 {
        let s_hi = if b_hi > 0.0 {
            clamp((c0 - m * hi - b_lo) / b_hi)
        } else {
            0.0
        };
        let (s1, s2) = order(1.0, s_hi);
        return (hi, s1, s2);
    }
    let (s1, s2) = order(1.0, 1.0);
    ((c0 - b_lo - b_hi) * inv_m, s1, s2)
}

/// −1, 0 or +1.
fn sign_or_zero(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// For each grid node the (index, weight) of linear interpolation between the record's nodes
/// (constant beyond the first and last).
fn interpolation(node_md_m: &[f64], grid_md: impl Iterator<Item = f64>) -> Vec<(usize, f64)> {
    let last = node_md_m.len() - 1;
    let mut k = 0;
    grid_md
        .map(|z| {
            if z <= node_md_m[0] {
                return (0, 0.0);
            }
            if z >= node_md_m[last] {
                return (last, 0.0);
            }
            while node_md_m[k + 1] < z {
                k += 1;
            }
            let w = (z - node_md_m[k]) / (node_md_m[k + 1] - node_md_m[k]);
            (k, w)
        })
        .collect()
}

fn positive(quantity: &'static str, value: f64) -> Result<f64, HydraulicsError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(HydraulicsError::Value {
            quantity,
            value,
            problem: "must be a finite number greater than zero",
        })
    }
}

/// Run the transient model on `model` (see the module docs): `node_md_m` the measured depths
/// of the nodes whose velocities `velocities(t, out)` writes into `out` at time t [s]
/// (positive down, [m/s]); `spec` grid and duration; `tvd_at_bit_m` [m] and `gravity_m_s2`
/// [m/s²] for the hydrostatic pressure.
///
/// # Examples
/// ```
/// use stickslip::hydraulics::{steady::Model, transient::{transient, TransientSpec},
///                             HoleInterval, Hydraulics, PipeInterval};
/// // 2000 m of 5.5 in pipe, closed, in an 8.5 in hole; the whole string steps to 0.2 m/s
/// let hole = vec![HoleInterval { to_md_m: 2000.0, diameter_m: 0.2159 }];
/// let h = Hydraulics::typical_obm(hole, 2000.0, 9.81);
/// let pipe = [PipeInterval { from_md_m: 0.0, to_md_m: 2000.0, od_m: 0.1397, id_m: 0.1214,
///                            contact_od_m: 0.1778 }];
/// let model = Model::new(&h, &pipe).unwrap();
/// let r = transient(&model, &[0.0, 2000.0], |_, v| v.fill(0.2), &TransientSpec::new(1.0),
///                   2000.0, 9.81).unwrap();
/// // first step at the bit: Joukowsky ρ·c·Δv·d²/(D² − d²) = 1400·1128.57·0.2·0.720238
/// // = 227 598 Pa, plus the friction over the c·Δt = 0.9·20 m the front has travelled,
/// // at v_e = 0.2·1.148585 = 0.229717 m/s:
/// // 18·(48·0.030·0.229717/0.0762² + 6·7.18204/0.0762) = 18·(56.97 + 565.51) = 11 205 Pa
/// assert!((r.bit_pressure_pa[1] - 238_803.0).abs() < 50.0);
/// ```
pub fn transient<F: FnMut(f64, &mut [f64])>(
    model: &Model,
    node_md_m: &[f64],
    mut velocities: F,
    spec: &TransientSpec,
    tvd_at_bit_m: f64,
    gravity_m_s2: f64,
) -> Result<TransientResult, HydraulicsError> {
    if node_md_m.is_empty() {
        return Err(HydraulicsError::NodeDepths {
            index: 0,
            md_m: f64::NAN,
            problem: "no node depths",
        });
    }
    for (index, w) in node_md_m.windows(2).enumerate() {
        if !(w[0].is_finite() && w[1].is_finite() && w[1] > w[0]) {
            return Err(HydraulicsError::NodeDepths {
                index: index + 1,
                md_m: w[1],
                problem: "node depths must be finite and strictly increasing",
            });
        }
    }
    if !node_md_m[0].is_finite() {
        return Err(HydraulicsError::NodeDepths {
            index: 0,
            md_m: node_md_m[0],
            problem: "node depths must be finite and strictly increasing",
        });
    }
    let cell_target = positive("cell length [m]", spec.cell_length_m)?;
    let duration = positive("duration [s]", spec.duration_s)?;
    if !(spec.statistics_from_s.is_finite() && spec.statistics_from_s < duration) {
        return Err(HydraulicsError::Value {
            quantity: "statistics start [s]",
            value: spec.statistics_from_s,
            problem: "must be finite and before the end of the run",
        });
    }
    if !tvd_at_bit_m.is_finite() || !gravity_m_s2.is_finite() {
        return Err(HydraulicsError::Value {
            quantity: "TVD at the bit [m] or gravity [m/s²]",
            value: tvd_at_bit_m * gravity_m_s2,
            problem: "must be finite",
        });
    }
    let bit = model.bit_md_m();
    let c = model.wave_speed_m_s;
    let rho = model.fluid.density_kg_m3;
    let n = ((bit / cell_target) - 1e-9).ceil().max(1.0) as usize;
    let dz = bit / n as f64;
    let dt = match spec.time_step_s {
        Some(dt) => positive("time step [s]", dt)?,
        None => DEFAULT_COURANT * dz / c,
    };
    let courant = c * dt / dz;
    if courant > 1.0 + 1e-9 {
        return Err(HydraulicsError::Cfl {
            courant,
            wave_speed_m_s: c,
            time_step_s: dt,
            cell_length_m: dz,
            max_time_step_s: dz / c,
        });
    }
    let theta = courant.min(1.0);
    let cdt = c * dt;
    let steps = ((duration / dt) - 1e-9).ceil().max(1.0) as usize;
    let every = match spec.output_interval_s {
        Some(o) => (positive("output interval [s]", o)? / dt).round().max(1.0) as usize,
        None => 1,
    };
    let lag = (positive("rate window [s]", spec.rate_window_s)? / dt)
        .round()
        .max(1.0) as usize;

    // geometry of each grid segment: the model segment at its midpoint
    let mut seg_of_cell = Vec::with_capacity(n);
    let mut s = 0;
    for k in 0..n {
        let z = (k as f64 + 0.5) * dz;
        while s + 1 < model.segments.len() && model.segments[s].to_md_m < z {
            s += 1;
        }
        seg_of_cell.push(s);
    }
    let rho_c = rho * c;
    let areas = |f: fn(&super::Segment) -> f64| -> Vec<f64> {
        seg_of_cell.iter().map(|&s| f(&model.segments[s])).collect()
    };
    let mut annulus = Channel::new(
        seg_of_cell.iter().map(|&s| model.annulus[s]).collect(),
        &areas(super::Segment::annular_area_m2),
        &areas(super::Segment::pipe_outside_area_m2),
        rho_c,
        cdt,
    );
    let mut bore = match model.pipe_end {
        PipeEnd::Closed => None,
        PipeEnd::Open => Some(Channel::new(
            seg_of_cell.iter().map(|&s| model.bore[s]).collect(),
            &areas(super::Segment::bore_area_m2),
            &areas(|s| -s.bore_area_m2()),
            rho_c,
            cdt,
        )),
    };

    let weights = interpolation(node_md_m, (0..=n).map(|j| j as f64 * dz));
    let mut record = vec![0.0; node_md_m.len()];
    let mut v_old = vec![0.0; n + 1];
    let mut v_new = vec![0.0; n + 1];
    let mut fill = |t: f64, out: &mut [f64], record: &mut [f64]| -> Result<(), HydraulicsError> {
        velocities(t, record);
        let mut finite = true;
        for (o, &(k, w)) in out.iter_mut().zip(&weights) {
            let a = record[k];
            *o = if w > 0.0 {
                a + w * (record[k + 1] - a)
            } else {
                a
            };
            finite &= o.is_finite();
        }
        if finite {
            Ok(())
        } else {
            Err(HydraulicsError::Value {
                quantity: "node velocity [m/s] at time [s]",
                value: t,
                problem: "a node velocity is not finite",
            })
        }
    };
    fill(0.0, &mut v_old, &mut record)?;

    let stored = steps / every + 2;
    let mut time_s = Vec::with_capacity(stored);
    let mut bit_pressure = Vec::with_capacity(stored);
    time_s.push(0.0);
    bit_pressure.push(0.0);
    let (mut min, mut max, mut max_rate) = (f64::INFINITY, f64::NEG_INFINITY, 0.0_f64);
    if spec.statistics_from_s <= 0.0 {
        (min, max) = (0.0, 0.0);
    }
    // the last `lag` bit pressures, for the rate over the window
    let mut recent = vec![0.0; lag];
    for step in 1..=steps {
        let t = step as f64 * dt;
        fill(t, &mut v_new, &mut record)?;
        annulus.update_friction(&v_old);
        annulus.step_upper_nodes(&v_new, theta, cdt);
        let v_bit = v_new[n];
        let (ca, ba, qa_stuck, yield_a) = annulus.bottom_terms(v_bit, theta, cdt);
        let s_a = v_bit * annulus.bottom_step();
        let p_bit = match bore.as_mut() {
            None => {
                // closed end: Q_up = V·(−A_d) is imposed
                let p = ca - ba * s_a - yield_a * sign_or_zero(s_a - qa_stuck);
                annulus.set_bottom(p, s_a);
                p
            }
            Some(b) => {
                b.update_friction(&v_old);
                b.step_upper_nodes(&v_new, theta, cdt);
                let (cb, bb, qb_stuck, yield_b) = b.bottom_terms(v_bit, theta, cdt);
                let total = s_a + v_bit * b.bottom_step();
                // p = ca − ba·Qa − yield_a·σ(Qa − qa_stuck)
                //   = cb − bb·(total − Qa) − yield_b·σ(total − Qa − qb_stuck)
                let (qa, s1, _) = solve_with_yield(
                    ca - cb + bb * total,
                    ba + bb,
                    yield_a,
                    qa_stuck,
                    yield_b,
                    total - qb_stuck,
                );
                let p = ca - ba * qa - yield_a * s1;
                annulus.set_bottom(p, qa);
                b.set_bottom(p, total - qa);
                b.swap();
                p
            }
        };
        annulus.swap();
        std::mem::swap(&mut v_old, &mut v_new);
        let slot = step % lag;
        if step >= lag && (step - lag) as f64 * dt >= spec.statistics_from_s - 1e-12 {
            max_rate = max_rate.max((p_bit - recent[slot]).abs() / (lag as f64 * dt));
        }
        recent[slot] = p_bit;
        if t >= spec.statistics_from_s - 1e-12 {
            min = min.min(p_bit);
            max = max.max(p_bit);
        }
        if step % every == 0 {
            time_s.push(t);
            bit_pressure.push(p_bit);
        }
    }
    Ok(TransientResult {
        cells: n,
        cell_length_m: dz,
        time_step_s: dt,
        courant_number: courant,
        wave_speed_m_s: c,
        steps,
        hydrostatic_pa: rho * gravity_m_s2 * tvd_at_bit_m,
        time_s,
        bit_pressure_pa: bit_pressure,
        min_pa: min,
        max_pa: max,
        range_pa: max - min,
        max_rate_pa_per_s: max_rate,
        rate_window_s: lag as f64 * dt,
    })
}

/// [`transient`] driven by a sampled record, linearly interpolated in time (held at the last
/// sample if the final step ends within one step after the record).
pub fn transient_sampled(
    model: &Model,
    samples: &NodeVelocities<'_>,
    spec: &TransientSpec,
    tvd_at_bit_m: f64,
    gravity_m_s2: f64,
) -> Result<TransientResult, HydraulicsError> {
    let nodes = samples.node_md_m.len();
    let bad = |problem| HydraulicsError::Samples {
        nodes,
        values: samples.values_m_s.len(),
        sample_interval_s: samples.sample_interval_s,
        problem,
    };
    if nodes == 0 {
        return Err(bad("no node depths"));
    }
    if !samples.values_m_s.len().is_multiple_of(nodes) {
        return Err(bad(
            "the number of values is not a multiple of the number of nodes",
        ));
    }
    let count = samples.values_m_s.len() / nodes;
    if count < 2 {
        return Err(bad("at least two samples are needed"));
    }
    if !(samples.sample_interval_s.is_finite() && samples.sample_interval_s > 0.0) {
        return Err(bad(
            "the sample interval must be finite and greater than zero",
        ));
    }
    let record_s = (count - 1) as f64 * samples.sample_interval_s;
    if spec.duration_s > record_s * (1.0 + 1e-12) {
        return Err(HydraulicsError::RecordTooShort {
            duration_s: spec.duration_s,
            record_s,
        });
    }
    let scale = match samples.sign {
        VelocitySign::PositiveDown => 1.0,
        VelocitySign::PositiveUp => -1.0,
    };
    let values = samples.values_m_s;
    let interval = samples.sample_interval_s;
    let velocities = |t: f64, out: &mut [f64]| {
        let x = (t / interval).max(0.0);
        let i = (x.floor() as usize).min(count - 2);
        let f = (x - i as f64).min(1.0);
        let a = &values[i * nodes..(i + 1) * nodes];
        let b = &values[(i + 1) * nodes..(i + 2) * nodes];
        for ((o, &a), &b) in out.iter_mut().zip(a).zip(b) {
            *o = scale * (a + f * (b - a));
        }
    };
    transient(
        model,
        samples.node_md_m,
        velocities,
        spec,
        tvd_at_bit_m,
        gravity_m_s2,
    )
}

#[cfg(test)]
mod tests;
