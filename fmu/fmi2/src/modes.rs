//! The FMI 2.0 Co-Simulation state machine (standard section 4.2.4) as ONE
//! table: which modes each function may be called in. Steps run
//! synchronously, so `stepInProgress`, `stepFailed` and `stepCanceled`
//! never persist; a failed step leaves the instance in `Error`.

/// Mode of an instance.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// After `fmi2Instantiate` or `fmi2Reset`.
    Instantiated,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    InitializationMode,
    /// After initialization and after every successful step ("continue").
    StepComplete,
    /// After `fmi2Terminate`.
    Terminated,
    /// After a failed step: outputs readable, reset or free.
    Error,
    /// After an internal error: only free.
    Fatal,
}

impl Mode {
    const fn bit(self) -> u8 {
        1 << self as u8
    }
    /// The mode's number in a serialized state.
    pub fn as_u32(self) -> u32 {
        self as u32
    }
    /// The mode of a serialized number.
    pub fn from_u32(v: u32) -> Option<Mode> {
        [
            Mode::Instantiated,
            Mode::InitializationMode,
            Mode::StepComplete,
            Mode::Terminated,
            Mode::Error,
            Mode::Fatal,
        ]
        .get(v as usize)
        .copied()
    }
}

/// Entry points that take an instance, one variant per FMI function.
#[allow(missing_docs)] // each variant is the FMI function of its name
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Func {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFmuState,
    SetFmuState,
    FreeFmuState,
    SerializedFmuStateSize,
    SerializeFmuState,
    DeSerializeFmuState,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

const I: u8 = Mode::Instantiated.bit();
const N: u8 = Mode::InitializationMode.bit();
const S: u8 = Mode::StepComplete.bit();
const T: u8 = Mode::Terminated.bit();
const E: u8 = Mode::Error.bit();
/// Everything but Fatal.
const ALIVE: u8 = I | N | S | T | E;

impl Func {
    /// (C name, modes allowed): the state table.
    pub const fn spec(self) -> (&'static str, u8) {
        use Func::*;
        match self {
            SetDebugLogging => ("fmi2SetDebugLogging", ALIVE),
            FreeInstance => ("fmi2FreeInstance", ALIVE | Mode::Fatal.bit()),
            SetupExperiment => ("fmi2SetupExperiment", I),
            EnterInitializationMode => ("fmi2EnterInitializationMode", I),
            ExitInitializationMode => ("fmi2ExitInitializationMode", N),
            Terminate => ("fmi2Terminate", S),
            Reset => ("fmi2Reset", ALIVE),
            GetReal => ("fmi2GetReal", N | S | T | E),
            GetInteger => ("fmi2GetInteger", N | S | T | E),
            GetBoolean => ("fmi2GetBoolean", N | S | T | E),
            GetString => ("fmi2GetString", N | S | T | E),
            // per-variable rules (parameters only before StepComplete) come on top
            SetReal => ("fmi2SetReal", I | N | S),
            SetInteger => ("fmi2SetInteger", I | N | S),
            SetBoolean => ("fmi2SetBoolean", I | N | S),
            SetString => ("fmi2SetString", I | N | S),
            GetFmuState => ("fmi2GetFMUstate", ALIVE),
            SetFmuState => ("fmi2SetFMUstate", ALIVE),
            FreeFmuState => ("fmi2FreeFMUstate", ALIVE),
            SerializedFmuStateSize => ("fmi2SerializedFMUstateSize", ALIVE),
            SerializeFmuState => ("fmi2SerializeFMUstate", ALIVE),
            DeSerializeFmuState => ("fmi2DeSerializeFMUstate", ALIVE),
            GetDirectionalDerivative => ("fmi2GetDirectionalDerivative", N | S | T | E),
            SetRealInputDerivatives => ("fmi2SetRealInputDerivatives", I | N | S),
            GetRealOutputDerivatives => ("fmi2GetRealOutputDerivatives", S | T | E),
            DoStep => ("fmi2DoStep", S),
            CancelStep => ("fmi2CancelStep", S),
            GetStatus => ("fmi2GetStatus", S | T | E),
            GetRealStatus => ("fmi2GetRealStatus", S | T | E),
            GetIntegerStatus => ("fmi2GetIntegerStatus", S | T | E),
            GetBooleanStatus => ("fmi2GetBooleanStatus", S | T | E),
            GetStringStatus => ("fmi2GetStringStatus", S | T | E),
        }
    }

    /// The C name of the function.
    pub const fn name(self) -> &'static str {
        self.spec().0
    }

    /// The modes this function may be called in, for messages.
    pub fn allowed_modes(self) -> Vec<Mode> {
        (0..6)
            .filter_map(Mode::from_u32)
            .filter(|&m| self.allowed_in(m))
            .collect()
    }

    /// Whether the function may be called in `mode`.
    pub const fn allowed_in(self, mode: Mode) -> bool {
        self.spec().1 & mode.bit() != 0
    }
}
