//! Axial stick-slip: the critical displacement, the heave windows, the twist and the
//! minimum speed, the length and wave sweeps, and the drag that rotation removes.

use minijinja::context;

use super::{math_parts, Chapter, Content, Context, Part};
use crate::mechanics::{LengthRow, WaveSweep};
use crate::present::document::{c, num_col, Table};
use crate::present::units::{self, Quantity as Q};
use crate::present::{tables, text};
use crate::report::plot::{Axes, Line, Plot};

pub const CHAPTER: Chapter = Chapter {
    name: "axial",
    part: Part::Body,
    template: include_str!("../../../templates/chapters/axial.md.j2"),
    includes: &[],
    build,
};

/// A sweep quantity against the string length in the display unit.
pub fn length_series(
    rows: &[LengthRow],
    ax: Axes,
    f: impl Fn(&LengthRow) -> Option<f64>,
) -> Vec<(f64, f64)> {
    rows.iter()
        .filter_map(|r| f(r).map(|v| (ax.length_ft(r.length_ft), v)))
        .collect()
}

fn equations(cx: &Context, content: &mut Content) {
    let m = &cx.result.mechanics;
    let k = cx.decimals(m.axial_stiffness_n_per_m, Q::Stiffness);
    content.equation(
        "eq-5-13",
        "5.13",
        math_parts(&[(
            "k = (E A) / L_0 = (E pi (\"OD\"^2 - \"ID\"^2)) / (4 L_0) =",
            Some(k.clone()),
        )]),
        math_parts(&[(
            "<i>k</i> = <i>EA</i>/<i>L</i><sub>0</sub> = <i>Eπ</i>(OD² − ID²)/(4<i>L</i><sub>0</sub>) = ",
            Some(k.clone()),
        )]),
    );
    let drag = cx.decimals(m.total_drag_n, Q::Force);
    let xc = cx.decimals(m.critical_displacement_m, Q::Displacement);
    content.equation(
        "eq-5-17",
        "5.17",
        math_parts(&[
            (
                "x_\"crit\" = (sum_(i=1)^n R_i) / k = mu / k sum_(i=1)^n |N_i| = (",
                Some(drag.clone()),
            ),
            (") / (", Some(k.clone())),
            (") =", Some(xc.clone())),
        ]),
        math_parts(&[
            (
                "<i>x</i><sub>crit</sub> = Σ<i>R</i><sub><i>i</i></sub>/<i>k</i> = (<i>μ</i>/<i>k</i>)·Σ|<i>N</i><sub><i>i</i></sub>| = ",
                Some(drag),
            ),
            (" / ", Some(k)),
            (" = ", Some(xc)),
        ]),
    );
    let xt = cx.decimals(m.critical_displacement_torque_method_m, Q::Displacement);
    content.equation(
        "eq-5-21",
        "5.21",
        math_parts(&[(
            "x_\"crit\" = M_s / (k r) = (M_s L_0) / (E A r) =",
            Some(xt.clone()),
        )]),
        math_parts(&[(
            "<i>x</i><sub>crit</sub> = <i>M</i><sub>s</sub>/(<i>kr</i>) = <i>M</i><sub>s</sub><i>L</i><sub>0</sub>/(<i>EAr</i>) = ",
            Some(xt),
        )]),
    );
    content.equation_plain(
        "eq-5-22",
        "5.22",
        "Y(t) = A sin(omega t + phi), quad omega = (2 pi) / T_\"wave\"",
        "<i>Y</i>(<i>t</i>) = <i>A</i> sin(<i>ωt</i> + <i>φ</i>),&emsp;<i>ω</i> = 2π/<i>T</i><sub>wave</sub>",
    );
    content.equation_plain(
        "eq-windows-exact",
        "exact",
        "T_1 = (2 arcsin(x_\"crit\" \\/ 2A)) / omega, quad T_2 = (pi - arcsin(1 - 2 x_\"crit\" \\/ A) - arcsin(1 - x_\"crit\" \\/ A)) / omega",
        "<i>T</i><sub>1</sub> = 2 arcsin(<i>x</i><sub>crit</sub>/2<i>A</i>)/<i>ω</i>,&emsp;<i>T</i><sub>2</sub> = [π − arcsin(1 − 2<i>x</i><sub>crit</sub>/<i>A</i>) − arcsin(1 − <i>x</i><sub>crit</sub>/<i>A</i>)]/<i>ω</i>",
    );
    let twist = format!(
        "{} = {} turns",
        cx.decimals(m.twist_rad, Q::Angle),
        units::fixed(m.twist_rad / std::f64::consts::TAU, 2)
    );
    content.equation(
        "eq-5-28",
        "5.28",
        math_parts(&[(
            "theta = integral_0^\"TD\" (T(x)) / (J(x) G(x)) dif x = sum_(i=1)^n (Delta L dot T_i) / (J_k dot G) =",
            Some(twist.clone()),
        )]),
        math_parts(&[(
            "<i>θ</i> = ∫<sub>0</sub><sup>TD</sup> <i>T</i>(<i>x</i>)/(<i>J</i>(<i>x</i>)<i>G</i>(<i>x</i>)) d<i>x</i> = Σ Δ<i>L</i>·<i>T</i><sub><i>i</i></sub>/(<i>J</i><sub><i>k</i></sub><i>G</i>) = ",
            Some(twist),
        )]),
    );
    let f = units::fixed(m.restore_fraction, 4);
    let rpm = cx.optional(m.windows.t1.min_rpm, Q::Rpm);
    content.equation(
        "eq-5-30",
        "5.30",
        math_parts(&[
            (
                "\"RPM\" > f dot (theta / (2 pi)) dot 60 / t_\"as,min\" =",
                Some(rpm.clone()),
            ),
            (", quad f =", Some(f.clone())),
        ]),
        math_parts(&[
            (
                "RPM > <i>f</i>·(<i>θ</i>/2π)·60/<i>t</i><sub>as,min</sub> = ",
                Some(rpm),
            ),
            (",&emsp;<i>f</i> = ", Some(f)),
        ]),
    );
}

fn heave_chart(cx: &Context) -> Result<Option<String>, String> {
    let ax = cx.axes();
    let h = &cx.result.heave;
    let d = |m: f64| ax.v(m, Q::Displacement);
    let mut plot = Plot::new("Time [s]", ax.label("Heave", Q::Displacement))
        .line(
            Line::new(
                "rig heave Y(t)",
                h.samples
                    .iter()
                    .map(|s| (s.time_s, d(s.displacement_m)))
                    .collect(),
                6,
            )
            .width(1),
        )
        .hline(d(h.amplitude_m), "A")
        .hline(-d(h.amplitude_m), "-A")
        .hline(d(h.amplitude_m - h.critical_displacement_m), "A - x_crit")
        .free_y();
    for (k, w) in h.windows.iter().enumerate() {
        let mut pts: Vec<(f64, f64)> = h
            .samples
            .iter()
            .filter(|s| s.time_s > w.start_s && s.time_s < w.end_s)
            .map(|s| (s.time_s, d(s.displacement_m)))
            .collect();
        pts.insert(0, (w.start_s, d(w.start_m)));
        pts.push((w.end_s, d(w.end_m)));
        let label = format!(
            "{} = {:.2} s",
            text::window_label(w.window),
            w.end_s - w.start_s
        );
        plot = plot.line(Line::new(label, pts, k).width(4)).line(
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
    plot.svg().map(Some)
}

fn sweep_charts(cx: &Context, content: &mut Content) -> Result<(), String> {
    let r = cx.result;
    let ax = cx.axes();
    let d = |m: f64| ax.v(m, Q::Displacement);
    let s = &r.length_sweep;
    let amp = r.mechanics.heave_height_m / 2.0;
    let length = ax.label("String length", Q::Length);
    let xcrit = Plot::new(&length, ax.label("x_crit", Q::Displacement))
        .line(
            Line::new(
                "x_crit",
                length_series(s, ax, |r| Some(d(r.critical_displacement_m))),
                0,
            )
            .markers(),
        )
        .hline(d(amp), "amplitude A")
        .hline(d(2.0 * amp), "height 2A");
    content.chart("xcrit-length", xcrit.svg().map(Some))?;
    let windows = Plot::new(&length, "Window [s]").lines([
        Line::new(
            "T1 exact",
            length_series(s, ax, |r| r.windows_exact.t1.duration_s),
            0,
        )
        .markers(),
        Line::new(
            "T2 exact",
            length_series(s, ax, |r| r.windows_exact.t2.duration_s),
            1,
        )
        .markers(),
        Line::new(
            "T1 thesis grid",
            length_series(s, ax, |r| r.windows_thesis_grid.t1.duration_s),
            0,
        )
        .dashed(),
        Line::new(
            "T2 thesis grid",
            length_series(s, ax, |r| r.windows_thesis_grid.t2.duration_s),
            1,
        )
        .dashed(),
    ]);
    content.chart("windows-length", windows.svg().map(Some))?;
    let rpm = Plot::new(&length, "Minimum speed [rpm]").lines([
        Line::new(
            "RPM1 (T1)",
            length_series(s, ax, |r| r.windows.t1.min_rpm),
            0,
        )
        .markers(),
        Line::new(
            "RPM2 (T2)",
            length_series(s, ax, |r| r.windows.t2.min_rpm),
            1,
        )
        .markers(),
        Line::new(
            "RPM1 thesis grid",
            length_series(s, ax, |r| r.windows_thesis_grid.t1.min_rpm),
            0,
        )
        .dashed(),
    ]);
    content.chart("rpm-length", rpm.svg().map(Some))?;
    let twist = Plot::new(&length, "Twist [rad]")
        .line(Line::new("twist", length_series(s, ax, |r| Some(r.twist_rad)), 2).markers());
    content.chart("twist-length", twist.svg().map(Some))?;
    let wave_name = |w: &WaveSweep| {
        format!(
            "{} / {}",
            cx.prose(w.height_m, Q::Displacement),
            cx.prose(w.period_s, Q::Time)
        )
    };
    let waves = |f: fn(&LengthRow) -> Option<f64>| -> Vec<Line> {
        r.wave_sweeps
            .iter()
            .enumerate()
            .map(|(k, w)| Line::new(wave_name(w), length_series(&w.rows, ax, f), k).markers())
            .collect()
    };
    let rpm_waves = Plot::new(&length, "RPM1 [rpm]").lines(waves(|r| r.windows.t1.min_rpm));
    content.chart("rpm-waves", rpm_waves.svg().map(Some))?;
    let t1_waves = Plot::new(&length, "T1 [s]").lines(waves(|r| r.windows.t1.duration_s));
    content.chart("t1-waves", t1_waves.svg().map(Some))?;
    let drag = Plot::new("Top-drive speed [rpm]", "Axial drag reduction [%]")
        .line(Line::new(
            "reduction",
            r.mechanics
                .drag_reduction_curve
                .iter()
                .map(|p| (p.rpm, p.reduction * 100.0))
                .collect(),
            0,
        ))
        .vline(100.0, "100 rpm");
    content.chart("drag-reduction", drag.svg().map(Some))
}

fn build(cx: &Context) -> Result<Content, String> {
    let m = &cx.result.mechanics;
    let mut content = Content::new();
    equations(cx, &mut content);
    content.chart("heave", heave_chart(cx))?;
    sweep_charts(cx, &mut content)?;
    content.table(tables::windows(m));
    let mut drag = Table::new(
        "drag-reduction",
        Vec::new(),
        vec![
            num_col("Top-drive speed [rpm]"),
            num_col("Axial drag removed [%]"),
        ],
    );
    for p in m
        .drag_reduction_curve
        .iter()
        .filter(|p| (p.rpm / 50.0 - (p.rpm / 50.0).round()).abs() < 1e-9)
    {
        drag.push(vec![
            c(units::fixed(p.rpm, 0)),
            c(units::fixed(p.reduction * 100.0, 1)),
        ]);
    }
    content.table(drag);
    Ok(content.with_values(context! {
        window_method => text::window_method(m.window_method),
    }))
}
