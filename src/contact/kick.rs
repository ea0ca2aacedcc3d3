//! Locally implicit friction after a verlet velocity kick (see
//! [`super::friction`]): each contact of the last evaluation trades its
//! explicit friction impulse for the backward-Euler one.

use super::friction;
use super::scratch::Record;
use crate::math::{Vec3, vec3_at};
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
    // a point's velocity slot and mass: a bullet knot moves with its bullet's
    // centre of mass (translation only)
    let slot = |p: usize, y: &[f64]| {
        if p < n_nodes {
            (lay.node_v(p), masses.node_kg[p])
        } else {
            let ab = model.attachments[p - n_nodes].body;
            (lay.body_v(ab), model.body_mass(masses, y, ab).0)
        }
    };
    for rec in &ws.contact.records {
        if rec.f_n <= 0.0 {
            continue;
        }
        let impulse = if rec.w_other == 0.0 {
            point_kick(rec, slot(rec.point as usize, y), cm, y, c, lay.dissipated())
        } else {
            let ends = [slot(rec.point as usize, y), slot(rec.other as usize, y)];
            thread_kick(rec, ends, cm, y, c, lay.dissipated())
        };
        // the body's explicit reaction was -c f_t: move it to -impulse
        react(model, masses, ws, y, rec, impulse - rec.f_t_eci * c);
    }
}

/// Give the body of contact `rec` the reaction -`dj_eci` \[N s\] of an extra
/// impulse its point received, at the contact point (linear and angular).
pub fn react(
    model: &Model,
    masses: &Masses,
    ws: &Workspace,
    y: &mut [f64],
    rec: &Record,
    dj_eci: Vec3,
) {
    let lay = &model.layout;
    let b = rec.body as usize;
    let props = model.body_props(masses, y, b);
    let ob = lay.body_v(b);
    let vb = vec3_at(y, ob) - dj_eci / props.mass_kg;
    y[ob..ob + 3].copy_from_slice(vb.as_slice());
    let ow = lay.body_w(b);
    let dw = props.inv_inertia_times(&rec.arm_body_m.cross(&(ws.body_c[b] * (-dj_eci))));
    let wb = vec3_at(y, ow) + dw;
    y[ow..ow + 3].copy_from_slice(wb.as_slice());
}

/// The backward-Euler friction impulse of a slip `s0` \[m/s\] at a contact
/// of effective mass `m` \[kg\], and the dissipated-energy correction.
fn implicit_impulse(rec: &Record, s0: Vec3, m: f64, cm: &ContactModel, c: f64) -> (Vec3, f64) {
    let sigma0 = s0.norm();
    let beta = c * cm.mu * rec.f_n / m;
    let sigma1 = friction::implicit_slip(sigma0, beta, cm.v_s_m_s);
    let impulse = if sigma0 > 0.0 {
        s0 * (m * (sigma1 - sigma0) / sigma0)
    } else {
        Vec3::zeros()
    };
    let de = impulse.norm() * 0.5 * (sigma0 + sigma1) - c * rec.p_friction_w;
    (impulse, de)
}

/// A knot's contact: its velocity at slot `o` of mass `m` gets the implicit
/// impulse instead of the explicit one; returns the impulse.
fn point_kick(
    rec: &Record,
    (o, m): (usize, f64),
    cm: &ContactModel,
    y: &mut [f64],
    c: f64,
    dissipated: usize,
) -> Vec3 {
    let n = rec.normal_eci;
    let v_pre = vec3_at(y, o) - rec.f_t_eci * (c / m);
    let rel = v_pre - rec.v_surface_eci;
    let (impulse, de) = implicit_impulse(rec, rel - n * n.dot(&rel), m, cm, c);
    let v1 = v_pre + impulse / m;
    y[o..o + 3].copy_from_slice(v1.as_slice());
    y[dissipated] += de;
    impulse
}

/// A thread's contact: the point at t between its ends (slots and masses
/// `ends`) has the effective mass 1 / ((1 - t)^2 / m_i + t^2 / m_j); the
/// implicit impulse replaces the explicit one, shared by the same weights.
fn thread_kick(
    rec: &Record,
    ends: [(usize, f64); 2],
    cm: &ContactModel,
    y: &mut [f64],
    c: f64,
    dissipated: usize,
) -> Vec3 {
    let w = [1.0 - rec.w_other, rec.w_other];
    let n = rec.normal_eci;
    let v_pre = [0, 1].map(|k| vec3_at(y, ends[k].0) - rec.f_t_eci * (w[k] * c / ends[k].1));
    let m_eff = 1.0 / (w[0] * w[0] / ends[0].1 + w[1] * w[1] / ends[1].1);
    let rel = w[0] * v_pre[0] + w[1] * v_pre[1] - rec.v_surface_eci;
    let (impulse, de) = implicit_impulse(rec, rel - n * n.dot(&rel), m_eff, cm, c);
    for k in 0..2 {
        let o = ends[k].0;
        let v1 = v_pre[k] + impulse * (w[k] / ends[k].1);
        y[o..o + 3].copy_from_slice(v1.as_slice());
    }
    y[dissipated] += de;
    impulse
}
