//! The paper's LVLH axes: X toward the Earth centre (-r), Z opposite the
//! orbit angular momentum (-h), Y = Z x X (along-track for a circular orbit).

use crate::math::{Mat3, Vec3};

/// Rotation matrix ECI -> LVLH (rows are the LVLH axes in ECI) for the
/// absolute state (`r_eci`, `v_eci`).
pub fn lvlh_axes(r_eci: &Vec3, v_eci: &Vec3) -> Mat3 {
    let x = -r_eci.normalize();
    let z = -r_eci.cross(v_eci).normalize();
    let y = z.cross(&x);
    Mat3::from_rows(&[x.transpose(), y.transpose(), z.transpose()])
}

/// Angular velocity of the LVLH frame w.r.t. ECI, in LVLH axes [rad/s]:
/// h / r^2 along +h, i.e. along -Z.
pub fn lvlh_omega_lvlh(r_eci: &Vec3, v_eci: &Vec3) -> Vec3 {
    let h = r_eci.cross(v_eci);
    Vec3::new(0.0, 0.0, -h.norm() / r_eci.norm_squared())
}
