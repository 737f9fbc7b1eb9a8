//! The mechanics core against the thesis (Skrettingland 2020, chapters 4–5, appendices H, K)
//! and against independent hand calculations.

use stickslip::domain::{Study, WindowMethod};
use stickslip::input;
use stickslip::mechanics::heave::WindowRegime;
use stickslip::mechanics::{self, analyse};
use stickslip::present::text::point_label;

use crate::util::{scratch_with, thesis_study, THESIS_BASE};

const FT: f64 = 0.3048;

/// The thesis base case, read from its file.
fn base() -> Study {
    thesis_study(&[])
}

/// The thesis base case with `--set` overrides.
fn with(sets: &[&str]) -> Study {
    thesis_study(sets)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Within `pct` percent, or within half the last printed digit of a rounded table value.
fn close_to_printed(ours: f64, printed: f64, pct: f64, half_digit: f64) -> bool {
    (ours - printed).abs() <= (pct / 100.0 * printed.abs()).max(half_digit + 1e-12)
}

#[test]
fn table_2_all_five_rows() {
    // Table 2 (thesis p. 18): MD, tension kN, torque kN·m, normal force N/m (above / below).
    // Tolerance ±0.5 % or half the last printed digit. The thesis quotes the EOB at 2201 m
    // because it uses ROC = 860 m; the 2 deg/30 m build rate gives 2200.0 m.
    let r = analyse(&base()).unwrap();
    let kp = |label: &str| {
        r.key_points
            .iter()
            .find(|p| point_label(&p.label) == label)
            .unwrap()
            .clone()
    };
    let rows = [
        ("Surface", 0.0, 904.1, 22.4, None, Some(0.0)),
        ("KOP", 1000.0, 642.3, 22.4, Some(0.0), Some(-747.0)),
        ("EOB", 2201.0, 338.6, 15.2, Some(-136.0), Some(258.0)),
        ("Top of BHA", 5395.0, 44.8, 2.0, Some(258.0), Some(1379.0)),
        ("TD", 5486.0, 0.0, 0.0, Some(1379.0), None),
    ];
    for (label, md, tension_kn, torque_knm, n_above, n_below) in rows {
        let p = kp(label);
        assert!((p.md_m - md).abs() <= 1.0, "{label} MD {}", p.md_m);
        assert!(
            close_to_printed(p.tension_n / 1e3, tension_kn, 0.5, 0.05),
            "{label} tension {}",
            p.tension_n
        );
        assert!(
            close_to_printed(p.torque_nm / 1e3, torque_knm, 0.5, 0.05),
            "{label} torque {}",
            p.torque_nm
        );
        // the surface has no element above it and the bit none below: both sides agree
        for (side, ours, thesis) in [
            ("above", p.normal_above_n_per_m, n_above),
            ("below", p.normal_below_n_per_m, n_below),
        ] {
            match (ours, thesis) {
                (Some(o), Some(t)) => assert!(
                    close_to_printed(o, t, 0.5, 0.5),
                    "{label} normal {side} {o} vs {t}"
                ),
                (None, None) => {}
                (o, t) => panic!("{label} normal {side}: ours {o:?}, Table 2 {t:?}"),
            }
        }
    }
}

#[test]
fn example_of_eqs_5_17_and_5_21() {
    // Section 5.2.1: k = 137,070 N/m, ΣR = 252,580 N, x_crit = 1.84 m; eq. 5.21 with
    // M_s = 22,432 N·m also gives 1.84 m. The thesis's ΣR counts the bit node's normal force
    // once more than the elements (an extra metre of collars, 0.18·1379 N = 248 N, see
    // appendix G), hence ±0.2 % on the drag.
    let r = analyse(&base()).unwrap();
    assert!(
        rel(r.axial_stiffness_n_per_m, 137_070.0) < 1e-4,
        "{}",
        r.axial_stiffness_n_per_m
    );
    assert!(rel(r.total_drag_n, 252_580.0) < 0.002, "{}", r.total_drag_n);
    assert!((r.critical_displacement_m - 1.84).abs() < 0.005);
    assert!((r.critical_displacement_torque_method_m - 1.84).abs() < 0.005);
    assert!(
        rel(r.surface_torque_nm, 22_432.0) < 0.002,
        "{}",
        r.surface_torque_nm
    );
    // same contact radius everywhere: eq. 5.21 equals eq. 5.17 exactly
    assert!(
        rel(
            r.critical_displacement_torque_method_m,
            r.critical_displacement_m
        ) < 1e-9
    );
    // Off-bottom rotation with static normal forces (no drag in the tension), against the
    // soft-string model written out in `soft_string.rs`: 18,317 N·m (the hoisting basis
    // above gives 22,443 N·m there), to the program's grid (2e-4)
    let well = crate::soft_string::thesis_string(80.0, 18_000.0 * FT);
    let (statik, hoisting) = (well.surface(false), well.surface(true));
    assert!((statik.torque - 18_317.0).abs() < 1.0, "{statik:?}");
    assert!(
        rel(r.surface_torque_rotating_nm, statik.torque) < 2e-4,
        "{} against {}",
        r.surface_torque_rotating_nm,
        statik.torque
    );
    assert!(
        rel(r.surface_torque_nm, hoisting.torque) < 2e-4,
        "{hoisting:?}"
    );
    assert!(rel(r.total_drag_n, hoisting.drag) < 2e-4, "{hoisting:?}");
    assert!(
        rel(r.surface_tension_hoist_n, hoisting.tension) < 2e-4,
        "{hoisting:?}"
    );
}

/// What the thesis's own scripts compute for a string of `length` [m]: appendix K's
/// `ForceCalc` (the appendix G discretisation with the twist of each element) and appendix H's
/// critical displacement `dL = TotalDrag/k`, written out line by line with the inputs of
/// appendix F. Its quirks are kept on purpose: the 1 m grid is laid from the bit (`MD_BIT:-1:0`,
/// so the top 0.4–0.8 m is missing), each node's element lies above it and carries the
/// section of its node (the metre straddling the top of the collars is drill pipe), the bit
/// node's normal force is an initial condition counted in the drag besides the elements, the
/// build steps its inclination by the build rate from the first node above the end of build
/// (EOB from ROC = 860 m), and each element's twist takes its top torque.
struct ThesisScript {
    /// Σ ΔL·T_i/(J·G) [rad], appendix K's `Twist`
    twist: f64,
    /// TotalDrag/k [m], appendix H's `dL`
    x_crit: f64,
    /// k = E·A_DP/TD [N/m]
    stiffness: f64,
}

fn thesis_script(length: f64) -> ThesisScript {
    use std::f64::consts::PI;
    let (bha_length, bha_w, bha_od, bha_id): (f64, f64, f64, f64) =
        (300.0 * FT, 174.11, 7.0 * 0.0254, 2.25 * 0.0254);
    let (dp_w, dp_od, dp_id, tjod): (f64, f64, f64, f64) =
        (32.59, 5.5 * 0.0254, 4.778 * 0.0254, 7.0 * 0.0254);
    let (e, g_steel) = (200e9, 79.3e9);
    let (vertical, roc) = (1000.0, 860.0);
    let bur = (2.0 / 360.0 * 2.0 * PI) / 30.0;
    let sail = 80.0 / 360.0 * 2.0 * PI;
    let (mu, b, g, dl) = (0.18, 0.82, 9.81, 1.0);
    let tangent = length - roc * sail - vertical;
    let j1 = PI / 32.0 * (bha_od.powi(4) - bha_id.powi(4));
    let j2 = PI / 32.0 * (dp_od.powi(4) - dp_id.powi(4));
    let md_kop = vertical;
    let md_eob = md_kop + roc * sail;
    let md_top_bha = md_eob + (tangent - bha_length).max(0.0);
    let md_bit = md_eob + tangent;
    // MDs = flip(MD_BIT:-IntLength:0)
    let n = (md_bit / dl).floor() as usize + 1;
    let mds: Vec<f64> = (0..n).rev().map(|k| md_bit - k as f64 * dl).collect();
    let mut normal = vec![1.0; n];
    let mut tension = vec![1.0; n];
    let mut torque = vec![1.0; n];
    let mut twist = vec![0.0; n];
    let mut inclination = vec![sail; n];
    normal[n - 1] = dl * bha_w * g * b * sail.sin();
    tension[n - 1] = 0.0; // −WOB
    torque[n - 1] = 0.0; // −TOB
    for i in (0..n - 1).rev() {
        let md = mds[i];
        if md >= md_top_bha && md < md_bit {
            let w = dl * bha_w * g * b;
            normal[i] = w * sail.sin();
            tension[i] = tension[i + 1] + w * (sail.cos() + mu * sail.sin());
            torque[i] = torque[i + 1] + mu * bha_od / 2.0 * normal[i].abs();
            twist[i] = dl * torque[i] / j1 / g_steel;
        } else if md < md_top_bha && md >= md_eob {
            let w = dl * dp_w * g * b;
            normal[i] = w * sail.sin();
            tension[i] = tension[i + 1] + w * (sail.cos() + mu * sail.sin());
            torque[i] = torque[i + 1] + mu * tjod / 2.0 * normal[i].abs();
            twist[i] = dl * torque[i] / j2 / g_steel;
        } else if md < md_eob && md >= md_kop {
            let w = dl * dp_w * g * b;
            inclination[i] = inclination[i + 1] - bur * dl;
            let mean = (inclination[i] + inclination[i + 1]) / 2.0;
            normal[i] = w * mean.sin() + tension[i + 1] * (inclination[i] - inclination[i + 1]);
            tension[i] = tension[i + 1] + w * mean.cos() + mu * normal[i].abs();
            torque[i] = torque[i + 1] + mu * tjod / 2.0 * normal[i].abs();
            twist[i] = dl * torque[i] / j2 / g_steel;
        } else {
            inclination[i] = 0.0;
            normal[i] = 0.0;
            tension[i] = tension[i + 1] + dl * dp_w * g * b;
            torque[i] = torque[i + 1];
            twist[i] = dl * torque[i] / j2 / g_steel;
        }
    }
    let total_drag: f64 = normal.iter().map(|n| mu * n.abs()).sum();
    let stiffness = e * PI * (dp_od * dp_od - dp_id * dp_id) / 4.0 / length;
    ThesisScript {
        twist: twist.iter().sum(),
        x_crit: total_drag / stiffness,
        stiffness,
    }
}

/// Table 5's lengths [ft] and its printed x_crit [m], T1 [s], T2 [s] (None = "No upper limit").
const TABLE_5: [(f64, f64, Option<f64>, Option<f64>); 9] = [
    (8000.0, 0.19, Some(0.30), Some(2.45)),
    (10000.0, 0.37, Some(0.50), Some(3.35)),
    (12000.0, 0.60, Some(0.80), Some(4.45)),
    (14000.0, 0.93, Some(1.20), Some(5.70)),
    (15000.0, 1.13, Some(1.50), Some(6.50)),
    (16000.0, 1.35, Some(1.80), Some(7.55)),
    (18000.0, 1.84, Some(2.55), None),
    (20000.0, 2.41, Some(3.60), None),
    (22000.0, 3.04, None, None),
];

#[test]
fn the_thesis_script_replica_reproduces_its_printed_numbers() {
    // Appendix K prints `Twist` to four decimals: the replica gives every one to half the
    // last digit, and the values of section 5.2.1 (ΣR = 252,580 N, k = 137,070 N/m).
    let k = [
        7.9705, 14.0761, 21.8214, 31.5731, 43.1200, 55.8950, 69.8716, 85.0267,
    ];
    for (i, printed) in k.iter().enumerate() {
        let ft = 8000.0 + 2000.0 * i as f64;
        let s = thesis_script(ft * FT);
        assert!(
            (s.twist - printed).abs() <= 5e-5,
            "{ft} ft: {} vs {printed}",
            s.twist
        );
    }
    let base = thesis_script(18000.0 * FT);
    assert!((base.x_crit * base.stiffness - 252_580.0).abs() <= 5.0);
    assert!((base.stiffness - 137_070.0).abs() <= 5.0);
    // Table 5 prints x_crit to two decimals: each is the replica's value rounded
    // (10,000 ft: 0.3652 m → 0.37)
    for (ft, printed, ..) in TABLE_5 {
        let x = thesis_script(ft * FT).x_crit;
        assert!((x - printed).abs() <= 0.005, "{ft} ft: {x} vs {printed}");
    }
}

#[test]
fn table_5_critical_displacement_and_thesis_grid_windows() {
    // Table 5 (3 m / 12 s wave). Its x_crit are the thesis script's rounded to 0.01 m, so ours
    // is compared with the script's unrounded value (the replica above), at the tolerance its
    // artefacts explain. With δ = μ·w_DC·sin θ·(1 m)/k, the drag of one metre of collars over
    // the stiffness: the script counts the bit node's normal force besides its elements (one
    // metre of collars more, +δ), and its 1 m grid from the bit rounds the top of the collars
    // (up to a metre of collars taken as pipe, μ·(w_DC − w_DP)·sin θ/k) and the start of the
    // build (up to a metre of 80° pipe moved, μ·w_DP·sin θ/k) to whole metres, together at
    // most δ either way. So |ours − (x_script − δ)| ≤ δ: at 10,000 ft 0.3645 m against the
    // script's 0.3652 m, with δ = 1.0 mm (0.27 %).
    let mut study = base();
    study.windows = WindowMethod::ThesisGrid;
    let w_dc = 174.11 * 9.81 * 0.82;
    for (ft, _, t1, t2) in TABLE_5 {
        let r = analyse(&study.with_total_depth(ft * FT).unwrap()).unwrap();
        let script = thesis_script(ft * FT);
        let delta = 0.18 * w_dc * 80f64.to_radians().sin() / script.stiffness;
        let x = r.critical_displacement_m;
        assert!(
            (x - (script.x_crit - delta)).abs() <= delta,
            "{ft} ft: x_crit {x} vs the script's {} (δ = {delta})",
            script.x_crit
        );
        // the grid search reproduces the printed windows exactly
        assert_eq!(
            r.windows.t1.duration_s.map(|t| (t * 100.0).round() / 100.0),
            t1,
            "{ft} ft T1"
        );
        assert_eq!(
            r.windows.t2.duration_s.map(|t| (t * 100.0).round() / 100.0),
            t2,
            "{ft} ft T2"
        );
    }
}

#[test]
fn exact_windows_and_eq_5_30_against_the_closed_form() {
    // Section 5.2.2 solved exactly: T1 = (2/ω)·asin(x_crit/2A) while x_crit < 2A, and
    // T2 = (π − asin(1 − 2x/A) − asin(1 − x/A))/ω while x_crit < A; eq. 5.30 gives
    // RPM = f·θ/(2π)·60/T. First on our own x_crit and θ (the layer's arithmetic, to 1e-12),
    // then on the thesis script's (the replica above) against ours, to what its artefacts
    // leave: up to 0.2 % in θ (appendix K: ours +0.04…0.19 %) and up to 2δ in x_crit (δ as
    // in the Table 5 test), the latter amplified in T1 by d ln T1 / d ln x =
    // (x/2A)/(√(1 − (x/2A)²)·asin(x/2A)) (1.0 at 8,000 ft, 1.18 at 18,000 ft).
    use std::f64::consts::PI;
    let (a, omega, f) = (1.5, 2.0 * PI / 12.0, 0.666667);
    let t1 = |x: f64| 2.0 / omega * (x / (2.0 * a)).asin();
    let t2 = |x: f64| (PI - (1.0 - 2.0 * x / a).asin() - (1.0 - x / a).asin()) / omega;
    let rpm = |theta: f64, t: f64| f * theta / (2.0 * PI) * 60.0 / t;
    let w_dc = 174.11 * 9.81 * 0.82;
    for ft in [8000.0, 12000.0, 18000.0, 20000.0] {
        let r = analyse(&base().with_total_depth(ft * FT).unwrap()).unwrap();
        let x = r.critical_displacement_m;
        let t1_r = r.windows.t1.duration_s.expect("x_crit < 2A: T1 is finite");
        assert!(
            (t1_r - t1(x)).abs() < 1e-12,
            "{ft} ft T1 {t1_r} vs {}",
            t1(x)
        );
        match r.windows.t2.duration_s {
            Some(t) => {
                assert!(x < a, "{ft} ft: T2 finite only while x_crit < A");
                assert!((t - t2(x)).abs() < 1e-12, "{ft} ft T2 {t} vs {}", t2(x));
            }
            None => assert!(x >= a, "{ft} ft: T2 unbounded only when x_crit ≥ A"),
        }
        let req = r
            .windows
            .t1
            .min_rpm
            .expect("a finite T1 gives a minimum RPM");
        assert!(
            (req - rpm(r.twist_rad, t1(x))).abs() < 1e-9 * req,
            "{ft} ft"
        );
        let script = thesis_script(ft * FT);
        let from_script = rpm(script.twist, t1(script.x_crit));
        let delta = 0.18 * w_dc * 80f64.to_radians().sin() / script.stiffness;
        let u = script.x_crit / (2.0 * a);
        let gain = u / ((1.0 - u * u).sqrt() * u.asin());
        let tolerance = 0.002 + gain * 2.0 * delta / script.x_crit;
        assert!(
            (req / from_script - 1.0).abs() <= tolerance,
            "{ft} ft: {req} rpm vs {from_script} rpm from the script's x_crit and twist"
        );
    }
    // 18,000 ft: the script's x_crit = 1.8427 m and θ = 55.895 rad give T1 = 2.526 s and
    // 140.9 rpm; the thesis's 0.05 s grid gave T1 = 2.55 s and 139.5 rpm (appendix K)
    let script = thesis_script(18000.0 * FT);
    assert!((t1(script.x_crit) - 2.526).abs() < 5e-4);
    assert!(
        (rpm(55.8950, 2.55) - 139.5446).abs() < 5e-4,
        "appendix K RPM1"
    );
}

#[test]
fn the_13000_ft_case_of_eqs_5_31_to_5_33() {
    // Section 5.3.2: M_s = 12,674 N·m, θ = 26.4 rad, x_crit = 0.75 m, T1 = 1.00 s,
    // T2 = 5.00 s with the thesis grid, RPM1 = 168, RPM2 = 34.
    let s = with(&["well.total_depth=13000 ft", "windows=ThesisGrid"]);
    let r = analyse(&s).unwrap();
    assert!(
        rel(r.surface_torque_nm, 12_674.0) < 0.002,
        "{}",
        r.surface_torque_nm
    );
    assert!((r.twist_rad - 26.4).abs() < 0.05, "{}", r.twist_rad);
    assert!((r.critical_displacement_m - 0.75).abs() < 0.005);
    assert_eq!(r.windows.t1.duration_s, Some(1.0));
    assert_eq!(r.windows.t2.duration_s, Some(5.0));
    assert_eq!(r.windows.t1.min_rpm.map(f64::round), Some(168.0));
    assert_eq!(r.windows.t2.min_rpm.map(f64::round), Some(34.0));
}

#[test]
fn appendix_k_twist_vector() {
    // Appendix K, `Twist` for 8,000 … 22,000 ft, ±0.2 %. Three discretisation artefacts of
    // the thesis script (checked with a line-by-line replica of its ForceCalc, which gives
    // its vector to the last digit) account for the 0.05–0.19 % differences: the metre that
    // straddles the top of the collars is counted as drill pipe (0.44 m of collars lost,
    // −7.9 N·m all the way up), the grid starts at the bit so the top 0.4–0.8 m of pipe is
    // missing, and each element takes its top torque instead of its mean. Our elements split
    // at every boundary and use the mean torque.
    let k = [
        7.9705, 14.0761, 21.8214, 31.5731, 43.1200, 55.8950, 69.8716, 85.0267,
    ];
    let study = base();
    for (i, thesis) in k.iter().enumerate() {
        let ft = 8000.0 + 2000.0 * i as f64;
        let r = analyse(&study.with_total_depth(ft * FT).unwrap()).unwrap();
        assert!(
            rel(r.twist_rad, *thesis) < 0.002,
            "{ft} ft: {} vs {thesis}",
            r.twist_rad
        );
    }
}

#[test]
fn drag_reduction_at_100_rpm_is_35_percent() {
    // Section 2.6.2 / Fig. 5: 100 rpm removes 35 % of the axial drag (3 m / 12 s wave).
    let r = analyse(&base()).unwrap();
    assert!(
        (r.drag_reduction_at_100_rpm - 0.35).abs() < 0.01,
        "{}",
        r.drag_reduction_at_100_rpm
    );
}

#[test]
fn exact_windows_remove_the_false_rpm_maximum_near_10000_ft() {
    // Section 5.3.3: with the grid search RPM1 peaks near 10,000 ft; with exact windows it
    // falls monotonically with length.
    let rows = mechanics::sweep_lengths(&base()).unwrap();
    // every length of Table 5 but 22,000 ft (x_crit ≥ 2A: no window) has a minimum RPM
    let rpm: Vec<f64> = rows
        .iter()
        .filter_map(|r| r.windows_exact.t1.min_rpm)
        .collect();
    assert_eq!(rpm.len(), 8, "{rpm:?}");
    assert!(rpm.windows(2).all(|w| w[1] < w[0]), "{rpm:?}");
    let grid: Vec<f64> = rows
        .iter()
        .filter_map(|r| r.windows_thesis_grid.t1.min_rpm)
        .collect();
    assert_eq!(grid.len(), 8, "{grid:?}");
    assert!(
        grid[1] > grid[0],
        "the thesis grid shows its maximum at 10,000 ft: {grid:?}"
    );
    // exact T1 at 8,000 ft from the script's x_crit (0.1947 m): (2/ω)·asin(x/2A) = 0.248 s,
    // so the grid's 0.30 s is over 20 % long
    let x = thesis_script(8000.0 * FT).x_crit;
    let t1_exact = 12.0 / std::f64::consts::PI * (x / 3.0).asin();
    let t1 = rows[0]
        .windows_exact
        .t1
        .duration_s
        .expect("8,000 ft has a finite T1");
    assert!((t1 / t1_exact - 1.0).abs() < 0.005, "{t1} vs {t1_exact}");
    assert!((0.30 / t1 - 1.0) > 0.2, "{t1}");
}

#[test]
fn window_regimes_follow_x_crit_against_the_amplitude() {
    let r = analyse(&base()).unwrap();
    assert_eq!(r.window_regime, WindowRegime::T2Unbounded);
    assert!(r.windows.t2.min_rpm.is_none());
    let long = analyse(&base().with_total_depth(22000.0 * FT).unwrap()).unwrap();
    assert_eq!(long.window_regime, WindowRegime::NoAxialSlip);
    assert!(long.windows.t1.duration_s.is_none() && long.windows.t1.min_rpm.is_none());
    let short = analyse(&base().with_total_depth(12000.0 * FT).unwrap()).unwrap();
    assert_eq!(short.window_regime, WindowRegime::BothFinite);
}

#[test]
fn lowering_at_80_degrees_puts_the_tangent_in_compression() {
    // cos 80° = 0.1736 < 0.18·sin 80° = 0.1773: the lowering tension falls going up the tangent.
    let r = analyse(&base()).unwrap();
    let c = r.lowering_compression.expect("compression reported");
    assert!(c.min_tension_n < 0.0);
    assert!(c.deepest_md_m > 5000.0);
    assert!(r
        .findings
        .iter()
        .any(|f| matches!(f, mechanics::MechanicsFinding::LoweringCompression { .. })));
}

#[test]
fn vertical_well_has_no_torque_and_hangs_its_buoyed_weight() {
    // Hand check: 1000 m vertical, 100 m of collars at 174.11 kg/m and 900 m of pipe at
    // 32.59 kg/m, BF 0.82, g 9.81: tension = (100·174.11 + 900·32.59)·9.81·0.82 N.
    let s = with(&[
        "well=JShape(kick_off: \"2000 m\", build_rate: \"2 deg/30 m\", sail_angle: \"0 deg\", total_depth: \"1000 m\")",
        "string.0.length=100 m",
    ]);
    let r = analyse(&s).unwrap();
    let expected = (100.0 * 174.11 + 900.0 * 32.59) * 9.81 * 0.82;
    assert!(rel(r.surface_tension_hoist_n, expected) < 1e-9);
    assert!(rel(r.surface_tension_lower_n, expected) < 1e-9);
    assert_eq!(r.surface_torque_nm, 0.0);
    assert_eq!(r.twist_rad, 0.0);
    assert_eq!(r.window_regime, WindowRegime::NoWallContact);
    assert_eq!(r.windows.t1.min_rpm, None);
}

#[test]
fn straight_inclined_well_matches_the_closed_form() {
    // A slant well from the surface (kick-off 0, build instantly irrelevant: 60° survey).
    // For a straight hole at θ: N = w·sin θ per metre, F(L) = w·L·(cos θ ± μ sin θ),
    // M = μ·r·w·L·sin θ, twist = μ·r·w·sin θ·L²/(2·J·G).
    let dir = scratch_with(
        "slant",
        &[("slant.csv", "md,inc,azi\n0,60,45\n2000,60,45\n")],
    );
    let text = THESIS_BASE.replace(
        "well: JShape(kick_off: \"1000 m\", build_rate: \"2 deg/30 m\", sail_angle: \"80 deg\", total_depth: \"18000 ft\")",
        "well: Survey(file: \"slant.csv\")",
    );
    let study = input::load_text(&text, "slant", Some(dir.to_path_buf()), &["string=[(name: \"DP\", length: \"rest\", od: \"5.5 in\", id: \"4.778 in\", weight: \"32.59 kg/m\", contact_od: \"7 in\")]".to_string(), "vibration=None".to_string()]).unwrap().study;
    let r = analyse(&study).unwrap();
    let w = 32.59 * 9.81 * 0.82;
    let th = 60f64.to_radians();
    let l = 2000.0;
    let mu = 0.18;
    assert!(
        rel(
            r.surface_tension_hoist_n,
            w * l * (th.cos() + mu * th.sin())
        ) < 1e-9
    );
    assert!(
        rel(
            r.surface_tension_lower_n,
            w * l * (th.cos() - mu * th.sin())
        ) < 1e-9
    );
    assert!(rel(r.surface_torque_nm, mu * 0.0889 * w * l * th.sin()) < 1e-9);
    let j = std::f64::consts::PI / 32.0 * ((5.5f64 * 0.0254).powi(4) - (4.778f64 * 0.0254).powi(4));
    let twist = mu * 0.0889 * w * th.sin() * l * l / (2.0 * j * 79.3e9);
    assert!(rel(r.twist_rad, twist) < 1e-9, "{} vs {twist}", r.twist_rad);
}

#[test]
fn a_survey_of_the_j_shape_reproduces_it() {
    // Stations every 30 m along the base-case J-shape, read back by minimum curvature.
    let mut csv = String::from("md [ft],inc [deg],azi [deg]\n");
    let mut md = 0.0;
    while md < 18000.0 {
        let m = md * FT;
        let inc = if m <= 1000.0 {
            0.0
        } else {
            ((m - 1000.0) * 2.0 / 30.0).min(80.0)
        };
        csv.push_str(&format!("{md},{inc},0\n"));
        // a survey program also records the kick-off and the end of build
        for key in [1000.0, 2200.0] {
            let k = key / FT;
            if md < k && k < md + 100.0 {
                let inc = (key - 1000.0) * 2.0 / 30.0;
                csv.push_str(&format!("{k},{inc},0\n"));
            }
        }
        md += 100.0;
    }
    csv.push_str("18000,80,0\n");
    let dir = scratch_with("jsurvey", &[("j.csv", &csv)]);
    let survey = input::load_text(
        THESIS_BASE,
        "j",
        Some(dir.to_path_buf()),
        &["well=Survey(file: \"j.csv\")".to_string()],
    )
    .unwrap()
    .study;
    let a = analyse(&survey).unwrap();
    let b = analyse(&base()).unwrap();
    for (x, y, what) in [
        (
            a.surface_tension_hoist_n,
            b.surface_tension_hoist_n,
            "tension",
        ),
        (a.surface_torque_nm, b.surface_torque_nm, "torque"),
        (a.total_drag_n, b.total_drag_n, "drag"),
        (a.twist_rad, b.twist_rad, "twist"),
    ] {
        assert!(rel(x, y) < 0.001, "{what}: survey {x} vs J-shape {y}");
    }
}

#[test]
fn azimuth_turn_adds_normal_force() {
    // Eq. 4.5: a turn at constant inclination (Δφ ≠ 0) adds F·Δφ·sin θ to the normal force,
    // so a turning survey has more drag than the same inclinations without the turn.
    let dir = scratch_with(
        "turn",
        &[
            (
                "flat.csv",
                "md,inc,azi\n0,0,0\n500,0,0\n1500,60,0\n3000,60,0\n",
            ),
            (
                "turn.csv",
                "md,inc,azi\n0,0,0\n500,0,0\n1500,60,0\n2000,60,0\n2500,60,60\n3000,60,60\n",
            ),
        ],
    );
    let load = |f: &str| {
        input::load_text(
            THESIS_BASE,
            f,
            Some(dir.to_path_buf()),
            &[format!("well=Survey(file: \"{f}\")")],
        )
        .unwrap()
        .study
    };
    let flat = analyse(&load("flat.csv")).unwrap();
    let turn = analyse(&load("turn.csv")).unwrap();
    assert!(
        turn.total_drag_n > flat.total_drag_n * 1.01,
        "{} vs {}",
        turn.total_drag_n,
        flat.total_drag_n
    );
}

#[test]
fn three_section_string_and_step_convergence() {
    // A HWDP section between collars and pipe: sections in series, and halving the step
    // changes nothing beyond 0.01 % because elements split at every boundary.
    let s = with(&["string=[(name: \"DC\", length: \"300 ft\", od: \"7 in\", id: \"2.25 in\", weight: \"174.11 kg/m\"), (name: \"HWDP\", length: \"900 ft\", od: \"5.5 in\", id: \"3.375 in\", weight: \"84.7 kg/m\", contact_od: \"7 in\"), (name: \"DP\", length: \"rest\", od: \"5.5 in\", id: \"4.778 in\", weight: \"32.59 kg/m\", contact_od: \"7 in\")]"]);
    let a = analyse(&s).unwrap();
    let mut fine = s.clone();
    fine.step = 0.25;
    let b = analyse(&fine).unwrap();
    assert!(rel(a.surface_torque_nm, b.surface_torque_nm) < 1e-4);
    assert!(rel(a.twist_rad, b.twist_rad) < 1e-4);
    assert_eq!(a.sections.len(), 3);
    // the collars' top is labelled by name, the top of everything below the pipe is the BHA
    assert!(a
        .key_points
        .iter()
        .any(|p| point_label(&p.label) == "Top of DC"));
    assert!(a
        .key_points
        .iter()
        .any(|p| (point_label(&p.label) == "Top of BHA")
            && (p.md_m - (5486.4 - 1200.0 * FT)).abs() < 1e-6));
    // series stiffness: 1/k = Σ L/(EA)
    let e = 200e9;
    let k: f64 = 1.0
        / a.sections
            .iter()
            .map(|s| s.length / (e * s.area()))
            .sum::<f64>();
    assert!(rel(a.axial_stiffness_series_n_per_m, k) < 1e-12);
}

#[test]
fn mud_density_gives_the_buoyancy_factor() {
    // BF = 1 − 1400/7850 = 0.8217 (the thesis's mud of appendix F)
    let s = with(&["buoyancy_factor=None", "mud_density=\"1400 kg/m3\""]);
    assert!((s.buoyancy_factor - (1.0 - 1400.0 / 7850.0)).abs() < 1e-12);
}
