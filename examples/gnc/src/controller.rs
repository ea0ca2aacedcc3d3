//! The sampled controller: every `period_s` it reads the plant's outputs
//! as they were at the start of the communication step and sets its
//! commands, held until the next sample (zero-order hold). Its phases,
//! switched by events (paper section 4.1):
//! - **stabilize**: attitude relative (the thrust axis pointing away from
//!   the target, the tether toward it), RCS holding the range;
//! - **burn**: from `burn_start_s`, once the pointing error is below
//!   `ignite_error_rad`, main thrust on for `burn_duration_s`, attitude
//!   absolute (thrust axis on the anti-velocity), RCS off;
//! - **recovery**: main thrust off, attitude relative, RCS holding the range
//!   so the bounce-back does not bring the bodies together (off without
//!   `recovery`: the hazard the paper describes).

use crate::laws::{self, AttitudeGains, RangeGains, Rcs, Vec3};
use nalgebra::{Quaternion, UnitQuaternion};

/// What the controller reads (the plant's outputs of the same names).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sensed {
    /// `chaser.q.{x,y,z,w}`: ECI to body, scalar last.
    pub chaser_q_xyzw: [f64; 4],
    /// `chaser.omega_body` \[rad/s\].
    pub chaser_omega_body: Vec3,
    /// `chaser.r_eci` \[m\].
    pub chaser_r_eci: Vec3,
    /// `chaser.v_eci` \[m/s\].
    pub chaser_v_eci: Vec3,
    /// `rel.r_lvlh`: target relative to the chaser \[m\].
    pub rel_r_lvlh: Vec3,
    /// `rel.v_lvlh` \[m/s\].
    pub rel_v_lvlh: Vec3,
    /// `tether.tension` \[N\].
    pub tension_n: f64,
    /// `sun.direction_eci`: unit vector toward the Sun (zero: unknown).
    pub sun_eci: Vec3,
}

/// What it commands (the plant's inputs of the same names).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Commands {
    /// `thrust` \[N\].
    pub thrust_n: f64,
    /// `rcs.force` \[N, body\].
    pub rcs_body_n: Vec3,
    /// `control.torque` \[N m, body\].
    pub torque_body_n_m: Vec3,
}

/// The controller's parameters (documented defaults in the variable table).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// Sample period \[s\].
    pub period_s: f64,
    /// Earliest ignition \[s\].
    pub burn_start_s: f64,
    /// Burn length \[s\].
    pub burn_duration_s: f64,
    /// Main thrust during the burn \[N\].
    pub burn_thrust_n: f64,
    /// Largest pointing error at ignition \[rad\].
    pub ignite_error_rad: f64,
    /// Attitude PD.
    pub attitude: AttitudeGains,
    /// Range PD.
    pub range: RangeGains,
    /// RCS thrust per axis \[N\].
    pub rcs_force_n: f64,
    /// RCS minimum impulse bit \[N s\].
    pub rcs_min_impulse_n_s: f64,
    /// Below this tension the tether counts as slack \[N\].
    pub slack_tension_n: f64,
    /// RCS holds the range after the burn.
    pub recovery: bool,
    /// The main thrust's direction in body axes.
    pub thrust_axis_body: Vec3,
    /// Roll the panel toward the Sun about the thrust axis.
    pub steering: bool,
    /// The solar-panel normal in body axes (unit, across the thrust axis).
    pub panel_normal_body: Vec3,
}

/// Phase of the manoeuvre (also the `gnc.mode` output).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Phase {
    /// Before the burn.
    #[default]
    Stabilize = 1,
    /// Main thrust on.
    Burn = 2,
    /// After the burn.
    Recovery = 3,
}

/// The controller's memory.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Controller {
    /// Time of the next sample \[s\].
    pub next_sample_s: f64,
    /// Current phase.
    pub phase: Phase,
    /// Ignition time \[s\] (NaN before).
    pub ignited_s: f64,
    /// RCS quantiser.
    pub rcs: Rcs,
    /// The commands held.
    pub out: Commands,
    /// Pointing error of the last sample \[rad\].
    pub pointing_error_rad: f64,
    /// Thrust lost to the misalignment with the anti-velocity, T (1 - cos) \[N\].
    pub thrust_loss_n: f64,
    /// The tether was slack at the last sample.
    pub slack: bool,
    /// RCS pulses fired and axis-samples so far (the duty cycle).
    pub rcs_pulses: u64,
    /// Axis-samples so far.
    pub rcs_slots: u64,
    /// Panel normal off the Sun at the last sample \[rad\].
    pub sun_incidence_rad: f64,
}

impl Controller {
    /// At t = 0, first sample at 0.
    pub fn new() -> Self {
        Self {
            ignited_s: f64::NAN,
            ..Default::default()
        }
    }

    /// Every sample in (.., `t_end_s`] with the readings `s`.
    pub fn advance(&mut self, t_end_s: f64, s: &Sensed, set: &Settings) {
        // a sample exactly at the step's end waits for the next readings
        while self.next_sample_s < t_end_s - 1e-9 * t_end_s.abs().max(1.0) {
            let t = self.next_sample_s;
            self.sample(t, s, set);
            self.next_sample_s = t + set.period_s;
        }
    }

    fn sample(&mut self, t: f64, s: &Sensed, set: &Settings) {
        let [x, y, z, w] = s.chaser_q_xyzw;
        let q = UnitQuaternion::from_quaternion(Quaternion::new(w, x, y, z));
        let lvlh = laws::lvlh_axes(&s.chaser_r_eci, &s.chaser_v_eci);
        let to_target_eci = (lvlh.transpose() * s.rel_r_lvlh)
            .try_normalize(1e-9)
            .unwrap_or(-set.thrust_axis_body);
        let anti_velocity = -s.chaser_v_eci.try_normalize(1e-9).unwrap_or(Vec3::zeros());
        self.slack = s.tension_n < set.slack_tension_n;
        let away = -to_target_eci;
        let (relative_error, _) = laws::pointing_error(&q, &set.thrust_axis_body, &away);
        self.step_phase(t, relative_error, set);
        let target = if self.phase == Phase::Burn {
            anti_velocity
        } else {
            away
        };
        let (error, _) = laws::pointing_error(&q, &set.thrust_axis_body, &target);
        self.pointing_error_rad = error;
        // both targets (anti-velocity, the tether line) turn with the orbit
        let r2 = s.chaser_r_eci.norm_squared();
        let omega_orbit_eci = if r2 > 0.0 {
            s.chaser_r_eci.cross(&s.chaser_v_eci) / r2
        } else {
            Vec3::zeros()
        };
        let rates = (&s.chaser_omega_body, &omega_orbit_eci);
        let axis = (&set.thrust_axis_body, &target);
        let torque = if set.steering && s.sun_eci != Vec3::zeros() {
            laws::steer(
                &q,
                rates,
                axis,
                (&set.panel_normal_body, &s.sun_eci),
                &set.attitude,
            )
        } else {
            laws::point_axis(&q, rates, axis.0, axis.1, &set.attitude)
        };
        self.sun_incidence_rad = laws::sun_incidence(&q, &set.panel_normal_body, &s.sun_eci);
        let thrust = if self.phase == Phase::Burn {
            set.burn_thrust_n
        } else {
            0.0
        };
        let (loss_angle, _) = laws::pointing_error(&q, &set.thrust_axis_body, &anti_velocity);
        self.thrust_loss_n = thrust * (1.0 - loss_angle.cos());
        let holding = match self.phase {
            Phase::Stabilize => true,
            Phase::Burn => false,
            Phase::Recovery => set.recovery,
        };
        let f_lvlh = if holding {
            laws::hold_range(&s.rel_r_lvlh, &s.rel_v_lvlh, &set.range)
        } else {
            Vec3::zeros()
        };
        let f_body = q * (lvlh.transpose() * f_lvlh);
        let rcs = self.rcs.fire(
            &f_body,
            set.period_s,
            set.rcs_force_n,
            set.rcs_min_impulse_n_s,
        );
        self.rcs_pulses += rcs.iter().filter(|f| **f != 0.0).count() as u64;
        self.rcs_slots += 3;
        self.out = Commands {
            thrust_n: thrust,
            rcs_body_n: rcs,
            torque_body_n_m: torque,
        };
    }

    /// The phase events: ignition once the time has come and the axis is
    /// on target, cut-off after the duration.
    fn step_phase(&mut self, t: f64, relative_error: f64, set: &Settings) {
        match self.phase {
            Phase::Stabilize if t >= set.burn_start_s && relative_error <= set.ignite_error_rad => {
                self.phase = Phase::Burn;
                self.ignited_s = t;
            }
            Phase::Burn if t >= self.ignited_s + set.burn_duration_s => {
                self.phase = Phase::Recovery
            }
            _ => {}
        }
    }
}
