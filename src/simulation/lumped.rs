//! The drill string as lumped elements: each section cut into equal elements no
//! longer than the study's element length; node 0 is the top (in the slips, prescribed),
//! free nodes 1…n sit at the bottom of each element, node n is the bit.
//!
//! Per element e of length Δl in a section of area A, polar moment J and mass per length m′:
//!
//! ```text
//! axial spring      k_e  = E·A/Δl          (eq. 5.11 per element)
//! torsional spring  kt_e = G·J/Δl          (eq. 5.25 per element)
//! mass              m′·Δl                  (the section's weight in air, tool joints included)
//! polar inertia     (m′/A)·J·Δl            (ρ_eff·J·Δl, ρ_eff = m′/A)
//! ```
//!
//! Node masses and inertias are lumped half from each adjoining element. The wall contact of
//! the soft-string solution (mechanics core, eqs. 4.5–4.6; N per length on the 1 m grid) is
//! summed over each lumped element and split half to each of its end nodes; the top element
//! gives all of its contact to its lower node (the top node is held by the slips), so ΣN is
//! kept exactly. The contact radius of a node is the N-weighted mean of its elements'.

use serde::{Deserialize, Serialize};

use crate::domain::simulation::{NormalForceCase, SimulationSettings};
use crate::domain::Study;

/// The lumped model. Arrays are per free node i = 0…n−1 (node i+1 of the module docs);
/// spring i joins free node i to the node above it (the top for i = 0).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct LumpedString {
    /// measured depth of each free node [m]
    pub node_md: Vec<f64>,
    /// [kg]
    pub mass: Vec<f64>,
    /// [kg·m²]
    pub inertia: Vec<f64>,
    /// spring above each node [N/m]
    pub axial_stiffness: Vec<f64>,
    /// spring above each node [N·m/rad]
    pub torsional_stiffness: Vec<f64>,
    /// wall contact force at each node [N]
    pub normal_force: Vec<f64>,
    /// [m]
    pub contact_radius: Vec<f64>,
    /// tension at the top of the frictionless hanging string [N] (mechanics `Static` case)
    pub static_top_tension: f64,
    /// string length [m]
    pub length: f64,
    /// largest axial wave speed √(E·A/m′) over the sections [m/s]
    pub axial_wave_speed: f64,
    /// largest torsional wave speed √(G·J/(ρ_eff·J)) [m/s]
    pub torsional_wave_speed: f64,
    /// the string sections each element spans (element i above free node i): the lowest
    /// and the highest index into `section_names` (one section but where short sections are
    /// merged into one element, [`element_layout`])
    pub element_sections: Vec<(usize, usize)>,
    /// the sections' names, from the bit upward as the study lists them
    pub section_names: Vec<String>,
    /// the free node at each section's top, where a node sits there (`None` for the
    /// section at the surface and for a section merged into an element)
    pub section_top_node: Vec<Option<usize>>,
}

/// Why a simulation could not be set up.
#[derive(Debug, Clone, PartialEq)]
pub enum ModelError {
    /// user input: the message names the field, the value and what was expected
    Input {
        field: String,
        value: String,
        problem: String,
    },
    /// the mechanics core failed
    Mechanics(crate::mechanics::MechanicsError),
}

impl std::fmt::Display for ModelError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ModelError::Input {
                field,
                value,
                problem,
            } => write!(f, "`{field}` = {value}: {problem}"),
            ModelError::Mechanics(m) => write!(f, "mechanics: {m}"),
        }
    }
}

impl LumpedString {
    /// Number of free nodes (= elements).
    pub fn len(&self) -> usize {
        self.mass.len()
    }

    pub fn is_empty(&self) -> bool {
        self.mass.is_empty()
    }

    /// A uniform string from explicit properties, no wall contact: `length` L [m] in
    /// `elements` pieces, `axial_rigidity` E·A [N], `torsional_rigidity` G·J [N·m²],
    /// `mass_per_length` m′ [kg/m], `inertia_per_length` ρ·J [kg·m]. For the validation tests.
    pub fn uniform(
        length: f64,
        elements: usize,
        axial_rigidity: f64,
        torsional_rigidity: f64,
        mass_per_length: f64,
        inertia_per_length: f64,
    ) -> Self {
        let dl = length / elements as f64;
        let mut s = LumpedString {
            node_md: (1..=elements).map(|i| i as f64 * dl).collect(),
            mass: vec![mass_per_length * dl; elements],
            inertia: vec![inertia_per_length * dl; elements],
            axial_stiffness: vec![axial_rigidity / dl; elements],
            torsional_stiffness: vec![torsional_rigidity / dl; elements],
            normal_force: vec![0.0; elements],
            contact_radius: vec![0.0; elements],
            static_top_tension: 0.0,
            length,
            axial_wave_speed: (axial_rigidity / mass_per_length).sqrt(),
            torsional_wave_speed: (torsional_rigidity / inertia_per_length).sqrt(),
            element_sections: vec![(0, 0); elements],
            section_names: vec!["string".to_string()],
            section_top_node: vec![None],
        };
        if let Some(last) = s.mass.last_mut() {
            *last *= 0.5;
        }
        if let Some(last) = s.inertia.last_mut() {
            *last *= 0.5;
        }
        s
    }

    /// Build the lumped model of a study (module docs).
    pub fn from_study(study: &Study, settings: &SimulationSettings) -> Result<Self, ModelError> {
        let sol = crate::mechanics::solve(study).map_err(ModelError::Mechanics)?;
        let dl = settings.element_length;
        let value = format!("\"{dl} m\"");
        if dl > study.total_depth {
            return Err(ModelError::Input {
                field: "simulation.element_length".into(),
                value,
                problem: format!(
                    "is longer than the string ({:.1} m): use at most {:.1} m",
                    study.total_depth, study.total_depth
                ),
            });
        }
        let e_mod = study.steel.youngs_modulus;
        let g_mod = study.steel.shear_modulus;
        // elements from the surface down: (top md, bottom md)
        let elements = element_layout(&sol.sections, dl);
        let n = elements.len();
        let mut model = LumpedString {
            node_md: elements.iter().map(|e| e.1).collect(),
            mass: vec![0.0; n],
            inertia: vec![0.0; n],
            axial_stiffness: vec![0.0; n],
            torsional_stiffness: vec![0.0; n],
            normal_force: vec![0.0; n],
            contact_radius: vec![0.0; n],
            static_top_tension: sol.statik.tension[0],
            length: study.total_depth,
            axial_wave_speed: 0.0,
            torsional_wave_speed: 0.0,
            element_sections: Vec::with_capacity(n),
            section_names: sol.sections.iter().map(|s| s.name.clone()).collect(),
            section_top_node: sol
                .sections
                .iter()
                .map(|s| {
                    elements
                        .iter()
                        .position(|e| (e.1 - s.top_md).abs() <= 1e-6 * s.top_md.max(1.0))
                })
                .collect(),
        };
        for s in &sol.sections {
            let rho_eff = s.weight_per_length / s.area();
            model.axial_wave_speed = model
                .axial_wave_speed
                .max((e_mod * s.area() / s.weight_per_length).sqrt());
            model.torsional_wave_speed = model.torsional_wave_speed.max((g_mod / rho_eff).sqrt());
        }
        let mut radius_weight = vec![0.0; n];
        let mut fallback_radius = vec![0.0; n];
        for (i, &(top, bottom)) in elements.iter().enumerate() {
            // the sections the element spans: springs in series, masses summed
            let (mut compliance, mut torsional_compliance, mut m, mut inertia) =
                (0.0, 0.0, 0.0, 0.0);
            let (mut lowest, mut highest) = (usize::MAX, 0usize);
            let mut longest = 0.0;
            for (index, s) in sol.sections.iter().enumerate() {
                let part = bottom.min(s.bottom_md) - top.max(s.top_md);
                if part <= 1e-9 * bottom.max(1.0) {
                    continue;
                }
                let rho_eff = s.weight_per_length / s.area();
                compliance += part / (e_mod * s.area());
                torsional_compliance += part / (g_mod * s.polar_moment());
                m += s.weight_per_length * part;
                inertia += rho_eff * s.polar_moment() * part;
                lowest = lowest.min(index);
                highest = highest.max(index);
                if part > longest {
                    longest = part;
                    fallback_radius[i] = s.contact_radius();
                }
            }
            model.axial_stiffness[i] = 1.0 / compliance;
            model.torsional_stiffness[i] = 1.0 / torsional_compliance;
            model.element_sections.push((lowest, highest));
            model.mass[i] += 0.5 * m;
            model.inertia[i] += 0.5 * inertia;
            if i > 0 {
                model.mass[i - 1] += 0.5 * m;
                model.inertia[i - 1] += 0.5 * inertia;
            }
        }
        let forces = match settings.normal_forces {
            NormalForceCase::Hoisting => &sol.hoisting,
            NormalForceCase::Static => &sol.statik,
        };
        let mut e = 0;
        for (g, grid_element) in sol.grid.elements.iter().enumerate() {
            let mid = 0.5 * (sol.grid.md[g] + sol.grid.md[g + 1]);
            while e + 1 < n && mid > elements[e].1 {
                e += 1;
            }
            let contact = forces.normal[g].abs() * grid_element.length;
            let r = sol.sections[grid_element.section].contact_radius();
            let shares: [(usize, f64); 2] = if e == 0 {
                [(0, contact), (0, 0.0)]
            } else {
                [(e - 1, 0.5 * contact), (e, 0.5 * contact)]
            };
            for (node, share) in shares {
                model.normal_force[node] += share;
                radius_weight[node] += share * r;
            }
        }
        for i in 0..n {
            model.contact_radius[i] = if model.normal_force[i] > 0.0 {
                radius_weight[i] / model.normal_force[i]
            } else {
                fallback_radius[i]
            };
        }
        Ok(model)
    }

    /// Σ N over the nodes [N].
    pub fn total_normal_force(&self) -> f64 {
        self.normal_force.iter().sum()
    }

    /// Stability limit of the explicit (symplectic Euler) step [s]: 2/ω_max with ω_max² bounded
    /// by Gershgorin's theorem, max over nodes of 2·(k_above + k_below)/m, axial and torsional.
    /// For a uniform string this is Δl/c, the element's wave travel time.
    pub fn stability_limit(&self) -> f64 {
        let n = self.len();
        let mut lambda: f64 = 0.0;
        for i in 0..n {
            let below_a = if i + 1 < n {
                self.axial_stiffness[i + 1]
            } else {
                0.0
            };
            let below_t = if i + 1 < n {
                self.torsional_stiffness[i + 1]
            } else {
                0.0
            };
            lambda = lambda.max(2.0 * (self.axial_stiffness[i] + below_a) / self.mass[i]);
            lambda = lambda.max(2.0 * (self.torsional_stiffness[i] + below_t) / self.inertia[i]);
        }
        2.0 / lambda.sqrt()
    }

    /// The natural frequencies [rad/s] of the frictionless string fixed at the top, lowest
    /// first: eigenvalues of M^(−½)·K·M^(−½), axial (`torsional` false) or torsional.
    pub fn natural_frequencies(&self, torsional: bool) -> Vec<f64> {
        let n = self.len();
        let (k, m) = if torsional {
            (&self.torsional_stiffness, &self.inertia)
        } else {
            (&self.axial_stiffness, &self.mass)
        };
        let mut a = nalgebra::DMatrix::<f64>::zeros(n, n);
        for i in 0..n {
            let below = if i + 1 < n { k[i + 1] } else { 0.0 };
            a[(i, i)] = (k[i] + below) / m[i];
            if i + 1 < n {
                let off = -k[i + 1] / (m[i] * m[i + 1]).sqrt();
                a[(i, i + 1)] = off;
                a[(i + 1, i)] = off;
            }
        }
        let mut w: Vec<f64> = nalgebra::SymmetricEigen::new(a)
            .eigenvalues
            .iter()
            .map(|l| l.max(0.0).sqrt())
            .collect();
        w.sort_by(f64::total_cmp);
        w
    }
}

/// The elements of a string [m], from the surface down as (top MD, bottom MD), no longer
/// than `element_length` Δl [m]: every section boundary is a node, except where a section
/// (or a run of sections) is shorter than Δl/2 — a jar, a sub, a short stand of heavy-weight
/// pipe — which is merged into its shorter neighbour, so that no element is shorter than
/// Δl/2 and none sets a time step far below that of the rest (the stability limit is the
/// wave travel time of the shortest element). Each stretch between nodes is then cut into
/// equal elements no longer than Δl. An element spanning several sections has their springs
/// in series and their masses summed ([`LumpedString::from_study`]).
///
/// ```
/// # use stickslip::domain::string::Section;
/// use stickslip::simulation::lumped::element_layout;
/// let section = |name: &str, top: f64, bottom: f64| Section {
///     name: name.into(), length: bottom - top, od: 0.127, id: 0.108,
///     weight_per_length: 30.0, contact_od: 0.168, top_md: top, bottom_md: bottom,
///     make_up_torque: None,
/// };
/// // DP 0–1000 m, a 10 m jar, collars 1010–1100 m, from the bit upward as a study lists them
/// let sections = [section("DC", 1010.0, 1100.0), section("jar", 1000.0, 1010.0), section("DP", 0.0, 1000.0)];
/// let e = element_layout(&sections, 50.0);
/// // 20 elements of DP, the jar merged with the collars below it (100 m: 2 elements of 50 m)
/// assert_eq!(e.len(), 22);
/// assert_eq!(e[19], (950.0, 1000.0));
/// assert_eq!(e[20], (1000.0, 1050.0));
/// assert_eq!(e[21], (1050.0, 1100.0));
/// ```
pub fn element_layout(
    sections: &[crate::domain::string::Section],
    element_length: f64,
) -> Vec<(f64, f64)> {
    // stretches between kept nodes, from the surface down
    let mut stretches: Vec<(f64, f64)> = sections
        .iter()
        .rev()
        .map(|s| (s.top_md, s.bottom_md))
        .collect();
    let short = 0.5 * element_length;
    while stretches.len() > 1 {
        let (k, length) = stretches
            .iter()
            .enumerate()
            .map(|(k, s)| (k, s.1 - s.0))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap_or((0, f64::INFINITY));
        if length >= short * (1.0 - 1e-9) {
            break;
        }
        // merge with the shorter neighbour
        let above = (k > 0).then(|| stretches[k - 1].1 - stretches[k - 1].0);
        let below = stretches.get(k + 1).map(|s| s.1 - s.0);
        let with = match (above, below) {
            (Some(a), Some(b)) if b < a => k + 1,
            (Some(_), _) => k - 1,
            _ => k + 1,
        };
        let (lo, hi) = (k.min(with), k.max(with));
        stretches[lo] = (stretches[lo].0, stretches[hi].1);
        stretches.remove(hi);
    }
    let mut elements = Vec::new();
    for (top, bottom) in stretches {
        let length = bottom - top;
        let count = ((length / element_length) - 1e-9).ceil().max(1.0) as usize;
        let piece = length / count as f64;
        for k in 0..count {
            let lower = if k + 1 == count {
                bottom
            } else {
                top + (k + 1) as f64 * piece
            };
            elements.push((top + k as f64 * piece, lower));
        }
    }
    elements
}
