//! Orbit correctness against independent truth:
//! - `propagate_kepler` (universal variables) against a classical solution
//!   written here from the orbital elements (Kepler's equation solved for the
//!   eccentric or hyperbolic anomaly by Newton), plus vis-viva and angular
//!   momentum conservation;
//! - the simulated absolute state (reference + offset) of a single body
//!   against that same Kepler solution, on and off the reference orbit;
//! - J2 nodal regression against -3/2 n J2 (R_E/p)^2 cos i (Vallado 9-41),
//!   across re-centrings, and against an absolute-ECI RK4 integration
//!   written here;
//! - the paper's LVLH axes and the transport of LVLH initial states.

use std::f64::consts::PI;
use tethernet::forces::gravity;
use tethernet::math::rotation_from;
use tethernet::math::{Mat3, Vec3};
use tethernet::orbit::{J2_EARTH, MU_EARTH, R_EARTH, elements_to_eci, lvlh_axes, propagate_kepler};
use tethernet::sim::Simulation;

const MU: f64 = MU_EARTH;

// ---------------------------------------------------------------------------
// independent Kepler solution from the elements

/// State after `dt_s` on the conic through (`r0`, `v0`): classical elements,
/// Kepler's equation E - e sin E = M (or e sinh F - F = M) by Newton.
fn kepler_truth(r0: Vec3, v0: Vec3, dt_s: f64, mu: f64) -> (Vec3, Vec3) {
    let r = r0.norm();
    let v2 = v0.norm_squared();
    let h_hat = r0.cross(&v0).normalize();
    let e_vec = ((v2 - mu / r) * r0 - r0.dot(&v0) * v0) / mu;
    let e = e_vec.norm();
    let a = -mu / (2.0 * (0.5 * v2 - mu / r));
    if e < 1e-9 {
        // circular: anomaly measured from r0
        let p_hat = r0 / r;
        let q_hat = h_hat.cross(&p_hat);
        let th = (mu / (a * a * a)).sqrt() * dt_s;
        let vc = (mu / a).sqrt();
        return (
            a * (th.cos() * p_hat + th.sin() * q_hat),
            vc * (-th.sin() * p_hat + th.cos() * q_hat),
        );
    }
    let p_hat = e_vec / e;
    let q_hat = h_hat.cross(&p_hat);
    if e < 1.0 {
        let n = (mu / (a * a * a)).sqrt();
        let e0 = (r0.dot(&v0) / (e * (mu * a).sqrt())).atan2((1.0 - r / a) / e);
        let m = (e0 - e * e0.sin() + n * dt_s).rem_euclid(2.0 * PI);
        let mut ea = if e > 0.8 { PI } else { m + e * m.sin() };
        for _ in 0..50 {
            let d = (ea - e * ea.sin() - m) / (1.0 - e * ea.cos());
            ea -= d;
            if d.abs() < 1e-15 {
                break;
            }
        }
        let s = (1.0 - e * e).sqrt();
        let rn = a * (1.0 - e * ea.cos());
        let pos = a * (ea.cos() - e) * p_hat + a * s * ea.sin() * q_hat;
        let vel = ((mu * a).sqrt() / rn) * (-ea.sin() * p_hat + s * ea.cos() * q_hat);
        (pos, vel)
    } else {
        let ah = -a;
        let n = (mu / (ah * ah * ah)).sqrt();
        let f0 = (r0.dot(&v0) / (e * (mu * ah).sqrt())).asinh();
        let m = e * f0.sinh() - f0 + n * dt_s;
        let mut f = (m / e).asinh();
        for _ in 0..100 {
            let d = (e * f.sinh() - f - m) / (e * f.cosh() - 1.0);
            f -= d;
            if d.abs() < 1e-15 * f.abs().max(1.0) {
                break;
            }
        }
        let s = (e * e - 1.0).sqrt();
        let rn = ah * (e * f.cosh() - 1.0);
        let pos = ah * (e - f.cosh()) * p_hat + ah * s * f.sinh() * q_hat;
        let vel = ((mu * ah).sqrt() / rn) * (-f.sinh() * p_hat + s * f.cosh() * q_hat);
        (pos, vel)
    }
}

/// An arbitrary fixed orientation so that no orbit lies in a coordinate plane.
fn tilt() -> Mat3 {
    (nalgebra::Rotation3::from_axis_angle(&Vec3::z_axis(), 0.7)
        * nalgebra::Rotation3::from_axis_angle(&Vec3::x_axis(), 0.9)
        * nalgebra::Rotation3::from_axis_angle(&Vec3::z_axis(), -1.3))
    .into_inner()
}

/// Perigee state of an orbit of perigee radius `rp_m` and eccentricity `e`.
fn perigee_state(rp_m: f64, e: f64) -> (Vec3, Vec3) {
    let vp = (MU * (1.0 + e) / rp_m).sqrt();
    (
        tilt() * Vec3::new(rp_m, 0.0, 0.0),
        tilt() * Vec3::new(0.0, vp, 0.0),
    )
}

#[test]
fn truth_solver_closes_on_itself_after_one_period() {
    // guards the test's own solver: one period returns to the start
    let (r0, v0) = perigee_state(7.0e6, 0.3);
    let a = 7.0e6 / 0.7;
    let period = 2.0 * PI * (a * a * a / MU).sqrt();
    let (r, v) = kepler_truth(r0, v0, period, MU);
    assert!((r - r0).norm() < 1e-6, "{}", (r - r0).norm());
    assert!((v - v0).norm() < 1e-9);
    // and a quarter turn of a circular orbit lands 90 deg further
    let (rc, vc) = perigee_state(7.0e6, 0.0);
    let pc = 2.0 * PI * (7.0e6f64.powi(3) / MU).sqrt();
    let (r, _) = kepler_truth(rc, vc, pc / 4.0, MU);
    assert!((r - 7.0e6 * vc.normalize()).norm() < 1e-6);
}

#[test]
fn propagate_kepler_matches_elliptic_solution() {
    // e = 0.9 reaches 1.3e8 m: f and g cancel over large transfer angles and
    // both solutions keep ~1e-14 relative, so its bound scales with apogee
    for &(e, tol) in &[(0.0, 1e-6), (0.1, 1e-6), (0.7, 1e-6), (0.9, 1e-5)] {
        let rp = 7.0e6;
        let (rp0, vp0) = perigee_state(rp, e);
        let a = rp / (1.0 - e);
        let period = 2.0 * PI * (a * a * a / MU).sqrt();
        // start away from perigee so the anomaly is general
        let t1 = 0.3 * period;
        let (r1, v1) = kepler_truth(rp0, vp0, t1, MU);
        let mut worst = 0.0f64;
        for &f in &[-0.45, 0.01, 0.25, 0.5, 0.9, 1.0, 1.5, 3.7] {
            let dt = f * period;
            let (r, v) = propagate_kepler(r1, v1, dt, MU);
            let (rt, vt) = kepler_truth(rp0, vp0, t1 + dt, MU);
            let err = (r - rt).norm();
            worst = worst.max(err);
            assert!(err < tol, "e = {e}, dt = {f} T: position error {err:e} m");
            assert!(
                (v - vt).norm() < tol * 1e-3,
                "e = {e}, dt = {f} T: velocity error {:e} m/s",
                (v - vt).norm()
            );
            // vis-viva energy and angular momentum are those of the start
            let eps1 = 0.5 * v1.norm_squared() - MU / r1.norm();
            let eps = 0.5 * v.norm_squared() - MU / r.norm();
            assert!(
                ((eps - eps1) / eps1).abs() < 1e-12,
                "energy drift {:e}",
                (eps - eps1) / eps1
            );
            let h1 = r1.cross(&v1);
            assert!((r.cross(&v) - h1).norm() / h1.norm() < 1e-12);
        }
        eprintln!("e = {e}: worst position error {worst:e} m");
    }
}

#[test]
fn propagate_kepler_matches_hyperbolic_solution() {
    let e = 1.5;
    let (r0, v0) = perigee_state(7.0e6, e);
    let (r1, v1) = kepler_truth(r0, v0, -900.0, MU);
    for &dt in &[-2000.0, 300.0, 2500.0, 8000.0, 30000.0] {
        let (r, v) = propagate_kepler(r1, v1, dt, MU);
        let (rt, vt) = kepler_truth(r0, v0, dt - 900.0, MU);
        let err = (r - rt).norm();
        assert!(
            r.iter().all(|x| x.is_finite()),
            "propagate_kepler hyperbolic dt = {dt} s: {r:?}"
        );
        assert!(
            rt.iter().all(|x| x.is_finite()),
            "truth hyperbolic dt = {dt} s: {rt:?}"
        );
        // 1e-6 m, or 1e-15 relative far out (the 1e6 s case is at 5e9 m)
        let tol = 1e-6f64.max(2e-15 * rt.norm());
        assert!(
            err < tol,
            "hyperbolic dt = {dt} s: position error {err:e} m: {r:?} vs {rt:?}"
        );
        assert!(
            (v - vt).norm() < 1e-9,
            "hyperbolic dt = {dt} s: velocity error {:e}",
            (v - vt).norm()
        );
        let eps1 = 0.5 * v1.norm_squared() - MU / r1.norm();
        let eps = 0.5 * v.norm_squared() - MU / r.norm();
        assert!(((eps - eps1) / eps1).abs() < 1e-12);
        assert!((r.cross(&v) - r1.cross(&v1)).norm() / r1.cross(&v1).norm() < 1e-12);
    }
}

/// Regression: the elliptic starting value sqrt(mu) dt / r0 made Newton on
/// cosh diverge on long hyperbolic spans (5e180 m after 1e6 s).
#[test]
fn propagate_kepler_converges_on_long_hyperbolic_spans() {
    for (e, dt) in [(1.5, 1.0e6), (1.5, -3.0e5), (3.0, 1.0e7), (1.1, 2.0e5)] {
        let (r0, v0) = perigee_state(7.0e6, e);
        let (r, v) = propagate_kepler(r0, v0, dt, MU);
        let (rt, vt) = kepler_truth(r0, v0, dt, MU);
        // 1e-6 m, or 2e-15 relative far out (these end at 1e9 to 1e11 m)
        let tol = 1e-6f64.max(2e-15 * rt.norm());
        assert!(
            (r - rt).norm() < tol,
            "e = {e}, dt = {dt} s: {r:?} vs {rt:?}"
        );
        assert!(
            (v - vt).norm() < 1e-9 * vt.norm().max(1.0),
            "e = {e}, dt = {dt} s: velocity"
        );
    }
}

#[test]
fn propagate_kepler_zero_step_is_identity() {
    let (r0, v0) = perigee_state(7.0e6, 0.2);
    assert_eq!(propagate_kepler(r0, v0, 0.0, MU), (r0, v0));
}

#[test]
fn elements_to_eci_has_its_elements() {
    let (a, e, i, raan, argp, nu) = (
        7.2e6,
        0.05,
        51.6f64.to_radians(),
        30f64.to_radians(),
        40f64.to_radians(),
        10f64.to_radians(),
    );
    let (r, v) = elements_to_eci(a, e, i, raan, argp, nu, MU);
    let h = r.cross(&v);
    // angular momentum direction from i and raan h = |h| (sin i sin raan, -sin i cos raan, cos i)
    let h_expect = Vec3::new(i.sin() * raan.sin(), -i.sin() * raan.cos(), i.cos());
    assert!((h.normalize() - h_expect).norm() < 1e-14);
    let p = a * (1.0 - e * e);
    assert!((h.norm_squared() / MU - p).abs() < 1e-6);
    assert!((r.norm() - p / (1.0 + e * nu.cos())).abs() < 1e-6);
    // eccentricity vector points to perigee: node line rotated by argp in the plane
    let e_vec = ((v.norm_squared() - MU / r.norm()) * r - r.dot(&v) * v) / MU;
    let node = Vec3::new(raan.cos(), raan.sin(), 0.0);
    let perigee = argp.cos() * node + argp.sin() * h_expect.cross(&node);
    assert!((e_vec - e * perigee).norm() < 1e-12);
    assert!((r.normalize().dot(&perigee) - nu.cos()).abs() < 1e-12);
}

// ---------------------------------------------------------------------------
// gravity kernels

#[test]
fn point_mass_difference_matches_direct_difference_without_cancellation() {
    let big = tilt() * Vec3::new(7.0e6, 1.0e5, -2.0e5);
    for d in [
        Vec3::new(3.0e4, -2.0e4, 1.0e4),
        Vec3::new(-5.0e5, 1.0e5, 3.0e5),
    ] {
        let direct = gravity::point_mass(&(big + d), MU) - gravity::point_mass(&big, MU);
        let battin = gravity::point_mass_difference(&big, &d, MU);
        // direct difference is good to ~1e-16 * |g| / |direct|
        assert!(
            (battin - direct).norm() < 1e-12 * gravity::point_mass(&big, MU).norm(),
            "{:e}",
            (battin - direct).norm()
        );
    }
    // small offsets: the tidal tensor (mu/R^3)(3 R R^T/R^2 - I) d, exact to O(d/R)
    for d in [
        Vec3::new(1.0, 0.0, 0.0),
        Vec3::new(0.0, 1e-3, 2e-3),
        Vec3::new(-1e-6, 3e-6, 1e-6),
    ] {
        let rn = big.norm();
        let u = big / rn;
        let tidal = (MU / rn.powi(3)) * (3.0 * u * u.dot(&d) - d);
        let battin = gravity::point_mass_difference(&big, &d, MU);
        assert!(
            (battin - tidal).norm() <= 1e-6 * tidal.norm(),
            "d = {d:?}: {battin:?} vs {tidal:?}"
        );
    }
    assert_eq!(
        gravity::point_mass_difference(&big, &Vec3::zeros(), MU),
        Vec3::zeros()
    );
}

#[test]
fn j2_is_minus_gradient_of_its_potential() {
    for r in [
        Vec3::new(7.0e6, 0.0, 0.0),
        Vec3::new(4.0e6, -3.0e6, 5.0e6),
        Vec3::new(1.0e5, 2.0e5, -6.9e6),
    ] {
        let u = |p: &Vec3| gravity::potential(p, MU, true) - gravity::potential(p, MU, false);
        let h = 1.0;
        let mut grad = Vec3::zeros();
        for k in 0..3 {
            let mut e = Vec3::zeros();
            e[k] = h;
            grad[k] = (u(&(r + e)) - u(&(r - e))) / (2.0 * h);
        }
        let a = gravity::j2(&r, MU);
        assert!(
            (a + grad).norm() < 1e-6 * a.norm(),
            "r = {r:?}: j2 {a:?} vs -grad {:?}",
            -grad
        );
        // J2 pulls the equatorial bulge inward: at the equator the radial part is inward
        if r.z == 0.0 {
            assert!(a.dot(&r) < 0.0);
        }
    }
    // magnitude at the equator of a 7000 km orbit: 1.5 J2 mu R^2 / r^4
    let r = Vec3::new(7.0e6, 0.0, 0.0);
    let expect = 1.5 * J2_EARTH * MU * R_EARTH * R_EARTH / 7.0e6f64.powi(4);
    assert!((gravity::j2(&r, MU).norm() - expect).abs() < 1e-12 * expect);
}

// ---------------------------------------------------------------------------
// simulation helpers

fn sim(text: &str) -> Simulation {
    let scene = tethernet::scene::parse(text, "test").expect("scene parses");
    Simulation::new(&scene).expect("scene builds")
}

fn get3(y: &[f64], o: usize) -> Vec3 {
    Vec3::new(y[o], y[o + 1], y[o + 2])
}

/// Absolute ECI state of body `b`: reference + offset.
fn body_abs(s: &Simulation, b: usize) -> (Vec3, Vec3) {
    let st = s.state();
    let lay = s.model().layout;
    let (rr, vr) = st.reference.state_at(st.t_s);
    (
        rr + get3(&st.y, lay.body_r(b)),
        vr + get3(&st.y, lay.body_v(b)),
    )
}

fn target_scene(orbit: &str, effects: &str, initial: &str, rtol: f64) -> String {
    format!(
        r#"
name = "orbit-test"
effects = [{effects}]
[orbit]
{orbit}
[target]
mass_kg = 100.0
inertia_kg_m2 = [10.0, 12.0, 14.0]
size_m = [1.0, 1.0, 1.0]
[target.initial]
{initial}
[integrator]
method = "dopri5"
rtol = {rtol:e}
atol_m = 1e-9
"#
    )
}

const CIRCULAR_7000: &str =
    "[orbit.elements]\na_m = 7.0e6\ni_deg = 51.6\nraan_deg = 20.0\nargp_deg = 0.0\nnu_deg = 35.0";

fn period(a: f64) -> f64 {
    2.0 * PI * (a * a * a / MU).sqrt()
}

// ---------------------------------------------------------------------------
// simulated orbits

#[test]
fn reference_orbit_matches_kepler_over_one_orbit() {
    let orbit = "[orbit.elements]\na_m = 7.2e6\ne = 0.05\ni_deg = 51.6\nraan_deg = 30.0\nargp_deg = 40.0\nnu_deg = 10.0";
    let mut s = sim(&target_scene(
        orbit,
        "\"gravity\"",
        "r_m = [0.0, 0.0, 0.0]",
        1e-12,
    ));
    let b = s.model().roles.target.unwrap();
    let (r0, v0) = body_abs(&s, b);
    let t_orb = period(7.2e6);
    let mut worst = 0.0f64;
    for k in 1..=8 {
        let t = t_orb * k as f64 / 8.0;
        s.advance_to(t).unwrap();
        let (r, v) = body_abs(&s, b);
        let (rt, vt) = kepler_truth(r0, v0, t, MU);
        let err = (r - rt).norm();
        worst = worst.max(err);
        assert!(err < 1e-3, "t = {t} s: {err:e} m");
        assert!((v - vt).norm() < 1e-6);
    }
    eprintln!("reference orbit: worst error {worst:e} m over one orbit");
}

/// Follow the target for one orbit and compare its absolute state with the
/// Kepler solution of its own orbit.
fn own_orbit_error(initial: &str) -> f64 {
    let mut s = sim(&target_scene(CIRCULAR_7000, "\"gravity\"", initial, 1e-12));
    let b = s.model().roles.target.unwrap();
    let (r0, v0) = body_abs(&s, b);
    let (ref0_r, ref0_v) = s.state().reference.state_at(0.0);
    let t_orb = period(7.0e6);
    let mut worst = 0.0f64;
    for k in 1..=4 {
        let t = t_orb * k as f64 / 4.0;
        s.advance_to(t).unwrap();
        let (r, v) = body_abs(&s, b);
        let (rt, vt) = kepler_truth(r0, v0, t, MU);
        worst = worst.max((r - rt).norm());
        assert!(
            (v - vt).norm() < 1e-6,
            "velocity error {:e} m/s",
            (v - vt).norm()
        );
    }
    // the body did leave the initial reference orbit (re-centring may have moved the reference)
    let (r_ref_end, _) = kepler_truth(ref0_r, ref0_v, t_orb, MU);
    let away = (body_abs(&s, b).0 - r_ref_end).norm();
    eprintln!(
        "  {} re-centrings; {away:.0} m from the initial reference orbit after one orbit",
        s.state().recenterings
    );
    assert!(away > 500.0);
    worst
}

#[test]
fn body_offset_in_position_follows_its_own_kepler_orbit() {
    let err = own_orbit_error("frame = \"lvlh\"\nr_m = [-600.0, 700.0, 400.0]");
    eprintln!("1 km LVLH position offset: worst error {err:e} m over one orbit");
    assert!(err < 1e-3, "{err:e} m");
}

#[test]
fn body_offset_in_velocity_follows_its_own_kepler_orbit() {
    let err = own_orbit_error("frame = \"lvlh\"\nv_m_s = [0.5, 1.0, -0.3]");
    eprintln!("LVLH velocity offset: worst error {err:e} m over one orbit");
    assert!(err < 1e-3, "{err:e} m");
}

// ---------------------------------------------------------------------------
// J2

/// J2 acceleration written out here (Vallado eq. 8-30), independent of the crate.
fn j2_accel(r: &Vec3) -> Vec3 {
    let rn = r.norm();
    let zr2 = (r.z / rn).powi(2);
    let k = -1.5 * J2_EARTH * MU * R_EARTH * R_EARTH / rn.powi(5);
    Vec3::new(
        k * (1.0 - 5.0 * zr2) * r.x,
        k * (1.0 - 5.0 * zr2) * r.y,
        k * (3.0 - 5.0 * zr2) * r.z,
    )
}

fn accel_abs(r: &Vec3) -> Vec3 {
    -MU / r.norm().powi(3) * r + j2_accel(r)
}

/// One classical RK4 step of the absolute equations r'' = g(r) + J2(r).
fn rk4_abs(r: &mut Vec3, v: &mut Vec3, h: f64) {
    let (r0, v0) = (*r, *v);
    let (k1r, k1v) = (v0, accel_abs(&r0));
    let (k2r, k2v) = (v0 + 0.5 * h * k1v, accel_abs(&(r0 + 0.5 * h * k1r)));
    let (k3r, k3v) = (v0 + 0.5 * h * k2v, accel_abs(&(r0 + 0.5 * h * k2r)));
    let (k4r, k4v) = (v0 + h * k3v, accel_abs(&(r0 + h * k3r)));
    *r = r0 + h / 6.0 * (k1r + 2.0 * k2r + 2.0 * k3r + k4r);
    *v = v0 + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
}

/// Osculating RAAN, inclination, semi-major axis and argument of latitude.
fn osculating(r: &Vec3, v: &Vec3) -> (f64, f64, f64, f64) {
    let h = r.cross(v);
    let raan = h.x.atan2(-h.y);
    let inc = (h.z / h.norm()).acos();
    let a = 1.0 / (2.0 / r.norm() - v.norm_squared() / MU);
    let node = Vec3::new(raan.cos(), raan.sin(), 0.0);
    let u = (r.dot(&h.normalize().cross(&node))).atan2(r.dot(&node));
    (raan, inc, a, u)
}

#[test]
fn j2_nodal_regression_matches_secular_rate_across_recentering() {
    let orbit = "[orbit.elements]\na_m = 7.0e6\ni_deg = 50.0\nraan_deg = 10.0\nnu_deg = 0.0";
    let mut s = sim(&target_scene(
        orbit,
        "\"gravity\", \"j2\"",
        "r_m = [0.0, 0.0, 0.0]",
        1e-11,
    ));
    let b = s.model().roles.target.unwrap();
    let (mut r_rk, mut v_rk) = body_abs(&s, b);
    let chunk = 60.0;
    let n_orbits = 4.0;
    let n_chunks = (n_orbits * period(7.0e6) / chunk).ceil() as usize;
    let (mut ts, mut raans, mut us) = (vec![], vec![], vec![]);
    let (mut a_sum, mut i_sum) = (0.0, 0.0);
    let mut raan_prev = f64::NAN;
    let mut unwrap = 0.0;
    let mut worst_vs_rk4 = 0.0f64;
    let mut recentre_checks = 0;
    for k in 0..=n_chunks {
        let t = k as f64 * chunk;
        if k > 0 {
            let before = body_abs(&s, b);
            let count = s.state().recenterings;
            s.advance_to(t).unwrap();
            if s.state().recenterings > count {
                // re-centred at the start of this step: the new anchor is the
                // absolute state the body had there (a lone body is its centre of mass)
                let rf = s.state().reference;
                assert_eq!(rf.t_anchor_s, t - chunk);
                assert!(
                    (rf.r_eci_m - before.0).norm() < 1e-6,
                    "position jump {:e} m",
                    (rf.r_eci_m - before.0).norm()
                );
                assert!((rf.v_eci_m_s - before.1).norm() < 1e-9);
                recentre_checks += 1;
            }
            for _ in 0..60 {
                rk4_abs(&mut r_rk, &mut v_rk, chunk / 60.0);
            }
        }
        let (r, v) = body_abs(&s, b);
        worst_vs_rk4 = worst_vs_rk4.max((r - r_rk).norm());
        let (raan, inc, a, u) = osculating(&r, &v);
        if raan_prev.is_finite() && raan - raan_prev > PI {
            unwrap -= 2.0 * PI;
        }
        raan_prev = raan;
        ts.push(t);
        raans.push(raan + unwrap);
        us.push(u);
        a_sum += a;
        i_sum += inc;
    }
    assert!(
        s.state().recenterings > 0,
        "offsets should have grown past 10 km and been re-centred"
    );
    assert_eq!(recentre_checks as u64, s.state().recenterings);
    eprintln!(
        "J2: {} re-centrings; absolute state vs independent RK4: worst {worst_vs_rk4:e} m",
        s.state().recenterings
    );
    assert!(worst_vs_rk4 < 1e-2, "{worst_vs_rk4:e} m");

    // least squares raan(t) = c0 + c1 t + c2 sin 2u + c3 cos 2u (the short-period term of a circular orbit)
    let mut ata = nalgebra::Matrix4::<f64>::zeros();
    let mut atb = nalgebra::Vector4::<f64>::zeros();
    let t_mid = ts[ts.len() / 2];
    for k in 0..ts.len() {
        let row =
            nalgebra::Vector4::new(1.0, ts[k] - t_mid, (2.0 * us[k]).sin(), (2.0 * us[k]).cos());
        ata += row * row.transpose();
        atb += row * raans[k];
    }
    let c = ata.lu().solve(&atb).unwrap();
    let rate = c[1];
    let m = ts.len() as f64;
    let (a_mean, i_mean) = (a_sum / m, i_sum / m);
    let n = (MU / a_mean.powi(3)).sqrt();
    let p = a_mean; // circular
    let analytic = -1.5 * n * J2_EARTH * (R_EARTH / p).powi(2) * i_mean.cos();
    let rel = (rate - analytic) / analytic;
    eprintln!(
        "J2 nodal rate: measured {rate:e} rad/s, analytic {analytic:e} rad/s, relative difference {rel:e}"
    );
    assert!(rel.abs() < 0.01, "relative difference {rel:e}");
}

// ---------------------------------------------------------------------------
// LVLH

#[test]
fn lvlh_axes_point_to_earth_along_track_and_against_orbit_normal() {
    let (r, v) = elements_to_eci(7.0e6, 0.0, 0.9, 0.3, 0.0, 1.1, MU);
    let c = lvlh_axes(&r, &v);
    let (x, y, z) = (
        c.row(0).transpose(),
        c.row(1).transpose(),
        c.row(2).transpose(),
    );
    assert!(
        (x + r.normalize()).norm() < 1e-15,
        "X toward the Earth centre"
    );
    assert!(
        (z + r.cross(&v).normalize()).norm() < 1e-15,
        "Z opposite the orbit normal"
    );
    assert!(
        (y - v.normalize()).norm() < 1e-14,
        "Y along-track on a circular orbit"
    );
    assert!((c * c.transpose() - Mat3::identity()).norm() < 1e-14);
    assert!((c.determinant() - 1.0).abs() < 1e-14, "right-handed");
}

#[test]
fn lvlh_rest_state_has_analytic_inertial_velocity() {
    // a body at rest in LVLH co-rotates with the orbit at rate n
    let a = 7.0e6;
    let n = (MU / (a * a * a)).sqrt();
    for (r_lvlh, what) in [
        ([-1000.0, 0.0, 0.0], "radial up"),
        ([0.0, 1000.0, 0.0], "ahead"),
        ([0.0, 0.0, 500.0], "cross-track"),
    ] {
        let init =
            format!("frame = \"lvlh\"\nr_m = {r_lvlh:?}\nq_frame_to_body = [0.0, 0.0, 0.0, 1.0]");
        let s = sim(&target_scene(CIRCULAR_7000, "\"gravity\"", &init, 1e-12));
        let b = s.model().roles.target.unwrap();
        let (rr, vr) = s.state().reference.state_at(0.0);
        let (r_abs, v_abs) = body_abs(&s, b);
        let (up, along, normal) = (rr.normalize(), vr.normalize(), rr.cross(&vr).normalize());
        // LVLH X = -up, Y = along, Z = -normal
        let d_expect = -r_lvlh[0] * up + r_lvlh[1] * along - r_lvlh[2] * normal;
        assert!((r_abs - rr - d_expect).norm() < 1e-9, "{what}: position");
        // v = omega x r with omega = n * normal
        let v_expect = n * normal.cross(&r_abs);
        assert!(
            (v_abs - v_expect).norm() < 1e-9,
            "{what}: velocity {:?} vs {:?}",
            v_abs,
            v_expect
        );
        if what == "radial up" {
            // the textbook number: n (a + 1000 m) along-track
            assert!((v_abs - n * (a + 1000.0) * along).norm() < 1e-9);
        }
        // attitude identity in LVLH: body axes are the LVLH axes
        let c_body = rotation_from(&s.state().y, s.model().layout.body_q(b));
        assert!(
            (c_body - lvlh_axes(&rr, &vr)).norm() < 1e-12,
            "{what}: attitude"
        );
    }
}

#[test]
fn lvlh_initial_state_round_trips_through_the_outputs() {
    // build.rs moves LVLH initial states to ECI offsets, outputs.rs moves them
    // back: with the chaser at the origin the target's LVLH state is what the
    // scene said, velocity as seen in the rotating frame
    let text = format!(
        r#"
name = "lvlh-round-trip"
effects = ["gravity"]
[orbit]
{CIRCULAR_7000}
[chaser]
mass_kg = 100.0
inertia_kg_m2 = [10.0, 10.0, 10.0]
size_m = [1.0, 1.0, 1.0]
[target]
mass_kg = 50.0
inertia_kg_m2 = [5.0, 5.0, 5.0]
size_m = [1.0, 1.0, 1.0]
[target.initial]
frame = "lvlh"
r_m = [-30.0, 120.0, 45.0]
v_m_s = [0.2, -0.1, 0.05]
"#
    );
    let mut s = sim(&text);
    let o = s.outputs();
    let (r, v) = (Vec3::from(o.rel_r_lvlh_m), Vec3::from(o.rel_v_lvlh_m_s));
    assert!((r - Vec3::new(-30.0, 120.0, 45.0)).norm() < 1e-9, "{r:?}");
    assert!((v - Vec3::new(0.2, -0.1, 0.05)).norm() < 1e-12, "{v:?}");
    // and an LVLH velocity along Y at the origin is along-track in ECI
    let (rr, vr) = s.state().reference.state_at(0.0);
    let t = s.model().roles.target.unwrap();
    let lay = s.model().layout;
    let c = lvlh_axes(&rr, &vr);
    let v_off = get3(&s.state().y, lay.body_v(t));
    let r_off = get3(&s.state().y, lay.body_r(t));
    let n = (MU / 7.0e6f64.powi(3)).sqrt();
    // v_eci = C^T (v_lvlh + omega x r_lvlh), omega = (0, 0, -n) in LVLH
    let w = Vec3::new(0.0, 0.0, -n);
    let r_l = Vec3::new(-30.0, 120.0, 45.0);
    let expect = c.transpose() * (Vec3::new(0.2, -0.1, 0.05) + w.cross(&r_l));
    assert!((v_off - expect).norm() < 1e-12);
    assert!((r_off - c.transpose() * r_l).norm() < 1e-9);
}

#[test]
fn the_gravity_gradient_potential_closes_the_books_of_a_tumbling_body() {
    // a long boom-like body (I_min 1e5, I_max 1e6 kg m^2) tumbling at
    // orbit-like rates: the gradient torque trades about a joule between
    // spin and attitude energy per orbit, which only MacCullagh's
    // potential in the ledger pays back
    let mut s = sim(&format!(
        r#"
name = "boom"
effects = ["gravity", "gravity_gradient"]
[orbit]
{CIRCULAR_7000}
[target]
mass_kg = 1000.0
inertia_kg_m2 = [1.0e5, 1.0e6, 1.0e6]
size_m = [1.0, 1.0, 30.0]
[target.initial]
frame = "eci"
q_frame_to_body = [0.3, -0.2, 0.5, 0.787400787401]
omega_body_deg_s = [0.02, 0.05, -0.03]
[integrator]
method = "dopri5"
rtol = 1e-12
atol_m = 1e-10
"#
    ));
    let e0 = s.energy();
    let t_end = period(7.0e6) / 2.0;
    let (mut drift, mut spin_swing) = (0.0_f64, 0.0_f64);
    let spin = |s: &mut Simulation| {
        let w = Vec3::from(s.outputs().target_omega_body_rad_s);
        0.5 * (1.0e5 * w.x * w.x + 1.0e6 * w.y * w.y + 1.0e6 * w.z * w.z)
    };
    let spin0 = spin(&mut s);
    for k in 1..=100 {
        s.advance_to(t_end * k as f64 / 100.0).unwrap();
        drift = drift.max((s.energy().balance_j() - e0.balance_j()).abs());
        spin_swing = spin_swing.max((spin(&mut s) - spin0).abs());
    }
    eprintln!("spin energy swings by {spin_swing:.3e} J, the books by {drift:.3e} J");
    assert!(spin_swing > 0.1, "the gradient must work: {spin_swing} J");
    assert!(
        drift < 1e-3 * spin_swing,
        "{drift} J against {spin_swing} J"
    );
}

#[test]
fn chaser_altitude_and_flight_path_angle_outputs_follow_the_elements() {
    // equatorial orbit, a quarter turn past perigee: r = a (1 - e^2) on the
    // equator (geodetic altitude r - a_WGS84), tan(gamma) = e sin(nu) / (1 + e cos(nu))
    let (a, e) = (7.2e6, 0.1);
    let orbit = format!("[orbit.elements]\na_m = {a:e}\ne = {e}\ni_deg = 0.0\nnu_deg = 90.0");
    let text = target_scene(&orbit, "\"gravity\"", "r_m = [0.0, 0.0, 0.0]", 1e-12)
        .replace("[target", "[chaser");
    let mut s = sim(&text);
    let o = s.outputs();
    let h = a * (1.0 - e * e) - tethernet::orbit::geodetic::WGS84_A_M;
    assert!(
        (o.chaser_altitude_m - h).abs() < 1e-6,
        "{} m vs {h} m",
        o.chaser_altitude_m
    );
    assert!((o.chaser_flight_path_angle_rad - e.atan()).abs() < 1e-12);
    // at nu = 270 deg (past apogee) it descends at the mirror angle
    let ecc_anomaly = 2.0 * (((1.0 - e) / (1.0 + e)).sqrt() * (PI / 4.0).tan()).atan();
    let t_perigee_to_here = (ecc_anomaly - e * ecc_anomaly.sin()) / (2.0 * PI) * period(a);
    s.advance_to(period(a) - 2.0 * t_perigee_to_here).unwrap();
    let o = s.outputs();
    assert!(
        (o.chaser_flight_path_angle_rad + e.atan()).abs() < 1e-8,
        "{}",
        o.chaser_flight_path_angle_rad
    );
    assert!((o.chaser_altitude_m - h).abs() < 1e-3);
}
