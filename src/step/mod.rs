//! One right-hand-side evaluation `dy = f(t, y)`, as ordered stages
//! (SPEC sections 2-4):
//!
//! 1. kinematics: point positions and velocities (free nodes from `y`,
//!    attachments from their body's pose) and body rotations;
//! 2. tension of every segment (always: threads are the model);
//! 3. the scene's stages, in order ([`Stage`]): gravity, J2, gravity
//!    gradient, chaser inputs, contact; a stage the scene did not ask for
//!    is not in the list and costs nothing;
//! 4. attachment forces moved onto their bodies as force and torque;
//! 5. derivatives: Newton for nodes and bodies, Euler and the quaternion
//!    kinematics for bodies, and the ledger rates.
//!
//! Beside the evaluation: the verlet stability bound ([`bound`]), the
//! Jacobian of the implicit scheme ([`jacobian`]), stage 1 in
//! `kinematics.rs` and the [`crate::integrators::System`] implementation in
//! `system.rs`.

mod bodies;
pub mod bound;
mod environment;
pub mod jacobian;
mod kinematics;
mod propulsion;
mod system;

use crate::forces::external::{Inputs, chaser_wrench};
use crate::forces::{gravity, gravity_gradient, tension};
use crate::math::{put3, quat_dot_xyzw, vec3_at};
use crate::model::{Model, Rigging, Stage};
use crate::orbit::Reference;
use crate::profile::Lap;
use crate::workspace::Workspace;

/// The model in motion: what an integrator calls.
pub struct Dynamics<'a> {
    /// The compiled scene.
    pub model: &'a Model,
    /// Segments and masses as the state reels the closing ring.
    pub rigging: &'a Rigging,
    /// Host inputs, held over the step.
    pub inputs: &'a Inputs,
    /// The reference orbit the offsets are measured from.
    pub reference: &'a Reference,
    /// Scratch buffers and caches.
    pub ws: &'a mut Workspace,
    /// Right-hand-side evaluations so far.
    pub evals: u64,
}

impl Dynamics<'_> {
    /// Evaluate `dy = f(t, y)`.
    pub fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
        self.evaluate(t, y, dy, true);
    }

    /// `rhs` without the node positions' rates (dy's entries left as
    /// they were), for a scheme that drifts them with y's own velocities.
    pub fn rhs_for_kick(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
        self.evaluate(t, y, dy, false);
    }

    /// `rhs`, with the node positions' rates when `node_rates`.
    fn evaluate(&mut self, t: f64, y: &[f64], dy: &mut [f64], node_rates: bool) {
        self.evals += 1;
        let mut lap = Lap::start(self.ws.profile.is_some());
        (self.ws.ref_r, self.ws.ref_v) = self.ws.ref_cache.state_at(self.reference, t);
        self.kinematics(y);
        let t_kin = lap.lap();
        self.clear_loads();
        self.tension();
        let t_ten = lap.lap();
        let mut t_other = 0.0;
        for stage in &self.model.stages {
            match stage {
                s if self.ws.split_slow && s.is_slow() => {}
                Stage::ChaserInputs => self.chaser_inputs(y),
                Stage::Contact => {
                    t_other += lap.lap();
                    // the stage splits its own time into broad and narrow
                    self.contact(y);
                    lap.lap();
                }
                Stage::BodyContact => self.body_contact(y),
                slow => self.slow_stage(*slow, t, y),
            }
        }
        t_other += lap.lap();
        self.attachments();
        self.derivatives(y, dy, node_rates);
        if let Some(p) = &mut self.ws.profile {
            p.rhs_calls += 1;
            p.kinematics_s += t_kin;
            p.tension_s += t_ten;
            p.other_stages_s += t_other;
            p.derivatives_s += lap.lap();
        }
    }

    /// One of the [`Stage::is_slow`] stages (a fast one does nothing here):
    /// `rhs` calls it for them unless verlet has split them off, `slow_rhs` then.
    #[inline]
    fn slow_stage(&mut self, stage: Stage, t: f64, y: &[f64]) {
        match stage {
            Stage::Gravity => self.gravity(y),
            Stage::J2 => self.j2(y),
            Stage::GravityGradient => self.gravity_gradient(y),
            Stage::Drag => self.drag(t, y),
            Stage::Srp => self.srp(t, y),
            Stage::ChaserInputs | Stage::Contact | Stage::BodyContact => {}
        }
    }

    /// Zero the force, torque and power accumulators.
    fn clear_loads(&mut self) {
        let ws = &mut *self.ws;
        ws.f.iter_mut()
            .for_each(|f| *f = crate::math::Vec3::zeros());
        ws.body_f
            .iter_mut()
            .for_each(|f| *f = crate::math::Vec3::zeros());
        ws.body_tau
            .iter_mut()
            .for_each(|f| *f = crate::math::Vec3::zeros());
        ws.p_external = 0.0;
        ws.p_environment = 0.0;
    }

    /// Stage 2: every thread segment.
    fn tension(&mut self) {
        let ws = &mut *self.ws;
        ws.p_dissipated = tension::apply(
            &self.rigging.segments,
            &ws.r,
            &ws.v,
            &mut ws.f,
            &mut ws.tension,
        );
    }

    /// Point-mass gravity difference to the reference orbit on nodes and bodies.
    fn gravity(&mut self, y: &[f64]) {
        let (m, masses, ws) = (self.model, &self.rigging.masses, &mut *self.ws);
        let n = m.n_nodes();
        let field = gravity::PointMassField::new(&ws.ref_r, self.reference.mu_m3_s2);
        field.add_forces(&ws.r[..n], &masses.node_kg, &mut ws.f[..n]);
        for b in 0..m.bodies.len() {
            let d = vec3_at(y, m.layout.body_r(b));
            ws.body_f[b] += ws.body_kg[b].0 * field.difference(&d);
        }
    }

    /// J2 at every node's and body's absolute position.
    fn j2(&mut self, y: &[f64]) {
        let (m, masses, ws) = (self.model, &self.rigging.masses, &mut *self.ws);
        let mu = self.reference.mu_m3_s2;
        for i in 0..m.n_nodes() {
            ws.f[i] += masses.node_kg[i] * gravity::j2(&(ws.ref_r + ws.r[i]), mu);
        }
        for b in 0..m.bodies.len() {
            let r = ws.ref_r + vec3_at(y, m.layout.body_r(b));
            ws.body_f[b] += ws.body_kg[b].0 * gravity::j2(&r, mu);
        }
    }

    /// Gravity-gradient torque on every body, and its force on the centre of mass.
    fn gravity_gradient(&mut self, y: &[f64]) {
        let (m, ws) = (self.model, &mut *self.ws);
        for b in 0..m.bodies.len() {
            let r = ws.ref_r + vec3_at(y, m.layout.body_r(b));
            // linear in the inertia: the compiled one, scaled after
            let (mu, inertia) = (self.reference.mu_m3_s2, &m.bodies[b].inertia_body);
            let tau = gravity_gradient::torque_body(&r, &ws.body_c[b], inertia, mu);
            let f = gravity_gradient::force_eci(&r, &ws.body_c[b], inertia, mu);
            let scale = ws.body_kg[b].1;
            ws.body_tau[b] += if scale == 1.0 { tau } else { tau * scale };
            ws.body_f[b] += if scale == 1.0 { f } else { f * scale };
        }
    }

    /// Thrust, RCS and control torque on the chaser, and their power.
    fn chaser_inputs(&mut self, y: &[f64]) {
        let (m, ws) = (self.model, &mut *self.ws);
        let Some(c) = m.roles.chaser else { return };
        let (mut f, tau) = chaser_wrench(self.inputs, &m.bodies[c].thrust_axis_body, &ws.body_c[c]);
        let burning = self.burning(y);
        if !burning {
            f = crate::math::Vec3::zeros();
        }
        let ws = &mut *self.ws;
        ws.body_f[c] += f;
        ws.body_tau[c] += tau;
        let v_abs = ws.ref_v + vec3_at(y, m.layout.body_v(c));
        ws.p_external += f.dot(&v_abs) + tau.dot(&vec3_at(y, m.layout.body_w(c)));
        if m.propulsion.is_some() {
            self.exhaust(y, burning);
        }
    }

    /// Node-body (and node-node) contact, [`crate::contact::stage`].
    fn contact(&mut self, y: &[f64]) {
        if let Some(cm) = &self.model.contact {
            crate::contact::stage::apply(self.model, cm, y, self.ws);
        }
    }

    /// Stage 4: the force on each attachment pushes its body.
    fn attachments(&mut self) {
        let (m, ws) = (self.model, &mut *self.ws);
        let n = m.n_nodes();
        for (a, att) in m.attachments.iter().enumerate() {
            let f = ws.f[n + a];
            let b = att.body;
            ws.body_f[b] += f;
            ws.body_tau[b] += att.p_body_m.cross(&(ws.body_c[b] * f));
        }
    }

    /// Stage 5: Newton for nodes and bodies, Euler and the quaternion
    /// kinematics for bodies, the ledger rates.
    fn derivatives(&mut self, y: &[f64], dy: &mut [f64], node_rates: bool) {
        let (m, masses, ws) = (self.model, &self.rigging.masses, &*self.ws);
        let lay = m.layout;
        let n = m.n_nodes();
        if node_rates {
            let rates = dy[lay.node_r(0)..lay.node_r(n)].chunks_exact_mut(3);
            for (d, v) in rates.zip(&ws.v[..n]) {
                d.copy_from_slice(v.as_slice());
            }
        }
        let acc = dy[lay.node_v(0)..lay.node_v(n)].chunks_exact_mut(3);
        for ((d, f), im) in acc.zip(&ws.f[..n]).zip(&masses.node_inv_kg) {
            d[0] = f.x * im;
            d[1] = f.y * im;
            d[2] = f.z * im;
        }
        for b in 0..m.bodies.len() {
            let (kg, scale) = ws.body_kg[b];
            let props = m.props_of(b, kg, scale);
            let w = vec3_at(y, lay.body_w(b));
            put3(dy, lay.body_r(b), vec3_at(y, lay.body_v(b)));
            put3(dy, lay.body_v(b), ws.body_f[b] / props.mass_kg);
            let o = lay.body_q(b);
            let qd = quat_dot_xyzw([y[o], y[o + 1], y[o + 2], y[o + 3]], w);
            dy[o..o + 4].copy_from_slice(&qd);
            let wd = props.with_matrices(|i, inv| inv * (ws.body_tau[b] - w.cross(&(i * w))));
            put3(dy, lay.body_w(b), wd);
        }
        dy[lay.dissipated()] = ws.p_dissipated;
        dy[lay.external_work()] = ws.p_external;
        if let Some(k) = lay.environment_work() {
            dy[k] = ws.p_environment;
        }
        if let Some(k) = lay.propellant_used() {
            dy[k] = ws.propellant_rate_kg_s;
        }
    }
}
