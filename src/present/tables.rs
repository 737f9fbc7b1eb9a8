//! Tables the command line and the report both show, built once as [`document::Table`]s
//! (a concept's checks, the rotating IRN's connection, the heave windows, the length sweep,
//! the operating envelope's requirement, concepts and operability),
//! and the plain-text writer the command line prints them with: a table reads the same in
//! the terminal, the HTML and the PDF.

use crate::concepts::rotating_irn::Step;
use crate::concepts::Check;
use crate::mechanics::{LengthRow, MechanicsResult};
use crate::present::document::{
    self, c, empty, num_col, row, text_col, verdict, wrap_col, Align, Inline, RowKind, Table,
};
use crate::present::units::{self, Quantity as Q, UnitSystem};
use crate::present::{operating_envelope, text};
use crate::results::operating_envelope::{OperatingEnvelope, PressureCheck};

/// Each requirement against its capacity, with the margin (capacity / requirement − 1) and
/// whether it passes; a failed check's row is marked.
pub fn checks(checks: &[Check], units: UnitSystem) -> Table {
    let mut tb = Table::new(
        "checks",
        Vec::new(),
        vec![
            text_col("Check"),
            num_col("Requirement"),
            num_col("Capacity"),
            num_col("Margin"),
            num_col("Passes"),
        ],
    );
    for k in checks {
        let q = text::check_quantity(k.kind);
        let mut r = row(vec![
            c(text::check_label(k.kind)),
            c(units::grouped(k.requirement, q, units)),
            c(units::grouped(k.capacity, q, units)),
            c(text::margin(k.margin)),
            verdict(k.pass),
        ]);
        if !k.pass {
            r.kind = RowKind::Fail;
        }
        tb.push_row(r);
    }
    tb
}

/// The rotating IRN's connection step by step: the top drive's and the RKB's speed, how
/// long each step takes and what it adds.
pub fn irn_sequence(sequence: &[Step]) -> Table {
    let mut tb = Table::new(
        "irn-sequence",
        Vec::new(),
        vec![
            wrap_col("Step"),
            num_col("Top drive [rpm]"),
            num_col("RKB [rpm]"),
            num_col("Duration [s]"),
            num_col("Added [s]"),
        ],
    );
    for step in sequence {
        tb.push(vec![
            c(text::irn_step(step.step)),
            c(step
                .top_drive_rpm
                .map_or("–".into(), |v| units::fixed(v, 0))),
            c(units::fixed(step.rkb_rpm, 0)),
            c(step
                .duration_s
                .map_or("as today".into(), |v| units::fixed(v, 1))),
            c(units::fixed(step.added_s, 1)),
        ]);
    }
    tb
}

/// A window's length [s] with three decimals, or "unbounded" (the BHA never sticks that long).
fn window_seconds(v: Option<f64>) -> String {
    v.map_or("unbounded".into(), |v| units::fixed(v, 3))
}

/// A minimum speed [rpm] in whole rpm, or "none required" (an unbounded window).
fn window_rpm(v: Option<f64>) -> String {
    v.map_or("none required".into(), |v| units::fixed(v, 0))
}

/// The critical windows T1 and T2 and the minimum speed each asks for (eq. 5.30), each by
/// the exact solution and then by the thesis's grid search.
pub fn windows(m: &MechanicsResult) -> Table {
    let mut tb = Table::new(
        "windows",
        Vec::new(),
        vec![
            text_col("Window"),
            text_col("Method"),
            num_col("Length [s]"),
            num_col("Minimum speed [rpm]"),
        ],
    );
    for (window, exact, grid) in [
        (
            "T1 (fastest, across mean sea level)",
            &m.windows_exact.t1,
            &m.windows_thesis_grid.t1,
        ),
        (
            "T2 (slowest, over a crest)",
            &m.windows_exact.t2,
            &m.windows_thesis_grid.t2,
        ),
    ] {
        tb.push(vec![
            c(window),
            c("exact"),
            c(window_seconds(exact.duration_s)),
            c(window_rpm(exact.min_rpm)),
        ]);
        tb.push(vec![
            empty(),
            c("thesis grid"),
            c(window_seconds(grid.duration_s)),
            c(window_rpm(grid.min_rpm)),
        ]);
    }
    tb
}

/// The mechanics over the string lengths of a sweep (thesis Table 5 and Fig. 18): each
/// length in both unit systems, x_crit, the windows and minimum speeds by the study's
/// window method, and RPM1 by the thesis's grid beside them.
pub fn length_sweep(rows: &[LengthRow], system: UnitSystem) -> Table {
    let other = units::secondary(system);
    let mut tb = Table::new(
        "length-sweep",
        Vec::new(),
        vec![
            num_col(format!("Length [{}]", symbol(system, Q::Length))),
            num_col(format!("[{}]", symbol(other, Q::Length))),
            num_col(format!("x_crit [{}]", symbol(system, Q::Displacement))),
            num_col("T1 [s]"),
            num_col("T2 [s]"),
            num_col("Twist [rad]"),
            num_col("RPM1"),
            num_col("RPM2"),
            num_col("RPM1 thesis grid"),
        ],
    );
    for r in rows {
        // a sweep's lengths as the thesis's Table 5 lists them, without a separator
        tb.push(vec![
            c(units::number(r.length_m, Q::Length, system)),
            c(units::number(r.length_m, Q::Length, other)),
            c(number(system, r.critical_displacement_m, Q::Displacement)),
            c(window_seconds(r.windows.t1.duration_s)),
            c(window_seconds(r.windows.t2.duration_s)),
            c(units::fixed(r.twist_rad, 2)),
            c(window_rpm(r.windows.t1.min_rpm)),
            c(window_rpm(r.windows.t2.min_rpm)),
            c(window_rpm(r.windows_thesis_grid.t1.min_rpm)),
        ]);
    }
    tb
}

/// A number in the unit of `q` with the table's decimals and thousands grouped, or "–".
fn number(system: UnitSystem, v: f64, q: Q) -> String {
    if v.is_finite() {
        units::group(&units::number(v, q, system))
    } else {
        "–".into()
    }
}

/// The symbol of `q`'s unit in `system`, for a column header.
fn symbol(system: UnitSystem, q: Q) -> &'static str {
    units::unit(q, system).symbol
}

/// The requirement per bit depth: eq. 5.30, the simulated speed per pattern, the
/// resonance bands, the heave limits without rotation and of the bottom-hole pressure.
pub fn envelope_requirement(env: &OperatingEnvelope, system: UnitSystem) -> Table {
    let patterns = env.rotating_patterns();
    let mut columns = vec![
        text_col(&format!("Bit depth [{}]", symbol(system, Q::Length))),
        num_col("Eq. 5.30 (thesis)"),
    ];
    for p in &patterns {
        columns.push(num_col(format!(
            "Simulated: {}",
            operating_envelope::pattern_short(p)
        )));
    }
    columns.push(wrap_col(&format!(
        "Resonance bands (f_e = {})",
        env.excitations_per_rotation
    )));
    columns.push(num_col(format!(
        "No-rotation heave limit [{}]",
        symbol(system, Q::Displacement)
    )));
    columns.push(num_col(format!(
        "BHP heave limit [{}]",
        symbol(system, Q::Displacement)
    )));
    let mut tb = Table::new("envelope-requirement", Vec::new(), columns);
    for d in &env.depths {
        let mut row = vec![
            c(number(system, d.bit_md_m, Q::Length)),
            c(d.quasi_static_rpm
                .map_or_else(|| "none needed".into(), |r| format!("{r:.0} rpm"))),
        ];
        for p in &patterns {
            row.push(c(d
                .patterns
                .iter()
                .find(|q| q.name == p.name())
                .map(|q| operating_envelope::requirement_cell(q.status, q.min_rpm, env.rpm_max))
                .unwrap_or_default()));
        }
        row.push(c(operating_envelope::bands_cell(&d.resonance_bands_rpm)));
        row.push(c(format!(
            "{}{}",
            if d.no_rotation_heave_limit_capped {
                "≥ "
            } else {
                ""
            },
            number(system, d.no_rotation_max_heave_m, Q::Displacement)
        )));
        row.push(c(match (&env.pressure_check, d.bhp_limit_heave_m) {
            (PressureCheck::NoWindow, _) => "no window".to_string(),
            (_, Some(h)) => number(system, h, Q::Displacement),
            (_, None) => "none".to_string(),
        }));
        tb.push(row);
    }
    tb
}

/// Each concept at each depth: its speed against the requirement, torsion, heave limit.
pub fn envelope_concepts(env: &OperatingEnvelope, system: UnitSystem) -> Table {
    let columns = vec![
        text_col(&format!("Bit depth [{}]", symbol(system, Q::Length))),
        text_col("Concept"),
        num_col("Deliverable [rpm]"),
        text_col("Meets the requirement"),
        num_col("Bit stuck [%]"),
        num_col("Peak bit [rpm]"),
        num_col(format!(
            "Peak torque / make-up [{}]",
            symbol(system, Q::Torque)
        )),
        num_col(format!("Heave limit [{}]", symbol(system, Q::Displacement))),
        text_col("Limited by"),
        num_col("Operable [%]"),
        num_col("Eq. 5.30 [%]"),
    ];
    let mut tb = Table::new("envelope-concepts", Vec::new(), columns);
    for d in &env.depths {
        for k in &d.concepts {
            tb.push(vec![
                c(number(system, d.bit_md_m, Q::Length)),
                c(k.name.clone()),
                c(format!("{:.0}", k.deliverable_rpm)),
                c(if k.meets_requirement { "yes" } else { "no" }),
                c(k.bit_stuck_share
                    .map_or_else(|| "–".into(), |s| format!("{:.0}", s * 100.0))),
                c(k.peak_bit_rpm
                    .map_or_else(|| "–".into(), |r| format!("{r:.0}"))),
                c(k.peak_torque_nm.map_or_else(
                    || "–".into(),
                    |q| {
                        format!(
                            "{} / {}",
                            number(system, q, Q::Torque),
                            number(system, k.make_up_torque_nm, Q::Torque)
                        )
                    },
                )),
                c(format!(
                    "{}{}",
                    if k.heave_limit_capped { "≥ " } else { "" },
                    number(system, k.max_heave_m, Q::Displacement)
                )),
                c(operating_envelope::limited_by_label(k.limited_by)),
                c(format!("{:.1}", k.operability * 100.0)),
                c(format!("{:.1}", k.operability_eq530 * 100.0)),
            ]);
        }
    }
    tb
}

/// Operability over a trip and a well on the envelope, beside eq. 5.30's.
pub fn envelope_operability(env: &OperatingEnvelope) -> Table {
    let o = &env.operability;
    let columns = vec![
        text_col(""),
        num_col("Trip [%]"),
        num_col("Trip, eq. 5.30 [%]"),
        num_col("Well [%]"),
        num_col("Well, eq. 5.30 [%]"),
        num_col("Stick-slip events per well"),
        text_col("Used on"),
    ];
    let pct = |v: f64| format!("{:.1}", v * 100.0);
    let mut tb = Table::new("envelope-operability", Vec::new(), columns);
    tb.push(vec![
        c("No rotation (today's practice)"),
        c(pct(o.no_rotation.trip)),
        c(pct(o.no_rotation.trip_eq530)),
        c(pct(o.no_rotation.well)),
        c(pct(o.no_rotation.well_eq530)),
        c(format!("{:.1}", o.no_rotation.events_per_well)),
        c("–"),
    ]);
    for k in &o.concepts {
        tb.push(vec![
            c(k.name.clone()),
            c(pct(k.shares.trip)),
            c(pct(k.shares.trip_eq530)),
            c(pct(k.shares.well)),
            c(pct(k.shares.well_eq530)),
            c(format!("{:.1}", k.shares.events_per_well)),
            c(match (k.on_drilling, k.on_trips) {
                (true, true) => "drilling and trips",
                (true, false) => "drilling connections",
                (false, true) => "trips",
                (false, false) => "nowhere",
            }),
        ]);
    }
    tb
}

/// The plain text of inlines: what a reader of the page reads, without the markup.
pub fn inline_text(list: &[Inline]) -> String {
    let mut out = String::new();
    for i in list {
        match i {
            Inline::Text(t) | Inline::Code(t) => out.push_str(t),
            Inline::Strong(v) | Inline::Emph(v) => out.push_str(&inline_text(v)),
            Inline::Span { content, .. } => out.push_str(&inline_text(content)),
            Inline::Math(m) => {
                for p in &m.typst {
                    if let document::MathPart::Value(v) = p {
                        out.push_str(v);
                    }
                }
            }
            Inline::Ref(id) => out.push_str(id),
            Inline::Cite(key) => out.push_str(document::reference(key).map_or(*key, |r| r.short)),
            Inline::Widget(_) => {}
        }
    }
    out
}

/// A table as aligned text for a terminal: a header line, a rule, one line per row (the
/// page's on-screen-only columns and rows left out); text columns left-aligned, numbers
/// right-aligned.
pub fn text(table: &Table) -> String {
    let keep: Vec<usize> = (0..table.columns.len())
        .filter(|k| !table.columns[*k].screen_only)
        .collect();
    let header: Vec<String> = keep
        .iter()
        .map(|k| inline_text(&table.columns[*k].header))
        .collect();
    let rows: Vec<Vec<String>> = table
        .rows
        .iter()
        .filter(|r| !r.screen_only)
        .map(|r| {
            keep.iter()
                .map(|k| {
                    r.cells
                        .get(*k)
                        .map_or(String::new(), |c| inline_text(&c.content))
                })
                .collect()
        })
        .collect();
    let mut width: Vec<usize> = header.iter().map(|h| h.chars().count()).collect();
    for r in &rows {
        for (w, cell) in width.iter_mut().zip(r) {
            *w = (*w).max(cell.chars().count());
        }
    }
    let line = |cells: &[String], out: &mut String| {
        let mut s = String::new();
        for (i, (k, w)) in keep.iter().zip(&width).enumerate() {
            let cell = cells.get(i).map(String::as_str).unwrap_or("");
            let pad = " ".repeat(w - cell.chars().count());
            if i > 0 {
                s.push_str("  ");
            }
            if table.columns[*k].align == Align::Right {
                s.push_str(&pad);
                s.push_str(cell);
            } else {
                s.push_str(cell);
                s.push_str(&pad);
            }
        }
        out.push_str(s.trim_end());
        out.push('\n');
    };
    let mut out = String::new();
    line(&header, &mut out);
    let total: usize = width.iter().sum::<usize>() + 2 * width.len().saturating_sub(1);
    out.push_str(&"-".repeat(total));
    out.push('\n');
    for r in &rows {
        line(r, &mut out);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::concepts::CheckKind;

    #[test]
    fn a_table_as_text_aligns_text_left_and_numbers_right() {
        let mut t = Table::new("t", Vec::new(), vec![text_col("Check"), num_col("Margin")]);
        t.push(vec![c("power"), c("12 %")]);
        t.push(vec![c("locked torque"), c("-3 %")]);
        assert_eq!(
            text(&t),
            "Check          Margin\n---------------------\npower            12 %\nlocked torque    -3 %\n"
        );
    }

    #[test]
    fn a_length_sweep_row_reads_as_the_thesis_table_5_row() {
        use crate::mechanics::heave::WindowRegime;
        use crate::mechanics::{Window, Windows};
        // the base case's 18,000 ft row: 18,000 ft × 0.3048 = 5,486.4 m; x_crit 1.842 m =
        // 6.04 ft (÷ 0.3048); T1 2.525 s exact, 2.55 s by the 0.05 s grid; T2 unbounded
        let exact = Windows {
            t1: Window {
                duration_s: Some(2.525),
                min_rpm: Some(141.0),
            },
            t2: Window {
                duration_s: None,
                min_rpm: None,
            },
        };
        let grid = Windows {
            t1: Window {
                duration_s: Some(2.55),
                min_rpm: Some(139.6),
            },
            ..exact
        };
        let row = LengthRow {
            length_m: 5486.4,
            length_ft: 18_000.0,
            surface_torque_nm: 22_440.0,
            total_drag_n: 252_400.0,
            critical_displacement_m: 1.842,
            window_regime: WindowRegime::T2Unbounded,
            windows: exact,
            windows_exact: exact,
            windows_thesis_grid: grid,
            twist_rad: 55.93,
        };
        let shown = text(&length_sweep(&[row], UnitSystem::Oilfield));
        let cells: Vec<&str> = shown.lines().nth(2).unwrap().split_whitespace().collect();
        assert_eq!(
            cells,
            [
                "18000",
                "5486.4",
                "6.04",
                "2.525",
                "unbounded",
                "55.93",
                "141",
                "none",
                "required",
                "140"
            ],
            "{shown}"
        );
        assert!(shown.starts_with("Length [ft]"), "{shown}");
    }

    #[test]
    fn the_checks_table_marks_a_failed_check() {
        let checks = [Check::new(CheckKind::Power, 2000.0, 1000.0)];
        let t = super::checks(&checks, UnitSystem::Si);
        assert_eq!(t.rows[0].kind, RowKind::Fail);
        let shown = text(&t);
        // 2000 W = 2.0 kW with the power unit's one decimal
        assert!(
            shown.contains("2.0 kW") && shown.contains("1.0 kW"),
            "{shown}"
        );
        assert!(
            shown.lines().nth(2).is_some_and(|l| l.ends_with("no")),
            "{shown}"
        );
    }
}
