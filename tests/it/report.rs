//! The report: one typed StudyResult written into one document and rendered to HTML, PDF,
//! study.json and CSV, written atomically, every name from the study escaped.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use crate::util::scratch;
use stickslip::input::{self, Source};
use stickslip::present::document::{Block, Callout, CalloutKind, Document, Inline, Section, Table};
use stickslip::present::units::{self, Quantity as Q};
use stickslip::present::{text, UnitSystem};
use stickslip::report::{self, Format};
use stickslip::results::validation::{Quantity as VQuantity, ThesisSource};
use stickslip::results::{self, KeyId, RotationPattern, StudyResult, Window};

fn result_with(overrides: &[&str]) -> StudyResult {
    let overrides: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    let loaded = input::load(Source::Thesis, &overrides).unwrap();
    results::run(&loaded, &mut |_| {}).unwrap()
}

fn html_in(result: &StudyResult, units: UnitSystem) -> String {
    let r = report::render(result, &[Format::Html], units).unwrap();
    let (_, bytes) = r
        .files
        .iter()
        .find(|(p, _)| p == Path::new("report.html"))
        .unwrap();
    String::from_utf8(bytes.clone()).unwrap()
}

fn html_of(result: &StudyResult) -> String {
    html_in(result, UnitSystem::Oilfield)
}

/// Every file under `dir` with its bytes.
fn snapshot(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    let mut out = BTreeMap::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else {
                out.insert(
                    p.strip_prefix(dir).unwrap().to_path_buf(),
                    std::fs::read(&p).unwrap(),
                );
            }
        }
    }
    out
}

const CHARTS: &[&str] = &[
    "tension",
    "normal",
    "torque",
    "heave",
    "xcrit-length",
    "windows-length",
    "rpm-length",
    "twist-length",
    "rpm-waves",
    "t1-waves",
    "drag-reduction",
    "vibration-response",
    "vibration-shape",
    "modes-length",
    "pdm-operating-point",
    "pdm-motor-torque",
    "pdm-motor-speed",
    "rpm-sweep-slips",
    "rpm-sweep-velocity",
    "weight-stability",
    "rank-probabilities",
    "table9",
    "operability-rpm",
    "surge-bhp",
    "envelope-speed",
    "envelope-heave",
    "speed-band",
    "sensitivity-tornado",
    "validation-xcrit",
];

/// The thesis base case's result (read from its file), computed once for the whole test
/// binary (`util::thesis_result`, shared with the assessment tests).
pub(crate) fn default_result() -> &'static StudyResult {
    crate::util::thesis_result()
}

/// The default study's page, rendered once.
fn default_html() -> &'static str {
    static HTML: std::sync::OnceLock<String> = std::sync::OnceLock::new();
    HTML.get_or_init(|| html_of(default_result()))
}

/// The default study's typed document (what every renderer draws), built once.
fn default_document() -> &'static Document {
    static DOC: std::sync::OnceLock<Document> = std::sync::OnceLock::new();
    DOC.get_or_init(|| document_of(default_result()))
}

fn document_of(result: &StudyResult) -> Document {
    match report::document(result, UnitSystem::Oilfield) {
        Ok((doc, _)) => doc,
        Err(e) => panic!("the report's document does not build: {e}"),
    }
}

/// The section `id` of `doc` (front, body or appendix, at any depth).
fn section<'a>(doc: &'a Document, id: &str) -> &'a Section {
    fn find<'a>(s: &'a Section, id: &str) -> Option<&'a Section> {
        if s.id == id {
            return Some(s);
        }
        s.subsections.iter().find_map(|x| find(x, id))
    }
    doc.front
        .iter()
        .chain(&doc.body)
        .chain(&doc.appendix)
        .find_map(|s| find(s, id))
        .unwrap_or_else(|| panic!("the document has no section {id}"))
}

/// The plain text of the section `id` of `doc` (`Document::plain_text` of it alone: its words
/// and numbers, cross-references as their labels, no markup).
fn section_text(doc: &Document, id: &str) -> String {
    let mut one = Document::new("", "");
    one.body.push(section(doc, id).clone());
    one.labels = doc.labels.clone();
    one.plain_text()
}

/// The table `id` of `doc`, wherever it stands (in a box, side by side, on screen only).
fn doc_table<'a>(doc: &'a Document, id: &str) -> &'a Table {
    fn in_blocks<'a>(blocks: &'a [Block], id: &str) -> Option<&'a Table> {
        blocks.iter().find_map(|b| match b {
            Block::Table(t) if t.id == id => Some(t),
            Block::Callout(c) => in_blocks(&c.blocks, id),
            Block::Columns(cols) => cols.iter().find_map(|c| in_blocks(c, id)),
            Block::Screen(inner) => in_blocks(inner, id),
            _ => None,
        })
    }
    fn in_section<'a>(s: &'a Section, id: &str) -> Option<&'a Table> {
        in_blocks(&s.blocks, id).or_else(|| s.subsections.iter().find_map(|x| in_section(x, id)))
    }
    doc.front
        .iter()
        .chain(&doc.body)
        .chain(&doc.appendix)
        .find_map(|s| in_section(s, id))
        .unwrap_or_else(|| panic!("the document has no table {id}"))
}

/// The chart ids of every figure of `doc`, in order.
fn doc_figures(doc: &Document) -> Vec<String> {
    fn walk(blocks: &[Block], out: &mut Vec<String>) {
        for b in blocks {
            match b {
                Block::Figure(f) => out.push(f.id.clone()),
                Block::Callout(c) => walk(&c.blocks, out),
                Block::Columns(cols) => cols.iter().for_each(|c| walk(c, out)),
                Block::Screen(inner) => walk(inner, out),
                _ => {}
            }
        }
    }
    fn sec(s: &Section, out: &mut Vec<String>) {
        walk(&s.blocks, out);
        s.subsections.iter().for_each(|x| sec(x, out));
    }
    let mut out = Vec::new();
    for s in doc.front.iter().chain(&doc.body).chain(&doc.appendix) {
        sec(s, &mut out);
    }
    out
}

/// The cells, as plain text, of the first row of the document's table `id` whose first cell
/// is `first`.
fn doc_row(doc: &Document, id: &str, first: &str) -> Vec<String> {
    doc_table(doc, id)
        .rows
        .iter()
        .map(|row| row.cells.iter().map(cell_text).collect::<Vec<_>>())
        .find(|cells| cells.first().is_some_and(|c| c == first))
        .unwrap_or_else(|| panic!("table {id} has no row {first:?}"))
}

/// The plain text of one cell of a document table.
fn cell_text(cell: &stickslip::present::document::Cell) -> String {
    let mut s = Section::new("cell", "");
    s.para(cell.content.clone());
    let mut one = Document::new("", "");
    one.body.push(s);
    one.plain_text()
}

/// The callout `id` among the blocks of `s` (its own, not its subsections').
fn callout<'a>(s: &'a Section, id: &str) -> &'a Callout {
    s.blocks
        .iter()
        .find_map(|b| match b {
            Block::Callout(c) if c.id == id => Some(c),
            _ => None,
        })
        .unwrap_or_else(|| panic!("section {} has no callout {id}", s.id))
}

/// The plain text of a callout's blocks.
fn callout_text(doc: &Document, c: &Callout) -> String {
    let mut s = Section::new("callout", "");
    s.blocks = c.blocks.clone();
    let mut one = Document::new("", "");
    one.body.push(s);
    one.labels = doc.labels.clone();
    one.plain_text()
}

/// The text of the page's element `open` … its closing tag `close`, tags removed.
fn element_text(html: &str, open: &str, close: &str) -> String {
    let start = html
        .find(open)
        .unwrap_or_else(|| panic!("no {open} on the page"));
    let end = start + html[start..].find(close).unwrap();
    strip_tags(&html[start..end])
}

fn strip_tags(s: &str) -> String {
    let mut out = String::new();
    let mut in_tag = false;
    for c in s.chars() {
        match c {
            '<' => {
                in_tag = true;
                out.push(' ');
            }
            '>' => in_tag = false,
            _ if !in_tag => out.push(c),
            _ => {}
        }
    }
    out.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// The cells of the first row of table `id` whose first cell is `first`, as text.
fn table_row(html: &str, id: &str, first: &str) -> Vec<String> {
    let start = html
        .find(&format!("<table id=\"{id}\""))
        .or_else(|| html.find(&format!("<table class=\"kv\" id=\"{id}\"")))
        .unwrap_or_else(|| panic!("no table {id}"));
    let end = start + html[start..].find("</table>").unwrap();
    for tr in html[start..end].split("<tr").skip(1) {
        // data cells, and the key cell of a key-value table (a row header)
        let cells: Vec<String> = tr
            .split("<t")
            .skip(1)
            .filter(|c| c.starts_with('d') || c.starts_with("h class"))
            .map(|c| strip_tags(&format!("<t{c}")))
            .collect();
        if cells.first().is_some_and(|c| c == first) {
            return cells;
        }
    }
    panic!("table {id} has no row {first:?}");
}

/// Hand calculation of the base case's minimum RPM (eq. 5.30): the thesis's twist at
/// 18,000 ft (appendix K: 55.8950 rad), x_crit = 1.842 m (eq. 5.17: 252,580 N / 137,070 N/m)
/// and A = 1.5 m give T1 = 2·asin(x/2A)/ω with ω = 2π/12 s, and RPM = (2/3)·θ/(2π)·60/T1.
fn hand_min_rpm() -> f64 {
    let x = 252_580.0 / 137_070.0;
    let t1 = 2.0 * (x / 3.0_f64).asin() / (std::f64::consts::TAU / 12.0);
    2.0 / 3.0 * 55.895 / std::f64::consts::TAU * 60.0 / t1
}

#[test]
fn the_default_report_has_every_section_chart_and_table() {
    let r = default_result();
    let html = default_html();
    for id in [
        "executive-summary",
        "answer",
        "summary",
        "inputs",
        "torque-drag",
        "axial",
        "vibration",
        "concepts",
        "pdm-tool",
        "pdm-sizing",
        "swivel-sub",
        "swivel-numbers",
        "rotating-irn",
        "irn-sequence",
        "dynamic-check",
        "rpm-sweep-section",
        "operability",
        "operability-table",
        "surge-swab",
        "surge-table",
        "scoring",
        "table11",
        "sensitivity",
        "sensitivity-table",
        "cost-benefit",
        "cost-benefit-table",
        "assumptions",
        "validation",
        "thesis-errors",
        "references",
        "table2",
        "length-sweep",
        "wave-sweep",
        "validation-table",
        "corrections",
        "key-numbers",
        "warnings",
    ] {
        assert!(html.contains(&format!("id=\"{id}\"")), "missing #{id}");
    }
    for id in CHARTS {
        assert!(
            html.contains(&format!("<figure id=\"fig-{id}\">\n<svg")),
            "missing chart {id}"
        );
    }
    assert_eq!(html.matches("<svg").count(), CHARTS.len());
    // Table 2, the surface (thesis: 904.1 kN, 22.4 kN·m): oilfield first, SI beside, within
    // the verification's ±0.5 %; 1 klbf = 4.4482216 kN
    let surface = table_row(html, "table2", "Surface");
    assert_eq!(surface[1], "0");
    let klbf: f64 = surface[2].parse().unwrap();
    let kn: f64 = surface[3].parse().unwrap();
    assert!((kn - 904.1).abs() <= 0.005 * 904.1, "{surface:?}");
    assert!((klbf - kn / 4.448_221_6).abs() < 0.06, "{surface:?}");
    let knm: f64 = surface[5].parse().unwrap();
    assert!((knm - 22.4).abs() <= 0.005 * 22.4 + 0.05, "{surface:?}");
    // the summary states the thesis's criterion's speed, the hand-calculated eq. 5.30, to
    // three significant figures (the typed document, which the HTML and the PDF both draw)
    let summary = section_text(default_document(), "executive-summary");
    let rpm = format!("{} rpm", units::sig3(hand_min_rpm()));
    assert_eq!(rpm, "141 rpm");
    assert!(summary.contains(&rpm), "{summary}");
    // axis labels carry the report's units (oilfield by default)
    for label in [
        "Measured depth [ft]",
        "Tension [klbf]",
        "Time [s]",
        "String length [ft]",
        "Minimum speed [rpm]",
    ] {
        assert!(html.contains(label), "axis label {label}");
    }
    let _ = r;
}

/// The executive summary opens the report, before the contents: the question, the answer
/// in a decision box, the numbers that carry it, in plain words; the decision is the typed
/// one of study.json, and each concept that fails is named with what fails. Checked on the
/// typed document (what HTML and PDF both draw) and on study.json, not on the page's words.
#[test]
fn the_executive_summary_answers_in_plain_words() {
    let r = default_result();
    let html = default_html();
    // the page's own order: the summary, then the contents, then the numbered body
    let summary = html.find("id=\"executive-summary\"").unwrap();
    let contents = html.find("id=\"contents\"").unwrap();
    let first_section = html.find("id=\"summary\"").unwrap();
    assert!(summary < contents && contents < first_section);
    let doc = default_document();
    assert_eq!(
        doc.front.iter().map(|s| s.id.as_str()).collect::<Vec<_>>(),
        ["executive-summary"],
        "the executive summary is the front matter, unnumbered"
    );
    let es = section(doc, "executive-summary");
    assert_eq!(es.number, "");
    let text = section_text(doc, "executive-summary");
    assert!(text.contains(text::QUESTION), "{text}");
    // the answer is a decision box, and the numbers that carry it a table of the summary
    let answer = callout(es, "answer");
    assert_eq!(answer.kind, CalloutKind::Decision);
    assert!(!callout_text(doc, answer).is_empty());
    assert!(
        es.blocks
            .iter()
            .any(|b| matches!(b, Block::KeyValue(kv) if kv.id == "carrying-numbers")),
        "no carrying-numbers table in the summary"
    );
    // no model jargon
    for jargon in [
        "x_crit",
        "≤",
        "T1",
        "T2",
        "eq. ",
        "mechanics.",
        "study.json key",
        "quasi-static",
    ] {
        assert!(!text.contains(jargon), "jargon {jargon:?} in: {text}");
    }
    // every concept that fails on the decision's basis is named with each check it fails
    for c in r.assessment.basis.concepts.iter().filter(|c| !c.feasible) {
        assert!(text.contains(&c.name), "{} not named: {text}", c.name);
        for k in c.checks.iter().filter(|k| !k.pass) {
            assert!(
                text.contains(text::check_label(k.kind)),
                "{}: {} not named: {text}",
                c.name,
                text::check_label(k.kind)
            );
        }
    }
    // the base case: Table 11 with equal weights ranks the swivel sub first (thesis
    // chapter 9). At eq. 5.30's speed the concept models find it short of its activation-time
    // budget, the PDM tool short of power and output speed, and the rotating IRN's kelly
    // bushing short of the make-up torque plus the string's (the thesis's review question:
    // 43.6 + 16.6 = 60.2 kft·lbf against its 40 kft·lbf rating). The operating envelope
    // decides instead: the simulator runs the swivel sub's stop and restore itself and finds
    // it slip-free within its speed, so it is the one concept worth a pilot, on the
    // condition of the break-even
    assert_eq!(r.summary.ranked_first.as_deref(), Some("Swivel sub"));
    assert!(r.summary.feasible.is_empty(), "{:?}", r.summary.feasible);
    assert_eq!(
        r.assessment.decision.feasible,
        vec!["Swivel sub".to_string()]
    );
    assert!(
        text.contains("Decision: the Swivel sub is worth a pilot if a stick-slip event"),
        "{text}"
    );
    assert!(
        text.contains("it is the only concept that passes every check"),
        "{text}"
    );
    let irn = r.concepts.concept("Rotating IRN").unwrap();
    let rkb = irn
        .checks
        .iter()
        .find(|k| k.kind == stickslip::concepts::CheckKind::RkbTorque)
        .unwrap();
    let kftlbf = 1_355.817_948;
    assert!(
        (rkb.requirement / kftlbf - 60.2).abs() < 0.6,
        "RKB torque need {} kft·lbf",
        rkb.requirement / kftlbf
    );
    assert!((rkb.capacity / kftlbf - 40.0).abs() < 0.05);
    assert!(!rkb.pass);
    let pdm = r.concepts.concept("PDM tool").unwrap();
    let pdm_fails: Vec<&str> = pdm.failed().map(|k| text::check_label(k.kind)).collect();
    assert!(
        pdm_fails.contains(&"power") && pdm_fails.contains(&"output speed"),
        "{pdm_fails:?}"
    );
}

#[test]
fn the_page_has_no_external_url() {
    let html = default_html();
    // the only URL is the SVG namespace name, which nothing fetches
    let cleaned = html.replace("xmlns=\"http://www.w3.org/2000/svg\"", "");
    for needle in [
        "http://",
        "https://",
        "src=",
        "<link",
        "@import",
        "url(",
        "//cdn",
        "<script src",
    ] {
        assert!(!cleaned.contains(needle), "found {needle:?}");
    }
}

/// Every table is numbered and captioned, figures and tables count up in document order,
/// every source cited is in the references list, and "no limit" is gone.
#[test]
fn tables_and_figures_are_numbered_and_the_references_complete() {
    let html = default_html();
    let tables = html.matches("<table").count();
    let captions = html.matches("<caption><strong>Table ").count();
    assert_eq!(tables, captions, "every table has a numbered caption");
    for (k, part) in html.split("<caption><strong>Table ").skip(1).enumerate() {
        assert!(
            part.starts_with(&format!("{}.</strong>", k + 1)),
            "table {}",
            k + 1
        );
    }
    for (k, part) in html
        .split("<figcaption><strong>Figure ")
        .skip(1)
        .enumerate()
    {
        assert!(
            part.starts_with(&format!("{}. ", k + 1)),
            "figure {}",
            k + 1
        );
    }
    assert!(!html.contains("no limit"));
    // the references list: every citation on the page has its entry, and every entry is cited
    let refs = element_text(html, "<ol class=\"references\">", "</ol>");
    for key in [
        "skrettingland2020",
        "johancsik1984",
        "dareing1968",
        "karnopp1985",
        "hasselmann1973",
        "navidrill2016",
        "nov12p160",
    ] {
        assert!(
            html.contains(&format!("href=\"#ref-{key}\"")),
            "{key} cited"
        );
        assert!(
            html.contains(&format!("<li id=\"ref-{key}\">")),
            "{key} listed"
        );
    }
    assert!(refs.contains("Johancsik") && refs.contains("SPE-11380"));
    // TOPSIS and AHP are not used by the default study: their sources are not listed
    assert!(!html.contains("id=\"ref-hwang1981\"") && !html.contains("id=\"ref-saaty1980\""));
    // the thesis's figures are named as the thesis's
    assert!(html.contains("thesis Fig. 5"));
    // the verification says what it is
    let verification = element_text(html, "id=\"validation\"", "</section>");
    assert!(verification.contains("Verification against the thesis"));
    assert!(verification.contains("not a validation against field data"));
    assert!(verification.contains("tolerance"));
    // the long tables are in the appendix, after the references
    let appendix = html.find("id=\"appendix\"").unwrap();
    for id in [
        "validation-table",
        "length-sweep",
        "wave-sweep",
        "rpm-sweep",
    ] {
        assert!(
            html.find(&format!("<table id=\"{id}\"")).unwrap() > appendix,
            "{id}"
        );
    }
    assert!(html.find("id=\"references\"").unwrap() < appendix);
}

#[test]
fn the_document_is_checked_and_numbered() {
    let r = default_result();
    let (doc, charts) = report::document(r, UnitSystem::Oilfield).unwrap();
    assert_eq!(charts.len(), CHARTS.len());
    assert_eq!(doc.body[0].number, "1");
    assert_eq!(doc.appendix[0].number, "A");
    let tables = doc.tables();
    for (k, (_, n)) in tables.iter().enumerate() {
        assert_eq!(*n, k + 1);
    }
    // every citation has its reference, every cross-reference a label
    for i in doc.inlines() {
        if let Inline::Ref(id) = i {
            assert!(doc.labels.contains_key(id), "{id}");
        }
    }
    fn count_figures(s: &Section) -> usize {
        s.blocks
            .iter()
            .filter(|b| matches!(b, Block::Figure(_)))
            .count()
            + s.subsections.iter().map(count_figures).sum::<usize>()
    }
    let figures: usize = doc.body.iter().map(count_figures).sum();
    assert_eq!(figures, CHARTS.len(), "every chart is placed once");
}

#[test]
fn study_json_round_trips_and_is_the_written_file() {
    let r = default_result();
    let json = report::data::json(r).unwrap();
    let back: StudyResult = serde_json::from_str(&json).unwrap();
    assert_eq!(&back, r, "study.json reads back into the same StudyResult");
    assert_eq!(report::data::json(&back).unwrap(), json);
    // and it renders the same page
    assert_eq!(html_of(&back), default_html());
    let rendered = report::render(r, &[Format::Html], UnitSystem::Oilfield).unwrap();
    let (_, bytes) = rendered
        .files
        .iter()
        .find(|(p, _)| p == Path::new("study.json"))
        .unwrap();
    assert_eq!(bytes, json.as_bytes());
    // the stable keys other tools read
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    for key in [
        "surface_torque_nm",
        "critical_displacement_m",
        "windows",
        "twist_rad",
    ] {
        assert!(v["mechanics"].get(key).is_some(), "mechanics.{key}");
    }
    let w = &v["mechanics"]["windows"];
    assert!(w["t1"]["duration_s"].is_number() && w["t1"]["min_rpm"].is_number());
    assert!(
        w["t2"]["duration_s"].is_null(),
        "T2 is unbounded at 18,000 ft"
    );
}

/// Every key the report names in its key-numbers table resolves in the written study.json
/// (a renamed field fails here), to the value the summary holds.
#[test]
fn every_key_the_report_names_resolves_in_study_json() {
    let root = scratch("keys");
    let out = root.join("r");
    let r = default_result();
    let rendered = report::render(r, &[Format::Html], UnitSystem::Oilfield).unwrap();
    report::write_report(&out, &rendered.files).unwrap();
    let json: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("study.json")).unwrap()).unwrap();
    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    let start = html.find("<table id=\"key-numbers\"").unwrap();
    let table = &html[start..start + html[start..].find("</table>").unwrap()];
    let named: Vec<&str> = table
        .split("<code>")
        .skip(1)
        .filter_map(|c| c.split("</code>").next())
        .collect();
    assert_eq!(named.len(), KeyId::ALL.len());
    for (key, id) in named.iter().zip(KeyId::ALL) {
        assert_eq!(*key, id.path());
        let mut v = &json;
        for part in key.split('.') {
            v = v
                .get(part)
                .unwrap_or_else(|| panic!("{key}: no {part:?} in study.json"));
        }
        let summary = r.summary.key_numbers.iter().find(|k| k.id == id).unwrap();
        match summary.value {
            Some(x) => assert_eq!(v.as_f64(), Some(x), "{key}"),
            None => assert!(v.is_null(), "{key}"),
        }
    }
}

#[test]
fn names_from_the_study_render_as_text() {
    let r = result_with(&["name=\"<script>alert(1)</script>\""]);
    let html = html_of(&r);
    assert!(!html.contains("<script>alert(1)</script>"));
    // the only scripts: the embedded scoring JSON and the inline slider script, no src
    assert_eq!(html.matches("<script").count(), 2);
    assert!(html.contains("<script type=\"application/json\" id=\"scoring-data\">"));
    assert!(
        html.contains("<h1>&lt;script&gt;alert(1)&lt;/script&gt; — "),
        "escaped title"
    );
    // the JSON keeps the name as given (the PDF: names_with_markup_render_as_text_in_the_pdf)
    assert_eq!(r.inputs.name, "<script>alert(1)</script>");
}

/// `--units metric` reaches every number: kN, kN·m, bar, l/min, m in the tables and axes.
#[test]
fn the_unit_system_reaches_the_report() {
    let r = default_result();
    let metric = html_in(r, UnitSystem::Metric);
    for label in ["Measured depth [m]", "Tension [kN]", "Torque [kN·m]"] {
        assert!(metric.contains(label), "metric axis {label}");
    }
    // Table 2 in kN first (thesis: 904.1 kN at the surface), klbf beside
    let surface = table_row(&metric, "table2", "Surface");
    let kn: f64 = surface[2].parse().unwrap();
    assert!((kn - 904.1).abs() <= 0.005 * 904.1, "{surface:?}");
    // the PDM sizing's standpipe pressure in bar, the flows in l/min
    let sizing = table_row(
        &metric,
        "pdm-sizing",
        "Standpipe pressure (tool and circulating system)",
    );
    assert!(
        sizing[0].ends_with(" bar") || sizing.last().unwrap().ends_with(" bar"),
        "{sizing:?}"
    );
    let flow = table_row(&metric, "pdm-sizing", "Flow per motor");
    assert!(flow.last().unwrap().ends_with(" l/min"), "{flow:?}");
    assert!(metric.contains("units: metric"));
    let si = html_in(r, UnitSystem::Si);
    assert!(si.contains("units: SI"));
    let sizing = table_row(
        &si,
        "pdm-sizing",
        "Standpipe pressure (tool and circulating system)",
    );
    assert!(sizing.last().unwrap().ends_with(" MPa"), "{sizing:?}");
}

#[test]
fn csv_tables_hold_the_numbers_the_page_shows() {
    let r = default_result();
    let tables: BTreeMap<String, String> = report::data::tables(r).into_iter().collect();
    for name in [
        "key_numbers.csv",
        "table2_key_points.csv",
        "profile.csv",
        "length_sweep.csv",
        "wave_sweeps.csv",
        "heave.csv",
        "heave_windows.csv",
        "drag_reduction.csv",
        "validation.csv",
    ] {
        assert!(tables.contains_key(name), "{name}");
    }
    let t2 = &tables["table2_key_points.csv"];
    let surface: Vec<&str> = t2.lines().nth(1).unwrap().split(',').collect();
    assert_eq!(surface[0], "Surface");
    let tension: f64 = surface[2].parse().unwrap();
    assert_eq!(tension, r.mechanics.key_points[0].tension_n);
    // Table 2: 904.1 kN at the surface, ±0.5 %
    assert!((tension / 1e3 - 904.1).abs() < 0.005 * 904.1);
    // one line per sweep length plus the header; 9 lengths × 4 waves in the default study
    assert_eq!(
        tables["length_sweep.csv"].lines().count(),
        1 + r.length_sweep.len()
    );
    assert_eq!(tables["wave_sweeps.csv"].lines().count(), 1 + 9 * 4);
    // an unbounded T2 is an empty cell, not a number
    let row_18k = tables["length_sweep.csv"]
        .lines()
        .find(|l| l.contains(",18000,"))
        .unwrap();
    let cells: Vec<&str> = row_18k.split(',').collect();
    assert_eq!(cells[9], "", "t2_s at 18,000 ft");
}

#[test]
fn the_heave_windows_sit_on_the_curve() {
    // Section 5.2.2: T1 spans -x/2 .. +x/2 across mean sea level; the rig moves x_crit in it.
    let r = result_with(&["well.total_depth=\"13000 ft\""]);
    let x = r.mechanics.critical_displacement_m;
    let t1 = r
        .heave
        .windows
        .iter()
        .find(|w| w.window == Window::T1)
        .unwrap();
    assert!(
        (t1.end_m - t1.start_m - x).abs() < 1e-9,
        "T1 moves the rig x_crit"
    );
    assert!((t1.start_m + x / 2.0).abs() < 1e-9);
    // T2 starts x_crit below the crest and ends 2·x_crit below it, on the way down
    let t2 = r
        .heave
        .windows
        .iter()
        .find(|w| w.window == Window::T2)
        .unwrap();
    let a = r.heave.amplitude_m;
    assert!((t2.start_m - (a - x)).abs() < 1e-9);
    assert!((t2.end_m - (a - 2.0 * x)).abs() < 1e-9);
    assert!((t2.end_s - t2.start_s - r.mechanics.windows.t2.duration_s.unwrap()).abs() < 1e-12);
}

#[test]
fn verification_reproduces_the_thesis_tables() {
    let r = default_result();
    let v = &r.validation;
    let failing: Vec<String> = v
        .rows
        .iter()
        .filter(|row| !row.agrees && row.source != ThesisSource::AppendixK)
        .map(|row| {
            format!(
                "{:?} {:?} {:?}: thesis {:?}, ours {:?}",
                row.source, row.quantity, row.length_ft, row.thesis, row.ours
            )
        })
        .collect();
    assert!(failing.is_empty(), "{failing:#?}");
    // Table 5: 9 lengths × 3; eqs. 5.31–5.33: 7 numbers; Fig. 5: 1
    let count = |s: ThesisSource| v.rows.iter().filter(|r| r.source == s).count();
    assert_eq!(count(ThesisSource::Table5), 27);
    assert_eq!(count(ThesisSource::Eqs5_31To5_33), 7);
    assert_eq!(v.total, 66);
    let fig5 = v
        .rows
        .iter()
        .find(|r| r.source == ThesisSource::Fig5)
        .unwrap();
    assert!(
        (fig5.ours.unwrap() - 35.0).abs() <= 1.0,
        "35 % at 100 rpm, ±1 point"
    );
    // appendix K twist: within 0.2 % of the thesis (its ROC of 860 m vs our 2 deg/30 m build
    // is part of the difference); the rows say honestly where it exceeds 0.1 %
    for row in v
        .rows
        .iter()
        .filter(|r| r.source == ThesisSource::AppendixK)
    {
        assert!(
            row.difference_percent.unwrap().abs() < 0.2,
            "{:?}: {:?}",
            row.length_ft,
            row.difference_percent
        );
        assert_eq!(row.agrees, row.difference_percent.unwrap().abs() <= 0.1);
    }
    assert_eq!(v.agreeing, v.rows.iter().filter(|r| r.agrees).count());
    // Table 5's x_crit at 18,000 ft is eq. 5.17's 1.84 m
    let x18 = v
        .rows
        .iter()
        .find(|r| {
            r.source == ThesisSource::Table5
                && r.quantity == VQuantity::CriticalDisplacement
                && r.length_ft == Some(18000.0)
        })
        .unwrap();
    assert_eq!(x18.thesis, Some(1.84));
    // the corrections name the thesis errors
    let topics: Vec<&str> = text::corrections(&v.corrections, UnitSystem::Oilfield)
        .iter()
        .map(|c| c.topic)
        .collect();
    for topic in [
        "Grid-search windows",
        "False RPM maximum near 10,000 ft",
        "Damped-response dip",
        "Parenthesis in b1",
        "Hz that are per-minute counts",
        "Rig inertia",
        "Compression when lowering",
    ] {
        assert!(topics.contains(&topic), "{topic}");
    }
    // the page lists every row in the appendix table, one per row
    let html = default_html();
    let start = html.find("<table id=\"validation-table\"").unwrap();
    let table = &html[start..start + html[start..].find("</table>").unwrap()];
    assert_eq!(table.matches("<tr").count(), 1 + v.total);
}

#[test]
fn a_failed_write_leaves_the_previous_report_byte_identical() {
    let root = scratch("atomic");
    let out = root.join("thesis-base");
    let r = default_result();
    let rendered = report::render(r, &[Format::Html], UnitSystem::Oilfield).unwrap();
    report::write_report(&out, &rendered.files).unwrap();
    let before = snapshot(&out);
    assert!(
        before.contains_key(Path::new("report.html"))
            && before.contains_key(Path::new("tables/profile.csv"))
    );
    // a file list that fails midway: `a` is written as a file, then `a/b` needs it as a directory
    let bad = vec![
        (PathBuf::from("study.json"), b"{}".to_vec()),
        (PathBuf::from("a"), b"x".to_vec()),
        (PathBuf::from("a/b"), b"y".to_vec()),
    ];
    assert!(report::write_report(&out, &bad).is_err());
    assert_eq!(snapshot(&out), before);
    // nothing half-written left beside it
    let leftovers: Vec<_> = std::fs::read_dir(&root)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(leftovers, vec![std::ffi::OsString::from("thesis-base")]);
    // a second good run replaces it
    let r2 = result_with(&["heave.height=\"4 m\""]);
    report::write_report(
        &out,
        &report::render(&r2, &[Format::Html], UnitSystem::Oilfield)
            .unwrap()
            .files,
    )
    .unwrap();
    assert_ne!(snapshot(&out), before);
}

#[test]
fn the_output_path_must_be_a_report_directory() {
    let root = scratch("outpath");
    let file = root.join("plain-file");
    std::fs::write(&file, "keep me").unwrap();
    let files = vec![(PathBuf::from("study.json"), b"{}".to_vec())];
    let err = report::write_report(&file, &files).unwrap_err();
    assert!(err.to_string().contains("not a directory"), "{err}");
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "keep me");
    // a non-empty directory that is not a report is refused, untouched
    let other = root.join("notes");
    std::fs::create_dir(&other).unwrap();
    std::fs::write(other.join("todo.txt"), "mine").unwrap();
    let err = report::write_report(&other, &files).unwrap_err();
    assert!(
        err.to_string().contains("holds no stickslip report"),
        "{err}"
    );
    assert_eq!(
        std::fs::read_to_string(other.join("todo.txt")).unwrap(),
        "mine"
    );
    // a missing path is created, parents too
    let deep = root.join("a/b/c");
    report::write_report(&deep, &files).unwrap();
    assert_eq!(std::fs::read(deep.join("study.json")).unwrap(), b"{}");
}

/// A folder that cannot be written is the user's problem (exit 1), named with the reason.
#[cfg(target_os = "linux")]
#[test]
fn an_unwritable_output_folder_is_a_user_error_naming_it() {
    let files = vec![(PathBuf::from("study.json"), b"{}".to_vec())];
    // procfs accepts no new directories, not even for root
    match report::write_report(Path::new("/proc/nope"), &files) {
        Err(report::ReportError::User(m)) => {
            assert!(
                m.contains("/proc/nope") && m.contains("folder /proc"),
                "{m}"
            );
        }
        other => panic!("expected a user error, got {other:?}"),
    }
    let root = scratch("cli-unwritable");
    let out = stickslip(
        &["report", "--format", "html", "--out", "/proc/nope"],
        &root,
    );
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("/proc/nope")
            && stderr.contains("folder /proc")
            && !stderr.contains("internal"),
        "{stderr}"
    );
}

// ---- the command line ----

/// Run the binary with an empty PATH: the report needs no other program, the PDF included.
fn stickslip(args: &[&str], cwd: &Path) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_stickslip"))
        .args(args)
        .current_dir(cwd)
        .env("PATH", "")
        .output()
        .unwrap()
}

#[test]
fn cli_report_writes_the_default_report_quietly_when_piped() {
    let root = scratch("cli");
    let out = stickslip(&["report"], &root);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // the embedded default study goes to reports/default
    let dir = root.join("reports/default");
    assert_eq!(
        String::from_utf8_lossy(&out.stdout).trim(),
        "reports/default"
    );
    // the default formats are html and pdf
    for f in [
        "report.html",
        "report.pdf",
        "study.json",
        "tables/table2_key_points.csv",
        "tables/length_sweep.csv",
    ] {
        assert!(dir.join(f).is_file(), "{f}");
    }
    assert!(std::fs::read(dir.join("report.pdf"))
        .unwrap()
        .starts_with(b"%PDF-"));
    // no progress bar on a pipe: stderr has the one summary line, with the PDF's time
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(
        stderr.starts_with("wrote reports/default (report.pdf, report.html, study.json, tables/)")
            && stderr.contains(" ms, pdf "),
        "{stderr}"
    );
    assert!(
        !stderr.contains('\r') && !stderr.contains('\u{1b}'),
        "no terminal control codes on a pipe"
    );
    // --quiet: nothing on stderr; --units metric reaches the page
    let out = stickslip(
        &[
            "report", "--quiet", "--out", "q", "--format", "html", "--units", "metric",
        ],
        &root,
    );
    assert_eq!(out.status.code(), Some(0));
    assert!(
        out.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let page = std::fs::read_to_string(root.join("q/report.html")).unwrap();
    assert!(page.contains("Tension [kN]") && page.contains("units: metric"));
    // study.json is what `stickslip mechanics --json` prints, under "mechanics"
    let report: serde_json::Value =
        serde_json::from_slice(&std::fs::read(root.join("q/study.json")).unwrap()).unwrap();
    let mech = stickslip(&["mechanics", "--json"], &root);
    let mech: serde_json::Value = serde_json::from_slice(&mech.stdout).unwrap();
    assert_eq!(report["mechanics"], mech);
}

#[test]
fn cli_a_study_that_fails_midway_leaves_the_previous_report_byte_identical() {
    let root = scratch("cli-atomic");
    let ok = stickslip(
        &["report", "--quiet", "--out", "r", "--format", "html"],
        &root,
    );
    assert_eq!(ok.status.code(), Some(0));
    let before = snapshot(&root.join("r"));
    // loads and analyses at 18,000 ft, then the default 8,000 ft sweep length ends inside
    // the build (kick-off 2000 m + 1200 m of build): the length sweep fails
    let out = stickslip(
        &[
            "report",
            "--out",
            "r",
            "--set",
            "sweeps.lengths=[]",
            "--set",
            "well.kick_off=\"2000 m\"",
        ],
        &root,
    );
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("length sweep") && stderr.contains("2438.4 m"),
        "{stderr}"
    );
    assert_eq!(snapshot(&root.join("r")), before);
    let entries: Vec<_> = std::fs::read_dir(&root)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(
        entries,
        vec![std::ffi::OsString::from("r")],
        "no temporary directory left"
    );
}

#[test]
fn cli_bad_input_writes_nothing_and_exits_1() {
    let root = scratch("cli-bad");
    // a field out of range: the loader's message names field, value and range
    let out = stickslip(&["report", "--out", "x", "--set", "friction=2"], &root);
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("--set friction=2") && stderr.contains("[0, 1.5)"),
        "{stderr}"
    );
    assert!(!root.join("x").exists());
    // an output path that is a file
    std::fs::write(root.join("file"), "keep").unwrap();
    let out = stickslip(&["report", "--out", "file"], &root);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("not a directory"));
    assert_eq!(std::fs::read_to_string(root.join("file")).unwrap(), "keep");
    // an unknown format
    let out = stickslip(&["report", "--format", "docx"], &root);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("possible values: html, pdf"));
    // a missing study file
    let out = stickslip(&["report", "no-such.ron"], &root);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("no-such.ron"));
    assert!(!root.join("reports").exists());
}

/// A value outside its plausible range opens the report with a warnings box that quotes it
/// (friction 0.6: Johancsik et al. 1984 give 0.25–0.40 in open hole; the envelope's plausible
/// range ends at 0.5); the default study's box has the lowering-compression finding only.
#[test]
fn warnings_open_the_report() {
    let r = result_with(&["friction=0.6"]);
    assert!(!r.inputs.warnings.is_empty());
    let html = html_of(&r);
    let top = html.find("id=\"warnings\"").unwrap();
    assert!(top < html.find("id=\"executive-summary\"").unwrap());
    let box_text = element_text(&html, "id=\"warnings\"", "</div>");
    let first_line = r.inputs.warnings[0].to_string();
    let first_line = first_line.lines().next().unwrap();
    assert!(
        box_text.contains(&strip_tags(&stickslip::report::html::esc(first_line)))
            || box_text.contains(first_line),
        "{box_text}"
    );
    assert!(box_text.contains("friction"), "{box_text}");
    // the default study: no input warning, but lowering compresses its string (Table 1's
    // 80 deg sail with μ = 0.18: cos 80° = 0.174 < 0.18·sin 80° = 0.177)
    let d = default_result();
    assert!(d.inputs.warnings.is_empty());
    let box_text = element_text(default_html(), "id=\"warnings\"", "</div>");
    assert!(box_text.contains("compression"), "{box_text}");
}

// ---- the PDF (Typst) ----

#[cfg(feature = "pdf")]
fn pdf_of(result: &StudyResult) -> Vec<u8> {
    let r = report::render(result, &[Format::Pdf], UnitSystem::Oilfield).unwrap();
    let (_, bytes) = r
        .files
        .into_iter()
        .find(|(p, _)| p == Path::new("report.pdf"))
        .unwrap();
    bytes
}

#[cfg(feature = "pdf")]
/// A ToUnicode CMap's `bfchar` and `bfrange` entries: glyph code -> text (lopdf's own
/// parser rejects the CMaps krilla writes).
fn to_unicode(cmap: &str) -> BTreeMap<u32, String> {
    let hex = |t: &str| u32::from_str_radix(t, 16).unwrap_or(0);
    let utf16 = |t: &str| {
        let units: Vec<u16> = (0..t.len() / 4)
            .map(|i| u16::from_str_radix(&t[4 * i..4 * i + 4], 16).unwrap_or(0))
            .collect();
        String::from_utf16_lossy(&units)
    };
    let tokens: Vec<&str> = cmap
        .split(|c: char| c.is_whitespace() || c == '<' || c == '>' || c == '[' || c == ']')
        .filter(|t| !t.is_empty())
        .collect();
    let mut map = BTreeMap::new();
    let mut i = 0;
    while i < tokens.len() {
        match tokens[i] {
            "beginbfchar" => {
                i += 1;
                while i + 1 < tokens.len() && tokens[i] != "endbfchar" {
                    map.insert(hex(tokens[i]), utf16(tokens[i + 1]));
                    i += 2;
                }
            }
            "beginbfrange" => {
                i += 1;
                while i + 2 < tokens.len() && tokens[i] != "endbfrange" {
                    let (lo, hi, first) = (hex(tokens[i]), hex(tokens[i + 1]), tokens[i + 2]);
                    let mut units: Vec<u16> = (0..first.len() / 4)
                        .map(|k| u16::from_str_radix(&first[4 * k..4 * k + 4], 16).unwrap_or(0))
                        .collect();
                    for code in lo..=hi {
                        map.insert(code, String::from_utf16_lossy(&units));
                        if let Some(last) = units.last_mut() {
                            *last += 1;
                        }
                    }
                    i += 3;
                }
            }
            _ => i += 1,
        }
    }
    map
}

#[cfg(feature = "pdf")]
/// The text of every page of `pdf`, in page order: the shown strings of each page's
/// content decoded through their fonts' ToUnicode CMaps (2-byte Identity-H codes).
pub(crate) fn pdf_pages(pdf: &[u8]) -> (lopdf::Document, Vec<String>) {
    use lopdf::Object;
    let doc = lopdf::Document::load_mem(pdf).expect("the PDF parses");
    let mut pages = Vec::new();
    for (_, id) in doc.get_pages() {
        let mut maps = BTreeMap::new();
        for (name, font) in doc.get_page_fonts(id).unwrap() {
            if let Ok(Object::Reference(r)) = font.get(b"ToUnicode") {
                let stream = doc.get_object(*r).unwrap().as_stream().unwrap();
                let bytes = stream
                    .decompressed_content()
                    .unwrap_or_else(|_| stream.content.clone());
                maps.insert(name, to_unicode(&String::from_utf8_lossy(&bytes)));
            }
        }
        let content = lopdf::content::Content::decode(&doc.get_page_content(id).unwrap()).unwrap();
        let mut text = String::new();
        let mut font: Vec<u8> = Vec::new();
        let show = |bytes: &[u8], font: &[u8], text: &mut String| {
            let Some(map) = maps.get(font) else { return };
            for pair in bytes.chunks(2) {
                let code = pair.iter().fold(0u32, |a, b| (a << 8) | u32::from(*b));
                text.push_str(map.get(&code).map(String::as_str).unwrap_or(""));
            }
        };
        for op in content.operations {
            match (op.operator.as_str(), op.operands.as_slice()) {
                ("Tf", [Object::Name(n), ..]) => font = n.clone(),
                ("Tj", [Object::String(b, _)]) => show(b, &font, &mut text),
                ("TJ", [Object::Array(items)]) => {
                    for item in items {
                        match item {
                            Object::String(b, _) => show(b, &font, &mut text),
                            Object::Integer(n) if *n < -200 => text.push(' '),
                            Object::Real(n) if *n < -200.0 => text.push(' '),
                            _ => {}
                        }
                    }
                }
                ("BT" | "Td" | "TD" | "T*" | "Tm", _) => text.push(' '),
                ("ET", _) => text.push('\n'),
                _ => {}
            }
        }
        pages.push(text);
    }
    (doc, pages)
}

#[cfg(feature = "pdf")]
/// Text without any whitespace, so that line breaks of the layout do not matter.
pub(crate) fn squeezed(text: &str) -> String {
    text.chars().filter(|c| !c.is_whitespace()).collect()
}

#[cfg(feature = "pdf")]
pub(crate) fn number(object: &lopdf::Object) -> f64 {
    match object {
        lopdf::Object::Integer(i) => *i as f64,
        lopdf::Object::Real(r) => *r as f64,
        other => panic!("not a number: {other:?}"),
    }
}

#[cfg(feature = "pdf")]
#[test]
fn the_pdf_is_a4_with_numbered_pages_contents_equations_and_embedded_fonts() {
    let r = default_result();
    let pdf = pdf_of(r);
    assert!(pdf.starts_with(b"%PDF-"));
    let (doc, pages) = pdf_pages(&pdf);
    let count = pages.len();
    assert!((15..=60).contains(&count), "{count} pages");
    // A4 is 210 x 297 mm = 595.28 x 841.89 pt, on every page
    for (n, id) in doc.get_pages() {
        let page = doc.get_dictionary(id).unwrap();
        let media = page.get(b"MediaBox").unwrap().as_array().unwrap();
        let size: Vec<f64> = media.iter().map(number).collect();
        assert!(
            (size[2] - size[0] - 595.28).abs() < 1.0 && (size[3] - size[1] - 841.89).abs() < 1.0,
            "page {n}: MediaBox {size:?}"
        );
    }
    // "page N of M" on every page, M the page count
    for (i, text) in pages.iter().enumerate() {
        assert!(
            squeezed(text).contains(&format!("page{}of{count}", i + 1)),
            "footer of page {}: {text}",
            i + 1
        );
    }
    // page 1: the title and the executive summary, the question and the answer; the
    // contents follow the summary (on the page after it ends)
    let first = squeezed(&pages[0]);
    assert!(first.contains("Executivesummary"), "{first}");
    assert!(first.contains(&squeezed(text::QUESTION)), "{first}");
    assert!(first.contains("Decision:"), "{first}");
    assert!(!first.contains("Contents"), "{first}");
    let contents_page = pages
        .iter()
        .position(|p| squeezed(p).contains("Contents"))
        .unwrap_or_else(|| panic!("no contents page"));
    assert!(
        contents_page <= 2,
        "the contents on page {}",
        contents_page + 1
    );
    let all = pages.join("\n");
    let flat = squeezed(&all);
    // Table 2's surface row as the page's table shows it (oilfield first, SI beside)
    let p = &r.mechanics.key_points[0];
    let row = format!(
        "Surface0{}{}{}{}",
        units::number(p.tension_n, Q::Force, UnitSystem::Oilfield),
        units::number(p.tension_n, Q::Force, UnitSystem::Si),
        units::number(p.torque_nm, Q::Torque, UnitSystem::Oilfield),
        units::number(p.torque_nm, Q::Torque, UnitSystem::Si),
    );
    assert!(flat.contains(&row), "Table 2's surface row {row}");
    // the contents (page 2) list the sections with the page each starts on: the entries'
    // page numbers grow, and each section's heading is on exactly that page
    let contents = squeezed(&pages[contents_page]);
    assert!(contents.contains("Contents"), "{contents}");
    let sections = [
        "1Theoperatingenvelope",
        "2Keyresults",
        "3Inputs",
        "4Torque&drag",
        "5Axialstick-slip",
        "6Torsionalvibration",
        "7Concepts",
        "8Operability",
        "9Surgeandswab",
        "10Scoring",
        "11Whattheanswerdependson",
        "12Verificationagainstthethesis",
        "13Whatthethesisgotwrong",
        "References",
        "AVerificationrows",
    ];
    let mut previous = 0;
    for name in sections {
        let at = contents
            .find(name)
            .unwrap_or_else(|| panic!("{name} in the contents: {contents}"));
        // the entry is followed by the rest of its title, dot leaders and its page number
        let after = &contents[at + name.len()..];
        let after = after.trim_start_matches(|c: char| !c.is_ascii_digit() && c != '.');
        let after = after.trim_start_matches(['.', ' ', '\u{2060}']);
        let digits: String = after.chars().take_while(|c| c.is_ascii_digit()).collect();
        // the page number may run into the next entry's section number: take the longest
        // prefix that is a page not before the previous one
        let page = (1..=digits.len())
            .rev()
            .filter_map(|n| digits[..n].parse::<usize>().ok())
            .find(|p| *p >= previous && *p <= count && squeezed(&pages[p - 1]).contains(name))
            .unwrap_or_else(|| panic!("page number of {name}: {after:.40}"));
        assert!(page >= previous, "{name} on page {page}");
        previous = page;
    }
    // equations typeset in Typst math: eq. 5.17's fraction is laid out from math glyphs
    // (italic x, the summation sign), not written as plain text
    let around = pages
        .iter()
        .map(String::as_str)
        .map(squeezed)
        .find(|p| p.contains("(eq.5.17)") && p.contains("(eq.5.21)"))
        .expect("eq. 5.17 is numbered");
    assert!(around.contains('\u{1D465}'), "math italic x: {around}"); // 𝑥
    assert!(around.contains('∑'), "{around}");
    // every font is embedded: each font descriptor carries its font program
    let mut descriptors = 0;
    for object in doc.objects.values() {
        let Ok(dict) = object.as_dict() else { continue };
        if dict.get(b"Type").and_then(|t| t.as_name()).ok() == Some(b"FontDescriptor") {
            descriptors += 1;
            assert!(
                [&b"FontFile"[..], b"FontFile2", b"FontFile3"]
                    .iter()
                    .any(|k| dict.has(k)),
                "font not embedded: {dict:?}"
            );
        }
        if dict.get(b"Type").and_then(|t| t.as_name()).ok() == Some(b"Font") {
            let subtype = dict.get(b"Subtype").and_then(|t| t.as_name()).unwrap();
            assert!(
                subtype == b"Type0" || subtype == b"Type3" || dict.has(b"FontDescriptor"),
                "a font without a descriptor: {dict:?}"
            );
        }
    }
    assert!(
        descriptors >= 3,
        "text, math and chart fonts: {descriptors}"
    );
    // the page's interactive parts are not in the PDF
    assert!(!flat.contains("(live)") && !flat.contains("Moveaweight"));
}

#[cfg(feature = "pdf")]
/// The study's name and a criterion's name, full of HTML and Typst markup, come out of
/// the PDF as the same characters.
#[test]
fn names_with_markup_render_as_text_in_the_pdf() {
    let root = scratch("pdf-names");
    let evil =
        r"<script>alert(1)</script> #set page(width: 1cm) $x^2$ *b* _i_ @fig <l> `r` \ [a] = // c";
    let criterion = "Cost #pagebreak() $y$ = // z";
    let criteria = input::EMBEDDED_FILES
        .iter()
        .find(|(name, _)| name.ends_with("criteria.ron"))
        .map(|(_, text)| text.to_string())
        .unwrap()
        .replacen("name: \"Cost\"", &format!("name: \"{criterion}\""), 1);
    std::fs::write(root.join("criteria.ron"), criteria).unwrap();
    let ron_string = |s: &str| s.replace('\\', "\\\\").replace('"', "\\\"");
    let r = result_with(&[
        &format!("name=\"{}\"", ron_string(evil)),
        &format!(
            "scoring=(criteria: \"{}\")",
            ron_string(&root.join("criteria.ron").display().to_string())
        ),
    ]);
    assert_eq!(r.inputs.name, evil);
    let (doc, pages) = pdf_pages(&pdf_of(&r));
    let flat = squeezed(&pages.join(""));
    assert!(flat.contains(&squeezed(evil)), "the study name as text");
    assert!(
        flat.contains(&squeezed(criterion)),
        "the criterion name as text"
    );
    // the markup did not act: `#set page(width: 1cm)` left every page A4
    for (_, id) in doc.get_pages() {
        let media = doc.get_dictionary(id).unwrap().get(b"MediaBox").unwrap();
        assert!((number(&media.as_array().unwrap()[2]) - 595.28).abs() < 1.0);
    }
}

#[cfg(feature = "pdf")]
/// A Typst error is an internal error naming the message and the generated line.
#[test]
fn a_typst_error_is_an_internal_error_with_its_line() {
    let source = report::pdf::Source {
        markup: "= Title\nfine\n#no-such-function(1)\n".into(),
        values: vec![],
    };
    match report::pdf::typeset(&source, "t", Default::default()) {
        Err(report::ReportError::Internal(m)) => {
            assert!(m.contains("unknown variable: no-such-function"), "{m}");
            assert!(m.contains("line 3"), "{m}");
        }
        other => panic!(
            "expected an internal error, got {:?}",
            other.map(|b| b.len())
        ),
    }
}

#[test]
fn the_scoring_section_is_what_stickslip_score_prints() {
    let root = scratch("score");
    let out = stickslip(
        &["report", "--quiet", "--out", "s", "--format", "html"],
        &root,
    );
    assert_eq!(out.status.code(), Some(0));
    let report: serde_json::Value =
        serde_json::from_slice(&std::fs::read(root.join("s/study.json")).unwrap()).unwrap();
    let score = stickslip(&["score", "--json"], &root);
    let score: serde_json::Value = serde_json::from_slice(&score.stdout).unwrap();
    for key in [
        "method",
        "concepts",
        "criteria",
        "scores",
        "ranking",
        "ranks",
        "stability",
        "rank_probabilities",
    ] {
        assert_eq!(
            report["scoring"][key], score[key],
            "{key}: same criteria, weights, method and Monte-Carlo seed"
        );
    }
    let concepts = stickslip(&["concepts", "--json"], &root);
    let concepts: serde_json::Value = serde_json::from_slice(&concepts.stdout).unwrap();
    assert_eq!(report["concepts"], concepts);
    // the default criteria are the thesis's: the table says it reproduces Table 11, and no
    // score is derived, so there is no derived-score note
    let html = std::fs::read_to_string(root.join("s/report.html")).unwrap();
    assert!(html.contains("The thesis&#39;s Table 11 reproduced"));
    assert!(!html.contains("Scores marked * are derived"));
    // Table 11's totals with equal weights (thesis: 84, 90, 83)
    let totals = table_row(&html, "table11", "Total (as thesis Table 11 sums it)");
    assert_eq!(&totals[totals.len() - 3..], ["84.0", "90.0", "83.0"]);
}

#[test]
fn cli_weight_reaches_the_scoring_section() {
    let root = scratch("weight");
    // weight stability (stickslip score): Consequence of Failure above 2.4 hands the lead
    // to the rotating IRN
    let out = stickslip(
        &[
            "report",
            "--quiet",
            "--out",
            "w",
            "--format",
            "html",
            "--weight",
            "consequence of failure=3",
        ],
        &root,
    );
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let report: serde_json::Value =
        serde_json::from_slice(&std::fs::read(root.join("w/study.json")).unwrap()).unwrap();
    assert_eq!(report["scoring"]["recommendation"], "Rotating IRN");
    assert_eq!(report["summary"]["ranked_first"], "Rotating IRN");
    // the trade study's first place is not the decision: the IRN fails its RKB torque
    // (make-up plus string torque against its rating), and a weight changes no check, so
    // study.json's verdict does not name it
    let concepts = report["concepts"]["concepts"].as_array().unwrap();
    let irn = concepts
        .iter()
        .find(|c| c["name"] == "Rotating IRN")
        .unwrap();
    assert_eq!(irn["feasible"], false);
    let verdict = &report["assessment"]["decision"]["verdict"];
    assert!(verdict["kind"].is_string(), "{verdict}");
    assert_ne!(verdict["concept"], "Rotating IRN", "{verdict}");
    let score = stickslip(
        &["score", "--json", "--weight", "consequence of failure=3"],
        &root,
    );
    let score: serde_json::Value = serde_json::from_slice(&score.stdout).unwrap();
    assert_eq!(report["scoring"]["scores"], score["scores"]);
    // an unknown criterion is a user error, and nothing is written
    let out = stickslip(&["report", "--out", "bad", "--weight", "colour=3"], &root);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("colour"),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(!root.join("bad").exists());
}

/// The page's text for a small study with every number replaced by `#`: an insta snapshot
/// (`tests/it/snapshots/it__report__report_template_text.snap`) of the report's structure
/// and words (sections, headings, captions, table headers, cells' words) that numbers from
/// the layers cannot break. Each chart is one `[figure ID]` line and its caption: its SVG is
/// the chapter's drawing. After a deliberate change of the words: `cargo insta review` (or
/// `INSTA_UPDATE=always cargo test --test it report`).
#[test]
fn snapshot_of_the_template_text() {
    let r = result_with(&[
        "name=\"Snapshot study\"",
        "well.total_depth=\"13000 ft\"",
        "sweeps.lengths=[\"10000 ft\", \"13000 ft\"]",
        "sweeps.waves=[(\"3 m\", \"12 s\")]",
    ]);
    let html = html_of(&r);
    // drop the inline CSS, SVG and script bodies and the study-file echo (it grows with
    // every new schema field), keep everything else's text
    let mut page = figures_as_ids(&html);
    for (open, close) in [
        ("<style>", "</style>"),
        ("<svg", "</svg>"),
        ("<script", "</script>"),
        ("<pre class=\"ron\">", "</pre>"),
    ] {
        page = strip_between(&page, open, close);
    }
    let mut plain = String::new();
    let mut in_tag = false;
    for c in page.chars() {
        match c {
            '<' => {
                in_tag = true;
                plain.push(' ');
            }
            '>' => in_tag = false,
            _ if !in_tag => plain.push(c),
            _ => {}
        }
    }
    let mut lines: Vec<String> = Vec::new();
    for line in plain.lines() {
        let mut l = String::new();
        let mut last_num = false;
        for c in line
            .split_whitespace()
            .collect::<Vec<_>>()
            .join(" ")
            .chars()
        {
            let num = c.is_ascii_digit() || (last_num && (c == '.' || c == ','));
            if num {
                if !last_num {
                    l.push('#');
                }
            } else {
                l.push(c);
            }
            last_num = num;
        }
        if !l.trim().is_empty() {
            lines.push(l);
        }
    }
    insta::assert_snapshot!("report_template_text", lines.join("\n"));
}

/// `html` with each `<figure id="fig-ID">…</figure>` replaced by a line `[figure ID]` and
/// its caption (the chart's SVG is the chapter's drawing; its title and caption are the
/// chapter template's words).
fn figures_as_ids(html: &str) -> String {
    let mut out = String::new();
    let mut rest = html;
    while let Some(i) = rest.find("<figure id=\"fig-") {
        out.push_str(&rest[..i]);
        rest = &rest[i + "<figure id=\"fig-".len()..];
        let id = &rest[..rest.find('"').unwrap_or(0)];
        out.push_str(&format!("\n[figure {id}]\n"));
        let end = rest
            .find("</figure>")
            .map(|j| j + "</figure>".len())
            .unwrap_or(rest.len());
        let figure = &rest[..end];
        if let (Some(a), Some(b)) = (figure.find("<figcaption>"), figure.find("</figcaption>")) {
            out.push_str(&figure[a..b]);
            out.push('\n');
        }
        rest = &rest[end..];
    }
    out.push_str(rest);
    out
}

/// `text` without every `open` … `close` span.
fn strip_between(text: &str, open: &str, close: &str) -> String {
    let mut out = String::new();
    let mut rest = text;
    while let Some(i) = rest.find(open) {
        out.push_str(&rest[..i]);
        rest = &rest[i..];
        let j = rest
            .find(close)
            .map(|j| j + close.len())
            .unwrap_or(rest.len());
        rest = &rest[j..];
    }
    out.push_str(rest);
    out
}

#[test]
fn derived_scores_say_where_they_come_from() {
    let root = scratch("derived");
    // the embedded criteria with "Added Connection-Time" derived from the concept models
    let criteria = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("concepts/criteria.ron"),
    )
    .unwrap();
    let enabled = criteria.replace(
        "derived: (input: \"added_seconds_per_connection\", scale: (input: (0.0, 30.0), score: (9.0, 3.0)), enabled: false)",
        "derived: (input: \"added_seconds_per_connection\", scale: (input: (0.0, 30.0), score: (9.0, 3.0)), enabled: true)",
    );
    assert_ne!(
        enabled, criteria,
        "the criteria file still has the derived connection-time criterion"
    );
    std::fs::write(root.join("criteria.ron"), enabled).unwrap();
    let out = stickslip(
        &[
            "report",
            "--quiet",
            "--out",
            "d",
            "--format",
            "html",
            "--set",
            "scoring=(criteria: \"criteria.ron\")",
        ],
        &root,
    );
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let html = std::fs::read_to_string(root.join("d/report.html")).unwrap();
    // the concept models give the swivel sub 15 s per connection: 9 - 6 * 15/30 = 6.0
    assert!(html.contains("<li>Added Connection-Time, Swivel sub: 6.0 from added_seconds_per_connection.swivel_sub = 15.0 (thesis score 4.0)</li>"), "derived source listed");
    assert!(html.contains("<td>6.0*</td>"), "derived score marked");
    assert!(html.contains("Scores marked * are derived"));
    // another criteria file: the table does not claim to be the thesis's Table 11
    assert!(!html.contains("Table 11 reproduced"));
    // and it is what `stickslip score` computes from the same study
    let score = stickslip(
        &[
            "score",
            "--json",
            "--set",
            "scoring=(criteria: \"criteria.ron\")",
        ],
        &root,
    );
    let score: serde_json::Value = serde_json::from_slice(&score.stdout).unwrap();
    let report: serde_json::Value =
        serde_json::from_slice(&std::fs::read(root.join("d/study.json")).unwrap()).unwrap();
    assert_eq!(report["scoring"]["scores"], score["scores"]);
}

/// The time-domain check: without rotation the base-case BHA slips about twice per heave
/// cycle (x_crit = 1.842 m between A = 1.5 m and 2A = 3 m: one slip each way, section 5.2);
/// at the minimum RPM of eq. 5.30 (the hand calculation, 141 rpm) continuous rotation gives
/// none.
#[test]
fn the_concepts_section_has_the_dynamic_check() {
    let r = default_result();
    let d = &r.dynamic;
    assert_eq!(d.cases.len(), 3);
    assert!((d.rpm.unwrap() - hand_min_rpm()).abs() < 0.5);
    let none = &d.cases[0];
    assert_eq!(none.pattern, RotationPattern::NoRotation);
    assert_eq!(none.surface_rpm, 0.0);
    assert!(
        none.slips_per_cycle > 1.0 && none.slips_per_cycle <= 2.0,
        "{}",
        none.slips_per_cycle
    );
    let continuous = &d.cases[1];
    // the PDM tool's downhole rotation runs as continuous rotation at the top
    assert_eq!(continuous.pattern, RotationPattern::Continuous);
    assert_eq!(continuous.concepts, ["PDM tool", "Rotating IRN"]);
    assert_eq!(continuous.axial_slips, 0);
    assert_eq!(d.cases[2].concepts, ["Swivel sub"]);
    let html = default_html();
    assert!(html.contains("<table id=\"dynamic-table\""));
    assert!(html.contains("ref-karnopp1985"));
}

/// The SVG of chart `id` in `html`.
fn chart_svg<'a>(html: &'a str, id: &str) -> &'a str {
    let open = format!("<figure id=\"fig-{id}\">");
    let start = html
        .find(&open)
        .unwrap_or_else(|| panic!("chart {id} missing"));
    let end = start + html[start..].find("</figure>").unwrap();
    &html[start..end]
}

/// Is chart `id` inside the section `section` (between its id and the next major section)?
fn in_section(html: &str, id: &str, section: &str) -> bool {
    let fig = html.find(&format!("<figure id=\"fig-{id}\">"));
    let open = html.find(&format!("<section class=\"major\" id=\"{section}\">"));
    match (fig, open) {
        (Some(f), Some(o)) => {
            let close = o + html[o..].find("</section>").unwrap();
            f > o && f < close
        }
        _ => false,
    }
}

/// Widths of the `<rect>`s of one fill colour, in drawing order.
fn rect_widths(svg: &str, fill: &str) -> Vec<f64> {
    svg.split("<rect")
        .skip(1)
        .filter(|r| r.contains(&format!("fill=\"{fill}\"")))
        .filter_map(|r| {
            let w = r.split("width=\"").nth(1)?.split('"').next()?;
            w.parse().ok()
        })
        .collect()
}

/// The RPM sweep of each concept's rotation pattern beside eq. 5.30. Independent numbers:
/// x_crit = 1.842 m lies between A = 1.5 m and 2A = 3 m, so the quasi-static picture
/// (section 5.2) has the BHA stick at each turning point and slip once the rig has moved
/// x_crit: one slip each way, 2 per heave cycle; and the sweep's coarse elements must give
/// what the 10 m elements of the time-domain check give at the same speeds.
#[test]
fn the_rpm_sweep_sets_the_simulator_against_eq_5_30() {
    let r = default_result();
    let d = &r.dynamic;
    let sw = d.sweep.as_ref().expect("rpm sweep");
    let html = default_html();
    let hand = hand_min_rpm();
    for id in ["rpm-sweep-slips", "rpm-sweep-velocity"] {
        assert!(
            in_section(html, id, "concepts"),
            "{id} in the concepts section"
        );
        // eq. 5.30's T1 speed for the base case, drawn as a vertical line
        assert!(
            chart_svg(html, id).contains(&format!("eq. 5.30, T1: {hand:.0} rpm")),
            "{id}: T1 line"
        );
    }
    assert!(chart_svg(html, "rpm-sweep-slips").contains("Axial slips per heave cycle [-]"));
    assert!(chart_svg(html, "rpm-sweep-velocity").contains("Largest BHA axial speed [ft/s]"));
    assert_eq!(sw.quasi_static_min_rpm_t1, r.mechanics.windows.t1.min_rpm);
    assert!((sw.quasi_static_min_rpm_t1.unwrap() - hand).abs() < 0.2);
    assert_eq!(
        sw.quasi_static_min_rpm_t2, None,
        "T2 is unbounded at 18,000 ft"
    );
    assert_eq!(sw.patterns.len(), 2);
    assert_eq!(sw.quasi_static_slips_per_cycle, 2.0);
    let q1 = sw.quasi_static_min_rpm_t1.unwrap();
    let point = |k: usize, rpm: f64| {
        *sw.patterns[k]
            .points
            .iter()
            .find(|p| (p.rpm - rpm).abs() < 1e-9)
            .unwrap_or_else(|| panic!("pattern {k} has no point at {rpm} rpm"))
    };
    // without rotation: about two slips per cycle (4 or 5 in the 2.25 counted cycles)
    let zero = point(0, 0.0);
    assert!(
        (1.7..=2.25).contains(&zero.slips_per_cycle),
        "{}",
        zero.slips_per_cycle
    );
    // the coarse elements against the 10 m check at 0 rpm and at eq. 5.30's speed
    let checks = &d.cases;
    for (k, rpm, check) in [
        (0, 0.0, &checks[0]),
        (0, q1, &checks[1]),
        (1, q1, &checks[2]),
    ] {
        let p = point(k, rpm);
        assert_eq!(
            p.axial_slips, check.axial_slips,
            "{:?} at {rpm}",
            check.pattern
        );
        let rel = (p.max_bha_axial_velocity_m_s / check.max_bha_axial_velocity_m_s - 1.0).abs();
        assert!(rel < 0.02, "{:?} at {rpm}: {rel}", check.pattern);
    }
    // the thresholds are bisected to the stated resolution and lie below eq. 5.30's speed
    let findings = text::sweep_findings(sw, &r.mechanics);
    for p in &sw.patterns {
        let (high, low) = (
            p.highest_slipping_rpm.unwrap(),
            p.simulated_min_rpm.unwrap(),
        );
        assert!(
            low > high && low - high <= sw.resolution_rpm + 1e-9,
            "{high}..{low}"
        );
        assert!(low < q1, "{:?}: {low}", p.pattern);
        assert!(p
            .points
            .iter()
            .filter(|x| x.rpm >= low)
            .all(|x| x.axial_slips == 0));
        assert!(p.points.iter().any(|x| x.rpm == high && x.axial_slips > 0));
        // the finding names both numbers, and the page shows it
        let f = findings
            .iter()
            .find(|f| f.starts_with(&text::pattern_label(&p.pattern)))
            .unwrap();
        assert!(
            f.contains(&format!("{low:.0} rpm")) && f.contains(&format!("{hand:.0} rpm")),
            "{f}"
        );
        let chapter = section_text(default_document(), "rpm-sweep-section");
        assert!(chapter.contains(f.as_str()), "finding in the chapter: {f}");
    }
    // the simulated slip-free speed of continuous rotation, pinned to the sweep's resolution
    // against references the simulator's coarse sweep elements do not make:
    // - the simulator contract's pinned sweep (simulator_contract::REFERENCE, 5 m elements
    //   and a quarter step, 0:200:25 rpm on this base case): 2 slips per cycle up to 75
    //   rpm, none from 100 rpm, so the slip-free tail starts in (75, 100] rpm;
    // - a bisection made once with the simulator of commit dc93641 at 5 m elements and its
    //   own step (`stickslip simulate concepts/thesis-base.ron --rpm R --duration "120 s"
    //   --json --set 'simulation=(element_length: "5 m")'`, 1,098 elements, Δt = 0.8565
    //   ms): 18 slips at 95 and at 97.5 rpm, none at 100 rpm, so it starts in (97.5, 100];
    //   a quarter of that step (`time_step: "0.00021412415690842172 s"`) gave the same 18
    //   slips at 97.5 rpm and none at 100 rpm.
    // The sweep's bracket (highest slipping, slip-free], no wider than its resolution, must
    // hold the reference's threshold.
    let reference = &crate::simulator_contract::REFERENCE;
    let last_slipping = reference
        .iter()
        .filter(|p| p.slips_per_cycle > 0.0)
        .map(|p| p.rpm)
        .fold(f64::NEG_INFINITY, f64::max);
    let first_free = reference
        .iter()
        .filter(|p| p.rpm > last_slipping)
        .map(|p| p.rpm)
        .fold(f64::INFINITY, f64::min);
    assert_eq!((last_slipping, first_free), (75.0, 100.0));
    assert!(reference
        .iter()
        .filter(|p| p.rpm >= first_free)
        .all(|p| p.slips_per_cycle == 0.0));
    let continuous = sw
        .patterns
        .iter()
        .find(|p| p.pattern == RotationPattern::Continuous)
        .expect("the sweep of continuous rotation");
    let (high, low) = (
        continuous.highest_slipping_rpm.unwrap(),
        continuous.simulated_min_rpm.unwrap(),
    );
    assert!(low - high <= sw.resolution_rpm + 1e-9, "{high}..{low}");
    assert!(
        high >= last_slipping && low <= first_free,
        "the sweep's ({high}, {low}] rpm against the contract's ({last_slipping}, {first_free}]"
    );
    let (bisected_slipping, bisected_free) = (97.5, 100.0);
    assert!(
        high < bisected_free && low >= bisected_slipping,
        "the sweep's ({high}, {low}] rpm against the 5 m bisection's ({bisected_slipping}, {bisected_free}]"
    );
    // the appendix table shows every swept number, pattern by pattern, in order
    let shown: Vec<Vec<String>> = doc_table(default_document(), "rpm-sweep")
        .rows
        .iter()
        .map(|row| row.cells.iter().skip(1).map(cell_text).collect())
        .collect();
    let swept: Vec<Vec<String>> = sw
        .patterns
        .iter()
        .flat_map(|p| &p.points)
        .map(|x| {
            vec![
                format!("{:.1}", x.rpm),
                x.axial_slips.to_string(),
                format!("{:.2}", x.slips_per_cycle),
                units::number(
                    x.max_bha_axial_velocity_m_s,
                    Q::Velocity,
                    UnitSystem::Oilfield,
                ),
            ]
        })
        .collect();
    assert_eq!(shown, swept);
    // the resolution is stated next to the chart
    let stated = format!(
        "{} elements of {}",
        sw.elements,
        units::show(sw.element_length_m, Q::Length, UnitSystem::Oilfield)
    );
    let chapter = section_text(default_document(), "rpm-sweep-section");
    assert!(chapter.contains(&stated), "{stated}: {chapter}");
}

/// The catalogue motor (concepts/catalog/motors.ron, Ultra XL/VS DuraMax, thesis appendix E)
/// with the concept model's operating point. Hand calculation: torque 5400 N·m at the
/// operational 545 psi; speed 0.27 rev/gal × 315 gpm = 85.05 rpm; power 5400 × 85.05 × 2π/60
/// = 48.09 kW. One of 5 parallel motors (gear 1:1) must give 22,442 / 5 = 4488 N·m, i.e.
/// 545 × 4488/5400 = 453 psi, at 141.03 rpm, i.e. 141.03 / 0.27 = 522 gpm.
#[test]
fn the_pdm_motor_curves_mark_the_operating_point() {
    const PSI: f64 = 6_894.757_293_168;
    const GPM: f64 = 3.785_411_784e-3 / 60.0;
    let r = default_result();
    let m = r.pdm_motor.as_ref().expect("motor curves");
    assert_eq!(m.motor, "Ultra XL/VS 4 3/4 DuraMax");
    assert_eq!(m.motors, 5);
    let op = m.operating;
    assert!((op.differential_pressure_pa / PSI - 545.0).abs() < 1e-6);
    assert!((op.torque_nm - 5400.0).abs() < 1e-6);
    assert!((op.rpm - 85.05).abs() < 0.01, "{}", op.rpm);
    assert!((op.power_w / 1e3 - 48.09).abs() < 0.01, "{}", op.power_w);
    assert!((op.flow_m3_s / GPM - 315.0).abs() < 1e-6);
    let req = m.required;
    assert!((req.torque_nm - 4488.3).abs() < 0.5, "{}", req.torque_nm);
    assert!((req.differential_pressure_pa / PSI - 453.0).abs() < 0.5);
    assert!((req.rpm - 141.03).abs() < 0.01);
    assert!((req.flow_m3_s / GPM - 522.3).abs() < 0.5);
    assert!(
        (m.maximum_pressure_pa / PSI - 725.0).abs() < 1e-6
            && (m.maximum_torque_nm - 7150.0).abs() < 1e-6
    );
    // the torque curve is linear through the operational point
    for p in &m.curve {
        assert!((p.torque_nm - 5400.0 * p.differential_pressure_pa / (545.0 * PSI)).abs() < 1e-6);
    }
    let html = default_html();
    for id in ["pdm-motor-torque", "pdm-motor-speed"] {
        assert!(in_section(html, id, "concepts"), "{id}");
    }
    // in oilfield units: 5400 N·m = 3.98 kft·lbf, 4488 N·m = 3.31 kft·lbf, 7150 N·m = 5.27
    let torque = chart_svg(html, "pdm-motor-torque");
    assert!(torque.contains("Differential pressure across one motor [psi]"));
    assert!(torque.contains("operating point = operational limit (545 psi, 3.98 kft·lbf)"));
    assert!(torque.contains("required per motor (453 psi, 3.31 kft·lbf)"));
    assert!(torque.contains("maximum 725 psi"));
    let speed = chart_svg(html, "pdm-motor-speed");
    assert!(speed.contains("Motor speed [rpm]"));
    assert!(
        speed.contains("operating point (85.0 rpm)")
            || speed.contains("operating point (85.1 rpm)")
    );
    assert!(speed.contains("required per motor (141.0 rpm)"));
    let row = table_row(html, "pdm-motor", "Operating point (concept model)");
    assert_eq!(row[1], "545");
    assert_eq!(row[2], "3.98");
    assert!(row[3] == "85.0" || row[3] == "85.1", "{row:?}");
    assert_eq!(row[4], "48.1");
    assert_eq!(row[5], "315");
}

/// Weight stability as bars. Hand calculation from Table 11 (equal weights): without
/// Consequence of Failure the swivel sub has 87 points and the rotating IRN 75; with that
/// criterion at raw weight w (scores 3 and 8) they tie at 87 + 3w = 75 + 8w, w = 2.4, i.e. a
/// normalised weight of 2.4 / (13 + 2.4) = 0.1558. Cost never changes the winner: 0 … 1.
#[test]
fn the_weight_stability_bars_match_a_hand_calculation() {
    let r = default_result();
    let sc = &r.scoring;
    let cof = sc
        .stability
        .iter()
        .find(|s| s.criterion == "Consequence of Failure")
        .unwrap();
    assert!((cof.upper_weight - 2.4 / 15.4).abs() < 1e-9);
    let html = default_html();
    assert!(in_section(html, "weight-stability", "scoring"));
    let svg = chart_svg(html, "weight-stability");
    assert!(svg.contains("Normalised criterion weight [-]"));
    assert!(svg.contains("Swivel sub stays first") && svg.contains("current weight"));
    for row in &sc.stability {
        assert!(svg.contains(&row.criterion));
    }
    // bar lengths in the SVG are the ranges: the first 14 bars (the legend swatch is last)
    let widths = rect_widths(svg, "#0072B2");
    assert!(widths.len() > sc.stability.len(), "{widths:?}");
    let full = widths[0];
    for (row, w) in sc.stability.iter().zip(&widths) {
        let range = row.upper_weight - row.lower_weight;
        assert!(
            (w / full - range).abs() < 0.01,
            "{}: {w} of {full}",
            row.criterion
        );
    }
    // the table beside it: 0.156 for Consequence of Failure
    let row = table_row(html, "stability", "Consequence of Failure");
    assert_eq!(&row[1..4], ["0.071", "0.000", "0.156"]);
    // the nearest change of a weight: Consequence of Failure above the raw weight 2.4 (the
    // hand calculation) puts the rotating IRN first; the executive summary names the
    // criterion, the bound to two decimals and the concept that would lead
    assert!((cof.upper_raw_weight.unwrap() - 2.4).abs() < 1e-9);
    assert_eq!(cof.winner_above.as_deref(), Some("Rotating IRN"));
    let summary = section_text(default_document(), "executive-summary");
    for needle in ["Consequence of Failure", "2.40", "Rotating IRN"] {
        assert!(summary.contains(needle), "{needle}: {summary}");
    }
}

/// Monte-Carlo rank probabilities as stacked bars, checked against an independent Monte-Carlo
/// of the same Table 11 scores in this test: weights uniform on the simplex (normalised
/// exponential draws, Rubinstein 1982), 20,000 draws, a different generator; the shares must
/// agree within 1.5 percentage points (4 standard errors at 20,000 draws).
#[test]
fn the_rank_probability_bars_are_the_monte_carlo_shares() {
    let r = default_result();
    let sc = &r.scoring;
    let p = &sc.rank_probabilities;
    let scores: Vec<Vec<f64>> = sc.criteria.iter().map(|c| c.scores.clone()).collect();
    let (n_concepts, n_criteria) = (p.len(), scores.len());
    let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut uniform = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        ((state >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    };
    let draws = 20_000;
    let mut counts = vec![vec![0usize; n_concepts]; n_concepts];
    for _ in 0..draws {
        let w: Vec<f64> = (0..n_criteria).map(|_| -uniform().ln()).collect();
        let total: Vec<f64> = (0..n_concepts)
            .map(|j| (0..n_criteria).map(|i| w[i] * scores[i][j]).sum())
            .collect();
        for j in 0..n_concepts {
            let rank = total.iter().filter(|&&t| t > total[j]).count();
            counts[j][rank] += 1;
        }
    }
    for j in 0..n_concepts {
        assert!((p[j].iter().sum::<f64>() - 1.0).abs() < 1e-9);
        for k in 0..n_concepts {
            let ours = counts[j][k] as f64 / draws as f64;
            assert!(
                (p[j][k] - ours).abs() < 0.015,
                "concept {j} rank {}: {} vs {ours}",
                k + 1,
                p[j][k]
            );
        }
    }
    let html = default_html();
    assert!(in_section(html, "rank-probabilities", "scoring"));
    let svg = chart_svg(html, "rank-probabilities");
    assert!(svg.contains("Share of the Monte-Carlo weight draws [%]"));
    assert!(svg.contains("rank 1") && svg.contains("rank 3"));
    // stacked bars: each concept's three segments fill the axis; rank-1 segment lengths in
    // proportion to the shares (colour of rank 1, drawing order = concept order)
    let first = rect_widths(svg, "#0072B2");
    let second = rect_widths(svg, "#D55E00");
    let third = rect_widths(svg, "#009E73");
    let full = first[0] + second[0] + third[0];
    for j in 0..n_concepts {
        assert!((first[j] / full - p[j][0]).abs() < 0.01, "{j}: {first:?}");
        assert!((second[j] / full - p[j][1]).abs() < 0.01, "{j}: {second:?}");
    }
    // the table beside it: each concept's share of first places, as the result holds it to
    // the tenth of a percent shown, and within the 1.5 points of this test's own draws; the
    // swivel sub (Table 11's winner with equal weights) is first in most of them
    assert_eq!(
        doc_table(default_document(), "rank-probabilities")
            .rows
            .len(),
        n_concepts
    );
    for (j, name) in sc.concepts.iter().enumerate() {
        let row = doc_row(default_document(), "rank-probabilities", name);
        assert_eq!(row[1], format!("{:.1} %", 100.0 * p[j][0]), "{name}");
        let shown: f64 = row[1].trim_end_matches(" %").parse().unwrap();
        let ours = 100.0 * counts[j][0] as f64 / draws as f64;
        assert!((shown - ours).abs() < 1.5, "{name}: {shown} % vs {ours} %");
    }
    let swivel = sc.concepts.iter().position(|c| c == "Swivel sub").unwrap();
    assert!(
        (0..n_concepts).all(|j| j == swivel || counts[swivel][0] > counts[j][0]),
        "{counts:?}"
    );
}

/// Thesis Table 9 (section 6.2.2) beside this model next to Fig. 30: the thesis's RPM, read
/// off a 1 rpm grid, within ±1 rpm; eq. 6.61 by hand: n·c/(2L)·60/f_e with c = 10,400 ft/s,
/// L = 22,000 ft, f_e = 0.25 gives 10400/44000 × 240 = 56.73 rpm for mode 1.
#[test]
fn table_9_is_beside_fig_30_with_the_thesis_values() {
    let r = default_result();
    let t = &r.table9;
    let thesis_22 = [57.0, 115.0, 172.0, 230.0, 287.0];
    let thesis_30 = [42.0, 84.0, 126.0, 168.0, 210.0];
    assert_eq!(t.rows.len(), 10);
    for (row, want) in t.rows.iter().zip(thesis_22.iter().chain(&thesis_30)) {
        assert_eq!(row.thesis_rpm, *want);
        let ours = row.ours_rpm.unwrap();
        assert!(
            (ours - want).abs() <= 1.0,
            "{} ft mode {}: {ours}",
            row.length_ft,
            row.mode
        );
        assert!(row.agrees);
        assert!((row.difference_rpm.unwrap() - (ours - want)).abs() < 1e-12);
    }
    let analytic = t.rows[0].analytic_rpm.unwrap();
    assert!(
        (analytic - 10400.0 / 44000.0 * 240.0).abs() < 0.01,
        "{analytic}"
    );
    let mode5_30 = t.rows[9].analytic_rpm.unwrap();
    assert!(
        (mode5_30 - 5.0 * 10400.0 / 60000.0 * 240.0).abs() < 0.01,
        "{mode5_30}"
    );
    let html = default_html();
    // next to Fig. 30, in the vibration section
    let fig30 = html.find("<figure id=\"fig-modes-length\">").unwrap();
    let fig = html.find("<figure id=\"fig-table9\">").unwrap();
    let table = html.find("<table id=\"table9\">").unwrap();
    assert!(fig30 < fig && fig < table);
    assert!(in_section(html, "table9", "vibration"));
    let svg = chart_svg(html, "table9");
    assert!(svg.contains("22000 ft: thesis Table 9") && svg.contains("analytic (eq. 6.61)"));
    let first = &t.rows[0];
    let row = table_row(html, "table9", "22,000");
    assert_eq!(row[1], "1");
    assert_eq!(row[2], "0.24");
    assert_eq!(row[3], format!("{:.4}", first.ours_hz.unwrap()));
    assert_eq!(row[4], "57");
}

/// Operability against the do-nothing baseline: the baseline row opens the table, no
/// concept connects in fewer sea states than doing nothing (turning the string never
/// lowers x_crit's share), and a concept that fails a check whatever the sea is operable
/// exactly where no rotation is needed (the rule of `results::operability`, docs/src/operability.md).
#[test]
fn operability_is_shown_against_doing_nothing() {
    let r = default_result();
    let html = default_html();
    let doc = default_document();
    let o = &r.operability;
    assert!(in_section(html, "operability-rpm", "operability"));
    let base = doc_row(
        doc,
        "operability-table",
        "Do nothing (no rotation in the slips)",
    );
    assert_eq!(base[2], units::sig3(o.no_rotation_operability * 100.0));
    // a concept that fails a check no sea changes connects no more often than doing nothing:
    // on the base case the rotating IRN's RKB torque (make-up plus string torque against its
    // rating) is such a check
    let irn = o
        .concepts
        .iter()
        .find(|c| c.name == "Rotating IRN")
        .unwrap();
    assert!(!irn.failing_sea_independent_checks.is_empty());
    for c in &o.concepts {
        assert!(
            c.operability + 1e-12 >= o.no_rotation_operability,
            "{}",
            c.name
        );
        if !c.failing_sea_independent_checks.is_empty() {
            assert!(
                (c.operability - o.no_rotation_operability).abs() < 1e-12,
                "{}",
                c.name
            );
        }
        let row = doc_row(doc, "operability-table", &c.name);
        assert_eq!(row[2], units::sig3(c.operability * 100.0), "{}", c.name);
    }
    assert!(doc_figures(doc).contains(&"operability-rpm".to_string()));
}

/// Surge and swab: a row per rotation pattern, the margins by their definitions
/// (`hydraulics::margins`: surge margin = fracture pressure − highest BHP, swab margin =
/// lowest BHP − pore pressure, to 1 Pa) and "inside the window" exactly when both are positive.
#[test]
fn surge_and_swab_set_each_pattern_against_the_window() {
    let r = default_result();
    let html = default_html();
    let h = &r.hydraulics;
    assert!(!h.patterns.is_empty());
    assert!(in_section(html, "surge-bhp", "surge-swab"));
    for p in &h.patterns {
        let m = &p.margins;
        assert!((m.surge_margin_pa - (h.fracture_pressure_pa - m.bhp_max_pa)).abs() < 1.0);
        assert!((m.swab_margin_pa - (m.bhp_min_pa - h.pore_pressure_pa)).abs() < 1.0);
        assert_eq!(
            m.inside_window,
            m.surge_margin_pa > 0.0 && m.swab_margin_pa > 0.0
        );
        let first = format!(
            "{} ({})",
            text::pattern_phrase(&p.pattern),
            text::pattern_concepts(&p.concepts)
        );
        let row = doc_row(default_document(), "surge-table", &first);
        assert_eq!(
            row.last().unwrap(),
            if m.inside_window { "yes" } else { "no" }
        );
    }
    // the no-rotation pattern is the baseline and is always simulated
    assert!(h
        .patterns
        .iter()
        .any(|p| p.pattern == RotationPattern::NoRotation));
}

/// The sensitivity chapter: one row as given and two per input (low, high), the tornado's
/// two bars per input, and the executive summary's span of the required speed is the
/// smallest and largest of the table's. On the typed document, not the page.
#[test]
fn the_sensitivity_chapter_has_each_input_at_both_ends() {
    let r = default_result();
    let doc = default_document();
    let sr = &r.sensitivity;
    assert!(!sr.outputs.is_empty());
    let table = doc_table(doc, "sensitivity-table");
    // the row as given, and two per input (the header is the columns')
    assert_eq!(table.rows.len(), 1 + 2 * sr.outputs.len());
    // the base case needs rotation over its slip interval, and so does every end of every
    // range: no end is left out of the span as "no rotation needed"
    let base = sr.base.required_rpm.expect("the base case needs rotation");
    let rpm: Vec<f64> = sr
        .outputs
        .iter()
        .flat_map(|o| [&o.low, &o.high])
        .map(|end| {
            end.required_rpm
                .unwrap_or_else(|| panic!("an end of the ranges needs no rotation: {end:?}"))
        })
        .collect();
    let lo = rpm.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = rpm.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    assert!(lo < base && base < hi, "{lo} < {base} < {hi}");
    let summary = section_text(doc, "executive-summary");
    for v in [base, lo, hi] {
        let shown = format!("{} rpm", units::sig3(v));
        assert!(summary.contains(&shown), "{shown}: {summary}");
    }
    let mut chapter = Document::new("", "");
    chapter.body.push(section(doc, "sensitivity").clone());
    assert!(
        doc_figures(&chapter).contains(&"sensitivity-tornado".to_string()),
        "the tornado in the sensitivity chapter"
    );
}

/// A study in which no concept passes every check (friction 0.40, the top of the
/// sensitivity range: the rotating IRN's RKB torque fails too, as on the base case) recommends
/// none, and names each concept with what it would take: study.json's verdict and the typed
/// document's summary.
#[test]
fn an_infeasible_concept_is_never_recommended_without_its_fix() {
    let r = result_with(&["friction=0.4"]);
    let doc = document_of(&r);
    let summary = section_text(&doc, "executive-summary");
    // on the decision's basis (the operating envelope) every concept fails, and the summary
    // names each with each check it fails there
    let basis = &r.assessment.basis;
    assert_eq!(basis.concepts.len(), r.concepts.concepts.len());
    for c in &basis.concepts {
        assert!(
            !c.feasible,
            "{} passes every check at friction 0.40",
            c.name
        );
        assert!(summary.contains(&c.name), "{}: {summary}", c.name);
        for k in c.checks.iter().filter(|k| !k.pass) {
            assert!(
                summary.contains(text::check_label(k.kind)),
                "{}: {} not named: {summary}",
                c.name,
                text::check_label(k.kind)
            );
        }
    }
    assert!(r.summary.feasible.is_empty(), "{:?}", r.summary.feasible);
    let json = serde_json::to_value(&r).unwrap();
    let verdict = &json["assessment"]["decision"]["verdict"];
    assert_eq!(verdict["kind"], "no_concept_feasible", "{verdict}");
    // what it would take: the decision holds a fix for the failed checks, each of a concept
    // of the study that fails
    let fixes = &r.assessment.decision.fixes;
    assert!(!fixes.is_empty(), "no fixes in an infeasible study");
    for f in fixes {
        assert!(
            basis.concept(&f.concept).is_some_and(|c| !c.feasible),
            "a fix for {}, which passes or is not a concept of the study",
            f.concept
        );
    }
}

/// The assessment reaches the document: the decision of study.json in the executive summary
/// (none on the base case, where every concept fails a check; a concept that passes every
/// check once its RKB is rated for the make-up torque plus the string's), the cost–benefit
/// table's net as the result holds it (to the three significant figures shown), and each
/// concept's chapter with its review questions.
#[test]
fn the_assessment_decides_in_the_summary_and_closes_the_concepts() {
    use stickslip::results::assessment::Verdict;
    let r = default_result();
    let doc = default_document();
    let a = &r.assessment;
    // the thesis base: the envelope finds the swivel sub's stop and restore slip-free within
    // its speed, so the verdict names it, on the condition of its break-even, and the summary
    // does too
    let summary = section_text(doc, "executive-summary");
    let v0 = &a.decision.verdict;
    let named0 = v0.concept().unwrap_or_else(|| panic!("{v0:?}"));
    assert_eq!(named0, "Swivel sub");
    assert!(summary.contains(named0), "{summary}");
    let basis0 = a.basis.concept(named0).unwrap();
    assert!(basis0.feasible && basis0.checks.iter().all(|k| k.pass));
    // an RKB of 80 kft·lbf passes the IRN's 60.2 kft·lbf (the executive-summary test): a
    // concept passes every check, the verdict names it, and the summary does too
    let rated = {
        let loaded =
            crate::util::thesis_loaded(&["concepts.rotating_irn.rkb_max_torque=80000 ft*lbf"]);
        results::run(&loaded, &mut |_| {}).unwrap()
    };
    let v = &rated.assessment.decision.verdict;
    let concept = v
        .concept()
        .unwrap_or_else(|| panic!("the rated RKB's verdict names no concept: {v:?}"));
    assert_ne!(*v, Verdict::NoConceptFeasible);
    let named = rated.assessment.basis.concept(concept).unwrap();
    if v.recommends_pilot() {
        assert!(
            named.feasible,
            "{concept} is the decision but fails a check"
        );
    }
    assert!(rated.concepts.concept("Rotating IRN").unwrap().feasible);
    let rated_summary = section_text(&document_of(&rated), "executive-summary");
    assert!(rated_summary.contains(concept), "{rated_summary}");
    // the cost–benefit table holds each concept's net per trip, or "–" without a lost time
    // per event (the thesis base gives none: only the break-even)
    assert_eq!(a.cost_benefit.len(), 3);
    for cb in &a.cost_benefit {
        let row = doc_row(doc, "cost-benefit-table", &cb.name);
        match cb.net_per_trip_usd {
            None => assert_eq!(row[6], "–", "{}", cb.name),
            Some(want) => {
                let net: f64 = row[6].replace(',', "").parse().unwrap();
                assert!(
                    (net - want).abs() <= 0.005 * want.abs() + 1.0,
                    "{}: {net} vs {want}",
                    cb.name
                );
            }
        }
    }
    // each concept's chapter lists its review questions, one item each
    assert_eq!(a.review.len(), 3);
    for rv in &a.review {
        assert!(
            !rv.questions.is_empty(),
            "{} has no review questions",
            rv.name
        );
        let id = match rv.name.as_str() {
            "PDM tool" => "pdm-tool",
            "Swivel sub" => "swivel-sub",
            "Rotating IRN" => "rotating-irn",
            other => panic!("a concept the base case does not have: {other}"),
        };
        fn lists(s: &Section, out: &mut Vec<usize>) {
            for b in &s.blocks {
                if let Block::List(items) = b {
                    out.push(items.len());
                }
            }
            s.subsections.iter().for_each(|x| lists(x, out));
        }
        let mut found = Vec::new();
        lists(section(doc, id), &mut found);
        assert!(
            found.contains(&rv.questions.len()),
            "{}: {} questions, lists of {found:?}",
            rv.name,
            rv.questions.len()
        );
    }
    assert!(
        doc_figures(doc).iter().any(|f| f == "speed-band"),
        "the speed band's figure"
    );
}
