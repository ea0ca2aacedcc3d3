//! Two-body propagation by universal variables (Vallado, Algorithm 8),
//! valid for elliptic, parabolic and hyperbolic orbits. Accuracy against
//! the classical element solution (tests/orbit.rs): < 6e-7 m for e <= 0.7
//! over several periods; ~1e-14 relative beyond, where f and g cancel over
//! large transfer angles.

use crate::math::Vec3;

/// Below this |psi| the Stumpff functions use their series (0/0 otherwise).
const STUMPFF_SERIES_BELOW: f64 = 1e-6;
/// 1/a above -this is treated as parabolic: no hyperbolic starting value.
const PARABOLIC_ALPHA: f64 = 1e-12;
/// Newton on the universal anomaly stops at this relative change.
const CHI_TOLERANCE: f64 = 1e-15;
/// Newton iterations at most (it converges in a handful).
const MAX_NEWTON: usize = 100;

/// Stumpff functions c2(psi), c3(psi).
fn stumpff(psi: f64) -> (f64, f64) {
    if psi > STUMPFF_SERIES_BELOW {
        let s = psi.sqrt();
        ((1.0 - s.cos()) / psi, (s - s.sin()) / (s * psi))
    } else if psi < -STUMPFF_SERIES_BELOW {
        let s = (-psi).sqrt();
        ((1.0 - s.cosh()) / psi, (s.sinh() - s) / (s * -psi))
    } else {
        // series: avoids 0/0 near psi = 0
        (
            0.5 - psi / 24.0 + psi * psi / 720.0,
            1.0 / 6.0 - psi / 120.0 + psi * psi / 5040.0,
        )
    }
}

/// Vallado's starting value for a hyperbolic orbit (Algorithm 8): chi grows
/// like sqrt(-a) ln(t), so the elliptic guess sqrt(mu) dt alpha, or
/// sqrt(mu) dt / r0, overshoots by orders of magnitude on long spans and
/// Newton on cosh diverges. `None` near the parabola or when the log's
/// argument is not positive.
fn hyperbolic_guess(r0: f64, r_dot_v: f64, dt: f64, alpha: f64, mu: f64) -> Option<f64> {
    if alpha > -PARABOLIC_ALPHA {
        return None;
    }
    let a = 1.0 / alpha;
    let s = dt.signum();
    let arg = (-2.0 * mu * alpha * dt) / (r_dot_v + s * (-mu * a).sqrt() * (1.0 - r0 * alpha));
    let chi = s * (-a).sqrt() * arg.ln();
    (arg > 0.0 && chi.is_finite()).then_some(chi)
}

/// State after `dt` \[s\] on the Kepler orbit through (`r0_m`, `v0_m_s`).
pub fn propagate_kepler(r0_m: Vec3, v0_m_s: Vec3, dt_s: f64, mu: f64) -> (Vec3, Vec3) {
    KeplerOrbit::new(r0_m, v0_m_s, mu).state_after(dt_s)
}

/// The Kepler orbit through one state, with the terms that depend on that
/// state alone (|r0|, sqrt(mu), 1/a, the period) computed once: a reference
/// orbit is propagated from the same anchor at every force evaluation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KeplerOrbit {
    r0_m: Vec3,
    v0_m_s: Vec3,
    mu: f64,
    r0: f64,
    sqmu: f64,
    /// 1/a [1/m].
    alpha: f64,
    rv: f64,
    /// Orbital period \[s\] (elliptic only).
    period: f64,
}

impl KeplerOrbit {
    /// The orbit through (`r0_m` \[m\], `v0_m_s` [m/s]) for gravitational parameter `mu` [m^3/s^2].
    pub fn new(r0_m: Vec3, v0_m_s: Vec3, mu: f64) -> Self {
        let r0 = r0_m.norm();
        let sqmu = mu.sqrt();
        let alpha = 2.0 / r0 - v0_m_s.norm_squared() / mu; // 1/a
        let period = if alpha > 0.0 {
            2.0 * std::f64::consts::PI / (alpha.powf(1.5) * sqmu)
        } else {
            f64::INFINITY
        };
        Self {
            r0_m,
            v0_m_s,
            mu,
            r0,
            sqmu,
            alpha,
            rv: r0_m.dot(&v0_m_s) / sqmu,
            period,
        }
    }

    /// State after `dt_s` \[s\].
    pub fn state_after(&self, dt_s: f64) -> (Vec3, Vec3) {
        let (r0_m, v0_m_s, mu) = (self.r0_m, self.v0_m_s, self.mu);
        if dt_s == 0.0 {
            return (r0_m, v0_m_s);
        }
        let (r0, sqmu, alpha, rv) = (self.r0, self.sqmu, self.alpha, self.rv);
        let mut dt = dt_s;
        if alpha > 0.0 {
            // whole revolutions change nothing; keeps chi small
            let period = self.period;
            dt -= (dt / period).trunc() * period;
        }
        let mut chi = if alpha > 0.0 {
            sqmu * dt * alpha
        } else {
            hyperbolic_guess(r0, rv * sqmu, dt, alpha, mu).unwrap_or(sqmu * dt / r0)
        };
        let mut r = r0;
        let (mut c2, mut c3) = (0.5, 1.0 / 6.0);
        for _ in 0..MAX_NEWTON {
            let psi = chi * chi * alpha;
            (c2, c3) = stumpff(psi);
            r = chi * chi * c2 + rv * chi * (1.0 - psi * c3) + r0 * (1.0 - psi * c2);
            let f = sqmu * dt
                - chi * chi * chi * c3
                - rv * chi * chi * c2
                - r0 * chi * (1.0 - psi * c3);
            let d = f / r;
            chi += d;
            if d.abs() <= CHI_TOLERANCE * chi.abs().max(1.0) {
                let psi = chi * chi * alpha;
                (c2, c3) = stumpff(psi);
                r = chi * chi * c2 + rv * chi * (1.0 - psi * c3) + r0 * (1.0 - psi * c2);
                break;
            }
        }
        let psi = chi * chi * alpha;
        let f = 1.0 - chi * chi * c2 / r0;
        let g = dt - chi * chi * chi * c3 / sqmu;
        let gdot = 1.0 - chi * chi * c2 / r;
        let fdot = sqmu / (r * r0) * chi * (psi * c3 - 1.0);
        (f * r0_m + g * v0_m_s, fdot * r0_m + gdot * v0_m_s)
    }
}
