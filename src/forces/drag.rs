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
use crate::model::Segments;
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

/// What the thread drag reads of each point: offsets from the reference
/// (`r` \[m\], `v` \[m/s\]), the flow velocity \[m/s\], the point's share of
/// the law (see [`point_factor`]), and the reference's velocity \[m/s\]
/// (the power is at absolute velocity).
pub struct Nodes<'a> {
    /// Position offsets, ECI axes \[m\].
    pub r_m: &'a [Vec3],
    /// Velocity offsets, ECI axes \[m/s\].
    pub v_m_s: &'a [Vec3],
    /// Velocity relative to the atmosphere, ECI axes \[m/s\].
    pub flow_m_s: &'a [Vec3],
    /// [`point_factor`] of each point.
    pub factor: &'a [f64],
    /// The reference orbit's velocity, ECI \[m/s\].
    pub ref_v_m_s: Vec3,
}

/// The part of [`half_segment`] that depends on the node alone, once per
/// point: -rho |v| / 2 for the paper's law, -rho / 2 for cross flow.
#[inline]
pub fn point_factor(rho: f64, flow: &Vec3, law: ThreadDragLaw) -> f64 {
    match law {
        ThreadDragLaw::Paper => -0.5 * rho * flow.norm(),
        ThreadDragLaw::CrossFlow => -0.5 * rho,
    }
}

/// [`half_segment`] on both halves of every segment of `seg` with c_d D
/// `cd_d_m` \[m\] each, added to `f` \[N\]; returns their power \[W\].
/// Ring slots out of use (k = 0) carry no thread. The same law, arranged
/// for speed: the node's factor once per point, v_n = v - d (d.v) / l^2.
pub fn threads(
    seg: &Segments,
    cd_d_m: &[f64],
    law: ThreadDragLaw,
    p: &Nodes,
    f: &mut [Vec3],
) -> f64 {
    let mut power = 0.0;
    let each = seg.i.iter().zip(&seg.j).zip(cd_d_m.iter().zip(&seg.k_n_m));
    for ((&i, &j), (&cd_d, &k)) in each {
        let (i, j) = (i as usize, j as usize);
        let d = p.r_m[j] - p.r_m[i];
        let l2 = d.norm_squared();
        if k == 0.0 || l2 == 0.0 {
            continue;
        }
        let (inv_l2, half_cd_d) = (1.0 / l2, 0.5 * l2.sqrt() * cd_d);
        for e in [i, j] {
            let v = p.flow_m_s[e];
            let v_n = v - d * (d.dot(&v) * inv_l2);
            let mut scale = p.factor[e] * half_cd_d;
            if law == ThreadDragLaw::CrossFlow {
                scale *= v_n.norm();
            }
            let fe = v_n * scale;
            f[e] += fe;
            power += fe.dot(&(p.ref_v_m_s + p.v_m_s[e]));
        }
    }
    power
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
    fn the_thread_loop_is_the_half_segment_law_on_every_half() {
        // three segments of a bent chain, one out of use, skewed flows
        let r = vec![
            Vec3::new(0.0, 0.0, 0.0),
            Vec3::new(1.0, 0.2, -0.1),
            Vec3::new(1.5, 1.1, 0.3),
            Vec3::new(2.0, 1.0, 1.0),
        ];
        let v: Vec<Vec3> = (0..4)
            .map(|k| Vec3::new(0.1 * k as f64, -0.2, 0.05))
            .collect();
        let flow: Vec<Vec3> = (0..4)
            .map(|k| Vec3::new(7.0e3 + k as f64, 300.0, -50.0 * k as f64))
            .collect();
        let rho = [1e-11, 1.1e-11, 0.9e-11, 1.05e-11];
        let seg = Segments {
            i: vec![0, 1, 2],
            j: vec![1, 2, 3],
            l0_m: vec![1.0; 3],
            k_n_m: vec![1e3, 0.0, 1e3],
            c_n_s_m: vec![0.0; 3],
            kind: vec![crate::model::SegmentKind::Tether; 3],
        };
        let cd_d = [0.0036, 0.0036, 0.0024];
        let ref_v = Vec3::new(10.0, 7.5e3, 0.0);
        for law in [ThreadDragLaw::Paper, ThreadDragLaw::CrossFlow] {
            let factor: Vec<f64> = (0..4)
                .map(|k| point_factor(rho[k], &flow[k], law))
                .collect();
            let nodes = Nodes {
                r_m: &r,
                v_m_s: &v,
                flow_m_s: &flow,
                factor: &factor,
                ref_v_m_s: ref_v,
            };
            let mut f = vec![Vec3::zeros(); 4];
            let power = threads(&seg, &cd_d, law, &nodes, &mut f);
            let mut want = vec![Vec3::zeros(); 4];
            let mut want_power = 0.0;
            for s in [0, 2] {
                let (i, j) = (seg.i[s] as usize, seg.j[s] as usize);
                let d = r[j] - r[i];
                for e in [i, j] {
                    let fe = half_segment(
                        rho[e],
                        cd_d[s],
                        0.5 * d.norm(),
                        &flow[e],
                        &d.normalize(),
                        law,
                    );
                    want[e] += fe;
                    want_power += fe.dot(&(ref_v + v[e]));
                }
            }
            for (a, b) in f.iter().zip(&want) {
                assert!(
                    (a - b).norm() <= 1e-13 * b.norm().max(1e-30),
                    "{law:?}: {a:?} vs {b:?}"
                );
            }
            assert!((power / want_power - 1.0).abs() < 1e-13);
        }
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
