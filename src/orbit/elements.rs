//! Classical elements to an ECI state (perifocal rotation R3(-raan) R1(-i) R3(-argp)).

use crate::math::Vec3;

/// ECI position \[m\] and velocity [m/s] from elements (angles in radians).
pub fn elements_to_eci(
    a_m: f64,
    e: f64,
    i: f64,
    raan: f64,
    argp: f64,
    nu: f64,
    mu: f64,
) -> (Vec3, Vec3) {
    let p = a_m * (1.0 - e * e);
    let r = p / (1.0 + e * nu.cos());
    let r_pf = Vec3::new(r * nu.cos(), r * nu.sin(), 0.0);
    let k = (mu / p).sqrt();
    let v_pf = Vec3::new(-k * nu.sin(), k * (e + nu.cos()), 0.0);
    let rot = nalgebra::Rotation3::from_axis_angle(&Vec3::z_axis(), raan)
        * nalgebra::Rotation3::from_axis_angle(&Vec3::x_axis(), i)
        * nalgebra::Rotation3::from_axis_angle(&Vec3::z_axis(), argp);
    (rot * r_pf, rot * v_pf)
}
