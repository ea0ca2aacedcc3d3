//! Closing threads: a ring along the net mouth, reeled by winches in the
//! bullets (paper sections 2.3 and 4.2, SPEC sections 2 and 6).
//!
//! Topology. The ring runs through the net's perimeter knots, parallel to
//! the perimeter threads, and through every bullet's knot. It is cut into
//! *spans*: span k runs from bullet k's knot, along the perimeter in the
//! generator's order (row 0 by increasing column, then the last column, the
//! last row backwards, the first column backwards), to the next bullet's
//! knot met on the way. Bullet k's winch reels span k, so input
//! `winch[k+1].reeled` acts on span k (4 bullets: 4 spans, 4 winches).
//!
//! Reeling (equal sharing, SPEC section 2). A span of m perimeter gaps and
//! stored length L0 = m mesh, reeled by s, clamped to [0, L0 - l_min] (a
//! warning when clamped), keeps L = L0 - s of thread paid out, cut into
//! segments (one per gap while L / m >= l_min, see merging) with
//!   l0 = G L / m for a segment over G gaps,   k = E A / l0,
//!   c = 2 xi sqrt(rho E) A (or the given coefficient: neither depends on l0),
//!   m_seg = rho A l0 lumped half to each end,
//! and the reeled mass rho A s sits on the winch's bullet. The span's mass
//! rho A L0 is therefore constant.
//!
//! Merging instead of infinitely stiff segments. Every gap carries the
//! equal share l_g = L / m of the paid-out thread. While l_g >= l_min the
//! ring passes through every perimeter knot of the span. Below, it skips
//! knots in nested levels: at level l (the fewest doublings with
//! 2^l l_g >= l_min) it passes through the knots of index 2^l j that keep
//! at least l_min to the span's end, and through both ends
//! ([`ClosingRing::ring_knots`]). A segment over G gaps keeps their shares,
//! l0 = G l_g >= l_min. The skipped knots stay net knots with their own
//! thread and knot mass, so no node becomes massless and the state layout
//! is fixed. Two choices make a merge harmless while reeling in:
//! - the shares are kept, and the chord over G gaps is never longer than
//!   the G gaps it replaces: at fixed knots a merge only releases knots and
//!   never raises a tension (a straight, uniformly strained span stores the
//!   same elastic energy before and after);
//! - the levels are nested, so the knot set only shrinks as s grows: the
//!   ring never threads a knot it skipped before. (Equal re-cutting into
//!   n = L / l_min pieces did: a knot hanging 0.2 m off the ring's line got
//!   a 0.15 m segment and yanked the net off the target with ~3.6 kJ.)
//!
//! Paying out again un-merges (the rule is a pure function of s); a knot
//! threaded again may then start taut. Each segment is at least l_min long,
//! k <= E A / l_min and the explicit step stays bounded. The unused segment
//! slots keep their own gap with k = c = 0 (they carry no force).
//!
//! Contact resolution. The net touches the target at its knots only, so a
//! merged ring, which passes through fewer knots, is a coarser fence: the
//! `iod` preset sets l_min below the gap share at its closing length, so
//! the closed ring keeps every perimeter knot (with l_min at half the mesh
//! the ring thinned to the 4 bullets' knots and the cube slipped through).
//!
//! Mass moves with momentum. When the lumped masses change, every particle
//! (node or bullet body) that loses dm keeps its velocity and the lost mass
//! carries dm v into a pool; the particles that gain mass take from the pool
//! at its mean velocity, v' = (m v + dm v_pool) / (m + dm). Total mass and
//! linear momentum are conserved up to round-off; this perfectly inelastic
//! exchange never creates kinetic energy.
//!
//! Energy ledger. A winch command changes the elastic energy at fixed
//! positions (the winch motor's work) and the potential energy of the moved
//! mass: both go to the external work; the kinetic energy lost in the
//! exchange goes to the dissipated energy, so the balance closes.
//!
//! Ramp (first-order hold). A winch does not jump to a new command: over
//! the communication step that follows it reels at constant speed and
//! reaches the command at the step's end. `Simulation::advance_to` cuts the
//! step into [`ramp_chunks`] equal chunks and calls [`reel_to`] before each,
//! so the ring's strain moves by at most [`RAMP_STRAIN_STEP`] at a time, or
//! the chunk is a few net substeps ([`RAMP_CHUNK_S`]) long. A length jump
//! of a ring of E A ~ 20 kN would otherwise be a tension step
//! of E A ds / L (200 N for 1 cm on 1 m) that yanks the net off the target;
//! with the ramp a host may command every 50 ms or every second alike.
//!
//! Warnings. A clamped command is reported once (when the command changes):
//! [`targets`] returns the sentences, `Simulation::set_inputs` queues them,
//! `Simulation::take_warnings` drains them and the FMU adapter logs each as
//! an fmi2Warning. Commands on winches the scene does not have are ignored
//! here (the FMU adapter warns once per winch).
//!
//! Run-time values. The compiled [`Model`] keeps the nominal ring here
//! ([`ClosingRing`]); the reeled lengths live in [`State::closing_reeled_m`]
//! and [`configure`] rewrites the ring's segments and the touched masses of
//! the simulation's own model copy from them, so every reader of the model
//! (the step, the stability bound, the Jacobian, diagnostics) sees the
//! current ring.

use crate::diagnostics;
use crate::math::Vec3;
use crate::model::Model;
use crate::state::State;
use std::ops::Range;

/// One span of the ring, reeled by one bullet's winch.
#[derive(Debug, Clone, PartialEq)]
pub struct Span {
    /// Body index of the bullet holding this span's winch (at `points[0]`).
    pub winch_body: usize,
    /// Bullet number in scene order (0-based): input `winch[bullet + 1]`.
    pub bullet: usize,
    /// Model points along the mouth, from the winch's knot to the next
    /// bullet's knot (m + 1 points for m perimeter gaps).
    pub points: Vec<u32>,
    /// This span's slots in `model.segments` (m of them).
    pub segments: Range<usize>,
    /// Stored (nominal) length L0 [m].
    pub length_m: f64,
}

/// The closing ring's nominal description.
#[derive(Debug, Clone, PartialEq)]
pub struct ClosingRing {
    pub spans: Vec<Span>,
    /// Axial rigidity E A [N].
    pub ea_n: f64,
    /// Linear density rho A [kg/m].
    pub rho_a_kg_m: f64,
    /// Damping coefficient of every active segment [N s/m] (independent of l0).
    pub c_n_s_m: f64,
    /// Shortest segment l_min [m].
    pub min_segment_m: f64,
    /// Particles (layout numbering: nodes, then bodies) whose mass the ring touches.
    pub particles: Vec<usize>,
    /// Their mass without any ring thread [kg], aligned with `particles`.
    pub base_mass_kg: Vec<f64>,
}

impl ClosingRing {
    /// Number of segment gaps m of span `k`.
    pub fn gaps(&self, k: usize) -> usize {
        self.spans[k].points.len() - 1
    }

    /// Longest length span `k` can reel in [m]: one segment of l_min stays out.
    pub fn max_reel_m(&self, k: usize) -> f64 {
        (self.spans[k].length_m - self.min_segment_m).max(0.0)
    }

    /// Command `s` [m] clamped to [0, max_reel]; `true` when it was clamped.
    pub fn clamp(&self, k: usize, s: f64) -> (f64, bool) {
        let hi = self.max_reel_m(k);
        if s < 0.0 {
            (0.0, true)
        } else if s > hi {
            (hi, true)
        } else {
            (s, false)
        }
    }

    /// Gap share l_g = L / m of span `k` reeled by `s` (clamped) [m].
    pub fn gap_share_m(&self, k: usize, s: f64) -> f64 {
        (self.spans[k].length_m - s) / self.gaps(k) as f64
    }

    /// Knots the ring passes through on span `k` reeled by `s` (clamped), as
    /// indices 0..=m into `points`: at merge level l (the fewest doublings
    /// with 2^l l_g >= l_min) the multiples of 2^l whose remaining gaps to
    /// the span's end still hold l_min, plus both ends. The set only shrinks
    /// as s grows (nested levels), so reeling in never threads a knot again.
    pub fn ring_knots(&self, k: usize, s: f64) -> Vec<usize> {
        let m = self.gaps(k);
        let share = self.gap_share_m(k, s);
        // the tolerance keeps every knot at s = 0 when L0 / m = l_min exactly
        let need = self.min_segment_m * (1.0 - 1e-12);
        let mut step = 1;
        while (step as f64) * share < need && step < m {
            step *= 2;
        }
        let mut knots = vec![0];
        knots.extend(
            (step..m)
                .step_by(step)
                .filter(|&j| (m - j) as f64 * share >= need),
        );
        knots.push(m);
        knots
    }

    /// Active segments n of span `k` reeled by `s` (clamped) [m].
    pub fn active_segments(&self, k: usize, s: f64) -> usize {
        self.ring_knots(k, s).len() - 1
    }
}

/// Layout particle of model point `p`: a node is itself, an attachment its body.
fn particle(model: &Model, p: usize) -> usize {
    let n = model.n_nodes();
    if p < n {
        p
    } else {
        n + model.attachments[p - n].body
    }
}

/// Write the ring's segments and the masses it touches for the reeled
/// lengths `reeled_m` (one per span, already clamped). Touches nothing else;
/// a model without a ring is left as is.
pub fn configure(model: &mut Model, reeled_m: &[f64]) {
    let Some(ring) = model.closing.take() else {
        return;
    };
    let n = model.n_nodes();
    let mut lumped = vec![0.0; n + model.bodies.len()];
    for (k, span) in ring.spans.iter().enumerate() {
        let s = reeled_m[k];
        let m = ring.gaps(k);
        let knots = ring.ring_knots(k, s);
        let na = knots.len() - 1;
        let share = ring.gap_share_m(k, s);
        lumped[n + span.winch_body] += ring.rho_a_kg_m * s;
        for (j, slot) in span.segments.clone().enumerate() {
            if j < na {
                let (a, b) = (knots[j], knots[j + 1]);
                let (pa, pb) = (span.points[a], span.points[b]);
                let l0 = (b - a) as f64 * share;
                let half = 0.5 * ring.rho_a_kg_m * l0;
                lumped[particle(model, pa as usize)] += half;
                lumped[particle(model, pb as usize)] += half;
                let seg = &mut model.segments;
                (seg.i[slot], seg.j[slot]) = (pa, pb);
                seg.l0_m[slot] = l0;
                seg.k_n_m[slot] = ring.ea_n / l0;
                seg.c_n_s_m[slot] = ring.c_n_s_m;
            } else {
                // unused slot: its own gap, no force
                let seg = &mut model.segments;
                (seg.i[slot], seg.j[slot]) = (span.points[j], span.points[j + 1]);
                seg.l0_m[slot] = span.length_m / m as f64;
                seg.k_n_m[slot] = 0.0;
                seg.c_n_s_m[slot] = 0.0;
            }
        }
    }
    for (&q, &base) in ring.particles.iter().zip(&ring.base_mass_kg) {
        let mass = base + lumped[q];
        if q < n {
            model.nodes.mass_kg[q] = mass;
            model.nodes.inv_mass[q] = 1.0 / mass;
        } else {
            model.bodies[q - n].mass_kg = mass;
        }
    }
    model.closing = Some(ring);
}

fn mass_of(model: &Model, q: usize) -> f64 {
    let n = model.n_nodes();
    if q < n {
        model.nodes.mass_kg[q]
    } else {
        model.bodies[q - n].mass_kg
    }
}

/// Velocity offset of particle `q` in `y`.
fn vel_index(model: &Model, q: usize) -> usize {
    let n = model.n_nodes();
    if q < n {
        model.layout.node_v(q)
    } else {
        model.layout.body_v(q - n)
    }
}

/// The winch commands in `inputs` clamped to each span's range, one per
/// span; `previous` are the commands before (a clamped command warns once,
/// when it changes). Returns the targets and the warnings.
pub fn targets(ring: &ClosingRing, inputs: &[f64], previous: &[f64]) -> (Vec<f64>, Vec<String>) {
    let mut warnings = vec![];
    let mut reeled = Vec::with_capacity(ring.spans.len());
    for (k, span) in ring.spans.iter().enumerate() {
        let cmd = inputs[span.bullet];
        let (s, clamped) = ring.clamp(k, cmd);
        if clamped && cmd != previous[span.bullet] {
            let why = if cmd < 0.0 {
                "a winch cannot pay out more than its stored thread".to_string()
            } else {
                format!(
                    "the span stores {} m and keeps at least one segment of {} m paid out",
                    span.length_m, ring.min_segment_m
                )
            };
            warnings.push(format!(
                "winch[{}].reeled = {cmd} m clamped to {s} m: {why}",
                span.bullet + 1
            ));
        }
        reeled.push(s);
    }
    (reeled, warnings)
}

/// Largest change of a span's ring strain per ramp chunk: the ring's
/// tension jumps by at most E A times this at each chunk (0.2 N for a
/// 1 mm Technora ring), well inside its own oscillation.
pub const RAMP_STRAIN_STEP: f64 = 1e-5;

/// Shortest ramp chunk [s]: a few explicit net substeps (so the chunks cost
/// few extra substeps) and under a third of the ring's shortest period
/// (~0.35 ms for 1 mm Technora on a 0.2 m mesh), so the staircase acts as
/// a ramp.
pub const RAMP_CHUNK_S: f64 = 1e-4;

/// Chunks over which a communication step of `span_s` ramps the ring from
/// `from` to `to` (0 when nothing changes): the strain of no span moves by
/// more than [`RAMP_STRAIN_STEP`] per chunk, and no chunk is shorter than
/// [`RAMP_CHUNK_S`].
pub fn ramp_chunks(ring: &ClosingRing, from: &[f64], to: &[f64], span_s: f64) -> usize {
    let mut chunks = 0.0f64;
    for (k, span) in ring.spans.iter().enumerate() {
        let ds = (to[k] - from[k]).abs();
        if ds > 0.0 {
            let paid_out = span.length_m - from[k].max(to[k]);
            chunks = chunks.max(ceil_tol(ds / (RAMP_STRAIN_STEP * paid_out)));
        }
    }
    chunks.min(ceil_tol(span_s / RAMP_CHUNK_S).max(1.0)) as usize
}

/// `x.ceil()` that ignores round-off above an integer (0.05 / 1e-4 is
/// 500.00000000000006): equal chunks for equal spans, however they are cut.
fn ceil_tol(x: f64) -> f64 {
    (x * (1.0 - 1e-12)).ceil()
}

/// Reel the ring to `reeled` (one per span, already clamped): rewrite the
/// model's ring, move mass with its momentum, book the energy change. Only
/// the ring's segments and particles change, so the ledger terms are
/// evaluated on them alone.
pub fn reel_to(model: &mut Model, state: &mut State, reeled: &[f64]) {
    let Some(ring) = model.closing.as_ref() else {
        return;
    };
    if reeled == state.closing_reeled_m.as_slice() {
        return;
    }
    let particles = ring.particles.clone();
    let segments = model.roles.closing.clone();
    let before = diagnostics::energy_of(model, state, &particles, segments.clone());
    let old_mass: Vec<f64> = particles.iter().map(|&q| mass_of(model, q)).collect();
    configure(model, reeled);

    // mass leaves with its velocity into a pool; gainers take the pool's mean velocity
    let y = &mut state.y;
    let (mut pool_m, mut pool_p) = (0.0, Vec3::zeros());
    for (&q, &m0) in particles.iter().zip(&old_mass) {
        let dm = mass_of(model, q) - m0;
        if dm < 0.0 {
            let o = vel_index(model, q);
            pool_m -= dm;
            pool_p -= dm * Vec3::new(y[o], y[o + 1], y[o + 2]);
        }
    }
    if pool_m > 0.0 {
        let v_pool = pool_p / pool_m;
        for (&q, &m0) in particles.iter().zip(&old_mass) {
            let m1 = mass_of(model, q);
            let dm = m1 - m0;
            if dm > 0.0 {
                let o = vel_index(model, q);
                let v = Vec3::new(y[o], y[o + 1], y[o + 2]);
                let v1 = (m0 * v + dm * v_pool) / m1;
                y[o..o + 3].copy_from_slice(v1.as_slice());
            }
        }
    }
    state.closing_reeled_m = reeled.to_vec();

    let after = diagnostics::energy_of(model, state, &particles, segments);
    let lay = model.layout;
    state.y[lay.dissipated()] += before.kinetic_j - after.kinetic_j;
    state.y[lay.external_work()] +=
        (after.elastic_j - before.elastic_j) + (after.potential_j - before.potential_j);
}
