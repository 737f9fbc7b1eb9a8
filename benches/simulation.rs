//! The connection simulator's speed targets (release, this crate's defaults):
//!
//! * one 120 s connection of the 18,000 ft base case, in-process (model built, run, result
//!   assembled): ≤ 0.05 s, rotating at 140 rpm (every contact node slides in both
//!   directions: the costly friction path) and without rotation (stick-slip);
//! * the 9-speed sweep of `stickslip simulate --sweep-rpm 0:200:25` in-process, on the
//!   machine's cores (the whole process is timed with hyperfine, docs/src/benchmarks.md):
//!   ≤ 0.6 s whole process;
//! * the same connection at the former default of 10 m elements (550 elements, 73,740
//!   steps), to show what the integrator alone gains;
//! * `reference_workload`: a fixed piece of arithmetic written out here and never changed
//!   (a frictionless leapfrog chain of 550 nodes over 20,000 steps, about the cost of 1.1e7
//!   element-steps), timed in the same run so that the ratios to it cancel the shared
//!   machine's drift. Quote ratios, with the machine's load (`uptime`).

use stickslip::domain::Study;
use stickslip::input::{self, Source};
use stickslip::simulation::{self, Rotation, RunSpec, Sea};

fn main() {
    divan::main();
}

fn base() -> Study {
    input::load_study(Source::Default, &[]).unwrap()
}

fn rotation(rpm: f64) -> Rotation {
    if rpm > 0.0 {
        Rotation::Constant {
            speed: rpm * std::f64::consts::PI / 30.0,
        }
    } else {
        Rotation::None
    }
}

fn connection(study: &Study, settings: &simulation::SimulationSettings, rpm: f64) {
    let spec = RunSpec::new(120.0, rotation(rpm), Sea::Regular(study.heave));
    let r = simulation::simulate(divan::black_box(study), settings, &spec).unwrap();
    divan::black_box(r);
}

#[divan::bench(sample_count = 10, sample_size = 1)]
fn connection_120_s_at_140_rpm(bencher: divan::Bencher) {
    let study = base();
    let settings = study.simulation.clone();
    bencher.bench(|| connection(&study, &settings, 140.0));
}

#[divan::bench(sample_count = 10, sample_size = 1)]
fn connection_120_s_without_rotation(bencher: divan::Bencher) {
    let study = base();
    let settings = study.simulation.clone();
    bencher.bench(|| connection(&study, &settings, 0.0));
}

#[divan::bench(sample_count = 5, sample_size = 1)]
fn sweep_0_200_25_rpm(bencher: divan::Bencher) {
    let study = base();
    let settings = study.simulation.clone();
    let spec = RunSpec::new(120.0, Rotation::None, Sea::Regular(study.heave));
    let rpms: Vec<f64> = (0..9).map(|k| 25.0 * k as f64).collect();
    bencher.bench(|| {
        let r = simulation::sweep_rpm(divan::black_box(&study), &settings, &spec, &rpms, &|| {})
            .unwrap();
        divan::black_box(r);
    });
}

#[divan::bench(sample_count = 3, sample_size = 1)]
fn connection_120_s_at_140_rpm_10_m_elements(bencher: divan::Bencher) {
    let study = base();
    let mut settings = study.simulation.clone();
    settings.element_length = 10.0;
    settings.time_step = None;
    bencher.bench(|| connection(&study, &settings, 140.0));
}

/// A frictionless chain of `n` unit masses on unit springs, leapfrog at Courant 0.9, fixed
/// at the top and released from a linear stretch: the same loads and stores per node-step as
/// the simulator's elastic pass, in code that never changes.
fn chain(n: usize, steps: usize) -> f64 {
    let mut u: Vec<f64> = (0..n).map(|i| (i + 1) as f64 * 1e-3).collect();
    let mut v = vec![0.0f64; n];
    let mut f = vec![0.0f64; n + 1];
    let dt = 0.9;
    for _ in 0..steps {
        f[0] = u[0];
        for i in 1..n {
            f[i] = u[i] - u[i - 1];
        }
        f[n] = 0.0;
        for i in 0..n {
            v[i] += dt * (f[i + 1] - f[i]);
            u[i] += dt * v[i];
        }
    }
    u.iter().sum()
}

#[divan::bench(sample_count = 10, sample_size = 1)]
fn reference_workload() {
    divan::black_box(chain(divan::black_box(550), 20_000));
}
