//! The trade study's files: the optional `scoring: (...)` section of a study, the criteria
//! file (`concepts/criteria.ron`, thesis Tables 10 and 11), weights files with plain weights
//! or AHP pairwise comparisons, and `--weight NAME=W` arguments; all checked into
//! [`crate::domain::scoring`] values.

use std::collections::BTreeMap;
use std::path::Path;

use serde::{Deserialize, Serialize};

use super::check::{Checker, Diagnostic, SourceMap};
use super::concepts::CustomConceptFile;
use super::{parse_ron, read_file, resolve, InputError};
use crate::domain::scoring::{
    name_key, resolve_name, Criteria, Criterion, Derived, LinearScale, Method, ScoringSettings,
    DEFAULT_SAMPLES, DEFAULT_SEED,
};
use crate::scoring::ahp;
use crate::scoring::AhpWeights;

/// The embedded default criteria: thesis Tables 10 and 11.
pub const DEFAULT_CRITERIA: &str = include_str!("../../concepts/criteria.ron");
pub const DEFAULT_CRITERIA_LABEL: &str = "embedded default criteria (concepts/criteria.ron)";

/// The score a custom concept takes on a criterion it does not score whose scores the models
/// supply (a `derived` criterion enabled by default): the neutral middle of the scale
/// (thesis Figure 35), used only if the model's number is missing.
pub const NEUTRAL_SCORE: f64 = 5.0;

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

/// The optional `scoring: (...)` section of a study file.
#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ScoringFile {
    /// Criteria file, relative to the study file (default: the embedded thesis criteria).
    #[serde(default)]
    pub criteria: Option<String>,
    /// The study's concept names; the criteria file must score exactly these (default: the
    /// modelled concepts, PDM tool, swivel sub and rotating IRN, and the study's own from
    /// `concepts.custom`).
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

/// Parse and check RON criteria text.
pub fn criteria_from_text(text: &str, origin: &str) -> Result<Criteria, InputError> {
    criteria_from_text_warned(text, origin).map(|(c, _)| c)
}

/// [`criteria_from_text`] with the values outside their plausible range.
pub fn criteria_from_text_warned(
    text: &str,
    origin: &str,
) -> Result<(Criteria, Vec<Diagnostic>), InputError> {
    let map = SourceMap::new(text, &[]);
    let file: CriteriaFile = parse_ron(text, origin, &map)?;
    let c = Checker::new(origin, Some(&map));
    let criteria = check_criteria(&c, file, origin);
    Ok(c.finish(criteria)?)
}

/// The embedded thesis criteria (Tables 10 and 11).
pub fn thesis_criteria() -> Result<Criteria, InputError> {
    criteria_from_text(DEFAULT_CRITERIA, DEFAULT_CRITERIA_LABEL)
}

/// A criteria file.
pub fn criteria_from_path(path: &Path) -> Result<Criteria, InputError> {
    criteria_from_text(&read_file(path)?, &path.display().to_string())
}

fn check_criteria(c: &Checker, file: CriteriaFile, origin: &str) -> Option<Criteria> {
    let mut ok = true;
    if file.concepts.is_empty() {
        ok = c.invalid::<()>("`concepts` is empty: list the concept names, e.g. [\"PDM tool\", \"Swivel sub\", \"Rotating IRN\"]").is_some();
    }
    for (j, name) in file.concepts.iter().enumerate() {
        if name_key(name).is_empty() {
            ok = c
                .error::<()>(
                    &format!("concepts.{j}"),
                    format!("\"{name}\""),
                    "expected a non-empty concept name",
                )
                .is_some();
        } else if let Some(k) = file.concepts[..j]
            .iter()
            .position(|o| name_key(o) == name_key(name))
        {
            ok = c
                .error::<()>(
                    &format!("concepts.{j}"),
                    format!("\"{name}\""),
                    format!("repeats concepts.{k} (names are compared case-insensitively)"),
                )
                .is_some();
        }
    }
    if file.criteria.is_empty() {
        ok = c.invalid::<()>("`criteria` is empty: give at least one criterion, e.g. (name: \"Cost\", scores: [6, 8, 5])").is_some();
    }
    let m = file.concepts.len();
    let criteria: Vec<Option<Criterion>> = file
        .criteria
        .iter()
        .enumerate()
        .map(|(i, cf)| {
            let f = |name: &str| format!("criteria.{i}.{name}");
            let name_ok = if name_key(&cf.name).is_empty() {
                c.error(&f("name"), format!("\"{}\"", cf.name), "expected a non-empty criterion name")
            } else if let Some(k) = file.criteria[..i].iter().position(|o| name_key(&o.name) == name_key(&cf.name)) {
                c.error(
                    &f("name"),
                    format!("\"{}\"", cf.name),
                    format!("repeats criteria.{k} (names are compared case-insensitively)"),
                )
            } else {
                Some(())
            };
            let weight = c.number(&f("weight"), cf.weight);
            let scores = if cf.scores.len() != m {
                c.error(
                    &f("scores"),
                    format!("{:?}", cf.scores),
                    format!("\"{}\" needs one score per concept: {m} ({})", cf.name, file.concepts.join(", ")),
                )
            } else {
                cf.scores
                    .iter()
                    .enumerate()
                    .map(|(j, &s)| {
                        let field = format!("criteria.{i}.scores.{j}");
                        let shown = format!("{} (\"{}\", {})", super::check::format_number(s), cf.name, file.concepts[j]);
                        match super::envelope::lookup(&field) {
                            Some(r) => c.in_range(&field, s, &shown, r),
                            None => Some(s),
                        }
                    })
                    .collect::<Vec<_>>()
                    .into_iter()
                    .collect::<Option<Vec<f64>>>()
            };
            let comments = if cf.comments.is_empty() {
                Some(vec![String::new(); m])
            } else if cf.comments.len() == m {
                Some(cf.comments.clone())
            } else {
                c.error(
                    &f("comments"),
                    format!("{} comments", cf.comments.len()),
                    format!("expected none or one per concept ({m})"),
                )
            };
            let derived = match &cf.derived {
                None => Some(None),
                Some(d) => {
                    let input = if d.input.trim().is_empty() {
                        c.error(&f("derived.input"), "\"\"", "expected the name of a concept-model number, e.g. \"added_seconds_per_connection\"")
                    } else {
                        Some(d.input.trim().to_string())
                    };
                    let (x0, x1) = d.scale.input;
                    let scale_ok = if !x0.is_finite() || !x1.is_finite() || x0 == x1 {
                        c.error(&f("derived.scale.input"), format!("({x0}, {x1})"), "expected two different finite input values")
                    } else {
                        Some(())
                    };
                    let s0 = c.number(&f("derived.scale.score.0"), d.scale.score.0);
                    let s1 = c.number(&f("derived.scale.score.1"), d.scale.score.1);
                    (|| {
                        scale_ok?;
                        s0?;
                        s1?;
                        Some(Some(Derived {
                            input: input?,
                            scale: d.scale,
                            enabled: d.enabled,
                        }))
                    })()
                }
            };
            name_ok?;
            Some(Criterion {
                name: cf.name.clone(),
                weight: weight?,
                scores: scores?,
                comments: comments?,
                derived: derived?,
            })
        })
        .collect();
    let criteria: Option<Vec<Criterion>> = criteria.into_iter().collect();
    if !ok {
        return None;
    }
    Some(Criteria {
        concepts: file.concepts,
        criteria: criteria?,
        origin: origin.to_string(),
    })
}

/// Check the criteria score exactly the study's concepts (case-insensitive, any order) and
/// reorder the columns to the study's order.
pub fn match_concepts(
    criteria: &mut Criteria,
    study_concepts: &[String],
    study_origin: &str,
) -> Result<(), InputError> {
    let mine: Vec<String> = criteria.concepts.iter().map(|n| name_key(n)).collect();
    let theirs: Vec<String> = study_concepts.iter().map(|n| name_key(n)).collect();
    let mut a = mine.clone();
    let mut b = theirs.clone();
    a.sort();
    b.sort();
    if a != b {
        return Err(InputError::invalid(
            &criteria.origin,
            format!(
                "the criteria score the concepts [{}] but the study ({study_origin}) has [{}]: they must name the same concepts",
                criteria.concepts.join(", "),
                study_concepts.join(", ")
            ),
        ));
    }
    let order: Vec<usize> = theirs
        .iter()
        .filter_map(|t| mine.iter().position(|m| m == t))
        .collect();
    criteria.concepts = order
        .iter()
        .map(|&j| criteria.concepts[j].clone())
        .collect();
    for cr in &mut criteria.criteria {
        cr.scores = order.iter().map(|&j| cr.scores[j]).collect();
        cr.comments = order.iter().map(|&j| cr.comments[j].clone()).collect();
    }
    Ok(())
}

/// Check the study's `scoring` section: the criteria file (relative to `base_dir`, the study
/// file's folder; default the embedded thesis criteria), that it scores the study's
/// concepts — the built-in ones and the study's own (`custom`, which bring their scores in
/// their entry unless the criteria file scores them) — and the study's weights, method and
/// Monte-Carlo settings.
pub fn check(
    c: &Checker,
    file: Option<&ScoringFile>,
    base_dir: Option<&Path>,
    custom: &[CustomConceptFile],
) -> Option<ScoringSettings> {
    check_reading(c, file, base_dir, true, custom)
}

/// [`check`]; with `read` false the criteria file is not read and the embedded thesis
/// criteria stand in, unused, with their own weights (for a command that scores nothing).
pub fn check_reading(
    c: &Checker,
    file: Option<&ScoringFile>,
    base_dir: Option<&Path>,
    read: bool,
    custom: &[CustomConceptFile],
) -> Option<ScoringSettings> {
    let default = ScoringFile::default();
    let section = file.unwrap_or(&default);
    if !read {
        let criteria = match thesis_criteria() {
            Ok(cr) => cr,
            Err(e) => return c.invalid(format!("the embedded criteria: {e}")),
        };
        return Some(ScoringSettings {
            concepts: criteria.concepts.clone(),
            weights: criteria.criteria.iter().map(|c| c.weight).collect(),
            criteria,
            method: section.method.unwrap_or_default(),
            samples: section.samples.unwrap_or(DEFAULT_SAMPLES),
            seed: section.seed.unwrap_or(DEFAULT_SEED),
            spread: section.spread,
        });
    }
    let loaded = match &section.criteria {
        None => thesis_criteria(),
        Some(p) => {
            let resolved = resolve(base_dir, p);
            match std::fs::read_to_string(&resolved) {
                Ok(text) => criteria_from_text_warned(&text, &resolved.display().to_string()).map(
                    |(cr, warnings)| {
                        c.absorb(warnings);
                        cr
                    },
                ),
                Err(e) => {
                    return c.error(
                        "scoring.criteria",
                        format!("\"{p}\""),
                        format!("cannot read {}: {e}", resolved.display()),
                    )
                }
            }
        }
    };
    let concepts: Vec<String> = match &section.concepts {
        Some(v) => v.clone(),
        None => crate::concepts::built_in_names()
            .iter()
            .map(|s| s.to_string())
            .chain(custom.iter().map(|k| k.name.trim().to_string()))
            .collect(),
    };
    let mut criteria = match loaded {
        Ok(cr) => cr,
        Err(e) => {
            return c.error(
                "scoring.criteria",
                section
                    .criteria
                    .as_deref()
                    .unwrap_or(DEFAULT_CRITERIA_LABEL),
                e.to_string(),
            )
        }
    };
    if !merge_custom(c, &mut criteria, custom) {
        return None;
    }
    if let Err(e) = match_concepts(&mut criteria, &concepts, c.origin()) {
        return c.error("scoring.concepts", format!("{concepts:?}"), e.to_string());
    }
    let names = criteria.criterion_names();
    let mut weights: Vec<f64> = criteria.criteria.iter().map(|c| c.weight).collect();
    let mut ok = true;
    for (k, w) in &section.weights {
        let field = format!("scoring.weights.{k}");
        match resolve_name(k, &names, "criterion") {
            Ok(i) => match c.number(&field, *w) {
                Some(w) => weights[i] = w,
                None => ok = false,
            },
            Err(m) => {
                c.error::<()>(&field, format!("\"{k}\""), m);
                ok = false;
            }
        }
    }
    let samples = c.count(
        "scoring.samples",
        section.samples.unwrap_or(DEFAULT_SAMPLES),
    );
    let spread = match section.spread {
        Some(s) => c.number("scoring.spread", s).map(Some),
        None => Some(None),
    };
    if !ok {
        return None;
    }
    Some(ScoringSettings {
        concepts,
        criteria,
        weights,
        method: section.method.unwrap_or_default(),
        samples: samples?,
        seed: section.seed.unwrap_or(DEFAULT_SEED),
        spread: spread?,
    })
}

/// Add the study's own concepts to `criteria`: each with the scores of its entry
/// (`concepts.custom.N.scores: [("Cost", 6), …]`, criterion names case-insensitive with
/// unambiguous prefixes), one per criterion — a criterion whose scores the models supply by
/// default (`derived` with `enabled: true`) may be left out — unless the criteria file scores
/// the concept itself (then the entry gives none). `false` when an error was reported.
fn merge_custom(c: &Checker, criteria: &mut Criteria, custom: &[CustomConceptFile]) -> bool {
    let names = criteria.criterion_names();
    let mut ok = true;
    for (k, cf) in custom.iter().enumerate() {
        let name = cf.name.trim();
        let field = format!("concepts.custom.{k}.scores");
        if criteria
            .concepts
            .iter()
            .any(|n| name_key(n) == name_key(name))
        {
            if !cf.scores.is_empty() {
                c.error::<()>(
                    &field,
                    format!("{} scores", cf.scores.len()),
                    format!(
                        "\"{name}\" is also scored in the criteria file ({}): give its scores in one place",
                        criteria.origin
                    ),
                );
                ok = false;
            }
            continue;
        }
        let mut scores: Vec<Option<f64>> = vec![None; names.len()];
        let mut entry_ok = true;
        for (j, (criterion, v)) in cf.scores.iter().enumerate() {
            let f = format!("{field}.{j}");
            let shown = format!("(\"{criterion}\", {})", super::check::format_number(*v));
            match resolve_name(criterion, &names, "criterion") {
                Ok(i) if scores[i].is_some() => {
                    c.error::<()>(&f, shown, format!("scores \"{}\" a second time", names[i]));
                    entry_ok = false;
                }
                Ok(i) => match c.in_envelope(&f, *v, &shown) {
                    Some(v) => scores[i] = Some(v),
                    None => entry_ok = false,
                },
                Err(m) => {
                    c.error::<()>(&f, shown, m);
                    entry_ok = false;
                }
            }
        }
        let derived: Vec<Option<String>> = criteria
            .criteria
            .iter()
            .map(|cr| {
                cr.derived
                    .as_ref()
                    .filter(|d| d.enabled)
                    .map(|d| d.input.clone())
            })
            .collect();
        let missing: Vec<String> = (0..names.len())
            .filter(|&i| scores[i].is_none() && derived[i].is_none())
            .map(|i| format!("\"{}\"", names[i]))
            .collect();
        if !missing.is_empty() {
            c.error::<()>(
                &field,
                format!("\"{name}\""),
                format!(
                    "has no score for {}: give one per criterion of {}, e.g. scores: [(\"{}\", 6), …], or score the concept in the criteria file",
                    missing.join(", "),
                    criteria.origin,
                    names.first().map_or("Cost", |n| n.as_str())
                ),
            );
            entry_ok = false;
        }
        if !entry_ok {
            ok = false;
            continue;
        }
        criteria.concepts.push(name.to_string());
        for i in 0..names.len() {
            let (score, comment) = match (scores[i], derived[i].clone()) {
                (Some(v), _) => (v, format!("{name}: the study's score")),
                (None, input) => (
                    NEUTRAL_SCORE,
                    format!(
                        "{name}: no subjective score; derived from {}",
                        input.unwrap_or_default()
                    ),
                ),
            };
            criteria.criteria[i].scores.push(score);
            criteria.criteria[i].comments.push(comment);
        }
    }
    ok
}

/// Apply `NAME=W` pairs (criterion names case-insensitive with unambiguous prefixes) to raw
/// weights. `origin` says where they came from for messages (`--weight`, a file…).
pub fn apply_named_weights<'a>(
    weights: &mut [f64],
    names: &[String],
    pairs: impl IntoIterator<Item = (&'a str, f64)>,
    origin: &str,
) -> Result<(), InputError> {
    apply_named_weights_warned(weights, names, pairs, origin).map(|_| ())
}

/// [`apply_named_weights`], returning the weights outside their plausible range.
pub fn apply_named_weights_warned<'a>(
    weights: &mut [f64],
    names: &[String],
    pairs: impl IntoIterator<Item = (&'a str, f64)>,
    origin: &str,
) -> Result<Vec<Diagnostic>, InputError> {
    let c = Checker::new(origin, None);
    for (name, w) in pairs {
        match (
            resolve_name(name, names, "criterion"),
            super::envelope::lookup("scoring.weights.*"),
        ) {
            (Ok(i), Some(range)) => {
                let field = format!("weight for \"{}\"", names[i]);
                if let Some(w) = c.in_range(&field, w, &w.to_string(), range) {
                    weights[i] = w;
                }
            }
            (Ok(i), None) => weights[i] = w,
            (Err(m), _) => {
                c.error::<()>("weight", format!("\"{name}\""), m);
            }
        }
    }
    Ok(c.finish(Some(()))?.1)
}

/// Parse one `--weight NAME=W` argument.
pub fn parse_weight_arg(arg: &str) -> Result<(String, f64), InputError> {
    let err = |m: String| InputError::argument(&format!("--weight {arg}"), m);
    let (name, value) = arg.rsplit_once('=').ok_or_else(|| {
        err("expected NAME=W, e.g. --weight cost=3 or --weight \"gross weight=0.5\"".into())
    })?;
    let w: f64 = value
        .trim()
        .parse()
        .map_err(|_| err(format!("expected a number, got \"{}\"", value.trim())))?;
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
    apply_weights_file_warned(weights, names, path).map(|(a, _)| a)
}

/// [`apply_weights_file`], also returning the weights outside their plausible range.
pub fn apply_weights_file_warned(
    weights: &mut [f64],
    names: &[String],
    path: &Path,
) -> Result<(Option<AhpWeights>, Vec<Diagnostic>), InputError> {
    let text = read_file(path)?;
    apply_weights_text_warned(weights, names, &text, &path.display().to_string())
}

/// [`apply_weights_file`] for text already read.
pub fn apply_weights_text(
    weights: &mut [f64],
    names: &[String],
    text: &str,
    origin: &str,
) -> Result<Option<AhpWeights>, InputError> {
    apply_weights_text_warned(weights, names, text, origin).map(|(a, _)| a)
}

/// [`apply_weights_text`], also returning the weights outside their plausible range.
pub fn apply_weights_text_warned(
    weights: &mut [f64],
    names: &[String],
    text: &str,
    origin: &str,
) -> Result<(Option<AhpWeights>, Vec<Diagnostic>), InputError> {
    let map = SourceMap::new(text, &[]);
    let file: WeightsFile = parse_ron(text, origin, &map)?;
    let c = Checker::new(origin, Some(&map));
    let mut ahp_out = None;
    if let Some(a) = &file.ahp {
        let mut idx = Vec::new();
        for (k, n) in a.criteria.iter().enumerate() {
            match resolve_name(n, names, "criterion") {
                Ok(i) if idx.contains(&i) => {
                    c.error::<()>(
                        &format!("ahp.criteria.{k}"),
                        format!("\"{n}\""),
                        format!("\"{}\" is compared twice", names[i]),
                    );
                }
                Ok(i) => idx.push(i),
                Err(m) => {
                    c.error::<()>(&format!("ahp.criteria.{k}"), format!("\"{n}\""), m);
                }
            }
        }
        match ahp::priorities(&a.matrix) {
            Err(m) => {
                c.error::<()>(
                    "ahp.matrix",
                    format!("{} rows", a.matrix.len()),
                    m.to_string(),
                );
            }
            Ok(result) if result.weights.len() != idx.len() => {
                c.error::<()>(
                    "ahp.matrix",
                    format!("{}×{}", a.matrix.len(), a.matrix.len()),
                    format!(
                        "expected a {0}×{0} matrix, one row and column per compared criterion",
                        idx.len()
                    ),
                );
            }
            Ok(result) if !c.failed() => {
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
            Ok(_) => {}
        }
    }
    let (_, mut warnings) = c.finish(Some(()))?;
    warnings.extend(apply_named_weights_warned(
        weights,
        names,
        file.weights.iter().map(|(k, v)| (k.as_str(), *v)),
        origin,
    )?);
    Ok((ahp_out, warnings))
}
