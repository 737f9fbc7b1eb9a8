//! Speed target of issue 6: `stickslip report` on the default study, HTML + PDF, ≤ 1.5 s
//! wall in release. Split into the analysis (every layer, `study::run`), the charts, the
//! HTML template, study.json + CSV, the PDF's Typst template and the whole PDF (Typst
//! layout + export), and the whole report written to disk (HTML only, and HTML + PDF).

use stickslip::input::{self, Source};
use stickslip::report::{self, charts, data, html, Format};
use stickslip::study::{self, StudyResult};

fn main() {
    divan::main();
}

fn result() -> StudyResult {
    let s = input::load(Source::Default, &[]).unwrap();
    study::run(&s, &mut |_| {}).unwrap()
}

#[divan::bench(sample_count = 10)]
fn analysis(bencher: divan::Bencher) {
    let s = input::load(Source::Default, &[]).unwrap();
    bencher.bench(|| study::run(divan::black_box(&s), &mut |_| {}).unwrap());
}

#[divan::bench(sample_count = 10)]
fn charts(bencher: divan::Bencher) {
    let r = result();
    bencher.bench(|| charts::all(divan::black_box(&r)).unwrap());
}

#[divan::bench(sample_count = 10)]
fn html_template(bencher: divan::Bencher) {
    let r = result();
    let c = charts::all(&r).unwrap();
    bencher.bench(|| html::render(divan::black_box(&r), &c).unwrap());
}

#[divan::bench(sample_count = 10)]
fn json_and_csv(bencher: divan::Bencher) {
    let r = result();
    bencher.bench(|| (data::json(divan::black_box(&r)).unwrap(), data::tables(&r)));
}

/// The PDF's Typst source from the template (minijinja), without typesetting.
#[cfg(feature = "pdf")]
#[divan::bench(sample_count = 10)]
fn pdf_template(bencher: divan::Bencher) {
    let r = result();
    bencher.bench(|| report::pdf::source(divan::black_box(&r)).unwrap());
}

/// The whole PDF: template, Typst layout of every page and PDF export (fonts subset and
/// embedded). The first call also parses the bundled fonts (once per process).
#[cfg(feature = "pdf")]
#[divan::bench(sample_count = 5, sample_size = 1)]
fn pdf_typeset(bencher: divan::Bencher) {
    let r = result();
    let c = charts::all(&r).unwrap();
    bencher.bench(|| report::pdf::render(divan::black_box(&r), &c).unwrap());
}

#[divan::bench(sample_count = 5)]
fn whole_html_report(bencher: divan::Bencher) {
    let s = input::load(Source::Default, &[]).unwrap();
    let out = std::env::temp_dir().join(format!("stickslip-bench-report-{}", std::process::id()));
    bencher.bench(|| {
        let r = study::run(&s, &mut |_| {}).unwrap();
        let rendered = report::render(&r, &[Format::Html]).unwrap();
        report::write_report(&out, &rendered.files).unwrap();
    });
    let _ = std::fs::remove_dir_all(&out);
}

/// What `stickslip report` does by default: analysis, HTML and PDF, written to disk (the
/// issue's target: 1.5 s wall in release).
#[cfg(feature = "pdf")]
#[divan::bench(sample_count = 5, sample_size = 1)]
fn whole_report_html_and_pdf(bencher: divan::Bencher) {
    let s = input::load(Source::Default, &[]).unwrap();
    let out =
        std::env::temp_dir().join(format!("stickslip-bench-report-pdf-{}", std::process::id()));
    bencher.bench(|| {
        let r = study::run(&s, &mut |_| {}).unwrap();
        let rendered = report::render(&r, &[Format::Html, Format::Pdf]).unwrap();
        report::write_report(&out, &rendered.files).unwrap();
    });
    let _ = std::fs::remove_dir_all(&out);
}
