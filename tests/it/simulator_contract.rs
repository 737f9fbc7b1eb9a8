//! The connection simulator's accuracy contract: the default settings (50 m elements, the
//! time step from the stability limit) against a reference of the base case computed once,
//! at half the former default element length and a quarter of its time step.
//!
//! The reference: the simulator as it was before its fast integrator (commit 25e047e, the
//! symplectic-Euler scheme with Karnopp friction at 10 m elements), release build, run as
//!
//! ```text
//! stickslip simulate --rpm R --duration "120 s" --json \
//!     --set 'simulation=(element_length: "5 m", time_step: "0.0004068358981259791 s")'
//! ```
//!
//! for R = 0, 25, …, 200 rpm: 1,098 elements (the collars in 19 of 4.81 m, the DP in 1,079
//! of 5.00 m), 294,960 steps of 0.40684 ms (a quarter of the 10 m default's 1.6273 ms, Courant
//! number 0.41 in the DP), the embedded base case (concepts/thesis-base.ron: 18,000 ft, 3 m /
//! 12 s wave, μ = 0.18). A finer discretisation of the same model, not the fast scheme's own
//! output: the two share the equations of motion, not the discretisation. The 10 m default of
//! that code agreed with it to 1e-4 (peak BHA speed) and 1e-4 (first slip) at every speed.
//!
//! The critical displacement is the distributed-contact one of the mechanics core,
//! x_d = ∫ F_below/(E·A) dz on the 1 m grid (mechanics::stick_slip::
//! critical_displacement_distributed, 1.0678 m, the "1.068 m" of the book), which the lumped
//! string's quasi-static slip front must reproduce.

use rayon::prelude::*;
use stickslip::input::{load_study, Source};
use stickslip::simulation::friction::FrictionLaw;
use stickslip::simulation::integrator::Integrator;
use stickslip::simulation::lumped::LumpedString;
use stickslip::simulation::{self, Rotation, RunSpec, Sea};

/// One speed of the reference: rpm, slips per heave cycle, peak BHA speed [m/s], start of
/// the first counted slip [s].
pub(crate) struct Point {
    pub(crate) rpm: f64,
    pub(crate) slips_per_cycle: f64,
    peak_bha_speed_m_s: f64,
    first_slip_s: Option<f64>,
}

pub(crate) const REFERENCE: [Point; 9] = [
    Point {
        rpm: 0.0,
        slips_per_cycle: 2.0,
        peak_bha_speed_m_s: 1.3763900859175588,
        first_slip_s: Some(14.779941343018695),
    },
    Point {
        rpm: 25.0,
        slips_per_cycle: 2.0,
        peak_bha_speed_m_s: 1.4241462601987167,
        first_slip_s: Some(14.477662270711093),
    },
    Point {
        rpm: 50.0,
        slips_per_cycle: 2.0,
        peak_bha_speed_m_s: 1.4395693441139836,
        first_slip_s: Some(14.094016018778294),
    },
    Point {
        rpm: 75.0,
        slips_per_cycle: 2.0,
        peak_bha_speed_m_s: 1.4637006716642145,
        first_slip_s: Some(13.889377562020927),
    },
    Point {
        rpm: 100.0,
        slips_per_cycle: 0.0,
        peak_bha_speed_m_s: 1.4624312137067446,
        first_slip_s: None,
    },
    Point {
        rpm: 125.0,
        slips_per_cycle: 0.0,
        peak_bha_speed_m_s: 1.299177193046539,
        first_slip_s: None,
    },
    Point {
        rpm: 150.0,
        slips_per_cycle: 0.0,
        peak_bha_speed_m_s: 1.1704693684206964,
        first_slip_s: None,
    },
    Point {
        rpm: 175.0,
        slips_per_cycle: 0.0,
        peak_bha_speed_m_s: 1.0810927046715977,
        first_slip_s: None,
    },
    Point {
        rpm: 200.0,
        slips_per_cycle: 0.0,
        peak_bha_speed_m_s: 1.0232158394614261,
        first_slip_s: None,
    },
];

/// The reference's energy ledger, |residual| over the throughput, at its worst over the nine
/// speeds (75 rpm; the 10 m default of that code: 8.9e-15 at worst).
const REFERENCE_LEDGER: f64 = 1.44e-14;

/// The distributed-contact critical displacement of the base case [m] (module docs).
const X_DISTRIBUTED_M: f64 = 1.0677810089889834;

#[test]
fn the_default_simulator_keeps_the_reference_answer() {
    // The contract: the same slip count at every speed, the peak BHA speed within 2 %, the
    // first slip within 1 %, the energy ledger as tight as the reference's.
    let study = load_study(Source::Thesis, &[]).unwrap();
    let settings = study.simulation.clone();
    assert_eq!(settings.element_length, 50.0);
    let (model, dt) = simulation::prepare(&study, &settings).unwrap();
    let runs: Vec<_> = REFERENCE
        .par_iter()
        .map(|p| {
            let rotation = if p.rpm > 0.0 {
                Rotation::Constant {
                    speed: p.rpm * std::f64::consts::PI / 30.0,
                }
            } else {
                Rotation::None
            };
            let spec = RunSpec::new(120.0, rotation, Sea::Regular(study.heave));
            simulation::run_model(&model, &settings, &spec, dt, &study.name).unwrap()
        })
        .collect();
    for (p, r) in REFERENCE.iter().zip(&runs) {
        let speed = r.max_bha_axial_velocity_m_s / p.peak_bha_speed_m_s - 1.0;
        let first = r.slip_events.first().map(|e| e.start_s);
        let e = r.energy;
        let throughput = e.heave_work_j.abs()
            + e.top_drive_work_j.abs()
            + e.stored_start_j.abs()
            + e.stored_end_j.abs()
            + e.friction_loss_j.abs()
            + e.damping_loss_j.abs();
        let ledger = e.residual_j.abs() / throughput;
        eprintln!(
            "{:3} rpm: {} elements, slips/cycle {} (reference {}), peak BHA {:.5} m/s ({speed:+.2e}), first slip {first:?} (reference {:?}), ledger {ledger:.1e}",
            p.rpm, r.elements, r.slips_per_cycle, p.slips_per_cycle, r.max_bha_axial_velocity_m_s, p.first_slip_s
        );
        assert_eq!(r.slips_per_cycle, p.slips_per_cycle, "{} rpm", p.rpm);
        assert!(
            speed.abs() < 0.02,
            "{} rpm: peak BHA speed {speed:+.3e}",
            p.rpm
        );
        match (first, p.first_slip_s) {
            (Some(t), Some(reference)) => assert!(
                (t / reference - 1.0).abs() < 0.01,
                "{} rpm: first slip at {t} s, reference {reference} s",
                p.rpm
            ),
            (None, None) => {}
            other => panic!("{} rpm: first slip {other:?}", p.rpm),
        }
        assert!(
            ledger <= REFERENCE_LEDGER,
            "{} rpm: ledger {ledger:e}",
            p.rpm
        );
    }
}

/// The top displacement [m] at which the bit first moves when the top is pushed down at
/// `rate` [m/s] without rotation: the quasi-static slip front reaching the BHA.
fn first_bit_motion(
    model: &LumpedString,
    law: FrictionLaw,
    dt: f64,
    damping: f64,
    rate: f64,
) -> f64 {
    let mut sim = Integrator::new(model, law, dt, damping, damping);
    let bit = model.len() - 1;
    let mut t = 0.0;
    while rate * t < 3.0 {
        sim.step(rate * t, 0.0, false);
        t += dt;
        if sim.v[bit] != 0.0 {
            return rate * t;
        }
    }
    panic!("the bit never moved");
}

#[test]
fn the_default_simulator_finds_the_distributed_critical_displacement() {
    // The BHA first moves when every element carries the friction of the string below it:
    // x_d = 1.0678 m for the base case (module docs), to three digits. Error model: the
    // lumped contact gives each spring the drag of its lower node and everything below, the
    // midpoint rule of the integral over the element, O(Δl²) from the mechanics core's
    // trapezoid on the 1 m grid (measured +2.9e-5 relative at 50 m; 1e-4 allowed); the
    // quasi-static ramp of 0.01 m/s adds the damping drag of the moving string, at most
    // Σ c·v·M_below/k = 2.2e-4 m (measured +5.1e-5 m); and the motion is found within one
    // step, v·Δt = 8e-5 m. With the damping implicit at the end velocity, a stuck node's
    // damping force is zero and it breaks loose at exactly μ·N (no +c·Δt).
    let study = load_study(Source::Thesis, &[]).unwrap();
    let settings = study.simulation.clone();
    let (model, dt) = simulation::prepare(&study, &settings).unwrap();
    let law = simulation::friction_law(&settings);
    // the run's axial damping rate 2·ζ·ω₁, ω₁ = π·c/(2L)
    let c = 2.0 * settings.axial_damping_ratio * std::f64::consts::PI * model.axial_wave_speed
        / (2.0 * model.length);
    let rate = 0.01;
    let x = first_bit_motion(&model, law, dt, c, rate);
    // the lumped slip front by hand: spring i carries μ·Σ_{j≥i} N_j, and the damping drag
    // c·v·Σ_{j≥i} m_j of the moving string above the front
    let (mut below, mut mass_below, mut lumped, mut drag) = (0.0, 0.0, 0.0, 0.0);
    for i in (0..model.len()).rev() {
        below += law.static_friction * model.normal_force[i];
        mass_below += model.mass[i];
        lumped += below / model.axial_stiffness[i];
        drag += c * rate * mass_below / model.axial_stiffness[i];
    }
    eprintln!(
        "first BHA motion at {x:.6} m top displacement; lumped slip front {lumped:.6} m ({:+.2e} against x_d {X_DISTRIBUTED_M:.6} m), damping drag {drag:.2e} m, one step {:.1e} m",
        lumped / X_DISTRIBUTED_M - 1.0,
        rate * dt
    );
    assert!(
        x > lumped && x < lumped + drag + rate * dt,
        "{x} vs the slip front {lumped} + at most {drag} of damping drag"
    );
    assert!((lumped / X_DISTRIBUTED_M - 1.0).abs() < 1e-4, "{lumped}");
    assert!((x - X_DISTRIBUTED_M).abs() < 5e-4, "{x}");
    assert_eq!(format!("{x:.3}"), "1.068");
    // the mechanics core still gives the distributed x_crit the contract names
    let m = stickslip::mechanics::analyse(&study).unwrap();
    assert!((m.critical_displacement_distributed_m - X_DISTRIBUTED_M).abs() < 1e-9);
}

/// The book's convergence table (docs/src/simulator.md, "Convergence"): every number of the
/// contract against the element length, each from the simulator as it is. Slow in a debug
/// build (the 10 m rows are 40 M element-steps per connection); regenerate with
/// `cargo test --release --no-default-features --test it convergence_table -- --ignored --nocapture`.
#[test]
#[ignore]
fn convergence_table() {
    let base = load_study(Source::Thesis, &[]).unwrap();
    println!("| element length | elements | time step | element-steps per connection | slips per cycle, 0–200 rpm | peak BHA speed | first slip | energy ledger | x_crit | torque at 150 rpm, DC / DP |");
    println!("|---|---|---|---|---|---|---|---|---|---|");
    for length in [10.0, 20.0, 30.0, 50.0, 60.0, 91.44, 100.0] {
        let mut settings = base.simulation.clone();
        settings.element_length = length;
        let (model, dt) = simulation::prepare(&base, &settings).unwrap();
        let runs: Vec<_> = REFERENCE
            .par_iter()
            .map(|p| {
                let rotation = if p.rpm > 0.0 {
                    Rotation::Constant {
                        speed: p.rpm * std::f64::consts::PI / 30.0,
                    }
                } else {
                    Rotation::None
                };
                let spec = RunSpec::new(120.0, rotation, Sea::Regular(base.heave));
                simulation::run_model(&model, &settings, &spec, dt, &base.name).unwrap()
            })
            .collect();
        let same = REFERENCE
            .iter()
            .zip(&runs)
            .all(|(p, r)| r.slips_per_cycle == p.slips_per_cycle);
        let speed = REFERENCE
            .iter()
            .zip(&runs)
            .map(|(p, r)| r.max_bha_axial_velocity_m_s / p.peak_bha_speed_m_s - 1.0)
            .fold(0.0f64, |a, b| if b.abs() > a.abs() { b } else { a });
        let first = REFERENCE
            .iter()
            .zip(&runs)
            .filter_map(|(p, r)| Some(r.slip_events.first()?.start_s / p.first_slip_s? - 1.0))
            .fold(0.0f64, |a, b| if b.abs() > a.abs() { b } else { a });
        let ledger = runs
            .iter()
            .map(|r| {
                let e = r.energy;
                e.residual_j.abs()
                    / (e.heave_work_j.abs()
                        + e.top_drive_work_j.abs()
                        + e.stored_start_j.abs()
                        + e.stored_end_j.abs()
                        + e.friction_loss_j.abs()
                        + e.damping_loss_j.abs())
            })
            .fold(0.0, f64::max);
        let law = simulation::friction_law(&settings);
        let c = 2.0 * settings.axial_damping_ratio * std::f64::consts::PI * model.axial_wave_speed
            / (2.0 * model.length);
        let x = first_bit_motion(&model, law, dt, c, 0.01);
        let torque = &runs[6].max_torque_by_section;
        let counts: Vec<String> = runs
            .iter()
            .map(|r| format!("{}", r.slips_per_cycle))
            .collect();
        println!(
            "| {length} m | {} | {:.2} ms | {:.2} M | {} {} | {:+.2} % | {:+.3} % | {:.0e} | {:.4} m | {:.0} / {:.0} N·m |",
            model.len(),
            dt * 1e3,
            model.len() as f64 * runs[0].steps as f64 / 1e6,
            counts.join(", "),
            if same { "(as the reference)" } else { "(NOT as the reference)" },
            100.0 * speed,
            100.0 * first,
            ledger,
            x,
            torque[0].max_torque_nm,
            torque[1].max_torque_nm,
        );
    }
}
