//! Translational stiffness and damping Jacobians of the thread forces, for
//! the linearly implicit integrator (filled in with that integrator).

use crate::integrators::implicit::Jacobian;
use crate::step::Dynamics;

impl Dynamics<'_> {
    /// Fill `jac` at (t, y); false when the model offers no Jacobian.
    pub fn jacobian(&mut self, _t: f64, _y: &[f64], _jac: &mut Jacobian) -> bool {
        false
    }
}
