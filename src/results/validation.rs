//! The thesis's published numbers beside the product's, for the embedded base case
//! (Skrettingland 2020, Table 1 inputs), and the thesis errors the product corrects.
//!
//! This checks the model, not the user's study: it always runs on
//! `concepts/thesis-base.ron`, with the thesis's 0.05 s grid-search windows where the thesis
//! used them (Table 5, eqs. 5.31–5.33) and the exact windows shown beside them.

use serde::{Deserialize, Serialize};

use crate::domain::{Study, WindowMethod};
use crate::mechanics::{self, MechanicsResult, PointLabel};
use crate::units::M_PER_FT;

/// What a validation row compares.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Quantity {
    AxialTension,
    Torque,
    NormalForceAbove,
    NormalForceBelow,
    TotalDrag,
    AxialStiffness,
    CriticalDisplacement,
    SurfaceTorque,
    CriticalDisplacementTorqueMethod,
    T1,
    T2,
    Twist,
    Rpm1,
    Rpm2,
    DragReductionAt100Rpm,
}

/// Where the thesis prints a number.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum ThesisSource {
    Table2,
    Eq5_17,
    Eq5_21,
    Table5,
    AppendixK,
    Eqs5_31To5_33,
    Fig5,
}

/// One published number, ours beside it, in the thesis's unit.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct ValidationRow {
    /// where the thesis prints it
    pub source: ThesisSource,
    pub quantity: Quantity,
    /// the Table 2 point, when the row is one
    pub point: Option<PointLabel>,
    /// the string length of the row [ft], when the thesis tabulates by length
    pub length_ft: Option<f64>,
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

/// The numbers behind the thesis errors the product corrects; the presentation layer
/// writes them up.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Corrections {
    /// T1 at 8,000 ft on the thesis's 0.05 s grid and exact [s]
    pub t1_grid_8000ft_s: Option<f64>,
    pub t1_exact_8000ft_s: Option<f64>,
    /// (length [ft], RPM1 with exact windows [rpm]) at 8, 10, 12, 14 kft
    pub rpm1_exact_by_length: Vec<(f64, Option<f64>)>,
    /// where lowering compresses the base case's string
    pub lowering_compression: Option<crate::mechanics::Compression>,
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Validation {
    pub study: String,
    pub rows: Vec<ValidationRow>,
    pub corrections: Corrections,
    pub agreeing: usize,
    pub total: usize,
}

/// Where a row is: its source, quantity, and the point or length it belongs to.
#[derive(Clone, Copy)]
struct At<'a> {
    source: ThesisSource,
    quantity: Quantity,
    point: Option<&'a PointLabel>,
    length_ft: Option<f64>,
}

fn at(source: ThesisSource, quantity: Quantity) -> At<'static> {
    At {
        source,
        quantity,
        point: None,
        length_ft: None,
    }
}

fn row(
    at: At<'_>,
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
        source: at.source,
        quantity: at.quantity,
        point: at.point.cloned(),
        length_ft: at.length_ft,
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
type Table2Row = (PointLabel, f64, f64, Option<f64>, Option<f64>);

/// Table 2 (section 4.2).
fn table_2() -> [Table2Row; 5] {
    [
        (PointLabel::Surface, 904.1, 22.4, None, Some(0.0)),
        (PointLabel::Kop, 642.3, 22.4, Some(0.0), Some(-747.0)),
        (PointLabel::Eob, 338.6, 15.2, Some(-136.0), Some(258.0)),
        (PointLabel::TopOfBha, 44.8, 2.0, Some(258.0), Some(1379.0)),
        (PointLabel::Td, 0.0, 0.0, Some(1379.0), None),
    ]
}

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

fn at_length(
    base: &Study,
    length_ft: f64,
    windows: WindowMethod,
) -> Result<MechanicsResult, String> {
    let mut s = base
        .with_total_depth(length_ft * M_PER_FT)
        .map_err(|e| e.to_string())?;
    s.windows = windows;
    mechanics::analyse(&s).map_err(|e| e.to_string())
}

/// Run the thesis base case `base` (the embedded study) and set it beside the thesis.
pub fn against_thesis(base: &Study) -> Result<Validation, String> {
    let base = base.clone();
    let mut rows = Vec::new();
    let m = mechanics::analyse(&base).map_err(|e| e.to_string())?;

    // Table 2: five rows, ±0.5 % or the printed digit.
    for (label, tension_kn, torque_knm, above, below) in table_2() {
        let p = m.key_points.iter().find(|p| p.label == label);
        let here = |quantity| At {
            source: ThesisSource::Table2,
            quantity,
            point: Some(&label),
            length_ft: None,
        };
        rows.push(row(
            here(Quantity::AxialTension),
            "kN",
            Some(tension_kn),
            p.map(|p| p.tension_n / 1e3),
            None,
            tol(tension_kn, 1, 0.005),
        ));
        rows.push(row(
            here(Quantity::Torque),
            "kN·m",
            Some(torque_knm),
            p.map(|p| p.torque_nm / 1e3),
            None,
            tol(torque_knm, 1, 0.005),
        ));
        if let Some(n) = above {
            rows.push(row(
                here(Quantity::NormalForceAbove),
                "N/m",
                Some(n),
                p.and_then(|p| p.normal_above_n_per_m),
                None,
                tol(n, 0, 0.005),
            ));
        }
        if let Some(n) = below {
            rows.push(row(
                here(Quantity::NormalForceBelow),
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
        at(ThesisSource::Eq5_17, Quantity::TotalDrag),
        "N",
        Some(252_580.0),
        Some(m.total_drag_n),
        None,
        tol(252_580.0, 0, 0.005),
    ));
    rows.push(row(
        at(ThesisSource::Eq5_17, Quantity::AxialStiffness),
        "N/m",
        Some(137_070.0),
        Some(m.axial_stiffness_n_per_m),
        None,
        tol(137_070.0, 0, 0.005),
    ));
    rows.push(row(
        at(ThesisSource::Eq5_17, Quantity::CriticalDisplacement),
        "m",
        Some(1.84),
        Some(m.critical_displacement_m),
        None,
        tol(1.84, 2, 0.0),
    ));
    rows.push(row(
        at(ThesisSource::Eq5_21, Quantity::SurfaceTorque),
        "N·m",
        Some(22_432.0),
        Some(m.surface_torque_nm),
        None,
        tol(22_432.0, 0, 0.005),
    ));
    rows.push(row(
        at(
            ThesisSource::Eq5_21,
            Quantity::CriticalDisplacementTorqueMethod,
        ),
        "m",
        Some(1.84),
        Some(m.critical_displacement_torque_method_m),
        None,
        tol(1.84, 2, 0.0),
    ));

    // Table 5 with the thesis's grid search, exact windows beside.
    for &(ft, x, t1, t2) in TABLE_5 {
        let g = at_length(&base, ft, WindowMethod::ThesisGrid)?;
        let here = |quantity| At {
            source: ThesisSource::Table5,
            quantity,
            point: None,
            length_ft: Some(ft),
        };
        rows.push(row(
            here(Quantity::CriticalDisplacement),
            "m",
            Some(x),
            Some(g.critical_displacement_m),
            None,
            tol(x, 2, 0.015),
        ));
        rows.push(row(
            here(Quantity::T1),
            "s",
            t1,
            g.windows_thesis_grid.t1.duration_s,
            g.windows_exact.t1.duration_s,
            tol(t1.unwrap_or(0.0), 2, 0.0),
        ));
        rows.push(row(
            here(Quantity::T2),
            "s",
            t2,
            g.windows_thesis_grid.t2.duration_s,
            g.windows_exact.t2.duration_s,
            tol(t2.unwrap_or(0.0), 2, 0.0),
        ));
    }

    // Appendix K: the twist vector, ±0.1 %.
    for (k, &twist) in APPENDIX_K_TWIST.iter().enumerate() {
        let ft = 8000.0 + 2000.0 * k as f64;
        let g = at_length(&base, ft, WindowMethod::Exact)?;
        rows.push(row(
            At {
                source: ThesisSource::AppendixK,
                quantity: Quantity::Twist,
                point: None,
                length_ft: Some(ft),
            },
            "rad",
            Some(twist),
            Some(g.twist_rad),
            None,
            tol(twist, 4, 0.001),
        ));
    }

    // Eqs. 5.31–5.33 (section 5.3.2): the 13,000 ft case with the thesis's windows.
    let g = at_length(&base, 13000.0, WindowMethod::ThesisGrid)?;
    let here = |quantity| At {
        source: ThesisSource::Eqs5_31To5_33,
        quantity,
        point: None,
        length_ft: Some(13000.0),
    };
    rows.push(row(
        here(Quantity::SurfaceTorque),
        "N·m",
        Some(12_674.0),
        Some(g.surface_torque_nm),
        None,
        tol(12_674.0, 0, 0.005),
    ));
    rows.push(row(
        here(Quantity::Twist),
        "rad",
        Some(26.4),
        Some(g.twist_rad),
        None,
        tol(26.4, 1, 0.005),
    ));
    rows.push(row(
        here(Quantity::CriticalDisplacement),
        "m",
        Some(0.75),
        Some(g.critical_displacement_m),
        None,
        tol(0.75, 2, 0.015),
    ));
    rows.push(row(
        here(Quantity::T1),
        "s",
        Some(1.00),
        g.windows_thesis_grid.t1.duration_s,
        g.windows_exact.t1.duration_s,
        tol(1.0, 2, 0.0),
    ));
    rows.push(row(
        here(Quantity::T2),
        "s",
        Some(5.00),
        g.windows_thesis_grid.t2.duration_s,
        g.windows_exact.t2.duration_s,
        tol(5.0, 2, 0.0),
    ));
    rows.push(row(
        here(Quantity::Rpm1),
        "rpm",
        Some(168.0),
        g.windows_thesis_grid.t1.min_rpm,
        g.windows_exact.t1.min_rpm,
        1.0,
    ));
    rows.push(row(
        here(Quantity::Rpm2),
        "rpm",
        Some(34.0),
        g.windows_thesis_grid.t2.min_rpm,
        g.windows_exact.t2.min_rpm,
        1.0,
    ));

    // Fig. 5 (section 2.6.2): 35 % at 100 rpm, ±1 point.
    rows.push(row(
        at(ThesisSource::Fig5, Quantity::DragReductionAt100Rpm),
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

fn corrections(base: &Study, m: &MechanicsResult) -> Result<Corrections, String> {
    let short = at_length(base, 8000.0, WindowMethod::ThesisGrid)?;
    let mut rpm1_exact_by_length = Vec::new();
    for ft in [8000.0, 10000.0, 12000.0, 14000.0] {
        let r = at_length(base, ft, WindowMethod::Exact)?;
        rpm1_exact_by_length.push((ft, r.windows.t1.min_rpm));
    }
    Ok(Corrections {
        t1_grid_8000ft_s: short.windows_thesis_grid.t1.duration_s,
        t1_exact_8000ft_s: short.windows_exact.t1.duration_s,
        rpm1_exact_by_length,
        lowering_compression: m.lowering_compression,
    })
}
