//! The rotating IRN's section: its rotary kelly bushing and tong, and its connection step
//! by step.

use minijinja::{context, Value};

use super::ConceptSection;
use crate::concepts::{Concept, ConceptDetail};
use crate::report::chapters::{Content, Context};

pub const SECTION: ConceptSection = ConceptSection {
    name: "rotating-irn",
    draws: |detail| matches!(detail, ConceptDetail::RotatingIrn(_)),
    own_id: true,
    build,
};

fn build(_: &Context, concept: &Concept, content: &mut Content) -> Result<Value, String> {
    let ConceptDetail::RotatingIrn(irn) = &concept.detail else {
        return Err(format!("{}: not a rotating IRN", concept.name));
    };
    content.table(crate::present::tables::irn_sequence(&irn.sequence));
    Ok(context! {})
}
