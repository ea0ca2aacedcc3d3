//! The controller's variable table. Coupling is by name: each output has
//! the name of the plant input it drives, each input the name of the
//! plant output it reads; a host connects equal names and nothing else.

use fmi2::variables::{Start, VarType};

/// Parameters.
#[allow(missing_docs)] // each variant is the parameter of its name in the table
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Param {
    Period,
    BurnStart,
    BurnDuration,
    BurnThrust,
    IgniteError,
    AttitudeKp,
    AttitudeKd,
    TorqueMax,
    Range,
    RangeKp,
    RangeKd,
    RcsForce,
    RcsMinImpulse,
    SlackTension,
    Recovery,
    ThrustAxis(usize),
    Steering,
    PanelNormal(usize),
}

/// Inputs (plant outputs); indices 0-based.
#[allow(missing_docs)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Input {
    ChaserQ(usize),
    ChaserOmega(usize),
    ChaserR(usize),
    ChaserV(usize),
    RelR(usize),
    RelV(usize),
    Tension,
    Sun(usize),
}

/// Outputs (plant inputs and the controller's own signals).
#[allow(missing_docs)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Output {
    Thrust,
    Rcs(usize),
    Torque(usize),
    Mode,
    PointingError,
    ThrustLoss,
    Slack,
    RcsDuty,
    SunIncidence,
}

/// Where a variable's value lives.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Slot {
    /// A parameter.
    Param(Param),
    /// An input.
    Input(Input),
    /// An output.
    Output(Output),
}

/// A row of the controller's table.
pub type Var = fmi2::variables::Var<Slot>;

const fn real(
    name: &'static str,
    vr: u32,
    start: f64,
    unit: &'static str,
    description: &'static str,
    p: Param,
) -> Var {
    Var::param(
        name,
        vr,
        VarType::Real,
        Start::Real(start),
        unit,
        description,
        Slot::Param(p),
    )
}

const fn input(
    name: &'static str,
    vr: u32,
    start: f64,
    unit: &'static str,
    description: &'static str,
    i: Input,
) -> Var {
    Var {
        start: Start::Real(start),
        ..Var::input(name, vr, unit, description, Slot::Input(i))
    }
}

/// Commands and signals change only at samples: discrete.
const fn output(
    name: &'static str,
    vr: u32,
    ty: VarType,
    unit: &'static str,
    description: &'static str,
    o: Output,
) -> Var {
    Var {
        unit,
        ..Var::output_discrete(name, vr, ty, description, Slot::Output(o))
    }
}

/// Units as exponents of (kg, m, s, rad).
pub const UNITS: &[(&str, [i32; 4])] = &[
    ("N", [1, 1, -2, 0]),
    ("N.s", [1, 1, -1, 0]),
    ("N/m", [1, 0, -2, 0]),
    ("N.s/m", [1, 0, -1, 0]),
    ("N.m", [1, 2, -2, 0]),
    ("N.m.s", [1, 2, -1, 0]),
    ("m", [0, 1, 0, 0]),
    ("m/s", [0, 1, -1, 0]),
    ("s", [0, 0, 1, 0]),
    ("rad", [0, 0, 0, 1]),
    ("rad/s", [0, 0, -1, 1]),
];

use Input as I;
use Output as O;
use Param as P;
use VarType::{Boolean, Integer, Real};

/// The table, in `ModelVariables` order.
#[rustfmt::skip]
pub static VARIABLES: &[Var] = &[
    // parameters (defaults: the paper's Table 2 and section 4.1 where it gives them, else assumptions)
    real("gnc.period", 1, 0.1, "s", "controller sample period; commands are held between samples", P::Period),
    real("burn.start", 2, 60.0, "s", "earliest ignition (assumption: a minute of stabilisation)", P::BurnStart),
    real("burn.duration", 3, 1300.0, "s", "burn length (Table 2: 1300 s)", P::BurnDuration),
    real("burn.thrust", 4, 800.0, "N", "main thrust during the burn (Table 2: 2 x 400 N)", P::BurnThrust),
    real("burn.ignite_error", 5, 0.087266, "rad", "largest pointing error at ignition (assumption: 5 deg)", P::IgniteError),
    real("attitude.kp", 6, 50.0, "N.m", "attitude proportional gain per radian of pointing error (assumption)", P::AttitudeKp),
    real("attitude.kd", 7, 600.0, "N.m.s", "attitude rate gain per rad/s of body rate off the orbit rate (the targets turn with the orbit; assumption)", P::AttitudeKd),
    real("attitude.torque_max", 8, 20.0, "N.m", "largest control torque, norm (assumption: reaction wheels)", P::TorqueMax),
    real("range.target", 9, 103.0, "m", "distance held between the centres of mass (deorbit: 100 m of tether and two 1.5 m half-sides)", P::Range),
    real("range.kp", 10, 2.0, "N/m", "range proportional gain (assumption)", P::RangeKp),
    real("range.kd", 11, 60.0, "N.s/m", "relative velocity gain (assumption)", P::RangeKd),
    real("rcs.force_max", 12, 25.0, "N", "RCS thrust per axis (paper section 4.1: 25 N)", P::RcsForce),
    real("rcs.min_impulse", 13, 0.5, "N.s", "RCS minimum impulse bit (assumption); the period times rcs.force_max must reach it", P::RcsMinImpulse),
    real("slack.tension", 14, 1.0, "N", "below this tether tension the tether counts as slack (gnc.slack)", P::SlackTension),
    Var::param("recovery", 15, Boolean, Start::Boolean(true), "", "after the burn the RCS holds the range so the bodies do not meet", Slot::Param(P::Recovery)),
    real("chaser.thrust_axis_body[1]", 16, 0.0, "", "main thrust direction, chaser body x (deorbit preset: -y)", P::ThrustAxis(0)),
    real("chaser.thrust_axis_body[2]", 17, -1.0, "", "main thrust direction, chaser body y", P::ThrustAxis(1)),
    real("chaser.thrust_axis_body[3]", 18, 0.0, "", "main thrust direction, chaser body z", P::ThrustAxis(2)),
    Var::param("panel.steering", 19, Boolean, Start::Boolean(false), "", "solar-panel steering: roll about the thrust axis to bring the panel normal nearest the Sun (paper section 4.1)", Slot::Param(P::Steering)),
    real("panel.normal_body[1]", 20, 1.0, "", "solar-panel normal, chaser body x (across the thrust axis; assumption)", P::PanelNormal(0)),
    real("panel.normal_body[2]", 21, 0.0, "", "solar-panel normal, chaser body y", P::PanelNormal(1)),
    real("panel.normal_body[3]", 22, 0.0, "", "solar-panel normal, chaser body z", P::PanelNormal(2)),
    // inputs: the plant outputs of the same names
    input("chaser.q.x", 100, 0.0, "", "chaser attitude quaternion ECI to body, x", I::ChaserQ(0)),
    input("chaser.q.y", 101, 0.0, "", "chaser attitude quaternion ECI to body, y", I::ChaserQ(1)),
    input("chaser.q.z", 102, 0.0, "", "chaser attitude quaternion ECI to body, z", I::ChaserQ(2)),
    input("chaser.q.w", 103, 1.0, "", "chaser attitude quaternion ECI to body, w (scalar)", I::ChaserQ(3)),
    input("chaser.omega_body[1]", 104, 0.0, "rad/s", "chaser angular velocity, body x", I::ChaserOmega(0)),
    input("chaser.omega_body[2]", 105, 0.0, "rad/s", "chaser angular velocity, body y", I::ChaserOmega(1)),
    input("chaser.omega_body[3]", 106, 0.0, "rad/s", "chaser angular velocity, body z", I::ChaserOmega(2)),
    input("chaser.r_eci[1]", 107, 0.0, "m", "chaser position, ECI x", I::ChaserR(0)),
    input("chaser.r_eci[2]", 108, 0.0, "m", "chaser position, ECI y", I::ChaserR(1)),
    input("chaser.r_eci[3]", 109, 0.0, "m", "chaser position, ECI z", I::ChaserR(2)),
    input("chaser.v_eci[1]", 110, 0.0, "m/s", "chaser velocity, ECI x", I::ChaserV(0)),
    input("chaser.v_eci[2]", 111, 0.0, "m/s", "chaser velocity, ECI y", I::ChaserV(1)),
    input("chaser.v_eci[3]", 112, 0.0, "m/s", "chaser velocity, ECI z", I::ChaserV(2)),
    input("rel.r_lvlh[1]", 113, 0.0, "m", "target position relative to the chaser, chaser LVLH x", I::RelR(0)),
    input("rel.r_lvlh[2]", 114, 0.0, "m", "target position relative to the chaser, chaser LVLH y", I::RelR(1)),
    input("rel.r_lvlh[3]", 115, 0.0, "m", "target position relative to the chaser, chaser LVLH z", I::RelR(2)),
    input("rel.v_lvlh[1]", 116, 0.0, "m/s", "target velocity relative to the chaser in the rotating LVLH, x", I::RelV(0)),
    input("rel.v_lvlh[2]", 117, 0.0, "m/s", "target velocity relative to the chaser in the rotating LVLH, y", I::RelV(1)),
    input("rel.v_lvlh[3]", 118, 0.0, "m/s", "target velocity relative to the chaser in the rotating LVLH, z", I::RelV(2)),
    input("tether.tension", 119, 0.0, "N", "tether tension at the chaser", I::Tension),
    input("sun.direction_eci[1]", 120, 0.0, "", "unit vector from the chaser toward the Sun, ECI x (zero: no steering)", I::Sun(0)),
    input("sun.direction_eci[2]", 121, 0.0, "", "unit vector from the chaser toward the Sun, ECI y", I::Sun(1)),
    input("sun.direction_eci[3]", 122, 0.0, "", "unit vector from the chaser toward the Sun, ECI z", I::Sun(2)),
    // outputs: the plant inputs of the same names, then the controller's signals
    output("thrust", 200, Real, "N", "main thrust command along the chaser thrust axis", O::Thrust),
    output("rcs.force[1]", 201, Real, "N", "RCS force command, chaser body x (0 or +-rcs.force_max)", O::Rcs(0)),
    output("rcs.force[2]", 202, Real, "N", "RCS force command, chaser body y", O::Rcs(1)),
    output("rcs.force[3]", 203, Real, "N", "RCS force command, chaser body z", O::Rcs(2)),
    output("control.torque[1]", 204, Real, "N.m", "attitude control torque command, chaser body x", O::Torque(0)),
    output("control.torque[2]", 205, Real, "N.m", "attitude control torque command, chaser body y", O::Torque(1)),
    output("control.torque[3]", 206, Real, "N.m", "attitude control torque command, chaser body z", O::Torque(2)),
    output("gnc.mode", 207, Integer, "", "phase: 1 stabilise, 2 burn, 3 recovery", O::Mode),
    output("gnc.pointing_error", 208, Real, "rad", "angle of the thrust axis from its target direction (anti-velocity in the burn, away from the target otherwise)", O::PointingError),
    output("gnc.thrust_loss", 209, Real, "N", "thrust lost to the misalignment with the anti-velocity, T (1 - cos angle)", O::ThrustLoss),
    output("gnc.slack", 210, Boolean, "", "the tether tension is below slack.tension", O::Slack),
    output("gnc.rcs_duty", 211, Real, "", "share of axis-samples with an RCS pulse since t = 0", O::RcsDuty),
    output("gnc.sun_incidence", 212, Real, "rad", "angle between the solar-panel normal and the Sun (0: facing it)", O::SunIncidence),
];
