//! Classical fourth-order Runge-Kutta with a fixed step (the largest step
//! <= `step_s` that divides the span), quaternions renormalised after each step.

use super::common::{IntegrationError, Integrator, System, normalize_quats, substeps};
use crate::state::{SolverState, Work};

/// Classical Runge-Kutta at a fixed step.
pub struct Rk4 {
    /// Largest step \[s\].
    pub step_s: f64,
}

impl Integrator for Rk4 {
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
        let n = y.len();
        let t0 = *t;
        let steps = substeps(t_end - t0, self.step_s);
        let h = (t_end - t0) / steps as f64;
        let (mut k1, mut k2, mut k3, mut k4, mut tmp) = (
            vec![0.0; n],
            vec![0.0; n],
            vec![0.0; n],
            vec![0.0; n],
            vec![0.0; n],
        );
        for s in 0..steps {
            let ts = t0 + s as f64 * h;
            sys.rhs(ts, y, &mut k1);
            for i in 0..n {
                tmp[i] = y[i] + 0.5 * h * k1[i];
            }
            sys.rhs(ts + 0.5 * h, &tmp, &mut k2);
            for i in 0..n {
                tmp[i] = y[i] + 0.5 * h * k2[i];
            }
            sys.rhs(ts + 0.5 * h, &tmp, &mut k3);
            for i in 0..n {
                tmp[i] = y[i] + h * k3[i];
            }
            sys.rhs(ts + h, &tmp, &mut k4);
            for i in 0..n {
                y[i] += h / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
            }
            normalize_quats(&lay, y);
            work.rhs_evals += 4;
            work.steps += 1;
        }
        *t = t_end;
        Ok(())
    }
}
