//! Thesis Table 9 (section 6.2.2): the first five torsional modes for string lengths of
//! 22,000 and 30,000 ft, with the thesis's Table 8 data (G = 11.2·10⁶ psi, c = 10,400 ft/s),
//! run on the embedded base case and set beside the thesis's numbers and the analytic
//! eq. 6.61.

use serde::{Deserialize, Serialize};

use crate::domain::Study;
use crate::mechanics::vibration::analysis as vib;
use crate::units::{M_PER_FT, PA_PER_PSI};

/// The thesis's Table 9: (string length [ft], [(frequency [Hz, "cps"], rotary speed [rpm])]).
pub const TABLE_9: [(f64, [(f64, f64); 5]); 2] = [
    (
        22000.0,
        [
            (0.24, 57.0),
            (0.48, 115.0),
            (0.72, 172.0),
            (0.96, 230.0),
            (1.20, 287.0),
        ],
    ),
    (
        30000.0,
        [
            (0.18, 42.0),
            (0.35, 84.0),
            (0.53, 126.0),
            (0.70, 168.0),
            (0.88, 210.0),
        ],
    ),
];

/// The thesis read its RPM off a 1 rpm grid: ±1 rpm.
pub const TOLERANCE_RPM: f64 = 1.0;

/// One mode at one length.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct Table9Row {
    pub length_ft: f64,
    pub mode: usize,
    pub thesis_hz: f64,
    pub thesis_rpm: f64,
    pub ours_hz: Option<f64>,
    pub ours_rpm: Option<f64>,
    /// eq. 6.61: n·c/(2L)·60/f_e
    pub analytic_rpm: Option<f64>,
    /// ours − thesis [rpm]
    pub difference_rpm: Option<f64>,
    pub agrees: bool,
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Table9 {
    /// the shear modulus and shear-wave speed of the thesis's Table 8 that this case uses
    /// instead of the study's [Pa], [m/s]
    pub shear_modulus_pa: f64,
    pub shear_wave_speed_m_s: f64,
    pub excitations_per_rotation: f64,
    pub tolerance_rpm: f64,
    pub rows: Vec<Table9Row>,
}

/// Table 8's shear modulus, 11.2·10⁶ psi [Pa].
pub const THESIS_SHEAR_MODULUS: f64 = 11.2e6 * PA_PER_PSI;
/// Table 8's shear-wave speed, 10,400 ft/s [m/s].
pub const THESIS_SHEAR_WAVE_SPEED: f64 = 10_400.0 * M_PER_FT;

/// Run the vibration layer on the thesis base case `base` with the thesis's Table 8 G and c
/// at each length of Table 9.
pub fn table9(base: &Study) -> Result<Table9, String> {
    let mut rows = Vec::new();
    let mut settings = base.vibration.clone();
    settings.shear_wave_speed = THESIS_SHEAR_WAVE_SPEED;
    for (length_ft, modes) in TABLE_9 {
        let mut study = base
            .with_total_depth(length_ft * M_PER_FT)
            .map_err(|e| e.to_string())?;
        study.steel.shear_modulus = THESIS_SHEAR_MODULUS;
        let r = vib::analyse(&study, &settings, vib::VibrationOptions::default())
            .map_err(|e| e.to_string())?;
        for (k, (thesis_hz, thesis_rpm)) in modes.into_iter().enumerate() {
            let mode = r.modes.get(k);
            let ours_rpm = mode.map(|m| m.rpm);
            let difference_rpm = ours_rpm.map(|o| o - thesis_rpm);
            rows.push(Table9Row {
                length_ft,
                mode: k + 1,
                thesis_hz,
                thesis_rpm,
                ours_hz: mode.map(|m| m.frequency_hz),
                ours_rpm,
                analytic_rpm: r.analytic_rpm.get(k).copied(),
                difference_rpm,
                agrees: difference_rpm.is_some_and(|d| d.abs() <= TOLERANCE_RPM),
            });
        }
    }
    Ok(Table9 {
        shear_modulus_pa: THESIS_SHEAR_MODULUS,
        shear_wave_speed_m_s: THESIS_SHEAR_WAVE_SPEED,
        excitations_per_rotation: settings.excitations_per_rotation,
        tolerance_rpm: TOLERANCE_RPM,
        rows,
    })
}
