//! Stage: the chaser against the target ([`crate::contact::body_pair`]).

use super::Dynamics;
use crate::contact::body_pair::{self, Pose};
use crate::math::vec3_at;

impl Dynamics<'_> {
    /// Hunt-Crossley loads of the two bodies' overlapping boxes.
    pub(super) fn body_contact(&mut self, y: &[f64]) {
        let (m, ws) = (self.model, &mut *self.ws);
        let (Some(law), Some(pair)) = (&m.body_contact, &m.pair) else {
            return;
        };
        let lay = &m.layout;
        ws.touches.clear();
        ws.body_contact_n = 0.0;
        // bounding spheres apart (the usual case): nothing to do
        let [a, b] = pair.bodies;
        let apart_m = (vec3_at(y, lay.body_r(b)) - vec3_at(y, lay.body_r(a))).norm();
        if apart_m > pair.shapes[0].bound_radius_m + pair.shapes[1].bound_radius_m {
            return;
        }
        let poses = pair.bodies.map(|b| Pose {
            r_m: vec3_at(y, lay.body_r(b)),
            v_m_s: vec3_at(y, lay.body_v(b)),
            c_eci_to_body: ws.body_c[b],
            omega_body: vec3_at(y, lay.body_w(b)),
        });
        body_pair::touches(pair, &poses, &mut ws.touches);
        let loads = body_pair::loads(law, &poses, &ws.touches);
        for (k, &b) in pair.bodies.iter().enumerate() {
            ws.body_f[b] += loads.force_n[k];
            ws.body_tau[b] += loads.torque_body_n_m[k];
        }
        ws.p_dissipated += loads.dissipated_w;
        ws.body_contact_n = loads.force_n[1].norm();
    }
}
