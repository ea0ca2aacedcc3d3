//! The linearisation a linearly implicit scheme asks of a [`super::System`]:
//! per-particle masses, one stiffness and damping block per thread
//! segment, and the contacts' blocks on their particles' diagonals.

use crate::math::{Mat3, Vec3};

/// Translational stiffness and damping of the system, filled by
/// [`super::System::jacobian`], in the particle numbering of [`crate::model::Layout`]
/// (nodes, then bodies). For pair s between particles a and b:
/// df_a/dx_b = `stiffness\[s\]`, df_a/dx_a = -`stiffness\[s\]` (likewise for b,
/// and for `damping` with velocities).
#[derive(Debug, Clone, Default)]
pub struct Jacobian {
    /// Mass of each particle \[kg\].
    pub mass_kg: Vec<f64>,
    /// Particle pairs coupled by a thread, one entry per segment (fixed
    /// topology; slack segments keep their entry with zero blocks).
    pub pairs: Vec<(u32, u32)>,
    /// Symmetric PSD stiffness block of each pair [N/m].
    pub stiffness: Vec<Mat3>,
    /// Symmetric PSD damping block of each pair [N s/m].
    pub damping: Vec<Mat3>,
    /// Segments that snapped taut in an earlier step of the same call and
    /// ended it at the edge of taut (marked by the integrator through
    /// [`super::System::mark_snapped_to_edge`], kept across its steps,
    /// read by the system): while slack they keep the taut blocks within a
    /// wider allowance (see
    /// [`crate::step::jacobian::SNAPPED_TENSION_FRACTION`]). Empty: none.
    pub snapped_to_edge: Vec<bool>,
    /// Point-body contacts: blocks on the particle's diagonal only (the
    /// body, heavy and rigid, moves explicitly), changing every step
    /// without touching the matrix pattern.
    pub contacts: Vec<ContactBlock>,
}

/// One contact's linearisation on its particle: df/dx = -`stiffness`,
/// df/dv = -`damping` (both symmetric PSD), about the body surface moving
/// at the particle's velocity minus `v_rel_m_s`.
#[derive(Debug, Clone, Copy)]
pub struct ContactBlock {
    /// Layout particle (node, then body) the contact acts on.
    pub particle: u32,
    /// The contact's record in the evaluation (see
    /// [`super::System::react_contacts`]).
    pub record: u32,
    /// [N/m]
    pub stiffness: Mat3,
    /// [N s/m]
    pub damping: Mat3,
    /// Particle velocity relative to the body's surface point [m/s].
    pub v_rel_m_s: Vec3,
}
