//! Broad phase: a bounding-sphere hierarchy over the net and tether points
//! (paper section 2.2, "minimum spherical bounding boxes" after Zachmann
//! 2000; SPEC section 3). Built once by median split (topology fixed: only
//! the spheres move); every radius carries a rounding margin and points are
//! tested exactly, so every query equals a brute-force test.
//! - eager: [`SphereTree::refit`] O(N), then [`SphereTree::query_sphere`];
//! - lazy: [`SphereTree::inflate`] adds a drift bound in O(1);
//!   [`SphereTree::query_sphere_lazy`] costs O(1) when the fat root misses
//!   and refits only when the slack exceeds the refit margin;
//! - [`SphereTree::self_pairs`]: a dual traversal for self contact.
//!
//! Costs and the bounds' construction: docs/design.md, "Broad phase".

use crate::math::Vec3;

/// Most points in one leaf bucket: fewer nodes to refit, a short exact scan.
const LEAF_SIZE: usize = 8;

/// Relative rounding margin on radii, see the module header.
const ROUND_REL: f64 = 1e-14;

/// Bounding-sphere hierarchy over a fixed set of points (net knots, tether beads).
#[derive(Clone, Debug, Default)]
pub struct SphereTree {
    /// Sphere centre per node \[m\], same frame as the positions passed in.
    centre: Vec<Vec3>,
    /// Sphere radius per node at the last refit \[m\]; bounds add `slack_m`.
    radius_m: Vec<f64>,
    /// Per node: right child (internal) or first slot in `order` (leaf).
    link: Vec<u32>,
    /// Per node: 0 for an internal node, else the leaf's number of points.
    count: Vec<u32>,
    /// Point indices, permuted so each leaf's points are contiguous.
    order: Vec<u32>,
    /// Positions of `order` at the last refit \[m\].
    pos: Vec<Vec3>,
    /// Point radius of the last refit \[m\].
    leaf_radius_m: f64,
    /// Sum of the drift bounds passed to `inflate` since the last refit \[m\].
    slack_m: f64,
    /// Number of refits so far (eager and lazy).
    refits: u64,
    /// Lazy mode: slack above which a hit triggers a refit \[m\]; default 0.
    refit_margin_m: f64,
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

/// Sphere around the spheres of radius `radius_m` at `pts`, plus the margin.
#[inline]
fn bucket_sphere(pts: &[Vec3], radius_m: f64) -> (Vec3, f64) {
    let mut lo = pts[0];
    let mut hi = pts[0];
    for p in &pts[1..] {
        lo = lo.inf(p);
        hi = hi.sup(p);
    }
    let c = (lo + hi) * 0.5;
    let d2 = pts
        .iter()
        .map(|p| (p - c).norm_squared())
        .fold(0.0, f64::max);
    let r = d2.sqrt() + radius_m;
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
    /// Indices should be distinct. The spheres are fitted to `r` with point
    /// radius 0 until the first [`SphereTree::refit`]. O(N log N).
    pub fn build(points: &[u32], r: &[Vec3]) -> Self {
        let mut tree = SphereTree {
            order: points.to_vec(),
            ..Default::default()
        };
        if !points.is_empty() {
            let mut order = std::mem::take(&mut tree.order);
            tree.split(&mut order, 0, r);
            tree.order = order;
            tree.pos = vec![Vec3::zeros(); points.len()];
            tree.refit(r, 0.0);
        }
        tree
    }

    /// Lay out the subtree over `pts` (slots from `first` in `order`) in
    /// preorder, appending its nodes.
    fn split(&mut self, pts: &mut [u32], first: usize, r: &[Vec3]) {
        let node = self.centre.len();
        self.centre.push(Vec3::zeros());
        self.radius_m.push(0.0);
        if pts.len() <= LEAF_SIZE {
            self.link.push(first as u32);
            self.count.push(pts.len() as u32);
            return;
        }
        self.link.push(0);
        self.count.push(0);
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
        self.split(left, first, r);
        self.link[node] = self.centre.len() as u32;
        self.split(right, first + mid, r);
    }

    /// Number of points in the tree.
    pub fn len(&self) -> usize {
        self.order.len()
    }

    /// Whether the tree holds no point.
    pub fn is_empty(&self) -> bool {
        self.order.is_empty()
    }

    /// Number of refits so far, eager and lazy (the build counts one).
    pub fn refit_count(&self) -> u64 {
        self.refits
    }

    /// Conservative radius of node `i` \[m\].
    #[inline]
    fn eff_radius(&self, i: usize) -> f64 {
        self.radius_m[i] + self.slack_m
    }

    /// Slots in `order` of leaf `i`.
    #[inline]
    fn slots(&self, i: usize) -> std::ops::Range<usize> {
        let first = self.link[i] as usize;
        first..first + self.count[i] as usize
    }

    /// Refit every node's sphere bottom-up to the current positions, leaves of radius `radius_m` \[m\]. O(N).
    pub fn refit(&mut self, r: &[Vec3], radius_m: f64) {
        self.leaf_radius_m = radius_m;
        for (slot, &p) in self.pos.iter_mut().zip(&self.order) {
            *slot = r[p as usize];
        }
        for i in (0..self.centre.len()).rev() {
            let (c, rad) = if self.count[i] > 0 {
                bucket_sphere(&self.pos[self.slots(i)], radius_m)
            } else {
                let (l, rc) = (i + 1, self.link[i] as usize);
                enclose(
                    &self.centre[l],
                    self.radius_m[l],
                    &self.centre[rc],
                    self.radius_m[rc],
                )
            };
            self.centre[i] = c;
            self.radius_m[i] = rad;
        }
        self.slack_m = 0.0;
        self.refits += 1;
    }

    /// Point indices whose leaf sphere overlaps the sphere (centre, radius); appends to `out`.
    ///
    /// Exact after [`SphereTree::refit`]; after [`SphereTree::inflate`]
    /// without a refit, a superset (points at their last fitted place, grown
    /// by the drift).
    pub fn query_sphere(&self, centre: &Vec3, radius_m: f64, out: &mut Vec<u32>) {
        self.query_sphere_counted(centre, radius_m, out);
    }

    /// As [`SphereTree::query_sphere`], returning the number of nodes tested
    /// (the cost: 1 when the root misses).
    pub fn query_sphere_counted(&self, centre: &Vec3, radius_m: f64, out: &mut Vec<u32>) -> usize {
        let reach = self.leaf_radius_m + self.slack_m + radius_m;
        self.descend(centre, radius_m, out, |k| {
            (self.pos[k] - centre).norm() <= reach
        })
    }

    /// Walk the nodes whose (fat) sphere overlaps (centre, radius_m); push
    /// the points of the reached leaves for which `hit(slot)` holds.
    #[inline]
    fn descend(
        &self,
        centre: &Vec3,
        radius_m: f64,
        out: &mut Vec<u32>,
        hit: impl Fn(usize) -> bool,
    ) -> usize {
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
            if self.count[i] > 0 {
                for k in self.slots(i) {
                    if hit(k) {
                        out.push(self.order[k]);
                    }
                }
            } else {
                stack.push(self.link[i]);
                stack.push(i as u32 + 1);
            }
        }
        tested
    }

    /// Lazy-mode drift: grow every bound by `drift_m` \[m\], an upper bound on
    /// how far any point moved since the previous `inflate` or refit (e.g.
    /// max point speed x dt). O(1).
    pub fn inflate(&mut self, drift_m: f64) {
        debug_assert!(drift_m >= 0.0, "drift bound must be >= 0, got {drift_m}");
        self.slack_m += drift_m.max(0.0);
    }

    /// Lazy mode: the slack \[m\] above which a lazy query that reaches the
    /// tree refits it first (default 0: refit on every hit). A margin of a
    /// fraction of the mesh keeps the fat bounds useful near the target
    /// while refitting once per `margin / drift` steps.
    pub fn set_refit_margin(&mut self, margin_m: f64) {
        self.refit_margin_m = margin_m.max(0.0);
    }

    /// Lazy mode: refit to the current positions `r` when the slack
    /// exceeds the refit margin or the point radius changed, so that
    /// [`SphereTree::self_pairs`] works on bounds at most a margin fat.
    pub fn refresh(&mut self, r: &[Vec3], radius_m: f64) {
        if !self.is_empty()
            && (self.slack_m > self.refit_margin_m || radius_m != self.leaf_radius_m)
        {
            self.refit(r, radius_m);
        }
    }

    /// Accumulated drift slack since the last refit \[m\].
    pub fn slack(&self) -> f64 {
        self.slack_m
    }

    /// Lazy query: the points whose sphere of radius `radius_m` \[m\] at the
    /// current positions `r` overlaps the sphere (centre, query_radius_m);
    /// appends to `out` and returns the number of nodes tested. O(1) when
    /// the fat root misses. Otherwise refits first if the slack exceeds the
    /// refit margin (or the leaf radius changed), then descends with the fat
    /// bounds and tests the reached points exactly at `r`. Equals brute
    /// force whenever the drift bounds passed to [`SphereTree::inflate`] hold.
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
        if self.slack_m > self.refit_margin_m {
            self.refit(r, radius_m);
        }
        let reach = radius_m + query_radius_m;
        self.descend(centre, query_radius_m, out, |k| {
            (r[self.order[k] as usize] - centre).norm() <= reach
        })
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
        let reach = 2.0 * (self.leaf_radius_m + self.slack_m);
        let mut emit = |ka: usize, kb: usize| {
            if (self.pos[ka] - self.pos[kb]).norm() <= reach {
                let (pa, pb) = (self.order[ka], self.order[kb]);
                let (lo, hi) = if pa < pb { (pa, pb) } else { (pb, pa) };
                if !skip(lo, hi) {
                    out.push((lo, hi));
                }
            }
        };
        // node pairs still to test; (i, i) means "pairs within i"
        let mut stack: Vec<(u32, u32)> = Vec::with_capacity(64);
        stack.push((0, 0));
        while let Some((a, b)) = stack.pop() {
            let (a, b) = (a as usize, b as usize);
            let (leaf_a, leaf_b) = (self.count[a] > 0, self.count[b] > 0);
            if a == b {
                if leaf_a {
                    let s = self.slots(a);
                    for ka in s.clone() {
                        for kb in ka + 1..s.end {
                            emit(ka, kb);
                        }
                    }
                } else {
                    let (l, rc) = (a as u32 + 1, self.link[a]);
                    stack.push((l, l));
                    stack.push((rc, rc));
                    stack.push((l, rc));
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
            // open the larger internal node; two leaves: scan all pairs
            let open_a = match (leaf_a, leaf_b) {
                (true, true) => {
                    for ka in self.slots(a) {
                        for kb in self.slots(b) {
                            emit(ka, kb);
                        }
                    }
                    continue;
                }
                (false, true) => true,
                (true, false) => false,
                (false, false) => self.radius_m[a] >= self.radius_m[b],
            };
            if open_a {
                stack.push((a as u32 + 1, b as u32));
                stack.push((self.link[a], b as u32));
            } else {
                stack.push((a as u32, b as u32 + 1));
                stack.push((a as u32, self.link[b]));
            }
        }
    }
}
