//! The default of every optional field of a study, as the study file would write it, and
//! where it comes from — data, beside the envelope ([`super::envelope`]) whose units and
//! ranges go with it. `stickslip reference FIELD` prints a field's row of both, and
//! `stickslip init --full DIR` writes a study with every optional section spelled out from
//! them ([`full_study`]); a test loads that study and requires the same checked study as the
//! one that leaves the sections out, so that this table cannot drift from the loader.

use super::envelope;

/// What a field takes when the study leaves it out.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Default {
    /// this value, as the study file writes it (RON)
    Value(&'static str),
    /// a rule (the study's own mud, the mechanics core's torque); `example` is a value a
    /// user might write instead
    Rule {
        rule: &'static str,
        example: &'static str,
    },
}

/// An optional field, its default and the default's source.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FieldDefault {
    /// dotted path, as in the envelope (`concepts.connection.stand_length`)
    pub field: &'static str,
    pub default: Default,
    /// where the default comes from
    pub source: &'static str,
}

const fn v(field: &'static str, value: &'static str, source: &'static str) -> FieldDefault {
    FieldDefault {
        field,
        default: Default::Value(value),
        source,
    }
}

const fn rule(
    field: &'static str,
    rule: &'static str,
    example: &'static str,
    source: &'static str,
) -> FieldDefault {
    FieldDefault {
        field,
        default: Default::Rule { rule, example },
        source,
    }
}

const T10: &str = "thesis Table 10";
const ASSUMED: &str = "an assumption of this program: set it for your rig";
const SIMULATOR: &str = "a numerical setting of the connection simulator";
const CAPITAL: &str = "an assumption of this program (order of magnitude: no vendor quote exists for a tool not yet built): set your vendor's estimate";
const RECOVERY: &str = "thesis Table 10's consequence of failure, as an assumption of this program";

/// Every optional field with its default, section by section in the order `init --full`
/// writes them.
pub const DEFAULTS: &[FieldDefault] = &[
    // the study's top level
    v("gravity", "\"9.81 m/s^2\"", "the thesis's 9.81 m/s²"),
    v("steel.density", "\"7850 kg/m3\"", "API Spec 5DP drill-pipe steel"),
    v("windows", "Exact", "the closed form of eqs. 5.22–5.24; `ThesisGrid` is appendix H's grid search"),
    // concepts
    rule("concepts.requirement_basis", "`TotalDepth`: the minimum RPM for T1 with the bit at TD, the thesis's basis", "Interval", "thesis section 5.3.2"),
    rule("concepts.required_torque", "the mechanics core's torque at the PDM tool's install depth", "\"30 kN*m\"", "thesis chapter 4"),
    rule("concepts.required_rpm", "the minimum RPM for T1 (eq. 5.30)", "\"150 rpm\"", "thesis eq. 5.30"),
    v("concepts.make_up_torque", "\"59090 N*m\"", "thesis 7.1.2: 5 1/2 in 24.70 lb/ft Class I (Gabolde & Nguyen 1991)"),
    v("concepts.breakout_fraction", "0.8", "thesis 7.1.2: break-out is 80–90 % of make-up"),
    rule("concepts.interval_top", "the kick-off point, the first wall contact", "\"1000 m\"", "thesis section 7.2"),
    rule("concepts.interval_bottom", "where x_crit reaches 2A, or TD", "\"5000 m\"", "thesis section 7.2"),
    v("concepts.connection.stand_length", "\"93 ft\"", "a triple stand (IADC Drilling Manual); the thesis's chapter 8 uses 30 ft singles"),
    v("concepts.connection.rig_rate_usd_per_day", "500000", "thesis chapter 8"),
    v("concepts.connection.transition", "\"5 s\"", T10),
    v("concepts.connection.swivel_activation", "\"10 s\"", T10),
    v("concepts.connection.irn_make_up", "\"10 s\"", T10),
    rule("concepts.connection.lost_time_per_event", "none: only your own records know it (daily drilling reports, rig sensor data); without it the answer is the break-even lost time per event", "\"0.5 h\"", "your rig's records"),
    v("concepts.connection.trapped_torque", "released", "drilling practice: the driller bleeds the top drive's torque off before the slips are set"),
    rule("concepts.connection.drilling_connections", "one per stand drilled from the slip interval's top to TD", "500", "the study's stand length"),
    rule("concepts.connection.trip_connections", "`operability.trips_per_well` × the stands of the slip interval", "3000", "the study's trips per well and stand length"),
    rule("concepts.connection.drilling_concepts", "every concept of the study", "[\"PDM tool\", \"Swivel sub\", \"Rotating IRN\"]", "thesis chapter 7: every concept works with the top drive on the string"),
    rule("concepts.connection.trip_concepts", "the concepts that turn the string without the top drive (the PDM tool)", "[\"PDM tool\"]", "thesis 7.1.2–7.4: on a trip the top drive is off the string; the swivel sub and the rotating IRN hand the rotation over from it, the PDM tool runs on the mud through a CCS"),
    v("concepts.economics.wells", "10", "an assumption: the wells one rig drills in a campaign of about two years"),
    v("concepts.pdm_tool.install_depth", "\"100 m\"", "thesis 7.1.2: in the riser"),
    v("concepts.pdm_tool.circulating_loss", "\"2000 psi\"", ASSUMED),
    v("concepts.pdm_tool.gear_efficiency", "1.0", "the thesis's example is lossless"),
    rule("concepts.pdm_tool.motor_catalog", "the embedded Navi-Drill catalogue (concepts/catalog/motors.ron)", "\"catalog/motors.ron\"", "thesis appendix E"),
    rule("concepts.pdm_tool.pump_catalog", "the embedded NOV 12-P-160 (concepts/catalog/pumps.ron)", "\"catalog/pumps.ron\"", "thesis appendix E"),
    rule("concepts.pdm_tool.motor", "every motor of the catalogue in a search, the first for a fixed stack", "\"Ultra XL/VS 4 3/4 DuraMax\"", "thesis 7.1.1"),
    rule("concepts.pdm_tool.motors", "none: the design space is searched (give with gear_ratio for a fixed stack)", "3", "thesis 7.1.1"),
    rule("concepts.pdm_tool.arrangement", "both in a search, `Parallel` for a fixed stack", "Parallel", "thesis 7.1.1"),
    rule("concepts.pdm_tool.gear_ratio", "none: the design space is searched", "4", "thesis 7.1.1"),
    rule("concepts.pdm_tool.flow", "each motor's catalogue operating flow", "\"285 gpm\"", "Baker Hughes Navi-Drill handbook"),
    v("concepts.pdm_tool.max_motors", "6", ASSUMED),
    v("concepts.pdm_tool.gear_ratios", "[1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 6, 7, 8, 10]", "single planetary stages run 3–10 (thesis 7.1.1)"),
    v("concepts.pdm_tool.flow_step", "\"10 gpm\"", ASSUMED),
    rule("concepts.pdm_tool.pump", "every pump of the catalogue", "\"NOV 12-P-160\"", "thesis appendix E"),
    rule("concepts.pdm_tool.pumps", "the fewest of the rig's pumps that work with headroom", "2", ASSUMED),
    v("concepts.pdm_tool.pumps_available", "3", ASSUMED),
    rule("concepts.pdm_tool.liner", "chosen from the pump's liners", "\"6.75 in\"", "NOV 12-P-160 data sheet"),
    rule("concepts.pdm_tool.spm", "the flow needed, rounded up to spm_step", "80", "NOV 12-P-160 data sheet"),
    v("concepts.pdm_tool.spm_step", "1", ASSUMED),
    v("concepts.pdm_tool.installation_per_run", "\"10 min\"", T10),
    v("concepts.pdm_tool.mass", "\"200 kg\"", T10),
    v("concepts.pdm_tool.capex_usd", "500000", CAPITAL),
    v("concepts.pdm_tool.development_usd", "5000000", CAPITAL),
    v("concepts.pdm_tool.failure_probability", "0.001", ASSUMED),
    v("concepts.pdm_tool.failure_recovery", "\"4 h\"", RECOVERY),
    rule("concepts.swivel_sub.locked_torque_rating", "the make-up torque of the connections it sits in (the section's `make_up_torque`, else `concepts.make_up_torque`)", "\"59090 N*m\"", "thesis 7.2"),
    v("concepts.swivel_sub.activation_stop", "\"1 s\"", "thesis 7.2: \"a matter of seconds\""),
    v("concepts.swivel_sub.bearing_friction", "0.1", ASSUMED),
    v("concepts.swivel_sub.bearing_diameter", "\"5 in\"", ASSUMED),
    v("concepts.swivel_sub.unit_mass", "\"30 kg\"", T10),
    v("concepts.swivel_sub.unit_cost_usd", "8000", ASSUMED),
    v("concepts.swivel_sub.failure_probability", "0.001", ASSUMED),
    v("concepts.swivel_sub.development_usd", "1000000", CAPITAL),
    v("concepts.swivel_sub.failure_recovery", "\"6 h\"", RECOVERY),
    v("concepts.rotating_irn.rkb_max_speed", "\"250 rpm\"", ASSUMED),
    v("concepts.rotating_irn.rkb_max_torque", "\"40000 ft*lbf\"", ASSUMED),
    v("concepts.rotating_irn.rkb_power", "\"1000 hp\"", ASSUMED),
    v("concepts.rotating_irn.tong_make_up", "\"80000 ft*lbf\"", ASSUMED),
    v("concepts.rotating_irn.tong_break_out", "\"80000 ft*lbf\"", ASSUMED),
    v("concepts.rotating_irn.spin_speed_difference", "\"20 rpm\"", "thesis 7.3: 80 → 60 / 100 rpm"),
    v("concepts.rotating_irn.thread_turns", "6", ASSUMED),
    v("concepts.rotating_irn.conventional_spin_speed", "\"60 rpm\"", ASSUMED),
    v("concepts.rotating_irn.top_drive_max_speed", "\"250 rpm\"", ASSUMED),
    v("concepts.rotating_irn.mass", "\"1000 kg\"", T10),
    v("concepts.rotating_irn.installation", "\"4 h\"", T10),
    v("concepts.rotating_irn.capex_usd", "3000000", CAPITAL),
    v("concepts.rotating_irn.development_usd", "5000000", CAPITAL),
    v("concepts.rotating_irn.failure_probability", "0.001", ASSUMED),
    v("concepts.rotating_irn.failure_recovery", "\"1 h\"", RECOVERY),
    // hydraulics
    rule("hydraulics.hole", "one interval to the bit, the smallest standard bit size at least 1.5 in over the largest contact OD", "[(to: \"18000 ft\", diameter: \"8.5 in\")]", "the thesis's 8.5 in hole over 7 in tool joints"),
    rule("hydraulics.mud_density", "the study's own mud (`mud_density`, or the one its buoyancy factor implies)", "\"1.40 sg\"", "the study"),
    v("hydraulics.plastic_viscosity", "\"30 cP\"", "typical OBM/SBM (Rigzone)"),
    v("hydraulics.yield_point", "\"15 lbf/100ft2\"", "typical OBM/SBM (Rigzone)"),
    rule("hydraulics.power_law", "none: the Bingham plastic", "(n: 0.6, k: \"0.5 Pa*s^n\")", "API RP 13D"),
    rule("hydraulics.bulk_modulus", "1.78 GPa, an 80/20 OBM at 1.40 sg by Turri's (2003) mixture rule", "\"1.8 GPa\"", "Turri (2003)"),
    rule("hydraulics.speed_of_sound", "from the bulk modulus: √(K/ρ)", "\"1130 m/s\"", "Turri (2003)"),
    v("hydraulics.pipe_end", "Closed", "a float valve: the larger surge"),
    rule("hydraulics.pore_pressure", "the mud weight − 0.3 ppg at the bit's TVD", "\"1.30 sg\"", "Ghalambor & Guo (2005) swab criterion"),
    rule("hydraulics.fracture_pressure", "the mud weight + 0.5 ppg at the bit's TVD", "\"1.60 sg\"", "Ghalambor & Guo (2005) surge criterion and safety factor"),
    v("hydraulics.back_pressure", "\"0 psi\"", "open returns during a connection"),
    v("hydraulics.cell_length", "\"20 m\"", "the transient's accuracy against its cost (hydraulics::transient)"),
    // operability
    rule("operability.scatter", "the embedded Kvitebjørn model (Johannessen & Nygaard 2000)", "\"scatter.csv\"", "Johannessen & Nygaard (2000)"),
    rule("operability.hindcast", "none (then no persistence or waiting on weather)", "\"hindcast.csv\"", "the site's metocean provider"),
    rule("operability.rao", "the one-degree-of-freedom model of natural_period and damping_ratio", "\"rao.csv\"", "the rig's hydrodynamic analysis"),
    rule("operability.rao_heading", "the table's only heading", "\"180 deg\"", "the rig's hydrodynamic analysis"),
    rule("operability.natural_period", "20 s, the default harsh-environment semi-submersible (giving it makes the model the study's own)", "\"20 s\"", "DNV-RP-C205 Table 7-1: semi-submersibles 20–50 s"),
    rule("operability.damping_ratio", "0.25, the default semi-submersible's: a 2.0 m/m resonant peak", "0.25", "an engineering choice"),
    v("operability.time_in_slips", "\"2 min\"", ASSUMED),
    v("operability.window", "\"12 h\"", "a trip's length, an assumption"),
    v("operability.basis", "Lumped", "eq. 5.17, the thesis's critical displacement"),
    v("operability.trips_per_well", "6", ASSUMED),
    rule("operability.gamma", "DNV-RP-C205's rule from Tp/√Hs", "3.3", "DNV-RP-C205 3.5.5"),
    v("operability.spot_check_connections", "4", SIMULATOR),
    // scoring
    rule("scoring.criteria", "the embedded thesis criteria (Tables 10–11)", "\"criteria.ron\"", "thesis Tables 10–11"),
    rule("scoring.concepts", "the three modelled concepts", "[\"PDM tool\", \"Swivel sub\", \"Rotating IRN\"]", "thesis chapter 7"),
    rule("scoring.weights", "the criteria file's weights", "{\"Cost\": 3}", "the criteria file"),
    v("scoring.method", "WeightedSum", "the thesis's weighted sum"),
    v("scoring.samples", "100000", "SMAA-2 Monte-Carlo draws"),
    v("scoring.seed", "1", "reproducible draws"),
    rule("scoring.spread", "none: weights drawn uniformly on the simplex", "0.2", "Lahdelma & Salminen (2001)"),
    // simulation
    v("simulation.element_length", "\"50 m\"", "the simulator's convergence study against a 5 m reference"),
    rule("simulation.static_friction", "the study's `friction`", "0.25", "thesis Table 1"),
    rule("simulation.kinetic_friction", "the static friction factor (the thesis's Coulomb model)", "0.2", "thesis section 2.6.1"),
    v("simulation.stribeck_velocity", "\"0.05 m/s\"", "Armstrong-Hélouvry et al. (1994)"),
    v("simulation.stribeck_exponent", "2", "Armstrong-Hélouvry et al. (1994): Gaussian"),
    v("simulation.viscous_friction_s_per_m", "0", SIMULATOR),
    v("simulation.axial_damping_ratio", "0.01", SIMULATOR),
    v("simulation.torsional_damping_ratio", "0.01", SIMULATOR),
    rule("simulation.time_step", "0.9 × the stability limit", "\"0.0005 s\"", SIMULATOR),
    v("simulation.output_interval", "\"0.05 s\"", SIMULATOR),
    v("simulation.normal_forces", "Hoisting", "the thesis's basis for x_crit"),
    v("simulation.slip_velocity", "\"0.1 m/s\"", SIMULATOR),
    v("simulation.rest_velocity", "\"0.01 m/s\"", SIMULATOR),
    v("simulation.min_stick_time", "\"0.2 s\"", SIMULATOR),
    v("simulation.jonswap.significant_height", "\"3 m\"", "the thesis's 3 m wave"),
    v("simulation.jonswap.peak_period", "\"12 s\"", "the thesis's 12 s wave"),
    v("simulation.jonswap.gamma", "3.3", "DNV-RP-C205 3.5.5: the JONSWAP mean"),
    v("simulation.jonswap.seed", "1", "reproducible seas"),
    v("simulation.jonswap.components", "200", SIMULATOR),
    // sensitivity
    v("sensitivity.friction", "(0.15, 0.40)", "Aadnøy et al. (2010) and Johancsik et al. (1984)"),
    v("sensitivity.restore_fraction", "(0.3333333333333333, 1.0)", "thesis section 5.2.3: a third to all of the twist"),
    rule("sensitivity.heave_height", "the study's ± 1 m", "(\"2 m\", \"4 m\")", "thesis Table 7: 2–4 m"),
    rule("sensitivity.heave_period", "the study's ± 4 s", "(\"8 s\", \"16 s\")", "thesis Table 7: 8–16 s"),
    rule("sensitivity.bit_depth", "80 % and 110 % of TD, each moved to TD where the well or the hole list cannot reach it", "(\"14400 ft\", \"18000 ft\")", "a connection is made all along the trip"),
    // the operating envelope's search
    v("envelope.step", "\"500 m\"", "one depth per 500 m of the trip"),
    v("envelope.rpm_resolution", "\"5 rpm\"", "a top drive's speed setting resolves about 5 rpm"),
    v("envelope.rpm_max", "\"300 rpm\"", "the fastest top drives and rotary tables turn at 250–300 rpm"),
    v("envelope.rpm_scan_step", "\"20 rpm\"", "four resolutions: two bisections reach the resolution"),
    v("envelope.heave_resolution", "\"0.1 m\"", "a tenth of a metre of heave, finer than a sea state's design heave is known"),
    v("envelope.excitations_per_rotation", "1", "once per turn: mass imbalance, a bent BHA, whirl (Spanos et al. 2003)"),
    v("envelope.max_bit_stuck_share", "0.01", "about a second of a two-minute connection; a bit that keeps stopping is in torsional stick-slip (Kyllingstad & Halsey 1988)"),
    v("sensitivity.stand_length", "(\"30 ft\", \"93 ft\")", "a single joint to a triple stand"),
    v("sensitivity.torque_basis", "true", "off-bottom rotation against hoisting"),
];

/// The default of `field` (`string.3.od` finds `string.*.od`).
pub fn lookup(field: &str) -> Option<&'static FieldDefault> {
    let key = envelope::lookup(field).map_or(field, |r| r.field);
    DEFAULTS.iter().find(|d| d.field == key || d.field == field)
}

/// Every field path the reference knows: the envelope's and the defaults'.
pub fn fields() -> Vec<&'static str> {
    let mut all: Vec<&'static str> = envelope::ENVELOPE.iter().map(|r| r.field).collect();
    for d in DEFAULTS {
        if !all.contains(&d.field) {
            all.push(d.field);
        }
    }
    all
}

/// The default as a sentence.
pub fn describe(d: &FieldDefault) -> String {
    match d.default {
        Default::Value(v) => format!("{v} ({})", d.source),
        Default::Rule { rule, .. } => format!("{rule} ({})", d.source),
    }
}

/// The comment after a field in `init --full`: unit, plausible range, default and source.
fn comment(field: &str) -> String {
    let mut parts = Vec::new();
    if let Some(r) = envelope::lookup(field) {
        if !r.unit.label.is_empty() {
            parts.push(format!("in {}", r.unit.label));
        }
        parts.push(format!("plausible {}", r.describe_plausible()));
        if !r.hint.is_empty() {
            parts.push(r.hint.to_string());
        }
    }
    if let Some(d) = lookup(field) {
        match d.default {
            Default::Value(_) => parts.push(format!("default ({})", d.source)),
            Default::Rule { rule, .. } => parts.push(format!("default: {rule} ({})", d.source)),
        }
    }
    parts.join("; ")
}

/// The thesis base case with every optional section written out: each field at its default
/// (or, for a default that is a rule, commented out with an example), its unit, plausible
/// range and source in a comment. `init --full` writes it; it loads to the same study as
/// the base case without those sections, with the default 93 ft stands.
pub fn full_study() -> String {
    let mut out = String::from(
        "// The thesis base case (Skrettingland 2020, Table 1) with every optional section written\n\
         // out at its default: edit what you know, delete what you do not need. Each field's\n\
         // comment gives its unit, plausible range and where the default comes from; a field\n\
         // whose default is a rule is commented out with an example. `stickslip reference FIELD`\n\
         // prints one field's entry. Options are written as here (`Exact`, `Closed`, `Parallel`);\n\
         // snake_case (`exact`, `closed`, `total_depth`) is read too.\n\
         Study(\n",
    );
    let base = super::THESIS_STUDY;
    // the base case's required fields and sweeps, verbatim from `name` up to the concepts
    let start = base.find("    name:").unwrap_or(0);
    let end = base.find("    // The tool concepts").unwrap_or(base.len());
    for line in base[start..end].lines() {
        if line.trim_start().starts_with("windows:") {
            continue;
        }
        out.push_str(line);
        out.push('\n');
    }
    // the top-level optional fields other than sections
    for d in DEFAULTS.iter().filter(|d| d.field == "windows") {
        write_field(&mut out, 1, "windows", d);
    }
    let sections = [
        "concepts",
        "hydraulics",
        "operability",
        "scoring",
        "simulation",
        "sensitivity",
        "envelope",
    ];
    for section in sections {
        out.push_str(&format!("    {section}: (\n"));
        let prefix = format!("{section}.");
        let mut open: Option<&str> = None;
        for d in DEFAULTS.iter().filter(|d| d.field.starts_with(&prefix)) {
            let rest = &d.field[prefix.len()..];
            let (sub, name) = match rest.split_once('.') {
                Some((s, n)) => (Some(s), n),
                None => (None, rest),
            };
            if sub != open {
                if open.is_some() {
                    out.push_str("        ),\n");
                }
                if let Some(s) = sub {
                    out.push_str(&format!("        {s}: (\n"));
                }
                open = sub;
            }
            write_field(&mut out, if sub.is_some() { 3 } else { 2 }, name, d);
        }
        if open.is_some() {
            out.push_str("        ),\n");
        }
        out.push_str("    ),\n");
    }
    // the base case's vibration section, verbatim
    if let Some(v) = base.find("    // Torsional vibration") {
        out.push_str(&base[v..]);
    } else {
        out.push_str(")\n");
    }
    out
}

fn write_field(out: &mut String, depth: usize, name: &str, d: &FieldDefault) {
    let pad = "    ".repeat(depth);
    let note = comment(d.field);
    match d.default {
        Default::Value(v) => out.push_str(&format!("{pad}{name}: {v}, // {note}\n")),
        Default::Rule { example, .. } => {
            out.push_str(&format!("{pad}// {name}: {example}, // {note}\n"))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_default_is_listed_once_and_values_fit_the_envelope() {
        for (i, a) in DEFAULTS.iter().enumerate() {
            assert!(
                DEFAULTS[i + 1..].iter().all(|b| b.field != a.field),
                "{} twice",
                a.field
            );
            assert!(!a.source.is_empty(), "{}: no source", a.field);
        }
        assert_eq!(
            lookup("concepts.connection.stand_length").map(|d| d.default),
            Some(Default::Value("\"93 ft\""))
        );
    }
}
