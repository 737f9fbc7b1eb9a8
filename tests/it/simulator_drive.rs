//! What the simulator offers the operating envelope, each against a hand calculation:
//! rotation applied at a depth (a downhole drive such as the PDM tool, the string above it
//! held), the trapped torque kept or released at the start, and the peak torque of each
//! string section.

use std::f64::consts::PI;

use stickslip::domain::Wave;
use stickslip::input::{load_study, Source};
use stickslip::simulation::friction::FrictionLaw;
use stickslip::simulation::integrator::Integrator;
use stickslip::simulation::lumped::LumpedString;
use stickslip::simulation::{
    self, Rotation, RunSpec, Sea, SimulationError, SimulationSettings, TrappedTorque,
};

const E: f64 = 200e9;
const G: f64 = 79.3e9;
const RHO: f64 = 7850.0;

/// 5.5 in × 4.778 in drill pipe, steel, `elements` elements over `length` [m], every node
/// on the wall with N = 2 kN at r = 0.0889 m.
fn pipe_on_the_wall(length: f64, elements: usize) -> LumpedString {
    let area = PI / 4.0 * ((5.5f64 * 0.0254).powi(2) - (4.778f64 * 0.0254).powi(2));
    let polar = PI / 32.0 * ((5.5f64 * 0.0254).powi(4) - (4.778f64 * 0.0254).powi(4));
    let mut model = LumpedString::uniform(
        length,
        elements,
        E * area,
        G * polar,
        RHO * area,
        RHO * polar,
    );
    model.normal_force = vec![2000.0; elements];
    model.contact_radius = vec![0.0889; elements];
    model
}

/// No heave: the string hangs still but for its rotation.
fn calm() -> Sea {
    Sea::Regular(Wave {
        height: 0.0,
        period: 12.0,
    })
}

#[test]
fn a_downhole_drive_rotates_out_the_drag_only_below_it() {
    // Fig. 5 (thesis section 2.6.2) with the drive one node down: a stiff 4-node string pushed
    // down at v_a = 0.785 m/s, the drive at node 1 turning at 100 rpm. Node 0 above it is
    // held torsionally and keeps its whole drag μ·N; the drive node and the two below it
    // slide along the velocity vector (v_a, ω·r) and keep the share v_a/√(v_a² + (ω·r)²) =
    // 1 − 0.3552 of theirs. Hand: the mean top force is μ·N·(1 + 3·(1 − 0.3552)).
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
    sim.set_drive(Some(1));
    sim.drive_speed = omega;
    let (mut t, mut sum, mut count) = (0.0, 0.0, 0u64);
    let mut held_turned: f64 = 0.0;
    let (mut low, mut high) = (f64::INFINITY, f64::NEG_INFINITY);
    while t < 60.0 {
        sim.step(v_a * t, omega * t, false);
        t += dt;
        held_turned = held_turned.max(sim.omega[0].abs()).max(sim.phi[0].abs());
        if t > 30.0 {
            sum -= sim.top_tension;
            count += 1;
            low = low.min(-sim.top_tension);
            high = high.max(-sim.top_tension);
        }
    }

    let drag = sum / count as f64;
    let share = 1.0 - stickslip::mechanics::stick_slip::drag_reduction(&[1.0], &[r], v_a, rpm);
    let hand = mu * 10_000.0 * (1.0 + 3.0 * share);
    // Error model as for Fig. 5 (simulation::steady_rotation_drag_reduction_matches_fig_5):
    // the expansion's O((ε/|w|)⁵), below 1e-7, and the mean over T = 30 s of the axial
    // ringing at ω ≈ √(1e7/4000) = 50 rad/s, at most its amplitude/(ω·T). The held node's
    // plain Coulomb drag does not damp that ringing as the turning nodes' does (±9 N here
    // against ±0.4 N with every node turning): 1.2e-6 of the drag (measured −6.4e-7).
    let ringing = 0.5 * (high - low) / (50.0 * 30.0) / hand;
    eprintln!(
        "drag {drag:.4} N, hand {hand:.4} N ({:+.1e}; ringing {low:.1} … {high:.1} N, bound {ringing:.1e})",
        drag / hand - 1.0
    );
    assert!(
        (drag / hand - 1.0).abs() < 1e-7 + ringing,
        "{drag} vs {hand}"
    );
    assert_eq!(held_turned, 0.0);
    // the drive node turns with the drive: after the step from ω·(t − Δt) it is at ω·t
    assert!(
        (sim.phi[1] - omega * t).abs() < 1e-9 * omega * t,
        "{}",
        sim.phi[1]
    );
}

#[test]
fn steady_rotation_from_a_downhole_drive_matches_the_hand_calculation() {
    // A 1000 m pipe on the wall (20 elements of 50 m), turned at 120 rpm from 300 m (node 5)
    // with no heave, from the steady rotating state. Hand: the 14 free nodes below the drive
    // lose μ·N·r·ω to friction and c·I·ω² to damping each (c = 2ζ·ω₁,t); the drive supplies
    // both through the element below it, and its own node's friction μ·N·r directly. The
    // string above the drive does not turn and carries the drive's torque
    // Σ_{i>5}(μ·N·r + c·I_i·ω) + μ·N·r to the slips.
    let n = 20;
    let (mu, normal, r, zeta) = (0.2, 2000.0, 0.0889, 0.05);
    let model = pipe_on_the_wall(1000.0, n);
    let mut settings = SimulationSettings::defaults(mu);
    settings.torsional_damping_ratio = zeta;
    let omega = 120.0 * PI / 30.0;
    let spec = RunSpec::new(20.0, Rotation::Constant { speed: omega }, calm()).driven_at(300.0);
    let dt = 0.9 * model.stability_limit();
    let res = simulation::run_model(&model, &settings, &spec, dt, "drive").unwrap();
    assert_eq!(res.drive_md_m, Some(300.0));
    let e = res.energy;
    let duration = res.steps as f64 * dt;
    let c = 2.0 * zeta * PI * model.torsional_wave_speed / (2.0 * 1000.0);
    let free = 6..n;
    let friction = mu * normal * r * omega * duration * free.len() as f64;
    let inertia: f64 = model.inertia[free.clone()].iter().sum();
    let damping = c * inertia * omega * omega * duration;
    let drive_torque = mu * normal * r * (free.len() + 1) as f64 + c * inertia * omega;
    // Error model: the start is the scheme's own steady state (the damping at the end
    // velocity, the contact with the damped masses), so only round-off is left: 10 roundings
    // per step (simulation::ledger_round_off).
    let tolerance = 10.0 * res.steps as f64 * f64::EPSILON;
    eprintln!(
        "friction {:.3} J vs {friction:.3} J, damping {:.3} J vs {damping:.3} J, drive torque {:.4} N·m vs {drive_torque:.4} N·m",
        e.friction_loss_j, e.damping_loss_j, res.max_torque_by_section[0].max_torque_nm
    );
    assert!(
        (e.friction_loss_j / friction - 1.0).abs() < tolerance,
        "{e:?}"
    );
    assert!(
        (e.damping_loss_j / damping - 1.0).abs() < tolerance,
        "{e:?}"
    );
    let spent = e.stored_end_j - e.stored_start_j + e.friction_loss_j + e.damping_loss_j;
    assert!(
        (e.top_drive_work_j / spent - 1.0).abs() < tolerance,
        "{e:?}"
    );
    assert_eq!(e.heave_work_j, 0.0);
    // the whole string's peak torque is the drive's, carried up to the slips. Round-off:
    // the angles reach ω·t = 250 rad, 250·ε = 6e-14 rad against an element twist of 0.04
    // rad, 1.4e-12 of the torque per step, accumulating over the 2,000 steps: 1e-9 allowed
    let peak = &res.max_torque_by_section;
    assert_eq!(peak.len(), 1);
    assert!(
        (peak[0].max_torque_nm / drive_torque - 1.0).abs() < 1e-9,
        "{peak:?}"
    );
    for q in &res.series.surface_torque_nm {
        assert!((q / drive_torque - 1.0).abs() < 1e-9, "{q}");
    }
    // the bit turns at the drive's speed
    assert!((res.max_bit_rpm - 120.0).abs() < 1e-9 && res.bit_stick_fraction == 0.0);
}

#[test]
fn the_peak_torque_of_each_section_and_at_its_top_connection() {
    // The pipe of the last test turned at 120 rpm from the top, its upper 10 elements called
    // DP and its lower 10 DC. Each element carries q_i = μ·N·r + c·I_i·ω of every node below
    // it: the DP's peak is its top element's Σ q_i, the DC's the torque at its top connection
    // (node 9), the mean of the elements above and below it: Σ_{i>9} q_i + q_9/2.
    let n = 20;
    let (mu, normal, r, zeta) = (0.2, 2000.0, 0.0889, 0.05);
    let mut model = pipe_on_the_wall(1000.0, n);
    model.section_names = vec!["DC".into(), "DP".into()];
    model.element_sections = (0..n)
        .map(|i| if i < 10 { (1, 1) } else { (0, 0) })
        .collect();
    model.section_top_node = vec![Some(9), None];
    let mut settings = SimulationSettings::defaults(mu);
    settings.torsional_damping_ratio = zeta;
    let omega = 120.0 * PI / 30.0;
    let spec = RunSpec::new(20.0, Rotation::Constant { speed: omega }, calm());
    let dt = 0.9 * model.stability_limit();
    let res = simulation::run_model(&model, &settings, &spec, dt, "sections").unwrap();
    let c = 2.0 * zeta * PI * model.torsional_wave_speed / (2.0 * 1000.0);
    let q: Vec<f64> = model
        .inertia
        .iter()
        .map(|i| mu * normal * r + c * i * omega)
        .collect();
    let dp: f64 = q.iter().sum();
    let dc: f64 = q[10..].iter().sum::<f64>() + 0.5 * q[9];
    let peak = &res.max_torque_by_section;
    eprintln!("{peak:?}: hand DC {dc:.4}, DP {dp:.4} N·m");
    assert_eq!(peak[0].name, "DC");
    assert_eq!(peak[1].name, "DP");
    // round-off of the twist between angles of up to ω·t = 250 rad (the last test): 1e-9
    assert!((peak[0].max_torque_nm / dc - 1.0).abs() < 1e-9, "{peak:?}");
    assert!((peak[1].max_torque_nm / dp - 1.0).abs() < 1e-9, "{peak:?}");
    // the JSON key the envelope reads
    let v = serde_json::to_value(&res).unwrap();
    assert!(
        v["max_torque_by_section"][1]["max_torque_nm"]
            .as_f64()
            .unwrap()
            > 0.0
    );
}

#[test]
fn a_trapped_torque_stays_in_a_string_at_rest() {
    // Kept: the pipe at rest, each element twisted by μ_k·N·r of every node below it, the top
    // not turning and no heave: static friction holds that twist (each node's torque
    // imbalance is exactly μ_k·N·r ≤ μ_s·N·r), so the string stays at rest with its top
    // element carrying μ_k·ΣN·r = 0.2·20·2 kN·0.0889 m = 711.2 N·m. Released: no torque.
    let n = 20;
    let model = pipe_on_the_wall(1000.0, n);
    let settings = SimulationSettings::defaults(0.2);
    let dt = 0.9 * model.stability_limit();
    let kept = RunSpec::new(20.0, Rotation::None, calm()).with_trapped_torque(TrappedTorque::Kept);
    let res = simulation::run_model(&model, &settings, &kept, dt, "kept").unwrap();
    let hand = 0.2 * 2000.0 * n as f64 * 0.0889;
    let peak = res.max_torque_by_section[0].max_torque_nm;
    eprintln!(
        "kept: top torque {peak:.6} N·m (hand {hand:.6}), bit {} rpm",
        res.max_bit_rpm
    );
    assert!((peak / hand - 1.0).abs() < 1e-12, "{peak}");
    assert_eq!(res.trapped_torque, TrappedTorque::Kept);
    assert!(res.max_bit_rpm < 1e-9 && res.bit_stick_fraction == 1.0);
    let released = simulation::run_model(
        &model,
        &settings,
        &RunSpec::new(20.0, Rotation::None, calm()),
        dt,
        "released",
    )
    .unwrap();
    assert_eq!(released.max_torque_by_section[0].max_torque_nm, 0.0);
}

#[test]
fn a_trapped_torque_lowers_the_axial_break_away_force() {
    // One node (m = 100 kg, I = 1 kg·m², r = 0.1 m) on the wall with N = 1 kN, μ_s = 0.3,
    // μ_k = 0.2, an axial spring of 1e4 N/m to the top and a torsional one of 1e3 N·m/rad,
    // dragged by a slow heave (2 m, 60 s, from a crest: the spring force is
    // k·A·(1 − cos ωt)). Released, the node breaks loose when the axial force reaches
    // μ_s·N = 300 N. Kept, it starts twisted by μ_k·N·r, so static friction already carries
    // the tangential μ_k·N = 200 N and the node breaks loose once √(F_a² + (μ_k·N)²) = μ_s·N,
    // at F_a = N·√(μ_s² − μ_k²) = 223.607 N (Coulomb's friction cone).
    let (m, inertia, r, normal, k, kt) = (100.0, 1.0, 0.1, 1000.0, 1e4, 1e3);
    let mut model = LumpedString::uniform(1.0, 1, k, kt, m, inertia);
    model.mass = vec![m];
    model.inertia = vec![inertia];
    model.axial_stiffness = vec![k];
    model.torsional_stiffness = vec![kt];
    model.normal_force = vec![normal];
    model.contact_radius = vec![r];
    model.node_md = vec![1000.0];
    model.length = 1000.0;
    model.axial_wave_speed = 1000.0 * (k / m).sqrt();
    let mut settings = SimulationSettings::defaults(0.3);
    settings.kinetic_friction = 0.2;
    settings.stribeck_velocity = 1e-9;
    settings.stribeck_exponent = 1.0;
    settings.axial_damping_ratio = 0.0;
    settings.torsional_damping_ratio = 0.0;
    settings.output_interval = 1e-4;
    let wave = Wave {
        height: 2.0,
        period: 60.0,
    };
    let (a, w) = (wave.amplitude(), wave.angular_frequency());
    let dt = 1e-4;
    let break_away = |trapped: TrappedTorque| {
        let spec =
            RunSpec::new(4.0, Rotation::None, Sea::Regular(wave)).with_trapped_torque(trapped);
        let res = simulation::run_model(&model, &settings, &spec, dt, "node").unwrap();
        let s = &res.series;
        let moved = s
            .bha_position_m
            .iter()
            .position(|x| *x != 0.0)
            .expect("the node never moved");
        // the spring force at the last sample at rest
        k * a * (1.0 - (w * s.time_s[moved - 1]).cos())
    };
    let released = break_away(TrappedTorque::Released);
    let kept = break_away(TrappedTorque::Kept);
    let cone = normal * (0.3f64 * 0.3 - 0.2 * 0.2).sqrt();
    // Error model: the motion is seen within one step (the spring gains k·A·ω·sin(ωt)·Δt ≈
    // 0.02 N), and the force at the last sample at rest is below the break-away by at most
    // that.
    let step = k * a * w * dt;
    eprintln!("break-away released {released:.3} N (hand 300), kept {kept:.3} N (hand {cone:.3})");
    assert!(
        released <= 300.0 && released > 300.0 - 2.0 * step,
        "{released}"
    );
    assert!(kept <= cone && kept > cone - 2.0 * step, "{kept}");
}

#[test]
fn the_base_case_driven_from_below() {
    // The PDM tool at its install depth (concepts.pdm_tool.install_depth = 100 m) turns the
    // base case's string below it. Above the kick-off at 1000 m the string has no wall
    // contact, so away from the speed where the slips stop (between 75 and 110 rpm) the
    // held 100 m changes little: at 50 rpm both slip twice a cycle, at 150 rpm neither; the
    // peak BHA speed and the torques within 2 % (a torsionally shorter string). Driven at the
    // bit, the whole string above it is held: its drag is not rotated out, and it slips twice
    // a cycle as without rotation.
    let study = load_study(Source::Thesis, &[]).unwrap();
    let settings = study.simulation.clone();
    let install = study.concepts.pdm.install_depth;
    assert_eq!(install, 100.0);
    let run = |rpm: f64, md: Option<f64>| {
        let mut spec = RunSpec::new(
            60.0,
            Rotation::Constant {
                speed: rpm * PI / 30.0,
            },
            Sea::Regular(study.heave),
        );
        if let Some(md) = md {
            spec = spec.driven_at(md);
        }
        simulation::simulate(&study, &settings, &spec).unwrap()
    };
    for rpm in [50.0, 150.0] {
        let (top, pdm) = (run(rpm, None), run(rpm, Some(install)));
        eprintln!(
            "{rpm} rpm: slips {} / {}, BHA {:.4} / {:.4} m/s, torques {:?} / {:?}",
            top.slips_per_cycle,
            pdm.slips_per_cycle,
            top.max_bha_axial_velocity_m_s,
            pdm.max_bha_axial_velocity_m_s,
            top.max_torque_by_section,
            pdm.max_torque_by_section
        );
        assert_eq!(top.slips_per_cycle, pdm.slips_per_cycle);
        assert!(
            (pdm.max_bha_axial_velocity_m_s / top.max_bha_axial_velocity_m_s - 1.0).abs() < 0.02
        );
        for (a, b) in top
            .max_torque_by_section
            .iter()
            .zip(&pdm.max_torque_by_section)
        {
            assert!(
                (b.max_torque_nm / a.max_torque_nm - 1.0).abs() < 0.02,
                "{a:?} {b:?}"
            );
        }
        // the drive node sits at the element boundary nearest 100 m
        assert!((pdm.drive_md_m.unwrap() - install).abs() < 25.0);
    }
    let bit = run(140.0, Some(study.total_depth));
    assert_eq!(bit.slips_per_cycle, 2.0);
}

#[test]
fn a_drive_outside_the_string_is_refused() {
    let study = load_study(Source::Thesis, &[]).unwrap();
    for md in [-1.0, 6000.0, f64::NAN] {
        let spec = RunSpec::new(10.0, Rotation::None, Sea::Regular(study.heave)).driven_at(md);
        match simulation::simulate(&study, &study.simulation, &spec) {
            Err(e @ SimulationError::DriveDepth { .. }) => {
                assert!(e.is_user_error());
                let text = e.to_string();
                assert!(
                    text.contains("drive_md") && text.contains("5486.4 m"),
                    "{text}"
                );
            }
            other => panic!("{md}: {other:?}"),
        }
    }
}
