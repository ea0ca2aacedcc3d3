//! The plant's variable table: one row per FMI scalar variable. It drives
//! the adapter's get/set dispatch AND the generated `modelDescription.xml`
//! (and the HTML and README variable lists), so they cannot drift apart.
//!
//! Value references are unique over all types: parameters 1.., inputs
//! 100.., outputs 200... Vectors are 1-based (`rcs.force[1]` is body x).
//! Quaternions rotate ECI to body, scalar last (SPEC section 1).

pub use fmi2::variables::{Causality, Enumeration, Initial, Start, VarType, Variability};

/// Parameters (causality parameter; variability fixed, `solver.method`
/// and `solver.step` tunable).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Param {
    /// `scene`.
    Scene,
    /// `scene.set`.
    SceneSet,
    /// `output.vtk_dir`.
    VtkDir,
    /// `output.vtk_interval`.
    VtkInterval,
    /// `solver.method`.
    Method,
    /// `solver.rtol`.
    Rtol,
    /// `solver.atol`.
    Atol,
    /// `solver.step`.
    Step,
    /// `tether.youngs_modulus`.
    TetherYoungs,
    /// `tether.damping_ratio`.
    TetherDamping,
    /// `tether.segments`.
    TetherSegments,
    /// `net.youngs_modulus`.
    NetYoungs,
    /// `net.damping_ratio`.
    NetDamping,
}

/// Inputs; the index is 0-based.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Input {
    /// `thrust`.
    Thrust,
    /// `rcs.force[k + 1]`.
    Rcs(usize),
    /// `control.torque[k + 1]`.
    Torque(usize),
    /// `winch[k + 1].reeled`.
    Winch(usize),
}

/// Energy ledger terms.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EnergyTerm {
    /// `energy.kinetic`.
    Kinetic,
    /// `energy.elastic`.
    Elastic,
    /// `energy.potential`.
    Potential,
    /// `energy.dissipated`.
    Dissipated,
    /// `energy.external_work`.
    ExternalWork,
    /// `energy.environment_work`.
    EnvironmentWork,
}

/// Outputs; indices are 0-based.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Output {
    /// `tether.tension`.
    TetherTension,
    /// `tether.tension_max`.
    TetherTensionMax,
    /// `net.tension_max`.
    NetTensionMax,
    /// `net.closing_tension_max`.
    ClosingTensionMax,
    /// `target.h_tow_axial`.
    TargetHTowAxial,
    /// `target.h_tow_cross`.
    TargetHTowCross,
    /// `rel.r_lvlh[k + 1]`.
    RelR(usize),
    /// `rel.v_lvlh[k + 1]`.
    RelV(usize),
    /// `rel.distance`.
    RelDistance,
    /// `chaser.r_eci[k + 1]`.
    ChaserR(usize),
    /// `chaser.v_eci[k + 1]`.
    ChaserV(usize),
    /// `chaser.q.{x, y, z, w}` by k.
    ChaserQ(usize),
    /// `chaser.omega_body[k + 1]`.
    ChaserOmega(usize),
    /// `target.q.{x, y, z, w}` by k.
    TargetQ(usize),
    /// `target.omega_body[k + 1]`.
    TargetOmega(usize),
    /// `target.h_body[k + 1]`.
    TargetH(usize),
    /// (bullet, axis)
    Bullet(usize, usize),
    /// `contact.force[k + 1]`.
    ContactForce(usize),
    /// `contact.torque[k + 1]`.
    ContactTorque(usize),
    /// `contact.count`.
    ContactCount,
    /// `contact.impact`.
    ContactImpact,
    /// `energy.*`.
    Energy(EnergyTerm),
    /// `work.rhs_evals`.
    RhsEvals,
    /// `work.factorizations`.
    Factorizations,
    /// `chaser.mass`.
    ChaserMass,
    /// `chaser.propellant_used`.
    ChaserPropellantUsed,
    /// `environment.density`.
    Density,
    /// `environment.sunlight`.
    Sunlight,
    /// `contact.body_distance`.
    BodyDistance,
    /// `contact.body_force`.
    BodyContactForce,
    /// `chaser.altitude`.
    ChaserAltitude,
    /// `chaser.flight_path_angle`.
    ChaserFlightPathAngle,
    /// `sun.direction_eci[k]`.
    SunDirection(usize),
    /// `winch[k + 1].reeled_actual`.
    WinchActual(usize),
    /// `winch[k + 1].stalled`.
    WinchStalled(usize),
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

/// A row of the plant's table.
pub type Var = fmi2::variables::Var<Slot>;

const fn input(
    name: &'static str,
    vr: u32,
    unit: &'static str,
    description: &'static str,
    i: Input,
) -> Var {
    Var::input(name, vr, unit, description, Slot::Input(i))
}

const fn output(
    name: &'static str,
    vr: u32,
    unit: &'static str,
    description: &'static str,
    o: Output,
) -> Var {
    Var::output(name, vr, unit, description, Slot::Output(o))
}

const fn output_discrete(
    name: &'static str,
    vr: u32,
    ty: VarType,
    description: &'static str,
    o: Output,
) -> Var {
    Var::output_discrete(name, vr, ty, description, Slot::Output(o))
}

const fn param(
    name: &'static str,
    vr: u32,
    ty: VarType,
    start: Start,
    unit: &'static str,
    description: &'static str,
    p: Param,
) -> Var {
    let v = Var::param(name, vr, ty, start, unit, description, Slot::Param(p));
    match ty {
        VarType::Enumeration => v.enumeration(SOLVER_METHOD),
        _ => v,
    }
}

/// The enumeration type of `solver.method`.
pub const SOLVER_METHOD: &str = "SolverMethod";

use crate::preset_names;
use crate::scene::{ATOL_RANGE_M, DEFAULT_PRESET, Method, RTOL_RANGE, STEP_RANGE_S, or_list};
use EnergyTerm as E;
use Input as I;
use Output as O;
use Param as P;
use VarType::{Boolean, Enumeration as Enum, Integer, Real, String as Str};

/// Closing winches the FMU can command: inputs `winch[1..=WINCH_INPUTS].reeled`.
/// A scene with more winches is refused when the instance builds it.
pub const WINCH_INPUTS: usize = 8;

// the instance keeps one warned bit per winch input in a u8 (and its FMU state)
const _: () = assert!(WINCH_INPUTS <= 8);

/// Bullets the FMU reports: outputs `bullet[1..=BULLET_OUTPUTS].r_lvlh`
/// (further bullets are simulated, not reported).
pub const BULLET_OUTPUTS: usize = 8;

/// `solver.method` value that keeps the scene's integrator; the schemes of
/// [`Method::ALL`] follow it in order.
pub const METHOD_SCENE: i32 = 1;

/// Items of the `SolverMethod` enumeration (`solver.method`): (value, name, description).
pub fn solver_methods() -> Vec<(i32, &'static str, &'static str)> {
    let mut items = vec![(METHOD_SCENE, "scene", "the scene's own integrator")];
    items.extend(
        Method::ALL
            .iter()
            .zip(METHOD_SCENE + 1..)
            .map(|(m, value)| (value, m.name(), m.description())),
    );
    items
}

/// The scheme of `solver.method` value `value`: `Some(None)` keeps the
/// scene's, `None` is not a value of the enumeration.
pub fn method_of(value: i32) -> Option<Option<Method>> {
    if value == METHOD_SCENE {
        return Some(None);
    }
    let k = usize::try_from(value.checked_sub(METHOD_SCENE + 1)?).ok()?;
    Method::ALL.get(k).map(|m| Some(*m))
}

/// `expected 1 (scene), 2 (verlet), ... or 5 (implicit)`, for messages.
pub fn methods_expected() -> String {
    let items: Vec<String> = solver_methods()
        .iter()
        .map(|(v, name, _)| format!("{v} ({name})"))
        .collect();
    format!("expected {}", or_list(&items))
}

/// Unit definitions: (name, exponents of kg, m, s, rad).
pub const UNITS: &[(&str, [i32; 4])] = &[
    ("kg", [1, 0, 0, 0]),
    ("kg/m3", [1, -3, 0, 0]),
    ("N", [1, 1, -2, 0]),
    ("N.m", [1, 2, -2, 0]),
    ("N.m.s", [1, 2, -1, 0]),
    ("J", [1, 2, -2, 0]),
    ("Pa", [1, -1, -2, 0]),
    ("m", [0, 1, 0, 0]),
    ("m/s", [0, 1, -1, 0]),
    ("s", [0, 0, 1, 0]),
    ("rad", [0, 0, 0, 1]),
    ("rad/s", [0, 0, -1, 1]),
];

/// The table, in `ModelVariables` order.
#[rustfmt::skip]
pub static VARIABLES: &[Var] = &[
    // parameters: set before or during initialization; 0 (or -1) keeps the scene's value
    param("scene", 1, Str, Start::String(DEFAULT_PRESET), "", concat!("scene: a preset (", crate::with_presets!(preset_names), ") or a .toml path, relative paths resolved in the FMU resources"), P::Scene),
    param("scene.set", 11, Str, Start::String(""), "", "assignments to any scene key, applied before the scene is checked: `key.path=VALUE` items separated by ; or new lines, VALUE in TOML (net.mesh_m=0.25; bullet[0].speed_m_s=2.5; target.initial.omega_body_deg_s=[0,5,0]), array entries 0-based; empty = none", P::SceneSet),
    param("output.vtk_dir", 12, Str, Start::String(""), "", "directory of a ParaView time series (tethernet.pvd, and net_, bodies_ and contacts_ .vtu files per frame; positions relative to the chaser, LVLH axes), written at the communication points; created if absent, an earlier series there replaced; empty = none. A write failure is a warning and stops the series", P::VtkDir),
    param("output.vtk_interval", 13, Real, Start::Real(0.0), "s", "time between ParaView frames: a frame at the first communication point at or after each multiple; 0 = every communication point", P::VtkInterval).range(Some(0.0), None),
    param("solver.method", 2, Enum, Start::Integer(1), "", "integrator (1 = the scene's own); tunable: set between steps, the integrator switches from the current state", P::Method).range(Some(1.0), Some(5.0)).tunable(),
    param("solver.rtol", 3, Real, Start::Real(0.0), "", "dopri5 relative tolerance: 0 (the scene's) or in [1e-14, 1)", P::Rtol).range(Some(0.0), Some(RTOL_RANGE.1)),
    param("solver.atol", 4, Real, Start::Real(0.0), "m", "dopri5 absolute tolerance: 0 (the scene's) or in [1e-15, 1e6]", P::Atol).range(Some(0.0), Some(ATOL_RANGE_M.1)),
    param("solver.step", 5, Real, Start::Real(0.0), "s", "integrator step or step bound: 0 (the scene's or automatic) or in [1e-9, 1000]; tunable, as solver.method", P::Step).range(Some(0.0), Some(STEP_RANGE_S.1)).tunable(),
    param("tether.youngs_modulus", 6, Real, Start::Real(0.0), "Pa", "tether Young's modulus (0 = the scene's)", P::TetherYoungs).range(Some(0.0), None),
    param("tether.damping_ratio", 7, Real, Start::Real(-1.0), "", "damping ratio of the tether's first axial mode: -1 (the scene's damping) or >= 0", P::TetherDamping).range(Some(-1.0), None),
    param("tether.segments", 8, Integer, Start::Integer(0), "", "tether segment count (0 = the scene's)", P::TetherSegments).range(Some(0.0), Some(100000.0)),
    param("net.youngs_modulus", 9, Real, Start::Real(0.0), "Pa", "net thread Young's modulus (0 = the scene's)", P::NetYoungs).range(Some(0.0), None),
    param("net.damping_ratio", 10, Real, Start::Real(-1.0), "", "net thread damping ratio xi: -1 (the scene's) or >= 0", P::NetDamping).range(Some(-1.0), None),
    // inputs: held constant over a communication step
    input("thrust", 100, "N", "main thrust along the chaser thrust axis", I::Thrust),
    input("rcs.force[1]", 101, "N", "RCS force, chaser body x", I::Rcs(0)),
    input("rcs.force[2]", 102, "N", "RCS force, chaser body y", I::Rcs(1)),
    input("rcs.force[3]", 103, "N", "RCS force, chaser body z", I::Rcs(2)),
    input("control.torque[1]", 104, "N.m", "attitude control torque, chaser body x", I::Torque(0)),
    input("control.torque[2]", 105, "N.m", "attitude control torque, chaser body y", I::Torque(1)),
    input("control.torque[3]", 106, "N.m", "attitude control torque, chaser body z", I::Torque(2)),
    input("winch[1].reeled", 107, "m", "length reeled in by closing winch 1, in bullet[1]: the ring span from bullet 1's knot to the next bullet's, its setpoint: reached at the end of the communication step at constant speed, or followed at the limits of [net.closing.winch]; clamped with a warning beyond its stored length", I::Winch(0)),
    input("winch[2].reeled", 108, "m", "length reeled in by closing winch 2, in bullet[2]: the ring span from bullet 2's knot to the next bullet's, its setpoint: reached at the end of the communication step at constant speed, or followed at the limits of [net.closing.winch]; clamped with a warning beyond its stored length", I::Winch(1)),
    input("winch[3].reeled", 109, "m", "length reeled in by closing winch 3, in bullet[3]: the ring span from bullet 3's knot to the next bullet's, its setpoint: reached at the end of the communication step at constant speed, or followed at the limits of [net.closing.winch]; clamped with a warning beyond its stored length", I::Winch(2)),
    input("winch[4].reeled", 110, "m", "length reeled in by closing winch 4, in bullet[4]: the ring span from bullet 4's knot to the next bullet's, its setpoint: reached at the end of the communication step at constant speed, or followed at the limits of [net.closing.winch]; clamped with a warning beyond its stored length", I::Winch(3)),
    input("winch[5].reeled", 111, "m", "length reeled in by closing winch 5, in bullet[5]: the ring span from bullet 5's knot to the next bullet's, its setpoint: reached at the end of the communication step at constant speed, or followed at the limits of [net.closing.winch]; clamped with a warning beyond its stored length", I::Winch(4)),
    input("winch[6].reeled", 112, "m", "length reeled in by closing winch 6, in bullet[6]: the ring span from bullet 6's knot to the next bullet's, its setpoint: reached at the end of the communication step at constant speed, or followed at the limits of [net.closing.winch]; clamped with a warning beyond its stored length", I::Winch(5)),
    input("winch[7].reeled", 113, "m", "length reeled in by closing winch 7, in bullet[7]: the ring span from bullet 7's knot to the next bullet's, its setpoint: reached at the end of the communication step at constant speed, or followed at the limits of [net.closing.winch]; clamped with a warning beyond its stored length", I::Winch(6)),
    input("winch[8].reeled", 114, "m", "length reeled in by closing winch 8, in bullet[8]: the ring span from bullet 8's knot to the next bullet's, its setpoint: reached at the end of the communication step at constant speed, or followed at the limits of [net.closing.winch]; clamped with a warning beyond its stored length", I::Winch(7)),
    // outputs
    output("tether.tension", 200, "N", "tension of the tether segment at its first end (the chaser)", O::TetherTension),
    output("tether.tension_max", 201, "N", "largest tether segment tension", O::TetherTensionMax),
    output("net.tension_max", 202, "N", "largest net thread tension", O::NetTensionMax),
    output("net.closing_tension_max", 271, "N", "largest closing-ring segment tension (the winch controller's stall signal; 0 without a ring)", O::ClosingTensionMax),
    output("rel.r_lvlh[1]", 203, "m", "target position relative to the chaser, chaser LVLH x (R-bar)", O::RelR(0)),
    output("rel.r_lvlh[2]", 204, "m", "target position relative to the chaser, chaser LVLH y (V-bar)", O::RelR(1)),
    output("rel.r_lvlh[3]", 205, "m", "target position relative to the chaser, chaser LVLH z (H-bar)", O::RelR(2)),
    output("rel.v_lvlh[1]", 206, "m/s", "target velocity relative to the chaser, seen in the rotating LVLH, x", O::RelV(0)),
    output("rel.v_lvlh[2]", 207, "m/s", "target velocity relative to the chaser, seen in the rotating LVLH, y", O::RelV(1)),
    output("rel.v_lvlh[3]", 208, "m/s", "target velocity relative to the chaser, seen in the rotating LVLH, z", O::RelV(2)),
    output("rel.distance", 209, "m", "distance between the chaser and target centres of mass", O::RelDistance),
    output("chaser.r_eci[1]", 210, "m", "chaser position, ECI x (scene axes in free space)", O::ChaserR(0)),
    output("chaser.r_eci[2]", 211, "m", "chaser position, ECI y", O::ChaserR(1)),
    output("chaser.r_eci[3]", 212, "m", "chaser position, ECI z", O::ChaserR(2)),
    output("chaser.v_eci[1]", 213, "m/s", "chaser velocity, ECI x", O::ChaserV(0)),
    output("chaser.v_eci[2]", 214, "m/s", "chaser velocity, ECI y", O::ChaserV(1)),
    output("chaser.v_eci[3]", 215, "m/s", "chaser velocity, ECI z", O::ChaserV(2)),
    output("chaser.q.x", 216, "", "chaser attitude quaternion ECI to body, x", O::ChaserQ(0)),
    output("chaser.q.y", 217, "", "chaser attitude quaternion ECI to body, y", O::ChaserQ(1)),
    output("chaser.q.z", 218, "", "chaser attitude quaternion ECI to body, z", O::ChaserQ(2)),
    output("chaser.q.w", 219, "", "chaser attitude quaternion ECI to body, w (scalar)", O::ChaserQ(3)),
    output("chaser.omega_body[1]", 220, "rad/s", "chaser angular velocity, body x", O::ChaserOmega(0)),
    output("chaser.omega_body[2]", 221, "rad/s", "chaser angular velocity, body y", O::ChaserOmega(1)),
    output("chaser.omega_body[3]", 222, "rad/s", "chaser angular velocity, body z", O::ChaserOmega(2)),
    output("target.q.x", 223, "", "target attitude quaternion ECI to body, x", O::TargetQ(0)),
    output("target.q.y", 224, "", "target attitude quaternion ECI to body, y", O::TargetQ(1)),
    output("target.q.z", 225, "", "target attitude quaternion ECI to body, z", O::TargetQ(2)),
    output("target.q.w", 226, "", "target attitude quaternion ECI to body, w (scalar)", O::TargetQ(3)),
    output("target.omega_body[1]", 227, "rad/s", "target angular velocity, body x", O::TargetOmega(0)),
    output("target.omega_body[2]", 228, "rad/s", "target angular velocity, body y", O::TargetOmega(1)),
    output("target.omega_body[3]", 229, "rad/s", "target angular velocity, body z", O::TargetOmega(2)),
    output("target.h_body[1]", 230, "N.m.s", "target angular momentum I w, body x", O::TargetH(0)),
    output("target.h_body[2]", 231, "N.m.s", "target angular momentum I w, body y", O::TargetH(1)),
    output("target.h_body[3]", 232, "N.m.s", "target angular momentum I w, body z", O::TargetH(2)),
    output("bullet[1].r_lvlh[1]", 233, "m", "bullet 1 relative to the chaser, chaser LVLH x", O::Bullet(0, 0)),
    output("bullet[1].r_lvlh[2]", 234, "m", "bullet 1 relative to the chaser, chaser LVLH y", O::Bullet(0, 1)),
    output("bullet[1].r_lvlh[3]", 235, "m", "bullet 1 relative to the chaser, chaser LVLH z", O::Bullet(0, 2)),
    output("bullet[2].r_lvlh[1]", 236, "m", "bullet 2 relative to the chaser, chaser LVLH x", O::Bullet(1, 0)),
    output("bullet[2].r_lvlh[2]", 237, "m", "bullet 2 relative to the chaser, chaser LVLH y", O::Bullet(1, 1)),
    output("bullet[2].r_lvlh[3]", 238, "m", "bullet 2 relative to the chaser, chaser LVLH z", O::Bullet(1, 2)),
    output("bullet[3].r_lvlh[1]", 239, "m", "bullet 3 relative to the chaser, chaser LVLH x", O::Bullet(2, 0)),
    output("bullet[3].r_lvlh[2]", 240, "m", "bullet 3 relative to the chaser, chaser LVLH y", O::Bullet(2, 1)),
    output("bullet[3].r_lvlh[3]", 241, "m", "bullet 3 relative to the chaser, chaser LVLH z", O::Bullet(2, 2)),
    output("bullet[4].r_lvlh[1]", 242, "m", "bullet 4 relative to the chaser, chaser LVLH x", O::Bullet(3, 0)),
    output("bullet[4].r_lvlh[2]", 243, "m", "bullet 4 relative to the chaser, chaser LVLH y", O::Bullet(3, 1)),
    output("bullet[4].r_lvlh[3]", 244, "m", "bullet 4 relative to the chaser, chaser LVLH z", O::Bullet(3, 2)),
    output("bullet[5].r_lvlh[1]", 245, "m", "bullet 5 relative to the chaser, chaser LVLH x", O::Bullet(4, 0)),
    output("bullet[5].r_lvlh[2]", 246, "m", "bullet 5 relative to the chaser, chaser LVLH y", O::Bullet(4, 1)),
    output("bullet[5].r_lvlh[3]", 247, "m", "bullet 5 relative to the chaser, chaser LVLH z", O::Bullet(4, 2)),
    output("bullet[6].r_lvlh[1]", 248, "m", "bullet 6 relative to the chaser, chaser LVLH x", O::Bullet(5, 0)),
    output("bullet[6].r_lvlh[2]", 249, "m", "bullet 6 relative to the chaser, chaser LVLH y", O::Bullet(5, 1)),
    output("bullet[6].r_lvlh[3]", 250, "m", "bullet 6 relative to the chaser, chaser LVLH z", O::Bullet(5, 2)),
    output("bullet[7].r_lvlh[1]", 251, "m", "bullet 7 relative to the chaser, chaser LVLH x", O::Bullet(6, 0)),
    output("bullet[7].r_lvlh[2]", 252, "m", "bullet 7 relative to the chaser, chaser LVLH y", O::Bullet(6, 1)),
    output("bullet[7].r_lvlh[3]", 253, "m", "bullet 7 relative to the chaser, chaser LVLH z", O::Bullet(6, 2)),
    output("bullet[8].r_lvlh[1]", 254, "m", "bullet 8 relative to the chaser, chaser LVLH x", O::Bullet(7, 0)),
    output("bullet[8].r_lvlh[2]", 255, "m", "bullet 8 relative to the chaser, chaser LVLH y", O::Bullet(7, 1)),
    output("bullet[8].r_lvlh[3]", 256, "m", "bullet 8 relative to the chaser, chaser LVLH z", O::Bullet(7, 2)),
    output("contact.force[1]", 257, "N", "net-on-target contact force, chaser LVLH x", O::ContactForce(0)),
    output("contact.force[2]", 258, "N", "net-on-target contact force, chaser LVLH y", O::ContactForce(1)),
    output("contact.force[3]", 259, "N", "net-on-target contact force, chaser LVLH z", O::ContactForce(2)),
    output("contact.torque[1]", 260, "N.m", "net-on-target contact torque about the target centre of mass, target body x", O::ContactTorque(0)),
    output("contact.torque[2]", 261, "N.m", "net-on-target contact torque about the target centre of mass, target body y", O::ContactTorque(1)),
    output("contact.torque[3]", 262, "N.m", "net-on-target contact torque about the target centre of mass, target body z", O::ContactTorque(2)),
    output_discrete("contact.count", 263, Integer, "number of active net-target contacts", O::ContactCount),
    output_discrete("contact.impact", 264, Boolean, "latched true at the first net-target contact (the host's trigger for closing)", O::ContactImpact),
    output("energy.kinetic", 265, "J", "kinetic energy, absolute velocities", O::Energy(E::Kinetic)),
    output("energy.elastic", 266, "J", "elastic energy of tether and net threads and of contact", O::Energy(E::Elastic)),
    output("energy.potential", 267, "J", "gravitational potential energy (0 without gravity)", O::Energy(E::Potential)),
    output("energy.dissipated", 268, "J", "energy dissipated since t = 0 (thread damping, contact hysteresis, friction)", O::Energy(E::Dissipated)),
    output("energy.external_work", 269, "J", "work done by the host inputs since t = 0 (with propulsion, less the energy its exhaust carries away)", O::Energy(E::ExternalWork)),
    output_discrete("work.rhs_evals", 270, Integer, "force (right-hand-side) evaluations so far", O::RhsEvals),
    output_discrete("work.factorizations", 302, Integer, "system matrix factorizations of the implicit scheme so far (about one a step when threads do not snap taut and slack)", O::Factorizations),
    output("target.h_tow_axial", 272, "N.m.s", "target angular momentum along the tow line (target to chaser centre of mass); no tether or net torque acts about it", O::TargetHTowAxial),
    output("target.h_tow_cross", 273, "N.m.s", "magnitude of the target angular momentum across the tow line (tumble, tail wagging)", O::TargetHTowCross),
    output("energy.environment_work", 274, "J", "work done by drag and solar pressure since t = 0 (0 without them)", O::Energy(E::EnvironmentWork)),
    output("chaser.mass", 275, "kg", "chaser mass with its lumped share of the tether, falling as its thrusters burn propellant", O::ChaserMass),
    output("chaser.propellant_used", 276, "kg", "propellant the chaser has burnt since t = 0 (0 without propulsion)", O::ChaserPropellantUsed),
    output("environment.density", 277, "kg/m3", "atmospheric density at the chaser (0 without drag)", O::Density),
    output("environment.sunlight", 278, "", "fraction of the Sun's disc in view at the reference point (1 without srp)", O::Sunlight),
    output("contact.body_distance", 279, "m", "closest distance between the chaser's and the target's boxes, minus the deepest penetration when they overlap (0 without both bodies)", O::BodyDistance),
    output("contact.body_force", 280, "N", "magnitude of the chaser-target contact force (0 without effect body_contact)", O::BodyContactForce),
    output("chaser.altitude", 281, "m", "chaser altitude above the WGS-84 ellipsoid (0 in free space)", O::ChaserAltitude),
    output("chaser.flight_path_angle", 282, "rad", "chaser inertial flight path angle: ECI velocity above the local horizontal, negative descending (0 in free space)", O::ChaserFlightPathAngle),
    output("sun.direction_eci[1]", 283, "", "unit vector from the chaser toward the Sun, ECI x (0 without orbit.epoch)", O::SunDirection(0)),
    output("sun.direction_eci[2]", 284, "", "unit vector from the chaser toward the Sun, ECI y", O::SunDirection(1)),
    output("sun.direction_eci[3]", 285, "", "unit vector from the chaser toward the Sun, ECI z", O::SunDirection(2)),
    output("winch[1].reeled_actual", 286, "m", "length closing winch 1 has reeled in (its setpoint winch[1].reeled as the winch followed it; 0 without a ring)", O::WinchActual(0)),
    output("winch[2].reeled_actual", 287, "m", "length closing winch 2 has reeled in (its setpoint winch[2].reeled as the winch followed it; 0 without a ring)", O::WinchActual(1)),
    output("winch[3].reeled_actual", 288, "m", "length closing winch 3 has reeled in (its setpoint winch[3].reeled as the winch followed it; 0 without a ring)", O::WinchActual(2)),
    output("winch[4].reeled_actual", 289, "m", "length closing winch 4 has reeled in (its setpoint winch[4].reeled as the winch followed it; 0 without a ring)", O::WinchActual(3)),
    output("winch[5].reeled_actual", 290, "m", "length closing winch 5 has reeled in (its setpoint winch[5].reeled as the winch followed it; 0 without a ring)", O::WinchActual(4)),
    output("winch[6].reeled_actual", 291, "m", "length closing winch 6 has reeled in (its setpoint winch[6].reeled as the winch followed it; 0 without a ring)", O::WinchActual(5)),
    output("winch[7].reeled_actual", 292, "m", "length closing winch 7 has reeled in (its setpoint winch[7].reeled as the winch followed it; 0 without a ring)", O::WinchActual(6)),
    output("winch[8].reeled_actual", 293, "m", "length closing winch 8 has reeled in (its setpoint winch[8].reeled as the winch followed it; 0 without a ring)", O::WinchActual(7)),
    output_discrete("winch[1].stalled", 294, Boolean, "closing winch 1 stopped reeling in during the last step: the thread at its drum pulled at its max_tension_n", O::WinchStalled(0)),
    output_discrete("winch[2].stalled", 295, Boolean, "closing winch 2 stopped reeling in during the last step: the thread at its drum pulled at its max_tension_n", O::WinchStalled(1)),
    output_discrete("winch[3].stalled", 296, Boolean, "closing winch 3 stopped reeling in during the last step: the thread at its drum pulled at its max_tension_n", O::WinchStalled(2)),
    output_discrete("winch[4].stalled", 297, Boolean, "closing winch 4 stopped reeling in during the last step: the thread at its drum pulled at its max_tension_n", O::WinchStalled(3)),
    output_discrete("winch[5].stalled", 298, Boolean, "closing winch 5 stopped reeling in during the last step: the thread at its drum pulled at its max_tension_n", O::WinchStalled(4)),
    output_discrete("winch[6].stalled", 299, Boolean, "closing winch 6 stopped reeling in during the last step: the thread at its drum pulled at its max_tension_n", O::WinchStalled(5)),
    output_discrete("winch[7].stalled", 300, Boolean, "closing winch 7 stopped reeling in during the last step: the thread at its drum pulled at its max_tension_n", O::WinchStalled(6)),
    output_discrete("winch[8].stalled", 301, Boolean, "closing winch 8 stopped reeling in during the last step: the thread at its drum pulled at its max_tension_n", O::WinchStalled(7)),
];

/// The row of value reference `vr`, if any.
pub fn by_vr(vr: u32) -> Option<&'static Var> {
    VARIABLES.iter().find(|v| v.vr == vr)
}

/// The row named `name`, if any.
pub fn by_name(name: &str) -> Option<&'static Var> {
    VARIABLES.iter().find(|v| v.name == name)
}

/// The `SolverMethod` enumeration of the model description.
pub fn enumerations() -> Vec<Enumeration> {
    vec![Enumeration {
        name: SOLVER_METHOD,
        description: "integration scheme",
        items: solver_methods(),
    }]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_has_one_row_per_winch_input_and_three_per_bullet_output() {
        let winches: Vec<usize> = VARIABLES
            .iter()
            .filter_map(|v| match v.slot {
                Slot::Input(Input::Winch(k)) => Some(k),
                _ => None,
            })
            .collect();
        assert_eq!(winches, (0..WINCH_INPUTS).collect::<Vec<_>>());
        let bullets = VARIABLES
            .iter()
            .filter(|v| matches!(v.slot, Slot::Output(Output::Bullet(b, k)) if b < BULLET_OUTPUTS && k < 3))
            .count();
        let any_bullet = VARIABLES
            .iter()
            .filter(|v| matches!(v.slot, Slot::Output(Output::Bullet(..))))
            .count();
        assert_eq!(
            (bullets, any_bullet),
            (3 * BULLET_OUTPUTS, 3 * BULLET_OUTPUTS)
        );
        for (k, v) in VARIABLES.iter().enumerate() {
            if let Slot::Input(Input::Winch(w)) = v.slot {
                assert_eq!(v.name, format!("winch[{}].reeled", w + 1), "row {k}");
            }
        }
    }

    #[test]
    fn the_scene_parameter_names_every_preset_and_starts_at_the_default() {
        let scene = by_name("scene").expect("scene parameter");
        for name in crate::scene::preset_names() {
            assert!(scene.description.contains(name), "{name} missing");
        }
        assert_eq!(scene.start, Start::String(crate::scene::DEFAULT_PRESET));
    }

    #[test]
    fn method_values_round_trip_through_the_enumeration() {
        for (value, name, _) in solver_methods() {
            let m = method_of(value).expect("a value of the table");
            assert_eq!(m.map_or("scene", |m| m.name()), name);
        }
        assert_eq!(method_of(0), None);
        assert_eq!(method_of(METHOD_SCENE + 1 + Method::ALL.len() as i32), None);
        assert!(methods_expected().ends_with("or 5 (implicit)"));
    }
}
