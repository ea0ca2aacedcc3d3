//! Broad phase: a bounding-sphere hierarchy over the net and tether points
//! (paper section 2.2, "minimum spherical bounding boxes" after Zachmann
//! 2000; SPEC section 3).
//!
//! Tree: built once by recursive median split along the longest axis of the
//! points' bounding box, one point per leaf, `2N - 1` nodes in preorder
//! (left child of `i` is `i + 1`, so every child has a larger index than its
//! parent and a reverse sweep is bottom-up). Topology is fixed afterwards:
//! the net's connectivity keeps neighbours neighbours, so only the spheres
//! move.
//!
//! Bounds: a leaf is the point's sphere of radius `radius_m`; an internal
//! node is the smallest sphere around its two children's spheres, which for
//! two spheres (c_a, r_a), (c_b, r_b) at distance d is exact: the larger
//! one if d + r_small <= r_large, else r = (d + r_a + r_b)/2 with the centre
//! on the segment c_a c_b at r - r_a from c_a. A node thus bounds all its
//! leaves (not minimally over the leaves, but cheaply). Each internal radius
//! gets a rounding margin `1e-14 (|c|_inf + r)` so pruning never cuts a true
//! overlap, and leaves are tested exactly (touching counts), so results
//! equal a brute-force test.
//!
//! Two ways to keep the bounds current:
//! - eager: [`SphereTree::refit`] sweeps every node bottom-up, O(N); then
//!   [`SphereTree::query_sphere`] is exact and costs O(1) when the query
//!   misses the root (target far) and O(k log N) for k hits near it;
//! - lazy (fat bounds): [`SphereTree::inflate`] adds, in O(1), the caller's
//!   bound on how far any point moved since the last call (e.g. max point
//!   speed x dt, taken from the O(N) pass the integrator already makes) to a
//!   slack that every node's radius carries; bounds stay conservative, never
//!   tight. [`SphereTree::query_sphere_lazy`] tests the fat root: if it
//!   misses, that is the whole cost, O(1), no refit; if it hits while slack
//!   is left, it refits (O(N), slack back to 0) and then queries exactly,
//!   O(k log N). So with the target at gap g from the net's root sphere and
//!   drift d per step, the broad phase costs O(1) per step for g/d steps and
//!   one O(N) refit each time the drift eats the gap; near the target
//!   (g < d) it is the eager O(N) per step. It never misses a contact while
//!   the drift bounds hold, and its results equal brute force.
//!
//! [`SphereTree::self_pairs`] is a dual traversal of the tree against
//! itself (node-node self contact), O(N log N) for a net whose spheres
//! overlap only near neighbours.

use crate::math::Vec3;

/// Marks a leaf in `right` (the root is never a right child).
const LEAF: u32 = 0;

/// Relative rounding margin on internal radii, see the module header.
const ROUND_REL: f64 = 1e-14;

/// Bounding-sphere hierarchy over a fixed set of points (net knots, tether beads).
#[derive(Clone, Debug, Default)]
pub struct SphereTree {
    /// Sphere centre per node [m], same frame as the positions passed in.
    centre: Vec<Vec3>,
    /// Sphere radius per node at the last refit [m]; bounds add `slack_m`.
    radius_m: Vec<f64>,
    /// Right child per node, or `LEAF`.
    right: Vec<u32>,
    /// Point index per leaf (unused for internal nodes).
    point: Vec<u32>,
    /// Leaf radius of the last refit [m].
    leaf_radius_m: f64,
    /// Sum of the drift bounds passed to `inflate` since the last refit [m].
    slack_m: f64,
    /// Number of refits so far (eager and lazy).
    refits: u64,
}

/// Smallest sphere around two spheres, plus the rounding margin.
#[inline]
fn enclose(ca: &Vec3, ra: f64, cb: &Vec3, rb: f64) -> (Vec3, f64) {
    let ab = cb - ca;
    let d = ab.norm();
    let (c, r) = if d + rb <= ra {
        (*ca, ra)
    } else if d + ra <= rb {
        (*cb, rb)
    } else {
        let r = 0.5 * (d + ra + rb);
        // d > |ra - rb| >= 0 here, so the division is safe
        (ca + ab * ((r - ra) / d), r)
    };
    (c, r + ROUND_REL * (c.amax() + r))
}

/// Whether two spheres overlap or touch.
#[inline]
fn overlaps(ca: &Vec3, ra: f64, cb: &Vec3, rb: f64) -> bool {
    (ca - cb).norm() <= ra + rb
}

impl SphereTree {
    /// Build the hierarchy once for `points` (indices into the point arrays the
    /// caller passes to `refit`) from their positions `r` (spatially coherent
    /// grouping, e.g. recursive median split); topology fixed afterwards.
    ///
    /// Indices should be distinct. The spheres are fitted to `r` with leaf
    /// radius 0 until the first [`SphereTree::refit`]. O(N log N).
    pub fn build(points: &[u32], r: &[Vec3]) -> Self {
        let n = points.len();
        let nodes = if n == 0 { 0 } else { 2 * n - 1 };
        let mut tree = SphereTree {
            centre: vec![Vec3::zeros(); nodes],
            radius_m: vec![0.0; nodes],
            right: vec![LEAF; nodes],
            point: vec![0; nodes],
            leaf_radius_m: 0.0,
            slack_m: 0.0,
            refits: 0,
        };
        if n > 0 {
            let mut work = points.to_vec();
            let mut next = 0usize;
            tree.split(&mut work, r, &mut next);
            debug_assert_eq!(next, nodes);
            tree.refit(r, 0.0);
        }
        tree
    }

    /// Lay out the subtree over `pts` in preorder from node `*next`.
    fn split(&mut self, pts: &mut [u32], r: &[Vec3], next: &mut usize) {
        let node = *next;
        *next += 1;
        if pts.len() == 1 {
            self.point[node] = pts[0];
            return;
        }
        let mut lo = Vec3::repeat(f64::INFINITY);
        let mut hi = Vec3::repeat(f64::NEG_INFINITY);
        for &p in pts.iter() {
            lo = lo.inf(&r[p as usize]);
            hi = hi.sup(&r[p as usize]);
        }
        let axis = (hi - lo).imax();
        let mid = pts.len() / 2;
        pts.select_nth_unstable_by(mid, |&a, &b| {
            r[a as usize][axis].total_cmp(&r[b as usize][axis])
        });
        let (left, right) = pts.split_at_mut(mid);
        self.split(left, r, next);
        self.right[node] = *next as u32;
        self.split(right, r, next);
    }

    /// Number of points in the tree.
    pub fn len(&self) -> usize {
        self.centre.len().div_ceil(2)
    }

    /// Whether the tree holds no point.
    pub fn is_empty(&self) -> bool {
        self.centre.is_empty()
    }

    /// Number of refits so far, eager and lazy (the build counts one).
    pub fn refit_count(&self) -> u64 {
        self.refits
    }

    /// Conservative radius of node `i` [m].
    #[inline]
    fn eff_radius(&self, i: usize) -> f64 {
        self.radius_m[i] + self.slack_m
    }

    /// Refit every node's sphere bottom-up to the current positions, leaves of radius `radius_m` [m]. O(N).
    pub fn refit(&mut self, r: &[Vec3], radius_m: f64) {
        self.leaf_radius_m = radius_m;
        for i in (0..self.centre.len()).rev() {
            let rc = self.right[i] as usize;
            if rc == LEAF as usize {
                self.centre[i] = r[self.point[i] as usize];
                self.radius_m[i] = radius_m;
            } else {
                let l = i + 1;
                let (c, rad) = enclose(
                    &self.centre[l],
                    self.radius_m[l],
                    &self.centre[rc],
                    self.radius_m[rc],
                );
                self.centre[i] = c;
                self.radius_m[i] = rad;
            }
        }
        self.slack_m = 0.0;
        self.refits += 1;
    }

    /// Point indices whose leaf sphere overlaps the sphere (centre, radius); appends to `out`.
    ///
    /// Exact after [`SphereTree::refit`]; after [`SphereTree::inflate`]
    /// without a refit, a superset (leaves at their last fitted place, grown
    /// by the drift).
    pub fn query_sphere(&self, centre: &Vec3, radius_m: f64, out: &mut Vec<u32>) {
        self.query_sphere_counted(centre, radius_m, out);
    }

    /// As [`SphereTree::query_sphere`], returning the number of nodes tested
    /// (the cost: 1 when the root misses).
    pub fn query_sphere_counted(&self, centre: &Vec3, radius_m: f64, out: &mut Vec<u32>) -> usize {
        if self.is_empty() {
            return 0;
        }
        // far target: one test, no allocation
        if !overlaps(&self.centre[0], self.eff_radius(0), centre, radius_m) {
            return 1;
        }
        let mut tested = 0;
        let mut stack: Vec<u32> = Vec::with_capacity(64);
        stack.push(0);
        while let Some(i) = stack.pop() {
            let i = i as usize;
            tested += 1;
            if !overlaps(&self.centre[i], self.eff_radius(i), centre, radius_m) {
                continue;
            }
            let rc = self.right[i];
            if rc == LEAF {
                out.push(self.point[i]);
            } else {
                stack.push(rc);
                stack.push(i as u32 + 1);
            }
        }
        tested
    }

    /// Lazy-mode drift: grow every bound by `drift_m` [m], an upper bound on
    /// how far any point moved since the previous `inflate` or refit (e.g.
    /// max point speed x dt). O(1).
    pub fn inflate(&mut self, drift_m: f64) {
        debug_assert!(drift_m >= 0.0, "drift bound must be >= 0, got {drift_m}");
        self.slack_m += drift_m.max(0.0);
    }

    /// Lazy query: the points whose sphere of radius `radius_m` [m] at the
    /// current positions `r` overlaps the sphere (centre, query_radius_m);
    /// appends to `out` and returns the number of nodes tested. O(1) when
    /// the fat root misses; otherwise refits first if any slack is left (or
    /// the leaf radius changed), then queries exactly. Equals brute force
    /// whenever the drift bounds passed to [`SphereTree::inflate`] hold.
    pub fn query_sphere_lazy(
        &mut self,
        r: &[Vec3],
        radius_m: f64,
        centre: &Vec3,
        query_radius_m: f64,
        out: &mut Vec<u32>,
    ) -> usize {
        if self.is_empty() {
            return 0;
        }
        if radius_m != self.leaf_radius_m {
            self.refit(r, radius_m);
        }
        if !overlaps(&self.centre[0], self.eff_radius(0), centre, query_radius_m) {
            return 1;
        }
        if self.slack_m > 0.0 {
            self.refit(r, radius_m);
        }
        self.query_sphere_counted(centre, query_radius_m, out)
    }

    /// Root bounding sphere (centre, radius) after the last refit.
    ///
    /// Includes the drift since then in lazy mode; an empty tree gives
    /// (origin, 0): check [`SphereTree::is_empty`].
    pub fn root(&self) -> (Vec3, f64) {
        if self.is_empty() {
            (Vec3::zeros(), 0.0)
        } else {
            (self.centre[0], self.eff_radius(0))
        }
    }

    /// Pairs (a, b), a < b, of points whose leaf spheres overlap, excluding pairs for which
    /// `skip(a, b)` is true (e.g. points joined by a segment); appends to `out`. For self contact.
    ///
    /// Uses the spheres of the last refit (exact then).
    pub fn self_pairs(&self, skip: &dyn Fn(u32, u32) -> bool, out: &mut Vec<(u32, u32)>) {
        if self.is_empty() {
            return;
        }
        // (a, b) node pairs still to test; (i, i) means "pairs within i"
        let mut stack: Vec<(u32, u32)> = Vec::with_capacity(64);
        stack.push((0, 0));
        while let Some((a, b)) = stack.pop() {
            let (a, b) = (a as usize, b as usize);
            let (ra, rb) = (self.right[a], self.right[b]);
            if a == b {
                if ra != LEAF {
                    let l = a as u32 + 1;
                    stack.push((l, l));
                    stack.push((ra, ra));
                    stack.push((l, ra));
                }
                continue;
            }
            if !overlaps(
                &self.centre[a],
                self.eff_radius(a),
                &self.centre[b],
                self.eff_radius(b),
            ) {
                continue;
            }
            match (ra == LEAF, rb == LEAF) {
                (true, true) => {
                    let (pa, pb) = (self.point[a], self.point[b]);
                    let (lo, hi) = if pa < pb { (pa, pb) } else { (pb, pa) };
                    if !skip(lo, hi) {
                        out.push((lo, hi));
                    }
                }
                // open the larger internal node
                (false, true) => {
                    stack.push((a as u32 + 1, b as u32));
                    stack.push((ra, b as u32));
                }
                (true, false) => {
                    stack.push((a as u32, b as u32 + 1));
                    stack.push((a as u32, rb));
                }
                (false, false) => {
                    if self.radius_m[a] >= self.radius_m[b] {
                        stack.push((a as u32 + 1, b as u32));
                        stack.push((ra, b as u32));
                    } else {
                        stack.push((a as u32, b as u32 + 1));
                        stack.push((a as u32, rb));
                    }
                }
            }
        }
    }
}
