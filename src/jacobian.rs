//! Translational stiffness and damping Jacobians of the thread forces, for
//! the linearly implicit integrator ([`crate::integrators::Implicit`]).
//!
//! For a taut segment (tension law of [`crate::forces::tension`]) with unit
//! u from i to j, length l and tension T, the force on i is f_i = T u and
//!   d f_i / d x_j = k u u^T + (T / l) (I - u u^T)   (axial + geometric),
//!   d f_i / d v_j = c u u^T,
//! with d f_i / d x_i the negative (Baraff & Witkin 1998, section 4; the
//! non-symmetric term (c / l) u v^T (I - u u^T) is dropped to keep the
//! system matrix symmetric). Slack or clamped (T = 0) segments contribute
//! nothing. Attachments are approximated by their body as a translational
//! particle at its centre of mass: their rows map onto the body's particle.

use crate::forces::tension;
use crate::integrators::implicit::Jacobian;
use crate::math::{Mat3, Vec3};
use crate::step::Dynamics;

/// Stiffness block d f_i/d x_j [N/m] and damping block d f_i/d v_j [N s/m]
/// of one segment from its end separation `r_ij` [m] and relative velocity
/// `v_ij` [m/s]; `None` when the segment carries no tension.
#[inline]
pub fn segment_blocks(r_ij: Vec3, v_ij: Vec3, l0: f64, k: f64, c: f64) -> Option<(Mat3, Mat3)> {
    let (t, u, _) = tension::kelvin_voigt(r_ij, v_ij, l0, k, c);
    if t <= 0.0 {
        return None;
    }
    let l = r_ij.norm();
    let uu = u * u.transpose();
    let stiffness = k * uu + (t / l) * (Mat3::identity() - uu);
    Some((stiffness, c * uu))
}

impl Dynamics<'_> {
    /// Fill `jac` at (t, y); always available for a model.
    pub fn jacobian(&mut self, _t: f64, y: &[f64], jac: &mut Jacobian) -> bool {
        let m = self.model;
        let n = m.n_nodes();
        self.kinematics(y);
        // point -> translational particle: nodes are themselves, attachments their body
        let particle = |p: usize| {
            if p < n {
                p
            } else {
                n + m.attachments[p - n].body
            }
        };
        jac.mass_kg.clear();
        jac.mass_kg.extend_from_slice(&m.nodes.mass_kg);
        jac.mass_kg.extend(m.bodies.iter().map(|b| b.mass_kg));
        let seg = &m.segments;
        jac.pairs.clear();
        jac.stiffness.clear();
        jac.damping.clear();
        let ws = &*self.ws;
        for s in 0..seg.len() {
            let (i, j) = (seg.i[s] as usize, seg.j[s] as usize);
            jac.pairs.push((particle(i) as u32, particle(j) as u32));
            let blocks = segment_blocks(
                ws.r[j] - ws.r[i],
                ws.v[j] - ws.v[i],
                seg.l0_m[s],
                seg.k_n_m[s],
                seg.c_n_s_m[s],
            );
            let (ks, cs) = blocks.unwrap_or((Mat3::zeros(), Mat3::zeros()));
            jac.stiffness.push(ks);
            jac.damping.push(cs);
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Force on end i, the independent truth for the blocks.
    fn force_i(r_ij: Vec3, v_ij: Vec3, l0: f64, k: f64, c: f64) -> Vec3 {
        let (t, u, _) = tension::kelvin_voigt(r_ij, v_ij, l0, k, c);
        t * u
    }

    #[test]
    fn segment_blocks_match_finite_differences_of_the_force() {
        let (l0, k, c) = (1.0, 250.0, 0.0);
        let r = Vec3::new(0.9, 0.4, -0.3);
        let v = Vec3::new(0.05, -0.02, 0.01);
        let (ks, _) = segment_blocks(r, v, l0, k, c).expect("taut");
        let eps = 1e-6;
        for col in 0..3 {
            let mut dr = Vec3::zeros();
            dr[col] = eps;
            // x_j moves by dr: r_ij grows by dr
            let fd = (force_i(r + dr, v, l0, k, c) - force_i(r - dr, v, l0, k, c)) / (2.0 * eps);
            for row in 0..3 {
                assert!(
                    (fd[row] - ks[(row, col)]).abs() < 1e-6 * k,
                    "dK[{row}][{col}] fd {} vs {}",
                    fd[row],
                    ks[(row, col)]
                );
            }
        }
    }

    #[test]
    fn damping_block_matches_finite_differences_in_velocity() {
        let (l0, k, c) = (1.0, 250.0, 3.0);
        let r = Vec3::new(0.9, 0.4, -0.3);
        let v = Vec3::new(0.05, -0.02, 0.01);
        let (_, cs) = segment_blocks(r, v, l0, k, c).expect("taut");
        let eps = 1e-6;
        for col in 0..3 {
            let mut dv = Vec3::zeros();
            dv[col] = eps;
            let fd = (force_i(r, v + dv, l0, k, c) - force_i(r, v - dv, l0, k, c)) / (2.0 * eps);
            for row in 0..3 {
                assert!(
                    (fd[row] - cs[(row, col)]).abs() < 1e-6 * c,
                    "dD[{row}][{col}]"
                );
            }
        }
    }

    #[test]
    fn slack_segment_has_no_blocks() {
        assert!(segment_blocks(Vec3::new(0.5, 0.0, 0.0), Vec3::zeros(), 1.0, 100.0, 1.0).is_none());
        // taut but shortening fast enough to clamp T to zero
        assert!(
            segment_blocks(
                Vec3::new(1.01, 0.0, 0.0),
                Vec3::new(-10.0, 0.0, 0.0),
                1.0,
                100.0,
                1.0
            )
            .is_none()
        );
    }
}
