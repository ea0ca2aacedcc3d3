//! Stage 1: point positions and velocities, body rotations, and (with
//! contact) the drift bound of the lazy broad phase.

use super::Dynamics;
use crate::math::{Vec3, body_point, rotation_from, vec3_at};

/// Relative margin on the drift bound: the rounding of the difference and the sqrt.
const DRIFT_MARGIN: f64 = 1e-9;

/// Copy flat `[x, y, z, ...]` positions `r` and velocities `v` into the
/// point arrays and return the largest |new_k - old_k|^2, in one pass (the
/// old positions are read where they are overwritten). Four running
/// maxima, not one: a single chain of `max` is latency bound. Max is
/// exact, so the order does not change the result.
fn copy_tracking(dst_r: &mut [Vec3], dst_v: &mut [Vec3], r: &[f64], v: &[f64]) -> f64 {
    let mut m = [0.0f64; 4];
    let mut dst = dst_r.chunks_exact_mut(4).zip(dst_v.chunks_exact_mut(4));
    let mut src = r.chunks_exact(12).zip(v.chunks_exact(12));
    for ((dr, dv), (sr, sv)) in (&mut dst).zip(&mut src) {
        for l in 0..4 {
            let new = Vec3::new(sr[3 * l], sr[3 * l + 1], sr[3 * l + 2]);
            m[l] = m[l].max((new - dr[l]).norm_squared());
            dr[l] = new;
            dv[l] = Vec3::new(sv[3 * l], sv[3 * l + 1], sv[3 * l + 2]);
        }
    }
    let n4 = dst_r.len() / 4 * 4;
    let tail_dst = dst_r[n4..].iter_mut().zip(dst_v[n4..].iter_mut());
    let tail_src = r[3 * n4..].chunks_exact(3).zip(v[3 * n4..].chunks_exact(3));
    for ((dr, dv), (sr, sv)) in tail_dst.zip(tail_src) {
        let new = Vec3::new(sr[0], sr[1], sr[2]);
        m[0] = m[0].max((new - *dr).norm_squared());
        *dr = new;
        *dv = Vec3::new(sv[0], sv[1], sv[2]);
    }
    m[0].max(m[1]).max(m[2].max(m[3]))
}

/// Copy flat positions and velocities into the point arrays.
fn copy_points(dst_r: &mut [Vec3], dst_v: &mut [Vec3], r: &[f64], v: &[f64]) {
    let pairs = dst_r
        .iter_mut()
        .zip(r.chunks_exact(3))
        .zip(dst_v.iter_mut().zip(v.chunks_exact(3)));
    for ((dst, src), (dv, sv)) in pairs {
        *dst = Vec3::new(src[0], src[1], src[2]);
        *dv = Vec3::new(sv[0], sv[1], sv[2]);
    }
}

impl Dynamics<'_> {
    /// Point kinematics and body rotations from `y` into the workspace.
    pub fn kinematics(&mut self, y: &[f64]) {
        let m = self.model;
        let lay = &m.layout;
        let n = m.n_nodes();
        let ws = &mut *self.ws;
        let (r, v) = (
            &y[lay.node_r(0)..lay.node_r(n)],
            &y[lay.node_v(0)..lay.node_v(n)],
        );
        // contact only: largest squared displacement since the previous call
        let track = m.contact.is_some();
        let (dst_r, dst_v) = (&mut ws.r[..n], &mut ws.v[..n]);
        let mut d2 = if track {
            copy_tracking(dst_r, dst_v, r, v)
        } else {
            copy_points(dst_r, dst_v, r, v);
            0.0
        };
        for b in 0..m.bodies.len() {
            ws.body_c[b] = rotation_from(y, lay.body_q(b));
            ws.body_kg[b] = m.body_mass(&self.rigging.masses, y, b);
        }
        for (a, att) in m.attachments.iter().enumerate() {
            let b = att.body;
            let (new, v_att) = body_point(
                vec3_at(y, lay.body_r(b)),
                vec3_at(y, lay.body_v(b)),
                &ws.body_c[b].transpose(),
                vec3_at(y, lay.body_w(b)),
                &att.p_body_m,
            );
            if track {
                d2 = d2.max((new - ws.r[n + a]).norm_squared());
            }
            ws.r[n + a] = new;
            ws.v[n + a] = v_att;
        }
        if track {
            ws.drift_m += d2.sqrt() * (1.0 + DRIFT_MARGIN);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{Vec3, copy_tracking};

    /// The fused copy against the plain one, for counts around the
    /// four-lane blocks and the largest displacement in each lane.
    #[test]
    fn copy_tracking_copies_and_finds_the_largest_displacement() {
        for n in 0..11 {
            for big in 0..n.max(1) {
                let r: Vec<f64> = (0..3 * n).map(|k| k as f64 * 0.25).collect();
                let v: Vec<f64> = (0..3 * n).map(|k| -(k as f64)).collect();
                let mut old: Vec<Vec3> = (0..n)
                    .map(|p| Vec3::new(r[3 * p], r[3 * p + 1], r[3 * p + 2] - 0.5))
                    .collect();
                if n > 0 {
                    old[big].x -= 3.0;
                }
                let mut dst_v = vec![Vec3::zeros(); n];
                let d2 = copy_tracking(&mut old, &mut dst_v, &r, &v);
                let expected = if n > 0 { 9.0 + 0.25 } else { 0.0 };
                assert_eq!(d2, expected, "n = {n}, largest at {big}");
                for p in 0..n {
                    assert_eq!(old[p], Vec3::new(r[3 * p], r[3 * p + 1], r[3 * p + 2]));
                    assert_eq!(dst_v[p], Vec3::new(v[3 * p], v[3 * p + 1], v[3 * p + 2]));
                }
            }
        }
    }
}
