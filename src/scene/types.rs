//! The scene as data: what a TOML scene file holds, field by field.
//!
//! Every physical field names its unit in its key (`_m`, `_kg`, `_deg`, ...).
//! Unknown keys are errors (`deny_unknown_fields`). Positions and velocities
//! of bodies are given relative to the reference orbit, in its LVLH frame at
//! t = 0 (paper's LVLH: X toward the Earth, Z opposite the orbit normal,
//! Y = Z x X) or in ECI-aligned axes; in a scene without an orbit both mean
//! the scene's inertial axes.

use serde::Deserialize;

/// A whole scene.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scene {
    /// Short name, used in logs and outputs.
    pub name: String,
    /// Free text: what the scene shows and where its values come from.
    #[serde(default)]
    pub description: String,
    /// Reference orbit; absent means free space (no gravity possible).
    pub orbit: Option<OrbitSpec>,
    /// The effects that are on; anything not listed costs nothing.
    #[serde(default)]
    pub effects: Vec<Effect>,
    /// The chaser spacecraft; absent in net-only scenes.
    pub chaser: Option<BodySpec>,
    /// The debris.
    pub target: Option<BodySpec>,
    /// The tether.
    pub tether: Option<TetherSpec>,
    /// The net.
    pub net: Option<NetSpec>,
    /// Bullets, each holding one net node.
    #[serde(default)]
    pub bullet: Vec<BulletSpec>,
    #[serde(default)]
    /// Integrator settings; default verlet.
    pub integrator: IntegratorSpec,
    /// Contact settings, needed by the `contact` effect.
    pub contact: Option<ContactSpec>,
    /// Atmosphere and drag coefficients of the `drag` effect; default: all defaults.
    pub drag: Option<DragSpec>,
    /// Reflectivity of the `srp` effect; default: all defaults.
    pub srp: Option<SrpSpec>,
    /// Stiffness and hysteresis of the `body_contact` effect; default: all defaults.
    #[serde(default)]
    pub body_contact: Option<BodyContactSpec>,
}

/// Effects a scene can switch on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Effect {
    /// Point-mass Earth gravity (needs an orbit).
    Gravity,
    /// J2 zonal term on top of point-mass gravity.
    J2,
    /// Gravity-gradient torque on rigid bodies.
    GravityGradient,
    /// Hunt-Crossley node-body contact (needs a `[contact]` table).
    Contact,
    /// Regularised Coulomb friction on contacts (needs `contact`).
    Friction,
    /// Aerodynamic drag on threads and bodies (needs an orbit; `[drag]`).
    Drag,
    /// Solar radiation pressure with the Earth's shadow (needs an orbit
    /// with an epoch; `[srp]`).
    Srp,
    /// Hunt-Crossley contact between the chaser's and the target's boxes
    /// (needs both bodies; `[body_contact]`).
    BodyContact,
}

/// The `[body_contact]` table: Hunt-Crossley between the chaser's and the
/// target's boxes at every point of their contact manifold.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BodyContactSpec {
    /// k_c of each manifold point \[N/m^1.5\], > 0; default 1e6 (an
    /// assumption: structure and insulation blankets, a few cm at 1 kN).
    #[serde(default = "default_body_stiffness")]
    pub stiffness_n_m1_5: f64,
    /// Hysteresis alpha \[s/m\], >= 0 (restitution e ~ 1 - alpha v); default
    /// 0.2 (an assumption, within the 0.08-0.32 s/m the paper quotes for metals).
    #[serde(default = "default_body_alpha")]
    pub hysteresis_alpha_s_m: f64,
}

fn default_body_stiffness() -> f64 {
    1e6
}
fn default_body_alpha() -> f64 {
    0.2
}

impl Default for BodyContactSpec {
    fn default() -> Self {
        Self {
            stiffness_n_m1_5: default_body_stiffness(),
            hysteresis_alpha_s_m: default_body_alpha(),
        }
    }
}

/// Density model of the `drag` effect.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AtmosphereModel {
    /// Vallado's exponential table: altitude only (the default).
    #[default]
    Exponential,
    /// NRLMSISE-00: altitude, place, time and the solar and geomagnetic
    /// drivers (needs `orbit.epoch`).
    Nrlmsise00,
}

/// Drag on a thread segment, each half moving with its node (paper eq. 4-5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ThreadDragLaw {
    /// The paper's eq. 4-5: -(1/2) rho c_d D (l/2) |v| v_n per half (the default).
    #[default]
    Paper,
    /// Cross flow: -(1/2) rho c_d D (l/2) |v_n| v_n, the sharper law for oblique flow.
    CrossFlow,
}

fn default_f107() -> f64 {
    150.0
}
fn default_ap() -> f64 {
    15.0
}
fn default_cd_thread() -> f64 {
    1.2
}
fn default_cd_body() -> f64 {
    2.2
}
fn default_cr() -> f64 {
    1.3
}

/// The `[drag]` table: the atmosphere and the drag coefficients. Defaults
/// are assumptions: moderate solar activity, a long cylinder across the
/// flow (1.2), a box-like satellite in free-molecular flow (2.2).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DragSpec {
    /// Density model; default `exponential`.
    #[serde(default)]
    pub atmosphere: AtmosphereModel,
    /// Daily F10.7 of the previous day \[sfu\], > 0; default 150 (moderate activity).
    #[serde(default = "default_f107")]
    pub f107_sfu: f64,
    /// 81-day centred mean of F10.7 \[sfu\], > 0; default 150.
    #[serde(default = "default_f107")]
    pub f107_average_sfu: f64,
    /// Daily Ap index, in [0, 400]; default 15 (moderate).
    #[serde(default = "default_ap")]
    pub ap: f64,
    /// Thread law; default `paper`.
    #[serde(default)]
    pub thread_law: ThreadDragLaw,
    /// Drag coefficient of the tether's segments, >= 0; default 1.2.
    #[serde(default = "default_cd_thread")]
    pub cd_tether: f64,
    /// Drag coefficient of the net's threads, >= 0; default 1.2.
    #[serde(default = "default_cd_thread")]
    pub cd_net: f64,
    /// Drag coefficient of the chaser's and target's boxes, >= 0; default 2.2.
    #[serde(default = "default_cd_body")]
    pub cd_bodies: f64,
}

impl Default for DragSpec {
    fn default() -> Self {
        Self {
            atmosphere: AtmosphereModel::default(),
            f107_sfu: default_f107(),
            f107_average_sfu: default_f107(),
            ap: default_ap(),
            thread_law: ThreadDragLaw::default(),
            cd_tether: default_cd_thread(),
            cd_net: default_cd_thread(),
            cd_bodies: default_cd_body(),
        }
    }
}

/// The `[srp]` table: reflectivity coefficients C_r (1 absorbs, 2 mirrors
/// back), defaults 1.3 as assumptions (a typical spacecraft surface).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SrpSpec {
    /// C_r of the tether's segments, in [0, 2]; default 1.3.
    #[serde(default = "default_cr")]
    pub cr_tether: f64,
    /// C_r of the net's threads, in [0, 2]; default 1.3.
    #[serde(default = "default_cr")]
    pub cr_net: f64,
    /// C_r of the chaser's and target's boxes, in [0, 2]; default 1.3.
    #[serde(default = "default_cr")]
    pub cr_bodies: f64,
}

impl Default for SrpSpec {
    fn default() -> Self {
        Self {
            cr_tether: default_cr(),
            cr_net: default_cr(),
            cr_bodies: default_cr(),
        }
    }
}

/// Which bodies the net and tether nodes collide with.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ContactBody {
    /// The target collides (the default).
    Target,
    /// The chaser collides.
    Chaser,
}

fn default_contact_bodies() -> Vec<ContactBody> {
    vec![ContactBody::Target]
}
fn default_v_s() -> f64 {
    1e-4
}

/// Hertz material pair for k_c (paper eq. 9-10).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HertzSpec {
    /// Node (thread) Young's modulus \[Pa\], > 0.
    pub node_youngs_modulus_pa: f64,
    /// Node Poisson ratio [-], in [0, 0.5).
    pub node_poisson: f64,
    /// Body surface Young's modulus \[Pa\], > 0.
    pub body_youngs_modulus_pa: f64,
    /// Body surface Poisson ratio [-], in [0, 0.5).
    pub body_poisson: f64,
}

/// Contact model (SPEC section 3): nodes are spheres, bodies are boxes.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactSpec {
    /// Radius of each node's contact sphere \[m\], > 0.
    pub node_radius_m: f64,
    /// Contact stiffness k_c [N/m^1.5], > 0; give this or `hertz`.
    #[serde(default)]
    pub stiffness_n_m1_5: Option<f64>,
    /// Or k_c from the Hertz materials (eq. 9-10) with `node_radius_m`.
    #[serde(default)]
    pub hertz: Option<HertzSpec>,
    /// Hysteresis alpha [s/m], >= 0 (paper range 0.08-0.32; e ~ 1 - alpha v); default 0.
    #[serde(default)]
    pub hysteresis_alpha_s_m: f64,
    /// Dynamic friction coefficient [-], >= 0, used with the `friction` effect; default 0.
    #[serde(default)]
    pub friction_mu: f64,
    /// Friction velocity threshold v_s [m/s], > 0 (paper: 1e-6..1e-4); default 1e-4.
    #[serde(default = "default_v_s")]
    pub friction_v_s_m_s: f64,
    /// Bodies that collide; default `["target"]`.
    #[serde(default = "default_contact_bodies")]
    pub bodies: Vec<ContactBody>,
    /// Node-node contact among free nodes; default false.
    #[serde(default)]
    pub self_contact: bool,
    /// Thread-against-body contact: every net thread (not the tether or the
    /// closing ring) is a capsule of its diameter against the bodies' boxes,
    /// so a thread between knots cannot pass through an edge; default false.
    #[serde(default)]
    pub threads: bool,
}

/// One box of a body's contact shape (default: one box of `size_m`).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BoxSpec {
    /// Edge lengths along the box axes \[m\], > 0.
    pub size_m: [f64; 3],
    /// Box centre from the centre of mass, body axes \[m\]; default 0.
    #[serde(default)]
    pub center_body_m: [f64; 3],
    /// Rotation body -> box, scalar last `[x, y, z, w]`; default identity.
    #[serde(default = "identity_q")]
    pub q_body_to_box: [f64; 4],
}

/// Reference orbit: Keplerian elements or an ECI state, at the scene epoch.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OrbitSpec {
    /// UTC epoch of t = 0, ISO 8601 (`2022-03-20T15:33:00Z`); needed by the
    /// `srp` effect and the `nrlmsise00` atmosphere.
    #[serde(default)]
    pub epoch: Option<String>,
    /// Keplerian elements; give these or `state_eci`.
    pub elements: Option<Elements>,
    /// An ECI position and velocity; give this or `elements`.
    pub state_eci: Option<EciState>,
    /// Re-centre the reference orbit when the system's centre of mass is
    /// farther than this from it \[m\]; default 10 km.
    #[serde(default = "default_recenter_m")]
    pub recenter_distance_m: f64,
}

fn default_recenter_m() -> f64 {
    10_000.0
}

/// Classical Keplerian elements.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Elements {
    /// Semi-major axis \[m\].
    pub a_m: f64,
    /// Eccentricity [-], 0 <= e < 1; default 0.
    #[serde(default)]
    pub e: f64,
    /// Inclination \[deg\]; default 0.
    #[serde(default)]
    pub i_deg: f64,
    /// Right ascension of the ascending node \[deg\]; default 0.
    #[serde(default)]
    pub raan_deg: f64,
    /// Argument of perigee \[deg\]; default 0.
    #[serde(default)]
    pub argp_deg: f64,
    /// True anomaly at epoch \[deg\]; default 0.
    #[serde(default)]
    pub nu_deg: f64,
}

/// ECI position and velocity.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EciState {
    /// Position \[m\].
    pub r_m: [f64; 3],
    /// Velocity [m/s].
    pub v_m_s: [f64; 3],
}

/// Axes in which an initial state is given.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Frame {
    /// Reference orbit's LVLH at t = 0; velocities as seen in the rotating frame.
    #[default]
    Lvlh,
    /// ECI-aligned axes, relative to the reference orbit.
    Eci,
}

/// Inertia: principal moments `[Ixx, Iyy, Izz]` or a full symmetric matrix.
#[derive(Debug, Clone)]
pub enum Inertia {
    /// Principal moments `[Ixx, Iyy, Izz]`.
    Diagonal([f64; 3]),
    /// A full symmetric matrix, rows of `[[Ixx, Ixy, Ixz], ...]`.
    Full([[f64; 3]; 3]),
}

impl<'de> Deserialize<'de> for Inertia {
    /// Either shape; anything else gets one message naming both (serde's
    /// untagged default only says "did not match any variant").
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        #[derive(Deserialize)]
        #[serde(untagged)]
        enum Raw {
            Diagonal([f64; 3]),
            Full([[f64; 3]; 3]),
        }
        match Raw::deserialize(d) {
            Ok(Raw::Diagonal(v)) => Ok(Inertia::Diagonal(v)),
            Ok(Raw::Full(m)) => Ok(Inertia::Full(m)),
            Err(_) => Err(serde::de::Error::custom(
                "expected principal moments [Ixx, Iyy, Izz] or a 3 x 3 matrix [[Ixx, Ixy, Ixz], [Ixy, Iyy, Iyz], [Ixz, Iyz, Izz]] of numbers, kg m^2",
            )),
        }
    }
}

/// Initial state of a rigid body relative to the reference orbit.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InitialState {
    /// Axes of `r_m`, `v_m_s` and `q_frame_to_body`; default `lvlh`.
    #[serde(default)]
    pub frame: Frame,
    /// Position of the centre of mass \[m\]; default 0.
    #[serde(default)]
    pub r_m: [f64; 3],
    /// Velocity [m/s]; default 0.
    #[serde(default)]
    pub v_m_s: [f64; 3],
    /// Attitude, frame to body, scalar last `[x, y, z, w]`; default identity.
    #[serde(default = "identity_q")]
    pub q_frame_to_body: [f64; 4],
    /// Body rates [deg/s]; default 0.
    #[serde(default)]
    pub omega_body_deg_s: [f64; 3],
}

fn identity_q() -> [f64; 4] {
    [0.0, 0.0, 0.0, 1.0]
}

impl Default for InitialState {
    fn default() -> Self {
        Self {
            frame: Frame::Lvlh,
            r_m: [0.0; 3],
            v_m_s: [0.0; 3],
            q_frame_to_body: identity_q(),
            omega_body_deg_s: [0.0; 3],
        }
    }
}

/// Chaser or target: a box-shaped rigid body.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BodySpec {
    /// Mass \[kg\], > 0.
    pub mass_kg: f64,
    /// Inertia about the centre of mass in body axes [kg m^2], positive definite.
    pub inertia_kg_m2: Inertia,
    /// Box edge lengths along body x, y, z \[m\], > 0.
    pub size_m: [f64; 3],
    #[serde(default)]
    /// Initial state relative to the reference orbit; default at its origin, at rest, aligned.
    pub initial: InitialState,
    /// Where the tether (or the fixed-point link) attaches, body axes from the centre of mass \[m\]; default 0.
    #[serde(default)]
    pub tether_point_body_m: [f64; 3],
    /// Chaser only: unit direction of the main thrust in body axes; default `[0, 0, 1]`.
    #[serde(default)]
    pub thrust_axis_body: Option<[f64; 3]>,
    /// Contact shape as a compound of boxes (`[[target.box]]`); default one box of `size_m`.
    #[serde(default, rename = "box")]
    pub boxes: Vec<BoxSpec>,
    /// Chaser only: thrusters that burn propellant; default none (constant mass).
    #[serde(default)]
    pub propulsion: Option<PropulsionSpec>,
}

/// The chaser's thrusters: main thrust and RCS burn propellant at
/// F / (Isp g0) each (RCS: the sum over its three axes); the chaser's mass
/// falls by it, its inertia with it (the propellant spread like the rest of
/// the body). `mass_kg` is the wet mass. Out of propellant, thrust and RCS
/// stop (a warning says when); the attitude-control torque (wheels) goes on.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PropulsionSpec {
    /// Specific impulse of the main thrust \[s\], > 0.
    pub main_isp_s: f64,
    /// Specific impulse of the RCS \[s\], > 0.
    pub rcs_isp_s: f64,
    /// Propellant on board at t = 0 \[kg\], > 0 and below `mass_kg`.
    pub propellant_kg: f64,
}

/// What a tether end is fixed to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TetherEnd {
    /// The chaser's tether point.
    Chaser,
    /// The target's tether point.
    Target,
    /// The net's centre knot.
    Net,
}

/// Thread material of the net (the tether's damping keys mean more: see
/// [`TetherSpec`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Material {
    /// Young's modulus \[Pa\].
    pub youngs_modulus_pa: f64,
    /// Density [kg/m^3].
    pub density_kg_m3: f64,
    /// Damping ratio xi of each segment [-].
    pub damping_ratio: Option<f64>,
    /// Or the damping coefficient of each segment [N s/m].
    pub damping_n_s_m: Option<f64>,
}

impl NetSpec {
    /// The thread material fields of this spec.
    pub fn material(&self) -> Material {
        Material {
            youngs_modulus_pa: self.youngs_modulus_pa,
            density_kg_m3: self.density_kg_m3,
            damping_ratio: self.damping_ratio,
            damping_n_s_m: self.damping_n_s_m,
        }
    }
}

/// The tether: a chain of lumped masses between two ends.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TetherSpec {
    /// Unstretched length \[m\], > 0.
    pub length_m: f64,
    /// Number of segments, 1..=100000.
    pub segments: usize,
    /// Diameter \[m\], > 0.
    pub diameter_m: f64,
    /// Young's modulus \[Pa\], > 0.
    pub youngs_modulus_pa: f64,
    /// Density [kg/m^3], > 0.
    pub density_kg_m3: f64,
    /// Damping ratio xi_1 of the tether's first axial mode \[-\], >= 0. The
    /// tether is a Kelvin-Voigt rod whose every segment has c = k tau with
    /// tau = 2 xi_1 / omega_1, omega_1 = pi sqrt(E / rho) / L (the first
    /// mode of the rod free or clamped at both ends): the physics converges
    /// as `segments` grows. Give one of the four damping keys.
    #[serde(default)]
    pub damping_ratio: Option<f64>,
    /// Or the damping coefficient of the whole tether \[N s/m\], >= 0: the
    /// same Kelvin-Voigt rod, each of n segments in series getting n times it.
    #[serde(default)]
    pub damping_n_s_m: Option<f64>,
    /// Or the paper's eq. 3 per segment: c = 2 xi sqrt(m_s k) of each
    /// segment \[-\], >= 0. Its whole-tether damping falls as 1/n: the
    /// physics changes with `segments`.
    #[serde(default)]
    pub segment_damping_ratio: Option<f64>,
    /// Or the coefficient of each segment \[N s/m\], >= 0 (also changes with `segments`).
    #[serde(default)]
    pub segment_damping_n_s_m: Option<f64>,
    /// First end (the one whose tension is `tether.tension`); default chaser.
    #[serde(default = "default_from")]
    pub from: TetherEnd,
    /// Second end; default target.
    #[serde(default = "default_to")]
    pub to: TetherEnd,
}

fn default_from() -> TetherEnd {
    TetherEnd::Chaser
}
fn default_to() -> TetherEnd {
    TetherEnd::Target
}

/// Net topology generator. Each places the net in its own axes (e1, e2,
/// axis): axis along `net.initial.shoot_axis`, e1 and e2 spanning the
/// plane normal to it, with its origin at `net.initial.center_m`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Topology {
    /// Square mesh in the plane normal to the axis, `size_m / mesh_m` cells
    /// a side (any count in 1..=1000), n = cells + 1 knots a side. Knot
    /// (row, col) is `row * n + col`, at ((col - (n - 1) / 2) mesh,
    /// (row - (n - 1) / 2) mesh) in (e1, e2). Threads: rows and columns,
    /// every one `mesh_m` long. Classes: the border lines are the
    /// perimeter (the mouth); the medians are the line index n / 2 (rounded
    /// down) in each direction, and for an odd cell count (no central knot
    /// line) also the line n / 2 - 1: the two lines astride the centre.
    /// The tether's knot ("net") is (n / 2, n / 2): the centre knot for an
    /// even cell count, else the central cell's corner toward (+e1, +e2).
    Planar,
    /// Cone, mouth first along the axis: mouth diameter `size_m`, `rings`
    /// rings of `meridians` knots and an apex; the mesh `mesh_m` is the
    /// thread length along a meridian, so the slant (mouth to apex) is
    /// rings * mesh_m and the apex lies depth = sqrt(slant^2 - R^2) behind
    /// the mouth (R = size_m / 2). Knot (ring i, meridian j) is
    /// `i * meridians + j`, at the fraction i / rings of the way from the
    /// mouth to the apex along meridian j, which meets the mouth at angle
    /// 360 deg j / meridians from e1 toward e2; the apex is knot
    /// `rings * meridians`. Threads: meridians (class median, `mesh_m` long)
    /// and rings (chords 2 r_i sin(pi / meridians); ring 0 is the mouth,
    /// class perimeter, the others class other). The tether's knot is the
    /// apex; the closing ring runs along ring 0.
    Conical,
    /// Square pyramid, mouth first along the axis: mouth side `size_m`
    /// cut into `size_m / mesh_m` cells per edge (an integer in 1..=1000),
    /// so meridians = 4 cells mouth knots; `rings` square rings and an
    /// apex, the slant of a face's mid-line rings * mesh_m (depth =
    /// sqrt(slant^2 - (size_m / 2)^2)). Numbering as the cone: knot
    /// (ring i, meridian j) is `i * meridians + j`, the apex last; meridian
    /// j starts at the mouth corner (-size_m / 2, -size_m / 2) in (e1, e2)
    /// and runs counter-clockwise (along +e1 first): the corners are
    /// j = 0, cells, 2 cells, 3 cells, the mid-edges j = cells / 2 + k cells
    /// when cells is even. Ring i is the mouth scaled by 1 - i / rings
    /// toward the apex. Classes, tether and closing ring as the cone.
    Pyramidal,
}

/// Thread diameters by role \[m\].
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ThreadClasses {
    /// Mouth border threads \[m\].
    pub perimeter_diameter_m: f64,
    /// Central row and column (medians) \[m\].
    pub median_diameter_m: f64,
    /// All other threads \[m\].
    pub other_diameter_m: f64,
}

/// Where the net starts and how it moves.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NetInitial {
    /// Axes of the vectors below; default lvlh.
    #[serde(default)]
    pub frame: Frame,
    /// Net centre \[m\].
    #[serde(default)]
    pub center_m: [f64; 3],
    /// Shooting direction, normal to the net plane (unit after normalising).
    pub shoot_axis: [f64; 3],
    /// Initial size as a fraction of the deployed size (0 < f <= 1): a folded
    /// net starts with every knot's offset from `center_m` scaled by f (in
    /// its plane, and along the axis for a 3-D net), so every thread is
    /// slack.
    #[serde(default = "one")]
    pub fold_scale: f64,
    /// Velocity of every knot [m/s]; default 0.
    #[serde(default)]
    pub velocity_m_s: [f64; 3],
}

fn one() -> f64 {
    1.0
}

/// The net.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NetSpec {
    /// The net's shape generator.
    pub topology: Topology,
    /// Width of the net \[m\], > 0: planar, the side of the square;
    /// conical, the mouth's diameter; pyramidal, the mouth's side.
    pub size_m: f64,
    /// Mesh \[m\], > 0: planar, the thread length between knots
    /// (`size_m / mesh_m` an integer in 1..=1000, the cells a side);
    /// conical, the thread length along a meridian; pyramidal, the thread
    /// length along the mouth's edges (`size_m / mesh_m` an integer in
    /// 1..=1000, the cells per edge). See [`Topology`].
    pub mesh_m: f64,
    /// Knot rings of a conical or pyramidal net, mouth included, apex not
    /// \[-\], in 1..=1000 with at most 1002001 knots in all; required there,
    /// refused for planar. rings * mesh_m is the slant from mouth to apex
    /// and must exceed the mouth's radius (half side).
    #[serde(default)]
    pub rings: Option<usize>,
    /// Knots per ring of a conical net \[-\], in 3..=4000; required there,
    /// refused otherwise (a pyramid has 4 size_m / mesh_m).
    #[serde(default)]
    pub meridians: Option<usize>,
    /// Planar only: add both diagonals of every cell (mesh_m sqrt(2) long,
    /// crossing without a knot); those on the net's two main diagonals
    /// are class median (reinforcements toward the tether's knot, paper
    /// 4.2), the others class other. Default false.
    #[serde(default)]
    pub diagonals: bool,
    /// Total net mass \[kg\]: threads from density, the rest spread over the knots. Default: threads only.
    #[serde(default)]
    pub mass_kg: Option<f64>,
    /// Young's modulus \[Pa\], > 0.
    pub youngs_modulus_pa: f64,
    /// Density [kg/m^3], > 0.
    pub density_kg_m3: f64,
    /// Damping ratio xi of each segment (c = 2 xi sqrt(m_s k)) [-], >= 0; give this or `damping_n_s_m`.
    #[serde(default)]
    pub damping_ratio: Option<f64>,
    /// Or the damping coefficient c of every segment [N s/m], >= 0.
    #[serde(default)]
    pub damping_n_s_m: Option<f64>,
    /// Thread diameters by role.
    pub threads: ThreadClasses,
    /// Where the net starts and how it moves.
    pub initial: NetInitial,
    /// Closing ring along the mouth, reeled by winches in the bullets; default none.
    #[serde(default)]
    pub closing: Option<ClosingSpec>,
}

/// The closing thread: a ring along the net's perimeter knots through every
/// bullet's knot; each bullet holds a winch that reels the span from its knot
/// to the next bullet's knot (see [`crate::model::ring`] and [`crate::winch`]).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ClosingSpec {
    /// Thread diameter \[m\], > 0.
    pub diameter_m: f64,
    /// Young's modulus \[Pa\], > 0; default the net's.
    #[serde(default)]
    pub youngs_modulus_pa: Option<f64>,
    /// Density [kg/m^3], > 0; default the net's.
    #[serde(default)]
    pub density_kg_m3: Option<f64>,
    /// Damping ratio xi [-], >= 0; default (with `damping_n_s_m` absent) the net's damping.
    #[serde(default)]
    pub damping_ratio: Option<f64>,
    /// Or the damping coefficient of every ring segment [N s/m], >= 0.
    #[serde(default)]
    pub damping_n_s_m: Option<f64>,
    /// Shortest ring segment \[m\], in (0, net.mesh_m]: a span reeled so far
    /// that its gaps' shares would be shorter merges neighbouring segments
    /// (keeping their shares); default half the mesh.
    #[serde(default)]
    pub min_segment_m: Option<f64>,
    /// The winches' actuator; default none: each reaches its command at the
    /// end of the communication step at whatever speed that takes.
    #[serde(default)]
    pub winch: Option<WinchSpec>,
}

/// A closing winch as the hardware is (`[net.closing.winch]`): the input
/// `winch[k].reeled` is its setpoint, which it follows at most at
/// `max_speed_m_s`, through a first-order lag of `time_constant_s`, and
/// stops reeling in while the thread pulls harder than `max_tension_n`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WinchSpec {
    /// Top reeling speed \[m/s\], > 0.
    pub max_speed_m_s: f64,
    /// Stall tension \[N\], > 0: above it the winch cannot reel in; default none.
    #[serde(default)]
    pub max_tension_n: Option<f64>,
    /// First-order lag of the speed toward (setpoint - reeled) / tau \[s\],
    /// >= 0; default 0 (no lag).
    #[serde(default)]
    pub time_constant_s: f64,
}

impl ClosingSpec {
    /// The ring's material: each field given here, else the net's.
    pub fn material(&self, net: &Material) -> Material {
        let own_damping = self.damping_ratio.is_some() || self.damping_n_s_m.is_some();
        Material {
            youngs_modulus_pa: self.youngs_modulus_pa.unwrap_or(net.youngs_modulus_pa),
            density_kg_m3: self.density_kg_m3.unwrap_or(net.density_kg_m3),
            damping_ratio: if own_damping {
                self.damping_ratio
            } else {
                net.damping_ratio
            },
            damping_n_s_m: if own_damping {
                self.damping_n_s_m
            } else {
                net.damping_n_s_m
            },
        }
    }
}

/// A bullet: a small rigid body holding one net knot at its centre of mass.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BulletSpec {
    /// Mass \[kg\], > 0.
    pub mass_kg: f64,
    /// Inertia in body axes [kg m^2].
    pub inertia_kg_m2: Inertia,
    /// Net knot held, in its topology's numbering (see [`Topology`]):
    /// planar, row-major `row * n + col` with n knots a side; 3-D,
    /// `ring * meridians + meridian` (the mouth is ring 0).
    pub node: usize,
    /// Shooting speed relative to the net's initial velocity [m/s], >= 0.
    pub speed_m_s: f64,
    /// Angle between the bullet velocity and the shooting axis, outward \[deg\], in [0, 90).
    pub divergence_deg: f64,
}

/// Integration scheme.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// Kick-drift-kick leapfrog, substeps from a stiffness bound.
    #[default]
    Verlet,
    /// Classical Runge-Kutta, fixed step.
    Rk4,
    /// Dormand-Prince 5(4), adaptive.
    Dopri5,
    /// Linearly implicit backward Euler.
    Implicit,
}

impl Method {
    /// Every scheme, in the order the FMU's `solver.method` numbers them.
    pub const ALL: [Method; 4] = [
        Method::Verlet,
        Method::Rk4,
        Method::Dopri5,
        Method::Implicit,
    ];

    /// The name a scene file uses.
    pub fn name(self) -> &'static str {
        match self {
            Method::Verlet => "verlet",
            Method::Rk4 => "rk4",
            Method::Dopri5 => "dopri5",
            Method::Implicit => "implicit",
        }
    }

    /// The scheme a scene file names `name`; the error lists the names.
    pub fn from_name(name: &str) -> Result<Method, String> {
        Method::ALL
            .into_iter()
            .find(|m| m.name() == name)
            .ok_or_else(|| format!("expected {}", Method::names_listed()))
    }

    /// One line for users.
    pub fn description(self) -> &'static str {
        match self {
            Method::Verlet => "kick-drift-kick leapfrog, substeps from a stiffness bound",
            Method::Rk4 => "classical Runge-Kutta, fixed step",
            Method::Dopri5 => "Dormand-Prince 5(4), adaptive",
            Method::Implicit => "linearly implicit backward Euler",
        }
    }

    /// The names of [`Method::ALL`], joined as in a sentence: `a, b, c or d`.
    pub fn names_listed() -> String {
        let names: Vec<&str> = Method::ALL.iter().map(|m| m.name()).collect();
        super::error::or_list(&names)
    }
}

/// `integrator.step_s` range \[s\], both ends included: below, a step count
/// means nothing in f64.
pub const STEP_RANGE_S: (f64, f64) = (1e-9, 1e3);
/// `integrator.rtol` range, [low, high).
pub const RTOL_RANGE: (f64, f64) = (1e-14, 1.0);
/// `integrator.atol_m` range \[m\], both ends included.
pub const ATOL_RANGE_M: (f64, f64) = (1e-15, 1e6);

/// Integrator settings.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IntegratorSpec {
    /// Scheme; default verlet.
    #[serde(default)]
    pub method: Method,
    /// Fixed step for rk4 and implicit, first step for dopri5, and an upper
    /// bound for verlet \[s\], in [1e-9, 1000]; default 1e-4 s (rk4, implicit), automatic (verlet, dopri5).
    #[serde(default)]
    pub step_s: Option<f64>,
    /// Verlet: fraction of the stability bound used as substep, in [0.001, 1]; default 0.9.
    #[serde(default = "default_safety")]
    pub safety: f64,
    /// Dopri5 relative tolerance [-], in [1e-14, 1); default 1e-6.
    #[serde(default = "default_rtol")]
    pub rtol: f64,
    /// Dopri5 absolute tolerance, metres of the relative frame (m/s for velocities), in [1e-15, 1e6]; default 1e-6.
    #[serde(default = "default_atol")]
    pub atol_m: f64,
    /// Dopri5: use the fixed `step_s` without error control (for convergence studies); default false.
    #[serde(default)]
    pub fixed_step: bool,
    /// Verlet: interval of the slow forces (gravity, J2, gravity gradient,
    /// drag, solar pressure) \[s\], in
    /// [0, 1]: they are evaluated and kicked once per interval around the
    /// substeps (impulse multiple time stepping); 0 evaluates them at every
    /// substep; default 0.01 s.
    #[serde(default = "default_slow_step")]
    pub slow_step_s: f64,
}

fn default_safety() -> f64 {
    0.9
}
fn default_rtol() -> f64 {
    1e-6
}
fn default_atol() -> f64 {
    1e-6
}
fn default_slow_step() -> f64 {
    0.01
}

impl Default for IntegratorSpec {
    fn default() -> Self {
        Self {
            method: Method::Verlet,
            step_s: None,
            safety: default_safety(),
            rtol: default_rtol(),
            atol_m: default_atol(),
            fixed_step: false,
            slow_step_s: default_slow_step(),
        }
    }
}
