//! Trade-study scoring: thesis section 7.4, Tables 10 and 11, Figure 35.

// Hand calculations over matrices read best with explicit indices.
#![allow(clippy::needless_range_loop)]

use crate::util::{bin, scratch as temp_dir, thesis_arg, THESIS_BASE};
use std::collections::BTreeMap;
use std::path::PathBuf;

use stickslip::domain::scoring::LinearScale;
use stickslip::input::scoring as scoring_input;
use stickslip::present::text::scoring_note;
use stickslip::scoring::{
    self, ahp, montecarlo, stability, Method, MonteCarloSettings, NoInputs, ScoreResult,
    ScoreSettings, ScoreSource, ScoreTable, Scorer, WeightDistribution,
};

// Thesis Table 11, in its order: PDM tool, swivel sub, rotating IRN.
const PDM: [f64; 14] = [6., 4., 5., 4., 7., 5., 7., 7., 4., 5., 8., 7., 8., 7.];
const SWIVEL: [f64; 14] = [8., 9., 8., 3., 7., 9., 5., 9., 9., 7., 5., 4., 4., 3.];
const IRN: [f64; 14] = [5., 4., 6., 8., 5., 7., 8., 7., 6., 8., 3., 4., 8., 4.];
const NAMES: [&str; 14] = [
    "Cost",
    "Simplicity",
    "Maintenance",
    "Consequence of Failure",
    "Safety",
    "Power Supply",
    "Innovative",
    "Feasibility",
    "Robustness",
    "Stability",
    "Installation Process",
    "Added Connection-Time",
    "Rig Space Occupation",
    "Gross Weight",
];
const COF: usize = 3;

fn no_progress(_: u64) {}

fn thesis_table() -> ScoreTable {
    let criteria = scoring_input::thesis_criteria().unwrap();
    ScoreTable::build(&criteria, &NoInputs, false, &mut Vec::new()).unwrap()
}

fn run(method: Method, weights: Vec<f64>, mc: Option<MonteCarloSettings>) -> ScoreResult {
    scoring::score(
        &thesis_table(),
        &ScoreSettings {
            method,
            weights,
            monte_carlo: mc,
        },
        &no_progress,
    )
    .unwrap()
}

fn equal() -> Vec<f64> {
    vec![1.0; 14]
}

// ------------------------------------------------------------------ Table 11 itself

#[test]
fn embedded_criteria_are_table_11_in_order_with_table_10_comments() {
    let c = scoring_input::thesis_criteria().unwrap();
    assert_eq!(c.concepts, ["PDM tool", "Swivel sub", "Rotating IRN"]);
    assert_eq!(c.criterion_names(), NAMES);
    for (i, cr) in c.criteria.iter().enumerate() {
        assert_eq!(cr.scores, [PDM[i], SWIVEL[i], IRN[i]], "{}", cr.name);
        assert_eq!(cr.weight, 1.0);
        assert!(
            cr.comments.iter().all(|s| !s.is_empty()),
            "{} lacks Table 10 comments",
            cr.name
        );
    }
    // spot checks of Table 10's wording
    assert!(c.criteria[13].comments[2].contains("1000 kg"));
    assert!(c.criteria[11].comments[0].contains("5 sec"));
}

#[test]
fn table_11_totals_and_averages_exactly() {
    // Thesis Table 11: total score 84 / 90 / 83, average 6.0 / 6.4 / 5.9, equal weights.
    let r = run(Method::WeightedSum, equal(), None);
    assert_eq!(r.totals, [84.0, 90.0, 83.0]);
    assert_eq!(r.averages, [84.0 / 14.0, 90.0 / 14.0, 83.0 / 14.0]);
    let one_decimal: Vec<String> = r.averages.iter().map(|a| format!("{a:.1}")).collect();
    assert_eq!(one_decimal, ["6.0", "6.4", "5.9"]);
    // the weighted-sum score with weights summing to 1 is the average
    for j in 0..3 {
        assert!((r.scores[j] - r.averages[j]).abs() < 1e-12);
    }
    assert_eq!(r.ranking, ["Swivel sub", "PDM tool", "Rotating IRN"]);
    assert_eq!(r.recommendation, "Swivel sub"); // thesis section 7.5
    assert_eq!(r.ranks, [2, 1, 3]);
}

#[test]
fn scaling_all_weights_changes_nothing() {
    let a = run(Method::Topsis, equal(), None);
    let b = run(Method::Topsis, vec![7.5; 14], None);
    assert_eq!(a.scores, b.scores);
    assert_eq!(a.totals, b.totals);
}

// ------------------------------------------------------------------ methods

#[test]
fn weighted_product_equal_weights_by_hand() {
    // Weighted geometric mean: (Π sᵢ)^(1/14); the products of integers are exact in f64.
    let r = run(Method::WeightedProduct, equal(), None);
    for (j, col) in [PDM, SWIVEL, IRN].iter().enumerate() {
        let product: f64 = col.iter().product();
        let expected = product.powf(1.0 / 14.0);
        assert!(
            (r.scores[j] - expected).abs() < 1e-12,
            "{} vs {expected}",
            r.scores[j]
        );
    }
    // 5.824, 5.976, 5.661: swivel sub first, PDM second
    assert_eq!(r.ranking, ["Swivel sub", "PDM tool", "Rotating IRN"]);
}

/// Textbook TOPSIS (Hwang & Yoon 1981), written out step by step, independent of the crate.
fn topsis_by_hand(cols: &[[f64; 14]], w: &[f64]) -> Vec<f64> {
    let m = cols.len();
    let mut v = vec![[0.0; 14]; m];
    for i in 0..14 {
        let norm = (0..m).map(|j| cols[j][i] * cols[j][i]).sum::<f64>().sqrt();
        for j in 0..m {
            v[j][i] = w[i] * cols[j][i] / norm;
        }
    }
    let ideal: Vec<f64> = (0..14)
        .map(|i| (0..m).map(|j| v[j][i]).fold(f64::MIN, f64::max))
        .collect();
    let anti: Vec<f64> = (0..14)
        .map(|i| (0..m).map(|j| v[j][i]).fold(f64::MAX, f64::min))
        .collect();
    (0..m)
        .map(|j| {
            let dp = (0..14)
                .map(|i| (v[j][i] - ideal[i]).powi(2))
                .sum::<f64>()
                .sqrt();
            let dm = (0..14)
                .map(|i| (v[j][i] - anti[i]).powi(2))
                .sum::<f64>()
                .sqrt();
            dm / (dp + dm)
        })
        .collect()
}

#[test]
fn topsis_equal_weights_matches_the_textbook_steps() {
    let r = run(Method::Topsis, equal(), None);
    let expected = topsis_by_hand(&[PDM, SWIVEL, IRN], &[1.0 / 14.0; 14]);
    for j in 0..3 {
        assert!((r.scores[j] - expected[j]).abs() < 1e-12);
    }
    // 0.4825, 0.4846, 0.4413: swivel sub first by a hair, PDM second
    assert_eq!(r.ranking, ["Swivel sub", "PDM tool", "Rotating IRN"]);
    assert!(
        stickslip::present::text::method_normalisation(r.method).contains("vector normalisation")
    );
}

#[test]
fn topsis_with_uneven_weights_matches_the_textbook_steps() {
    let raw: Vec<f64> = (0..14).map(|i| 1.0 + i as f64 * 0.37).collect();
    let sum: f64 = raw.iter().sum();
    let w: Vec<f64> = raw.iter().map(|x| x / sum).collect();
    let r = run(Method::Topsis, raw, None);
    let expected = topsis_by_hand(&[PDM, SWIVEL, IRN], &w);
    for j in 0..3 {
        assert!((r.scores[j] - expected[j]).abs() < 1e-12);
    }
}

#[test]
fn weighted_sum_follows_the_weights() {
    // Only cost counts: the scores are the cost scores 6, 8, 5.
    let mut w = vec![0.0; 14];
    w[0] = 1.0;
    let r = run(Method::WeightedSum, w, None);
    assert_eq!(r.scores, [6.0, 8.0, 5.0]);
    // Table 11 totals scaled: 14 × the cost scores
    assert_eq!(r.totals, [84.0, 112.0, 70.0]);
}

// ------------------------------------------------------------------ weight stability

#[test]
fn consequence_of_failure_hands_first_place_to_the_rotating_irn() {
    // By hand (equal weights, others rescaled proportionally, t = normalised weight of
    // Consequence of Failure): S_j(t) = t·s_CoF,j + (1 − t)·B_j with B_j the mean of the other
    // 13 scores: B_swivel = (90 − 3)/13 = 87/13, B_IRN = (83 − 8)/13 = 75/13, B_PDM = 80/13.
    // Swivel = IRN: 3t + (1 − t)·87/13 = 8t + (1 − t)·75/13 → 12(1 − t) = 65t → t = 12/77.
    // Swivel = PDM: 7(1 − t) = 13t → t = 7/20 > 12/77, so the IRN takes over first.
    // Lowering the weight only helps the swivel sub (its CoF score is the lowest): lower = 0.
    // In raw weights with the other 13 at 1: w/(w + 13) = 12/77 → w = 2.4.
    let r = run(Method::WeightedSum, equal(), None);
    let s = &r.stability[COF];
    assert_eq!(s.criterion, "Consequence of Failure");
    assert!(s.exact);
    assert!(
        (s.upper_weight - 12.0 / 77.0).abs() < 1e-14,
        "{}",
        s.upper_weight
    );
    assert_eq!(s.lower_weight, 0.0);
    assert_eq!(s.winner_above.as_deref(), Some("Rotating IRN"));
    assert_eq!(s.winner_below, None);
    assert!((s.upper_raw_weight.unwrap() - 2.4).abs() < 1e-12);

    // and scoring at raw weights either side of 2.4 confirms it
    let mut w = equal();
    w[COF] = 2.39;
    assert_eq!(
        run(Method::WeightedSum, w.clone(), None).recommendation,
        "Swivel sub"
    );
    w[COF] = 2.41;
    assert_eq!(
        run(Method::WeightedSum, w, None).recommendation,
        "Rotating IRN"
    );
}

/// The closed form derived independently: for criterion k, every rival j's crossing
/// t = (B* − Bj) / ((B* − Bj) − (s_k* − s_kj)) with B the mean of the other 13 scores.
#[test]
fn every_weighted_sum_limit_matches_the_closed_form() {
    let cols = [PDM, SWIVEL, IRN];
    let totals: Vec<f64> = cols.iter().map(|c| c.iter().sum()).collect();
    let r = run(Method::WeightedSum, equal(), None);
    let top = 1; // swivel sub
    for k in 0..14 {
        let b: Vec<f64> = (0..3).map(|j| (totals[j] - cols[j][k]) / 13.0).collect();
        let mut upper: (f64, Option<usize>) = (1.0, None);
        let mut lower: (f64, Option<usize>) = (0.0, None);
        for j in [0, 2] {
            let gap = b[top] - b[j];
            let denom = gap - (cols[top][k] - cols[j][k]);
            if denom == 0.0 {
                continue;
            }
            let t = gap / denom;
            if t > 1.0 / 14.0 && t < upper.0 {
                upper = (t, Some(j));
            }
            if t < 1.0 / 14.0 && t > lower.0 {
                lower = (t, Some(j));
            }
        }
        let s = &r.stability[k];
        assert!(
            (s.upper_weight - upper.0).abs() < 1e-13,
            "{}: {} vs {}",
            NAMES[k],
            s.upper_weight,
            upper.0
        );
        assert!(
            (s.lower_weight - lower.0).abs() < 1e-13,
            "{}: {} vs {}",
            NAMES[k],
            s.lower_weight,
            lower.0
        );
        let name = |j: Option<usize>| j.map(|j| r.concepts[j].clone());
        assert_eq!(s.winner_above, name(upper.1), "{}", NAMES[k]);
        assert_eq!(s.winner_below, name(lower.1), "{}", NAMES[k]);
    }
    // Table 11 equal weights: only criteria where the swivel sub scores below a rival can end
    // its lead; Innovative (5 vs 8) at t = 10/49, Stability at 8/21.
    assert!((r.stability[6].upper_weight - 10.0 / 49.0).abs() < 1e-13);
    assert!((r.stability[9].upper_weight - 8.0 / 21.0).abs() < 1e-13);
}

#[test]
fn bracketing_agrees_with_the_closed_form_on_the_weighted_sum() {
    let flat: Vec<f64> = (0..14).flat_map(|i| [PDM[i], SWIVEL[i], IRN[i]]).collect();
    let scorer = Scorer::new(Method::WeightedSum, &flat, 14, 3);
    for weights in [
        vec![1.0 / 14.0; 14],
        (0..14)
            .map(|i| (1.0 + i as f64) / 105.0)
            .collect::<Vec<_>>(),
    ] {
        for k in 0..14 {
            let exact = stability::closed_form(&scorer, &weights, k);
            let refined = stability::bracketed(&scorer, &weights, k);
            assert!(
                (exact.0 - refined.0).abs() < 1e-9 && (exact.1 - refined.1).abs() < 1e-9,
                "{k}: {exact:?} vs {refined:?}"
            );
            assert_eq!((exact.2, exact.3), (refined.2, refined.3), "{k}");
        }
    }
}

#[test]
fn topsis_and_product_limits_are_real_changes_of_leader() {
    for method in [Method::Topsis, Method::WeightedProduct] {
        let r = run(method, equal(), None);
        let flat: Vec<f64> = (0..14).flat_map(|i| [PDM[i], SWIVEL[i], IRN[i]]).collect();
        let scorer = Scorer::new(method, &flat, 14, 3);
        let base = vec![1.0 / 14.0; 14];
        let mut w = vec![0.0; 14];
        let mut leader = |k: usize, t: f64| {
            stability::weights_at(&base, k, t, &mut w);
            scoring::ranking_order(&scorer.scores(&w))[0]
        };
        for (k, s) in r.stability.iter().enumerate() {
            assert!(!s.exact);
            assert!(s.lower_weight <= 1.0 / 14.0 + 1e-12 && s.upper_weight >= 1.0 / 14.0 - 1e-12);
            if let Some(who) = &s.winner_above {
                assert_eq!(
                    leader(k, s.upper_weight - 1e-7),
                    1,
                    "{method:?} {}",
                    s.criterion
                );
                assert_eq!(
                    &r.concepts[leader(k, s.upper_weight + 1e-7)],
                    who,
                    "{method:?} {}",
                    s.criterion
                );
            } else {
                assert_eq!(s.upper_weight, 1.0);
            }
            if let Some(who) = &s.winner_below {
                assert_eq!(
                    leader(k, s.lower_weight + 1e-7),
                    1,
                    "{method:?} {}",
                    s.criterion
                );
                assert_eq!(
                    &r.concepts[leader(k, s.lower_weight - 1e-7)],
                    who,
                    "{method:?} {}",
                    s.criterion
                );
            } else {
                assert_eq!(s.lower_weight, 0.0);
            }
        }
    }
}

// ------------------------------------------------------------------ Monte-Carlo

fn uniform(samples: u64, seed: u64) -> Option<MonteCarloSettings> {
    Some(MonteCarloSettings {
        samples,
        seed,
        distribution: WeightDistribution::UniformSimplex,
    })
}

#[test]
fn monte_carlo_converges_and_sums_to_one() {
    for method in [Method::WeightedSum, Method::WeightedProduct, Method::Topsis] {
        let a = run(method, equal(), uniform(200_000, 1));
        let b = run(method, equal(), uniform(200_000, 2));
        let (pa, pb) = (&a.rank_probabilities, &b.rank_probabilities);
        assert_eq!(pa.len(), 3);
        for j in 0..3 {
            let row: f64 = pa[j].iter().sum();
            assert!((row - 1.0).abs() < 1e-12, "concept {j} row sums to {row}");
            for r in 0..3 {
                assert!(
                    (pa[j][r] - pb[j][r]).abs() < 0.01,
                    "{method:?} concept {j} rank {r}: {} vs {}",
                    pa[j][r],
                    pb[j][r]
                );
            }
        }
        for r in 0..3 {
            let col: f64 = (0..3).map(|j| pa[j][r]).sum();
            assert!((col - 1.0).abs() < 1e-12, "rank {r} sums to {col}");
        }
        assert_ne!(pa, pb, "different seeds must give different draws");
        // central weights are weight vectors
        for w in a
            .monte_carlo
            .as_ref()
            .unwrap()
            .central_weights
            .iter()
            .flatten()
        {
            assert!((w.iter().sum::<f64>() - 1.0).abs() < 1e-9);
        }
    }
}

#[test]
fn monte_carlo_is_reproducible_whatever_the_thread_count() {
    let a = run(Method::Topsis, equal(), uniform(50_000, 7));
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let b = pool.install(|| run(Method::Topsis, equal(), uniform(50_000, 7)));
    assert_eq!(a.rank_probabilities, b.rank_probabilities);
    assert_eq!(
        a.monte_carlo.unwrap().central_weights,
        b.monte_carlo.unwrap().central_weights
    );
}

#[test]
fn uniform_simplex_two_criteria_by_hand() {
    // Concepts A = (6, 4) and B = (4, 8) on two criteria. Weighted sum: A wins when
    // 6w + 4(1 − w) > 4w + 8(1 − w), i.e. w > 2/3. Uniform on the 2-simplex makes w ~ U(0, 1),
    // so P(A first) = 1/3 and A's central weight on criterion 1 is the mean of U(2/3, 1) = 5/6.
    let scorer = Scorer::new(Method::WeightedSum, &[6.0, 4.0, 4.0, 8.0], 2, 2);
    let r = montecarlo::run(
        &scorer,
        &[0.5, 0.5],
        &uniform(200_000, 3).unwrap(),
        &no_progress,
    )
    .unwrap();
    assert!(
        (r.rank_probabilities[0][0] - 1.0 / 3.0).abs() < 0.005,
        "{:?}",
        r.rank_probabilities
    );
    let central = r.central_weights[0].as_ref().unwrap();
    assert!((central[0] - 5.0 / 6.0).abs() < 0.003, "{central:?}");
    let central_b = r.central_weights[1].as_ref().unwrap();
    assert!((central_b[0] - 1.0 / 3.0).abs() < 0.003, "{central_b:?}"); // mean of U(0, 2/3)
}

#[test]
fn weights_around_the_set_ones() {
    // Spread 0: every draw is the set weights, so the swivel sub is always first.
    let mc = Some(MonteCarloSettings {
        samples: 10_000,
        seed: 1,
        distribution: WeightDistribution::AroundWeights { spread: 0.0 },
    });
    let r = run(Method::WeightedSum, equal(), mc);
    assert_eq!(r.rank_probabilities[1][0], 1.0);
    assert_eq!(r.rank_probabilities[0][1], 1.0);
    // ±50 % around equal weights keeps every weight within [1/3, 3] × the others: the swivel
    // sub usually stays first but not always.
    let mc = Some(MonteCarloSettings {
        samples: 100_000,
        seed: 1,
        distribution: WeightDistribution::AroundWeights { spread: 0.5 },
    });
    let r = run(Method::WeightedSum, equal(), mc);
    let p = r.rank_probabilities[1][0];
    assert!(p > 0.8 && p < 1.0, "{p}");
    // a weight set to zero stays zero in every draw
    let mut w = equal();
    w[0] = 0.0;
    let mc = Some(MonteCarloSettings {
        samples: 20_000,
        seed: 1,
        distribution: WeightDistribution::AroundWeights { spread: 0.9 },
    });
    let r = run(Method::WeightedSum, w, mc);
    for c in r.monte_carlo.unwrap().central_weights.iter().flatten() {
        assert_eq!(c[0], 0.0);
    }
}

#[test]
fn monte_carlo_progress_reaches_the_sample_count() {
    let seen = std::sync::atomic::AtomicU64::new(0);
    let progress = |d: u64| {
        seen.fetch_max(d, std::sync::atomic::Ordering::Relaxed);
    };
    let flat: Vec<f64> = (0..14).flat_map(|i| [PDM[i], SWIVEL[i], IRN[i]]).collect();
    let scorer = Scorer::new(Method::WeightedSum, &flat, 14, 3);
    montecarlo::run(
        &scorer,
        &[1.0 / 14.0; 14],
        &uniform(10_001, 1).unwrap(),
        &progress,
    )
    .unwrap();
    assert_eq!(seen.into_inner(), 10_001);
}

// ------------------------------------------------------------------ AHP

#[test]
fn ahp_textbook_matrix() {
    // The common 3×3 textbook matrix (e.g. Saaty 1980; Taha, Operations Research, ch. 15):
    // A = [[1, 3, 5], [1/3, 1, 3], [1/5, 1/3, 1]]. For a 3×3 reciprocal matrix
    // det(A − λI) = 0 reduces to λ³ − 3λ² − (c + 1/c − 2) = 0 with c = a12·a23/a13 = 9/5;
    // solved here by Newton's method: λmax = 3.0385, CI = (λ − 3)/2 = 0.0193, RI(3) = 0.58,
    // CR = 0.0332 (published: 0.033); weights 0.637, 0.258, 0.105.
    let a = vec![
        vec![1.0, 3.0, 5.0],
        vec![1.0 / 3.0, 1.0, 3.0],
        vec![0.2, 1.0 / 3.0, 1.0],
    ];
    let r = ahp::priorities(&a).unwrap();
    let c: f64 = 3.0 * 3.0 / 5.0;
    let k = c + 1.0 / c - 2.0;
    let mut lambda: f64 = 3.1;
    for _ in 0..50 {
        lambda -=
            (lambda.powi(3) - 3.0 * lambda * lambda - k) / (3.0 * lambda * lambda - 6.0 * lambda);
    }
    assert!(
        (r.lambda_max - lambda).abs() < 1e-10,
        "{} vs {lambda}",
        r.lambda_max
    );
    assert!((r.lambda_max - 3.0385).abs() < 1e-4);
    assert!((r.consistency_index - (lambda - 3.0) / 2.0).abs() < 1e-10);
    assert!((r.consistency_ratio - (lambda - 3.0) / 2.0 / 0.58).abs() < 1e-10);
    assert!((r.consistency_ratio - 0.0332).abs() < 1e-4);
    assert!(!r.inconsistent);
    for (w, e) in r.weights.iter().zip([0.637, 0.258, 0.105]) {
        assert!((w - e).abs() < 1e-3, "{:?}", r.weights);
    }
    // the weights are the eigenvector: A·w = λ·w
    for i in 0..3 {
        let aw: f64 = (0..3).map(|j| a[i][j] * r.weights[j]).sum();
        assert!((aw - lambda * r.weights[i]).abs() < 1e-10);
    }
}

#[test]
fn ahp_consistent_matrix_recovers_the_weights_and_inconsistent_one_warns() {
    let w = [0.5, 0.3, 0.15, 0.05];
    let a: Vec<Vec<f64>> = (0..4)
        .map(|i| (0..4).map(|j| w[i] / w[j]).collect())
        .collect();
    let r = ahp::priorities(&a).unwrap();
    for i in 0..4 {
        assert!((r.weights[i] - w[i]).abs() < 1e-12);
    }
    assert!(r.consistency_ratio.abs() < 1e-12);
    // a cycle: 1 ≫ 2 ≫ 3 ≫ 1
    let bad = vec![
        vec![1.0, 9.0, 1.0 / 9.0],
        vec![1.0 / 9.0, 1.0, 9.0],
        vec![9.0, 1.0 / 9.0, 1.0],
    ];
    let r = ahp::priorities(&bad).unwrap();
    assert!(r.consistency_ratio > 0.1);
    assert!(r.inconsistent);
}

#[test]
fn ahp_rejects_bad_matrices() {
    let e = ahp::priorities(&[vec![1.0, 2.0], vec![2.0, 1.0]])
        .unwrap_err()
        .to_string();
    assert!(e.contains("not reciprocal"), "{e}");
    let e = ahp::priorities(&[vec![1.0, -2.0], vec![-0.5, 1.0]])
        .unwrap_err()
        .to_string();
    assert!(e.contains("positive"), "{e}");
    let e = ahp::priorities(&[vec![1.0, 2.0]]).unwrap_err().to_string();
    assert!(e.contains("square"), "{e}");
    let e = ahp::priorities(&[vec![2.0]]).unwrap_err().to_string();
    assert!(e.contains("diagonal"), "{e}");
}

// ------------------------------------------------------------------ derived criteria

#[test]
fn linear_scale_is_clamped() {
    // The issue's example: added connection time 0 s → 9, 30 s → 3.
    let s = LinearScale {
        input: (0.0, 30.0),
        score: (9.0, 3.0),
    };
    assert_eq!(s.score(0.0), 9.0);
    assert_eq!(s.score(15.0), 6.0);
    assert_eq!(s.score(5.0), 8.0);
    assert_eq!(s.score(-10.0), 9.0);
    assert_eq!(s.score(45.0), 3.0);
}

#[test]
fn derived_scores_stay_off_by_default_and_come_from_named_numbers() {
    let criteria = scoring_input::thesis_criteria().unwrap();
    // thesis chapter 8 / Table 10: 5 s, 10 + 5 s, 10 + 5 s added per connection
    let mut inputs = BTreeMap::new();
    inputs.insert("added_seconds_per_connection.pdm_tool".to_string(), 5.0);
    inputs.insert("added_seconds_per_connection.Swivel sub".to_string(), 15.0);
    inputs.insert(
        "ADDED_SECONDS_PER_CONNECTION.rotating-irn".to_string(),
        15.0,
    );
    let mut notes = Vec::new();
    let off = ScoreTable::build(&criteria, &inputs, false, &mut notes).unwrap();
    assert_eq!(off.scores[11], [7.0, 4.0, 4.0]);
    assert!(off.sources[11]
        .iter()
        .all(|s| *s == ScoreSource::Subjective));
    let on = ScoreTable::build(&criteria, &inputs, true, &mut notes).unwrap();
    assert_eq!(on.scores[11], [8.0, 6.0, 6.0]);
    assert_eq!(
        on.sources[11][1],
        ScoreSource::Derived {
            input: "added_seconds_per_connection.swivel_sub".into(),
            value: 15.0,
            subjective_score: 4.0
        }
    );
    // no numbers for gross weight or power: those keep the thesis scores, with a note
    assert_eq!(on.scores[13], [7.0, 3.0, 4.0]);
    assert!(
        notes
            .iter()
            .map(scoring_note)
            .any(|n| n.contains("Gross Weight") && n.contains("gross_weight_kg.pdm_tool")),
        "{notes:?}"
    );
}

// ------------------------------------------------------------------ degenerate cases

fn table_from(text: &str) -> ScoreTable {
    let c = scoring_input::criteria_from_text(text, "test").unwrap();
    ScoreTable::build(&c, &NoInputs, false, &mut Vec::new()).unwrap()
}

fn all_finite(r: &ScoreResult) -> bool {
    let mut v: Vec<f64> = r
        .scores
        .iter()
        .chain(&r.totals)
        .chain(&r.averages)
        .copied()
        .collect();
    for s in &r.stability {
        v.extend([s.lower_weight, s.upper_weight]);
    }
    v.extend(r.rank_probabilities.iter().flatten());
    v.iter().all(|x| x.is_finite())
}

#[test]
fn degenerate_cases_give_messages_not_nan() {
    let mc = uniform(5_000, 1);
    // a single concept
    let t = table_from(
        r#"Criteria(concepts: ["Only"], criteria: [(name: "A", scores: [5]), (name: "B", scores: [0])])"#,
    );
    for method in [Method::WeightedSum, Method::WeightedProduct, Method::Topsis] {
        let r = scoring::score(
            &t,
            &ScoreSettings {
                method,
                weights: vec![1.0, 1.0],
                monte_carlo: mc,
            },
            &no_progress,
        )
        .unwrap();
        assert!(all_finite(&r), "{method:?}: {r:?}");
        assert_eq!(r.ranking, ["Only"]);
        assert_eq!(r.rank_probabilities, [[1.0]]);
        assert!(r
            .notes
            .iter()
            .map(scoring_note)
            .any(|n| n.contains("only one concept")));
    }
    // identical concepts: a tie everywhere, TOPSIS distances all zero
    let t = table_from(
        r#"Criteria(concepts: ["X", "Y"], criteria: [(name: "A", scores: [5, 5]), (name: "B", scores: [0, 0])])"#,
    );
    for method in [Method::WeightedSum, Method::WeightedProduct, Method::Topsis] {
        let r = scoring::score(
            &t,
            &ScoreSettings {
                method,
                weights: vec![1.0, 1.0],
                monte_carlo: mc,
            },
            &no_progress,
        )
        .unwrap();
        assert!(all_finite(&r), "{method:?}: {r:?}");
        assert!(
            r.notes.iter().map(scoring_note).any(|n| n.contains("tie")),
            "{method:?} {:?}",
            r.notes
        );
        assert!(r
            .notes
            .iter()
            .map(scoring_note)
            .any(|n| n.contains("cannot change the ranking")));
        assert_eq!(r.ranks, [1, 1]);
        assert_eq!(r.monte_carlo.as_ref().unwrap().tied_samples, 5_000);
        if method == Method::Topsis {
            assert_eq!(r.scores, [0.5, 0.5]);
            assert!(r
                .notes
                .iter()
                .map(scoring_note)
                .any(|n| n.contains("vector norm 0")));
        }
    }
    // a zero score under the weighted product
    let t = table_from(
        r#"Criteria(concepts: ["X", "Y"], criteria: [(name: "A", scores: [0, 5]), (name: "B", scores: [9, 5])])"#,
    );
    let r = scoring::score(
        &t,
        &ScoreSettings {
            method: Method::WeightedProduct,
            weights: vec![1.0, 1.0],
            monte_carlo: None,
        },
        &no_progress,
    )
    .unwrap();
    assert_eq!(r.scores[0], 0.0);
    assert!(r
        .notes
        .iter()
        .map(scoring_note)
        .any(|n| n.contains("product is 0")));
    // ... but not when that criterion has weight 0
    let r = scoring::score(
        &t,
        &ScoreSettings {
            method: Method::WeightedProduct,
            weights: vec![0.0, 1.0],
            monte_carlo: None,
        },
        &no_progress,
    )
    .unwrap();
    assert!(
        (r.scores[0] - 9.0).abs() < 1e-12 && (r.scores[1] - 5.0).abs() < 1e-12,
        "{:?}",
        r.scores
    );
    // all weights zero
    let e = scoring::score(
        &t,
        &ScoreSettings {
            method: Method::WeightedSum,
            weights: vec![0.0, 0.0],
            monte_carlo: None,
        },
        &no_progress,
    )
    .unwrap_err();
    assert!(
        e.to_string().contains("all criterion weights are zero"),
        "{e}"
    );
    // the only weighted criterion's stability: the others share the rest equally
    let r = scoring::score(
        &t,
        &ScoreSettings {
            method: Method::WeightedSum,
            weights: vec![1.0, 0.0],
            monte_carlo: None,
        },
        &no_progress,
    )
    .unwrap();
    assert!(all_finite(&r));
    // Y leads (5 vs 0); with criterion A alone weighted at t, X = 9(1 − t), Y = 5: X takes over below t = 4/9
    assert!(
        (r.stability[0].lower_weight - 4.0 / 9.0).abs() < 1e-12,
        "{:?}",
        r.stability[0]
    );
    assert_eq!(r.stability[0].winner_below.as_deref(), Some("X"));
}

// ------------------------------------------------------------------ names

#[test]
fn criterion_names_case_insensitive_with_unambiguous_prefixes() {
    let names: Vec<String> = NAMES.iter().map(|s| s.to_string()).collect();
    assert_eq!(scoring::resolve_name("cost", &names, "criterion"), Ok(0));
    assert_eq!(
        scoring::resolve_name("GROSS weight", &names, "criterion"),
        Ok(13)
    );
    assert_eq!(scoring::resolve_name("cons", &names, "criterion"), Ok(3));
    assert_eq!(
        scoring::resolve_name("added connection time", &names, "criterion"),
        Ok(11)
    );
    assert_eq!(scoring::resolve_name("rig", &names, "criterion"), Ok(12));
    let e = scoring::resolve_name("s", &names, "criterion").unwrap_err();
    assert!(
        e.contains("ambiguous")
            && e.contains("Simplicity")
            && e.contains("Safety")
            && e.contains("Stability"),
        "{e}"
    );
    let e = scoring::resolve_name("price", &names, "criterion").unwrap_err();
    assert!(
        e.contains("unknown criterion \"price\"") && e.contains("\"Gross Weight\""),
        "{e}"
    );
}

// ------------------------------------------------------------------ CLI

/// `stickslip score THESIS-BASE ARGS --json`.
fn score_json(args: &[&str]) -> serde_json::Value {
    score_json_with(&thesis_arg(), args)
}

/// `stickslip score STUDY ARGS --json`.
fn score_json_with(study: &str, args: &[&str]) -> serde_json::Value {
    let out = bin()
        .arg("score")
        .arg(study)
        .args(args)
        .arg("--json")
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        out.stderr.is_empty(),
        "progress output when piped: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn cli_json_contract() {
    let v = score_json(&["--samples", "20000"]);
    assert_eq!(
        v["concepts"],
        serde_json::json!(["PDM tool", "Swivel sub", "Rotating IRN"])
    );
    assert_eq!(v["totals"], serde_json::json!([84.0, 90.0, 83.0]));
    assert_eq!(
        v["ranking"],
        serde_json::json!(["Swivel sub", "PDM tool", "Rotating IRN"])
    );
    assert_eq!(v["method"], "weighted-sum");
    assert!((v["scores"][1].as_f64().unwrap() - 90.0 / 14.0).abs() < 1e-12);
    assert!((v["averages"][0].as_f64().unwrap() - 6.0).abs() < 1e-12);
    let s = &v["stability"][3];
    assert_eq!(s["criterion"], "Consequence of Failure");
    assert!((s["upper_weight"].as_f64().unwrap() - 12.0 / 77.0).abs() < 1e-12);
    assert_eq!(s["lower_weight"].as_f64().unwrap(), 0.0);
    assert_eq!(s["winner_above"], "Rotating IRN");
    assert!(s["winner_below"].is_null());
    assert_eq!(v["stability"].as_array().unwrap().len(), 14);
    let p = v["rank_probabilities"].as_array().unwrap();
    assert_eq!(p.len(), 3);
    let first: f64 = p.iter().map(|row| row[0].as_f64().unwrap()).sum();
    assert!((first - 1.0).abs() < 1e-12);
}

#[test]
fn cli_weights_methods_and_prefixes() {
    // --weight "cons=2.41": the rotating IRN takes over (limit 2.4, see above)
    let v = score_json(&["--weight", "CONS=2.41", "--samples", "0"]);
    assert_eq!(v["ranking"][0], "Rotating IRN");
    assert_eq!(v["rank_probabilities"], serde_json::json!([]));
    let v = score_json(&[
        "--weight",
        "cost=3",
        "--weight",
        "gross weight=0.5",
        "--samples",
        "0",
    ]);
    let c = v["criteria"].as_array().unwrap();
    assert_eq!(c[0]["weight"], 3.0);
    assert_eq!(c[13]["weight"], 0.5);
    // Σw = 12 + 3 + 0.5 = 15.5 → the cost weight is 3/15.5
    assert!((c[0]["normalised_weight"].as_f64().unwrap() - 3.0 / 15.5).abs() < 1e-12);
    for (m, name) in [
        ("weighted-product", "weighted-product"),
        ("topsis", "topsis"),
    ] {
        let v = score_json(&["--method", m, "--samples", "1000"]);
        assert_eq!(v["method"], name);
        assert_eq!(v["ranking"][0], "Swivel sub");
    }
}

#[test]
fn cli_text_output_states_normalisation() {
    let out = bin()
        .args(["score", "--method", "topsis", "--samples", "2000"])
        .arg(thesis_arg())
        .output()
        .unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("normalised to sum 1"));
    assert!(text.contains("vector normalisation"));
    assert!(text.contains("Recommendation: Swivel sub"));
    assert!(text.contains("Monte-Carlo weights (SMAA): 2000 draws"));
}

#[test]
fn cli_weights_file_and_ahp() {
    let d = temp_dir("weights");
    let plain = d.join("w.ron");
    std::fs::write(&plain, r#"Weights(weights: {"consequence": 2.41})"#).unwrap();
    let v = score_json(&["--weights", plain.to_str().unwrap(), "--samples", "0"]);
    assert_eq!(v["ranking"][0], "Rotating IRN");
    let ahp_file = d.join("ahp.ron");
    std::fs::write(&ahp_file, r#"Weights(ahp: (criteria: ["cost", "safety", "feasibility"], matrix: [[1, 3, 5], [0.3333, 1, 3], [0.2, 0.3333, 1]]))"#).unwrap();
    let v = score_json(&["--weights", ahp_file.to_str().unwrap(), "--samples", "0"]);
    let cr = v["ahp"]["result"]["consistency_ratio"].as_f64().unwrap();
    assert!((cr - 0.0332).abs() < 2e-3, "{cr}");
    assert_eq!(v["criteria"][1]["weight"], 0.0);
    assert!(v["notes"]
        .as_array()
        .unwrap()
        .iter()
        .any(|n| n.as_str().unwrap().contains("not in the comparison")));
    let bad = d.join("bad-ahp.ron");
    std::fs::write(&bad, r#"Weights(ahp: (criteria: ["cost", "safety", "feasibility"], matrix: [[1, 9, 0.1111], [0.1111, 1, 9], [9, 0.1111, 1]]))"#).unwrap();
    let v = score_json(&["--weights", bad.to_str().unwrap(), "--samples", "0"]);
    assert!(v["notes"]
        .as_array()
        .unwrap()
        .iter()
        .any(|n| n.as_str().unwrap().contains("above Saaty's limit")));
}

#[test]
fn cli_derived_inputs() {
    // --input numbers take precedence over the concept models: 0 s → 9, 30 s → 3, 10 s → 7
    let v = score_json(&[
        "--derived",
        "--input",
        "added_seconds_per_connection.pdm_tool=0",
        "--input",
        "added_seconds_per_connection.swivel_sub=30",
        "--input",
        "added_seconds_per_connection.rotating_irn=10",
        // the bottom-hole pressure behind the derived Safety and Stability, pinned: a window
        // margin of 0 bar → 6 on (−20, 20) → (3, 9); a range of 20 bar → 6 on (0, 40) → (9, 3)
        "--input",
        "window_margin_bar.pdm_tool=0",
        "--input",
        "window_margin_bar.swivel_sub=0",
        "--input",
        "window_margin_bar.rotating_irn=0",
        "--input",
        "bhp_range_bar.pdm_tool=20",
        "--input",
        "bhp_range_bar.swivel_sub=20",
        "--input",
        "bhp_range_bar.rotating_irn=20",
        "--samples",
        "0",
    ]);
    assert_eq!(
        v["criteria"][11]["scores"],
        serde_json::json!([9.0, 3.0, 7.0])
    );
    assert_eq!(v["criteria"][11]["sources"][0]["kind"], "derived");
    // gross weight still from the concept models (200 kg → 8.4, 14,730 kg → 3, 1000 kg → 6),
    // Safety (7, 7, 5) and Stability (5, 7, 8) both 6:
    // 84 − 7 + 9 − 7 + 8.4 − 1 + 1, 90 − 4 + 3 − 3 + 3 − 1 − 1, 83 − 4 + 7 − 4 + 6 + 1 − 2
    let totals: Vec<f64> = v["totals"]
        .as_array()
        .unwrap()
        .iter()
        .map(|t| t.as_f64().unwrap())
        .collect();
    for (t, e) in totals.iter().zip([87.4, 87.0, 87.0]) {
        assert!((t - e).abs() < 1e-9, "{totals:?}");
    }
}

fn study_with_scoring(dir: &std::path::Path, scoring: &str) -> PathBuf {
    let base = THESIS_BASE;
    let end = base.rfind(')').unwrap();
    let text = format!("{}    scoring: {scoring},\n)\n", &base[..end]);
    let p = dir.join("study.ron");
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn cli_study_scoring_section() {
    let d = temp_dir("study");
    let criteria =
        scoring_input::DEFAULT_CRITERIA.replace("scores: [6, 8, 5]", "scores: [9, 8, 5]");
    std::fs::write(d.join("mine.ron"), criteria).unwrap();
    let p = study_with_scoring(
        &d,
        r#"(criteria: "mine.ron", concepts: ["Rotating IRN", "pdm tool", "Swivel Sub"], weights: {"cost": 2}, method: Topsis, samples: 3000, seed: 5)"#,
    );
    let v = score_json_with(p.to_str().unwrap(), &[]);
    // columns follow the study's concept order
    assert_eq!(
        v["concepts"],
        serde_json::json!(["Rotating IRN", "PDM tool", "Swivel sub"])
    );
    assert_eq!(
        v["criteria"][0]["scores"],
        serde_json::json!([5.0, 9.0, 8.0])
    );
    assert_eq!(v["criteria"][0]["weight"], 2.0);
    assert_eq!(v["method"], "topsis");
    assert_eq!(v["monte_carlo"]["samples"], 3000);
    assert_eq!(v["monte_carlo"]["seed"], 5);
}

#[test]
fn init_writes_the_criteria_file() {
    assert!(stickslip::input::EMBEDDED_FILES
        .iter()
        .any(|(name, text)| *name == "criteria.ron" && *text == scoring_input::DEFAULT_CRITERIA));
}

// ------------------------------------------------------------------ bad input

fn score_fails(args: &[&str], expect: &[&str]) {
    let out = bin().arg("score").args(args).output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{args:?}: {err}");
    assert!(
        out.stdout.is_empty(),
        "{args:?} printed {}",
        String::from_utf8_lossy(&out.stdout)
    );
    for e in expect {
        assert!(err.contains(e), "{args:?}: expected {e:?} in {err}");
    }
}

#[test]
fn bad_weights_on_the_command_line() {
    score_fails(&["--weight", "cost=-1"], &["cost", "-1", "≥ 0"]);
    score_fails(&["--weight", "cost=NaN"], &["cost", "NaN", "finite"]);
    score_fails(&["--weight", "cost=inf"], &["finite"]);
    score_fails(
        &["--weight", "cost=heavy"],
        &["--weight cost=heavy", "expected a number", "\"heavy\""],
    );
    score_fails(&["--weight", "cost"], &["expected NAME=W"]);
    score_fails(
        &["--weight", "price=2"],
        &[
            "unknown criterion \"price\"",
            "\"Cost\"",
            "\"Gross Weight\"",
            "prefixes",
        ],
    );
    score_fails(
        &["--weight", "s=2"],
        &["ambiguous", "Simplicity", "Safety", "Stability"],
    );
    score_fails(&["--spread", "1.5"], &["--spread", "[0, 1)"]);
    score_fails(
        &["--input", "added_seconds_per_connection=5"],
        &["name the concept"],
    );
}

#[test]
fn all_weights_zero_is_refused() {
    let mut args: Vec<String> = Vec::new();
    for n in NAMES {
        args.push("--weight".into());
        args.push(format!("{n}=0"));
    }
    let refs: Vec<&str> = args.iter().map(String::as_str).collect();
    score_fails(&refs, &["all criterion weights are zero"]);
}

#[test]
fn bad_criteria_files() {
    let d = temp_dir("bad");
    let case = |name: &str, text: String, expect: &[&str]| {
        let p = d.join(name);
        std::fs::write(&p, text).unwrap();
        score_fails(&["--criteria", p.to_str().unwrap()], expect);
    };
    let base = scoring_input::DEFAULT_CRITERIA;
    case(
        "high.ron",
        base.replace("scores: [6, 8, 5]", "scores: [6, 11, 5]"),
        &[
            "criteria.0.scores.1",
            "Cost",
            "Swivel sub",
            "11",
            "from 0 (catastrophic) to 10",
        ],
    );
    case(
        "negative.ron",
        base.replace("scores: [4, 3, 8]", "scores: [4, -3, 8]"),
        &["criteria.3.scores.1", "-3", "from 0"],
    );
    case(
        "short.ron",
        base.replace("scores: [6, 8, 5]", "scores: [6, 8]"),
        &["criteria.0.scores", "one score per concept: 3"],
    );
    case(
        "weight.ron",
        base.replace("name: \"Cost\",", "name: \"Cost\", weight: -2,"),
        &["criteria.0.weight", "-2", "not negative"],
    );
    case(
        "dup.ron",
        base.replace("name: \"Simplicity\"", "name: \"cost\""),
        &["criteria.1.name", "repeats criteria.0"],
    );
    case(
        "unknown.ron",
        base.replace("name: \"Cost\",", "name: \"Cost\", wieght: 2,"),
        &["wieght"],
    );
    case(
        "scale.ron",
        base.replace("input: (0.0, 30.0)", "input: (30.0, 30.0)"),
        &["criteria.11.derived.scale.input", "two different"],
    );
    case(
        "noconcepts.ron",
        "Criteria(concepts: [], criteria: [])".into(),
        &["`concepts` is empty"],
    );
    score_fails(
        &["--criteria", d.join("missing.ron").to_str().unwrap()],
        &["cannot read", "missing.ron"],
    );
}

#[test]
fn criteria_concepts_must_match_the_study() {
    let d = temp_dir("concepts");
    let p = study_with_scoring(
        &d,
        r#"(concepts: ["PDM tool", "Swivel sub", "Roller centralizer"])"#,
    );
    score_fails(
        &[p.to_str().unwrap()],
        &[
            "Roller centralizer",
            "Rotating IRN",
            "must name the same concepts",
        ],
    );
    let p = study_with_scoring(&d, r#"(weights: {"durability": 2})"#);
    score_fails(
        &[p.to_str().unwrap()],
        &["scoring.weights", "unknown criterion \"durability\""],
    );
    let p = study_with_scoring(&d, r#"(criteria: "nowhere.ron")"#);
    score_fails(
        &[p.to_str().unwrap()],
        &["scoring.criteria", "nowhere.ron", "cannot read"],
    );
    // a criteria file of other concepts needs the study to name them
    let other = d.join("other.ron");
    std::fs::write(&other, r#"Criteria(concepts: ["Roller centralizer", "Lubricant"], criteria: [(name: "Cost", scores: [6, 8])])"#).unwrap();
    score_fails(
        &["--criteria", other.to_str().unwrap()],
        &[
            "Roller centralizer",
            "Rotating IRN",
            "must name the same concepts",
        ],
    );
    let p = study_with_scoring(&d, r#"(concepts: ["lubricant", "roller centralizer"])"#);
    let v = score_json_with(
        p.to_str().unwrap(),
        &["--criteria", other.to_str().unwrap(), "--samples", "1000"],
    );
    assert_eq!(
        v["concepts"],
        serde_json::json!(["Lubricant", "Roller centralizer"])
    );
    assert_eq!(v["ranking"][0], "Lubricant");
    let p = study_with_scoring(&d, r#"(spread: 2.0)"#);
    score_fails(&[p.to_str().unwrap()], &["scoring.spread"]);
}

#[test]
fn bad_weights_files() {
    let d = temp_dir("badw");
    let case = |name: &str, text: &str, expect: &[&str]| {
        let p = d.join(name);
        std::fs::write(&p, text).unwrap();
        score_fails(&["--weights", p.to_str().unwrap()], expect);
    };
    case(
        "neg.ron",
        r#"Weights(weights: {"cost": -1})"#,
        &["neg.ron", "Cost", "not negative"],
    );
    case(
        "name.ron",
        r#"Weights(weights: {"colour": 1})"#,
        &["unknown criterion \"colour\""],
    );
    case(
        "ahp.ron",
        r#"Weights(ahp: (criteria: ["cost", "safety"], matrix: [[1, 3], [3, 1]]))"#,
        &["ahp.matrix", "not reciprocal"],
    );
    case(
        "ahpsize.ron",
        r#"Weights(ahp: (criteria: ["cost", "safety", "feasibility"], matrix: [[1, 3], [0.3333, 1]]))"#,
        &["ahp.matrix", "3×3"],
    );
    case(
        "syntax.ron",
        r#"Weights(weights: {"cost": }"#,
        &["syntax.ron:1:27"],
    );
}

#[test]
fn cli_derived_from_the_concept_models() {
    // `stickslip concepts --json` for the same study gives the numbers; the default scales are
    // 0 s → 9 … 30 s → 3 (added connection time) and 0 kg → 9 … 2000 kg → 3 (gross weight).
    let out = bin()
        .args(["concepts", "--json"])
        .arg(thesis_arg())
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let concepts: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let v = score_json(&["--derived", "--samples", "0"]);
    let linear = |x: f64, x0: f64, x1: f64, s0: f64, s1: f64| {
        s0 + (s1 - s0) * ((x - x0) / (x1 - x0)).clamp(0.0, 1.0)
    };
    for j in 0..3 {
        let c = &concepts["concepts"][j];
        assert_eq!(c["name"], v["concepts"][j]);
        let seconds = c["added_seconds_per_connection"].as_f64().unwrap();
        let kg = c["gross_weight_kg"].as_f64().unwrap();
        let time_score = v["criteria"][11]["scores"][j].as_f64().unwrap();
        let weight_score = v["criteria"][13]["scores"][j].as_f64().unwrap();
        assert!((time_score - linear(seconds, 0.0, 30.0, 9.0, 3.0)).abs() < 1e-12);
        assert!((weight_score - linear(kg, 0.0, 2000.0, 9.0, 3.0)).abs() < 1e-12);
        assert_eq!(v["criteria"][11]["sources"][j]["kind"], "derived");
        assert_eq!(
            v["criteria"][11]["sources"][j]["value"].as_f64().unwrap(),
            seconds
        );
    }
    // thesis chapter 8: 5 s (PDM tool) and 10 + 5 s (swivel sub) per connection → 8, 6;
    // the rotating IRN's own sequence adds 39 s, beyond the scale's 30 s end → 3
    assert_eq!(
        v["criteria"][11]["scores"],
        serde_json::json!([8.0, 6.0, 3.0])
    );
    // the swivel sub draws no power, so Power Supply keeps the thesis scores, with a note
    assert_eq!(
        v["criteria"][5]["scores"],
        serde_json::json!([5.0, 9.0, 7.0])
    );
    assert!(v["notes"]
        .as_array()
        .unwrap()
        .iter()
        .any(|n| n.as_str().unwrap().contains("power_margin.swivel_sub")));
    // without --derived nothing changes: Table 11
    assert_eq!(
        score_json(&["--samples", "0"])["totals"],
        serde_json::json!([84.0, 90.0, 83.0])
    );
}

// ------------------------------------------------------------------ properties

mod properties {
    use super::*;
    use proptest::prelude::*;

    /// A random table: 2–5 concepts × 2–6 criteria, integer scores 0–10, weights 0.1–5.
    fn problem() -> impl Strategy<Value = (usize, usize, Vec<f64>, Vec<f64>)> {
        (2usize..=5, 2usize..=6).prop_flat_map(|(m, n)| {
            (
                Just(m),
                Just(n),
                proptest::collection::vec((0u8..=10).prop_map(f64::from), m * n),
                proptest::collection::vec(0.1f64..5.0, n),
            )
        })
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

        /// The weighted sum's leader region is an interval (the upper envelope of lines), so
        /// bracketing must find exactly the closed form's limits and successors.
        #[test]
        fn weighted_sum_closed_form_equals_bracketing((m, n, scores, raw) in problem()) {
            let sum: f64 = raw.iter().sum();
            let w: Vec<f64> = raw.iter().map(|x| x / sum).collect();
            let scorer = Scorer::new(Method::WeightedSum, &scores, n, m);
            let now = scorer.scores(&w);
            let order = scoring::ranking_order(&now);
            // skip a tie for first at the current weights (the leader is then a convention)
            prop_assume!((now[order[0]] - now[order[1]]).abs() > 1e-9);
            for k in 0..n {
                let exact = stability::closed_form(&scorer, &w, k);
                let refined = stability::bracketed(&scorer, &w, k);
                prop_assert!((exact.0 - refined.0).abs() < 1e-9, "k {k}: {exact:?} vs {refined:?}");
                prop_assert!((exact.1 - refined.1).abs() < 1e-9, "k {k}: {exact:?} vs {refined:?}");
                prop_assert!(exact.0 <= w[k] + 1e-12 && w[k] <= exact.1 + 1e-12);
                prop_assert_eq!((exact.2, exact.3), (refined.2, refined.3), "k {}", k);
            }
        }

        /// Monte-Carlo rank probabilities are a doubly stochastic matrix for every method.
        #[test]
        fn rank_probabilities_are_doubly_stochastic((m, n, scores, raw) in problem(), seed in 0u64..1000, method_index in 0usize..3) {
            let method = [Method::WeightedSum, Method::WeightedProduct, Method::Topsis][method_index];
            let sum: f64 = raw.iter().sum();
            let w: Vec<f64> = raw.iter().map(|x| x / sum).collect();
            let scorer = Scorer::new(method, &scores, n, m);
            let r = montecarlo::run(&scorer, &w, &MonteCarloSettings { samples: 3000, seed, distribution: WeightDistribution::UniformSimplex }, &no_progress).unwrap();
            for j in 0..m {
                prop_assert!((r.rank_probabilities[j].iter().sum::<f64>() - 1.0).abs() < 1e-12);
                prop_assert!((0..m).all(|k| r.rank_probabilities[j][k].is_finite()));
                prop_assert!((r.rank_probabilities.iter().map(|row| row[j]).sum::<f64>() - 1.0).abs() < 1e-12);
            }
            for c in r.central_weights.iter().flatten() {
                prop_assert!((c.iter().sum::<f64>() - 1.0).abs() < 1e-9);
            }
        }
    }
}
