//! The largest stable leapfrog step for the current configuration
//! (Gershgorin bound on M^-1 K): omega_max^2 <= max_p (2 sum_s k_s) / m_p,
//! with the damping correction h < 2 (sqrt(1 + z^2) - z) / omega_max. A
//! taut segment adds its geometric stiffness T / l0; an attached point
//! uses the body's effective mass along the segment; contacts add the
//! stiffness they may reach ([`crate::contact::estimate`]).

use super::Dynamics;
use crate::contact::estimate::{BoundSums, body_pair_step, self_estimate, stiffness_estimate};
use crate::forces::tension;
use crate::math::Vec3;
use crate::profile::Lap;
use crate::workspace::BoundScratch;

/// Shortest segment direction normalised; shorter ones take the x axis.
const TINY_LENGTH_M: f64 = 1e-300;

impl Dynamics<'_> {
    /// Largest stable leapfrog step \[s\] at `y`.
    pub fn stable_step(&mut self, y: &[f64]) -> f64 {
        let mut lap = Lap::start(self.ws.profile.is_some());
        self.kinematics(y);
        let mut bs = std::mem::take(&mut self.ws.bound);
        bs.reset(self.model.n_points());
        self.thread_sums(y, &mut bs);
        self.contact_sums(y, &mut bs);
        let h = self.smallest_step(&bs).min(body_pair_step(
            self.model,
            &self.rigging.masses,
            y,
            self.ws,
        ));
        self.ws.bound = bs;
        if let Some(p) = &mut self.ws.profile {
            p.stable_step_s += lap.lap();
        }
        h
    }

    /// The largest stable step \[s\] of what the implicit scheme's Jacobian
    /// leaves out and takes explicitly, node-node and body-body contact, at
    /// `y`; infinite without them (and then nothing is evaluated).
    pub fn explicit_step(&mut self, y: &[f64]) -> f64 {
        let m = self.model;
        let self_contact = m.contact.as_ref().filter(|c| c.self_contact);
        if self_contact.is_none() && m.body_contact.is_none() {
            return f64::INFINITY;
        }
        self.kinematics(y);
        let masses = &self.rigging.masses;
        let mut h = body_pair_step(m, masses, y, self.ws);
        if let Some(cm) = self_contact {
            let mut bs = std::mem::take(&mut self.ws.bound);
            bs.reset(m.n_points());
            self.thread_sums(y, &mut bs);
            // the nodes' own contact stiffness alone: the threads are implicit
            bs.ksum.fill(0.0);
            bs.csum.fill(0.0);
            let mass = |p: usize| masses.node_kg[p];
            self_estimate(m, cm, self.ws, &mass, &mut bs.ksum, &bs.tsum);
            h = h.min(self.smallest_step(&bs));
            self.ws.bound = bs;
        }
        h
    }

    /// Per point: sums of segment stiffness, tension and damping, and the
    /// effective mass of attachments.
    fn thread_sums(&self, y: &[f64], bs: &mut BoundScratch) {
        let (m, ws) = (self.model, &*self.ws);
        let n = m.n_nodes();
        let seg = &self.rigging.segments;
        for s in 0..seg.len() {
            let (i, j) = (seg.i[s] as usize, seg.j[s] as usize);
            let (t, _, _) = tension::kelvin_voigt(
                ws.r[j] - ws.r[i],
                ws.v[j] - ws.v[i],
                seg.l0_m[s],
                seg.k_n_m[s],
                seg.c_n_s_m[s],
            );
            let k = seg.k_n_m[s] + t / seg.l0_m[s];
            for (p, q) in [(i, j), (j, i)] {
                bs.ksum[p] += k;
                bs.tsum[p] += t;
                bs.csum[p] += seg.c_n_s_m[s];
                if p >= n {
                    bs.meff[p] = bs.meff[p].min(self.effective_mass(y, p, q));
                }
            }
        }
    }

    /// Mass of attachment point `p`'s body along the direction to `q` \[kg\]:
    /// 1 / (1/m + (a x u) . I^-1 (a x u)).
    fn effective_mass(&self, y: &[f64], p: usize, q: usize) -> f64 {
        let (m, ws) = (self.model, &*self.ws);
        let att = &m.attachments[p - m.n_nodes()];
        let props = m.body_props(&self.rigging.masses, y, att.body);
        let m_b = props.mass_kg;
        let u = (ws.r[q] - ws.r[p])
            .try_normalize(TINY_LENGTH_M)
            .unwrap_or(Vec3::x());
        let ub = ws.body_c[att.body] * u;
        let arm = att.p_body_m.cross(&ub);
        let inv = 1.0 / m_b + arm.dot(&props.inv_inertia_times(&arm));
        1.0 / inv
    }

    /// Contact normal stiffness, estimated ahead (the contact damping and
    /// friction are implicit in verlet); attachments' effective masses capped by their body's mass.
    fn contact_sums(&self, y: &[f64], bs: &mut BoundScratch) {
        let m = self.model;
        let Some(cm) = &m.contact else { return };
        let n = m.n_nodes();
        let masses = &self.rigging.masses;
        let BoundScratch {
            ksum,
            meff,
            tsum,
            depth,
            cand,
            ..
        } = bs;
        let mass = |p: usize| {
            if p < n {
                masses.node_kg[p]
            } else {
                meff[p].min(m.body_mass(masses, y, m.attachments[p - n].body).0)
            }
        };
        let sums = BoundSums {
            ksum,
            tsum,
            depth,
            cand,
        };
        stiffness_estimate(m, cm, y, self.ws, &mass, sums);
        for (me, att) in meff[n..].iter_mut().zip(&m.attachments) {
            *me = me.min(m.body_mass(masses, y, att.body).0);
        }
    }

    /// The bound over the points with any stiffness \[s\].
    fn smallest_step(&self, bs: &BoundScratch) -> f64 {
        let m = self.model;
        let n = m.n_nodes();
        let mut h = f64::INFINITY;
        for p in 0..m.n_points() {
            if bs.ksum[p] == 0.0 {
                continue;
            }
            let mass = if p < n {
                self.rigging.masses.node_kg[p]
            } else {
                bs.meff[p]
            };
            let w2 = 2.0 * bs.ksum[p] / mass;
            let w = w2.sqrt();
            let zeta = bs.csum[p] / (mass * w); // 2 * c_total / (2 m w)
            h = h.min(2.0 * ((1.0 + zeta * zeta).sqrt() - zeta) / w);
        }
        h
    }
}
