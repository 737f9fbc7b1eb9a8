//! The rotating IRN's section: its rotary kelly bushing and tong, and its connection step
//! by step.

use minijinja::{context, Value};

use super::ConceptSection;
use crate::concepts::ROTATING_IRN;
use crate::report::chapters::{Content, Context};

pub const SECTION: ConceptSection = ConceptSection {
    name: "rotating-irn",
    concept: ROTATING_IRN,
    build,
};

fn build(cx: &Context, content: &mut Content) -> Result<Value, String> {
    let irn = &cx.result.concepts.rotating_irn;
    content.table(crate::present::tables::irn_sequence(&irn.sequence));
    Ok(context! {})
}
