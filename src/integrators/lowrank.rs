//! A solve with a factored matrix plus a few pair blocks:
//! (A + sum_s P_s^T B_s P_s) x = b, where A = L L^T is held by a
//! [`BlockEnvelope`], P_s x = x_a - x_b is the difference of blocks a and b
//! of pair s, and B_s is a symmetric positive semidefinite 3x3 block.
//!
//! Woodbury on the factor (Golub & Van Loan, "Matrix Computations", 4th ed.,
//! sec. 2.1.4): with U the 3 columns of each pair, G = L^{-1} U and
//! g = L^{-1} b,
//!   x = L^{-T} (g - G y),  (I + B G^T G) y = B G^T g,
//! that is one forward and one backward solve, a three-column forward solve
//! per pair starting at its first block row, and a dense k x k solve
//! (k = 3 per pair). Why: a thread snapping taut within an implicit step
//! adds one pair block to the matrix the step factored; its Newton pass then
//! costs a few solves instead of a factorization.

use super::sparse::BlockEnvelope;
use crate::math::Mat3;
use nalgebra::{DMatrix, DVector};

/// Buffers of [`LowRank::solve`], kept across calls.
#[derive(Default)]
pub struct LowRank {
    /// G's three columns of each pair, by rows (`n x 3` per pair).
    cols: Vec<f64>,
    /// First nonzero scalar row of each pair's columns.
    from: Vec<usize>,
    g: Vec<f64>,
}

impl LowRank {
    /// x from (A + sum over `pairs` (a, b, B) of P^T B P) x = `b`, in place
    /// on `b` (original block order), with A factored in `a`. False (and
    /// `b` untouched) when the small system is singular, which a positive
    /// semidefinite B never makes it.
    pub fn solve(
        &mut self,
        a: &BlockEnvelope,
        pairs: &[(usize, usize, Mat3)],
        b: &mut [f64],
    ) -> bool {
        let n = a.dim();
        self.columns(a, pairs);
        self.g.resize(n, 0.0);
        a.permute(b, &mut self.g);
        a.forward(&mut self.g, 0);
        if !pairs.is_empty() {
            let Some(y) = self.small_solve(pairs, n) else {
                return false;
            };
            for s in 0..pairs.len() {
                let r = self.from[s];
                let col = &self.cols[3 * s * n..3 * (s + 1) * n];
                let ys = [y[3 * s], y[3 * s + 1], y[3 * s + 2]];
                for (gi, row) in self.g[r..].iter_mut().zip(col[3 * r..].chunks_exact(3)) {
                    *gi -= row[0] * ys[0] + row[1] * ys[1] + row[2] * ys[2];
                }
            }
        }
        a.backward(&mut self.g);
        a.permute_back(&self.g, b);
        true
    }

    /// y from (I + B W) y = B c, W = G^T G and c = G^T g summed over the
    /// rows where the columns live; None when singular.
    fn small_solve(&self, pairs: &[(usize, usize, Mat3)], n: usize) -> Option<DVector<f64>> {
        let k = 3 * pairs.len();
        let col = |s: usize| &self.cols[3 * s * n..3 * (s + 1) * n];
        let mut w = DMatrix::<f64>::zeros(k, k);
        let mut c = DVector::<f64>::zeros(k);
        for s in 0..pairs.len() {
            for t in 0..=s {
                let r = self.from[s].max(self.from[t]);
                let mut blk = Mat3::zeros();
                for (gs, gt) in col(s)[3 * r..]
                    .chunks_exact(3)
                    .zip(col(t)[3 * r..].chunks_exact(3))
                {
                    for p in 0..3 {
                        for q in 0..3 {
                            blk[(p, q)] += gs[p] * gt[q];
                        }
                    }
                }
                w.view_mut((3 * s, 3 * t), (3, 3)).copy_from(&blk);
                w.view_mut((3 * t, 3 * s), (3, 3))
                    .copy_from(&blk.transpose());
            }
            let r = self.from[s];
            for (gs, gi) in col(s)[3 * r..].chunks_exact(3).zip(&self.g[r..]) {
                for p in 0..3 {
                    c[3 * s + p] += gs[p] * gi;
                }
            }
        }
        let mut blocks = DMatrix::<f64>::zeros(k, k);
        for (s, (_, _, blk)) in pairs.iter().enumerate() {
            blocks.view_mut((3 * s, 3 * s), (3, 3)).copy_from(blk);
        }
        let system = DMatrix::<f64>::identity(k, k) + &blocks * &w;
        system.lu().solve(&(&blocks * c))
    }

    /// G = L^{-1} U: U's column q of pair s is +1 at scalar q of block a
    /// and -1 at scalar q of block b.
    fn columns(&mut self, a: &BlockEnvelope, pairs: &[(usize, usize, Mat3)]) {
        let n = a.dim();
        self.cols.clear();
        self.cols.resize(3 * pairs.len() * n, 0.0);
        self.from.clear();
        for (s, &(pa, pb, _)) in pairs.iter().enumerate() {
            let (na, nb) = (a.factor_block(pa), a.factor_block(pb));
            let col = &mut self.cols[3 * s * n..3 * (s + 1) * n];
            for q in 0..3 {
                col[3 * (3 * na + q) + q] = 1.0;
                col[3 * (3 * nb + q) + q] = -1.0;
            }
            a.forward3(col, na.min(nb));
            self.from.push(3 * na.min(nb));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{DMatrix, Vector3};

    /// xorshift64*: reproducible numbers in [-1, 1).
    fn rng(state: &mut u64) -> f64 {
        *state ^= *state >> 12;
        *state ^= *state << 25;
        *state ^= *state >> 27;
        let u = state.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11;
        2.0 * (u as f64 / (1u64 << 53) as f64) - 1.0
    }

    fn psd_block(state: &mut u64) -> Mat3 {
        let g = Mat3::from_fn(|_, _| rng(state));
        g * g.transpose()
    }

    /// P^T B P of the pair (a, b) added to a dense matrix.
    fn add_pair(dense: &mut DMatrix<f64>, a: usize, b: usize, blk: &Mat3) {
        for (p, q, sign) in [(a, a, 1.0), (b, b, 1.0), (a, b, -1.0), (b, a, -1.0)] {
            for r in 0..3 {
                for c in 0..3 {
                    dense[(3 * p + r, 3 * q + c)] += sign * blk[(r, c)];
                }
            }
        }
    }

    /// A 6 x 6 mesh's SPD matrix (mass 3 on the diagonal, PSD blocks on the
    /// threads), factored in the envelope and dense; and its edges.
    fn mesh(state: &mut u64) -> (BlockEnvelope, DMatrix<f64>, Vec<(usize, usize)>) {
        let side = 6;
        let mut edges = vec![];
        for k in 0..side * side {
            if k % side + 1 < side {
                edges.push((k, k + 1));
            }
            if k + side < side * side {
                edges.push((k, k + side));
            }
        }
        let n_blocks = side * side;
        let mut env = BlockEnvelope::new(n_blocks, &edges);
        let mut dense = DMatrix::<f64>::zeros(3 * n_blocks, 3 * n_blocks);
        for a in 0..n_blocks {
            env.add_diagonal(a, 3.0);
        }
        dense.fill_diagonal(3.0);
        for &(a, b) in &edges {
            let blk = psd_block(state);
            env.add_diagonal_block(a, &blk);
            env.add_diagonal_block(b, &blk);
            env.add_off_diagonal_block(a, b, &(-blk));
            add_pair(&mut dense, a, b, &blk);
        }
        env.factor().expect("SPD");
        (env, dense, edges)
    }

    #[test]
    fn updated_solve_matches_a_dense_solve_of_the_updated_matrix() {
        let mut state = 0x9e37_79b9_7f4a_7c15;
        let (env, mut dense, edges) = mesh(&mut state);
        // three threads snap taut: stiff axial blocks on mesh pairs, one of
        // them also a pair the mesh does not couple
        let mut pairs = vec![];
        for (a, b) in [edges[3], edges[17], edges[40], (0, 35)] {
            let d = Vector3::new(rng(&mut state), rng(&mut state), 1.0).normalize();
            let blk = d * d.transpose() * 500.0 + psd_block(&mut state);
            add_pair(&mut dense, a, b, &blk);
            pairs.push((a, b, blk));
        }
        let n = env.dim();
        let b: Vec<f64> = (0..n).map(|_| rng(&mut state)).collect();
        let x_dense = dense
            .cholesky()
            .expect("SPD")
            .solve(&DVector::from_vec(b.clone()));
        let mut x = b.clone();
        assert!(LowRank::default().solve(&env, &pairs, &mut x));
        let err = (0..n)
            .map(|i| (x[i] - x_dense[i]).abs())
            .fold(0.0, f64::max);
        let scale = x_dense.amax();
        assert!(
            err < 1e-12 * scale,
            "max difference {err:e} (solution {scale:e})"
        );
    }

    #[test]
    fn without_pairs_it_is_the_plain_solve() {
        let mut state = 7;
        let (mut env, _, _) = mesh(&mut state);
        let b: Vec<f64> = (0..env.dim()).map(|_| rng(&mut state)).collect();
        let mut none = b.clone();
        assert!(LowRank::default().solve(&env, &[], &mut none));
        let mut plain = b;
        env.solve(&mut plain);
        assert_eq!(plain, none);
    }
}
