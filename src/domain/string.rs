//! Drill-string sections (DC, HWDP, DP, …) from the bit upward.

use serde::{Deserialize, Serialize};

use super::GeometryError;

#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
#[serde(rename_all = "snake_case")]
pub enum StringLength {
    /// [m]
    Fixed(f64),
    /// whatever remains of the string length (only the top section)
    Rest,
}

/// A section as the study describes it (SI).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct SectionSpec {
    pub name: String,
    pub length: StringLength,
    /// [m]
    pub od: f64,
    /// [m]
    pub id: f64,
    /// mass per length in air [kg/m]
    pub weight_per_length: f64,
    /// diameter in contact with the wall [m] (tool joint OD for drill pipe)
    pub contact_od: f64,
    /// make-up torque of its connections [N·m]; `None`: the study's
    #[serde(default)]
    pub make_up_torque: Option<f64>,
}

/// A section with its length resolved and its place in the well.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Section {
    pub name: String,
    /// [m]
    pub length: f64,
    /// [m]
    pub od: f64,
    /// [m]
    pub id: f64,
    /// [kg/m]
    pub weight_per_length: f64,
    /// [m]
    pub contact_od: f64,
    /// make-up torque of its connections [N·m]; `None`: the study's
    #[serde(default)]
    pub make_up_torque: Option<f64>,
    /// measured depth of the section's top [m]
    pub top_md: f64,
    /// measured depth of the section's bottom [m]
    pub bottom_md: f64,
}

impl Section {
    /// Steel cross-section A = π/4·(OD² − ID²) [m²] (eq. 5.13).
    pub fn area(&self) -> f64 {
        std::f64::consts::PI / 4.0 * (self.od * self.od - self.id * self.id)
    }

    /// Polar moment of inertia J = π/32·(OD⁴ − ID⁴) [m⁴] (eq. 5.27).
    pub fn polar_moment(&self) -> f64 {
        std::f64::consts::PI / 32.0 * (self.od.powi(4) - self.id.powi(4))
    }

    /// Radius at which wall friction acts [m] (section 4.1.3: half the TJOD for DP, half
    /// the OD for collars).
    pub fn contact_radius(&self) -> f64 {
        self.contact_od / 2.0
    }
}

/// The thinnest wall of drill pipe as ID/OD: API drill pipe runs from about 0.74 (3 1/2 in
/// 15.50 lb/ft) to 0.87 (5 1/2 in 21.90 lb/ft); heavy-weight pipe is about 0.6 (5 1/2 in HWDP,
/// 3 3/8 in ID) and collars less (API Spec 5DP and RP 7G tables).
pub const DRILL_PIPE_MIN_ID_OD: f64 = 0.7;

impl Section {
    /// Drill pipe: tool joints larger than the body and a thin wall (ID/OD at least
    /// [`DRILL_PIPE_MIN_ID_OD`]); collars and heavy-weight pipe are the BHA.
    pub fn is_drill_pipe(&self) -> bool {
        self.contact_od > self.od * (1.0 + 1e-9) && self.id >= DRILL_PIPE_MIN_ID_OD * self.od
    }
}

/// Measured depth of the top of the BHA [m]: the top of the run of sections from the bit that
/// are not drill pipe ([`Section::is_drill_pipe`]), so that on a tapered string (5 7/8 in
/// over 5 in drill pipe) it is the top of the collars or heavy-weight pipe, not of the 5 in
/// pipe. `sections` from the bit upward; TD (no BHA) when the lowest section is drill pipe,
/// the surface when every section is BHA.
///
/// # Examples
///
/// ```
/// use stickslip::domain::string::{resolve_string, top_of_bha, SectionSpec, StringLength};
/// let s = |name: &str, l, od: f64, id: f64, tj: f64| SectionSpec {
///     name: name.into(), length: l, od: od * 0.0254, id: id * 0.0254,
///     weight_per_length: 30.0, contact_od: tj * 0.0254, make_up_torque: None,
/// };
/// // collars (91.44 m) under 5 in and 5 7/8 in drill pipe
/// let string = resolve_string(&[
///     s("DC", StringLength::Fixed(91.44), 7.0, 2.25, 7.0),
///     s("DP 5", StringLength::Fixed(1828.8), 5.0, 4.276, 6.625),
///     s("DP", StringLength::Rest, 5.875, 5.045, 7.0),
/// ], 5486.4).unwrap();
/// assert!((top_of_bha(&string) - (5486.4 - 91.44)).abs() < 1e-9);
/// ```
pub fn top_of_bha(sections: &[Section]) -> f64 {
    let bha = sections.iter().take_while(|s| !s.is_drill_pipe()).count();
    match bha {
        0 => sections.first().map_or(0.0, |s| s.bottom_md),
        n if n == sections.len() => 0.0,
        n => sections[n - 1].top_md,
    }
}

/// Resolve section lengths for a string of `total_length` [m] hung from the surface to the
/// bit. Sections are listed from the bit upward; only the last may be `Rest`.
pub fn resolve_string(
    specs: &[SectionSpec],
    total_length: f64,
) -> Result<Vec<Section>, GeometryError> {
    let fixed: f64 = specs
        .iter()
        .map(|s| {
            if let StringLength::Fixed(l) = s.length {
                l
            } else {
                0.0
            }
        })
        .sum();
    let has_rest = specs.iter().any(|s| s.length == StringLength::Rest);
    let tol = 1e-6 * total_length.max(1.0);
    if has_rest {
        if fixed >= total_length - tol {
            let top = specs.last().map(|s| s.name.clone()).unwrap_or_default();
            return Err(GeometryError::NothingLeftForRest {
                top,
                fixed_m: fixed,
                length_m: total_length,
            });
        }
    } else if (fixed - total_length).abs() > tol {
        return Err(GeometryError::LengthMismatch {
            fixed_m: fixed,
            length_m: total_length,
        });
    }
    let mut out = Vec::with_capacity(specs.len());
    let mut bottom = total_length;
    for s in specs {
        let length = match s.length {
            StringLength::Fixed(l) => l,
            StringLength::Rest => total_length - fixed,
        };
        let top = (bottom - length).max(0.0);
        out.push(Section {
            name: s.name.clone(),
            length,
            od: s.od,
            id: s.id,
            weight_per_length: s.weight_per_length,
            contact_od: s.contact_od,
            make_up_torque: s.make_up_torque,
            top_md: top,
            bottom_md: bottom,
        });
        bottom = top;
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(name: &str, length: StringLength) -> SectionSpec {
        SectionSpec {
            name: name.into(),
            length,
            od: 0.1397,
            id: 0.1214,
            weight_per_length: 32.59,
            contact_od: 0.1778,
            make_up_torque: None,
        }
    }

    #[test]
    fn rest_takes_what_is_left() {
        let s = resolve_string(
            &[
                spec("DC", StringLength::Fixed(91.44)),
                spec("DP", StringLength::Rest),
            ],
            5486.4,
        )
        .unwrap();
        assert!((s[1].length - 5394.96).abs() < 1e-9);
        assert!((s[0].top_md - 5394.96).abs() < 1e-9);
        assert_eq!(s[1].top_md, 0.0);
    }

    #[test]
    fn too_long_is_an_error() {
        let e = resolve_string(
            &[
                spec("DC", StringLength::Fixed(6000.0)),
                spec("DP", StringLength::Rest),
            ],
            5486.4,
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("nothing is left"), "{e}");
        let e = resolve_string(&[spec("DP", StringLength::Fixed(6000.0))], 5486.4)
            .unwrap_err()
            .to_string();
        assert!(e.contains("longer than the well"), "{e}");
    }

    #[test]
    fn polar_moments_of_the_thesis() {
        // eq. 5.31: J1 = 9.71e-5 m^4 (7 x 2.25 in collar), J2 = 1.61e-5 m^4 (5.5 x 4.778 in DP)
        let mut dc = resolve_string(&[spec("DC", StringLength::Fixed(100.0))], 100.0)
            .unwrap()
            .remove(0);
        dc.od = 7.0 * 0.0254;
        dc.id = 2.25 * 0.0254;
        assert!((dc.polar_moment() - 9.71e-5).abs() < 0.005e-5);
        let dp = resolve_string(&[spec("DP", StringLength::Fixed(100.0))], 100.0)
            .unwrap()
            .remove(0);
        assert!((dp.polar_moment() - 1.61e-5).abs() < 0.005e-5);
    }
}
