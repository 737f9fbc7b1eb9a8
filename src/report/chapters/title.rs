//! The title and the warnings: above everything, before the executive summary.

use minijinja::context;

use super::{Chapter, Content, Context, Part};
use crate::present::text;

pub const CHAPTER: Chapter = Chapter {
    name: "title",
    part: Part::Top,
    template: include_str!("../../../templates/chapters/title.md.j2"),
    includes: &[],
    build: title,
};

pub const WARNINGS: Chapter = Chapter {
    name: "warnings",
    part: Part::Top,
    template: include_str!("../../../templates/chapters/warnings.md.j2"),
    includes: &[],
    build: warnings,
};

/// The title: the study and its well, not the file's bare name.
fn title(cx: &Context) -> Result<Content, String> {
    Ok(Content::new().with_values(context! {
        study_title => crate::present::study::title(&cx.result.inputs, cx.units),
    }))
}

/// Values outside their plausible range (the first line of each input warning) and the
/// mechanics outside its validity, as sentences.
fn warnings(cx: &Context) -> Result<Content, String> {
    let r = cx.result;
    let mut items: Vec<String> = r
        .inputs
        .warnings
        .iter()
        .map(|w| w.to_string().lines().next().unwrap_or_default().to_string())
        .collect();
    items.extend(
        r.mechanics
            .findings
            .iter()
            .filter(|f| text::is_validity_finding(f))
            .map(|f| text::mechanics_finding(f, cx.units)),
    );
    Ok(Content::new().with_values(context! { warnings => items }))
}
