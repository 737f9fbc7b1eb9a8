//! Speed targets of the operability analysis: the default 720-cell Kvitebjørn site for all
//! three concepts ≤ 20 ms (the spot check off: it is the simulator's cost, benchmarked
//! there), a 30-year hourly hindcast (about 263,000 hours) ≤ 1 s for the whole run,
//! reading and checking the file included, and the persistence scan of such a record alone
//! (one pass, linear in its length) ≤ 5 ms.

use std::fmt::Write as _;

use stickslip::input::{self, Source};

fn main() {
    divan::main();
}

/// The base case's mechanics and concepts, computed once.
fn base(
    sets: &[String],
) -> (
    stickslip::domain::Study,
    stickslip::mechanics::MechanicsResult,
    stickslip::concepts::ConceptResults,
) {
    let study = input::load_study(Source::Default, sets).unwrap();
    let mech = stickslip::mechanics::analyse(&study).unwrap();
    let concepts = stickslip::concepts::evaluate(&study, &mech).unwrap();
    (study, mech, concepts)
}

#[divan::bench]
fn kvitebjorn_three_concepts(bencher: divan::Bencher) {
    let (study, mech, concepts) = base(&["operability.spot_check_connections=0".into()]);
    bencher.bench(|| {
        stickslip::results::operability::analyse(divan::black_box(&study), &mech, &concepts)
            .unwrap()
    });
}

/// 30 years of hourly sea states from a deterministic generator (a slow random walk of Hs,
/// Tp tied to it), written as the CSV a hindcast is delivered in.
fn hindcast_csv(hours: usize) -> String {
    let mut s = String::with_capacity(hours * 34);
    s.push_str("time,hs_m,tp_s\n");
    let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut hs: f64 = 2.0;
    for h in 0..hours {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        let step = (state % 2001) as f64 / 1000.0 - 1.0;
        hs = (hs + 0.15 * step).clamp(0.3, 12.0);
        let tp = 4.0 + 2.2 * hs.sqrt() * 2.0;
        let t = h as i64 * 3600;
        let (days, secs) = (t / 86_400, t % 86_400);
        let (y, m, d) = civil(days);
        let _ = writeln!(
            s,
            "{y:04}-{m:02}-{d:02}T{:02}:00:00Z,{hs:.2},{tp:.1}",
            secs / 3600
        );
    }
    s
}

/// Days since 1970-01-01 → (year, month, day) (H. Hinnant's civil_from_days).
fn civil(z: i64) -> (i64, u32, u32) {
    let z = z + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let y = yoe + era * 400;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = (doy - (153 * mp + 2) / 5 + 1) as u32;
    let m = if mp < 10 { mp + 3 } else { mp - 9 } as u32;
    (if m <= 2 { y + 1 } else { y }, m, d)
}

#[divan::bench(sample_count = 10)]
fn hindcast_30_years_read_and_analysed(bencher: divan::Bencher) {
    let dir = std::env::temp_dir().join(format!("stickslip-bench-hindcast-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("h.csv");
    std::fs::write(&file, hindcast_csv(30 * 8766)).unwrap();
    let sets = vec![
        format!("operability.hindcast=\"{}\"", file.display()),
        "operability.spot_check_connections=0".to_string(),
    ];
    let (_, mech, concepts) = base(&["operability.spot_check_connections=0".into()]);
    bencher.bench(|| {
        let study = input::load_study(Source::Default, divan::black_box(&sets)).unwrap();
        stickslip::results::operability::analyse(&study, &mech, &concepts).unwrap()
    });
    let _ = std::fs::remove_dir_all(&dir);
}

/// The weather-window scan alone: 263,000 hourly steps (30 years), operable for hours 0–9 of
/// each day, a 6 h window (the record of `persistence.rs`'s hand-checked test).
#[divan::bench]
fn persistence_30_years_hourly(bencher: divan::Bencher) {
    use stickslip::metocean::persistence::{mean_wait, Record};
    let flags: Vec<bool> = (0..263_000usize).map(|k| k % 24 < 10).collect();
    let record = Record::contiguous(3600.0, flags);
    bencher.bench(|| mean_wait(divan::black_box(&record), 6).unwrap());
}
