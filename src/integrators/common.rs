//! What every scheme shares: the [`System`] it advances, the
//! [`Integrator`] trait and the substep count. Work counters and the
//! solver's persistent state are part of the [`crate::state::State`].

use super::jacobian::Jacobian;
use crate::math::Vec3;
use crate::model::Layout;
use crate::state::{SolverState, Work};

/// What an integrator needs from the model in motion.
pub trait System {
    /// Where each quantity sits in `y`.
    fn layout(&self) -> Layout;
    /// `dy = f(t, y)`.
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]);
    /// The `rhs` a velocity kick needs, for a scheme that drifts positions
    /// with `y`'s own velocities (verlet): the point positions' rates in
    /// `dy` may be left as they were. Default: all of `rhs`.
    fn rhs_for_kick(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
        self.rhs(t, y, dy)
    }
    /// Largest stable explicit (leapfrog) step at this state \[s\].
    fn stable_step(&mut self, t: f64, y: &[f64]) -> f64;
    /// Largest stable step of what [`System::jacobian`] leaves out (taken
    /// explicitly by a linearly implicit scheme) \[s\]; default: nothing is.
    fn explicit_step(&mut self, _t: f64, _y: &[f64]) -> f64 {
        f64::INFINITY
    }
    /// Translational stiffness and damping blocks for linearly implicit
    /// schemes, see [`Jacobian`]; `None` when the system has none.
    fn jacobian(&mut self, _t: f64, _y: &[f64], _jac: &mut Jacobian) -> bool {
        false
    }
    /// Locally implicit velocity corrections right after a verlet velocity
    /// kick of length `c` \[s\] (contact friction and normal damping, see
    /// [`crate::contact::kick`]); default none.
    fn kick_implicit(&mut self, _y: &mut [f64], _c: f64) {}
    /// Newton for the threads that snap taut within a linearly implicit
    /// step of `h` \[s\] whose solution was `dv`: see
    /// [`crate::step::Dynamics::relinearise_snapped`]; returns how many
    /// were newly flagged in `snapped`. Default: none.
    fn relinearise_snapped(
        &mut self,
        _dv: &[f64],
        _h: f64,
        _jac: &mut Jacobian,
        _b: &mut [f64],
        _snapped: &mut Vec<bool>,
    ) -> usize {
        0
    }
    /// Mark in `marks` the threads `snapped` in a step of `h` \[s\] whose
    /// solution `dv` still leaves them at the edge of taut: see
    /// [`crate::step::Dynamics::mark_snapped_to_edge`]. Default: none.
    fn mark_snapped_to_edge(&self, _dv: &[f64], _h: f64, _snapped: &[bool], _marks: &mut [bool]) {}
    /// The bodies' reactions to extra impulses \[N s\] that a scheme gave the
    /// points of the last evaluation's contacts, one per contact record
    /// (index, impulse on the point); default none.
    fn react_contacts(&mut self, _y: &mut [f64], _impulses: &[(u32, Vec3)]) {}
    /// Closing half kick of the body rates after `rhs` over `half_h` \[s\]; it
    /// may leave in `dy` the rate derivative at the kicked rates. Default explicit.
    fn kick_rates(&mut self, y: &mut [f64], dy: &mut [f64], half_h: f64) {
        for i in self.layout().omega() {
            y[i] += half_h * dy[i];
        }
    }
    /// Split the slow forces off `rhs` (`on`) or take them back; returns
    /// whether there are any. Default: none.
    fn split_slow(&mut self, _on: bool) -> bool {
        false
    }
    /// Fewest substeps per slow interval for which the split pays: one
    /// slow evaluation per interval against the slow stages' share of
    /// every substep. Default: never.
    fn slow_split_min(&self) -> usize {
        usize::MAX
    }
    /// The slow forces alone at `(t, y)`: their accelerations, rate
    /// derivatives and ledger rates in `dy`'s velocity, rate and ledger
    /// entries (the rest untouched).
    fn slow_rhs(&mut self, _t: f64, _y: &[f64], _dy: &mut [f64]) {}
}

/// A failure inside an integrator.
#[derive(Debug, Clone, PartialEq)]
pub struct IntegrationError {
    /// Time reached \[s\].
    pub t_s: f64,
    /// What went wrong, naming the value.
    pub message: String,
}

/// Advance `(t, y)` to `t_end`.
pub trait Integrator {
    /// Advance `(t, y)` to exactly `t_end`, counting the work; `solver` carries what the scheme keeps between calls.
    fn advance(
        &self,
        sys: &mut dyn System,
        t: &mut f64,
        y: &mut [f64],
        t_end: f64,
        solver: &mut SolverState,
        work: &mut Work,
    ) -> Result<(), IntegrationError>;
}

/// Step of the fixed-step schemes (rk4, implicit, dopri5 without error
/// control) when the scene gives none \[s\]: a few substeps of the stiff
/// IOD threads' bound, so a scene runs before anyone tunes it.
pub const DEFAULT_STEP_S: f64 = 1e-4;

/// Relative round-off ignored when counting substeps: 0.05 / 1e-4 is
/// 500.00000000000006 and must be 500 steps, not 501.
const SUBSTEP_ROUNDING: f64 = 1e-12;

/// Number of equal substeps of at most `h_max` that cover `span` exactly.
pub fn substeps(span: f64, h_max: f64) -> usize {
    ((span / h_max) * (1.0 - SUBSTEP_ROUNDING)).ceil().max(1.0) as usize
}

/// Renormalise every body quaternion in `y`.
pub fn normalize_quats(lay: &Layout, y: &mut [f64]) {
    for b in 0..lay.n_bodies {
        let o = lay.body_q(b);
        let n =
            (y[o] * y[o] + y[o + 1] * y[o + 1] + y[o + 2] * y[o + 2] + y[o + 3] * y[o + 3]).sqrt();
        for k in 0..4 {
            y[o + k] /= n;
        }
    }
}
