//! `stickslip vibration`: natural frequencies, the eq. 6.61 check, resonance bands against
//! the minimum RPM, and with `--response` / `--shape` the damped frequency response and the
//! amplitude along the string (chapter 6).

use std::fmt::Write as _;
use std::path::PathBuf;

use clap::Args;

use super::output::{write_atomic, Table};
use super::{emit, emitln, to_json, CliError, StudyArgs, UnitSystem};
use crate::input::Loaded;
use crate::mechanics::vibration::analysis::{
    analyse, AnalyticFormula, VibrationOptions, VibrationResult, VibrationSettings, WaveSpeedSource,
};
use crate::mechanics::vibration::{BitCondition, TopCondition};
use crate::present::units::show;
use crate::present::Quantity;
use crate::units::{parse_quantity, Kind, M_PER_FT, NM_PER_FTLBF, N_PER_LBF};

#[derive(Args, Debug)]
pub struct VibrationArgs {
    #[command(flatten)]
    pub study: StudyArgs,
    /// Frequency response: max normalised amplitude over the string vs RPM for each damping
    /// case (Figs. 28, 29, as the envelope).
    #[arg(long)]
    pub response: bool,
    /// Amplitude along the string at one RPM for each damping case (Figs. 26, 27), e.g.
    /// `125rpm` or `125`.
    #[arg(long, value_name = "RPM", allow_hyphen_values = true)]
    pub shape: Option<String>,
    /// Write the response (with --response) or the shape (with --shape) as CSV (SI) to FILE.
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Print every number as one JSON object (SI units).
    #[arg(long)]
    pub json: bool,
}

/// "125rpm", "125 rpm", "13.1 rad/s" or a plain number of RPM.
fn parse_rpm(text: &str) -> Result<f64, CliError> {
    let bad = |m: String| CliError::Study(format!("--shape {text}: {m}"));
    let trimmed = text.trim();
    let number = trimmed
        .strip_suffix("rpm")
        .or_else(|| trimmed.strip_suffix("RPM"))
        .unwrap_or(trimmed)
        .trim();
    let rpm = match number.parse::<f64>() {
        Ok(v) => v,
        Err(_) => {
            parse_quantity(text, Kind::RotationalSpeed).map_err(|e| bad(e.to_string()))? * 60.0
                / (2.0 * std::f64::consts::PI)
        }
    };
    if !(rpm.is_finite() && rpm >= 0.0) {
        return Err(bad(
            "expected a rotational speed of zero or more, e.g. 125rpm".into(),
        ));
    }
    // a mode shape is drawn within the speeds a study may analyse (0 rpm: the static shape)
    let c = crate::input::check::Checker::new("the command line", None);
    if let Some(r) = crate::input::envelope::lookup("vibration.rpm_max").filter(|_| rpm > 0.0) {
        c.in_range("--shape", rpm, text, r);
    }
    let (_, warnings) = c
        .finish(Some(()))
        .map_err(|d| CliError::Input(crate::input::InputError::from(d)))?;
    super::print_warnings(&warnings);
    Ok(rpm)
}

pub fn run_vibration(args: &VibrationArgs, units: UnitSystem) -> Result<(), CliError> {
    if args.csv.is_some() && args.response == args.shape.is_some() {
        return Err(CliError::Study(
            "--csv writes one table: give it with either --response or --shape".into(),
        ));
    }
    let shape_rpm = args.shape.as_deref().map(parse_rpm).transpose()?;
    let loaded = args.study.load_reading(crate::input::Reads::WELL)?;
    let settings = &loaded.study.vibration;
    let result = analyse(
        &loaded.study,
        settings,
        VibrationOptions {
            response: args.response,
            shape_rpm,
        },
    )?;
    if let Some(path) = &args.csv {
        write_atomic(path, crate::present::csv::vibration(&result).as_bytes())?;
    }
    if args.json {
        emitln(&to_json(&result)?)
    } else {
        emit(&render(&loaded, settings, &result, units))
    }
}

fn length(v: f64, units: UnitSystem) -> String {
    show(v, Quantity::Length, units)
}

/// The human summary.
pub fn render(
    loaded: &Loaded,
    settings: &VibrationSettings,
    r: &VibrationResult,
    units: UnitSystem,
) -> String {
    let mut out = format!(
        "{} — torsional vibration (chapter 6)\n({})\n",
        loaded.study.name, loaded.origin
    );
    let damping = |g: f64| match units {
        UnitSystem::Oilfield => format!("{:.4} lbf·ft·s/ft", g / N_PER_LBF),
        _ => format!("{g:.3} N·s"),
    };
    let mut t = Table::new(["Section", "Length", "J", "J·G", "γ"]);
    for s in &r.sections {
        let j = match units {
            UnitSystem::Oilfield => format!("{:.1} in⁴", s.polar_moment_m4 / 0.0254f64.powi(4)),
            _ => format!("{:.3e} m⁴", s.polar_moment_m4),
        };
        t.row([
            s.name.clone(),
            length(s.length_m, units),
            j,
            format!("{:.4e} N·m²", s.torsional_rigidity_n_m2),
            damping(s.damping_n_s),
        ]);
    }
    out.push('\n');
    out.push_str(&t.render());
    let c = match units {
        UnitSystem::Oilfield => format!(
            "{:.0} ft/s ({:.1} m/s)",
            r.shear_wave_speed_m_s / M_PER_FT,
            r.shear_wave_speed_m_s
        ),
        _ => format!(
            "{:.1} m/s ({:.0} ft/s)",
            r.shear_wave_speed_m_s,
            r.shear_wave_speed_m_s / M_PER_FT
        ),
    };
    let top = match r.top {
        TopCondition::Fixed => "fixed (θ = 0)".to_string(),
        TopCondition::Rig { inertia, stiffness } => {
            format!("rig M_θ = {:.4e} lbf·ft·s² ({inertia:.4e} kg·m²), k_θ = {:.0} ft·lbf/rad ({stiffness:.4e} N·m/rad)", inertia / (N_PER_LBF * M_PER_FT), stiffness / NM_PER_FTLBF)
        }
    };
    let bit = match r.bit {
        BitCondition::Prescribed => "prescribed θ₀ sin ωt (eq. 6.39)".to_string(),
        BitCondition::FreeWithBhaInertia { inertia } => format!(
            "free, lumped BHA inertia {inertia:.3} kg·m² (driven by a bit torque in --response)"
        ),
    };
    let _ = writeln!(
        out,
        "c_s = {c} [{}], f_e = {} excitations per rotation\nBit: {bit}\nTop: {top}\n",
        match r.shear_wave_speed_source {
            WaveSpeedSource::Study => "study",
            WaveSpeedSource::Steel => "sqrt(G/rho)",
        },
        r.excitations_per_rotation
    );

    let _ = writeln!(
        out,
        "Natural frequencies up to {} RPM (undamped, roots to 1e-13 relative):",
        r.rpm_max
    );
    let mut t = Table::new([
        "Mode",
        "Frequency",
        "RPM",
        "Analytic RPM",
        "Dominant section",
    ]);
    for (m, a) in r.modes.iter().zip(
        r.analytic_rpm
            .iter()
            .map(Some)
            .chain(std::iter::repeat(None)),
    ) {
        t.row([
            m.mode.to_string(),
            format!("{:.4} Hz", m.frequency_hz),
            format!("{:.1}", m.rpm),
            a.map(|v| format!("{v:.1}")).unwrap_or_default(),
            format!(
                "{} ({:.1} % of the energy)",
                m.dominant_section,
                100.0 * m.dominant_energy_share
            ),
        ]);
    }
    if r.modes.is_empty() {
        out.push_str("  none in the range\n");
    } else {
        out.push_str(&t.render());
    }
    let _ = writeln!(
        out,
        "Analytic: {}.",
        match r.analytic_formula {
            AnalyticFormula::FixedFixed => "eq. 6.61: n c / (2 L) · 60 / f_e",
            AnalyticFormula::FreeFixed => "(2n − 1) c / (4 L) · 60 / f_e (free bit, fixed top)",
        }
    );
    for m in &r.rig_modes {
        let _ = writeln!(out, "Rig mode {}: {:.4} Hz = {:.2} RPM — the rig's inertia on its stiffness, not a string resonance.", m.mode, m.frequency_hz, m.rpm);
    }
    let band = |b: &crate::mechanics::vibration::analysis::RpmBand| {
        format!("{:.1}–{:.1}", b.from_rpm, b.to_rpm)
    };
    let _ = writeln!(
        out,
        "\nResonance bands (mode ±{:.0} %): {}",
        100.0 * r.resonance_margin,
        if r.resonance_bands.is_empty() {
            "none".into()
        } else {
            r.resonance_bands
                .iter()
                .map(band)
                .collect::<Vec<_>>()
                .join(", ")
        }
    );
    let _ = writeln!(
        out,
        "Resonance-free RPM: {}",
        if r.resonance_free_bands.is_empty() {
            "none".into()
        } else {
            r.resonance_free_bands
                .iter()
                .map(band)
                .collect::<Vec<_>>()
                .join(", ")
        }
    );
    match r.min_rpm.min_rpm_t1 {
        None => out.push_str("Minimum RPM against axial stick-slip (T1): no limit.\n"),
        Some(rpm) if !r.min_rpm.within_rpm_range => {
            let _ = writeln!(out, "Minimum RPM against axial stick-slip (T1, chapter 5): {rpm:.1} RPM — outside the analysed {}–{} RPM: widen rpm_min/rpm_max to check it.", r.rpm_min, r.rpm_max);
        }
        Some(rpm) => {
            let verdict = if r.min_rpm.in_resonance_band {
                format!(
                    "INSIDE the resonance band of mode {}; the lowest resonance-free RPM above it is {}",
                    r.min_rpm.band_mode.map(|m| m.to_string()).unwrap_or_else(|| "?".into()),
                    r.min_rpm.lowest_resonance_free_rpm.map(|v| format!("{v:.1}")).unwrap_or_else(|| "beyond the range".into())
                )
            } else {
                "outside every resonance band".to_string()
            };
            let _ = writeln!(
                out,
                "Minimum RPM against axial stick-slip (T1, chapter 5): {rpm:.1} RPM — {verdict}."
            );
        }
    }

    if let Some(curves) = &r.response {
        let _ = writeln!(out, "\nFrequency response, {}–{} RPM every {} RPM, {} points along the string (max |θ(x)|/θ₀, the envelope):", settings.rpm_min, settings.rpm_max, settings.rpm_step, settings.points);
        let mut t = Table::new([
            "Damping case",
            "γ per section",
            "Largest",
            "at RPM",
            "Local maxima (RPM: amplitude)",
        ]);
        for c in curves {
            let (k, peak) = c
                .max_amplitude
                .iter()
                .enumerate()
                .fold((0, f64::MIN), |b, (k, &v)| if v > b.1 { (k, v) } else { b });
            let mut maxima = Vec::new();
            for k in 1..c.max_amplitude.len().saturating_sub(1) {
                let (a, b, d) = (
                    c.max_amplitude[k - 1],
                    c.max_amplitude[k],
                    c.max_amplitude[k + 1],
                );
                if b > a && b >= d && b > 1.0 + 1e-9 {
                    maxima.push(format!("{:.0}: {:.2}", c.rpm[k], b));
                }
            }
            t.row([
                c.case.clone(),
                c.damping_n_s
                    .iter()
                    .map(|&g| damping(g))
                    .collect::<Vec<_>>()
                    .join(", "),
                format!("{peak:.2}"),
                if peak > 1.0 + 1e-6 {
                    format!("{:.0}", c.rpm[k])
                } else {
                    "— (the bit)".into()
                },
                if maxima.is_empty() {
                    "none".into()
                } else {
                    maxima.join(", ")
                },
            ]);
        }
        out.push_str(&t.render());
        out.push_str("The full curves are in --csv FILE and --json.\n");
    }
    if let Some(curves) = &r.shape {
        let rpm = curves.first().map(|c| c.rpm).unwrap_or(0.0);
        let _ = writeln!(
            out,
            "\nAmplitude along the string at {rpm} RPM (|θ(x)|/θ₀, envelope):"
        );
        let mut header = vec!["From bit".to_string()];
        header.extend(curves.iter().map(|c| c.case.clone()));
        let mut t = Table::new(header);
        if let Some(first) = curves.first() {
            let n = first.x_m.len();
            let every = (n / 20).max(1);
            for k in (0..n).filter(|k| k % every == 0 || *k + 1 == n) {
                let mut row = vec![length(first.x_m[k], units)];
                row.extend(curves.iter().map(|c| format!("{:.3}", c.amplitude[k])));
                t.row(row);
            }
        }
        out.push_str(&t.render());
        let worst = curves
            .iter()
            .map(|c| c.max_boundary_residual)
            .fold(0.0, f64::max);
        let _ = writeln!(
            out,
            "Largest boundary-condition residual: {worst:.1e} (relative)."
        );
    }
    if r.thesis_defaults {
        out.push_str("Note: the study has no `vibration` section: thesis Table 8 defaults (f_e = 0.25, rig M_θ and k_θ, prescribed bit, 0–300 RPM, γ = 5 lbf·ft·s/ft on the lowest section and 0.5 on the others, c = √(G/ρ)).\n");
    }
    out.push_str("Note: frequency response = envelope max over the string of |θ(x)|/θ₀; the thesis's Figs. 26–29 plot Re[θ(x)e^{iωt*}] at one instant instead, which collapses at damped resonances (its 'dip', section 6.3.1).\n");
    out
}
