//! The PDF: `templates/report.typ.j2` rendered with minijinja over the [`StudyResult`] to
//! Typst markup, then typeset by Typst embedded as a library (feature `pdf`, on by default):
//! A4, "page N of M" footers, an outline with page numbers, the thesis equations in Typst
//! math, the chart SVGs kept as vectors, every font embedded (Typst's own bundle, compiled
//! into the binary: no program and no system font is needed).
//!
//! No value from the study is ever written into the markup. The template's formatter puts
//! every `{{ value }}` into a list handed to Typst as `sys.inputs.values` and writes only a
//! reference to it (`#vals.at(12);`), so a name such as `<script>` or `#set page(..)` or
//! `$x$` is text in the PDF by construction; only the template itself is markup. The chart
//! SVGs and their captions are files of the compiler's virtual file system.
//!
//! Why Typst rather than a browser's print-to-PDF (the previous path): it typesets math
//! and page-numbered outlines, which print-to-PDF cannot, runs in-process in about 0.5 s
//! (23 pages, release) instead of 2.7 s, and needs no 290 MB browser on every machine; the
//! cost is build time (the README's PDF paragraph), which `--no-default-features` avoids.

#[cfg(feature = "pdf")]
use std::collections::BTreeMap;
use std::sync::{Arc, Mutex};

use minijinja::{Environment, Value};

use super::charts::Chart;
use super::ReportError;
use crate::study::StudyResult;

pub const TEMPLATE: &str = include_str!("../../templates/report.typ.j2");

/// The user error of `--format pdf` in a build without the `pdf` feature.
pub const NO_PDF: &str = "--format pdf: this stickslip was built without the `pdf` feature (rebuild with default features); --format html needs nothing";

/// The font family the chart SVGs use in the PDF (Typst's bundle has no sans face).
pub const CHART_FONT: &str = "Libertinus Serif";

/// The Typst source of the report and the values it refers to by index.
#[derive(Debug, Clone)]
pub struct Source {
    pub markup: String,
    pub values: Vec<String>,
}

/// Render the template to Typst markup. Every interpolated value goes into
/// [`Source::values`]; the markup gets `#vals.at(i);` in its place (values marked `safe`
/// in the template, i.e. template literals, are written as they are).
pub fn source(result: &StudyResult) -> Result<Source, String> {
    let values: Arc<Mutex<Vec<String>>> = Arc::default();
    let mut env = Environment::new();
    env.set_undefined_behavior(minijinja::UndefinedBehavior::Strict);
    env.add_filter("u", super::html::unit_filter);
    let sink = Arc::clone(&values);
    env.set_formatter(move |out, _state, value| {
        if value.is_safe() {
            return out.write_str(&value.to_string()).map_err(Into::into);
        }
        let mut list = sink.lock().map_err(|_| {
            minijinja::Error::new(
                minijinja::ErrorKind::InvalidOperation,
                "the value list is poisoned",
            )
        })?;
        let text = if value.is_none() {
            String::new()
        } else {
            value.to_string()
        };
        list.push(text);
        write!(out, "#vals.at({});", list.len() - 1).map_err(Into::into)
    });
    env.add_template("report.typ", TEMPLATE)
        .map_err(|e| format!("template report.typ: {e:#}"))?;
    let markup = env
        .get_template("report.typ")
        .map_err(|e| e.to_string())?
        .render(minijinja::context! { r => Value::from_serialize(result) })
        .map_err(|e| format!("rendering report.typ: {e:#}"))?;
    drop(env);
    let values = std::mem::take(&mut *values.lock().map_err(|_| "the value list is poisoned")?);
    Ok(Source { markup, values })
}

/// `charts.json`: id → title and caption, read by the template's `chart(id)`.
#[cfg(feature = "pdf")]
fn chart_index(charts: &[Chart]) -> Result<String, String> {
    let index: BTreeMap<&str, BTreeMap<&str, &str>> = charts
        .iter()
        .map(|c| {
            (
                c.id.as_str(),
                BTreeMap::from([("title", c.title.as_str()), ("caption", c.caption.as_str())]),
            )
        })
        .collect();
    serde_json::to_string(&index).map_err(|e| e.to_string())
}

/// Typeset the report to PDF bytes. `charts` are the SVGs of [`super::charts::all`]
/// (their font family is switched to [`CHART_FONT`] here).
#[cfg(feature = "pdf")]
pub fn render(result: &StudyResult, charts: &[Chart]) -> Result<Vec<u8>, ReportError> {
    let source = source(result).map_err(ReportError::Internal)?;
    let mut files = BTreeMap::new();
    files.insert(
        "charts.json".to_string(),
        chart_index(charts)
            .map_err(ReportError::Internal)?
            .into_bytes(),
    );
    for c in super::charts::with_font_family(charts, CHART_FONT) {
        files.insert(format!("charts/{}.svg", c.id), c.svg.into_bytes());
    }
    typeset(&source, &result.inputs.name, files)
}

/// Typeset Typst `source` (with `files` in its virtual file system, `title` as the PDF's
/// document title) to PDF bytes. A Typst error is an internal error: the template is ours.
#[cfg(feature = "pdf")]
pub fn typeset(
    source: &Source,
    title: &str,
    files: BTreeMap<String, Vec<u8>>,
) -> Result<Vec<u8>, ReportError> {
    typeset::pdf(source, title, files).map_err(ReportError::Internal)
}

/// Without the `pdf` feature there is no typesetter: asking for a PDF is a user error.
#[cfg(not(feature = "pdf"))]
pub fn render(_result: &StudyResult, _charts: &[Chart]) -> Result<Vec<u8>, ReportError> {
    Err(ReportError::User(NO_PDF.into()))
}

#[cfg(feature = "pdf")]
mod typeset {
    //! The Typst [`World`]: one main source, a virtual file map, the bundled fonts.

    use std::collections::BTreeMap;
    use std::sync::LazyLock;

    use typst::diag::{FileError, FileResult, Severity, SourceDiagnostic};
    use typst::foundations::{Array, Bytes, Datetime, Dict, Duration, Smart, Value};
    use typst::syntax::{FileId, RootedPath, Source as TypstSource, VirtualPath, VirtualRoot};
    use typst::text::{Font, FontBook};
    use typst::utils::LazyHash;
    use typst::{Library, LibraryExt, World, WorldExt};
    use typst_layout::PagedDocument;

    use super::Source;

    /// Typst's bundled fonts (Libertinus Serif, New Computer Modern and its math face,
    /// DejaVu Sans Mono), parsed once per process.
    static FONTS: LazyLock<(LazyHash<FontBook>, Vec<Font>)> = LazyLock::new(|| {
        let fonts: Vec<Font> = typst_assets::fonts()
            .flat_map(|data| Font::iter(Bytes::new(data)))
            .collect();
        let book = FontBook::from_fonts(&fonts);
        (LazyHash::new(book), fonts)
    });

    struct ReportWorld {
        library: LazyHash<Library>,
        main: TypstSource,
        files: BTreeMap<String, Bytes>,
    }

    impl World for ReportWorld {
        fn library(&self) -> &LazyHash<Library> {
            &self.library
        }
        fn book(&self) -> &LazyHash<FontBook> {
            &FONTS.0
        }
        fn main(&self) -> FileId {
            self.main.id()
        }
        fn source(&self, id: FileId) -> FileResult<TypstSource> {
            if id == self.main.id() {
                Ok(self.main.clone())
            } else {
                let text = String::from_utf8(self.file(id)?.to_vec())
                    .map_err(|_| FileError::InvalidUtf8)?;
                Ok(TypstSource::new(id, text))
            }
        }
        fn file(&self, id: FileId) -> FileResult<Bytes> {
            let path = id.vpath().get_without_slash();
            self.files
                .get(path)
                .cloned()
                .ok_or_else(|| FileError::NotFound(path.into()))
        }
        fn font(&self, index: usize) -> Option<Font> {
            FONTS.1.get(index).cloned()
        }
        /// Today in UTC (the offset, if any, is ignored: the report only shows the date).
        fn today(&self, _offset: Option<Duration>) -> Option<Datetime> {
            let days = std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .ok()?
                .as_secs()
                / 86_400;
            let (y, m, d) = civil_from_days(days as i64);
            Datetime::from_ymd(y, m, d)
        }
    }

    /// Gregorian date of a day count since 1970-01-01 (H. Hinnant's `civil_from_days`).
    fn civil_from_days(z: i64) -> (i32, u8, u8) {
        let z = z + 719_468;
        let era = z.div_euclid(146_097);
        let doe = z - era * 146_097;
        let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
        let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
        let mp = (5 * doy + 2) / 153;
        let d = doy - (153 * mp + 2) / 5 + 1;
        let m = if mp < 10 { mp + 3 } else { mp - 9 };
        let y = yoe + era * 400 + i64::from(m <= 2);
        (y as i32, m as u8, d as u8)
    }

    /// One diagnostic as "error: message (report.typ line N: `source line`)".
    fn describe(world: &ReportWorld, d: &SourceDiagnostic) -> String {
        let level = match d.severity {
            Severity::Error => "error",
            Severity::Warning => "warning",
        };
        let mut text = format!("{level}: {}", d.message);
        if let Some(range) = world.range(d.span) {
            let src = world.main.text();
            let start = range.start.min(src.len());
            let line = src[..start].matches('\n').count() + 1;
            let line_text = src.lines().nth(line - 1).unwrap_or("").trim();
            text.push_str(&format!(
                " (generated report.typ line {line}: `{line_text}`)"
            ));
        }
        for hint in &d.hints {
            text.push_str(&format!("; hint: {}", hint.v));
        }
        text
    }

    /// Compile `source` with `files` beside it and export the PDF.
    pub fn pdf(
        source: &Source,
        title: &str,
        files: BTreeMap<String, Vec<u8>>,
    ) -> Result<Vec<u8>, String> {
        let mut inputs = Dict::new();
        let values: Array = source
            .values
            .iter()
            .map(|v| Value::Str(v.as_str().into()))
            .collect();
        inputs.insert("values".into(), Value::Array(values));
        inputs.insert("title".into(), Value::Str(title.into()));
        let library = Library::builder().with_inputs(inputs).build();
        let path = VirtualPath::new("report.typ").map_err(|e| format!("{e:?}"))?;
        let main = TypstSource::new(
            FileId::new(RootedPath::new(VirtualRoot::Project, path)),
            source.markup.clone(),
        );
        let world = ReportWorld {
            library: LazyHash::new(library),
            main,
            files: files.into_iter().map(|(k, v)| (k, Bytes::new(v))).collect(),
        };
        let document: PagedDocument = typst::compile(&world).output.map_err(|errors| {
            let all: Vec<String> = errors.iter().map(|d| describe(&world, d)).collect();
            format!("typesetting the PDF failed: {}", all.join("; "))
        })?;
        let options = typst_pdf::PdfOptions {
            creator: Smart::Custom(Some(format!("stickslip {}", env!("CARGO_PKG_VERSION")))),
            ..Default::default()
        };
        typst_pdf::pdf(&document, &options).map_err(|errors| {
            let all: Vec<String> = errors.iter().map(|d| describe(&world, d)).collect();
            format!("exporting the PDF failed: {}", all.join("; "))
        })
    }

    #[cfg(test)]
    mod tests {
        #[test]
        fn civil_dates() {
            assert_eq!(super::civil_from_days(0), (1970, 1, 1));
            // 2000-03-01 is day 11017
            assert_eq!(super::civil_from_days(11_017), (2000, 3, 1));
        }
    }
}
