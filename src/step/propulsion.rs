//! The chaser's thrusters burning propellant: mass flow
//! m_dot = |F_main| / (Isp_main g0) + sum_k |F_rcs,k| / (Isp_rcs g0) while
//! propellant lasts. The exhaust leaves at the chaser's velocity (the
//! thrust is the whole reaction) with its share of every energy term of the
//! chaser (each scales with the mass: ½ m v^2, spin ½ w.I w with I
//! proportional to m, m U, MacCullagh's term), so the ledger books
//! (m_dot / m) E_chaser as external work.

use super::Dynamics;
use crate::forces::energy;
use crate::math::{rotation_from, vec3_at};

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
        let rate = if burning {
            inputs.thrust_n.abs() / p.main_exhaust_m_s
                + inputs.rcs_force_body_n.abs().sum() / p.rcs_exhaust_m_s
        } else {
            0.0
        };
        let ws = &mut *self.ws;
        ws.propellant_rate_kg_s = rate;
        if rate == 0.0 {
            return;
        }
        let lay = &m.layout;
        let b = p.body;
        let props = m.body_props(&self.rigging.masses, y, b);
        let (mass, inertia) = (props.mass_kg, props.inertia());
        let fields = energy::Fields {
            gravity: m.effects.gravity,
            j2: m.effects.j2,
            gradient: m.effects.gravity_gradient,
            mu: self.reference.mu_m3_s2,
        };
        let body = energy::Rigid {
            mass,
            inertia: &inertia,
            c_eci_to_body: &rotation_from(y, lay.body_q(b)),
            omega_body: &vec3_at(y, lay.body_w(b)),
        };
        let r = ws.ref_r + vec3_at(y, lay.body_r(b));
        let v = ws.ref_v + vec3_at(y, lay.body_v(b));
        let (kinetic, potential) = energy::body(&body, &r, &v, &fields);
        ws.p_external -= rate / mass * (kinetic + potential);
    }
}
