//! `stickslip mechanics`, `sweep`, `profile` and `init`.

use std::fmt::Write as _;
use std::path::PathBuf;

use clap::{Args, Subcommand};

use super::output::{cells, csv_opt, opt, write_atomic, Show, Table};
use super::{to_json, CliError, StudyArgs, UnitSystem};
use crate::input::{Study, WindowMethod};
use crate::mechanics::{self, LengthRow, MechanicsResult};
use crate::units::display;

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
    #[arg(long, value_name = "LENGTH", default_value = "500 m")]
    pub every: String,
}

#[derive(Args, Debug)]
pub struct InitArgs {
    /// Directory to write into (created if missing).
    pub dir: PathBuf,
    /// Overwrite files that already exist.
    #[arg(long)]
    pub force: bool,
}

fn analyse(study: &Study) -> Result<MechanicsResult, CliError> {
    mechanics::analyse(study).map_err(CliError::Study)
}

fn header(study: &Study, what: &str) -> String {
    format!("{} — {what}\n({})\n", study.name, study.origin)
}

fn method_name(m: WindowMethod) -> &'static str {
    match m {
        WindowMethod::Exact => "exact closed form",
        WindowMethod::ThesisGrid => "thesis 0.05 s grid search",
    }
}

/// The human summary of `stickslip mechanics`.
pub fn render_mechanics(study: &Study, r: &MechanicsResult, units: UnitSystem) -> String {
    let mut out = header(study, "mechanics");
    let (first, second) = match units {
        UnitSystem::Oilfield => ("oilfield", "SI"),
        UnitSystem::Si => ("SI", "oilfield"),
    };
    let _ = writeln!(
        out,
        "Well: KOP {:.0} m, EOB {:.0} m, top of BHA {:.0} m, TD {:.1} m ({:.0} ft). Sea: {:.2} m / {:.1} s wave, peak heave velocity {:.3} m/s. μ = {}, buoyancy factor {:.3}.\n",
        r.kick_off_md_m,
        r.end_of_build_md_m,
        r.top_of_bha_md_m,
        r.total_depth_m,
        display::ft(r.total_depth_m),
        r.heave_height_m,
        r.heave_period_s,
        r.peak_heave_velocity_m_s,
        study.friction,
        study.buoyancy_factor
    );
    let mut t = Table::new(["", first, second]);
    let mut add = |label: &str, v: Option<f64>, show: Show| {
        let [a, b] = cells(v, show, units);
        t.row([label.to_string(), a, b]);
    };
    add(
        "Surface tension, hoisting (+μN)",
        Some(r.surface_tension_hoist_n),
        Show::Force,
    );
    add(
        "Surface tension, lowering (−μN)",
        Some(r.surface_tension_lower_n),
        Show::Force,
    );
    add(
        "Surface tension, static (no friction)",
        Some(r.surface_tension_static_n),
        Show::Force,
    );
    add(
        "Surface torque, thesis basis (hoisting N)",
        Some(r.surface_torque_nm),
        Show::Torque,
    );
    add(
        "Surface torque, off-bottom rotation (static N)",
        Some(r.surface_torque_rotating_nm),
        Show::Torque,
    );
    add(
        "Total drag μ·Σ|N| (hoisting)",
        Some(r.total_drag_n),
        Show::Force,
    );
    add(
        "Axial stiffness k, thesis (top section EA/L)",
        Some(r.axial_stiffness_n_per_m),
        Show::Stiffness,
    );
    add(
        "Critical displacement x_crit (eq. 5.17)",
        Some(r.critical_displacement_m),
        Show::Length,
    );
    add(
        "x_crit from surface torque (eq. 5.21)",
        Some(r.critical_displacement_torque_method_m),
        Show::Length,
    );
    add(
        "Axial stiffness, tapered string in series",
        Some(r.axial_stiffness_series_n_per_m),
        Show::Stiffness,
    );
    add(
        "x_crit with the series stiffness",
        Some(r.critical_displacement_series_m),
        Show::Length,
    );
    add(
        &format!(
            "T1, across mean sea level ({})",
            method_name(r.window_method)
        ),
        r.t1_s,
        Show::Time,
    );
    add(
        &format!(
            "T2, over a crest or trough ({})",
            method_name(r.window_method)
        ),
        r.t2_s,
        Show::Time,
    );
    add(
        "Twist at the surface torque (eq. 5.28)",
        Some(r.twist_rad),
        Show::Angle,
    );
    add("Minimum RPM for T1 (eq. 5.30)", r.min_rpm_t1, Show::Rpm);
    add("Minimum RPM for T2 (eq. 5.30)", r.min_rpm_t2, Show::Rpm);
    add(
        "Axial drag reduction at 100 rpm (Fig. 5)",
        Some(r.drag_reduction_at_100_rpm),
        Show::Fraction,
    );
    out.push_str(&t.render());

    let mut c = Table::new(["Windows and RPM", "exact", "thesis grid", "difference"]);
    let diff = |a: Option<f64>, b: Option<f64>| match (a, b) {
        (Some(a), Some(b)) if a > 0.0 => format!("{:+.1} %", (b / a - 1.0) * 100.0),
        _ => String::new(),
    };
    for (label, exact, grid, exact_digits, grid_digits) in [
        ("T1 [s]", r.t1_exact_s, r.t1_thesis_grid_s, 3, 2),
        ("T2 [s]", r.t2_exact_s, r.t2_thesis_grid_s, 3, 2),
        (
            "min RPM (T1)",
            r.min_rpm_t1_exact,
            r.min_rpm_t1_thesis_grid,
            1,
            1,
        ),
        (
            "min RPM (T2)",
            r.min_rpm_t2_exact,
            r.min_rpm_t2_thesis_grid,
            1,
            1,
        ),
    ] {
        c.row([
            label.to_string(),
            opt(exact, exact_digits),
            opt(grid, grid_digits),
            diff(exact, grid),
        ]);
    }
    out.push('\n');
    out.push_str(&c.render());

    let mut k = Table::new(match units {
        UnitSystem::Oilfield => [
            "Point (Table 2)",
            "MD ft",
            "tension klbf",
            "torque kft·lbf",
            "N above lbf/ft",
            "N below lbf/ft",
        ],
        UnitSystem::Si => [
            "Point (Table 2)",
            "MD m",
            "tension kN",
            "torque kN·m",
            "N above N/m",
            "N below N/m",
        ],
    });
    for p in &r.key_points {
        let per_length = |v: Option<f64>| match (v, units) {
            (None, _) => String::new(),
            (Some(x), UnitSystem::Si) => format!("{x:.0}"),
            (Some(x), UnitSystem::Oilfield) => format!(
                "{:.1}",
                x / crate::units::N_PER_LBF * crate::units::M_PER_FT
            ),
        };
        let row = match units {
            UnitSystem::Si => [
                p.label.clone(),
                format!("{:.1}", p.md_m),
                format!("{:.1}", p.tension_n / 1e3),
                format!("{:.2}", p.torque_nm / 1e3),
                per_length(p.normal_above_n_per_m),
                per_length(p.normal_below_n_per_m),
            ],
            UnitSystem::Oilfield => [
                p.label.clone(),
                format!("{:.0}", display::ft(p.md_m)),
                format!("{:.1}", display::klbf(p.tension_n)),
                format!("{:.2}", display::kft_lbf(p.torque_nm)),
                per_length(p.normal_above_n_per_m),
                per_length(p.normal_below_n_per_m),
            ],
        };
        k.row(row);
    }
    out.push('\n');
    out.push_str(&k.render());
    if !r.notes.is_empty() {
        out.push_str("\nNotes:\n");
        for n in &r.notes {
            let _ = writeln!(out, "- {n}");
        }
    }
    out
}

pub fn run_mechanics(a: &MechanicsArgs, units: UnitSystem) -> Result<(), CliError> {
    let study = a.study.load()?;
    let r = analyse(&study)?;
    if a.json {
        println!("{}", to_json(&r)?);
    } else {
        print!("{}", render_mechanics(&study, &r, units));
    }
    Ok(())
}

const LENGTH_CSV_HEADER: &str = "length_m,length_ft,critical_displacement_m,window_regime,t1_s,t2_s,t1_exact_s,t2_exact_s,t1_thesis_grid_s,t2_thesis_grid_s,surface_torque_nm,total_drag_n,twist_rad,min_rpm_t1,min_rpm_t2,min_rpm_t1_exact,min_rpm_t1_thesis_grid";

fn length_csv_row(r: &LengthRow) -> String {
    let regime = serde_json::to_value(r.window_regime)
        .ok()
        .and_then(|v| v.as_str().map(str::to_string))
        .unwrap_or_default();
    format!(
        "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
        r.length_m,
        r.length_ft,
        r.critical_displacement_m,
        regime,
        csv_opt(r.t1_s),
        csv_opt(r.t2_s),
        csv_opt(r.t1_exact_s),
        csv_opt(r.t2_exact_s),
        csv_opt(r.t1_thesis_grid_s),
        csv_opt(r.t2_thesis_grid_s),
        r.surface_torque_nm,
        r.total_drag_n,
        r.twist_rad,
        csv_opt(r.min_rpm_t1),
        csv_opt(r.min_rpm_t2),
        csv_opt(r.min_rpm_t1_exact),
        csv_opt(r.min_rpm_t1_thesis_grid)
    )
}

fn length_table(rows: &[LengthRow], units: UnitSystem) -> String {
    let len_head = match units {
        UnitSystem::Oilfield => "length ft",
        UnitSystem::Si => "length m",
    };
    let mut t = Table::new([
        len_head,
        "x_crit m",
        "T1 s",
        "T1 grid s",
        "T2 s",
        "T2 grid s",
        "twist rad",
        "RPM1",
        "RPM1 grid",
        "RPM2",
    ]);
    for r in rows {
        let len = match units {
            UnitSystem::Oilfield => format!("{:.0}", r.length_ft),
            UnitSystem::Si => format!("{:.1}", r.length_m),
        };
        t.row([
            len,
            format!("{:.3}", r.critical_displacement_m),
            opt(r.t1_exact_s, 3),
            opt(r.t1_thesis_grid_s, 2),
            opt(r.t2_exact_s, 3),
            opt(r.t2_thesis_grid_s, 2),
            format!("{:.2}", r.twist_rad),
            opt(r.min_rpm_t1_exact, 1),
            opt(r.min_rpm_t1_thesis_grid, 1),
            opt(r.min_rpm_t2, 1),
        ]);
    }
    t.render()
}

pub fn run_sweep(kind: &SweepKind, units: UnitSystem) -> Result<(), CliError> {
    match kind {
        SweepKind::Lengths(a) => {
            let study = a.study.load()?;
            let rows = mechanics::sweep_lengths(&study).map_err(CliError::Study)?;
            if let Some(path) = &a.csv {
                let mut csv = String::from(LENGTH_CSV_HEADER);
                csv.push('\n');
                for r in &rows {
                    csv.push_str(&length_csv_row(r));
                    csv.push('\n');
                }
                write_atomic(path, csv.as_bytes())?;
            }
            if a.json {
                println!("{}", to_json(&rows)?);
            } else {
                print!(
                    "{}",
                    header(
                        &study,
                        &format!(
                            "length sweep, {:.2} m / {:.1} s wave",
                            study.heave.height, study.heave.period
                        )
                    )
                );
                print!("{}", length_table(&rows, units));
                println!("RPM2 uses the {} windows; \"no limit\" means the window is unbounded, so there is no requirement.", method_name(study.windows));
            }
        }
        SweepKind::Waves(a) => {
            let study = a.study.load()?;
            let waves = mechanics::sweep_waves(&study).map_err(CliError::Study)?;
            if let Some(path) = &a.csv {
                let mut csv = format!("height_m,period_s,{LENGTH_CSV_HEADER}\n");
                for w in &waves {
                    for r in &w.rows {
                        let _ =
                            writeln!(csv, "{},{},{}", w.height_m, w.period_s, length_csv_row(r));
                    }
                }
                write_atomic(path, csv.as_bytes())?;
            }
            if a.json {
                println!("{}", to_json(&waves)?);
            } else {
                print!("{}", header(&study, "wave sweep"));
                for w in &waves {
                    println!(
                        "\nWave {:.2} m / {:.1} s (peak heave velocity {:.3} m/s)",
                        w.height_m, w.period_s, w.peak_heave_velocity_m_s
                    );
                    print!("{}", length_table(&w.rows, units));
                }
            }
        }
    }
    Ok(())
}

pub fn run_profile(a: &ProfileArgs, units: UnitSystem) -> Result<(), CliError> {
    let study = a.study.load()?;
    let every = crate::units::parse_quantity(&a.every, crate::units::Kind::Length)
        .map_err(|e| CliError::Study(format!("--every \"{}\": {e}", a.every)))
        .and_then(|v| {
            if v > 0.0 {
                Ok(v)
            } else {
                Err(CliError::Study(format!(
                    "--every \"{}\": must be greater than zero",
                    a.every
                )))
            }
        })?;
    let rows = mechanics::profile(&study).map_err(CliError::Study)?;
    if let Some(path) = &a.csv {
        let mut csv = String::from("md_m,tvd_m,inclination_deg,azimuth_deg,section,tension_hoist_n,tension_lower_n,tension_static_n,normal_force_n_per_m,normal_force_static_n_per_m,torque_nm,torque_rotating_nm,twist_rad\n");
        for r in &rows {
            let _ = writeln!(
                csv,
                "{},{},{},{},{},{},{},{},{},{},{},{},{}",
                r.md_m,
                r.tvd_m,
                r.inclination_deg,
                r.azimuth_deg,
                r.section,
                r.tension_hoist_n,
                r.tension_lower_n,
                r.tension_static_n,
                r.normal_force_n_per_m,
                r.normal_force_static_n_per_m,
                r.torque_nm,
                r.torque_rotating_nm,
                r.twist_rad
            );
        }
        write_atomic(path, csv.as_bytes())?;
    }
    if a.json {
        println!("{}", to_json(&rows)?);
        return Ok(());
    }
    print!("{}", header(&study, "profile along the string (hoisting)"));
    let mut t = Table::new(match units {
        UnitSystem::Oilfield => [
            "MD ft",
            "inc deg",
            "section",
            "tension klbf",
            "normal lbf/ft",
            "torque kft·lbf",
            "twist rad",
        ],
        UnitSystem::Si => [
            "MD m",
            "inc deg",
            "section",
            "tension kN",
            "normal N/m",
            "torque kN·m",
            "twist rad",
        ],
    });
    let mut next = 0.0;
    for (i, r) in rows.iter().enumerate() {
        if r.md_m + 1e-9 < next && i + 1 != rows.len() {
            continue;
        }
        next = (r.md_m / every).floor() * every + every;
        let cells = match units {
            UnitSystem::Si => [
                format!("{:.1}", r.md_m),
                format!("{:.2}", r.inclination_deg),
                r.section.clone(),
                format!("{:.1}", r.tension_hoist_n / 1e3),
                format!("{:.0}", r.normal_force_n_per_m),
                format!("{:.2}", r.torque_nm / 1e3),
                format!("{:.2}", r.twist_rad),
            ],
            UnitSystem::Oilfield => [
                format!("{:.0}", display::ft(r.md_m)),
                format!("{:.2}", r.inclination_deg),
                r.section.clone(),
                format!("{:.1}", display::klbf(r.tension_hoist_n)),
                format!(
                    "{:.1}",
                    r.normal_force_n_per_m / crate::units::N_PER_LBF * crate::units::M_PER_FT
                ),
                format!("{:.2}", display::kft_lbf(r.torque_nm)),
                format!("{:.2}", r.twist_rad),
            ],
        };
        t.row(cells);
    }
    print!("{}", t.render());
    println!(
        "{} steps in all; --csv FILE or --json for every one.",
        rows.len()
    );
    Ok(())
}

pub fn run_init(a: &InitArgs) -> Result<(), CliError> {
    let err = |p: &std::path::Path, m: String| CliError::Write {
        path: p.display().to_string(),
        message: m,
    };
    if a.dir.exists() && !a.dir.is_dir() {
        return Err(err(&a.dir, "exists and is not a directory".into()));
    }
    let targets: Vec<(PathBuf, &str)> = crate::input::EMBEDDED_FILES
        .iter()
        .map(|(name, text)| (a.dir.join(name), *text))
        .collect();
    if !a.force {
        let existing: Vec<String> = targets
            .iter()
            .filter(|(p, _)| p.exists())
            .map(|(p, _)| p.display().to_string())
            .collect();
        if !existing.is_empty() {
            return Err(CliError::Write {
                path: existing.join(", "),
                message: "already exists; use --force to overwrite".into(),
            });
        }
    }
    for (p, text) in &targets {
        write_atomic(p, text.as_bytes())?;
        println!("wrote {}", p.display());
    }
    println!(
        "Edit {} and run: stickslip mechanics {}",
        a.dir.join("thesis-base.ron").display(),
        a.dir.join("thesis-base.ron").display()
    );
    Ok(())
}
