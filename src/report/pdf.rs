//! The PDF: the same HTML page printed to A4 by a headless Chromium (the `@page` rules of
//! `templates/report.css` give the page size, margins and "page N of M" footers; the
//! inline SVG charts stay vector; Chromium embeds the fonts it uses).
//!
//! Why a browser rather than an embedded typesetter: Typst as a library gave the best output
//! but costs a ~9-minute cold release build on 2 cores and a ~50 MB binary, and the CI
//! budget covers clippy, a debug build and the tests on a clean clone; krilla has no layout,
//! printpdf's HTML path drops SVG, genpdf cannot embed SVG. Chromium is an optional runtime
//! program (Debian: `apt-get install chromium`): the build stays small and the HTML report
//! never needs it. The page's names are escaped once, in the HTML, which is the PDF source.

use std::path::{Path, PathBuf};
use std::process::Command;

use super::ReportError;

/// Names tried on PATH, after `$STICKSLIP_CHROMIUM`.
const BROWSERS: &[&str] = &[
    "chromium",
    "chromium-browser",
    "google-chrome",
    "google-chrome-stable",
];

/// The browser that prints the PDF, if there is one.
pub fn find_browser() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("STICKSLIP_CHROMIUM") {
        return Some(PathBuf::from(p));
    }
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .flat_map(|dir| BROWSERS.iter().map(move |b| dir.join(b)))
        .find(|p| p.is_file())
}

/// Print `html` (a self-contained page) to PDF bytes.
pub fn render(html: &str, scratch: &Path) -> Result<Vec<u8>, ReportError> {
    let browser = find_browser().ok_or_else(|| {
        ReportError::User(
            "--format pdf needs a Chromium on PATH (Debian: apt-get install chromium) or $STICKSLIP_CHROMIUM; the HTML report needs nothing: --format html".into(),
        )
    })?;
    let io =
        |what: &Path, e: std::io::Error| ReportError::Internal(format!("{}: {e}", what.display()));
    std::fs::create_dir_all(scratch).map_err(|e| io(scratch, e))?;
    let page = scratch.join("report.html");
    let pdf = scratch.join("report.pdf");
    std::fs::write(&page, html).map_err(|e| io(&page, e))?;
    let page_abs = std::fs::canonicalize(&page).map_err(|e| io(&page, e))?;
    let output = Command::new(&browser)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-background-networking",
            "--disable-extensions",
            "--no-first-run",
            "--no-pdf-header-footer",
            "--run-all-compositor-stages-before-draw",
        ])
        .arg(format!(
            "--user-data-dir={}",
            scratch.join("profile").display()
        ))
        .arg(format!("--print-to-pdf={}", pdf.display()))
        .arg(format!("file://{}", page_abs.display()))
        .output()
        .map_err(|e| ReportError::Internal(format!("cannot run {}: {e}", browser.display())))?;
    let bytes = std::fs::read(&pdf).map_err(|e| {
        ReportError::Internal(format!(
            "{} printed no PDF ({e}); exit status {}; stderr: {}",
            browser.display(),
            output.status,
            String::from_utf8_lossy(&output.stderr)
                .lines()
                .last()
                .unwrap_or("")
        ))
    })?;
    if !bytes.starts_with(b"%PDF-") {
        return Err(ReportError::Internal(format!(
            "{} wrote something that is not a PDF",
            browser.display()
        )));
    }
    Ok(bytes)
}

/// Pages in a PDF written by Chromium (Skia writes page dictionaries uncompressed).
pub fn page_count(pdf: &[u8]) -> usize {
    let needle = b"/Type /Page";
    pdf.windows(needle.len() + 1)
        .filter(|w| &w[..needle.len()] == needle && w[needle.len()] != b's')
        .count()
}
