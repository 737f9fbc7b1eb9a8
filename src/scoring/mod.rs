//! Trade-study scoring of the tool concepts (thesis section 7.4, Tables 10 and 11, Figure 35).
//!
//! A criteria table ([`crate::domain::scoring::Criteria`], read from `concepts/criteria.ron`
//! by [`crate::input::scoring`]) holds one score from 0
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

use serde::{Deserialize, Serialize};

pub use crate::domain::scoring::{
    concept_slug, name_key, resolve_name, Criteria, Method, ScoringSettings,
};
pub use methods::Scorer;

/// A fact about a scoring, with its numbers; the presentation layer words it.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum ScoringNote {
    /// every concept scores the same: the criterion cannot change the ranking
    IndifferentCriterion { criterion: String, score: f64 },
    /// TOPSIS: every concept scores 0 (vector norm 0): left out of the distances
    TopsisZeroNorm { criterion: String },
    /// TOPSIS: all distances 0, closeness 0.5 for all
    TopsisAllTied,
    /// weighted product: a 0 score on a weighted criterion zeroes the product
    WeightedProductZero { concept: String, criterion: String },
    /// two concepts tie on the method's score; the ranking keeps the file order
    Tie {
        first: String,
        second: String,
        score: f64,
    },
    /// one concept only: it ranks first under any weights
    SingleConcept { concept: String },
    /// Monte-Carlo draws with a tie for first place
    MonteCarloTies { ties: u64, samples: u64 },
    /// spread 0: every draw uses the set weights
    MonteCarloZeroSpread,
    /// a derived criterion without a number for some concepts keeps its subjective scores
    DerivedMissing {
        criterion: String,
        input: String,
        missing: Vec<String>,
    },
    /// the concept models could not be evaluated: derived criteria keep subjective scores
    ModelsUnavailable { reason: String },
    /// AHP comparisons above Saaty's consistency limit
    AhpInconsistent { ratio: f64, limit: f64 },
    /// AHP: criteria not compared get weight 0
    AhpNotCompared { criteria: Vec<String> },
}

/// Why a scoring cannot be computed.
#[derive(Debug, thiserror::Error)]
pub enum ScoringError {
    #[error("all criterion weights are zero: give at least one criterion a weight above 0 (e.g. --weight cost=1)")]
    AllWeightsZero,
    #[error("{criteria}: criterion \"{criterion}\": derived input `{key}` = {value} is not a finite number")]
    NonFiniteInput {
        criteria: String,
        criterion: String,
        key: String,
        value: f64,
    },
    /// the Monte-Carlo settings (checked on input, so a bug when it happens)
    #[error(transparent)]
    Model(#[from] montecarlo::MonteCarloError),
    /// a weight per criterion, or the program has a bug
    #[error("{weights} weights for {criteria} criteria")]
    WeightCount { weights: usize, criteria: usize },
}

impl ScoringError {
    /// Is this the user's to fix (weights, derived inputs), rather than a bug?
    pub fn is_user_error(&self) -> bool {
        !matches!(
            self,
            ScoringError::Model(_) | ScoringError::WeightCount { .. }
        )
    }
}
pub use montecarlo::{MonteCarloResult, MonteCarloSettings, WeightDistribution};
pub use stability::StabilityInterval;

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

/// The concept models' numbers ([`crate::concepts::evaluate`]) under the names
/// derived criteria look up, per concept slug (`pdm_tool`, `swivel_sub`, `rotating_irn`):
///
/// - `added_seconds_per_connection.<c>` [s], `added_hours_per_trip.<c>` [h],
///   `added_cost_per_trip_usd.<c>` [USD], `installation_hours_per_trip.<c>` [h],
///   `gross_weight_kg.<c>` [kg], `feasible.<c>` (1 or 0);
/// - `margin.<check>.<c>`: every check's margin, capacity/requirement − 1 (e.g.
///   `margin.rkb_power.rotating_irn`);
/// - `power_margin.<c>`: the smallest margin of the checks about power (none for a concept
///   that draws no power, such as the mechanically switched swivel sub).
///
/// The bottom-hole pressure each concept leaves the well with over a connection comes from
/// [`pressure_inputs`], the operability from `results::operability::operability_inputs`.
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
                put(&format!("margin.{}", check.kind.key()), m);
                if check.kind.is_power() {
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

/// The bottom-hole pressure of one concept over a connection with its rotation pattern
/// (from the hydraulics layer) [Pa].
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct ConceptPressure {
    /// the concept's name, as in the concept models
    pub concept: String,
    /// max − min BHP [Pa]
    pub bhp_range_pa: f64,
    /// fracture pressure − max BHP [Pa]
    pub surge_margin_pa: f64,
    /// min BHP − pore pressure [Pa]
    pub swab_margin_pa: f64,
}

/// The bottom-hole pressure numbers under the names derived criteria look up, per concept
/// slug, from the pattern each concept turns the string with: `bhp_range_bar.<c>`
/// (max − min) [bar], `surge_margin_bar.<c>` (fracture pressure − max BHP) [bar],
/// `swab_margin_bar.<c>` (min BHP − pore pressure) [bar] and `window_margin_bar.<c>`, the
/// smaller of the two margins [bar].
pub fn pressure_inputs(pressures: &[ConceptPressure]) -> BTreeMap<String, f64> {
    let mut out = BTreeMap::new();
    for p in pressures {
        let slug = concept_slug(&p.concept);
        let mut put = |name: &str, pa: f64| {
            if pa.is_finite() {
                out.insert(format!("{name}.{slug}"), pa / 1e5);
            }
        };
        put("bhp_range_bar", p.bhp_range_pa);
        put("surge_margin_bar", p.surge_margin_pa);
        put("swab_margin_bar", p.swab_margin_pa);
        put("window_margin_bar", p.surge_margin_pa.min(p.swab_margin_pa));
    }
    out
}

/// The derived inputs [`pressure_inputs`] gives (without the concept).
pub const PRESSURE_INPUTS: &[&str] = &[
    "bhp_range_bar",
    "surge_margin_bar",
    "swab_margin_bar",
    "window_margin_bar",
];

/// Does scoring with `settings` use a bottom-hole-pressure input ([`PRESSURE_INPUTS`]) in a
/// derived criterion it applies?
pub fn needs_pressures(settings: &ScoringSettings, force_derived: bool) -> bool {
    settings.criteria.criteria.iter().any(|c| {
        c.derived.as_ref().is_some_and(|d| {
            (d.enabled || force_derived)
                && PRESSURE_INPUTS.contains(&concept_slug(&d.input).as_str())
        })
    })
}

/// No concept-model numbers at all.
pub struct NoInputs;

impl DerivedInputs for NoInputs {
    fn value(&self, _: &str) -> Option<f64> {
        None
    }
}

/// Where a cell's score came from.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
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
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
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
        notes: &mut Vec<ScoringNote>,
    ) -> Result<ScoreTable, ScoringError> {
        let mut scores = Vec::new();
        let mut sources = Vec::new();
        for cr in &criteria.criteria {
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
                            return Err(ScoringError::NonFiniteInput {
                                criteria: criteria.origin.clone(),
                                criterion: cr.name.clone(),
                                key: keys[j].clone(),
                                value: v,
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
                    notes.push(ScoringNote::DerivedMissing {
                        criterion: cr.name.clone(),
                        input: d.input.clone(),
                        missing: missing.iter().map(|s| s.to_string()).collect(),
                    });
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

/// AHP weights as applied to the criteria.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct AhpWeights {
    pub criteria: Vec<String>,
    pub result: ahp::AhpResult,
    /// criteria not in the comparison, set to weight 0
    pub not_compared: Vec<String>,
}

/// Normalise raw weights to sum 1. Errors when they are all zero (the input layer has
/// checked each is finite and ≥ 0).
pub fn normalise_weights(raw: &[f64]) -> Result<Vec<f64>, ScoringError> {
    let sum: f64 = raw.iter().filter(|w| w.is_finite() && **w > 0.0).sum();
    if sum <= 0.0 {
        return Err(ScoringError::AllWeightsZero);
    }
    Ok(raw
        .iter()
        .map(|w| if w.is_finite() { w.max(0.0) / sum } else { 0.0 })
        .collect())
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
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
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
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct ScoreResult {
    pub method: Method,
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
    pub notes: Vec<ScoringNote>,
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
) -> Result<ScoreResult, ScoringError> {
    let n = table.criteria.len();
    let m = table.concepts.len();
    if settings.weights.len() != n {
        return Err(ScoringError::WeightCount {
            weights: settings.weights.len(),
            criteria: n,
        });
    }
    let weights = normalise_weights(&settings.weights)?;
    let mut notes = Vec::new();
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
            notes.push(ScoringNote::Tie {
                first: table.concepts[a].clone(),
                second: table.concepts[b].clone(),
                score: scores[a],
            });
        }
    }
    if m == 1 {
        notes.push(ScoringNote::SingleConcept {
            concept: table.concepts[0].clone(),
        });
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

/// Does scoring with `settings` need the concept models' numbers (a derived criterion that
/// is enabled, or all of them with `force_derived`)?
pub fn needs_models(settings: &ScoringSettings, force_derived: bool) -> bool {
    force_derived
        || settings
            .criteria
            .criteria
            .iter()
            .any(|c| c.derived.as_ref().is_some_and(|d| d.enabled))
}

/// Extra inputs of a scoring besides the study's settings.
#[derive(Clone, Debug, Default)]
pub struct ScoringExtras {
    /// use every derived criterion, not only the enabled ones (`--derived`)
    pub force_derived: bool,
    /// concept-model numbers given by hand (`--input`), over the models' own
    pub inputs: BTreeMap<String, f64>,
    /// weights from AHP comparisons, already in `settings.weights`
    pub ahp: Option<AhpWeights>,
}

/// The one scoring entry point, for the command line and the report alike: the study's
/// criteria, weights, method and Monte-Carlo settings (`settings`), the models' numbers for
/// derived criteria (`models`: [`concept_inputs`] and `results::operability::operability_inputs`, or why there
/// are none), and `extras`.
pub fn score_study(
    settings: &ScoringSettings,
    models: Result<BTreeMap<String, f64>, String>,
    extras: &ScoringExtras,
    progress: &(dyn Fn(u64) + Sync),
) -> Result<ScoreResult, ScoringError> {
    let mut notes = Vec::new();
    let mut inputs = BTreeMap::new();
    if needs_models(settings, extras.force_derived) {
        match models {
            Ok(numbers) => inputs = numbers,
            Err(reason) => notes.push(ScoringNote::ModelsUnavailable { reason }),
        }
    }
    inputs.extend(extras.inputs.iter().map(|(k, v)| (k.clone(), *v)));
    let table = ScoreTable::build(
        &settings.criteria,
        &inputs,
        extras.force_derived,
        &mut notes,
    )?;
    let distribution = match settings.spread {
        Some(spread) => WeightDistribution::AroundWeights { spread },
        None => WeightDistribution::UniformSimplex,
    };
    let score_settings = ScoreSettings {
        method: settings.method,
        weights: settings.weights.clone(),
        monte_carlo: (settings.samples > 0).then_some(MonteCarloSettings {
            samples: settings.samples,
            seed: settings.seed,
            distribution,
        }),
    };
    let mut result = score(&table, &score_settings, progress)?;
    if let Some(a) = &extras.ahp {
        if a.result.inconsistent {
            result.notes.push(ScoringNote::AhpInconsistent {
                ratio: a.result.consistency_ratio,
                limit: ahp::CONSISTENCY_LIMIT,
            });
        }
        if !a.not_compared.is_empty() {
            result.notes.push(ScoringNote::AhpNotCompared {
                criteria: a.not_compared.clone(),
            });
        }
    }
    result.ahp = extras.ahp.clone();
    result.notes.splice(0..0, notes);
    Ok(result)
}
