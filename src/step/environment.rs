//! Stage 3's environment: aerodynamic drag ([`crate::forces::drag`]) and
//! solar radiation pressure ([`crate::forces::srp`]) on every thread
//! segment and on the boxed bodies, and the power they put in.

use super::Dynamics;
use crate::environment::atmosphere::Profile;
use crate::environment::shadow;
use crate::forces::{drag, srp};
use crate::math::{Vec3, vec3_at};
use crate::model::{Atmosphere, Layout};
use crate::workspace::Workspace;

impl Dynamics<'_> {
    /// Drag on every segment half and every body at time `t`.
    pub(super) fn drag(&mut self, t: f64, y: &[f64]) {
        let (m, ws) = (self.model, &mut *self.ws);
        let Some(dm) = &m.drag else { return };
        let profile = match &dm.atmosphere {
            Atmosphere::Exponential => Profile::Exponential,
            Atmosphere::Nrlmsise(msis) => ws.anchors.profile(msis, self.reference, t),
        };
        let (ref_r, ref_v) = (ws.ref_r, ws.ref_v);
        // altitudes to second order about a nearby point of the reference
        // orbit, densities by series about the reference's own
        let (alt, shift) = ws.altitude.around(self.reference, t, &ref_r);
        let near = profile.near(alt.altitude(&shift));
        let points =
            ws.r.iter()
                .zip(&ws.v)
                .zip(ws.drag_factor.iter_mut().zip(ws.v_flow.iter_mut()));
        for ((r, v), (factor, flow)) in points {
            let rho = near.density(alt.altitude(&(shift + r)));
            *flow = drag::flow_velocity(&(ref_r + r), &(ref_v + v));
            *factor = drag::point_factor(rho, flow, dm.thread_law);
        }
        let nodes = drag::Nodes {
            r_m: &ws.r,
            v_m_s: &ws.v,
            flow_m_s: &ws.v_flow,
            factor: &ws.drag_factor,
            ref_v_m_s: ref_v,
        };
        let power = drag::threads(
            &self.rigging.segments,
            &dm.segment_cd_d_m,
            dm.thread_law,
            &nodes,
            &mut ws.f,
        );
        ws.p_environment += power;
        for (b, shape) in &m.surfaces {
            let b = *b;
            let (d, v) = (
                vec3_at(y, m.layout.body_r(b)),
                vec3_at(y, m.layout.body_v(b)),
            );
            let flow = drag::flow_velocity(&(ref_r + d), &(ref_v + v));
            let rho = near.density(alt.altitude(&(shift + d)));
            if m.roles.chaser == Some(b) {
                ws.met.density_kg_m3 = rho;
            }
            let (f, tau) = drag::body(rho, dm.cd_bodies, &flow, &ws.body_c[b], shape);
            push_body(ws, &m.layout, b, (f, tau), y);
        }
    }

    /// Solar pressure on every segment and every body at time `t`; the
    /// Sun's direction and the shadow are taken at the reference point.
    pub(super) fn srp(&mut self, t: f64, y: &[f64]) {
        let (m, ws) = (self.model, &mut *self.ws);
        let Some(sm) = &m.srp else { return };
        let r_sun = ws.sun.position_at(sm.epoch.days_since_j2000(0.0), t);
        let lit = shadow::sunlit_fraction(&ws.ref_r, &r_sun);
        ws.met.sunlit = lit;
        if lit == 0.0 {
            return;
        }
        let to_sun = r_sun - ws.ref_r;
        let p = srp::pressure(to_sun.norm(), lit);
        let s_hat = to_sun.normalize();
        let seg = &self.rigging.segments;
        let mut power = 0.0;
        for s in 0..seg.len() {
            if seg.k_n_m[s] == 0.0 {
                continue;
            }
            let (i, j) = (seg.i[s] as usize, seg.j[s] as usize);
            let half = 0.5 * srp::segment(p, sm.segment_cr_d_m[s], &(ws.r[j] - ws.r[i]), &s_hat);
            ws.f[i] += half;
            ws.f[j] += half;
            // both halves push alike: the power at the two nodes at once
            power += half.dot(&(2.0 * ws.ref_v + ws.v[i] + ws.v[j]));
        }
        ws.p_environment += power;
        for (b, shape) in &m.surfaces {
            let (f, tau) = srp::body(p, sm.cr_bodies, &s_hat, &ws.body_c[*b], shape);
            push_body(ws, &m.layout, *b, (f, tau), y);
        }
    }
}

impl Dynamics<'_> {
    /// The slow stages alone at `(t, y)`: the accelerations and rate
    /// derivatives of their loads (no gyroscopic term: the fast `rhs` has
    /// it) and their power, into `dy`'s velocity, rate and ledger entries.
    pub fn slow_rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
        (self.ws.ref_r, self.ws.ref_v) = self.ws.ref_cache.state_at(self.reference, t);
        self.kinematics(y);
        self.clear_loads();
        for stage in &self.model.stages {
            if stage.is_slow() {
                self.slow_stage(*stage, t, y);
            }
        }
        self.attachments();
        let (m, masses, ws) = (self.model, &self.rigging.masses, &*self.ws);
        let lay = m.layout;
        let n = m.n_nodes();
        let acc = dy[lay.node_v(0)..lay.node_v(n)].chunks_exact_mut(3);
        for ((d, f), im) in acc.zip(&ws.f[..n]).zip(&masses.node_inv_kg) {
            d.copy_from_slice((f * *im).as_slice());
        }
        for b in 0..m.bodies.len() {
            let (kg, scale) = ws.body_kg[b];
            let props = m.props_of(b, kg, scale);
            let o = lay.body_v(b);
            dy[o..o + 3].copy_from_slice((ws.body_f[b] / kg).as_slice());
            let o = lay.body_w(b);
            dy[o..o + 3].copy_from_slice(props.inv_inertia_times(&ws.body_tau[b]).as_slice());
        }
        dy[lay.ledger()].fill(0.0);
        if let Some(k) = lay.environment_work() {
            dy[k] = ws.p_environment;
        }
    }
}

/// Force `f` (ECI) and torque `tau` (body axes) on body `b`, and their power.
fn push_body(ws: &mut Workspace, lay: &Layout, b: usize, (f, tau): (Vec3, Vec3), y: &[f64]) {
    ws.body_f[b] += f;
    ws.body_tau[b] += tau;
    let v_abs = ws.ref_v + vec3_at(y, lay.body_v(b));
    ws.p_environment += f.dot(&v_abs) + tau.dot(&vec3_at(y, lay.body_w(b)));
}
