//! `stickslip report`: the study → HTML (+ PDF), study.json and tables/*.csv, written
//! atomically into one directory.

use std::io::IsTerminal;
use std::path::PathBuf;
use std::time::Instant;

use clap::{Args, ValueEnum};

use super::output::write_new_files;
use super::{emitln, CliError, StudyArgs, UnitSystem};
use crate::report::chapters::Order;
use crate::report::template::{shipped_files, ORDER};
use crate::report::{self, Format, ReportError, TemplateSet};
use crate::results;

/// `--format`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum FormatArg {
    /// the self-contained page, with the weight sliders
    Html,
    /// A4, typeset by the embedded Typst
    Pdf,
}

impl From<FormatArg> for Format {
    fn from(f: FormatArg) -> Self {
        match f {
            FormatArg::Html => Format::Html,
            FormatArg::Pdf => Format::Pdf,
        }
    }
}

#[derive(Args, Debug)]
pub struct ReportArgs {
    #[command(flatten)]
    pub study: StudyArgs,
    /// Output directory (created if missing; a previous report there is replaced as a
    /// whole). Default: reports/<study file stem>, reports/default for the embedded default study.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Formats besides study.json and tables/*.csv, comma-separated. `pdf` is typeset by the
    /// embedded Typst (A4, contents with page numbers, equations). Default: html,pdf (html
    /// only in a build without the `pdf` feature).
    #[arg(long, value_enum, value_delimiter = ',')]
    pub format: Option<Vec<FormatArg>>,
    /// A folder of templates that replace the shipped ones of the same file name
    /// (chapters/NAME.md.j2, report.css, report.html.j2, report.typ.j2, scoring.js) and a
    /// chapters.ron with the chapters' order; `stickslip init DIR --templates` writes copies.
    #[arg(long, value_name = "DIR")]
    pub templates: Option<PathBuf>,
    /// Set a criterion's relative weight for the scoring section (repeatable), as
    /// `stickslip score --weight`: --weight cost=3 --weight "gross weight=0.5".
    #[arg(long = "weight", value_name = "NAME=W")]
    pub weight: Vec<String>,
    /// Weights from a RON file, as `stickslip score --weights` takes them: plain weights
    /// or AHP pairwise comparisons; `--weight` applies after it.
    #[arg(long, value_name = "FILE.ron")]
    pub weights: Option<PathBuf>,
    #[command(flatten)]
    pub catalogs: super::concepts::CatalogArgs,
    /// Open the HTML in the default browser afterwards, when there is one.
    #[arg(long)]
    pub open: bool,
    /// No progress bar and no summary line.
    #[arg(long)]
    pub quiet: bool,
}

impl From<ReportError> for CliError {
    fn from(e: ReportError) -> Self {
        match e {
            ReportError::User(m) => CliError::Study(m),
            ReportError::Internal(m) => CliError::Internal(m),
        }
    }
}

pub fn run_report(a: &ReportArgs, units: UnitSystem) -> Result<(), CliError> {
    let started = Instant::now();
    let out = a
        .out
        .clone()
        .unwrap_or_else(|| report::default_out_dir(a.study.study.as_deref()));
    // refuse a bad output path before any work
    if out.exists() && !out.is_dir() {
        return Err(CliError::Write {
            path: out.display().to_string(),
            message: "exists and is not a directory".into(),
        });
    }
    // the user's templates and their order are read and checked before any work
    let templates = match &a.templates {
        Some(dir) => {
            let (set, warnings) = TemplateSet::with_overrides(dir)?;
            for w in warnings {
                eprintln!("warning: {w}");
            }
            set.check()?;
            Order::of(&set)?;
            set
        }
        None => TemplateSet::shipped(),
    };
    let mut loaded = a.catalogs.over(&a.study)?.load()?;
    let formats: Vec<Format> = match &a.format {
        Some(f) => f.iter().map(|f| Format::from(*f)).collect(),
        None if cfg!(feature = "pdf") => vec![Format::Html, Format::Pdf],
        None => vec![Format::Html],
    };
    if !cfg!(feature = "pdf") && formats.contains(&Format::Pdf) {
        return Err(ReportError::User("this stickslip is built without the `pdf` feature (cargo build --no-default-features): build it with the default features for --format pdf, or use --format html".into()).into());
    }
    // --weight for the scoring section, as `stickslip score` takes them
    let pairs = a
        .weight
        .iter()
        .map(|w| crate::input::scoring::parse_weight_arg(w))
        .collect::<Result<Vec<_>, _>>()?;
    let names = loaded.study.scoring.criteria.criterion_names();
    if let Some(p) = &a.weights {
        let (_, warnings) = crate::input::scoring::apply_weights_file_warned(
            &mut loaded.study.scoring.weights,
            &names,
            p,
        )?;
        super::print_warnings(&warnings);
    }
    crate::input::scoring::apply_named_weights(
        &mut loaded.study.scoring.weights,
        &names,
        pairs.iter().map(|(n, w)| (n.as_str(), *w)),
        "--weight",
    )?;
    let show_progress = !a.quiet && std::io::stderr().is_terminal();
    let total = (results::STAGES.len() + 2) as u64;
    let bar = if show_progress {
        let b = indicatif::ProgressBar::new(total);
        b.set_style(
            indicatif::ProgressStyle::with_template("{bar:30.cyan/blue} {pos}/{len} {msg}")
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        Some(b)
    } else {
        None
    };
    let step = |msg: &str| {
        if let Some(b) = &bar {
            b.set_message(msg.to_string());
            b.inc(1);
        }
    };
    let result = results::run(&loaded, &mut |stage| step(stage))?;
    let analysis = started.elapsed();
    step("rendering");
    let rendered = report::render_with(&result, &formats, units, &templates)?;
    step("writing");
    report::write_report(&out, &rendered.files)?;
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    if !a.quiet {
        let names: Vec<String> = rendered
            .files
            .iter()
            .filter(|(p, _)| p.parent().is_some_and(|d| d.as_os_str().is_empty()))
            .map(|(p, _)| p.display().to_string())
            .collect();
        eprintln!(
            "wrote {} ({}, tables/) in {:.2} s: analysis {:.0} ms, document {:.0} ms, html {:.0} ms, pdf {:.0} ms",
            out.display(),
            names.join(", "),
            started.elapsed().as_secs_f64(),
            analysis.as_secs_f64() * 1e3,
            rendered.document_time.as_secs_f64() * 1e3,
            rendered.html_time.as_secs_f64() * 1e3,
            rendered.pdf_time.as_secs_f64() * 1e3,
        );
    }
    emitln(&out.display().to_string())?;
    if a.open {
        let page = out.join("report.html");
        if page.exists() {
            let opener = if cfg!(target_os = "macos") {
                "open"
            } else {
                "xdg-open"
            };
            if std::process::Command::new(opener)
                .arg(&page)
                .spawn()
                .is_err()
            {
                eprintln!(
                    "note: no browser to open {} ({opener} not found)",
                    page.display()
                );
            }
        } else {
            eprintln!("note: --open needs --format html");
        }
    }
    Ok(())
}

/// `stickslip init DIR --templates`: a copy of every shipped template into DIR, and the
/// chapters' order as DIR/chapters.ron, to edit and pass to `stickslip report --templates DIR`.
pub fn run_init_templates(dir: &std::path::Path, force: bool) -> Result<(), CliError> {
    let mut files = shipped_files();
    files.push((ORDER.to_string(), Order::default().to_ron()));
    let targets: Vec<(PathBuf, &str)> = files
        .iter()
        .map(|(name, text)| (dir.join(name), text.as_str()))
        .collect();
    write_new_files(dir, &targets, force)?;
    emitln(&format!(
        "Edit the templates and run: stickslip report --templates {}",
        dir.display()
    ))
}
