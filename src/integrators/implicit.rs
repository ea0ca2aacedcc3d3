//! Linearly implicit backward Euler (Baraff & Witkin, "Large steps in cloth
//! simulation", SIGGRAPH 1998, eq. 6-7) for stiff scenes; order 1.
//!
//! Translational particles (nodes and body centres of mass) with forces
//! f(x, v), stiffness K = df/dx and damping D = df/dv of the threads and of
//! the point-body contacts (normal law and friction, on the particle's
//! diagonal: [`crate::step::jacobian`]), so neither a stiff thread nor a tiny
//! friction threshold v_s bounds the step. One
//! step of h from (x0, v0), with f0 the full force at the start:
//!   (M - h D - h^2 K) dv = h (f0 + h K v0),  v1 = v0 + dv,  x1 = x0 + h v1.
//! M - h D - h^2 K is SPD (every segment block of -K and -D is PSD), solved
//! by envelope Cholesky in RCM order ([`super::sparse`]); the ordering is
//! computed once per topology and cached. Each call factors at its first
//! step; later steps solve by conjugate gradients preconditioned with the
//! last factor ([`super::pcg`]) while they converge within a few
//! iterations, and factor their own matrix when not (then pause the
//! gradients for a few steps): a slowly changing matrix (long tethers)
//! is factored once per call, a snapping net or sliding contacts about
//! every step. Restarting at each call keeps the result a function of the
//! state and the span, so a restored state replays.
//! A contact's force on its point is the linearised end-of-step one; its
//! body takes the same reaction (the explicit one from `f0` plus the
//! change, [`System::react_contacts`]), so momentum is conserved. A thread
//! slack at the start but snapping taut within the step (and not merely
//! creeping taut) gets one Newton pass: linearised at the step's predicted
//! end and the step solved again ([`System::relinearise_snapped`]), else
//! it would be force-free through the step and overshoot; a few such
//! threads are added to the step's factor by a low-rank update
//! ([`super::lowrank`]) instead of a second factorization. A thread slack
//! by a hair takes the taut blocks already in the first linearisation
//! ([`crate::step::jacobian`]), else a lightly loaded one snaps taut and
//! slack again every other step.
//! Rotation and the energy ledger advance explicitly: semi-implicit Euler,
//! omega1 = omega0 + h omega_dot(t0), the quaternion turned exactly by
//! omega1 over h ([`crate::math::quat_advance`]); ledger += h rate(x1, v1)
//! (dissipation at the end-of-step velocities, where backward Euler takes
//! the damping force; rates at the start over-count a thread snapping taut
//! within a large step), the work of the inputs and the environment by the
//! trapezoidal rule. One force evaluation per step plus one per call.
//! The step is the largest <= `step_s` that divides the span.

use super::common::{IntegrationError, Integrator, System, substeps};
use super::jacobian::Jacobian;
use super::lowrank::LowRank;
use super::pcg;
use super::sparse::BlockEnvelope;
use crate::math::{Mat3, Vec3, quat_advance, quat_from_xyzw, quat_to_xyzw};
use crate::model::Layout;
use crate::state::{SolverState, Work};
use std::sync::Mutex;

/// The linearly implicit scheme, with its matrix pattern cached.
pub struct Implicit {
    /// Largest step \[s\].
    pub step_s: f64,
    /// Matrix pattern and RCM ordering of the last topology seen.
    pattern: Mutex<Option<Pattern>>,
}

impl Implicit {
    /// The scheme at steps of at most `step_s` \[s\].
    pub fn new(step_s: f64) -> Self {
        Self {
            step_s,
            pattern: Mutex::new(None),
        }
    }
}

/// The factor storage for one topology.
struct Pattern {
    n_particles: usize,
    pairs: Vec<(u32, u32)>,
    matrix: BlockEnvelope,
    /// `matrix` holds the factor of an earlier step's A of this advance.
    factored: bool,
    /// Steps left that factor without trying the conjugate gradients, and
    /// the length of the last such pause (4 at a first failure, doubled
    /// at each one after it up to [`CG_MAX_PAUSE`]).
    pause: u32,
    backoff: u32,
}

impl Pattern {
    fn for_jacobian(jac: &Jacobian) -> Self {
        let edges: Vec<(usize, usize)> = jac
            .pairs
            .iter()
            .map(|&(a, b)| (a as usize, b as usize))
            .collect();
        Self {
            n_particles: jac.mass_kg.len(),
            pairs: jac.pairs.clone(),
            matrix: BlockEnvelope::new(jac.mass_kg.len(), &edges),
            factored: false,
            pause: 0,
            backoff: 0,
        }
    }

    /// Forget the factor and the pauses (at the start of a call).
    fn restart(&mut self) {
        self.factored = false;
        self.pause = 0;
        self.backoff = 0;
    }
    fn fits(&self, jac: &Jacobian) -> bool {
        self.n_particles == jac.mass_kg.len() && self.pairs == jac.pairs
    }

    /// Factor `op` into the envelope and solve A dv = `b`; Err(row) when A
    /// is not positive definite (the factor is then marked invalid).
    fn factor_and_solve(&mut self, op: &Operator, b: &[f64], dv: &mut [f64]) -> Result<(), usize> {
        self.factored = false;
        op.assemble(&mut self.matrix);
        self.matrix.factor()?;
        self.factored = true;
        dv.copy_from_slice(b);
        self.matrix.solve(dv);
        Ok(())
    }
}

/// When the conjugate gradients give up and the step factors its own
/// matrix: the tolerance (relative, in the preconditioner's norm of the
/// residual) is near a direct solve's own round-off for these condition
/// numbers; an iteration (a product and a pair of triangular solves) costs
/// about a sixth of a factorization on the IOD net.
const CG_STOP: pcg::Stop = pcg::Stop {
    tol: 1e-10,
    max_iter: 5,
    stall: 1e-2,
};
/// Newton passes for threads snapping taut within a step, at most.
const SNAP_PASSES: usize = 1;
/// Threads snapping taut in a step that its pass adds to the step's factor
/// by a low-rank update ([`super::lowrank`]), at most; more factor anew
/// (the update's forward solves then cost about a factorization).
const LOW_RANK_MAX_PAIRS: usize = 5;
/// Longest pause of the conjugate gradients after failures \[steps\].
const CG_MAX_PAUSE: u32 = 64;
/// Fraction of [`System::explicit_step`] the step may take (verlet's default safety).
const EXPLICIT_SAFETY: f64 = 0.9;

/// A = M - h D - h^2 K of one step as blocks: applied matrix-free by the
/// conjugate gradients, assembled into the envelope for a factorization.
#[derive(Default)]
struct Operator {
    mass_kg: Vec<f64>,
    /// h^2 K + h D of each tensed pair (the blocks enter with A's signs:
    /// + on both diagonals, - off them).
    pairs: Vec<(usize, usize, Mat3)>,
    /// h^2 K + h D of each contact, on its particle's diagonal.
    contacts: Vec<(usize, Mat3)>,
}

impl Operator {
    fn build(&mut self, jac: &Jacobian, h: f64) {
        self.mass_kg.clone_from(&jac.mass_kg);
        self.pairs.clear();
        for (e, &(pa, pb)) in jac.pairs.iter().enumerate() {
            let blk = h * h * jac.stiffness[e] + h * jac.damping[e];
            // slack pairs carry zero blocks: nothing to add
            if pa != pb && blk != Mat3::zeros() {
                self.pairs.push((pa as usize, pb as usize, blk));
            }
        }
        self.contacts.clear();
        for c in &jac.contacts {
            let blk = h * h * c.stiffness + h * c.damping;
            self.contacts.push((c.particle as usize, blk));
        }
    }

    fn assemble(&self, a: &mut BlockEnvelope) {
        a.clear();
        for (p, &m) in self.mass_kg.iter().enumerate() {
            a.add_diagonal(p, m);
        }
        for (pa, pb, blk) in &self.pairs {
            a.add_diagonal_block(*pa, blk);
            a.add_diagonal_block(*pb, blk);
            a.add_off_diagonal_block(*pa, *pb, &(-blk));
        }
        for (p, blk) in &self.contacts {
            a.add_diagonal_block(*p, blk);
        }
    }

    fn apply(&self, x: &[f64], out: &mut [f64]) {
        let at = |v: &[f64], p: usize| Vec3::new(v[3 * p], v[3 * p + 1], v[3 * p + 2]);
        for (p, &m) in self.mass_kg.iter().enumerate() {
            for k in 0..3 {
                out[3 * p + k] = m * x[3 * p + k];
            }
        }
        for (pa, pb, blk) in &self.pairs {
            let f = blk * (at(x, *pa) - at(x, *pb));
            for k in 0..3 {
                out[3 * pa + k] += f[k];
                out[3 * pb + k] -= f[k];
            }
        }
        for (p, blk) in &self.contacts {
            let f = blk * at(x, *p);
            for k in 0..3 {
                out[3 * p + k] += f[k];
            }
        }
    }
}

/// b = h (f0 + h K v0) into `b`.
fn rhs_vector(b: &mut [f64], jac: &Jacobian, lay: &Layout, y: &[f64], dy: &[f64], h: f64) {
    let vel = lay.vel();
    let v0 = |p: usize| {
        Vec3::new(
            y[vel.start + 3 * p],
            y[vel.start + 3 * p + 1],
            y[vel.start + 3 * p + 2],
        )
    };
    for p in 0..lay.n_particles() {
        let m = jac.mass_kg[p];
        for k in 0..3 {
            b[3 * p + k] = h * m * dy[vel.start + 3 * p + k];
        }
    }
    for (e, &(pa, pb)) in jac.pairs.iter().enumerate() {
        let (pa, pb) = (pa as usize, pb as usize);
        if pa == pb {
            continue;
        }
        // (K v0)_a = S (v_b - v_a), (K v0)_b = -that
        let kv = jac.stiffness[e] * (v0(pb) - v0(pa)) * (h * h);
        for k in 0..3 {
            b[3 * pa + k] += kv[k];
            b[3 * pb + k] -= kv[k];
        }
    }
    // contacts: -K v0 is -S v_rel on the particle alone
    for c in &jac.contacts {
        let p = c.particle as usize;
        let kv = c.stiffness * c.v_rel_m_s * (h * h);
        for k in 0..3 {
            b[3 * p + k] -= kv[k];
        }
    }
}

impl Integrator for Implicit {
    fn advance(
        &self,
        sys: &mut dyn System,
        t: &mut f64,
        y: &mut [f64],
        t_end: f64,
        _solver: &mut SolverState,
        work: &mut Work,
    ) -> Result<(), IntegrationError> {
        let lay = sys.layout();
        let t0 = *t;
        // node-node and body-body contact are explicit here: their bound caps the step
        let h_max = self.step_s.min(EXPLICIT_SAFETY * sys.explicit_step(t0, y));
        let steps = substeps(t_end - t0, h_max);
        let h = (t_end - t0) / steps as f64;
        let mut dy = vec![0.0; y.len()];
        let mut step = StepScratch::new(3 * lay.n_particles());
        let mut guard = self.pattern.lock().unwrap_or_else(|e| e.into_inner());
        // each call factors afresh at its first step: the result depends
        // on the state and the span alone, so a restored state replays
        if let Some(p) = guard.as_mut() {
            p.restart();
        }
        sys.rhs(t0, y, &mut dy);
        work.rhs_evals += 1;
        for s in 0..steps {
            let ts = t0 + s as f64 * h;
            if !sys.jacobian(ts, y, &mut step.jac) {
                return Err(IntegrationError {
                    t_s: ts,
                    message: "implicit: this system offers no Jacobian".into(),
                });
            }
            if !guard.as_ref().is_some_and(|p| p.fits(&step.jac)) {
                *guard = Some(Pattern::for_jacobian(&step.jac));
            }
            let pat = guard.as_mut().expect("pattern just set");
            let factored = step.solve(pat, &lay, y, &dy, h).map_err(|row| IntegrationError {
                t_s: ts,
                message: format!("implicit: system matrix not positive definite at row {row} (non-finite state or zero mass?)"),
            })?;
            work.factorizations += u64::from(factored);
            work.factorizations += step.correct_snaps(sys, pat, factored, h).map_err(|row| IntegrationError {
                t_s: ts,
                message: format!("implicit: system matrix not positive definite at row {row} after a thread snapped taut"),
            })?;
            step.remember_snaps(sys, h);
            advance_velocities(&lay, y, &dy, &step.dv, h);
            step.react_contacts(sys, y, h);
            advance_positions(&lay, y, h);
            for i in lay.drifted() {
                y[i] += h * dy[i];
            }
            // ledger with the rates at the end of the step, where backward
            // Euler evaluates the damping; they are also the next step's f0
            let t1 = if s + 1 == steps {
                t_end
            } else {
                t0 + (s + 1) as f64 * h
            };
            let work_rates_0 = work_rates(&lay, &dy);
            sys.rhs(t1, y, &mut dy);
            work.rhs_evals += 1;
            for i in lay.ledger() {
                y[i] += h * dy[i];
            }
            // the work of the inputs and the environment by the trapezoidal
            // rule: its rate holds the reference orbit's velocity, which
            // turns by h a_ref over a step (the end point alone was off by
            // h/2 F . dv_ref: 100 J in the IOD tow at 3 ms steps)
            for (i, w0) in work_rates_0.into_iter().flatten() {
                y[i] += 0.5 * h * (w0 - dy[i]);
            }
            work.steps += 1;
            *t = t1;
        }
        *t = t_end;
        Ok(())
    }
}

/// The buffers of one step's linear solve, kept across the steps of a call.
struct StepScratch {
    jac: Jacobian,
    op: Operator,
    b: Vec<f64>,
    dv: Vec<f64>,
    cg: pcg::Scratch,
    impulses: Vec<(u32, Vec3)>,
    /// Threads linearised at the predicted end of the step.
    snapped: Vec<bool>,
    b_snap: Vec<f64>,
    /// The snapped threads' blocks (particles, h^2 K + h D) and their solve.
    snap_pairs: Vec<(usize, usize, Mat3)>,
    low_rank: LowRank,
}

impl StepScratch {
    fn new(n: usize) -> Self {
        Self {
            jac: Jacobian::default(),
            op: Operator::default(),
            b: vec![0.0; n],
            dv: vec![0.0; n],
            cg: pcg::Scratch::default(),
            impulses: Vec::new(),
            snapped: Vec::new(),
            b_snap: Vec::new(),
            snap_pairs: Vec::new(),
            low_rank: LowRank::default(),
        }
    }

    /// dv from A dv = b: conjugate gradients preconditioned by the factor
    /// of an earlier step while they converge fast, else a factorization
    /// of this step's A. Ok(true) when it factored; Err(row) when A is not
    /// positive definite.
    fn solve(
        &mut self,
        pat: &mut Pattern,
        lay: &Layout,
        y: &[f64],
        dy: &[f64],
        h: f64,
    ) -> Result<bool, usize> {
        self.op.build(&self.jac, h);
        rhs_vector(&mut self.b, &self.jac, lay, y, dy, h);
        let op = &self.op;
        if pat.factored && pat.pause == 0 {
            let matrix = &mut pat.matrix;
            let it = pcg::solve(
                |x, out| op.apply(x, out),
                |v| matrix.solve(v),
                &self.b,
                &mut self.dv,
                CG_STOP,
                &mut self.cg,
            );
            if it.is_some() {
                pat.backoff = 0;
                return Ok(false);
            }
            // the matrix moves fast (snapping threads, sliding contacts):
            // factor for a while before trying again
            pat.backoff = (2 * pat.backoff).clamp(4, CG_MAX_PAUSE);
            pat.pause = pat.backoff;
        }
        pat.pause = pat.pause.saturating_sub(1);
        pat.factor_and_solve(op, &self.b, &mut self.dv)?;
        Ok(true)
    }

    /// Newton passes for the threads that snap taut within the step: a
    /// thread slack at the step's start but taut at its predicted end is
    /// linearised there and the step solved again, up to
    /// [`SNAP_PASSES`] times (a linearisation at the start alone leaves it
    /// force-free for the whole step, and it overshoots into a tension
    /// spike). When the step `factored` its own matrix, in which those
    /// threads had zero blocks, a few are added to that factor by a
    /// low-rank update; else the matrix is factored anew. Returns the
    /// factorizations.
    fn correct_snaps(
        &mut self,
        sys: &mut dyn System,
        pat: &mut Pattern,
        mut factored: bool,
        h: f64,
    ) -> Result<u64, usize> {
        self.snapped.clear();
        let mut factorizations = 0;
        for _ in 0..SNAP_PASSES {
            self.b_snap.clone_from(&self.b);
            let jac = &mut self.jac;
            if sys.relinearise_snapped(&self.dv, h, jac, &mut self.b_snap, &mut self.snapped) == 0 {
                break;
            }
            if factored && self.solve_snap_update(pat, h) {
                continue;
            }
            self.op.build(&self.jac, h);
            pat.factor_and_solve(&self.op, &self.b_snap, &mut self.dv)?;
            factorizations += 1;
            // the factor now holds the snapped blocks: no update on top
            factored = false;
        }
        Ok(factorizations)
    }

    /// Mark this step's snapped threads that its solution leaves at the
    /// edge of taut, for the Jacobians of the call's later steps
    /// ([`Jacobian::snapped_to_edge`]).
    fn remember_snaps(&mut self, sys: &dyn System, h: f64) {
        if self.snapped.contains(&true) {
            sys.mark_snapped_to_edge(&self.dv, h, &self.snapped, &mut self.jac.snapped_to_edge);
        }
    }

    /// dv from the step's factor updated by the blocks of the snapped
    /// threads; false when they are too many (or the update is singular).
    fn solve_snap_update(&mut self, pat: &Pattern, h: f64) -> bool {
        self.snap_pairs.clear();
        for (s, _) in self.snapped.iter().enumerate().filter(|(_, f)| **f) {
            let (pa, pb) = self.jac.pairs[s];
            let blk = h * h * self.jac.stiffness[s] + h * self.jac.damping[s];
            self.snap_pairs.push((pa as usize, pb as usize, blk));
        }
        if self.snap_pairs.len() > LOW_RANK_MAX_PAIRS {
            return false;
        }
        self.dv.copy_from_slice(&self.b_snap);
        self.low_rank
            .solve(&pat.matrix, &self.snap_pairs, &mut self.dv)
    }

    /// The bodies' reactions to what the solve added to the contact forces
    /// on their points: the linearised change over the step,
    /// -(h^2 S v_rel + (h^2 S + h D) dv) per block, against the explicit
    /// reaction already in `dy`; momentum is then conserved.
    fn react_contacts(&mut self, sys: &mut dyn System, y: &mut [f64], h: f64) {
        self.impulses.clear();
        for (c, (p, blk)) in self.jac.contacts.iter().zip(&self.op.contacts) {
            let dv = Vec3::new(self.dv[3 * p], self.dv[3 * p + 1], self.dv[3 * p + 2]);
            let dj = -(c.stiffness * c.v_rel_m_s * (h * h) + blk * dv);
            match self.impulses.last_mut() {
                Some((r, sum)) if *r == c.record => *sum += dj,
                _ => self.impulses.push((c.record, dj)),
            }
        }
        if !self.impulses.is_empty() {
            sys.react_contacts(y, &self.impulses);
        }
    }
}

/// The external and environment work rates in `dy`, with their indices.
fn work_rates(lay: &Layout, dy: &[f64]) -> [Option<(usize, f64)>; 2] {
    [Some(lay.external_work()), lay.environment_work()].map(|e| e.map(|i| (i, dy[i])))
}

/// Velocities from the solved `dv` (v1 = v0 + dv) and body rates by
/// semi-implicit Euler (omega1 = omega0 + h omega_dot from `dy` at the
/// step's start).
fn advance_velocities(lay: &Layout, y: &mut [f64], dy: &[f64], dv: &[f64], h: f64) {
    let vel = lay.vel();
    for i in 0..3 * lay.n_particles() {
        y[vel.start + i] += dv[i];
    }
    for i in lay.omega() {
        y[i] += h * dy[i];
    }
}

/// Positions x1 = x0 + h v1 and each quaternion turned exactly by omega1.
fn advance_positions(lay: &Layout, y: &mut [f64], h: f64) {
    let vel = lay.vel();
    for i in 0..3 * lay.n_particles() {
        y[i] += h * y[vel.start + i];
    }
    for b in 0..lay.n_bodies {
        let o = lay.body_q(b);
        let w = lay.body_w(b);
        let q = quat_from_xyzw([y[o], y[o + 1], y[o + 2], y[o + 3]]);
        let q = quat_advance(&q, Vec3::new(y[w], y[w + 1], y[w + 2]), h);
        y[o..o + 4].copy_from_slice(&quat_to_xyzw(&q));
    }
}
