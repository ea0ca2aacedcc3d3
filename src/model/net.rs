//! Net generators. `planar`: a square mesh of n x n knots in the plane
//! normal to the shooting axis, threads along rows and columns, classed by
//! role (perimeter, medians, others). New topologies (conical, pyramidal)
//! add a generator here returning the same [`NetGeometry`].

use crate::math::Vec3;
use crate::model::SegmentKind;

/// Knot positions in the net's own plane coordinates and the thread list.
pub struct NetGeometry {
    /// Knots per side.
    pub side: usize,
    /// Knot position relative to the net centre, deployed, in (e1, e2, axis) coordinates \[m\].
    pub knots: Vec<Vec3>,
    /// Threads as (knot a, knot b, role).
    pub threads: Vec<(usize, usize, SegmentKind)>,
}

/// Square planar mesh with `side` knots a side, spaced `mesh_m`.
pub fn planar(side: usize, mesh_m: f64) -> NetGeometry {
    let half = (side - 1) as f64 / 2.0;
    let mid = side / 2;
    let mut knots = Vec::with_capacity(side * side);
    for r in 0..side {
        for c in 0..side {
            knots.push(Vec3::new(
                (c as f64 - half) * mesh_m,
                (r as f64 - half) * mesh_m,
                0.0,
            ));
        }
    }
    let class = |line: usize| {
        if line == 0 || line == side - 1 {
            SegmentKind::NetPerimeter
        } else if line == mid {
            SegmentKind::NetMedian
        } else {
            SegmentKind::NetOther
        }
    };
    let mut threads = Vec::with_capacity(2 * side * (side - 1));
    for r in 0..side {
        for c in 0..side - 1 {
            threads.push((r * side + c, r * side + c + 1, class(r)));
        }
    }
    for r in 0..side - 1 {
        for c in 0..side {
            threads.push((r * side + c, (r + 1) * side + c, class(c)));
        }
    }
    NetGeometry {
        side,
        knots,
        threads,
    }
}

/// Orthonormal in-plane axes (e1, e2) for a shooting axis `a` (unit), right-handed with `a`.
pub fn plane_axes(a: &Vec3) -> (Vec3, Vec3) {
    let abs = a.abs();
    let helper = if abs.x <= abs.y && abs.x <= abs.z {
        Vec3::x()
    } else if abs.y <= abs.z {
        Vec3::y()
    } else {
        Vec3::z()
    };
    let e1 = (helper - a * helper.dot(a)).normalize();
    (e1, a.cross(&e1))
}
