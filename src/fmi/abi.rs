//! The 34 common and Co-Simulation functions of FMI 2.0, unprefixed, as C
//! symbols. Every entry point is a few lines: null check, the mode check
//! from the one table in [`super::modes`], `catch_unwind` around a safe
//! [`Instance`] method, the `Result` mapped to an `fmi2Status` and logged.
//! A panic becomes `fmi2Fatal` plus a log line, never an abort.
//!
//! Safety: every function follows the FMI 2.0 contract: `c` is NULL or an
//! instance from `fmi2Instantiate` not yet freed, array arguments hold the
//! stated number of elements, strings are NUL-terminated. Nothing else is
//! assumed; no global or thread-local mutable state exists.

#![allow(non_snake_case, clippy::missing_safety_doc)]

use super::fmu_state::FmuState;
use super::instance::{FmiError, FmiResult, Instance, error};
use super::log::{self, Category, Logger};
use super::modes::{Func, Mode};
use super::resources;
use super::types::*;
use std::ffi::{CStr, CString, c_int};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::ptr::null_mut;

/// Tags a live FMU state so a foreign pointer is refused.
const SAVED_MAGIC: u64 = 0x7465_7468_6e65_7431;

struct Saved {
    magic: u64,
    st: FmuState,
}

fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// Null check, mode check, catch_unwind, status mapping and logging.
unsafe fn with(
    c: fmi2Component,
    f: Func,
    body: impl FnOnce(&mut Instance) -> FmiResult,
) -> fmi2Status {
    if c.is_null() {
        return fmi2Status::Error;
    }
    let p = c as *mut Instance;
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

unsafe fn saved<'a>(s: fmi2FMUstate) -> Result<&'a mut Saved, FmiError> {
    let p = s as *mut Saved;
    match unsafe { p.as_mut() } {
        Some(x) if x.magic == SAVED_MAGIC => Ok(x),
        Some(_) => Err(error("FMUstate is not an FMU state of this FMU")),
        None => Err(error("FMUstate is NULL")),
    }
}

/// Store `st` in `*slot`, reusing the state already there.
unsafe fn store(slot: *mut fmi2FMUstate, st: FmuState) -> FmiResult {
    let slot = unsafe { out(slot, "FMUstate")? };
    if slot.is_null() {
        *slot = Box::into_raw(Box::new(Saved {
            magic: SAVED_MAGIC,
            st,
        })) as fmi2FMUstate;
    } else {
        unsafe { saved(*slot)? }.st = st;
    }
    Ok(fmi2Status::OK)
}

fn worst(a: fmi2Status, b: fmi2Status) -> fmi2Status {
    a.max(b)
}

// ---- common functions ----

#[unsafe(no_mangle)]
/// `"default"`: the standard's platform types.
pub extern "C" fn fmi2GetTypesPlatform() -> *const fmi2Char {
    c"default".as_ptr()
}

#[unsafe(no_mangle)]
/// `"2.0"`.
pub extern "C" fn fmi2GetVersion() -> *const fmi2Char {
    c"2.0".as_ptr()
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
        with(c, Func::SetDebugLogging, |inst| {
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
    let _ = visible;
    catch_unwind(|| unsafe {
        instantiate(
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

unsafe fn instantiate(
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
    let expected = super::guid();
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
    Box::into_raw(Box::new(Instance::new(log, resource_dir))) as fmi2Component
}

#[unsafe(no_mangle)]
/// Free the instance; NULL is ignored.
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    // SAFETY: `c` came from fmi2Instantiate and is freed once (FMI contract).
    let _ = catch_unwind(|| drop(unsafe { Box::from_raw(c as *mut Instance) }));
}

#[unsafe(no_mangle)]
/// Start and stop time of the experiment; a tolerance is logged and ignored (set `solver.rtol`).
pub unsafe extern "C" fn fmi2SetupExperiment(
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
        with(c, Func::SetupExperiment, |i| {
            i.setup_experiment(tol, startTime, stop)
        })
    }
}

#[unsafe(no_mangle)]
/// Enter initialization mode: parameters and inputs may be set.
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    unsafe {
        with(
            c,
            Func::EnterInitializationMode,
            Instance::enter_initialization,
        )
    }
}

#[unsafe(no_mangle)]
/// Build the scene from the parameters; on a scene error the instance stays in initialization mode.
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    unsafe {
        with(
            c,
            Func::ExitInitializationMode,
            Instance::exit_initialization,
        )
    }
}

#[unsafe(no_mangle)]
/// Stop stepping; outputs stay readable.
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    unsafe { with(c, Func::Terminate, Instance::terminate) }
}

#[unsafe(no_mangle)]
/// Back to the just-instantiated state (logger settings kept).
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    unsafe { with(c, Func::Reset, Instance::reset) }
}

// ---- getters and setters ----

#[unsafe(no_mangle)]
/// Real parameters, inputs and outputs (outputs at the last communication point).
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        with(c, Func::GetReal, |inst| {
            let (vrs, vals) = (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?);
            for (r, v) in vrs.iter().zip(vals) {
                *v = inst.get_real(*r)?;
            }
            Ok(fmi2Status::OK)
        })
    }
}

#[unsafe(no_mangle)]
/// Integer and Enumeration parameters and outputs.
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe {
        with(c, Func::GetInteger, |inst| {
            let (vrs, vals) = (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?);
            for (r, v) in vrs.iter().zip(vals) {
                *v = inst.get_integer(*r)?;
            }
            Ok(fmi2Status::OK)
        })
    }
}

#[unsafe(no_mangle)]
/// Boolean outputs (`contact.impact`).
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with(c, Func::GetBoolean, |inst| {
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

#[unsafe(no_mangle)]
/// The `scene` parameter; the strings live until the next call on the instance.
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe {
        with(c, Func::GetString, |inst| {
            let (vrs, vals) = (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?);
            for (r, v) in vrs.iter().zip(vals) {
                *v = inst.get_string(*r)?;
            }
            Ok(fmi2Status::OK)
        })
    }
}

#[unsafe(no_mangle)]
/// Real parameters (before initialization ends) and inputs; non-finite values are refused.
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    unsafe {
        with(c, Func::SetReal, |inst| {
            let (vrs, vals) = (slice(vr, nvr, "vr")?, slice(value, nvr, "value")?);
            vrs.iter().zip(vals).try_fold(fmi2Status::OK, |s, (r, v)| {
                Ok(worst(s, inst.set_real(*r, *v)?))
            })
        })
    }
}

#[unsafe(no_mangle)]
/// Integer and Enumeration parameters.
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    unsafe {
        with(c, Func::SetInteger, |inst| {
            let (vrs, vals) = (slice(vr, nvr, "vr")?, slice(value, nvr, "value")?);
            vrs.iter().zip(vals).try_fold(fmi2Status::OK, |s, (r, v)| {
                Ok(worst(s, inst.set_integer(*r, *v)?))
            })
        })
    }
}

#[unsafe(no_mangle)]
/// No Boolean variable is settable: always an error naming it.
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with(c, Func::SetBoolean, |inst| {
            let (vrs, vals) = (slice(vr, nvr, "vr")?, slice(value, nvr, "value")?);
            vrs.iter().zip(vals).try_fold(fmi2Status::OK, |s, (r, v)| {
                Ok(worst(s, inst.set_boolean(*r, *v != FMI2_FALSE)?))
            })
        })
    }
}

#[unsafe(no_mangle)]
/// The `scene` parameter.
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    unsafe {
        with(c, Func::SetString, |inst| {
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

#[unsafe(no_mangle)]
/// Capture the whole instance state (reusing `*FMUstate` when it holds one).
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        with(c, Func::GetFmuState, |inst| {
            store(FMUstate, inst.get_fmu_state())
        })
    }
}

#[unsafe(no_mangle)]
/// Restore a captured state; a state of other parameter values is refused.
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    unsafe {
        with(c, Func::SetFmuState, |inst| {
            inst.set_fmu_state(&saved(FMUstate)?.st)
        })
    }
}

#[unsafe(no_mangle)]
/// Free a captured state; NULL is ignored.
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        with(c, Func::FreeFmuState, |_| {
            let slot = out(FMUstate, "FMUstate")?;
            if !slot.is_null() {
                saved(*slot)?;
                drop(Box::from_raw(*slot as *mut Saved));
                *slot = null_mut();
            }
            Ok(fmi2Status::OK)
        })
    }
}

#[unsafe(no_mangle)]
/// Bytes of the serialized state.
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    unsafe {
        with(c, Func::SerializedFmuStateSize, |_| {
            *out(size, "size")? = saved(FMUstate)?.st.serialize(&super::guid()).len();
            Ok(fmi2Status::OK)
        })
    }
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
        with(c, Func::SerializeFmuState, |_| {
            let bytes = saved(FMUstate)?.st.serialize(&super::guid());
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

#[unsafe(no_mangle)]
/// A captured state from serialized bytes; a foreign, truncated or corrupted blob is refused.
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        with(c, Func::DeSerializeFmuState, |_| {
            let bytes = slice(serializedState as *const u8, size, "serializedState")?;
            let st = FmuState::deserialize(bytes, &super::guid()).map_err(error)?;
            store(FMUstate, st)
        })
    }
}

// ---- not provided (declared so in modelDescription.xml) ----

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
        with(c, Func::GetDirectionalDerivative, |_| {
            Err(error(
                "not provided (providesDirectionalDerivative = false)",
            ))
        })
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
        with(c, Func::SetRealInputDerivatives, |_| {
            Err(error(
                "not provided (canInterpolateInputs = false): inputs are held constant over a step",
            ))
        })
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
        with(c, Func::GetRealOutputDerivatives, |_| {
            Err(error("not provided (maxOutputDerivativeOrder = 0)"))
        })
    }
}

// ---- stepping and status ----

#[unsafe(no_mangle)]
/// Advance from `currentCommunicationPoint` by `communicationStepSize`; a failed step leaves the instance in Error at the last good state.
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with(c, Func::DoStep, |i| {
            i.do_step(currentCommunicationPoint, communicationStepSize)
        })
    }
}

#[unsafe(no_mangle)]
/// Steps run synchronously: nothing to cancel, an error.
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    unsafe {
        with(c, Func::CancelStep, |_| {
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

#[unsafe(no_mangle)]
/// Steps are synchronous: no asynchronous status to report, Discard.
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    s: c_int,
    value: *mut fmi2Status,
) -> fmi2Status {
    unsafe {
        with(c, Func::GetStatus, |inst| {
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

#[unsafe(no_mangle)]
/// `fmi2LastSuccessfulTime`: the host time reached; other kinds Discard.
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: c_int,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        with(c, Func::GetRealStatus, |inst| {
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

#[unsafe(no_mangle)]
/// No integer status: Discard.
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: c_int,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe {
        with(c, Func::GetIntegerStatus, |_| {
            out(value, "value")?;
            Err(discard("Integer", s))
        })
    }
}

#[unsafe(no_mangle)]
/// `fmi2Terminated`: false (the FMU never asks to stop); other kinds Discard.
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: c_int,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with(c, Func::GetBooleanStatus, |_| {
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

#[unsafe(no_mangle)]
/// No string status: Discard.
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: c_int,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe {
        with(c, Func::GetStringStatus, |_| {
            out(value, "value")?;
            Err(discard("String", s))
        })
    }
}
