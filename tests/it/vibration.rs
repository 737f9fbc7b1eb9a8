//! Chapter 6 reproduced: torsional natural frequencies (section 6.2.2, Table 9), the
//! eq. 6.61 check (section 6.1.4), the damped response (Figs. 26–29, done as the envelope),
//! boundary-condition residuals, the free bit with BHA inertia, three-section strings, and
//! every bad-input path of the `vibration` section and subcommand.

use nalgebra::Complex;
use stickslip::domain::Study;
use stickslip::input::{load_study as load, Source};

use crate::util::THESIS_BASE as DEFAULT_STUDY;

/// The thesis base case's file, which every study here starts from.
fn base() -> std::path::PathBuf {
    crate::util::thesis_path()
}
use stickslip::mechanics::vibration::analysis::{
    analyse, torsional_string, AnalyticFormula, VibrationOptions, VibrationResult,
    VibrationSettings, WaveSpeedSource,
};

/// The study's checked vibration settings.
fn settings(study: &Study) -> Result<VibrationSettings, String> {
    Ok(study.vibration.clone())
}

fn load_text(
    text: &str,
    origin: &str,
    dir: Option<std::path::PathBuf>,
    sets: &[String],
) -> Result<stickslip::input::Loaded, stickslip::input::InputError> {
    stickslip::input::load_text(text, origin, dir, sets)
}
use stickslip::mechanics::vibration::{
    analytic_rpm_fixed_fixed, excitation_angular_frequency, rpm_of, wavenumber, BitCondition,
    TopCondition, TorsionalSection, TorsionalString,
};
use stickslip::units::{M_PER_FT, M_PER_IN, N_PER_LBF, PA_PER_PSI};

type C64 = Complex<f64>;

/// Thesis Table 8 data: G = 11.2e6 psi, c = 10,400 ft/s, string length `length`.
fn thesis_study(length: &str, extra: &[&str]) -> Study {
    let mut sets = vec![
        format!("well.total_depth=\"{length}\""),
        "steel.shear_modulus=\"11.2e6 psi\"".to_string(),
        "vibration.shear_wave_speed=\"10400 ft/s\"".to_string(),
    ];
    sets.extend(extra.iter().map(|s| s.to_string()));
    load(Source::File(&base()), &sets).unwrap()
}

fn run(study: &Study, options: VibrationOptions) -> (VibrationSettings, VibrationResult) {
    let s = settings(study).unwrap();
    let r = analyse(study, &s, options).unwrap();
    (s, r)
}

fn mode_rpms(study: &Study) -> Vec<f64> {
    run(study, VibrationOptions::default())
        .1
        .modes
        .iter()
        .map(|m| m.rpm)
        .collect()
}

#[test]
fn thesis_modes_at_10000_ft() {
    // Section 6.2.2: m_DP,1 = 128 RPM, m_DP,2 = 256 RPM; f_ss = 0.53 and 1.06 Hz (f_e = 0.25).
    let (_, r) = run(&thesis_study("10000 ft", &[]), VibrationOptions::default());
    let rpm: Vec<f64> = r.modes.iter().map(|m| m.rpm).collect();
    assert_eq!(rpm.len(), 2, "{rpm:?}");
    assert!(
        (rpm[0] - 128.0).abs() <= 1.0 && (rpm[1] - 256.0).abs() <= 1.0,
        "{rpm:?}"
    );
    assert!(
        (r.modes[0].frequency_hz - 0.53).abs() < 0.005
            && (r.modes[1].frequency_hz - 1.06).abs() < 0.01
    );
    assert!(r.modes.iter().all(|m| m.dominant_section == "DP"));
    // eq. 6.62: RPM = 60 f / f_e
    assert!((r.modes[0].rpm - 60.0 * r.modes[0].frequency_hz / 0.25).abs() < 1e-9);
}

#[test]
fn thesis_modes_at_18000_ft() {
    // Section 6.2.2: "natural frequency modes for the DP at 70, 141, 211 and 281 RPM".
    let rpm = mode_rpms(&thesis_study("18000 ft", &[]));
    let thesis = [70.0, 141.0, 211.0, 281.0];
    assert_eq!(rpm.len(), 4, "{rpm:?}");
    for (a, b) in rpm.iter().zip(thesis) {
        assert!((a - b).abs() <= 1.0, "{rpm:?}");
    }
}

#[test]
fn thesis_table_9() {
    // Table 9: first five modes (cps, RPM) for L2 = 22,000 and 30,000 ft. The thesis read the
    // RPM off a 1-RPM grid (±1 RPM) and its cps are those rounded RPM × f_e / 60.
    let cases = [
        (
            "22000 ft",
            [57.0, 115.0, 172.0, 230.0, 287.0],
            [0.24, 0.48, 0.72, 0.96, 1.20],
        ),
        (
            "30000 ft",
            [42.0, 84.0, 126.0, 168.0, 210.0],
            [0.18, 0.35, 0.53, 0.70, 0.88],
        ),
    ];
    for (length, rpm_thesis, hz_thesis) in cases {
        let (_, r) = run(&thesis_study(length, &[]), VibrationOptions::default());
        for k in 0..5 {
            assert!(
                (r.modes[k].rpm - rpm_thesis[k]).abs() <= 1.0,
                "{length} mode {}: {}",
                k + 1,
                r.modes[k].rpm
            );
            // ±1 RPM is ±0.0042 Hz at f_e = 0.25, plus the thesis's rounding to 0.01 Hz
            assert!(
                (r.modes[k].frequency_hz - hz_thesis[k]).abs() <= 0.0092,
                "{length} mode {}: {} Hz",
                k + 1,
                r.modes[k].frequency_hz
            );
        }
    }
    // Section 6.2.2 text: 14,000 ft has 3 modes below 300 RPM, 26,000 ft has 6, the first at 48 RPM.
    assert_eq!(mode_rpms(&thesis_study("14000 ft", &[])).len(), 3);
    let deep = mode_rpms(&thesis_study("26000 ft", &[]));
    assert_eq!(deep.len(), 6, "{deep:?}");
    assert!((deep[0] - 48.0).abs() <= 1.0, "{deep:?}");
}

#[test]
fn figure_30_and_its_frequencies() {
    // Section 6.3.1: "the first six natural frequencies are found at 37, 74, 111, 148, 185
    // and 222 RPM" — the longest string of Fig. 30, 34,000 ft.
    let rpm = mode_rpms(&thesis_study("34000 ft", &[]));
    // eight modes of about 37 RPM each fit under 300 RPM
    assert_eq!(rpm.len(), 8, "{rpm:?}");
    for (a, b) in rpm.iter().zip([37.0, 74.0, 111.0, 148.0, 185.0, 222.0]) {
        assert!((a - b).abs() <= 1.0, "{rpm:?}");
    }
    // Section 6.2.2: at 14,000 ft "the 1st mode ... 22.75 Hz which corresponds to 91 RPM",
    // at 26,000 ft "12 Hz ... 48 RPM". The RPM are right; the Hz are f_e·RPM without the
    // /60 of eq. 6.62 (91 × 0.25 = 22.75): the frequencies are 0.38 and 0.20 Hz.
    let (_, r14) = run(&thesis_study("14000 ft", &[]), VibrationOptions::default());
    assert!((r14.modes[0].rpm - 91.0).abs() <= 1.0);
    assert!((r14.modes[0].frequency_hz - 91.0 * 0.25 / 60.0).abs() < 0.005);
    let (_, r26) = run(&thesis_study("26000 ft", &[]), VibrationOptions::default());
    assert!((r26.modes[0].frequency_hz - 48.0 * 0.25 / 60.0).abs() < 0.005);
}

#[test]
fn both_shear_wave_speeds() {
    // The thesis's c = 10,400 ft/s (Table 8) against √(G/ρ) of the study's steel
    // (79.3 GPa, 7850 kg/m³): √(79.3e9/7850) = 3178.4 m/s = 10,428 ft/s (hand calculation).
    let default = load(
        Source::File(&base()),
        &["well.total_depth=\"18000 ft\"".to_string()],
    )
    .unwrap();
    let (_, own) = run(&default, VibrationOptions::default());
    assert_eq!(own.shear_wave_speed_source, WaveSpeedSource::Steel);
    assert!(
        (own.shear_wave_speed_m_s - 3178.37).abs() < 0.05,
        "{}",
        own.shear_wave_speed_m_s
    );
    assert!((own.shear_wave_speed_m_s / M_PER_FT - 10_428.0).abs() < 1.0);
    let thesis = thesis_study("18000 ft", &["steel.shear_modulus=\"79.3 GPa\""]);
    let (_, given) = run(&thesis, VibrationOptions::default());
    assert_eq!(given.shear_wave_speed_source, WaveSpeedSource::Study);
    assert!((given.shear_wave_speed_m_s - 10_400.0 * M_PER_FT).abs() < 1e-9);
    // Same string, same rig: the modes scale with c (to within the rig's tiny effect).
    let ratio = own.shear_wave_speed_m_s / given.shear_wave_speed_m_s;
    assert_eq!(own.modes.len(), given.modes.len());
    for (a, b) in own.modes.iter().zip(&given.modes) {
        assert!(
            (a.rpm / b.rpm / ratio - 1.0).abs() < 1e-4,
            "{} {}",
            a.rpm,
            b.rpm
        );
    }
    // and the thesis's 18,000 ft modes still hold to ±1.5 RPM with the 0.27 % faster wave
    assert_eq!(own.modes.len(), 4);
    for (a, b) in own.modes.iter().zip([70.0, 141.0, 211.0, 281.0]) {
        assert!((a.rpm - b).abs() <= 1.5, "{}", a.rpm);
    }
}

/// The thesis's "uniform string" check (section 6.1.4, footnote 16): DP dimensions on the DC.
fn uniform_study(length: &str, extra: &[&str]) -> Study {
    let mut sets = vec![
        "string.0.od=\"5.5 in\"",
        "string.0.id=\"4.778 in\"",
        "string.0.weight=\"32.59 kg/m\"",
    ];
    sets.extend_from_slice(extra);
    thesis_study(length, &sets)
}

#[test]
fn eq_6_61_for_a_uniform_string() {
    for length in ["10000 ft", "18000 ft", "30000 ft"] {
        // fixed top: the numerical modes equal n c / (2 L) · 60 / f_e to 1e-6 relative
        let (_, fixed) = run(
            &uniform_study(length, &["vibration.top_fixed=true"]),
            VibrationOptions::default(),
        );
        assert!(!fixed.modes.is_empty());
        assert_eq!(fixed.modes.len(), fixed.analytic_rpm.len());
        assert!(fixed.rig_modes.is_empty());
        for (m, a) in fixed.modes.iter().zip(&fixed.analytic_rpm) {
            assert!((m.rpm / a - 1.0).abs() < 1e-6, "{length}: {} vs {a}", m.rpm);
        }
        let l = fixed.sections.iter().map(|s| s.length_m).sum::<f64>();
        assert!(
            (fixed.analytic_rpm[0] - analytic_rpm_fixed_fixed(1, 10_400.0 * M_PER_FT, l, 0.25))
                .abs()
                < 1e-12
        );
        // with the thesis's rig inertia and stiffness: "the two graphs overlapped perfectly" — 0.5 %
        let (_, rig) = run(&uniform_study(length, &[]), VibrationOptions::default());
        assert_eq!(rig.modes.len(), rig.analytic_rpm.len());
        for (m, a) in rig.modes.iter().zip(&rig.analytic_rpm) {
            assert!(
                (m.rpm / a - 1.0).abs() < 0.005,
                "{length}: {} vs {a}",
                m.rpm
            );
        }
    }
    // Figure 30's point: the heavy collars push the real modes above eq. 6.61
    let (_, r) = run(&thesis_study("10000 ft", &[]), VibrationOptions::default());
    assert!(r.modes[0].rpm > r.analytic_rpm[0]);
}

/// Eqs. 6.53–6.56 for two sections, in SI, with the parenthesis of eq. 6.55 where the text
/// (and appendix M) put it: b₁ = atan[(J₁η₁)/(J₂η₂)·tan(η₂L₁ + b₂)] − η₁L₁. Returns θ̄(x)/θ₀
/// with the bit at θ̄(0) = −iθ₀ rotated back to θ̄(0) = θ₀ (multiply by i).
fn thesis_closed_form(x: f64, w: f64, s: &TorsionalString) -> C64 {
    let i = C64::new(0.0, 1.0);
    let (dc, dp) = (&s.sections[0], &s.sections[1]);
    let (l1, l2) = (dc.length, dc.length + dp.length);
    let eta1 = wavenumber(w, s.shear_wave_speed, dc.damping, dc.torsional_rigidity);
    let eta2 = wavenumber(w, s.shear_wave_speed, dp.damping, dp.torsional_rigidity);
    let TopCondition::Rig { inertia, stiffness } = s.top else {
        panic!("rig top expected")
    };
    let b2 = (eta2 * dp.torsional_rigidity / (inertia * w * w - stiffness)).atan() - eta2 * l2;
    let b1 = ((eta1 * dc.torsional_rigidity) / (eta2 * dp.torsional_rigidity)
        * (eta2 * l1 + b2).tan())
    .atan()
        - eta1 * l1;
    let big_b2 = -i / b1.sin() * ((eta1 * l1 + b1).sin() / (eta2 * l1 + b2).sin());
    let big_b1 = -i / b1.sin();
    let theta = if x < l1 {
        big_b1 * (eta1 * x + b1).sin()
    } else {
        big_b2 * (eta2 * x + b2).sin()
    };
    theta * i
}

#[test]
fn matches_the_two_section_closed_form() {
    let study = thesis_study("10000 ft", &[]);
    let s = settings(&study).unwrap();
    for case in &s.response_cases {
        let string = torsional_string(&study, &s, &case.damping_n_s).unwrap();
        for rpm in [20.0, 121.0, 125.0, 127.0, 200.0, 290.0] {
            let w = excitation_angular_frequency(rpm, 0.25);
            let r = string.forced_response(w).unwrap();
            for x in [0.0, 30.0, 91.0, 500.0, 1500.0, 2500.0, 3000.0] {
                let a = r.angle(x);
                let b = thesis_closed_form(x, w, &string);
                assert!(
                    (a - b).norm() <= 1e-7 * b.norm().max(1.0),
                    "{} at {rpm} RPM, x = {x}: {a} vs {b}",
                    case.name
                );
            }
        }
    }
}

/// A three-section string: 300 ft of 8 in collars, 600 ft of 5 in heavy-weight pipe, the
/// rest 5 1/2 in drill pipe.
fn three_section_study(extra: &[&str]) -> Study {
    let text = DEFAULT_STUDY.replace(
        r#"(name: "DC", length: "300 ft", od: "7 in",   id: "2.25 in",  weight: "174.11 kg/m", contact_od: "7 in"),"#,
        r#"(name: "DC", length: "300 ft", od: "8 in", id: "2.8125 in", weight: "219 kg/m"),
        (name: "HWDP", length: "600 ft", od: "5 in", id: "3 in", weight: "74.5 kg/m", contact_od: "6.5 in"),"#,
    );
    let text = text.replace(r#"damping: [("DC", "5 lbf*ft*s/ft"), ("DP", "0.5 lbf*ft*s/ft")],"#, r#"damping: [("DC", "5 lbf*ft*s/ft"), ("HWDP", "1 lbf*ft*s/ft"), ("DP", "0.5 lbf*ft*s/ft")],"#);
    let sets: Vec<String> = extra.iter().map(|s| s.to_string()).collect();
    load_text(&text, "three-section test study", None, &sets)
        .unwrap()
        .study
}

#[test]
fn boundary_conditions_hold_to_1e_9() {
    let studies = [
        thesis_study("10000 ft", &[]),
        thesis_study("18000 ft", &[]),
        three_section_study(&[]),
        three_section_study(&[
            "vibration.bit=FreeWithBhaInertia",
            "vibration.bha_inertia=\"40 kg*m^2\"",
        ]),
        three_section_study(&["vibration.top_fixed=true"]),
    ];
    for study in &studies {
        let s = settings(study).unwrap();
        let mut cases = s.response_cases.clone();
        cases.push(stickslip::mechanics::vibration::analysis::DampingCase {
            name: "heavy".into(),
            damping_n_s: vec![500.0; s.damping.damping_n_s.len()],
        });
        for case in &cases {
            let string = torsional_string(study, &s, &case.damping_n_s).unwrap();
            // 0–300 RPM at the thesis's f_e = 0.25, and up to 400 RPM at f_e = 2 (Fig. 29)
            let omegas = (0..=300)
                .map(|rpm| excitation_angular_frequency(f64::from(rpm), 0.25))
                .chain(
                    (0..=400)
                        .step_by(5)
                        .map(|rpm| excitation_angular_frequency(f64::from(rpm), 2.0)),
                );
            for w in omegas {
                let rpm = rpm_of(w, 0.25);
                let r = string.forced_response(w).unwrap();
                for res in r.residuals() {
                    assert!(
                        res.relative < 1e-9,
                        "{} / {} at {rpm} RPM: {} = {:e}",
                        study.name,
                        case.name,
                        res.condition,
                        res.relative
                    );
                }
            }
        }
    }
}

#[test]
fn damped_never_exceeds_undamped_and_peaks_at_the_resonances() {
    for study in [
        thesis_study("10000 ft", &[]),
        thesis_study("18000 ft", &[]),
        three_section_study(&[]),
    ] {
        let (_, r) = run(
            &study,
            VibrationOptions {
                response: true,
                shape_rpm: None,
            },
        );
        let curves = r.response.as_ref().unwrap();
        let undamped = &curves[0];
        assert_eq!(undamped.case, "undamped");
        assert_eq!(undamped.rpm.len(), 301);
        for c in &curves[1..] {
            for k in 0..c.rpm.len() {
                assert!(
                    c.max_amplitude[k] <= undamped.max_amplitude[k] * (1.0 + 1e-9),
                    "{} at {} RPM: {} > {}",
                    c.case,
                    c.rpm[k],
                    c.max_amplitude[k],
                    undamped.max_amplitude[k]
                );
                assert!(
                    c.max_amplitude[k] >= 1.0 - 1e-12,
                    "the bit itself moves with θ₀"
                );
            }
        }
        // the lightly damped case (Table 8 as the scripts ran it) peaks within 1 RPM of every mode
        let light = &curves[2];
        // local maxima that amplify (rounding ripples of 1e-16 around the bit's 1.0 excluded)
        let maxima: Vec<f64> = (1..light.rpm.len() - 1)
            .filter(|&k| {
                light.max_amplitude[k] > 1.0 + 1e-6
                    && light.max_amplitude[k] > light.max_amplitude[k - 1]
                    && light.max_amplitude[k] >= light.max_amplitude[k + 1]
            })
            .map(|k| light.rpm[k])
            .collect();
        assert_eq!(
            maxima.len(),
            r.modes.len(),
            "{maxima:?} vs {:?}",
            r.modes.iter().map(|m| m.rpm).collect::<Vec<_>>()
        );
        for (peak, m) in maxima.iter().zip(&r.modes) {
            assert!((peak - m.rpm).abs() <= 1.0, "peak {peak} vs mode {}", m.rpm);
        }
        // Table 8 damping, properly converted, is 144× the thesis's: overdamped, no peak reaches
        // 1.1 × the bit's amplitude (the lightly damped case reaches 9–17)
        let worst = curves[1].max_amplitude.iter().cloned().fold(0.0, f64::max);
        assert!(worst < 1.1, "{}: {worst}", study.name);
        assert!(light.max_amplitude.iter().cloned().fold(0.0, f64::max) > 5.0);
    }
}

#[test]
fn the_thesis_instant_plot_dips_at_resonance() {
    // Section 6.3.1's unexplained dip: Re[θ(x)e^{iωt*}] at the instant the bit peaks keeps
    // only the in-phase part; at a damped resonance the response lags ~90°, so that part
    // collapses towards the bit's value while the envelope peaks. Fig. 28's (γ_DC, γ_DP) =
    // (10, 1) as the scripts ran it (÷144), 10,000 ft, at the first mode.
    let study = thesis_study("10000 ft", &[]);
    let s = settings(&study).unwrap();
    let (_, r) = run(&study, VibrationOptions::default());
    let damping = [10.0 * N_PER_LBF / 144.0, 1.0 * N_PER_LBF / 144.0];
    let string = torsional_string(&study, &s, &damping).unwrap();
    let w = excitation_angular_frequency(r.modes[0].rpm, 0.25);
    let response = string.forced_response(w).unwrap();
    let envelope = response.max_amplitude(1000);
    let (_, instant) = response.thesis_instant(1000);
    let instant_max = instant.iter().fold(0.0f64, |m, a| m.max(a.abs()));
    assert!(envelope > 3.0, "{envelope}");
    assert!(instant_max < 0.5 * envelope, "{instant_max} vs {envelope}");
    // and the in-phase part at the bit is the bit's own amplitude
    assert!((instant[0] - 1.0).abs() < 1e-12);
}

#[test]
fn shape_along_the_string() {
    // Fig. 26: 10,000 ft, 125 RPM, undamped vs damped; zero at the (practically fixed) top,
    // 1 at the bit; the undamped string swings far more than the damped one.
    let (_, r) = run(
        &thesis_study("10000 ft", &[]),
        VibrationOptions {
            response: false,
            shape_rpm: Some(125.0),
        },
    );
    let shape = r.shape.unwrap();
    assert_eq!(shape.len(), 3);
    for c in &shape {
        assert_eq!(c.x_m.len(), 1000);
        assert!((c.amplitude[0] - 1.0).abs() < 1e-12);
        assert!(c.amplitude[999] < 1e-3, "{}", c.amplitude[999]);
        assert!((c.x_m[999] - 10_000.0 * M_PER_FT).abs() < 1e-9);
        assert!(c.max_boundary_residual < 1e-9);
    }
    let max = |k: usize| shape[k].amplitude.iter().cloned().fold(0.0, f64::max);
    assert!(max(0) > 10.0 && max(1) <= 1.0 + 1e-12 && max(2) < max(0));
}

#[test]
fn free_bit_with_bha_inertia() {
    // Uniform string, fixed top, bit free with tip inertia I: β tan β = I_string / I with
    // β = ωL/c and I_string = ρ_θ L = J G L / c² (hand derivation from the bit condition
    // J G θ'(0) + I ω² θ(0) = 0 and θ = sin(κ(L − x))).
    let jg = 1.2764e6;
    let (l, c, tip) = (3000.0, 3178.4, 500.0);
    let string = TorsionalString::new(
        vec![TorsionalSection {
            name: "DP".into(),
            length: l,
            torsional_rigidity: jg,
            damping: 0.0,
        }],
        c,
        TopCondition::Fixed,
        BitCondition::FreeWithBhaInertia { inertia: tip },
    )
    .unwrap();
    let roots = string.natural_frequencies(10.0);
    assert!(roots.len() >= 3);
    let ratio = jg * l / (c * c) / tip;
    for w in &roots {
        let beta = w * l / c;
        assert!((beta * beta.tan() / ratio - 1.0).abs() < 1e-8, "{w}");
    }
    // heavier BHA, lower first mode; zero BHA inertia gives the quarter wave c/(4L)
    let light = TorsionalString::new(
        string.sections.clone(),
        c,
        TopCondition::Fixed,
        BitCondition::FreeWithBhaInertia { inertia: 0.0 },
    )
    .unwrap();
    let w0 = light.natural_frequencies(10.0)[0];
    assert!((w0 / (std::f64::consts::PI * c / (2.0 * l)) - 1.0).abs() < 1e-10);
    assert!(roots[0] < w0);

    // through the study: the forced response is normalised by the static twist under the
    // bit torque, so it starts at 1 and peaks at the free-bit modes
    let study = three_section_study(&[
        "vibration.bit=FreeWithBhaInertia",
        "vibration.bha_inertia=\"40 kg*m^2\"",
    ]);
    let (s, r) = run(
        &study,
        VibrationOptions {
            response: true,
            shape_rpm: None,
        },
    );
    assert!(
        matches!(s.bit, BitCondition::FreeWithBhaInertia { inertia } if (inertia - 40.0).abs() < 1e-12)
    );
    assert_eq!(r.analytic_formula, AnalyticFormula::FreeFixed);
    let undamped = &r.response.as_ref().unwrap()[0];
    assert!(
        (undamped.max_amplitude[0] - 1.0).abs() < 1e-9,
        "{}",
        undamped.max_amplitude[0]
    );
    let string = torsional_string(&study, &s, &[0.0; 3]).unwrap();
    for m in &r.modes {
        let w = excitation_angular_frequency(m.rpm, 0.25);
        let near = string
            .forced_response(w * (1.0 + 1e-6))
            .unwrap()
            .max_amplitude(1000);
        assert!(near > 1e3, "mode at {} RPM: {near}", m.rpm);
        assert!(
            string
                .forced_response(w * (1.0 + 1e-6))
                .unwrap()
                .max_residual()
                < 1e-9
        );
    }
    // the free bit's first mode is below the prescribed bit's (a quarter wave, not a half)
    let (_, prescribed) = run(&three_section_study(&[]), VibrationOptions::default());
    assert!(r.modes[0].rpm < 0.6 * prescribed.modes[0].rpm);
}

#[test]
fn three_sections_roots_and_consistency() {
    let study = three_section_study(&[]);
    let s = settings(&study).unwrap();
    let string = torsional_string(&study, &s, &[0.0; 3]).unwrap();
    let (_, r) = run(&study, VibrationOptions::default());
    assert_eq!(r.sections.len(), 3);
    assert!(r.modes.len() >= 4);
    // each mode is a root: the characteristic changes sign across ω(1 ± 1e-6)
    for m in &r.modes {
        let w = m.frequency_hz * 2.0 * std::f64::consts::PI;
        assert!(
            string.characteristic(w * (1.0 - 1e-6)).signum()
                != string.characteristic(w * (1.0 + 1e-6)).signum()
        );
        assert!((rpm_of(w, 0.25) - m.rpm).abs() < 1e-9);
    }
    // splitting the drill pipe into two identical sections changes nothing
    let mut split = string.sections.clone();
    let top = split.pop().unwrap();
    split.push(TorsionalSection {
        length: top.length * 0.3,
        ..top.clone()
    });
    split.push(TorsionalSection {
        length: top.length * 0.7,
        ..top.clone()
    });
    let four =
        TorsionalString::new(split, string.shear_wave_speed, string.top, string.bit).unwrap();
    let a = string.natural_frequencies(8.0);
    let b = four.natural_frequencies(8.0);
    assert_eq!(a.len(), b.len());
    for (x, y) in a.iter().zip(&b) {
        assert!((x / y - 1.0).abs() < 1e-9);
    }
    let w = excitation_angular_frequency(137.0, 0.25);
    let damped3 = string
        .with_damping(&[22.0, 4.4, 2.2])
        .unwrap()
        .forced_response(w)
        .unwrap();
    let damped4 = four
        .with_damping(&[22.0, 4.4, 2.2, 2.2])
        .unwrap()
        .forced_response(w)
        .unwrap();
    for x in [0.0, 100.0, 250.0, 1000.0, 4000.0, 5400.0] {
        assert!(
            (damped3.angle(x) - damped4.angle(x)).norm() < 1e-9 * damped3.angle(x).norm().max(1e-3)
        );
    }
    // the collars and HWDP hold little of the low modes' energy
    assert!(r.modes.iter().all(|m| m.dominant_section == "DP"));
}

#[test]
fn collar_modes_appear_at_high_excitation() {
    // Fig. 29: with f_e = 2 the first DC mode shows near 260 RPM (10,000 ft) — the collars'
    // quarter wave c/(4 L₁) = 10,400/1,200 = 8.67 Hz = 260 RPM at f_e = 2 (hand check). In the
    // undamped coupled string it is a run of modes whose energy density peaks in the collars;
    // the one with the largest collar share lies within a mode spacing (16 RPM) of 260.
    let (_, r) = run(
        &thesis_study(
            "10000 ft",
            &[
                "vibration.excitations_per_rotation=2",
                "vibration.rpm_max=400",
            ],
        ),
        VibrationOptions::default(),
    );
    let dc: Vec<_> = r
        .modes
        .iter()
        .filter(|m| m.dominant_section == "DC")
        .collect();
    assert!(dc.len() >= 3);
    assert!(
        dc.windows(2).all(|p| p[1].mode == p[0].mode + 1),
        "one contiguous run"
    );
    let strongest = dc.iter().fold(dc[0], |b, m| {
        if m.dominant_energy_share > b.dominant_energy_share {
            m
        } else {
            b
        }
    });
    assert!((strongest.rpm - 260.0).abs() < 16.0, "{}", strongest.rpm);
    assert!(r
        .modes
        .iter()
        .filter(|m| m.rpm < 190.0)
        .all(|m| m.dominant_section == "DP"));
}

#[test]
fn mode_shapes_have_n_minus_one_nodes() {
    // Fixed–fixed uniform string: mode n is sin(nπx/L) with n − 1 interior nodes (hand check).
    let string = TorsionalString::new(
        vec![TorsionalSection {
            name: "DP".into(),
            length: 3000.0,
            torsional_rigidity: 1.0e6,
            damping: 0.0,
        }],
        3000.0,
        TopCondition::Fixed,
        BitCondition::Prescribed,
    )
    .unwrap();
    for (n, w) in string.natural_frequencies(16.0).iter().enumerate() {
        // 1998 points: no node falls on a sample
        let shape = string.mode_shape(*w, 1998);
        let crossings = shape
            .angle
            .windows(2)
            .filter(|p| p[0].abs() > 1e-9 && p[1].abs() > 1e-9 && p[0].signum() != p[1].signum())
            .count();
        assert_eq!(crossings, n, "mode {}", n + 1);
        let peak = shape.angle.iter().fold(0.0f64, |m, a| m.max(a.abs()));
        assert!((peak - 1.0).abs() < 1e-12);
        for (x, a) in shape.x_m.iter().zip(&shape.angle) {
            let exact = ((n + 1) as f64 * std::f64::consts::PI * x / 3000.0).sin();
            assert!((a.abs() - exact.abs()).abs() < 1e-6);
        }
        assert!((shape.energy_share.iter().sum::<f64>() - 1.0).abs() < 1e-12);
    }
}

#[test]
fn rig_mode_and_resonance_bands_against_the_minimum_rpm() {
    // The default study (18,000 ft, c = √(G/ρ)): the rig's own mode √((k + JG/L)/M) ≈ 0.0064 Hz
    // (1.53 RPM) is reported apart; the chapter-5 minimum RPM (141.0) falls inside mode 2's
    // ±10 % band, and the first resonance-free RPM above it is 1.1 × mode 2.
    let study = load(Source::File(&base()), &[]).unwrap();
    let (_, r) = run(&study, VibrationOptions::default());
    assert_eq!(r.rig_modes.len(), 1);
    let k_string = 1.0
        / r.sections
            .iter()
            .map(|s| s.length_m / s.torsional_rigidity_n_m2)
            .sum::<f64>();
    let TopCondition::Rig { inertia, stiffness } = r.top else {
        panic!()
    };
    let rig_hz = ((stiffness + k_string) / inertia).sqrt() / (2.0 * std::f64::consts::PI);
    assert!(
        (r.rig_modes[0].frequency_hz / rig_hz - 1.0).abs() < 0.01,
        "{} vs {rig_hz}",
        r.rig_modes[0].frequency_hz
    );
    assert!(r.rig_modes[0].rpm < 5.0);
    assert_eq!(r.rig_modes[0].dominant_section, "rig");
    assert!(r.modes.iter().all(|m| m.rpm > 5.0));
    assert_eq!(r.modes.len(), 4);
    let mechanics = stickslip::mechanics::analyse(&study).unwrap();
    assert_eq!(r.min_rpm.min_rpm_t1, mechanics.windows.t1.min_rpm);
    let min = mechanics.windows.t1.min_rpm.unwrap();
    assert!(r.min_rpm.in_resonance_band);
    assert_eq!(r.min_rpm.band_mode, Some(2));
    let m2 = r.modes[1].rpm;
    assert!(min > 0.9 * m2 && min < 1.1 * m2);
    assert!((r.min_rpm.lowest_resonance_free_rpm.unwrap() - 1.1 * m2).abs() < 1e-9);
    // bands are mode × (1 ± 0.1), the free bands fill the rest of 0–300 RPM
    assert!((r.resonance_bands[0].from_rpm - 0.9 * r.modes[0].rpm).abs() < 1e-9);
    assert!((r.resonance_bands[0].to_rpm - 1.1 * r.modes[0].rpm).abs() < 1e-9);
    assert_eq!(r.resonance_free_bands[0].from_rpm, 0.0);
    let covered: f64 = r
        .resonance_bands
        .iter()
        .chain(&r.resonance_free_bands)
        .map(|b| b.to_rpm - b.from_rpm)
        .sum();
    assert!((covered - 300.0).abs() < 1e-9);
    // at 10,000 ft the minimum RPM (≈ 193) is clear of the 128/256 RPM modes
    let (_, shallow) = run(
        &load(
            Source::File(&base()),
            &["well.total_depth=\"10000 ft\"".to_string()],
        )
        .unwrap(),
        VibrationOptions::default(),
    );
    assert!(!shallow.min_rpm.in_resonance_band);
    assert_eq!(
        shallow.min_rpm.lowest_resonance_free_rpm,
        shallow.min_rpm.min_rpm_t1
    );
}

#[test]
fn a_minimum_rpm_outside_the_range_is_not_judged() {
    // base case: min RPM 141.0; with rpm_max = 120 it lies outside the analysed range
    let study = load(
        Source::File(&base()),
        &["vibration.rpm_max=120".to_string()],
    )
    .unwrap();
    let (_, r) = run(&study, VibrationOptions::default());
    assert!(!r.min_rpm.within_rpm_range);
    assert!(!r.min_rpm.in_resonance_band);
    assert_eq!(r.min_rpm.lowest_resonance_free_rpm, None);
    assert!(r.modes.iter().all(|m| m.rpm <= 120.0));
    // and inside the range it is judged
    let (_, full) = run(
        &load(Source::File(&base()), &[]).unwrap(),
        VibrationOptions::default(),
    );
    assert!(full.min_rpm.within_rpm_range);
}

#[test]
fn a_study_without_a_vibration_section_gets_table_8() {
    let start = DEFAULT_STUDY.find("    // Torsional vibration").unwrap();
    let end = start + DEFAULT_STUDY[start..].find("\n    ),\n").unwrap() + "\n    ),\n".len();
    let text = format!("{}{}", &DEFAULT_STUDY[..start], &DEFAULT_STUDY[end..]);
    let loaded = load_text(&text, "no vibration section", None, &[]).unwrap();
    assert!(loaded.file.vibration.is_none());
    let bare = loaded.study;
    let (s, r) = run(&bare, VibrationOptions::default());
    assert!(!s.from_study);
    assert!(r.thesis_defaults);
    // Table 8: γ_DC = 5, γ_DP = 0.5 lbf·ft·s/ft; M_θ = 1.554e8 lbf·ft·s²; k_θ = 250,000 ft·lbf/rad
    assert!((s.damping.damping_n_s[0] - 5.0 * N_PER_LBF).abs() < 1e-12);
    assert!((s.damping.damping_n_s[1] - 0.5 * N_PER_LBF).abs() < 1e-12);
    let (_, full) = run(
        &load(Source::File(&base()), &[]).unwrap(),
        VibrationOptions::default(),
    );
    assert_eq!(r.modes.len(), full.modes.len());
    for (a, b) in r.modes.iter().zip(&full.modes) {
        assert!((a.rpm - b.rpm).abs() < 1e-9);
    }
    assert_eq!(s.top, full.top);
}

#[test]
fn damping_units_are_converted_not_scaled_by_144() {
    // 5 lbf·ft·s/ft = 5 lbf·s = 22.241 N·s; in N·m·s/m the same value.
    let study = thesis_study(
        "10000 ft",
        &["vibration.damping=[(\"DC\", \"22.2411 N*m*s/m\"), (\"DP\", \"0.5 lbf*ft*s/ft\")]"],
    );
    let s = settings(&study).unwrap();
    assert!((s.damping.damping_n_s[0] - 22.2411).abs() < 1e-9);
    assert!((s.damping.damping_n_s[0] / (5.0 * N_PER_LBF) - 1.0).abs() < 1e-5);
    // η² in SI (eq. 6.47) vs the thesis's ft/in⁴/psi script: the damping term differs by 144
    let j2_in4 = std::f64::consts::PI / 32.0 * (5.5f64.powi(4) - 4.778f64.powi(4));
    let (g_psi, w) = (11.2e6, 3.0);
    let script = 0.5 * w / (j2_in4 * g_psi); // [1/ft²] as the script treats it
    let jg_si = j2_in4 * M_PER_IN.powi(4) * 11.2e6 * PA_PER_PSI;
    let si = 0.5 * N_PER_LBF * w / jg_si; // [1/m²]
    let si_per_ft2 = si * M_PER_FT * M_PER_FT;
    assert!(
        (si_per_ft2 / script - 144.0).abs() < 1e-9,
        "{}",
        si_per_ft2 / script
    );
}

// ---------------------------------------------------------------- CLI

/// The binary on `args` with the thesis base case's file as the study.
fn stickslip(args: &[&str]) -> (i32, String, String) {
    crate::util::stickslip(&crate::util::on_thesis(args))
}

#[test]
fn cli_json_has_the_stable_keys() {
    let (code, out, err) = stickslip(&[
        "vibration",
        "--json",
        "--response",
        "--set",
        "well.total_depth=\"10000 ft\"",
        "--set",
        "vibration.shear_wave_speed=\"10400 ft/s\"",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 2);
    for key in ["mode", "frequency_hz", "rpm", "dominant_section"] {
        assert!(!modes[0][key].is_null(), "{key}");
    }
    assert_eq!(modes[0]["mode"], 1);
    assert!((modes[0]["rpm"].as_f64().unwrap() - 128.0).abs() <= 1.0);
    assert_eq!(v["analytic_rpm"].as_array().unwrap().len(), 2);
    assert!((v["shear_wave_speed_m_s"].as_f64().unwrap() - 3169.92).abs() < 1e-9);
    assert_eq!(v["rig_modes"].as_array().unwrap().len(), 1);
    let response = v["response"].as_array().unwrap();
    assert_eq!(response.len(), 3);
    assert_eq!(response[0]["rpm"].as_array().unwrap().len(), 301);
    assert_eq!(response[0]["max_amplitude"].as_array().unwrap().len(), 301);
    assert!(v["min_rpm"]["in_resonance_band"].is_boolean());
    assert!(v.get("shape").is_none());
}

#[test]
fn cli_json_mode_shapes() {
    // The 18,000 ft base case: 4 modes; mode n of the (practically) fixed–fixed string has
    // n − 1 interior nodes, starts at 0 at the (fixed) bit and peaks at 1.
    let (code, out, err) = stickslip(&["vibration", "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let shapes = v["mode_shapes"].as_array().unwrap();
    assert_eq!(shapes.len(), v["modes"].as_array().unwrap().len());
    for (n, shape) in shapes.iter().enumerate() {
        assert_eq!(shape["mode"], n + 1);
        let angle: Vec<f64> = shape["angle"]
            .as_array()
            .unwrap()
            .iter()
            .map(|a| a.as_f64().unwrap())
            .collect();
        assert_eq!(angle.len(), 101);
        assert!(angle[0].abs() < 1e-12);
        assert!((angle.iter().fold(0.0f64, |m, a| m.max(a.abs())) - 1.0).abs() < 1e-12);
        let nodes = angle[1..100]
            .windows(2)
            .filter(|p| p[0].signum() != p[1].signum())
            .count();
        assert_eq!(nodes, n, "mode {}", n + 1);
        let share: f64 = shape["energy_share"]
            .as_array()
            .unwrap()
            .iter()
            .map(|a| a.as_f64().unwrap())
            .sum();
        assert!((share - 1.0).abs() < 1e-12);
    }
}

#[test]
fn cli_human_output_and_csv() {
    let dir = crate::util::scratch("vibration-csv");
    let csv = dir.join("response.csv");
    let (code, out, err) = stickslip(&["vibration", "--response", "--csv", csv.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("Natural frequencies")
            && out.contains("Resonance-free RPM")
            && out.contains("Rig mode 1"),
        "{out}"
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "rpm,undamped,Table 8,Table 8 as the thesis ran it (1/144)"
    );
    assert_eq!(text.lines().count(), 302);
    let shape_csv = dir.join("shape.csv");
    let (code, out, err) = stickslip(&[
        "vibration",
        "--units",
        "si",
        "--shape",
        "125rpm",
        "--csv",
        shape_csv.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("at 125 RPM"), "{out}");
    let text = std::fs::read_to_string(&shape_csv).unwrap();
    assert!(text.starts_with("x_m,"));
    assert_eq!(text.lines().count(), 1001);
}

/// A bad input: exit code 1, a message naming `needle`, and no CSV written.
fn rejects(sets: &[&str], extra: &[&str], needles: &[&str]) {
    let table = if extra.iter().any(|a| a.starts_with("--shape")) {
        ""
    } else {
        "--response"
    };
    let dir = crate::util::scratch("vibration-bad");
    let csv = dir.join("out.csv");
    let mut args = vec![
        "vibration".to_string(),
        "--csv".to_string(),
        csv.to_string_lossy().to_string(),
    ];
    if !table.is_empty() {
        args.push(table.to_string());
    }
    for s in sets {
        args.push("--set".into());
        args.push(s.to_string());
    }
    args.extend(extra.iter().map(|s| s.to_string()));
    let refs: Vec<&str> = args.iter().map(String::as_str).collect();
    let (code, _, err) = stickslip(&refs);
    assert_eq!(code, 1, "{sets:?} {extra:?}: {err}");
    for n in needles {
        assert!(err.contains(n), "{sets:?}: expected `{n}` in: {err}");
    }
    assert!(!csv.exists(), "nothing may be written");
}

#[test]
fn bad_inputs_are_clear_errors() {
    rejects(
        &["vibration.excitations_per_rotation=0"],
        &[],
        &[
            "vibration.excitations_per_rotation",
            "0",
            "greater than zero",
        ],
    );
    rejects(
        &["vibration.excitations_per_rotation=-0.25"],
        &[],
        &["vibration.excitations_per_rotation", "-0.25"],
    );
    rejects(
        &["vibration.damping=[(\"DC\", \"-5 lbf*ft*s/ft\")]"],
        &[],
        &["vibration.damping.0.1", "-5 lbf*ft*s/ft", "negative"],
    );
    rejects(
        &["vibration.damping=[(\"BHA\", \"5 lbf*ft*s/ft\")]"],
        &[],
        &["vibration.damping.0.0", "BHA", "DC, DP"],
    );
    rejects(
        &["vibration.damping=[(\"DC\", \"5 lbf*s/ft\")]"],
        &[],
        &["vibration.damping.0.1", "torsional damping"],
    );
    rejects(
        &["vibration.rpm_max=0"],
        &[],
        &["vibration.rpm_max", "greater than zero"],
    );
    rejects(
        &["vibration.rpm_min=200", "vibration.rpm_max=100"],
        &[],
        &["vibration.rpm_max", "100", "empty or reversed"],
    );
    rejects(&["vibration.rpm_step=0"], &[], &["vibration.rpm_step"]);
    rejects(
        &["string.0.length=\"0 ft\""],
        &[],
        &["string.0.length", "0 ft", "greater than zero"],
    );
    rejects(
        &["vibration.top_inertia=\"-1.554e8 lbf*ft*s^2\""],
        &[],
        &["vibration.top_inertia", "negative"],
    );
    rejects(
        &["vibration.top_stiffness=\"-250000 ft*lbf/rad\""],
        &[],
        &["vibration.top_stiffness", "negative"],
    );
    rejects(
        &[
            "vibration.top_stiffness=\"250000 ft*lbf\"",
            "vibration.top_inertia=\"1 kg\"",
        ],
        &[],
        &["vibration.top_inertia", "rotational inertia"],
    );
    rejects(
        &[
            "vibration.bit=FreeWithBhaInertia",
            "vibration.top_stiffness=\"0 ft*lbf/rad\"",
        ],
        &[],
        &["vibration.top_stiffness", "free bit"],
    );
    rejects(
        &["vibration.bha_inertia=\"40 kg*m^2\""],
        &[],
        &["vibration.bha_inertia", "FreeWithBhaInertia"],
    );
    rejects(
        &[
            "vibration.bit=FreeWithBhaInertia",
            "vibration.bha_inertia=\"-40 kg*m^2\"",
        ],
        &[],
        &["vibration.bha_inertia", "negative"],
    );
    rejects(
        &["vibration.resonance_margin=1.5"],
        &[],
        &["vibration.resonance_margin", "1.5"],
    );
    rejects(&["vibration.points=1"], &[], &["vibration.points"]);
    rejects(
        &["vibration.shear_wave_speed=\"0 ft/s\""],
        &[],
        &["vibration.shear_wave_speed", "greater than zero"],
    );
    rejects(
        &["vibration.response_cases=[]"],
        &[],
        &["vibration.response_cases"],
    );
    rejects(&["vibration.wobble=3"], &[], &["wobble"]);
    rejects(&[], &["--shape=-5rpm"], &["--shape", "zero or more"]);
    rejects(&[], &["--shape", "fast"], &["--shape"]);
    // --csv needs exactly one table
    let (code, _, err) = stickslip(&["vibration", "--csv", "/tmp/never-written.csv"]);
    assert_eq!(code, 1);
    assert!(err.contains("--csv"), "{err}");
    assert!(!std::path::Path::new("/tmp/never-written.csv").exists());
}

#[test]
fn the_model_rejects_bad_strings() {
    let section = |length: f64, damping: f64| TorsionalSection {
        name: "DP".into(),
        length,
        torsional_rigidity: 1.0e6,
        damping,
    };
    let rig = TopCondition::Rig {
        inertia: 1.0,
        stiffness: 1.0,
    };
    assert!(
        TorsionalString::new(vec![], 3000.0, rig, BitCondition::Prescribed)
            .unwrap_err()
            .to_string()
            .contains("no sections")
    );
    assert!(TorsionalString::new(
        vec![section(0.0, 0.0)],
        3000.0,
        rig,
        BitCondition::Prescribed
    )
    .unwrap_err()
    .to_string()
    .contains("length 0 m"));
    assert!(TorsionalString::new(
        vec![section(100.0, -1.0)],
        3000.0,
        rig,
        BitCondition::Prescribed
    )
    .unwrap_err()
    .to_string()
    .contains("damping -1"));
    assert!(TorsionalString::new(
        vec![section(100.0, 0.0)],
        0.0,
        rig,
        BitCondition::Prescribed
    )
    .unwrap_err()
    .to_string()
    .contains("shear-wave speed"));
    assert!(TorsionalString::new(
        vec![section(100.0, 0.0)],
        3000.0,
        TopCondition::Rig {
            inertia: -1.0,
            stiffness: 1.0
        },
        BitCondition::Prescribed
    )
    .unwrap_err()
    .to_string()
    .contains("top inertia"));
    assert!(TorsionalString::new(
        vec![section(100.0, 0.0)],
        3000.0,
        TopCondition::Rig {
            inertia: 1.0,
            stiffness: -1.0
        },
        BitCondition::Prescribed
    )
    .unwrap_err()
    .to_string()
    .contains("top stiffness"));
    let ok = TorsionalString::new(
        vec![section(100.0, 0.0)],
        3000.0,
        rig,
        BitCondition::Prescribed,
    )
    .unwrap();
    assert!(ok.forced_response(-1.0).is_err());
    assert!(ok.with_damping(&[1.0, 2.0]).is_err());
}

// ---------------------------------------------------------------- properties

use proptest::prelude::*;

fn arbitrary_string() -> impl Strategy<Value = TorsionalString> {
    let section = (
        10.0f64..3000.0,
        1.0e5f64..1.0e8,
        prop_oneof![Just(0.0), 0.0f64..200.0],
    );
    (
        proptest::collection::vec(section, 1..5),
        3000.0f64..3300.0,
        prop_oneof![
            Just(TopCondition::Fixed),
            (0.0f64..3.0e8, 0.0f64..1.0e6).prop_map(|(inertia, stiffness)| TopCondition::Rig {
                inertia,
                stiffness: stiffness + 1.0
            })
        ],
        prop_oneof![
            Just(BitCondition::Prescribed),
            (0.0f64..500.0).prop_map(|inertia| BitCondition::FreeWithBhaInertia { inertia })
        ],
    )
        .prop_map(|(sections, c, top, bit)| {
            let sections = sections
                .into_iter()
                .enumerate()
                .map(
                    |(k, (length, torsional_rigidity, damping))| TorsionalSection {
                        name: format!("S{k}"),
                        length,
                        torsional_rigidity,
                        damping,
                    },
                )
                .collect();
            TorsionalString::new(sections, c, top, bit).unwrap()
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

    /// Any string of 1–4 sections, any end conditions, any damping: the forced response meets
    /// every boundary and joint condition to 1e-9 and its envelope is finite and ≥ 0. The one
    /// refusal allowed is an undamped resonance hit exactly, which is isolated: ω·(1 + 1e-7)
    /// then answers.
    #[test]
    fn any_string_meets_its_boundary_conditions(string in arbitrary_string(), w in 0.0f64..60.0) {
        let (w, r) = match string.forced_response(w) {
            Ok(r) => (w, r),
            Err(e) => {
                prop_assert!(e.to_string().contains("singular"), "ω = {w}: {e}");
                let nudged = w * (1.0 + 1e-7) + 1e-9;
                match string.forced_response(nudged) {
                    Ok(r) => (nudged, r),
                    Err(e) => return Err(TestCaseError::fail(format!("ω = {w} and {nudged}: {e}"))),
                }
            }
        };
        for res in r.residuals() {
            prop_assert!(res.relative < 1e-9, "{} = {:e} at ω = {w}", res.condition, res.relative);
        }
        let a = r.max_amplitude(200);
        prop_assert!(a.is_finite() && a >= 0.0, "envelope {a} at ω = {w}");
    }

    /// Every natural frequency found is a sign change of the undamped characteristic and is
    /// ascending.
    #[test]
    fn natural_frequencies_are_roots(string in arbitrary_string()) {
        let undamped = string.with_damping(&vec![0.0; string.sections.len()]).unwrap();
        let roots = undamped.natural_frequencies(20.0);
        for pair in roots.windows(2) {
            prop_assert!(pair[1] > pair[0]);
        }
        for &w in &roots {
            let (lo, hi) = (undamped.characteristic(w * (1.0 - 1e-7)), undamped.characteristic(w * (1.0 + 1e-7)));
            prop_assert!(lo.signum() != hi.signum() || lo == 0.0 || hi == 0.0, "ω = {w}: {lo} {hi}");
        }
    }
}
