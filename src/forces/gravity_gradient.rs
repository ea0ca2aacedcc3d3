//! Gravity-gradient torque on a rigid body (paper eq. 18):
//! M = (3 mu / |R|^3) c x (I c), with c the unit position vector of the
//! centre of mass expressed in body axes.

use crate::math::{Mat3, Vec3};

/// Torque in body axes [N m] for absolute position `r_eci` \[m\] rotated to
/// body axes by `c_eci_to_body`.
#[inline]
pub fn torque_body(r_eci: &Vec3, c_eci_to_body: &Mat3, inertia_body: &Mat3, mu: f64) -> Vec3 {
    let rn = r_eci.norm();
    let c = c_eci_to_body * (r_eci / rn);
    (3.0 * mu / (rn * rn * rn)) * c.cross(&(inertia_body * c))
}
