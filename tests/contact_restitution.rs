//! Hunt-Crossley normal contact: a single free node (the one bead of a
//! slack two-segment tether) dropped on the top face of a heavy box.
//! Truth: the first integral of m x'' = -k x^1.5 (1 + a x'), a = 1.5 alpha:
//! u du / (1 + a u) = -(k/m) x^1.5 dx integrates to zero over a bounce, so
//! the rebound speed e v solves G(v) = G(-e v), G(u) = u/a - ln(1 + a u)/a^2,
//! independent of k and m; to first order e = 1 - alpha v (paper eq. 8).

mod common;

use tethernet::contact::hunt_crossley::{elastic_energy, normal_force};
use tethernet::scene;
use tethernet::sim::Simulation;

const R_NODE: f64 = 0.01;
const K_C: f64 = 1e4;

/// A 10 x 10 x 1 m box at the origin, a far chaser, a slack 2-segment
/// tether between them whose bead is the test node.
fn bead_scene(alpha: f64) -> String {
    bead_scene_with(alpha, "method = \"dopri5\"\nrtol = 1e-10\natol_m = 1e-12")
}

/// The bead scene with the `[integrator]` body `integrator`.
fn bead_scene_with(alpha: f64, integrator: &str) -> String {
    format!(
        r#"
name = "bead-drop"
effects = ["contact"]
[contact]
node_radius_m = {R_NODE}
stiffness_n_m1_5 = {K_C}
hysteresis_alpha_s_m = {alpha}
[chaser]
mass_kg = 1e9
inertia_kg_m2 = [1e9, 1e9, 1e9]
size_m = [1.0, 1.0, 1.0]
[chaser.initial]
frame = "eci"
r_m = [0.0, 0.0, 20.0]
[target]
mass_kg = 1e9
inertia_kg_m2 = [1e9, 1e9, 1e9]
size_m = [10.0, 10.0, 1.0]
[target.initial]
frame = "eci"
[tether]
length_m = 100.0
segments = 2
diameter_m = 0.001
youngs_modulus_pa = 1e9
density_kg_m3 = 1000.0
damping_n_s_m = 0.0
[integrator]
{integrator}
"#
    )
}

fn sim(toml: &str) -> Simulation {
    Simulation::new(&scene::parse(toml, "test").unwrap()).unwrap()
}

/// Put the bead at height `z` [m] with vertical velocity `vz` [m/s].
fn place(s: &mut Simulation, z: f64, vz: f64) {
    let lay = s.model().layout;
    let mut st = s.state().clone();
    st.y[lay.node_r(0)..lay.node_r(0) + 3].copy_from_slice(&[0.0, 0.0, z]);
    st.y[lay.node_v(0)..lay.node_v(0) + 3].copy_from_slice(&[0.0, 0.0, vz]);
    s.set_state(st).unwrap();
}

fn vz(s: &Simulation) -> f64 {
    s.state().y[s.model().layout.node_v(0) + 2]
}

fn bounce(alpha: f64, v: f64) -> f64 {
    bounce_in(&bead_scene(alpha), v)
}

fn bounce_in(toml: &str, v: f64) -> f64 {
    let mut s = sim(toml);
    let top = 0.5 + R_NODE;
    place(&mut s, top + 1e-4, -v);
    s.advance_to(1e-4 / v + 0.2).unwrap();
    assert!(
        s.state().y[s.model().layout.node_r(0) + 2] > top,
        "bead left the face"
    );
    vz(&s) / v
}

#[test]
fn restitution_follows_one_minus_alpha_v() {
    common::assert_restitution_law(bounce, 0.2, &[0.02, 0.05, 0.1, 0.15], 0.05);
}

#[test]
fn verlet_bounce_converges_to_the_first_integral() {
    // verlet kicks the normal damping backward Euler after each velocity
    // kick: at 1 ms (about 40 substeps per impact at 0.3 m/s) and 0.1 ms
    // the rebound meets the first integral's; measured worst 1.1e-4 and
    // 3.8e-7 (alpha 2 s/m, 0.3 m/s)
    for alpha in [0.2, 2.0] {
        for v in [0.05, 0.15, 0.3] {
            let truth = common::hunt_crossley_restitution(alpha, v);
            for (step_s, tol) in [(1e-3, 5e-4), (1e-4, 2e-6)] {
                let verlet = format!("method = \"verlet\"\nstep_s = {step_s:e}");
                let e = bounce_in(&bead_scene_with(alpha, &verlet), v);
                assert!(
                    (e - truth).abs() < tol,
                    "alpha {alpha} s/m, v {v} m/s, h {step_s} s: e = {e}, first integral {truth}"
                );
            }
        }
    }
}

#[test]
fn elastic_bounce_without_hysteresis_keeps_the_speed() {
    let e = bounce(0.0, 0.1);
    assert!((e - 1.0).abs() < 1e-6, "alpha = 0: e = {e}");
}

#[test]
fn force_is_zero_at_zero_depth_and_never_pulls() {
    for &xd in &[-100.0, -1.0, 0.0, 1.0, 100.0] {
        assert_eq!(normal_force(0.0, xd, K_C, 100.0), (0.0, 0.0));
        assert_eq!(normal_force(-1e-3, xd, K_C, 100.0), (0.0, 0.0));
    }
    assert_eq!(elastic_energy(-1e-3, K_C), 0.0);
    for i in 1..=50 {
        let x = 1e-5 * i as f64;
        for j in -50..=50 {
            let xd = 0.1 * j as f64;
            let (f, p) = normal_force(x, xd, K_C, 1.5 * 0.3 * K_C);
            assert!(
                f >= 0.0 && p >= 0.0,
                "x = {x}, x_dot = {xd}: F = {f}, P = {p}"
            );
        }
    }
    // elastic part is the energy's derivative: k x^1.5 = d/dx (k x^2.5 / 2.5)
    let (x, dx) = (2e-3, 1e-8);
    let de = (elastic_energy(x + dx, K_C) - elastic_energy(x - dx, K_C)) / (2.0 * dx);
    assert!((de - normal_force(x, 0.0, K_C, 0.0).0).abs() < 1e-6 * de);
}

#[test]
fn impact_force_rises_from_zero_and_is_not_impulsive() {
    let v = 0.1;
    let mut s = sim(&bead_scene(0.2));
    place(&mut s, 0.5 + R_NODE + 1e-5, -v);
    let (mut t, dt) = (0.0, 2e-4);
    let mut forces = vec![];
    while t < 0.1 {
        t += dt;
        s.advance_to(t).unwrap();
        let o = s.outputs();
        // force of the node on the target points into the box (-z): never pulls
        assert!(
            o.contact_force_n[2] <= 0.0,
            "t = {t}: F_z = {}",
            o.contact_force_n[2]
        );
        forces.push((-o.contact_force_n[2], o.contact_count));
    }
    let peak = forces.iter().map(|f| f.0).fold(0.0, f64::max);
    let first = forces.iter().find(|f| f.1 > 0).expect("contact happened").0;
    assert!(
        first < 0.05 * peak,
        "first contact force {first} N vs peak {peak} N"
    );
    let jump = forces
        .windows(2)
        .map(|w| (w[1].0 - w[0].0).abs())
        .fold(0.0, f64::max);
    assert!(
        jump < 0.1 * peak,
        "largest change between samples {jump} N, peak {peak} N"
    );
    assert!(
        s.outputs().contact_impact,
        "impact latched after separation"
    );
    assert_eq!(s.outputs().contact_count, 0);
}
