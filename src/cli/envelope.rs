//! `stickslip envelope`: the operating envelope per bit depth — the speed each rotation
//! pattern needs by the connection simulator (eq. 5.30 beside it), the torsional check and
//! resonance bands, the pressure and heave limits, and each concept's verdict and
//! operability over the trip.

use std::fmt::Write as _;
use std::io::IsTerminal as _;
use std::path::PathBuf;

use clap::Args;

use super::output::write_atomic;
use super::{emit, emitln, to_json, CliError, StudyArgs, UnitSystem};
use crate::input::Loaded;
use crate::present::operating_envelope as words;
use crate::present::tables;
use crate::present::units::{show, Quantity as Q};
use crate::results::operating_envelope::{self as envelope, OperatingEnvelope};

#[derive(Args, Debug)]
pub struct EnvelopeArgs {
    #[command(flatten)]
    pub study: StudyArgs,
    /// Print the envelope as one JSON object (SI; speeds in rpm).
    #[arg(long)]
    pub json: bool,
    /// Also write the envelope chart (speed and heave limits against bit depth) as SVG.
    #[arg(long, value_name = "FILE.svg")]
    pub svg: Option<PathBuf>,
}

/// A spinner on stderr with the connections simulated so far: only on a terminal, and only
/// once the run has taken a second.
struct Progress {
    bar: Option<indicatif::ProgressBar>,
    done: Option<std::sync::mpsc::Sender<()>>,
    shower: Option<std::thread::JoinHandle<()>>,
}

impl Progress {
    fn new() -> Progress {
        if !std::io::stderr().is_terminal() {
            return Progress {
                bar: None,
                done: None,
                shower: None,
            };
        }
        let bar =
            indicatif::ProgressBar::with_draw_target(None, indicatif::ProgressDrawTarget::hidden());
        if let Ok(style) =
            indicatif::ProgressStyle::with_template("{spinner} envelope {elapsed} {wide_msg}")
        {
            bar.set_style(style);
        }
        let (tx, rx) = std::sync::mpsc::channel::<()>();
        let shown = bar.clone();
        let shower = std::thread::spawn(move || {
            if let Err(std::sync::mpsc::RecvTimeoutError::Timeout) =
                rx.recv_timeout(std::time::Duration::from_secs(1))
            {
                shown.set_draw_target(indicatif::ProgressDrawTarget::stderr());
                shown.enable_steady_tick(std::time::Duration::from_millis(120));
            }
        });
        Progress {
            bar: Some(bar),
            done: Some(tx),
            shower: Some(shower),
        }
    }

    fn message(&self, m: String) {
        if let Some(b) = &self.bar {
            b.set_message(m);
        }
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        if let Some(tx) = self.done.take() {
            let _ = tx.send(());
        }
        if let Some(t) = self.shower.take() {
            let _ = t.join();
        }
        if let Some(b) = self.bar.take() {
            b.finish_and_clear();
        }
    }
}

/// The envelope of a loaded study.
pub fn compute(loaded: &Loaded) -> Result<OperatingEnvelope, CliError> {
    let progress = Progress::new();
    let study = &loaded.study;
    progress.message("the mechanics core and the concepts".into());
    let mech = crate::mechanics::analyse(study)?;
    let concepts = crate::concepts::evaluate(study, &mech)?;
    let tick = |n: usize| {
        if n.is_multiple_of(5) {
            progress.message(format!("{n} connections simulated"));
        }
    };
    envelope::run(study, &mech, &concepts, &tick).map_err(CliError::Study)
}

/// `stickslip envelope`.
pub fn run_envelope(a: &EnvelopeArgs, units: UnitSystem) -> Result<(), CliError> {
    let loaded = a.study.load()?;
    // a folder named as the chart is an error before the long run, not after it
    if let Some(path) = a.svg.as_ref().filter(|p| p.is_dir()) {
        return Err(CliError::Write {
            path: path.display().to_string(),
            message: "it is a directory: give a file name for the chart, e.g. envelope.svg".into(),
        });
    }
    let env = compute(&loaded)?;
    if let Some(path) = &a.svg {
        let svg = words::svg_document(&words::charts(&env, units)).map_err(CliError::Internal)?;
        write_atomic(path, svg.as_bytes())?;
    }
    if a.json {
        return emitln(&to_json(&env)?);
    }
    emit(&render(&loaded, &env, units))
}

/// The human output of `stickslip envelope`.
pub fn render(loaded: &Loaded, env: &OperatingEnvelope, units: UnitSystem) -> String {
    let mut out = format!(
        "{} — the operating envelope per bit depth\n({})\n\n",
        loaded.study.name, loaded.origin
    );
    let elements = env
        .depths
        .last()
        .map(|d| {
            format!(
                "{} elements of up to {}",
                d.elements,
                show(d.element_length_m, Q::Length, units)
            )
        })
        .unwrap_or_default();
    let _ = writeln!(
        out,
        "Heave {} / {:.0} s; each connection {:.0} s in the simulator ({elements} at TD); trapped torque {} when the slips are set.",
        show(env.heave_height_m, Q::Displacement, units),
        env.heave_period_s,
        env.duration_s,
        match env.trapped_torque {
            crate::domain::concepts::TrappedTorque::Released => "released",
            crate::domain::concepts::TrappedTorque::Kept => "kept",
        }
    );
    let _ = writeln!(
        out,
        "Speeds scanned every {:.0} rpm up to {:.0} rpm and refined to {:.0} rpm; heave limits to {}.\n",
        env.rpm_scan_step,
        env.rpm_max,
        env.rpm_resolution,
        show(env.heave_resolution_m, Q::Displacement, units)
    );

    out.push_str("The speed requirement: the lowest surface speed above which the simulator finds no axial slip\n");
    out.push_str(&tables::text(&tables::envelope_requirement(env, units)));
    out.push('\n');

    out.push_str("The concepts at each depth (heave limits at the study's period)\n");
    out.push_str(&tables::text(&tables::envelope_concepts(env, units)));
    out.push('\n');

    let o = &env.operability;
    let _ = writeln!(
        out,
        "Operability at the site ({} sea states), the depths weighted by their connections per well ({:.0} drilling, {:.0} trip):",
        o.sea_states, env.connections.drilling_per_well, env.connections.trip_per_well
    );
    out.push_str(&tables::text(&tables::envelope_operability(env)));
    out.push('\n');
    for s in words::answer(env, units) {
        let _ = writeln!(out, "{s}");
    }
    let _ = writeln!(
        out,
        "\n{} connections simulated ({} stopped by the simulator's self-checks and counted as slipping), {} more for the pressure transient.",
        env.runs, env.diverged_runs, env.pressure_runs
    );
    out
}
