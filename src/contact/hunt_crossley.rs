//! Normal contact law (paper eq. 6-10, SPEC section 3): Hunt-Crossley with
//! the Hertz exponent n = 1.5,
//!   F_n = k_c x^1.5 + lambda x^1.5 x_dot,  clamped F_n >= 0 (never pulls),
//!   lambda = 1.5 alpha k_c  (eq. 7; restitution e ~ 1 - alpha v, eq. 8),
//! with x the penetration depth and x_dot its rate (> 0 approaching).
//! Hertz sphere-plane stiffness (eq. 9-10, Johnson 1987):
//!   k_c = 4/(3 pi) sqrt(r) / (h_1 + h_2),  h_i = (1 - nu_i^2)/(pi E_i),
//! i.e. k_c = (4/3) E* sqrt(r) with 1/E* = sum (1 - nu_i^2)/E_i.
//!
//! Energy: the elastic part stores k_c x^2.5 / 2.5; the rest of the work is
//! dissipated at the rate (F_n - k_c x^1.5) x_dot >= 0: lambda x^1.5 x_dot^2
//! when the law holds, -k_c x^1.5 x_dot (> 0, separating) when the clamp
//! cuts F_n to zero.

/// Hysteresis factor lambda = 1.5 alpha k_c [N s/m^2.5] (eq. 7) from alpha
/// [s/m] and k_c [N/m^1.5].
#[inline]
pub fn lambda(alpha_s_m: f64, k_c: f64) -> f64 {
    1.5 * alpha_s_m * k_c
}

/// Hertz stiffness [N/m^1.5] of a sphere of radius `r_m` on a flat (eq. 9-10).
pub fn hertz_stiffness(r_m: f64, e1_pa: f64, nu1: f64, e2_pa: f64, nu2: f64) -> f64 {
    let pi = std::f64::consts::PI;
    let h = |e: f64, nu: f64| (1.0 - nu * nu) / (pi * e);
    4.0 / (3.0 * pi) * r_m.sqrt() / (h(e1_pa, nu1) + h(e2_pa, nu2))
}

/// Normal force magnitude F_n >= 0 \[N\] and dissipated power \[W\] at depth
/// `x_m` and rate `x_dot_m_s`; zero for x <= 0 (checked before the power).
#[inline]
pub fn normal_force(x_m: f64, x_dot_m_s: f64, k_c: f64, lambda: f64) -> (f64, f64) {
    if x_m <= 0.0 {
        return (0.0, 0.0);
    }
    let x15 = x_m * x_m.sqrt();
    let elastic = k_c * x15;
    let f = (elastic + lambda * x15 * x_dot_m_s).max(0.0);
    (f, (f - elastic) * x_dot_m_s)
}

/// Elastic energy k_c x^2.5 / 2.5 \[J\] stored at depth `x_m` (0 when x <= 0).
#[inline]
pub fn elastic_energy(x_m: f64, k_c: f64) -> f64 {
    if x_m <= 0.0 {
        0.0
    } else {
        k_c * x_m * x_m * x_m.sqrt() / 2.5
    }
}

/// Normal stiffness dF_n/dx = 1.5 x^0.5 (k_c + lambda x_dot) [N/m] and
/// damping dF_n/dx_dot = lambda x^1.5 [N s/m]: both for the implicit
/// scheme's Jacobian, the stiffness for verlet's step bound (verlet kicks
/// the damping implicitly, [`super::kick`]).
#[inline]
pub fn tangent(x_m: f64, x_dot_abs_m_s: f64, k_c: f64, lambda: f64) -> (f64, f64) {
    if x_m <= 0.0 {
        return (0.0, 0.0);
    }
    let s = x_m.sqrt();
    (1.5 * s * (k_c + lambda * x_dot_abs_m_s), lambda * x_m * s)
}
