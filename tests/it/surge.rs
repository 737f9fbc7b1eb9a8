//! `stickslip surge`: the steady surge and swab by hand through the study file and the
//! command line, the transient's two limits (a slow heave gives the steady answer, a step
//! the Joukowsky pulse), the JSON contract, the bad-input messages and the units.

use std::f64::consts::PI;

use serde_json::Value;

use crate::util::{on_thesis, scratch, scratch_with, stickslip, thesis_study};
use stickslip::hydraulics::connection;
use stickslip::hydraulics::transient::{NodeVelocities, VelocitySign};
use stickslip::hydraulics::PipeEnd;

/// A vertical well of `td` with one string section of 5.5 in pipe (4.778 in ID, 5.5 in
/// contact OD), 1400 kg/m³ mud, and the `hydraulics` section `hydraulics`.
fn vertical_study(td: &str, heave: &str, hydraulics: &str) -> String {
    format!(
        r#"Study(
    name: "Vertical well",
    well: JShape(kick_off: "{td}", build_rate: "0 deg/30 m", sail_angle: "0 deg", total_depth: "{td}"),
    string: [(name: "DP", length: "rest", od: "5.5 in", id: "4.778 in", weight: "32.59 kg/m", contact_od: "5.5 in")],
    steel: (youngs_modulus: "200 GPa", shear_modulus: "79.3 GPa"),
    friction: 0.18,
    mud_density: "1400 kg/m3",
    step: "1 m",
    heave: {heave},
    restore_fraction: 0.666667,
    hydraulics: {hydraulics},
)
"#
    )
}

/// Write `study` to a scratch directory and run `stickslip surge s.ron --json ARGS`.
fn surge_json(name: &str, study: &str, args: &[&str]) -> Value {
    let d = scratch_with(name, &[("s.ron", study)]);
    let mut all = vec!["surge", "s.ron"];
    all.extend_from_slice(args);
    crate::util::json(&all, &d)
}

fn num(v: &Value, path: &[&str]) -> f64 {
    let mut x = v;
    for p in path {
        x = match p.parse::<usize>() {
            Ok(i) => &x[i],
            Err(_) => &x[*p],
        };
    }
    x.as_f64()
        .unwrap_or_else(|| panic!("{path:?} is not a number: {x}"))
}

/// The steady entry of `pipe_end` ("Closed" or "Open").
fn steady<'a>(v: &'a Value, pipe_end: &str) -> &'a Value {
    v["steady"]
        .as_array()
        .unwrap()
        .iter()
        .find(|s| s["pipe_end"] == pipe_end)
        .unwrap_or_else(|| panic!("no {pipe_end} entry in {}", v["steady"]))
}

const SINGLE_INTERVAL: &str = r#"(hole: [(to: "2000 m", diameter: "8.5 in")], plastic_viscosity: "30 cP", yield_point: "15 lbf/100ft2", pipe_end: Closed)"#;

#[test]
fn the_laminar_clinging_constant_from_the_annulus_solved_here() {
    // Burkhardt's (1961) clinging constant of a closed-end pipe in laminar Newtonian flow,
    // derived here from the concentric annulus rather than from the program's closed form.
    // Pipe (radius a) moving down at V in a hole (radius b): with G = −dp/dz,
    //   μ·(1/r)·d/dr(r·du/dr) = −G  →  u = −G·r²/(4μ) + A·ln r + B,  u(a) = V, u(b) = 0,
    // and the closed end makes the mud carry what the pipe displaces: Q = ∫ 2πr·u dr =
    // −π·a²·V. Q is linear in G, which fixes G. The annular velocity "effective for
    // friction" v_a is the mean velocity of a still-walled annulus with that same gradient,
    // Q_s = (π·G/8μ)·((b⁴ − a⁴) − (b² − a²)²/ln(b/a)), taken positive up, and
    // K_c = v_a/V − a²/(b² − a²) (v_a = V·(d²/(D² − d²) + K_c)).
    let k_c = |alpha: f64| {
        let (a, b, v, mu) = (alpha, 1.0_f64, 1.0, 1.0);
        let q = |g: f64| {
            let aa = (v + g * a * a / (4.0 * mu) - g * b * b / (4.0 * mu)) / (a.ln() - b.ln());
            let bb = g * b * b / (4.0 * mu) - aa * b.ln();
            // ∫ r·u dr = −G·r⁴/(16μ) + A·(r²·ln r/2 − r²/4) + B·r²/2
            let i = |r: f64| {
                -g * r.powi(4) / (16.0 * mu)
                    + aa * (r * r * r.ln() / 2.0 - r * r / 4.0)
                    + bb * r * r / 2.0
            };
            2.0 * PI * (i(b) - i(a))
        };
        let (q0, q1) = (q(0.0), q(1.0) - q(0.0));
        let g = (-PI * a * a * v - q0) / q1;
        let q_still = PI * g / (8.0 * mu)
            * ((b.powi(4) - a.powi(4)) - (b * b - a * a).powi(2) / (b / a).ln());
        let down = q_still / (PI * (b * b - a * a));
        -down / v - a * a / (b * b - a * a)
    };
    // 5.5 in pipe in an 8.5 in hole: 0.428347
    assert!(
        (k_c(5.5 / 8.5) - 0.428_347).abs() < 1e-6,
        "{}",
        k_c(5.5 / 8.5)
    );
    for alpha in [0.3, 0.5, 5.5 / 8.5, 0.8, 0.95] {
        let program = stickslip::hydraulics::laws::clinging_constant_laminar(alpha);
        assert!(
            (program - k_c(alpha)).abs() < 1e-8,
            "α = {alpha}: {program} against {} from the annulus",
            k_c(alpha)
        );
    }
}

#[test]
fn closed_end_surge_by_hand_through_the_study_file() {
    // 2000 m vertical, 5.5 in pipe (closed) in an 8.5 in hole, 1400 kg/m³, PV 30 cP, YP
    // 15 lbf/100 ft²; a 2 m / 12 s heave moves the pipe at up to π·2/12 = 0.523599 m/s.
    let v = surge_json(
        "by-hand",
        &vertical_study(
            "2000 m",
            r#"(height: "2 m", period: "12 s")"#,
            SINGLE_INTERVAL,
        ),
        &[],
    );
    let speed = PI * 2.0 / 12.0;
    // Burkhardt's clinging constant, laminar concentric annulus, α = d/D = 5.5/8.5:
    // K_c = −1/(2·ln α) − α²/(1 − α²) = 1.148585 − 0.720238 = 0.428347
    let (d, dh) = (5.5_f64, 8.5_f64);
    let alpha = d / dh;
    let kc = -1.0 / (2.0 * alpha.ln()) - alpha * alpha / (1.0 - alpha * alpha);
    assert!((kc - 0.428347).abs() < 1e-6);
    // closed end: v_a = v·(d²/(D² − d²) + K_c) = 0.523599·(30.25/42 + 0.428347) = 0.601397 m/s
    let va = speed * (d * d / (dh * dh - d * d) + kc);
    assert!((va - 0.601397).abs() < 1e-6);
    // Bourgoyne et al. (1986) eq. 4.77c, oilfield units, D − d = 3 in, v_a = 1.973088 ft/s:
    // dp/dL = 30·1.973088/(1000·3²) + 15/(200·3) = 0.0065770 + 0.025 = 0.0315770 psi/ft,
    // over 2000 m = 6561.68 ft: 207.197 psi = 1.428573 MPa
    let va_ft = va / 0.3048;
    let gradient_psi_ft = 30.0 * va_ft / (1000.0 * 3.0 * 3.0) + 15.0 / (200.0 * 3.0);
    let surge_by_hand = gradient_psi_ft * (2000.0 / 0.3048) * 6894.757;
    assert!(
        (surge_by_hand - 1.428_573e6).abs() < 50.0,
        "{surge_by_hand}"
    );

    let closed = steady(&v, "Closed");
    assert!((num(closed, &["pipe_speed_m_s"]) - speed).abs() < 1e-12);
    let interval = &closed["intervals"][0];
    assert_eq!(closed["intervals"].as_array().unwrap().len(), 1);
    assert_eq!(num(interval, &["from_md_m"]), 0.0);
    assert_eq!(num(interval, &["to_md_m"]), 2000.0);
    assert!((num(interval, &["annular_velocity_m_s"]) - va).abs() < 1e-9);
    // the field-unit constants 1000 and 200 are rounded (the exact slot solution gives 997.5
    // and 199.5 in those units): 0.2 % covers the rounding
    let surge = num(closed, &["surge_pressure_pa"]);
    assert!(
        (surge / surge_by_hand - 1.0).abs() < 2e-3,
        "{surge} against {surge_by_hand}"
    );
    // and in SI with the exact constants: 48·0.030·0.601397/0.0762² + 6·7.182039/0.0762
    // = 149.147 + 565.515 = 714.662 Pa/m
    let gradient_si = 48.0 * 0.030 * va / 0.0762_f64.powi(2) + 6.0 * 7.182_039 / 0.0762;
    assert!((gradient_si - 714.662).abs() < 1e-3);
    assert!((num(interval, &["gradient_pa_per_m"]) - gradient_si).abs() < 1e-3);
    assert!((surge - 2000.0 * gradient_si).abs() < 2.0);
    // the swab is the surge with the sign turned
    assert_eq!(num(closed, &["swab_pressure_pa"]), -surge);
}

#[test]
fn open_end_lies_between_still_mud_and_the_closed_end() {
    let v = surge_json(
        "open-end",
        &vertical_study(
            "2000 m",
            r#"(height: "2 m", period: "12 s")"#,
            SINGLE_INTERVAL,
        ),
        &[],
    );
    let closed = steady(&v, "Closed");
    let open = steady(&v, "Open");
    // one uniform interval: the bore takes so much of the displaced mud that the annulus
    // stays a plug held by its yield stress (v_a = 0, the bore losing the yield pressure);
    // zero is the lower end of the range
    let va_closed = num(closed, &["intervals", "0", "annular_velocity_m_s"]);
    let va_open = num(open, &["intervals", "0", "annular_velocity_m_s"]);
    assert!(
        va_open >= -1e-12 && va_open < va_closed,
        "{va_open} against {va_closed}"
    );
    let (surge_open, surge_closed) = (
        num(open, &["surge_pressure_pa"]),
        num(closed, &["surge_pressure_pa"]),
    );
    assert!(surge_open > 0.0 && surge_open < surge_closed);
    let swab_open = num(open, &["swab_pressure_pa"]);
    assert!((swab_open + surge_open).abs() < 1e-6 * surge_open);
    // the base case (collars under drill pipe): strictly inside, interval by interval
    let (code, out, err) = stickslip(&on_thesis(&["surge", "--json"]));
    assert_eq!(code, 0, "{err}");
    let base: Value = serde_json::from_str(&out).unwrap();
    let (closed, open) = (steady(&base, "Closed"), steady(&base, "Open"));
    let n = closed["intervals"].as_array().unwrap().len();
    assert_eq!(n, 2);
    for i in 0..n {
        let k = i.to_string();
        let c = num(closed, &["intervals", &k, "annular_velocity_m_s"]);
        let o = num(open, &["intervals", &k, "annular_velocity_m_s"]);
        assert!(o > 0.0 && o < c, "interval {i}: {o} against {c}");
    }
    // the pipe end of the study itself can be turned with --set
    let v = surge_json(
        "open-end-set",
        &vertical_study(
            "2000 m",
            r#"(height: "2 m", period: "12 s")"#,
            SINGLE_INTERVAL,
        ),
        &["--set", "hydraulics.pipe_end=Open"],
    );
    assert_eq!(v["settings"]["hydraulics"]["pipe_end"], "Open");
}

#[test]
fn a_slow_heave_gives_the_steady_answer() {
    // 500 m vertical, a 6 m / 40 s heave: a pressure wave crosses the well and back in
    // 2·500/1127 = 0.9 s, 2 % of the period, so the mud follows the pipe quasi-statically.
    // At the peak speed π·6/40 = 0.471 m/s the acceleration is zero and with it the mud's
    // inertia ρ·L·a, so the bit pressure must be the steady surge (moving down, t = T/4 + T =
    // 50 s: the run starts at a crest) and swab (moving up, t = 3T/4 + T = 70 s).
    // A mud without yield stress isolates the limit: with one, every reversal of the flow
    // switches the yield gradient 6·τy/Δ from one sign to the other at once, which rings
    // the column for several seconds (4L/c = 1.8 s period, viscous decay ρ·Δ²/(48·μp) = 5.6 s).
    let hydraulics = r#"(hole: [(to: "500 m", diameter: "8.5 in")], yield_point: "0 lbf/100ft2", pipe_end: Closed)"#;
    let v = surge_json(
        "slow",
        &vertical_study("500 m", r#"(height: "6 m", period: "40 s")"#, hydraulics),
        &[],
    );
    let closed = steady(&v, "Closed");
    let surge = num(closed, &["surge_pressure_pa"]);
    // laminar Newtonian slot: 48·0.030·(0.471239·1.148585)/0.0762² = 134.24 Pa/m over 500 m
    assert!((surge - 67_120.0).abs() < 20.0, "{surge}");
    let p = &v["patterns"][0];
    assert_eq!(p["name"], "no_rotation");
    let static_pa = num(&v, &["static_bhp_pa"]);
    let at = |t: f64| {
        let times = p["trace"]["time_s"].as_array().unwrap();
        let k = times
            .iter()
            .position(|x| (x.as_f64().unwrap() - t).abs() < 0.051)
            .unwrap();
        num(p, &["trace", "bhp_pa", &k.to_string()]) - static_pa
    };
    let (down, up) = (at(50.0), at(70.0));
    assert!(
        (down / surge - 1.0).abs() < 0.01,
        "transient {down} Pa at the peak speed down against steady {surge} Pa"
    );
    assert!(
        (up / -surge - 1.0).abs() < 0.01,
        "transient {up} Pa at the peak speed up against steady −{surge} Pa"
    );
}

#[test]
fn a_velocity_step_through_the_study_sends_the_joukowsky_pulse() {
    // a thin mud (1000 kg/m³, c = 1500 m/s, 1 cP, no yield) so that friction is small; the
    // whole string steps to 0.2 m/s down. Before the front reaches the surface the closed
    // end pushes the displaced mud up the annulus at Δu = Δv·d²/(D² − d²) =
    // 0.2·0.720238 = 0.144048 m/s, and the bit sees ρ·c·Δu = 1000·1500·0.144048 =
    // 216 071 Pa (Joukowsky), plus the friction over the 150 m the front has run in 0.1 s
    // (turbulent, about 12 Pa/m: 1.8 kPa, under 1 %)
    let hydraulics = r#"(hole: [(to: "2000 m", diameter: "8.5 in")], mud_density: "1000 kg/m3", plastic_viscosity: "1 cP", yield_point: "0 lbf/100ft2", speed_of_sound: "1500 m/s", pipe_end: Closed)"#;
    let study = vertical_study("2000 m", r#"(height: "2 m", period: "12 s")"#, hydraulics).replace(
        r#"mud_density: "1400 kg/m3""#,
        r#"mud_density: "1000 kg/m3""#,
    );
    let loaded = stickslip::input::load_text(&study, "step.ron", None, &[]).unwrap();
    let s = &loaded.study;
    assert!((s.hydraulics.hydraulics.wave_speed_m_s() - 1500.0).abs() < 1e-9);
    let model = connection::model(s, PipeEnd::Closed).unwrap();
    let nodes = [0.0, 2000.0];
    let values: Vec<f64> = (0..=40).flat_map(|_| [0.2, 0.2]).collect();
    let record = NodeVelocities {
        node_md_m: &nodes,
        sample_interval_s: 0.05,
        values_m_s: &values,
        sign: VelocitySign::PositiveDown,
    };
    let r = connection::connection_bhp(s, &model, &record, 1.0, 0.0, 0.1).unwrap();
    let joukowsky = 1000.0 * 1500.0 * 0.2 * (5.5_f64.powi(2) / (8.5_f64.powi(2) - 5.5_f64.powi(2)));
    assert!((joukowsky - 216_071.0).abs() < 1.0);
    let k = r
        .time_s
        .iter()
        .position(|&t| (t - 0.1).abs() < 0.02)
        .unwrap();
    let p = r.bit_pressure_pa[k];
    assert!(
        p > joukowsky && p < 1.01 * joukowsky,
        "{p} Pa at {} s against ρ·c·Δu = {joukowsky} Pa",
        r.time_s[k]
    );
}

#[test]
fn the_json_contract() {
    let (code, out, err) = stickslip(&on_thesis(&["surge", "--json"]));
    assert_eq!(code, 0, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    let steady = v["steady"].as_array().unwrap();
    assert_eq!(steady.len(), 2, "closed and open end");
    for s in steady {
        for key in ["surge_pressure_pa", "swab_pressure_pa"] {
            assert!(s[key].is_f64(), "steady.{key}");
        }
        for i in s["intervals"].as_array().unwrap() {
            for key in [
                "from_md_m",
                "to_md_m",
                "annular_velocity_m_s",
                "gradient_pa_per_m",
            ] {
                assert!(i[key].is_f64(), "steady.intervals.{key}");
            }
        }
    }
    let patterns = v["patterns"].as_array().unwrap();
    let names: Vec<&str> = patterns
        .iter()
        .map(|p| p["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["no_rotation", "continuous", "stop"]);
    for p in patterns {
        for key in [
            "bhp_min_pa",
            "bhp_max_pa",
            "bhp_range_pa",
            "max_rate_pa_per_s",
            "surge_margin_pa",
            "swab_margin_pa",
        ] {
            assert!(p[key].is_f64(), "patterns.{key}");
        }
        assert!(p["inside_window"].is_boolean());
        let range = num(p, &["bhp_range_pa"]);
        assert!((range - (num(p, &["bhp_max_pa"]) - num(p, &["bhp_min_pa"]))).abs() < 1e-6);
        assert!(
            (num(p, &["surge_margin_pa"])
                - (num(&v, &["fracture_pressure_pa"]) - num(p, &["bhp_max_pa"])))
            .abs()
                < 1e-6
        );
    }
    // the base case: the default 8.5 in hole (7 in tool joints + 1.5 in) and the study's mud
    let h = &v["settings"]["hydraulics"];
    assert!((num(h, &["hole", "0", "diameter_m"]) - 8.5 * 0.0254).abs() < 1e-12);
    assert!((num(h, &["hole", "0", "to_md_m"]) - 5486.4).abs() < 1e-9);
    // buoyancy factor 0.82 with 7850 kg/m³ steel: (1 − 0.82)·7850 = 1413 kg/m³
    assert!((num(h, &["mud_density_kg_m3"]) - 1413.0).abs() < 1e-9);
    // thesis Table 1 well: TVD 1000 + 859.437·sin 80° + 3286.4·cos 80° = 2417.05 m
    assert!((num(&v, &["tvd_at_bit_m"]) - 2417.05).abs() < 0.01);
}

#[test]
fn metric_units_print_bar() {
    let (code, out, err) = stickslip(&on_thesis(&["surge", "--units", "metric"]));
    assert_eq!(code, 0, "{err}");
    assert!(out.contains(" bar"), "{out}");
    assert!(out.contains("bar/m"), "{out}");
    assert!(out.contains("sg"), "{out}");
    assert!(out.contains("Steady surge and swab"), "{out}");
    assert!(
        out.contains("no rotation") && out.contains("Swivel sub"),
        "{out}"
    );
    let (_, oilfield, _) = stickslip(&on_thesis(&["surge"]));
    assert!(
        oilfield.contains(" psi") && !oilfield.contains(" bar "),
        "{oilfield}"
    );
}

/// Run `surge` on the thesis base case with `set`: a user's mistake, with every needle in
/// stderr.
fn expect_error(name: &str, set: &[&str], needles: &[&str]) {
    let d = scratch(name);
    let thesis = crate::util::thesis_arg();
    let mut args = vec!["surge", thesis.as_str()];
    for s in set {
        args.push("--set");
        args.push(s);
    }
    crate::util::fails(&args, &d, needles);
}

#[test]
fn negative_viscosity_is_an_error() {
    expect_error(
        "negative-pv",
        &["hydraulics.plastic_viscosity=-5 cP"],
        &["hydraulics.plastic_viscosity", "-5 cP", "not negative"],
    );
}

#[test]
fn a_hole_smaller_than_the_string_is_an_error() {
    // 7 in collars and tool joints in a 6.5 in hole
    expect_error(
        "small-hole",
        &[r#"hydraulics.hole=[(to: "18000 ft", diameter: "6.5 in")]"#],
        &[
            "hydraulics.hole.0.diameter",
            "6.5 in",
            "larger than the string's contact diameter",
            "7.000 in",
        ],
    );
}

#[test]
fn pore_above_fracture_is_an_error() {
    expect_error(
        "window",
        &[
            "hydraulics.pore_pressure=1.6 sg",
            "hydraulics.fracture_pressure=0.65 psi/ft",
        ],
        &["hydraulics.pore_pressure", "must be below", "no window"],
    );
}

#[test]
fn hole_intervals_out_of_order_and_short_of_the_bit_are_errors() {
    expect_error(
        "order",
        &[
            r#"hydraulics.hole=[(to: "3000 m", diameter: "8.681 in"), (to: "1000 m", diameter: "8.5 in")]"#,
        ],
        &[
            "hydraulics.hole.1.to",
            "deeper than the end of the interval above it",
            "above the bit",
        ],
    );
    expect_error(
        "short",
        &[r#"hydraulics.hole=[(to: "4000 m", diameter: "8.5 in")]"#],
        &["hydraulics.hole.0.to", "above the bit at 5486.4 m"],
    );
}

#[test]
fn wrong_units_are_errors() {
    expect_error(
        "units",
        &[
            "hydraulics.yield_point=15 cP",
            "hydraulics.pore_pressure=12 m",
        ],
        &[
            "hydraulics.yield_point",
            "a pressure or stress",
            "hydraulics.pore_pressure",
            "a pressure at the bit",
        ],
    );
}

#[test]
fn the_report_result_carries_the_patterns_for_the_trade_study() {
    // the derived Safety and Stability criteria find each concept's number
    let (code, out, err) = stickslip(&on_thesis(&["score", "--derived", "--json"]));
    assert_eq!(code, 0, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    let text = v.to_string();
    for key in [
        "window_margin_bar.pdm_tool",
        "window_margin_bar.swivel_sub",
        "bhp_range_bar.rotating_irn",
    ] {
        assert!(text.contains(key), "{key} not in the derived sources");
    }
}

/// The base case's rotation patterns with the swivel sub's stop set to `stop_s` [s].
fn groups(study: &stickslip::domain::Study, stop_s: f64) -> Vec<stickslip::concepts::PatternGroup> {
    let mut settings = study.concepts.clone();
    settings.swivel.activation_stop = stop_s;
    stickslip::concepts::pattern_groups(&stickslip::concepts::patterns(&settings))
}

/// The thesis base case (read from its file), its quasi-static required speed (eq. 5.30, T1) and the
/// swivel sub's activation stop, through the library.
fn base_case() -> (stickslip::domain::Study, Option<f64>, f64) {
    let study = thesis_study(&[]);
    let mech = stickslip::mechanics::analyse(&study).expect("mechanics");
    let stop = study.concepts.swivel.activation_stop;
    (study, mech.windows.t1.min_rpm, stop)
}

#[test]
fn the_simulator_drives_every_pattern_and_rotation_changes_the_bhp() {
    use stickslip::results::hydraulics::{self as rh, HydraulicsFinding, VelocityDriver};
    use stickslip::results::RotationPattern;
    let (study, rpm, stop) = base_case();
    let rpm = rpm.expect("the base case needs rotation");
    let r = rh::hydraulics(&study, Some(rpm), &groups(&study, stop)).expect("hydraulics");
    // (c) by default the connection simulator drives the transient, every pattern
    assert_eq!(
        r.driver,
        VelocityDriver::Simulator,
        "{:?}",
        r.driver_fallback
    );
    assert!(r.driver_fallback.is_none());
    assert_eq!(r.patterns.len(), 3);
    assert!(r
        .patterns
        .iter()
        .all(|p| p.driver == VelocityDriver::Simulator));
    assert!(!r.findings.contains(&HydraulicsFinding::RigidPipeDriver));
    let changes = r
        .findings
        .iter()
        .filter(|f| matches!(f, HydraulicsFinding::RotationChangesRange { .. }))
        .count();
    assert_eq!(changes, 2, "one per rotating pattern");
    // the connection is the study's time in slips (2 min by default), at least 3 periods
    assert_eq!(r.duration_s, 120.0_f64.max(3.0 * study.heave.period));

    // (a) the simulator itself, on the elements that drive the transient: no rotation slips
    // (x_crit < 2A on the base case, eq. 5.17), continuous rotation at the eq. 5.30 speed
    // does not
    let settings = rh::driver_settings(&study).unwrap();
    let run = |p: &RotationPattern, rpm: f64| {
        let spec = stickslip::simulation::RunSpec {
            duration: r.duration_s,
            rotation: rh::simulator_rotation(p, rpm),
            sea: stickslip::simulation::Sea::Regular(study.heave),
            drive_md: None,
            trapped_torque: Default::default(),
        };
        stickslip::simulation::simulate(&study, &settings, &spec).unwrap()
    };
    let still = run(&RotationPattern::NoRotation, 0.0);
    let turning = run(&RotationPattern::Continuous, rpm);
    assert!(still.axial_slips > 0, "no rotation must slip");
    assert_eq!(
        turning.axial_slips, 0,
        "{rpm} rpm is above the slip-free speed"
    );
    let range = |name: &str| {
        r.patterns
            .iter()
            .find(|p| p.margins.name == name)
            .unwrap()
            .margins
            .bhp_range_pa
    };
    let (none, cont) = (range("no_rotation"), range("continuous"));
    // Without rotation the BHA sticks for part of each stroke and then slips: the slip
    // catches up with the rig at a speed above the rig's own (the simulator's sudden
    // releases), and each change of pipe speed Δv sends ρ·c·Δv_a down the annulus
    // (Joukowsky) on top of the heave's swing. The turning string has no slips and follows
    // the heave smoothly, so its range is the smaller one, and its sharpest rate too.
    assert!(
        none > cont,
        "no rotation {none} Pa against continuous {cont} Pa"
    );
    let rate = |name: &str| {
        r.patterns
            .iter()
            .find(|p| p.margins.name == name)
            .unwrap()
            .margins
            .max_rate_pa_per_s
            .unwrap()
    };
    assert!(
        rate("no_rotation") > rate("continuous"),
        "the slips give the sharpest dBHP/dt"
    );

    // (d) the derived criteria can tell the swivel sub from the rotating IRN: its stop
    // puts the axial friction of a still string back for a moment
    let numbers = stickslip::scoring::pressure_inputs(&rh::concept_pressures(&r));
    let swivel = numbers["bhp_range_bar.swivel_sub"];
    let irn = numbers["bhp_range_bar.rotating_irn"];
    assert_eq!(irn, cont / 1e5);
    assert!(
        (swivel - irn).abs() > 1e-3,
        "swivel sub {swivel} bar against rotating IRN {irn} bar"
    );
}

#[test]
fn a_record_of_still_pipe_gives_the_hydrostatic_bhp_exactly() {
    // every node at rest for the whole connection: no flow, no friction, no wave; the
    // dynamic pressure stays 0 and the BHP is back pressure + ρ·g·TVD, to the last bit
    let (study, _, _) = base_case();
    let h = &study.hydraulics.hydraulics;
    let model = connection::model(&study, h.pipe_end).unwrap();
    let nodes = [0.0, 2000.0, study.total_depth];
    let values = vec![0.0; 3 * 241];
    let record = NodeVelocities {
        node_md_m: &nodes,
        sample_interval_s: 0.05,
        values_m_s: &values,
        sign: VelocitySign::PositiveDown,
    };
    let r = connection::connection_bhp(&study, &model, &record, 12.0, 0.0, 0.1).unwrap();
    assert!(r.bit_pressure_pa.iter().all(|&p| p == 0.0));
    assert_eq!((r.min_pa, r.max_pa, r.range_pa), (0.0, 0.0, 0.0));
    // by hand: 1413 kg/m³ (buoyancy 0.82, 7850 kg/m³ steel) · g · 2417.05 m
    // (TVD 1000 + 859.437·sin 80° + 3286.4·cos 80°)
    let tvd = connection::tvd_at_bit(&study);
    assert!((tvd - 2417.05).abs() < 0.01);
    let hydrostatic = 1413.0 * study.gravity * tvd;
    assert!((r.hydrostatic_pa - hydrostatic).abs() <= 1e-9 * hydrostatic);
    let m = stickslip::hydraulics::margins::from_transient("still", h, &r);
    let static_bhp = h.back_pressure_pa + hydrostatic;
    assert!((m.bhp_min_pa - static_bhp).abs() <= 1e-9 * static_bhp);
    assert_eq!(m.bhp_min_pa, m.bhp_max_pa);
    assert_eq!(m.bhp_range_pa, 0.0);
}

#[test]
fn a_pattern_the_simulator_cannot_run_puts_every_pattern_on_the_rigid_string() {
    use stickslip::results::hydraulics::{self as rh, HydraulicsFinding, VelocityDriver};
    // a swivel-sub stop of 1000 s does not fit in the 120 s connection: the simulator
    // refuses it, and every pattern falls back to the rigid string, so the patterns stay
    // comparable (and equal: a rigid string does not feel the rotation)
    let (study, rpm, _) = base_case();
    let r = rh::hydraulics(&study, rpm, &groups(&study, 1000.0)).expect("hydraulics");
    assert_eq!(r.driver, VelocityDriver::RigidHeave);
    let reason = r.driver_fallback.as_deref().unwrap_or("");
    assert!(reason.contains("1000"), "{reason}");
    assert!(r
        .patterns
        .iter()
        .all(|p| p.driver == VelocityDriver::RigidHeave));
    assert!(r.findings.contains(&HydraulicsFinding::RigidPipeDriver));
    let ranges: Vec<f64> = r.patterns.iter().map(|p| p.margins.bhp_range_pa).collect();
    assert_eq!(ranges.len(), 3);
    assert!(ranges.iter().all(|&x| x == ranges[0]), "{ranges:?}");
}

/// The simulator-driven BHP range of each rotation pattern of the thesis base case [Pa],
/// a reference of the transient made once at 1.25 m cells, a sixteenth of the default 20 m,
/// with the same pipe motion (the connection simulator's node velocities on its driver
/// elements, whose own accuracy is `simulator_contract`'s): the release build of commit
/// dc93641, run as
///
/// ```text
/// stickslip surge concepts/thesis-base.ron --json --set 'hydraulics.cell_length="1.25 m"'
/// ```
///
/// 4,390 cells of 1.2497 m, Δt = 1.0013 ms (Courant 0.9), 120 s of connection (statistics
/// from 12 s), no rotation and the eq. 5.30 speed of 141.03 rpm, continuous and with the
/// swivel sub's stop; 164 s of wall time at a load of 9 on the 2-core machine. The same
/// command at the other cell lengths gave, against it:
///
/// | cell | no rotation | continuous | stop |
/// |---|---|---|---|
/// | 20 m (default, 275 cells) | +2.74 % | +2.27 % | +2.36 % |
/// | 10 m | −0.32 % | −0.14 % | −0.20 % |
/// | 5 m | −0.36 % | −0.23 % | −0.27 % |
/// | 2.5 m | +0.40 % | +0.31 % | +0.33 % |
///
/// From 10 m down the range stays within 0.8 % (not monotone: the slips' pressure fronts
/// fall between cells differently); the default's 20 m cells overstate it by 2.3–2.7 %.
const BHP_RANGE_REFERENCE_PA: [(&str, f64); 3] = [
    ("no_rotation", 7_250_552.416_247_334),
    ("continuous", 6_201_743.934_350_237),
    ("stop", 6_258_935.503_518_324),
];

/// The base case's patterns, their simulator records, and the BHP range of each on cells of
/// `cells_m` [m] (the study's hydraulics grid), through the transient the orchestrator runs.
fn ranges_on_cells(
    study: &stickslip::domain::Study,
    patterns: &[(stickslip::results::RotationPattern, f64)],
    records: &[connection::VelocityRecord],
    cells_m: f64,
) -> Vec<f64> {
    use stickslip::results::hydraulics as rh;
    let mut s = study.clone();
    s.hydraulics.cell_length_m = cells_m;
    let model = connection::model(&s, s.hydraulics.hydraulics.pipe_end).unwrap();
    let duration = rh::connection_duration(&s);
    let from = s.heave.period.min(0.25 * duration);
    assert_eq!(patterns.len(), records.len());
    records
        .iter()
        .map(|rec| {
            connection::connection_bhp(
                &s,
                &model,
                &rec.view(),
                duration,
                from,
                rh::TRACE_INTERVAL_S,
            )
            .unwrap()
            .range_pa
        })
        .collect()
}

#[test]
fn the_simulator_driven_bhp_range_keeps_its_reference_and_converges_in_the_cell() {
    use stickslip::results::hydraulics::{self as rh, VelocityDriver};
    use stickslip::results::RotationPattern;
    let (study, rpm, stop) = base_case();
    let rpm = rpm.expect("the base case needs rotation");
    assert_eq!(study.hydraulics.cell_length_m, 20.0, "the default cell");
    // the product's own run, at its default 20 m cells
    let r = rh::hydraulics(&study, Some(rpm), &groups(&study, stop)).expect("hydraulics");
    assert_eq!(r.driver, VelocityDriver::Simulator);
    let names: Vec<&str> = r.patterns.iter().map(|p| p.margins.name.as_str()).collect();
    assert_eq!(names, ["no_rotation", "continuous", "stop"]);
    // the same pipe motion, the transient on other cells
    let patterns: Vec<(RotationPattern, f64)> = r
        .patterns
        .iter()
        .map(|p| (p.pattern, p.surface_rpm))
        .collect();
    let (records, driver, _) = rh::pattern_records(&study, &patterns, r.duration_s);
    assert_eq!(driver, VelocityDriver::Simulator);
    let at_20 = ranges_on_cells(&study, &patterns, &records, 20.0);
    let at_10 = ranges_on_cells(&study, &patterns, &records, 10.0);
    let at_5 = ranges_on_cells(&study, &patterns, &records, 5.0);
    for (k, (name, reference)) in BHP_RANGE_REFERENCE_PA.iter().enumerate() {
        let product = r.patterns[k].margins.bhp_range_pa;
        assert_eq!(r.patterns[k].margins.name, *name);
        // the orchestrator's range is this transient's on the same records (to rounding)
        assert!(
            (product / at_20[k] - 1.0).abs() < 1e-12,
            "{name}: {product} against {}",
            at_20[k]
        );
        // at 10 m cells: within 1 % of the reference, and halving the cell to 5 m moves it
        // by under 2 % (the table above: 0.04–0.09 %)
        let ten = at_10[k] / reference - 1.0;
        assert!(
            ten.abs() < 0.01,
            "{name} at 10 m: {ten:+.4} of the reference"
        );
        let halved = at_5[k] / at_10[k] - 1.0;
        assert!(
            halved.abs() < 0.02,
            "{name}: 10 m to 5 m moves it by {halved:+.4}"
        );
        // at the default 20 m the discretisation overstates the range by 2.3–2.7 % of the
        // reference and halving the cell moves it by 2.4–3.1 %: held here to 3 % and 3.5 %
        // (the 1 % and 2 % need 10 m cells, four times the transient's cost)
        let twenty = product / reference - 1.0;
        assert!(
            twenty > 0.0 && twenty < 0.03,
            "{name} at 20 m: {twenty:+.4} of the reference"
        );
        let halved = at_10[k] / product - 1.0;
        assert!(
            halved.abs() < 0.035,
            "{name}: 20 m to 10 m moves it by {halved:+.4}"
        );
    }
}
