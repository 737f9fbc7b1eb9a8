//! `stickslip mechanics`, `sweep`, `profile` and `init`.

use std::fmt::Write as _;
use std::path::PathBuf;

use clap::{Args, Subcommand};

use super::output::{cells, write_atomic, write_new_files, Table};
use super::{emit, emitln, to_json, CliError, StudyArgs, UnitSystem};
use crate::domain::{Study, WindowMethod};
use crate::input::Loaded;
use crate::mechanics::{self, LengthRow, MechanicsResult};
use crate::present::units::{number, show, unit};
use crate::present::{csv, tables, text, Quantity};

#[derive(Args, Debug)]
pub struct MechanicsArgs {
    #[command(flatten)]
    pub study: StudyArgs,
    /// Print every number as one JSON object (SI units).
    #[arg(long)]
    pub json: bool,
}

#[derive(Subcommand, Debug)]
pub enum SweepKind {
    /// x_crit, T1, T2, twist and minimum RPM vs string length (Table 5, Figs. 18, 20).
    Lengths(SweepArgs),
    /// T1 and minimum RPM vs string length for several waves (Table 7, Figs. 21, 22).
    Waves(SweepArgs),
}

#[derive(Args, Debug)]
pub struct SweepArgs {
    #[command(flatten)]
    pub study: StudyArgs,
    /// Also write the table as CSV (SI units) to FILE.
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Print the sweep as JSON (SI units).
    #[arg(long)]
    pub json: bool,
}

#[derive(Args, Debug)]
pub struct ProfileArgs {
    #[command(flatten)]
    pub study: StudyArgs,
    /// Write every step as CSV (SI units) to FILE.
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Print every step as JSON.
    #[arg(long)]
    pub json: bool,
    /// Spacing of the rows printed on the terminal (the CSV and JSON hold every step).
    #[arg(
        long,
        value_name = "LENGTH",
        default_value = "500 m",
        allow_hyphen_values = true
    )]
    pub every: String,
}

#[derive(Args, Debug)]
pub struct InitArgs {
    /// Directory to write into (created if missing).
    pub dir: PathBuf,
    /// Overwrite files that already exist.
    #[arg(long)]
    pub force: bool,
    /// Also write `study.ron`: the base case with every optional section (concepts,
    /// hydraulics, operability, scoring, simulation, sensitivity) at its defaults, 93 ft
    /// stands, each field's unit, plausible range and the default's source in a comment.
    #[arg(long)]
    pub full: bool,
}

fn analyse(study: &Study) -> Result<MechanicsResult, CliError> {
    mechanics::analyse(study).map_err(CliError::from)
}

fn header(loaded: &Loaded, what: &str) -> String {
    format!("{} — {what}\n({})\n", loaded.study.name, loaded.origin)
}

fn method_name(m: WindowMethod) -> &'static str {
    match m {
        WindowMethod::Exact => "exact closed form",
        WindowMethod::ThesisGrid => "thesis 0.05 s grid search",
    }
}

/// The human summary of `stickslip mechanics`.
pub fn render_mechanics(loaded: &Loaded, r: &MechanicsResult, units: UnitSystem) -> String {
    let study = &loaded.study;
    let mut out = header(loaded, "mechanics");
    let (first, second) = match units {
        UnitSystem::Oilfield => ("oilfield", "SI"),
        UnitSystem::Si => ("SI", "oilfield"),
        UnitSystem::Metric => ("metric", "oilfield"),
    };
    let l = |v: f64| show(v, Quantity::Length, units);
    let _ = writeln!(
        out,
        "Well: KOP {}, EOB {}, top of BHA {}, TD {}. Sea: {:.2} m / {:.1} s wave, peak heave velocity {:.3} m/s. μ = {}, buoyancy factor {:.3}.\n",
        l(r.kick_off_md_m),
        l(r.end_of_build_md_m),
        l(r.top_of_bha_md_m),
        crate::present::units::pair(r.total_depth_m, Quantity::Length, units),
        r.heave_height_m,
        r.heave_period_s,
        r.peak_heave_velocity_m_s,
        study.friction,
        study.buoyancy_factor
    );
    let mut t = Table::new(["", first, second]);
    let mut add = |label: &str, v: Option<f64>, q: Quantity| {
        let [a, b] = cells(v, q, units);
        t.row([label.to_string(), a, b]);
    };
    add(
        "Surface tension, hoisting (+μN)",
        Some(r.surface_tension_hoist_n),
        Quantity::Force,
    );
    add(
        "Surface tension, lowering (−μN)",
        Some(r.surface_tension_lower_n),
        Quantity::Force,
    );
    add(
        "Surface tension, static (no friction)",
        Some(r.surface_tension_static_n),
        Quantity::Force,
    );
    add(
        "Surface torque, thesis basis (hoisting N)",
        Some(r.surface_torque_nm),
        Quantity::Torque,
    );
    add(
        "Surface torque, off-bottom rotation (static N)",
        Some(r.surface_torque_rotating_nm),
        Quantity::Torque,
    );
    add(
        "Total drag μ·Σ|N| (hoisting)",
        Some(r.total_drag_n),
        Quantity::Force,
    );
    add(
        "Axial stiffness k, thesis (top section EA/L)",
        Some(r.axial_stiffness_n_per_m),
        Quantity::Stiffness,
    );
    add(
        "Critical displacement x_crit (eq. 5.17)",
        Some(r.critical_displacement_m),
        Quantity::Displacement,
    );
    add(
        "x_crit from surface torque (eq. 5.21)",
        Some(r.critical_displacement_torque_method_m),
        Quantity::Displacement,
    );
    add(
        "Axial stiffness, tapered string in series",
        Some(r.axial_stiffness_series_n_per_m),
        Quantity::Stiffness,
    );
    add(
        "x_crit with the series stiffness",
        Some(r.critical_displacement_series_m),
        Quantity::Displacement,
    );
    add(
        &format!(
            "T1, across mean sea level ({})",
            method_name(r.window_method)
        ),
        r.windows.t1.duration_s,
        Quantity::Time,
    );
    add(
        &format!(
            "T2, over a crest or trough ({})",
            method_name(r.window_method)
        ),
        r.windows.t2.duration_s,
        Quantity::Time,
    );
    add(
        "Twist at the surface torque (eq. 5.28)",
        Some(r.twist_rad),
        Quantity::Angle,
    );
    add(
        "Minimum RPM for T1 (eq. 5.30)",
        r.windows.t1.min_rpm,
        Quantity::Rpm,
    );
    add(
        "Minimum RPM for T2 (eq. 5.30)",
        r.windows.t2.min_rpm,
        Quantity::Rpm,
    );
    add(
        "Axial drag reduction at 100 rpm (Fig. 5)",
        Some(r.drag_reduction_at_100_rpm),
        Quantity::Fraction,
    );
    out.push_str(&t.render());

    out.push('\n');
    out.push_str(&tables::text(&tables::windows(r)));

    let head = |label: &str, q: Quantity| format!("{label} {}", unit(q, units).symbol);
    let mut k = Table::new([
        "Point (Table 2)".to_string(),
        head("MD", Quantity::Length),
        head("tension", Quantity::Force),
        head("torque", Quantity::Torque),
        head("N above", Quantity::ForcePerLength),
        head("N below", Quantity::ForcePerLength),
    ]);
    for p in &r.key_points {
        let per_length = |v: Option<f64>| {
            v.map(|x| number(x, Quantity::ForcePerLength, units))
                .unwrap_or_default()
        };
        k.row([
            text::point_label(&p.label),
            number(p.md_m, Quantity::Length, units),
            number(p.tension_n, Quantity::Force, units),
            number(p.torque_nm, Quantity::Torque, units),
            per_length(p.normal_above_n_per_m),
            per_length(p.normal_below_n_per_m),
        ]);
    }
    out.push('\n');
    out.push_str(&k.render());
    let _ = writeln!(
        out,
        "\nWindow regime: {}.",
        text::window_regime(r.window_regime)
    );
    if !r.findings.is_empty() {
        out.push_str("Notes:\n");
        for f in &r.findings {
            let _ = writeln!(out, "- {}", text::mechanics_finding(f, units));
        }
    }
    out
}

pub fn run_mechanics(a: &MechanicsArgs, units: UnitSystem) -> Result<(), CliError> {
    let loaded = a.study.load_reading(crate::input::Reads::WELL)?;
    let r = analyse(&loaded.study)?;
    if a.json {
        emitln(&to_json(&r)?)
    } else {
        emit(&render_mechanics(&loaded, &r, units))
    }
}

/// A sweep's rows as the report's length-sweep table, as text.
fn length_table(rows: &[LengthRow], units: UnitSystem) -> String {
    tables::text(&tables::length_sweep(rows, units))
}

pub fn run_sweep(kind: &SweepKind, units: UnitSystem) -> Result<(), CliError> {
    match kind {
        SweepKind::Lengths(a) => {
            let loaded = a.study.load_reading(crate::input::Reads::WELL)?;
            let study = &loaded.study;
            let rows = mechanics::sweep_lengths(study)?;
            if let Some(path) = &a.csv {
                let text = csv::length_sweep(&rows, study.heave.height, study.heave.period);
                write_atomic(path, text.as_bytes())?;
            }
            if a.json {
                return emitln(&to_json(&rows)?);
            }
            emit(&header(
                &loaded,
                &format!(
                    "length sweep, {:.2} m / {:.1} s wave",
                    study.heave.height, study.heave.period
                ),
            ))?;
            emit(&length_table(&rows, units))?;
            emitln(&format!("T1, T2, RPM1 and RPM2 use the {} windows, the last column the thesis grid; \"none required\" means the window is unbounded, so there is no requirement.", method_name(study.windows)))
        }
        SweepKind::Waves(a) => {
            let loaded = a.study.load_reading(crate::input::Reads::WELL)?;
            let waves = mechanics::sweep_waves(&loaded.study)?;
            if let Some(path) = &a.csv {
                write_atomic(path, csv::wave_sweeps(&waves).as_bytes())?;
            }
            if a.json {
                return emitln(&to_json(&waves)?);
            }
            emit(&header(&loaded, "wave sweep"))?;
            for w in &waves {
                emitln(&format!(
                    "\nWave {:.2} m / {:.1} s (peak heave velocity {:.3} m/s)",
                    w.height_m, w.period_s, w.peak_heave_velocity_m_s
                ))?;
                emit(&length_table(&w.rows, units))?;
            }
            Ok(())
        }
    }
}

pub fn run_profile(a: &ProfileArgs, units: UnitSystem) -> Result<(), CliError> {
    let loaded = a.study.load_reading(crate::input::Reads::WELL)?;
    let every = match crate::units::parse_quantity(&a.every, crate::units::Kind::Length) {
        Ok(v) if v > 0.0 && v.is_finite() => v,
        Ok(_) => {
            return Err(CliError::Input(crate::input::InputError::argument(
                &format!("--every {}", a.every),
                "expected a length greater than zero, e.g. \"500 m\" or \"1000 ft\"",
            )))
        }
        Err(e) => {
            return Err(CliError::Input(crate::input::InputError::argument(
                &format!("--every {}", a.every),
                e.to_string(),
            )))
        }
    };
    let rows = mechanics::profile(&loaded.study)?;
    if let Some(path) = &a.csv {
        write_atomic(path, csv::profile(&rows).as_bytes())?;
    }
    if a.json {
        return emitln(&to_json(&rows)?);
    }
    emit(&header(&loaded, "profile along the string (hoisting)"))?;
    let head = |label: &str, q: Quantity| format!("{label} {}", unit(q, units).symbol);
    let mut t = Table::new([
        head("MD", Quantity::Length),
        "inc deg".to_string(),
        "section".to_string(),
        head("tension", Quantity::Force),
        head("normal", Quantity::ForcePerLength),
        head("torque", Quantity::Torque),
        "twist rad".to_string(),
    ]);
    let mut next = 0.0;
    for (i, r) in rows.iter().enumerate() {
        if r.md_m + 1e-9 < next && i + 1 != rows.len() {
            continue;
        }
        next = (r.md_m / every).floor() * every + every;
        t.row([
            number(r.md_m, Quantity::Length, units),
            format!("{:.2}", r.inclination_deg),
            r.section.clone(),
            number(r.tension_hoist_n, Quantity::Force, units),
            number(r.normal_force_n_per_m, Quantity::ForcePerLength, units),
            number(r.torque_nm, Quantity::Torque, units),
            format!("{:.2}", r.twist_rad),
        ]);
    }
    emit(&t.render())?;
    emitln(&format!(
        "{} steps in all; --csv FILE or --json for every one.",
        rows.len()
    ))
}

pub fn run_init(a: &InitArgs) -> Result<(), CliError> {
    let full = a.full.then(crate::input::defaults::full_study);
    let mut targets: Vec<(PathBuf, &str)> = crate::input::EMBEDDED_FILES
        .iter()
        .map(|(name, text)| (a.dir.join(name), *text))
        .collect();
    if let Some(text) = &full {
        targets.insert(0, (a.dir.join("study.ron"), text.as_str()));
    }
    write_new_files(&a.dir, &targets, a.force)?;
    let main = a.dir.join(if a.full { "study.ron" } else { "default.ron" });
    emitln(&format!(
        "Edit {} and run: stickslip mechanics {}",
        main.display(),
        main.display()
    ))
}
