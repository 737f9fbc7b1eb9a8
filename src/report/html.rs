//! The self-contained HTML report: the [`Document`] written as HTML (every text escaped
//! here), inside the page shell `report.html.j2` (head, CSS, the scoring script; each of
//! them a template of the [`TemplateSet`], overridable), charts inlined as SVG, no external
//! URL.

use std::collections::BTreeMap;
use std::fmt::Write;

use minijinja::{AutoEscape, Environment};

use super::plot::Chart;
use super::template::{self, TemplateSet, CSS, HTML_SHELL, SCORING_JS};
use super::ReportError;
use crate::present::document::{
    reference, Align, Block, CalloutKind, Cell, Document, Inline, MathPart, RowKind, Section,
    Widget,
};
use crate::results::StudyResult;

/// `text` escaped for HTML text and attribute values.
pub fn esc(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for ch in text.chars() {
        match ch {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            _ => out.push(ch),
        }
    }
    out
}

/// JSON for a `<script type="application/json">`: `<`, `>` and `&` as `\u` escapes, so no
/// text inside can close the element.
pub fn script_json(value: &serde_json::Value) -> String {
    value
        .to_string()
        .replace('<', "\\u003c")
        .replace('>', "\\u003e")
        .replace('&', "\\u0026")
}

struct Writer<'a> {
    doc: &'a Document,
    charts: BTreeMap<&'a str, &'a Chart>,
    out: String,
}

impl Writer<'_> {
    fn inlines(&mut self, list: &[Inline]) {
        for i in list {
            self.inline(i);
        }
    }

    fn inline(&mut self, i: &Inline) {
        match i {
            Inline::Text(s) => self.out.push_str(&esc(s)),
            Inline::Strong(v) => {
                self.out.push_str("<strong>");
                self.inlines(v);
                self.out.push_str("</strong>");
            }
            Inline::Emph(v) => {
                self.out.push_str("<em>");
                self.inlines(v);
                self.out.push_str("</em>");
            }
            Inline::Code(s) => {
                let _ = write!(self.out, "<code>{}</code>", esc(s));
            }
            Inline::Math(m) => {
                self.out.push_str("<span class=\"math\">");
                self.math(&m.html);
                self.out.push_str("</span>");
            }
            Inline::Ref(id) => {
                let _ = write!(
                    self.out,
                    "<a href=\"#{}\">{}</a>",
                    esc(id),
                    esc(&self.doc.label(id))
                );
            }
            Inline::Cite(key) => {
                let short = reference(key).map_or(*key, |r| r.short);
                let _ = write!(
                    self.out,
                    "<a class=\"cite\" href=\"#ref-{}\">{}</a>",
                    esc(key),
                    esc(short)
                );
            }
            Inline::Span { id, content } => {
                let _ = write!(self.out, "<span id=\"{}\">", esc(id));
                self.inlines(content);
                self.out.push_str("</span>");
            }
            Inline::Widget(Widget::Slider {
                index,
                criterion,
                value,
                max,
                step,
            }) => {
                let _ = write!(
                    self.out,
                    "<input class=\"weight\" type=\"range\" min=\"0\" max=\"{max}\" step=\"{step}\" value=\"{value}\" data-index=\"{index}\" data-criterion=\"{c}\" aria-label=\"weight of {c}\">",
                    c = esc(criterion)
                );
            }
        }
    }

    fn math(&mut self, parts: &[MathPart]) {
        for p in parts {
            match p {
                MathPart::Markup(m) => self.out.push_str(m),
                MathPart::Value(v) => self.out.push_str(&esc(v)),
            }
        }
    }

    fn cell(&mut self, tag: &str, cell: &Cell, align: Align, screen_only: bool) {
        let mut classes = Vec::new();
        match align {
            Align::Left => classes.push("t"),
            Align::Center => classes.push("c"),
            Align::Right => {}
        }
        match cell.verdict {
            Some(true) => classes.push("ok"),
            Some(false) => classes.push("no"),
            None => {}
        }
        if screen_only {
            classes.push("noprint");
        }
        let _ = write!(self.out, "<{tag}");
        if let Some(id) = &cell.id {
            let _ = write!(self.out, " id=\"{}\"", esc(id));
        }
        if !classes.is_empty() {
            let _ = write!(self.out, " class=\"{}\"", classes.join(" "));
        }
        self.out.push('>');
        self.inlines(&cell.content);
        let _ = write!(self.out, "</{tag}>");
    }

    fn caption(&mut self, number: usize, caption: &[Inline]) {
        let _ = write!(self.out, "<caption><strong>Table {number}.</strong> ");
        self.inlines(caption);
        self.out.push_str("</caption>\n");
    }

    fn blocks(&mut self, blocks: &[Block]) {
        for b in blocks {
            self.block(b);
        }
    }

    fn block(&mut self, b: &Block) {
        match b {
            Block::Para(v) => {
                self.out.push_str("<p>");
                self.inlines(v);
                self.out.push_str("</p>\n");
            }
            Block::Note(v) => {
                self.out.push_str("<p class=\"note\">");
                self.inlines(v);
                self.out.push_str("</p>\n");
            }
            Block::List(items) => {
                self.out.push_str("<ul>\n");
                for item in items {
                    self.out.push_str("<li>");
                    self.inlines(item);
                    self.out.push_str("</li>\n");
                }
                self.out.push_str("</ul>\n");
            }
            Block::Table(tb) => {
                let _ = writeln!(self.out, "<table id=\"{}\">", esc(&tb.id));
                self.caption(tb.number, &tb.caption);
                self.out.push_str("<thead><tr>");
                for col in &tb.columns {
                    let header = Cell::new(col.header.clone());
                    self.cell("th", &header, col.align, col.screen_only);
                }
                self.out.push_str("</tr></thead>\n<tbody>\n");
                for r in &tb.rows {
                    let mut classes = Vec::new();
                    match r.kind {
                        RowKind::Fail => classes.push("fail"),
                        RowKind::Total => classes.push("total"),
                        RowKind::Body => {}
                    }
                    if r.screen_only {
                        classes.push("noprint");
                    }
                    if classes.is_empty() {
                        self.out.push_str("<tr>");
                    } else {
                        let _ = write!(self.out, "<tr class=\"{}\">", classes.join(" "));
                    }
                    for (cell, col) in r.cells.iter().zip(&tb.columns) {
                        self.cell("td", cell, col.align, col.screen_only);
                    }
                    self.out.push_str("</tr>\n");
                }
                self.out.push_str("</tbody>\n</table>\n");
            }
            Block::KeyValue(kv) => {
                let _ = writeln!(self.out, "<table class=\"kv\" id=\"{}\">", esc(&kv.id));
                self.caption(kv.number, &kv.caption);
                self.out.push_str("<tbody>\n");
                for (k, v) in &kv.rows {
                    self.out.push_str("<tr><th class=\"t\">");
                    self.inlines(k);
                    self.out.push_str("</th><td class=\"t\">");
                    self.inlines(v);
                    self.out.push_str("</td></tr>\n");
                }
                self.out.push_str("</tbody>\n</table>\n");
            }
            Block::Figure(f) => {
                let Some(chart) = self.charts.get(f.id.as_str()) else {
                    return;
                };
                let _ = write!(
                    self.out,
                    "<figure id=\"fig-{}\">\n{}\n<figcaption><strong>Figure {}. {}.</strong> ",
                    esc(&f.id),
                    chart.svg,
                    f.number,
                    esc(&f.title)
                );
                self.inlines(&f.caption);
                self.out.push_str("</figcaption>\n</figure>\n");
            }
            Block::Equation(e) => {
                self.out.push_str("<div class=\"eq\"><span class=\"math\">");
                self.math(&e.math.html);
                let _ = writeln!(
                    self.out,
                    "</span><span class=\"eqno\">({})</span></div>",
                    esc(&e.label())
                );
            }
            Block::Callout(cb) => {
                let kind = match cb.kind {
                    CalloutKind::Decision => "decision",
                    CalloutKind::Warning => "warning",
                    CalloutKind::Note => "notebox",
                };
                let _ = write!(
                    self.out,
                    "<div class=\"box {kind}\" id=\"{}\">\n<p class=\"boxtitle\">{}</p>\n",
                    esc(&cb.id),
                    esc(&cb.title)
                );
                self.blocks(&cb.blocks);
                self.out.push_str("</div>\n");
            }
            Block::Code(code) => {
                let _ = writeln!(
                    self.out,
                    "<details class=\"noprint\"><summary>{}</summary>\n<pre class=\"ron\">{}</pre>\n</details>",
                    esc(&code.summary),
                    esc(&code.text)
                );
            }
            Block::Columns(cols) => {
                self.out.push_str("<div class=\"grid2\">\n");
                for col in cols {
                    self.out.push_str("<div>\n");
                    self.blocks(col);
                    self.out.push_str("</div>\n");
                }
                self.out.push_str("</div>\n");
            }
            Block::Screen(inner) => {
                self.out.push_str("<div class=\"noprint\">\n");
                self.blocks(inner);
                self.out.push_str("</div>\n");
            }
            Block::References(list) => {
                self.out.push_str("<ol class=\"references\">\n");
                for r in list {
                    let _ = writeln!(
                        self.out,
                        "<li id=\"ref-{}\">{}</li>",
                        esc(r.key),
                        esc(r.entry)
                    );
                }
                self.out.push_str("</ol>\n");
            }
        }
    }

    fn section(&mut self, s: &Section, level: usize, major: bool) {
        if major {
            let _ = writeln!(self.out, "<section class=\"major\" id=\"{}\">", esc(&s.id));
            let _ = writeln!(self.out, "<h{level}>{}</h{level}>", esc(&s.heading()));
        } else {
            let _ = writeln!(
                self.out,
                "<h{level} id=\"{}\">{}</h{level}>",
                esc(&s.id),
                esc(&s.heading())
            );
        }
        self.blocks(&s.blocks);
        for sub in &s.subsections {
            self.section(sub, (level + 1).min(6), false);
        }
        if major {
            self.out.push_str("</section>\n");
        }
    }

    fn contents(&mut self, sections: &[Section]) {
        self.out.push_str("<ol>\n");
        for s in sections {
            let _ = write!(
                self.out,
                "<li><a href=\"#{}\">{}</a>",
                esc(&s.id),
                esc(&s.heading())
            );
            if !s.subsections.is_empty() {
                self.out.push_str("\n<ol>\n");
                for sub in &s.subsections {
                    let _ = writeln!(
                        self.out,
                        "<li><a href=\"#{}\">{}</a></li>",
                        esc(&sub.id),
                        esc(&sub.heading())
                    );
                }
                self.out.push_str("</ol>\n");
            }
            self.out.push_str("</li>\n");
        }
        self.out.push_str("</ol>\n");
    }
}

/// The body of the page: title, front matter, contents, sections, appendix.
pub fn body(doc: &Document, charts: &[Chart]) -> String {
    let mut w = Writer {
        doc,
        charts: charts.iter().map(|c| (c.id.as_str(), c)).collect(),
        out: String::new(),
    };
    let _ = writeln!(
        w.out,
        "<header>\n<h1>{}</h1>\n<p class=\"muted\">{}</p>\n</header>",
        esc(&doc.title),
        esc(&doc.subtitle)
    );
    w.blocks(&doc.top);
    for s in &doc.front {
        w.section(s, 2, true);
    }
    w.out
        .push_str("<nav class=\"toc\" id=\"contents\">\n<h2>Contents</h2>\n");
    w.contents(&doc.body);
    if !doc.appendix.is_empty() {
        w.out.push_str("<p class=\"tochead\">Appendix</p>\n");
        w.contents(&doc.appendix);
    }
    w.out.push_str("</nav>\n");
    for s in &doc.body {
        w.section(s, 2, true);
    }
    if !doc.appendix.is_empty() {
        w.out.push_str(
            "<div class=\"appendix\" id=\"appendix\">\n<h2 class=\"part\">Appendix</h2>\n</div>\n",
        );
        for s in &doc.appendix {
            w.section(s, 2, true);
        }
    }
    w.out
}

/// The scores the page's script recomputes with: concepts, the score matrix, the method.
pub fn scoring_data(result: &StudyResult) -> serde_json::Value {
    let sc = &result.scoring;
    serde_json::json!({
        "concepts": sc.concepts,
        "scores": sc.criteria.iter().map(|c| c.scores.clone()).collect::<Vec<_>>(),
        "method": sc.method,
        "decimals": super::chapters::score_decimals(sc.method),
    })
}

/// Render the page: the document's body in the page shell of `set`, with its style sheet
/// and script.
pub fn render(
    result: &StudyResult,
    doc: &Document,
    charts: &[Chart],
    set: &TemplateSet,
) -> Result<String, ReportError> {
    let part = |name: &str| {
        set.get(name)
            .map(str::to_string)
            .ok_or_else(|| ReportError::Internal(format!("no template {name}")))
    };
    let mut env = Environment::new();
    env.set_auto_escape_callback(|_| AutoEscape::Html);
    env.set_undefined_behavior(minijinja::UndefinedBehavior::Strict);
    env.set_debug(true);
    env.add_template_owned(HTML_SHELL, part(HTML_SHELL)?)
        .map_err(|e| template::template_error(set, &e))?;
    let tmpl = env
        .get_template(HTML_SHELL)
        .map_err(|e| template::template_error(set, &e))?;
    tmpl.render(minijinja::context! {
        title => doc.title,
        subtitle => doc.subtitle,
        generator => result.generator,
        css => minijinja::Value::from_safe_string(part(CSS)?),
        body => minijinja::Value::from_safe_string(body(doc, charts)),
        scoring_data => minijinja::Value::from_safe_string(script_json(&scoring_data(result))),
        scoring_js => minijinja::Value::from_safe_string(part(SCORING_JS)?),
    })
    .map_err(|e| template::template_error(set, &e))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_and_json_cannot_leave_their_element() {
        assert_eq!(
            esc("<b a=\"x\">&'</b>"),
            "&lt;b a=&quot;x&quot;&gt;&amp;&#39;&lt;/b&gt;"
        );
        let j = script_json(&serde_json::json!({"n": "</script><b>&"}));
        assert!(!j.contains('<') && !j.contains('>') && !j.contains('&'));
        let back: serde_json::Value = serde_json::from_str(&j).unwrap();
        assert_eq!(back["n"], "</script><b>&");
    }
}
