//! Property tests: the loader never panics; random studies drawn from inside the plausible
//! envelope (`input::envelope::ENVELOPE`) keep the invariants every layer promises, the
//! study's site operability included; the operability functions keep their shares in [0, 1]
//! on random sea states too.
//!
//! Case counts keep the module under 30 s in a debug build: 256 each for the cheap loader
//! properties, 24 random studies through mechanics, concepts, operability and scoring (steps
//! of 5–30 m), 64 J-shapes at a 1 m step, 32 straight holes, 48 random sites.

use proptest::prelude::*;
use stickslip::domain::scoring::Method;
use stickslip::domain::WindowMethod;
use stickslip::input::envelope::ENVELOPE;
use stickslip::input::{self, Source};
use stickslip::mechanics::{self, analyse};
use stickslip::metocean::operability::{
    assess, concept_operability, default_rpm_grid, heave_of_states, monthly_operability,
    no_rotation_operability, operability_at, Criterion, SeaState,
};
use stickslip::metocean::rao::Rao;
use stickslip::results::operability::operability_inputs;
use stickslip::scoring::{concept_inputs, score_study, ScoringExtras};

/// The plausible range of `field` in the unit of its envelope row, and that unit's label.
fn plausible(field: &str) -> (f64, f64, &'static str) {
    match ENVELOPE.iter().find(|r| r.field == field) {
        Some(r) => (r.plausible.0, r.plausible.1, r.unit.label),
        None => panic!("no envelope row `{field}`"),
    }
}

/// A point `t` ∈ [0, 1] of the plausible range of `field`, written with its unit.
fn at(field: &str, t: f64) -> (f64, String) {
    let (lo, hi, unit) = plausible(field);
    let v = lo + t * (hi - lo);
    (v, format!("{v} {unit}").trim().to_string())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    /// Arbitrary text: an error or a study, never a panic.
    #[test]
    fn loader_never_panics_on_arbitrary_text(text in "\\PC{0,400}") {
        let _ = input::load_text(&text, "fuzz", None, &[]);
    }

    /// Randomly mutated copies of the default study: an error or a study, never a panic.
    #[test]
    fn loader_never_panics_on_mutated_studies(edits in proptest::collection::vec((0usize..2000, 0usize..8, "\\PC{0,6}"), 1..6)) {
        let mut text = input::THESIS_STUDY.to_string();
        for (pos, cut, insert) in edits {
            let mut p = pos % (text.len() + 1);
            while !text.is_char_boundary(p) { p -= 1; }
            let mut end = (p + cut).min(text.len());
            while !text.is_char_boundary(end) { end += 1; }
            text.replace_range(p..end, &insert);
        }
        if let Ok(loaded) = input::load_text(&text, "mutated", None, &[]) {
            // a study that loads must also analyse without panicking (errors allowed)
            let _ = analyse(&loaded.study);
        }
    }

    /// The `--set` RON tree parser on arbitrary text, and with an override applied to mutated
    /// studies: never a panic, and a parsed tree prints back to text that parses the same.
    #[test]
    fn ron_tree_never_panics_and_round_trips(text in "\\PC{0,300}") {
        if let Ok(node) = stickslip::input::tree::parse(&text) {
            prop_assert_eq!(stickslip::input::tree::parse(&node.to_ron()).ok(), Some(node));
        }
        let _ = input::apply_overrides(&text, "fuzz", &["friction=0.2".to_string()]);
    }

    /// Random `--set` overrides: never a panic.
    #[test]
    fn overrides_never_panic(path in "[a-z_.0-9]{0,20}", value in "\\PC{0,20}") {
        let _ = input::load(Source::Thesis, &[format!("{path}={value}")]);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    /// Hoisting a hole that never dips past horizontal: tension never decreases going up
    /// (beyond 90° cos θ < 0 and it may); torque never decreases going up; x_crit is
    /// μ·Σ|N|/k (eq. 5.17); lowering ≤ static ≤ hoisting at the surface.
    #[test]
    fn torque_and_drag_monotone(mu in 0.0f64..0.6, sail in 0.0f64..=90.0, td in 3000.0f64..7000.0, build in 1.0f64..6.0) {
        let sets = vec![
            format!("friction={mu}"),
            format!("well=JShape(kick_off: \"800 m\", build_rate: \"{build} deg/30 m\", sail_angle: \"{sail} deg\", total_depth: \"{td} m\")"),
        ];
        let loaded = input::load_study(Source::Thesis, &sets);
        // only the builds that fit in the total depth describe a well; count the others as rejects
        prop_assume!(loaded.is_ok());
        let Ok(study) = loaded else { return Ok(()); };
        let sol = mechanics::solve(&study).unwrap();
        for w in sol.hoisting.tension.windows(2) {
            prop_assert!(w[0] >= w[1] - 1e-6, "tension decreases upward: {} above {}", w[0], w[1]);
        }
        for w in sol.hoisting.torque.windows(2) {
            prop_assert!(w[0] >= w[1] - 1e-9);
        }
        for w in sol.statik.torque.windows(2) {
            prop_assert!(w[0] >= w[1] - 1e-9);
        }
        let r = analyse(&study).unwrap();
        prop_assert!((r.critical_displacement_m - mu * sol.hoisting.total_normal / r.axial_stiffness_n_per_m).abs() <= 1e-9 * (1.0 + r.critical_displacement_m));
        prop_assert!(r.surface_tension_lower_n <= r.surface_tension_static_n + 1e-6);
        prop_assert!(r.surface_tension_static_n <= r.surface_tension_hoist_n + 1e-6);
    }
}

/// A random study inside the plausible envelope: friction, buoyancy factor, heave height and
/// period, kick-off, build rate, sail angle, total depth and the collars' length, each drawn
/// as a point of its plausible range; the geometry is then made to fit (the kick-off within
/// the first half of the well, the sail angle cut so that the build ends above TD, the
/// collars at most a third of the string), which keeps every value inside its range.
#[derive(Clone, Debug)]
struct Draw {
    friction: f64,
    buoyancy: f64,
    height: f64,
    period: f64,
    kick_off: f64,
    build: f64,
    sail: f64,
    total_depth: f64,
    collars: f64,
    step: f64,
    method: Method,
}

fn draws() -> impl Strategy<Value = Draw> {
    (
        (0.0f64..=1.0, 0.0f64..=1.0, 0.0f64..=1.0, 0.0f64..=1.0),
        (0.0f64..=1.0, 0.0f64..=1.0, 0.0f64..=1.0, 0.0f64..=1.0),
        (0.0f64..=1.0, 5.0f64..=30.0, 0usize..3),
    )
        .prop_map(|((f, b, h, p), (k, r, a, d), (c, step, m))| Draw {
            friction: f,
            buoyancy: b,
            height: h,
            period: p,
            kick_off: k,
            build: r,
            sail: a,
            total_depth: d,
            collars: c,
            step,
            method: [Method::WeightedSum, Method::WeightedProduct, Method::Topsis][m],
        })
}

/// The `--set` overrides of a draw.
fn overrides(d: &Draw) -> Vec<String> {
    let (mu, _) = at("friction", d.friction);
    let (bf, _) = at("buoyancy_factor", d.buoyancy);
    let (_, height) = at("heave.height", d.height);
    let (_, period) = at("heave.period", d.period);
    let (td, _) = at("well.total_depth", d.total_depth);
    // the step fits the shortest section and the well
    let td = td.max(4.0 * d.step);
    let (kop, _) = at("well.kick_off", d.kick_off);
    let kop = kop.min(0.5 * td);
    let (build, _, build_unit) = {
        let (lo, hi, u) = plausible("well.build_rate");
        // a build rate of zero cannot reach a sail angle: start a hair above the range's 0
        let lo = lo.max(0.01 * hi);
        (lo + d.build * (hi - lo), (), u)
    };
    let (sail_deg, _) = at("well.sail_angle", d.sail);
    // deg of build per metre, and the sail angle the rest of the well can reach
    let per_m = build / 30.0;
    let sail_deg = sail_deg.min(0.9 * (td - kop) * per_m);
    // above 90° the tangent climbs: keep the bit below the rig floor, TVD = kop + R·sin θ +
    // (td − kop − R·θ)·cos θ > 0 with R = 1 / (build per metre in rad)
    let sail_deg = {
        let theta = sail_deg.to_radians();
        let radius = 1.0 / per_m.to_radians();
        let tvd = kop + radius * theta.sin() + (td - kop - radius * theta) * theta.cos();
        if tvd > 0.0 {
            sail_deg
        } else {
            sail_deg.min(90.0)
        }
    };
    let (dc, _) = at("string.*.length", d.collars);
    let dc = dc.clamp(d.step, td / 3.0);
    vec![
        format!("friction={mu}"),
        format!("buoyancy_factor={bf}"),
        format!("heave=(height: \"{height}\", period: \"{period}\")"),
        format!("well=JShape(kick_off: \"{kop} m\", build_rate: \"{build} {build_unit}\", sail_angle: \"{sail_deg} deg\", total_depth: \"{td} m\")"),
        format!("string.0.length=\"{dc} m\""),
        // the simulator's elements fit the shortest section (10 m, or the collars)
        format!("simulation.element_length=\"{} m\"", dc.min(10.0)),
        format!("step=\"{} m\"", d.step),
        // the study's own length sweep, which the collars must fit too
        format!("sweeps.lengths=[\"{td} m\"]"),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    /// Through mechanics, concepts, operability and scoring: hoisting tension ≥ static ≥
    /// lowering at every node (each element adds w·ΔL·cos θ̄ ± μ|N| to the node below it, and
    /// |N| ≥ 0); torque never decreases going up; every minimum RPM finite and ≥ 0 or absent;
    /// x_crit and the twist finite and ≥ 0; the concepts evaluate; every operability share at
    /// the study's site in [0, 1], never falling with speed, and each concept's at least the
    /// no-rotation share; the ranking of every method, with the derived criteria from these
    /// models, is a permutation of the concepts, with ranks 1…m.
    #[test]
    fn plausible_studies_keep_every_layers_invariants(d in draws()) {
        let sets = overrides(&d);
        let loaded = match input::load(Source::Thesis, &sets) {
            Ok(l) => l,
            Err(e) => return Err(TestCaseError::fail(format!("{sets:?}: a plausible study must load: {e}"))),
        };
        // inside the plausible envelope: no warning either
        prop_assert!(loaded.warnings.is_empty(), "{sets:?}: {:?}", loaded.warnings);
        let mut study = loaded.study;
        let sol = mechanics::solve(&study).map_err(|e| TestCaseError::fail(e.to_string()))?;
        let n = sol.grid.md.len();
        prop_assert!(n >= 2);
        for i in 0..n {
            let (h, s, l) = (sol.hoisting.tension[i], sol.statik.tension[i], sol.lowering.tension[i]);
            let tol = 1e-9 * h.abs().max(1.0);
            prop_assert!(h >= s - tol && s >= l - tol, "{sets:?} node {i} at {} m: {h} / {s} / {l}", sol.grid.md[i]);
        }
        for w in sol.hoisting.torque.windows(2) {
            prop_assert!(w[0] >= w[1] - 1e-9 * w[1].abs().max(1.0));
        }
        let r = analyse(&study).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert!(r.critical_displacement_m.is_finite() && r.critical_displacement_m >= 0.0);
        prop_assert!(r.twist_rad.is_finite() && r.twist_rad >= 0.0);
        for (what, rpm) in [
            ("t1", r.windows.t1.min_rpm),
            ("t2", r.windows.t2.min_rpm),
            ("t1 exact", r.windows_exact.t1.min_rpm),
            ("t1 grid", r.windows_thesis_grid.t1.min_rpm),
        ] {
            if let Some(v) = rpm {
                prop_assert!(v.is_finite() && v >= 0.0, "{sets:?}: min RPM {what} = {v}");
            }
        }
        let concepts = stickslip::concepts::evaluate(&study, &r)
            .map_err(|e| TestCaseError::fail(format!("{sets:?}: concepts: {e}")))?;
        // operability at the study's site (the time-domain spot check off: it is the
        // simulator's, tested on its own)
        study.operability.spot_check_connections = 0;
        let op = stickslip::results::operability::analyse(&study, &r, &concepts)
            .map_err(|e| TestCaseError::fail(format!("{sets:?}: operability: {e}")))?;
        let share = |v: f64| (0.0..=1.0 + 1e-12).contains(&v);
        prop_assert!(share(op.no_rotation_operability), "{}", op.no_rotation_operability);
        for m in &op.no_rotation_monthly {
            prop_assert!(share(m.operability), "{m:?}");
        }
        let mut previous = 0.0;
        for p in &op.operability_vs_rpm {
            prop_assert!(share(p.operability) && p.operability >= previous - 1e-12, "{p:?} after {previous}");
            previous = p.operability;
        }
        for c in &op.concepts {
            prop_assert!(share(c.operability) && share(c.operability_other_basis), "{c:?}");
            prop_assert!(c.monthly.iter().all(|m| share(m.operability)), "{c:?}");
            // a concept is operable at least where no rotation is needed
            prop_assert!(c.operability >= op.no_rotation_operability - 1e-12, "{} {} < {}", c.name, c.operability, op.no_rotation_operability);
        }
        study.scoring.method = d.method;
        study.scoring.samples = 0;
        let mut models = concept_inputs(&concepts);
        models.extend(operability_inputs(&op));
        let extras = ScoringExtras { force_derived: true, ..ScoringExtras::default() };
        let scored = score_study(&study.scoring, Ok(models), &extras, &|_| {})
            .map_err(|e| TestCaseError::fail(format!("{sets:?}: scoring: {e}")))?;
        let m = scored.concepts.len();
        prop_assert!(m >= 1);
        let mut ranking = scored.ranking.clone();
        let mut names = scored.concepts.clone();
        ranking.sort();
        names.sort();
        prop_assert_eq!(ranking, names, "{:?}", d.method);
        prop_assert_eq!(scored.recommendation.clone(), scored.ranking[0].clone());
        prop_assert!(scored.ranks.iter().all(|&k| (1..=m).contains(&k)), "{:?}", scored.ranks);
        prop_assert!(scored.scores.iter().all(|s| s.is_finite()), "{:?}", scored.scores);
    }
}

/// A straight survey at `inclination_deg` from the surface to `length` m.
fn straight_study(
    dir: &std::path::Path,
    inclination_deg: f64,
    length: f64,
    mu: f64,
) -> stickslip::domain::Study {
    std::fs::write(
        dir.join("straight.csv"),
        format!("md,inc,azi\n0,{inclination_deg},30\n{length},{inclination_deg},30\n"),
    )
    .unwrap();
    match input::load_text(
        input::THESIS_STUDY,
        "straight",
        Some(dir.to_path_buf()),
        &[
            "well=Survey(file: \"straight.csv\")".into(),
            format!("friction={mu}"),
        ],
    ) {
        Ok(l) => l.study,
        Err(e) => panic!("{inclination_deg} deg, {length} m, μ {mu}: {e}"),
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 32, ..ProptestConfig::default() })]

    /// On a straight inclined hole N = w·sin θ per metre whatever μ is, so x_crit = μ·Σ|N|/k is
    /// proportional to μ (eq. 5.17), for any two friction factors of the plausible range.
    /// Straight holes from the rig floor go down: above 90° the bit would rise above the
    /// floor, which the hydraulics layer rejects as impossible geometry.
    #[test]
    fn x_crit_is_proportional_to_mu_on_any_straight_hole(
        inc in 1.0f64..89.0,
        length in 500.0f64..6000.0,
        a in 0.0f64..=1.0,
        b in 0.0f64..=1.0,
    ) {
        let dir = crate::util::scratch("prop-straight");
        let (mu_a, _) = at("friction", a);
        let (mu_b, _) = at("friction", b);
        let xa = analyse(&straight_study(&dir, inc, length, mu_a)).unwrap().critical_displacement_m;
        let xb = analyse(&straight_study(&dir, inc, length, mu_b)).unwrap().critical_displacement_m;
        prop_assert!(xa > 0.0 && xb > 0.0);
        prop_assert!((xa / xb - mu_a / mu_b).abs() <= 1e-9 * (mu_a / mu_b), "{xa} / {xb} vs {mu_a} / {mu_b}");
    }
}

/// A random site: 1–12 sea states from the plausible JONSWAP ranges with random weights
/// (normalised to sum 1) and months, a one-degree-of-freedom RAO, a time in slips, and the
/// string's criterion.
fn sites() -> impl Strategy<Value = (Vec<SeaState>, Rao, f64, Criterion)> {
    let (hs_lo, hs_hi, _) = plausible("simulation.jonswap.significant_height");
    let (tp_lo, tp_hi, _) = plausible("simulation.jonswap.peak_period");
    let (g_lo, g_hi, _) = plausible("simulation.jonswap.gamma");
    let state = (
        hs_lo..=hs_hi,
        tp_lo..=tp_hi,
        g_lo..=g_hi,
        0.0f64..=1.0,
        proptest::option::of(1u8..=12),
    );
    (
        proptest::collection::vec(state, 1..12),
        (10.0f64..35.0, 0.02f64..0.5),
        30.0f64..900.0,
        (0.0f64..5.0, 0.0f64..100.0, 0.25f64..=1.0, any::<bool>()),
    )
        .prop_map(|(raw, (tn, zeta), slips, (x, twist, f, grid))| {
            let total: f64 = raw.iter().map(|s| s.3).sum::<f64>().max(1e-12);
            let n = raw.len() as f64;
            let states = raw
                .into_iter()
                .map(|(hs_m, tp_s, gamma, w, month)| SeaState {
                    hs_m,
                    tp_s,
                    gamma,
                    probability: if total > 1e-12 { w / total } else { 1.0 / n },
                    month,
                })
                .collect();
            let rao = Rao::one_dof(tn, zeta).unwrap();
            let criterion = Criterion {
                x_crit_m: x,
                twist_rad: twist,
                restore_fraction: f,
                window_method: if grid {
                    WindowMethod::ThesisGrid
                } else {
                    WindowMethod::Exact
                },
            };
            (states, rao, slips, criterion)
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    /// Every operability share is in [0, 1]; it never falls as the speed rises (a state met
    /// at one speed is met at any higher one); the share without rotation is at most the
    /// share at 0 rpm; every month's share is in [0, 1]; a concept's operability is the
    /// share at its speed.
    #[test]
    fn operability_shares_are_in_0_1((states, rao, slips, criterion) in sites()) {
        let assessed = assess(&heave_of_states(&states, &rao, slips), &criterion);
        prop_assert_eq!(assessed.len(), states.len());
        let none = no_rotation_operability(&assessed);
        prop_assert!((0.0..=1.0 + 1e-12).contains(&none), "{none}");
        let mut previous = none;
        for rpm in default_rpm_grid() {
            let o = operability_at(&assessed, rpm);
            prop_assert!((0.0..=1.0 + 1e-12).contains(&o), "{o} at {rpm} rpm");
            prop_assert!(o >= previous - 1e-12, "{o} at {rpm} rpm after {previous}");
            previous = o;
        }
        for rpm in [0.0, 60.0, 141.0, 400.0] {
            for m in monthly_operability(&assessed, rpm) {
                prop_assert!((0.0..=1.0 + 1e-12).contains(&m.operability), "{m:?}");
            }
            let c = concept_operability(&assessed, rpm);
            prop_assert!((c.operability - operability_at(&assessed, rpm)).abs() < 1e-15);
        }
    }
}

/// On an inclined straight hole the normal force is w·sin θ whatever μ is: x_crit ∝ μ.
#[test]
fn x_crit_is_proportional_to_mu_on_a_slant_hole() {
    let dir = crate::util::scratch_with(
        "prop-slant",
        &[("slant.csv", "md,inc,azi\n0,45,0\n3000,45,0\n")],
    );
    let x = |mu: f64| {
        let s = input::load_text(
            crate::util::THESIS_BASE,
            "slant",
            Some(dir.to_path_buf()),
            &[
                "well=Survey(file: \"slant.csv\")".into(),
                format!("friction={mu}"),
            ],
        )
        .unwrap()
        .study;
        analyse(&s).unwrap().critical_displacement_m
    };
    let base = x(0.1);
    for mu in [0.05, 0.2, 0.35, 0.6] {
        assert!((x(mu) / base - mu / 0.1).abs() < 1e-9);
    }
}
