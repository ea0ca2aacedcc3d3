//! The mechanical energy of one particle or body in the scene's fields:
//! kinetic (translation and spin), the point-mass and J2 potential, and
//! for a body MacCullagh's gravity-gradient potential. The ledger sums it
//! over the system; a burning chaser's exhaust carries its share away.

use super::{gravity, gravity_gradient};
use crate::math::{Mat3, Vec3, rotation_from, vec3_at};
use crate::model::{Masses, Model};

/// The fields the potential counts.
#[derive(Debug, Clone, Copy)]
pub struct Fields {
    /// Point-mass gravity on (the potential is 0 without it).
    pub gravity: bool,
    /// J2 on.
    pub j2: bool,
    /// Gravity gradient on (bodies only).
    pub gradient: bool,
    /// Gravitational parameter \[m^3/s^2\].
    pub mu_m3_s2: f64,
}

impl Fields {
    /// The fields `model`'s effects switch on, of parameter `mu_m3_s2`.
    pub fn of(model: &Model, mu_m3_s2: f64) -> Self {
        Self {
            gravity: model.effects.gravity,
            j2: model.effects.j2,
            gradient: model.effects.gravity_gradient,
            mu_m3_s2,
        }
    }
}

/// Kinetic and potential energy \[J\] of a point mass `m` \[kg\] at absolute
/// position `r_abs` \[m\] moving at `v_abs` \[m/s\].
#[inline]
pub fn point(m: f64, r_abs: &Vec3, v_abs: &Vec3, f: &Fields) -> (f64, f64) {
    let potential = if f.gravity {
        m * gravity::potential(r_abs, f.mu_m3_s2, f.j2)
    } else {
        0.0
    };
    (0.5 * m * v_abs.norm_squared(), potential)
}

/// A rigid body's body: its mass \[kg\], inertia \[kg m^2\], attitude and
/// rates \[rad/s\] (body axes).
pub struct Rigid<'a> {
    /// Mass \[kg\].
    pub mass_kg: f64,
    /// Inertia about the centre of mass, body axes \[kg m^2\].
    pub inertia_body_kg_m2: &'a Mat3,
    /// Rotation ECI -> body.
    pub c_eci_to_body: &'a Mat3,
    /// Body rates \[rad/s\].
    pub omega_body: &'a Vec3,
}

/// Kinetic and potential energy \[J\] of a rigid body with its centre of
/// mass at `r_abs` moving at `v_abs`.
#[inline]
pub fn body(b: &Rigid, r_abs: &Vec3, v_abs: &Vec3, f: &Fields) -> (f64, f64) {
    let spin = 0.5 * b.omega_body.dot(&(b.inertia_body_kg_m2 * b.omega_body));
    let (kinetic, mut potential) = point(b.mass_kg, r_abs, v_abs, f);
    if f.gradient {
        potential +=
            gravity_gradient::potential(r_abs, b.c_eci_to_body, b.inertia_body_kg_m2, f.mu_m3_s2);
    }
    (kinetic + spin, potential)
}

/// [`body`] for body `b` of `model` at state `y`, whose offsets are from a
/// reference at absolute `r_ref` \[m\], `v_ref` \[m/s\]; its mass \[kg\] too.
pub fn body_at(
    model: &Model,
    masses: &Masses,
    y: &[f64],
    b: usize,
    fields: &Fields,
    (r_ref, v_ref): (Vec3, Vec3),
) -> (f64, f64, f64) {
    let lay = &model.layout;
    let props = model.body_props(masses, y, b);
    let rigid = Rigid {
        mass_kg: props.mass_kg,
        inertia_body_kg_m2: &props.inertia(),
        c_eci_to_body: &rotation_from(y, lay.body_q(b)),
        omega_body: &vec3_at(y, lay.body_w(b)),
    };
    let (r, v) = (vec3_at(y, lay.body_r(b)), vec3_at(y, lay.body_v(b)));
    let (kinetic, potential) = body(&rigid, &(r_ref + r), &(v_ref + v), fields);
    (kinetic, potential, props.mass_kg)
}
