//! Speed of `stickslip report` on the default study, HTML + PDF (target: 1.5 s wall in
//! release). Split into the analysis (every layer, `results::run`), the document (every
//! chapter's tables, charts and templates), the HTML, study.json + CSV, the PDF's Typst
//! source and the whole PDF (Typst layout + export), and the whole report written to disk
//! (HTML only, and HTML + PDF).

use stickslip::input::{self, Source};
use stickslip::present::UnitSystem;
use stickslip::report::{self, data, html, Format, TemplateSet};
use stickslip::results::{self, StudyResult};

const UNITS: UnitSystem = UnitSystem::Oilfield;

fn main() {
    divan::main();
}

fn loaded() -> input::Loaded {
    input::load(Source::Default, &[]).unwrap()
}

fn result() -> StudyResult {
    results::run(&loaded(), &mut |_| {}).unwrap()
}

/// A reference workload timed in the same run as the others, so that a ratio against it
/// cancels the drift of a shared machine: the whole mechanics of the base case (torque &
/// drag at 1 m, the windows, twist and minimum speed).
#[divan::bench(sample_count = 20)]
fn reference_mechanics(bencher: divan::Bencher) {
    let l = loaded();
    bencher.bench(|| stickslip::mechanics::analyse(divan::black_box(&l.study)).unwrap());
}

#[divan::bench(sample_count = 10)]
fn analysis(bencher: divan::Bencher) {
    let l = loaded();
    bencher.bench(|| results::run(divan::black_box(&l), &mut |_| {}).unwrap());
}

/// Every chapter: its tables and charts, its template rendered and parsed into the typed
/// document (numbered and checked).
#[divan::bench(sample_count = 10)]
fn document(bencher: divan::Bencher) {
    let r = result();
    bencher.bench(|| report::document(divan::black_box(&r), UNITS).unwrap());
}

#[divan::bench(sample_count = 10)]
fn html_page(bencher: divan::Bencher) {
    let r = result();
    let (doc, c) = report::document(&r, UNITS).unwrap();
    let set = TemplateSet::shipped();
    bencher.bench(|| html::render(divan::black_box(&r), &doc, &c, &set).unwrap());
}

#[divan::bench(sample_count = 10)]
fn json_and_csv(bencher: divan::Bencher) {
    let r = result();
    bencher.bench(|| (data::json(divan::black_box(&r)).unwrap(), data::tables(&r)));
}

/// The PDF's Typst source from the document, without typesetting.
#[divan::bench(sample_count = 10)]
fn pdf_source(bencher: divan::Bencher) {
    let r = result();
    let (doc, c) = report::document(&r, UNITS).unwrap();
    let set = TemplateSet::shipped();
    bencher.bench(|| report::pdf::source(divan::black_box(&doc), &c, &set).unwrap());
}

/// The whole PDF: Typst layout of every page and PDF export (fonts subset and embedded).
/// The first call also parses the bundled fonts (once per process).
#[cfg(feature = "pdf")]
#[divan::bench(sample_count = 5, sample_size = 1)]
fn pdf_typeset(bencher: divan::Bencher) {
    let r = result();
    let (doc, c) = report::document(&r, UNITS).unwrap();
    let set = TemplateSet::shipped();
    bencher.bench(|| report::pdf::render(divan::black_box(&doc), &c, &set).unwrap());
}

/// The PDF as one `stickslip report` process typesets it: Typst's memo cache emptied before
/// each sample (a later sample of `pdf_typeset` reuses the layouts the first one made; a
/// new process has none). The bundled fonts stay parsed (once per process, about 10 ms).
#[cfg(feature = "pdf")]
#[divan::bench(sample_count = 5, sample_size = 1)]
fn pdf_typeset_cold(bencher: divan::Bencher) {
    let r = result();
    let (doc, c) = report::document(&r, UNITS).unwrap();
    let set = TemplateSet::shipped();
    bencher
        .with_inputs(|| typst::comemo::evict(0))
        .bench_values(|()| report::pdf::render(divan::black_box(&doc), &c, &set).unwrap());
}

#[divan::bench(sample_count = 5)]
fn whole_html_report(bencher: divan::Bencher) {
    let l = loaded();
    let out = std::env::temp_dir().join(format!("stickslip-bench-report-{}", std::process::id()));
    bencher.bench(|| {
        let r = results::run(&l, &mut |_| {}).unwrap();
        let rendered = report::render(&r, &[Format::Html], UNITS).unwrap();
        report::write_report(&out, &rendered.files).unwrap();
    });
    let _ = std::fs::remove_dir_all(&out);
}

/// What `stickslip report` does by default: analysis, HTML and PDF, written to disk.
#[cfg(feature = "pdf")]
#[divan::bench(sample_count = 5, sample_size = 1)]
fn whole_report_html_and_pdf(bencher: divan::Bencher) {
    let l = loaded();
    let out =
        std::env::temp_dir().join(format!("stickslip-bench-report-pdf-{}", std::process::id()));
    bencher.bench(|| {
        let r = results::run(&l, &mut |_| {}).unwrap();
        let rendered = report::render(&r, &[Format::Html, Format::Pdf], UNITS).unwrap();
        report::write_report(&out, &rendered.files).unwrap();
    });
    let _ = std::fs::remove_dir_all(&out);
}

// Where the PDF's time goes: the cold typesetting of the base report with one ingredient
// changed at a time (the markup edited as text, or the charts' files replaced), and
// Typst's steps apart. Each compares with `pdf_typeset_cold` of the same run.

/// The base report's Typst source, title and chart files, made once per bench process.
#[cfg(feature = "pdf")]
type Typst = (
    report::pdf::Source,
    String,
    std::collections::BTreeMap<String, Vec<u8>>,
);

#[cfg(feature = "pdf")]
static SOURCE: std::sync::LazyLock<Typst> = std::sync::LazyLock::new(|| {
    let r = result();
    let (doc, c) = report::document(&r, UNITS).unwrap();
    let set = TemplateSet::shipped();
    let source = report::pdf::source(&doc, &c, &set).unwrap();
    let files = report::plot::with_font_family(&c, report::pdf::CHART_FONT)
        .into_iter()
        .map(|c| (format!("charts/{}.svg", c.id), c.svg.into_bytes()))
        .collect();
    (source, doc.title.clone(), files)
});

/// The cold typesetting of the base report with its markup through `edit` and, if
/// `blank_charts`, every chart an empty SVG of the same size.
#[cfg(feature = "pdf")]
fn cold_variant(bencher: divan::Bencher, edit: fn(&str) -> String, blank_charts: bool) {
    let (source, title, files) = &*SOURCE;
    let mut source = source.clone();
    source.markup = edit(&source.markup);
    let mut files = files.clone();
    if blank_charts {
        for v in files.values_mut() {
            *v = br#"<svg xmlns="http://www.w3.org/2000/svg" width="800" height="480" viewBox="0 0 800 480"></svg>"#.to_vec();
        }
    }
    bencher
        .with_inputs(|| typst::comemo::evict(0))
        .bench_values(|()| report::pdf::typeset(&source, title, files.clone()).unwrap());
}

/// `pdf_typeset_cold` through this file's own path (the same work; the baseline of the
/// variants below).
#[cfg(feature = "pdf")]
#[divan::bench(sample_count = 3, sample_size = 1)]
fn pdf_variant_as_is(bencher: divan::Bencher) {
    cold_variant(bencher, |s| s.to_string(), false);
}

/// Every chart an empty SVG: what the 27 charts cost (loading, layout, export).
#[cfg(feature = "pdf")]
#[divan::bench(sample_count = 3, sample_size = 1)]
fn pdf_variant_blank_charts(bencher: divan::Bencher) {
    cold_variant(bencher, |s| s.to_string(), true);
}

/// Every table's body rows left out (captions, headers and labels kept): what the rows cost.
#[cfg(feature = "pdf")]
#[divan::bench(sample_count = 3, sample_size = 1)]
fn pdf_variant_no_table_rows(bencher: divan::Bencher) {
    cold_variant(
        bencher,
        |s| {
            s.lines()
                .filter(|l| !l.starts_with("  ") || l.starts_with("  table.header("))
                .collect::<Vec<_>>()
                .join("\n")
        },
        false,
    );
}

/// Every `auto` table column a `1fr` one (Typst measures an `auto` column's cells before it
/// lays them out).
#[cfg(feature = "pdf")]
#[divan::bench(sample_count = 3, sample_size = 1)]
fn pdf_variant_fixed_columns(bencher: divan::Bencher) {
    cold_variant(
        bencher,
        |s| {
            s.lines()
                .map(|l| {
                    if l.contains("table(columns: (") {
                        l.replace("auto", "1fr")
                    } else {
                        l.to_string()
                    }
                })
                .collect::<Vec<_>>()
                .join("\n")
        },
        false,
    );
}

/// The footer's "of M" and the contents left out: what the introspection (the layout's
/// second iteration) costs.
#[cfg(feature = "pdf")]
#[divan::bench(sample_count = 3, sample_size = 1)]
fn pdf_variant_no_page_total_no_contents(bencher: divan::Bencher) {
    cold_variant(
        bencher,
        |s| {
            s.replace(" of #counter(page).final().first()", "")
                .replace("\n#contents\n", "\n")
        },
        false,
    );
}

/// Typst's compile (evaluation, layout until it converges) alone, memo cache emptied.
#[cfg(feature = "pdf")]
#[divan::bench(sample_count = 3, sample_size = 1)]
fn pdf_compile_cold(bencher: divan::Bencher) {
    let (source, title, files) = &*SOURCE;
    bencher
        .with_inputs(|| typst::comemo::evict(0))
        .bench_values(|()| report::pdf::typeset::compile(source, title, files.clone()).unwrap());
}

/// The PDF export (krilla: fonts subset, charts converted, streams compressed) of the
/// compiled base report alone.
#[cfg(feature = "pdf")]
#[divan::bench(sample_count = 3, sample_size = 1)]
fn pdf_export(bencher: divan::Bencher) {
    let (source, title, files) = &*SOURCE;
    let (world, doc) = report::pdf::typeset::compile(source, title, files.clone()).unwrap();
    bencher.bench(|| report::pdf::typeset::export(&world, &doc).unwrap());
}

/// Parsing Typst's bundled fonts (once per process in `stickslip report`).
#[cfg(feature = "pdf")]
#[divan::bench(sample_count = 3, sample_size = 1)]
fn pdf_fonts_parse(bencher: divan::Bencher) {
    bencher.bench(report::pdf::typeset::parse_fonts);
}
