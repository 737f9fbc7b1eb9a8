//! Renderers over the one [`StudyResult`]. The report's chapters ([`chapters`], one module
//! and one template each, in one ordered registry) write their words, tables, equations and
//! charts into one typed [`Document`], which [`html`] (inline SVG + CSS) and [`pdf`] (Typst,
//! feature `pdf`) write out; `study.json` and the CSV tables are [`data`]. The templates are
//! shipped in the binary and overridable from a folder ([`template::TemplateSet`]).
//! Rendering happens in memory; [`write_report`] then writes every file into a temporary
//! directory beside the target and renames it into place, so a failed run never leaves a
//! half-written report or touches the previous one.

pub mod chapters;
pub mod data;
pub mod filters;
pub mod html;
pub mod markup;
pub mod pdf;
pub mod plot;
pub mod template;

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use crate::present::document::Document;
use crate::present::UnitSystem;
use crate::results::StudyResult;

pub use plot::Chart;
pub use template::TemplateSet;

/// Output formats besides `study.json` and `tables/`, which are always written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    Html,
    Pdf,
}

/// A rendered report: relative path → bytes, and how long each part took.
#[derive(Debug, Default)]
pub struct Rendered {
    pub files: Vec<(PathBuf, Vec<u8>)>,
    /// the chapters: their tables, charts and words into the document
    pub document_time: Duration,
    pub html_time: Duration,
    pub data_time: Duration,
    pub pdf_time: Duration,
}

#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    /// a problem with what the user asked for or wrote (a template of theirs) (exit code 1)
    #[error("{0}")]
    User(String),
    /// a bug or an environment failure (exit code 2)
    #[error("{0}")]
    Internal(String),
}

/// The report's document and its charts, in `units`, with the shipped templates.
pub fn document(
    result: &StudyResult,
    units: UnitSystem,
) -> Result<(Document, Vec<Chart>), ReportError> {
    chapters::document(result, units, &TemplateSet::shipped())
}

/// Render every requested format in memory, numbers shown in `units`, with the shipped
/// templates.
pub fn render(
    result: &StudyResult,
    formats: &[Format],
    units: UnitSystem,
) -> Result<Rendered, ReportError> {
    render_with(result, formats, units, &TemplateSet::shipped())
}

/// Render every requested format in memory with the templates `set`.
pub fn render_with(
    result: &StudyResult,
    formats: &[Format],
    units: UnitSystem,
    set: &TemplateSet,
) -> Result<Rendered, ReportError> {
    let mut out = Rendered::default();
    if !formats.is_empty() {
        let started = Instant::now();
        let (doc, charts) = chapters::document(result, units, set)?;
        out.document_time = started.elapsed();
        if formats.contains(&Format::Pdf) {
            let started = Instant::now();
            out.files
                .push(("report.pdf".into(), pdf::render(&doc, &charts, set)?));
            out.pdf_time = started.elapsed();
        }
        if formats.contains(&Format::Html) {
            let started = Instant::now();
            out.files.push((
                "report.html".into(),
                html::render(result, &doc, &charts, set)?.into_bytes(),
            ));
            out.html_time = started.elapsed();
        }
    }
    let started = Instant::now();
    out.files.push((
        "study.json".into(),
        data::json(result)
            .map_err(ReportError::Internal)?
            .into_bytes(),
    ));
    for (name, text) in data::tables(result) {
        out.files
            .push((Path::new("tables").join(name), text.into_bytes()));
    }
    out.data_time = started.elapsed();
    Ok(out)
}

/// `reports/<stem>`: the study file's stem, or `default` for the embedded default study.
pub fn default_out_dir(study_path: Option<&Path>) -> PathBuf {
    let stem = study_path
        .and_then(|p| p.file_stem())
        .and_then(|s| s.to_str())
        .unwrap_or("default");
    Path::new("reports").join(stem)
}

/// Is `dir` safe to replace: missing, empty, or a previous stickslip report?
fn replaceable(dir: &Path) -> Result<bool, ReportError> {
    if !dir.exists() {
        return Ok(true);
    }
    if !dir.is_dir() {
        return Err(ReportError::User(format!(
            "--out {}: exists and is not a directory",
            dir.display()
        )));
    }
    let mut entries = std::fs::read_dir(dir)
        .map_err(|e| ReportError::User(format!("--out {}: {e}", dir.display())))?;
    if entries.next().is_none() {
        return Ok(true);
    }
    let previous = std::fs::read_to_string(dir.join("study.json"))
        .ok()
        .and_then(|t| serde_json::from_str::<serde_json::Value>(&t).ok())
        .and_then(|v| {
            v.get("generator")
                .and_then(|g| g.as_str())
                .map(|g| g.starts_with("stickslip"))
        })
        .unwrap_or(false);
    Ok(previous)
}

/// Write `files` as the directory `out`, replacing a previous report there atomically.
/// Refuses a non-directory, and a non-empty directory that is not a stickslip report (so
/// `--out .` cannot wipe a working directory).
pub fn write_report(out: &Path, files: &[(PathBuf, Vec<u8>)]) -> Result<(), ReportError> {
    if !replaceable(out)? {
        return Err(ReportError::User(format!(
            "--out {}: the directory is not empty and holds no stickslip report (no study.json from stickslip); choose another directory",
            out.display()
        )));
    }
    let name = out.file_name().and_then(|n| n.to_str()).ok_or_else(|| {
        ReportError::User(format!("--out {}: not a directory name", out.display()))
    })?;
    let parent = match out.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    std::fs::create_dir_all(&parent).map_err(|e| {
        ReportError::User(format!(
            "--out {}: cannot create the folder {}: {e}",
            out.display(),
            parent.display()
        ))
    })?;
    let tag = format!("{}-{}", std::process::id(), unique());
    let tmp = parent.join(format!(".{name}.tmp-{tag}"));
    // the user's path cannot be written (permissions, a read-only or virtual file system, a
    // full disk): a problem with what was asked, named with the folder and the reason
    let io = |e: std::io::Error| {
        ReportError::User(format!(
            "--out {}: cannot write the report into the folder {}: {e}",
            out.display(),
            parent.display()
        ))
    };
    let result = (|| {
        std::fs::create_dir(&tmp).map_err(io)?;
        for (rel, bytes) in files {
            let path = tmp.join(rel);
            if let Some(dir) = path.parent() {
                std::fs::create_dir_all(dir).map_err(io)?;
            }
            std::fs::write(&path, bytes).map_err(io)?;
        }
        if out.exists() {
            let old = parent.join(format!(".{name}.old-{tag}"));
            std::fs::rename(out, &old).map_err(io)?;
            if let Err(e) = std::fs::rename(&tmp, out) {
                // put the previous report back
                let _ = std::fs::rename(&old, out);
                return Err(io(e));
            }
            std::fs::remove_dir_all(&old).map_err(io)?;
        } else {
            std::fs::rename(&tmp, out).map_err(io)?;
        }
        Ok(())
    })();
    if result.is_err() && tmp.exists() {
        let _ = std::fs::remove_dir_all(&tmp);
    }
    result
}

/// A number unique to this call within the process (time and a counter).
fn unique() -> String {
    static COUNTER: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
    let n = COUNTER.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let t = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_nanos())
        .unwrap_or(0);
    format!("{t}-{n}")
}
