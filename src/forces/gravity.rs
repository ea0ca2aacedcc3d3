//! Earth gravity on offsets from the reference orbit.
//!
//! Point mass, without cancellation (Battin's f(q), Encke's method): with
//! r = R + d, q = d.(2R + d)/R^2 and (1+q)^(3/2) - 1 = q (3 + 3q + q^2) /
//! (1 + (1+q)^(3/2)),
//! g(r) - g(R) = -mu/r^3 [d - ((1+q)^(3/2) - 1) R].
//! J2 (Vallado eq. 8-30) at the absolute position r.

use crate::math::Vec3;
use crate::orbit::{J2_EARTH, R_EARTH};

/// Point-mass gravity at `r_ref + d` minus gravity at `r_ref` [m/s^2].
#[inline]
pub fn point_mass_difference(r_ref: &Vec3, d: &Vec3, mu: f64) -> Vec3 {
    PointMassField::new(r_ref, mu).difference(d)
}

/// [`point_mass_difference`] about one reference position, its terms
/// computed once for all points (same operations, same results).
#[derive(Debug, Clone, Copy)]
pub struct PointMassField {
    r_ref: Vec3,
    two_r_ref: Vec3,
    rr2: f64,
    rr: f64,
    mu: f64,
}

impl PointMassField {
    /// The field about the reference position `r_ref` \[m\] for gravitational parameter `mu` [m^3/s^2].
    pub fn new(r_ref: &Vec3, mu: f64) -> Self {
        let rr2 = r_ref.norm_squared();
        Self {
            r_ref: *r_ref,
            two_r_ref: 2.0 * r_ref,
            rr2,
            rr: rr2.sqrt(),
            mu,
        }
    }

    /// Gravity at `r_ref + d` minus gravity at `r_ref` [m/s^2].
    #[inline]
    pub fn difference(&self, d: &Vec3) -> Vec3 {
        let q = d.dot(&(self.two_r_ref + d)) / self.rr2;
        let a = 1.0 + q;
        let s = a * a.sqrt(); // (1+q)^(3/2); powf costs ~10x in this hot loop
        let fq = q * (3.0 + 3.0 * q + q * q) / (1.0 + s);
        let r3 = s * self.rr2 * self.rr; // |r|^3 = (1+q)^(3/2) |R|^3
        -(self.mu / r3) * (d - fq * self.r_ref)
    }

    /// `f[i] += mass[i] * difference(d[i])` for every point. In blocks:
    /// the scalar factors (the divisions and square roots, the cost) first,
    /// in a loop the compiler vectorises, then the forces; correctly rounded
    /// either way, so the same bits as [`Self::difference`].
    pub fn add_forces(&self, d: &[Vec3], mass: &[f64], f: &mut [Vec3]) {
        const BLOCK: usize = 32;
        let blocks = f
            .chunks_mut(BLOCK)
            .zip(d.chunks(BLOCK))
            .zip(mass.chunks(BLOCK));
        for ((f, d), m) in blocks {
            let len = d.len();
            // k: d.(2R + d), then -mu/r^3
            let mut k = [0.0; BLOCK];
            let mut fq = [0.0; BLOCK];
            for (k, d) in k.iter_mut().zip(d) {
                *k = d.dot(&(self.two_r_ref + d));
            }
            for (k, fq) in k[..len].iter_mut().zip(&mut fq[..len]) {
                let q = *k / self.rr2;
                let a = 1.0 + q;
                let s = a * a.sqrt();
                *fq = q * (3.0 + 3.0 * q + q * q) / (1.0 + s);
                *k = -(self.mu / (s * self.rr2 * self.rr));
            }
            for ((((f, d), m), k), fq) in f.iter_mut().zip(d).zip(m).zip(&k).zip(&fq) {
                *f += *m * (*k * (d - *fq * self.r_ref));
            }
        }
    }
}

/// Point-mass gravity at absolute position `r` [m/s^2].
#[inline]
pub fn point_mass(r: &Vec3, mu: f64) -> Vec3 {
    let n = r.norm();
    -(mu / (n * n * n)) * r
}

/// J2 acceleration at absolute ECI position `r` [m/s^2].
#[inline]
pub fn j2(r: &Vec3, mu: f64) -> Vec3 {
    let r2 = r.norm_squared();
    let rn = r2.sqrt();
    let z2 = r.z * r.z / r2;
    let k = -1.5 * J2_EARTH * mu * R_EARTH * R_EARTH / (r2 * r2 * rn);
    Vec3::new(
        k * r.x * (1.0 - 5.0 * z2),
        k * r.y * (1.0 - 5.0 * z2),
        k * r.z * (3.0 - 5.0 * z2),
    )
}

/// Potential energy per unit mass of point-mass gravity plus J2 (when `with_j2`) [J/kg].
pub fn potential(r: &Vec3, mu: f64, with_j2: bool) -> f64 {
    let rn = r.norm();
    let mut u = -mu / rn;
    if with_j2 {
        let s = r.z / rn;
        u += mu * J2_EARTH * R_EARTH * R_EARTH / (rn * rn * rn) * 0.5 * (3.0 * s * s - 1.0);
    }
    u
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blocked_forces_are_the_pointwise_bits() {
        let r_ref = Vec3::new(6.9e6, -1.2e5, 3.4e5);
        let field = PointMassField::new(&r_ref, 3.986004418e14);
        // 70 points: two full blocks and a remainder
        let d: Vec<Vec3> = (0..70)
            .map(|k| {
                let k = k as f64;
                Vec3::new(0.37 * k - 9.0, (1.3 * k).sin() * 40.0, -0.11 * k * k)
            })
            .collect();
        let mass: Vec<f64> = (0..70).map(|k| 0.01 + 0.003 * k as f64).collect();
        let mut f = vec![Vec3::new(1.0, -2.0, 0.5); 70];
        field.add_forces(&d, &mass, &mut f);
        for k in 0..70 {
            let want = Vec3::new(1.0, -2.0, 0.5) + mass[k] * field.difference(&d[k]);
            assert_eq!(f[k], want, "point {k}");
        }
    }
}
