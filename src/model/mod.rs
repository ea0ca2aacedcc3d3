//! The compiled, immutable model: flat arrays for the many nodes and
//! segments, small structs for the few rigid bodies, and the pipeline of
//! force stages the scene asked for. Built once by [`Model::build`]
//! (`compile/`); nothing writes it afterwards.
//!
//! Points: every segment end is a *point*. Points `0..n_nodes` are the free
//! nodes (lumped masses with their own DOF); points `n_nodes..` are
//! attachments, fixed to a rigid body (bullet knots, tether ends). The
//! translational *particles* of the state vector are the free nodes, then
//! the bodies ([`Layout`]).

mod compile;
mod layout;
pub mod net;
mod parts;
pub mod ring;
mod settings;

pub use layout::Layout;
pub use parts::{Attachment, Body, BodyRole, Masses, NodeLabel, Rigging, SegmentKind, Segments};
pub use ring::{ClosingRing, Span, WinchActuator};
pub use settings::{
    Atmosphere, BodyContactModel, BodyPair, ContactModel, DragModel, Effects, IntegratorSettings,
    OrbitModel, Propulsion, SrpModel, Stage, ThreadCapsule,
};

use crate::math::{Mat3, Vec3, body_point, rotation_from, vec3_at};
use std::ops::Range;

/// Which bodies and segments play which role.
#[derive(Debug, Clone, Default)]
pub struct Roles {
    /// The chaser's body index.
    pub chaser: Option<usize>,
    /// The target's body index.
    pub target: Option<usize>,
    /// Bullet bodies in scene order.
    pub bullets: Vec<usize>,
    /// Tether segments, the first one at the `from` end.
    pub tether: Range<usize>,
    /// Net segments.
    pub net: Range<usize>,
    /// Knots per side of a planar net (0 without a net, or for a conical
    /// or pyramidal one).
    pub net_side: usize,
    /// Point index of net knot k, numbered as its topology's generator
    /// does ([`crate::scene::NetSpec`]): planar (row, col) is
    /// `row * side + col`; 3-D (ring, meridian) `ring * meridians +
    /// meridian`, the apex last.
    pub net_points: Vec<u32>,
    /// Closing-ring segment slots (empty without a ring), after the tether's.
    pub closing: Range<usize>,
}

/// The compiled scene.
#[derive(Debug, Clone)]
pub struct Model {
    /// The scene's name.
    pub name: String,
    /// What each free node stands for.
    pub node_label: Vec<NodeLabel>,
    /// Attachment points; point index = `n_nodes() + a`.
    pub attachments: Vec<Attachment>,
    /// Segments and masses at zero reel-in. With a closing ring the
    /// running values follow the reeled lengths: read them from the
    /// simulation (`Simulation::rigging`), not from here.
    pub rigging: Rigging,
    /// The rigid bodies.
    pub bodies: Vec<Body>,
    /// Who is who.
    pub roles: Roles,
    /// `None`: free space, inertial scene axes.
    pub orbit: Option<OrbitModel>,
    /// The effects the scene switched on.
    pub effects: Effects,
    /// The force stages beyond tension, in pipeline order.
    pub stages: Vec<Stage>,
    /// Contact settings; `None` when the contact effect is off.
    pub contact: Option<ContactModel>,
    /// Chaser-target contact; `None` when the body_contact effect is off.
    pub body_contact: Option<BodyContactModel>,
    /// The chaser and the target with their shapes; `None` unless both exist.
    pub pair: Option<BodyPair>,
    /// Drag settings; `None` when the drag effect is off.
    pub drag: Option<DragModel>,
    /// Solar pressure settings; `None` when the srp effect is off.
    pub srp: Option<SrpModel>,
    /// The chaser's thrusters; `None`: its mass stays constant.
    pub propulsion: Option<Propulsion>,
    /// The outer boxes of the chaser and target, which drag and solar
    /// pressure act on (empty when both are off).
    pub surfaces: Vec<(usize, crate::contact::compound::Compound)>,
    /// UTC at t = 0 (`orbit.epoch`); `None` when the scene gives none.
    pub epoch: Option<crate::orbit::time::Epoch>,
    /// Integrator settings.
    pub integrator: IntegratorSettings,
    /// Where each quantity sits in the state vector.
    pub layout: Layout,
    /// Initial state vector (see [`Layout`]).
    pub y0: Vec<f64>,
    /// Closing ring and its nominal values; `None` without `[net.closing]`.
    pub closing: Option<ClosingRing>,
}

impl Model {
    /// Number of free nodes.
    pub fn n_nodes(&self) -> usize {
        self.layout.n_nodes
    }

    /// Number of points (free nodes, then attachments).
    pub fn n_points(&self) -> usize {
        self.n_nodes() + self.attachments.len()
    }

    /// The layout particle that carries point `p`: a node itself, an attachment its body.
    #[inline]
    pub fn particle_of(&self, p: usize) -> usize {
        let n = self.n_nodes();
        if p < n {
            p
        } else {
            n + self.attachments[p - n].body
        }
    }

    /// Position \[m\] and velocity \[m/s\] of point `p` at state vector `y`
    /// (offsets from the reference, ECI axes): a node's own, an attachment's
    /// from its body's pose.
    pub fn point_state(&self, y: &[f64], p: usize) -> (Vec3, Vec3) {
        let lay = &self.layout;
        let n = self.n_nodes();
        if p < n {
            return (vec3_at(y, lay.node_r(p)), vec3_at(y, lay.node_v(p)));
        }
        let att = &self.attachments[p - n];
        let b = att.body;
        body_point(
            vec3_at(y, lay.body_r(b)),
            vec3_at(y, lay.body_v(b)),
            &rotation_from(y, lay.body_q(b)).transpose(),
            vec3_at(y, lay.body_w(b)),
            &att.p_body_m,
        )
    }

    /// Human name of a point, for messages.
    pub fn point_name(&self, p: usize) -> String {
        if p < self.n_nodes() {
            match self.node_label[p] {
                NodeLabel::Tether(k) => format!("tether bead {k}"),
                NodeLabel::Net(r, c) => format!("net knot ({r}, {c})"),
            }
        } else {
            let a = &self.attachments[p - self.n_nodes()];
            format!("{} attachment", self.bodies[a.body].name())
        }
    }

    /// Mass of body `b` at state `y` \[kg\] (from `masses`, the rigging's)
    /// and the factor its inertia carries: 1, but for a chaser that has
    /// burnt propellant.
    #[inline]
    pub fn body_mass(&self, masses: &Masses, y: &[f64], b: usize) -> (f64, f64) {
        match &self.propulsion {
            Some(p) if p.body == b => {
                let k = self
                    .layout
                    .propellant_used()
                    .expect("propulsion books its propellant");
                let m = p.wet_mass_kg - y[k].min(p.propellant_kg);
                (m, m / p.wet_mass_kg)
            }
            _ => (masses.body_kg[b], 1.0),
        }
    }

    /// Mass properties of body `b` at state `y`: [`Model::body_mass`] with
    /// the inertia scaled alike (by reference: the hot path copies nothing).
    #[inline]
    pub fn body_props(&self, masses: &Masses, y: &[f64], b: usize) -> MassProps<'_> {
        let (mass_kg, scale) = self.body_mass(masses, y, b);
        self.props_of(b, mass_kg, scale)
    }

    /// Mass properties of body `b` at mass `mass_kg` \[kg\] and inertia
    /// factor `scale` (as [`Model::body_mass`] gives them).
    #[inline]
    pub fn props_of(&self, b: usize, mass_kg: f64, scale: f64) -> MassProps<'_> {
        let body = &self.bodies[b];
        MassProps {
            mass_kg,
            scale,
            inertia_body: &body.inertia_body,
            inv_inertia_body: &body.inv_inertia_body,
        }
    }

    /// Closing winches (one per bullet with a closing ring, else 0).
    pub fn winches(&self) -> usize {
        self.closing.as_ref().map_or(0, |c| c.spans.len())
    }
}

/// A body's mass properties at one state: its mass and the compiled
/// inertia times a scale (1 but for a chaser that has burnt propellant).
#[derive(Debug, Clone, Copy)]
pub struct MassProps<'a> {
    /// Mass \[kg\].
    pub mass_kg: f64,
    /// Factor on the compiled inertia \[-\].
    pub scale: f64,
    inertia_body: &'a Mat3,
    inv_inertia_body: &'a Mat3,
}

impl MassProps<'_> {
    /// I w, body axes \[kg m^2/s\] for `w` \[rad/s\].
    #[inline]
    pub fn inertia_times(&self, w: &Vec3) -> Vec3 {
        // the branch keeps constant-mass bodies as cheap as before
        if self.scale == 1.0 {
            self.inertia_body * w
        } else {
            (self.inertia_body * w) * self.scale
        }
    }
    /// I^-1 v, body axes.
    #[inline]
    pub fn inv_inertia_times(&self, v: &Vec3) -> Vec3 {
        if self.scale == 1.0 {
            self.inv_inertia_body * v
        } else {
            (self.inv_inertia_body * v) / self.scale
        }
    }
    /// The inertia about the centre of mass, body axes \[kg m^2\].
    pub fn inertia(&self) -> Mat3 {
        self.inertia_body * self.scale
    }
    /// `f(I, I^-1)` (body axes): the compiled matrices themselves unless
    /// the mass has changed, so a loop over them carries no branch.
    #[inline]
    pub fn with_matrices<R>(&self, f: impl FnOnce(&Mat3, &Mat3) -> R) -> R {
        if self.scale == 1.0 {
            f(self.inertia_body, self.inv_inertia_body)
        } else {
            f(
                &(self.inertia_body * self.scale),
                &(self.inv_inertia_body / self.scale),
            )
        }
    }
}
