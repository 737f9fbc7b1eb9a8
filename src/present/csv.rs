//! The CSV files: one writer, one layout per row type, shared by the command line
//! (`--csv FILE`) and the report's `tables/*.csv`. SI units, full precision, header names
//! that say the unit; an empty cell is an undefined or unbounded value (JSON `null`).

use crate::mechanics::vibration::analysis::VibrationResult;
use crate::mechanics::{KeyPoint, LengthRow, ProfileRow, WaveSweep};
use crate::simulation::TimeSeries;

/// A CSV table under construction.
pub struct Csv {
    text: String,
}

/// One CSV cell.
pub enum Cell<'a> {
    Num(f64),
    Opt(Option<f64>),
    Text(&'a str),
    Owned(String),
}

impl Csv {
    pub fn new(header: &[&str]) -> Self {
        let mut c = Csv {
            text: String::new(),
        };
        c.row(&header.iter().map(|h| Cell::Text(h)).collect::<Vec<_>>());
        c
    }

    pub fn row(&mut self, cells: &[Cell<'_>]) {
        let parts: Vec<String> = cells
            .iter()
            .map(|c| match c {
                Cell::Num(v) => number(*v),
                Cell::Opt(v) => v.map(number).unwrap_or_default(),
                Cell::Text(t) => quote(t),
                Cell::Owned(t) => quote(t),
            })
            .collect();
        self.text.push_str(&parts.join(","));
        self.text.push('\n');
    }

    pub fn finish(self) -> String {
        self.text
    }
}

/// A number as a CSV cell: shortest round-trip text, empty when not finite.
pub fn number(v: f64) -> String {
    if v.is_finite() {
        format!("{v}")
    } else {
        String::new()
    }
}

/// RFC 4180 quoting when needed.
pub fn quote(t: &str) -> String {
    if t.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", t.replace('"', "\"\""))
    } else {
        t.to_string()
    }
}

/// The snake_case name serde gives an enum value.
pub fn tag<T: serde::Serialize>(v: &T) -> String {
    serde_json::to_value(v)
        .ok()
        .and_then(|v| v.as_str().map(str::to_string))
        .unwrap_or_default()
}

/// The string-length sweep's layout (Table 5); waves repeat it per wave (Table 7). Every row
/// carries its wave.
pub const LENGTH_ROW_HEADER: [&str; 19] = [
    "wave_height_m",
    "wave_period_s",
    "length_m",
    "length_ft",
    "surface_torque_nm",
    "total_drag_n",
    "critical_displacement_m",
    "window_regime",
    "t1_s",
    "t2_s",
    "t1_exact_s",
    "t2_exact_s",
    "t1_thesis_grid_s",
    "t2_thesis_grid_s",
    "twist_rad",
    "min_rpm_t1",
    "min_rpm_t2",
    "min_rpm_t1_exact",
    "min_rpm_t1_thesis_grid",
];

fn length_row(t: &mut Csv, height: f64, period: f64, s: &LengthRow) {
    use Cell::{Num, Opt, Owned};
    t.row(&[
        Num(height),
        Num(period),
        Num(s.length_m),
        Num(s.length_ft),
        Num(s.surface_torque_nm),
        Num(s.total_drag_n),
        Num(s.critical_displacement_m),
        Owned(tag(&s.window_regime)),
        Opt(s.windows.t1.duration_s),
        Opt(s.windows.t2.duration_s),
        Opt(s.windows_exact.t1.duration_s),
        Opt(s.windows_exact.t2.duration_s),
        Opt(s.windows_thesis_grid.t1.duration_s),
        Opt(s.windows_thesis_grid.t2.duration_s),
        Num(s.twist_rad),
        Opt(s.windows.t1.min_rpm),
        Opt(s.windows.t2.min_rpm),
        Opt(s.windows_exact.t1.min_rpm),
        Opt(s.windows_thesis_grid.t1.min_rpm),
    ]);
}

/// The length sweep for one wave of `height` [m] and `period` [s].
pub fn length_sweep(rows: &[LengthRow], height: f64, period: f64) -> String {
    let mut t = Csv::new(&LENGTH_ROW_HEADER);
    for r in rows {
        length_row(&mut t, height, period, r);
    }
    t.finish()
}

/// Every wave of a wave sweep, in the length sweep's layout.
pub fn wave_sweeps(waves: &[WaveSweep]) -> String {
    let mut t = Csv::new(&LENGTH_ROW_HEADER);
    for w in waves {
        for r in &w.rows {
            length_row(&mut t, w.height_m, w.period_s, r);
        }
    }
    t.finish()
}

/// Every node of the profile (Fig. 9).
pub fn profile(rows: &[ProfileRow]) -> String {
    use Cell::{Num, Text};
    let mut t = Csv::new(&[
        "md_m",
        "tvd_m",
        "inclination_deg",
        "azimuth_deg",
        "section",
        "tension_hoist_n",
        "tension_lower_n",
        "tension_static_n",
        "normal_force_n_per_m",
        "normal_force_static_n_per_m",
        "torque_nm",
        "torque_rotating_nm",
        "twist_rad",
    ]);
    for p in rows {
        t.row(&[
            Num(p.md_m),
            Num(p.tvd_m),
            Num(p.inclination_deg),
            Num(p.azimuth_deg),
            Text(&p.section),
            Num(p.tension_hoist_n),
            Num(p.tension_lower_n),
            Num(p.tension_static_n),
            Num(p.normal_force_n_per_m),
            Num(p.normal_force_static_n_per_m),
            Num(p.torque_nm),
            Num(p.torque_rotating_nm),
            Num(p.twist_rad),
        ]);
    }
    t.finish()
}

/// Table 2's key points.
pub fn key_points(points: &[KeyPoint]) -> String {
    use Cell::{Num, Opt, Owned};
    let mut t = Csv::new(&[
        "point",
        "md_m",
        "tension_n",
        "torque_nm",
        "normal_above_n_per_m",
        "normal_below_n_per_m",
    ]);
    for p in points {
        t.row(&[
            Owned(super::text::point_label(&p.label)),
            Num(p.md_m),
            Num(p.tension_n),
            Num(p.torque_nm),
            Opt(p.normal_above_n_per_m),
            Opt(p.normal_below_n_per_m),
        ]);
    }
    t.finish()
}

/// The simulator's time series.
pub fn time_series(s: &TimeSeries) -> String {
    use Cell::Num;
    let mut t = Csv::new(&[
        "time_s",
        "heave_m",
        "top_rotation_rev",
        "top_rpm",
        "bha_position_m",
        "bha_velocity_m_s",
        "bit_rpm",
        "surface_torque_nm",
        "top_force_n",
    ]);
    for i in 0..s.time_s.len() {
        t.row(&[
            Num(s.time_s[i]),
            Num(s.heave_m[i]),
            Num(s.top_rotation_rev[i]),
            Num(s.top_rpm[i]),
            Num(s.bha_position_m[i]),
            Num(s.bha_velocity_m_s[i]),
            Num(s.bit_rpm[i]),
            Num(s.surface_torque_nm[i]),
            Num(s.top_force_n[i]),
        ]);
    }
    t.finish()
}

/// The torsional frequency response (`rpm`, then one column per damping case) or, when
/// there is none, the amplitude along the string (`x_m`, one column per case).
pub fn vibration(r: &VibrationResult) -> String {
    let mut out = String::new();
    if let Some(curves) = &r.response {
        let mut header = vec!["rpm".to_string()];
        header.extend(curves.iter().map(|c| c.case.clone()));
        let h: Vec<&str> = header.iter().map(String::as_str).collect();
        let mut t = Csv::new(&h);
        if let Some(first) = curves.first() {
            for (k, rpm) in first.rpm.iter().enumerate() {
                let mut cells = vec![Cell::Num(*rpm)];
                cells.extend(curves.iter().map(|c| Cell::Num(c.max_amplitude[k])));
                t.row(&cells);
            }
        }
        out = t.finish();
    } else if let Some(curves) = &r.shape {
        let mut header = vec!["x_m".to_string()];
        header.extend(curves.iter().map(|c| c.case.clone()));
        let h: Vec<&str> = header.iter().map(String::as_str).collect();
        let mut t = Csv::new(&h);
        if let Some(first) = curves.first() {
            for (k, x) in first.x_m.iter().enumerate() {
                let mut cells = vec![Cell::Num(*x)];
                cells.extend(curves.iter().map(|c| Cell::Num(c.amplitude[k])));
                t.row(&cells);
            }
        }
        out = t.finish();
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_are_quoted_and_undefined_values_are_empty() {
        let mut t = Csv::new(&["a", "b"]);
        t.row(&[Cell::Text("x, \"y\""), Cell::Opt(None)]);
        t.row(&[Cell::Num(f64::NAN), Cell::Num(0.1)]);
        assert_eq!(t.finish(), "a,b\n\"x, \"\"y\"\"\",\n,0.1\n");
    }
}
