//! Validation of the dynamic connection simulator, each test against an independent result:
//! eq. 5.17 and a hand-summed quasi-static slip front, the continuous bar's modes, the
//! scheme's discrete energy and its energy balance with friction and damping, the wave
//! travel time, the rigid-body and single-mass Coulomb limits, Fig. 5's drag reduction, and
//! the JONSWAP spectrum; then the run's self-checks (divergence) and its outputs.
//!
//! Every tolerance states the error it allows for: the expected discretisation (or
//! round-off, or detection) error of that result, measured against element count or step
//! length where it says so, with the tolerance a small multiple of it. Strings are short or
//! coarse so the tests stay fast in debug builds; the full 18,000 ft case at 10 m elements
//! runs in the bench.

use std::f64::consts::PI;

use stickslip::domain::Study;
use stickslip::domain::Wave;
use stickslip::input::simulation::check_run;
use stickslip::input::{load_study, load_text, Source, THESIS_STUDY};
use stickslip::metocean::rao::Rao;
use stickslip::simulation::friction::FrictionLaw;
use stickslip::simulation::integrator::Integrator;
use stickslip::simulation::lumped::LumpedString;
use stickslip::simulation::sea::{jonswap_harmonics, peak_period, significant_height, Heave};
use stickslip::simulation::{
    self, Divergence, Jonswap, Loss, Rotation, RunOptions, RunSpec, Sea, SimulationError,
    SimulationSettings, StopPhase,
};

const E: f64 = 200e9; // Table 4
const G: f64 = 79.3e9; // Table 6
const RHO: f64 = 7850.0;

fn dp_area() -> f64 {
    // 5.5 in × 4.778 in drill pipe (Table 4)
    PI / 4.0 * ((5.5f64 * 0.0254).powi(2) - (4.778f64 * 0.0254).powi(2))
}

fn dp_polar() -> f64 {
    PI / 32.0 * ((5.5f64 * 0.0254).powi(4) - (4.778f64 * 0.0254).powi(4))
}

/// Uniform steel drill pipe with mass ρ·A (so c = √(E/ρ) exactly).
fn steel_pipe(length: f64, elements: usize) -> LumpedString {
    LumpedString::uniform(
        length,
        elements,
        E * dp_area(),
        G * dp_polar(),
        RHO * dp_area(),
        RHO * dp_polar(),
    )
}

fn base() -> Study {
    load_study(Source::Thesis, &[]).unwrap()
}

fn study_with(extra: &str) -> Study {
    let text = THESIS_STUDY.trim_end().trim_end_matches(')').to_string() + extra + ")";
    load_text(&text, "test study", None, &[]).unwrap().study
}

/// Drive the top down at `rate` [m/s] with no rotation until the bit node first moves;
/// returns the top displacement then [m].
fn first_bit_motion(
    model: &LumpedString,
    law: FrictionLaw,
    rate: f64,
    damping: f64,
    limit: f64,
) -> f64 {
    let dt = 0.9 * model.stability_limit();
    let mut sim = Integrator::new(model, law, dt, damping, damping);
    let bit = model.len() - 1;
    let mut t = 0.0;
    while rate * t < limit {
        sim.step(rate * t, 0.0, false);
        t += dt;
        if sim.v[bit] != 0.0 {
            return rate * t;
        }
    }
    panic!("the bit never moved");
}

#[test]
fn quasi_static_limit_with_the_drag_at_the_bit_is_eq_5_17() {
    // Thesis eq. 5.17 and its example: x_crit = μ·Σ|N| / (E·A/L) = 252,580 N / 137,070 N/m
    // = 1.84 m for 18,000 ft of 5.5 in DP, all the drag at the bit (its stated assumption).
    let study = base();
    let sol = stickslip::mechanics::solve(&study).unwrap();
    let length = study.total_depth;
    let mut model = LumpedString::uniform(
        length,
        60,
        E * dp_area(),
        G * dp_polar(),
        32.59,
        RHO * dp_polar(),
    );
    let bit = model.len() - 1;
    model.normal_force[bit] = sol.hoisting.total_normal;
    model.contact_radius[bit] = 0.0889;
    let x_crit = 0.18 * sol.hoisting.total_normal / (E * dp_area() / length);
    assert!((x_crit - 1.84).abs() < 0.01, "eq. 5.17 gives {x_crit}");
    let (rate, damping) = (0.01, 0.05);
    let x = first_bit_motion(&model, FrictionLaw::coulomb(0.18), rate, damping, 3.0);
    // Error model: the moving string's damping force c·m′·v adds c·M·v/2 of tension on
    // average, +c·M·v/(2·μ·ΣN) = 1.8e-4 (measured +1.11e-4 at 60 elements). The damping acts at the
    // end velocity, so a stuck node feels none and breaks loose at exactly μ·N (the
    // integrator module docs; a damping applied before the stick test would add +c·Δt).
    let mass: f64 = model.mass.iter().sum();
    let predicted = damping * mass * rate / (2.0 * 0.18 * sol.hoisting.total_normal);
    let err = x / x_crit - 1.0;
    eprintln!("drag at the bit: first BHA motion at {x:.5} m, eq. 5.17 {x_crit:.5} m ({err:+.2e}, predicted {predicted:+.2e})");
    assert!(
        err > 0.0 && err < 1.5 * predicted,
        "simulated {x:.4} m vs eq. 5.17 {x_crit:.4} m: {err:+.2e}, predicted {predicted:+.2e}"
    );
}

#[test]
fn quasi_static_limit_with_distributed_drag_follows_the_slip_front() {
    // The base case's real contact, spread along the string: the BHA moves when the slip
    // front reaches it, i.e. when every spring carries the friction of everything below it,
    // F_i = μ·Σ_{j≥i} N_j, so the top has moved Σ F_i / k_i (hand sum over the model).
    let study = study_with("simulation: (element_length: \"50 m\"),");
    let settings = study.simulation.clone();
    let model = LumpedString::from_study(&study, &settings).unwrap();
    let (rate, damping) = (0.01, 0.05);
    let mut below = 0.0;
    let mut mass_below = 0.0;
    let mut expected = 0.0;
    let mut damping_drag = 0.0;
    for i in (0..model.len()).rev() {
        below += 0.18 * model.normal_force[i];
        mass_below += model.mass[i];
        expected += below / model.axial_stiffness[i];
        damping_drag += damping * mass_below * rate / model.axial_stiffness[i];
    }
    let x = first_bit_motion(&model, FrictionLaw::coulomb(0.18), rate, damping, 3.0);
    // Error model as for the drag at the bit: the extra top travel of the damping force of
    // the moving string, at most Σ c·v·M_below,i/k_i (measured +2.0e-4 of 3.5e-4 at 50 m
    // elements).
    let predicted = damping_drag / expected;
    let err = x / expected - 1.0;
    eprintln!("distributed drag: first BHA motion at {x:.5} m, slip-front sum {expected:.5} m ({err:+.2e}, predicted {predicted:+.2e})");
    assert!(
        err > 0.0 && err < 1.5 * predicted,
        "simulated {x:.4} m vs slip-front sum {expected:.4} m: {err:+.2e}, predicted {predicted:+.2e}"
    );
    // … which is well below the thesis's 1.84 m (its drag-at-the-bit assumption)
    assert!(x < 0.8 * 1.84, "{x}");
}

#[test]
fn lumped_modes_match_the_continuous_fixed_free_bar() {
    // Continuous fixed–free uniform bar: ω_k = (2k − 1)·π·c / (2L), c = √(E/ρ) axially and
    // √(G/ρ) in torsion (e.g. Rao, Vibration of Continuous Systems, 2007, ch. 9 and 10).
    // The lumped chain of n equal springs with a half mass at the free end has the closed
    // form ω_k = (2c/Δl)·sin(x_k), x_k = (2k − 1)·π/(4n) (its modes are sin(2·x_k·i)), so its
    // error against the bar is sin(x)/x − 1 = −x²/6: −1.03e-5, −9.3e-5, −2.6e-4 for modes
    // 1–3 at n = 100 (measured the same, and ×4 at n = 50: second order in Δl). The
    // eigen-solve must hit the closed form to round-off (1e-9: eps·ω_max²/ω₁² ≈ 2e-12), and
    // the bar within 1.5 × the −x²/6 error model.
    let length = 1000.0;
    let n = 100;
    let model = steel_pipe(length, n);
    let dl = length / n as f64;
    for (torsional, c) in [(false, (E / RHO).sqrt()), (true, (G / RHO).sqrt())] {
        let w = model.natural_frequencies(torsional);
        for k in 1..=3 {
            let exact = (2 * k - 1) as f64 * PI * c / (2.0 * length);
            let x = (2 * k - 1) as f64 * PI / (4.0 * n as f64);
            let discrete = 2.0 * c / dl * x.sin();
            let err = w[k - 1] / exact - 1.0;
            eprintln!("mode {k} torsional={torsional}: lumped {:.6} rad/s, continuous {exact:.6} rad/s ({err:+.3e}, model {:+.3e})", w[k - 1], -x * x / 6.0);
            assert!(
                (w[k - 1] / discrete - 1.0).abs() < 1e-9,
                "mode {k} torsional={torsional}: {} vs the chain's closed form {discrete}",
                w[k - 1]
            );
            assert!(
                err.abs() < 1.5 * x * x / 6.0,
                "mode {k} torsional={torsional}: {} vs {exact} ({err:+.3e})",
                w[k - 1]
            );
        }
    }
}

#[test]
fn integrator_rings_at_the_first_axial_mode() {
    // The time stepping (not only the matrices) must reproduce ω₁ = π·c/(2L): release the
    // first continuous mode shape and time the bit's zero crossings. Error model: the chain's
    // ω₁ = (2c/Δl)·sin(π/(4n)) (lumped_modes_…), which symplectic Euler turns into
    // Ω = (2/Δt)·asin(ω₁·Δt/2): +x²/6 − (ω₁Δt)²/24 in period, +7.8e-6 at n = 50 (measured
    // +3.10e-5, +7.80e-6, +1.96e-6 at n = 25, 50, 100; against Ω itself 2e-7, 1.5e-8, 2e-9:
    // the linear interpolation of the crossings and the higher modes in the continuous
    // shape). Tolerances: 1e-6 against Ω, 1.5 × the error model against the bar.
    let length = 1000.0;
    let n = 50;
    let model = steel_pipe(length, n);
    let dt = 0.9 * model.stability_limit();
    let mut sim = Integrator::new(&model, FrictionLaw::coulomb(0.0), dt, 0.0, 0.0);
    for i in 0..model.len() {
        sim.u[i] = 1e-3 * (PI * model.node_md[i] / (2.0 * length)).sin();
    }
    let bit = model.len() - 1;
    let mut crossings = Vec::new();
    let mut last = sim.u[bit];
    let mut t = 0.0;
    while crossings.len() < 5 {
        sim.step(0.0, 0.0, false);
        t += dt;
        let u = sim.u[bit];
        if last > 0.0 && u <= 0.0 || last < 0.0 && u >= 0.0 {
            crossings.push(t - dt * u / (u - last));
        }
        last = u;
    }
    let period = (crossings[4] - crossings[0]) / 2.0;
    let c = (E / RHO).sqrt();
    let exact = 4.0 * length / c;
    let omega_chain = 2.0 * c / (length / n as f64) * (PI / (4.0 * n as f64)).sin();
    let scheme = 2.0 * PI / (2.0 / dt * (omega_chain * dt / 2.0).asin());
    let model_err = scheme / exact - 1.0;
    eprintln!("first axial period {period:.7} s vs continuous {exact:.7} s ({:+.2e}), scheme {scheme:.7} s ({model_err:+.2e})", period / exact - 1.0);
    assert!((period / scheme - 1.0).abs() < 1e-6, "{period} vs {scheme}");
    assert!(
        (period / exact - 1.0).abs() < 1.5 * model_err.abs(),
        "{period} vs {exact}"
    );
}

#[test]
fn energy_is_conserved_without_friction_or_damping() {
    // Symplectic Euler conserves Eₙ = ½Σm·vₙ·vₙ₊₁ + ½Σk·Δuₙ² exactly for a linear system
    // (the leapfrog energy identity), so only round-off moves it: at most one rounding
    // (2.2e-16) per step, 2.2e-11 over 10⁵ steps (measured 6e-15: the roundings cancel).
    let model = steel_pipe(400.0, 40);
    let dt = 0.9 * model.stability_limit();
    let mut sim = Integrator::new(&model, FrictionLaw::coulomb(0.0), dt, 0.0, 0.0);
    for i in 0..model.len() {
        let x = model.node_md[i] / 400.0;
        sim.u[i] = 1e-3 * (PI * x / 2.0).sin();
        sim.phi[i] = 0.5 * (PI * x / 2.0).sin();
    }
    let ordinary0 = sim.energy(0.0, 0.0);
    let first = sim.step(0.0, 0.0, true);
    let steps = 100_000;
    let mut worst: f64 = 0.0;
    let mut worst_ordinary: f64 = 0.0;
    for _ in 1..steps {
        let e = sim.step(0.0, 0.0, true);
        worst = worst.max((e / first - 1.0).abs());
        worst_ordinary = worst_ordinary.max((sim.energy(0.0, 0.0) / ordinary0 - 1.0).abs());
    }
    // the ordinary energy with the staggered velocity of one mode, ½·m·v²ₙ₋½ + ½·k·u²ₙ,
    // is E·(1 − s·sin((2n − ½)·α + 2ψ))/(1 − s²) with s = sin(α/2) = ω·Δt/2 (hand: uₙ =
    // A·cos(nα + ψ), E = ½A²ω²·cos²(α/2)): it moves from E by at most s/(1 − s), without
    // drift, ω the chain's mode-1 frequency (2c/Δl)·sin(π/(4n)).
    // Here the axial and torsional mode 1 share the energy as E_a : E_t = EA·u₀² : GJ·φ₀²
    // (same shape), so the oscillation lies between the torsional share of its amplitude
    // (if the axial peaks never coincide) and the energy-weighted mean of both amplitudes.
    let chain = |c: f64| 2.0 * c / 10.0 * (PI / 160.0).sin();
    let s_a = chain((E / RHO).sqrt()) * dt / 2.0;
    let s_t = chain((G / RHO).sqrt()) * dt / 2.0;
    let (e_a, e_t) = (E * dp_area() * 1e-6, G * dp_polar() * 0.25);
    let amplitude = |s: f64| s / (1.0 - s);
    let upper = (e_a * amplitude(s_a) + e_t * amplitude(s_t)) / (e_a + e_t);
    let lower = e_t * amplitude(s_t) / (e_a + e_t);
    eprintln!("discrete energy drift {worst:e}, ordinary energy oscillation {worst_ordinary:e} (expected {lower:e} … {upper:e})");
    assert!(
        worst < steps as f64 * f64::EPSILON,
        "discrete energy drifted by {worst:e}"
    );
    assert!(
        worst_ordinary < 1.01 * upper && worst_ordinary > 0.99 * lower,
        "ordinary energy moved by {worst_ordinary:e}, expected {lower:e} … {upper:e}"
    );
}

#[test]
fn axial_pulse_reaches_the_bit_after_l_over_c() {
    // A smooth step (half-cosine over 40 ms) at the top travels at c = √(E/ρ) = 5048 m/s; at
    // the free end it doubles, so the bit passes the step's height at t = L/c + rise/2.
    // Error model: the dispersion of the lumped chain under leapfrog at Courant number
    // ν = cΔt/Δl, whose waves are slow by (1 − ν²)·(kΔl)²/24; the step's content reaches
    // k ≈ 2π/(c·rise), so the delay is at most (1 − ν²)·(2πΔl/(c·rise))²/24 · L/c = 3.0e-4 s
    // at 200 elements (measured with the crossing interpolated: +2.9e-4, +9.7e-5, +1.5e-5 s
    // at 100, 200, 400 elements). Tolerance: that bound.
    let length = 2000.0;
    let n = 200;
    let model = steel_pipe(length, n);
    let c = (E / RHO).sqrt();
    let dl = length / n as f64;
    let dt = 0.9 * model.stability_limit();
    let rise = 0.04;
    let mut sim = Integrator::new(&model, FrictionLaw::coulomb(0.0), dt, 0.0, 0.0);
    let bit = model.len() - 1;
    let height = 1e-3;
    let mut t = 0.0;
    let mut last = 0.0;
    let arrival = loop {
        let ramp = if t < rise {
            0.5 * (1.0 - (PI * t / rise).cos())
        } else {
            1.0
        };
        sim.step(height * ramp, 0.0, false);
        t += dt;
        let u = sim.u[bit];
        if u >= height {
            break t - dt * (u - height) / (u - last);
        }
        last = u;
        assert!(t < 1.0, "no arrival");
    };
    let expected = length / c + 0.5 * rise;
    let courant = c * dt / dl;
    let bound =
        (1.0 - courant * courant) * (2.0 * PI * dl / (c * rise)).powi(2) / 24.0 * length / c;
    eprintln!("pulse arrival {arrival:.6} s, L/c + rise/2 = {expected:.6} s ({:+.2e} s, bound {bound:.2e} s)", arrival - expected);
    assert!(
        (arrival - expected).abs() < bound,
        "arrival {arrival:.6} s vs L/c + rise/2 {expected:.6} s"
    );
}

#[test]
fn rigid_body_sticks_and_slips_at_mu_s_times_sum_n() {
    // Very stiff string (1e10 N/m links) pulled through a soft top spring (1e5 N/m): a rigid
    // body on Coulomb friction. It must stay put until the spring force reaches
    // μ_s·ΣN = 0.3·10 kN = 3 kN, then slip; with μ_k = 0.2 < μ_s it sticks again and every
    // re-slip again starts at 3 kN (Coulomb's law, thesis section 2.6.1).
    let mut model = LumpedString::uniform(4.0, 4, 1e10, 1e3, 100.0, 10.0);
    model.mass = vec![100.0; 4];
    model.axial_stiffness[0] = 1e5;
    model.normal_force = vec![1000.0, 2000.0, 3000.0, 4000.0];
    model.contact_radius = vec![0.1; 4];
    let law = FrictionLaw {
        static_friction: 0.3,
        kinetic_friction: 0.2,
        stribeck_velocity: 1e-3,
        stribeck_exponent: 1.0,
        viscous: 0.0,
    };
    let dt = 0.9 * model.stability_limit();
    let mut sim = Integrator::new(&model, law, dt, 0.0, 0.0);
    let rate = 0.01;
    let detect = 1e-4;
    let mut t = 0.0;
    let mut stuck_since: Option<f64> = Some(0.0);
    let mut breakaways = Vec::new();
    while t < 12.0 {
        sim.step(rate * t, 0.0, false);
        t += dt;
        if sim.v[3] == 0.0 {
            let since = *stuck_since.get_or_insert(t);
            if t - since > 0.1 {
                // stuck: the whole body is at rest
                assert!(sim.v.iter().all(|v| v.abs() < 1e-6), "t = {t}: {:?}", sim.v);
            }
        } else if sim.v[3].abs() > detect {
            if let Some(since) = stuck_since.take() {
                if t - since > 0.1 {
                    breakaways.push(-sim.top_tension);
                }
            }
        }
    }
    // Error model: a break-away is recorded once the bit moves at `detect`, and the Stribeck
    // drop makes the motion grow as exp(λt), λ = (μ_s − μ_k)·ΣN/(v_s·M) = 2500 1/s, from the
    // first step's v₀ ≈ k·v·Δt·Δt/M ≈ 2e-8 m/s; meanwhile the spring gains
    // k·v·ln(detect/v₀)/λ ≈ 3.4 N (measured +2.2 N, and +1.3, +0.4 N at detect = 1e-5, 1e-6
    // m/s: ~0.9 N per decade = k·v·ln 10/λ). Below μ_s·ΣN it cannot break loose, bar one
    // step's spring increase k·v·Δt.
    let mass: f64 = model.mass.iter().sum();
    let growth = 0.1 * 10_000.0 / (1e-3 * mass);
    let v0 = 1e5 * rate * dt * dt / mass;
    let delay = 1e5 * rate * (detect / v0).ln() / growth;
    eprintln!("break-away forces {breakaways:?} N, detection delay ≤ {delay:.2} N");
    assert!(breakaways.len() >= 3, "{breakaways:?}");
    for f in &breakaways {
        assert!(
            *f > 3000.0 - 1e5 * rate * dt && *f < 3000.0 + 1.5 * delay,
            "break-away at {f} N, expected 3000 N + up to {delay:.2} N: {breakaways:?}"
        );
    }
}

#[test]
fn coulomb_defaults_reduce_to_the_thesis_model() {
    let s = base().simulation;
    assert_eq!(s.static_friction, 0.18);
    assert_eq!(s.kinetic_friction, 0.18);
    assert_eq!(s.viscous_friction_s_per_m, 0.0);
    let law = simulation::friction_law(&s);
    for v in [0.0, 0.01, 0.1, 1.0, 10.0] {
        assert_eq!(law.sliding(v), 0.18);
    }
}

#[test]
fn lumped_base_case_keeps_the_contact_and_the_string() {
    // The lumped model must carry the mechanics core's Σ|N| exactly (thesis: μ·ΣN = 252.6 kN)
    // and the string's mass: DC 300 ft × 174.11 kg/m + DP 17,700 ft × 32.59 kg/m.
    let study = base();
    let settings = study.simulation.clone();
    let model = LumpedString::from_study(&study, &settings).unwrap();
    let sol = stickslip::mechanics::solve(&study).unwrap();
    assert!((model.total_normal_force() / sol.hoisting.total_normal - 1.0).abs() < 1e-12);
    assert!((0.18 * model.total_normal_force() / 252_580.0 - 1.0).abs() < 0.005);
    let mass: f64 = model.mass.iter().sum();
    // the default 50 m elements: the collars in 2 of 45.72 m, the DP in ⌈5394.96/50⌉ = 108
    // of 49.953 m; the top element's upper half hangs on the slips, not on a free node
    let expected = 91.44 * 174.11 + (5486.4 - 91.44) * 32.59 - 0.5 * (5394.96 / 108.0) * 32.59;
    assert!((mass / expected - 1.0).abs() < 1e-9, "{mass} vs {expected}");
    assert_eq!(model.len(), 2 + 108);
    // stability limit: the collar's 45.72 m elements at c = √(E·A/m′) = 5057 m/s
    let limit = model.stability_limit();
    assert!(
        limit > 0.9 * 45.72 / 5057.0 && limit <= 49.953 / 4804.0,
        "{limit}"
    );
    // the sections each element belongs to, and the node at the collars' top
    assert_eq!(model.section_names, ["DC", "DP"]);
    assert!(model.element_sections[..108].iter().all(|s| *s == (1, 1)));
    assert!(model.element_sections[108..].iter().all(|s| *s == (0, 0)));
    assert_eq!(model.section_top_node, [Some(107), None]);
    assert!((model.node_md[107] - 5394.96).abs() < 1e-6);
}

#[test]
fn short_sections_merge_into_a_neighbour() {
    // A 100 m element is longer than the 91.44 m collars, which are one element then (no
    // error); a 10 m jar between the collars and the DP is merged into the collars' element
    // below it at 50 m elements (element_layout), so no element is shorter than 25 m and the
    // time step stays that of the 50 m elements.
    let coarse = study_with("simulation: (element_length: \"100 m\"),");
    let model = LumpedString::from_study(&coarse, &coarse.simulation).unwrap();
    assert_eq!(model.len(), 1 + 54);
    assert!((model.node_md[53] - 5394.96).abs() < 1e-6);
    let jarred = load_study(Source::Thesis, &["string=[(name: \"DC\", length: \"300 ft\", od: \"7 in\", id: \"2.25 in\", weight: \"174.11 kg/m\", contact_od: \"7 in\"), (name: \"jar\", length: \"10 m\", od: \"6.5 in\", id: \"2.75 in\", weight: \"140 kg/m\", contact_od: \"6.5 in\"), (name: \"DP\", length: \"rest\", od: \"5.5 in\", id: \"4.778 in\", weight: \"32.59 kg/m\", contact_od: \"7 in\")]".to_string(), "simulation.element_length=\"50 m\"".to_string()]).unwrap();
    let model = LumpedString::from_study(&jarred, &jarred.simulation).unwrap();
    // DP 5384.96 m in 108 elements, jar + collars 101.44 m in 3
    assert_eq!(model.len(), 108 + 3);
    let shortest = model
        .node_md
        .windows(2)
        .map(|w| w[1] - w[0])
        .fold(f64::INFINITY, f64::min);
    assert!(shortest > 25.0, "{shortest}");
    // the element across the jar's top spans the jar (section 1) and the collars (0)
    assert_eq!(model.element_sections[108], (0, 1));
    assert_eq!(model.section_top_node[1], Some(107));
    assert_eq!(model.section_top_node[0], None);
    // the mass is kept: every section's weight, less the top element's upper half
    let mass: f64 = model.mass.iter().sum();
    let dp = 5486.4 - 91.44 - 10.0;
    let expected = 91.44 * 174.11 + 10.0 * 140.0 + dp * 32.59 - 0.5 * (dp / 108.0) * 32.59;
    assert!((mass / expected - 1.0).abs() < 1e-9, "{mass} vs {expected}");
}

fn regular(study: &Study, duration: f64, rotation: Rotation) -> RunSpec {
    RunSpec {
        duration,
        rotation,
        sea: Sea::Regular(study.heave),
        drive_md: None,
        trapped_torque: Default::default(),
    }
}

/// The keys of a run's JSON the report and the hydraulics read.
const RUN_KEYS: [&str; 13] = [
    "elements",
    "time_step_s",
    "heave_cycles",
    "axial_slips",
    "slips_per_cycle",
    "max_bha_axial_velocity_m_s",
    "bit_stick_fraction",
    "max_bit_rpm",
    "max_bha_axial_acceleration_m_s2",
    "max_slip_energy_j",
    "max_axial_strain",
    "bha_speed_bound_m_s",
    "energy",
];

#[test]
fn short_string_run_reports_events_and_keys() {
    // 8,000 ft string, 40 m elements, no rotation: x_crit (eq. 5.17) = 0.19 m « A = 1.5 m, so
    // the BHA must stick and slip twice per heave cycle (up and down) — Table 5. The counted
    // part, 12–60 s, holds exactly 4 cycles, so exactly 8 slips (a count: no tolerance).
    let study = study_with("simulation: (element_length: \"40 m\"),")
        .with_total_depth(8000.0 * 0.3048)
        .unwrap();
    let settings = study.simulation.clone();
    let r =
        simulation::simulate(&study, &settings, &regular(&study, 60.0, Rotation::None)).unwrap();
    assert_eq!(r.axial_slips, 8, "{:?}", r.slip_events);
    assert_eq!(r.slips_per_cycle, 2.0);
    // no rotation: the bit never turns
    assert_eq!(r.bit_stick_fraction, 1.0);
    // a slip reaches slip_velocity by definition, and by the Riemann-invariant bound
    // (simulation::bha_speed_bound) no more than the peak rig speed + c × largest strain
    let rig = study.heave.amplitude() * study.heave.angular_frequency();
    let bound = rig + r.axial_wave_speed_m_s * r.max_axial_strain;
    assert!(
        r.max_bha_axial_velocity_m_s > settings.slip_velocity
            && r.max_bha_axial_velocity_m_s < bound,
        "{} m/s, bound {bound} m/s",
        r.max_bha_axial_velocity_m_s
    );
    let v = serde_json::to_value(&r).unwrap();
    for key in RUN_KEYS {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    for e in v["slip_events"].as_array().unwrap() {
        assert!(e["slip_energy_j"].as_f64().unwrap() > 0.0, "{e}");
    }
    // ordinary runs stay lean: no node velocities
    assert!(v.get("node_velocities").is_none());
}

#[test]
fn rotation_stop_is_centred_on_the_phase() {
    // 12 s wave starting at a crest: mean sea level (going up) is at t = 9 s + k·12 s; the
    // first one at least half a stop (3 s) after the first period (12 s) is 21 s, so a 6 s
    // stop runs 18–24 s.
    let study = study_with("simulation: (element_length: \"40 m\"),")
        .with_total_depth(8000.0 * 0.3048)
        .unwrap();
    let settings = study.simulation.clone();
    let speed = 100.0 * PI / 30.0;
    let r = simulation::simulate(
        &study,
        &settings,
        &regular(
            &study,
            40.0,
            Rotation::Stop {
                speed,
                length: 6.0,
                phase: StopPhase::MeanSeaLevel,
            },
        ),
    )
    .unwrap();
    let (a, b) = r.stop_window_s.unwrap();
    assert!(
        (a - 18.0).abs() < 1e-9 && (b - 24.0).abs() < 1e-9,
        "{a} {b}"
    );
    let top: Vec<(f64, f64)> = r
        .series
        .time_s
        .iter()
        .copied()
        .zip(r.series.top_rpm.iter().copied())
        .collect();
    assert!(top
        .iter()
        .filter(|(t, _)| *t > 18.1 && *t < 23.9)
        .all(|(_, rpm)| *rpm == 0.0));
    assert!(top
        .iter()
        .filter(|(t, _)| *t < 17.9 || *t > 24.1)
        .all(|(_, rpm)| (*rpm - 100.0).abs() < 1e-9));
}

#[test]
fn same_seed_same_sea_and_jonswap_hs_tp() {
    let sea = Jonswap {
        significant_height: 3.0,
        peak_period: 12.0,
        gamma: 3.3,
        seed: 4,
        components: 200,
    };
    let a = jonswap_harmonics(&sea, &Rao::unity());
    let b = jonswap_harmonics(&sea, &Rao::unity());
    assert_eq!(a, b);
    let c = jonswap_harmonics(&Jonswap { seed: 5, ..sea }, &Rao::unity());
    assert_ne!(a, c);
    let heave = Heave::new(&Sea::Jonswap(sea), &Rao::unity());
    let again = Heave::new(&Sea::Jonswap(sea), &Rao::unity());
    // bit for bit
    for k in 0..200 {
        let t = k as f64 * 1.7;
        assert_eq!(
            heave.displacement(t).to_bits(),
            again.displacement(t).to_bits()
        );
    }
    // Spectrum of the synthesised record (after the fade-in). The 200 lines are spaced
    // Δω = 4.5·ω_p/200, so every cross term of y² repeats with the beat period 2π/Δω: over a
    // whole number of beat periods T the record's variance is Σ a²/2 but for the lines' own
    // (a²/2)·cos(2ωt + 2ε) terms, whose mean over T is at most 1/(ωT) and, with the random
    // phases, 1/(√2·ωT) rms. Tolerance: 3 × that rms on the variance, halved for Hs
    // (1.4e-4 here; measured +5e-5).
    let harmonics = jonswap_harmonics(&sea, &Rao::unity());
    let dw = harmonics[1].angular_frequency - harmonics[0].angular_frequency;
    let beat = 2.0 * PI / dw;
    let dt = beat / 1000.0;
    let record = 5.0 * beat;
    let y: Vec<f64> = (0..5000)
        .map(|k| heave.displacement(12.0 + k as f64 * dt))
        .collect();
    let lines = 4.0
        * harmonics
            .iter()
            .map(|h| h.amplitude.powi(2) / 2.0)
            .sum::<f64>()
            .sqrt();
    let hs = significant_height(&y);
    let w_min = harmonics[0].angular_frequency;
    eprintln!("synthesised Hs {hs:.6} m, lines {lines:.6} m");
    let variance: f64 = harmonics.iter().map(|h| h.amplitude.powi(2) / 2.0).sum();
    let rms = harmonics
        .iter()
        .map(|h| (h.amplitude.powi(2) / 2.0 / (2f64.sqrt() * h.angular_frequency * record)).powi(2))
        .sum::<f64>()
        .sqrt()
        / variance;
    eprintln!("Hs tolerance {:.2e}", 1.5 * rms);
    assert!(
        (hs / lines - 1.0).abs() < 0.5 * 3.0 * rms,
        "Hs {hs} vs {lines} (rms {rms:e})"
    );
    // the lines carry the JONSWAP energy between 0.5 and 5 ω_p, i.e. all of Hs = 3 m but the
    // tail above 5 ω_p, which for the ω⁻⁵ shape is at most (5/4)·(5⁻⁴ − 10⁻⁴) = 1.9e-3 of m₀
    // (of the 0.2…10 ω_p normalisation; the γ peak only lowers the tail's share): Hs lower
    // by at most 9.4e-4 (measured −6.3e-4)
    let tail = 1.25 * (5f64.powi(-4) - 10f64.powi(-4));
    assert!(
        lines / 3.0 - 1.0 <= 0.0 && lines / 3.0 - 1.0 > (1.0 - tail).sqrt() - 1.0,
        "the lines' Hs {lines}"
    );
    // Over whole beat periods the periodogram at a line is that line's a² (the others are
    // orthogonal there), so on the line frequencies its maximum is the line nearest the
    // spectral peak, and Tp is within Δω/2 of 12 s in frequency (1.1 %).
    let strongest = harmonics
        .iter()
        .max_by(|a, b| a.amplitude.total_cmp(&b.amplitude))
        .unwrap();
    let last = harmonics[harmonics.len() - 1].angular_frequency;
    let tp = peak_period(&y, dt, w_min, last, harmonics.len(), 0.0);
    eprintln!(
        "synthesised Tp {tp:.5} s, strongest line {:.5} s",
        2.0 * PI / strongest.angular_frequency
    );
    assert!(
        (tp * strongest.angular_frequency / (2.0 * PI) - 1.0).abs() < 1e-9,
        "Tp {tp}"
    );
    assert!(
        (2.0 * PI / tp - 2.0 * PI / 12.0).abs() <= 0.5 * dw,
        "Tp {tp}"
    );
    // a constant RAO of 0.5 halves the heave
    let half = Heave::new(
        &Sea::Jonswap(sea),
        &Rao::Table(vec![(5.0, 0.5), (20.0, 0.5)]),
    );
    let yh: Vec<f64> = (0..5000)
        .map(|k| half.displacement(12.0 + k as f64 * dt))
        .collect();
    assert!((significant_height(&yh) / hs - 0.5).abs() < 1e-9);
}

#[test]
fn bad_simulation_settings_name_the_field() {
    // every one of these is rejected when the study is loaded, before any simulation
    let rejected = |extra: &str, overrides: &[String]| -> String {
        let text = THESIS_STUDY.trim_end().trim_end_matches(')').to_string() + extra + ")";
        match load_text(&text, "test study", None, overrides) {
            Ok(_) => panic!("`{extra}` {overrides:?} was accepted"),
            Err(e) => e.to_string(),
        }
    };
    let settings_error = |extra: &str| rejected(extra, &[]);
    // 6000 m is outside the hard envelope (0, 1000] m of an element …
    let e = settings_error("simulation: (element_length: \"6000 m\"),");
    assert!(
        e.contains("simulation.element_length") && e.contains("(0, 1000] m"),
        "{e}"
    );
    // … so the string-length check needs a string shorter than 1000 m: a 400 m well
    // (vertical to 100 m, 150 m of build to 10°, 150 m tangent)
    let e = rejected(
        "simulation: (element_length: \"500 m\"),",
        &["well=JShape(kick_off: \"100 m\", build_rate: \"2 deg/30 m\", sail_angle: \"10 deg\", total_depth: \"400 m\")".to_string()],
    );
    assert!(
        e.contains("simulation.element_length") && e.contains("longer than the string (400.0 m)"),
        "{e}"
    );
    let e = settings_error("simulation: (time_step: \"0.01 s\"),");
    assert!(
        e.contains("simulation.time_step")
            && e.contains("stability limit")
            && e.contains("use at most"),
        "{e}"
    );
    let e = settings_error("simulation: (static_friction: 0.2, kinetic_friction: 0.3),");
    assert!(
        e.contains("simulation.kinetic_friction")
            && e.contains("0.3")
            && e.contains("must not exceed"),
        "{e}"
    );
    let e = settings_error("simulation: (jonswap: (significant_height: \"-3 m\")),");
    assert!(
        e.contains("simulation.jonswap.significant_height") && e.contains("(0, 40] m"),
        "{e}"
    );
    let e = settings_error("simulation: (jonswap: (peak_period: \"-12 s\")),");
    assert!(e.contains("simulation.jonswap.peak_period"), "{e}");
    let e = settings_error("simulation: (jonswap: (gamma: -1.0)),");
    assert!(
        e.contains("simulation.jonswap.gamma") && e.contains("-1"),
        "{e}"
    );
    // the vessel's RAO is given once, for the simulator too
    let e = settings_error("simulation: (rao: [(\"10 s\", 1.0), (\"8 s\", 0.9)]),");
    assert!(
        e.contains("simulation.rao") && e.contains("operability.rao"),
        "{e}"
    );
    let e = settings_error("simulation: (elemnt_length: \"10 m\"),");
    assert!(e.contains("elemnt_length"), "{e}");
}

#[test]
fn bad_run_specifications() {
    let study = base();
    let sea = Jonswap {
        significant_height: 3.0,
        peak_period: 12.0,
        gamma: 3.3,
        seed: 1,
        components: 200,
    };
    let check = |spec: RunSpec| check_run(&spec, "test").unwrap_err().to_string();
    let stop = Rotation::Stop {
        speed: 10.0,
        length: 30.0,
        phase: StopPhase::MeanSeaLevel,
    };
    let e = check(regular(&study, 20.0, stop));
    assert!(
        e.contains("--rotation") && e.contains("longer than the run"),
        "{e}"
    );
    let e = check(RunSpec {
        sea: Sea::Jonswap(Jonswap {
            significant_height: -1.0,
            ..sea
        }),
        ..regular(&study, 20.0, Rotation::None)
    });
    assert!(e.contains("--hs"), "{e}");
    let e = check(RunSpec {
        sea: Sea::Jonswap(Jonswap {
            peak_period: -1.0,
            ..sea
        }),
        ..regular(&study, 20.0, Rotation::None)
    });
    assert!(e.contains("--tp"), "{e}");
    let e = check(RunSpec {
        sea: Sea::Jonswap(Jonswap { gamma: -2.0, ..sea }),
        ..regular(&study, 20.0, Rotation::None)
    });
    assert!(e.contains("--gamma"), "{e}");
    let e = check(regular(&study, -5.0, Rotation::None));
    assert!(e.contains("--duration"), "{e}");
}

#[test]
fn default_settings_are_the_documented_ones() {
    let d = SimulationSettings::defaults(0.18);
    assert_eq!(d.element_length, 50.0);
    assert_eq!(d.jonswap.gamma, 3.3);
}

// ---- energy balance with friction and damping ----

/// Round-off bound of a run's energy ledger: each of the ledger's sums takes at most one
/// rounding (2.2e-16 of the throughput) per step and term; ten terms.
fn ledger_round_off(steps: u64) -> f64 {
    10.0 * steps as f64 * f64::EPSILON
}

#[test]
fn energy_balance_closes_with_friction_and_damping() {
    // heave work + top-drive work = stored change + friction loss + damping loss, per run.
    // The ledger is exact in exact arithmetic (integrator module docs: Eₙ₊₁ − Eₙ is the
    // top's trapezoid work plus the non-elastic forces' work at the step's mean velocity),
    // so only round-off is left: ledger_round_off(steps) of the throughput (measured
    // 3e-15 without rotation and 1e-16 at 60 rpm, against a bound of 2e-11).
    let study = study_with("simulation: (element_length: \"40 m\"),")
        .with_total_depth(8000.0 * 0.3048)
        .unwrap();
    for rpm in [0.0, 60.0] {
        let rotation = if rpm > 0.0 {
            Rotation::Constant {
                speed: rpm * PI / 30.0,
            }
        } else {
            Rotation::None
        };
        let r = simulation::simulate(&study, &study.simulation, &regular(&study, 60.0, rotation))
            .unwrap();
        let e = r.energy;
        let work = e.heave_work_j + e.top_drive_work_j;
        let spent = e.stored_end_j - e.stored_start_j + e.friction_loss_j + e.damping_loss_j;
        let throughput = e.heave_work_j.abs()
            + e.top_drive_work_j.abs()
            + e.friction_loss_j
            + e.damping_loss_j
            + e.stored_start_j
            + e.stored_end_j;
        eprintln!(
            "{rpm} rpm: work {work:.6e} J, stored change + losses {spent:.6e} J ({:+.1e} of the throughput) {e:?}",
            (work - spent) / throughput
        );
        assert!(
            (work - spent).abs() < ledger_round_off(r.steps) * throughput,
            "{rpm} rpm: {e:?}"
        );
        assert!((e.residual_j - (work - spent)).abs() <= 1e-9 * throughput);
        // both losses take energy; with rotation the top drive does work, without it none
        assert!(e.friction_loss_j > 0.0 && e.damping_loss_j > 0.0, "{e:?}");
        assert_eq!(e.top_drive_work_j == 0.0, rpm == 0.0, "{e:?}");
        // the string holds far less than passed through it: nearly all the heave's work is
        // lost to the wall
        assert!(e.friction_loss_j > 0.8 * work, "{e:?}");
    }
}

#[test]
fn steady_rotation_losses_match_the_hand_calculation() {
    // A 1000 m uniform pipe, 20 elements, every node on the wall with N = 2 kN at r = 0.0889 m,
    // turned at 120 rpm with no heave; the run starts in the steady rotating state. Hand:
    // friction takes μ·ΣN·ω·r per second, the mass-proportional damping c·ΣI·ω² with
    // c = 2ζ·ω₁,t (ω₁,t = π·c_t/(2L)), and the top drive does the sum.
    let n = 20;
    let (mu, normal, r, zeta) = (0.2, 2000.0, 0.0889, 0.05);
    let mut model = steel_pipe(1000.0, n);
    model.normal_force = vec![normal; n];
    model.contact_radius = vec![r; n];
    let mut settings = SimulationSettings::defaults(mu);
    settings.torsional_damping_ratio = zeta;
    let omega = 120.0 * PI / 30.0;
    let spec = RunSpec {
        duration: 20.0,
        rotation: Rotation::Constant { speed: omega },
        sea: Sea::Regular(Wave {
            height: 0.0,
            period: 12.0,
        }),
        drive_md: None,
        trapped_torque: Default::default(),
    };
    let dt = 0.9 * model.stability_limit();
    let res = simulation::run_model(&model, &settings, &spec, dt, "rotation").unwrap();
    let e = res.energy;
    let duration = res.steps as f64 * dt;
    let c = 2.0 * zeta * PI * model.torsional_wave_speed / (2.0 * 1000.0);
    let friction = mu * normal * n as f64 * r * omega * duration;
    let damping = c * model.inertia.iter().sum::<f64>() * omega * omega * duration;
    // Error model: the damping acts at the end velocity and the friction impulse is solved
    // with the damped masses Ĩ = I·(1 + c·Δt) (integrator module docs), so the start state
    // (each element twisted by μ·N·r + c·I·ω of every node below it) is the scheme's own
    // steady state: every step turns each node at exactly ω, and the losses are the
    // continuous ones to round-off, ledger_round_off(steps) (measured −3.4e-14 and 0).
    let tolerance = ledger_round_off(res.steps);
    eprintln!(
        "friction {:.2} J vs {friction:.2} J ({:+.1e}); damping {:.2} J vs {damping:.2} J ({:+.1e}); tolerance {tolerance:.1e}",
        e.friction_loss_j,
        e.friction_loss_j / friction - 1.0,
        e.damping_loss_j,
        e.damping_loss_j / damping - 1.0
    );
    assert!(
        (e.friction_loss_j / friction - 1.0).abs() < tolerance,
        "{e:?}"
    );
    assert!(
        (e.damping_loss_j / damping - 1.0).abs() < tolerance,
        "{e:?}"
    );
    // and the string stays in it: the bit turns at the surface speed throughout
    assert!(
        (res.max_bit_rpm - 120.0).abs() < 1e-9 && res.bit_stick_fraction == 0.0,
        "{} rpm",
        res.max_bit_rpm
    );
    assert_eq!(e.heave_work_j, 0.0);
    let spent = e.stored_end_j - e.stored_start_j + e.friction_loss_j + e.damping_loss_j;
    assert!((e.top_drive_work_j / spent - 1.0).abs() < ledger_round_off(res.steps));
}

// ---- Coulomb friction against closed forms ----

#[test]
fn single_mass_stick_slip_matches_the_closed_form() {
    // A mass m = 100 kg on a spring k = 1e4 N/m whose end is dragged at V = 0.01 m/s, on a
    // wall with N = 1 kN, μ_s = 0.3, μ_k = 0.2 (the simulator's friction law with a Stribeck
    // velocity of 1e-9 m/s: a step from μ_s to μ_k; its integrator on a one-node model).
    //
    // Hand: stuck, the spring's stretch s grows at V until k·s = μ_s·N. Sliding under μ_k·N,
    // m·s̈ = −(k·s − μ_k·N) with s(0) = s_eq + A, ṡ(0) = V, where s_eq = μ_k·N/k and
    // A = (μ_s − μ_k)·N/k = 0.01 m; so s − s_eq = A·cos(ωt) + (V/ω)·sin(ωt), ω = √(k/m) = 10
    // rad/s, and the mass moves at ẋ = V − ṡ = V·(1 − cos θ) + A·ω·sin θ, θ = ωt. It stops
    // again where tan(θ/2) = −A·ω/V, θ_s = 2π − 2·atan(A·ω/V), and there s − s_eq = −A
    // exactly (cos θ_s, sin θ_s from tan(θ_s/2)): every slip drops the stretch by
    // 2A = 2(μ_s − μ_k)·N/k. The mass slides 2A + V·θ_s/ω = 0.023341 m (2A = 0.02 m the slip
    // length as V → 0), and stays stuck until the stretch has grown back by 2A: 2A/V = 2 s.
    let (m, k, normal, mu_s, mu_k, v) = (100.0, 1e4, 1000.0, 0.3, 0.2, 0.01);
    let mut model = LumpedString::uniform(1.0, 1, k, 1.0, m, 1.0);
    model.mass = vec![m];
    model.axial_stiffness = vec![k];
    model.normal_force = vec![normal];
    model.contact_radius = vec![0.1];
    let law = FrictionLaw {
        static_friction: mu_s,
        kinetic_friction: mu_k,
        stribeck_velocity: 1e-9,
        stribeck_exponent: 1.0,
        viscous: 0.0,
    };
    let dt = 5e-4;
    let mut sim = Integrator::new(&model, law, dt, 0.0, 0.0);
    let a = (mu_s - mu_k) * normal / k;
    let omega = (k / m).sqrt();
    let slip_time = (2.0 * PI - 2.0 * (a * omega / v).atan()) / omega;
    let slip_length = 2.0 * a + v * slip_time;
    let stick_time = 2.0 * a / v;
    let (mut t, mut moving) = (0.0, false);
    let (mut start_t, mut start_x, mut stuck_at) = (0.0, 0.0, None);
    let (mut slips, mut sticks) = (Vec::new(), Vec::new());
    while t < 10.0 {
        sim.step(v * t, 0.0, false);
        t += dt;
        let now = sim.v[0] != 0.0;
        if now && !moving {
            start_t = t - dt;
            start_x = sim.u[0] - dt * sim.v[0];
            if let Some(s) = stuck_at {
                sticks.push(start_t - s);
            }
        }
        if !now && moving {
            slips.push((sim.u[0] - start_x, t - start_t));
            stuck_at = Some(t);
        }
        moving = now;
    }
    // Error model: each transition is found within one step, so a stick or a slip lasts
    // up to 2Δt longer (measured +2Δt for the sticks, +1.8Δt for the slips, at Δt = 1e-3,
    // 5e-4, 2.5e-4 s); the break-away stretch overshoots by up to V·Δt, which lengthens the
    // slip by 2V·Δt, and the slip's end by another V·Δt: 3V·Δt in all (measured 2.95 V·Δt,
    // first order in Δt). Tolerances: 1.5 × those.
    eprintln!("slips (length, time) {slips:?} vs ({slip_length:.6} m, {slip_time:.6} s); sticks {sticks:?} vs {stick_time} s");
    assert!(slips.len() >= 3 && sticks.len() >= 2, "{slips:?}");
    for (length, time) in &slips {
        assert!(
            (length - slip_length).abs() < 1.5 * 3.0 * v * dt,
            "slip length {length} vs {slip_length}"
        );
        assert!(
            (time - slip_time).abs() < 1.5 * 2.0 * dt,
            "slip time {time} vs {slip_time}"
        );
    }
    for s in &sticks {
        assert!(
            (s - stick_time).abs() < 1.5 * 2.0 * dt,
            "stick time {s} vs {stick_time}"
        );
    }
}

#[test]
fn slip_energy_and_acceleration_of_a_single_mass_in_the_heave() {
    // The single mass of the closed-form test (m = 100 kg, k = 1e4 N/m, now N = 10 kN, so
    // A = (μ_s − μ_k)·N/k = 0.1 m, s_eq = μ_k·N/k = 0.2 m, ω = 10 rad/s) hung in a slow
    // regular heave (2 m, 60 s: top speed V ≤ A_h·ω_h = 0.105 m/s, nearly constant over a
    // 0.33 s slip), through the whole run loop.
    //
    // Slip energy (RunResult docs): the stretch s − s_eq = A·cos θ + (V/ω)·sin θ swings from
    // +R to −R, R = √(A² + (V/ω)²), so the strain energy ½k·s² falls by
    // ½k·((s_eq + R)² − (s_eq − R)²) = 2·k·s_eq·R = 2·μ_k·N·R ≈ 402 J.
    // Acceleration: ẍ = A·ω²·cos θ + V·ω·sin θ, at most R·ω²; its mean over the 20 ms window
    // τ is at most that, and at least R·ω²·sin(ωτ/2)/(ωτ/2) (0.9983 ×).
    // Slip length: 2A + V·t_s with t_s = (π + 2·atan(V/(Aω)))/ω (closed-form test).
    let (m, k, normal, mu_s, mu_k) = (100.0, 1e4, 1e4, 0.3, 0.2);
    let mut model = LumpedString::uniform(1.0, 1, k, 1.0, m, 1.0);
    model.mass = vec![m];
    model.axial_stiffness = vec![k];
    model.normal_force = vec![normal];
    model.contact_radius = vec![0.1];
    // a 1000 m "element" with the wave speed that goes with it (c = Δl·√(k/m)), so that the
    // strains and the BHA speed bound are those of a real string
    model.node_md = vec![1000.0];
    model.length = 1000.0;
    model.axial_wave_speed = 1000.0 * (k / m).sqrt();
    let mut settings = SimulationSettings::defaults(mu_s);
    settings.kinetic_friction = mu_k;
    settings.stribeck_velocity = 1e-9;
    settings.stribeck_exponent = 1.0;
    settings.axial_damping_ratio = 0.0;
    settings.torsional_damping_ratio = 0.0;
    let wave = Wave {
        height: 2.0,
        period: 60.0,
    };
    let spec = RunSpec {
        duration: 60.0,
        rotation: Rotation::None,
        sea: Sea::Regular(wave),
        drive_md: None,
        trapped_torque: Default::default(),
    };
    let dt = 1e-4;
    let r = simulation::run_model(&model, &settings, &spec, dt, "mass").unwrap();
    let (a, s_eq, omega) = (
        (mu_s - mu_k) * normal / k,
        mu_k * normal / k,
        (k / m).sqrt(),
    );
    let w_h = wave.angular_frequency();
    let top_speed = |t: f64| wave.amplitude() * w_h * (w_h * t).sin().abs();
    // Error model: V changes during a slip (the top accelerates at up to A_h·ω_h² = 0.011
    // m/s², a force m·0.011 = 1.1 N against the (μ_s − μ_k)·N = 1 kN that drives the slip),
    // which moves the swing by up to 1.1e-3 of R (measured +4e-5 … +5.3e-4, the largest where
    // V is smallest and its change largest); the first sliding step still at μ_s, 2.5e-4.
    // Tolerance: 1.5 × their sum.
    let tolerance = 1.5 * (m * wave.amplitude() * w_h * w_h / ((mu_s - mu_k) * normal) + 2.5e-4);
    assert!(r.axial_slips >= 8, "{:?}", r.slip_events);
    let mut largest: f64 = 0.0;
    for e in &r.slip_events {
        let speed = top_speed(e.start_s);
        let radius = (a * a + (speed / omega).powi(2)).sqrt();
        let energy = 2.0 * mu_k * normal * radius;
        let length = 2.0 * a + speed * (PI + 2.0 * (speed / (a * omega)).atan()) / omega;
        largest = largest.max(radius);
        eprintln!(
            "slip at {:.2} s: {:.3} J vs {energy:.3} J ({:+.1e}), {:+.5} m vs {length:.5} m",
            e.start_s,
            e.slip_energy_j,
            e.slip_energy_j / energy - 1.0,
            e.size_m
        );
        assert!((e.slip_energy_j / energy - 1.0).abs() < tolerance, "{e:?}");
        assert!((e.size_m.abs() / length - 1.0).abs() < tolerance, "{e:?}");
    }
    let max_energy = r
        .slip_events
        .iter()
        .map(|e| e.slip_energy_j)
        .fold(0.0, f64::max);
    assert_eq!(r.max_slip_energy_j, max_energy);
    assert!(max_energy > 2.0 * mu_k * normal * a * 1.002);
    // the strain energy falls from ½k·(s_eq + R)²: check the scale against s_eq
    assert!(s_eq > largest);
    // Acceleration, error model: the Karnopp stop ends a slip within one step, so the
    // window's velocity change is off by up to one step's R·ω²·Δt: R·ω²·Δt/τ relative
    // (measured +0.46 % at Δt = 1e-4 s, +0.21 % at 5e-5 s: first order). Tolerance: 1.5 ×.
    let window = simulation::ACCELERATION_WINDOW_S;
    let peak = largest * omega * omega;
    let low = peak * (omega * window / 2.0).sin() / (omega * window / 2.0);
    let high = peak * (1.0 + 1.5 * dt / window);
    eprintln!(
        "max BHA acceleration {:.4} m/s², hand {low:.4} … {high:.4} m/s²",
        r.max_bha_axial_acceleration_m_s2
    );
    assert!(
        r.max_bha_axial_acceleration_m_s2 > low && r.max_bha_axial_acceleration_m_s2 < high,
        "{}",
        r.max_bha_axial_acceleration_m_s2
    );
}

#[test]
fn steady_rotation_drag_reduction_matches_fig_5() {
    // Thesis section 2.6.2, Fig. 5: the friction vector opposes the contact's velocity
    // vector, so a string sliding axially at v_a while turning at ω keeps the axial share
    // v_a/√(v_a² + (ω·r)²) of its drag μ·ΣN (mechanics::stick_slip::drag_reduction). Its
    // example: v_a = 1.5·2π/12 = 0.785 m/s (the 3 m / 12 s wave's peak), 7 in contact,
    // 100 rpm: 35.5 % less drag. Simulated: a stiff 4-node string (1e10 N/m links, a 1e7 N/m
    // top spring) pushed down at v_a and turned at 100 rpm, Coulomb μ = 0.18, N = 10 kN per
    // node; the mean top force over 30–60 s is the steady axial drag.
    let (mu, r, v_a, rpm) = (0.18, 0.0889, 1.5 * 2.0 * PI / 12.0, 100.0);
    let omega = rpm * PI / 30.0;
    let n = 4;
    let mut model = LumpedString::uniform(40.0, n, 1e10, 1e6, 100.0, 1.0);
    model.mass = vec![1000.0; n];
    model.inertia = vec![1000.0 * r * r; n];
    model.axial_stiffness[0] = 1e7;
    model.torsional_stiffness = vec![1e7; n];
    model.normal_force = vec![10_000.0; n];
    model.contact_radius = vec![r; n];
    let dt = 0.9 * model.stability_limit();
    let mut sim = Integrator::new(&model, FrictionLaw::coulomb(mu), dt, 0.0, 0.0);
    let (mut t, mut sum, mut count) = (0.0, 0.0, 0u64);
    let (mut low, mut high) = (f64::INFINITY, f64::NEG_INFINITY);
    while t < 60.0 {
        sim.step(v_a * t, omega * t, false);
        t += dt;
        if t > 30.0 {
            sum -= sim.top_tension;
            count += 1;
            low = low.min(-sim.top_tension);
            high = high.max(-sim.top_tension);
        }
    }
    let drag = sum / count as f64;
    let simulated = 1.0 - drag / (mu * 4.0 * 10_000.0);
    let fig5 = stickslip::mechanics::stick_slip::drag_reduction(&[1.0], &[r], v_a, rpm);
    // Error model: the friction direction of the contact update is exact in the steady
    // state but for the expansion's O((ε/|w|)³) ≈ 2e-9 (ε/|w| = Δt·μN/(m|w|) = 1.2e-3), and
    // the mean over T = 30 s of the remaining axial ringing (±0.4 N at ω ≈ 50 rad/s) is at
    // most its amplitude/(ω·T) ≈ 3e-4 N, 4e-8 of μ·ΣN. Measured +2.4e-8. Tolerance 1e-7.
    let ringing = 0.5 * (high - low) / (50.0 * 30.0) / (mu * 4.0 * 10_000.0);
    eprintln!("drag reduction simulated {simulated:.8}, Fig. 5 {fig5:.8} ({:+.1e}; ringing bound {ringing:.1e})", simulated - fig5);
    assert!((fig5 - 0.3552).abs() < 1e-4, "{fig5}");
    assert!((simulated - fig5).abs() < 1e-7, "{simulated} vs {fig5}");
}

// ---- the run's self-checks ----

/// The short coarse study (8,000 ft, 40 m elements), its model and time step.
fn short_model() -> (Study, LumpedString, f64) {
    let study = study_with("simulation: (element_length: \"40 m\"),")
        .with_total_depth(8000.0 * 0.3048)
        .unwrap();
    let (model, dt) = simulation::prepare(&study, &study.simulation).unwrap();
    (study, model, dt)
}

/// The divergence of a failed run, and when.
fn diverged(r: Result<simulation::RunResult, SimulationError>) -> (Divergence, f64, String) {
    match r {
        Err(e @ SimulationError::Diverged { .. }) => {
            let message = e.to_string();
            match e {
                SimulationError::Diverged { what, at_s, .. } => (what, at_s, message),
                _ => unreachable!(),
            }
        }
        Err(e) => panic!("expected a divergence, got {e}"),
        Ok(r) => panic!(
            "expected a divergence, got a result with {} slips",
            r.axial_slips
        ),
    }
}

#[test]
fn a_step_above_the_stability_limit_stops_before_the_run() {
    let (study, model, _) = short_model();
    let limit = model.stability_limit();
    let spec = regular(&study, 30.0, Rotation::None);
    let (what, at, message) = diverged(simulation::run_model(
        &model,
        &study.simulation,
        &spec,
        1.5 * limit,
        "unstable",
    ));
    assert_eq!(
        what,
        Divergence::TimeStep {
            time_step_s: 1.5 * limit,
            limit_s: limit
        }
    );
    assert_eq!(at, 0.0);
    assert!(
        message.contains("diverged at t = 0.000 s")
            && message.contains("stability limit")
            && message.contains("use a time step of at most"),
        "{message}"
    );
    // the JSON names of the divergence
    let v = serde_json::to_value(what).unwrap();
    assert_eq!(v["kind"], "time_step");
    assert!(v.get("limit_s").is_some());
}

#[test]
fn an_energy_source_stops_the_run() {
    // A negative kinetic friction factor (past the input checks, through the struct) makes
    // friction push the string along: the ledger's friction loss turns negative and the run
    // stops at the next output sample with what went wrong and what to change.
    let (study, model, dt) = short_model();
    let spec = regular(&study, 30.0, Rotation::None);
    let mut settings = study.simulation.clone();
    settings.kinetic_friction = -0.05;
    let (what, at, message) = diverged(simulation::run_model(
        &model, &settings, &spec, dt, "source",
    ));
    assert!(
        matches!(
            what,
            Divergence::NegativeLoss {
                loss: Loss::Friction,
                ..
            }
        ),
        "{what:?}"
    );
    assert!(at > 0.0 && at < 1.0, "{at}");
    assert!(
        message.contains("friction gave the string") && message.contains("μ_s ≥ μ_k ≥ 0"),
        "{message}"
    );
    // so does a negative damping ratio, at the first sample after the start
    let mut settings = study.simulation.clone();
    settings.axial_damping_ratio = -0.01;
    let (what, at, _) = diverged(simulation::run_model(
        &model, &settings, &spec, dt, "source",
    ));
    assert!(
        matches!(
            what,
            Divergence::NegativeLoss {
                loss: Loss::Damping,
                ..
            }
        ),
        "{what:?}"
    );
    let every = (settings.output_interval / dt).round();
    assert!((at - every * dt).abs() < 1e-12, "{at}");
    // with the energy checked only every 10 s, the runaway BHA trips the speed bound first
    let mut settings = study.simulation.clone();
    settings.kinetic_friction = -0.5;
    settings.output_interval = 10.0;
    let (what, _, message) = diverged(simulation::run_model(&model, &settings, &spec, dt, "fast"));
    let Divergence::BhaSpeed {
        speed_m_s,
        bound_m_s,
    } = what
    else {
        panic!("{what:?}");
    };
    assert!(speed_m_s > bound_m_s, "{what:?}");
    assert!(
        message.contains("faster than the elastic string allows"),
        "{message}"
    );
}

#[test]
fn a_non_finite_state_stops_the_run() {
    let (study, mut model, dt) = short_model();
    let middle = model.len() / 2;
    model.mass[middle] = f64::NAN;
    let (what, _, message) = diverged(simulation::run_model(
        &model,
        &study.simulation,
        &regular(&study, 30.0, Rotation::None),
        dt,
        "nan",
    ));
    assert!(matches!(what, Divergence::NonFinite { .. }), "{what:?}");
    assert!(message.contains("not a finite number"), "{message}");
    let v = serde_json::to_value(what).unwrap();
    assert_eq!(v["kind"], "non_finite");
}

#[test]
fn an_absurd_heave_is_refused_by_the_simulator_itself() {
    // A 1e9 m wave, which the input layer refuses (heave.height ≤ 40 m), through the library:
    // the first output sample finds the top element strained by about the rig's travel over
    // the element, far beyond the elastic limit 1.2 GPa / 200 GPa = 6e-3, and no result is
    // returned.
    let (study, _, _) = short_model();
    let absurd = study.with_wave(Wave {
        height: 1e9,
        period: 12.0,
    });
    let spec = regular(&absurd, 30.0, Rotation::None);
    let (what, at, message) = diverged(simulation::simulate(&absurd, &absurd.simulation, &spec));
    let Divergence::Strain {
        strain,
        limit,
        md_m,
    } = what
    else {
        panic!("{what:?}");
    };
    assert_eq!(limit, 6e-3);
    assert!(strain > 1e3 && md_m < 40.0 + 1e-9, "{what:?}");
    assert!(at < 0.1, "{at}");
    assert!(
        message.contains("beyond the elastic limit") && message.contains("heave.height"),
        "{message}"
    );
    assert_eq!(serde_json::to_value(what).unwrap()["kind"], "strain");
}

// ---- what the hydraulics and the report read ----

#[test]
fn node_velocities_on_request() {
    let (study, model, _) = short_model();
    let spec = regular(&study, 20.0, Rotation::None);
    let r = simulation::simulate_with(
        &study,
        &study.simulation,
        &spec,
        RunOptions {
            node_velocities: true,
        },
    )
    .unwrap();
    let nv = r.node_velocities.as_ref().unwrap();
    // the top (MD 0) and every node to the bit, each sampled like the time series
    assert_eq!(nv.node_md_m.len(), model.len() + 1);
    assert_eq!(nv.node_md_m[0], 0.0);
    assert!((nv.node_md_m[model.len()] - study.total_depth).abs() < 1e-9);
    assert_eq!(nv.velocity_m_s.len(), model.len() + 1);
    assert_eq!(nv.time_s, r.series.time_s);
    for row in &nv.velocity_m_s {
        assert_eq!(row.len(), r.series.time_s.len());
    }
    // the bit's row is the BHA's velocity, positive down instead of up
    for (v, bha) in nv.velocity_m_s[model.len()]
        .iter()
        .zip(&r.series.bha_velocity_m_s)
    {
        assert_eq!(*v, -bha);
    }
    // the top's is the rig's over the step: Y = A·cos(ω·t) (eq. 5.22 from a crest), so
    // −(Y(t + Δt) − Y(t))/Δt = A·ω·sin(ω·(t + Δt/2))·sinc(ωΔt/2), within (ωΔt)²/24 of
    // A·ω·sin(ω·(t + Δt/2)) (2e-10 relative here)
    let (a, w, dt) = (
        study.heave.amplitude(),
        study.heave.angular_frequency(),
        r.time_step_s,
    );
    for (t, v) in nv.time_s.iter().zip(&nv.velocity_m_s[0]) {
        let hand = a * w * (w * (t + dt / 2.0)).sin();
        assert!(
            (v - hand).abs() < a * w * (w * dt).powi(2) / 24.0 + 1e-12,
            "t {t}: {v} vs {hand}"
        );
    }
    let v = serde_json::to_value(&r).unwrap();
    assert!(v["node_velocities"]["velocity_m_s"].is_array());
    // the same run without the request is the same but for them
    let plain = simulation::simulate(&study, &study.simulation, &spec).unwrap();
    assert!(plain.node_velocities.is_none());
    assert_eq!(plain.slip_events, r.slip_events);
}

// ---- the binary ----

use crate::util::{scratch as tmp, stickslip_in as stickslip};

/// A short, coarse study for CLI runs: 8,000 ft, 40 m elements.
const SHORT: [&str; 4] = [
    "--set",
    "well.total_depth=\"8000 ft\"",
    "--set",
    "simulation=(element_length: \"40 m\")",
];

#[test]
fn cli_run_json_keys_and_csv() {
    let d = tmp("run");
    let mut args = vec![
        "simulate",
        "--rpm",
        "60",
        "--duration",
        "30 s",
        "--json",
        "--csv",
        "series.csv",
    ];
    args.extend(SHORT);
    let (code, out, err) = stickslip(&args, &d);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    for key in RUN_KEYS {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    assert_eq!(v["elements"], 62);
    let csv = std::fs::read_to_string(d.join("series.csv")).unwrap();
    assert!(
        csv.starts_with("time_s,heave_m,"),
        "{}",
        &csv[..40.min(csv.len())]
    );
    // a row every round(0.05 s / Δt) steps, from step 0: ⌈steps / every⌉ rows + the header
    let dt = v["time_step_s"].as_f64().unwrap();
    let steps = v["steps"].as_u64().unwrap();
    let every = ((0.05 / dt).round() as u64).max(1);
    assert_eq!(csv.lines().count() as u64, steps.div_ceil(every) + 1);
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn cli_sweep_json_has_the_quasi_static_rpm() {
    let d = tmp("sweep");
    let mut args = vec![
        "simulate",
        "--sweep-rpm",
        "0:100:50",
        "--duration",
        "30 s",
        "--json",
    ];
    args.extend(SHORT);
    let (code, out, err) = stickslip(&args, &d);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let sweep = v["sweep"].as_array().unwrap();
    assert_eq!(sweep.len(), 3);
    for p in sweep {
        for key in [
            "rpm",
            "slips_per_cycle",
            "max_bha_axial_velocity_m_s",
            "max_bha_axial_acceleration_m_s2",
            "max_slip_energy_j",
        ] {
            assert!(p.get(key).is_some(), "missing {key}");
        }
    }
    // Table 5, 8,000 ft: both windows finite, so both minimum RPMs are numbers
    assert!(v["quasi_static_min_rpm_t1"].as_f64().unwrap() > 0.0);
    assert!(v["quasi_static_min_rpm_t2"].as_f64().unwrap() > 0.0);
    // no progress bar when stderr is not a terminal
    assert!(err.is_empty(), "{err}");
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn cli_bad_input_exits_1_and_writes_nothing() {
    let d = tmp("bad");
    let cases: Vec<(Vec<&str>, &[&str])> = vec![
        (
            vec![
                "--rotation",
                "stop:40s@msl",
                "--rpm",
                "100",
                "--duration",
                "30 s",
            ],
            &["--rotation", "longer than the run"],
        ),
        (
            vec!["--rotation", "stop:6s@noon", "--rpm", "100"],
            &["--rotation", "unknown phase"],
        ),
        (
            vec!["--sea", "jonswap", "--hs", "-3 m"],
            &["--hs", "-3 m", "(0, 40] m"],
        ),
        (
            vec!["--sea", "jonswap", "--tp", "-12 s"],
            &["--tp", "-12 s", "[1, 40] s"],
        ),
        (
            vec!["--sea", "jonswap", "--gamma", "-1"],
            &["--gamma", "-1"],
        ),
        (
            vec!["--sweep-rpm", "0:100"],
            &["--sweep-rpm", "FROM:TO:STEP"],
        ),
        (vec!["--duration", "10 m"], &["--duration", "time"]),
        (
            vec!["--set", "simulation=(element_length: \"-5 m\")"],
            &["simulation.element_length", "-5 m"],
        ),
        (
            vec!["--drive-md", "-100 m"],
            &["--drive-md", "-100 m", "from 0 m"],
        ),
        (
            vec!["--drive-md", "9000 m"],
            &["--drive-md", "9000 m", "5486.4 m"],
        ),
        (vec!["--drive-md", "NaN m"], &["--drive-md", "NaN"]),
        (vec!["--drive-md", "100 s"], &["--drive-md", "100 s"]),
        (
            vec!["--trapped-torque", "half"],
            &["--trapped-torque", "half"],
        ),
        (
            vec!["--set", "simulation=(time_step: \"1 s\")"],
            &["simulation.time_step", "stability limit", "use at most"],
        ),
        (
            vec![
                "--set",
                "simulation=(static_friction: 0.1, kinetic_friction: 0.2)",
            ],
            &["simulation.kinetic_friction", "must not exceed"],
        ),
        (
            vec![
                "--set",
                "simulation=(rao: [(\"10 s\", 1.0), (\"5 s\", 1.0)])",
            ],
            &["simulation.rao", "operability.rao"],
        ),
    ];
    for (extra, needles) in cases {
        let mut args = vec!["simulate", "--csv", "out.csv"];
        args.extend(extra.iter().copied());
        let (code, _, err) = stickslip(&args, &d);
        assert_eq!(code, 1, "{args:?}: {err}");
        for n in needles {
            assert!(err.contains(n), "{args:?}: `{n}` not in {err}");
        }
        assert!(!d.join("out.csv").exists(), "{args:?} wrote a file");
    }
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn tapered_lumped_torsion_matches_the_vibration_layer() {
    // The lumped torsion against the vibration layer's continuous model (chapter 6, transfer
    // of the exact wave solution across sections): the base case's DC 300 ft × 7 in × 2.25 in
    // below 17,700 ft of 5.5 in DP, top fixed, bit free, steel ρ = 7850 kg/m³, G = 79.3 GPa.
    use stickslip::mechanics::vibration::{
        BitCondition, TopCondition, TorsionalSection, TorsionalString,
    };
    let polar =
        |od: f64, id: f64| PI / 32.0 * ((od * 0.0254f64).powi(4) - (id * 0.0254f64).powi(4));
    let (j_dc, j_dp) = (polar(7.0, 2.25), polar(5.5, 4.778));
    let (l_dc, l_dp) = (91.44, 5486.4 - 91.44);
    let continuous = TorsionalString::new(
        vec![
            TorsionalSection {
                name: "DC".into(),
                length: l_dc,
                torsional_rigidity: G * j_dc,
                damping: 0.0,
            },
            TorsionalSection {
                name: "DP".into(),
                length: l_dp,
                torsional_rigidity: G * j_dp,
                damping: 0.0,
            },
        ],
        (G / RHO).sqrt(),
        TopCondition::Fixed,
        BitCondition::FreeWithBhaInertia { inertia: 0.0 },
    )
    .unwrap();
    let reference = continuous.natural_frequencies(6.0);
    assert!(reference.len() >= 3, "{reference:?}");
    // lumped: 108 DP elements (50 m) from the top, then 4 DC elements (small, so the
    // eigen-solve stays fast in debug builds)
    let mut pieces: Vec<(f64, f64)> = vec![(l_dp / 108.0, j_dp); 108];
    pieces.extend(vec![(l_dc / 4.0, j_dc); 4]);
    let n = pieces.len();
    let mut model = LumpedString::uniform(5486.4, n, 1.0, 1.0, 1.0, 1.0);
    model.inertia = vec![0.0; n];
    let mut md = 0.0;
    for (i, &(dl, j)) in pieces.iter().enumerate() {
        md += dl;
        model.node_md[i] = md;
        model.torsional_stiffness[i] = G * j / dl;
        model.inertia[i] += 0.5 * RHO * j * dl;
        if i > 0 {
            model.inertia[i - 1] += 0.5 * RHO * j * dl;
        }
    }
    let lumped = model.natural_frequencies(true);
    // Error model: the lumped-mass chain's sin(x)/x − 1 = −x²/6 with x = ω·Δl/(2c) for the
    // 50 m DP elements (the 22.9 m DC elements add a quarter of that over a 60th of the
    // length): −8.2e-6, −7.4e-5, −2.1e-4 for modes 1–3 (measured −8.3e-6, −7.4e-5, −2.0e-4).
    // Tolerance: 1.5 × that.
    let c = (G / RHO).sqrt();
    for k in 0..3 {
        let err = lumped[k] / reference[k] - 1.0;
        let x = reference[k] * (l_dp / 108.0) / (2.0 * c);
        eprintln!(
            "tapered torsion mode {}: lumped {:.6} rad/s, vibration layer {:.6} rad/s ({err:+.2e}, model {:+.2e})",
            k + 1,
            lumped[k],
            reference[k],
            -x * x / 6.0
        );
        assert!(
            err.abs() < 1.5 * x * x / 6.0,
            "mode {}: {} vs {} ({err:+.2e})",
            k + 1,
            lumped[k],
            reference[k]
        );
    }
}

#[test]
fn cli_diverging_run_exits_1_and_writes_nothing() {
    // A 40 m heave every second is inside the input envelope (heave.height ≤ 40 m,
    // heave.period ≥ 1 s; it only warns) but moves the rig at up to π·40/1 = 126 m/s: the
    // top element's strain passes the elastic limit at the first output sample, and the run
    // stops with what, when and what to change, printing and writing nothing.
    let d = tmp("diverge");
    let mut args = vec![
        "simulate",
        "--duration",
        "10 s",
        "--json",
        "--csv",
        "out.csv",
        "--set",
        "heave=(height: \"40 m\", period: \"1 s\")",
    ];
    args.extend(SHORT);
    let (code, out, err) = stickslip(&args, &d);
    assert_eq!(code, 1, "{err}");
    for needle in [
        "diverged at t = 0.0",
        "strain",
        "elastic limit",
        "check `heave.height`",
    ] {
        assert!(err.contains(needle), "`{needle}` not in {err}");
    }
    assert!(out.is_empty(), "{out}");
    assert!(!d.join("out.csv").exists());
    std::fs::remove_dir_all(&d).unwrap();
}

// ---- sweeps and connections in parallel ----

#[test]
fn parallel_sweep_and_connections_equal_the_single_runs() {
    // The sweep and the irregular-sea connections run their cases on rayon's threads; each
    // case is an independent run of the same model, so every number must equal the one run
    // alone, bit for bit, in the order asked for, and the progress callback must fire once
    // per case.
    use std::sync::atomic::{AtomicUsize, Ordering};
    let (study, model, dt) = short_model();
    let settings = study.simulation.clone();
    let spec = regular(&study, 30.0, Rotation::None);
    let rpms = [140.0, 0.0, 60.0];
    let calls = AtomicUsize::new(0);
    let sweep = simulation::sweep_rpm(&study, &settings, &spec, &rpms, &|| {
        calls.fetch_add(1, Ordering::Relaxed);
    })
    .unwrap();
    assert_eq!(calls.load(Ordering::Relaxed), rpms.len());
    assert_eq!(sweep.sweep.len(), rpms.len());
    for (p, &rpm) in sweep.sweep.iter().zip(&rpms) {
        let rotation = if rpm > 0.0 {
            Rotation::Constant {
                speed: rpm * stickslip::units::RAD_PER_S_PER_RPM,
            }
        } else {
            Rotation::None
        };
        let alone = simulation::run_model(
            &model,
            &settings,
            &RunSpec { rotation, ..spec },
            dt,
            &study.name,
        )
        .unwrap();
        assert_eq!(p.rpm, rpm);
        assert_eq!(p.axial_slips, alone.axial_slips, "{rpm} rpm");
        assert_eq!(
            p.max_bha_axial_velocity_m_s.to_bits(),
            alone.max_bha_axial_velocity_m_s.to_bits(),
            "{rpm} rpm"
        );
        assert_eq!(p.max_bit_rpm.to_bits(), alone.max_bit_rpm.to_bits());
    }
    // without rotation the 8,000 ft string slips (Table 5), with 140 rpm it does not
    assert!(sweep.sweep[1].axial_slips > 0);

    let sea = Jonswap {
        seed: 7,
        ..study.simulation.jonswap
    };
    let irregular = RunSpec {
        sea: Sea::Jonswap(sea),
        ..spec
    };
    calls.store(0, Ordering::Relaxed);
    let many = simulation::connections(&study, &settings, &irregular, 3, &|| {
        calls.fetch_add(1, Ordering::Relaxed);
    })
    .unwrap();
    assert_eq!(calls.load(Ordering::Relaxed), 3);
    let alone: Vec<_> = (0..3u64)
        .map(|k| {
            let spec_k = RunSpec {
                sea: Sea::Jonswap(Jonswap { seed: 7 + k, ..sea }),
                ..spec
            };
            simulation::run_model(&model, &settings, &spec_k, dt, &study.name).unwrap()
        })
        .collect();
    assert_eq!(
        many.axial_slips,
        alone.iter().map(|r| r.axial_slips).sum::<usize>()
    );
    let top = alone
        .iter()
        .map(|r| r.max_bha_axial_velocity_m_s)
        .fold(0.0, f64::max);
    assert_eq!(many.max_bha_axial_velocity_m_s.to_bits(), top.to_bits());
}
