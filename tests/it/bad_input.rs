//! Every user-facing input path given bad input, class by class: a message naming what the
//! user wrote (the field or flag, the value as written) and what was expected; exit code 1;
//! nothing written on disk. Values that are legal but outside their plausible range are
//! warnings on stderr, and the command still answers.
//!
//! The cases are one table ([`CASES`], plus the survey CSV's in `survey.rs`), so that
//! [`coverage_of_every_input_path_and_class`] can count the (path, class) pairs covered.

use std::collections::BTreeSet;
use std::path::Path;

use crate::util::{scratch, stickslip_in};

use crate::util::THESIS_BASE as DEFAULT_STUDY;
use stickslip::input::site::{parse_hindcast, parse_rao, parse_scatter};

/// What kind of mistake.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Class {
    /// not the file's syntax (RON, CSV, a flag's format)
    Malformed,
    /// a field, column, criterion, catalogue entry or flag that does not exist
    UnknownField,
    /// a unit of the wrong kind, an unknown unit, or none where one is needed
    WrongUnit,
    /// zero or negative where only positive values make sense
    ZeroOrNegative,
    /// NaN or infinity
    NotFinite,
    /// outside the hard range of the physical envelope: an error
    HardRange,
    /// outside the plausible range: a warning, and an answer
    Plausible,
    /// values that are fine alone but impossible together (geometry, orders, counts)
    Impossible,
    /// a file that is not there
    Unreadable,
}

const CLASSES: [Class; 9] = [
    Class::Malformed,
    Class::UnknownField,
    Class::WrongUnit,
    Class::ZeroOrNegative,
    Class::NotFinite,
    Class::HardRange,
    Class::Plausible,
    Class::Impossible,
    Class::Unreadable,
];

/// Which way in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Input {
    /// a study file (RON)
    Study,
    /// `--set PATH=VALUE`
    Set,
    /// `--motor-catalog FILE`
    MotorCatalogue,
    /// `--pump-catalog FILE`
    PumpCatalogue,
    /// `score --criteria FILE` (and a study's `scoring.criteria`)
    Criteria,
    /// `score --weights FILE`
    Weights,
    /// a survey CSV named by `well: Survey(file: …)`
    Survey,
    /// a WITSML trajectory named by `well: Witsml(file: …)`
    Witsml,
    /// `input::site::parse_scatter`, and a study's `operability: (scatter: …)`
    Scatter,
    /// `input::site::parse_hindcast`, and a study's `operability: (hindcast: …)`
    Hindcast,
    /// `input::site::parse_rao`, and a study's `operability: (rao: …)`
    Rao,
    /// every other flag with a value
    Flag,
    /// a concept defined from data (`concepts.custom`), its scores included
    CustomConcept,
}

const INPUTS: [Input; 13] = [
    Input::Study,
    Input::Set,
    Input::MotorCatalogue,
    Input::PumpCatalogue,
    Input::Criteria,
    Input::Weights,
    Input::Survey,
    Input::Witsml,
    Input::Scatter,
    Input::Hindcast,
    Input::Rao,
    Input::Flag,
    Input::CustomConcept,
];

/// A site-file reader.
#[derive(Clone, Copy, Debug)]
enum Reader {
    Scatter,
    Hindcast,
    Rao,
}

/// How a case is run.
enum How {
    /// the default study with the first `from` replaced by `to`, written to `s.ron`, read by
    /// `profile s.ron --csv out/p.csv`; one error expected (or one warning for
    /// [`Class::Plausible`])
    Study(&'static str, &'static str),
    /// the files (name, text) written into a fresh folder, then the command line
    Cli(fn() -> Vec<(&'static str, String)>, &'static [&'static str]),
    /// a site reader on the text: an error at (line, column, field, value), or for
    /// [`Class::Plausible`] a value with a warning
    Site(
        Reader,
        &'static str,
        (usize, usize, &'static str, &'static str),
    ),
}

struct Case {
    input: Input,
    class: Class,
    name: &'static str,
    how: How,
    /// all of these in the message (the error's expectation for site readers)
    needles: &'static [&'static str],
}

const fn case(
    input: Input,
    class: Class,
    name: &'static str,
    how: How,
    needles: &'static [&'static str],
) -> Case {
    Case {
        input,
        class,
        name,
        how,
        needles,
    }
}

fn none() -> Vec<(&'static str, String)> {
    Vec::new()
}

fn motors(from: &str, to: &str) -> Vec<(&'static str, String)> {
    let text = include_str!("../../concepts/catalog/motors.ron");
    assert!(
        text.contains(from),
        "test setup: `{from}` not in motors.ron"
    );
    vec![("m.ron", text.replacen(from, to, 1))]
}

fn pumps(from: &str, to: &str) -> Vec<(&'static str, String)> {
    let text = include_str!("../../concepts/catalog/pumps.ron");
    assert!(text.contains(from), "test setup: `{from}` not in pumps.ron");
    vec![("p.ron", text.replacen(from, to, 1))]
}

/// The worked example of a custom concept (`concepts/rotating-slips.ron`) with the first
/// `from` replaced by `to`, as `s.ron`.
fn slips(from: &str, to: &str) -> Vec<(&'static str, String)> {
    let text = stickslip::input::ROTATING_SLIPS_STUDY;
    assert!(
        text.contains(from),
        "test setup: `{from}` not in rotating-slips.ron"
    );
    vec![("s.ron", text.replacen(from, to, 1))]
}

fn criteria(from: &str, to: &str) -> Vec<(&'static str, String)> {
    let text = stickslip::input::scoring::DEFAULT_CRITERIA;
    assert!(
        text.contains(from),
        "test setup: `{from}` not in criteria.ron"
    );
    vec![("c.ron", text.replacen(from, to, 1))]
}

/// The default study with `operability: (FIELD: "f.csv", spot_check_connections: 0)` and
/// `f.csv` holding `csv`.
fn site_study(field: &str, csv: &str) -> Vec<(&'static str, String)> {
    let anchor = "    restore_fraction: 0.666667,";
    assert!(
        DEFAULT_STUDY.contains(anchor),
        "test setup: restore_fraction line"
    );
    let study = DEFAULT_STUDY.replacen(
        anchor,
        &format!("    operability: ({field}: \"f.csv\", spot_check_connections: 0),\n{anchor}"),
        1,
    );
    vec![("s.ron", study), ("f.csv", csv.to_string())]
}

/// The default study with `well: Witsml(file: "t.xml")` and `t.xml` holding a trajectory of
/// the stations `(md m, incl deg, azi deg)` given as text, one of them replaced by `bad`.
fn witsml(stations: &[(&str, &str, &str)]) -> Vec<(&'static str, String)> {
    let well = "well: JShape(kick_off: \"1000 m\", build_rate: \"2 deg/30 m\", sail_angle: \"80 deg\", total_depth: \"18000 ft\")";
    assert!(DEFAULT_STUDY.contains(well), "test setup: the J-shape line");
    let study = DEFAULT_STUDY.replacen(well, "well: Witsml(file: \"t.xml\")", 1);
    let mut xml = String::from(
        "<trajectorys xmlns=\"http://www.witsml.org/schemas/1series\" version=\"1.4.1.1\">\n<trajectory uid=\"t\">\n",
    );
    for (k, (md, inc, azi)) in stations.iter().enumerate() {
        xml.push_str(&format!(
            "<trajectoryStation uid=\"s{k}\"><md uom=\"m\">{md}</md><incl uom=\"dega\">{inc}</incl><azi uom=\"dega\">{azi}</azi></trajectoryStation>\n"
        ));
    }
    xml.push_str("</trajectory>\n</trajectorys>\n");
    vec![("s.ron", study), ("t.xml", xml)]
}

fn witsml_text(xml: &str) -> Vec<(&'static str, String)> {
    let mut files = witsml(&[]);
    files[1].1 = xml.to_string();
    files
}

fn weights(text: &str) -> Vec<(&'static str, String)> {
    vec![("w.ron", text.to_string())]
}

use Class::*;
use How::{Cli, Site, Study};
use Input as I;

const HEAVE: &str = "heave: (height: \"3 m\", period: \"12 s\")";
const WELL: &str = "well: JShape(kick_off: \"1000 m\", build_rate: \"2 deg/30 m\", sail_angle: \"80 deg\", total_depth: \"18000 ft\")";

const CASES: &[Case] = &[
    // ------------------------------------------------------------------ concepts.custom
    case(
        I::CustomConcept,
        Malformed,
        "custom-pattern",
        Cli(
            || slips("pattern: continuous,", "pattern: sideways,"),
            &["mechanics", "s.ron"],
        ),
        &["s.ron:", "sideways", "stop_restore"],
    ),
    case(
        I::CustomConcept,
        Malformed,
        "custom-missing-field",
        Cli(
            || slips("capex_usd: 1500000,", ""),
            &["mechanics", "s.ron"],
        ),
        &["s.ron:", "capex_usd"],
    ),
    case(
        I::CustomConcept,
        UnknownField,
        "custom-field",
        Cli(
            || slips("capex_usd: 1500000,", "capex_usd: 1500000, price: 3,"),
            &["mechanics", "s.ron"],
        ),
        &["price", "capex_usd"],
    ),
    case(
        I::CustomConcept,
        UnknownField,
        "custom-score-criterion",
        Cli(
            || slips("(\"Cost\", 6)", "(\"Price\", 6)"),
            &["score", "s.ron"],
        ),
        &["concepts.custom.0.scores.0", "Price", "criterion"],
    ),
    case(
        I::CustomConcept,
        WrongUnit,
        "custom-rpm-unit",
        Cli(
            || slips("max_rpm: \"300 rpm\"", "max_rpm: \"300 m\""),
            &["mechanics", "s.ron"],
        ),
        &["concepts.custom.0.max_rpm", "\"300 m\"", "length"],
    ),
    case(
        I::CustomConcept,
        ZeroOrNegative,
        "custom-zero-power",
        Cli(
            || slips("power: \"600 hp\"", "power: \"0 hp\""),
            &["mechanics", "s.ron"],
        ),
        &["concepts.custom.0.power", "\"0 hp\"", "greater than"],
    ),
    case(
        I::CustomConcept,
        ZeroOrNegative,
        "custom-negative-step",
        Cli(
            || slips("time: \"2.5 s\"", "time: \"-2.5 s\""),
            &["mechanics", "s.ron"],
        ),
        &["concepts.custom.0.sequence.0.time", "-2.5 s"],
    ),
    case(
        I::CustomConcept,
        NotFinite,
        "custom-nan-capex",
        Cli(
            || slips("capex_usd: 1500000,", "capex_usd: NaN,"),
            &["mechanics", "s.ron"],
        ),
        &["concepts.custom.0.capex_usd", "NaN"],
    ),
    case(
        I::CustomConcept,
        HardRange,
        "custom-reliability",
        Cli(
            || slips("reliability_per_connection: 0.9995,", "reliability_per_connection: 1.5,"),
            &["mechanics", "s.ron"],
        ),
        &["concepts.custom.0.reliability_per_connection", "1.5", "[0, 1]"],
    ),
    case(
        I::CustomConcept,
        Plausible,
        "custom-fast",
        Cli(
            || slips("max_rpm: \"300 rpm\"", "max_rpm: \"600 rpm\""),
            &["mechanics", "s.ron"],
        ),
        &["concepts.custom.0.max_rpm", "600 rpm", "unusual"],
    ),
    case(
        I::CustomConcept,
        Impossible,
        "custom-name-clash",
        Cli(
            || slips("name: \"Rotating slips\"", "name: \"pdm-tool\""),
            &["mechanics", "s.ron"],
        ),
        &["concepts.custom.0.name", "pdm-tool", "built-in concept \"PDM tool\""],
    ),
    case(
        I::CustomConcept,
        Impossible,
        "custom-score-missing",
        Cli(
            || slips("(\"Safety\", 4), ", ""),
            &["score", "s.ron"],
        ),
        &["concepts.custom.0.scores", "no score for \"Safety\"", "one per criterion"],
    ),
    case(
        I::CustomConcept,
        Impossible,
        "custom-depth-not-downhole",
        Cli(
            || slips("mass: \"2500 kg\",", "mass: \"2500 kg\", install_depth: \"100 m\","),
            &["mechanics", "s.ron"],
        ),
        &["concepts.custom.0.install_depth", "downhole"],
    ),
    // ------------------------------------------------------------------ study file
    case(
        I::Study,
        Malformed,
        "ron-syntax",
        Study("friction: 0.18,", "friction: 0.18,,"),
        &["s.ron:16:20", "friction: 0.18,,", "^"],
    ),
    case(
        I::Study,
        Malformed,
        "ron-type",
        Study("friction: 0.18,", "friction: \"low\","),
        &["s.ron:16:15", "friction", "^"],
    ),
    case(
        I::Study,
        UnknownField,
        "field",
        Study("friction: 0.18,", "friction: 0.18, frction: 0.2,"),
        &["frction", "expected"],
    ),
    case(
        I::Study,
        UnknownField,
        "section-field",
        Study(
            "contact_od: \"7 in\"),\n        (name: \"DP\"",
            "tjod: \"7 in\"),\n        (name: \"DP\"",
        ),
        &["tjod", "contact_od"],
    ),
    case(
        I::Study,
        WrongUnit,
        "no-unit",
        Study("length: \"300 ft\"", "length: \"300\""),
        &["string.0.length", "\"300\"", "no unit"],
    ),
    case(
        I::Study,
        WrongUnit,
        "unknown-unit",
        Study("length: \"300 ft\"", "length: \"300 furlong\""),
        &["string.0.length", "furlong", "unknown unit"],
    ),
    case(
        I::Study,
        WrongUnit,
        "unit-kind",
        Study("od: \"7 in\"", "od: \"7 kg\""),
        &["string.0.od", "\"7 kg\"", "mass", "length"],
    ),
    case(
        I::Study,
        ZeroOrNegative,
        "negative-length",
        Study("length: \"300 ft\"", "length: \"-300 ft\""),
        &["string.0.length", "-300 ft", "greater than zero"],
    ),
    case(
        I::Study,
        ZeroOrNegative,
        "zero-od",
        Study("od: \"7 in\"", "od: \"0 in\""),
        &["string.0.od", "\"0 in\"", "greater than zero"],
    ),
    case(
        I::Study,
        ZeroOrNegative,
        "zero-step",
        Study("step: \"1 m\"", "step: \"0 m\""),
        &["`step` = \"0 m\"", "greater than zero"],
    ),
    case(
        I::Study,
        ZeroOrNegative,
        "negative-td",
        Study("total_depth: \"18000 ft\"", "total_depth: \"-1 ft\""),
        &["well.total_depth", "-1 ft", "greater than zero"],
    ),
    case(
        I::Study,
        ZeroOrNegative,
        "negative-friction",
        Study("friction: 0.18", "friction: -0.1"),
        &["`friction` = -0.1", "[0, 1.5)"],
    ),
    case(
        I::Study,
        ZeroOrNegative,
        "zero-buoyancy",
        Study("buoyancy_factor: 0.82", "buoyancy_factor: 0.0"),
        &["`buoyancy_factor` = 0", "(0, 1]"],
    ),
    case(
        I::Study,
        NotFinite,
        "nan-id",
        Study("id: \"2.25 in\"", "id: \"NaN in\""),
        &["string.0.id", "NaN", "not finite"],
    ),
    case(
        I::Study,
        NotFinite,
        "nan-friction",
        Study("friction: 0.18", "friction: NaN"),
        &["`friction` = NaN"],
    ),
    case(
        I::Study,
        NotFinite,
        "inf-height",
        Study(HEAVE, "heave: (height: \"inf m\", period: \"12 s\")"),
        &["heave.height", "inf m", "not finite"],
    ),
    case(
        I::Study,
        HardRange,
        "friction-high",
        Study("friction: 0.18", "friction: 1.5"),
        &["`friction` = 1.5", "[0, 1.5)"],
    ),
    case(
        I::Study,
        HardRange,
        "buoyancy-high",
        Study("buoyancy_factor: 0.82", "buoyancy_factor: 1.2"),
        &["`buoyancy_factor` = 1.2", "(0, 1]"],
    ),
    case(
        I::Study,
        HardRange,
        "restore",
        Study("restore_fraction: 0.666667", "restore_fraction: 0"),
        &["`restore_fraction` = 0", "(0, 1]"],
    ),
    case(
        I::Study,
        HardRange,
        "heavy-mud",
        Study("buoyancy_factor: 0.82,", "mud_density: \"9 sg\","),
        &["mud_density", "9 sg", "[0, 40] ppg"],
    ),
    case(
        I::Study,
        HardRange,
        "zero-period",
        Study("period: \"12 s\"", "period: \"0 s\""),
        &["heave.period", "\"0 s\"", "[1, 40] s"],
    ),
    case(
        I::Study,
        HardRange,
        "huge-heave",
        Study(HEAVE, "heave: (height: \"1e9 m\", period: \"12 s\")"),
        &["heave.height", "1e9 m", "(0, 40] m"],
    ),
    case(
        I::Study,
        Plausible,
        "16-m-wave",
        Study(HEAVE, "heave: (height: \"16 m\", period: \"12 s\")"),
        &[
            "warning: s.ron:20:21: `heave.height` = \"16 m\"",
            "plausible range is 0.1 to 15 m",
        ],
    ),
    case(
        I::Study,
        Plausible,
        "slippery",
        Study("friction: 0.18", "friction: 0.05"),
        &["warning: s.ron:16:15: `friction` = 0.05", "0.1 to 0.5"],
    ),
    case(
        I::Study,
        Impossible,
        "id-ge-od",
        Study("id: \"2.25 in\"", "id: \"7 in\""),
        &["string.0.id", "\"7 in\"", "smaller than the outer diameter"],
    ),
    case(
        I::Study,
        Impossible,
        "build-does-not-fit",
        Study("total_depth: \"18000 ft\"", "total_depth: \"2000 m\""),
        &[
            "well.total_depth",
            "\"2000 m\"",
            "build does not fit",
            "2200.0 m",
        ],
    ),
    case(
        I::Study,
        Impossible,
        "string-too-long",
        Study("length: \"300 ft\"", "length: \"20000 ft\""),
        &["DP", "nothing is left"],
    ),
    case(
        I::Study,
        Impossible,
        "contact-od",
        Study(
            "contact_od: \"7 in\"),\n        (name: \"DP\"",
            "contact_od: \"6 in\"),\n        (name: \"DP\"",
        ),
        &[
            "string.0.contact_od",
            "\"6 in\"",
            "smaller than the body OD",
        ],
    ),
    case(
        I::Study,
        Impossible,
        "rest-not-last",
        Study("length: \"300 ft\"", "length: \"rest\""),
        &["string.0.length", "only the last"],
    ),
    case(
        I::Study,
        UnknownField,
        "field-nearest",
        Study(
            "    restore_fraction: 0.666667,",
            "    hydraulics: (plastic_visc: \"30 cP\"),\n    restore_fraction: 0.666667,",
        ),
        &[
            "`hydraulics` has no field `plastic_visc`",
            "did you mean `plastic_viscosity`?",
        ],
    ),
    case(
        I::Study,
        UnknownField,
        "option-nearest",
        Study("windows: Exact,", "windows: Exactly,"),
        &["`Exactly` is not an option", "did you mean `Exact`?"],
    ),
    case(
        I::Study,
        Malformed,
        "missing-section",
        Study(
            "    steel: (youngs_modulus: \"200 GPa\", shear_modulus: \"79.3 GPa\", density: \"7850 kg/m3\"),\n",
            "",
        ),
        &[
            "the study is missing `steel`",
            "after `string`",
            "steel: (youngs_modulus: ",
            "Study(",
        ],
    ),
    case(
        I::Study,
        WrongUnit,
        "bare-number",
        Study("buoyancy_factor: 0.82,", "mud_density: 1.45,"),
        &["mud_density", "write it with its unit, e.g. \"1.45 sg\""],
    ),
    case(
        I::Study,
        HardRange,
        "mud-too-heavy",
        Study("buoyancy_factor: 0.82,", "mud_density: \"14.5 sg\","),
        &["mud_density", "is too high (121.0 ppg)", "[0, 40] ppg"],
    ),
    case(
        I::Study,
        WrongUnit,
        "section-make-up-torque",
        Study("contact_od: \"7 in\"),\n        (name: \"DP\"", "contact_od: \"7 in\", make_up_torque: \"30000 ft\"),\n        (name: \"DP\""),
        &["string.0.make_up_torque", "\"30000 ft\"", "torque"],
    ),
    case(
        I::Study,
        Impossible,
        "simulation-rao",
        Study("    restore_fraction: 0.666667,", "    simulation: (rao: [(\"10 s\", 1.0)]),\n    restore_fraction: 0.666667,"),
        &["simulation.rao", "operability.rao"],
    ),
    case(
        I::Study,
        Impossible,
        "sweep-too-short",
        Study("\"8000 ft\", \"10000 ft\"", "\"5000 ft\", \"10000 ft\""),
        &["sweeps.lengths.0", "\"5000 ft\"", "inside the build"],
    ),
    case(
        I::Study,
        Impossible,
        "step-over-section",
        Study("step: \"1 m\"", "step: \"100 m\""),
        &["`step` = \"100 m\"", "shortest section `DC`"],
    ),
    case(
        I::Study,
        Impossible,
        "light-pipe",
        Study("weight: \"32.59 kg/m\"", "weight: \"3.259 kg/m\""),
        &[
            "string.1.weight",
            "3.259 kg/m",
            "half the weight of the steel",
        ],
    ),
    case(
        I::Survey,
        Unreadable,
        "survey-file",
        Study(WELL, "well: Survey(file: \"nowhere.csv\")"),
        &["well.file", "\"nowhere.csv\"", "cannot read"],
    ),
    case(
        I::Study,
        Unreadable,
        "study-file",
        Cli(none, &["mechanics", "absent.ron"]),
        &["absent.ron"],
    ),
    // ------------------------------------------------------------------ the envelope section
    case(
        I::Study,
        Malformed,
        "trapped-torque",
        Study(
            "irn_make_up: \"10 s\",",
            "irn_make_up: \"10 s\", trapped_torque: sideways,",
        ),
        &["s.ron:40:", "sideways", "released"],
    ),
    case(
        I::Study,
        Malformed,
        "connections-not-a-count",
        Study(
            "irn_make_up: \"10 s\",",
            "irn_make_up: \"10 s\", drilling_connections: 12.5,",
        ),
        &["s.ron:40:", "drilling_connections"],
    ),
    case(
        I::Study,
        UnknownField,
        "envelope-field",
        Study("    sweeps: (", "    envelope: (stepp: \"500 m\"),\n    sweeps: ("),
        &["stepp", "rpm_resolution"],
    ),
    case(
        I::Study,
        WrongUnit,
        "envelope-step-unit",
        Study("    sweeps: (", "    envelope: (step: \"500 kg\"),\n    sweeps: ("),
        &["envelope.step", "\"500 kg\"", "mass", "length"],
    ),
    case(
        I::Study,
        WrongUnit,
        "envelope-rpm-unit",
        Study(
            "    sweeps: (",
            "    envelope: (rpm_resolution: \"5 m\"),\n    sweeps: (",
        ),
        &["envelope.rpm_resolution", "\"5 m\"", "length"],
    ),
    case(
        I::Study,
        ZeroOrNegative,
        "envelope-zero-step",
        Study("    sweeps: (", "    envelope: (step: \"0 m\"),\n    sweeps: ("),
        &["envelope.step", "\"0 m\"", "greater than zero"],
    ),
    case(
        I::Study,
        ZeroOrNegative,
        "envelope-zero-resolution",
        Study(
            "    sweeps: (",
            "    envelope: (rpm_resolution: \"0 rpm\"),\n    sweeps: (",
        ),
        &["envelope.rpm_resolution", "\"0 rpm\"", "(0, 100]"],
    ),
    case(
        I::Study,
        ZeroOrNegative,
        "envelope-negative-heave-resolution",
        Study(
            "    sweeps: (",
            "    envelope: (heave_resolution: \"-0.1 m\"),\n    sweeps: (",
        ),
        &["envelope.heave_resolution", "\"-0.1 m\"", "(0, 10]"],
    ),
    case(
        I::Study,
        ZeroOrNegative,
        "envelope-zero-excitations",
        Study(
            "    sweeps: (",
            "    envelope: (excitations_per_rotation: 0.0),\n    sweeps: (",
        ),
        &["envelope.excitations_per_rotation", "(0, 100]"],
    ),
    case(
        I::Study,
        ZeroOrNegative,
        "envelope-negative-scan",
        Study(
            "    sweeps: (",
            "    envelope: (rpm_scan_step: \"-20 rpm\"),\n    sweeps: (",
        ),
        &["envelope.rpm_scan_step", "\"-20 rpm\"", "(0, 500]"],
    ),
    case(
        I::Study,
        NotFinite,
        "envelope-nan-rpm-max",
        Study(
            "    sweeps: (",
            "    envelope: (rpm_max: \"NaN rpm\"),\n    sweeps: (",
        ),
        &["envelope.rpm_max", "NaN", "not finite"],
    ),
    case(
        I::Study,
        NotFinite,
        "envelope-nan-stuck-share",
        Study(
            "    sweeps: (",
            "    envelope: (max_bit_stuck_share: NaN),\n    sweeps: (",
        ),
        &["envelope.max_bit_stuck_share", "NaN"],
    ),
    case(
        I::Study,
        HardRange,
        "envelope-rpm-max",
        Study(
            "    sweeps: (",
            "    envelope: (rpm_max: \"2000 rpm\"),\n    sweeps: (",
        ),
        &["envelope.rpm_max", "\"2000 rpm\"", "(0, 1000]"],
    ),
    case(
        I::Study,
        HardRange,
        "envelope-stuck-share",
        Study(
            "    sweeps: (",
            "    envelope: (max_bit_stuck_share: 1.5),\n    sweeps: (",
        ),
        &["envelope.max_bit_stuck_share", "1.5", "[0, 1]"],
    ),
    case(
        I::Study,
        HardRange,
        "trip-connections",
        Study(
            "irn_make_up: \"10 s\",",
            "irn_make_up: \"10 s\", trip_connections: 20000000,",
        ),
        &["concepts.connection.trip_connections", "20000000", "[0, 10000000]"],
    ),
    case(
        I::Study,
        Plausible,
        "envelope-step-plausible",
        Study("    sweeps: (", "    envelope: (step: \"20 m\"),\n    sweeps: ("),
        &["warning", "envelope.step", "\"20 m\"", "50 to 2000 m"],
    ),
    case(
        I::Study,
        Plausible,
        "drilling-connections-plausible",
        Study(
            "irn_make_up: \"10 s\",",
            "irn_make_up: \"10 s\", drilling_connections: 5000,",
        ),
        &["warning", "concepts.connection.drilling_connections", "5000"],
    ),
    case(
        I::Study,
        Impossible,
        "envelope-scan-finer-than-resolution",
        Study(
            "    sweeps: (",
            "    envelope: (rpm_scan_step: \"2 rpm\"),\n    sweeps: (",
        ),
        &["envelope.rpm_scan_step", "\"2 rpm\"", "rpm_resolution"],
    ),
    case(
        I::Study,
        Impossible,
        "envelope-scan-beyond-max",
        Study(
            "    sweeps: (",
            "    envelope: (rpm_max: \"100 rpm\", rpm_scan_step: \"150 rpm\"),\n    sweeps: (",
        ),
        &["envelope.rpm_scan_step", "\"150 rpm\"", "rpm_max"],
    ),
    case(
        I::Study,
        Impossible,
        "envelope-too-many-depths",
        Study("    sweeps: (", "    envelope: (step: \"2 m\"),\n    sweeps: ("),
        &["envelope.step", "\"2 m\"", "more than 1,000 bit depths"],
    ),
    case(
        I::Study,
        UnknownField,
        "trip-concept",
        Study(
            "irn_make_up: \"10 s\",",
            "irn_make_up: \"10 s\", trip_concepts: [\"Rotating IRM\"],",
        ),
        &[
            "concepts.connection.trip_concepts.0",
            "\"Rotating IRM\"",
            "\"Rotating IRN\"",
        ],
    ),
    case(
        I::Study,
        Impossible,
        "drilling-concept-twice",
        Study(
            "irn_make_up: \"10 s\",",
            "irn_make_up: \"10 s\", drilling_concepts: [\"PDM tool\", \"pdm tool\"],",
        ),
        &["concepts.connection.drilling_concepts.1", "listed twice"],
    ),
    case(
        I::Set,
        ZeroOrNegative,
        "set-envelope-rpm-max",
        Cli(none, &["envelope", "--set", "envelope.rpm_max=0 rpm"]),
        &["--set envelope.rpm_max=0 rpm", "(0, 1000]"],
    ),
    case(
        I::Set,
        UnknownField,
        "set-envelope-field",
        Cli(none, &["envelope", "--set", "envelope.rpm=200"]),
        &["`rpm`", "rpm_resolution"],
    ),
    case(
        I::Flag,
        Impossible,
        "envelope-svg-folder",
        Cli(
            || vec![("adir/keep", String::new())],
            &["envelope", "--svg", "adir"],
        ),
        &["adir", "directory"],
    ),
    // ------------------------------------------------------------------ --set
    case(
        I::Set,
        Malformed,
        "set-ron",
        Cli(none, &["mechanics", "--set", "heave=(height: "]),
        &["--set heave=(height: ", "not valid RON"],
    ),
    case(
        I::Set,
        Malformed,
        "set-no-equals",
        Cli(none, &["mechanics", "--set", "friction"]),
        &["--set friction", "PATH=VALUE"],
    ),
    case(
        I::Set,
        UnknownField,
        "set-field",
        Cli(none, &["mechanics", "--set", "wel.total_depth=1 m"]),
        &["--set wel.total_depth=1 m", "no field `wel`", "well"],
    ),
    case(
        I::Set,
        UnknownField,
        "set-index",
        Cli(none, &["mechanics", "--set", "string.5.od=1 in"]),
        &["--set string.5.od=1 in", "out of range"],
    ),
    case(
        I::Set,
        WrongUnit,
        "set-unit",
        Cli(none, &["mechanics", "--set", "heave.height=3 kg"]),
        &["--set heave.height=3 kg", "mass", "length"],
    ),
    case(
        I::Set,
        ZeroOrNegative,
        "set-zero",
        Cli(none, &["profile", "--set", "step=0 m", "--csv", "p.csv"]),
        &["--set step=0 m", "greater than zero"],
    ),
    case(
        I::Set,
        NotFinite,
        "set-nan",
        Cli(none, &["mechanics", "--set", "friction=nan"]),
        &["--set friction=nan: expected a number, got nan"],
    ),
    case(
        I::Set,
        NotFinite,
        "set-inf",
        Cli(none, &["mechanics", "--set", "heave.height=inf m"]),
        &["--set heave.height=inf m", "not finite"],
    ),
    case(
        I::Set,
        HardRange,
        "set-friction",
        Cli(none, &["mechanics", "--set", "friction=2"]),
        &["--set friction=2", "[0, 1.5)", "got 2"],
    ),
    case(
        I::Set,
        HardRange,
        "set-heave-mechanics",
        Cli(none, &["mechanics", "--set", "heave.height=\"1e9 m\""]),
        &["--set heave.height=\"1e9 m\"", "(0, 40] m", "got \"1e9 m\""],
    ),
    case(
        I::Set,
        HardRange,
        "set-heave-simulate",
        Cli(
            none,
            &[
                "simulate",
                "--set",
                "heave.height=\"1e9 m\"",
                "--csv",
                "sim.csv",
            ],
        ),
        &["--set heave.height=\"1e9 m\"", "(0, 40] m"],
    ),
    case(
        I::Set,
        Plausible,
        "set-16-m-wave",
        Cli(none, &["mechanics", "--set", "heave.height=\"16 m\""]),
        &[
            "warning: --set heave.height=\"16 m\"",
            "plausible range is 0.1 to 15 m",
            "got \"16 m\"",
        ],
    ),
    case(
        I::Set,
        Impossible,
        "set-id",
        Cli(none, &["mechanics", "--set", "string.0.id=8 in"]),
        &["--set string.0.id=8 in", "smaller than the outer diameter"],
    ),
    case(
        I::Set,
        Impossible,
        "set-step",
        Cli(none, &["mechanics", "--set", "step=1e-9 m"]),
        &["--set step=1e-9 m", "5 million"],
    ),
    case(
        I::Set,
        Unreadable,
        "set-criteria-file",
        Cli(
            none,
            &["score", "--set", "scoring.criteria=\"nowhere.ron\""],
        ),
        &[
            "--set scoring.criteria=\"nowhere.ron\"",
            "cannot read nowhere.ron",
        ],
    ),
    // ------------------------------------------------------------------ motor catalogue
    case(
        I::MotorCatalogue,
        Malformed,
        "motors-syntax",
        Cli(
            || motors("motors: [", "motors: [["),
            &["concepts", "--motor-catalog", "m.ron"],
        ),
        &["m.ron:17:14", "motors: [[", "^"],
    ),
    case(
        I::MotorCatalogue,
        UnknownField,
        "motors-field",
        Cli(
            || motors("flow_min:", "flow_minimum:"),
            &["concepts", "--motor-catalog", "m.ron"],
        ),
        &["m.ron:", "flow_minimum"],
    ),
    case(
        I::MotorCatalogue,
        WrongUnit,
        "motors-unit",
        Cli(
            || motors("\"105 gpm\"", "\"105 kg\""),
            &["concepts", "--motor-catalog", "m.ron"],
        ),
        &["m.ron:", "flow_min", "105 kg", "flow rate"],
    ),
    case(
        I::MotorCatalogue,
        ZeroOrNegative,
        "motors-zero",
        Cli(
            || motors("od: \"4.75 in\"", "od: \"0 in\""),
            &["concepts", "--motor-catalog", "m.ron"],
        ),
        &["m.ron:", "motors.0.od", "\"0 in\"", "greater than zero"],
    ),
    case(
        I::MotorCatalogue,
        NotFinite,
        "motors-nan",
        Cli(
            || motors("\"105 gpm\"", "\"NaN gpm\""),
            &["concepts", "--motor-catalog", "m.ron"],
        ),
        &["m.ron:", "flow_min", "NaN"],
    ),
    case(
        I::MotorCatalogue,
        HardRange,
        "motors-od",
        Cli(
            || motors("od: \"4.75 in\"", "od: \"75 in\""),
            &["concepts", "--motor-catalog", "m.ron"],
        ),
        &["m.ron:", "motors.0.od", "\"75 in\"", "(0, 40] in"],
    ),
    case(
        I::MotorCatalogue,
        Unreadable,
        "motors-missing",
        Cli(none, &["concepts", "--motor-catalog", "nowhere.ron"]),
        &["nowhere.ron", "cannot read"],
    ),
    case(
        I::MotorCatalogue,
        Impossible,
        "motors-flow-range",
        Cli(
            || motors("flow_min: \"105 gpm\"", "flow_min: \"400 gpm\""),
            &["concepts", "--motor-catalog", "m.ron"],
        ),
        &[
            "m.ron:23:23",
            "motors.0.flow_max",
            "\"315 gpm\"",
            "must be larger than flow_min (400 gpm)",
        ],
    ),
    // ------------------------------------------------------------------ pump catalogue
    case(
        I::PumpCatalogue,
        Malformed,
        "pumps-syntax",
        Cli(
            || pumps("liners: [", "liners: [["),
            &["catalog", "pumps", "--pump-catalog", "p.ron"],
        ),
        &["p.ron:", "liners: [[", "^"],
    ),
    case(
        I::PumpCatalogue,
        UnknownField,
        "pumps-field",
        Cli(
            || pumps("rated_spm:", "rated_speed:"),
            &["catalog", "pumps", "--pump-catalog", "p.ron"],
        ),
        &["p.ron:", "rated_speed"],
    ),
    case(
        I::PumpCatalogue,
        WrongUnit,
        "pumps-unit",
        Cli(
            || pumps("stroke: \"12 in\"", "stroke: \"12 psi\""),
            &["catalog", "pumps", "--pump-catalog", "p.ron"],
        ),
        &["p.ron:", "stroke", "12 psi"],
    ),
    case(
        I::PumpCatalogue,
        ZeroOrNegative,
        "pumps-negative",
        Cli(
            || pumps("stroke: \"12 in\"", "stroke: \"-12 in\""),
            &["catalog", "pumps", "--pump-catalog", "p.ron"],
        ),
        &["p.ron:", "pumps.0.stroke", "-12 in", "greater than zero"],
    ),
    case(
        I::PumpCatalogue,
        HardRange,
        "pumps-efficiency",
        Cli(
            || pumps("mechanical_efficiency: 0.9", "mechanical_efficiency: 1.9"),
            &["catalog", "pumps", "--pump-catalog", "p.ron"],
        ),
        &["p.ron:", "mechanical_efficiency", "1.9", "(0, 1]"],
    ),
    case(
        I::PumpCatalogue,
        Unreadable,
        "pumps-missing",
        Cli(none, &["pump-size", "--pump-catalog", "nowhere.ron"]),
        &["nowhere.ron"],
    ),
    case(
        I::PumpCatalogue,
        NotFinite,
        "pumps-nan",
        Cli(
            || pumps("mechanical_efficiency: 0.9", "mechanical_efficiency: NaN"),
            &["catalog", "pumps", "--pump-catalog", "p.ron"],
        ),
        &[
            "p.ron:23:36",
            "pumps.0.mechanical_efficiency",
            "NaN",
            "(0, 1]",
        ],
    ),
    // ------------------------------------------------------------------ criteria file
    case(
        I::Criteria,
        Malformed,
        "criteria-syntax",
        Cli(
            || criteria("Criteria(", "Criteria(("),
            &["score", "--criteria", "c.ron"],
        ),
        &["c.ron:", "Expected identifier", "^"],
    ),
    case(
        I::Criteria,
        UnknownField,
        "criteria-field",
        Cli(
            || criteria("name: \"Cost\",", "name: \"Cost\", wieght: 2,"),
            &["score", "--criteria", "c.ron"],
        ),
        &["c.ron:", "wieght", "weight"],
    ),
    case(
        I::Criteria,
        ZeroOrNegative,
        "criteria-weight",
        Cli(
            || criteria("name: \"Cost\",", "name: \"Cost\", weight: -1,"),
            &["score", "--criteria", "c.ron"],
        ),
        &["c.ron:", "criteria.0.weight", "-1", "[0, 1000000]"],
    ),
    case(
        I::Criteria,
        NotFinite,
        "criteria-nan",
        Cli(
            || criteria("scores: [6, 8, 5]", "scores: [6, 8, NaN]"),
            &["score", "--criteria", "c.ron"],
        ),
        &["c.ron:", "criteria.0.scores.2", "NaN", "[0, 10]"],
    ),
    case(
        I::Criteria,
        HardRange,
        "criteria-score",
        Cli(
            || criteria("scores: [6, 8, 5]", "scores: [6, 8, 15]"),
            &["score", "--criteria", "c.ron"],
        ),
        &["c.ron:19:28", "criteria.0.scores.2", "15", "[0, 10]"],
    ),
    case(
        I::Criteria,
        Impossible,
        "criteria-count",
        Cli(
            || criteria("scores: [6, 8, 5]", "scores: [6, 8]"),
            &["score", "--criteria", "c.ron"],
        ),
        &["c.ron:", "criteria.0.scores", "one score per concept"],
    ),
    case(
        I::Criteria,
        Unreadable,
        "criteria-missing",
        Cli(none, &["score", "--criteria", "nowhere.ron"]),
        &["nowhere.ron"],
    ),
    // ------------------------------------------------------------------ weights file
    case(
        I::Weights,
        Malformed,
        "weights-syntax",
        Cli(
            || weights("Weights(weights: {\"Cost\": 3}"),
            &["score", "--weights", "w.ron"],
        ),
        &["w.ron:1:29", "Expected comma", "^"],
    ),
    case(
        I::Weights,
        UnknownField,
        "weights-field",
        Cli(
            || weights("Weights(wieghts: {\"Cost\": 3})"),
            &["score", "--weights", "w.ron"],
        ),
        &["w.ron:1:16", "`Weights(…)` has no field `wieghts`", "did you mean `weights`?"],
    ),
    case(
        I::Weights,
        UnknownField,
        "weights-criterion",
        Cli(
            || weights("Weights(weights: {\"Kost\": 3})"),
            &["score", "--weights", "w.ron"],
        ),
        &["w.ron", "\"Kost\"", "unknown criterion", "\"Cost\""],
    ),
    case(
        I::Weights,
        ZeroOrNegative,
        "weights-negative",
        Cli(
            || weights("Weights(weights: {\"Cost\": -3})"),
            &["score", "--weights", "w.ron"],
        ),
        &["w.ron", "\"Cost\"", "-3", "[0, 1000000]"],
    ),
    case(
        I::Weights,
        NotFinite,
        "weights-inf",
        Cli(
            || weights("Weights(weights: {\"Cost\": inf})"),
            &["score", "--weights", "w.ron"],
        ),
        &["w.ron", "\"Cost\"", "inf"],
    ),
    case(
        I::Weights,
        HardRange,
        "weights-huge",
        Cli(
            || weights("Weights(weights: {\"Cost\": 1e9})"),
            &["score", "--weights", "w.ron"],
        ),
        &["w.ron", "\"Cost\"", "[0, 1000000]"],
    ),
    case(
        I::Weights,
        Unreadable,
        "weights-missing",
        Cli(none, &["score", "--weights", "nowhere.ron"]),
        &["nowhere.ron"],
    ),
    case(
        I::Weights,
        Impossible,
        "weights-ahp",
        Cli(
            || {
                weights(
                    "Weights(ahp: (criteria: [\"Cost\", \"Safety\"], matrix: [[1, 3], [3, 1]]))",
                )
            },
            &["score", "--weights", "w.ron"],
        ),
        &["w.ron:1:53", "ahp.matrix", "not reciprocal"],
    ),
    // ------------------------------------------------------------------ site files
    case(
        I::Scatter,
        Malformed,
        "scatter-number",
        Site(
            Reader::Scatter,
            "hs_m,tp_s,probability\n1,6,abc\n",
            (2, 3, "probability", "abc"),
        ),
        &["finite number"],
    ),
    case(
        I::Scatter,
        Malformed,
        "scatter-short-row",
        Site(
            Reader::Scatter,
            "hs_m,tp_s,probability\n1,6\n",
            (2, 3, "probability", ""),
        ),
        &["3 cells"],
    ),
    case(
        I::Scatter,
        UnknownField,
        "scatter-column",
        Site(
            Reader::Scatter,
            "hs_m,tp_s,probability,direction\n1,6,1,270\n",
            (1, 4, "header", "direction"),
        ),
        &["a column name out of"],
    ),
    case(
        I::Scatter,
        WrongUnit,
        "scatter-feet",
        Site(
            Reader::Scatter,
            "hs_ft,tp_s,probability\n3,6,1\n",
            (1, 1, "header", "hs_ft"),
        ),
        &["`hs_m`"],
    ),
    case(
        I::Scatter,
        ZeroOrNegative,
        "scatter-negative",
        Site(
            Reader::Scatter,
            "hs_m,tp_s,probability\n-1,6,1\n",
            (2, 1, "hs_m", "-1"),
        ),
        &["greater than 0"],
    ),
    case(
        I::Scatter,
        NotFinite,
        "scatter-nan",
        Site(
            Reader::Scatter,
            "hs_m,tp_s,probability\n1,NaN,1\n",
            (2, 2, "tp_s", "NaN"),
        ),
        &["finite number"],
    ),
    case(
        I::Scatter,
        HardRange,
        "scatter-huge",
        Site(
            Reader::Scatter,
            "hs_m,tp_s,probability\n1e9,6,1\n",
            (2, 1, "hs_m", "1e9"),
        ),
        &["(0, 40] m"],
    ),
    case(
        I::Scatter,
        Plausible,
        "scatter-percent",
        Site(
            Reader::Scatter,
            "hs_m,tp_s,probability\n1,6,20\n2,8,80\n",
            (1, 0, "", ""),
        ),
        &["add up to 100", "normalised"],
    ),
    case(
        I::Scatter,
        Impossible,
        "scatter-duplicate",
        Site(
            Reader::Scatter,
            "hs_m,tp_s,probability\n1,6,0.5\n1,6,0.5\n",
            (3, 1, "hs_m", "1"),
        ),
        &["already on line 2"],
    ),
    case(
        I::Hindcast,
        Malformed,
        "hindcast-time",
        Site(
            Reader::Hindcast,
            "time,hs_m,tp_s\nyesterday,1,7\n",
            (2, 1, "time", "yesterday"),
        ),
        &["ISO 8601"],
    ),
    case(
        I::Hindcast,
        UnknownField,
        "hindcast-column",
        Cli(
            || vec![("f.csv", "when,Hs [m],Tp [s]\n2001-01-01T00:00Z,1,7\n".to_string())],
            &["operability", "--hindcast", "f.csv"],
        ),
        &["--hindcast f.csv", "no `time` column", "`when` could not be placed", "`year,month,day,hour`"],
    ),
    case(
        I::Hindcast,
        WrongUnit,
        "hindcast-unit",
        Site(
            Reader::Hindcast,
            "time,hs_m,tp [kg]\n2001-01-01T00:00Z,1,0.1\n",
            (1, 3, "header", "tp [kg]"),
        ),
        &["time unit"],
    ),
    case(
        I::Hindcast,
        Malformed,
        "hindcast-delimiter",
        Site(
            Reader::Hindcast,
            "time;hs;tp\n2001-01-01T00:00Z,1,7\n",
            (2, 1, "time", "2001-01-01T00:00Z,1,7"),
        ),
        &["`;` (semicolon)", "`,` (comma)"],
    ),
    case(
        I::Hindcast,
        HardRange,
        "hindcast-month",
        Site(
            Reader::Hindcast,
            "year,month,day,hour,hs,tp\n2001,13,1,0,1,7\n",
            (2, 2, "month", "13"),
        ),
        &["a month from 1 to 12"],
    ),
    case(
        I::Hindcast,
        ZeroOrNegative,
        "hindcast-negative",
        Site(
            Reader::Hindcast,
            "time,hs_m,tp_s\n2001-01-01T00:00Z,-0.5,7\n",
            (2, 2, "hs_m", "-0.5"),
        ),
        &["at least 0"],
    ),
    case(
        I::Hindcast,
        NotFinite,
        "hindcast-nan",
        Site(
            Reader::Hindcast,
            "time,hs_m,tp_s\n2001-01-01T00:00Z,1,nan\n",
            (2, 3, "tp_s", "nan"),
        ),
        &["finite number"],
    ),
    case(
        I::Hindcast,
        HardRange,
        "hindcast-period",
        Site(
            Reader::Hindcast,
            "time,hs_m,tp_s\n2001-01-01T00:00Z,1,7\n2001-01-01T01:00Z,1,45\n",
            (3, 3, "tp_s", "45"),
        ),
        &["[1, 40] s"],
    ),
    case(
        I::Hindcast,
        Plausible,
        "hindcast-gap",
        Site(
            Reader::Hindcast,
            "time,hs_m,tp_s\n2001-01-01T00:00Z,1,7\n2001-01-01T01:00Z,1,7\n2001-01-01T03:00Z,1,7\n",
            (4, 0, "", ""),
        ),
        &["gap: 1 missing step(s) of 3600 s"],
    ),
    case(
        I::Hindcast,
        Impossible,
        "hindcast-backwards",
        Site(
            Reader::Hindcast,
            "time,hs_m,tp_s\n2001-01-01T01:00Z,1,7\n2001-01-01T00:00Z,1,7\n",
            (3, 1, "time", "2001-01-01T00:00Z"),
        ),
        &["times must increase"],
    ),
    case(
        I::Rao,
        Malformed,
        "rao-number",
        Site(
            Reader::Rao,
            "period_s,heave_rao\n5,x\n",
            (2, 2, "heave_rao", "x"),
        ),
        &["finite number"],
    ),
    case(
        I::Rao,
        UnknownField,
        "rao-column",
        Cli(
            || vec![("f.csv", "periode,heave_rao,pitch\n5,0.1,0\n".to_string())],
            &["operability", "--rao", "f.csv"],
        ),
        &["--rao f.csv", "no `period_s` column", "`periode`, `pitch` could not be placed"],
    ),
    case(
        I::Rao,
        Impossible,
        "rao-heading",
        Cli(
            || {
                let mut f = site_study("rao", "heading_deg,period_s,heave_rao\n0,10,0.2\n0,20,1.2\n180,10,0.3\n180,20,1.4\n");
                f[0].1 = f[0].1.replacen("rao: \"f.csv\"", "rao: \"f.csv\", rao_heading: \"90 deg\"", 1);
                f
            },
            &["operability", "s.ron"],
        ),
        &["`operability.rao` = \"f.csv\"", "\"90 deg\"", "its headings are 0, 180 deg"],
    ),
    case(
        I::Rao,
        WrongUnit,
        "rao-heading-unit",
        Cli(
            || {
                let mut f = site_study("rao", "period_s,heave_rao\n5,0.1\n");
                f[0].1 = f[0].1.replacen("rao: \"f.csv\"", "rao: \"f.csv\", rao_heading: \"180 m\"", 1);
                f
            },
            &["operability", "s.ron"],
        ),
        &["operability.rao_heading", "\"180 m\"", "angle"],
    ),
    case(
        I::Rao,
        WrongUnit,
        "rao-frequency-unit",
        Site(
            Reader::Rao,
            "frequency,heave_rao\n0.1,0.5\n",
            (1, 1, "header", "frequency"),
        ),
        &["[rad/s]", "[Hz]"],
    ),
    case(
        I::Rao,
        ZeroOrNegative,
        "rao-zero-frequency",
        Site(
            Reader::Rao,
            "frequency [Hz],heave_rao\n0,0.5\n",
            (2, 1, "frequency [Hz]", "0"),
        ),
        &["greater than 0"],
    ),
    case(
        I::Rao,
        Impossible,
        "rao-frequency-order",
        Site(
            Reader::Rao,
            "heading,frequency [rad/s],heave_rao\n180,0.3,1.2\n180,0.6,0.2\n180,0.5,0.3\n",
            (4, 2, "frequency [rad/s]", "0.5"),
        ),
        &["greater than 0.6 rad/s (line 3 of the same heading (180.0 deg))"],
    ),
    case(
        I::Rao,
        ZeroOrNegative,
        "rao-negative",
        Site(
            Reader::Rao,
            "period_s,heave_rao\n5,-0.1\n",
            (2, 2, "heave_rao", "-0.1"),
        ),
        &["at least 0"],
    ),
    case(
        I::Rao,
        NotFinite,
        "rao-inf",
        Site(
            Reader::Rao,
            "period_s,heave_rao\ninf,0.1\n",
            (2, 1, "period_s", "inf"),
        ),
        &["finite number"],
    ),
    case(
        I::Rao,
        Impossible,
        "rao-order",
        Site(
            Reader::Rao,
            "period_s,heave_rao\n5,0.1\n10,0.2\n8,0.3\n",
            (4, 1, "period_s", "8"),
        ),
        &["increase strictly"],
    ),
    // the same readers behind a study's `operability:` section, through the command
    case(
        I::Scatter,
        HardRange,
        "study-scatter",
        Cli(|| site_study("scatter", "hs_m,tp_s,probability\n1,6,0.5\n1e9,6,0.5\n"), &["operability", "s.ron"]),
        &["s.ron:21:28: `operability.scatter` = \"f.csv\": f.csv:3: column 1 (`hs_m`) = \"1e9\"", "(0, 40] m", "^^^^^^^"],
    ),
    case(
        I::Scatter,
        Plausible,
        "study-scatter-percent",
        Cli(|| site_study("scatter", "hs_m,tp_s,probability\n1,6,50\n2,7,50\n"), &["operability", "s.ron"]),
        &["warning: s.ron:21:28: `operability.scatter` = \"f.csv\": f.csv:1: the probabilities add up to 100"],
    ),
    case(
        I::Scatter,
        Unreadable,
        "study-scatter-missing",
        Cli(|| site_study("scatter", "").into_iter().take(1).collect(), &["operability", "s.ron"]),
        &["`operability.scatter` = \"f.csv\"", "cannot read f.csv"],
    ),
    case(
        I::Hindcast,
        Malformed,
        "study-hindcast",
        Cli(|| site_study("hindcast", "time,hs_m,tp_s\nyesterday,1,7\n"), &["operability", "s.ron"]),
        &["`operability.hindcast` = \"f.csv\": f.csv:2: column 1 (`time`) = \"yesterday\"", "ISO 8601"],
    ),
    case(
        I::Hindcast,
        Plausible,
        "study-hindcast-gap",
        Cli(
            || site_study("hindcast", "time,hs_m,tp_s\n2001-01-01T00:00Z,1,7\n2001-01-01T01:00Z,1,7\n2001-01-01T03:00Z,1,7\n"),
            &["operability", "s.ron"],
        ),
        &["warning: s.ron:21:29: `operability.hindcast` = \"f.csv\": f.csv:4: gap: 1 missing step(s)"],
    ),
    case(
        I::Hindcast,
        Unreadable,
        "study-hindcast-missing",
        Cli(|| site_study("hindcast", "").into_iter().take(1).collect(), &["operability", "s.ron"]),
        &["`operability.hindcast` = \"f.csv\"", "cannot read f.csv"],
    ),
    case(
        I::Rao,
        ZeroOrNegative,
        "study-rao",
        Cli(|| site_study("rao", "period_s,heave_rao\n5,0.1\n10,-0.2\n"), &["operability", "s.ron"]),
        &["`operability.rao` = \"f.csv\": f.csv:3: column 2 (`heave_rao`) = \"-0.2\"", "at least 0"],
    ),
    case(
        I::Rao,
        Unreadable,
        "study-rao-missing",
        Cli(|| site_study("rao", "").into_iter().take(1).collect(), &["operability", "s.ron"]),
        &["`operability.rao` = \"f.csv\"", "cannot read f.csv"],
    ),
    // the same readers behind `operability`'s flags, and its settings
    case(
        I::Scatter,
        ZeroOrNegative,
        "flag-scatter-negative-hs",
        Cli(
            || vec![("s.csv", "hs_m,tp_s,probability\n1.25,8.5,0.5\n-1,9.5,0.5\n".into())],
            &["operability", "--scatter", "s.csv"],
        ),
        &["--scatter s.csv: s.csv:3: column 1 (`hs_m`) = \"-1\"", "greater than 0"],
    ),
    case(
        I::Scatter,
        Malformed,
        "flag-scatter-probability-word",
        Cli(
            || vec![("s.csv", "hs_m,tp_s,probability\n1.25,8.5,abc\n".into())],
            &["operability", "--scatter", "s.csv"],
        ),
        &["s.csv:2: column 3 (`probability`) = \"abc\""],
    ),
    case(
        I::Scatter,
        Malformed,
        "flag-scatter-missing-column",
        Cli(
            || vec![("s.csv", "hs_m,probability\n1.25,0.5\n".into())],
            &["operability", "--scatter", "s.csv"],
        ),
        &["s.csv:1: no `tp_s` column"],
    ),
    case(
        I::Scatter,
        Unreadable,
        "flag-scatter-missing-file",
        Cli(none, &["operability", "--scatter", "nowhere.csv"]),
        &["--scatter nowhere.csv", "cannot read nowhere.csv", "operability.scatter"],
    ),
    case(
        I::Rao,
        Impossible,
        "flag-rao-order",
        Cli(
            || vec![("r.csv", "period_s,heave_rao\n10,0.5\n8,0.4\n".into())],
            &["operability", "--rao", "r.csv"],
        ),
        &["--rao r.csv: r.csv:3: column 1 (`period_s`) = \"8\"", "increase strictly"],
    ),
    case(
        I::Hindcast,
        Impossible,
        "flag-hindcast-backwards",
        Cli(
            || vec![("h.csv", "time,hs_m,tp_s\n2001-01-01T01:00:00Z,1,8\n2001-01-01T00:00:00Z,1,8\n".into())],
            &["operability", "--hindcast", "h.csv"],
        ),
        &["--hindcast h.csv: h.csv:3: column 1 (`time`)", "times must increase"],
    ),
    case(
        I::Hindcast,
        Impossible,
        "flag-hindcast-repeat",
        Cli(
            || vec![("h.csv", "time,hs_m,tp_s\n2001-01-01T00:00:00Z,1,8\n2001-01-01T00:00:00Z,1,8\n".into())],
            &["operability", "--hindcast", "h.csv"],
        ),
        &["--hindcast h.csv: h.csv:3: column 1 (`time`)", "without repeats"],
    ),
    case(
        I::Flag,
        Impossible,
        "operability-both-sites",
        Cli(
            || vec![("s.csv", "hs_m,tp_s,probability\n1,8,1\n".into())],
            &["operability", "--scatter", "s.csv", "--hindcast", "s.csv"],
        ),
        &["--scatter or --hindcast, not both"],
    ),
    case(
        I::Set,
        ZeroOrNegative,
        "operability-zero-time-in-slips",
        Cli(none, &["operability", "--set", "operability.time_in_slips=\"0 s\""]),
        &["--set operability.time_in_slips", "\"0 s\"", "greater than zero"],
    ),
    case(
        I::Set,
        WrongUnit,
        "operability-window-unit",
        Cli(none, &["operability", "--set", "operability.window=\"6 kg\""]),
        &["operability.window", "6 kg"],
    ),
    case(
        I::Set,
        ZeroOrNegative,
        "operability-negative-damping",
        Cli(none, &["operability", "--set", "operability.damping_ratio=-0.1"]),
        &["operability.damping_ratio", "-0.1"],
    ),
    case(
        I::Set,
        UnknownField,
        "operability-unknown-field",
        Cli(none, &["operability", "--set", "operability.bogus=1"]),
        &["bogus"],
    ),
    // ------------------------------------------------------------------ WITSML trajectories
    case(
        I::Witsml,
        Malformed,
        "witsml-xml",
        Cli(|| witsml_text("<trajectorys><trajectory>"), &["mechanics", "s.ron"]),
        &["`well.file` = \"t.xml\"", "t.xml:1:", "well-formed XML"],
    ),
    case(
        I::Witsml,
        UnknownField,
        "witsml-no-trajectory",
        Cli(|| witsml_text("<wells><well uid=\"w\"/></wells>"), &["mechanics", "s.ron"]),
        &["t.xml:1:1: `<wells>`", "a WITSML trajectory"],
    ),
    case(
        I::Witsml,
        UnknownField,
        "witsml-no-azi",
        Cli(
            || witsml_text("<trajectorys><trajectory uid=\"t\">\n<trajectoryStation uid=\"s7\"><md uom=\"m\">100</md><incl uom=\"dega\">3</incl></trajectoryStation></trajectory></trajectorys>"),
            &["mechanics", "s.ron"],
        ),
        &["t.xml:2:1: `<trajectoryStation uid=\"s7\">`", "a <azi> (azimuth) in every station"],
    ),
    case(
        I::Witsml,
        WrongUnit,
        "witsml-uom",
        Cli(
            || witsml_text("<trajectorys><trajectory uid=\"t\">\n<trajectoryStation uid=\"s1\"><md uom=\"furlong\">100</md><incl uom=\"dega\">3</incl><azi uom=\"dega\">3</azi></trajectoryStation></trajectory></trajectorys>"),
            &["mechanics", "s.ron"],
        ),
        &["`<md> of <trajectoryStation uid=\"s1\">` = \"uom=\"furlong\"\"", "m, ft, ftUS"],
    ),
    case(
        I::Witsml,
        ZeroOrNegative,
        "witsml-negative",
        Cli(|| witsml(&[("0", "0", "0"), ("-5", "1", "0")]), &["mechanics", "s.ron"]),
        &["t.xml:4:", "<md> of <trajectoryStation uid=\"s1\">", "\"-5\"", "at least 0"],
    ),
    case(
        I::Witsml,
        NotFinite,
        "witsml-nan",
        Cli(|| witsml(&[("0", "0", "0"), ("500", "NaN", "0")]), &["mechanics", "s.ron"]),
        &["<incl> of <trajectoryStation uid=\"s1\">", "\"NaN\"", "finite number"],
    ),
    case(
        I::Witsml,
        HardRange,
        "witsml-deep",
        Cli(|| witsml(&[("0", "0", "0"), ("1e6", "1", "0")]), &["mechanics", "s.ron"]),
        &["\"1e6\"", "hard range of `well.total_depth`"],
    ),
    case(
        I::Witsml,
        HardRange,
        "witsml-inclination",
        Cli(|| witsml(&[("0", "0", "0"), ("500", "190", "0")]), &["mechanics", "s.ron"]),
        &["\"190\"", "0 to 180 deg"],
    ),
    case(
        I::Witsml,
        Impossible,
        "witsml-order",
        Cli(
            || witsml(&[("0", "0", "0"), ("500", "1", "0"), ("400", "2", "0")]),
            &["mechanics", "s.ron"],
        ),
        &["\"400\"", "increasing depth", "line 4"],
    ),
    case(
        I::Witsml,
        Unreadable,
        "witsml-missing",
        Cli(|| witsml(&[]).into_iter().take(1).collect(), &["mechanics", "s.ron"]),
        &["`well.file` = \"t.xml\"", "cannot read"],
    ),
    case(
        I::Witsml,
        Plausible,
        "witsml-long",
        Cli(
            || witsml(&[("0", "0", "0"), ("16000", "0", "0")]),
            &["mechanics", "s.ron"],
        ),
        &["warning:", "well.total_depth"],
    ),
    // ------------------------------------------------------------------ the study's catalogues
    case(
        I::PumpCatalogue,
        Unreadable,
        "study-pumps-missing",
        Cli(
            || vec![("s.ron", DEFAULT_STUDY.replacen("pumps_available: 3,", "pumps_available: 3, pump_catalog: \"p.ron\",", 1))],
            &["concepts", "s.ron"],
        ),
        &["`concepts.pdm_tool.pump_catalog` = \"p.ron\"", "cannot read"],
    ),
    case(
        I::PumpCatalogue,
        UnknownField,
        "study-pumps-field",
        Cli(
            || {
                let mut f = pumps("rated_spm:", "rated_spd:");
                f.push(("s.ron", DEFAULT_STUDY.replacen("pumps_available: 3,", "pumps_available: 3, pump_catalog: \"p.ron\",", 1)));
                f
            },
            &["pump-size", "s.ron"],
        ),
        &["`concepts.pdm_tool.pump_catalog` = \"p.ron\"", "rated_spd", "did you mean `rated_spm`?"],
    ),
    // ------------------------------------------------------------------ flags
    case(
        I::Flag,
        UnknownField,
        "reference-field",
        Cli(none, &["reference", "stand_lenght"]),
        &["reference stand_lenght", "did you mean `concepts.connection.stand_length`?"],
    ),
    case(
        I::Flag,
        Malformed,
        "sweep-rpm",
        Cli(none, &["simulate", "--sweep-rpm", "abc", "--csv", "s.csv"]),
        &["--sweep-rpm", "\"abc\"", "FROM:TO:STEP"],
    ),
    case(
        I::Flag,
        Malformed,
        "shape",
        Cli(none, &["vibration", "--shape", "abc", "--csv", "v.csv"]),
        &["--shape abc", "does not start with a number"],
    ),
    case(
        I::Flag,
        Malformed,
        "rotation",
        Cli(
            none,
            &["simulate", "--rotation", "wobble", "--csv", "s.csv"],
        ),
        &["--rotation", "\"wobble\"", "stop:LENGTH@PHASE"],
    ),
    case(
        I::Flag,
        Malformed,
        "windows",
        Cli(none, &["profile", "--windows", "nope", "--csv", "p.csv"]),
        &["'nope'", "--windows", "exact, thesis-grid"],
    ),
    case(
        I::Flag,
        UnknownField,
        "flag",
        Cli(none, &["mechanics", "--frobnicate"]),
        &["--frobnicate"],
    ),
    case(
        I::Flag,
        UnknownField,
        "weight-name",
        Cli(none, &["score", "--weight", "kost=1"]),
        &["--weight", "\"kost\"", "unknown criterion"],
    ),
    case(
        I::Flag,
        UnknownField,
        "motor-name",
        Cli(none, &["pump-size", "--motor", "Nope"]),
        &["--motor", "\"Nope\"", "no motor `Nope`"],
    ),
    case(
        I::Flag,
        WrongUnit,
        "duration-unit",
        Cli(none, &["simulate", "--duration", "1 m", "--csv", "s.csv"]),
        &["--duration", "\"1 m\"", "a time is expected"],
    ),
    case(
        I::Flag,
        WrongUnit,
        "flow-unit",
        Cli(none, &["pump-size", "--flow", "300 kg"]),
        &["--flow", "\"300 kg\"", "a flow rate is expected"],
    ),
    case(
        I::Flag,
        WrongUnit,
        "flow-no-unit",
        Cli(none, &["pump-size", "--flow", "300"]),
        &["--flow", "\"300\"", "no unit"],
    ),
    case(
        I::Flag,
        ZeroOrNegative,
        "every",
        Cli(none, &["profile", "--every", "-5 m", "--csv", "p.csv"]),
        &["--every -5 m", "greater than zero"],
    ),
    case(
        I::Flag,
        ZeroOrNegative,
        "motors",
        Cli(none, &["pump-size", "--motors", "0"]),
        &["--motors", "= 0", "[1, 64]"],
    ),
    case(
        I::Flag,
        ZeroOrNegative,
        "ratio",
        Cli(none, &["pump-size", "--ratio", "-2"]),
        &["--ratio", "= -2", "[1, 100]"],
    ),
    case(
        I::Flag,
        ZeroOrNegative,
        "rpm",
        Cli(none, &["simulate", "--rpm", "-5", "--csv", "s.csv"]),
        &["--rpm", "= -5", "zero or more"],
    ),
    case(
        I::Flag,
        ZeroOrNegative,
        "duration",
        Cli(none, &["simulate", "--duration", "-1 s", "--csv", "s.csv"]),
        &["--duration", "-1 s", "greater than zero"],
    ),
    case(
        I::Flag,
        ZeroOrNegative,
        "spread",
        Cli(none, &["score", "--spread", "-0.5"]),
        &["--spread", "= -0.5", "[0, 1)"],
    ),
    case(
        I::Flag,
        NotFinite,
        "rpm-nan",
        Cli(none, &["simulate", "--rpm", "nan", "--csv", "s.csv"]),
        &["--rpm", "NaN"],
    ),
    case(
        I::Flag,
        NotFinite,
        "ratio-nan",
        Cli(none, &["pump-size", "--ratio", "nan"]),
        &["--ratio", "NaN", "[1, 100]"],
    ),
    case(
        I::Flag,
        NotFinite,
        "weight-nan",
        Cli(none, &["score", "--weight", "cost=nan"]),
        &["--weight cost=nan", "NaN", "finite number"],
    ),
    case(
        I::Flag,
        HardRange,
        "spm",
        Cli(none, &["pump-size", "--spm", "1e9"]),
        &["--spm", "1000000000", "(0, 300]"],
    ),
    case(
        I::Flag,
        HardRange,
        "efficiency",
        Cli(none, &["pump-size", "--efficiency", "1.5"]),
        &["--efficiency", "1.5", "(0, 1]"],
    ),
    case(
        I::Flag,
        HardRange,
        "spread-high",
        Cli(none, &["score", "--spread", "5"]),
        &["--spread", "= 5", "[0, 1)"],
    ),
    case(
        I::Flag,
        HardRange,
        "duration-long",
        Cli(none, &["simulate", "--duration", "1e9 s", "--csv", "s.csv"]),
        &["--duration", "longer than 48 h"],
    ),
    case(
        I::Flag,
        Impossible,
        "sweep-rpm-order",
        Cli(
            none,
            &["simulate", "--sweep-rpm", "10:5:1", "--csv", "s.csv"],
        ),
        &["--sweep-rpm", "\"10:5:1\"", "FROM ≤ TO"],
    ),
    case(
        I::Flag,
        Impossible,
        "csv-folder",
        Cli(
            || vec![("adir/keep", String::new())],
            &["profile", "--csv", "adir"],
        ),
        &["adir", "directory"],
    ),
    case(
        I::Flag,
        Impossible,
        "connections",
        Cli(none, &["simulate", "--connections", "3"]),
        &["--connections", "--sea jonswap"],
    ),
    // ------------------------------------------------------------------ money
    case(
        I::Set,
        ZeroOrNegative,
        "set-wells-zero",
        Cli(none, &["concepts", "--set", "concepts.economics.wells=0"]),
        &["--set concepts.economics.wells=0", "greater than zero"],
    ),
    case(
        I::Set,
        NotFinite,
        "set-wells-nan",
        Cli(none, &["concepts", "--set", "concepts.economics.wells=NaN"]),
        &["concepts.economics.wells", "NaN"],
    ),
    case(
        I::Set,
        Plausible,
        "set-wells-many",
        Cli(none, &["concepts", "--set", "concepts.economics.wells=500"]),
        &["concepts.economics.wells", "500", "unusual"],
    ),
    case(
        I::Set,
        UnknownField,
        "set-economics-field",
        Cli(none, &["concepts", "--set", "concepts.economics.well=3"]),
        &["`well`", "did you mean `wells`"],
    ),
    case(
        I::Set,
        ZeroOrNegative,
        "set-lost-time-negative",
        Cli(
            none,
            &["concepts", "--set", "concepts.connection.lost_time_per_event=-1 h"],
        ),
        &["concepts.connection.lost_time_per_event", "-1 h", "not negative"],
    ),
    case(
        I::Set,
        WrongUnit,
        "set-lost-time-unit",
        Cli(
            none,
            &["concepts", "--set", "concepts.connection.lost_time_per_event=2 m"],
        ),
        &["concepts.connection.lost_time_per_event", "2 m", "time"],
    ),
    case(
        I::Set,
        ZeroOrNegative,
        "set-pdm-capex-negative",
        Cli(none, &["concepts", "--set", "concepts.pdm_tool.capex_usd=-1"]),
        &["concepts.pdm_tool.capex_usd", "-1", "not negative"],
    ),
    case(
        I::Set,
        NotFinite,
        "set-pdm-development-nan",
        Cli(
            none,
            &["concepts", "--set", "concepts.pdm_tool.development_usd=NaN"],
        ),
        &["concepts.pdm_tool.development_usd", "NaN"],
    ),
    case(
        I::Set,
        HardRange,
        "set-pdm-failure-probability",
        Cli(
            none,
            &["concepts", "--set", "concepts.pdm_tool.failure_probability=1.5"],
        ),
        &["concepts.pdm_tool.failure_probability", "1.5", "[0, 1]"],
    ),
    case(
        I::Set,
        WrongUnit,
        "set-pdm-recovery-unit",
        Cli(
            none,
            &["concepts", "--set", "concepts.pdm_tool.failure_recovery=4 kg"],
        ),
        &["concepts.pdm_tool.failure_recovery", "4 kg", "time"],
    ),
    case(
        I::Set,
        ZeroOrNegative,
        "set-swivel-development-negative",
        Cli(
            none,
            &["concepts", "--set", "concepts.swivel_sub.development_usd=-5"],
        ),
        &["concepts.swivel_sub.development_usd", "-5", "not negative"],
    ),
    case(
        I::Set,
        ZeroOrNegative,
        "set-swivel-recovery-negative",
        Cli(
            none,
            &["concepts", "--set", "concepts.swivel_sub.failure_recovery=-1 h"],
        ),
        &["concepts.swivel_sub.failure_recovery", "-1 h", "not negative"],
    ),
    case(
        I::Set,
        HardRange,
        "set-irn-capex-huge",
        Cli(
            none,
            &["concepts", "--set", "concepts.rotating_irn.capex_usd=2e9"],
        ),
        &["concepts.rotating_irn.capex_usd", "2000000000", "[0, 1000000000] USD"],
    ),
    case(
        I::Set,
        NotFinite,
        "set-irn-development-inf",
        Cli(
            none,
            &["concepts", "--set", "concepts.rotating_irn.development_usd=inf"],
        ),
        &["concepts.rotating_irn.development_usd", "inf"],
    ),
    case(
        I::Set,
        ZeroOrNegative,
        "set-irn-failure-probability",
        Cli(
            none,
            &["concepts", "--set", "concepts.rotating_irn.failure_probability=-0.1"],
        ),
        &["concepts.rotating_irn.failure_probability", "-0.1"],
    ),
    case(
        I::Set,
        HardRange,
        "set-irn-recovery-long",
        Cli(
            none,
            &["concepts", "--set", "concepts.rotating_irn.failure_recovery=2000 h"],
        ),
        &["concepts.rotating_irn.failure_recovery", "2000 h", "[0, 1000] h"],
    ),
    case(
        I::CustomConcept,
        ZeroOrNegative,
        "custom-development-negative",
        Cli(
            || slips("development_usd: 2000000,", "development_usd: -1,"),
            &["mechanics", "s.ron"],
        ),
        &["concepts.custom.0.development_usd", "-1", "not negative"],
    ),
    case(
        I::CustomConcept,
        WrongUnit,
        "custom-recovery-unit",
        Cli(
            || slips("failure_recovery: \"1 h\",", "failure_recovery: \"1 kg\","),
            &["mechanics", "s.ron"],
        ),
        &["concepts.custom.0.failure_recovery", "1 kg", "time"],
    ),
];

/// Files in `dir`, relative, sorted.
fn listing(dir: &Path) -> Vec<String> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p.clone());
            }
            out.push(p.strip_prefix(dir).unwrap().display().to_string());
        }
    }
    out.sort();
    out
}

fn check_cli(c: &Case, files: Vec<(&'static str, String)>, args: &[&str]) {
    let d = scratch(&format!("bad-{}", c.name));
    for (f, text) in &files {
        let p = d.join(f);
        std::fs::create_dir_all(p.parent().unwrap()).unwrap();
        std::fs::write(p, text).unwrap();
    }
    let before = listing(&d);
    let (code, out, err) = stickslip_in(args, &d);
    let what = format!(
        "{:?}/{:?} `{}` ({})",
        c.input,
        c.class,
        c.name,
        args.join(" ")
    );
    if c.class == Plausible {
        assert_eq!(code, 0, "{what}: a warning, not an error: {err}");
        assert!(!out.is_empty(), "{what}: the command still answers");
        assert!(!err.contains("error"), "{what}: {err}");
    } else {
        assert_eq!(code, 1, "{what}: {err}");
        assert!(out.is_empty(), "{what}: printed {out}");
        assert!(err.starts_with("error: "), "{what}: {err}");
        assert_eq!(listing(&d), before, "{what}: wrote something");
    }
    for n in c.needles {
        assert!(err.contains(n), "{what}: `{n}` not in:\n{err}");
    }
}

fn check_study(c: &Case, from: &str, to: &str) {
    assert!(
        DEFAULT_STUDY.contains(from),
        "test setup: `{from}` not in the default study"
    );
    let files = vec![("s.ron", DEFAULT_STUDY.replacen(from, to, 1))];
    check_cli(
        c,
        files.clone(),
        &["profile", "s.ron", "--csv", "out/p.csv"],
    );
    // one message, with its caret under the value
    let d = scratch(&format!("bad-one-{}", c.name));
    std::fs::write(d.join("s.ron"), &files[0].1).unwrap();
    let (_, _, err) = stickslip_in(&["mechanics", "s.ron"], &d);
    let kind = if c.class == Plausible {
        "warning"
    } else {
        "error"
    };
    assert_eq!(
        err.lines().filter(|l| l.starts_with(kind)).count(),
        1,
        "{}: one {kind}, got: {err}",
        c.name
    );
}

fn check_site(c: &Case, reader: Reader, text: &str, at: (usize, usize, &str, &str)) {
    let what = format!("{:?}/{:?} `{}`", c.input, c.class, c.name);
    // (the error, or the warnings' text)
    let result: Result<String, stickslip::input::site::SiteError> = match reader {
        Reader::Scatter => parse_scatter(text).map(|p| format!("{:?}", p.warnings)),
        Reader::Hindcast => parse_hindcast(text).map(|p| format!("{:?}", p.warnings)),
        Reader::Rao => parse_rao(text).map(|p| format!("{:?}", p.warnings)),
    };
    match (c.class, result) {
        (Plausible, Ok(warnings)) => {
            assert!(
                warnings.contains(&format!("line: {}", at.0)),
                "{what}: {warnings}"
            );
            for n in c.needles {
                assert!(warnings.contains(n), "{what}: `{n}` not in {warnings}");
            }
        }
        (Plausible, Err(e)) => panic!("{what}: a warning expected, got the error {e}"),
        (_, Ok(w)) => panic!("{what}: an error expected, got a value (warnings {w})"),
        (_, Err(e)) => {
            assert_eq!(
                (e.line, e.column, e.field.as_str(), e.value.as_str()),
                at,
                "{what}: {e}"
            );
            let shown = e.to_string();
            assert!(
                shown.starts_with(&format!("line {}, column {}: `{}`", at.0, at.1, at.2)),
                "{what}: {shown}"
            );
            for n in c.needles {
                assert!(e.expected.contains(n), "{what}: `{n}` not in {shown}");
            }
        }
    }
}

fn run_cases(input: Input) {
    let cases: Vec<&Case> = CASES.iter().filter(|c| c.input == input).collect();
    assert!(!cases.is_empty(), "no cases for {input:?}");
    for c in cases {
        match &c.how {
            Study(from, to) => check_study(c, from, to),
            Cli(files, args) => check_cli(c, files(), args),
            Site(reader, text, at) => check_site(c, *reader, text, *at),
        }
    }
}

#[test]
fn study_files() {
    run_cases(Input::Study);
}

#[test]
fn set_overrides() {
    run_cases(Input::Set);
}

#[test]
fn motor_catalogues() {
    run_cases(Input::MotorCatalogue);
}

#[test]
fn pump_catalogues() {
    run_cases(Input::PumpCatalogue);
}

#[test]
fn criteria_files() {
    run_cases(Input::Criteria);
}

#[test]
fn weights_files() {
    run_cases(Input::Weights);
}

#[test]
fn site_files() {
    run_cases(Input::Scatter);
    run_cases(Input::Hindcast);
    run_cases(Input::Rao);
}

#[test]
fn flags_with_values() {
    run_cases(Input::Flag);
}

#[test]
fn custom_concepts() {
    run_cases(Input::CustomConcept);
}

#[test]
fn coverage_of_every_input_path_and_class() {
    // (path, class) pairs with at least one case; the survey CSV's are in `survey.rs`
    let mut covered: BTreeSet<(Input, Class)> = CASES.iter().map(|c| (c.input, c.class)).collect();
    covered.extend(
        crate::survey::BAD_SURVEYS
            .iter()
            .map(|c| (Input::Survey, c.1)),
    );
    // survey::a_survey_deeper_than_plausible_is_a_warning
    covered.insert((Input::Survey, Plausible));
    let mut table = String::from("| input |");
    for c in CLASSES {
        table.push_str(&format!(" {c:?} |"));
    }
    table.push_str("\n|---|");
    table.push_str(&"---|".repeat(CLASSES.len()));
    for i in INPUTS {
        table.push_str(&format!("\n| {i:?} |"));
        for c in CLASSES {
            let n = CASES
                .iter()
                .filter(|k| k.input == i && k.class == c)
                .count()
                + usize::from(i == Input::Survey && covered.contains(&(i, c)));
            table.push_str(if n > 0 { " ✓ |" } else { " – |" });
        }
    }
    println!("{table}\n\n{} (input, class) pairs covered", covered.len());
    // every path has its malformed and its unknown-field case, and every class a path
    for i in INPUTS {
        assert!(
            covered.contains(&(i, Malformed)),
            "{i:?}: no malformed case"
        );
        assert!(
            covered.contains(&(i, UnknownField)),
            "{i:?}: no unknown-field case"
        );
    }
    for c in CLASSES {
        assert!(covered.iter().any(|&(_, k)| k == c), "{c:?}: no case");
    }
    assert_eq!(
        covered.len(),
        COVERED,
        "update COVERED and the README's count:\n{table}"
    );
}

/// The number of (input path, class) pairs the cases cover; the README's reliability section
/// quotes it.
const COVERED: usize = 105;

#[test]
fn three_mistakes_are_three_messages_each_with_its_line_and_caret() {
    // a study with three independent mistakes: one run reports all three, in one message,
    // each with its line, column, the line as written and a caret under the value
    let d = scratch("three");
    let text = DEFAULT_STUDY
        .replacen("friction: 0.18,", "friction: 2.5,", 1)
        .replacen("period: \"12 s\"", "period: \"0 s\"", 1)
        .replacen("od: \"7 in\", ", "od: \"7 kg\", ", 1);
    std::fs::write(d.join("s.ron"), text).unwrap();
    let (code, out, err) = stickslip_in(&["profile", "s.ron", "--csv", "p.csv"], &d);
    assert_eq!(code, 1, "{err}");
    assert!(out.is_empty());
    assert!(err.starts_with("error: 3 errors in s.ron"), "{err}");
    for (at, field, value, expected, caret) in [
        (
            "s.ron:16:15",
            "friction",
            "2.5",
            "[0, 1.5)",
            &format!("{}^^^", " ".repeat(14))[..],
        ),
        (
            "s.ron:20:36",
            "heave.period",
            "\"0 s\"",
            "[1, 40] s",
            &format!("{}^^^^^", " ".repeat(35))[..],
        ),
        (
            "s.ron:12:44",
            "string.0.od",
            "\"7 kg\"",
            "a length is expected",
            &format!("{}^^^^^^", " ".repeat(43))[..],
        ),
    ] {
        let line = format!("{at}: `{field}` = {value}: ");
        let Some(start) = err.find(&line) else {
            panic!("`{line}` not in:\n{err}")
        };
        let block: Vec<&str> = err[start..].lines().take(4).collect();
        assert!(block[0].contains(expected), "{block:?}");
        let number = &at[at.find(':').unwrap() + 1..at.rfind(':').unwrap()];
        assert!(block[2].starts_with(&format!("{number} | ")), "{block:?}");
        // the caret line: `   | ` then the caret under the column
        let caret_line = block[3];
        let bar = caret_line.find("| ").expect("a caret line");
        assert_eq!(
            &caret_line[bar + 2..],
            caret.trim_start_matches('\n'),
            "{block:?}"
        );
    }
    assert!(!d.join("p.csv").exists());
}

#[test]
fn the_concepts_json_counts_the_trip_and_the_tool_apart() {
    // Chapter 8: 18,000 ft of string in 30 ft stands is 600 connections per trip; the tool is
    // used where the string sticks, the slip interval (kick-off to where x_crit reaches 2A),
    // 491 of them in the base case.
    let d = scratch("concepts-json");
    // the embedded default study counts 93 ft stands: ceil(18,000 / 93) = 194 per trip
    let (code, out, err) = stickslip_in(&["concepts", "--json"], &d);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let per_trip = v["concepts"][0]["connections_per_trip"].as_f64();
    assert_eq!(per_trip, Some((18000.0f64 / 93.0).ceil()), "{v}");
    let thesis = concat!(env!("CARGO_MANIFEST_DIR"), "/concepts/thesis-base.ron");
    let (code, out, err) = stickslip_in(&["concepts", thesis, "--json"], &d);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let mut found = 0;
    let mut stack = vec![&v];
    while let Some(x) = stack.pop() {
        match x {
            serde_json::Value::Object(m) => {
                if let Some(n) = m.get("connections_per_trip") {
                    assert_eq!(n.as_f64(), Some(18000.0 / 30.0), "{m:?}");
                    assert_eq!(
                        m.get("connections_with_tool").and_then(|c| c.as_f64()),
                        Some(491.0),
                        "{m:?}"
                    );
                    found += 1;
                }
                stack.extend(m.values());
            }
            serde_json::Value::Array(a) => stack.extend(a),
            _ => {}
        }
    }
    assert_eq!(found, 3, "one connection block per concept: {out}");
}

#[test]
fn a_criteria_file_error_names_the_flag_the_user_gave() {
    let d = scratch("criteria-flag");
    std::fs::write(
        d.join("c.ron"),
        stickslip::input::scoring::DEFAULT_CRITERIA.replacen(
            "scores: [6, 8, 5]",
            "scores: [6, 8, 15]",
            1,
        ),
    )
    .unwrap();
    let (code, _, err) = stickslip_in(&["score", "--criteria", "c.ron"], &d);
    assert_eq!(code, 1);
    assert!(
        !err.contains("--set"),
        "the user wrote --criteria, not --set: {err}"
    );
    assert!(!err.contains(", got "), "{err}");
}

#[test]
fn a_mode_shape_beyond_the_envelope_is_an_error() {
    let d = scratch("shape-huge");
    let (code, _, err) = stickslip_in(&["vibration", "--shape", "1e9"], &d);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("--shape"), "{err}");
}

#[test]
fn plausible_range_warnings_outside_the_study_file() {
    let motor = || motors("od: \"4.75 in\"", "od: \"12 in\"");
    let pump = || pumps("mechanical_efficiency: 0.9", "mechanical_efficiency: 0.5");
    let crit = || criteria("name: \"Cost\",", "name: \"Cost\", weight: 500,");
    let weight = || weights("Weights(weights: {\"Cost\": 500})");
    type Files = fn() -> Vec<(&'static str, String)>;
    let cases: [(Files, &[&str], &str); 6] = [
        (
            motor,
            &["concepts", "--motor-catalog", "m.ron"],
            "motors.0.od",
        ),
        (
            pump,
            &["catalog", "pumps", "--pump-catalog", "p.ron"],
            "mechanical_efficiency",
        ),
        (crit, &["score", "--criteria", "c.ron"], "criteria.0.weight"),
        (weight, &["score", "--weights", "w.ron"], "Cost"),
        (none, &["pump-size", "--spm", "200"], "--spm"),
        (none, &["score", "--spread", "0.9"], "--spread"),
    ];
    for (files, args, field) in cases {
        let d = scratch("plausible-elsewhere");
        for (f, text) in files() {
            std::fs::write(d.join(f), text).unwrap();
        }
        let (code, _, err) = stickslip_in(args, &d);
        assert_eq!(code, 0, "{args:?}: {err}");
        assert!(
            err.contains("warning") && err.contains(field),
            "{args:?}: no warning: {err}"
        );
    }
}

#[test]
fn nothing_is_written_when_the_study_is_bad() {
    let d = scratch("nowrite");
    std::fs::write(
        d.join("s.ron"),
        DEFAULT_STUDY.replacen("friction: 0.18", "friction: 7", 1),
    )
    .unwrap();
    let (code, _, _) = stickslip_in(&["sweep", "lengths", "s.ron", "--csv", "out/table.csv"], &d);
    assert_eq!(code, 1);
    assert!(!d.join("out").exists());
    // an existing file stays byte-identical
    std::fs::write(d.join("keep.csv"), b"previous").unwrap();
    let (code, _, _) = stickslip_in(&["profile", "s.ron", "--csv", "keep.csv"], &d);
    assert_eq!(code, 1);
    assert_eq!(std::fs::read(d.join("keep.csv")).unwrap(), b"previous");
}
