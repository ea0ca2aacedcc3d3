//! Contacts at a configuration by brute force: the candidate test the
//! broad phase must reproduce bit for bit, every point-shape contact, and
//! the elastic energy they store (for the ledger and the step bound).

use super::compound::BodyContact;
use super::hunt_crossley;
use crate::math::{Mat3, Vec3, rotation_from, vec3_at};
use crate::model::{ContactModel, Model};

/// Relative shell around a squared radius inside which the sqrt decides.
const WITHIN_SHELL: f64 = 1e-9;

/// `(a - b).norm() <= radius_m`, bit for bit, taking the sqrt only in a
/// thin shell: sqrt is correctly rounded and monotone, so a squared distance
/// clearly inside or outside decides alone.
#[inline]
pub(crate) fn within(a: &Vec3, b: &Vec3, radius_m: f64) -> bool {
    let d2 = (a - b).norm_squared();
    let r2 = radius_m * radius_m;
    if d2 <= r2 * (1.0 - WITHIN_SHELL) {
        true
    } else if d2 > r2 * (1.0 + WITHIN_SHELL) {
        false
    } else {
        d2.sqrt() <= radius_m
    }
}

/// Points of `points` within `radius_m` of `centre` \[m\], by brute force;
/// the same test as the tree's exact leaf test, so the same sets.
pub(crate) fn candidates(
    points: &[u32],
    r: &[Vec3],
    centre: &Vec3,
    radius_m: f64,
    out: &mut Vec<u32>,
) {
    out.clear();
    out.extend(
        points
            .iter()
            .copied()
            .filter(|&p| within(&r[p as usize], centre, radius_m)),
    );
}

/// Body pose from `y`: offset position \[m\], velocity \[m/s\], rate in body axes \[rad/s\].
pub(crate) fn pose(model: &Model, y: &[f64], b: usize) -> (Vec3, Vec3, Vec3) {
    let lay = &model.layout;
    (
        vec3_at(y, lay.body_r(b)),
        vec3_at(y, lay.body_v(b)),
        vec3_at(y, lay.body_w(b)),
    )
}

/// Every point-shape contact at positions `r` (points), calling `out(point, body, contact, p_body)`.
pub(crate) fn each_contact(
    model: &Model,
    cm: &ContactModel,
    y: &[f64],
    r: &[Vec3],
    body_c: &[Mat3],
    cand: &mut Vec<u32>,
    mut out: impl FnMut(usize, usize, &BodyContact, &Vec3),
) {
    for (b, shape) in &cm.shapes {
        let b = *b;
        let (r_b, _, _) = pose(model, y, b);
        candidates(
            &cm.points,
            r,
            &r_b,
            shape.bound_radius_m + cm.node_radius_m,
            cand,
        );
        let c = &body_c[b];
        for &p in cand.iter() {
            let p = p as usize;
            let p_body = c * (r[p] - r_b);
            shape.contacts(&p_body, cm.node_radius_m, |k| out(p, b, &k, &p_body));
        }
    }
}

/// Elastic energy stored in contacts at state `y` with points at `r` \[J\].
pub fn elastic_energy(model: &Model, cm: &ContactModel, y: &[f64], r: &[Vec3]) -> f64 {
    let body_c: Vec<Mat3> = (0..model.bodies.len())
        .map(|b| rotation_from(y, model.layout.body_q(b)))
        .collect();
    let mut e = 0.0;
    let mut cand = vec![];
    each_contact(model, cm, y, r, &body_c, &mut cand, |_, _, k, _| {
        e += hunt_crossley::elastic_energy(k.depth_m, cm.k_c);
    });
    if cm.self_contact {
        let d = 2.0 * cm.node_radius_m;
        let n = model.n_nodes();
        for i in 0..n {
            for j in i + 1..n {
                let x = d - (r[j] - r[i]).norm();
                e += hunt_crossley::elastic_energy(x, cm.k_c);
            }
        }
    }
    e
}
