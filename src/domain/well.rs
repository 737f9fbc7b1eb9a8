//! Well trajectories: the thesis's J-shape (vertical, constant build, tangent; section 4.1.1,
//! Fig. 8) and surveys interpolated by the minimum-curvature method (SPE-84246-PA, Sawaryn &
//! Thorogood 2005: the direction at a point inside a survey interval is the spherical linear
//! interpolation of the two station tangents).

use serde::{Deserialize, Serialize};

/// A survey station: measured depth [m], inclination [rad], azimuth [rad].
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct Station {
    pub md: f64,
    pub inclination: f64,
    pub azimuth: f64,
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(tag = "kind")]
pub enum Trajectory {
    JShape {
        /// [m MD]
        kick_off_md: f64,
        /// [rad/m]
        build_rate: f64,
        /// [rad]
        sail_angle: f64,
        /// [rad]
        azimuth: f64,
    },
    Survey {
        stations: Vec<Station>,
    },
}

/// Unit tangent (north, east, down) of inclination `inc` and azimuth `azi` [rad].
fn tangent(inc: f64, azi: f64) -> [f64; 3] {
    let (si, ci) = inc.sin_cos();
    let (sa, ca) = azi.sin_cos();
    [si * ca, si * sa, ci]
}

/// Angle between two unit vectors [rad], stable for small angles.
fn angle_between(a: [f64; 3], b: [f64; 3]) -> f64 {
    let cross = [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ];
    let s = (cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2]).sqrt();
    let c = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    s.atan2(c)
}

impl Trajectory {
    /// J-shape: vertical to `kick_off_md` [m], build at `build_rate` [rad/m] to `sail_angle`
    /// [rad], then straight; `azimuth` [rad] of the build plane.
    pub fn j_shape(kick_off_md: f64, build_rate: f64, sail_angle: f64, azimuth: f64) -> Self {
        Trajectory::JShape {
            kick_off_md,
            build_rate,
            sail_angle,
            azimuth,
        }
    }

    pub fn survey(stations: Vec<Station>) -> Self {
        Trajectory::Survey { stations }
    }

    /// Where the string first leaves the vertical [m MD]: the kick-off point, or for a survey
    /// the last station before the inclination first exceeds 0.01°.
    pub fn kick_off_md(&self) -> f64 {
        match self {
            Trajectory::JShape { kick_off_md, .. } => *kick_off_md,
            Trajectory::Survey { stations } => {
                let eps = 0.01f64.to_radians();
                let first = stations
                    .iter()
                    .position(|s| s.inclination > eps)
                    .unwrap_or(stations.len());
                if first == 0 {
                    0.0
                } else {
                    stations[first - 1].md
                }
            }
        }
    }

    /// End of build [m MD]: for a survey, the first station at the maximum inclination.
    pub fn end_of_build_md(&self) -> f64 {
        match self {
            Trajectory::JShape {
                kick_off_md,
                build_rate,
                sail_angle,
                ..
            } => {
                if *sail_angle <= 0.0 || *build_rate <= 0.0 {
                    *kick_off_md
                } else {
                    kick_off_md + sail_angle / build_rate
                }
            }
            Trajectory::Survey { stations } => {
                let max = stations.iter().map(|s| s.inclination).fold(0.0, f64::max);
                stations
                    .iter()
                    .find(|s| s.inclination >= max - 1e-9)
                    .map(|s| s.md)
                    .unwrap_or(0.0)
            }
        }
    }

    /// Inclination and azimuth [rad] at measured depth `md` [m].
    pub fn direction(&self, md: f64) -> (f64, f64) {
        match self {
            Trajectory::JShape {
                kick_off_md,
                build_rate,
                sail_angle,
                azimuth,
            } => {
                let inc = if md <= *kick_off_md {
                    0.0
                } else {
                    ((md - kick_off_md) * build_rate).min(*sail_angle)
                };
                (inc, *azimuth)
            }
            Trajectory::Survey { stations } => {
                let n = stations.len();
                if md <= stations[0].md {
                    return (stations[0].inclination, stations[0].azimuth);
                }
                if md >= stations[n - 1].md {
                    return (stations[n - 1].inclination, stations[n - 1].azimuth);
                }
                // first station deeper than md
                let j = stations.partition_point(|s| s.md <= md);
                let (a, b) = (stations[j - 1], stations[j]);
                let ta = tangent(a.inclination, a.azimuth);
                let tb = tangent(b.inclination, b.azimuth);
                let beta = angle_between(ta, tb);
                let s = (md - a.md) / (b.md - a.md);
                let t = if beta < 1e-9 {
                    [
                        ta[0] + s * (tb[0] - ta[0]),
                        ta[1] + s * (tb[1] - ta[1]),
                        ta[2] + s * (tb[2] - ta[2]),
                    ]
                } else {
                    let wa = ((1.0 - s) * beta).sin() / beta.sin();
                    let wb = (s * beta).sin() / beta.sin();
                    [
                        wa * ta[0] + wb * tb[0],
                        wa * ta[1] + wb * tb[1],
                        wa * ta[2] + wb * tb[2],
                    ]
                };
                let horizontal = (t[0] * t[0] + t[1] * t[1]).sqrt();
                let inc = horizontal.atan2(t[2]);
                // keep the station azimuth where the hole is vertical (azimuth undefined)
                let azi = if horizontal < 1e-12 {
                    a.azimuth
                } else {
                    t[1].atan2(t[0])
                };
                (inc, azi)
            }
        }
    }

    /// Depths [m MD] where the direction changes character, to be nodes of the grid.
    pub fn breakpoints(&self) -> Vec<f64> {
        match self {
            Trajectory::JShape { .. } => vec![self.kick_off_md(), self.end_of_build_md()],
            Trajectory::Survey { stations } => stations.iter().map(|s| s.md).collect(),
        }
    }

    /// True vertical depth [m] at measured depth `md` [m], by minimum-curvature steps between
    /// the [`Self::breakpoints`] above it: exact for both shapes, since the J-shape's build is
    /// a circular arc and a survey is interpolated as arcs between its stations.
    ///
    /// # Examples
    /// ```
    /// // thesis Table 1: vertical to 1000 m, 2 deg/30 m to 80 deg, TD 5486.4 m.
    /// // R = 30/(2π/180) = 859.437 m; end of build 1000 + 80/2·30 = 2200 m MD;
    /// // TVD = 1000 + R·sin 80° + (5486.4 − 2200)·cos 80° = 1000 + 846.380 + 570.672 = 2417.05 m
    /// use stickslip::domain::well::Trajectory;
    /// let t = Trajectory::j_shape(1000.0, 2f64.to_radians() / 30.0, 80f64.to_radians(), 0.0);
    /// assert!((t.tvd_at(5486.4) - 2417.05).abs() < 0.01);
    /// ```
    pub fn tvd_at(&self, md: f64) -> f64 {
        let mut points: Vec<f64> = self
            .breakpoints()
            .into_iter()
            .filter(|&b| b > 0.0 && b < md)
            .collect();
        points.sort_by(f64::total_cmp);
        points.push(md.max(0.0));
        let mut tvd = 0.0;
        let mut from = 0.0;
        let mut dir = self.direction(0.0);
        for to in points {
            let next = self.direction(to);
            tvd += minimum_curvature_step(to - from, dir.0, dir.1, next.0, next.1)[2];
            from = to;
            dir = next;
        }
        tvd
    }

    /// The same trajectory for another bit depth [m]: the J-shape keeps its vertical and
    /// build and lengthens or shortens the tangent (section 5.3.2); a survey is cut, or
    /// extended straight along its last direction.
    pub fn with_total_depth(&self, total_depth: f64) -> Result<Trajectory, super::GeometryError> {
        if let Trajectory::JShape { sail_angle, .. } = self {
            let eob = self.end_of_build_md();
            if *sail_angle > 0.0 && eob > total_depth {
                return Err(super::GeometryError::EndsInBuild {
                    length_m: total_depth,
                    end_of_build_md_m: eob,
                });
            }
        }
        Ok(self.clone())
    }
}

/// Dogleg angle [rad] between two directions (inclination, azimuth) [rad].
pub fn dogleg(inc1: f64, azi1: f64, inc2: f64, azi2: f64) -> f64 {
    angle_between(tangent(inc1, azi1), tangent(inc2, azi2))
}

/// Minimum-curvature step: (Δnorth, Δeast, Δtvd) [m] over `length` [m] between two
/// directions [rad] (ratio factor 2/β·tan(β/2)).
pub fn minimum_curvature_step(length: f64, inc1: f64, azi1: f64, inc2: f64, azi2: f64) -> [f64; 3] {
    let beta = dogleg(inc1, azi1, inc2, azi2);
    let rf = if beta < 1e-7 {
        1.0 + beta * beta / 12.0
    } else {
        2.0 / beta * (beta / 2.0).tan()
    };
    let a = tangent(inc1, azi1);
    let b = tangent(inc2, azi2);
    let h = length / 2.0 * rf;
    [h * (a[0] + b[0]), h * (a[1] + b[1]), h * (a[2] + b[2])]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn j_shape_directions() {
        let t = Trajectory::j_shape(1000.0, 2f64.to_radians() / 30.0, 80f64.to_radians(), 0.0);
        assert_eq!(t.direction(500.0).0, 0.0);
        assert!((t.end_of_build_md() - 2200.0).abs() < 1e-9);
        assert!((t.direction(1600.0).0 - 40f64.to_radians()).abs() < 1e-12);
        assert!((t.direction(4000.0).0 - 80f64.to_radians()).abs() < 1e-12);
    }

    #[test]
    fn survey_interpolation_is_exact_on_a_circular_arc() {
        // a planar arc: inclination grows linearly with MD, so min-curvature must return it
        let stations = vec![
            Station {
                md: 0.0,
                inclination: 0.0,
                azimuth: 0.3,
            },
            Station {
                md: 1000.0,
                inclination: 0.0,
                azimuth: 0.3,
            },
            Station {
                md: 1600.0,
                inclination: 40f64.to_radians(),
                azimuth: 0.3,
            },
        ];
        let t = Trajectory::survey(stations);
        let (inc, azi) = t.direction(1300.0);
        assert!((inc - 20f64.to_radians()).abs() < 1e-12);
        assert!((azi - 0.3).abs() < 1e-12);
        assert!((t.kick_off_md() - 1000.0).abs() < 1e-12);
        assert!((t.end_of_build_md() - 1600.0).abs() < 1e-12);
    }

    #[test]
    fn minimum_curvature_quarter_circle() {
        // 90° build over an arc of radius R: TVD and displacement both R.
        let r = 500.0;
        let len = r * std::f64::consts::FRAC_PI_2;
        let d = minimum_curvature_step(len, 0.0, 0.0, std::f64::consts::FRAC_PI_2, 0.0);
        assert!((d[0] - r).abs() < 1e-9 && (d[2] - r).abs() < 1e-9);
    }
}
