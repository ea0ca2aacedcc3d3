//! The FMI 2.0 Co-Simulation adapter of tethernet, for any model: a model
//! gives its variable table and behaviour through [`Model`], and
//! [`export_fmi2!`] makes the 34 functions of the standard the C symbols
//! of its shared library. The plant (`tethernet`) and the GNC controller
//! (`examples/gnc`) are two models on this one adapter.
//!
//! - [`types`]: the C types of the standard;
//! - [`abi`]: the 34 functions, each a few lines around a safe
//!   [`Instance`] method; the only module with `unsafe` (with the macro);
//! - [`modes`]: the one table of modes each function is allowed in;
//! - [`instance`]: the safe instance (mode, times, the model);
//! - [`model`]: the [`Model`] trait and the static [`Info`];
//! - [`variables`]: the table's row type;
//! - [`xml`], [`docs`]: the generated `modelDescription.xml`, GUID, HTML
//!   and Markdown variable lists;
//! - [`state`]: FMU states and their serialized framing;
//! - [`log`], [`resources`], [`hash`]: host logger, resource URI, FNV-1a.

#![deny(unsafe_code)]
#![warn(missing_docs)]

#[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
pub mod abi;
pub mod docs;
pub mod hash;
pub mod instance;
#[allow(unsafe_code)]
pub mod log;
pub mod model;
pub mod modes;
#[allow(unsafe_code)]
pub mod resources;
pub mod state;
pub mod types;
pub mod variables;
pub mod xml;

pub use instance::Instance;
pub use model::{FmiError, FmiResult, Info, Model, Step, StepError, error};

/// The 34 FMI 2.0 functions of model `$model` as the C symbols of the
/// shared library this macro is invoked in (once per library), each a call
/// of the generic function of [`abi`] for the model. Invoke it in a module
/// that allows `unsafe_code`.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        use ::std::ffi::c_int;
        use $crate::types::*;

        #[unsafe(no_mangle)]
        /// `"default"`: the standard's platform types.
        pub extern "C" fn fmi2GetTypesPlatform() -> *const fmi2Char {
            $crate::abi::fmi2GetTypesPlatform()
        }

        #[unsafe(no_mangle)]
        /// `"2.0"`.
        pub extern "C" fn fmi2GetVersion() -> *const fmi2Char {
            $crate::abi::fmi2GetVersion()
        }

        #[unsafe(no_mangle)]
        /// Switch log categories on or off (all of them when `nCategories` is 0); errors and warnings are on until switched off.
        pub unsafe extern "C" fn fmi2SetDebugLogging(
            c: fmi2Component,
            loggingOn: fmi2Boolean,
            nCategories: usize,
            categories: *const fmi2String,
        ) -> fmi2Status {
            unsafe {
                $crate::abi::fmi2SetDebugLogging::<$model>(c, loggingOn, nCategories, categories)
            }
        }

        #[unsafe(no_mangle)]
        /// A new Co-Simulation instance, or NULL with a logged reason (wrong GUID, type or resource URI).
        pub unsafe extern "C" fn fmi2Instantiate(
            instanceName: fmi2String,
            fmuType: c_int,
            fmuGUID: fmi2String,
            fmuResourceLocation: fmi2String,
            functions: *const fmi2CallbackFunctions,
            visible: fmi2Boolean,
            loggingOn: fmi2Boolean,
        ) -> fmi2Component {
            unsafe {
                $crate::abi::fmi2Instantiate::<$model>(
                    instanceName,
                    fmuType,
                    fmuGUID,
                    fmuResourceLocation,
                    functions,
                    visible,
                    loggingOn,
                )
            }
        }

        #[unsafe(no_mangle)]
        /// Free the instance; NULL is ignored.
        pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
            unsafe { $crate::abi::fmi2FreeInstance::<$model>(c) }
        }

        #[unsafe(no_mangle)]
        /// Start and stop time of the experiment; a tolerance is logged and ignored (models have their own tolerance parameters).
        pub unsafe extern "C" fn fmi2SetupExperiment(
            c: fmi2Component,
            toleranceDefined: fmi2Boolean,
            tolerance: fmi2Real,
            startTime: fmi2Real,
            stopTimeDefined: fmi2Boolean,
            stopTime: fmi2Real,
        ) -> fmi2Status {
            unsafe {
                $crate::abi::fmi2SetupExperiment::<$model>(
                    c,
                    toleranceDefined,
                    tolerance,
                    startTime,
                    stopTimeDefined,
                    stopTime,
                )
            }
        }

        #[unsafe(no_mangle)]
        /// Enter initialization mode: parameters and inputs may be set.
        pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
            unsafe { $crate::abi::fmi2EnterInitializationMode::<$model>(c) }
        }

        #[unsafe(no_mangle)]
        /// Make the model ready from its parameters; on an error the instance stays in initialization mode.
        pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
            unsafe { $crate::abi::fmi2ExitInitializationMode::<$model>(c) }
        }

        #[unsafe(no_mangle)]
        /// Stop stepping; outputs stay readable.
        pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
            unsafe { $crate::abi::fmi2Terminate::<$model>(c) }
        }

        #[unsafe(no_mangle)]
        /// Back to the just-instantiated state (logger settings kept).
        pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
            unsafe { $crate::abi::fmi2Reset::<$model>(c) }
        }

        #[unsafe(no_mangle)]
        /// Real parameters, inputs and outputs (outputs at the last communication point).
        pub unsafe extern "C" fn fmi2GetReal(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *mut fmi2Real,
        ) -> fmi2Status {
            unsafe { $crate::abi::fmi2GetReal::<$model>(c, vr, nvr, value) }
        }

        #[unsafe(no_mangle)]
        /// Integer and Enumeration parameters and outputs.
        pub unsafe extern "C" fn fmi2GetInteger(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *mut fmi2Integer,
        ) -> fmi2Status {
            unsafe { $crate::abi::fmi2GetInteger::<$model>(c, vr, nvr, value) }
        }

        #[unsafe(no_mangle)]
        /// Boolean parameters, inputs and outputs.
        pub unsafe extern "C" fn fmi2GetBoolean(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *mut fmi2Boolean,
        ) -> fmi2Status {
            unsafe { $crate::abi::fmi2GetBoolean::<$model>(c, vr, nvr, value) }
        }

        #[unsafe(no_mangle)]
        /// String variables; the strings live until the next call on the instance.
        pub unsafe extern "C" fn fmi2GetString(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *mut fmi2String,
        ) -> fmi2Status {
            unsafe { $crate::abi::fmi2GetString::<$model>(c, vr, nvr, value) }
        }

        #[unsafe(no_mangle)]
        /// Real parameters (before initialization ends) and inputs; non-finite values are refused.
        pub unsafe extern "C" fn fmi2SetReal(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *const fmi2Real,
        ) -> fmi2Status {
            unsafe { $crate::abi::fmi2SetReal::<$model>(c, vr, nvr, value) }
        }

        #[unsafe(no_mangle)]
        /// Integer and Enumeration parameters and inputs.
        pub unsafe extern "C" fn fmi2SetInteger(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *const fmi2Integer,
        ) -> fmi2Status {
            unsafe { $crate::abi::fmi2SetInteger::<$model>(c, vr, nvr, value) }
        }

        #[unsafe(no_mangle)]
        /// Boolean parameters and inputs.
        pub unsafe extern "C" fn fmi2SetBoolean(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *const fmi2Boolean,
        ) -> fmi2Status {
            unsafe { $crate::abi::fmi2SetBoolean::<$model>(c, vr, nvr, value) }
        }

        #[unsafe(no_mangle)]
        /// String parameters and inputs.
        pub unsafe extern "C" fn fmi2SetString(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *const fmi2String,
        ) -> fmi2Status {
            unsafe { $crate::abi::fmi2SetString::<$model>(c, vr, nvr, value) }
        }

        #[unsafe(no_mangle)]
        /// Capture the whole instance state (reusing `*FMUstate` when it holds one).
        pub unsafe extern "C" fn fmi2GetFMUstate(
            c: fmi2Component,
            FMUstate: *mut fmi2FMUstate,
        ) -> fmi2Status {
            unsafe { $crate::abi::fmi2GetFMUstate::<$model>(c, FMUstate) }
        }

        #[unsafe(no_mangle)]
        /// Restore a captured state (the model names a state it refuses).
        pub unsafe extern "C" fn fmi2SetFMUstate(
            c: fmi2Component,
            FMUstate: fmi2FMUstate,
        ) -> fmi2Status {
            unsafe { $crate::abi::fmi2SetFMUstate::<$model>(c, FMUstate) }
        }

        #[unsafe(no_mangle)]
        /// Free a captured state; NULL is ignored.
        pub unsafe extern "C" fn fmi2FreeFMUstate(
            c: fmi2Component,
            FMUstate: *mut fmi2FMUstate,
        ) -> fmi2Status {
            unsafe { $crate::abi::fmi2FreeFMUstate::<$model>(c, FMUstate) }
        }

        #[unsafe(no_mangle)]
        /// Bytes of the serialized state.
        pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
            c: fmi2Component,
            FMUstate: fmi2FMUstate,
            size: *mut usize,
        ) -> fmi2Status {
            unsafe { $crate::abi::fmi2SerializedFMUstateSize::<$model>(c, FMUstate, size) }
        }

        #[unsafe(no_mangle)]
        /// Serialize a captured state into `serializedState` (at least the size above).
        pub unsafe extern "C" fn fmi2SerializeFMUstate(
            c: fmi2Component,
            FMUstate: fmi2FMUstate,
            serializedState: *mut fmi2Byte,
            size: usize,
        ) -> fmi2Status {
            unsafe {
                $crate::abi::fmi2SerializeFMUstate::<$model>(c, FMUstate, serializedState, size)
            }
        }

        #[unsafe(no_mangle)]
        /// A captured state from serialized bytes; a foreign, truncated or corrupted blob is refused.
        pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
            c: fmi2Component,
            serializedState: *const fmi2Byte,
            size: usize,
            FMUstate: *mut fmi2FMUstate,
        ) -> fmi2Status {
            unsafe {
                $crate::abi::fmi2DeSerializeFMUstate::<$model>(c, serializedState, size, FMUstate)
            }
        }

        #[unsafe(no_mangle)]
        /// Not provided (`providesDirectionalDerivative = false`): an error.
        pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
            c: fmi2Component,
            _vUnknown_ref: *const fmi2ValueReference,
            _nUnknown: usize,
            _vKnown_ref: *const fmi2ValueReference,
            _nKnown: usize,
            _dvKnown: *const fmi2Real,
            _dvUnknown: *mut fmi2Real,
        ) -> fmi2Status {
            unsafe {
                $crate::abi::fmi2GetDirectionalDerivative::<$model>(
                    c,
                    _vUnknown_ref,
                    _nUnknown,
                    _vKnown_ref,
                    _nKnown,
                    _dvKnown,
                    _dvUnknown,
                )
            }
        }

        #[unsafe(no_mangle)]
        /// Not provided (`canInterpolateInputs = false`): an error.
        pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
            c: fmi2Component,
            _vr: *const fmi2ValueReference,
            _nvr: usize,
            _order: *const fmi2Integer,
            _value: *const fmi2Real,
        ) -> fmi2Status {
            unsafe {
                $crate::abi::fmi2SetRealInputDerivatives::<$model>(c, _vr, _nvr, _order, _value)
            }
        }

        #[unsafe(no_mangle)]
        /// Not provided (`maxOutputDerivativeOrder = 0`): an error.
        pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
            c: fmi2Component,
            _vr: *const fmi2ValueReference,
            _nvr: usize,
            _order: *const fmi2Integer,
            _value: *mut fmi2Real,
        ) -> fmi2Status {
            unsafe {
                $crate::abi::fmi2GetRealOutputDerivatives::<$model>(c, _vr, _nvr, _order, _value)
            }
        }

        #[unsafe(no_mangle)]
        /// Advance from `currentCommunicationPoint` by `communicationStepSize`; a failed step leaves the instance in Error at the last good state.
        pub unsafe extern "C" fn fmi2DoStep(
            c: fmi2Component,
            currentCommunicationPoint: fmi2Real,
            communicationStepSize: fmi2Real,
            _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
        ) -> fmi2Status {
            unsafe {
                $crate::abi::fmi2DoStep::<$model>(
                    c,
                    currentCommunicationPoint,
                    communicationStepSize,
                    _noSetFMUStatePriorToCurrentPoint,
                )
            }
        }

        #[unsafe(no_mangle)]
        /// Steps run synchronously: nothing to cancel, an error.
        pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
            unsafe { $crate::abi::fmi2CancelStep::<$model>(c) }
        }

        #[unsafe(no_mangle)]
        /// Steps are synchronous: no asynchronous status to report, Discard.
        pub unsafe extern "C" fn fmi2GetStatus(
            c: fmi2Component,
            s: c_int,
            value: *mut fmi2Status,
        ) -> fmi2Status {
            unsafe { $crate::abi::fmi2GetStatus::<$model>(c, s, value) }
        }

        #[unsafe(no_mangle)]
        /// `fmi2LastSuccessfulTime`: the host time reached; other kinds Discard.
        pub unsafe extern "C" fn fmi2GetRealStatus(
            c: fmi2Component,
            s: c_int,
            value: *mut fmi2Real,
        ) -> fmi2Status {
            unsafe { $crate::abi::fmi2GetRealStatus::<$model>(c, s, value) }
        }

        #[unsafe(no_mangle)]
        /// No integer status: Discard.
        pub unsafe extern "C" fn fmi2GetIntegerStatus(
            c: fmi2Component,
            s: c_int,
            value: *mut fmi2Integer,
        ) -> fmi2Status {
            unsafe { $crate::abi::fmi2GetIntegerStatus::<$model>(c, s, value) }
        }

        #[unsafe(no_mangle)]
        /// `fmi2Terminated`: false (the FMU never asks to stop); other kinds Discard.
        pub unsafe extern "C" fn fmi2GetBooleanStatus(
            c: fmi2Component,
            s: c_int,
            value: *mut fmi2Boolean,
        ) -> fmi2Status {
            unsafe { $crate::abi::fmi2GetBooleanStatus::<$model>(c, s, value) }
        }

        #[unsafe(no_mangle)]
        /// No string status: Discard.
        pub unsafe extern "C" fn fmi2GetStringStatus(
            c: fmi2Component,
            s: c_int,
            value: *mut fmi2String,
        ) -> fmi2Status {
            unsafe { $crate::abi::fmi2GetStringStatus::<$model>(c, s, value) }
        }
    };
}
