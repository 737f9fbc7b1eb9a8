use super::*;
use crate::hydraulics::{HoleInterval, Hydraulics, PipeInterval};
use crate::units::M_PER_IN;

fn hole(length: f64) -> Vec<HoleInterval> {
    vec![HoleInterval {
        to_md_m: length,
        diameter_m: 8.5 * M_PER_IN,
    }]
}

fn dp(from: f64, to: f64) -> PipeInterval {
    PipeInterval {
        from_md_m: from,
        to_md_m: to,
        od_m: 5.5 * M_PER_IN,
        id_m: 4.778 * M_PER_IN,
        contact_od_m: 7.0 * M_PER_IN,
    }
}

fn dc(from: f64, to: f64) -> PipeInterval {
    PipeInterval {
        from_md_m: from,
        to_md_m: to,
        od_m: 7.0 * M_PER_IN,
        id_m: 2.25 * M_PER_IN,
        contact_od_m: 7.0 * M_PER_IN,
    }
}

/// Smooth ramp 0 → 1 over [0, t_ramp], then 1.
fn ramp(t: f64, t_ramp: f64) -> f64 {
    if t >= t_ramp {
        1.0
    } else {
        0.5 * (1.0 - (std::f64::consts::PI * t / t_ramp).cos())
    }
}

#[test]
fn slow_ramp_reproduces_the_steady_surge() {
    // 2000 m DP + 100 m DC (both ends on 10 m nodes), default OBM, closed end: ramp the
    // rigid string to 0.5 m/s over 30 s, hold 60 s. Mud inertia ρ·L·du/dt is gone once
    // the speed is constant and the wave travel time 2L/c = 3.7 s is short against the
    // hold, so the bit pressure must settle on the steady surge; tolerance 0.5 %.
    let mut h = Hydraulics::typical_obm(hole(2100.0), 2100.0, 9.81);
    let string = [dp(0.0, 2000.0), dc(2000.0, 2100.0)];
    for end in [PipeEnd::Closed, PipeEnd::Open] {
        h.pipe_end = end;
        let model = Model::new(&h, &string).unwrap();
        let steady = model.steady(0.5).unwrap().surge_pressure_pa;
        let nodes = [0.0, 2100.0];
        let r = transient(
            &model,
            &nodes,
            |t, v| v.fill(0.5 * ramp(t, 30.0)),
            &TransientSpec::new(90.0),
            2100.0,
            9.81,
        )
        .unwrap();
        let last = *r.bit_pressure_pa.last().unwrap();
        assert!(
            (last - steady).abs() < 0.005 * steady,
            "{end:?}: transient {last} vs steady {steady}"
        );
        assert!((r.courant_number - DEFAULT_COURANT).abs() < 1e-12);
    }
}

#[test]
fn slow_ramp_at_courant_one_half() {
    // the interpolated scheme (Δt = Δz/(2c)) reaches the same steady state; 0.5 %
    let h = Hydraulics::typical_obm(hole(2100.0), 2100.0, 9.81);
    let string = [dp(0.0, 2000.0), dc(2000.0, 2100.0)];
    let model = Model::new(&h, &string).unwrap();
    let steady = model.steady(-0.4).unwrap().surge_pressure_pa;
    assert!(steady < 0.0);
    let spec = TransientSpec {
        cell_length_m: 20.0,
        time_step_s: Some(0.5 * 20.0 / h.wave_speed_m_s()),
        ..TransientSpec::new(90.0)
    };
    let r = transient(
        &model,
        &[0.0],
        |t, v| v.fill(-0.4 * ramp(t, 30.0)),
        &spec,
        2100.0,
        9.81,
    )
    .unwrap();
    assert!((r.courant_number - 0.5).abs() < 1e-12);
    let last = *r.bit_pressure_pa.last().unwrap();
    assert!(
        (last - steady).abs() < 0.005 * steady.abs(),
        "{last} vs {steady}"
    );
}

#[test]
fn velocity_step_sends_a_joukowsky_pulse() {
    // 3000 m of uniform 5.5 in DP, closed, in 8.5 in hole, default OBM (ρ = 1400,
    // c = √(1.78313e9/1400) = 1128.57 m/s). The rigid string steps from rest to 0.3 m/s.
    // Only the closed end displaces mud: Q = 0.3·A_d up the annulus, i.e. the mean mud
    // velocity Δv_a = 0.3·d²/(D² − d²) = 0.3·30.25/42 = 0.216071 m/s; the clinging share
    // K_c·v is viscous and does not travel with the front. Joukowsky:
    // Δp = ρ·c·Δv_a = 1400·1128.57·0.216071 = 341 390 Pa.
    // With 10 m cells the first step adds the friction over c·Δt = 0.9·10 m at v_e = 0.3·1.148585 = 0.344576:
    // 48·0.030·0.344576/0.0762² + 6·7.18204/0.0762 = 85.45 + 565.51 = 650.96 Pa/m → 5.86 kPa;
    // tolerance 2.5 %.
    let h = Hydraulics::typical_obm(hole(3000.0), 3000.0, 9.81);
    let c = h.wave_speed_m_s();
    assert!((c - 1128.57).abs() < 0.01);
    let model = Model::new(&h, &[dp(0.0, 3000.0)]).unwrap();
    let r = transient(
        &model,
        &[0.0, 3000.0],
        |t, v| v.fill(if t > 0.0 { 0.3 } else { 0.0 }),
        &TransientSpec {
            cell_length_m: 10.0,
            ..TransientSpec::new(10.0)
        },
        3000.0,
        9.81,
    )
    .unwrap();
    let joukowsky: f64 = 1400.0 * 1128.57 * 0.216071;
    assert!((joukowsky - 341_390.0).abs() < 10.0);
    let first = r.bit_pressure_pa[1];
    assert!(
        (first - joukowsky).abs() < 0.025 * joukowsky,
        "{first} vs {joukowsky}"
    );
    // and exactly Joukowsky plus that friction, to 0.1 %
    assert!(
        (first - (joukowsky + 5858.7)).abs() < 0.001 * joukowsky,
        "{first}"
    );
    // Behind the front the moving pipe drags the mud down all along the string (the
    // clinging term of the friction, yield stress included), so the bit pressure keeps
    // rising towards the steady surge instead of holding at the Joukowsky value; the
    // wave's reflection is tested in a thin mud below.
    let steady = model.steady(0.3).unwrap().surge_pressure_pa;
    let rising = r.bit_pressure_pa.windows(2).take(500).all(|w| w[1] >= w[0]);
    assert!(rising && r.max_pa > first && r.max_pa > 0.5 * steady);
}

#[test]
fn reflection_time_and_sign_in_a_thin_mud() {
    // water-like mud (μp = 1 mPa·s, τy = 0) at a small step so friction is small: after
    // the step the bit sees +ρ·c·Δv_a until the wave reflected (inverted) at the open top
    // returns at 2L/c and turns it into about −ρ·c·Δv_a. ρ = 1000, K = 2.0e9 → c = 1414.214 m/s;
    // L = 2000 m → 2L/c = 2.8284 s; Δv = 0.02 m/s, Δv_a = 0.02·0.720238 = 0.0144048 m/s,
    // ρ·c·Δv_a = 20 371 Pa. Laminar (Re = 1000·0.023·0.0622/0.001 ≈ 1430), friction
    // 48·0.001·0.023/0.0762² = 0.19 Pa/m, ≤ 380 Pa over the string: tolerance 5 %.
    let mut h = Hydraulics::typical_obm(hole(2000.0), 2000.0, 9.81);
    h.mud_density_kg_m3 = 1000.0;
    h.plastic_viscosity_pa_s = 0.001;
    h.yield_point_pa = 0.0;
    h.bulk_modulus_pa = 2.0e9;
    // Courant number 1: the characteristics carry the front without smearing
    let model = Model::new(&h, &[dp(0.0, 2000.0)]).unwrap();
    let spec = TransientSpec {
        cell_length_m: 10.0,
        time_step_s: Some(10.0 / h.wave_speed_m_s()),
        ..TransientSpec::new(4.0)
    };
    let r = transient(&model, &[0.0], |_, v| v.fill(0.02), &spec, 2000.0, 9.81).unwrap();
    let j = 20_371.0;
    let t_back = 2.0 * 2000.0 / 1414.21;
    let dt = r.time_step_s;
    for (t, p) in r.time_s.iter().zip(&r.bit_pressure_pa) {
        if *t > dt && *t < t_back - 1.5 * dt {
            assert!((p - j).abs() < 0.05 * j, "t = {t}: {p}");
        }
    }
    // the pressure turns negative within one step of 2L/c, dropping by 2·ρ·c·Δv_a
    let i = r.bit_pressure_pa.iter().position(|&p| p < 0.0).unwrap();
    assert!(
        (r.time_s[i] - t_back).abs() <= 1.01 * dt,
        "{} vs {t_back}",
        r.time_s[i]
    );
    let drop = r.bit_pressure_pa[i] - r.bit_pressure_pa[i - 1];
    assert!((drop + 2.0 * j).abs() < 0.05 * 2.0 * j, "{drop}");
    assert!(r.min_pa < -0.9 * j);
    // the sharpest rate is that drop over the window: Δt = 10/1414.214 = 7.0711 ms,
    // τ = round(0.1/Δt) = 14 steps = 0.098995 s, 2·20 371/0.098995 = 411 560 Pa/s; 5 %
    assert!(
        (r.rate_window_s - 0.098995).abs() < 1e-5,
        "{}",
        r.rate_window_s
    );
    assert!(
        (r.max_rate_pa_per_s - 411_560.0).abs() < 0.05 * 411_560.0,
        "{}",
        r.max_rate_pa_per_s
    );
}

#[test]
fn mud_at_rest_stays_at_rest() {
    // no motion: no pressure, no chatter from the yield term
    let h = Hydraulics::typical_obm(hole(1000.0), 1000.0, 9.81);
    let model = Model::new(&h, &[dp(0.0, 1000.0)]).unwrap();
    let r = transient(
        &model,
        &[0.0],
        |_, v| v.fill(0.0),
        &TransientSpec::new(5.0),
        1000.0,
        9.81,
    )
    .unwrap();
    assert!(r.bit_pressure_pa.iter().all(|&p| p == 0.0));
    assert_eq!(r.max_rate_pa_per_s, 0.0);
    // hydrostatic 1400·9.81·1000 = 13.734 MPa
    assert!((r.hydrostatic_pa - 13.734e6).abs() < 1.0);
}

#[test]
fn node_depths_are_checked() {
    let h = Hydraulics::typical_obm(hole(1000.0), 1000.0, 9.81);
    let model = Model::new(&h, &[dp(0.0, 1000.0)]).unwrap();
    let spec = TransientSpec::new(1.0);
    let e = transient(
        &model,
        &[0.0, 500.0, 400.0],
        |_, v| v.fill(0.0),
        &spec,
        1000.0,
        9.81,
    )
    .unwrap_err();
    assert_eq!(
        e,
        HydraulicsError::NodeDepths {
            index: 2,
            md_m: 400.0,
            problem: "node depths must be finite and strictly increasing"
        }
    );
    assert!(e.to_string().contains("400"));
    let nan = transient(&model, &[0.0], |_, v| v.fill(f64::NAN), &spec, 1000.0, 9.81);
    assert!(matches!(nan, Err(HydraulicsError::Value { .. })));
}

#[test]
fn courant_above_one_is_an_error() {
    let h = Hydraulics::typical_obm(hole(1000.0), 1000.0, 9.81);
    let model = Model::new(&h, &[dp(0.0, 1000.0)]).unwrap();
    let spec = TransientSpec {
        cell_length_m: 10.0,
        time_step_s: Some(0.02),
        ..TransientSpec::new(1.0)
    };
    let e = transient(&model, &[0.0], |_, v| v.fill(0.1), &spec, 1000.0, 9.81).unwrap_err();
    match e {
        HydraulicsError::Cfl {
            courant,
            max_time_step_s,
            ..
        } => {
            // 1128.57·0.02/10 = 2.257; Δt ≤ 10/1128.57 = 8.861 ms
            assert!((courant - 2.2571).abs() < 1e-3);
            assert!((max_time_step_s - 8.8607e-3).abs() < 1e-6);
        }
        other => panic!("{other}"),
    }
}

#[test]
fn sampled_record_up_positive_matches_the_closure() {
    // the simulator's convention (positive up) is turned before use; a linear record of
    // two samples equals the same linear closure
    let h = Hydraulics::typical_obm(hole(1000.0), 1000.0, 9.81);
    let model = Model::new(&h, &[dp(0.0, 1000.0)]).unwrap();
    let nodes = [0.0, 500.0, 1000.0];
    let values = [0.0, 0.0, 0.0, -0.4, -0.4, -0.4];
    let samples = NodeVelocities {
        node_md_m: &nodes,
        sample_interval_s: 4.0,
        values_m_s: &values,
        sign: VelocitySign::PositiveUp,
    };
    let spec = TransientSpec::new(4.0);
    let a = transient_sampled(&model, &samples, &spec, 1000.0, 9.81).unwrap();
    let b = transient(
        &model,
        &nodes,
        |t, v| v.fill(0.1 * t.min(4.0)),
        &spec,
        1000.0,
        9.81,
    )
    .unwrap();
    for (x, y) in a.bit_pressure_pa.iter().zip(&b.bit_pressure_pa) {
        assert!((x - y).abs() <= 1e-9 * y.abs().max(1.0));
    }
    assert!(a.max_pa > 0.0);
    let long = TransientSpec::new(5.0);
    assert!(matches!(
        transient_sampled(&model, &samples, &long, 1000.0, 9.81),
        Err(HydraulicsError::RecordTooShort { .. })
    ));
    let ragged = NodeVelocities {
        values_m_s: &values[..5],
        ..samples
    };
    assert!(matches!(
        transient_sampled(&model, &ragged, &spec, 1000.0, 9.81),
        Err(HydraulicsError::Samples { .. })
    ));
}

#[test]
fn yield_solver_cases() {
    // g(Q) = c0 − m·Q − β1·σ(Q − q1) − β2·σ(Q − q2)
    // far right: Q = (10 − 1 − 1)/1 = 8
    assert_eq!(
        solve_with_yield(10.0, 1.0, 1.0, 0.0, 1.0, 0.0),
        (8.0, 1.0, 1.0)
    );
    // stuck at the shared breakpoint: |c0| ≤ β1 + β2 → Q = 0, σ = c0/(β1 + β2) = 0.25
    assert_eq!(
        solve_with_yield(1.0, 1.0, 2.0, 0.0, 2.0, 0.0),
        (0.0, 0.25, 0.25)
    );
    // between breakpoints q1 = −1, q2 = 5: Q = (2 − 1 + 1)/1 = 2, σ1 = +1, σ2 = −1
    assert_eq!(
        solve_with_yield(2.0, 1.0, 1.0, -1.0, 1.0, 5.0),
        (2.0, 1.0, -1.0)
    );
    // c0 = 3, m = 1, β1 = 1 at q1 = −2, β2 = 4 at q2 = 1: just left of q2
    // g = 3 − 1 − 1 + 4 = 5 > 0, just right g = 3 − 1 − 1 − 4 = −3 < 0, so Q = 1 with
    // σ2 = (3 − 1 − 1)/4 = 0.25
    assert_eq!(
        solve_with_yield(3.0, 1.0, 1.0, -2.0, 4.0, 1.0),
        (1.0, 1.0, 0.25)
    );
    // left: Q = (−10 + 1 + 1)/2 = −4
    assert_eq!(
        solve_with_yield(-10.0, 2.0, 1.0, 0.0, 1.0, 3.0),
        (-4.0, -1.0, -1.0)
    );
}
