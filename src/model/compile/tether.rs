//! The tether: a straight chain of beads between its two ends (bodies'
//! tether points or the net's tether knot), velocities interpolated.

use super::checks::{MAX_TETHER_SEGMENTS, R, non_negative, positive};
use super::net::NetPart;
use super::points::{Builder, Pt};
use crate::math::Vec3;
use crate::model::{NodeLabel, Roles, SegmentKind};
use crate::scene::{Material, or_list};
use crate::scene::{Scene, SceneError, TetherEnd, TetherSpec};
use std::ops::Range;

/// A tether end may start up to this relative margin beyond its length
/// (round-off of positions given in another frame).
const STRETCH_TOLERANCE: f64 = 1e-9;

/// Beads and segments of `scene.tether`; returns the tether's segments.
pub(super) fn add_tether(
    scene: &Scene,
    net: &NetPart,
    tether_points: &[(usize, Vec3)],
    roles: &Roles,
    bld: &mut Builder,
) -> R<Range<usize>> {
    let Some(t) = &scene.tether else {
        return Ok(net.segments.end..net.segments.end);
    };
    let (len, d, mat) = check_spec(t)?;
    let ends = Ends {
        net,
        tether_points,
        roles,
    };
    let a = ends.point("from", t.from, bld)?;
    let b = ends.point("to", t.to, bld)?;
    let (ra, va) = bld.point_state(a);
    let (rb, vb) = bld.point_state(b);
    let span = (rb - ra).norm();
    if span > len * (1.0 + STRETCH_TOLERANCE) {
        return Err(SceneError::value(
            "tether.length_m",
            len,
            format!("the tether ends start {span} m apart: the tether must not start stretched"),
        ));
    }
    let n = t.segments;
    let l0 = len / n as f64;
    let mut prev = a;
    let start = bld.segs.len();
    for k in 1..=n {
        let next = if k == n {
            b
        } else {
            let s = k as f64 / n as f64;
            bld.pts.push(Pt::Free {
                mass: 0.0,
                r: ra + (rb - ra) * s,
                v: va + (vb - va) * s,
                label: NodeLabel::Tether(k as u32),
            });
            bld.pts.len() - 1
        };
        bld.thread(prev, next, l0, d, &mat, SegmentKind::Tether);
        prev = next;
    }
    Ok(start..bld.segs.len())
}

/// Length and diameter \[m\] and the segments' material, checked with the
/// segment count and the ends.
fn check_spec(t: &TetherSpec) -> R<(f64, f64, Material)> {
    let len = positive("tether.length_m", t.length_m, "m")?;
    let d = positive("tether.diameter_m", t.diameter_m, "m")?;
    if t.segments == 0 || t.segments > MAX_TETHER_SEGMENTS {
        return Err(SceneError::value(
            "tether.segments",
            t.segments,
            format!("must be in 1..={MAX_TETHER_SEGMENTS}"),
        ));
    }
    let mat = segment_material(t, d)?;
    if t.from == t.to {
        return Err(SceneError::value(
            "tether.to",
            format!("\"{:?}\"", t.to).to_lowercase(),
            "must differ from tether.from",
        ));
    }
    Ok((len, d, mat))
}

/// The tether's material with the damping of each of its segments, from
/// its one damping key (SPEC section 3): a Kelvin-Voigt rod (`damping_ratio`
/// of the first axial mode, or `damping_n_s_m` of the whole tether) gives
/// every segment n times the whole tether's coefficient; the `segment_`
/// keys give each segment its own.
fn segment_material(t: &TetherSpec, d: f64) -> R<Material> {
    let e = positive("tether.youngs_modulus_pa", t.youngs_modulus_pa, "Pa")?;
    let rho = positive("tether.density_kg_m3", t.density_kg_m3, "kg/m^3")?;
    let keys = [
        ("damping_ratio", t.damping_ratio, ""),
        ("damping_n_s_m", t.damping_n_s_m, "N s/m"),
        ("segment_damping_ratio", t.segment_damping_ratio, ""),
        ("segment_damping_n_s_m", t.segment_damping_n_s_m, "N s/m"),
    ];
    let given: Vec<(&str, f64, &str)> = keys
        .iter()
        .filter_map(|&(k, v, unit)| v.map(|v| (k, v, unit)))
        .collect();
    let names: Vec<&str> = keys.iter().map(|k| k.0).collect();
    let &[(key, value, unit)] = given.as_slice() else {
        return Err(SceneError::new(
            "tether",
            match given.as_slice() {
                [] => format!("missing damping: give {}", or_list(&names)),
                [a, b] => format!("give either {} or {}, not both", a.0, b.0),
                _ => format!("give one damping key of {}", or_list(&names)),
            },
        ));
    };
    let x = non_negative(&format!("tether.{key}"), value, unit)?;
    let area = std::f64::consts::PI * d * d / 4.0;
    let n = t.segments as f64;
    let per_segment = |c: f64| Material {
        youngs_modulus_pa: e,
        density_kg_m3: rho,
        damping_ratio: None,
        damping_n_s_m: Some(c),
    };
    Ok(match key {
        // c_line = E A tau / L with tau = 2 xi_1 / omega_1 = 2 xi_1 L / (pi sqrt(E / rho))
        "damping_ratio" => {
            per_segment(n * 2.0 * x / std::f64::consts::PI * area * (e * rho).sqrt())
        }
        "damping_n_s_m" => per_segment(n * x),
        "segment_damping_ratio" => Material {
            damping_ratio: Some(x),
            damping_n_s_m: None,
            ..per_segment(0.0)
        },
        _ => per_segment(x),
    })
}

/// What a tether end can be fixed to.
struct Ends<'a> {
    net: &'a NetPart,
    tether_points: &'a [(usize, Vec3)],
    roles: &'a Roles,
}

impl Ends<'_> {
    /// The provisional point of end `which` (`from` or `to`): the net's
    /// tether knot (its generator's: a planar net's centre, a 3-D net's
    /// apex), or a new attachment at the body's tether point.
    fn point(&self, which: &str, e: TetherEnd, bld: &mut Builder) -> R<usize> {
        let want = |role: Option<usize>, name: &str| {
            role.ok_or_else(|| {
                SceneError::value(
                    format!("tether.{which}"),
                    format!("\"{name}\""),
                    format!("the scene has no [{name}]"),
                )
            })
        };
        let net = self.net;
        let bi = match e {
            TetherEnd::Net => {
                return net.tether_knot.map(|k| net.first + k).ok_or_else(|| {
                    SceneError::value(
                        format!("tether.{which}"),
                        "\"net\"",
                        "the scene has no [net]",
                    )
                });
            }
            TetherEnd::Chaser => want(self.roles.chaser, "chaser")?,
            TetherEnd::Target => want(self.roles.target, "target")?,
        };
        let p_body = self
            .tether_points
            .iter()
            .find(|(i, _)| *i == bi)
            .map(|(_, p)| *p)
            .unwrap_or_default();
        bld.pts.push(Pt::Attached { body: bi, p_body });
        Ok(bld.pts.len() - 1)
    }
}
