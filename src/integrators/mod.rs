//! Time integrators behind one trait, one file each.
//!
//! Every integrator advances `(t, y)` to exactly `t_end` with internal
//! substeps and counts its work in [`Work`], so accuracy against cost can be
//! measured. All persistent integrator state lives in [`SolverState`] (part
//! of the FMU state): a restored state continues bit-identically.

mod dopri5;
pub mod implicit;
mod rk4;
mod sparse;
mod verlet;

pub use dopri5::Dopri5;
pub use implicit::Implicit;
pub use rk4::Rk4;
pub use verlet::Verlet;

use crate::model::{IntegratorSettings, Layout};
use crate::scene::Method;

/// What an integrator needs from the model in motion.
pub trait System {
    fn layout(&self) -> Layout;
    /// `dy = f(t, y)`.
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]);
    /// Largest stable explicit (leapfrog) step at this state [s].
    fn stable_step(&mut self, t: f64, y: &[f64]) -> f64;
    /// Translational stiffness and damping blocks for linearly implicit
    /// schemes, see [`implicit::Jacobian`]; `None` when the system has none.
    fn jacobian(&mut self, _t: f64, _y: &[f64], _jac: &mut implicit::Jacobian) -> bool {
        false
    }
    /// Locally implicit velocity corrections right after a verlet velocity
    /// kick of length `c` [s] (contact friction, see
    /// [`crate::contact::friction`]); default none.
    fn kick_implicit(&mut self, _y: &mut [f64], _c: f64) {}
    /// Closing half kick of the body rates after `rhs` over `half_h` [s]; it
    /// may leave in `dy` the rate derivative at the kicked rates. Default explicit.
    fn kick_rates(&mut self, y: &mut [f64], dy: &mut [f64], half_h: f64) {
        for i in self.layout().omega() {
            y[i] += half_h * dy[i];
        }
    }
}

/// Work counters (cumulative since the scene started).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Work {
    /// Right-hand-side (force) evaluations.
    pub rhs_evals: u64,
    /// Accepted steps (substeps).
    pub steps: u64,
    /// Rejected steps (dopri5).
    pub rejected: u64,
    /// Matrix factorizations (implicit).
    pub factorizations: u64,
}

/// Persistent integrator state.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SolverState {
    /// Dopri5: step size proposed for the next step [s] (0: not yet known).
    pub h_next_s: f64,
    /// Dopri5 PI controller: previous error norm.
    pub err_prev: f64,
}

/// A failure inside an integrator.
#[derive(Debug, Clone, PartialEq)]
pub struct IntegrationError {
    /// Time reached [s].
    pub t_s: f64,
    pub message: String,
}

/// Advance `(t, y)` to `t_end`.
pub trait Integrator {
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

/// The integrator a scene's settings select.
pub fn for_settings(s: &IntegratorSettings) -> Box<dyn Integrator + Send> {
    match s.method {
        Method::Verlet => Box::new(Verlet {
            safety: s.safety,
            max_step_s: s.step_s,
        }),
        Method::Rk4 => Box::new(Rk4 {
            step_s: s.step_s.unwrap_or(1e-4),
        }),
        Method::Dopri5 => Box::new(Dopri5 {
            rtol: s.rtol,
            atol: s.atol_m,
            first_step_s: s.step_s,
            fixed_step: s.fixed_step,
        }),
        Method::Implicit => Box::new(Implicit::new(s.step_s.unwrap_or(1e-4))),
    }
}

/// Number of equal substeps of at most `h_max` that cover `span` exactly.
pub fn substeps(span: f64, h_max: f64) -> usize {
    ((span / h_max) * (1.0 - 1e-12)).ceil().max(1.0) as usize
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
