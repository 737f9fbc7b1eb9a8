//! The swivel sub's section: the subs over the slip interval, the locked torque, the time
//! budget of its activation stop.

use minijinja::{context, Value};

use super::ConceptSection;
use crate::concepts::{Concept, ConceptDetail};
use crate::present::units::Quantity as Q;
use crate::report::chapters::{Content, Context};

pub const SECTION: ConceptSection = ConceptSection {
    name: "swivel-sub",
    draws: |detail| matches!(detail, ConceptDetail::SwivelSub(_)),
    own_id: true,
    build,
};

fn build(cx: &Context, concept: &Concept, content: &mut Content) -> Result<Value, String> {
    let ConceptDetail::SwivelSub(sw) = &concept.detail else {
        return Err(format!("{}: not a swivel sub", concept.name));
    };
    content.key_values(
        "swivel-numbers",
        vec![
            (
                "Subs",
                format!(
                    "{} (the slip interval of {} over {} stands)",
                    sw.subs,
                    cx.prose(sw.interval.length_m, Q::Length),
                    cx.prose(sw.stand_length_m, Q::Length)
                ),
            ),
            (
                "Locked torque (the surface torque) against its rating",
                format!(
                    "{} against {}",
                    cx.decimals(sw.locked_torque_nm, Q::Torque),
                    cx.decimals(sw.locked_torque_rating_nm, Q::Torque)
                ),
            ),
            (
                "Time budget (a quarter heave period)",
                cx.decimals(sw.time_budget_s, Q::Time),
            ),
            (
                "Activation stop",
                cx.decimals(sw.activation_stop_s, Q::Time),
            ),
            ("Operating speed", cx.decimals(sw.operating_rpm, Q::Rpm)),
            ("Twist", cx.decimals(sw.twist_rad, Q::Angle)),
            (
                "Time to restore the twist",
                cx.decimals(sw.restore_time_s, Q::Time),
            ),
            ("Time to spare", cx.decimals(sw.time_to_spare_s, Q::Time)),
            (
                "Bearing load (one stand in air)",
                cx.decimals(sw.bearing_load_n, Q::Force),
            ),
            (
                "Bearing friction torque",
                cx.decimals(sw.bearing_friction_torque_nm, Q::Torque),
            ),
            (
                "Mass",
                format!(
                    "{} each, {} in all",
                    cx.decimals(sw.unit_mass_kg, Q::Mass),
                    cx.decimals(sw.total_mass_kg, Q::Mass)
                ),
            ),
            (
                "Cost",
                format!(
                    "{} each, {} in all",
                    cx.decimals(sw.unit_cost_usd, Q::Usd),
                    cx.decimals(sw.total_cost_usd, Q::Usd)
                ),
            ),
        ],
    );
    Ok(context! {})
}
