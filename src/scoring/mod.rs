//! Trade-study scoring of the tool concepts (thesis section 7.4, Tables 10 and 11, Figure 35).
//!
//! A criteria file ([`CriteriaFile`], `concepts/criteria.ron`) holds one score from 0
//! (catastrophic) to 10 (optimal) per criterion and concept, with the comment behind it and a
//! relative weight. [`score`] aggregates the table with one of three [`Method`]s, finds for
//! each criterion the weight range over which the leader stays on top ([`stability`]), and
//! samples the weights at random to give rank probabilities ([`montecarlo`], SMAA).
//! [`ahp`] turns pairwise comparisons into weights.
//!
//! Weights are relative: they are always normalised to sum 1 before use.

pub mod ahp;
pub mod methods;
pub mod montecarlo;
pub mod stability;

use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::input::{Checker, InputError, Study};
pub use methods::{Method, Scorer};
pub use montecarlo::{MonteCarloResult, MonteCarloSettings, WeightDistribution};
pub use stability::StabilityInterval;

/// The embedded default criteria: thesis Tables 10 and 11.
pub const DEFAULT_CRITERIA: &str = include_str!("../../concepts/criteria.ron");
pub const DEFAULT_CRITERIA_LABEL: &str = "embedded default criteria (concepts/criteria.ron)";

/// Lowest and highest score on the thesis's scale (Figure 35).
pub const SCORE_RANGE: (f64, f64) = (0.0, 10.0);

// ---------------------------------------------------------------------------------------
// Files as the user writes them
// ---------------------------------------------------------------------------------------

/// `concepts/criteria.ron`.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields, rename = "Criteria")]
pub struct CriteriaFile {
    /// Concept names, in the column order of `scores`.
    pub concepts: Vec<String>,
    pub criteria: Vec<CriterionFile>,
}

#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct CriterionFile {
    pub name: String,
    /// Relative weight (default 1); normalised with the others to sum 1.
    #[serde(default = "one")]
    pub weight: f64,
    /// One score per concept, 0–10.
    pub scores: Vec<f64>,
    /// Why each concept got its score (thesis Table 10), one per concept or none.
    #[serde(default)]
    pub comments: Vec<String>,
    /// Take the scores from a concept-model number instead.
    #[serde(default)]
    pub derived: Option<DerivedFile>,
}

fn one() -> f64 {
    1.0
}

/// A score computed from a named number: `<input>.<concept>` through a linear scale.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct DerivedFile {
    /// Name of the number, e.g. `added_seconds_per_connection`; looked up per concept as
    /// `added_seconds_per_connection.swivel_sub`.
    pub input: String,
    pub scale: LinearScale,
    /// Use the derived score by default (otherwise only with `--derived`).
    #[serde(default)]
    pub enabled: bool,
}

/// Linear map from an input number to a score, clamped at both ends:
/// `input.0 → score.0`, `input.1 → score.1`, and outside that range the nearer end's score.
#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct LinearScale {
    /// Two input values (in the unit the input's name states), distinct.
    pub input: (f64, f64),
    /// The scores at those two values, each 0–10.
    pub score: (f64, f64),
}

impl LinearScale {
    /// Score for an input value `x`: `s0 + (s1 − s0)·clamp((x − x0)/(x1 − x0), 0, 1)`.
    pub fn score(&self, x: f64) -> f64 {
        let (x0, x1) = self.input;
        let (s0, s1) = self.score;
        let t = ((x - x0) / (x1 - x0)).clamp(0.0, 1.0);
        s0 + (s1 - s0) * t
    }
}

/// The optional `scoring: (...)` section of a study file.
#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ScoringFile {
    /// Criteria file, relative to the study file (default: the embedded thesis criteria).
    #[serde(default)]
    pub criteria: Option<String>,
    /// The study's concept names; the criteria file must score exactly these (default: the
    /// three modelled concepts, PDM tool, swivel sub and rotating IRN).
    #[serde(default)]
    pub concepts: Option<Vec<String>>,
    /// Weights by criterion name (case-insensitive, unambiguous prefixes accepted).
    #[serde(default)]
    pub weights: BTreeMap<String, f64>,
    #[serde(default)]
    pub method: Option<Method>,
    /// Monte-Carlo weight samples (0 = none).
    #[serde(default)]
    pub samples: Option<u64>,
    #[serde(default)]
    pub seed: Option<u64>,
    /// Monte-Carlo weights around the set weights, each × (1 ± spread); absent: uniform on
    /// the simplex.
    #[serde(default)]
    pub spread: Option<f64>,
}

/// A weights file (`--weights FILE.ron`): plain weights, or AHP pairwise comparisons.
#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields, rename = "Weights")]
pub struct WeightsFile {
    /// Weights by criterion name; criteria not named keep theirs.
    #[serde(default)]
    pub weights: BTreeMap<String, f64>,
    /// Weights from pairwise comparisons; criteria not compared get weight 0.
    #[serde(default)]
    pub ahp: Option<AhpFile>,
}

/// Saaty's pairwise comparison matrix: `matrix[i][j]` is how much more important
/// `criteria[i]` is than `criteria[j]` (1 equal … 9 extreme), `matrix[j][i] = 1/matrix[i][j]`.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct AhpFile {
    pub criteria: Vec<String>,
    pub matrix: Vec<Vec<f64>>,
}

// ---------------------------------------------------------------------------------------
// Checked criteria
// ---------------------------------------------------------------------------------------

#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Derived {
    pub input: String,
    pub scale: LinearScale,
    pub enabled: bool,
}

#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Criterion {
    pub name: String,
    /// raw relative weight [-]
    pub weight: f64,
    /// per concept, 0–10
    pub scores: Vec<f64>,
    /// per concept (empty strings when the file gave none)
    pub comments: Vec<String>,
    pub derived: Option<Derived>,
}

/// A checked criteria table.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Criteria {
    pub concepts: Vec<String>,
    pub criteria: Vec<Criterion>,
    pub origin: String,
}

/// Key used to compare names: lower case, `-`/`_`/spaces folded to one space.
pub fn name_key(name: &str) -> String {
    let folded: String = name
        .chars()
        .map(|c| {
            if c == '-' || c == '_' {
                ' '
            } else {
                c.to_ascii_lowercase()
            }
        })
        .collect();
    folded.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// Identifier form of a concept name for derived-input keys: `Swivel sub` → `swivel_sub`.
pub fn concept_slug(name: &str) -> String {
    let s: String = name
        .chars()
        .map(|c| {
            if c.is_alphanumeric() {
                c.to_ascii_lowercase()
            } else {
                '_'
            }
        })
        .collect();
    s.split('_')
        .filter(|p| !p.is_empty())
        .collect::<Vec<_>>()
        .join("_")
}

/// Find `query` among `names`: exact (case-insensitive) match first, then a unique prefix.
/// `what` names the kind of thing for the message ("criterion").
pub fn resolve_name(query: &str, names: &[String], what: &str) -> Result<usize, String> {
    let q = name_key(query);
    let valid = || {
        names
            .iter()
            .map(|n| format!("\"{n}\""))
            .collect::<Vec<_>>()
            .join(", ")
    };
    if q.is_empty() {
        return Err(format!("empty {what} name; valid: {}", valid()));
    }
    if let Some(i) = names.iter().position(|n| name_key(n) == q) {
        return Ok(i);
    }
    let matches: Vec<usize> = (0..names.len())
        .filter(|&i| name_key(&names[i]).starts_with(&q))
        .collect();
    match matches.as_slice() {
        [i] => Ok(*i),
        [] => Err(format!("unknown {what} \"{query}\"; valid (case-insensitive, unambiguous prefixes accepted): {}", valid())),
        many => Err(format!(
            "\"{query}\" is ambiguous: it starts {} {what} names ({}); type more of the name",
            many.len(),
            many.iter().map(|&i| format!("\"{}\"", names[i])).collect::<Vec<_>>().join(", ")
        )),
    }
}

fn check_weight(c: &Checker, field: &str, w: f64) -> Result<f64, InputError> {
    if !w.is_finite() || w < 0.0 {
        return Err(c.field_error(
            field,
            w,
            "expected a finite weight ≥ 0 (weights are relative and normalised to sum 1)",
        ));
    }
    Ok(w)
}

fn check_score(c: &Checker, field: &str, s: f64) -> Result<f64, InputError> {
    let (lo, hi) = SCORE_RANGE;
    if !s.is_finite() || !(lo..=hi).contains(&s) {
        return Err(c.field_error(
            field,
            s,
            "expected a score from 0 (catastrophic) to 10 (optimal), thesis Figure 35",
        ));
    }
    Ok(s)
}

impl Criteria {
    /// Parse and check RON criteria text.
    pub fn from_text(text: &str, origin: &str) -> Result<Criteria, InputError> {
        let file: CriteriaFile =
            crate::input::ron_options()
                .from_str(text)
                .map_err(|e| InputError::Syntax {
                    origin: origin.to_string(),
                    line: e.position.line,
                    column: e.position.col,
                    message: e.code.to_string(),
                })?;
        Criteria::from_file(file, origin)
    }

    /// The embedded thesis criteria (Tables 10 and 11).
    pub fn thesis() -> Result<Criteria, InputError> {
        Criteria::from_text(DEFAULT_CRITERIA, DEFAULT_CRITERIA_LABEL)
    }

    pub fn from_path(path: &Path) -> Result<Criteria, InputError> {
        let text = std::fs::read_to_string(path).map_err(|e| InputError::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        Criteria::from_text(&text, &path.display().to_string())
    }

    /// Check a deserialized criteria file.
    pub fn from_file(file: CriteriaFile, origin: &str) -> Result<Criteria, InputError> {
        let c = Checker { origin };
        if file.concepts.is_empty() {
            return Err(c.invalid("`concepts` is empty: list the concept names, e.g. [\"PDM tool\", \"Swivel sub\", \"Rotating IRN\"]"));
        }
        for (j, name) in file.concepts.iter().enumerate() {
            if name_key(name).is_empty() {
                return Err(c.field_error(
                    &format!("concepts.{j}"),
                    format!("\"{name}\""),
                    "expected a non-empty concept name",
                ));
            }
            if let Some(k) = file.concepts[..j]
                .iter()
                .position(|o| name_key(o) == name_key(name))
            {
                return Err(c.field_error(
                    &format!("concepts.{j}"),
                    format!("\"{name}\""),
                    format!("repeats concepts.{k} (names are compared case-insensitively)"),
                ));
            }
        }
        if file.criteria.is_empty() {
            return Err(c.invalid("`criteria` is empty: give at least one criterion, e.g. (name: \"Cost\", scores: [6, 8, 5])"));
        }
        let m = file.concepts.len();
        let mut criteria = Vec::with_capacity(file.criteria.len());
        for (i, cf) in file.criteria.iter().enumerate() {
            let f = |name: &str| format!("criteria.{i}.{name}");
            if name_key(&cf.name).is_empty() {
                return Err(c.field_error(
                    &f("name"),
                    format!("\"{}\"", cf.name),
                    "expected a non-empty criterion name",
                ));
            }
            if let Some(k) = file.criteria[..i]
                .iter()
                .position(|o| name_key(&o.name) == name_key(&cf.name))
            {
                return Err(c.field_error(
                    &f("name"),
                    format!("\"{}\"", cf.name),
                    format!("repeats criteria.{k} (names are compared case-insensitively)"),
                ));
            }
            let weight = check_weight(&c, &f("weight"), cf.weight)?;
            if cf.scores.len() != m {
                return Err(c.field_error(
                    &f("scores"),
                    format!("{:?}", cf.scores),
                    format!(
                        "\"{}\" needs one score per concept: {m} ({})",
                        cf.name,
                        file.concepts.join(", ")
                    ),
                ));
            }
            let mut scores = Vec::with_capacity(m);
            for (j, &s) in cf.scores.iter().enumerate() {
                scores.push(check_score(
                    &c,
                    &format!(
                        "criteria.{i}.scores.{j} (\"{}\", {})",
                        cf.name, file.concepts[j]
                    ),
                    s,
                )?);
            }
            let comments = if cf.comments.is_empty() {
                vec![String::new(); m]
            } else if cf.comments.len() == m {
                cf.comments.clone()
            } else {
                return Err(c.field_error(
                    &f("comments"),
                    format!("{} comments", cf.comments.len()),
                    format!("expected none or one per concept ({m})"),
                ));
            };
            let derived = match &cf.derived {
                None => None,
                Some(d) => {
                    if d.input.trim().is_empty() {
                        return Err(c.field_error(&f("derived.input"), "\"\"", "expected the name of a concept-model number, e.g. \"added_seconds_per_connection\""));
                    }
                    let (x0, x1) = d.scale.input;
                    if !x0.is_finite() || !x1.is_finite() || x0 == x1 {
                        return Err(c.field_error(
                            &f("derived.scale.input"),
                            format!("({x0}, {x1})"),
                            "expected two different finite input values",
                        ));
                    }
                    check_score(&c, &f("derived.scale.score.0"), d.scale.score.0)?;
                    check_score(&c, &f("derived.scale.score.1"), d.scale.score.1)?;
                    Some(Derived {
                        input: d.input.trim().to_string(),
                        scale: d.scale,
                        enabled: d.enabled,
                    })
                }
            };
            criteria.push(Criterion {
                name: cf.name.clone(),
                weight,
                scores,
                comments,
                derived,
            });
        }
        Ok(Criteria {
            concepts: file.concepts,
            criteria,
            origin: origin.to_string(),
        })
    }

    pub fn criterion_names(&self) -> Vec<String> {
        self.criteria.iter().map(|c| c.name.clone()).collect()
    }

    /// Check the criteria score exactly the study's concepts (case-insensitive, any order)
    /// and reorder the columns to the study's order.
    pub fn match_concepts(
        &mut self,
        study_concepts: &[String],
        study_origin: &str,
    ) -> Result<(), InputError> {
        let mine: Vec<String> = self.concepts.iter().map(|n| name_key(n)).collect();
        let theirs: Vec<String> = study_concepts.iter().map(|n| name_key(n)).collect();
        let mut a = mine.clone();
        let mut b = theirs.clone();
        a.sort();
        b.sort();
        if a != b {
            return Err(InputError::Invalid {
                origin: self.origin.clone(),
                message: format!(
                    "the criteria score the concepts [{}] but the study ({study_origin}) has [{}]: they must name the same concepts",
                    self.concepts.join(", "),
                    study_concepts.join(", ")
                ),
            });
        }
        let order: Vec<usize> = theirs
            .iter()
            .map(|t| mine.iter().position(|m| m == t).unwrap_or(0))
            .collect();
        self.concepts = order.iter().map(|&j| self.concepts[j].clone()).collect();
        for cr in &mut self.criteria {
            cr.scores = order.iter().map(|&j| cr.scores[j]).collect();
            cr.comments = order.iter().map(|&j| cr.comments[j].clone()).collect();
        }
        Ok(())
    }
}

// ---------------------------------------------------------------------------------------
// Derived inputs
// ---------------------------------------------------------------------------------------

/// Named numbers from the concept models, looked up as `<input>.<concept>`
/// (e.g. `added_seconds_per_connection.swivel_sub`). Keys are compared after folding case
/// and turning spaces and hyphens into underscores, so `added_seconds_per_connection.Swivel sub`
/// finds the same number.
pub trait DerivedInputs {
    fn value(&self, name: &str) -> Option<f64>;
}

fn input_key(name: &str) -> String {
    name.split('.')
        .map(concept_slug)
        .collect::<Vec<_>>()
        .join(".")
}

impl DerivedInputs for BTreeMap<String, f64> {
    fn value(&self, name: &str) -> Option<f64> {
        let key = input_key(name);
        self.get(name).copied().or_else(|| {
            self.iter()
                .find(|(k, _)| input_key(k) == key)
                .map(|(_, v)| *v)
        })
    }
}

impl DerivedInputs for HashMap<String, f64> {
    fn value(&self, name: &str) -> Option<f64> {
        let key = input_key(name);
        self.get(name).copied().or_else(|| {
            self.iter()
                .find(|(k, _)| input_key(k) == key)
                .map(|(_, v)| *v)
        })
    }
}

/// The concept models' numbers (issue 4, [`crate::concepts::evaluate`]) under the names
/// derived criteria look up, per concept slug (`pdm_tool`, `swivel_sub`, `rotating_irn`):
///
/// - `added_seconds_per_connection.<c>` [s], `added_hours_per_trip.<c>` [h],
///   `added_cost_per_trip_usd.<c>` [USD], `installation_hours_per_trip.<c>` [h],
///   `gross_weight_kg.<c>` [kg], `feasible.<c>` (1 or 0);
/// - `margin.<check>.<c>`: every check's margin, capacity/requirement − 1 (e.g.
///   `margin.rkb_power.rotating_irn`);
/// - `power_margin.<c>`: the smallest margin of the checks about power (none for a concept
///   that draws no power, such as the mechanically switched swivel sub).
pub fn concept_inputs(results: &crate::concepts::ConceptResults) -> BTreeMap<String, f64> {
    let mut out = BTreeMap::new();
    for c in &results.concepts {
        let slug = concept_slug(&c.name);
        let mut put = |name: &str, v: f64| {
            if v.is_finite() {
                out.insert(format!("{name}.{slug}"), v);
            }
        };
        put(
            "added_seconds_per_connection",
            c.added_seconds_per_connection,
        );
        put("added_hours_per_trip", c.added_hours_per_trip);
        put("added_cost_per_trip_usd", c.added_cost_per_trip_usd);
        put("installation_hours_per_trip", c.installation_hours_per_trip);
        put("gross_weight_kg", c.gross_weight_kg);
        put("feasible", if c.feasible { 1.0 } else { 0.0 });
        let mut power: Option<f64> = None;
        for check in &c.checks {
            if let Some(m) = check.margin {
                put(&format!("margin.{}", concept_slug(&check.name)), m);
                if check.name.to_ascii_lowercase().contains("power") {
                    power = Some(power.map_or(m, |p: f64| p.min(m)));
                }
            }
        }
        if let Some(p) = power {
            put("power_margin", p);
        }
    }
    out
}

/// No concept-model numbers at all.
pub struct NoInputs;

impl DerivedInputs for NoInputs {
    fn value(&self, _: &str) -> Option<f64> {
        None
    }
}

/// Where a cell's score came from.
#[derive(Clone, Debug, Serialize, PartialEq)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum ScoreSource {
    /// typed into the criteria file (the thesis's subjective score)
    Subjective,
    /// computed from a concept-model number through the criterion's scale
    Derived {
        input: String,
        value: f64,
        subjective_score: f64,
    },
}

/// The score matrix after derived criteria are resolved.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct ScoreTable {
    pub concepts: Vec<String>,
    pub criteria: Vec<String>,
    /// `scores[criterion][concept]`, 0–10
    pub scores: Vec<Vec<f64>>,
    pub sources: Vec<Vec<ScoreSource>>,
    pub comments: Vec<Vec<String>>,
    /// raw relative weights from the criteria file
    pub weights: Vec<f64>,
}

impl ScoreTable {
    /// Resolve derived criteria: a criterion with `derived` uses its scale on the numbers in
    /// `inputs` when it is enabled (in the file, or for all with `force_derived`) and every
    /// concept's number is there; otherwise the subjective score stays, with a note.
    pub fn build(
        criteria: &Criteria,
        inputs: &dyn DerivedInputs,
        force_derived: bool,
        notes: &mut Vec<String>,
    ) -> Result<ScoreTable, InputError> {
        let mut scores = Vec::new();
        let mut sources = Vec::new();
        for (i, cr) in criteria.criteria.iter().enumerate() {
            let mut row = cr.scores.clone();
            let mut src = vec![ScoreSource::Subjective; row.len()];
            if let Some(d) = cr.derived.as_ref().filter(|d| d.enabled || force_derived) {
                let keys: Vec<String> = criteria
                    .concepts
                    .iter()
                    .map(|c| format!("{}.{}", d.input, concept_slug(c)))
                    .collect();
                let values: Vec<Option<f64>> = keys.iter().map(|k| inputs.value(k)).collect();
                let missing: Vec<&str> = keys
                    .iter()
                    .zip(&values)
                    .filter(|(_, v)| v.is_none())
                    .map(|(k, _)| k.as_str())
                    .collect();
                if missing.is_empty() {
                    for (j, v) in values.iter().enumerate() {
                        let v = v.unwrap_or(f64::NAN);
                        if !v.is_finite() {
                            return Err(InputError::Invalid {
                                origin: criteria.origin.clone(),
                                message: format!("criteria.{i} (\"{}\"): derived input `{}` = {v} is not a finite number", cr.name, keys[j]),
                            });
                        }
                        row[j] = d.scale.score(v);
                        src[j] = ScoreSource::Derived {
                            input: keys[j].clone(),
                            value: v,
                            subjective_score: cr.scores[j],
                        };
                    }
                } else {
                    notes.push(format!("\"{}\": derived from `{}` but no number for {}; the subjective scores are used", cr.name, d.input, missing.join(", ")));
                }
            }
            scores.push(row);
            sources.push(src);
        }
        Ok(ScoreTable {
            concepts: criteria.concepts.clone(),
            criteria: criteria.criterion_names(),
            scores,
            sources,
            comments: criteria
                .criteria
                .iter()
                .map(|c| c.comments.clone())
                .collect(),
            weights: criteria.criteria.iter().map(|c| c.weight).collect(),
        })
    }

    /// Row-major `criteria × concepts` scores.
    pub fn flat(&self) -> Vec<f64> {
        self.scores.iter().flatten().copied().collect()
    }
}

// ---------------------------------------------------------------------------------------
// Weights
// ---------------------------------------------------------------------------------------

/// Apply `NAME=W` pairs (criterion names case-insensitive with unambiguous prefixes) to raw
/// weights. `origin` says where they came from for messages (`--weight`, a file…).
pub fn apply_named_weights<'a>(
    weights: &mut [f64],
    names: &[String],
    pairs: impl IntoIterator<Item = (&'a str, f64)>,
    origin: &str,
) -> Result<(), InputError> {
    let c = Checker { origin };
    for (name, w) in pairs {
        let i = resolve_name(name, names, "criterion")
            .map_err(|m| c.field_error("weight", format!("\"{name}\""), m))?;
        weights[i] = check_weight(&c, &format!("weight for \"{}\"", names[i]), w)?;
    }
    Ok(())
}

/// Parse one `--weight NAME=W` argument.
pub fn parse_weight_arg(arg: &str) -> Result<(String, f64), InputError> {
    let err = |m: String| InputError::Override {
        arg: arg.to_string(),
        message: m,
    };
    let (name, value) = arg.rsplit_once('=').ok_or_else(|| {
        err("expected NAME=W, e.g. --weight cost=3 or --weight \"gross weight=0.5\"".into())
    })?;
    let w: f64 = value
        .trim()
        .parse()
        .map_err(|_| err(format!("weight \"{}\" is not a number", value.trim())))?;
    if !w.is_finite() || w < 0.0 {
        return Err(err(format!(
            "weight {w} for \"{}\": expected a finite number ≥ 0",
            name.trim()
        )));
    }
    Ok((name.trim().to_string(), w))
}

/// Read a weights file and apply it to raw `weights`. Returns the AHP result when the file
/// used pairwise comparisons.
pub fn apply_weights_file(
    weights: &mut [f64],
    names: &[String],
    path: &Path,
) -> Result<Option<AhpWeights>, InputError> {
    let origin = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| InputError::Io {
        path: origin.clone(),
        message: e.to_string(),
    })?;
    apply_weights_text(weights, names, &text, &origin)
}

/// AHP weights as applied to the criteria.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct AhpWeights {
    pub criteria: Vec<String>,
    pub result: ahp::AhpResult,
    /// criteria not in the comparison, set to weight 0
    pub not_compared: Vec<String>,
}

pub fn apply_weights_text(
    weights: &mut [f64],
    names: &[String],
    text: &str,
    origin: &str,
) -> Result<Option<AhpWeights>, InputError> {
    let file: WeightsFile =
        crate::input::ron_options()
            .from_str(text)
            .map_err(|e| InputError::Syntax {
                origin: origin.to_string(),
                line: e.position.line,
                column: e.position.col,
                message: e.code.to_string(),
            })?;
    let c = Checker { origin };
    let mut ahp_out = None;
    if let Some(a) = &file.ahp {
        let mut idx = Vec::new();
        for (k, n) in a.criteria.iter().enumerate() {
            let i = resolve_name(n, names, "criterion")
                .map_err(|m| c.field_error(&format!("ahp.criteria.{k}"), format!("\"{n}\""), m))?;
            if idx.contains(&i) {
                return Err(c.field_error(
                    &format!("ahp.criteria.{k}"),
                    format!("\"{n}\""),
                    format!("\"{}\" is compared twice", names[i]),
                ));
            }
            idx.push(i);
        }
        let result = ahp::priorities(&a.matrix)
            .map_err(|m| c.field_error("ahp.matrix", format!("{} rows", a.matrix.len()), m))?;
        if result.weights.len() != idx.len() {
            return Err(c.field_error(
                "ahp.matrix",
                format!("{}×{}", a.matrix.len(), a.matrix.len()),
                format!(
                    "expected a {0}×{0} matrix, one row and column per compared criterion",
                    idx.len()
                ),
            ));
        }
        let mut not_compared = Vec::new();
        for (i, w) in weights.iter_mut().enumerate() {
            match idx.iter().position(|&k| k == i) {
                Some(p) => *w = result.weights[p],
                None => {
                    *w = 0.0;
                    not_compared.push(names[i].clone());
                }
            }
        }
        ahp_out = Some(AhpWeights {
            criteria: idx.iter().map(|&i| names[i].clone()).collect(),
            result,
            not_compared,
        });
    }
    apply_named_weights(
        weights,
        names,
        file.weights.iter().map(|(k, v)| (k.as_str(), *v)),
        origin,
    )?;
    Ok(ahp_out)
}

/// Normalise raw weights to sum 1. Errors when they are all zero.
pub fn normalise_weights(raw: &[f64]) -> Result<Vec<f64>, String> {
    if raw.iter().any(|w| !w.is_finite() || *w < 0.0) {
        return Err("weights must be finite and ≥ 0".into());
    }
    let sum: f64 = raw.iter().sum();
    if sum <= 0.0 {
        return Err(
            "all criterion weights are zero: give at least one criterion a weight above 0".into(),
        );
    }
    Ok(raw.iter().map(|w| w / sum).collect())
}

// ---------------------------------------------------------------------------------------
// The whole scoring
// ---------------------------------------------------------------------------------------

/// Everything [`score`] needs besides the table.
#[derive(Clone, Debug)]
pub struct ScoreSettings {
    pub method: Method,
    /// raw relative weights, one per criterion
    pub weights: Vec<f64>,
    /// `None`: no Monte-Carlo run
    pub monte_carlo: Option<MonteCarloSettings>,
}

/// One row of the scored table.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct CriterionRow {
    pub name: String,
    /// raw relative weight
    pub weight: f64,
    /// weight / sum of weights
    pub normalised_weight: f64,
    pub scores: Vec<f64>,
    pub sources: Vec<ScoreSource>,
    pub comments: Vec<String>,
    /// every concept scores the same: the criterion cannot change the ranking
    pub indifferent: bool,
}

/// The result of [`score`]; its field names are the `--json` contract.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct ScoreResult {
    pub method: Method,
    /// how the method treats the scores, in words
    pub normalisation: String,
    pub concepts: Vec<String>,
    pub criteria: Vec<CriterionRow>,
    /// the method's score per concept (weighted sum: weighted mean score 0–10; weighted
    /// product: weighted geometric mean 0–10; TOPSIS: closeness 0–1)
    pub scores: Vec<f64>,
    /// Σ n·wᵢ·sᵢⱼ with the weights normalised to mean 1: Table 11's totals for equal weights
    pub totals: Vec<f64>,
    /// totals / n: Table 11's averages for equal weights
    pub averages: Vec<f64>,
    /// concept names, best first (ties keep file order)
    pub ranking: Vec<String>,
    /// 1-based rank per concept (tied concepts share the better rank)
    pub ranks: Vec<usize>,
    pub recommendation: String,
    pub stability: Vec<StabilityInterval>,
    /// `rank_probabilities[concept][rank]` from the Monte-Carlo run (empty without one)
    pub rank_probabilities: Vec<Vec<f64>>,
    pub monte_carlo: Option<MonteCarloResult>,
    pub ahp: Option<AhpWeights>,
    pub notes: Vec<String>,
}

/// Relative tolerance under which two method scores count as tied.
pub const TIE_TOLERANCE: f64 = 1e-12;

pub(crate) fn tied(a: f64, b: f64) -> bool {
    (a - b).abs() <= TIE_TOLERANCE * a.abs().max(b.abs()).max(1.0)
}

/// Concept indices best first; ties keep the lower index first.
pub fn ranking_order(scores: &[f64]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..scores.len()).collect();
    order.sort_by(|&a, &b| {
        if tied(scores[a], scores[b]) {
            a.cmp(&b)
        } else {
            scores[b].total_cmp(&scores[a])
        }
    });
    order
}

/// Score the table: the method's scores and ranking, Table 11's totals and averages, the
/// weight-stability interval of each criterion and, when asked, the Monte-Carlo rank
/// probabilities. `progress` is called with the number of samples done so far.
pub fn score(
    table: &ScoreTable,
    settings: &ScoreSettings,
    progress: &(dyn Fn(u64) + Sync),
) -> Result<ScoreResult, String> {
    let n = table.criteria.len();
    let m = table.concepts.len();
    if settings.weights.len() != n {
        return Err(format!(
            "{} weights for {n} criteria",
            settings.weights.len()
        ));
    }
    let weights = normalise_weights(&settings.weights)?;
    let mut notes = vec!["weights are normalised to sum 1 before scoring".to_string()];
    let flat = table.flat();
    let scorer = Scorer::new(settings.method, &flat, n, m);
    notes.extend(scorer.notes(&table.criteria));
    let mut scores = vec![0.0; m];
    scorer.scores_into(&weights, &mut scores);
    let notes_for_scores = scorer.degenerate_note(&weights, &table.criteria, &table.concepts);
    notes.extend(notes_for_scores);

    // n·wᵢ from the raw weights directly, so equal weights give exactly 1 (Table 11's sums)
    let raw_sum: f64 = settings.weights.iter().sum();
    let mut totals = vec![0.0; m];
    for (i, row) in table.scores.iter().enumerate() {
        let scale = settings.weights[i] * n as f64 / raw_sum;
        for (j, s) in row.iter().enumerate() {
            totals[j] += scale * s;
        }
    }
    let averages: Vec<f64> = totals.iter().map(|t| t / n as f64).collect();

    let order = ranking_order(&scores);
    let mut ranks = vec![0; m];
    for (pos, &j) in order.iter().enumerate() {
        ranks[j] = if pos > 0 && tied(scores[j], scores[order[pos - 1]]) {
            ranks[order[pos - 1]]
        } else {
            pos + 1
        };
    }
    for pos in 1..m {
        let (a, b) = (order[pos - 1], order[pos]);
        if tied(scores[a], scores[b]) {
            notes.push(format!(
                "{} and {} tie on {} ({:.4}); the ranking keeps the file order",
                table.concepts[a],
                table.concepts[b],
                settings.method.label(),
                scores[a]
            ));
        }
    }
    if m == 1 {
        notes.push(format!(
            "only one concept ({}): it ranks first under any weights",
            table.concepts[0]
        ));
    }

    let stability = stability::intervals(
        &scorer,
        &weights,
        &table.criteria,
        &table.concepts,
        &settings.weights,
    );
    let (rank_probabilities, monte_carlo) = match &settings.monte_carlo {
        Some(mc) => {
            let r = montecarlo::run(&scorer, &weights, mc, progress)?;
            (r.rank_probabilities.clone(), Some(r))
        }
        None => (Vec::new(), None),
    };
    if let Some(mc) = &monte_carlo {
        notes.extend(mc.notes.iter().cloned());
    }

    let criteria = (0..n)
        .map(|i| CriterionRow {
            name: table.criteria[i].clone(),
            weight: settings.weights[i],
            normalised_weight: weights[i],
            scores: table.scores[i].clone(),
            sources: table.sources[i].clone(),
            comments: table.comments[i].clone(),
            indifferent: table.scores[i].iter().all(|s| *s == table.scores[i][0]),
        })
        .collect();
    Ok(ScoreResult {
        method: settings.method,
        normalisation: settings.method.normalisation().to_string(),
        concepts: table.concepts.clone(),
        criteria,
        scores,
        totals,
        averages,
        ranking: order.iter().map(|&j| table.concepts[j].clone()).collect(),
        ranks,
        recommendation: table.concepts[order[0]].clone(),
        stability,
        rank_probabilities,
        monte_carlo,
        ahp: None,
        notes,
    })
}

// ---------------------------------------------------------------------------------------
// Study integration
// ---------------------------------------------------------------------------------------

/// The study's scoring settings, checked, with the criteria loaded.
#[derive(Clone, Debug)]
pub struct StudyScoring {
    pub criteria: Criteria,
    /// raw weights after the study's `scoring.weights`
    pub weights: Vec<f64>,
    pub method: Method,
    pub samples: u64,
    pub seed: u64,
    pub spread: Option<f64>,
}

/// Default number of Monte-Carlo weight samples for `stickslip score`.
pub const DEFAULT_SAMPLES: u64 = 100_000;
/// Default seed.
pub const DEFAULT_SEED: u64 = 1;

/// The study's concepts: `scoring.concepts` when given, else the three the concept models
/// evaluate (thesis chapter 7: PDM tool, swivel sub, rotating IRN).
pub fn study_concepts(study: &Study) -> Vec<String> {
    match study.file.scoring.as_ref().and_then(|s| s.concepts.clone()) {
        Some(c) => c,
        None => [
            crate::concepts::PDM_TOOL,
            crate::concepts::SWIVEL_SUB,
            crate::concepts::ROTATING_IRN,
        ]
        .iter()
        .map(|s| s.to_string())
        .collect(),
    }
}

/// Read the study's optional `scoring` section: the criteria file (relative to `base_dir`,
/// the study file's folder; default the embedded thesis criteria), its concept check, and
/// the study's weights, method and Monte-Carlo settings.
/// `criteria_override` (e.g. `--criteria FILE`) replaces the study's criteria file.
pub fn from_study(
    study: &Study,
    base_dir: Option<&Path>,
    criteria_override: Option<&Path>,
) -> Result<StudyScoring, InputError> {
    let section = study.file.scoring.clone().unwrap_or_default();
    let c = Checker {
        origin: &study.origin,
    };
    let mut criteria = match (criteria_override, &section.criteria) {
        (Some(p), _) => Criteria::from_path(p)?,
        (None, None) => Criteria::thesis()?,
        (None, Some(p)) => {
            let resolved: PathBuf = match base_dir {
                Some(d) if Path::new(p).is_relative() => d.join(p),
                _ => PathBuf::from(p),
            };
            let text = std::fs::read_to_string(&resolved).map_err(|e| {
                c.field_error(
                    "scoring.criteria",
                    format!("\"{p}\""),
                    format!("cannot read {}: {e}", resolved.display()),
                )
            })?;
            Criteria::from_text(&text, &resolved.display().to_string())?
        }
    };
    criteria.match_concepts(&study_concepts(study), &study.origin)?;
    let names = criteria.criterion_names();
    let mut weights: Vec<f64> = criteria.criteria.iter().map(|c| c.weight).collect();
    let origin = format!("{} (scoring.weights)", study.origin);
    apply_named_weights(
        &mut weights,
        &names,
        section.weights.iter().map(|(k, v)| (k.as_str(), *v)),
        &origin,
    )?;
    if let Some(s) = section.spread {
        c.number_in("scoring.spread", s, 0.0, 1.0, false)?;
    }
    Ok(StudyScoring {
        criteria,
        weights,
        method: section.method.unwrap_or_default(),
        samples: section.samples.unwrap_or(DEFAULT_SAMPLES),
        seed: section.seed.unwrap_or(DEFAULT_SEED),
        spread: section.spread,
    })
}
