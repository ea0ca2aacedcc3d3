//! Broad phase (`contact::broad::SphereTree`) against brute force: every
//! query and self-pair set must equal the O(N) / O(N^2) all-points test,
//! on random clouds, a deforming net, in eager and lazy mode, and on
//! degenerate inputs (empty, one point, coincident points).

use std::collections::BTreeSet;
use tethernet::contact::broad::SphereTree;
use tethernet::math::Vec3;

/// splitmix64: a small deterministic generator, so failures reproduce.
struct Rng(u64);
impl Rng {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    /// Uniform in [lo, hi).
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * ((self.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
    }
    fn vec(&mut self, half_m: f64) -> Vec3 {
        Vec3::new(
            self.uniform(-half_m, half_m),
            self.uniform(-half_m, half_m),
            self.uniform(-half_m, half_m),
        )
    }
}

fn brute_query(points: &[u32], r: &[Vec3], leaf_m: f64, c: &Vec3, rad_m: f64) -> BTreeSet<u32> {
    points
        .iter()
        .copied()
        .filter(|&p| (r[p as usize] - c).norm() <= leaf_m + rad_m)
        .collect()
}

fn brute_pairs(
    points: &[u32],
    r: &[Vec3],
    leaf_m: f64,
    skip: &dyn Fn(u32, u32) -> bool,
) -> BTreeSet<(u32, u32)> {
    let mut s = BTreeSet::new();
    for (i, &a) in points.iter().enumerate() {
        for &b in &points[i + 1..] {
            let (lo, hi) = (a.min(b), a.max(b));
            if (r[a as usize] - r[b as usize]).norm() <= 2.0 * leaf_m && !skip(lo, hi) {
                s.insert((lo, hi));
            }
        }
    }
    s
}

fn as_set(v: &[u32]) -> BTreeSet<u32> {
    let s: BTreeSet<u32> = v.iter().copied().collect();
    assert_eq!(s.len(), v.len(), "a point was reported twice");
    s
}

/// Square net of `n x n` knots, mesh `mesh_m`, in the x-y plane.
fn grid(n: usize, mesh_m: f64) -> Vec<Vec3> {
    let mut r = Vec::with_capacity(n * n);
    for i in 0..n {
        for j in 0..n {
            r.push(Vec3::new(i as f64 * mesh_m, j as f64 * mesh_m, 0.0));
        }
    }
    r
}

/// A smooth deformation of the grid at time t: billowing, drifting,
/// turning: moves every knot by at most `speed_bound(amp)` per unit t.
fn deform(r0: &[Vec3], t: f64, amp_m: f64) -> Vec<Vec3> {
    let (s, c) = (0.3 * t).sin_cos();
    r0.iter()
        .map(|p| {
            let z = amp_m * (2.0 * p.x + t).sin() * (1.5 * p.y - 0.7 * t).cos();
            let q = Vec3::new(c * p.x - s * p.y, s * p.x + c * p.y, z);
            q + Vec3::new(0.4 * t, -0.2 * t, 0.1 * t)
        })
        .collect()
}

#[test]
fn query_equals_brute_force_on_random_clouds() {
    let mut rng = Rng(7);
    for &(n, half_m, leaf_m) in &[
        (1usize, 1.0, 0.1),
        (2, 1.0, 0.1),
        (3, 1.0, 0.0),
        (17, 1.0, 0.05),
        (200, 2.0, 0.02),
        (1500, 5.0, 0.1),
    ] {
        let r: Vec<Vec3> = (0..n).map(|_| rng.vec(half_m)).collect();
        let points: Vec<u32> = (0..n as u32).collect();
        let mut tree = SphereTree::build(&points, &r);
        tree.refit(&r, leaf_m);
        assert_eq!(tree.len(), n);
        for _ in 0..200 {
            let c = rng.vec(1.5 * half_m);
            let rad_m = rng.uniform(0.0, 0.5 * half_m);
            let mut out = vec![];
            tree.query_sphere(&c, rad_m, &mut out);
            assert_eq!(
                as_set(&out),
                brute_query(&points, &r, leaf_m, &c, rad_m),
                "n = {n}, query at {c:?} radius {rad_m}"
            );
        }
    }
}

#[test]
fn root_sphere_encloses_every_leaf_sphere() {
    let mut rng = Rng(11);
    let r: Vec<Vec3> = (0..500).map(|_| rng.vec(3.0)).collect();
    let points: Vec<u32> = (0..500).collect();
    let mut tree = SphereTree::build(&points, &r);
    let leaf_m = 0.25;
    tree.refit(&r, leaf_m);
    let (c, rad_m) = tree.root();
    let needed = r
        .iter()
        .map(|p| (p - c).norm() + leaf_m)
        .fold(0.0, f64::max);
    assert!(rad_m >= needed, "root radius {rad_m} < {needed}");
    // the two-sphere bound is loose but not absurd: within 2x the cloud's extent
    assert!(rad_m <= 2.0 * (3.0 * 3f64.sqrt() + leaf_m));
}

#[test]
fn query_equals_brute_force_on_a_deforming_net_after_refit() {
    let n = 21;
    let r0 = grid(n, 0.1);
    let points: Vec<u32> = (0..(n * n) as u32).collect();
    let mut tree = SphereTree::build(&points, &r0);
    let leaf_m = 0.02;
    let mut rng = Rng(3);
    for step in 0..60 {
        let t = step as f64 * 0.25;
        let r = deform(&r0, t, 0.3);
        tree.refit(&r, leaf_m);
        // target near the net's current centre, and far away
        let mid = r[(n * n) / 2];
        for c in [mid + rng.vec(0.8), mid + Vec3::new(50.0, 0.0, 0.0)] {
            let rad_m = rng.uniform(0.05, 0.6);
            let mut out = vec![];
            tree.query_sphere(&c, rad_m, &mut out);
            assert_eq!(as_set(&out), brute_query(&points, &r, leaf_m, &c, rad_m));
        }
    }
}

#[test]
fn subset_of_point_indices_is_respected() {
    // only the even points are in the tree; odd ones sit on the query
    let mut rng = Rng(5);
    let r: Vec<Vec3> = (0..400).map(|_| rng.vec(1.0)).collect();
    let points: Vec<u32> = (0..400).filter(|p| p % 2 == 0).collect();
    let mut tree = SphereTree::build(&points, &r);
    tree.refit(&r, 0.05);
    for _ in 0..100 {
        let c = rng.vec(1.0);
        let mut out = vec![];
        tree.query_sphere(&c, 0.3, &mut out);
        assert!(out.iter().all(|p| p % 2 == 0));
        assert_eq!(as_set(&out), brute_query(&points, &r, 0.05, &c, 0.3));
    }
}

#[test]
fn far_query_tests_only_the_root() {
    let n = 55;
    let r = grid(n, 0.04);
    let points: Vec<u32> = (0..(n * n) as u32).collect();
    let mut tree = SphereTree::build(&points, &r);
    tree.refit(&r, 0.005);
    let far = Vec3::new(1.0, 1.0, 20.0);
    let mut out = vec![];
    assert_eq!(tree.query_sphere_counted(&far, 0.5, &mut out), 1);
    assert!(out.is_empty());
    // a small target touching a few knots opens O(k log N) nodes, not O(N)
    let near = Vec3::new(1.0, 1.0, 0.01);
    let tested = tree.query_sphere_counted(&near, 0.05, &mut out);
    assert!(!out.is_empty());
    assert!(
        tested < 40 * out.len().max(1) * 12,
        "{tested} nodes tested for {} hits",
        out.len()
    );
    assert!(
        tested < (n * n) / 4,
        "{tested} nodes tested of {}",
        2 * n * n - 1
    );
}

#[test]
fn lazy_queries_equal_brute_force_with_a_true_drift_bound() {
    let n = 25;
    let r0 = grid(n, 0.1);
    let points: Vec<u32> = (0..(n * n) as u32).collect();
    let leaf_m = 0.02;
    let amp_m = 0.3;
    let dt = 0.02;
    let mut refits_by_margin = vec![];
    // margin 0: refit on every hit; 0.2 m and 5 m: fat descents in between
    for margin_m in [0.0, 0.2, 5.0] {
        let mut tree = SphereTree::build(&points, &r0);
        tree.set_refit_margin(margin_m);
        // the bound the caller supplies: max point displacement over the
        // step, measured here (the test's truth, independent of the tree)
        let mut r_prev = deform(&r0, 0.0, amp_m);
        tree.refit(&r_prev, leaf_m);
        let refits0 = tree.refit_count();
        let mut rng = Rng(9);
        let mut far_tests = 0usize;
        let mut far_queries = 0usize;
        for step in 1..400 {
            let t = step as f64 * dt;
            let r = deform(&r0, t, amp_m);
            let drift = r
                .iter()
                .zip(&r_prev)
                .map(|(a, b)| (a - b).norm())
                .fold(0.0, f64::max);
            tree.inflate(drift);
            let mid = r[(n * n) / 2];
            // a target that swings through the net and out beyond its root
            // sphere, and one that stays far
            let swing_m = 2.5 + 2.0 * (0.9 * t).sin();
            let near = mid + Vec3::new(swing_m * (0.7 * t).cos(), swing_m * (0.7 * t).sin(), 0.2);
            let far = mid + Vec3::new(40.0, 0.0, 0.0);
            for (c, is_far) in [(near, false), (far, true)] {
                let rad_m = rng.uniform(0.1, 0.5);
                let mut out = vec![];
                let tested = tree.query_sphere_lazy(&r, leaf_m, &c, rad_m, &mut out);
                assert_eq!(
                    as_set(&out),
                    brute_query(&points, &r, leaf_m, &c, rad_m),
                    "margin {margin_m}, step {step}, far = {is_far}"
                );
                if is_far {
                    far_tests += tested;
                    far_queries += 1;
                }
            }
            r_prev = r;
        }
        // the far target costs the root alone on every step
        assert_eq!(far_tests, far_queries, "margin {margin_m}");
        refits_by_margin.push(tree.refit_count() - refits0);
    }
    // margin 0: the swinging target is answered without a refit on the
    // steps it misses the root; larger margins refit less and less
    let [m0, m1, m2] = refits_by_margin[..] else {
        unreachable!()
    };
    assert!(m0 > 10 && m0 < 300, "{m0} refits in 399 steps");
    assert!(m1 < m0 / 2 && m2 <= 5, "refits {refits_by_margin:?}");
}

#[test]
fn lazy_far_query_needs_no_refit_while_drift_is_below_the_gap() {
    let n = 55;
    let r = grid(n, 0.04);
    let points: Vec<u32> = (0..(n * n) as u32).collect();
    let mut tree = SphereTree::build(&points, &r);
    tree.refit(&r, 0.005);
    let (c0, rad0) = tree.root();
    let target = c0 + Vec3::new(0.0, 0.0, rad0 + 1.0 + 0.5);
    // 0.9 m of accumulated drift: the root still misses by 0.1 m
    let mut out = vec![];
    let refits0 = tree.refit_count();
    for _ in 0..900 {
        tree.inflate(1e-3);
        assert_eq!(tree.query_sphere_lazy(&r, 0.005, &target, 0.5, &mut out), 1);
    }
    assert!(out.is_empty());
    assert_eq!(tree.refit_count(), refits0);
    let (_, rad) = tree.root();
    assert!((rad - (rad0 + 0.9)).abs() < 1e-9, "root radius {rad}");
    // once the fat bound reaches the target the query refits once, finds
    // nothing (the net never moved) and the root is tight again
    for _ in 0..200 {
        tree.inflate(1e-3);
    }
    let tested = tree.query_sphere_lazy(&r, 0.005, &target, 0.5, &mut out);
    assert_eq!(tested, 1, "the refitted root misses");
    assert!(out.is_empty());
    assert_eq!(tree.refit_count(), refits0 + 1);
    assert_eq!(tree.root(), (c0, rad0));
}

#[test]
fn self_pairs_equal_brute_force() {
    let mut rng = Rng(13);
    for &(n, half_m, leaf_m) in &[(2usize, 0.1, 0.1), (60, 1.0, 0.15), (700, 2.0, 0.08)] {
        let r: Vec<Vec3> = (0..n).map(|_| rng.vec(half_m)).collect();
        let points: Vec<u32> = (0..n as u32).collect();
        let mut tree = SphereTree::build(&points, &r);
        tree.refit(&r, leaf_m);
        let none = |_: u32, _: u32| false;
        let mut out = vec![];
        tree.self_pairs(&none, &mut out);
        let got: BTreeSet<(u32, u32)> = out.iter().copied().collect();
        assert_eq!(got.len(), out.len(), "a pair was reported twice");
        assert!(out.iter().all(|&(a, b)| a < b));
        assert_eq!(got, brute_pairs(&points, &r, leaf_m, &none), "n = {n}");
    }
}

#[test]
fn self_pairs_skip_predicate_removes_joined_knots() {
    // a crumpled net: knots joined by a thread (grid neighbours) are skipped
    let n = 20;
    let r0 = grid(n, 0.1);
    let r = deform(&r0, 2.0, 0.15);
    let points: Vec<u32> = (0..(n * n) as u32).collect();
    let mut tree = SphereTree::build(&points, &r0);
    let leaf_m = 0.06; // neighbours at ~0.1 m overlap
    tree.refit(&r, leaf_m);
    let nu = n as u32;
    let joined = move |a: u32, b: u32| {
        let (ia, ja, ib, jb) = (a / nu, a % nu, b / nu, b % nu);
        ia.abs_diff(ib) + ja.abs_diff(jb) == 1
    };
    let mut all = vec![];
    tree.self_pairs(&|_, _| false, &mut all);
    let mut kept = vec![];
    tree.self_pairs(&joined, &mut kept);
    assert!(
        all.iter().any(|&(a, b)| joined(a, b)),
        "test needs joined pairs"
    );
    assert!(kept.iter().all(|&(a, b)| !joined(a, b)));
    let got: BTreeSet<(u32, u32)> = kept.iter().copied().collect();
    assert_eq!(got, brute_pairs(&points, &r, leaf_m, &joined));
    let mut none = vec![];
    tree.self_pairs(&|_, _| true, &mut none);
    assert!(none.is_empty());
}

#[test]
fn empty_and_single_point_trees_do_not_panic() {
    let mut empty = SphereTree::build(&[], &[]);
    assert!(empty.is_empty());
    empty.refit(&[], 0.1);
    empty.inflate(0.5);
    let mut out = vec![];
    empty.query_sphere(&Vec3::zeros(), 1.0, &mut out);
    assert_eq!(
        empty.query_sphere_lazy(&[], 0.1, &Vec3::zeros(), 1.0, &mut out),
        0
    );
    let mut pairs = vec![];
    empty.self_pairs(&|_, _| false, &mut pairs);
    assert!(out.is_empty() && pairs.is_empty());
    assert_eq!(empty.root().1, 0.0);

    let r = vec![Vec3::new(9.0, 9.0, 9.0), Vec3::new(1.0, 2.0, 3.0)];
    let mut one = SphereTree::build(&[1], &r);
    one.refit(&r, 0.1);
    assert_eq!(one.len(), 1);
    let (c, rad_m) = one.root();
    assert_eq!(c, r[1]);
    assert!((0.1..0.1 + 1e-12).contains(&rad_m), "root radius {rad_m}");
    one.query_sphere(&Vec3::new(1.0, 2.0, 3.25), 0.2, &mut out);
    assert_eq!(out, vec![1]);
    out.clear();
    one.query_sphere(&Vec3::new(1.0, 2.0, 3.35), 0.2, &mut out);
    assert!(out.is_empty());
    one.self_pairs(&|_, _| false, &mut pairs);
    assert!(pairs.is_empty());
}

#[test]
fn coincident_points_are_all_found() {
    let r = vec![Vec3::new(0.5, 0.5, 0.5); 64];
    let points: Vec<u32> = (0..64).collect();
    let mut tree = SphereTree::build(&points, &r);
    tree.refit(&r, 0.01);
    let mut out = vec![];
    tree.query_sphere(&Vec3::new(0.5, 0.5, 0.52), 0.015, &mut out);
    assert_eq!(as_set(&out).len(), 64);
    let mut pairs = vec![];
    tree.self_pairs(&|_, _| false, &mut pairs);
    assert_eq!(pairs.len(), 64 * 63 / 2);
    // a leaf radius of zero still reports exact touching
    tree.refit(&r, 0.0);
    out.clear();
    tree.query_sphere(&Vec3::new(0.5, 0.5, 0.5), 0.0, &mut out);
    assert_eq!(out.len(), 64);
}

#[test]
fn refit_follows_large_motion_and_a_new_leaf_radius() {
    // the tree built on one layout stays correct after the points are
    // shuffled far from it (only efficiency depends on coherence)
    let mut rng = Rng(21);
    let r0: Vec<Vec3> = (0..300).map(|_| rng.vec(1.0)).collect();
    let points: Vec<u32> = (0..300).collect();
    let mut tree = SphereTree::build(&points, &r0);
    let r: Vec<Vec3> = (0..300)
        .map(|_| rng.vec(10.0) + Vec3::new(1e3, 0.0, 0.0))
        .collect();
    for leaf_m in [0.0, 0.3, 1.5] {
        tree.refit(&r, leaf_m);
        for _ in 0..50 {
            let c = rng.vec(10.0) + Vec3::new(1e3, 0.0, 0.0);
            let mut out = vec![];
            tree.query_sphere(&c, 1.0, &mut out);
            assert_eq!(as_set(&out), brute_query(&points, &r, leaf_m, &c, 1.0));
        }
    }
}
