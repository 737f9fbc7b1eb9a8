//! Thesis Table 9 (section 6.2.2): the first five torsional modes for string lengths of
//! 22,000 and 30,000 ft, with the thesis's Table 8 data (G = 11.2·10⁶ psi, c = 10,400 ft/s),
//! run on the embedded base case and set beside the thesis's numbers and the analytic
//! eq. 6.61.

use serde::{Deserialize, Serialize};

use crate::input::{self, Source};
use crate::mechanics::vibration::study as vib;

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

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Table9 {
    /// what was run
    pub case: String,
    pub tolerance_rpm: f64,
    pub rows: Vec<Table9Row>,
}

/// Run the vibration layer on the embedded base case with the thesis's Table 8 G and c at
/// each length of Table 9.
pub fn table9() -> Result<Table9, String> {
    let mut rows = Vec::new();
    for (length_ft, modes) in TABLE_9 {
        let study = input::load(
            Source::Default,
            &[
                format!("well.total_depth=\"{length_ft} ft\""),
                "steel.shear_modulus=\"11.2e6 psi\"".to_string(),
                "vibration.shear_wave_speed=\"10400 ft/s\"".to_string(),
            ],
        )
        .map_err(|e| format!("Table 9 case: {e}"))?;
        let settings = vib::settings(&study).map_err(|e| e.to_string())?;
        let r = vib::analyse(&study, &settings, vib::VibrationOptions::default())?;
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
        case: "embedded thesis base case (Table 1 string) with the thesis's Table 8 G = 11.2e6 psi and c = 10,400 ft/s, f_e = 0.25".into(),
        tolerance_rpm: TOLERANCE_RPM,
        rows,
    })
}
