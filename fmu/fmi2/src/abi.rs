//! The 34 common and Co-Simulation functions of FMI 2.0 for any [`Model`],
//! as generic functions; [`crate::export_fmi2`] makes them the C symbols
//! of one model's shared library. Every entry point is a few lines: null
//! check, the mode check from the one table in [`crate::modes`],
//! `catch_unwind` around a safe [`Instance`] method, the `Result` mapped to
//! an `fmi2Status` and logged. A panic becomes `fmi2Fatal` plus a log
//! line, never an abort.
//!
//! Safety: every function follows the FMI 2.0 contract: `c` is NULL or an
//! instance from `fmi2Instantiate` not yet freed, array arguments hold the
//! stated number of elements, strings are NUL-terminated. Nothing else is
//! assumed; no global or thread-local mutable state exists.

use crate::instance::Instance;
use crate::log::{self, Category, Logger};
use crate::model::{FmiError, FmiResult, Model, error};
use crate::modes::{Func, Mode};
use crate::resources;
use crate::state::{self, FmuState};
use crate::types::*;
use std::ffi::{CStr, CString, c_int};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::ptr::null_mut;

/// Tags a live FMU state so a foreign pointer is refused.
const SAVED_MAGIC: u64 = 0x7465_7468_6e65_7431;

struct Saved<S> {
    magic: u64,
    st: FmuState<S>,
}

fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// Null check, mode check, catch_unwind, status mapping and logging.
unsafe fn with<M: Model>(
    c: fmi2Component,
    f: Func,
    body: impl FnOnce(&mut Instance<M>) -> FmiResult,
) -> fmi2Status {
    if c.is_null() {
        return fmi2Status::Error;
    }
    let p = c as *mut Instance<M>;
    let name = f.name();
    // SAFETY: `c` is a live instance (FMI contract).
    let mode = unsafe { (*p).mode };
    if !f.allowed_in(mode) {
        let msg = format!(
            "{name}: not allowed in mode {mode:?}, expected one of {:?}",
            f.allowed_modes()
        );
        unsafe { &*p }
            .log
            .log(fmi2Status::Error, Category::StatusError, &msg);
        return fmi2Status::Error;
    }
    let r = catch_unwind(AssertUnwindSafe(|| body(unsafe { &mut *p })));
    let inst = unsafe { &mut *p };
    match r {
        Ok(Ok(s)) => s,
        Ok(Err(FmiError { status, message })) => {
            let cat = if status >= fmi2Status::Error {
                Category::StatusError
            } else {
                Category::StatusWarning
            };
            inst.log.log(status, cat, &format!("{name}: {message}"));
            status
        }
        Err(panic) => {
            inst.mode = Mode::Fatal;
            let msg = format!(
                "{name}: internal error ({}); the instance is unusable, free it",
                panic_text(&*panic)
            );
            inst.log.log(fmi2Status::Fatal, Category::StatusError, &msg);
            fmi2Status::Fatal
        }
    }
}

/// `n` elements at `p`; NULL is fine only when `n` is 0.
unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], FmiError> {
    if n == 0 {
        Ok(&[])
    } else if p.is_null() {
        Err(error(format!("{what} is NULL, expected {n} elements")))
    } else {
        Ok(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], FmiError> {
    if n == 0 {
        Ok(&mut [])
    } else if p.is_null() {
        Err(error(format!("{what} is NULL, expected {n} elements")))
    } else {
        Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

unsafe fn out<'a, T>(p: *mut T, what: &str) -> Result<&'a mut T, FmiError> {
    unsafe { p.as_mut() }.ok_or_else(|| error(format!("{what} is NULL")))
}

unsafe fn saved<'a, M: Model>(s: fmi2FMUstate) -> Result<&'a mut Saved<M::State>, FmiError> {
    let p = s as *mut Saved<M::State>;
    match unsafe { p.as_mut() } {
        Some(x) if x.magic == SAVED_MAGIC => Ok(x),
        Some(_) => Err(error("FMUstate is not an FMU state of this FMU")),
        None => Err(error("FMUstate is NULL")),
    }
}

/// Store `st` in `*slot`, reusing the state already there.
unsafe fn store<M: Model>(slot: *mut fmi2FMUstate, st: FmuState<M::State>) -> FmiResult {
    let slot = unsafe { out(slot, "FMUstate")? };
    if slot.is_null() {
        *slot = Box::into_raw(Box::new(Saved {
            magic: SAVED_MAGIC,
            st,
        })) as fmi2FMUstate;
    } else {
        unsafe { saved::<M>(*slot)? }.st = st;
    }
    Ok(fmi2Status::OK)
}

fn worst(a: fmi2Status, b: fmi2Status) -> fmi2Status {
    a.max(b)
}

/// The blob of a captured state.
fn serialized<M: Model>(st: &FmuState<M::State>) -> Vec<u8> {
    st.serialize(
        M::info(),
        &crate::xml::guid(M::info()),
        &M::encode(&st.model),
    )
}

// ---- common functions ----

/// `"default"`: the standard's platform types.
pub fn fmi2GetTypesPlatform() -> *const fmi2Char {
    c"default".as_ptr()
}

/// `"2.0"`.
pub fn fmi2GetVersion() -> *const fmi2Char {
    c"2.0".as_ptr()
}

/// Switch log categories on or off (all of them when `nCategories` is 0); errors and warnings are on until switched off.
pub unsafe fn fmi2SetDebugLogging<M: Model>(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    unsafe {
        with::<M>(c, Func::SetDebugLogging, |inst| {
            let on = loggingOn != FMI2_FALSE;
            if nCategories == 0 {
                inst.log.set_all(on);
                return Ok(fmi2Status::OK);
            }
            for (k, &name) in slice(categories, nCategories, "categories")?
                .iter()
                .enumerate()
            {
                let name = (!name.is_null())
                    .then(|| CStr::from_ptr(name).to_string_lossy())
                    .ok_or_else(|| error(format!("categories[{k}] is NULL")))?;
                let cat = Category::from_name(&name).ok_or_else(|| {
                    let all: Vec<&str> = log::CATEGORIES.iter().map(|c| c.1).collect();
                    error(format!(
                        "categories[{k}] = \"{name}\": expected one of {}",
                        all.join(", ")
                    ))
                })?;
                inst.log.set(cat, on);
            }
            Ok(fmi2Status::OK)
        })
    }
}

/// A new Co-Simulation instance, or NULL with a logged reason (wrong GUID, type or resource URI).
pub unsafe fn fmi2Instantiate<M: Model>(
    instanceName: fmi2String,
    fmuType: c_int,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let _ = visible;
    catch_unwind(|| unsafe {
        instantiate::<M>(
            instanceName,
            fmuType,
            fmuGUID,
            fmuResourceLocation,
            functions,
            loggingOn,
        )
    })
    .unwrap_or(null_mut())
}

unsafe fn instantiate<M: Model>(
    instance_name: fmi2String,
    fmu_type: c_int,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    // without callbacks or a logger nobody can be told why: just refuse
    let Some(cb) = (unsafe { functions.as_ref() }).copied() else {
        return null_mut();
    };
    if cb.logger.is_none() {
        return null_mut();
    }
    let name = match unsafe { instance_name.as_ref() } {
        Some(_) => unsafe { CStr::from_ptr(instance_name) }.to_owned(),
        None => CString::default(),
    };
    let refuse = |msg: String| {
        log::send(
            &cb,
            &name,
            fmi2Status::Error,
            Category::StatusError,
            &format!("fmi2Instantiate: {msg}"),
        );
        null_mut()
    };
    if name.is_empty() {
        return refuse("instanceName is NULL or empty: expected a name".into());
    }
    if fmu_type != FMI2_CO_SIMULATION {
        return refuse(format!(
            "fmuType = {fmu_type}: expected fmi2CoSimulation ({FMI2_CO_SIMULATION}); this FMU has no Model Exchange interface"
        ));
    }
    let expected = crate::xml::guid(M::info());
    let given = (!guid.is_null()).then(|| {
        unsafe { CStr::from_ptr(guid) }
            .to_string_lossy()
            .into_owned()
    });
    if given.as_deref() != Some(expected.as_str()) {
        return refuse(format!(
            "fmuGUID = {}: expected {expected}",
            given.as_deref().unwrap_or("NULL")
        ));
    }
    let log = Logger::new(cb, name, logging_on != FMI2_FALSE);
    let resource_dir = if resource_location.is_null() {
        resources::default_resource_dir()
    } else {
        let uri = unsafe { CStr::from_ptr(resource_location) }.to_string_lossy();
        match resources::path_from_uri(&uri) {
            Ok(p) => Some(p),
            Err(e) => {
                let msg = format!(
                    "fmi2Instantiate: fmuResourceLocation: {e}; scene files are looked up in the working directory only"
                );
                log.log(fmi2Status::Warning, Category::StatusWarning, &msg);
                None
            }
        }
    };
    let dir = resource_dir
        .as_ref()
        .map(|p| p.display().to_string())
        .unwrap_or_else(|| "none".into());
    log.log(
        fmi2Status::OK,
        Category::Events,
        &format!("fmi2Instantiate: resources in {dir}"),
    );
    Box::into_raw(Box::new(Instance::<M>::new(log, resource_dir))) as fmi2Component
}

/// Free the instance; NULL is ignored.
pub unsafe fn fmi2FreeInstance<M: Model>(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    // SAFETY: `c` came from fmi2Instantiate and is freed once (FMI contract).
    let _ = catch_unwind(|| drop(unsafe { Box::from_raw(c as *mut Instance<M>) }));
}

/// Start and stop time of the experiment; a tolerance is logged and ignored (models have their own tolerance parameters).
pub unsafe fn fmi2SetupExperiment<M: Model>(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    let tol = (toleranceDefined != FMI2_FALSE).then_some(tolerance);
    let stop = (stopTimeDefined != FMI2_FALSE).then_some(stopTime);
    unsafe {
        with::<M>(c, Func::SetupExperiment, |i| {
            i.setup_experiment(tol, startTime, stop)
        })
    }
}

/// Enter initialization mode: parameters and inputs may be set.
pub unsafe fn fmi2EnterInitializationMode<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        with::<M>(
            c,
            Func::EnterInitializationMode,
            Instance::<M>::enter_initialization,
        )
    }
}

/// Make the model ready from its parameters; on an error the instance stays in initialization mode.
pub unsafe fn fmi2ExitInitializationMode<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        with::<M>(
            c,
            Func::ExitInitializationMode,
            Instance::<M>::exit_initialization,
        )
    }
}

/// Stop stepping; outputs stay readable.
pub unsafe fn fmi2Terminate<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe { with::<M>(c, Func::Terminate, Instance::<M>::terminate) }
}

/// Back to the just-instantiated state (logger settings kept).
pub unsafe fn fmi2Reset<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe { with::<M>(c, Func::Reset, Instance::<M>::reset) }
}

// ---- getters and setters ----

/// Real parameters, inputs and outputs (outputs at the last communication point).
pub unsafe fn fmi2GetReal<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        with::<M>(c, Func::GetReal, |inst| {
            let (vrs, vals) = (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?);
            for (r, v) in vrs.iter().zip(vals) {
                *v = inst.get_real(*r)?;
            }
            Ok(fmi2Status::OK)
        })
    }
}

/// Integer and Enumeration parameters and outputs.
pub unsafe fn fmi2GetInteger<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe {
        with::<M>(c, Func::GetInteger, |inst| {
            let (vrs, vals) = (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?);
            for (r, v) in vrs.iter().zip(vals) {
                *v = inst.get_integer(*r)?;
            }
            Ok(fmi2Status::OK)
        })
    }
}

/// Boolean parameters, inputs and outputs.
pub unsafe fn fmi2GetBoolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with::<M>(c, Func::GetBoolean, |inst| {
            let (vrs, vals) = (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?);
            for (r, v) in vrs.iter().zip(vals) {
                *v = if inst.get_boolean(*r)? {
                    FMI2_TRUE
                } else {
                    FMI2_FALSE
                };
            }
            Ok(fmi2Status::OK)
        })
    }
}

/// String variables; the strings live until the next call on the instance.
pub unsafe fn fmi2GetString<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe {
        with::<M>(c, Func::GetString, |inst| {
            let (vrs, vals) = (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?);
            for (r, v) in vrs.iter().zip(vals) {
                *v = inst.get_string(*r)?.as_ptr();
            }
            Ok(fmi2Status::OK)
        })
    }
}

/// Real parameters (before initialization ends) and inputs; non-finite values are refused.
pub unsafe fn fmi2SetReal<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    unsafe {
        with::<M>(c, Func::SetReal, |inst| {
            let (vrs, vals) = (slice(vr, nvr, "vr")?, slice(value, nvr, "value")?);
            // all or nothing: every element checked before any is set
            for (r, v) in vrs.iter().zip(vals) {
                inst.check_real(*r, *v)?;
            }
            vrs.iter().zip(vals).try_fold(fmi2Status::OK, |s, (r, v)| {
                Ok(worst(s, inst.set_real(*r, *v)?))
            })
        })
    }
}

/// Integer and Enumeration parameters and inputs.
pub unsafe fn fmi2SetInteger<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    unsafe {
        with::<M>(c, Func::SetInteger, |inst| {
            let (vrs, vals) = (slice(vr, nvr, "vr")?, slice(value, nvr, "value")?);
            for (r, v) in vrs.iter().zip(vals) {
                inst.check_integer(*r, *v)?;
            }
            vrs.iter().zip(vals).try_fold(fmi2Status::OK, |s, (r, v)| {
                Ok(worst(s, inst.set_integer(*r, *v)?))
            })
        })
    }
}

/// Boolean parameters and inputs.
pub unsafe fn fmi2SetBoolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with::<M>(c, Func::SetBoolean, |inst| {
            let (vrs, vals) = (slice(vr, nvr, "vr")?, slice(value, nvr, "value")?);
            vrs.iter().zip(vals).try_fold(fmi2Status::OK, |s, (r, v)| {
                Ok(worst(s, inst.set_boolean(*r, *v != FMI2_FALSE)?))
            })
        })
    }
}

/// String parameters and inputs.
pub unsafe fn fmi2SetString<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    unsafe {
        with::<M>(c, Func::SetString, |inst| {
            let (vrs, vals) = (slice(vr, nvr, "vr")?, slice(value, nvr, "value")?);
            vrs.iter()
                .zip(vals)
                .enumerate()
                .try_fold(fmi2Status::OK, |s, (k, (r, v))| {
                    if v.is_null() {
                        return Err(error(format!(
                            "value[{k}] (value reference {r}) is NULL, expected a string"
                        )));
                    }
                    let text = CStr::from_ptr(*v).to_str().map_err(|_| {
                        error(format!("value[{k}] (value reference {r}) is not UTF-8"))
                    })?;
                    Ok(worst(s, inst.set_string(*r, text)?))
                })
        })
    }
}

// ---- FMU state ----

/// Capture the whole instance state (reusing `*FMUstate` when it holds one).
pub unsafe fn fmi2GetFMUstate<M: Model>(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        with::<M>(c, Func::GetFmuState, |inst| {
            store::<M>(FMUstate, inst.get_fmu_state())
        })
    }
}

/// Restore a captured state (the model names a state it refuses).
pub unsafe fn fmi2SetFMUstate<M: Model>(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    unsafe {
        with::<M>(c, Func::SetFmuState, |inst| {
            inst.set_fmu_state(&saved::<M>(FMUstate)?.st)
        })
    }
}

/// Free a captured state; NULL is ignored.
pub unsafe fn fmi2FreeFMUstate<M: Model>(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        with::<M>(c, Func::FreeFmuState, |_| {
            let slot = out(FMUstate, "FMUstate")?;
            if !slot.is_null() {
                saved::<M>(*slot)?;
                drop(Box::from_raw(*slot as *mut Saved<M::State>));
                *slot = null_mut();
            }
            Ok(fmi2Status::OK)
        })
    }
}

/// Bytes of the serialized state.
pub unsafe fn fmi2SerializedFMUstateSize<M: Model>(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    unsafe {
        with::<M>(c, Func::SerializedFmuStateSize, |_| {
            *out(size, "size")? = serialized::<M>(&saved::<M>(FMUstate)?.st).len();
            Ok(fmi2Status::OK)
        })
    }
}

/// Serialize a captured state into `serializedState` (at least the size above).
pub unsafe fn fmi2SerializeFMUstate<M: Model>(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    unsafe {
        with::<M>(c, Func::SerializeFmuState, |_| {
            let bytes = serialized::<M>(&saved::<M>(FMUstate)?.st);
            if size < bytes.len() {
                return Err(error(format!(
                    "size = {size}: expected >= {} (fmi2SerializedFMUstateSize)",
                    bytes.len()
                )));
            }
            let dst = slice_mut(serializedState as *mut u8, bytes.len(), "serializedState")?;
            dst.copy_from_slice(&bytes);
            Ok(fmi2Status::OK)
        })
    }
}

/// A captured state from serialized bytes; a foreign, truncated or corrupted blob is refused.
pub unsafe fn fmi2DeSerializeFMUstate<M: Model>(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        with::<M>(c, Func::DeSerializeFmuState, |_| {
            let bytes = slice(serializedState as *const u8, size, "serializedState")?;
            let (frame, payload) =
                state::deserialize(bytes, M::info(), &crate::xml::guid(M::info()))
                    .map_err(error)?;
            let model = M::decode(payload).map_err(error)?;
            if let Some(t_s) = M::state_time_s(&model) {
                state::check_time(&frame, t_s).map_err(error)?;
            }
            store::<M>(
                FMUstate,
                FmuState {
                    model,
                    mode: frame.mode,
                    t_host_s: frame.t_host_s,
                    t_start_s: frame.t_start_s,
                    t_stop_s: frame.t_stop_s,
                },
            )
        })
    }
}

// ---- not provided (declared so in modelDescription.xml) ----

/// Not provided (`providesDirectionalDerivative = false`): an error.
pub unsafe fn fmi2GetDirectionalDerivative<M: Model>(
    c: fmi2Component,
    _vUnknown_ref: *const fmi2ValueReference,
    _nUnknown: usize,
    _vKnown_ref: *const fmi2ValueReference,
    _nKnown: usize,
    _dvKnown: *const fmi2Real,
    _dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        with::<M>(c, Func::GetDirectionalDerivative, |_| {
            Err(error(
                "not provided (providesDirectionalDerivative = false)",
            ))
        })
    }
}

/// Not provided (`canInterpolateInputs = false`): an error.
pub unsafe fn fmi2SetRealInputDerivatives<M: Model>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    unsafe {
        with::<M>(c, Func::SetRealInputDerivatives, |_| {
            Err(error(
                "not provided (canInterpolateInputs = false): inputs are held constant over a step",
            ))
        })
    }
}

/// Not provided (`maxOutputDerivativeOrder = 0`): an error.
pub unsafe fn fmi2GetRealOutputDerivatives<M: Model>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        with::<M>(c, Func::GetRealOutputDerivatives, |_| {
            Err(error("not provided (maxOutputDerivativeOrder = 0)"))
        })
    }
}

// ---- stepping and status ----

/// Advance from `currentCommunicationPoint` by `communicationStepSize`; a failed step leaves the instance in Error at the last good state.
pub unsafe fn fmi2DoStep<M: Model>(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with::<M>(c, Func::DoStep, |i| {
            i.do_step(currentCommunicationPoint, communicationStepSize)
        })
    }
}

/// Steps run synchronously: nothing to cancel, an error.
pub unsafe fn fmi2CancelStep<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        with::<M>(c, Func::CancelStep, |_| {
            Err(error(
                "steps run synchronously (canRunAsynchronuously = false): no step to cancel",
            ))
        })
    }
}

fn discard(what: &str, kind: c_int) -> FmiError {
    FmiError {
        status: fmi2Status::Discard,
        message: format!(
            "status kind {kind}: no {what} status of this kind (steps run synchronously)"
        ),
    }
}

/// Steps are synchronous: no asynchronous status to report, Discard.
pub unsafe fn fmi2GetStatus<M: Model>(
    c: fmi2Component,
    s: c_int,
    value: *mut fmi2Status,
) -> fmi2Status {
    unsafe {
        with::<M>(c, Func::GetStatus, |inst| {
            let v = out(value, "value")?;
            match s {
                FMI2_DO_STEP_STATUS => {
                    *v = if inst.mode == Mode::Error {
                        fmi2Status::Error
                    } else {
                        fmi2Status::OK
                    };
                    Ok(fmi2Status::OK)
                }
                _ => Err(discard("fmi2Status", s)),
            }
        })
    }
}

/// `fmi2LastSuccessfulTime`: the host time reached; other kinds Discard.
pub unsafe fn fmi2GetRealStatus<M: Model>(
    c: fmi2Component,
    s: c_int,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        with::<M>(c, Func::GetRealStatus, |inst| {
            let v = out(value, "value")?;
            match s {
                FMI2_LAST_SUCCESSFUL_TIME => {
                    *v = inst.last_successful_time();
                    Ok(fmi2Status::OK)
                }
                _ => Err(discard("Real", s)),
            }
        })
    }
}

/// No integer status: Discard.
pub unsafe fn fmi2GetIntegerStatus<M: Model>(
    c: fmi2Component,
    s: c_int,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe {
        with::<M>(c, Func::GetIntegerStatus, |_| {
            out(value, "value")?;
            Err(discard("Integer", s))
        })
    }
}

/// `fmi2Terminated`: false (the FMU never asks to stop); other kinds Discard.
pub unsafe fn fmi2GetBooleanStatus<M: Model>(
    c: fmi2Component,
    s: c_int,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with::<M>(c, Func::GetBooleanStatus, |_| {
            let v = out(value, "value")?;
            match s {
                // the model never asks the master to end the simulation
                FMI2_TERMINATED => {
                    *v = FMI2_FALSE;
                    Ok(fmi2Status::OK)
                }
                _ => Err(discard("Boolean", s)),
            }
        })
    }
}

/// No string status: Discard.
pub unsafe fn fmi2GetStringStatus<M: Model>(
    c: fmi2Component,
    s: c_int,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe {
        with::<M>(c, Func::GetStringStatus, |_| {
            out(value, "value")?;
            Err(discard("String", s))
        })
    }
}
