//! Box against box: the contact points of two oriented boxes and the
//! distance between them, by parry (`parry3d-f64`): its cuboid-cuboid
//! manifold (separating-axis test over the 15 axes, then the clipping of
//! the two support features) and its GJK distance. A well-kept crate does
//! both robustly (edge-edge, face-face, corner-first); our nalgebra types
//! meet its glam types here only. A fresh manifold each call: parry's
//! contact tracking would make the points depend on the call history.

use crate::math::{Mat3, Vec3};
use parry3d_f64::math::{Pose, Rotation, Vector};
use parry3d_f64::query::{self, ContactManifold};
use parry3d_f64::shape::Cuboid;

/// A box placed in the scene's axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlacedBox {
    /// Centre \[m\] (any common origin, ECI axes).
    pub center_m: Vec3,
    /// Rotation ECI axes -> box axes.
    pub c_to_box: Mat3,
    /// Half edge lengths \[m\].
    pub half_m: Vec3,
}

/// One point of contact between box `a` and box `b`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Touch {
    /// The contact point, midway between the two surfaces \[m\].
    pub point_m: Vec3,
    /// Unit normal from `a` toward `b` (ECI axes).
    pub normal: Vec3,
    /// Penetration depth > 0 \[m\].
    pub depth_m: f64,
}

fn vector(v: &Vec3) -> Vector {
    Vector::new(v.x, v.y, v.z)
}

fn vec3(v: Vector) -> Vec3 {
    Vec3::new(v.x, v.y, v.z)
}

/// The box's pose and shape for parry.
fn parry_box(b: &PlacedBox) -> (Pose, Cuboid) {
    // box axes -> ECI is the transpose of ECI -> box
    let q = nalgebra::UnitQuaternion::from_matrix(&b.c_to_box.transpose());
    let r = Rotation::from_xyzw(q.i, q.j, q.k, q.w);
    (
        Pose::from_parts(vector(&b.center_m), r),
        Cuboid::new(vector(&b.half_m)),
    )
}

/// The points where `a` and `b` overlap, appended to `out`.
pub fn touches(a: &PlacedBox, b: &PlacedBox, out: &mut Vec<Touch>) {
    // bounding spheres apart: no overlap (the usual case costs a few flops)
    if (b.center_m - a.center_m).norm_squared() > (a.half_m.norm() + b.half_m.norm()).powi(2) {
        return;
    }
    let (pa, ca) = parry_box(a);
    let (pb, cb) = parry_box(b);
    let mut manifold = ContactManifold::<(), ()>::new();
    query::details::contact_manifold_cuboid_cuboid(&pa.inv_mul(&pb), &ca, &cb, 0.0, &mut manifold);
    let normal = vec3(pa.rotation * manifold.local_n1);
    for p in &manifold.points {
        if p.dist >= 0.0 {
            continue;
        }
        let on_a = vec3(pa * p.local_p1);
        let on_b = vec3(pb * p.local_p2);
        out.push(Touch {
            point_m: 0.5 * (on_a + on_b),
            normal,
            depth_m: -p.dist,
        });
    }
}

/// The distance between `a` and `b` \[m\], 0 when they touch or overlap.
pub fn distance(a: &PlacedBox, b: &PlacedBox) -> f64 {
    let (pa, ca) = parry_box(a);
    let (pb, cb) = parry_box(b);
    query::distance(&pa, &ca, &pb, &cb).map_or(f64::INFINITY, |d| d.distance)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cube(center: Vec3, half: f64, c_to_box: Mat3) -> PlacedBox {
        PlacedBox {
            center_m: center,
            c_to_box,
            half_m: Vec3::new(half, half, half),
        }
    }

    #[test]
    fn two_cubes_pressed_face_to_face_touch_at_four_points_of_equal_depth() {
        // unit cubes 0.99 m apart along x: 1 cm overlap, the smaller face's corners
        let a = cube(Vec3::zeros(), 0.5, Mat3::identity());
        let b = PlacedBox {
            half_m: Vec3::new(0.5, 0.3, 0.3),
            ..cube(Vec3::new(0.99, 0.0, 0.0), 0.5, Mat3::identity())
        };
        let mut t = vec![];
        touches(&a, &b, &mut t);
        assert_eq!(t.len(), 4, "{t:?}");
        for p in &t {
            assert!((p.depth_m - 0.01).abs() < 1e-12, "{p:?}");
            assert!((p.normal - Vec3::x()).norm() < 1e-12, "{p:?}");
            assert!((p.point_m.x - 0.495).abs() < 1e-12 && (p.point_m.y.abs() - 0.3).abs() < 1e-12);
        }
        assert_eq!(distance(&a, &b), 0.0);
    }

    #[test]
    fn a_corner_first_cube_touches_at_its_corner_and_the_distance_is_exact() {
        // b turned so a corner points at a's +x face, 2 mm into it
        // box -> ECI maps the box's diagonal (1, 1, 1) onto ECI x
        let turn =
            nalgebra::Rotation3::rotation_between(&Vec3::new(1.0, 1.0, 1.0), &Vec3::x()).unwrap();
        let c_to_box = turn.inverse().into_inner();
        let corner = 0.5 * 3f64.sqrt();
        let b = cube(Vec3::new(0.5 + corner - 0.002, 0.0, 0.0), 0.5, c_to_box);
        let a = cube(Vec3::zeros(), 0.5, Mat3::identity());
        let mut t = vec![];
        touches(&a, &b, &mut t);
        assert_eq!(t.len(), 1, "{t:?}");
        assert!((t[0].depth_m - 0.002).abs() < 1e-9, "{:?}", t[0]);
        assert!((t[0].normal - Vec3::x()).norm() < 1e-9);
        // apart by 3 cm: the distance is the corner's gap
        let b = cube(Vec3::new(0.5 + corner + 0.03, 0.0, 0.0), 0.5, c_to_box);
        assert!((distance(&a, &b) - 0.03).abs() < 1e-9);
        touches(&a, &b, &mut t);
        assert_eq!(t.len(), 1, "no new touch apart");
    }
}
