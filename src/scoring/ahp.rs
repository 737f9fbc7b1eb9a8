//! Analytic hierarchy process (Saaty 1980, *The Analytic Hierarchy Process*): criterion weights
//! from a positive reciprocal matrix of pairwise comparisons aᵢⱼ (how much more important i is
//! than j, 1 … 9; aⱼᵢ = 1/aᵢⱼ).
//!
//! - Priorities: the principal right eigenvector w of A (A·w = λmax·w), normalised to sum 1,
//!   found by power iteration (the Perron vector of a positive matrix).
//! - Consistency index CI = (λmax − n)/(n − 1); consistency ratio CR = CI / RI(n) with
//!   Saaty's random index RI; CR above 0.1 means the comparisons contradict each other too
//!   much to trust the weights.

// Matrix code reads best with explicit indices.
#![allow(clippy::needless_range_loop)]

use serde::{Deserialize, Serialize};

/// Saaty's random consistency index RI(n) for n = 1 … 15 (Saaty 1980, extended in Saaty 1990,
/// *How to make a decision: the analytic hierarchy process*, EJOR 48, Table 2).
pub const RANDOM_INDEX: [f64; 15] = [
    0.0, 0.0, 0.58, 0.90, 1.12, 1.24, 1.32, 1.41, 1.45, 1.49, 1.51, 1.48, 1.56, 1.57, 1.59,
];

/// Saaty's limit on the consistency ratio.
pub const CONSISTENCY_LIMIT: f64 = 0.1;

/// Tolerance on aᵢⱼ·aⱼᵢ = 1 (users type 0.333 for 1/3).
pub const RECIPROCAL_TOLERANCE: f64 = 0.01;

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct AhpResult {
    /// priorities, summing to 1, in matrix order
    pub weights: Vec<f64>,
    pub lambda_max: f64,
    pub consistency_index: f64,
    pub random_index: f64,
    /// CI / RI; 0 for n ≤ 2 (always consistent)
    pub consistency_ratio: f64,
    /// the consistency ratio is above Saaty's limit [`CONSISTENCY_LIMIT`]: the comparisons
    /// contradict each other
    pub inconsistent: bool,
}

/// A pairwise comparison matrix that AHP cannot take.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum AhpError {
    #[error("the comparison matrix is empty")]
    Empty,
    #[error("{n} criteria: Saaty's random index is tabulated up to {} only", RANDOM_INDEX.len())]
    TooLarge { n: usize },
    #[error("row {row} has {entries} entries; the matrix must be square ({n}×{n})")]
    NotSquare {
        row: usize,
        entries: usize,
        n: usize,
    },
    #[error(
        "entry [{i}][{j}] = {value}: comparisons must be positive numbers (1 equal … 9 extreme)"
    )]
    NotPositive { i: usize, j: usize, value: f64 },
    #[error("diagonal entry [{i}][{i}] = {value}: a criterion compared with itself is 1")]
    Diagonal { i: usize, value: f64 },
    #[error("entries [{i}][{j}] = {a} and [{j}][{i}] = {b} are not reciprocal (their product should be 1)")]
    NotReciprocal { i: usize, j: usize, a: f64, b: f64 },
}

/// Priorities and consistency of a pairwise comparison matrix (rows of equal length n ≤ 15,
/// entries > 0, unit diagonal, reciprocal within 1 %).
pub fn priorities(matrix: &[Vec<f64>]) -> Result<AhpResult, AhpError> {
    let n = matrix.len();
    if n == 0 {
        return Err(AhpError::Empty);
    }
    if n > RANDOM_INDEX.len() {
        return Err(AhpError::TooLarge { n });
    }
    for (i, row) in matrix.iter().enumerate() {
        if row.len() != n {
            return Err(AhpError::NotSquare {
                row: i,
                entries: row.len(),
                n,
            });
        }
        for (j, &a) in row.iter().enumerate() {
            if !a.is_finite() || a <= 0.0 {
                return Err(AhpError::NotPositive { i, j, value: a });
            }
        }
        if (row[i] - 1.0).abs() > 1e-9 {
            return Err(AhpError::Diagonal { i, value: row[i] });
        }
    }
    for i in 0..n {
        for j in (i + 1)..n {
            if (matrix[i][j] * matrix[j][i] - 1.0).abs() > RECIPROCAL_TOLERANCE {
                return Err(AhpError::NotReciprocal {
                    i,
                    j,
                    a: matrix[i][j],
                    b: matrix[j][i],
                });
            }
        }
    }
    // power iteration from the row geometric means (already close to the eigenvector)
    let mut w: Vec<f64> = matrix
        .iter()
        .map(|row| row.iter().map(|a| a.ln()).sum::<f64>() / n as f64)
        .map(f64::exp)
        .collect();
    let s: f64 = w.iter().sum();
    w.iter_mut().for_each(|x| *x /= s);
    let mut next = vec![0.0; n];
    for _ in 0..10_000 {
        for i in 0..n {
            next[i] = (0..n).map(|j| matrix[i][j] * w[j]).sum();
        }
        let s: f64 = next.iter().sum();
        next.iter_mut().for_each(|x| *x /= s);
        let change = w
            .iter()
            .zip(&next)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        std::mem::swap(&mut w, &mut next);
        if change < 1e-15 {
            break;
        }
    }
    let lambda_max = (0..n)
        .map(|i| (0..n).map(|j| matrix[i][j] * w[j]).sum::<f64>() / w[i])
        .sum::<f64>()
        / n as f64;
    let (consistency_index, random_index, consistency_ratio) = if n <= 2 {
        (0.0, RANDOM_INDEX[n - 1], 0.0)
    } else {
        let ci = ((lambda_max - n as f64) / (n as f64 - 1.0)).max(0.0);
        (ci, RANDOM_INDEX[n - 1], ci / RANDOM_INDEX[n - 1])
    };
    let inconsistent = consistency_ratio > CONSISTENCY_LIMIT;
    Ok(AhpResult {
        weights: w,
        lambda_max,
        consistency_index,
        random_index,
        consistency_ratio,
        inconsistent,
    })
}
