//! One FMU instance as a safe Rust object: parameters, inputs, the
//! simulation built at `fmi2ExitInitializationMode`, the output cache and
//! the time bookkeeping. Every method returns `Result`; the ABI layer maps
//! it to an `fmi2Status` and logs the message. No FMI pointer lives here.
//!
//! Host time t = t_start + simulation time; after a step the host time is
//! exactly `currentCommunicationPoint + h`, so the next communication point
//! matches bit for bit.

use super::fmu_state::FmuState;
use super::hash::fnv1a64;
use super::log::{Category, Logger};
use super::modes::Mode;
use super::types::fmi2Status;
use super::variables::{
    self, Causality, EnergyTerm, Input, Output, Param, Slot, Start, Var, VarType,
};
use crate::forces::external::Inputs;
use crate::outputs::Outputs;
use crate::scene::{Overrides, SceneError};
use crate::sim::Simulation;
use std::ffi::CString;
use std::path::PathBuf;

/// Host times within this relative margin (of max(|t|, 1 s)) are the same
/// communication point: hosts add step sizes in floating point.
const TIME_TOLERANCE_REL: f64 = 1e-9;

/// A failed call: the status to return and the sentence to log.
#[derive(Debug, Clone, PartialEq)]
pub struct FmiError {
    /// The status to return.
    pub status: fmi2Status,
    /// The sentence to log, naming the argument, the value and what was expected.
    pub message: String,
}

/// What every safe instance method returns.
pub type FmiResult = Result<fmi2Status, FmiError>;

/// An fmi2Error with `message`.
pub fn error(message: impl Into<String>) -> FmiError {
    FmiError {
        status: fmi2Status::Error,
        message: message.into(),
    }
}

/// Parameter values as the host set them (sentinels: 0 or -1 = the scene's).
#[derive(Debug, Clone, PartialEq)]
pub struct Params {
    /// `scene`: a preset name or a .toml path.
    pub scene: String,
    /// `SolverMethod` enumeration value, 1..=5.
    pub method: i32,
    /// `solver.rtol` (0: the scene's).
    pub rtol: f64,
    /// \[m\]
    pub atol_m: f64,
    /// \[s\]
    pub step_s: f64,
    /// \[Pa\]
    pub tether_youngs_pa: f64,
    /// `tether.damping_ratio` (-1: the scene's).
    pub tether_damping_ratio: f64,
    /// `tether.segments` (0: the scene's).
    pub tether_segments: i32,
    /// \[Pa\]
    pub net_youngs_pa: f64,
    /// `net.damping_ratio` (-1: the scene's).
    pub net_damping_ratio: f64,
}

impl Params {
    /// The start values of the variable table.
    pub fn start() -> Params {
        let mut p = Params {
            scene: String::new(),
            method: 0,
            rtol: 0.0,
            atol_m: 0.0,
            step_s: 0.0,
            tether_youngs_pa: 0.0,
            tether_damping_ratio: 0.0,
            tether_segments: 0,
            net_youngs_pa: 0.0,
            net_damping_ratio: 0.0,
        };
        for v in variables::VARIABLES {
            if let Slot::Param(slot) = v.slot {
                match v.start {
                    Start::Real(x) => *p.real_mut(slot).expect("real parameter") = x,
                    Start::Integer(i) => *p.int_mut(slot).expect("integer parameter") = i,
                    Start::String(s) => p.scene = s.to_string(),
                    Start::None => unreachable!("parameter {} without start", v.name),
                }
            }
        }
        p
    }

    fn real_mut(&mut self, p: Param) -> Option<&mut f64> {
        Some(match p {
            Param::Rtol => &mut self.rtol,
            Param::Atol => &mut self.atol_m,
            Param::Step => &mut self.step_s,
            Param::TetherYoungs => &mut self.tether_youngs_pa,
            Param::TetherDamping => &mut self.tether_damping_ratio,
            Param::NetYoungs => &mut self.net_youngs_pa,
            Param::NetDamping => &mut self.net_damping_ratio,
            Param::Scene | Param::Method | Param::TetherSegments => return None,
        })
    }

    fn real(&self, p: Param) -> Option<f64> {
        Some(match p {
            Param::Rtol => self.rtol,
            Param::Atol => self.atol_m,
            Param::Step => self.step_s,
            Param::TetherYoungs => self.tether_youngs_pa,
            Param::TetherDamping => self.tether_damping_ratio,
            Param::NetYoungs => self.net_youngs_pa,
            Param::NetDamping => self.net_damping_ratio,
            Param::Scene | Param::Method | Param::TetherSegments => return None,
        })
    }

    fn int(&self, p: Param) -> Option<i32> {
        match p {
            Param::Method => Some(self.method),
            Param::TetherSegments => Some(self.tether_segments),
            _ => None,
        }
    }

    fn int_mut(&mut self, p: Param) -> Option<&mut i32> {
        match p {
            Param::Method => Some(&mut self.method),
            Param::TetherSegments => Some(&mut self.tether_segments),
            _ => None,
        }
    }

    /// Scene overrides: 0 (or -1 for damping ratios, 1 for the method) keeps the scene's value.
    pub fn overrides(&self) -> Result<Overrides, SceneError> {
        let pos = |x: f64| (x != 0.0).then_some(x);
        let xi = |x: f64| (x != -1.0).then_some(x);
        let method = variables::method_of(self.method).ok_or_else(|| {
            SceneError::value("solver.method", self.method, variables::methods_expected())
        })?;
        let segments = match self.tether_segments {
            0 => None,
            n if n > 0 => Some(n as usize),
            n => {
                return Err(SceneError::value(
                    "tether.segments",
                    n,
                    "must be >= 1 (0 keeps the scene's)",
                ));
            }
        };
        Ok(Overrides {
            method,
            rtol: pos(self.rtol),
            atol_m: pos(self.atol_m),
            step_s: pos(self.step_s),
            safety: None,
            tether_youngs_modulus_pa: pos(self.tether_youngs_pa),
            tether_damping_ratio: xi(self.tether_damping_ratio),
            tether_segments: segments,
            net_youngs_modulus_pa: pos(self.net_youngs_pa),
            net_damping_ratio: xi(self.net_damping_ratio),
        })
    }

    /// Fingerprint of the configuration (an FMU state only fits the same one).
    pub fn hash(&self) -> u64 {
        fnv1a64(format!("{self:?}").as_bytes())
    }
}

/// Outputs cached at the last communication point.
#[derive(Debug, Clone)]
struct Snapshot {
    outputs: Outputs,
    rhs_evals: u64,
}

/// Closing winches in the model (one per bullet when the scene has a closing
/// ring); before the simulation is built, none are known.
fn winches_present(sim: Option<&Simulation>) -> usize {
    sim.map_or(0, |s| s.model().winches())
}

/// One FMU instance: parameters, inputs, the simulation once built, the output cache.
pub struct Instance {
    /// The host's logger and the categories switched on.
    pub log: Logger,
    /// Where the instance is in the FMI state machine.
    pub mode: Mode,
    resource_dir: Option<PathBuf>,
    params: Params,
    /// `params.scene` as returned by `fmi2GetString`.
    scene_c: CString,
    inputs: Inputs,
    t_start_s: f64,
    t_stop_s: Option<f64>,
    t_host_s: f64,
    sim: Option<Simulation>,
    cache: Option<Snapshot>,
    /// A warning was logged while applying inputs (a clamped winch): the
    /// step that applied them returns fmi2Warning.
    warned: bool,
    /// Bit k: the absent-winch warning for winch k was given.
    winch_warned: u8,
}

/// The inputs at their start values: every winch input present, at 0.
fn start_inputs() -> Inputs {
    Inputs {
        winch_reeled_m: vec![0.0; variables::WINCH_INPUTS],
        ..Default::default()
    }
}

impl Instance {
    /// A new instance logging through `log`, its resources at `resource_dir`.
    pub fn new(log: Logger, resource_dir: Option<PathBuf>) -> Self {
        let params = Params::start();
        Self {
            log,
            mode: Mode::Instantiated,
            resource_dir,
            scene_c: CString::new(params.scene.clone()).unwrap_or_default(),
            params,
            inputs: start_inputs(),
            t_start_s: 0.0,
            t_stop_s: None,
            t_host_s: 0.0,
            sim: None,
            cache: None,
            warned: false,
            winch_warned: 0,
        }
    }

    /// Back to the just-instantiated state: time, parameters, inputs (the
    /// logger settings and the resource directory stay).
    pub fn reset(&mut self) -> FmiResult {
        let params = Params::start();
        self.mode = Mode::Instantiated;
        self.scene_c = CString::new(params.scene.clone()).unwrap_or_default();
        self.params = params;
        self.inputs = start_inputs();
        (self.t_start_s, self.t_stop_s, self.t_host_s) = (0.0, None, 0.0);
        self.invalidate();
        self.winch_warned = 0;
        self.event("reset to the instantiated state");
        Ok(fmi2Status::OK)
    }

    fn event(&self, msg: &str) {
        self.log.log(fmi2Status::OK, Category::Events, msg);
    }

    /// `fmi2SetupExperiment`: the experiment's start and optional stop time \[s\].
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_s: f64,
        stop_s: Option<f64>,
    ) -> FmiResult {
        if !start_s.is_finite() {
            return Err(error(format!(
                "startTime = {start_s}: expected a finite time"
            )));
        }
        if let Some(stop) = stop_s
            && !(stop.is_finite() && stop >= start_s)
        {
            return Err(error(format!(
                "stopTime = {stop}: expected a finite time >= startTime = {start_s}"
            )));
        }
        if let Some(tol) = tolerance {
            self.event(&format!(
                "tolerance = {tol} ignored: set solver.rtol instead"
            ));
        }
        self.t_start_s = start_s;
        self.t_host_s = start_s;
        self.t_stop_s = stop_s;
        Ok(fmi2Status::OK)
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization(&mut self) -> FmiResult {
        self.mode = Mode::InitializationMode;
        self.event("entered initialization mode");
        Ok(fmi2Status::OK)
    }

    /// Build the simulation from the parameters; on failure stay in
    /// initialization mode so the host may correct a parameter (or reset).
    pub fn exit_initialization(&mut self) -> FmiResult {
        self.ensure_sim()?;
        for k in 0..self.inputs.winch_reeled_m.len() {
            self.warn_absent_winch(k, self.inputs.winch_reeled_m[k]);
        }
        self.refresh();
        self.mode = Mode::StepComplete;
        let sim = self.sim.as_ref().expect("built");
        let m = sim.model();
        self.event(&format!(
            "scene `{}` built: {} nodes, {} segments, {} bodies, integrator {}; t = {} s",
            m.name,
            m.n_nodes(),
            m.rigging.segments.len(),
            m.bodies.len(),
            m.integrator.method.name(),
            self.t_host_s
        ));
        Ok(fmi2Status::OK)
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> FmiResult {
        self.mode = Mode::Terminated;
        self.event("terminated");
        Ok(fmi2Status::OK)
    }

    fn ensure_sim(&mut self) -> Result<&mut Simulation, FmiError> {
        if self.sim.is_none() {
            let scene = &self.params.scene;
            let built = self
                .params
                .overrides()
                .and_then(|o| Simulation::from_source(scene, self.resource_dir.as_deref(), &o))
                .map_err(|e| error(format!("cannot build scene \"{scene}\": {e}")))?;
            let winches = built.model().winches();
            if winches > variables::WINCH_INPUTS {
                return Err(error(format!(
                    "cannot build scene \"{scene}\": its closing ring has {winches} winches (one per bullet), \
                     this FMU has inputs for {} (winch[1..{}].reeled)",
                    variables::WINCH_INPUTS,
                    variables::WINCH_INPUTS
                )));
            }
            self.sim = Some(built);
            self.cache = None;
        }
        let sim = self.sim.as_mut().expect("built above");
        sim.set_inputs(self.inputs.clone())
            .map_err(|e| error(e.message))?;
        // clamped winch commands: the core clamps, the host hears of it here
        for w in sim.take_warnings() {
            self.log
                .log(fmi2Status::Warning, Category::StatusWarning, &w);
            self.warned = true;
        }
        Ok(sim)
    }

    /// Recompute the output cache (one force evaluation).
    fn refresh(&mut self) {
        if let Some(sim) = self.sim.as_mut() {
            let outputs = sim.outputs();
            self.cache = Some(Snapshot {
                outputs,
                rhs_evals: sim.state().work.rhs_evals,
            });
        }
    }

    fn snapshot(&mut self) -> Result<&Snapshot, FmiError> {
        if self.cache.is_none() {
            self.ensure_sim()?;
            self.refresh();
        }
        Ok(self.cache.as_ref().expect("refreshed"))
    }

    fn var(vr: u32, types: &[VarType], what: &str) -> Result<&'static Var, FmiError> {
        variables::by_vr(vr)
            .filter(|v| types.contains(&v.ty))
            .ok_or_else(|| {
                error(format!(
                    "value reference {vr}: expected the value reference of {what} variable"
                ))
            })
    }

    /// The Real variable `vr`.
    pub fn get_real(&mut self, vr: u32) -> Result<f64, FmiError> {
        let v = Self::var(vr, &[VarType::Real], "a Real")?;
        Ok(match v.slot {
            Slot::Param(p) => self.params.real(p).expect("real parameter"),
            Slot::Input(i) => *input_mut(&mut self.inputs, i),
            Slot::Output(o) => output_real(&self.snapshot()?.outputs, o),
        })
    }

    /// The Integer or Enumeration variable `vr`.
    pub fn get_integer(&mut self, vr: u32) -> Result<i32, FmiError> {
        let v = Self::var(
            vr,
            &[VarType::Integer, VarType::Enumeration],
            "an Integer or Enumeration",
        )?;
        Ok(match v.slot {
            Slot::Param(p) => self.params.int(p).expect("integer parameter"),
            Slot::Output(Output::ContactCount) => self.snapshot()?.outputs.contact_count,
            Slot::Output(Output::RhsEvals) => {
                self.snapshot()?.rhs_evals.min(i32::MAX as u64) as i32
            }
            s => unreachable!("integer slot {s:?}"),
        })
    }

    /// The Boolean variable `vr`.
    pub fn get_boolean(&mut self, vr: u32) -> Result<bool, FmiError> {
        let v = Self::var(vr, &[VarType::Boolean], "a Boolean")?;
        match v.slot {
            Slot::Output(Output::ContactImpact) => Ok(self.snapshot()?.outputs.contact_impact),
            s => unreachable!("boolean slot {s:?}"),
        }
    }

    /// The String variable `vr`, valid until the next call on the instance.
    pub fn get_string(&mut self, vr: u32) -> Result<*const std::ffi::c_char, FmiError> {
        Self::var(vr, &[VarType::String], "a String")?;
        Ok(self.scene_c.as_ptr())
    }

    /// Parameters only before the simulation runs; outputs never.
    fn check_settable(&self, v: &Var) -> Result<(), FmiError> {
        match v.causality {
            Causality::Output => Err(error(format!("{} is an output: it cannot be set", v.name))),
            Causality::Parameter
                if !matches!(self.mode, Mode::Instantiated | Mode::InitializationMode) =>
            {
                Err(error(format!(
                    "{} is a fixed parameter: it can be set only before fmi2ExitInitializationMode, the instance is in mode {:?}",
                    v.name, self.mode
                )))
            }
            _ => Ok(()),
        }
    }

    /// Warn once per winch that a nonzero command on a winch the scene does
    /// not have has no effect; `true` when it warned.
    fn warn_absent_winch(&mut self, k: usize, x: f64) -> bool {
        let present = winches_present(self.sim.as_ref());
        if x == 0.0 || k < present || self.winch_warned & (1 << k) != 0 {
            return false;
        }
        self.winch_warned |= 1 << k;
        self.log.log(
            fmi2Status::Warning,
            Category::StatusWarning,
            &format!(
                "fmi2SetReal: winch[{}].reeled = {x}: this scene has {present} closing winches, the input has no effect (warned once)",
                k + 1
            ),
        );
        true
    }

    /// A parameter changed: the simulation is rebuilt when next needed.
    fn invalidate(&mut self) {
        self.sim = None;
        self.cache = None;
    }

    /// Set the Real variable `vr` to `x`.
    pub fn set_real(&mut self, vr: u32, x: f64) -> FmiResult {
        let v = Self::var(vr, &[VarType::Real], "a Real")?;
        self.check_settable(v)?;
        if !x.is_finite() {
            return Err(error(format!("{} = {x}: expected a finite value", v.name)));
        }
        match v.slot {
            Slot::Param(p) => {
                *self.params.real_mut(p).expect("real parameter") = x;
                self.invalidate();
                Ok(fmi2Status::OK)
            }
            Slot::Input(i) => {
                *input_mut(&mut self.inputs, i) = x;
                // before the scene is built the winch count is unknown:
                // exit_initialization checks the inputs then
                if let Input::Winch(k) = i
                    && self.sim.is_some()
                    && self.warn_absent_winch(k, x)
                {
                    return Ok(fmi2Status::Warning);
                }
                Ok(fmi2Status::OK)
            }
            Slot::Output(_) => unreachable!("checked settable"),
        }
    }

    /// Set the Integer or Enumeration variable `vr` to `x`.
    pub fn set_integer(&mut self, vr: u32, x: i32) -> FmiResult {
        let v = Self::var(
            vr,
            &[VarType::Integer, VarType::Enumeration],
            "an Integer or Enumeration",
        )?;
        self.check_settable(v)?;
        let Slot::Param(p) = v.slot else {
            unreachable!("only parameters are settable integers")
        };
        if p == Param::Method && variables::method_of(x).is_none() {
            return Err(error(format!(
                "{} = {x}: {}",
                v.name,
                variables::methods_expected()
            )));
        }
        *self.params.int_mut(p).expect("integer parameter") = x;
        self.invalidate();
        Ok(fmi2Status::OK)
    }

    /// Set the Boolean variable `vr`: none is settable.
    pub fn set_boolean(&mut self, vr: u32, _x: bool) -> FmiResult {
        let v = Self::var(vr, &[VarType::Boolean], "a Boolean")?;
        self.check_settable(v)?;
        unreachable!("no settable Boolean variable")
    }

    /// Set the String variable `vr` to `s`.
    pub fn set_string(&mut self, vr: u32, s: &str) -> FmiResult {
        let v = Self::var(vr, &[VarType::String], "a String")?;
        self.check_settable(v)?;
        self.params.scene = s.to_string();
        self.scene_c =
            CString::new(s).map_err(|_| error(format!("{} contains a NUL byte", v.name)))?;
        self.invalidate();
        Ok(fmi2Status::OK)
    }

    /// Advance from `current` by `h` with the scene's integrator.
    pub fn do_step(&mut self, current_s: f64, h_s: f64) -> FmiResult {
        if !(h_s > 0.0 && h_s.is_finite()) {
            return Err(error(format!(
                "communicationStepSize = {h_s} s: expected a finite value > 0"
            )));
        }
        let tol = TIME_TOLERANCE_REL * self.t_host_s.abs().max(1.0);
        if !current_s.is_finite() || (current_s - self.t_host_s).abs() > tol {
            return Err(error(format!(
                "currentCommunicationPoint = {current_s} s: expected the FMU time {} s (tolerance {tol:e} s)",
                self.t_host_s
            )));
        }
        let t_end = current_s + h_s;
        if let Some(stop) = self.t_stop_s
            && t_end > stop + TIME_TOLERANCE_REL * stop.abs().max(1.0)
        {
            return Err(error(format!(
                "currentCommunicationPoint + communicationStepSize = {t_end} s: expected <= the stop time {stop} s of fmi2SetupExperiment"
            )));
        }
        let t_start = self.t_start_s;
        self.warned = false;
        let sim = self.ensure_sim()?;
        let evals0 = sim.state().work.rhs_evals;
        if let Err(e) = sim.advance_to(t_end - t_start) {
            self.mode = Mode::Error;
            return Err(error(format!(
                "step from t = {current_s} s by h = {h_s} s failed {e}"
            )));
        }
        let (evals, steps) = (sim.state().work.rhs_evals - evals0, sim.state().work.steps);
        self.t_host_s = t_end;
        self.refresh();
        self.log.log(
            fmi2Status::OK,
            Category::Solver,
            &format!("fmi2DoStep: t = {t_end} s, {evals} force evaluations this step, {steps} steps in total"),
        );
        Ok(if self.warned {
            fmi2Status::Warning
        } else {
            fmi2Status::OK
        })
    }

    /// Host time reached by the last successful step \[s\].
    pub fn last_successful_time(&self) -> f64 {
        self.t_host_s
    }

    /// The whole instance as a value (`fmi2GetFMUstate`).
    pub fn get_fmu_state(&self) -> FmuState {
        FmuState {
            config_hash: self.params.hash(),
            mode: self.mode,
            t_host_s: self.t_host_s,
            t_start_s: self.t_start_s,
            t_stop_s: self.t_stop_s,
            winch_warned: self.winch_warned,
            state: self.sim.as_ref().map(|s| s.state().clone()),
        }
    }

    /// Restore `st` (`fmi2SetFMUstate`); a state of other parameter values is refused.
    pub fn set_fmu_state(&mut self, st: &FmuState) -> FmiResult {
        if st.config_hash != self.params.hash() {
            return Err(error(format!(
                "FMU state was taken with other parameter values (configuration hash {:016x}, this instance {:016x})",
                st.config_hash,
                self.params.hash()
            )));
        }
        match &st.state {
            Some(s) => {
                // the host's view: every winch input, whatever the state holds
                self.inputs = s.inputs.clone();
                self.inputs
                    .winch_reeled_m
                    .resize(variables::WINCH_INPUTS, 0.0);
                let sim = self.ensure_sim()?;
                sim.set_state(s.clone()).map_err(|e| error(e.message))?;
            }
            None => self.invalidate(),
        }
        self.mode = st.mode;
        self.t_host_s = st.t_host_s;
        self.t_start_s = st.t_start_s;
        self.t_stop_s = st.t_stop_s;
        self.winch_warned = st.winch_warned;
        self.refresh();
        self.event(&format!(
            "FMU state restored: t = {} s, mode {:?}",
            self.t_host_s, self.mode
        ));
        Ok(fmi2Status::OK)
    }
}

fn input_mut(i: &mut Inputs, slot: Input) -> &mut f64 {
    match slot {
        Input::Thrust => &mut i.thrust_n,
        Input::Rcs(k) => &mut i.rcs_force_body_n[k],
        Input::Torque(k) => &mut i.control_torque_body_n_m[k],
        Input::Winch(k) => &mut i.winch_reeled_m[k],
    }
}

fn output_real(o: &Outputs, slot: Output) -> f64 {
    let e = &o.energy;
    match slot {
        Output::TetherTension => o.tether_tension_n,
        Output::TetherTensionMax => o.tether_tension_max_n,
        Output::NetTensionMax => o.net_tension_max_n,
        Output::ClosingTensionMax => o.closing_tension_max_n,
        Output::TargetHTowAxial => o.target_h_tow_axial_n_m_s,
        Output::TargetHTowCross => o.target_h_tow_cross_n_m_s,
        Output::RelR(k) => o.rel_r_lvlh_m[k],
        Output::RelV(k) => o.rel_v_lvlh_m_s[k],
        Output::RelDistance => o.rel_distance_m,
        Output::ChaserR(k) => o.chaser_r_eci_m[k],
        Output::ChaserV(k) => o.chaser_v_eci_m_s[k],
        Output::ChaserQ(k) => o.chaser_q_eci_to_body[k],
        Output::ChaserOmega(k) => o.chaser_omega_body_rad_s[k],
        Output::TargetQ(k) => o.target_q_eci_to_body[k],
        Output::TargetOmega(k) => o.target_omega_body_rad_s[k],
        Output::TargetH(k) => o.target_h_body_n_m_s[k],
        Output::Bullet(b, k) => o.bullet_r_lvlh_m.get(b).map_or(0.0, |r| r[k]),
        Output::ContactForce(k) => o.contact_force_n[k],
        Output::ContactTorque(k) => o.contact_torque_n_m[k],
        Output::Energy(EnergyTerm::Kinetic) => e.kinetic_j,
        Output::Energy(EnergyTerm::Elastic) => e.elastic_j,
        Output::Energy(EnergyTerm::Potential) => e.potential_j,
        Output::Energy(EnergyTerm::Dissipated) => e.dissipated_j,
        Output::Energy(EnergyTerm::ExternalWork) => e.external_work_j,
        Output::Energy(EnergyTerm::EnvironmentWork) => e.environment_work_j,
        Output::ChaserMass => o.chaser_mass_kg,
        Output::ChaserPropellantUsed => o.chaser_propellant_used_kg,
        Output::Density => o.density_kg_m3,
        Output::Sunlight => o.sunlit,
        Output::ContactCount | Output::ContactImpact | Output::RhsEvals => {
            unreachable!("not a Real output")
        }
    }
}
