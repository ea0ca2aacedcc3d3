//! The tether: a straight chain of beads between its two ends (bodies'
//! tether points or the net's centre knot), velocities interpolated.

use super::R;
use super::checks::{MAX_TETHER_SEGMENTS, material, positive};
use super::net::NetPart;
use super::points::{Builder, Pt};
use crate::math::Vec3;
use crate::model::{NodeLabel, Roles, SegmentKind};
use crate::scene::{Scene, SceneError, TetherEnd};
use std::ops::Range;

/// Beads and segments of `scene.tether`; returns the tether's segments.
pub(super) fn add_tether(
    scene: &Scene,
    net: &NetPart,
    tether_points: &[(usize, Vec3)],
    roles: &Roles,
    bld: &mut Builder,
) -> R<Range<usize>> {
    let mut tether_segments = net.segments.end..net.segments.end;
    if let Some(t) = &scene.tether {
        let len = positive("tether.length_m", t.length_m, "m")?;
        let d = positive("tether.diameter_m", t.diameter_m, "m")?;
        if t.segments == 0 || t.segments > MAX_TETHER_SEGMENTS {
            return Err(SceneError::value(
                "tether.segments",
                t.segments,
                format!("must be in 1..={MAX_TETHER_SEGMENTS}"),
            ));
        }
        let mat = t.material();
        material("tether", &mat)?;
        if t.from == t.to {
            return Err(SceneError::value(
                "tether.to",
                format!("\"{:?}\"", t.to).to_lowercase(),
                "must differ from tether.from",
            ));
        }
        let end = |which: &str, e: TetherEnd, b: &mut Builder| -> R<usize> {
            let want = |role: Option<usize>, name: &str| {
                role.ok_or_else(|| {
                    SceneError::value(
                        format!("tether.{which}"),
                        format!("\"{name}\""),
                        format!("the scene has no [{name}]"),
                    )
                })
            };
            match e {
                TetherEnd::Net => {
                    if net.side == 0 {
                        return Err(SceneError::value(
                            format!("tether.{which}"),
                            "\"net\"",
                            "the scene has no [net]",
                        ));
                    }
                    Ok(net.first + (net.side / 2) * net.side + net.side / 2)
                }
                TetherEnd::Chaser | TetherEnd::Target => {
                    let bi = if e == TetherEnd::Chaser {
                        want(roles.chaser, "chaser")?
                    } else {
                        want(roles.target, "target")?
                    };
                    let p_body = tether_points
                        .iter()
                        .find(|(i, _)| *i == bi)
                        .map(|(_, p)| *p)
                        .unwrap_or_default();
                    b.pts.push(Pt::Attached { body: bi, p_body });
                    Ok(b.pts.len() - 1)
                }
            }
        };
        let a = end("from", t.from, bld)?;
        let b = end("to", t.to, bld)?;
        let (ra, va) = bld.point_state(a);
        let (rb, vb) = bld.point_state(b);
        let span = (rb - ra).norm();
        if span > len * (1.0 + 1e-9) {
            return Err(SceneError::value(
                "tether.length_m",
                len,
                format!(
                    "the tether ends start {span} m apart: the tether must not start stretched"
                ),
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
        tether_segments = start..bld.segs.len();
    }

    Ok(tether_segments)
}
