//! The closing winches at run time (SPEC section 2): commands clamped to
//! each span's range, the ramp that reaches a command over a
//! communication step, and the reel kernel that moves mass with its
//! momentum and books the energy.
//!
//! Mass moves with momentum: a particle that loses dm keeps its velocity
//! and the lost mass carries dm v into a pool; gainers take from the pool
//! at its mean velocity, v' = (m v + dm v_pool) / (m + dm). Total mass and
//! linear momentum are conserved up to round-off, and this perfectly
//! inelastic exchange never creates kinetic energy. The elastic and
//! potential energy changed at fixed positions are the winch motor's work
//! (external work); the kinetic energy lost is dissipated, so the ledger
//! closes.
//!
//! Ramp (first-order hold): over the communication step after a command,
//! a winch reels at constant speed and reaches it at the step's end,
//! applied in [`ramp_chunks`] equal chunks; a length jump of a ring of
//! E A ~ 20 kN would otherwise be a tension step of E A ds / L.

use crate::diagnostics;
use crate::forces::external::Inputs;
use crate::math::{Vec3, vec3_at};
use crate::model::{ClosingRing, Model, Rigging, WinchActuator};
use crate::state::State;

/// Largest change of a span's ring strain per ramp chunk: the ring's
/// tension jumps by at most E A times this at each chunk (0.2 N for a
/// 1 mm Technora ring), well inside its own oscillation.
pub const RAMP_STRAIN_STEP: f64 = 1e-5;

/// Shortest ramp chunk \[s\]: a few explicit net substeps (so the chunks cost
/// few extra substeps) and under a third of the ring's shortest period
/// (~0.35 ms for 1 mm Technora on a 0.2 m mesh), so the staircase acts as
/// a ramp.
pub const RAMP_CHUNK_S: f64 = 1e-4;

/// Relative round-off ignored by [`ceil_tol`].
const CEIL_TOLERANCE: f64 = 1e-12;

/// The winch commands of `commands` clamped to each span's range;
/// `previous` are the inputs before (a clamped command warns once, when it
/// changes). Returns the targets and the warnings.
pub fn targets(
    ring: &ClosingRing,
    commands: &Inputs,
    previous: &Inputs,
) -> (Vec<f64>, Vec<String>) {
    let mut warnings = vec![];
    let mut reeled = Vec::with_capacity(ring.spans.len());
    for (k, span) in ring.spans.iter().enumerate() {
        let cmd = commands.winch_m(span.bullet);
        let (s, clamped) = ring.clamp(k, cmd);
        if clamped && cmd != previous.winch_m(span.bullet) {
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

/// The physical winches over `dt_s` \[s\] (`[net.closing.winch]`): each
/// span's reeled length moves toward its setpoint `to` through the lag,
/// at most `max_speed_m_s dt_s`, and not inward while the thread at its
/// drum (`tension_n`, per span) pulls at the stall tension or more.
/// Returns the new lengths (clamped) and which winches stalled.
pub fn follow(
    act: &WinchActuator,
    ring: &ClosingRing,
    reeled: &[f64],
    to: &[f64],
    tension_n: &[f64],
    dt_s: f64,
) -> (Vec<f64>, Vec<bool>) {
    let reach = act.max_speed_m_s * dt_s;
    let lag = if act.time_constant_s > 0.0 {
        1.0 - (-dt_s / act.time_constant_s).exp()
    } else {
        1.0
    };
    let mut stalled = vec![false; reeled.len()];
    let next = reeled
        .iter()
        .zip(to)
        .enumerate()
        .map(|(k, (&s, &target))| {
            let mut ds = ((target - s) * lag).clamp(-reach, reach);
            if ds > 0.0 && tension_n[k] >= act.max_tension_n {
                stalled[k] = true;
                ds = 0.0;
            }
            ring.clamp(k, s + ds).0
        })
        .collect();
    (next, stalled)
}

/// Chunks over which a communication step of `span_s` \[s\] ramps the ring
/// from `from` to `to` (0 when nothing changes): the strain of no span
/// moves by more than [`RAMP_STRAIN_STEP`] per chunk, and no chunk is
/// shorter than [`RAMP_CHUNK_S`].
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
    (x * (1.0 - CEIL_TOLERANCE)).ceil()
}

/// Reel the ring to `reeled` (one per span, already clamped): reconfigure
/// `rigging`, move mass with its momentum, book the energy change. Only
/// the ring's segments and particles change, so the ledger terms are
/// evaluated on them alone. `rigging` must be the one `state` reels (a
/// [`crate::sim::Simulation`] keeps the two together); both change here.
pub fn reel_to(model: &Model, rigging: &mut Rigging, state: &mut State, reeled: &[f64]) {
    let Some(ring) = model.closing.as_ref() else {
        return;
    };
    if reeled == state.closing_reeled_m.as_slice() {
        return;
    }
    let particles = &ring.particles;
    let segments = model.roles.closing.clone();
    let before = diagnostics::energy_of(model, rigging, state, particles, segments.clone());
    let old_mass: Vec<f64> = particles
        .iter()
        .map(|&q| rigging.masses.particle_kg(q))
        .collect();
    ring.configure(reeled, rigging);
    exchange_momentum(model, rigging, state, &old_mass);
    state.closing_reeled_m = reeled.to_vec();
    let after = diagnostics::energy_of(model, rigging, state, particles, segments);
    let lay = model.layout;
    state.y[lay.dissipated()] += before.kinetic_j - after.kinetic_j;
    state.y[lay.external_work()] +=
        (after.elastic_j - before.elastic_j) + (after.potential_j - before.potential_j);
}

/// Mass left the ring's particles whose mass fell (at their velocity, into
/// a pool) and reached those whose mass grew (at the pool's mean velocity).
fn exchange_momentum(model: &Model, rigging: &Rigging, state: &mut State, old_mass: &[f64]) {
    let Some(ring) = model.closing.as_ref() else {
        return;
    };
    let masses = &rigging.masses;
    let y = &mut state.y;
    let (mut pool_m, mut pool_p) = (0.0, Vec3::zeros());
    for (&q, &m0) in ring.particles.iter().zip(old_mass) {
        let dm = masses.particle_kg(q) - m0;
        if dm < 0.0 {
            pool_m -= dm;
            pool_p -= dm * vec3_at(y, model.layout.particle_v(q));
        }
    }
    // a NaN pool moves nothing, as no pool does
    if pool_m.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
        return;
    }
    let v_pool = pool_p / pool_m;
    for (&q, &m0) in ring.particles.iter().zip(old_mass) {
        let m1 = masses.particle_kg(q);
        let dm = m1 - m0;
        if dm > 0.0 {
            let o = model.layout.particle_v(q);
            let v1 = (m0 * vec3_at(y, o) + dm * v_pool) / m1;
            y[o..o + 3].copy_from_slice(v1.as_slice());
        }
    }
}
