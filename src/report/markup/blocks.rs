//! The block parser: a chapter's rendered lines into sections, paragraphs, lists, placed
//! blocks, captions and boxes (the markup in the `report::markup` module docs).

use crate::present::document::{Block, Callout, CalloutKind, Figure, Section};

use super::*;

enum Frame {
    Root,
    Callout {
        kind: CalloutKind,
        id: String,
        title: String,
    },
    Note,
    Screen,
    Columns,
}

struct Open {
    frame: Frame,
    line: usize,
    blocks: Vec<Block>,
}

/// The paragraph or list being read.
enum Pending {
    None,
    Para(Vec<Seg>, usize),
    List(Vec<(Vec<Seg>, usize)>),
    /// caption lines of the block last placed (`None`: a block not built, its caption dropped)
    Caption(Option<usize>, Vec<Seg>, usize),
}

struct Parser<'a> {
    placed: &'a [Placed],
    built: &'a Built,
    parsed: Parsed,
    /// the depth of the section blocks go into (0: before the first heading)
    depth: usize,
    stack: Vec<Open>,
    pending: Pending,
    /// the block a caption line would belong to: its index in the innermost frame
    captionable: Option<Option<usize>>,
}

impl Parser<'_> {
    fn section_blocks(&mut self) -> &mut Vec<Block> {
        if self.depth == 0 || self.parsed.sections.is_empty() {
            return &mut self.parsed.blocks;
        }
        let last = self.parsed.sections.len() - 1;
        let mut s = &mut self.parsed.sections[last];
        for _ in 1..self.depth {
            if s.subsections.is_empty() {
                break;
            }
            let k = s.subsections.len() - 1;
            s = &mut s.subsections[k];
        }
        &mut s.blocks
    }

    fn blocks(&mut self) -> &mut Vec<Block> {
        if self.stack.len() > 1 {
            let k = self.stack.len() - 1;
            &mut self.stack[k].blocks
        } else {
            self.section_blocks()
        }
    }

    fn push(&mut self, b: Block) {
        self.blocks().push(b);
    }

    fn flush(&mut self) -> Result<(), String> {
        match std::mem::replace(&mut self.pending, Pending::None) {
            Pending::None => {}
            Pending::Para(segs, line) => {
                let list = inlines(&segs, self.placed, line)?;
                if !list.is_empty() {
                    self.push(Block::Para(list));
                }
            }
            Pending::List(items) => {
                let mut list = Vec::new();
                for (segs, line) in items {
                    list.push(inlines(&segs, self.placed, line)?);
                }
                self.push(Block::List(list));
            }
            Pending::Caption(at, segs, line) => {
                let caption = inlines(&segs, self.placed, line)?;
                if let Some(k) = at {
                    match self.blocks().get_mut(k) {
                        Some(Block::Table(t)) => t.caption = caption,
                        Some(Block::KeyValue(t)) => t.caption = caption,
                        Some(Block::Figure(f)) => f.caption = caption,
                        Some(Block::Code(code)) => {
                            code.summary = caption.iter().map(inline_text).collect::<String>()
                        }
                        _ => {
                            return Err(format!(
                                "line {line}: only a table, a figure or a code block has a caption"
                            ))
                        }
                    }
                }
            }
        }
        Ok(())
    }

    fn line(&mut self, l: &Line) -> Result<(), String> {
        let (placed, built) = (self.placed, self.built);
        let n = l.number;
        if l.blank() {
            self.flush()?;
            self.captionable = None;
            return Ok(());
        }
        let head = l.head().map(str::to_string);
        let head = head.as_deref();
        // a caption of the block just placed
        if let Some(h) = head {
            if h.starts_with(": ") || h == ":" {
                let segs = l.after(":");
                match (&mut self.pending, self.captionable) {
                    (Pending::Caption(_, acc, _), _) => {
                        acc.push(Seg::Text(" ".into()));
                        acc.extend(segs);
                    }
                    (_, Some(at)) => {
                        self.flush()?;
                        self.pending = Pending::Caption(at, segs, n);
                    }
                    _ => {
                        return Err(format!(
                            "line {n}: a caption line `: …` must follow a table or a figure"
                        ))
                    }
                }
                return Ok(());
            }
        }
        self.captionable = None;
        if let Some(h) = head {
            let hashes = h.chars().take_while(|c| *c == '#').count();
            if (1..=3).contains(&hashes) && h[hashes..].starts_with(' ') {
                return self.heading(l, hashes, n);
            }
            if let Some(rest) = h.strip_prefix('%') {
                self.flush()?;
                let word: String = rest
                    .chars()
                    .take_while(|c| c.is_ascii_alphabetic())
                    .collect();
                let text = plain(&l.after(&format!("%{word}")), self.placed, n)?;
                match word.as_str() {
                    "title" => self.parsed.title = Some(text),
                    "subtitle" => self.parsed.subtitle = Some(text),
                    _ => {
                        return Err(format!(
                            "line {n}: unknown directive %{word} (%title, %subtitle)"
                        ))
                    }
                }
                return Ok(());
            }
            if h.trim_end() == ":::" && l.segs.len() == 1 {
                return self.close(n);
            }
            if let Some(rest) = h.strip_prefix(":::") {
                return self.open(rest, l, n);
            }
            if h.starts_with("- ") || h == "-" {
                let segs = l.after("-");
                match &mut self.pending {
                    Pending::List(items) => items.push((segs, n)),
                    _ => {
                        self.flush()?;
                        self.pending = Pending::List(vec![(segs, n)]);
                    }
                }
                return Ok(());
            }
        }
        if let Some(i) = l.only_placed() {
            match placed.get(i) {
                Some(Placed::Block(id)) => {
                    self.flush()?;
                    let block = built
                        .blocks
                        .get(id)
                        .ok_or_else(|| format!("line {n}: the chapter has no block {id:?}"))?;
                    match block {
                        Some(b) => {
                            self.push(b.clone());
                            let at = self.blocks().len() - 1;
                            self.captionable = Some(Some(at));
                        }
                        None => self.captionable = Some(None),
                    }
                    return Ok(());
                }
                Some(Placed::Figure { id, title }) => {
                    self.flush()?;
                    let drawn = built
                        .figures
                        .get(id)
                        .ok_or_else(|| format!("line {n}: the chapter has no figure {id:?}"))?;
                    if *drawn {
                        self.push(Block::Figure(Figure {
                            id: id.clone(),
                            title: title.clone(),
                            caption: Vec::new(),
                            number: 0,
                        }));
                        let at = self.blocks().len() - 1;
                        self.captionable = Some(Some(at));
                    } else {
                        self.captionable = Some(None);
                    }
                    return Ok(());
                }
                _ => {}
            }
        }
        // running text: a paragraph, or the continuation of a list item
        match &mut self.pending {
            Pending::Para(acc, _) => {
                acc.push(Seg::Text(" ".into()));
                acc.extend(l.segs.iter().cloned());
            }
            Pending::List(items) => {
                if let Some((acc, _)) = items.last_mut() {
                    acc.push(Seg::Text(" ".into()));
                    acc.extend(l.segs.iter().cloned());
                }
            }
            _ => {
                self.flush()?;
                self.pending = Pending::Para(l.segs.clone(), n);
            }
        }
        Ok(())
    }

    fn heading(&mut self, l: &Line, level: usize, n: usize) -> Result<(), String> {
        self.flush()?;
        if self.stack.len() > 1 {
            return Err(format!(
                "line {n}: a heading inside a `:::` box (close the box first)"
            ));
        }
        if level > self.depth + 1 {
            return Err(format!(
                "line {n}: a level-{level} heading without a level-{} heading before it",
                level - 1
            ));
        }
        let prefix = "#".repeat(level);
        let (title, id) = heading(&l.after(&prefix), self.placed, n)?;
        let section = Section::new(&id, title);
        match level {
            1 => self.parsed.sections.push(section),
            _ => {
                let mut s = self
                    .parsed
                    .sections
                    .last_mut()
                    .ok_or_else(|| format!("line {n}: a subsection without a section"))?;
                for _ in 2..level {
                    let k = s.subsections.len().checked_sub(1).ok_or_else(|| {
                        format!("line {n}: a level-{level} heading without a level-{} heading before it", level - 1)
                    })?;
                    s = &mut s.subsections[k];
                }
                s.subsections.push(section);
            }
        }
        self.depth = level;
        Ok(())
    }

    fn open(&mut self, rest: &str, l: &Line, n: usize) -> Result<(), String> {
        self.flush()?;
        let rest = rest.trim_start();
        let word: String = rest
            .chars()
            .take_while(|c| c.is_ascii_alphabetic())
            .collect();
        let frame = match word.as_str() {
            "note" => Frame::Note,
            "screen" => Frame::Screen,
            "columns" => Frame::Columns,
            "decision" | "warning" | "notebox" => {
                let kind = match word.as_str() {
                    "decision" => CalloutKind::Decision,
                    "warning" => CalloutKind::Warning,
                    _ => CalloutKind::Note,
                };
                let segs = l.after(&format!(":::{}", &rest[..0]));
                // what follows the word: `[#id] Title`
                let text = plain(&segs, self.placed, n)?;
                let after = text
                    .trim_start()
                    .strip_prefix(":::")
                    .unwrap_or(&text)
                    .trim_start()
                    .strip_prefix(word.as_str())
                    .unwrap_or("")
                    .trim_start();
                let (id, title) = match after.strip_prefix("[#").and_then(|r| r.split_once(']')) {
                    Some((id, title)) => (id.to_string(), title.trim().to_string()),
                    None => {
                        return Err(format!(
                            "line {n}: a box needs an id and a title: `::: {word} [#id] Title`"
                        ))
                    }
                };
                Frame::Callout { kind, id, title }
            }
            _ => {
                return Err(format!(
                    "line {n}: unknown box `::: {word}` (decision, warning, notebox, note, screen, columns)"
                ))
            }
        };
        self.stack.push(Open {
            frame,
            line: n,
            blocks: Vec::new(),
        });
        Ok(())
    }

    fn close(&mut self, n: usize) -> Result<(), String> {
        self.flush()?;
        if self.stack.len() < 2 {
            return Err(format!("line {n}: `:::` closes no box"));
        }
        let Some(open) = self.stack.pop() else {
            return Ok(());
        };
        let block = match open.frame {
            Frame::Root => return Ok(()),
            Frame::Callout { kind, id, title } => Block::Callout(Callout {
                id,
                kind,
                title,
                blocks: open.blocks,
            }),
            Frame::Screen => Block::Screen(open.blocks),
            Frame::Columns => Block::Columns(open.blocks.into_iter().map(|b| vec![b]).collect()),
            Frame::Note => {
                for b in open.blocks {
                    let b = match b {
                        Block::Para(v) => Block::Note(v),
                        other => other,
                    };
                    self.push(b);
                }
                return Ok(());
            }
        };
        self.push(block);
        Ok(())
    }
}

/// Parse a chapter's rendered text: `placed` is what its template functions placed,
/// `built` the blocks its Rust built. The error names the line of the rendered text.
pub fn parse(text: &str, placed: &[Placed], built: &Built) -> Result<Parsed, String> {
    let mut p = Parser {
        placed,
        built,
        parsed: Parsed::default(),
        depth: 0,
        stack: vec![Open {
            frame: Frame::Root,
            line: 0,
            blocks: Vec::new(),
        }],
        pending: Pending::None,
        captionable: None,
    };
    for l in lines(text)? {
        p.line(&l)?;
    }
    p.flush()?;
    if p.stack.len() > 1 {
        let line = p.stack.last().map_or(0, |o| o.line);
        return Err(format!("line {line}: a `:::` box is not closed"));
    }
    Ok(p.parsed)
}
