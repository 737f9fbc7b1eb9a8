//! The chapters' block markup: what a chapter template renders to, parsed into the
//! [`Document`](crate::present::document::Document)'s sections and blocks.
//!
//! A small, Markdown-like markup, line by line:
//!
//! | line | block |
//! |---|---|
//! | `# Title [#id]`, `## …`, `### …` | a section, a subsection, a sub-subsection (the id is optional; without it the title's words make one; `[#{{ value }}]` takes it from a value that is an id) |
//! | text lines, up to a blank line | a paragraph |
//! | `- item`, continued by the text lines after it | a list item; consecutive items are one list |
//! | a line holding only `table("id")`, `figure("id", "Title")` or `equation("id")` | the block the chapter's Rust built |
//! | `: caption` right after a table or figure | its caption (several lines are joined) |
//! | `::: decision [#id] Title` … `:::` (also `warning`, `notebox`) | a titled box |
//! | `::: note` … `:::` | its paragraphs in smaller, muted type |
//! | `::: screen` … `:::` | on screen only (left out of print and PDF) |
//! | `::: columns` … `:::` | each block inside side by side |
//! | `%title …`, `%subtitle …` | the document's title and subtitle |
//!
//! Inside a paragraph, item, caption: `**strong**`, `*emphasis*`, `` `code` ``, and the
//! inline functions `ref("id")`, `cite("key")`, `math("…")`, `span("id", …)`. A backslash
//! makes the character after it plain text (`\*`).
//!
//! **Text is data, never markup.** A value a template writes (`{{ inputs.name }}`, a
//! filter's number) reaches the markup between two private-use characters
//! ([`literal`]) and is text whatever it contains: a study named `# *<script>*` is a
//! heading of nobody and bold of nothing. The template functions write a private-use
//! token too ([`placed`]), the index of what they placed, so no text can fake one.

use std::collections::BTreeMap;

use crate::present::document::{Block, Inline, Section};

mod blocks;

pub use blocks::parse;

/// Opens and closes a value written by the template: text, whatever it holds.
pub const LITERAL_OPEN: char = '\u{E000}';
pub const LITERAL_CLOSE: char = '\u{E001}';
/// Opens and closes the index of something a template function placed.
pub const PLACED_OPEN: char = '\u{E002}';
pub const PLACED_CLOSE: char = '\u{E003}';

fn sentinel(c: char) -> bool {
    matches!(c, LITERAL_OPEN | LITERAL_CLOSE | PLACED_OPEN | PLACED_CLOSE)
}

/// `text` as a value in the markup: plain text whatever characters it holds.
pub fn literal(text: &str) -> String {
    let mut out = String::with_capacity(text.len() + 6);
    out.push(LITERAL_OPEN);
    out.extend(text.chars().filter(|c| !sentinel(*c)));
    out.push(LITERAL_CLOSE);
    out
}

/// The token of the `index`-th thing placed by a template function.
pub fn placed(index: usize) -> String {
    format!("{PLACED_OPEN}{index}{PLACED_CLOSE}")
}

/// What a template function placed.
#[derive(Clone, Debug, PartialEq)]
pub enum Placed {
    /// a table, key-value table or equation of the chapter, by id
    Block(String),
    /// a chart of the chapter, by id, with its title
    Figure { id: String, title: String },
    /// a cross-reference, citation, piece of math or span
    Inline(Inline),
}

/// The blocks a chapter built, by id; `None` is a block the chapter knows but has not
/// built for this study (it places nothing).
#[derive(Debug, Default)]
pub struct Built {
    pub blocks: BTreeMap<String, Option<Block>>,
    /// the charts drawn, by id (`None`: known, not drawn for this study)
    pub figures: BTreeMap<String, bool>,
}

/// A chapter's rendered text, parsed.
#[derive(Debug, Default, PartialEq)]
pub struct Parsed {
    pub title: Option<String>,
    pub subtitle: Option<String>,
    /// the blocks before the first heading
    pub blocks: Vec<Block>,
    pub sections: Vec<Section>,
}

#[derive(Clone, Debug, PartialEq)]
enum Seg {
    Text(String),
    Literal(String),
    Placed(usize),
}

#[derive(Debug)]
struct Line {
    number: usize,
    segs: Vec<Seg>,
}

impl Line {
    /// The line's leading markup text, left-trimmed, when it starts with markup.
    fn head(&self) -> Option<&str> {
        for s in &self.segs {
            match s {
                Seg::Text(t) if t.trim().is_empty() => continue,
                Seg::Text(t) => return Some(t.trim_start()),
                _ => return None,
            }
        }
        None
    }

    fn blank(&self) -> bool {
        self.segs
            .iter()
            .all(|s| matches!(s, Seg::Text(t) if t.trim().is_empty()))
    }

    /// The segments after the leading markup `prefix` (which [`Line::head`] starts with).
    fn after(&self, prefix: &str) -> Vec<Seg> {
        let mut out = Vec::new();
        let mut done = false;
        for s in &self.segs {
            match s {
                Seg::Text(t) if !done && t.trim().is_empty() => {}
                Seg::Text(t) if !done => {
                    done = true;
                    let rest = t.trim_start().strip_prefix(prefix).unwrap_or(t);
                    if !rest.is_empty() {
                        out.push(Seg::Text(rest.to_string()));
                    }
                }
                other => {
                    done = true;
                    out.push(other.clone());
                }
            }
        }
        out
    }

    /// The one placed index on an otherwise blank line.
    fn only_placed(&self) -> Option<usize> {
        let mut found = None;
        for s in &self.segs {
            match s {
                Seg::Text(t) if t.trim().is_empty() => {}
                Seg::Placed(i) if found.is_none() => found = Some(*i),
                _ => return None,
            }
        }
        found
    }
}

/// Split `text` into lines of segments; a newline inside a value does not end a line.
fn lines(text: &str) -> Result<Vec<Line>, String> {
    let mut out = Vec::new();
    let mut segs = Vec::new();
    let mut buf = String::new();
    let mut number = 1;
    let mut chars = text.chars();
    let flush = |buf: &mut String, segs: &mut Vec<Seg>| {
        if !buf.is_empty() {
            segs.push(Seg::Text(std::mem::take(buf)));
        }
    };
    while let Some(c) = chars.next() {
        match c {
            LITERAL_OPEN => {
                flush(&mut buf, &mut segs);
                let mut value = String::new();
                loop {
                    match chars.next() {
                        Some(LITERAL_CLOSE) => break,
                        Some(ch) => value.push(ch),
                        None => return Err(format!("line {number}: a value is not closed")),
                    }
                }
                segs.push(Seg::Literal(value));
            }
            PLACED_OPEN => {
                flush(&mut buf, &mut segs);
                let mut digits = String::new();
                loop {
                    match chars.next() {
                        Some(PLACED_CLOSE) => break,
                        Some(ch) => digits.push(ch),
                        None => return Err(format!("line {number}: a placed block is not closed")),
                    }
                }
                let index = digits
                    .parse()
                    .map_err(|_| format!("line {number}: a broken placed block"))?;
                segs.push(Seg::Placed(index));
            }
            LITERAL_CLOSE | PLACED_CLOSE => {
                return Err(format!("line {number}: a stray private-use character"))
            }
            '\\' => match chars.next() {
                Some('\n') => {
                    // a backslash at the end of a line joins the next line to it
                    number += 1;
                }
                Some(ch) => {
                    flush(&mut buf, &mut segs);
                    segs.push(Seg::Literal(ch.to_string()));
                }
                None => buf.push('\\'),
            },
            '\n' => {
                flush(&mut buf, &mut segs);
                out.push(Line {
                    number,
                    segs: std::mem::take(&mut segs),
                });
                number += 1;
            }
            _ => buf.push(c),
        }
    }
    flush(&mut buf, &mut segs);
    out.push(Line { number, segs });
    Ok(out)
}

/// The plain text of segments (a heading, a title): markup and values alike.
fn plain(segs: &[Seg], placed: &[Placed], line: usize) -> Result<String, String> {
    let mut out = String::new();
    for s in segs {
        match s {
            Seg::Text(t) => out.push_str(t),
            Seg::Literal(t) => out.push_str(t),
            Seg::Placed(i) => {
                return Err(format!(
                    "line {line}: {} cannot stand in a heading or a title",
                    describe(placed.get(*i))
                ))
            }
        }
    }
    Ok(out.split_whitespace().collect::<Vec<_>>().join(" "))
}

fn describe(p: Option<&Placed>) -> String {
    match p {
        Some(Placed::Block(id)) => format!("the block {id:?}"),
        Some(Placed::Figure { id, .. }) => format!("the figure {id:?}"),
        Some(Placed::Inline(i)) => format!("{i:?}"),
        None => "an unknown placed block".into(),
    }
}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Mark {
    Root,
    Strong,
    Emph,
}

/// Running text: `**strong**`, `*emphasis*`, `` `code` ``, values and placed inlines.
fn inlines(segs: &[Seg], placed: &[Placed], line: usize) -> Result<Vec<Inline>, String> {
    let mut frames: Vec<(Mark, Vec<Inline>)> = vec![(Mark::Root, Vec::new())];
    let mut code: Option<String> = None;
    fn push_text(frames: &mut [(Mark, Vec<Inline>)], s: &str) {
        let Some((_, list)) = frames.last_mut() else {
            return;
        };
        if let Some(Inline::Text(t)) = list.last_mut() {
            t.push_str(s);
        } else {
            list.push(Inline::Text(s.to_string()));
        }
    }
    fn toggle(frames: &mut Vec<(Mark, Vec<Inline>)>, mark: Mark) {
        if frames.last().is_some_and(|f| f.0 == mark) {
            if let Some((m, content)) = frames.pop() {
                let inline = match m {
                    Mark::Strong => Inline::Strong(content),
                    _ => Inline::Emph(content),
                };
                if let Some((_, list)) = frames.last_mut() {
                    list.push(inline);
                }
            }
        } else {
            frames.push((mark, Vec::new()));
        }
    }
    // a run of white space in the markup, written as one space before what follows it
    let mut space = false;
    for s in segs {
        match s {
            Seg::Literal(t) => match &mut code {
                Some(c) => c.push_str(t),
                None => {
                    if std::mem::take(&mut space) {
                        push_text(&mut frames, " ");
                    }
                    push_text(&mut frames, t)
                }
            },
            Seg::Placed(i) => {
                let inline = match placed.get(*i) {
                    Some(Placed::Inline(inline)) => inline.clone(),
                    other => {
                        return Err(format!(
                            "line {line}: {} must stand on a line of its own",
                            describe(other)
                        ))
                    }
                };
                if code.is_some() {
                    return Err(format!("line {line}: {inline:?} inside `code`"));
                }
                if std::mem::take(&mut space) {
                    push_text(&mut frames, " ");
                }
                if let Some((_, list)) = frames.last_mut() {
                    list.push(inline);
                }
            }
            Seg::Text(t) => {
                let mut chars = t.chars().peekable();
                while let Some(c) = chars.next() {
                    if let Some(buf) = &mut code {
                        if c == '`' {
                            let text = std::mem::take(buf);
                            code = None;
                            if let Some((_, list)) = frames.last_mut() {
                                list.push(Inline::Code(text));
                            }
                        } else {
                            buf.push(c);
                        }
                        continue;
                    }
                    if c.is_whitespace() {
                        space = true;
                        continue;
                    }
                    if std::mem::take(&mut space) {
                        push_text(&mut frames, " ");
                    }
                    match c {
                        '*' if chars.peek() == Some(&'*') => {
                            chars.next();
                            toggle(&mut frames, Mark::Strong);
                        }
                        '*' => toggle(&mut frames, Mark::Emph),
                        '`' => code = Some(String::new()),
                        _ => {
                            let mut b = [0u8; 4];
                            push_text(&mut frames, c.encode_utf8(&mut b));
                        }
                    }
                }
            }
        }
    }
    if code.is_some() {
        return Err(format!("line {line}: a `code` span is not closed"));
    }
    if frames.len() > 1 {
        let open = match frames.last().map(|f| f.0) {
            Some(Mark::Strong) => "**",
            _ => "*",
        };
        return Err(format!("line {line}: `{open}` is not closed"));
    }
    let mut list = frames.pop().map(|f| f.1).unwrap_or_default();
    trim_ends(&mut list);
    Ok(list)
}

/// The plain text of an inline.
fn inline_text(i: &Inline) -> String {
    match i {
        Inline::Text(t) | Inline::Code(t) => t.clone(),
        Inline::Strong(v) | Inline::Emph(v) => v.iter().map(inline_text).collect(),
        Inline::Span { content, .. } => content.iter().map(inline_text).collect(),
        _ => String::new(),
    }
}

/// No white space at the start and end of running text.
fn trim_ends(list: &mut Vec<Inline>) {
    if let Some(Inline::Text(t)) = list.first_mut() {
        *t = t.trim_start().to_string();
    }
    if let Some(Inline::Text(t)) = list.last_mut() {
        *t = t.trim_end().to_string();
    }
    list.retain(|i| !matches!(i, Inline::Text(t) if t.is_empty()));
}

/// A heading's title and id: `Title [#id]`; without an id, the title's words make one.
fn heading(segs: &[Seg], placed: &[Placed], line: usize) -> Result<(String, String), String> {
    let text = plain(segs, placed, line)?;
    // the id only from markup text, never from a value
    let id_from_markup = match segs.last() {
        Some(Seg::Text(t)) => {
            let t = t.trim_end();
            t.ends_with(']')
                && t.rfind("[#")
                    .is_some_and(|k| !t[k..].contains(' ') && k + 3 <= t.len())
        }
        _ => false,
    };
    // or `[#{{ value }}]`: an id a template takes from the result, if it is one (lower-case
    // letters, digits, `-` and `_`)
    if let [.., Seg::Text(before), Seg::Literal(value), Seg::Text(after)] = segs {
        if before.ends_with("[#") && after.trim() == "]" {
            let is_id = !value.is_empty()
                && value
                    .chars()
                    .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-' || c == '_');
            if !is_id {
                return Err(format!("line {line}: {value:?} is not a heading's id"));
            }
            let title = plain(&segs[..segs.len() - 2], placed, line)?;
            let title = title
                .strip_suffix("[#")
                .unwrap_or(&title)
                .trim_end()
                .to_string();
            return Ok((title, value.clone()));
        }
    }
    if id_from_markup {
        if let Some(k) = text.rfind("[#") {
            let id = text[k + 2..text.len() - 1].to_string();
            let title = text[..k].trim_end().to_string();
            return Ok((title, id));
        }
    }
    Ok((text.clone(), slug(&text)))
}

/// "Torque & drag" → "torque-drag".
pub fn slug(title: &str) -> String {
    let mut out = String::new();
    for c in title.chars() {
        if c.is_ascii_alphanumeric() {
            out.push(c.to_ascii_lowercase());
        } else if !out.ends_with('-') && !out.is_empty() {
            out.push('-');
        }
    }
    let out = out.trim_end_matches('-').to_string();
    if out.starts_with(|c: char| c.is_ascii_lowercase()) {
        out
    } else {
        format!("s-{out}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::present::document::{t, CalloutKind, KeyValue, Table};

    fn built() -> Built {
        let mut b = Built::default();
        b.blocks.insert(
            "tab".into(),
            Some(Block::Table(Table::new("tab", vec![t("default")], vec![]))),
        );
        b.blocks.insert("absent".into(), None);
        b.blocks.insert(
            "kv".into(),
            Some(Block::KeyValue(KeyValue {
                id: "kv".into(),
                caption: vec![],
                rows: vec![],
                number: 0,
            })),
        );
        b.figures.insert("chart".into(), true);
        b.figures.insert("undrawn".into(), false);
        b
    }

    fn parse_ok(text: &str, placed: &[Placed]) -> Parsed {
        parse(text, placed, &built()).unwrap()
    }

    #[test]
    fn a_heading_takes_its_id_from_a_value_only_if_it_is_one() {
        let text = format!(
            "# {} [#{}]\nx\n",
            literal("Rotating slips"),
            literal("concept-rotating-slips")
        );
        let p = parse_ok(&text, &[]);
        let s = &p.sections[0];
        assert_eq!(
            (s.id.as_str(), s.title.as_str()),
            ("concept-rotating-slips", "Rotating slips")
        );
        let bad = format!("# T [#{}]\nx\n", literal("<script>"));
        let error = parse(&bad, &[], &built()).unwrap_err();
        assert!(error.contains("is not a heading's id"), "{error}");
    }

    #[test]
    fn headings_paragraphs_lists_and_inline_markup() {
        let p = parse_ok(
            "# Torque & drag [#td]\nOne **bold** and\n*soft* `code`.\n\n- a\n  continued\n- b\n## Sub\nx \\* y\n",
            &[],
        );
        assert_eq!(p.sections.len(), 1);
        let s = &p.sections[0];
        assert_eq!((s.id.as_str(), s.title.as_str()), ("td", "Torque & drag"));
        assert_eq!(
            s.blocks[0],
            Block::Para(vec![
                t("One "),
                Inline::Strong(vec![t("bold")]),
                t(" and "),
                Inline::Emph(vec![t("soft")]),
                t(" "),
                Inline::Code("code".into()),
                t("."),
            ])
        );
        assert_eq!(
            s.blocks[1],
            Block::List(vec![vec![t("a continued")], vec![t("b")]])
        );
        assert_eq!(s.subsections[0].id, "sub");
        assert_eq!(s.subsections[0].blocks[0], Block::Para(vec![t("x * y")]));
    }

    #[test]
    fn values_are_text_whatever_they_hold() {
        let name = "# *<script>* `x` - ::: \\ [#id]";
        let text = format!(
            "# Study {} [#s]\n{} is the name\n- {}\n",
            literal(name),
            literal(name),
            literal(name)
        );
        let p = parse_ok(&text, &[]);
        let s = &p.sections[0];
        assert_eq!(s.id, "s");
        assert_eq!(s.title, format!("Study {name}"));
        assert_eq!(
            s.blocks[0],
            Block::Para(vec![t(format!("{name} is the name"))])
        );
        assert_eq!(s.blocks[1], Block::List(vec![vec![t(name)]]));
        // a value at the start of a line is never a heading, a list or a box
        let p = parse_ok(&format!("{}\n", literal("# not a heading")), &[]);
        assert!(p.sections.is_empty());
        assert_eq!(p.blocks, vec![Block::Para(vec![t("# not a heading")])]);
        // nor can a value fake a placed block or close itself
        let fake = format!("{PLACED_OPEN}0{PLACED_CLOSE}{LITERAL_CLOSE}");
        let p = parse_ok(&literal(&fake), &[Placed::Block("tab".into())]);
        assert_eq!(p.blocks, vec![Block::Para(vec![t("0")])]);
    }

    #[test]
    fn placed_blocks_take_their_captions_and_absent_ones_vanish() {
        let items = vec![
            Placed::Block("tab".into()),
            Placed::Figure {
                id: "chart".into(),
                title: "A chart".into(),
            },
            Placed::Block("absent".into()),
            Placed::Inline(Inline::Ref("td".into())),
            Placed::Figure {
                id: "undrawn".into(),
                title: "Not drawn".into(),
            },
        ];
        let text = format!(
            "# T [#td]\n{}\n: The caption, see {}\n: and more.\n{}\n: Chart caption.\n\n{}\n: dropped\n{}\n: dropped too\n",
            placed(0),
            placed(3),
            placed(1),
            placed(2),
            placed(4)
        );
        let p = parse_ok(&text, &items);
        let b = &p.sections[0].blocks;
        assert_eq!(b.len(), 2);
        match &b[0] {
            Block::Table(tb) => assert_eq!(
                tb.caption,
                vec![
                    t("The caption, see "),
                    Inline::Ref("td".into()),
                    t(" and more.")
                ]
            ),
            other => panic!("{other:?}"),
        }
        match &b[1] {
            Block::Figure(f) => {
                assert_eq!(f.title, "A chart");
                assert_eq!(f.caption, vec![t("Chart caption.")]);
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn boxes_nest_blocks() {
        let items = vec![Placed::Block("kv".into())];
        let text = format!(
            "::: decision [#answer] The answer\n**Yes.** Turn it.\n\n- one\n:::\n::: note\nsmall\n:::\n::: screen\nlive\n:::\n::: columns\n{}\n{}\n:::\n",
            placed(0),
            placed(0)
        );
        let p = parse_ok(&text, &items);
        match &p.blocks[0] {
            Block::Callout(c) => {
                assert_eq!((c.id.as_str(), c.title.as_str()), ("answer", "The answer"));
                assert_eq!(c.kind, CalloutKind::Decision);
                assert_eq!(c.blocks.len(), 2);
            }
            other => panic!("{other:?}"),
        }
        assert_eq!(p.blocks[1], Block::Note(vec![t("small")]));
        assert_eq!(
            p.blocks[2],
            Block::Screen(vec![Block::Para(vec![t("live")])])
        );
        match &p.blocks[3] {
            Block::Columns(cols) => assert_eq!(cols.len(), 2),
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn title_and_subtitle() {
        let p = parse_ok(
            &format!("%title {}\n%subtitle a · b\n", literal("My *well*")),
            &[],
        );
        assert_eq!(p.title.as_deref(), Some("My *well*"));
        assert_eq!(p.subtitle.as_deref(), Some("a · b"));
    }

    #[test]
    fn mistakes_name_their_line() {
        let b = built();
        for (text, needle) in [
            ("a **b\n", "line 1: `**` is not closed"),
            ("x\n\n## Sub\n", "line 3: a level-2 heading"),
            ("::: decision\nx\n:::\n", "line 1: a box needs an id"),
            (
                "::: warning [#w] W\nx\n",
                "line 1: a `:::` box is not closed",
            ),
            ("x\n:::\n", "line 2: `:::` closes no box"),
            (": caption\n", "line 1: a caption line"),
            ("::: fancy\n", "unknown box"),
            ("a `b\n", "`code` span is not closed"),
        ] {
            let e = parse(text, &[], &b).unwrap_err();
            assert!(e.contains(needle), "{text:?}: {e}");
        }
        let items = vec![Placed::Block("tab".into()), Placed::Block("nothing".into())];
        let e = parse(&format!("see {} here\n", placed(0)), &items, &b).unwrap_err();
        assert!(e.contains("must stand on a line of its own"), "{e}");
        let e = parse(&format!("{}\n", placed(1)), &items, &b).unwrap_err();
        assert!(e.contains("no block \"nothing\""), "{e}");
    }

    #[test]
    fn slugs() {
        assert_eq!(slug("Torque & drag"), "torque-drag");
        assert_eq!(slug("1 Intro"), "s-1-intro");
    }
}
