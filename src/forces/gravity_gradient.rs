//! Gravity-gradient torque on a rigid body (paper eq. 18):
//! M = (3 mu / |R|^3) c x (I c), with c the unit position vector of the
//! centre of mass expressed in body axes; the torque of MacCullagh's
//! potential V = -(mu / (2 |R|^3)) (tr I - 3 c.I c), which the ledger books.
//! V also depends on R: its force -grad V on the centre of mass (of order
//! 3 mu I / R^4, 1e-12 N for a 100 kg box) is applied too, without which
//! an orbiting, turning body would trade V against nothing.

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

/// The force -grad_R V of MacCullagh's potential on the centre of mass,
/// ECI \[N\]: with I_E = C^T I C the inertia in ECI axes,
/// F = -(3 mu / (2 R^5)) [(tr I - 5 u.I_E u) R + 2 I_E R], u = R / |R|.
#[inline]
pub fn force_eci(r_eci: &Vec3, c_eci_to_body: &Mat3, inertia_body: &Mat3, mu: f64) -> Vec3 {
    let rn = r_eci.norm();
    let u_body = c_eci_to_body * (r_eci / rn);
    let i_u_eci = c_eci_to_body.transpose() * (inertia_body * u_body);
    let k = -3.0 * mu / (2.0 * rn.powi(4));
    k * ((inertia_body.trace() - 5.0 * u_body.dot(&(inertia_body * u_body))) * (r_eci / rn)
        + 2.0 * i_u_eci)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_force_is_minus_the_potential_s_gradient_in_position() {
        let r = Vec3::new(6.9e6, 1.0e5, -3.0e5);
        let inertia = Mat3::new(1200.0, 15.0, -7.0, 15.0, 900.0, 22.0, -7.0, 22.0, 1300.0);
        let c = nalgebra::Rotation3::from_euler_angles(0.3, -0.2, 1.1).into_inner();
        let mu = 3.986004418e14;
        let f = force_eci(&r, &c, &inertia, mu);
        let eps = 10.0;
        for k in 0..3 {
            let mut d = Vec3::zeros();
            d[k] = eps;
            let dv = (potential(&(r + d), &c, &inertia, mu)
                - potential(&(r - d), &c, &inertia, mu))
                / (2.0 * eps);
            assert!(
                (dv + f[k]).abs() < 1e-6 * f.norm(),
                "axis {k}: dV {dv}, F {}",
                f[k]
            );
        }
        // a sphere (I = k 1) feels no gradient force
        let sphere = Mat3::identity() * 500.0;
        assert!(force_eci(&r, &c, &sphere, mu).norm() < 1e-15 * f.norm().max(1e-9) * 1e6);
    }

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
