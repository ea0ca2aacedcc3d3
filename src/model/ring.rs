//! The closing ring (paper sections 2.3 and 4.2, SPEC section 2): its
//! topology, and the rule that turns the reeled lengths into segments and
//! masses. Pure: [`ClosingRing::configure`] writes a [`Rigging`], never
//! the model.
//!
//! The ring runs through the net's perimeter knots and every bullet's
//! knot, cut into spans: span k runs from bullet k's knot along the mouth
//! to the next bullet's knot, and bullet k's winch reels it. A span of m
//! gaps and stored length L0, reeled by s, keeps L = L0 - s paid out, each
//! gap's share l_g = L / m. Below l_g = l_min the ring skips knots in
//! nested levels (multiples of 2^l, [`ClosingRing::ring_knots`]); a
//! segment over G gaps has
//!   l0 = G l_g,  k = E A / l0,  c = 2 xi sqrt(rho E) A (no l0 in it),
//!   m_seg = rho A l0 lumped half to each end,
//! and the reeled rho A s sits on the winch's bullet, so the span's mass
//! is constant. Merging keeps the gaps' shares and only ever releases
//! knots while reeling in (docs/design.md, "Closing ring").

use super::parts::{Rigging, Segments};
use std::ops::Range;

/// Relative slack when comparing a gap share with l_min: at s = 0 with
/// L0 / m = l_min exactly, every knot stays threaded.
const SHARE_TOLERANCE: f64 = 1e-12;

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
    /// The layout particle of each point (a node itself, a bullet knot its body).
    pub particles: Vec<usize>,
    /// This span's slots in the model's segments (m of them).
    pub segments: Range<usize>,
    /// Stored (nominal) length L0 \[m\].
    pub length_m: f64,
}

/// The closing ring's nominal description.
#[derive(Debug, Clone, PartialEq)]
pub struct ClosingRing {
    /// The spans, in bullet order.
    pub spans: Vec<Span>,
    /// Axial rigidity E A \[N\].
    pub ea_n: f64,
    /// Linear density rho A \[kg/m\].
    pub rho_a_kg_m: f64,
    /// Damping coefficient of every active segment \[N s/m\] (independent of l0).
    pub c_n_s_m: f64,
    /// Shortest segment l_min \[m\].
    pub min_segment_m: f64,
    /// Layout particles (nodes, then bodies) whose mass the ring touches.
    pub particles: Vec<usize>,
    /// Their mass without any ring thread \[kg\], aligned with `particles`.
    pub base_mass_kg: Vec<f64>,
    /// The winches' actuator; `None`: each reaches its command at the end
    /// of the communication step.
    pub winch: Option<WinchActuator>,
}

/// A closing winch's hardware limits (`[net.closing.winch]`, validated).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WinchActuator {
    /// Top speed \[m/s\].
    pub max_speed_m_s: f64,
    /// Stall tension \[N\] (infinite: none).
    pub max_tension_n: f64,
    /// Lag time constant \[s\] (0: none).
    pub time_constant_s: f64,
}

impl ClosingRing {
    /// Number of segment gaps m of span `k`.
    pub fn gaps(&self, k: usize) -> usize {
        self.spans[k].points.len() - 1
    }

    /// Longest length span `k` can reel in \[m\]: one segment of l_min stays out.
    pub fn max_reel_m(&self, k: usize) -> f64 {
        (self.spans[k].length_m - self.min_segment_m).max(0.0)
    }

    /// Command `s` \[m\] clamped to [0, max_reel]; `true` when it was clamped.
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

    /// Gap share l_g = L / m of span `k` reeled by `s` (clamped) \[m\].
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
        let need = self.min_segment_m * (1.0 - SHARE_TOLERANCE);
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

    /// Active segments n of span `k` reeled by `s` (clamped) \[m\].
    pub fn active_segments(&self, k: usize, s: f64) -> usize {
        self.ring_knots(k, s).len() - 1
    }

    /// Write the ring's segment slots and the masses it touches into
    /// `rigging` for the reeled lengths `reeled_m` (one per span, already
    /// clamped). Touches nothing else, so the result depends on `reeled_m`
    /// alone.
    pub fn configure(&self, reeled_m: &[f64], rigging: &mut Rigging) {
        let masses = &mut rigging.masses;
        let mut lumped = vec![0.0; masses.node_kg.len() + masses.body_kg.len()];
        for (k, span) in self.spans.iter().enumerate() {
            let s = reeled_m[k];
            lumped[masses.node_kg.len() + span.winch_body] += self.rho_a_kg_m * s;
            self.configure_span(k, s, &mut rigging.segments, &mut lumped);
        }
        for (&q, &base) in self.particles.iter().zip(&self.base_mass_kg) {
            masses.set_particle_kg(q, base + lumped[q]);
        }
    }

    /// Span `k` reeled by `s`: its slots in `seg`, its segments' halves in `lumped`.
    fn configure_span(&self, k: usize, s: f64, seg: &mut Segments, lumped: &mut [f64]) {
        let span = &self.spans[k];
        let knots = self.ring_knots(k, s);
        let active = knots.len() - 1;
        let share = self.gap_share_m(k, s);
        for (j, slot) in span.segments.clone().enumerate() {
            if j < active {
                let (a, b) = (knots[j], knots[j + 1]);
                let l0 = (b - a) as f64 * share;
                let half = 0.5 * self.rho_a_kg_m * l0;
                lumped[span.particles[a]] += half;
                lumped[span.particles[b]] += half;
                (seg.i[slot], seg.j[slot]) = (span.points[a], span.points[b]);
                seg.l0_m[slot] = l0;
                seg.k_n_m[slot] = self.ea_n / l0;
                seg.c_n_s_m[slot] = self.c_n_s_m;
            } else {
                // unused slot: its own gap, no force
                (seg.i[slot], seg.j[slot]) = (span.points[j], span.points[j + 1]);
                seg.l0_m[slot] = span.length_m / self.gaps(k) as f64;
                seg.k_n_m[slot] = 0.0;
                seg.c_n_s_m[slot] = 0.0;
            }
        }
    }
}
