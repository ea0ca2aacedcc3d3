//! The model's elements as flat arrays (nodes, segments) and small structs
//! (attachments, bodies), and the two arrays a closing winch changes at
//! run time: the segment laws and the lumped masses ([`Rigging`]).

use crate::math::{Mat3, Vec3};

/// What a free node stands for (for error messages and outputs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NodeLabel {
    /// Tether bead, counted from the `from` end (bead 1 is next to it).
    Tether(u32),
    /// Net knot at (row, col) of a planar net, (ring, meridian) of a 3-D
    /// one (the apex: (rings, 0)).
    Net(u32, u32),
}

/// Which part a segment belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SegmentKind {
    /// A tether segment.
    Tether,
    /// A thread along the net's border (the mouth).
    NetPerimeter,
    /// A thread of a planar net's central row or column (its medians), or
    /// of a 3-D net's meridians (the ribs from the apex to the mouth).
    NetMedian,
    /// Any other net thread.
    NetOther,
    /// Closing ring along the mouth ([`super::ring`]).
    Closing,
}

/// Kelvin-Voigt thread segments between two points (flat arrays, one entry per segment).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Segments {
    /// First end point index.
    pub i: Vec<u32>,
    /// Second end point index.
    pub j: Vec<u32>,
    /// Nominal (unstretched) length \[m\].
    pub l0_m: Vec<f64>,
    /// Axial stiffness k = E A / l0 \[N/m\].
    pub k_n_m: Vec<f64>,
    /// Damping coefficient c \[N s/m\].
    pub c_n_s_m: Vec<f64>,
    /// The part each segment belongs to.
    pub kind: Vec<SegmentKind>,
}

impl Segments {
    /// Number of segments.
    pub fn len(&self) -> usize {
        self.i.len()
    }
    /// No segment at all.
    pub fn is_empty(&self) -> bool {
        self.i.is_empty()
    }
}

/// Lumped masses of the translational particles, in the layout's
/// numbering: the free nodes, then the bodies.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Masses {
    /// Free node mass: half of each adjacent segment plus its knot share \[kg\].
    pub node_kg: Vec<f64>,
    /// 1 / `node_kg` \[1/kg\].
    pub node_inv_kg: Vec<f64>,
    /// Body mass, including the thread mass lumped on its attachment points \[kg\].
    pub body_kg: Vec<f64>,
}

impl Masses {
    /// Mass of layout particle `q` (nodes first, then bodies) \[kg\].
    #[inline]
    pub fn particle_kg(&self, q: usize) -> f64 {
        let n = self.node_kg.len();
        if q < n {
            self.node_kg[q]
        } else {
            self.body_kg[q - n]
        }
    }

    /// Set the mass of layout particle `q` \[kg\] (a node's inverse too).
    pub fn set_particle_kg(&mut self, q: usize, mass_kg: f64) {
        let n = self.node_kg.len();
        if q < n {
            self.node_kg[q] = mass_kg;
            self.node_inv_kg[q] = 1.0 / mass_kg;
        } else {
            self.body_kg[q - n] = mass_kg;
        }
    }

    /// Total mass of the system \[kg\].
    pub fn total_kg(&self) -> f64 {
        self.node_kg.iter().sum::<f64>() + self.body_kg.iter().sum::<f64>()
    }
}

/// The values a closing winch changes: every segment's law and every
/// lumped mass. The model holds them at zero reel-in; a running
/// simulation holds its own, derived from the reeled lengths alone
/// ([`super::ring::ClosingRing::configure`]).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Rigging {
    /// All segments, the ring's slots included.
    pub segments: Segments,
    /// All lumped masses.
    pub masses: Masses,
}

/// A point fixed to a rigid body.
#[derive(Debug, Clone, Copy)]
pub struct Attachment {
    /// Index of the body it is fixed to.
    pub body: usize,
    /// Position on the body from its centre of mass, body axes \[m\].
    pub p_body_m: Vec3,
}

/// Role of a rigid body.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BodyRole {
    /// The spacecraft that shoots the net and tows.
    Chaser,
    /// The debris.
    Target,
    /// A bullet, numbered in scene order from 0.
    Bullet(u32),
}

/// A rigid body (chaser, target, bullet); its mass is in [`Masses`].
#[derive(Debug, Clone)]
pub struct Body {
    /// What the body is.
    pub role: BodyRole,
    /// Inertia about the centre of mass, body axes \[kg m^2\].
    pub inertia_body: Mat3,
    /// Its inverse \[1/(kg m^2)\].
    pub inv_inertia_body: Mat3,
    /// Box edge lengths \[m\] (bullets: zero).
    pub size_m: Vec3,
    /// Its boxes as the scene gives them (`[[target.box]]`, default one box
    /// of `size_m`; bullets: none), for pictures; the effects keep their own.
    pub shape: crate::contact::compound::Compound,
    /// Unit main-thrust direction, body axes (chaser).
    pub thrust_axis_body: Vec3,
}

impl Body {
    /// The body's name in messages and variable names: `chaser`, `target`, `bullet[k]` (1-based).
    pub fn name(&self) -> String {
        match self.role {
            BodyRole::Chaser => "chaser".into(),
            BodyRole::Target => "target".into(),
            BodyRole::Bullet(k) => format!("bullet[{}]", k + 1),
        }
    }
}
