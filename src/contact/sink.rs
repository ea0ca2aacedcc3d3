//! What the contact passes share per shape body: its pose, and where the
//! forces and power go (disjoint borrows of the workspace).

use crate::math::{Mat3, Vec3};

/// Where the stage's forces and power go.
pub(crate) struct Sink<'a> {
    /// Force on each point \[N\].
    pub(crate) f: &'a mut [Vec3],
    /// Force on each body, ECI axes \[N\].
    pub(crate) body_f: &'a mut [Vec3],
    /// Torque on each body, body axes \[N m\].
    pub(crate) body_tau: &'a mut [Vec3],
    /// Dissipated power \[W\].
    pub(crate) p_dissipated: &'a mut f64,
}

/// A shape body's pose: position \[m\], velocity \[m/s\], rate in body
/// axes \[rad/s\], rotation ECI -> body.
pub(crate) struct Pose {
    pub(crate) r: Vec3,
    pub(crate) v: Vec3,
    pub(crate) w: Vec3,
    pub(crate) c: Mat3,
}
