//! Fixtures for the unit tests of the physics layers, which must not depend on the input
//! layer themselves.

use crate::domain::Study;

/// The thesis base case (`concepts/thesis-base.ron`) (Table 1, 18,000 ft, 3 m / 12 s wave).
pub fn thesis_base() -> Study {
    match crate::input::load_study(crate::input::Source::Thesis, &[]) {
        Ok(s) => s,
        Err(e) => panic!("the embedded base case does not load: {e}"),
    }
}
