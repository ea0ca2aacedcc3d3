//! Atmospheric density for drag, two models a scene chooses between:
//! - `exponential`: Vallado's table (Fundamentals of Astrodynamics and
//!   Applications, 4th ed., table 8-4): in the band [h_0, h_next),
//!   rho = rho_0 exp(-(h - h_0) / H); no time, place or solar dependence;
//! - `nrlmsise00`: NRLMSISE-00 (Picone et al. 2002) through the
//!   `nrlmsise00` crate (bit-identical to the reference C), with the
//!   drivers F10.7, its 81-day mean and a daily Ap given by the scene.
//!   Evaluated at anchors on the reference orbit every [`ANCHOR_INTERVAL_S`]
//!   with its exact altitude derivative (dual numbers); between anchors ln
//!   rho and d ln rho / dh are interpolated linearly in time, so every
//!   element gets rho at its own altitude, the vertical gradient along a
//!   tether or net included (horizontal gradients, ~1000 km scales, are not).

use crate::math::Vec3;
use crate::orbit::Reference;
use crate::orbit::geodetic::latitude_altitude;
use crate::orbit::time::Epoch;
use num_dual::Dual64;

/// Vallado's table 8-4: base altitude \[km\], nominal density \[kg/m^3\],
/// scale height \[km\].
const EXPONENTIAL: [(f64, f64, f64); 28] = [
    (0.0, 1.225, 7.249),
    (25.0, 3.899e-2, 6.349),
    (30.0, 1.774e-2, 6.682),
    (40.0, 3.972e-3, 7.554),
    (50.0, 1.057e-3, 8.382),
    (60.0, 3.206e-4, 7.714),
    (70.0, 8.770e-5, 6.549),
    (80.0, 1.905e-5, 5.799),
    (90.0, 3.396e-6, 5.382),
    (100.0, 5.297e-7, 5.877),
    (110.0, 9.661e-8, 7.263),
    (120.0, 2.438e-8, 9.473),
    (130.0, 8.484e-9, 12.636),
    (140.0, 3.845e-9, 16.149),
    (150.0, 2.070e-9, 22.523),
    (180.0, 5.464e-10, 29.740),
    (200.0, 2.789e-10, 37.105),
    (250.0, 7.248e-11, 45.546),
    (300.0, 2.418e-11, 53.628),
    (350.0, 9.518e-12, 53.298),
    (400.0, 3.725e-12, 58.515),
    (450.0, 1.585e-12, 60.828),
    (500.0, 6.967e-13, 63.822),
    (600.0, 1.454e-13, 71.835),
    (700.0, 3.614e-14, 88.667),
    (800.0, 1.170e-14, 124.64),
    (900.0, 5.245e-15, 181.05),
    (1000.0, 3.019e-15, 268.00),
];

/// Interval between NRLMSISE-00 anchors on the reference orbit \[s\]: ln rho
/// varies along an orbit on its period's scale (~5800 s), so linear
/// interpolation over 30 s errs by about 1e-4 of ln rho.
pub const ANCHOR_INTERVAL_S: f64 = 30.0;

/// Density \[kg/m^3\] of Vallado's exponential table at geodetic altitude
/// `h_m` \[m\] (below 0: the sea-level band; above 1000 km: the last band).
pub fn exponential_density(h_m: f64) -> f64 {
    exponential_band(h_m).0
}

/// Vallado's density at `h_m` \[kg/m^3\] and its band's d ln rho / dh \[1/m\].
fn exponential_band(h_m: f64) -> (f64, f64) {
    let h_km = h_m * 1e-3;
    let k = EXPONENTIAL.iter().rposition(|b| b.0 <= h_km).unwrap_or(0);
    let (h0, rho0, scale) = EXPONENTIAL[k];
    (rho0 * (-(h_km - h0) / scale).exp(), -1e-3 / scale)
}

/// e^x, by its Taylor series where |x| < 1/64 (the density's change across
/// a tether or a net: the truncation is below 1e-19 relative), else `exp`.
#[inline]
fn exp_near_zero(x: f64) -> f64 {
    if x.abs() < 1.0 / 64.0 {
        let mut p = 1.0 / 5040.0;
        for c in [
            1.0 / 720.0,
            1.0 / 120.0,
            1.0 / 24.0,
            1.0 / 6.0,
            0.5,
            1.0,
            1.0,
        ] {
            p = p * x + c;
        }
        p
    } else {
        exp_far(x)
    }
}

/// `exp` out of line: inlined, the compiler would evaluate it on every
/// call and pick one of the two results.
#[cold]
#[inline(never)]
fn exp_far(x: f64) -> f64 {
    x.exp()
}

/// NRLMSISE-00 with fixed solar and geomagnetic drivers.
#[derive(Debug, Clone)]
pub struct Msis {
    model: nrlmsise00::Model,
    /// UTC at t = 0.
    pub epoch: Epoch,
    /// Daily F10.7 of the previous day \[sfu\].
    pub f107_sfu: f64,
    /// 81-day centred mean of F10.7 \[sfu\].
    pub f107_average_sfu: f64,
    /// Daily Ap index.
    pub ap: f64,
}

/// ln rho and its altitude derivative at one place and time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Anchor {
    /// Geodetic altitude \[m\].
    pub h_m: f64,
    /// ln of the density \[ln(kg/m^3)\].
    pub ln_rho: f64,
    /// d ln rho / dh \[1/m\].
    pub slope_per_m: f64,
}

impl Msis {
    /// The model with its drivers.
    pub fn new(epoch: Epoch, f107_sfu: f64, f107_average_sfu: f64, ap: f64) -> Self {
        Self {
            model: nrlmsise00::Model::new(),
            epoch,
            f107_sfu,
            f107_average_sfu,
            ap,
        }
    }

    /// Total mass density for drag (anomalous oxygen included, `gtd7d`)
    /// \[kg/m^3\] and its altitude derivative \[kg/m^4\] at geodetic latitude,
    /// longitude \[deg\] and altitude \[m\], `t_s` after the epoch.
    pub fn density(&self, t_s: f64, lat_deg: f64, lon_deg: f64, h_m: f64) -> (f64, f64) {
        let (doy, sec) = self.epoch.day_of_year_and_seconds(t_s);
        let lift = Dual64::from_re;
        let input = nrlmsise00::Input::consistent(
            doy,
            lift(sec),
            Dual64::new(h_m * 1e-3, 1e-3),
            lift(lat_deg),
            lift(lon_deg),
            lift(self.f107_average_sfu),
            lift(self.f107_sfu),
            nrlmsise00::MagneticActivity::Daily { ap: lift(self.ap) },
        );
        let rho = self.model.gtd7d(&input).total_mass;
        (rho.re, rho.eps)
    }

    /// The anchor at absolute ECI position `r_eci` \[m\], `t_s` after the epoch.
    pub fn anchor(&self, t_s: f64, r_eci: &Vec3) -> Anchor {
        let (lat, h_m) = latitude_altitude(r_eci);
        let lon = r_eci.y.atan2(r_eci.x) - self.epoch.earth_rotation_angle(t_s);
        let lon_deg = (lon.to_degrees() + 180.0).rem_euclid(360.0) - 180.0;
        let (rho, drho) = self.density(t_s, lat.to_degrees(), lon_deg, h_m);
        Anchor {
            h_m,
            ln_rho: rho.ln(),
            slope_per_m: drho / rho,
        }
    }
}

/// The density around the evaluation's reference point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Profile {
    /// Vallado's table at each altitude.
    Exponential,
    /// ln rho = `ln_rho` + `slope_per_m` (h - `h_m`).
    Local(Anchor),
}

impl Profile {
    /// Density \[kg/m^3\] at geodetic altitude `h_m` \[m\].
    #[inline]
    pub fn density(&self, h_m: f64) -> f64 {
        match self {
            Profile::Exponential => exponential_density(h_m),
            Profile::Local(a) => (a.ln_rho + a.slope_per_m * (h_m - a.h_m)).exp(),
        }
    }

    /// The profile about altitude `h_m` \[m\], for the many elements of one
    /// evaluation: exact for `Local`; for `Exponential` the band of `h_m`
    /// serves all of them (a smooth law where a tether crosses a band edge).
    pub fn near(&self, h_m: f64) -> NearProfile {
        let (rho_kg_m3, slope_per_m) = match self {
            Profile::Exponential => exponential_band(h_m),
            Profile::Local(a) => (self.density(h_m), a.slope_per_m),
        };
        NearProfile {
            h_m,
            rho_kg_m3,
            slope_per_m,
        }
    }
}

/// rho = `rho_kg_m3` exp(`slope_per_m` (h - `h_m`)) about one altitude, with the
/// exponential by series for the small arguments an evaluation meets.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NearProfile {
    /// Expansion altitude \[m\].
    pub h_m: f64,
    /// Density there \[kg/m^3\].
    pub rho_kg_m3: f64,
    /// d ln rho / dh \[1/m\].
    pub slope_per_m: f64,
}

impl NearProfile {
    /// Density \[kg/m^3\] at geodetic altitude `h_m` \[m\].
    #[inline]
    pub fn density(&self, h_m: f64) -> f64 {
        self.rho_kg_m3 * exp_near_zero(self.slope_per_m * (h_m - self.h_m))
    }
}

/// The two NRLMSISE-00 anchors around the last evaluation time, kept
/// because consecutive evaluations share them. Each is a pure function of
/// the reference orbit and its index, so the cache changes no number.
#[derive(Debug, Clone, Default)]
pub struct AnchorCache {
    anchors: Vec<(Reference, i64, Anchor)>,
}

impl AnchorCache {
    /// The profile at `t_s` \[s\]: the anchors at the grid times around it
    /// (on `reference`), interpolated linearly in time.
    pub fn profile(&mut self, msis: &Msis, reference: &Reference, t_s: f64) -> Profile {
        let x = t_s / ANCHOR_INTERVAL_S;
        let k = x.floor();
        let w = x - k;
        let a = self.anchor(msis, reference, k as i64);
        let b = self.anchor(msis, reference, k as i64 + 1);
        // both linear in h: blend them at a's altitude
        let ln_b_at_a = b.ln_rho + b.slope_per_m * (a.h_m - b.h_m);
        Profile::Local(Anchor {
            h_m: a.h_m,
            ln_rho: (1.0 - w) * a.ln_rho + w * ln_b_at_a,
            slope_per_m: (1.0 - w) * a.slope_per_m + w * b.slope_per_m,
        })
    }

    fn anchor(&mut self, msis: &Msis, reference: &Reference, k: i64) -> Anchor {
        if let Some(&(_, _, a)) = self
            .anchors
            .iter()
            .find(|(r, kk, _)| *kk == k && r == reference)
        {
            return a;
        }
        let t = k as f64 * ANCHOR_INTERVAL_S;
        let (r, _) = reference.state_at(t);
        let a = msis.anchor(t, &r);
        if self.anchors.len() >= 2 {
            self.anchors.remove(0);
        }
        self.anchors.push((*reference, k, a));
        a
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_series_is_the_exponential_and_the_near_profile_the_profile() {
        for k in -200..=200 {
            let x = k as f64 / 200.0 * 0.02;
            let want = x.exp();
            assert!((exp_near_zero(x) / want - 1.0).abs() < 4e-16, "{x}");
        }
        // within a band the expansion is the table; a Local profile exactly
        let near = Profile::Exponential.near(420e3);
        for h in [410e3, 419.9e3, 420e3, 420.1e3, 449e3] {
            let want = exponential_density(h);
            assert!((near.density(h) / want - 1.0).abs() < 1e-14, "{h}");
        }
        let local = Profile::Local(Anchor {
            h_m: 600e3,
            ln_rho: -30.0,
            slope_per_m: -1.0 / 70e3,
        });
        let near = local.near(600.05e3);
        for h in [599.9e3, 600e3, 600.2e3] {
            assert!(
                (near.density(h) / local.density(h) - 1.0).abs() < 1e-14,
                "{h}"
            );
        }
    }

    #[test]
    fn each_band_of_the_table_meets_the_next_one() {
        // the table is built so that a band's exponential reaches about the
        // next band's base density: a typed digit would break it
        for w in EXPONENTIAL.windows(2) {
            let ((h0, rho0, scale), (h1, rho1, _)) = (w[0], w[1]);
            let reached = rho0 * (-(h1 - h0) / scale).exp();
            assert!(
                (reached / rho1 - 1.0).abs() < 0.06,
                "{h0} km band reaches {reached:e} at {h1} km, the table says {rho1:e}"
            );
        }
        assert_eq!(exponential_density(400e3), 3.725e-12);
        // half a scale height up, still in the 400 km band
        let half = exponential_density((400.0 + 0.5 * 58.515) * 1e3) * 0.5f64.exp();
        assert!((half / 3.725e-12 - 1.0).abs() < 1e-12);
    }

    #[test]
    fn the_dual_derivative_is_the_density_slope() {
        let epoch = Epoch::parse("2022-03-20T15:33:00Z").unwrap();
        let msis = Msis::new(epoch, 150.0, 150.0, 15.0);
        let (rho, drho) = msis.density(100.0, 30.0, 10.0, 400e3);
        let d = 10.0;
        let up = msis.density(100.0, 30.0, 10.0, 400e3 + d).0;
        let down = msis.density(100.0, 30.0, 10.0, 400e3 - d).0;
        let fd = (up - down) / (2.0 * d);
        assert!((drho / fd - 1.0).abs() < 1e-6, "{drho:e} vs {fd:e}");
        // about one scale height of 60 km at 400 km
        let scale_km = -rho / drho * 1e-3;
        assert!((40.0..90.0).contains(&scale_km), "{scale_km} km");
    }
}
