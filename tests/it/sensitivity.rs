//! `stickslip sensitivity` on the thesis base case (read from its file): the JSON contract,
//! the sourced default ranges, the linearity of eq. 5.30 in the restored share of twist f,
//! hand values at the ends of the heave period and the stand length, the friction and heave
//! ends against `stickslip mechanics` run by hand at the same values, and bad ranges.

use std::f64::consts::PI;

use crate::util::{fails, json, num, scratch, thesis_arg};

/// `stickslip CMD THESIS-BASE ARGS --json` in `dir`.
fn run(cmd: &str, args: &[&str], dir: &std::path::Path) -> serde_json::Value {
    let thesis = thesis_arg();
    let mut all = vec![cmd, thesis.as_str()];
    all.extend(args);
    json(&all, dir)
}

fn output<'a>(v: &'a serde_json::Value, input: &str) -> &'a serde_json::Value {
    v["outputs"]
        .as_array()
        .unwrap()
        .iter()
        .find(|o| o["input"] == input)
        .unwrap_or_else(|| panic!("no output for {input}"))
}

fn range<'a>(v: &'a serde_json::Value, input: &str) -> &'a serde_json::Value {
    v["inputs"]
        .as_array()
        .unwrap()
        .iter()
        .find(|o| o["name"] == input)
        .unwrap_or_else(|| panic!("no input {input}"))
}

fn concept<'a>(o: &'a serde_json::Value, name: &str) -> &'a serde_json::Value {
    o["concepts"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["name"] == name)
        .unwrap_or_else(|| panic!("no concept {name} in {o}"))
}

#[test]
fn contract_defaults_and_eq_5_30() {
    let d = scratch("sens-contract");
    let v = run("sensitivity", &[], &d);
    let names: Vec<&str> = v["inputs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|i| i["name"].as_str().unwrap())
        .collect();
    assert_eq!(
        names,
        [
            "friction",
            "restore_fraction",
            "torque_basis",
            "heave_height",
            "heave_period",
            "bit_depth",
            "stand_length"
        ]
    );
    for i in v["inputs"].as_array().unwrap() {
        assert!(num(&i["low"]) <= num(&i["high"]), "{i}");
    }
    // sourced defaults: μ 0.15–0.40 (Aadnøy et al. 2010 cased hole; Johancsik et al. 1984
    // open hole, water-based mud), f 1/3–1, stand 30 ft (the thesis's joint) to 93 ft
    // (a triple): 30 × 0.3048 = 9.144 m, 93 × 0.3048 = 28.3464 m
    assert_eq!(num(&range(&v, "friction")["low"]), 0.15);
    assert_eq!(num(&range(&v, "friction")["high"]), 0.40);
    assert!((num(&range(&v, "restore_fraction")["low"]) - 1.0 / 3.0).abs() < 1e-12);
    assert!((num(&range(&v, "stand_length")["low"]) - 9.144).abs() < 1e-9);
    assert!((num(&range(&v, "stand_length")["high"]) - 28.3464).abs() < 1e-9);
    // the heave ranges default to the study's own wave ± 1 m and ± 4 s
    let h = range(&v, "heave_height");
    assert!((num(&h["high"]) - num(&h["base"]) - 1.0).abs() < 1e-12);
    let t = range(&v, "heave_period");
    assert!((num(&t["base"]) - num(&t["low"]) - 4.0).abs() < 1e-12);

    // eq. 5.30: RPM = f·θ/(2π)·60/T1 is proportional to f, at TD and at every depth of the
    // slip interval (so also their largest)
    let mech = run("mechanics", &[], &d);
    let (theta, t1) = (
        num(&mech["twist_rad"]),
        num(&mech["windows"]["t1"]["duration_s"]),
    );
    let f = output(&v, "restore_fraction");
    let base_f = num(&range(&v, "restore_fraction")["base"]);
    for (end, f_value) in [("low", 1.0 / 3.0), ("high", 1.0)] {
        let by_hand = f_value * theta / (2.0 * std::f64::consts::PI) * 60.0 / t1;
        let at_td = num(&f[end]["min_rpm_t1_at_td"]);
        assert!(
            (at_td / by_hand - 1.0).abs() < 1e-9,
            "{end}: {at_td} vs {by_hand}"
        );
        let interval = num(&f[end]["required_rpm"]);
        let base_interval = num(&v["base"]["required_rpm"]);
        assert!(
            (interval / f_value - base_interval / base_f).abs() < 1e-9 * base_interval,
            "{end}: {interval} at f = {f_value} vs {base_interval} at f = {base_f}"
        );
    }
    // the torque basis sizes the tools; it cannot move the speed requirement (twist and T1
    // come from the string and the heave)
    let tb = output(&v, "torque_basis");
    for end in ["low", "high"] {
        assert_eq!(tb[end]["required_rpm"], v["base"]["required_rpm"]);
    }
    // each case ranks all three concepts
    for o in v["outputs"].as_array().unwrap() {
        for end in ["low", "high"] {
            assert_eq!(o[end]["ranking"].as_array().unwrap().len(), 3, "{o}");
            assert_eq!(o[end]["concepts"].as_array().unwrap().len(), 3, "{o}");
        }
    }
}

#[test]
fn hand_values_at_an_8_s_period_and_a_93_ft_stand() {
    let d = scratch("sens-hand");
    let v = run("sensitivity", &[], &d);
    let mech = run("mechanics", &[], &d);
    let (x, theta) = (
        num(&mech["critical_displacement_m"]),
        num(&mech["twist_rad"]),
    );
    // the heave period's low end is the study's 12 s − 4 s = 8 s. x_crit and the twist do
    // not depend on the wave; with A = 3 m / 2, eq. 5.24's window T₁ = (2/ω)·asin(x_crit/2A)
    // = (8 s/π)·asin(x_crit/3 m), and eq. 5.30 RPM = f·θ/(2π)·60/T₁ with the file's
    // f = 0.666667: about 2/3 · 55.9/2π · 60/(2.546·0.6607) ≈ 212 rpm
    assert_eq!(num(&range(&v, "heave_period")["low"]), 8.0);
    let t1 = 8.0 / PI * (x / 3.0).asin();
    let by_hand = 0.666_667 * theta / (2.0 * PI) * 60.0 / t1;
    let at_8 = num(&output(&v, "heave_period")["low"]["min_rpm_t1_at_td"]);
    assert!(
        (at_8 / by_hand - 1.0).abs() < 1e-9,
        "{at_8} against {by_hand} by hand"
    );
    assert!((200.0..225.0).contains(&by_hand), "{by_hand}");
    // the stand length's high end is a triple of 93 ft = 28.3464 m. The rotating IRN adds
    // 2 × 2.5 s of hand-over, its 10 s make-up and two spins 12 s longer than today's
    // (6 turns at 20 rpm against 60 rpm), 39 s a connection (section 7.3, Table 10); the
    // slip interval, kick-off 1000 m to TD 18,000 ft = 5486.4 m, is 4486.4 m / 28.3464 m
    // = 158.27 → 159 connections; at 500,000 USD/day:
    //   39 s × 159 / 3600 × 500,000/24 USD/h = 35,885.42 USD a trip (30 ft: 110,816 USD)
    assert!((num(&range(&v, "stand_length")["high"]) - 28.3464).abs() < 1e-9);
    let connections = (4486.4_f64 / 28.3464).ceil();
    assert_eq!(connections, 159.0);
    let usd = 39.0 * connections / 3600.0 * 500_000.0 / 24.0;
    assert!((usd - 35_885.416_666_7).abs() < 1e-6, "{usd}");
    let irn = concept(&output(&v, "stand_length")["high"], "Rotating IRN");
    assert!(
        (num(&irn["added_cost_per_trip_usd"]) - usd).abs() < 1e-9 * usd,
        "{irn} against {usd} by hand"
    );
    let base = 39.0 * 491.0 / 3600.0 * 500_000.0 / 24.0;
    let irn = concept(&output(&v, "stand_length")["low"], "Rotating IRN");
    assert!(
        (num(&irn["added_cost_per_trip_usd"]) - base).abs() < 1e-9 * base,
        "{irn}"
    );
}

#[test]
fn friction_and_heave_ends_match_mechanics_at_the_same_values() {
    let d = scratch("sens-fd");
    let v = run(
        "sensitivity",
        &[
            "--set",
            "sensitivity.friction=(0.15, 0.25)",
            "--set",
            r#"sensitivity.heave_height=("3 m", "4 m")"#,
        ],
        &d,
    );
    let at = |sets: &[&str]| {
        let mut args = Vec::new();
        for s in sets {
            args.extend(["--set", s]);
        }
        num(&run("mechanics", &args, &d)["windows"]["t1"]["min_rpm"])
    };
    let (lo, hi) = (at(&["friction=0.15"]), at(&["friction=0.25"]));
    let mu = output(&v, "friction");
    let (s_lo, s_hi) = (
        num(&mu["low"]["min_rpm_t1_at_td"]),
        num(&mu["high"]["min_rpm_t1_at_td"]),
    );
    assert!((s_lo - lo).abs() < 1e-9 && (s_hi - hi).abs() < 1e-9);
    // the finite difference d(RPM)/dμ over the range: more friction holds the BHA over a
    // longer critical displacement, so the required speed falls (above μ ≈ 0.28 the 3 m
    // heave no longer reaches x_crit at all and there is no window left to rotate through)
    let slope = (s_hi - s_lo) / 0.10;
    assert!((slope - (hi - lo) / 0.10).abs() < 1e-6);
    assert!(slope < 0.0, "{slope}");
    let heave = output(&v, "heave_height");
    let h4 = at(&[r#"heave.height="4 m""#]);
    assert!((num(&heave["high"]["min_rpm_t1_at_td"]) - h4).abs() < 1e-9);
}

#[test]
fn bad_ranges_are_named() {
    let d = scratch("sens-bad");
    let thesis = thesis_arg();
    for (set, needles) in [
        (
            "sensitivity.friction=(0.5, 0.2)",
            &["sensitivity.friction", "(0.5, 0.2)", "low ≤ high"][..],
        ),
        (
            "sensitivity.friction=(-0.1, 0.2)",
            &["sensitivity.friction.0", "-0.1", "not negative"][..],
        ),
        (
            r#"sensitivity.heave_period=("8 ft", "16 s")"#,
            &["sensitivity.heave_period.0", "8 ft"][..],
        ),
        (
            r#"sensitivity.bit_depth=("-100 m", "20000 ft")"#,
            &["sensitivity.bit_depth.0", "-100 m"][..],
        ),
        (
            r#"sensitivity.bit_depth=("1500 m", "20000 ft")"#,
            &["sensitivity.bit_depth.0", "1500", "inside the build"][..],
        ),
        (
            "sensitivity.fricton=(0.1, 0.2)",
            &["fricton", "friction"][..],
        ),
        (
            "sensitivity.friction=(0.1, NaN)",
            &["sensitivity.friction.1", "NaN"][..],
        ),
    ] {
        fails(&["sensitivity", &thesis, "--set", set], &d, needles);
    }
}
