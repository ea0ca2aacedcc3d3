//! The controller as an [`fmi2::Model`]: parameters into [`Settings`]
//! (validated at `fmi2ExitInitializationMode`), inputs into [`Sensed`],
//! the [`Controller`] advanced in `fmi2DoStep`, its whole memory (the
//! parameters too) in an FMU state.

use crate::controller::{Commands, Controller, Phase, Sensed, Settings};
use crate::laws::{AttitudeGains, RangeGains, Rcs, Vec3};
use crate::variables::{Input, Output, Param, Slot, UNITS, VARIABLES, Var};
use fmi2::log::Logger;
use fmi2::types::fmi2Status;
use fmi2::variables::Start;
use fmi2::{FmiError, FmiResult, Info, Step, StepError, error};
use std::ffi::CStr;
use std::path::PathBuf;

/// The controller as the adapter sees it.
pub static INFO: Info<Slot> = Info {
    model_name: "tethernet_gnc",
    model_identifier: "tethernet_gnc",
    description: env!("CARGO_PKG_DESCRIPTION"),
    version: env!("CARGO_PKG_VERSION"),
    generation_tool: concat!(
        "tethernet-gnc ",
        env!("CARGO_PKG_VERSION"),
        " (examples/gnc)"
    ),
    table_source: "examples/gnc/src/variables.rs",
    variables: VARIABLES,
    units: UNITS,
    enumerations: Vec::new,
    default_experiment: (0.0, 100.0, 0.1),
    state_magic: b"TNETGNC\0",
    state_version: 2,
    html_sections: Vec::new,
};

/// Parameter values as set (the table's start values first).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Values {
    /// Real parameters by table order.
    reals: [f64; REALS],
    /// `recovery`.
    recovery: bool,
    /// `panel.steering`.
    steering: bool,
}

/// Real parameters (slots of [`index`]).
const REALS: usize = 21;

impl Values {
    fn start() -> Self {
        let mut v = Values {
            reals: [0.0; REALS],
            recovery: true,
            steering: false,
        };
        for row in VARIABLES {
            match (row.slot, row.start) {
                (Slot::Param(p), Start::Real(x)) => v.reals[index(p)] = x,
                (Slot::Param(Param::Recovery), Start::Boolean(b)) => v.recovery = b,
                (Slot::Param(Param::Steering), Start::Boolean(b)) => v.steering = b,
                _ => {}
            }
        }
        v
    }

    /// The settings, or the first parameter out of its range.
    fn settings(&self) -> Result<Settings, FmiError> {
        let get = |p: Param| self.reals[index(p)];
        let name = |p: Param| {
            VARIABLES
                .iter()
                .find(|v| v.slot == Slot::Param(p))
                .map_or("?", |v| v.name)
        };
        let positive = |p: Param| {
            let x = get(p);
            if x > 0.0 {
                Ok(x)
            } else {
                Err(error(format!("{} = {x}: expected > 0", name(p))))
            }
        };
        let non_negative = |p: Param| {
            let x = get(p);
            if x >= 0.0 {
                Ok(x)
            } else {
                Err(error(format!("{} = {x}: expected >= 0", name(p))))
            }
        };
        let axis = Vec3::new(
            get(Param::ThrustAxis(0)),
            get(Param::ThrustAxis(1)),
            get(Param::ThrustAxis(2)),
        );
        let Some(axis) = axis.try_normalize(1e-12) else {
            return Err(error(
                "chaser.thrust_axis_body = [0, 0, 0]: expected a direction",
            ));
        };
        let normal = Vec3::new(
            get(Param::PanelNormal(0)),
            get(Param::PanelNormal(1)),
            get(Param::PanelNormal(2)),
        );
        let across = normal - axis * axis.dot(&normal);
        let Some(panel_normal_body) = across.try_normalize(1e-6 * normal.norm().max(1e-300)) else {
            return Err(error(format!(
                "panel.normal_body = [{}, {}, {}]: expected a direction across chaser.thrust_axis_body",
                normal.x, normal.y, normal.z
            )));
        };
        let s = Settings {
            period_s: positive(Param::Period)?,
            burn_start_s: non_negative(Param::BurnStart)?,
            burn_duration_s: non_negative(Param::BurnDuration)?,
            burn_thrust_n: non_negative(Param::BurnThrust)?,
            ignite_error_rad: positive(Param::IgniteError)?,
            attitude: AttitudeGains {
                kp_n_m_rad: non_negative(Param::AttitudeKp)?,
                kd_n_m_s_rad: non_negative(Param::AttitudeKd)?,
                torque_max_n_m: non_negative(Param::TorqueMax)?,
            },
            range: RangeGains {
                range_m: positive(Param::Range)?,
                kp_n_m: non_negative(Param::RangeKp)?,
                kd_n_s_m: non_negative(Param::RangeKd)?,
            },
            rcs_force_n: non_negative(Param::RcsForce)?,
            rcs_min_impulse_n_s: non_negative(Param::RcsMinImpulse)?,
            slack_tension_n: non_negative(Param::SlackTension)?,
            recovery: self.recovery,
            thrust_axis_body: axis,
            steering: self.steering,
            panel_normal_body,
        };
        if s.rcs_force_n > 0.0 && s.rcs_force_n * s.period_s < s.rcs_min_impulse_n_s {
            return Err(error(format!(
                "rcs.min_impulse = {} N.s: a pulse of one period gives rcs.force_max x gnc.period = {} N.s, expected >= the minimum impulse bit",
                s.rcs_min_impulse_n_s,
                s.rcs_force_n * s.period_s
            )));
        }
        Ok(s)
    }
}

/// Position of a Real parameter in [`Values::reals`].
fn index(p: Param) -> usize {
    match p {
        Param::Period => 0,
        Param::BurnStart => 1,
        Param::BurnDuration => 2,
        Param::BurnThrust => 3,
        Param::IgniteError => 4,
        Param::AttitudeKp => 5,
        Param::AttitudeKd => 6,
        Param::TorqueMax => 7,
        Param::Range => 8,
        Param::RangeKp => 9,
        Param::RangeKd => 10,
        Param::RcsForce => 11,
        Param::RcsMinImpulse => 12,
        Param::SlackTension => 13,
        Param::Recovery => 14,
        Param::ThrustAxis(k) => 15 + k,
        Param::Steering => 14, // Boolean: its slot, like Recovery's, stays unused
        Param::PanelNormal(k) => 18 + k,
    }
}

/// The controller's part of an FMU state: everything it has.
#[derive(Debug, Clone, PartialEq)]
pub struct GncState {
    values: Values,
    sensed: Sensed,
    controller: Controller,
    settings: Option<Settings>,
}

/// The controller model.
pub struct Gnc {
    values: Values,
    sensed: Sensed,
    controller: Controller,
    /// Set at initialization.
    settings: Option<Settings>,
}

fn sensed_mut(s: &mut Sensed, i: Input) -> &mut f64 {
    match i {
        Input::ChaserQ(k) => &mut s.chaser_q_xyzw[k],
        Input::ChaserOmega(k) => &mut s.chaser_omega_body[k],
        Input::ChaserR(k) => &mut s.chaser_r_eci[k],
        Input::ChaserV(k) => &mut s.chaser_v_eci[k],
        Input::RelR(k) => &mut s.rel_r_lvlh[k],
        Input::RelV(k) => &mut s.rel_v_lvlh[k],
        Input::Tension => &mut s.tension_n,
        Input::Sun(k) => &mut s.sun_eci[k],
    }
}

fn start_sensed() -> Sensed {
    let mut s = Sensed::default();
    for row in VARIABLES {
        if let (Slot::Input(i), Start::Real(x)) = (row.slot, row.start) {
            *sensed_mut(&mut s, i) = x;
        }
    }
    s
}

fn output_real(c: &Controller, o: Output) -> f64 {
    let Commands {
        thrust_n,
        rcs_body_n,
        torque_body_n_m,
    } = c.out;
    match o {
        Output::Thrust => thrust_n,
        Output::Rcs(k) => rcs_body_n[k],
        Output::Torque(k) => torque_body_n_m[k],
        Output::PointingError => c.pointing_error_rad,
        Output::ThrustLoss => c.thrust_loss_n,
        Output::RcsDuty => c.rcs_pulses as f64 / (c.rcs_slots.max(1) as f64),
        Output::SunIncidence => c.sun_incidence_rad,
        Output::Mode | Output::Slack => unreachable!("not a Real output"),
    }
}

impl fmi2::Model for Gnc {
    type Slot = Slot;
    type State = GncState;

    fn info() -> &'static Info<Slot> {
        &INFO
    }

    fn new(_resource_dir: Option<PathBuf>) -> Self {
        Self {
            values: Values::start(),
            sensed: start_sensed(),
            controller: Controller::new(),
            settings: None,
        }
    }

    fn reset(&mut self) {
        *self = <Self as fmi2::Model>::new(None);
    }

    fn initialize(&mut self, _log: &Logger) -> Result<String, FmiError> {
        let s = self.values.settings()?;
        self.settings = Some(s);
        self.controller = Controller::new();
        Ok(format!(
            "GNC ready: sample period {} s, burn of {} N for {} s from t = {} s, recovery {}, panel steering {}",
            s.period_s,
            s.burn_thrust_n,
            s.burn_duration_s,
            s.burn_start_s,
            if s.recovery { "on" } else { "off" },
            if s.steering { "on" } else { "off" }
        ))
    }

    fn get_real(&mut self, v: &Var, _log: &Logger) -> Result<f64, FmiError> {
        Ok(match v.slot {
            Slot::Param(p) => self.values.reals[index(p)],
            Slot::Input(i) => *sensed_mut(&mut self.sensed, i),
            Slot::Output(o) => output_real(&self.controller, o),
        })
    }

    fn get_integer(&mut self, v: &Var, _log: &Logger) -> Result<i32, FmiError> {
        match v.slot {
            Slot::Output(Output::Mode) => Ok(self.controller.phase as i32),
            s => unreachable!("integer slot {s:?}"),
        }
    }

    fn get_boolean(&mut self, v: &Var, _log: &Logger) -> Result<bool, FmiError> {
        match v.slot {
            Slot::Param(Param::Recovery) => Ok(self.values.recovery),
            Slot::Param(Param::Steering) => Ok(self.values.steering),
            Slot::Output(Output::Slack) => Ok(self.controller.slack),
            s => unreachable!("boolean slot {s:?}"),
        }
    }

    fn get_string(&mut self, v: &Var) -> Result<&CStr, FmiError> {
        unreachable!("no String variable ({})", v.name)
    }

    fn set_real(&mut self, v: &Var, x: f64, _log: &Logger) -> FmiResult {
        match v.slot {
            Slot::Param(p) => self.values.reals[index(p)] = x,
            Slot::Input(i) => *sensed_mut(&mut self.sensed, i) = x,
            Slot::Output(_) => unreachable!("the adapter refuses to set outputs"),
        }
        Ok(fmi2Status::OK)
    }

    fn set_integer(&mut self, v: &Var, _x: i32, _log: &Logger) -> FmiResult {
        unreachable!("no settable Integer ({})", v.name)
    }

    fn set_boolean(&mut self, v: &Var, x: bool, _log: &Logger) -> FmiResult {
        match v.slot {
            Slot::Param(Param::Recovery) => self.values.recovery = x,
            Slot::Param(Param::Steering) => self.values.steering = x,
            s => unreachable!("boolean slot {s:?}"),
        }
        Ok(fmi2Status::OK)
    }

    fn set_string(&mut self, v: &Var, _s: &str, _log: &Logger) -> FmiResult {
        unreachable!("no String variable ({})", v.name)
    }

    fn do_step(&mut self, step: &Step, _log: &Logger) -> Result<fmi2Status, StepError> {
        let settings = self.settings.expect("initialized before stepping");
        let q = self.sensed.chaser_q_xyzw;
        let norm = q.iter().map(|x| x * x).sum::<f64>().sqrt();
        if !(norm > 0.5 && norm < 2.0) {
            return Err(StepError::Refused(error(format!(
                "chaser.q = {q:?}: expected a unit quaternion (connect the plant's chaser.q.*)"
            ))));
        }
        let t_end = step.current_s + step.h_s - step.t_start_s;
        self.controller.advance(t_end, &self.sensed, &settings);
        Ok(fmi2Status::OK)
    }

    fn save(&self) -> GncState {
        GncState {
            values: self.values,
            sensed: self.sensed,
            controller: self.controller,
            settings: self.settings,
        }
    }

    fn restore(&mut self, st: &GncState, _log: &Logger) -> FmiResult {
        self.values = st.values;
        self.sensed = st.sensed;
        self.controller = st.controller;
        self.settings = st.settings;
        Ok(fmi2Status::OK)
    }

    fn encode(st: &GncState) -> Vec<u8> {
        let mut w = Vec::new();
        for x in encode_values(st) {
            w.extend_from_slice(&x.to_le_bytes());
        }
        w
    }

    fn decode(bytes: &[u8]) -> Result<GncState, String> {
        if bytes.len() != 8 * STATE_WORDS {
            return Err(format!(
                "GNC state of {} bytes, expected {}",
                bytes.len(),
                8 * STATE_WORDS
            ));
        }
        let x: Vec<f64> = bytes
            .chunks_exact(8)
            .map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes")))
            .collect();
        decode_values(&x)
    }
}

/// Words of a serialized state.
const STATE_WORDS: usize = REALS + 2 + 23 + 6 + 3 + 7 + 4;

/// The state as words: parameters, readings, the controller's memory, and
/// whether it was initialized.
fn encode_values(st: &GncState) -> Vec<f64> {
    let mut x: Vec<f64> = st.values.reals.to_vec();
    x.extend([
        st.values.recovery as u8 as f64,
        st.values.steering as u8 as f64,
    ]);
    let s = &st.sensed;
    x.extend(s.chaser_q_xyzw);
    for v in [
        s.chaser_omega_body,
        s.chaser_r_eci,
        s.chaser_v_eci,
        s.rel_r_lvlh,
        s.rel_v_lvlh,
        s.sun_eci,
    ] {
        x.extend(v.iter());
    }
    x.push(s.tension_n);
    let c = &st.controller;
    x.extend([
        c.next_sample_s,
        c.phase as i32 as f64,
        c.ignited_s,
        c.pointing_error_rad,
        c.thrust_loss_n,
        c.slack as u8 as f64,
    ]);
    x.extend(c.rcs.owed_n_s);
    x.push(c.out.thrust_n);
    x.extend(c.out.rcs_body_n.iter());
    x.extend(c.out.torque_body_n_m.iter());
    x.extend([
        c.rcs_pulses as f64,
        c.rcs_slots as f64,
        c.sun_incidence_rad,
        st.settings.is_some() as u8 as f64,
    ]);
    debug_assert_eq!(x.len(), STATE_WORDS);
    x
}

/// Reads the words in [`encode_values`]' order.
struct Words<'a>(std::slice::Iter<'a, f64>);

impl Words<'_> {
    fn next(&mut self) -> f64 {
        *self.0.next().expect("STATE_WORDS checked")
    }
    fn v3(&mut self) -> Vec3 {
        Vec3::new(self.next(), self.next(), self.next())
    }
    fn flag(&mut self) -> bool {
        self.next() != 0.0
    }
}

fn decode_values(x: &[f64]) -> Result<GncState, String> {
    let mut w = Words(x.iter());
    let mut reals = [0.0; REALS];
    reals.iter_mut().for_each(|r| *r = w.next());
    let values = Values {
        reals,
        recovery: w.flag(),
        steering: w.flag(),
    };
    let sensed = Sensed {
        chaser_q_xyzw: [w.next(), w.next(), w.next(), w.next()],
        chaser_omega_body: w.v3(),
        chaser_r_eci: w.v3(),
        chaser_v_eci: w.v3(),
        rel_r_lvlh: w.v3(),
        rel_v_lvlh: w.v3(),
        sun_eci: w.v3(),
        tension_n: w.next(),
    };
    let next_sample_s = w.next();
    let phase = match w.next() as i32 {
        1 => Phase::Stabilize,
        2 => Phase::Burn,
        3 => Phase::Recovery,
        p => return Err(format!("GNC state phase {p}, expected 1, 2 or 3")),
    };
    let controller = Controller {
        next_sample_s,
        phase,
        ignited_s: w.next(),
        pointing_error_rad: w.next(),
        thrust_loss_n: w.next(),
        slack: w.flag(),
        rcs: Rcs {
            owed_n_s: [w.next(), w.next(), w.next()],
        },
        out: Commands {
            thrust_n: w.next(),
            rcs_body_n: w.v3(),
            torque_body_n_m: w.v3(),
        },
        rcs_pulses: w.next() as u64,
        rcs_slots: w.next() as u64,
        sun_incidence_rad: w.next(),
    };
    let settings = if w.flag() {
        Some(values.settings().map_err(|e| e.message)?)
    } else {
        None
    };
    Ok(GncState {
        values,
        sensed,
        controller,
        settings,
    })
}
