//! Sparse symmetric positive definite solve for the linearly implicit
//! integrator: envelope (skyline, "profile") Cholesky A = L L^T on scalar
//! unknowns, with the block rows ordered by reverse Cuthill-McKee.
//!
//! Why this choice: the matrix is 3x3 blocks on a fixed graph of particles
//! (tether chains, a square net mesh, a few bodies). RCM (George & Liu,
//! "Computer Solution of Large Sparse Positive Definite Systems", 1981,
//! ch. 4) gives that graph a small envelope (a chain: one block; an n x n
//! mesh: about n blocks), and envelope Cholesky fills only inside the
//! envelope, so the pattern and the storage are known before any value.
//! Scalar rows (3 per block) keep the factorization a textbook loop; the
//! ordering is computed once per topology.
//!
//! Storage: row r holds columns `first[r]..=r` of the lower triangle
//! contiguously in `val[start[r]..start[r + 1]]`, diagonal last.

use crate::math::Mat3;

/// Reverse Cuthill-McKee ordering of a graph with `n` vertices and the
/// undirected `edges`; returns `perm` with `perm[new] = old`.
pub fn reverse_cuthill_mckee(n: usize, edges: &[(usize, usize)]) -> Vec<usize> {
    let mut adj: Vec<Vec<usize>> = vec![Vec::new(); n];
    for &(a, b) in edges {
        if a != b {
            adj[a].push(b);
            adj[b].push(a);
        }
    }
    for list in &mut adj {
        list.sort_unstable();
        list.dedup();
    }
    let degree: Vec<usize> = adj.iter().map(Vec::len).collect();
    let mut order = Vec::with_capacity(n);
    let mut placed = vec![false; n];
    // components in order of their lowest-degree vertex
    let mut seeds: Vec<usize> = (0..n).collect();
    seeds.sort_by_key(|&v| (degree[v], v));
    for &seed in &seeds {
        if placed[seed] {
            continue;
        }
        let root = pseudo_peripheral(seed, &adj, &degree);
        let begin = order.len();
        order.push(root);
        placed[root] = true;
        let mut head = begin;
        while head < order.len() {
            let v = order[head];
            head += 1;
            let mut next: Vec<usize> = adj[v].iter().copied().filter(|&w| !placed[w]).collect();
            next.sort_by_key(|&w| (degree[w], w));
            for w in next {
                placed[w] = true;
                order.push(w);
            }
        }
    }
    order.reverse();
    order
}

/// A vertex of maximal eccentricity (approximately) in `seed`'s component:
/// repeat BFS from the farthest lowest-degree vertex while the depth grows.
fn pseudo_peripheral(seed: usize, adj: &[Vec<usize>], degree: &[usize]) -> usize {
    let mut root = seed;
    let mut depth_prev = 0;
    let mut level = vec![usize::MAX; adj.len()];
    for _ in 0..8 {
        let mut queue = vec![root];
        let mut touched = vec![root];
        level[root] = 0;
        let mut head = 0;
        while head < queue.len() {
            let v = queue[head];
            head += 1;
            for &w in &adj[v] {
                if level[w] == usize::MAX {
                    level[w] = level[v] + 1;
                    queue.push(w);
                    touched.push(w);
                }
            }
        }
        let depth = level[*queue.last().expect("root")];
        let far = queue
            .iter()
            .copied()
            .filter(|&v| level[v] == depth)
            .min_by_key(|&v| (degree[v], v))
            .expect("non-empty level");
        for v in touched {
            level[v] = usize::MAX;
        }
        if depth <= depth_prev {
            break;
        }
        depth_prev = depth;
        root = far;
    }
    root
}

/// SPD matrix of 3x3 blocks on a fixed block graph, stored in envelope form
/// in RCM order, factorized in place.
#[derive(Debug, Clone)]
pub struct BlockEnvelope {
    /// Block index in the factor's order for each original block.
    new_of: Vec<usize>,
    /// First stored column of each scalar row.
    first: Vec<usize>,
    /// Offset of each scalar row in `val`; `n + 1` entries.
    start: Vec<usize>,
    val: Vec<f64>,
    /// 1 / L_ii after a factorization.
    inv_diag: Vec<f64>,
    /// Permuted right-hand side scratch.
    work: Vec<f64>,
}

impl BlockEnvelope {
    /// Pattern for `n_blocks` diagonal blocks and the off-diagonal block
    /// pairs `edges` (either orientation; self pairs ignored).
    pub fn new(n_blocks: usize, edges: &[(usize, usize)]) -> Self {
        let perm = reverse_cuthill_mckee(n_blocks, edges);
        let mut new_of = vec![0; n_blocks];
        for (new, &old) in perm.iter().enumerate() {
            new_of[old] = new;
        }
        // lowest block column coupled to each block row
        let mut low: Vec<usize> = (0..n_blocks).collect();
        for &(a, b) in edges {
            let (pa, pb) = (new_of[a], new_of[b]);
            let (hi, lo) = if pa > pb { (pa, pb) } else { (pb, pa) };
            low[hi] = low[hi].min(lo);
        }
        let n = 3 * n_blocks;
        let mut first = Vec::with_capacity(n);
        let mut start = Vec::with_capacity(n + 1);
        start.push(0);
        for r in 0..n {
            let f = 3 * low[r / 3];
            first.push(f);
            start.push(start[r] + r - f + 1);
        }
        let len = start[n];
        Self {
            new_of,
            first,
            start,
            val: vec![0.0; len],
            inv_diag: vec![0.0; n],
            work: vec![0.0; n],
        }
    }

    /// Scalar unknowns.
    pub fn dim(&self) -> usize {
        self.first.len()
    }

    /// Stored entries (envelope size).
    #[cfg(test)]
    pub fn stored(&self) -> usize {
        self.val.len()
    }

    /// Zero every entry, keep the pattern.
    pub fn clear(&mut self) {
        self.val.iter_mut().for_each(|x| *x = 0.0);
    }

    #[inline]
    fn at(&mut self, r: usize, c: usize) -> &mut f64 {
        debug_assert!(
            c <= r && c >= self.first[r],
            "entry ({r}, {c}) outside the envelope"
        );
        let k = self.start[r] + c - self.first[r];
        &mut self.val[k]
    }

    /// Add `s` to every diagonal entry of block `a`.
    pub fn add_diagonal(&mut self, a: usize, s: f64) {
        let pa = self.new_of[a];
        for k in 0..3 {
            *self.at(3 * pa + k, 3 * pa + k) += s;
        }
    }

    /// Add the symmetric block `s` to block (a, a).
    pub fn add_diagonal_block(&mut self, a: usize, s: &Mat3) {
        let pa = self.new_of[a];
        for r in 0..3 {
            for c in 0..=r {
                *self.at(3 * pa + r, 3 * pa + c) += s[(r, c)];
            }
        }
    }

    /// Add `s` to block (a, b) and `s^T` to block (b, a), a != b; the pair
    /// must be one of the pattern's edges.
    pub fn add_off_diagonal_block(&mut self, a: usize, b: usize, s: &Mat3) {
        let (pa, pb) = (self.new_of[a], self.new_of[b]);
        debug_assert!(pa != pb);
        for r in 0..3 {
            for c in 0..3 {
                if pa > pb {
                    *self.at(3 * pa + r, 3 * pb + c) += s[(r, c)];
                } else {
                    *self.at(3 * pb + c, 3 * pa + r) += s[(r, c)];
                }
            }
        }
    }

    /// Cholesky in place, inside the envelope, keeping the reciprocals of
    /// the diagonal (multiplications instead of divisions in the solves and
    /// in the rows' dependency chains). The three rows of a block row share
    /// their first column, so they are done together: each earlier row is
    /// loaded once for three independent dot products. Err(row) if a pivot
    /// is not positive (matrix not SPD).
    pub fn factor(&mut self) -> Result<(), usize> {
        let n = self.dim();
        self.inv_diag.resize(n, 0.0);
        for r0 in (0..n).step_by(3) {
            let f = self.first[r0];
            let (done, rest) = self.val.split_at_mut(self.start[r0]);
            let (row0, rest) = rest.split_at_mut(r0 - f + 1);
            let (row1, rest) = rest.split_at_mut(r0 - f + 2);
            let row2 = &mut rest[..r0 - f + 3];
            let mut rows = [row0, row1, row2];
            for c in (f..r0).step_by(3) {
                let pattern = (&self.first[..], &self.start[..]);
                block_entries(pattern, &self.inv_diag, done, &mut rows, f, c);
            }
            let [row0, row1, row2] = rows;
            // the diagonal block, row by row
            let m = r0 - f;
            self.inv_diag[r0] = pivot(row0, m).ok_or(r0)?;
            row1[m] = (row1[m] - dot(&row1[..m], &row0[..m])) * self.inv_diag[r0];
            self.inv_diag[r0 + 1] = pivot(row1, m + 1).ok_or(r0 + 1)?;
            row2[m] = (row2[m] - dot(&row2[..m], &row0[..m])) * self.inv_diag[r0];
            row2[m + 1] =
                (row2[m + 1] - dot(&row2[..m + 1], &row1[..m + 1])) * self.inv_diag[r0 + 1];
            self.inv_diag[r0 + 2] = pivot(row2, m + 2).ok_or(r0 + 2)?;
        }
        Ok(())
    }

    /// The three stored rows of the block row starting at scalar row `r0`.
    fn block_row(&self, r0: usize) -> [&[f64]; 3] {
        [0, 1, 2].map(|k| &self.val[self.start[r0 + k]..self.start[r0 + k + 1]])
    }

    /// Solve A x = b with the factor, in place on `b` (original block order).
    pub fn solve(&mut self, b: &mut [f64]) {
        let mut x = std::mem::take(&mut self.work);
        self.permute(b, &mut x);
        self.forward(&mut x, 0);
        self.backward(&mut x);
        self.permute_back(&x, b);
        self.work = x;
    }

    /// Block `a`'s block row in the factor's order.
    pub fn factor_block(&self, a: usize) -> usize {
        self.new_of[a]
    }

    /// `b` (original block order) permuted into the factor's order, `x`.
    pub fn permute(&self, b: &[f64], x: &mut [f64]) {
        for (a, &pa) in self.new_of.iter().enumerate() {
            x[3 * pa..3 * pa + 3].copy_from_slice(&b[3 * a..3 * a + 3]);
        }
    }

    /// `x` (factor order) permuted back into the original order, `b`.
    pub fn permute_back(&self, x: &[f64], b: &mut [f64]) {
        for (a, &pa) in self.new_of.iter().enumerate() {
            b[3 * a..3 * a + 3].copy_from_slice(&x[3 * pa..3 * pa + 3]);
        }
    }

    /// L z = x in place (factor order), for an `x` zero before the block
    /// row `from` (the rows before it stay zero and are skipped).
    pub fn forward(&self, x: &mut [f64], from: usize) {
        let (n, inv) = (self.dim(), &self.inv_diag);
        // by block rows, whose three rows share their first column
        for r0 in (3 * from..n).step_by(3) {
            let [l0, l1, l2] = self.block_row(r0);
            let (head, tail) = x.split_at_mut(r0);
            let m = r0 - self.first[r0];
            let d = dot3([&l0[..m], &l1[..m], &l2[..m]], &head[r0 - m..]);
            let x0 = (tail[0] - d[0]) * inv[r0];
            let x1 = (tail[1] - d[1] - l1[m] * x0) * inv[r0 + 1];
            let x2 = (tail[2] - d[2] - l2[m] * x0 - l2[m + 1] * x1) * inv[r0 + 2];
            tail[..3].copy_from_slice(&[x0, x1, x2]);
        }
    }

    /// L Z = X in place for three columns at once (factor order), stored
    /// by rows (`x[3 i + q]` is row i of column q), zero before the block
    /// row `from`: each loaded entry of L serves the three columns.
    pub fn forward3(&self, x: &mut [f64], from: usize) {
        let (n, inv) = (self.dim(), &self.inv_diag);
        for r0 in (3 * from..n).step_by(3) {
            let [l0, l1, l2] = self.block_row(r0);
            let (head, tail) = x.split_at_mut(3 * r0);
            let m = r0 - self.first[r0];
            let d = dot3x3_rows([&l0[..m], &l1[..m], &l2[..m]], &head[3 * (r0 - m)..]);
            for q in 0..3 {
                let x0 = (tail[q] - d[0][q]) * inv[r0];
                let x1 = (tail[3 + q] - d[1][q] - l1[m] * x0) * inv[r0 + 1];
                let x2 = (tail[6 + q] - d[2][q] - l2[m] * x0 - l2[m + 1] * x1) * inv[r0 + 2];
                tail[q] = x0;
                tail[3 + q] = x1;
                tail[6 + q] = x2;
            }
        }
    }

    /// L^T x = z in place (factor order), by a column sweep.
    pub fn backward(&self, x: &mut [f64]) {
        let (n, inv) = (self.dim(), &self.inv_diag);
        for r0 in (0..n).step_by(3).rev() {
            let [l0, l1, l2] = self.block_row(r0);
            let (head, tail) = x.split_at_mut(r0);
            let m = r0 - self.first[r0];
            let x2 = tail[2] * inv[r0 + 2];
            let x1 = (tail[1] - l2[m + 1] * x2) * inv[r0 + 1];
            let x0 = (tail[0] - l2[m] * x2 - l1[m] * x1) * inv[r0];
            tail[..3].copy_from_slice(&[x0, x1, x2]);
            for (k, xk) in head[r0 - m..].iter_mut().enumerate() {
                *xk -= l0[k] * x0 + l1[k] * x1 + l2[k] * x2;
            }
        }
    }
}

/// Entries (r0..r0 + 3) x (c..c + 3) of the factor, for the three rows
/// `rows` starting at column `f` (block columns before `c` done) and
/// the finished rows `done` before them (pattern `first`, `start` and
/// the reciprocal diagonal `inv_diag` of [`BlockEnvelope`]): nine dot products over the
/// columns the rows c..c + 3 share, then the triangle inside the block.
fn block_entries(
    (first, start): (&[usize], &[usize]),
    inv_diag: &[f64],
    done: &[f64],
    rows: &mut [&mut [f64]; 3],
    f: usize,
    c: usize,
) {
    let fc = first[c];
    let k0 = f.max(fc);
    let (a, b) = (k0 - f, c - f);
    let col = |q: usize| {
        let s = start[c + q];
        &done[s + k0 - fc..s + c + q + 1 - fc]
    };
    let cols = [col(0), col(1), col(2)];
    let d = dot3x3(
        [&rows[0][a..b], &rows[1][a..b], &rows[2][a..b]],
        cols.map(|l| &l[..b - a]),
    );
    let inv = &inv_diag[c..c + 3];
    // the tails of the columns c + 1 and c + 2 inside the block
    let (l10, l20, l21) = (cols[1][b - a], cols[2][b - a], cols[2][b - a + 1]);
    for (row, d) in rows.iter_mut().zip(d) {
        let x0 = (row[b] - d[0]) * inv[0];
        let x1 = (row[b + 1] - d[1] - x0 * l10) * inv[1];
        let x2 = (row[b + 2] - d[2] - x0 * l20 - x1 * l21) * inv[2];
        row[b..b + 3].copy_from_slice(&[x0, x1, x2]);
    }
}

/// The diagonal entry `row[k]` of a row whose entries before it are done:
/// sqrt(a_kk - |row[..k]|^2) in place, its reciprocal returned; None when
/// not positive.
fn pivot(row: &mut [f64], k: usize) -> Option<f64> {
    let d = row[k] - dot(&row[..k], &row[..k]);
    if d.is_nan() || d <= 0.0 {
        return None;
    }
    row[k] = d.sqrt();
    Some(1.0 / row[k])
}

/// Three dot products against the same `b`, two partial sums each.
#[inline]
fn dot3(a: [&[f64]; 3], b: &[f64]) -> [f64; 3] {
    let mut acc = [[0.0; 2]; 3];
    let n2 = b.len() / 2 * 2;
    for k in (0..n2).step_by(2) {
        for (r, row) in a.iter().enumerate() {
            acc[r][0] += row[k] * b[k];
            acc[r][1] += row[k + 1] * b[k + 1];
        }
    }
    let mut out = [0.0; 3];
    for (r, row) in a.iter().enumerate() {
        out[r] = acc[r][0] + acc[r][1];
        if n2 < b.len() {
            out[r] += row[n2] * b[n2];
        }
    }
    out
}

/// The nine dot products of three rows with three columns (all slices of
/// one length): each loaded entry serves three products.
#[inline]
fn dot3x3(rows: [&[f64]; 3], cols: [&[f64]; 3]) -> [[f64; 3]; 3] {
    let mut acc = [[0.0; 3]; 3];
    for k in 0..cols[0].len() {
        let c = [cols[0][k], cols[1][k], cols[2][k]];
        for r in 0..3 {
            let x = rows[r][k];
            for q in 0..3 {
                acc[r][q] += x * c[q];
            }
        }
    }
    acc
}

/// The nine dot products of three rows with the three columns of `x`
/// stored by rows (`x[3 k + q]`, at least three times the rows' length).
#[inline]
fn dot3x3_rows(rows: [&[f64]; 3], x: &[f64]) -> [[f64; 3]; 3] {
    let mut acc = [[0.0; 3]; 3];
    for (k, c) in x.chunks_exact(3).take(rows[0].len()).enumerate() {
        for r in 0..3 {
            let l = rows[r][k];
            for q in 0..3 {
                acc[r][q] += l * c[q];
            }
        }
    }
    acc
}

/// Dot product with four partial sums (lets the compiler vectorise).
#[inline]
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let mut acc = [0.0; 4];
    let (ac, bc) = (a.chunks_exact(4), b.chunks_exact(4));
    let tail: f64 = ac
        .remainder()
        .iter()
        .zip(bc.remainder())
        .map(|(x, y)| x * y)
        .sum();
    for (x, y) in ac.zip(bc) {
        for k in 0..4 {
            acc[k] += x[k] * y[k];
        }
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{DMatrix, DVector};

    /// xorshift64*: reproducible numbers in [-1, 1) without a crate.
    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> f64 {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            let u = self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11;
            2.0 * (u as f64 / (1u64 << 53) as f64) - 1.0
        }
        fn block(&mut self) -> Mat3 {
            Mat3::from_fn(|_, _| self.next())
        }
    }

    /// The net's pattern: n x n knots, threads along rows and columns,
    /// plus `extra` isolated blocks (bodies without threads).
    fn mesh_edges(side: usize) -> Vec<(usize, usize)> {
        let mut e = vec![];
        for r in 0..side {
            for c in 0..side {
                let k = r * side + c;
                if c + 1 < side {
                    e.push((k, k + 1));
                }
                if r + 1 < side {
                    e.push((k, k + side));
                }
            }
        }
        e
    }

    #[test]
    fn envelope_cholesky_matches_dense_solve_on_net_pattern() {
        let side = 7;
        let n_blocks = side * side + 2;
        let mut edges = mesh_edges(side);
        // a tether from the centre knot to a body block, like the model
        edges.push((side * side / 2, side * side));
        let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
        let mut env = BlockEnvelope::new(n_blocks, &edges);
        let n = 3 * n_blocks;
        let mut dense = DMatrix::<f64>::zeros(n, n);
        // A = sum over edges of B_e B_e^T-like couplings + diagonal dominance
        for &(a, b) in &edges {
            let s = rng.block();
            env.add_off_diagonal_block(a, b, &s);
            for r in 0..3 {
                for c in 0..3 {
                    dense[(3 * a + r, 3 * b + c)] += s[(r, c)];
                    dense[(3 * b + c, 3 * a + r)] += s[(r, c)];
                }
            }
        }
        for a in 0..n_blocks {
            let g = rng.block();
            let d = g * g.transpose() + Mat3::identity() * 12.0;
            env.add_diagonal_block(a, &d);
            for r in 0..3 {
                for c in 0..3 {
                    dense[(3 * a + r, 3 * a + c)] += d[(r, c)];
                }
            }
        }
        assert!(
            dense.clone().cholesky().is_some(),
            "test matrix must be SPD"
        );
        let b: Vec<f64> = (0..n).map(|_| rng.next()).collect();
        let x_dense = dense
            .clone()
            .cholesky()
            .expect("SPD")
            .solve(&DVector::from_vec(b.clone()));
        env.factor().expect("SPD");
        let mut x = b.clone();
        env.solve(&mut x);
        let err = (0..n)
            .map(|i| (x[i] - x_dense[i]).abs())
            .fold(0.0, f64::max);
        assert!(err < 1e-12, "max difference to the dense solve {err:e}");
        // and the residual of the original system
        let ax = &dense * DVector::from_vec(x.clone());
        let res = (0..n).map(|i| (ax[i] - b[i]).abs()).fold(0.0, f64::max);
        assert!(res < 1e-12, "residual {res:e}");
    }

    #[test]
    fn rcm_keeps_a_mesh_envelope_near_its_bandwidth() {
        // natural row-major order of an n x n mesh has half-bandwidth n;
        // RCM must do no worse than a small multiple of it
        let side = 11;
        let env = BlockEnvelope::new(side * side, &mesh_edges(side));
        let avg_row = env.stored() as f64 / env.dim() as f64;
        assert!(
            avg_row < 3.0 * (side as f64 + 1.0) * 1.5,
            "average row length {avg_row}"
        );
        // a shuffled chain is a chain again: each row reaches one block back
        let n = 50;
        let chain: Vec<(usize, usize)> = (0..n - 1)
            .map(|k| ((k * 17) % n, ((k + 1) * 17) % n))
            .collect();
        let env = BlockEnvelope::new(n, &chain);
        assert!(
            env.stored() <= 3 * n * 6,
            "chain envelope {} entries",
            env.stored()
        );
    }

    #[test]
    fn factor_refuses_an_indefinite_matrix() {
        let mut env = BlockEnvelope::new(2, &[(0, 1)]);
        env.add_diagonal(0, 1.0);
        env.add_diagonal(1, 1.0);
        env.add_off_diagonal_block(0, 1, &(Mat3::identity() * 2.0));
        assert!(env.factor().is_err());
    }
}
