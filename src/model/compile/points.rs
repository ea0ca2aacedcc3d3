//! Points before numbering: free nodes and attachments, the builder that
//! lumps thread mass onto them, and the bodies' initial states.

use super::checks::R;
use crate::math::{Quat, Vec3, quat_to_xyzw};
use crate::model::{Attachment, Body, BodyRole, Layout, Masses, NodeLabel, SegmentKind, Segments};
use crate::scene::{Material, SceneError};
use std::ops::Range;

/// Initial state of a body before it enters `y`.
pub(super) struct BodyInit {
    pub(super) r: Vec3,
    pub(super) v: Vec3,
    pub(super) q: Quat,
    pub(super) w: Vec3,
}

/// A segment end before free nodes and attachments are numbered.
#[derive(Clone, Copy)]
pub(super) enum Pt {
    Free {
        mass: f64,
        r: Vec3,
        v: Vec3,
        label: NodeLabel,
    },
    Attached {
        body: usize,
        p_body: Vec3,
    },
}

/// A segment before numbering: (end a, end b, l0 \[m\], k [N/m], c [N s/m], kind).
pub(super) type SegPre = (usize, usize, f64, f64, f64, SegmentKind);

#[derive(Default)]
pub(super) struct Builder {
    pub(super) pts: Vec<Pt>,
    pub(super) segs: Vec<SegPre>,
    /// Thread diameter of each segment \[m\], aligned with `segs`.
    pub(super) seg_diameter_m: Vec<f64>,
    pub(super) bodies: Vec<Body>,
    /// Mass of each body so far, thread lumped on its attachments included \[kg\].
    pub(super) body_mass_kg: Vec<f64>,
    pub(super) inits: Vec<BodyInit>,
}

/// c = 2 xi sqrt(m_s k) of a segment of mass `ms` \[kg\] and stiffness `k`
/// [N/m], or the material's coefficient (SPEC section 3).
pub(super) fn damping(mat: &Material, ms: f64, k: f64) -> f64 {
    match (mat.damping_ratio, mat.damping_n_s_m) {
        (Some(xi), _) => 2.0 * xi * (ms * k).sqrt(),
        (None, Some(c)) => c,
        (None, None) => 0.0,
    }
}

impl Builder {
    /// A body of `mass_kg` starting at `init`; returns its index.
    pub(super) fn add_body(&mut self, body: Body, mass_kg: f64, init: BodyInit) -> usize {
        self.bodies.push(body);
        self.body_mass_kg.push(mass_kg);
        self.inits.push(init);
        self.bodies.len() - 1
    }

    pub(super) fn add_mass(&mut self, p: usize, dm: f64) {
        match &mut self.pts[p] {
            Pt::Free { mass, .. } => *mass += dm,
            Pt::Attached { body, .. } => self.body_mass_kg[*body] += dm,
        }
    }

    /// Position and velocity of a provisional point (offsets, ECI axes).
    pub(super) fn point_state(&self, p: usize) -> (Vec3, Vec3) {
        match self.pts[p] {
            Pt::Free { r, v, .. } => (r, v),
            Pt::Attached { body, p_body } => {
                let b = &self.inits[body];
                let ct = b.q.inverse();
                (b.r + ct * p_body, b.v + ct * b.w.cross(&p_body))
            }
        }
    }

    /// A thread of `l0` between two points, with the material's k and c; lumps its mass.
    pub(super) fn thread(
        &mut self,
        a: usize,
        b: usize,
        l0: f64,
        d: f64,
        mat: &Material,
        kind: SegmentKind,
    ) {
        let area = std::f64::consts::PI * d * d / 4.0;
        let k = mat.youngs_modulus_pa * area / l0;
        let ms = mat.density_kg_m3 * area * l0;
        let c = damping(mat, ms, k);
        self.add_mass(a, 0.5 * ms);
        self.add_mass(b, 0.5 * ms);
        self.segs.push((a, b, l0, k, c, kind));
        self.seg_diameter_m.push(d);
    }
}

/// Free nodes and attachments numbered (free nodes first), segments in
/// final point indices.
pub(super) struct Numbered {
    /// Final point index of each provisional point.
    pub(super) index: Vec<u32>,
    pub(super) node_label: Vec<NodeLabel>,
    /// Node and body masses (the ring's thread comes later).
    pub(super) masses: Masses,
    /// Initial (r, v) of each free node.
    pub(super) node_state: Vec<(Vec3, Vec3)>,
    pub(super) attachments: Vec<Attachment>,
    pub(super) segments: Segments,
}

impl Builder {
    /// Number the points and check every derived value (lumped masses,
    /// k, c, body masses) is finite and positive.
    pub(super) fn number(&self, tether: &Range<usize>, closing: &Range<usize>) -> R<Numbered> {
        let mut out = Numbered {
            index: vec![0u32; self.pts.len()],
            node_label: vec![],
            masses: Masses {
                body_kg: self.body_mass_kg.clone(),
                ..Default::default()
            },
            node_state: vec![],
            attachments: vec![],
            segments: Segments::default(),
        };
        self.number_nodes(&mut out)?;
        self.number_attachments(&mut out);
        self.check_segments(tether, closing)?;
        self.check_body_masses()?;
        for &(a, b, l0, k, c, kind) in &self.segs {
            let s = &mut out.segments;
            s.i.push(out.index[a]);
            s.j.push(out.index[b]);
            s.l0_m.push(l0);
            s.k_n_m.push(k);
            s.c_n_s_m.push(c);
            s.kind.push(kind);
        }
        Ok(out)
    }

    /// Free nodes get the first point indices, in provisional order.
    fn number_nodes(&self, out: &mut Numbered) -> R<()> {
        for (p, pt) in self.pts.iter().enumerate() {
            if let Pt::Free { mass, r, v, label } = *pt {
                if !(mass > 0.0 && mass.is_finite()) {
                    let (part, what) = match label {
                        NodeLabel::Tether(k) => ("tether", format!("bead {k}")),
                        NodeLabel::Net(r, c) => ("net", format!("knot ({r}, {c})")),
                    };
                    return Err(SceneError::value(
                        part,
                        what,
                        format!(
                            "lumped mass {mass} kg must be finite and > 0: density and diameter out of range"
                        ),
                    ));
                }
                out.index[p] = out.node_label.len() as u32;
                out.masses.node_kg.push(mass);
                out.masses.node_inv_kg.push(1.0 / mass);
                out.node_label.push(label);
                out.node_state.push((r, v));
            }
        }
        Ok(())
    }

    /// Attachments follow the free nodes.
    fn number_attachments(&self, out: &mut Numbered) {
        let n_nodes = out.node_label.len();
        for (p, pt) in self.pts.iter().enumerate() {
            if let Pt::Attached { body, p_body } = *pt {
                out.index[p] = (n_nodes + out.attachments.len()) as u32;
                out.attachments.push(Attachment {
                    body,
                    p_body_m: p_body,
                });
            }
        }
    }

    /// Derived segment values overflow or underflow for extreme inputs that each passed alone.
    fn check_segments(&self, tether: &Range<usize>, closing: &Range<usize>) -> R<()> {
        for (s, &(_, _, l0, k, c, kind)) in self.segs.iter().enumerate() {
            if !(l0 > 0.0 && l0.is_finite() && k > 0.0 && k.is_finite() && c.is_finite()) {
                let (part, first) = match kind {
                    SegmentKind::Tether => ("tether", tether.start),
                    SegmentKind::Closing => ("net.closing", closing.start),
                    _ => ("net", 0),
                };
                return Err(SceneError::new(
                    part,
                    format!(
                        "segment {} gets l0 = {l0} m, k = {k} N/m, c = {c} N s/m: must be finite and > 0 \
                         (length, diameter, modulus or density out of range)",
                        s - first
                    ),
                ));
            }
        }
        Ok(())
    }

    fn check_body_masses(&self) -> R<()> {
        for (b, m) in self.bodies.iter().zip(&self.body_mass_kg) {
            if !m.is_finite() {
                let path = match b.role {
                    BodyRole::Chaser => "chaser.mass_kg".to_string(),
                    BodyRole::Target => "target.mass_kg".to_string(),
                    BodyRole::Bullet(k) => format!("bullet[{k}].mass_kg"),
                };
                return Err(SceneError::value(
                    path,
                    m,
                    "must be finite after lumping thread mass",
                ));
            }
        }
        Ok(())
    }
}

/// The initial state vector `y0` (see [`Layout`]).
pub(super) fn initial_state(
    layout: &Layout,
    node_state: &[(Vec3, Vec3)],
    inits: &[BodyInit],
) -> R<Vec<f64>> {
    let mut y0 = vec![0.0; layout.len()];
    for (i, (r, v)) in node_state.iter().enumerate() {
        y0[layout.node_r(i)..layout.node_r(i) + 3].copy_from_slice(r.as_slice());
        y0[layout.node_v(i)..layout.node_v(i) + 3].copy_from_slice(v.as_slice());
    }
    for (b, init) in inits.iter().enumerate() {
        y0[layout.body_r(b)..layout.body_r(b) + 3].copy_from_slice(init.r.as_slice());
        y0[layout.body_v(b)..layout.body_v(b) + 3].copy_from_slice(init.v.as_slice());
        let q = quat_to_xyzw(&init.q);
        y0[layout.body_q(b)..layout.body_q(b) + 4].copy_from_slice(&q);
        y0[layout.body_w(b)..layout.body_w(b) + 3].copy_from_slice(init.w.as_slice());
    }
    if let Some(i) = y0.iter().position(|x| !x.is_finite()) {
        return Err(SceneError::value(
            "scene",
            format!("initial state entry {i} = {}", y0[i]),
            "positions or velocities too large to represent",
        ));
    }
    Ok(y0)
}
