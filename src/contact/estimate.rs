//! The contact stiffness a point may meet within the coming macro step,
//! for the verlet stability bound (docs/design.md, "Step bound"). The
//! contact damping is not in the bound: verlet kicks it backward Euler
//! ([`super::kick`]).
//!
//! The depth is not known ahead, so it is estimated as 2 x the largest of:
//! the current depth, the depth that stops the point's approach speed
//! (k_c x^2.5 / 2.5 = m v^2 / 2, v = |v_p - v_b| + |w| min(|r_p - r_b|, reach)),
//! and the depth that balances the thread tension on it ((T/k_c)^(2/3)).
//! dF_n/dx = 1.5 x^0.5 (k_c + lambda v) grows only as the square root of
//! that estimate, so the factor 2 costs 30% of the step. Half of the
//! value is added: the bound's sums count a two-sided spring, a contact
//! has one side. Pairs that cannot meet within the macro step are skipped.

use super::broad::SphereTree;
use super::hunt_crossley;
use super::query::{each_contact, pose};
use crate::model::{ContactModel, Model};
use crate::workspace::Workspace;

/// The verlet bound's per-point sums the estimate reads and adds to.
pub struct BoundSums<'a> {
    /// Stiffness \[N/m\], added to.
    pub ksum: &'a mut [f64],
    /// Thread tension on each point \[N\], read.
    pub tsum: &'a [f64],
    /// Contact depth \[m\]: zeros on entry, scratch.
    pub depth: &'a mut [f64],
    /// Candidate scratch.
    pub cand: &'a mut Vec<u32>,
}

/// Add to `bs.ksum` the stiffness a contact may reach
/// at each point within the next macro step (`ws.horizon_s`; 0: unknown,
/// every pair counts); `mass(p)` is the point's effective mass \[kg\].
pub fn stiffness_estimate(
    model: &Model,
    cm: &ContactModel,
    y: &[f64],
    ws: &Workspace,
    mass: &dyn Fn(usize) -> f64,
    bs: BoundSums,
) {
    let depth = bs.depth;
    each_contact(model, cm, y, &ws.r, &ws.body_c, bs.cand, |p, _, k, _| {
        depth[p] = f64::max(depth[p], k.depth_m);
    });
    let h = if ws.horizon_s > 0.0 {
        ws.horizon_s
    } else {
        f64::INFINITY
    };
    for (b, shape) in &cm.shapes {
        let (r_b, v_b, w_b) = pose(model, y, *b);
        let reach = shape.bound_radius_m + cm.node_radius_m;
        // no node centre gets deeper than its radius plus the thickest box's
        // half extent: caps the estimate when a strong pull (a reeled ring)
        // would give a static depth beyond the geometry
        let x_max = cm.node_radius_m
            + shape
                .boxes
                .iter()
                .map(|bx| bx.half_m.min())
                .fold(0.0, f64::max);
        for &p in &cm.points {
            let p = p as usize;
            let m = mass(p);
            let dist = (ws.r[p] - r_b).norm();
            // the body's surface moves at most |w| x its bounding radius
            let v = (ws.v[p] - v_b).norm() + w_b.norm() * dist.min(reach);
            // a point that cannot reach the body's bounding sphere within
            // the macro step (twice its reach at its speed and tension
            // acceleration) adds nothing: a far net must not shrink the step
            let gap = dist - reach;
            let t_sum = bs.tsum[p];
            if gap > 2.0 * (v * h + 0.5 * (t_sum / m) * h * h) {
                continue;
            }
            let x_kin = (1.25 * m * v * v / cm.k_c).powf(0.4);
            let x_static = (t_sum / cm.k_c).powf(2.0 / 3.0);
            let x = (2.0 * depth[p].max(x_kin).max(x_static)).min(2.0 * x_max);
            let (k, _) = hunt_crossley::tangent(x, v, cm.k_c, cm.lambda);
            bs.ksum[p] += 0.5 * k;
        }
    }
    if cm.self_contact {
        self_estimate(model, cm, ws, mass, h, bs.ksum, bs.tsum);
    }
}

/// Node-node contact (`self_contact`): the same estimate per pair of free
/// nodes that may meet within `h_s`, with the pair's reduced mass and
/// relative speed; the depth is capped at the overlap of coincident
/// spheres. A pair is a two-sided spring, as a thread: its whole
/// stiffness goes to both sums.
fn self_estimate(
    model: &Model,
    cm: &ContactModel,
    ws: &Workspace,
    mass: &dyn Fn(usize) -> f64,
    h_s: f64,
    ksum: &mut [f64],
    tsum: &[f64],
) {
    let n = model.n_nodes();
    let (r, v) = (&ws.r[..n], &ws.v[..n]);
    // how far a node may move toward another within the macro step
    let reach = |p: usize| v[p].norm() * h_s + 0.5 * (tsum[p] / mass(p)) * h_s * h_s;
    let farthest = (0..n).map(reach).fold(0.0, f64::max);
    let d = 2.0 * cm.node_radius_m;
    let nodes: Vec<u32> = (0..n as u32).collect();
    let mut tree = SphereTree::build(&nodes, r);
    // leaves of radius r_node + farthest: every pair within d + 2 farthest
    tree.refit(r, cm.node_radius_m + farthest.min(f64::MAX));
    let mut pairs = Vec::new();
    tree.self_pairs(&|_, _| false, &mut pairs);
    let mut stiff = Vec::with_capacity(2 * pairs.len());
    for (i, j) in pairs {
        let (i, j) = (i as usize, j as usize);
        let gap = (r[j] - r[i]).norm() - d;
        if gap > 2.0 * (reach(i) + reach(j)) {
            continue;
        }
        let (m_i, m_j) = (mass(i), mass(j));
        let mu = m_i * m_j / (m_i + m_j);
        let v_rel = (v[j] - v[i]).norm();
        let x_kin = (1.25 * mu * v_rel * v_rel / cm.k_c).powf(0.4);
        let x_static = (tsum[i].max(tsum[j]) / cm.k_c).powf(2.0 / 3.0);
        let x = (2.0 * (-gap).max(x_kin).max(x_static)).min(d);
        let (k, _) = hunt_crossley::tangent(x, v_rel, cm.k_c, cm.lambda);
        stiff.push((i as u32, k));
        stiff.push((j as u32, k));
    }
    // at most KISSING equal spheres touch one at a time: its stiffest candidates
    stiff.sort_unstable_by(|a, b| a.0.cmp(&b.0).then(b.1.total_cmp(&a.1)));
    let mut run = (u32::MAX, 0);
    for (p, k) in stiff {
        run = if run.0 == p { (p, run.1 + 1) } else { (p, 1) };
        if run.1 <= KISSING {
            ksum[p as usize] += k;
        }
    }
}

/// The kissing number: how many equal spheres can touch one without overlapping each other.
const KISSING: usize = 12;
