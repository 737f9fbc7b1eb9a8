//! A concept defined from data (`concepts.custom`) through every command: the worked
//! example `concepts/rotating-slips.ron` (hypothetical rotating slips beside the thesis's
//! three concepts) in `concepts`, `score`, `operability`, `surge` and `report`, with its
//! numbers worked out by hand from the entry.

use crate::util::{num, scratch, stickslip_in};

/// The example's path.
fn example() -> String {
    format!("{}/concepts/rotating-slips.ron", env!("CARGO_MANIFEST_DIR"))
}

const NAME: &str = "Rotating slips";
/// rad/s per rpm
const RPM: f64 = std::f64::consts::PI / 30.0;
/// W per mechanical horsepower (550 ft·lbf/s)
const W_PER_HP: f64 = 550.0 * 0.3048 * 4.448_221_615_260_5;

/// `stickslip ARGS --json` in a scratch directory of its own.
fn json(args: &[&str]) -> serde_json::Value {
    crate::util::json(args, &scratch("custom-json"))
}

fn by_name<'a>(list: &'a serde_json::Value, key: &str) -> &'a serde_json::Value {
    list.as_array()
        .unwrap()
        .iter()
        .find(|c| c[key] == NAME)
        .unwrap_or_else(|| panic!("{NAME} not in {list}"))
}

#[test]
fn the_example_concept_runs_through_concepts_with_its_numbers_by_hand() {
    let path = example();
    let v = json(&["concepts", &path]);
    let names: Vec<&str> = v["concepts"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["PDM tool", "Swivel sub", "Rotating IRN", NAME]);
    let c = by_name(&v["concepts"], "name");
    assert_eq!(c["pattern"]["kind"], "continuous");
    assert_eq!(c["detail"]["kind"], "custom");
    // its sequence: 2.5 + 12 + 2.5 + 12 s
    assert!((num(&c["added_seconds_per_connection"]) - 29.0).abs() < 1e-12);
    // the slip interval runs from the kick-off point (1000 m) to TD (18,000 ft =
    // 5486.4 m) in 30 ft stands: 4486.4 m / 9.144 m = 490.6 → 491 connections
    assert_eq!(c["connections_with_tool"], 491);
    let hours = 29.0 * 491.0 / 3600.0;
    assert!((num(&c["added_hours_per_trip"]) - hours).abs() < 1e-9);
    // …plus 0.5 h of installation, at 500,000 USD/day
    let usd = (hours + 0.5) / 24.0 * 500_000.0;
    assert!(
        (num(&c["added_cost_per_trip_usd"]) - usd).abs() < 1e-6,
        "{usd}"
    );
    assert!((num(&c["installation_hours_per_trip"]) - 0.5).abs() < 1e-12);
    assert_eq!(num(&c["gross_weight_kg"]), 2500.0);
    assert_eq!(num(&c["capex_usd"]), 1.5e6);
    // the deliverable speed: its 300 rpm, or where its 600 hp runs out at the surface
    // torque, whichever is lower
    let torque = num(&v["requirements"]["surface_torque_nm"]);
    let by_power = 600.0 * W_PER_HP / torque / RPM;
    assert!(by_power < 300.0, "{by_power}");
    assert!(
        (num(&c["deliverable"]["rpm"]) - by_power).abs() < 1e-6,
        "{} against {by_power}",
        c["deliverable"]
    );
    assert_eq!(c["deliverable"]["limited_by"]["kind"], "check");
    assert_eq!(c["deliverable"]["limited_by"]["check"], "power");
    // its checks against the requirement: speed, torque, power, each passing
    let rpm = num(&v["requirements"]["required_rpm"]);
    let checks = c["checks"].as_array().unwrap();
    let kinds: Vec<&str> = checks.iter().map(|k| k["name"].as_str().unwrap()).collect();
    assert_eq!(kinds, ["speed", "torque", "power"]);
    assert!((num(&checks[0]["requirement"]) - rpm * RPM).abs() < 1e-9);
    assert!((num(&checks[0]["capacity"]) - 300.0 * RPM).abs() < 1e-9);
    // 40,000 ft·lbf
    assert!((num(&checks[1]["capacity"]) - 40_000.0 * 0.3048 * 4.448_221_615_260_5).abs() < 1e-6);
    assert!((num(&checks[2]["requirement"]) - torque * rpm * RPM).abs() < 1e-6);
    assert_eq!(c["feasible"], true);

    let d = scratch("custom-text");
    let (code, out, err) = stickslip_in(&["concepts", &path], &d);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("Rotating slips — works"), "{out}");
    assert!(out.contains("limited by its power"), "{out}");
}

#[test]
fn the_example_concept_is_scored_and_judged_at_the_site() {
    let path = example();
    // scoring: its own scores from its entry, equal weights: the mean of its 14 scores
    let s = json(&["score", &path, "--samples", "0"]);
    let k = s["concepts"]
        .as_array()
        .unwrap()
        .iter()
        .position(|c| c == NAME)
        .unwrap_or_else(|| panic!("{NAME} not scored: {}", s["concepts"]));
    let own = [6, 6, 6, 7, 4, 7, 6, 6, 6, 6, 6, 5, 7, 5];
    let mean = own.iter().sum::<i32>() as f64 / own.len() as f64;
    assert!((mean - 83.0 / 14.0).abs() < 1e-12);
    assert!(
        (num(&s["scores"][k]) - mean).abs() < 1e-9,
        "{}",
        s["scores"]
    );

    // operability: judged with its deliverable speed
    let op = json(&["operability", &path]);
    let site = by_name(&op["concepts"], "name");
    let concepts = json(&["concepts", &path]);
    let c = by_name(&concepts["concepts"], "name");
    assert!((num(&site["rpm_capacity"]) - num(&c["deliverable"]["rpm"])).abs() < 1e-9);
    // its share of the year lies between no rotation and the whole year; the rotating IRN,
    // which fails its RKB torque whatever the sea, stays at today's share
    let irn = op["concepts"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["name"] == "Rotating IRN")
        .unwrap();
    let none = num(&op["no_rotation_operability"]);
    let mine = num(&site["operability"]);
    assert!(mine >= none && mine <= 1.0, "{mine}");
    assert_eq!(num(&irn["operability"]), none);

    // surge: it turns the string continuously, with the PDM tool and the rotating IRN
    let h = json(&["surge", &path]);
    let continuous = h["patterns"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["pattern"]["kind"] == "continuous")
        .unwrap();
    let names: Vec<&str> = continuous["concepts"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c.as_str().unwrap())
        .collect();
    assert_eq!(names, ["PDM tool", "Rotating IRN", NAME]);
}

#[test]
fn the_example_concept_is_in_the_report_and_its_assessment() {
    let d = scratch("custom-report");
    let (code, _, err) = stickslip_in(
        &[
            "report",
            &example(),
            "--out",
            "r",
            "--format",
            "html",
            "--quiet",
        ],
        &d,
    );
    assert_eq!(code, 0, "{err}");
    let html = std::fs::read_to_string(d.join("r/report.html")).unwrap();
    assert!(
        html.contains("id=\"concept-rotating-slips\""),
        "its section"
    );
    assert!(html.contains("Rotating slips"));
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d.join("r/study.json")).unwrap()).unwrap();
    // the trade study, the cost–benefit, the reliability, the review and the sensitivity
    assert!(v["scoring"]["concepts"]
        .as_array()
        .unwrap()
        .iter()
        .any(|c| c == NAME));
    let cb = by_name(&v["assessment"]["cost_benefit"], "name");
    // the example's capex_usd 1,500,000 and development_usd 2,000,000
    let capex = num(&cb["capex_usd"]);
    assert_eq!(capex, 1.5e6);
    let development = num(&cb["development_usd"]);
    assert_eq!(development, 2.0e6);
    // no lost time per event in the study: no net, the break-even instead — its cost per
    // well (capital, bought and developed, over the default 10 wells: 3.5e6 / 10 = 350,000
    // USD) over the events it avoids at the rig rate
    assert!(cb["net_usd_per_well"].is_null());
    assert!(cb["payback_wells"].is_null());
    let per_well = num(&cb["cost_usd_per_well"]);
    assert!((num(&cb["capital_usd_per_well"]) - 350_000.0).abs() < 1e-6);
    let events = num(&cb["events_avoided_per_well"]);
    if events > 0.0 {
        let even = num(&cb["break_even_lost_time_h"]);
        assert!((even - per_well / (events * 500_000.0 / 24.0)).abs() < 1e-9 * even);
    }
    let rel = by_name(&v["assessment"]["reliability"], "name");
    // 0.9995^491 = e^(491 · ln 0.9995) = e^(−0.245561) = 0.78227
    assert!(
        (num(&rel["trip_reliability"]) - 0.78227).abs() < 5e-5,
        "{rel}"
    );
    let review = by_name(&v["assessment"]["review"], "name");
    assert_eq!(review["questions"][0]["question"], "claimed_numbers");
    assert!(v["sensitivity"]["base"]["concepts"]
        .as_array()
        .unwrap()
        .iter()
        .any(|c| c["name"] == NAME));
}

/// The example with its pattern replaced by `pattern` (RON).
fn example_with(pattern: &str, extra: &str) -> stickslip::domain::Study {
    let text = stickslip::input::ROTATING_SLIPS_STUDY.replacen(
        "pattern: continuous,",
        &format!("pattern: {pattern},{extra}"),
        1,
    );
    stickslip::input::load_text(&text, "test", None, &[])
        .unwrap_or_else(|e| panic!("{pattern}: {e}"))
        .study
}

#[test]
fn a_stop_and_restore_concept_has_the_swivel_subs_activation_budget_and_shares_its_run() {
    use stickslip::concepts::{self, CheckKind, RotationPattern};
    // the swivel sub's own stop (1 s): the same budget check, the same simulated pattern
    let study = example_with("stop_restore(stop: \"1 s\")", "");
    let mech = stickslip::mechanics::analyse(&study).unwrap();
    let r = concepts::evaluate(&study, &mech).unwrap();
    let mine = r.concept(NAME).unwrap();
    assert_eq!(mine.pattern, RotationPattern::Stop { stop_s: 1.0 });
    let budget = mine.check(CheckKind::ActivationTimeBudget).unwrap();
    // stop + f·θ/ω at the required speed, against T/4 = 12 s / 4
    let speed = r.requirements.required_rpm * RPM;
    let need = 1.0 + study.restore_fraction * mech.twist_rad / speed;
    assert!((budget.requirement - need).abs() < 1e-9, "{budget:?}");
    assert!((budget.capacity - 3.0).abs() < 1e-12);
    let swivel = r.concept("Swivel sub").unwrap();
    let theirs = swivel.check(CheckKind::ActivationTimeBudget).unwrap();
    assert!((theirs.requirement - need).abs() < 1e-9);
    // by the top drive, so limited like the top drive's: its speed or its power
    assert_eq!(
        mine.deliverable.reference,
        concepts::SpeedReference::TopDrive
    );
    let groups = concepts::pattern_groups(&r.patterns());
    let stop = groups
        .iter()
        .find(|g| g.pattern == RotationPattern::Stop { stop_s: 1.0 })
        .unwrap();
    assert_eq!(stop.concepts, ["Swivel sub", NAME]);
    assert_eq!(groups.len(), 3, "no rotation, continuous, the stop");
}

#[test]
fn a_downhole_concept_is_checked_against_the_torque_at_its_depth_and_simulated_as_continuous() {
    use stickslip::concepts::{self, CheckKind, RotationPattern};
    let study = example_with("downhole", " install_depth: \"3000 m\",");
    let mech = stickslip::mechanics::analyse(&study).unwrap();
    let r = concepts::evaluate(&study, &mech).unwrap();
    let mine = r.concept(NAME).unwrap();
    assert_eq!(mine.pattern, RotationPattern::Downhole { depth_m: 3000.0 });
    // below the kick-off the torque falls with depth: the mechanics core's at 3000 m
    let at_depth = concepts::torque_at_depth(&study, 3000.0).unwrap();
    assert!(at_depth < 0.9 * mech.surface_torque_nm, "{at_depth}");
    let torque = mine.check(CheckKind::Torque).unwrap();
    assert!((torque.requirement - at_depth).abs() < 1e-9);
    // its deliverable speed: its power runs out at that torque, or its 300 rpm
    let by_power = 600.0 * W_PER_HP / at_depth / RPM;
    assert!((mine.deliverable.rpm - by_power.min(300.0)).abs() < 1e-6);
    // the simulator runs it as continuous rotation at the top, with the rotating IRN
    let groups = concepts::pattern_groups(&r.patterns());
    let continuous = groups
        .iter()
        .find(|g| g.pattern == RotationPattern::Continuous)
        .unwrap();
    assert_eq!(continuous.concepts, ["PDM tool", "Rotating IRN", NAME]);
    // deeper than the string: an error naming the field
    let text = stickslip::input::ROTATING_SLIPS_STUDY.replacen(
        "pattern: continuous,",
        "pattern: downhole, install_depth: \"9000 m\",",
        1,
    );
    let e = stickslip::input::load_text(&text, "test", None, &[])
        .err()
        .unwrap()
        .to_string();
    assert!(
        e.contains("concepts.custom.0.install_depth") && e.contains("deeper than the string"),
        "{e}"
    );
}
