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
    /// Hunt-Crossley hysteresis alpha [s/m].
    alpha_s_m: f64,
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
            alpha_s_m: 0.5,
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
    let alpha = c.alpha_s_m;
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
hysteresis_alpha_s_m = {alpha}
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
segment_damping_ratio = 0.3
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
        .rigging()
        .masses
        .node_kg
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

/// Largest contact damping over point mass, lambda x^1.5 / m [1/s], among
/// the knot contacts of the last evaluation.
fn damping_rate(sim: &Simulation, alpha_s_m: f64, k_c: f64) -> f64 {
    let masses = &sim.rigging().masses.node_kg;
    let lambda = 1.5 * alpha_s_m * k_c;
    sim.contact_scratch()
        .records
        .iter()
        .filter(|r| r.w_other == 0.0 && (r.point as usize) < masses.len())
        .map(|r| lambda * r.depth_m.powf(1.5) / masses[r.point as usize])
        .fold(0.0, f64::max)
}

#[test]
fn heavy_contact_damping_does_not_bound_the_verlet_substep() {
    // verlet kicks the normal damping backward Euler: with alpha 800x the
    // base's (a plastic surface: e = 1 - alpha v is 0 at 2.5 mm/s), the
    // substep stays where the threads and the contact stiffness put it,
    // beyond what an explicit damping kick allows (h c / m < 2)
    let alpha = 400.0;
    let heavy = Case {
        alpha_s_m: alpha,
        ..Default::default()
    };
    let mut sim = build(&heavy);
    // per communication step: the damping rate at its start, its substeps
    let mut marks = vec![];
    let r = run(&mut sim, T_END_S, N_COMM, |s, _| {
        marks.push((damping_rate(s, alpha, 500.0), s.state().work.steps))
    });
    assert_capture("alpha x 800", &r);
    marks.push((0.0, sim.state().work.steps));
    let h_c_m = marks
        .windows(2)
        .map(|w| w[0].0 * (T_END_S / N_COMM as f64) / (w[1].1 - w[0].1) as f64)
        .fold(0.0, f64::max);
    let ratio = r.steps as f64 / base().steps as f64;
    eprintln!("largest h c/m {h_c_m}, substep ratio {ratio}");
    assert!(h_c_m > 2.0, "h c / m = {h_c_m}");
    assert!((ratio - 1.0).abs() < 0.02, "substep ratio {ratio}");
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

#[test]
fn communication_step_of_1_s_gives_the_physics_of_small_steps() {
    // verlet's bound is taken once per communication step: with 1 s steps
    // it is computed 20 times in 20 s, with 0.1 s steps 200 times
    let c = Case::default();
    let mut coarse = build(&c);
    let mut fine = build(&c);
    let t = coarse.model().roles.target.unwrap();
    let mut worst_early = 0.0f64;
    for k in 1..=20 {
        let tk = k as f64;
        coarse.advance_to(tk).unwrap();
        for j in 1..=10 {
            fine.advance_to(tk - 1.0 + 0.1 * j as f64).unwrap();
        }
        let (vc, vf) = (body_v(&coarse, t), body_v(&fine, t));
        let rel = (vc - vf).norm() / vf.norm().max(1e-12);
        eprintln!("t {tk}: target v {vc:?} vs {vf:?} ({rel:e})");
        if tk <= 4.0 {
            worst_early = worst_early.max(rel);
        }
    }
    let (oc, of) = (coarse.outputs(), fine.outputs());
    let ek = {
        let mut s = build(&c);
        e_k0(&mut s)
    };
    let b0 = build(&c).outputs().energy.balance_j();
    let (lc, lf) = (
        (oc.energy.balance_j() - b0).abs() / ek,
        (of.energy.balance_j() - b0).abs() / ek,
    );
    eprintln!("ledger 1 s {lc}, 0.1 s {lf}; early target-v mismatch {worst_early:e}");
    assert!(oc.contact_impact && of.contact_impact);
    // both runs carry verlet's own error at its stability step through the
    // snaps and the impact (0.9% to 3% measured as the code changed): the
    // bound only catches a 1 s step that changes the physics
    assert!(
        worst_early < 0.05,
        "target velocity differs by {worst_early}"
    );
    assert!(lc < LEDGER_RUN && lf < LEDGER_RUN, "ledger {lc} {lf}");
    assert!((lc - lf).abs() < 0.05, "ledger {lc} vs {lf}");
    // later the wrapped net's contacts are chaotic: the two runs drift apart
    // (target velocity 5-27 % apart from 5 s on, measured), which is no
    // statement about the step; both stay finite and keep the ledger
}

/// Substeps per second of simulated time over a run.
fn rate(r: &Run, span_s: f64) -> f64 {
    r.steps as f64 / span_s
}

/// Reel all four winches from 0 to 80 % of their 2 m spans over 3-4 s (the
/// net in contact since 2 s), hold to 5 s; returns the runs before, during
/// and after the reeling.
fn reel_in_contact() -> (Simulation, [Run; 3], f64, tethernet::math::Vec3) {
    let mut sim = build(&Case::default());
    let m0 = sim.rigging().masses.total_kg();
    let (p0, _) = momentum(sim.model(), &sim.rigging().masses, &sim.state().y);
    let before = run(&mut sim, 3.0, 60, |_, _| {});
    let s_end = 0.8 * 2.0;
    let during = run(&mut sim, 4.0, 100, |s, t| {
        let mut i: Inputs = s.inputs().clone();
        i.winch_reeled_m = vec![s_end * (t + 0.01 - 3.0).clamp(0.0, 1.0); 4];
        s.set_inputs(i).unwrap();
    });
    let after = run(&mut sim, 5.0, 50, |_, _| {});
    let (p1, _) = momentum(sim.model(), &sim.rigging().masses, &sim.state().y);
    assert!(
        sim.take_warnings().is_empty(),
        "1.6 m is within the 1.9 m a span can reel"
    );
    (sim, [before, during, after], m0, p1 - p0)
}

#[test]
fn reeling_the_ring_to_20_percent_during_contact_stays_finite_and_conserves_mass_and_momentum() {
    let (sim, [before, during, after], m0, dp) = reel_in_contact();
    eprintln!("before {before:?}\nduring {during:?}\nafter {after:?}\ndp {dp:?}");
    let ring = sim.model().closing.as_ref().unwrap();
    for k in 0..4 {
        assert_eq!(sim.state().closing_reeled_m[k], 1.6);
        // 0.4 m left of each 2 m span, 0.04 m per gap: segments of 4 and 6
        // gaps (0.16, 0.24 m), none below l_min = 0.1 m
        assert_eq!(ring.active_segments(k, 1.6), 2);
    }
    let m1 = sim.rigging().masses.total_kg();
    assert!(
        (m1 - m0).abs() <= 4.0 * f64::EPSILON * m0,
        "mass {m0} -> {m1}"
    );
    // p0 = 0.497 kg m/s (the shot): free space, every force internal
    assert!(dp.norm() < 1e-10, "momentum changed by {dp:?}");
    assert!(before.max_count > 0 && during.max_count > 0);
    let e = sim.energy();
    // reeling 1.6 m per span in 1 s squeezes the knots onto the box: the
    // winches do work on the ring (5.3 J measured; kJ before merges kept
    // the gaps' shares and nested levels). Each phase keeps the ledger
    // within the bound of every other hard case (verlet's damping error)
    let flow = e.external_work_j + e.dissipated_j;
    eprintln!("flow {flow} J");
    for (what, r) in [("before", &before), ("during", &during), ("after", &after)] {
        assert!(r.ledger_rel < LEDGER_RUN, "{what}: ledger {}", r.ledger_rel);
    }
}

#[test]

fn reeling_during_contact_does_not_collapse_the_substep() {
    let (_, [before, during, after], _, _) = reel_in_contact();
    let (r0, r1, r2) = (rate(&before, 3.0), rate(&during, 1.0), rate(&after, 1.0));
    eprintln!("substeps per second: before {r0}, during {r1}, after {r2}");
    // the ring's segments stay >= l_min = mesh / 2: k at most doubles, h / sqrt(2)
    assert!(r1 < 3.0 * r0 && r2 < 3.0 * r0, "{r0} -> {r1} -> {r2}");
}

#[test]
fn rk4_and_dopri5_agree_with_verlet_in_contact() {
    let c = Case {
        v_s_m_s: 1e-3,
        ..Default::default()
    };
    let mut sim = build(&c);
    let r = run(&mut sim, 2.3, 23, |_, _| {});
    assert!(sim.outputs().contact_count > 0, "in contact at 2.3 s");
    let h = 2.3 / r.steps as f64;
    let s0 = sim.state().clone();
    let t = sim.model().roles.target.unwrap();
    let v0 = body_v(&sim, t);
    let mut res = vec![];
    for integ in [
        "method = \"verlet\"".to_string(),
        // verlet's mean substep: inside rk4's stability region (2.8 / omega)
        format!("method = \"rk4\"\nstep_s = {h}"),
        "method = \"dopri5\"\nrtol = 1e-8\natol_m = 1e-10".to_string(),
    ] {
        let mut s = build(&Case {
            integrator: integ.clone(),
            ..c.clone()
        });
        s.set_state(s0.clone()).unwrap();
        let rr = run(&mut s, 2.4, 10, |_, _| {});
        eprintln!("{integ}: {rr:?}");
        assert!(rr.max_count > 0);
        res.push((s, rr));
    }
    // ledger over the 0.1 s window: measured verlet 2.3e-4, rk4 5.8e-6, dopri5 9e-9
    for ((_, rr), tol) in res.iter().zip([2e-3, 1e-4, 1e-6]) {
        assert!(rr.ledger_rel < tol, "{} >= {tol}", rr.ledger_rel);
    }
    let lay = res[0].0.model().layout;
    let pos_diff = |a: &Simulation, b: &Simulation| {
        lay.pos()
            .map(|i| (a.state().y[i] - b.state().y[i]).abs())
            .fold(0.0, f64::max)
    };
    let dv = |a: &Simulation| body_v(a, t) - v0;
    let (v, rk, dp) = (&res[0].0, &res[1].0, &res[2].0);
    eprintln!(
        "max knot distance: rk4-dopri5 {:e}, verlet-dopri5 {:e} m; target dv {:e} {:e} {:e}",
        pos_diff(rk, dp),
        pos_diff(v, dp),
        dv(v).norm(),
        dv(rk).norm(),
        dv(dp).norm()
    );
    // contact onset (x^1.5) and the friction kink cost rk4 its order:
    // measured 1.0 mm (rk4) and 1.7 mm (verlet) for the farthest knot
    assert!(pos_diff(rk, dp) < 3e-3, "rk4 and dopri5 nets differ");
    assert!(pos_diff(v, dp) < 5e-3, "verlet and dopri5 nets differ");
    // the momentum the target took in the window (2.4e-4 m/s) agrees
    assert!((dv(rk) - dv(dp)).norm() < 0.03 * dv(dp).norm());
    assert!((dv(v) - dv(dp)).norm() < 0.03 * dv(dp).norm());
}
