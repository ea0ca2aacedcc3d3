//! Body-body Hunt-Crossley contact (effect `body_contact`): a 1 m cube (the
//! chaser) dropped flat on a heavy 10 x 10 x 1 m slab (the target).
//! Truth: with n manifold points of equal depth x, m x'' = -n k x^1.5 (1 +
//! a x'), a = 1.5 alpha, whose first integral gives the rebound ratio e(v)
//! independent of n, k and m (as for a node, tests/contact_restitution.rs);
//! under a steady push F the resting depth is (F / (n k))^(2/3). The slab
//! weighs 1e16 kg (inertia 1e18 kg m^2), so the push moves it by 1e-9 m in
//! 140 s.

mod common;

use tethernet::forces::external::Inputs;
use tethernet::math::Vec3;
use tethernet::sim::Simulation;

const K_C: f64 = 1e6;
const M_CUBE: f64 = 100.0;

/// The cube at height `z` [m] (centre), moving at `vz` [m/s], attitude
/// `q` (ECI -> body, `[x, y, z, w]`); a slack tether, no gravity.
fn scene(alpha: f64, x: f64, z: f64, vz: f64, q: [f64; 4]) -> String {
    format!(
        r#"
name = "box-drop"
effects = ["body_contact"]
[body_contact]
stiffness_n_m1_5 = {K_C}
hysteresis_alpha_s_m = {alpha}
[chaser]
mass_kg = {M_CUBE}
inertia_kg_m2 = [16.7, 16.7, 16.7]
size_m = [1.0, 1.0, 1.0]
[chaser.initial]
frame = "eci"
r_m = [{x}, 0.0, {z}]
v_m_s = [0.0, 0.0, {vz}]
q_frame_to_body = {q:?}
[target]
mass_kg = 1e16
inertia_kg_m2 = [1e18, 1e18, 1e18]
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
method = "dopri5"
rtol = 1e-10
atol_m = 1e-12
"#
    )
}

const FLAT: [f64; 4] = [0.0, 0.0, 0.0, 1.0];
/// Resting height of the cube's centre on the slab's top face [m].
const TOP: f64 = 0.5 + 0.5;

fn cube_v(s: &Simulation) -> Vec3 {
    let lay = s.model().layout;
    let c = s.model().roles.chaser.unwrap();
    tethernet::math::vec3_at(&s.state().y, lay.body_v(c))
}

fn cube_r(s: &Simulation) -> Vec3 {
    let lay = s.model().layout;
    let c = s.model().roles.chaser.unwrap();
    tethernet::math::vec3_at(&s.state().y, lay.body_r(c))
}

fn bounce(alpha: f64, v: f64) -> f64 {
    let mut s = common::sim(&scene(alpha, 0.0, TOP + 1e-4, -v, FLAT));
    s.advance_to(1e-4 / v + 0.2).unwrap();
    assert!(cube_r(&s).z > TOP, "the cube left the slab");
    assert!(s.outputs().body_distance_m > 0.0);
    cube_v(&s).z / v
}

#[test]
fn a_box_dropped_flat_on_a_box_rebounds_as_hunt_crossley_predicts() {
    common::assert_restitution_law(bounce, 0.2, &[0.05, 0.1, 0.2, 0.4], 0.1);
    let e = bounce(0.0, 0.2);
    assert!((e - 1.0).abs() < 1e-6, "alpha = 0: e = {e}");
}

#[test]
fn a_pushed_box_rests_at_the_hertz_depth_and_does_not_drift() {
    // yawed 30 deg and off centre: the manifold is the clipped face
    let (s30, c30) = (15f64.to_radians().sin(), 15f64.to_radians().cos());
    let mut s = common::sim(&scene(2.0, 4.0, TOP, 0.0, [0.0, 0.0, s30, c30]));
    let push_n = 400.0;
    s.set_inputs(Inputs {
        rcs_force_body_n: Vec3::new(0.0, 0.0, -push_n),
        ..Default::default()
    })
    .unwrap();
    s.advance_to(40.0).unwrap();
    let (r0, q0) = (cube_r(&s), attitude(&s));
    let depth = (push_n / (4.0 * K_C)).powf(2.0 / 3.0);
    assert!(
        ((TOP - r0.z) / depth - 1.0).abs() < 1e-6,
        "depth {} m, (F / 4k)^(2/3) = {depth} m",
        TOP - r0.z
    );
    assert!(
        (r0.x - 4.0).abs() < 1e-9 && r0.y.abs() < 1e-9,
        "slid to {r0:?}"
    );
    let o = s.outputs();
    assert!((o.body_contact_force_n / push_n - 1.0).abs() < 1e-6);
    assert!(
        (o.body_distance_m + depth).abs() < 1e-9,
        "{}",
        o.body_distance_m
    );
    s.advance_to(140.0).unwrap();
    let (r1, q1) = (cube_r(&s), attitude(&s));
    assert!((r1 - r0).norm() < 1e-9, "drifted {:e} m", (r1 - r0).norm());
    assert!((q1 - q0).norm() < 1e-9, "turned {:e}", (q1 - q0).norm());
}

fn attitude(s: &Simulation) -> nalgebra::Vector4<f64> {
    let lay = s.model().layout;
    let c = s.model().roles.chaser.unwrap();
    let q = lay.body_q(c);
    nalgebra::Vector4::from_column_slice(&s.state().y[q..q + 4])
}

#[test]
fn a_corner_first_impact_stays_finite_and_keeps_the_books() {
    // the cube's diagonal (1, 1, 1) turned onto -z: a corner hits first
    let turn =
        nalgebra::UnitQuaternion::rotation_between(&Vec3::new(1.0, 1.0, 1.0), &-Vec3::z()).unwrap();
    // ECI -> body is the inverse of body -> ECI
    let q = turn.inverse();
    let corner = 0.5 * 3f64.sqrt();
    let v = 1.0;
    let mut s = common::sim(&scene(
        0.2,
        0.0,
        0.5 + corner + 1e-3,
        -v,
        [q.i, q.j, q.k, q.w],
    ));
    let e0 = s.energy();
    let total = |e: &tethernet::diagnostics::Energy| e.kinetic_j + e.elastic_j + e.dissipated_j;
    let (mut t, mut peak, mut deepest) = (0.0, 0.0f64, 0.0f64);
    while t < 1.5 {
        t += 1e-3;
        s.advance_to(t).unwrap();
        let o = s.outputs();
        assert!(o.body_contact_force_n.is_finite() && cube_r(&s).iter().all(|x| x.is_finite()));
        peak = peak.max(o.body_contact_force_n);
        deepest = deepest.max(-o.body_distance_m);
        let e = s.energy();
        assert!(
            (total(&e) - total(&e0)).abs() < 1e-6 * e0.kinetic_j,
            "t = {t}: books off by {:e} J",
            total(&e) - total(&e0)
        );
    }
    // it hit, and it went away turning and slower (hysteresis)
    assert!(
        peak > 0.0 && deepest > 0.0 && deepest < 0.05,
        "peak {peak} N, depth {deepest} m"
    );
    let e1 = s.energy();
    assert!(e1.dissipated_j > 0.0 && e1.elastic_j == 0.0);
    assert!(cube_v(&s).z > 0.0, "the cube bounced: v = {:?}", cube_v(&s));
    assert!(e1.kinetic_j < e0.kinetic_j);
}

/// `bounce` with contact stiffness `k_c` \[N/m^1.5\] under the
/// `[integrator]` body `integrator`.
fn bounce_with(alpha: f64, v: f64, k_c: f64, integrator: &str) -> f64 {
    let text = scene(alpha, 0.0, TOP + 1e-4, -v, FLAT)
        .replace(
            &format!("stiffness_n_m1_5 = {K_C}"),
            &format!("stiffness_n_m1_5 = {k_c:e}"),
        )
        .replace(
            "method = \"dopri5\"\nrtol = 1e-10\natol_m = 1e-12",
            integrator,
        );
    let mut s = common::sim(&text);
    s.advance_to(1e-4 / v + 0.2).unwrap();
    assert!(cube_r(&s).z > TOP, "the cube left the slab");
    cube_v(&s).z / v
}

/// The rebound under `integrator` against the Hunt-Crossley first
/// integral, within 0.02, for k_c 1e6..1e10 N/m^1.5, elastic and lossy.
fn assert_bounces(integrator: &str) {
    for k_c in [1e6, 1e8, 1e10] {
        for (alpha, v) in [(0.0, 0.5), (0.2, 0.1), (0.2, 0.4)] {
            let e = bounce_with(alpha, v, k_c, integrator);
            let ex = common::hunt_crossley_restitution(alpha, v);
            println!("k_c {k_c:e}, alpha {alpha}, v {v}: e = {e:.5}, first integral {ex:.5}");
            assert!(
                (e - ex).abs() < 0.02,
                "{integrator}: k_c = {k_c:e}, alpha = {alpha}, v = {v} m/s: e = {e}, first integral gives {ex}"
            );
        }
    }
}

/// Body contact in verlet's step bound: the substep of this scene is set
/// by its soft tether (about 0.025 s), far beyond what the contact
/// allows, and without the pair in the bound the cube left the slab
/// faster than it came (e = 8.0 at k_c = 1e6 and 0.5 m/s). The truth is
/// the Hunt-Crossley first integral, as for dopri5 above, to the accuracy
/// of a leapfrog that resolves the impact.
#[test]
fn verlet_bounces_a_box_as_hunt_crossley_predicts_at_any_stiffness() {
    assert_bounces("method = \"verlet\"");
}

/// The implicit scheme takes body contact explicitly (its Jacobian holds
/// the threads), so the contact's bound caps its step as it does
/// verlet's: at the scene's 1 ms step and k_c = 1e10 the cube left at
/// e = 5.3 before.
#[test]
fn implicit_bounces_a_box_as_hunt_crossley_predicts_at_any_stiffness() {
    assert_bounces("method = \"implicit\"\nstep_s = 1e-3");
}
