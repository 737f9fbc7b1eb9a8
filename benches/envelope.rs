//! Speed targets of the operating envelope: the base case with the default step (ten bit
//! depths from the kick-off to TD, every rotation pattern, the heave limits over the site's
//! periods) ≤ 10 s on two cores with a progress bar, and ≤ 2 s with a coarser resolution
//! (`envelope.rpm_scan_step` 40 rpm, `envelope.rpm_resolution` 10 rpm, `envelope.heave_resolution`
//! 0.25 m). Each sample runs the whole envelope once: its cache is rebuilt every time.

use stickslip::input::{self, Source};

fn main() {
    divan::main();
}

/// The base case's study, mechanics and concepts with `sets`.
fn base(
    sets: &[&str],
) -> (
    stickslip::domain::Study,
    stickslip::mechanics::MechanicsResult,
    stickslip::concepts::ConceptResults,
) {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    let study = input::load_study(Source::Default, &sets).unwrap();
    let mech = stickslip::mechanics::analyse(&study).unwrap();
    let concepts = stickslip::concepts::evaluate(&study, &mech).unwrap();
    (study, mech, concepts)
}

#[divan::bench(sample_count = 3, sample_size = 1)]
fn base_case_default(bencher: divan::Bencher) {
    let (study, mech, concepts) = base(&[]);
    bencher.bench(|| {
        stickslip::results::operating_envelope::run(
            divan::black_box(&study),
            &mech,
            &concepts,
            &|_| {},
        )
        .unwrap()
    });
}

#[divan::bench(sample_count = 3, sample_size = 1)]
fn base_case_coarse(bencher: divan::Bencher) {
    let (study, mech, concepts) = base(&[
        "envelope.rpm_scan_step=\"40 rpm\"",
        "envelope.rpm_resolution=\"10 rpm\"",
        "envelope.heave_resolution=\"0.25 m\"",
    ]);
    bencher.bench(|| {
        stickslip::results::operating_envelope::run(
            divan::black_box(&study),
            &mech,
            &concepts,
            &|_| {},
        )
        .unwrap()
    });
}

/// The reference workload the simulator's benchmarks use: one 120 s base-case connection on
/// the envelope's coarse elements at TD, continuous rotation at 100 rpm (to quote the
/// envelope as a number of these, so that the machine's drift cancels).
#[divan::bench(sample_count = 5)]
fn one_coarse_connection(bencher: divan::Bencher) {
    let (study, _, _) = base(&[]);
    let depth =
        stickslip::results::operating_envelope::depth_model(&study, study.total_depth).unwrap();
    let spec = stickslip::simulation::RunSpec::new(
        120.0,
        stickslip::simulation::Rotation::Constant {
            speed: 100.0 * stickslip::units::RAD_PER_S_PER_RPM,
        },
        stickslip::simulation::Sea::Regular(study.heave),
    );
    bencher.bench(|| {
        stickslip::simulation::run_model(
            &depth.model,
            &depth.settings,
            divan::black_box(&spec),
            depth.dt,
            "bench",
        )
        .unwrap()
    });
}
