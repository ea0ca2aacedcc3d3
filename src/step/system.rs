//! What the integrators call ([`System`]): the right-hand side, the
//! stability bound, the Jacobian and the two kicks verlet applies.

use super::Dynamics;
use crate::integrators::{Jacobian, System};
use crate::math::Vec3;
use crate::model::{Layout, Stage};
use crate::profile::Lap;

/// Fixed-point iterations of the implicit rate kick: each gains a factor
/// h |w| << 1, so four reach round-off for any step verlet takes.
const RATE_KICK_ITERATIONS: usize = 4;

impl System for Dynamics<'_> {
    fn layout(&self) -> Layout {
        self.model.layout
    }

    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
        Dynamics::rhs(self, t, y, dy)
    }

    fn rhs_for_kick(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
        Dynamics::rhs_for_kick(self, t, y, dy)
    }

    fn stable_step(&mut self, t: f64, y: &[f64]) -> f64 {
        (self.ws.ref_r, self.ws.ref_v) = self.ws.ref_cache.state_at(self.reference, t);
        Dynamics::stable_step(self, y)
    }

    fn explicit_step(&mut self, _t: f64, y: &[f64]) -> f64 {
        Dynamics::explicit_step(self, y)
    }

    fn jacobian(&mut self, t: f64, y: &[f64], jac: &mut Jacobian) -> bool {
        Dynamics::jacobian(self, t, y, jac)
    }

    fn split_slow(&mut self, on: bool) -> bool {
        let any = self.model.stages.iter().any(Stage::is_slow);
        self.ws.split_slow = on && any;
        any
    }

    fn slow_split_min(&self) -> usize {
        let stages = self.model.stages.iter();
        stages.map(Stage::split_min).min().unwrap_or(usize::MAX)
    }

    fn slow_rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
        Dynamics::slow_rhs(self, t, y, dy)
    }

    fn relinearise_snapped(
        &mut self,
        dv: &[f64],
        h: f64,
        jac: &mut Jacobian,
        b: &mut [f64],
        snapped: &mut Vec<bool>,
    ) -> usize {
        snapped.resize(self.rigging.segments.len(), false);
        Dynamics::relinearise_snapped(self, dv, h, jac, b, snapped)
    }

    fn mark_snapped_to_edge(&self, dv: &[f64], h: f64, snapped: &[bool], marks: &mut [bool]) {
        Dynamics::mark_snapped_to_edge(self, dv, h, snapped, marks)
    }

    fn react_contacts(&mut self, y: &mut [f64], impulses: &[(u32, Vec3)]) {
        let records = &self.ws.contact.records;
        let masses = &self.rigging.masses;
        for &(r, dj) in impulses {
            crate::contact::kick::react(self.model, masses, self.ws, y, &records[r as usize], dj);
        }
    }

    fn kick_implicit(&mut self, y: &mut [f64], c: f64) {
        if let Some(cm) = &self.model.contact {
            let mut lap = Lap::start(self.ws.profile.is_some());
            let masses = &self.rigging.masses;
            crate::contact::kick::kick_contacts(self.model, masses, cm, self.ws, y, c);
            if let Some(p) = &mut self.ws.profile {
                p.kicks_s += lap.lap();
            }
        }
    }

    /// w1 = w0 + h/2 I^-1 (tau - w1 x I w1) by fixed point (h |w| << 1),
    /// tau from the last `rhs`: trapezoidal in the gyroscopic term.
    fn kick_rates(&mut self, y: &mut [f64], dy: &mut [f64], half_h: f64) {
        let mut lap = Lap::start(self.ws.profile.is_some());
        let lay = self.model.layout;
        for b in 0..self.model.bodies.len() {
            let o = lay.body_w(b);
            let w0 = Vec3::new(y[o], y[o + 1], y[o + 2]);
            let tau = self.ws.body_tau[b];
            if w0 == Vec3::zeros() && tau == Vec3::zeros() {
                dy[o..o + 3].fill(0.0); // at rest and unloaded: stays so
                continue;
            }
            let props = self.model.body_props(&self.rigging.masses, y, b);
            let (w1, wd) = props.with_matrices(|i, inv| {
                let mut w1 = w0;
                for _ in 0..RATE_KICK_ITERATIONS {
                    w1 = w0 + half_h * (inv * (tau - w1.cross(&(i * w1))));
                }
                // the next opening kick needs the rate derivative at w1, not at w0
                (w1, inv * (tau - w1.cross(&(i * w1))))
            });
            y[o..o + 3].copy_from_slice(w1.as_slice());
            dy[o..o + 3].copy_from_slice(wd.as_slice());
        }
        if let Some(p) = &mut self.ws.profile {
            p.kicks_s += lap.lap();
        }
    }
}
