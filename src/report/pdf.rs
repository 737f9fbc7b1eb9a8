//! The PDF: the [`Document`] written as Typst markup and typeset by Typst embedded as a
//! library (feature `pdf`, on by default): A4, "page N of M" footers, the executive summary
//! before an outline with page numbers, the thesis equations in Typst math, the chart SVGs
//! kept as vectors, every font embedded (Typst's own bundle, compiled into the binary: no
//! program and no system font is needed). The page setup is the template `report.typ.j2`
//! (overridable like every template): rendered by minijinja, each value it writes is a
//! Typst string literal, so it too holds no markup from a study.
//!
//! No text of the document is ever written into the markup. Every text goes into a list
//! handed to Typst as `sys.inputs.values` and the markup holds only a reference to it
//! (`#vals.at(12);`), so a name such as `<script>` or `#set page(..)` or `$x$` is text in
//! the PDF by construction. The markup itself comes from this file, the template and the
//! equations' `&'static str` math; ids are checked plain (`[a-z0-9_-]`) by
//! [`Document::finish`] before they become labels. The chart SVGs are files of the
//! compiler's virtual file system.
//!
//! Typst rather than a browser's print-to-PDF: it typesets math and page-numbered
//! outlines, runs in-process (about 0.5 s for the whole report in release) and needs no
//! browser; the cost is build time, which `--no-default-features` avoids.

#[cfg(feature = "pdf")]
use std::collections::BTreeMap;
use std::fmt::Write;

use super::plot::Chart;
use super::template::{self, TemplateSet, TYPST_SETUP};
use super::ReportError;
use crate::present::document::{
    reference, Align, Block, CalloutKind, Cell, Document, Inline, MathPart, RowKind, Section,
};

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

struct Writer<'a> {
    doc: &'a Document,
    charts: &'a [Chart],
    out: String,
    values: Vec<String>,
}

impl Writer<'_> {
    /// `#vals.at(i);` for a new value `text`.
    fn val(&mut self, text: &str) -> String {
        self.values.push(text.to_string());
        format!("#vals.at({});", self.values.len() - 1)
    }

    fn push_val(&mut self, text: &str) {
        let v = self.val(text);
        self.out.push_str(&v);
    }

    fn inlines(&mut self, list: &[Inline]) {
        for i in list {
            self.inline(i);
        }
    }

    fn inline(&mut self, i: &Inline) {
        match i {
            Inline::Text(s) => self.push_val(s),
            Inline::Strong(v) => {
                self.out.push_str("#strong[");
                self.inlines(v);
                self.out.push(']');
            }
            Inline::Emph(v) => {
                self.out.push_str("#emph[");
                self.inlines(v);
                self.out.push(']');
            }
            Inline::Code(s) => {
                self.values.push(s.clone());
                let _ = write!(self.out, "#raw(vals.at({}));", self.values.len() - 1);
            }
            Inline::Math(m) => {
                self.out.push('$');
                self.math(&m.typst);
                self.out.push('$');
            }
            Inline::Ref(id) => {
                let label = self.doc.label(id);
                let _ = write!(self.out, "#link(<{id}>)[");
                self.push_val(&label);
                self.out.push(']');
            }
            Inline::Cite(key) => {
                let short = reference(key).map_or(*key, |r| r.short);
                let _ = write!(self.out, "#link(<ref-{key}>)[");
                self.push_val(short);
                self.out.push(']');
            }
            Inline::Span { content, .. } => self.inlines(content),
            Inline::Widget(_) => {}
        }
    }

    fn math(&mut self, parts: &[MathPart]) {
        for p in parts {
            match p {
                MathPart::Markup(m) => self.out.push_str(m),
                // parenthesised: in math a `;` or `(` after a call would continue it
                MathPart::Value(v) => {
                    self.values.push(v.clone());
                    let _ = write!(self.out, " #(vals.at({})) ", self.values.len() - 1);
                }
            }
        }
    }

    /// A table cell's content as Typst content `[…]`.
    fn cell(&mut self, cell: &Cell, fail: bool, bold: bool) {
        let colour = match (cell.verdict, fail) {
            (Some(true), _) => Some("good"),
            (Some(false), _) | (None, true) => Some("bad"),
            _ => None,
        };
        self.out.push('[');
        if let Some(c) = colour {
            let _ = write!(self.out, "#text(fill: {c})[");
        }
        if bold || cell.verdict == Some(false) {
            self.out.push_str("#strong[");
        }
        self.inlines(&cell.content);
        if bold || cell.verdict == Some(false) {
            self.out.push(']');
        }
        if colour.is_some() {
            self.out.push(']');
        }
        self.out.push(']');
    }

    fn caption(&mut self, number: usize, caption: &[Inline]) {
        self.out.push_str("[#strong[");
        self.push_val(&format!("Table {number}."));
        self.out.push_str("] ");
        self.inlines(caption);
        self.out.push(']');
    }

    fn blocks(&mut self, blocks: &[Block]) {
        for b in blocks {
            self.block(b);
        }
    }

    fn block(&mut self, b: &Block) {
        match b {
            Block::Para(v) => {
                self.inlines(v);
                self.out.push_str("\n\n");
            }
            Block::Note(v) => {
                self.out.push_str("#note[");
                self.inlines(v);
                self.out.push_str("]\n\n");
            }
            Block::List(items) => {
                for item in items {
                    self.out.push_str("- ");
                    self.inlines(item);
                    self.out.push('\n');
                }
                self.out.push('\n');
            }
            Block::Table(tb) => {
                let columns: Vec<&crate::present::document::Column> =
                    tb.columns.iter().filter(|c| !c.screen_only).collect();
                let keep: Vec<bool> = tb.columns.iter().map(|c| !c.screen_only).collect();
                let widths: Vec<&str> = columns
                    .iter()
                    .map(|c| if c.wrap { "1fr" } else { "auto" })
                    .collect();
                let aligns: Vec<&str> = columns.iter().map(|c| align(c.align)).collect();
                self.out.push_str("#tablefig(");
                self.caption(tb.number, &tb.caption);
                let _ = write!(
                    self.out,
                    ", table(columns: ({},), align: ({},),\n  table.header(",
                    widths.join(", "),
                    aligns.join(", ")
                );
                for col in &columns {
                    self.out.push_str("[#strong[");
                    self.inlines(&col.header);
                    self.out.push_str("]], ");
                }
                self.out.push_str("),\n");
                for r in tb.rows.iter().filter(|r| !r.screen_only) {
                    self.out.push_str("  ");
                    for (cell, _) in r.cells.iter().zip(&keep).filter(|(_, k)| **k) {
                        self.cell(cell, r.kind == RowKind::Fail, r.kind == RowKind::Total);
                        self.out.push_str(", ");
                    }
                    self.out.push('\n');
                }
                let _ = write!(self.out, ")) <{}>\n\n", tb.id);
            }
            Block::KeyValue(kv) => {
                self.out.push_str("#tablefig(");
                self.caption(kv.number, &kv.caption);
                self.out
                    .push_str(", table(columns: (auto, 1fr), align: (left, left),\n");
                for (k, v) in &kv.rows {
                    self.out.push_str("  [");
                    self.inlines(k);
                    self.out.push_str("], [");
                    self.inlines(v);
                    self.out.push_str("],\n");
                }
                let _ = write!(self.out, ")) <{}>\n\n", kv.id);
            }
            Block::Figure(f) => {
                if !self.charts.iter().any(|c| c.id == f.id) {
                    return;
                }
                let _ = write!(self.out, "#chartfig(\"{}\", [#strong[", f.id);
                self.push_val(&format!("Figure {}. {}.", f.number, f.title));
                self.out.push_str("] ");
                self.inlines(&f.caption);
                let _ = write!(self.out, "]) <fig-{}>\n\n", f.id);
            }
            Block::Equation(e) => {
                self.out.push_str("#eqn(");
                self.values.push(e.label());
                let _ = write!(self.out, "vals.at({}), $ ", self.values.len() - 1);
                self.math(&e.math.typst);
                self.out.push_str(" $)\n\n");
            }
            Block::Callout(cb) => {
                let kind = match cb.kind {
                    CalloutKind::Decision => "decision",
                    CalloutKind::Warning => "warning",
                    CalloutKind::Note => "notebox",
                };
                let _ = write!(self.out, "#callout(\"{kind}\", [");
                self.push_val(&cb.title);
                self.out.push_str("], [\n");
                self.blocks(&cb.blocks);
                let _ = write!(self.out, "]) <{}>\n\n", cb.id);
            }
            // the study file is on the page (and in study.json); the PDF leaves it out
            Block::Code(_) => {}
            Block::Columns(cols) => {
                let _ = writeln!(
                    self.out,
                    "#grid(columns: ({}), gutter: 10pt,",
                    vec!["1fr"; cols.len()].join(", ")
                );
                for col in cols {
                    self.out.push_str("[\n");
                    self.blocks(col);
                    self.out.push_str("],\n");
                }
                self.out.push_str(")\n\n");
            }
            Block::Screen(_) => {}
            Block::References(list) => {
                for r in list {
                    self.out.push_str("#refentry[");
                    self.push_val(r.entry);
                    let _ = writeln!(self.out, "] <ref-{}>", r.key);
                }
                self.out.push('\n');
            }
        }
    }

    fn section(&mut self, s: &Section, level: usize, outlined: bool) {
        let _ = write!(self.out, "#heading(level: {level}, outlined: {outlined})[");
        self.push_val(&s.heading());
        let _ = write!(self.out, "] <{}>\n\n", s.id);
        self.blocks(&s.blocks);
        for sub in &s.subsections {
            self.section(sub, (level + 1).min(4), outlined);
        }
    }
}

fn align(a: Align) -> &'static str {
    match a {
        Align::Left => "left",
        Align::Right => "right",
        Align::Center => "center",
    }
}

/// The page setup of `set` rendered: its values as Typst string literals.
fn setup(doc: &Document, set: &TemplateSet) -> Result<String, ReportError> {
    let text = set
        .get(TYPST_SETUP)
        .ok_or_else(|| ReportError::Internal(format!("no template {TYPST_SETUP}")))?;
    let mut env = minijinja::Environment::new();
    env.set_undefined_behavior(minijinja::UndefinedBehavior::Strict);
    env.set_debug(true);
    env.set_formatter(|out, _, value| {
        let text = value.to_string();
        let written = if value.is_safe() {
            text
        } else {
            template::typst_string(&text)
        };
        out.write_str(&written).map_err(minijinja::Error::from)
    });
    env.add_template(TYPST_SETUP, text)
        .map_err(|e| template::template_error(set, &e))?;
    let tmpl = env
        .get_template(TYPST_SETUP)
        .map_err(|e| template::template_error(set, &e))?;
    tmpl.render(minijinja::context! { title => doc.title, subtitle => doc.subtitle })
        .map_err(|e| template::template_error(set, &e))
}

/// The document as Typst markup after the page setup of `set`. Every text of the document
/// is in [`Source::values`].
pub fn source(doc: &Document, charts: &[Chart], set: &TemplateSet) -> Result<Source, ReportError> {
    let mut w = Writer {
        doc,
        charts,
        out: String::new(),
        values: Vec::new(),
    };
    w.out.push_str(&setup(doc, set)?);
    w.out.push_str("\n#titleblock[");
    w.push_val(&doc.title);
    w.out.push_str("][");
    w.push_val(&doc.subtitle);
    w.out.push_str("]\n\n");
    w.blocks(&doc.top);
    for s in &doc.front {
        w.section(s, 1, false);
    }
    w.out.push_str("#contents\n\n");
    for s in &doc.body {
        w.section(s, 1, true);
    }
    if !doc.appendix.is_empty() {
        w.out.push_str("#appendixpart\n\n");
        for s in &doc.appendix {
            w.section(s, 1, true);
        }
    }
    Ok(Source {
        markup: w.out,
        values: w.values,
    })
}

/// Typeset the report to PDF bytes with the page setup of `set`. `charts` are the chapters'
/// SVGs (their font family is switched to [`CHART_FONT`] here).
#[cfg(feature = "pdf")]
pub fn render(doc: &Document, charts: &[Chart], set: &TemplateSet) -> Result<Vec<u8>, ReportError> {
    let source = source(doc, charts, set)?;
    let mut files = BTreeMap::new();
    for c in super::plot::with_font_family(charts, CHART_FONT) {
        files.insert(format!("charts/{}.svg", c.id), c.svg.into_bytes());
    }
    typeset(&source, &doc.title, files)
}

/// Typeset Typst `source` (with `files` in its virtual file system, `title` as the PDF's
/// document title) to PDF bytes. A Typst error is an internal error: the markup is ours.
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
pub fn render(
    _doc: &Document,
    _charts: &[Chart],
    _set: &TemplateSet,
) -> Result<Vec<u8>, ReportError> {
    Err(ReportError::User(NO_PDF.into()))
}

#[cfg(feature = "pdf")]
#[doc(hidden)]
pub mod typeset {
    //! The Typst [`World`]: one main source, a virtual file map, the bundled fonts; its
    //! steps (fonts, compile, export) public for the benchmarks.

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
    static FONTS: LazyLock<(LazyHash<FontBook>, Vec<Font>)> = LazyLock::new(parse_fonts);

    /// Every bundled font parsed, and their book.
    pub fn parse_fonts() -> (LazyHash<FontBook>, Vec<Font>) {
        let fonts: Vec<Font> = typst_assets::fonts()
            .flat_map(|data| Font::iter(Bytes::new(data)))
            .collect();
        let book = FontBook::from_fonts(&fonts);
        (LazyHash::new(book), fonts)
    }

    /// One report's sources, files and fonts for Typst.
    pub struct ReportWorld {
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
            let (y, m, d) = crate::domain::calendar::civil_from_days(days as i64);
            Datetime::from_ymd(y as i32, m as u8, d as u8)
        }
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
        let (world, document) = compile(source, title, files)?;
        export(&world, &document)
    }

    /// The compiled world and document of `source` with `files` beside it.
    pub fn compile(
        source: &Source,
        title: &str,
        files: BTreeMap<String, Vec<u8>>,
    ) -> Result<(ReportWorld, PagedDocument), String> {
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
        Ok((world, document))
    }

    /// The PDF of `document` compiled in `world`.
    pub fn export(world: &ReportWorld, document: &PagedDocument) -> Result<Vec<u8>, String> {
        let options = typst_pdf::PdfOptions {
            creator: Smart::Custom(Some(format!("stickslip {}", env!("CARGO_PKG_VERSION")))),
            ..Default::default()
        };
        typst_pdf::pdf(document, &options).map_err(|errors| {
            let all: Vec<String> = errors.iter().map(|d| describe(world, d)).collect();
            format!("exporting the PDF failed: {}", all.join("; "))
        })
    }
}
