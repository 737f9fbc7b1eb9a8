//! The operability analysis's checked settings: the site (sea states), the vessel (heave
//! RAO), the time a connection keeps the string in slips, the weather window a trip needs,
//! and which critical displacement the criterion uses.

use serde::{Deserialize, Serialize};

use super::sea::{Hindcast, Rao, ScatterDiagram};

/// Where the site's sea states come from.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Site {
    /// the published joint model of Kvitebjørn, northern North Sea (Johannessen & Nygaard
    /// 2000), discretised on 0.5 m × 1 s cells: an all-year model, no months
    Kvitebjorn,
    /// a scatter diagram read from a CSV file
    Scatter {
        file: String,
        diagram: ScatterDiagram,
    },
    /// a hindcast time series read from a CSV file: its scatter diagram, months and
    /// persistence
    Hindcast { file: String, hindcast: Hindcast },
}

/// Where the vessel's heave RAO comes from.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum RaoSource {
    /// the default one-degree-of-freedom harsh-environment semi-submersible (an idealisation)
    DefaultSemi,
    /// a one-degree-of-freedom model from the study's natural period and damping ratio (an
    /// idealisation: no heave cancellation, so it over-predicts short-period response)
    OneDof,
    /// a table from the vessel's hydrodynamic analysis
    Table,
}

/// Which critical displacement decides whether the BHA slips in a sea state.
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize, PartialEq, Eq)]
pub enum CriticalBasis {
    /// eq. 5.17: all drag lumped at the bit, the top section's stiffness over the whole
    /// string (the thesis's)
    #[default]
    #[serde(alias = "lumped")]
    Lumped,
    /// the drag spread along the string: the top displacement at which the slip front
    /// reaches the bit (hoisting normal forces)
    #[serde(alias = "distributed")]
    Distributed,
}

/// The checked `operability` settings, SI.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct OperabilitySettings {
    pub site: Site,
    pub rao: Rao,
    pub rao_source: RaoSource,
    /// the RAO table's file, when it comes from one
    pub rao_file: Option<String>,
    /// the wave heading whose RAO the table gives, when the study names one [rad]
    #[serde(default)]
    pub rao_heading_rad: Option<f64>,
    /// time the string hangs in the slips per connection, D [s]
    pub time_in_slips_s: f64,
    /// consecutive operable time an operation needs, W [s]
    pub window_s: f64,
    pub basis: CriticalBasis,
    /// operations (trips) per well that need a weather window
    pub trips_per_well: f64,
    /// JONSWAP peak enhancement for every sea state; `None`: DNV-RP-C205's rule from Tp/√Hs
    pub gamma: Option<f64>,
    /// seeded irregular-sea connections per sea state of the time-domain spot check (0: none)
    pub spot_check_connections: usize,
}
