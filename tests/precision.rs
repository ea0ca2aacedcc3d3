//! Why every node and body is integrated as an offset from a reference orbit.
//!
//! Two point masses (chaser and target, tether attached at their centres of
//! mass) joined by one undamped tether segment of stiffness k, separating
//! at v_rel along the tether from its nominal length: while taut the
//! elongation is x(t) = (v_rel / w) sin(w t), w = sqrt(k / mu_red), then
//! the tether goes slack and x = -v_rel (t - pi / w).
//!
//! The same spring near the origin of free space and on a 7e6 m, 7.5 km/s
//! reference (gravity off: the reference moves in a straight line) must give
//! the same elongation history, because the offsets never carry the 7e6 m.
//! For contrast, an absolute-ECI integration written here loses the
//! elongation to f64 spacing at 7e6 m (2^-30 m = 9.3e-10 m).

use tethernet::math::Vec3;
use tethernet::sim::Simulation;

const L0_M: f64 = 1.0;
const D_M: f64 = 1e-3;
const E_PA: f64 = 1e9;
const RHO: f64 = 1000.0;
const M_BODY_KG: f64 = 1.0;
const V_REL_M_S: f64 = 0.01;

fn u_hat() -> Vec3 {
    Vec3::new(0.6, 0.8, 0.0)
}

fn v_common() -> Vec3 {
    Vec3::new(0.002, -0.001, 0.003)
}

fn scene(orbit: &str) -> String {
    let u = u_hat() * L0_M;
    let vc = v_common();
    let vt = vc + V_REL_M_S * u_hat();
    format!(
        r#"
name = "spring"
{orbit}
[chaser]
mass_kg = {M_BODY_KG}
inertia_kg_m2 = [0.01, 0.01, 0.01]
size_m = [0.1, 0.1, 0.1]
[chaser.initial]
frame = "eci"
v_m_s = [{}, {}, {}]
[target]
mass_kg = {M_BODY_KG}
inertia_kg_m2 = [0.01, 0.01, 0.01]
size_m = [0.1, 0.1, 0.1]
[target.initial]
frame = "eci"
r_m = [{}, {}, {}]
v_m_s = [{}, {}, {}]
[tether]
length_m = {L0_M}
segments = 1
diameter_m = {D_M}
youngs_modulus_pa = {E_PA}
density_kg_m3 = {RHO}
damping_n_s_m = 0.0
[integrator]
method = "dopri5"
rtol = 1e-12
atol_m = 1e-12
"#,
        vc.x, vc.y, vc.z, u.x, u.y, u.z, vt.x, vt.y, vt.z
    )
}

/// Stiffness [N/m] and the taut angular frequency [rad/s] of the pair.
fn spring() -> (f64, f64) {
    let area = std::f64::consts::PI * D_M * D_M / 4.0;
    let k = E_PA * area / L0_M;
    let m = M_BODY_KG + 0.5 * RHO * area * L0_M; // half the thread mass lumps on each end
    (k, (k / (0.5 * m)).sqrt())
}

fn analytic_elongation(t: f64) -> f64 {
    let (_, w) = spring();
    let t_slack = std::f64::consts::PI / w;
    if t < t_slack {
        V_REL_M_S / w * (w * t).sin()
    } else {
        -V_REL_M_S * (t - t_slack)
    }
}

fn get3(y: &[f64], o: usize) -> Vec3 {
    Vec3::new(y[o], y[o + 1], y[o + 2])
}

/// Elongation history of the simulated spring at `times`.
fn simulate(orbit: &str, times: &[f64]) -> Vec<f64> {
    let sc = tethernet::scene::parse(&scene(orbit), "test").expect("scene parses");
    let mut s = Simulation::new(&sc).expect("scene builds");
    let (c, t) = (
        s.model().roles.chaser.unwrap(),
        s.model().roles.target.unwrap(),
    );
    let lay = s.model().layout;
    let mut out = vec![];
    for &ti in times {
        if ti > 0.0 {
            s.advance_to(ti).unwrap();
        }
        let y = &s.state().y;
        out.push((get3(y, lay.body_r(t)) - get3(y, lay.body_r(c))).norm() - L0_M);
    }
    out
}

fn sample_times() -> Vec<f64> {
    let (_, w) = spring();
    let t_end = 1.5 * std::f64::consts::PI / w;
    (0..=150).map(|k| t_end * k as f64 / 150.0).collect()
}

const ORBIT_7E6: &str = "[orbit.state_eci]\nr_m = [7.0e6, 0.0, 0.0]\nv_m_s = [0.0, 7.5e3, 0.0]";

#[test]
fn f64_spacing_at_7000_km_is_a_nanometre() {
    let spacing = 7.0e6f64.next_up() - 7.0e6;
    assert_eq!(spacing, 2f64.powi(-30));
    assert!((spacing - 9.3e-10).abs() < 0.02e-10);
}

#[test]
fn spring_on_orbit_offset_frame_matches_free_space() {
    let times = sample_times();
    let free = simulate("", &times);
    let orbit = simulate(ORBIT_7E6, &times);
    let spacing = 7.0e6f64.next_up() - 7.0e6;
    let (mut worst_frames, mut worst_truth) = (0.0f64, 0.0f64);
    for k in 0..times.len() {
        worst_frames = worst_frames.max((free[k] - orbit[k]).abs());
        worst_truth = worst_truth.max((free[k] - analytic_elongation(times[k])).abs());
    }
    eprintln!(
        "elongation amplitude {:e} m; free space vs 7e6 m orbit frame: {worst_frames:e} m; vs analytic: {worst_truth:e} m; f64 spacing at 7e6 m: {spacing:e} m",
        V_REL_M_S / spring().1
    );
    assert!(worst_frames < 1e-9, "{worst_frames:e} m");
    assert!(
        worst_frames < 1e-3 * spacing,
        "far below the raw ECI spacing"
    );
    assert!(worst_truth < 1e-10, "vs analytic: {worst_truth:e} m");
    // the history covered both the taut half-wave and the slack coast
    assert!(free.iter().cloned().fold(f64::MIN, f64::max) > 0.9 * V_REL_M_S / spring().1);
    assert!(*free.last().unwrap() < -0.1 * V_REL_M_S / spring().1);
}

/// The same spring in absolute coordinates with classical RK4 (written
/// here), positions carried in f64 around `origin`; returns the worst
/// elongation error against the analytic solution over the taut half-wave.
fn rk4_spring_error(origin: Vec3, v_frame: Vec3) -> f64 {
    let (k, w) = spring();
    let m = M_BODY_KG + 0.5 * RHO * std::f64::consts::PI * D_M * D_M / 4.0 * L0_M;
    let accel = |r1: Vec3, r2: Vec3| {
        let d = r2 - r1;
        let l = d.norm();
        let t = if l > L0_M { k * (l - L0_M) } else { 0.0 };
        (t / m * d / l, -t / m * d / l)
    };
    let mut r = [origin, origin + u_hat() * L0_M];
    let mut v = [
        v_frame + v_common(),
        v_frame + v_common() + V_REL_M_S * u_hat(),
    ];
    let n = 2000;
    let h = std::f64::consts::PI / w / n as f64;
    let mut worst = 0.0f64;
    for s in 1..=n {
        let f = |r: [Vec3; 2]| accel(r[0], r[1]);
        let (a1, b1) = f(r);
        let k1 = ([v[0], v[1]], [a1, b1]);
        let r2 = [r[0] + 0.5 * h * k1.0[0], r[1] + 0.5 * h * k1.0[1]];
        let v2 = [v[0] + 0.5 * h * k1.1[0], v[1] + 0.5 * h * k1.1[1]];
        let (a2, b2) = f(r2);
        let r3 = [r[0] + 0.5 * h * v2[0], r[1] + 0.5 * h * v2[1]];
        let v3 = [v[0] + 0.5 * h * a2, v[1] + 0.5 * h * b2];
        let (a3, b3) = f(r3);
        let r4 = [r[0] + h * v3[0], r[1] + h * v3[1]];
        let v4 = [v[0] + h * a3, v[1] + h * b3];
        let (a4, b4) = f(r4);
        let acc = [[a1, a2, a3, a4], [b1, b2, b3, b4]];
        let vel = [[v[0], v2[0], v3[0], v4[0]], [v[1], v2[1], v3[1], v4[1]]];
        for p in 0..2 {
            r[p] += h / 6.0 * (vel[p][0] + 2.0 * vel[p][1] + 2.0 * vel[p][2] + vel[p][3]);
            v[p] += h / 6.0 * (acc[p][0] + 2.0 * acc[p][1] + 2.0 * acc[p][2] + acc[p][3]);
        }
        let x = (r[1] - r[0]).norm() - L0_M;
        worst = worst.max((x - analytic_elongation(s as f64 * h)).abs());
    }
    worst
}

#[test]
fn raw_eci_coordinates_lose_the_elongation_to_rounding() {
    let spacing = 7.0e6f64.next_up() - 7.0e6;
    let near_origin = rk4_spring_error(Vec3::zeros(), Vec3::zeros());
    let raw_eci = rk4_spring_error(Vec3::new(7.0e6, 0.0, 0.0), Vec3::new(0.0, 7.5e3, 0.0));
    eprintln!(
        "RK4 elongation error: offsets near the origin {near_origin:e} m, raw ECI at 7e6 m {raw_eci:e} m"
    );
    // the same integrator: truncation error is tiny, rounding at 7e6 m is not
    assert!(near_origin < 1e-11);
    assert!(
        raw_eci > spacing,
        "raw ECI error {raw_eci:e} m should exceed the spacing {spacing:e} m"
    );
    assert!(raw_eci > 100.0 * near_origin);
}
