//! The Earth's shadow: the fraction of the Sun's disc a point sees, for a
//! spherical Earth and a spherical Sun (conical umbra and penumbra;
//! Montenbruck & Gill, "Satellite Orbits", 2000, section 3.4.2). With the
//! apparent radii a (Sun) and b (Earth) and their centres c apart as seen
//! from the point: lit for c >= a + b, umbra for c <= b - a, else the
//! overlap of two discs, nu = 1 - A / (pi a^2) with
//! A = a^2 acos(x/a) + b^2 acos((c - x)/b) - c y, x = (c^2 + a^2 - b^2)/(2c),
//! y = sqrt(a^2 - x^2).

use crate::math::Vec3;
use crate::orbit::R_EARTH;

/// Radius of the Sun \[m\] (IAU 2015 nominal).
pub const R_SUN_M: f64 = 695_700_000.0;

/// Fraction of sunlight in [0, 1] at position `r_eci_m` with the Sun at
/// `r_sun_eci_m` (both from the Earth's centre, ECI) \[m\].
pub fn sunlit_fraction(r_eci_m: &Vec3, r_sun_eci_m: &Vec3) -> f64 {
    // the day side: the shadow cones lie behind the Earth's centre
    if r_eci_m.dot(r_sun_eci_m) >= 0.0 {
        return 1.0;
    }
    let to_sun = r_sun_eci_m - r_eci_m;
    let (d_sun, d_earth) = (to_sun.norm(), r_eci_m.norm());
    let a = (R_SUN_M / d_sun).asin();
    let b = (R_EARTH / d_earth).min(1.0).asin();
    let c = ((-r_eci_m).dot(&to_sun) / (d_earth * d_sun))
        .clamp(-1.0, 1.0)
        .acos();
    if c >= a + b {
        return 1.0;
    }
    if c <= b - a {
        return 0.0;
    }
    let x = (c * c + a * a - b * b) / (2.0 * c);
    let y = (a * a - x * x).max(0.0).sqrt();
    let area = a * a * (x / a).clamp(-1.0, 1.0).acos()
        + b * b * ((c - x) / b).clamp(-1.0, 1.0).acos()
        - c * y;
    (1.0 - area / (std::f64::consts::PI * a * a)).clamp(0.0, 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::environment::sun::AU_M;

    /// Sunlit share of one circular orbit of radius `r` [m] whose plane
    /// holds the Sun direction (beta = 0), by sampling its anomaly.
    fn lit_share(r: f64) -> f64 {
        let sun = Vec3::new(AU_M, 0.0, 0.0);
        let n = 200_000;
        (0..n)
            .map(|k| {
                let u = std::f64::consts::TAU * (k as f64 + 0.5) / n as f64;
                sunlit_fraction(&Vec3::new(r * u.cos(), r * u.sin(), 0.0), &sun)
            })
            .sum::<f64>()
            / n as f64
    }

    #[test]
    fn eclipse_share_of_a_beta_zero_orbit_matches_the_cylinder_formula() {
        // cylindrical shadow: shadowed share asin(R / r) / pi of the orbit;
        // the cone's umbra and penumbra straddle the cylinder's edge
        for h in [300e3, 600e3, 2000e3] {
            let r = R_EARTH + h;
            let shadow = 1.0 - lit_share(r);
            let cylinder = (R_EARTH / r).asin() / std::f64::consts::PI;
            assert!(
                (shadow / cylinder - 1.0).abs() < 0.01,
                "h = {h} m: {shadow} vs {cylinder}"
            );
        }
    }

    #[test]
    fn fully_lit_behind_and_dark_in_the_axis_and_continuous_across_the_penumbra() {
        let sun = Vec3::new(AU_M, 0.0, 0.0);
        let r = R_EARTH + 600e3;
        assert_eq!(sunlit_fraction(&Vec3::new(r, 0.0, 0.0), &sun), 1.0);
        assert_eq!(sunlit_fraction(&Vec3::new(-r, 0.0, 0.0), &sun), 0.0);
        // walking out of the shadow across its edge, the light only grows
        let mut last = 0.0;
        for k in 0..=2000 {
            let y = R_EARTH * (0.98 + 0.04 * k as f64 / 2000.0);
            let nu = sunlit_fraction(&Vec3::new(-r, y, 0.0), &sun);
            assert!(
                nu >= last - 1e-12 && (0.0..=1.0).contains(&nu),
                "y {y}: {nu}"
            );
            last = nu;
        }
        assert_eq!(last, 1.0);
    }
}
