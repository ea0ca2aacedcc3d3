//! Layout of the state vector `y` that every integrator advances.
//!
//! With P = N nodes + B bodies translational particles:
//! `[ r (3P) | v (3P) | q (4B) | omega_body (3B) | ledger (2 or 3) | propellant (0 or 1) ]`,
//! nodes before bodies inside `r` and `v`. Positions and velocities are
//! offsets from the reference orbit in ECI-aligned axes \[m, m/s\];
//! quaternions rotate ECI to BODY (scalar last); ledger = [dissipated energy
//! J, external work J, (environment work J, with drag or solar pressure)],
//! kicked like the velocities; the propellant used \[kg\] (with
//! propulsion) depends on the inputs alone and is drifted like the
//! positions, so the mass a force evaluation sees is the mass at its time.

use std::ops::Range;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
/// The shape of `y`: how many free nodes and bodies it holds.
pub struct Layout {
    /// Free nodes (translational particles with their own DOF).
    pub n_nodes: usize,
    /// Rigid bodies (translation, quaternion, body rates).
    pub n_bodies: usize,
    /// The ledger books the work of drag and solar pressure.
    pub environment: bool,
    /// The ledger books the propellant used.
    pub propellant: bool,
}

impl Layout {
    /// The layout of `n_nodes` free nodes and `n_bodies` bodies, the ledger
    /// with dissipated energy and external work only.
    pub fn new(n_nodes: usize, n_bodies: usize) -> Self {
        Self {
            n_nodes,
            n_bodies,
            environment: false,
            propellant: false,
        }
    }
    /// Entries of the ledger.
    fn n_ledger(&self) -> usize {
        2 + self.environment as usize
    }
    /// Translational particles (nodes, then bodies).
    pub fn n_particles(&self) -> usize {
        self.n_nodes + self.n_bodies
    }
    /// Length of `y`.
    pub fn len(&self) -> usize {
        6 * self.n_particles() + 7 * self.n_bodies + self.n_ledger() + self.propellant as usize
    }
    /// Never: `y` always holds the energy ledger.
    pub fn is_empty(&self) -> bool {
        false
    }
    /// All translational positions.
    pub fn pos(&self) -> Range<usize> {
        0..3 * self.n_particles()
    }
    /// All translational velocities.
    pub fn vel(&self) -> Range<usize> {
        3 * self.n_particles()..6 * self.n_particles()
    }
    /// All body quaternions.
    pub fn quat(&self) -> Range<usize> {
        let s = 6 * self.n_particles();
        s..s + 4 * self.n_bodies
    }
    /// All body rates.
    pub fn omega(&self) -> Range<usize> {
        let s = 6 * self.n_particles() + 4 * self.n_bodies;
        s..s + 3 * self.n_bodies
    }
    /// The energy ledger: dissipated energy, external and environment work \[J\].
    pub fn ledger(&self) -> Range<usize> {
        let s = 6 * self.n_particles() + 7 * self.n_bodies;
        s..s + self.n_ledger()
    }
    /// Offset of node `i`'s position.
    pub fn node_r(&self, i: usize) -> usize {
        3 * i
    }
    /// Offset of node `i`'s velocity.
    pub fn node_v(&self, i: usize) -> usize {
        3 * (self.n_particles() + i)
    }
    /// Offset of body `b`'s position.
    pub fn body_r(&self, b: usize) -> usize {
        3 * (self.n_nodes + b)
    }
    /// Offset of body `b`'s velocity.
    pub fn body_v(&self, b: usize) -> usize {
        3 * (self.n_particles() + self.n_nodes + b)
    }
    /// Offset of body `b`'s quaternion (ECI to body, scalar last).
    pub fn body_q(&self, b: usize) -> usize {
        6 * self.n_particles() + 4 * b
    }
    /// Offset of body `b`'s rates (body axes).
    pub fn body_w(&self, b: usize) -> usize {
        6 * self.n_particles() + 4 * self.n_bodies + 3 * b
    }
    /// Offset of layout particle `q`'s velocity (nodes, then bodies).
    pub fn particle_v(&self, q: usize) -> usize {
        3 * (self.n_particles() + q)
    }
    /// Index of the dissipated-energy entry.
    pub fn dissipated(&self) -> usize {
        self.ledger().start
    }
    /// Index of the external-work entry.
    pub fn external_work(&self) -> usize {
        self.ledger().start + 1
    }
    /// Index of the environment-work entry (drag and solar pressure), if any.
    pub fn environment_work(&self) -> Option<usize> {
        self.environment.then(|| self.ledger().start + 2)
    }
    /// Index of the propellant-used entry \[kg\], if any.
    pub fn propellant_used(&self) -> Option<usize> {
        self.propellant.then(|| self.ledger().end)
    }
    /// Entries integrated like positions, from rates that depend on the
    /// inputs alone: the propellant used (empty without propulsion).
    pub fn drifted(&self) -> Range<usize> {
        let s = self.ledger().end;
        s..s + self.propellant as usize
    }
}
