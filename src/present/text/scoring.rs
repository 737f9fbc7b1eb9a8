//! Scoring notes and the aggregation methods in words.

use crate::scoring::ScoringNote;

/// A scoring note as a sentence.
pub fn scoring_note(n: &ScoringNote) -> String {
    match n {
        ScoringNote::IndifferentCriterion { criterion, score } => format!(
            "every concept scores {score} on \"{criterion}\": that criterion cannot change the ranking"
        ),
        ScoringNote::TopsisZeroNorm { criterion } => format!(
            "TOPSIS: every concept scores 0 on \"{criterion}\" (vector norm 0): left out of the distances"
        ),
        ScoringNote::TopsisAllTied => "TOPSIS: every concept is both ideal and anti-ideal on every weighted criterion (distances all 0): closeness set to 0.5 for all, a tie".into(),
        ScoringNote::WeightedProductZero { concept, criterion } => format!(
            "weighted product: {concept} scores 0 on \"{criterion}\" (weight > 0), so its product is 0"
        ),
        ScoringNote::Tie { first, second, score } => format!(
            "{first} and {second} tie ({score:.4}); the ranking keeps the file order"
        ),
        ScoringNote::SingleConcept { concept } => {
            format!("only one concept ({concept}): it ranks first under any weights")
        }
        ScoringNote::MonteCarloTies { ties, samples } => format!(
            "Monte-Carlo: {ties} of {samples} draws had a tie for first place, counted for the concept listed first"
        ),
        ScoringNote::MonteCarloZeroSpread => {
            "Monte-Carlo spread 0: every draw uses the set weights".into()
        }
        ScoringNote::DerivedMissing { criterion, input, missing } => format!(
            "\"{criterion}\": derived from `{input}` but no number for {}; the subjective scores are used",
            missing.join(", ")
        ),
        ScoringNote::ModelsUnavailable { reason } => format!(
            "the concept models could not be evaluated ({reason}); derived criteria without --input numbers keep their subjective scores"
        ),
        ScoringNote::AhpInconsistent { ratio, limit } => format!(
            "AHP consistency ratio {ratio:.3} is above Saaty's limit of {limit}: the pairwise comparisons contradict each other; revise them before trusting the weights"
        ),
        ScoringNote::AhpNotCompared { criteria } => format!(
            "AHP: criteria not in the comparison get weight 0: {}",
            criteria.join(", ")
        ),
    }
}

/// The aggregation method's name.
pub fn method_label(m: crate::scoring::Method) -> &'static str {
    use crate::scoring::Method;
    match m {
        Method::WeightedSum => "weighted sum",
        Method::WeightedProduct => "weighted product",
        Method::Topsis => "TOPSIS",
    }
}

/// What the method does to the scores.
pub fn method_normalisation(m: crate::scoring::Method) -> &'static str {
    use crate::scoring::Method;
    match m {
        Method::WeightedSum => "none: raw 0-10 scores, score = sum of w_i * s_ij with the weights summing to 1 (the weighted mean score)",
        Method::WeightedProduct => "none: raw 0-10 scores, score = product of s_ij ^ w_i with the weights summing to 1 (the weighted geometric mean); a 0 on a weighted criterion gives 0",
        Method::Topsis => "vector normalisation r_ij = s_ij / sqrt(sum over concepts of s_ij^2), weighted v_ij = w_i * r_ij; ideal = best v per criterion, anti-ideal = worst; score = closeness D- / (D+ + D-) in [0, 1] (Euclidean distances)",
    }
}
