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
//!
//! Contacts of the last evaluation ([`crate::contact::stage`]), on the
//! point's particle with the body's surface moving as given: with normal n,
//! depth x, rate x_dot and slip s = v_t t (t unit) in the tangent plane
//! (projector P = I - n n^T),
//!   -d f / d x = (d F_n / d x) n n^T = 1.5 x^0.5 (k_c + lambda x_dot) n n^T,
//!   -d f / d v = lambda x^1.5 n n^T
//!               + mu F_n (g'(v_t) t t^T + g(v_t) / v_t (P - t t^T)),
//! the friction part the derivative of eq. 12, F_t = -mu F_n g(v_t) t
//! (g / v_t -> g'(0) = 2 / v_s in every tangent direction at v_t = 0). The
//! terms coupling friction to the depth (through F_n) are dropped, as the
//! non-symmetric thread term is. Clamped contacts (F_n = 0) add nothing.

use super::Dynamics;
use crate::contact::{friction, hunt_crossley};
use crate::forces::tension;
use crate::integrators::{ContactBlock, Jacobian};
use crate::math::{Mat3, Vec3};
use crate::model::ContactModel;

/// Stiffness block d f_i/d x_j [N/m] and damping block d f_i/d v_j [N s/m]
/// of one segment from its end separation `r_ij` \[m\] and relative velocity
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

/// The axial blocks (k u u^T, c u u^T) of a segment carrying no tension
/// whose unclamped Kelvin-Voigt force, k (l - l0) + c l_dot \[N\] (negative
/// when slack or shortening), lies within `near_taut_n` of zero: the force
/// those blocks add over a step is that law's linear change from zero, so
/// it errs from the law (exact once taut) by at most `near_taut_n`.
fn near_taut_blocks(
    r_ij: Vec3,
    v_ij: Vec3,
    l0: f64,
    (k, c): (f64, f64),
    near_taut_n: f64,
) -> Option<(Mat3, Mat3)> {
    let (unclamped_n, u) = unclamped_law(r_ij, v_ij, l0, (k, c))?;
    if unclamped_n.abs() >= near_taut_n {
        return None;
    }
    let uu = u * u.transpose();
    Some((k * uu, c * uu))
}

/// The largest of the last evaluation's thread tensions `tension` \[N\]:
/// the scale of the near-taut, snap and edge allowances.
fn largest_tension_n(tension: &[f64]) -> f64 {
    tension.iter().fold(0.0f64, |a, &t| a.max(t))
}

/// The Kelvin-Voigt law without its clamp, k (l - l0) + c l_dot \[N\], and
/// the unit vector from i to j; None for coincident ends.
fn unclamped_law(r_ij: Vec3, v_ij: Vec3, l0: f64, (k, c): (f64, f64)) -> Option<(f64, Vec3)> {
    let l = r_ij.norm();
    if l == 0.0 {
        return None;
    }
    let u = r_ij / l;
    Some((k * (l - l0) + c * v_ij.dot(&u), u))
}

/// A segment's blocks in the first linearisation: the taut ones, else the
/// near-taut ones within `allowances_n` (`(near_taut_n, snapped_n)` \[N\]:
/// the second for a thread `snapped` to the edge of taut earlier in the
/// call); a marked thread gone slack beyond its allowance has left the
/// edge and loses the mark.
fn thread_blocks(
    r_ij: Vec3,
    v_ij: Vec3,
    l0: f64,
    (k, c): (f64, f64),
    (near_taut_n, snapped_n): (f64, f64),
    snapped: &mut bool,
) -> Option<(Mat3, Mat3)> {
    let allowance_n = if *snapped { snapped_n } else { near_taut_n };
    let blocks = segment_blocks(r_ij, v_ij, l0, k, c)
        .or_else(|| near_taut_blocks(r_ij, v_ij, l0, (k, c), allowance_n));
    *snapped &= blocks.is_some();
    blocks
}

/// A thread without tension whose unclamped Kelvin-Voigt force,
/// k (l - l0) + c l_dot, is within this fraction of the largest thread
/// tension of the last evaluation takes the taut axial blocks in the
/// Jacobian ([`Dynamics::jacobian`]).
pub const NEAR_TAUT_TENSION_FRACTION: f64 = 0.01;

/// The allowance of [`NEAR_TAUT_TENSION_FRACTION`] for a thread that
/// snapped taut in an earlier step of the same call and whose law at that
/// step's end was within this fraction of zero
/// ([`Jacobian::snapped_to_edge`]). Why: a thread resting at the edge of
/// taut under no load, slack by a few micrometres (1-3% of the largest
/// tension in the IOD tow), flies free in the first solve, snaps, and the
/// pass leaves it a hair slack again, every other step, each time at the
/// cost of an update of the factor; what the pass gives it is the taut
/// blocks' solution anyway. Other threads keep the tighter allowance:
/// taut blocks on a slack thread resist its ends' parting too (at 5% for
/// every thread the IOD tow's ensemble |h| fell by 3.3 standard errors;
/// at 5% for every snapped one, the peak tension of captures under the
/// implicit scheme throughout by 1.7).
pub const SNAPPED_TENSION_FRACTION: f64 = 0.05;

/// The predicted tension, as a fraction of the largest thread tension at
/// the step's start, above which a thread snapping taut within a linearly
/// implicit step is linearised at the step's end
/// ([`Dynamics::relinearise_snapped`]).
pub const SNAP_TENSION_FRACTION: f64 = 0.1;

impl Dynamics<'_> {
    /// Fill `jac` at (t, y); always available for a model.
    pub fn jacobian(&mut self, _t: f64, y: &[f64], jac: &mut Jacobian) -> bool {
        self.kinematics(y);
        let masses = &self.rigging.masses;
        jac.mass_kg.clear();
        jac.mass_kg.extend_from_slice(&masses.node_kg);
        let m = self.model;
        jac.mass_kg
            .extend((0..m.bodies.len()).map(|b| m.body_mass(masses, y, b).0));
        self.segment_jacobian(jac);
        self.contact_jacobian(jac);
        true
    }

    /// One pair of blocks per segment in segment order: zero without
    /// tension, the taut axial ones when its unclamped law is within
    /// [`NEAR_TAUT_TENSION_FRACTION`] of the largest tension of the last
    /// evaluation ([`near_taut_blocks`]), or within
    /// [`SNAPPED_TENSION_FRACTION`] for a thread marked in
    /// [`Jacobian::snapped_to_edge`] ([`thread_blocks`]). Why: under a light load a thread
    /// rests at the edge of taut; with zero blocks it flies free for a
    /// step, snaps taut (a Newton pass, [`Dynamics::relinearise_snapped`])
    /// and ends a hair slack again, every other step. Any Jacobian keeps
    /// the linearly implicit step consistent (the force at the start is
    /// exact); this one errs by at most that fraction of the tension.
    fn segment_jacobian(&self, jac: &mut Jacobian) {
        let m = self.model;
        let seg = &self.rigging.segments;
        jac.pairs.clear();
        jac.stiffness.clear();
        jac.damping.clear();
        let ws = &*self.ws;
        let largest_n = largest_tension_n(&ws.tension);
        let near_taut_n = NEAR_TAUT_TENSION_FRACTION * largest_n;
        let allowances_n = (near_taut_n, SNAPPED_TENSION_FRACTION * largest_n);
        jac.snapped_to_edge.resize(seg.len(), false);
        for s in 0..seg.len() {
            let (i, j) = (seg.i[s] as usize, seg.j[s] as usize);
            jac.pairs
                .push((m.particle_of(i) as u32, m.particle_of(j) as u32));
            let (r_ij, l0, k, c) = (ws.r[j] - ws.r[i], seg.l0_m[s], seg.k_n_m[s], seg.c_n_s_m[s]);
            let v_ij = ws.v[j] - ws.v[i];
            let snapped = &mut jac.snapped_to_edge[s];
            let blocks = thread_blocks(r_ij, v_ij, l0, (k, c), allowances_n, snapped);
            let (ks, cs) = blocks.unwrap_or((Mat3::zeros(), Mat3::zeros()));
            jac.stiffness.push(ks);
            jac.damping.push(cs);
        }
    }

    /// Newton for the threads that snap taut within a step: each segment
    /// slack in `jac` but taut at the step's predicted end (ends moved by
    /// h (v + dv), velocities v + dv, `dv` per particle), with a tension
    /// there above [`SNAP_TENSION_FRACTION`] of the largest in the last
    /// evaluation, is flagged in `snapped`; every flagged one is
    /// linearised at that prediction: its blocks into `jac`, and
    /// h f_p - (h^2 S_p + h C_p) (dv_b - dv_a) into `b` (f_p its force on
    /// end a there). Returns how many were newly flagged. Needs the
    /// kinematics of the step's start (the last [`Dynamics::jacobian`]).
    pub fn relinearise_snapped(
        &self,
        dv: &[f64],
        h: f64,
        jac: &mut Jacobian,
        b: &mut [f64],
        snapped: &mut [bool],
    ) -> usize {
        let (seg, ws) = (&self.rigging.segments, &*self.ws);
        // a thread creeping taut builds little tension within a step; one
        // snapping taut at speed overshoots: only those are corrected
        let largest_n = largest_tension_n(&ws.tension);
        let floor_n = SNAP_TENSION_FRACTION * largest_n;
        let mut new = 0;
        for (s, flagged) in snapped.iter_mut().enumerate() {
            // a thread taut at the start is linearised already
            if !*flagged && jac.stiffness[s] != Mat3::zeros() {
                continue;
            }
            let ((pa, pb), ddv, r_ij, v_ij) = self.predicted_end(dv, h, s);
            let (l0, k, c) = (seg.l0_m[s], seg.k_n_m[s], seg.c_n_s_m[s]);
            let (t, u, _) = tension::kelvin_voigt(r_ij, v_ij, l0, k, c);
            if !*flagged {
                if pa == pb || t <= floor_n {
                    continue;
                }
                *flagged = true;
                new += 1;
            }
            let (ks, cs) =
                segment_blocks(r_ij, v_ij, l0, k, c).unwrap_or((Mat3::zeros(), Mat3::zeros()));
            jac.stiffness[s] = ks;
            jac.damping[s] = cs;
            let f = h * t * u - (h * h * ks + h * cs) * ddv;
            for k in 0..3 {
                b[3 * pa + k] += f[k];
                b[3 * pb + k] -= f[k];
            }
        }
        new
    }

    /// Segment `s` at the end of a step of `h` \[s\] whose solution is `dv`
    /// (per particle): its particles (a, b), dv_b - dv_a, and its ends'
    /// separation and relative velocity there (ends moved by h (v + dv)).
    fn predicted_end(&self, dv: &[f64], h: f64, s: usize) -> ((usize, usize), Vec3, Vec3, Vec3) {
        let (m, seg, ws) = (self.model, &self.rigging.segments, &*self.ws);
        let at = |p: usize| Vec3::new(dv[3 * p], dv[3 * p + 1], dv[3 * p + 2]);
        let (i, j) = (seg.i[s] as usize, seg.j[s] as usize);
        let (pa, pb) = (m.particle_of(i), m.particle_of(j));
        let ddv = at(pb) - at(pa);
        let v_ij = ws.v[j] - ws.v[i] + ddv;
        let r_ij = ws.r[j] - ws.r[i] + h * v_ij;
        ((pa, pb), ddv, r_ij, v_ij)
    }

    /// Mark in `marks` the threads `snapped` in a step of `h` \[s\] whose
    /// Kelvin-Voigt law at the step's end (ends moved by h (v + dv)) lies
    /// within [`SNAPPED_TENSION_FRACTION`] of the largest tension of zero:
    /// they rest at the edge of taut. One that snapped and took up load is
    /// not marked.
    pub fn mark_snapped_to_edge(&self, dv: &[f64], h: f64, snapped: &[bool], marks: &mut [bool]) {
        let (seg, ws) = (&self.rigging.segments, &*self.ws);
        let largest_n = largest_tension_n(&ws.tension);
        let edge_n = SNAPPED_TENSION_FRACTION * largest_n;
        for (s, _) in snapped.iter().enumerate().filter(|(_, f)| **f) {
            let (_, _, r_ij, v_ij) = self.predicted_end(dv, h, s);
            let kc = (seg.k_n_m[s], seg.c_n_s_m[s]);
            let Some((law_n, _)) = unclamped_law(r_ij, v_ij, seg.l0_m[s], kc) else {
                continue;
            };
            if let Some(mark) = marks.get_mut(s) {
                *mark |= law_n.abs() < edge_n;
            }
        }
    }

    /// The contacts of the last evaluation, on their particles' diagonals.
    fn contact_jacobian(&self, jac: &mut Jacobian) {
        let (m, ws) = (self.model, &*self.ws);
        jac.contacts.clear();
        if let Some(cm) = &m.contact {
            for (r, rec) in ws.contact.records.iter().enumerate() {
                if rec.f_n <= 0.0 {
                    continue;
                }
                let (p, q, w) = (rec.point as usize, rec.other as usize, rec.w_other);
                let v_rel = if w == 0.0 {
                    ws.v[p] - rec.v_surface_eci
                } else {
                    (1.0 - w) * ws.v[p] + w * ws.v[q] - rec.v_surface_eci
                };
                let (stiffness, damping) =
                    contact_blocks(cm, rec.normal_eci, rec.depth_m, v_rel, rec.f_n);
                // a thread contact: each end's diagonal block, by its weight
                // squared (the coupling between the ends is left out)
                let ends = [(p, (1.0 - w) * (1.0 - w)), (q, w * w)];
                for &(e, s) in &ends[..if w == 0.0 { 1 } else { 2 }] {
                    jac.contacts.push(ContactBlock {
                        particle: m.particle_of(e) as u32,
                        record: r as u32,
                        stiffness: stiffness * s,
                        damping: damping * s,
                        v_rel_m_s: v_rel,
                    });
                }
            }
        }
    }
}

/// Stiffness -df/dx [N/m] and damping -df/dv [N s/m] of one point-body
/// contact with outward normal `n`, depth `x_m`, point velocity relative to
/// the surface `v_rel` and normal force `f_n` (> 0).
pub fn contact_blocks(cm: &ContactModel, n: Vec3, x_m: f64, v_rel: Vec3, f_n: f64) -> (Mat3, Mat3) {
    let nn = n * n.transpose();
    let x_dot = -n.dot(&v_rel);
    let (k_n, d_n) = hunt_crossley::tangent(x_m, x_dot.abs(), cm.k_c, cm.lambda);
    let stiffness = k_n * nn;
    let mut damping = d_n * nn;
    if cm.mu > 0.0 {
        let p = Mat3::identity() - nn;
        let slip = p * v_rel;
        let v_t = slip.norm();
        let v_s = cm.v_s_m_s;
        let g_prime = if v_t < v_s {
            2.0 / v_s * (1.0 - v_t / v_s)
        } else {
            0.0
        };
        let mu_fn = cm.mu * f_n;
        damping += if v_t > 0.0 {
            let t = slip / v_t;
            let tt = t * t.transpose();
            mu_fn * (g_prime * tt + friction::fade(v_t, v_s) / v_t * (p - tt))
        } else {
            mu_fn * g_prime * p
        };
    }
    (stiffness, damping)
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

    fn contact_model(lambda: f64, mu: f64, v_s: f64) -> ContactModel {
        ContactModel {
            threads: vec![],
            node_radius_m: 0.01,
            k_c: 500.0,
            lambda,
            alpha_s_m: 0.0,
            mu,
            v_s_m_s: v_s,
            self_contact: false,
            shapes: vec![],
            points: vec![],
            threads_end_at_points: false,
            thickest_thread_m: 0.0,
            point_thread_start: vec![],
            point_threads: vec![],
        }
    }

    /// Contact force on the point at depth `x`, normal `n`, relative velocity `v`.
    fn contact_force(cm: &ContactModel, n: Vec3, x: f64, v: Vec3) -> Vec3 {
        let (f_n, _) = hunt_crossley::normal_force(x, -n.dot(&v), cm.k_c, cm.lambda);
        let slip = v - n * n.dot(&v);
        let (f_t, _) = friction::force(&slip, cm.mu, f_n, cm.v_s_m_s);
        f_n * n + f_t
    }

    #[test]
    fn contact_blocks_match_finite_differences_of_the_contact_law() {
        let n = Vec3::new(0.3, -0.4, 0.866).normalize();
        let x = 4e-3;
        // friction without hysteresis (no F_n-slip coupling), below and above v_s
        for slip_speed in [0.3e-4, 2e-4] {
            let cm = contact_model(0.0, 0.1, 1e-4);
            let t = n.cross(&Vec3::x()).normalize();
            let v = t * slip_speed - n * 1e-3;
            let (f_n, _) = hunt_crossley::normal_force(x, -n.dot(&v), cm.k_c, cm.lambda);
            let (_, d) = contact_blocks(&cm, n, x, v, f_n);
            let eps = 1e-9;
            for col in 0..3 {
                let mut dv = Vec3::zeros();
                dv[col] = eps;
                let fd = -(contact_force(&cm, n, x, v + dv) - contact_force(&cm, n, x, v - dv))
                    / (2.0 * eps);
                for row in 0..3 {
                    let scale = cm.mu * f_n / cm.v_s_m_s;
                    assert!(
                        (fd[row] - d[(row, col)]).abs() < 1e-5 * scale,
                        "slip {slip_speed}: D[{row}][{col}] fd {} vs {}",
                        fd[row],
                        d[(row, col)]
                    );
                }
            }
        }
        // normal law with hysteresis, no friction: stiffness along n at
        // x_dot = 0 and damping lambda x^1.5
        let cm = contact_model(300.0, 0.0, 1e-4);
        let (f_n, _) = hunt_crossley::normal_force(x, 0.0, cm.k_c, cm.lambda);
        let (k, d) = contact_blocks(&cm, n, x, Vec3::zeros(), f_n);
        let eps = 1e-8;
        let fd_k = (hunt_crossley::normal_force(x + eps, 0.0, cm.k_c, 0.0).0
            - hunt_crossley::normal_force(x - eps, 0.0, cm.k_c, 0.0).0)
            / (2.0 * eps);
        assert!((n.dot(&(k * n)) - fd_k).abs() < 1e-6 * fd_k);
        let fd_d = (hunt_crossley::normal_force(x, eps, cm.k_c, cm.lambda).0
            - hunt_crossley::normal_force(x, -eps, cm.k_c, cm.lambda).0)
            / (2.0 * eps);
        assert!((n.dot(&(d * n)) - fd_d).abs() < 1e-6 * fd_d);
        // tangent directions carry no normal-law terms
        let t = n.cross(&Vec3::y()).normalize();
        assert!((k * t).norm() < 1e-9 * fd_k && (d * t).norm() < 1e-9 * fd_d);
    }

    #[test]
    fn a_thread_at_the_edge_of_taut_takes_the_axial_blocks() {
        let (l0, k, c) = (1.0, 1000.0, 2.0);
        let u = Vec3::new(0.0, 0.6, 0.8);
        // slack by 1 mm, at rest: k g = 1 N, under a 1.5 N allowance, over a 0.5 N one
        let r = u * (l0 - 1e-3);
        let (ks, cs) = near_taut_blocks(r, Vec3::zeros(), l0, (k, c), 1.5).expect("near taut");
        assert!((ks - k * u * u.transpose()).norm() < 1e-9);
        assert!((cs - c * u * u.transpose()).norm() < 1e-12);
        assert!(near_taut_blocks(r, Vec3::zeros(), l0, (k, c), 0.5).is_none());
        // the same gap closing at 0.5 m/s: the unclamped law is -2 N, over 1.5 N
        assert!(near_taut_blocks(r, -0.5 * u, l0, (k, c), 1.5).is_none());
        // stretched 1 mm but shortening at 0.6 m/s (clamped to zero): -0.2 N
        assert!(near_taut_blocks(u * (l0 + 1e-3), -0.6 * u, l0, (k, c), 0.5).is_some());
        // no allowance, or coincident ends: nothing
        assert!(near_taut_blocks(r, Vec3::zeros(), l0, (k, c), 0.0).is_none());
        assert!(near_taut_blocks(Vec3::zeros(), Vec3::zeros(), l0, (k, c), 1e9).is_none());
    }

    #[test]
    fn a_thread_that_snapped_keeps_the_taut_blocks_within_the_wider_allowance() {
        let (l0, k, c) = (1.0, 1000.0, 2.0);
        let u = Vec3::new(0.6, 0.0, -0.8);
        let allowances_n = (1.0, 5.0);
        // slack by 3 mm at rest: the unclamped law is -3 N
        let r = u * (l0 - 3e-3);
        let mut snapped = false;
        assert!(thread_blocks(r, Vec3::zeros(), l0, (k, c), allowances_n, &mut snapped).is_none());
        assert!(!snapped, "a thread that never snapped stays unmarked");
        snapped = true;
        let (ks, _) = thread_blocks(r, Vec3::zeros(), l0, (k, c), allowances_n, &mut snapped)
            .expect("within 5 N: taut blocks");
        assert!((ks - k * u * u.transpose()).norm() < 1e-9);
        assert!(snapped, "still at the edge: the mark stays");
        // taut (1 mm stretched, 1 N): the taut blocks, the mark kept
        let taut = thread_blocks(
            u * (l0 + 1e-3),
            Vec3::zeros(),
            l0,
            (k, c),
            allowances_n,
            &mut snapped,
        );
        assert!(taut.is_some() && snapped);
        // slack by 6 mm (-6 N): beyond either allowance, and the mark goes
        let far = thread_blocks(
            u * (l0 - 6e-3),
            Vec3::zeros(),
            l0,
            (k, c),
            allowances_n,
            &mut snapped,
        );
        assert!(far.is_none() && !snapped);
        // unmarked again: 3 mm slack has no blocks
        assert!(thread_blocks(r, Vec3::zeros(), l0, (k, c), allowances_n, &mut snapped).is_none());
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
