//! Pictures of a run: the scene at one instant ([`Frame`]: knots, threads,
//! boxes, contacts) in the chaser's LVLH frame, and its ParaView time
//! series ([`vtk`]). Read-only: taking a frame changes no state.

pub mod vtk;

use crate::contact::compound::Compound;
use crate::math::{Mat3, Vec3, rotation_from, vec3_at};
use crate::model::{Model, Rigging, SegmentKind};
use crate::outputs::Lvlh;
use crate::state::State;
use crate::workspace::Workspace;

/// The scene at one instant. Positions are relative to the chaser, in its
/// LVLH axes (paper's LVLH; free space or no chaser: the scene's axes).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Frame {
    /// Time \[s\].
    pub t_s: f64,
    /// Point positions \[m\]: the free nodes, then the attachment points.
    pub r_m: Vec<[f64; 3]>,
    /// Point velocities in the rotating LVLH frame \[m/s\].
    pub v_m_s: Vec<[f64; 3]>,
    /// Lumped node mass \[kg\]; attachment points 0 (their mass is the body's).
    pub mass_kg: Vec<f64>,
    /// Each segment's two point indices.
    pub segments: Vec<[u32; 2]>,
    /// Segment tension \[N\].
    pub tension_n: Vec<f64>,
    /// Segment strain, length / nominal length - 1 \[-\].
    pub strain: Vec<f64>,
    /// Segment class: [`class_code`].
    pub class: Vec<u8>,
    /// 1 where the segment carries no tension.
    pub slack: Vec<u8>,
    /// Box corners \[m\], 8 per box in VTK's hexahedron order.
    pub box_corners_m: Vec<[[f64; 3]; 8]>,
    /// Body index of each box (the model's body order).
    pub box_body: Vec<u32>,
    /// Point under each contact \[m\].
    pub contact_r_m: Vec<[f64; 3]>,
    /// Contact force on that point, normal plus friction, LVLH axes \[N\].
    pub contact_force_n: Vec<[f64; 3]>,
}

/// Segment classes as numbers: 0 tether, 1 perimeter (mouth), 2 median,
/// 3 other net thread, 4 closing ring.
pub fn class_code(kind: SegmentKind) -> u8 {
    match kind {
        SegmentKind::Tether => 0,
        SegmentKind::NetPerimeter => 1,
        SegmentKind::NetMedian => 2,
        SegmentKind::NetOther => 3,
        SegmentKind::Closing => 4,
    }
}

fn arr(v: Vec3) -> [f64; 3] {
    [v.x, v.y, v.z]
}

impl Frame {
    /// The frame of `state`, from an evaluation at it (`ws`: point
    /// kinematics, tensions and contact records).
    pub fn capture(model: &Model, rigging: &Rigging, state: &State, ws: &Workspace) -> Self {
        let view = Lvlh::of(model, state);
        let np = model.n_points();
        let mut f = Frame {
            t_s: state.t_s,
            ..Default::default()
        };
        for p in 0..np {
            let (r, v) = view.rel(ws.r[p], ws.v[p]);
            f.r_m.push(arr(r));
            f.v_m_s.push(arr(v));
            f.mass_kg
                .push(rigging.masses.node_kg.get(p).copied().unwrap_or(0.0));
        }
        f.threads(rigging, ws);
        f.boxes(model, state, &view);
        for rec in &ws.contact.records {
            let (p, q, w) = (rec.point as usize, rec.other as usize, rec.w_other);
            let r = (1.0 - w) * ws.r[p] + w * ws.r[q];
            f.contact_r_m.push(arr(view.rel(r, Vec3::zeros()).0));
            let force = rec.f_n * rec.normal_eci + rec.f_t_eci;
            f.contact_force_n.push(arr(view.axes(force)));
        }
        f
    }

    fn threads(&mut self, rigging: &Rigging, ws: &Workspace) {
        let s = &rigging.segments;
        for k in 0..s.len() {
            let (i, j) = (s.i[k], s.j[k]);
            let length = (ws.r[j as usize] - ws.r[i as usize]).norm();
            self.segments.push([i, j]);
            self.tension_n.push(ws.tension[k]);
            self.strain.push(length / s.l0_m[k] - 1.0);
            self.class.push(class_code(s.kind[k]));
            self.slack.push(u8::from(ws.tension[k] <= 0.0));
        }
    }

    fn boxes(&mut self, model: &Model, state: &State, view: &Lvlh) {
        let (y, lay) = (&state.y, &model.layout);
        for (b, body) in model.bodies.iter().enumerate() {
            let r = vec3_at(y, lay.body_r(b));
            let c_body_to_eci = rotation_from(y, lay.body_q(b)).transpose();
            for corners in box_corners_body(&body.shape) {
                let to_view = |p: Vec3| arr(view.rel(r + c_body_to_eci * p, Vec3::zeros()).0);
                self.box_corners_m.push(corners.map(to_view));
                self.box_body.push(b as u32);
            }
        }
    }
}

/// Each box's corners in body axes, VTK hexahedron order (the -z face
/// counter-clockwise, then the +z face).
fn box_corners_body(shape: &Compound) -> Vec<[Vec3; 8]> {
    const SIGNS: [[f64; 3]; 8] = [
        [-1.0, -1.0, -1.0],
        [1.0, -1.0, -1.0],
        [1.0, 1.0, -1.0],
        [-1.0, 1.0, -1.0],
        [-1.0, -1.0, 1.0],
        [1.0, -1.0, 1.0],
        [1.0, 1.0, 1.0],
        [-1.0, 1.0, 1.0],
    ];
    shape
        .boxes
        .iter()
        .map(|bx| {
            let c_box_to_body: Mat3 = bx.c_body_to_box.transpose();
            SIGNS.map(|s| {
                let corner_box = bx.half_m.component_mul(&Vec3::from(s));
                bx.center_body_m + c_box_to_body * corner_box
            })
        })
        .collect()
}
