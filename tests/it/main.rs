//! The integration tests as one binary (one link of the whole crate, Typst included), a
//! module per area.

mod assessment;
mod bad_input;
mod browser;
mod cli;
mod concepts;
mod custom;
mod decision;
mod docs;
mod envelope;
mod formats;
mod fuzzing;
mod mechanics;
mod metocean;
mod operability;
mod operability_checks;
mod own_case;
mod properties;
mod report;
mod scoring;
mod sensitivity;
mod simulation;
mod simulator_contract;
mod simulator_drive;
mod soft_string;
mod surge;
mod survey;
mod templates;
mod util;
mod vibration;
