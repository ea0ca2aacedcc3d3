//! One FMU instance as a safe Rust object: the mode, the host's logger,
//! the time bookkeeping and the model. Every method returns `Result`; the
//! ABI layer maps it to an `fmi2Status` and logs the message. No FMI
//! pointer lives here.
//!
//! Host time t = t_start + model time; after a step the host time is
//! exactly `currentCommunicationPoint + h`, so the next communication point
//! matches bit for bit.

use crate::log::{Category, Logger};
use crate::model::{FmiError, FmiResult, Model, Step, StepError, error};
use crate::modes::Mode;
use crate::state::FmuState;
use crate::types::fmi2Status;
use crate::variables::{Causality, Var, VarType, Variability};
use std::ffi::CStr;
use std::path::PathBuf;

/// Host times within this relative margin (of max(|t|, 1 s)) may be the
/// same communication point: hosts add step sizes in floating point.
const TIME_TOLERANCE_REL: f64 = 1e-9;
/// ... but never more than this share of the step: a mismatch that large
/// is another communication point, however large t is.
const TIME_TOLERANCE_OF_STEP: f64 = 1e-3;
/// ... and never less than this many units in the last place of t.
const TIME_TOLERANCE_ULPS: f64 = 16.0;

/// How far a host time may be from the FMU's `t_s` and still name it, for a
/// step of `h_s` \[s\].
pub fn time_tolerance(t_s: f64, h_s: f64) -> f64 {
    let ulp = f64::EPSILON * t_s.abs().max(f64::MIN_POSITIVE);
    (TIME_TOLERANCE_REL * t_s.abs().max(1.0))
        .min(TIME_TOLERANCE_OF_STEP * h_s)
        .max(TIME_TOLERANCE_ULPS * ulp)
}

/// One FMU instance of model `M`.
pub struct Instance<M: Model> {
    /// The host's logger and the categories switched on.
    pub log: Logger,
    /// Where the instance is in the FMI state machine.
    pub mode: Mode,
    t_start_s: f64,
    t_stop_s: Option<f64>,
    t_host_s: f64,
    model: M,
}

impl<M: Model> Instance<M> {
    /// A new instance logging through `log`, its resources at `resource_dir`.
    pub fn new(log: Logger, resource_dir: Option<PathBuf>) -> Self {
        Self {
            log,
            mode: Mode::Instantiated,
            t_start_s: 0.0,
            t_stop_s: None,
            t_host_s: 0.0,
            model: M::new(resource_dir),
        }
    }

    /// The model (for tests and tools).
    pub fn model(&self) -> &M {
        &self.model
    }

    /// Back to the just-instantiated state: time, parameters, inputs (the
    /// logger settings and the resource directory stay).
    pub fn reset(&mut self) -> FmiResult {
        self.mode = Mode::Instantiated;
        (self.t_start_s, self.t_stop_s, self.t_host_s) = (0.0, None, 0.0);
        self.model.reset();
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
                "tolerance = {tol} ignored: set the model's own tolerance parameter instead"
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

    /// Make the model ready; on failure stay in initialization mode so the
    /// host may correct a parameter (or reset).
    pub fn exit_initialization(&mut self) -> FmiResult {
        let built = self.model.initialize(&self.log)?;
        self.mode = Mode::StepComplete;
        self.event(&format!("{built}; t = {} s", self.t_host_s));
        Ok(fmi2Status::OK)
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> FmiResult {
        self.mode = Mode::Terminated;
        self.event("terminated");
        Ok(fmi2Status::OK)
    }

    fn var(vr: u32, types: &[VarType], what: &str) -> Result<&'static Var<M::Slot>, FmiError> {
        M::info()
            .by_vr(vr)
            .filter(|v| types.contains(&v.ty))
            .ok_or_else(|| {
                error(format!(
                    "value reference {vr}: expected the value reference of {what} variable"
                ))
            })
    }

    const INTEGERS: [VarType; 2] = [VarType::Integer, VarType::Enumeration];

    /// The Real variable `vr`.
    pub fn get_real(&mut self, vr: u32) -> Result<f64, FmiError> {
        let v = Self::var(vr, &[VarType::Real], "a Real")?;
        self.model.get_real(v, &self.log)
    }

    /// The Integer or Enumeration variable `vr`.
    pub fn get_integer(&mut self, vr: u32) -> Result<i32, FmiError> {
        let v = Self::var(vr, &Self::INTEGERS, "an Integer or Enumeration")?;
        self.model.get_integer(v, &self.log)
    }

    /// The Boolean variable `vr`.
    pub fn get_boolean(&mut self, vr: u32) -> Result<bool, FmiError> {
        let v = Self::var(vr, &[VarType::Boolean], "a Boolean")?;
        self.model.get_boolean(v, &self.log)
    }

    /// The String variable `vr`, valid until the next call on the instance.
    pub fn get_string(&mut self, vr: u32) -> Result<&CStr, FmiError> {
        let v = Self::var(vr, &[VarType::String], "a String")?;
        self.model.get_string(v)
    }

    /// Fixed parameters only before the model runs, tunable ones also
    /// between steps (the mode table allows no set in other modes);
    /// outputs never.
    fn check_settable(&self, v: &Var<M::Slot>) -> Result<(), FmiError> {
        let before_run = matches!(self.mode, Mode::Instantiated | Mode::InitializationMode);
        match (v.causality, v.variability) {
            (Causality::Output, _) => {
                Err(error(format!("{} is an output: it cannot be set", v.name)))
            }
            (Causality::Parameter, Variability::Fixed) if !before_run => Err(error(format!(
                "{} is a fixed parameter: it can be set only before fmi2ExitInitializationMode, the instance is in mode {:?}",
                v.name, self.mode
            ))),
            _ => Ok(()),
        }
    }

    /// Set the Real variable `vr` to `x` (finite).
    pub fn set_real(&mut self, vr: u32, x: f64) -> FmiResult {
        let v = self.check_real(vr, x)?;
        self.model.set_real(v, x, &self.log)
    }

    /// Whether `fmi2SetReal` may set `vr` to `x` now: a settable Real, finite,
    /// in its declared range and accepted by the model; the variable.
    pub fn check_real(&self, vr: u32, x: f64) -> Result<&'static Var<M::Slot>, FmiError> {
        let v = Self::var(vr, &[VarType::Real], "a Real")?;
        self.check_settable(v)?;
        if !x.is_finite() {
            return Err(error(format!("{} = {x}: expected a finite value", v.name)));
        }
        if let Some(why) = v.out_of_range(x) {
            return Err(error(why));
        }
        self.model.check_real(v, x)?;
        Ok(v)
    }

    /// Set the Integer or Enumeration variable `vr` to `x`.
    pub fn set_integer(&mut self, vr: u32, x: i32) -> FmiResult {
        let v = self.check_integer(vr, x)?;
        self.model.set_integer(v, x, &self.log)
    }

    /// [`Instance::check_real`] for an Integer or Enumeration.
    pub fn check_integer(&self, vr: u32, x: i32) -> Result<&'static Var<M::Slot>, FmiError> {
        let v = Self::var(vr, &Self::INTEGERS, "an Integer or Enumeration")?;
        self.check_settable(v)?;
        if let Some(why) = v.out_of_range(x as f64) {
            return Err(error(why));
        }
        self.model.check_integer(v, x)?;
        Ok(v)
    }

    /// Set the Boolean variable `vr` to `x`.
    pub fn set_boolean(&mut self, vr: u32, x: bool) -> FmiResult {
        let v = Self::var(vr, &[VarType::Boolean], "a Boolean")?;
        self.check_settable(v)?;
        self.model.set_boolean(v, x, &self.log)
    }

    /// Set the String variable `vr` to `s`.
    pub fn set_string(&mut self, vr: u32, s: &str) -> FmiResult {
        let v = Self::var(vr, &[VarType::String], "a String")?;
        self.check_settable(v)?;
        self.model.set_string(v, s, &self.log)
    }

    /// Advance from `current` by `h`.
    pub fn do_step(&mut self, current_s: f64, h_s: f64) -> FmiResult {
        if !(h_s > 0.0 && h_s.is_finite()) {
            return Err(error(format!(
                "communicationStepSize = {h_s} s: expected a finite value > 0"
            )));
        }
        let tol = time_tolerance(self.t_host_s, h_s);
        if !current_s.is_finite() || (current_s - self.t_host_s).abs() > tol {
            return Err(error(format!(
                "currentCommunicationPoint = {current_s} s: expected the FMU time {} s (tolerance {tol:e} s)",
                self.t_host_s
            )));
        }
        let t_end = current_s + h_s;
        if let Some(stop) = self.t_stop_s
            && t_end > stop + time_tolerance(stop, h_s)
        {
            return Err(error(format!(
                "currentCommunicationPoint + communicationStepSize = {t_end} s: expected <= the stop time {stop} s of fmi2SetupExperiment"
            )));
        }
        let step = Step {
            current_s,
            h_s,
            t_start_s: self.t_start_s,
        };
        match self.model.do_step(&step, &self.log) {
            Ok(status) => {
                self.t_host_s = t_end;
                Ok(status)
            }
            Err(StepError::Refused(e)) => Err(e),
            Err(StepError::Failed(e)) => {
                self.mode = Mode::Error;
                Err(e)
            }
        }
    }

    /// Host time reached by the last successful step \[s\].
    pub fn last_successful_time(&self) -> f64 {
        self.t_host_s
    }

    /// The whole instance as a value (`fmi2GetFMUstate`).
    pub fn get_fmu_state(&self) -> FmuState<M::State> {
        FmuState {
            mode: self.mode,
            t_host_s: self.t_host_s,
            t_start_s: self.t_start_s,
            t_stop_s: self.t_stop_s,
            model: self.model.save(),
        }
    }

    /// Restore `st` (`fmi2SetFMUstate`).
    pub fn set_fmu_state(&mut self, st: &FmuState<M::State>) -> FmiResult {
        let status = self.model.restore(&st.model, &self.log)?;
        self.mode = st.mode;
        self.t_host_s = st.t_host_s;
        self.t_start_s = st.t_start_s;
        self.t_stop_s = st.t_stop_s;
        self.event(&format!(
            "FMU state restored: t = {} s, mode {:?}",
            self.t_host_s, self.mode
        ));
        Ok(status)
    }
}
