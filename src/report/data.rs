//! `study.json` and `tables/*.csv`: the same numbers the report shows, SI units, full
//! precision (an empty CSV cell is an unbounded value, JSON `null`).

use crate::study::StudyResult;

/// `study.json`: the [`StudyResult`] itself, pretty-printed.
pub fn json(result: &StudyResult) -> Result<String, String> {
    serde_json::to_string_pretty(result)
        .map(|s| s + "\n")
        .map_err(|e| format!("study.json: {e}"))
}

/// A CSV table under construction.
pub struct Csv {
    text: String,
}

/// One CSV cell.
pub enum Cell<'a> {
    Num(f64),
    Opt(Option<f64>),
    Text(&'a str),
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
            })
            .collect();
        self.text.push_str(&parts.join(","));
        self.text.push('\n');
    }

    pub fn finish(self) -> String {
        self.text
    }
}

fn number(v: f64) -> String {
    if v.is_finite() {
        format!("{v}")
    } else {
        String::new()
    }
}

/// RFC 4180 quoting when needed.
fn quote(t: &str) -> String {
    if t.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", t.replace('"', "\"\""))
    } else {
        t.to_string()
    }
}

/// Every table: (file name under `tables/`, CSV text).
pub fn tables(r: &StudyResult) -> Vec<(String, String)> {
    use Cell::{Num, Opt, Text};
    let mut out = Vec::new();

    let mut t = Csv::new(&["label", "value", "unit", "key"]);
    for k in &r.summary.key_numbers {
        t.row(&[Text(&k.label), Opt(k.value), Text(&k.unit), Text(&k.key)]);
    }
    out.push(("key_numbers.csv".to_string(), t.finish()));

    let mut t = Csv::new(&[
        "label",
        "md_m",
        "tension_n",
        "torque_nm",
        "normal_above_n_per_m",
        "normal_below_n_per_m",
    ]);
    for p in &r.mechanics.key_points {
        t.row(&[
            Text(&p.label),
            Num(p.md_m),
            Num(p.tension_n),
            Num(p.torque_nm),
            Opt(p.normal_above_n_per_m),
            Opt(p.normal_below_n_per_m),
        ]);
    }
    out.push(("table2_key_points.csv".to_string(), t.finish()));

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
    for p in &r.profile.rows {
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
    out.push(("profile.csv".to_string(), t.finish()));

    let header = [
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
    let sweep_row = |t: &mut Csv, h: f64, p: f64, s: &crate::mechanics::LengthRow| {
        let regime = serde_json::to_value(s.window_regime)
            .ok()
            .and_then(|v| v.as_str().map(str::to_string))
            .unwrap_or_default();
        t.row(&[
            Num(h),
            Num(p),
            Num(s.length_m),
            Num(s.length_ft),
            Num(s.surface_torque_nm),
            Num(s.total_drag_n),
            Num(s.critical_displacement_m),
            Text(&regime),
            Opt(s.t1_s),
            Opt(s.t2_s),
            Opt(s.t1_exact_s),
            Opt(s.t2_exact_s),
            Opt(s.t1_thesis_grid_s),
            Opt(s.t2_thesis_grid_s),
            Num(s.twist_rad),
            Opt(s.min_rpm_t1),
            Opt(s.min_rpm_t2),
            Opt(s.min_rpm_t1_exact),
            Opt(s.min_rpm_t1_thesis_grid),
        ]);
    };
    let mut t = Csv::new(&header);
    for s in &r.length_sweep {
        sweep_row(
            &mut t,
            r.mechanics.heave_height_m,
            r.mechanics.heave_period_s,
            s,
        );
    }
    out.push(("length_sweep.csv".to_string(), t.finish()));
    let mut t = Csv::new(&header);
    for w in &r.wave_sweeps {
        for s in &w.rows {
            sweep_row(&mut t, w.height_m, w.period_s, s);
        }
    }
    out.push(("wave_sweeps.csv".to_string(), t.finish()));

    let mut t = Csv::new(&["time_s", "displacement_m"]);
    for s in &r.heave.samples {
        t.row(&[Num(s.time_s), Num(s.displacement_m)]);
    }
    out.push(("heave.csv".to_string(), t.finish()));

    let mut t = Csv::new(&[
        "window",
        "start_s",
        "end_s",
        "duration_s",
        "start_m",
        "end_m",
    ]);
    for w in &r.heave.windows {
        t.row(&[
            Text(&w.label),
            Num(w.start_s),
            Num(w.end_s),
            Num(w.end_s - w.start_s),
            Num(w.start_m),
            Num(w.end_m),
        ]);
    }
    out.push(("heave_windows.csv".to_string(), t.finish()));

    let mut t = Csv::new(&["rpm", "reduction"]);
    for p in &r.mechanics.drag_reduction_curve {
        t.row(&[Num(p.rpm), Num(p.reduction)]);
    }
    out.push(("drag_reduction.csv".to_string(), t.finish()));

    let mut t = Csv::new(&[
        "source",
        "quantity",
        "unit",
        "thesis",
        "ours",
        "exact_windows",
        "tolerance",
        "difference",
        "difference_percent",
        "agrees",
    ]);
    for v in &r.validation.rows {
        t.row(&[
            Text(&v.source),
            Text(&v.quantity),
            Text(&v.unit),
            Opt(v.thesis),
            Opt(v.ours),
            Opt(v.exact),
            Num(v.tolerance),
            Opt(v.difference),
            Opt(v.difference_percent),
            Text(if v.agrees { "yes" } else { "no" }),
        ]);
    }
    out.push(("validation.csv".to_string(), t.finish()));
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_quotes_only_when_needed() {
        let mut t = Csv::new(&["a", "b"]);
        t.row(&[Cell::Text("x, \"y\""), Cell::Opt(None)]);
        t.row(&[Cell::Num(1.5), Cell::Num(f64::NAN)]);
        assert_eq!(t.finish(), "a,b\n\"x, \"\"y\"\"\",\n1.5,\n");
    }
}
