//! One right-hand-side evaluation, as ordered stages:
//!
//! 1. kinematics: point positions and velocities (free nodes from `y`,
//!    attachments from their body's pose);
//! 2. tension of every segment (always: threads are the model);
//! 3. the scene's stages, in order ([`Stage`]): gravity, J2, gravity
//!    gradient, chaser inputs, contact; absent stages are not visited;
//! 4. attachment forces moved onto their bodies as force and torque;
//! 5. derivatives: Newton for nodes and bodies, Euler and the quaternion
//!    kinematics for bodies, and the ledger rates.

use crate::forces::external::{Inputs, chaser_wrench};
use crate::forces::{gravity, gravity_gradient, tension};
use crate::math::{Mat3, Vec3, body_point, quat_dot_xyzw, vec3_at};
use crate::model::{Model, Stage};
use crate::orbit::{Reference, ReferenceCache};
use std::time::Instant;

/// Opt-in split of the run time by stage, for benchmarks
/// (`Simulation::set_stage_profile`). Seconds of the monotonic clock
/// (cheap, vDSO), accumulated since enabled. Off (`Workspace::profile` is
/// `None`) it costs one branch per stage per evaluation, never per node.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct StageProfile {
    /// Right-hand-side evaluations timed.
    pub rhs_calls: u64,
    /// Stage 1, point kinematics [s].
    pub kinematics_s: f64,
    /// Stage 2, thread tensions [s].
    pub tension_s: f64,
    /// Stage 3 without contact: gravity, J2, gradient, chaser inputs [s].
    pub other_stages_s: f64,
    /// Contact broad phase: drift bound, tree queries, refits [s].
    pub broad_s: f64,
    /// Contact narrow phase, normal law and friction, self contact [s].
    pub narrow_s: f64,
    /// Stages 4-5: attachments onto bodies, derivatives [s].
    pub derivatives_s: f64,
    /// Stability bound of verlet, once per macro step [s].
    pub stable_step_s: f64,
    /// Locally implicit friction kicks and body-rate kicks [s].
    pub kicks_s: f64,
    /// Everything inside `Simulation::advance_to` [s].
    pub advance_s: f64,
    /// Broad-phase tree queries (a shape body re-queries when its candidate cache expires).
    pub broad_queries: u64,
    /// Queries answered by the fat root alone (O(1)).
    pub broad_root_misses: u64,
    /// Tree refits (O(N) each).
    pub broad_refits: u64,
    /// Candidate points handed to the narrow phase.
    pub narrow_points: u64,
}

impl StageProfile {
    /// Sum of the timed stages, without `advance_s` [s].
    pub fn total_s(&self) -> f64 {
        self.kinematics_s
            + self.tension_s
            + self.other_stages_s
            + self.broad_s
            + self.narrow_s
            + self.derivatives_s
            + self.stable_step_s
            + self.kicks_s
    }
}

/// A stopwatch that reads the clock only when profiling.
pub struct Lap(Option<Instant>);

impl Lap {
    #[inline]
    pub fn start(on: bool) -> Self {
        Lap(on.then(Instant::now))
    }
    /// Seconds since the start or the previous lap (0 when off).
    #[inline]
    pub fn lap(&mut self) -> f64 {
        match &mut self.0 {
            Some(t) => {
                let now = Instant::now();
                let d = now.duration_since(*t).as_secs_f64();
                *t = now;
                d
            }
            None => 0.0,
        }
    }
}

/// Scratch buffers of one evaluation; fully overwritten every call.
#[derive(Debug, Clone, Default)]
pub struct Workspace {
    /// Point positions, offsets from the reference, ECI axes [m].
    pub r: Vec<Vec3>,
    /// Point velocities [m/s].
    pub v: Vec<Vec3>,
    /// Force on each point [N].
    pub f: Vec<Vec3>,
    /// Tension of each segment [N].
    pub tension: Vec<f64>,
    /// Force on each body, ECI axes [N].
    pub body_f: Vec<Vec3>,
    /// Torque on each body, body axes [N m].
    pub body_tau: Vec<Vec3>,
    /// Rotation ECI -> body of each body.
    pub body_c: Vec<Mat3>,
    /// Reference orbit state at the evaluation time [m, m/s].
    pub ref_r: Vec3,
    pub ref_v: Vec3,
    /// The reference orbit's constants and last state.
    pub ref_cache: ReferenceCache,
    /// Power dissipated by threads [W] and done by host inputs [W].
    pub p_dissipated: f64,
    pub p_external: f64,
    /// Contact records and net-on-target sums of the last evaluation.
    pub contact: crate::contact::stage::Scratch,
    /// Upper bound on how far any point moved [m] since the contact stage
    /// last read it: the largest point displacement of each
    /// [`Dynamics::kinematics`] call, summed (only with contact). It feeds
    /// the lazy broad phase ([`crate::contact::broad::SphereTree::inflate`]);
    /// exact per call, so valid for every integrator's stage pattern.
    pub drift_m: f64,
    /// Length of the macro step being integrated [s], set by the host before
    /// the integrator's stability bound (0: unknown, every contact pair counts).
    pub horizon_s: f64,
    /// Stage timing, `None` unless a benchmark asked for it.
    pub profile: Option<StageProfile>,
    /// Per-point sums of the stability bound, kept so the closing ramp
    /// (a bound every 1e-4 s) does not allocate them each time.
    pub bound: BoundScratch,
}

/// Scratch of [`Dynamics::stable_step`], one entry per point.
#[derive(Debug, Clone, Default)]
pub struct BoundScratch {
    /// Sum of segment stiffness [N/m] and damping [N s/m].
    pub ksum: Vec<f64>,
    pub csum: Vec<f64>,
    /// Effective mass [kg] (attachments: the body's along the segment).
    pub meff: Vec<f64>,
    /// Sum of segment tensions [N].
    pub tsum: Vec<f64>,
    /// Contact depth [m] and candidates of the contact estimate.
    pub depth: Vec<f64>,
    pub cand: Vec<u32>,
}

impl BoundScratch {
    fn reset(&mut self, np: usize) {
        for (v, x) in [
            (&mut self.ksum, 0.0),
            (&mut self.csum, 0.0),
            (&mut self.meff, f64::INFINITY),
            (&mut self.tsum, 0.0),
            (&mut self.depth, 0.0),
        ] {
            v.clear();
            v.resize(np, x);
        }
    }
}

impl Workspace {
    pub fn for_model(m: &Model) -> Self {
        let np = m.n_points();
        let nb = m.bodies.len();
        Self {
            r: vec![Vec3::zeros(); np],
            v: vec![Vec3::zeros(); np],
            f: vec![Vec3::zeros(); np],
            tension: vec![0.0; m.segments.len()],
            body_f: vec![Vec3::zeros(); nb],
            body_tau: vec![Vec3::zeros(); nb],
            body_c: vec![Mat3::identity(); nb],
            ..Default::default()
        }
    }
}

/// The model in motion: what an integrator calls.
pub struct Dynamics<'a> {
    pub model: &'a Model,
    pub inputs: &'a Inputs,
    pub reference: &'a Reference,
    pub ws: &'a mut Workspace,
    /// Right-hand-side evaluations so far.
    pub evals: u64,
}

#[inline]
fn put3(y: &mut [f64], o: usize, v: Vec3) {
    y[o] = v.x;
    y[o + 1] = v.y;
    y[o + 2] = v.z;
}

/// Largest |new_k - old_k|^2 over the points, `new` flat `[x, y, z, ...]`.
/// Four running maxima, not one: a single chain of `max` is latency bound.
/// Max is exact, so the order does not change the result.
fn max_sq_displacement(old: &[Vec3], new: &[f64]) -> f64 {
    let mut m = [0.0f64; 4];
    let mut olds = old.chunks_exact(4);
    let mut news = new.chunks_exact(12);
    for (o, p) in (&mut olds).zip(&mut news) {
        for l in 0..4 {
            let d = (Vec3::new(p[3 * l], p[3 * l + 1], p[3 * l + 2]) - o[l]).norm_squared();
            m[l] = m[l].max(d);
        }
    }
    for (o, p) in olds
        .remainder()
        .iter()
        .zip(news.remainder().chunks_exact(3))
    {
        m[0] = m[0].max((Vec3::new(p[0], p[1], p[2]) - o).norm_squared());
    }
    m[0].max(m[1]).max(m[2].max(m[3]))
}

/// Rotation matrix ECI -> body from the scalar-last quaternion at `y[o..o+4]`
/// (normalised on the fly: RK stages are not unit).
#[inline]
pub fn rotation_from(y: &[f64], o: usize) -> Mat3 {
    let q = nalgebra::Quaternion::new(y[o + 3], y[o], y[o + 1], y[o + 2]);
    nalgebra::UnitQuaternion::from_quaternion(q)
        .to_rotation_matrix()
        .into_inner()
}

impl Dynamics<'_> {
    /// Stage 1: point kinematics and body rotations from `y`.
    pub fn kinematics(&mut self, y: &[f64]) {
        let m = self.model;
        let lay = &m.layout;
        let n = m.n_nodes();
        let ws = &mut *self.ws;
        let (r, v) = (
            &y[lay.node_r(0)..lay.node_r(n)],
            &y[lay.node_v(0)..lay.node_v(n)],
        );
        // contact only: largest squared displacement since the previous
        // call, before the copy overwrites the old positions
        let track = m.contact.is_some();
        let mut d2 = if track {
            max_sq_displacement(&ws.r[..n], r)
        } else {
            0.0
        };
        let pairs = ws.r[..n]
            .iter_mut()
            .zip(r.chunks_exact(3))
            .zip(ws.v[..n].iter_mut().zip(v.chunks_exact(3)));
        for ((dst, src), (dv, sv)) in pairs {
            *dst = Vec3::new(src[0], src[1], src[2]);
            *dv = Vec3::new(sv[0], sv[1], sv[2]);
        }
        for b in 0..m.bodies.len() {
            ws.body_c[b] = rotation_from(y, lay.body_q(b));
        }
        for (a, att) in m.attachments.iter().enumerate() {
            let b = att.body;
            let (new, v_att) = body_point(
                vec3_at(y, lay.body_r(b)),
                vec3_at(y, lay.body_v(b)),
                &ws.body_c[b].transpose(),
                vec3_at(y, lay.body_w(b)),
                &att.p_body_m,
            );
            if track {
                d2 = d2.max((new - ws.r[n + a]).norm_squared());
            }
            ws.r[n + a] = new;
            ws.v[n + a] = v_att;
        }
        if track {
            // relative margin: the rounding of the difference and the sqrt
            ws.drift_m += d2.sqrt() * (1.0 + 1e-9);
        }
    }

    /// Evaluate `dy = f(t, y)`.
    pub fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
        self.evals += 1;
        let m = self.model;
        let lay = m.layout;
        let n = m.n_nodes();
        let nb = m.bodies.len();
        let mut lap = Lap::start(self.ws.profile.is_some());
        (self.ws.ref_r, self.ws.ref_v) = self.ws.ref_cache.state_at(self.reference, t);
        self.kinematics(y);
        let t_kin = lap.lap();

        let ws = &mut *self.ws;
        ws.f.iter_mut().for_each(|f| *f = Vec3::zeros());
        ws.body_f.iter_mut().for_each(|f| *f = Vec3::zeros());
        ws.body_tau.iter_mut().for_each(|f| *f = Vec3::zeros());
        ws.p_external = 0.0;

        // stage 2: threads
        ws.p_dissipated = tension::apply(&m.segments, &ws.r, &ws.v, &mut ws.f, &mut ws.tension);
        let t_ten = lap.lap();
        let mut t_other = 0.0;

        // stage 3: the scene's effects
        let mu = self.reference.mu_m3_s2;
        for stage in &m.stages {
            match stage {
                Stage::Gravity => {
                    let field = gravity::PointMassField::new(&ws.ref_r, mu);
                    field.add_forces(&ws.r[..n], &m.nodes.mass_kg, &mut ws.f[..n]);
                    for b in 0..nb {
                        let d = vec3_at(y, lay.body_r(b));
                        ws.body_f[b] += m.bodies[b].mass_kg * field.difference(&d);
                    }
                }
                Stage::J2 => {
                    for i in 0..n {
                        ws.f[i] += m.nodes.mass_kg[i] * gravity::j2(&(ws.ref_r + ws.r[i]), mu);
                    }
                    for b in 0..nb {
                        let r = ws.ref_r + vec3_at(y, lay.body_r(b));
                        ws.body_f[b] += m.bodies[b].mass_kg * gravity::j2(&r, mu);
                    }
                }
                Stage::GravityGradient => {
                    for b in 0..nb {
                        let r = ws.ref_r + vec3_at(y, lay.body_r(b));
                        ws.body_tau[b] += gravity_gradient::torque_body(
                            &r,
                            &ws.body_c[b],
                            &m.bodies[b].inertia_body,
                            mu,
                        );
                    }
                }
                Stage::ChaserInputs => {
                    if let Some(c) = m.roles.chaser {
                        let (f, tau) = chaser_wrench(
                            self.inputs,
                            &m.bodies[c].thrust_axis_body,
                            &ws.body_c[c],
                        );
                        ws.body_f[c] += f;
                        ws.body_tau[c] += tau;
                        let v_abs = ws.ref_v + vec3_at(y, lay.body_v(c));
                        ws.p_external += f.dot(&v_abs) + tau.dot(&vec3_at(y, lay.body_w(c)));
                    }
                }
                Stage::Contact => {
                    if let Some(cm) = &m.contact {
                        t_other += lap.lap();
                        // the stage splits its own time into broad and narrow
                        crate::contact::stage::apply(m, cm, y, ws);
                        lap.lap();
                    }
                }
            }
        }

        t_other += lap.lap();
        // stage 4: attachments push their bodies
        for (a, att) in m.attachments.iter().enumerate() {
            let f = ws.f[n + a];
            let b = att.body;
            ws.body_f[b] += f;
            ws.body_tau[b] += att.p_body_m.cross(&(ws.body_c[b] * f));
        }

        // stage 5: derivatives
        for (d, v) in dy[lay.node_r(0)..lay.node_r(n)]
            .chunks_exact_mut(3)
            .zip(&ws.v[..n])
        {
            d.copy_from_slice(v.as_slice());
        }
        let acc = dy[lay.node_v(0)..lay.node_v(n)].chunks_exact_mut(3);
        for ((d, f), im) in acc.zip(&ws.f[..n]).zip(&m.nodes.inv_mass) {
            d[0] = f.x * im;
            d[1] = f.y * im;
            d[2] = f.z * im;
        }
        for (b, body) in m.bodies.iter().enumerate() {
            let w = vec3_at(y, lay.body_w(b));
            put3(dy, lay.body_r(b), vec3_at(y, lay.body_v(b)));
            put3(dy, lay.body_v(b), ws.body_f[b] / body.mass_kg);
            let o = lay.body_q(b);
            let qd = quat_dot_xyzw([y[o], y[o + 1], y[o + 2], y[o + 3]], w);
            dy[o..o + 4].copy_from_slice(&qd);
            let iw = body.inertia_body * w;
            put3(
                dy,
                lay.body_w(b),
                body.inv_inertia_body * (ws.body_tau[b] - w.cross(&iw)),
            );
        }
        dy[lay.dissipated()] = ws.p_dissipated;
        dy[lay.external_work()] = ws.p_external;
        if let Some(p) = &mut ws.profile {
            p.rhs_calls += 1;
            p.kinematics_s += t_kin;
            p.tension_s += t_ten;
            p.other_stages_s += t_other;
            p.derivatives_s += lap.lap();
        }
    }

    /// Largest stable leapfrog step [s] for the current configuration:
    /// Gershgorin bound on M^-1 K, omega_max^2 <= max_p (2 sum_s k_s) / m_p,
    /// with the damping correction h < 2 (sqrt(1 + z^2) - z) / omega_max.
    /// An attached point uses the body's effective mass along the segment.
    pub fn stable_step(&mut self, y: &[f64]) -> f64 {
        let mut lap = Lap::start(self.ws.profile.is_some());
        let h = self.stable_step_untimed(y);
        if let Some(p) = &mut self.ws.profile {
            p.stable_step_s += lap.lap();
        }
        h
    }

    fn stable_step_untimed(&mut self, y: &[f64]) -> f64 {
        let m = self.model;
        self.kinematics(y);
        let np = m.n_points();
        let n = m.n_nodes();
        // per point: sum of k, sum of c
        let mut bs = std::mem::take(&mut self.ws.bound);
        bs.reset(np);
        let BoundScratch {
            ksum,
            csum,
            meff,
            tsum,
            depth,
            cand,
        } = &mut bs;
        let seg = &m.segments;
        for s in 0..seg.len() {
            let (i, j) = (seg.i[s] as usize, seg.j[s] as usize);
            // geometric stiffness T/l is added for taut segments
            let ws = &*self.ws;
            let (t, _, _) = tension::kelvin_voigt(
                ws.r[j] - ws.r[i],
                ws.v[j] - ws.v[i],
                seg.l0_m[s],
                seg.k_n_m[s],
                seg.c_n_s_m[s],
            );
            let k = seg.k_n_m[s] + t / seg.l0_m[s];
            for (p, q) in [(i, j), (j, i)] {
                ksum[p] += k;
                tsum[p] += t;
                csum[p] += seg.c_n_s_m[s];
                if p >= n {
                    let att = &m.attachments[p - n];
                    let body = &m.bodies[att.body];
                    let u = (self.ws.r[q] - self.ws.r[p])
                        .try_normalize(1e-300)
                        .unwrap_or(Vec3::x());
                    let ub = self.ws.body_c[att.body] * u;
                    let arm = att.p_body_m.cross(&ub);
                    let inv = 1.0 / body.mass_kg + arm.dot(&(body.inv_inertia_body * arm));
                    meff[p] = meff[p].min(1.0 / inv);
                }
            }
        }
        // contact normal stiffness, estimated ahead (friction is implicit in verlet)
        if let Some(cm) = &m.contact {
            let mass = |p: usize| {
                if p < n {
                    m.nodes.mass_kg[p]
                } else {
                    meff[p].min(m.bodies[m.attachments[p - n].body].mass_kg)
                }
            };
            crate::contact::stage::stiffness_estimate(
                m, cm, y, &*self.ws, tsum, &mass, ksum, csum, depth, cand,
            );
            for (me, att) in meff[n..].iter_mut().zip(&m.attachments) {
                *me = me.min(m.bodies[att.body].mass_kg);
            }
        }
        let mut h = f64::INFINITY;
        for p in 0..np {
            if ksum[p] == 0.0 {
                continue;
            }
            let mass = if p < n { m.nodes.mass_kg[p] } else { meff[p] };
            let w2 = 2.0 * ksum[p] / mass;
            let w = w2.sqrt();
            let zeta = csum[p] / (mass * w); // 2 * c_total / (2 m w)
            h = h.min(2.0 * ((1.0 + zeta * zeta).sqrt() - zeta) / w);
        }
        self.ws.bound = bs;
        h
    }
}
