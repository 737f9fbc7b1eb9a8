//! Operability's rules, each checked by hand through `stickslip operability`: every
//! concept's deliverable speed from its own limits, a one-sea-state site that a concept
//! either can or cannot work in, the swivel sub's activation budget, the rule for a concept
//! that fails a check the sea does not change, the waiting on weather saved and what it is
//! worth, a derived trade-study criterion on operability, the time-domain spot check at the
//! edge of each concept's operable region, the flags' file errors and the progress
//! indicator's silence on a pipe.
//!
//! The hand calculations share one basis, the thesis base case (read from its file,
//! `concepts/thesis-base.ron`) and an RAO of 1 everywhere, so that the rig heaves with the
//! wave: m₀ = (H_s/4)² (the spectrum is scaled to 4√m₀ = H_s), γ by DNV's rule, T_z from
//! DNV's JONSWAP integrated in `metocean.rs` (0.714850·T_p at γ = 1), N = D/T_z with
//! D = 120 s, the design amplitude a = √(2·m₀·ln N) (Longuet-Higgins 1952), a window
//! T₁ = (2/ω)·asin(x_crit/(2a)) with ω = 2π/T_z (eq. 5.24, exact) where 2a > x_crit =
//! 1.8416 m (eq. 5.17), and the minimum speed RPM = f·θ/(2π)·60/T₁ with f = 2/3 and the
//! printed twist θ (eq. 5.30).

use std::f64::consts::PI;
use std::path::Path;

use crate::util::{json, num, scratch_with, stickslip_in, thesis_arg, Scratch};

const NO_SPOT: &str = "operability.spot_check_connections=0";
/// An RKB rated for what it reacts on the thesis base case: the RKB check is the make-up
/// torque plus the string's (59.09 + 22.44 = 81.5 kN·m, 60.1 kft·lbf) against the 54.2 kN·m
/// (40 kft·lbf) of the thesis's RKB, which fails; 80,000 ft·lbf = 108.5 kN·m passes it, so
/// the rules below are checked on an IRN whose checks the sea does not change all pass.
const RKB_RATED: &str = "concepts.rotating_irn.rkb_max_torque=\"80000 ft*lbf\"";
/// An RAO of 1 at every period.
const UNIT_RAO: &str = "period_s,heave_rao\n1,1\n60,1\n";

/// `stickslip operability THESIS-BASE ARGS --json` in `dir`: the parsed result.
fn op(args: &[&str], dir: &Path) -> serde_json::Value {
    let thesis = thesis_arg();
    let mut all = vec!["operability", thesis.as_str()];
    all.extend(args);
    json(&all, dir)
}

fn concept<'a>(v: &'a serde_json::Value, name: &str) -> &'a serde_json::Value {
    match v["concepts"]
        .as_array()
        .and_then(|a| a.iter().find(|c| c["name"] == name))
    {
        Some(c) => c,
        None => panic!("no concept {name} in {}", v["concepts"]),
    }
}

/// The hand calculation of the module docs for one printed sea state: (a, T₁, RPM), or
/// `None` for the RPM where 2a ≤ x_crit. γ by DNV's rule and T_z from DNV's spectrum
/// integrated in `metocean.rs` (the closed form for γ = 1), each asserted against the
/// printed one.
fn by_hand(v: &serde_json::Value, s: &serde_json::Value) -> (f64, Option<f64>) {
    let hs = num(&s["hs_m"]);
    let (tz, gamma) = crate::metocean::tz_by_hand(hs, num(&s["tp_s"]));
    assert!((num(&s["gamma"]) - gamma).abs() < 1e-12, "γ {gamma}: {s}");
    assert!(
        (num(&s["heave_tz_s"]) / tz - 1.0).abs() < 1e-5,
        "T_z {tz} s: {s}"
    );
    let m0 = (hs / 4.0).powi(2);
    let a = (2.0 * m0 * (num(&v["time_in_slips_s"]) / tz).ln()).sqrt();
    assert!(
        (num(&s["design_amplitude_m"]) - a).abs() < 1e-7 * a.max(1.0),
        "{s}"
    );
    let x = num(&v["critical_displacement_m"]);
    if x >= 2.0 * a {
        return (a, None);
    }
    let t1 = 2.0 / (2.0 * PI / tz) * (x / (2.0 * a)).asin();
    let rpm = 2.0 / 3.0 * num(&v["twist_rad"]) / (2.0 * PI) * 60.0 / t1;
    (a, Some(rpm))
}

/// A fresh directory with the unit RAO and the given files.
fn site_dir(name: &str, files: &[(&str, &str)]) -> Scratch {
    let mut all = vec![("unit.csv", UNIT_RAO)];
    all.extend_from_slice(files);
    scratch_with(name, &all)
}

/// A fixed PDM stack: 3 DuraMax motors in parallel on a 4:1 planetary stage at 285 gpm each.
const PDM_STACK: [&str; 8] = [
    "--set",
    "concepts.pdm_tool.motor=\"Ultra XL/VS 4 3/4 DuraMax\"",
    "--set",
    "concepts.pdm_tool.motors=3",
    "--set",
    "concepts.pdm_tool.gear_ratio=4",
    "--set",
    "concepts.pdm_tool.flow=\"285 gpm\"",
];

#[test]
fn each_concepts_rotary_speed_from_its_own_limits() {
    let d = site_dir(
        "opc-capacity",
        &[("one.csv", "hs_m,tp_s,probability\n2.25,10.5,1\n")],
    );
    let mut args = vec![
        "--scatter",
        "one.csv",
        "--rao",
        "unit.csv",
        "--set",
        NO_SPOT,
        "--set",
        RKB_RATED,
    ];
    args.extend(PDM_STACK);
    let v = op(&args, &d);
    // PDM tool, the stack's output speed (section 7.1.1: speed = speed-to-flow × flow ÷ i):
    //   0.27 rev/gal × 285 gpm ÷ 4 = 19.2375 rpm (motor data: Baker Hughes 2016, p. 108).
    //   Its power, 3 × 47 kW = 141 kW, caps the speed only above a torque of
    //   141 kW ÷ (19.2375 rpm · 2π/60) = 70.0 kN·m at the tool, far above the base case's
    //   22.4 kN·m (`stickslip concepts`).
    let pdm = num(&concept(&v, "PDM tool")["rpm_capacity"]);
    assert!((pdm - 0.27 * 285.0 / 4.0).abs() < 1e-6, "{pdm}");
    // swivel sub: it passes the top drive's speed through, the rated 250 rpm
    let swivel = num(&concept(&v, "Swivel sub")["rpm_capacity"]);
    assert!((swivel - 250.0).abs() < 1e-9, "{swivel}");
    // rotating IRN: min(RKB rated 250 rpm, top drive 250 rpm − spin speed difference 20 rpm)
    // = 230 rpm; its 1000 hp would cap it only above 745.7 kW ÷ (230·2π/60) = 31.0 kN·m of
    // surface torque (22.4 kN·m on the base case)
    let irn = num(&concept(&v, "Rotating IRN")["rpm_capacity"]);
    assert!((irn - 230.0).abs() < 1e-9, "{irn}");
    // a slower RKB takes over: min(200, 230) = 200 rpm
    let mut slow = args.clone();
    slow.extend(["--set", "concepts.rotating_irn.rkb_max_speed=\"200 rpm\""]);
    let v = op(&slow, &d);
    let irn = num(&concept(&v, "Rotating IRN")["rpm_capacity"]);
    assert!((irn - 200.0).abs() < 1e-9, "{irn}");
    // and a faster top drive lifts the swivel sub's: 300 rpm
    let mut fast = args.clone();
    fast.extend([
        "--set",
        "concepts.rotating_irn.top_drive_max_speed=\"300 rpm\"",
    ]);
    let v = op(&fast, &d);
    let swivel = num(&concept(&v, "Swivel sub")["rpm_capacity"]);
    assert!((swivel - 300.0).abs() < 1e-9, "{swivel}");
}

#[test]
fn one_sea_state_is_operable_where_the_speed_suffices_and_not_where_it_falls_short() {
    // H_s 2.25 m, T_p 10.5 s (γ = 1 by DNV's rule: T_p/√H_s = 7 > 5): by the module docs'
    // hand calculation, T_z ≈ 7.5 s, a ≈ 1.32 m, 2a ≈ 2.65 m > x_crit, T₁ ≈ 1.83 s and
    // RPM ≈ 195: more than the PDM stack's 19.2 rpm, less than the IRN's 230 rpm.
    let d = site_dir(
        "opc-one-state",
        &[("one.csv", "hs_m,tp_s,probability\n2.25,10.5,1\n")],
    );
    let mut args = vec![
        "--scatter",
        "one.csv",
        "--rao",
        "unit.csv",
        "--set",
        NO_SPOT,
        "--set",
        RKB_RATED,
    ];
    args.extend(PDM_STACK);
    let v = op(&args, &d);
    let s = &v["sea_states"][0];
    let (_, rpm) = by_hand(&v, s);
    let rpm = match rpm {
        Some(r) => r,
        None => panic!("2a ≤ x_crit: {s}"),
    };
    assert!((150.0..230.0).contains(&rpm), "hand RPM {rpm}");
    assert!((num(&s["required_rpm"]) - rpm).abs() < 1e-6 * rpm, "{s}");
    assert_eq!(
        s["requirement"]["minimum_rpm"].as_f64(),
        Some(num(&s["required_rpm"]))
    );
    assert_eq!(num(&v["no_rotation_operability"]), 0.0);
    // the IRN turns 230 ≥ RPM: the whole (one-state) year; its checks that the sea does not
    // change all pass with its RKB rated for the make-up torque plus the string's
    let irn = concept(&v, "Rotating IRN");
    assert_eq!(irn["failing_sea_independent_checks"], serde_json::json!([]));
    assert_eq!(num(&irn["operability"]), 1.0, "{irn}");
    // the PDM stack's 19.2 rpm < RPM: none of it
    assert_eq!(num(&concept(&v, "PDM tool")["operability"]), 0.0);
    // a slower RKB, 150 rpm < RPM: the IRN loses the state too
    let mut slow = args.clone();
    slow.extend(["--set", "concepts.rotating_irn.rkb_max_speed=\"150 rpm\""]);
    let v = op(&slow, &d);
    assert_eq!(num(&concept(&v, "Rotating IRN")["operability"]), 0.0);
}

#[test]
fn the_swivel_subs_activation_budget_is_a_quarter_of_each_sea_states_heave_period() {
    // The swivel sub stops for 1 s and restores f·θ at the top drive's 250 rpm:
    //   t = 1 + (2/3)·θ/(250·2π/60) s (θ printed; ≈ 2.42 s for θ ≈ 55.9 rad),
    // against T_z/4 of each sea state. Both states below need less than its 250 rpm.
    let d = site_dir(
        "opc-activation",
        &[
            // T_z ≈ 7.5 s: T_z/4 ≈ 1.9 s < t, not operable although 250 rpm > RPM ≈ 195
            ("short.csv", "hs_m,tp_s,probability\n2.25,10.5,1\n"),
            // T_z ≈ 11.8 s: T_z/4 ≈ 2.95 s > t, operable at RPM ≈ 171
            ("long.csv", "hs_m,tp_s,probability\n3.25,16.5,1\n"),
        ],
    );
    for (file, operable) in [("short.csv", false), ("long.csv", true)] {
        let v = op(
            &[
                "--scatter",
                file,
                "--rao",
                "unit.csv",
                "--set",
                NO_SPOT,
                "--set",
                RKB_RATED,
            ],
            &d,
        );
        let s = &v["sea_states"][0];
        let (_, rpm) = by_hand(&v, s);
        let rpm = match rpm {
            Some(r) => r,
            None => panic!("{file}: 2a ≤ x_crit: {s}"),
        };
        assert!(rpm < 250.0, "{file}: {rpm}");
        let t = 1.0 + 2.0 / 3.0 * num(&v["twist_rad"]) / (250.0 * 2.0 * PI / 60.0);
        let budget = num(&s["heave_tz_s"]) / 4.0;
        assert_eq!(t <= budget, operable, "{file}: t {t} s, T_z/4 {budget} s");
        // well away from the edge, so that the verdict is the rule's and not rounding's
        assert!(
            (t - budget).abs() > 0.2,
            "{file}: t {t} s, T_z/4 {budget} s"
        );
        let swivel = concept(&v, "Swivel sub");
        assert_eq!(
            swivel["failing_sea_independent_checks"],
            serde_json::json!([])
        );
        let expected = if operable { 1.0 } else { 0.0 };
        assert_eq!(num(&swivel["operability"]), expected, "{file}: {swivel}");
        // the IRN (its RKB rated for what it reacts) has no such budget: 230 rpm > RPM in
        // both
        assert_eq!(
            num(&concept(&v, "Rotating IRN")["operability"]),
            1.0,
            "{file}"
        );
    }
}

#[test]
fn a_concept_failing_a_check_the_sea_does_not_change_is_operable_only_without_rotation() {
    // Half the year calm (H_s 0.25 m: a ≈ 0.16 m, 2a ≪ x_crit, no rotation needed), half at
    // H_s 2.25 m / T_p 10.5 s (RPM ≈ 195 < the IRN's 230 rpm). An IRN whose tong makes up
    // only 1000 ft·lbf (1.36 kN·m) against the 59.09 kN·m make-up torque fails its tong check,
    // which no sea state changes: it keeps the calm half only, as no mitigation does.
    let d = site_dir(
        "opc-sea-independent",
        &[(
            "two.csv",
            "hs_m,tp_s,probability\n0.25,10.5,0.5\n2.25,10.5,0.5\n",
        )],
    );
    let args = [
        "--scatter",
        "two.csv",
        "--rao",
        "unit.csv",
        "--set",
        NO_SPOT,
        "--set",
        RKB_RATED,
    ];
    let v = op(&args, &d);
    let calm = &v["sea_states"][0];
    assert_eq!(by_hand(&v, calm).1, None);
    assert!(calm["required_rpm"].is_null() && calm["requirement"] == "no_rotation");
    assert_eq!(num(&v["no_rotation_operability"]), 0.5);
    assert_eq!(num(&concept(&v, "Rotating IRN")["operability"]), 1.0);
    let mut weak = args.to_vec();
    weak.extend([
        "--set",
        "concepts.rotating_irn.tong_make_up=\"1000 ft*lbf\"",
    ]);
    let v = op(&weak, &d);
    let irn = concept(&v, "Rotating IRN");
    let failing = irn["failing_sea_independent_checks"].to_string();
    assert!(failing.contains("tong"), "{failing}");
    assert_eq!(num(&irn["operability"]), 0.5, "{irn}");
    // its speed is still its own: the failure does not lower it
    assert!((num(&irn["rpm_capacity"]) - 230.0).abs() < 1e-9);
}

#[test]
fn the_waiting_on_weather_saved_per_well_and_its_cost_by_hand() {
    // 48 hourly rows: calm (H_s 0.25 m → the cell 0–0.5 m at its centre 0.25 m; no rotation)
    // for hours 0–9, H_s 2.3 m / T_p 10.2 s (the cell 2.25 m / 10.5 s: RPM ≈ 195, within
    // the IRN's 230 rpm but not the PDM stack's 19 rpm nor the swivel sub's activation budget)
    // for 10–19, calm for 20–47. A 6 h window:
    //   no rotation: starts 0–4 wait 0; 5–9 wait 15 … 11; 10–19 wait 10 … 1; 20–42 wait 0;
    //     43–47 have no window after them: mean = (65 + 55)/43 = 2.7907 h;
    //   the IRN: every hour operable, starts 0–42 wait 0: mean 0.
    // Saved per well = (2.7907 − 0) h × 6 trips = 16.744 h, worth 16.744/24 × 500 000 USD/day
    // (chapter 8's rig rate) = 348 837 USD; the PDM tool and the swivel sub save nothing.
    let mut csv = String::from("time,hs_m,tp_s\n");
    for h in 0..48 {
        let (hs, tp) = if (10..20).contains(&h) {
            (2.3, 10.2)
        } else {
            (0.25, 12.0)
        };
        csv.push_str(&format!(
            "2001-01-{:02}T{:02}:00:00Z,{hs},{tp}\n",
            1 + h / 24,
            h % 24
        ));
    }
    let d = site_dir("opc-wait", &[("h.csv", &csv)]);
    let mut args = vec![
        "--hindcast",
        "h.csv",
        "--rao",
        "unit.csv",
        "--set",
        NO_SPOT,
        "--set",
        "operability.window=\"6 h\"",
        "--set",
        RKB_RATED,
    ];
    args.extend(PDM_STACK);
    let v = op(&args, &d);
    assert_eq!(num(&v["trips_per_well"]), 6.0);
    assert_eq!(num(&v["rig_rate_usd_per_day"]), 500_000.0);
    let none = 120.0 / 43.0;
    assert!((num(&v["no_rotation_mean_wait_h"]) - none).abs() < 1e-12);
    let irn = concept(&v, "Rotating IRN");
    assert_eq!(num(&irn["mean_wait_h"]), 0.0, "{irn}");
    let hours = none * 6.0;
    assert!(
        (num(&irn["wait_saved_h_per_well"]) - hours).abs() < 1e-9,
        "{irn}"
    );
    let usd = hours / 24.0 * 500_000.0;
    assert!((usd - 348_837.2).abs() < 0.1);
    assert!(
        (num(&irn["wait_saved_usd_per_well"]) - usd).abs() < 1e-6,
        "{irn}"
    );
    for name in ["PDM tool", "Swivel sub"] {
        let c = concept(&v, name);
        assert!((num(&c["mean_wait_h"]) - none).abs() < 1e-12, "{c}");
        assert_eq!(num(&c["wait_saved_h_per_well"]), 0.0, "{c}");
        assert_eq!(num(&c["wait_saved_usd_per_well"]), 0.0, "{c}");
    }
    // more trips, more saved: 3 trips halve it
    args.extend(["--set", "operability.trips_per_well=3"]);
    let v = op(&args, &d);
    let irn = concept(&v, "Rotating IRN");
    assert!((num(&irn["wait_saved_h_per_well"]) - none * 3.0).abs() < 1e-9);
}

#[test]
fn a_derived_criterion_on_operability_scores_by_its_linear_scale() {
    // A criteria file with one criterion scored from `operability.<concept>` through the
    // scale 0 → 3, 1 → 9 (score = 3 + 6·operability), at the two-state site of the
    // sea-independent test: operability 0.5 (PDM stack, below every requirement: the calm
    // half only), 0.5 (swivel sub: T_z/4 < its activation time in the rough half), 1 (IRN,
    // its RKB rated for the make-up torque plus the string's): scores 6, 6, 9.
    let criteria = r#"Criteria(
    concepts: ["PDM tool", "Swivel sub", "Rotating IRN"],
    criteria: [
        (
            name: "Operability",
            scores: [5, 5, 5],
            derived: (input: "operability", scale: (input: (0.0, 1.0), score: (3.0, 9.0)), enabled: true),
        ),
        (
            name: "Cost",
            scores: [6, 8, 5],
        ),
    ],
)
"#;
    let d = site_dir(
        "opc-derived",
        &[
            (
                "two.csv",
                "hs_m,tp_s,probability\n0.25,10.5,0.5\n2.25,10.5,0.5\n",
            ),
            ("c.ron", criteria),
        ],
    );
    let c_path = d.join("c.ron").display().to_string();
    let s_path = d.join("two.csv").display().to_string();
    let r_path = d.join("unit.csv").display().to_string();
    let mut args = vec![
        "score".to_string(),
        thesis_arg(),
        "--json".to_string(),
        "--set".to_string(),
        format!("scoring.criteria=\"{c_path}\""),
        "--set".to_string(),
        format!("operability.scatter=\"{s_path}\""),
        "--set".to_string(),
        format!("operability.rao=\"{r_path}\""),
    ];
    for a in PDM_STACK.into_iter().chain(["--set", RKB_RATED]) {
        args.push(a.to_string());
    }
    let (code, out, err) = stickslip_in(&args, &d);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = match serde_json::from_str(&out) {
        Ok(v) => v,
        Err(e) => panic!("not JSON ({e}): {out}"),
    };
    let text = v.to_string();
    let expected = [
        ("PDM tool", 6.0),
        ("Swivel sub", 6.0),
        ("Rotating IRN", 9.0),
    ];
    let scores = derived_scores(&v, "Operability");
    for (name, score) in expected {
        let got = scores.iter().find(|(n, _)| n == name).map(|(_, s)| *s);
        match got {
            Some(s) => assert!((s - score).abs() < 1e-9, "{name}: {s} vs {score}"),
            None => panic!("no derived score for {name} in {text}"),
        }
    }
}

/// (concept, score) of criterion `name` in `stickslip score --json`'s output.
fn derived_scores(v: &serde_json::Value, name: &str) -> Vec<(String, f64)> {
    let concepts: Vec<String> = v["concepts"]
        .as_array()
        .map(|a| {
            a.iter()
                .map(|c| {
                    c.as_str()
                        .map_or_else(|| c["name"].to_string(), str::to_string)
                })
                .collect()
        })
        .unwrap_or_default();
    let criterion = v["criteria"]
        .as_array()
        .and_then(|a| a.iter().find(|c| c["name"] == name));
    let Some(c) = criterion else {
        panic!("no criterion {name} in {v}");
    };
    let scores = c["scores"].as_array().cloned().unwrap_or_default();
    concepts
        .into_iter()
        .zip(scores)
        .map(|(n, s)| (n, s.as_f64().unwrap_or(f64::NAN)))
        .collect()
}

#[test]
fn the_time_domain_spot_check_at_each_concepts_edge() {
    // Two T_p columns, each a calm cell (H_s 0.5 m) under a storm cell (H_s 14 m), with a
    // short stay in slips (30 s) and one seeded connection per state to keep the run short.
    // With the unit RAO, N = 30/T_z ≈ 4, ln N ≈ 1.3:
    //   H_s 0.5 m: a ≈ √(2·(0.5/4)²·1.3) ≈ 0.2 m, 2a ≈ 0.4 m ≪ x_crit = 1.84 m: no rotation,
    //     operable for every concept;
    //   H_s 14 m (γ = 5: T_p/√H_s = 2.8 ≤ 3.6; T_z ≈ 8.5 s): a ≈ 5.6 m, T₁ = (T_z/π)·
    //     asin(1.84/11.1) ≈ 0.45 s, RPM ≈ 5.93·60/0.45 ≈ 790 (≈ 620 at T_p 12.5 s), more
    //     than any concept's 250 rpm: operable for none.
    // The edge of every concept is the column whose (inside, outside) pair is most probable:
    // T_p 10.5 s (0.3 + 0.3) over T_p 12.5 s (0.2 + 0.2), inside H_s 0.5 m, outside 14 m.
    let d = site_dir(
        "opc-spot",
        &[(
            "s.csv",
            "hs_m,tp_s,probability\n0.5,10.5,0.3\n14,10.5,0.3\n0.5,12.5,0.2\n14,12.5,0.2\n",
        )],
    );
    let v = op(
        &[
            "--scatter",
            "s.csv",
            "--rao",
            "unit.csv",
            "--set",
            "operability.spot_check_connections=1",
            "--set",
            "operability.time_in_slips=\"30 s\"",
            "--set",
            RKB_RATED,
        ],
        &d,
    );
    for s in v["sea_states"].as_array().unwrap() {
        let (_, rpm) = by_hand(&v, s);
        if num(&s["hs_m"]) < 1.0 {
            assert_eq!(rpm, None, "{s}");
        } else {
            assert!(rpm.is_some_and(|r| r > 500.0), "{rpm:?} {s}");
        }
    }
    assert!(
        v["spot_check_skipped"].is_null(),
        "{}",
        v["spot_check_skipped"]
    );
    // the edge, and the quasi-static verdict on each side of it, for every concept; the
    // simulator's verdict beside it, which for a turning string is the simulator's own finding
    // (it may disagree: that is what the check is for), recorded consistently in `agrees`
    let checks = v["spot_checks"].as_array().unwrap();
    assert_eq!(checks.len(), 6, "{checks:?}");
    let edges = |checks: &[serde_json::Value], name: &str| -> Vec<(bool, f64)> {
        let mut mine: Vec<(bool, f64)> = checks
            .iter()
            .filter(|c| c["concept"] == name)
            .map(|c| {
                assert_eq!(num(&c["tp_s"]), 10.5, "{c}");
                assert_eq!(num(&c["probability"]), 0.3, "{c}");
                assert_eq!(c["connections"], 1, "{c}");
                let hs = num(&c["hs_m"]);
                // inside the region (H_s 0.5 m, no rotation needed), outside it (H_s 14 m,
                // more speed than the concept has)
                assert_eq!(c["operable"], hs == 0.5, "{c}");
                let share = num(&c["connections_with_slip"]);
                assert!(share == 0.0 || share == 1.0, "{c}");
                let agrees = if hs == 0.5 { share == 0.0 } else { share > 0.0 };
                assert_eq!(c["agrees"], agrees, "{c}");
                (agrees, hs)
            })
            .collect();
        mine.sort_by(|a, b| a.1.total_cmp(&b.1));
        assert_eq!(
            mine.iter().map(|m| m.1).collect::<Vec<_>>(),
            [0.5, 14.0],
            "{name}: one check inside, one outside"
        );
        mine
    };
    for name in ["PDM tool", "Swivel sub", "Rotating IRN"] {
        edges(checks, name);
    }
    // A concept that cannot turn the string (an IRN whose tong makes up 1000 ft·lbf against
    // the 59.09 kN·m make-up torque fails a check no sea changes) is simulated without
    // rotation, and there the simulator's verdict is physics, not a finding: at H_s 0.5 m the
    // heave's 2a ≈ 0.4 m is well short of the 1.07 m at which the distributed slip front
    // reaches the bit (and of x_crit = 1.84 m), so the BHA never slips; at 14 m 2a ≈ 11 m is
    // six times x_crit and it does. Both sides agree.
    let weak = op(
        &[
            "--scatter",
            "s.csv",
            "--rao",
            "unit.csv",
            "--set",
            "operability.spot_check_connections=1",
            "--set",
            "operability.time_in_slips=\"30 s\"",
            "--set",
            RKB_RATED,
            "--set",
            "concepts.rotating_irn.tong_make_up=\"1000 ft*lbf\"",
        ],
        &d,
    );
    let checks = weak["spot_checks"].as_array().unwrap();
    assert_eq!(edges(checks, "Rotating IRN"), [(true, 0.5), (true, 14.0)]);
    // turned off, it says so
    let v = op(
        &["--scatter", "s.csv", "--rao", "unit.csv", "--set", NO_SPOT],
        &d,
    );
    assert_eq!(v["spot_checks"], serde_json::json!([]));
    assert_eq!(v["spot_check_skipped"]["kind"], "off");
}

/// `operability ARGS` in a directory holding `files` fails with exit 1, nothing on stdout,
/// and a first error line that is exactly `first_line`.
fn flag_error(name: &str, files: &[(&str, &str)], args: &[&str], first_line: &str) {
    let d = site_dir(name, files);
    let mut all = vec!["operability"];
    all.extend(args);
    let (code, out, err) = stickslip_in(&all, &d);
    assert_eq!(code, 1, "{name}: {err}");
    assert!(out.is_empty(), "{name}: {out}");
    let line = err.lines().find(|l| l.starts_with("error")).unwrap_or("");
    assert_eq!(line, first_line, "{name}: {err}");
    assert!(!err.contains("--set"), "{name}: {err}");
}

#[test]
fn a_bad_file_given_by_a_flag_names_the_flag_as_typed() {
    flag_error(
        "opc-flag-scatter",
        &[("bad.csv", "hs_m,tp_s,probability\n1.25,8.5,0.5\n-1,9.5,0.5\n")],
        &["--scatter", "bad.csv"],
        "error: --scatter bad.csv: bad.csv:3: column 1 (`hs_m`) = \"-1\": expected a significant wave height in metres greater than 0",
    );
    flag_error(
        "opc-flag-hindcast",
        &[(
            "h.csv",
            "time,hs_m,tp_s\n2001-01-01T01:00:00Z,1,8\n2001-01-01T00:00:00Z,1,8\n",
        )],
        &["--hindcast", "h.csv"],
        "error: --hindcast h.csv: h.csv:3: column 1 (`time`) = \"2001-01-01T00:00:00Z\": expected a time after 2001-01-01T01:00:00Z (line 2): times must increase, without repeats",
    );
    flag_error(
        "opc-flag-rao",
        &[("r.csv", "period_s,heave_rao\n10,0.5\n8,0.4\n")],
        &["--rao", "r.csv"],
        "error: --rao r.csv: r.csv:3: column 1 (`period_s`) = \"8\": expected a period greater than 10 s (line 2): periods must increase strictly",
    );
    // a missing column is named, with no cell to point at
    flag_error(
        "opc-flag-missing-column",
        &[("s.csv", "hs_m,probability\n1.25,0.5\n")],
        &["--scatter", "s.csv"],
        "error: --scatter s.csv: s.csv:1: no `tp_s` column in the header \"hs_m,probability\"",
    );
    flag_error(
        "opc-flag-missing-weight",
        &[("s.csv", "hs_m,tp_s\n1.25,8.5\n")],
        &["--scatter", "s.csv"],
        "error: --scatter s.csv: s.csv:1: no `probability` or `occurrences` column in the header \"hs_m,tp_s\"",
    );
    flag_error(
        "opc-flag-rao-missing-column",
        &[("r.csv", "period_s\n10\n")],
        &["--rao", "r.csv"],
        "error: --rao r.csv: r.csv:1: no `heave_rao` column in the header \"period_s\"",
    );
    // a file in a folder keeps the path as typed
    let d = site_dir("opc-flag-folder", &[]);
    std::fs::create_dir_all(d.join("sea")).unwrap();
    std::fs::write(d.join("sea/s.csv"), "hs_m,tp_s,probability\n1,8,x\n").unwrap();
    let (code, _, err) = stickslip_in(&["operability", "--scatter", "sea/s.csv"], &d);
    assert_eq!(code, 1);
    assert!(
        err.starts_with(
            "error: --scatter sea/s.csv: sea/s.csv:2: column 3 (`probability`) = \"x\""
        ),
        "{err}"
    );
    // a warning names the flag too: a gap in a hindcast
    let d = site_dir(
        "opc-flag-warning",
        &[(
            "g.csv",
            "time,hs_m,tp_s\n2001-01-01T00:00:00Z,0.25,8\n2001-01-01T01:00:00Z,0.25,8\n2001-01-01T05:00:00Z,0.25,8\n",
        )],
    );
    let (code, _, err) = stickslip_in(
        &[
            "operability",
            "--hindcast",
            "g.csv",
            "--set",
            NO_SPOT,
            "--json",
        ],
        &d,
    );
    assert_eq!(code, 0, "{err}");
    assert!(
        err.starts_with("warning: --hindcast g.csv: g.csv:4: gap"),
        "{err}"
    );
}

#[test]
fn no_progress_indicator_on_a_pipe() {
    // the test harness's stderr is a pipe: even with no delay before the indicator, a run
    // writes no spinner, bar or carriage return there
    let d = site_dir(
        "opc-quiet",
        &[(
            "s.csv",
            "hs_m,tp_s,probability\n0.5,10.5,0.5\n14,10.5,0.5\n",
        )],
    );
    let o = crate::util::bin()
        .args([
            "operability",
            "--scatter",
            "s.csv",
            "--rao",
            "unit.csv",
            "--set",
            NO_SPOT,
        ])
        .env(stickslip::cli::operability::PROGRESS_DELAY_VAR, "0")
        .current_dir(&d)
        .output()
        .unwrap();
    let (code, _, err) = crate::util::split(o);
    assert_eq!(code, 0, "{err}");
    assert!(err.is_empty(), "{err:?}");
}

/// The output of `stickslip ARGS > /dev/null` run in `dir` on a pseudo-terminal by `script`
/// (util-linux), with the progress indicator's delay set to `delay_ms`: what the terminal
/// showed. `None` where there is no `script`, which fails the test where `CI` is set.
fn on_a_terminal(args: &str, dir: &Path, delay_ms: u64) -> Option<String> {
    let script = std::process::Command::new("script")
        .arg("--version")
        .output();
    if !script.is_ok_and(|o| o.status.success()) {
        let ci = std::env::var_os("CI").is_some_and(|v| !v.is_empty());
        assert!(
            !ci,
            "CI is set and there is no `script` (util-linux) to give the run a terminal: install it"
        );
        eprintln!("skipped: no `script` (util-linux) to give the run a terminal");
        return None;
    }
    let cmd = format!("{} {args} > /dev/null", env!("CARGO_BIN_EXE_stickslip"));
    let o = match std::process::Command::new("script")
        .args(["-qec", &cmd, "/dev/null"])
        .env(
            stickslip::cli::operability::PROGRESS_DELAY_VAR,
            delay_ms.to_string(),
        )
        .current_dir(dir)
        .output()
    {
        Ok(o) => o,
        Err(e) => panic!("cannot run script: {e}"),
    };
    let tty = String::from_utf8_lossy(&o.stdout).to_string();
    assert!(o.status.success(), "{tty}");
    Some(tty)
}

#[test]
fn a_progress_indicator_on_a_terminal_once_its_delay_has_passed() {
    // The indicator shows once a run has gone on for its delay (a second by default, so
    // that a quick run does not flicker). The delay is set here instead of making the run
    // long, so that the test means the same on a slow and a fast machine.
    let d = site_dir(
        "opc-tty",
        &[(
            "s.csv",
            "hs_m,tp_s,probability\n0.5,10.5,0.5\n14,10.5,0.5\n",
        )],
    );
    let thesis = thesis_arg();
    let args = format!("operability {thesis} --scatter s.csv --rao unit.csv --set {NO_SPOT}");
    // no delay: shown from the start, each step drawn as it begins, up to the last, the
    // site analysis (step 4 of 4, drawn as 3/4 done)
    let Some(tty) = on_a_terminal(&args, &d, 0) else {
        return;
    };
    assert!(tty.contains("operability ["), "{tty:?}");
    assert!(tty.contains("3/4"), "{tty:?}");
    assert!(tty.contains("sea states"), "{tty:?}");
    // a delay of an hour: no run here lasts that long, so nothing shows
    let Some(tty) = on_a_terminal(&args, &d, 3_600_000) else {
        return;
    };
    assert!(!tty.contains("operability ["), "{tty:?}");
}
