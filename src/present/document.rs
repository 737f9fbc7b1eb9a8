//! A typed document: sections, blocks and inlines that the report's words are written into
//! once (by the report's chapters, [`crate::report::chapters`]) and that two small renderers
//! turn into HTML and Typst.
//!
//! Text is data, never markup: every [`Inline::Text`] is escaped by the HTML renderer and
//! handed to Typst as a value. The only markup in a document is the math of equations,
//! [`MathPart::Markup`], which is `&'static str` so that it can only come from this
//! program's source, never from a study; the numbers inside an equation are
//! [`MathPart::Value`]s.
//!
//! [`Document::finish`] numbers the sections (1, 1.1, …; the appendix A, B, …), the tables
//! and the figures in document order, checks that every id is unique and plain
//! (`[a-z0-9_-]`), that every cross-reference and citation resolves, and appends the
//! references list of the sources cited.

use std::collections::{BTreeMap, BTreeSet};

/// One source the report cites.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Reference {
    /// the key a [`Inline::Cite`] names
    pub key: &'static str,
    /// the short form in the text ("Johancsik et al. 1984")
    pub short: &'static str,
    /// the entry of the references list
    pub entry: &'static str,
}

/// Every source the report can cite, in the order of the references list. Add a source
/// here and cite it with [`cite`]; only the sources a document cites are listed in it.
pub const REFERENCES: &[Reference] = &[
    Reference {
        key: "skrettingland2020",
        short: "Skrettingland 2020",
        entry: "Karsten Skrettingland: Mitigating Axial Stick-Slip During Connections on a Floating Vessel. Master's thesis in Petroleumsfag, Department of Geoscience and Petroleum, Norwegian University of Science and Technology (NTNU), June 2020.",
    },
    Reference {
        key: "johancsik1984",
        short: "Johancsik et al. 1984",
        entry: "C. A. Johancsik, D. B. Friesen, R. Dawson: Torque and Drag in Directional Wells – Prediction and Measurement. Journal of Petroleum Technology 36(6), 987–992, 1984 (SPE-11380-PA).",
    },
    Reference {
        key: "dareing1968",
        short: "Dareing & Livesay 1968",
        entry: "D. W. Dareing, B. J. Livesay: Longitudinal and Angular Drill-String Vibrations With Damping. Journal of Engineering for Industry 90(4), 671–679, 1968.",
    },
    Reference {
        key: "karnopp1985",
        short: "Karnopp 1985",
        entry: "D. Karnopp: Computer Simulation of Stick-Slip Friction in Mechanical Dynamic Systems. Journal of Dynamic Systems, Measurement, and Control 107(1), 100–103, 1985.",
    },
    Reference {
        key: "hasselmann1973",
        short: "Hasselmann et al. 1973",
        entry: "K. Hasselmann et al.: Measurements of Wind-Wave Growth and Swell Decay during the Joint North Sea Wave Project (JONSWAP). Ergänzungsheft zur Deutschen Hydrographischen Zeitschrift, Reihe A (8), Nr. 12, 1973.",
    },
    Reference {
        key: "hwang1981",
        short: "Hwang & Yoon 1981",
        entry: "C.-L. Hwang, K. Yoon: Multiple Attribute Decision Making: Methods and Applications. Lecture Notes in Economics and Mathematical Systems 186, Springer, Berlin, 1981.",
    },
    Reference {
        key: "saaty1980",
        short: "Saaty 1980",
        entry: "T. L. Saaty: The Analytic Hierarchy Process. McGraw-Hill, New York, 1980.",
    },
    Reference {
        key: "navidrill2016",
        short: "Baker Hughes 2016",
        entry: "Baker Hughes: Navi-Drill Motor Handbook. Baker Hughes, Houston, 2016 (motor performance data, as in the thesis's appendix E).",
    },
    Reference {
        key: "nov12p160",
        short: "NOV 12-P-160",
        entry: "National Oilwell Varco (NOV): 12-P-160 Triplex Mud Pump brochure, performance data (liners, pressure and flow, as in the thesis's appendix E).",
    },
];

/// A reference by key.
pub fn reference(key: &str) -> Option<&'static Reference> {
    REFERENCES.iter().find(|r| r.key == key)
}

/// A piece of math as written for Typst or for HTML: markup from this program and values.
#[derive(Clone, Debug, PartialEq)]
pub enum MathPart {
    /// Typst math or HTML written in this program's source
    Markup(&'static str),
    /// a number or name, written as text (escaped in HTML, a value in Typst)
    Value(String),
}

/// Math in both forms: Typst math (inside `$ … $`) and HTML.
#[derive(Clone, Debug, PartialEq)]
pub struct Math {
    pub typst: Vec<MathPart>,
    pub html: Vec<MathPart>,
}

impl Math {
    /// Math without values.
    pub fn plain(typst: &'static str, html: &'static str) -> Math {
        Math {
            typst: vec![MathPart::Markup(typst)],
            html: vec![MathPart::Markup(html)],
        }
    }
}

/// An interactive element of the page; print and PDF leave it out.
#[derive(Clone, Debug, PartialEq)]
pub enum Widget {
    /// a weight slider of the scoring table
    Slider {
        index: usize,
        criterion: String,
        value: f64,
        max: f64,
        step: f64,
    },
}

/// Running text.
#[derive(Clone, Debug, PartialEq)]
pub enum Inline {
    Text(String),
    Strong(Vec<Inline>),
    Emph(Vec<Inline>),
    Code(String),
    Math(Math),
    /// "Figure 3", "Table 5", "section 4.2", "appendix A": the numbered label of an id
    Ref(String),
    /// a source of [`REFERENCES`] by key
    Cite(&'static str),
    /// text with an id the page's script reads or fills (HTML only; elsewhere its content)
    Span {
        id: String,
        content: Vec<Inline>,
    },
    Widget(Widget),
}

/// Text.
pub fn t(s: impl Into<String>) -> Inline {
    Inline::Text(s.into())
}

/// Bold text.
pub fn strong(s: impl Into<String>) -> Inline {
    Inline::Strong(vec![t(s)])
}

/// Italic text.
pub fn emph(s: impl Into<String>) -> Inline {
    Inline::Emph(vec![t(s)])
}

/// Monospaced text (a key, a file name, a command).
pub fn code(s: impl Into<String>) -> Inline {
    Inline::Code(s.into())
}

/// Inline math without values.
pub fn math(typst: &'static str, html: &'static str) -> Inline {
    Inline::Math(Math::plain(typst, html))
}

/// A cross-reference to the section, table or figure `id`.
pub fn xref(id: impl Into<String>) -> Inline {
    Inline::Ref(id.into())
}

/// A citation of the source `key` of [`REFERENCES`].
pub fn cite(key: &'static str) -> Inline {
    Inline::Cite(key)
}

/// A figure of the thesis, named so that it is never confused with this report's own.
pub fn thesis_figure(n: &str) -> Inline {
    t(format!("thesis Fig. {n}"))
}

/// How a table column aligns.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Align {
    Left,
    Right,
    Center,
}

/// A table column.
#[derive(Clone, Debug, PartialEq)]
pub struct Column {
    pub header: Vec<Inline>,
    pub align: Align,
    /// long text that wraps (takes the free width in print)
    pub wrap: bool,
    /// on screen only (the page's sliders)
    pub screen_only: bool,
}

/// A left-aligned text column.
pub fn text_col(header: &str) -> Column {
    Column {
        header: vec![t(header)],
        align: Align::Left,
        wrap: false,
        screen_only: false,
    }
}

/// A right-aligned number column.
pub fn num_col(header: impl Into<String>) -> Column {
    Column {
        header: vec![t(header)],
        align: Align::Right,
        wrap: false,
        screen_only: false,
    }
}

/// A left-aligned column of long text that wraps.
pub fn wrap_col(header: &str) -> Column {
    Column {
        header: vec![t(header)],
        align: Align::Left,
        wrap: true,
        screen_only: false,
    }
}

/// What a row is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RowKind {
    Body,
    /// a failed check or a disagreeing number: shown in the warning colour
    Fail,
    /// a total or result row: shown bold
    Total,
}

/// A table cell.
#[derive(Clone, Debug, PartialEq)]
pub struct Cell {
    pub content: Vec<Inline>,
    /// a yes/no verdict: coloured as pass or fail
    pub verdict: Option<bool>,
    /// an id the page's script reads or fills
    pub id: Option<String>,
}

impl Cell {
    pub fn new(content: Vec<Inline>) -> Cell {
        Cell {
            content,
            verdict: None,
            id: None,
        }
    }
    pub fn with_id(mut self, id: impl Into<String>) -> Cell {
        self.id = Some(id.into());
        self
    }
}

/// A text cell.
pub fn c(s: impl Into<String>) -> Cell {
    Cell::new(vec![t(s)])
}

/// An empty cell.
pub fn empty() -> Cell {
    Cell::new(Vec::new())
}

/// A yes/no cell, coloured.
pub fn verdict(pass: bool) -> Cell {
    Cell {
        content: vec![t(if pass { "yes" } else { "no" })],
        verdict: Some(pass),
        id: None,
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    pub cells: Vec<Cell>,
    pub kind: RowKind,
    /// on screen only (the page's live scores)
    pub screen_only: bool,
}

/// A body row.
pub fn row(cells: Vec<Cell>) -> Row {
    Row {
        cells,
        kind: RowKind::Body,
        screen_only: false,
    }
}

/// A numbered table with a caption.
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    pub id: String,
    pub caption: Vec<Inline>,
    pub columns: Vec<Column>,
    pub rows: Vec<Row>,
    /// set by [`Document::finish`]
    pub number: usize,
}

impl Table {
    pub fn new(id: &str, caption: Vec<Inline>, columns: Vec<Column>) -> Table {
        Table {
            id: id.to_string(),
            caption,
            columns,
            rows: Vec::new(),
            number: 0,
        }
    }
    pub fn push(&mut self, cells: Vec<Cell>) {
        self.rows.push(row(cells));
    }
    pub fn push_row(&mut self, r: Row) {
        self.rows.push(r);
    }
}

/// Two columns of names and values, numbered as a table.
#[derive(Clone, Debug, PartialEq)]
pub struct KeyValue {
    pub id: String,
    pub caption: Vec<Inline>,
    pub rows: Vec<(Vec<Inline>, Vec<Inline>)>,
    /// set by [`Document::finish`]
    pub number: usize,
}

/// A chart of the report (`charts::Chart` by id) with its caption, numbered.
#[derive(Clone, Debug, PartialEq)]
pub struct Figure {
    /// the chart's id
    pub id: String,
    pub title: String,
    pub caption: Vec<Inline>,
    /// set by [`Document::finish`]
    pub number: usize,
}

/// A display equation with its number in the thesis ("5.17") or a name ("exact").
#[derive(Clone, Debug, PartialEq)]
pub struct Equation {
    pub tag: String,
    pub math: Math,
}

impl Equation {
    /// What stands beside the equation: "eq. 5.17" for a number, the name otherwise.
    pub fn label(&self) -> String {
        if self.tag.starts_with(|c: char| c.is_ascii_digit()) {
            format!("eq. {}", self.tag)
        } else {
            self.tag.clone()
        }
    }
}

/// What a box says.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CalloutKind {
    /// the answer, a recommendation
    Decision,
    /// something the reader must not miss: a value outside its range, a model outside its
    /// validity
    Warning,
    Note,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Callout {
    pub id: String,
    pub kind: CalloutKind,
    pub title: String,
    pub blocks: Vec<Block>,
}

/// Preformatted text (the study file as read).
#[derive(Clone, Debug, PartialEq)]
pub struct CodeBlock {
    pub summary: String,
    pub text: String,
}

#[derive(Clone, Debug, PartialEq)]
pub enum Block {
    Para(Vec<Inline>),
    /// a note in smaller, muted type
    Note(Vec<Inline>),
    List(Vec<Vec<Inline>>),
    Table(Table),
    KeyValue(KeyValue),
    Figure(Figure),
    Equation(Equation),
    Callout(Callout),
    Code(CodeBlock),
    /// blocks side by side (two on a line on a wide page)
    Columns(Vec<Vec<Block>>),
    /// on screen only (the page's interactive parts and their instructions)
    Screen(Vec<Block>),
    /// the references list (appended by [`Document::finish`])
    References(Vec<Reference>),
}

/// A section, or a subsection of one.
#[derive(Clone, Debug, PartialEq)]
pub struct Section {
    pub id: String,
    pub title: String,
    /// "4", "4.2", "A", "A.1"; set by [`Document::finish`]
    pub number: String,
    pub blocks: Vec<Block>,
    pub subsections: Vec<Section>,
}

impl Section {
    pub fn new(id: &str, title: impl Into<String>) -> Section {
        Section {
            id: id.to_string(),
            title: title.into(),
            number: String::new(),
            blocks: Vec::new(),
            subsections: Vec::new(),
        }
    }
    pub fn push(&mut self, b: Block) {
        self.blocks.push(b);
    }
    pub fn para(&mut self, inlines: Vec<Inline>) {
        self.blocks.push(Block::Para(inlines));
    }
    pub fn sub(&mut self, s: Section) {
        self.subsections.push(s);
    }
    /// "4.2 Windows"
    pub fn heading(&self) -> String {
        if self.number.is_empty() {
            self.title.clone()
        } else {
            format!("{} {}", self.number, self.title)
        }
    }
}

/// The whole report.
#[derive(Clone, Debug, PartialEq)]
pub struct Document {
    pub title: String,
    pub subtitle: String,
    /// right under the title, before everything else: the warnings
    pub top: Vec<Block>,
    /// before the contents, unnumbered: the executive summary
    pub front: Vec<Section>,
    pub body: Vec<Section>,
    pub appendix: Vec<Section>,
    /// id → "Figure 3", "Table 5", "section 4.2", "appendix A"; set by [`Document::finish`]
    pub labels: BTreeMap<String, String>,
}

/// Is `id` plain enough to be an HTML id and a Typst label as it is?
pub fn plain_id(id: &str) -> bool {
    !id.is_empty()
        && id.starts_with(|c: char| c.is_ascii_lowercase())
        && id
            .chars()
            .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_' || c == '-')
}

fn letters(k: usize) -> String {
    // A … Z, then AA, AB, …
    let mut k = k;
    let mut s = String::new();
    loop {
        s.insert(0, (b'A' + (k % 26) as u8) as char);
        if k < 26 {
            break;
        }
        k = k / 26 - 1;
    }
    s
}

struct Numbering {
    tables: usize,
    figures: usize,
    labels: BTreeMap<String, String>,
    problems: Vec<String>,
}

impl Numbering {
    fn label(&mut self, id: &str, label: String) {
        if !plain_id(id) {
            self.problems
                .push(format!("id {id:?} is not [a-z][a-z0-9_-]*"));
        }
        if self.labels.insert(id.to_string(), label).is_some() {
            self.problems.push(format!("id {id:?} is used twice"));
        }
    }

    fn blocks(&mut self, blocks: &mut [Block]) {
        for b in blocks {
            match b {
                Block::Table(tb) => {
                    self.tables += 1;
                    tb.number = self.tables;
                    let (id, n) = (tb.id.clone(), self.tables);
                    self.label(&id, format!("Table {n}"));
                    let width = tb.columns.len();
                    for (k, r) in tb.rows.iter().enumerate() {
                        if r.cells.len() != width {
                            self.problems.push(format!(
                                "table {id}: row {} has {} cells for {width} columns",
                                k + 1,
                                r.cells.len()
                            ));
                        }
                    }
                }
                Block::KeyValue(kv) => {
                    self.tables += 1;
                    kv.number = self.tables;
                    let (id, n) = (kv.id.clone(), self.tables);
                    self.label(&id, format!("Table {n}"));
                }
                Block::Figure(f) => {
                    self.figures += 1;
                    f.number = self.figures;
                    let (id, n) = (format!("fig-{}", f.id), self.figures);
                    self.label(&id, format!("Figure {n}"));
                }
                Block::Callout(cb) => {
                    let id = cb.id.clone();
                    self.label(&id, cb.title.clone());
                    self.blocks(&mut cb.blocks);
                }
                Block::Columns(cols) => {
                    for col in cols {
                        self.blocks(col);
                    }
                }
                Block::Screen(inner) => self.blocks(inner),
                _ => {}
            }
        }
    }

    fn section(&mut self, s: &mut Section, number: String, word: &str) {
        s.number = number.clone();
        let id = s.id.clone();
        if number.is_empty() {
            self.label(&id, s.title.clone());
        } else {
            self.label(&id, format!("{word} {number}"));
        }
        self.blocks(&mut s.blocks);
        for (k, sub) in s.subsections.iter_mut().enumerate() {
            let n = if number.is_empty() {
                String::new()
            } else {
                format!("{number}.{}", k + 1)
            };
            self.section(sub, n, word);
        }
    }
}

/// Every inline of a block list, depth first.
fn visit_inlines<'a>(blocks: &'a [Block], out: &mut Vec<&'a Inline>) {
    fn inl<'a>(list: &'a [Inline], out: &mut Vec<&'a Inline>) {
        for i in list {
            out.push(i);
            match i {
                Inline::Strong(v) | Inline::Emph(v) => inl(v, out),
                Inline::Span { content, .. } => inl(content, out),
                _ => {}
            }
        }
    }
    for b in blocks {
        match b {
            Block::Para(v) | Block::Note(v) => inl(v, out),
            Block::List(items) => items.iter().for_each(|v| inl(v, out)),
            Block::Table(tb) => {
                inl(&tb.caption, out);
                for col in &tb.columns {
                    inl(&col.header, out);
                }
                for r in &tb.rows {
                    for cell in &r.cells {
                        inl(&cell.content, out);
                    }
                }
            }
            Block::KeyValue(kv) => {
                inl(&kv.caption, out);
                for (k, v) in &kv.rows {
                    inl(k, out);
                    inl(v, out);
                }
            }
            Block::Figure(f) => inl(&f.caption, out),
            Block::Callout(cb) => visit_inlines(&cb.blocks, out),
            Block::Columns(cols) => cols.iter().for_each(|col| visit_inlines(col, out)),
            Block::Screen(inner) => visit_inlines(inner, out),
            Block::Equation(_) | Block::Code(_) | Block::References(_) => {}
        }
    }
}

fn section_inlines<'a>(s: &'a Section, out: &mut Vec<&'a Inline>) {
    visit_inlines(&s.blocks, out);
    for sub in &s.subsections {
        section_inlines(sub, out);
    }
}

impl Document {
    pub fn new(title: impl Into<String>, subtitle: impl Into<String>) -> Document {
        Document {
            title: title.into(),
            subtitle: subtitle.into(),
            top: Vec::new(),
            front: Vec::new(),
            body: Vec::new(),
            appendix: Vec::new(),
            labels: BTreeMap::new(),
        }
    }

    /// Every inline of the document, in order.
    pub fn inlines(&self) -> Vec<&Inline> {
        let mut out = Vec::new();
        visit_inlines(&self.top, &mut out);
        for s in self.front.iter().chain(&self.body).chain(&self.appendix) {
            section_inlines(s, &mut out);
        }
        out
    }

    /// Number the sections, tables and figures, append the references list of the sources
    /// cited (as the last body section, id `references`), and check the whole: unique
    /// plain ids, every cross-reference and citation resolvable, every table row as wide
    /// as its header. The error lists every problem.
    pub fn finish(mut self) -> Result<Document, String> {
        let cited: BTreeSet<&'static str> = self
            .inlines()
            .into_iter()
            .filter_map(|i| match i {
                Inline::Cite(k) => Some(*k),
                _ => None,
            })
            .collect();
        let mut problems = Vec::new();
        for k in &cited {
            if reference(k).is_none() {
                problems.push(format!("citation of an unknown source {k:?}"));
            }
        }
        let listed: Vec<Reference> = REFERENCES
            .iter()
            .filter(|r| cited.contains(r.key))
            .copied()
            .collect();
        if !listed.is_empty() {
            let mut refs = Section::new("references", "References");
            refs.push(Block::References(listed));
            self.body.push(refs);
        }
        let mut n = Numbering {
            tables: 0,
            figures: 0,
            labels: BTreeMap::new(),
            problems,
        };
        n.blocks(&mut self.top);
        for s in self.front.iter_mut() {
            n.section(s, String::new(), "section");
        }
        for (k, s) in self.body.iter_mut().enumerate() {
            let number = if s.id == "references" {
                String::new()
            } else {
                (k + 1).to_string()
            };
            n.section(s, number, "section");
        }
        for (k, s) in self.appendix.iter_mut().enumerate() {
            n.section(s, letters(k), "appendix");
        }
        for r in REFERENCES.iter().filter(|r| cited.contains(r.key)) {
            n.label(&format!("ref-{}", r.key), r.short.to_string());
        }
        let labels = n.labels;
        let mut problems = n.problems;
        for i in self.inlines() {
            match i {
                Inline::Ref(id) if !labels.contains_key(id) => {
                    problems.push(format!("reference to an unknown id {id:?}"))
                }
                Inline::Span { id, .. } if !plain_id(id) => {
                    problems.push(format!("span id {id:?} is not plain"))
                }
                _ => {}
            }
        }
        if problems.is_empty() {
            self.labels = labels;
            Ok(self)
        } else {
            Err(format!("the report document: {}", problems.join("; ")))
        }
    }

    /// The label of a cross-reference ("Table 5"), or the id when it does not resolve.
    pub fn label(&self, id: &str) -> String {
        self.labels.get(id).cloned().unwrap_or_else(|| id.into())
    }

    /// Every table of the document (key-value tables as (id, number)), in order.
    pub fn tables(&self) -> Vec<(String, usize)> {
        fn walk(blocks: &[Block], out: &mut Vec<(String, usize)>) {
            for b in blocks {
                match b {
                    Block::Table(t) => out.push((t.id.clone(), t.number)),
                    Block::KeyValue(k) => out.push((k.id.clone(), k.number)),
                    Block::Callout(cb) => walk(&cb.blocks, out),
                    Block::Columns(cols) => cols.iter().for_each(|c| walk(c, out)),
                    Block::Screen(inner) => walk(inner, out),
                    _ => {}
                }
            }
        }
        fn sec(s: &Section, out: &mut Vec<(String, usize)>) {
            walk(&s.blocks, out);
            s.subsections.iter().for_each(|x| sec(x, out));
        }
        let mut out = Vec::new();
        walk(&self.top, &mut out);
        for s in self.front.iter().chain(&self.body).chain(&self.appendix) {
            sec(s, &mut out);
        }
        out
    }

    /// The plain text of every inline (no markup), runs of white space as one space, for
    /// tests and searches.
    pub fn plain_text(&self) -> String {
        let mut out = String::new();
        for i in self.inlines() {
            match i {
                Inline::Text(s) | Inline::Code(s) => {
                    out.push_str(s);
                    out.push(' ');
                }
                Inline::Ref(id) => {
                    out.push_str(&self.label(id));
                    out.push(' ');
                }
                Inline::Cite(k) => {
                    out.push_str(reference(k).map_or(*k, |r| r.short));
                    out.push(' ');
                }
                _ => {}
            }
        }
        out.split_whitespace().collect::<Vec<_>>().join(" ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn doc() -> Document {
        let mut d = Document::new("T", "s");
        let mut a = Section::new("intro", "Intro");
        a.para(vec![
            t("see "),
            xref("tab-a"),
            t(" and "),
            xref("fig-heave"),
        ]);
        let mut tb = Table::new("tab-a", vec![t("A table.")], vec![text_col("x")]);
        tb.push(vec![c("1")]);
        a.push(Block::Table(tb));
        let mut sub = Section::new("intro-sub", "Sub");
        sub.push(Block::Figure(Figure {
            id: "heave".into(),
            title: "Heave".into(),
            caption: vec![cite("karnopp1985")],
            number: 0,
        }));
        a.sub(sub);
        d.body.push(a);
        let mut app = Section::new("app", "Long tables");
        app.push(Block::KeyValue(KeyValue {
            id: "kv".into(),
            caption: vec![t("kv")],
            rows: vec![],
            number: 0,
        }));
        d.appendix.push(app);
        d
    }

    #[test]
    fn numbers_sections_tables_and_figures_in_document_order() {
        let d = doc().finish().unwrap();
        assert_eq!(d.body[0].number, "1");
        assert_eq!(d.body[0].subsections[0].number, "1.1");
        assert_eq!(d.appendix[0].number, "A");
        assert_eq!(d.label("tab-a"), "Table 1");
        assert_eq!(d.label("kv"), "Table 2");
        assert_eq!(d.label("fig-heave"), "Figure 1");
        assert_eq!(d.label("intro-sub"), "section 1.1");
        assert_eq!(d.label("app"), "appendix A");
        // the one cited source is listed, last in the body, unnumbered
        let refs = d.body.last().unwrap();
        assert_eq!(refs.id, "references");
        assert_eq!(refs.number, "");
        assert_eq!(
            refs.blocks,
            vec![Block::References(vec![*reference("karnopp1985").unwrap()])]
        );
        assert!(d.plain_text().contains("see Table 1 and Figure 1"));
    }

    #[test]
    fn a_broken_document_names_every_problem() {
        let mut d = doc();
        d.body[0].para(vec![xref("nowhere"), cite("nobody2000")]);
        d.body[0].push(Block::Table(Table::new("Bad Id", vec![], vec![])));
        d.body[0].push(Block::Table(Table::new("tab-a", vec![], vec![])));
        let mut wide = Table::new("wide", vec![], vec![text_col("a"), text_col("b")]);
        wide.push(vec![c("only one")]);
        d.body[0].push(Block::Table(wide));
        let e = d.finish().unwrap_err();
        for needle in [
            "\"nowhere\"",
            "\"nobody2000\"",
            "\"Bad Id\"",
            "\"tab-a\" is used twice",
            "row 1 has 1 cells for 2 columns",
        ] {
            assert!(e.contains(needle), "{needle}: {e}");
        }
    }

    #[test]
    fn appendix_letters() {
        assert_eq!(letters(0), "A");
        assert_eq!(letters(25), "Z");
        assert_eq!(letters(26), "AA");
    }

    #[test]
    fn every_reference_key_is_plain_and_unique() {
        let keys: BTreeSet<&str> = REFERENCES.iter().map(|r| r.key).collect();
        assert_eq!(keys.len(), REFERENCES.len());
        assert!(REFERENCES
            .iter()
            .all(|r| plain_id(&format!("ref-{}", r.key))));
    }
}
