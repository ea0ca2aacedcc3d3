//! Solar radiation pressure through the whole step: the ephemeris, the
//! shadow and the force on a body, against geometry and P A C_r / m.

use tethernet::environment::{shadow, sun};
use tethernet::math::Vec3;
use tethernet::orbit::time::Epoch;
use tethernet::orbit::{MU_EARTH, R_EARTH};
use tethernet::sim::Simulation;

/// The March 2022 equinox (the `deorbit` preset's epoch).
const EQUINOX: &str = "2022-03-20T15:33:00Z";

/// A 1 m cube of 100 kg, body axes on ECI, not spinning, alone in a
/// circular orbit at `h_m` with inclination `i_deg` and node `raan_deg`.
fn cube(h_m: f64, i_deg: f64, raan_deg: f64, effects: &str) -> Simulation {
    let text = format!(
        r#"
name = "sunlit-cube"
effects = [{effects}]
[orbit]
epoch = "{EQUINOX}"
[orbit.elements]
a_m = {a}
i_deg = {i_deg}
raan_deg = {raan_deg}
[chaser]
mass_kg = 100.0
inertia_kg_m2 = [20.0, 20.0, 20.0]
size_m = [1.0, 1.0, 1.0]
[chaser.initial]
frame = "eci"
{srp}
[integrator]
method = "dopri5"
rtol = 1e-11
atol_m = 1e-10
"#,
        a = R_EARTH + h_m,
        srp = if effects.contains("srp") {
            "[srp]\ncr_bodies = 1.3"
        } else {
            ""
        }
    );
    Simulation::new(&tethernet::scene::parse(&text, "sunlit-cube").unwrap()).unwrap()
}

fn period(h_m: f64) -> f64 {
    std::f64::consts::TAU * ((R_EARTH + h_m).powi(3) / MU_EARTH).sqrt()
}

/// The share of one orbit the FMU-facing `sunlit` output spends below 1/2,
/// and its smallest value, from `samples` points.
fn eclipse_share(sim: &mut Simulation, h_m: f64, samples: usize) -> (f64, f64) {
    let t_orbit = period(h_m);
    let (mut dark, mut least) = (0, f64::INFINITY);
    for k in 1..=samples {
        sim.advance_to(t_orbit * k as f64 / samples as f64).unwrap();
        let lit = sim.outputs().sunlit;
        least = least.min(lit);
        dark += usize::from(lit < 0.5);
    }
    (dark as f64 / samples as f64, least)
}

#[test]
fn a_dawn_dusk_orbit_stays_lit_and_a_noon_midnight_one_eclipses() {
    // at the equinox the Sun is on ECI +x: a node at 90 deg puts the orbit
    // normal within 8 deg of it (beta = 82 deg, no eclipse above 66 deg at
    // 600 km), a node at 0 puts the Sun in the plane (beta ~ 0)
    let (h, i) = (600e3, 97.79);
    let (share, least) = eclipse_share(&mut cube(h, i, 90.0, "\"gravity\", \"srp\""), h, 400);
    assert_eq!(share, 0.0);
    assert_eq!(least, 1.0, "a dawn-dusk orbit at the equinox never dims");
    // beta = 0: the cylinder's share asin(R/r)/pi, which the cone (umbra
    // narrowing, penumbra half lit) matches to well within 1%
    let (share, least) = eclipse_share(&mut cube(h, i, 0.0, "\"gravity\", \"srp\""), h, 2000);
    let cylinder = (R_EARTH / (R_EARTH + h)).asin() / std::f64::consts::PI;
    assert_eq!(least, 0.0, "the umbra is reached");
    assert!(
        (share / cylinder - 1.0).abs() < 0.01,
        "eclipse share {share} vs {cylinder}"
    );
}

#[test]
fn the_pressure_pushes_a_lit_cube_by_p_a_cr_over_m_from_the_sun() {
    // two runs of 10 s, with and without srp: the velocity difference is
    // a t along the anti-Sun line (the tidal difference of the pushed orbit
    // adds ~ n^2 t^2 / 6 = 2e-5 of it), a = P (AU/d)^2 C_r A / m, A the cube's
    // silhouette |s_x| + |s_y| + |s_z| (body axes stay on ECI: no torque
    // acts on a cube whose centre of pressure is its centre)
    let (h, t) = (600e3, 10.0);
    let mut with = cube(h, 97.79, 90.0, "\"gravity\", \"srp\"");
    let mut without = cube(h, 97.79, 90.0, "\"gravity\"");
    with.advance_to(t).unwrap();
    without.advance_to(t).unwrap();
    let dv = Vec3::from(with.outputs().chaser_v_eci_m_s)
        - Vec3::from(without.outputs().chaser_v_eci_m_s);
    let n = Epoch::parse(EQUINOX).unwrap().days_since_j2000(0.5 * t);
    let r_sun = sun::position_eci(n);
    let s = r_sun.normalize();
    let d_au = r_sun.norm() / sun::AU_M;
    let area = s.x.abs() + s.y.abs() + s.z.abs();
    let a = 4.56e-6 / (d_au * d_au) * 1.3 * area / 100.0;
    let want = -s * a * t;
    assert!(
        (dv - want).norm() < 1e-4 * want.norm(),
        "{dv:?} vs {want:?} ({:.3e} m/s^2)",
        a
    );
    // and a cube that starts in the umbra (node opposite the Sun) feels
    // nothing over the same time
    let mut dark = cube(h, 97.79, 180.0, "\"gravity\", \"srp\"");
    let mut dark_ref = cube(h, 97.79, 180.0, "\"gravity\"");
    let r0 = Vec3::from(dark.outputs().chaser_r_eci_m);
    assert_eq!(shadow::sunlit_fraction(&r0, &r_sun), 0.0, "in the umbra");
    dark.advance_to(t).unwrap();
    dark_ref.advance_to(t).unwrap();
    assert_eq!(dark.outputs().sunlit, 0.0);
    let dv = Vec3::from(dark.outputs().chaser_v_eci_m_s)
        - Vec3::from(dark_ref.outputs().chaser_v_eci_m_s);
    assert!(dv.norm() < 1e-6 * a * t, "{dv:?}");
}

#[test]
fn the_sun_direction_output_points_at_the_equinox_sun_without_srp() {
    // at the March equinox the Sun sits on the equinox of date: J2000 +x
    // turned by 22 years of precession (0.31 deg) about the ecliptic pole,
    // seen from 7000 km off the Earth's centre (5e-5 rad of parallax)
    let mut sim = cube(600e3, 97.8, 90.0, "\"gravity\"");
    let s = Vec3::from(sim.outputs().sun_direction_eci);
    assert!((s.norm() - 1.0).abs() < 1e-12);
    let off_deg = s.angle(&Vec3::x()).to_degrees();
    assert!((off_deg - 0.31).abs() < 0.05, "{off_deg} deg off J2000 x");
}
