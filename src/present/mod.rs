//! The presentation layer: everything that turns a typed result into words and units for
//! a person — the unit-display table ([`units`]), the sentences of the findings ([`text`]),
//! the CSV layouts ([`csv`]), the document model ([`document`]) and the tables both show
//! ([`tables`]) — used alike by the command line and the report.

pub mod csv;
pub mod decision;
pub mod document;
pub mod operating_envelope;
pub mod reference;
pub mod study;
pub mod tables;
pub mod text;
pub mod units;

pub use units::{Quantity, UnitSystem};
