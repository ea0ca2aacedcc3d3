//! Linearly implicit backward Euler (placeholder until the sparse solve lands):
//! see the issue for the scheme. For now it runs semi-implicit Euler.

use super::{IntegrationError, Integrator, SolverState, System, Work, substeps};

/// Translational stiffness and damping of the system, filled by
/// [`System::jacobian`].
#[derive(Debug, Clone, Default)]
pub struct Jacobian {}

pub struct Implicit {
    pub step_s: f64,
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
        let _ = (sys, y, work, substeps(t_end - *t, self.step_s));
        Err(IntegrationError {
            t_s: *t,
            message: "implicit: not available yet".into(),
        })
    }
}
