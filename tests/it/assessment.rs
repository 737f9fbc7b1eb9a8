//! The decision the study leads to: speed band, cost–benefit against today's practice, the
//! swivel-sub string's reliability, the assumptions and review questions, checked against
//! hand calculations written out here, on the thesis base case read from its file.

use stickslip::results::assessment::{
    basis, series_reliability, Answer, AssumptionSource, BenefitBasis, ReviewQuestion, Verdict,
};
use stickslip::results::StudyResult;

use crate::util::{fails, json, scratch_with, thesis_result, THESIS_BASE};

/// The thesis base case's whole result, shared by the test binary.
fn base() -> &'static StudyResult {
    thesis_result()
}

const RIG_RATE_PER_H: f64 = 500_000.0 / 24.0;

#[test]
fn rotating_irn_costs_its_own_sequence() {
    let r = base();
    let irn = r.concepts.concept("Rotating IRN").unwrap();
    // section 7.3's sequence: 2 × 2.5 s hand-overs, 10 s make-up (Table 10), and the two
    // spins at 20 rpm difference against 60 rpm today, 6 turns each:
    // 6/20 min = 18 s against 6/60 min = 6 s, 12 s more each
    let by_hand = 5.0 + 10.0 + 2.0 * (18.0 - 6.0);
    assert!((irn.added_seconds_per_connection - by_hand).abs() < 1e-9);
    // 14,719 ft of slip interval (kick-off 3,281 ft to TD 18,000 ft) in 30 ft stands:
    // 490.6 → 491 connections; the IRN's 4 h installation is one-off, not per trip
    assert_eq!(irn.connections_with_tool, 491);
    let cost = by_hand * 491.0 / 3600.0 * RIG_RATE_PER_H;
    assert!(
        (irn.added_cost_per_trip_usd - cost).abs() < 0.01,
        "{} vs {cost}",
        irn.added_cost_per_trip_usd
    );
}

#[test]
fn pdm_tool_cost_includes_installation() {
    let r = base();
    let pdm = r.concepts.concept("PDM tool").unwrap();
    // 45 runs of 100 m over the slip interval, 10 min each to make up and test (Table 10)
    assert!((pdm.installation_hours_per_trip - 45.0 * 10.0 / 60.0).abs() < 1e-9);
    let connection_h = pdm.added_seconds_per_connection * pdm.connections_with_tool as f64 / 3600.0;
    let cost = (connection_h + 7.5) * RIG_RATE_PER_H;
    assert!((pdm.added_cost_per_trip_usd - cost).abs() < 0.01);
}

#[test]
fn a_study_that_is_not_the_thesis_uses_triple_stands() {
    // the thesis's own study keeps chapter 8's 30 ft; any other study defaults to a triple
    // of about 93 ft (28.35 m): 18,000 ft of trip is 194 connections, not 600
    let text = THESIS_BASE.replacen("stand_length: \"30 ft\",", "", 1);
    assert_ne!(text, THESIS_BASE, "test setup: stand length line");
    let d = scratch_with("assess-stand", &[("s.ron", &text)]);
    let v = json(&["concepts", "s.ron"], &d);
    let stand = v["stand_length_m"].as_f64().unwrap();
    assert!((stand - 93.0 * 0.3048).abs() < 1e-9, "{stand}");
    assert_eq!((18_000.0_f64 / 93.0).ceil(), 194.0);
    // the swivel sub then needs one sub per triple over the same 14,719 ft: 158.3 → 159
    assert_eq!(v["concepts"][1]["detail"]["subs"].as_u64(), Some(159));
}

#[test]
fn swivel_string_reliability_is_the_series_product() {
    let r = base();
    let s = match r
        .assessment
        .reliability
        .iter()
        .find(|c| c.name == "Swivel sub")
    {
        Some(s) => s,
        None => panic!(
            "no reliability for the swivel sub: {:?}",
            r.assessment.reliability
        ),
    };
    assert_eq!(s.connections, 491);
    assert!((s.per_connection - (1.0 - 1e-3)).abs() < 1e-15);
    // R = 0.999^491: ln R = 491 · ln 0.999 = 491 × (−0.001000500) = −0.491246,
    // R = e^(−0.491246) = 0.611864
    assert!((0.999f64.powi(491) - 0.611_864).abs() < 5e-7);
    assert!(
        (s.trip_reliability - 0.999f64.powi(491)).abs() < 1e-12,
        "{}",
        s.trip_reliability
    );
    assert!((s.expected_failures_per_trip - 0.491).abs() < 1e-12);
    // the PDM tool and the rotating IRN give one too: 0.001 per connection (an assumption)
    assert_eq!(r.assessment.reliability.len(), 3);
    for name in ["PDM tool", "Rotating IRN"] {
        let c = r
            .assessment
            .reliability
            .iter()
            .find(|c| c.name == name)
            .unwrap();
        assert!((c.per_connection - 0.999).abs() < 1e-15, "{name}");
    }
    assert!((series_reliability(1, 0.25) - 0.75).abs() < 1e-15);
    let swivel = r
        .assessment
        .review
        .iter()
        .find(|c| c.name == "Swivel sub")
        .unwrap();
    assert!(matches!(
        swivel.questions[0],
        ReviewQuestion::SwivelLeakPoints {
            answer: Answer::Fails,
            ..
        }
    ));
}

#[test]
fn speed_band_starts_at_the_interval_requirement_and_skips_resonance() {
    let r = base();
    let b = &r.assessment.speed_band;
    // eq. 5.30 at TD 141 rpm, over the slip interval 209 rpm (bit at 2,200 m), both from
    // the mechanics checked elsewhere against the thesis
    let td = b.td_required_rpm.unwrap();
    let interval = b.interval_required_rpm.unwrap();
    assert!((td - 141.0).abs() < 0.5, "{td}");
    assert!(interval > td);
    assert_eq!(b.required_rpm, Some(interval));
    let rec = b
        .recommended
        .expect("a clear band below the top drive's 250 rpm");
    assert!(rec.low_rpm >= interval - 1e-9 && rec.high_rpm <= 250.0 + 1e-9);
    for band in &b.resonance_bands {
        assert!(
            band.high_rpm <= rec.low_rpm || band.low_rpm >= rec.high_rpm,
            "{band:?} overlaps {rec:?}"
        );
    }
    // the top-drive-off concepts' speeds are drawn on it
    let irn = b
        .concepts
        .iter()
        .find(|c| c.name == "Rotating IRN")
        .unwrap();
    // the RKB is rated 250 rpm, but the spin-in needs the top drive 20 rpm faster than the
    // RKB and the top drive is rated 250 rpm too: 230 rpm
    assert_eq!(irn.deliverable_rpm, 230.0);
    assert_eq!(irn.reaches_band, irn.deliverable_rpm >= rec.low_rpm);
    // each resonance band is a mode's speed ± the margin (chapter 6: ±10 %): the interval's
    // 209 rpm lies in the band of the third mode (211.5 rpm, Table 9's 208.6 rpm with the
    // thesis's steel), 190.3–232.6 rpm, so the recommended band starts at 1.1 × 211.5 rpm
    let m = r.vibration.resonance_margin;
    assert_eq!(m, 0.1);
    let holding: Vec<(usize, f64)> = r
        .vibration
        .modes
        .iter()
        .enumerate()
        .filter(|(_, k)| k.rpm * (1.0 - m) <= interval && interval <= k.rpm * (1.0 + m))
        .map(|(n, k)| (n + 1, k.rpm))
        .collect();
    assert_eq!(holding.len(), 1, "{holding:?}");
    let (mode, mode_rpm) = holding[0];
    assert_eq!(mode, 3);
    assert!((mode_rpm - 211.5).abs() < 0.1, "{mode_rpm}");
    assert!(
        (rec.low_rpm - 1.1 * mode_rpm).abs() < 1e-9,
        "{} vs {}",
        rec.low_rpm,
        1.1 * mode_rpm
    );
    // the swivel sub keeps the top drive on the string, rated 250 rpm: it reaches any band
    let swivel = b.concepts.iter().find(|c| c.name == "Swivel sub").unwrap();
    assert!(swivel.reaches_band);
}

#[test]
fn cost_benefit_by_hand_and_the_decision() {
    let r = base();
    let a = &r.assessment;
    let env = r
        .envelope
        .as_ref()
        .expect("the envelope runs with the study");
    let trips = r.operability.trips_per_well;
    // the quasi-static basis, by hand: events avoided = connections with the tool × (its
    // operability − today's)
    let qs = basis::quasi_static(&r.mechanics, &r.concepts, &r.operability);
    let none_qs = r.operability.no_rotation_operability;
    assert_eq!(qs.baseline_operability, none_qs);
    for c in &qs.concepts {
        let concept = r.concepts.concept(&c.name).unwrap();
        let avoided = concept.connections_with_tool as f64 * (c.operability - none_qs);
        assert!((c.events_avoided_per_trip - avoided).abs() < 1e-9);
        assert!((c.events_avoided_per_well - avoided * trips).abs() < 1e-9);
        assert!(c.operability >= none_qs);
    }
    // the decision's basis is the envelope's: today's practice over the well's connections
    let none = env.operability.no_rotation.well;
    assert_eq!(a.baseline.operability, none);
    for c in &a.cost_benefit {
        let concept = r.concepts.concept(&c.name).unwrap();
        let shares = env
            .operability
            .concepts
            .iter()
            .find(|s| s.name == c.name)
            .unwrap();
        let avoided = shares.events_avoided_per_well.max(0.0);
        assert!((c.events_avoided_per_well - avoided).abs() < 1e-9);
        assert!((c.events_avoided_per_trip * trips - avoided).abs() < 1e-9);
        assert!(c.operability >= none);
        // the thesis base gives no lost time per event: no benefit and no net, only the
        // break-even
        assert_eq!(c.basis, BenefitBasis::StickSlipEvents);
        assert_eq!(c.benefit_per_trip_usd, None);
        assert_eq!(c.net_usd_per_well, None);
        // failures: connections × 0.001 × recovery at 500,000 USD/day
        let recovery_h = match c.name.as_str() {
            "PDM tool" => 4.0,
            "Swivel sub" => 6.0,
            _ => 1.0,
        };
        let failures = concept.connections_with_tool as f64 * 1e-3;
        assert!(
            (c.failure_cost_usd_per_trip - failures * recovery_h * RIG_RATE_PER_H).abs() < 1e-6
        );
        // capital over 10 wells (the default)
        let capital = (c.capex_usd + c.development_usd) / 10.0;
        let per_well =
            (concept.added_cost_per_trip_usd + c.failure_cost_usd_per_trip) * trips + capital;
        assert!((c.cost_usd_per_well - per_well).abs() < 1e-6 * per_well);
        match c.break_even_lost_time_h {
            Some(even) => {
                assert!((even * avoided * RIG_RATE_PER_H - per_well).abs() < 1e-6 * per_well)
            }
            None => assert_eq!(avoided, 0.0),
        }
    }
    // with the RKB reacting make-up plus string torque the IRN fails; the PDM tool fails its
    // power and output speed at its pattern's simulated requirement; the swivel sub's stop
    // and restore is slip-free in the simulator within its speed, so it is the one feasible
    // concept, worth a pilot above its break-even
    match &a.decision.verdict {
        Verdict::PilotIfLostTimeExceeds {
            concept,
            lost_time_h,
        }
        | Verdict::MeasureFirst {
            concept,
            lost_time_h,
        } => {
            assert_eq!(concept, "Swivel sub");
            let cb = a.cost_benefit.iter().find(|c| &c.name == concept).unwrap();
            assert_eq!(Some(*lost_time_h), cb.break_even_lost_time_h);
        }
        other => panic!("{other:?}"),
    }
    for name in ["PDM tool", "Rotating IRN"] {
        assert!(
            a.decision.fixes.iter().any(|f| f.concept == name),
            "{name} without its fix"
        );
    }
    assert!(a.decision.fixes.iter().all(|f| f.concept != "Swivel sub"));
}

#[test]
fn assumptions_say_where_each_value_comes_from() {
    let r = base();
    let rows = &r.assessment.assumptions;
    let row = |f: &str| rows.iter().find(|a| a.field == f).unwrap();
    // the thesis base sets friction 0.18 (Table 1) and the 30 ft stand; it gives no lost
    // time per event, which has no default; capital is a flagged default
    assert_eq!(row("friction").source, AssumptionSource::Study);
    assert_eq!(row("friction").value, 0.18);
    assert_eq!(
        row("concepts.connection.stand_length").source,
        AssumptionSource::Study
    );
    assert!(rows
        .iter()
        .all(|a| a.field != "concepts.connection.lost_time_per_event"));
    let wells = row("concepts.economics.wells");
    assert_eq!(wells.value, 10.0);
    assert!(
        matches!(wells.source, AssumptionSource::Default { ref source } if source.contains("assumption"))
    );
    // Table 9 uses the thesis's G = 11.2e6 psi = 77.22 GPa against the inputs' steel
    let g = row("steel.shear_modulus");
    match g.note {
        Some(stickslip::results::assessment::AssumptionNote::Table9ShearModulus { thesis_pa }) => {
            assert!((thesis_pa / 1e9 - 77.221).abs() < 1e-3, "{thesis_pa}")
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn review_of_the_irn_make_up_on_a_turning_string() {
    let r = base();
    let irn = r
        .assessment
        .review
        .iter()
        .find(|c| c.name == "Rotating IRN")
        .unwrap();
    match irn.questions[0] {
        ReviewQuestion::IrnMakeUpReaction {
            make_up_torque_nm,
            string_torque_nm,
            rkb_max_torque_nm,
            answer,
        } => {
            // 43.58 kft·lbf make-up on top of the string's 16.55 kft·lbf = 60.1 kft·lbf,
            // beyond the RKB's 40 kft·lbf
            let kftlbf = 1_355.817_948;
            assert!((make_up_torque_nm / kftlbf - 43.58).abs() < 0.01);
            assert!((rkb_max_torque_nm / kftlbf - 40.0).abs() < 1e-6);
            assert_eq!(
                answer == Answer::Passes,
                make_up_torque_nm + string_torque_nm <= rkb_max_torque_nm
            );
            assert_eq!(answer, Answer::Fails);
        }
        ref other => panic!("{other:?}"),
    }
}

#[test]
fn bad_new_fields_are_named() {
    let d = crate::util::scratch("assess-bad");
    for (set, needles) in [
        (
            "concepts.connection.lost_time_per_event=\"-1 h\"",
            &["concepts.connection.lost_time_per_event", "-1 h"][..],
        ),
        (
            "concepts.swivel_sub.failure_probability=1.5",
            &["concepts.swivel_sub.failure_probability", "1.5"][..],
        ),
        (
            "concepts.rotating_irn.conventional_spin_speed=\"60 m\"",
            &["concepts.rotating_irn.conventional_spin_speed", "60 m"][..],
        ),
    ] {
        fails(&["concepts", "--set", set], &d, needles);
    }
    assert_eq!(std::fs::read_dir(&d).unwrap().count(), 0, "nothing written");
}

#[test]
fn harm_is_judged_on_slips_energy_speed_and_pressure() {
    use stickslip::results::assessment::{Change, HarmVerdict};
    use stickslip::results::RotationPattern;
    let r = base();
    let h = &r.assessment.harm;
    let none = h.baseline.as_ref().expect("the time-domain check ran");
    let case = |p: &dyn Fn(&RotationPattern) -> bool| {
        r.dynamic.cases.iter().find(|c| p(&c.pattern)).unwrap()
    };
    // today's practice slips on the 3 m / 12 s wave (x_crit < 2A: T1 is finite)
    let n = case(&|p| matches!(p, RotationPattern::NoRotation));
    assert_eq!(none.axial_slips, n.axial_slips);
    assert!(none.axial_slips > 0);
    assert!(none.max_slip_energy_j > 0.0);
    // continuous rotation at eq. 5.30's 141 rpm, above the speed from which the simulator's
    // RPM sweep no longer slips (100 rpm): no slip, so no energy released, which is what the
    // verdict rests on even where the peak BHA speed stays near the heave's. Both numbers are
    // the simulator's; they are asserted, not assumed, so that a change in it shows here.
    let irn = h
        .concepts
        .iter()
        .find(|c| c.name == "Rotating IRN")
        .unwrap();
    let m = irn.measures.as_ref().unwrap();
    let k = case(&|p| matches!(p, RotationPattern::Continuous));
    assert_eq!(m.axial_slips, k.axial_slips);
    assert_eq!(m.max_bha_axial_velocity_m_s, k.max_bha_axial_velocity_m_s);
    let slip_free = r
        .assessment
        .speed_band
        .simulated_slip_free_rpm
        .expect("the RPM sweep ran");
    assert!(slip_free <= 141.0, "{slip_free}");
    assert_eq!(k.axial_slips, 0, "{k:?}");
    assert_eq!(m.max_slip_energy_j, 0.0);
    assert_eq!(irn.slips, Change::Lower);
    assert_eq!(irn.slip_energy, Change::Lower);
    assert_ne!(irn.verdict, HarmVerdict::DoesNotReduce);
    // a measure within 5 % of no rotation's is "the same"
    let within = (m.max_bha_axial_velocity_m_s - none.max_bha_axial_velocity_m_s).abs()
        <= 0.05 * none.max_bha_axial_velocity_m_s;
    assert_eq!(irn.peak_speed == Change::Same, within);
}
