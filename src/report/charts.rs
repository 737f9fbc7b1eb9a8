//! Charts as inline SVG, drawn with plotters' SVG backend (no system fonts: text is left to
//! the viewer as `sans-serif`). Every chart reads only the [`StudyResult`]; the table beside
//! it in the report shows the same numbers.

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use serde::Serialize;

use crate::mechanics::LengthRow;
use crate::study::StudyResult;

/// One palette for every chart (colour-blind-safe, Okabe–Ito).
const PALETTE: [RGBColor; 7] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(90, 90, 90),
];
const GREY: RGBColor = RGBColor(120, 120, 120);

/// Width and height of every chart [px]: readable at A4 width.
pub const SIZE: (u32, u32) = (720, 380);

/// A rendered chart: the SVG and what it shows.
#[derive(Clone, Debug, Serialize)]
pub struct Chart {
    pub id: String,
    pub title: String,
    /// one line: what the chart shows and which thesis figure it corresponds to
    pub caption: String,
    pub svg: String,
}

/// The charts with their text set in `family` instead of the viewer's `sans-serif` (the PDF
/// uses a face its typesetter embeds; the HTML keeps `sans-serif`).
pub fn with_font_family(charts: &[Chart], family: &str) -> Vec<Chart> {
    let attribute = format!("font-family=\"{family}\"");
    charts
        .iter()
        .map(|c| Chart {
            svg: c.svg.replace("font-family=\"sans-serif\"", &attribute),
            ..c.clone()
        })
        .collect()
}

/// A curve of an XY chart.
#[derive(Clone, Debug)]
pub struct Line {
    pub name: String,
    pub points: Vec<(f64, f64)>,
    pub color: usize,
    pub dashed: bool,
    pub markers: bool,
    pub width: u32,
}

impl Line {
    pub fn new(name: impl Into<String>, points: Vec<(f64, f64)>, color: usize) -> Self {
        Line {
            name: name.into(),
            points,
            color,
            dashed: false,
            markers: false,
            width: 2,
        }
    }
    pub fn dashed(mut self) -> Self {
        self.dashed = true;
        self
    }
    pub fn markers(mut self) -> Self {
        self.markers = true;
        self
    }
    pub fn width(mut self, w: u32) -> Self {
        self.width = w;
        self
    }
}

/// An XY line chart with optional reference lines.
#[derive(Clone, Debug, Default)]
pub struct Plot {
    pub x_label: String,
    pub y_label: String,
    pub lines: Vec<Line>,
    /// vertical reference lines (x, label)
    pub vlines: Vec<(f64, String)>,
    /// horizontal reference lines (y, label)
    pub hlines: Vec<(f64, String)>,
    pub y_from_zero: bool,
    /// clip the y axis (and the curves) at this value
    pub y_max: Option<f64>,
}

fn finite_range(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    values
        .filter(|v| v.is_finite())
        .fold(None, |acc, v| match acc {
            None => Some((v, v)),
            Some((lo, hi)) => Some((lo.min(v), hi.max(v))),
        })
}

fn padded(lo: f64, hi: f64, pad: f64) -> (f64, f64) {
    if hi - lo <= f64::EPSILON * hi.abs().max(1.0) {
        let d = if lo == 0.0 { 1.0 } else { lo.abs() * 0.1 };
        return (lo - d, hi + d);
    }
    let d = (hi - lo) * pad;
    (lo - d, hi + d)
}

/// Tick labels without float noise ("1500", "0.25").
fn tick(v: f64) -> String {
    let a = v.abs();
    let s = if a >= 100.0 || a == 0.0 {
        format!("{v:.0}")
    } else if a >= 10.0 {
        format!("{v:.1}")
    } else if a >= 1.0 {
        format!("{v:.2}")
    } else {
        format!("{v:.3}")
    };
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

impl Plot {
    /// Draw to an SVG string, the legend at the upper right.
    pub fn svg(&self) -> Result<String, String> {
        self.svg_at(SeriesLabelPosition::UpperRight)
    }

    /// Draw to an SVG string with the legend at `legend`.
    pub fn svg_at(&self, legend: SeriesLabelPosition) -> Result<String, String> {
        let xs = finite_range(
            self.lines
                .iter()
                .flat_map(|l| l.points.iter().map(|p| p.0))
                .chain(self.vlines.iter().map(|v| v.0)),
        );
        let ys = finite_range(
            self.lines
                .iter()
                .flat_map(|l| l.points.iter().map(|p| p.1))
                .chain(self.hlines.iter().map(|h| h.0)),
        );
        let ((x0, x1), (y0, y1)) = match (xs, ys) {
            (Some(x), Some(y)) => (x, y),
            _ => ((0.0, 1.0), (0.0, 1.0)),
        };
        let (y0, y1) = match self.y_max {
            Some(cap) => (y0.min(cap), y1.min(cap)),
            None => (y0, y1),
        };
        let (x0, x1) = padded(x0, x1, 0.02);
        let (mut y0, y1) = padded(if self.y_from_zero { y0.min(0.0) } else { y0 }, y1, 0.06);
        if self.y_from_zero && y0 < 0.0 && ys.is_some_and(|(lo, _)| lo >= 0.0) {
            y0 = 0.0;
        }
        let mut out = String::new();
        {
            let root = SVGBackend::with_string(&mut out, SIZE).into_drawing_area();
            root.fill(&WHITE).map_err(|e| e.to_string())?;
            let mut chart = ChartBuilder::on(&root)
                .margin(12)
                .x_label_area_size(42)
                .y_label_area_size(64)
                .build_cartesian_2d(x0..x1, y0..y1)
                .map_err(|e| e.to_string())?;
            let fx = |v: &f64| tick(*v);
            let fy = |v: &f64| tick(*v);
            chart
                .configure_mesh()
                .x_desc(self.x_label.as_str())
                .y_desc(self.y_label.as_str())
                .x_label_formatter(&fx)
                .y_label_formatter(&fy)
                .label_style(("sans-serif", 13))
                .axis_desc_style(("sans-serif", 14))
                .light_line_style(RGBColor(238, 238, 238))
                .bold_line_style(RGBColor(215, 215, 215))
                .draw()
                .map_err(|e| e.to_string())?;
            for (x, label) in &self.vlines {
                let style = GREY.stroke_width(1);
                chart
                    .draw_series(DashedLineSeries::new(vec![(*x, y0), (*x, y1)], 4, 4, style))
                    .map_err(|e| e.to_string())?;
                // label inside the plot, on the side of the line with more room
                let right_half = (*x - x0) > 0.75 * (x1 - x0);
                let anchor = if right_half { HPos::Right } else { HPos::Left };
                let style = ("sans-serif", 12)
                    .into_font()
                    .color(&GREY)
                    .pos(Pos::new(anchor, VPos::Top));
                chart
                    .draw_series(std::iter::once(Text::new(
                        format!(" {label} "),
                        (*x, y1),
                        style,
                    )))
                    .map_err(|e| e.to_string())?;
            }
            for (y, label) in &self.hlines {
                let style = GREY.stroke_width(1);
                chart
                    .draw_series(DashedLineSeries::new(vec![(x0, *y), (x1, *y)], 6, 4, style))
                    .map_err(|e| e.to_string())?;
                chart
                    .draw_series(std::iter::once(Text::new(
                        label.clone(),
                        (x0, *y),
                        ("sans-serif", 12).into_font().color(&GREY),
                    )))
                    .map_err(|e| e.to_string())?;
            }
            for line in &self.lines {
                let color = PALETTE[line.color % PALETTE.len()];
                let style = color.stroke_width(line.width);
                let pts: Vec<(f64, f64)> = line
                    .points
                    .iter()
                    .copied()
                    .filter(|p| p.0.is_finite() && p.1.is_finite())
                    .map(|p| (p.0, self.y_max.map_or(p.1, |cap| p.1.min(cap))))
                    .collect();
                if line.width == 0 {
                    // points only
                    let anno = chart
                        .draw_series(pts.iter().map(|&p| Circle::new(p, 4, color.filled())))
                        .map_err(|e| e.to_string())?;
                    if !line.name.is_empty() {
                        anno.label(line.name.clone())
                            .legend(move |(x, y)| Circle::new((x + 10, y), 4, color.filled()));
                    }
                    continue;
                }
                let anno = if line.dashed {
                    chart
                        .draw_series(DashedLineSeries::new(pts.clone(), 7, 5, style))
                        .map_err(|e| e.to_string())?
                } else {
                    chart
                        .draw_series(LineSeries::new(pts.clone(), style))
                        .map_err(|e| e.to_string())?
                };
                if !line.name.is_empty() {
                    let dashed = line.dashed;
                    anno.label(line.name.clone()).legend(move |(x, y)| {
                        let end = if dashed { x + 8 } else { x + 20 };
                        PathElement::new(vec![(x, y), (end, y)], color.stroke_width(2))
                    });
                }
                if line.markers {
                    chart
                        .draw_series(pts.iter().map(|&p| Circle::new(p, 3, color.filled())))
                        .map_err(|e| e.to_string())?;
                }
            }
            if self.lines.iter().any(|l| !l.name.is_empty()) {
                chart
                    .configure_series_labels()
                    .position(legend)
                    .background_style(WHITE.mix(0.85))
                    .border_style(RGBColor(200, 200, 200))
                    .label_font(("sans-serif", 13))
                    .draw()
                    .map_err(|e| e.to_string())?;
            }
            root.present().map_err(|e| e.to_string())?;
        }
        Ok(out)
    }
}

/// A horizontal bar chart: one row per category (top to bottom in the given order), each
/// bar a set of segments [from, to] in the palette, with optional tick marks per row.
#[derive(Clone, Debug, Default)]
pub struct Bars {
    pub x_label: String,
    pub categories: Vec<String>,
    /// (row, from, to, colour index)
    pub segments: Vec<(usize, f64, f64, usize)>,
    /// legend entries (name, colour index); one per colour used
    pub legend: Vec<(String, usize)>,
    /// a black tick across a row at x: (row, x)
    pub marks: Vec<(usize, f64)>,
    /// legend entry of the marks
    pub mark_label: String,
    pub x_range: (f64, f64),
}

impl Bars {
    /// Draw to an SVG string.
    pub fn svg(&self) -> Result<String, String> {
        use plotters::coord::ranged1d::SegmentValue;
        let n = self.categories.len().max(1);
        let longest = self
            .categories
            .iter()
            .map(|c| c.chars().count())
            .max()
            .unwrap_or(4);
        let label_width = (longest as u32 * 7 + 16).clamp(60, 260);
        // rows of at least 26 px, the chart at least 220 px high; empty rows on top hold the
        // legend, so it never hides a bar
        let row_px = (26.0_f64).max(200.0 / n as f64);
        let entries = self.legend.len() + usize::from(!self.mark_label.is_empty());
        let extra = if entries > 0 {
            ((entries as f64 * 19.0 + 14.0) / row_px).ceil() as usize
        } else {
            0
        };
        let slots = n + extra;
        let height = (66.0 + row_px * slots as f64).round() as u32;
        let (x0, x1) = self.x_range;
        let mut out = String::new();
        {
            let root = SVGBackend::with_string(&mut out, (SIZE.0, height)).into_drawing_area();
            root.fill(&WHITE).map_err(|e| e.to_string())?;
            let mut chart = ChartBuilder::on(&root)
                .margin(12)
                .x_label_area_size(42)
                .y_label_area_size(label_width)
                .build_cartesian_2d(x0..x1, (0..slots - 1).into_segmented())
                .map_err(|e| e.to_string())?;
            let names = self.categories.clone();
            let fy = move |v: &SegmentValue<usize>| match v {
                SegmentValue::CenterOf(i) if *i < n => {
                    names.get(n - 1 - *i).cloned().unwrap_or_default()
                }
                _ => String::new(),
            };
            let fx = |v: &f64| tick(*v);
            chart
                .configure_mesh()
                .disable_y_mesh()
                .y_labels(slots)
                .x_desc(self.x_label.as_str())
                .x_label_formatter(&fx)
                .y_label_formatter(&fy)
                .label_style(("sans-serif", 13))
                .axis_desc_style(("sans-serif", 14))
                .light_line_style(RGBColor(238, 238, 238))
                .bold_line_style(RGBColor(215, 215, 215))
                .draw()
                .map_err(|e| e.to_string())?;
            // row 0 is drawn at the top
            let slot = |row: usize| n - 1 - row.min(n - 1);
            let mut colours: Vec<usize> = self.segments.iter().map(|s| s.3).collect();
            colours.sort_unstable();
            colours.dedup();
            for colour in colours {
                let color = PALETTE[colour % PALETTE.len()];
                let rects: Vec<Rectangle<(f64, SegmentValue<usize>)>> = self
                    .segments
                    .iter()
                    .filter(|s| s.3 == colour && s.1.is_finite() && s.2.is_finite())
                    .map(|&(row, from, to, _)| {
                        let mut r = Rectangle::new(
                            [
                                (from.clamp(x0, x1), SegmentValue::Exact(slot(row))),
                                (to.clamp(x0, x1), SegmentValue::Exact(slot(row) + 1)),
                            ],
                            color.mix(0.85).filled(),
                        );
                        r.set_margin(5, 5, 0, 0);
                        r
                    })
                    .collect();
                let anno = chart.draw_series(rects).map_err(|e| e.to_string())?;
                if let Some((name, _)) = self.legend.iter().find(|l| l.1 == colour) {
                    anno.label(name.clone()).legend(move |(x, y)| {
                        Rectangle::new([(x, y - 5), (x + 14, y + 5)], color.filled())
                    });
                }
            }
            if !self.marks.is_empty() {
                let anno = chart
                    .draw_series(self.marks.iter().map(|&(row, x)| {
                        PathElement::new(
                            vec![
                                (x, SegmentValue::Exact(slot(row))),
                                (x, SegmentValue::Exact(slot(row) + 1)),
                            ],
                            BLACK.stroke_width(3),
                        )
                    }))
                    .map_err(|e| e.to_string())?;
                if !self.mark_label.is_empty() {
                    anno.label(self.mark_label.clone()).legend(|(x, y)| {
                        PathElement::new(
                            vec![(x + 6, y - 7), (x + 6, y + 7)],
                            BLACK.stroke_width(3),
                        )
                    });
                }
            }
            if !self.legend.is_empty() || !self.mark_label.is_empty() {
                chart
                    .configure_series_labels()
                    .position(SeriesLabelPosition::UpperRight)
                    .background_style(WHITE.mix(0.9))
                    .border_style(RGBColor(200, 200, 200))
                    .label_font(("sans-serif", 13))
                    .draw()
                    .map_err(|e| e.to_string())?;
            }
            root.present().map_err(|e| e.to_string())?;
        }
        Ok(out)
    }
}

fn chart(id: &str, title: &str, caption: &str, plot: Plot) -> Result<Chart, String> {
    chart_at(id, title, caption, plot, SeriesLabelPosition::UpperRight)
}

/// [`chart`] with the legend at `legend`, where the upper right would hide the data.
fn chart_at(
    id: &str,
    title: &str,
    caption: &str,
    plot: Plot,
    legend: SeriesLabelPosition,
) -> Result<Chart, String> {
    let svg = plot
        .svg_at(legend)
        .map_err(|e| format!("chart {id}: {e}"))?;
    Ok(Chart {
        id: id.into(),
        title: title.into(),
        caption: caption.into(),
        svg,
    })
}

fn depth_markers(r: &StudyResult) -> Vec<(f64, String)> {
    let m = &r.mechanics;
    let mut v = Vec::new();
    if m.kick_off_md_m > 0.0 && m.kick_off_md_m < m.total_depth_m {
        v.push((m.kick_off_md_m, "KOP".to_string()));
    }
    if m.end_of_build_md_m > m.kick_off_md_m && m.end_of_build_md_m < m.total_depth_m {
        v.push((m.end_of_build_md_m, "EOB".to_string()));
    }
    if m.top_of_bha_md_m > 0.0 && m.top_of_bha_md_m < m.total_depth_m {
        v.push((m.top_of_bha_md_m, "Top of BHA".to_string()));
    }
    v
}

fn ft_series(rows: &[LengthRow], f: impl Fn(&LengthRow) -> Option<f64>) -> Vec<(f64, f64)> {
    rows.iter()
        .filter_map(|r| f(r).map(|v| (r.length_ft, v)))
        .collect()
}

/// Every chart of sections 3, 4 and 8, in report order.
pub fn all(r: &StudyResult) -> Result<Vec<Chart>, String> {
    let p = &r.profile.rows;
    let md = |f: &dyn Fn(&crate::mechanics::ProfileRow) -> f64| -> Vec<(f64, f64)> {
        p.iter().map(|row| (row.md_m, f(row))).collect()
    };
    let markers = depth_markers(r);
    let mut charts = Vec::new();

    charts.push(chart(
        "tension",
        "Axial tension along the string",
        "Tension vs measured depth for hoisting, lowering and static string (Fig. 9/19); negative is compression.",
        Plot {
            x_label: "Measured depth [m]".into(),
            y_label: "Tension [kN]".into(),
            lines: vec![
                Line::new("hoisting", md(&|row| row.tension_hoist_n / 1e3), 0),
                Line::new("static", md(&|row| row.tension_static_n / 1e3), 2),
                Line::new("lowering", md(&|row| row.tension_lower_n / 1e3), 1).dashed(),
            ],
            vlines: markers.clone(),
            hlines: vec![],
            y_from_zero: true,
            y_max: None,
        },
    )?);
    charts.push(chart(
        "normal",
        "Normal force per length",
        "Signed wall contact force per metre, hoisting and static (Fig. 9/19); negative is the high side.",
        Plot {
            x_label: "Measured depth [m]".into(),
            y_label: "Normal force [N/m]".into(),
            lines: vec![Line::new("hoisting", md(&|row| row.normal_force_n_per_m), 0), Line::new("static", md(&|row| row.normal_force_static_n_per_m), 2).dashed()],
            vlines: markers.clone(),
            hlines: vec![],
            y_from_zero: false,
            y_max: None,
        },
    )?);
    charts.push(chart(
        "torque",
        "Torque along the string",
        "Friction torque vs measured depth: thesis basis (hoisting normal forces) and off-bottom rotation (Fig. 9/19).",
        Plot {
            x_label: "Measured depth [m]".into(),
            y_label: "Torque [kN·m]".into(),
            lines: vec![
                Line::new("thesis basis (hoisting N)", md(&|row| row.torque_nm / 1e3), 0),
                Line::new("off-bottom rotation (static N)", md(&|row| row.torque_rotating_nm / 1e3), 2).dashed(),
            ],
            vlines: markers,
            hlines: vec![],
            y_from_zero: true,
            y_max: None,
        },
    )?);

    // Heave with the windows drawn on it.
    let h = &r.heave;
    let mut lines = vec![Line::new(
        "rig heave Y(t)",
        h.samples
            .iter()
            .map(|s| (s.time_s, s.displacement_m))
            .collect(),
        6,
    )
    .width(1)];
    for (k, w) in h.windows.iter().enumerate() {
        let mut pts: Vec<(f64, f64)> = h
            .samples
            .iter()
            .filter(|s| s.time_s > w.start_s && s.time_s < w.end_s)
            .map(|s| (s.time_s, s.displacement_m))
            .collect();
        pts.insert(0, (w.start_s, w.start_m));
        pts.push((w.end_s, w.end_m));
        lines.push(
            Line::new(
                format!("{} = {:.2} s", w.label, w.end_s - w.start_s),
                pts,
                k,
            )
            .width(4),
        );
        lines.push(
            Line::new("", vec![(w.start_s, w.start_m), (w.end_s, w.end_m)], k)
                .markers()
                .width(1)
                .dashed(),
        );
    }
    charts.push(chart(
        "heave",
        "Heave and the critical windows",
        "Rig heave over two periods with T1 (across mean sea level) and T2 (over the crest) where the BHA stays stuck (Figs. 11, 12, 16).",
        Plot {
            x_label: "Time [s]".into(),
            y_label: "Heave [m]".into(),
            lines,
            vlines: vec![],
            hlines: vec![(h.amplitude_m, "A".into()), (-h.amplitude_m, "-A".into()), (h.amplitude_m - h.critical_displacement_m, "A - x_crit".into())],
            y_from_zero: false,
            y_max: None,
        },
    )?);

    let s = &r.length_sweep;
    let amp = r.mechanics.heave_height_m / 2.0;
    charts.push(chart(
        "xcrit_length",
        "Critical displacement vs string length",
        "x_crit vs string length against the heave amplitude and height (Fig. 18, Table 5).",
        Plot {
            x_label: "String length [ft]".into(),
            y_label: "x_crit [m]".into(),
            lines: vec![Line::new(
                "x_crit",
                ft_series(s, |r| Some(r.critical_displacement_m)),
                0,
            )
            .markers()],
            vlines: vec![],
            hlines: vec![(amp, "amplitude A".into()), (2.0 * amp, "height 2A".into())],
            y_from_zero: true,
            y_max: None,
        },
    )?);
    charts.push(chart(
        "windows_length",
        "Critical windows vs string length",
        "T1 and T2 vs string length, exact (solid) and with the thesis's grid search (dashed); missing points are unbounded windows (Fig. 18, Table 5).",
        Plot {
            x_label: "String length [ft]".into(),
            y_label: "Window [s]".into(),
            lines: vec![
                Line::new("T1 exact", ft_series(s, |r| r.t1_exact_s), 0).markers(),
                Line::new("T2 exact", ft_series(s, |r| r.t2_exact_s), 1).markers(),
                Line::new("T1 thesis grid", ft_series(s, |r| r.t1_thesis_grid_s), 0).dashed(),
                Line::new("T2 thesis grid", ft_series(s, |r| r.t2_thesis_grid_s), 1).dashed(),
            ],
            vlines: vec![],
            hlines: vec![],
            y_from_zero: true,
            y_max: None,
        },
    )?);
    charts.push(chart(
        "rpm_length",
        "Minimum top-drive speed vs string length",
        "Minimum RPM to restore the twist within T1 and T2 (eq. 5.30), and T1 with the thesis's grid (Fig. 20).",
        Plot {
            x_label: "String length [ft]".into(),
            y_label: "Minimum speed [rpm]".into(),
            lines: vec![
                Line::new("RPM1 (T1)", ft_series(s, |r| r.min_rpm_t1), 0).markers(),
                Line::new("RPM2 (T2)", ft_series(s, |r| r.min_rpm_t2), 1).markers(),
                Line::new("RPM1 thesis grid", ft_series(s, |r| r.min_rpm_t1_thesis_grid), 0).dashed(),
            ],
            vlines: vec![],
            hlines: vec![],
            y_from_zero: true,
            y_max: None,
        },
    )?);
    charts.push(chart(
        "twist_length",
        "Twist vs string length",
        "Surface-to-bit twist at the surface torque, eq. 5.28 summed per step with each section's J (Fig. 20, appendix K).",
        Plot {
            x_label: "String length [ft]".into(),
            y_label: "Twist [rad]".into(),
            lines: vec![Line::new("twist", ft_series(s, |r| Some(r.twist_rad)), 2).markers()],
            vlines: vec![],
            hlines: vec![],
            y_from_zero: true,
            y_max: None,
        },
    )?);
    let wave_name =
        |w: &crate::mechanics::WaveSweep| format!("{:.1} m / {:.0} s", w.height_m, w.period_s);
    charts.push(chart(
        "rpm_waves",
        "Minimum speed for several waves",
        "RPM1 vs string length for each wave of the sweep; a curve ends where x_crit reaches twice the amplitude (Figs. 21, 22).",
        Plot {
            x_label: "String length [ft]".into(),
            y_label: "RPM1 [rpm]".into(),
            lines: r.wave_sweeps.iter().enumerate().map(|(k, w)| Line::new(wave_name(w), ft_series(&w.rows, |r| r.min_rpm_t1), k).markers()).collect(),
            vlines: vec![],
            hlines: vec![],
            y_from_zero: true,
            y_max: None,
        },
    )?);
    charts.push(chart(
        "t1_waves",
        "T1 for several waves",
        "The fastest window T1 vs string length for each wave of the sweep (Table 7, Fig. 21).",
        Plot {
            x_label: "String length [ft]".into(),
            y_label: "T1 [s]".into(),
            lines: r
                .wave_sweeps
                .iter()
                .enumerate()
                .map(|(k, w)| Line::new(wave_name(w), ft_series(&w.rows, |r| r.t1_s), k).markers())
                .collect(),
            vlines: vec![],
            hlines: vec![],
            y_from_zero: true,
            y_max: None,
        },
    )?);
    charts.push(chart(
        "drag_reduction",
        "Axial drag removed by rotation",
        "Share of the axial drag rotated out at peak heave velocity vs top-drive speed (section 2.6.2, Fig. 5).",
        Plot {
            x_label: "Top-drive speed [rpm]".into(),
            y_label: "Axial drag reduction [%]".into(),
            lines: vec![Line::new("reduction", r.mechanics.drag_reduction_curve.iter().map(|p| (p.rpm, p.reduction * 100.0)).collect(), 0)],
            vlines: vec![(100.0, "100 rpm".into())],
            hlines: vec![],
            y_from_zero: true,
            y_max: None,
        },
    )?);

    if let Some(v) = &r.vibration {
        charts.push(vibration_response(v, r.mechanics.min_rpm_t1)?);
        if let Some(c) = vibration_shape(v, r.mechanics.top_of_bha_md_m, r.mechanics.total_depth_m)?
        {
            charts.push(c);
        }
    }
    if let Some(rows) = r.vibration_vs_length.as_ref().and_then(|v| v.as_array()) {
        charts.push(modes_vs_length(rows, &r.length_sweep)?);
    }
    if let Some(sizing) = r.concepts.as_ref().map(|c| &c["pdm_tool"]["sizing"]) {
        if let Some(c) = pdm_operating_point(sizing)? {
            charts.push(c);
        }
    }
    if let Some(m) = &r.pdm_motor {
        charts.extend(motor_curves(m)?);
    }
    if let Some(sw) = r.dynamic.as_ref().and_then(|d| d.sweep.as_ref()) {
        charts.extend(rpm_sweep(sw, r.mechanics.peak_heave_velocity_m_s)?);
    }
    if let Some(sc) = &r.scoring {
        if let Some(c) = weight_stability(sc)? {
            charts.push(c);
        }
        if let Some(c) = rank_probabilities(sc)? {
            charts.push(c);
        }
    }
    if let Some(t) = &r.table9 {
        charts.push(table9(t)?);
    }

    // Validation: Table 5 x_crit, thesis points beside ours.
    let v = &r.validation.rows;
    let table5 =
        |f: &dyn Fn(&crate::study::validation::ValidationRow) -> Option<f64>| -> Vec<(f64, f64)> {
            v.iter()
                .filter(|row| row.source == "Table 5" && row.quantity.ends_with("x_crit"))
                .filter_map(|row| {
                    let ft: f64 = row.quantity.split(' ').next()?.parse().ok()?;
                    f(row).map(|y| (ft, y))
                })
                .collect()
        };
    charts.push(chart(
        "validation_xcrit",
        "Table 5 reproduced",
        "x_crit vs string length: the thesis's Table 5 (points) and this model (line), embedded base case.",
        Plot {
            x_label: "String length [ft]".into(),
            y_label: "x_crit [m]".into(),
            lines: vec![Line::new("this model", table5(&|row| row.ours), 0), Line::new("thesis Table 5", table5(&|row| row.thesis), 1).markers().width(0)],
            vlines: vec![],
            hlines: vec![],
            y_from_zero: true,
            y_max: None,
        },
    )?);
    Ok(charts)
}

fn bars_chart(id: &str, title: &str, caption: &str, bars: Bars) -> Result<Chart, String> {
    let svg = bars.svg().map_err(|e| format!("chart {id}: {e}"))?;
    Ok(Chart {
        id: id.into(),
        title: title.into(),
        caption: caption.into(),
        svg,
    })
}

/// The report's RPM sweep (`dynamic.sweep`): slips per heave cycle and the largest BHA
/// speed vs top-drive speed for each rotation pattern, eq. 5.30's speeds as vertical lines.
/// `peak_heave` is the rig's peak heave speed Aω [m/s] from the mechanics result.
fn rpm_sweep(sw: &crate::study::RpmSweep, peak_heave: f64) -> Result<Vec<Chart>, String> {
    let mut vlines = Vec::new();
    if let Some(q) = sw.quasi_static_min_rpm_t1 {
        vlines.push((q, format!("eq. 5.30, T1: {q:.0} rpm")));
    }
    if let Some(q) = sw.quasi_static_min_rpm_t2 {
        vlines.push((q, format!("eq. 5.30, T2: {q:.0} rpm")));
    }
    let t2 = if sw.quasi_static_min_rpm_t2.is_none() {
        " Eq. 5.30 sets no T2 requirement (unbounded window), so only T1 is drawn."
    } else {
        ""
    };
    // one line per rotation pattern (the first solid, the others dashed) of `value` vs rpm
    let lines = |value: fn(&crate::study::sweep::SweepRow) -> f64| -> Vec<Line> {
        sw.patterns
            .iter()
            .enumerate()
            .map(|(k, p)| {
                let line = Line::new(
                    format!("{} ({})", p.pattern, p.concepts.join(", ")),
                    p.points.iter().map(|r| (r.rpm, value(r))).collect(),
                    k,
                )
                .markers();
                if k > 0 {
                    line.dashed()
                } else {
                    line
                }
            })
            .collect()
    };
    let resolution = format!(
        "{} elements of {:.0} m, time step {:.1} ms, {:.0} s per case ({:.2} heave cycles counted), every {:.0} rpm to {:.0} rpm plus the eq. 5.30 speeds, the no-slip threshold bisected to {:.0} rpm; {} runs.",
        sw.elements,
        sw.element_length_m,
        sw.time_step_s * 1e3,
        sw.duration_s,
        sw.heave_cycles,
        sw.rpm_step,
        sw.max_rpm,
        sw.resolution_rpm,
        sw.runs
    );
    let slips = Plot {
        x_label: "Top-drive speed [rpm]".into(),
        y_label: "Axial slips per heave cycle [-]".into(),
        lines: lines(|r| r.slips_per_cycle),
        vlines: vlines.clone(),
        hlines: vec![(
            sw.quasi_static_slips_per_cycle,
            format!(
                " quasi-static, no rotation: {:.0}",
                sw.quasi_static_slips_per_cycle
            ),
        )],
        y_from_zero: true,
        y_max: None,
    };
    let velocity = Plot {
        x_label: "Top-drive speed [rpm]".into(),
        y_label: "Largest BHA axial speed [m/s]".into(),
        lines: lines(|r| r.max_bha_axial_velocity_m_s),
        vlines,
        hlines: vec![(peak_heave, format!(" peak heave speed {peak_heave:.3} m/s"))],
        y_from_zero: true,
        y_max: None,
    };
    Ok(vec![
        chart_at(
            "rpm_sweep_slips",
            "Simulated axial slips vs top-drive speed",
            &format!("Axial slips of the BHA per heave cycle from the time-domain simulator for each concept's rotation pattern, against the quasi-static minimum speed of eq. 5.30 (vertical).{t2} Sweep: {resolution}"),
            slips,
            SeriesLabelPosition::MiddleRight,
        )?,
        chart_at(
            "rpm_sweep_velocity",
            "Largest BHA axial speed vs top-drive speed",
            &format!("Largest axial speed of the BHA after the start-up, per rotation pattern, with eq. 5.30's minimum speed (vertical) and the rig's peak heave speed (horizontal).{t2} Same runs as the slips chart."),
            velocity,
            SeriesLabelPosition::LowerRight,
        )?,
    ])
}

/// The PDM tool's catalogue motor (`pdm_motor`): torque vs differential pressure, and speed
/// vs torque at the chosen flow with the rated power, operating point and requirement marked.
fn motor_curves(m: &crate::study::MotorCurves) -> Result<Vec<Chart>, String> {
    let knm = 1e-3;
    let op = m.operating;
    let req = m.required;
    let torque = Plot {
        x_label: "Differential pressure across one motor [psi]".into(),
        y_label: "Motor torque [kN·m]".into(),
        lines: vec![
            Line::new(
                "torque T = T_op·dp/dp_op",
                m.curve
                    .iter()
                    .map(|p| (p.differential_pressure_psi, p.torque_nm * knm))
                    .collect(),
                0,
            ),
            Line::new(
                format!(
                    "operating point = operational limit ({:.0} psi, {:.2} kN·m)",
                    op.differential_pressure_psi,
                    op.torque_nm * knm
                ),
                vec![(op.differential_pressure_psi, op.torque_nm * knm)],
                2,
            )
            .width(0),
            Line::new(
                format!(
                    "required per motor ({:.0} psi, {:.2} kN·m)",
                    req.differential_pressure_psi,
                    req.torque_nm * knm
                ),
                vec![(req.differential_pressure_psi, req.torque_nm * knm)],
                1,
            )
            .width(0),
        ],
        // the operating point sits on the operational limit; the maximum is the line
        vlines: vec![(
            m.maximum_pressure_psi,
            format!("maximum {:.0} psi", m.maximum_pressure_psi),
        )],
        hlines: vec![(
            m.maximum_torque_nm * knm,
            format!(" maximum torque {:.2} kN·m", m.maximum_torque_nm * knm),
        )],
        y_from_zero: true,
        y_max: None,
    };
    let omega_rpm = 1.0 / crate::units::RAD_PER_S_PER_RPM;
    let top_rpm = 1.3 * req.rpm.max(op.rpm);
    let power_curve: Vec<(f64, f64)> = (1..=40)
        .map(|k| m.maximum_torque_nm * k as f64 / 40.0)
        .map(|t| (t * knm, m.operational_power_kw * 1e3 / t * omega_rpm))
        .filter(|p| p.1 <= top_rpm)
        .collect();
    let speed = Plot {
        x_label: "Motor torque [kN·m]".into(),
        y_label: "Motor speed [rpm]".into(),
        lines: vec![
            Line::new(
                format!("speed at {:.0} gpm", op.flow_gpm),
                m.curve.iter().map(|p| (p.torque_nm * knm, p.rpm)).collect(),
                0,
            ),
            Line::new(
                format!("rated power {:.0} kW (n = P/T)", m.operational_power_kw),
                power_curve,
                6,
            )
            .dashed()
            .width(1),
            Line::new(
                format!("operating point ({:.1} rpm)", op.rpm),
                vec![(op.torque_nm * knm, op.rpm)],
                2,
            )
            .width(0),
            Line::new(
                format!("required per motor ({:.1} rpm)", req.rpm),
                vec![(req.torque_nm * knm, req.rpm)],
                1,
            )
            .width(0),
        ],
        vlines: vec![(
            m.maximum_torque_nm * knm,
            format!("maximum {:.2} kN·m", m.maximum_torque_nm * knm),
        )],
        hlines: vec![],
        y_from_zero: true,
        y_max: Some(top_rpm),
    };
    let stack = format!(
        "{} x {} ({}, gear {:.2}:1)",
        m.motors, m.motor, m.arrangement, m.gear_ratio
    );
    Ok(vec![
        chart_at(
            "pdm_motor_torque",
            "PDM motor: torque vs differential pressure",
            &format!("One motor of the sized stack, {stack}: torque proportional to differential pressure through the catalogue's operational point, with the maximum limits, the operating point the concept model chose (the operational limit) and one motor's share of the string's requirement (section 7.1.1, appendix E)."),
            torque,
            SeriesLabelPosition::LowerRight,
        )?,
        chart_at(
            "pdm_motor_speed",
            "PDM motor: speed vs torque at the chosen flow",
            &format!("One motor of {stack} at {:.0} gpm ({:.2} rev/gal, range {:.0}-{:.0} gpm): speed, the rated power as n = P/T, the operating point and the speed one motor would need (section 7.1.1).", op.flow_gpm, m.speed_per_flow_rev_per_gal, m.flow_min_gpm, m.flow_max_gpm),
            speed,
            SeriesLabelPosition::LowerLeft,
        )?,
    ])
}

/// Weight stability (`scoring.stability`): per criterion the normalised-weight range over
/// which the recommendation stays, the current weight marked.
fn weight_stability(sc: &serde_json::Value) -> Result<Option<Chart>, String> {
    let Some(rows) = sc["stability"].as_array().filter(|r| !r.is_empty()) else {
        return Ok(None);
    };
    let mut bars = Bars {
        x_label: "Normalised criterion weight [-]".into(),
        x_range: (0.0, 1.0),
        mark_label: "current weight".into(),
        ..Bars::default()
    };
    for (i, row) in rows.iter().enumerate() {
        bars.categories
            .push(row["criterion"].as_str().unwrap_or("?").to_string());
        let lo = row["lower_weight"].as_f64().unwrap_or(0.0);
        let hi = row["upper_weight"].as_f64().unwrap_or(1.0);
        bars.segments.push((i, lo, hi, 0));
        if let Some(w) = row["weight"].as_f64() {
            bars.marks.push((i, w));
        }
    }
    let winner = sc["recommendation"].as_str().unwrap_or("the winner");
    bars.legend.push((format!("{winner} stays first"), 0));
    bars_chart(
        "weight_stability",
        "Weight stability",
        &format!("For each criterion, the range of its normalised weight (the others keeping their ratios) over which {winner} stays the recommendation; the black tick is the current weight (section 7.4)."),
        bars,
    )
    .map(Some)
}

/// Monte-Carlo rank probabilities (`scoring.rank_probabilities[concept][rank]`) as stacked bars.
fn rank_probabilities(sc: &serde_json::Value) -> Result<Option<Chart>, String> {
    let (Some(p), Some(concepts)) = (
        sc["rank_probabilities"]
            .as_array()
            .filter(|p| !p.is_empty()),
        sc["concepts"].as_array(),
    ) else {
        return Ok(None);
    };
    let mut bars = Bars {
        x_label: "Share of the Monte-Carlo weight draws [%]".into(),
        x_range: (0.0, 100.0),
        ..Bars::default()
    };
    let ranks = p
        .iter()
        .filter_map(|r| r.as_array())
        .map(|r| r.len())
        .max()
        .unwrap_or(0);
    for (i, (row, name)) in p.iter().zip(concepts).enumerate() {
        bars.categories
            .push(name.as_str().unwrap_or("?").to_string());
        let mut from = 0.0;
        for (k, x) in row.as_array().into_iter().flatten().enumerate() {
            let share = x.as_f64().unwrap_or(0.0) * 100.0;
            bars.segments.push((i, from, from + share, k));
            from += share;
        }
    }
    for k in 0..ranks {
        bars.legend.push((format!("rank {}", k + 1), k));
    }
    let samples = sc["monte_carlo"]["samples"].as_u64().unwrap_or(0);
    bars_chart(
        "rank_probabilities",
        "Rank probabilities",
        &format!("Share of {samples} Monte-Carlo weight draws in which each concept ranks 1st, 2nd, 3rd (stacked; the same numbers as the table)."),
        bars,
    )
    .map(Some)
}

/// Thesis Table 9 beside this model and eq. 6.61, mode by mode.
fn table9(t: &crate::study::Table9) -> Result<Chart, String> {
    let mut lengths: Vec<f64> = t.rows.iter().map(|r| r.length_ft).collect();
    lengths.dedup();
    let mut lines = Vec::new();
    for (k, &l) in lengths.iter().enumerate() {
        let rows: Vec<&crate::study::table9::Table9Row> =
            t.rows.iter().filter(|r| r.length_ft == l).collect();
        lines.push(
            Line::new(
                format!("{l:.0} ft: this model"),
                rows.iter()
                    .filter_map(|r| Some((r.mode as f64, r.ours_rpm?)))
                    .collect(),
                k,
            )
            .markers(),
        );
        lines.push(
            Line::new(
                format!("{l:.0} ft: thesis Table 9"),
                rows.iter().map(|r| (r.mode as f64, r.thesis_rpm)).collect(),
                3 + k,
            )
            .width(0),
        );
        lines.push(
            Line::new(
                if k == 0 { "analytic (eq. 6.61)" } else { "" },
                rows.iter()
                    .filter_map(|r| Some((r.mode as f64, r.analytic_rpm?)))
                    .collect(),
                6,
            )
            .dashed()
            .width(1),
        );
    }
    chart_at(
        "table9",
        "Table 9 reproduced",
        "The first five torsional modes as top-drive speed for 22,000 and 30,000 ft (f_e = 0.25): the thesis's Table 9 (points), this model (line) and eq. 6.61 (dashed), with the thesis's Table 8 G and c.",
        Plot {
            x_label: "Mode [-]".into(),
            y_label: "Speed [rpm]".into(),
            lines,
            vlines: vec![],
            hlines: vec![],
            y_from_zero: true,
            y_max: None,
        },
        SeriesLabelPosition::UpperLeft,
    )
}

/// The PDM stack's output envelope (its torque at stall-free flow, its speed, its power
/// capacity T = P/omega) with the operating point the mechanics requires, from the concept
/// layer's `pdm_tool.sizing`.
fn pdm_operating_point(sizing: &serde_json::Value) -> Result<Option<Chart>, String> {
    let num = |k: &str| sizing[k].as_f64();
    let (Some(torque), Some(speed), Some(power_kw), Some(req_rpm), Some(req_torque)) = (
        num("output_torque_nm"),
        num("output_rpm"),
        num("power_capacity_kw"),
        num("required_rpm"),
        num("required_torque_nm"),
    ) else {
        return Ok(None);
    };
    let top = (req_rpm.max(speed) * 1.3).max(1.0);
    let to_knm = 1e-3;
    // power capacity: T = P / omega, from where it meets the torque limit
    let omega = |rpm: f64| rpm * crate::units::RAD_PER_S_PER_RPM;
    let power_curve: Vec<(f64, f64)> = (1..=60)
        .map(|k| top * k as f64 / 60.0)
        .map(|rpm| (rpm, (power_kw * 1e3 / omega(rpm)).min(torque) * to_knm))
        .filter(|p| p.0 <= speed)
        .collect();
    let name = format!(
        "{} x {} ({}, {:.2}:1)",
        sizing["motors"].as_u64().unwrap_or(0),
        sizing["motor"].as_str().unwrap_or("motor"),
        sizing["arrangement"].as_str().unwrap_or(""),
        sizing["gear_ratio"].as_f64().unwrap_or(1.0)
    );
    let mut envelope = power_curve;
    envelope.push((speed, envelope.last().map_or(torque * to_knm, |p| p.1)));
    envelope.push((speed, 0.0));
    envelope.insert(0, (0.0, torque * to_knm));
    let plot = Plot {
        x_label: "Output speed [rpm]".into(),
        y_label: "Output torque [kN·m]".into(),
        lines: vec![
            Line::new(name, envelope, 0),
            Line::new(
                "required (mechanics)",
                vec![(req_rpm, req_torque * to_knm)],
                1,
            )
            .markers()
            .width(0),
        ],
        vlines: vec![],
        hlines: vec![],
        y_from_zero: true,
        y_max: None,
    };
    chart(
        "pdm_operating_point",
        "PDM tool: operating point",
        "The sized stack's output envelope (torque limit, power capacity T = P/omega, speed at full flow) and the torque and speed the string needs (section 7.1).",
        plot,
    )
    .map(Some)
}

/// Natural frequencies (as top-drive RPM) vs string length with the analytic line, and the
/// minimum speed for T1 over the same lengths: where RPM1 crosses a mode (Fig. 30, Table 9).
fn modes_vs_length(rows: &[serde_json::Value], sweep: &[LengthRow]) -> Result<Chart, String> {
    let nums = |x: &serde_json::Value| -> Vec<f64> {
        x.as_array()
            .map(|a| a.iter().filter_map(|n| n.as_f64()).collect())
            .unwrap_or_default()
    };
    let count = rows
        .iter()
        .map(|r| nums(&r["modes_rpm"]).len())
        .max()
        .unwrap_or(0)
        .min(6);
    let mut lines = Vec::new();
    for k in 0..count {
        let pick = |key: &str| -> Vec<(f64, f64)> {
            rows.iter()
                .filter_map(|r| Some((r["length_ft"].as_f64()?, *nums(&r[key]).get(k)?)))
                .collect()
        };
        lines.push(Line::new(format!("mode {}", k + 1), pick("modes_rpm"), 1 + k).markers());
        lines.push(
            Line::new(
                if k == 0 { "analytic (eq. 6.61)" } else { "" },
                pick("analytic_rpm"),
                6,
            )
            .dashed()
            .width(1),
        );
    }
    lines.push(Line::new("RPM1 (T1)", ft_series(sweep, |r| r.min_rpm_t1), 0).width(3));
    chart(
        "modes_length",
        "Natural frequencies vs string length",
        "Torsional modes as top-drive speed vs string length, the analytic approximation dashed, and the minimum speed for T1: where RPM1 crosses a mode the required speed is resonant (Fig. 30, Table 9).",
        Plot { x_label: "String length [ft]".into(), y_label: "Speed [rpm]".into(), lines, vlines: vec![], hlines: vec![], y_from_zero: true, y_max: None },
    )
}

/// Amplitude along the string at the required speed (the vibration layer's `shape`).
fn vibration_shape(
    v: &serde_json::Value,
    top_of_bha_md: f64,
    total_depth: f64,
) -> Result<Option<Chart>, String> {
    let Some(curves) = v["shape"].as_array() else {
        return Ok(None);
    };
    let nums = |x: &serde_json::Value| -> Vec<f64> {
        x.as_array()
            .map(|a| a.iter().filter_map(|n| n.as_f64()).collect())
            .unwrap_or_default()
    };
    let rpm = curves
        .first()
        .and_then(|c| c["rpm"].as_f64())
        .unwrap_or(0.0);
    let damped_max = curves
        .iter()
        .filter(|c| {
            !c["case"]
                .as_str()
                .unwrap_or("")
                .to_lowercase()
                .starts_with("undamped")
        })
        .flat_map(|c| nums(&c["amplitude"]))
        .fold(0.0, f64::max);
    let cap = (damped_max > 0.0).then_some(1.5 * damped_max);
    let lines = curves
        .iter()
        .enumerate()
        .map(|(k, c)| {
            // x is measured from the bit; show it as measured depth
            let pts = nums(&c["x_m"])
                .into_iter()
                .zip(nums(&c["amplitude"]))
                .map(|(x, a)| (total_depth - x, a))
                .collect();
            Line::new(c["case"].as_str().unwrap_or("shape"), pts, k)
        })
        .collect();
    chart(
        "vibration_shape",
        "Amplitude along the string",
        &format!("Envelope |theta(x)|/theta0 along the string at {rpm:.0} rpm (the minimum speed for T1) for each damping case; undamped clipped at 1.5x the damped maximum (Figs. 26, 27)."),
        Plot {
            x_label: "Measured depth [m]".into(),
            y_label: "|theta(x)| / theta0 [-]".into(),
            lines,
            vlines: vec![(top_of_bha_md, "Top of BHA".into())],
            hlines: vec![],
            y_from_zero: true,
            y_max: cap,
        },
    )
    .map(Some)
}

/// Frequency response of the vibration layer's JSON (`response`: case, rpm, max_amplitude).
fn vibration_response(v: &serde_json::Value, min_rpm: Option<f64>) -> Result<Chart, String> {
    let nums = |x: &serde_json::Value| -> Vec<f64> {
        x.as_array()
            .map(|a| a.iter().filter_map(|n| n.as_f64()).collect())
            .unwrap_or_default()
    };
    let lines = v["response"]
        .as_array()
        .map(|curves| {
            curves
                .iter()
                .enumerate()
                .map(|(k, c)| {
                    let pts = nums(&c["rpm"])
                        .into_iter()
                        .zip(nums(&c["max_amplitude"]))
                        .collect();
                    Line::new(c["case"].as_str().unwrap_or("response"), pts, k)
                })
                .collect()
        })
        .unwrap_or_default();
    // the undamped resonances are unbounded: clip the axis at 1.5 x the damped maximum
    let damped_max = v["response"]
        .as_array()
        .map(|curves| {
            curves
                .iter()
                .filter(|c| {
                    !c["case"]
                        .as_str()
                        .unwrap_or("")
                        .to_lowercase()
                        .starts_with("undamped")
                })
                .flat_map(|c| nums(&c["max_amplitude"]))
                .fold(0.0, f64::max)
        })
        .unwrap_or(0.0);
    let cap = (damped_max > 0.0).then_some(1.5 * damped_max);
    let mut vlines = Vec::new();
    if let Some(rpm) = min_rpm {
        vlines.push((rpm, "RPM1".to_string()));
    }
    chart(
        "vibration_response",
        "Torsional frequency response",
        "Largest amplitude along the string over the bit amplitude vs top-drive speed for each damping case, with the minimum speed for T1; undamped peaks clipped at 1.5x the damped maximum (Figs. 28, 29).",
        Plot { x_label: "Top-drive speed [rpm]".into(), y_label: "max |theta(x)| / theta0 [-]".into(), lines, vlines, hlines: vec![], y_from_zero: true, y_max: cap },
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_have_no_float_noise() {
        assert_eq!(tick(1500.0), "1500");
        assert_eq!(tick(0.25), "0.25");
        assert_eq!(tick(12.5), "12.5");
        assert_eq!(tick(0.30000000000000004), "0.3");
    }

    #[test]
    fn bars_escape_their_names_and_survive_no_rows() {
        let bars = Bars {
            x_label: "share [%]".into(),
            categories: vec!["<b>tool</b>".into(), "other".into()],
            segments: vec![(0, 0.0, 40.0, 0), (0, 40.0, 100.0, 1), (1, 0.0, 100.0, 0)],
            legend: vec![("rank 1".into(), 0), ("rank 2".into(), 1)],
            marks: vec![(1, 50.0)],
            mark_label: "now".into(),
            x_range: (0.0, 100.0),
        };
        let svg = bars.svg().unwrap();
        assert!(svg.starts_with("<svg"));
        assert!(!svg.contains("<b>") && svg.contains("&lt;b&gt;tool&lt;/b&gt;"));
        assert!(svg.contains("rank 2") && svg.contains("now"));
        assert!(Bars::default().svg().unwrap().starts_with("<svg"));
    }

    #[test]
    fn a_plot_escapes_its_labels() {
        let plot = Plot {
            x_label: "x <b>".into(),
            y_label: "y & z".into(),
            lines: vec![Line::new(
                "<script>alert(1)</script>",
                vec![(0.0, 0.0), (1.0, 1.0)],
                0,
            )],
            ..Plot::default()
        };
        let svg = plot.svg().unwrap();
        assert!(svg.starts_with("<svg"));
        assert!(!svg.contains("<script>"));
        assert!(svg.contains("&lt;script&gt;"));
    }
}
