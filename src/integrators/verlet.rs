//! Kick-drift-kick leapfrog (velocity Verlet), the default.
//!
//! Substep: h = safety x the stability bound of [`System::stable_step`]
//! (recomputed at every macro step), shrunk so substeps end on `t_end`.
//! Positions drift with the half-step velocity; quaternions turn exactly by
//! the half-step body rates. One force evaluation per substep: the closing
//! kick evaluates velocity-dependent forces (thread damping) at the
//! half-step velocity. That keeps the scheme second order for the elastic
//! and gravity forces and first order in the damping term (error ~ h^2 c/m
//! per step); extrapolating the velocity instead was tried and loses
//! stability near the bound. Body rates close their kick implicitly in the
//! gyroscopic term w x I w ([`System::kick_rates`]), which also refreshes the
//! rate derivative for the next opening kick: with the explicit kick
//! rotation was first order (tests/rigid_body.rs). Contact friction and
//! the contact's normal damping are kicked locally implicitly after each
//! velocity kick ([`System::kick_implicit`]), so neither a tiny friction
//! threshold v_s nor a lossy contact bounds the step. Slow forces (the gravity field, drag, solar pressure)
//! may instead be kicked once per interval of several substeps
//! ([`SlowKicks`]): one slow evaluation per interval, not counted in
//! `rhs_evals`.

use super::common::{IntegrationError, Integrator, System, substeps};
use crate::math::{Vec3, quat_advance, quat_from_xyzw, quat_to_xyzw};
use crate::model::Layout;
use crate::state::{SolverState, Work};

/// Kick-drift-kick leapfrog with substeps from the stability bound.
pub struct Verlet {
    /// Fraction of the stability bound used (0, 1].
    pub safety: f64,
    /// Optional upper bound on the substep \[s\].
    pub max_step_s: Option<f64>,
    /// Interval of the slow forces \[s\], see [`System::slow_rhs`]; 0: every substep.
    pub slow_step_s: f64,
}

/// Most substeps one macro step may take: beyond, the scene is too stiff
/// for an explicit scheme (a 2e9-substep step is hours of wall time) and
/// the error says to use the implicit one.
const MAX_SUBSTEPS: usize = 2_000_000_000;

impl Integrator for Verlet {
    fn advance(
        &self,
        sys: &mut dyn System,
        t: &mut f64,
        y: &mut [f64],
        t_end: f64,
        _solver: &mut SolverState,
        work: &mut Work,
    ) -> Result<(), IntegrationError> {
        let t0 = *t;
        let (steps, per_slow) = self.split(sys, t0, y, t_end)?;
        let h = (t_end - t0) / steps as f64;
        let lay = sys.layout();
        let mut slow = SlowKicks::new(per_slow, h, y.len());
        slow.kick(sys, t0, y, 0.5);
        let (vel, omega, ledger) = (lay.vel(), lay.omega(), lay.ledger());
        let mut dy = vec![0.0; y.len()];
        sys.rhs_for_kick(t0, y, &mut dy);
        work.rhs_evals += 1;
        // positions and ledger kicks of consecutive substeps are fused (one
        // full kick between drifts); the body rates keep two half kicks
        // because the closing one is implicit in w x I w
        let vel_ledger = |y: &mut [f64], dy: &[f64], c: f64| {
            for r in [vel.clone(), ledger.clone()] {
                for (yi, di) in y[r.clone()].iter_mut().zip(&dy[r]) {
                    *yi += c * di;
                }
            }
        };
        let open_rates = |y: &mut [f64], dy: &[f64]| {
            for (yi, di) in y[omega.clone()].iter_mut().zip(&dy[omega.clone()]) {
                *yi += 0.5 * h * di;
            }
        };
        vel_ledger(y, &dy, 0.5 * h);
        sys.kick_implicit(y, 0.5 * h);
        open_rates(y, &dy);
        for s in 0..steps {
            drift(&lay, y, h);
            for i in lay.drifted() {
                y[i] += h * dy[i];
            }
            let last = s + 1 == steps;
            let ts = if last { t_end } else { t0 + (s + 1) as f64 * h };
            sys.rhs_for_kick(ts, y, &mut dy);
            // where slow intervals meet, the fused kick comes apart so the
            // slow forces see the velocities at ts
            let c = if last || slow.due(s) { 0.5 * h } else { h };
            vel_ledger(y, &dy, c);
            sys.kick_implicit(y, c);
            sys.kick_rates(y, &mut dy, 0.5 * h);
            if slow.due(s) {
                slow.kick(sys, ts, y, if last { 0.5 } else { 1.0 });
                if !last {
                    vel_ledger(y, &dy, 0.5 * h);
                    sys.kick_implicit(y, 0.5 * h);
                }
            }
            if !last {
                open_rates(y, &dy);
            }
        }
        if per_slow > 0 {
            sys.split_slow(false);
        }
        work.rhs_evals += steps as u64;
        work.steps += steps as u64;
        *t = t_end;
        Ok(())
    }
}

impl Verlet {
    /// The substeps from `t0` to `t_end`, and how many of them make one
    /// interval of the slow forces (0: no split, the slow forces are in
    /// every `rhs`). A split takes whole intervals of at most
    /// `slow_step_s`, each of whole substeps within the bound
    /// ([`intervals`]); it is only worth it when an interval holds at least
    /// [`System::slow_split_min`] substeps.
    fn split(
        &self,
        sys: &mut dyn System,
        t0: f64,
        y: &[f64],
        t_end: f64,
    ) -> Result<(usize, usize), IntegrationError> {
        let steps = self.substeps(sys, t0, y, t_end)?;
        if self.slow_step_s <= 0.0 {
            return Ok((steps, 0));
        }
        let (per, intervals) = intervals(steps, substeps(t_end - t0, self.slow_step_s));
        if per < sys.slow_split_min().max(2) || !sys.split_slow(true) {
            return Ok((steps, 0));
        }
        Ok((per * intervals, per))
    }

    /// Equal substeps from `t0` to `t_end` within safety x the bound.
    fn substeps(
        &self,
        sys: &mut dyn System,
        t0: f64,
        y: &[f64],
        t_end: f64,
    ) -> Result<usize, IntegrationError> {
        let bound = sys.stable_step(t0, y) * self.safety;
        let h_max = self.max_step_s.map_or(bound, |m| m.min(bound));
        if h_max.is_nan() || h_max <= 0.0 {
            return Err(IntegrationError {
                t_s: t0,
                message: format!("verlet: stability bound is {h_max} s (non-finite state?)"),
            });
        }
        let steps = substeps(t_end - t0, h_max);
        if steps > MAX_SUBSTEPS {
            return Err(IntegrationError {
                t_s: t0,
                message: format!(
                    "verlet: {steps} substeps of {h_max:e} s needed for this step; the scene is too stiff for verlet (try implicit)"
                ),
            });
        }
        Ok(steps)
    }
}

/// Substeps per interval and intervals for `steps` substeps in at least
/// `fewest` intervals: whole intervals take `per x intervals >= steps`
/// substeps, so the count is chosen to waste the fewest evaluations, the
/// extra substeps plus one slow evaluation per interval (103 substeps in
/// at least 10 intervals: 10 of 11 cost 7 extra substeps and 10 slow
/// evaluations, 13 of 8 cost 1 and 13).
/// The cost is at least the interval count, so no count past the best
/// cost can win.
fn intervals(steps: usize, fewest: usize) -> (usize, usize) {
    let cost = |m: usize| steps.div_ceil(m) * m - steps + m;
    let mut best = fewest.max(1);
    let mut m = best + 1;
    while m < cost(best) && m <= steps {
        if cost(m) < cost(best) {
            best = m;
        }
        m += 1;
    }
    (steps.div_ceil(best), best)
}

/// The slow forces as kicks (impulse multiple time stepping, "r-RESPA":
/// Tuckerman, Berne & Martyna 1992): half an interval's impulse opens and
/// closes the interval, a whole one joins two, each evaluated once at the
/// substep where intervals meet, between the closing and the opening half
/// kicks of the fast forces. Their work enters the ledger the same way.
struct SlowKicks {
    /// Substeps per interval (0: no split).
    per: usize,
    /// The interval \[s\].
    span_s: f64,
    /// Their derivatives at the last evaluation.
    dy: Vec<f64>,
}

impl SlowKicks {
    fn new(per: usize, h: f64, n: usize) -> Self {
        Self {
            per,
            span_s: per as f64 * h,
            dy: if per > 0 { vec![0.0; n] } else { Vec::new() },
        }
    }

    /// Whether substep `s` (0-based) closes an interval.
    fn due(&self, s: usize) -> bool {
        self.per > 0 && (s + 1).is_multiple_of(self.per)
    }

    /// Evaluate at `(t, y)` and kick by `share` of an interval.
    fn kick(&mut self, sys: &mut dyn System, t: f64, y: &mut [f64], share: f64) {
        if self.per == 0 {
            return;
        }
        sys.slow_rhs(t, y, &mut self.dy);
        let lay = sys.layout();
        let c = share * self.span_s;
        for r in [lay.vel(), lay.omega(), lay.ledger()] {
            for (yi, di) in y[r.clone()].iter_mut().zip(&self.dy[r]) {
                *yi += c * di;
            }
        }
    }
}

/// Positions drift by h v (v at the half step); each body turns exactly by
/// its half-step rates.
fn drift(lay: &Layout, y: &mut [f64], h: f64) {
    let (pos, vel, quat, omega) = (lay.pos(), lay.vel(), lay.quat(), lay.omega());
    let (x, rest) = y.split_at_mut(vel.start);
    for (xi, vi) in x[pos.clone()].iter_mut().zip(&rest[..pos.len()]) {
        *xi += h * vi;
    }
    for b in 0..lay.n_bodies {
        let o = quat.start + 4 * b;
        let w = omega.start + 3 * b;
        let w = Vec3::new(y[w], y[w + 1], y[w + 2]);
        if w == Vec3::zeros() {
            continue;
        }
        let q = quat_from_xyzw([y[o], y[o + 1], y[o + 2], y[o + 3]]);
        let q = quat_advance(&q, w, h);
        y[o..o + 4].copy_from_slice(&quat_to_xyzw(&q));
    }
}

#[cfg(test)]
mod tests {
    use super::intervals;

    #[test]
    fn intervals_waste_the_fewest_evaluations() {
        assert_eq!(intervals(100, 10), (10, 10));
        assert_eq!(intervals(103, 10), (8, 13));
        assert_eq!(intervals(5, 10), (1, 10));
        for steps in 1..300 {
            for fewest in 1..40 {
                let (per, m) = intervals(steps, fewest);
                assert!(
                    per * m >= steps && (per - 1) * m < steps,
                    "{steps} {fewest}"
                );
                assert!(m >= fewest, "{steps} {fewest}");
                let cost = |m: usize| steps.div_ceil(m) * m - steps + m;
                let brute = (fewest..=steps.max(fewest)).map(cost).min().unwrap();
                assert_eq!(
                    cost(m),
                    brute,
                    "{steps} substeps, at least {fewest} intervals"
                );
            }
        }
    }
}
