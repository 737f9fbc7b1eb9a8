//! WITSML trajectories (`well: Witsml(file: "trajectory.xml")`): a WITSML 1.4.1.1
//! `<trajectorys>`/`<trajectory>` with its `<trajectoryStation>` elements, or a WITSML 2.0
//! (Energistics energyml) `<Trajectory>` with its `<TrajectoryStation>` elements. Each
//! station's measured depth, inclination and azimuth are its `<md>`, `<incl>` and `<azi>`
//! (2.0: `<Md>`, `<Incl>`, `<Azi>`), each in the unit its `uom` attribute names: lengths in
//! `m`, `ft`, `ftUS` (the US survey foot, 1200/3937 m), `km`, `cm`; angles in `dega` (the
//! Energistics name of the degree), `deg`, `rad`, `gon`. Elements are matched by their local
//! name, ignoring case and namespace; every other element (`<tvd>`, `<dispNs>`, `<dls>`,
//! `<Citation>` …) is left alone.
//!
//! The stations must be in order of strictly increasing measured depth, with the rules of
//! the survey CSV ([`super::survey`]): depths of at least 0 inside the hard range of
//! `well.total_depth`, inclinations 0–180°. A file holds one trajectory. An error names the
//! line and column of the element, the element (and its station's `uid`), the value as
//! written and what was expected.
//!
//! The XML is read with `roxmltree`, a read-only DOM that keeps each node's position in the
//! text, so that an error can point at the element the user must fix.

use roxmltree::{Document, Node};

use super::survey::{finish, SurveyError};
use super::{envelope, site::SiteWarning};
use crate::domain::well::Station;

/// The SI size of a WITSML length `uom` [m].
fn length_uom(uom: &str) -> Option<f64> {
    Some(match uom {
        "m" => 1.0,
        "ft" => crate::units::M_PER_FT,
        "ftUS" | "usft" | "ft(US)" => 1200.0 / 3937.0,
        "km" => 1000.0,
        "cm" => 0.01,
        _ => return None,
    })
}

/// The SI size of a WITSML plane-angle `uom` [rad].
fn angle_uom(uom: &str) -> Option<f64> {
    Some(match uom {
        "dega" | "deg" => std::f64::consts::PI / 180.0,
        "rad" => 1.0,
        "gon" => std::f64::consts::PI / 200.0,
        _ => return None,
    })
}

fn local_is(n: &Node, name: &str) -> bool {
    n.is_element() && n.tag_name().name().eq_ignore_ascii_case(name)
}

/// Read a WITSML trajectory into stations in SI (module docs). The notes say which WITSML
/// version was read.
///
/// # Examples
///
/// ```
/// let xml = r#"<trajectorys xmlns="http://www.witsml.org/schemas/1series" version="1.4.1.1">
///   <trajectory uidWell="w" uidWellbore="b" uid="t"><nameWell>W</nameWell>
///     <trajectoryStation uid="1"><md uom="ft">0</md><incl uom="dega">0</incl><azi uom="dega">0</azi></trajectoryStation>
///     <trajectoryStation uid="2"><md uom="ft">1000</md><incl uom="dega">10</incl><azi uom="dega">45</azi></trajectoryStation>
///   </trajectory></trajectorys>"#;
/// let (s, _) = stickslip::input::witsml::parse_trajectory(xml).unwrap();
/// assert!((s[1].md - 304.8).abs() < 1e-9);
/// assert!((s[1].inclination - 10f64.to_radians()).abs() < 1e-12);
/// ```
pub fn parse_trajectory(text: &str) -> Result<(Vec<Station>, Vec<SiteWarning>), SurveyError> {
    let doc = Document::parse(text).map_err(|e| {
        let pos = e.pos();
        SurveyError {
            line: pos.row as usize,
            column: pos.col as usize,
            field: "xml".into(),
            value: String::new(),
            expected: format!("well-formed XML ({e})"),
        }
    })?;
    let at = |n: &Node| {
        let p = doc.text_pos_at(n.range().start);
        (p.row as usize, p.col as usize)
    };
    let error = |n: &Node, field: String, value: String, expected: String| {
        let (line, column) = at(n);
        SurveyError {
            line,
            column,
            field,
            value,
            expected,
        }
    };
    let root = doc.root_element();
    let trajectories: Vec<Node> = root
        .descendants()
        .filter(|n| local_is(n, "trajectory"))
        .collect();
    let trajectory = match trajectories.as_slice() {
        [] => {
            return Err(error(
                &root,
                format!("<{}>", root.tag_name().name()),
                String::new(),
                "a WITSML trajectory: a 1.4.1.1 <trajectorys> holding a <trajectory>, or a 2.0 <Trajectory>".into(),
            ))
        }
        [one] => *one,
        [_, second, ..] => {
            let uids: Vec<String> = trajectories
                .iter()
                .map(|t| format!("\"{}\"", t.attribute("uid").or(t.attribute("uuid")).unwrap_or("")))
                .collect();
            return Err(error(
                second,
                "<trajectory>".into(),
                String::new(),
                format!(
                    "one trajectory per file: this one holds {} (uid {}); export the one to use on its own",
                    trajectories.len(),
                    uids.join(", ")
                ),
            ));
        }
    };
    let version = match trajectory.tag_name().namespace() {
        Some(ns) if ns.contains("witsmlv2") => "WITSML 2.0",
        Some(ns) if ns.contains("1series") => "WITSML 1.4.1.1",
        _ if trajectory.tag_name().name() == "Trajectory" => "WITSML 2.0",
        _ => "WITSML 1.4.1.1",
    };
    let stations: Vec<Node> = trajectory
        .children()
        .filter(|n| local_is(n, "trajectoryStation"))
        .collect();
    if stations.is_empty() {
        return Err(error(
            &trajectory,
            format!("<{}>", trajectory.tag_name().name()),
            String::new(),
            "at least one <trajectoryStation> with its <md>, <incl> and <azi>".into(),
        ));
    }
    let md_range = envelope::lookup("well.total_depth");
    let mut out: Vec<Station> = Vec::new();
    let mut last_line = 0;
    let mut previous_line = 0;
    for st in &stations {
        let uid = st.attribute("uid").unwrap_or("");
        let station = if uid.is_empty() {
            format!("<{}>", st.tag_name().name())
        } else {
            format!("<{} uid=\"{uid}\">", st.tag_name().name())
        };
        // one measure of the station: its value in SI
        let measure = |name: &str,
                       what: &str,
                       unit: fn(&str) -> Option<f64>,
                       units: &str|
         -> Result<(f64, Node), SurveyError> {
            let Some(e) = st.children().find(|n| local_is(n, name)) else {
                return Err(error(
                    st,
                    station.clone(),
                    String::new(),
                    format!("a <{name}> ({what}) in every station"),
                ));
            };
            let element = format!("<{}> of {station}", e.tag_name().name());
            let uom = e.attribute("uom").unwrap_or("");
            let Some(scale) = unit(uom) else {
                return Err(error(
                    &e,
                    element,
                    format!("uom=\"{uom}\""),
                    format!("a uom attribute naming the unit of the {what}: {units}"),
                ));
            };
            let raw = e.text().unwrap_or("").trim();
            match raw.parse::<f64>() {
                Ok(v) if v.is_finite() => Ok((v * scale, e)),
                _ => Err(error(
                    &e,
                    element,
                    raw.to_string(),
                    format!("the {what} as a finite number"),
                )),
            }
        };
        let (md, md_e) = measure("md", "measured depth", length_uom, "m, ft, ftUS, km or cm")?;
        let (inc, inc_e) = measure("incl", "inclination", angle_uom, "dega, deg, rad or gon")?;
        let (azi, _) = measure("azi", "azimuth", angle_uom, "dega, deg, rad or gon")?;
        let value_of = |e: &Node| e.text().unwrap_or("").trim().to_string();
        let md_name = format!("<{}> of {station}", md_e.tag_name().name());
        if md < 0.0 {
            return Err(error(
                &md_e,
                md_name,
                value_of(&md_e),
                "a measured depth of at least 0".into(),
            ));
        }
        if let Some(r) = md_range {
            if !r.hard_contains(md.max(f64::MIN_POSITIVE)) {
                return Err(error(
                    &md_e,
                    md_name,
                    value_of(&md_e),
                    format!(
                        "a measured depth within the hard range of `well.total_depth`, {}",
                        r.describe_hard()
                    ),
                ));
            }
        }
        if let Some(prev) = out.last() {
            if md <= prev.md {
                return Err(error(
                    &md_e,
                    md_name,
                    value_of(&md_e),
                    format!(
                        "a measured depth greater than the previous station's ({:.3} m, line {previous_line}): stations in order of increasing depth",
                        prev.md
                    ),
                ));
            }
        }
        if !(0.0..=std::f64::consts::PI * (1.0 + 1e-12)).contains(&inc) {
            return Err(error(
                &inc_e,
                format!("<{}> of {station}", inc_e.tag_name().name()),
                value_of(&inc_e),
                "an inclination from 0 to 180 deg".into(),
            ));
        }
        previous_line = at(&md_e).0;
        last_line = at(st).0;
        out.push(Station {
            md,
            inclination: inc.min(std::f64::consts::PI),
            azimuth: azi,
        });
    }
    let header_line = at(&trajectory).0;
    let stations = finish(out, header_line, last_line)?;
    let notes = vec![SiteWarning {
        line: header_line,
        message: format!(
            "read as a {version} trajectory, {} stations",
            stations.len()
        ),
    }];
    Ok((stations, notes))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn station(md: &str, inc: &str, azi: &str) -> String {
        format!("<trajectoryStation uid=\"s\"><md uom=\"m\">{md}</md><incl uom=\"dega\">{inc}</incl><azi uom=\"dega\">{azi}</azi></trajectoryStation>")
    }

    fn file(stations: &[String]) -> String {
        format!(
            "<trajectorys xmlns=\"http://www.witsml.org/schemas/1series\" version=\"1.4.1.1\">\n<trajectory uid=\"t\">\n{}\n</trajectory>\n</trajectorys>",
            stations.join("\n")
        )
    }

    fn err(text: &str) -> SurveyError {
        match parse_trajectory(text) {
            Err(e) => e,
            Ok(s) => panic!("expected an error, got {s:?}"),
        }
    }

    #[test]
    fn bad_trajectories_name_the_element() {
        // not XML
        let e = err("<trajectorys><trajectory>");
        assert_eq!(e.field, "xml");
        assert!(e.expected.contains("well-formed XML"), "{e}");
        // no trajectory
        let e = err("<wells><well uid=\"w\"/></wells>");
        assert_eq!((e.line, e.field.as_str()), (1, "<wells>"));
        // two trajectories
        let two = format!(
            "<trajectorys><trajectory uid=\"a\">{}</trajectory>\n<trajectory uid=\"b\">{}</trajectory></trajectorys>",
            station("0", "0", "0"),
            station("0", "0", "0")
        );
        let e = err(&two);
        assert_eq!(e.line, 2);
        assert!(e.expected.contains("\"a\", \"b\""), "{e}");
        // no stations
        let e = err("<trajectorys><trajectory uid=\"t\"></trajectory></trajectorys>");
        assert!(e.expected.contains("<trajectoryStation>"), "{e}");
        // a station without <azi>
        let e = err(&file(&[
            station("0", "0", "0"),
            "<trajectoryStation uid=\"s7\"><md uom=\"m\">100</md><incl uom=\"dega\">3</incl></trajectoryStation>".into(),
        ]));
        assert_eq!(
            (e.line, e.field.as_str()),
            (4, "<trajectoryStation uid=\"s7\">")
        );
        assert!(e.expected.contains("<azi>"), "{e}");
        // an unknown uom, a missing one
        let e = err(&file(&[
            station("0", "0", "0"),
            "<trajectoryStation uid=\"s\"><md uom=\"furlong\">100</md><incl uom=\"dega\">3</incl><azi uom=\"dega\">3</azi></trajectoryStation>".into(),
        ]));
        assert_eq!(
            (e.field.as_str(), e.value.as_str()),
            ("<md> of <trajectoryStation uid=\"s\">", "uom=\"furlong\"")
        );
        assert!(e.expected.contains("m, ft, ftUS"), "{e}");
        let e = err(&file(&[
            "<trajectoryStation uid=\"s\"><md>100</md><incl uom=\"dega\">3</incl><azi uom=\"dega\">3</azi></trajectoryStation>".into(),
        ]));
        assert_eq!(e.value, "uom=\"\"");
        // NaN, negative, beyond the envelope, out of order, inclination out of range
        for (bad, what) in [
            (station("NaN", "3", "3"), "finite"),
            (station("-5", "3", "3"), "at least 0"),
            (station("1e6", "3", "3"), "hard range"),
            (station("300", "190", "3"), "0 to 180"),
            (station("300", "x", "3"), "finite"),
        ] {
            let e = err(&file(&[
                station("0", "0", "0"),
                station("200", "1", "3"),
                bad,
            ]));
            assert_eq!(e.line, 5, "{what}: {e}");
            assert!(e.expected.contains(what), "{what}: {e}");
        }
        let e = err(&file(&[
            station("0", "0", "0"),
            station("200", "1", "3"),
            station("150", "1", "3"),
        ]));
        assert!(e.expected.contains("increasing depth"), "{e}");
        // the surface alone has no length
        let e = err(&file(&[station("0", "0", "0")]));
        assert!(e.expected.contains("second station"), "{e}");
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(300))]
        #[test]
        fn the_reader_never_panics(text in "\\PC*") {
            let _ = parse_trajectory(&text);
        }

        #[test]
        fn the_reader_never_panics_on_xml_like_input(
            cells in proptest::collection::vec("[-0-9.eEnNaA]{0,8}", 0..12),
            uom in proptest::sample::select(vec!["m", "ft", "dega", "rad", "", "x"]),
        ) {
            let stations: String = cells
                .chunks(3)
                .map(|c| format!(
                    "<trajectoryStation><md uom=\"{uom}\">{}</md><incl uom=\"dega\">{}</incl><azi uom=\"rad\">{}</azi></trajectoryStation>",
                    c.first().map_or("", |s| s.as_str()),
                    c.get(1).map_or("", |s| s.as_str()),
                    c.get(2).map_or("", |s| s.as_str())
                ))
                .collect();
            let _ = parse_trajectory(&format!("<trajectorys><trajectory>{stations}</trajectory></trajectorys>"));
        }
    }

    #[test]
    fn units_of_the_uom_attributes() {
        let text = "<Trajectory xmlns=\"http://www.energistics.org/energyml/data/witsmlv2\" uuid=\"u\" schemaVersion=\"2.0\">\
            <TrajectoryStation uid=\"1\"><Md uom=\"ftUS\" datum=\"RKB\">3937</Md><Incl uom=\"rad\">0.5</Incl><Azi uom=\"gon\">100</Azi></TrajectoryStation>\
            </Trajectory>";
        let (s, notes) = parse_trajectory(text).unwrap();
        // a tie-in below the surface gets a vertical station at 0 in front
        assert_eq!(s.len(), 2);
        assert!((s[1].md - 1200.0).abs() < 1e-9);
        assert_eq!(s[1].inclination, 0.5);
        assert!((s[1].azimuth - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
        assert!(notes[0].message.contains("WITSML 2.0"), "{notes:?}");
    }
}
