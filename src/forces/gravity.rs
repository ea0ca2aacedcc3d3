//! Earth gravity on offsets from the reference orbit.
//!
//! Point mass, without cancellation (Battin's f(q), Encke's method): with
//! r = R + d, q = d.(2R + d)/R^2 and (1+q)^(3/2) - 1 = q (3 + 3q + q^2) /
//! (1 + (1+q)^(3/2)),
//! g(r) - g(R) = -mu/r^3 [d - ((1+q)^(3/2) - 1) R].
//! J2 (Vallado eq. 8-30) at the absolute position r.

use crate::math::Vec3;
use crate::orbit::{J2_EARTH, R_EARTH};

/// Point-mass gravity at `r_ref + d` minus gravity at `r_ref` [m/s^2].
#[inline]
pub fn point_mass_difference(r_ref: &Vec3, d: &Vec3, mu: f64) -> Vec3 {
    let rr2 = r_ref.norm_squared();
    let q = d.dot(&(2.0 * r_ref + d)) / rr2;
    let opq = 1.0 + q;
    let s = opq * opq.sqrt(); // (1+q)^(3/2) without powf: 4x cheaper, hot per node

    let fq = q * (3.0 + 3.0 * q + q * q) / (1.0 + s);
    let r3 = s * rr2 * rr2.sqrt(); // |r|^3 = (1+q)^(3/2) |R|^3
    -(mu / r3) * (d - fq * r_ref)
}

/// Point-mass gravity at absolute position `r` [m/s^2].
#[inline]
pub fn point_mass(r: &Vec3, mu: f64) -> Vec3 {
    let n = r.norm();
    -(mu / (n * n * n)) * r
}

/// J2 acceleration at absolute ECI position `r` [m/s^2].
#[inline]
pub fn j2(r: &Vec3, mu: f64) -> Vec3 {
    let r2 = r.norm_squared();
    let rn = r2.sqrt();
    let z2 = r.z * r.z / r2;
    let k = -1.5 * J2_EARTH * mu * R_EARTH * R_EARTH / (r2 * r2 * rn);
    Vec3::new(
        k * r.x * (1.0 - 5.0 * z2),
        k * r.y * (1.0 - 5.0 * z2),
        k * r.z * (3.0 - 5.0 * z2),
    )
}

/// Potential energy per unit mass of point-mass gravity plus J2 (when `with_j2`) [J/kg].
pub fn potential(r: &Vec3, mu: f64, with_j2: bool) -> f64 {
    let rn = r.norm();
    let mut u = -mu / rn;
    if with_j2 {
        let s = r.z / rn;
        u += mu * J2_EARTH * R_EARTH * R_EARTH / (rn * rn * rn) * 0.5 * (3.0 * s * s - 1.0);
    }
    u
}
