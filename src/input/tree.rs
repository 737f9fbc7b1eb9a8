//! A small RON syntax tree that keeps struct and enum-variant names, so that
//! `--set well.total_depth="13000 ft"` or `--set 'well=Survey(file: "s.csv")'` can edit a
//! study before serde sees it (`ron::Value` drops names, which breaks enums).
//!
//! Only the subset of RON that study files use: named or anonymous structs and tuples,
//! unit variants, lists, maps, strings, numbers, booleans, chars, comments.

use std::fmt::Write as _;

#[derive(Clone, Debug, PartialEq)]
pub enum Node {
    /// `Name(a: 1, b: 2)` or `(a: 1)`
    Struct {
        name: Option<String>,
        fields: Vec<(String, Node)>,
    },
    /// `Name(1, 2)` or `(1, 2)`; `Some(x)` too
    Tuple {
        name: Option<String>,
        items: Vec<Node>,
    },
    /// `Name` (unit struct or unit variant, `None`, `true`/`false` are kept as written)
    Ident(String),
    List(Vec<Node>),
    Map(Vec<(Node, Node)>),
    Str(String),
    /// kept as written, so numbers round-trip exactly
    Number(String),
    Char(char),
}

#[derive(Debug, Clone, PartialEq)]
pub struct ParseError {
    pub line: usize,
    pub column: usize,
    pub message: String,
}

/// Where a value sits in the text: its dotted path (`string.1.od`) and byte range.
#[derive(Clone, Debug, PartialEq)]
pub struct Span {
    pub path: String,
    pub start: usize,
    pub end: usize,
}

struct Parser<'a> {
    src: &'a [u8],
    text: &'a str,
    pos: usize,
    /// the dotted path of the value being parsed
    path: Vec<String>,
    /// every value's path and byte range, innermost last
    spans: Vec<Span>,
}

impl<'a> Parser<'a> {
    fn error(&self, message: impl Into<String>) -> ParseError {
        let (line, column) = line_column(self.text, self.pos);
        ParseError {
            line,
            column,
            message: message.into(),
        }
    }

    fn skip_ws(&mut self) -> Result<(), ParseError> {
        loop {
            while self.pos < self.src.len() && (self.src[self.pos] as char).is_whitespace() {
                self.pos += 1;
            }
            if self.text[self.pos..].starts_with("//") {
                while self.pos < self.src.len() && self.src[self.pos] != b'\n' {
                    self.pos += 1;
                }
            } else if self.text[self.pos..].starts_with("/*") {
                match self.text[self.pos + 2..].find("*/") {
                    Some(end) => self.pos += end + 4,
                    None => return Err(self.error("unterminated block comment")),
                }
            } else {
                return Ok(());
            }
        }
    }

    fn peek(&self) -> Option<u8> {
        self.src.get(self.pos).copied()
    }

    fn expect(&mut self, c: u8) -> Result<(), ParseError> {
        self.skip_ws()?;
        if self.peek() == Some(c) {
            self.pos += 1;
            Ok(())
        } else {
            Err(self.error(format!("expected `{}`", c as char)))
        }
    }

    fn ident(&mut self) -> Option<String> {
        let start = self.pos;
        while self.pos < self.src.len()
            && (self.src[self.pos].is_ascii_alphanumeric() || self.src[self.pos] == b'_')
        {
            self.pos += 1;
        }
        if self.pos > start && !self.src[start].is_ascii_digit() {
            Some(self.text[start..self.pos].to_string())
        } else {
            self.pos = start;
            None
        }
    }

    /// A value, recording its path and byte range.
    fn value(&mut self) -> Result<Node, ParseError> {
        self.skip_ws()?;
        let start = self.pos;
        let node = self.value_inner()?;
        self.spans.push(Span {
            path: self.path.join("."),
            start,
            end: self.pos,
        });
        Ok(node)
    }

    /// The value at `path.segment`.
    fn value_at(&mut self, segment: String) -> Result<Node, ParseError> {
        self.path.push(segment);
        let v = self.value();
        self.path.pop();
        v
    }

    fn value_inner(&mut self) -> Result<Node, ParseError> {
        match self.peek() {
            None => Err(self.error("expected a value, found the end of the text")),
            Some(b'"') => self.string().map(Node::Str),
            Some(b'\'') => {
                self.pos += 1;
                let mut c = self.text[self.pos..]
                    .chars()
                    .next()
                    .ok_or_else(|| self.error("unterminated char"))?;
                self.pos += c.len_utf8();
                if c == '\\' {
                    let e = self.text[self.pos..]
                        .chars()
                        .next()
                        .ok_or_else(|| self.error("unterminated char"))?;
                    self.pos += e.len_utf8();
                    c = match e {
                        'n' => '\n',
                        't' => '\t',
                        'r' => '\r',
                        '0' => '\0',
                        '\'' | '\\' | '"' => e,
                        _ => return Err(self.error("unknown escape in a char")),
                    };
                }
                self.expect(b'\'')?;
                Ok(Node::Char(c))
            }
            Some(b'[') => {
                self.pos += 1;
                let mut items = Vec::new();
                loop {
                    self.skip_ws()?;
                    if self.peek() == Some(b']') {
                        self.pos += 1;
                        return Ok(Node::List(items));
                    }
                    let v = self.value_at(items.len().to_string())?;
                    items.push(v);
                    self.skip_ws()?;
                    match self.peek() {
                        Some(b',') => self.pos += 1,
                        Some(b']') => {}
                        _ => return Err(self.error("expected `,` or `]` in a list")),
                    }
                }
            }
            Some(b'{') => {
                self.pos += 1;
                let mut entries = Vec::new();
                loop {
                    self.skip_ws()?;
                    if self.peek() == Some(b'}') {
                        self.pos += 1;
                        return Ok(Node::Map(entries));
                    }
                    let k = self.value_at(entries.len().to_string())?;
                    self.expect(b':')?;
                    let segment = match &k {
                        Node::Str(s) | Node::Ident(s) | Node::Number(s) => s.clone(),
                        _ => entries.len().to_string(),
                    };
                    let v = self.value_at(segment)?;
                    entries.push((k, v));
                    self.skip_ws()?;
                    match self.peek() {
                        Some(b',') => self.pos += 1,
                        Some(b'}') => {}
                        _ => return Err(self.error("expected `,` or `}` in a map")),
                    }
                }
            }
            Some(b'(') => self.parens(None),
            Some(c) if c == b'-' || c == b'+' || c == b'.' || c.is_ascii_digit() => {
                let start = self.pos;
                self.pos += 1;
                while self.pos < self.src.len() {
                    let c = self.src[self.pos];
                    let prev = self.src[self.pos - 1];
                    if c.is_ascii_alphanumeric()
                        || c == b'.'
                        || c == b'_'
                        || ((c == b'-' || c == b'+') && (prev == b'e' || prev == b'E'))
                    {
                        self.pos += 1;
                    } else {
                        break;
                    }
                }
                Ok(Node::Number(self.text[start..self.pos].to_string()))
            }
            Some(c) if c.is_ascii_alphabetic() || c == b'_' => {
                let name = self.ident().ok_or_else(|| self.error("expected a name"))?;
                // raw string r"..."
                let save = self.pos;
                self.skip_ws()?;
                if self.peek() == Some(b'(') {
                    self.parens(Some(name))
                } else {
                    self.pos = save;
                    Ok(Node::Ident(name))
                }
            }
            Some(c) => Err(self.error(format!("unexpected character `{}`", c as char))),
        }
    }

    /// After an optional name: `( ... )` with either `key: value` fields or plain items.
    fn parens(&mut self, name: Option<String>) -> Result<Node, ParseError> {
        self.expect(b'(')?;
        self.skip_ws()?;
        if self.peek() == Some(b')') {
            self.pos += 1;
            return Ok(Node::Tuple {
                name,
                items: Vec::new(),
            });
        }
        // decide: struct if `ident :` comes first
        let save = self.pos;
        let is_struct = match self.ident() {
            Some(_) => {
                self.skip_ws()?;
                let s = self.peek() == Some(b':');
                self.pos = save;
                s
            }
            None => false,
        };
        if is_struct {
            let mut fields = Vec::new();
            loop {
                self.skip_ws()?;
                if self.peek() == Some(b')') {
                    self.pos += 1;
                    return Ok(Node::Struct { name, fields });
                }
                let key = self
                    .ident()
                    .ok_or_else(|| self.error("expected a field name"))?;
                self.expect(b':')?;
                let v = self.value_at(key.clone())?;
                fields.push((key, v));
                self.skip_ws()?;
                match self.peek() {
                    Some(b',') => self.pos += 1,
                    Some(b')') => {}
                    _ => return Err(self.error("expected `,` or `)` after a field")),
                }
            }
        } else {
            let mut items = Vec::new();
            loop {
                self.skip_ws()?;
                if self.peek() == Some(b')') {
                    self.pos += 1;
                    return Ok(Node::Tuple { name, items });
                }
                // `Some(x)` is written plainly in study files (implicit_some): same path as x
                let v = if name.as_deref() == Some("Some") {
                    self.value()?
                } else {
                    self.value_at(items.len().to_string())?
                };
                items.push(v);
                self.skip_ws()?;
                match self.peek() {
                    Some(b',') => self.pos += 1,
                    Some(b')') => {}
                    _ => return Err(self.error("expected `,` or `)` in a tuple")),
                }
            }
        }
    }

    fn string(&mut self) -> Result<String, ParseError> {
        self.pos += 1; // opening quote
        let mut out = String::new();
        let mut chars = self.text[self.pos..].char_indices();
        while let Some((i, c)) = chars.next() {
            match c {
                '"' => {
                    self.pos += i + 1;
                    return Ok(out);
                }
                '\\' => match chars.next() {
                    Some((_, 'n')) => out.push('\n'),
                    Some((_, 't')) => out.push('\t'),
                    Some((_, 'r')) => out.push('\r'),
                    Some((_, '0')) => out.push('\0'),
                    Some((_, c @ ('"' | '\\' | '\''))) => out.push(c),
                    Some((_, 'u')) => {
                        let rest: String = chars
                            .by_ref()
                            .take_while(|&(_, c)| c != '}')
                            .map(|(_, c)| c)
                            .collect();
                        let hex = rest.trim_start_matches('{');
                        let c = u32::from_str_radix(hex, 16)
                            .ok()
                            .and_then(char::from_u32)
                            .ok_or_else(|| self.error("bad \\u escape"))?;
                        out.push(c);
                    }
                    _ => return Err(self.error("unknown escape in a string")),
                },
                c => out.push(c),
            }
        }
        Err(self.error("unterminated string"))
    }
}

/// Parse a whole RON document (one value, surrounding whitespace and comments allowed).
pub fn parse(text: &str) -> Result<Node, ParseError> {
    parse_with_spans(text).map(|(node, _)| node)
}

/// Parse a whole RON document and say where each value is (see [`Span`]).
pub fn parse_with_spans(text: &str) -> Result<(Node, Vec<Span>), ParseError> {
    let mut p = Parser {
        src: text.as_bytes(),
        text,
        pos: 0,
        path: Vec::new(),
        spans: Vec::new(),
    };
    let v = p.value()?;
    p.skip_ws()?;
    if p.pos < text.len() {
        return Err(p.error("unexpected text after the value"));
    }
    Ok((v, p.spans))
}

/// 1-based line and column (in characters) of byte offset `pos` in `text`.
pub fn line_column(text: &str, pos: usize) -> (usize, usize) {
    let pos = pos.min(text.len());
    let before = text.get(..pos).unwrap_or(text);
    let line = before.matches('\n').count() + 1;
    let column = before
        .rsplit('\n')
        .next()
        .map(|l| l.chars().count())
        .unwrap_or(0)
        + 1;
    (line, column)
}

fn write_str(out: &mut String, s: &str) {
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\t' => out.push_str("\\t"),
            '\r' => out.push_str("\\r"),
            '\0' => out.push_str("\\0"),
            c => out.push(c),
        }
    }
    out.push('"');
}

impl Node {
    /// Pretty RON text, one field per line, so error positions stay readable.
    pub fn to_ron(&self) -> String {
        let mut out = String::new();
        self.write(&mut out, 0);
        out
    }

    fn write(&self, out: &mut String, indent: usize) {
        let pad = "    ".repeat(indent + 1);
        let close = "    ".repeat(indent);
        match self {
            Node::Struct { name, fields } => {
                if let Some(n) = name {
                    out.push_str(n);
                }
                out.push_str("(\n");
                for (k, v) in fields {
                    let _ = write!(out, "{pad}{k}: ");
                    v.write(out, indent + 1);
                    out.push_str(",\n");
                }
                out.push_str(&close);
                out.push(')');
            }
            Node::Tuple { name, items } => {
                if let Some(n) = name {
                    out.push_str(n);
                }
                out.push('(');
                for (i, v) in items.iter().enumerate() {
                    if i > 0 {
                        out.push_str(", ");
                    }
                    v.write(out, indent + 1);
                }
                out.push(')');
            }
            Node::Ident(s) | Node::Number(s) => out.push_str(s),
            Node::Char(c) => {
                let _ = match c {
                    '\'' => write!(out, "'\\''"),
                    '\\' => write!(out, "'\\\\'"),
                    '\n' => write!(out, "'\\n'"),
                    '\t' => write!(out, "'\\t'"),
                    '\r' => write!(out, "'\\r'"),
                    '\0' => write!(out, "'\\0'"),
                    c => write!(out, "'{c}'"),
                };
            }
            Node::Str(s) => write_str(out, s),
            Node::List(items) => {
                out.push_str("[\n");
                for v in items {
                    out.push_str(&pad);
                    v.write(out, indent + 1);
                    out.push_str(",\n");
                }
                out.push_str(&close);
                out.push(']');
            }
            Node::Map(entries) => {
                out.push_str("{\n");
                for (k, v) in entries {
                    out.push_str(&pad);
                    k.write(out, indent + 1);
                    out.push_str(": ");
                    v.write(out, indent + 1);
                    out.push_str(",\n");
                }
                out.push_str(&close);
                out.push('}');
            }
        }
    }

    fn describe(&self) -> &'static str {
        match self {
            Node::Struct { .. } => "a struct",
            Node::Tuple { .. } => "a tuple",
            Node::Ident(_) => "a name",
            Node::List(_) => "a list",
            Node::Map(_) => "a map",
            Node::Str(_) => "a string",
            Node::Number(_) => "a number",
            Node::Char(_) => "a char",
        }
    }
}

/// The study's optional sections (and their optional sub-sections) that `--set` may start
/// when the file leaves them out: `--set scoring.method=Topsis` on a file without `scoring`.
fn is_optional_section(parent: &str, seg: &str) -> bool {
    matches!(
        (parent, seg),
        (
            "",
            "simulation"
                | "concepts"
                | "vibration"
                | "scoring"
                | "operability"
                | "sensitivity"
                | "hydraulics"
                | "sweeps"
                | "envelope"
        ) | ("simulation", "jonswap")
            | (
                "concepts",
                "connection" | "economics" | "pdm_tool" | "swivel_sub" | "rotating_irn"
            )
    )
}

/// Set the value at a dotted `path` (`well.total_depth`, `string.1.od`, `heave`), adding
/// a missing struct field. `raw` is RON; where the current value is a string and `raw` is
/// not a quoted string, `raw` is taken as the string itself, so
/// `--set well.total_depth="13000 ft"` works after the shell has eaten the quotes.
pub fn set_path(root: &mut Node, path: &str, raw: &str) -> Result<(), String> {
    let segments: Vec<&str> = path.split('.').collect();
    if path.is_empty() || segments.iter().any(|s| s.is_empty()) {
        return Err(format!(
            "`{path}` is not a dotted path such as `well.total_depth` or `string.1.od`"
        ));
    }
    let mut node = root;
    for (depth, seg) in segments.iter().enumerate() {
        let last = depth + 1 == segments.len();
        let here = segments[..depth].join(".");
        let shown = if here.is_empty() {
            "the study".to_string()
        } else {
            format!("`{here}`")
        };
        node = match node {
            Node::Struct { fields, .. } => {
                if let Some(i) = fields.iter().position(|(k, _)| k == seg) {
                    &mut fields[i].1
                } else if last {
                    fields.push((seg.to_string(), Node::Ident("__unset__".into())));
                    let n = fields.len() - 1;
                    &mut fields[n].1
                } else if is_optional_section(&here, seg) {
                    // an optional section the file leaves out: start it empty
                    fields.push((
                        seg.to_string(),
                        Node::Struct {
                            name: None,
                            fields: Vec::new(),
                        },
                    ));
                    let n = fields.len() - 1;
                    &mut fields[n].1
                } else {
                    let known: Vec<&str> = fields.iter().map(|(k, _)| k.as_str()).collect();
                    return Err(format!(
                        "{shown} has no field `{seg}` (it has: {})",
                        known.join(", ")
                    ));
                }
            }
            Node::Tuple { items, .. } | Node::List(items) => {
                let len = items.len();
                let i: usize = seg.parse().map_err(|_| {
                    format!(
                        "{shown} is a list: `{seg}` must be an index from 0 to {}",
                        len.saturating_sub(1)
                    )
                })?;
                if i < len {
                    &mut items[i]
                } else {
                    return Err(format!(
                        "{shown} has {len} entries: index {i} is out of range"
                    ));
                }
            }
            other => {
                return Err(format!(
                    "{shown} is {}, which has no part `{seg}`",
                    other.describe()
                ))
            }
        };
    }
    let current_is_string = matches!(node, Node::Str(_));
    let trimmed = raw.trim();
    // `None` clears an optional field, also one that holds a string now (a string "None" is
    // written quoted: --set 'name="None"')
    let value = if trimmed == "None" {
        Node::Ident("None".into())
    } else if current_is_string && !trimmed.starts_with('"') {
        Node::Str(raw.to_string())
    } else {
        match parse(raw) {
            Ok(v) => v,
            // a bare word like `13000 ft` for a field not in the file yet: a string
            Err(_) if !trimmed.starts_with(['(', '[', '{', '"']) => Node::Str(raw.to_string()),
            Err(e) => {
                return Err(format!(
                    "the value `{raw}` is not valid RON: {} (column {})",
                    e.message, e.column
                ))
            }
        }
    };
    *node = value;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const SAMPLE: &str = r#"
    // a comment
    Study(
        name: "x \"q\"",
        well: JShape(kick_off: "1000 m", total_depth: "18000 ft"),
        string: [(name: "DC", length: "300 ft"), (name: "DP", length: "rest")],
        friction: 0.18, /* block */
        waves: [("2 m", "8 s")],
        bit: Prescribed,
        opt: Some(1.5e-3),
        chars: ['a', '\'', '\\', '\n'],
    )"#;

    #[test]
    fn round_trip_keeps_names_and_values() {
        let n = parse(SAMPLE).unwrap();
        let again = parse(&n.to_ron()).unwrap();
        assert_eq!(n, again);
        assert!(n.to_ron().contains("JShape("));
    }

    #[test]
    fn set_through_enum_and_list() {
        let mut n = parse(SAMPLE).unwrap();
        set_path(&mut n, "well.total_depth", "13000 ft").unwrap();
        set_path(&mut n, "string.1.length", "\"12000 ft\"").unwrap();
        set_path(&mut n, "friction", "0.25").unwrap();
        set_path(&mut n, "well", "Survey(file: \"s.csv\")").unwrap();
        let text = n.to_ron();
        assert!(text.contains("Survey(\n"), "{text}");
        assert!(text.contains("\"12000 ft\""));
        assert!(text.contains("friction: 0.25"));
    }

    #[test]
    fn set_errors_name_the_path() {
        let mut n = parse(SAMPLE).unwrap();
        let e = set_path(&mut n, "wel.total_depth", "1 m").unwrap_err();
        assert!(e.contains("no field `wel`"), "{e}");
        let e = set_path(&mut n, "string.7.od", "\"1 in\"").unwrap_err();
        assert!(e.contains("out of range"), "{e}");
        let e = set_path(&mut n, "string.x", "1").unwrap_err();
        assert!(e.contains("index"), "{e}");
    }

    #[test]
    fn none_clears_an_optional_string() {
        // `--set operability.hindcast=None` on a study that names a hindcast: the field is
        // cleared, not set to a file called "None"
        let mut n = parse("Study(operability: (hindcast: \"h.csv\"), name: \"x\")").unwrap();
        set_path(&mut n, "operability.hindcast", "None").unwrap();
        set_path(&mut n, "name", "\"None\"").unwrap();
        let text = n.to_ron();
        assert!(text.contains("hindcast: None,"), "{text}");
        assert!(text.contains("name: \"None\""), "{text}");
    }

    #[test]
    fn parse_errors_have_positions() {
        let e = parse("Study(\n  name: \"x\",\n  well: [1, 2\n)").unwrap_err();
        assert_eq!(e.line, 4);
    }
}
