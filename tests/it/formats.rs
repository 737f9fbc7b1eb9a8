//! The files users have, read as they come: a planning tool's survey export, WITSML 1.4.1.1
//! and 2.0 trajectories, a metocean provider's hindcast and a rig's RAO by frequency and
//! heading (`tests/data/`), each against the same data in the plain CSV the product reads
//! too, and the vessel's one RAO reaching the simulator.

use std::path::PathBuf;

use stickslip::domain::well::Station;
use stickslip::input::site::{parse_hindcast, parse_rao, parse_rao_at};
use stickslip::input::survey::parse_survey_noted;
use stickslip::input::witsml::parse_trajectory;
use stickslip::input::{load_text, THESIS_STUDY};

use crate::util::{scratch, stickslip_in};

fn data(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name)
}

fn text(name: &str) -> String {
    std::fs::read_to_string(data(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
}

const J_SHAPE: &str = "well: JShape(kick_off: \"1000 m\", build_rate: \"2 deg/30 m\", sail_angle: \"80 deg\", total_depth: \"18000 ft\")";

/// The default study with `well` replaced, read from `tests/data`.
fn study(well: &str, extra: &[String]) -> stickslip::domain::Study {
    assert!(
        THESIS_STUDY.contains(J_SHAPE),
        "test setup: the J-shape line"
    );
    let text = THESIS_STUDY.replacen(J_SHAPE, well, 1);
    match load_text(&text, "s.ron", Some(data("")), extra) {
        Ok(l) => l.study,
        Err(e) => panic!("{well}: {e}"),
    }
}

fn same_stations(a: &[Station], b: &[Station], what: &str) {
    assert_eq!(a.len(), b.len(), "{what}");
    for (k, (x, y)) in a.iter().zip(b).enumerate() {
        assert!(
            (x.md - y.md).abs() < 1e-6,
            "{what} station {k}: md {} vs {}",
            x.md,
            y.md
        );
        assert!(
            (x.inclination - y.inclination).abs() < 1e-12,
            "{what} station {k}: inc"
        );
        assert!(
            (x.azimuth - y.azimuth).abs() < 1e-12,
            "{what} station {k}: azi"
        );
    }
}

#[test]
fn a_planning_tool_export_reads_as_its_plain_csv_and_drags_the_same() {
    let (export, notes) = parse_survey_noted(&text("survey-planning-export.csv")).unwrap();
    let (plain, none) = parse_survey_noted(&text("survey-plain.csv")).unwrap();
    assert!(none.is_empty(), "{none:?}");
    // the columns it ignores, named
    assert_eq!(notes.len(), 1);
    assert_eq!(
        notes[0].message,
        "ignored the columns `TVD (m)`, `N/S (m)`, `E/W (m)`, `DLS (deg/30m)`, `Section (m)` (not used)"
    );
    // the same depths and inclinations; the azimuths differ only where the hole is vertical
    // (the export writes 0 there, the plain file the well's 226°)
    assert_eq!(export.len(), 77);
    for (k, (a, b)) in export.iter().zip(&plain).enumerate() {
        assert_eq!((a.md, a.inclination), (b.md, b.inclination), "station {k}");
        if a.inclination > 0.0 {
            assert_eq!(a.azimuth, b.azimuth, "station {k}");
        }
    }
    // the last station: 5200 m at 48°, 232°
    let last = export.last().unwrap();
    assert_eq!(last.md, 5200.0);
    assert!((last.inclination - 48f64.to_radians()).abs() < 1e-15);
    // and the two wells are one well: an azimuth on a vertical station adds no dogleg
    let one = stickslip::mechanics::analyse(&study(
        "well: Survey(file: \"survey-planning-export.csv\")",
        &[],
    ))
    .unwrap();
    let other =
        stickslip::mechanics::analyse(&study("well: Survey(file: \"survey-plain.csv\")", &[]))
            .unwrap();
    for (what, a, b) in [
        (
            "surface torque",
            one.surface_torque_nm,
            other.surface_torque_nm,
        ),
        ("drag", one.total_drag_n, other.total_drag_n),
        (
            "hook load",
            one.surface_tension_hoist_n,
            other.surface_tension_hoist_n,
        ),
        (
            "x_crit",
            one.critical_displacement_m,
            other.critical_displacement_m,
        ),
    ] {
        assert!((a - b).abs() <= 1e-9 * b.abs(), "{what}: {a} against {b}");
    }
}

#[test]
fn witsml_trajectories_read_as_the_same_stations() {
    let (export, _) = parse_survey_noted(&text("survey-planning-export.csv")).unwrap();
    // 1.4.1.1 in feet and degrees, 2.0 in metres and radians
    let (v1, notes) = parse_trajectory(&text("trajectory-1411.xml")).unwrap();
    assert!(notes[0].message.contains("WITSML 1.4.1.1"), "{notes:?}");
    same_stations(&v1, &export, "1.4.1.1");
    let (v2, notes) = parse_trajectory(&text("trajectory-20.xml")).unwrap();
    assert!(notes[0].message.contains("WITSML 2.0"), "{notes:?}");
    same_stations(&v2, &export, "2.0");
    // a study reads it as `well: Witsml(file: …)`
    let w =
        stickslip::mechanics::analyse(&study("well: Witsml(file: \"trajectory-1411.xml\")", &[]))
            .unwrap();
    let s = stickslip::mechanics::analyse(&study(
        "well: Survey(file: \"survey-planning-export.csv\")",
        &[],
    ))
    .unwrap();
    assert!((w.surface_torque_nm - s.surface_torque_nm).abs() <= 1e-6 * s.surface_torque_nm);
    assert!((w.total_depth_m - s.total_depth_m).abs() < 1e-6);
}

#[test]
fn a_provider_hindcast_reads_as_its_plain_csv() {
    let provider = parse_hindcast(&text("hindcast-provider.csv")).unwrap();
    let plain = parse_hindcast(&text("hindcast-plain.csv")).unwrap();
    assert_eq!(provider.value, plain.value);
    // 96 hours, two of them missing: a gap of 2 steps of 3600 s; and the ignored columns
    assert_eq!(provider.value.step_s, 3600.0);
    assert_eq!(provider.value.index.len(), 94);
    let messages: Vec<&str> = provider
        .warnings
        .iter()
        .map(|w| w.message.as_str())
        .collect();
    assert!(
        messages.contains(&"ignored the columns `Tm02 [s]`, `Dir [deg]`, `U10 [m/s]` (not used)"),
        "{messages:?}"
    );
    assert!(
        messages
            .iter()
            .any(|m| m.contains("2 missing step(s) of 3600 s")),
        "{messages:?}"
    );
}

#[test]
fn an_rao_by_frequency_and_heading_reads_as_its_period_table() {
    let by_period = parse_rao(&text("rao-head-seas-by-period.csv"))
        .unwrap()
        .value;
    let table = text("rao-by-frequency.csv");
    let head = parse_rao_at(&table, Some(180f64.to_radians())).unwrap();
    assert!(
        head.warnings[0].message.contains("`Phase [deg]`"),
        "{:?}",
        head.warnings
    );
    for t in [
        4.0, 4.8332, 6.0, 8.0, 10.0, 11.0, 15.0, 22.0, 30.0, 41.9, 60.0,
    ] {
        assert!(
            (head.value.amplitude(t) - by_period.amplitude(t)).abs() < 1e-9,
            "{t} s: {} against {}",
            head.value.amplitude(t),
            by_period.amplitude(t)
        );
    }
    // three headings and none named: which one?
    let e = parse_rao(&table).unwrap_err();
    assert!(e.expected.contains("0, 90, 180 deg"), "{e}");
}

#[test]
fn the_vessel_s_one_rao_reaches_the_simulator_and_operability() {
    // the study names the RAO table and its heading: operability and the simulator's
    // irregular sea read the same RAO
    let dir = data("");
    let ops = format!(
        "operability=(rao: \"{}\", rao_heading: \"180 deg\", spot_check_connections: 0)",
        dir.join("rao-by-frequency.csv").display()
    );
    let s = study(J_SHAPE, &[ops]);
    let by_period = parse_rao(&text("rao-head-seas-by-period.csv"))
        .unwrap()
        .value;
    for t in [5.0, 10.0, 22.0] {
        assert!((s.operability.rao.amplitude(t) - by_period.amplitude(t)).abs() < 1e-9);
        assert!((s.simulation.rao.amplitude(t) - by_period.amplitude(t)).abs() < 1e-9);
    }
    // the irregular heave's variance is Σ ½ aᵢ² with aᵢ = √(2 S(ωᵢ) Δω) · RAO(2π/ωᵢ)
    // (the JONSWAP of DNV-RP-C205 through the table), computed here from the spectrum
    use stickslip::simulation::sea::{jonswap_density, jonswap_harmonics};
    use stickslip::simulation::Jonswap;
    let sea = Jonswap {
        significant_height: 7.0,
        peak_period: 12.0,
        gamma: 3.3,
        seed: 1,
        components: 200,
    };
    let harmonics = jonswap_harmonics(&sea, &s.simulation.rao);
    let wp = 2.0 * std::f64::consts::PI / 12.0;
    let dw = (5.0 - 0.5) * wp / 200.0;
    let mut by_hand = 0.0;
    for h in &harmonics {
        let w = h.angular_frequency;
        let a = (2.0 * jonswap_density(&sea, w) * dw).sqrt()
            * by_period.amplitude(2.0 * std::f64::consts::PI / w);
        by_hand += 0.5 * a * a;
        assert!((h.amplitude - a).abs() <= 1e-9 * a.max(1e-12), "ω = {w}");
    }
    let variance: f64 = harmonics
        .iter()
        .map(|h| 0.5 * h.amplitude * h.amplitude)
        .sum();
    assert!((variance - by_hand).abs() <= 1e-12 * by_hand);
    // against the unit RAO the rig's heave is far smaller (a semi in a 12 s sea)
    let unity: f64 = jonswap_harmonics(&sea, &stickslip::metocean::rao::Rao::unity())
        .iter()
        .map(|h| 0.5 * h.amplitude * h.amplitude)
        .sum();
    assert!(variance < 0.1 * unity, "{variance} against {unity}");
}

#[test]
fn the_cli_reads_each_format_from_the_study() {
    // every file named in the study, read by the commands, from the user's folder
    let d = scratch("formats-cli");
    for f in [
        "survey-planning-export.csv",
        "trajectory-20.xml",
        "hindcast-provider.csv",
        "rao-by-frequency.csv",
    ] {
        std::fs::copy(data(f), d.join(f)).unwrap();
    }
    let text = THESIS_STUDY
        .replacen(J_SHAPE, "well: Witsml(file: \"trajectory-20.xml\")", 1)
        .replacen(
            "    restore_fraction: 0.666667,",
            "    operability: (hindcast: \"hindcast-provider.csv\", rao: \"rao-by-frequency.csv\", rao_heading: \"180 deg\", spot_check_connections: 0),\n    restore_fraction: 0.666667,",
            1,
        );
    std::fs::write(d.join("s.ron"), text).unwrap();
    let (code, out, err) = stickslip_in(&["operability", "s.ron", "--json"], &d);
    assert_eq!(code, 0, "{err}");
    // the notes name what was left out of each file
    assert!(err.contains("note:") && err.contains("`Tm02 [s]`"), "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["site"]["file"], "hindcast-provider.csv");
    assert_eq!(v["rao"]["file"], "rao-by-frequency.csv");
    // 94 rows of an hour each
    assert_eq!(v["hours"].as_f64(), Some(94.0));
    std::fs::remove_dir_all(&d).unwrap();
}
