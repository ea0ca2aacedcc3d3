//! The chaser's thrusters burning propellant: mass flow
//! m_dot = |F_main| / (Isp_main g0) + sum_k |F_rcs,k| / (Isp_rcs g0) while
//! propellant lasts. The exhaust leaves at the chaser's velocity (the
//! thrust is the whole reaction) with its share of every energy term of the
//! chaser (each scales with the mass: ½ m v^2, spin ½ w.I w with I
//! proportional to m, m U, MacCullagh's term), so the ledger books
//! (m_dot / m) E_chaser as external work.

use super::Dynamics;
use crate::forces::energy;

impl Dynamics<'_> {
    /// Whether the chaser's thrusters fire: always without propulsion,
    /// else while propellant is left at `y`.
    pub(super) fn burning(&self, y: &[f64]) -> bool {
        match (&self.model.propulsion, self.model.layout.propellant_used()) {
            (Some(p), Some(k)) => y[k] < p.propellant_kg,
            _ => true,
        }
    }

    /// The propellant rate of the inputs, and the energy the exhaust takes.
    pub(super) fn exhaust(&mut self, y: &[f64], burning: bool) {
        let m = self.model;
        let Some(p) = &m.propulsion else { return };
        let inputs = self.inputs;
        let rate_kg_s = if burning {
            inputs.thrust_n.abs() / p.main_exhaust_m_s
                + inputs.rcs_force_body_n.abs().sum() / p.rcs_exhaust_m_s
        } else {
            0.0
        };
        let ws = &mut *self.ws;
        ws.propellant_rate_kg_s = rate_kg_s;
        if rate_kg_s == 0.0 {
            return;
        }
        let fields = energy::Fields::of(m, self.reference.mu_m3_s2);
        let (kinetic, potential, mass) = energy::body_at(
            m,
            &self.rigging.masses,
            y,
            p.body,
            &fields,
            (ws.ref_r, ws.ref_v),
        );
        ws.p_external -= rate_kg_s / mass * (kinetic + potential);
    }
}
