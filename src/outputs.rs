//! What a host reads at a communication point.
//!
//! LVLH here is the chaser's (origin at its centre of mass, X toward the
//! Earth, Z opposite the orbit normal); relative velocities are as seen in
//! that rotating frame. Without an orbit, LVLH means the scene's inertial
//! axes; without a chaser, the reference point is the origin.

use crate::contact::stage::Scratch;
use crate::diagnostics::{self, Energy};
use crate::math::{Vec3, quat_to_xyzw, vec3_at};
use crate::model::Model;
use crate::orbit::{lvlh_axes, lvlh_omega_lvlh};
use crate::state::State;
use crate::step::rotation_from;

/// Most bullets reported.
pub const MAX_BULLETS: usize = 8;

#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Outputs {
    /// Tension of the tether segment at its `from` end (the chaser) [N].
    pub tether_tension_n: f64,
    /// Largest tether segment tension [N].
    pub tether_tension_max_n: f64,
    /// Largest net thread tension [N].
    pub net_tension_max_n: f64,
    /// Largest closing-ring segment tension [N] (0 without a ring).
    pub closing_tension_max_n: f64,
    /// Target relative to chaser, chaser LVLH [m].
    pub rel_r_lvlh_m: [f64; 3],
    /// [m/s]
    pub rel_v_lvlh_m_s: [f64; 3],
    /// [m]
    pub rel_distance_m: f64,
    /// Chaser absolute position, ECI [m] (scene axes in free space).
    pub chaser_r_eci_m: [f64; 3],
    /// [m/s]
    pub chaser_v_eci_m_s: [f64; 3],
    /// ECI -> body, `[x, y, z, w]`.
    pub chaser_q_eci_to_body: [f64; 4],
    /// [rad/s]
    pub chaser_omega_body_rad_s: [f64; 3],
    pub target_q_eci_to_body: [f64; 4],
    /// [rad/s]
    pub target_omega_body_rad_s: [f64; 3],
    /// Target angular momentum I w, body axes [N m s].
    pub target_h_body_n_m_s: [f64; 3],
    /// Its component along the tow line, the unit vector from the target's
    /// to the chaser's centre of mass [N m s] (0 without a chaser). A
    /// tension-only tether and net exert no torque about that line.
    pub target_h_tow_axial_n_m_s: f64,
    /// The magnitude of its part across the tow line [N m s]: the tumble and
    /// tail wagging that net friction can damp.
    pub target_h_tow_cross_n_m_s: f64,
    /// Bullets relative to the chaser, chaser LVLH [m].
    pub bullet_r_lvlh_m: [[f64; 3]; MAX_BULLETS],
    /// Contact force of the nodes on the target, chaser LVLH axes [N].
    pub contact_force_n: [f64; 3],
    /// Contact torque on the target about its centre of mass, target body axes [N m].
    pub contact_torque_n_m: [f64; 3],
    /// Active node-target contacts.
    pub contact_count: i32,
    /// Latched at the first node-target contact (or active now).
    pub contact_impact: bool,
    pub energy: Energy,
}

fn arr(v: Vec3) -> [f64; 3] {
    [v.x, v.y, v.z]
}

/// Outputs at `state`; `tension` holds the segment tensions and `contact`
/// the contact results of an evaluation at that state.
pub fn compute(model: &Model, state: &State, tension: &[f64], contact: &Scratch) -> Outputs {
    let y = &state.y;
    let lay = &model.layout;
    let mut o = Outputs {
        energy: diagnostics::energy(model, state),
        ..Default::default()
    };
    let roles = &model.roles;
    if !roles.tether.is_empty() {
        o.tether_tension_n = tension[roles.tether.start];
        o.tether_tension_max_n = tension[roles.tether.clone()]
            .iter()
            .copied()
            .fold(0.0, f64::max);
    }
    let max_of = |r: std::ops::Range<usize>| tension[r].iter().copied().fold(0.0, f64::max);
    o.net_tension_max_n = max_of(roles.net.clone());
    o.closing_tension_max_n = max_of(roles.closing.clone());

    let (r_ref, v_ref) = state.reference.state_at(state.t_s);
    let (d_c, v_c) = match roles.chaser {
        Some(c) => (vec3_at(y, lay.body_r(c)), vec3_at(y, lay.body_v(c))),
        None => (Vec3::zeros(), Vec3::zeros()),
    };
    let (r_abs, v_abs) = (r_ref + d_c, v_ref + v_c);
    let (c_lvlh, w_lvlh) = if model.orbit.is_some() {
        (lvlh_axes(&r_abs, &v_abs), lvlh_omega_lvlh(&r_abs, &v_abs))
    } else {
        (crate::math::Mat3::identity(), Vec3::zeros())
    };
    let rel = |d: Vec3, v: Vec3| {
        let r_l = c_lvlh * (d - d_c);
        (r_l, c_lvlh * (v - v_c) - w_lvlh.cross(&r_l))
    };
    if let Some(c) = roles.chaser {
        o.chaser_r_eci_m = arr(r_abs);
        o.chaser_v_eci_m_s = arr(v_abs);
        o.chaser_q_eci_to_body = quat_of(y, lay.body_q(c));
        o.chaser_omega_body_rad_s = arr(vec3_at(y, lay.body_w(c)));
    }
    if let Some(t) = roles.target {
        let (r_l, v_l) = rel(vec3_at(y, lay.body_r(t)), vec3_at(y, lay.body_v(t)));
        o.rel_r_lvlh_m = arr(r_l);
        o.rel_v_lvlh_m_s = arr(v_l);
        o.rel_distance_m = r_l.norm();
        o.target_q_eci_to_body = quat_of(y, lay.body_q(t));
        let w = vec3_at(y, lay.body_w(t));
        o.target_omega_body_rad_s = arr(w);
        let h_body = model.bodies[t].inertia_body * w;
        o.target_h_body_n_m_s = arr(h_body);
        if roles.chaser.is_some() {
            let d = d_c - vec3_at(y, lay.body_r(t));
            if d.norm() > 0.0 {
                let u_body = rotation_from(y, lay.body_q(t)) * d.normalize();
                let axial = h_body.dot(&u_body);
                o.target_h_tow_axial_n_m_s = axial;
                o.target_h_tow_cross_n_m_s = (h_body - axial * u_body).norm();
            }
        }
    }
    o.contact_force_n = arr(c_lvlh * contact.target_force_eci_n);
    o.contact_torque_n_m = arr(contact.target_torque_body_n_m);
    o.contact_count = contact.target_count.min(i32::MAX as usize) as i32;
    o.contact_impact = state.contact_impact || contact.target_count > 0;
    for (k, &b) in roles.bullets.iter().take(MAX_BULLETS).enumerate() {
        o.bullet_r_lvlh_m[k] = arr(rel(vec3_at(y, lay.body_r(b)), vec3_at(y, lay.body_v(b))).0);
    }
    o
}

fn quat_of(y: &[f64], o: usize) -> [f64; 4] {
    let q = nalgebra::UnitQuaternion::from_rotation_matrix(
        &nalgebra::Rotation3::from_matrix_unchecked(rotation_from(y, o)),
    );
    let mut a = quat_to_xyzw(&q);
    // keep the stored sign (w >= 0 is not guaranteed by the matrix round trip)
    let dot: f64 = (0..4).map(|k| a[k] * y[o + k]).sum();
    if dot < 0.0 {
        a.iter_mut().for_each(|x| *x = -*x);
    }
    a
}
