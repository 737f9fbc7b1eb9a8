//! The report's templates: shipped in the binary, copied by `stickslip init DIR --templates`,
//! and overridden file by file (the words of a chapter, the CSS, the Typst page setup, the
//! order of the chapters) by `stickslip report --templates DIR`.

use std::path::Path;

use stickslip::present::document::{Block, Document};
use stickslip::present::UnitSystem;
use stickslip::report::chapters::{self, Order};
use stickslip::report::{self, Format, TemplateSet};

use super::report::default_result;
use super::util::{scratch, stickslip_in};

/// The document of the default study with the templates of `dir`.
fn document_with(dir: &Path) -> Document {
    let (set, warnings) = TemplateSet::with_overrides(dir).unwrap();
    assert!(warnings.is_empty(), "{warnings:?}");
    chapters::document(default_result(), UnitSystem::Oilfield, &set)
        .unwrap()
        .0
}

/// `init DIR --templates` into `root/name`, checked.
fn copy_templates(root: &Path, name: &str) -> std::path::PathBuf {
    let (code, out, err) = stickslip_in(&["init", name, "--templates"], root);
    assert_eq!(code, 0, "{err}");
    let dir = root.join(name);
    for f in [
        "chapters/torque-drag.md.j2",
        "chapters/executive-summary.md.j2",
        "chapters/concepts/pdm-tool.md.j2",
        "report.css",
        "report.html.j2",
        "report.typ.j2",
        "chapters.ron",
    ] {
        assert!(dir.join(f).is_file(), "{f}: {out}");
    }
    dir
}

fn edit(path: &Path, from: &str, to: &str) {
    let text = std::fs::read_to_string(path).unwrap();
    assert!(text.contains(from), "{} has no {from:?}", path.display());
    std::fs::write(path, text.replacen(from, to, 1)).unwrap();
}

const SHIPPED: &str = "With + hoisting, − lowering, and no friction term for the static string.";
const OURS: &str = "Our rig's procedure RX-7 says how this string is hoisted.";

#[test]
fn a_changed_sentence_of_a_copied_template_reaches_the_html_and_the_pdf() {
    let root = scratch("templates-sentence");
    let dir = copy_templates(&root, "tpl");
    // the copy renders the shipped report: its chapters.ron is the program's order
    let ron = std::fs::read_to_string(dir.join("chapters.ron")).unwrap();
    let order: Order = ron::from_str(&ron).unwrap();
    assert_eq!(order, Order::default());
    edit(&dir.join("chapters/torque-drag.md.j2"), SHIPPED, OURS);

    // the typed document: the torque & drag chapter's paragraph holds our sentence
    let doc = document_with(&dir);
    let td = doc.body.iter().find(|s| s.id == "torque-drag").unwrap();
    let paragraphs: Vec<String> = td
        .blocks
        .iter()
        .filter_map(|b| match b {
            Block::Para(v) => Some(stickslip::present::tables::inline_text(v)),
            _ => None,
        })
        .collect();
    assert!(
        paragraphs.iter().any(|p| p.starts_with(OURS)),
        "{paragraphs:?}"
    );
    assert!(!doc.plain_text().contains(SHIPPED));

    // the command line writes it into both formats
    let (code, _, err) = stickslip_in(
        &["report", "--templates", "tpl", "--out", "out", "--quiet"],
        &root,
    );
    assert_eq!(code, 0, "{err}");
    let html = std::fs::read_to_string(root.join("out/report.html")).unwrap();
    let escaped = stickslip::report::html::esc(OURS);
    assert!(html.contains(&escaped), "the HTML has the changed sentence");
    assert!(!html.contains(&stickslip::report::html::esc(SHIPPED)));
    #[cfg(feature = "pdf")]
    {
        let pdf = std::fs::read(root.join("out/report.pdf")).unwrap();
        let (_, pages) = super::report::pdf_pages(&pdf);
        let all = super::report::squeezed(&pages.concat());
        assert!(
            all.contains(&super::report::squeezed(OURS)),
            "the PDF's text has the changed sentence"
        );
        assert!(!all.contains(&super::report::squeezed(SHIPPED)));
    }
}

#[test]
fn a_template_error_names_the_template_its_line_and_the_variable() {
    let root = scratch("templates-error");
    let dir = root.join("tpl");
    std::fs::create_dir_all(dir.join("chapters")).unwrap();
    // one chapter of the user's, with a variable the result does not have under its heading
    let shipped = TemplateSet::shipped();
    let axial = shipped.get("chapters/axial.md.j2").unwrap();
    let mut lines: Vec<&str> = axial.lines().collect();
    let heading = lines.iter().position(|l| l.starts_with("# ")).unwrap();
    lines.insert(
        heading + 1,
        "The stretch is {{ mechanics.stretch_m | length }}.",
    );
    let line = format!("line {}", heading + 2);
    std::fs::write(dir.join("chapters/axial.md.j2"), lines.join("\n")).unwrap();
    let (code, out, err) = stickslip_in(
        &[
            "report",
            "--templates",
            "tpl",
            "--out",
            "out",
            "--format",
            "html",
        ],
        &root,
    );
    assert_eq!(code, 1, "{out}{err}");
    for needle in [
        "chapters/axial.md.j2",
        line.as_str(),
        "undefined",
        "mechanics.stretch_m",
    ] {
        assert!(err.contains(needle), "{needle}: {err}");
    }
    assert!(!err.contains("internal"), "{err}");
    assert!(!root.join("out").exists(), "nothing written");

    // a template that does not parse: its line, before any analysis
    std::fs::write(
        dir.join("chapters/axial.md.j2"),
        "# Axial [#axial]\n\n{% if mechanics.t1_s %}\nno end\n",
    )
    .unwrap();
    let (code, _, err) = stickslip_in(&["report", "--templates", "tpl", "--out", "out"], &root);
    assert_eq!(code, 1, "{err}");
    assert!(
        err.contains("chapters/axial.md.j2") && err.contains("line"),
        "{err}"
    );
    assert!(!root.join("out").exists());

    // a chapters.ron naming no chapter, or a chapter twice
    std::fs::remove_file(dir.join("chapters/axial.md.j2")).unwrap();
    std::fs::write(
        dir.join("chapters.ron"),
        "(body: [\"inputs\", \"epilogue\"])",
    )
    .unwrap();
    let (code, _, err) = stickslip_in(&["report", "--templates", "tpl", "--out", "out"], &root);
    assert_eq!(code, 1, "{err}");
    assert!(
        err.contains("chapters.ron") && err.contains("\"epilogue\"") && err.contains("key-results"),
        "{err}"
    );
    std::fs::write(dir.join("chapters.ron"), "(body: [\"inputs\", \"inputs\"])").unwrap();
    let (code, _, err) = stickslip_in(&["report", "--templates", "tpl", "--out", "out"], &root);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("stands twice"), "{err}");
    std::fs::write(dir.join("chapters.ron"), "(body: [\"inputs\"], middle: [])").unwrap();
    let (code, _, err) = stickslip_in(&["report", "--templates", "tpl", "--out", "out"], &root);
    assert_eq!(code, 1, "{err}");
    assert!(
        err.contains("chapters.ron") && err.contains("line 1"),
        "{err}"
    );
    assert!(!root.join("out").exists());

    // a folder that is not there
    let (code, _, err) = stickslip_in(&["report", "--templates", "nowhere"], &root);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("nowhere"), "{err}");
}

#[test]
fn the_css_and_the_page_setup_of_the_templates_folder_style_the_report() {
    let root = scratch("templates-css");
    let dir = root.join("tpl");
    std::fs::create_dir_all(&dir).unwrap();
    let css = "body { color: rebeccapurple; font-family: \"Operator Sans\"; }\n";
    std::fs::write(dir.join("report.css"), css).unwrap();
    let (set, warnings) = TemplateSet::with_overrides(&dir).unwrap();
    assert!(warnings.is_empty(), "{warnings:?}");
    let r = default_result();
    let rendered = report::render_with(r, &[Format::Html], UnitSystem::Oilfield, &set).unwrap();
    let html = rendered
        .files
        .iter()
        .find(|(p, _)| p == Path::new("report.html"))
        .map(|(_, b)| String::from_utf8_lossy(b).to_string())
        .unwrap();
    let style = &html[html.find("<style>").unwrap()..html.find("</style>").unwrap()];
    assert!(style.contains(css.trim()), "{style}");
    let shipped = TemplateSet::shipped();
    let first_rule = shipped.get("report.css").unwrap().lines().next().unwrap();
    assert!(
        !style.contains(first_rule),
        "the shipped CSS is replaced, not added to"
    );

    // a file that replaces nothing is named
    std::fs::write(dir.join("report.scss"), "x").unwrap();
    let (_, warnings) = TemplateSet::with_overrides(&dir).unwrap();
    assert!(
        warnings.len() == 1 && warnings[0].contains("report.scss"),
        "{warnings:?}"
    );

    // the Typst page setup: US letter instead of A4 (612 x 792 pt)
    #[cfg(feature = "pdf")]
    {
        std::fs::remove_file(dir.join("report.scss")).unwrap();
        let setup = shipped.get("report.typ.j2").unwrap();
        assert!(setup.contains("paper: \"a4\""));
        std::fs::write(
            dir.join("report.typ.j2"),
            setup.replace("paper: \"a4\"", "paper: \"us-letter\""),
        )
        .unwrap();
        let (set, _) = TemplateSet::with_overrides(&dir).unwrap();
        let (doc, charts) = chapters::document(r, UnitSystem::Oilfield, &set).unwrap();
        let pdf = report::pdf::render(&doc, &charts, &set).unwrap();
        let (pdf, _) = super::report::pdf_pages(&pdf);
        for (n, id) in pdf.get_pages() {
            let media = pdf.get_dictionary(id).unwrap().get(b"MediaBox").unwrap();
            let size: Vec<f64> = media
                .as_array()
                .unwrap()
                .iter()
                .map(super::report::number)
                .collect();
            assert!(
                (size[2] - size[0] - 612.0).abs() < 0.5 && (size[3] - size[1] - 792.0).abs() < 0.5,
                "page {n}: {size:?}"
            );
        }
    }
}

#[test]
fn chapters_ron_reorders_drops_and_adds_chapters() {
    let root = scratch("templates-order");
    let dir = root.join("tpl");
    std::fs::create_dir_all(dir.join("chapters")).unwrap();
    let mut order = Order::default();
    // the verification first, the thesis's errors left out, a disclaimer of the operator's
    // own after the executive summary
    let verification = order.body.iter().position(|n| n == "verification").unwrap();
    let moved = order.body.remove(verification);
    order.body.insert(0, moved);
    order.body.retain(|n| n != "thesis-errors");
    order.front.push("disclaimer".into());
    std::fs::write(dir.join("chapters.ron"), order.to_ron()).unwrap();
    std::fs::write(
        dir.join("chapters/disclaimer.md.j2"),
        "# Disclaimer [#disclaimer]\nThis report on {{ inputs.name }} is advice, not an instruction.\n",
    )
    .unwrap();
    let doc = document_with(&dir);
    let front: Vec<&str> = doc.front.iter().map(|s| s.id.as_str()).collect();
    assert_eq!(front, ["executive-summary", "disclaimer"]);
    let body: Vec<&str> = doc.body.iter().map(|s| s.id.as_str()).collect();
    assert_eq!(body.first(), Some(&"validation"));
    // then the registry's order: the operating envelope, the key results
    assert_eq!(body[1], "envelope");
    assert_eq!(body[2], "summary");
    assert!(!body.contains(&"thesis-errors"), "{body:?}");
    // the sections are numbered in the new order
    assert_eq!(doc.body[0].number, "1");
    assert_eq!(doc.label("envelope"), "section 2");
    assert_eq!(doc.label("summary"), "section 3");
    let name = &default_result().inputs.name;
    assert!(doc.plain_text().contains(&format!(
        "This report on {name} is advice, not an instruction."
    )));
}

#[test]
fn init_templates_refuses_to_overwrite_without_force() {
    let root = scratch("templates-init");
    copy_templates(&root, "tpl");
    let (code, _, err) = stickslip_in(&["init", "tpl", "--templates"], &root);
    assert_eq!(code, 1);
    assert!(
        err.contains("already exists") && err.contains("--force"),
        "{err}"
    );
    let (code, _, err) = stickslip_in(&["init", "tpl", "--templates", "--force"], &root);
    assert_eq!(code, 0, "{err}");
}

#[test]
fn a_study_name_with_markup_is_text_wherever_a_template_writes_it() {
    // a name that is markup of the chapters, of HTML and of Typst at once
    let name = "# *Well* `A` ::: [#x] - <b>&</b> #set $y$ \\";
    let mut r = default_result().clone();
    r.inputs.name = name.to_string();
    let root = scratch("templates-name");
    let dir = root.join("tpl");
    std::fs::create_dir_all(dir.join("chapters")).unwrap();
    let mut order = Order::default();
    order.front.push("about".into());
    std::fs::write(dir.join("chapters.ron"), order.to_ron()).unwrap();
    std::fs::write(
        dir.join("chapters/about.md.j2"),
        "# About {{ inputs.name }} [#about]\n{{ inputs.name }} is the study.\n\n- {{ inputs.name }}\n",
    )
    .unwrap();
    let (set, _) = TemplateSet::with_overrides(&dir).unwrap();
    let (doc, _) = chapters::document(&r, UnitSystem::Oilfield, &set).unwrap();
    // the title is the name as written, then the well it is about
    assert!(
        doc.title.starts_with(&format!("{name} — ")),
        "{}",
        doc.title
    );
    assert!(doc.title.contains("18,000 ft MD"), "{}", doc.title);
    let about = doc.front.iter().find(|s| s.id == "about").unwrap();
    assert_eq!(about.title, format!("About {name}"));
    let text = |b: &Block| match b {
        Block::Para(v) => stickslip::present::tables::inline_text(v),
        Block::List(items) => stickslip::present::tables::inline_text(&items[0]),
        other => panic!("{other:?}"),
    };
    assert_eq!(about.blocks.len(), 2, "{:?}", about.blocks);
    assert_eq!(text(&about.blocks[0]), format!("{name} is the study."));
    assert_eq!(text(&about.blocks[1]), name);
    assert!(doc.front.iter().chain(&doc.body).all(|s| s.id != "x"));
    // and the page shows it escaped
    let html = report::html::render(&r, &doc, &[], &set).unwrap();
    assert!(html.contains(&report::html::esc(&format!("{name} is the study."))));
    assert!(!html.contains("<b>&</b>"));
}
