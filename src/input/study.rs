//! The study file as a whole → [`Study`]: the well, the string, the steel, the sea and every
//! layer's section, all checked in one pass so that every error is reported at once.

use std::path::Path;

use super::check::{format_number, Checker, Diagnostic, Diagnostics, SourceMap};
use super::schema::{SectionFile, StudyFile, WellFile};
use super::{
    catalog, concepts, hydraulics, resolve, scoring, simulation, survey, vibration, witsml,
    InputError, Reads,
};
use crate::domain::string::{resolve_string, SectionSpec, StringLength};
use crate::domain::well::{Station, Trajectory};
use crate::domain::{Steel, Study, Sweeps, Wave, WellKind};
use crate::units::Kind;

/// Check a deserialized study file. `origin` names it in messages, `base_dir` is where the
/// files it names are looked for, `map` locates fields in the user's text.
pub fn check(
    file: &StudyFile,
    origin: &str,
    base_dir: Option<&Path>,
    map: &SourceMap,
) -> Result<(Study, Vec<Diagnostic>), InputError> {
    check_reading(file, origin, base_dir, map, Reads::ALL)
}

/// [`check`], reading only the files `reads` names (see [`Reads`]).
pub fn check_reading(
    file: &StudyFile,
    origin: &str,
    base_dir: Option<&Path>,
    map: &SourceMap,
    reads: Reads,
) -> Result<(Study, Vec<Diagnostic>), InputError> {
    let c = Checker::new(origin, Some(map));
    let study = check_with(&c, file, base_dir, reads);
    let (study, mut warnings) = c.finish(study)?;
    // checks that need the whole study (the simulator's model, the tool in the string)
    let c = Checker::new(origin, Some(map));
    simulation::check_model(&c, &study);
    concepts::check_in_study(&c, &study, reads.catalogs);
    let mut study = study;
    let depths_given = file
        .sensitivity
        .as_ref()
        .is_some_and(|s| s.bit_depth.is_some());
    if depths_given {
        super::sensitivity::check_in_study(&c, &study);
    } else {
        super::sensitivity::fit_default_depths(&mut study);
    }
    let (_, more) = c.finish(Some(()))?;
    warnings.extend(more);
    Ok((study, warnings))
}

fn check_with(
    c: &Checker,
    file: &StudyFile,
    base_dir: Option<&Path>,
    reads: Reads,
) -> Option<Study> {
    let friction = c.number("friction", file.friction);
    let restore_fraction = c.number("restore_fraction", file.restore_fraction);
    let steel = check_steel(c, file);
    let (buoyancy_factor, mud_density) = match (file.buoyancy_factor, &file.mud_density, steel) {
        (Some(_), Some(_), _) => {
            c.invalid::<()>("give either `buoyancy_factor` or `mud_density`, not both");
            (None, None)
        }
        (None, None, _) => {
            c.invalid::<()>(
                "missing `buoyancy_factor` (e.g. 0.82) or `mud_density` (e.g. \"1400 kg/m3\")",
            );
            (None, None)
        }
        (Some(b), None, s) => {
            let b = c.number("buoyancy_factor", b);
            (b, b.zip(s).map(|(b, s)| (1.0 - b) * s.density))
        }
        (None, Some(rho), s) => {
            let rho_mud = c.measure("mud_density", rho, Kind::Density);
            match (rho_mud, s) {
                (Some(m), Some(s)) if m >= s.density => {
                    c.error::<()>(
                        "mud_density",
                        format!("\"{rho}\""),
                        format!(
                            "must be lighter than the steel ({:.0} kg/m3): the string would float",
                            s.density
                        ),
                    );
                    (None, None)
                }
                (Some(m), Some(s)) => (Some(1.0 - m / s.density), Some(m)),
                _ => (None, None),
            }
        }
    };
    let gravity = c.measure("gravity", &file.gravity, Kind::Acceleration);
    let step = c.measure("step", &file.step, Kind::Length);
    let heave = check_wave(
        c,
        "heave.height",
        &file.heave.height,
        "heave.period",
        &file.heave.period,
    );
    let well = check_well(c, &file.well, base_dir);
    let string = check_string(c, &file.string, steel);
    // geometry across fields: the string fits the well, the step fits the string
    let sections = match (&well, &string) {
        (Some((_, td, _)), Some(specs)) => match resolve_string(specs, *td) {
            Ok(s) => Some(s),
            Err(m) => c.invalid(m.to_string()),
        },
        _ => None,
    };
    if let (Some(dx), Some((_, td, _))) = (step, &well) {
        if dx > *td {
            c.error::<()>(
                "step",
                format!("\"{}\"", file.step),
                format!("is longer than the well ({td:.1} m)"),
            );
        } else if td / dx > 5.0e6 {
            c.error::<()>(
                "step",
                format!("\"{}\"", file.step),
                "gives more than 5 million steps: use a longer step",
            );
        } else if let Some(sections) = &sections {
            if let Some(short) = sections.iter().min_by(|a, b| a.length.total_cmp(&b.length)) {
                if dx > short.length * (1.0 + 1e-9) {
                    c.error::<()>(
                        "step",
                        format!("\"{}\"", file.step),
                        format!(
                            "is longer than the shortest section `{}` ({:.2} m): use at most {:.2} m, so that every section has a node",
                            short.name, short.length, short.length
                        ),
                    );
                }
            }
        }
    }
    // the sweeps' lengths against the string only when the string fits the study itself:
    // otherwise every length repeats the same error
    let sweep_string = string.as_deref().filter(|_| sections.is_some());
    let sweeps = check_sweeps(c, file, well.as_ref().map(|w| &w.0), sweep_string);

    // each layer's section, against the core values it needs
    let concepts = concepts::check(c, file.concepts.as_ref());
    let catalogs = catalog::of_study(c, file.concepts.as_ref(), base_dir, reads.catalogs);
    let simulation = friction.and_then(|mu| simulation::check(c, file.simulation.as_ref(), mu));
    let vibration = match (&sections, steel) {
        (Some(s), Some(st)) => vibration::check(c, file.vibration.as_ref(), s, &st),
        _ => None,
    };
    let custom = file
        .concepts
        .as_ref()
        .map_or(&[][..], |f| f.custom.as_slice());
    let scoring =
        scoring::check_reading(c, file.scoring.as_ref(), base_dir, reads.criteria, custom);
    let hydraulics = {
        let core = match (&sections, &well, mud_density, gravity) {
            (Some(s), Some((t, td, _)), Some(rho), Some(g)) => Some(hydraulics::Core {
                sections: s,
                bit_md_m: *td,
                tvd_at_bit_m: t.tvd_at(*td),
                mud_density_kg_m3: rho,
                gravity_m_s2: g,
            }),
            _ => None,
        };
        hydraulics::check(c, file.hydraulics.as_ref(), core)
    };
    let operability =
        super::operability::check_reading(c, file.operability.as_ref(), base_dir, reads);
    let operating_envelope =
        super::operating_envelope::check(c, file.envelope.as_ref(), well.as_ref().map(|w| w.1));
    let sensitivity = match (&heave, &well) {
        (Some(w), Some((_, td, _))) => {
            super::sensitivity::check(c, file.sensitivity.as_ref(), w.height, w.period, *td)
        }
        _ => None,
    };

    let (trajectory, total_depth, well_kind) = well?;
    // the vessel has one RAO: the simulator's irregular sea reads the study's
    let mut simulation = simulation?;
    if let Some(o) = &operability {
        simulation.rao = o.rao.clone();
    }
    let study = Study {
        name: file.name.clone(),
        well_kind,
        trajectory,
        total_depth,
        string: string?,
        steel: steel?,
        friction: friction?,
        buoyancy_factor: buoyancy_factor?,
        mud_density: mud_density?,
        gravity: gravity?,
        step: step?,
        heave: heave?,
        restore_fraction: restore_fraction?,
        windows: file.windows,
        sweeps: sweeps?,
        concepts: concepts?,
        catalogs: catalogs?,
        simulation,
        vibration: vibration?,
        scoring: scoring?,
        hydraulics: hydraulics?,
        operability: operability?,
        sensitivity: sensitivity?,
        operating_envelope: operating_envelope?,
    };
    sections?;
    Some(study)
}

fn check_steel(c: &Checker, file: &StudyFile) -> Option<Steel> {
    let e = c.measure(
        "steel.youngs_modulus",
        &file.steel.youngs_modulus,
        Kind::Pressure,
    );
    let g = c.measure(
        "steel.shear_modulus",
        &file.steel.shear_modulus,
        Kind::Pressure,
    );
    let rho = c.measure("steel.density", &file.steel.density, Kind::Density);
    Some(Steel {
        youngs_modulus: e?,
        shear_modulus: g?,
        density: rho?,
    })
}

/// A wave from its height and period fields.
pub fn check_wave(
    c: &Checker,
    height_field: &str,
    height: &str,
    period_field: &str,
    period: &str,
) -> Option<Wave> {
    let h = c.measure(height_field, height, Kind::Length);
    let t = c.measure(period_field, period, Kind::Time);
    Some(Wave {
        height: h?,
        period: t?,
    })
}

fn check_well(
    c: &Checker,
    well: &WellFile,
    base_dir: Option<&Path>,
) -> Option<(Trajectory, f64, WellKind)> {
    match well {
        WellFile::JShape {
            kick_off,
            build_rate,
            sail_angle,
            total_depth,
            azimuth,
        } => {
            let kick_off_md = c.measure("well.kick_off", kick_off, Kind::Length);
            let build = c.measure("well.build_rate", build_rate, Kind::Curvature);
            let sail = c.measure("well.sail_angle", sail_angle, Kind::Angle);
            let td = c.measure("well.total_depth", total_depth, Kind::Length);
            let azi = match azimuth {
                Some(a) => c.quantity("well.azimuth", a, Kind::Angle),
                None => Some(0.0),
            };
            let (kick_off_md, build, sail, td, azi) = (kick_off_md?, build?, sail?, td?, azi?);
            if sail > 0.0 && build <= 0.0 {
                return c.error(
                    "well.build_rate",
                    format!("\"{build_rate}\""),
                    "must be greater than zero to reach the sail angle",
                );
            }
            let t = Trajectory::j_shape(kick_off_md, build.max(0.0), sail, azi);
            let eob = t.end_of_build_md();
            if sail > 0.0 && eob > td {
                return c.error(
                    "well.total_depth",
                    format!("\"{total_depth}\""),
                    format!(
                        "the build does not fit: kick-off at {kick_off_md:.1} m plus {:.1} m of build to {:.1} deg ends at {eob:.1} m MD, deeper than the total depth {td:.1} m",
                        eob - kick_off_md,
                        sail.to_degrees()
                    ),
                );
            }
            Some((t, td, WellKind::JShape))
        }
        WellFile::Survey {
            file: path,
            total_depth,
        }
        | WellFile::Witsml {
            file: path,
            total_depth,
        } => {
            let resolved = resolve(base_dir, path);
            let text = match std::fs::read_to_string(&resolved) {
                Ok(t) => t,
                Err(e) => {
                    return c.error(
                        "well.file",
                        format!("\"{path}\""),
                        format!("cannot read {}: {e}", resolved.display()),
                    )
                }
            };
            let parsed = match well {
                WellFile::Witsml { .. } => witsml::parse_trajectory(&text),
                _ => survey::parse_survey_noted(&text),
            };
            let stations: Vec<Station> = match parsed {
                Ok((s, notes)) => {
                    for n in notes {
                        c.note(
                            "well.file",
                            format!("\"{path}\""),
                            format!("{}:{}: {}", resolved.display(), n.line, n.message),
                        );
                    }
                    s
                }
                Err(m) => {
                    return c.error(
                        "well.file",
                        format!("\"{path}\""),
                        m.at(&resolved.display().to_string()),
                    )
                }
            };
            let last = stations.last().map(|s| s.md).unwrap_or(0.0);
            let td = match total_depth {
                Some(t) => c.measure("well.total_depth", t, Kind::Length)?,
                None => c.in_envelope(
                    "well.total_depth",
                    last,
                    &format!("{last} m, the last station"),
                )?,
            };
            if td <= 0.0 {
                return c.error(
                    "well.file",
                    format!("\"{path}\""),
                    "the survey ends at 0 m: give `total_depth` or more stations",
                );
            }
            Some((Trajectory::survey(stations), td, WellKind::Survey))
        }
    }
}

fn check_string(
    c: &Checker,
    file: &[SectionFile],
    steel: Option<Steel>,
) -> Option<Vec<SectionSpec>> {
    if file.is_empty() {
        return c.invalid("`string` is empty: give at least one section, e.g. (name: \"DP\", length: \"rest\", od: \"5.5 in\", id: \"4.778 in\", weight: \"32.59 kg/m\")");
    }
    let n = file.len();
    let checked: Vec<Option<SectionSpec>> = file
        .iter()
        .enumerate()
        .map(|(i, s)| check_section(c, i, n, s, steel))
        .collect();
    checked.into_iter().collect()
}

fn check_section(
    c: &Checker,
    i: usize,
    count: usize,
    s: &SectionFile,
    steel: Option<Steel>,
) -> Option<SectionSpec> {
    let f = |name: &str| format!("string.{i}.{name}");
    let length = if s.length.trim().eq_ignore_ascii_case("rest") {
        if i + 1 != count {
            c.error(
                &f("length"),
                "\"rest\"",
                "only the last (top) section may take the rest of the length",
            )
        } else {
            Some(StringLength::Rest)
        }
    } else {
        c.measure(&f("length"), &s.length, Kind::Length)
            .map(StringLength::Fixed)
    };
    let od = c.measure(&f("od"), &s.od, Kind::Length);
    let id = c.measure(&f("id"), &s.id, Kind::Length);
    if let (Some(od), Some(id)) = (od, id) {
        if id >= od {
            c.error::<()>(
                &f("id"),
                format!("\"{}\"", s.id),
                format!("must be smaller than the outer diameter ({})", s.od),
            );
        }
    }
    let contact_od = match &s.contact_od {
        Some(t) => c.measure(&f("contact_od"), t, Kind::Length),
        None => od,
    };
    if let (Some(cod), Some(od)) = (contact_od, od) {
        if cod < od * (1.0 - 1e-9) {
            c.error::<()>(
                &f("contact_od"),
                format!("\"{}\"", s.contact_od.clone().unwrap_or_default()),
                format!(
                    "cannot be smaller than the body OD ({}): the body would touch the wall first",
                    s.od
                ),
            );
        }
    }
    let weight = c.measure(&f("weight"), &s.weight, Kind::LinearDensity);
    let make_up_torque = match &s.make_up_torque {
        Some(t) => c.measure(&f("make_up_torque"), t, Kind::Torque).map(Some),
        None => Some(None),
    };
    if let (Some(w), Some(od), Some(id), Some(steel)) = (weight, od, id, steel) {
        let steel_only = steel.density * std::f64::consts::PI / 4.0 * (od * od - id * id);
        if id < od && w < 0.5 * steel_only {
            c.error::<()>(
                &f("weight"),
                format!("\"{}\"", s.weight),
                format!("is less than half the weight of the steel body alone ({steel_only:.2} kg/m for that OD and ID): check the unit (kg/m or lb/ft)"),
            );
        }
    }
    if c.failed() {
        // a section with a wrong diameter must not be built (its area could be negative)
        let (od, id) = (od?, id?);
        if id >= od {
            return None;
        }
    }
    Some(SectionSpec {
        name: s.name.clone(),
        length: length?,
        od: od?,
        id: id?,
        weight_per_length: weight?,
        contact_od: contact_od?,
        make_up_torque: make_up_torque?,
    })
}

fn check_sweeps(
    c: &Checker,
    file: &StudyFile,
    trajectory: Option<&Trajectory>,
    string: Option<&[SectionSpec]>,
) -> Option<Sweeps> {
    let lengths: Vec<Option<f64>> = file
        .sweeps
        .lengths
        .iter()
        .enumerate()
        .map(|(i, l)| {
            let field = format!("sweeps.lengths.{i}");
            let v = c.measure(&field, l, Kind::Length)?;
            if let Some(t) = trajectory {
                if let Err(m) = t.with_total_depth(v) {
                    return c.error(&field, format!("\"{l}\""), m.to_string());
                }
            }
            if let Some(s) = string {
                if let Err(m) = resolve_string(s, v) {
                    return c.error(&field, format!("\"{l}\""), m.to_string());
                }
            }
            Some(v)
        })
        .collect();
    let waves: Vec<Option<Wave>> = file
        .sweeps
        .waves
        .iter()
        .enumerate()
        .map(|(i, (h, p))| {
            check_wave(
                c,
                &format!("sweeps.waves.{i}.0"),
                h,
                &format!("sweeps.waves.{i}.1"),
                p,
            )
        })
        .collect();
    Some(Sweeps {
        lengths: lengths.into_iter().collect::<Option<Vec<_>>>()?,
        waves: waves.into_iter().collect::<Option<Vec<_>>>()?,
    })
}

/// The diagnostics of a study as one error, for a caller that holds several.
pub fn merge(origin: &str, parts: Vec<Diagnostics>) -> Option<Diagnostics> {
    let mut errors = Vec::new();
    let mut warnings = Vec::new();
    for p in parts {
        errors.extend(p.errors);
        warnings.extend(p.warnings);
    }
    (!errors.is_empty()).then(|| Diagnostics {
        origin: origin.to_string(),
        errors,
        warnings,
    })
}

/// A value as the user would write it back, for messages about plain numbers.
pub fn shown(v: f64) -> String {
    format_number(v)
}
