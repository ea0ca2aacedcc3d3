//! Narrow phase: a thread segment, a capsule of radius r from `a` to `b`,
//! against an axis-aligned box of half extents h centred at the origin (the
//! box's own frame).
//!
//! The squared distance from p(t) = a + t (b - a) to the box is convex and
//! piecewise quadratic in t; its pieces end where a coordinate crosses
//! +-h_k. The closest point t* is the least of the pieces' minima, found
//! exactly, and the contact is the sphere of radius r at p(t*)
//! ([`sphere_box`]). By the envelope theorem the depth's gradient with
//! respect to a and b is -(1 - t*) n and -t* n, so the force shared by
//! those weights keeps the elastic energy k x^2.5 / 2.5 consistent.
//! A segment that enters the box is pushed out at its deepest point (the
//! largest min_k (h_k - |p_k(t)|), concave and piecewise linear in t:
//! its maximum is at a kink, all of which are tried).

use super::box_point::{BoxContact, sphere_box};
use crate::math::Vec3;

/// A segment-box contact, in the box frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SegmentContact {
    /// Where on the segment, from `a` (0) to `b` (1).
    pub t: f64,
    /// The contact of the sphere of the segment's radius at that point.
    pub contact: BoxContact,
}

fn at(a: &Vec3, d: &Vec3, t: f64) -> Vec3 {
    a + d * t
}

/// Squared distance from `p` to the box.
fn sq_distance(p: &Vec3, half_m: &Vec3) -> f64 {
    (0..3)
        .map(|k| (p[k].abs() - half_m[k]).max(0.0).powi(2))
        .sum()
}

/// Depth of `p` inside the box: min_k (h_k - |p_k|) (negative outside).
fn inner_gap(p: &Vec3, half_m: &Vec3) -> f64 {
    (0..3)
        .map(|k| half_m[k] - p[k].abs())
        .fold(f64::INFINITY, f64::min)
}

/// Parameters in [0, 1] where the segment's coordinates cross the box's
/// slab faces, with 0 and 1, sorted (a fixed array: no allocation in the
/// hot loop); returns the array and how many it holds.
fn slab_crossings(a: &Vec3, d: &Vec3, half_m: &Vec3) -> ([f64; 8], usize) {
    let mut ts = [0.0; 8];
    ts[1] = 1.0;
    let mut n = 2;
    for k in 0..3 {
        if d[k] != 0.0 {
            for s in [-half_m[k], half_m[k]] {
                let t = (s - a[k]) / d[k];
                if t > 0.0 && t < 1.0 {
                    ts[n] = t;
                    n += 1;
                }
            }
        }
    }
    ts[..n].sort_unstable_by(f64::total_cmp);
    (ts, n)
}

/// The closest point's parameter and its squared distance: on each piece
/// between crossings the clamped axes are fixed and the distance a parabola.
fn closest(a: &Vec3, d: &Vec3, half_m: &Vec3) -> (f64, f64) {
    let (ts, n) = slab_crossings(a, d, half_m);
    let mut best = (0.0, sq_distance(a, half_m));
    for w in ts[..n].windows(2) {
        let (t0, t1) = (w[0], w[1]);
        let mid = at(a, d, 0.5 * (t0 + t1));
        let (mut q2, mut q1) = (0.0, 0.0);
        for k in 0..3 {
            let face = if mid[k] > half_m[k] {
                half_m[k]
            } else if mid[k] < -half_m[k] {
                -half_m[k]
            } else {
                continue;
            };
            q2 += d[k] * d[k];
            q1 += d[k] * (a[k] - face);
        }
        let t = if q2 > 0.0 {
            (-q1 / q2).clamp(t0, t1)
        } else {
            t0
        };
        for t in [t, t1] {
            let s = sq_distance(&at(a, d, t), half_m);
            if s < best.1 {
                best = (t, s);
            }
        }
    }
    best
}

/// The parameter of the deepest point of a segment that enters the box.
fn deepest(a: &Vec3, d: &Vec3, half_m: &Vec3) -> f64 {
    // the gap to each face is a line in t: h_k -+ (a_k + t d_k)
    let mut lines = [(0.0, 0.0); 6];
    for k in 0..3 {
        lines[2 * k] = (half_m[k] - a[k], -d[k]);
        lines[2 * k + 1] = (half_m[k] + a[k], d[k]);
    }
    let mut best = (0.0, f64::NEG_INFINITY);
    let mut try_t = |t: f64| {
        if (0.0..=1.0).contains(&t) {
            let g = inner_gap(&at(a, d, t), half_m);
            if g > best.1 || (g == best.1 && t < best.0) {
                best = (t, g);
            }
        }
    };
    try_t(0.0);
    try_t(1.0);
    // kinks of |p_k|, and where two faces' gaps are equal
    for k in 0..3 {
        if d[k] != 0.0 {
            try_t(-a[k] / d[k]);
        }
    }
    for (i, &(c0, c1)) in lines.iter().enumerate() {
        for &(e0, e1) in &lines[i + 1..] {
            if c1 != e1 {
                try_t((e0 - c0) / (c1 - e1));
            }
        }
    }
    best.0
}

/// Whether both ends lie beyond one face's plane by more than the radius,
/// so no point between them is within it of the box: most segments of a
/// net wrapped on a box, rejected before [`closest`]. The margin covers the
/// rounding of `a + d t` and of the distances (relative 1e-9 of the radius
/// and the coordinate, far above it), so a segment this rejects is one
/// [`closest`] would find at least the radius away.
fn outside_a_slab(a: &Vec3, b: &Vec3, radius_m: f64, half_m: &Vec3) -> bool {
    (0..3).any(|k| {
        let (gap, big) = slab_gap(a, b, half_m, k);
        gap > radius_m + 1e-9 * (radius_m + big)
    })
}

/// On box axis `k`: how far both ends (box frame) lie beyond one of its two
/// face planes \[m\] (negative when the segment meets the slab), and the
/// larger end coordinate's magnitude there \[m\] (for a rounding margin).
#[inline]
pub fn slab_gap(a: &Vec3, b: &Vec3, half_m: &Vec3, k: usize) -> (f64, f64) {
    let (lo, hi) = (a[k].min(b[k]), a[k].max(b[k]));
    (
        (lo - half_m[k]).max(-hi - half_m[k]),
        lo.abs().max(hi.abs()),
    )
}

/// Contact of the capsule from `a` to `b` \[m\] of radius `radius_m` with the
/// box of half extents `half_m` \[m\]; `None` when they do not overlap.
pub fn segment_box(a: &Vec3, b: &Vec3, radius_m: f64, half_m: &Vec3) -> Option<SegmentContact> {
    if outside_a_slab(a, b, radius_m, half_m) {
        return None;
    }
    let d = b - a;
    let (t, s2) = closest(a, &d, half_m);
    if s2 >= radius_m * radius_m {
        return None;
    }
    let t = if s2 > 0.0 { t } else { deepest(a, &d, half_m) };
    sphere_box(&at(a, &d, t), radius_m, half_m).map(|contact| SegmentContact { t, contact })
}

#[cfg(test)]
mod tests {
    use super::*;

    const H: Vec3 = Vec3::new(0.5, 0.5, 0.5);

    /// Brute force: the least squared distance over a fine grid of t.
    fn sampled(a: &Vec3, b: &Vec3) -> (f64, f64) {
        let d = b - a;
        (0..=100_000)
            .map(|i| i as f64 / 100_000.0)
            .map(|t| (t, sq_distance(&at(a, &d, t), &H)))
            .fold((0.0, f64::INFINITY), |m, x| if x.1 < m.1 { x } else { m })
    }

    #[test]
    fn a_thread_across_an_edge_touches_it_at_the_edge_point() {
        // across the edge along y (x = z = 0.5) at y = 0.1, 0.7 mm off it
        let off = Vec3::new(0.0005, 0.0, 0.0005);
        let (a, b) = (
            Vec3::new(-0.5, 0.1, 1.5) + off,
            Vec3::new(1.5, 0.1, -0.5) + off,
        );
        let c = segment_box(&a, &b, 0.001, &H).expect("within the radius");
        assert!((c.t - 0.5).abs() < 1e-12, "{}", c.t);
        assert!((c.contact.depth_m - (0.001 - 0.0005 * 2f64.sqrt())).abs() < 1e-15);
        assert!((c.contact.normal - Vec3::new(1.0, 0.0, 1.0).normalize()).norm() < 1e-12);
        assert_eq!(c.contact.point_m, Vec3::new(0.5, 0.1, 0.5));
    }

    #[test]
    fn a_segment_the_slab_test_rejects_is_a_radius_away_or_more() {
        // the nearer end (1 + delta) radii beyond one face, the other up to
        // two radii further, the other coordinates over that face: what the
        // slab test rejects the closest-point search finds a radius away or
        // more, no end at or within the radius is rejected, and from a
        // millionth of a radius beyond (the margin is 5e-7 here) every one is
        let r = 0.001;
        let deltas = [
            -1e-3, -1e-9, -1e-12, 0.0, 1e-12, 1e-9, 1e-7, 1e-6, 1e-3, 0.5,
        ];
        let mut rejected = 0;
        for i in 0..3000 {
            let (f, delta) = (i as f64, deltas[i % deltas.len()]);
            let k = (i / deltas.len()) % 3;
            let sign = if i % 7 < 3 { 1.0 } else { -1.0 };
            let mut a = Vec3::new((0.7 * f).sin(), (1.1 * f).cos(), (0.3 * f).sin()) * 0.45;
            let mut b = Vec3::new((1.3 * f).cos(), (0.9 * f).sin(), (1.7 * f).cos()) * 0.45;
            a[k] = sign * (H[k] + r * (1.0 + delta));
            b[k] = sign * (H[k] + r * (1.0 + delta + 1.0 + (0.37 * f).sin()));
            let out = outside_a_slab(&a, &b, r, &H);
            if out {
                rejected += 1;
                let (_, s2) = closest(&a, &(b - a), &H);
                assert!(s2 >= r * r, "{a:?} {b:?}: {s2} < {}", r * r);
                assert!(delta > 0.0, "rejected at {delta} radii beyond");
            }
            assert!(out || delta < 1e-6, "kept at {delta} radii beyond");
        }
        assert_eq!(rejected, 900, "the deltas from 1e-6 up: 3 of every 10");
    }

    #[test]
    fn the_closest_point_agrees_with_sampling_for_skew_segments() {
        let cases = [
            (Vec3::new(1.0, -2.0, 0.7), Vec3::new(-0.3, 2.0, 0.55)),
            (Vec3::new(0.9, 0.9, -2.0), Vec3::new(0.6, 0.4, 2.0)),
            (Vec3::new(2.0, 2.0, 2.0), Vec3::new(0.6, 0.6, 0.6)),
            (Vec3::new(-0.2, 0.6, 0.0), Vec3::new(0.2, 0.6, 0.0)),
        ];
        for (a, b) in cases {
            let d = b - a;
            let (t, s2) = closest(&a, &d, &H);
            let (ts, s2s) = sampled(&a, &b);
            assert!(s2 <= s2s + 1e-15, "{a:?} {b:?}: {s2} vs sampled {s2s}");
            assert!(
                s2s - s2 < 1e-9,
                "{a:?} {b:?}: {s2} vs sampled {s2s} at {ts} ({t})"
            );
        }
    }

    #[test]
    fn a_segment_through_the_box_is_pushed_out_at_its_deepest_point() {
        // through the box along x at y = 0.4: deepest (0.1 from the y face)
        // wherever |x| <= 0.4; the first such point is taken
        let (a, b) = (Vec3::new(-2.0, 0.4, 0.0), Vec3::new(2.0, 0.4, 0.0));
        let c = segment_box(&a, &b, 0.001, &H).unwrap();
        let p = at(&a, &(b - a), c.t);
        assert!((p.x + 0.4).abs() < 1e-12, "{p:?}");
        assert_eq!(c.contact.normal, Vec3::y());
        assert!((c.contact.depth_m - 0.101).abs() < 1e-12);
    }

    #[test]
    fn far_or_parallel_segments_miss() {
        let far = segment_box(
            &Vec3::new(0.6, -1.0, 0.0),
            &Vec3::new(0.6, 1.0, 0.0),
            0.05,
            &H,
        );
        assert!(far.is_none());
        // parallel to a face, 1 mm off: touches along its whole overlap, first point taken
        let flat = segment_box(
            &Vec3::new(0.5005, -1.0, 0.0),
            &Vec3::new(0.5005, 1.0, 0.0),
            0.001,
            &H,
        );
        let c = flat.unwrap();
        assert_eq!(c.contact.normal, Vec3::x());
        assert!(
            (c.t - 0.25).abs() < 1e-12,
            "the first point of the overlap: {}",
            c.t
        );
    }
}
