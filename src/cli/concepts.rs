//! `stickslip concepts`, `stickslip pump-size` and `stickslip catalog`.

use std::fmt::Write as _;
use std::path::PathBuf;

use clap::{Args, ValueEnum};

use super::output::Table;
use super::{emit, emitln, to_json, CliError, StudyArgs, UnitSystem};
use crate::concepts::pdm_tool::{Arrangement, Sizing};
use crate::concepts::{self, Check, ConceptSettings};
use crate::domain::catalog::{displacement_per_stroke, Catalogs};
use crate::input::check::Checker;
use crate::input::{InputError, Loaded};
use crate::present::units::{number, show};
use crate::present::{tables, text, Quantity};
use crate::units::Kind;

/// `--arrangement`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ArrangementArg {
    /// same differential pressure, flow × N
    Parallel,
    /// same flow, differential pressure × N
    Series,
}

impl From<ArrangementArg> for Arrangement {
    fn from(a: ArrangementArg) -> Self {
        match a {
            ArrangementArg::Parallel => Arrangement::Parallel,
            ArrangementArg::Series => Arrangement::Series,
        }
    }
}

/// Where the catalogues come from.
#[derive(Args, Debug, Clone, Default)]
pub struct CatalogArgs {
    /// Motor catalogue (RON, the format of concepts/catalog/motors.ron). Default: the embedded one.
    #[arg(long, value_name = "PATH")]
    pub motor_catalog: Option<PathBuf>,
    /// Pump catalogue (RON, the format of concepts/catalog/pumps.ron). Default: the embedded one.
    #[arg(long, value_name = "PATH")]
    pub pump_catalog: Option<PathBuf>,
}

impl CatalogArgs {
    /// The flags as the study fields they stand in for (`--set
    /// concepts.pdm_tool.pump_catalog=…`, the file named from where the user stands), each
    /// file read and checked first so that its errors name the file the flag gave.
    pub fn as_overrides(&self) -> Result<Vec<String>, CliError> {
        let mut sets = Vec::new();
        for (field, path, motors) in [
            ("motor_catalog", &self.motor_catalog, true),
            ("pump_catalog", &self.pump_catalog, false),
        ] {
            let Some(p) = path else { continue };
            let (_, warnings) = if motors {
                crate::input::catalog::load_warned(Some(p), None)?
            } else {
                crate::input::catalog::load_warned(None, Some(p))?
            };
            super::print_warnings(&warnings);
            let absolute = std::env::current_dir()
                .map(|d| d.join(p))
                .unwrap_or_else(|_| p.clone());
            sets.push(format!(
                "concepts.pdm_tool.{field}=\"{}\"",
                absolute
                    .display()
                    .to_string()
                    .replace('\\', "\\\\")
                    .replace('"', "\\\"")
            ));
        }
        Ok(sets)
    }

    /// `study` with the flags' catalogues standing in for its own.
    pub fn over(&self, study: &StudyArgs) -> Result<StudyArgs, CliError> {
        let mut s = study.clone();
        s.set.extend(self.as_overrides()?);
        Ok(s)
    }

    fn load(&self) -> Result<Catalogs, CliError> {
        let (catalogs, warnings) = crate::input::catalog::load_warned(
            self.motor_catalog.as_deref(),
            self.pump_catalog.as_deref(),
        )?;
        super::print_warnings(&warnings);
        Ok(catalogs)
    }
}

#[derive(Args, Debug)]
pub struct ConceptsArgs {
    #[command(flatten)]
    pub study: StudyArgs,
    #[command(flatten)]
    pub catalogs: CatalogArgs,
    /// Print every number as one JSON object.
    #[arg(long)]
    pub json: bool,
}

#[derive(Args, Debug)]
pub struct PumpSizeArgs {
    #[command(flatten)]
    pub study: StudyArgs,
    #[command(flatten)]
    pub catalogs: CatalogArgs,
    /// Number of motors of a fixed stack (with --ratio). Without both: search the design space.
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    pub motors: Option<u32>,
    /// Planetary gear ratio of a fixed stack, at least 1 (with --motors).
    #[arg(long, value_name = "I", allow_negative_numbers = true)]
    pub ratio: Option<f64>,
    /// Flow through each motor, e.g. "285 gpm" (default: the catalogue's operating flow).
    #[arg(long, value_name = "FLOW", allow_hyphen_values = true)]
    pub flow: Option<String>,
    /// Motor arrangement (default: parallel for a fixed stack, both in a search).
    #[arg(long, value_enum)]
    pub arrangement: Option<ArrangementArg>,
    /// Motor by catalogue name (default: the first, or all in a search).
    #[arg(long, value_name = "NAME")]
    pub motor: Option<String>,
    /// Number of mud pumps (default: the fewest of the rig's that work).
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    pub pumps: Option<u32>,
    /// Pump liner diameter, e.g. "6.75 in" (default: chosen).
    #[arg(long, value_name = "DIAMETER", allow_hyphen_values = true)]
    pub liner: Option<String>,
    /// Pump speed in strokes per minute (default: the flow needed, rounded up).
    #[arg(long, value_name = "SPM", allow_negative_numbers = true)]
    pub spm: Option<f64>,
    /// Planetary gear efficiency in (0, 1].
    #[arg(long, value_name = "ETA", allow_negative_numbers = true)]
    pub efficiency: Option<f64>,
    /// Ranked configurations to list in a search.
    #[arg(long, value_name = "N", default_value_t = 10)]
    pub top: usize,
    /// Print the sizing as one JSON object.
    #[arg(long)]
    pub json: bool,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum CatalogKind {
    Motors,
    Pumps,
}

#[derive(Args, Debug)]
pub struct CatalogCmdArgs {
    /// Which catalogue to show.
    #[arg(value_enum)]
    pub kind: CatalogKind,
    #[command(flatten)]
    pub catalogs: CatalogArgs,
    /// Print the catalogue as JSON (SI units).
    #[arg(long)]
    pub json: bool,
}

fn prepare(study: &StudyArgs) -> Result<(Loaded, crate::mechanics::MechanicsResult), CliError> {
    // the concepts size with the catalogues; no site, vessel or criteria
    let loaded = study.load_reading(crate::input::Reads {
        catalogs: true,
        ..crate::input::Reads::WELL
    })?;
    let mech = crate::mechanics::analyse(&loaded.study)?;
    Ok((loaded, mech))
}

/// The checks as a table, requirement and capacity in `units`: the report's checks table
/// ([`crate::present::tables::checks`]) as text.
pub fn checks_table(checks: &[Check], units: UnitSystem) -> String {
    tables::text(&tables::checks(checks, units))
}

/// `stickslip concepts`.
pub fn run_concepts(a: &ConceptsArgs, units: UnitSystem) -> Result<(), CliError> {
    let (loaded, mech) = prepare(&a.catalogs.over(&a.study)?)?;
    let study = &loaded.study;
    let cat = study.catalogs.clone();
    check_catalogs(&study.concepts, &cat, &loaded.origin)?;
    let r = concepts::evaluate_with(study, &mech, &cat, &study.concepts)?;
    if a.json {
        return emitln(&to_json(&r)?);
    }
    emit(&render_concepts(&loaded, &r, units))
}

/// The human output of `stickslip concepts`.
pub fn render_concepts(loaded: &Loaded, r: &concepts::ConceptResults, units: UnitSystem) -> String {
    let mut out = format!("{} — concepts\n({})\n\n", loaded.study.name, loaded.origin);
    let q = &r.requirements;
    let _ = writeln!(
        out,
        "Requirement: {} at the PDM's install depth {}, surface torque {}, {:.1} rpm, {} ({}).",
        crate::present::units::pair(q.torque_at_install_depth_nm, Quantity::Torque, units),
        show(q.install_depth_m, Quantity::Length, units),
        show(q.surface_torque_nm, Quantity::Torque, units),
        q.required_rpm,
        show(q.power_w, Quantity::Power, units),
        text::requirement_source(q.torque_source, q.speed_source, units)
    );
    let with_tool = r
        .concepts
        .first()
        .map(|c| c.connections_with_tool)
        .unwrap_or(0);
    let per_trip = r
        .concepts
        .first()
        .map(|c| c.connections_per_trip)
        .unwrap_or(0);
    let _ = writeln!(
        out,
        "Slip interval: {} ({}) to {} ({}), {}: {with_tool} of the trip's {per_trip} connections of {} stands are in it; rig rate {:.0} USD/day.\n",
        show(r.interval.top_md_m, Quantity::Length, units),
        text::interval_end(r.interval.top_from),
        show(r.interval.bottom_md_m, Quantity::Length, units),
        text::interval_end(r.interval.bottom_from),
        show(r.interval.length_m, Quantity::Length, units),
        show(r.stand_length_m, Quantity::Length, units),
        r.rig_rate_usd_per_day
    );
    for c in &r.concepts {
        let _ = writeln!(
            out,
            "{} — {}",
            c.name,
            if c.feasible {
                "works"
            } else {
                "does NOT work as set"
            }
        );
        out.push_str(&checks_table(&c.checks, units));
        let _ = writeln!(
            out,
            "Added per connection {:.0} s over {} connections: {:.2} h; installation {:.2} h per trip; {:.0} USD per trip; gross weight {:.0} kg.",
            c.added_seconds_per_connection, c.connections_with_tool, c.added_hours_per_trip, c.installation_hours_per_trip, c.added_cost_per_trip_usd, c.gross_weight_kg
        );
        for line in text::concept_details(c, r, loaded.study.restore_fraction, units) {
            let _ = writeln!(out, "  · {line}");
        }
        out.push('\n');
    }
    for f in &r.findings {
        let _ = writeln!(out, "Note: {}", text::concept_finding(f, units));
    }
    // the report's table of the rotating IRN's connection, as text
    if let Some(irn) = r.rotating_irn() {
        out.push_str(&tables::text(&tables::irn_sequence(&irn.sequence)));
    }
    out
}

/// The fixed motor, pump, liner and flow against the catalogues.
fn check_catalogs(s: &ConceptSettings, cat: &Catalogs, origin: &str) -> Result<(), CliError> {
    let c = Checker::new(origin, None);
    crate::input::concepts::check_against_catalogs(&c, s, cat);
    let (_, warnings) = c
        .finish(Some(()))
        .map_err(|d| CliError::Input(InputError::from(d)))?;
    super::print_warnings(&warnings);
    Ok(())
}

/// Apply the pump-size flags to the settings, each checked against the envelope of the
/// setting it replaces and named by its flag.
fn apply_flags(a: &PumpSizeArgs, s: &mut ConceptSettings) -> Result<(), CliError> {
    let c = Checker::new("the command line", None);
    let range = |key: &str| crate::input::envelope::lookup(key);
    let check = |flag: &str, key: &str, v: f64, shown: &str| match range(key) {
        Some(r) => c.in_range(flag, v, shown, r),
        None => Some(v),
    };
    let p = &mut s.pdm;
    if let Some(n) = a.motors {
        if check(
            "--motors",
            "concepts.pdm_tool.motors",
            n as f64,
            &n.to_string(),
        )
        .is_some()
        {
            p.motors = Some(n);
        }
    }
    if let Some(i) = a.ratio {
        p.gear_ratio = check("--ratio", "concepts.pdm_tool.gear_ratio", i, &i.to_string());
    }
    if let Some(e) = a.efficiency {
        if let Some(e) = check(
            "--efficiency",
            "concepts.pdm_tool.gear_efficiency",
            e,
            &e.to_string(),
        ) {
            p.gear_efficiency = e;
        }
    }
    if let Some(f) = &a.flow {
        p.flow = c
            .quantity("--flow", f, Kind::Flow)
            .and_then(|q| check("--flow", "concepts.pdm_tool.flow", q, &format!("\"{f}\"")));
    }
    if let Some(arrangement) = a.arrangement {
        p.arrangement = Some(arrangement.into());
    }
    if let Some(m) = &a.motor {
        p.motor = Some(m.clone());
    }
    if let Some(n) = a.pumps {
        if check(
            "--pumps",
            "concepts.pdm_tool.pumps",
            n as f64,
            &n.to_string(),
        )
        .is_some()
        {
            p.pumps = Some(n);
        }
    }
    if let Some(l) = &a.liner {
        p.liner = c
            .quantity("--liner", l, Kind::Length)
            .and_then(|d| check("--liner", "concepts.pdm_tool.liner", d, &format!("\"{l}\"")));
    }
    if let Some(v) = a.spm {
        p.spm = check("--spm", "concepts.pdm_tool.spm", v, &v.to_string());
    }
    if !c.failed() && p.motors.is_some() != p.gear_ratio.is_some() {
        c.invalid::<()>("a fixed PDM stack needs both --motors N and --ratio I (or both in the study); give neither to search the design space");
    }
    let (_, warnings) = c
        .finish(Some(()))
        .map_err(|d| CliError::Input(InputError::from(d)))?;
    super::print_warnings(&warnings);
    Ok(())
}

fn sizing_line(s: &Sizing, units: UnitSystem) -> [String; 10] {
    [
        s.motor.clone(),
        format!("{}", s.motors),
        s.arrangement.as_str().to_string(),
        format!("{:.1}", s.gear_ratio),
        number(s.motor_flow_m3_s, Quantity::Flow, units),
        number(s.output_torque_nm, Quantity::Torque, units),
        format!("{:.1}", s.output_rpm),
        format!(
            "{} x {} @ {:.0}",
            s.pumps,
            show(s.liner_m, Quantity::Diameter, units),
            s.spm
        ),
        text::margin(s.min_margin),
        text::check_label(s.limiting_factor).to_string(),
    ]
}

/// `stickslip pump-size`.
pub fn run_pump_size(a: &PumpSizeArgs, units: UnitSystem) -> Result<(), CliError> {
    let (loaded, mech) = prepare(&a.catalogs.over(&a.study)?)?;
    let study = &loaded.study;
    let mut settings = study.concepts.clone();
    apply_flags(a, &mut settings)?;
    let cat = study.catalogs.clone();
    check_catalogs(&settings, &cat, &loaded.origin)?;
    let envelope = match settings.requirement_basis {
        concepts::RequirementBasis::Interval => {
            let interval = concepts::slip_interval(study, &mech, &settings)?;
            Some(concepts::speed_envelope(
                study,
                &interval,
                settings.pdm.install_depth,
                concepts::ENVELOPE_SAMPLES,
            )?)
        }
        concepts::RequirementBasis::TotalDepth => None,
    };
    let (req, requirements) = concepts::requirement(study, &mech, &settings, envelope.as_ref())?;
    let (sizing, search) = concepts::pdm_tool::size_pdm_tool(&cat, &settings, &req, a.top.max(1))?;
    if a.json {
        let mut v = serde_json::to_value(&sizing).map_err(|e| CliError::Internal(e.to_string()))?;
        if let (Some(map), Some(found)) = (v.as_object_mut(), &search) {
            let extra = serde_json::json!({
                "evaluated": found.evaluated,
                "feasible_count": found.feasible,
                "failure": found.failure,
                "reason": found.failure.as_ref().map(|f| text::search_failure(f, UnitSystem::Si)),
                "search_limiting_factor": found.failure.as_ref().map(|f| f.limiting_factor),
                "ranked": found.ranked,
                "tally": found.tally,
            });
            if let Some(e) = extra.as_object() {
                for (k, val) in e {
                    map.insert(k.clone(), val.clone());
                }
            }
        }
        return emitln(&to_json(&v)?);
    }
    let mut out = format!(
        "{} — PDM tool and pump sizing\n({})\n\n",
        study.name, loaded.origin
    );
    let _ = writeln!(
        out,
        "Requirement: {} at {} MD, {:.1} rpm, {} ({}).\n",
        show(req.torque, Quantity::Torque, units),
        show(requirements.install_depth_m, Quantity::Length, units),
        requirements.required_rpm,
        show(requirements.power_w, Quantity::Power, units),
        text::requirement_source(requirements.torque_source, requirements.speed_source, units)
    );
    if let Some(found) = &search {
        let _ = writeln!(out, "Searched {} configurations (motor, count, parallel/series, gear ratio, flow; pumps chosen for each): {} feasible.", found.evaluated, found.feasible);
        if let Some(f) = &found.failure {
            let _ = writeln!(
                out,
                "Nothing is feasible: {}.\nClosest configuration:",
                text::search_failure(f, units)
            );
        } else {
            let flow_head = format!(
                "{}/motor",
                crate::present::units::unit(Quantity::Flow, units).symbol
            );
            let torque_head = format!(
                "torque {}",
                crate::present::units::unit(Quantity::Torque, units).symbol
            );
            let mut t = Table::new([
                "motor",
                "N",
                "arrangement",
                "ratio",
                flow_head.as_str(),
                torque_head.as_str(),
                "rpm",
                "pumps",
                "min margin",
                "binding",
            ]);
            for s in &found.ranked {
                t.row(sizing_line(s, units));
            }
            out.push_str(&t.render());
            let _ = writeln!(
                out,
                "min margin: the smallest margin of the checks; it leaves out the pump flow while that passes, since the pump speed is chosen to just meet the flow (its margin is the rounding of the speed)."
            );
            let _ = writeln!(out, "\nBest:");
        }
    }
    let s = &sizing;
    let _ = writeln!(
        out,
        "{} x {} ({}) on a {:.2}:1 planetary (η = {:.2}): {} at {:.1} rpm ({}), {} per motor, {} total, standpipe {}.",
        s.motors,
        s.motor,
        s.arrangement.as_str(),
        s.gear_ratio,
        s.gear_efficiency,
        show(s.output_torque_nm, Quantity::Torque, units),
        s.output_rpm,
        show(s.power_w, Quantity::Power, units),
        show(s.motor_flow_m3_s, Quantity::Flow, units),
        show(s.total_flow_m3_s, Quantity::Flow, units),
        show(s.standpipe_pressure_pa, Quantity::Pressure, units)
    );
    let _ = writeln!(
        out,
        "Pumps: {} x {} with {} liners at {:.0} spm: {}.",
        s.pumps,
        s.pump,
        show(s.liner_m, Quantity::Diameter, units),
        s.spm,
        show(s.pump_flow_m3_s, Quantity::Flow, units)
    );
    out.push_str(&checks_table(&s.checks, units));
    let _ = writeln!(
        out,
        "{} — limiting factor: {}.",
        if s.feasible {
            "Feasible"
        } else {
            "NOT feasible"
        },
        text::check_label(s.limiting_factor)
    );
    for w in &s.warnings {
        let _ = writeln!(out, "warning: {}", text::sizing_warning(w, units));
    }
    emit(&out)
}

/// `stickslip catalog motors|pumps`.
pub fn run_catalog(a: &CatalogCmdArgs) -> Result<(), CliError> {
    use crate::units::{M3_PER_GAL, M_PER_IN, PA_PER_PSI};
    let cat = a.catalogs.load()?;
    let gpm = |q: f64| q / M3_PER_GAL * 60.0;
    let psi = |p: f64| p / PA_PER_PSI;
    match a.kind {
        CatalogKind::Motors => {
            if a.json {
                return emitln(&to_json(&cat.motors)?);
            }
            let mut t = Table::new([
                "motor",
                "OD in",
                "flow gpm",
                "rev/gal",
                "no-load psi",
                "op. Δp psi",
                "op. torque N·m",
                "power kW",
                "max Δp psi",
                "max torque N·m",
            ]);
            for m in &cat.motors {
                t.row([
                    m.name.clone(),
                    format!("{:.2}", m.od / M_PER_IN),
                    format!("{:.0}–{:.0}", gpm(m.flow_min), gpm(m.flow_max)),
                    format!(
                        "{:.3}",
                        m.speed_per_flow / (2.0 * std::f64::consts::PI) * M3_PER_GAL
                    ),
                    format!("{:.0}", psi(m.no_load_pressure_drop)),
                    format!("{:.0}", psi(m.operational_pressure)),
                    format!("{:.0}", m.operational_torque),
                    format!("{:.1}", m.operational_power / 1e3),
                    format!("{:.0}", psi(m.maximum_pressure)),
                    format!("{:.0}", m.maximum_torque),
                ]);
            }
            emit(&t.render())?;
            for m in &cat.motors {
                emitln(&format!("  {}: {}", m.name, m.source))?;
            }
        }
        CatalogKind::Pumps => {
            if a.json {
                return emitln(&to_json(&cat.pumps)?);
            }
            for p in &cat.pumps {
                emitln(&format!(
                    "{}: {} cylinders, {:.1} in stroke, {:.0} hp rated input at {:.0} spm, η_mech {:.2}, η_vol {:.2}{}",
                    p.name,
                    p.cylinders,
                    p.stroke / M_PER_IN,
                    p.rated_input_power / crate::units::W_PER_HP,
                    p.rated_spm,
                    p.mechanical_efficiency,
                    p.volumetric_efficiency,
                    p.valve_life_flow.map(|v| format!(", valve life reduced over {:.0} gpm", gpm(v))).unwrap_or_default()
                ))?;
                let mut t = Table::new([
                    "liner in",
                    "gal/stroke",
                    "n·π/4·D²·L gal",
                    "max discharge psi",
                    "gpm at rated spm",
                ]);
                for l in &p.liners {
                    t.row([
                        format!("{:.3}", l.diameter / M_PER_IN),
                        format!("{:.3}", l.volume_per_stroke / M3_PER_GAL),
                        format!(
                            "{:.3}",
                            displacement_per_stroke(p.cylinders, l.diameter, p.stroke) / M3_PER_GAL
                        ),
                        format!("{:.0}", psi(l.max_discharge_pressure)),
                        format!(
                            "{:.0}",
                            gpm(crate::concepts::pdm_tool::pump_flow(p, l, p.rated_spm, 1))
                        ),
                    ]);
                }
                emit(&t.render())?;
                emitln(&format!("  source: {}", p.source))?;
            }
        }
    }
    Ok(())
}
