//! Thread-against-body contact (`contact.threads`): each net thread is a
//! capsule of its radius ([`super::segment_box`]). Where its closest point
//! to a box lies strictly inside the segment (at an end, the knot's own
//! sphere is the contact), the Hunt-Crossley law and friction act at that
//! point c = (1 - t) r_i + t r_j, moving at (1 - t) v_i + t v_j; the force
//! is shared by the two knots with the weights 1 - t and t, and the body
//! takes the reaction at c. Momentum is exact, and so is angular momentum:
//! the shares act at r_i and r_j, whose weighted sum is c.
//!
//! Broad phase: a thread is a candidate when its segment comes within the
//! body's bounding sphere plus its radius; per body a cache of the threads
//! within that plus a margin, re-queried by brute force when the drift
//! bound eats the margin, gives the brute-force set at every evaluation.

use super::compound::{Compound, segment_near as near};
use super::query::pose;
use super::scratch::{Record, Scratch, ThreadCache};
use super::sink::{Pose, Sink};
use super::{friction, hunt_crossley};
use crate::math::{Vec3, rotation_from};
use crate::model::{ContactModel, Model, ThreadCapsule};

/// Cache margin in node radii (as the points' cache).
const CACHE_MARGIN_RADII: f64 = 2.0;

/// Relative shrink of the margin: round-off in the drift sum never keeps a stale cache.
const CACHE_MARGIN_SHRINK: f64 = 1e-9;

/// Whether thread `th` comes within the reach of `shape` at `centre` (+ `margin_m`).
fn near_shape(
    th: &ThreadCapsule,
    r: &[Vec3],
    shape: &Compound,
    centre: &Vec3,
    margin_m: f64,
) -> bool {
    let reach = shape.bound_radius_m + th.radius_m + margin_m;
    near(&r[th.i as usize], &r[th.j as usize], centre, reach)
}

/// This evaluation's candidate threads of `shape` at `centre` into
/// `tc.cand`, ascending: the brute-force set, from the cache (re-queried
/// when the drift ate its margin).
pub(super) fn candidates(
    cm: &ContactModel,
    shape: &Compound,
    centre: &Vec3,
    r: &[Vec3],
    drift_m: f64,
    tc: &mut ThreadCache,
) {
    let margin_m = CACHE_MARGIN_RADII * cm.node_radius_m;
    tc.drift_m += drift_m;
    let moved = tc.drift_m + (centre - tc.centre_m).norm();
    if !(tc.valid && moved < margin_m * (1.0 - CACHE_MARGIN_SHRINK)) {
        tc.threads.clear();
        let all = cm.threads.iter().zip(0u32..);
        tc.threads.extend(
            all.filter(|(th, _)| near_shape(th, r, shape, centre, margin_m))
                .map(|(_, k)| k),
        );
        (tc.centre_m, tc.drift_m, tc.valid) = (*centre, 0.0, true);
    }
    tc.cand.clear();
    let cached = tc.threads.iter().copied();
    tc.cand
        .extend(cached.filter(|&k| near_shape(&cm.threads[k as usize], r, shape, centre, 0.0)));
}

/// Every contact of the threads `cand` with `shape` at pose `at`, calling
/// `out(thread, t, contact)` (`contact` in body axes).
fn each_contact(
    cm: &ContactModel,
    shape: &Compound,
    at: &Pose,
    r: &[Vec3],
    cand: impl IntoIterator<Item = u32>,
    mut out: impl FnMut(&ThreadCapsule, f64, &super::compound::BodyContact),
) {
    for k in cand {
        let th = &cm.threads[k as usize];
        if !near_shape(th, r, shape, &at.r, 0.0) {
            continue;
        }
        let (a, b) = (
            at.c * (r[th.i as usize] - at.r),
            at.c * (r[th.j as usize] - at.r),
        );
        shape.segment_contacts(&a, &b, th.radius_m, |t, c| {
            if t > 0.0 && t < 1.0 {
                out(th, t, &c);
            }
        });
    }
}

/// Normal law and friction of every thread contact of body `b`.
#[allow(clippy::too_many_arguments)] // disjoint parts of the workspace
pub(super) fn apply(
    cm: &ContactModel,
    b: usize,
    shape: &Compound,
    at: &Pose,
    (r, v): (&[Vec3], &[Vec3]),
    sink: &mut Sink,
    sc: &mut Scratch,
    (cand, target): (&[u32], bool),
    records: &mut Vec<Record>,
) {
    let ct = at.c.transpose();
    each_contact(cm, shape, at, r, cand.iter().copied(), |th, t, k| {
        let (i, j) = (th.i as usize, th.j as usize);
        let arm = at.c * ((1.0 - t) * r[i] + t * r[j] - at.r);
        let n = ct * k.normal_body;
        let v_a = at.v + ct * at.w.cross(&arm);
        let v_rel = (1.0 - t) * v[i] + t * v[j] - v_a;
        let x_dot = -n.dot(&v_rel);
        let (f_n, p_n) = hunt_crossley::normal_force(k.depth_m, x_dot, cm.k_c, cm.lambda);
        let (f_t, p_t) = if cm.mu > 0.0 {
            let slip = v_rel - n * n.dot(&v_rel);
            friction::force(&slip, cm.mu, f_n, cm.v_s_m_s)
        } else {
            (Vec3::zeros(), 0.0)
        };
        let f = n * f_n + f_t;
        sink.f[i] += (1.0 - t) * f;
        sink.f[j] += t * f;
        sink.body_f[b] -= f;
        let tau = arm.cross(&(at.c * (-f)));
        sink.body_tau[b] += tau;
        *sink.p_dissipated += p_n + p_t;
        if target {
            sc.target_force_eci_n -= f;
            sc.target_torque_body_n_m += tau;
            sc.target_count += 1;
        }
        records.push(Record {
            point: th.i,
            other: th.j,
            w_other: t,
            body: b as u32,
            normal_eci: n,
            arm_body_m: arm,
            depth_m: k.depth_m,
            f_n,
            f_t_eci: f_t,
            v_surface_eci: v_a,
            p_friction_w: p_t,
        });
    });
}

/// Elastic energy stored in thread contacts at state `y` with points at `r` \[J\].
pub fn elastic_energy(model: &Model, cm: &ContactModel, y: &[f64], r: &[Vec3]) -> f64 {
    let mut e = 0.0;
    for (b, shape) in &cm.shapes {
        let (r_b, v_b, w_b) = pose(model, y, *b);
        let c = rotation_from(y, model.layout.body_q(*b));
        let at = Pose {
            r: r_b,
            v: v_b,
            w: w_b,
            c,
        };
        let all = 0..cm.threads.len() as u32;
        each_contact(cm, shape, &at, r, all, |_, _, k| {
            e += hunt_crossley::elastic_energy(k.depth_m, cm.k_c);
        });
    }
    e
}
