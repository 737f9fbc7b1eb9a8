//! The bodies of the fuzz targets: each takes arbitrary bytes the way the product takes a
//! user's file and checks what its reader promises, beyond "no panic".
//!
//! One function per target, listed once in [`TARGETS`]. cargo-fuzz runs them under
//! libFuzzer (`fuzz/fuzz_targets/NAME.rs`, nightly only); the stable test suite runs every
//! seed of `fuzz/seeds/NAME/` and a few hundred mutations of each through the same functions
//! (`tests/it/fuzzing.rs`), so the targets' invariants are checked on every `cargo test`.
//!
//! A target returns what it made of the input ([`Outcome`]) or the invariant the input broke
//! ([`Violation`]): a violation is a defect of the reader, never the user's mistake. An input
//! that makes a reader panic is a defect too; the caller sees the panic.
//!
//! The invariants:
//!
//! * every reader: an error points at a line of the input (1 ≤ line ≤ lines + 1) and a
//!   column ≥ 1, and says what was expected;
//! * `load_study`: a study that loads (as a file, or the embedded study with the input as a
//!   `--set PATH=VALUE`) analyses without panicking, and an analysis gives a finite x_crit
//!   ≥ 0, a positive axial stiffness, a finite twist ≥ 0 and windows no longer than half the
//!   heave period; a refused study has at least one error;
//! * `scatter_csv`: cells with finite H_s, T_p > 0 and probabilities in [0, 1] that add up
//!   to one per month (or over the file), month weights that add up to one, and an all-year
//!   view and sea states that add up to one;
//! * `hindcast_csv`: rows in step order, each with its state and its month 1–12; its scatter
//!   diagram adds up to one per month with the months of its rows; a record with a flag per
//!   row;
//! * `rao_csv`: a table with periods > 0 strictly increasing and ratios ≥ 0, whose amplitude
//!   is its own value at each of its periods and finite and ≥ 0 at any period;
//! * `survey_csv`: at least two stations, the first at the surface, measured depths strictly
//!   increasing, finite directions with the inclination in [0, π], and a minimum-curvature
//!   trajectory that answers with finite directions at any depth.

use crate::domain::well::Trajectory;
use crate::input::site::{parse_hindcast, parse_rao, parse_scatter};
use crate::input::survey::parse_survey;
use crate::input::{self, InputError, Source};
use crate::metocean::rao::Rao;
use crate::metocean::scatter::ScatterDiagram;

/// What a target made of its input.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Outcome {
    /// not UTF-8: every reader takes text
    NotText,
    /// refused, with an error that points at the input
    Refused,
    /// read (and a study analysed)
    Accepted,
}

/// An invariant that an input broke.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{target}: {invariant}")]
pub struct Violation {
    /// the target's name
    pub target: &'static str,
    /// what does not hold, with the values
    pub invariant: String,
}

/// What a target returns.
pub type Checked = Result<Outcome, Violation>;

/// A fuzz target: its name (the cargo-fuzz binary and the folder of its seeds) and its body.
pub type Target = (&'static str, fn(&[u8]) -> Checked);

/// Every target, once.
pub const TARGETS: &[Target] = &[
    ("load_study", load_study),
    ("scatter_csv", scatter_csv),
    ("hindcast_csv", hindcast_csv),
    ("rao_csv", rao_csv),
    ("survey_csv", survey_csv),
];

/// `Err(Violation)` unless `holds`.
fn check(
    target: &'static str,
    holds: bool,
    invariant: impl FnOnce() -> String,
) -> Result<(), Violation> {
    if holds {
        Ok(())
    } else {
        Err(Violation {
            target,
            invariant: invariant(),
        })
    }
}

/// An error of a CSV reader at (`line`, `column`) with `expected` points into `text`.
fn points_into(
    target: &'static str,
    text: &str,
    line: usize,
    column: usize,
    expected: &str,
    shown: &str,
) -> Result<(), Violation> {
    let lines = text.split('\n').count();
    check(
        target,
        (1..=lines + 1).contains(&line) && column >= 1,
        || {
            format!(
                "the error is at line {line}, column {column} of a text of {lines} lines: {shown}"
            )
        },
    )?;
    check(
        target,
        !expected.trim().is_empty() && !shown.is_empty(),
        || format!("the error does not say what was expected: {shown:?}"),
    )
}

/// Whether `sum` is one to the rounding of `n` additions.
fn sums_to_one(sum: f64, n: usize) -> bool {
    (sum - 1.0).abs() <= 1e-12 * (n.max(1) as f64) + 1e-12
}

/// Arbitrary bytes as a study file, and as one `--set PATH=VALUE` on the embedded study.
pub fn load_study(data: &[u8]) -> Checked {
    const T: &str = "load_study";
    let Ok(text) = std::str::from_utf8(data) else {
        return Ok(Outcome::NotText);
    };
    let mut outcome = Outcome::Refused;
    match input::load_text(text, "fuzz", None, &[]) {
        Ok(loaded) => {
            outcome = Outcome::Accepted;
            analysed(&loaded.study)?;
        }
        Err(e) => refused(T, &e)?,
    }
    if let Some((path, value)) = text.split_once('=') {
        match input::load_study(Source::Default, &[format!("{path}={value}")]) {
            Ok(study) => {
                outcome = Outcome::Accepted;
                analysed(&study)?;
            }
            Err(e) => refused(T, &e)?,
        }
    }
    Ok(outcome)
}

/// A refused study names at least one error.
fn refused(target: &'static str, e: &InputError) -> Result<(), Violation> {
    match e {
        InputError::Diagnostics(d) => check(target, !d.errors.is_empty(), || {
            format!("refused without an error: {d:?}")
        }),
        InputError::Io { .. } => Ok(()),
    }
}

/// The mechanics of a study that loaded: an error is allowed, a nonsensical number is not.
fn analysed(study: &crate::domain::Study) -> Result<(), Violation> {
    const T: &str = "load_study";
    let Ok(m) = crate::mechanics::analyse(study) else {
        return Ok(());
    };
    check(
        T,
        m.critical_displacement_m.is_finite() && m.critical_displacement_m >= 0.0,
        || format!("x_crit = {} m", m.critical_displacement_m),
    )?;
    check(
        T,
        m.axial_stiffness_n_per_m.is_finite() && m.axial_stiffness_n_per_m > 0.0,
        || format!("axial stiffness {} N/m", m.axial_stiffness_n_per_m),
    )?;
    check(T, m.twist_rad.is_finite() && m.twist_rad >= 0.0, || {
        format!("twist {} rad", m.twist_rad)
    })?;
    // T1 lies within the half period across mean sea level; T2 spans a crest (or trough),
    // which with x_crit near the heave's amplitude reaches past the half period, but never
    // a whole period
    let period = m.heave_period_s;
    for (name, t, most) in [
        ("T1", m.windows_exact.t1.duration_s, period / 2.0),
        ("T2", m.windows_exact.t2.duration_s, period),
    ] {
        if let Some(t) = t {
            check(
                T,
                t.is_finite() && t >= 0.0 && t <= most * (1.0 + 1e-12),
                || {
                    format!(
                        "{name} = {t} s for a heave period of {} s",
                        m.heave_period_s
                    )
                },
            )?;
        }
    }
    Ok(())
}

/// The probabilities of `d` add up to one per month (or over the file), its month weights
/// to one, and its all-year view and sea states to one.
fn scatter_adds_up(target: &'static str, d: &ScatterDiagram) -> Result<(), Violation> {
    let cells = d.cells();
    check(target, !cells.is_empty(), || {
        "a diagram without cells".into()
    })?;
    for c in cells {
        check(
            target,
            c.hs_m.is_finite() && c.hs_m > 0.0 && c.tp_s.is_finite() && c.tp_s > 0.0,
            || format!("a cell at Hs {} m, Tp {} s", c.hs_m, c.tp_s),
        )?;
        check(
            target,
            c.probability.is_finite() && (0.0..=1.0 + 1e-12).contains(&c.probability),
            || format!("a cell's probability {c:?}"),
        )?;
    }
    if d.has_months() {
        let weights: f64 = d.month_weights().iter().map(|(_, w)| w).sum();
        check(
            target,
            sums_to_one(weights, d.month_weights().len()),
            || format!("month weights add up to {weights}: {:?}", d.month_weights()),
        )?;
        for &(month, _) in d.month_weights() {
            let mine: Vec<f64> = cells
                .iter()
                .filter(|c| c.month == Some(month))
                .map(|c| c.probability)
                .collect();
            let sum: f64 = mine.iter().sum();
            check(target, sums_to_one(sum, mine.len()), || {
                format!("month {month}'s probabilities add up to {sum}")
            })?;
        }
        check(target, cells.iter().all(|c| c.month.is_some()), || {
            "a cell without a month in a diagram with months".into()
        })?;
    } else {
        let sum: f64 = cells.iter().map(|c| c.probability).sum();
        check(target, sums_to_one(sum, cells.len()), || {
            format!("the probabilities add up to {sum}")
        })?;
    }
    let year: f64 = d.all_year().cells().iter().map(|c| c.probability).sum();
    check(target, sums_to_one(year, cells.len()), || {
        format!("the all-year view adds up to {year}")
    })?;
    let states: f64 = d.sea_states(|_, _| 1.0).iter().map(|s| s.probability).sum();
    check(target, sums_to_one(states, cells.len()), || {
        format!("the sea states add up to {states}")
    })
}

/// Arbitrary bytes as a scatter-diagram CSV.
pub fn scatter_csv(data: &[u8]) -> Checked {
    const T: &str = "scatter_csv";
    let Ok(text) = std::str::from_utf8(data) else {
        return Ok(Outcome::NotText);
    };
    match parse_scatter(text) {
        Ok(parsed) => {
            scatter_adds_up(T, &parsed.value)?;
            Ok(Outcome::Accepted)
        }
        Err(e) => {
            points_into(T, text, e.line, e.column, &e.expected, &e.to_string())?;
            Ok(Outcome::Refused)
        }
    }
}

/// Arbitrary bytes as a hindcast CSV.
pub fn hindcast_csv(data: &[u8]) -> Checked {
    const T: &str = "hindcast_csv";
    let Ok(text) = std::str::from_utf8(data) else {
        return Ok(Outcome::NotText);
    };
    let h = match parse_hindcast(text) {
        Ok(parsed) => parsed.value,
        Err(e) => {
            points_into(T, text, e.line, e.column, &e.expected, &e.to_string())?;
            return Ok(Outcome::Refused);
        }
    };
    check(T, h.step_s.is_finite() && h.step_s >= 1.0, || {
        format!("a step of {} s", h.step_s)
    })?;
    check(
        T,
        h.index.len() == h.state.len() && h.index.len() == h.month.len() && !h.index.is_empty(),
        || {
            format!(
                "{} rows, {} states, {} months",
                h.index.len(),
                h.state.len(),
                h.month.len()
            )
        },
    )?;
    check(T, h.index.windows(2).all(|w| w[0] < w[1]), || {
        format!("rows out of step order: {:?}", h.index)
    })?;
    check(
        T,
        h.state.iter().all(|&s| (s as usize) < h.states.len()),
        || format!("a row names a state it does not have: {:?}", h.state),
    )?;
    check(T, h.month.iter().all(|m| (1..=12).contains(m)), || {
        format!("a month outside 1–12: {:?}", h.month)
    })?;
    scatter_adds_up(T, &h.scatter)?;
    let mut rows: Vec<u8> = h.month.clone();
    rows.sort_unstable();
    rows.dedup();
    let months: Vec<u8> = h.scatter.month_weights().iter().map(|(m, _)| *m).collect();
    check(T, rows == months, || {
        format!("rows in months {rows:?}, the scatter diagram's months {months:?}")
    })?;
    let record = h.record(|hs, _| hs < 2.0);
    check(T, record.operable.len() == h.index.len(), || {
        format!(
            "a record of {} flags for {} rows",
            record.operable.len(),
            h.index.len()
        )
    })?;
    Ok(Outcome::Accepted)
}

/// Arbitrary bytes as a heave RAO CSV.
pub fn rao_csv(data: &[u8]) -> Checked {
    const T: &str = "rao_csv";
    let Ok(text) = std::str::from_utf8(data) else {
        return Ok(Outcome::NotText);
    };
    let rao = match parse_rao(text) {
        Ok(parsed) => parsed.value,
        Err(e) => {
            points_into(T, text, e.line, e.column, &e.expected, &e.to_string())?;
            return Ok(Outcome::Refused);
        }
    };
    if let Rao::Table(points) = &rao {
        check(T, !points.is_empty(), || "an empty table".into())?;
        check(
            T,
            points
                .iter()
                .all(|&(t, a)| t.is_finite() && t > 0.0 && a.is_finite() && a >= 0.0),
            || format!("a point outside periods > 0, ratios ≥ 0: {points:?}"),
        )?;
        check(T, points.windows(2).all(|w| w[0].0 < w[1].0), || {
            format!("periods not strictly increasing: {points:?}")
        })?;
        for &(t, a) in points {
            let at = rao.amplitude(t);
            check(T, (at - a).abs() <= 1e-12 * a.max(1.0), || {
                format!("the amplitude at the table's own {t} s is {at}, the table says {a}")
            })?;
        }
    }
    for period in [1e-3, 0.5, 1.0, 4.0, 8.0, 12.0, 20.0, 40.0, 1e6] {
        let a = rao.amplitude(period);
        check(T, a.is_finite() && a >= 0.0, || {
            format!("RAO {a} at {period} s")
        })?;
    }
    Ok(Outcome::Accepted)
}

/// Arbitrary bytes as a survey CSV.
pub fn survey_csv(data: &[u8]) -> Checked {
    const T: &str = "survey_csv";
    let Ok(text) = std::str::from_utf8(data) else {
        return Ok(Outcome::NotText);
    };
    let stations = match parse_survey(text) {
        Ok(s) => s,
        Err(e) => {
            points_into(T, text, e.line, e.column, &e.expected, &e.at("fuzz.csv"))?;
            return Ok(Outcome::Refused);
        }
    };
    check(T, stations.len() >= 2, || {
        format!("{} station(s)", stations.len())
    })?;
    check(T, stations[0].md == 0.0, || {
        format!("the first station at {} m, not the surface", stations[0].md)
    })?;
    check(T, stations.windows(2).all(|w| w[0].md < w[1].md), || {
        let md: Vec<f64> = stations.iter().map(|s| s.md).collect();
        format!("measured depths not strictly increasing: {md:?}")
    })?;
    for s in &stations {
        check(
            T,
            s.md.is_finite()
                && s.inclination.is_finite()
                && s.azimuth.is_finite()
                && (0.0..=std::f64::consts::PI + 1e-9).contains(&s.inclination),
            || format!("a station {s:?}"),
        )?;
    }
    let last = stations[stations.len() - 1].md;
    let t = Trajectory::survey(stations);
    for k in 0..=16 {
        let md = last * f64::from(k) / 16.0 * 1.25;
        let (inc, azi) = t.direction(md);
        check(
            T,
            inc.is_finite()
                && azi.is_finite()
                && (0.0..=std::f64::consts::PI + 1e-9).contains(&inc),
            || format!("direction ({inc}, {azi}) at {md} m"),
        )?;
    }
    Ok(Outcome::Accepted)
}
