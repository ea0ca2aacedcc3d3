//! What the contact passes share per shape body: its pose, and where the
//! forces and power go (disjoint borrows of the workspace).

use super::scratch::Scratch;
use super::{friction, hunt_crossley};
use crate::math::{Mat3, Vec3};
use crate::model::ContactModel;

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

/// The contact law at one point (paper eq. 6-12): Hunt-Crossley along the
/// outward normal `n` at depth `depth_m`, friction on the slip of `v_rel`
/// (point velocity less the surface's): (f_n \[N\], its power \[W\],
/// friction force \[N\], its power \[W\]).
///
/// `#[inline]`: the knot pass calls it per candidate, and from another
/// codegen unit it was a call (the IOD capture 10-20% slower).
#[inline]
pub(crate) fn law(
    cm: &ContactModel,
    n: &Vec3,
    depth_m: f64,
    v_rel: &Vec3,
) -> (f64, f64, Vec3, f64) {
    let x_dot = -n.dot(v_rel);
    let (f_n, p_n) = hunt_crossley::normal_force(depth_m, x_dot, cm.k_c, cm.lambda);
    let (f_t, p_t) = if cm.mu > 0.0 {
        let slip = v_rel - n * n.dot(v_rel);
        friction::force(&slip, cm.mu, f_n, cm.v_s_m_s)
    } else {
        (Vec3::zeros(), 0.0)
    };
    (f_n, p_n, f_t, p_t)
}

impl Sink<'_> {
    /// Body `b` (rotation ECI -> body `c`) takes the reaction of the force
    /// `f` \[N\] a point got at `arm_body_m` \[m\], `power_w` is dissipated,
    /// and the target's sums (`target`) count it; returns the torque on the body.
    #[inline]
    pub(crate) fn react(
        &mut self,
        sc: &mut Scratch,
        (b, target): (usize, bool),
        c: &Mat3,
        arm_body_m: &Vec3,
        f: Vec3,
        power_w: f64,
    ) -> Vec3 {
        self.body_f[b] -= f;
        let tau = arm_body_m.cross(&(c * (-f)));
        self.body_tau[b] += tau;
        *self.p_dissipated += power_w;
        if target {
            sc.target_force_eci_n -= f;
            sc.target_torque_body_n_m += tau;
            sc.target_count += 1;
        }
        tau
    }
}
