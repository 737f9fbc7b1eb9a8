//! The section of a concept without one of its own (one the study defines from data, or a
//! model with no detail to show): what it claims and what its model answers, from what
//! every concept model provides.

use minijinja::{context, Value};

use super::ConceptSection;
use crate::concepts::{Concept, ConceptDetail};
use crate::present::text;
use crate::report::chapters::{Content, Context};

pub const SECTION: ConceptSection = ConceptSection {
    name: "custom",
    draws: |_| true,
    own_id: false,
    build,
};

fn build(cx: &Context, concept: &Concept, _: &mut Content) -> Result<Value, String> {
    let r = cx.result;
    let from_data = matches!(concept.detail, ConceptDetail::Custom(_));
    // its deliverable speed and its own lines, without the basis the template says
    let details: Vec<String> =
        text::concept_details(concept, &r.concepts, r.inputs.restore_fraction, cx.units)
            .into_iter()
            .enumerate()
            .filter(|(i, _)| !(from_data && *i == 1))
            .map(|(_, line)| line)
            .collect();
    Ok(context! {
        pattern => text::pattern_label(&concept.pattern),
        details => details.join(" "),
    })
}
