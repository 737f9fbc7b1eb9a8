//! `stickslip envelope`: the operating envelope per bit depth. The simulated requirement
//! against plain `simulate` runs with the study's own elements, the resonance bands against
//! `vibration` at the same string length, the off-bottom natural frequencies against the
//! closed form, the pressure limit against a hand Bingham calculation, the surrogate of the
//! heave-limit curve against full simulation, a study no concept can serve, a study that
//! needs no rotation, and the JSON contract.

use std::f64::consts::PI;

use serde_json::Value;

use crate::util::{scratch, stickslip, stickslip_in};

/// The thesis base case's file: the tests here compare with runs on it.
const THESIS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/concepts/thesis-base.ron");
use stickslip::input::{self, Source};
use stickslip::results::operating_envelope::{
    self as envelope, pressure, search::Runner, LimitedBy, OperatingEnvelope, Pattern, Status,
};

/// The envelope of the embedded study with `overrides`.
fn envelope_of(overrides: &[&str]) -> OperatingEnvelope {
    let overrides: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    let loaded = input::load(Source::Thesis, &overrides).unwrap();
    let study = &loaded.study;
    let mech = stickslip::mechanics::analyse(study).unwrap();
    let concepts = stickslip::concepts::evaluate(study, &mech).unwrap();
    envelope::run(study, &mech, &concepts, &|_| {}).unwrap()
}

/// The envelope of a study file's text.
fn envelope_of_text(text: &str) -> OperatingEnvelope {
    let loaded = input::load_text(text, "test.ron", None, &[]).unwrap();
    let study = &loaded.study;
    let mech = stickslip::mechanics::analyse(study).unwrap();
    let concepts = stickslip::concepts::evaluate(study, &mech).unwrap();
    envelope::run(study, &mech, &concepts, &|_| {}).unwrap()
}

/// The base case coarsened for a test: bit depths 1000, 3500 m and TD (18,000 ft), speeds
/// scanned every 20 rpm to 200 rpm, refined to 5 rpm.
const COARSE: &[&str] = &[
    "envelope.step=\"2500 m\"",
    "envelope.rpm_max=\"200 rpm\"",
    "envelope.rpm_scan_step=\"20 rpm\"",
    "envelope.rpm_resolution=\"5 rpm\"",
    "envelope.heave_resolution=\"0.25 m\"",
];

fn base_coarse() -> &'static OperatingEnvelope {
    static E: std::sync::OnceLock<OperatingEnvelope> = std::sync::OnceLock::new();
    E.get_or_init(|| envelope_of(COARSE))
}

/// `stickslip simulate --json` with 10 m elements (five times finer than the simulator's
/// default, fifty times finer than the envelope's search) at bit depth `md_m`,
/// rotation `rotation` at `rpm`, over the envelope's connection (120 s): the axial slips.
fn plain_simulate_slips(md_m: f64, rotation: &str, rpm: f64) -> u64 {
    let (code, out, err) = stickslip(&[
        "simulate",
        THESIS,
        "--set",
        &format!("well.total_depth=\"{md_m} m\""),
        "--set",
        "simulation.element_length=\"10 m\"",
        "--rpm",
        &format!("{rpm}"),
        "--rotation",
        rotation,
        "--duration",
        "120 s",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(
        v["element_length_m"].as_f64().map(|l| l <= 10.0 + 1e-9),
        Some(true)
    );
    v["axial_slips"].as_u64().unwrap()
}

#[test]
fn the_simulated_requirement_holds_in_plain_simulate_runs_at_two_depths() {
    // the envelope searches on the RPM sweep's coarse elements (100 m, the collars as one);
    // plain `simulate` runs with 10 m elements must agree at the answer: no slip
    // at min_rpm and one resolution above it, a slip just below it
    let e = base_coarse();
    let res = e.rpm_resolution;
    let mut checked = 0;
    let mut jobs = Vec::new();
    for d in e.depths.iter().filter(|d| d.bit_md_m > 3000.0) {
        for p in &d.patterns {
            let rotation = match p.pattern {
                Pattern::Continuous => "constant".to_string(),
                Pattern::StopRestore { stop_s } => format!("stop:{stop_s}s@msl"),
                _ => continue,
            };
            assert_eq!(p.status, Status::Found, "{} at {} m", p.name, d.bit_md_m);
            let min = p.min_rpm.unwrap();
            let below = p.slipping_below_rpm.unwrap();
            assert!(min - below <= res + 1e-9, "{below} … {min}");
            jobs.push((d.bit_md_m, rotation.clone(), min, 0));
            jobs.push((d.bit_md_m, rotation.clone(), min + res, 0));
            jobs.push((d.bit_md_m, rotation, below, 1));
            checked += 1;
        }
    }
    assert_eq!(checked, 4, "two depths × continuous and stop-and-restore");
    let results: Vec<(String, bool)> = std::thread::scope(|s| {
        let handles: Vec<_> = jobs
            .iter()
            .map(|(md, rotation, rpm, want)| {
                s.spawn(move || {
                    let slips = plain_simulate_slips(*md, rotation, *rpm);
                    (
                        format!("{md} m, {rotation} at {rpm} rpm: {slips} slips"),
                        (slips > 0) == (*want > 0),
                    )
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for (what, ok) in &results {
        assert!(ok, "{what} (all: {results:?})");
    }
}

#[test]
fn the_need_rises_with_depth_unlike_eq_5_30() {
    // the issue's check with the product's commands: continuous rotation needs less at
    // 3500 m than at TD, while eq. 5.30 asks more of the shorter string
    let e = base_coarse();
    let at = |md: f64| {
        e.depths
            .iter()
            .find(|d| (d.bit_md_m - md).abs() < 1.0)
            .unwrap()
    };
    let (mid, td) = (at(3500.0), at(18000.0 * 0.3048));
    let need = |d: &envelope::DepthEnvelope| {
        d.patterns
            .iter()
            .find(|p| p.name == "continuous")
            .and_then(|p| p.min_rpm)
            .unwrap()
    };
    assert!(need(mid) < need(td), "{} vs {}", need(mid), need(td));
    assert!(mid.quasi_static_rpm.unwrap() > td.quasi_static_rpm.unwrap());
    // eq. 5.30 at TD is the mechanics core's 141 rpm (thesis Table 4: 141 rpm)
    assert!((td.quasi_static_rpm.unwrap() - 141.0).abs() < 1.0);
    // the kick-off point: a vertical string, no wall contact, nothing to hold
    let kop = &e.depths[0];
    assert!((kop.bit_md_m - 1000.0).abs() < 1e-9);
    assert!(kop.patterns.iter().all(|p| p.status == Status::NoneNeeded));
}

#[test]
fn the_bands_at_a_depth_are_those_of_vibration_at_that_length() {
    let e = base_coarse();
    let d = e
        .depths
        .iter()
        .find(|d| (d.bit_md_m - 3500.0).abs() < 1.0)
        .unwrap();
    let (code, out, err) = stickslip(&[
        "vibration",
        THESIS,
        "--json",
        "--set",
        "well.total_depth=\"3500 m\"",
        "--set",
        "vibration.bit=FreeWithBhaInertia",
        "--set",
        "vibration.excitations_per_rotation=1",
        "--set",
        "vibration.rpm_max=200",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    let bands: Vec<[f64; 2]> = v["resonance_bands"]
        .as_array()
        .unwrap()
        .iter()
        .map(|b| {
            [
                b["from_rpm"].as_f64().unwrap(),
                b["to_rpm"].as_f64().unwrap(),
            ]
        })
        .collect();
    assert!(bands.len() >= 3, "{bands:?}");
    assert_eq!(bands.len(), d.resonance_bands_rpm.len());
    for (a, b) in bands.iter().zip(&d.resonance_bands_rpm) {
        assert!(
            (a[0] - b[0]).abs() < 1e-9 && (a[1] - b[1]).abs() < 1e-9,
            "{a:?} vs {b:?}"
        );
    }
}

/// A vertical well of `td` with one section of 5.5 in × 4.778 in pipe, 1400 kg/m³ mud, the
/// regular heave `heave`, and the sections `more`.
fn vertical(td: &str, heave: &str, more: &str) -> String {
    format!(
        r#"Study(
    name: "Vertical well",
    well: JShape(kick_off: "{td}", build_rate: "0 deg/30 m", sail_angle: "0 deg", total_depth: "{td}"),
    string: [(name: "DP", length: "rest", od: "5.5 in", id: "4.778 in", weight: "32.59 kg/m", contact_od: "5.5 in")],
    steel: (youngs_modulus: "200 GPa", shear_modulus: "79.3 GPa", density: "7850 kg/m3"),
    friction: 0.18,
    mud_density: "1400 kg/m3",
    step: "1 m",
    heave: {heave},
    restore_fraction: 0.666667,
    {more}
)
"#
    )
}

#[test]
fn off_bottom_natural_frequencies_of_a_uniform_string_against_the_closed_form() {
    // One uniform section, top fixed, bit free with a lumped BHA inertia I_b. With
    // θ = sin(κ(L − x)) the bit condition I_b·θ_tt(0) = J·G·θ_x(0) gives
    // ω²·I_b·sin κL = J·G·κ·cos κL, and with ω = κ·c, c² = G/ρ:  κL·tan κL = ρ·J·L / I_b.
    let (l, ib) = (2000.0_f64, 400.0_f64);
    let text = vertical(
        "2000 m",
        r#"(height: "3 m", period: "12 s")"#,
        r#"vibration: (excitations_per_rotation: 0.25, top_inertia: "0 kg*m^2", top_stiffness: "0 N*m/rad", top_fixed: true, bit: FreeWithBhaInertia, bha_inertia: "400 kg*m^2", rpm_max: 300),
    envelope: (step: "1000 m", rpm_max: "300 rpm"),"#,
    );
    let e = envelope_of_text(&text);
    let td = e.depths.last().unwrap();
    assert!((td.bit_md_m - l).abs() < 1e-9);
    // the closed form, solved here by bisection on each branch of tan
    let (od, id): (f64, f64) = (5.5 * 0.0254, 4.778 * 0.0254);
    let j = PI / 32.0 * (od.powi(4) - id.powi(4));
    let c = (79.3e9_f64 / 7850.0).sqrt();
    let ratio = 7850.0 * j * l / ib;
    let root = |n: usize| {
        let (mut a, mut b) = (
            (n - 1) as f64 * PI + 1e-12,
            (n - 1) as f64 * PI + PI / 2.0 - 1e-12,
        );
        for _ in 0..200 {
            let m = 0.5 * (a + b);
            if m * m.tan() < ratio {
                a = m;
            } else {
                b = m;
            }
        }
        0.5 * (a + b)
    };
    // the envelope's bands are mode × (1 ± 10 %) at one excitation per turn: their centres
    // are the modes in rpm, 60·f
    let fe = e.excitations_per_rotation;
    assert_eq!(fe, 1.0);
    for n in 1..=3 {
        let beta = root(n);
        assert!((beta * beta.tan() / ratio - 1.0).abs() < 1e-9);
        let rpm = beta * c / (2.0 * PI * l) * 60.0 / fe;
        let band = td.resonance_bands_rpm[n - 1];
        let centre = 0.5 * (band[0] + band[1]);
        assert!(
            (centre / rpm - 1.0).abs() < 1e-7,
            "mode {n}: {centre} rpm against the closed form's {rpm} rpm"
        );
        assert!((band[1] / band[0] - 1.1 / 0.9).abs() < 1e-9);
    }
}

#[test]
fn a_vertical_string_needs_no_rotation_at_any_depth() {
    // no wall contact: no drag, no axial slip, nothing for any concept to do
    let text = vertical(
        "2000 m",
        r#"(height: "3 m", period: "12 s")"#,
        r#"concepts: (interval_top: "500 m"),
    envelope: (step: "500 m"),"#,
    );
    let e = envelope_of_text(&text);
    assert_eq!(
        e.depths.iter().map(|d| d.bit_md_m).collect::<Vec<_>>(),
        vec![500.0, 1000.0, 1500.0, 2000.0]
    );
    for d in &e.depths {
        assert_eq!(d.quasi_static_rpm, None);
        for p in &d.patterns {
            assert_eq!(p.status, Status::NoneNeeded, "{} at {}", p.name, d.bit_md_m);
            assert_eq!(p.min_rpm, None);
        }
        for c in &d.concepts {
            assert!(c.meets_requirement, "{}", c.name);
            assert!(c.heave_limit_capped && c.max_heave_m >= e.heave_search_max_m - 1e-9);
        }
        assert_eq!(
            d.no_rotation_operability,
            1.0_f64.min(d.no_rotation_operability)
        );
    }
    // the site's sea states are all operable without rotation, so nothing is gained
    let o = &e.operability;
    assert!(
        (o.no_rotation.trip - 1.0).abs() < 1e-9,
        "{}",
        o.no_rotation.trip
    );
    for c in &o.concepts {
        assert!(c.events_avoided_per_well.abs() < 1e-9);
    }
    // and the summary has no speed to quote and no concept to choose
    let sm = &e.summary;
    assert_eq!(sm.quasi_static_rpm_range, None);
    assert_eq!(sm.quasi_static_rpm_at_td, None);
    assert!(sm
        .patterns
        .iter()
        .all(|p| p.status == Status::NoneNeeded && p.required_rpm.is_none()));
    assert_eq!(sm.best_concept, None);
    assert!(sm.concepts.iter().all(|c| c.serves_every_depth));
    let text =
        stickslip::present::operating_envelope::answer(&e, stickslip::present::UnitSystem::Si);
    assert!(
        text.iter().any(|s| s.contains("no concept avoids")),
        "{text:?}"
    );
}

#[test]
fn the_summary_reads_the_depths_over_the_trip() {
    // the numbers the executive summary quotes: each pattern's highest requirement over the
    // depths, eq. 5.30 at TD and its range, and the concept that avoids the most events
    let e = base_coarse();
    let sm = &e.summary;
    for ps in &sm.patterns {
        let found: Vec<(f64, f64)> = e
            .depths
            .iter()
            .filter_map(|d| {
                let p = d.patterns.iter().find(|p| p.name == ps.name)?;
                p.min_rpm.map(|r| (r, d.bit_md_m))
            })
            .collect();
        let top = found
            .iter()
            .copied()
            .fold(None::<(f64, f64)>, |m, x| match m {
                Some(m) if m.0 >= x.0 => Some(m),
                _ => Some(x),
            });
        assert_eq!(ps.required_rpm, top.map(|t| t.0), "{}", ps.name);
        assert_eq!(ps.required_at_md_m, top.map(|t| t.1), "{}", ps.name);
        assert_eq!(
            ps.status,
            if top.is_some() {
                Status::Found
            } else {
                Status::NoneNeeded
            }
        );
    }
    assert_eq!(
        sm.patterns
            .iter()
            .map(|p| p.name.as_str())
            .collect::<Vec<_>>(),
        ["downhole", "stop_restore", "continuous"]
    );
    let td = e.depths.last().unwrap();
    assert_eq!(sm.quasi_static_rpm_at_td, td.quasi_static_rpm);
    let [lo, hi] = sm.quasi_static_rpm_range.unwrap();
    assert!(lo <= td.quasi_static_rpm.unwrap() && td.quasi_static_rpm.unwrap() <= hi);
    // the best concept avoids no fewer events than any other
    let best = sm.best_concept.as_deref().unwrap();
    let of = |n: &str| {
        e.operability
            .concepts
            .iter()
            .find(|c| c.name == n)
            .unwrap()
            .events_avoided_per_well
    };
    for c in &e.operability.concepts {
        assert!(
            of(best) >= c.events_avoided_per_well - 1e-9,
            "{best} vs {}",
            c.name
        );
    }
    let bc = sm.concepts.iter().find(|c| c.name == best).unwrap();
    let bp = sm.patterns.iter().find(|p| p.name == bc.pattern).unwrap();
    assert_eq!(sm.best_concept_required_rpm, bp.required_rpm);
    // a concept short somewhere says where
    for c in &sm.concepts {
        assert_eq!(c.serves_every_depth, c.short_at_md_m.is_empty());
        for md in &c.short_at_md_m {
            let d = e.depths.iter().find(|d| d.bit_md_m == *md).unwrap();
            let at = d.concepts.iter().find(|k| k.name == c.name).unwrap();
            assert!(!at.meets_requirement || !at.torsion_pass);
        }
    }
    // no window in the base case: nothing to quote
    assert_eq!(sm.bhp_limit_heave_m, None);
}

#[test]
fn the_steady_pressure_limit_against_a_hand_bingham_calculation() {
    // 2000 m vertical, 5.5 in closed pipe in an 8.5 in hole to TD, 1400 kg/m³, PV 100 cP,
    // YP 15 lbf/100 ft², fracture 1.47 sg at the bottom (TVD 2000 m), no pore pressure given.
    let text = vertical(
        "2000 m",
        r#"(height: "3 m", period: "12 s")"#,
        r#"hydraulics: (hole: [(to: "2000 m", diameter: "8.5 in")], plastic_viscosity: "100 cP", yield_point: "15 lbf/100ft2", pipe_end: Closed, fracture_pressure: "1.47 sg"),
    concepts: (interval_top: "1000 m"),
    envelope: (step: "1000 m"),"#,
    );
    let e = envelope_of_text(&text);
    assert_eq!(e.depths.len(), 2);
    let g: f64 = 9.81;
    // the window at the bottom of the hole: fracture − static BHP = (1470 − 1400)·g·2000
    let margin = (1470.0 - 1400.0) * g * 2000.0;
    assert!((margin - 1_373_400.0).abs() < 1e-6);
    // Burkhardt: K_c = −1/(2 ln α) − α²/(1 − α²), α = 5.5/8.5; closed end
    // v_a = v·(d²/(D² − d²) + K_c)
    let (d, dh) = (5.5_f64, 8.5_f64);
    let alpha = d / dh;
    let kc = -1.0 / (2.0 * alpha.ln()) - alpha * alpha / (1.0 - alpha * alpha);
    let per_speed = d * d / (dh * dh - d * d) + kc;
    // slot flow (Bourgoyne et al. 1986 eq. 4.77): dp/dL = 48·μp·v_a/Δ² + 6·τy/Δ, Δ = 3 in
    let gap = 3.0 * 0.0254;
    let (mu, tau) = (0.100, 15.0 * 0.478_802_589_803_358);
    // the heave H at the study's 12 s whose peak pipe speed π·H/T fills the margin with the
    // string of length L above the bit: L·(48·μ·v_a/Δ² + 6τ/Δ) = margin
    let limit = |length: f64| {
        let va = (margin / length - 6.0 * tau / gap) * gap * gap / (48.0 * mu);
        let v = va / per_speed;
        // laminar: Re = ρ·v_a·Δ/μ well below the Bingham critical (≥ 2100)
        assert!(1400.0 * va * gap / mu < 2100.0, "turbulent at {length} m");
        v * 12.0 / PI
    };
    // bit at TD: (686.70 − 565.52 Pa/m)·Δ²/(48·μp) = 0.146595 m/s, v = 0.127631 m/s, H =
    // 0.48751 m; bit at 1000 m: (1373.40 − 565.52)… = 0.977278 m/s, v = 0.850854 m/s, H =
    // 3.25002 m (the mud below the bit passes the pressure on to the bottom)
    let at_td = limit(2000.0);
    let at_1000 = limit(1000.0);
    assert!((at_td - 0.48751).abs() < 1e-4, "{at_td}");
    assert!((at_1000 - 3.25002).abs() < 1e-4, "{at_1000}");
    for (depth, want) in [(1000.0, at_1000), (2000.0, at_td)] {
        let row = e
            .depths
            .iter()
            .find(|r| (r.bit_md_m - depth).abs() < 1e-9)
            .unwrap();
        for p in &row.patterns {
            let got = p.steady_max_heave_m.unwrap();
            assert!(
                (got / want - 1.0).abs() < 2e-3,
                "{} at {depth} m: {got} m against {want} m by hand",
                p.name
            );
        }
        // the BHP limit caps every concept's heave at this depth
        let bhp = row.bhp_limit_heave_m.unwrap();
        for c in &row.concepts {
            assert!(c.max_heave_m <= bhp + 1e-9);
        }
    }
}

#[test]
fn a_study_where_no_concept_reaches_the_requirement() {
    // the rotating IRN and the swivel sub held to 20 and 40 rpm, the PDM tool geared 10:1,
    // below what the simulator needs from 3000 m down
    let e = envelope_of(&[
        "concepts.interval_top=\"3000 m\"",
        "envelope.step=\"2500 m\"",
        "envelope.rpm_max=\"160 rpm\"",
        "envelope.rpm_scan_step=\"40 rpm\"",
        "envelope.rpm_resolution=\"10 rpm\"",
        "envelope.heave_resolution=\"0.25 m\"",
        "concepts.rotating_irn.rkb_max_speed=\"20 rpm\"",
        "concepts.rotating_irn.top_drive_max_speed=\"40 rpm\"",
        "concepts.pdm_tool.motors=3",
        "concepts.pdm_tool.gear_ratio=10",
    ]);
    assert_eq!(e.depths.len(), 2);
    for d in &e.depths {
        for c in &d.concepts {
            assert!(
                c.deliverable_rpm <= 40.0 + 1e-9,
                "{}: {}",
                c.name,
                c.deliverable_rpm
            );
            let p = d.patterns.iter().find(|p| p.name == c.pattern).unwrap();
            assert_ne!(p.status, Status::NoneNeeded);
            if let Some(m) = p.min_rpm {
                assert!(m > c.deliverable_rpm);
            }
            assert!(!c.meets_requirement, "{} at {}", c.name, d.bit_md_m);
            assert_eq!(c.limited_by, LimitedBy::Capacity);
            // below the requirement the concept slips at the study's heave
            assert!(
                c.max_heave_m < e.heave_height_m,
                "{}: {}",
                c.name,
                c.max_heave_m
            );
        }
    }
    assert!(e
        .summary
        .concepts
        .iter()
        .all(|c| !c.serves_every_depth && c.short_at_md_m.len() == e.depths.len()));
    let text =
        stickslip::present::operating_envelope::answer(&e, stickslip::present::UnitSystem::Si);
    for name in ["PDM tool", "Swivel sub", "Rotating IRN"] {
        assert!(
            text.iter()
                .any(|s| s.starts_with(name) && s.contains("falls short at every depth")),
            "{text:?}"
        );
    }
}

#[test]
fn with_rotation_the_heave_limit_dips_near_twice_the_torsional_period() {
    // Why the heave-limit curve is simulated at every period and not scaled from one: at
    // 3500 m bit depth with continuous rotation at 75 rpm the limit at 10 s is a fraction of
    // those at 8 s and 12 s. The wall friction's torque is modulated twice per heave cycle
    // (the axial speed swings through zero), and 10 s is near twice the string's first
    // torsional period with the BHA off bottom.
    let overrides: Vec<String> = COARSE.iter().map(|s| s.to_string()).collect();
    let loaded = input::load(Source::Thesis, &overrides).unwrap();
    let md = 3500.0;
    let depth = envelope::depth_model(&loaded.study, md).unwrap();
    let cut = depth.cut.clone();
    let runner = Runner::new(vec![depth], 120.0, &|_| {});
    let limit = |period: f64| {
        runner
            .heave_limit(0, &Pattern::Continuous, 75.0, period, 3.0, None, 8.5, 0.25)
            .unwrap()
    };
    let (a, b, c) = (limit(8.0), limit(10.0), limit(12.0));
    assert!(
        b.max_heave_m < 0.5 * a.max_heave_m.min(c.max_heave_m),
        "8 s: {a:?}, 10 s: {b:?}, 12 s: {c:?}"
    );
    // the first torsional mode at that length, bit free (vibration::analysis, f_e = 1)
    let settings = envelope::vibration_settings(&cut);
    let string = stickslip::mechanics::vibration::analysis::torsional_string(
        &cut,
        &settings,
        &settings.damping.damping_n_s,
    )
    .unwrap();
    let (modes, _) = stickslip::mechanics::vibration::analysis::modes(&string, &settings);
    let t1 = 1.0 / modes[0].frequency_hz;
    // a uniform 3500 m string of c = √(G/ρ) would ring at 4L/c = 4.41 s; the collars' inertia
    // lengthens it
    assert!(t1 > 4.41, "{t1}");
    assert!(
        (2.0 * t1 - 10.0).abs() < 1.5,
        "twice the torsional period {} s",
        2.0 * t1
    );
}

#[test]
fn the_bhp_limit_over_periods_is_simulated_not_scaled() {
    // The transient pressure limit at other periods is simulated: it does not follow the
    // peak heave speed π·H/T as the steady answer does, because the mud's compressibility
    // weighs more against a shorter period. The vertical well of the hand calculation, bit at
    // TD: no wall contact, so every concept's heave limit is the BHP's.
    let text = vertical(
        "2000 m",
        r#"(height: "3 m", period: "12 s")"#,
        r#"hydraulics: (hole: [(to: "2000 m", diameter: "8.5 in")], plastic_viscosity: "100 cP", yield_point: "15 lbf/100ft2", pipe_end: Closed, fracture_pressure: "1.47 sg"),
    envelope: (step: "1000 m"),"#,
    );
    let e = envelope_of_text(&text);
    let td = e.depths.last().unwrap();
    // a concept whose heave limit is the pressure's (the rotating IRN's kelly bushing fails
    // its torque check against the make-up torque, so its capacity limits it first)
    let irn = td
        .concepts
        .iter()
        .find(|c| c.limited_by == LimitedBy::Pressure)
        .unwrap_or_else(|| panic!("no concept limited by pressure: {:?}", td.concepts));
    let loaded = input::load_text(&text, "test.ron", None, &[]).unwrap();
    let study = &loaded.study;
    let window = pressure::Window::of(study).unwrap();
    let depth = envelope::depth_model(study, 2000.0).unwrap();
    let model = pressure::steady_model(&depth.cut).unwrap();
    let h12 = td.bhp_limit_heave_m.unwrap();
    assert!((irn.max_heave_m - h12).abs() < 1e-12);
    let mut off = 0.0f64;
    for point in &irn.heave_limit_curve {
        let (t, curve) = (point[0], point[1]);
        let scaled = h12 * t / 12.0;
        let full = pressure::transient_limit(
            &depth,
            &model,
            &window,
            &Pattern::None,
            0.0,
            stickslip::domain::Wave {
                height: scaled.clamp(e.heave_resolution_m, e.heave_search_max_m),
                period: t,
            },
            e.duration_s,
            e.heave_search_max_m,
            e.heave_resolution_m,
        )
        .unwrap()
        .max_heave_m
        .unwrap_or(e.heave_search_max_m);
        assert!(
            (curve - full).abs() < 1e-9,
            "{t} s: curve {curve} m, full {full} m"
        );
        off = off.max((full / scaled - 1.0).abs());
    }
    // somewhere over the site's periods the heave-speed scaling would be off by over 10 %
    assert!(off > 0.1, "{off}");
}

#[test]
fn the_json_contract_of_stickslip_envelope() {
    let mut args = vec!["envelope", THESIS, "--json"];
    let sets: Vec<String> = COARSE.iter().map(|s| s.to_string()).collect();
    for s in &sets {
        args.push("--set");
        args.push(s);
    }
    let (code, out, err) = stickslip(&args);
    assert_eq!(code, 0, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    for key in ["heave_height_m", "heave_period_s", "rpm_resolution"] {
        assert!(v[key].is_number(), "{key}");
    }
    assert_eq!(v["rpm_resolution"].as_f64(), Some(5.0));
    let depths = v["depths"].as_array().unwrap();
    assert_eq!(depths.len(), 3);
    for d in depths {
        assert!(d["bit_md_m"].is_number());
        assert!(d["quasi_static_rpm"].is_number() || d["quasi_static_rpm"].is_null());
        for b in d["resonance_bands_rpm"].as_array().unwrap() {
            assert_eq!(b.as_array().unwrap().len(), 2);
        }
        for p in d["patterns"].as_array().unwrap() {
            assert!(p["name"].is_string());
            assert!(p["min_rpm"].is_number() || p["min_rpm"].is_null());
            let status = p["status"].as_str().unwrap();
            assert!(
                ["none_needed", "found", "not_reached"].contains(&status),
                "{status}"
            );
            assert!(p["max_heave_m"].is_number() || p["max_heave_m"].is_null());
        }
        let names: Vec<&str> = d["patterns"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| p["name"].as_str().unwrap())
            .collect();
        assert_eq!(names, ["none", "downhole", "stop_restore", "continuous"]);
        for c in d["concepts"].as_array().unwrap() {
            for key in ["name", "pattern", "limited_by"] {
                assert!(c[key].is_string(), "{key}");
            }
            assert!(["stick_slip", "pressure", "torsion", "capacity"]
                .contains(&c["limited_by"].as_str().unwrap()));
            assert!(c["deliverable_rpm"].is_number());
            assert!(c["meets_requirement"].is_boolean());
            assert!(c["bit_stuck_share"].is_number() || c["bit_stuck_share"].is_null());
            assert!(c["peak_bit_rpm"].is_number() || c["peak_bit_rpm"].is_null());
            assert!(c["max_heave_m"].is_number());
            let curve = c["heave_limit_curve"].as_array().unwrap();
            assert!(curve.len() >= 5);
            for point in curve {
                assert_eq!(point.as_array().unwrap().len(), 2);
            }
        }
    }
    // the JSON is the library's result; the text and the chart answer in the same numbers
    for key in ["patterns", "concepts"] {
        assert!(v["summary"][key].is_array(), "summary.{key}");
    }
    assert!(v["summary"]["best_concept"].is_string() || v["summary"]["best_concept"].is_null());
    let e = base_coarse();
    assert_eq!(serde_json::to_value(e).unwrap(), v);
    let loaded = input::load(Source::Thesis, &sets).unwrap();
    let text = stickslip::cli::envelope::render(&loaded, e, stickslip::present::UnitSystem::Si);
    assert!(
        text.contains("the operating envelope per bit depth"),
        "{text}"
    );
    // the base case needs rotation at its deeper depths: the text has a speed to show
    let needed: Vec<f64> = e
        .depths
        .iter()
        .filter_map(|d| {
            d.patterns
                .iter()
                .find(|p| p.name == "continuous")
                .unwrap()
                .min_rpm
        })
        .collect();
    assert!(!needed.is_empty(), "no depth needs a speed");
    for r in needed {
        assert!(text.contains(&format!("{r:.0} rpm")), "{r} not in {text}");
    }
    let charts =
        stickslip::present::operating_envelope::charts(e, stickslip::present::UnitSystem::Si);
    assert_eq!(charts.len(), 2);
    let svg = stickslip::present::operating_envelope::svg_document(&charts).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("surface speed [rpm]"));
    // --svg writes the same drawing
    let d = scratch("envelope-svg");
    let mut args: Vec<String> = vec![
        "envelope".into(),
        THESIS.into(),
        "--units".into(),
        "si".into(),
        "--svg".into(),
        "e.svg".into(),
    ];
    for s in &sets {
        args.push("--set".into());
        args.push(s.clone());
    }
    let (code, _, err) = stickslip_in(&args, &d);
    assert_eq!(code, 0, "{err}");
    assert_eq!(std::fs::read_to_string(d.join("e.svg")).unwrap(), svg);
    std::fs::remove_dir_all(&d).unwrap();
}
