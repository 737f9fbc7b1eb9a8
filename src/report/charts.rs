//! Charts as inline SVG, drawn with plotters' SVG backend (no system fonts: text is left to
//! the viewer as `sans-serif`). Every chart reads only the typed [`StudyResult`], shows its
//! axes in the report's unit system, and has a table (or `tables/*.csv`) with the same
//! numbers beside it in the report.

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use serde::Serialize;

use crate::concepts::pdm_tool::Sizing;
use crate::mechanics::vibration::analysis::VibrationResult;
use crate::mechanics::LengthRow;
use crate::present::text;
use crate::present::units::{prose, show, sig3, unit, Quantity as Q, UnitSystem};
use crate::results::sweep::{RpmSweep, SweepRow};
use crate::results::table9::Table9Row;
use crate::results::validation::{Quantity as VQuantity, ThesisSource, ValidationRow};
use crate::results::{ModesAtLength, MotorCurves, StudyResult, Table9};
use crate::scoring::ScoreResult;
use crate::units::{M_PER_FT, RAD_PER_S_PER_RPM};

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

fn bars_chart(id: &str, title: &str, caption: &str, bars: Bars) -> Result<Chart, String> {
    let svg = bars.svg().map_err(|e| format!("chart {id}: {e}"))?;
    Ok(Chart {
        id: id.into(),
        title: title.into(),
        caption: caption.into(),
        svg,
    })
}

/// The report's unit system for axes and legends: SI values in, display values out.
#[derive(Clone, Copy)]
struct Axes(UnitSystem);

impl Axes {
    /// `v` [SI] in the display unit of `q`.
    fn v(self, v: f64, q: Q) -> f64 {
        v / unit(q, self.0).si
    }
    /// "Name [unit]".
    fn label(self, name: &str, q: Q) -> String {
        format!("{name} [{}]", unit(q, self.0).symbol)
    }
    /// A value with its unit, for a legend.
    fn show(self, v: f64, q: Q) -> String {
        show(v, q, self.0)
    }
    /// A length in feet [ft] of a sweep row in the display unit of lengths.
    fn length_ft(self, ft: f64) -> f64 {
        self.v(ft * M_PER_FT, Q::Length)
    }
}

fn depth_markers(r: &StudyResult, ax: Axes) -> Vec<(f64, String)> {
    let m = &r.mechanics;
    let mut v = Vec::new();
    if m.kick_off_md_m > 0.0 && m.kick_off_md_m < m.total_depth_m {
        v.push((ax.v(m.kick_off_md_m, Q::Length), "KOP".to_string()));
    }
    if m.end_of_build_md_m > m.kick_off_md_m && m.end_of_build_md_m < m.total_depth_m {
        v.push((ax.v(m.end_of_build_md_m, Q::Length), "EOB".to_string()));
    }
    if m.top_of_bha_md_m > 0.0 && m.top_of_bha_md_m < m.total_depth_m {
        v.push((ax.v(m.top_of_bha_md_m, Q::Length), "Top of BHA".to_string()));
    }
    v
}

/// A sweep quantity against the string length in the display unit.
fn length_series(
    rows: &[LengthRow],
    ax: Axes,
    f: impl Fn(&LengthRow) -> Option<f64>,
) -> Vec<(f64, f64)> {
    rows.iter()
        .filter_map(|r| f(r).map(|v| (ax.length_ft(r.length_ft), v)))
        .collect()
}

/// Every chart of the report, in report order, with its axes and legends in `units`.
pub fn all(r: &StudyResult, units: UnitSystem) -> Result<Vec<Chart>, String> {
    let ax = Axes(units);
    let p = &r.profile.rows;
    let md = |f: &dyn Fn(&crate::mechanics::ProfileRow) -> f64| -> Vec<(f64, f64)> {
        p.iter()
            .map(|row| (ax.v(row.md_m, Q::Length), f(row)))
            .collect()
    };
    let markers = depth_markers(r, ax);
    let depth = ax.label("Measured depth", Q::Length);
    let length = ax.label("String length", Q::Length);
    let mut charts = Vec::new();

    charts.push(chart(
        "tension",
        "Axial tension along the string",
        "Tension vs measured depth for hoisting, lowering and the static string (thesis Figs. 9 and 19); negative is compression. Every node: tables/profile.csv.",
        Plot {
            x_label: depth.clone(),
            y_label: ax.label("Tension", Q::Force),
            lines: vec![
                Line::new("hoisting", md(&|row| ax.v(row.tension_hoist_n, Q::Force)), 0),
                Line::new("static", md(&|row| ax.v(row.tension_static_n, Q::Force)), 2),
                Line::new("lowering", md(&|row| ax.v(row.tension_lower_n, Q::Force)), 1).dashed(),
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
        "Signed wall contact force per length, hoisting and static (thesis Figs. 9 and 19); negative is the high side. Every node: tables/profile.csv.",
        Plot {
            x_label: depth.clone(),
            y_label: ax.label("Normal force", Q::ForcePerLength),
            lines: vec![
                Line::new("hoisting", md(&|row| ax.v(row.normal_force_n_per_m, Q::ForcePerLength)), 0),
                Line::new("static", md(&|row| ax.v(row.normal_force_static_n_per_m, Q::ForcePerLength)), 2).dashed(),
            ],
            vlines: markers.clone(),
            hlines: vec![],
            y_from_zero: false,
            y_max: None,
        },
    )?);
    charts.push(chart(
        "torque",
        "Torque along the string",
        "Friction torque vs measured depth: the thesis's basis (hoisting normal forces) and off-bottom rotation (static normal forces) (thesis Figs. 9 and 19). Every node: tables/profile.csv.",
        Plot {
            x_label: depth.clone(),
            y_label: ax.label("Torque", Q::Torque),
            lines: vec![
                Line::new("thesis basis (hoisting N)", md(&|row| ax.v(row.torque_nm, Q::Torque)), 0),
                Line::new("off-bottom rotation (static N)", md(&|row| ax.v(row.torque_rotating_nm, Q::Torque)), 2).dashed(),
            ],
            vlines: markers,
            hlines: vec![],
            y_from_zero: true,
            y_max: None,
        },
    )?);

    // Heave with the windows drawn on it.
    let h = &r.heave;
    let d = |m: f64| ax.v(m, Q::Displacement);
    let mut lines = vec![Line::new(
        "rig heave Y(t)",
        h.samples
            .iter()
            .map(|s| (s.time_s, d(s.displacement_m)))
            .collect(),
        6,
    )
    .width(1)];
    for (k, w) in h.windows.iter().enumerate() {
        let mut pts: Vec<(f64, f64)> = h
            .samples
            .iter()
            .filter(|s| s.time_s > w.start_s && s.time_s < w.end_s)
            .map(|s| (s.time_s, d(s.displacement_m)))
            .collect();
        pts.insert(0, (w.start_s, d(w.start_m)));
        pts.push((w.end_s, d(w.end_m)));
        lines.push(
            Line::new(
                format!(
                    "{} = {:.2} s",
                    text::window_label(w.window),
                    w.end_s - w.start_s
                ),
                pts,
                k,
            )
            .width(4),
        );
        lines.push(
            Line::new(
                "",
                vec![(w.start_s, d(w.start_m)), (w.end_s, d(w.end_m))],
                k,
            )
            .markers()
            .width(1)
            .dashed(),
        );
    }
    charts.push(chart(
        "heave",
        "Heave and the critical windows",
        "Rig heave over two periods with T1 (across mean sea level) and T2 (over the crest), the windows in which the BHA stays stuck (thesis Figs. 11, 12 and 16). Samples: tables/heave.csv and tables/heave_windows.csv.",
        Plot {
            x_label: "Time [s]".into(),
            y_label: ax.label("Heave", Q::Displacement),
            lines,
            vlines: vec![],
            hlines: vec![
                (d(h.amplitude_m), "A".into()),
                (-d(h.amplitude_m), "-A".into()),
                (d(h.amplitude_m - h.critical_displacement_m), "A - x_crit".into()),
            ],
            y_from_zero: false,
            y_max: None,
        },
    )?);

    let s = &r.length_sweep;
    let amp = r.mechanics.heave_height_m / 2.0;
    charts.push(chart(
        "xcrit_length",
        "Critical displacement vs string length",
        "x_crit vs string length against the heave amplitude and height (thesis Fig. 18 and Table 5).",
        Plot {
            x_label: length.clone(),
            y_label: ax.label("x_crit", Q::Displacement),
            lines: vec![Line::new(
                "x_crit",
                length_series(s, ax, |r| Some(d(r.critical_displacement_m))),
                0,
            )
            .markers()],
            vlines: vec![],
            hlines: vec![(d(amp), "amplitude A".into()), (d(2.0 * amp), "height 2A".into())],
            y_from_zero: true,
            y_max: None,
        },
    )?);
    charts.push(chart(
        "windows_length",
        "Critical windows vs string length",
        "T1 and T2 vs string length, exact (solid) and with the thesis's grid search (dashed); missing points are unbounded windows (thesis Fig. 18 and Table 5).",
        Plot {
            x_label: length.clone(),
            y_label: "Window [s]".into(),
            lines: vec![
                Line::new("T1 exact", length_series(s, ax, |r| r.windows_exact.t1.duration_s), 0).markers(),
                Line::new("T2 exact", length_series(s, ax, |r| r.windows_exact.t2.duration_s), 1).markers(),
                Line::new("T1 thesis grid", length_series(s, ax, |r| r.windows_thesis_grid.t1.duration_s), 0).dashed(),
                Line::new("T2 thesis grid", length_series(s, ax, |r| r.windows_thesis_grid.t2.duration_s), 1).dashed(),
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
        "Minimum speed that restores the twist within T1 and within T2 (eq. 5.30), and T1 with the thesis's grid search (thesis Fig. 20).",
        Plot {
            x_label: length.clone(),
            y_label: "Minimum speed [rpm]".into(),
            lines: vec![
                Line::new("RPM1 (T1)", length_series(s, ax, |r| r.windows.t1.min_rpm), 0).markers(),
                Line::new("RPM2 (T2)", length_series(s, ax, |r| r.windows.t2.min_rpm), 1).markers(),
                Line::new("RPM1 thesis grid", length_series(s, ax, |r| r.windows_thesis_grid.t1.min_rpm), 0).dashed(),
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
        "Surface-to-bit twist at the surface torque, eq. 5.28 summed per step with each section's polar moment (thesis Fig. 20 and appendix K).",
        Plot {
            x_label: length.clone(),
            y_label: "Twist [rad]".into(),
            lines: vec![Line::new("twist", length_series(s, ax, |r| Some(r.twist_rad)), 2).markers()],
            vlines: vec![],
            hlines: vec![],
            y_from_zero: true,
            y_max: None,
        },
    )?);
    let wave_name = |w: &crate::mechanics::WaveSweep| {
        format!(
            "{} / {}",
            prose(w.height_m, Q::Displacement, units),
            prose(w.period_s, Q::Time, units)
        )
    };
    charts.push(chart(
        "rpm_waves",
        "Minimum speed for several waves",
        "RPM1 vs string length for each wave of the sweep; a curve ends where x_crit reaches twice the amplitude (thesis Figs. 21 and 22).",
        Plot {
            x_label: length.clone(),
            y_label: "RPM1 [rpm]".into(),
            lines: r
                .wave_sweeps
                .iter()
                .enumerate()
                .map(|(k, w)| Line::new(wave_name(w), length_series(&w.rows, ax, |r| r.windows.t1.min_rpm), k).markers())
                .collect(),
            vlines: vec![],
            hlines: vec![],
            y_from_zero: true,
            y_max: None,
        },
    )?);
    charts.push(chart(
        "t1_waves",
        "T1 for several waves",
        "The fastest window T1 vs string length for each wave of the sweep (thesis Table 7 and Fig. 21).",
        Plot {
            x_label: length.clone(),
            y_label: "T1 [s]".into(),
            lines: r
                .wave_sweeps
                .iter()
                .enumerate()
                .map(|(k, w)| Line::new(wave_name(w), length_series(&w.rows, ax, |r| r.windows.t1.duration_s), k).markers())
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
        "Share of the axial drag rotated out at the peak heave velocity vs top-drive speed (thesis section 2.6.2 and Fig. 5).",
        Plot {
            x_label: "Top-drive speed [rpm]".into(),
            y_label: "Axial drag reduction [%]".into(),
            lines: vec![Line::new(
                "reduction",
                r.mechanics
                    .drag_reduction_curve
                    .iter()
                    .map(|p| (p.rpm, p.reduction * 100.0))
                    .collect(),
                0,
            )],
            vlines: vec![(100.0, "100 rpm".into())],
            hlines: vec![],
            y_from_zero: true,
            y_max: None,
        },
    )?);

    charts.push(vibration_response(
        &r.vibration,
        r.mechanics.windows.t1.min_rpm,
    )?);
    if let Some(c) = vibration_shape(
        &r.vibration,
        ax,
        r.mechanics.top_of_bha_md_m,
        r.mechanics.total_depth_m,
    )? {
        charts.push(c);
    }
    if !r.vibration_vs_length.is_empty() {
        charts.push(modes_vs_length(
            &r.vibration_vs_length,
            &r.length_sweep,
            ax,
        )?);
    }
    charts.push(table9(&r.table9)?);
    if let Some(pdm) = r.concepts.pdm_tool() {
        charts.push(pdm_operating_point(&pdm.sizing, ax)?);
    }
    if let Some(m) = &r.pdm_motor {
        charts.extend(motor_curves(m, ax)?);
    }
    if let Some(sw) = &r.dynamic.sweep {
        charts.extend(rpm_sweep(sw, r.mechanics.peak_heave_velocity_m_s, ax)?);
    }
    if let Some(c) = weight_stability(&r.scoring)? {
        charts.push(c);
    }
    if let Some(c) = rank_probabilities(&r.scoring)? {
        charts.push(c);
    }

    charts.extend(site_and_well(r, ax)?);

    // Verification: Table 5's x_crit, the thesis's points beside this model's.
    let table5 = |f: &dyn Fn(&ValidationRow) -> Option<f64>| -> Vec<(f64, f64)> {
        r.validation
            .rows
            .iter()
            .filter(|row| {
                row.source == ThesisSource::Table5
                    && row.quantity == VQuantity::CriticalDisplacement
            })
            .filter_map(|row| Some((ax.length_ft(row.length_ft?), d(f(row)?))))
            .collect()
    };
    charts.push(chart(
        "validation_xcrit",
        "Table 5 reproduced",
        "x_crit vs string length: the thesis's Table 5 (points) and this model (line), on the embedded thesis base case.",
        Plot {
            x_label: length,
            y_label: ax.label("x_crit", Q::Displacement),
            lines: vec![
                Line::new("this model", table5(&|row| row.ours), 0),
                Line::new("thesis Table 5", table5(&|row| row.thesis), 1).markers().width(0),
            ],
            vlines: vec![],
            hlines: vec![],
            y_from_zero: true,
            y_max: None,
        },
    )?);
    Ok(charts)
}

/// The report's RPM sweep (`dynamic.sweep`): slips per heave cycle and the largest BHA
/// speed vs top-drive speed for each rotation pattern, eq. 5.30's speeds as vertical lines.
/// `peak_heave` is the rig's peak heave speed Aω [m/s] from the mechanics result.
fn rpm_sweep(sw: &RpmSweep, peak_heave: f64, ax: Axes) -> Result<Vec<Chart>, String> {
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
    let lines = |value: &dyn Fn(&SweepRow) -> f64| -> Vec<Line> {
        sw.patterns
            .iter()
            .enumerate()
            .map(|(k, p)| {
                let line = Line::new(
                    text::pattern_name(&p.pattern, &p.concepts),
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
        "{} elements of {}, time step {:.1} ms, {:.0} s per case ({:.2} heave cycles counted), every {:.0} rpm to {:.0} rpm plus the eq. 5.30 speeds, the no-slip threshold bisected to {:.0} rpm; {} runs.",
        sw.elements,
        ax.show(sw.element_length_m, Q::Length),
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
        lines: lines(&|r| r.slips_per_cycle),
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
        y_label: ax.label("Largest BHA axial speed", Q::Velocity),
        lines: lines(&|r| ax.v(r.max_bha_axial_velocity_m_s, Q::Velocity)),
        vlines,
        hlines: vec![(
            ax.v(peak_heave, Q::Velocity),
            format!(" peak heave speed {}", ax.show(peak_heave, Q::Velocity)),
        )],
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
fn motor_curves(m: &MotorCurves, ax: Axes) -> Result<Vec<Chart>, String> {
    let op = m.operating;
    let req = m.required;
    let p = |v: f64| ax.v(v, Q::Pressure);
    let tq = |v: f64| ax.v(v, Q::Torque);
    let point = |pt: &crate::results::motor::MotorPoint| {
        format!(
            "{}, {}",
            ax.show(pt.differential_pressure_pa, Q::Pressure),
            ax.show(pt.torque_nm, Q::Torque)
        )
    };
    let torque = Plot {
        x_label: ax.label("Differential pressure across one motor", Q::Pressure),
        y_label: ax.label("Motor torque", Q::Torque),
        lines: vec![
            Line::new(
                "torque T = T_op·dp/dp_op",
                m.curve
                    .iter()
                    .map(|pt| (p(pt.differential_pressure_pa), tq(pt.torque_nm)))
                    .collect(),
                0,
            ),
            Line::new(
                format!("operating point = operational limit ({})", point(&op)),
                vec![(p(op.differential_pressure_pa), tq(op.torque_nm))],
                2,
            )
            .width(0),
            Line::new(
                format!("required per motor ({})", point(&req)),
                vec![(p(req.differential_pressure_pa), tq(req.torque_nm))],
                1,
            )
            .width(0),
        ],
        // the operating point sits on the operational limit; the maximum is the line
        vlines: vec![(
            p(m.maximum_pressure_pa),
            format!("maximum {}", ax.show(m.maximum_pressure_pa, Q::Pressure)),
        )],
        hlines: vec![(
            tq(m.maximum_torque_nm),
            format!(
                " maximum torque {}",
                ax.show(m.maximum_torque_nm, Q::Torque)
            ),
        )],
        y_from_zero: true,
        y_max: None,
    };
    let top_rpm = 1.3 * req.rpm.max(op.rpm);
    let power_curve: Vec<(f64, f64)> = (1..=40)
        .map(|k| m.maximum_torque_nm * k as f64 / 40.0)
        .map(|t| (tq(t), m.operational_power_w / t / RAD_PER_S_PER_RPM))
        .filter(|pt| pt.1 <= top_rpm)
        .collect();
    let speed = Plot {
        x_label: ax.label("Motor torque", Q::Torque),
        y_label: "Motor speed [rpm]".into(),
        lines: vec![
            Line::new(
                format!("speed at {}", ax.show(op.flow_m3_s, Q::Flow)),
                m.curve
                    .iter()
                    .map(|pt| (tq(pt.torque_nm), pt.rpm))
                    .collect(),
                0,
            ),
            Line::new(
                format!(
                    "rated power {} (n = P/T)",
                    ax.show(m.operational_power_w, Q::Power)
                ),
                power_curve,
                6,
            )
            .dashed()
            .width(1),
            Line::new(
                format!("operating point ({:.1} rpm)", op.rpm),
                vec![(tq(op.torque_nm), op.rpm)],
                2,
            )
            .width(0),
            Line::new(
                format!("required per motor ({:.1} rpm)", req.rpm),
                vec![(tq(req.torque_nm), req.rpm)],
                1,
            )
            .width(0),
        ],
        vlines: vec![(
            tq(m.maximum_torque_nm),
            format!("maximum {}", ax.show(m.maximum_torque_nm, Q::Torque)),
        )],
        hlines: vec![],
        y_from_zero: true,
        y_max: Some(top_rpm),
    };
    let stack = format!(
        "{} x {} ({}, gear {:.2}:1)",
        m.motors,
        m.motor,
        m.arrangement.as_str(),
        m.gear_ratio
    );
    Ok(vec![
        chart_at(
            "pdm_motor_torque",
            "PDM motor: torque vs differential pressure",
            &format!("One motor of the sized stack, {stack}: torque proportional to differential pressure through the catalogue's operational point, with the maximum limits, the operating point the concept model chose (the operational limit) and one motor's share of the string's requirement (thesis section 7.1.1 and appendix E)."),
            torque,
            SeriesLabelPosition::LowerRight,
        )?,
        chart_at(
            "pdm_motor_speed",
            "PDM motor: speed vs torque at the chosen flow",
            &format!(
                "One motor of {stack} at {} (range {} to {}): speed, the rated power as n = P/T, the operating point and the speed one motor would need (thesis section 7.1.1).",
                ax.show(op.flow_m3_s, Q::Flow),
                ax.show(m.flow_min_m3_s, Q::Flow),
                ax.show(m.flow_max_m3_s, Q::Flow)
            ),
            speed,
            SeriesLabelPosition::LowerLeft,
        )?,
    ])
}

/// Weight stability (`scoring.stability`): per criterion the normalised-weight range over
/// which the first-ranked concept stays first, the current weight marked.
fn weight_stability(sc: &ScoreResult) -> Result<Option<Chart>, String> {
    if sc.stability.is_empty() {
        return Ok(None);
    }
    let mut bars = Bars {
        x_label: "Normalised criterion weight [-]".into(),
        x_range: (0.0, 1.0),
        mark_label: "current weight".into(),
        ..Bars::default()
    };
    for (i, row) in sc.stability.iter().enumerate() {
        bars.categories.push(row.criterion.clone());
        bars.segments
            .push((i, row.lower_weight, row.upper_weight, 0));
        bars.marks.push((i, row.weight));
    }
    let winner = &sc.recommendation;
    bars.legend.push((format!("{winner} stays first"), 0));
    bars_chart(
        "weight_stability",
        "Weight stability",
        &format!("For each criterion, the range of its normalised weight (the others keeping their ratios) over which {winner} stays ranked first; the black tick is the current weight (thesis section 7.4)."),
        bars,
    )
    .map(Some)
}

/// Monte-Carlo rank probabilities (`scoring.rank_probabilities[concept][rank]`) as stacked bars.
fn rank_probabilities(sc: &ScoreResult) -> Result<Option<Chart>, String> {
    let p = &sc.rank_probabilities;
    if p.is_empty() {
        return Ok(None);
    }
    let mut bars = Bars {
        x_label: "Share of the Monte-Carlo weight draws [%]".into(),
        x_range: (0.0, 100.0),
        ..Bars::default()
    };
    let ranks = p.iter().map(Vec::len).max().unwrap_or(0);
    for (i, (row, name)) in p.iter().zip(&sc.concepts).enumerate() {
        bars.categories.push(name.clone());
        let mut from = 0.0;
        for (k, x) in row.iter().enumerate() {
            let share = x * 100.0;
            bars.segments.push((i, from, from + share, k));
            from += share;
        }
    }
    for k in 0..ranks {
        bars.legend.push((format!("rank {}", k + 1), k));
    }
    let samples =
        crate::present::units::group(&sc.monte_carlo.as_ref().map_or(0, |m| m.samples).to_string());
    bars_chart(
        "rank_probabilities",
        "Rank probabilities",
        &format!("Share of {samples} Monte-Carlo weight draws in which each concept ranks 1st, 2nd, 3rd (stacked; the same numbers as the table)."),
        bars,
    )
    .map(Some)
}

/// Thesis Table 9 beside this model and eq. 6.61, mode by mode.
fn table9(t: &Table9) -> Result<Chart, String> {
    let mut lengths: Vec<f64> = t.rows.iter().map(|r| r.length_ft).collect();
    lengths.dedup();
    let mut lines = Vec::new();
    for (k, &l) in lengths.iter().enumerate() {
        let rows: Vec<&Table9Row> = t.rows.iter().filter(|r| r.length_ft == l).collect();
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
    let lengths_text: Vec<String> = lengths.iter().map(|l| sig3(*l)).collect();
    chart_at(
        "table9",
        "Table 9 reproduced",
        &format!(
            "The first torsional modes as top-drive speed for {} ft (f_e = {}): the thesis's Table 9 (points), this model (line) and eq. 6.61 (dashed), with the shear modulus and wave speed of the thesis's Table 8.",
            lengths_text.join(" and "),
            t.excitations_per_rotation
        ),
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

/// The PDM stack's output envelope (its torque limit, its power capacity T = P/ω, its speed
/// at full flow) with the operating point the mechanics requires, from `pdm_tool.sizing`.
fn pdm_operating_point(sizing: &Sizing, ax: Axes) -> Result<Chart, String> {
    let torque = sizing.output_torque_nm;
    let speed = sizing.output_rpm;
    let top = (sizing.required_rpm.max(speed) * 1.3).max(1.0);
    let omega = |rpm: f64| rpm * RAD_PER_S_PER_RPM;
    let tq = |v: f64| ax.v(v, Q::Torque);
    // power capacity: T = P / omega, from where it meets the torque limit
    let power_curve: Vec<(f64, f64)> = (1..=60)
        .map(|k| top * k as f64 / 60.0)
        .map(|rpm| (rpm, tq((sizing.power_capacity_w / omega(rpm)).min(torque))))
        .filter(|p| p.0 <= speed)
        .collect();
    let name = format!(
        "{} x {} ({}, {:.2}:1)",
        sizing.motors,
        sizing.motor,
        sizing.arrangement.as_str(),
        sizing.gear_ratio
    );
    let mut envelope = power_curve;
    envelope.push((speed, envelope.last().map_or(tq(torque), |p| p.1)));
    envelope.push((speed, 0.0));
    envelope.insert(0, (0.0, tq(torque)));
    let plot = Plot {
        x_label: "Output speed [rpm]".into(),
        y_label: ax.label("Output torque", Q::Torque),
        lines: vec![
            Line::new(name, envelope, 0),
            Line::new(
                "required (mechanics)",
                vec![(sizing.required_rpm, tq(sizing.required_torque_nm))],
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
        "The sized stack's output envelope (torque limit, power capacity T = P/ω, speed at full flow) and the torque and speed the string needs (thesis section 7.1).",
        plot,
    )
}

/// Natural frequencies (as top-drive RPM) vs string length with the analytic line, and the
/// minimum speed for T1 over the same lengths: where RPM1 crosses a mode (thesis Fig. 30).
fn modes_vs_length(rows: &[ModesAtLength], sweep: &[LengthRow], ax: Axes) -> Result<Chart, String> {
    let count = rows
        .iter()
        .map(|r| r.modes_rpm.len())
        .max()
        .unwrap_or(0)
        .min(6);
    let mut lines = Vec::new();
    for k in 0..count {
        let pick = |f: &dyn Fn(&ModesAtLength) -> Option<f64>| -> Vec<(f64, f64)> {
            rows.iter()
                .filter_map(|r| Some((ax.length_ft(r.length_ft), f(r)?)))
                .collect()
        };
        lines.push(
            Line::new(
                format!("mode {}", k + 1),
                pick(&|r| r.modes_rpm.get(k).copied()),
                1 + k,
            )
            .markers(),
        );
        lines.push(
            Line::new(
                if k == 0 { "analytic (eq. 6.61)" } else { "" },
                pick(&|r| r.analytic_rpm.get(k).copied()),
                6,
            )
            .dashed()
            .width(1),
        );
    }
    lines.push(
        Line::new(
            "RPM1 (T1)",
            length_series(sweep, ax, |r| r.windows.t1.min_rpm),
            0,
        )
        .width(3),
    );
    chart(
        "modes_length",
        "Natural frequencies vs string length",
        "Torsional modes as top-drive speed vs string length, the analytic approximation dashed, and the minimum speed for T1: where RPM1 crosses a mode the required speed is resonant (thesis Fig. 30 and Table 9).",
        Plot {
            x_label: ax.label("String length", Q::Length),
            y_label: "Speed [rpm]".into(),
            lines,
            vlines: vec![],
            hlines: vec![],
            y_from_zero: true,
            y_max: None,
        },
    )
}

/// Is a damping case the undamped one (its resonances are unbounded)?
fn undamped(case: &str) -> bool {
    case.to_lowercase().starts_with("undamped")
}

/// Amplitude along the string at the required speed (the vibration layer's `shape`).
fn vibration_shape(
    v: &VibrationResult,
    ax: Axes,
    top_of_bha_md: f64,
    total_depth: f64,
) -> Result<Option<Chart>, String> {
    let Some(curves) = v.shape.as_ref().filter(|c| !c.is_empty()) else {
        return Ok(None);
    };
    let rpm = curves.first().map_or(0.0, |c| c.rpm);
    let damped_max = curves
        .iter()
        .filter(|c| !undamped(&c.case))
        .flat_map(|c| c.amplitude.iter().copied())
        .fold(0.0, f64::max);
    let cap = (damped_max > 0.0).then_some(1.5 * damped_max);
    let lines = curves
        .iter()
        .enumerate()
        .map(|(k, c)| {
            // x is measured from the bit; show it as measured depth
            let pts = c
                .x_m
                .iter()
                .zip(&c.amplitude)
                .map(|(x, a)| (ax.v(total_depth - x, Q::Length), *a))
                .collect();
            Line::new(c.case.clone(), pts, k)
        })
        .collect();
    chart(
        "vibration_shape",
        "Amplitude along the string",
        &format!("Envelope |θ(x)|/θ0 along the string at {rpm:.0} rpm (the minimum speed for T1) for each damping case; the undamped case clipped at 1.5 times the damped maximum (thesis Figs. 26 and 27)."),
        Plot {
            x_label: ax.label("Measured depth", Q::Length),
            y_label: "|θ(x)| / θ0 [-]".into(),
            lines,
            vlines: vec![(ax.v(top_of_bha_md, Q::Length), "Top of BHA".into())],
            hlines: vec![],
            y_from_zero: true,
            y_max: cap,
        },
    )
    .map(Some)
}

/// Frequency response (`vibration.response`: per damping case, rpm and max amplitude).
fn vibration_response(v: &VibrationResult, min_rpm: Option<f64>) -> Result<Chart, String> {
    let curves = v.response.as_deref().unwrap_or(&[]);
    let lines = curves
        .iter()
        .enumerate()
        .map(|(k, c)| {
            let pts = c
                .rpm
                .iter()
                .copied()
                .zip(c.max_amplitude.iter().copied())
                .collect();
            Line::new(c.case.clone(), pts, k)
        })
        .collect();
    // the undamped resonances are unbounded: clip the axis at 1.5 x the damped maximum
    let damped_max = curves
        .iter()
        .filter(|c| !undamped(&c.case))
        .flat_map(|c| c.max_amplitude.iter().copied())
        .fold(0.0, f64::max);
    let cap = (damped_max > 0.0).then_some(1.5 * damped_max);
    let mut vlines = Vec::new();
    if let Some(rpm) = min_rpm {
        vlines.push((rpm, "RPM1".to_string()));
    }
    chart(
        "vibration_response",
        "Torsional frequency response",
        "Largest amplitude along the string over the bit amplitude vs top-drive speed for each damping case, with the minimum speed for T1; undamped peaks clipped at 1.5 times the damped maximum (thesis Figs. 28 and 29).",
        Plot {
            x_label: "Top-drive speed [rpm]".into(),
            y_label: "max |θ(x)| / θ0 [-]".into(),
            lines,
            vlines,
            hlines: vec![],
            y_from_zero: true,
            y_max: cap,
        },
    )
}

/// Operability against the speed delivered, the BHP per rotation pattern over a connection,
/// and the sensitivity tornado of the required speed.
fn site_and_well(r: &StudyResult, ax: Axes) -> Result<Vec<Chart>, String> {
    let mut out = Vec::new();
    let o = &r.operability;
    if !o.operability_vs_rpm.is_empty() {
        // each concept's speed as a dashed vertical line named in the legend: labels on the
        // lines would overlap where two concepts deliver nearly the same speed
        let mut lines = vec![Line::new(
            "share operable",
            o.operability_vs_rpm
                .iter()
                .map(|p| (p.rpm, p.operability * 100.0))
                .collect(),
            0,
        )];
        for (i, c) in o
            .concepts
            .iter()
            .filter(|c| c.rpm_capacity.is_finite())
            .enumerate()
        {
            lines.push(
                Line::new(
                    format!("{}: {} rpm", c.name, sig3(c.rpm_capacity)),
                    vec![(c.rpm_capacity, 0.0), (c.rpm_capacity, 100.0)],
                    i + 1,
                )
                .dashed(),
            );
        }
        out.push(chart_at(
            "operability-rpm",
            "Share of the year against the speed delivered",
            "Share of the site's sea states operable against the rotary speed a tool delivers (0 rpm: doing nothing); the vertical lines are the speeds the concepts deliver as sized (a concept that fails a sea-independent check gets the 0 rpm share).",
            Plot {
                x_label: "Rotary speed delivered [rpm]".into(),
                y_label: "Share of the year operable [%]".into(),
                lines,
                vlines: vec![],
                hlines: vec![],
                y_from_zero: true,
                y_max: Some(100.0),
            },
            SeriesLabelPosition::LowerRight,
        )?);
    }
    let h = &r.hydraulics;
    if !h.patterns.is_empty() {
        let mut lines = Vec::new();
        for (i, pb) in h.patterns.iter().enumerate() {
            let pts: Vec<(f64, f64)> = pb
                .trace
                .time_s
                .iter()
                .zip(&pb.trace.bhp_pa)
                .map(|(t, p)| (*t, ax.v(*p, Q::Pressure)))
                .collect();
            let line = Line::new(text::pattern_name(&pb.pattern, &pb.concepts), pts, i);
            lines.push(if i > 0 { line.dashed() } else { line });
        }
        out.push(chart_at(
            "surge-bhp",
            "Bottom-hole pressure over a connection",
            "Bottom-hole pressure against time in the slips for each rotation pattern (transient model), with the pore and fracture pressures of the window as horizontal lines.",
            Plot {
                x_label: "Time [s]".into(),
                y_label: ax.label("Bottom-hole pressure", Q::Pressure),
                lines,
                vlines: vec![],
                hlines: vec![
                    (ax.v(h.pore_pressure_pa, Q::Pressure), "pore".into()),
                    (ax.v(h.fracture_pressure_pa, Q::Pressure), "fracture".into()),
                ],
                y_from_zero: false,
                y_max: None,
            },
            SeriesLabelPosition::LowerRight,
        )?);
    }
    let b = &r.assessment.speed_band;
    if b.upper_rpm > 0.0 {
        let mut bars = Bars {
            x_label: "Rotary speed [rpm]".into(),
            x_range: (0.0, b.upper_rpm * 1.15),
            mark_label: "speed required over the slip interval".into(),
            ..Bars::default()
        };
        bars.categories.push("the string".into());
        for rb in &b.resonance_bands {
            bars.segments
                .push((0, rb.low_rpm, rb.high_rpm.min(b.upper_rpm * 1.15), 1));
        }
        for cl in b
            .clear
            .iter()
            .filter(|cl| b.recommended.as_ref() != Some(*cl))
        {
            bars.segments.push((0, cl.low_rpm, cl.high_rpm, 2));
        }
        if let Some(rec) = &b.recommended {
            bars.segments.push((0, rec.low_rpm, rec.high_rpm, 0));
        }
        if let Some(req) = b.required_rpm {
            bars.marks.push((0, req));
        }
        for (i, c) in b.concepts.iter().enumerate() {
            bars.categories
                .push(format!("{} ({} rpm)", c.name, sig3(c.deliverable_rpm)));
            bars.segments.push((i + 1, 0.0, c.deliverable_rpm, 3));
            if let Some(req) = b.required_rpm {
                bars.marks.push((i + 1, req));
            }
        }
        bars.legend.push(("recommended band".into(), 0));
        bars.legend.push(("torsional resonance".into(), 1));
        bars.legend.push(("clear of resonance".into(), 2));
        bars.legend
            .push(("speed the concept delivers as sized".into(), 3));
        out.push(bars_chart(
            "speed-band",
            "The speed band and what each concept delivers",
            "Top row: the speeds from the requirement over the slip interval up to the top drive's rating, cut by the string's torsional resonance bands at TD, and the lowest clear range recommended; below, each concept's deliverable speed (PDM tool at its output shaft, rotating IRN at the rotary, swivel sub by the top drive); the black tick is the speed required.",
            bars,
        )?);
    }
    let sr = &r.sensitivity;
    if let Some(base) = sr.base.required_rpm {
        let mut rows: Vec<(String, f64, f64)> = sr
            .outputs
            .iter()
            .map(|io| {
                let lo = io.low.required_rpm.unwrap_or(0.0);
                let hi = io.high.required_rpm.unwrap_or(0.0);
                (text::sensitivity_input(io.input).0.to_string(), lo, hi)
            })
            .collect();
        // widest swing on top
        rows.sort_by(|a, b| {
            let wa = (a.2 - a.1).abs();
            let wb = (b.2 - b.1).abs();
            wb.total_cmp(&wa)
        });
        let hi = rows
            .iter()
            .flat_map(|r| [r.1, r.2])
            .chain([base])
            .fold(0.0_f64, f64::max);
        let mut bars = Bars {
            x_label: "Required speed over the slip interval [rpm]".into(),
            x_range: (0.0, hi * 1.1),
            mark_label: "as given".into(),
            ..Bars::default()
        };
        for (i, (name, lo, hi)) in rows.iter().enumerate() {
            bars.categories.push(name.clone());
            // the low end's bar from the base to the low value, the high end's from the base
            // to the high value, each in its colour
            bars.segments.push((i, lo.min(base), lo.max(base), 0));
            bars.segments.push((i, hi.min(base), hi.max(base), 1));
            bars.marks.push((i, base));
        }
        bars.legend.push(("input at the low end".into(), 0));
        bars.legend.push(("input at the high end".into(), 1));
        out.push(bars_chart(
            "sensitivity-tornado",
            "What the required speed depends on",
            "Tornado of the required speed over the slip interval: each uncertain input at the low and the high end of its range, the others as given; the black tick is the speed as given, the widest swing on top. A bar to zero means no speed is needed at that end.",
            bars,
        )?);
    }
    Ok(out)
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
