//! The exported FMI 2.0 functions, called from Rust through the rlib as a
//! host would call them: instantiation refusals, the set/get round trip of
//! every value reference, stepping the `tug` scene against momentum and
//! energy balances, error paths, FMU state save/restore/serialize, instance
//! independence (also across threads), and the exported symbol set.

use std::ffi::{CStr, CString, c_char, c_void};
use std::ptr::{null, null_mut};
use std::sync::Mutex;
use tethernet::fmi::types::*;
use tethernet::fmi::variables::{self, Causality, Start, VARIABLES, VarType};
use tethernet::fmi::*;

type Log = Mutex<Vec<String>>;

/// Non-variadic stand-in for the host's variadic logger: the FMU never
/// passes variadic arguments (its messages hold no format directives), and
/// on x86_64 System V a call through the variadic type with only the fixed
/// arguments lands in this function unchanged.
unsafe extern "C" fn logger(
    env: fmi2ComponentEnvironment,
    name: fmi2String,
    status: fmi2Status,
    cat: fmi2String,
    msg: fmi2String,
) {
    let log = unsafe { &*(env as *const Log) };
    let s = |p: *const c_char| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
    log.lock()
        .unwrap()
        .push(format!("{} [{status:?}] {}: {}", s(name), s(cat), s(msg)));
}

type Plain =
    unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String);
type Variadic = unsafe extern "C" fn(
    fmi2ComponentEnvironment,
    fmi2String,
    fmi2Status,
    fmi2String,
    fmi2String,
    ...
);

fn callbacks(log: &Log) -> fmi2CallbackFunctions {
    let plain: Plain = logger;
    // SAFETY: see `logger`; same ABI for the fixed arguments.
    let variadic = unsafe { std::mem::transmute::<Plain, Variadic>(plain) };
    fmi2CallbackFunctions {
        logger: Some(variadic),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: log as *const Log as *mut c_void,
    }
}

fn vr(name: &str) -> u32 {
    variables::by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr
}

struct Fmu {
    c: fmi2Component,
    log: Box<Log>,
}

// An instance is used by one thread at a time (moved, never shared).
unsafe impl Send for Fmu {}

impl Fmu {
    fn with(resources: Option<&str>, logging_on: bool) -> Fmu {
        let log = Box::new(Log::default());
        let cb = callbacks(&log);
        let guid = CString::new(guid()).unwrap();
        let res = resources.map(|r| CString::new(r).unwrap());
        let res_ptr = res.as_ref().map_or(null(), |r| r.as_ptr());
        let c = unsafe {
            fmi2Instantiate(
                c"inst".as_ptr(),
                1,
                guid.as_ptr(),
                res_ptr,
                &cb,
                0,
                logging_on as i32,
            )
        };
        assert!(
            !c.is_null(),
            "fmi2Instantiate refused: {:?}",
            log.lock().unwrap()
        );
        Fmu { c, log }
    }
    fn new() -> Fmu {
        Fmu::with(None, false)
    }
    fn messages(&self) -> Vec<String> {
        self.log.lock().unwrap().clone()
    }
    fn last_message(&self) -> String {
        self.messages().last().cloned().unwrap_or_default()
    }
    fn set_real(&self, name: &str, v: f64) -> fmi2Status {
        unsafe { fmi2SetReal(self.c, &vr(name), 1, &v) }
    }
    fn set_int(&self, name: &str, v: i32) -> fmi2Status {
        unsafe { fmi2SetInteger(self.c, &vr(name), 1, &v) }
    }
    fn set_string(&self, name: &str, v: &str) -> fmi2Status {
        let s = CString::new(v).unwrap();
        unsafe { fmi2SetString(self.c, &vr(name), 1, &s.as_ptr()) }
    }
    fn get_real(&self, name: &str) -> f64 {
        let mut v = f64::NAN;
        assert_eq!(
            unsafe { fmi2GetReal(self.c, &vr(name), 1, &mut v) },
            fmi2Status::OK,
            "{}",
            self.last_message()
        );
        v
    }
    fn get_int(&self, name: &str) -> i32 {
        let mut v = -99;
        assert_eq!(
            unsafe { fmi2GetInteger(self.c, &vr(name), 1, &mut v) },
            fmi2Status::OK,
            "{}",
            self.last_message()
        );
        v
    }
    fn setup(&self, stop: Option<f64>) -> fmi2Status {
        unsafe {
            fmi2SetupExperiment(
                self.c,
                0,
                0.0,
                0.0,
                stop.is_some() as i32,
                stop.unwrap_or(0.0),
            )
        }
    }
    fn enter(&self) -> fmi2Status {
        unsafe { fmi2EnterInitializationMode(self.c) }
    }
    fn exit(&self) -> fmi2Status {
        unsafe { fmi2ExitInitializationMode(self.c) }
    }
    fn init(&self) {
        assert_eq!(self.setup(None), fmi2Status::OK);
        assert_eq!(self.enter(), fmi2Status::OK);
        assert_eq!(self.exit(), fmi2Status::OK, "{:?}", self.messages());
    }
    fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { fmi2DoStep(self.c, t, h, 0) }
    }
    /// Every Real output and the evaluation counter, as bit patterns.
    fn real_outputs(&self) -> Vec<u64> {
        let vrs: Vec<u32> = VARIABLES
            .iter()
            .filter(|v| v.causality == Causality::Output && v.ty == VarType::Real)
            .map(|v| v.vr)
            .collect();
        let mut vals = vec![0.0; vrs.len()];
        assert_eq!(
            unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), vals.as_mut_ptr()) },
            fmi2Status::OK
        );
        let evals = self.get_int("work.rhs_evals");
        vals.iter()
            .map(|x| x.to_bits())
            .chain([evals as u64])
            .collect()
    }
    fn tug(thrust_n: f64) -> Fmu {
        let f = Fmu::new();
        assert_eq!(f.set_string("scene", "tug"), fmi2Status::OK);
        assert_eq!(f.set_real("thrust", thrust_n), fmi2Status::OK);
        f.init();
        f
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

/// fmi2GetFMUstate, then its serialized bytes; the state stays allocated.
fn get_and_serialize_state(f: &Fmu) -> (fmi2FMUstate, Vec<u8>) {
    let mut s: fmi2FMUstate = null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut s) }, fmi2Status::OK);
    let mut size = 0;
    assert_eq!(
        unsafe { fmi2SerializedFMUstateSize(f.c, s, &mut size) },
        fmi2Status::OK
    );
    let mut blob = vec![0u8; size];
    assert_eq!(
        unsafe { fmi2SerializeFMUstate(f.c, s, blob.as_mut_ptr() as *mut c_char, size) },
        fmi2Status::OK
    );
    (s, blob)
}

fn run_steps(f: &Fmu, t0: f64, h: f64, n: usize) -> f64 {
    let mut t = t0;
    for _ in 0..n {
        assert_eq!(f.step(t, h), fmi2Status::OK, "{}", f.last_message());
        t += h;
    }
    t
}

#[test]
fn instantiate_refuses_wrong_guid_model_exchange_and_null_logger() {
    let log = Log::default();
    let cb = callbacks(&log);
    let good = CString::new(guid()).unwrap();
    let bad = c"{00000000-0000-0000-0000-000000000000}";
    let last = || log.lock().unwrap().last().cloned().unwrap_or_default();
    assert!(
        unsafe { fmi2Instantiate(c"a".as_ptr(), 1, bad.as_ptr(), null(), &cb, 0, 0) }.is_null()
    );
    assert!(
        last().contains("fmuGUID = {00000000") && last().contains(&guid()),
        "{}",
        last()
    );
    assert!(
        unsafe { fmi2Instantiate(c"a".as_ptr(), 0, good.as_ptr(), null(), &cb, 0, 0) }.is_null()
    );
    assert!(last().contains("fmuType = 0"), "{}", last());
    assert!(unsafe { fmi2Instantiate(c"a".as_ptr(), 1, null(), null(), &cb, 0, 0) }.is_null());
    let no_logger = fmi2CallbackFunctions { logger: None, ..cb };
    assert!(
        unsafe { fmi2Instantiate(c"a".as_ptr(), 1, good.as_ptr(), null(), &no_logger, 0, 0) }
            .is_null()
    );
    assert!(
        unsafe { fmi2Instantiate(c"a".as_ptr(), 1, good.as_ptr(), null(), null(), 0, 0) }.is_null()
    );
    assert_eq!(unsafe { CStr::from_ptr(fmi2GetVersion()) }, c"2.0");
    assert_eq!(
        unsafe { CStr::from_ptr(fmi2GetTypesPlatform()) },
        c"default"
    );
}

#[test]
fn every_value_reference_round_trips_through_set_and_get() {
    let f = Fmu::new();
    assert_eq!(f.enter(), fmi2Status::OK);
    // the start values of the table
    for v in VARIABLES {
        match (v.ty, v.start) {
            (VarType::Real, Start::Real(x)) => assert_eq!(f.get_real(v.name), x, "{}", v.name),
            (VarType::Integer | VarType::Enumeration, Start::Integer(i)) => {
                assert_eq!(f.get_int(v.name), i, "{}", v.name)
            }
            _ => {}
        }
    }
    // distinct values: a dispatch mix-up shows as a wrong read-back
    for (k, v) in VARIABLES.iter().enumerate() {
        if v.causality == Causality::Output {
            let s = match v.ty {
                VarType::Real => f.set_real(v.name, 1.0),
                VarType::Integer => f.set_int(v.name, 1),
                _ => unsafe { fmi2SetBoolean(f.c, &v.vr, 1, &1) },
            };
            assert_eq!(
                s,
                fmi2Status::Error,
                "output {} must not be settable",
                v.name
            );
            assert!(f.last_message().contains(v.name), "{}", f.last_message());
            continue;
        }
        match v.ty {
            VarType::Real => {
                // inside a declared range, distinct per row
                let x = match v.range {
                    (Some(lo), Some(hi)) => lo + (hi - lo) * (0.1 + 0.01 * k as f64),
                    _ => 1.5 + k as f64,
                };
                let s = f.set_real(v.name, x);
                assert!(s <= fmi2Status::Warning, "{} {s:?}", v.name);
                assert_eq!(f.get_real(v.name), x, "{}", v.name);
            }
            VarType::Integer | VarType::Enumeration => {
                let x = if v.ty == VarType::Enumeration {
                    4
                } else {
                    3 + k as i32
                };
                assert_eq!(f.set_int(v.name, x), fmi2Status::OK);
                assert_eq!(f.get_int(v.name), x, "{}", v.name);
            }
            VarType::String => {
                assert_eq!(f.set_string(v.name, "tug"), fmi2Status::OK);
                let mut p: fmi2String = null();
                assert_eq!(
                    unsafe { fmi2GetString(f.c, &v.vr, 1, &mut p) },
                    fmi2Status::OK
                );
                assert_eq!(unsafe { CStr::from_ptr(p) }, c"tug");
            }
            VarType::Boolean => unreachable!("no Boolean inputs or parameters"),
        }
    }
    // a Real value reference read as Integer, and an unknown one, are refused
    let mut i = 0;
    assert_eq!(
        unsafe { fmi2GetInteger(f.c, &vr("thrust"), 1, &mut i) },
        fmi2Status::Error
    );
    assert_eq!(
        unsafe { fmi2SetReal(f.c, &999_999, 1, &0.0) },
        fmi2Status::Error
    );
    assert!(f.last_message().contains("999999"), "{}", f.last_message());
    // reset: parameters and inputs back to start values
    assert_eq!(unsafe { fmi2Reset(f.c) }, fmi2Status::OK);
    assert_eq!(f.enter(), fmi2Status::OK);
    assert_eq!(f.get_real("tether.damping_ratio"), -1.0);
    assert_eq!(f.get_real("thrust"), 0.0);
    assert_eq!(f.get_int("solver.method"), 1);
    let mut p: fmi2String = null();
    assert_eq!(
        unsafe { fmi2GetString(f.c, &vr("scene"), 1, &mut p) },
        fmi2Status::OK
    );
    assert_eq!(unsafe { CStr::from_ptr(p) }, c"iod");
    // outputs after initialization: tug.toml puts the chaser centre at z = 101.5 m, the target at 0
    assert_eq!(f.set_string("scene", "tug"), fmi2Status::OK);
    assert_eq!(f.exit(), fmi2Status::OK);
    assert_eq!(f.get_real("rel.distance"), 101.5);
    assert_eq!(f.get_real("rel.r_lvlh[3]"), -101.5);
    assert_eq!(f.get_real("target.q.w"), 1.0);
    let mut b = 7;
    assert_eq!(
        unsafe { fmi2GetBoolean(f.c, &vr("contact.impact"), 1, &mut b) },
        fmi2Status::OK
    );
    assert_eq!(b, 0);
}

#[test]
fn thrust_on_tug_gives_momentum_f_t_and_a_closed_energy_ledger() {
    let (thrust_n, h_s, n) = (800.0, 0.05, 200);
    let f = Fmu::tug(thrust_n);
    let mut t = 0.0;
    for k in 0..n {
        assert_eq!(f.step(t, h_s), fmi2Status::OK, "{}", f.last_message());
        t = (k + 1) as f64 * h_s;
    }
    let mut t_last = 0.0;
    assert_eq!(
        unsafe { fmi2GetRealStatus(f.c, FMI2_LAST_SUCCESSFUL_TIME, &mut t_last) },
        fmi2Status::OK
    );
    assert_eq!(
        t_last,
        (n - 1) as f64 * h_s + h_s,
        "the FMU time is the last communication point plus h"
    );
    // momentum along z: chaser 1300 kg, target 5000 kg, tether ~0.98 kg moving with their mean (tug.toml)
    let m_tether_kg = 100.0 * std::f64::consts::PI * 0.0015f64.powi(2) * 1390.0;
    let v_c = f.get_real("chaser.v_eci[3]");
    let v_t = v_c + f.get_real("rel.v_lvlh[3]");
    let p = 1300.0 * v_c + 5000.0 * v_t + m_tether_kg * 0.5 * (v_c + v_t);
    let p_expected = thrust_n * t;
    assert!(
        (p - p_expected).abs() < 5e-4 * p_expected,
        "momentum {p} N s, expected F t = {p_expected} N s"
    );
    assert!(
        f.get_real("tether.tension_max") > 100.0,
        "the thrust pulls the tether taut"
    );
    // energy ledger: E(t) + dissipated - external work = E(0) = 0 (all at rest, unstretched)
    let e: f64 = [
        "energy.kinetic",
        "energy.elastic",
        "energy.potential",
        "energy.dissipated",
    ]
    .iter()
    .map(|n| f.get_real(n))
    .sum();
    let w = f.get_real("energy.external_work");
    assert!(w > 0.0);
    assert!(
        (e - w).abs() < 1e-3 * w,
        "ledger {e} J vs external work {w} J"
    );
    assert!(f.get_int("work.rhs_evals") > n);
}

#[test]
fn reading_outputs_costs_no_force_evaluation() {
    let f = Fmu::tug(800.0);
    assert_eq!(f.step(0.0, 0.1), fmi2Status::OK);
    let first = f.real_outputs();
    for _ in 0..50 {
        assert_eq!(f.real_outputs(), first);
    }
}

#[test]
fn usage_errors_return_error_and_name_the_argument() {
    let f = Fmu::new();
    assert_eq!(f.set_string("scene", "tug"), fmi2Status::OK);
    assert_eq!(
        f.step(0.0, 0.1),
        fmi2Status::Error,
        "doStep before initialization"
    );
    assert!(
        f.last_message()
            .contains("fmi2DoStep: not allowed in mode Instantiated"),
        "{}",
        f.last_message()
    );
    assert_eq!(f.set_real("thrust", f64::NAN), fmi2Status::Error);
    assert!(
        f.last_message().contains("thrust = NaN"),
        "{}",
        f.last_message()
    );
    assert_eq!(f.set_real("rcs.force[2]", f64::INFINITY), fmi2Status::Error);
    assert!(
        f.last_message().contains("rcs.force[2] = inf"),
        "{}",
        f.last_message()
    );
    assert_eq!(f.set_int("solver.method", 9), fmi2Status::Error);
    assert!(
        f.last_message().contains("solver.method = 9"),
        "{}",
        f.last_message()
    );
    assert_eq!(f.setup(Some(1.0)), fmi2Status::OK);
    assert_eq!(f.enter(), fmi2Status::OK);
    assert_eq!(f.exit(), fmi2Status::OK);
    assert_eq!(f.step(0.0, 0.0), fmi2Status::Error);
    assert!(
        f.last_message().contains("communicationStepSize = 0"),
        "{}",
        f.last_message()
    );
    assert_eq!(f.step(0.0, -0.1), fmi2Status::Error);
    assert_eq!(f.step(0.0, f64::NAN), fmi2Status::Error);
    assert_eq!(
        f.step(0.5, 0.1),
        fmi2Status::Error,
        "communication point ahead of the FMU time"
    );
    assert!(
        f.last_message().contains("currentCommunicationPoint = 0.5"),
        "{}",
        f.last_message()
    );
    assert_eq!(f.step(0.0, 1.5), fmi2Status::Error, "past the stop time");
    assert!(
        f.last_message().contains("stop time 1"),
        "{}",
        f.last_message()
    );
    // a communication point within rounding of the FMU time is accepted
    assert_eq!(f.step(0.0, 0.1), fmi2Status::OK);
    assert_eq!(f.step(0.1 + 1e-12, 0.1), fmi2Status::OK);
    assert_eq!(
        f.set_real("tether.youngs_modulus", 1e9),
        fmi2Status::Error,
        "parameter after initialization"
    );
    assert!(
        f.last_message()
            .contains("tether.youngs_modulus is a fixed parameter"),
        "{}",
        f.last_message()
    );
    assert_eq!(
        unsafe { fmi2GetDirectionalDerivative(f.c, null(), 0, null(), 0, null(), null_mut()) },
        fmi2Status::Error
    );
    assert_eq!(
        unsafe { fmi2DoStep(null_mut(), 0.0, 0.1, 0) },
        fmi2Status::Error
    );
    assert_eq!(unsafe { fmi2Terminate(f.c) }, fmi2Status::OK);
    assert_eq!(
        f.step(0.2, 0.1),
        fmi2Status::Error,
        "doStep after terminate"
    );
}

#[test]
fn bad_scene_fails_exit_initialization_with_its_message_and_the_instance_recovers() {
    let f = Fmu::new();
    assert_eq!(f.set_string("scene", "nosuch"), fmi2Status::OK);
    assert_eq!(f.enter(), fmi2Status::OK);
    assert_eq!(f.exit(), fmi2Status::Error);
    let m = f.last_message();
    assert!(
        m.contains("fmi2ExitInitializationMode")
            && m.contains("scene = \"nosuch\"")
            && m.contains("tug"),
        "{m}"
    );
    assert_eq!(f.set_string("scene", "missing/file.toml"), fmi2Status::OK);
    assert_eq!(f.exit(), fmi2Status::Error);
    assert!(
        f.last_message().contains("cannot read the scene file"),
        "{}",
        f.last_message()
    );
    // a negative stiffness is refused where it is set, naming the parameter
    assert_eq!(f.set_string("scene", "tug"), fmi2Status::OK);
    assert_eq!(f.set_real("tether.youngs_modulus", -5.0), fmi2Status::Error);
    assert!(
        f.last_message().contains("tether.youngs_modulus = -5")
            && f.last_message().contains("declared min"),
        "{}",
        f.last_message()
    );
    // still in initialization mode: a valid value makes it
    assert_eq!(f.set_real("tether.youngs_modulus", 0.0), fmi2Status::OK);
    assert_eq!(f.exit(), fmi2Status::OK);
    assert_eq!(f.step(0.0, 0.1), fmi2Status::OK);
    // reset goes back to the instantiated state, time included
    assert_eq!(unsafe { fmi2Reset(f.c) }, fmi2Status::OK);
    assert_eq!(f.step(0.1, 0.1), fmi2Status::Error);
    assert_eq!(f.set_string("scene", "tug"), fmi2Status::OK);
    f.init();
    assert_eq!(f.step(0.0, 0.1), fmi2Status::OK);
}

#[test]
fn scene_file_found_through_a_percent_escaped_resource_uri() {
    let dir = std::env::temp_dir().join(format!("tethernet fmi res {}", std::process::id()));
    std::fs::create_dir_all(dir.join("scenes")).unwrap();
    let tug = tethernet::scene::PRESETS
        .iter()
        .find(|p| p.0 == "tug")
        .unwrap()
        .1;
    std::fs::write(dir.join("scenes/my tug.toml"), tug).unwrap();
    let uri = format!("file://{}", dir.display()).replace(' ', "%20");
    let f = Fmu::with(Some(&uri), false);
    assert_eq!(f.set_string("scene", "scenes/my tug.toml"), fmi2Status::OK);
    f.init();
    assert_eq!(f.get_real("rel.distance"), 101.5);
    for (uri, path) in [
        ("file:///a%20b/c", "/a b/c"),
        ("file:/a/b", "/a/b"),
        ("file://localhost/a/b/", "/a/b/"),
        ("FILE:///x", "/x"),
    ] {
        assert_eq!(
            tethernet::fmi::resources::path_from_uri(uri).unwrap(),
            std::path::PathBuf::from(path),
            "{uri}"
        );
    }
    assert!(tethernet::fmi::resources::path_from_uri("file://remote/a").is_err());
    assert!(tethernet::fmi::resources::path_from_uri("http://x/a").is_err());
    assert!(tethernet::fmi::resources::path_from_uri("file:///a%2").is_err());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn absent_winch_input_warns_once() {
    let f = Fmu::tug(0.0);
    let n0 = f.messages().len();
    assert_eq!(f.set_real("winch[3].reeled", 0.5), fmi2Status::Warning);
    assert!(
        f.last_message().contains("winch[3].reeled = 0.5"),
        "{}",
        f.last_message()
    );
    assert_eq!(f.set_real("winch[3].reeled", 0.7), fmi2Status::OK);
    assert_eq!(f.messages().len(), n0 + 1);
}

#[test]
fn debug_logging_follows_set_debug_logging() {
    let f = Fmu::new();
    assert_eq!(f.set_string("scene", "tug"), fmi2Status::OK);
    f.init();
    assert!(
        f.messages().is_empty(),
        "debug categories start off: {:?}",
        f.messages()
    );
    let cats = [c"logSolver".as_ptr()];
    assert_eq!(
        unsafe { fmi2SetDebugLogging(f.c, 1, 1, cats.as_ptr()) },
        fmi2Status::OK
    );
    assert_eq!(f.step(0.0, 0.1), fmi2Status::OK);
    assert!(
        f.last_message()
            .starts_with("inst [OK] logSolver: fmi2DoStep"),
        "{}",
        f.last_message()
    );
    assert_eq!(
        unsafe { fmi2SetDebugLogging(f.c, 0, 0, null()) },
        fmi2Status::OK
    );
    let n = f.messages().len();
    assert_eq!(f.step(0.1, 0.1), fmi2Status::OK);
    assert_eq!(
        f.messages().len(),
        n,
        "all categories off: no debug message"
    );
    // an Error status always comes with its message (issue 13)
    assert_eq!(f.step(0.2, -1.0), fmi2Status::Error);
    assert_eq!(f.messages().len(), n + 1, "{:?}", f.messages());
    assert!(f.last_message().contains("[Error]"), "{}", f.last_message());
    assert_eq!(
        unsafe { fmi2SetDebugLogging(f.c, 1, 0, null()) },
        fmi2Status::OK
    );
    let bad = [c"logNothing".as_ptr()];
    assert_eq!(
        unsafe { fmi2SetDebugLogging(f.c, 1, 1, bad.as_ptr()) },
        fmi2Status::Error
    );
    assert!(
        f.last_message().contains("\"logNothing\""),
        "{}",
        f.last_message()
    );
}

#[test]
fn restored_and_deserialized_states_continue_bit_identically() {
    let f = Fmu::tug(800.0);
    let t = run_steps(&f, 0.0, 0.1, 5);
    let (mut s, blob) = get_and_serialize_state(&f);
    let size = blob.len();
    // the reference continuation, with an input change on the way
    let continuation = |g: &Fmu| {
        let t1 = run_steps(g, t, 0.1, 3);
        assert_eq!(g.set_real("thrust", 100.0), fmi2Status::OK);
        run_steps(g, t1, 0.05, 4);
        g.real_outputs()
    };
    let reference = continuation(&f);
    // 1. the same instance, in-memory state
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, s) }, fmi2Status::OK);
    assert_eq!(f.get_real("thrust"), 800.0, "inputs belong to the state");
    assert_eq!(continuation(&f), reference);
    // 2. a fresh instance from the serialized bytes
    let g = Fmu::new();
    assert_eq!(g.set_string("scene", "tug"), fmi2Status::OK);
    let mut s2: fmi2FMUstate = null_mut();
    assert_eq!(
        unsafe { fmi2DeSerializeFMUstate(g.c, blob.as_ptr() as *const c_char, size, &mut s2) },
        fmi2Status::OK
    );
    assert_eq!(
        unsafe { fmi2SetFMUstate(g.c, s2) },
        fmi2Status::OK,
        "{}",
        g.last_message()
    );
    assert_eq!(continuation(&g), reference);
    for (inst, st) in [(&f, &mut s), (&g, &mut s2)] {
        assert_eq!(unsafe { fmi2FreeFMUstate(inst.c, st) }, fmi2Status::OK);
        assert!(st.is_null());
    }
}

#[test]
fn foreign_truncated_or_corrupted_state_blobs_are_refused() {
    let f = Fmu::tug(800.0);
    run_steps(&f, 0.0, 0.1, 2);
    let (mut s, blob) = get_and_serialize_state(&f);
    let size = blob.len();
    let try_blob = |b: &[u8]| {
        let mut out: fmi2FMUstate = null_mut();
        let st =
            unsafe { fmi2DeSerializeFMUstate(f.c, b.as_ptr() as *const c_char, b.len(), &mut out) };
        if !out.is_null() {
            unsafe { fmi2FreeFMUstate(f.c, &mut out) };
        }
        (st, f.last_message())
    };
    assert_eq!(try_blob(&blob).0, fmi2Status::OK);
    let mut flipped = blob.clone();
    flipped[size / 2] ^= 0x10;
    let (st, m) = try_blob(&flipped);
    assert_eq!(st, fmi2Status::Error);
    assert!(m.contains("checksum"), "{m}");
    assert_eq!(try_blob(&blob[..size - 9]).0, fmi2Status::Error);
    assert_eq!(try_blob(b"definitely not a state").0, fmi2Status::Error);
    assert_eq!(try_blob(&[]).0, fmi2Status::Error);
    assert_eq!(unsafe { fmi2FreeFMUstate(f.c, &mut s) }, fmi2Status::OK);
}

#[test]
fn a_state_restores_the_whole_instance_parameters_included() {
    // the state of a default tug, restored into an instance of another
    // segment count and into one that never set `scene`: both take the
    // state's parameters, rebuild, and continue as the original does
    let f = Fmu::tug(800.0);
    run_steps(&f, 0.0, 0.1, 2);
    let (mut s, blob) = get_and_serialize_state(&f);
    let g = Fmu::new();
    assert_eq!(g.set_string("scene", "tug"), fmi2Status::OK);
    assert_eq!(g.set_int("tether.segments", 10), fmi2Status::OK);
    g.init();
    assert_eq!(
        unsafe { fmi2SetFMUstate(g.c, s) },
        fmi2Status::OK,
        "{}",
        g.last_message()
    );
    let fresh = Fmu::new();
    let mut restored: fmi2FMUstate = null_mut();
    let st = unsafe {
        fmi2DeSerializeFMUstate(
            fresh.c,
            blob.as_ptr() as *const c_char,
            blob.len(),
            &mut restored,
        )
    };
    assert_eq!(st, fmi2Status::OK, "{}", fresh.last_message());
    assert_eq!(
        unsafe { fmi2SetFMUstate(fresh.c, restored) },
        fmi2Status::OK,
        "{}",
        fresh.last_message()
    );
    assert_eq!(
        g.get_int("tether.segments"),
        0,
        "the state's value (the scene's)"
    );
    assert_eq!(g.real_outputs(), f.real_outputs());
    for h in [&f, &g, &fresh] {
        run_steps(h, 0.2, 0.1, 3);
    }
    assert_eq!(g.real_outputs(), f.real_outputs());
    assert_eq!(fresh.real_outputs(), f.real_outputs());
    unsafe {
        assert_eq!(fmi2FreeFMUstate(f.c, &mut s), fmi2Status::OK);
        assert_eq!(fmi2FreeFMUstate(fresh.c, &mut restored), fmi2Status::OK);
    }
}

fn solo_run(thrust_n: f64, segments: i32) -> Vec<u64> {
    let f = Fmu::new();
    assert_eq!(f.set_string("scene", "tug"), fmi2Status::OK);
    assert_eq!(f.set_int("tether.segments", segments), fmi2Status::OK);
    assert_eq!(f.set_real("thrust", thrust_n), fmi2Status::OK);
    f.init();
    run_steps(&f, 0.0, 0.1, 10);
    f.real_outputs()
}

#[test]
fn instances_are_independent_interleaved_and_across_threads() {
    let (a_ref, b_ref) = (solo_run(800.0, 20), solo_run(50.0, 8));
    assert_ne!(a_ref, b_ref);
    // interleaved in one thread
    let a = Fmu::tug(800.0);
    let b = Fmu::new();
    assert_eq!(b.set_string("scene", "tug"), fmi2Status::OK);
    assert_eq!(b.set_int("tether.segments", 8), fmi2Status::OK);
    assert_eq!(b.set_real("thrust", 50.0), fmi2Status::OK);
    b.init();
    let mut t = 0.0;
    for _ in 0..10 {
        assert_eq!(a.step(t, 0.1), fmi2Status::OK);
        assert_eq!(b.step(t, 0.1), fmi2Status::OK);
        t += 0.1;
    }
    assert_eq!(a.real_outputs(), a_ref);
    assert_eq!(b.real_outputs(), b_ref);
    // two threads at once
    let ta = std::thread::spawn(|| solo_run(800.0, 20));
    let tb = std::thread::spawn(|| solo_run(50.0, 8));
    assert_eq!(ta.join().unwrap(), a_ref);
    assert_eq!(tb.join().unwrap(), b_ref);
}

/// `scene` under `method` (1 = the scene's, 5 = implicit) for `n` steps of
/// 0.01 s: the bits of every Real output.
fn scene_run(scene: &str, method: i32, n: usize) -> Vec<u64> {
    let f = Fmu::new();
    assert_eq!(f.set_string("scene", scene), fmi2Status::OK);
    assert_eq!(f.set_int("solver.method", method), fmi2Status::OK);
    assert_eq!(f.set_real("thrust", 20.0), fmi2Status::OK);
    f.init();
    run_steps(&f, 0.0, 0.01, n);
    f.real_outputs()
}

#[test]
fn eight_instances_of_mixed_scenes_and_solvers_on_eight_threads_run_as_alone() {
    const RUNS: [(&str, i32); 8] = [
        ("tug", 1),
        ("tug", 4),
        ("deploy", 1),
        ("deploy", 5),
        ("iod", 1),
        ("iod_fixed_point", 3),
        ("deorbit", 1),
        ("deorbit", 5),
    ];
    let alone: Vec<Vec<u64>> = RUNS.iter().map(|(s, m)| scene_run(s, *m, 5)).collect();
    let threads: Vec<_> = RUNS
        .iter()
        .map(|&(s, m)| std::thread::spawn(move || scene_run(s, m, 5)))
        .collect();
    for ((t, a), (s, m)) in threads.into_iter().zip(&alone).zip(RUNS) {
        assert_eq!(&t.join().unwrap(), a, "{s} under method {m}");
    }
}

#[test]
fn shared_library_exports_exactly_the_34_fmi_functions() {
    let so =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/release/libtethernet.so");
    if !so.exists() {
        println!(
            "note: {} not built (cargo build --release); symbol check skipped",
            so.display()
        );
        return;
    }
    let Ok(out) = std::process::Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(&so)
        .output()
    else {
        println!("note: nm not available; symbol check skipped");
        return;
    };
    let mut got: Vec<String> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| l.split_whitespace().nth(2).map(String::from))
        .collect();
    got.sort();
    let mut expected: Vec<String> = "fmi2GetTypesPlatform fmi2GetVersion fmi2SetDebugLogging fmi2Instantiate fmi2FreeInstance \
        fmi2SetupExperiment fmi2EnterInitializationMode fmi2ExitInitializationMode fmi2Terminate fmi2Reset \
        fmi2GetReal fmi2GetInteger fmi2GetBoolean fmi2GetString fmi2SetReal fmi2SetInteger fmi2SetBoolean fmi2SetString \
        fmi2GetFMUstate fmi2SetFMUstate fmi2FreeFMUstate fmi2SerializedFMUstateSize fmi2SerializeFMUstate \
        fmi2DeSerializeFMUstate fmi2GetDirectionalDerivative fmi2SetRealInputDerivatives fmi2GetRealOutputDerivatives \
        fmi2DoStep fmi2CancelStep fmi2GetStatus fmi2GetRealStatus fmi2GetIntegerStatus fmi2GetBooleanStatus fmi2GetStringStatus"
        .split_whitespace()
        .map(String::from)
        .collect();
    expected.sort();
    assert_eq!(expected.len(), 34);
    assert_eq!(got, expected);
}

#[test]
fn a_ring_with_more_winches_than_inputs_is_refused_by_the_fmu_not_the_core() {
    // the deploy net with 9 bullets on its mouth, each holding a winch
    let deploy = tethernet::scene::PRESETS
        .iter()
        .find(|p| p.0 == "deploy")
        .unwrap()
        .1;
    let mut text = format!("{deploy}\n[net.closing]\ndiameter_m = 0.002\n");
    for node in [2, 4, 6, 8, 22] {
        text += &format!(
            "[[bullet]]\nmass_kg = 0.07\ninertia_kg_m2 = [2e-5, 2e-5, 1e-5]\nnode = {node}\nspeed_m_s = 2.0\ndivergence_deg = 30.0\n"
        );
    }
    let scene = tethernet::scene::parse(&text, "nine").unwrap();
    let sim = tethernet::sim::Simulation::new(&scene).expect("the core has no winch limit");
    assert_eq!(sim.model().winches(), 9);
    let dir = std::env::temp_dir().join(format!("tethernet nine {}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("nine.toml"), &text).unwrap();
    let f = Fmu::with(
        Some(&format!("file://{}", dir.display()).replace(' ', "%20")),
        false,
    );
    assert_eq!(f.set_string("scene", "nine.toml"), fmi2Status::OK);
    assert_eq!(f.enter(), fmi2Status::OK);
    assert_eq!(f.exit(), fmi2Status::Error);
    let m = f.last_message();
    assert!(
        m.contains("9 winches") && m.contains(&format!("winch[1..{}]", variables::WINCH_INPUTS)),
        "{m}"
    );
    // the instance stays in initialization mode: another scene builds
    assert_eq!(f.set_string("scene", "iod"), fmi2Status::OK);
    assert_eq!(f.exit(), fmi2Status::OK);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// xorshift64*: a fixed, reproducible stream for the call-sequence fuzz.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn pick<T: Copy>(&mut self, xs: &[T]) -> T {
        xs[(self.next() % xs.len() as u64) as usize]
    }
}

/// The FMI 2.0 co-simulation state machine as the standard draws it,
/// kept by the fuzz beside the instance (an oracle independent of the
/// adapter's own mode table).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
enum Oracle {
    #[default]
    Instantiated,
    Initialization,
    StepComplete,
    Terminated,
    /// After a failed step: getters, Terminate, Reset.
    Error,
    Fatal,
}

/// The oracle and whether the last call entered Fatal.
#[derive(Default)]
struct Expect {
    mode: Oracle,
    fatal: bool,
}

impl Expect {
    /// A call returned OK or Warning: it must be allowed in the oracle's
    /// mode, and its transition happens.
    fn ok(&mut self, call: &str, allowed: &[Oracle], to: Option<Oracle>) {
        assert!(
            allowed.contains(&self.mode),
            "{call} succeeded in {:?}, the standard allows it in {allowed:?}",
            self.mode
        );
        if let Some(m) = to {
            self.mode = m;
        }
    }
}

/// One random call of the FMI functions with random (often wrong)
/// arguments; valid buffers or NULL, never a buffer shorter than its count.
fn fuzz_call(f: &Fmu, rng: &mut Rng, e: &mut Expect, t: &mut f64) -> fmi2Status {
    let reals = [
        0.0,
        1.0,
        800.0,
        -1.0,
        f64::NAN,
        f64::INFINITY,
        -1e300,
        1e-300,
    ];
    let vrs: Vec<u32> = VARIABLES
        .iter()
        .map(|v| v.vr)
        .chain([0, 99_999, u32::MAX])
        .collect();
    let vr = rng.pick(&vrs);
    let st = unsafe {
        // weighted toward the calls that reach stepping
        let call = rng.pick(&[
            0, 1, 1, 2, 2, 3, 4, 5, 5, 5, 6, 6, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15,
        ]);
        match call {
            0 => {
                let start = rng.pick(&[0.0, 0.0, 1e9, f64::NAN, -5.0]);
                let (tol, stop) = (
                    rng.pick(&reals),
                    rng.pick(&[start + 100.0, start - 1.0, f64::NAN]),
                );
                let s = fmi2SetupExperiment(
                    f.c,
                    rng.pick(&[0, 1]),
                    tol,
                    start,
                    rng.pick(&[0, 1]),
                    stop,
                );
                if s <= fmi2Status::Warning {
                    e.ok("fmi2SetupExperiment", &[Oracle::Instantiated], None);
                    *t = start;
                }
                s
            }
            1 => {
                let s = fmi2EnterInitializationMode(f.c);
                if s <= fmi2Status::Warning {
                    e.ok(
                        "fmi2EnterInitializationMode",
                        &[Oracle::Instantiated],
                        Some(Oracle::Initialization),
                    );
                }
                s
            }
            2 => {
                let s = fmi2ExitInitializationMode(f.c);
                if s <= fmi2Status::Warning {
                    e.ok(
                        "fmi2ExitInitializationMode",
                        &[Oracle::Initialization],
                        Some(Oracle::StepComplete),
                    );
                }
                s
            }
            3 => {
                let s = fmi2Terminate(f.c);
                if s <= fmi2Status::Warning {
                    e.ok(
                        "fmi2Terminate",
                        &[Oracle::StepComplete, Oracle::Error],
                        Some(Oracle::Terminated),
                    );
                }
                s
            }
            4 => {
                let s = fmi2Reset(f.c);
                if s <= fmi2Status::Warning {
                    use Oracle::*;
                    e.ok(
                        "fmi2Reset",
                        &[
                            Instantiated,
                            Initialization,
                            StepComplete,
                            Terminated,
                            Error,
                        ],
                        Some(Instantiated),
                    );
                    *t = 0.0;
                }
                s
            }
            5 | 6 => {
                let current = rng.pick(&[*t, *t, *t, *t + 0.5, f64::NAN]);
                let h = rng.pick(&[0.01, 0.01, 0.05, 0.0, -1.0, f64::NAN, f64::INFINITY, 1e12]);
                let s = fmi2DoStep(f.c, current, h, 0);
                if s <= fmi2Status::Warning {
                    e.ok("fmi2DoStep", &[Oracle::StepComplete], None);
                    *t = current + h;
                } else if s == fmi2Status::Error && f.last_message().contains("failed at") {
                    e.mode = Oracle::Error; // the step itself failed
                }
                s
            }
            7 => {
                let x = rng.pick(&reals);
                match rng.next() % 3 {
                    0 => fmi2SetReal(f.c, &vr, 1, &x),
                    1 => fmi2SetReal(f.c, null(), 1, null()),
                    _ => fmi2SetReal(f.c, null(), 0, null()),
                }
            }
            8 => {
                let mut x = 0.0;
                match rng.next() % 2 {
                    0 => fmi2GetReal(f.c, &vr, 1, &mut x),
                    _ => fmi2GetReal(f.c, &vr, 1, null_mut()),
                }
            }
            9 => {
                let (x, mut y) = (rng.pick(&[0, 1, -1, 9, i32::MAX, i32::MIN]), 0);
                match rng.next() % 2 {
                    0 => fmi2SetInteger(f.c, &vr, 1, &x),
                    _ => fmi2GetInteger(f.c, &vr, 1, &mut y),
                }
            }
            10 => {
                let (x, mut y) = (rng.pick(&[0, 1, 7]), 0);
                match rng.next() % 2 {
                    0 => fmi2SetBoolean(f.c, &vr, 1, &x),
                    _ => fmi2GetBoolean(f.c, &vr, 1, &mut y),
                }
            }
            11 => {
                let text = rng.pick(&[c"tug", c"nosuch", c"", c"deploy", c"../../etc/passwd"]);
                match rng.next() % 3 {
                    0 => fmi2SetString(f.c, &vr, 1, &text.as_ptr()),
                    1 => fmi2SetString(f.c, &vr, 1, &null()),
                    _ => {
                        let mut out: fmi2String = null();
                        fmi2GetString(f.c, &vr, 1, &mut out)
                    }
                }
            }
            12 => {
                let mut s: fmi2FMUstate = null_mut();
                let got = fmi2GetFMUstate(f.c, &mut s);
                if got <= fmi2Status::Warning && !s.is_null() {
                    // the state just taken, set back: the mode it had
                    let set = fmi2SetFMUstate(f.c, s);
                    assert!(
                        set <= fmi2Status::Warning,
                        "restoring the state just taken: {set:?}"
                    );
                    let mut size = 0usize;
                    fmi2SerializedFMUstateSize(f.c, s, &mut size);
                    let mut blob = vec![0 as c_char; size];
                    fmi2SerializeFMUstate(f.c, s, blob.as_mut_ptr(), size);
                    let k = (rng.next() as usize) % size.max(1);
                    if rng.next().is_multiple_of(2) && size > 0 {
                        blob[k] ^= 0x5a;
                    }
                    let mut back: fmi2FMUstate = null_mut();
                    fmi2DeSerializeFMUstate(f.c, blob.as_ptr(), size, &mut back);
                    if !back.is_null() {
                        fmi2FreeFMUstate(f.c, &mut back);
                    }
                    fmi2FreeFMUstate(f.c, &mut s);
                }
                got
            }
            13 => {
                let cats = [c"logSolver".as_ptr(), c"nosuch".as_ptr()];
                match rng.next() % 3 {
                    0 => fmi2SetDebugLogging(f.c, 1, 2, cats.as_ptr()),
                    1 => fmi2SetDebugLogging(f.c, 1, 1, null()),
                    _ => fmi2SetDebugLogging(f.c, 0, 0, null()),
                }
            }
            14 => {
                let (order, x, mut y) = (rng.pick(&[0, 1, 2]), rng.pick(&reals), 0.0);
                match rng.next() % 6 {
                    0 => fmi2CancelStep(f.c),
                    1 => fmi2SetRealInputDerivatives(f.c, &vr, 1, &order, &x),
                    2 => fmi2GetRealOutputDerivatives(f.c, &vr, 1, &order, &mut y),
                    3 => fmi2GetDirectionalDerivative(f.c, &vr, 1, &vr, 1, &x, &mut y),
                    4 => {
                        // no instance needed: never NULL
                        assert!(!fmi2GetTypesPlatform().is_null() && !fmi2GetVersion().is_null());
                        fmi2Status::OK
                    }
                    _ => {
                        fmi2GetDirectionalDerivative(f.c, null(), 1, null(), 1, null(), null_mut())
                    }
                }
            }
            _ => {
                let (mut s, mut r, mut i, mut b, mut text) = (fmi2Status::OK, 0.0, 0, 0, null());
                let kind = rng.pick(&[0, 1, 2, 99]);
                match rng.next() % 6 {
                    0 => fmi2GetStatus(f.c, kind, &mut s),
                    1 => fmi2GetRealStatus(f.c, kind, &mut r),
                    2 => fmi2GetIntegerStatus(f.c, kind, &mut i),
                    3 => fmi2GetBooleanStatus(f.c, kind, &mut b),
                    4 => fmi2GetStringStatus(f.c, kind, &mut text),
                    _ => fmi2GetRealStatus(f.c, 2, null_mut()),
                }
            }
        }
    };
    if st == fmi2Status::Fatal {
        e.fatal = true;
        e.mode = Oracle::Fatal;
    }
    st
}

#[test]
fn random_call_sequences_never_crash_and_keep_the_mode_rules() {
    // 16 fixed seeds of 300 random calls each: no panic crosses the C ABI
    // (it would abort this process), every mode change and step succeeds
    // only where the standard's state machine allows it (the oracle), and
    // Reset brings the instance back to a working one unless it went Fatal
    let mut tally = [0usize; 6];
    let mut steps_ok = 0;
    // `make fuzz` runs many more ($TETHERNET_FUZZ_SEEDS)
    let seeds = std::env::var("TETHERNET_FUZZ_SEEDS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(16u64);
    for seed in 1..=seeds {
        let f = Fmu::new();
        let mut rng = Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1);
        let (mut e, mut t) = (Expect::default(), 0.0);
        for _ in 0..300 {
            let t_before = t;
            let st = fuzz_call(&f, &mut rng, &mut e, &mut t);
            tally[st as usize] += 1;
            steps_ok += (t != t_before && st <= fmi2Status::Warning) as usize;
        }
        if e.fatal {
            continue;
        }
        assert_eq!(
            unsafe { fmi2Reset(f.c) },
            fmi2Status::OK,
            "seed {seed}: {}",
            f.last_message()
        );
        assert_eq!(
            f.set_string("scene", "tug"),
            fmi2Status::OK,
            "seed {seed}: {}",
            f.last_message()
        );
        f.init();
        assert_eq!(
            f.step(0.0, 0.01),
            fmi2Status::OK,
            "seed {seed}: {}",
            f.last_message()
        );
    }
    // statuses OK, Warning, Discard, Error, Fatal, Pending over all calls
    eprintln!("statuses {tally:?}, successful steps {steps_ok}");
    assert!(
        steps_ok > 0 && tally[3] > 0,
        "the sequences reached neither a step nor an error"
    );
}
