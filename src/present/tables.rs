//! Tables the command line and the report both show, built once as [`document::Table`]s,
//! and the plain-text writer the command line prints them with: a table reads the same in
//! the terminal, the HTML and the PDF.

use crate::concepts::rotating_irn::Step;
use crate::concepts::Check;
use crate::present::document::{
    self, c, num_col, row, text_col, verdict, wrap_col, Align, Inline, RowKind, Table,
};
use crate::present::text;
use crate::present::units::{self, UnitSystem};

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
