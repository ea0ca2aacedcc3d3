//! The Sun's direction and distance: the Astronomical Almanac's
//! low-precision formulae (section C, "Sun, low precision"), about 0.01 deg
//! in direction and 1e-4 AU in distance from 1950 to 2050. With n days
//! since J2000.0: mean longitude L = 280.460 + 0.9856474 n, mean anomaly
//! g = 357.528 + 0.9856003 n (deg), ecliptic longitude
//! lambda = L + 1.915 sin g + 0.020 sin 2g, distance
//! R = 1.00014 - 0.01671 cos g - 0.00014 cos 2g AU. lambda is referred to
//! the equinox of date; the ECI direction refers it to J2000 by removing
//! the general precession in longitude (50.29 arcsec per year), on the
//! J2000 ecliptic (obliquity 23.4393 deg).

use crate::math::Vec3;

/// The astronomical unit \[m\] (IAU 2012).
pub const AU_M: f64 = 149_597_870_700.0;
/// Mean obliquity of the ecliptic at J2000 \[deg\].
const OBLIQUITY_J2000_DEG: f64 = 23.439_291;
/// General precession in longitude \[deg per day\] (50.29 arcsec per Julian year).
const PRECESSION_DEG_DAY: f64 = 50.29 / 3600.0 / 365.25;

/// Ecliptic longitude of the Sun, equinox of date \[deg, in [0, 360)\], and
/// its distance \[AU\], `n` days after J2000.0.
pub fn ecliptic_of_date(n: f64) -> (f64, f64) {
    let l = 280.460 + 0.985_647_4 * n;
    let g = (357.528 + 0.985_600_3 * n).to_radians();
    let lambda = l + 1.915 * g.sin() + 0.020 * (2.0 * g).sin();
    let r_au = 1.000_14 - 0.016_71 * g.cos() - 0.000_14 * (2.0 * g).cos();
    (lambda.rem_euclid(360.0), r_au)
}

/// Position of the Sun from the Earth's centre, ECI (J2000 axes) \[m\], `n`
/// days after J2000.0.
pub fn position_eci(n: f64) -> Vec3 {
    let (lambda_date, r_au) = ecliptic_of_date(n);
    let lambda = (lambda_date - PRECESSION_DEG_DAY * n).to_radians();
    let eps = OBLIQUITY_J2000_DEG.to_radians();
    r_au * AU_M
        * Vec3::new(
            lambda.cos(),
            eps.cos() * lambda.sin(),
            eps.sin() * lambda.sin(),
        )
}

/// Spacing of the ephemeris points [`SunCache`] interpolates \[s\]: the
/// Sun's path turns at 2e-7 rad/s, so a chord of 600 s strays from it by
/// (2e-7 x 600)^2 / 8 = 2e-9 of the distance, far inside the formulae's
/// 0.01 deg (2e-4 rad).
pub const SUN_INTERVAL_S: f64 = 600.0;

/// [`position_eci`] at times on a grid of [`SUN_INTERVAL_S`] from t = 0,
/// interpolated linearly in time: one ephemeris per grid point instead of
/// one per force evaluation. A pure function of the time (the cache only
/// keeps the last interval), so it changes no number between runs.
#[derive(Debug, Clone, Default)]
pub struct SunCache {
    /// Epoch \[days after J2000\], grid index, and the Sun at both ends.
    interval: Option<(f64, i64, Vec3, Vec3)>,
}

impl SunCache {
    /// The Sun from the Earth's centre, ECI \[m\], at `t_s` \[s\] after the
    /// epoch, which is `epoch_days` after J2000.0.
    pub fn position_at(&mut self, epoch_days: f64, t_s: f64) -> Vec3 {
        let x = t_s / SUN_INTERVAL_S;
        let k = x.floor();
        let (a, b) = match self.interval {
            Some((e, kk, a, b)) if kk == k as i64 && e == epoch_days => (a, b),
            _ => {
                let day = |k: f64| epoch_days + k * SUN_INTERVAL_S / 86_400.0;
                let (a, b) = (position_eci(day(k)), position_eci(day(k + 1.0)));
                self.interval = Some((epoch_days, k as i64, a, b));
                (a, b)
            }
        };
        let w = x - k;
        a * (1.0 - w) + b * w
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::orbit::time::Epoch;

    #[test]
    fn the_cache_follows_the_ephemeris_to_2e_9_of_the_distance() {
        let n0 = n_at("2022-03-20T15:33:00Z");
        let mut cache = SunCache::default();
        for k in 0..500 {
            let t = k as f64 * 173.3;
            let want = position_eci(n0 + t / 86_400.0);
            let got = cache.position_at(n0, t);
            assert!((got - want).norm() < 2.5e-9 * want.norm(), "{t}");
        }
        // on the grid it is the ephemeris itself
        assert_eq!(
            cache.position_at(n0, 1200.0),
            position_eci(n0 + 1200.0 / 86_400.0)
        );
    }

    fn n_at(utc: &str) -> f64 {
        Epoch::parse(utc).unwrap().days_since_j2000(0.0)
    }

    /// Angle between two longitudes [deg], wrapped.
    fn off(a: f64, b: f64) -> f64 {
        ((a - b + 180.0).rem_euclid(360.0) - 180.0).abs()
    }

    #[test]
    fn equinoxes_and_solstices_of_2022_fall_at_their_longitudes() {
        // USNO: 2022 equinoxes and solstices, to the minute (a minute moves
        // the Sun by 0.0007 deg)
        for (utc, want) in [
            ("2022-03-20T15:33:00Z", 0.0),
            ("2022-06-21T09:14:00Z", 90.0),
            ("2022-09-23T01:04:00Z", 180.0),
            ("2022-12-21T21:48:00Z", 270.0),
        ] {
            let (lambda, _) = ecliptic_of_date(n_at(utc));
            assert!(off(lambda, want) < 0.01, "{utc}: {lambda} deg");
        }
    }

    #[test]
    fn perihelion_and_aphelion_distances_of_2022() {
        // USNO: perihelion 2022-01-04 06:55 UTC at 0.983336 AU, aphelion
        // 2022-07-04 07:11 UTC at 1.016729 AU
        let (_, peri) = ecliptic_of_date(n_at("2022-01-04T06:55:00Z"));
        let (_, aph) = ecliptic_of_date(n_at("2022-07-04T07:11:00Z"));
        assert!((peri - 0.983336).abs() < 1e-4, "{peri}");
        assert!((aph - 1.016729).abs() < 1e-4, "{aph}");
    }

    #[test]
    fn eci_direction_is_on_the_ecliptic_and_near_the_equinox_in_march() {
        let n = n_at("2022-03-20T15:33:00Z");
        let s = position_eci(n).normalize();
        // ecliptic pole (J2000) is normal to the Sun's direction
        let eps = OBLIQUITY_J2000_DEG.to_radians();
        let pole = Vec3::new(0.0, -eps.sin(), eps.cos());
        assert!(s.dot(&pole).abs() < 1e-12);
        // J2000 ecliptic longitude: the equinox of date lies 22.2 years of
        // precession (50.29 arcsec a year: 0.310 deg) west of J2000's
        let y_ecl = s.y * eps.cos() + s.z * eps.sin();
        let lon = y_ecl.atan2(s.x).to_degrees();
        assert!((lon + 0.310).abs() < 0.01, "{lon}");
    }
}
