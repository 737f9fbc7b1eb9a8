//! The mechanics core: torque & drag, critical displacement, heave windows, twist and the
//! minimum top-drive RPM (thesis chapters 4 and 5). Pure functions of a [`Study`].

pub mod heave;
pub mod stick_slip;
pub mod torque_drag;
pub mod vibration;

use serde::{Deserialize, Serialize};

use crate::domain::string::Section;
use crate::domain::well;
use crate::domain::{GeometryError, Study, Wave, WindowMethod};
use heave::{heave_windows, thesis_grid_windows, HeaveWindows, WindowRegime};
use torque_drag::{build_grid, torque_and_drag_all, twist_profile, Forces, Grid};

/// Everything the torque & drag pass produces for one study.
#[derive(Clone, Debug)]
pub struct Solution {
    pub sections: Vec<Section>,
    pub grid: Grid,
    pub hoisting: Forces,
    pub lowering: Forces,
    pub statik: Forces,
    /// twist under the thesis-basis torque (hoisting normal forces) [rad], per node
    pub twist: Vec<f64>,
}

/// The mechanics core could not run the study.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum MechanicsError {
    /// the well and the string do not make the string asked for
    #[error(transparent)]
    Geometry(#[from] GeometryError),
}

/// Solve torque & drag for the three motions and the twist profile.
pub fn solve(study: &Study) -> Result<Solution, MechanicsError> {
    let sections = study.sections()?;
    let grid = build_grid(
        &study.trajectory,
        &sections,
        study.total_depth,
        study.step,
        study.buoyancy_factor,
        study.gravity,
    );
    let [hoisting, lowering, statik] = torque_and_drag_all(&grid, study.friction);
    let twist = twist_profile(
        &grid,
        &sections,
        &hoisting.torque,
        study.steel.shear_modulus,
    );
    Ok(Solution {
        sections,
        grid,
        hoisting,
        lowering,
        statik,
        twist,
    })
}

/// Which point of the string a [`KeyPoint`] is.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum PointLabel {
    Surface,
    /// the kick-off point
    Kop,
    /// the end of build
    Eob,
    /// the top of the BHA: of the sections from the bit below the drill pipe
    /// ([`crate::domain::string::top_of_bha`])
    TopOfBha,
    /// the top of another section
    TopOf {
        section: String,
    },
    /// total depth: the bit
    Td,
}

/// A labelled point of Table 2.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct KeyPoint {
    pub label: PointLabel,
    pub md_m: f64,
    pub tension_n: f64,
    pub torque_nm: f64,
    /// normal force per length of the element just above the point [N/m] (hoisting)
    pub normal_above_n_per_m: Option<f64>,
    /// … and just below it
    pub normal_below_n_per_m: Option<f64>,
}

#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct DragReductionPoint {
    pub rpm: f64,
    /// fraction of the axial drag removed [-]
    pub reduction: f64,
}

/// Where the lowering case puts the string in compression.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct Compression {
    pub shallowest_md_m: f64,
    pub deepest_md_m: f64,
    /// most compressive tension [N] (negative)
    pub min_tension_n: f64,
}

/// The result of `stickslip mechanics`: SI, stable names (other tools read them).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct MechanicsResult {
    pub study: String,
    pub total_depth_m: f64,
    pub kick_off_md_m: f64,
    pub end_of_build_md_m: f64,
    pub top_of_bha_md_m: f64,
    pub surface_tension_hoist_n: f64,
    pub surface_tension_lower_n: f64,
    pub surface_tension_static_n: f64,
    /// thesis basis: friction torque over the hoisting normal forces
    pub surface_torque_nm: f64,
    /// pure off-bottom rotation: normal forces from the static tension
    pub surface_torque_rotating_nm: f64,
    /// friction torque over the lowering normal forces
    pub surface_torque_lower_nm: f64,
    /// μ·Σ|N| with the hoisting normal forces [N]
    pub total_drag_n: f64,
    /// the thesis's k: E·A of the top (drill-pipe) section over the whole string length
    pub axial_stiffness_n_per_m: f64,
    /// eq. 5.17 with the thesis's k
    pub critical_displacement_m: f64,
    /// eq. 5.21 with the thesis's k and the top section's contact radius
    pub critical_displacement_torque_method_m: f64,
    /// the whole tapered string as springs in series
    pub axial_stiffness_series_n_per_m: f64,
    /// eq. 5.17 with the series stiffness
    pub critical_displacement_series_m: f64,
    /// the drag spread along the string, hoisting normal forces: the top displacement at
    /// which the slip front reaches the bit ([`stick_slip::critical_displacement_distributed`])
    pub critical_displacement_distributed_m: f64,
    /// … with the static normal forces
    pub critical_displacement_distributed_static_m: f64,
    pub heave_height_m: f64,
    pub heave_period_s: f64,
    pub peak_heave_velocity_m_s: f64,
    /// method behind `windows`
    pub window_method: WindowMethod,
    pub window_regime: WindowRegime,
    /// T1, T2 and their minimum RPM by the study's method (`window_method`)
    pub windows: Windows,
    /// … by the closed form
    pub windows_exact: Windows,
    /// … by the thesis's 0.05 s grid search
    pub windows_thesis_grid: Windows,
    /// eq. 5.28 at the thesis-basis surface torque [rad]
    pub twist_rad: f64,
    pub restore_fraction: f64,
    /// fraction of axial drag removed at 100 rpm and peak heave velocity (Fig. 5)
    pub drag_reduction_at_100_rpm: f64,
    pub drag_reduction_curve: Vec<DragReductionPoint>,
    pub key_points: Vec<KeyPoint>,
    /// present when lowering puts part of the string in compression
    pub lowering_compression: Option<Compression>,
    pub sections: Vec<Section>,
    /// what the numbers alone do not say, and where the quasi-static model is outside its
    /// validity
    pub findings: Vec<MechanicsFinding>,
}

/// One critical window and the top-drive speed it asks for.
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize, PartialEq)]
pub struct Window {
    /// how long the rig takes to move x_crit [s]; `None` where the window is unbounded
    pub duration_s: Option<f64>,
    /// eq. 5.30: the speed that restores the twist's share within the window [rpm]; `None`
    /// where there is no requirement
    pub min_rpm: Option<f64>,
}

/// The two critical windows of one method (section 5.2.2): T1 centred on mean sea level,
/// T2 over a crest or trough.
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize, PartialEq)]
pub struct Windows {
    pub t1: Window,
    pub t2: Window,
}

impl Windows {
    /// The windows `w` with their minimum RPM for `twist` [rad] and `restore_fraction` [-]
    /// (eq. 5.30; no requirement without wall contact).
    fn with_speeds(w: &HeaveWindows, twist: f64, restore_fraction: f64) -> Windows {
        let rpm = |d: Option<f64>| {
            if w.regime == WindowRegime::NoWallContact {
                None
            } else {
                stick_slip::minimum_rpm(twist, d, restore_fraction)
            }
        };
        Windows {
            t1: Window {
                duration_s: w.t1,
                min_rpm: rpm(w.t1),
            },
            t2: Window {
                duration_s: w.t2,
                min_rpm: rpm(w.t2),
            },
        }
    }
}

/// A fact about a mechanics result, with its numbers; the presentation layer words it.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum MechanicsFinding {
    /// the thesis's 0.05 s grid search finds another T1 than the closed form
    GridWindowDiffers { t1_grid_s: f64, t1_exact_s: f64 },
    /// lowering puts part of the string in compression: where μ·sin θ > cos θ the string
    /// cannot slide down under its own weight, and the soft-string model is outside its
    /// validity there (no buckling, no bending stiffness)
    LoweringCompression {
        from_md_m: f64,
        to_md_m: f64,
        min_tension_n: f64,
    },
    /// x_crit uses the thesis's stiffness; the tapered string in series is stiffer
    SeriesStiffness {
        thesis_n_per_m: f64,
        series_n_per_m: f64,
        critical_displacement_series_m: f64,
    },
    /// x_crit exceeds what the string can give back: with the thesis's stiffness k, the
    /// static hook load T₀ unloads over T₀/k of top travel, so an x_crit beyond it means the
    /// drag exceeds the string's weight and the top would go into compression before the
    /// BHA breaks loose — outside the quasi-static model's validity
    CriticalDisplacementBeyondStretch {
        critical_displacement_m: f64,
        stretch_m: f64,
    },
    /// the window regime sets no speed requirement
    NoRequirement { regime: WindowRegime },
}

/// Both window methods for `x_crit` [m], and the one the study chose.
pub fn windows_for(
    x_crit: f64,
    wave: &Wave,
    method: WindowMethod,
) -> (HeaveWindows, HeaveWindows, HeaveWindows) {
    let exact = heave_windows(x_crit, wave);
    let grid = thesis_grid_windows(x_crit, wave);
    let chosen = match method {
        WindowMethod::Exact => exact,
        WindowMethod::ThesisGrid => grid,
    };
    (chosen, exact, grid)
}

fn key_points(sol: &Solution, study: &Study, top_of_bha: f64) -> Vec<KeyPoint> {
    let g = &sol.grid;
    let node_at = |md: f64| -> usize {
        let i = g.md.partition_point(|&x| x < md - 1e-6);
        i.min(g.md.len() - 1)
    };
    let mut pts = vec![(PointLabel::Surface, 0.0)];
    let kop = study.trajectory.kick_off_md();
    let eob = study.trajectory.end_of_build_md();
    if kop > 0.0 && kop < study.total_depth {
        pts.push((PointLabel::Kop, kop));
    }
    if eob > kop && eob < study.total_depth {
        pts.push((PointLabel::Eob, eob));
    }
    for s in sol.sections.iter().rev().skip(1) {
        let label = if s.top_md == top_of_bha {
            PointLabel::TopOfBha
        } else {
            PointLabel::TopOf {
                section: s.name.clone(),
            }
        };
        pts.push((label, s.top_md));
    }
    pts.push((PointLabel::Td, study.total_depth));
    pts.sort_by(|a, b| a.1.total_cmp(&b.1));
    pts.into_iter()
        .map(|(label, md)| {
            let i = node_at(md);
            KeyPoint {
                label,
                md_m: g.md[i],
                tension_n: sol.hoisting.tension[i],
                torque_nm: sol.hoisting.torque[i],
                normal_above_n_per_m: if i > 0 {
                    Some(sol.hoisting.normal[i - 1])
                } else {
                    None
                },
                normal_below_n_per_m: sol.hoisting.normal.get(i).copied(),
            }
        })
        .collect()
}

/// Axial drag per section [N] (hoisting normal forces), for the drag-reduction split.
fn drag_by_section(sol: &Solution, mu: f64) -> Vec<f64> {
    let mut d = vec![0.0; sol.sections.len()];
    for (e, n) in sol.grid.elements.iter().zip(&sol.hoisting.normal) {
        d[e.section] += mu * n.abs() * e.length;
    }
    d
}

/// Run the whole mechanics core for a study.
pub fn analyse(study: &Study) -> Result<MechanicsResult, MechanicsError> {
    let sol = solve(study)?;
    let top = sol.sections.last().ok_or(GeometryError::NoSections)?;
    // the BHA's top: where the drill pipe starts, on a tapered string too
    let top_of_bha = crate::domain::string::top_of_bha(&sol.sections);
    let e = study.steel.youngs_modulus;
    let surface_torque = sol.hoisting.torque[0];
    let total_drag = study.friction * sol.hoisting.total_normal;
    let k = stick_slip::axial_stiffness(e, top.area(), study.total_depth);
    let k_series = stick_slip::axial_stiffness_series(e, &sol.sections);
    let x_crit = stick_slip::critical_displacement(total_drag, k);
    let x_crit_torque =
        stick_slip::critical_displacement_torque_method(surface_torque, k, top.contact_radius());
    let x_series = stick_slip::critical_displacement(total_drag, k_series);
    let lengths: Vec<f64> = sol.grid.elements.iter().map(|e| e.length).collect();
    let areas: Vec<f64> = sol
        .grid
        .elements
        .iter()
        .map(|el| sol.sections[el.section].area())
        .collect();
    let x_distributed = stick_slip::critical_displacement_distributed(
        &lengths,
        &areas,
        &sol.hoisting.normal,
        study.friction,
        e,
    );
    let x_distributed_static = stick_slip::critical_displacement_distributed(
        &lengths,
        &areas,
        &sol.statik.normal,
        study.friction,
        e,
    );
    let (chosen, exact, grid) = windows_for(x_crit, &study.heave, study.windows);
    let twist = sol.twist[0];
    let rf = study.restore_fraction;
    let windows = Windows::with_speeds(&chosen, twist, rf);

    let drags = drag_by_section(&sol, study.friction);
    let radii: Vec<f64> = sol.sections.iter().map(Section::contact_radius).collect();
    let v_axial = heave::peak_velocity(&study.heave);
    let drag_reduction_curve: Vec<DragReductionPoint> = (0..=30)
        .map(|i| i as f64 * 10.0)
        .map(|rpm| DragReductionPoint {
            rpm,
            reduction: stick_slip::drag_reduction(&drags, &radii, v_axial, rpm),
        })
        .collect();

    let lowering_compression = {
        let mut c: Option<Compression> = None;
        for (i, &f) in sol.lowering.tension.iter().enumerate() {
            if f < 0.0 {
                let md = sol.grid.md[i];
                let entry = c.get_or_insert(Compression {
                    shallowest_md_m: md,
                    deepest_md_m: md,
                    min_tension_n: f,
                });
                entry.shallowest_md_m = entry.shallowest_md_m.min(md);
                entry.deepest_md_m = entry.deepest_md_m.max(md);
                entry.min_tension_n = entry.min_tension_n.min(f);
            }
        }
        c
    };

    let mut findings = Vec::new();
    if let (Some(a), Some(b)) = (exact.t1, grid.t1) {
        if a > 0.0 && (b - a).abs() / a > 0.005 {
            findings.push(MechanicsFinding::GridWindowDiffers {
                t1_grid_s: b,
                t1_exact_s: a,
            });
        }
    }
    if let Some(c) = &lowering_compression {
        findings.push(MechanicsFinding::LoweringCompression {
            from_md_m: c.shallowest_md_m,
            to_md_m: c.deepest_md_m,
            min_tension_n: c.min_tension_n,
        });
    }
    if sol.sections.len() > 1 {
        findings.push(MechanicsFinding::SeriesStiffness {
            thesis_n_per_m: k,
            series_n_per_m: k_series,
            critical_displacement_series_m: x_series,
        });
    }
    // the top travel that unloads the static hook load with the thesis's stiffness
    let stretch = sol.statik.tension[0] / k;
    if x_crit > stretch {
        findings.push(MechanicsFinding::CriticalDisplacementBeyondStretch {
            critical_displacement_m: x_crit,
            stretch_m: stretch,
        });
    }
    if windows.t1.min_rpm.is_none() && windows.t2.min_rpm.is_none() {
        findings.push(MechanicsFinding::NoRequirement {
            regime: chosen.regime,
        });
    }

    Ok(MechanicsResult {
        study: study.name.clone(),
        total_depth_m: study.total_depth,
        kick_off_md_m: study.trajectory.kick_off_md().min(study.total_depth),
        end_of_build_md_m: study.trajectory.end_of_build_md().min(study.total_depth),
        top_of_bha_md_m: top_of_bha,
        surface_tension_hoist_n: sol.hoisting.tension[0],
        surface_tension_lower_n: sol.lowering.tension[0],
        surface_tension_static_n: sol.statik.tension[0],
        surface_torque_nm: surface_torque,
        surface_torque_rotating_nm: sol.statik.torque[0],
        surface_torque_lower_nm: sol.lowering.torque[0],
        total_drag_n: total_drag,
        axial_stiffness_n_per_m: k,
        critical_displacement_m: x_crit,
        critical_displacement_torque_method_m: x_crit_torque,
        axial_stiffness_series_n_per_m: k_series,
        critical_displacement_series_m: x_series,
        critical_displacement_distributed_m: x_distributed,
        critical_displacement_distributed_static_m: x_distributed_static,
        heave_height_m: study.heave.height,
        heave_period_s: study.heave.period,
        peak_heave_velocity_m_s: v_axial,
        window_method: study.windows,
        window_regime: chosen.regime,
        windows,
        windows_exact: Windows::with_speeds(&exact, twist, rf),
        windows_thesis_grid: Windows::with_speeds(&grid, twist, rf),
        twist_rad: twist,
        restore_fraction: rf,
        drag_reduction_at_100_rpm: stick_slip::drag_reduction(&drags, &radii, v_axial, 100.0),
        drag_reduction_curve,
        key_points: key_points(&sol, study, top_of_bha),
        lowering_compression,
        sections: sol.sections.clone(),
        findings,
    })
}

/// One row of `stickslip profile` (Fig. 9, Table 2).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct ProfileRow {
    pub md_m: f64,
    pub tvd_m: f64,
    pub inclination_deg: f64,
    pub azimuth_deg: f64,
    pub section: String,
    pub tension_hoist_n: f64,
    pub tension_lower_n: f64,
    pub tension_static_n: f64,
    /// hoisting normal force per length of the element below the node (above, at the bit)
    pub normal_force_n_per_m: f64,
    pub normal_force_static_n_per_m: f64,
    pub torque_nm: f64,
    pub torque_rotating_nm: f64,
    /// angle of the string at this depth relative to the bit, at the thesis-basis torque
    pub twist_rad: f64,
}

/// Per-node profile.
pub fn profile(study: &Study) -> Result<Vec<ProfileRow>, MechanicsError> {
    let sol = solve(study)?;
    let g = &sol.grid;
    let n = g.md.len();
    let mut rows = Vec::with_capacity(n);
    let mut tvd = 0.0;
    for i in 0..n {
        if i > 0 {
            tvd += well::minimum_curvature_step(
                g.md[i] - g.md[i - 1],
                g.inclination[i - 1],
                g.azimuth[i - 1],
                g.inclination[i],
                g.azimuth[i],
            )[2];
        }
        let e = if i < n - 1 { i } else { i - 1 };
        rows.push(ProfileRow {
            md_m: g.md[i],
            tvd_m: tvd,
            inclination_deg: g.inclination[i].to_degrees(),
            azimuth_deg: g.azimuth[i].to_degrees(),
            section: sol.sections[g.elements[e].section].name.clone(),
            tension_hoist_n: sol.hoisting.tension[i],
            tension_lower_n: sol.lowering.tension[i],
            tension_static_n: sol.statik.tension[i],
            normal_force_n_per_m: sol.hoisting.normal[e],
            normal_force_static_n_per_m: sol.statik.normal[e],
            torque_nm: sol.hoisting.torque[i],
            torque_rotating_nm: sol.statik.torque[i],
            twist_rad: sol.twist[i],
        });
    }
    Ok(rows)
}

/// One row of `stickslip sweep lengths` (Table 5, Figs. 18 and 20).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct LengthRow {
    pub length_m: f64,
    pub length_ft: f64,
    pub surface_torque_nm: f64,
    pub total_drag_n: f64,
    pub critical_displacement_m: f64,
    pub window_regime: WindowRegime,
    /// by the study's method
    pub windows: Windows,
    pub windows_exact: Windows,
    pub windows_thesis_grid: Windows,
    pub twist_rad: f64,
}

fn length_row(r: &MechanicsResult) -> LengthRow {
    LengthRow {
        length_m: r.total_depth_m,
        length_ft: r.total_depth_m / crate::units::M_PER_FT,
        surface_torque_nm: r.surface_torque_nm,
        total_drag_n: r.total_drag_n,
        critical_displacement_m: r.critical_displacement_m,
        window_regime: r.window_regime,
        windows: r.windows,
        windows_exact: r.windows_exact,
        windows_thesis_grid: r.windows_thesis_grid,
        twist_rad: r.twist_rad,
    }
}

/// The sweep lengths, or the thesis's 8,000–22,000 ft when the study gives none.
fn lengths_of(study: &Study) -> Vec<f64> {
    if study.sweeps.lengths.is_empty() {
        (4..=11)
            .map(|k| 2000.0 * k as f64 * crate::units::M_PER_FT)
            .collect()
    } else {
        study.sweeps.lengths.clone()
    }
}

/// Sweep over string length (section 5.3.2: vertical and build fixed, tangent varies).
/// The lengths are independent studies, evaluated in parallel (rayon); the rows keep the
/// order of the lengths.
pub fn sweep_lengths(study: &Study) -> Result<Vec<LengthRow>, MechanicsError> {
    use rayon::prelude::*;
    lengths_of(study)
        .into_par_iter()
        .map(|l| Ok(length_row(&analyse(&study.with_total_depth(l)?)?)))
        .collect()
}

/// One wave of `stickslip sweep waves` (Table 7, Figs. 21 and 22).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct WaveSweep {
    pub height_m: f64,
    pub period_s: f64,
    /// Aω [m/s]
    pub peak_heave_velocity_m_s: f64,
    pub rows: Vec<LengthRow>,
}

/// Sweep over waves × lengths.
pub fn sweep_waves(study: &Study) -> Result<Vec<WaveSweep>, MechanicsError> {
    let waves = if study.sweeps.waves.is_empty() {
        vec![study.heave]
    } else {
        study.sweeps.waves.clone()
    };
    use rayon::prelude::*;
    waves
        .into_par_iter()
        .map(|w| {
            let s = study.with_wave(w);
            Ok(WaveSweep {
                height_m: w.height,
                period_s: w.period,
                peak_heave_velocity_m_s: heave::peak_velocity(&w),
                rows: sweep_lengths(&s)?,
            })
        })
        .collect()
}
