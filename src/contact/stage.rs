//! The contact stage of the right-hand side (paper eq. 6-12, SPEC section 3).
//!
//! For every shape body b (pose r_b, rotation C ECI -> body, rate w in body
//! axes) and candidate point p: the narrow phase in body axes gives depth
//! x, normal n; the body point under the node a = C (r_p - r_b) moves at
//! v_a = v_b + C^T (w x a); with v_rel = v_p - v_a,
//!   x_dot = -n . v_rel,  F = F_n(x, x_dot) n + F_t(slip),  slip = v_rel - (v_rel . n) n,
//! F on the point, -F on the body at a (torque a x C(-F)). The reaction
//! acts at a, on the node's line of action, so angular momentum is
//! conserved. The dissipated power is the normal law's plus the friction's.
//! Node-node self contact: spheres among free nodes, normal law only.
//!
//! Broad phase: one lazy [`SphereTree`] over the contact points, and per
//! shape body a candidate cache queried with a margin; candidates are
//! sorted, so forces are summed in the brute-force order and trajectories
//! are bit-identical to [`Scratch::brute_force`]
//! (tests/contact_broad_equivalence.rs).

use super::broad::SphereTree;
use super::compound::{ALL_BOXES, BoxMask, Compound, box_bit};
use super::hunt_crossley;
use super::query::{candidates, pose, within};
use super::scratch::{BodyCache, Record, Scratch, ThreadCache};
use super::sink::{Pose, Sink, law};
use crate::math::{Mat3, Vec3};
use crate::model::{ContactModel, Model};
use crate::profile::{Lap, StageProfile};
use crate::workspace::Workspace;

/// Lazy refit margin in node radii: near a body a hit refits the tree only
/// once the accumulated drift exceeds it.
const REFIT_MARGIN_RADII: f64 = 1.0;

/// Candidate-cache margin in node radii: a body's candidates are queried
/// with its bounding sphere grown by this and reused until drift eats it
/// (at 2 m/s and a 3e-5 s substep, one query per ~300 evaluations).
const CACHE_MARGIN_RADII: f64 = 2.0;

/// Relative shrink of the cache margin: round-off in the drift sum never
/// keeps a stale cache.
const CACHE_MARGIN_SHRINK: f64 = 1e-9;

/// Broad-phase counters of one evaluation, for the profile.
#[derive(Default)]
struct Counts {
    queries: u64,
    misses: u64,
    narrow_points: u64,
    t_broad: f64,
    t_narrow: f64,
}

/// The stage: contact forces on points (attachments pass them to their
/// bodies in the next stage), reactions on the shape bodies, dissipated
/// power into `ws.p_dissipated`, records for the verlet contact kick.
pub fn apply(model: &Model, cm: &ContactModel, y: &[f64], ws: &mut Workspace) {
    let Workspace {
        r,
        v,
        f,
        body_f,
        body_tau,
        body_c,
        p_dissipated,
        contact: sc,
        drift_m,
        profile,
        ..
    } = ws;
    let mut lap = Lap::start(profile.is_some());
    let mut counts = Counts::default();
    let mut sink = Sink {
        f,
        body_f,
        body_tau,
        p_dissipated,
    };
    let drift_m = std::mem::take(drift_m);
    begin(sc, cm, r, drift_m);
    let refits0 = sc.tree.as_ref().map_or(0, SphereTree::refit_count);
    let mut cand = std::mem::take(&mut sc.candidates);
    let mut cand_boxes = std::mem::take(&mut sc.candidate_boxes);
    let mut records = std::mem::take(&mut sc.records);
    records.clear();
    for (si, (b, shape)) in cm.shapes.iter().enumerate() {
        let on = shaped(model, y, (si, *b), shape, &body_c[*b]);
        let cands = (&mut cand, &mut cand_boxes);
        body_candidates(sc, cm, &on, r, drift_m, cands, &mut counts);
        counts.narrow_points += cand.len() as u64;
        counts.t_broad += lap.lap();
        let threads = !cm.threads.is_empty();
        if cand.is_empty() && !threads {
            continue;
        }
        if threads {
            thread_pass(cm, &on, (r, v), drift_m, &mut sink, sc, &mut records);
        }
        let cands = (&cand[..], &cand_boxes[..]);
        narrow(cm, &on, cands, (r, v), &mut sink, sc, &mut records);
        counts.t_narrow += lap.lap();
    }
    if cm.self_contact {
        self_contact(
            model.n_nodes(),
            cm,
            sc,
            (r, v),
            &mut sink,
            &mut lap,
            &mut counts,
        );
    }
    if let Some(p) = profile {
        book(p, &counts, sc, refits0);
    }
    sc.target_seen |= sc.target_count > 0;
    sc.records = records;
    sc.candidates = cand;
    sc.candidate_boxes = cand_boxes;
}

/// The shape body a pass handles: its index among the shapes and the
/// bodies, its shape and pose, and whether it is the target.
struct Shaped<'a> {
    si: usize,
    b: usize,
    shape: &'a Compound,
    at: Pose,
    target: bool,
}

/// Shape body `b` (shape `si`) at its pose in `y`.
fn shaped<'a>(
    model: &Model,
    y: &[f64],
    (si, b): (usize, usize),
    shape: &'a Compound,
    c: &Mat3,
) -> Shaped<'a> {
    let (r, v, w) = pose(model, y, b);
    Shaped {
        si,
        b,
        shape,
        at: Pose { r, v, w, c: *c },
        target: model.roles.target == Some(b),
    }
}

/// The thread contacts of shape body `on`, from its thread cache.
fn thread_pass(
    cm: &ContactModel,
    on: &Shaped,
    rv: (&[Vec3], &[Vec3]),
    drift_m: f64,
    sink: &mut Sink,
    sc: &mut Scratch,
    records: &mut Vec<Record>,
) {
    let mut tc = std::mem::take(&mut sc.thread_cache[on.si]);
    let tree = sc.tree.as_ref();
    super::threads::candidates(cm, (on.shape, &on.at), rv.0, (drift_m, tree), &mut tc);
    let hit = ((&tc.threads[..], &tc.boxes[..]), on.target);
    super::threads::apply(cm, on.b, on.shape, &on.at, rv, sink, sc, hit, records);
    sc.thread_cache[on.si] = tc;
}

/// Clear the target sums and bring the broad phase up to date: a tree or
/// cache left behind by brute force would miss the drift of those
/// evaluations; the lazy tree takes the drift bound, a first call builds it.
fn begin(sc: &mut Scratch, cm: &ContactModel, r: &[Vec3], drift_m: f64) {
    sc.target_force_eci_n = Vec3::zeros();
    sc.target_torque_body_n_m = Vec3::zeros();
    sc.target_count = 0;
    if sc.brute_force {
        sc.tree = None;
        sc.cache.clear();
    } else if let Some(tree) = &mut sc.tree {
        tree.inflate(drift_m);
    } else {
        let mut tree = SphereTree::build(&cm.points, r);
        tree.set_refit_margin(REFIT_MARGIN_RADII * cm.node_radius_m);
        sc.tree = Some(tree);
    }
    if sc.cache.len() != cm.shapes.len() {
        sc.cache = vec![BodyCache::default(); cm.shapes.len()];
    }
    if sc.brute_force || sc.thread_cache.len() != cm.shapes.len() {
        sc.thread_cache = vec![ThreadCache::default(); cm.shapes.len()];
    }
}

/// The points within reach of shape body `on`, ascending, each with the
/// boxes it may touch: from its cache (re-queried from the tree when drift
/// ate the margin, and kept to the points near one of its boxes' bounding
/// spheres, with those boxes), or by brute force. A point or box the cache
/// leaves out cannot touch, so the contacts and their order are the
/// brute-force ones.
fn body_candidates(
    sc: &mut Scratch,
    cm: &ContactModel,
    on: &Shaped,
    r: &[Vec3],
    drift_m: f64,
    (cand, cand_boxes): (&mut Vec<u32>, &mut Vec<BoxMask>),
    counts: &mut Counts,
) {
    let (si, shape, r_b, c_b) = (on.si, on.shape, &on.at.r, &on.at.c);
    let reach = cm.node_radius_m + shape.bound_radius_m;
    cand.clear();
    cand_boxes.clear();
    let Some(tree) = &mut sc.tree else {
        candidates(&cm.points, r, r_b, reach, cand);
        cand_boxes.resize(cand.len(), ALL_BOXES);
        return;
    };
    let margin_m = CACHE_MARGIN_RADII * cm.node_radius_m;
    let cache = &mut sc.cache[si];
    cache.drift_m += drift_m;
    // a point outside the cache was farther than reach + margin from the
    // body (or from each box) at the query; it has come closer by at most
    // the point drift plus how far the body (and its boxes) moved since
    let moved =
        cache.drift_m + shape.box_motion_m((r_b - cache.centre_m).norm(), &(c_b - cache.c_query));
    if !(cache.valid && moved < margin_m * (1.0 - CACHE_MARGIN_SHRINK)) {
        cache.points.clear();
        let tested = tree.query_sphere_lazy(
            r,
            cm.node_radius_m,
            r_b,
            shape.bound_radius_m + margin_m,
            &mut cache.points,
        );
        // ascending point index: the brute-force summation order
        cache.points.sort_unstable();
        let reach = |rad: f64| rad + cm.node_radius_m + margin_m;
        near_boxes(cache, shape, (r, r_b, c_b), reach);
        (cache.centre_m, cache.c_query, cache.drift_m, cache.valid) = (*r_b, *c_b, 0.0, true);
        counts.queries += 1;
        counts.misses += u64::from(tested == 1 && cache.points.is_empty());
    }
    // the brute-force test on the few cached points
    for (&p, &boxes) in cache.points.iter().zip(&cache.boxes) {
        if within(&r[p as usize], r_b, reach) {
            cand.push(p);
            cand_boxes.push(boxes);
        }
    }
}

/// Keep the cached points within `reach(radius)` of one of `shape`'s
/// boxes' centres, each with those boxes (a single box: every point, all
/// boxes); `(r, r_b, c_b)`: the points, the body's position and rotation.
fn near_boxes(
    cache: &mut BodyCache,
    shape: &Compound,
    (r, r_b, c_b): (&[Vec3], &Vec3, &Mat3),
    reach: impl Fn(f64) -> f64,
) {
    cache.boxes.clear();
    if shape.boxes.len() == 1 {
        cache.boxes.resize(cache.points.len(), ALL_BOXES);
        return;
    }
    let boxes = || shape.boxes.iter().zip(&shape.box_radius_m).enumerate();
    let mut kept = 0;
    for k in 0..cache.points.len() {
        let p = cache.points[k];
        let p_body = c_b * (r[p as usize] - r_b);
        let mask = boxes().fold(0, |mask, (kb, (bx, &rad))| {
            let near = (p_body - bx.center_body_m).norm() <= reach(rad);
            if near { mask | box_bit(kb) } else { mask }
        });
        if mask != 0 {
            cache.points[kept] = p;
            cache.boxes.push(mask);
            kept += 1;
        }
    }
    cache.points.truncate(kept);
}

/// Normal law and friction of every candidate of shape body `on` (its target flag:
/// the target's sums are what the outputs report).
fn narrow(
    cm: &ContactModel,
    on: &Shaped,
    (cand, cand_boxes): (&[u32], &[BoxMask]),
    (r, v): (&[Vec3], &[Vec3]),
    sink: &mut Sink,
    sc: &mut Scratch,
    records: &mut Vec<Record>,
) {
    let (b, shape, at, target) = (on.b, on.shape, &on.at, on.target);
    let ct = at.c.transpose();
    for (&p, &boxes) in cand.iter().zip(cand_boxes) {
        let p = p as usize;
        let p_body = at.c * (r[p] - at.r);
        shape.contacts_in(&p_body, cm.node_radius_m, boxes, |k| {
            let n = ct * k.normal_body;
            let v_a = at.v + ct * at.w.cross(&p_body);
            let (f_n, p_n, f_t, p_t) = law(cm, &n, k.depth_m, &(v[p] - v_a));
            let f = n * f_n + f_t;
            sink.f[p] += f;
            sink.react(sc, (b, target), &at.c, &p_body, f, p_n + p_t);
            records.push(Record {
                point: p as u32,
                other: p as u32,
                w_other: 0.0,
                body: b as u32,
                normal_eci: n,
                arm_body_m: p_body,
                depth_m: k.depth_m,
                f_n,
                p_normal_w: p_n,
                f_t_eci: f_t,
                v_surface_eci: v_a,
                p_friction_w: p_t,
            });
        });
    }
}

/// Node-node contact among the free nodes: spheres of the node radius,
/// the normal law only; pairs from the tree, sorted (brute-force order).
fn self_contact(
    n_nodes: usize,
    cm: &ContactModel,
    sc: &mut Scratch,
    (r, v): (&[Vec3], &[Vec3]),
    sink: &mut Sink,
    lap: &mut Lap,
    counts: &mut Counts,
) {
    let d = 2.0 * cm.node_radius_m;
    let mut pair = |i: usize, j: usize| {
        let r_ij = r[j] - r[i];
        let l2 = r_ij.norm_squared();
        if l2 >= d * d || l2 == 0.0 {
            return;
        }
        let l = l2.sqrt();
        let u = r_ij / l;
        let x_dot = -u.dot(&(v[j] - v[i]));
        let (f_n, p_n) = hunt_crossley::normal_force(d - l, x_dot, cm.k_c, cm.lambda);
        sink.f[j] += u * f_n;
        sink.f[i] -= u * f_n;
        *sink.p_dissipated += p_n;
    };
    if let Some(tree) = &mut sc.tree {
        tree.refresh(r, cm.node_radius_m);
        sc.pairs.clear();
        // free nodes only: bullets are bodies, not net
        tree.self_pairs(&|_, hi| hi as usize >= n_nodes, &mut sc.pairs);
        sc.pairs.sort_unstable();
        counts.t_broad += lap.lap();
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
    counts.t_narrow += lap.lap();
}

/// Add this evaluation's times and counts to the profile.
fn book(p: &mut StageProfile, counts: &Counts, sc: &Scratch, refits0: u64) {
    p.broad_s += counts.t_broad;
    p.narrow_s += counts.t_narrow;
    p.broad_queries += counts.queries;
    p.broad_root_misses += counts.misses;
    p.narrow_points += counts.narrow_points;
    p.broad_refits += sc.tree.as_ref().map_or(0, SphereTree::refit_count) - refits0;
}
