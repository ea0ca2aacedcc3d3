//! The net (knots, threads by role, knot mass) and the bullets that take
//! over their knots; the closing ring is laid out here too (segments later).

use super::R;
use super::checks::*;
use super::closing::{RingPre, closing_ring};
use super::frames::Frames;
use super::points::{BodyInit, Builder, Pt};
use crate::math::Vec3;
use crate::model::net::{planar, plane_axes};
use crate::model::*;
use crate::scene::*;
use std::ops::Range;

/// What the later phases need to know of the net.
pub(super) struct NetPart {
    /// First provisional point of the knots (row-major).
    pub(super) first: usize,
    /// Knots a side (0 without a net).
    pub(super) side: usize,
    /// The net's segments.
    pub(super) segments: Range<usize>,
    /// The closing ring's layout, when the net has one.
    pub(super) ring: Option<RingPre>,
}

/// Knots, threads and bullets of `scene.net`.
pub(super) fn add_net_and_bullets(
    scene: &Scene,
    frames: &Frames,
    bld: &mut Builder,
    roles: &mut Roles,
) -> R<NetPart> {
    let net_first = bld.pts.len();
    let mut net_side = 0;
    let mut ring_pre: Option<RingPre> = None;
    if let Some(net) = &scene.net {
        let size = positive("net.size_m", net.size_m, "m")?;
        let mesh = positive("net.mesh_m", net.mesh_m, "m")?;
        let cells = size / mesh;
        if cells.is_nan() || cells > MAX_NET_CELLS as f64 + 0.5 {
            return Err(SceneError::value(
                "net.mesh_m",
                mesh,
                format!("net.size_m / net.mesh_m = {cells} cells a side; at most {MAX_NET_CELLS}"),
            ));
        }
        let n_cells = cells.round();
        if (cells - n_cells).abs() > 1e-9 * cells
            || n_cells < 2.0
            || !(n_cells as usize).is_multiple_of(2)
        {
            return Err(SceneError::value(
                "net.mesh_m",
                mesh,
                format!(
                    "net.size_m / net.mesh_m = {cells} must be an even integer >= 2 (the medians need a centre line)"
                ),
            ));
        }
        let mat = net.material();
        material("net", &mat)?;
        let th = &net.threads;
        let d_per = positive(
            "net.threads.perimeter_diameter_m",
            th.perimeter_diameter_m,
            "m",
        )?;
        let d_med = positive("net.threads.median_diameter_m", th.median_diameter_m, "m")?;
        let d_oth = positive("net.threads.other_diameter_m", th.other_diameter_m, "m")?;
        let ini = &net.initial;
        let axis = unit3("net.initial.shoot_axis", ini.shoot_axis)?;
        let fold = finite("net.initial.fold_scale", ini.fold_scale)?;
        if !(fold > 0.0 && fold <= 1.0) {
            return Err(SceneError::value(
                "net.initial.fold_scale",
                fold,
                "must be in (0, 1]",
            ));
        }
        let centre = finite3("net.initial.center_m", ini.center_m)?;
        let vel = finite3("net.initial.velocity_m_s", ini.velocity_m_s)?;
        let geo = match net.topology {
            Topology::Planar => planar(n_cells as usize + 1, mesh),
        };
        net_side = geo.side;
        let (e1, e2) = plane_axes(&axis);
        for (k, p) in geo.knots.iter().enumerate() {
            let r_frame = centre + fold * (p.x * e1 + p.y * e2 + p.z * axis);
            let (r, v) = frames.to_eci(ini.frame, r_frame, vel);
            let label = NodeLabel::Net((k / geo.side) as u32, (k % geo.side) as u32);
            bld.pts.push(Pt::Free {
                mass: 0.0,
                r,
                v,
                label,
            });
        }
        for &(a, b, kind) in &geo.threads {
            let d = match kind {
                SegmentKind::NetPerimeter => d_per,
                SegmentKind::NetMedian => d_med,
                _ => d_oth,
            };
            bld.thread(net_first + a, net_first + b, mesh, d, &mat, kind);
        }
        let threads_kg: f64 = (net_first..bld.pts.len())
            .map(|p| match bld.pts[p] {
                Pt::Free { mass, .. } => mass,
                Pt::Attached { .. } => 0.0,
            })
            .sum();
        if let Some(total) = net.mass_kg {
            positive("net.mass_kg", total, "kg")?;
            if total < threads_kg {
                return Err(SceneError::value(
                    "net.mass_kg",
                    total,
                    format!(
                        "must be >= the thread mass {threads_kg:.6} kg computed from density and diameters"
                    ),
                ));
            }
            let knot = (total - threads_kg) / geo.knots.len() as f64;
            for p in net_first..bld.pts.len() {
                bld.add_mass(p, knot);
            }
        }

        // bullets take over their knots
        let n_knots = geo.knots.len();
        // which bullet holds each knot: O(1) duplicate test for any bullet count
        let mut holder: Vec<Option<usize>> = vec![None; n_knots];
        for (k, bs) in scene.bullet.iter().enumerate() {
            let path = format!("bullet[{k}]");
            let mass = positive(&format!("{path}.mass_kg"), bs.mass_kg, "kg")?;
            let (ib, inv_ib) = inertia(&format!("{path}.inertia_kg_m2"), &bs.inertia_kg_m2)?;
            if bs.node >= n_knots {
                return Err(SceneError::value(
                    format!("{path}.node"),
                    bs.node,
                    format!(
                        "net knot index out of range: the net has {n_knots} knots (0..={})",
                        n_knots - 1
                    ),
                ));
            }
            if let Some(j) = holder[bs.node] {
                return Err(SceneError::value(
                    format!("{path}.node"),
                    bs.node,
                    format!("knot already held by bullet[{j}]"),
                ));
            }
            holder[bs.node] = Some(k);
            let speed = non_negative(&format!("{path}.speed_m_s"), bs.speed_m_s, "m/s")?;
            let div = finite(&format!("{path}.divergence_deg"), bs.divergence_deg)?;
            if !(0.0..90.0).contains(&div) {
                return Err(SceneError::value(
                    format!("{path}.divergence_deg"),
                    div,
                    "must be in [0, 90) deg",
                ));
            }
            let p = net_first + bs.node;
            let Pt::Free {
                mass: knot_mass, ..
            } = bld.pts[p]
            else {
                return Err(SceneError::value(
                    format!("{path}.node"),
                    bs.node,
                    "knot already attached",
                ));
            };
            let local = geo.knots[bs.node];
            let out = (local.x * e1 + local.y * e2)
                .try_normalize(1e-12)
                .unwrap_or(Vec3::zeros());
            let dv_frame = speed * (div.to_radians().cos() * axis + div.to_radians().sin() * out);
            let r_frame = centre + fold * (local.x * e1 + local.y * e2);
            let (r, v) = frames.to_eci(ini.frame, r_frame, vel + dv_frame);
            let bi = bld.bodies.len();
            roles.bullets.push(bi);
            bld.bodies.push(Body {
                role: BodyRole::Bullet(k as u32),
                mass_kg: mass + knot_mass,
                inv_inertia_body: inv_ib,
                inertia_body: ib,
                size_m: Vec3::zeros(),
                thrust_axis_body: Vec3::z(),
            });
            bld.inits.push(BodyInit {
                r,
                v,
                q: frames.q_eci_to(ini.frame),
                w: Vec3::zeros(),
            });
            bld.pts[p] = Pt::Attached {
                body: bi,
                p_body: Vec3::zeros(),
            };
        }
        if let Some(spec) = &net.closing {
            ring_pre = Some(closing_ring(
                spec,
                &mat,
                mesh,
                geo.side,
                &holder,
                &roles.bullets,
                net_first,
            )?);
        }
    } else if !scene.bullet.is_empty() {
        return Err(SceneError::new(
            "bullet",
            "bullets hold net knots, but the scene has no [net]",
        ));
    }
    Ok(NetPart {
        first: net_first,
        side: net_side,
        segments: 0..bld.segs.len(),
        ring: ring_pre,
    })
}
