//! Harm in the time-domain check: what a slip does, as numbers, per rotation pattern against
//! no rotation — how often the BHA slips, its peak speed and deceleration (in g at the BHA,
//! where the MWD sits), the elastic energy one slip releases (½·k·x²), and the swing of the
//! bottom-hole pressure.

use serde::{Deserialize, Serialize};

use super::{Layers, RotationPattern};

/// Standard gravity, for accelerations in g [m/s²] (ISO 80000-3).
pub const STANDARD_GRAVITY: f64 = 9.806_65;

/// Which way a harm measure moved against no rotation.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Change {
    /// lower by more than [`HARM_TOLERANCE`]
    Lower,
    /// within [`HARM_TOLERANCE`]
    Same,
    Higher,
}

/// A harm measure counts as changed when it moves by more than this share of the
/// no-rotation value (the simulator's own sampling scatter is a few per cent).
pub const HARM_TOLERANCE: f64 = 0.05;

fn change(value: f64, baseline: f64) -> Change {
    let scale = baseline.abs().max(f64::MIN_POSITIVE);
    if value < baseline - HARM_TOLERANCE * scale {
        Change::Lower
    } else if value > baseline + HARM_TOLERANCE * scale {
        Change::Higher
    } else {
        Change::Same
    }
}

/// What a concept's verdict on harm rests on.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum HarmVerdict {
    /// fewer slips and less energy per slip, and the bottom-hole pressure no worse
    Reduces,
    /// some measures fall, others do not (e.g. fewer slips at the same peak BHA speed)
    Partly,
    /// nothing falls
    DoesNotReduce,
    /// no time-domain check ran
    NotSimulated,
}

/// One concept's harm measures in the time-domain check, against no rotation.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct ConceptHarm {
    pub name: String,
    pub pattern: RotationPattern,
    /// the time-domain check's measures; `None`: it did not run
    pub measures: Option<BaselineHarm>,
    pub slips: Change,
    pub peak_speed: Change,
    pub peak_acceleration: Change,
    pub slip_energy: Change,
    pub bhp_range: Option<Change>,
    pub verdict: HarmVerdict,
}

/// One rotation pattern's harm measures (no rotation's is the reference of every
/// [`ConceptHarm`]).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct BaselineHarm {
    pub axial_slips: usize,
    pub max_bha_axial_velocity_m_s: f64,
    pub max_bha_axial_acceleration_m_s2: f64,
    pub max_slip_energy_j: f64,
    pub bhp_range_pa: Option<f64>,
}

/// Harm in the time-domain check: the baseline's measures and each concept's against them.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Harm {
    pub baseline: Option<BaselineHarm>,
    pub concepts: Vec<ConceptHarm>,
    /// the harm as numbers, per bit depth
    pub depths: Vec<HarmAtDepth>,
}

/// What one connection does to the string, as numbers.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct HarmNumbers {
    /// axial slips of the BHA over the simulated connection
    pub axial_slips: usize,
    /// the BHA's peak deceleration, at the BHA where the MWD sits [g]
    pub peak_deceleration_g: f64,
    /// the elastic energy the largest slip released [J]
    pub slip_energy_j: f64,
    /// the BHA's peak axial speed [m/s]: for a turning string, the speed the rotation lets it
    /// follow the heave with
    pub bha_peak_speed_m_s: f64,
    /// the swing (range) of the bottom-hole pressure over the connection [Pa]
    pub bhp_swing_pa: Option<f64>,
}

/// One concept's harm numbers at a bit depth.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct ConceptHarmNumbers {
    pub name: String,
    /// `None`: its pattern was not simulated
    pub numbers: Option<HarmNumbers>,
}

/// The harm at one bit depth, per concept against no rotation.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct HarmAtDepth {
    /// [m]
    pub bit_md_m: f64,
    /// the surface speed the rotating patterns were simulated at [rpm]
    pub rpm: Option<f64>,
    /// ½·k·x_crit²: the energy the string stores when the heave breaks the BHA loose, with
    /// the lumped axial stiffness k and x_crit of eq. 5.17 [J] — the closed form beside the
    /// simulated slip energy
    pub stored_at_break_loose_j: f64,
    /// no rotation
    pub baseline: Option<HarmNumbers>,
    pub concepts: Vec<ConceptHarmNumbers>,
}

fn numbers(
    slips: usize,
    acceleration: f64,
    energy: f64,
    speed: f64,
    bhp: Option<f64>,
) -> HarmNumbers {
    HarmNumbers {
        axial_slips: slips,
        peak_deceleration_g: acceleration / STANDARD_GRAVITY,
        slip_energy_j: energy,
        bha_peak_speed_m_s: speed,
        bhp_swing_pa: bhp,
    }
}

/// The harm numbers at total depth from the study's time-domain checks.
fn at_total_depth(x: &Layers) -> HarmAtDepth {
    let cases = &x.dynamic.cases;
    let bhp_of = |name: Option<&str>, p: &RotationPattern| {
        x.hydraulics
            .patterns
            .iter()
            .find(|b| match name {
                Some(n) => b.concepts.iter().any(|c| c == n),
                None => &b.pattern == p,
            })
            .map(|b| b.margins.bhp_range_pa)
    };
    let of = |p: &RotationPattern, name: Option<&str>| {
        cases.iter().find(|c| &c.pattern == p).map(|k| {
            numbers(
                k.axial_slips,
                k.max_bha_axial_acceleration_m_s2,
                k.max_slip_energy_j,
                k.max_bha_axial_velocity_m_s,
                bhp_of(name, p),
            )
        })
    };
    let m = x.mechanics;
    HarmAtDepth {
        bit_md_m: x.study.total_depth,
        rpm: x.dynamic.rpm,
        stored_at_break_loose_j: 0.5
            * m.axial_stiffness_n_per_m
            * m.critical_displacement_m
            * m.critical_displacement_m,
        baseline: of(&RotationPattern::NoRotation, None),
        concepts: x
            .concepts
            .concepts
            .iter()
            .map(|c| ConceptHarmNumbers {
                name: c.name.clone(),
                numbers: of(&c.pattern.simulated(), Some(&c.name)),
            })
            .collect(),
    }
}

pub(super) fn harm(x: &Layers) -> Harm {
    let cases = &x.dynamic.cases;
    let of = |p: &RotationPattern| cases.iter().find(|c| &c.pattern == p);
    let bhp_of = |p: &RotationPattern| {
        x.hydraulics
            .patterns
            .iter()
            .find(|b| &b.pattern == p)
            .map(|b| b.margins.bhp_range_pa)
    };
    let none_case = of(&RotationPattern::NoRotation);
    let none_bhp = bhp_of(&RotationPattern::NoRotation);
    let concepts = x
        .concepts
        .concepts
        .iter()
        .map(|c| {
            let pattern = c.pattern.simulated();
            let case = of(&pattern);
            let bhp = x
                .hydraulics
                .patterns
                .iter()
                .find(|b| b.concepts.iter().any(|n| n == &c.name))
                .map(|b| b.margins.bhp_range_pa);
            match (case, none_case) {
                (Some(k), Some(n)) => {
                    let slips = change(k.axial_slips as f64, n.axial_slips as f64);
                    let peak_speed =
                        change(k.max_bha_axial_velocity_m_s, n.max_bha_axial_velocity_m_s);
                    let peak_acceleration = change(
                        k.max_bha_axial_acceleration_m_s2,
                        n.max_bha_axial_acceleration_m_s2,
                    );
                    let slip_energy = change(k.max_slip_energy_j, n.max_slip_energy_j);
                    let bhp_range = bhp.zip(none_bhp).map(|(b, n)| change(b, n));
                    let all = [slips, peak_speed, peak_acceleration, slip_energy];
                    let verdict = if slips == Change::Lower
                        && slip_energy == Change::Lower
                        && bhp_range != Some(Change::Higher)
                    {
                        HarmVerdict::Reduces
                    } else if all.contains(&Change::Lower) || bhp_range == Some(Change::Lower) {
                        HarmVerdict::Partly
                    } else {
                        HarmVerdict::DoesNotReduce
                    };
                    ConceptHarm {
                        name: c.name.clone(),
                        pattern: k.pattern,
                        measures: Some(BaselineHarm {
                            axial_slips: k.axial_slips,
                            max_bha_axial_velocity_m_s: k.max_bha_axial_velocity_m_s,
                            max_bha_axial_acceleration_m_s2: k.max_bha_axial_acceleration_m_s2,
                            max_slip_energy_j: k.max_slip_energy_j,
                            bhp_range_pa: bhp,
                        }),
                        slips,
                        peak_speed,
                        peak_acceleration,
                        slip_energy,
                        bhp_range,
                        verdict,
                    }
                }
                _ => ConceptHarm {
                    name: c.name.clone(),
                    pattern,
                    measures: None,
                    slips: Change::Same,
                    peak_speed: Change::Same,
                    peak_acceleration: Change::Same,
                    slip_energy: Change::Same,
                    bhp_range: None,
                    verdict: HarmVerdict::NotSimulated,
                },
            }
        })
        .collect();
    Harm {
        baseline: none_case.map(|n| BaselineHarm {
            axial_slips: n.axial_slips,
            max_bha_axial_velocity_m_s: n.max_bha_axial_velocity_m_s,
            max_bha_axial_acceleration_m_s2: n.max_bha_axial_acceleration_m_s2,
            max_slip_energy_j: n.max_slip_energy_j,
            bhp_range_pa: none_bhp,
        }),
        concepts,
        depths: vec![at_total_depth(x)],
    }
}
