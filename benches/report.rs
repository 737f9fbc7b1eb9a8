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
