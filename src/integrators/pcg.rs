//! Preconditioned conjugate gradients (Saad, "Iterative Methods for Sparse
//! Linear Systems", 2nd ed., 2003, algorithm 9.1) for the linearly implicit
//! step: A is applied matrix-free and the preconditioner is the Cholesky
//! factor of an earlier step's A, so a factorization serves the steps while
//! the matrix changes little.

/// Scratch vectors of one solve, kept between steps.
#[derive(Debug, Default)]
pub struct Scratch {
    r: Vec<f64>,
    z: Vec<f64>,
    p: Vec<f64>,
    q: Vec<f64>,
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// When to stop: converged at r^T P^-1 r <= `tol`^2 b^T P^-1 b; given up
/// after `max_iter` iterations or one that shrinks r^T P^-1 r by less than
/// the factor `stall` (a preconditioner too far from A).
#[derive(Debug, Clone, Copy)]
pub struct Stop {
    pub tol: f64,
    pub max_iter: usize,
    pub stall: f64,
}

/// Solve A x = b from x = 0 with `apply(v, out)` writing A v and
/// `precondition(v)` replacing v by P^-1 v (A, P SPD). Returns the
/// iterations, or None when it gave up or broke down (x is then garbage).
pub fn solve(
    apply: impl Fn(&[f64], &mut [f64]),
    mut precondition: impl FnMut(&mut [f64]),
    b: &[f64],
    x: &mut [f64],
    stop: Stop,
    s: &mut Scratch,
) -> Option<usize> {
    let n = b.len();
    for v in [&mut s.r, &mut s.z, &mut s.p, &mut s.q] {
        v.resize(n, 0.0);
    }
    x.iter_mut().for_each(|v| *v = 0.0);
    s.r.copy_from_slice(b);
    s.z.copy_from_slice(b);
    precondition(&mut s.z);
    s.p.copy_from_slice(&s.z);
    let mut rz = dot(&s.r, &s.z);
    let goal = stop.tol * stop.tol * rz;
    if rz == 0.0 {
        return Some(0);
    }
    for k in 1..=stop.max_iter {
        apply(&s.p, &mut s.q);
        let pq = dot(&s.p, &s.q);
        if !(pq > 0.0 && rz.is_finite()) {
            return None;
        }
        let alpha = rz / pq;
        for (xi, pi) in x.iter_mut().zip(&s.p) {
            *xi += alpha * pi;
        }
        for (ri, qi) in s.r.iter_mut().zip(&s.q) {
            *ri -= alpha * qi;
        }
        s.z.copy_from_slice(&s.r);
        precondition(&mut s.z);
        let rz_next = dot(&s.r, &s.z);
        if rz_next <= goal {
            return Some(k);
        }
        if rz_next > stop.stall * rz {
            return None;
        }
        let beta = rz_next / rz;
        for (pi, zi) in s.p.iter_mut().zip(&s.z) {
            *pi = zi + beta * *pi;
        }
        rz = rz_next;
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{DMatrix, DVector};

    /// A 1-D Laplacian plus a mass: SPD, condition number ~ 4 k / m.
    fn laplacian(n: usize, m: f64, k: f64) -> DMatrix<f64> {
        DMatrix::from_fn(n, n, |i, j| {
            if i == j {
                m + 2.0 * k
            } else if i.abs_diff(j) == 1 {
                -k
            } else {
                0.0
            }
        })
    }

    #[test]
    fn converges_to_the_direct_solution_and_in_one_iteration_with_the_exact_preconditioner() {
        let n = 30;
        let a = laplacian(n, 1.0, 400.0);
        let b = DVector::from_fn(n, |i, _| ((i * 7 % 11) as f64 - 5.0) * 0.1);
        let exact = a.clone().cholesky().unwrap().solve(&b);
        let apply = |v: &[f64], out: &mut [f64]| {
            let w = &a * DVector::from_column_slice(v);
            out.copy_from_slice(w.as_slice());
        };
        let mut s = Scratch::default();
        let mut x = vec![0.0; n];
        // no preconditioner: at most n iterations in exact arithmetic
        let stop = |tol, max_iter| Stop {
            tol,
            max_iter,
            stall: f64::INFINITY,
        };
        let it = solve(
            apply,
            |_| {},
            b.as_slice(),
            &mut x,
            stop(1e-12, 200),
            &mut s,
        )
        .unwrap();
        let err = (DVector::from_column_slice(&x) - &exact).amax() / exact.amax();
        assert!(
            it > 5 && err < 1e-9,
            "plain CG: {it} iterations, error {err}"
        );
        // the factor of A itself: one iteration
        let chol = a.clone().cholesky().unwrap();
        let exact_p = |v: &mut [f64]| {
            let w = chol.solve(&DVector::from_column_slice(v));
            v.copy_from_slice(w.as_slice());
        };
        let it = solve(apply, exact_p, b.as_slice(), &mut x, stop(1e-10, 5), &mut s).unwrap();
        let err = (DVector::from_column_slice(&x) - &exact).amax() / exact.amax();
        assert!(it == 1 && err < 1e-12, "{it} iterations, error {err}");
    }

    #[test]
    fn a_factor_of_a_nearby_matrix_needs_a_few_iterations_per_changed_rank() {
        // A = A0 + two rank-one changes: P = A0 leaves three distinct
        // eigenvalues of P^-1 A, so CG ends in three iterations
        let n = 40;
        let a0 = laplacian(n, 1.0, 400.0);
        let mut a = a0.clone();
        for (i, j, k) in [(5, 6, 900.0), (20, 21, 300.0)] {
            a[(i, i)] += k;
            a[(j, j)] += k;
            a[(i, j)] -= k;
            a[(j, i)] -= k;
        }
        let b = DVector::from_fn(n, |i, _| (i as f64 * 0.37).sin());
        let exact = a.clone().cholesky().unwrap().solve(&b);
        let chol = a0.cholesky().unwrap();
        let apply = |v: &[f64], out: &mut [f64]| {
            let w = &a * DVector::from_column_slice(v);
            out.copy_from_slice(w.as_slice());
        };
        let p = |v: &mut [f64]| {
            let w = chol.solve(&DVector::from_column_slice(v));
            v.copy_from_slice(w.as_slice());
        };
        let (mut s, mut x) = (Scratch::default(), vec![0.0; n]);
        let stop = Stop {
            tol: 1e-12,
            max_iter: 10,
            stall: f64::INFINITY,
        };
        let it = solve(apply, p, b.as_slice(), &mut x, stop, &mut s).unwrap();
        let err = (DVector::from_column_slice(&x) - &exact).amax() / exact.amax();
        assert!(it <= 3 && err < 1e-10, "{it} iterations, error {err}");
        // too few iterations allowed, or too slow a first one: None
        let few = Stop {
            max_iter: 1,
            ..stop
        };
        assert!(solve(apply, p, b.as_slice(), &mut x, few, &mut s).is_none());
        let impatient = Stop {
            stall: 1e-30,
            ..stop
        };
        assert!(solve(apply, p, b.as_slice(), &mut x, impatient, &mut s).is_none());
    }
}
