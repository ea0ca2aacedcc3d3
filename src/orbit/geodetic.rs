//! Geodetic latitude and altitude over the WGS-84 ellipsoid, in closed form
//! (Heikkinen 1982, as given by Zhu 1993, "Conversion of Earth-centered
//! Earth-fixed coordinates to geodetic coordinates", IEEE Trans. AES 30).
//! Both depend on the distance from the polar axis and the height above the
//! equator only, so ECI and ECEF positions give the same values.

use super::Reference;
use crate::math::Vec3;

/// WGS-84 semi-major axis \[m\].
pub const WGS84_A_M: f64 = 6_378_137.0;
/// WGS-84 flattening.
pub const WGS84_F: f64 = 1.0 / 298.257_223_563;

/// Geodetic latitude \[rad\] and altitude above the ellipsoid \[m\] of a
/// position from the Earth's centre \[m\].
pub fn latitude_altitude(r_m: &Vec3) -> (f64, f64) {
    let a = WGS84_A_M;
    let b = a * (1.0 - WGS84_F);
    let e2 = WGS84_F * (2.0 - WGS84_F);
    let ep2 = (a * a - b * b) / (b * b);
    let p = (r_m.x * r_m.x + r_m.y * r_m.y).sqrt();
    let z = r_m.z;
    let f = 54.0 * b * b * z * z;
    let g = p * p + (1.0 - e2) * z * z - e2 * (a * a - b * b);
    let c = e2 * e2 * f * p * p / (g * g * g);
    let s = (1.0 + c + (c * c + 2.0 * c).sqrt()).cbrt();
    let k = s + 1.0 + 1.0 / s;
    let pp = f / (3.0 * k * k * g * g);
    let q = (1.0 + 2.0 * e2 * e2 * pp).sqrt();
    let r0 = -pp * e2 * p / (1.0 + q)
        + (0.5 * a * a * (1.0 + 1.0 / q)
            - pp * (1.0 - e2) * z * z / (q * (1.0 + q))
            - 0.5 * pp * p * p)
            .max(0.0)
            .sqrt();
    let u = ((p - e2 * r0).powi(2) + z * z).sqrt();
    let v = ((p - e2 * r0).powi(2) + (1.0 - e2) * z * z).sqrt();
    let z0 = b * b * z / (a * v);
    let h = u * (1.0 - b * b / (a * v));
    ((z + ep2 * z0).atan2(p), h)
}

/// Geodetic altitude near one point, to second order in the offset: the
/// point's exact altitude h_0 and geodetic normal n, then
/// h(d) = h_0 + n.d + (|d|^2 - (n.d)^2) / (2 |r_0|). The curvature term
/// takes a sphere of radius |r_0| for the ellipsoid (within 0.7%), so
/// within 10 km of the point the altitude errs by under 5 cm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LocalAltitude {
    h0_m: f64,
    /// Geodetic up at the point, ECI axes.
    normal_eci: Vec3,
    /// 1 / (2 |r_0|) \[1/m\].
    inv_2r_per_m: f64,
}

impl LocalAltitude {
    /// The expansion about `r0_m` (from the Earth's centre) \[m\].
    pub fn at(r0_m: &Vec3) -> Self {
        let (lat, h0_m) = latitude_altitude(r0_m);
        let p = (r0_m.x * r0_m.x + r0_m.y * r0_m.y).sqrt();
        let (cx, cy) = if p > 0.0 {
            (r0_m.x / p, r0_m.y / p)
        } else {
            (1.0, 0.0)
        };
        Self {
            h0_m,
            normal_eci: Vec3::new(lat.cos() * cx, lat.cos() * cy, lat.sin()),
            inv_2r_per_m: 0.5 / r0_m.norm(),
        }
    }

    /// Altitude \[m\] of the point at offset `d_m` from the expansion point \[m\].
    #[inline]
    pub fn altitude(&self, d_m: &Vec3) -> f64 {
        let up = self.normal_eci.dot(d_m);
        self.h0_m + up + (d_m.norm_squared() - up * up) * self.inv_2r_per_m
    }
}

/// Spacing of the expansion points [`AltitudeCache`] takes on the
/// reference orbit \[s\]: at 8 km/s the reference stays within 400 m of
/// the last one, where the expansion errs by under 1 mm.
pub const ALTITUDE_INTERVAL_S: f64 = 0.05;

/// [`LocalAltitude`] about the reference orbit's position at the grid
/// times k [`ALTITUDE_INTERVAL_S`], the last one kept: one closed-form
/// conversion per grid point instead of one per force evaluation. A pure
/// function of the reference and the time, so it changes no number
/// between runs or across a saved and restored state.
#[derive(Debug, Clone, Default)]
pub struct AltitudeCache {
    last: Option<(Reference, i64, Vec3, LocalAltitude)>,
}

impl AltitudeCache {
    /// The expansion for time `t_s` \[s\] with the reference at `ref_r_m`
    /// \[m\], and the offset of `ref_r_m` from its expansion point \[m\]:
    /// a point at `ref_r_m + d` has the altitude `altitude(shift + d)`.
    pub fn around(
        &mut self,
        reference: &Reference,
        t_s: f64,
        ref_r_m: &Vec3,
    ) -> (LocalAltitude, Vec3) {
        let k = (t_s / ALTITUDE_INTERVAL_S).floor() as i64;
        let (r0, local) = match &self.last {
            Some((r, kk, r0, local)) if *kk == k && r == reference => (*r0, *local),
            _ => {
                let (r0, _) = reference.state_at(k as f64 * ALTITUDE_INTERVAL_S);
                let local = LocalAltitude::at(&r0);
                self.last = Some((*reference, k, r0, local));
                (r0, local)
            }
        };
        (local, ref_r_m - r0)
    }
}

/// Position from the Earth's centre \[m\] at geodetic latitude `lat` \[rad\],
/// longitude `lon` \[rad\] and altitude `h_m` \[m\] (the forward map).
pub fn position(lat: f64, lon: f64, h_m: f64) -> Vec3 {
    let e2 = WGS84_F * (2.0 - WGS84_F);
    let n = WGS84_A_M / (1.0 - e2 * lat.sin().powi(2)).sqrt();
    Vec3::new(
        (n + h_m) * lat.cos() * lon.cos(),
        (n + h_m) * lat.cos() * lon.sin(),
        (n * (1.0 - e2) + h_m) * lat.sin(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_inverse_undoes_the_forward_map_from_the_ground_to_geostationary() {
        for lat_deg in [
            -90.0, -89.9, -63.0, -30.0, 0.0, 1e-6, 12.5, 45.0, 80.0, 89.999, 90.0,
        ] {
            for h in [0.0, 1.0, 120e3, 600e3, 2000e3, 35_786e3] {
                let lat = f64::to_radians(lat_deg);
                let r = position(lat, 0.7, h);
                let (lat2, h2) = latitude_altitude(&r);
                assert!(
                    (h2 - h).abs() < 1e-6 * (1.0 + h / 1e6),
                    "lat {lat_deg}, h {h}: {h2}"
                );
                assert!((lat2 - lat).abs() < 1e-12, "lat {lat_deg}, h {h}: {lat2}");
            }
        }
    }

    #[test]
    fn the_local_expansion_stays_within_5_cm_over_10_km() {
        for lat_deg in [0.0, 30.0, 60.0, 89.0] {
            let r0 = position(f64::to_radians(lat_deg), 1.1, 600e3);
            let local = LocalAltitude::at(&r0);
            for d in [
                Vec3::new(10e3, 0.0, 0.0),
                Vec3::new(0.0, -7e3, 7e3),
                Vec3::new(3e3, 4e3, -8e3),
                Vec3::new(100.0, -50.0, 20.0),
            ] {
                let exact = latitude_altitude(&(r0 + d)).1;
                let err = (local.altitude(&d) - exact).abs();
                let bound = if d.norm() < 1e3 { 1e-4 } else { 0.05 };
                assert!(err < bound, "lat {lat_deg}, d {d:?}: {err} m");
            }
        }
    }

    #[test]
    fn the_cache_gives_every_point_near_the_reference_its_altitude_to_1_mm() {
        // a polar 600 km orbit: the expansion point lags the reference by
        // up to 0.05 s (380 m); points 100 m around it
        let r = WGS84_A_M + 600e3;
        let v = (crate::orbit::MU_EARTH / r).sqrt();
        let reference = Reference {
            t_anchor_s: 0.0,
            r_eci_m: Vec3::new(r, 0.0, 0.0),
            v_eci_m_s: Vec3::new(0.0, 0.0, v),
            mu_m3_s2: crate::orbit::MU_EARTH,
        };
        let mut cache = AltitudeCache::default();
        for k in 0..400 {
            let t = k as f64 * 0.0137 + 500.0;
            let (ref_r, _) = reference.state_at(t);
            let (local, shift) = cache.around(&reference, t, &ref_r);
            for d in [
                Vec3::zeros(),
                Vec3::new(100.0, -30.0, 60.0),
                Vec3::new(-80.0, 90.0, -20.0),
            ] {
                let exact = latitude_altitude(&(ref_r + d)).1;
                let err = (local.altitude(&(shift + d)) - exact).abs();
                assert!(err < 1e-3, "t {t}, d {d:?}: {err} m");
            }
        }
    }

    #[test]
    fn the_equator_and_the_poles_are_at_the_semi_axes() {
        let b = WGS84_A_M * (1.0 - WGS84_F);
        assert!(latitude_altitude(&Vec3::new(WGS84_A_M + 600e3, 0.0, 0.0)).1 - 600e3 < 1e-8);
        let (lat, h) = latitude_altitude(&Vec3::new(0.0, 0.0, b + 600e3));
        assert!((h - 600e3).abs() < 1e-6 && (lat - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    }
}
