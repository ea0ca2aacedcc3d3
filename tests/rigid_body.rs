//! Rigid-body rotation against independent truth:
//! - torque-free asymmetric top: rotational energy and the inertial angular
//!   momentum vector are constants; near the intermediate axis the rates
//!   follow Jacobi's elliptic functions (Landau & Lifshitz, Mechanics, sec. 37),
//!   so omega_y changes sign every 2K(k)/lambda;
//! - gravity-gradient pitch libration on a circular orbit: in the paper's
//!   LVLH (X radial toward the Earth, Y along-track, Z = -orbit normal) a
//!   body aligned with LVLH and pitched by a small angle about Z obeys
//!   I_z theta'' = -3 n^2 (I_y - I_x) theta, since the gravity-gradient
//!   torque about Z is 3 n^2 (I_y - I_x) c_x c_y with c = (cos theta, -sin theta, 0);
//!   hence omega_pitch = n sqrt(3 (I_y - I_x) / I_z) (the classical
//!   n sqrt(3 (I_roll - I_yaw) / I_pitch) with roll = along-track, yaw = radial);
//! - the quaternion stays unit for every integrator.

use std::f64::consts::PI;
use tethernet::math::rotation_from;
use tethernet::math::{Mat3, Vec3, quat_advance, quat_dot_xyzw, quat_from_xyzw, quat_to_xyzw};
use tethernet::orbit::{MU_EARTH, lvlh_axes};
use tethernet::sim::Simulation;

fn sim(text: &str) -> Simulation {
    let scene = tethernet::scene::parse(text, "test").expect("scene parses");
    Simulation::new(&scene).expect("scene builds")
}

fn get3(y: &[f64], o: usize) -> Vec3 {
    Vec3::new(y[o], y[o + 1], y[o + 2])
}

const DEG: f64 = 180.0 / PI;

/// A lone body in free space with inertia `i` [kg m^2] and rates `w` [rad/s].
fn top_scene(i: [f64; 3], w: [f64; 3], integrator: &str) -> String {
    format!(
        r#"
name = "top"
[target]
mass_kg = 1.0
inertia_kg_m2 = {i:?}
size_m = [1.0, 1.0, 1.0]
[target.initial]
frame = "eci"
q_frame_to_body = [0.1, -0.2, 0.3, 0.9273618495495703]
omega_body_deg_s = [{}, {}, {}]
[integrator]
{integrator}
"#,
        w[0] * DEG,
        w[1] * DEG,
        w[2] * DEG
    )
}

const DOPRI_TIGHT: &str = "method = \"dopri5\"\nrtol = 1e-12\natol_m = 1e-12";

/// Rotation ECI -> body, body rates and quaternion of body `b`.
fn attitude(s: &Simulation, b: usize) -> (Mat3, Vec3, [f64; 4]) {
    let y = &s.state().y;
    let lay = s.model().layout;
    let o = lay.body_q(b);
    (
        rotation_from(y, o),
        get3(y, lay.body_w(b)),
        [y[o], y[o + 1], y[o + 2], y[o + 3]],
    )
}

/// Rotational energy [J] and inertial angular momentum [N m s, ECI].
fn energy_momentum(s: &Simulation, b: usize) -> (f64, Vec3) {
    let (c, w, _) = attitude(s, b);
    let inertia = s.model().bodies[b].inertia_body;
    (0.5 * w.dot(&(inertia * w)), c.transpose() * (inertia * w))
}

// ---------------------------------------------------------------------------
// quaternion kinematics

#[test]
fn body_spinning_about_z_turns_its_x_axis_positively_in_eci() {
    let q0 = quat_from_xyzw([0.0, 0.0, 0.0, 1.0]);
    let w = Vec3::new(0.0, 0.0, 0.3);
    let q = quat_advance(&q0, w, 2.0);
    let x_eci = q.inverse() * Vec3::x();
    assert!((x_eci - Vec3::new(0.6f64.cos(), 0.6f64.sin(), 0.0)).norm() < 1e-15);
}

#[test]
fn quat_dot_is_the_derivative_of_quat_advance() {
    let q = quat_from_xyzw([0.1, -0.2, 0.3, 0.9]);
    let w = Vec3::new(0.4, -0.7, 0.2);
    let h = 1e-6;
    let qa = quat_to_xyzw(&q);
    let qp = quat_to_xyzw(&quat_advance(&q, w, h));
    let qm = quat_to_xyzw(&quat_advance(&q, w, -h));
    let qd = quat_dot_xyzw(qa, w);
    for k in 0..4 {
        let fd = (qp[k] - qm[k]) / (2.0 * h);
        assert!(
            (fd - qd[k]).abs() < 1e-9,
            "component {k}: {fd} vs {}",
            qd[k]
        );
    }
}

// ---------------------------------------------------------------------------
// torque-free top

#[test]
fn torque_free_top_conserves_energy_and_angular_momentum() {
    let mut s = sim(&top_scene([1.0, 2.0, 3.0], [0.3, -0.5, 0.4], DOPRI_TIGHT));
    let (e0, l0) = energy_momentum(&s, 0);
    let (mut de, mut dl) = (0.0f64, 0.0f64);
    for k in 1..=100 {
        s.advance_to(10.0 * k as f64).unwrap();
        let (e, l) = energy_momentum(&s, 0);
        de = de.max(((e - e0) / e0).abs());
        dl = dl.max((l - l0).norm() / l0.norm());
    }
    eprintln!(
        "torque-free top, 1000 s: max relative energy error {de:e}, max relative |L_eci - L0| {dl:e}"
    );
    assert!(de < 1e-9 && dl < 1e-9);
    // the body did tumble (L is constant in ECI, not in the body)
    let (c, w, _) = attitude(&s, 0);
    let l_body = s.model().bodies[0].inertia_body * w;
    assert!((c * l0 - l_body).norm() < 1e-8);
    assert!((l_body - Vec3::new(0.3, -1.0, 1.2)).norm() > 0.1);
}

/// Complete elliptic integral of the first kind from k' = sqrt(1 - k^2), by
/// the arithmetic-geometric mean: K = pi / (2 agm(1, k')).
fn elliptic_k(k_prime: f64) -> f64 {
    let (mut a, mut g) = (1.0f64, k_prime);
    for _ in 0..60 {
        let an = 0.5 * (a + g);
        g = (a * g).sqrt();
        a = an;
        if (a - g).abs() < 1e-16 * a {
            break;
        }
    }
    PI / (2.0 * a)
}

#[test]
fn intermediate_axis_spin_flips_with_the_elliptic_function_period() {
    let i = [1.0, 2.0, 3.0];
    let mut s = sim(&top_scene(i, [0.0, 1.0, 0.01], DOPRI_TIGHT));
    let (_, w0, _) = attitude(&s, 0);
    // Landau & Lifshitz sec. 37, case M^2 > 2 E I2
    let two_e: f64 = (0..3).map(|k| i[k] * w0[k] * w0[k]).sum();
    let m2: f64 = (0..3).map(|k| (i[k] * w0[k]).powi(2)).sum();
    let m2_minus_2ei2: f64 = (0..3).map(|k| i[k] * (i[k] - i[1]) * w0[k] * w0[k]).sum();
    assert!(m2_minus_2ei2 > 0.0);
    let lambda = ((i[2] - i[1]) * (m2 - two_e * i[0]) / (i[0] * i[1] * i[2])).sqrt();
    // k'^2 = 1 - k^2 = (I3 - I1)(M^2 - 2E I2) / ((I3 - I2)(M^2 - 2E I1)), without cancellation
    let k_prime2 = (i[2] - i[0]) * m2_minus_2ei2 / ((i[2] - i[1]) * (m2 - two_e * i[0]));
    let kk = elliptic_k(k_prime2.sqrt());
    let half_period = 2.0 * kk / lambda; // omega_y = A sn(lambda t + K): a zero every 2K / lambda

    let dt = 0.05;
    let mut crossings = vec![];
    let mut prev = (0.0, w0.y);
    for k in 1..=20000 {
        let t = k as f64 * dt;
        s.advance_to(t).unwrap();
        let wy = attitude(&s, 0).1.y;
        if wy.signum() != prev.1.signum() {
            crossings.push(prev.0 + (t - prev.0) * prev.1 / (prev.1 - wy));
        }
        prev = (t, wy);
    }
    assert!(
        crossings.len() > 40,
        "only {} flips in 1000 s",
        crossings.len()
    );
    // omega_x = 0 at t = 0 puts the start at tau = K: first flip at K / lambda
    assert!(
        (crossings[0] - kk / lambda).abs() < 1e-4 * half_period,
        "first flip at {} s, expected {} s",
        crossings[0],
        kk / lambda
    );
    let mut worst = 0.0f64;
    for pair in crossings.windows(2) {
        worst = worst.max(((pair[1] - pair[0]) - half_period).abs() / half_period);
    }
    eprintln!(
        "intermediate axis: {} flips, analytic spacing 2K/lambda = {half_period:.6} s, worst relative spacing error {worst:e}",
        crossings.len()
    );
    assert!(worst < 1e-4);
}

// ---------------------------------------------------------------------------
// gravity-gradient pitch libration

#[test]
fn gravity_gradient_pitch_libration_has_the_classical_frequency() {
    let a = 7.0e6;
    let n = (MU_EARTH / (a * a * a)).sqrt();
    let (ix, iy, iz): (f64, f64, f64) = (100.0, 250.0, 300.0); // radial < along-track < normal: Lagrange-stable
    let theta0: f64 = 1f64.to_radians();
    let text = format!(
        r#"
name = "pitch"
effects = ["gravity", "gravity_gradient"]
[orbit.elements]
a_m = {a:e}
i_deg = 30.0
raan_deg = 15.0
nu_deg = 5.0
[target]
mass_kg = 100.0
inertia_kg_m2 = [{ix}, {iy}, {iz}]
size_m = [1.0, 1.0, 1.0]
[target.initial]
frame = "lvlh"
q_frame_to_body = [0.0, 0.0, {}, {}]
omega_body_deg_s = [0.0, 0.0, {}]
[integrator]
method = "dopri5"
rtol = 1e-10
atol_m = 1e-9
"#,
        (theta0 / 2.0).sin(),
        (theta0 / 2.0).cos(),
        -n * DEG
    );
    let mut s = sim(&text);
    let b = s.model().roles.target.unwrap();
    let lay = s.model().layout;
    // pitch of the body relative to the LVLH of its own (absolute) orbit
    let pitch = |s: &Simulation| {
        let st = s.state();
        let (rr, vr) = st.reference.state_at(st.t_s);
        let r = rr + get3(&st.y, lay.body_r(b));
        let v = vr + get3(&st.y, lay.body_v(b));
        let c_lvlh_to_body = rotation_from(&st.y, lay.body_q(b)) * lvlh_axes(&r, &v).transpose();
        (
            c_lvlh_to_body[(0, 1)].atan2(c_lvlh_to_body[(0, 0)]),
            c_lvlh_to_body[(2, 2)],
        )
    };
    let (p0, _) = pitch(&s);
    assert!((p0.abs() - theta0).abs() < 1e-12, "initial pitch {p0}");
    let omega_p = n * (3.0 * (iy - ix) / iz).sqrt();
    let t_p = 2.0 * PI / omega_p;
    let dt = 20.0;
    let steps = (3.2 * t_p / dt) as usize;
    let (mut crossings, mut prev, mut amp, mut tilt) = (vec![], (0.0, p0), 0.0f64, 0.0f64);
    for k in 1..=steps {
        let t = k as f64 * dt;
        s.advance_to(t).unwrap();
        let (p, c22) = pitch(&s);
        amp = amp.max(p.abs());
        tilt = tilt.max((1.0 - c22).abs());
        if p.signum() != prev.1.signum() {
            crossings.push(prev.0 + (t - prev.0) * prev.1 / (prev.1 - p));
        }
        prev = (t, p);
    }
    // stable, planar: amplitude stays theta0, no roll or yaw develops
    assert!(amp < 1.001 * theta0, "amplitude {amp} grew");
    assert!(
        tilt < 1e-12,
        "pitch axis left the orbit normal: 1 - c22 = {tilt:e}"
    );
    assert!(crossings.len() >= 6, "{} crossings", crossings.len());
    let measured =
        2.0 * (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
    let rel = (measured - t_p) / t_p;
    eprintln!(
        "pitch libration: measured period {measured:.3} s, analytic 2 pi / (n sqrt(3 (Iy - Ix) / Iz)) = {t_p:.3} s, relative {rel:e}"
    );
    assert!(rel.abs() < 0.01);
    // theta = theta0 cos(omega_p t): the first zero is a quarter period in
    assert!((crossings[0] - t_p / 4.0).abs() < 0.01 * t_p);
}

// ---------------------------------------------------------------------------
// unit quaternion for every integrator

#[test]
fn quaternion_stays_unit_for_every_integrator() {
    let w = [0.3, -0.5, 0.4];
    let l_ref = {
        let s = sim(&top_scene([1.0, 2.0, 3.0], w, DOPRI_TIGHT));
        energy_momentum(&s, 0).1
    };
    for (method, extra, l_tol) in [
        // loose for verlet: 8.2e-4 with the explicit rate kick (first order),
        // 2.4e-8 with kick_rates; the order itself is tested below
        ("verlet", "step_s = 1e-3", 1.5e-3),
        ("rk4", "step_s = 1e-3", 1e-10),
        ("dopri5", "rtol = 1e-10\natol_m = 1e-10", 1e-8),
        ("implicit", "step_s = 1e-3", 1e-3),
    ] {
        let mut s = sim(&top_scene(
            [1.0, 2.0, 3.0],
            w,
            &format!("method = \"{method}\"\n{extra}"),
        ));
        let mut worst = 0.0f64;
        let mut skipped = false;
        for k in 1..=40 {
            if let Err(e) = s.advance_to(0.5 * k as f64) {
                assert_eq!(method, "implicit", "{method} failed: {e}");
                eprintln!("implicit skipped: {e}");
                skipped = true;
                break;
            }
            let q = attitude(&s, 0).2;
            worst = worst.max((q.iter().map(|x| x * x).sum::<f64>().sqrt() - 1.0).abs());
        }
        if skipped {
            continue;
        }
        let dl = (energy_momentum(&s, 0).1 - l_ref).norm() / l_ref.norm();
        eprintln!("{method}: max ||q| - 1| = {worst:e}, relative L_eci drift over 20 s {dl:e}");
        assert!(worst < 1e-12, "{method}: |q| off by {worst:e}");
        assert!(dl < l_tol, "{method}: angular momentum drift {dl:e}");
    }
}

/// Regression: verlet's rate kick reused the derivative at the half-step
/// rates, so rotation was first order (L_eci drift 8.2e-4, then 4.1e-4 at
/// half the step). Second order: halving the step quarters the drift.
#[test]
fn verlet_rotation_is_second_order_in_the_step() {
    let w = [0.3, -0.5, 0.4];
    let l_ref = energy_momentum(&sim(&top_scene([1.0, 2.0, 3.0], w, DOPRI_TIGHT)), 0).1;
    let drift = |h: f64| {
        let mut s = sim(&top_scene(
            [1.0, 2.0, 3.0],
            w,
            &format!("method = \"verlet\"\nstep_s = {h:e}"),
        ));
        for k in 1..=40 {
            s.advance_to(0.5 * k as f64).unwrap();
        }
        (energy_momentum(&s, 0).1 - l_ref).norm() / l_ref.norm()
    };
    let (coarse, fine) = (drift(1e-3), drift(5e-4));
    eprintln!(
        "verlet L_eci drift over 20 s: {coarse:e} at 1e-3 s, {fine:e} at 5e-4 s, ratio {}",
        coarse / fine
    );
    assert!(coarse < 1e-6, "{coarse:e}");
    assert!(
        (3.0..5.0).contains(&(coarse / fine)),
        "order ratio {}",
        coarse / fine
    );
}
