//! The charts' drawing: XY line charts ([`Plot`]) and horizontal bars ([`Bars`]) as inline
//! SVG, drawn with plotters' SVG backend (no system fonts: text is left to the viewer as
//! `sans-serif`). Each chapter draws its own charts with these (`src/report/chapters/`),
//! reading only the typed [`crate::results::StudyResult`], with its axes in the report's
//! unit system ([`Axes`]).

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use serde::Serialize;

use crate::present::units::{show, unit, Quantity as Q, UnitSystem};
use crate::units::M_PER_FT;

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

/// A drawn chart: its id (`[a-z][a-z0-9-]*`, the figure's id) and its SVG. Its title and
/// caption are the chapter template's (`figure("id", "Title")` and a `: caption` line).
#[derive(Clone, Debug, Serialize)]
pub struct Chart {
    pub id: String,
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

/// Where a chart's legend sits.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Legend {
    #[default]
    UpperRight,
    UpperLeft,
    MiddleRight,
    LowerRight,
    LowerLeft,
}

impl Legend {
    fn position(self) -> SeriesLabelPosition {
        match self {
            Legend::UpperRight => SeriesLabelPosition::UpperRight,
            Legend::UpperLeft => SeriesLabelPosition::UpperLeft,
            Legend::MiddleRight => SeriesLabelPosition::MiddleRight,
            Legend::LowerRight => SeriesLabelPosition::LowerRight,
            Legend::LowerLeft => SeriesLabelPosition::LowerLeft,
        }
    }
}

/// An XY line chart with optional reference lines, built as
/// `Plot::new("Time [s]", "Heave [ft]").line(…).hline(…).svg()`: the y axis from zero and the
/// legend at the upper right unless told otherwise.
#[derive(Clone, Debug)]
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
    pub legend: Legend,
}

impl Default for Plot {
    fn default() -> Self {
        Plot::new("", "")
    }
}

impl Plot {
    /// A chart with these axis labels, no lines yet, the y axis from zero.
    pub fn new(x_label: impl Into<String>, y_label: impl Into<String>) -> Plot {
        Plot {
            x_label: x_label.into(),
            y_label: y_label.into(),
            lines: Vec::new(),
            vlines: Vec::new(),
            hlines: Vec::new(),
            y_from_zero: true,
            y_max: None,
            legend: Legend::UpperRight,
        }
    }
    pub fn line(mut self, line: Line) -> Plot {
        self.lines.push(line);
        self
    }
    pub fn lines(mut self, lines: impl IntoIterator<Item = Line>) -> Plot {
        self.lines.extend(lines);
        self
    }
    /// A dashed vertical line at `x` with its label.
    pub fn vline(mut self, x: f64, label: impl Into<String>) -> Plot {
        self.vlines.push((x, label.into()));
        self
    }
    pub fn vlines(mut self, lines: impl IntoIterator<Item = (f64, String)>) -> Plot {
        self.vlines.extend(lines);
        self
    }
    /// A dashed horizontal line at `y` with its label.
    pub fn hline(mut self, y: f64, label: impl Into<String>) -> Plot {
        self.hlines.push((y, label.into()));
        self
    }
    /// The y axis around the data, not from zero.
    pub fn free_y(mut self) -> Plot {
        self.y_from_zero = false;
        self
    }
    /// Clip the y axis at `cap`, when there is one.
    pub fn y_max(mut self, cap: Option<f64>) -> Plot {
        self.y_max = cap;
        self
    }
    pub fn legend(mut self, legend: Legend) -> Plot {
        self.legend = legend;
        self
    }
}

/// The plotting area of a [`Plot`] inside its margins and axis labels [px], about.
const PLOT_AREA: (f64, f64) = ((SIZE.0 - 2 * 12 - 64) as f64, (SIZE.1 - 2 * 12 - 42) as f64);

/// The points of a polyline that show at the chart's resolution: the Ramer–Douglas–Peucker
/// simplification (Ramer 1972; Douglas & Peucker 1973) in pixels (`scale` [px per unit] of
/// each axis), dropping each point within `tolerance` pixels of the line between the points
/// kept around it. A curve of thousands of samples (a pressure trace, a mode shape) keeps
/// its look at a fraction of the points, which the HTML and the PDF both carry.
pub fn simplify(points: &[(f64, f64)], scale: (f64, f64), tolerance: f64) -> Vec<(f64, f64)> {
    let n = points.len();
    if n < 3 || !(scale.0.is_finite() && scale.1.is_finite()) {
        return points.to_vec();
    }
    let px = |p: (f64, f64)| (p.0 * scale.0, p.1 * scale.1);
    let mut keep = vec![false; n];
    keep[0] = true;
    keep[n - 1] = true;
    let mut spans = vec![(0, n - 1)];
    while let Some((a, b)) = spans.pop() {
        if b <= a + 1 {
            continue;
        }
        let ((ax, ay), (bx, by)) = (px(points[a]), px(points[b]));
        let (dx, dy) = (bx - ax, by - ay);
        let length = dx.hypot(dy);
        let mut farthest = (0.0, a);
        for (k, p) in points.iter().enumerate().take(b).skip(a + 1) {
            let (x, y) = px(*p);
            let d = if length > 0.0 {
                ((x - ax) * dy - (y - ay) * dx).abs() / length
            } else {
                (x - ax).hypot(y - ay)
            };
            if d > farthest.0 {
                farthest = (d, k);
            }
        }
        if farthest.0 > tolerance {
            keep[farthest.1] = true;
            spans.push((a, farthest.1));
            spans.push((farthest.1, b));
        }
    }
    points
        .iter()
        .zip(keep)
        .filter(|(_, k)| *k)
        .map(|(p, _)| *p)
        .collect()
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
    /// Draw to an SVG string.
    pub fn svg(&self) -> Result<String, String> {
        let legend = self.legend.position();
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
                let mut pts: Vec<(f64, f64)> = line
                    .points
                    .iter()
                    .copied()
                    .filter(|p| p.0.is_finite() && p.1.is_finite())
                    .map(|p| (p.0, self.y_max.map_or(p.1, |cap| p.1.min(cap))))
                    .collect();
                if line.width > 0 && !line.markers {
                    // no point the chart cannot show: a quarter pixel of the plotting area
                    let scale = (PLOT_AREA.0 / (x1 - x0), PLOT_AREA.1 / (y1 - y0));
                    pts = simplify(&pts, scale, 0.25);
                }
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

/// The report's unit system for axes and legends: SI values in, display values out.
#[derive(Clone, Copy, Debug)]
pub struct Axes(pub UnitSystem);

impl Axes {
    /// `v` [SI] in the display unit of `q`.
    pub fn v(self, v: f64, q: Q) -> f64 {
        v / unit(q, self.0).si
    }
    /// "Name [unit]".
    pub fn label(self, name: &str, q: Q) -> String {
        format!("{name} [{}]", unit(q, self.0).symbol)
    }
    /// A value with its unit, for a legend.
    pub fn show(self, v: f64, q: Q) -> String {
        show(v, q, self.0)
    }
    /// A length in feet [ft] of a sweep row in the display unit of lengths.
    pub fn length_ft(self, ft: f64) -> f64 {
        self.v(ft * M_PER_FT, Q::Length)
    }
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
    fn simplify_keeps_the_shape_and_drops_what_no_pixel_shows() {
        // a straight line of 1,001 points is its two ends
        let line: Vec<(f64, f64)> = (0..=1000).map(|k| (k as f64, 2.0 * k as f64)).collect();
        assert_eq!(
            simplify(&line, (1.0, 1.0), 0.25),
            vec![(0.0, 0.0), (1000.0, 2000.0)]
        );
        // a sine over 2,000 samples on a 600 x 300 px area: every point of the original lies
        // within the tolerance of the simplified polyline, at far fewer points
        let sine: Vec<(f64, f64)> = (0..2000)
            .map(|k| {
                let x = k as f64 / 1999.0 * 12.0;
                (x, (x * std::f64::consts::PI / 6.0).sin())
            })
            .collect();
        let scale = (600.0 / 12.0, 300.0 / 2.0);
        let kept = simplify(&sine, scale, 0.25);
        assert!(kept.len() < 200, "{} points", kept.len());
        assert_eq!(kept.first(), sine.first());
        assert_eq!(kept.last(), sine.last());
        for p in &sine {
            // the distance in pixels to the nearest segment of the kept polyline
            let d = kept
                .windows(2)
                .map(|w| {
                    let (a, b) = (
                        (w[0].0 * scale.0, w[0].1 * scale.1),
                        (w[1].0 * scale.0, w[1].1 * scale.1),
                    );
                    let (x, y) = (p.0 * scale.0, p.1 * scale.1);
                    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
                    let t =
                        (((x - a.0) * dx + (y - a.1) * dy) / (dx * dx + dy * dy)).clamp(0.0, 1.0);
                    (x - a.0 - t * dx).hypot(y - a.1 - t * dy)
                })
                .fold(f64::INFINITY, f64::min);
            assert!(d <= 0.25 + 1e-9, "{p:?} is {d} px off");
        }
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
