//! `stickslip concepts`, `stickslip pump-size` and `stickslip catalog`.

use std::fmt::Write as _;
use std::path::PathBuf;

use clap::{Args, ValueEnum};

use super::output::Table;
use super::{to_json, CliError, StudyArgs};
use crate::concepts::catalog::{displacement_per_stroke, Catalogs};
use crate::concepts::pdm_tool::{Arrangement, Sizing};
use crate::concepts::{self, Check, ConceptError, ConceptSettings};
use crate::input::{Checker, Study};
use crate::units::{Kind, M3_PER_GAL, M_PER_IN, NM_PER_FTLBF, PA_PER_PSI};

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
    fn load(&self) -> Result<Catalogs, CliError> {
        Ok(Catalogs::load(
            self.motor_catalog.as_deref(),
            self.pump_catalog.as_deref(),
        )?)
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
    #[arg(long, value_name = "N")]
    pub motors: Option<u32>,
    /// Planetary gear ratio of a fixed stack, at least 1 (with --motors).
    #[arg(long, value_name = "I")]
    pub ratio: Option<f64>,
    /// Flow through each motor, e.g. "285 gpm" (default: the catalogue's operating flow).
    #[arg(long, value_name = "FLOW")]
    pub flow: Option<String>,
    /// Motor arrangement (default: parallel for a fixed stack, both in a search).
    #[arg(long, value_enum)]
    pub arrangement: Option<Arrangement>,
    /// Motor by catalogue name (default: the first, or all in a search).
    #[arg(long, value_name = "NAME")]
    pub motor: Option<String>,
    /// Number of mud pumps (default: the fewest of the rig's that work).
    #[arg(long, value_name = "N")]
    pub pumps: Option<u32>,
    /// Pump liner diameter, e.g. "6.75 in" (default: chosen).
    #[arg(long, value_name = "DIAMETER")]
    pub liner: Option<String>,
    /// Pump speed in strokes per minute (default: the flow needed, rounded up).
    #[arg(long, value_name = "SPM")]
    pub spm: Option<f64>,
    /// Planetary gear efficiency in (0, 1].
    #[arg(long, value_name = "ETA")]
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

fn err(e: ConceptError) -> CliError {
    match e {
        ConceptError::Input(i) => CliError::Input(i),
        ConceptError::Model(m) => CliError::Study(m),
    }
}

fn prepare(
    study: &StudyArgs,
) -> Result<(Study, crate::mechanics::MechanicsResult, ConceptSettings), CliError> {
    let study = study.load()?;
    let settings = concepts::settings(&study)?;
    let mech = crate::mechanics::analyse(&study).map_err(CliError::Study)?;
    Ok((study, mech, settings))
}

fn margin(c: &Check) -> String {
    match c.margin {
        Some(m) => format!("{:+.1} %", m * 100.0),
        None => "—".to_string(),
    }
}

fn num(v: f64, unit: &str) -> String {
    match unit {
        "N·m" => format!("{v:.0}"),
        "rpm" | "gpm" | "psi" | "kW" | "spm" => format!("{v:.1}"),
        _ => format!("{v:.2}"),
    }
}

fn checks_table(checks: &[Check]) -> String {
    let mut t = Table::new(["check", "requirement", "capacity", "unit", "margin", "pass"]);
    for c in checks {
        t.row([
            c.name.clone(),
            num(c.requirement, &c.unit),
            num(c.capacity, &c.unit),
            c.unit.clone(),
            margin(c),
            if c.pass { "yes".into() } else { "NO".into() },
        ]);
    }
    t.render()
}

/// `stickslip concepts`.
pub fn run_concepts(a: &ConceptsArgs) -> Result<(), CliError> {
    let (study, mech, settings) = prepare(&a.study)?;
    let cat = a.catalogs.load()?;
    let r = concepts::evaluate_with(&study, &mech, &cat, &settings).map_err(err)?;
    if a.json {
        println!("{}", to_json(&r)?);
        return Ok(());
    }
    let mut out = format!("{} — concepts\n({})\n\n", study.name, study.origin);
    let q = &r.requirements;
    let _ = writeln!(
        out,
        "Requirement: {:.0} N·m ({:.2} kft·lbf) at the PDM's install depth {:.0} m, surface torque {:.0} N·m, {:.1} rpm, {:.0} kW ({}).",
        q.torque_at_install_depth_nm,
        q.torque_at_install_depth_nm / NM_PER_FTLBF / 1e3,
        q.install_depth_m,
        q.surface_torque_nm,
        q.required_rpm,
        q.power_kw,
        q.source
    );
    let _ = writeln!(
        out,
        "Slip interval: {:.0} m ({}) to {:.0} m ({}), {:.0} m: {} connections of {:.1} m stands at {:.0} USD/day.\n",
        r.interval.top_md_m,
        r.interval.top_from,
        r.interval.bottom_md_m,
        r.interval.bottom_from,
        r.interval.length_m,
        r.concepts.first().map(|c| c.connections_per_trip).unwrap_or(0),
        r.stand_length_m,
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
        out.push_str(&checks_table(&c.checks));
        let _ = writeln!(
            out,
            "Added per connection {:.0} s; {} connections: {:.2} h, {:.0} USD per trip; installation {:.2} h per trip; gross weight {:.0} kg.",
            c.added_seconds_per_connection, c.connections_per_trip, c.added_hours_per_trip, c.added_cost_per_trip_usd, c.installation_hours_per_trip, c.gross_weight_kg
        );
        for n in &c.notes {
            let _ = writeln!(out, "  · {n}");
        }
        out.push('\n');
    }
    let mut t = Table::new([
        "step of the rotating-IRN connection (section 7.3)",
        "top drive rpm",
        "RKB rpm",
        "duration s",
        "added s",
    ]);
    for s in &r.rotating_irn.sequence {
        t.row([
            s.step.clone(),
            s.top_drive_rpm
                .map(|v| format!("{v:.0}"))
                .unwrap_or_else(|| "—".into()),
            format!("{:.0}", s.rkb_rpm),
            s.duration_s
                .map(|v| format!("{v:.1}"))
                .unwrap_or_else(|| "as today".into()),
            format!("{:.1}", s.added_s),
        ]);
    }
    out.push_str(&t.render());
    print!("{out}");
    Ok(())
}

/// Apply the pump-size flags to the settings (each checked, naming the flag).
fn apply_flags(a: &PumpSizeArgs, s: &mut ConceptSettings) -> Result<(), CliError> {
    let c = Checker {
        origin: "command line",
    };
    let p = &mut s.pdm;
    if let Some(n) = a.motors {
        if n == 0 || n > 64 {
            return Err(c
                .field_error("--motors", n, "expected 1 to 64 motors")
                .into());
        }
        p.motors = Some(n);
    }
    if let Some(i) = a.ratio {
        p.gear_ratio = Some(concepts::check_gear_ratio(&c, "--ratio", i)?);
    }
    if let Some(e) = a.efficiency {
        p.gear_efficiency = c.number_in("--efficiency", e, 0.0, 1.0, true)?;
    }
    if let Some(f) = &a.flow {
        p.flow = Some(c.positive("--flow", f, Kind::Flow)?);
    }
    if a.arrangement.is_some() {
        p.arrangement = a.arrangement;
    }
    if let Some(m) = &a.motor {
        p.motor = Some(m.clone());
    }
    if let Some(n) = a.pumps {
        if n == 0 || n > 64 {
            return Err(c.field_error("--pumps", n, "expected 1 to 64 pumps").into());
        }
        p.pumps = Some(n);
    }
    if let Some(l) = &a.liner {
        p.liner = Some(c.positive("--liner", l, Kind::Length)?);
    }
    if let Some(v) = a.spm {
        if !(v.is_finite() && v > 0.0) {
            return Err(c
                .field_error("--spm", v, "expected strokes per minute greater than zero")
                .into());
        }
        p.spm = Some(v);
    }
    Ok(())
}

fn sizing_line(s: &Sizing) -> [String; 10] {
    [
        s.motor.clone(),
        format!("{}", s.motors),
        s.arrangement.as_str().to_string(),
        format!("{:.1}", s.gear_ratio),
        format!("{:.0}", s.motor_flow_gpm),
        format!("{:.0}", s.output_torque_nm),
        format!("{:.1}", s.output_rpm),
        format!("{} x {:.2} in @ {:.0}", s.pumps, s.liner_in, s.spm),
        s.min_margin
            .map(|m| format!("{:+.1} %", m * 100.0))
            .unwrap_or_else(|| "—".into()),
        s.limiting_factor.clone(),
    ]
}

/// `stickslip pump-size`.
pub fn run_pump_size(a: &PumpSizeArgs) -> Result<(), CliError> {
    let (study, mech, mut settings) = prepare(&a.study)?;
    apply_flags(a, &mut settings)?;
    let cat = a.catalogs.load()?;
    let envelope = match settings.requirement_basis {
        concepts::RequirementBasis::Interval => {
            let interval = concepts::slip_interval(&study, &mech, &settings).map_err(err)?;
            Some(
                concepts::speed_envelope(
                    &study,
                    &interval,
                    settings.pdm.install_depth,
                    concepts::ENVELOPE_SAMPLES,
                )
                .map_err(err)?,
            )
        }
        concepts::RequirementBasis::TotalDepth => None,
    };
    let (req, requirements) =
        concepts::requirement(&study, &mech, &settings, envelope.as_ref()).map_err(err)?;
    let (sizing, search) =
        concepts::size_pdm_tool(&cat, &settings, &req, &study.origin, a.top.max(1)).map_err(err)?;
    if a.json {
        let mut v = serde_json::to_value(&sizing).map_err(|e| CliError::Internal(e.to_string()))?;
        if let (Some(map), Some(found)) = (v.as_object_mut(), &search) {
            let extra = serde_json::json!({
                "evaluated": found.evaluated,
                "feasible_count": found.feasible,
                "reason": found.reason,
                "search_limiting_factor": found.limiting_factor,
                "ranked": found.ranked,
                "tally": found.tally,
            });
            if let Some(e) = extra.as_object() {
                for (k, val) in e {
                    map.insert(k.clone(), val.clone());
                }
            }
        }
        println!("{}", to_json(&v)?);
        return Ok(());
    }
    let mut out = format!(
        "{} — PDM tool and pump sizing\n({})\n\n",
        study.name, study.origin
    );
    let _ = writeln!(
        out,
        "Requirement: {:.0} N·m at {:.0} m MD, {:.1} rpm, {:.0} kW ({}).\n",
        req.torque,
        requirements.install_depth_m,
        requirements.required_rpm,
        requirements.power_kw,
        requirements.source
    );
    if let Some(found) = &search {
        let _ = writeln!(out, "Searched {} configurations (motor, count, parallel/series, gear ratio, flow; pumps chosen for each): {} feasible.", found.evaluated, found.feasible);
        if let Some(r) = &found.reason {
            let _ = writeln!(out, "Nothing is feasible: {r}.\nClosest configuration:");
        } else {
            let mut t = Table::new([
                "motor",
                "N",
                "arrangement",
                "ratio",
                "gpm/motor",
                "torque N·m",
                "rpm",
                "pumps",
                "min margin",
                "binding",
            ]);
            for s in &found.ranked {
                t.row(sizing_line(s));
            }
            out.push_str(&t.render());
            let _ = writeln!(out, "\nBest:");
        }
    }
    let s = &sizing;
    let _ = writeln!(
        out,
        "{} x {} ({}) on a {:.2}:1 planetary (η = {:.2}): {:.0} N·m at {:.1} rpm ({:.0} kW), {:.0} gpm per motor, {:.0} gpm total, standpipe {:.0} psi.",
        s.motors, s.motor, s.arrangement.as_str(), s.gear_ratio, s.gear_efficiency, s.output_torque_nm, s.output_rpm, s.power_kw, s.motor_flow_gpm, s.total_flow_gpm, s.standpipe_pressure_psi
    );
    let _ = writeln!(
        out,
        "Pumps: {} x {} with {:.3} in liners at {:.0} spm: {:.0} gpm.",
        s.pumps, s.pump, s.liner_in, s.spm, s.pump_flow_gpm
    );
    out.push_str(&checks_table(&s.checks));
    let _ = writeln!(
        out,
        "{} — limiting factor: {}.",
        if s.feasible {
            "Feasible"
        } else {
            "NOT feasible"
        },
        s.limiting_factor
    );
    for w in &s.warnings {
        let _ = writeln!(out, "warning: {w}");
    }
    print!("{out}");
    Ok(())
}

/// `stickslip catalog motors|pumps`.
pub fn run_catalog(a: &CatalogCmdArgs) -> Result<(), CliError> {
    let cat = a.catalogs.load()?;
    let gpm = |q: f64| q / M3_PER_GAL * 60.0;
    let psi = |p: f64| p / PA_PER_PSI;
    match a.kind {
        CatalogKind::Motors => {
            if a.json {
                println!("{}", to_json(&cat.motors)?);
                return Ok(());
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
            print!("{}", t.render());
            for m in &cat.motors {
                println!("  {}: {}", m.name, m.source);
            }
        }
        CatalogKind::Pumps => {
            if a.json {
                println!("{}", to_json(&cat.pumps)?);
                return Ok(());
            }
            for p in &cat.pumps {
                println!(
                    "{}: {} cylinders, {:.1} in stroke, {:.0} hp rated input at {:.0} spm, η_mech {:.2}, η_vol {:.2}{}",
                    p.name,
                    p.cylinders,
                    p.stroke / M_PER_IN,
                    p.rated_input_power / crate::units::W_PER_HP,
                    p.rated_spm,
                    p.mechanical_efficiency,
                    p.volumetric_efficiency,
                    p.valve_life_flow.map(|v| format!(", valve life reduced over {:.0} gpm", gpm(v))).unwrap_or_default()
                );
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
                print!("{}", t.render());
                println!("  source: {}", p.source);
            }
        }
    }
    Ok(())
}
