//! An independent soft-string torque and drag model of a J-shaped well, written out here so
//! that the mechanics core's torque, drag and distributed critical displacement can be
//! checked against numbers the program did not compute.
//!
//! Johancsik, Friesen & Dawson (1984), SPE-11380-PA, in two dimensions (a J-shape has no
//! azimuth change): on an element ds at inclination α with curvature κ = dα/ds (the build
//! rate, zero outside the build), the normal force per length is N = |w·sin α − T·κ| (the
//! weight presses the pipe onto the low side, the tension pulls it against the high side of
//! the bend); the tension grows upward by w·cos α·ds plus, when hoisting, the drag μ·N·ds;
//! the torque of off-bottom rotation grows by μ·r·N·ds with r the contact radius. w is the
//! buoyed weight per length (mass per length × g × buoyancy factor).
//!
//! It is integrated from the bit up on 0.1 m elements, the midpoint's inclination and the
//! tension at the element's lower end (first order in the element length: 0.1 m is within
//! 1e-4 of the continuum, 0.02 m moves the results by under 7e-5), and the program's 1 m
//! grid agrees with it to better than 1e-4 (measured on the thesis base case and the ERD
//! study): the tests allow 2e-4.

use std::f64::consts::PI;

/// A drill-string section from the bit up.
#[derive(Clone, Copy, Debug)]
pub struct Section {
    /// [m]
    pub length: f64,
    /// mass per length [kg/m]
    pub mass: f64,
    /// [m]
    pub od: f64,
    /// [m]
    pub id: f64,
    /// [m]
    pub contact_od: f64,
}

/// A J-shaped well with a string in it.
#[derive(Clone, Debug)]
pub struct JWell {
    /// kick-off [m MD]
    pub kick_off: f64,
    /// build rate [rad/m]
    pub build_rate: f64,
    /// sail angle [rad]
    pub sail: f64,
    /// total depth, the bit [m MD]
    pub total_depth: f64,
    /// from the bit up; the last one takes the rest of the length
    pub sections: Vec<Section>,
    pub friction: f64,
    pub buoyancy_factor: f64,
    /// [m/s²]
    pub gravity: f64,
    /// [Pa]
    pub youngs_modulus: f64,
}

const IN: f64 = 0.0254;
const FT: f64 = 0.3048;

/// The thesis's string (Table 1): 300 ft of 7 in × 2.25 in collars at 174.11 kg/m, then
/// 5.5 in × 4.778 in drill pipe at 32.59 kg/m with 7 in tool joints; μ 0.18, buoyancy factor
/// 0.82, g 9.81 m/s², E 200 GPa; kick-off 1000 m, build 2°/30 m, to `sail_deg` and
/// `total_depth` [m].
pub fn thesis_string(sail_deg: f64, total_depth: f64) -> JWell {
    JWell {
        kick_off: 1000.0,
        build_rate: 2f64.to_radians() / 30.0,
        sail: sail_deg.to_radians(),
        total_depth,
        sections: vec![
            Section {
                length: 300.0 * FT,
                mass: 174.11,
                od: 7.0 * IN,
                id: 2.25 * IN,
                contact_od: 7.0 * IN,
            },
            Section {
                length: f64::INFINITY,
                mass: 32.59,
                od: 5.5 * IN,
                id: 4.778 * IN,
                contact_od: 7.0 * IN,
            },
        ],
        friction: 0.18,
        buoyancy_factor: 0.82,
        gravity: 9.81,
        youngs_modulus: 200e9,
    }
}

/// What the model gives at the surface.
#[derive(Clone, Copy, Debug)]
pub struct Surface {
    /// tension [N]
    pub tension: f64,
    /// torque of off-bottom rotation with these normal forces [N·m]
    pub torque: f64,
    /// total drag μ·∫|N| ds [N]
    pub drag: f64,
    /// x_d = ∫₀ᴸ F_below(z)/(E·A(z)) dz, F_below the drag below z [m]
    pub distributed_critical_displacement: f64,
}

impl JWell {
    fn inclination(&self, md: f64) -> f64 {
        if md <= self.kick_off {
            0.0
        } else {
            ((md - self.kick_off) * self.build_rate).min(self.sail)
        }
    }

    fn section(&self, md: f64) -> Section {
        let mut from_bit = self.total_depth - md;
        for s in &self.sections {
            if from_bit < s.length {
                return *s;
            }
            from_bit -= s.length;
        }
        self.sections[self.sections.len() - 1]
    }

    /// Integrate from the bit up, hoisting (`hoisting`: the drag adds to the tension) or with
    /// static tension (no drag in it).
    pub fn surface(&self, hoisting: bool) -> Surface {
        let ds = 0.1;
        let n = (self.total_depth / ds).round() as usize;
        let ds = self.total_depth / n as f64;
        let (mut tension, mut torque, mut drag, mut x) = (0.0, 0.0, 0.0, 0.0);
        for k in (0..n).rev() {
            let top = k as f64 * ds;
            let mid = top + 0.5 * ds;
            let s = self.section(mid);
            let w = s.mass * self.gravity * self.buoyancy_factor;
            let a = self.inclination(mid);
            let kappa = (self.inclination(top + ds) - self.inclination(top)) / ds;
            let normal = (w * a.sin() - tension * kappa).abs();
            let d = self.friction * normal * ds;
            let area = PI / 4.0 * (s.od * s.od - s.id * s.id);
            x += (drag + 0.5 * d) * ds / (self.youngs_modulus * area);
            drag += d;
            torque += self.friction * s.contact_od / 2.0 * normal * ds;
            tension += w * a.cos() * ds + if hoisting { d } else { 0.0 };
        }
        Surface {
            tension,
            torque,
            drag,
            distributed_critical_displacement: x,
        }
    }
}
