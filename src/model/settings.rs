//! The scene's switches and settings after validation: effects, the force
//! stages they put in the pipeline, contact, the reference orbit, the
//! integrator.

use crate::contact::compound::Compound;
use crate::environment::atmosphere::Msis;
use crate::math::Vec3;
use crate::orbit::time::Epoch;
use crate::scene::{IntegratorSpec, Method, ThreadDragLaw};

/// Effects switched on by the scene (SPEC section 4).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Effects {
    /// Point-mass Earth gravity.
    pub gravity: bool,
    /// The J2 zonal term.
    pub j2: bool,
    /// Gravity-gradient torque on rigid bodies.
    pub gravity_gradient: bool,
    /// Node-body contact.
    pub contact: bool,
    /// Coulomb friction on contacts.
    pub friction: bool,
    /// Aerodynamic drag.
    pub drag: bool,
    /// Solar radiation pressure.
    pub srp: bool,
    /// Chaser-target box contact.
    pub body_contact: bool,
}

/// One stage of the right-hand side beyond tension; only the stages a scene
/// asked for are in `Model::stages`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stage {
    /// Point-mass gravity difference to the reference orbit (Battin).
    Gravity,
    /// J2 acceleration at every node and body.
    J2,
    /// Gravity-gradient torque on every rigid body.
    GravityGradient,
    /// Thrust, RCS and control torque on the chaser.
    ChaserInputs,
    /// Node-body (and node-node) contact with friction, [`crate::contact::stage`].
    Contact,
    /// Aerodynamic drag on threads and bodies.
    Drag,
    /// Solar radiation pressure on threads and bodies.
    Srp,
    /// Chaser against target, [`crate::contact::body_pair`].
    BodyContact,
}

impl Stage {
    /// Smooth forces on the orbit's time scale that verlet may kick on a
    /// longer interval than its substep
    /// ([`crate::integrators::System::slow_rhs`]): the environment (drag,
    /// solar pressure) and the gravity field's differences across the scene
    /// (point mass, J2, gradient), which change over minutes while the
    /// substep is set by the threads' axial modes (tens of microseconds).
    pub fn is_slow(&self) -> bool {
        self.split_min() != usize::MAX
    }

    /// Fewest substeps per slow interval for which kicking this stage pays
    /// ([`crate::integrators::System::slow_split_min`]; `usize::MAX`: a
    /// fast stage). Drag and solar pressure cost several evaluations'
    /// worth of a small scene, so any interval of two substeps pays; the
    /// gravity field is a few multiplications per point, so it pays only
    /// where the substeps are many (a stiff net: 100-400 per 10 ms; the
    /// 5-segment deorbit tether's 10 were 20% slower split).
    pub fn split_min(&self) -> usize {
        match self {
            Stage::Drag | Stage::Srp => 2,
            Stage::Gravity | Stage::J2 | Stage::GravityGradient => 32,
            _ => usize::MAX,
        }
    }
}

/// The density model of a drag scene.
#[derive(Debug, Clone)]
pub enum Atmosphere {
    /// Vallado's exponential table.
    Exponential,
    /// NRLMSISE-00 with its drivers.
    Nrlmsise(Box<Msis>),
}

/// The `drag` effect after validation.
#[derive(Debug, Clone)]
pub struct DragModel {
    /// The density model.
    pub atmosphere: Atmosphere,
    /// How a half segment meets the flow.
    pub thread_law: ThreadDragLaw,
    /// c_d D of each segment \[m\] (the tether's or the net's c_d).
    pub segment_cd_d_m: Vec<f64>,
    /// c_d of the bodies' boxes.
    pub cd_bodies: f64,
}

/// The `srp` effect after validation.
#[derive(Debug, Clone)]
pub struct SrpModel {
    /// UTC at t = 0 (the Sun's place).
    pub epoch: Epoch,
    /// C_r D of each segment \[m\].
    pub segment_cr_d_m: Vec<f64>,
    /// C_r of the bodies' boxes.
    pub cr_bodies: f64,
}

/// The chaser and the target with their contact shapes (scenes with both).
#[derive(Debug, Clone)]
pub struct BodyPair {
    /// The two bodies (chaser, target).
    pub bodies: [usize; 2],
    /// Their shapes (compounds of boxes).
    pub shapes: [crate::contact::compound::Compound; 2],
}

/// The `body_contact` effect after validation: the Hunt-Crossley law of
/// each manifold point between the [`BodyPair`]'s boxes.
#[derive(Debug, Clone)]
pub struct BodyContactModel {
    /// Stiffness of each point \[N/m^1.5\].
    pub k_c: f64,
    /// Hysteresis factor lambda = 1.5 alpha k_c \[N s/m^2.5\].
    pub lambda: f64,
}

/// Contact settings after validation (scene `[contact]`, SPEC section 3).
#[derive(Debug, Clone)]
pub struct ContactModel {
    /// Radius of every node's contact sphere \[m\].
    pub node_radius_m: f64,
    /// Hertz stiffness k_c \[N/m^1.5\] (given, or from eq. 9-10).
    pub k_c: f64,
    /// Hysteresis factor lambda = 1.5 alpha k_c \[N s/m^2.5\].
    pub lambda: f64,
    /// alpha \[s/m\] (restitution e ~ 1 - alpha v).
    pub alpha_s_m: f64,
    /// Dynamic friction coefficient (0 when the friction effect is off).
    pub mu: f64,
    /// Friction velocity threshold v_s \[m/s\].
    pub v_s_m_s: f64,
    /// Node-node contact among free nodes.
    pub self_contact: bool,
    /// Bodies that collide with the points, each with its shape.
    pub shapes: Vec<(usize, Compound)>,
    /// Points that collide with the shapes: free nodes, then bullet attachments.
    pub points: Vec<u32>,
    /// Net threads that collide with the shapes as capsules (`contact.threads`; empty when off).
    pub threads: Vec<ThreadCapsule>,
    /// Every thread end is one of `points`, so the points' tree bounds every
    /// thread (set with the threads; false without).
    pub threads_end_at_points: bool,
    /// Radius of the thickest thread capsule \[m\] (0 without threads).
    pub thickest_thread_m: f64,
    /// Per point index p, where its threads start in `point_threads`
    /// (CSR, see [`ContactModel::threads_at`]; empty without threads).
    pub point_thread_start: Vec<u32>,
    /// Indices into `threads`, ascending per point.
    pub point_threads: Vec<u32>,
}

impl ContactModel {
    /// Set what follows from `threads` and `points`: whether every thread
    /// end is a point, the thickest radius and the threads per point.
    pub fn index_threads(&mut self) {
        let is_point = |p: u32| self.points.binary_search(&p).is_ok();
        let ends = |th: &ThreadCapsule| is_point(th.i) && is_point(th.j);
        self.threads_end_at_points = self.threads.iter().all(ends);
        self.thickest_thread_m = self
            .threads
            .iter()
            .map(|th| th.radius_m)
            .fold(0.0, f64::max);
        // CSR: counts per point index up to the largest end, then the fill
        let n = self
            .threads
            .iter()
            .map(|th| th.i.max(th.j) as usize + 1)
            .max();
        let mut start = vec![0u32; n.map_or(0, |n| n + 1)];
        for th in &self.threads {
            start[th.i as usize + 1] += 1;
            start[th.j as usize + 1] += 1;
        }
        for p in 1..start.len() {
            start[p] += start[p - 1];
        }
        let mut fill = start.clone();
        let mut list = vec![0u32; 2 * self.threads.len()];
        for (th, k) in self.threads.iter().zip(0u32..) {
            for p in [th.i as usize, th.j as usize] {
                list[fill[p] as usize] = k;
                fill[p] += 1;
            }
        }
        (self.point_thread_start, self.point_threads) = (start, list);
    }

    /// The threads with an end at point `p`, ascending (none past the last end).
    pub fn threads_at(&self, p: u32) -> &[u32] {
        match self.point_thread_start.get(p as usize..p as usize + 2) {
            Some(s) => &self.point_threads[s[0] as usize..s[1] as usize],
            None => &[],
        }
    }
}

/// A net thread as a capsule, for thread-against-body contact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ThreadCapsule {
    /// First end point index.
    pub i: u32,
    /// Second end point index.
    pub j: u32,
    /// Capsule radius: half the thread's diameter \[m\].
    pub radius_m: f64,
}

/// Reference orbit at t = 0 (ECI) and its constants.
#[derive(Debug, Clone, Copy)]
pub struct OrbitModel {
    /// Position \[m\].
    pub r0_eci_m: Vec3,
    /// Velocity \[m/s\].
    pub v0_eci_m_s: Vec3,
    /// Gravitational parameter \[m^3/s^2\].
    pub mu_m3_s2: f64,
    /// Re-centre threshold \[m\].
    pub recenter_distance_m: f64,
}

/// Integrator settings after validation (scene `[integrator]`).
#[derive(Debug, Clone, Copy)]
pub struct IntegratorSettings {
    /// The scheme.
    pub method: Method,
    /// Fixed step, first step or step bound \[s\]; `None`: the scheme's default.
    pub step_s: Option<f64>,
    /// Verlet: fraction of the stability bound used.
    pub safety: f64,
    /// Dopri5 relative tolerance.
    pub rtol: f64,
    /// Dopri5 absolute tolerance \[m\] (m/s for velocities).
    pub atol_m: f64,
    /// Dopri5 without error control, at `step_s`.
    pub fixed_step: bool,
    /// Verlet: interval of the slow forces \[s\] (0: every substep).
    pub slow_step_s: f64,
}

impl From<&IntegratorSpec> for IntegratorSettings {
    fn from(s: &IntegratorSpec) -> Self {
        Self {
            method: s.method,
            step_s: s.step_s,
            safety: s.safety,
            rtol: s.rtol,
            atol_m: s.atol_m,
            fixed_step: s.fixed_step,
            slow_step_s: s.slow_step_s,
        }
    }
}

/// The chaser's thrusters after validation.
#[derive(Debug, Clone, Copy)]
pub struct Propulsion {
    /// Body index of the chaser.
    pub body: usize,
    /// Its mass at t = 0, lumped thread included \[kg\].
    pub wet_mass_kg: f64,
    /// Propellant on board at t = 0 \[kg\].
    pub propellant_kg: f64,
    /// Main-thrust exhaust velocity Isp g0 \[m/s\].
    pub main_exhaust_m_s: f64,
    /// RCS exhaust velocity Isp g0 \[m/s\].
    pub rcs_exhaust_m_s: f64,
}
