//! The closing ring along the net's mouth (the generator's ordered, closed
//! ring of knots), through the bullets' knots.

use super::checks::{R, material, non_negative, positive};
use super::points::{Builder, damping};
use crate::model::{ClosingRing, Model, SegmentKind, Span, WinchActuator};
use crate::scene::{ClosingSpec, Material, SceneError, WinchSpec};
use std::ops::Range;

/// The closing ring before points are numbered.
pub(super) struct RingPre {
    /// (bullet number, bullet body, provisional points from its knot to the next bullet's).
    pub(super) spans: Vec<(usize, usize, Vec<usize>)>,
    /// Nominal length of every ring segment: the mouth's thread \[m\].
    pub(super) gap_m: f64,
    pub(super) diameter_m: f64,
    pub(super) ea_n: f64,
    pub(super) rho_a_kg_m: f64,
    pub(super) c_n_s_m: f64,
    pub(super) min_segment_m: f64,
    pub(super) winch: Option<WinchActuator>,
}

/// The net's mouth and who holds its knots.
pub(super) struct Mouth<'a> {
    /// The mouth's knots in ring order, closed (the last joins the first).
    pub(super) knots: &'a [usize],
    /// Rest length of every mouth thread \[m\].
    pub(super) thread_m: f64,
    /// What names that length in messages (a key or a formula of keys).
    pub(super) thread_name: &'static str,
    /// Bullet number holding each knot, if any.
    pub(super) holder: &'a [Option<usize>],
    /// Body index of each bullet.
    pub(super) bullet_bodies: &'a [usize],
    /// First provisional point of the knots.
    pub(super) net_first: usize,
}

/// Validate `[net.closing]` and lay the ring along the net's mouth
/// through the bullets' knots.
pub(super) fn closing_ring(spec: &ClosingSpec, net_mat: &Material, mouth: &Mouth) -> R<RingPre> {
    let d = positive("net.closing.diameter_m", spec.diameter_m, "m")?;
    let mat = spec.material(net_mat);
    material("net.closing", &mat)?;
    let gap_m = mouth.thread_m;
    let min_segment_m = min_segment(spec, gap_m, mouth.thread_name)?;
    if mouth.bullet_bodies.is_empty() {
        return Err(SceneError::new(
            "net.closing",
            "the closing ring needs at least one [[bullet]] to hold a winch",
        ));
    }
    let spans = spans(mouth.knots, mouth)?;
    let area = std::f64::consts::PI * d * d / 4.0;
    let ea_n = mat.youngs_modulus_pa * area;
    let rho_a_kg_m = mat.density_kg_m3 * area;
    // c = 2 xi sqrt(m_s k) = 2 xi sqrt(rho E) A: no l0 in it
    let c_n_s_m = damping(&mat, rho_a_kg_m, ea_n);
    let ring_kg = rho_a_kg_m * mouth.knots.len() as f64 * gap_m;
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
        gap_m,
        diameter_m: d,
        ea_n,
        rho_a_kg_m,
        c_n_s_m,
        min_segment_m,
        winch: spec.winch.as_ref().map(winch).transpose()?,
    })
}

/// `[net.closing.winch]`, validated.
fn winch(spec: &WinchSpec) -> R<WinchActuator> {
    let max_speed_m_s = positive("net.closing.winch.max_speed_m_s", spec.max_speed_m_s, "m/s")?;
    let max_tension_n = match spec.max_tension_n {
        Some(t) => positive("net.closing.winch.max_tension_n", t, "N")?,
        None => f64::INFINITY,
    };
    let time_constant_s = non_negative(
        "net.closing.winch.time_constant_s",
        spec.time_constant_s,
        "s",
    )?;
    Ok(WinchActuator {
        max_speed_m_s,
        max_tension_n,
        time_constant_s,
    })
}

/// `min_segment_m`, in (0, gap]; default half the mouth's thread `gap_m`
/// (named `name` in the message).
fn min_segment(spec: &ClosingSpec, gap_m: f64, name: &str) -> R<f64> {
    let Some(l) = spec.min_segment_m else {
        return Ok(0.5 * gap_m);
    };
    let l = positive("net.closing.min_segment_m", l, "m")?;
    if l > gap_m {
        return Err(SceneError::value(
            "net.closing.min_segment_m",
            l,
            format!("must be <= {name} = {gap_m} m (the ring starts at one segment per mesh)"),
        ));
    }
    Ok(l)
}

/// One span per bullet, from its knot along the mouth `perimeter` to the next
/// bullet's knot, sorted by bullet number.
fn spans(perimeter: &[usize], mouth: &Mouth) -> R<Vec<(usize, usize, Vec<usize>)>> {
    let on_ring: Vec<(usize, usize)> = perimeter
        .iter()
        .enumerate()
        .filter_map(|(pos, &knot)| mouth.holder[knot].map(|b| (pos, b)))
        .collect();
    if on_ring.len() != mouth.bullet_bodies.len() {
        let off = (0..mouth.bullet_bodies.len())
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
            .map(|g| mouth.net_first + perimeter[(pos + g) % np])
            .collect();
        spans.push((bullet, mouth.bullet_bodies[bullet], pts));
    }
    spans.sort_by_key(|s| s.0);
    Ok(spans)
}

/// The ring's segments at nominal length (masses follow in [`attach_ring`]).
pub(super) fn add_ring_segments(ring: Option<&RingPre>, bld: &mut Builder) -> Range<usize> {
    let start = bld.segs.len();
    if let Some(pre) = ring {
        for (_, _, pts) in &pre.spans {
            for w in pts.windows(2) {
                let (l0, k) = (pre.gap_m, pre.ea_n / pre.gap_m);
                bld.segs
                    .push((w[0], w[1], l0, k, pre.c_n_s_m, SegmentKind::Closing));
                bld.seg_diameter_m.push(pre.diameter_m);
            }
        }
    }
    start..bld.segs.len()
}

/// The ring on the numbered model, its rigging configured at zero reel-in.
pub(super) fn attach_ring(model: &mut Model, pre: RingPre, index: &[u32], first_segment: usize) {
    let spans: Vec<Span> = pre
        .spans
        .iter()
        .scan(first_segment, |next, (bullet, body, pts)| {
            let m = pts.len() - 1;
            let segs = *next..*next + m;
            *next += m;
            let points: Vec<u32> = pts.iter().map(|&p| index[p]).collect();
            Some(Span {
                winch_body: *body,
                bullet: *bullet,
                particles: points
                    .iter()
                    .map(|&p| model.particle_of(p as usize))
                    .collect(),
                points,
                segments: segs,
                length_m: m as f64 * pre.gap_m,
            })
        })
        .collect();
    let mut particles: Vec<usize> = spans.iter().flat_map(|s| s.particles.clone()).collect();
    particles.sort_unstable();
    particles.dedup();
    let masses = &model.rigging.masses;
    let base_mass_kg = particles.iter().map(|&q| masses.particle_kg(q)).collect();
    let ring = ClosingRing {
        spans,
        ea_n: pre.ea_n,
        rho_a_kg_m: pre.rho_a_kg_m,
        c_n_s_m: pre.c_n_s_m,
        min_segment_m: pre.min_segment_m,
        particles,
        base_mass_kg,
        winch: pre.winch,
    };
    ring.configure(&vec![0.0; ring.spans.len()], &mut model.rigging);
    model.closing = Some(ring);
}
