//! Speed targets of the hydraulics layer: the steady surge of the 18,000 ft base case
//! (three hole intervals, two string sections) ≤ 50 µs, closed and open end; the transient
//! for one 120 s connection at 10 m and 20 m cells, which must add ≤ 20 % to the connection
//! simulator's run.
//!
//! The `study_*` benches measure the same through the study (the embedded base case with
//! its default 8.5 in hole): the steady model at the peak heave speed, the transient of one
//! 120 s connection through `connection_bhp`, and beside it the connection simulator's own
//! 120 s run of the same study, so that one run of this bench gives the ratio.
//! `study_transient_cost_ratio` times, in one run, what the report does per rotation pattern
//! (the simulator's 120 s run on the driver's coarse elements with its node velocities, then
//! the transient on that record) against the study's own 120 s simulator run, and prints the
//! ratios.

use stickslip::hydraulics::connection;
use stickslip::hydraulics::steady::{self, Model};
use stickslip::hydraulics::transient::{self, NodeVelocities, TransientSpec, VelocitySign};
use stickslip::hydraulics::{HoleInterval, Hydraulics, PipeEnd, PipeInterval};
use stickslip::input::{self, Source};
use stickslip::simulation::{self, Rotation, RunSpec, Sea};
use stickslip::units::M_PER_IN;

fn main() {
    divan::main();
}

/// The base-case string (from the bit upward in the study; any order is accepted).
fn string() -> Vec<PipeInterval> {
    let study = input::load_study(Source::Default, &[]).unwrap();
    study
        .sections()
        .unwrap()
        .iter()
        .map(|s| PipeInterval {
            from_md_m: s.top_md,
            to_md_m: s.bottom_md,
            od_m: s.od,
            id_m: s.id,
            contact_od_m: s.contact_od,
        })
        .collect()
}

/// A floater's hole: 19.5 in riser to 350 m, 9 5/8 in 47 lb/ft casing (8.681 in ID) to
/// 3000 m, 8.5 in open hole to TD.
fn hydraulics(end: PipeEnd) -> Hydraulics {
    let hole = vec![
        HoleInterval {
            to_md_m: 350.0,
            diameter_m: 19.5 * M_PER_IN,
        },
        HoleInterval {
            to_md_m: 3000.0,
            diameter_m: 8.681 * M_PER_IN,
        },
        HoleInterval {
            to_md_m: 5486.4,
            diameter_m: 8.5 * M_PER_IN,
        },
    ];
    let mut h = Hydraulics::typical_obm(hole, 2417.0, 9.81);
    h.pipe_end = end;
    h
}

/// Peak heave speed of a 3.5 m / 12 s wave, π·H/T [m/s].
const PEAK_SPEED: f64 = std::f64::consts::PI * 3.5 / 12.0;

#[divan::bench]
fn steady_closed_end(bencher: divan::Bencher) {
    let h = hydraulics(PipeEnd::Closed);
    let s = string();
    bencher.bench(|| steady::steady(divan::black_box(&h), &s, PEAK_SPEED).unwrap());
}

#[divan::bench]
fn steady_open_end(bencher: divan::Bencher) {
    let h = hydraulics(PipeEnd::Open);
    let s = string();
    bencher.bench(|| steady::steady(divan::black_box(&h), &s, PEAK_SPEED).unwrap());
}

/// 550 node velocities (the simulator's 10 m elements) of a heaving string whose lower part
/// moves a little less than the top.
fn heave(t: f64, node_md: &[f64], out: &mut [f64]) {
    let omega = 2.0 * std::f64::consts::PI / 12.0;
    let top = 1.75 * omega * (omega * t).sin();
    for (v, z) in out.iter_mut().zip(node_md) {
        *v = top * (1.0 - 1e-5 * z);
    }
}

fn run_closure(cell: f64) {
    let model = Model::new(&hydraulics(PipeEnd::Closed), &string()).unwrap();
    let nodes: Vec<f64> = (1..=549).map(|i| i as f64 * 5486.4 / 549.0).collect();
    let spec = TransientSpec {
        cell_length_m: cell,
        ..TransientSpec::new(120.0)
    };
    let r = transient::transient(
        divan::black_box(&model),
        &nodes,
        |t, v| heave(t, &nodes, v),
        &spec,
        2417.0,
        9.81,
    )
    .unwrap();
    divan::black_box(r);
}

#[divan::bench(sample_count = 5, sample_size = 1)]
fn transient_120_s_10_m_cells() {
    run_closure(10.0);
}

#[divan::bench(sample_count = 5, sample_size = 1)]
fn transient_120_s_20_m_cells() {
    run_closure(20.0);
}

/// The simulator's form: 550 nodes sampled every 0.05 s, positive up.
#[divan::bench(sample_count = 5, sample_size = 1)]
fn transient_120_s_sampled_record(bencher: divan::Bencher) {
    let model = Model::new(&hydraulics(PipeEnd::Closed), &string()).unwrap();
    let nodes: Vec<f64> = (1..=549).map(|i| i as f64 * 5486.4 / 549.0).collect();
    let samples = 2401;
    let mut values = vec![0.0; samples * nodes.len()];
    for (s, row) in values.chunks_mut(nodes.len()).enumerate() {
        heave(s as f64 * 0.05, &nodes, row);
        row.iter_mut().for_each(|v| *v = -*v);
    }
    let record = NodeVelocities {
        node_md_m: &nodes,
        sample_interval_s: 0.05,
        values_m_s: &values,
        sign: VelocitySign::PositiveUp,
    };
    let spec = TransientSpec::new(120.0);
    bencher.bench(|| {
        transient::transient_sampled(divan::black_box(&model), &record, &spec, 2417.0, 9.81)
            .unwrap()
    });
}

/// The base case through the study: its default hole and mud, closed end, at π·H/T.
#[divan::bench]
fn study_steady_closed_end(bencher: divan::Bencher) {
    let study = input::load_study(Source::Default, &[]).unwrap();
    let model = connection::model(&study, PipeEnd::Closed).unwrap();
    let v = connection::peak_heave_speed(&study.heave);
    bencher.bench(|| divan::black_box(&model).steady(v).unwrap());
}

/// … building the model (the hole split, the flow laws) as well.
#[divan::bench]
fn study_steady_closed_end_with_model(bencher: divan::Bencher) {
    let study = input::load_study(Source::Default, &[]).unwrap();
    let v = connection::peak_heave_speed(&study.heave);
    bencher.bench(|| {
        connection::model(divan::black_box(&study), PipeEnd::Closed)
            .unwrap()
            .steady(v)
            .unwrap()
    });
}

/// One 120 s connection of the base case through the seam the simulator's record will use
/// (a two-node rigid record sampled every 0.05 s; 20 m cells, the study's default).
#[divan::bench(sample_count = 5, sample_size = 1)]
fn study_transient_120_s_connection(bencher: divan::Bencher) {
    let study = input::load_study(Source::Default, &[]).unwrap();
    let model = connection::model(&study, PipeEnd::Closed).unwrap();
    let record = connection::rigid_heave_record(&study.heave, study.total_depth, 120.0, 0.05);
    bencher.bench(|| {
        connection::connection_bhp(
            divan::black_box(&study),
            &model,
            &record.view(),
            120.0,
            12.0,
            0.1,
        )
        .unwrap()
    });
}

/// The connection simulator's 120 s run of the same study (no rotation, its regular heave):
/// the budget the transient must stay within 20 % of.
#[divan::bench(sample_count = 3, sample_size = 1)]
fn study_simulator_120_s_connection(bencher: divan::Bencher) {
    let study = input::load_study(Source::Default, &[]).unwrap();
    let spec = RunSpec {
        duration: 120.0,
        rotation: Rotation::None,
        sea: Sea::Regular(study.heave),
        drive_md: None,
        trapped_torque: Default::default(),
    };
    bencher.bench(|| {
        simulation::simulate(divan::black_box(&study), &study.simulation, &spec).unwrap()
    });
}

/// Best of `n` wall-clock runs of `f` [s].
fn best_of<T>(n: usize, mut f: impl FnMut() -> T) -> f64 {
    (0..n)
        .map(|_| {
            let t = std::time::Instant::now();
            divan::black_box(f());
            t.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min)
}

/// One run, three timings and their ratios (printed): the transient of one 120 s connection
/// on the simulator's own node record (no rotation), against (a) the simulator run that made
/// the record (the driver's coarse elements, node velocities kept) and (b) the study's own
/// 120 s simulator run (its 10 m elements): the target is (b) ≤ 20 %.
#[divan::bench(sample_count = 1, sample_size = 1)]
fn study_transient_cost_ratio() {
    use stickslip::results::hydraulics::simulator_record;
    use stickslip::results::RotationPattern;
    let study = input::load_study(Source::Default, &[]).unwrap();
    let model = connection::model(&study, PipeEnd::Closed).unwrap();
    let still = RotationPattern::NoRotation;
    let record = simulator_record(&study, &still, 0.0, 120.0).unwrap();
    let driver_s = best_of(3, || simulator_record(&study, &still, 0.0, 120.0).unwrap());
    let transient_s = best_of(3, || {
        connection::connection_bhp(&study, &model, &record.view(), 120.0, 12.0, 0.1).unwrap()
    });
    let spec = RunSpec {
        duration: 120.0,
        rotation: Rotation::None,
        sea: Sea::Regular(study.heave),
        drive_md: None,
        trapped_torque: Default::default(),
    };
    let study_sim_s = best_of(1, || {
        simulation::simulate(&study, &study.simulation, &spec).unwrap()
    });
    eprintln!(
        "120 s connection: transient {:.1} ms; driver simulator run (coarse elements, node velocities) {:.1} ms, ratio {:.3}; study's simulator run {:.1} ms, ratio {:.3} (target ≤ 0.20)",
        1e3 * transient_s,
        1e3 * driver_s,
        transient_s / driver_s,
        1e3 * study_sim_s,
        transient_s / study_sim_s
    );
}
