//! The PDM tool's section: the sized stack and its pumps, the search behind it, its
//! operating point and the catalogue motor's curves.

use minijinja::{context, Value};

use super::ConceptSection;
use crate::concepts::pdm_tool::Sizing;
use crate::concepts::{Concept, ConceptDetail};
use crate::present::document::{c, empty, num_col, text_col, Table};
use crate::present::text;
use crate::present::units::{self, Quantity as Q, UnitSystem};
use crate::report::chapters::{Content, Context};
use crate::report::plot::{Axes, Legend, Line, Plot};
use crate::results::MotorCurves;
use crate::units::RAD_PER_S_PER_RPM;

pub const SECTION: ConceptSection = ConceptSection {
    name: "pdm-tool",
    draws: |detail| matches!(detail, ConceptDetail::PdmTool(_)),
    own_id: true,
    build,
};

/// The PDM stack's output envelope (its torque limit, its power capacity T = P/ω, its speed
/// at full flow) with the operating point the mechanics requires, from `pdm_tool.sizing`.
fn operating_point(sizing: &Sizing, ax: Axes) -> Result<Option<String>, String> {
    let torque = sizing.output_torque_nm;
    let speed = sizing.output_rpm;
    let top = (sizing.required_rpm.max(speed) * 1.3).max(1.0);
    let omega = |rpm: f64| rpm * RAD_PER_S_PER_RPM;
    let tq = |v: f64| ax.v(v, Q::Torque);
    // power capacity: T = P / omega, from where it meets the torque limit
    let mut envelope: Vec<(f64, f64)> = (1..=60)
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
    envelope.push((speed, envelope.last().map_or(tq(torque), |p| p.1)));
    envelope.push((speed, 0.0));
    envelope.insert(0, (0.0, tq(torque)));
    Plot::new("Output speed [rpm]", ax.label("Output torque", Q::Torque))
        .line(Line::new(name, envelope, 0))
        .line(
            Line::new(
                "required (mechanics)",
                vec![(sizing.required_rpm, tq(sizing.required_torque_nm))],
                1,
            )
            .markers()
            .width(0),
        )
        .svg()
        .map(Some)
}

/// The catalogue motor (`pdm_motor`): torque vs differential pressure, and speed vs torque
/// at the chosen flow with the rated power, operating point and requirement marked.
fn motor_curves(m: &MotorCurves, ax: Axes) -> Result<(String, String), String> {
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
    let torque = Plot::new(
        ax.label("Differential pressure across one motor", Q::Pressure),
        ax.label("Motor torque", Q::Torque),
    )
    .line(Line::new(
        "torque T = T_op·dp/dp_op",
        m.curve
            .iter()
            .map(|pt| (p(pt.differential_pressure_pa), tq(pt.torque_nm)))
            .collect(),
        0,
    ))
    .line(
        Line::new(
            format!("operating point = operational limit ({})", point(&op)),
            vec![(p(op.differential_pressure_pa), tq(op.torque_nm))],
            2,
        )
        .width(0),
    )
    .line(
        Line::new(
            format!("required per motor ({})", point(&req)),
            vec![(p(req.differential_pressure_pa), tq(req.torque_nm))],
            1,
        )
        .width(0),
    )
    // the operating point sits on the operational limit; the maximum is the line
    .vline(
        p(m.maximum_pressure_pa),
        format!("maximum {}", ax.show(m.maximum_pressure_pa, Q::Pressure)),
    )
    .hline(
        tq(m.maximum_torque_nm),
        format!(
            " maximum torque {}",
            ax.show(m.maximum_torque_nm, Q::Torque)
        ),
    )
    .legend(Legend::LowerRight);
    let top_rpm = 1.3 * req.rpm.max(op.rpm);
    let power_curve: Vec<(f64, f64)> = (1..=40)
        .map(|k| m.maximum_torque_nm * k as f64 / 40.0)
        .map(|t| (tq(t), m.operational_power_w / t / RAD_PER_S_PER_RPM))
        .filter(|pt| pt.1 <= top_rpm)
        .collect();
    let speed = Plot::new(ax.label("Motor torque", Q::Torque), "Motor speed [rpm]")
        .line(Line::new(
            format!("speed at {}", ax.show(op.flow_m3_s, Q::Flow)),
            m.curve
                .iter()
                .map(|pt| (tq(pt.torque_nm), pt.rpm))
                .collect(),
            0,
        ))
        .line(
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
        )
        .line(
            Line::new(
                format!("operating point ({:.1} rpm)", op.rpm),
                vec![(tq(op.torque_nm), op.rpm)],
                2,
            )
            .width(0),
        )
        .line(
            Line::new(
                format!("required per motor ({:.1} rpm)", req.rpm),
                vec![(tq(req.torque_nm), req.rpm)],
                1,
            )
            .width(0),
        )
        .vline(
            tq(m.maximum_torque_nm),
            format!("maximum {}", ax.show(m.maximum_torque_nm, Q::Torque)),
        )
        .y_max(Some(top_rpm))
        .legend(Legend::LowerLeft);
    Ok((torque.svg()?, speed.svg()?))
}

fn motor_table(cx: &Context, pm: &MotorCurves) -> Table {
    let mut tb = Table::new(
        "pdm-motor",
        Vec::new(),
        vec![
            text_col("Point"),
            num_col(cx.header("Differential pressure", Q::Pressure)),
            num_col(cx.header("Torque", Q::Torque)),
            num_col("Speed [rpm]"),
            num_col(cx.header("Power", Q::Power)),
            num_col(cx.header("Flow", Q::Flow)),
        ],
    );
    for (name, p) in [
        ("Operating point (concept model)", &pm.operating),
        ("Required per motor (string)", &pm.required),
    ] {
        tb.push(vec![
            c(name),
            c(cx.number(p.differential_pressure_pa, Q::Pressure)),
            c(cx.number(p.torque_nm, Q::Torque)),
            c(units::fixed(p.rpm, 1)),
            c(cx.number(p.power_w, Q::Power)),
            c(cx.number(p.flow_m3_s, Q::Flow)),
        ]);
    }
    tb.push(vec![
        c("Operational limit (continuous)"),
        c(cx.number(pm.operational_pressure_pa, Q::Pressure)),
        c(cx.number(pm.operational_torque_nm, Q::Torque)),
        empty(),
        c(cx.number(pm.operational_power_w, Q::Power)),
        c(format!(
            "{}–{}",
            cx.number(pm.flow_min_m3_s, Q::Flow),
            cx.number(pm.flow_max_m3_s, Q::Flow)
        )),
    ]);
    tb.push(vec![
        c("Maximum (short time)"),
        c(cx.number(pm.maximum_pressure_pa, Q::Pressure)),
        c(cx.number(pm.maximum_torque_nm, Q::Torque)),
        empty(),
        empty(),
        empty(),
    ]);
    tb
}

fn build(cx: &Context, concept: &Concept, content: &mut Content) -> Result<Value, String> {
    let r = cx.result;
    let ConceptDetail::PdmTool(pdm) = &concept.detail else {
        return Err(format!("{}: not a PDM tool", concept.name));
    };
    let sz = &pdm.sizing;
    let ax = cx.axes();
    content.chart("pdm-operating-point", operating_point(sz, ax))?;
    content.key_values(
        "pdm-sizing",
        vec![
            (
                "Motors",
                format!(
                    "{} × {} in {}, gear {}:1 (efficiency {})",
                    sz.motors,
                    sz.motor,
                    sz.arrangement.as_str(),
                    units::fixed(sz.gear_ratio, 2),
                    cx.prose(sz.gear_efficiency, Q::Fraction)
                ),
            ),
            ("Output torque", cx.decimals(sz.output_torque_nm, Q::Torque)),
            ("Output speed", cx.decimals(sz.output_rpm, Q::Rpm)),
            (
                "Rated power after the gear",
                cx.decimals(sz.power_capacity_w, Q::Power),
            ),
            (
                "Power at the operating point",
                cx.decimals(sz.power_w, Q::Power),
            ),
            (
                "Required (torque, speed, power)",
                format!(
                    "{}, {}, {}",
                    cx.decimals(sz.required_torque_nm, Q::Torque),
                    cx.decimals(sz.required_rpm, Q::Rpm),
                    cx.decimals(sz.required_power_w, Q::Power)
                ),
            ),
            ("Flow per motor", cx.decimals(sz.motor_flow_m3_s, Q::Flow)),
            (
                "Flow through the tool",
                cx.decimals(sz.total_flow_m3_s, Q::Flow),
            ),
            (
                "Pumps",
                format!(
                    "{} × {}, liner {}, {} spm",
                    sz.pumps,
                    sz.pump,
                    cx.decimals(sz.liner_m, Q::Diameter),
                    units::fixed(sz.spm, 0)
                ),
            ),
            ("Pump flow", cx.decimals(sz.pump_flow_m3_s, Q::Flow)),
            (
                "Standpipe pressure (tool and circulating system)",
                cx.decimals(sz.standpipe_pressure_pa, Q::Pressure),
            ),
            (
                "Binding check",
                format!(
                    "{} ({})",
                    text::check_label(sz.limiting_factor),
                    text::margin(sz.min_margin)
                ),
            ),
            ("Runs of the tool per trip", pdm.runs_per_trip.to_string()),
        ],
    );
    content.equation_plain(
        "eq-7-1-1",
        "7.1.1",
        "T = T_\"op\" (Delta p) / (Delta p_\"op\"), quad n = k Q (1 - d (Delta p) / (Delta p_\"op\"))",
        "<i>T</i> = <i>T</i><sub>op</sub>·Δ<i>p</i>/Δ<i>p</i><sub>op</sub>,&emsp;<i>n</i> = <i>kQ</i>(1 − <i>d</i>·Δ<i>p</i>/Δ<i>p</i><sub>op</sub>)",
    );
    let motor = match &r.pdm_motor {
        Some(pm) => {
            let (torque, speed) = motor_curves(pm, ax)?;
            content.chart("pdm-motor-torque", Ok(Some(torque)))?;
            content.chart("pdm-motor-speed", Ok(Some(speed)))?;
            content.table(motor_table(cx, pm));
            // no-load speed per volume: rad/m³ as revolutions per gallon or per litre
            let (volume, per) = match cx.units {
                UnitSystem::Oilfield => (crate::units::M3_PER_GAL, "gal"),
                UnitSystem::Si | UnitSystem::Metric => (1e-3, "l"),
            };
            Some(context! {
                arrangement => pm.arrangement.as_str(),
                revolutions_per_volume => pm.speed_per_flow_rad_per_m3 / std::f64::consts::TAU * volume,
                per => per,
                stack => format!(
                    "{} x {} ({}, gear {:.2}:1)",
                    pm.motors,
                    pm.motor,
                    pm.arrangement.as_str(),
                    pm.gear_ratio
                ),
            })
        }
        None => {
            content.chart("pdm-motor-torque", Ok(None))?;
            content.chart("pdm-motor-speed", Ok(None))?;
            content.absent("pdm-motor");
            None
        }
    };
    Ok(context! {
        arrangement => sz.arrangement.as_str(),
        search_failure => pdm
            .search
            .as_ref()
            .and_then(|s| s.failure.as_ref())
            .map(|f| text::search_failure(f, cx.units)),
        warnings => sz
            .warnings
            .iter()
            .map(|w| text::sizing_warning(w, cx.units))
            .collect::<Vec<_>>(),
        motor => motor,
    })
}
