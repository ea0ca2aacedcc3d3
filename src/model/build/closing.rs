//! The closing ring along the planar net's mouth, through the bullets' knots.

use super::R;
use super::checks::*;
use super::points::Builder;
use crate::model::*;
use crate::scene::*;
use std::ops::Range;

/// The closing ring before points are numbered.
pub(super) struct RingPre {
    /// (bullet number, bullet body, provisional points from its knot to the next bullet's).
    pub(super) spans: Vec<(usize, usize, Vec<usize>)>,
    pub(super) mesh_m: f64,
    pub(super) ea_n: f64,
    pub(super) rho_a_kg_m: f64,
    pub(super) c_n_s_m: f64,
    pub(super) min_segment_m: f64,
}

/// Most closing winches (FMU inputs `winch[1..8].reeled`).
pub(super) const MAX_WINCHES: usize = 8;

/// Validate `[net.closing]` and lay the ring along the planar net's
/// perimeter through the bullets' knots (`holder[knot]` = bullet number).
pub(super) fn closing_ring(
    spec: &ClosingSpec,
    net_mat: &Material,
    mesh_m: f64,
    side: usize,
    holder: &[Option<usize>],
    bullet_bodies: &[usize],
    net_first: usize,
) -> R<RingPre> {
    let d = positive("net.closing.diameter_m", spec.diameter_m, "m")?;
    let mat = spec.material(net_mat);
    material("net.closing", &mat)?;
    let min_segment_m = match spec.min_segment_m {
        Some(l) => {
            let l = positive("net.closing.min_segment_m", l, "m")?;
            if l > mesh_m {
                return Err(SceneError::value(
                    "net.closing.min_segment_m",
                    l,
                    format!(
                        "must be <= net.mesh_m = {mesh_m} m (the ring starts at one segment per mesh)"
                    ),
                ));
            }
            l
        }
        None => 0.5 * mesh_m,
    };
    if bullet_bodies.is_empty() {
        return Err(SceneError::new(
            "net.closing",
            "the closing ring needs at least one [[bullet]] to hold a winch",
        ));
    }
    if bullet_bodies.len() > MAX_WINCHES {
        return Err(SceneError::value(
            "net.closing",
            format!("{} bullets", bullet_bodies.len()),
            format!(
                "every bullet holds a winch: at most {MAX_WINCHES} (FMU inputs winch[1..{MAX_WINCHES}])"
            ),
        ));
    }
    // perimeter knots in order: row 0, last column, last row back, first column back
    let n = side;
    let mut perimeter: Vec<usize> = (0..n).collect();
    perimeter.extend((1..n).map(|r| r * n + n - 1));
    perimeter.extend((0..n - 1).rev().map(|c| (n - 1) * n + c));
    perimeter.extend((1..n - 1).rev().map(|r| r * n));
    let on_ring: Vec<(usize, usize)> = perimeter
        .iter()
        .enumerate()
        .filter_map(|(pos, &knot)| holder[knot].map(|b| (pos, b)))
        .collect();
    if on_ring.len() != bullet_bodies.len() {
        let off = (0..bullet_bodies.len())
            .find(|b| !on_ring.iter().any(|(_, x)| x == b))
            .unwrap_or(0);
        return Err(SceneError::new(
            format!("bullet[{off}].node"),
            "is not on the net's perimeter: with [net.closing] every bullet holds a winch on the mouth",
        ));
    }
    let np = perimeter.len();
    let mut spans = vec![];
    for (i, &(pos, bullet)) in on_ring.iter().enumerate() {
        let next = on_ring[(i + 1) % on_ring.len()].0;
        let gaps = if next > pos {
            next - pos
        } else {
            next + np - pos
        };
        let pts = (0..=gaps)
            .map(|g| net_first + perimeter[(pos + g) % np])
            .collect();
        spans.push((bullet, bullet_bodies[bullet], pts));
    }
    spans.sort_by_key(|s| s.0);
    let area = std::f64::consts::PI * d * d / 4.0;
    let ea_n = mat.youngs_modulus_pa * area;
    let rho_a_kg_m = mat.density_kg_m3 * area;
    let c_n_s_m = match (mat.damping_ratio, mat.damping_n_s_m) {
        // c = 2 xi sqrt(m_s k) = 2 xi sqrt(rho E) A: no l0 in it
        (Some(xi), _) => 2.0 * xi * (rho_a_kg_m * ea_n).sqrt(),
        (None, Some(c)) => c,
        (None, None) => 0.0,
    };
    let ring_kg = rho_a_kg_m * np as f64 * mesh_m;
    if !(ring_kg.is_finite() && ring_kg > 0.0 && ea_n.is_finite() && c_n_s_m.is_finite()) {
        return Err(SceneError::new(
            "net.closing",
            format!(
                "ring mass {ring_kg} kg, E A = {ea_n} N, c = {c_n_s_m} N s/m: must be finite and > 0 \
                 (diameter, modulus or density out of range)"
            ),
        ));
    }
    Ok(RingPre {
        spans,
        mesh_m,
        ea_n,
        rho_a_kg_m,
        c_n_s_m,
        min_segment_m,
    })
}

/// The ring's segments at nominal length (masses follow in [`attach_ring`]).
pub(super) fn add_ring_segments(ring: Option<&RingPre>, bld: &mut Builder) -> Range<usize> {
    let start = bld.segs.len();
    if let Some(pre) = ring {
        for (_, _, pts) in &pre.spans {
            for w in pts.windows(2) {
                let (l0, k) = (pre.mesh_m, pre.ea_n / pre.mesh_m);
                bld.segs
                    .push((w[0], w[1], l0, k, pre.c_n_s_m, SegmentKind::Closing));
            }
        }
    }
    start..bld.segs.len()
}

/// The run-time ring description on the numbered model, configured at zero reel-in.
pub(super) fn attach_ring(model: &mut Model, pre: RingPre, index: &[u32], first_segment: usize) {
    let n_nodes = model.n_nodes();
    let spans: Vec<crate::closing::Span> = pre
        .spans
        .iter()
        .scan(first_segment, |next, (bullet, body, pts)| {
            let m = pts.len() - 1;
            let segs = *next..*next + m;
            *next += m;
            Some(crate::closing::Span {
                winch_body: *body,
                bullet: *bullet,
                points: pts.iter().map(|&p| index[p]).collect(),
                segments: segs,
                length_m: m as f64 * pre.mesh_m,
            })
        })
        .collect();
    let mut particles: Vec<usize> = spans
        .iter()
        .flat_map(|s| s.points.iter())
        .map(|&p| {
            let p = p as usize;
            if p < n_nodes {
                p
            } else {
                n_nodes + model.attachments[p - n_nodes].body
            }
        })
        .collect();
    particles.sort_unstable();
    particles.dedup();
    let base_mass_kg = particles
        .iter()
        .map(|&q| {
            if q < n_nodes {
                model.nodes.mass_kg[q]
            } else {
                model.bodies[q - n_nodes].mass_kg
            }
        })
        .collect();
    let n_spans = spans.len();
    model.closing = Some(crate::closing::ClosingRing {
        spans,
        ea_n: pre.ea_n,
        rho_a_kg_m: pre.rho_a_kg_m,
        c_n_s_m: pre.c_n_s_m,
        min_segment_m: pre.min_segment_m,
        particles,
        base_mass_kg,
    });
    crate::closing::configure(model, &vec![0.0; n_spans]);
}
