//! Aerodynamic drag (paper eq. 4-5, SPEC section 3), in the atmosphere
//! co-rotating with the Earth: an element moving at V through it sees
//! v = V - omega_E x R.
//! - Threads: each half of a segment moves with its node (Aslanov & Ledkov
//!   2012); eq. 4-5 expand to F = -(1/2) rho c_d D (l/2) |v| v_n per half,
//!   v_n the part of v normal to the segment (the paper's law), or
//!   |v_n| v_n (cross flow).
//! - Bodies: F = -(1/2) rho c_d A |v| v with A the boxes' silhouette along
//!   v, at its centroid (the centre of pressure), hence a torque. The
//!   rotation's own share of the flow (|omega| x size, cm/s against km/s)
//!   is left out.

use crate::contact::compound::Compound;
use crate::math::{Mat3, Vec3};
use crate::orbit::OMEGA_EARTH;
use crate::scene::ThreadDragLaw;

/// Velocity relative to the co-rotating atmosphere \[m/s\] of an element at
/// absolute ECI position `r_eci` \[m\] moving at `v_eci` \[m/s\].
#[inline]
pub fn flow_velocity(r_eci: &Vec3, v_eci: &Vec3) -> Vec3 {
    v_eci - Vec3::new(-OMEGA_EARTH * r_eci.y, OMEGA_EARTH * r_eci.x, 0.0)
}

/// Drag on one half segment \[N\]: length `half_m` \[m\], c_d D `cd_d_m`
/// \[m\], unit direction `u` of the segment, density `rho` \[kg/m^3\] and
/// flow velocity `v` \[m/s\] of its node.
#[inline]
pub fn half_segment(
    rho: f64,
    cd_d_m: f64,
    half_m: f64,
    v: &Vec3,
    u: &Vec3,
    law: ThreadDragLaw,
) -> Vec3 {
    let v_n = v - u * u.dot(v);
    let speed = match law {
        ThreadDragLaw::Paper => v.norm(),
        ThreadDragLaw::CrossFlow => v_n.norm(),
    };
    v_n * (-0.5 * rho * cd_d_m * half_m * speed)
}

/// Drag on a body of outer boxes `shape` \[N\], ECI axes, and its torque
/// about the centre of mass \[N m\], body axes, for density `rho`, c_d `cd`,
/// flow velocity `v_eci` and attitude `c_eci_to_body`.
pub fn body(
    rho: f64,
    cd: f64,
    v_eci: &Vec3,
    c_eci_to_body: &Mat3,
    shape: &Compound,
) -> (Vec3, Vec3) {
    let speed = v_eci.norm();
    if speed == 0.0 {
        return (Vec3::zeros(), Vec3::zeros());
    }
    let (area, cp_body) = shape.projected_area(&(c_eci_to_body * v_eci / speed));
    let f = v_eci * (-0.5 * rho * cd * area * speed);
    (f, cp_body.cross(&(c_eci_to_body * f)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_thread_along_the_flow_feels_nothing_and_across_it_the_full_cylinder() {
        let (rho, cd_d, half) = (1e-11, 1.2 * 0.003, 2.5);
        let u = Vec3::new(0.0, 0.0, 1.0);
        for law in [ThreadDragLaw::Paper, ThreadDragLaw::CrossFlow] {
            let along = half_segment(rho, cd_d, half, &Vec3::new(0.0, 0.0, 7.5e3), &u, law);
            assert_eq!(along, Vec3::zeros());
            let v = Vec3::new(7.5e3, 0.0, 0.0);
            let across = half_segment(rho, cd_d, half, &v, &u, law);
            let q = 0.5 * rho * 7.5e3 * 7.5e3 * cd_d * half;
            assert!(
                (across + Vec3::new(q, 0.0, 0.0)).norm() < 1e-12 * q,
                "{law:?}"
            );
        }
    }

    #[test]
    fn oblique_flow_gives_each_law_its_own_magnitude() {
        // v at 30 deg to the thread: v_n = v sin 30; the paper's law scales
        // with |v| v_n, the cross flow with v_n^2
        let (rho, cd_d, half, v) = (2e-12, 0.0024, 1.0, 7.0e3);
        let a = 30f64.to_radians();
        let u = Vec3::new(1.0, 0.0, 0.0);
        let vel = Vec3::new(v * a.cos(), v * a.sin(), 0.0);
        let paper = half_segment(rho, cd_d, half, &vel, &u, ThreadDragLaw::Paper);
        let cross = half_segment(rho, cd_d, half, &vel, &u, ThreadDragLaw::CrossFlow);
        let k = 0.5 * rho * cd_d * half;
        assert!((paper.y + k * v * v * a.sin()).abs() < 1e-12 * k * v * v);
        assert!((cross.y + k * (v * a.sin()).powi(2)).abs() < 1e-12 * k * v * v);
        assert!(paper.x == 0.0 && cross.x == 0.0 && paper.z == 0.0);
    }

    #[test]
    fn a_box_shows_its_faces_and_an_offset_panel_turns_it() {
        let cube = Compound::single(Vec3::new(1.0, 1.0, 1.0));
        let face = cube.projected_area(&Vec3::x()).0;
        let corner = cube.projected_area(&Vec3::new(1.0, 1.0, 1.0).normalize()).0;
        assert!((face - 1.0).abs() < 1e-15 && (corner - 3f64.sqrt()).abs() < 1e-12);
        // a 1 m^2 bus and a 3 m^2 panel 2 m off along y, flow along x
        let shape = Compound::new(vec![
            crate::contact::compound::OrientedBox {
                center_body_m: Vec3::zeros(),
                c_body_to_box: Mat3::identity(),
                half_m: Vec3::new(0.5, 0.5, 0.5),
            },
            crate::contact::compound::OrientedBox {
                center_body_m: Vec3::new(0.0, 2.0, 0.0),
                c_body_to_box: Mat3::identity(),
                half_m: Vec3::new(0.005, 1.5, 0.5),
            },
        ]);
        let (rho, cd, v) = (1e-11, 2.2, 7.6e3);
        let (f, tau) = body(rho, cd, &Vec3::new(v, 0.0, 0.0), &Mat3::identity(), &shape);
        let q = 0.5 * rho * cd * v * v;
        assert!((f.x + 4.0 * q).abs() < 1e-12 * q, "{f:?}");
        // centre of pressure 3/4 x 2 m along y: torque (0, 1.5, 0) x (-4q, 0, 0)
        assert!(
            (tau - Vec3::new(0.0, 0.0, 1.5 * 4.0 * q)).norm() < 1e-12 * q,
            "{tau:?}"
        );
    }
}
