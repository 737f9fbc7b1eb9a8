//! Command-line interface: argument parsing, text tables and exit codes. The library does
//! the work and [`crate::present`] writes the words; this module only loads, calls, prints
//! and writes.

pub mod concepts;
pub mod envelope;
pub mod mechanics;
pub mod operability;
pub mod output;
pub mod report;
pub mod score;
pub mod sensitivity;
pub mod simulate;
pub mod surge;
pub mod vibration;

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand, ValueEnum};

use crate::domain::WindowMethod;
use crate::input::{self, InputError, Loaded, Reads, Source};
pub use crate::present::UnitSystem;

/// `--units`: which unit system is shown first.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, ValueEnum)]
pub enum UnitsArg {
    /// ft, in, klbf, kft·lbf, psi, gpm, ppg first, SI beside
    #[default]
    Oilfield,
    /// m, mm, kN, kN·m, MPa, L/s, kg/m³ first, oilfield beside
    Si,
    /// the Norwegian shelf's: m, mm, kN, kN·m, bar, l/min, sg first, oilfield beside
    Metric,
}

impl From<UnitsArg> for UnitSystem {
    fn from(u: UnitsArg) -> Self {
        match u {
            UnitsArg::Oilfield => UnitSystem::Oilfield,
            UnitsArg::Si => UnitSystem::Si,
            UnitsArg::Metric => UnitSystem::Metric,
        }
    }
}

/// `--windows`: how T1/T2 are found.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum WindowsArg {
    /// closed form (eqs. 5.22–5.24 solved exactly)
    Exact,
    /// appendix H's 0.05 s grid search with its ±0.1 m / ±0.05 m tolerances
    ThesisGrid,
}

impl From<WindowsArg> for WindowMethod {
    fn from(w: WindowsArg) -> Self {
        match w {
            WindowsArg::Exact => WindowMethod::Exact,
            WindowsArg::ThesisGrid => WindowMethod::ThesisGrid,
        }
    }
}

#[derive(Parser, Debug)]
#[command(
    name = "stickslip",
    version,
    about = "Heave-driven axial stick-slip of a drill string in slips during a connection: torque & drag, critical windows, minimum RPM, and the tools that keep the string rotating",
    long_about = None,
    after_help = "Without STUDY every command reads the embedded default study (concepts/default.ron: the thesis's well with 93 ft stands, a drilling semi's heave RAO and open-hole friction; concepts/thesis-base.ron is the thesis's exact case). `stickslip init DIR` writes an editable copy; `stickslip init DIR --templates` writes the report's templates for `stickslip report --templates DIR`."
)]
pub struct Cli {
    /// Primary unit system of the human output (JSON and CSV are always SI).
    #[arg(long, global = true, value_enum, default_value_t = UnitsArg::Oilfield)]
    pub units: UnitsArg,
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Torque & drag, critical displacement, heave windows T1/T2, twist and minimum RPM.
    Mechanics(mechanics::MechanicsArgs),
    /// Sweeps over string length (Table 5, Figs. 18, 20) or waves (Table 7, Figs. 21, 22).
    Sweep {
        #[command(subcommand)]
        kind: mechanics::SweepKind,
    },
    /// MD, inclination, tension, normal force, torque and twist at every step (Fig. 9, Table 2).
    Profile(mechanics::ProfileArgs),
    /// Write an editable copy of the default study and catalogues into DIR (with
    /// --templates: of the report's templates instead, for `report --templates DIR`).
    Init(InitCommand),
    /// Time-domain connection: string in slips on a heaving rig, stick-slip friction, RPM sweep vs eq. 5.30.
    Simulate(simulate::SimulateArgs),
    /// The three tool concepts (chapter 7): requirement, capacity, margin, pass/fail, and
    /// connection time and cost per trip (chapter 8).
    Concepts(concepts::ConceptsArgs),
    /// Size the PDM tool and its mud pumps: a fixed stack (--motors N --ratio I) or a search
    /// of the design space over the catalogues.
    PumpSize(concepts::PumpSizeArgs),
    /// Show the motor or pump catalogue.
    Catalog(concepts::CatalogCmdArgs),
    /// Torsional natural frequencies, resonance-free RPM bands, frequency response and
    /// amplitude along the string (chapter 6, Dareing–Livesay, any number of sections).
    Vibration(vibration::VibrationArgs),
    /// Surge and swab in the slips: the steady pressure per annular interval at the peak
    /// heave speed, and the bottom-hole pressure over a connection per rotation pattern
    /// against the pore and fracture pressures.
    Surge(surge::SurgeArgs),
    /// Trade-study scoring (Tables 10–11): ranking, weight stability, Monte-Carlo rank probabilities.
    Score(score::ScoreArgs),
    /// The trade-study report: HTML (+ PDF), study.json and tables/*.csv in one directory.
    Report(report::ReportArgs),
    /// Operability at the site: the share of the year each concept connects without axial
    /// stick-slip, from the sea states and the vessel's heave RAO; the waiting on weather it
    /// saves (with a hindcast).
    Operability(operability::OperabilityArgs),
    /// What the answer depends on: each uncertain input (friction, restored twist, torque
    /// basis, heave, bit depth, stand length) at the low and the high end of its range.
    Sensitivity(sensitivity::SensitivityArgs),
    /// The operating envelope per bit depth: the surface speed each rotation pattern needs
    /// by the connection simulator (eq. 5.30 beside it), the torsional check and resonance
    /// bands, the pressure and heave limits, and each concept's verdict and operability.
    Envelope(envelope::EnvelopeArgs),
    /// Print one study field's unit, default, hard and plausible range and source
    /// (`stickslip reference stand_length`), or, without FIELD, every field's as the Markdown
    /// table of the study-file reference.
    Reference(ReferenceArgs),
}

/// `stickslip reference [FIELD]`.
#[derive(Args, Debug)]
pub struct ReferenceArgs {
    /// A field's dotted path (`concepts.connection.stand_length`, `string.0.od`) or the end
    /// of one (`stand_length`, `plastic_viscosity`), case-insensitive.
    #[arg(value_name = "FIELD")]
    pub field: Option<String>,
}

/// `stickslip init DIR [--templates] [--force]`.
#[derive(Args, Debug)]
pub struct InitCommand {
    #[command(flatten)]
    pub files: mechanics::InitArgs,
    /// Write the report's templates (every chapter's words, the page shells, the style
    /// sheet, the chapters' order) into DIR instead of the study files.
    #[arg(long)]
    pub templates: bool,
}

/// The study a command reads, and how to change it.
#[derive(Args, Debug, Clone, Default)]
pub struct StudyArgs {
    /// Study file (RON). Default: the embedded thesis base case.
    #[arg(value_name = "STUDY")]
    pub study: Option<PathBuf>,
    /// Override a field before validation, by dotted path; VALUE is RON, or a plain string
    /// for string fields: --set well.total_depth="13000 ft" --set string.1.od="5 in"
    #[arg(long = "set", value_name = "PATH=VALUE")]
    pub set: Vec<String>,
    /// How T1/T2 are found: the exact closed form, or the thesis's 0.05 s grid search.
    #[arg(long, value_enum)]
    pub windows: Option<WindowsArg>,
}

impl StudyArgs {
    /// Load and check the study and every file it names; its warnings (values outside
    /// their plausible range) go to stderr.
    pub fn load(&self) -> Result<Loaded, CliError> {
        self.load_reading(Reads::ALL)
    }

    /// [`StudyArgs::load`], reading only the files the command uses.
    pub fn load_reading(&self, reads: Reads) -> Result<Loaded, CliError> {
        let loaded = self.load_quietly(reads)?;
        print_warnings(&loaded.warnings);
        Ok(loaded)
    }

    /// [`StudyArgs::load_reading`] without printing the warnings (the caller prints them once
    /// it knows which files it reads).
    pub fn load_quietly(&self, reads: Reads) -> Result<Loaded, CliError> {
        let source = match &self.study {
            Some(p) => Source::File(p),
            None => Source::Default,
        };
        let mut loaded = input::load_reading(source, &self.set, reads)?;
        if let Some(w) = self.windows {
            loaded.study.windows = w.into();
        }
        Ok(loaded)
    }
}

/// Values that are legal but outside their plausible range, to stderr.
pub fn print_warnings(warnings: &[input::Diagnostic]) {
    use std::io::Write;
    let mut err = std::io::stderr().lock();
    for w in warnings {
        let what = match w.severity {
            input::Severity::Note => "note",
            _ => "warning",
        };
        // a closed stderr (`… 2>&1 | head`) is not worth a panic
        let _ = writeln!(err, "{what}: {w}");
    }
}

/// What can go wrong, and which exit code it gives.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// bad input found while reading the study (exit 1)
    #[error(transparent)]
    Input(#[from] InputError),
    /// the study is readable but cannot be analysed as given (exit 1)
    #[error("{0}")]
    Study(String),
    /// a file or directory the user named cannot be written (exit 1)
    #[error("cannot write {path}: {message}")]
    Write { path: String, message: String },
    /// a bug (exit 2)
    #[error("internal error: {0}")]
    Internal(String),
    /// stdout was closed (`stickslip … | head`): stop quietly (exit 0)
    #[error("stdout closed")]
    ClosedPipe,
}

impl CliError {
    pub fn exit_code(&self) -> i32 {
        match self {
            CliError::Internal(_) => 2,
            CliError::ClosedPipe => 0,
            _ => 1,
        }
    }
}

impl From<crate::simulation::SimulationError> for CliError {
    fn from(e: crate::simulation::SimulationError) -> Self {
        if e.is_user_error() {
            CliError::Study(e.to_string())
        } else {
            CliError::Internal(e.to_string())
        }
    }
}

impl From<crate::scoring::ScoringError> for CliError {
    fn from(e: crate::scoring::ScoringError) -> Self {
        if e.is_user_error() {
            CliError::Study(e.to_string())
        } else {
            CliError::Internal(e.to_string())
        }
    }
}

impl From<crate::mechanics::MechanicsError> for CliError {
    fn from(e: crate::mechanics::MechanicsError) -> Self {
        CliError::Study(e.to_string())
    }
}

impl From<crate::mechanics::vibration::VibrationError> for CliError {
    fn from(e: crate::mechanics::vibration::VibrationError) -> Self {
        CliError::Study(e.to_string())
    }
}

impl From<crate::results::RunError> for CliError {
    fn from(e: crate::results::RunError) -> Self {
        if e.is_user_error() {
            CliError::Study(e.to_string())
        } else {
            CliError::Internal(e.to_string())
        }
    }
}

impl From<crate::concepts::ConceptError> for CliError {
    fn from(e: crate::concepts::ConceptError) -> Self {
        CliError::Study(e.to_string())
    }
}

/// Write `text` to stdout; a closed pipe ends the program quietly.
pub fn emit(text: &str) -> Result<(), CliError> {
    use std::io::Write as _;
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|_| out.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Err(CliError::ClosedPipe),
        Err(e) => Err(CliError::Internal(format!("writing to stdout: {e}"))),
    }
}

/// [`emit`] with a newline.
pub fn emitln(text: &str) -> Result<(), CliError> {
    emit(text)?;
    emit("\n")
}

/// Serialise a result as pretty JSON.
pub fn to_json<T: serde::Serialize>(value: &T) -> Result<String, CliError> {
    serde_json::to_string_pretty(value)
        .map_err(|e| CliError::Internal(format!("JSON serialisation failed: {e}")))
}

/// Run a parsed command line.
pub fn run(cli: Cli) -> Result<(), CliError> {
    let units: UnitSystem = cli.units.into();
    match cli.command {
        Command::Mechanics(a) => mechanics::run_mechanics(&a, units),
        Command::Sweep { kind } => mechanics::run_sweep(&kind, units),
        Command::Profile(a) => mechanics::run_profile(&a, units),
        Command::Init(a) if a.templates => report::run_init_templates(&a.files.dir, a.files.force),
        Command::Init(a) => mechanics::run_init(&a.files),
        Command::Simulate(a) => simulate::run_simulate(&a, units),
        Command::Concepts(a) => concepts::run_concepts(&a, units),
        Command::PumpSize(a) => concepts::run_pump_size(&a, units),
        Command::Catalog(a) => concepts::run_catalog(&a),
        Command::Vibration(a) => vibration::run_vibration(&a, units),
        Command::Score(a) => score::run_score(&a),
        Command::Surge(a) => surge::run_surge(&a, units),
        Command::Report(a) => report::run_report(&a, units),
        Command::Operability(a) => operability::run_operability(&a, units),
        Command::Sensitivity(a) => sensitivity::run_sensitivity(&a, units),
        Command::Envelope(a) => envelope::run_envelope(&a, units),
        Command::Reference(a) => match &a.field {
            None => emit(&crate::present::reference::envelope_markdown()),
            Some(f) => match crate::present::reference::field_entry(f) {
                Ok(text) => emit(&text),
                Err(e) => Err(CliError::Input(InputError::argument(
                    &format!("reference {f}"),
                    e.to_string(),
                ))),
            },
        },
    }
}
