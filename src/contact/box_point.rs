//! Narrow phase: a sphere (centre `p`, radius r) against an axis-aligned box
//! of half extents h centred at the origin (the box's own frame).
//!
//! Outside the box: q = clamp(p, -h, h) is the closest surface point,
//! d = |p - q|, normal n = (p - q)/d, depth x = r - d (contact when x > 0).
//! The number of clamped axes names the feature: 1 face, 2 edge, 3 corner.
//! Centre inside (or on) the box: the nearest face k (smallest h_k - |p_k|)
//! gives n = sign(p_k) e_k, q = p with q_k = sign(p_k) h_k and
//! x = r + (h_k - |p_k|), so depth and normal stay continuous through the
//! surface. The depth x is the distance function's complement: its gradient
//! with respect to p is -n, which keeps the elastic energy k x^2.5/2.5
//! consistent with the force along n.

use crate::math::Vec3;

/// Which part of the box the sphere touches.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Feature {
    /// The sphere's centre is outside one face's slab only.
    Face,
    /// Outside two slabs: the closest point is on an edge.
    Edge,
    /// Outside all three: the closest point is a corner.
    Corner,
    /// Centre inside the box: pushed out through the nearest face.
    Inside,
}

/// A sphere-box contact, in the box frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoxContact {
    /// Outward unit normal at the contact, pointing from the box to the sphere.
    pub normal: Vec3,
    /// Closest point of the box surface \[m\].
    pub point_m: Vec3,
    /// Penetration depth x > 0 \[m\].
    pub depth_m: f64,
    /// Which part of the box is touched.
    pub feature: Feature,
}

/// Contact of a sphere at `p` \[m\] of radius `radius_m` with the box of half
/// extents `half_m` \[m\]; `None` when they do not overlap (x <= 0).
#[inline]
pub fn sphere_box(p: &Vec3, radius_m: f64, half_m: &Vec3) -> Option<BoxContact> {
    let mut q = *p;
    let mut clamped = 0;
    for k in 0..3 {
        if p[k] > half_m[k] {
            q[k] = half_m[k];
            clamped += 1;
        } else if p[k] < -half_m[k] {
            q[k] = -half_m[k];
            clamped += 1;
        }
    }
    if clamped > 0 {
        let d = p - q;
        let dist2 = d.norm_squared();
        if dist2 >= radius_m * radius_m {
            return None;
        }
        let dist = dist2.sqrt();
        let feature = match clamped {
            1 => Feature::Face,
            2 => Feature::Edge,
            _ => Feature::Corner,
        };
        // a face contact has an exact axis normal even when dist underflows
        let normal = if dist > 0.0 && clamped > 1 {
            d / dist
        } else {
            let k = (0..3).find(|&k| q[k] != p[k]).unwrap_or(0);
            let mut n = Vec3::zeros();
            n[k] = d[k].signum();
            n
        };
        return Some(BoxContact {
            normal,
            point_m: q,
            depth_m: radius_m - dist,
            feature,
        });
    }
    // inside: out through the nearest face
    let mut k = 0;
    let mut gap = f64::INFINITY;
    for a in 0..3 {
        let g = half_m[a] - p[a].abs();
        if g < gap {
            gap = g;
            k = a;
        }
    }
    let s = if p[k] >= 0.0 { 1.0 } else { -1.0 };
    let mut normal = Vec3::zeros();
    normal[k] = s;
    let mut point = *p;
    point[k] = s * half_m[k];
    Some(BoxContact {
        normal,
        point_m: point,
        depth_m: radius_m + gap,
        feature: Feature::Inside,
    })
}
