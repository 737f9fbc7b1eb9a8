//! The report's chapters, one module each, in one ordered registry ([`CHAPTERS`]).
//!
//! A chapter owns its section: its Rust (`src/report/chapters/NAME.rs`) builds the tables,
//! equations and charts it places and any values its words need beyond the result; its
//! template (`templates/chapters/NAME.md.j2`) holds the words, rendered over the typed
//! [`StudyResult`] and those values into the block markup of [`super::markup`]. Both
//! backends (HTML, PDF) write the one [`Document`] the chapters make.
//!
//! The order of [`CHAPTERS`] is the report's order: adding, removing or moving a chapter is
//! one line there (and the chapter's two files). A user reorders, drops or adds chapters
//! with a `chapters.ron` in `--templates DIR` (`stickslip init DIR --templates` writes
//! this order as one); a name there that no module has is a chapter of the user's own,
//! whose template `chapters/NAME.md.j2` must be in DIR (words only: it places no blocks).

mod appendix;
mod axial;
mod concepts;
mod envelope;
mod executive_summary;
mod inputs;
mod key_results;
mod operability;
mod scoring;
mod sensitivity;
mod surge_swab;
mod thesis;
mod title;
mod torque_drag;
mod vibration;

use std::collections::BTreeSet;

pub use scoring::score_decimals;

use minijinja::value::{merge_maps, Value};
use serde::{Deserialize, Serialize};

use super::markup::Built;
use super::plot::Chart;
use super::template::{Engine, TemplateSet, ORDER};
use super::ReportError;
use crate::present::document::{t, Block, Document, Equation, KeyValue, Math, MathPart, Table};
use crate::present::units::{self, Quantity as Q, UnitSystem};
use crate::results::StudyResult;

/// Where in the document a chapter goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Part {
    /// above everything: the title and the warnings (blocks, no heading)
    Top,
    /// before the contents, unnumbered: the executive summary
    Front,
    /// the numbered sections
    Body,
    /// the appendix (A, B, …)
    Appendix,
}

/// One chapter of the report.
pub struct Chapter {
    /// its name in `chapters.ron`; its template is `chapters/NAME.md.j2`
    pub name: &'static str,
    pub part: Part,
    /// the shipped template
    pub template: &'static str,
    /// templates its template includes, by file name
    pub includes: &'static [(&'static str, &'static str)],
    /// the blocks, charts and values of the chapter for a study
    pub build: fn(&Context) -> Result<Content, String>,
}

impl Chapter {
    pub fn template_name(&self) -> String {
        format!("chapters/{}.md.j2", self.name)
    }
    pub fn template(&self) -> &'static str {
        self.template
    }
    pub fn includes(&self) -> &'static [(&'static str, &'static str)] {
        self.includes
    }
}

/// Every chapter, in the report's order.
pub const CHAPTERS: &[Chapter] = &[
    title::CHAPTER,
    title::WARNINGS,
    executive_summary::CHAPTER,
    envelope::CHAPTER,
    key_results::CHAPTER,
    inputs::CHAPTER,
    torque_drag::CHAPTER,
    axial::CHAPTER,
    vibration::CHAPTER,
    concepts::CHAPTER,
    operability::CHAPTER,
    surge_swab::CHAPTER,
    scoring::CHAPTER,
    sensitivity::CHAPTER,
    thesis::VERIFICATION,
    thesis::ERRORS,
    appendix::VERIFICATION_ROWS,
    appendix::LENGTH_SWEEP,
    appendix::WAVE_SWEEP,
    appendix::RPM_SWEEP,
];

/// A chapter by name.
pub fn chapter(name: &str) -> Option<&'static Chapter> {
    CHAPTERS.iter().find(|c| c.name == name)
}

/// The chapters of each part, in order: `chapters.ron`.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Order {
    #[serde(default)]
    pub top: Vec<String>,
    #[serde(default)]
    pub front: Vec<String>,
    #[serde(default)]
    pub body: Vec<String>,
    #[serde(default)]
    pub appendix: Vec<String>,
}

impl Default for Order {
    /// The registry's order.
    fn default() -> Self {
        let of = |part: Part| {
            CHAPTERS
                .iter()
                .filter(|c| c.part == part)
                .map(|c| c.name.to_string())
                .collect()
        };
        Order {
            top: of(Part::Top),
            front: of(Part::Front),
            body: of(Part::Body),
            appendix: of(Part::Appendix),
        }
    }
}

impl Order {
    /// Every chapter with its part, in order.
    pub fn iter(&self) -> impl Iterator<Item = (Part, &str)> {
        fn part(p: Part, list: &[String]) -> impl Iterator<Item = (Part, &str)> {
            list.iter().map(move |n| (p, n.as_str()))
        }
        part(Part::Top, &self.top)
            .chain(part(Part::Front, &self.front))
            .chain(part(Part::Body, &self.body))
            .chain(part(Part::Appendix, &self.appendix))
    }

    /// The order as the RON file `chapters.ron`, with how to edit it.
    pub fn to_ron(&self) -> String {
        let list = |names: &[String]| {
            names
                .iter()
                .map(|n| format!("        {n:?},\n"))
                .collect::<String>()
        };
        format!(
            "// The chapters of the report and their order (stickslip report --templates DIR).\n\
             // Move a line to move a chapter, delete it to leave the chapter out. A name that is\n\
             // no chapter of stickslip is one of your own: its words go in chapters/NAME.md.j2.\n\
             // top: above everything (no heading); front: before the contents, unnumbered;\n\
             // body: the numbered sections; appendix: A, B, …\n\
             (\n    top: [\n{}    ],\n    front: [\n{}    ],\n    body: [\n{}    ],\n    appendix: [\n{}    ],\n)\n",
            list(&self.top),
            list(&self.front),
            list(&self.body),
            list(&self.appendix)
        )
    }

    /// The order of `set`: its `chapters.ron`, or the registry's. Every name must be a
    /// chapter of the program or have a template, and stand once.
    pub fn of(set: &TemplateSet) -> Result<Order, ReportError> {
        let Some(text) = set.get(ORDER) else {
            return Ok(Order::default());
        };
        let file = set.describe(ORDER);
        let order: Order = ron::from_str(text).map_err(|e| {
            ReportError::User(format!(
                "{file}: line {}, column {}: {} (expected `(top: [..], front: [..], body: [..], appendix: [..])` with chapter names)",
                e.position.line, e.position.col, e.code
            ))
        })?;
        let mut seen = BTreeSet::new();
        for (_, name) in order.iter() {
            if !seen.insert(name) {
                return Err(ReportError::User(format!(
                    "{file}: the chapter {name:?} stands twice"
                )));
            }
            let template = format!("chapters/{name}.md.j2");
            if chapter(name).is_none() && set.get(&template).is_none() {
                return Err(ReportError::User(format!(
                    "{file}: {name:?} is no chapter of stickslip ({}) and the templates have no {template} for a chapter of your own",
                    CHAPTERS.iter().map(|c| c.name).collect::<Vec<_>>().join(", ")
                )));
            }
        }
        Ok(order)
    }
}

/// What a chapter reads: the result and the unit system, with the formatting shorthands
/// its tables use.
pub struct Context<'a> {
    pub result: &'a StudyResult,
    pub units: UnitSystem,
}

impl Context<'_> {
    /// With the unit table's decimals, thousands grouped: "203.3 klbf", "32,474 lb".
    pub fn decimals(&self, v: f64, q: Q) -> String {
        super::filters::format(v, q, "decimals", self.units).unwrap_or_default()
    }
    /// Three significant figures: "203 klbf".
    pub fn prose(&self, v: f64, q: Q) -> String {
        units::prose(v, q, self.units)
    }
    /// Three significant figures, the other unit system beside: "203 klbf (904 kN)".
    pub fn both(&self, v: f64, q: Q) -> String {
        super::filters::format(v, q, "both", self.units).unwrap_or_default()
    }
    /// The number alone with the unit table's decimals, for a column headed with its unit.
    pub fn number(&self, v: f64, q: Q) -> String {
        if v.is_finite() {
            units::group(&units::number(v, q, self.units))
        } else {
            "–".into()
        }
    }
    /// The number in the other unit system.
    pub fn number_other(&self, v: f64, q: Q) -> String {
        units::group(&units::number(v, q, units::secondary(self.units)))
    }
    pub fn symbol(&self, q: Q) -> &'static str {
        units::unit(q, self.units).symbol
    }
    pub fn symbol_other(&self, q: Q) -> &'static str {
        units::unit(q, units::secondary(self.units)).symbol
    }
    /// "Name [unit]", a column header.
    pub fn header(&self, name: &str, q: Q) -> String {
        format!("{name} [{}]", self.symbol(q))
    }
    /// Three significant figures, or "none required".
    pub fn optional(&self, v: Option<f64>, q: Q) -> String {
        v.map_or_else(|| "none required".into(), |v| self.prose(v, q))
    }
    /// The axes of a chart in the report's units.
    pub fn axes(&self) -> super::plot::Axes {
        super::plot::Axes(self.units)
    }
}

/// What a chapter built for its template: the blocks and charts it may place, and values.
#[derive(Debug, Default)]
pub struct Content {
    pub built: Built,
    pub charts: Vec<Chart>,
    /// values for the template beside the result (a map), by name
    pub values: Value,
}

impl Content {
    pub fn new() -> Content {
        Content::default()
    }

    /// A table, placed with `table("its id")`.
    pub fn table(&mut self, table: Table) {
        self.built
            .blocks
            .insert(table.id.clone(), Some(Block::Table(table)));
    }

    /// A table the chapter has no rows for in this study: `table("id")` places nothing.
    pub fn absent(&mut self, id: &str) {
        self.built.blocks.entry(id.to_string()).or_insert(None);
    }

    /// Two columns of names and values, placed with `table("id")`.
    pub fn key_values(&mut self, id: &str, rows: Vec<(&str, String)>) {
        self.built.blocks.insert(
            id.to_string(),
            Some(Block::KeyValue(KeyValue {
                id: id.to_string(),
                caption: Vec::new(),
                rows: rows
                    .into_iter()
                    .map(|(k, v)| (vec![t(k)], vec![t(v)]))
                    .collect(),
                number: 0,
            })),
        );
    }

    /// A display equation numbered `tag`, placed with `equation("id")`.
    pub fn equation(&mut self, id: &str, tag: &str, typst: Vec<MathPart>, html: Vec<MathPart>) {
        self.built.blocks.insert(
            id.to_string(),
            Some(Block::Equation(Equation {
                tag: tag.to_string(),
                math: Math { typst, html },
            })),
        );
    }

    /// A display equation without values.
    pub fn equation_plain(&mut self, id: &str, tag: &str, typst: &'static str, html: &'static str) {
        self.equation(
            id,
            tag,
            vec![MathPart::Markup(typst)],
            vec![MathPart::Markup(html)],
        );
    }

    /// A chart `id` the chapter may place with `figure("id", "Title")`: `svg` is its drawing,
    /// `None` when there is nothing to draw for this study.
    pub fn chart(&mut self, id: &str, svg: Result<Option<String>, String>) -> Result<(), String> {
        let svg = svg.map_err(|e| format!("chart {id}: {e}"))?;
        self.built.figures.insert(id.to_string(), svg.is_some());
        if let Some(svg) = svg {
            self.charts.push(Chart {
                id: id.to_string(),
                svg,
            });
        }
        Ok(())
    }

    /// The values the template reads beside the result.
    pub fn with_values(mut self, values: Value) -> Content {
        self.values = values;
        self
    }
}

/// Math with values: `Markup` and `Value` parts.
pub fn math_parts(parts: &[(&'static str, Option<String>)]) -> Vec<MathPart> {
    let mut out = Vec::new();
    for (markup, value) in parts {
        if !markup.is_empty() {
            out.push(MathPart::Markup(markup));
        }
        if let Some(v) = value {
            out.push(MathPart::Value(v.clone()));
        }
    }
    out
}

/// The name of a unit system, for the reader.
pub fn system_name(u: UnitSystem) -> &'static str {
    match u {
        UnitSystem::Oilfield => "oilfield (ft, in, klbf, kft·lbf, psi, gpm, ppg)",
        UnitSystem::Si => "SI (m, mm, kN, kN·m, MPa, L/s, kg/m³)",
        UnitSystem::Metric => "metric (m, mm, kN, kN·m, bar, l/min, sg)",
    }
}

/// The report's document and its charts: every chapter of the order of `set`, built and
/// rendered with its template, numbers in `units`.
pub fn document(
    result: &StudyResult,
    units: UnitSystem,
    set: &TemplateSet,
) -> Result<(Document, Vec<Chart>), ReportError> {
    let order = Order::of(set)?;
    let engine = Engine::new(set, units)?;
    let cx = Context { result, units };
    let globals = minijinja::context! {
        units => match units {
            UnitSystem::Oilfield => "oilfield",
            UnitSystem::Si => "si",
            UnitSystem::Metric => "metric",
        },
        unit_system => system_name(units),
    };
    let result_value = Value::from_serialize(result);
    let result_keys: BTreeSet<String> = result_value
        .try_iter()
        .map(|keys| {
            keys.filter_map(|k| k.as_str().map(str::to_string))
                .collect()
        })
        .unwrap_or_default();
    let mut doc = Document::new(result.inputs.name.clone(), String::new());
    let mut charts = Vec::new();
    for (part, name) in order.iter() {
        let (content, template) = match chapter(name) {
            Some(c) => (
                (c.build)(&cx)
                    .map_err(|e| ReportError::Internal(format!("chapter {name}: {e}")))?,
                c.template_name(),
            ),
            None => (Content::new(), format!("chapters/{name}.md.j2")),
        };
        // a chapter's values stand beside the result's, never in place of one
        if let Ok(keys) = content.values.try_iter() {
            for key in keys {
                if let Some(k) = key.as_str().filter(|k| result_keys.contains(*k)) {
                    return Err(ReportError::Internal(format!(
                        "chapter {name}: its value {k:?} would hide the result's {k:?}"
                    )));
                }
            }
        }
        let context = merge_maps([
            result_value.clone(),
            globals.clone(),
            content.values.clone(),
        ]);
        let parsed = engine.chapter(name, &template, context, &content.built)?;
        if let Some(title) = parsed.title {
            doc.title = title;
        }
        if let Some(subtitle) = parsed.subtitle {
            doc.subtitle = subtitle;
        }
        let misplaced = |what: &str| {
            engine.error(
                &template,
                format!(
                    "template {}: {what} (the chapter {name} is in the part {part:?} of the order)",
                    set.describe(&template)
                ),
            )
        };
        match part {
            Part::Top => {
                if !parsed.sections.is_empty() {
                    return Err(misplaced(
                        "a heading above the title (the top takes no sections)",
                    ));
                }
                doc.top.extend(parsed.blocks);
            }
            Part::Front | Part::Body | Part::Appendix => {
                if !parsed.blocks.is_empty() {
                    return Err(misplaced("text before the chapter's first heading"));
                }
                let list = match part {
                    Part::Front => &mut doc.front,
                    Part::Body => &mut doc.body,
                    _ => &mut doc.appendix,
                };
                list.extend(parsed.sections);
            }
        }
        charts.extend(content.charts);
    }
    let doc = doc.finish().map_err(|e| {
        if set.overridden() {
            ReportError::User(e)
        } else {
            ReportError::Internal(e)
        }
    })?;
    Ok((doc, charts))
}
