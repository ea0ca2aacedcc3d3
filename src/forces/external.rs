//! Host inputs on the chaser: main thrust along its thrust axis, RCS force
//! and attitude-control torque, both in chaser body axes; and the closing
//! winches' commands.

use crate::math::{Mat3, Vec3};

/// Values the host sets between steps (held constant over a step).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Inputs {
    /// Main thrust along the chaser thrust axis \[N\]; default 0.
    pub thrust_n: f64,
    /// RCS force, chaser body axes \[N\]; default 0.
    pub rcs_force_body_n: Vec3,
    /// Attitude-control torque, chaser body axes \[N m\]; default 0.
    pub control_torque_body_n_m: Vec3,
    /// Length reeled in by each closing winch \[m\] (winch k reels the span
    /// that starts at bullet k's knot, [`crate::model::ring`]). A winch
    /// without an entry holds 0; entries beyond the scene's winches are
    /// ignored.
    pub winch_reeled_m: Vec<f64>,
}

impl Inputs {
    /// The command of winch `k` (0-based) \[m\]: 0 when not given.
    pub fn winch_m(&self, k: usize) -> f64 {
        self.winch_reeled_m.get(k).copied().unwrap_or(0.0)
    }
}

/// Chaser force in ECI axes \[N\] and torque in body axes \[N m\].
#[inline]
pub fn chaser_wrench(
    inputs: &Inputs,
    thrust_axis_body: &Vec3,
    c_eci_to_body: &Mat3,
) -> (Vec3, Vec3) {
    let f_body = thrust_axis_body * inputs.thrust_n + inputs.rcs_force_body_n;
    (
        c_eci_to_body.transpose() * f_body,
        inputs.control_torque_body_n_m,
    )
}
