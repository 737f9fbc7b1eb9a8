//! The trade study's checked settings: the criteria table (thesis Tables 10 and 11), the
//! weights, the aggregation method and the Monte-Carlo settings.

use serde::{Deserialize, Serialize};

/// How the scores are aggregated.
#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all(serialize = "kebab-case"))]
pub enum Method {
    /// Σ wᵢ·sᵢⱼ of the raw scores (the thesis's total, divided by the weight sum).
    #[default]
    #[serde(alias = "weighted-sum", alias = "weighted_sum")]
    WeightedSum,
    /// Π sᵢⱼ^wᵢ: the weighted geometric mean of the raw scores.
    #[serde(alias = "weighted-product", alias = "weighted_product")]
    WeightedProduct,
    /// TOPSIS (Hwang & Yoon 1981) with vector normalisation: closeness to the ideal concept.
    #[serde(alias = "topsis")]
    Topsis,
}

impl Method {
    pub fn label(self) -> &'static str {
        match self {
            Method::WeightedSum => "weighted sum",
            Method::WeightedProduct => "weighted product",
            Method::Topsis => "TOPSIS",
        }
    }

    /// What the method does to the scores, for the output (results differ by normalisation).
    pub fn normalisation(self) -> &'static str {
        match self {
            Method::WeightedSum => "none: raw 0-10 scores, score = sum of w_i * s_ij with the weights summing to 1 (the weighted mean score)",
            Method::WeightedProduct => "none: raw 0-10 scores, score = product of s_ij ^ w_i with the weights summing to 1 (the weighted geometric mean); a 0 on a weighted criterion gives 0",
            Method::Topsis => "vector normalisation r_ij = s_ij / sqrt(sum over concepts of s_ij^2), weighted v_ij = w_i * r_ij; ideal = best v per criterion, anti-ideal = worst; score = closeness D- / (D+ + D-) in [0, 1] (Euclidean distances)",
        }
    }
}

/// Lowest and highest score on the thesis's scale (Figure 35).
pub const SCORE_RANGE: (f64, f64) = (0.0, 10.0);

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

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Derived {
    pub input: String,
    pub scale: LinearScale,
    pub enabled: bool,
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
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
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Criteria {
    pub concepts: Vec<String>,
    pub criteria: Vec<Criterion>,
    pub origin: String,
}

impl Criteria {
    /// The criteria's names, in their order.
    pub fn criterion_names(&self) -> Vec<String> {
        self.criteria.iter().map(|c| c.name.clone()).collect()
    }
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

/// The study's scoring settings, checked, with the criteria loaded.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct ScoringSettings {
    /// the study's concept names, in its order (the criteria columns follow it)
    pub concepts: Vec<String>,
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
