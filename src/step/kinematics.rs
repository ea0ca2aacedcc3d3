//! Stage 1: point positions and velocities, body rotations, and (with
//! contact) the drift bound of the lazy broad phase.

use super::Dynamics;
use crate::math::{Vec3, body_point, rotation_from, vec3_at};

/// Relative margin on the drift bound: the rounding of the difference and the sqrt.
const DRIFT_MARGIN: f64 = 1e-9;

/// Largest |new_k - old_k|^2 over the points, `new` flat `[x, y, z, ...]`.
/// Four running maxima, not one: a single chain of `max` is latency bound.
/// Max is exact, so the order does not change the result.
fn max_sq_displacement(old: &[Vec3], new: &[f64]) -> f64 {
    let mut m = [0.0f64; 4];
    let mut olds = old.chunks_exact(4);
    let mut news = new.chunks_exact(12);
    for (o, p) in (&mut olds).zip(&mut news) {
        for l in 0..4 {
            let d = (Vec3::new(p[3 * l], p[3 * l + 1], p[3 * l + 2]) - o[l]).norm_squared();
            m[l] = m[l].max(d);
        }
    }
    for (o, p) in olds
        .remainder()
        .iter()
        .zip(news.remainder().chunks_exact(3))
    {
        m[0] = m[0].max((Vec3::new(p[0], p[1], p[2]) - o).norm_squared());
    }
    m[0].max(m[1]).max(m[2].max(m[3]))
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
        // contact only: largest squared displacement since the previous
        // call, before the copy overwrites the old positions
        let track = m.contact.is_some();
        let mut d2 = if track {
            max_sq_displacement(&ws.r[..n], r)
        } else {
            0.0
        };
        let pairs = ws.r[..n]
            .iter_mut()
            .zip(r.chunks_exact(3))
            .zip(ws.v[..n].iter_mut().zip(v.chunks_exact(3)));
        for ((dst, src), (dv, sv)) in pairs {
            *dst = Vec3::new(src[0], src[1], src[2]);
            *dv = Vec3::new(sv[0], sv[1], sv[2]);
        }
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
