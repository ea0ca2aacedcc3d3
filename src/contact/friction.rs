//! Regularised Coulomb friction (paper eq. 12, SPEC section 3): with slip
//! speed v_t at the contact point (body rotation included) and threshold v_s,
//!   F_t = mu F_n                           when v_t >= v_s,
//!   F_t = mu F_n (v_t/v_s)(2 - v_t/v_s)    when v_t <  v_s,
//! opposite to the slip. It dissipates F_t v_t >= 0.
//!
//! Below v_s the law is stiff (slope 2 mu F_n / v_s), so verlet applies it
//! locally implicitly after each kick ([`implicit_slip`], backward Euler in
//! the friction term: the root of sigma1 + beta g(sigma1) = sigma0,
//! beta = c mu F_n / m); the implicit integrator carries its derivative
//! ([`crate::step::jacobian::contact_blocks`]). Why: docs/design.md,
//! "Friction and the integrators".

use crate::math::Vec3;

/// The bracket g(v_t) in [0, 1] of eq. 12: F_t = mu F_n g.
#[inline]
pub fn fade(v_t_m_s: f64, v_s_m_s: f64) -> f64 {
    if v_t_m_s >= v_s_m_s {
        1.0
    } else {
        let u = v_t_m_s / v_s_m_s;
        u * (2.0 - u)
    }
}

/// Friction force on the node \[N\] from its slip `slip_m_s` (node velocity
/// minus surface velocity, tangential part) [m/s], and the dissipated power \[W\].
#[inline]
pub fn force(slip_m_s: &Vec3, mu: f64, f_n: f64, v_s_m_s: f64) -> (Vec3, f64) {
    let v_t = slip_m_s.norm();
    if v_t == 0.0 || f_n <= 0.0 {
        return (Vec3::zeros(), 0.0);
    }
    let f_t = mu * f_n * fade(v_t, v_s_m_s);
    (slip_m_s * (-f_t / v_t), f_t * v_t)
}

/// Slip speed after a locally implicit kick: the root sigma1 in [0, sigma0]
/// of sigma1 + beta g(sigma1) = sigma0, beta = (kick length) mu F_n / m [m/s].
#[inline]
pub fn implicit_slip(sigma0_m_s: f64, beta_m_s: f64, v_s_m_s: f64) -> f64 {
    if sigma0_m_s <= 0.0 {
        return 0.0;
    }
    if sigma0_m_s >= v_s_m_s + beta_m_s {
        return sigma0_m_s - beta_m_s;
    }
    // (a/v_s) s^2 - (1 + 2a) s + sigma0 = 0 with a = beta/v_s, smaller root,
    // written without cancellation; the discriminant is >= 1 here
    let a = beta_m_s / v_s_m_s;
    let b = 1.0 + 2.0 * a;
    let disc = (b * b - 4.0 * a * sigma0_m_s / v_s_m_s).max(0.0);
    (2.0 * sigma0_m_s / (b + disc.sqrt())).min(sigma0_m_s)
}
