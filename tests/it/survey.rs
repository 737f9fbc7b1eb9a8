//! Survey CSV files end to end: the edge cases of the reader, the minimum-curvature
//! interpolation across north (359° → 1°), a total depth beyond the last station, and the
//! same survey read by `mechanics`, `simulate`, `vibration` and `report`, each checked
//! against the closed form of a straight inclined hole.

use std::f64::consts::PI;
use std::path::Path;

use stickslip::domain::well::{dogleg, Station, Trajectory};
use stickslip::input::{self, survey::parse_survey};
use stickslip::mechanics::analyse;

use crate::bad_input::Class::{self, *};
use crate::util::{scratch, stickslip_in, THESIS_BASE as DEFAULT_STUDY};

const J_SHAPE: &str = "well: JShape(kick_off: \"1000 m\", build_rate: \"2 deg/30 m\", sail_angle: \"80 deg\", total_depth: \"18000 ft\")";

/// One drill-pipe section from the bit up (its contact OD the tool joint), so that a straight
/// hole has closed forms.
const ONE_SECTION: &str = "string=[(name: \"DP\", length: \"rest\", od: \"5.5 in\", id: \"4.778 in\", weight: \"32.59 kg/m\", contact_od: \"7 in\")]";

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// The default study with `well` replaced by `Survey(file: "x.csv"[, total_depth: …])`.
fn survey_study(total_depth: Option<&str>) -> String {
    assert!(DEFAULT_STUDY.contains(J_SHAPE), "test setup: J-shape line");
    let well = match total_depth {
        Some(td) => format!("well: Survey(file: \"x.csv\", total_depth: \"{td}\")"),
        None => "well: Survey(file: \"x.csv\")".to_string(),
    };
    DEFAULT_STUDY.replacen(J_SHAPE, &well, 1)
}

fn load(
    dir: &Path,
    csv: &str,
    total_depth: Option<&str>,
    sets: &[&str],
) -> stickslip::domain::Study {
    std::fs::write(dir.join("x.csv"), csv).unwrap();
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    match input::load_text(
        &survey_study(total_depth),
        "s.ron",
        Some(dir.to_path_buf()),
        &sets,
    ) {
        Ok(l) => l.study,
        Err(e) => panic!("the survey study does not load: {e}"),
    }
}

#[test]
fn azimuth_across_north_takes_the_short_way() {
    // Horizontal hole turning from 359° to 1° over 100 m: the dogleg is the 2° between the
    // two directions, not 358°. Closed form (SPE-84246-PA eq. 1):
    // cos β = cos I₁ cos I₂ + sin I₁ sin I₂ cos(A₂ − A₁) = cos 2° at I = 90°.
    let d = |deg: f64| deg.to_radians();
    let beta = dogleg(d(90.0), d(359.0), d(90.0), d(1.0));
    assert!(
        (beta - d(2.0)).abs() < 1e-12,
        "dogleg {} deg",
        beta.to_degrees()
    );
    // at 60° inclination: β = acos(cos²60° + sin²60° cos 2°) = 1.7320 deg
    let at60 = (d(60.0).cos().powi(2) + d(60.0).sin().powi(2) * d(2.0).cos()).acos();
    assert!((dogleg(d(60.0), d(359.0), d(60.0), d(1.0)) - at60).abs() < 1e-12);
    // halfway along the arc the direction is due north (0° ≡ 360°) at 90° inclination
    let stations = parse_survey("md,inc,azi\n0,90,359\n100,90,1\n").unwrap();
    let t = Trajectory::survey(stations);
    let (inc, azi) = t.direction(50.0);
    assert!((inc - d(90.0)).abs() < 1e-12);
    let wrapped = azi.rem_euclid(2.0 * PI);
    let off_north = wrapped.min(2.0 * PI - wrapped);
    assert!(
        off_north < 1e-12,
        "azimuth at mid-arc {} deg",
        azi.to_degrees()
    );
    // a quarter of the way: 359.5°, on the short arc
    let (_, q) = t.direction(25.0);
    assert!(
        (q.rem_euclid(2.0 * PI) - d(359.5)).abs() < 1e-9,
        "{}",
        q.to_degrees()
    );
}

#[test]
fn a_turn_across_north_drags_like_the_same_turn_elsewhere() {
    // Torque & drag depends on the directions only through their differences, so the turn
    // 359° → 1° must give what −1° → 1° and 179° → 181° give (to rounding), and far less
    // than a 358° detour would add.
    let dir = scratch("survey-north");
    let csv = |a: f64, b: f64| {
        format!(
            "md,inc,azi\n0,0,{a}\n500,0,{a}\n1500,60,{a}\n2000,60,{a}\n2100,60,{b}\n3000,60,{b}\n"
        )
    };
    let drag = |a: f64, b: f64| analyse(&load(&dir, &csv(a, b), None, &[])).unwrap();
    let across = drag(359.0, 1.0);
    for (a, b) in [(-1.0, 1.0), (179.0, 181.0)] {
        let other = drag(a, b);
        assert!(
            rel(across.total_drag_n, other.total_drag_n) < 1e-9,
            "{a}→{b}: {} vs {}",
            other.total_drag_n,
            across.total_drag_n
        );
        assert!(rel(across.surface_torque_nm, other.surface_torque_nm) < 1e-9);
    }
    // eq. 4.5 on the 100 m turn: the lateral force F·Δφ·sin θ over the whole turn is at most
    // F_max·(2° in rad)·sin 60°; the straight survey differs from the turning one by less
    // than μ times that
    let straight = drag(0.0, 0.0);
    let bound =
        0.18 * across.surface_tension_hoist_n * 2f64.to_radians() * 60f64.to_radians().sin();
    let added = across.total_drag_n - straight.total_drag_n;
    assert!(
        added > 0.0 && added <= bound,
        "added drag {added} N, bound {bound} N"
    );
}

/// The straight 60° hole from the surface (section 4.1.3 with Δθ = Δφ = 0): per metre
/// N = w·sin θ, so F(L) = w·L·(cos θ ± μ·sin θ), M = μ·r·w·L·sin θ, the twist under the
/// torque that grows linearly from the bit is θ_t = μ·r·w·sin θ·L²/(2·J·G), the drag
/// μ·w·L·sin θ over k = E·A/L gives x_crit = μ·w·sin θ·L²/(E·A) (eq. 5.17), and eq. 5.30 with
/// the exact T1 = (2/ω)·asin(x_crit/2A) gives the minimum RPM.
struct Straight {
    hoist: f64,
    lower: f64,
    torque: f64,
    twist: f64,
    normal_sum: f64,
    x_crit: f64,
    rpm: f64,
}

fn straight_hole(length: f64) -> Straight {
    let w = 32.59 * 9.81 * 0.82;
    let (s, c) = 60f64.to_radians().sin_cos();
    let mu = 0.18;
    let r = 7.0 * 0.0254 / 2.0;
    let (od, id): (f64, f64) = (5.5 * 0.0254, 4.778 * 0.0254);
    let j = PI / 32.0 * (od.powi(4) - id.powi(4));
    let a = PI / 4.0 * (od * od - id * id);
    let twist = mu * r * w * s * length * length / (2.0 * j * 79.3e9);
    let x_crit = mu * w * s * length * length / (200e9 * a);
    // the default study's wave: 3 m / 12 s, restore fraction 0.666667
    let omega = 2.0 * PI / 12.0;
    let t1 = 2.0 / omega * (x_crit / 3.0).asin();
    Straight {
        hoist: w * length * (c + mu * s),
        lower: w * length * (c - mu * s),
        torque: mu * r * w * length * s,
        twist,
        normal_sum: w * length * s,
        x_crit,
        rpm: 0.666667 * twist / (2.0 * PI) * 60.0 / t1,
    }
}

#[test]
fn a_total_depth_beyond_the_last_station_extends_it_straight() {
    // Stations to 1000 m at 60°, total depth 2000 m: the hole goes on straight along the last
    // station's direction, so every result is the 2000 m straight hole's. A total depth
    // above the last station cuts the survey instead.
    let dir = scratch("survey-extend");
    let exact = straight_hole(2000.0);
    for (csv, td) in [
        ("md,inc,azi\n0,60,45\n1000,60,45\n", Some("2000 m")),
        ("md,inc,azi\n0,60,45\n3000,60,45\n", Some("2000 m")),
        ("md,inc,azi\n0,60,45\n2000,60,45\n", None),
    ] {
        let study = load(&dir, csv, td, &[ONE_SECTION, "vibration=None"]);
        let r = analyse(&study).unwrap();
        let what = format!("{csv:?} to {td:?}");
        assert!((study.total_depth - 2000.0).abs() < 1e-9, "{what}");
        assert!(rel(r.surface_tension_hoist_n, exact.hoist) < 1e-9, "{what}");
        assert!(rel(r.surface_tension_lower_n, exact.lower) < 1e-9, "{what}");
        assert!(rel(r.surface_torque_nm, exact.torque) < 1e-9, "{what}");
        assert!(rel(r.twist_rad, exact.twist) < 1e-9, "{what}");
        assert!(
            rel(r.critical_displacement_m, exact.x_crit) < 1e-9,
            "{what}"
        );
        let rpm = r.windows.t1.min_rpm.expect("a finite T1: x_crit < 2A");
        assert!(rel(rpm, exact.rpm) < 1e-6, "{what}: {rpm} vs {}", exact.rpm);
    }
}

/// Write the straight-hole study and its survey (stations to 1000 m, total depth 2000 m)
/// into `dir`.
fn write_straight_study(dir: &Path) {
    std::fs::write(
        dir.join("x.csv"),
        "md [ft],inc,azi\n0,60,45\n3280.84,60,45\n",
    )
    .unwrap();
    let text = survey_study(Some("2000 m"));
    let loaded = input::load_text(
        &text,
        "s.ron",
        Some(dir.to_path_buf()),
        &[ONE_SECTION.to_string(), "vibration=None".to_string()],
    )
    .unwrap();
    // the study file as the commands read it: the one-section string written in
    let mut file = text.clone();
    let start = file.find("    string: [").unwrap();
    let end = start + file[start..].find("    ],\n").unwrap() + "    ],\n".len();
    file.replace_range(
        start..end,
        "    string: [(name: \"DP\", length: \"rest\", od: \"5.5 in\", id: \"4.778 in\", weight: \"32.59 kg/m\", contact_od: \"7 in\")],\n",
    );
    let start = file.find("    // Torsional vibration").unwrap();
    let end = start + file[start..].find("\n    ),\n").unwrap() + "\n    ),\n".len();
    file.replace_range(start..end, "");
    std::fs::write(dir.join("s.ron"), &file).unwrap();
    // the file on disk is the study checked above
    let on_disk = input::load(input::Source::File(&dir.join("s.ron")), &[]).unwrap();
    assert_eq!(on_disk.study.total_depth, loaded.study.total_depth);
    assert_eq!(on_disk.study.string.len(), 1);
}

#[test]
fn the_same_survey_through_mechanics_simulate_and_vibration() {
    let dir = scratch("survey-commands");
    write_straight_study(&dir);
    let exact = straight_hole(2000.0);
    let json = |args: &[&str]| -> serde_json::Value {
        let (code, out, err) = stickslip_in(args, &dir);
        assert_eq!(code, 0, "{args:?}: {err}");
        match serde_json::from_str(&out) {
            Ok(v) => v,
            Err(e) => panic!("{args:?}: not JSON ({e}): {out}"),
        }
    };
    let num = |v: &serde_json::Value, key: &str| -> f64 {
        match v[key].as_f64() {
            Some(x) => x,
            None => panic!("`{key}` is not a number in {v}"),
        }
    };
    let m = json(&["mechanics", "s.ron", "--json"]);
    assert!(rel(num(&m, "surface_tension_hoist_n"), exact.hoist) < 1e-9);
    assert!(rel(num(&m, "critical_displacement_m"), exact.x_crit) < 1e-9);
    // the simulator's string lies on the same straight hole: Σ|N| = w·L·sin θ whatever its
    // elements
    let s = json(&["simulate", "s.ron", "--duration", "15 s", "--json"]);
    assert!(
        rel(num(&s, "total_normal_force_n"), exact.normal_sum) < 1e-6,
        "simulate Σ|N| {} vs {}",
        s["total_normal_force_n"],
        exact.normal_sum
    );
    // the vibration layer judges the minimum RPM of eq. 5.30 on that hole
    let v = json(&["vibration", "s.ron", "--json"]);
    assert!(rel(num(&v, "total_depth_m"), 2000.0) < 1e-12);
    assert!(
        rel(num(&v["min_rpm"], "min_rpm_t1"), exact.rpm) < 1e-6,
        "vibration min RPM {} vs {}",
        v["min_rpm"]["min_rpm_t1"],
        exact.rpm
    );
}

#[test]
fn the_same_survey_through_the_report_analysis() {
    // `stickslip report` runs `results::run` on the loaded study before it renders: the
    // survey's mechanics reach the report's result unchanged.
    let dir = scratch("survey-report");
    write_straight_study(&dir);
    let loaded = input::load(input::Source::File(&dir.join("s.ron")), &[]).unwrap();
    let result = match stickslip::results::run(&loaded, &mut |_| {}) {
        Ok(r) => r,
        Err(e) => panic!("the report's analysis fails on the survey: {e}"),
    };
    let exact = straight_hole(2000.0);
    assert!(rel(result.mechanics.surface_tension_hoist_n, exact.hoist) < 1e-9);
    assert!(rel(result.mechanics.twist_rad, exact.twist) < 1e-9);
}

/// Every survey mistake, as (name, class, CSV, the `file:line:column` and the cell as quoted
/// in the message, what the message expects); `bad_input.rs` counts the classes.
pub const BAD_SURVEYS: &[(&str, Class, &str, &str, &str)] = &[
    (
        "short-row",
        Malformed,
        "md,inc,azi\n0,0,0\n1000,10\n",
        "x.csv:3:3:",
        "a value for `azi`",
    ),
    (
        "long-row",
        Malformed,
        "md,inc,azi\n0,0,0\n1000,10,0,5\n",
        "x.csv:3:4: `(no column)` = \"5\"",
        "3 cells",
    ),
    (
        "not-a-number",
        Malformed,
        "md,inc,azi\n0,0,0\n1000,abc,0\n",
        "x.csv:3:2: `inc` = \"abc\"",
        "finite number",
    ),
    (
        "header-only",
        Malformed,
        "md,inc,azi\n",
        "x.csv:2:1: `rows`",
        "at least one station",
    ),
    ("empty", Malformed, "", "x.csv:1:1: `header`", "empty"),
    (
        "export-delimiter",
        Malformed,
        "MD (m);Incl (deg);Azim (deg)\n0;0;0\n650,2.5,226\n",
        "x.csv:3:1:",
        "`;` (semicolon)",
    ),
    (
        "export-unclosed",
        Malformed,
        "MD (m,Incl,Azim\n0,0,0\n",
        "x.csv:1:1: `header` = \"MD (m\"",
        "closed by `)`",
    ),
    (
        "export-unplaced",
        UnknownField,
        "Depth (m),Incl (deg),Azim (deg),TVD (m)\n0,0,0,0\n",
        "x.csv:1:1: `header` = \"Depth (m)\"",
        "`Depth (m)`, `TVD (m)` could not be placed",
    ),
    (
        "export-unit",
        WrongUnit,
        "MD (furlong),Incl (deg),Azim (deg)\n0,0,0\n",
        "x.csv:1:1: `header` = \"MD (furlong)\"",
        "length unit",
    ),
    (
        "header-name",
        UnknownField,
        "depth,inc,azi\n0,0,0\n",
        "x.csv:1:1: `header` = \"depth\"",
        "`md`",
    ),
    (
        "header-unit",
        WrongUnit,
        "md [furlong],inc,azi\n0,0,0\n",
        "x.csv:1:1: `header` = \"md [furlong]\"",
        "length unit",
    ),
    (
        "header-unit-kind",
        WrongUnit,
        "md [deg],inc,azi\n0,0,0\n",
        "x.csv:1:1: `header` = \"md [deg]\"",
        "length unit",
    ),
    (
        "negative-md",
        ZeroOrNegative,
        "md,inc,azi\n0,0,0\n-10,10,0\n",
        "x.csv:3:1: `md` = \"-10\"",
        "at least 0",
    ),
    (
        "inf",
        NotFinite,
        "md,inc,azi\n0,0,0\n1000,inf,0\n",
        "x.csv:3:2: `inc` = \"inf\"",
        "finite number",
    ),
    (
        "nan",
        NotFinite,
        "md,inc,azi\n0,0,0\nNaN,10,0\n",
        "x.csv:3:1: `md` = \"NaN\"",
        "finite number",
    ),
    (
        "inclination",
        HardRange,
        "md,inc,azi\n0,0,0\n1000,200,0\n",
        "x.csv:3:2: `inc` = \"200\"",
        "0 to 180 deg",
    ),
    (
        "beyond-envelope",
        HardRange,
        "md [ft],inc,azi\n0,0,0\n100000,10,0\n",
        "x.csv:3:1: `md` = \"100000\"",
        "(0, 25000] m",
    ),
    (
        "not-increasing",
        Impossible,
        "md,inc,azi\n0,0,0\n1000,10,0\n900,20,0\n",
        "x.csv:4:1: `md` = \"900\"",
        "increase strictly",
    ),
    (
        "surface-only",
        Impossible,
        "md,inc,azi\n0,0,0\n",
        "x.csv:2:1: `md` = \"0\"",
        "second station",
    ),
];

#[test]
fn every_survey_mistake_names_the_csv_line_column_and_value_in_every_command() {
    // The study's error is about `well.file` (with its line and caret in the study); its
    // expectation is the CSV's own `file:line:column:` message. Each command that reads a
    // study says the same, exits 1 and writes nothing.
    let commands: [&[&str]; 6] = [
        &["mechanics", "s.ron"],
        &["profile", "s.ron", "--csv", "out/p.csv"],
        &["simulate", "s.ron", "--csv", "out/sim.csv"],
        &["vibration", "s.ron", "--response", "--csv", "out/v.csv"],
        &["concepts", "s.ron"],
        &["report", "s.ron", "--out", "out/report"],
    ];
    for (name, _, csv, at, expected) in BAD_SURVEYS {
        let d = scratch(&format!("bad-survey-{name}"));
        std::fs::write(d.join("x.csv"), csv).unwrap();
        std::fs::write(d.join("s.ron"), survey_study(None)).unwrap();
        for args in commands {
            let (code, out, err) = stickslip_in(args, &d);
            let what = format!("{name}, {}", args[0]);
            assert_eq!(code, 1, "{what}: {err}");
            assert!(out.is_empty(), "{what}: printed {out}");
            assert!(
                err.contains("`well.file` = \"x.csv\": ")
                    && err.contains(at)
                    && err.contains(expected),
                "{what}: `{at}` … `{expected}` not in: {err}"
            );
            // the study's line with the file name, and a caret under it
            assert!(
                err.contains("well: Survey(file: \"x.csv\")"),
                "{what}: {err}"
            );
            assert!(err.contains("^^^^^^^"), "{what}: {err}");
            assert!(!d.join("out").exists(), "{what}: wrote output");
        }
    }
}

#[test]
fn a_survey_deeper_than_plausible_is_a_warning() {
    // the total depth taken from the last station meets the envelope of `well.total_depth`:
    // beyond 15,000 m a warning on stderr, and the answer
    let d = scratch("survey-deep");
    std::fs::write(d.join("x.csv"), "md,inc,azi\n0,0,0\n16000,0,0\n").unwrap();
    std::fs::write(d.join("s.ron"), survey_study(None)).unwrap();
    let (code, out, err) = stickslip_in(&["mechanics", "s.ron"], &d);
    assert_eq!(code, 0, "{err}");
    assert!(!out.is_empty());
    assert!(
        err.starts_with("warning: s.ron:")
            && err.contains("`well.total_depth` = 16000 m, the last station")
            && err.contains("100 to 15000 m"),
        "{err}"
    );
}

#[test]
fn survey_stations_are_si() {
    // md in ft and azimuths in rad convert; 359° and −1° are one direction
    let s: Vec<Station> =
        parse_survey("md [ft],inc [deg],azi [rad]\n0,0,0\n1000,30,6.2657\n").unwrap();
    assert!((s[1].md - 304.8).abs() < 1e-9);
    assert!((s[1].inclination - PI / 6.0).abs() < 1e-12);
    assert!((s[1].azimuth - 6.2657).abs() < 1e-12);
}
