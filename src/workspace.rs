//! Scratch of the right-hand side: per-point and per-body buffers
//! overwritten by every evaluation, and what is kept between evaluations
//! for speed alone (the reference-orbit cache, the broad-phase tree and
//! candidate caches, the drift bound, the step bound's sums). Nothing here
//! is state: a fresh workspace gives the same trajectory.

use crate::contact::scratch::Scratch;
use crate::environment::atmosphere::AnchorCache;
use crate::environment::sun::SunCache;
use crate::math::{Mat3, Vec3};
use crate::model::Model;
use crate::orbit::ReferenceCache;
use crate::orbit::geodetic::AltitudeCache;
use crate::profile::StageProfile;

/// The buffers of one simulation's evaluations.
#[derive(Debug, Clone, Default)]
pub struct Workspace {
    /// Point positions, offsets from the reference, ECI axes \[m\].
    pub r: Vec<Vec3>,
    /// Point velocities \[m/s\].
    pub v: Vec<Vec3>,
    /// Force on each point \[N\].
    pub f: Vec<Vec3>,
    /// Tension of each segment \[N\].
    pub tension: Vec<f64>,
    /// Force on each body, ECI axes \[N\].
    pub body_f: Vec<Vec3>,
    /// Torque on each body, body axes \[N m\].
    pub body_tau: Vec<Vec3>,
    /// Rotation ECI -> body of each body.
    pub body_c: Vec<Mat3>,
    /// Mass of each body at this evaluation \[kg\] and the factor on its
    /// inertia ([`crate::model::Model::body_mass`], once per evaluation).
    pub body_kg: Vec<(f64, f64)>,
    /// Reference orbit position at the evaluation time \[m\].
    pub ref_r: Vec3,
    /// Reference orbit velocity at the evaluation time \[m/s\].
    pub ref_v: Vec3,
    /// The reference orbit's constants and last state.
    pub ref_cache: ReferenceCache,
    /// Power dissipated by threads and contacts \[W\].
    pub p_dissipated: f64,
    /// Power of the host inputs \[W\].
    pub p_external: f64,
    /// Power of drag and solar pressure \[W\].
    pub p_environment: f64,
    /// Propellant the chaser burns \[kg/s\] (propulsion only).
    pub propellant_rate_kg_s: f64,
    /// Per point: its factor of the thread drag law,
    /// [`crate::forces::drag::point_factor`] \[kg/m^2 s or kg/m^3\] (drag only).
    pub drag_factor: Vec<f64>,
    /// Per point: velocity relative to the atmosphere \[m/s\] (drag only).
    pub v_flow: Vec<Vec3>,
    /// NRLMSISE-00 anchors around the last evaluation.
    pub anchors: AnchorCache,
    /// The altitude expansion about the reference (drag only).
    pub altitude: AltitudeCache,
    /// The Sun's ephemeris around the last evaluation (srp only).
    pub sun: SunCache,
    /// Verlet applies the slow forces ([`crate::model::Stage::is_slow`]) as kicks: `rhs` leaves
    /// them out ([`crate::integrators::System::split_slow`]).
    pub split_slow: bool,
    /// What the chaser met in the last evaluation.
    pub met: Met,
    /// Where the chaser's and target's boxes overlap (body_contact only).
    pub touches: Vec<crate::contact::box_box::Touch>,
    /// Magnitude of the contact force on the target from the chaser \[N\].
    pub body_contact_n: f64,
    /// Contact records, net-on-target sums and the broad phase's memory.
    pub contact: Scratch,
    /// Upper bound on how far any point moved \[m\] since the contact stage
    /// last read it: the largest point displacement of each kinematics
    /// call, summed (only with contact). It feeds the lazy broad phase
    /// ([`crate::contact::broad::SphereTree::inflate`]); exact per call, so
    /// valid for every integrator's stage pattern.
    pub drift_m: f64,
    /// Length of the macro step being integrated \[s\], set by the host before
    /// the integrator's stability bound (0: unknown, every contact pair counts).
    pub horizon_s: f64,
    /// Stage timing, `None` unless a benchmark asked for it.
    pub profile: Option<StageProfile>,
    /// Per-point sums of the stability bound, kept so the closing ramp
    /// (a bound every 1e-4 s) does not allocate them each time.
    pub bound: BoundScratch,
}

/// The environment at the chaser in the last evaluation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Met {
    /// Atmospheric density at its centre of mass \[kg/m^3\] (0 without drag).
    pub density_kg_m3: f64,
    /// Fraction of the Sun's disc in view (1 without srp).
    pub sunlit: f64,
}

impl Default for Met {
    fn default() -> Self {
        Self {
            density_kg_m3: 0.0,
            sunlit: 1.0,
        }
    }
}

/// Scratch of the verlet stability bound, one entry per point.
#[derive(Debug, Clone, Default)]
pub struct BoundScratch {
    /// Sum of segment stiffness \[N/m\].
    pub ksum: Vec<f64>,
    /// Sum of segment damping \[N s/m\].
    pub csum: Vec<f64>,
    /// Effective mass \[kg\] (attachments: the body's along the segment).
    pub meff: Vec<f64>,
    /// Sum of segment tensions \[N\].
    pub tsum: Vec<f64>,
    /// Contact depth \[m\] of the contact estimate.
    pub depth: Vec<f64>,
    /// Candidates of the contact estimate.
    pub cand: Vec<u32>,
}

impl BoundScratch {
    /// Zero sums (infinite effective masses) for `np` points.
    pub fn reset(&mut self, np: usize) {
        for (v, x) in [
            (&mut self.ksum, 0.0),
            (&mut self.csum, 0.0),
            (&mut self.meff, f64::INFINITY),
            (&mut self.tsum, 0.0),
            (&mut self.depth, 0.0),
        ] {
            v.clear();
            v.resize(np, x);
        }
    }
}

impl Workspace {
    /// Buffers sized for `m`.
    pub fn for_model(m: &Model) -> Self {
        let np = m.n_points();
        let nb = m.bodies.len();
        Self {
            r: vec![Vec3::zeros(); np],
            v: vec![Vec3::zeros(); np],
            f: vec![Vec3::zeros(); np],
            tension: vec![0.0; m.rigging.segments.len()],
            body_f: vec![Vec3::zeros(); nb],
            body_tau: vec![Vec3::zeros(); nb],
            body_c: vec![Mat3::identity(); nb],
            body_kg: vec![(0.0, 1.0); nb],
            drag_factor: vec![0.0; if m.drag.is_some() { np } else { 0 }],
            v_flow: vec![Vec3::zeros(); if m.drag.is_some() { np } else { 0 }],
            ..Default::default()
        }
    }
}
