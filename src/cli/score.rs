//! `stickslip score`: the trade-study table (thesis Tables 10–11), its ranking under a
//! chosen method, the weight-stability intervals and the Monte-Carlo rank probabilities.

use std::fmt::Write as _;
use std::io::IsTerminal as _;
use std::path::PathBuf;
use std::sync::atomic::{AtomicU64, Ordering};

use clap::Args;
use serde::Serialize;

use super::output::Table;
use super::{emit, emitln, to_json, CliError, StudyArgs};
use crate::input::scoring as scoring_input;
use crate::input::{InputError, Reads};
use crate::present::text;
use crate::scoring::{self, Method, ScoreResult, ScoreSource, ScoringExtras, WeightDistribution};

/// `--method`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum MethodArg {
    /// Σ wᵢ·sᵢⱼ of the raw scores (the thesis's total, divided by the weight sum)
    WeightedSum,
    /// Π sᵢⱼ^wᵢ: the weighted geometric mean of the raw scores
    WeightedProduct,
    /// TOPSIS (Hwang & Yoon 1981) with vector normalisation
    Topsis,
}

impl From<MethodArg> for Method {
    fn from(m: MethodArg) -> Self {
        match m {
            MethodArg::WeightedSum => Method::WeightedSum,
            MethodArg::WeightedProduct => Method::WeightedProduct,
            MethodArg::Topsis => Method::Topsis,
        }
    }
}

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
    pub method: Option<MethodArg>,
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
    #[arg(long, value_name = "SPREAD", allow_negative_numbers = true)]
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
    #[command(flatten)]
    pub catalogs: super::concepts::CatalogArgs,
    /// Print the result as JSON.
    #[arg(long)]
    pub json: bool,
}

#[derive(Serialize)]
struct ScoreOutput<'a> {
    study: &'a str,
    criteria_file: &'a str,
    /// how the method treats the scores, in words
    normalisation: &'a str,
    #[serde(flatten)]
    result: &'a ScoreResult,
}

fn parse_input_arg(arg: &str) -> Result<(String, f64), InputError> {
    let err = |m: String| InputError::argument(&format!("--input {arg}"), m);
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

/// The concept models' numbers for derived criteria ([`crate::results::model_numbers`]):
/// the concepts, their operability at the site (without the time-domain spot checks, which
/// do not change a share) and, when `pressures`, the bottom-hole pressure of each rotation
/// pattern.
pub fn model_numbers(
    study: &crate::domain::Study,
    pressures: bool,
) -> Result<std::collections::BTreeMap<String, f64>, String> {
    let mech = crate::mechanics::analyse(study).map_err(|e| e.to_string())?;
    let concepts = crate::concepts::evaluate(study, &mech).map_err(|e| e.to_string())?;
    let mut quick = study.clone();
    quick.operability.spot_check_connections = 0;
    let op = crate::results::operability::analyse(&quick, &mech, &concepts)
        .map_err(|e| e.to_string())?;
    // without the pressures the criteria that use them keep their subjective scores, with
    // a note
    let hydraulics = pressures
        .then(|| {
            crate::results::hydraulics::hydraulics(
                study,
                mech.windows.t1.min_rpm,
                &crate::concepts::pattern_groups(&concepts.patterns()),
            )
            .ok()
        })
        .flatten();
    Ok(crate::results::model_numbers(
        &concepts,
        &op,
        hydraulics.as_ref(),
    ))
}

/// Load everything, score, and return the result with the criteria file's origin.
pub fn compute(args: &ScoreArgs) -> Result<(ScoreResult, String, String), CliError> {
    // --criteria FILE is the study's scoring.criteria, read from where the user stands
    let mut study_args = args.catalogs.over(&args.study)?;
    if let Some(p) = &args.criteria {
        // the file's own errors first, named as the file the user gave to --criteria
        let (_, warnings) = scoring_input::criteria_from_text_warned(
            &crate::input::read_file(p)?,
            &p.display().to_string(),
        )?;
        super::print_warnings(&warnings);
        let absolute = std::env::current_dir()
            .map(|d| d.join(p))
            .unwrap_or_else(|_| p.clone());
        study_args.set.push(format!(
            "scoring.criteria=\"{}\"",
            absolute
                .display()
                .to_string()
                .replace('\\', "\\\\")
                .replace('"', "\\\"")
        ));
    }
    // the criteria file always; the site, the vessel and the catalogues only when a derived
    // criterion needs the concept models (the subjective scores need none of them)
    let criteria_only = Reads {
        criteria: true,
        ..Reads::WELL
    };
    let mut loaded = study_args.load_quietly(criteria_only)?;
    if scoring::needs_models(&loaded.study.scoring, args.derived) {
        loaded = study_args.load_quietly(Reads::ALL)?;
    }
    super::print_warnings(&loaded.warnings);
    let study = &loaded.study;
    let mut settings = study.scoring.clone();
    let names = settings.criteria.criterion_names();
    let mut ahp = None;
    if let Some(p) = &args.weights {
        let (from_file, warnings) =
            scoring_input::apply_weights_file_warned(&mut settings.weights, &names, p)?;
        super::print_warnings(&warnings);
        ahp = from_file;
    }
    let pairs = args
        .weight
        .iter()
        .map(|a| scoring_input::parse_weight_arg(a))
        .collect::<Result<Vec<_>, _>>()?;
    let warnings = scoring_input::apply_named_weights_warned(
        &mut settings.weights,
        &names,
        pairs.iter().map(|(n, w)| (n.as_str(), *w)),
        "--weight",
    )?;
    super::print_warnings(&warnings);
    if let Some(m) = args.method {
        settings.method = m.into();
    }
    if let Some(n) = args.samples {
        settings.samples = n;
    }
    if let Some(s) = args.seed {
        settings.seed = s;
    }
    if let Some(s) = args.spread {
        let c = crate::input::check::Checker::new("the command line", None);
        if let Some(r) = crate::input::envelope::lookup("scoring.spread") {
            c.in_range("--spread", s, &s.to_string(), r);
        }
        let (_, warnings) = c.finish(Some(())).map_err(InputError::from)?;
        super::print_warnings(&warnings);
        settings.spread = Some(s);
    }
    let mut extras = ScoringExtras {
        force_derived: args.derived,
        ahp,
        ..ScoringExtras::default()
    };
    for a in &args.input {
        let (k, v) = parse_input_arg(a)?;
        extras.inputs.insert(k, v);
    }
    // the concept models only when a derived criterion will use them
    let models = if scoring::needs_models(&settings, args.derived) {
        // the bottom-hole pressures (a connection per rotation pattern) only when a
        // criterion it applies uses one
        model_numbers(study, scoring::needs_pressures(&settings, args.derived))
    } else {
        Err("not needed".to_string())
    };
    let samples = settings.samples;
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
    let result = scoring::score_study(&settings, models, &extras, &progress)?;
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    Ok((result, settings.criteria.origin.clone(), study.name.clone()))
}

pub fn run_score(args: &ScoreArgs) -> Result<(), CliError> {
    let (result, criteria_origin, study_name) = compute(args)?;
    if args.json {
        // the notes as sentences for a person reading the JSON, the typed facts beside them
        let mut notes = vec!["weights are normalised to sum 1 before scoring".to_string()];
        notes.extend(result.notes.iter().map(text::scoring_note));
        let mut v = serde_json::to_value(ScoreOutput {
            study: &study_name,
            criteria_file: &criteria_origin,
            normalisation: text::method_normalisation(result.method),
            result: &result,
        })
        .map_err(|e| CliError::Internal(e.to_string()))?;
        if let Some(map) = v.as_object_mut() {
            if let Some(facts) = map.remove("notes") {
                map.insert("note_facts".into(), facts);
            }
            map.insert("notes".into(), serde_json::json!(notes));
        }
        emitln(&to_json(&v)?)
    } else {
        emit(&render(&result, &study_name, &criteria_origin))
    }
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
    let _ = writeln!(
        out,
        "{study} — trade-study scoring ({})",
        text::method_label(r.method)
    );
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
        &format!("{} score", text::method_label(r.method)),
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
    let _ = writeln!(
        out,
        "normalisation: {}",
        text::method_normalisation(r.method)
    );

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
            text::method_label(mc.method)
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
            if a.result.inconsistent { "above 0.1: inconsistent" } else { "≤ 0.1: acceptable" }
        );
    }
    {
        out.push_str("\nNotes:\n");
        let _ = writeln!(out, "- weights are normalised to sum 1 before scoring");
        for n in &r.notes {
            let _ = writeln!(out, "- {}", text::scoring_note(n));
        }
    }
    out
}
