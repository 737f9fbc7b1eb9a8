//! `stickslip operability`: the share of the year each concept can make connections without
//! axial stick-slip at the study's site, with its vessel, and the waiting on weather it saves.

use crate::present::text::MONTHS;
use std::fmt::Write as _;
use std::io::{IsTerminal as _, Write as _};
use std::path::{Path, PathBuf};

use clap::Args;

use super::output::Table;
use super::{emit, emitln, to_json, CliError, StudyArgs, UnitSystem};
use crate::domain::operability::{RaoSource, Site};
use crate::input::site::{self as input_site, SiteError};
use crate::input::{InputError, Loaded};
use crate::present::units::show;
use crate::present::{text, Quantity};
use crate::results::operability::{self as site, OperabilityResult};

#[derive(Args, Debug)]
pub struct OperabilityArgs {
    #[command(flatten)]
    pub study: StudyArgs,
    /// A scatter diagram CSV (`hs_m,tp_s,probability` or `hs_m,tp_s,occurrences`, optional
    /// `month`) instead of the study's site.
    #[arg(long, value_name = "FILE.csv")]
    pub scatter: Option<PathBuf>,
    /// A hindcast time series CSV (`time,hs_m,tp_s`): scatter diagram, months, persistence.
    #[arg(long, value_name = "FILE.csv")]
    pub hindcast: Option<PathBuf>,
    /// The vessel's heave RAO table CSV (`period_s,heave_rao`) instead of the study's.
    #[arg(long, value_name = "FILE.csv")]
    pub rao: Option<PathBuf>,
    #[command(flatten)]
    pub catalogs: super::concepts::CatalogArgs,
    /// Print the result as JSON (SI; operability as a share 0–1).
    #[arg(long)]
    pub json: bool,
}

/// A site or vessel file named by a flag (`--scatter`, `--hindcast`, `--rao`), read and
/// checked here, so that an error or a warning names the flag as the user typed it:
/// `--scatter bad.csv: bad.csv:3: column 1 (`hs_m`) = "-1": expected …`. `field` is the
/// study field the flag stands in for.
fn read_flag<T>(
    flag: &str,
    field: &str,
    path: &Path,
    progress: &Progress,
    parse: impl Fn(&str) -> Result<input_site::Parsed<T>, SiteError>,
) -> Result<T, CliError> {
    let shown = path.display().to_string();
    let arg = format!("{flag} {shown}");
    let text = std::fs::read_to_string(path).map_err(|e| {
        CliError::Input(InputError::argument(
            &arg,
            format!(
                "cannot read {shown}: {e} (the flag stands in for the study's `operability.{field}`)"
            ),
        ))
    })?;
    match parse(&text) {
        Ok(p) => {
            progress.suspend(|| {
                let mut err = std::io::stderr().lock();
                for w in &p.warnings {
                    // a closed stderr is not worth a panic
                    let _ = writeln!(err, "warning: {arg}: {shown}:{}: {}", w.line, w.message);
                }
            });
            Ok(p.value)
        }
        Err(e) => Err(CliError::Input(InputError::argument(
            &arg,
            e.in_file(&shown),
        ))),
    }
}

/// A progress indicator for the whole run on stderr: only when stderr is a terminal (never
/// on a pipe or in a file), and only once the run has taken longer than [`progress_delay`]
/// (a second), so that a quick run does not flicker. A bar over the steps (site files,
/// mechanics, concepts, the site analysis) with a spinner that keeps turning through the
/// long last step.
struct Progress {
    bar: Option<indicatif::ProgressBar>,
    /// tells the thread that shows the bar after a second that the run is over
    done: Option<std::sync::mpsc::Sender<()>>,
    shower: Option<std::thread::JoinHandle<()>>,
}

/// The environment variable that sets how long a run goes before its progress indicator
/// shows, in milliseconds (0: at once); the tests set it, so that what they check does not
/// depend on how fast the machine is.
pub const PROGRESS_DELAY_VAR: &str = "STICKSLIP_PROGRESS_DELAY_MS";

/// How long a run goes before its progress indicator shows: [`PROGRESS_DELAY_VAR`] when it
/// is a whole number of milliseconds, one second otherwise.
fn progress_delay() -> std::time::Duration {
    std::env::var(PROGRESS_DELAY_VAR)
        .ok()
        .and_then(|v| v.trim().parse::<u64>().ok())
        .map_or(
            std::time::Duration::from_secs(1),
            std::time::Duration::from_millis,
        )
}

impl Progress {
    const STEPS: u64 = 4;

    fn new() -> Progress {
        if !std::io::stderr().is_terminal() {
            return Progress {
                bar: None,
                done: None,
                shower: None,
            };
        }
        let bar = indicatif::ProgressBar::with_draw_target(
            Some(Self::STEPS),
            indicatif::ProgressDrawTarget::hidden(),
        );
        if let Ok(style) = indicatif::ProgressStyle::with_template(
            "{spinner} operability [{bar:16}] {pos}/{len} {elapsed} {wide_msg}",
        ) {
            bar.set_style(style.progress_chars("=> "));
        }
        let delay = progress_delay();
        if delay.is_zero() {
            // shown from the start, each step drawn as it begins
            bar.set_draw_target(indicatif::ProgressDrawTarget::stderr());
            bar.enable_steady_tick(std::time::Duration::from_millis(120));
            return Progress {
                bar: Some(bar),
                done: None,
                shower: None,
            };
        }
        let (tx, rx) = std::sync::mpsc::channel::<()>();
        let shown = bar.clone();
        let shower = std::thread::spawn(move || {
            if let Err(std::sync::mpsc::RecvTimeoutError::Timeout) = rx.recv_timeout(delay) {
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

    /// Start the next step, `what`.
    fn step(&self, what: &str) {
        if let Some(b) = &self.bar {
            if !b.message().is_empty() {
                b.inc(1);
            }
            b.set_message(what.to_string());
        }
    }

    /// Run `f` (which writes to stderr) with the bar out of the way.
    fn suspend<R>(&self, f: impl FnOnce() -> R) -> R {
        match &self.bar {
            Some(b) => b.suspend(f),
            None => f(),
        }
    }
}

impl Drop for Progress {
    /// Clear the bar, on success and on error alike.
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

/// Run the analysis for a loaded study: mechanics, concepts, operability.
pub fn compute(loaded: &Loaded) -> Result<OperabilityResult, CliError> {
    compute_with(loaded, &Progress::new())
}

fn compute_with(loaded: &Loaded, progress: &Progress) -> Result<OperabilityResult, CliError> {
    let study = &loaded.study;
    progress.step("the mechanics core");
    let mech = crate::mechanics::analyse(study)?;
    progress.step("the concepts");
    let concepts = crate::concepts::evaluate(study, &mech)?;
    progress.step(if study.operability.spot_check_connections > 0 {
        "sea states, persistence, spot checks"
    } else {
        "sea states and persistence"
    });
    site::analyse(study, &mech, &concepts).map_err(|e| CliError::Study(e.to_string()))
}

pub fn run_operability(a: &OperabilityArgs, units: UnitSystem) -> Result<(), CliError> {
    if a.scatter.is_some() && a.hindcast.is_some() {
        return Err(CliError::Input(InputError::invalid(
            "the command line",
            "give --scatter or --hindcast, not both (a hindcast gives its own scatter diagram)",
        )));
    }
    let progress = Progress::new();
    progress.step("reading the study and the site files");
    // the flags' files stand in for the study's: the study's own are not read
    let study_args = a.catalogs.over(&a.study)?;
    let reads = crate::input::Reads {
        site: a.scatter.is_none() && a.hindcast.is_none(),
        vessel: a.rao.is_none(),
        ..crate::input::Reads::ALL
    };
    let scatter = match &a.scatter {
        Some(p) => Some((
            p,
            read_flag(
                "--scatter",
                "scatter",
                p,
                &progress,
                input_site::parse_scatter,
            )?,
        )),
        None => None,
    };
    let hindcast = match &a.hindcast {
        Some(p) => Some((
            p,
            read_flag(
                "--hindcast",
                "hindcast",
                p,
                &progress,
                input_site::parse_hindcast,
            )?,
        )),
        None => None,
    };
    let mut loaded = progress.suspend(|| study_args.load_reading(reads))?;
    // the RAO table at the heading the study names
    let heading = loaded.study.operability.rao_heading_rad;
    let rao = match &a.rao {
        Some(p) => Some((
            p,
            read_flag("--rao", "rao", p, &progress, |t| {
                input_site::parse_rao_at(t, heading)
            })?,
        )),
        None => None,
    };
    if let Some((p, rao)) = rao {
        loaded
            .study
            .set_vessel_rao(rao, RaoSource::Table, Some(p.display().to_string()));
    }
    let ops = &mut loaded.study.operability;
    if let Some((p, diagram)) = scatter {
        ops.site = Site::Scatter {
            file: p.display().to_string(),
            diagram,
        };
    }
    if let Some((p, hindcast)) = hindcast {
        ops.site = Site::Hindcast {
            file: p.display().to_string(),
            hindcast,
        };
    }
    let r = compute_with(&loaded, &progress)?;
    drop(progress);
    if a.json {
        return emitln(&to_json(&r)?);
    }
    emit(&render(&loaded, &r, units))
}

/// The monthly shares as a table, a row per month the site has, a column for no rotation
/// and one per concept; `None` for a site without months.
pub fn monthly_table(r: &OperabilityResult) -> Option<String> {
    if r.no_rotation_monthly.is_empty() {
        return None;
    }
    let mut head = vec!["month".to_string(), "no rotation".to_string()];
    head.extend(r.concepts.iter().map(|c| c.name.clone()));
    let mut t = Table::new(head);
    let share = |list: &[crate::metocean::operability::MonthlyOperability], m: u8| {
        list.iter().find(|x| x.month == m).map_or_else(
            || "–".to_string(),
            |x| format!("{:.1} %", 100.0 * x.operability),
        )
    };
    for row in &r.no_rotation_monthly {
        let mut cells = vec![
            MONTHS
                .get(usize::from(row.month).saturating_sub(1))
                .copied()
                .unwrap_or("?")
                .to_string(),
            format!("{:.1} %", 100.0 * row.operability),
        ];
        cells.extend(r.concepts.iter().map(|c| share(&c.monthly, row.month)));
        t.row(cells);
    }
    Some(t.render())
}

/// The human output.
pub fn render(loaded: &Loaded, r: &OperabilityResult, units: UnitSystem) -> String {
    let mut out = format!(
        "{} — operability at the site\n({})\n\n",
        loaded.study.name, loaded.origin
    );
    for line in text::operability_setting(r, units) {
        let _ = writeln!(out, "{line}");
    }
    let _ = writeln!(
        out,
        "\nWithout rotation (today's practice) {:.1} % of the year's sea states allow a connection without axial stick-slip.\n",
        100.0 * r.no_rotation_operability
    );
    // the bottom-hole pressure limits a sea state only where the study sets a side of the
    // pore–fracture window (the defaults are placeholders)
    use crate::domain::hydraulics::HydraulicsDefault as D;
    let defaults = &loaded.study.hydraulics.defaults;
    let window_given =
        !(defaults.contains(&D::PorePressure) && defaults.contains(&D::FracturePressure));
    let pressure = window_given && r.pressure_check_skipped.is_none();
    if pressure {
        let _ = writeln!(
            out,
            "Surge and swab at the design heave speed take the bottom-hole pressure out of the study's window in {:.1} % of the year for no rotation.\n",
            100.0 * r.no_rotation_pressure_limited_share
        );
    }
    let hindcast = r.hours.is_some();
    let mut head = vec![
        "concept".to_string(),
        "rotary speed".to_string(),
        "operability".to_string(),
        "other basis".to_string(),
    ];
    if pressure {
        head.push("lost to pressure".to_string());
    }
    if hindcast {
        head.extend([
            "mean wait".to_string(),
            "saved per well".to_string(),
            "worth".to_string(),
        ]);
    }
    let mut t = Table::new(head);
    for c in &r.concepts {
        let mut row = vec![
            c.name.clone(),
            format!("{:.0} rpm", c.rpm_capacity),
            format!("{:.1} %", 100.0 * c.operability),
            format!("{:.1} %", 100.0 * c.operability_other_basis),
        ];
        if pressure {
            row.push(format!("{:.1} %", 100.0 * c.pressure_limited_share));
        }
        if hindcast {
            row.push(
                c.mean_wait_h
                    .map(|h| format!("{h:.1} h"))
                    .unwrap_or_else(|| "–".into()),
            );
            row.push(
                c.wait_saved_h_per_well
                    .map(|h| format!("{h:.1} h"))
                    .unwrap_or_else(|| "–".into()),
            );
            row.push(
                c.wait_saved_usd_per_well
                    .map(|u| show(u, Quantity::Usd, units))
                    .unwrap_or_else(|| "–".into()),
            );
        }
        t.row(row);
    }
    out.push_str(&t.render());
    if let Some(m) = monthly_table(r) {
        let _ = writeln!(
            out,
            "\nOperability by month (share of the month's sea states):"
        );
        out.push_str(&m);
    }
    let mut curve = Table::new(["rotary speed", "operability"]);
    for p in r
        .operability_vs_rpm
        .iter()
        .filter(|p| (p.rpm % 50.0).abs() < 1e-9)
    {
        curve.row([
            format!("{:.0} rpm", p.rpm),
            format!("{:.1} %", 100.0 * p.operability),
        ]);
    }
    let _ = writeln!(
        out,
        "\nOperability against the rotary speed the tool delivers:"
    );
    out.push_str(&curve.render());
    if !r.spot_checks.is_empty() {
        let mut s = Table::new([
            "concept",
            "Hs",
            "Tp",
            "quasi-static",
            "connections slipping",
            "agrees",
        ]);
        for c in &r.spot_checks {
            s.row([
                c.concept.clone(),
                format!("{:.2} m", c.hs_m),
                format!("{:.1} s", c.tp_s),
                if c.operable {
                    "operable".to_string()
                } else {
                    "not operable".to_string()
                },
                format!(
                    "{:.0} % of {}",
                    100.0 * c.connections_with_slip,
                    c.connections
                ),
                if c.agrees { "yes".into() } else { "NO".into() },
            ]);
        }
        let _ = writeln!(
            out,
            "\nTime-domain spot check at the edge of each concept's operable region:"
        );
        out.push_str(&s.render());
    }
    let notes = text::operability_findings(r, units);
    if !notes.is_empty() {
        out.push_str("\nNotes:\n");
        for n in notes {
            let _ = writeln!(out, "- {n}");
        }
    }
    out
}
