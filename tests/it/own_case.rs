//! A new user's own case — their site and vessel files, their pumps and weights, a tapered
//! string, a shallower bit — through every command that reads it: each test is a mistake
//! the product once made on such a case.

use serde_json::Value;

use crate::util::{scratch, stickslip_in};
use stickslip::input::THESIS_STUDY;

const ANCHOR: &str = "    restore_fraction: 0.666667,";

/// The default study with `extra` (a field line) put in before `restore_fraction`.
fn study_with(extra: &str) -> String {
    assert!(THESIS_STUDY.contains(ANCHOR), "test setup: anchor line");
    THESIS_STUDY.replacen(ANCHOR, &format!("    {extra}\n{ANCHOR}"), 1)
}

fn json(out: &str) -> Value {
    match serde_json::from_str(out) {
        Ok(v) => v,
        Err(e) => panic!("not JSON ({e}): {out}"),
    }
}

/// Two days of hourly sea states, every one calm.
fn calm_hindcast() -> String {
    let mut s = String::from("time,hs_m,tp_s\n");
    for h in 0..48 {
        s.push_str(&format!(
            "2001-01-{:02}T{:02}:00Z,0.4,6.0\n",
            1 + h / 24,
            h % 24
        ));
    }
    s
}

const RAO: &str = "period_s,heave_rao\n5,0.02\n10,0.1\n15,0.3\n20,0.9\n30,1.0\n";

#[test]
fn the_site_and_vessel_flags_stand_in_for_the_study_s_own_files() {
    // the study names its hindcast and RAO; the flags name others (or the very same files)
    let d = scratch("flags-over-study");
    std::fs::write(d.join("h.csv"), calm_hindcast()).unwrap();
    std::fs::write(d.join("h2.csv"), calm_hindcast()).unwrap();
    std::fs::write(d.join("r.csv"), RAO).unwrap();
    std::fs::write(d.join("r2.csv"), RAO).unwrap();
    std::fs::write(
        d.join("s.ron"),
        study_with(
            "operability: (hindcast: \"h.csv\", rao: \"r.csv\", spot_check_connections: 0),",
        ),
    )
    .unwrap();
    for (args, site, rao) in [
        (&["--hindcast", "h2.csv"][..], "h2.csv", "r.csv"),
        (&["--hindcast", "h.csv"][..], "h.csv", "r.csv"),
        (&["--rao", "r2.csv"][..], "h.csv", "r2.csv"),
        (
            &["--rao", "r.csv", "--hindcast", "h2.csv"][..],
            "h2.csv",
            "r.csv",
        ),
        (&["--scatter", "sc.csv"][..], "sc.csv", "r.csv"),
    ] {
        std::fs::write(d.join("sc.csv"), "hs_m,tp_s,probability\n0.25,6.5,1\n").unwrap();
        let mut a = vec!["operability", "s.ron", "--json"];
        a.extend_from_slice(args);
        let (code, out, err) = stickslip_in(&a, &d);
        assert_eq!(code, 0, "{args:?}: {err}");
        assert!(!err.contains("None"), "{args:?}: {err}");
        let v = json(&out);
        assert_eq!(v["site"]["file"].as_str(), Some(site), "{args:?}");
        assert_eq!(v["rao"]["file"].as_str(), Some(rao), "{args:?}");
    }
    std::fs::remove_dir_all(&d).unwrap();
}

/// The embedded pump catalogue with its pump renamed and its rated speed lowered, so that a
/// command that sizes with it shows the name.
fn own_pumps() -> String {
    let text = stickslip::input::catalog::PUMPS_RON;
    let name = "name: \"NOV 12-P-160\"";
    assert!(text.contains(name), "test setup: the pump's name");
    text.replacen(name, "name: \"Shetland 7500\"", 1)
}

fn pdm(concepts: &Value) -> &Value {
    concepts["concepts"]
        .as_array()
        .and_then(|a| a.iter().find(|c| c["name"] == "PDM tool"))
        .unwrap_or_else(|| panic!("no PDM tool in {concepts}"))
}

/// The model's own numbers (`detail`) of the built-in concept `kind` (`pdm_tool`,
/// `swivel_sub`, `rotating_irn`) in a `concepts` JSON.
fn detail<'a>(concepts: &'a Value, kind: &str) -> &'a Value {
    concepts["concepts"]
        .as_array()
        .and_then(|a| a.iter().find(|c| c["detail"]["kind"] == kind))
        .map(|c| &c["detail"])
        .unwrap_or_else(|| panic!("no {kind} in {concepts}"))
}

#[test]
fn the_study_s_own_catalogues_reach_every_command() {
    let d = scratch("own-catalogues");
    std::fs::write(d.join("pumps.ron"), own_pumps()).unwrap();
    std::fs::write(
        d.join("s.ron"),
        study_with("scoring: (samples: 0),").replacen(
            "pumps_available: 3,",
            "pumps_available: 3, pump_catalog: \"pumps.ron\",",
            1,
        ),
    )
    .unwrap();
    // concepts: the sizing uses the user's pump
    let (code, out, err) = stickslip_in(&["concepts", "s.ron", "--json"], &d);
    assert_eq!(code, 0, "{err}");
    let c = json(&out);
    assert_eq!(
        detail(&c, "pdm_tool")["sizing"]["pump"].as_str(),
        Some("Shetland 7500"),
        "{}",
        detail(&c, "pdm_tool")["sizing"]
    );
    let pdm_margins = pdm(&c)["checks"].clone();
    // pump-size
    let (code, out, err) = stickslip_in(&["pump-size", "s.ron", "--json"], &d);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("Shetland 7500"), "{out}");
    // sensitivity: its base case is the concepts command's, check for check
    let (code, out, err) = stickslip_in(&["sensitivity", "s.ron", "--json"], &d);
    assert_eq!(code, 0, "{err}");
    let s = json(&out);
    let base = s["base"]["concepts"]
        .as_array()
        .and_then(|a| a.iter().find(|c| c["name"] == "PDM tool"))
        .cloned()
        .unwrap_or_else(|| panic!("{out}"));
    let margins: Vec<Value> = pdm_margins
        .as_array()
        .unwrap()
        .iter()
        .map(|k| k["margin"].clone())
        .collect();
    let base_margins: Vec<Value> = base["margins"]
        .as_array()
        .unwrap()
        .iter()
        .map(|k| k["margin"].clone())
        .collect();
    assert_eq!(margins, base_margins);
    // a missing catalogue is an error naming the field, for a command that sizes
    std::fs::remove_file(d.join("pumps.ron")).unwrap();
    let (code, _, err) = stickslip_in(&["operability", "s.ron"], &d);
    assert_eq!(code, 1);
    assert!(
        err.contains("concepts.pdm_tool.pump_catalog") && err.contains("pumps.ron"),
        "{err}"
    );
    // and no error for one that does not size (`mechanics` reads only what it needs), nor
    // for the subjective scoring; scoring the derived criteria sizes the PDM tool
    let (code, _, err) = stickslip_in(&["mechanics", "s.ron"], &d);
    assert_eq!(code, 0, "{err}");
    let (code, _, err) = stickslip_in(&["score", "s.ron", "--samples", "0"], &d);
    assert_eq!(code, 0, "{err}");
    let (code, _, err) = stickslip_in(&["score", "s.ron", "--samples", "0", "--derived"], &d);
    assert_eq!(code, 1);
    assert!(err.contains("pumps.ron"), "{err}");
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn the_report_takes_the_catalogue_flags_and_a_weights_file() {
    // `report --pump-catalog` and `report --weights FILE`, as `concepts` and `score` take them
    let d = scratch("report-flags");
    std::fs::write(d.join("pumps.ron"), own_pumps()).unwrap();
    std::fs::write(
        d.join("w.ron"),
        "Weights(weights: {\"Cost\": 3, \"Safety\": 2})",
    )
    .unwrap();
    let (code, out, err) = stickslip_in(
        &["score", "--weights", "w.ron", "--json", "--samples", "0"],
        &d,
    );
    assert_eq!(code, 0, "{err}");
    let score = json(&out);
    let (code, _, err) = stickslip_in(
        &[
            "report",
            "--pump-catalog",
            "pumps.ron",
            "--weights",
            "w.ron",
            "--format",
            "html",
            "--out",
            "r",
            "--quiet",
        ],
        &d,
    );
    assert_eq!(code, 0, "{err}");
    let r = json(&std::fs::read_to_string(d.join("r/study.json")).unwrap());
    assert_eq!(
        detail(&r["concepts"], "pdm_tool")["sizing"]["pump"].as_str(),
        Some("Shetland 7500")
    );
    // the inputs chapter names the catalogue used, and the embedded ones where none is given
    let page = std::fs::read_to_string(d.join("r/report.html")).unwrap();
    let rig = page
        .split("PDM motors:")
        .nth(1)
        .unwrap_or_else(|| panic!("no rig's files paragraph"));
    let rig = rig.split("</p>").next().unwrap_or_default();
    assert!(
        rig.contains("Mud pumps:") && rig.contains("pumps.ron (the study"),
        "{rig}"
    );
    assert!(rig.contains("the embedded Navi-Drill catalogue"), "{rig}");
    // the weighted scores are the score command's with the same file
    let page: Vec<f64> = r["scoring"]["scores"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(Value::as_f64)
        .collect();
    let cli: Vec<f64> = score["scores"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(Value::as_f64)
        .collect();
    assert_eq!(page.len(), 3);
    for (a, b) in page.iter().zip(&cli) {
        assert!((a - b).abs() < 1e-12, "{page:?} against {cli:?}");
    }
    // Cost at 3 and Safety at 2 of 14 criteria (the rest 1): Cost's normalised weight is
    // 3 / (3 + 2 + 12) = 3/17
    let cost = r["scoring"]["criteria"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["name"] == "Cost")
        .unwrap()
        .clone();
    assert!(
        (cost["normalised_weight"].as_f64().unwrap() - 3.0 / 17.0).abs() < 1e-12,
        "{cost}"
    );
    std::fs::remove_dir_all(&d).unwrap();
}

/// The thesis's well with its pressure window given as gradients, 1.1 and 1.6 sg.
fn gradient_study() -> String {
    study_with(
        "hydraulics: (pore_pressure: \"1.1 sg\", fracture_pressure: \"1.6 sg\"), operability: (spot_check_connections: 0),",
    )
}

#[test]
fn a_shallower_bit_keeps_the_window_s_gradients() {
    // With pore and fracture pressure given as gradients, a bit at 80 % of TD has the same
    // equivalent mud weights, so the sensitivity's low bit depth is what `operability` says
    // with the bit there. Before, the pressures stayed those of TD's TVD: at the shallower
    // bit the mud fell below the pore pressure and nothing was operable.
    let d = scratch("shallow-gradients");
    std::fs::write(d.join("s.ron"), gradient_study()).unwrap();
    let (code, out, err) = stickslip_in(&["sensitivity", "s.ron", "--json"], &d);
    assert_eq!(code, 0, "{err}");
    let s = json(&out);
    let depth = s["inputs"]
        .as_array()
        .unwrap()
        .iter()
        .find(|i| i["name"] == "bit_depth")
        .unwrap()
        .clone();
    let low = depth["low"].as_f64().unwrap();
    // 80 % of 18,000 ft
    assert!((low - 0.8 * 5486.4).abs() < 1e-6, "{depth}");
    let case = s["outputs"]
        .as_array()
        .unwrap()
        .iter()
        .find(|o| o["input"] == "bit_depth")
        .unwrap()["low"]
        .clone();
    let (code, out, err) = stickslip_in(
        &[
            "operability",
            "s.ron",
            "--json",
            "--set",
            &format!("well.total_depth=\"{low} m\""),
        ],
        &d,
    );
    assert_eq!(code, 0, "{err}");
    let op = json(&out);
    for c in op["concepts"].as_array().unwrap() {
        let name = c["name"].as_str().unwrap();
        let there = case["concepts"]
            .as_array()
            .unwrap()
            .iter()
            .find(|k| k["name"] == name)
            .unwrap()["operability"]
            .as_f64()
            .unwrap();
        let direct = c["operability"].as_f64().unwrap();
        assert!(
            (there - direct).abs() < 1e-9,
            "{name}: sensitivity {there} against operability {direct}"
        );
        assert!(direct > 0.5, "{name}: {direct}");
    }
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn the_default_bit_depths_stay_where_the_study_can_go() {
    // A hole list that ends at TD: a deeper bit is a well the study does not describe, and
    // `--set well.total_depth` refuses it, so the default high end is TD, not 110 % of it.
    let d = scratch("depth-in-hole");
    std::fs::write(
        d.join("s.ron"),
        study_with("hydraulics: (hole: [(to: \"18000 ft\", diameter: \"8.5 in\")]),"),
    )
    .unwrap();
    let (code, _, err) = stickslip_in(
        &[
            "mechanics",
            "s.ron",
            "--set",
            "well.total_depth=\"19800 ft\"",
        ],
        &d,
    );
    assert_eq!(code, 1, "the longer bit is refused by --set: {err}");
    let (code, out, err) = stickslip_in(&["sensitivity", "s.ron", "--json"], &d);
    assert_eq!(code, 0, "{err}");
    let s = json(&out);
    let depth = s["inputs"]
        .as_array()
        .unwrap()
        .iter()
        .find(|i| i["name"] == "bit_depth")
        .unwrap()
        .clone();
    assert!(depth["high"].as_f64().unwrap() <= 5486.4 + 1e-6, "{depth}");
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn the_top_of_the_bha_on_a_tapered_string() {
    // 5 7/8 in drill pipe over 5 in drill pipe over the collars: the BHA is the collars.
    let d = scratch("tapered");
    let string = "string=[(name: \"DC\", length: \"300 ft\", od: \"7 in\", id: \"2.25 in\", weight: \"174.11 kg/m\", contact_od: \"7 in\"), (name: \"DP 5\", length: \"6000 ft\", od: \"5 in\", id: \"4.276 in\", weight: \"29 kg/m\", contact_od: \"6.625 in\"), (name: \"DP\", length: \"rest\", od: \"5.875 in\", id: \"5.045 in\", weight: \"36 kg/m\", contact_od: \"7 in\")]";
    let (code, out, err) = stickslip_in(&["mechanics", "--json", "--set", string], &d);
    assert_eq!(code, 0, "{err}");
    let m = json(&out);
    let td = 18000.0 * 0.3048;
    let top_of_dc = td - 300.0 * 0.3048;
    assert!(
        (m["top_of_bha_md_m"].as_f64().unwrap() - top_of_dc).abs() < 1e-6,
        "{}",
        m["top_of_bha_md_m"]
    );
    let points = m["key_points"].as_array().unwrap();
    let bha: Vec<&Value> = points
        .iter()
        .filter(|p| p["label"]["kind"] == "top_of_bha")
        .collect();
    assert_eq!(bha.len(), 1, "{points:?}");
    assert!((bha[0]["md_m"].as_f64().unwrap() - top_of_dc).abs() < 0.5);
    assert!(points
        .iter()
        .any(|p| p["label"]["kind"] == "top_of" && p["label"]["section"] == "DP 5"));
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn a_calm_site_needs_no_rotation_and_says_so() {
    // every sea state calm: no rotation already connects in all of them, so no sentence
    // about a tool turning at 0 rpm
    let d = scratch("calm");
    std::fs::write(d.join("sc.csv"), "hs_m,tp_s,probability\n0.25,6.5,1\n").unwrap();
    std::fs::write(
        d.join("s.ron"),
        study_with("operability: (spot_check_connections: 0),"),
    )
    .unwrap();
    let (code, out, err) = stickslip_in(&["operability", "s.ron", "--scatter", "sc.csv"], &d);
    assert_eq!(code, 0, "{err}");
    assert!(!out.contains("at 0 rpm"), "{out}");
    assert!(
        out.contains("Without rotation the string already connects"),
        "{out}"
    );
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn a_mud_too_heavy_is_too_high_not_negative() {
    let d = scratch("heavy-mud");
    std::fs::write(
        d.join("s.ron"),
        THESIS_STUDY.replacen("buoyancy_factor: 0.82,", "mud_density: \"14.5 sg\",", 1),
    )
    .unwrap();
    let (code, _, err) = stickslip_in(&["mechanics", "s.ron"], &d);
    assert_eq!(code, 1);
    assert!(!err.contains("not negative"), "{err}");
    // 14.5 sg is 121.0 ppg, above the 40 ppg end
    assert!(
        err.contains("too high") && err.contains("121.0 ppg"),
        "{err}"
    );
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn pump_size_says_which_checks_are_per_pump_and_what_min_margin_leaves_out() {
    let d = scratch("per-pump");
    // a requirement the search can meet, so that it ranks configurations
    let (code, out, err) = stickslip_in(
        &[
            "pump-size",
            "--set",
            "concepts.required_torque=\"15000 N*m\"",
            "--set",
            "concepts.required_rpm=\"20 rpm\"",
        ],
        &d,
    );
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("pump speed (per pump)"), "{out}");
    assert!(out.contains("pump input power (per pump)"), "{out}");
    assert!(out.contains("leaves out the pump flow"), "{out}");
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn operability_prints_the_monthly_shares_as_a_table() {
    // January all calm, February all rough (6.5 m, far above any x_crit of the base case):
    // no rotation connects in all of January and none of February
    let d = scratch("monthly");
    let mut h = String::from("time,hs_m,tp_s\n");
    for day in 0..4 {
        for hour in 0..24 {
            let (month, dd) = if day < 2 { (1, 30 + day) } else { (2, day - 1) };
            let hs = if month == 1 { 0.3 } else { 6.5 };
            h.push_str(&format!(
                "2001-{month:02}-{dd:02}T{hour:02}:00Z,{hs},11.0\n"
            ));
        }
    }
    std::fs::write(d.join("h.csv"), h).unwrap();
    std::fs::write(
        d.join("s.ron"),
        study_with("operability: (hindcast: \"h.csv\", spot_check_connections: 0),"),
    )
    .unwrap();
    let (code, out, err) = stickslip_in(&["operability", "s.ron"], &d);
    assert_eq!(code, 0, "{err}");
    let at = out
        .find("Operability by month")
        .unwrap_or_else(|| panic!("no monthly table: {out}"));
    let table: Vec<&str> = out[at..].lines().collect();
    let row = |m: &str| {
        table
            .iter()
            .find(|l| l.trim_start().starts_with(m))
            .unwrap_or_else(|| panic!("no {m} row: {table:?}"))
            .to_string()
    };
    let jan = row("Jan");
    let feb = row("Feb");
    // the second column is no rotation
    let second = |l: &str| l.split_whitespace().nth(1).unwrap().to_string();
    assert_eq!(second(&jan), "100.0", "{jan}");
    assert_eq!(second(&feb), "0.0", "{feb}");
    assert!(
        table[1].contains("no rotation") && table[1].contains("PDM tool"),
        "{table:?}"
    );
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn a_command_reads_only_the_files_it_needs() {
    // a bad hindcast header, RAO and criteria file stop the commands that use them, and
    // not `mechanics`, `profile` or `vibration`
    let d = scratch("reads-only");
    std::fs::write(d.join("h.csv"), "when;wave;period\n2001;1;7\n").unwrap();
    std::fs::write(d.join("r.csv"), "nothing\n").unwrap();
    std::fs::write(d.join("c.ron"), "Criteria(").unwrap();
    std::fs::write(
        d.join("s.ron"),
        study_with(
            "operability: (hindcast: \"h.csv\", rao: \"r.csv\"), scoring: (criteria: \"c.ron\"),",
        ),
    )
    .unwrap();
    for args in [
        &["mechanics", "s.ron"][..],
        &["profile", "s.ron", "--every", "1000 m"][..],
        &["vibration", "s.ron"][..],
        &["concepts", "s.ron"][..],
    ] {
        let (code, _, err) = stickslip_in(args, &d);
        assert_eq!(code, 0, "{args:?}: {err}");
    }
    let (code, _, err) = stickslip_in(&["operability", "s.ron"], &d);
    assert_eq!(code, 1);
    assert!(err.contains("operability.hindcast"), "{err}");
    // the simulator's irregular sea reads the RAO, and only that
    let (code, _, err) = stickslip_in(
        &[
            "simulate",
            "s.ron",
            "--sea",
            "jonswap",
            "--duration",
            "20 s",
        ],
        &d,
    );
    assert_eq!(code, 1);
    assert!(
        err.contains("`operability.rao`") && !err.contains("`operability.hindcast`"),
        "{err}"
    );
    std::fs::remove_dir_all(&d).unwrap();
}

/// Every number of two checked studies as JSON, equal to a part in 10¹² (the defaults are
/// constants in code and text in the file, so the last bit may differ), the hydraulics'
/// record of which fields took their defaults left out.
fn same_study(a: &Value, b: &Value, path: &str) {
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => {
            let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
            assert!(
                (x - y).abs() <= 1e-12 * x.abs().max(y.abs()),
                "{path}: {x} against {y}"
            );
        }
        (Value::Object(x), Value::Object(y)) => {
            let keys: Vec<&String> = x.keys().collect();
            assert_eq!(keys, y.keys().collect::<Vec<_>>(), "{path}");
            for k in keys {
                if path == ".hydraulics" && k == "defaults" {
                    continue;
                }
                same_study(&x[k], &y[k], &format!("{path}.{k}"));
            }
        }
        (Value::Array(x), Value::Array(y)) => {
            assert_eq!(x.len(), y.len(), "{path}");
            for (i, (p, q)) in x.iter().zip(y).enumerate() {
                same_study(p, q, &format!("{path}.{i}"));
            }
        }
        _ => assert_eq!(a, b, "{path}"),
    }
}

#[test]
fn init_full_writes_every_default_and_loads_to_the_same_study() {
    let d = scratch("init-full");
    let (code, out, err) = stickslip_in(&["init", "--full", "w"], &d);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("study.ron"), "{out}");
    let full = std::fs::read_to_string(d.join("w/study.ron")).unwrap();
    for section in [
        "concepts: (",
        "hydraulics: (",
        "operability: (",
        "scoring: (",
        "simulation: (",
        "sensitivity: (",
    ] {
        assert!(full.contains(section), "{section} missing:\n{full}");
    }
    // each field with its unit, plausible range and source
    let stand = full
        .lines()
        .find(|l| l.trim_start().starts_with("stand_length:"))
        .unwrap();
    assert!(stand.contains("\"93 ft\""), "{stand}");
    assert!(
        stand.contains("in m") && stand.contains("plausible 9 to 40 m"),
        "{stand}"
    );
    // the full file and the base case without its optional sections are one study
    let load = |text: &str| {
        let l = stickslip::input::load_text(text, "x.ron", Some(d.join("w")), &[])
            .unwrap_or_else(|e| panic!("{e}\n{text}"));
        serde_json::to_value(&l.study).unwrap()
    };
    let base = THESIS_STUDY;
    let cut = base.find("    // The tool concepts").unwrap();
    let vib = base.find("    // Torsional vibration").unwrap();
    let minimal = format!("{}{}", &base[..cut], &base[vib..]);
    same_study(&load(&full), &load(&minimal), "");
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn reference_prints_one_field() {
    let d = scratch("reference-field");
    let (code, out, err) = stickslip_in(&["reference", "plastic_viscosity"], &d);
    assert_eq!(code, 0, "{err}");
    assert!(out.starts_with("hydraulics.plastic_viscosity\n"), "{out}");
    for needle in [
        "unit:       cP",
        "default:    \"30 cP\"",
        "hard range: [0, 1000] cP",
        "plausible:  5 to 80 cP",
        "Rigzone",
    ] {
        assert!(out.contains(needle), "`{needle}` not in {out}");
    }
    // a field that is required has no default
    let (code, out, _) = stickslip_in(&["reference", "friction"], &d);
    assert_eq!(code, 0);
    assert!(out.contains("none: the study must give it"), "{out}");
    // a mistyped field: the nearest, exit 1
    let (code, _, err) = stickslip_in(&["reference", "plastic_visc"], &d);
    assert_eq!(code, 1);
    assert!(err.contains("hydraulics.plastic_viscosity"), "{err}");
    // the table shows the defaults
    let (code, out, _) = stickslip_in(&["reference"], &d);
    assert_eq!(code, 0);
    assert!(
        out.contains("| `concepts.connection.stand_length` | m | `\"93 ft\"` |"),
        "{out}"
    );
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn a_swivel_sub_is_rated_at_the_make_up_torque_of_its_section() {
    // A tapered string: 5 in NC50 drill pipe (make-up torque 30,000 ft·lbf) below 5 7/8 in
    // (46,000 ft·lbf). The slip interval reaches down into the 5 in pipe, so its swivel
    // subs sit in NC50 connections: the locked sub is rated at 30,000 ft·lbf = 40,674.5 N·m,
    // not at the top section's torque.
    let d = scratch("swivel-mut");
    let string = "string=[(name: \"DC\", length: \"300 ft\", od: \"7 in\", id: \"2.25 in\", weight: \"174.11 kg/m\", contact_od: \"7 in\"), (name: \"DP 5\", length: \"12000 ft\", od: \"5 in\", id: \"4.276 in\", weight: \"29 kg/m\", contact_od: \"6.625 in\", make_up_torque: \"30000 ft*lbf\"), (name: \"DP\", length: \"rest\", od: \"5.875 in\", id: \"5.045 in\", weight: \"36 kg/m\", contact_od: \"7 in\", make_up_torque: \"46000 ft*lbf\")]";
    let no_sweeps = "sweeps=(lengths: [], waves: [])";
    let (code, out, err) = stickslip_in(
        &["concepts", "--json", "--set", string, "--set", no_sweeps],
        &d,
    );
    assert_eq!(code, 0, "{err}");
    let c = json(&out);
    let rating = detail(&c, "swivel_sub")["locked_torque_rating_nm"]
        .as_f64()
        .unwrap();
    let nc50 = 30_000.0 * 0.3048 * 0.453_592_37 * 9.806_65;
    assert!((rating - nc50).abs() < 1e-6, "{rating} against {nc50}");
    // a rating the study gives is kept
    let (code, out, err) = stickslip_in(
        &[
            "concepts",
            "--json",
            "--set",
            string,
            "--set",
            no_sweeps,
            "--set",
            "concepts.swivel_sub.locked_torque_rating=\"60 kN*m\"",
        ],
        &d,
    );
    assert_eq!(code, 0, "{err}");
    assert_eq!(
        detail(&json(&out), "swivel_sub")["locked_torque_rating_nm"].as_f64(),
        Some(60e3)
    );
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn a_longer_string_has_less_torque_margin_on_the_same_tool() {
    // The sensitivity asks what the answer depends on for the tool as designed: the PDM tool
    // sized for the study keeps its stack when the bit moves. A longer string needs more
    // torque at the install depth, so the margin falls. Re-sizing the tool per case made it
    // rise (a slower speed requirement at a longer string allowed a higher gear).
    let d = scratch("longer-string");
    std::fs::write(
        d.join("s.ron"),
        study_with("sensitivity: (bit_depth: (\"4400 m\", \"5720 m\")), operability: (spot_check_connections: 0),"),
    )
    .unwrap();
    let (code, out, err) = stickslip_in(&["sensitivity", "s.ron", "--json"], &d);
    assert_eq!(code, 0, "{err}");
    let s = json(&out);
    let margin = |o: &Value| -> f64 {
        o["concepts"]
            .as_array()
            .unwrap()
            .iter()
            .find(|c| c["name"] == "PDM tool")
            .unwrap()["margins"]
            .as_array()
            .unwrap()
            .iter()
            .find(|m| m["kind"] == "output_torque")
            .unwrap()["margin"]
            .as_f64()
            .unwrap()
    };
    let case = s["outputs"]
        .as_array()
        .unwrap()
        .iter()
        .find(|o| o["input"] == "bit_depth")
        .unwrap()
        .clone();
    let (low, base, high) = (
        margin(&case["low"]),
        margin(&s["base"]),
        margin(&case["high"]),
    );
    assert!(low > base && base > high, "{low} {base} {high}");
    // by hand: the base stack's torque over the torque at the install depth with the bit at
    // 5720 m, both from `concepts`
    let (code, out, err) = stickslip_in(&["concepts", "s.ron", "--json"], &d);
    assert_eq!(code, 0, "{err}");
    let capacity = detail(&json(&out), "pdm_tool")["sizing"]["output_torque_nm"]
        .as_f64()
        .unwrap();
    let (code, out, err) = stickslip_in(
        &[
            "concepts",
            "s.ron",
            "--json",
            "--set",
            "well.total_depth=\"5720 m\"",
        ],
        &d,
    );
    assert_eq!(code, 0, "{err}");
    let torque = json(&out)["requirements"]["torque_at_install_depth_nm"]
        .as_f64()
        .unwrap();
    assert!(
        (high - (capacity / torque - 1.0)).abs() < 1e-9,
        "{high} against {capacity} / {torque} − 1"
    );
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn the_report_shows_a_hindcast_s_months_as_a_table() {
    // January calm (Hs 0.4 m, Tp 6 s: a rig heave of centimetres, far below x_crit), February
    // rough (Hs 9 m, Tp 13 s: metres of heave, far above it): without rotation January is
    // operable throughout and February never
    let d = scratch("report-months");
    let mut h = String::from("time,hs_m,tp_s\n");
    for (month, hs, tp) in [(1, 0.4, 6.0), (2, 9.0, 13.0)] {
        for hour in 0..48 {
            h.push_str(&format!(
                "2001-{month:02}-{:02}T{:02}:00Z,{hs},{tp}\n",
                1 + hour / 24,
                hour % 24
            ));
        }
    }
    std::fs::write(d.join("h.csv"), h).unwrap();
    std::fs::write(
        d.join("s.ron"),
        study_with("operability: (hindcast: \"h.csv\", spot_check_connections: 0),"),
    )
    .unwrap();
    let (code, _, err) = stickslip_in(
        &[
            "report", "s.ron", "--format", "html", "--out", "r", "--quiet",
        ],
        &d,
    );
    assert_eq!(code, 0, "{err}");
    let page = std::fs::read_to_string(d.join("r/report.html")).unwrap();
    let start = page
        .find("id=\"operability-monthly\"")
        .unwrap_or_else(|| panic!("no monthly table in the report"));
    let end = start + page[start..].find("</table>").unwrap();
    // the table's cells as text, in order
    let mut cells = Vec::new();
    for part in page[start..end].split("<td").skip(1) {
        let text = part.split_once('>').map_or("", |x| x.1);
        let text = text.split("</td>").next().unwrap_or_default();
        cells.push(text.trim().to_string());
    }
    let row = |month: &str| {
        let i = cells
            .iter()
            .position(|c| c == month)
            .unwrap_or_else(|| panic!("no row {month} in {cells:?}"));
        cells[i + 1].clone()
    };
    assert_eq!(row("Jan"), "100", "{cells:?}");
    assert_eq!(row("Feb"), "0", "{cells:?}");
    // a site without months (the default scatter diagram) has no such table
    let (code, _, err) = stickslip_in(
        &["report", "--format", "html", "--out", "r0", "--quiet"],
        &d,
    );
    assert_eq!(code, 0, "{err}");
    let page = std::fs::read_to_string(d.join("r0/report.html")).unwrap();
    assert!(!page.contains("operability-monthly"));
}
