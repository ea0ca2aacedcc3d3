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
//! Node-node contact and body-body contact are estimated alike
//! ([`body_pair_step`] as a step of its own: the bodies are not points).

use super::broad::SphereTree;
use super::hunt_crossley;
use super::query::{each_contact, pose};
use crate::model::{ContactModel, Masses, Model};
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
    let h = horizon(ws);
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
            if out_of_reach(gap, v, t_sum / m, h) {
                continue;
            }
            let x = depth_estimate(depth[p], m, v, t_sum, cm.k_c).min(2.0 * x_max);
            let (k, _) = hunt_crossley::tangent(x, v, cm.k_c, cm.lambda);
            bs.ksum[p] += 0.5 * k;
        }
    }
    if cm.self_contact {
        self_estimate(model, cm, ws, mass, bs.ksum, bs.tsum);
    }
}

/// Whether a gap of `gap_m` closing at up to `v` \[m/s\] under an
/// acceleration `accel` \[m/s^2\] stays open over `h_s` with a margin of 2.
fn out_of_reach(gap_m: f64, v: f64, accel: f64, h_s: f64) -> bool {
    gap_m > 2.0 * (v * h_s + 0.5 * accel * h_s * h_s)
}

/// 2 x the largest of the current depth `depth_m`, the depth that stops
/// `mass_kg` approaching at `v` (k x^2.5 / 2.5 = m v^2 / 2) and the depth
/// that holds `push_n`, for a Hunt-Crossley stiffness `k_c` \[m\].
fn depth_estimate(depth_m: f64, mass_kg: f64, v: f64, push_n: f64, k_c: f64) -> f64 {
    let x_kin = (1.25 * mass_kg * v * v / k_c).powf(0.4);
    let x_static = (push_n / k_c).powf(2.0 / 3.0);
    2.0 * depth_m.max(x_kin).max(x_static)
}

/// The coming macro step \[s\] (`ws.horizon_s`; 0: unknown, infinite).
fn horizon(ws: &Workspace) -> f64 {
    if ws.horizon_s > 0.0 {
        ws.horizon_s
    } else {
        f64::INFINITY
    }
}

/// Node-node contact (`self_contact`): the same estimate per pair of free
/// nodes that may meet within the macro step, with the pair's reduced mass and
/// relative speed; the depth is capped at the overlap of coincident
/// spheres. A pair is a two-sided spring, as a thread: its whole
/// stiffness goes to both sums.
pub fn self_estimate(
    model: &Model,
    cm: &ContactModel,
    ws: &Workspace,
    mass: &dyn Fn(usize) -> f64,
    ksum: &mut [f64],
    tsum: &[f64],
) {
    let h_s = horizon(ws);
    let n = model.n_nodes();
    let (r, v) = (&ws.r[..n], &ws.v[..n]);
    // how far a node may move toward another within the macro step
    let reach = |p: usize| v[p].norm() * h_s + 0.5 * (tsum[p] / mass(p)) * h_s * h_s;
    let farthest = (0..n).map(reach).fold(0.0, f64::max);
    let d = 2.0 * cm.node_radius_m;
    let nodes: Vec<u32> = (0..n as u32).collect();
    let mut tree = SphereTree::build(&nodes, r);
    // leaves of radius r_node + 2 farthest: every pair within d + 4
    // farthest, the most the margin of 2 below lets through
    tree.refit(r, cm.node_radius_m + (2.0 * farthest).min(f64::MAX));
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
        let x = depth_estimate(-gap, mu, v_rel, tsum[i].max(tsum[j]), cm.k_c).min(d);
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

/// Most manifold points one pair of boxes gives (two faces clipped).
const BOX_PAIR_POINTS: usize = 8;

/// Body-body contact (`body_contact`): the largest stable leapfrog step
/// \[s\] the pair's contact allows within the coming macro step, infinite
/// when their bounding spheres cannot meet. Every manifold point the
/// boxes can give shares the approach (the depth that stops it, 2 x the
/// largest of that, the current depth and the depth the bodies' loads
/// hold, as for a node) on the pair's reduced mass along the normal,
/// each body's at its bounding radius (1 / (1/m + R^2 |I^-1|)); the
/// contact damping is explicit here, so it is in the bound.
pub fn body_pair_step(model: &Model, masses: &Masses, y: &[f64], ws: &Workspace) -> f64 {
    let (Some(law), Some(pair)) = (&model.body_contact, &model.pair) else {
        return f64::INFINITY;
    };
    let h = horizon(ws);
    let [a, b] = pair.bodies;
    let ((r_a, v_a, w_a), (r_b, v_b, w_b)) = (pose(model, y, a), pose(model, y, b));
    let [rad_a, rad_b] = [0, 1].map(|k| pair.shapes[k].bound_radius_m);
    let v = (v_b - v_a).norm() + w_a.norm() * rad_a + w_b.norm() * rad_b;
    let props = [a, b].map(|k| model.body_props(masses, y, k));
    let push = ws.body_f[a].norm() + ws.body_f[b].norm();
    let accel = ws.body_f[a].norm() / props[0].mass_kg + ws.body_f[b].norm() / props[1].mass_kg;
    let gap = (r_b - r_a).norm() - rad_a - rad_b;
    if out_of_reach(gap, v, accel, h) {
        return f64::INFINITY;
    }
    let inv_m = |k: usize, rad: f64| {
        let p = &props[k];
        // |I^-1| by its largest row sum (Gershgorin)
        let inv_i =
            p.with_matrices(|_, inv| (0..3).map(|r| inv.row(r).abs().sum()).fold(0.0, f64::max));
        1.0 / p.mass_kg + rad * rad * inv_i
    };
    let mu = 1.0 / (inv_m(0, rad_a) + inv_m(1, rad_b));
    let n = (BOX_PAIR_POINTS * pair.shapes[0].boxes.len() * pair.shapes[1].boxes.len()) as f64;
    let depth = ws.touches.iter().map(|t| t.depth_m).fold(0.0, f64::max);
    let x = depth_estimate(depth, mu, v, push, n * law.k_c);
    let (k, c) = hunt_crossley::tangent(x, v, law.k_c, law.lambda);
    let w = (n * k / mu).sqrt();
    let zeta = n * c / (2.0 * mu * w);
    2.0 * ((1.0 + zeta * zeta).sqrt() - zeta) / w
}
