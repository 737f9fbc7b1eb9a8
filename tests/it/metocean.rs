//! The sea the site operability rests on, against numbers computed here: DNV's JONSWAP
//! spectrum written out and integrated by the trapezoid rule (T_z/T_p and the significant
//! heave through an RAO), DNV's rule for γ, and the default Kvitebjørn site's operability
//! summed cell by cell from the published joint model with this file's own erf.
//!
//! The program integrates its spectrum with Simpson's rule on 2000 intervals split at the
//! peak, over the band [0.2, 10]·ω_p, with the spectrum scaled so that 4√m₀ = H_s over the
//! band (`metocean::spectrum`'s docs). The same band is used here, with a different rule
//! (the trapezoid on 98,000 intervals, Δx = 10⁻⁴ in x = ω/ω_p, so that x = 1, where σ
//! changes, is a node) and DNV's formula as printed, A_γ included (it cancels in every
//! ratio). Its error is below 10⁻¹⁰ in T_z/T_p (halving Δx changes the tenth digit).

use std::f64::consts::PI;

use stickslip::metocean::rao::Rao;
use stickslip::metocean::spectrum::heave_statistics;

use crate::util::{json, num, scratch_with, thesis_arg};

/// erf(x) by its Maclaurin series for |x| ≤ 3 (Abramowitz & Stegun 7.1.5; the terms peak
/// near e^(x²) ≈ 8100 at x = 3, so about 12 digits survive the cancellation) and by the
/// continued fraction of erfc beyond (A&S 7.1.14, 60 levels, converged to double precision
/// there).
pub fn erf(x: f64) -> f64 {
    let y = x.abs();
    let v = if y <= 3.0 {
        let mut term = y;
        let mut sum = y;
        let mut n = 0.0;
        while term.abs() > 1e-17 * sum.abs() {
            n += 1.0;
            term *= -y * y / n;
            sum += term / (2.0 * n + 1.0);
        }
        2.0 / PI.sqrt() * sum
    } else {
        // erfc(y) = e^(−y²)/√π · 1/(y + ½/(y + 1/(y + 3/2/(y + 2/(y + …)))))
        let mut f = y;
        for k in (1..=60).rev() {
            f = y + f64::from(k) / 2.0 / f;
        }
        1.0 - (-y * y).exp() / PI.sqrt() / f
    };
    if x < 0.0 {
        -v
    } else {
        v
    }
}

/// Φ(z), the standard normal CDF, from [`erf`].
pub fn normal_cdf(z: f64) -> f64 {
    if z == f64::INFINITY {
        1.0
    } else if z == f64::NEG_INFINITY {
        0.0
    } else {
        0.5 * (1.0 + erf(z / 2f64.sqrt()))
    }
}

/// DNV-RP-C205 section 3.5.5, as printed: γ = 5 for T_p/√H_s ≤ 3.6, exp(5.75 − 1.15·T_p/√H_s)
/// below 5, 1 from 5 up.
pub fn dnv_gamma(hs: f64, tp: f64) -> f64 {
    let k = tp / hs.sqrt();
    if k <= 3.6 {
        5.0
    } else if k < 5.0 {
        (5.75 - 1.15 * k).exp()
    } else {
        1.0
    }
}

/// DNV-RP-C205 section 3.5.5's JONSWAP spectrum [m²·s] at ω [rad/s] for H_s [m], T_p [s], γ,
/// with the peak widths σ below and above ω_p as given (DNV: 0.07 and 0.09):
/// S = A_γ·5/16·H_s²·ω_p⁴·ω⁻⁵·exp(−5/4·(ω/ω_p)⁻⁴)·γ^exp(−½((ω − ω_p)/(σ·ω_p))²),
/// A_γ = 1 − 0.287·ln γ.
fn jonswap(omega: f64, hs: f64, tp: f64, gamma: f64, sigma: (f64, f64)) -> f64 {
    let wp = 2.0 * PI / tp;
    let s = if omega <= wp { sigma.0 } else { sigma.1 };
    let a = 1.0 - 0.287 * gamma.ln();
    let pm =
        5.0 / 16.0 * hs * hs * wp.powi(4) * omega.powi(-5) * (-1.25 * (omega / wp).powi(-4)).exp();
    a * pm * gamma.powf((-0.5 * ((omega - wp) / (s * wp)).powi(2)).exp())
}

/// (∫S, ∫|H|²S, ∫ω²|H|²S) over [0.2, 10]·ω_p by the trapezoid rule (module docs), `h2`
/// |H|² as a function of the wave period [s].
fn moments(
    hs: f64,
    tp: f64,
    gamma: f64,
    sigma: (f64, f64),
    h2: impl Fn(f64) -> f64,
) -> (f64, f64, f64) {
    let wp = 2.0 * PI / tp;
    let n = 98_000;
    let dx = 9.8 / f64::from(n);
    let (mut s0, mut z0, mut z2) = (0.0, 0.0, 0.0);
    for k in 0..=n {
        let w = wp * (0.2 + f64::from(k) * dx);
        let end = if k == 0 || k == n { 0.5 } else { 1.0 };
        let s = end * jonswap(w, hs, tp, gamma, sigma);
        let sh = s * h2(2.0 * PI / w);
        s0 += s;
        z0 += sh;
        z2 += sh * w * w;
    }
    (s0, z0, z2)
}

/// T_z/T_p of DNV's JONSWAP at γ through a unit RAO, integrated here: T_z = 2π·√(m₀/m₂).
pub fn tz_over_tp(gamma: f64) -> f64 {
    tz_over_tp_with(gamma, (0.07, 0.09))
}

fn tz_over_tp_with(gamma: f64, sigma: (f64, f64)) -> f64 {
    let tp = 10.0;
    let (_, m0, m2) = moments(1.0, tp, gamma, sigma, |_| 1.0);
    2.0 * PI * (m0 / m2).sqrt() / tp
}

/// T_z/T_p of Pierson–Moskowitz (γ = 1) over the band in closed form: with u = 5/4·(ω_p/ω)⁴,
/// m₀ ∝ [e^(−u)] and m₂ ∝ √π·[erf(√u)] between u = 1.25e-4 (10 ω_p) and 781.25 (0.2 ω_p),
/// and over the whole axis T_z = (1.25·π)^(−¼)·T_p, so
/// T_z/T_p = (1.25π)^(−¼)·√((e^(−1.25e-4) − e^(−781.25))/(erf(√781.25) − erf(√1.25e-4))).
pub fn pm_band_tz_over_tp() -> f64 {
    let (u_hi, u_lo) = (1.25e-4f64, 781.25f64);
    let m0 = (-u_hi).exp() - (-u_lo).exp();
    let m2 = erf(u_lo.sqrt()) - erf(u_hi.sqrt());
    (1.25 * PI).powf(-0.25) * (m0 / m2).sqrt()
}

/// T_z [s] of a sea state through a unit RAO, by hand: γ by DNV's rule, then the closed form
/// for γ = 1 and the trapezoid otherwise. Also returns γ.
pub fn tz_by_hand(hs: f64, tp: f64) -> (f64, f64) {
    let gamma = dnv_gamma(hs, tp);
    let ratio = if gamma == 1.0 {
        pm_band_tz_over_tp()
    } else {
        tz_over_tp(gamma)
    };
    (ratio * tp, gamma)
}

#[test]
fn this_files_erf_against_abramowitz_and_stegun() {
    // Table 7.1: erf(0.5) = 0.520 499 877 8, erf(1) = 0.842 700 792 9, erf(2) =
    // 0.995 322 265 0; erfc(3) = 2.209 049 7e-5 and erfc(4) = 1.541 725 8e-8 (7.1.14's
    // region)
    assert!((erf(0.5) - 0.520_499_877_8).abs() < 1e-10);
    assert!((erf(1.0) - 0.842_700_792_9).abs() < 1e-10);
    assert!((erf(-2.0) + 0.995_322_265_0).abs() < 1e-10);
    assert!(((1.0 - erf(3.0)) / 2.209_049_7e-5 - 1.0).abs() < 1e-6);
    assert!(((1.0 - erf(4.0)) / 1.541_725_8e-8 - 1.0).abs() < 1e-5);
    // the two branches meet at 3
    assert!((erf(3.0 - 1e-12) - erf(3.0 + 1e-12)).abs() < 1e-13);
    assert!((normal_cdf(1.96) - 0.975_002_1).abs() < 1e-7);
}

#[test]
fn jonswap_zero_crossing_period_against_dnvs_spectrum_integrated_here() {
    // T_z/T_p over the band, by the trapezoid on DNV's formula: 0.714850 (γ = 1), 0.781247
    // (γ = 3.3), 0.808794 (γ = 5); the γ = 1 value also in closed form
    let pm = pm_band_tz_over_tp();
    assert!((pm - 0.714_850).abs() < 1e-6, "{pm}");
    for (gamma, expected) in [(1.0, 0.714_850), (3.3, 0.781_247), (5.0, 0.808_794)] {
        let here = tz_over_tp(gamma);
        assert!((here - expected).abs() < 1e-6, "γ {gamma}: {here}");
        if gamma == 1.0 {
            assert!((here - pm).abs() < 1e-9, "{here} against {pm}");
        }
        // the program's T_z, at three peak periods and two wave heights
        for (hs, tp) in [(2.0, 6.0), (4.0, 10.0), (7.0, 17.0)] {
            let h = heave_statistics(hs, tp, gamma, &Rao::unity());
            let ratio = h.zero_crossing_period_s / tp;
            assert!(
                (ratio - expected).abs() < 1e-5,
                "γ {gamma}, Hs {hs} m, Tp {tp} s: {ratio} against {expected}"
            );
            assert!((h.significant_heave_m - hs).abs() < 1e-12);
        }
    }
    // the test can tell DNV's peak widths from swapped ones: 0.09 below the peak and 0.07
    // above move T_z/T_p at γ = 3.3 by much more than the 1e-5 asserted
    let swapped = tz_over_tp_with(3.3, (0.09, 0.07));
    assert!((swapped - 0.781_247).abs() > 1e-4, "{swapped}");
}

#[test]
fn significant_heave_through_the_default_semis_rao_against_the_integral_here() {
    // the default 1-DOF semi, T_n = 20 s, ζ = 0.25: |H|² = 1/((1 − r²)² + (2ζr)²), r = T_n/T
    // (the RAO module's oscillator); the significant heave is H_s·√(∫|H|²S/∫S) over the band
    let h2 = |period: f64| {
        let r = 20.0 / period;
        1.0 / ((1.0 - r * r).powi(2) + (0.5 * r).powi(2))
    };
    let rao = Rao::default();
    // H_s 2 m: a 20 s swell at the RAO's resonance and a 6 s sea (γ = 5, as the RAO
    // module's own test takes them), a 12 s sea at γ = 3.3 and a 16 s one at γ = 1
    // (T_p, γ, significant heave, T_z of the heave) by the integral: the swell amplified
    // 1.70 times, the short sea cut to a tenth
    for (tp, gamma, expected, expected_tz) in [
        (20.0, 5.0, 3.402_101, 19.636_64),
        (6.0, 5.0, 0.185_630, 6.066_73),
        (12.0, 3.3, 1.004_085, 12.549_52),
        (16.0, 1.0, 2.094_475, 16.738_02),
    ] {
        let (s0, z0, z2) = moments(2.0, tp, gamma, (0.07, 0.09), h2);
        let significant = 2.0 * (z0 / s0).sqrt();
        let tz = 2.0 * PI * (z0 / z2).sqrt();
        assert!((significant - expected).abs() < 1e-5, "{significant}");
        assert!((tz - expected_tz).abs() < 1e-4, "{tz}");
        let h = heave_statistics(2.0, tp, gamma, &rao);
        assert!(
            (h.significant_heave_m / significant - 1.0).abs() < 1e-6,
            "Tp {tp} s: {} against {significant}",
            h.significant_heave_m
        );
        assert!(
            (h.zero_crossing_period_s / tz - 1.0).abs() < 1e-6,
            "Tp {tp} s: {} against {tz}",
            h.zero_crossing_period_s
        );
    }
}

/// The Kvitebjørn joint model as published (Johannessen & Nygaard 2000; Johannessen, Meling
/// & Haver 2001): H_s log-normal, ln H_s ~ N(0.77, 0.6565²), up to 2.9 m and 2-parameter
/// Weibull F = 1 − exp(−(h/2.691)^1.503) above; ln T_p | H_s normal with mean
/// 1.134 + 0.892·H_s^0.225 and variance 0.005 + 0.120·exp(−0.455·H_s).
fn kvitebjorn_hs_cdf(h: f64) -> f64 {
    if h <= 0.0 {
        0.0
    } else if h <= 2.9 {
        normal_cdf((h.ln() - 0.77) / 0.6565)
    } else {
        1.0 - (-(h / 2.691).powf(1.503)).exp()
    }
}

fn kvitebjorn_tp_in(hs: f64, lo: f64, hi: f64) -> f64 {
    let mean = 1.134 + 0.892 * hs.powf(0.225);
    let sd = (0.005 + 0.120 * (-0.455 * hs).exp()).sqrt();
    normal_cdf((hi.ln() - mean) / sd) - normal_cdf((lo.ln() - mean) / sd)
}

/// The default grid: H_s cells of 0.5 m from 0 to 15 m, T_p cells of 1 s from 2 to 26 s, each
/// at its centre, P = P(H_s in cell)·P(T_p in cell | H_s at the centre), renormalised over
/// the grid: (H_s, T_p, P).
fn kvitebjorn_cells() -> Vec<(f64, f64, f64)> {
    let mut cells = Vec::new();
    for i in 0..30 {
        let lo = f64::from(i) * 0.5;
        let p_hs = kvitebjorn_hs_cdf(lo + 0.5) - kvitebjorn_hs_cdf(lo);
        for j in 0..24 {
            let t0 = 2.0 + f64::from(j);
            cells.push((
                lo + 0.25,
                t0 + 0.5,
                p_hs * kvitebjorn_tp_in(lo + 0.25, t0, t0 + 1.0),
            ));
        }
    }
    let total: f64 = cells.iter().map(|c| c.2).sum();
    cells.iter().map(|&(h, t, p)| (h, t, p / total)).collect()
}

#[test]
fn the_default_site_by_hand_with_a_unit_rao_and_gamma_one() {
    // The thesis base case at the default Kvitebjørn site through an RAO of 1 with γ = 1 in
    // every cell: the rig heaves with the wave, m₀ = (H_s/4)² and T_z = 0.714850·T_p (the
    // closed form above). In 120 s in slips N = 120/T_z, a = √(2·m₀·ln N) (Longuet-Higgins
    // 1952); no rotation is needed where 2a ≤ x_crit, and elsewhere the window
    // T₁ = (T_z/π)·asin(x_crit/(2a)) needs RPM = f·θ/(2π)·60/T₁ (eq. 5.30, f = 0.666667 as
    // the study file gives it, x_crit and θ as `mechanics` prints them, checked against the
    // thesis there). The rotating IRN turns 230 rpm and passes every check the sea does
    // not change.
    let d = scratch_with(
        "metocean-kvitebjorn",
        &[("unit.csv", "period_s,heave_rao\n1,1\n60,1\n")],
    );
    let thesis = thesis_arg();
    let v = json(
        &[
            "operability",
            &thesis,
            "--rao",
            "unit.csv",
            "--set",
            "operability.spot_check_connections=0",
            // an RKB rated for what it reacts (the make-up torque plus the string's, 81.5
            // kN·m, against the thesis's 54.2 kN·m RKB): the IRN's checks the sea does not
            // change all pass, so its operability is its speed's
            "--set",
            "concepts.rotating_irn.rkb_max_torque=\"80000 ft*lbf\"",
            "--set",
            "operability.gamma=1",
        ],
        &d,
    );
    assert_eq!(v["site"]["kind"], "kvitebjorn");
    let x = num(&v["critical_displacement_m"]);
    let theta = num(&v["twist_rad"]);
    let ratio = pm_band_tz_over_tp();
    let cells = kvitebjorn_cells();
    let states = v["sea_states"].as_array().unwrap();
    assert_eq!(states.len(), cells.len());
    let (mut none, mut irn) = (0.0, 0.0);
    for (s, &(hs, tp, p)) in states.iter().zip(&cells) {
        assert_eq!((num(&s["hs_m"]), num(&s["tp_s"])), (hs, tp), "{s}");
        assert!(
            (num(&s["probability"]) - p).abs() < 1e-12,
            "{s} against {p}"
        );
        assert_eq!(num(&s["gamma"]), 1.0, "{s}");
        let tz = ratio * tp;
        assert!((num(&s["heave_tz_s"]) / tz - 1.0).abs() < 1e-9, "{s}");
        let m0 = (hs / 4.0).powi(2);
        let n = (120.0 / tz).max(std::f64::consts::E);
        let a = (2.0 * m0 * n.ln()).sqrt();
        if 2.0 * a <= x {
            none += p;
            irn += p;
        } else {
            let t1 = tz / PI * (x / (2.0 * a)).asin();
            let rpm = 0.666_667 * theta / (2.0 * PI) * 60.0 / t1;
            if rpm <= 230.0 {
                irn += p;
            }
        }
    }
    let c = v["concepts"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["name"] == "Rotating IRN")
        .unwrap();
    assert_eq!(c["failing_sea_independent_checks"], serde_json::json!([]));
    assert!((num(&c["rpm_capacity"]) - 230.0).abs() < 1e-9);
    let printed_none = num(&v["no_rotation_operability"]);
    let printed_irn = num(&c["operability"]);
    assert!(
        (printed_none - none).abs() < 1e-9,
        "{printed_none} against {none} by hand"
    );
    assert!(
        (printed_irn - irn).abs() < 1e-9,
        "{printed_irn} against {irn} by hand"
    );
    // the sum means something: neither share is 0 or 1, and rotation adds to it
    assert!(
        none > 0.05 && irn < 0.999 && irn > none + 0.05,
        "{none} {irn}"
    );
}

#[test]
fn gamma_and_zero_crossing_period_in_the_pipeline_follow_dnvs_rule() {
    // the default site with its own γ per cell (no override) through a unit RAO: γ by DNV's
    // rule in every cell, T_z = 0.714850·T_p where that is 1, and on the steepest cells
    // (T_p/√H_s ≤ 3.6) γ = 5 and T_z = 0.808794·T_p
    let d = scratch_with(
        "metocean-gamma",
        &[("unit.csv", "period_s,heave_rao\n1,1\n60,1\n")],
    );
    let thesis = thesis_arg();
    let v = json(
        &[
            "operability",
            &thesis,
            "--rao",
            "unit.csv",
            "--set",
            "operability.spot_check_connections=0",
        ],
        &d,
    );
    let (mut pm, mut steep) = (0, 0);
    for s in v["sea_states"].as_array().unwrap() {
        let (hs, tp) = (num(&s["hs_m"]), num(&s["tp_s"]));
        let gamma = num(&s["gamma"]);
        assert!((gamma - dnv_gamma(hs, tp)).abs() < 1e-12, "{s}");
        let tz = num(&s["heave_tz_s"]);
        if gamma == 1.0 {
            pm += 1;
            assert!((tz / tp - 0.714_850).abs() < 1e-6, "{s}");
        } else if gamma == 5.0 {
            steep += 1;
            assert!((tz / tp - 0.808_794).abs() < 1e-5, "{s}");
        }
    }
    // of the grid's 720 centres, T_p/√H_s ≥ 5 at 395 and ≤ 3.6 at 219 (the other 106 in
    // between)
    assert_eq!((pm, steep), (395, 219));
    let hs14 = v["sea_states"]
        .as_array()
        .unwrap()
        .iter()
        .find(|s| s["hs_m"] == 14.75 && s["tp_s"] == 2.5)
        .unwrap();
    assert_eq!(num(&hs14["gamma"]), 5.0);
}
