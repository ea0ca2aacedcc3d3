//! Linearly implicit backward Euler (Baraff & Witkin, "Large steps in cloth
//! simulation", SIGGRAPH 1998, eq. 6-7) for stiff scenes; order 1.
//!
//! Translational particles (nodes and body centres of mass) with forces
//! f(x, v), stiffness K = df/dx and damping D = df/dv of the threads and of
//! the point-body contacts (normal law and friction, on the particle's
//! diagonal: [`crate::step::jacobian`]), so neither a stiff thread nor a tiny
//! friction threshold v_s bounds the step. One
//! step of h from (x0, v0), with f0 the full force at the start:
//!   (M - h D - h^2 K) dv = h (f0 + h K v0),  v1 = v0 + dv,  x1 = x0 + h v1.
//! M - h D - h^2 K is SPD (every segment block of -K and -D is PSD), solved
//! by envelope Cholesky in RCM order ([`super::sparse`]); the ordering is
//! computed once per topology and cached.
//! Rotation and the energy ledger advance explicitly: semi-implicit Euler,
//! omega1 = omega0 + h omega_dot(t0), the quaternion turned exactly by
//! omega1 over h ([`crate::math::quat_advance`]); ledger += h rate(x1, v1)
//! (dissipation at the end-of-step velocities, where backward Euler takes
//! the damping force; rates at the start over-count a thread snapping taut
//! within a large step). One force evaluation per step plus one per call.
//! The step is the largest <= `step_s` that divides the span.

use super::common::{IntegrationError, Integrator, System, substeps};
use super::jacobian::Jacobian;
use super::sparse::BlockEnvelope;
use crate::math::{Vec3, quat_advance, quat_from_xyzw, quat_to_xyzw};
use crate::model::Layout;
use crate::state::{SolverState, Work};
use std::sync::Mutex;

/// The linearly implicit scheme, with its matrix pattern cached.
pub struct Implicit {
    /// Largest step \[s\].
    pub step_s: f64,
    /// Matrix pattern and RCM ordering of the last topology seen.
    pattern: Mutex<Option<Pattern>>,
}

impl Implicit {
    /// The scheme at steps of at most `step_s` \[s\].
    pub fn new(step_s: f64) -> Self {
        Self {
            step_s,
            pattern: Mutex::new(None),
        }
    }
}

/// The factor storage for one topology.
struct Pattern {
    n_particles: usize,
    pairs: Vec<(u32, u32)>,
    matrix: BlockEnvelope,
}

impl Pattern {
    fn for_jacobian(jac: &Jacobian) -> Self {
        let edges: Vec<(usize, usize)> = jac
            .pairs
            .iter()
            .map(|&(a, b)| (a as usize, b as usize))
            .collect();
        Self {
            n_particles: jac.mass_kg.len(),
            pairs: jac.pairs.clone(),
            matrix: BlockEnvelope::new(jac.mass_kg.len(), &edges),
        }
    }
    fn fits(&self, jac: &Jacobian) -> bool {
        self.n_particles == jac.mass_kg.len() && self.pairs == jac.pairs
    }
}

impl Integrator for Implicit {
    fn advance(
        &self,
        sys: &mut dyn System,
        t: &mut f64,
        y: &mut [f64],
        t_end: f64,
        _solver: &mut SolverState,
        work: &mut Work,
    ) -> Result<(), IntegrationError> {
        let lay = sys.layout();
        let t0 = *t;
        let steps = substeps(t_end - t0, self.step_s);
        let h = (t_end - t0) / steps as f64;
        let mut dy = vec![0.0; y.len()];
        let mut jac = Jacobian::default();
        let mut dv = vec![0.0; 3 * lay.n_particles()];
        let mut guard = self.pattern.lock().unwrap_or_else(|e| e.into_inner());
        sys.rhs(t0, y, &mut dy);
        work.rhs_evals += 1;
        for s in 0..steps {
            let ts = t0 + s as f64 * h;
            if !sys.jacobian(ts, y, &mut jac) {
                return Err(IntegrationError {
                    t_s: ts,
                    message: "implicit: this system offers no Jacobian".into(),
                });
            }
            if !guard.as_ref().is_some_and(|p| p.fits(&jac)) {
                *guard = Some(Pattern::for_jacobian(&jac));
            }
            let a = &mut guard.as_mut().expect("pattern just set").matrix;
            assemble(a, &mut dv, &jac, &lay, y, &dy, h);
            a.factor().map_err(|row| IntegrationError {
                t_s: ts,
                message: format!("implicit: system matrix not positive definite at row {row} (non-finite state or zero mass?)"),
            })?;
            work.factorizations += 1;
            a.solve(&mut dv);
            advance_explicit_parts(&lay, y, &dy, &dv, h);
            for i in lay.drifted() {
                y[i] += h * dy[i];
            }
            // ledger with the rates at the end of the step, where backward
            // Euler evaluates the damping; they are also the next step's f0
            let t1 = if s + 1 == steps {
                t_end
            } else {
                t0 + (s + 1) as f64 * h
            };
            sys.rhs(t1, y, &mut dy);
            work.rhs_evals += 1;
            for i in lay.ledger() {
                y[i] += h * dy[i];
            }
            work.steps += 1;
            *t = t1;
        }
        *t = t_end;
        Ok(())
    }
}

/// A = M - h D - h^2 K into `a`, b = h (f0 + h K v0) into `b`.
fn assemble(
    a: &mut BlockEnvelope,
    b: &mut [f64],
    jac: &Jacobian,
    lay: &Layout,
    y: &[f64],
    dy: &[f64],
    h: f64,
) {
    let vel = lay.vel();
    a.clear();
    let v0 = |p: usize| {
        Vec3::new(
            y[vel.start + 3 * p],
            y[vel.start + 3 * p + 1],
            y[vel.start + 3 * p + 2],
        )
    };
    for p in 0..lay.n_particles() {
        let m = jac.mass_kg[p];
        a.add_diagonal(p, m);
        for k in 0..3 {
            b[3 * p + k] = h * m * dy[vel.start + 3 * p + k];
        }
    }
    for (e, &(pa, pb)) in jac.pairs.iter().enumerate() {
        let (pa, pb) = (pa as usize, pb as usize);
        if pa == pb {
            continue;
        }
        let blk = h * h * jac.stiffness[e] + h * jac.damping[e];
        a.add_diagonal_block(pa, &blk);
        a.add_diagonal_block(pb, &blk);
        a.add_off_diagonal_block(pa, pb, &(-blk));
        // (K v0)_a = S (v_b - v_a), (K v0)_b = -that
        let kv = jac.stiffness[e] * (v0(pb) - v0(pa)) * (h * h);
        for k in 0..3 {
            b[3 * pa + k] += kv[k];
            b[3 * pb + k] -= kv[k];
        }
    }
    // contacts: -K v0 is -S v_rel on the particle alone
    for c in &jac.contacts {
        let p = c.particle as usize;
        a.add_diagonal_block(p, &(h * h * c.stiffness + h * c.damping));
        let kv = c.stiffness * c.v_rel_m_s * (h * h);
        for k in 0..3 {
            b[3 * p + k] -= kv[k];
        }
    }
}

/// Translation from the solved `dv` (v1 = v0 + dv, x1 = x0 + h v1), then
/// rotation by semi-implicit Euler (rates from `dy` at the step's start,
/// the quaternion turned exactly by the new rates).
fn advance_explicit_parts(lay: &Layout, y: &mut [f64], dy: &[f64], dv: &[f64], h: f64) {
    let vel = lay.vel();
    for i in 0..3 * lay.n_particles() {
        y[vel.start + i] += dv[i];
        y[i] += h * y[vel.start + i];
    }
    for i in lay.omega() {
        y[i] += h * dy[i];
    }
    for b in 0..lay.n_bodies {
        let o = lay.body_q(b);
        let w = lay.body_w(b);
        let q = quat_from_xyzw([y[o], y[o + 1], y[o + 2], y[o + 3]]);
        let q = quat_advance(&q, Vec3::new(y[w], y[w + 1], y[w + 2]), h);
        y[o..o + 4].copy_from_slice(&quat_to_xyzw(&q));
    }
}
