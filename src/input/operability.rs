//! The `operability: (...)` section of a study file and its checks into
//! [`crate::domain::operability::OperabilitySettings`]: the site (the embedded Kvitebjørn
//! model, a scatter-diagram CSV or a hindcast CSV), the vessel's heave RAO (a CSV table, or a
//! one-degree-of-freedom model), and the assumptions of the analysis. Every field is optional.

use std::path::Path;

use serde::{Deserialize, Serialize};

use super::check::Checker;
use super::site::{self, SiteError, SiteWarning};
use super::{read_named, Reads};
use crate::domain::operability::{CriticalBasis, OperabilitySettings, RaoSource, Site};
use crate::domain::sea::Rao;
use crate::units::Kind;

/// The default semi-submersible's natural heave period [s] (see [`crate::metocean::rao`]).
pub use crate::metocean::rao::{SEMI_HEAVE_DAMPING_RATIO, SEMI_HEAVE_NATURAL_PERIOD_S};

/// `operability: (...)` as written in the study file.
#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct OperabilityFile {
    /// A scatter diagram CSV (`hs_m,tp_s,probability` or `…,occurrences`, optional `month`),
    /// relative to the study file. Default: the embedded Kvitebjørn model.
    #[serde(default)]
    pub scatter: Option<String>,
    /// A hindcast CSV (`time,hs_m,tp_s`), relative to the study file; gives the scatter
    /// diagram, the months and the persistence. Not together with `scatter`.
    #[serde(default)]
    pub hindcast: Option<String>,
    /// The vessel's heave RAO table CSV, relative to the study file: by period
    /// (`period_s,heave_rao`) or frequency (`frequency [rad/s]` or `frequency [Hz]`), with an
    /// optional heading column. The vessel's one RAO: operability, the simulator's irregular
    /// sea and the envelope all read it. Default: the one-degree-of-freedom model below.
    #[serde(default)]
    pub rao: Option<String>,
    /// The wave heading of the RAO table to use, when it has a heading column with more
    /// than one (e.g. "180 deg", head seas in the table's convention).
    #[serde(default)]
    pub rao_heading: Option<String>,
    /// Natural heave period of the one-degree-of-freedom RAO (default 20 s, a harsh-
    /// environment semi-submersible).
    #[serde(default)]
    pub natural_period: Option<String>,
    /// Heave damping ratio ζ of the one-degree-of-freedom RAO (default 0.25: a 2.0 m/m peak).
    #[serde(default)]
    pub damping_ratio: Option<f64>,
    /// Time the string hangs in the slips per connection, D (default "2 min", an assumption).
    #[serde(default)]
    pub time_in_slips: Option<String>,
    /// Consecutive operable time an operation needs, W (default "12 h", a trip's length).
    #[serde(default)]
    pub window: Option<String>,
    /// `Lumped` (eq. 5.17, the thesis's, default) or `Distributed` critical displacement.
    #[serde(default)]
    pub basis: Option<CriticalBasis>,
    /// Trips per well that need a weather window (default 6, an assumption: a bit trip
    /// per hole section and casing runs of a typical offshore well).
    #[serde(default)]
    pub trips_per_well: Option<f64>,
    /// One JONSWAP peak enhancement γ for every sea state (default: DNV-RP-C205's rule).
    #[serde(default)]
    pub gamma: Option<f64>,
    /// Seeded irregular-sea connections per sea state in the time-domain spot check
    /// (default 4; 0 turns it off).
    #[serde(default)]
    pub spot_check_connections: Option<usize>,
}

fn site_error(c: &Checker, field: &str, path: &str, resolved: &Path, e: SiteError) {
    c.error::<()>(
        field,
        format!("\"{path}\""),
        e.in_file(&resolved.display().to_string()),
    );
}

fn site_warnings(c: &Checker, field: &str, path: &str, resolved: &Path, w: &[SiteWarning]) {
    for w in w {
        c.warn(
            field,
            format!("\"{path}\""),
            format!("{}:{}: {}", resolved.display(), w.line, w.message),
        );
    }
}

/// Read a site file named in the study, reporting an unreadable file or a bad cell.
fn read<T>(
    c: &Checker,
    field: &str,
    path: &str,
    base_dir: Option<&Path>,
    parse: impl Fn(&str) -> Result<site::Parsed<T>, SiteError>,
) -> Option<T> {
    let (resolved, text) = read_named(base_dir, path);
    let text = match text {
        Ok(t) => t,
        Err(e) => {
            return c.error(
                field,
                format!("\"{path}\""),
                format!("cannot read {}: {e}", resolved.display()),
            )
        }
    };
    match parse(&text) {
        Ok(p) => {
            site_warnings(c, field, path, &resolved, &p.warnings);
            Some(p.value)
        }
        Err(e) => {
            site_error(c, field, path, &resolved, e);
            None
        }
    }
}

/// Check the `operability` section (absent: all defaults); files are named relative to
/// `base_dir`, the study file's folder.
pub fn check(
    c: &Checker,
    file: Option<&OperabilityFile>,
    base_dir: Option<&Path>,
) -> Option<OperabilitySettings> {
    check_reading(c, file, base_dir, Reads::ALL)
}

/// [`check`], reading the site's file only with `reads.site` and the RAO table only with
/// `reads.vessel` (the embedded site and the one-degree-of-freedom model stand in, unused).
pub fn check_reading(
    c: &Checker,
    file: Option<&OperabilityFile>,
    base_dir: Option<&Path>,
    reads: Reads,
) -> Option<OperabilitySettings> {
    let default = OperabilityFile::default();
    let f = file.unwrap_or(&default);
    let site = match (&f.scatter, &f.hindcast) {
        (Some(_), Some(_)) => c.invalid(
            "give `operability.scatter` or `operability.hindcast`, not both (a hindcast gives its own scatter diagram)",
        ),
        _ if !reads.site => Some(Site::Kvitebjorn),
        (Some(p), None) => read(c, "operability.scatter", p, base_dir, site::parse_scatter)
            .map(|diagram| Site::Scatter {
                file: p.clone(),
                diagram,
            }),
        (None, Some(p)) => read(c, "operability.hindcast", p, base_dir, site::parse_hindcast)
            .map(|hindcast| Site::Hindcast {
                file: p.clone(),
                hindcast,
            }),
        (None, None) => Some(Site::Kvitebjorn),
    };
    let natural_period = match &f.natural_period {
        Some(t) => c.measure("operability.natural_period", t, Kind::Time),
        None => Some(SEMI_HEAVE_NATURAL_PERIOD_S),
    };
    let damping = c.number(
        "operability.damping_ratio",
        f.damping_ratio.unwrap_or(SEMI_HEAVE_DAMPING_RATIO),
    );
    let heading = match &f.rao_heading {
        Some(h) => c
            .quantity("operability.rao_heading", h, Kind::Angle)
            .map(Some),
        None => Some(None),
    };
    let (rao, rao_source) = match &f.rao {
        Some(p) => {
            if f.natural_period.is_some() || f.damping_ratio.is_some() {
                c.invalid::<()>("give `operability.rao` (a table) or `natural_period`/`damping_ratio` (a one-degree-of-freedom model), not both");
            }
            if !reads.vessel {
                (Some(Rao::default()), RaoSource::DefaultSemi)
            } else {
                let heading = heading.flatten();
                (
                    read(c, "operability.rao", p, base_dir, |t| {
                        site::parse_rao_at(t, heading)
                    }),
                    RaoSource::Table,
                )
            }
        }
        None => {
            let source = if f.natural_period.is_some() || f.damping_ratio.is_some() {
                RaoSource::OneDof
            } else {
                RaoSource::DefaultSemi
            };
            (
                natural_period.zip(damping).map(|(t, z)| Rao::OneDof {
                    natural_period_s: t,
                    damping_ratio: z,
                }),
                source,
            )
        }
    };
    let time_in_slips = c.measure(
        "operability.time_in_slips",
        f.time_in_slips.as_deref().unwrap_or("2 min"),
        Kind::Time,
    );
    let window = c.measure(
        "operability.window",
        f.window.as_deref().unwrap_or("12 h"),
        Kind::Time,
    );
    let trips = c.number(
        "operability.trips_per_well",
        f.trips_per_well.unwrap_or(6.0),
    );
    let gamma = match f.gamma {
        Some(g) => c.number("operability.gamma", g).map(Some),
        None => Some(None),
    };
    let spot = c
        .count(
            "operability.spot_check_connections",
            f.spot_check_connections.unwrap_or(4) as u64,
        )
        .map(|n| n as usize);
    let heading = heading?;
    Some(OperabilitySettings {
        site: site?,
        rao: rao?,
        rao_source,
        rao_file: f.rao.clone(),
        rao_heading_rad: heading,
        time_in_slips_s: time_in_slips?,
        window_s: window?,
        basis: f.basis.unwrap_or_default(),
        trips_per_well: trips?,
        gamma: gamma?,
        spot_check_connections: spot?,
    })
}
