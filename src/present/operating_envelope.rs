//! The operating envelope for people: its words, and the chart the decision needs — the
//! required surface speed against bit depth (eq. 5.30 and the simulated requirement of each
//! pattern), the torsional limits per depth (the forced-resonance bands, and where a
//! concept's torsional check fails), each concept's deliverable speed, and the heave limits
//! beside it (no rotation, each concept, the heave at which the BHP leaves the window).
//!
//! [`charts`] builds the chart's data in the reader's units ([`EnvelopeChart`]: series,
//! shaded bands, reference lines), and [`EnvelopeChart::svg`] draws it; the report's chapter
//! and the command line (`stickslip envelope --svg`) use the same data.

use std::fmt::Write as _;

use plotters::prelude::*;

use super::units::{prose, show, unit, Quantity as Q, UnitSystem};
use crate::results::operating_envelope::{
    ConceptEnvelope, DepthEnvelope, LimitedBy, OperatingEnvelope, Pattern, PressureCheck, Status,
};

/// The pattern as a person reads it.
pub fn pattern_label(p: &Pattern) -> String {
    match p {
        Pattern::None => "no rotation".into(),
        Pattern::Continuous => "continuous from the top".into(),
        Pattern::StopRestore { stop_s } => format!("stop of {stop_s} s and restore"),
        Pattern::Downhole { .. } => "from below (downhole motor)".into(),
    }
}

/// A short pattern name for table headers and legends.
pub fn pattern_short(p: &Pattern) -> &'static str {
    match p {
        Pattern::None => "none",
        Pattern::Continuous => "continuous",
        Pattern::StopRestore { .. } => "stop/restore",
        Pattern::Downhole { .. } => "downhole",
    }
}

/// A requirement in a table cell: the speed, "none needed" or "> max".
pub fn requirement_cell(status: Status, min_rpm: Option<f64>, rpm_max: f64) -> String {
    match (status, min_rpm) {
        (Status::NoneNeeded, _) => "none needed".into(),
        (Status::Found, Some(r)) => format!("{r:.0} rpm"),
        (Status::Found, None) => "–".into(),
        (Status::NotReached, _) => format!("> {rpm_max:.0} rpm"),
    }
}

/// What limits a concept, as a person reads it.
pub fn limited_by_label(l: LimitedBy) -> &'static str {
    match l {
        LimitedBy::StickSlip => "axial stick-slip",
        LimitedBy::Pressure => "bottom-hole pressure",
        LimitedBy::Torsion => "torsion",
        LimitedBy::Capacity => "capacity",
    }
}

/// The resonance bands of a depth in a cell ("206–252, 270–300 rpm").
pub fn bands_cell(bands: &[[f64; 2]]) -> String {
    if bands.is_empty() {
        return "none".into();
    }
    let parts: Vec<String> = bands
        .iter()
        .map(|b| format!("{:.0}–{:.0}", b[0], b[1]))
        .collect();
    format!("{} rpm", parts.join(", "))
}

/// The envelope's answer in a few sentences: the simulated requirement per pattern against
/// eq. 5.30, and which concepts deliver it at every depth.
pub fn answer(env: &OperatingEnvelope, units: UnitSystem) -> Vec<String> {
    let mut out = Vec::new();
    let (Some(first), Some(last)) = (env.depths.first(), env.depths.last()) else {
        return out;
    };
    let span = format!(
        "{} to {}",
        prose(first.bit_md_m, Q::Length, units),
        prose(last.bit_md_m, Q::Length, units)
    );
    let sm = &env.summary;
    let eq530 = match sm.quasi_static_rpm_range {
        None => "eq. 5.30 (the thesis's criterion) asks for no rotation".to_string(),
        Some([lo, hi]) => format!("eq. 5.30 (the thesis's criterion) asks {lo:.0}–{hi:.0} rpm"),
    };
    let mut parts = Vec::new();
    for p in first.patterns.iter().filter(|p| p.pattern.rotates()) {
        let label = pattern_label(&p.pattern);
        let Some(ps) = sm.patterns.iter().find(|s| s.name == p.name) else {
            continue;
        };
        match (
            ps.not_reached_from_md_m,
            ps.required_rpm,
            ps.required_at_md_m,
        ) {
            (Some(at), _, _) => parts.push(format!(
                "{label} still slips at {:.0} rpm (from {})",
                env.rpm_max,
                prose(at, Q::Length, units)
            )),
            (None, Some(r), Some(at)) => parts.push(format!(
                "{label} needs up to {r:.0} rpm (at {})",
                prose(at, Q::Length, units)
            )),
            _ => parts.push(format!("{label} is not needed at any depth")),
        }
    }
    out.push(format!(
        "Over bit depths {span}, in the study's {} / {:.0} s heave the simulator finds: {}; {eq530}.",
        prose(env.heave_height_m, Q::Displacement, units),
        env.heave_period_s,
        if parts.is_empty() {
            "no rotation pattern to test".to_string()
        } else {
            parts.join("; ")
        }
    ));
    let names: Vec<&str> = first.concepts.iter().map(|c| c.name.as_str()).collect();
    for name in names {
        let rows: Vec<(&DepthEnvelope, &ConceptEnvelope)> = env
            .depths
            .iter()
            .filter_map(|d| d.concepts.iter().find(|c| c.name == name).map(|c| (d, c)))
            .collect();
        let failing: Vec<String> = rows
            .iter()
            .filter(|(_, c)| !c.meets_requirement || !c.torsion_pass)
            .map(|(d, _)| prose(d.bit_md_m, Q::Length, units))
            .collect();
        // the checks that do not depend on the sea and fail: they hold the concept to no
        // rotation wherever it would be used
        let mut checks: Vec<&str> = Vec::new();
        for (_, c) in &rows {
            for k in &c.failing_checks {
                let label = super::text::check_label(*k);
                if !checks.contains(&label) {
                    checks.push(label);
                }
            }
        }
        let sentence = if failing.is_empty() && !checks.is_empty() {
            format!(
                "{name} meets the simulated requirement and passes the torsional check at every depth, but fails its {} check, so it cannot be used as sized.",
                checks.join(" and ")
            )
        } else if failing.is_empty() {
            format!("{name} meets the simulated requirement and passes the torsional check at every depth.")
        } else if failing.len() == rows.len() {
            let why: Vec<&str> = rows
                .iter()
                .map(|(_, c)| limited_by_label(c.limited_by))
                .collect();
            format!(
                "{name} falls short at every depth (limited by {}).",
                dedup(&why).join(", ")
            )
        } else {
            format!("{name} falls short at {}.", failing.join(", "))
        };
        out.push(sentence);
    }
    let o = &env.operability;
    let mut shares = vec![format!(
        "no rotation {} (eq. 5.30: {})",
        prose(o.no_rotation.trip, Q::Fraction, units),
        prose(o.no_rotation.trip_eq530, Q::Fraction, units)
    )];
    for c in &o.concepts {
        shares.push(format!(
            "{} {} (eq. 5.30: {}){}",
            c.name,
            prose(c.shares.trip, Q::Fraction, units),
            prose(c.shares.trip_eq530, Q::Fraction, units),
            if c.on_trips {
                ""
            } else {
                ", not used on trips"
            }
        ));
    }
    out.push(format!(
        "Operable share of a trip's connections at the site: {}.",
        shares.join("; ")
    ));
    if let Some(best) = sm
        .best_concept
        .as_deref()
        .and_then(|b| sm.concepts.iter().find(|c| c.name == b))
    {
        let short = if best.serves_every_depth {
            String::new()
        } else {
            format!(
                "; it falls short of that at {} of the {} bit depths (from {})",
                best.short_at_md_m.len(),
                env.depths.len(),
                best.short_at_md_m
                    .first()
                    .map_or_else(String::new, |md| prose(*md, Q::Length, units))
            )
        };
        out.push(format!(
            "By the envelope, {} leaves the fewest connections to axial stick-slip ({}): it avoids {:.0} events per well{}{}{short}.",
            best.name,
            match (best.on_drilling, best.on_trips) {
                (true, true) => "on drilling and trip connections",
                (true, false) => "on drilling connections only",
                (false, true) => "on trip connections only",
                (false, false) => "on no connection",
            },
            best.events_avoided_per_well,
            match sm.best_concept_required_rpm {
                Some(r) => format!("; its rotation needs up to {r:.0} rpm"),
                None => String::new(),
            },
            match sm.quasi_static_rpm_at_td {
                Some(q) => format!(" (eq. 5.30 at TD, the thesis's criterion: {q:.0} rpm)"),
                None => String::new(),
            }
        ));
    } else if !sm.concepts.is_empty() {
        out.push("By the envelope no concept avoids a stick-slip event here.".into());
    }
    if env.pressure_check == PressureCheck::NoWindow {
        out.push("The study gives no pore or fracture pressure, so the bottom-hole pressure limits nothing here.".into());
    } else if o.pressure_limited_trip > 0.0 {
        out.push(format!(
            "In {} of a trip's connections the bottom-hole pressure leaves the window: operable for no concept.",
            prose(o.pressure_limited_trip, Q::Fraction, units)
        ));
    }
    out
}

/// [`answer`] for a reader without the thesis at hand (the executive summary): eq. 5.30 is
/// named as what it is, the thesis's rule of thumb, instead of by its number.
pub fn answer_plain(env: &OperatingEnvelope, units: UnitSystem) -> Vec<String> {
    answer(env, units)
        .into_iter()
        .map(|line| {
            // the requirement's line already quotes the rule's range
            cut_between(&line, " (eq. 5.30 at TD, the thesis's criterion:", ")")
                .replace(
                    "eq. 5.30 (the thesis's criterion)",
                    "the thesis's rule of thumb",
                )
                .replace("(eq. 5.30: ", "(by the thesis's rule of thumb: ")
        })
        .collect()
}

/// `line` without the first piece that starts with `from` and runs to the next `to`.
fn cut_between(line: &str, from: &str, to: &str) -> String {
    match line.find(from) {
        Some(a) => match line[a + from.len()..].find(to) {
            Some(b) => format!("{}{}", &line[..a], &line[a + from.len() + b + to.len()..]),
            None => line.to_string(),
        },
        None => line.to_string(),
    }
}

fn dedup<'a>(v: &[&'a str]) -> Vec<&'a str> {
    let mut out: Vec<&str> = Vec::new();
    for s in v {
        if !out.contains(s) {
            out.push(s);
        }
    }
    out
}

// ------------------------------------------------------------------ the chart

/// One curve of an envelope chart, in the reader's units.
#[derive(Clone, Debug, PartialEq)]
pub struct ChartSeries {
    pub name: String,
    pub points: Vec<(f64, f64)>,
    /// index into the palette (Okabe–Ito, as the report's charts)
    pub color: usize,
    pub dashed: bool,
    pub markers: bool,
    /// draw the points only, without a line
    pub points_only: bool,
}

/// A shaded rectangle (x from–to, y from–to), in the reader's units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChartBand {
    pub x: (f64, f64),
    pub y: (f64, f64),
}

/// One panel of the envelope chart: its data in the reader's units.
#[derive(Clone, Debug, PartialEq)]
pub struct EnvelopeChart {
    pub id: &'static str,
    pub title: String,
    pub caption: String,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<ChartSeries>,
    /// the shaded bands and their legend entry
    pub bands: Vec<ChartBand>,
    pub band_label: Option<String>,
    /// horizontal reference lines (y, label)
    pub hlines: Vec<(f64, String)>,
}

fn series(name: impl Into<String>, points: Vec<(f64, f64)>, color: usize) -> ChartSeries {
    ChartSeries {
        name: name.into(),
        points,
        color,
        dashed: false,
        markers: false,
        points_only: false,
    }
}

/// The two panels of the operating envelope: speed against bit depth, heave limits
/// against bit depth, in `units`.
pub fn charts(env: &OperatingEnvelope, units: UnitSystem) -> Vec<EnvelopeChart> {
    let depth_unit = unit(Q::Length, units);
    let x = |md: f64| md / depth_unit.si;
    let x_label = format!("bit depth, MD [{}]", depth_unit.symbol);
    let mut speed = EnvelopeChart {
        id: "envelope-speed",
        title: "The operating envelope: surface speed against bit depth".into(),
        caption: format!(
            "The lowest surface speed above which the connection simulator finds no axial slip, per rotation pattern (a point at {:.0} rpm: still slipping there), against eq. 5.30 with the exact windows (the thesis's criterion); each concept's deliverable speed; shaded, the forced-resonance bands of chapter 6 with the BHA off bottom at {} excitation(s) per turn; crosses where a concept's torsional check fails. {} / {:.0} s heave.",
            env.rpm_max,
            env.excitations_per_rotation,
            prose(env.heave_height_m, Q::Displacement, units),
            env.heave_period_s
        ),
        x_label: x_label.clone(),
        y_label: "surface speed [rpm]".into(),
        series: Vec::new(),
        bands: Vec::new(),
        band_label: Some(format!(
            "resonance bands (f_e = {})",
            env.excitations_per_rotation
        )),
        hlines: Vec::new(),
    };
    let half = 0.3 * env.step_m;
    for d in &env.depths {
        for b in &d.resonance_bands_rpm {
            speed.bands.push(ChartBand {
                x: (x(d.bit_md_m - half), x(d.bit_md_m + half)),
                y: (b[0], b[1]),
            });
        }
    }
    let qs: Vec<(f64, f64)> = env
        .depths
        .iter()
        .filter_map(|d| d.quasi_static_rpm.map(|r| (x(d.bit_md_m), r)))
        .collect();
    if !qs.is_empty() {
        let mut s = series("eq. 5.30 (thesis)", qs, 6);
        s.dashed = true;
        speed.series.push(s);
    }
    let first = env.depths.first();
    let patterns: Vec<Pattern> = first
        .map(|d| {
            d.patterns
                .iter()
                .map(|p| p.pattern)
                .filter(|p| p.rotates())
                .collect()
        })
        .unwrap_or_default();
    for (k, pat) in patterns.iter().enumerate() {
        let pts: Vec<(f64, f64)> = env
            .depths
            .iter()
            .filter_map(|d| {
                let p = d.patterns.iter().find(|p| p.name == pat.name())?;
                let y = match p.status {
                    Status::NoneNeeded => 0.0,
                    Status::Found => p.min_rpm?,
                    Status::NotReached => env.rpm_max,
                };
                Some((x(d.bit_md_m), y))
            })
            .collect();
        let mut s = series(format!("simulated: {}", pattern_short(pat)), pts, k);
        s.markers = true;
        speed.series.push(s);
    }
    let names: Vec<String> = first
        .map(|d| d.concepts.iter().map(|c| c.name.clone()).collect())
        .unwrap_or_default();
    let mut failing = Vec::new();
    for (k, name) in names.iter().enumerate() {
        let pts: Vec<(f64, f64)> = env
            .depths
            .iter()
            .filter_map(|d| {
                let c = d.concepts.iter().find(|c| &c.name == name)?;
                if !c.torsion_pass {
                    failing.push((x(d.bit_md_m), c.deliverable_rpm));
                }
                Some((x(d.bit_md_m), c.deliverable_rpm))
            })
            .collect();
        let mut s = series(format!("{name}: deliverable"), pts, 3 + k % 3);
        s.dashed = true;
        speed.series.push(s);
    }
    if !failing.is_empty() {
        let mut s = series("torsional check fails", failing, 1);
        s.points_only = true;
        speed.series.push(s);
    }

    let heave_unit = unit(Q::Displacement, units);
    let h = |v: f64| v / heave_unit.si;
    let mut heave = EnvelopeChart {
        id: "envelope-heave",
        title: "The operating envelope: heave limits against bit depth".into(),
        caption: format!(
            "The largest heave (crest to trough) at the study's {:.0} s period without an axial slip: without rotation and for each concept at its deliverable speed (its fallback where it cannot turn the string); the heave at which the bottom-hole pressure leaves the window (any pattern) caps them all. The dashed line is the study's heave.",
            env.heave_period_s
        ),
        x_label,
        y_label: format!("heave [{}]", heave_unit.symbol),
        series: Vec::new(),
        bands: Vec::new(),
        band_label: None,
        hlines: vec![(h(env.heave_height_m), "study heave".into())],
    };
    let mut none = series(
        "no rotation",
        env.depths
            .iter()
            .map(|d| (x(d.bit_md_m), h(d.no_rotation_max_heave_m)))
            .collect(),
        6,
    );
    none.markers = true;
    heave.series.push(none);
    for (k, name) in names.iter().enumerate() {
        let pts = env
            .depths
            .iter()
            .filter_map(|d| {
                let c = d.concepts.iter().find(|c| &c.name == name)?;
                Some((x(d.bit_md_m), h(c.max_heave_m)))
            })
            .collect();
        let mut s = series(name.clone(), pts, 3 + k % 3);
        s.markers = true;
        heave.series.push(s);
    }
    let bhp: Vec<(f64, f64)> = env
        .depths
        .iter()
        .filter_map(|d| d.bhp_limit_heave_m.map(|v| (x(d.bit_md_m), h(v))))
        .collect();
    if !bhp.is_empty() {
        let mut s = series("BHP leaves the window", bhp, 1);
        s.dashed = true;
        heave.series.push(s);
    }
    vec![speed, heave]
}

/// The palette of the report's charts (Okabe–Ito, colour-blind-safe).
const PALETTE: [RGBColor; 7] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(90, 90, 90),
];

/// Width and height of a panel [px] (as the report's charts).
pub const SIZE: (u32, u32) = (720, 440);

/// Tick labels without float noise ("4000", "2.5").
fn tick(v: f64) -> String {
    let a = v.abs();
    let s = if a >= 100.0 || a == 0.0 {
        format!("{v:.0}")
    } else if a >= 10.0 {
        format!("{v:.1}")
    } else {
        format!("{v:.2}")
    };
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

fn range(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    values.filter(|v| v.is_finite()).fold(None, |a, v| match a {
        None => Some((v, v)),
        Some((lo, hi)) => Some((lo.min(v), hi.max(v))),
    })
}

impl EnvelopeChart {
    /// Draw the panel as SVG (text left to the viewer's `sans-serif`).
    pub fn svg(&self) -> Result<String, String> {
        let xs = range(
            self.series
                .iter()
                .flat_map(|s| s.points.iter().map(|p| p.0))
                .chain(self.bands.iter().flat_map(|b| [b.x.0, b.x.1])),
        );
        let ys = range(
            self.series
                .iter()
                .flat_map(|s| s.points.iter().map(|p| p.1))
                .chain(self.bands.iter().flat_map(|b| [b.y.0, b.y.1]))
                .chain(self.hlines.iter().map(|h| h.0)),
        );
        let ((x0, x1), (_, y1)) = match (xs, ys) {
            (Some(x), Some(y)) => (x, y),
            _ => ((0.0, 1.0), (0.0, 1.0)),
        };
        let dx = ((x1 - x0) * 0.03).max(1.0);
        let (x0, x1) = (x0 - dx, x1 + dx);
        // headroom above the data for the legend in the upper left
        let rows = self.series.len() + usize::from(!self.bands.is_empty());
        let y1 = if y1 > 0.0 {
            y1 * (1.08 + 0.05 * rows as f64)
        } else {
            1.0
        };
        let err = |e: &dyn std::fmt::Display| e.to_string();
        let mut out = String::new();
        {
            let root = SVGBackend::with_string(&mut out, SIZE).into_drawing_area();
            root.fill(&WHITE).map_err(|e| err(&e))?;
            let mut chart = ChartBuilder::on(&root)
                .margin(12)
                .x_label_area_size(42)
                .y_label_area_size(64)
                .build_cartesian_2d(x0..x1, 0.0..y1)
                .map_err(|e| err(&e))?;
            let fx = |v: &f64| tick(*v);
            let fy = |v: &f64| tick(*v);
            chart
                .configure_mesh()
                .x_label_formatter(&fx)
                .y_label_formatter(&fy)
                .x_desc(self.x_label.as_str())
                .y_desc(self.y_label.as_str())
                .label_style(("sans-serif", 13))
                .axis_desc_style(("sans-serif", 14))
                .light_line_style(RGBColor(238, 238, 238))
                .bold_line_style(RGBColor(215, 215, 215))
                .draw()
                .map_err(|e| err(&e))?;
            let band_color = RGBColor(230, 159, 0).mix(0.25);
            let bands =
                chart
                    .draw_series(self.bands.iter().map(|b| {
                        Rectangle::new([(b.x.0, b.y.0), (b.x.1, b.y.1)], band_color.filled())
                    }))
                    .map_err(|e| err(&e))?;
            if let (Some(label), false) = (&self.band_label, self.bands.is_empty()) {
                bands.label(label.clone()).legend(move |(x, y)| {
                    Rectangle::new([(x, y - 5), (x + 18, y + 5)], band_color.filled())
                });
            }
            for (y, label) in &self.hlines {
                let grey = RGBColor(120, 120, 120);
                chart
                    .draw_series(DashedLineSeries::new(
                        vec![(x0, *y), (x1, *y)],
                        6,
                        4,
                        grey.stroke_width(1),
                    ))
                    .map_err(|e| err(&e))?;
                chart
                    .draw_series(std::iter::once(Text::new(
                        label.clone(),
                        (x0, *y),
                        ("sans-serif", 12).into_font().color(&grey),
                    )))
                    .map_err(|e| err(&e))?;
            }
            for s in &self.series {
                let color = PALETTE[s.color % PALETTE.len()];
                let pts: Vec<(f64, f64)> = s
                    .points
                    .iter()
                    .copied()
                    .filter(|p| p.0.is_finite() && p.1.is_finite())
                    .collect();
                if s.points_only {
                    let a = chart
                        .draw_series(pts.iter().map(|&p| Cross::new(p, 6, color.stroke_width(2))))
                        .map_err(|e| err(&e))?;
                    a.label(s.name.clone())
                        .legend(move |(x, y)| Cross::new((x + 9, y), 6, color.stroke_width(2)));
                    continue;
                }
                let style = color.stroke_width(2);
                let a = if s.dashed {
                    chart
                        .draw_series(DashedLineSeries::new(pts.clone(), 7, 5, style))
                        .map_err(|e| err(&e))?
                } else {
                    chart
                        .draw_series(LineSeries::new(pts.clone(), style))
                        .map_err(|e| err(&e))?
                };
                a.label(s.name.clone()).legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                });
                if s.markers {
                    chart
                        .draw_series(pts.iter().map(|&p| Circle::new(p, 3, color.filled())))
                        .map_err(|e| err(&e))?;
                }
            }
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::UpperLeft)
                .background_style(WHITE.mix(0.85))
                .border_style(RGBColor(200, 200, 200))
                .label_font(("sans-serif", 12))
                .draw()
                .map_err(|e| err(&e))?;
            root.present().map_err(|e| err(&e))?;
        }
        Ok(out)
    }
}

/// Both panels as one SVG document, the speed above the heave, with their titles.
pub fn svg_document(charts: &[EnvelopeChart]) -> Result<String, String> {
    let (w, h) = SIZE;
    let title_h = 28;
    let mut out = String::new();
    let total = charts.len() as u32 * (h + title_h);
    let _ = writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{total}" viewBox="0 0 {w} {total}">"#
    );
    for (k, c) in charts.iter().enumerate() {
        let y = k as u32 * (h + title_h);
        let title = c
            .title
            .replace('&', "&amp;")
            .replace('<', "&lt;")
            .replace('>', "&gt;");
        let _ = writeln!(
            out,
            r#"<text x="12" y="{}" font-family="sans-serif" font-size="15" font-weight="bold">{title}</text>"#,
            y + 19
        );
        let inner = c.svg()?;
        // nest the panel's own <svg> below its title
        let inner = inner.replacen("<svg ", &format!(r#"<svg x="0" y="{}" "#, y + title_h), 1);
        out.push_str(&inner);
        out.push('\n');
    }
    out.push_str("</svg>\n");
    Ok(out)
}

/// A depth as "3,281 ft" in `units` (for tables).
pub fn depth_cell(md: f64, units: UnitSystem) -> String {
    show(md, Q::Length, units)
}
