//! What a host reads at a communication point.
//!
//! LVLH here is the chaser's (origin at its centre of mass, X toward the
//! Earth, Z opposite the orbit normal); relative velocities are as seen in
//! that rotating frame. Without an orbit, LVLH means the scene's inertial
//! axes; without a chaser, the reference point is the origin.

use crate::contact::scratch::Scratch;
use crate::diagnostics::{self, Energy};
use crate::math::{Mat3, Vec3, quat_to_xyzw, rotation_from, vec3_at};
use crate::model::{Model, Rigging};
use crate::orbit::{lvlh_axes, lvlh_omega_lvlh};
use crate::state::State;
use crate::workspace::Met;

/// Everything a host reads at a communication point.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Outputs {
    /// Tension of the tether segment at its `from` end (the chaser) \[N\].
    pub tether_tension_n: f64,
    /// Largest tether segment tension \[N\].
    pub tether_tension_max_n: f64,
    /// Largest net thread tension \[N\].
    pub net_tension_max_n: f64,
    /// Largest closing-ring segment tension \[N\] (0 without a ring).
    pub closing_tension_max_n: f64,
    /// Target relative to chaser, chaser LVLH \[m\].
    pub rel_r_lvlh_m: [f64; 3],
    /// [m/s]
    pub rel_v_lvlh_m_s: [f64; 3],
    /// \[m\]
    pub rel_distance_m: f64,
    /// Chaser absolute position, ECI \[m\] (scene axes in free space).
    pub chaser_r_eci_m: [f64; 3],
    /// [m/s]
    pub chaser_v_eci_m_s: [f64; 3],
    /// ECI -> body, `[x, y, z, w]`.
    pub chaser_q_eci_to_body: [f64; 4],
    /// [rad/s]
    pub chaser_omega_body_rad_s: [f64; 3],
    /// Target attitude, ECI -> body, `[x, y, z, w]`.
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
    /// Each bullet relative to the chaser, chaser LVLH \[m\], in scene order.
    pub bullet_r_lvlh_m: Vec<[f64; 3]>,
    /// Contact force of the nodes on the target, chaser LVLH axes \[N\].
    pub contact_force_n: [f64; 3],
    /// Contact torque on the target about its centre of mass, target body axes [N m].
    pub contact_torque_n_m: [f64; 3],
    /// Active node-target contacts.
    pub contact_count: i32,
    /// Latched at the first node-target contact (or active now).
    pub contact_impact: bool,
    /// The energy ledger.
    pub energy: Energy,
    /// Chaser mass \[kg\] (falls as it burns propellant).
    pub chaser_mass_kg: f64,
    /// Propellant the chaser has burnt since t = 0 \[kg\].
    pub chaser_propellant_used_kg: f64,
    /// Atmospheric density at the chaser \[kg/m^3\] (0 without drag).
    pub density_kg_m3: f64,
    /// Fraction of the Sun's disc in view at the reference point (1 without srp).
    pub sunlit: f64,
    /// Closest distance between the chaser's and the target's boxes, minus
    /// the deepest penetration when they overlap \[m\] (0 without both).
    pub body_distance_m: f64,
    /// Magnitude of the body-body contact force on the target \[N\] (0
    /// without effect `body_contact`).
    pub body_contact_force_n: f64,
    /// Chaser altitude above the WGS-84 ellipsoid \[m\] (0 in free space).
    pub chaser_altitude_m: f64,
    /// Chaser inertial flight path angle, velocity above the local
    /// horizontal (ECI) \[rad\] (0 in free space).
    pub chaser_flight_path_angle_rad: f64,
    /// Unit vector from the chaser toward the Sun, ECI (0 without an
    /// `orbit.epoch`).
    pub sun_direction_eci: [f64; 3],
    /// Length each closing winch has reeled in \[m\], by bullet (0-based;
    /// empty without a ring): what the winch achieved, not its command.
    pub winch_reeled_actual_m: Vec<f64>,
}

fn arr(v: Vec3) -> [f64; 3] {
    [v.x, v.y, v.z]
}

/// The chaser's LVLH at a state: where it is and how it turns (free
/// space or no chaser: the scene's axes).
pub(crate) struct Lvlh {
    /// Chaser offset from the reference \[m\] and its velocity \[m/s\].
    d_c: Vec3,
    v_c: Vec3,
    /// Rotation ECI -> LVLH and the frame's rate in LVLH axes \[rad/s\].
    c: Mat3,
    w: Vec3,
}

impl Lvlh {
    /// Position \[m\] and velocity \[m/s\] of offset (`d`, `v`) relative to
    /// the chaser, LVLH axes, as seen in the rotating frame.
    pub(crate) fn rel(&self, d: Vec3, v: Vec3) -> (Vec3, Vec3) {
        let r_l = self.c * (d - self.d_c);
        (r_l, self.c * (v - self.v_c) - self.w.cross(&r_l))
    }

    /// A direction (a force) from ECI to LVLH axes.
    pub(crate) fn axes(&self, x_eci: Vec3) -> Vec3 {
        self.c * x_eci
    }

    /// The chaser's LVLH of `state`.
    pub(crate) fn of(model: &Model, state: &State) -> Self {
        let (r_ref, v_ref) = state.reference.state_at(state.t_s);
        let (y, lay) = (&state.y, &model.layout);
        let (d_c, v_c) = match model.roles.chaser {
            Some(c) => (vec3_at(y, lay.body_r(c)), vec3_at(y, lay.body_v(c))),
            None => (Vec3::zeros(), Vec3::zeros()),
        };
        let (r_abs, v_abs) = (r_ref + d_c, v_ref + v_c);
        let (c, w) = if model.orbit.is_some() {
            (lvlh_axes(&r_abs, &v_abs), lvlh_omega_lvlh(&r_abs, &v_abs))
        } else {
            (Mat3::identity(), Vec3::zeros())
        };
        Self { d_c, v_c, c, w }
    }
}

/// What an evaluation at the state left in the workspace: segment
/// tensions, contact results, the environment met.
pub struct Evaluated<'a> {
    /// Tension of each segment \[N\].
    pub tension: &'a [f64],
    /// Contact records and net-on-target sums.
    pub contact: &'a Scratch,
    /// Density and sunlight at the chaser.
    pub met: &'a Met,
}

/// Outputs at `state`, the ring as `rigging` has it, from an evaluation at
/// that state.
pub fn compute(model: &Model, rigging: &Rigging, state: &State, ev: &Evaluated) -> Outputs {
    let (tension, contact) = (ev.tension, ev.contact);
    let mut o = Outputs {
        energy: diagnostics::energy(model, rigging, state),
        density_kg_m3: ev.met.density_kg_m3,
        sunlit: ev.met.sunlit,
        ..Default::default()
    };
    tensions(model, tension, &mut o);
    let (r_ref, v_ref) = state.reference.state_at(state.t_s);
    let y = &state.y;
    let lay = &model.layout;
    let lvlh = Lvlh::of(model, state);
    let (r_abs, v_abs) = (r_ref + lvlh.d_c, v_ref + lvlh.v_c);
    if let Some(c) = model.roles.chaser {
        o.chaser_mass_kg = model.body_mass(&rigging.masses, y, c).0;
        if let (Some(p), Some(k)) = (&model.propulsion, lay.propellant_used()) {
            o.chaser_propellant_used_kg = y[k].min(p.propellant_kg);
        }
        o.chaser_r_eci_m = arr(r_abs);
        o.chaser_v_eci_m_s = arr(v_abs);
        if model.orbit.is_some() {
            o.chaser_altitude_m = crate::orbit::geodetic::latitude_altitude(&r_abs).1;
            o.chaser_flight_path_angle_rad =
                (r_abs.dot(&v_abs) / (r_abs.norm() * v_abs.norm())).asin();
        }
        if let Some(epoch) = &model.epoch {
            let sun = crate::environment::sun::position_eci(epoch.days_since_j2000(state.t_s));
            o.sun_direction_eci = arr((sun - r_abs).normalize());
        }
        o.chaser_q_eci_to_body = quat_of(y, lay.body_q(c));
        o.chaser_omega_body_rad_s = arr(vec3_at(y, lay.body_w(c)));
    }
    if let Some(t) = model.roles.target {
        target(model, y, t, &lvlh, &mut o);
    }
    body_pair(model, y, &mut o);
    o.contact_force_n = arr(lvlh.c * contact.target_force_eci_n);
    o.contact_torque_n_m = arr(contact.target_torque_body_n_m);
    o.contact_count = contact.target_count.min(i32::MAX as usize) as i32;
    o.contact_impact = state.contact_impact || contact.target_count > 0;
    if let Some(ring) = &model.closing {
        o.winch_reeled_actual_m = vec![0.0; model.roles.bullets.len()];
        for (span, &s) in ring.spans.iter().zip(&state.closing_reeled_m) {
            o.winch_reeled_actual_m[span.bullet] = s;
        }
    }
    o.bullet_r_lvlh_m = model
        .roles
        .bullets
        .iter()
        .map(|&b| {
            arr(lvlh
                .rel(vec3_at(y, lay.body_r(b)), vec3_at(y, lay.body_v(b)))
                .0)
        })
        .collect();
    o
}

/// The closest distance between the chaser's and the target's boxes and
/// the force of their contact.
fn body_pair(model: &Model, y: &[f64], o: &mut Outputs) {
    let Some(pair) = &model.pair else { return };
    let poses = crate::contact::body_pair::poses(&model.layout, pair, y);
    o.body_distance_m = crate::contact::body_pair::distance(pair, &poses);
    if let Some(law) = &model.body_contact {
        let mut touches = vec![];
        crate::contact::body_pair::touches(pair, &poses, &mut touches);
        let loads = crate::contact::body_pair::loads(law, &poses, &touches);
        o.body_contact_force_n = loads.force_n[1].norm();
    }
}

/// Tether tension at its first end and the largest of each part.
fn tensions(model: &Model, tension: &[f64], o: &mut Outputs) {
    let roles = &model.roles;
    let max_of = |r: std::ops::Range<usize>| tension[r].iter().copied().fold(0.0, f64::max);
    if !roles.tether.is_empty() {
        o.tether_tension_n = tension[roles.tether.start];
        o.tether_tension_max_n = max_of(roles.tether.clone());
    }
    o.net_tension_max_n = max_of(roles.net.clone());
    o.closing_tension_max_n = max_of(roles.closing.clone());
}

/// The target relative to the chaser, its attitude, rates and angular
/// momentum, split along and across the tow line.
fn target(model: &Model, y: &[f64], t: usize, lvlh: &Lvlh, o: &mut Outputs) {
    let lay = &model.layout;
    let (r_l, v_l) = lvlh.rel(vec3_at(y, lay.body_r(t)), vec3_at(y, lay.body_v(t)));
    o.rel_r_lvlh_m = arr(r_l);
    o.rel_v_lvlh_m_s = arr(v_l);
    o.rel_distance_m = r_l.norm();
    o.target_q_eci_to_body = quat_of(y, lay.body_q(t));
    let w = vec3_at(y, lay.body_w(t));
    o.target_omega_body_rad_s = arr(w);
    let h_body = model.bodies[t].inertia_body * w;
    o.target_h_body_n_m_s = arr(h_body);
    if model.roles.chaser.is_some() {
        let d = lvlh.d_c - vec3_at(y, lay.body_r(t));
        if d.norm() > 0.0 {
            let u_body = rotation_from(y, lay.body_q(t)) * d.normalize();
            let axial = h_body.dot(&u_body);
            o.target_h_tow_axial_n_m_s = axial;
            o.target_h_tow_cross_n_m_s = (h_body - axial * u_body).norm();
        }
    }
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
