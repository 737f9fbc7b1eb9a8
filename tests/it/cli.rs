//! The binary end to end on the thesis base case (read from its file): every mechanics
//! subcommand, its JSON contract, CSV files, init.

use std::path::Path;

use crate::util::{on_thesis, scratch as tmp, stickslip_in};

/// `stickslip ARGS THESIS-BASE` in `dir`.
fn stickslip(args: &[&str], dir: &Path) -> (i32, String, String) {
    stickslip_in(&on_thesis(args), dir)
}

#[test]
fn mechanics_json_has_the_contract_keys() {
    let d = tmp("json");
    let (code, out, err) = stickslip(&["mechanics", "--json"], &d);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    for key in [
        "surface_tension_hoist_n",
        "surface_tension_lower_n",
        "surface_tension_static_n",
        "surface_torque_nm",
        "surface_torque_rotating_nm",
        "total_drag_n",
        "axial_stiffness_n_per_m",
        "critical_displacement_m",
        "critical_displacement_torque_method_m",
        "windows",
        "windows_exact",
        "windows_thesis_grid",
        "window_regime",
        "twist_rad",
        "drag_reduction_at_100_rpm",
        "kick_off_md_m",
        "end_of_build_md_m",
        "top_of_bha_md_m",
    ] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    // base case: T2 unbounded → null, not a number
    let w = &v["windows"];
    assert!(w["t1"]["duration_s"].is_number() && w["t1"]["min_rpm"].is_number());
    assert!(w["t2"]["duration_s"].is_null() && w["t2"]["min_rpm"].is_null());
    assert_eq!(v["window_regime"], "t2_unbounded");
    // Table 2 surface tension 904.1 kN (±0.5 %)
    assert!((v["surface_tension_hoist_n"].as_f64().unwrap() / 904_100.0 - 1.0).abs() < 0.005);
}

#[test]
fn human_output_shows_both_unit_systems_and_the_thesis_comparison() {
    let d = tmp("human");
    let (code, out, _) = stickslip(&["mechanics"], &d);
    assert_eq!(code, 0);
    assert!(out.contains("klbf") && out.contains("kN"));
    assert!(out.contains("thesis grid"));
    assert!(out.contains("none required"));
    let (_, si, _) = stickslip(&["--units", "si", "mechanics"], &d);
    let first_force_line = si
        .lines()
        .find(|l| l.starts_with("Surface tension, hoisting"))
        .unwrap();
    assert!(first_force_line.find("kN").unwrap() < first_force_line.find("klbf").unwrap());
}

#[test]
fn set_overrides_change_the_study() {
    // Section 5.3.2: 13,000 ft gives 12,674 N·m (±0.2 %)
    let d = tmp("set");
    let (code, out, err) = stickslip(
        &[
            "mechanics",
            "--json",
            "--set",
            "well.total_depth=13000 ft",
            "--set",
            "heave.height=\"4 m\"",
        ],
        &d,
    );
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!((v["surface_torque_nm"].as_f64().unwrap() / 12_674.0 - 1.0).abs() < 0.002);
    assert_eq!(v["heave_height_m"].as_f64().unwrap(), 4.0);
}

#[test]
fn sweeps_write_csv_and_json() {
    let d = tmp("sweep");
    let (code, out, err) = stickslip(
        &[
            "sweep",
            "lengths",
            "--windows",
            "thesis-grid",
            "--csv",
            "t5/lengths.csv",
        ],
        &d,
    );
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("22000") && out.contains("none required"));
    let csv = std::fs::read_to_string(d.join("t5/lengths.csv")).unwrap();
    assert_eq!(csv.lines().count(), 10, "header + 9 lengths of Table 5");
    assert!(csv
        .lines()
        .next()
        .unwrap()
        .starts_with("wave_height_m,wave_period_s,length_m,length_ft,"));
    // one layout for every length row: the sweep's CSV and the report's table share it
    let w = std::fs::read_to_string(d.join("t5/lengths.csv")).unwrap();
    assert!(w.lines().nth(1).unwrap().starts_with("3,12,"), "{w}");
    let (code, out, _) = stickslip(&["sweep", "waves", "--json"], &d);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v.as_array().unwrap().len(), 4, "Table 7's four waves");
    let (code, _, _) = stickslip(&["sweep", "waves", "--csv", "w.csv"], &d);
    assert_eq!(code, 0);
    assert_eq!(
        std::fs::read_to_string(d.join("w.csv"))
            .unwrap()
            .lines()
            .count(),
        1 + 4 * 9
    );
}

#[test]
fn profile_csv_has_every_step() {
    let d = tmp("profile");
    let (code, out, err) = stickslip(&["profile", "--csv", "p.csv"], &d);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("steps in all"));
    let csv = std::fs::read_to_string(d.join("p.csv")).unwrap();
    // 5486.4 m at 1 m from the bit plus the surface, KOP, EOB and the collar top: 5491 nodes
    assert_eq!(csv.lines().count(), 1 + 5491);
    let last = csv.lines().last().unwrap();
    assert!(last.starts_with("5486.4"), "{last}");
}

#[test]
fn init_writes_an_editable_copy_that_runs() {
    let d = tmp("init");
    let (code, _, err) = stickslip_in(&["init", "mywell"], &d);
    assert_eq!(code, 0, "{err}");
    let study = d.join("mywell/thesis-base.ron");
    assert!(study.exists());
    let (code, _, err) = stickslip_in(&["mechanics", study.to_str().unwrap()], &d);
    assert_eq!(code, 0, "{err}");
    // the default study beside it, with the vessel table it names
    let default = d.join("mywell/default.ron");
    assert!(d.join("mywell/vessels/mss-semisub-heave.csv").exists());
    let (code, _, err) = stickslip_in(&["mechanics", default.to_str().unwrap()], &d);
    assert_eq!(code, 0, "{err}");
    // a second init refuses to overwrite
    let (code, _, err) = stickslip_in(&["init", "mywell"], &d);
    assert_eq!(code, 1);
    assert!(err.contains("--force"));
    let (code, _, _) = stickslip_in(&["init", "mywell", "--force"], &d);
    assert_eq!(code, 0);
}

#[test]
fn a_closed_pipe_stops_quietly() {
    // `stickslip profile --json | head -c 100`: 2.7 MB of JSON into a reader that leaves
    // after 100 bytes; the write fails with a broken pipe, which is the reader's choice
    use std::io::Read;
    use std::process::Stdio;
    for merged in [false, true] {
        let mut child = crate::util::bin()
            .args(["profile", "--json"])
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        if merged {
            // `2>&1 | head`: stderr is closed as well
            drop(child.stderr.take());
        }
        let mut first = [0u8; 100];
        child
            .stdout
            .as_mut()
            .unwrap()
            .read_exact(&mut first)
            .unwrap();
        drop(child.stdout.take());
        let mut err = String::new();
        if let Some(mut e) = child.stderr.take() {
            e.read_to_string(&mut err).unwrap();
        }
        let status = child.wait().unwrap();
        assert_eq!(status.code(), Some(0), "merged {merged}: {err}");
        assert!(err.is_empty(), "merged {merged}: {err}");
    }
}
