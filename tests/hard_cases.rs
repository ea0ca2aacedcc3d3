//! Hard cases of the net capture stay numerically stable (issue 4): a
//! capture-like scene (the IOD net of paper Table 1, folded, shot by four
//! bullets at a 0.5 m box 2 m ahead, tether from the chaser to the net
//! centre, Hunt-Crossley contact with regularised friction, closing ring on
//! the mouth, free space) is pushed to each hard case and must run without a
//! non-finite value while the energy ledger
//!   E(t) + dissipated(t) - external work(t) = E(0)
//! closes. The truths are conservation laws (energy balance, total mass,
//! linear momentum in free space), the stability bound's independence of the
//! friction threshold, agreement between communication steps and between
//! integrators, and the geometry of an edge hit; no number is copied from
//! the code's output.
//!
//! Ledger tolerances are relative to the shot's kinetic energy E_k0 (the
//! bullets' and nothing else at t = 0): verlet's energy error is O(h^2) and
//! bounded (symplectic between contact events); what it gives here was
//! measured and each bound leaves a margin of about 3 to 10 over it.

mod common;

use tethernet::diagnostics::momentum;
use tethernet::forces::external::Inputs;
use tethernet::math::Vec3;
use tethernet::sim::Simulation;

/// The knobs a hard case turns on the base capture scene.
#[derive(Clone)]
struct Case {
    /// Target body rates [deg/s].
    omega_deg_s: [f64; 3],
    /// Factor on the threads' Young's modulus (net, tether, ring).
    e_factor: f64,
    /// Friction on (mu = 0.1) or off.
    friction: bool,
    /// Friction threshold v_s [m/s].
    v_s_m_s: f64,
    /// Target centre [m].
    target_r_m: [f64; 3],
    /// Bullet shooting speed [m/s].
    bullet_speed_m_s: f64,
    /// `[integrator]` body.
    integrator: String,
}

impl Default for Case {
    fn default() -> Self {
        Self {
            omega_deg_s: [1.0, -5.0, 1.0],
            e_factor: 1.0,
            friction: true,
            v_s_m_s: 1e-4,
            // front face 2 m ahead of the folded net at y = 0.55 m
            target_r_m: [0.0, 2.8, 0.0],
            bullet_speed_m_s: 2.0,
            integrator: "method = \"verlet\"".into(),
        }
    }
}

/// Base capture scene: Table 1 values, free space, closing ring of 2 mm.
fn scene(c: &Case) -> String {
    let e = 25e9 * c.e_factor;
    let effects = if c.friction {
        "[\"contact\", \"friction\"]"
    } else {
        "[\"contact\"]"
    };
    let mu = if c.friction { 0.1 } else { 0.0 };
    let [wx, wy, wz] = c.omega_deg_s;
    let [tx, ty, tz] = c.target_r_m;
    let v_s = c.v_s_m_s;
    let integrator = &c.integrator;
    let speed = c.bullet_speed_m_s;
    let mut bullets = String::new();
    for node in [0, 10, 110, 120] {
        bullets += &format!(
            "[[bullet]]\nmass_kg = 0.07\ninertia_kg_m2 = [2e-5, 2e-5, 1e-5]\nnode = {node}\nspeed_m_s = {speed}\ndivergence_deg = 30.0\n"
        );
    }
    format!(
        r#"
name = "hard"
effects = {effects}
[contact]
node_radius_m = 0.01
stiffness_n_m1_5 = 500.0
hysteresis_alpha_s_m = 0.5
friction_mu = {mu}
friction_v_s_m_s = {v_s}
[chaser]
mass_kg = 150.0
inertia_kg_m2 = [25.0, 25.0, 25.0]
size_m = [1.0, 1.0, 1.0]
tether_point_body_m = [0.0, 0.5, 0.0]
[target]
mass_kg = 83.0
inertia_kg_m2 = [3.458, 3.458, 3.458]
size_m = [0.5, 0.5, 0.5]
[target.initial]
r_m = [{tx}, {ty}, {tz}]
omega_body_deg_s = [{wx}, {wy}, {wz}]
[tether]
length_m = 5.0
segments = 10
diameter_m = 0.002
youngs_modulus_pa = {e}
density_kg_m3 = 1390.0
damping_ratio = 0.3
from = "chaser"
to = "net"
[net]
topology = "planar"
size_m = 2.0
mesh_m = 0.2
mass_kg = 0.14
youngs_modulus_pa = {e}
density_kg_m3 = 1390.0
damping_ratio = 0.3
[net.threads]
perimeter_diameter_m = 0.002
median_diameter_m = 0.002
other_diameter_m = 0.0005
[net.initial]
center_m = [0.0, 0.55, 0.0]
shoot_axis = [0.0, 1.0, 0.0]
fold_scale = 0.1
[net.closing]
diameter_m = 0.001
{bullets}
[integrator]
{integrator}
"#
    )
}

/// What a run measured.
#[derive(Debug, Default)]
struct Run {
    /// Largest |balance(t) - balance(0)| / E_k0 over the communication points.
    ledger_rel: f64,
    /// First communication time with a target contact [s] (NaN: none).
    t_first_contact_s: f64,
    /// Largest contact count seen.
    max_count: i32,
    /// Verlet (or other) substeps taken.
    steps: u64,
    /// Largest |contact force| seen [N].
    max_force_n: f64,
    /// Largest |balance(t) - balance(t_c)| / E_k0 after the first contact at t_c.
    ledger_contact_rel: f64,
}

/// The shot's kinetic energy at t = 0 [J].
fn e_k0(sim: &mut Simulation) -> f64 {
    sim.outputs().energy.kinetic_j
}

/// Advance `sim` to `t_end` in `n` communication steps, checking at every
/// point that the outputs are finite and dissipation never decreases;
/// `each(sim, t)` runs before each step (inputs).
fn run(
    sim: &mut Simulation,
    t_end: f64,
    n: usize,
    mut each: impl FnMut(&mut Simulation, f64),
) -> Run {
    let ek = e_k0(sim);
    let b0 = sim.outputs().energy.balance_j();
    let t0 = sim.time();
    let steps0 = sim.state().work.steps;
    let mut out = Run {
        t_first_contact_s: f64::NAN,
        ..Default::default()
    };
    let mut diss = sim.outputs().energy.dissipated_j;
    let mut b_contact = f64::NAN;
    for k in 1..=n {
        let t = t0 + (t_end - t0) * k as f64 / n as f64;
        each(sim, sim.time());
        sim.advance_to(t)
            .unwrap_or_else(|e| panic!("advance to {t} s: {e}"));
        let o = sim.outputs();
        let f = Vec3::from(o.contact_force_n);
        assert!(
            f.iter()
                .chain(o.contact_torque_n_m.iter())
                .all(|x| x.is_finite()),
            "non-finite contact output at {t} s"
        );
        let e = o.energy;
        assert!(
            e.dissipated_j >= diss - 1e-12 * (1.0 + diss.abs()),
            "dissipation went down at {t} s: {diss} -> {}",
            e.dissipated_j
        );
        diss = e.dissipated_j;
        out.ledger_rel = out.ledger_rel.max((e.balance_j() - b0).abs() / ek);
        if o.contact_count > 0 && out.t_first_contact_s.is_nan() {
            out.t_first_contact_s = t;
            b_contact = e.balance_j();
        }
        if !out.t_first_contact_s.is_nan() {
            out.ledger_contact_rel = out
                .ledger_contact_rel
                .max((e.balance_j() - b_contact).abs() / ek);
        }
        out.max_count = out.max_count.max(o.contact_count);
        out.max_force_n = out.max_force_n.max(f.norm());
    }
    out.steps = sim.state().work.steps - steps0;
    out
}

fn build(c: &Case) -> Simulation {
    common::sim(&scene(c))
}

fn target_omega(sim: &Simulation) -> Vec3 {
    let t = sim.model().roles.target.unwrap();
    let o = sim.model().layout.body_w(t);
    Vec3::new(sim.state().y[o], sim.state().y[o + 1], sim.state().y[o + 2])
}

fn body_v(sim: &Simulation, b: usize) -> Vec3 {
    let o = sim.model().layout.body_v(b);
    Vec3::new(sim.state().y[o], sim.state().y[o + 1], sim.state().y[o + 2])
}

fn body_r(sim: &Simulation, b: usize) -> Vec3 {
    let o = sim.model().layout.body_r(b);
    Vec3::new(sim.state().y[o], sim.state().y[o + 1], sim.state().y[o + 2])
}

/// End of the capture runs [s]: contact starts near 2 s, the net wraps after.
const T_END_S: f64 = 4.0;
/// Communication steps of the capture runs.
const N_COMM: usize = 80;

fn capture(c: &Case) -> (Simulation, Run) {
    let mut sim = build(c);
    let r = run(&mut sim, T_END_S, N_COMM, |_, _| {});
    (sim, r)
}

/// The base case's run, measured once for the comparisons.
fn base() -> &'static Run {
    static BASE: std::sync::OnceLock<Run> = std::sync::OnceLock::new();
    BASE.get_or_init(|| capture(&Case::default()).1)
}

/// Ledger bound over a whole capture run, fraction of E_k0. Measured
/// 0.096-0.106 for all cases at the default safety 0.9; it comes from the
/// deployment (the folded net snapping open, 0.092 with the target far
/// away) and is verlet's damping error, first order in c h / m (0.039 at
/// safety 0.45, 0.016 at 0.2), not from contact.
const LEDGER_RUN: f64 = 0.2;
/// Ledger bound after the first contact, fraction of E_k0: measured 0.011-0.017.
const LEDGER_CONTACT: f64 = 0.05;

fn assert_capture(what: &str, r: &Run) {
    eprintln!("{what}: {r:?}");
    assert!(
        (1.9..=2.3).contains(&r.t_first_contact_s),
        "{what}: the net reaches the target 2 m ahead near 2 s, got {}",
        r.t_first_contact_s
    );
    assert!(
        r.max_count >= 10,
        "{what}: the net wraps, {} contacts",
        r.max_count
    );
    assert!(r.ledger_rel < LEDGER_RUN, "{what}: ledger {}", r.ledger_rel);
    assert!(
        r.ledger_contact_rel < LEDGER_CONTACT,
        "{what}: ledger in contact {}",
        r.ledger_contact_rel
    );
}

#[test]
fn base_capture_touches_the_target_and_the_ledger_closes() {
    assert_capture("base", base());
}

#[test]
fn tumble_at_5_deg_s_stays_finite_and_the_ledger_closes() {
    let (sim, r) = capture(&Case {
        omega_deg_s: [5.0, -5.0, 5.0],
        ..Default::default()
    });
    assert_capture("tumble 5 deg/s", &r);
    assert!(target_omega(&sim).norm().is_finite());
}

#[test]
fn ten_times_stiffer_threads_stay_finite_and_substeps_scale_with_sqrt_k() {
    let (_, r) = capture(&Case {
        e_factor: 10.0,
        ..Default::default()
    });
    assert_capture("E x 10", &r);
    // the bound is 2 / omega_max with omega ~ sqrt(k / m): sqrt(10) = 3.16 more substeps
    let ratio = r.steps as f64 / base().steps as f64;
    eprintln!("substep ratio {ratio}");
    assert!((2.9..3.4).contains(&ratio), "substep ratio {ratio}");
}

#[test]
fn tiny_friction_threshold_does_not_bound_the_verlet_substep() {
    let (sim_f, r_f) = capture(&Case {
        v_s_m_s: 1e-6,
        ..Default::default()
    });
    let (sim_0, r_0) = capture(&Case {
        friction: false,
        ..Default::default()
    });
    assert_capture("v_s = 1e-6", &r_f);
    assert_capture("no friction", &r_0);
    let ratio = r_f.steps as f64 / r_0.steps as f64;
    // explicit friction would need h < 2 m v_s / (mu F_n): lightest knot, largest force seen
    let m_min = sim_f
        .model()
        .nodes
        .mass_kg
        .iter()
        .copied()
        .fold(f64::INFINITY, f64::min);
    let h_mean = T_END_S / r_f.steps as f64;
    let h_friction = 2.0 * m_min * 1e-6 / (0.1 * r_f.max_force_n);
    eprintln!(
        "substeps {} vs {} (ratio {ratio}); h {h_mean:e} s vs explicit friction bound {h_friction:e} s",
        r_f.steps, r_0.steps
    );
    assert!((ratio - 1.0).abs() < 0.02, "substep ratio {ratio}");
    assert!(h_mean > 100.0 * h_friction);
    // friction acted: the target spins differently
    let dw = (target_omega(&sim_f) - target_omega(&sim_0)).norm();
    assert!(dw > 1e-4, "friction changed the target rate by {dw} rad/s");
}

#[test]
fn bullet_hitting_a_box_edge_at_2_m_s_stays_finite() {
    // the shot without a target in the way gives the bullet's path: its
    // position P at t_hit; the box is then placed with an edge through P
    // (parallel to z, the box ahead and outward of the bullet)
    let t_hit = 0.2;
    let free = Case {
        target_r_m: [0.0, 50.0, 0.0],
        omega_deg_s: [0.0; 3],
        // 2.15 m/s at the muzzle is 2.0 m/s at the hit: the knots brake the bullet
        bullet_speed_m_s: 2.15,
        ..Default::default()
    };
    let mut sim = build(&free);
    let b0 = sim.model().roles.bullets[0];
    sim.advance_to(t_hit).unwrap();
    let (p_hit, v_hit) = (body_r(&sim, b0), body_v(&sim, b0));
    let sx = v_hit.x.signum();
    let centre = p_hit + Vec3::new(sx * 0.25, 0.25, 0.0);
    let mut sim = build(&Case {
        target_r_m: [centre.x, centre.y, centre.z],
        ..free
    });
    let mut first = None;
    for k in 1..=300 {
        sim.advance_to(1e-3 * k as f64).unwrap();
        let o = sim.outputs();
        if o.contact_count > 0 {
            first = Some((body_r(&sim, b0) - centre, body_v(&sim, b0), o));
            break;
        }
    }
    let (rel, v, o) = first.expect("the bullet hit the box");
    // in the edge's region: outside the x face and the -y face, within the z extent
    // (the box lies at -sx from the edge, the bullet comes from +sx)
    let (ex, ey) = (-sx * rel.x - 0.25, -rel.y - 0.25);
    let d_edge = ex.hypot(ey);
    eprintln!(
        "edge hit at {} m/s: rel {rel:?}, {} m from the edge, count {}, force {:?}",
        v.norm(),
        d_edge,
        o.contact_count,
        o.contact_force_n
    );
    assert!(
        ex > 0.0 && ey > 0.0 && rel.z.abs() < 0.25,
        "not an edge hit: {rel:?}"
    );
    assert!(d_edge < 0.01, "sphere of 1 cm overlaps the edge");
    assert!(v.norm() >= 1.99, "impact speed {}", v.norm());
    assert_eq!(o.contact_count, 1, "only the bullet touches");
    // the push on the box is along the edge's normal toward the box
    let f = Vec3::from(o.contact_force_n).normalize();
    let n = -Vec3::new(rel.x + sx * 0.25, rel.y + 0.25, 0.0) / d_edge;
    assert!(f.dot(&n) > 0.99, "force {f:?}, edge normal {n:?}");
    // the bullet (70 g at 2 m/s, k_c = 500) goes ~5 cm deep into the edge: stays finite
    let r = run(&mut sim, 1.5, 60, |_, _| {});
    eprintln!("after the edge hit: {r:?}");
    assert!(
        r.ledger_contact_rel < 0.1,
        "ledger {}",
        r.ledger_contact_rel
    );
}
