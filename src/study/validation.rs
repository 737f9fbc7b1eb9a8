//! The thesis's published numbers beside the product's, for the embedded base case
//! (Skrettingland 2020, Table 1 inputs), and the thesis errors the product corrects.
//!
//! This checks the model, not the user's study: it always runs on
//! `concepts/thesis-base.ron`, with the thesis's 0.05 s grid-search windows where the thesis
//! used them (Table 5, eqs. 5.31–5.33) and the exact windows shown beside them.

use serde::{Deserialize, Serialize};

use crate::input::{self, Source, Study, WindowMethod};
use crate::mechanics::{self, MechanicsResult};
use crate::units::M_PER_FT;

/// One published number, ours beside it, in the thesis's unit.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct ValidationRow {
    /// where the thesis prints it ("Table 2", "eq. 5.17", "appendix K", …)
    pub source: String,
    pub quantity: String,
    /// the thesis's unit, used for `thesis`, `ours`, `exact`, `tolerance`, `difference`
    pub unit: String,
    /// `None`: the thesis prints "no upper limit"
    pub thesis: Option<f64>,
    /// `None`: unbounded
    pub ours: Option<f64>,
    /// the same quantity with exact (closed-form) windows, where the row depends on them
    pub exact: Option<f64>,
    /// accepted |ours − thesis|: the stated tolerance or half the last printed digit
    pub tolerance: f64,
    pub difference: Option<f64>,
    pub difference_percent: Option<f64>,
    pub agrees: bool,
}

/// A thesis error the product does not copy.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Correction {
    pub topic: String,
    /// section, equation, table or appendix of the thesis
    pub location: String,
    pub thesis: String,
    pub product: String,
    /// the project issue that specifies the correction
    pub issue: u32,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Validation {
    pub study: String,
    pub rows: Vec<ValidationRow>,
    pub corrections: Vec<Correction>,
    pub agreeing: usize,
    pub total: usize,
}

fn row(
    source: &str,
    quantity: &str,
    unit: &str,
    thesis: Option<f64>,
    ours: Option<f64>,
    exact: Option<f64>,
    tolerance: f64,
) -> ValidationRow {
    let difference = match (thesis, ours) {
        (Some(t), Some(o)) => Some(o - t),
        _ => None,
    };
    let difference_percent = match (thesis, difference) {
        (Some(t), Some(d)) if t != 0.0 => Some(d / t.abs() * 100.0),
        _ => None,
    };
    let agrees = match (thesis, ours) {
        (None, None) => true,
        (Some(_), Some(_)) => difference.is_some_and(|d| d.abs() <= tolerance),
        _ => false,
    };
    ValidationRow {
        source: source.into(),
        quantity: quantity.into(),
        unit: unit.into(),
        thesis,
        ours,
        exact,
        tolerance,
        difference,
        difference_percent,
        agrees,
    }
}

/// Tolerance of a value printed with `decimals` decimals, or `relative` of it, the larger.
fn tol(thesis: f64, decimals: i32, relative: f64) -> f64 {
    (0.5 * 10f64.powi(-decimals)).max(relative * thesis.abs())
}

/// A row of Table 2: (label, tension [kN], torque [kN·m], normal above, below [N/m]).
type Table2Row = (&'static str, f64, f64, Option<f64>, Option<f64>);

/// Table 2 (section 4.2).
const TABLE_2: &[Table2Row] = &[
    ("Surface", 904.1, 22.4, None, Some(0.0)),
    ("KOP", 642.3, 22.4, Some(0.0), Some(-747.0)),
    ("EOB", 338.6, 15.2, Some(-136.0), Some(258.0)),
    ("Top of BHA", 44.8, 2.0, Some(258.0), Some(1379.0)),
    ("TD", 0.0, 0.0, Some(1379.0), None),
];

/// Table 5 (section 5.3.1): length [ft], x_crit [m], T1 [s], T2 [s] (None = "No upper limit").
const TABLE_5: &[(f64, f64, Option<f64>, Option<f64>)] = &[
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

/// Appendix K, `Twist` for L = 8,000:2,000:22,000 ft [rad].
const APPENDIX_K_TWIST: &[f64] = &[
    7.9705, 14.0761, 21.8214, 31.5731, 43.1200, 55.8950, 69.8716, 85.0267,
];

fn base_study() -> Result<Study, String> {
    input::load(Source::Default, &[]).map_err(|e| format!("embedded thesis base case: {e}"))
}

fn at_length(
    base: &Study,
    length_ft: f64,
    windows: WindowMethod,
) -> Result<MechanicsResult, String> {
    let mut s = base.with_total_depth(length_ft * M_PER_FT)?;
    s.windows = windows;
    mechanics::analyse(&s)
}

/// Run the embedded base case and set it beside the thesis.
pub fn against_thesis() -> Result<Validation, String> {
    let base = base_study()?;
    let mut rows = Vec::new();
    let m = mechanics::analyse(&base)?;

    // Table 2: five rows, ±0.5 % or the printed digit.
    for &(label, tension_kn, torque_knm, above, below) in TABLE_2 {
        let p = m.key_points.iter().find(|p| p.label == label);
        let src = "Table 2";
        rows.push(row(
            src,
            &format!("{label}: axial tension"),
            "kN",
            Some(tension_kn),
            p.map(|p| p.tension_n / 1e3),
            None,
            tol(tension_kn, 1, 0.005),
        ));
        rows.push(row(
            src,
            &format!("{label}: torque"),
            "kN·m",
            Some(torque_knm),
            p.map(|p| p.torque_nm / 1e3),
            None,
            tol(torque_knm, 1, 0.005),
        ));
        if let Some(n) = above {
            rows.push(row(
                src,
                &format!("{label}: normal force above"),
                "N/m",
                Some(n),
                p.and_then(|p| p.normal_above_n_per_m),
                None,
                tol(n, 0, 0.005),
            ));
        }
        if let Some(n) = below {
            rows.push(row(
                src,
                &format!("{label}: normal force below"),
                "N/m",
                Some(n),
                p.and_then(|p| p.normal_below_n_per_m),
                None,
                tol(n, 0, 0.005),
            ));
        }
    }

    // Eqs. 5.17 and 5.21 (section 5.2.1): the 18,000 ft example.
    rows.push(row(
        "eq. 5.17",
        "total drag mu*sum|N|",
        "N",
        Some(252_580.0),
        Some(m.total_drag_n),
        None,
        tol(252_580.0, 0, 0.005),
    ));
    rows.push(row(
        "eq. 5.17",
        "axial stiffness k = E*A/L",
        "N/m",
        Some(137_070.0),
        Some(m.axial_stiffness_n_per_m),
        None,
        tol(137_070.0, 0, 0.005),
    ));
    rows.push(row(
        "eq. 5.17",
        "critical displacement x_crit",
        "m",
        Some(1.84),
        Some(m.critical_displacement_m),
        None,
        tol(1.84, 2, 0.0),
    ));
    rows.push(row(
        "eq. 5.21",
        "surface torque M_s",
        "N·m",
        Some(22_432.0),
        Some(m.surface_torque_nm),
        None,
        tol(22_432.0, 0, 0.005),
    ));
    rows.push(row(
        "eq. 5.21",
        "critical displacement M_s/(k*r)",
        "m",
        Some(1.84),
        Some(m.critical_displacement_torque_method_m),
        None,
        tol(1.84, 2, 0.0),
    ));

    // Table 5 with the thesis's grid search, exact windows beside.
    for &(ft, x, t1, t2) in TABLE_5 {
        let g = at_length(&base, ft, WindowMethod::ThesisGrid)?;
        let src = "Table 5";
        let l = format!("{ft:.0} ft");
        rows.push(row(
            src,
            &format!("{l}: x_crit"),
            "m",
            Some(x),
            Some(g.critical_displacement_m),
            None,
            tol(x, 2, 0.015),
        ));
        rows.push(row(
            src,
            &format!("{l}: T1"),
            "s",
            t1,
            g.t1_thesis_grid_s,
            g.t1_exact_s,
            tol(t1.unwrap_or(0.0), 2, 0.0),
        ));
        rows.push(row(
            src,
            &format!("{l}: T2"),
            "s",
            t2,
            g.t2_thesis_grid_s,
            g.t2_exact_s,
            tol(t2.unwrap_or(0.0), 2, 0.0),
        ));
    }

    // Appendix K: the twist vector, ±0.1 %.
    for (k, &twist) in APPENDIX_K_TWIST.iter().enumerate() {
        let ft = 8000.0 + 2000.0 * k as f64;
        let g = at_length(&base, ft, WindowMethod::Exact)?;
        rows.push(row(
            "appendix K",
            &format!("{ft:.0} ft: twist"),
            "rad",
            Some(twist),
            Some(g.twist_rad),
            None,
            tol(twist, 4, 0.001),
        ));
    }

    // Eqs. 5.31–5.33 (section 5.3.2): the 13,000 ft case with the thesis's windows.
    let g = at_length(&base, 13000.0, WindowMethod::ThesisGrid)?;
    let src = "eqs. 5.31-5.33";
    rows.push(row(
        src,
        "13000 ft: surface torque M_s",
        "N·m",
        Some(12_674.0),
        Some(g.surface_torque_nm),
        None,
        tol(12_674.0, 0, 0.005),
    ));
    rows.push(row(
        src,
        "13000 ft: twist (eq. 5.31)",
        "rad",
        Some(26.4),
        Some(g.twist_rad),
        None,
        tol(26.4, 1, 0.005),
    ));
    rows.push(row(
        src,
        "13000 ft: x_crit",
        "m",
        Some(0.75),
        Some(g.critical_displacement_m),
        None,
        tol(0.75, 2, 0.015),
    ));
    rows.push(row(
        src,
        "13000 ft: T1",
        "s",
        Some(1.00),
        g.t1_thesis_grid_s,
        g.t1_exact_s,
        tol(1.0, 2, 0.0),
    ));
    rows.push(row(
        src,
        "13000 ft: T2",
        "s",
        Some(5.00),
        g.t2_thesis_grid_s,
        g.t2_exact_s,
        tol(5.0, 2, 0.0),
    ));
    rows.push(row(
        src,
        "13000 ft: RPM1 (eq. 5.32)",
        "rpm",
        Some(168.0),
        g.min_rpm_t1_thesis_grid,
        g.min_rpm_t1_exact,
        1.0,
    ));
    rows.push(row(
        src,
        "13000 ft: RPM2 (eq. 5.33)",
        "rpm",
        Some(34.0),
        g.min_rpm_t2_thesis_grid,
        g.min_rpm_t2_exact,
        1.0,
    ));

    // Fig. 5 (section 2.6.2): 35 % at 100 rpm, ±1 point.
    rows.push(row(
        "Fig. 5",
        "axial drag removed at 100 rpm",
        "%",
        Some(35.0),
        Some(m.drag_reduction_at_100_rpm * 100.0),
        None,
        1.0,
    ));

    let corrections = corrections(&base, &m)?;
    let agreeing = rows.iter().filter(|r| r.agrees).count();
    let total = rows.len();
    Ok(Validation {
        study: base.name.clone(),
        rows,
        corrections,
        agreeing,
        total,
    })
}

fn corrections(base: &Study, m: &MechanicsResult) -> Result<Vec<Correction>, String> {
    let c = |topic: &str, location: &str, thesis: String, product: String, issue: u32| Correction {
        topic: topic.into(),
        location: location.into(),
        thesis,
        product,
        issue,
    };
    let short = at_length(base, 8000.0, WindowMethod::ThesisGrid)?;
    let (t1_grid, t1_exact) = (
        short.t1_thesis_grid_s.unwrap_or(f64::NAN),
        short.t1_exact_s.unwrap_or(f64::NAN),
    );
    let mut rpm_exact = Vec::new();
    for ft in [8000.0, 10000.0, 12000.0, 14000.0] {
        let r = at_length(base, ft, WindowMethod::Exact)?;
        rpm_exact.push(format!("{:.0}", r.min_rpm_t1.unwrap_or(f64::NAN)));
    }
    let mut list = vec![
        c(
            "Grid-search windows",
            "appendix H, Table 5",
            format!("T1 and T2 found on a 0.05 s grid with ±0.1 m / ±0.05 m tolerances: T1 = {t1_grid:.2} s at 8,000 ft."),
            format!(
                "Closed-form windows by default: T1 = {t1_exact:.3} s at 8,000 ft ({:+.0} % in the thesis); the grid search stays available as `windows: ThesisGrid`.",
                (t1_grid / t1_exact - 1.0) * 100.0
            ),
            2,
        ),
        c(
            "False RPM maximum near 10,000 ft",
            "section 5.3.3, Figs. 20-22",
            "The required RPM peaks near 10,000 ft, \"the reason for this is not yet understood\".".into(),
            format!(
                "An artefact of the grid-search bias on short strings: with exact windows RPM1 falls with length ({} rpm at 8, 10, 12, 14 kft).",
                rpm_exact.join(", ")
            ),
            2,
        ),
        c(
            "T1 at 22,000 ft",
            "Table 5 vs appendices J/K",
            "Table 5 prints \"No upper limit\" for T1 at 22,000 ft while appendices J/K compute RPM1 there with T1 = 5.35 s.".into(),
            "x_crit >= 2A at 22,000 ft: no axial slip, so no T1 and no RPM requirement (JSON null, \"no limit\").".into(),
            2,
        ),
        c(
            "Radius of curvature",
            "Table 1, appendix F",
            "ROC = 860 m beside a 2 deg/30 m build rate (which is ROC = 859.4 m).".into(),
            "The build rate is used throughout (end of build 2200.0 m instead of 2200.8 m).".into(),
            2,
        ),
        c(
            "RPM2 formula",
            "eq. 5.33",
            "RPM2 is printed with 60/T1 while the number uses T2 = 5.00 s.".into(),
            "RPM2 = f*(theta/2pi)*60/T2.".into(),
            2,
        ),
        c(
            "Damped-response dip",
            "section 6.3.1, appendix L",
            "The damped frequency response dips at resonance, which the thesis could not explain: its script evaluates Re[theta(x)*exp(i*omega*t*)] at the one instant the bit peaks, missing the response that lags 90 deg.".into(),
            "The response is the envelope max|theta(x)|/theta0 over the string (vibration layer).".into(),
            3,
        ),
        c(
            "Parenthesis in b1",
            "appendix L, eq. 6.55",
            "atan(r)*tan(.) where eq. 6.55 has atan(r*tan(.)).".into(),
            "The boundary conditions are solved as one complex linear system, no chain of atans.".into(),
            3,
        ),
        c(
            "Mixed units in the vibration scripts",
            "appendices L-M",
            "in^4 and psi mixed with ft-based lengths and damping, which scales the damping term by 1/144.".into(),
            "SI throughout, with the damping factors converted explicitly.".into(),
            3,
        ),
        c(
            "Hz that are per-minute counts",
            "section 6.2.2",
            "\"the 1st mode of resonance is 22.75 Hz which corresponds to a rotary speed of 91 RPM\": 22.75 is a count per minute, not Hz.".into(),
            "Frequencies in Hz, speeds in rpm at the excitation ratio f_e (eq. 6.62).".into(),
            6,
        ),
        c(
            "Rig inertia",
            "section 6.3.2 vs appendices L-M",
            "The rig mass moment of inertia estimated in section 6.3.2 differs about 4x from the value the scripts use (M = 5e9/32.1741 lb*ft*s^2).".into(),
            "The inertia is a study input (vibration.top_inertia), shown in the report.".into(),
            6,
        ),
    ];
    if let Some(comp) = &m.lowering_compression {
        list.push(c(
            "Compression when lowering",
            "section 4.2, Fig. 9",
            "Only the hoisting case is shown; at an 80 deg sail cos(80 deg) < 0.18*sin(80 deg), so the lowering case puts the tangent in compression.".into(),
            format!(
                "Reported: lowering compresses the string between {:.0} m and {:.0} m MD, down to {:.1} kN.",
                comp.shallowest_md_m,
                comp.deepest_md_m,
                comp.min_tension_n / 1e3
            ),
            2,
        ));
    }
    Ok(list)
}
