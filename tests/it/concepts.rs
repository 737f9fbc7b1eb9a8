//! Concept models (thesis chapter 7, chapter 8, appendix E): the PDM tool's worked example,
//! the 12-P-160 table, breakout, swivel-sub count, connection cost, the design-space search,
//! property tests, the CLI's JSON contracts and every bad-input path.

use crate::util::{on_thesis, scratch, scratch_with, stickslip, thesis_study, THESIS_BASE};

use proptest::prelude::*;
use stickslip::concepts::pdm_tool::{
    self, Arrangement, DesignSpace, PumpChoice, Requirement, Stack, ToolLimits,
};
use stickslip::concepts::swivel_sub::IntervalEnd;
use stickslip::concepts::{self, connection, CheckKind};
use stickslip::domain::catalog::{displacement_per_stroke, Catalogs};
use stickslip::input::catalog::{parse_motors, MOTORS_RON};
use stickslip::input::{self, Source};

/// The binary on `args` in the crate's root.
fn run(args: &[&str]) -> (i32, String, String) {
    stickslip(args)
}

/// The binary on `args` with the thesis base case's file as the study.
fn run_thesis(args: &[&str]) -> (i32, String, String) {
    stickslip(&on_thesis(args))
}
use stickslip::units::{M3_PER_GAL, M_PER_FT, M_PER_IN, PA_PER_PSI};

const GPM: f64 = M3_PER_GAL / 60.0;
const RPM: f64 = 2.0 * std::f64::consts::PI / 60.0;
const DURAMAX: &str = "Ultra XL/VS 4 3/4 DuraMax";

fn cat() -> Catalogs {
    stickslip::input::catalog::embedded().unwrap()
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs()
}

fn erd_path() -> String {
    format!("{}/concepts/erd-8km.ron", env!("CARGO_MANIFEST_DIR"))
}

// ------------------------------------------------------------------ section 7.1.1 example

#[test]
fn thesis_pdm_example_three_duramax_in_parallel_on_4_to_1() {
    // Section 7.1.1: three DuraMax motors in parallel at 545 psi / 5,400 N·m / 285 gpm with a
    // 4:1 transmission give 3 × 5,400 × 4 = 64,800 N·m, 855 gpm, and a quarter of ~78 rpm.
    let c = cat();
    let m = c.motor(DURAMAX).unwrap();
    let out = pdm_tool::tool_output(m, 3, Arrangement::Parallel, 4.0, 1.0, 285.0 * GPM);
    assert!(close(out.torque, 64_800.0, 1e-9), "{}", out.torque);
    assert!(close(out.total_flow / GPM, 855.0, 1e-9));
    // Hand: 0.27 rev/gal × 285 gpm / 4 = 19.2375 rpm. The thesis reads ~78 rpm off the chart
    // (19.5 rpm); the data sheet's 0.27 is rounded to two digits, so agree within 1.5 %.
    assert!(close(out.speed / RPM, 19.2375, 1e-9), "{}", out.speed / RPM);
    assert!(close(out.speed / RPM, 19.5, 0.015));
    // Standpipe: 545 psi on-bottom + 305 psi no-load across the parallel tool.
    assert!(close(out.pressure_drop / PA_PER_PSI, 850.0, 1e-9));
}

#[test]
fn thesis_pump_example_two_12p160_at_80_spm_with_6_75_liners() {
    // Section 7.1.1: 855 gpm met by two 12-P-160 pumps at 80 spm with 6 3/4 in liners; the
    // table gives 446 gpm per pump at 80 spm, 892 gpm for two (5.576 gal × 80 × 2 = 892.16).
    let c = cat();
    let p = &c.pumps[0];
    let liner = p.liner(6.75 * M_PER_IN).unwrap();
    let q = pdm_tool::pump_flow(p, liner, 80.0, 2);
    assert!(close(q / GPM, 892.16, 1e-6), "{}", q / GPM);
    assert!((q / GPM - 892.0).abs() < 0.5);
    // The liner's rating: 3,690 psi; 669 gpm at the rated 120 spm.
    assert!(close(
        liner.max_discharge_pressure / PA_PER_PSI,
        3690.0,
        1e-12
    ));
    assert!((pdm_tool::pump_flow(p, liner, 120.0, 1) / GPM - 669.0).abs() < 0.5);
}

#[test]
fn thesis_example_sized_end_to_end_against_47000_nm() {
    // The whole example as one sizing: requirement 47,000 N·m (footnote 17), the stack and pumps
    // of section 7.1.1. Torque margin 64,800/47,000 − 1 = 37.87 %; pump flow 892.16/855 − 1.
    let c = cat();
    let m = c.motor(DURAMAX).unwrap();
    let stack = Stack {
        motor: m,
        motors: 3,
        arrangement: Arrangement::Parallel,
        gear_ratio: 4.0,
        gear_efficiency: 1.0,
        motor_flow: 285.0 * GPM,
    };
    let req = Requirement::new(47_000.0, 0.0);
    let limits = ToolLimits {
        circulating_loss: 2000.0 * PA_PER_PSI,
        make_up_torque: 59_090.0,
        breakout_fraction: 0.8,
    };
    let choice = PumpChoice {
        count: Some(2),
        available: 2,
        liner: Some(6.75 * M_PER_IN),
        spm: Some(80.0),
        spm_step: 1.0,
    };
    let s = pdm_tool::size_stack(&stack, &req, &limits, &[&c.pumps[0]], &choice).unwrap();
    assert_eq!(s.pumps, 2);
    assert!(close(s.pump_flow_m3_s / GPM, 892.16, 1e-6));
    let torque = s
        .checks
        .iter()
        .find(|c| c.kind == CheckKind::OutputTorque)
        .unwrap();
    assert!(close(
        torque.margin.unwrap(),
        64_800.0 / 47_000.0 - 1.0,
        1e-9
    ));
    let flow = s
        .checks
        .iter()
        .find(|c| c.kind == CheckKind::PumpFlow)
        .unwrap();
    assert!(close(flow.margin.unwrap(), 892.16 / 855.0 - 1.0, 1e-6));
    // 850 psi tool + 2,000 psi circulating loss = 2,850 psi against the liner's 3,690 psi
    assert!(close(s.standpipe_pressure_pa / PA_PER_PSI, 2850.0, 1e-9));
    // ...but the reaction torque breaks out the connections above: see the breakout test.
    assert!(!s.feasible);
    assert_eq!(s.limiting_factor, CheckKind::BreakoutTorque);
}

// ------------------------------------------------------------------ appendix E pump table

#[test]
fn pump_table_matches_the_displacement_formula() {
    // Appendix E, NOV 12-P-160: every tabulated volume per stroke against 3·(π/4)·D²·L with a
    // 12 in stroke, ±0.1 % (e.g. 6 3/4 in: 3 × 0.7854 × 45.5625 × 12 in³ = 1288.2 in³ = 5.577 gal).
    let c = cat();
    let p = &c.pumps[0];
    assert_eq!(p.liners.len(), 10);
    for l in &p.liners {
        let v = displacement_per_stroke(3, l.diameter, 12.0 * M_PER_IN);
        assert!(
            close(l.volume_per_stroke, v, 1e-3),
            "{} in: table {} gal, formula {} gal",
            l.diameter / M_PER_IN,
            l.volume_per_stroke / M3_PER_GAL,
            v / M3_PER_GAL
        );
    }
    // The table's flow rows (gpm) are volume × spm: 7 1/4 in at 100 spm 643, 4 1/2 in at 40 spm 99.
    let at =
        |d: f64, spm: f64| pdm_tool::pump_flow(p, p.liner(d * M_PER_IN).unwrap(), spm, 1) / GPM;
    assert!((at(7.25, 100.0) - 643.0).abs() < 0.5);
    assert!((at(4.5, 40.0) - 99.0).abs() < 0.5);
    assert!((at(6.0, 60.0) - 264.0).abs() < 0.5);
    // Rated input 1,600 hp at 120 spm (appendix E): at its maximum discharge pressure and the
    // rated speed no liner draws more than the rated input at the 90 % mechanical efficiency,
    // and the power-limited large liners draw it (669 gpm × 3,690 psi / 1714 = 1,440 hp =
    // 0.9 × 1,600 hp). The small liners are pressure-limited below it.
    let inputs: Vec<f64> = p
        .liners
        .iter()
        .map(|l| {
            pdm_tool::pump_input_power(
                p,
                l.max_discharge_pressure,
                pdm_tool::pump_flow(p, l, p.rated_spm, 1),
            )
        })
        .collect();
    assert!(
        inputs.iter().all(|&w| w <= p.rated_input_power * 1.005),
        "{inputs:?}"
    );
    let most = inputs.iter().copied().fold(0.0, f64::max);
    assert!(
        close(most, p.rated_input_power, 0.005),
        "{most} W vs {}",
        p.rated_input_power
    );
    assert_eq!(p.valve_life_flow.map(|q| (q / GPM).round()), Some(675.0));
}

// ------------------------------------------------------------------ section 7.1.2 breakout

#[test]
fn breakout_check_with_the_thesis_make_up_torque() {
    // Section 7.1.2: 5 1/2 in 24.70 lb/ft Class I, MUT 59,090 N·m; BOT ≈ 80–90 % of MUT. At the
    // low end 0.8 × 59,090 = 47,272 N·m. The thesis's 64,800 N·m stack: 47,272/64,800 − 1 = −27.05 %.
    let c = cat();
    let m = c.motor(DURAMAX).unwrap();
    let limits = ToolLimits {
        circulating_loss: 0.0,
        make_up_torque: 59_090.0,
        breakout_fraction: 0.8,
    };
    let choice = PumpChoice {
        count: None,
        available: 3,
        liner: None,
        spm: None,
        spm_step: 1.0,
    };
    let req = Requirement::new(40_000.0, 0.0);
    let size = |n: u32| {
        let stack = Stack {
            motor: m,
            motors: n,
            arrangement: Arrangement::Parallel,
            gear_ratio: 4.0,
            gear_efficiency: 1.0,
            motor_flow: 285.0 * GPM,
        };
        pdm_tool::size_stack(&stack, &req, &limits, &[&c.pumps[0]], &choice).unwrap()
    };
    let three = size(3);
    let b = three
        .checks
        .iter()
        .find(|c| c.kind == CheckKind::BreakoutTorque)
        .unwrap();
    assert!(close(b.capacity, 47_272.0, 1e-12));
    assert!(close(b.requirement, 64_800.0, 1e-12));
    assert!(close(b.margin.unwrap(), 47_272.0 / 64_800.0 - 1.0, 1e-12));
    assert!(!b.pass);
    // Two motors: 43,200 N·m, under 47,272 (+9.43 %), and over the 40,000 N·m needed.
    let two = size(2);
    let b2 = two
        .checks
        .iter()
        .find(|c| c.kind == CheckKind::BreakoutTorque)
        .unwrap();
    assert!(b2.pass && close(b2.margin.unwrap(), 47_272.0 / 43_200.0 - 1.0, 1e-12));
    // At 90 % the thesis stack still breaks out: 53,181 < 64,800.
    let limits90 = ToolLimits {
        breakout_fraction: 0.9,
        ..limits
    };
    let stack = Stack {
        motor: m,
        motors: 3,
        arrangement: Arrangement::Parallel,
        gear_ratio: 4.0,
        gear_efficiency: 1.0,
        motor_flow: 285.0 * GPM,
    };
    let s90 = pdm_tool::size_stack(&stack, &req, &limits90, &[&c.pumps[0]], &choice).unwrap();
    assert!(
        !s90.checks
            .iter()
            .find(|c| c.kind == CheckKind::BreakoutTorque)
            .unwrap()
            .pass
    );
}

// ------------------------------------------------------------------ chapter 8 cost

#[test]
fn chapter_8_connection_cost_example() {
    // Chapter 8: 18,000 ft in 30 ft stands = 600 connections; 15 s each = 2.5 h; at 500,000
    // USD/day that is 2.5/24 × 500,000 = 52,083 USD ("roughly 50,000 USD").
    let n = connection::connections(18_000.0 * M_PER_FT, 30.0 * M_PER_FT);
    assert_eq!(n, 600);
    let t = connection::trip_time(15.0, n, 0.0, 500_000.0);
    assert!(close(t.added_hours_per_trip, 2.5, 1e-12));
    assert!((t.added_cost_per_trip_usd - 52_083.33).abs() < 0.01);
}

// ------------------------------------------------------------------ the base case end to end

#[test]
fn base_case_concepts_swivel_count_and_costs() {
    let study = thesis_study(&[]);
    let mech = stickslip::mechanics::analyse(&study).unwrap();
    let r = concepts::evaluate(&study, &mech).unwrap();
    // Interval: kick-off 1,000 m to TD 5,486.4 m (x_crit 1.84 m < 2A = 3 m at TD).
    assert!(close(r.interval.top_md_m, 1000.0, 1e-9));
    assert!(close(r.interval.bottom_md_m, 5486.4, 1e-9));
    assert_eq!(r.interval.bottom_from, IntervalEnd::TotalDepth);
    // By hand: 4,486.4 m / 9.144 m = 490.6 stands → 491 subs, 491 × 30 kg = 14,730 kg.
    assert_eq!(r.swivel_sub().unwrap().subs, 491);
    assert!(close(
        r.swivel_sub().unwrap().total_mass_kg,
        14_730.0,
        1e-12
    ));
    // Torque in the vertical section is the surface torque (22.44 kN·m, Table 2 basis).
    assert!(close(
        r.requirements.torque_at_install_depth_nm,
        mech.surface_torque_nm,
        1e-9
    ));
    assert!(close(
        r.requirements.torque_at_install_depth_nm,
        22_440.0,
        0.002
    ));
    // Swivel: 10 + 5 s; 491 connections × 15 s = 2.046 h, × 500,000/24 = 42,622 USD.
    let sw = r.concept("Swivel sub").unwrap();
    assert_eq!(sw.added_seconds_per_connection, 15.0);
    // chapter 8 counts every connection of the trip, 18,000 ft / 30 ft = 600; the swivel sub
    // and the other tools work only in the slip interval: 14,719 ft / 30 ft = 490.6 → 491
    assert_eq!(sw.connections_per_trip, 600);
    assert_eq!(sw.connections_with_tool, 491);
    assert!(close(sw.added_hours_per_trip, 491.0 * 15.0 / 3600.0, 1e-12));
    assert!(close(
        sw.added_cost_per_trip_usd,
        491.0 * 15.0 / 3600.0 / 24.0 * 500_000.0,
        1e-12
    ));
    assert_eq!(
        r.concept("PDM tool").unwrap().added_seconds_per_connection,
        5.0
    );
    // Table 10 counts 5 + 10 s for the rotating IRN; its own sequence (section 7.3) also
    // spins out and in at 20 rpm speed difference, 6 turns in 18 s each against 6 s at
    // today's 60 rpm: 15 + 2 × 12 = 39 s
    assert_eq!(
        r.concept("Rotating IRN")
            .unwrap()
            .added_seconds_per_connection,
        39.0
    );
    // Swivel budget: restoring 2/3 of the twist at the minimum RPM takes exactly T1 (eq. 5.30
    // turned around), so the stop has T/4 − T1 = 3 − 2.525 = 0.475 s: a 1 s stop does not fit.
    assert!(close(
        r.swivel_sub().unwrap().restore_time_s,
        mech.windows.t1.duration_s.unwrap(),
        1e-6
    ));
    assert!(close(
        r.swivel_sub().unwrap().time_to_spare_s,
        3.0 - 1.0 - mech.windows.t1.duration_s.unwrap(),
        1e-6
    ));
    // The PDM tool is infeasible, and power says why.
    let pdm = r.concept("PDM tool").unwrap();
    assert!(!pdm.feasible);
    assert_eq!(
        r.pdm_tool()
            .unwrap()
            .search
            .as_ref()
            .unwrap()
            .failure
            .as_ref()
            .map(|f| f.limiting_factor),
        Some(CheckKind::Power)
    );
    // Rotating IRN: RKB power = 22.44 kN·m × 141.0 rpm = 331 kW.
    assert!(close(
        r.rotating_irn().unwrap().rkb_power_w / 1e3,
        mech.surface_torque_nm * mech.windows.t1.min_rpm.unwrap() * RPM / 1e3,
        1e-12
    ));
    // Rotating IRN: the tong makes up against the barrel slips, so the RKB reacts the
    // make-up torque on top of the string's: 59,090 + 22,440 N·m = 81.5 kN·m against its
    // 40,000 ft·lbf = 54.23 kN·m — it fails that one check
    let irn = r.concept("Rotating IRN").unwrap();
    let rkb = irn.check(CheckKind::RkbTorque).unwrap();
    assert!(close(
        rkb.requirement,
        59_090.0 + mech.surface_torque_nm,
        1e-12
    ));
    assert!(close(rkb.capacity, 40_000.0 * 1.355_817_948_331_4, 1e-9));
    assert!(!rkb.pass);
    assert_eq!(
        irn.failed().map(|k| k.kind).collect::<Vec<_>>(),
        vec![CheckKind::RkbTorque]
    );
    // what the scoring layer reads, by name
    let power = r
        .concept("pdm tool")
        .unwrap()
        .margin(CheckKind::Power)
        .unwrap();
    assert!(close(
        power,
        235.0 / (mech.surface_torque_nm * mech.windows.t1.min_rpm.unwrap() * RPM / 1e3) - 1.0,
        1e-9
    ));
    assert!(
        r.concept("Swivel sub")
            .unwrap()
            .check(CheckKind::LockedTorque)
            .unwrap()
            .pass
    );
    assert_eq!(r.concept("Rotating IRN").unwrap().gross_weight_kg, 1000.0);
}

#[test]
fn search_that_finds_nothing_says_power_is_the_limit() {
    // Issue: ~22.4 kN·m at ~140 rpm is over 300 kW, against 47 kW per DuraMax motor; at most 6
    // motors give 282 kW. No gear ratio changes power, so power is reported first.
    let c = cat();
    let req = Requirement::new(22_440.0, 141.0 * RPM);
    assert!(req.power() > 300e3);
    let space = DesignSpace {
        motors: c.motors.iter().collect(),
        pumps: c.pumps.iter().collect(),
        max_motors: 6,
        arrangements: vec![Arrangement::Parallel, Arrangement::Series],
        gear_ratios: stickslip::domain::concepts::DEFAULT_GEAR_RATIOS.to_vec(),
        gear_efficiency: 1.0,
        flow_step: 10.0 * GPM,
        fixed_flow: None,
        pump_choice: PumpChoice {
            count: None,
            available: 3,
            liner: None,
            spm: None,
            spm_step: 1.0,
        },
    };
    let limits = ToolLimits {
        circulating_loss: 2000.0 * PA_PER_PSI,
        make_up_torque: 59_090.0,
        breakout_fraction: 0.8,
    };
    let s = pdm_tool::search(&space, &req, &limits, 10).unwrap();
    assert_eq!(s.feasible, 0);
    assert!(s.ranked.is_empty());
    let failure = s.failure.clone().unwrap();
    assert_eq!(failure.limiting_factor, CheckKind::Power);
    assert!(failure.fails_everywhere);
    // the sentence the report and the command line print, in SI
    let reason =
        stickslip::present::text::search_failure(&failure, stickslip::present::UnitSystem::Si);
    assert!(
        reason.contains("power") && reason.contains("282.0 kW") && reason.contains("47.0 kW"),
        "{reason}"
    );
    // Speed also fails everywhere: the fastest motor is 0.27 × 315 = 85 rpm < 141 rpm.
    assert!(reason.contains("output speed"), "{reason}");
    let power = s
        .tally
        .iter()
        .find(|t| t.check == CheckKind::Power)
        .unwrap();
    assert_eq!(power.failed_by, s.evaluated);
    // 2 motors × 23 flows (105..315 step 10, plus 285 already on the grid) × 6 × 2 × 13 ratios
    assert_eq!(s.evaluated, 2 * 22 * 6 * 2 * 13);
    assert!(!s.best.feasible);
}

#[test]
fn search_ranks_feasible_configurations_by_margin() {
    // An easy requirement (15 kN·m at 15 rpm = 23.6 kW) has many feasible stacks.
    let c = cat();
    let req = Requirement::new(15_000.0, 15.0 * RPM);
    let space = DesignSpace {
        motors: c.motors.iter().collect(),
        pumps: c.pumps.iter().collect(),
        max_motors: 6,
        arrangements: vec![Arrangement::Parallel, Arrangement::Series],
        gear_ratios: stickslip::domain::concepts::DEFAULT_GEAR_RATIOS.to_vec(),
        gear_efficiency: 0.97,
        flow_step: 10.0 * GPM,
        fixed_flow: None,
        pump_choice: PumpChoice {
            count: None,
            available: 3,
            liner: None,
            spm: None,
            spm_step: 1.0,
        },
    };
    let limits = ToolLimits {
        circulating_loss: 2000.0 * PA_PER_PSI,
        make_up_torque: 59_090.0,
        breakout_fraction: 0.8,
    };
    let s = pdm_tool::search(&space, &req, &limits, 10).unwrap();
    assert!(s.feasible > 10);
    assert_eq!(s.ranked.len(), 10);
    assert!(s.failure.is_none());
    for w in s.ranked.windows(2) {
        assert!(w[0].min_margin.unwrap() >= w[1].min_margin.unwrap());
    }
    for r in &s.ranked {
        assert!(r.feasible && r.checks.iter().all(|c| c.pass));
        assert!(r.output_torque_nm >= 15_000.0 && r.output_rpm >= 15.0);
    }
    assert_eq!(&s.best, &s.ranked[0]);
}

// ------------------------------------------------------------------ the ERD study

#[test]
fn erd_study_mechanics_beside_the_thesis_47000_nm() {
    // Section 7.1.1, footnote 17: the thesis quotes 47,000 N·m at surface for the 8 km tangent.
    // The mechanics core gives 47.2 kN·m for pure off-bottom rotation (static normal forces),
    // and 56.9 kN·m on the thesis's hoisting basis.
    let study = input::load_study(Source::File(std::path::Path::new(&erd_path())), &[]).unwrap();
    let mech = stickslip::mechanics::analyse(&study).unwrap();
    assert!(close(study.total_depth, 10_050.0, 1e-12));
    assert!(
        close(mech.surface_torque_rotating_nm, 47_000.0, 0.01),
        "{}",
        mech.surface_torque_rotating_nm
    );
    // both against the soft-string model written out in `soft_string.rs` (same string, 70°
    // sail, 10,050 m): 47,215 N·m off bottom and 56,855 N·m hoisting, to the program's grid (2e-4)
    let well = crate::soft_string::thesis_string(70.0, 10_050.0);
    let (statik, hoisting) = (well.surface(false), well.surface(true));
    assert!((statik.torque - 47_215.0).abs() < 2.0, "{statik:?}");
    assert!((hoisting.torque - 56_855.0).abs() < 2.0, "{hoisting:?}");
    assert!(
        close(mech.surface_torque_rotating_nm, statik.torque, 2e-4),
        "{}",
        mech.surface_torque_rotating_nm
    );
    assert!(
        close(mech.surface_torque_nm, hoisting.torque, 2e-4),
        "{}",
        mech.surface_torque_nm
    );
    let r = concepts::evaluate(&study, &mech).unwrap();
    // The file fixes the thesis's stack: 3 × DuraMax, 4:1, 2 pumps, 6 3/4 in, 80 spm.
    let s = &r.pdm_tool().unwrap().sizing;
    assert!(r.pdm_tool().unwrap().search.is_none());
    assert_eq!((s.motors, s.pumps), (3, 2));
    assert!(close(s.output_torque_nm, 64_800.0, 1e-9));
    assert!(close(s.pump_flow_m3_s / GPM, 892.16, 1e-6));
    // x_crit reaches 2A = 3 m well above TD: the interval ends there, found by bisection to 1 m.
    assert_eq!(r.interval.bottom_from, IntervalEnd::CriticalDisplacement);
    assert!(r.interval.bottom_md_m > 2050.0 && r.interval.bottom_md_m < 10_050.0);
    let x = r.interval.critical_displacement_at_bottom_m.unwrap();
    assert!((3.0..3.01).contains(&x), "{x}");
    let above = stickslip::concepts::swivel_sub::critical_displacement_at(
        &study,
        r.interval.bottom_md_m - 1.0,
    )
    .unwrap();
    assert!(above < 3.0);
}

#[test]
fn a_study_without_a_concepts_section_uses_the_defaults() {
    let text = std::fs::read_to_string(erd_path()).unwrap();
    let cut = text.find("    concepts: (").unwrap();
    let plain = format!("{})\n", &text[..cut]);
    let loaded = input::load_text(&plain, "no-concepts.ron", None, &[]).unwrap();
    assert!(loaded.file.concepts.is_none());
    let s = loaded.study.concepts;
    assert!(close(s.make_up_torque, 59_090.0, 1e-12));
    // a study that is not the thesis's own racks back triple stands of 93 ft
    assert!(close(s.connection.stand_length, 93.0 * M_PER_FT, 1e-12));
    assert_eq!(s.connection.rig_rate_usd_per_day, 500_000.0);
    assert_eq!(
        (
            s.connection.transition,
            s.connection.swivel_activation,
            s.connection.irn_make_up
        ),
        (5.0, 10.0, 10.0)
    );
    assert!(s.pdm.motors.is_none() && s.pdm.gear_ratio.is_none());
}

// ------------------------------------------------------------------ properties

fn duramax_out(n: u32, i: f64, q_gpm: f64, arrangement: Arrangement) -> pdm_tool::ToolOutput {
    let c = cat();
    let m = c.motor(DURAMAX).unwrap().clone();
    pdm_tool::tool_output(&m, n, arrangement, i, 0.95, q_gpm * GPM)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn more_motors_in_parallel_never_lower_torque_capacity(n in 1u32..12, i in 1.0f64..10.0, q in 105.0f64..315.0) {
        let a = duramax_out(n, i, q, Arrangement::Parallel);
        let b = duramax_out(n + 1, i, q, Arrangement::Parallel);
        prop_assert!(b.torque >= a.torque);
        prop_assert!(b.power_capacity >= a.power_capacity);
        prop_assert!(b.total_flow >= a.total_flow);
    }

    #[test]
    fn a_higher_gear_ratio_never_raises_output_speed(n in 1u32..8, i in 1.0f64..10.0, di in 0.0f64..5.0, q in 105.0f64..315.0, series in any::<bool>()) {
        let arr = if series { Arrangement::Series } else { Arrangement::Parallel };
        let a = duramax_out(n, i, q, arr);
        let b = duramax_out(n, i + di, q, arr);
        prop_assert!(b.speed <= a.speed);
        prop_assert!(b.torque >= a.torque);
    }

    #[test]
    fn check_margin_is_capacity_over_requirement_minus_one(req in 0.001f64..1e6, cap in 0.0f64..1e6) {
        let c = concepts::Check::new(CheckKind::Power, req, cap);
        prop_assert!((c.margin.unwrap() - (cap / req - 1.0)).abs() < 1e-12);
        prop_assert_eq!(c.pass, c.margin.unwrap() >= 0.0);
    }
}

// ------------------------------------------------------------------ CLI and JSON contracts

#[test]
fn concepts_json_contract() {
    let (code, out, err) = run_thesis(&["concepts", "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let list = v["concepts"].as_array().unwrap();
    assert_eq!(list.len(), 3);
    let names: Vec<&str> = list.iter().map(|c| c["name"].as_str().unwrap()).collect();
    assert_eq!(names, ["PDM tool", "Swivel sub", "Rotating IRN"]);
    for c in list {
        for k in [
            "added_seconds_per_connection",
            "connections_per_trip",
            "added_hours_per_trip",
            "added_cost_per_trip_usd",
        ] {
            assert!(c[k].is_number(), "{k} in {c}");
        }
        for ch in c["checks"].as_array().unwrap() {
            for k in ["name", "requirement", "capacity", "unit", "margin", "pass"] {
                assert!(ch.get(k).is_some(), "{k} in {ch}");
            }
        }
    }
    // each concept's own numbers live under its entry
    assert_eq!(v["concepts"][1]["detail"]["kind"], "swivel_sub");
    assert_eq!(v["concepts"][1]["detail"]["subs"], 491);
}

#[test]
fn pump_size_json_contract_fixed_stack_and_search() {
    let erd = erd_path();
    let (code, out, err) = run(&["pump-size", &erd, "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    for k in [
        "motors",
        "arrangement",
        "gear_ratio",
        "output_torque_nm",
        "output_rpm",
        "motor_flow_m3_s",
        "total_flow_m3_s",
        "standpipe_pressure_pa",
        "pumps",
        "liner_m",
        "spm",
        "pump_flow_m3_s",
        "power_w",
        "feasible",
        "limiting_factor",
    ] {
        assert!(v.get(k).is_some(), "missing {k}");
    }
    assert_eq!(v["motors"], 3);
    assert_eq!(v["arrangement"], "parallel");
    assert_eq!(v["pumps"], 2);
    assert!((v["output_torque_nm"].as_f64().unwrap() - 64_800.0).abs() < 1e-6);
    // 6.75 in × 0.0254 m/in = 0.17145 m
    assert!((v["liner_m"].as_f64().unwrap() - 6.75 * M_PER_IN).abs() < 1e-12);
    // --motors/--ratio/--flow override the file: 2 motors at 250 gpm on 3:1
    let (code, out, _) = run(&[
        "pump-size",
        &erd,
        "--motors",
        "2",
        "--ratio",
        "3",
        "--flow",
        "250 gpm",
        "--json",
    ]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!((v["output_torque_nm"].as_f64().unwrap() - 2.0 * 5400.0 * 3.0).abs() < 1e-6);
    assert!((v["total_flow_m3_s"].as_f64().unwrap() - 500.0 * GPM).abs() < 1e-12);
    // the base case: a search, infeasible, power
    let (code, out, _) = run_thesis(&["pump-size", "--json"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["feasible"], false);
    assert_eq!(v["search_limiting_factor"], "power");
    assert_eq!(v["feasible_count"], 0);
}

#[test]
fn human_output_and_catalog_listing() {
    let (code, out, _) = run_thesis(&["concepts"]);
    assert_eq!(code, 0);
    assert!(
        out.contains("Swivel sub") && out.contains("491 subs") && out.contains("power"),
        "{out}"
    );
    let (code, out, _) = run_thesis(&["pump-size"]);
    assert_eq!(code, 0);
    assert!(
        out.contains("Nothing is feasible") && out.contains("power check"),
        "{out}"
    );
    let (code, out, _) = run(&["catalog", "motors"]);
    assert_eq!(code, 0);
    assert!(out.contains(DURAMAX) && out.contains("5400") && out.contains("0.270"));
    let (code, out, _) = run(&["catalog", "pumps"]);
    assert_eq!(code, 0);
    assert!(out.contains("NOV 12-P-160") && out.contains("5.576") && out.contains("3690"));
    let (code, out, _) = run(&["catalog", "pumps", "--json"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v[0]["liners"].as_array().unwrap().len(), 10);
}

#[test]
fn init_writes_catalogues_and_a_user_motor_can_be_added() {
    let root = scratch("concepts-init");
    let dir = root.join("init");
    let (code, _, err) = run(&["init", dir.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let motors = dir.join("catalog/motors.ron");
    assert!(
        motors.exists()
            && dir.join("catalog/pumps.ron").exists()
            && dir.join("erd-8km.ron").exists()
    );
    // add a user motor: a copy of the DuraMax entry under a new name, twice the torque
    let text = std::fs::read_to_string(&motors).unwrap();
    let start = text
        .find("        (\n            name: \"Ultra XL/VS 4 3/4 DuraMax\"")
        .unwrap();
    let end = start + text[start..].find("\n        ),\n").unwrap() + "\n        ),\n".len();
    let entry = text[start..end]
        .replace("Ultra XL/VS 4 3/4 DuraMax", "My motor")
        .replace("\"5400 N*m\"", "\"10800 N*m\"");
    let edited = format!("{}{}{}", &text[..end], entry, &text[end..]);
    std::fs::write(&motors, edited).unwrap();
    let (code, out, err) = run(&[
        "catalog",
        "motors",
        "--motor-catalog",
        motors.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("My motor") && out.contains("10800"));
    let (code, out, err) = run(&[
        "pump-size",
        "--motor-catalog",
        motors.to_str().unwrap(),
        "--motor",
        "My motor",
        "--motors",
        "1",
        "--ratio",
        "2",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!((v["output_torque_nm"].as_f64().unwrap() - 21_600.0).abs() < 1e-6);
}

// ------------------------------------------------------------------ bad input

fn fails_with(args: &[&str], needles: &[&str]) {
    let (code, out, err) = run(args);
    assert_eq!(code, 1, "{args:?}: stdout {out} stderr {err}");
    assert!(out.is_empty(), "{args:?} printed {out}");
    for n in needles {
        assert!(err.contains(n), "{args:?}: `{n}` not in: {err}");
    }
}

#[test]
fn motor_with_zero_rev_per_gal_is_rejected() {
    let bad = MOTORS_RON.replacen(
        "speed_to_flow: \"0.27 rev/gal\"",
        "speed_to_flow: \"0 rev/gal\"",
        1,
    );
    let e = parse_motors(&bad, "motors.ron").unwrap_err().to_string();
    assert!(
        e.contains("motors.0.speed_to_flow")
            && e.contains("0 rev/gal")
            && e.contains("greater than zero"),
        "{e}"
    );
    let dir = scratch_with("bad-motor", &[("motors.ron", &bad)]);
    let p = dir.join("motors.ron");
    fails_with(
        &["catalog", "motors", "--motor-catalog", p.to_str().unwrap()],
        &["speed_to_flow", "0 rev/gal"],
    );
    fails_with(
        &["concepts", "--motor-catalog", p.to_str().unwrap()],
        &["speed_to_flow"],
    );
}

#[test]
fn flow_outside_the_motor_range_is_an_error() {
    // documented: an error, not a clamp (the data sheet says nothing outside 105–315 gpm)
    fails_with(
        &[
            "pump-size",
            "--motors",
            "3",
            "--ratio",
            "4",
            "--flow",
            "400 gpm",
        ],
        &["--flow", "400 gpm", "105 to 315 gpm"],
    );
    fails_with(
        &["pump-size", "--flow", "50 gpm"],
        &["--flow", "50 gpm", "flow range"],
    );
    fails_with(
        &[
            "pump-size",
            "--motors",
            "3",
            "--ratio",
            "4",
            "--flow",
            "300 psi",
        ],
        &["--flow", "flow rate"],
    );
}

#[test]
fn liner_not_in_the_pump_table_is_an_error() {
    fails_with(
        &[
            "pump-size",
            "--motors",
            "3",
            "--ratio",
            "4",
            "--liner",
            "6.6 in",
        ],
        &["liner", "6.600 in", "7.25, 7, 6.75"],
    );
    fails_with(
        &["concepts", "--set", "concepts.pdm_tool.liner=\"8 in\""],
        &["liner", "8.000 in"],
    );
}

#[test]
fn gear_ratio_below_one_and_bad_efficiency_are_errors() {
    fails_with(
        &["pump-size", "--motors", "3", "--ratio", "0.5"],
        &["--ratio", "0.5", "[1, 100]"],
    );
    fails_with(
        &[
            "concepts",
            "--set",
            "concepts.pdm_tool.gear_ratio=0.8",
            "--set",
            "concepts.pdm_tool.motors=3",
        ],
        &["concepts.pdm_tool.gear_ratio", "0.8", "[1, 100]"],
    );
    fails_with(
        &["pump-size", "--efficiency", "1.2"],
        &["--efficiency", "1.2", "(0, 1]"],
    );
    fails_with(
        &["concepts", "--set", "concepts.pdm_tool.gear_efficiency=0"],
        &["concepts.pdm_tool.gear_efficiency", "(0, 1]"],
    );
    fails_with(
        &["pump-size", "--motors", "3"],
        &["both --motors N and --ratio I"],
    );
    fails_with(
        &["pump-size", "--motors", "0", "--ratio", "2"],
        &["--motors", "[1, 64]"],
    );
}

#[test]
fn negative_rig_rate_and_other_bad_settings_are_errors() {
    fails_with(
        &[
            "concepts",
            "--set",
            "concepts.connection.rig_rate_usd_per_day=-5",
        ],
        &["concepts.connection.rig_rate_usd_per_day", "-5", "USD/day"],
    );
    fails_with(
        &[
            "concepts",
            "--set",
            "concepts.connection.stand_length=\"-30 ft\"",
        ],
        &["concepts.connection.stand_length", "-30 ft"],
    );
    fails_with(
        &[
            "concepts",
            "--set",
            "concepts.pdm_tool.install_depth=\"9000 m\"",
        ],
        &["concepts.pdm_tool.install_depth", "deeper than the string"],
    );
    fails_with(
        &[
            "concepts",
            "--set",
            "concepts.pdm_tool.motor=\"Nope\"",
            "--set",
            "concepts.pdm_tool.motors=2",
            "--set",
            "concepts.pdm_tool.gear_ratio=2",
        ],
        &["no motor `Nope`", "Ultra XL/VS"],
    );
    fails_with(
        &["concepts", "--set", "concepts.breakout_fraction=0"],
        &["concepts.breakout_fraction"],
    );
    fails_with(&["concepts", "--set", "concepts.bogus=1"], &["bogus"]);
}

#[test]
fn speed_envelope_over_the_slip_interval() {
    // Section 5.3.2 / Table 5: the minimum RPM falls as the string gets longer, so the
    // shallowest connections of the interval need the most speed. The envelope samples the bit
    // depths from the end of the build (2,200 m) to TD; its maximum is at the shallow end.
    let study = thesis_study(&[]);
    let mech = stickslip::mechanics::analyse(&study).unwrap();
    let r = concepts::evaluate(&study, &mech).unwrap();
    let e = &r.speed_envelope;
    assert_eq!(e.samples.len(), concepts::ENVELOPE_SAMPLES);
    assert!(
        close(e.samples[0].md_m, 2200.0, 1e-6)
            && close(e.samples.last().unwrap().md_m, 5486.4, 1e-9)
    );
    let at_eob = stickslip::mechanics::analyse(&study.with_total_depth(2200.0).unwrap())
        .unwrap()
        .windows
        .t1
        .min_rpm
        .unwrap();
    assert!(close(e.max_rpm.unwrap(), at_eob, 1e-12));
    assert!(close(e.at_md_m.unwrap(), 2200.0, 1e-6));
    assert!(at_eob > 1.3 * mech.windows.t1.min_rpm.unwrap(), "{at_eob}");
    // the default basis is the study's TD (the thesis's), and the note says what it misses
    assert!(close(
        r.requirements.required_rpm,
        mech.windows.t1.min_rpm.unwrap(),
        1e-12
    ));
    assert!(r
        .findings
        .iter()
        .any(|f| matches!(f, concepts::ConceptFinding::SizedForTotalDepthOnly { .. })));
    // with the interval basis every concept is sized for the envelope
    let study_i = thesis_study(&["concepts.requirement_basis=interval"]);
    let ri = concepts::evaluate(&study_i, &mech).unwrap();
    assert!(close(ri.requirements.required_rpm, at_eob, 1e-12));
    assert!(close(
        ri.rotating_irn().unwrap().operating_rpm,
        at_eob,
        1e-12
    ));
    // power pairs each depth's torque with its own speed: the largest of T(L)·n(L) over the
    // samples, below the envelope product T(TD)·n(EOB)
    let by_hand = e
        .samples
        .iter()
        .filter_map(|s| s.min_rpm_t1.map(|n| s.torque_nm * n * RPM / 1e3))
        .fold(0.0, f64::max);
    assert!(close(ri.requirements.power_w / 1e3, by_hand, 1e-12));
    assert!(close(e.max_power_w.unwrap() / 1e3, by_hand, 1e-12));
    assert!(ri.requirements.power_w / 1e3 < mech.surface_torque_nm * at_eob * RPM / 1e3);
    let (code, out, err) = run_thesis(&[
        "pump-size",
        "--set",
        "concepts.requirement_basis=interval",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(close(v["required_rpm"].as_f64().unwrap(), at_eob, 1e-9));
}

#[test]
fn survey_wells_work_a_slant_well_has_contact_from_the_surface() {
    // A straight 60° slant from the surface (survey) touches the wall everywhere: the slip
    // interval starts at 0 m; 2,000 m of 9.144 m stands is 219 subs (2000/9.144 = 218.7).
    let dir = scratch_with(
        "concepts-slant",
        &[("slant.csv", "md,inc,azi\n0,60,45\n2000,60,45\n")],
    );
    let study = input::load_text(
        THESIS_BASE,
        "slant",
        Some(dir.to_path_buf()),
        &["well=Survey(file: \"slant.csv\")".to_string()],
    )
    .unwrap()
    .study;
    let mech = stickslip::mechanics::analyse(&study).unwrap();
    let r = concepts::evaluate(&study, &mech).unwrap();
    assert_eq!(r.interval.top_md_m, 0.0);
    // x_crit by hand (eq. 5.17): μ·sin 60°·Σ w_b·L / (E·A_DP/L) with the base string (91.44 m
    // of DC at 174.11 kg/m, 1908.56 m of DP at 32.59 kg/m, buoyancy 0.82):
    // 0.18 × 0.866 × (128.1 + 500.3) kN / (200 GPa × 0.0037607 m² / 2000 m) = 97.9 kN / 376.1 kN/m
    // = 0.260 m < 2A = 3 m, so the interval runs to TD
    assert_eq!(r.interval.bottom_from, IntervalEnd::TotalDepth);
    assert!(
        close(mech.critical_displacement_m, 0.2604, 0.002),
        "{}",
        mech.critical_displacement_m
    );
    assert_eq!(r.swivel_sub().unwrap().subs, 219);
    assert!(!r.speed_envelope.samples.is_empty());
}

#[test]
fn metric_units_print_bar_and_litres_per_minute() {
    // the Norwegian shelf's units: flow in l/min (1 m³/s = 60,000 l/min), pressure in bar
    // (1 bar = 1e5 Pa), beside the SI numbers of --json
    let (code, json, err) = run_thesis(&["pump-size", "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    let flow = v["total_flow_m3_s"].as_f64().unwrap() * 60_000.0;
    let standpipe = v["standpipe_pressure_pa"].as_f64().unwrap() / 1e5;
    let (code, text, err) = run_thesis(&["pump-size", "--units", "metric"]);
    assert_eq!(code, 0, "{err}");
    let flow_shown = format!("{flow:.0} l/min total");
    let standpipe_shown = format!("standpipe {standpipe:.1} bar");
    assert!(text.contains(&flow_shown), "no {flow_shown:?} in\n{text}");
    assert!(
        text.contains(&standpipe_shown),
        "no {standpipe_shown:?} in\n{text}"
    );
    // and no oilfield unit comes first
    assert!(!text.contains(" gpm total"), "{text}");
}
