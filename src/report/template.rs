//! The report's templates: shipped in the binary (`include_str!`), and overridable file by
//! file from a folder (`stickslip report --templates DIR`), as mdBook's theme folder is.
//!
//! One minijinja [`Environment`] renders them all, with strict undefined values (a missing
//! variable is an error naming the template, its line and the expression), the filters of
//! [`super::filters`] and the functions that place the blocks a chapter's Rust built. How a
//! value is written depends on the template: in a chapter (`chapters/…`) it is a value of
//! the block markup ([`markup::literal`]), text whatever it holds; in the HTML page shell it
//! is escaped HTML; in the Typst page setup it is a Typst string literal. A template can
//! opt out with `| safe` (its author's own markup), a value from the study cannot.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, PoisonError};

use minijinja::value::{Kwargs, Value};
use minijinja::{AutoEscape, Environment, Error, ErrorKind, UndefinedBehavior};

use super::markup::{self, Built, Placed};
use super::ReportError;
use crate::present::document::{reference, Inline, Math};
use crate::present::UnitSystem;

/// The page shell of the HTML (head, CSS, the scoring script around the body).
pub const HTML_SHELL: &str = "report.html.j2";
/// The HTML's style sheet, inlined.
pub const CSS: &str = "report.css";
/// The HTML's script for the weight sliders, inlined.
pub const SCORING_JS: &str = "scoring.js";
/// The PDF's page setup and the Typst functions the generated markup calls.
pub const TYPST_SETUP: &str = "report.typ.j2";
/// The chapters and their order (RON); shipped as the registry's order.
pub const ORDER: &str = "chapters.ron";

/// The templates that are not chapters: the page shells, the style sheet and the script.
pub const SHELLS: &[(&str, &str)] = &[
    (HTML_SHELL, include_str!("../../templates/report.html.j2")),
    (CSS, include_str!("../../templates/report.css")),
    (SCORING_JS, include_str!("../../templates/scoring.js")),
    (TYPST_SETUP, include_str!("../../templates/report.typ.j2")),
];

/// Where a template comes from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Origin {
    Shipped,
    /// a file of the user's `--templates` folder
    User(PathBuf),
}

/// The report's templates by file name (`chapters/torque-drag.md.j2`), shipped or the
/// user's.
#[derive(Clone, Debug)]
pub struct TemplateSet {
    files: BTreeMap<String, (String, Origin)>,
}

impl Default for TemplateSet {
    fn default() -> Self {
        Self::shipped()
    }
}

impl TemplateSet {
    /// Every shipped template: the shells and each chapter's.
    pub fn shipped() -> TemplateSet {
        let mut files = BTreeMap::new();
        for (name, text) in shipped_files() {
            files.insert(name, (text.to_string(), Origin::Shipped));
        }
        TemplateSet { files }
    }

    /// The shipped templates with every file of `dir` in place of the shipped one of the
    /// same name (`dir/chapters/inputs.md.j2` replaces `chapters/inputs.md.j2`), and
    /// `dir/chapters.ron` as the order of the chapters. A file that replaces nothing is a
    /// chapter of the user's own when it is a `chapters/NAME.md.j2` that `chapters.ron`
    /// lists, else it is named in the warnings returned.
    pub fn with_overrides(dir: &Path) -> Result<(TemplateSet, Vec<String>), ReportError> {
        let mut set = TemplateSet::shipped();
        let mut warnings = Vec::new();
        if !dir.is_dir() {
            return Err(ReportError::User(format!(
                "--templates {}: not a folder",
                dir.display()
            )));
        }
        let mut found = Vec::new();
        walk(dir, dir, &mut found)?;
        found.sort();
        for (name, path) in found {
            let text = std::fs::read_to_string(&path).map_err(|e| {
                ReportError::User(format!("--templates {}: {name}: {e}", dir.display()))
            })?;
            let known = set.files.contains_key(&name) || name == ORDER;
            let own_chapter = name.starts_with("chapters/") && name.ends_with(".md.j2");
            if !known && !own_chapter {
                warnings.push(format!(
                    "--templates {}: {name} replaces no shipped template (they are: {}, {ORDER})",
                    dir.display(),
                    set.files.keys().cloned().collect::<Vec<_>>().join(", ")
                ));
            }
            set.files.insert(name, (text, Origin::User(path)));
        }
        Ok((set, warnings))
    }

    /// A template's text by file name.
    pub fn get(&self, name: &str) -> Option<&str> {
        self.files.get(name).map(|(t, _)| t.as_str())
    }

    /// Where the template `name` comes from.
    pub fn origin(&self, name: &str) -> Option<&Origin> {
        self.files.get(name).map(|(_, o)| o)
    }

    /// Is any template the user's?
    pub fn overridden(&self) -> bool {
        self.files.values().any(|(_, o)| *o != Origin::Shipped)
    }

    /// Every template by name.
    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.files.keys().map(String::as_str)
    }

    /// Does every template parse? The error names the first that does not, with its line
    /// (before any analysis, so that a mistake costs no time).
    pub fn check(&self) -> Result<(), ReportError> {
        let mut env = Environment::new();
        env.set_debug(true);
        for name in self.names().filter(|n| n.ends_with(".j2")) {
            let text = self.get(name).unwrap_or_default().to_string();
            env.add_template_owned(name.to_string(), text)
                .map_err(|e| template_error(self, &e))?;
        }
        Ok(())
    }

    /// "chapters/inputs.md.j2" or "chapters/inputs.md.j2 (DIR/chapters/inputs.md.j2)".
    pub fn describe(&self, name: &str) -> String {
        match self.origin(name) {
            Some(Origin::User(p)) => format!("{name} ({})", p.display()),
            _ => name.to_string(),
        }
    }
}

/// Every shipped file with its text: the shells, each chapter's templates, and the
/// chapters' order as RON (what `stickslip init DIR --templates` writes).
pub fn shipped_files() -> Vec<(String, String)> {
    let mut out: Vec<(String, String)> = SHELLS
        .iter()
        .map(|(n, t)| (n.to_string(), t.to_string()))
        .collect();
    for c in super::chapters::CHAPTERS {
        out.push((c.template_name(), c.template().to_string()));
        for (n, t) in c.includes() {
            out.push((n.to_string(), t.to_string()));
        }
    }
    out
}

/// Every file under `dir`, by its path relative to `root` with `/` separators.
fn walk(root: &Path, dir: &Path, out: &mut Vec<(String, PathBuf)>) -> Result<(), ReportError> {
    let io = |e: std::io::Error| ReportError::User(format!("--templates {}: {e}", root.display()));
    for entry in std::fs::read_dir(dir).map_err(io)? {
        let path = entry.map_err(io)?.path();
        if path.is_dir() {
            walk(root, &path, out)?;
        } else if let Ok(rel) = path.strip_prefix(root) {
            let name = rel
                .components()
                .map(|c| c.as_os_str().to_string_lossy().into_owned())
                .collect::<Vec<_>>()
                .join("/");
            // editors' backups and hidden files are not templates
            if !name.split('/').any(|p| p.starts_with('.')) && !name.ends_with('~') {
                out.push((name, path));
            }
        }
    }
    Ok(())
}

/// `text` as a Typst string literal: `"…"` with `\` and `"` escaped.
pub fn typst_string(text: &str) -> String {
    let mut out = String::with_capacity(text.len() + 2);
    out.push('"');
    for c in text.chars() {
        match c {
            '\\' => out.push_str("\\\\"),
            '"' => out.push_str("\\\""),
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            '\t' => out.push_str("\\t"),
            _ => out.push(c),
        }
    }
    out.push('"');
    out
}

/// What the template functions of the chapter being rendered may place, and what they did.
#[derive(Default)]
struct Placements {
    /// the chapter being rendered
    chapter: String,
    blocks: BTreeSet<String>,
    figures: BTreeSet<String>,
    placed: Vec<Placed>,
}

fn lock(p: &Mutex<Placements>) -> std::sync::MutexGuard<'_, Placements> {
    p.lock().unwrap_or_else(PoisonError::into_inner)
}

fn bad(msg: impl Into<String>) -> Error {
    Error::new(ErrorKind::InvalidOperation, msg.into())
}

/// The inline math a template may write with `math("…")`: its Typst form (the key) and
/// its HTML. Math is markup, so it comes only from this table, never from a value.
pub const INLINE_MATH: &[(&str, &str)] = &[
    ("w_b", "<i>w</i><sub>b</sub>"),
    ("macron(theta)", "<i>θ̄</i>"),
    ("Delta theta, Delta phi", "Δ<i>θ</i>, Δ<i>φ</i>"),
    ("r", "<i>r</i>"),
    (
        "F_(m-1), M_(m-1)",
        "<i>F</i><sub><i>m</i>−1</sub>, <i>M</i><sub><i>m</i>−1</sub>",
    ),
    (
        "R_i = mu |N_i|",
        "<i>R</i><sub><i>i</i></sub> = <i>μ</i>|<i>N</i><sub><i>i</i></sub>|",
    ),
    ("L_0", "<i>L</i><sub>0</sub>"),
    ("M_s", "<i>M</i><sub>s</sub>"),
    ("T_1", "<i>T</i><sub>1</sub>"),
    ("T_2", "<i>T</i><sub>2</sub>"),
    (
        "Y = -x_\"crit\" \\/ 2",
        "<i>Y</i> = −<i>x</i><sub>crit</sub>/2",
    ),
    (
        "Y = +x_\"crit\" \\/ 2",
        "<i>Y</i> = +<i>x</i><sub>crit</sub>/2",
    ),
    (
        "Y = A - x_\"crit\"",
        "<i>Y</i> = <i>A</i> − <i>x</i><sub>crit</sub>",
    ),
    (
        "Y = A - 2 x_\"crit\"",
        "<i>Y</i> = <i>A</i> − 2<i>x</i><sub>crit</sub>",
    ),
    ("x_\"crit\" < 2A", "<i>x</i><sub>crit</sub> &lt; 2<i>A</i>"),
    ("x_\"crit\" < A", "<i>x</i><sub>crit</sub> &lt; <i>A</i>"),
    ("T_i", "<i>T</i><sub><i>i</i></sub>"),
    ("J_k", "<i>J</i><sub><i>k</i></sub>"),
    ("f", "<i>f</i>"),
    ("t_\"as,min\"", "<i>t</i><sub>as,min</sub>"),
    ("J G", "<i>JG</i>"),
    ("gamma", "<i>γ</i>"),
    (
        "rho_theta = J G \\/ c^2",
        "<i>ρ</i><sub><i>θ</i></sub> = <i>JG</i>/<i>c</i>²",
    ),
    ("t_c", "<i>t</i><sub>c</sub>"),
    ("n", "<i>n</i>"),
    ("L", "<i>L</i>"),
    ("L_s", "<i>L</i><sub>s</sub>"),
    ("R", "<i>R</i>"),
];

/// The inline math of `key` (its Typst form).
pub fn inline_math(key: &str) -> Option<Math> {
    INLINE_MATH
        .iter()
        .find(|(typst, _)| *typst == key)
        .map(|(typst, html)| Math::plain(typst, html))
}

/// How a template's values are written, by the template's name.
fn write_value(out: &mut minijinja::Output, name: &str, value: &Value) -> Result<(), Error> {
    let text = if value.is_none() || value.is_undefined() {
        "–".to_string()
    } else {
        value.to_string()
    };
    let written = if value.is_safe() {
        text
    } else if name.starts_with("chapters/") {
        markup::literal(&text)
    } else if name.ends_with(".typ.j2") {
        typst_string(&text)
    } else {
        super::html::esc(&text)
    };
    out.write_str(&written).map_err(Error::from)
}

/// The one environment of a report's templates.
pub struct Engine {
    env: Environment<'static>,
    placements: Arc<Mutex<Placements>>,
    set: TemplateSet,
}

impl Engine {
    /// Every template of `set`, numbers shown in `units`. A template that does not parse is
    /// an error naming it and its line.
    pub fn new(set: &TemplateSet, units: UnitSystem) -> Result<Engine, ReportError> {
        let mut env = Environment::new();
        env.set_undefined_behavior(UndefinedBehavior::Strict);
        env.set_trim_blocks(true);
        env.set_lstrip_blocks(true);
        env.set_keep_trailing_newline(true);
        env.set_debug(true);
        // not `None` anywhere: a macro's output is then safe (markup), not a value; the
        // formatter below does the escaping by the template's name
        env.set_auto_escape_callback(|name| {
            if name.ends_with(".html.j2") {
                AutoEscape::Html
            } else {
                AutoEscape::Custom("report")
            }
        });
        env.set_formatter(|out, state, value| write_value(out, state.name(), value));
        super::filters::add(&mut env, units);
        let placements = Arc::new(Mutex::new(Placements::default()));
        add_functions(&mut env, &placements);
        for name in set.names().filter(|n| n.starts_with("chapters/")) {
            let text = set.get(name).unwrap_or_default().to_string();
            env.add_template_owned(name.to_string(), text)
                .map_err(|e| template_error(set, &e))?;
        }
        Ok(Engine {
            env,
            placements,
            set: set.clone(),
        })
    }

    /// Render the page shell or the page setup `name` with `context`.
    pub fn render(&self, name: &str, context: Value) -> Result<String, ReportError> {
        let tmpl = self
            .env
            .get_template(name)
            .map_err(|e| template_error(&self.set, &e))?;
        tmpl.render(context)
            .map_err(|e| template_error(&self.set, &e))
    }

    /// Render the chapter template `name` with `context`, the blocks of `built` placeable
    /// by its functions, and parse the result into the document's blocks and sections.
    pub fn chapter(
        &self,
        chapter: &str,
        name: &str,
        context: Value,
        built: &Built,
    ) -> Result<markup::Parsed, ReportError> {
        {
            let mut p = lock(&self.placements);
            p.chapter = chapter.to_string();
            p.blocks = built.blocks.keys().cloned().collect();
            p.figures = built.figures.keys().cloned().collect();
            p.placed.clear();
        }
        let text = self.render(name, context)?;
        let placed = std::mem::take(&mut lock(&self.placements).placed);
        markup::parse(&text, &placed, built).map_err(|e| {
            self.error(
                name,
                format!(
                    "template {}: the text it rendered, {e}",
                    self.set.describe(name)
                ),
            )
        })
    }

    /// A problem with the template `name`: the user's if the template is, else a bug.
    pub fn error(&self, name: &str, message: String) -> ReportError {
        match self.set.origin(name) {
            Some(Origin::User(_)) => ReportError::User(message),
            _ => ReportError::Internal(message),
        }
    }
}

fn add_functions(env: &mut Environment<'static>, placements: &Arc<Mutex<Placements>>) {
    let place = |p: &Arc<Mutex<Placements>>, what: Placed| -> Value {
        let mut guard = lock(p);
        guard.placed.push(what);
        Value::from_safe_string(markup::placed(guard.placed.len() - 1))
    };
    let known = |set: &BTreeSet<String>| set.iter().cloned().collect::<Vec<_>>().join(", ");
    {
        let p = placements.clone();
        let block = move |kind: &'static str| {
            let p = p.clone();
            move |id: String| -> Result<Value, Error> {
                let has = lock(&p).blocks.contains(&id);
                if !has {
                    let guard = lock(&p);
                    return Err(bad(format!(
                        "{kind}({id:?}): the chapter {} has no such block (it has: {})",
                        guard.chapter,
                        known(&guard.blocks)
                    )));
                }
                Ok(place(&p, Placed::Block(id)))
            }
        };
        env.add_function("table", block("table"));
        env.add_function("equation", block("equation"));
        env.add_function("block", block("block"));
    }
    {
        let p = placements.clone();
        env.add_function(
            "figure",
            move |id: String, title: String| -> Result<Value, Error> {
                let has = lock(&p).figures.contains(&id);
                if !has {
                    let guard = lock(&p);
                    return Err(bad(format!(
                        "figure({id:?}): the chapter {} draws no such chart (it draws: {})",
                        guard.chapter,
                        known(&guard.figures)
                    )));
                }
                Ok(place(&p, Placed::Figure { id, title }))
            },
        );
    }
    {
        let p = placements.clone();
        env.add_function("ref", move |id: String| -> Result<Value, Error> {
            if !crate::present::document::plain_id(&id) {
                return Err(bad(format!("ref({id:?}): not an id ([a-z][a-z0-9_-]*)")));
            }
            Ok(place(&p, Placed::Inline(Inline::Ref(id))))
        });
    }
    {
        let p = placements.clone();
        env.add_function("cite", move |key: String| -> Result<Value, Error> {
            let r = reference(&key).ok_or_else(|| {
                bad(format!(
                    "cite({key:?}): no such source (they are: {})",
                    crate::present::document::REFERENCES
                        .iter()
                        .map(|r| r.key)
                        .collect::<Vec<_>>()
                        .join(", ")
                ))
            })?;
            Ok(place(&p, Placed::Inline(Inline::Cite(r.key))))
        });
    }
    {
        let p = placements.clone();
        env.add_function("math", move |key: String| -> Result<Value, Error> {
            let m = inline_math(&key).ok_or_else(|| {
                bad(format!(
                    "math({key:?}): not in the program's table of inline math (src/report/template.rs, INLINE_MATH)"
                ))
            })?;
            Ok(place(&p, Placed::Inline(Inline::Math(m))))
        });
    }
    {
        let p = placements.clone();
        // text with an id the page's script reads or fills: span("live-ranking"),
        // span("rust-recommendation", name, strong=true)
        env.add_function(
            "span",
            move |id: String, text: Option<String>, kwargs: Kwargs| -> Result<Value, Error> {
                let strong: Option<bool> = kwargs.get("strong")?;
                kwargs.assert_all_used()?;
                if !crate::present::document::plain_id(&id) {
                    return Err(bad(format!("span({id:?}): not an id")));
                }
                let content = match text {
                    Some(t) if strong.unwrap_or(false) => {
                        vec![Inline::Strong(vec![Inline::Text(t)])]
                    }
                    Some(t) => vec![Inline::Text(t)],
                    None => Vec::new(),
                };
                Ok(place(&p, Placed::Inline(Inline::Span { id, content })))
            },
        );
    }
}

/// The `{{ … }}` or `{% … %}` of `src` around `range` (which may cover only a filter's
/// name), so that an error shows the whole expression and the variable in it.
fn enclosing_tag(src: &str, range: std::ops::Range<usize>) -> Option<String> {
    let before = src.get(..range.start)?;
    let after = src.get(range.end..)?;
    let open = before
        .rfind("{{")
        .into_iter()
        .chain(before.rfind("{%"))
        .max();
    let close = [after.find("}}"), after.find("%}")]
        .into_iter()
        .flatten()
        .min();
    match (open, close) {
        (Some(a), Some(b)) if !src[a..range.end + b].contains('\n') => {
            Some(src[a..range.end + b + 2].to_string())
        }
        _ => src.get(range).map(|t| t.trim().to_string()),
    }
}

/// A minijinja error as "template NAME, line N: what in `{{ the expression }}`".
pub fn template_error(set: &TemplateSet, e: &Error) -> ReportError {
    let mut message = String::from("template ");
    let name = e.name().unwrap_or("?").to_string();
    message.push_str(&set.describe(&name));
    if let Some(line) = e.line() {
        message.push_str(&format!(", line {line}"));
    }
    message.push_str(": ");
    message.push_str(&match e.kind() {
        ErrorKind::UndefinedError => "undefined value".to_string(),
        _ => e
            .detail()
            .map_or_else(|| e.kind().to_string(), str::to_string),
    });
    if let (Some(src), Some(range)) = (e.template_source(), e.range()) {
        if let Some(tag) = enclosing_tag(src, range) {
            message.push_str(&format!(" in `{tag}`"));
        }
    }
    // an error of an included template or a filter has its cause below
    let mut source = std::error::Error::source(e);
    while let Some(s) = source {
        message.push_str(&format!("; {s}"));
        source = s.source();
    }
    match set.origin(&name) {
        Some(Origin::User(_)) => ReportError::User(message),
        _ if set.overridden() => ReportError::User(message),
        _ => ReportError::Internal(message),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_error_shows_the_whole_expression() {
        let src = "a\n{{ mechanics.stretch_m | length }} b";
        let k = src.find("length").unwrap();
        assert_eq!(
            enclosing_tag(src, k..k + 6).as_deref(),
            Some("{{ mechanics.stretch_m | length }}")
        );
    }

    #[test]
    fn typst_strings_escape_quotes_and_backslashes() {
        assert_eq!(typst_string("a \"b\" \\ #c"), "\"a \\\"b\\\" \\\\ #c\"");
    }

    #[test]
    fn every_inline_math_key_is_unique() {
        let keys: BTreeSet<&str> = INLINE_MATH.iter().map(|m| m.0).collect();
        assert_eq!(keys.len(), INLINE_MATH.len());
    }
}
