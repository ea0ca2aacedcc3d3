//! Time integrators behind one trait, one file each.
//!
//! Every integrator advances `(t, y)` to exactly `t_end` with internal
//! substeps and counts its work in [`Work`], so accuracy against cost can be
//! measured. All persistent integrator state lives in [`SolverState`] (part
//! of the FMU state): a restored state continues bit-identically.

mod common;
mod dopri5;
mod implicit;
mod jacobian;
mod lowrank;
mod pcg;
mod rk4;
mod sparse;
mod verlet;

pub use crate::state::{SolverState, Work};
pub use common::{DEFAULT_STEP_S, IntegrationError, Integrator, System, normalize_quats, substeps};
pub use dopri5::Dopri5;
pub use implicit::Implicit;
pub use jacobian::{ContactBlock, Jacobian};
pub use rk4::Rk4;
pub use verlet::Verlet;

use crate::model::IntegratorSettings;
use crate::scene::Method;

/// The integrator a scene's settings select.
pub fn for_settings(s: &IntegratorSettings) -> Box<dyn Integrator + Send> {
    match s.method {
        Method::Verlet => Box::new(Verlet {
            safety: s.safety,
            max_step_s: s.step_s,
            slow_step_s: s.slow_step_s,
        }),
        Method::Rk4 => Box::new(Rk4 {
            step_s: s.step_s.unwrap_or(DEFAULT_STEP_S),
        }),
        Method::Dopri5 => Box::new(Dopri5 {
            rtol: s.rtol,
            atol: s.atol_m,
            first_step_s: s.step_s,
            fixed_step: s.fixed_step,
        }),
        Method::Implicit => Box::new(Implicit::new(s.step_s.unwrap_or(DEFAULT_STEP_S))),
    }
}
