//! A body's contact shape: a compound of oriented boxes (a bus, plus
//! panels), each placed in body axes. A sphere gets one contact per box it
//! overlaps, summed: at a concave seam (panel meets bus) a node pressed
//! into both surfaces feels both normals; the summed energy is still a
//! function of the configuration, so the ledger closes.

use super::box_point::{BoxContact, sphere_box};
use super::segment_box::{segment_box, slab_gap};
use crate::math::{Mat3, Vec3};

/// One box of a compound.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OrientedBox {
    /// Box centre from the body's centre of mass, body axes \[m\]; default 0.
    pub center_body_m: Vec3,
    /// Rotation body axes -> box axes; default identity.
    pub c_body_to_box: Mat3,
    /// Half edge lengths along the box axes \[m\], > 0.
    pub half_m: Vec3,
}

/// A contact in body axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyContact {
    /// Outward unit normal, body axes.
    pub normal_body: Vec3,
    /// Surface point from the centre of mass, body axes \[m\].
    pub point_body_m: Vec3,
    /// Penetration depth > 0 \[m\].
    pub depth_m: f64,
    /// Index of the box in the compound.
    pub box_index: usize,
}

/// A union of boxes.
#[derive(Debug, Clone, PartialEq)]
pub struct Compound {
    /// The boxes; fixed once built ([`Compound::new`] derives the rest).
    pub boxes: Vec<OrientedBox>,
    /// Radius of a sphere about the centre of mass enclosing every box \[m\].
    pub bound_radius_m: f64,
    /// Per box: centred and aligned with the body (a plain cube), so the
    /// transforms are the identity; set once, not tested per point.
    plain: Vec<bool>,
    /// Per box: radius of the sphere about its centre enclosing it, |half| \[m\].
    pub box_radius_m: Vec<f64>,
    /// Largest distance of a box centre from the centre of mass \[m\].
    far_centre_m: f64,
}

impl Compound {
    /// A compound of `boxes`, with its bounding radius and plain-box flags.
    pub fn new(boxes: Vec<OrientedBox>) -> Self {
        let bound_radius_m = boxes
            .iter()
            .map(|b| b.center_body_m.norm() + b.half_m.norm())
            .fold(0.0, f64::max);
        let plain = boxes
            .iter()
            .map(|b| b.center_body_m == Vec3::zeros() && b.c_body_to_box == Mat3::identity())
            .collect();
        let box_radius_m = boxes.iter().map(|b| b.half_m.norm()).collect();
        let far_centre_m = boxes
            .iter()
            .map(|b| b.center_body_m.norm())
            .fold(0.0, f64::max);
        Self {
            boxes,
            bound_radius_m,
            plain,
            box_radius_m,
            far_centre_m,
        }
    }

    /// A single box of edge lengths `size_m` centred on the centre of mass.
    pub fn single(size_m: Vec3) -> Self {
        Self::new(vec![OrientedBox {
            center_body_m: Vec3::zeros(),
            c_body_to_box: Mat3::identity(),
            half_m: 0.5 * size_m,
        }])
    }

    /// Area of the compound's silhouette seen along unit direction
    /// `dir_body` (body axes) \[m^2\] and the centroid of that silhouette,
    /// the centre of pressure, from the centre of mass \[m\]. Each box
    /// shows A = 4 (h_y h_z |e_x| + h_x h_z |e_y| + h_x h_y |e_z|) in its own
    /// axes, centred on its centre; boxes do not shade each other.
    pub fn projected_area(&self, dir_body: &Vec3) -> (f64, Vec3) {
        let (mut area, mut moment) = (0.0, Vec3::zeros());
        for b in &self.boxes {
            let e = b.c_body_to_box * dir_body;
            let h = &b.half_m;
            let a = 4.0 * (h.y * h.z * e.x.abs() + h.x * h.z * e.y.abs() + h.x * h.y * e.z.abs());
            area += a;
            moment += a * b.center_body_m;
        }
        let centre = if area > 0.0 {
            moment / area
        } else {
            Vec3::zeros()
        };
        (area, centre)
    }

    /// Every contact of a sphere at `p_body` (body axes, from the centre of
    /// mass) \[m\] of radius `radius_m`, passed to `out`.
    #[inline]
    pub fn contacts(&self, p_body: &Vec3, radius_m: f64, out: impl FnMut(BodyContact)) {
        self.contacts_in(p_body, radius_m, ALL_BOXES, out);
    }

    /// [`Self::contacts`] with the boxes in `boxes` only.
    #[inline]
    pub fn contacts_in(
        &self,
        p_body: &Vec3,
        radius_m: f64,
        boxes: BoxMask,
        mut out: impl FnMut(BodyContact),
    ) {
        for (k, (b, &plain)) in self.boxes.iter().zip(&self.plain).enumerate() {
            if boxes & box_bit(k) == 0 {
                continue;
            }
            // a plain box skips the two identity transforms: same values up
            // to the sign of a zero
            let p_box = if plain {
                *p_body
            } else {
                b.c_body_to_box * (p_body - b.center_body_m)
            };
            if let Some(BoxContact {
                normal,
                point_m,
                depth_m,
                ..
            }) = sphere_box(&p_box, radius_m, &b.half_m)
            {
                let (normal_body, point_body_m) = if plain {
                    (normal, point_m)
                } else {
                    let back = b.c_body_to_box.transpose();
                    (back * normal, b.center_body_m + back * point_m)
                };
                out(BodyContact {
                    normal_body,
                    point_body_m,
                    depth_m,
                    box_index: k,
                });
            }
        }
    }

    /// How far any box centre moved \[m\] when the body's centre moved
    /// `d_r_m` \[m\] and its rotation ECI -> body changed by `d_c`:
    /// |(C - C_q)^T c| <= |C - C_q|_F |c| (boxes centred on the centre of
    /// mass: `d_r_m` alone).
    pub fn box_motion_m(&self, d_r_m: f64, d_c: &Mat3) -> f64 {
        let far = self.far_centre_m;
        let turn = if far > 0.0 { d_c.norm() * far } else { 0.0 };
        d_r_m + turn
    }

    /// A lower bound on the distance from the segment `a_body`-`b_body`
    /// (body axes) to box `k` \[m\]: the most by which both ends lie beyond
    /// one face's plane (negative when none), and the largest end
    /// coordinate in box axes \[m\], for a rounding allowance.
    pub fn slab_gap_m(&self, k: usize, a_body: &Vec3, b_body: &Vec3) -> (f64, f64) {
        let b = &self.boxes[k];
        let qa = b.c_body_to_box * (a_body - b.center_body_m);
        let qb = b.c_body_to_box * (b_body - b.center_body_m);
        let axes = (0..3).map(|i| slab_gap(&qa, &qb, &b.half_m, i));
        axes.fold((f64::NEG_INFINITY, 0.0), |(g, m), (gap, big)| {
            (g.max(gap), m.max(big))
        })
    }

    /// Every contact of the capsule from `a_body` to `b_body` (body axes,
    /// from the centre of mass) \[m\] of radius `radius_m` with the boxes in
    /// `boxes`, passed to `out` with its place t along the segment.
    pub fn segment_contacts(
        &self,
        a_body: &Vec3,
        b_body: &Vec3,
        radius_m: f64,
        boxes: BoxMask,
        mut out: impl FnMut(f64, BodyContact),
    ) {
        for (k, (b, &plain)) in self.boxes.iter().zip(&self.plain).enumerate() {
            // a box's bounding sphere rejects most segments of a large net cheaply
            if boxes & box_bit(k) == 0
                || !segment_near(
                    a_body,
                    b_body,
                    &b.center_body_m,
                    self.box_radius_m[k] + radius_m,
                )
            {
                continue;
            }
            let to_box = |p: &Vec3| {
                if plain {
                    *p
                } else {
                    b.c_body_to_box * (p - b.center_body_m)
                }
            };
            let Some(c) = segment_box(&to_box(a_body), &to_box(b_body), radius_m, &b.half_m) else {
                continue;
            };
            let (normal_body, point_body_m) = if plain {
                (c.contact.normal, c.contact.point_m)
            } else {
                let back = b.c_body_to_box.transpose();
                (
                    back * c.contact.normal,
                    b.center_body_m + back * c.contact.point_m,
                )
            };
            out(
                c.t,
                BodyContact {
                    normal_body,
                    point_body_m,
                    depth_m: c.contact.depth_m,
                    box_index: k,
                },
            );
        }
    }
}

/// A set of a compound's boxes, bit k for box k (bit 31 for box 31 and
/// every one after it, so a set never leaves a box out).
pub type BoxMask = u32;

/// Every box.
pub const ALL_BOXES: BoxMask = BoxMask::MAX;

/// The bit of box `k` in a [`BoxMask`].
#[inline]
pub fn box_bit(k: usize) -> BoxMask {
    1 << k.min(31)
}

/// Whether the segment from `a` to `b` comes within `reach` of `centre`.
pub fn segment_near(a: &Vec3, b: &Vec3, centre: &Vec3, reach: f64) -> bool {
    let d = b - a;
    let l2 = d.norm_squared();
    let t = if l2 > 0.0 {
        ((centre - a).dot(&d) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (a + d * t - centre).norm_squared() <= reach * reach
}
