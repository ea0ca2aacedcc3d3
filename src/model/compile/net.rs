//! The net (knots, threads by role, knot mass) and the bullets that take
//! over their knots; the closing ring is laid out here too (segments later).

use super::checks::{
    MAX_NET_CELLS, MAX_NET_KNOTS, MIN_DIRECTION_NORM, R, finite, finite3, inertia, material,
    non_negative, positive, unit3,
};
use super::closing::{Mouth, RingPre, closing_ring};
use super::frames::Frames;
use super::points::{BodyInit, Builder, Pt};
use crate::math::Vec3;
use crate::model::net::{NetGeometry, conical, planar, plane_axes, pyramidal};
use crate::model::{Body, BodyRole, NodeLabel, Roles, SegmentKind};
use crate::scene::{BulletSpec, Frame, NetSpec, Scene, SceneError, Topology};
use std::ops::Range;

/// What the later phases need to know of the net.
pub(super) struct NetPart {
    /// First provisional point of the knots.
    pub(super) first: usize,
    /// Knots a side of a planar net (0 without a net or for a 3-D one).
    pub(super) side: usize,
    /// Knots of the net, numbered as its generator does (0 without a net).
    pub(super) knots: usize,
    /// The knot a tether end `"net"` attaches to (`None` without a net).
    pub(super) tether_knot: Option<usize>,
    /// The net's segments.
    pub(super) segments: Range<usize>,
    /// The closing ring's layout, when the net has one.
    pub(super) ring: Option<RingPre>,
}

/// The net's placement: shooting axis and its plane, centre, fold, velocity.
struct Placement {
    axis: Vec3,
    e1: Vec3,
    e2: Vec3,
    centre: Vec3,
    fold: f64,
    velocity: Vec3,
}

/// Knots, threads and bullets of `scene.net`.
pub(super) fn add_net_and_bullets(
    scene: &Scene,
    frames: &Frames,
    bld: &mut Builder,
    roles: &mut Roles,
) -> R<NetPart> {
    let first = bld.pts.len();
    let Some(net) = &scene.net else {
        if !scene.bullet.is_empty() {
            return Err(SceneError::new(
                "bullet",
                "bullets hold net knots, but the scene has no [net]",
            ));
        }
        return Ok(NetPart {
            first,
            side: 0,
            knots: 0,
            tether_knot: None,
            segments: 0..bld.segs.len(),
            ring: None,
        });
    };
    let geo = geometry(net)?;
    let diameters = diameters(net)?;
    let place = placement(net)?;
    add_knots(net, &geo, &place, frames, bld);
    add_threads(net, &geo, diameters, first, bld);
    spread_knot_mass(net, geo.knots.len(), first, bld)?;
    let at = Shot {
        geo: &geo,
        place: &place,
        frames,
        frame: net.initial.frame,
        first,
    };
    let holder = add_bullets(scene, &at, bld, roles)?;
    let ring = match &net.closing {
        Some(spec) => {
            let mouth = Mouth {
                knots: &geo.mouth,
                thread_m: geo.mouth_thread_m,
                thread_name: match net.topology {
                    Topology::Conical => "the mouth chord net.size_m * sin(pi / net.meridians)",
                    _ => "net.mesh_m",
                },
                holder: &holder,
                bullet_bodies: &roles.bullets,
                net_first: first,
            };
            Some(closing_ring(spec, &net.material(), &mouth)?)
        }
        None => None,
    };
    Ok(NetPart {
        first,
        side: geo.side,
        knots: geo.knots.len(),
        tether_knot: Some(geo.tether_knot),
        segments: 0..bld.segs.len(),
        ring,
    })
}

/// The topology's generator, its keys checked: `net.size_m` and
/// `net.mesh_m` always, `net.rings` and `net.meridians` where they apply.
fn geometry(net: &NetSpec) -> R<NetGeometry> {
    let size = positive("net.size_m", net.size_m, "m")?;
    let mesh = positive("net.mesh_m", net.mesh_m, "m")?;
    let shell_key = |key: &str, given: bool, wanted: bool| match (given, wanted) {
        (true, false) => Err(SceneError::new(
            format!("net.{key}"),
            format!("is not a key of topology {:?}", net.topology).to_lowercase(),
        )),
        (false, true) => Err(SceneError::new(
            "net",
            format!("missing key `{key}` (topology {:?})", net.topology).to_lowercase(),
        )),
        _ => Ok(()),
    };
    let planar_net = net.topology == Topology::Planar;
    shell_key("rings", net.rings.is_some(), !planar_net)?;
    shell_key(
        "meridians",
        net.meridians.is_some(),
        net.topology == Topology::Conical,
    )?;
    if net.diagonals && !planar_net {
        return Err(SceneError::value(
            "net.diagonals",
            true,
            format!(
                "only a planar net has cell diagonals, not a {:?} one",
                net.topology
            )
            .to_lowercase(),
        ));
    }
    Ok(match net.topology {
        Topology::Planar => planar(cells(size, mesh, "a side")? + 1, mesh, net.diagonals),
        Topology::Conical => {
            let rings = count("net.rings", net.rings, 1, MAX_NET_CELLS)?;
            let meridians = count("net.meridians", net.meridians, 3, 4 * MAX_NET_CELLS)?;
            knot_cap(rings, meridians)?;
            let depth = depth(size / 2.0, rings, mesh, "radius")?;
            conical(size / 2.0, depth, rings, meridians)
        }
        Topology::Pyramidal => {
            let n = cells(size, mesh, "per mouth edge")?;
            let rings = count("net.rings", net.rings, 1, MAX_NET_CELLS)?;
            knot_cap(rings, 4 * n)?;
            let depth = depth(size / 2.0, rings, mesh, "half side")?;
            pyramidal(size, n, depth, rings)
        }
    })
}

/// `size / mesh`: an integer count of cells `what` (a side, per mouth
/// edge) in 1..=[`MAX_NET_CELLS`].
fn cells(size: f64, mesh: f64, what: &str) -> R<usize> {
    let cells = size / mesh;
    if cells.is_nan() || cells > MAX_NET_CELLS as f64 + 0.5 {
        return Err(SceneError::value(
            "net.mesh_m",
            mesh,
            format!("net.size_m / net.mesh_m = {cells} cells {what}; at most {MAX_NET_CELLS}"),
        ));
    }
    let n_cells = cells.round();
    // size / mesh is rounded: a relative 1e-9 is round-off, more is a misfit
    if (cells - n_cells).abs() > 1e-9 * cells || n_cells < 1.0 {
        return Err(SceneError::value(
            "net.mesh_m",
            mesh,
            format!("net.size_m / net.mesh_m = {cells} must be an integer >= 1 (cells {what})"),
        ));
    }
    Ok(n_cells as usize)
}

/// A count key in `lo..=hi`.
fn count(path: &str, v: Option<usize>, lo: usize, hi: usize) -> R<usize> {
    let v = v.unwrap_or(0);
    if (lo..=hi).contains(&v) {
        Ok(v)
    } else {
        Err(SceneError::value(
            path,
            v,
            format!("must be in {lo}..={hi}"),
        ))
    }
}

/// A 3-D net of `rings` x `per_ring` knots and its apex within [`MAX_NET_KNOTS`].
fn knot_cap(rings: usize, per_ring: usize) -> R<()> {
    let knots = rings * per_ring + 1;
    if knots > MAX_NET_KNOTS {
        return Err(SceneError::value(
            "net.rings",
            rings,
            format!(
                "{rings} rings of {per_ring} knots and the apex make {knots} knots; at most {MAX_NET_KNOTS}"
            ),
        ));
    }
    Ok(())
}

/// Mouth plane to apex \[m\]: the slant `rings * mesh` (cone: a generatrix;
/// pyramid: a face's mid-line) is the hypotenuse over the mouth's `r`.
fn depth(r: f64, rings: usize, mesh: f64, what: &str) -> R<f64> {
    let slant = rings as f64 * mesh;
    let depth = ((slant - r) * (slant + r)).sqrt();
    if !(depth.is_finite() && depth > 0.0) {
        return Err(SceneError::value(
            "net.rings",
            rings,
            format!(
                "the slant net.rings * net.mesh_m = {slant} m must exceed the mouth's {what} {r} m \
                 (the apex lies sqrt(slant^2 - {what}^2) behind the mouth)"
            ),
        ));
    }
    Ok(depth)
}

impl Placement {
    /// Knot `p` of the deployed net, folded, in the scene frame \[m\].
    fn folded(&self, p: &Vec3) -> Vec3 {
        self.centre + self.fold * (p.x * self.e1 + p.y * self.e2 + p.z * self.axis)
    }
}

fn placement(net: &NetSpec) -> R<Placement> {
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
    let velocity = finite3("net.initial.velocity_m_s", ini.velocity_m_s)?;
    let (e1, e2) = plane_axes(&axis);
    Ok(Placement {
        axis,
        e1,
        e2,
        centre,
        fold,
        velocity,
    })
}

/// One free point per knot, folded about the centre, all at the net's velocity.
/// Every distance shrinks by the fold: a folded net's threads are all slack.
fn add_knots(net: &NetSpec, geo: &NetGeometry, at: &Placement, frames: &Frames, bld: &mut Builder) {
    for (k, p) in geo.knots.iter().enumerate() {
        let (r, v) = frames.to_eci(net.initial.frame, at.folded(p), at.velocity);
        let label = NodeLabel::Net((k / geo.columns) as u32, (k % geo.columns) as u32);
        bld.pts.push(Pt::Free {
            mass: 0.0,
            r,
            v,
            label,
        });
    }
}

/// The net's material, checked, and its perimeter, median and other thread diameters \[m\].
fn diameters(net: &NetSpec) -> R<[f64; 3]> {
    material("net", &net.material())?;
    let th = &net.threads;
    let d_per = positive(
        "net.threads.perimeter_diameter_m",
        th.perimeter_diameter_m,
        "m",
    )?;
    let d_med = positive("net.threads.median_diameter_m", th.median_diameter_m, "m")?;
    let d_oth = positive("net.threads.other_diameter_m", th.other_diameter_m, "m")?;
    Ok([d_per, d_med, d_oth])
}

/// Every thread at its deployed length with its class's diameter.
fn add_threads(
    net: &NetSpec,
    geo: &NetGeometry,
    [d_per, d_med, d_oth]: [f64; 3],
    first: usize,
    bld: &mut Builder,
) {
    let mat = net.material();
    for t in &geo.threads {
        let d = match t.kind {
            SegmentKind::NetPerimeter => d_per,
            SegmentKind::NetMedian => d_med,
            _ => d_oth,
        };
        bld.thread(first + t.a, first + t.b, t.length_m, d, &mat, t.kind);
    }
}

/// `net.mass_kg` beyond the threads' own mass, shared equally by the knots.
fn spread_knot_mass(net: &NetSpec, n_knots: usize, first: usize, bld: &mut Builder) -> R<()> {
    let Some(total) = net.mass_kg else {
        return Ok(());
    };
    let threads_kg: f64 = (first..bld.pts.len())
        .map(|p| match bld.pts[p] {
            Pt::Free { mass, .. } => mass,
            Pt::Attached { .. } => 0.0,
        })
        .sum();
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
    let knot = (total - threads_kg) / n_knots as f64;
    for p in first..bld.pts.len() {
        bld.add_mass(p, knot);
    }
    Ok(())
}

/// Where the bullets start: the net's knots, placement and frame.
struct Shot<'a> {
    geo: &'a NetGeometry,
    place: &'a Placement,
    frames: &'a Frames,
    frame: Frame,
    /// First provisional point of the knots.
    first: usize,
}

/// Bullets take over their knots; returns which bullet holds each knot
/// (an O(1) duplicate test for any bullet count).
fn add_bullets(
    scene: &Scene,
    at: &Shot,
    bld: &mut Builder,
    roles: &mut Roles,
) -> R<Vec<Option<usize>>> {
    let mut holder: Vec<Option<usize>> = vec![None; at.geo.knots.len()];
    for (k, bs) in scene.bullet.iter().enumerate() {
        let bi = add_bullet(k, bs, at, &mut holder, bld)?;
        roles.bullets.push(bi);
    }
    Ok(holder)
}

/// `bullet[k].node`, checked: in range and not held by another bullet.
fn bullet_node(path: &str, bs: &BulletSpec, holder: &[Option<usize>]) -> R<usize> {
    let n_knots = holder.len();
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
    Ok(bs.node)
}

/// Bullet `k` as a body at its knot, shot at its speed and divergence;
/// the knot becomes its attachment. Returns the body index.
fn add_bullet(
    k: usize,
    bs: &BulletSpec,
    at: &Shot,
    holder: &mut [Option<usize>],
    bld: &mut Builder,
) -> R<usize> {
    let path = format!("bullet[{k}]");
    let mass = positive(&format!("{path}.mass_kg"), bs.mass_kg, "kg")?;
    let (ib, inv_ib) = inertia(&format!("{path}.inertia_kg_m2"), &bs.inertia_kg_m2)?;
    let node = bullet_node(&path, bs, holder)?;
    holder[node] = Some(k);
    let speed = non_negative(&format!("{path}.speed_m_s"), bs.speed_m_s, "m/s")?;
    let div = finite(&format!("{path}.divergence_deg"), bs.divergence_deg)?;
    if !(0.0..90.0).contains(&div) {
        return Err(SceneError::value(
            format!("{path}.divergence_deg"),
            div,
            "must be in [0, 90) deg",
        ));
    }
    let p = at.first + node;
    let Pt::Free {
        mass: knot_mass, ..
    } = bld.pts[p]
    else {
        return Err(SceneError::value(
            format!("{path}.node"),
            node,
            "knot already attached",
        ));
    };
    let pl = at.place;
    let local = at.geo.knots[node];
    let out = (local.x * pl.e1 + local.y * pl.e2)
        .try_normalize(MIN_DIRECTION_NORM)
        .unwrap_or(Vec3::zeros());
    let dv_frame = speed * (div.to_radians().cos() * pl.axis + div.to_radians().sin() * out);
    let (r, v) = at
        .frames
        .to_eci(at.frame, pl.folded(&local), pl.velocity + dv_frame);
    let body = Body {
        role: BodyRole::Bullet(k as u32),
        inv_inertia_body: inv_ib,
        inertia_body: ib,
        size_m: Vec3::zeros(),
        thrust_axis_body: Vec3::z(),
        shape: crate::contact::compound::Compound::new(vec![]),
    };
    let init = BodyInit {
        r,
        v,
        q: at.frames.q_eci_to(at.frame),
        w: Vec3::zeros(),
    };
    let bi = bld.add_body(body, mass + knot_mass, init);
    bld.pts[p] = Pt::Attached {
        body: bi,
        p_body: Vec3::zeros(),
    };
    Ok(bi)
}
