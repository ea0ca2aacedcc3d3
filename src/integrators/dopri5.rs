//! Dormand-Prince 5(4) (Hairer, Norsett & Wanner, DOPRI5) with PI step
//! control, FSAL within a macro step. The error norm is the RMS of
//! e_i / (atol + rtol max(|y_i|, |y_new_i|)) over positions \[m\], velocities
//! [m/s], quaternions, rates and the energy ledger \[J\] (the ledger is an
//! output: leaving it uncontrolled let thread snaps at slack/taut switches
//! spoil the dissipated energy by 1e-3 on the deploy net). `fixed_step`
//! runs the 5th-order solution at a fixed step.

use super::common::{IntegrationError, Integrator, System, normalize_quats, substeps};
use crate::state::{SolverState, Work};

/// Dormand-Prince 5(4) with PI step control.
pub struct Dopri5 {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance, one value for every entry of `y` in its own unit
    /// (m, m/s, quaternion, rad/s, J).
    pub atol: f64,
    /// First trial step \[s\]; automatic when `None`.
    pub first_step_s: Option<f64>,
    /// Run the 5th-order solution at the fixed `first_step_s`, without error control.
    pub fixed_step: bool,
}

const C: [f64; 7] = [0.0, 0.2, 0.3, 0.8, 8.0 / 9.0, 1.0, 1.0];
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [0.2, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
/// 5th-order weights minus 4th-order weights.
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

struct Stages {
    k: [Vec<f64>; 7],
    tmp: Vec<f64>,
}

impl Dopri5 {
    /// One step from (t, y) with `k[0] = f(t, y)`; writes the 5th-order result
    /// to `out`, leaves `k[6] = f(t + h, out)`; returns the error norm.
    #[allow(clippy::too_many_arguments)] // scratch buffers passed in to stay allocation-free
    fn step(
        &self,
        sys: &mut dyn System,
        t: f64,
        y: &[f64],
        h: f64,
        st: &mut Stages,
        out: &mut [f64],
        ctrl_len: usize,
    ) -> f64 {
        let n = y.len();
        for s in 1..7 {
            let (done, rest) = st.k.split_at_mut(s);
            let target: &mut [f64] = if s < 6 { &mut st.tmp } else { out };
            for i in 0..n {
                let mut acc = 0.0;
                for (j, kj) in done.iter().enumerate() {
                    acc += A[s][j] * kj[i];
                }
                target[i] = y[i] + h * acc;
            }
            let arg: &[f64] = if s < 6 { &st.tmp } else { out };
            sys.rhs(t + C[s] * h, arg, &mut rest[0]);
        }
        let mut sum = 0.0;
        for i in 0..ctrl_len {
            let mut e = 0.0;
            for (s, es) in E.iter().enumerate() {
                e += es * st.k[s][i];
            }
            let sc = self.atol + self.rtol * y[i].abs().max(out[i].abs());
            let r = h * e / sc;
            sum += r * r;
        }
        (sum / ctrl_len.max(1) as f64).sqrt()
    }
}

/// Step-size controller constants (Hairer, Norsett & Wanner II.4): the
/// safety factor, the PI exponents alpha = 0.7/5 and beta = 0.4/5 (Hairer's
/// beta = 0.04 scaled as his code scales it, 0.08 here), the exponent 1/5 of
/// the error after a rejection, and the bounds on the growth factor after
/// an accepted and a rejected step.
const SAFETY: f64 = 0.9;
const PI_ALPHA: f64 = 0.7 / 5.0;
const PI_BETA: f64 = 0.4 / 5.0;
const REJECT_EXPONENT: f64 = 0.2;
const GROW_MIN: f64 = 0.2;
const GROW_MAX: f64 = 10.0;
const SHRINK_MIN: f64 = 0.1;
const SHRINK_MAX: f64 = 0.9;
/// Error norm remembered for the next PI step at least this (and taken as
/// the previous one before the first step): keeps a near-zero error from
/// making the next step explode.
const ERR_FLOOR: f64 = 1e-4;
/// Smallest error norm the growth formula sees.
const ERR_TINY: f64 = 1e-10;
/// Step floor relative to max(|t_end|, 1 s): a thread snapping taut makes
/// the right-hand side jump and no step straddling the jump meets a tight
/// tolerance. At the floor a step is accepted anyway (its error, ~ jump x
/// 1e-14 s, is far below any physical scale); only a non-finite error stops.
const H_FLOOR_REL: f64 = 1e-14;
/// A proposed step within this relative margin of the remaining span ends it.
const LAST_STEP_REL: f64 = 1e-12;
/// A step within this relative margin of the floor counts as at the floor.
const AT_FLOOR_REL: f64 = 1e-9;
/// Fixed-step mode without a given step \[s\].
const DEFAULT_FIXED_STEP_S: f64 = super::common::DEFAULT_STEP_S;

impl Integrator for Dopri5 {
    fn advance(
        &self,
        sys: &mut dyn System,
        t: &mut f64,
        y: &mut [f64],
        t_end: f64,
        solver: &mut SolverState,
        work: &mut Work,
    ) -> Result<(), IntegrationError> {
        let n = y.len();
        let mut st = Stages {
            k: std::array::from_fn(|_| vec![0.0; n]),
            tmp: vec![0.0; n],
        };
        let mut out = vec![0.0; n];
        sys.rhs(*t, y, &mut st.k[0]);
        work.rhs_evals += 1;
        if self.fixed_step {
            self.advance_fixed(sys, t, y, t_end, &mut st, &mut out, work);
            return Ok(());
        }
        let mut h = if solver.h_next_s > 0.0 {
            solver.h_next_s
        } else if let Some(h0) = self.first_step_s {
            h0
        } else {
            initial_step(sys, *t, y, &st.k[0], self.rtol, self.atol, n, work)
        };
        let h_floor = H_FLOOR_REL * t_end.abs().max(1.0);
        while *t < t_end {
            let remaining = t_end - *t;
            let last = h >= remaining * (1.0 - LAST_STEP_REL);
            let h_try = if last { remaining } else { h };
            let err = self.step(sys, *t, y, h_try, &mut st, &mut out, n);
            work.rhs_evals += 6;
            let at_floor = h_try <= h_floor * (1.0 + AT_FLOOR_REL);
            if err.is_finite() && (err <= 1.0 || at_floor) {
                let fac = accepted_growth(err, solver);
                *t = if last { t_end } else { *t + h_try };
                accept(sys, *t, y, &out, &mut st, work);
                let proposal = (h_try * fac).max(h_floor);
                h = if last { proposal.max(h) } else { proposal };
            } else {
                work.rejected += 1;
                if at_floor {
                    return Err(IntegrationError {
                        t_s: *t,
                        message: format!(
                            "dopri5: error norm {err:e} at the smallest step {h_try:e} s: the state is not finite"
                        ),
                    });
                }
                h = (h_try * rejected_shrink(err)).max(h_floor);
            }
        }
        solver.h_next_s = h;
        Ok(())
    }
}

impl Dopri5 {
    /// The 5th-order solution at a fixed step, no error control.
    #[allow(clippy::too_many_arguments)] // scratch buffers passed in to stay allocation-free
    fn advance_fixed(
        &self,
        sys: &mut dyn System,
        t: &mut f64,
        y: &mut [f64],
        t_end: f64,
        st: &mut Stages,
        out: &mut [f64],
        work: &mut Work,
    ) {
        let lay = sys.layout();
        let t0 = *t;
        let steps = substeps(
            t_end - t0,
            self.first_step_s.unwrap_or(DEFAULT_FIXED_STEP_S),
        );
        let h = (t_end - t0) / steps as f64;
        for s in 0..steps {
            let ts = t0 + s as f64 * h;
            self.step(sys, ts, y, h, st, out, y.len());
            y.copy_from_slice(out);
            normalize_quats(&lay, y);
            sys.rhs(ts + h, y, &mut st.k[0]);
            work.rhs_evals += 7;
            work.steps += 1;
        }
        *t = t_end;
    }
}

/// Take `out` as the new state at `t`; FSAL, unless renormalised
/// quaternions ask for a fresh derivative.
fn accept(
    sys: &mut dyn System,
    t: f64,
    y: &mut [f64],
    out: &[f64],
    st: &mut Stages,
    work: &mut Work,
) {
    let lay = sys.layout();
    y.copy_from_slice(out);
    normalize_quats(&lay, y);
    st.k.swap(0, 6);
    if lay.n_bodies > 0 {
        sys.rhs(t, y, &mut st.k[0]);
        work.rhs_evals += 1;
    }
    work.steps += 1;
}

/// Growth factor of the PI controller after an accepted step of error `err`.
fn accepted_growth(err: f64, solver: &mut SolverState) -> f64 {
    let prev = if solver.err_prev > 0.0 {
        solver.err_prev
    } else {
        ERR_FLOOR
    };
    let fac = SAFETY * err.max(ERR_TINY).powf(-PI_ALPHA) * prev.powf(PI_BETA);
    solver.err_prev = err.max(ERR_FLOOR);
    fac.clamp(GROW_MIN, GROW_MAX)
}

/// Shrink factor after a rejected step (0.1 when the error is not finite).
fn rejected_shrink(err: f64) -> f64 {
    if err.is_finite() {
        (SAFETY * err.powf(-REJECT_EXPONENT)).clamp(SHRINK_MIN, SHRINK_MAX)
    } else {
        SHRINK_MIN
    }
}

/// Hairer's starting step (II.4): balance h^5 ||f'|| against the tolerance.
#[allow(clippy::too_many_arguments)]
fn initial_step(
    sys: &mut dyn System,
    t: f64,
    y: &[f64],
    f0: &[f64],
    rtol: f64,
    atol: f64,
    m: usize,
    work: &mut Work,
) -> f64 {
    let n = y.len();
    let norm = |v: &[f64]| {
        let mut s = 0.0;
        for i in 0..m {
            let sc = atol + rtol * y[i].abs();
            s += (v[i] / sc).powi(2);
        }
        (s / m.max(1) as f64).sqrt()
    };
    let d0 = norm(y);
    let d1 = norm(f0);
    let h0 = if d0 < 1e-5 || d1 < 1e-5 {
        1e-6
    } else {
        0.01 * d0 / d1
    };
    let y1: Vec<f64> = (0..n).map(|i| y[i] + h0 * f0[i]).collect();
    let mut f1 = vec![0.0; n];
    sys.rhs(t + h0, &y1, &mut f1);
    work.rhs_evals += 1;
    let diff: Vec<f64> = (0..n).map(|i| f1[i] - f0[i]).collect();
    let d2 = norm(&diff) / h0;
    let h1 = if d1.max(d2) <= 1e-15 {
        (h0 * 1e-3).max(1e-6)
    } else {
        (0.01 / d1.max(d2)).powf(0.2)
    };
    (100.0 * h0).min(h1)
}
