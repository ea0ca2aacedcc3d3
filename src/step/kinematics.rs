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

/// Drift flat positions `r += h v` and copy them and `v` into the point
/// arrays; with `TRACK`, return the largest |new_k - old_k|^2 (as
/// [`copy_tracking`], in the same pass, four running maxima).
fn drift_points<const TRACK: bool>(
    (dst_r, dst_v): (&mut [Vec3], &mut [Vec3]),
    r: &mut [f64],
    v: &[f64],
    h: f64,
) -> f64 {
    let mut m = [0.0f64; 4];
    let mut dst = dst_r.chunks_exact_mut(4).zip(dst_v.chunks_exact_mut(4));
    let mut src = r.chunks_exact_mut(12).zip(v.chunks_exact(12));
    for ((dr, dv), (sr, sv)) in (&mut dst).zip(&mut src) {
        for l in 0..4 {
            let (x, w) = (&mut sr[3 * l..3 * l + 3], &sv[3 * l..3 * l + 3]);
            m[l] = m[l].max(drift_one::<TRACK>(&mut dr[l], &mut dv[l], x, w, h));
        }
    }
    let n4 = dst_r.len() / 4 * 4;
    let tail_dst = dst_r[n4..].iter_mut().zip(dst_v[n4..].iter_mut());
    let tail_src = r[3 * n4..]
        .chunks_exact_mut(3)
        .zip(v[3 * n4..].chunks_exact(3));
    for ((dr, dv), (x, w)) in tail_dst.zip(tail_src) {
        m[0] = m[0].max(drift_one::<TRACK>(dr, dv, x, w, h));
    }
    m[0].max(m[1]).max(m[2].max(m[3]))
}

/// One point of [`drift_points`]: its squared displacement with `TRACK`, else 0.
#[inline(always)]
fn drift_one<const TRACK: bool>(
    dr: &mut Vec3,
    dv: &mut Vec3,
    x: &mut [f64],
    w: &[f64],
    h: f64,
) -> f64 {
    for c in 0..3 {
        x[c] += h * w[c];
    }
    let new = Vec3::new(x[0], x[1], x[2]);
    let d2 = if TRACK {
        (new - *dr).norm_squared()
    } else {
        0.0
    };
    *dr = new;
    *dv = Vec3::new(w[0], w[1], w[2]);
    d2
}

impl Dynamics<'_> {
    /// Point kinematics and body rotations from `y` into the workspace.
    pub fn kinematics(&mut self, y: &[f64]) {
        let (lay, n) = (self.model.layout, self.model.n_nodes());
        let (r, v) = (
            &y[lay.node_r(0)..lay.node_r(n)],
            &y[lay.node_v(0)..lay.node_v(n)],
        );
        // contact only: largest squared displacement since the previous call
        let (dst_r, dst_v) = (&mut self.ws.r[..n], &mut self.ws.v[..n]);
        let d2 = if self.model.contact.is_some() {
            copy_tracking(dst_r, dst_v, r, v)
        } else {
            copy_points(dst_r, dst_v, r, v);
            0.0
        };
        self.body_kinematics(y, d2);
    }

    /// [`Self::kinematics`] after the node positions drift `x += h v` in
    /// `y`, in the same pass (verlet's drift).
    pub fn drift_kinematics(&mut self, y: &mut [f64], h: f64) {
        let (lay, n) = (self.model.layout, self.model.n_nodes());
        let (x, rest) = y.split_at_mut(lay.node_v(0));
        let (r, v) = (&mut x[lay.node_r(0)..lay.node_r(n)], &rest[..3 * n]);
        let dst = (&mut self.ws.r[..n], &mut self.ws.v[..n]);
        let d2 = if self.model.contact.is_some() {
            drift_points::<true>(dst, r, v, h)
        } else {
            drift_points::<false>(dst, r, v, h)
        };
        self.body_kinematics(y, d2);
    }

    /// Body rotations, masses and attachment points from `y`; `d2` is the
    /// nodes' largest squared displacement, for the drift bound.
    fn body_kinematics(&mut self, y: &[f64], mut d2: f64) {
        let m = self.model;
        let lay = &m.layout;
        let n = m.n_nodes();
        let ws = &mut *self.ws;
        let track = m.contact.is_some();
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
    use super::{Vec3, copy_tracking, drift_points};

    /// The fused copy (and the drifting one) against the plain one, for counts around the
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
                // drifting by h = 1 from r - v lands on r
                let mut back: Vec<f64> = r.iter().zip(&v).map(|(x, w)| x - w).collect();
                let (mut drift_r, mut drift_v) = (old.clone(), dst_v.clone());
                let d2_drift =
                    drift_points::<true>((&mut drift_r, &mut drift_v), &mut back, &v, 1.0);
                let d2 = copy_tracking(&mut old, &mut dst_v, &r, &v);
                assert_eq!(back, r, "n = {n}");
                assert_eq!(
                    (d2_drift, &drift_r, &drift_v),
                    (d2, &old, &dst_v),
                    "n = {n}"
                );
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
