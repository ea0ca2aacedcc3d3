//! The safe API that hosts drive (the CLI, the FMU adapter, tests):
//! build from a scene, set inputs, advance to a time, read outputs, save and
//! restore state. A failed step leaves the state at the last good point.

use crate::diagnostics::{self, Energy};
use crate::forces::external::Inputs;
use crate::integrators::{self, Integrator};
use crate::model::{Model, Rigging};
use crate::orbit::Reference;
use crate::outputs::{self, Outputs};
use crate::profile::{Lap, StageProfile};
use crate::scene::{self, Overrides, Scene, SceneError};
use crate::state::State;
use crate::step::Dynamics;
use crate::winch;
use crate::workspace::Workspace;
use std::fmt;
use std::path::Path;

/// A numerical or usage failure while stepping.
#[derive(Debug, Clone, PartialEq)]
pub struct SimError {
    /// Time of the last good state \[s\].
    pub t_s: f64,
    /// What went wrong, naming the element and the value.
    pub message: String,
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "at t = {} s: {}", self.t_s, self.message)
    }
}

impl std::error::Error for SimError {}

/// The state and the rigging it reels, replaced together so that neither
/// goes stale: every state that comes in (construction, reset, restore,
/// a failed step's rollback) derives its rigging from
/// `state.closing_reeled_m`, and only [`winch::reel_to`] changes both.
struct Live {
    state: State,
    /// `None` without a closing ring: the model's own rigging holds.
    rigging: Option<Rigging>,
}

impl Live {
    fn new(model: &Model, state: State) -> Self {
        let rigging = model.closing.as_ref().map(|ring| {
            let mut r = model.rigging.clone();
            ring.configure(&state.closing_reeled_m, &mut r);
            r
        });
        Self { state, rigging }
    }

    /// Segments and masses now.
    fn rigging<'a>(&'a self, model: &'a Model) -> &'a Rigging {
        self.rigging.as_ref().unwrap_or(&model.rigging)
    }
}

/// A running scene.
pub struct Simulation {
    model: Model,
    initial: State,
    live: Live,
    ws: Workspace,
    integrator: Box<dyn Integrator + Send>,
    /// Warnings not yet collected by the host ([`Simulation::take_warnings`]).
    warnings: Vec<String>,
    /// Per ring span: its physical winch stalled in the last step.
    winch_stalled: Vec<bool>,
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
        let mut scene = scene::load_with(source, resource_dir, &overrides.sets)?;
        overrides.apply(&mut scene)?;
        Self::new(&scene)
    }

    /// A simulation of an already compiled model, from its initial state.
    pub fn from_model(model: Model, reference: Reference) -> Self {
        let initial = State::initial(&model, reference);
        Self {
            ws: Workspace::for_model(&model),
            integrator: integrators::for_settings(&model.integrator),
            live: Live::new(&model, initial.clone()),
            initial,
            model,
            warnings: vec![],
            winch_stalled: vec![],
        }
    }

    /// The compiled scene.
    pub fn model(&self) -> &Model {
        &self.model
    }
    /// The current state.
    pub fn state(&self) -> &State {
        &self.live.state
    }
    /// Segments and masses now: the model's, with the closing ring as reeled.
    pub fn rigging(&self) -> &Rigging {
        self.live.rigging(&self.model)
    }
    /// Time since scene start \[s\].
    pub fn time(&self) -> f64 {
        self.live.state.t_s
    }
    /// The inputs held over the next steps.
    pub fn inputs(&self) -> &Inputs {
        &self.live.state.inputs
    }

    /// Warnings raised since the last call (e.g. a clamped winch command);
    /// the FMU adapter logs them.
    pub fn take_warnings(&mut self) -> Vec<String> {
        std::mem::take(&mut self.warnings)
    }

    /// Change the scheme (and its step, `None`: the scheme's default) from
    /// the next [`Simulation::advance_to`] on, the other settings kept: a
    /// host's phase change, such as verlet through a capture and the
    /// implicit scheme for the long tow after it. Dopri5's step memory
    /// restarts. Err names the step when it is outside [1e-9, 1000] s.
    pub fn set_integrator(
        &mut self,
        method: scene::Method,
        step_s: Option<f64>,
    ) -> Result<(), SimError> {
        let (lo, hi) = scene::STEP_RANGE_S;
        if let Some(h) = step_s
            && !(lo..=hi).contains(&h)
        {
            return Err(SimError {
                t_s: self.time(),
                message: format!("integrator step {h} s: expected a step in [{lo:e}, {hi}] s"),
            });
        }
        let settings = &mut self.model.integrator;
        settings.method = method;
        settings.step_s = step_s;
        settings.fixed_step =
            method == scene::Method::Dopri5 && settings.fixed_step && step_s.is_some();
        self.integrator = integrators::for_settings(settings);
        self.live.state.solver = Default::default();
        Ok(())
    }

    /// Set the inputs held over the next steps; non-finite values are refused.
    /// Winch commands are reached at the end of the next communication
    /// step, reeling at constant speed through it ([`crate::winch`]); a
    /// command out of range is clamped and leaves a warning
    /// ([`Simulation::take_warnings`]).
    pub fn set_inputs(&mut self, inputs: Inputs) -> Result<(), SimError> {
        let t_s = self.time();
        let refuse = |message: String| Err(SimError { t_s, message });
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
                return refuse(format!("input {name} = {v}: must be finite"));
            }
        }
        for (k, w) in inputs.winch_reeled_m.iter().enumerate() {
            if !w.is_finite() {
                return refuse(format!(
                    "input winch[{}].reeled = {w}: must be finite",
                    k + 1
                ));
            }
        }
        let previous = std::mem::replace(&mut self.live.state.inputs, inputs);
        if let Some(ring) = &self.model.closing {
            let (_, w) = winch::targets(ring, &self.live.state.inputs, &previous);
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
    pub fn contact_scratch(&self) -> &crate::contact::scratch::Scratch {
        &self.ws.contact
    }

    /// Back to the initial state (time 0, inputs zero).
    pub fn reset(&mut self) {
        self.live = Live::new(&self.model, self.initial.clone());
        self.winch_stalled.clear();
    }

    /// Replace the state (e.g. an FMU state restored by the host).
    pub fn set_state(&mut self, state: State) -> Result<(), SimError> {
        self.check_fits(&state).map_err(|message| SimError {
            t_s: self.time(),
            message,
        })?;
        self.live = Live::new(&self.model, state);
        self.winch_stalled.clear();
        Ok(())
    }

    /// Why `state` cannot be this model's, if it cannot.
    fn check_fits(&self, state: &State) -> Result<(), String> {
        let expected = self.model.layout.len();
        if state.y.len() != expected {
            return Err(format!(
                "state vector length {} does not match the model's {expected}",
                state.y.len()
            ));
        }
        if !state.t_s.is_finite() {
            return Err(format!(
                "state time {} s: expected a finite time",
                state.t_s
            ));
        }
        crate::diagnostics::check_finite(&self.model, &state.y)?;
        let reeled = &state.closing_reeled_m;
        let Some(ring) = &self.model.closing else {
            return match reeled.is_empty() {
                true => Ok(()),
                false => Err("state has closing spans, the model has no closing ring".into()),
            };
        };
        if reeled.len() != ring.spans.len() {
            return Err(format!(
                "state has {} closing spans, the model {}",
                reeled.len(),
                ring.spans.len()
            ));
        }
        for (k, &s) in reeled.iter().enumerate() {
            if !(s.is_finite() && ring.clamp(k, s) == (s, false)) {
                return Err(format!(
                    "state reels closing span {k} by {s} m: expected 0..={} m",
                    ring.max_reel_m(k)
                ));
            }
        }
        Ok(())
    }

    /// Advance to `t_end` (> current time). On failure the state stays at the
    /// last good point and the error names the element and time.
    pub fn advance_to(&mut self, t_end: f64) -> Result<(), SimError> {
        let t0 = self.time();
        if t_end.is_nan() || t_end <= t0 || !t_end.is_finite() {
            return Err(SimError {
                t_s: t0,
                message: format!(
                    "end time {t_end} s must be finite and after the current time {t0} s"
                ),
            });
        }
        let saved = self.live.state.clone();
        let mut lap = Lap::start(self.ws.profile.is_some());
        self.recenter();
        let result = self.integrate_reeling(t_end);
        if let Some(p) = &mut self.ws.profile {
            p.advance_s += lap.lap();
        }
        match &result {
            Ok(()) => self.warn_if_dry(&saved),
            Err(_) => self.live = Live::new(&self.model, saved),
        }
        result
    }

    /// A warning when this step used the chaser's last propellant.
    fn warn_if_dry(&mut self, before: &State) {
        let (Some(p), Some(k)) = (&self.model.propulsion, self.model.layout.propellant_used())
        else {
            return;
        };
        let (used0, used1) = (before.y[k], self.state().y[k]);
        if used0 < p.propellant_kg && used1 >= p.propellant_kg {
            self.warnings.push(format!(
                "chaser propellant ({} kg) used up between t = {} s and {} s: main thrust and RCS stop",
                p.propellant_kg,
                before.t_s,
                self.time()
            ));
        }
    }

    /// Integrate to `t_end`, ramping the closing winches to their commands
    /// in chunks ([`winch::ramp_chunks`]), or following them as the
    /// physical winches of `[net.closing.winch]` do ([`winch::follow`]).
    fn integrate_reeling(&mut self, t_end: f64) -> Result<(), SimError> {
        let Some(ring) = &self.model.closing else {
            return self.integrate(t_end);
        };
        let from = self.live.state.closing_reeled_m.clone();
        let cmd = &self.live.state.inputs;
        let (to, _) = winch::targets(ring, cmd, cmd);
        if let Some(act) = ring.winch {
            return self.integrate_winches(&act, &from, &to, t_end);
        }
        let t0 = self.time();
        let chunks = winch::ramp_chunks(ring, &from, &to, t_end - t0);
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
            let Live { state, rigging } = &mut self.live;
            let rigging = rigging.as_mut().expect("a ring has its rigging");
            winch::reel_to(&self.model, rigging, state, &reeled);
            if t_c > self.time() {
                self.integrate(t_c)?;
            }
        }
        Ok(())
    }

    /// The physical winches from `from` toward the setpoints `to` over the
    /// step: chunks as the ramp's for the most they can move, each chunk
    /// reeling what [`winch::follow`] allows at the drum tension of the
    /// last evaluation.
    fn integrate_winches(
        &mut self,
        act: &crate::model::WinchActuator,
        from: &[f64],
        to: &[f64],
        t_end: f64,
    ) -> Result<(), SimError> {
        let ring = self
            .model
            .closing
            .as_ref()
            .expect("winches belong to a ring");
        let t0 = self.time();
        let reach_m = act.max_speed_m_s * (t_end - t0);
        let most: Vec<f64> = from
            .iter()
            .zip(to)
            .map(|(a, b)| a + (b - a).clamp(-reach_m, reach_m))
            .collect();
        let chunks = winch::ramp_chunks(ring, from, &most, t_end - t0);
        self.winch_stalled = vec![false; ring.spans.len()];
        if chunks == 0 {
            return self.integrate(t_end);
        }
        for c in 1..=chunks {
            let t_c = if c == chunks {
                t_end
            } else {
                t0 + (t_end - t0) * c as f64 / chunks as f64
            };
            let ring = self
                .model
                .closing
                .as_ref()
                .expect("winches belong to a ring");
            let drum_n: Vec<f64> = ring
                .spans
                .iter()
                .map(|sp| {
                    self.ws
                        .tension
                        .get(sp.segments.start)
                        .copied()
                        .unwrap_or(0.0)
                })
                .collect();
            let (reeled, stalled) = winch::follow(
                act,
                ring,
                &self.live.state.closing_reeled_m,
                to,
                &drum_n,
                t_c - self.time(),
            );
            for (w, s) in self.winch_stalled.iter_mut().zip(stalled) {
                *w |= s;
            }
            let Live { state, rigging } = &mut self.live;
            let rigging = rigging.as_mut().expect("a ring has its rigging");
            winch::reel_to(&self.model, rigging, state, &reeled);
            self.integrate(t_c)?;
        }
        Ok(())
    }

    /// Whether winch `bullet` (0-based) stalled in the last step (physical
    /// winches only; a restored state clears it).
    pub fn winch_stalled(&self, bullet: usize) -> bool {
        let Some(ring) = &self.model.closing else {
            return false;
        };
        ring.spans
            .iter()
            .position(|s| s.bullet == bullet)
            .and_then(|k| self.winch_stalled.get(k).copied())
            .unwrap_or(false)
    }

    fn integrate(&mut self, t_end: f64) -> Result<(), SimError> {
        self.ws.contact.target_seen = false;
        self.ws.horizon_s = t_end - self.time();
        let Live { state: st, rigging } = &mut self.live;
        let mut dynamics = Dynamics {
            model: &self.model,
            rigging: rigging.as_ref().unwrap_or(&self.model.rigging),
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
        let masses = &self.rigging().masses;
        let (d_cm, v_cm) = diagnostics::centre_of_mass(&self.model, masses, &self.state().y);
        if d_cm.norm() <= orbit.recenter_distance_m {
            return;
        }
        let st = &mut self.live.state;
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
        let ws = &self.ws;
        let ev = outputs::Evaluated {
            tension: &ws.tension,
            contact: &ws.contact,
            met: &ws.met,
        };
        outputs::compute(&self.model, self.rigging(), self.state(), &ev)
    }

    /// The energy ledger at the current state.
    pub fn energy(&self) -> Energy {
        diagnostics::energy(&self.model, self.rigging(), self.state())
    }

    /// The scene at the current state, for pictures (one force evaluation).
    pub fn frame(&mut self) -> crate::series::Frame {
        self.evaluate();
        crate::series::Frame::capture(&self.model, self.rigging(), self.state(), &self.ws)
    }

    /// Segment tensions at the current state \[N\].
    pub fn tensions(&mut self) -> Vec<f64> {
        self.evaluate();
        self.ws.tension.clone()
    }

    /// One force evaluation at the current state, filling the workspace.
    fn evaluate(&mut self) {
        let st = &self.live.state;
        let mut dy = vec![0.0; st.y.len()];
        let mut dynamics = Dynamics {
            model: &self.model,
            rigging: self.live.rigging(&self.model),
            inputs: &st.inputs,
            reference: &st.reference,
            ws: &mut self.ws,
            evals: 0,
        };
        dynamics.rhs(st.t_s, &st.y, &mut dy);
    }
}
