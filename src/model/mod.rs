//! The compiled, immutable model: flat arrays for the many nodes and
//! segments, small structs for the few rigid bodies, and the pipeline of
//! force stages the scene asked for.
//!
//! Points: every segment end is a *point*. Points `0..n_nodes` are the free
//! nodes (lumped masses with their own DOF); points `n_nodes..` are
//! attachments, fixed to a rigid body (bullet knots, tether ends).

mod build;
mod layout;
mod net;

pub use layout::Layout;

use crate::math::{Mat3, Vec3};
use crate::scene::{IntegratorSpec, Method};
use std::ops::Range;

/// What a free node stands for (for error messages and outputs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NodeLabel {
    /// Tether bead, counted from the `from` end (bead 1 is next to it).
    Tether(u32),
    /// Net knot at (row, col).
    Net(u32, u32),
}

/// Free lumped masses; index = node = point.
#[derive(Debug, Clone, Default)]
pub struct Nodes {
    /// Lumped mass [kg] (half of each adjacent segment, plus knot mass).
    pub mass_kg: Vec<f64>,
    /// 1 / mass [1/kg].
    pub inv_mass: Vec<f64>,
    pub label: Vec<NodeLabel>,
}

/// Which part a segment belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SegmentKind {
    Tether,
    NetPerimeter,
    NetMedian,
    NetOther,
    /// Closing ring along the mouth (see [`crate::closing`]).
    Closing,
}

/// Kelvin-Voigt thread segments between two points (flat arrays, one entry per segment).
#[derive(Debug, Clone, Default)]
pub struct Segments {
    /// First end point index.
    pub i: Vec<u32>,
    /// Second end point index.
    pub j: Vec<u32>,
    /// Nominal (unstretched) length [m].
    pub l0_m: Vec<f64>,
    /// Axial stiffness k = E A / l0 [N/m].
    pub k_n_m: Vec<f64>,
    /// Damping coefficient c [N s/m].
    pub c_n_s_m: Vec<f64>,
    pub kind: Vec<SegmentKind>,
}

impl Segments {
    pub fn len(&self) -> usize {
        self.i.len()
    }
    pub fn is_empty(&self) -> bool {
        self.i.is_empty()
    }
}

/// A point fixed to a rigid body.
#[derive(Debug, Clone, Copy)]
pub struct Attachment {
    pub body: usize,
    /// Position on the body from its centre of mass, body axes [m].
    pub p_body_m: Vec3,
}

/// Role of a rigid body.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BodyRole {
    Chaser,
    Target,
    Bullet(u32),
}

/// A rigid body (chaser, target, bullet).
#[derive(Debug, Clone)]
pub struct Body {
    pub role: BodyRole,
    /// Mass including lumped thread mass of attached points [kg].
    pub mass_kg: f64,
    /// Inertia about the centre of mass, body axes [kg m^2].
    pub inertia_body: Mat3,
    pub inv_inertia_body: Mat3,
    /// Box edge lengths [m] (bullets: zero).
    pub size_m: Vec3,
    /// Unit main-thrust direction, body axes (chaser).
    pub thrust_axis_body: Vec3,
}

impl Body {
    pub fn name(&self) -> String {
        match self.role {
            BodyRole::Chaser => "chaser".into(),
            BodyRole::Target => "target".into(),
            BodyRole::Bullet(k) => format!("bullet[{}]", k + 1),
        }
    }
}

/// Effects switched on by the scene.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Effects {
    pub gravity: bool,
    pub j2: bool,
    pub gravity_gradient: bool,
    pub contact: bool,
    pub friction: bool,
}

/// One stage of the right-hand side beyond tension; only the stages a scene
/// asked for are in [`Model::stages`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stage {
    /// Point-mass gravity difference to the reference orbit (Battin).
    Gravity,
    /// J2 acceleration at every node and body.
    J2,
    /// Gravity-gradient torque on every rigid body.
    GravityGradient,
    /// Thrust, RCS and control torque on the chaser.
    ChaserInputs,
    /// Node-body (and node-node) contact with friction, [`crate::contact::stage`].
    Contact,
}

/// Contact settings after validation (scene `[contact]`, SPEC section 3).
#[derive(Debug, Clone)]
pub struct ContactModel {
    /// Radius of every node's contact sphere [m].
    pub node_radius_m: f64,
    /// Hertz stiffness k_c [N/m^1.5] (given, or from eq. 9-10).
    pub k_c: f64,
    /// Hysteresis factor lambda = 1.5 alpha k_c [N s/m^2.5].
    pub lambda: f64,
    /// alpha [s/m] (restitution e ~ 1 - alpha v).
    pub alpha_s_m: f64,
    /// Dynamic friction coefficient (0 when the friction effect is off).
    pub mu: f64,
    /// Friction velocity threshold v_s [m/s].
    pub v_s_m_s: f64,
    /// Node-node contact among free nodes.
    pub self_contact: bool,
    /// Bodies that collide with the points, each with its shape.
    pub shapes: Vec<(usize, crate::contact::compound::Compound)>,
    /// Points that collide with the shapes: free nodes, then bullet attachments.
    pub points: Vec<u32>,
}

/// Reference orbit at t = 0 (ECI) and its constants.
#[derive(Debug, Clone, Copy)]
pub struct OrbitModel {
    /// [m]
    pub r0_eci_m: Vec3,
    /// [m/s]
    pub v0_eci_m_s: Vec3,
    /// Gravitational parameter [m^3/s^2].
    pub mu_m3_s2: f64,
    /// Re-centre threshold [m].
    pub recenter_distance_m: f64,
}

/// Integrator settings after validation.
#[derive(Debug, Clone, Copy)]
pub struct IntegratorSettings {
    pub method: Method,
    /// [s]
    pub step_s: Option<f64>,
    pub safety: f64,
    pub rtol: f64,
    /// [m]
    pub atol_m: f64,
    pub fixed_step: bool,
}

impl From<&IntegratorSpec> for IntegratorSettings {
    fn from(s: &IntegratorSpec) -> Self {
        Self {
            method: s.method,
            step_s: s.step_s,
            safety: s.safety,
            rtol: s.rtol,
            atol_m: s.atol_m,
            fixed_step: s.fixed_step,
        }
    }
}

/// Which bodies and segments play which role.
#[derive(Debug, Clone, Default)]
pub struct Roles {
    pub chaser: Option<usize>,
    pub target: Option<usize>,
    /// Bullet bodies in scene order.
    pub bullets: Vec<usize>,
    /// Tether segments, the first one at the `from` end.
    pub tether: Range<usize>,
    /// Net segments.
    pub net: Range<usize>,
    /// Knots per side of the net (0 without a net).
    pub net_side: usize,
    /// Point index of net knot (row, col) is `net_points[row * side + col]`.
    pub net_points: Vec<u32>,
    /// Closing-ring segments (empty without a ring), after the tether's.
    pub closing: Range<usize>,
}

/// The compiled scene.
#[derive(Debug, Clone)]
pub struct Model {
    pub name: String,
    pub nodes: Nodes,
    /// Attachment points; point index = `nodes.len() + a`.
    pub attachments: Vec<Attachment>,
    pub segments: Segments,
    pub bodies: Vec<Body>,
    pub roles: Roles,
    /// `None`: free space, inertial scene axes.
    pub orbit: Option<OrbitModel>,
    pub effects: Effects,
    pub stages: Vec<Stage>,
    /// Contact settings; `None` when the contact effect is off.
    pub contact: Option<ContactModel>,
    pub integrator: IntegratorSettings,
    pub layout: Layout,
    /// Initial state vector (see [`Layout`]).
    pub y0: Vec<f64>,
    /// Closing ring and its nominal values; `None` without `[net.closing]`.
    /// The ring's segments (`roles.closing`) and the masses of the points it
    /// touches are run-time values: [`crate::closing::configure`] rewrites
    /// them from the reeled lengths in [`crate::state::State`].
    pub closing: Option<crate::closing::ClosingRing>,
}

impl Model {
    pub fn n_nodes(&self) -> usize {
        self.nodes.mass_kg.len()
    }
    pub fn n_points(&self) -> usize {
        self.n_nodes() + self.attachments.len()
    }

    /// Human name of a point, for messages.
    pub fn point_name(&self, p: usize) -> String {
        if p < self.n_nodes() {
            match self.nodes.label[p] {
                NodeLabel::Tether(k) => format!("tether bead {k}"),
                NodeLabel::Net(r, c) => format!("net knot ({r}, {c})"),
            }
        } else {
            let a = &self.attachments[p - self.n_nodes()];
            format!("{} attachment", self.bodies[a.body].name())
        }
    }

    /// Closing winches (one per bullet with a closing ring, else 0).
    pub fn winches(&self) -> usize {
        self.closing.as_ref().map_or(0, |c| c.spans.len())
    }

    /// Total mass of the system [kg].
    pub fn total_mass_kg(&self) -> f64 {
        self.nodes.mass_kg.iter().sum::<f64>() + self.bodies.iter().map(|b| b.mass_kg).sum::<f64>()
    }
}
