//! Locally implicit friction after a verlet velocity kick (see
//! [`super::friction`]): each contact of the last evaluation trades its
//! explicit friction impulse for the backward-Euler one.

use super::friction;
use crate::math::vec3_at;
use crate::model::{ContactModel, Masses, Model};
use crate::workspace::Workspace;

/// After a velocity kick of length `c` \[s\]: for each contact of the last
/// evaluation, replace the explicit friction impulse `c f_t` by the
/// backward-Euler one, give the difference back to the body at the contact
/// point, and correct the dissipated-energy entry of `y`.
pub fn kick_friction(
    model: &Model,
    masses: &Masses,
    cm: &ContactModel,
    ws: &Workspace,
    y: &mut [f64],
    c: f64,
) {
    if cm.mu <= 0.0 {
        return;
    }
    let lay = &model.layout;
    let n_nodes = model.n_nodes();
    for rec in &ws.contact.records {
        if rec.f_n <= 0.0 {
            continue;
        }
        let p = rec.point as usize;
        let (o, m) = if p < n_nodes {
            (lay.node_v(p), masses.node_kg[p])
        } else {
            // bullet knot at the bullet's centre of mass: translation only
            let ab = model.attachments[p - n_nodes].body;
            (lay.body_v(ab), model.body_mass(masses, y, ab).0)
        };
        let n = rec.normal_eci;
        let v_pre = vec3_at(y, o) - rec.f_t_eci * (c / m);
        let rel = v_pre - rec.v_surface_eci;
        let s0 = rel - n * n.dot(&rel);
        let sigma0 = s0.norm();
        let beta = c * cm.mu * rec.f_n / m;
        let sigma1 = friction::implicit_slip(sigma0, beta, cm.v_s_m_s);
        let impulse = if sigma0 > 0.0 {
            s0 * (m * (sigma1 - sigma0) / sigma0)
        } else {
            crate::math::Vec3::zeros()
        };
        let v1 = v_pre + impulse / m;
        y[o..o + 3].copy_from_slice(v1.as_slice());
        // the body's explicit reaction was -c f_t: move it to -impulse
        let b = rec.body as usize;
        let props = model.body_props(masses, y, b);
        let m_b = props.mass_kg;
        let dj = impulse - rec.f_t_eci * c;
        let ob = lay.body_v(b);
        let vb = vec3_at(y, ob) - dj / m_b;
        y[ob..ob + 3].copy_from_slice(vb.as_slice());
        let ow = lay.body_w(b);
        let dw = props.inv_inertia_times(&rec.arm_body_m.cross(&(ws.body_c[b] * (-dj))));
        let wb = vec3_at(y, ow) + dw;
        y[ow..ow + 3].copy_from_slice(wb.as_slice());
        y[lay.dissipated()] += impulse.norm() * 0.5 * (sigma0 + sigma1) - c * rec.p_friction_w;
    }
}
