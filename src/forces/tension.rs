//! Tension-only Kelvin-Voigt threads (paper eq. 1-3, SPEC section 3).
//!
//! For a segment from point i to j with R_ij = R_j - R_i, u = R_ij/|R_ij|:
//! T = k (|R_ij| - l0) + c (V_ij . u) when |R_ij| > l0, else 0, clamped to
//! T >= 0; the force on i is +T u, on j it is -T u.
//!
//! Dissipated power: with stretch x and rate x_dot, the thread does work
//! -T x_dot on the nodes while its elastic energy k x^2/2 changes by
//! k x x_dot, so it dissipates (T - k x) x_dot >= 0: c x_dot^2 when the
//! law holds and -k x x_dot (> 0, shortening) when the clamp cuts T to 0.

use crate::math::Vec3;
use crate::model::Segments;

/// Tension of one segment \[N\] and its dissipated power \[W\], from the end
/// separation `r_ij` \[m\] and relative velocity `v_ij` [m/s]; returns
/// `(T, u, power)` with `u` the unit vector from i to j (zero when slack).
#[inline]
pub fn kelvin_voigt(r_ij: Vec3, v_ij: Vec3, l0: f64, k: f64, c: f64) -> (f64, Vec3, f64) {
    let l2 = r_ij.norm_squared();
    if l2 <= l0 * l0 {
        return (0.0, Vec3::zeros(), 0.0);
    }
    let l = l2.sqrt();
    let u = r_ij * (1.0 / l); // one division, not three
    let x = l - l0;
    let x_dot = v_ij.dot(&u);
    let elastic = k * x;
    let t = (elastic + c * x_dot).max(0.0);
    (t, u, (t - elastic) * x_dot)
}

/// Elastic energy of one segment \[J\].
#[inline]
pub fn elastic_energy(r_ij: Vec3, l0: f64, k: f64) -> f64 {
    let x = r_ij.norm() - l0;
    if x > 0.0 { 0.5 * k * x * x } else { 0.0 }
}

/// Add every segment's tension force to `f` (per point), store each
/// tension in `tension`, return the total dissipated power \[W\].
pub fn apply(seg: &Segments, r: &[Vec3], v: &[Vec3], f: &mut [Vec3], tension: &mut [f64]) -> f64 {
    let mut power = 0.0;
    // one length for the three point arrays: one bounds check per end, not three
    let np = r.len();
    let (v, f) = (&v[..np], &mut f[..np]);
    let ends = seg.i.iter().zip(&seg.j);
    let laws = seg.l0_m.iter().zip(&seg.k_n_m).zip(&seg.c_n_s_m);
    for (((&i, &j), ((&l0, &k), &c)), t_out) in ends.zip(laws).zip(tension.iter_mut()) {
        let (i, j) = (i as usize, j as usize);
        let r_ij = r[j] - r[i];
        // slack segments (most of a folded net) stop here, before velocities are read
        if r_ij.norm_squared() <= l0 * l0 {
            *t_out = 0.0;
            continue;
        }
        let (t, u, p) = kelvin_voigt(r_ij, v[j] - v[i], l0, k, c);
        *t_out = t;
        if t > 0.0 {
            let ft = u * t;
            f[i] += ft;
            f[j] -= ft;
        }
        power += p;
    }
    power
}
