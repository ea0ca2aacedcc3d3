//! The mechanical energy of one particle or body in the scene's fields:
//! kinetic (translation and spin), the point-mass and J2 potential, and
//! for a body MacCullagh's gravity-gradient potential. The ledger sums it
//! over the system; a burning chaser's exhaust carries its share away.

use super::{gravity, gravity_gradient};
use crate::math::{Mat3, Vec3};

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
    pub mu: f64,
}

/// Kinetic and potential energy \[J\] of a point mass `m` \[kg\] at absolute
/// position `r_abs` \[m\] moving at `v_abs` \[m/s\].
#[inline]
pub fn point(m: f64, r_abs: &Vec3, v_abs: &Vec3, f: &Fields) -> (f64, f64) {
    let potential = if f.gravity {
        m * gravity::potential(r_abs, f.mu, f.j2)
    } else {
        0.0
    };
    (0.5 * m * v_abs.norm_squared(), potential)
}

/// A rigid body's body: its mass \[kg\], inertia \[kg m^2\], attitude and
/// rates \[rad/s\] (body axes).
pub struct Rigid<'a> {
    /// Mass \[kg\].
    pub mass: f64,
    /// Inertia about the centre of mass, body axes \[kg m^2\].
    pub inertia: &'a Mat3,
    /// Rotation ECI -> body.
    pub c_eci_to_body: &'a Mat3,
    /// Body rates \[rad/s\].
    pub omega_body: &'a Vec3,
}

/// Kinetic and potential energy \[J\] of a rigid body with its centre of
/// mass at `r_abs` moving at `v_abs`.
#[inline]
pub fn body(b: &Rigid, r_abs: &Vec3, v_abs: &Vec3, f: &Fields) -> (f64, f64) {
    let spin = 0.5 * b.omega_body.dot(&(b.inertia * b.omega_body));
    let (kinetic, mut potential) = point(b.mass, r_abs, v_abs, f);
    if f.gradient {
        potential += gravity_gradient::potential(r_abs, b.c_eci_to_body, b.inertia, f.mu);
    }
    (kinetic + spin, potential)
}
