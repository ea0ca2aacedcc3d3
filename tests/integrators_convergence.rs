//! Global convergence order of every integrator on a smooth scene.
//!
//! Scene: two small bodies on an 8-segment tether in free space, the chain
//! pre-stretched by 2 % (every segment taut) with a transverse velocity
//! wave on the beads and body rates about all axes; over the 0.2 s window
//! no segment goes slack (checked), so the right-hand side is smooth.
//! Error: max abs difference of positions, velocities, quaternions and
//! rates at t = 0.2 s to adaptive dopri5 at rtol 1e-12; order from the
//! error ratio of successive halvings of the step.

use tethernet::integrators::Jacobian;
use tethernet::model::{IntegratorSettings, Model};
use tethernet::orbit::Reference;
use tethernet::scene::{self, Method};
use tethernet::sim::Simulation;

const T_END_S: f64 = 0.2;

fn scene_text(damping_n_s_m: f64) -> String {
    format!(
        r#"
name = "convergence chain"
effects = []
[chaser]
mass_kg = 0.5
inertia_kg_m2 = [0.02, 0.03, 0.04]
size_m = [0.1, 0.1, 0.1]
[chaser.initial]
frame = "eci"
r_m = [0.0, 0.0, 8.0]
omega_body_deg_s = [20.0, -10.0, 5.0]
[target]
mass_kg = 0.8
inertia_kg_m2 = [0.05, 0.04, 0.06]
size_m = [0.1, 0.1, 0.1]
[target.initial]
frame = "eci"
omega_body_deg_s = [-5.0, 15.0, 10.0]
[tether]
length_m = 8.0
segments = 8
diameter_m = 0.001
youngs_modulus_pa = 1e7
density_kg_m3 = 1390.0
segment_damping_n_s_m = {damping_n_s_m}
from = "chaser"
to = "target"
"#
    )
}

/// The chain of `scene_text`, stretched 2 % along z and given a transverse wave.
fn model(damping_n_s_m: f64) -> (Model, Reference) {
    let sc = scene::parse(&scene_text(damping_n_s_m), "convergence").expect("scene parses");
    let (mut m, reference) = Model::build(&sc).expect("scene builds");
    let lay = m.layout;
    for p in 0..lay.n_particles() {
        m.y0[3 * p + 2] *= 1.02;
    }
    for i in 0..lay.n_nodes {
        let z = m.y0[lay.node_r(i) + 2];
        let s = (std::f64::consts::PI * z / 8.16).sin();
        m.y0[lay.node_v(i)] = 0.05 * s; // [m/s]
        m.y0[lay.node_v(i) + 1] = -0.03 * s * s;
    }
    (m, reference)
}

fn settings(method: Method, step_s: Option<f64>, rtol: f64, atol: f64) -> IntegratorSettings {
    IntegratorSettings {
        method,
        step_s,
        safety: 1.0,
        rtol,
        atol_m: atol,
        fixed_step: method == Method::Dopri5 && step_s.is_some(),
        slow_step_s: 0.0,
    }
}

/// Final state vector after one macro step to T_END_S; the minimum tension
/// seen at 20 checkpoints when `check_taut`.
fn run(model: &(Model, Reference), s: IntegratorSettings, check_taut: bool) -> (Vec<f64>, f64) {
    let (mut m, reference) = model.clone();
    m.integrator = s;
    let mut sim = Simulation::from_model(m, reference);
    let mut t_min = f64::INFINITY;
    if check_taut {
        for k in 1..=20 {
            sim.advance_to(T_END_S * k as f64 / 20.0).expect("advance");
            t_min = t_min.min(sim.tensions().iter().copied().fold(f64::INFINITY, f64::min));
        }
    } else {
        sim.advance_to(T_END_S).expect("advance");
    }
    (sim.state().y.clone(), t_min)
}

fn error(model: &Model, y: &[f64], y_ref: &[f64]) -> f64 {
    let end = model.layout.ledger().start;
    (0..end)
        .map(|i| (y[i] - y_ref[i]).abs())
        .fold(0.0, f64::max)
}

/// Errors for the steps h0, h0/2, ... and the orders between them.
fn orders(
    model: &(Model, Reference),
    method: Method,
    h0: f64,
    n: usize,
    y_ref: &[f64],
) -> (Vec<f64>, Vec<f64>) {
    let errs: Vec<f64> = (0..n)
        .map(|k| {
            let h = h0 / (1u32 << k) as f64;
            let (y, _) = run(model, settings(method, Some(h), 1e-6, 1e-6), false);
            error(&model.0, &y, y_ref)
        })
        .collect();
    let ord = errs.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
    (errs, ord)
}

fn reference(model: &(Model, Reference)) -> Vec<f64> {
    let (y, t_min) = run(model, settings(Method::Dopri5, None, 1e-12, 1e-14), true);
    assert!(
        t_min > 0.0,
        "the window must stay taut (min tension {t_min} N)"
    );
    // the reference itself is converged far below the errors measured
    let (y2, _) = run(model, settings(Method::Dopri5, None, 1e-11, 1e-13), false);
    assert!(
        error(&model.0, &y, &y2) < 1e-10,
        "reference not converged: {:e}",
        error(&model.0, &y, &y2)
    );
    y
}

fn sci(v: &[f64]) -> String {
    v.iter()
        .map(|x| format!("{x:.3e}"))
        .collect::<Vec<_>>()
        .join(", ")
}

fn assert_order(name: &str, errs: &[f64], ord: &[f64], expected: f64) {
    eprintln!("{name}: errors {}, orders {ord:.3?}", sci(errs));
    let last = *ord.last().expect("two or more steps");
    assert!(
        (last - expected).abs() < 0.2,
        "{name}: measured order {last:.3}, expected {expected} (errors {})",
        sci(errs)
    );
    for o in ord {
        assert!(
            (o - expected).abs() < 0.35,
            "{name}: order {o:.3} not in the asymptotic range (errors {})",
            sci(errs)
        );
    }
}

#[test]
fn verlet_is_second_order_without_damping() {
    let m = model(0.0);
    let y_ref = reference(&m);
    let (errs, ord) = orders(&m, Method::Verlet, 2e-3, 4, &y_ref);
    assert_order("verlet undamped", &errs, &ord, 2.0);
}

#[test]
fn verlet_order_with_damping_is_reported() {
    // not asserted: the closing kick takes damping at the half-step velocity
    let m = model(0.02);
    let y_ref = reference(&m);
    let (errs, ord) = orders(&m, Method::Verlet, 2e-3, 4, &y_ref);
    eprintln!(
        "verlet damped (c = 0.02 N s/m): errors {}, orders {ord:.3?}",
        sci(&errs)
    );
    assert!(errs.iter().all(|e| e.is_finite()));
}

#[test]
fn rk4_is_fourth_order() {
    let m = model(0.02);
    let y_ref = reference(&m);
    let (errs, ord) = orders(&m, Method::Rk4, 2e-3, 4, &y_ref);
    assert_order("rk4", &errs, &ord, 4.0);
}

#[test]
fn dopri5_fixed_step_is_fifth_order() {
    let m = model(0.02);
    let y_ref = reference(&m);
    let (errs, ord) = orders(&m, Method::Dopri5, 8e-3, 3, &y_ref);
    assert_order("dopri5 fixed", &errs, &ord, 5.0);
}

#[test]
fn implicit_is_first_order() {
    let m = model(0.02);
    let y_ref = reference(&m);
    let (errs, ord) = orders(&m, Method::Implicit, 2e-4, 4, &y_ref);
    assert_order("implicit", &errs, &ord, 1.0);
}

#[test]
fn implicit_reuses_its_factorization_and_matches_factoring_every_step() {
    // one call of 50 steps factors at its first step and then solves by
    // conjugate gradients preconditioned with that factor; 50 calls of one
    // step factor at each. The same steps, so the same states to the
    // gradients' tolerance. One force evaluation per step plus one per call.
    let (mut m, reference) = model(0.02);
    m.integrator = settings(Method::Implicit, Some(1e-3), 1e-6, 1e-6);
    let mut one = Simulation::from_model(m.clone(), reference);
    one.advance_to(0.05).expect("advance");
    let w = one.state().work;
    assert_eq!((w.steps, w.rhs_evals), (50, 51));
    assert!(
        (1..10).contains(&w.factorizations),
        "{} factorizations in 50 steps",
        w.factorizations
    );
    let mut each = Simulation::from_model(m, reference);
    for k in 1..=50 {
        each.advance_to(1e-3 * k as f64).expect("advance");
    }
    let w = each.state().work;
    assert_eq!((w.steps, w.rhs_evals, w.factorizations), (50, 100, 50));
    let lay = one.model().layout;
    let (a, b) = (&one.state().y, &each.state().y);
    let worst =
        |range: std::ops::Range<usize>| range.map(|i| (a[i] - b[i]).abs()).fold(0.0, f64::max);
    let (dr, dv) = (worst(0..3 * lay.n_particles()), worst(lay.vel()));
    eprintln!("reused against fresh factors: {dr:.2e} m, {dv:.2e} m/s");
    assert!(dr < 1e-10 && dv < 1e-8, "{dr} m, {dv} m/s");
    let _ = Jacobian::default();
}

#[test]
fn implicit_tracks_verlet_on_the_deploy_net_at_thirty_times_its_substep() {
    // stiff, slack/taut switching: no order here, only an independent
    // method to agree with and no energy created
    let run = |method: Method, step_s: Option<f64>| {
        let mut sc = scene::load("deploy", None).expect("preset");
        sc.integrator.method = method;
        sc.integrator.step_s = step_s;
        let mut sim = Simulation::new(&sc).expect("builds");
        let e0 = sim.energy().mechanical_j();
        for k in 1..=30 {
            sim.advance_to(0.01 * k as f64).expect("advance");
        }
        let m = sim.model();
        let lay = m.layout;
        let bullets: Vec<f64> = m
            .roles
            .bullets
            .iter()
            .flat_map(|&b| sim.state().y[lay.body_r(b)..lay.body_r(b) + 3].to_vec())
            .collect();
        let e = sim.energy().mechanical_j();
        (bullets, e0, e, sim.state().work)
    };
    let (r_verlet, _, _, w_verlet) = run(Method::Verlet, None);
    let (r_implicit, e0, e, w_implicit) = run(Method::Implicit, Some(1e-3));
    let dr = (0..r_verlet.len())
        .map(|i| (r_verlet[i] - r_implicit[i]).abs())
        .fold(0.0, f64::max);
    eprintln!(
        "deploy 0.3 s: verlet {} substeps, implicit {} steps; bullets differ by {dr:.2e} m",
        w_verlet.steps, w_implicit.steps
    );
    assert!(w_verlet.steps > 30 * w_implicit.steps);
    assert!(dr < 1e-2, "bullet positions differ by {dr} m");
    assert!(
        e <= e0 * (1.0 + 1e-9),
        "implicit created energy: {e0} J -> {e} J"
    );
}

#[test]
fn a_host_switches_the_integrator_between_steps() {
    // verlet, then the implicit scheme from t = 0.02 s: the same bits as a
    // simulation built for the implicit scheme and set to that state
    let (mut m, reference) = model(0.02);
    m.integrator = settings(Method::Verlet, None, 1e-6, 1e-6);
    let mut sim = Simulation::from_model(m.clone(), reference);
    sim.advance_to(0.02).expect("advance");
    let mid = sim.state().clone();
    sim.set_integrator(Method::Implicit, Some(1e-3))
        .expect("implicit at 1 ms");
    sim.advance_to(0.05).expect("advance");
    m.integrator = settings(Method::Implicit, Some(1e-3), 1e-6, 1e-6);
    let mut fresh = Simulation::from_model(m, reference);
    fresh.set_state(mid).expect("state");
    fresh.advance_to(0.05).expect("advance");
    assert_eq!(sim.state().y, fresh.state().y);
    assert_eq!(sim.model().integrator.method, Method::Implicit);
    // a step out of range names itself and changes nothing
    let e = sim.set_integrator(Method::Rk4, Some(0.0)).unwrap_err();
    assert!(
        e.message.contains("integrator step 0 s") && e.message.contains("[1e-9, 1000] s"),
        "{e}"
    );
    assert_eq!(sim.model().integrator.method, Method::Implicit);
}

/// Two 100 kg bodies on a one-segment tether 1 cm slack, flying apart at
/// `speed` m/s, with no gravity: the tether snaps taut within the first
/// step of the implicit scheme at `step_s`.
fn snapping_tether(speed: f64, step_s: f64) -> Simulation {
    let text = format!(
        r#"
name = "snap"
effects = []
[chaser]
mass_kg = 100.0
inertia_kg_m2 = [10.0, 10.0, 10.0]
size_m = [0.5, 0.5, 0.5]
[chaser.initial]
frame = "eci"
r_m = [0.0, 0.0, 10.0]
v_m_s = [0.0, 0.0, {v}]
[target]
mass_kg = 100.0
inertia_kg_m2 = [10.0, 10.0, 10.0]
size_m = [0.5, 0.5, 0.5]
[target.initial]
frame = "eci"
v_m_s = [0.0, 0.0, {mv}]
[tether]
length_m = 10.01
segments = 1
diameter_m = 0.003
youngs_modulus_pa = 1e11
density_kg_m3 = 1000.0
damping_n_s_m = 0.0
[integrator]
method = "implicit"
step_s = {step_s}
"#,
        v = 0.5 * speed,
        mv = -0.5 * speed
    );
    Simulation::new(&scene::parse(&text, "snap").expect("scene parses")).expect("scene builds")
}

#[test]
fn implicit_threads_snapping_taut_within_a_step_do_not_overshoot() {
    // the undamped spring's peak is v sqrt(k mu); linearised at the step's
    // start alone, the slack tether is force-free through the 0.5 s step
    // (h omega ~ 19) and its ends overshoot by h v: a tension of k h v,
    // 18 times that. Backward Euler at the tether's own stiffness dissipates,
    // so its peak stays below the undamped one.
    let (speed, h) = (1.0, 0.5);
    let mut sim = snapping_tether(speed, h);
    let seg = &sim.model().rigging.segments;
    let k = seg.k_n_m[0];
    let mu = 0.5 * sim.rigging().masses.body_kg[0];
    let peak = speed * (k * mu).sqrt();
    let mut worst = 0.0f64;
    for n in 1..=20 {
        sim.advance_to(h * n as f64).expect("advance");
        worst = worst.max(sim.outputs().tether_tension_max_n);
    }
    eprintln!(
        "snap: peak {worst:.1} N against undamped {peak:.1} N (k h v = {:.0} N)",
        k * h * speed
    );
    assert!(
        worst > 0.0 && worst < peak,
        "peak tension {worst} N vs {peak} N"
    );
}
