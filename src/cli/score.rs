//! `stickslip score`: the trade-study table (thesis Tables 10–11), its ranking under a
//! chosen method, the weight-stability intervals and the Monte-Carlo rank probabilities.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::io::IsTerminal as _;
use std::path::PathBuf;
use std::sync::atomic::{AtomicU64, Ordering};

use clap::Args;
use serde::Serialize;

use super::output::Table;
use super::{to_json, CliError, StudyArgs};
use crate::input::InputError;
use crate::scoring::{
    self, Method, MonteCarloSettings, ScoreResult, ScoreSettings, ScoreSource, ScoreTable,
    WeightDistribution,
};

#[derive(Args, Debug)]
pub struct ScoreArgs {
    #[command(flatten)]
    pub study: StudyArgs,
    /// Set a criterion's relative weight (repeatable); names are case-insensitive and
    /// unambiguous prefixes work: --weight cost=3 --weight "gross weight=0.5".
    #[arg(long = "weight", value_name = "NAME=W")]
    pub weight: Vec<String>,
    /// Weights from a RON file: Weights(weights: {"Cost": 3}) or AHP pairwise comparisons,
    /// Weights(ahp: (criteria: ["Cost", "Safety"], matrix: [[1, 3], [0.3333, 1]])).
    #[arg(long, value_name = "FILE.ron")]
    pub weights: Option<PathBuf>,
    /// Aggregation method (default: the study's, else weighted-sum as in the thesis).
    #[arg(long, value_enum)]
    pub method: Option<Method>,
    /// Criteria file instead of the study's (default: the embedded thesis Tables 10–11).
    #[arg(long, value_name = "FILE.ron")]
    pub criteria: Option<PathBuf>,
    /// Monte-Carlo weight draws (0: none; default 100000).
    #[arg(long, value_name = "N")]
    pub samples: Option<u64>,
    /// Seed of the Monte-Carlo draws (default 1).
    #[arg(long, value_name = "S")]
    pub seed: Option<u64>,
    /// Draw the weights around the set ones, each × (1 ± SPREAD), instead of uniformly on
    /// the simplex. SPREAD is a fraction from 0 to 1.
    #[arg(long, value_name = "SPREAD")]
    pub spread: Option<f64>,
    /// Score the derived criteria (added connection time, gross weight, power supply in the
    /// default criteria) from the concept models of this study instead of the thesis's
    /// subjective scores; --input numbers take precedence.
    #[arg(long)]
    pub derived: bool,
    /// A concept-model number for derived criteria, e.g.
    /// --input added_seconds_per_connection.swivel_sub=15 (repeatable).
    #[arg(long = "input", value_name = "NAME=VALUE")]
    pub input: Vec<String>,
    /// Print the result as JSON.
    #[arg(long)]
    pub json: bool,
}

#[derive(Serialize)]
struct ScoreOutput<'a> {
    study: &'a str,
    criteria_file: &'a str,
    #[serde(flatten)]
    result: &'a ScoreResult,
}

fn parse_input_arg(arg: &str) -> Result<(String, f64), InputError> {
    let err = |m: String| InputError::Override {
        arg: arg.to_string(),
        message: m,
    };
    let (name, value) = arg.rsplit_once('=').ok_or_else(|| {
        err("expected NAME=VALUE, e.g. --input added_seconds_per_connection.swivel_sub=15".into())
    })?;
    let v: f64 = value
        .trim()
        .parse()
        .map_err(|_| err(format!("\"{}\" is not a number", value.trim())))?;
    if !v.is_finite() {
        return Err(err(format!("{v} is not a finite number")));
    }
    if !name.contains('.') {
        return Err(err(format!(
            "\"{}\": name the concept too, e.g. {}.swivel_sub",
            name.trim(),
            name.trim()
        )));
    }
    Ok((name.trim().to_string(), v))
}

/// The concept models' numbers for this study (mechanics core → concept models).
fn concept_model_inputs(study: &crate::input::Study) -> Result<BTreeMap<String, f64>, String> {
    let mech = crate::mechanics::analyse(study)?;
    let catalogs = crate::concepts::catalog::Catalogs::embedded().map_err(|e| e.to_string())?;
    let results = crate::concepts::evaluate(study, &mech, &catalogs).map_err(|e| e.to_string())?;
    Ok(scoring::concept_inputs(&results))
}

/// Load everything, score, and return the result with the criteria file's origin.
pub fn compute(args: &ScoreArgs) -> Result<(ScoreResult, String, String), CliError> {
    let study = args.study.load()?;
    let base_dir = args
        .study
        .study
        .as_deref()
        .and_then(|p| p.parent())
        .map(|p| p.to_path_buf());
    let settings = scoring::from_study(&study, base_dir.as_deref(), args.criteria.as_deref())?;
    let names = settings.criteria.criterion_names();
    let mut weights = settings.weights.clone();
    let mut ahp = None;
    if let Some(p) = &args.weights {
        ahp = scoring::apply_weights_file(&mut weights, &names, p)?;
    }
    let pairs = args
        .weight
        .iter()
        .map(|a| scoring::parse_weight_arg(a))
        .collect::<Result<Vec<_>, _>>()?;
    scoring::apply_named_weights(
        &mut weights,
        &names,
        pairs.iter().map(|(n, w)| (n.as_str(), *w)),
        "--weight",
    )?;
    if weights.iter().all(|w| *w == 0.0) {
        return Err(CliError::Study("all criterion weights are zero: give at least one criterion a weight above 0 (e.g. --weight cost=1)".into()));
    }
    // concept-model numbers, only computed when a derived criterion will use them
    let mut notes = Vec::new();
    let mut inputs = BTreeMap::new();
    let wants_models = args.derived
        || settings
            .criteria
            .criteria
            .iter()
            .any(|c| c.derived.as_ref().is_some_and(|d| d.enabled));
    if wants_models {
        match concept_model_inputs(&study) {
            Ok(found) => inputs = found,
            Err(e) => notes.push(format!("the concept models could not be evaluated ({e}); derived criteria without --input numbers keep their subjective scores")),
        }
    }
    for a in &args.input {
        let (k, v) = parse_input_arg(a)?;
        inputs.insert(k, v);
    }
    let table = ScoreTable::build(&settings.criteria, &inputs, args.derived, &mut notes)?;
    let samples = args.samples.unwrap_or(settings.samples);
    let seed = args.seed.unwrap_or(settings.seed);
    let spread = args.spread.or(settings.spread);
    if let Some(s) = spread {
        if !(0.0..=1.0).contains(&s) {
            return Err(CliError::Input(InputError::Override {
                arg: format!("--spread {s}"),
                message: "expected a fraction from 0 to 1".into(),
            }));
        }
    }
    let distribution = match spread {
        Some(spread) => WeightDistribution::AroundWeights { spread },
        None => WeightDistribution::UniformSimplex,
    };
    let method = args.method.unwrap_or(settings.method);
    let score_settings = ScoreSettings {
        method,
        weights,
        monte_carlo: (samples > 0).then_some(MonteCarloSettings {
            samples,
            seed,
            distribution,
        }),
    };

    // progress bar on a terminal for long runs only; silent when piped
    let bar = (samples >= 200_000 && std::io::stderr().is_terminal()).then(|| {
        let b = indicatif::ProgressBar::new(samples);
        if let Ok(style) = indicatif::ProgressStyle::with_template(
            "Monte-Carlo weights {bar:40} {pos}/{len} draws ({eta})",
        ) {
            b.set_style(style);
        }
        b
    });
    let furthest = AtomicU64::new(0);
    let progress = |done: u64| {
        if let Some(b) = &bar {
            let before = furthest.fetch_max(done, Ordering::Relaxed);
            if done > before {
                b.set_position(done);
            }
        }
    };
    let mut result = scoring::score(&table, &score_settings, &progress).map_err(CliError::Study)?;
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    if let Some(a) = &ahp {
        if let Some(w) = &a.result.warning {
            result.notes.push(w.clone());
        }
        if !a.not_compared.is_empty() {
            result.notes.push(format!(
                "AHP: criteria not in the comparison get weight 0: {}",
                a.not_compared.join(", ")
            ));
        }
    }
    result.ahp = ahp;
    result.notes.splice(0..0, notes);
    Ok((result, settings.criteria.origin.clone(), study.name.clone()))
}

pub fn run_score(args: &ScoreArgs) -> Result<(), CliError> {
    let (result, criteria_origin, study_name) = compute(args)?;
    if args.json {
        println!(
            "{}",
            to_json(&ScoreOutput {
                study: &study_name,
                criteria_file: &criteria_origin,
                result: &result
            })?
        );
    } else {
        print!("{}", render(&result, &study_name, &criteria_origin));
    }
    Ok(())
}

fn number(v: f64) -> String {
    if v == v.round() && v.abs() < 1e9 {
        format!("{v:.0}")
    } else {
        format!("{v:.2}")
    }
}

/// The human-readable report.
pub fn render(r: &ScoreResult, study: &str, criteria_origin: &str) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "{study} — trade-study scoring ({})", r.method.label());
    let _ = writeln!(out, "criteria: {criteria_origin}");
    let _ = writeln!(out, "scale 0 (catastrophic) … 5 (neutral) … 10 (optimal), thesis Figure 35; weights are relative and normalised to sum 1\n");

    let mut header = vec![
        "Criterion".to_string(),
        "Weight".to_string(),
        "Norm.".to_string(),
    ];
    header.extend(r.concepts.iter().cloned());
    let mut t = Table::new(header);
    let mut derived_lines = Vec::new();
    for c in &r.criteria {
        let mut row = vec![
            c.name.clone(),
            number(c.weight),
            format!("{:.3}", c.normalised_weight),
        ];
        for (j, s) in c.scores.iter().enumerate() {
            match &c.sources[j] {
                ScoreSource::Subjective => row.push(number(*s)),
                ScoreSource::Derived {
                    input,
                    value,
                    subjective_score,
                } => {
                    row.push(format!("{}*", number(*s)));
                    derived_lines.push(format!("  * {}, {}: {:.2} from {input} = {value} (thesis score {subjective_score})", c.name, r.concepts[j], s));
                }
            }
        }
        t.row(row);
    }
    let add = |t: &mut Table, label: &str, values: Vec<String>| {
        let mut row = vec![label.to_string(), String::new(), String::new()];
        row.extend(values);
        t.row(row);
    };
    add(
        &mut t,
        "Total score",
        r.totals.iter().map(|v| format!("{v:.1}")).collect(),
    );
    add(
        &mut t,
        "Average score",
        r.averages.iter().map(|v| format!("{v:.1}")).collect(),
    );
    let decimals = if r.method == Method::Topsis { 4 } else { 3 };
    add(
        &mut t,
        &format!("{} score", r.method.label()),
        r.scores.iter().map(|v| format!("{v:.decimals$}")).collect(),
    );
    add(
        &mut t,
        "Rank",
        r.ranks.iter().map(|v| v.to_string()).collect(),
    );
    out.push_str(&t.render());
    if !derived_lines.is_empty() {
        out.push_str("derived scores:\n");
        for l in derived_lines {
            out.push_str(&l);
            out.push('\n');
        }
    }
    let _ = writeln!(out, "(totals and averages are Σ n·wᵢ·sᵢⱼ and its mean with the weights normalised to mean 1: Table 11's plain sums for equal weights)");
    let _ = writeln!(
        out,
        "\nRecommendation: {} — ranking {}",
        r.recommendation,
        r.ranking.join(" > ")
    );
    let _ = writeln!(out, "normalisation: {}", r.normalisation);

    let _ = writeln!(
        out,
        "\nWeight stability: each criterion's weight moved alone, the others keeping their proportions ({}); {} stays first while the normalised weight is inside:",
        if r.method == Method::WeightedSum { "exact, closed form" } else { "bracketed on a 1/1000 grid and bisected" },
        r.recommendation
    );
    let mut t = Table::new([
        "Criterion",
        "now",
        "from",
        "to",
        "below that",
        "above that",
        "raw weight at limits",
    ]);
    for s in &r.stability {
        let raw = |v: Option<f64>| v.map(|x| format!("{x:.3}")).unwrap_or_else(|| "∞".into());
        t.row([
            s.criterion.clone(),
            format!("{:.3}", s.weight),
            format!("{:.4}", s.lower_weight),
            format!("{:.4}", s.upper_weight),
            s.winner_below.clone().unwrap_or_else(|| "—".into()),
            s.winner_above.clone().unwrap_or_else(|| "—".into()),
            format!("{} … {}", raw(s.lower_raw_weight), raw(s.upper_raw_weight)),
        ]);
    }
    out.push_str(&t.render());
    let _ = writeln!(out, "(raw weight at limits: the criterion's own weight at each end with every other raw weight unchanged)");

    if let Some(mc) = &r.monte_carlo {
        let dist = match mc.distribution {
            WeightDistribution::UniformSimplex => "uniform on the simplex".to_string(),
            WeightDistribution::AroundWeights { spread } => {
                format!("each set weight × (1 ± {spread})")
            }
        };
        let _ = writeln!(
            out,
            "\nMonte-Carlo weights (SMAA): {} draws, {dist}, seed {}, {}:",
            mc.samples,
            mc.seed,
            mc.method.label()
        );
        let mut header = vec!["Concept".to_string()];
        header.extend((1..=r.concepts.len()).map(|k| format!("P(rank {k})")));
        header.push("central weights of its wins (largest three)".into());
        let mut t = Table::new(header);
        for (j, c) in r.concepts.iter().enumerate() {
            let mut row = vec![c.clone()];
            row.extend(mc.rank_probabilities[j].iter().map(|p| format!("{p:.4}")));
            row.push(match &mc.central_weights[j] {
                None => "never first".into(),
                Some(w) => {
                    let mut idx: Vec<usize> = (0..w.len()).collect();
                    idx.sort_by(|&a, &b| w[b].total_cmp(&w[a]));
                    idx.iter()
                        .take(3)
                        .map(|&i| format!("{} {:.3}", r.criteria[i].name, w[i]))
                        .collect::<Vec<_>>()
                        .join(", ")
                }
            });
            t.row(row);
        }
        out.push_str(&t.render());
    }
    if let Some(a) = &r.ahp {
        let _ = writeln!(
            out,
            "\nAHP weights from pairwise comparisons: λmax {:.4}, CI {:.4}, RI {:.2}, consistency ratio {:.4} ({})",
            a.result.lambda_max,
            a.result.consistency_index,
            a.result.random_index,
            a.result.consistency_ratio,
            if a.result.warning.is_some() { "above 0.1: inconsistent" } else { "≤ 0.1: acceptable" }
        );
    }
    if !r.notes.is_empty() {
        out.push_str("\nNotes:\n");
        for n in &r.notes {
            let _ = writeln!(out, "- {n}");
        }
    }
    out
}
