//! Thread-against-body contact (`contact.threads`): a net of 3 x 3 knots
//! (1 m mesh, 2 cm threads) falls flat onto the ridge of a 3 x 4 x 3 m box
//! turned 45 degrees about y; each row's first thread crosses the ridge at
//! mid-span, every knot is over a sloped face, none on the ridge. Without
//! thread contact the net falls through the ridge; with it the threads
//! stop on it at any speed up to 20 m/s, the force is the Hunt-Crossley
//! force of the capsule's depth, and momentum and the energy ledger close.

use tethernet::diagnostics::momentum;
use tethernet::scene;
use tethernet::sim::Simulation;

const K_C: f64 = 1e7;
const RADIUS_M: f64 = 0.01;
/// Height of the turned box's ridge above its centre \[m\].
const RIDGE_M: f64 = 1.5 * std::f64::consts::SQRT_2;

/// The scene: net centre at (0.5, 0, ridge + `gap`), falling at `v` m/s.
fn scene_text(
    threads: bool,
    gap: f64,
    v: f64,
    target_kg: f64,
    effects: &str,
    integrator: &str,
) -> String {
    let z = RIDGE_M + gap;
    let s = std::f64::consts::FRAC_PI_8.sin();
    let c = std::f64::consts::FRAC_PI_8.cos();
    let (ixz, iy) = (target_kg * 25.0 / 12.0, target_kg * 18.0 / 12.0);
    format!(
        r#"
name = "ridge"
effects = [{effects}]
[contact]
node_radius_m = 0.02
stiffness_n_m1_5 = {K_C}
hysteresis_alpha_s_m = 0.1
friction_mu = {mu}
friction_v_s_m_s = 1e-3
threads = {threads}
[target]
mass_kg = {target_kg}
inertia_kg_m2 = [{ixz}, {iy}, {ixz}]
size_m = [3.0, 4.0, 3.0]
[target.initial]
frame = "eci"
q_frame_to_body = [0.0, {s}, 0.0, {c}]
[net]
topology = "planar"
size_m = 2.0
mesh_m = 1.0
mass_kg = 0.09
youngs_modulus_pa = 1e8
density_kg_m3 = 10.0
damping_ratio = 0.1
[net.threads]
perimeter_diameter_m = {d}
median_diameter_m = {d}
other_diameter_m = {d}
[net.initial]
frame = "eci"
center_m = [0.5, 0.0, {z}]
shoot_axis = [0.0, 0.0, 1.0]
fold_scale = 1.0
velocity_m_s = [0.0, 0.0, {vz}]
[integrator]
{integrator}
"#,
        mu = if effects.contains("friction") {
            0.3
        } else {
            0.0
        },
        d = 2.0 * RADIUS_M,
        vz = -v,
    )
}

fn sim(text: &str) -> Simulation {
    Simulation::new(&scene::parse(text, "ridge").unwrap()).unwrap_or_else(|e| panic!("{e}"))
}

/// Lowest height of the middle row's crossing thread's mid-point over the
/// ridge \[m\] while the net falls for 0.25 s.
fn lowest_midpoint(s: &mut Simulation) -> f64 {
    let lay = s.model().layout;
    // knots (1, 0) and (1, 1), row-major: nodes 3 and 4
    let z = |y: &[f64], k: usize| y[lay.node_r(k) + 2];
    let mut low = f64::INFINITY;
    for k in 1..=500 {
        s.advance_to(k as f64 * 5e-4).unwrap();
        let y = &s.state().y;
        low = low.min(0.5 * (z(y, 3) + z(y, 4)) - RIDGE_M);
    }
    low
}

#[test]
fn a_falling_thread_stops_on_the_ridge_at_any_speed_up_to_20_m_s() {
    for v in [0.5, 2.0, 5.0, 10.0, 20.0] {
        let mut s = sim(&scene_text(
            true,
            0.05,
            v,
            1e6,
            "\"contact\"",
            "method = \"verlet\"",
        ));
        let low = lowest_midpoint(&mut s);
        println!("{v} m/s: lowest thread axis {low:.5} m over the ridge");
        assert!(
            low > -RADIUS_M,
            "{v} m/s: the thread's axis went {low} m below the ridge"
        );
        assert!(
            low < RADIUS_M,
            "{v} m/s: it never reached the ridge ({low} m)"
        );
    }
    // without thread contact the same net falls through the ridge
    let mut s = sim(&scene_text(
        false,
        0.05,
        2.0,
        1e6,
        "\"contact\"",
        "method = \"verlet\"",
    ));
    let low = lowest_midpoint(&mut s);
    println!("without thread contact, 2 m/s: {low:.3} m");
    assert!(
        low < -0.3,
        "no thread contact: the thread passes the ridge ({low} m)"
    );
}

#[test]
fn the_force_is_the_hunt_crossley_force_of_the_capsules_depth() {
    // at rest, the thread's axis 4 mm over the ridge: depth 6 mm, no rate
    let gap = 0.004;
    let mut s = sim(&scene_text(
        true,
        gap,
        0.0,
        1e6,
        "\"contact\"",
        "method = \"verlet\"",
    ));
    let o = s.outputs();
    let x = RADIUS_M - gap;
    let f = K_C * x.powf(1.5);
    let f = 3.0 * f;
    assert_eq!(
        o.contact_count, 3,
        "a thread of each row on the ridge, no knot on the box"
    );
    assert!(o.contact_force_n[0].abs() < 1e-12 * f && o.contact_force_n[1].abs() < 1e-12 * f);
    assert!(
        (o.contact_force_n[2] + f).abs() < 1e-9 * f,
        "{} vs {}",
        o.contact_force_n[2],
        -f
    );
    let rec = s.contact_scratch().records[0];
    assert!(
        (rec.w_other - 0.5).abs() < 1e-12,
        "shared half and half at mid-span"
    );
    assert!((rec.depth_m - x).abs() < 1e-15);
    assert!(o.energy.elastic_j > 0.0);
    let e = 3.0 * K_C * x.powf(2.5) / 2.5;
    assert!(
        (o.energy.elastic_j - e).abs() < 1e-9 * e,
        "the contact's stored energy"
    );
}

#[test]
fn momentum_is_conserved_with_friction_on_a_free_cube() {
    let text = scene_text(
        true,
        0.05,
        3.0,
        2.0,
        "\"contact\", \"friction\"",
        "method = \"verlet\"",
    );
    let mut s = sim(&text);
    let (p0, l0) = momentum(s.model(), &s.rigging().masses, &s.state().y);
    for k in 1..=100 {
        s.advance_to(k as f64 * 2e-3).unwrap();
    }
    assert!(s.outputs().contact_impact);
    let (p1, l1) = momentum(s.model(), &s.rigging().masses, &s.state().y);
    assert!(
        (p1 - p0).norm() < 1e-12 * (1.0 + p0.norm()),
        "linear {p0:?} -> {p1:?}"
    );
    assert!(
        (l1 - l0).norm() < 1e-10 * (1.0 + l0.norm()),
        "angular {l0:?} -> {l1:?}"
    );
}

#[test]
fn the_energy_ledger_closes_with_thread_contact() {
    let dopri = "method = \"dopri5\"\nrtol = 1e-10\natol_m = 1e-12";
    let mut s = sim(&scene_text(true, 0.02, 1.0, 2.0, "\"contact\"", dopri));
    let e0 = s.outputs().energy;
    let mut worst: f64 = 0.0;
    for k in 1..=60 {
        s.advance_to(k as f64 * 2e-3).unwrap();
        let o = s.outputs();
        worst = worst.max((o.energy.balance_j() - e0.balance_j()).abs());
    }
    assert!(s.outputs().contact_impact);
    println!("ledger drift {worst:.3e} J of {:.3e} J", e0.kinetic_j);
    assert!(
        worst < 1e-6 * e0.kinetic_j,
        "ledger drift {worst} J of {} J",
        e0.kinetic_j
    );
}

#[test]
fn the_thread_cache_gives_the_brute_force_trajectory_bit_for_bit() {
    let run = |brute: bool| {
        let text = scene_text(
            true,
            0.05,
            3.0,
            2.0,
            "\"contact\", \"friction\"",
            "method = \"verlet\"",
        );
        let mut s = sim(&text);
        s.set_contact_brute_force(brute);
        s.advance_to(0.15).unwrap();
        assert!(s.outputs().contact_impact);
        s.state().y.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
    };
    assert_eq!(run(false), run(true));
}

/// The same from 3 m above the ridge at 12 m/s: the net starts beyond the
/// far test's reach (no thread can come near a box while the point tree's
/// root sphere is out of every box's), passes into it and lands.
#[test]
fn the_far_test_gives_the_brute_force_trajectory_bit_for_bit() {
    let run = |brute: bool| {
        let effects = "\"contact\", \"friction\"";
        let mut s = sim(&scene_text(
            true,
            3.0,
            12.0,
            2.0,
            effects,
            "method = \"verlet\"",
        ));
        s.set_contact_brute_force(brute);
        s.advance_to(0.1).unwrap();
        assert!(!s.outputs().contact_impact, "still far at 0.1 s");
        s.advance_to(0.4).unwrap();
        assert!(s.outputs().contact_impact, "landed by 0.4 s");
        s.state().y.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
    };
    assert_eq!(run(false), run(true));
}

#[test]
fn friction_on_the_ridge_follows_the_regularised_law_at_the_contact_points_velocity() {
    // at rest on the ridge, 6 mm deep; each crossing thread's ends slide
    // along the ridge (y) at a and b: the contact point at mid-span slips
    // at (a + b) / 2, in the creep regime (below v_s = 1 mm/s) or sliding
    let (mu, v_s, gap) = (0.3, 1e-3, 0.004);
    let f_n = K_C * (RADIUS_M - gap).powf(1.5);
    let law = |slip: f64| {
        mu * f_n
            * if slip < v_s {
                (slip / v_s) * (2.0 - slip / v_s)
            } else {
                1.0
            }
    };
    for (a, b) in [(3e-4, 3e-4), (0.0, 6e-4), (3e-3, 3e-3), (-1e-3, 3e-4)] {
        let text = scene_text(
            true,
            gap,
            0.0,
            1e6,
            "\"contact\", \"friction\"",
            "method = \"verlet\"",
        );
        let mut s = sim(&text);
        let lay = s.model().layout;
        let mut st = s.state().clone();
        for row in 0..3 {
            for (k, v) in [(3 * row, a), (3 * row + 1, b), (3 * row + 2, b)] {
                st.y[lay.node_v(k) + 1] = v;
            }
        }
        s.set_state(st).unwrap();
        let o = s.outputs();
        let slip: f64 = 0.5 * (a + b);
        let expected = law(slip.abs());
        assert_eq!(o.contact_count, 3);
        for rec in &s.contact_scratch().records {
            assert!(
                (rec.f_n - f_n).abs() < 1e-9 * f_n,
                "no normal rate: the static force"
            );
            let f_t = rec.f_t_eci;
            assert!(
                f_t.x.abs() < 1e-15 && f_t.z.abs() < 1e-15,
                "along the ridge: {f_t:?}"
            );
            assert!(
                (f_t.y + slip.signum() * expected).abs() < 1e-9 * expected,
                "{a}, {b}: {} vs {}",
                f_t.y,
                -expected
            );
        }
        // the box takes the reactions: friction along +slip
        assert!((o.contact_force_n[1] - 3.0 * slip.signum() * expected).abs() < 1e-9 * expected);
    }
}
