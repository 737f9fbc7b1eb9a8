//! Soft-string torque & drag (Johancsik, Friesen & Dawson 1984, SPE-11380-PA; thesis
//! section 4.1.3, eqs. 4.3–4.9), from the bit to the surface.
//!
//! The string is cut into elements of the study's step, with extra nodes at every section
//! boundary, the kick-off and end of build (and survey stations), so that no element spans
//! two sections. For each element, going up from the bit with the tension `F` at its lower
//! end:
//!
//! ```text
//! N_v = w·ΔL·sin θ̄ + F·Δθ          low-side component (eq. 4.6)
//! N_h = F·√(β² − Δθ²)·sgn Δφ        lateral component
//! |N| = √(N_v² + N_h²)              eq. 4.5
//! F  += w·ΔL·cos θ̄ ± μ·|N|          eq. 4.3 (+ hoisting, − lowering, 0 static)
//! M  += μ·r·|N|                     eq. 4.4
//! ```
//!
//! with Δθ = θ_top − θ_bottom (negative in a build: tension pulls the string to the high
//! side), w the buoyed weight per length and r the contact radius of the element's section.
//! β is the element's dogleg by the minimum-curvature formula (SPE-84246-PA eq. 1, cos β =
//! cos θ₁ cos θ₂ + sin θ₁ sin θ₂ cos Δφ), so that the lateral part is what the dogleg holds
//! beyond the change of inclination. For small angles it is Johancsik's Δφ·sin θ̄, and a step
//! in azimuth where the hole is vertical (θ₁ = 0: an export's azimuth 0 above the kick-off)
//! adds no curvature, where Δφ·sin θ̄ would count the step as a turn.

use serde::{Deserialize, Serialize};

use crate::domain::string::Section;
use crate::domain::well::{dogleg, Trajectory};

/// One element of the discretised string, between node `i` (upper) and `i + 1` (lower).
#[derive(Clone, Copy, Debug)]
pub struct Element {
    /// [m]
    pub length: f64,
    /// index into the resolved sections
    pub section: usize,
    /// sin and cos of the mean inclination θ̄
    pub sin_mean: f64,
    pub cos_mean: f64,
    /// θ_top − θ_bottom [rad]
    pub delta_inclination: f64,
    /// the lateral part of the dogleg, √(β² − Δθ²) with the sign of φ_top − φ_bottom [rad]
    pub lateral_angle: f64,
    /// buoyed weight per length w_b [N/m]
    pub buoyed_weight: f64,
    /// w_b·ΔL·sin θ̄ [N]: the element's weight across the hole
    pub weight_across: f64,
    /// w_b·ΔL·cos θ̄ [N]: the element's weight along the hole
    pub weight_along: f64,
    /// contact radius r of the element's section [m]
    pub contact_radius: f64,
}

/// The discretised well and string: nodes from the surface (index 0) to the bit.
#[derive(Clone, Debug)]
pub struct Grid {
    /// node measured depths [m], ascending from 0 to TD
    pub md: Vec<f64>,
    /// node inclinations [rad]
    pub inclination: Vec<f64>,
    /// node azimuths [rad]
    pub azimuth: Vec<f64>,
    /// `md.len() − 1` elements
    pub elements: Vec<Element>,
}

/// Build the grid. `step` [m] is counted from the bit upward, as in the thesis scripts;
/// `buoyancy_factor` [-] and `gravity` [m/s²] turn the sections' mass per length into buoyed
/// weight per length.
pub fn build_grid(
    trajectory: &Trajectory,
    sections: &[Section],
    total_depth: f64,
    step: f64,
    buoyancy_factor: f64,
    gravity: f64,
) -> Grid {
    // breakpoints strictly inside (0, TD), ascending
    let mut breaks: Vec<f64> = trajectory.breakpoints();
    breaks.extend(sections.iter().map(|s| s.top_md));
    breaks.retain(|&b| b > 0.0 && b < total_depth);
    breaks.sort_by(f64::total_cmp);
    let tol = 1e-6 * step;
    breaks.dedup_by(|a, b| (*a - *b).abs() < tol);

    let regular = (total_depth / step).floor() as usize;
    let mut md = Vec::with_capacity(regular + breaks.len() + 2);
    md.push(0.0);
    let mut last = 0.0;
    // regular nodes ascending: TD − k·step for k = regular .. 0, breakpoints merged in
    let mut pending = breaks.iter().copied().peekable();
    for k in (0..=regular).rev() {
        let x = total_depth - k as f64 * step;
        if x <= tol {
            continue;
        }
        while let Some(b) = pending.next_if(|&b| b < x - tol) {
            if b > last + tol {
                md.push(b);
                last = b;
            }
        }
        // a breakpoint on a regular node is that node
        pending.next_if(|&b| (b - x).abs() <= tol);
        if x > last + tol {
            md.push(x);
            last = x;
        }
    }
    if let Some(last) = md.last_mut() {
        *last = total_depth;
    }

    let (inclination, azimuth): (Vec<f64>, Vec<f64>) =
        md.iter().map(|&x| trajectory.direction(x)).unzip();

    // per-section constants, looked up once
    let buoyed: Vec<f64> = sections
        .iter()
        .map(|s| s.weight_per_length * gravity * buoyancy_factor)
        .collect();
    let radius: Vec<f64> = sections.iter().map(Section::contact_radius).collect();
    let mut section = sections.len().saturating_sub(1); // top section at the surface
    let mut last_mean = f64::NAN;
    let (mut sin_mean, mut cos_mean) = (0.0, 1.0);
    let elements: Vec<Element> = md
        .windows(2)
        .zip(inclination.windows(2))
        .zip(azimuth.windows(2))
        .map(|((m, inc), azi)| {
            let mid = 0.5 * (m[0] + m[1]);
            while section > 0 && mid > sections[section].bottom_md {
                section -= 1;
            }
            let mean = 0.5 * (inc[0] + inc[1]);
            if mean != last_mean {
                (sin_mean, cos_mean) = mean.sin_cos();
                last_mean = mean;
            }
            let mut d_azi = azi[0] - azi[1];
            if d_azi > std::f64::consts::PI {
                d_azi -= 2.0 * std::f64::consts::PI;
            } else if d_azi < -std::f64::consts::PI {
                d_azi += 2.0 * std::f64::consts::PI;
            }
            let length = m[1] - m[0];
            let buoyed_weight = buoyed[section];
            let delta_inclination = inc[0] - inc[1];
            let beta = dogleg(inc[0], azi[0], inc[1], azi[1]);
            let lateral = (beta * beta - delta_inclination * delta_inclination)
                .max(0.0)
                .sqrt();
            Element {
                length,
                section,
                sin_mean,
                cos_mean,
                delta_inclination,
                lateral_angle: if lateral > 0.0 {
                    lateral.copysign(d_azi)
                } else {
                    0.0
                },
                buoyed_weight,
                weight_across: buoyed_weight * length * sin_mean,
                weight_along: buoyed_weight * length * cos_mean,
                contact_radius: radius[section],
            }
        })
        .collect();
    Grid {
        md,
        inclination,
        azimuth,
        elements,
    }
}

/// Direction of axial motion, for the sign of the friction term in eq. 4.3.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Motion {
    /// pulling up (upward heave): friction adds to tension
    Hoisting,
    /// running in (downward heave): friction subtracts
    Lowering,
    /// no axial motion: no axial friction (off-bottom rotation)
    Static,
}

/// Tension, normal force and torque along the string for one motion.
#[derive(Clone, Debug, Default)]
pub struct Forces {
    /// tension at each node [N], index 0 at the surface
    pub tension: Vec<f64>,
    /// torque at each node [N·m]
    pub torque: Vec<f64>,
    /// signed normal force per length of each element [N/m] (+ low side, − high side;
    /// the sign of the in-plane component N_v)
    pub normal: Vec<f64>,
    /// Σ|N|·ΔL over the string [N]
    pub total_normal: f64,
}

/// Soft-string torque & drag (eqs. 4.3–4.9) for `motion`, with friction factor `mu` [-],
/// the sections' contact radii and zero weight and torque on bit (off bottom, section 4.1.1).
pub fn torque_and_drag(grid: &Grid, mu: f64, motion: Motion) -> Forces {
    let sign = match motion {
        Motion::Hoisting => 1.0,
        Motion::Lowering => -1.0,
        Motion::Static => 0.0,
    };
    let [forces] = march(grid, mu, [sign]);
    forces
}

/// Hoisting, lowering and static in one pass over the elements (three independent
/// recurrences, so the processor overlaps them). Same results as three [`torque_and_drag`].
pub fn torque_and_drag_all(grid: &Grid, mu: f64) -> [Forces; 3] {
    march(grid, mu, [1.0, -1.0, 0.0])
}

/// The bit-to-surface recurrence for K friction signs at once.
fn march<const K: usize>(grid: &Grid, mu: f64, signs: [f64; K]) -> [Forces; K] {
    let n = grid.md.len();
    let ne = n.saturating_sub(1);
    let mut out: [Forces; K] = std::array::from_fn(|_| Forces {
        tension: vec![0.0; n],
        torque: vec![0.0; n],
        normal: vec![0.0; ne],
        total_normal: 0.0,
    });
    let mut f = [0.0; K];
    let mut m = [0.0; K];
    let mut total = [0.0; K];
    for i in (0..ne).rev() {
        let e = &grid.elements[i];
        let inv_length = if e.length > 0.0 { 1.0 / e.length } else { 0.0 };
        for k in 0..K {
            let nv = e.weight_across + f[k] * e.delta_inclination;
            let abs_n = if e.lateral_angle == 0.0 {
                nv.abs()
            } else {
                let nh = f[k] * e.lateral_angle;
                (nv * nv + nh * nh).sqrt()
            };
            f[k] += e.weight_along + signs[k] * mu * abs_n;
            m[k] += mu * e.contact_radius * abs_n;
            total[k] += abs_n;
            let o = &mut out[k];
            o.normal[i] = abs_n.copysign(nv) * inv_length;
            o.tension[i] = f[k];
            o.torque[i] = m[k];
        }
    }
    for k in 0..K {
        out[k].total_normal = total[k];
    }
    out
}

/// Twist of the string under a torque profile (eq. 5.28): Σ ΔL·T̄/(J·G) per element with
/// the element's mean torque, returned as the angle at each node relative to the bit [rad].
/// `shear_modulus` G [Pa].
pub fn twist_profile(
    grid: &Grid,
    sections: &[Section],
    torque: &[f64],
    shear_modulus: f64,
) -> Vec<f64> {
    let n = grid.md.len();
    // ½ / (J·G) per section: the mean of the two end torques, over the torsional stiffness
    let compliance: Vec<f64> = sections
        .iter()
        .map(|s| 0.5 / (s.polar_moment() * shear_modulus))
        .collect();
    let mut twist = vec![0.0; n];
    let mut acc = 0.0;
    for i in (0..n.saturating_sub(1)).rev() {
        let e = &grid.elements[i];
        acc += e.length * (torque[i] + torque[i + 1]) * compliance[e.section];
        twist[i] = acc;
    }
    twist
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::domain::Study;

    fn base() -> (Study, Vec<Section>, Grid) {
        let s = crate::testing::thesis_base();
        let sections = s.sections().unwrap();
        let grid = build_grid(
            &s.trajectory,
            &sections,
            s.total_depth,
            s.step,
            s.buoyancy_factor,
            s.gravity,
        );
        (s, sections, grid)
    }

    #[test]
    fn one_pass_equals_three() {
        let (s, _, grid) = base();
        let all = torque_and_drag_all(&grid, s.friction);
        for (k, motion) in [Motion::Hoisting, Motion::Lowering, Motion::Static]
            .into_iter()
            .enumerate()
        {
            let one = torque_and_drag(&grid, s.friction, motion);
            assert_eq!(one.tension, all[k].tension);
            assert_eq!(one.torque, all[k].torque);
            assert_eq!(one.normal, all[k].normal);
        }
    }

    #[test]
    fn an_azimuth_step_at_zero_inclination_adds_no_curvature() {
        // Planning exports carry azimuth 0 on the vertical stations and the well's azimuth
        // from the first inclined one. By minimum curvature (SPE-84246-PA eq. 1:
        // cos β = cos I₁ cos I₂ + sin I₁ sin I₂ cos ΔA) a step in azimuth at I₁ = 0 adds no
        // curvature: β = I₂. So the export must drag exactly like the same well with its
        // azimuth on every station.
        use crate::domain::string::{resolve_string, SectionSpec, StringLength};
        use crate::domain::well::Station;
        let st = |md: f64, inc: f64, azi: f64| Station {
            md,
            inclination: inc.to_radians(),
            azimuth: azi.to_radians(),
        };
        let well = |vertical_azimuth: f64| {
            Trajectory::survey(vec![
                st(0.0, 0.0, vertical_azimuth),
                st(1000.0, 0.0, vertical_azimuth),
                st(1030.0, 2.0, 135.0),
                st(1060.0, 4.0, 135.0),
                st(3000.0, 4.0, 135.0),
            ])
        };
        let sections = resolve_string(
            &[SectionSpec {
                name: "DP".into(),
                length: StringLength::Rest,
                od: 0.127,
                id: 0.1086,
                weight_per_length: 29.0,
                contact_od: 0.168,
                make_up_torque: None,
            }],
            3000.0,
        )
        .unwrap();
        let forces = |t: &Trajectory| {
            let g = build_grid(t, &sections, 3000.0, 10.0, 0.82, 9.81);
            (torque_and_drag(&g, 0.25, Motion::Hoisting), g)
        };
        let (export, grid) = forces(&well(0.0));
        let (planned, _) = forces(&well(135.0));
        for (i, (a, b)) in export.normal.iter().zip(&planned.normal).enumerate() {
            assert!(
                (a - b).abs() <= 1e-9 * b.abs().max(1.0),
                "element {i} at {} m: {a} N/m against {b} N/m",
                grid.md[i]
            );
        }
        assert!((export.torque[0] - planned.torque[0]).abs() < 1e-6);
        // at the kick-off the force is the tension pulling around the build, T·κ, less the
        // pipe's weight across the hole: |N| ≤ T·κ + w_b (κ = 2°/30 m), and not the
        // azimuth step's T·Δφ·sin θ̄
        let k = grid
            .md
            .iter()
            .position(|&m| (m - 1000.0).abs() < 1e-9)
            .unwrap();
        let kappa = 2f64.to_radians() / 30.0;
        let w = 29.0 * 9.81 * 0.82;
        let bound = export.tension[k] * kappa + w;
        assert!(
            export.normal[k].abs() <= bound * (1.0 + 1e-9),
            "{} N/m at the kick-off against T·κ + w = {bound} N/m",
            export.normal[k]
        );
    }

    #[test]
    fn grid_splits_at_every_boundary() {
        let (s, sections, grid) = base();
        for x in [1000.0, 2200.0, sections[0].top_md, 0.0, s.total_depth] {
            assert!(
                grid.md.iter().any(|&m| (m - x).abs() < 1e-9),
                "no node at {x}"
            );
        }
        assert!(grid.md.windows(2).all(|w| w[1] > w[0]));
        assert!(grid.elements.iter().all(|e| e.length <= s.step + 1e-9));
    }
}
