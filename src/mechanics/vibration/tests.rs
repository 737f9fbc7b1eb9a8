use super::*;

fn uniform(length: f64, top: TopCondition, bit: BitCondition) -> TorsionalString {
    TorsionalString::new(
        vec![TorsionalSection {
            name: "DP".into(),
            length,
            torsional_rigidity: 1.0e6,
            damping: 0.0,
        }],
        3200.0,
        top,
        bit,
    )
    .unwrap()
}

#[test]
fn brent_finds_cosine_root() {
    // hand check: cos x = 0 at π/2
    let r = brent(f64::cos, 1.0, 2.0, 1f64.cos(), 2f64.cos());
    assert!((r - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
}

#[test]
fn fixed_fixed_uniform_string_has_n_pi_c_over_l() {
    // hand check: sin(ωL/c) = 0 ⇒ ω_n = nπc/L
    let s = uniform(1000.0, TopCondition::Fixed, BitCondition::Prescribed);
    let roots = s.natural_frequencies(40.0);
    let expected: Vec<f64> = (1..)
        .map(|n| n as f64 * std::f64::consts::PI * 3.2)
        .take_while(|w| *w <= 40.0)
        .collect();
    assert_eq!(roots.len(), expected.len());
    for (r, e) in roots.iter().zip(&expected) {
        assert!((r / e - 1.0).abs() < 1e-12, "{r} vs {e}");
    }
}

#[test]
fn free_fixed_uniform_string_is_a_quarter_wave() {
    // hand check: cos(ωL/c) = 0 ⇒ ω_n = (2n−1)πc/(2L)
    let s = uniform(
        1000.0,
        TopCondition::Fixed,
        BitCondition::FreeWithBhaInertia { inertia: 0.0 },
    );
    let roots = s.natural_frequencies(20.0);
    assert!((roots[0] / (std::f64::consts::PI * 3.2 / 2.0) - 1.0).abs() < 1e-12);
    assert!((roots[1] / (3.0 * std::f64::consts::PI * 3.2 / 2.0) - 1.0).abs() < 1e-12);
}

#[test]
fn static_response_is_linear_twist() {
    // ω = 0, prescribed bit under a spring: θ falls linearly from 1 at the bit to
    // (l/JG)^-1 / ((l/JG)^-1 + k) at the top — hand check.
    let s = uniform(
        1000.0,
        TopCondition::Rig {
            inertia: 1.0,
            stiffness: 1000.0,
        },
        BitCondition::Prescribed,
    );
    let r = s.forced_response(0.0).unwrap();
    let string_stiffness = 1.0e6 / 1000.0;
    let top = string_stiffness / (string_stiffness + 1000.0);
    assert!((r.angle(1000.0).re - top).abs() < 1e-12);
    assert!((r.angle(500.0).re - (1.0 + top) / 2.0).abs() < 1e-12);
    assert!((r.max_amplitude(1000) - 1.0).abs() < 1e-12);
}

#[test]
fn recurrence_matches_direct_evaluation() {
    let s = TorsionalString::new(
        vec![
            TorsionalSection {
                name: "DC".into(),
                length: 91.44,
                torsional_rigidity: 7.5e6,
                damping: 22.0,
            },
            TorsionalSection {
                name: "DP".into(),
                length: 2956.56,
                torsional_rigidity: 1.25e6,
                damping: 2.2,
            },
        ],
        3170.0,
        TopCondition::Rig {
            inertia: 2.1e8,
            stiffness: 3.4e5,
        },
        BitCondition::Prescribed,
    )
    .unwrap();
    for w in [0.3, 3.3, 30.0] {
        let r = s.forced_response(w).unwrap();
        let (x, a) = r.envelope(301);
        for (xi, ai) in x.iter().zip(&a) {
            assert!((r.angle(*xi).norm() - ai).abs() < 1e-9 * ai.max(1.0));
        }
        assert!(r.max_residual() < 1e-12, "{w}: {:?}", r.residuals());
    }
}
