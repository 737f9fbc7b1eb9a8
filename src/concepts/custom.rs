//! A concept the study defines from data (`concepts.custom`): a name, how it turns the
//! string, its largest speed, torque and power, the steps it adds to a connection, and its
//! installation, capital cost, reliability and mass. Nothing here is modelled: the numbers
//! are the user's claims, checked against what the string needs exactly as the built-in
//! concepts' are.
//!
//! Its checks: its speed against the required speed, its torque against the torque it
//! turns the string against (the surface torque, or the torque at its depth for a downhole
//! concept), its power against torque × speed, and, for a stop-and-restore pattern, the
//! stop plus the time to restore the twist at the required speed against T/4 (the swivel
//! sub's activation budget, section 7.2).

use super::model::{
    Answer, Capacity, ConceptDetail, ConceptModel, ConnectionStep, Context, CustomDetail,
    Deliverable, Evaluation, ReviewQuestion, SpeedLimit, SpeedReference, StepName,
};
use super::{torque_at_depth, Check, CheckKind, ConceptError};
use crate::domain::concepts::{ConceptSettings, CustomConcept, RotationPattern};
use crate::units::RAD_PER_S_PER_RPM as RPM;

impl ConceptModel for CustomConcept {
    fn name(&self) -> &str {
        &self.name
    }

    fn pattern(&self, _: &ConceptSettings) -> RotationPattern {
        self.pattern
    }

    fn evaluate(&self, x: &Context) -> Result<Evaluation, ConceptError> {
        let study = x.study;
        // the torque it turns the string against: at its depth for a downhole concept
        let (torque, torque_md) = match (self.pattern, x.settings.required_torque) {
            (_, Some(t)) => (t, None),
            (RotationPattern::Downhole { depth_m }, None) => {
                let md = depth_m.min(study.total_depth);
                (torque_at_depth(study, md)?, Some(md))
            }
            _ => (x.requirements.surface_torque_nm, None),
        };
        let speed = x.requirement.speed;
        let mut checks = vec![
            Check::new(CheckKind::Speed, speed, self.max_speed),
            Check::new(CheckKind::Torque, torque, self.max_torque),
            Check::new(CheckKind::Power, torque * speed, self.power),
        ];
        if let RotationPattern::Stop { stop_s } = self.pattern {
            let restore = super::swivel_sub::restore_time(
                x.mechanics.twist_rad,
                study.restore_fraction,
                speed,
            );
            checks.push(Check::new(
                CheckKind::ActivationTimeBudget,
                stop_s + restore,
                study.heave.period / 4.0,
            ));
        }
        let reference = match self.pattern {
            RotationPattern::Downhole { .. } => SpeedReference::ToolOutput,
            RotationPattern::Stop { .. } => SpeedReference::TopDrive,
            RotationPattern::Continuous | RotationPattern::NoRotation => SpeedReference::Rotary,
        };
        let deliverable = Deliverable::lowest(
            &[
                (
                    self.max_speed,
                    SpeedLimit::Check {
                        check: CheckKind::Speed,
                    },
                ),
                (
                    self.power / torque.max(1e-9),
                    SpeedLimit::Check {
                        check: CheckKind::Power,
                    },
                ),
            ],
            reference,
        );
        Ok(Evaluation {
            checks,
            capacity: Capacity {
                speed_rpm: self.max_speed / RPM,
                torque_nm: self.max_torque,
                power_w: Some(self.power),
            },
            deliverable,
            sequence: self
                .sequence
                .iter()
                .map(|s| ConnectionStep {
                    step: StepName::Named {
                        text: s.step.clone(),
                    },
                    added_s: s.time,
                })
                .collect(),
            installation_s_per_trip: self.installation_per_trip,
            capex_usd: Some(self.capex_usd),
            mass_kg: self.mass,
            reliability_per_connection: Some(self.reliability_per_connection),
            review: vec![ReviewQuestion::ClaimedNumbers {
                source: self.source.clone(),
                answer: Answer::Open,
            }],
            detail: ConceptDetail::Custom(CustomDetail {
                source: self.source.clone(),
                torque_nm: torque,
                torque_md_m: torque_md,
                required_rpm: speed / RPM,
            }),
        })
    }
}
