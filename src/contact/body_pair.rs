//! The chaser against the target (effect `body_contact`): every pair of
//! their boxes, every point of the pair's contact manifold
//! ([`super::box_box`]) a Hunt-Crossley contact (paper eq. 6-8 with the
//! scene's k_c and alpha, [`super::hunt_crossley`]) pushing the two bodies
//! apart along the manifold normal at the point, hence a torque on each.
//! The rate of each point's depth is the bodies' relative velocity there.
//! Friction between the bodies is not modelled.

use super::box_box::{self, PlacedBox, Touch};
use super::compound::Compound;
use super::hunt_crossley;
use crate::math::{Mat3, Vec3, rotation_from, vec3_at};
use crate::model::{BodyContactModel, BodyPair, Layout};

/// Where a body is: centre of mass \[m\] and velocity \[m/s\] (ECI axes,
/// any common origin), attitude ECI -> body, body rates \[rad/s\].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    /// Centre of mass \[m\].
    pub r_m: Vec3,
    /// Velocity of the centre of mass \[m/s\].
    pub v_m_s: Vec3,
    /// Rotation ECI -> body.
    pub c_eci_to_body: Mat3,
    /// Body rates, body axes \[rad/s\].
    pub omega_body: Vec3,
}

impl Pose {
    /// Velocity of the body's material point at `p_m` \[m/s\].
    fn velocity_at(&self, p_m: &Vec3) -> Vec3 {
        let omega_eci = self.c_eci_to_body.transpose() * self.omega_body;
        self.v_m_s + omega_eci.cross(&(p_m - self.r_m))
    }
}

/// The two bodies' poses in state `y` (offsets from the reference orbit).
pub fn poses(lay: &Layout, pair: &BodyPair, y: &[f64]) -> [Pose; 2] {
    pair.bodies.map(|b| Pose {
        r_m: vec3_at(y, lay.body_r(b)),
        v_m_s: vec3_at(y, lay.body_v(b)),
        c_eci_to_body: rotation_from(y, lay.body_q(b)),
        omega_body: vec3_at(y, lay.body_w(b)),
    })
}

/// The boxes of `shape` on a body at `pose`.
fn placed<'a>(shape: &'a Compound, pose: &'a Pose) -> impl Iterator<Item = PlacedBox> + 'a {
    shape.boxes.iter().map(|b| PlacedBox {
        center_m: pose.r_m + pose.c_eci_to_body.transpose() * b.center_body_m,
        c_to_box: b.c_body_to_box * pose.c_eci_to_body,
        half_m: b.half_m,
    })
}

/// Every point where the two bodies' boxes overlap (normals from the
/// first body toward the second), into `out` (cleared first).
pub fn touches(pair: &BodyPair, poses: &[Pose; 2], out: &mut Vec<Touch>) {
    out.clear();
    for a in placed(&pair.shapes[0], &poses[0]) {
        for b in placed(&pair.shapes[1], &poses[1]) {
            box_box::touches(&a, &b, out);
        }
    }
}

/// The closest distance between the bodies' boxes \[m\], or minus the
/// deepest penetration when they overlap.
pub fn distance(pair: &BodyPair, poses: &[Pose; 2]) -> f64 {
    let mut apart = f64::INFINITY;
    for a in placed(&pair.shapes[0], &poses[0]) {
        for b in placed(&pair.shapes[1], &poses[1]) {
            apart = apart.min(box_box::distance(&a, &b));
        }
    }
    if apart > 0.0 {
        return apart;
    }
    let mut t = vec![];
    touches(pair, poses, &mut t);
    -t.iter().map(|t| t.depth_m).fold(0.0, f64::max)
}

/// The loads of the touches: per body, force (ECI) \[N\] and torque (body
/// axes) \[N m\]; the power the hysteresis dissipates \[W\].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Loads {
    /// Force on each body, ECI axes \[N\].
    pub force_n: [Vec3; 2],
    /// Torque on each body about its centre of mass, body axes \[N m\].
    pub torque_body_n_m: [Vec3; 2],
    /// Dissipated power \[W\].
    pub dissipated_w: f64,
}

/// The Hunt-Crossley loads of `touches` on the bodies at `poses`.
pub fn loads(law: &BodyContactModel, poses: &[Pose; 2], touches: &[Touch]) -> Loads {
    let mut out = Loads::default();
    for t in touches {
        let closing =
            (poses[1].velocity_at(&t.point_m) - poses[0].velocity_at(&t.point_m)).dot(&t.normal);
        let (f, p) = hunt_crossley::normal_force(t.depth_m, -closing, law.k_c, law.lambda);
        if f == 0.0 {
            out.dissipated_w += p;
            continue;
        }
        for (k, sign) in [(0, -1.0), (1, 1.0)] {
            let force = t.normal * (sign * f);
            out.force_n[k] += force;
            let arm = t.point_m - poses[k].r_m;
            out.torque_body_n_m[k] += poses[k].c_eci_to_body * arm.cross(&force);
        }
        out.dissipated_w += p;
    }
    out
}

/// Elastic energy of the touches \[J\].
pub fn elastic_energy(law: &BodyContactModel, touches: &[Touch]) -> f64 {
    touches
        .iter()
        .map(|t| hunt_crossley::elastic_energy(t.depth_m, law.k_c))
        .sum()
}
