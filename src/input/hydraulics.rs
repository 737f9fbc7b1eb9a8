//! The `hydraulics: (...)` section of a study file and its checks into
//! [`crate::domain::hydraulics::HydraulicsSettings`]: the hole, the mud and the pressure
//! window at the bit for the surge and swab of the string in the slips. Every field is
//! optional; each default is stated in [`HydraulicsFile`] and recorded in
//! [`HydraulicsSettings::defaults`] so that the report can list it.

use serde::{Deserialize, Serialize};

use super::check::Checker;
use crate::domain::hydraulics::{
    default_hole_diameter, mixture_bulk_modulus, HoleInterval, Hydraulics, HydraulicsDefault,
    HydraulicsSettings, PipeEnd, PowerLaw, DEFAULT_CELL_LENGTH_M, DEFAULT_FRACTURE_MARGIN_KG_M3,
    DEFAULT_MUD_FRACTIONS, DEFAULT_PLASTIC_VISCOSITY_PA_S, DEFAULT_SWAB_MARGIN_KG_M3,
    DEFAULT_YIELD_POINT_PA,
};
use crate::domain::string::Section;
use crate::units::{parse_quantity, Kind, QuantityError, M_PER_IN};

/// `hydraulics: (...)` in the study file. Every field is optional:
///
/// | field | default | source |
/// |---|---|---|
/// | `hole` | one interval to the bit, the smallest standard bit size ≥ the largest contact OD + 1.5 in (8.5 in for the thesis's 7 in tool joints) | [`crate::domain::hydraulics::default_hole_diameter`] |
/// | `mud_density` | the study's own mud (`mud_density`, or the one its buoyancy factor implies: 0.82 → 1413 kg/m³) | |
/// | `plastic_viscosity` | 30 cP | typical OBM/SBM (Rigzone) |
/// | `yield_point` | 15 lbf/100ft2 | typical OBM/SBM (Rigzone) |
/// | `power_law` | none: the Bingham plastic | |
/// | `bulk_modulus` or `speed_of_sound` | 1.78 GPa, an 80/20 OBM at 1.40 sg by Turri's (2003) mixture rule | |
/// | `pipe_end` | `Closed` (a float valve; the larger surge) | |
/// | `pore_pressure` | the mud weight − 0.3 ppg at the bit's TVD | Ghalambor & Guo (2005) swab criterion |
/// | `fracture_pressure` | the mud weight + 0.5 ppg at the bit's TVD | Ghalambor & Guo (2005) surge criterion + safety factor |
/// | `back_pressure` | 0 (open returns) | |
/// | `cell_length` | 20 m | the transient's accuracy/cost trade (hydraulics::transient) |
#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct HydraulicsFile {
    /// open-hole or casing inside diameter down to each measured depth, from the surface down
    #[serde(default)]
    pub hole: Option<Vec<HoleFile>>,
    #[serde(default)]
    pub mud_density: Option<String>,
    /// Bingham plastic viscosity, e.g. "30 cP"
    #[serde(default)]
    pub plastic_viscosity: Option<String>,
    /// Bingham yield point, e.g. "15 lbf/100ft2"
    #[serde(default)]
    pub yield_point: Option<String>,
    /// a power-law fit used instead of the Bingham plastic
    #[serde(default)]
    pub power_law: Option<PowerLawFile>,
    /// mud bulk modulus, e.g. "1.8 GPa" (or give `speed_of_sound`)
    #[serde(default)]
    pub bulk_modulus: Option<String>,
    /// speed of sound in the mud, e.g. "1130 m/s": bulk modulus ρ·c²
    #[serde(default)]
    pub speed_of_sound: Option<String>,
    /// `Closed` (float valve) or `Open`
    #[serde(default)]
    pub pipe_end: Option<PipeEnd>,
    /// at the bit: a pressure ("300 bar", "4350 psi") or a gradient ("12.5 ppg", "1.5 sg",
    /// "0.65 psi/ft", "14.7 kPa/m"), a gradient times the bit's TVD
    #[serde(default)]
    pub pore_pressure: Option<String>,
    /// as `pore_pressure`
    #[serde(default)]
    pub fracture_pressure: Option<String>,
    /// surface back pressure on the annulus, e.g. "20 bar"
    #[serde(default)]
    pub back_pressure: Option<String>,
    /// longest cell of the transient annulus model
    #[serde(default)]
    pub cell_length: Option<String>,
}

/// One hole interval: its inside diameter down to measured depth `to`.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct HoleFile {
    pub to: String,
    pub diameter: String,
}

/// τ = K·γ̇ⁿ: `n` [-] and `k` with its unit, e.g. "0.5 Pa*s^n" or "1.05 lbf*s^n/100ft2".
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct PowerLawFile {
    pub n: f64,
    pub k: String,
}

/// What the hydraulics checks need from the rest of the study.
#[derive(Clone, Copy, Debug)]
pub struct Core<'a> {
    /// the resolved string, from the bit upward
    pub sections: &'a [Section],
    /// measured depth of the bit [m]
    pub bit_md_m: f64,
    /// true vertical depth of the bit [m]
    pub tvd_at_bit_m: f64,
    /// the study's mud [kg/m³]
    pub mud_density_kg_m3: f64,
    /// [m/s²]
    pub gravity_m_s2: f64,
}

/// Check a `hydraulics` section (absent: all defaults). `core` is `None` when the well or
/// the string has errors of its own: the section's fields are then checked for their units
/// and envelopes only.
pub fn check(
    c: &Checker,
    file: Option<&HydraulicsFile>,
    core: Option<Core<'_>>,
) -> Option<HydraulicsSettings> {
    let default = HydraulicsFile::default();
    let file = file.unwrap_or(&default);
    let mut defaults = Vec::new();

    let hole = check_hole(c, file.hole.as_deref(), core, &mut defaults);

    let mud_density = match &file.mud_density {
        Some(t) => {
            let rho = c.measure("hydraulics.mud_density", t, Kind::Density);
            if let (Some(rho), Some(core)) = (rho, core) {
                let study = core.mud_density_kg_m3;
                if (rho - study).abs() > 0.01 * study {
                    c.warn(
                        "hydraulics.mud_density",
                        format!("\"{t}\""),
                        format!(
                            "differs from the study's mud ({study:.0} kg/m3, given or implied by the buoyancy factor), which the torque and drag and the simulator use"
                        ),
                    );
                }
            }
            rho
        }
        None => {
            defaults.push(HydraulicsDefault::MudDensity);
            core.map(|k| k.mud_density_kg_m3)
        }
    };

    let plastic_viscosity = match &file.plastic_viscosity {
        Some(t) => c.measure("hydraulics.plastic_viscosity", t, Kind::Viscosity),
        None => {
            defaults.push(HydraulicsDefault::PlasticViscosity);
            Some(DEFAULT_PLASTIC_VISCOSITY_PA_S)
        }
    };
    let yield_point = match &file.yield_point {
        Some(t) => c.measure("hydraulics.yield_point", t, Kind::Pressure),
        None => {
            defaults.push(HydraulicsDefault::YieldPoint);
            Some(DEFAULT_YIELD_POINT_PA)
        }
    };
    let power_law = match &file.power_law {
        Some(p) => {
            let n = c.number("hydraulics.power_law.n", p.n);
            let k = consistency(c, "hydraulics.power_law.k", &p.k);
            n.zip(k).map(|(n, k_pa_sn)| Some(PowerLaw { n, k_pa_sn }))
        }
        None => Some(None),
    };
    if let (Some(pv), Some(None)) = (plastic_viscosity, power_law) {
        if pv <= 0.0 {
            c.error::<()>(
                "hydraulics.plastic_viscosity",
                format!(
                    "\"{}\"",
                    file.plastic_viscosity.as_deref().unwrap_or_default()
                ),
                "must be greater than zero for a Bingham plastic (or give `power_law: (n: …, k: …)`)",
            );
        }
    }

    let bulk_modulus = match (&file.bulk_modulus, &file.speed_of_sound) {
        (Some(_), Some(t)) => c.error(
            "hydraulics.speed_of_sound",
            format!("\"{t}\""),
            "give either `bulk_modulus` or `speed_of_sound`, not both",
        ),
        (Some(t), None) => c.measure("hydraulics.bulk_modulus", t, Kind::Pressure),
        (None, Some(t)) => {
            let speed = c.measure("hydraulics.speed_of_sound", t, Kind::Velocity);
            speed.zip(mud_density).map(|(s, rho)| rho * s * s)
        }
        (None, None) => {
            defaults.push(HydraulicsDefault::BulkModulus);
            let (oil, water, solids) = DEFAULT_MUD_FRACTIONS;
            Some(mixture_bulk_modulus(oil, water, solids))
        }
    };

    let pipe_end = match file.pipe_end {
        Some(e) => e,
        None => {
            defaults.push(HydraulicsDefault::PipeEnd);
            PipeEnd::Closed
        }
    };
    if let (PipeEnd::Open, Some(core)) = (pipe_end, core) {
        if let Some(solid) = core.sections.iter().find(|s| s.id <= 0.0) {
            c.error::<()>(
                "hydraulics.pipe_end",
                "Open",
                format!(
                    "an open pipe end needs a bore all the way down, but `{}` has no inside diameter",
                    solid.name
                ),
            );
        }
    }

    let back_pressure = match &file.back_pressure {
        Some(t) => c.measure("hydraulics.back_pressure", t, Kind::Pressure),
        None => {
            defaults.push(HydraulicsDefault::BackPressure);
            Some(0.0)
        }
    };
    let cell_length = match &file.cell_length {
        Some(t) => c.measure("hydraulics.cell_length", t, Kind::Length),
        None => Some(DEFAULT_CELL_LENGTH_M),
    };

    if let Some(k) = core.filter(|k| k.tvd_at_bit_m <= 0.0) {
        c.error::<()>(
            "well",
            format!("a bit at {:.1} m TVD", k.tvd_at_bit_m),
            "a well that ends below the rig floor (a positive true vertical depth at the bit)",
        );
    }
    let window = core
        .map(|k| (k.tvd_at_bit_m, k.gravity_m_s2))
        .filter(|(tvd, _)| *tvd > 0.0);
    let pore = match &file.pore_pressure {
        Some(t) => window_pressure(c, "hydraulics.pore_pressure", t, window),
        None => {
            defaults.push(HydraulicsDefault::PorePressure);
            mud_density
                .zip(window)
                .map(|(rho, (tvd, g))| (rho - DEFAULT_SWAB_MARGIN_KG_M3) * g * tvd)
        }
    };
    let fracture = match &file.fracture_pressure {
        Some(t) => window_pressure(c, "hydraulics.fracture_pressure", t, window),
        None => {
            defaults.push(HydraulicsDefault::FracturePressure);
            mud_density
                .zip(window)
                .map(|(rho, (tvd, g))| (rho + DEFAULT_FRACTURE_MARGIN_KG_M3) * g * tvd)
        }
    };
    if let (Some(p), Some(f)) = (pore, fracture) {
        if p >= f {
            let shown = file
                .pore_pressure
                .as_deref()
                .map(|t| format!("\"{t}\""))
                .unwrap_or_else(|| "the default (mud weight − 0.3 ppg)".into());
            let fracture_from = if file.fracture_pressure.is_some() {
                "`fracture_pressure`"
            } else {
                "the default fracture pressure (mud weight + 0.5 ppg)"
            };
            c.error::<()>(
                "hydraulics.pore_pressure",
                shown,
                format!(
                    "must be below {fracture_from}: at the bit the pore pressure is {:.1} bar and the fracture pressure {:.1} bar, so there is no window to drill in",
                    p / 1e5,
                    f / 1e5
                ),
            );
        }
    }

    let h = Hydraulics {
        hole: hole?,
        mud_density_kg_m3: mud_density?,
        plastic_viscosity_pa_s: plastic_viscosity?,
        yield_point_pa: yield_point?,
        power_law: power_law?,
        bulk_modulus_pa: bulk_modulus?,
        pipe_end,
        pore_pressure_pa_at_bit: pore?,
        fracture_pressure_pa_at_bit: fracture?,
        back_pressure_pa: back_pressure?,
    };
    let cell_length_m = cell_length?;
    if c.failed() {
        return None;
    }
    // the field checks above cover every rule of the settings; this only guards against a
    // rule added there and not here
    if let Err(e) = h.check() {
        return c.invalid(e.to_string());
    }
    Some(HydraulicsSettings {
        hydraulics: h,
        cell_length_m,
        defaults,
    })
}

/// The hole profile: each interval's depth and diameter against its envelope, the intervals
/// in order from the surface down, reaching the bit, and wider than the string's contact
/// diameter wherever they meet it.
fn check_hole(
    c: &Checker,
    hole: Option<&[HoleFile]>,
    core: Option<Core<'_>>,
    defaults: &mut Vec<HydraulicsDefault>,
) -> Option<Vec<HoleInterval>> {
    let Some(hole) = hole else {
        let core = core?;
        let largest = core
            .sections
            .iter()
            .map(|s| s.contact_od)
            .fold(0.0, f64::max);
        defaults.push(HydraulicsDefault::Hole {
            largest_contact_od_m: largest,
        });
        return Some(vec![HoleInterval {
            to_md_m: core.bit_md_m,
            diameter_m: default_hole_diameter(largest),
        }]);
    };
    if hole.is_empty() {
        return c.error(
            "hydraulics.hole",
            "[]",
            "give at least one interval reaching the bit, e.g. [(to: \"18000 ft\", diameter: \"8.5 in\")]",
        );
    }
    let checked: Vec<Option<HoleInterval>> = hole
        .iter()
        .enumerate()
        .map(|(i, h)| {
            let to = c.measure(&format!("hydraulics.hole.{i}.to"), &h.to, Kind::Length);
            let d = c.measure(
                &format!("hydraulics.hole.{i}.diameter"),
                &h.diameter,
                Kind::Length,
            );
            Some(HoleInterval {
                to_md_m: to?,
                diameter_m: d?,
            })
        })
        .collect();
    // order, from the surface down
    let mut above: Option<(usize, f64)> = Some((0, 0.0));
    for (i, h) in checked.iter().enumerate() {
        match (h, above) {
            (Some(h), Some((j, top))) => {
                if h.to_md_m <= top {
                    let what = if i == 0 {
                        "must be below the surface".to_string()
                    } else {
                        format!(
                            "must be deeper than the end of the interval above it (`hydraulics.hole.{j}.to` = \"{}\", {top:.1} m): list the hole from the surface down",
                            hole[j].to
                        )
                    };
                    c.error::<()>(
                        &format!("hydraulics.hole.{i}.to"),
                        format!("\"{}\"", hole[i].to),
                        what,
                    );
                }
                above = Some((i, h.to_md_m.max(top)));
            }
            _ => above = None,
        }
    }
    let intervals: Vec<HoleInterval> = checked.into_iter().collect::<Option<_>>()?;
    let core = core?;
    let last = intervals.len() - 1;
    let bottom = intervals[last].to_md_m;
    if bottom < core.bit_md_m * (1.0 - 1e-9) {
        c.error::<()>(
            &format!("hydraulics.hole.{last}.to"),
            format!("\"{}\"", hole[last].to),
            format!(
                "the hole ends at {bottom:.1} m, above the bit at {:.1} m MD ({:.0} ft, the study's total depth): the last interval must reach the bit",
                core.bit_md_m,
                core.bit_md_m / crate::units::M_PER_FT
            ),
        );
    }
    let mut top = 0.0;
    for (i, h) in intervals.iter().enumerate() {
        for s in core.sections {
            let from = s.top_md.max(top);
            let to = s.bottom_md.min(h.to_md_m);
            if to > from && s.contact_od >= h.diameter_m {
                c.error::<()>(
                    &format!("hydraulics.hole.{i}.diameter"),
                    format!("\"{}\"", hole[i].diameter),
                    format!(
                        "must be larger than the string's contact diameter: `{}` ({:.3} in) runs through this interval from {from:.1} m to {to:.1} m MD",
                        s.name,
                        s.contact_od / M_PER_IN
                    ),
                );
            }
        }
        top = h.to_md_m;
    }
    Some(intervals)
}

/// A pore or fracture pressure at the bit [Pa]: a pressure as it is, a pressure gradient or
/// an equivalent mud weight (ppg, sg, kg/m³) times the TVD of the bit; checked as an
/// equivalent mud weight against the envelope of `field`. `window` is (TVD [m], g [m/s²]),
/// `None` when the well has errors of its own.
fn window_pressure(
    c: &Checker,
    field: &str,
    text: &str,
    window: Option<(f64, f64)>,
) -> Option<f64> {
    let shown = format!("\"{text}\"");
    let expected = "expected a pressure at the bit (\"300 bar\", \"4350 psi\") or a gradient (\"12.5 ppg\", \"1.5 sg\", \"0.65 psi/ft\", \"14.7 kPa/m\")";
    let parsed = [Kind::Pressure, Kind::PressureGradient, Kind::Density]
        .into_iter()
        .map(|k| (k, parse_quantity(text, k)))
        .find(|(_, r)| !matches!(r, Err(QuantityError::WrongDimension { .. })));
    let (kind, value) = match parsed {
        Some((k, Ok(v))) => (k, v),
        Some((_, Err(e))) => return c.error(field, shown, format!("{e}; {expected}")),
        None => return c.error(field, shown, format!("has the wrong unit: {expected}")),
    };
    let (tvd, g) = window?;
    let pressure = match kind {
        Kind::Pressure => value,
        Kind::PressureGradient => value * tvd,
        _ => value * g * tvd,
    };
    let emw = pressure / (g * tvd);
    let shown = format!(
        "{shown} ({:.1} bar at the bit, {:.2} sg equivalent mud weight at {tvd:.0} m TVD)",
        pressure / 1e5,
        emw / 1000.0
    );
    c.in_envelope(field, emw, &shown).map(|_| pressure)
}

/// A power-law consistency index K [Pa·sⁿ]: a stress unit with `s^n` in it, e.g.
/// "0.5 Pa*s^n" or "1.05 lbf*s^n/100ft2", checked against the envelope of `field`.
fn consistency(c: &Checker, field: &str, text: &str) -> Option<f64> {
    let shown = format!("\"{text}\"");
    let expected = "expected a consistency index with its unit, e.g. \"0.5 Pa*s^n\" or \"1.05 lbf*s^n/100ft2\"";
    let stress = ["*s^n", "·s^n", "*sⁿ", "·sⁿ"]
        .iter()
        .find(|p| text.contains(*p))
        .map(|p| text.replacen(p, "", 1));
    let Some(stress) = stress else {
        return c.error(field, shown, expected);
    };
    match parse_quantity(&stress, Kind::Pressure) {
        Ok(v) => c.in_envelope(field, v, &shown),
        Err(e) => c.error(field, shown, format!("{e}; {expected}")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input::check::Checker;

    fn sections() -> Vec<Section> {
        // thesis Table 1: 300 ft of 7 in collars under 5.5 in DP with 7 in tool joints
        let dc = 300.0 * 0.3048;
        vec![
            Section {
                name: "DC".into(),
                length: dc,
                od: 7.0 * M_PER_IN,
                id: 2.25 * M_PER_IN,
                weight_per_length: 174.11,
                contact_od: 7.0 * M_PER_IN,
                make_up_torque: None,
                top_md: 5486.4 - dc,
                bottom_md: 5486.4,
            },
            Section {
                name: "DP".into(),
                length: 5486.4 - dc,
                od: 5.5 * M_PER_IN,
                id: 4.778 * M_PER_IN,
                weight_per_length: 32.59,
                contact_od: 7.0 * M_PER_IN,
                make_up_torque: None,
                top_md: 0.0,
                bottom_md: 5486.4 - dc,
            },
        ]
    }

    fn core(s: &[Section]) -> Core<'_> {
        Core {
            sections: s,
            bit_md_m: 5486.4,
            tvd_at_bit_m: 2417.05,
            mud_density_kg_m3: 1413.0,
            gravity_m_s2: 9.81,
        }
    }

    #[test]
    fn defaults_by_hand() {
        let s = sections();
        let c = Checker::new("test", None);
        let h = check(&c, None, Some(core(&s)));
        let (h, warnings) = c.finish(h).unwrap();
        assert!(warnings.is_empty());
        let x = &h.hydraulics;
        // 7 in + 1.5 in = 8.5 in, a standard bit size, to the bit
        assert_eq!(x.hole.len(), 1);
        assert!((x.hole[0].diameter_m - 8.5 * M_PER_IN).abs() < 1e-12);
        assert_eq!(x.hole[0].to_md_m, 5486.4);
        assert_eq!(x.mud_density_kg_m3, 1413.0);
        // pore (1413 − 0.3·119.826) · 9.81 · 2417.05 = 1377.052 · 23 711.26 = 32.652 MPa
        assert!((x.pore_pressure_pa_at_bit - 32.652e6).abs() < 2e3);
        // fracture (1413 + 0.5·119.826) · 23 711.26 = 1472.913 · 23 711.26 = 34.925 MPa
        assert!((x.fracture_pressure_pa_at_bit - 34.925e6).abs() < 2e3);
        assert_eq!(x.pipe_end, PipeEnd::Closed);
        assert_eq!(h.cell_length_m, 20.0);
        assert_eq!(h.defaults.len(), 9);
    }

    #[test]
    fn window_accepts_pressures_and_gradients() {
        let s = sections();
        let tvd_g = 2417.05 * 9.81;
        for (text, pa) in [
            ("300 bar", 300e5),
            // 12.5 ppg = 1497.83 kg/m³ · 9.81 · 2417.05
            ("12.5 ppg", 12.5 * crate::units::KG_M3_PER_PPG * tvd_g),
            ("1.3 sg", 1300.0 * tvd_g),
            // 0.6 psi/ft = 13 572.35 Pa/m · 2417.05 m
            ("0.6 psi/ft", 0.6 * 22_620.59 * 2417.05),
            ("13 kPa/m", 13e3 * 2417.05),
        ] {
            let f = HydraulicsFile {
                pore_pressure: Some(text.into()),
                fracture_pressure: Some("2.0 sg".into()),
                ..HydraulicsFile::default()
            };
            let c = Checker::new("test", None);
            let h = check(&c, Some(&f), Some(core(&s)));
            let (h, _) = c.finish(h).unwrap();
            let p = h.hydraulics.pore_pressure_pa_at_bit;
            assert!((p - pa).abs() < 1e-6 * pa + 1.0, "{text}: {p} vs {pa}");
        }
    }

    #[test]
    fn every_error_at_once() {
        let s = sections();
        let f = HydraulicsFile {
            hole: Some(vec![
                HoleFile {
                    to: "3000 m".into(),
                    diameter: "6.5 in".into(),
                },
                HoleFile {
                    to: "2000 m".into(),
                    diameter: "8.5 in".into(),
                },
            ]),
            plastic_viscosity: Some("-5 cP".into()),
            yield_point: Some("15 kg".into()),
            pore_pressure: Some("1.8 sg".into()),
            fracture_pressure: Some("1.6 sg".into()),
            ..HydraulicsFile::default()
        };
        let c = Checker::new("test", None);
        let h = check(&c, Some(&f), Some(core(&s)));
        let e = c.finish(h).unwrap_err();
        let fields: Vec<&str> = e.errors.iter().map(|d| d.field.as_str()).collect();
        for want in [
            "hydraulics.hole.0.diameter",
            "hydraulics.hole.1.to",
            "hydraulics.plastic_viscosity",
            "hydraulics.yield_point",
            "hydraulics.pore_pressure",
        ] {
            assert!(fields.contains(&want), "{want} not in {fields:?}");
        }
        let text = e.to_string();
        assert!(text.contains("above the bit"), "{text}");
        assert!(
            text.contains("list the hole from the surface down"),
            "{text}"
        );
        assert!(text.contains("`DP` (7.000 in)"), "{text}");
    }

    #[test]
    fn a_default_hole_follows_the_bit_and_a_given_one_bounds_it() {
        let study = crate::input::load_study(crate::input::Source::Default, &[]).unwrap();
        let longer = study.with_total_depth(6000.0).unwrap();
        assert_eq!(longer.hydraulics.hydraulics.hole[0].to_md_m, 6000.0);
        let given = crate::input::load_study(
            crate::input::Source::Default,
            &[r#"hydraulics.hole=[(to: "18000 ft", diameter: "8.5 in")]"#.into()],
        )
        .unwrap();
        // the study's own hole ends at TD: a deeper bit is a well it does not describe, as
        // the loader refuses `--set well.total_depth` below the hole
        let e = given.with_total_depth(6000.0).unwrap_err();
        assert!(e.to_string().contains("below the study's hole"), "{e}");
        let shorter = given.with_total_depth(5000.0).unwrap();
        assert!((shorter.hydraulics.hydraulics.hole[0].to_md_m - 5486.4).abs() < 1e-9);
        // and the window keeps its equivalent mud weights: pressures scale with the TVD
        let k = shorter.trajectory.tvd_at(5000.0) / given.trajectory.tvd_at(5486.4);
        let (a, b) = (&given.hydraulics.hydraulics, &shorter.hydraulics.hydraulics);
        assert!((b.pore_pressure_pa_at_bit - k * a.pore_pressure_pa_at_bit).abs() < 1e-6);
        assert!((b.fracture_pressure_pa_at_bit - k * a.fracture_pressure_pa_at_bit).abs() < 1e-6);
    }

    #[test]
    fn consistency_needs_its_power() {
        let c = Checker::new("test", None);
        // 1.05 lbf·sⁿ/100 ft² = 1.05 · 0.478 803 = 0.502 743 Pa·sⁿ
        let k = consistency(&c, "hydraulics.power_law.k", "1.05 lbf*s^n/100ft2");
        assert!((k.unwrap() - 0.502_743).abs() < 1e-6);
        assert_eq!(
            consistency(&c, "hydraulics.power_law.k", "0.5 Pa*s^n"),
            Some(0.5)
        );
        assert_eq!(consistency(&c, "hydraulics.power_law.k", "0.5 Pa"), None);
        assert!(c.failed());
    }
}
