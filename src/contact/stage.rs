//! The contact stage of the right-hand side, and what the integrators and
//! the ledger need from it.
//!
//! For every shape body b (pose r_b, rotation C ECI -> body, rate w body
//! axes) and candidate point p (free node or bullet knot): the narrow phase
//! in body axes gives depth x, normal n and surface point s; the body point
//! under the node is a = C (r_p - r_b) = s + (r - x) n, moving at
//! v_a = v_b + C^T (w x a); with v_rel = v_p - v_a,
//!   x_dot = -n . v_rel,  F = F_n(x, x_dot) n + F_t(slip),  slip = v_rel - (v_rel . n) n,
//! F on the point, -F on the body at a (torque a x C(-F)). Why a and not s:
//! the node is a point mass, so only a reaction on the node's line of
//! action conserves angular momentum; a and s differ by less than the node
//! radius along n, which changes neither x_dot nor the normal torque, and
//! the slip at a differs from that at s by w x (r - x) n (w r << v_s..v).
//! The work of the pair is F . v_rel, so the dissipated power is the
//! normal law's plus the friction's, both >= 0 ([`super::hunt_crossley`],
//! [`super::friction`]).
//! Node-node self contact (scene `self_contact`): spheres of radius r among
//! free nodes, normal law only (no friction).
//!
//! Broad phase ([`super::broad`]): one [`SphereTree`] over the contact
//! points, built at the first evaluation and kept in the workspace, in its
//! lazy mode. The drift bound is the workspace's `drift_m`, the sum over
//! kinematics calls of the largest point displacement of each call (exact,
//! folded into the copy from `y`, so valid whatever order an integrator
//! evaluates states in). Each shape body is queried with its bounding sphere
//! (`Compound::bound_radius_m`) at its current position, so the body's own
//! motion needs no bound. Far from every body a query is the fat-root test,
//! O(1): no per-point work in this stage. Each body keeps its candidates
//! (a Verlet list, queried with a margin) until the points' drift plus the
//! body's displacement since the query exceeds the margin; each evaluation
//! then filters the cached points with the brute-force test. Candidates are sorted, so forces
//! are summed in the brute-force order and trajectories are bit-identical to
//! [`Scratch::brute_force`] (tests/contact_broad_equivalence.rs). Self
//! contact uses [`SphereTree::self_pairs`] on the same tree.

use super::broad::SphereTree;
use super::compound::BodyContact;
use super::{friction, hunt_crossley};
use crate::math::{Mat3, Vec3, vec3_at};
use crate::model::{ContactModel, Model};
use crate::step::{Lap, Workspace, rotation_from};

/// Lazy refit margin in node radii: near a body a hit refits the tree only
/// once the accumulated drift exceeds it.
const REFIT_MARGIN_RADII: f64 = 1.0;

/// Candidate-cache margin in node radii: a body's candidates are queried
/// with its bounding sphere grown by this and reused until drift eats it
/// (at 2 m/s and a 3e-5 s substep, one query per ~300 evaluations).
const CACHE_MARGIN_RADII: f64 = 2.0;

/// Candidate cache of one shape body: the points within its bounding
/// sphere + node radius + margin at the last tree query, reused until the
/// points' drift plus the body's displacement since then eats the margin.
#[derive(Debug, Clone, Default)]
struct BodyCache {
    /// Point indices, ascending.
    points: Vec<u32>,
    /// Body position at the query [m].
    centre_m: Vec3,
    /// Point drift bound accumulated since the query [m].
    drift_m: f64,
    valid: bool,
}

/// One active point-body contact of the last evaluation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Record {
    /// Point index (free node or attachment).
    pub point: u32,
    /// Shape body index.
    pub body: u32,
    /// Outward normal, ECI axes.
    pub normal_eci: Vec3,
    /// Surface point from the body's centre of mass, body axes [m].
    pub arm_body_m: Vec3,
    /// Penetration depth [m].
    pub depth_m: f64,
    /// Normal force magnitude [N].
    pub f_n: f64,
    /// Explicit friction force on the point, ECI axes [N].
    pub f_t_eci: Vec3,
    /// Velocity of the body's surface point, ECI axes [m/s].
    pub v_surface_eci: Vec3,
    /// Friction power of `f_t_eci` [W].
    pub p_friction_w: f64,
}

/// Contact results of one evaluation (part of the step's workspace).
#[derive(Debug, Clone, Default)]
pub struct Scratch {
    pub records: Vec<Record>,
    /// Net-on-target force, ECI axes [N].
    pub target_force_eci_n: Vec3,
    /// Net-on-target torque about its centre of mass, body axes [N m].
    pub target_torque_body_n_m: Vec3,
    /// Active contacts on the target.
    pub target_count: usize,
    /// Set when any evaluation saw a target contact; the host clears it.
    pub target_seen: bool,
    /// Test switch: find candidates by checking every point (O(N)) and
    /// self pairs over all node pairs (O(N^2)) instead of the tree.
    pub brute_force: bool,
    /// Broad phase over the contact points; built at the first evaluation.
    tree: Option<SphereTree>,
    /// Per shape body: points near it at the last query (Verlet list).
    cache: Vec<BodyCache>,
    candidates: Vec<u32>,
    pairs: Vec<(u32, u32)>,
}

/// `(a - b).norm() <= radius_m`, bit for bit, taking the sqrt only in a
/// thin shell: sqrt is correctly rounded and monotone, so a squared distance
/// clearly inside or outside decides alone.
#[inline]
fn within(a: &Vec3, b: &Vec3, radius_m: f64) -> bool {
    let d2 = (a - b).norm_squared();
    let r2 = radius_m * radius_m;
    if d2 <= r2 * (1.0 - 1e-9) {
        true
    } else if d2 > r2 * (1.0 + 1e-9) {
        false
    } else {
        d2.sqrt() <= radius_m
    }
}

/// Points of `points` within `radius_m` of `centre` [m], by brute force;
/// the same test as the tree's exact leaf test, so the same sets.
fn candidates(points: &[u32], r: &[Vec3], centre: &Vec3, radius_m: f64, out: &mut Vec<u32>) {
    out.clear();
    out.extend(
        points
            .iter()
            .copied()
            .filter(|&p| within(&r[p as usize], centre, radius_m)),
    );
}

/// Body pose from `y`: offset position, velocity [m, m/s], rate, body axes [rad/s].
fn pose(model: &Model, y: &[f64], b: usize) -> (Vec3, Vec3, Vec3) {
    let lay = &model.layout;
    (
        vec3_at(y, lay.body_r(b)),
        vec3_at(y, lay.body_v(b)),
        vec3_at(y, lay.body_w(b)),
    )
}

/// Every point-shape contact at positions `r` (points), calling `out(point, body, contact)`.
fn each_contact(
    model: &Model,
    cm: &ContactModel,
    y: &[f64],
    r: &[Vec3],
    body_c: &[Mat3],
    cand: &mut Vec<u32>,
    mut out: impl FnMut(usize, usize, &BodyContact, &Vec3),
) {
    for (b, shape) in &cm.shapes {
        let b = *b;
        let (r_b, _, _) = pose(model, y, b);
        candidates(
            &cm.points,
            r,
            &r_b,
            shape.bound_radius_m + cm.node_radius_m,
            cand,
        );
        let c = &body_c[b];
        for &p in cand.iter() {
            let p = p as usize;
            let p_body = c * (r[p] - r_b);
            shape.contacts(&p_body, cm.node_radius_m, |k| out(p, b, &k, &p_body));
        }
    }
}

/// The stage: contact forces on points (attachments pass them to their
/// bodies in the next stage), reactions on the shape bodies, dissipated
/// power into `ws.p_dissipated`, records for the verlet friction kick.
pub fn apply(model: &Model, cm: &ContactModel, y: &[f64], ws: &mut Workspace) {
    // disjoint borrows of the workspace: moving the scratch out and back
    // was two ~200-byte copies per evaluation
    let Workspace {
        r: ws_r,
        v: ws_v,
        f: ws_f,
        body_f,
        body_tau,
        body_c,
        p_dissipated,
        contact: sc,
        drift_m: ws_drift_m,
        profile,
        ..
    } = ws;
    let mut lap = Lap::start(profile.is_some());
    let (mut t_broad, mut t_narrow) = (0.0, 0.0);
    let (mut queries, mut misses, mut narrow_points) = (0u64, 0u64, 0u64);
    let target = model.roles.target;
    sc.target_force_eci_n = Vec3::zeros();
    sc.target_torque_body_n_m = Vec3::zeros();
    sc.target_count = 0;
    let mut cand = std::mem::take(&mut sc.candidates);
    let mut records = std::mem::take(&mut sc.records);
    records.clear();
    let drift_m = std::mem::take(ws_drift_m);
    if sc.brute_force {
        // a tree or cache left behind would miss the drift of these evaluations
        sc.tree = None;
        sc.cache.clear();
    } else if let Some(tree) = &mut sc.tree {
        tree.inflate(drift_m);
    } else {
        let mut tree = SphereTree::build(&cm.points, ws_r);
        tree.set_refit_margin(REFIT_MARGIN_RADII * cm.node_radius_m);
        sc.tree = Some(tree);
    }
    let refits0 = sc.tree.as_ref().map_or(0, SphereTree::refit_count);
    if sc.cache.len() != cm.shapes.len() {
        sc.cache = vec![BodyCache::default(); cm.shapes.len()];
    }
    let margin_m = CACHE_MARGIN_RADII * cm.node_radius_m;
    for (si, (b, shape)) in cm.shapes.iter().enumerate() {
        let b = *b;
        let (r_b, v_b, w_b) = pose(model, y, b);
        let reach = cm.node_radius_m + shape.bound_radius_m;
        cand.clear();
        if let Some(tree) = &mut sc.tree {
            let cache = &mut sc.cache[si];
            cache.drift_m += drift_m;
            // a point outside the cache was farther than reach + margin at
            // the query; it has come closer by at most the point drift plus
            // the body's displacement since
            let moved = cache.drift_m + (r_b - cache.centre_m).norm();
            if !(cache.valid && moved < margin_m * (1.0 - 1e-9)) {
                cache.points.clear();
                let tested = tree.query_sphere_lazy(
                    ws_r,
                    cm.node_radius_m,
                    &r_b,
                    shape.bound_radius_m + margin_m,
                    &mut cache.points,
                );
                // ascending point index: the brute-force summation order
                cache.points.sort_unstable();
                (cache.centre_m, cache.drift_m, cache.valid) = (r_b, 0.0, true);
                queries += 1;
                misses += u64::from(tested == 1 && cache.points.is_empty());
            }
            // the brute-force test on the few cached points: the same set
            cand.extend(
                cache
                    .points
                    .iter()
                    .copied()
                    .filter(|&p| within(&ws_r[p as usize], &r_b, reach)),
            );
        } else {
            candidates(&cm.points, ws_r, &r_b, reach, &mut cand);
        }
        narrow_points += cand.len() as u64;
        t_broad += lap.lap();
        if cand.is_empty() {
            continue;
        }
        let c = body_c[b];
        let ct = c.transpose();
        for &p in cand.iter() {
            let p = p as usize;
            let p_body = c * (ws_r[p] - r_b);
            shape.contacts(&p_body, cm.node_radius_m, |k| {
                let n = ct * k.normal_body;
                let v_a = v_b + ct * w_b.cross(&p_body);
                let v_rel = ws_v[p] - v_a;
                let x_dot = -n.dot(&v_rel);
                let (f_n, p_n) = hunt_crossley::normal_force(k.depth_m, x_dot, cm.k_c, cm.lambda);
                let (f_t, p_t) = if cm.mu > 0.0 {
                    let slip = v_rel - n * n.dot(&v_rel);
                    friction::force(&slip, cm.mu, f_n, cm.v_s_m_s)
                } else {
                    (Vec3::zeros(), 0.0)
                };
                let f = n * f_n + f_t;
                ws_f[p] += f;
                body_f[b] -= f;
                let tau = p_body.cross(&(c * (-f)));
                body_tau[b] += tau;
                *p_dissipated += p_n + p_t;
                if Some(b) == target {
                    sc.target_force_eci_n -= f;
                    sc.target_torque_body_n_m += tau;
                    sc.target_count += 1;
                }
                records.push(Record {
                    point: p as u32,
                    body: b as u32,
                    normal_eci: n,
                    arm_body_m: p_body,
                    depth_m: k.depth_m,
                    f_n,
                    f_t_eci: f_t,
                    v_surface_eci: v_a,
                    p_friction_w: p_t,
                });
            });
        }
        t_narrow += lap.lap();
    }
    if cm.self_contact {
        let n_nodes = model.n_nodes();
        let d = 2.0 * cm.node_radius_m;
        let mut pair = |i: usize, j: usize| {
            let r_ij = ws_r[j] - ws_r[i];
            let l2 = r_ij.norm_squared();
            if l2 >= d * d || l2 == 0.0 {
                return;
            }
            let l = l2.sqrt();
            let u = r_ij / l;
            let x_dot = -u.dot(&(ws_v[j] - ws_v[i]));
            let (f_n, p_n) = hunt_crossley::normal_force(d - l, x_dot, cm.k_c, cm.lambda);
            ws_f[j] += u * f_n;
            ws_f[i] -= u * f_n;
            *p_dissipated += p_n;
        };
        if let Some(tree) = &mut sc.tree {
            tree.refresh(ws_r, cm.node_radius_m);
            sc.pairs.clear();
            // free nodes only: bullets are bodies, not net
            tree.self_pairs(&|_, hi| hi as usize >= n_nodes, &mut sc.pairs);
            sc.pairs.sort_unstable();
            t_broad += lap.lap();
            for &(i, j) in &sc.pairs {
                pair(i as usize, j as usize);
            }
        } else {
            for i in 0..n_nodes {
                for j in i + 1..n_nodes {
                    pair(i, j);
                }
            }
        }
        t_narrow += lap.lap();
    }
    if let Some(p) = profile {
        p.broad_s += t_broad;
        p.narrow_s += t_narrow;
        p.broad_queries += queries;
        p.broad_root_misses += misses;
        p.narrow_points += narrow_points;
        p.broad_refits += sc.tree.as_ref().map_or(0, SphereTree::refit_count) - refits0;
    }
    sc.target_seen |= sc.target_count > 0;
    sc.records = records;
    sc.candidates = cand;
}

/// Locally implicit friction after a verlet velocity kick of length `c` [s]
/// (see [`super::friction`]): for each contact of the last evaluation,
/// replace the explicit friction impulse `c f_t` by the backward-Euler one,
/// give the difference back to the body at the contact point, and correct
/// the dissipated-energy entry of `y`.
pub fn kick_friction(model: &Model, cm: &ContactModel, ws: &Workspace, y: &mut [f64], c: f64) {
    if cm.mu <= 0.0 {
        return;
    }
    let lay = &model.layout;
    let n_nodes = model.n_nodes();
    for rec in &ws.contact.records {
        if rec.f_n <= 0.0 {
            continue;
        }
        let p = rec.point as usize;
        let (o, m) = if p < n_nodes {
            (lay.node_v(p), model.nodes.mass_kg[p])
        } else {
            // bullet knot at the bullet's centre of mass: translation only
            let ab = model.attachments[p - n_nodes].body;
            (lay.body_v(ab), model.bodies[ab].mass_kg)
        };
        let n = rec.normal_eci;
        let v_pre = vec3_at(y, o) - rec.f_t_eci * (c / m);
        let rel = v_pre - rec.v_surface_eci;
        let s0 = rel - n * n.dot(&rel);
        let sigma0 = s0.norm();
        let beta = c * cm.mu * rec.f_n / m;
        let sigma1 = friction::implicit_slip(sigma0, beta, cm.v_s_m_s);
        let impulse = if sigma0 > 0.0 {
            s0 * (m * (sigma1 - sigma0) / sigma0)
        } else {
            Vec3::zeros()
        };
        let v1 = v_pre + impulse / m;
        y[o..o + 3].copy_from_slice(v1.as_slice());
        // the body's explicit reaction was -c f_t: move it to -impulse
        let b = rec.body as usize;
        let body = &model.bodies[b];
        let dj = impulse - rec.f_t_eci * c;
        let ob = lay.body_v(b);
        let vb = vec3_at(y, ob) - dj / body.mass_kg;
        y[ob..ob + 3].copy_from_slice(vb.as_slice());
        let ow = lay.body_w(b);
        let dw = body.inv_inertia_body * rec.arm_body_m.cross(&(ws.body_c[b] * (-dj)));
        let wb = vec3_at(y, ow) + dw;
        y[ow..ow + 3].copy_from_slice(wb.as_slice());
        y[lay.dissipated()] += impulse.norm() * 0.5 * (sigma0 + sigma1) - c * rec.p_friction_w;
    }
}

/// Elastic energy stored in contacts at state `y` with points at `r` [J].
pub fn elastic_energy(model: &Model, cm: &ContactModel, y: &[f64], r: &[Vec3]) -> f64 {
    let body_c: Vec<Mat3> = (0..model.bodies.len())
        .map(|b| rotation_from(y, model.layout.body_q(b)))
        .collect();
    let mut e = 0.0;
    let mut cand = vec![];
    each_contact(model, cm, y, r, &body_c, &mut cand, |_, _, k, _| {
        e += hunt_crossley::elastic_energy(k.depth_m, cm.k_c);
    });
    if cm.self_contact {
        let d = 2.0 * cm.node_radius_m;
        let n = model.n_nodes();
        for i in 0..n {
            for j in i + 1..n {
                let x = d - (r[j] - r[i]).norm();
                e += hunt_crossley::elastic_energy(x, cm.k_c);
            }
        }
    }
    e
}

/// Stiffness [N/m] and damping [N s/m] a contact may reach at each point
/// within the next macro step, added to `ksum`/`csum` of the verlet bound.
/// The depth is not known ahead, so it is estimated as 2 x the largest of:
/// the current depth, the depth that stops the point's approach speed
/// (k_c x^2.5 / 2.5 = m v^2 / 2, v = |v_p - v_b| + |w| |r_p - r_b|), and the
/// depth that balances the thread tension on it ((T/k_c)^(2/3)). dF_n/dx =
/// 1.5 x^0.5 (k_c + lambda v) grows only as the square root of that
/// estimate, so the factor 2 costs 30% of the step. Half of each value is
/// added: the bound's sums count a two-sided spring, a contact has one side.
/// Pairs that cannot meet within the macro step (`Workspace::horizon_s`)
/// are skipped, and the body's rotation counts at its bounding radius, not
/// at the point's distance: otherwise a far tumbling target shrinks the step.
#[allow(clippy::too_many_arguments)]
pub fn stiffness_estimate(
    model: &Model,
    cm: &ContactModel,
    y: &[f64],
    ws: &Workspace,
    tension_sum: &[f64],
    mass: &dyn Fn(usize) -> f64,
    ksum: &mut [f64],
    csum: &mut [f64],
    depth: &mut [f64],
    cand: &mut Vec<u32>,
) {
    // depth: zeros on entry, one per point
    each_contact(model, cm, y, &ws.r, &ws.body_c, cand, |p, _, k, _| {
        depth[p] = f64::max(depth[p], k.depth_m);
    });
    // the coming macro step [s]; unknown (0): every pair counts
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
            if gap > 2.0 * (v * h + 0.5 * (tension_sum[p] / m) * h * h) {
                continue;
            }
            let x_kin = (1.25 * m * v * v / cm.k_c).powf(0.4);
            let x_static = (tension_sum[p] / cm.k_c).powf(2.0 / 3.0);
            let x = (2.0 * depth[p].max(x_kin).max(x_static)).min(2.0 * x_max);
            let (k, c) = hunt_crossley::tangent(x, v, cm.k_c, cm.lambda);
            ksum[p] += 0.5 * k;
            csum[p] += 0.5 * c;
        }
    }
}
