//! Weather windows: how long an operation waits for enough consecutive operable steps.
//!
//! A record is a sequence of steps at a constant step length (hourly in a hindcast), each
//! with its position on the time axis (step number from the record's start) and whether the
//! sea allows the operation. A jump of more than one in the step numbers is a gap in the
//! data: no window spans it, and the wait from a start before the gap runs through it (time
//! passes whether or not it was recorded).
//!
//! For an operation needing a window of W consecutive operable steps, the wait from a start
//! step is the number of steps from it to the first step that begins W consecutive operable
//! steps (0 if one begins at the start step itself). The mean wait averages that over every
//! recorded step that has such a window later in the record; steps with no window after
//! them are counted apart, not averaged in. Missing steps (inside gaps) are not start steps:
//! the record says nothing about them.
//!
//! One backward scan, O(n) without allocating: going from the last step to the first, the
//! run of consecutive operable steps beginning at each step is one more than the run at the
//! next step (if that step is the very next one on the time axis and this one is operable),
//! and the nearest window start is this step if its run reaches W, otherwise the nearest
//! one found so far.

use serde::{Deserialize, Serialize};

/// An operable/not-operable record at a constant step.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
pub struct Record {
    /// step length [s]
    pub step_s: f64,
    /// step number of each recorded step from the record's start, strictly increasing
    pub index: Vec<u64>,
    /// whether each recorded step is operable
    pub operable: Vec<bool>,
}

/// Waiting-time statistics of a record for one window length.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq)]
pub struct Persistence {
    /// W, the window in steps
    pub window_steps: u64,
    /// W in hours
    pub window_h: f64,
    /// recorded steps with a window at or after them
    pub starts_with_window: usize,
    /// recorded steps with no window after them (the end of the record, or none at all)
    pub starts_without_window: usize,
    /// share of those starts that can begin at once [-] (wait 0)
    pub immediate_fraction: f64,
    /// mean wait over the starts with a window [h]; `None` when no start has one
    pub mean_wait_h: Option<f64>,
    /// longest wait over those starts [h]
    pub max_wait_h: Option<f64>,
}

/// Why a record cannot be scanned.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PersistenceError {
    #[error("the record has {index} step numbers but {operable} operable flags")]
    LengthMismatch { index: usize, operable: usize },
    #[error(
        "step numbers must increase strictly: step {position} has number {value} after {previous}"
    )]
    NotIncreasing {
        position: usize,
        value: u64,
        previous: u64,
    },
    #[error("the step length {0} s is not a finite number greater than zero")]
    BadStep(f64),
    #[error("the window must be at least one step")]
    ZeroWindow,
}

impl Record {
    /// A record without gaps: steps 0, 1, 2, … of `step_s` [s].
    pub fn contiguous(step_s: f64, operable: Vec<bool>) -> Record {
        Record {
            step_s,
            index: (0..operable.len() as u64).collect(),
            operable,
        }
    }

    /// The number of steps [-] a window of `hours` [h] needs: ⌈hours·3600/step_s⌉, at least 1
    /// (a window of 12 h on a 3-hourly record is 4 steps; 5 h on it is 2 steps, 6 h).
    pub fn window_steps(&self, hours: f64) -> u64 {
        let steps = (hours * 3600.0 / self.step_s - 1e-9).ceil();
        if steps.is_finite() && steps >= 1.0 {
            steps as u64
        } else {
            1
        }
    }
}

/// Mean wait for a window of `window_steps` W consecutive operable steps in `record`
/// (module docs). O(n).
///
/// # Examples
///
/// ```
/// use stickslip::metocean::persistence::{mean_wait, Record};
/// // hours 0–5: no, yes, yes, no, yes, yes; a 2-hour window starts at hours 1 and 4:
/// // waits from hours 0–4 are 1, 0, 2, 1, 0 (hour 5 has none after it): mean 4/5 = 0.8 h
/// let r = Record::contiguous(3600.0, vec![false, true, true, false, true, true]);
/// let p = mean_wait(&r, 2).unwrap();
/// assert!((p.mean_wait_h.unwrap() - 0.8).abs() < 1e-12);
/// assert_eq!(p.starts_without_window, 1);
/// ```
pub fn mean_wait(record: &Record, window_steps: u64) -> Result<Persistence, PersistenceError> {
    let Record {
        step_s,
        index,
        operable,
    } = record;
    if index.len() != operable.len() {
        return Err(PersistenceError::LengthMismatch {
            index: index.len(),
            operable: operable.len(),
        });
    }
    if !(step_s.is_finite() && *step_s > 0.0) {
        return Err(PersistenceError::BadStep(*step_s));
    }
    if window_steps == 0 {
        return Err(PersistenceError::ZeroWindow);
    }
    let mut run: u64 = 0;
    let mut next_start: Option<u64> = None;
    let mut next_index: Option<u64> = None;
    let (mut with, mut without, mut immediate) = (0usize, 0usize, 0usize);
    let mut total_wait: u128 = 0;
    let mut max_wait: u64 = 0;
    for k in (0..index.len()).rev() {
        let t = index[k];
        if let Some(n) = next_index {
            if n <= t {
                return Err(PersistenceError::NotIncreasing {
                    position: k + 1,
                    value: n,
                    previous: t,
                });
            }
        }
        run = if operable[k] {
            match next_index {
                Some(n) if n == t + 1 => run + 1,
                _ => 1,
            }
        } else {
            0
        };
        if run >= window_steps {
            next_start = Some(t);
        }
        match next_start {
            Some(s) => {
                let wait = s - t;
                with += 1;
                total_wait += u128::from(wait);
                max_wait = max_wait.max(wait);
                if wait == 0 {
                    immediate += 1;
                }
            }
            None => without += 1,
        }
        next_index = Some(t);
    }
    let hours_per_step = step_s / 3600.0;
    let (mean, max, frac) = if with > 0 {
        (
            Some(total_wait as f64 / with as f64 * hours_per_step),
            Some(max_wait as f64 * hours_per_step),
            immediate as f64 / with as f64,
        )
    } else {
        (None, None, 0.0)
    };
    Ok(Persistence {
        window_steps,
        window_h: window_steps as f64 * hours_per_step,
        starts_with_window: with,
        starts_without_window: without,
        immediate_fraction: frac,
        mean_wait_h: mean,
        max_wait_h: max,
    })
}

use crate::domain::sea::Hindcast;

impl Hindcast {
    /// The persistence record: each row operable when `operable(hs_m, tp_s)` says its cell
    /// is (asked once per distinct cell).
    pub fn record(&self, mut operable: impl FnMut(f64, f64) -> bool) -> Record {
        let flags: Vec<bool> = self.states.iter().map(|&(h, t)| operable(h, t)).collect();
        Record {
            step_s: self.step_s,
            index: self.index.clone(),
            operable: self
                .state
                .iter()
                .map(|&s| flags.get(s as usize).copied().unwrap_or(false))
                .collect(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const O: bool = true;
    const X: bool = false;

    #[test]
    fn hand_made_record() {
        // hour: 0 1 2 3 4 5 6 7 8 9
        // flag: X O O X O O O X O O
        // W = 3: the only run of 3 operable hours starts at hour 4 (hours 4, 5, 6).
        // Waits: hour 0 → 4, 1 → 3, 2 → 2, 3 → 1, 4 → 0; hours 5–9 have no window after them.
        // Mean (4 + 3 + 2 + 1 + 0)/5 = 2 h, max 4 h, 1 of 5 immediate.
        let r = Record::contiguous(3600.0, vec![X, O, O, X, O, O, O, X, O, O]);
        let p = mean_wait(&r, 3).unwrap();
        assert_eq!(p.mean_wait_h, Some(2.0));
        assert_eq!(p.max_wait_h, Some(4.0));
        assert_eq!((p.starts_with_window, p.starts_without_window), (5, 5));
        assert_eq!(p.immediate_fraction, 0.2);
        // W = 2: windows start at hours 1, 4, 5 and 8.
        // Waits: 0 → 1, 1 → 0, 2 → 2 (next at 4), 3 → 1, 4 → 0, 5 → 0, 6 → 2, 7 → 1, 8 → 0;
        // hour 9 has none. Mean (1+0+2+1+0+0+2+1+0)/9 = 7/9 h.
        let p = mean_wait(&r, 2).unwrap();
        assert!((p.mean_wait_h.unwrap() - 7.0 / 9.0).abs() < 1e-15);
        assert_eq!(p.starts_without_window, 1);
        // W = 1: every operable hour is a window; waits 1,0,0,1,0,0,0,1,0,0: mean 0.3 h
        let p = mean_wait(&r, 1).unwrap();
        assert!((p.mean_wait_h.unwrap() - 0.3).abs() < 1e-15);
        // W = 4: none anywhere
        let p = mean_wait(&r, 4).unwrap();
        assert_eq!(p.mean_wait_h, None);
        assert_eq!((p.starts_with_window, p.starts_without_window), (0, 10));
    }

    #[test]
    fn no_window_spans_a_gap() {
        // steps 0 1 2 | gap (3, 4 missing) | 5 6 7, all operable, 3-hourly.
        // W = 4: the runs 0–2 and 5–7 are 3 steps each, and 2 → 5 is not consecutive:
        // no window at all.
        let r = Record {
            step_s: 3.0 * 3600.0,
            index: vec![0, 1, 2, 5, 6, 7],
            operable: vec![O; 6],
        };
        let p = mean_wait(&r, 4).unwrap();
        assert_eq!(p.mean_wait_h, None);
        assert_eq!(p.starts_without_window, 6);
        // W = 3: windows start at 0 and 5; from 1 and 2 the next is 5, across the gap:
        // waits 0, 4, 3, 0 steps (7 and 6 have none) → mean 7/4 steps = 1.75·3 h = 5.25 h
        let p = mean_wait(&r, 3).unwrap();
        assert!((p.mean_wait_h.unwrap() - 5.25).abs() < 1e-12);
        assert_eq!(p.max_wait_h, Some(12.0));
        assert_eq!((p.starts_with_window, p.starts_without_window), (4, 2));
        // without the gap (steps 0–5 contiguous) the same flags make one run of 6
        let joined = Record::contiguous(3.0 * 3600.0, vec![O; 6]);
        assert_eq!(mean_wait(&joined, 4).unwrap().mean_wait_h, Some(0.0));
    }

    #[test]
    fn window_length_in_steps() {
        let hourly = Record::contiguous(3600.0, vec![]);
        assert_eq!(hourly.window_steps(6.0), 6);
        assert_eq!(hourly.window_steps(0.2), 1);
        let three = Record::contiguous(3.0 * 3600.0, vec![]);
        assert_eq!(three.window_steps(12.0), 4);
        assert_eq!(three.window_steps(5.0), 2);
        assert_eq!(three.window_steps(6.0), 2);
    }

    #[test]
    fn bad_records_are_refused() {
        let r = Record {
            step_s: 3600.0,
            index: vec![0, 2, 2],
            operable: vec![O, O, O],
        };
        assert!(matches!(
            mean_wait(&r, 1),
            Err(PersistenceError::NotIncreasing { position: 2, .. })
        ));
        let r = Record {
            step_s: 3600.0,
            index: vec![0],
            operable: vec![O, O],
        };
        assert!(matches!(
            mean_wait(&r, 1),
            Err(PersistenceError::LengthMismatch { .. })
        ));
        assert_eq!(
            mean_wait(&Record::contiguous(3600.0, vec![O]), 0),
            Err(PersistenceError::ZeroWindow)
        );
        assert_eq!(
            mean_wait(&Record::contiguous(0.0, vec![O]), 1),
            Err(PersistenceError::BadStep(0.0))
        );
        // empty: nothing to average
        let p = mean_wait(&Record::contiguous(3600.0, vec![]), 3).unwrap();
        assert_eq!((p.starts_with_window, p.mean_wait_h), (0, None));
    }

    #[test]
    fn thirty_years_hourly_by_hand() {
        // 263,000 hourly steps in a repeating 24-hour pattern: operable for hours 0–9 of each
        // day. With W = 6, windows start at hours 0–4 of each day. Waits within a day:
        // hours 0–4 → 0; hours 5–23 → 24 − h (to the next day's hour 0): Σ_{h=5}^{23} (24 − h)
        // = Σ_{k=1}^{19} k = 190; mean over a full day 190/24 h. The last partial day's
        // tail has no window after it and is counted apart.
        let n = 263_000usize;
        let flags: Vec<bool> = (0..n).map(|k| k % 24 < 10).collect();
        let r = Record::contiguous(3600.0, flags);
        let p = mean_wait(&r, 6).unwrap();
        // 263,000 = 10,958 days + 8 h: the last 8 hours (0–7 of an unfinished day) contain
        // windows at 0–2 only (a run from 3 would need hours 3–8), so hours 3–7 have none
        let days = (n / 24) as f64;
        let expected = (days * 190.0) / (days * 24.0 + 3.0);
        assert_eq!(p.starts_without_window, 5);
        assert!(
            (p.mean_wait_h.unwrap() - expected).abs() < 1e-9,
            "{p:?} vs {expected}"
        );
        // how long the scan takes is measured in `benches/operability.rs`
        // (`persistence_30_years_hourly`), not here
    }
}
