//! The ranking that decided, beside the one the user gave: the subjective trade study (the
//! criteria file's scores) and the model-based ranking (the same criteria, the models'
//! numbers beside them, feasibility and operability added), side by side, with where they
//! disagree and which criteria make them disagree.
//!
//! The contributions are the weighted sum's (normalised weight × score), whatever the
//! method: they explain a ranking's order, they are not a second ranking.

use serde::{Deserialize, Serialize};

use crate::scoring::{ScoreResult, ScoreSource};

/// A model number beside a criterion the user scored.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct ModelScores {
    /// the criterion that carries it in the model-based ranking
    pub criterion: String,
    /// the model number it reads (`window_margin_bar`)
    pub input: String,
    /// the number per concept, in its unit; `None` where the model gave none (the user's
    /// score stands in)
    pub values: Vec<Option<f64>>,
    /// the score per concept it maps to, 0–10
    pub scores: Vec<f64>,
}

/// One criterion of the trade study in both rankings.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct CriterionSides {
    pub name: String,
    /// normalised weight in the trade study [-]
    pub trade_weight: f64,
    /// normalised weight in the model-based ranking [-] (half of it, where a model number
    /// stands beside it)
    pub model_weight: f64,
    /// the user's scores per concept, 0–10
    pub user_scores: Vec<f64>,
    /// the model's number beside it, when the criteria file names one
    pub model: Option<ModelScores>,
}

/// A criterion only the model-based ranking has (feasibility, operability).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct ModelOnly {
    pub name: String,
    pub model_weight: f64,
    pub input: Option<String>,
    pub scores: Vec<f64>,
}

/// What moves a pair of concepts apart between the two rankings.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Driver {
    pub criterion: String,
    /// the criterion's weighted contribution to `first`'s lead over `second`, model-based
    /// minus trade study [score points, 0–10 scale]
    pub shift: f64,
}

/// The two rankings put different concepts first.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Disagreement {
    /// first in the model-based ranking
    pub model_first: String,
    /// first in the trade study
    pub trade_first: String,
    /// `model_first`'s rank in the trade study and `trade_first`'s in the model-based (1 best)
    pub model_first_trade_rank: usize,
    pub trade_first_model_rank: usize,
    /// the criteria that shift the lead most, largest first
    pub drivers: Vec<Driver>,
}

/// The two rankings side by side.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct RankingComparison {
    pub concepts: Vec<String>,
    /// the trade study, best first
    pub trade_study: Vec<String>,
    /// the model-based ranking, best first
    pub model_based: Vec<String>,
    pub trade_scores: Vec<f64>,
    pub model_scores: Vec<f64>,
    pub criteria: Vec<CriterionSides>,
    pub model_only: Vec<ModelOnly>,
    /// `None`: both put the same concept first
    pub disagreement: Option<Disagreement>,
}

fn normalised(r: &ScoreResult, name: &str) -> f64 {
    r.criteria
        .iter()
        .find(|c| c.name == name)
        .map_or(0.0, |c| c.normalised_weight)
}

/// Weighted-sum lead of concept `a` over `b` per criterion of `r` [score points].
fn leads(r: &ScoreResult, a: usize, b: usize) -> Vec<(String, f64)> {
    r.criteria
        .iter()
        .map(|c| {
            let s = |j: usize| c.scores.get(j).copied().unwrap_or(0.0);
            (c.name.clone(), c.normalised_weight * (s(a) - s(b)))
        })
        .collect()
}

/// Compare the trade study `trade` (the user's scores) with the model-based ranking `model`
/// (from [`crate::results::model_based`] of the same criteria).
pub fn compare(
    trade: &ScoreResult,
    model: &ScoreResult,
    settings: &crate::domain::scoring::ScoringSettings,
) -> RankingComparison {
    let twin_of = |name: &str| {
        settings
            .criteria
            .criteria
            .iter()
            .find(|c| c.name == name)
            .and_then(|c| c.derived.as_ref())
            .map(|d| (crate::results::twin_name(name, &d.input), d.input.clone()))
    };
    let criteria: Vec<CriterionSides> = trade
        .criteria
        .iter()
        .map(|c| {
            let model_row = twin_of(&c.name).and_then(|(twin, input)| {
                let row = model.criteria.iter().find(|r| r.name == twin)?;
                Some(ModelScores {
                    criterion: twin,
                    input,
                    values: row
                        .sources
                        .iter()
                        .map(|s| match s {
                            ScoreSource::Derived { value, .. } => Some(*value),
                            ScoreSource::Subjective => None,
                        })
                        .collect(),
                    scores: row.scores.clone(),
                })
            });
            CriterionSides {
                name: c.name.clone(),
                trade_weight: c.normalised_weight,
                model_weight: normalised(model, &c.name),
                user_scores: c.scores.clone(),
                model: model_row,
            }
        })
        .collect();
    let twins: Vec<&str> = criteria
        .iter()
        .filter_map(|c| c.model.as_ref().map(|m| m.criterion.as_str()))
        .collect();
    let model_only = model
        .criteria
        .iter()
        .filter(|r| !twins.contains(&r.name.as_str()))
        .filter(|r| !trade.criteria.iter().any(|t| t.name == r.name))
        .map(|r| ModelOnly {
            name: r.name.clone(),
            model_weight: r.normalised_weight,
            input: r.sources.iter().find_map(|s| match s {
                ScoreSource::Derived { input, .. } => {
                    Some(input.split('.').next().unwrap_or(input).to_string())
                }
                ScoreSource::Subjective => None,
            }),
            scores: r.scores.clone(),
        })
        .collect();
    let index = |r: &ScoreResult, n: &str| r.concepts.iter().position(|c| c == n);
    let rank = |r: &ScoreResult, n: &str| {
        index(r, n)
            .and_then(|k| r.ranks.get(k).copied())
            .unwrap_or(0)
    };
    let disagreement = match (model.ranking.first(), trade.ranking.first()) {
        (Some(mf), Some(tf)) if mf != tf => {
            let (a, b) = (index(model, mf), index(model, tf));
            let drivers = match (a, b) {
                (Some(a), Some(b)) => {
                    let after = leads(model, a, b);
                    let before: std::collections::BTreeMap<String, f64> =
                        leads(trade, a, b).into_iter().collect();
                    let mut d: Vec<Driver> = after
                        .into_iter()
                        .map(|(criterion, lead)| {
                            // a twin's lead is all new; a user's criterion keeps its lead at
                            // the weight it has in the model-based ranking
                            let was = before.get(&criterion).copied().unwrap_or(0.0);
                            Driver {
                                shift: lead - was,
                                criterion,
                            }
                        })
                        .filter(|d| d.shift.abs() > 1e-9)
                        .collect();
                    d.sort_by(|x, y| y.shift.total_cmp(&x.shift));
                    d.truncate(4);
                    d
                }
                _ => Vec::new(),
            };
            Some(Disagreement {
                model_first: mf.clone(),
                trade_first: tf.clone(),
                model_first_trade_rank: rank(trade, mf),
                trade_first_model_rank: rank(model, tf),
                drivers,
            })
        }
        _ => None,
    };
    RankingComparison {
        concepts: trade.concepts.clone(),
        trade_study: trade.ranking.clone(),
        model_based: model.ranking.clone(),
        trade_scores: trade.scores.clone(),
        model_scores: model.scores.clone(),
        criteria,
        model_only,
        disagreement,
    }
}
