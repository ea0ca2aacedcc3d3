//! What a model gives the adapter: a static [`Info`] (names, the variable
//! table, units, enumerations, the FMU-state tag) and the [`Model`] trait,
//! its behaviour as safe methods that return `Result`. The adapter does
//! everything the standard asks of every FMU: the mode table, value
//! reference and type checks, which variables may be set when, finite
//! Reals, the communication-point and stop-time checks, the time
//! bookkeeping and the framing of FMU states.

use crate::log::Logger;
use crate::types::fmi2Status;
use crate::variables::{Enumeration, Var};
use std::ffi::CStr;
use std::path::PathBuf;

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

/// Why a step did not happen: refused (nothing changed, the instance goes
/// on) or failed (the instance goes to Error).
#[derive(Debug, Clone, PartialEq)]
pub enum StepError {
    /// Refused before anything changed.
    Refused(FmiError),
    /// Failed part way: the instance is in Error.
    Failed(FmiError),
}

/// One communication step, host times \[s\].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Step {
    /// `currentCommunicationPoint`.
    pub current_s: f64,
    /// `communicationStepSize` (> 0, finite).
    pub h_s: f64,
    /// The experiment's start time: model time is host time less this.
    pub t_start_s: f64,
}

/// The static description of a model.
pub struct Info<S: 'static> {
    /// `modelName`.
    pub model_name: &'static str,
    /// `modelIdentifier` (the shared library's name in the FMU).
    pub model_identifier: &'static str,
    /// `description`.
    pub description: &'static str,
    /// `version`.
    pub version: &'static str,
    /// `generationTool`.
    pub generation_tool: &'static str,
    /// Where the table lives, for the generated docs.
    pub table_source: &'static str,
    /// The variable table.
    pub variables: &'static [Var<S>],
    /// Units as exponents of (kg, m, s, rad).
    pub units: &'static [(&'static str, [i32; 4])],
    /// The enumeration types of the table.
    pub enumerations: fn() -> Vec<Enumeration>,
    /// Default experiment: start, stop and communication step \[s\].
    pub default_experiment: (f64, f64, f64),
    /// The first bytes of a serialized FMU state.
    pub state_magic: &'static [u8; 8],
    /// The serialized FMU state's format version.
    pub state_version: u32,
    /// Further lists for the HTML page: (title, items).
    pub html_sections: fn() -> Vec<(String, Vec<String>)>,
}

impl<S> Info<S> {
    /// The row of value reference `vr`, if any.
    pub fn by_vr(&self, vr: u32) -> Option<&'static Var<S>> {
        self.variables.iter().find(|v| v.vr == vr)
    }
    /// The row named `name`, if any.
    pub fn by_name(&self, name: &str) -> Option<&'static Var<S>> {
        self.variables.iter().find(|v| v.name == name)
    }
}

/// A model behind the adapter. Getters and setters receive the row of the
/// table (type, causality and mode already checked, Reals finite) and the
/// host's logger for warnings.
pub trait Model: Sized + 'static {
    /// Where a variable's value lives.
    type Slot: Copy + PartialEq + std::fmt::Debug + 'static;
    /// The model's part of an FMU state.
    type State: Clone + PartialEq + std::fmt::Debug;

    /// The static description.
    fn info() -> &'static Info<Self::Slot>;
    /// A new model at its start values, resources at `resource_dir`.
    fn new(resource_dir: Option<PathBuf>) -> Self;
    /// Back to the start values (`fmi2Reset`).
    fn reset(&mut self);
    /// `fmi2ExitInitializationMode`: make the model ready to step; the
    /// sentence returned says what was built.
    fn initialize(&mut self, log: &Logger) -> Result<String, FmiError>;

    /// A Real variable.
    fn get_real(&mut self, v: &Var<Self::Slot>, log: &Logger) -> Result<f64, FmiError>;
    /// An Integer or Enumeration variable.
    fn get_integer(&mut self, v: &Var<Self::Slot>, log: &Logger) -> Result<i32, FmiError>;
    /// A Boolean variable.
    fn get_boolean(&mut self, v: &Var<Self::Slot>, log: &Logger) -> Result<bool, FmiError>;
    /// A String variable, valid until the next call on the instance.
    fn get_string(&mut self, v: &Var<Self::Slot>) -> Result<&CStr, FmiError>;
    /// Set a Real parameter or input (finite).
    fn set_real(&mut self, v: &Var<Self::Slot>, x: f64, log: &Logger) -> FmiResult;
    /// Set an Integer or Enumeration parameter or input.
    fn set_integer(&mut self, v: &Var<Self::Slot>, x: i32, log: &Logger) -> FmiResult;
    /// Set a Boolean parameter or input.
    fn set_boolean(&mut self, v: &Var<Self::Slot>, x: bool, log: &Logger) -> FmiResult;
    /// Set a String parameter or input.
    fn set_string(&mut self, v: &Var<Self::Slot>, s: &str, log: &Logger) -> FmiResult;

    /// Advance over `step` (its times checked by the adapter).
    fn do_step(&mut self, step: &Step, log: &Logger) -> Result<fmi2Status, StepError>;

    /// The model's part of an FMU state.
    fn save(&self) -> Self::State;
    /// Restore a state saved by [`Model::save`].
    fn restore(&mut self, st: &Self::State, log: &Logger) -> FmiResult;
    /// The state as bytes (inside the adapter's framing).
    fn encode(st: &Self::State) -> Vec<u8>;
    /// The state of [`Model::encode`]'s bytes.
    fn decode(bytes: &[u8]) -> Result<Self::State, String>;
    /// Whether `v` may take `x`, checked for every element of a vector
    /// `fmi2SetReal` before any is set (all or nothing): the model's own
    /// rules beyond the declared range. Default: any value.
    fn check_real(&self, _v: &Var<Self::Slot>, _x: f64) -> Result<(), FmiError> {
        Ok(())
    }
    /// [`Model::check_real`] for Integer and Enumeration variables.
    fn check_integer(&self, _v: &Var<Self::Slot>, _x: i32) -> Result<(), FmiError> {
        Ok(())
    }
    /// The model's own time in `st` \[s\] after the start time, where it
    /// keeps one: a deserialized state must agree with its frame's host
    /// time. Default: none.
    fn state_time_s(_st: &Self::State) -> Option<f64> {
        None
    }
}
