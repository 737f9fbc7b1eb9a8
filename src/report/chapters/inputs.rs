//! The inputs: every input that shapes the answer, the drill string, the model's
//! assumptions, the study file as read, and the assumptions table with each value's source.

use minijinja::context;

use super::{Chapter, Content, Context, Part};
use crate::present::document::{
    c, code, num_col, text_col, wrap_col, Block, Cell, CodeBlock, Table,
};
use crate::present::text;
use crate::present::units::{self, Quantity as Q};
use crate::results::assessment::{AssumptionNote, AssumptionSource};

pub const CHAPTER: Chapter = Chapter {
    name: "inputs",
    part: Part::Body,
    template: include_str!("../../../templates/chapters/inputs.md.j2"),
    includes: &[],
    build,
};

/// A study-file value of `kind` in the report's units; a plain number as it is.
fn assumption_value(cx: &Context, v: f64, kind: Option<crate::units::Kind>) -> String {
    use crate::units::Kind as K;
    let q = match kind {
        None => return units::sig3(v),
        Some(K::Length) => Q::Length,
        Some(K::Force) => Q::Force,
        Some(K::Torque) => Q::Torque,
        Some(K::Pressure) => Q::Pressure,
        Some(K::Time) => Q::Time,
        Some(K::Density) => Q::Density,
        Some(K::Acceleration) => Q::Acceleration,
        Some(K::Velocity) => Q::Velocity,
        Some(K::Flow) => Q::Flow,
        Some(K::Power) => Q::Power,
        Some(K::RotationalSpeed) => Q::AngularSpeed,
        Some(K::Mass) => Q::Mass,
        Some(K::LinearDensity) => Q::LinearDensity,
        Some(K::Angle) => Q::Angle,
        // the rest in SI with its unit name
        Some(k) => return format!("{} ({k:?}, SI)", units::sig3(v)),
    };
    cx.prose(v, q)
}

/// The settings of the study that differ from the thesis's base case: both values and why.
fn differences(cx: &Context) -> Option<Table> {
    let d = &cx.result.inputs.differences_from_thesis;
    if d.is_empty() {
        return None;
    }
    let mut tb = Table::new(
        "differences-from-thesis",
        Vec::new(),
        vec![
            wrap_col("Setting"),
            wrap_col("Thesis"),
            wrap_col("This study"),
            wrap_col("Why"),
        ],
    );
    for row in d {
        let [setting, thesis, study, why] = crate::present::study::difference_row(row, cx.units);
        tb.push(vec![
            Cell::new(vec![code(setting)]),
            c(thesis),
            c(study),
            c(why),
        ]);
    }
    Some(tb)
}

/// The assumptions that shape the answer, each with its value and where it comes from.
fn assumptions(cx: &Context) -> Table {
    let mut tb = Table::new(
        "assumptions",
        Vec::new(),
        vec![wrap_col("Item"), num_col("Value"), wrap_col("Source")],
    );
    for a in &cx.result.assessment.assumptions {
        let mut source = match &a.source {
            AssumptionSource::Study => "the study file".to_string(),
            AssumptionSource::Default { source } if source.trim().is_empty() => {
                "the program's default".to_string()
            }
            AssumptionSource::Default { source } => format!("default: {source}"),
        };
        match a.note {
            Some(AssumptionNote::Table9ShearModulus { thesis_pa }) => source.push_str(&format!(
                "; Table 9's reproduction uses the thesis's {}",
                cx.prose(thesis_pa, Q::Modulus)
            )),
            Some(AssumptionNote::ImpliedMudDensity) => {
                source.push_str("; the mud density the buoyancy factor implies")
            }
            Some(AssumptionNote::InstalledInRiser) => source
                .push_str("; installed in the riser, below the rotary table and above the BOP"),
            None => {}
        }
        tb.push(vec![
            Cell::new(vec![code(a.field.clone())]),
            c(assumption_value(cx, a.value, a.kind)),
            c(source),
        ]);
    }
    tb
}

fn build(cx: &Context) -> Result<Content, String> {
    let r = cx.result;
    let i = &r.inputs;
    let mut content = Content::new();
    content.key_values(
        "inputs-well",
        vec![
            ("Trajectory", text::well_kind(i.well_kind).to_string()),
            ("Total depth (MD)", cx.decimals(i.total_depth_m, Q::Length)),
            ("Kick-off point", cx.decimals(i.kick_off_md_m, Q::Length)),
            ("End of build", cx.decimals(i.end_of_build_md_m, Q::Length)),
            (
                "Largest inclination",
                cx.decimals(i.max_inclination_deg, Q::Degrees),
            ),
            ("Friction factor", units::fixed(i.friction, 2)),
            ("Buoyancy factor", units::fixed(i.buoyancy_factor, 4)),
            ("Mud density", cx.decimals(i.mud_density_kg_m3, Q::Density)),
            ("Calculation step", cx.decimals(i.step_m, Q::Displacement)),
        ],
    );
    content.key_values(
        "inputs-sea",
        vec![
            (
                "Wave height (crest to trough)",
                cx.decimals(i.heave_height_m, Q::Displacement),
            ),
            ("Wave period", cx.decimals(i.heave_period_s, Q::Time)),
            (
                "Peak heave velocity",
                cx.decimals(r.mechanics.peak_heave_velocity_m_s, Q::Velocity),
            ),
            (
                "Restored share of the twist (eq. 5.30)",
                units::fixed(i.restore_fraction, 4),
            ),
            ("Windows", text::window_method(i.window_method).to_string()),
            (
                "Young's modulus E",
                cx.decimals(i.youngs_modulus_pa, Q::Modulus),
            ),
            (
                "Shear modulus G",
                cx.decimals(i.shear_modulus_pa, Q::Modulus),
            ),
            (
                "Steel density",
                units::pair(i.steel_density_kg_m3, Q::Density, cx.units),
            ),
            ("Gravity", cx.decimals(i.gravity_m_s2, Q::Acceleration)),
        ],
    );
    let mut string = Table::new(
        "string",
        Vec::new(),
        vec![
            text_col("Section"),
            num_col(cx.header("Length", Q::Length)),
            num_col(cx.header("OD", Q::Diameter)),
            num_col(cx.header("ID", Q::Diameter)),
            num_col(cx.header("Contact OD", Q::Diameter)),
            num_col(cx.header("Weight in air", Q::LinearDensity)),
            num_col(cx.header("Top MD", Q::Length)),
            num_col(cx.header("Bottom MD", Q::Length)),
        ],
    );
    for sec in &i.sections {
        string.push(vec![
            c(sec.name.clone()),
            c(cx.number(sec.length, Q::Length)),
            c(cx.number(sec.od, Q::Diameter)),
            c(cx.number(sec.id, Q::Diameter)),
            c(cx.number(sec.contact_od, Q::Diameter)),
            c(cx.number(sec.weight_per_length, Q::LinearDensity)),
            c(cx.number(sec.top_md, Q::Length)),
            c(cx.number(sec.bottom_md, Q::Length)),
        ]);
    }
    content.table(string);
    let config =
        ron::ser::PrettyConfig::new().extensions(ron::extensions::Extensions::IMPLICIT_SOME);
    let ron_text = ron::ser::to_string_pretty(&i.file, config)
        .unwrap_or_else(|e| format!("(the study file cannot be shown: {e})"));
    content.built.blocks.insert(
        "study-file".into(),
        Some(Block::Code(CodeBlock {
            summary: String::new(),
            text: ron_text,
        })),
    );
    content.table(assumptions(cx));
    match differences(cx) {
        Some(tb) => content.table(tb),
        None => content.absent("differences-from-thesis"),
    }
    // the rig's own files, as the study names them (paths relative to it), else the
    // embedded ones the defaults table names
    let file = &cx.result.inputs.file;
    let pdm = file.concepts.as_ref().map(|c| &c.pdm_tool);
    let named = |path: Option<&String>, embedded: &str| {
        path.map_or_else(|| embedded.to_string(), |p| format!("{p} (the study's)"))
    };
    Ok(content.with_values(context! {
        motor_catalog => named(
            pdm.and_then(|p| p.motor_catalog.as_ref()),
            "the embedded Navi-Drill catalogue (thesis appendix E)",
        ),
        pump_catalog => named(
            pdm.and_then(|p| p.pump_catalog.as_ref()),
            "the embedded NOV 12-P-160 (thesis appendix E)",
        ),
        criteria_file => named(
            file.scoring.as_ref().and_then(|s| s.criteria.as_ref()),
            "the embedded thesis criteria (Tables 10–11)",
        ),
    }))
}
