//! The environment models against published truth: NRLMSISE-00's own check
//! table, and the anchors of the atmosphere at their place and time.

use tethernet::environment::atmosphere::Msis;
use tethernet::math::Vec3;
use tethernet::orbit::geodetic;
use tethernet::orbit::time::Epoch;

/// The NRLMSISE-00 distribution's test output (DOCUMENTATION, section 7,
/// C release 2007): cases varying one input from day 172, 29000 s UT,
/// 400 km, 60 N, 70 W, 16 h local solar time, F10.7 = F10.7A = 150, Ap = 4.
/// (day, UT s, altitude km, lat deg, lon deg, LST h, F10.7A, F10.7, Ap,
/// total mass g/cm^3, exospheric K, local K), 7 significant digits.
type Case = (i32, f64, f64, f64, f64, f64, f64, f64, f64, f64, f64, f64);

#[rustfmt::skip]
const CASES: [Case; 15] = [
    (172, 29000.0, 400.0, 60.0, -70.0, 16.0, 150.0, 150.0, 4.0, 4.074714e-15, 1.250540e3, 1.241416e3),
    (81, 29000.0, 400.0, 60.0, -70.0, 16.0, 150.0, 150.0, 4.0, 5.001846e-15, 1.166754e3, 1.161710e3),
    (172, 75000.0, 1000.0, 60.0, -70.0, 16.0, 150.0, 150.0, 4.0, 2.756772e-18, 1.239892e3, 1.239891e3),
    (172, 29000.0, 100.0, 60.0, -70.0, 16.0, 150.0, 150.0, 4.0, 3.584426e-10, 1.027318e3, 2.068878e2),
    (172, 29000.0, 400.0, 0.0, -70.0, 16.0, 150.0, 150.0, 4.0, 4.809630e-15, 1.212396e3, 1.208135e3),
    (172, 29000.0, 400.0, 60.0, 0.0, 16.0, 150.0, 150.0, 4.0, 4.355866e-15, 1.220146e3, 1.212712e3),
    (172, 29000.0, 400.0, 60.0, -70.0, 4.0, 150.0, 150.0, 4.0, 2.470651e-15, 1.116385e3, 1.112999e3),
    (172, 29000.0, 400.0, 60.0, -70.0, 16.0, 70.0, 150.0, 4.0, 1.571889e-15, 1.031247e3, 1.024848e3),
    (172, 29000.0, 400.0, 60.0, -70.0, 16.0, 150.0, 180.0, 4.0, 4.564420e-15, 1.306052e3, 1.293374e3),
    (172, 29000.0, 400.0, 60.0, -70.0, 16.0, 150.0, 150.0, 40.0, 4.974543e-15, 1.361868e3, 1.347389e3),
    (172, 29000.0, 0.0, 60.0, -70.0, 16.0, 150.0, 150.0, 4.0, 1.261066e-3, 1.027318e3, 2.814648e2),
    (172, 29000.0, 10.0, 60.0, -70.0, 16.0, 150.0, 150.0, 4.0, 4.059139e-4, 1.027318e3, 2.274180e2),
    (172, 29000.0, 30.0, 60.0, -70.0, 16.0, 150.0, 150.0, 4.0, 1.950822e-5, 1.027318e3, 2.374389e2),
    (172, 29000.0, 50.0, 60.0, -70.0, 16.0, 150.0, 150.0, 4.0, 1.294709e-6, 1.027318e3, 2.795551e2),
    (172, 29000.0, 70.0, 60.0, -70.0, 16.0, 150.0, 150.0, 4.0, 1.147668e-7, 1.027318e3, 2.190732e2),
];

/// Half a unit in the 7th significant digit, relative.
const PRINTED: f64 = 5.5e-7;

#[test]
fn nrlmsise00_reproduces_its_published_check_table() {
    let model = nrlmsise00::Model::new();
    for (k, c) in CASES.iter().enumerate() {
        let input = nrlmsise00::Input {
            day_of_year: c.0,
            seconds_of_day: c.1,
            altitude_km: c.2,
            latitude_deg: c.3,
            longitude_deg: c.4,
            local_solar_time_h: c.5,
            f107_average: c.6,
            f107: c.7,
            magnetic: nrlmsise00::MagneticActivity::Daily { ap: c.8 },
        };
        // the table's total is gtd7's (anomalous oxygen left out), in g/cm^3
        let out = model.gtd7(&input);
        let rho_g_cm3 = out.total_mass * 1e-3;
        for (what, got, want) in [
            ("density", rho_g_cm3, c.9),
            ("exospheric temperature", out.exospheric_temperature, c.10),
            ("temperature", out.temperature, c.11),
        ] {
            assert!(
                (got / want - 1.0).abs() < PRINTED,
                "case {k}: {what} {got:e}, published {want:e}"
            );
        }
    }
}

#[test]
fn an_anchor_reads_the_model_at_its_own_place_and_time() {
    // a point 400 km over 35 N, 20 E (geodetic) at 2022-03-20 15:33 UTC + 600 s:
    // the ECI position turns the Earth-fixed one by the Earth rotation angle
    let epoch = Epoch::parse("2022-03-20T15:33:00Z").unwrap();
    let msis = Msis::new(epoch, 120.0, 135.0, 12.0);
    let t = 600.0;
    let (lat, lon, h) = (35f64.to_radians(), 20f64.to_radians(), 400e3);
    let r_ecef = geodetic::position(lat, lon, h);
    let era = epoch.earth_rotation_angle(t);
    let r_eci = Vec3::new(
        era.cos() * r_ecef.x - era.sin() * r_ecef.y,
        era.sin() * r_ecef.x + era.cos() * r_ecef.y,
        r_ecef.z,
    );
    let anchor = msis.anchor(t, &r_eci);
    // day 79 of 2022, 15:43 UTC, local solar time 15:43 + 20 deg / 15
    let input = nrlmsise00::Input {
        day_of_year: 79,
        seconds_of_day: 15.0 * 3600.0 + 43.0 * 60.0,
        altitude_km: 400.0,
        latitude_deg: 35.0,
        longitude_deg: 20.0,
        local_solar_time_h: 15.0 + 43.0 / 60.0 + 20.0 / 15.0,
        f107_average: 135.0,
        f107: 120.0,
        magnetic: nrlmsise00::MagneticActivity::Daily { ap: 12.0 },
    };
    let want = nrlmsise00::Model::new().gtd7d(&input).total_mass;
    assert!((anchor.h_m - h).abs() < 1e-6, "{}", anchor.h_m);
    assert!(
        (anchor.ln_rho.exp() / want - 1.0).abs() < 1e-9,
        "{:e} vs {want:e}",
        anchor.ln_rho.exp()
    );
}
