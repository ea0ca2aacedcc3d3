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
//! body's bounding sphere plus its radius (brute force over the threads).

use super::compound::Compound;
use super::query::pose;
use super::scratch::{Record, Scratch};
use super::sink::{Pose, Sink};
use super::{friction, hunt_crossley};
use crate::math::{Vec3, rotation_from};
use crate::model::{ContactModel, Model, ThreadCapsule};

/// Whether the segment from `a` to `b` comes within `reach` of `centre`.
fn near(a: &Vec3, b: &Vec3, centre: &Vec3, reach: f64) -> bool {
    let d = b - a;
    let l2 = d.norm_squared();
    let t = if l2 > 0.0 {
        ((centre - a).dot(&d) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (a + d * t - centre).norm_squared() <= reach * reach
}

/// Every thread-shape contact of body `b` at pose `at`, calling
/// `out(thread, t, contact)` (`contact` in body axes).
pub(super) fn each_contact(
    cm: &ContactModel,
    shape: &Compound,
    at: &Pose,
    r: &[Vec3],
    mut out: impl FnMut(&ThreadCapsule, f64, &super::compound::BodyContact),
) {
    for th in &cm.threads {
        let (ri, rj) = (r[th.i as usize], r[th.j as usize]);
        if !near(&ri, &rj, &at.r, shape.bound_radius_m + th.radius_m) {
            continue;
        }
        let (a, b) = (at.c * (ri - at.r), at.c * (rj - at.r));
        shape.segment_contacts(&a, &b, th.radius_m, |t, k| {
            if t > 0.0 && t < 1.0 {
                out(th, t, &k);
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
    target: bool,
    records: &mut Vec<Record>,
) {
    let ct = at.c.transpose();
    each_contact(cm, shape, at, r, |th, t, k| {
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
        each_contact(cm, shape, &at, r, |_, _, k| {
            e += hunt_crossley::elastic_energy(k.depth_m, cm.k_c);
        });
    }
    e
}
