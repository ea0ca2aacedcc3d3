//! Thread-against-body contact (`contact.threads`): each net thread is a
//! capsule of its radius ([`super::segment_box`]). Where its closest point
//! to a box lies strictly inside the segment (at an end, the knot's own
//! sphere is the contact), the Hunt-Crossley law and friction act at that
//! point c = (1 - t) r_i + t r_j, moving at (1 - t) v_i + t v_j; the force
//! is shared by the two knots with the weights 1 - t and t, and the body
//! takes the reaction at c. Momentum is exact, and so is angular momentum:
//! the shares act at r_i and r_j, whose weighted sum is c.
//!
//! Broad phase: per body a cache of the threads whose segment comes within
//! one of its boxes' bounding spheres plus their radius and a margin, each
//! with those boxes less the ones it lies beyond a face plane of by more
//! than that; re-queried when the ends' drift and the boxes' motion eat the
//! margin, from the points' lazy tree (O(boxes) while it says the whole net
//! is beyond every box: a net in flight) or by brute force without one;
//! each of its boxes' exact sphere test then runs on the cached ones.

use super::broad::SphereTree;
use super::compound::{ALL_BOXES, BoxMask, Compound, box_bit, segment_near as near};
use super::hunt_crossley;
use super::query::pose;
use super::scratch::{Record, Scratch, ThreadCache};
use super::sink::{Pose, Sink, law};
use crate::math::{Vec3, rotation_from};
use crate::model::{ContactModel, Model, ThreadCapsule};

/// Cache margin in node radii (as the points' cache).
const CACHE_MARGIN_RADII: f64 = 2.0;

/// Relative shrink of the margin: round-off in the drift sum never keeps a stale cache.
const CACHE_MARGIN_SHRINK: f64 = 1e-9;

/// Relative allowance for round-off in a box's slab gap (far above it).
const SLAB_ROUND: f64 = 1e-6;

/// Relative growth of the far test's reach against round-off in the body axes.
const FAR_GROWTH: f64 = 1e-9;

/// Whether no thread can come near a box of `shape`: with every thread end
/// a point of the lazy tree, every segment lies in the tree's root sphere
/// (it bounds the points' current positions), and that sphere is beyond
/// every box's bounding sphere plus `reach_m` (the thickest thread's
/// radius and the cache margin). O(boxes) instead of O(threads).
fn all_far(tree: &SphereTree, shape: &Compound, at: &Pose, reach_m: f64) -> bool {
    !tree.is_empty() && sphere_beyond(tree.root(), shape, at, reach_m)
}

/// Whether the sphere (centre, radius) \[m\] is beyond every box's bounding
/// sphere plus `reach_m`.
fn sphere_beyond(
    (centre, radius_m): (Vec3, f64),
    shape: &Compound,
    at: &Pose,
    reach_m: f64,
) -> bool {
    let centre_body = at.c * (centre - at.r);
    let mut boxes = shape.boxes.iter().zip(&shape.box_radius_m);
    boxes.all(|(bx, &rad)| {
        (centre_body - bx.center_body_m).norm() > (radius_m + rad + reach_m) * (1.0 + FAR_GROWTH)
    })
}

/// The boxes of `shape` whose bounding sphere plus its radius and
/// `margin_m` thread `th` (ends `a`, `b` in body axes) comes within, as a
/// [`BoxMask`] (0: none).
fn boxes_near(th: &ThreadCapsule, a: &Vec3, b: &Vec3, shape: &Compound, margin_m: f64) -> BoxMask {
    let reach = |rad: f64| rad + th.radius_m + margin_m;
    let boxes = shape.boxes.iter().zip(&shape.box_radius_m);
    let near_k = boxes.map(|(bx, &rad)| near(a, b, &bx.center_body_m, reach(rad)));
    near_k
        .enumerate()
        .fold(0, |mask, (k, n)| if n { mask | box_bit(k) } else { mask })
}

/// This evaluation's candidate threads of `shape` at pose `at` in
/// `tc.threads`, ascending, each with the boxes to test in `tc.boxes`:
/// those whose bounding sphere plus a margin the segment came within at
/// the last query (re-queried when the ends' drift and the boxes' motion
/// ate the margin). A thread or box left out cannot touch (the per-box
/// test of [`Compound::segment_contacts`] would reject it), so the
/// contacts are the brute-force ones.
pub(super) fn candidates(
    cm: &ContactModel,
    (shape, at): (&Compound, &Pose),
    r: &[Vec3],
    (drift_m, tree): (f64, Option<&SphereTree>),
    tc: &mut ThreadCache,
) {
    let margin_m = CACHE_MARGIN_RADII * cm.node_radius_m;
    tc.drift_m += drift_m;
    let (d_r, d_c) = ((at.r - tc.centre_m).norm(), at.c - tc.c_query);
    let sphere_moved = tc.drift_m + shape.box_motion_m(d_r, &d_c);
    // a cached end, at most ends_m + drift + d_r from the centre of mass,
    // moves in a box's axes by at most its drift, d_r and |dC|_F x that
    let surface_moved = tc.drift_m + d_r + d_c.norm() * (tc.ends_m + tc.drift_m + d_r);
    let moved = sphere_moved.max(surface_moved);
    if !(tc.valid && moved < margin_m * (1.0 - CACHE_MARGIN_SHRINK)) {
        tc.threads.clear();
        tc.boxes.clear();
        tc.ends_m = 0.0;
        match tree.filter(|_| cm.threads_end_at_points) {
            None => {
                let all = (0..cm.threads.len() as u32).map(|k| (k, &cm.threads[k as usize]));
                near_threads(shape, at, r, margin_m, all, tc);
            }
            Some(t) if all_far(t, shape, at, cm.thickest_thread_m + margin_m) => {}
            Some(t) => from_tree(cm, (shape, at), r, t, margin_m, tc),
        }
        (tc.centre_m, tc.c_query, tc.drift_m, tc.valid) = (at.r, at.c, 0.0, true);
    }
}

/// Push onto `tc.threads` those of `threads` (index, capsule; ascending)
/// that come within a box's bounding sphere plus their radius and
/// `margin_m`, and onto `tc.boxes` those boxes, less the ones whose slab
/// gap is beyond the radius and `margin_m` (the segment is that far from
/// the box itself); `tc.ends_m` takes their ends' distance.
fn near_threads<'a>(
    shape: &Compound,
    at: &Pose,
    r: &[Vec3],
    margin_m: f64,
    threads: impl Iterator<Item = (u32, &'a ThreadCapsule)>,
    tc: &mut ThreadCache,
) {
    for (k, th) in threads {
        let a = at.c * (r[th.i as usize] - at.r);
        let b = at.c * (r[th.j as usize] - at.r);
        let near_sphere = boxes_near(th, &a, &b, shape, margin_m);
        let mut mask = near_sphere;
        // bit 31 stands for every box from 31 on: only the others are dropped
        for kb in (0..shape.boxes.len().min(31)).filter(|&kb| near_sphere & box_bit(kb) != 0) {
            let (gap, big) = shape.slab_gap_m(kb, &a, &b);
            let reach = th.radius_m + margin_m;
            if gap > reach + SLAB_ROUND * (reach + big) {
                mask &= !box_bit(kb);
            }
        }
        if mask != 0 {
            tc.ends_m = tc.ends_m.max(a.norm()).max(b.norm());
            tc.threads.push(k);
            tc.boxes.push(mask);
        }
    }
}

/// The re-query of [`candidates`] from the points' tree: a segment within
/// reach of a box centre has an end within reach plus half its length (the
/// longest thread's, from one pass over the ends), so the threads at the
/// tree's points that near (a superset, marked one bit per thread) go
/// through the exact test in ascending order, which gives the brute-force
/// list.
fn from_tree(
    cm: &ContactModel,
    (shape, at): (&Compound, &Pose),
    r: &[Vec3],
    tree: &SphereTree,
    margin_m: f64,
    tc: &mut ThreadCache,
) {
    let ends = |th: &ThreadCapsule| r[th.j as usize] - r[th.i as usize];
    let l2_max = cm
        .threads
        .iter()
        .map(|th| ends(th).norm_squared())
        .fold(0.0, f64::max);
    let reach_m = cm.thickest_thread_m + margin_m + 0.5 * l2_max.sqrt();
    tc.marks.clear();
    tc.marks.resize(cm.threads.len().div_ceil(64), 0);
    let c_body_to_eci = at.c.transpose();
    for (bx, &rad) in shape.boxes.iter().zip(&shape.box_radius_m) {
        let centre = at.r + c_body_to_eci * bx.center_body_m;
        tc.near_points.clear();
        tree.query_sphere(
            &centre,
            (rad + reach_m) * (1.0 + FAR_GROWTH),
            &mut tc.near_points,
        );
        for &p in &tc.near_points {
            for &k in cm.threads_at(p) {
                tc.marks[k as usize / 64] |= 1 << (k % 64);
            }
        }
    }
    let marks = std::mem::take(&mut tc.marks);
    let marked = marks.iter().zip(0u32..).flat_map(|(&word, w)| {
        let bits = std::iter::successors(Some(word), |&b| Some(b & b.wrapping_sub(1)));
        bits.take_while(|&b| b != 0)
            .map(move |b| 64 * w + b.trailing_zeros())
    });
    let threads = marked.map(|k| (k, &cm.threads[k as usize]));
    near_threads(shape, at, r, margin_m, threads, tc);
    tc.marks = marks;
}

/// Every contact of the threads `cand` (index, boxes to test) with `shape`
/// at pose `at`, calling `out(thread, t, contact)` (`contact` in body axes).
fn each_contact(
    cm: &ContactModel,
    shape: &Compound,
    at: &Pose,
    r: &[Vec3],
    cand: impl IntoIterator<Item = (u32, BoxMask)>,
    mut out: impl FnMut(&ThreadCapsule, f64, &super::compound::BodyContact),
) {
    for (k, boxes) in cand {
        let th = &cm.threads[k as usize];
        let (a, b) = (
            at.c * (r[th.i as usize] - at.r),
            at.c * (r[th.j as usize] - at.r),
        );
        shape.segment_contacts(&a, &b, th.radius_m, boxes, |t, c| {
            if t > 0.0 && t < 1.0 {
                out(th, t, &c);
            }
        });
    }
}

/// Normal law and friction of every thread contact of body `b`.
#[allow(clippy::too_many_arguments)] // disjoint parts of the workspace
pub(super) fn apply(
    cm: &ContactModel,
    b: usize,
    shape: &Compound,
    at: &Pose,
    (r, v): (&[Vec3], &[Vec3]),
    sink: &mut Sink,
    sc: &mut Scratch,
    ((threads, boxes), target): ((&[u32], &[BoxMask]), bool),
    records: &mut Vec<Record>,
) {
    let ct = at.c.transpose();
    let cand = threads.iter().copied().zip(boxes.iter().copied());
    each_contact(cm, shape, at, r, cand, |th, t, k| {
        let (i, j) = (th.i as usize, th.j as usize);
        let arm = at.c * ((1.0 - t) * r[i] + t * r[j] - at.r);
        let n = ct * k.normal_body;
        let v_a = at.v + ct * at.w.cross(&arm);
        let v_rel = (1.0 - t) * v[i] + t * v[j] - v_a;
        let (f_n, p_n, f_t, p_t) = law(cm, &n, k.depth_m, &v_rel);
        let f = n * f_n + f_t;
        sink.f[i] += (1.0 - t) * f;
        sink.f[j] += t * f;
        sink.react(sc, (b, target), &at.c, &arm, f, p_n + p_t);
        records.push(Record {
            point: th.i,
            other: th.j,
            w_other: t,
            body: b as u32,
            normal_eci: n,
            arm_body_m: arm,
            depth_m: k.depth_m,
            f_n,
            p_normal_w: p_n,
            f_t_eci: f_t,
            v_surface_eci: v_a,
            p_friction_w: p_t,
        });
    });
}

/// Elastic energy stored in thread contacts at state `y` with points at `r` \[J\].
pub fn elastic_energy(model: &Model, cm: &ContactModel, y: &[f64], r: &[Vec3]) -> f64 {
    let mut e = 0.0;
    for (b, shape) in &cm.shapes {
        let (r_b, v_b, w_b) = pose(model, y, *b);
        let c = rotation_from(y, model.layout.body_q(*b));
        let at = Pose {
            r: r_b,
            v: v_b,
            w: w_b,
            c,
        };
        let all = (0..cm.threads.len() as u32).map(|k| (k, ALL_BOXES));
        each_contact(cm, shape, &at, r, all, |_, _, k| {
            e += hunt_crossley::elastic_energy(k.depth_m, cm.k_c);
        });
    }
    e
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::compound::OrientedBox;
    use crate::math::Mat3;

    /// Deterministic uniform numbers in [-0.5, 0.5).
    fn rng(seed: u64) -> impl FnMut() -> f64 {
        let mut s = seed;
        move || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        }
    }

    /// Knots on a sphere joined in a chain, their tree built, then moved and
    /// the tree inflated by the largest move (as the lazy tree is): wherever
    /// its root sphere, or the tightest sphere about the knots, says no
    /// thread is near, the brute-force test boxes_near finds none; it says
    /// so at the far placements and not at the near ones.
    #[test]
    fn all_far_is_never_wrong_and_answers_when_far() {
        let mut rand = rng(3);
        let shape = Compound::new(vec![
            OrientedBox {
                center_body_m: Vec3::new(1.0, 0.0, 0.0),
                c_body_to_box: Mat3::identity(),
                half_m: Vec3::new(1.0, 0.5, 0.5),
            },
            OrientedBox {
                center_body_m: Vec3::new(-2.0, 0.5, 0.0),
                c_body_to_box: Mat3::identity(),
                half_m: Vec3::new(0.2, 2.0, 0.2),
            },
        ]);
        let c = Mat3::new(0.0, 1.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 1.0);
        let at = Pose {
            r: Vec3::new(5.0, -3.0, 2.0),
            v: Vec3::zeros(),
            w: Vec3::zeros(),
            c,
        };
        let (margin, thick) = (0.04, 0.01);
        const N: usize = 400;
        let (mut far_said, mut near_said) = (0, 0);
        // centres 2 to 7 m from the body: across where the answer turns
        for k in 0..2000 {
            let dist = 2.0 + 5.0 * k as f64 / 2000.0;
            let dir = Vec3::new(rand(), rand(), rand()).normalize();
            let centre = at.r + dir * dist;
            // on a sphere, so the tree's root sphere is nearly tight
            let mut on_sphere = || Vec3::new(rand(), rand(), rand()).normalize() * 1.5;
            let mut r: Vec<Vec3> = (0..N).map(|_| centre + on_sphere()).collect();
            let points: Vec<u32> = (0..N as u32).collect();
            let mut tree = SphereTree::build(&points, &r);
            let mut moved: f64 = 0.0;
            for p in &mut r {
                let d = Vec3::new(rand(), rand(), rand()) * 0.02;
                *p += d;
                moved = moved.max(d.norm());
            }
            tree.inflate(moved);
            // the tree's root, and the tightest sphere about the centre
            let tight_m = r.iter().map(|p| (p - centre).norm()).fold(0.0, f64::max);
            let far_tight = sphere_beyond((centre, tight_m), &shape, &at, thick + margin);
            let far = all_far(&tree, &shape, &at, thick + margin) || far_tight;
            let any_near = (0..N as u32 - 1).any(|i| {
                let th = ThreadCapsule {
                    i,
                    j: i + 1,
                    radius_m: thick,
                };
                let (a, b) = (
                    at.c * (r[i as usize] - at.r),
                    at.c * (r[i as usize + 1] - at.r),
                );
                boxes_near(&th, &a, &b, &shape, margin) != 0
            });
            assert!(
                !(far && any_near),
                "placement {k}: said far with a thread near"
            );
            far_said += usize::from(far);
            near_said += usize::from(any_near);
        }
        assert!(
            far_said > 200 && near_said > 200,
            "{far_said} far, {near_said} near of 2000"
        );
    }

    /// Threads 3 m long (each its own pair of knots) laid across a 0.2 m box
    /// through random points near it, the knots then moved and the tree
    /// inflated as the lazy tree is: the tree's re-query gives the
    /// brute-force list, and many of the threads it finds have both ends
    /// beyond the box's bounding sphere plus the margin (what the half
    /// length in the reach is for).
    #[test]
    fn the_tree_requery_gives_the_brute_force_threads() {
        let mut rand = rng(7);
        let shape = Compound::new(vec![OrientedBox {
            center_body_m: Vec3::new(0.5, 0.0, 0.0),
            c_body_to_box: Mat3::identity(),
            half_m: Vec3::new(0.1, 0.1, 0.1),
        }]);
        let at = Pose {
            r: Vec3::new(1.0, 2.0, -1.0),
            v: Vec3::zeros(),
            w: Vec3::zeros(),
            c: Mat3::new(0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0),
        };
        let centre = at.r + at.c.transpose() * shape.boxes[0].center_body_m;
        const N: u32 = 300;
        let mut r = vec![];
        for _ in 0..N {
            let through = centre + Vec3::new(rand(), rand(), rand()) * 0.8;
            let dir = Vec3::new(rand(), rand(), rand()).normalize();
            r.extend([through - dir * 1.5, through + dir * 1.5]);
        }
        let threads: Vec<ThreadCapsule> = (0..N)
            .map(|k| ThreadCapsule {
                i: 2 * k,
                j: 2 * k + 1,
                radius_m: 0.001 * (1.0 + (k % 3) as f64),
            })
            .collect();
        let cm = contact_model(threads, 2 * N);
        let mut tree = SphereTree::build(&cm.points, &r);
        let mut moved: f64 = 0.0;
        for p in &mut r {
            let d = Vec3::new(rand(), rand(), rand()) * 0.01;
            *p += d;
            moved = moved.max(d.norm());
        }
        tree.inflate(moved);
        let margin = CACHE_MARGIN_RADII * cm.node_radius_m;
        let mut by_force = ThreadCache::default();
        let all = cm.threads.iter().zip(0u32..).map(|(th, k)| (k, th));
        near_threads(&shape, &at, &r, margin, all, &mut by_force);
        let mut tc = ThreadCache::default();
        from_tree(&cm, (&shape, &at), &r, &tree, margin, &mut tc);
        assert_eq!(
            (&tc.threads, &tc.boxes),
            (&by_force.threads, &by_force.boxes)
        );
        let brute = by_force.threads;
        let reach = shape.box_radius_m[0] + cm.thickest_thread_m + margin;
        let beyond = |p: u32| (r[p as usize] - centre).norm() > reach;
        let ends_beyond = brute
            .iter()
            .filter(|&&k| beyond(2 * k) && beyond(2 * k + 1));
        let (found, crossing) = (brute.len(), ends_beyond.count());
        assert!(
            found > 30 && crossing > 10,
            "{found} near, {crossing} with both ends beyond"
        );
    }

    /// A contact model of `threads` on points 0..`n_points`, 1 cm knots.
    fn contact_model(threads: Vec<ThreadCapsule>, n_points: u32) -> ContactModel {
        let mut cm = ContactModel {
            node_radius_m: 0.01,
            k_c: 1.0,
            lambda: 0.0,
            alpha_s_m: 0.0,
            mu: 0.0,
            v_s_m_s: 1e-4,
            self_contact: false,
            shapes: vec![],
            points: (0..n_points).collect(),
            threads,
            threads_end_at_points: false,
            thickest_thread_m: 0.0,
            point_thread_start: vec![],
            point_threads: vec![],
        };
        cm.index_threads();
        cm
    }

    /// Threads drifting about a turning, moving body of three boxes crossed
    /// at its centre (so only the surface term bounds the turn), the cache
    /// asked at every step with the drift bound: every (thread, box) that
    /// touches now, or that the evaluation's sphere and slab tests leave
    /// open, is among the cached threads with that box in its set, while the
    /// cache is reused between queries.
    #[test]
    fn the_cached_boxes_cover_every_box_a_thread_nears() {
        let mut rand = rng(11);
        let plain = |c: Vec3, h: Vec3| OrientedBox {
            center_body_m: c,
            c_body_to_box: Mat3::identity(),
            half_m: h,
        };
        let shape = Compound::new(vec![
            plain(Vec3::zeros(), Vec3::new(2.5, 0.15, 0.15)),
            plain(Vec3::zeros(), Vec3::new(0.1, 1.5, 0.1)),
            OrientedBox {
                center_body_m: Vec3::zeros(),
                c_body_to_box: *nalgebra::Rotation3::from_axis_angle(&Vec3::x_axis(), 0.5).matrix(),
                half_m: Vec3::new(0.6, 0.5, 0.02),
            },
        ]);
        const N: u32 = 200;
        let mut r = vec![];
        for _ in 0..N {
            let p = Vec3::new(4.0 * rand() - 1.0, 2.0 * rand(), 2.0 * rand());
            let d = Vec3::new(rand(), rand(), rand()) * 0.6;
            r.extend([p - d, p + d]);
        }
        let threads = (0..N).map(|k| ThreadCapsule {
            i: 2 * k,
            j: 2 * k + 1,
            radius_m: 0.002,
        });
        let cm = contact_model(threads.collect(), 2 * N);
        let mut tc = ThreadCache::default();
        let (mut queries, mut near_pairs, mut touching) = (0, 0, 0);
        let v = Vec3::new(rand(), rand(), rand()) * 0.2;
        for step in 0..400 {
            let angle = 0.002 * step as f64;
            let c = *nalgebra::Rotation3::from_axis_angle(&Vec3::z_axis(), angle).matrix();
            let at = Pose {
                r: Vec3::new(0.0001 * step as f64, 0.0, 0.0),
                v: Vec3::zeros(),
                w: Vec3::zeros(),
                c,
            };
            let mut moved: f64 = 0.0;
            for (k, p) in r.iter_mut().enumerate() {
                let d =
                    v * (1.0 + (k % 5) as f64) * 0.002 + Vec3::new(rand(), rand(), rand()) * 0.001;
                *p += d;
                moved = moved.max(d.norm());
            }
            let was_valid = tc.valid && step > 0;
            let before = tc.centre_m;
            candidates(&cm, (&shape, &at), &r, (moved, None), &mut tc);
            queries += usize::from(!was_valid || tc.centre_m != before);
            for (k, th) in (0u32..).zip(&cm.threads) {
                let (a, b) = (
                    at.c * (r[th.i as usize] - at.r),
                    at.c * (r[th.j as usize] - at.r),
                );
                for (j, (bx, &rad)) in shape.boxes.iter().zip(&shape.box_radius_m).enumerate() {
                    // what the evaluation's test does not reject before the closest point
                    let sphere = near(&a, &b, &bx.center_body_m, rad + th.radius_m);
                    let open = sphere && shape.slab_gap_m(j, &a, &b).0 <= th.radius_m;
                    let mut touches = false;
                    shape.segment_contacts(&a, &b, th.radius_m, box_bit(j), |_, _| touches = true);
                    let slot = tc.threads.binary_search(&k);
                    let mask = slot.map(|s| tc.boxes[s]).unwrap_or(0);
                    let cached = mask & box_bit(j) != 0;
                    assert!(
                        cached || !open,
                        "step {step}: thread {k} open to box {j}, not cached"
                    );
                    assert!(
                        cached || !touches,
                        "step {step}: thread {k} touches box {j}, not cached"
                    );
                    near_pairs += usize::from(open);
                    touching += usize::from(touches);
                }
            }
        }
        assert!(
            queries > 5 && queries < 200,
            "{queries} queries in 400 steps"
        );
        assert!(
            near_pairs > 1000 && touching > 1000,
            "{near_pairs} (thread, box) pairs open, {touching} touching"
        );
    }
}
