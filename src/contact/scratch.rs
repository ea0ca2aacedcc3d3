//! What the contact stage keeps between evaluations: the records of the
//! last evaluation, the net-on-target sums, the broad-phase tree and each
//! shape body's candidate cache. Part of the step's workspace.

use super::broad::SphereTree;
use super::compound::BoxMask;
use crate::math::{Mat3, Vec3};

/// Candidate cache of one shape body (a Verlet list): the points within
/// its bounding sphere + node radius + margin at the last tree query (and,
/// for a compound, within one of its boxes' spheres + the same), reused
/// until the points' drift plus the body's (and boxes') motion since then
/// eats the margin.
#[derive(Debug, Clone, Default)]
pub(crate) struct BodyCache {
    /// Point indices, ascending.
    pub(crate) points: Vec<u32>,
    /// Per point of `points`, the boxes whose sphere + node radius + margin
    /// it was within (a single box: all).
    pub(crate) boxes: Vec<BoxMask>,
    /// Body position at the query \[m\].
    pub(crate) centre_m: Vec3,
    /// Body rotation ECI -> body at the query.
    pub(crate) c_query: Mat3,
    /// Point drift bound accumulated since the query \[m\].
    pub(crate) drift_m: f64,
    /// Set by a query, cleared when the cache is dropped.
    pub(crate) valid: bool,
}

/// One active point-body contact of the last evaluation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Record {
    /// Point index (free node or attachment); a thread contact's first end.
    pub point: u32,
    /// A thread contact's second end (a point contact: `point` again).
    pub other: u32,
    /// The second end's share of the force, t in (0, 1) (a point contact: 0).
    pub w_other: f64,
    /// Shape body index.
    pub body: u32,
    /// Outward normal, ECI axes.
    pub normal_eci: Vec3,
    /// Point under the node from the body's centre of mass, body axes \[m\].
    pub arm_body_m: Vec3,
    /// Penetration depth \[m\].
    pub depth_m: f64,
    /// Normal force magnitude \[N\].
    pub f_n: f64,
    /// Power the normal law dissipates at `f_n` \[W\].
    pub p_normal_w: f64,
    /// Explicit friction force on the point, ECI axes \[N\].
    pub f_t_eci: Vec3,
    /// Velocity of the body's surface point, ECI axes \[m/s\].
    pub v_surface_eci: Vec3,
    /// Friction power of `f_t_eci` \[W\].
    pub p_friction_w: f64,
}

/// Thread candidate cache of one shape body: the threads within one of its
/// boxes' bounding spheres + their radius + a margin at the last query,
/// each with those boxes (less those it lies beyond a face plane of by more
/// than the radius and margin), reused until the points' drift plus the
/// boxes' motion (and their surfaces' turn at the cached ends) eats the
/// margin (a segment moves no farther than its ends).
#[derive(Debug, Clone, Default)]
pub(crate) struct ThreadCache {
    /// Thread indices, ascending: this evaluation's candidates.
    pub(crate) threads: Vec<u32>,
    /// Body position at the query \[m\].
    pub(crate) centre_m: Vec3,
    /// Body rotation ECI -> body at the query.
    pub(crate) c_query: Mat3,
    /// Point drift bound accumulated since the query \[m\].
    pub(crate) drift_m: f64,
    /// Set by a query.
    pub(crate) valid: bool,
    /// Per thread of `threads`, the boxes to test.
    pub(crate) boxes: Vec<BoxMask>,
    /// Largest distance of a cached thread's end from the body's centre
    /// of mass at the query \[m\].
    pub(crate) ends_m: f64,
    /// Query buffers: points near a box, and one bit per thread (set: an end is near).
    pub(crate) near_points: Vec<u32>,
    /// See `near_points`.
    pub(crate) marks: Vec<u64>,
}

/// Contact results of one evaluation and the broad phase's memory.
#[derive(Debug, Clone, Default)]
pub struct Scratch {
    /// Every active contact of the last evaluation.
    pub records: Vec<Record>,
    /// Net-on-target force, ECI axes \[N\].
    pub target_force_eci_n: Vec3,
    /// Net-on-target torque about its centre of mass, body axes \[N m\].
    pub target_torque_body_n_m: Vec3,
    /// Active contacts on the target.
    pub target_count: usize,
    /// Set when any evaluation saw a target contact; the host clears it.
    pub target_seen: bool,
    /// Test switch: find candidates by checking every point (O(N)) and
    /// self pairs over all node pairs (O(N^2)) instead of the tree.
    pub brute_force: bool,
    /// Broad phase over the contact points; built at the first evaluation.
    pub(crate) tree: Option<SphereTree>,
    /// Per shape body: points near it at the last query.
    pub(crate) cache: Vec<BodyCache>,
    /// Per shape body: threads near it at the last query (`contact.threads`).
    pub(crate) thread_cache: Vec<ThreadCache>,
    /// Candidates of the body being handled (kept to reuse the allocation).
    pub(crate) candidates: Vec<u32>,
    /// Per candidate, the boxes to test.
    pub(crate) candidate_boxes: Vec<BoxMask>,
    /// Self-contact pairs of the tree (likewise).
    pub(crate) pairs: Vec<(u32, u32)>,
}
