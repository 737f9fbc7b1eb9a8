//! `stickslip simulate`: the dynamic connection simulator.

use std::fmt::Write as _;
use std::io::IsTerminal as _;
use std::path::PathBuf;

use clap::{Args, ValueEnum};

use super::output::{write_atomic, Table};
use super::{emit, emitln, to_json, CliError, StudyArgs, UnitSystem};
use crate::domain::Study;
use crate::input::{InputError, Loaded};
use crate::simulation::{
    self, Jonswap, Rotation, RunResult, RunSpec, Sea, StopPhase, SweepResult, TrappedTorque,
};
use crate::units::{parse_quantity, Kind};

/// Which heave drives the top.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, ValueEnum)]
pub enum SeaKind {
    /// the study's regular wave (eq. 5.22), starting at a crest
    #[default]
    Regular,
    /// an irregular sea from a JONSWAP spectrum (Hs, Tp, γ, seed)
    Jonswap,
}

/// The start state without rotation.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, ValueEnum)]
pub enum TrappedTorqueArg {
    /// untwisted at rest: the torque released before the slips were set
    #[default]
    Released,
    /// at rest but twisted by the kinetic wall-friction torque of off-bottom rotation
    Kept,
}

impl From<TrappedTorqueArg> for TrappedTorque {
    fn from(a: TrappedTorqueArg) -> Self {
        match a {
            TrappedTorqueArg::Released => TrappedTorque::Released,
            TrappedTorqueArg::Kept => TrappedTorque::Kept,
        }
    }
}

#[derive(Args, Debug)]
pub struct SimulateArgs {
    #[command(flatten)]
    pub study: StudyArgs,
    /// Top-drive speed [rpm] (0: no rotation).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub rpm: f64,
    /// Rotation pattern: `constant`, `none`, or `stop:LENGTH@PHASE` — one stop of LENGTH
    /// (e.g. 6s) centred on PHASE = msl (rig going up through mean sea level), msl-down,
    /// crest or trough, after the first heave period.
    #[arg(long, default_value = "constant", value_name = "PATTERN")]
    pub rotation: String,
    /// Simulated time per connection.
    #[arg(
        long,
        default_value = "120 s",
        value_name = "TIME",
        allow_hyphen_values = true
    )]
    pub duration: String,
    /// Heave: the study's regular wave or a JONSWAP irregular sea.
    #[arg(long, value_enum, default_value_t = SeaKind::Regular)]
    pub sea: SeaKind,
    /// Significant wave height for --sea jonswap (default: the study's simulation.jonswap).
    #[arg(long, value_name = "LENGTH", allow_hyphen_values = true)]
    pub hs: Option<String>,
    /// Peak period for --sea jonswap.
    #[arg(long, value_name = "TIME", allow_hyphen_values = true)]
    pub tp: Option<String>,
    /// Peak enhancement factor γ for --sea jonswap.
    #[arg(long, allow_negative_numbers = true)]
    pub gamma: Option<f64>,
    /// Seed of the random phases for --sea jonswap.
    #[arg(long)]
    pub seed: Option<u64>,
    /// Run N irregular-sea connections (seeds SEED, SEED+1, …) and print their statistics.
    #[arg(long, value_name = "N")]
    pub connections: Option<usize>,
    /// Sweep the top-drive speed FROM:TO:STEP [rpm] and compare with eq. 5.30.
    #[arg(long, value_name = "FROM:TO:STEP")]
    pub sweep_rpm: Option<String>,
    /// Apply the rotation at this measured depth instead of at the top: a downhole drive
    /// such as the PDM tool at its install depth (`concepts.pdm_tool.install_depth`) turns
    /// the string below it while the string above hangs in the slips without turning.
    #[arg(long, value_name = "DEPTH", allow_hyphen_values = true)]
    pub drive_md: Option<String>,
    /// Start state without rotation: `released` (the string untwisted at rest) or `kept`
    /// (still twisted by the off-bottom rotation's kinetic friction torque when the slips
    /// were set).
    #[arg(long, value_enum, default_value_t = TrappedTorqueArg::Released)]
    pub trapped_torque: TrappedTorqueArg,
    /// Write the time series (SI) of a single run as CSV to FILE.
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Print the result as JSON (SI units).
    #[arg(long)]
    pub json: bool,
}

fn flag_error(
    _study: &Study,
    flag: &str,
    value: impl std::fmt::Display,
    problem: impl Into<String>,
) -> CliError {
    CliError::Input(InputError::field("the command line", flag, value, problem))
}

/// `stop:6s@msl` → (length [s], phase).
fn parse_rotation(study: &Study, text: &str, speed: f64) -> Result<Rotation, CliError> {
    let t = text.trim();
    match t {
        "none" => return Ok(Rotation::None),
        "constant" if speed > 0.0 => return Ok(Rotation::Constant { speed }),
        "constant" => return Ok(Rotation::None),
        _ => {}
    }
    let Some(rest) = t.strip_prefix("stop:") else {
        return Err(flag_error(
            study,
            "--rotation",
            format!("\"{text}\""),
            "expected `constant`, `none` or `stop:LENGTH@PHASE`, e.g. stop:6s@msl",
        ));
    };
    let (length, phase) = rest.split_once('@').unwrap_or((rest, "msl"));
    let length = parse_quantity(length, Kind::Time).map_err(|e| {
        flag_error(
            study,
            "--rotation",
            format!("\"{text}\""),
            format!("the stop length: {e}"),
        )
    })?;
    let phase = match phase.trim() {
        "msl" | "msl-up" => StopPhase::MeanSeaLevel,
        "msl-down" => StopPhase::MeanSeaLevelDown,
        "crest" => StopPhase::Crest,
        "trough" => StopPhase::Trough,
        other => {
            return Err(flag_error(
                study,
                "--rotation",
                format!("\"{text}\""),
                format!("unknown phase `{other}`: expected msl, msl-down, crest or trough"),
            ))
        }
    };
    if speed <= 0.0 {
        return Err(flag_error(
            study,
            "--rpm",
            speed * 30.0 / std::f64::consts::PI,
            "a rotation stop needs a top-drive speed above zero, e.g. --rpm 140",
        ));
    }
    Ok(Rotation::Stop {
        speed,
        length,
        phase,
    })
}

/// `0:220:10` → [0, 10, …, 220].
fn parse_sweep(study: &Study, text: &str) -> Result<Vec<f64>, CliError> {
    let bad = |problem: &str| {
        flag_error(
            study,
            "--sweep-rpm",
            format!("\"{text}\""),
            problem.to_string(),
        )
    };
    let parts: Vec<&str> = text.split(':').collect();
    if parts.len() != 3 {
        return Err(bad("expected FROM:TO:STEP in rpm, e.g. 0:220:10"));
    }
    let mut v = [0.0; 3];
    for (slot, p) in v.iter_mut().zip(&parts) {
        *slot = p
            .trim()
            .parse::<f64>()
            .map_err(|_| bad("expected three numbers FROM:TO:STEP in rpm, e.g. 0:220:10"))?;
    }
    let [from, to, step] = v;
    if !(from >= 0.0 && to >= from && step > 0.0 && from.is_finite() && to.is_finite()) {
        return Err(bad("expected 0 ≤ FROM ≤ TO and STEP > 0"));
    }
    let count = ((to - from) / step + 1e-9).floor() as usize + 1;
    if count > 1000 {
        return Err(bad("more than 1000 cases: use a larger STEP"));
    }
    Ok((0..count).map(|k| from + k as f64 * step).collect())
}

fn run_spec(
    a: &SimulateArgs,
    study: &Study,
    settings: &simulation::SimulationSettings,
) -> Result<RunSpec, CliError> {
    let duration = parse_quantity(&a.duration, Kind::Time).map_err(|e| {
        flag_error(
            study,
            "--duration",
            format!("\"{}\"", a.duration),
            e.to_string(),
        )
    })?;
    if !a.rpm.is_finite() || a.rpm < 0.0 {
        return Err(flag_error(study, "--rpm", a.rpm, "must be zero or more"));
    }
    if a.rpm > 1000.0 {
        return Err(flag_error(
            study,
            "--rpm",
            a.rpm,
            "is above 1000 rpm: no top drive turns a drill string that fast",
        ));
    }
    let speed = a.rpm * std::f64::consts::PI / 30.0;
    let rotation = parse_rotation(study, &a.rotation, speed)?;
    let sea = match a.sea {
        SeaKind::Regular => {
            if a.hs.is_some() || a.tp.is_some() || a.gamma.is_some() || a.seed.is_some() {
                return Err(flag_error(
                    study,
                    "--sea",
                    "regular",
                    "--hs, --tp, --gamma and --seed need --sea jonswap",
                ));
            }
            Sea::Regular(study.heave)
        }
        SeaKind::Jonswap => {
            let mut j: Jonswap = settings.jonswap;
            if let Some(h) = &a.hs {
                j.significant_height = parse_quantity(h, Kind::Length)
                    .map_err(|e| flag_error(study, "--hs", format!("\"{h}\""), e.to_string()))?;
            }
            if let Some(t) = &a.tp {
                j.peak_period = parse_quantity(t, Kind::Time)
                    .map_err(|e| flag_error(study, "--tp", format!("\"{t}\""), e.to_string()))?;
            }
            if let Some(g) = a.gamma {
                j.gamma = g;
            }
            if let Some(s) = a.seed {
                j.seed = s;
            }
            Sea::Jonswap(j)
        }
    };
    let mut spec =
        RunSpec::new(duration, rotation, sea).with_trapped_torque(a.trapped_torque.into());
    if let Some(text) = &a.drive_md {
        let md = parse_quantity(text, Kind::Length)
            .map_err(|e| flag_error(study, "--drive-md", format!("\"{text}\""), e.to_string()))?;
        if !(md.is_finite() && md >= 0.0 && md <= study.total_depth) {
            return Err(flag_error(
                study,
                "--drive-md",
                format!("\"{text}\""),
                format!(
                    "expected a measured depth from 0 m (the top) to the bit at {:.1} m",
                    study.total_depth
                ),
            ));
        }
        spec = spec.driven_at(md);
    }
    Ok(spec)
}

/// A progress bar on a terminal (stderr), nothing otherwise.
fn progress_bar(len: usize, what: &str) -> Option<indicatif::ProgressBar> {
    if !std::io::stderr().is_terminal() {
        return None;
    }
    let bar = indicatif::ProgressBar::new(len as u64);
    if let Ok(style) =
        indicatif::ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} ({eta})")
    {
        bar.set_style(style.progress_chars("=> "));
    }
    bar.set_message(what.to_string());
    Some(bar)
}

/// Run `stickslip simulate`.
pub fn run_simulate(a: &SimulateArgs, _units: UnitSystem) -> Result<(), CliError> {
    // the vessel's RAO shapes an irregular sea; no site, catalogue or criteria
    let loaded = a.study.load_reading(crate::input::Reads {
        vessel: true,
        ..crate::input::Reads::WELL
    })?;
    let study = &loaded.study;
    let settings = study.simulation.clone();
    let spec = run_spec(a, study, &settings)?;
    crate::input::simulation::check_run(&spec, &loaded.origin)?;
    let rpms = match &a.sweep_rpm {
        Some(text) => Some(parse_sweep(study, text)?),
        None => None,
    };
    if a.csv.is_some() && (a.sweep_rpm.is_some() || a.connections.is_some()) {
        return Err(flag_error(study, "--csv", a.csv.as_ref().map(|p| p.display().to_string()).unwrap_or_default(), "the time series is written for a single run only (not with --sweep-rpm or --connections)"));
    }
    if a.sweep_rpm.is_some() && a.connections.is_some() {
        return Err(InputError::invalid(
            "the command line",
            "give --sweep-rpm or --connections, not both",
        )
        .into());
    }
    if let Some(rpms) = rpms {
        let bar = progress_bar(rpms.len(), "RPM sweep");
        let tick = || {
            if let Some(b) = &bar {
                b.inc(1);
            }
        };
        let r = simulation::sweep_rpm(study, &settings, &spec, &rpms, &tick)?;
        if let Some(b) = &bar {
            b.finish_and_clear();
        }
        if a.json {
            return emitln(&to_json(&r)?);
        }
        return emit(&render_sweep(&loaded, &r));
    }
    if let Some(count) = a.connections {
        let bar = progress_bar(count, "connections");
        let tick = || {
            if let Some(b) = &bar {
                b.inc(1);
            }
        };
        let r = simulation::connections(study, &settings, &spec, count, &tick)?;
        if let Some(b) = &bar {
            b.finish_and_clear();
        }
        if a.json {
            return emitln(&to_json(&r)?);
        } else {
            let mut out = format!(
                "{} — {} irregular-sea connections of {} s\n({})\n",
                study.name, r.connections, spec.duration, loaded.origin
            );
            let mut t = Table::new(["", "value"]);
            t.row([
                "Elements / time step".to_string(),
                format!("{} / {:.3} ms", r.elements, r.time_step_s * 1e3),
            ]);
            t.row([
                "Heave cycles (all connections)".to_string(),
                format!("{:.0}", r.heave_cycles),
            ]);
            t.row([
                "Axial slips / per heave cycle".to_string(),
                format!("{} / {:.3}", r.axial_slips, r.slips_per_cycle),
            ]);
            t.row([
                "Connections with a slip".to_string(),
                format!("{:.1} %", 100.0 * r.connections_with_slip),
            ]);
            t.row([
                "Largest BHA speed, max / median".to_string(),
                format!(
                    "{:.3} / {:.3} m/s",
                    r.max_bha_axial_velocity_m_s, r.median_max_bha_axial_velocity_m_s
                ),
            ]);
            t.row([
                "Bit torsional stick share".to_string(),
                format!("{:.1} %", 100.0 * r.bit_stick_fraction),
            ]);
            t.row([
                "Largest bit speed".to_string(),
                format!("{:.0} rpm", r.max_bit_rpm),
            ]);
            out.push_str(&t.render());
            return emit(&out);
        }
    }
    let r = simulation::simulate(study, &settings, &spec)?;
    if let Some(path) = &a.csv {
        write_atomic(path, crate::present::csv::time_series(&r.series).as_bytes())?;
    }
    if a.json {
        emitln(&to_json(&r)?)
    } else {
        emit(&render_run(&loaded, &r))
    }
}

fn opt_rpm(v: Option<f64>) -> String {
    v.map(|x| format!("{x:.0}"))
        .unwrap_or_else(|| "none required".into())
}

/// Human summary of one run.
pub fn render_run(loaded: &Loaded, r: &RunResult) -> String {
    let mut out = format!(
        "{} — dynamic connection, {} s\n({})\n",
        loaded.study.name, r.duration_s, loaded.origin
    );
    let sea = match r.sea {
        Sea::Regular(w) => format!("regular wave {:.2} m / {:.1} s", w.height, w.period),
        Sea::Jonswap(j) => format!(
            "JONSWAP Hs {:.2} m, Tp {:.1} s, γ {}, seed {}",
            j.significant_height, j.peak_period, j.gamma, j.seed
        ),
    };
    let rotation = match r.rotation {
        Rotation::None => "no rotation".to_string(),
        Rotation::Constant { .. } => format!("constant {:.0} rpm", r.surface_rpm),
        Rotation::Stop { length, phase, .. } => {
            let (a, b) = r.stop_window_s.unwrap_or((0.0, 0.0));
            format!(
                "{:.0} rpm with a {length} s stop at {phase:?} ({a:.1}–{b:.1} s)",
                r.surface_rpm
            )
        }
    };
    let drive = match r.drive_md_m {
        Some(md) => format!(" applied at {md:.0} m MD (the string above held)"),
        None => String::new(),
    };
    let start = match (r.rotation, r.trapped_torque) {
        (Rotation::None, TrappedTorque::Kept) => ", started with the trapped torque kept",
        _ => "",
    };
    let _ = writeln!(
        out,
        "Sea: {sea}. Rotation: {rotation}{drive}{start}. Friction μ_s {} / μ_k {}.",
        r.friction.static_friction, r.friction.kinetic_friction
    );
    let _ = writeln!(
        out,
        "Model: {} elements (≤ {:.2} m), {}; time step {:.3} ms (stability limit {:.3} ms, axial wave speed {:.0} m/s); statistics after the first {:.0} s.\n",
        r.elements,
        r.element_length_m,
        r.scheme,
        r.time_step_s * 1e3,
        r.stability_limit_s * 1e3,
        r.axial_wave_speed_m_s,
        r.settle_s
    );
    let mut t = Table::new(["", "value"]);
    t.row(["Heave cycles".to_string(), format!("{:.2}", r.heave_cycles)]);
    t.row([
        "Axial slips at the BHA".to_string(),
        format!("{}", r.axial_slips),
    ]);
    t.row([
        "Slips per heave cycle".to_string(),
        format!("{:.3}", r.slips_per_cycle),
    ]);
    t.row([
        "Largest BHA axial speed".to_string(),
        format!("{:.3} m/s", r.max_bha_axial_velocity_m_s),
    ]);
    t.row([
        "Largest deceleration in a slip".to_string(),
        format!("{:.2} m/s²", r.max_bha_deceleration_m_s2),
    ]);
    t.row([
        "Bit torsional stick share".to_string(),
        format!("{:.1} %", 100.0 * r.bit_stick_fraction),
    ]);
    let ratio = r
        .max_bit_rpm_ratio
        .map(|x| format!(" ({x:.2} × surface)"))
        .unwrap_or_default();
    t.row([
        "Largest bit speed".to_string(),
        format!("{:.0} rpm{ratio}", r.max_bit_rpm),
    ]);
    for s in &r.max_torque_by_section {
        t.row([
            format!("Largest torque in {}", s.name),
            format!("{:.0} N·m", s.max_torque_nm),
        ]);
    }
    out.push_str(&t.render());
    if !r.slip_events.is_empty() {
        let mut e = Table::new([
            "Slip",
            "start [s]",
            "size [m]",
            "peak speed [m/s]",
            "peak decel. [m/s²]",
        ]);
        for (i, ev) in r.slip_events.iter().enumerate().take(20) {
            e.row([
                format!("{}", i + 1),
                format!("{:.2}", ev.start_s),
                format!("{:+.3}", ev.size_m),
                format!("{:+.3}", ev.peak_velocity_m_s),
                format!("{:.2}", ev.peak_deceleration_m_s2),
            ]);
        }
        out.push('\n');
        out.push_str(&e.render());
        if r.slip_events.len() > 20 {
            let _ = writeln!(out, "… {} more (see --json)", r.slip_events.len() - 20);
        }
    }
    out
}

/// Human table of the RPM sweep.
pub fn render_sweep(loaded: &Loaded, r: &SweepResult) -> String {
    let mut out = format!(
        "{} — RPM sweep, {} s per case, {} elements, time step {:.3} ms\n({})\n",
        loaded.study.name,
        r.duration_s,
        r.elements,
        r.time_step_s * 1e3,
        loaded.origin
    );
    let mut t = Table::new([
        "rpm",
        "slips/cycle",
        "max BHA speed [m/s]",
        "max decel. [m/s²]",
        "bit stick",
        "max bit rpm",
    ]);
    for p in &r.sweep {
        t.row([
            format!("{:.0}", p.rpm),
            format!("{:.2}", p.slips_per_cycle),
            format!("{:.3}", p.max_bha_axial_velocity_m_s),
            format!("{:.2}", p.max_bha_deceleration_m_s2),
            format!("{:.0} %", 100.0 * p.bit_stick_fraction),
            format!("{:.0}", p.max_bit_rpm),
        ]);
    }
    out.push_str(&t.render());
    let _ = writeln!(
        out,
        "Quasi-static minimum RPM (eq. 5.30, x_crit {:.2} m): T1 {}, T2 {}. Simulated: no axial slip from {} rpm on.",
        r.quasi_static_critical_displacement_m,
        opt_rpm(r.quasi_static_min_rpm_t1),
        opt_rpm(r.quasi_static_min_rpm_t2),
        r.simulated_min_rpm.map(|x| format!("{x:.0}")).unwrap_or_else(|| "— (slips at every swept speed)".into())
    );
    out
}
