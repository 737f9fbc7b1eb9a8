//! Monte-Carlo weights: stochastic multicriteria acceptability analysis (SMAA-2, Lahdelma &
//! Salminen 2001). Weights are drawn N times, each draw ranks the concepts with the chosen
//! method, and the counts give
//!
//! - the rank acceptability bᵣⱼ: the share of draws in which concept j takes rank r, and
//! - the central weight vector of concept j: the mean of the weights under which it ranks first.
//!
//! Distributions: uniform on the simplex {w ≥ 0, Σw = 1} (wᵢ = Eᵢ / ΣE with Eᵢ ~ Exp(1),
//! drawn by the ziggurat method, i.e. Dirichlet(1, …, 1); Rubinstein & Kroese, *Simulation and the Monte Carlo
//! Method*, 2nd ed., section 2.8), or around the set weights: wᵢ = w⁰ᵢ·(1 + spread·(2Uᵢ − 1))
//! renormalised, spread in [0, 1].
//!
//! Reproducible: samples are cut into chunks of [`CHUNK`], chunk c draws from PCG-64 stream c
//! seeded from the seed, so the result depends on the seed and N only, not on the threads.

// Matrix code reads best with explicit indices.
#![allow(clippy::needless_range_loop)]

use std::sync::atomic::{AtomicU64, Ordering};

use rand_core::RngCore;
use rand_pcg::Pcg64;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use super::methods::{Method, Scorer};
use super::tied;

/// Samples per chunk (one RNG stream each).
pub const CHUNK: u64 = 4096;
/// Chunks run in parallel before their tallies are merged (bounds the memory for huge N).
const CHUNKS_PER_BATCH: u64 = 1024;

#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum WeightDistribution {
    /// uniform on the simplex: every weight vector summing to 1 is equally likely
    UniformSimplex,
    /// each set weight × (1 ± spread), uniform, then renormalised
    AroundWeights { spread: f64 },
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MonteCarloSettings {
    pub samples: u64,
    pub seed: u64,
    pub distribution: WeightDistribution,
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct MonteCarloResult {
    pub samples: u64,
    pub seed: u64,
    pub method: Method,
    pub distribution: WeightDistribution,
    /// `rank_probabilities[concept][rank]` (rank 0 = first); every row and column sums to 1
    pub rank_probabilities: Vec<Vec<f64>>,
    /// mean normalised weights of the draws in which the concept ranks first, in criteria
    /// order (None: it never ranks first)
    pub central_weights: Vec<Option<Vec<f64>>>,
    /// draws whose top two concepts tied (counted for the lower index)
    pub tied_samples: u64,
    pub notes: Vec<super::ScoringNote>,
}

struct Tally {
    /// [concept * m + rank]
    rank_counts: Vec<u64>,
    /// [concept * n + criterion]
    winning_weight_sums: Vec<f64>,
    ties: u64,
}

impl Tally {
    fn new(m: usize, n: usize) -> Tally {
        Tally {
            rank_counts: vec![0; m * m],
            winning_weight_sums: vec![0.0; m * n],
            ties: 0,
        }
    }
    fn merge(mut self, other: Tally) -> Tally {
        self.rank_counts
            .iter_mut()
            .zip(&other.rank_counts)
            .for_each(|(a, b)| *a += b);
        self.winning_weight_sums
            .iter_mut()
            .zip(&other.winning_weight_sums)
            .for_each(|(a, b)| *a += b);
        self.ties += other.ties;
        self
    }
}

/// SplitMix64 (Steele, Lea & Flood 2014): spreads a user seed over the PCG state.
fn splitmix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// Exponential(1) by the ziggurat method (Marsaglia & Tsang 2000, "The ziggurat method for
/// generating random variables", J. Stat. Softw. 5(8)): 256 layers of equal area V; about 99 %
/// of draws cost one random word, a table look-up and a multiply, the rest fall back to the
/// exact density. The layer index takes the low 8 bits, the position the top 53 bits.
struct Ziggurat {
    /// layer right edges, x[0] = V/f(R) (base strip incl. tail), x[1] = R, …, x[256] = 0
    x: [f64; 257],
    /// f(x[i]) = exp(−x[i])
    f: [f64; 257],
}

/// Right edge of the base layer and the common layer area for 256 layers (Marsaglia & Tsang).
const ZIGGURAT_R: f64 = 7.697_117_470_131_05;
const ZIGGURAT_V: f64 = 0.003_949_659_822_581_557;

impl Ziggurat {
    fn get() -> &'static Ziggurat {
        static TABLES: std::sync::OnceLock<Ziggurat> = std::sync::OnceLock::new();
        TABLES.get_or_init(|| {
            let mut x = [0.0; 257];
            x[0] = ZIGGURAT_V / (-ZIGGURAT_R).exp();
            x[1] = ZIGGURAT_R;
            for i in 1..256 {
                let y = (-x[i]).exp() + ZIGGURAT_V / x[i];
                x[i + 1] = if y < 1.0 { -y.ln() } else { 0.0 };
            }
            x[256] = 0.0;
            let mut f = [0.0; 257];
            for i in 0..257 {
                f[i] = (-x[i]).exp();
            }
            Ziggurat { x, f }
        })
    }

    #[inline]
    fn sample(&self, rng: &mut Pcg64) -> f64 {
        loop {
            let bits = rng.next_u64();
            let i = (bits & 0xff) as usize;
            let x = (bits >> 11) as f64 * (1.0 / (1u64 << 53) as f64) * self.x[i];
            if x < self.x[i + 1] {
                return x;
            }
            if i == 0 {
                // the tail beyond R: R + Exp(1) (memoryless)
                return ZIGGURAT_R - unit_open_closed(rng).ln();
            }
            if self.f[i + 1] + (self.f[i] - self.f[i + 1]) * unit_open_closed(rng) < (-x).exp() {
                return x;
            }
        }
    }
}

/// Uniform in (0, 1] from 53 random bits.
#[inline]
fn unit_open_closed(rng: &mut Pcg64) -> f64 {
    ((rng.next_u64() >> 11) + 1) as f64 * (1.0 / (1u64 << 53) as f64)
}

fn run_chunk(scorer: &Scorer, base: &[f64], settings: &MonteCarloSettings, chunk: u64) -> Tally {
    let n = scorer.criteria;
    let m = scorer.concepts;
    let state = ((splitmix64(settings.seed) as u128) << 64)
        | splitmix64(settings.seed ^ 0xD1B5_4A32_D192_ED03) as u128;
    let mut rng = Pcg64::new(state, chunk as u128);
    let start = chunk * CHUNK;
    let count = CHUNK.min(settings.samples - start);
    let mut tally = Tally::new(m, n);
    let mut w = vec![0.0; n];
    let mut scores = vec![0.0; m];
    let mut order: Vec<usize> = (0..m).collect();
    let ziggurat = Ziggurat::get();
    for _ in 0..count {
        let mut sum = 0.0;
        match settings.distribution {
            WeightDistribution::UniformSimplex => {
                for wi in w.iter_mut() {
                    *wi = ziggurat.sample(&mut rng);
                    sum += *wi;
                }
            }
            WeightDistribution::AroundWeights { spread } => {
                for (wi, b) in w.iter_mut().zip(base) {
                    *wi = b * (1.0 + spread * (2.0 * unit_open_closed(&mut rng) - 1.0));
                    sum += *wi;
                }
            }
        }
        if sum > 0.0 {
            let inv = 1.0 / sum;
            w.iter_mut().for_each(|x| *x *= inv);
        } else {
            w.copy_from_slice(base);
        }
        scorer.scores_into(&w, &mut scores);
        // insertion sort, best first, ties keep the lower index (stable)
        for (i, o) in order.iter_mut().enumerate() {
            *o = i;
        }
        for i in 1..m {
            let mut p = i;
            while p > 0
                && scores[order[p]] > scores[order[p - 1]]
                && !tied(scores[order[p]], scores[order[p - 1]])
            {
                order.swap(p, p - 1);
                p -= 1;
            }
        }
        for (rank, &j) in order.iter().enumerate() {
            tally.rank_counts[j * m + rank] += 1;
        }
        if m > 1 && tied(scores[order[0]], scores[order[1]]) {
            tally.ties += 1;
        }
        let winner = order[0];
        for (acc, wi) in tally.winning_weight_sums[winner * n..(winner + 1) * n]
            .iter_mut()
            .zip(&w)
        {
            *acc += wi;
        }
    }
    tally
}

/// The Monte-Carlo settings cannot be run.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum MonteCarloError {
    #[error("Monte-Carlo needs at least one sample")]
    NoSamples,
    #[error("spread {spread}: expected a fraction from 0 to 1")]
    Spread { spread: f64 },
}

/// Run the SMAA sampling. `base` are the set weights (normalised), used by
/// [`WeightDistribution::AroundWeights`]. `progress` is called with the samples done so far
/// (from worker threads). Errors for no samples or a spread outside [0, 1].
pub fn run(
    scorer: &Scorer,
    base: &[f64],
    settings: &MonteCarloSettings,
    progress: &(dyn Fn(u64) + Sync),
) -> Result<MonteCarloResult, MonteCarloError> {
    let n = scorer.criteria;
    let m = scorer.concepts;
    if settings.samples == 0 {
        return Err(MonteCarloError::NoSamples);
    }
    if let WeightDistribution::AroundWeights { spread } = settings.distribution {
        if !(0.0..=1.0).contains(&spread) {
            return Err(MonteCarloError::Spread { spread });
        }
    }
    let chunks = settings.samples.div_ceil(CHUNK);
    let done = AtomicU64::new(0);
    // chunk tallies are merged in chunk order, so the sums are bit-for-bit the same
    // whatever the thread count; batches of chunks bound the memory for huge N
    let mut tally = Tally::new(m, n);
    let mut batch_start = 0;
    while batch_start < chunks {
        let batch_end = (batch_start + CHUNKS_PER_BATCH).min(chunks);
        let tallies: Vec<Tally> = (batch_start..batch_end)
            .into_par_iter()
            .map(|c| {
                let t = run_chunk(scorer, base, settings, c);
                let count = CHUNK.min(settings.samples - c * CHUNK);
                progress(done.fetch_add(count, Ordering::Relaxed) + count);
                t
            })
            .collect();
        tally = tallies.into_iter().fold(tally, Tally::merge);
        batch_start = batch_end;
    }
    let total = settings.samples as f64;
    let rank_probabilities: Vec<Vec<f64>> = (0..m)
        .map(|j| {
            (0..m)
                .map(|r| tally.rank_counts[j * m + r] as f64 / total)
                .collect()
        })
        .collect();
    let central_weights: Vec<Option<Vec<f64>>> = (0..m)
        .map(|j| {
            let wins = tally.rank_counts[j * m];
            (wins > 0).then(|| {
                tally.winning_weight_sums[j * n..(j + 1) * n]
                    .iter()
                    .map(|s| s / wins as f64)
                    .collect()
            })
        })
        .collect();
    let mut notes = Vec::new();
    if tally.ties > 0 {
        notes.push(super::ScoringNote::MonteCarloTies {
            ties: tally.ties,
            samples: settings.samples,
        });
    }
    if let WeightDistribution::AroundWeights { spread } = settings.distribution {
        if spread == 0.0 {
            notes.push(super::ScoringNote::MonteCarloZeroSpread);
        }
    }
    Ok(MonteCarloResult {
        samples: settings.samples,
        seed: settings.seed,
        method: scorer.method,
        distribution: settings.distribution,
        rank_probabilities,
        central_weights,
        tied_samples: tally.ties,
        notes,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ziggurat_gives_exponential_one() {
        // Exp(1): mean 1, variance 1, P(X > x) = e^(−x); checked at 400,000 draws against
        // standard errors (mean ±0.0016, variance ±0.007, tails ±0.0008, 4σ).
        let z = Ziggurat::get();
        let mut rng = Pcg64::new(12345, 0);
        let n = 400_000;
        let draws: Vec<f64> = (0..n).map(|_| z.sample(&mut rng)).collect();
        let mean = draws.iter().sum::<f64>() / n as f64;
        let var = draws.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
        assert!((mean - 1.0).abs() < 0.0064, "{mean}");
        assert!((var - 1.0).abs() < 0.028, "{var}");
        for x in [0.05, 0.5, 1.0, 2.0, 4.0, 7.0, 8.0] {
            let p = draws.iter().filter(|d| **d > x).count() as f64 / n as f64;
            let expected = f64::exp(-x);
            let se = (expected * (1.0 - expected) / n as f64).sqrt();
            assert!(
                (p - expected).abs() < 4.0 * se + 1e-6,
                "P(X > {x}) = {p}, expected {expected}"
            );
        }
        assert!(draws.iter().all(|d| d.is_finite() && *d >= 0.0));
        // the table: 256 layers shrinking to 0, each of area V
        assert_eq!(z.x[256], 0.0);
        for i in 1..256 {
            let area = z.x[i] * (z.f[i + 1] - z.f[i]);
            assert!((area - ZIGGURAT_V).abs() < 1e-12, "layer {i}: {area}");
        }
    }
}
