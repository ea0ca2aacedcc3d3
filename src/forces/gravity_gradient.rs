//! Gravity-gradient torque on a rigid body (paper eq. 18):
//! M = (3 mu / |R|^3) c x (I c), with c the unit position vector of the
//! centre of mass expressed in body axes; the torque of MacCullagh's
//! potential V = -(mu / (2 |R|^3)) (tr I - 3 c.I c), which the ledger books.

use crate::math::{Mat3, Vec3};

/// Torque in body axes [N m] for absolute position `r_eci` \[m\] rotated to
/// body axes by `c_eci_to_body`.
#[inline]
pub fn torque_body(r_eci: &Vec3, c_eci_to_body: &Mat3, inertia_body: &Mat3, mu: f64) -> Vec3 {
    let rn = r_eci.norm();
    let c = c_eci_to_body * (r_eci / rn);
    (3.0 * mu / (rn * rn * rn)) * c.cross(&(inertia_body * c))
}

/// MacCullagh's potential of the body's mass distribution beyond its centre
/// of mass \[J\], for absolute position `r_eci` \[m\], attitude
/// `c_eci_to_body` and inertia `inertia_body` \[kg m^2\].
#[inline]
pub fn potential(r_eci: &Vec3, c_eci_to_body: &Mat3, inertia_body: &Mat3, mu: f64) -> f64 {
    let rn = r_eci.norm();
    let c = c_eci_to_body * (r_eci / rn);
    -(mu / (2.0 * rn * rn * rn)) * (inertia_body.trace() - 3.0 * c.dot(&(inertia_body * c)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_torque_is_minus_the_potential_s_derivative_in_attitude() {
        // turn the body by a small angle about each body axis: dV = -M . dtheta
        let r = Vec3::new(6.9e6, 1.0e5, -3.0e5);
        let inertia = Mat3::new(1200.0, 15.0, -7.0, 15.0, 900.0, 22.0, -7.0, 22.0, 1300.0);
        let c0 = nalgebra::Rotation3::from_euler_angles(0.3, -0.2, 1.1).into_inner();
        let mu = 3.986004418e14;
        let m = torque_body(&r, &c0, &inertia, mu);
        let eps = 1e-6;
        for k in 0..3 {
            let mut axis = Vec3::zeros();
            axis[k] = eps;
            // the body turns by +axis: body vectors see the inverse turn
            let turn = nalgebra::Rotation3::new(-axis).into_inner();
            let (up, down) = (turn * c0, turn.transpose() * c0);
            let dv = (potential(&r, &up, &inertia, mu) - potential(&r, &down, &inertia, mu))
                / (2.0 * eps);
            assert!(
                (dv + m[k]).abs() < 1e-6 * m.norm(),
                "axis {k}: dV {dv}, M {}",
                m[k]
            );
        }
    }
}
