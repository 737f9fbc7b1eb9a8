//! The hydraulics settings in SI, checked: the hole, the mud and the pressure window at the
//! bit. The study file's units are parsed elsewhere; this type only holds SI numbers and
//! rejects values no physics can use, each error naming the field and the number.

use serde::{Deserialize, Serialize};

use crate::units::{KG_M3_PER_PPG, M_PER_IN, PA_PER_LBF_PER_100FT2};

/// One section of open hole or casing, from the end of the one above (or the surface) down to
/// `to_md_m`.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq)]
pub struct HoleInterval {
    /// bottom of the interval, measured depth [m]
    pub to_md_m: f64,
    /// hole (or casing inside) diameter [m]
    pub diameter_m: f64,
}

/// Whether mud can pass the bit into the string.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum PipeEnd {
    /// A float valve (or plugged bit) stops flow into the bore: the pipe displaces its full
    /// outside volume.
    #[default]
    #[serde(alias = "closed")]
    Closed,
    /// Mud moves through the bit; the displaced flow splits between bore and annulus.
    #[serde(alias = "open")]
    Open,
}

/// Power-law (Ostwald–de Waele) rheology τ = K·γ̇ⁿ.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq)]
pub struct PowerLaw {
    /// flow behaviour index n [-]
    pub n: f64,
    /// consistency index K [Pa·sⁿ]
    pub k_pa_sn: f64,
}

/// The hydraulics settings (SI). Build one with [`Hydraulics::typical_obm`] and override
/// fields, then call [`Hydraulics::check`].
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
pub struct Hydraulics {
    /// hole intervals from the surface down, by increasing `to_md_m`
    pub hole: Vec<HoleInterval>,
    /// mud density ρ [kg/m³]
    pub mud_density_kg_m3: f64,
    /// Bingham plastic viscosity μp [Pa·s]
    pub plastic_viscosity_pa_s: f64,
    /// Bingham yield point τy [Pa]
    pub yield_point_pa: f64,
    /// When given, the friction laws use this power-law fit instead of PV and YP.
    pub power_law: Option<PowerLaw>,
    /// mud bulk modulus K [Pa]; wave speed c = √(K/ρ). Enter an effective modulus to include
    /// the compliance of the hole wall and the pipe (1/K_eff = 1/K + wall compliance).
    pub bulk_modulus_pa: f64,
    pub pipe_end: PipeEnd,
    /// pore pressure at the bit, gauge [Pa]
    pub pore_pressure_pa_at_bit: f64,
    /// fracture pressure at the bit, gauge [Pa]
    pub fracture_pressure_pa_at_bit: f64,
    /// surface back pressure on the annulus, gauge [Pa] (0 with open returns)
    pub back_pressure_pa: f64,
}

/// Why hydraulics settings cannot be used.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SettingsError {
    #[error("hydraulics.{field} = {value}: must be a finite number")]
    NotFinite { field: &'static str, value: f64 },
    #[error("hydraulics.{field} = {value}: must be greater than zero")]
    NotPositive { field: &'static str, value: f64 },
    #[error("hydraulics.{field} = {value}: must not be negative")]
    Negative { field: &'static str, value: f64 },
    #[error("hydraulics.hole is empty: at least one interval reaching the bit is needed")]
    EmptyHole,
    #[error(
        "hydraulics.hole[{index}] ends at {to_md_m} m, not below the interval above it ({previous_to_md_m} m): intervals go from the surface down"
    )]
    HoleOrder {
        index: usize,
        to_md_m: f64,
        previous_to_md_m: f64,
    },
    #[error(
        "hydraulics.hole[{index}].{field} = {value}: must be a finite number greater than zero"
    )]
    HoleValue {
        index: usize,
        field: &'static str,
        value: f64,
    },
    #[error("hydraulics.power_law.n = {n}: the flow behaviour index must lie in (0, 2]")]
    PowerLawIndex { n: f64 },
    #[error(
        "hydraulics: the fracture pressure at the bit ({fracture_pa} Pa) must exceed the pore pressure ({pore_pa} Pa)"
    )]
    Window { pore_pa: f64, fracture_pa: f64 },
    #[error(
        "hydraulics: without a power law the plastic viscosity must be greater than zero (got {value} Pa·s)"
    )]
    NoViscosity { value: f64 },
}

/// Default mud density [kg/m³]: 1.40 sg (11.7 ppg), the mud of the thesis base case
/// (`concepts/thesis-base.ron`: buoyancy factor 0.82 ↔ 1400 kg/m³ with 7850 kg/m³ steel), inside
/// the 10.0–16.5 ppg range typical of oil-based muds in intermediate and production sections
/// (Rigzone, "How to perform mud testing during drilling operations", typical OBM/SBM targets).
pub const DEFAULT_MUD_DENSITY_KG_M3: f64 = 1400.0;

/// Default plastic viscosity [Pa·s]: 30 cP, inside the 15–35 cP typical of OBM/SBM (Rigzone,
/// as above).
pub const DEFAULT_PLASTIC_VISCOSITY_PA_S: f64 = 0.030;

/// Default yield point [Pa]: 15 lbf/100 ft² = 7.18 Pa, inside the 10–25 lbf/100 ft² typical of
/// OBM/SBM (Rigzone, as above).
pub const DEFAULT_YIELD_POINT_PA: f64 = 15.0 * PA_PER_LBF_PER_100FT2;

/// Compressibilities of mud components [1/psi] from Turri (2003), "Drilling Fluid
/// Compressibility": water 3.0e-6, oil 5.0e-6, solids 0.2e-6.
pub const COMPRESSIBILITY_WATER_PER_PSI: f64 = 3.0e-6;
pub const COMPRESSIBILITY_OIL_PER_PSI: f64 = 5.0e-6;
pub const COMPRESSIBILITY_SOLIDS_PER_PSI: f64 = 0.2e-6;

/// Volume fractions (oil, water, solids) of the default mud: an 80/20 oil–water ratio with
/// 0.80 sg base oil and fresh water (liquid phase 0.8·0.80 + 0.2·1.00 = 0.84 sg), weighted to
/// 1.40 sg with 4.2 sg barite: solids fraction (1.40 − 0.84)/(4.2 − 0.84) = 1/6, oil 2/3,
/// water 1/6.
pub const DEFAULT_MUD_FRACTIONS: (f64, f64, f64) = (2.0 / 3.0, 1.0 / 6.0, 1.0 / 6.0);

/// Bulk modulus of a mud from its volume fractions (oil, water, solids) and Turri's (2003)
/// component compressibilities: c_e = Σ fᵢ·cᵢ, K = 1/c_e [Pa].
pub fn mixture_bulk_modulus(oil: f64, water: f64, solids: f64) -> f64 {
    let c_per_psi = oil * COMPRESSIBILITY_OIL_PER_PSI
        + water * COMPRESSIBILITY_WATER_PER_PSI
        + solids * COMPRESSIBILITY_SOLIDS_PER_PSI;
    crate::units::PA_PER_PSI / c_per_psi
}

/// Design margins in equivalent mud weight [kg/m³] used by [`Hydraulics::typical_obm`]: the
/// casing-seat design criteria of Ghalambor & Guo (2005, casing design notes, "Design
/// criteria"): swab consideration 0.3 ppg below the mud for the pore pressure; surge
/// consideration 0.3 ppg plus safety factor 0.2 ppg above the mud for the fracture pressure.
pub const DEFAULT_SWAB_MARGIN_KG_M3: f64 = 0.3 * KG_M3_PER_PPG;
pub const DEFAULT_FRACTURE_MARGIN_KG_M3: f64 = 0.5 * KG_M3_PER_PPG;

impl Hydraulics {
    /// A typical oil-based mud in the given hole, with the pressure window at the bit of a
    /// well designed to the minimum casing-seat criteria. `hole` from the surface down,
    /// `tvd_at_bit_m` TVD of the bit [m], `gravity_m_s2` g [m/s²].
    ///
    /// | field | default | source |
    /// |---|---|---|
    /// | `mud_density_kg_m3` | 1400 (1.40 sg, 11.7 ppg) | [`DEFAULT_MUD_DENSITY_KG_M3`] |
    /// | `plastic_viscosity_pa_s` | 0.030 (30 cP) | [`DEFAULT_PLASTIC_VISCOSITY_PA_S`] |
    /// | `yield_point_pa` | 7.18 (15 lbf/100 ft²) | [`DEFAULT_YIELD_POINT_PA`] |
    /// | `power_law` | none (Bingham plastic) | |
    /// | `bulk_modulus_pa` | 1.78e9 → c = 1128 m/s | [`mixture_bulk_modulus`] of [`DEFAULT_MUD_FRACTIONS`] |
    /// | `pipe_end` | `Closed` (float valve; the larger surge) | |
    /// | `pore_pressure_pa_at_bit` | (ρ − 0.3 ppg)·g·TVD | [`DEFAULT_SWAB_MARGIN_KG_M3`] |
    /// | `fracture_pressure_pa_at_bit` | (ρ + 0.5 ppg)·g·TVD | [`DEFAULT_FRACTURE_MARGIN_KG_M3`] |
    /// | `back_pressure_pa` | 0 (open returns during a connection) | |
    ///
    /// The speed of sound √(K/ρ) = 1128 m/s lies in the 1100–1300 m/s usually quoted for
    /// oil-based muds; the window defaults are placeholders for a real well's pore and
    /// fracture pressures.
    pub fn typical_obm(hole: Vec<HoleInterval>, tvd_at_bit_m: f64, gravity_m_s2: f64) -> Self {
        let rho = DEFAULT_MUD_DENSITY_KG_M3;
        let (oil, water, solids) = DEFAULT_MUD_FRACTIONS;
        Hydraulics {
            hole,
            mud_density_kg_m3: rho,
            plastic_viscosity_pa_s: DEFAULT_PLASTIC_VISCOSITY_PA_S,
            yield_point_pa: DEFAULT_YIELD_POINT_PA,
            power_law: None,
            bulk_modulus_pa: mixture_bulk_modulus(oil, water, solids),
            pipe_end: PipeEnd::Closed,
            pore_pressure_pa_at_bit: (rho - DEFAULT_SWAB_MARGIN_KG_M3)
                * gravity_m_s2
                * tvd_at_bit_m,
            fracture_pressure_pa_at_bit: (rho + DEFAULT_FRACTURE_MARGIN_KG_M3)
                * gravity_m_s2
                * tvd_at_bit_m,
            back_pressure_pa: 0.0,
        }
    }

    /// Speed of sound in the mud c = √(K/ρ) [m/s].
    pub fn wave_speed_m_s(&self) -> f64 {
        (self.bulk_modulus_pa / self.mud_density_kg_m3).sqrt()
    }

    /// Hole diameter at measured depth `md_m` [m]: the first interval whose bottom is at or
    /// below it; `None` below the last interval.
    pub fn hole_diameter_at(&self, md_m: f64) -> Option<f64> {
        self.hole
            .iter()
            .find(|h| md_m <= h.to_md_m)
            .map(|h| h.diameter_m)
    }

    /// Check every field; the first problem found is returned.
    pub fn check(&self) -> Result<(), SettingsError> {
        fn finite(field: &'static str, value: f64) -> Result<(), SettingsError> {
            if value.is_finite() {
                Ok(())
            } else {
                Err(SettingsError::NotFinite { field, value })
            }
        }
        fn positive(field: &'static str, value: f64) -> Result<(), SettingsError> {
            finite(field, value)?;
            if value > 0.0 {
                Ok(())
            } else {
                Err(SettingsError::NotPositive { field, value })
            }
        }
        fn non_negative(field: &'static str, value: f64) -> Result<(), SettingsError> {
            finite(field, value)?;
            if value >= 0.0 {
                Ok(())
            } else {
                Err(SettingsError::Negative { field, value })
            }
        }
        if self.hole.is_empty() {
            return Err(SettingsError::EmptyHole);
        }
        let mut previous = 0.0;
        for (index, h) in self.hole.iter().enumerate() {
            for (field, value) in [("to_md_m", h.to_md_m), ("diameter_m", h.diameter_m)] {
                if !(value.is_finite() && value > 0.0) {
                    return Err(SettingsError::HoleValue {
                        index,
                        field,
                        value,
                    });
                }
            }
            if h.to_md_m <= previous {
                return Err(SettingsError::HoleOrder {
                    index,
                    to_md_m: h.to_md_m,
                    previous_to_md_m: previous,
                });
            }
            previous = h.to_md_m;
        }
        positive("mud_density_kg_m3", self.mud_density_kg_m3)?;
        non_negative("plastic_viscosity_pa_s", self.plastic_viscosity_pa_s)?;
        non_negative("yield_point_pa", self.yield_point_pa)?;
        match self.power_law {
            Some(p) => {
                finite("power_law.n", p.n)?;
                if !(p.n > 0.0 && p.n <= 2.0) {
                    return Err(SettingsError::PowerLawIndex { n: p.n });
                }
                positive("power_law.k_pa_sn", p.k_pa_sn)?;
            }
            None => {
                if self.plastic_viscosity_pa_s <= 0.0 {
                    return Err(SettingsError::NoViscosity {
                        value: self.plastic_viscosity_pa_s,
                    });
                }
            }
        }
        positive("bulk_modulus_pa", self.bulk_modulus_pa)?;
        finite("pore_pressure_pa_at_bit", self.pore_pressure_pa_at_bit)?;
        finite(
            "fracture_pressure_pa_at_bit",
            self.fracture_pressure_pa_at_bit,
        )?;
        finite("back_pressure_pa", self.back_pressure_pa)?;
        if self.fracture_pressure_pa_at_bit <= self.pore_pressure_pa_at_bit {
            return Err(SettingsError::Window {
                pore_pa: self.pore_pressure_pa_at_bit,
                fracture_pa: self.fracture_pressure_pa_at_bit,
            });
        }
        Ok(())
    }
}

/// Standard bit sizes [in], the sizes rigs and bit makers stock because they pass standard
/// API casing (IADC/API bit-size series; 6, 8 1/2, 12 1/4 and 17 1/2 in are the workhorses,
/// 6 3/4, 7 7/8 and 9 7/8 in frequent intermediates: KingPDC, "PDC drill bit sizes").
pub const STANDARD_BIT_SIZES_IN: &[f64] = &[
    3.875, 4.75, 5.875, 6.0, 6.125, 6.5, 6.75, 7.875, 8.375, 8.5, 8.75, 9.875, 10.625, 12.25,
    14.75, 16.0, 17.5, 22.0, 26.0, 36.0,
];

/// Least diametral clearance of the default hole over the string's largest contact OD [m]:
/// 1.5 in, the thesis's own pairing of 7 in collars and tool joints with its 8.5 in hole
/// (appendix, base-case script: `Well.HoleSize = 8.5*0.0254`). It is also the washover rule
/// of thumb that an 8 1/2 in hole takes collars up to about 6 3/4–7 in (drillingmanual.com,
/// "Drill collar size selection": the largest collar that can still be washed over and
/// fished).
pub const DEFAULT_HOLE_CLEARANCE_M: f64 = 1.5 * M_PER_IN;

/// The default hole diameter [m] for a string whose largest contact OD is
/// `largest_contact_od_m` [m]: the smallest of [`STANDARD_BIT_SIZES_IN`] at least
/// [`DEFAULT_HOLE_CLEARANCE_M`] larger, or the contact OD plus that clearance beyond the list.
///
/// # Examples
/// ```
/// use stickslip::domain::hydraulics::default_hole_diameter;
/// // 7 in tool joints and collars (thesis Table 1): 7 + 1.5 = 8.5 in, a standard size
/// assert!((default_hole_diameter(7.0 * 0.0254) - 8.5 * 0.0254).abs() < 1e-12);
/// // 6 1/2 in: 8 in is not standard, the next is 8 3/8 in
/// assert!((default_hole_diameter(6.5 * 0.0254) - 8.375 * 0.0254).abs() < 1e-12);
/// ```
pub fn default_hole_diameter(largest_contact_od_m: f64) -> f64 {
    let needed_in = (largest_contact_od_m + DEFAULT_HOLE_CLEARANCE_M) / M_PER_IN;
    STANDARD_BIT_SIZES_IN
        .iter()
        .find(|&&d| d >= needed_in - 1e-9)
        .map_or(largest_contact_od_m + DEFAULT_HOLE_CLEARANCE_M, |d| {
            d * M_PER_IN
        })
}

/// A hydraulics field the study left out, and what took its place (for the assumptions the
/// report lists; the values themselves are in [`HydraulicsSettings::hydraulics`]).
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq)]
#[serde(tag = "field", rename_all = "snake_case")]
pub enum HydraulicsDefault {
    /// one interval to the bit, [`default_hole_diameter`] of the largest contact OD [m]
    Hole { largest_contact_od_m: f64 },
    /// the study's own mud (`mud_density`, or the one its buoyancy factor implies)
    MudDensity,
    /// [`DEFAULT_PLASTIC_VISCOSITY_PA_S`]
    PlasticViscosity,
    /// [`DEFAULT_YIELD_POINT_PA`]
    YieldPoint,
    /// [`mixture_bulk_modulus`] of [`DEFAULT_MUD_FRACTIONS`]
    BulkModulus,
    /// closed (a float valve)
    PipeEnd,
    /// mud weight − [`DEFAULT_SWAB_MARGIN_KG_M3`] at the bit's TVD
    PorePressure,
    /// mud weight + [`DEFAULT_FRACTURE_MARGIN_KG_M3`] at the bit's TVD
    FracturePressure,
    /// none (open returns)
    BackPressure,
}

/// Default cell length of the transient annulus model [m] (see
/// `hydraulics::transient::DEFAULT_CELL_LENGTH_M` for the accuracy it buys).
pub const DEFAULT_CELL_LENGTH_M: f64 = 20.0;

/// The study's hydraulics section, checked: the settings in SI, the transient grid and which
/// fields took their defaults.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
pub struct HydraulicsSettings {
    pub hydraulics: Hydraulics,
    /// longest cell of the transient model [m]
    pub cell_length_m: f64,
    /// the fields the study left out
    pub defaults: Vec<HydraulicsDefault>,
}

#[cfg(test)]
mod tests {
    use super::*;

    fn hole() -> Vec<HoleInterval> {
        vec![HoleInterval {
            to_md_m: 5486.4,
            diameter_m: 8.5 * 0.0254,
        }]
    }

    #[test]
    fn default_mud_by_hand() {
        let h = Hydraulics::typical_obm(hole(), 2000.0, 9.81);
        assert!(h.check().is_ok());
        // 30 cP = 0.030 Pa·s; 15 lbf/100 ft² = 15 · 4.448222 / (100 · 0.3048²) = 7.1820 Pa
        assert_eq!(h.plastic_viscosity_pa_s, 0.030);
        assert!(
            (h.yield_point_pa - 7.1820).abs() < 1e-4,
            "{}",
            h.yield_point_pa
        );
        // Turri (2003) mixture rule, 2/3 oil, 1/6 water, 1/6 solids:
        // c_e = (2/3)·5.0e-6 + (1/6)·3.0e-6 + (1/6)·0.2e-6 = 3.8667e-6 1/psi
        // K = 6894.757 / 3.8667e-6 = 1.7831e9 Pa; c = √(1.7831e9/1400) = 1128.6 m/s
        assert!(
            (h.bulk_modulus_pa - 1.7831e9).abs() < 1e5,
            "{}",
            h.bulk_modulus_pa
        );
        assert!((h.wave_speed_m_s() - 1128.6).abs() < 0.1);
        assert!((1100.0..=1300.0).contains(&h.wave_speed_m_s()));
        // pore (11.683 − 0.3 ppg) and fracture (11.683 + 0.5 ppg) at TVD 2000 m, g = 9.81:
        // 0.3 ppg = 35.948 kg/m³ → (1400 − 35.948)·9.81·2000 = 26.763 MPa
        // 0.5 ppg = 59.913 kg/m³ → (1400 + 59.913)·9.81·2000 = 28.643 MPa
        assert!((h.pore_pressure_pa_at_bit - 26.763e6).abs() < 2e3);
        assert!((h.fracture_pressure_pa_at_bit - 28.643e6).abs() < 2e3);
    }

    #[test]
    fn check_names_the_field_and_value() {
        let mut h = Hydraulics::typical_obm(hole(), 2000.0, 9.81);
        h.mud_density_kg_m3 = -1.0;
        assert_eq!(
            h.check(),
            Err(SettingsError::NotPositive {
                field: "mud_density_kg_m3",
                value: -1.0
            })
        );
        let mut h = Hydraulics::typical_obm(hole(), 2000.0, 9.81);
        h.hole.push(HoleInterval {
            to_md_m: 100.0,
            diameter_m: 0.3,
        });
        assert!(matches!(
            h.check(),
            Err(SettingsError::HoleOrder { index: 1, .. })
        ));
        let mut h = Hydraulics::typical_obm(hole(), 2000.0, 9.81);
        h.fracture_pressure_pa_at_bit = h.pore_pressure_pa_at_bit;
        assert!(matches!(h.check(), Err(SettingsError::Window { .. })));
        let mut h = Hydraulics::typical_obm(hole(), 2000.0, 9.81);
        h.power_law = Some(PowerLaw {
            n: 0.0,
            k_pa_sn: 1.0,
        });
        assert_eq!(h.check(), Err(SettingsError::PowerLawIndex { n: 0.0 }));
        let mut h = Hydraulics::typical_obm(hole(), 2000.0, 9.81);
        h.bulk_modulus_pa = f64::NAN;
        assert!(matches!(
            h.check(),
            Err(SettingsError::NotFinite {
                field: "bulk_modulus_pa",
                ..
            })
        ));
        let message = SettingsError::NotPositive {
            field: "mud_density_kg_m3",
            value: -1.0,
        }
        .to_string();
        assert!(message.contains("mud_density_kg_m3") && message.contains("-1"));
    }

    #[test]
    fn hole_lookup() {
        let h = Hydraulics {
            hole: vec![
                HoleInterval {
                    to_md_m: 1000.0,
                    diameter_m: 0.3,
                },
                HoleInterval {
                    to_md_m: 2000.0,
                    diameter_m: 0.2,
                },
            ],
            ..Hydraulics::typical_obm(hole(), 2000.0, 9.81)
        };
        assert_eq!(h.hole_diameter_at(0.0), Some(0.3));
        assert_eq!(h.hole_diameter_at(1000.0), Some(0.3));
        assert_eq!(h.hole_diameter_at(1000.1), Some(0.2));
        assert_eq!(h.hole_diameter_at(2000.1), None);
    }
}
