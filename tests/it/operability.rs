//! Operability at a site through `stickslip operability` on the thesis base case (read from
//! its file): the JSON contract, a sea state checked by hand through the criterion, the
//! persistence of a hand-made hindcast, the distributed critical displacement against an
//! independent soft-string integration, and the overrides the contract names. The bad site,
//! vessel and hindcast files are in `bad_input`'s table.

use crate::util::{json, num, scratch, scratch_with, stickslip_in, thesis_arg};

/// `stickslip operability THESIS-BASE ARGS --json` in `dir`.
fn op(args: &[&str], dir: &std::path::Path) -> serde_json::Value {
    let thesis = thesis_arg();
    let mut all = vec!["operability", thesis.as_str()];
    all.extend(args);
    json(&all, dir)
}

const NO_SPOT: &str = "operability.spot_check_connections=0";

#[test]
fn the_json_contract_and_the_default_site() {
    let d = scratch("op-contract");
    let v = op(&["--set", NO_SPOT], &d);
    assert_eq!(v["site"]["kind"], "kvitebjorn");
    // Kvitebjørn: Hs cells of 0.5 m from 0 to 15 m × Tp cells of 1 s from 2 to 26 s
    assert_eq!(v["sea_states"].as_array().unwrap().len(), 30 * 24);
    assert_eq!(v["time_in_slips_s"], 120.0);
    assert_eq!(v["window_h"], 12.0);
    let total: f64 = v["sea_states"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["probability"].as_f64().unwrap())
        .sum();
    assert!((total - 1.0).abs() < 1e-12, "{total}");
    for s in v["sea_states"].as_array().unwrap() {
        for k in [
            "hs_m",
            "tp_s",
            "probability",
            "gamma",
            "heave_significant_m",
            "heave_tz_s",
            "design_amplitude_m",
        ] {
            assert!(s[k].is_number(), "{k} in {s}");
        }
        assert!(s["required_rpm"].is_null() || s["required_rpm"].as_f64().unwrap() >= 0.0);
    }
    let none = v["no_rotation_operability"].as_f64().unwrap();
    assert!((0.0..=1.0).contains(&none));
    let curve = v["operability_vs_rpm"].as_array().unwrap();
    assert_eq!(curve.first().unwrap()["rpm"], 0.0);
    assert_eq!(curve.last().unwrap()["rpm"], 400.0);
    // the curve starts at the no-rotation share and never falls with speed
    assert!((curve[0]["operability"].as_f64().unwrap() - none).abs() < 1e-12);
    let ops: Vec<f64> = curve
        .iter()
        .map(|p| p["operability"].as_f64().unwrap())
        .collect();
    assert!(ops.windows(2).all(|w| w[1] >= w[0] - 1e-15));
    let concepts = v["concepts"].as_array().unwrap();
    assert_eq!(concepts.len(), 3);
    for c in concepts {
        for k in ["name", "rpm_capacity", "operability", "limiting_hs_m"] {
            assert!(c.get(k).is_some(), "{k} in {c}");
        }
        let op = c["operability"].as_f64().unwrap();
        assert!(op >= none - 1e-12 && op <= 1.0, "{c}");
        for l in c["limiting_hs_m"].as_array().unwrap() {
            assert!(l["tp_s"].is_number());
        }
    }
    // no hindcast: no persistence
    assert!(v["hours"].is_null() && v["no_rotation_mean_wait_h"].is_null());
}

#[test]
fn one_sea_state_by_hand_through_the_criterion() {
    // One cell, Hs 4.25 m / Tp 10.5 s, through an RAO of 1 everywhere: the rig heaves with the
    // wave, so m₀ = (Hs/4)² exactly (the spectrum is scaled to 4√m₀ = Hs). By hand:
    //   γ = 1 (DNV's rule: T_p/√H_s = 5.09 ≥ 5), T_z = 0.714850·T_p = 7.5059 s (`metocean.rs`)
    //   N = D/T_z, a = √(2·m₀·ln N)                       (Longuet-Higgins 1952)
    //   2a > x_crit = 1.8416 m (eq. 5.17 of the base case) → a window
    //   T₁ = (2/ω)·asin(x_crit/(2a)), ω = 2π/T_z            (eq. 5.24, exact)
    //   RPM = f·θ/(2π)·60/T₁, f = 2/3, θ = 55.93 rad        (eq. 5.30)
    // a ≈ 2.50 m, T₁ ≈ 0.90 s and RPM ≈ 395: more than any concept turns (250 rpm at most)
    let d = scratch_with(
        "op-by-hand",
        &[
            ("one.csv", "hs_m,tp_s,probability\n4.25,10.5,1\n"),
            ("unit.csv", "period_s,heave_rao\n1,1\n60,1\n"),
        ],
    );
    let v = op(
        &[
            "--scatter",
            "one.csv",
            "--rao",
            "unit.csv",
            "--set",
            NO_SPOT,
        ],
        &d,
    );
    let s = &v["sea_states"][0];
    let hs: f64 = 4.25;
    assert!((num(&s["heave_significant_m"]) - hs).abs() < 1e-9, "{s}");
    let (tz, gamma) = crate::metocean::tz_by_hand(hs, 10.5);
    assert_eq!(gamma, 1.0);
    assert_eq!(num(&s["gamma"]), 1.0, "{s}");
    assert!((tz - 7.5059).abs() < 1e-4, "{tz}");
    assert!((num(&s["heave_tz_s"]) / tz - 1.0).abs() < 1e-9, "{s}");
    let m0 = (hs / 4.0).powi(2);
    let n: f64 = 120.0 / tz;
    let a = (2.0 * m0 * n.ln()).sqrt();
    assert!((num(&s["design_amplitude_m"]) - a).abs() < 1e-9);
    let x = num(&v["critical_displacement_m"]);
    assert!((x - 1.8416).abs() < 1e-3);
    let omega = 2.0 * std::f64::consts::PI / tz;
    let t1 = 2.0 / omega * (x / (2.0 * a)).asin();
    let theta = num(&v["twist_rad"]);
    let rpm = 2.0 / 3.0 * theta / (2.0 * std::f64::consts::PI) * 60.0 / t1;
    assert!((390.0..400.0).contains(&rpm), "{rpm}");
    let printed = num(&s["required_rpm"]);
    assert!((printed - rpm).abs() < 1e-6 * rpm, "{printed} vs {rpm}");
    // the cell is the whole year, and every concept turns slower than it needs: none of
    // them is operable in it
    let concepts = v["concepts"].as_array().unwrap();
    assert_eq!(concepts.len(), 3);
    for c in concepts {
        let cap = num(&c["rpm_capacity"]);
        assert!(cap < rpm, "{c}");
        assert_eq!(num(&c["operability"]), 0.0, "{c}");
    }
    assert_eq!(v["no_rotation_operability"], 0.0);
    // the curve steps from 0 to 1 at the required speed
    for p in v["operability_vs_rpm"].as_array().unwrap() {
        let r = num(&p["rpm"]);
        let o = num(&p["operability"]);
        assert_eq!(o, if r >= rpm { 1.0 } else { 0.0 }, "{p}");
    }
}

#[test]
fn the_persistence_of_a_hand_made_hindcast() {
    // 48 hourly rows: calm (Hs 0.25 m, no rotation needed) for hours 0–9, a storm (Hs 14 m,
    // nothing operable without rotation) for 10–19, calm for 20–47. A 6 h window:
    //   starts 0–4: wait 0;  starts 5–9: the next window starts at 20 → 15, 14, 13, 12, 11;
    //   starts 10–19: 10 … 1;  starts 20–42: 0;  starts 43–47: no window after, not counted.
    //   mean = (65 + 55) / 43 = 2.7907 h
    let d = scratch("op-hindcast");
    let mut csv = String::from("time,hs_m,tp_s\n");
    for h in 0..48 {
        let hs = if (10..20).contains(&h) { 14.0 } else { 0.25 };
        csv.push_str(&format!(
            "2001-01-{:02}T{:02}:00:00Z,{hs},12\n",
            1 + h / 24,
            h % 24
        ));
    }
    std::fs::write(d.join("h.csv"), csv).unwrap();
    let v = op(
        &[
            "--hindcast",
            "h.csv",
            "--set",
            NO_SPOT,
            "--set",
            "operability.window=\"6 h\"",
        ],
        &d,
    );
    assert_eq!(v["site"]["kind"], "hindcast");
    assert_eq!(v["hours"], 48.0);
    assert_eq!(v["window_h"], 6.0);
    let w = v["no_rotation_mean_wait_h"].as_f64().unwrap();
    assert!((w - 120.0 / 43.0).abs() < 1e-12, "{w}");
    // 10 storm hours of 48: the no-rotation share
    assert!((v["no_rotation_operability"].as_f64().unwrap() - 38.0 / 48.0).abs() < 1e-12);
    for c in v["concepts"].as_array().unwrap() {
        assert!(c["mean_wait_h"].is_number(), "{c}");
    }
    // the time in slips is an override too
    let v = op(
        &[
            "--hindcast",
            "h.csv",
            "--set",
            NO_SPOT,
            "--set",
            "operability.time_in_slips=\"150 s\"",
        ],
        &d,
    );
    assert_eq!(v["time_in_slips_s"], 150.0);
}

#[test]
fn a_gap_in_a_hindcast_is_a_warning_and_no_window_spans_it() {
    // 12 calm hours, a 6 h gap, 12 calm hours; a 12 h window fits on each side only
    let d = scratch("op-gap");
    let mut csv = String::from("time,hs_m,tp_s\n");
    for h in (0..12).chain(18..30) {
        csv.push_str(&format!(
            "2001-01-{:02}T{:02}:00:00Z,0.25,8\n",
            1 + h / 24,
            h % 24
        ));
    }
    std::fs::write(d.join("g.csv"), csv).unwrap();
    let thesis = thesis_arg();
    let (code, out, err) = stickslip_in(
        &[
            "operability",
            &thesis,
            "--hindcast",
            "g.csv",
            "--set",
            NO_SPOT,
            "--json",
        ],
        &d,
    );
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("warning") && err.contains("g.csv"), "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    // windows of 12 h start only at hour 0 and hour 18 (none spans the gap): starts 1–11 wait
    // for hour 18 (waits run through the gap: time passes unrecorded), 18 − s = 17 … 7 h;
    // starts 19–29 have no window after them and are not counted:
    //   mean = (0 + (17 + 7)·11/2 + 0) / 13 = 132/13 = 10.154 h
    // (were the gap spanned, starts 1–6 would find a window at once)
    let w = v["no_rotation_mean_wait_h"].as_f64().unwrap();
    assert!((w - 132.0 / 13.0).abs() < 1e-12, "{w}");
}

#[test]
fn the_distributed_critical_displacement_of_the_base_case() {
    // x_d = ∫₀ᴸ F_below(z)/(E·A(z)) dz, each element carrying the drag of the string below
    // it, against eq. 5.17's lumped 1.842 m: by the soft-string model written out in
    // `soft_string.rs`, 1.0678 m with the hoisting normal forces and 0.9743 m with the
    // static ones, to the program's grid (2e-4)
    let d = scratch("op-distributed");
    let thesis = thesis_arg();
    let m = json(&["mechanics", &thesis], &d);
    let x = num(&m["critical_displacement_distributed_m"]);
    let xs = num(&m["critical_displacement_distributed_static_m"]);
    let well = crate::soft_string::thesis_string(80.0, 18_000.0 * 0.3048);
    let hoisting = well.surface(true).distributed_critical_displacement;
    let statik = well.surface(false).distributed_critical_displacement;
    assert!(
        (hoisting - 1.0678).abs() < 1e-4 && (statik - 0.9743).abs() < 1e-4,
        "{hoisting} {statik}"
    );
    assert!(
        (x / hoisting - 1.0).abs() < 2e-4,
        "{x} against {hoisting} by hand"
    );
    assert!(
        (xs / statik - 1.0).abs() < 2e-4,
        "{xs} against {statik} by hand"
    );
    // the distributed basis lowers the threshold: fewer sea states need no rotation
    let lumped = op(&["--set", NO_SPOT], &d);
    let dist = op(
        &["--set", NO_SPOT, "--set", "operability.basis=Distributed"],
        &d,
    );
    assert!((num(&dist["critical_displacement_m"]) - x).abs() < 1e-12);
    assert!(num(&dist["no_rotation_operability"]) < num(&lumped["no_rotation_operability"]));
    for (a, b) in lumped["concepts"]
        .as_array()
        .unwrap()
        .iter()
        .zip(dist["concepts"].as_array().unwrap())
    {
        assert!((num(&a["operability_other_basis"]) - num(&b["operability"])).abs() < 1e-12);
    }
}

/// A J-shaped well to 2000 m MD (kick-off 500 m, 3°/30 m to 60°) with one section of 5.5 in
/// pipe (4.778 in ID, 5.5 in contact OD) in an 8.5 in hole, 1400 kg/m³ mud with PV 30 cP and
/// YP 15 lbf/100 ft², closed end, pore and fracture pressure as given.
fn j_well(pore: &str, fracture: &str) -> String {
    format!(
        r#"Study(
    name: "J well",
    well: JShape(kick_off: "500 m", build_rate: "3 deg/30 m", sail_angle: "60 deg", total_depth: "2000 m"),
    string: [(name: "DP", length: "rest", od: "5.5 in", id: "4.778 in", weight: "32.59 kg/m", contact_od: "5.5 in")],
    steel: (youngs_modulus: "200 GPa", shear_modulus: "79.3 GPa"),
    friction: 0.18,
    mud_density: "1400 kg/m3",
    step: "1 m",
    heave: (height: "2 m", period: "12 s"),
    restore_fraction: 0.666667,
    hydraulics: (hole: [(to: "2000 m", diameter: "8.5 in")], plastic_viscosity: "30 cP", yield_point: "15 lbf/100ft2", pipe_end: Closed, pore_pressure: "{pore}", fracture_pressure: "{fracture}"),
)
"#
    )
}

#[test]
fn one_sea_state_by_hand_through_the_pressure_window() {
    use std::f64::consts::PI;
    // one cell, Hs 2 m / Tp 10 s, through an RAO of 1: the rig heaves with the wave
    let run = |name: &str, pore: &str, fracture: &str| {
        let d = scratch_with(
            name,
            &[
                ("s.ron", &j_well(pore, fracture)),
                ("one.csv", "hs_m,tp_s,probability\n2,10,1\n"),
                ("unit.csv", "period_s,heave_rao\n1,1\n60,1\n"),
            ],
        );
        json(
            &[
                "operability",
                "s.ron",
                "--scatter",
                "one.csv",
                "--rao",
                "unit.csv",
                "--set",
                NO_SPOT,
            ],
            &d,
        )
    };
    // a wide window first: 1.0 sg pore, 2.5 sg fracture
    let wide = run("op-pressure-wide", "1.0 sg", "2.5 sg");
    let s = &wide["sea_states"][0];
    let a = s["design_amplitude_m"].as_f64().unwrap();
    let tz = s["heave_tz_s"].as_f64().unwrap();
    // the design heave's peak speed: the design amplitude at the heave's T_z, v = a·2π/T_z
    let v = a * 2.0 * PI / tz;
    assert!((s["design_heave_speed_m_s"].as_f64().unwrap() - v).abs() < 1e-12);
    // closed-end steady surge by hand (Burkhardt 1961, Bourgoyne et al. 1986 eq. 4.77c in
    // SI with the exact slot constants): α = 5.5/8.5, K_c = −1/(2·ln α) − α²/(1 − α²)
    // = 0.428347; v_a = v·(d²/(D² − d²) + K_c) = v·(30.25/42 + 0.428347);
    // dp/dL = 48·μp·v_a/Δ² + 6·τy/Δ with Δ = 3 in = 0.0762 m, μp = 0.030 Pa·s,
    // τy = 15 lbf/100 ft² = 7.182039 Pa; over 2000 m MD
    let alpha: f64 = 5.5 / 8.5;
    let kc = -1.0 / (2.0 * alpha.ln()) - alpha * alpha / (1.0 - alpha * alpha);
    let va = v * (30.25 / 42.0 + kc);
    let gradient = 48.0 * 0.030 * va / 0.0762_f64.powi(2) + 6.0 * 7.182_039 / 0.0762;
    let surge = 2000.0 * gradient;
    let printed = s["steady_surge_pa"].as_f64().unwrap();
    assert!(
        (printed / surge - 1.0).abs() < 1e-4,
        "{printed} Pa against {surge} Pa by hand"
    );
    assert_eq!(s["pressure_inside_window"], true);
    // the static BHP by hand: TVD = 500 + R·sin 60° + (2000 − 500 − R·π/3)·cos 60° with
    // R = 30/(3·π/180) = 572.958 m: 500 + 496.196 + 450.000 = 1446.196 m; ρ·g·TVD with
    // g = 9.81 m/s²
    let r = 30.0 / (3.0 * PI / 180.0);
    let tvd = 500.0 + r * (PI / 3.0).sin() + (1500.0 - r * PI / 3.0) * 0.5;
    assert!((tvd - 1446.196).abs() < 1e-3);
    let static_bhp = 1400.0 * 9.81 * tvd;
    // with the wide window nothing is lost to pressure
    assert_eq!(wide["no_rotation_pressure_limited_share"], 0.0);
    for c in wide["concepts"].as_array().unwrap() {
        assert_eq!(c["pressure_limited_share"], 0.0, "{c}");
    }
    // now a fracture pressure half a surge above the static BHP: the surge crosses it, so
    // the one sea state is lost to pressure for every concept and for no rotation; what each
    // had with the wide window is now its pressure-limited share
    let fracture = format!("{} MPa", (static_bhp + 0.5 * surge) / 1e6);
    let narrow = run("op-pressure-narrow", "1.0 sg", &fracture);
    assert_eq!(narrow["sea_states"][0]["pressure_inside_window"], false);
    assert_eq!(narrow["no_rotation_operability"], 0.0);
    assert_eq!(
        narrow["no_rotation_pressure_limited_share"],
        wide["no_rotation_operability"]
    );
    let wide_c = wide["concepts"].as_array().unwrap();
    for (c, w) in narrow["concepts"].as_array().unwrap().iter().zip(wide_c) {
        assert_eq!(c["operability"], 0.0, "{c}");
        assert_eq!(c["pressure_limited_share"], w["operability"], "{c}");
    }
    // and at least one of them had the state to lose (the test means something)
    let lost: f64 = wide_c
        .iter()
        .map(|c| c["operability"].as_f64().unwrap())
        .sum::<f64>()
        + wide["no_rotation_operability"].as_f64().unwrap();
    assert!(lost > 0.0, "{wide}");
}

#[test]
fn the_text_shows_the_share_lost_to_pressure_where_the_study_sets_a_window() {
    // the thesis base sets no pore or fracture pressure: the placeholders limit nothing and
    // the column is left out
    let d = scratch("op-pressure-text");
    let thesis = thesis_arg();
    let (code, out, err) = stickslip_in(&["operability", &thesis, "--set", NO_SPOT], &d);
    assert_eq!(code, 0, "{err}");
    assert!(!out.contains("lost to pressure"), "{out}");
    // a study with both sides: the column is there, and a 1.0–2.5 sg window around 1.4 sg
    // mud loses nothing at Hs 2 m (the hand check above)
    std::fs::write(d.join("s.ron"), j_well("1.0 sg", "2.5 sg")).unwrap();
    std::fs::write(d.join("one.csv"), "hs_m,tp_s,probability\n2,10,1\n").unwrap();
    let (code, out, err) = stickslip_in(
        &[
            "operability",
            "s.ron",
            "--scatter",
            "one.csv",
            "--set",
            NO_SPOT,
        ],
        &d,
    );
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("lost to pressure"), "{out}");
    assert!(
        out.contains("out of the study's window in 0.0 % of the year for no rotation"),
        "{out}"
    );
}
