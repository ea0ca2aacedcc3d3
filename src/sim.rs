//! The safe API that hosts drive (the CLI, the FMU adapter, tests):
//! build from a scene, set inputs, advance to a time, read outputs, save and
//! restore state. A failed step leaves the state at the last good point.

use crate::diagnostics;
use crate::forces::external::Inputs;
use crate::integrators::{self, Integrator, System, implicit::Jacobian};
use crate::model::{Layout, Model};
use crate::orbit::Reference;
use crate::outputs::{self, Outputs};
use crate::scene::{self, Overrides, Scene, SceneError};
use crate::state::State;
use crate::step::{Dynamics, Lap, StageProfile, Workspace};
use std::fmt;
use std::path::Path;

/// A numerical or usage failure while stepping.
#[derive(Debug, Clone, PartialEq)]
pub struct SimError {
    /// Time of the last good state [s].
    pub t_s: f64,
    pub message: String,
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "at t = {} s: {}", self.t_s, self.message)
    }
}

impl std::error::Error for SimError {}

impl System for Dynamics<'_> {
    fn layout(&self) -> Layout {
        self.model.layout
    }
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
        Dynamics::rhs(self, t, y, dy)
    }
    fn stable_step(&mut self, t: f64, y: &[f64]) -> f64 {
        (self.ws.ref_r, self.ws.ref_v) = self.ws.ref_cache.state_at(self.reference, t);
        Dynamics::stable_step(self, y)
    }
    fn jacobian(&mut self, t: f64, y: &[f64], jac: &mut Jacobian) -> bool {
        Dynamics::jacobian(self, t, y, jac)
    }
    fn kick_implicit(&mut self, y: &mut [f64], c: f64) {
        if let Some(cm) = &self.model.contact {
            let mut lap = Lap::start(self.ws.profile.is_some());
            crate::contact::stage::kick_friction(self.model, cm, self.ws, y, c);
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
        for (b, body) in self.model.bodies.iter().enumerate() {
            let o = lay.body_w(b);
            let w0 = crate::math::Vec3::new(y[o], y[o + 1], y[o + 2]);
            let tau = self.ws.body_tau[b];
            if w0 == crate::math::Vec3::zeros() && tau == crate::math::Vec3::zeros() {
                dy[o..o + 3].fill(0.0); // at rest and unloaded: stays so
                continue;
            }
            let mut w1 = w0;
            for _ in 0..4 {
                w1 = w0
                    + half_h
                        * (body.inv_inertia_body * (tau - w1.cross(&(body.inertia_body * w1))));
            }
            y[o..o + 3].copy_from_slice(w1.as_slice());
            // the next opening kick needs the rate derivative at w1, not at w0
            let wd = body.inv_inertia_body * (tau - w1.cross(&(body.inertia_body * w1)));
            dy[o..o + 3].copy_from_slice(wd.as_slice());
        }
        if let Some(p) = &mut self.ws.profile {
            p.kicks_s += lap.lap();
        }
    }
}

/// A running scene.
pub struct Simulation {
    model: Model,
    initial: State,
    state: State,
    ws: Workspace,
    integrator: Box<dyn Integrator + Send>,
    /// Warnings not yet collected by the host ([`Simulation::take_warnings`]).
    warnings: Vec<String>,
}

impl Simulation {
    /// Validate and compile `scene`.
    pub fn new(scene: &Scene) -> Result<Self, SceneError> {
        let (model, reference) = Model::build(scene)?;
        Ok(Self::from_model(model, reference))
    }

    /// A scene by preset name or path, with overrides applied.
    pub fn from_source(
        source: &str,
        resource_dir: Option<&Path>,
        overrides: &Overrides,
    ) -> Result<Self, SceneError> {
        let mut scene = scene::load(source, resource_dir)?;
        overrides.apply(&mut scene)?;
        Self::new(&scene)
    }

    pub fn from_model(model: Model, reference: Reference) -> Self {
        let initial = State::initial(&model, reference);
        Self {
            ws: Workspace::for_model(&model),
            integrator: integrators::for_settings(&model.integrator),
            state: initial.clone(),
            initial,
            model,
            warnings: vec![],
        }
    }

    pub fn model(&self) -> &Model {
        &self.model
    }
    pub fn state(&self) -> &State {
        &self.state
    }
    /// Time since scene start [s].
    pub fn time(&self) -> f64 {
        self.state.t_s
    }
    pub fn inputs(&self) -> &Inputs {
        &self.state.inputs
    }

    /// Warnings raised since the last call (e.g. a clamped winch command);
    /// the FMU adapter logs them.
    pub fn take_warnings(&mut self) -> Vec<String> {
        std::mem::take(&mut self.warnings)
    }

    /// Set the inputs held over the next steps; non-finite values are refused.
    /// Winch commands are reached at the end of the next communication
    /// step, reeling at constant speed through it ([`crate::closing`],
    /// "Ramp"); a command out of range is clamped and leaves a warning
    /// ([`Simulation::take_warnings`]).
    pub fn set_inputs(&mut self, inputs: Inputs) -> Result<(), SimError> {
        let named = [
            ("thrust", inputs.thrust_n),
            ("rcs.force[1]", inputs.rcs_force_body_n.x),
            ("rcs.force[2]", inputs.rcs_force_body_n.y),
            ("rcs.force[3]", inputs.rcs_force_body_n.z),
            ("control.torque[1]", inputs.control_torque_body_n_m.x),
            ("control.torque[2]", inputs.control_torque_body_n_m.y),
            ("control.torque[3]", inputs.control_torque_body_n_m.z),
        ];
        for (name, v) in named {
            if !v.is_finite() {
                return Err(SimError {
                    t_s: self.state.t_s,
                    message: format!("input {name} = {v}: must be finite"),
                });
            }
        }
        for (k, w) in inputs.winch_reeled_m.iter().enumerate() {
            if !w.is_finite() {
                return Err(SimError {
                    t_s: self.state.t_s,
                    message: format!("input winch[{}].reeled = {w}: must be finite", k + 1),
                });
            }
        }
        let previous = self.state.inputs.winch_reeled_m;
        self.state.inputs = inputs;
        if let Some(ring) = &self.model.closing {
            let (_, w) = crate::closing::targets(ring, &inputs.winch_reeled_m, &previous);
            self.warnings.extend(w);
        }
        Ok(())
    }

    /// Benchmarks: time the run by stage from now on ([`StageProfile`]),
    /// or stop and drop the figures (`false`). Off by default.
    pub fn set_stage_profile(&mut self, on: bool) {
        self.ws.profile = on.then(StageProfile::default);
    }

    /// The stage split since [`Simulation::set_stage_profile`] (`None` when off).
    pub fn stage_profile(&self) -> Option<&StageProfile> {
        self.ws.profile.as_ref()
    }

    /// Tests: find contact candidates by brute force (every point against
    /// every shape body, every node pair for self contact) instead of the
    /// bounding-sphere tree. Results are bit-identical either way.
    pub fn set_contact_brute_force(&mut self, on: bool) {
        self.ws.contact.brute_force = on;
    }

    /// Contact results of the last force evaluation.
    pub fn contact_scratch(&self) -> &crate::contact::stage::Scratch {
        &self.ws.contact
    }

    /// Back to the initial state (time 0, inputs zero).
    pub fn reset(&mut self) {
        self.state = self.initial.clone();
        crate::closing::configure(&mut self.model, &self.state.closing_reeled_m);
    }

    /// Replace the state (e.g. an FMU state restored by the host).
    pub fn set_state(&mut self, state: State) -> Result<(), SimError> {
        if state.y.len() != self.model.layout.len() {
            return Err(SimError {
                t_s: self.state.t_s,
                message: format!(
                    "state vector length {} does not match the model's {}",
                    state.y.len(),
                    self.model.layout.len()
                ),
            });
        }
        if let Some(ring) = &self.model.closing {
            let n = ring.spans.len();
            if state.closing_reeled_m.len() != n {
                return Err(SimError {
                    t_s: self.state.t_s,
                    message: format!(
                        "state has {} closing spans, the model {n}",
                        state.closing_reeled_m.len()
                    ),
                });
            }
            for (k, &s) in state.closing_reeled_m.iter().enumerate() {
                if !(s.is_finite() && ring.clamp(k, s) == (s, false)) {
                    return Err(SimError {
                        t_s: self.state.t_s,
                        message: format!(
                            "state reels closing span {k} by {s} m: expected 0..={} m",
                            ring.max_reel_m(k)
                        ),
                    });
                }
            }
        } else if !state.closing_reeled_m.is_empty() {
            return Err(SimError {
                t_s: self.state.t_s,
                message: "state has closing spans, the model has no closing ring".into(),
            });
        }
        self.state = state;
        crate::closing::configure(&mut self.model, &self.state.closing_reeled_m);
        Ok(())
    }

    /// Advance to `t_end` (> current time). On failure the state stays at the
    /// last good point and the error names the element and time.
    pub fn advance_to(&mut self, t_end: f64) -> Result<(), SimError> {
        let t0 = self.state.t_s;
        if t_end.is_nan() || t_end <= t0 || !t_end.is_finite() {
            return Err(SimError {
                t_s: t0,
                message: format!(
                    "end time {t_end} s must be finite and after the current time {t0} s"
                ),
            });
        }
        let saved = self.state.clone();
        let mut lap = Lap::start(self.ws.profile.is_some());
        self.recenter();
        let result = self.integrate_reeling(t_end);
        if let Some(p) = &mut self.ws.profile {
            p.advance_s += lap.lap();
        }
        if let Err(e) = result {
            self.state = saved;
            crate::closing::configure(&mut self.model, &self.state.closing_reeled_m);
            return Err(e);
        }
        Ok(())
    }

    /// Integrate to `t_end`, ramping the closing winches to their commands
    /// in chunks ([`crate::closing::ramp_chunks`]).
    fn integrate_reeling(&mut self, t_end: f64) -> Result<(), SimError> {
        let Some(ring) = &self.model.closing else {
            return self.integrate(t_end);
        };
        let from = self.state.closing_reeled_m.clone();
        let cmd = &self.state.inputs.winch_reeled_m;
        let (to, _) = crate::closing::targets(ring, cmd, cmd);
        let t0 = self.state.t_s;
        let chunks = crate::closing::ramp_chunks(ring, &from, &to, t_end - t0);
        if chunks == 0 {
            return self.integrate(t_end);
        }
        for c in 1..=chunks {
            let f = c as f64 / chunks as f64;
            let (reeled, t_c): (Vec<f64>, f64) = if c == chunks {
                (to.clone(), t_end)
            } else {
                let r = from.iter().zip(&to).map(|(a, b)| a + (b - a) * f);
                (r.collect(), t0 + (t_end - t0) * f)
            };
            crate::closing::reel_to(&mut self.model, &mut self.state, &reeled);
            if t_c > self.state.t_s {
                self.integrate(t_c)?;
            }
        }
        Ok(())
    }

    fn integrate(&mut self, t_end: f64) -> Result<(), SimError> {
        self.ws.contact.target_seen = false;
        self.ws.horizon_s = t_end - self.state.t_s;
        let st = &mut self.state;
        let mut dynamics = Dynamics {
            model: &self.model,
            inputs: &st.inputs,
            reference: &st.reference,
            ws: &mut self.ws,
            evals: 0,
        };
        self.integrator
            .advance(
                &mut dynamics,
                &mut st.t_s,
                &mut st.y,
                t_end,
                &mut st.solver,
                &mut st.work,
            )
            .map_err(|e| SimError {
                t_s: e.t_s,
                message: e.message,
            })?;
        diagnostics::check_finite(&self.model, &st.y).map_err(|m| SimError {
            t_s: t_end,
            message: m,
        })?;
        st.contact_impact |= self.ws.contact.target_seen;
        Ok(())
    }

    /// Move the reference orbit onto the centre of mass when it is too far.
    fn recenter(&mut self) {
        let Some(orbit) = self.model.orbit else {
            return;
        };
        let (d_cm, v_cm) = diagnostics::centre_of_mass(&self.model, &self.state.y);
        if d_cm.norm() <= orbit.recenter_distance_m {
            return;
        }
        let st = &mut self.state;
        let (r, v) = st.reference.state_at(st.t_s);
        st.reference = Reference {
            t_anchor_s: st.t_s,
            r_eci_m: r + d_cm,
            v_eci_m_s: v + v_cm,
            ..st.reference
        };
        let lay = self.model.layout;
        for p in 0..lay.n_particles() {
            for k in 0..3 {
                st.y[3 * p + k] -= d_cm[k];
                st.y[lay.vel().start + 3 * p + k] -= v_cm[k];
            }
        }
        st.recenterings += 1;
    }

    /// Outputs at the current state (one force evaluation for the tensions).
    pub fn outputs(&mut self) -> Outputs {
        self.evaluate();
        outputs::compute(&self.model, &self.state, &self.ws.tension, &self.ws.contact)
    }

    /// Segment tensions at the current state [N].
    pub fn tensions(&mut self) -> Vec<f64> {
        self.evaluate();
        self.ws.tension.clone()
    }

    /// One force evaluation at the current state, filling the workspace.
    fn evaluate(&mut self) {
        let st = &self.state;
        let mut dy = vec![0.0; st.y.len()];
        let mut dynamics = Dynamics {
            model: &self.model,
            inputs: &st.inputs,
            reference: &st.reference,
            ws: &mut self.ws,
            evals: 0,
        };
        dynamics.rhs(st.t_s, &st.y, &mut dy);
    }
}
