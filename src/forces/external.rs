//! Host inputs on the chaser: main thrust along its thrust axis, RCS force
//! and attitude-control torque, both in chaser body axes.

use crate::math::{Mat3, Vec3};

/// Values the host sets between steps (held constant over a step).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Inputs {
    /// Main thrust along the chaser thrust axis [N].
    pub thrust_n: f64,
    /// RCS force, chaser body axes [N].
    pub rcs_force_body_n: Vec3,
    /// Attitude-control torque, chaser body axes [N m].
    pub control_torque_body_n_m: Vec3,
    /// Length reeled in by each closing winch [m] (span k of the closing ring, see `crate::closing`).
    pub winch_reeled_m: [f64; 8],
}

/// Chaser force in ECI axes [N] and torque in body axes [N m].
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
