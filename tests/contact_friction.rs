//! Regularised Coulomb friction (paper eq. 12). A bead pressed on the top
//! face of a heavy box by a long thread to a point 1000 m below, pulled
//! sideways by a second long thread to a far chaser: both tensions are
//! nearly constant (k = 0.01 N/m), so the truth is the 1-DOF
//! m x'' = W - k_x x - mu F_n (sliding), and the creep speed where
//! mu F_n g(v) = W, v = v_s (1 - sqrt(1 - W/(mu F_n))) (below mu F_n).

use tethernet::contact::friction::{fade, force, implicit_slip};
use tethernet::math::Vec3;
use tethernet::scene;
use tethernet::sim::Simulation;

const R: f64 = 0.01;
const K_C: f64 = 1e4;
const MU: f64 = 0.1;
const L0: f64 = 900.0; // each tether segment
const EA: f64 = 9.0; // N
const M: f64 = 0.1; // bead mass, kg

struct Rig {
    sim: Simulation,
    w_n: f64,
    f_n: f64,
    k_x: f64,
}

fn rig(d1: f64, v_s: f64, integrator: &str) -> Rig {
    let d = 0.001;
    let area = std::f64::consts::PI * d * d / 4.0;
    let e = EA / area;
    let rho = M / (area * L0);
    let k = EA / L0;
    // equilibrium depth under the pressing thread (its length is 1000 + z)
    let mut z = 0.5 + R;
    let mut t2 = 0.0;
    for _ in 0..50 {
        t2 = k * (1000.0 + z - L0);
        z = 0.5 + R - (t2 / K_C).powf(2.0 / 3.0);
    }
    let toml = format!(
        r#"
name = "friction-rig"
effects = ["contact", "friction"]
[contact]
node_radius_m = {R}
stiffness_n_m1_5 = {K_C}
hysteresis_alpha_s_m = 0.3
friction_mu = {MU}
friction_v_s_m_s = {v_s}
[chaser]
mass_kg = 1e12
inertia_kg_m2 = [1e12, 1e12, 1e12]
size_m = [1.0, 1.0, 1.0]
[chaser.initial]
frame = "eci"
r_m = [{d1}, 0.0, {z}]
[target]
mass_kg = 1e12
inertia_kg_m2 = [1e12, 1e12, 1e12]
size_m = [10.0, 10.0, 1.0]
tether_point_body_m = [0.0, 0.0, -1000.0]
[target.initial]
frame = "eci"
[tether]
length_m = {len}
segments = 2
diameter_m = {d}
youngs_modulus_pa = {e}
density_kg_m3 = {rho}
damping_n_s_m = 0.0
[integrator]
{integrator}
"#,
        len = 2.0 * L0
    );
    let mut sim = Simulation::new(&scene::parse(&toml, "t").unwrap()).unwrap();
    let lay = sim.model().layout;
    let mut st = sim.state().clone();
    st.y[lay.node_r(0)..lay.node_r(0) + 3].copy_from_slice(&[0.0, 0.0, z]);
    st.y[lay.node_v(0)..lay.node_v(0) + 3].fill(0.0);
    sim.set_state(st).unwrap();
    let m = sim.rigging().masses.node_kg[0];
    assert!((m - M).abs() < 1e-9, "bead mass {m}");
    Rig {
        sim,
        w_n: k * (d1 - L0),
        f_n: t2,
        // pull thread stiffness plus the pressing thread's tilt
        k_x: k + t2 / (1000.0 + z),
    }
}

fn x_of(s: &Simulation) -> f64 {
    s.state().y[s.model().layout.node_r(0)]
}

#[test]
fn pulled_above_mu_fn_it_slides_with_the_coulomb_acceleration() {
    for (v_s, integ) in [
        (1e-5, "method = \"verlet\""),
        (1e-3, "method = \"dopri5\"\nrtol = 1e-9\natol_m = 1e-12"),
    ] {
        let mut r = rig(950.0, v_s, integ);
        let a0 = (r.w_n - MU * r.f_n) / M;
        assert!(a0 > 3.0);
        let t = 0.3;
        r.sim.advance_to(t).unwrap();
        let w = (r.k_x / M).sqrt();
        let x_true = a0 / (w * w) * (1.0 - (w * t).cos());
        let x = x_of(&r.sim);
        assert!(
            (x - x_true).abs() < 5e-3 * x_true,
            "{integ}: slid {x} m, Coulomb predicts {x_true} m"
        );
    }
}

#[test]
fn sliding_node_decelerates_at_mu_fn_over_m() {
    // no pull (chaser at the thread's slack length): a node sliding at 0.2 m/s stops
    let mut r = rig(L0, 1e-5, "method = \"verlet\"");
    let lay = r.sim.model().layout;
    let mut st = r.sim.state().clone();
    st.y[lay.node_v(0)] = 0.2;
    r.sim.set_state(st).unwrap();
    r.sim.advance_to(0.1).unwrap();
    let v = r.sim.state().y[lay.node_v(0)];
    let v_true = 0.2 - MU * r.f_n / M * 0.1;
    assert!(
        (v - v_true).abs() < 2e-3 * 0.2,
        "v = {v}, expected {v_true}"
    );
}

#[test]
fn below_mu_fn_it_creeps_at_the_regularised_speed_with_steps_not_bound_by_v_s() {
    // verlet: locally implicit friction kick; implicit: the contact blocks
    // in its matrix, at a fixed step 10^3 x the explicit friction bound
    for integ in [
        "method = \"verlet\"",
        "method = \"implicit\"\nstep_s = 2e-3",
    ] {
        creeps_at_the_regularised_speed(integ);
    }
}

fn creeps_at_the_regularised_speed(integ: &str) {
    let v_s = 1e-5;
    let mut r = rig(905.0, v_s, integ);
    let ratio = r.w_n / (MU * r.f_n);
    assert!(ratio > 0.3 && ratio < 0.7);
    r.sim.advance_to(5.0).unwrap();
    let (x0, s0) = (x_of(&r.sim), r.sim.state().work.steps);
    let mut diss = r.sim.outputs().energy.dissipated_j;
    for k in 1..=10 {
        r.sim.advance_to(5.0 + k as f64).unwrap();
        let d = r.sim.outputs().energy.dissipated_j;
        assert!(
            d >= diss - 1e-15,
            "dissipated energy went down: {diss} -> {d}"
        );
        diss = d;
    }
    let v = (x_of(&r.sim) - x0) / 10.0;
    let v_true = v_s * (1.0 - (1.0 - ratio).sqrt());
    eprintln!("{integ}: creep {v:e} m/s, law {v_true:e} m/s");
    assert!(
        (v - v_true).abs() < 0.02 * v_true,
        "{integ}: creep {v} m/s, law gives {v_true} m/s"
    );
    assert!(v <= ratio * v_s, "creep {v} faster than W v_s / (mu F_n)");
    let steps_per_s = (r.sim.state().work.steps - s0) as f64 / 10.0;
    let explicit_bound = 2.0 * M * v_s / (MU * r.f_n);
    assert!(
        steps_per_s * explicit_bound < 0.01,
        "{integ}: {steps_per_s} steps/s; an explicit kick needs h < {explicit_bound} s"
    );
}

#[test]
fn friction_law_kernel_matches_eq_12_and_never_feeds_energy() {
    let v_s = 1e-4;
    assert_eq!(fade(0.0, v_s), 0.0);
    assert_eq!(fade(v_s, v_s), 1.0);
    assert!((fade(0.5 * v_s, v_s) - 0.75).abs() < 1e-15);
    for i in 0..200 {
        let s = Vec3::new((i as f64 * 0.37).sin(), (i as f64 * 0.11).cos(), 0.0)
            * 3e-4
            * (i as f64 / 200.0);
        let (f, p) = force(&s, 0.3, 2.0, v_s);
        assert!(p >= 0.0 && f.dot(&s) <= 0.0);
        assert!(f.norm() <= 0.3 * 2.0 * (1.0 + 1e-15));
    }
    // implicit kick: the root solves sigma1 + beta g(sigma1) = sigma0, in [0, sigma0]
    for &beta in &[1e-7, 1e-5, 1e-3, 1.0] {
        for i in 0..=40 {
            let s0 = 5e-4 * i as f64 / 40.0;
            let s1 = implicit_slip(s0, beta, v_s);
            assert!((0.0..=s0).contains(&s1));
            let res = s1 + beta * fade(s1, v_s) - s0;
            assert!(
                res.abs() < 1e-12 * (1.0 + s0 / v_s) * v_s.max(beta),
                "beta {beta}, s0 {s0}: residual {res}"
            );
        }
    }
}
