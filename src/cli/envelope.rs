//! `stickslip envelope`: the operating envelope per bit depth — the speed each rotation
//! pattern needs by the connection simulator (eq. 5.30 beside it), the torsional check and
//! resonance bands, the pressure and heave limits, and each concept's verdict and
//! operability over the trip.

use std::fmt::Write as _;
use std::io::IsTerminal as _;
use std::path::PathBuf;

use clap::Args;

use super::output::{write_atomic, Table};
use super::{emit, emitln, to_json, CliError, StudyArgs, UnitSystem};
use crate::input::Loaded;
use crate::present::operating_envelope as words;
use crate::present::units::{show, Quantity as Q};
use crate::results::operating_envelope::{self as envelope, OperatingEnvelope, PressureCheck};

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

    let patterns = env.rotating_patterns();
    out.push_str("The speed requirement: the lowest surface speed above which the simulator finds no axial slip\n");
    let mut header = vec!["bit depth".to_string(), "eq. 5.30".to_string()];
    header.extend(patterns.iter().map(|p| words::pattern_short(p).to_string()));
    header.push(format!(
        "resonance (f_e = {})",
        env.excitations_per_rotation
    ));
    header.push("no-rotation heave limit".into());
    header.push("BHP limit".into());
    let mut t = Table::new(header);
    for d in &env.depths {
        let mut row = vec![
            words::depth_cell(d.bit_md_m, units),
            d.quasi_static_rpm
                .map(|r| format!("{r:.0} rpm"))
                .unwrap_or_else(|| "none needed".into()),
        ];
        for p in &patterns {
            let cell = d
                .patterns
                .iter()
                .find(|q| q.name == p.name())
                .map(|q| words::requirement_cell(q.status, q.min_rpm, env.rpm_max))
                .unwrap_or_default();
            row.push(cell);
        }
        row.push(words::bands_cell(&d.resonance_bands_rpm));
        row.push(format!(
            "{}{}",
            if d.no_rotation_heave_limit_capped {
                "≥ "
            } else {
                ""
            },
            show(d.no_rotation_max_heave_m, Q::Displacement, units)
        ));
        row.push(match (env.pressure_check.clone(), d.bhp_limit_heave_m) {
            (PressureCheck::NoWindow, _) => "no window".into(),
            (_, Some(h)) => show(h, Q::Displacement, units),
            (_, None) => "none".into(),
        });
        t.row(row);
    }
    out.push_str(&t.render());
    out.push('\n');

    out.push_str("The concepts at each depth (heave limits at the study's period)\n");
    let mut t = Table::new([
        "bit depth",
        "concept",
        "pattern",
        "deliverable",
        "meets",
        "bit stuck",
        "peak bit",
        "peak torque / MUT",
        "max heave",
        "limited by",
        "operable",
        "eq. 5.30",
    ]);
    for d in &env.depths {
        for c in &d.concepts {
            t.row([
                words::depth_cell(d.bit_md_m, units),
                c.name.clone(),
                c.pattern.clone(),
                format!("{:.0} rpm", c.deliverable_rpm),
                if c.meets_requirement { "yes" } else { "NO" }.into(),
                c.bit_stuck_share
                    .map(|s| show(s, Q::Fraction, units))
                    .unwrap_or_else(|| "–".into()),
                c.peak_bit_rpm
                    .map(|r| format!("{r:.0} rpm"))
                    .unwrap_or_else(|| "–".into()),
                c.peak_torque_nm
                    .map(|q| {
                        format!(
                            "{} / {}",
                            show(q, Q::Torque, units),
                            show(c.make_up_torque_nm, Q::Torque, units)
                        )
                    })
                    .unwrap_or_else(|| "–".into()),
                format!(
                    "{}{}",
                    if c.heave_limit_capped { "≥ " } else { "" },
                    show(c.max_heave_m, Q::Displacement, units)
                ),
                words::limited_by_label(c.limited_by).into(),
                show(c.operability, Q::Fraction, units),
                show(c.operability_eq530, Q::Fraction, units),
            ]);
        }
    }
    out.push_str(&t.render());
    out.push('\n');

    let o = &env.operability;
    let _ = writeln!(
        out,
        "Operability at the site ({} sea states), the depths weighted by their connections per well ({:.0} drilling, {:.0} trip):",
        o.sea_states, env.connections.drilling_per_well, env.connections.trip_per_well
    );
    let mut t = Table::new([
        "",
        "trip",
        "eq. 5.30",
        "well",
        "eq. 5.30",
        "events/well",
        "used on",
    ]);
    t.row([
        "no rotation".to_string(),
        show(o.no_rotation.trip, Q::Fraction, units),
        show(o.no_rotation.trip_eq530, Q::Fraction, units),
        show(o.no_rotation.well, Q::Fraction, units),
        show(o.no_rotation.well_eq530, Q::Fraction, units),
        format!("{:.1}", o.no_rotation.events_per_well),
        "–".into(),
    ]);
    for c in &o.concepts {
        let used = match (c.on_drilling, c.on_trips) {
            (true, true) => "drilling and trips",
            (true, false) => "drilling only",
            (false, true) => "trips only",
            (false, false) => "nowhere",
        };
        t.row([
            c.name.clone(),
            show(c.shares.trip, Q::Fraction, units),
            show(c.shares.trip_eq530, Q::Fraction, units),
            show(c.shares.well, Q::Fraction, units),
            show(c.shares.well_eq530, Q::Fraction, units),
            format!("{:.1}", c.shares.events_per_well),
            used.into(),
        ]);
    }
    out.push_str(&t.render());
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
