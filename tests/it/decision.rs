//! The decision: one verdict per study, every claim it makes checked against the rest of
//! `study.json` for several studies (the default, the thesis's base case, one where no
//! concept passes, one with the user's own lost time per event, the ERD well), and its
//! money by hand.

use std::path::Path;
use std::sync::OnceLock;

use stickslip::input::{self, Source};
use stickslip::present::decision;
use stickslip::results::assessment::{NotWorthReason, Remedy, Verdict};
use stickslip::results::{self, StudyResult};

const RIG_RATE_PER_H: f64 = 500_000.0 / 24.0;
const FT: f64 = 0.3048;

fn file(name: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("concepts")
        .join(name)
}

fn run(source: Source<'_>, sets: &[&str]) -> StudyResult {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    let loaded = match input::load(source, &sets) {
        Ok(l) => l,
        Err(e) => panic!("{sets:?}: {e}"),
    };
    match results::run(&loaded, &mut |_| {}) {
        Ok(r) => r,
        Err(e) => panic!("{sets:?}: {e}"),
    }
}

/// The default study (`concepts/default.ron`).
fn default_study() -> &'static StudyResult {
    static R: OnceLock<StudyResult> = OnceLock::new();
    R.get_or_init(|| run(Source::File(&file("default.ron")), &[]))
}

/// The thesis's base case.
fn thesis() -> &'static StudyResult {
    static R: OnceLock<StudyResult> = OnceLock::new();
    R.get_or_init(|| run(Source::Thesis, &[]))
}

/// The default study with every concept held short of what it needs: an RKB of 10 kft·lbf,
/// a PDM tool of one motor, a swivel sub that stops for the whole T/4 and whose lock is
/// rated for 1 kft·lbf, far below the string's surface torque (the simulator, not eq. 5.30's
/// time budget, judges the stop, so the lock's rating is what holds it short).
fn none_feasible() -> &'static StudyResult {
    static R: OnceLock<StudyResult> = OnceLock::new();
    R.get_or_init(|| {
        run(
            Source::File(&file("default.ron")),
            &[
                "concepts.rotating_irn.rkb_max_torque=10000 ft*lbf",
                "concepts.pdm_tool.max_motors=1",
                "concepts.swivel_sub.activation_stop=3 s",
                "concepts.swivel_sub.locked_torque_rating=1000 ft*lbf",
            ],
        )
    })
}

/// The default study with the user's own lost time per event (30 min) and an RKB rated for
/// make-up plus string torque (80 kft·lbf), so that a concept can pass and the net decides.
fn with_lost_time() -> &'static StudyResult {
    static R: OnceLock<StudyResult> = OnceLock::new();
    R.get_or_init(|| {
        run(
            Source::File(&file("default.ron")),
            &[
                "concepts.connection.lost_time_per_event=30 min",
                "concepts.rotating_irn.rkb_max_torque=80000 ft*lbf",
            ],
        )
    })
}

/// The thesis's ERD well (section 7.1.1).
fn erd() -> &'static StudyResult {
    static R: OnceLock<StudyResult> = OnceLock::new();
    R.get_or_init(|| run(Source::File(&file("erd-8km.ron")), &[]))
}

/// Every claim the decision makes, against the rest of the result.
fn walk(name: &str, r: &StudyResult) {
    let a = &r.assessment;
    let d = &a.decision;
    let v = &d.verdict;
    // the JSON contract: verdict.kind and .concept, checks_at_recommended_speed [{name, pass}]
    let json = serde_json::to_value(d).unwrap();
    let kind = json["verdict"]["kind"].as_str().unwrap();
    assert!(
        [
            "pilot",
            "pilot_if_lost_time_exceeds",
            "measure_first",
            "no_concept_feasible",
            "not_worth_it"
        ]
        .contains(&kind),
        "{name}: {kind}"
    );
    assert_eq!(json["verdict"]["concept"].as_str(), v.concept(), "{name}");
    for k in json["checks_at_recommended_speed"].as_array().unwrap() {
        assert!(
            k["name"].is_string() && k["pass"].is_boolean(),
            "{name}: {k}"
        );
    }
    // the feasible list is the basis's: its concepts pass every check there, and on the
    // envelope's basis fall short at no bit depth
    let feasible: Vec<&str> = a
        .basis
        .concepts
        .iter()
        .filter(|c| c.checks.iter().all(|k| k.pass) && c.short_at_md_m.is_empty())
        .map(|c| c.name.as_str())
        .collect();
    for c in &a.basis.concepts {
        assert_eq!(
            c.feasible,
            feasible.contains(&c.name.as_str()),
            "{name}: {}",
            c.name
        );
    }
    assert_eq!(
        d.feasible.iter().map(String::as_str).collect::<Vec<_>>(),
        feasible,
        "{name}"
    );
    // "the only concept that passes every check" only when it is
    assert_eq!(
        d.only_feasible,
        v.concept().is_some_and(|c| feasible == [c]),
        "{name}"
    );
    let said = decision::sentences(d, stickslip::present::UnitSystem::Oilfield).join(" ");
    // said only where true (a verdict that recommends nothing need not say it)
    if said.contains("the only concept that passes every check") {
        assert!(d.only_feasible, "{name}: {said}");
    }
    if d.only_feasible && d.recommended_rpm.is_some() {
        assert!(
            said.contains("the only concept that passes every check"),
            "{name}: {said}"
        );
    }
    // a concept that is recommended, or recommended on a condition, passes every check at
    // the speed it is recommended for, and that speed is within what it delivers
    match v {
        Verdict::Pilot { concept, .. }
        | Verdict::PilotIfLostTimeExceeds { concept, .. }
        | Verdict::MeasureFirst { concept, .. } => {
            assert!(feasible.contains(&concept.as_str()), "{name}: {concept}");
            assert!(!d.checks_at_recommended_speed.is_empty(), "{name}");
            assert!(
                d.checks_at_recommended_speed.iter().all(|k| k.pass),
                "{name}"
            );
            let basis = a.basis.concept(concept).unwrap();
            assert_eq!(d.checks_at_recommended_speed, basis.checks, "{name}");
            if let Some(rpm) = d.recommended_rpm {
                assert!(rpm <= basis.deliverable_rpm + 1e-9, "{name}: {rpm}");
            }
            assert!(said.contains(concept.as_str()), "{name}: {said}");
        }
        Verdict::NoConceptFeasible => {
            assert!(feasible.is_empty(), "{name}: {feasible:?}");
            assert!(d.checks_at_recommended_speed.is_empty(), "{name}");
        }
        Verdict::NotWorthIt { .. } => {}
    }
    // no sentence names a concept other than the verdict's
    for c in &r.concepts.concepts {
        if Some(c.name.as_str()) != v.concept() {
            assert!(!said.contains(&c.name), "{name}: {} in {said}", c.name);
        }
    }
    // the money the verdict quotes is the named concept's, and it sits where the verdict
    // says on the scale of lost time per event
    let cost = v
        .concept()
        .and_then(|n| a.cost_benefit.iter().find(|c| c.name == n));
    assert_eq!(
        d.break_even_lost_time_h,
        cost.and_then(|c| c.break_even_lost_time_h),
        "{name}"
    );
    assert_eq!(
        d.net_usd_per_well,
        cost.and_then(|c| c.net_usd_per_well),
        "{name}"
    );
    let scale = d.lost_time_scale;
    match v {
        Verdict::PilotIfLostTimeExceeds { lost_time_h, .. } => {
            assert!(*lost_time_h <= scale.noticed_h, "{name}");
            assert_eq!(Some(*lost_time_h), d.break_even_lost_time_h, "{name}");
        }
        Verdict::MeasureFirst { lost_time_h, .. } => {
            assert!(
                *lost_time_h > scale.noticed_h && *lost_time_h <= scale.plausible_max_h,
                "{name}"
            );
            let m = d.measurement.as_ref().unwrap();
            assert_eq!(m.flips_at_lost_time_h, *lost_time_h, "{name}");
        }
        Verdict::Pilot {
            net_usd_per_well, ..
        } => {
            assert!(*net_usd_per_well > 0.0, "{name}");
            assert!(d.lost_time_per_event_h.is_some(), "{name}");
        }
        Verdict::NotWorthIt {
            reason: NotWorthReason::BreakEvenAbovePlausible { break_even_h, .. },
            ..
        } => assert!(*break_even_h > scale.plausible_max_h, "{name}"),
        Verdict::NotWorthIt {
            reason: NotWorthReason::CostsMoreThanItSaves { net_usd_per_well },
            ..
        } => assert!(*net_usd_per_well <= 0.0, "{name}"),
        _ => {}
    }
    // without the user's lost time per event (and no hindcast) there is no net anywhere
    if d.lost_time_per_event_h.is_none() && r.operability.no_rotation_mean_wait_h.is_none() {
        for c in &a.cost_benefit {
            assert_eq!(c.net_usd_per_well, None, "{name}: {}", c.name);
            assert_eq!(c.benefit_per_well_usd, None, "{name}: {}", c.name);
        }
        assert_eq!(a.baseline.lost_usd_per_trip, None, "{name}");
    }
    // no impossible suggestion: no stop shorter than nothing, no speed above the rating
    let top = r
        .concepts
        .concepts
        .iter()
        .map(|c| c.capacity.speed_rpm)
        .fold(0.0, f64::max);
    for f in &d.fixes {
        for m in &f.remedies {
            match m {
                Remedy::ShorterStop { max_stop_s } => assert!(*max_stop_s > 0.0, "{name}"),
                Remedy::FasterRestore { restore_rpm } => {
                    assert!(*restore_rpm > 0.0 && *restore_rpm <= top + 1e-9, "{name}")
                }
                Remedy::MoreCapacity { factor } => assert!(*factor > 1.0, "{name}"),
                Remedy::NoneWithinRatings => {}
            }
        }
    }
}

/// The report's executive summary as text.
fn summary_text(r: &StudyResult) -> String {
    use stickslip::report::{self, Format};
    let rendered =
        report::render(r, &[Format::Html], stickslip::present::UnitSystem::Oilfield).unwrap();
    let (_, bytes) = rendered
        .files
        .iter()
        .find(|(p, _)| p == Path::new("report.html"))
        .unwrap();
    let html = String::from_utf8(bytes.clone()).unwrap();
    let start = html
        .find("id=\"executive-summary\"")
        .expect("an executive summary");
    let end = start + html[start..].find("</section>").unwrap();
    let mut out = String::new();
    let mut in_tag = false;
    for c in html[start..end].chars() {
        match c {
            '<' => {
                in_tag = true;
                out.push(' ');
            }
            '>' => in_tag = false,
            _ if !in_tag => out.push(c),
            _ => {}
        }
    }
    out.split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
        .replace("&#39;", "'")
        .replace("&quot;", "\"")
        .replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&amp;", "&")
}

/// The executive summary's claims against the decision: its headline, the claim of being
/// the only feasible concept only where it holds, no pilot of another concept, no
/// impossible remedy.
fn walk_summary(name: &str, r: &StudyResult) {
    let d = &r.assessment.decision;
    let text = summary_text(r);
    let headline = decision::headline(d);
    assert!(text.contains(&headline), "{name}: {headline} not in {text}");
    if text.contains("the only concept that passes every check") {
        assert!(d.only_feasible, "{name}: {text}");
    }
    for c in &r.concepts.concepts {
        if Some(c.name.as_str()) != d.verdict.concept() {
            for claim in [
                format!("pilot the {}", c.name),
                format!("the {} is worth a pilot", c.name),
                format!("{} is the concept the decision names", c.name),
            ] {
                assert!(!text.contains(&claim), "{name}: {claim} in {text}");
            }
        }
    }
    // a concept the verdict does not recommend is not called the recommended one
    if matches!(
        d.verdict,
        Verdict::NotWorthIt { .. } | Verdict::NoConceptFeasible
    ) {
        assert!(
            !text.contains("is the concept the decision names"),
            "{name}: {text}"
        );
        assert!(!text.contains("recommended concept"), "{name}: {text}");
    }
    assert!(!text.contains("shorter than 0 s"), "{name}: {text}");
    assert!(!text.contains("shorter than -"), "{name}: {text}");
}

#[test]
fn the_default_study_decides_once() {
    let r = default_study();
    walk("default", r);
    walk_summary("default", r);
    // 18,000 ft in 93 ft stands: 193.5 → 194 connections per trip
    for c in &r.concepts.concepts {
        assert_eq!(c.connections_per_trip, 194, "{}", c.name);
    }
    assert_eq!(r.assessment.decision.lost_time_per_event_h, None);
}

#[test]
fn the_thesis_base_case_decides_once() {
    let r = thesis();
    walk("thesis", r);
    walk_summary("thesis", r);
    // chapter 8: 18,000 ft in 30 ft "stands" is 600 connections
    for c in &r.concepts.concepts {
        assert_eq!(c.connections_per_trip, 600, "{}", c.name);
    }
}

#[test]
fn a_study_where_no_concept_passes() {
    let r = none_feasible();
    walk("none feasible", r);
    walk_summary("none feasible", r);
    assert_eq!(r.assessment.decision.verdict, Verdict::NoConceptFeasible);
    let said = decision::headline(&r.assessment.decision);
    assert!(said.contains("no concept passes every check"), "{said}");
}

#[test]
fn a_study_with_the_users_lost_time() {
    let r = with_lost_time();
    walk("lost time", r);
    walk_summary("lost time", r);
    let d = &r.assessment.decision;
    assert_eq!(d.lost_time_per_event_h, Some(0.5));
    assert!(matches!(
        d.verdict,
        Verdict::Pilot { .. }
            | Verdict::NotWorthIt {
                reason: NotWorthReason::CostsMoreThanItSaves { .. },
                ..
            }
            | Verdict::NoConceptFeasible
            | Verdict::NotWorthIt {
                reason: NotWorthReason::AvoidsNoEvents,
                ..
            }
    ));
    // net = events avoided × 0.5 h × rig rate − cost per well, by hand, for every concept
    for c in &r.assessment.cost_benefit {
        let benefit = c.events_avoided_per_well * 0.5 * RIG_RATE_PER_H;
        let net = c.net_usd_per_well.unwrap();
        assert!(
            (net - (benefit - c.cost_usd_per_well)).abs() < 1e-6 * c.cost_usd_per_well,
            "{}",
            c.name
        );
    }
}

#[test]
fn the_erd_well_decides_once() {
    walk("ERD", erd());
    walk_summary("ERD", erd());
}

#[test]
fn money_by_hand() {
    let r = default_study();
    let interval = r.concepts.interval.length_m;
    let stand = 93.0 * FT;
    let trips = 6.0; // operability.trips_per_well, its default
    for c in &r.assessment.cost_benefit {
        let concept = r.concepts.concept(&c.name).unwrap();
        let n = (interval / stand).ceil();
        assert_eq!(concept.connections_with_tool as f64, n, "{}", c.name);
        let (capex, development, p, recovery_h) = match c.name.as_str() {
            // one sub per stand of the slip interval at 8,000 USD; 1 MUSD to develop; 0.1 %
            // per sub and trip; 6 h to recover
            "Swivel sub" => (n * 8_000.0, 1.0e6, 1e-3, 6.0),
            // the tool 0.5 MUSD, 5 MUSD to develop; 0.1 % per connection; 4 h to recover
            "PDM tool" => (5.0e5, 5.0e6, 1e-3, 4.0),
            // the RKB and tong 3 MUSD, 5 MUSD to develop; 0.1 % per connection; 1 h
            "Rotating IRN" => (3.0e6, 5.0e6, 1e-3, 1.0),
            other => panic!("{other}"),
        };
        assert!(
            (c.capex_usd - capex).abs() < 1e-6,
            "{}: {}",
            c.name,
            c.capex_usd
        );
        assert_eq!(c.development_usd, development, "{}", c.name);
        // amortised over the default 10 wells
        assert!((c.capital_usd_per_well - (capex + development) / 10.0).abs() < 1e-6);
        // expected failures per trip × recovery × rig rate
        let failure = n * p * recovery_h * RIG_RATE_PER_H;
        assert!(
            (c.failure_cost_usd_per_trip - failure).abs() < 1e-6 * failure,
            "{}: {} vs {failure}",
            c.name,
            c.failure_cost_usd_per_trip
        );
        // connection time: seconds per connection × connections at the rig rate
        let added = concept.added_seconds_per_connection * n / 3600.0 * RIG_RATE_PER_H
            + concept.installation_hours_per_trip * RIG_RATE_PER_H;
        assert!((c.added_cost_per_trip_usd - added).abs() < 1e-6 * added.max(1.0));
        let per_well = (added + failure) * trips + (capex + development) / 10.0;
        assert!((c.cost_usd_per_well - per_well).abs() < 1e-6 * per_well);
        // the break-even: cost per well over the events it avoids per well at the rig rate
        match c.break_even_lost_time_h {
            Some(x) => {
                let events = c.events_avoided_per_trip * trips;
                assert!((x - per_well / (events * RIG_RATE_PER_H)).abs() < 1e-9 * x);
            }
            None => assert_eq!(c.events_avoided_per_well, 0.0, "{}", c.name),
        }
    }
}

#[test]
fn amortisation_follows_the_wells() {
    // 4 wells instead of 10: the capital per well is (capex + development) / 4
    let loaded = input::load(
        Source::File(&file("default.ron")),
        &["concepts.economics.wells=4".into()],
    )
    .unwrap();
    let mech = stickslip::mechanics::analyse(&loaded.study).unwrap();
    let concepts = stickslip::concepts::evaluate(&loaded.study, &mech).unwrap();
    let swivel = concepts.concept("Swivel sub").unwrap();
    let subs = (concepts.interval.length_m / (93.0 * FT)).ceil();
    assert_eq!(swivel.capex_usd, subs * 8_000.0);
    let e = results::assessment::economics(&loaded.study, 6.0);
    assert_eq!(e.wells, 4.0);
    assert_eq!(e.lost_time_per_event_s, None);
}

#[test]
fn money_reads_as_a_decision_backs_it() {
    assert_eq!(decision::money(3_928_000.0), "3.9 MUSD");
    assert_eq!(decision::money(602_000.0), "0.60 MUSD");
    assert_eq!(decision::lost_time(0.0777), "5 min");
}

#[test]
fn rotation_frees_the_bha_to_follow_the_heave() {
    // The thesis's string with a 1.5 m heave (amplitude 0.75 m, 12 s): below x_crit
    // (eq. 5.17) the BHA stands still without rotation; turning the string at 240 rpm lowers
    // the axial friction (the velocity split) so that the BHA follows the heave — the harm
    // rotation itself causes. The rig's peak speed is 0.75 × 2π / 12 = 0.393 m/s; the
    // string's elastic response carries the BHA to about 0.48 m/s.
    use stickslip::simulation::{self, Rotation, RunSpec, Sea};
    let loaded = input::load(Source::Thesis, &["heave.height=\"1.5 m\"".into()]).unwrap();
    let study = &loaded.study;
    let m = stickslip::mechanics::analyse(study).unwrap();
    assert!(
        m.critical_displacement_m > 0.75,
        "{}",
        m.critical_displacement_m
    );
    let run = |rotation| {
        simulation::simulate(
            study,
            &study.simulation,
            &RunSpec::new(60.0, rotation, Sea::Regular(study.heave)),
        )
        .unwrap()
    };
    let still = run(Rotation::None);
    assert_eq!(still.axial_slips, 0);
    assert_eq!(still.max_bha_axial_velocity_m_s, 0.0);
    let turning = run(Rotation::Constant {
        speed: 240.0 * 2.0 * std::f64::consts::PI / 60.0,
    });
    let rig = 0.75 * 2.0 * std::f64::consts::PI / 12.0;
    let v = turning.max_bha_axial_velocity_m_s;
    assert!(v > rig && (v - 0.48).abs() < 0.01, "{v} m/s");
}

/// The default vessel's table (`concepts/vessels/mss-semisub-heave.csv`): (period [s], ratio).
fn default_vessel_table() -> Vec<(f64, f64)> {
    let text = std::fs::read_to_string(file("vessels/mss-semisub-heave.csv")).unwrap();
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("period"))
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let (t, r) = l.split_once(',').unwrap();
            (t.trim().parse().unwrap(), r.trim().parse().unwrap())
        })
        .collect()
}

#[test]
fn the_default_vessel_is_the_mss_semisub_with_its_damping() {
    let t = default_vessel_table();
    let at = |p: f64| t.iter().find(|(x, _)| (*x - p).abs() < 1e-9).unwrap().1;
    // periods increase, ratios are amplitudes
    assert!(t.windows(2).all(|w| w[0].0 < w[1].0));
    assert!(t.iter().all(|(_, r)| *r >= 0.0));
    // WAMIT's undamped heave RAO (semisub.4, heading 0): 0.408 m/m at 12 s. Ten seconds
    // short of the 22 s resonance the added 10 % damping changes it by under 1 %.
    assert!((at(12.0) - 0.408).abs() < 0.01 * 0.408, "{}", at(12.0));
    // 30 s: WAMIT's 1.064 undamped. Above resonance the damping's share of a one-degree-of-
    // freedom response is |1 − r²| / √((1 − r²)² + (2ζr)²) with r = 22/30 = 0.733 and
    // ζ = 0.10: 1 − r² = 0.4622, 2ζr = 0.1467, √(0.4622² + 0.1467²) = 0.4849, so the share
    // is 0.4622 / 0.4849 = 0.953 and the damped ratio 1.064 × 0.953 = 1.014 m/m.
    assert!((at(30.0) - 1.064 * 0.953).abs() < 0.01, "{}", at(30.0));
    // long waves: the rig follows the wave
    assert!((at(40.0) - 1.0).abs() < 0.01, "{}", at(40.0));
    // short waves cancel over the hull: under 0.07 m/m below 9 s
    assert!(t.iter().filter(|(p, _)| *p < 9.0).all(|(_, r)| *r < 0.07));
    // the four model rows fill WAMIT's gaps (16, 18, 22, 25 s) and are labelled as a model
    let text = std::fs::read_to_string(file("vessels/mss-semisub-heave.csv")).unwrap();
    assert!(text.contains("Rows 16 s, 18 s, 22 s and 25 s"));
    for p in [16.0, 18.0, 22.0, 25.0] {
        assert!(at(p) > 0.0, "{p}");
    }
    // not the "0.1–0.3 m/m at 12 s" often quoted for drilling semis, and the file says so
    assert!(at(12.0) > 0.3);
    assert!(text.contains("this hull gives 0.41 m/m there"));
}

#[test]
fn the_default_study_says_what_differs_from_the_thesis_and_why() {
    use stickslip::results::differences::{differences, DifferenceReason};
    let thesis = input::load(Source::Thesis, &[]).unwrap().study;
    let d = input::load(Source::File(&file("default.ron")), &[]).unwrap();
    let found = differences(&d.study, &d.file, false, &thesis);
    let names: Vec<&str> = found.iter().map(|x| x.setting.as_str()).collect();
    assert_eq!(
        names,
        [
            "friction",
            "concepts.connection.stand_length",
            "vibration.bit",
            "vibration.excitations_per_rotation",
            "operability.rao",
            "sensitivity.friction",
        ]
    );
    // the file keeps every default, so each carries the default study's reason
    for x in &found {
        assert!(
            matches!(&x.reason, DifferenceReason::DefaultStudy { reason } if !reason.is_empty()),
            "{}: {:?}",
            x.setting,
            x.reason
        );
    }
    // a study that sets its own friction says so
    let own = input::load(Source::File(&file("default.ron")), &["friction=0.3".into()]).unwrap();
    let found = differences(&own.study, &own.file, false, &thesis);
    let friction = found.iter().find(|x| x.setting == "friction").unwrap();
    assert_eq!(friction.reason, DifferenceReason::Study);
    // the thesis's case differs from itself in nothing
    let t = input::load(Source::File(&file("thesis-base.ron")), &[]).unwrap();
    assert!(differences(&t.study, &t.file, false, &thesis).is_empty());
}

#[test]
fn the_default_vessel_is_the_one_rao_of_simulator_and_operability() {
    use stickslip::domain::sea::Rao;
    let d = input::load(Source::File(&file("default.ron")), &[]).unwrap();
    let table = default_vessel_table();
    assert_eq!(d.study.operability.rao, Rao::Table(table.clone()));
    // the irregular sea of the simulator reaches the rig floor through the same table
    assert_eq!(d.study.simulation.rao, d.study.operability.rao);
    assert_eq!(
        d.study.operability.rao_file.as_deref(),
        Some("vessels/mss-semisub-heave.csv")
    );
    // study.json shows the default vessel: operability.rao.curve at 12 s is the table's 0.4068
    let r = default_study();
    let curve = &r.operability.rao.curve;
    let (_, at12) = curve
        .iter()
        .find(|(t, _)| (*t - 12.0).abs() < 1e-9)
        .expect("the curve has 12 s");
    assert!((at12 - 0.4068).abs() < 1e-4, "{at12}");
}

/// The operating envelope decides: on the thesis base case each concept's recommended speed
/// is the highest simulated requirement of its own rotation pattern over the trip's bit
/// depths, its checks are its model's at that speed without eq. 5.30's time budget, and the
/// events are the envelope's, recounted here by hand from the per-depth shares.
#[test]
fn the_envelope_decides_on_the_thesis_base() {
    use stickslip::concepts::CheckKind;
    use stickslip::results::assessment::basis::BasisSource;
    use stickslip::results::operating_envelope::Status;
    let r = thesis();
    let env = r
        .envelope
        .as_ref()
        .expect("the report's run computes the envelope");
    let a = &r.assessment;
    assert_eq!(a.basis.source, BasisSource::Envelope);
    assert_eq!(a.decision.basis, BasisSource::Envelope);
    for c in &a.basis.concepts {
        // the highest requirement of the pattern that lists the concept, depth by depth
        let mut highest: Option<f64> = None;
        for d in &env.depths {
            let p = d
                .patterns
                .iter()
                .find(|p| p.concepts.contains(&c.name))
                .unwrap_or_else(|| panic!("{}: no pattern at {} m", c.name, d.bit_md_m));
            match (p.status, p.min_rpm) {
                (Status::Found, Some(x)) => highest = Some(highest.map_or(x, |h: f64| h.max(x))),
                (Status::NotReached, _) => highest = Some(env.rpm_max),
                _ => {}
            }
        }
        assert_eq!(c.recommended_rpm, highest, "{}", c.name);
        // the requirement is a multiple of the search's resolution
        let rpm = c.recommended_rpm.unwrap();
        let steps = rpm / env.rpm_resolution;
        assert!((steps - steps.round()).abs() < 1e-9, "{}: {rpm}", c.name);
        // the simulator ran the stop and restore: eq. 5.30's time budget is not a check
        assert!(
            c.checks
                .iter()
                .all(|k| k.kind != CheckKind::ActivationTimeBudget),
            "{}",
            c.name
        );
        // the speed checks are at the simulated requirement
        for k in c.checks.iter().filter(|k| k.kind == CheckKind::OutputSpeed) {
            assert!(
                (k.requirement / stickslip::units::RAD_PER_S_PER_RPM - rpm).abs() < 1e-9,
                "{}: {k:?}",
                c.name
            );
        }
        // feasible: every check passes and no depth falls short
        assert_eq!(
            c.feasible,
            c.checks.iter().all(|k| k.pass) && c.short_at_md_m.is_empty(),
            "{}",
            c.name
        );
    }
    // today's events over the well: each depth's drilling and trip connections times the
    // share of the site's sea states in which no rotation slips there
    let by_hand: f64 = env
        .depths
        .iter()
        .map(|d| (d.drilling_connections + d.trip_connections) * (1.0 - d.no_rotation_operability))
        .sum();
    assert!(
        (a.basis.baseline_events_per_well - by_hand).abs() < 1e-6 * by_hand,
        "{} against {by_hand}",
        a.basis.baseline_events_per_well
    );
    // per trip is per well over the trips
    assert!(
        (a.basis.baseline_events_per_trip * a.basis.trips_per_well
            - a.basis.baseline_events_per_well)
            .abs()
            < 1e-9 * by_hand
    );
    // the thesis base: the swivel sub's stop of 1 s and restore is slip-free at every depth
    // within its 250 rpm, so it is the one feasible concept; the PDM tool's 85 rpm falls
    // short of its pattern's requirement, and the RKB cannot react the make-up torque
    // (43.6 kft·lbf) on top of the string's
    assert_eq!(a.decision.feasible, vec!["Swivel sub".to_string()]);
    let irn = a.basis.concept("Rotating IRN").unwrap();
    assert!(irn
        .checks
        .iter()
        .any(|k| k.kind == CheckKind::RkbTorque && !k.pass));
    let pdm = a.basis.concept("PDM tool").unwrap();
    assert!(pdm.deliverable_rpm < pdm.recommended_rpm.unwrap());
    assert!(!pdm.short_at_md_m.is_empty());
    // the swivel sub needs the top drive, so it is not used on trips: it avoids events on
    // drilling connections only, never more than today's practice leaves there
    let swivel = a.basis.concept("Swivel sub").unwrap();
    let drilling_events: f64 = env
        .depths
        .iter()
        .map(|d| d.drilling_connections * (1.0 - d.no_rotation_operability))
        .sum();
    assert!(swivel.events_avoided_per_well > 0.0);
    assert!(swivel.events_avoided_per_well <= drilling_events + 1e-9);
}
