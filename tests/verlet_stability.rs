//! Verlet's substep is `safety` x the bound of `Dynamics::stable_step`
//! (Gershgorin bound on M^-1 K with a damping correction). Here:
//! - at safety 0.95 a stiff taut chain keeps its energy and a taut
//!   deploy-like net keeps its energy balance over thousands of substeps;
//! - the bound is not wildly conservative: driving `Verlet` with a fixed
//!   substep of f x bound, the factor f at which the energy blows up is
//!   between 1 and 2. Measured (bisection to 0.5 %): uniform taut chain
//!   f = 1.006 undamped, 1.014 with c = 16.62 N s/m (Gershgorin is nearly
//!   exact for a chain); deploy-like net f = 1.338 (a square mesh's
//!   Gershgorin sum lies ~sqrt(2) above its highest mode). The test prints them.

use tethernet::diagnostics;
use tethernet::forces::external::Inputs;
use tethernet::integrators::{Integrator, SolverState, System, Verlet, Work};
use tethernet::model::{Layout, Model};
use tethernet::orbit::Reference;
use tethernet::scene::{self, Overrides};
use tethernet::sim::Simulation;
use tethernet::state::State;
use tethernet::step::Dynamics;
use tethernet::workspace::Workspace;

/// xorshift64*: reproducible perturbations in [-1, 1) without a crate.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let u = self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11;
        2.0 * (u as f64 / (1u64 << 53) as f64) - 1.0
    }
}

/// Tug-like tether (paper Table 2 thread: E = 32 GPa, 3 mm, 5 m beads)
/// between two very heavy bodies (nearly fixed ends, so the chain stays
/// taut for many seconds), attached at their centres of mass.
fn chain_model(damping_n_s_m: f64) -> (Model, Reference) {
    let text = format!(
        r#"
name = "stiff chain"
effects = []
[chaser]
mass_kg = 1.0e5
inertia_kg_m2 = [1.2e5, 1.3e5, 0.9e5]
size_m = [2.0, 2.0, 3.0]
[chaser.initial]
frame = "eci"
r_m = [0.0, 0.0, 100.0]
[target]
mass_kg = 4.0e5
inertia_kg_m2 = [8.0e5, 8.0e5, 6.0e5]
size_m = [3.0, 3.0, 3.0]
[target.initial]
frame = "eci"
[tether]
length_m = 100.0
segments = 20
diameter_m = 0.003
youngs_modulus_pa = 32e9
density_kg_m3 = 1390.0
segment_damping_n_s_m = {damping_n_s_m}
"#
    );
    let sc = scene::parse(&text, "stiff chain").expect("parses");
    let (mut m, reference) = Model::build(&sc).expect("builds");
    // 0.5 % pre-stretch (T ~ 225 N) and random bead velocities of 0.2 m/s:
    // the beads move far less than the stretch, the chain stays taut
    let lay = m.layout;
    for p in 0..lay.n_particles() {
        m.y0[3 * p + 2] *= 1.005;
    }
    let mut rng = Rng(0x1234_5678_9abc_def1);
    for i in 0..lay.n_nodes {
        for k in 0..3 {
            m.y0[lay.node_v(i) + k] += 0.2 * rng.next();
        }
    }
    (m, reference)
}

/// The deploy preset's net (paper Table 1), deployed flat, stretched 0.2 %
/// so every thread starts taut, bullets flying outward as shot.
fn net_model() -> (Model, Reference) {
    let mut sc = scene::load("deploy", None).expect("preset");
    Overrides::default().apply(&mut sc).expect("no overrides");
    sc.net.as_mut().expect("net").initial.fold_scale = 1.0;
    let (mut m, reference) = Model::build(&sc).expect("builds");
    let lay = m.layout;
    for i in lay.pos() {
        m.y0[i] *= 1.002;
    }
    let mut rng = Rng(0x0f0f_1234_5555_aaaa);
    for i in 0..lay.n_nodes {
        for k in 0..3 {
            m.y0[lay.node_v(i) + k] += 0.01 * rng.next();
        }
    }
    (m, reference)
}

/// The model in motion with the stability bound replaced by a fixed substep.
struct FixedStep<'a> {
    dynamics: Dynamics<'a>,
    h_s: f64,
}

impl System for FixedStep<'_> {
    fn layout(&self) -> Layout {
        self.dynamics.model.layout
    }
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
        self.dynamics.rhs(t, y, dy)
    }
    fn rhs_for_kick(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
        self.dynamics.rhs_for_kick(t, y, dy)
    }
    fn stable_step(&mut self, _t: f64, _y: &[f64]) -> f64 {
        self.h_s
    }
}

/// `Dynamics::stable_step` at the model's initial state [s].
fn bound_at_start(model: &Model, reference: &Reference) -> f64 {
    let inputs = Inputs::default();
    let mut ws = Workspace::for_model(model);
    let mut d = Dynamics {
        model,
        rigging: &model.rigging,
        inputs: &inputs,
        reference,
        ws: &mut ws,
        evals: 0,
    };
    d.stable_step(&model.y0)
}

/// Verlet's evaluation is `rhs` less the node positions' rates: every
/// other entry has the same bits, those entries are left as they were.
#[test]
fn verlet_evaluation_is_rhs_without_the_node_position_rates() {
    let (model, reference) = net_model();
    let inputs = Inputs::default();
    let mut ws = Workspace::for_model(&model);
    let mut d = Dynamics {
        model: &model,
        rigging: &model.rigging,
        inputs: &inputs,
        reference: &reference,
        ws: &mut ws,
        evals: 0,
    };
    let n = model.y0.len();
    let (mut full, mut for_kick) = (vec![0.0; n], vec![f64::NAN; n]);
    d.rhs(0.0, &model.y0, &mut full);
    d.rhs_for_kick(0.0, &model.y0, &mut for_kick);
    let lay = model.layout;
    let node_pos = lay.node_r(0)..lay.node_r(lay.n_nodes);
    for i in 0..n {
        if node_pos.contains(&i) {
            assert!(for_kick[i].is_nan(), "entry {i} written: {}", for_kick[i]);
        } else {
            assert_eq!(for_kick[i].to_bits(), full[i].to_bits(), "entry {i}");
        }
    }
    assert!(full[node_pos].iter().any(|&v| v != 0.0), "velocities set");
}

/// Energy balance (mechanical + dissipated) of `y` [J].
fn balance(model: &Model, st: &mut State, y: &[f64]) -> f64 {
    st.y.copy_from_slice(y);
    diagnostics::energy(model, &model.rigging, st).balance_j()
}

/// Largest |E(t) - E(0)| / E(0) of the balance over `substeps` verlet
/// substeps of exactly `h_s`; infinite when the state stops being finite.
fn drift_with_fixed_step(model: &Model, reference: &Reference, h_s: f64, substeps: usize) -> f64 {
    let inputs = Inputs::default();
    let mut ws = Workspace::for_model(model);
    let mut sys = FixedStep {
        dynamics: Dynamics {
            model,
            rigging: &model.rigging,
            inputs: &inputs,
            reference,
            ws: &mut ws,
            evals: 0,
        },
        h_s,
    };
    let verlet = Verlet {
        safety: 1.0,
        max_step_s: None,
        slow_step_s: 0.0,
    };
    let mut st = State::initial(model, *reference);
    let mut y = model.y0.clone();
    let e0 = balance(model, &mut st, &y);
    let (mut solver, mut work, mut t) = (SolverState::default(), Work::default(), 0.0);
    let per_macro = 100;
    let mut worst: f64 = 0.0;
    for k in 1..=substeps / per_macro {
        let t_end = (k * per_macro) as f64 * h_s;
        verlet
            .advance(&mut sys, &mut t, &mut y, t_end, &mut solver, &mut work)
            .expect("advance");
        if y.iter().any(|x| !x.is_finite()) {
            return f64::INFINITY;
        }
        let e = balance(model, &mut st, &y);
        worst = worst.max((e - e0).abs() / e0);
        if worst > 1.0 {
            return worst;
        }
    }
    worst
}

/// Smallest factor f (of the bound at the start) at which the balance
/// doubles within `substeps`, by bisection between a stable 0.95 and 3.
fn instability_factor(model: &Model, reference: &Reference, substeps: usize) -> f64 {
    let bound = bound_at_start(model, reference);
    let unstable = |f: f64| drift_with_fixed_step(model, reference, f * bound, substeps) > 1.0;
    let (mut lo, mut hi) = (0.95, 3.0);
    assert!(!unstable(lo), "unstable already at 0.95 x the bound");
    assert!(unstable(hi), "still stable at 3 x the bound");
    while hi - lo > 0.005 {
        let mid = 0.5 * (lo + hi);
        if unstable(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    hi
}

#[test]
fn stiff_taut_chain_keeps_its_energy_at_safety_095() {
    let (mut m, reference) = chain_model(0.0);
    m.integrator.safety = 0.95;
    let mut sim = Simulation::from_model(m, reference);
    let e0 = sim.energy().mechanical_j();
    let mut worst: f64 = 0.0;
    for k in 1..=30 {
        sim.advance_to(0.1 * k as f64).expect("advance");
        assert!(
            sim.tensions().iter().all(|&t| t > 0.0),
            "chain went slack by t = {} s",
            sim.time()
        );
        let e = sim.energy().mechanical_j();
        worst = worst.max((e - e0).abs() / e0);
    }
    let steps = sim.state().work.steps;
    eprintln!("chain at 0.95 x bound: {steps} substeps, max relative energy error {worst:.2e}");
    assert!(steps > 3000, "only {steps} substeps");
    assert!(worst < 1e-3, "energy changed by {worst:e} of E0");
}

#[test]
fn deploy_like_net_keeps_its_energy_balance_at_safety_095() {
    let (mut m, reference) = net_model();
    m.integrator.safety = 0.95;
    let mut sim = Simulation::from_model(m, reference);
    let e0 = sim.energy().balance_j();
    let mut worst: f64 = 0.0;
    for k in 1..=20 {
        sim.advance_to(0.005 * k as f64).expect("advance");
        let e = sim.energy().balance_j();
        worst = worst.max((e - e0).abs() / e0);
    }
    let steps = sim.state().work.steps;
    eprintln!("net at 0.95 x bound: {steps} substeps, max relative balance error {worst:.2e}");
    assert!(steps > 2000, "only {steps} substeps");
    assert!(worst < 2e-2, "energy balance changed by {worst:e} of E0");
}

#[test]
fn uniform_chain_goes_unstable_just_above_the_bound() {
    for c in [0.0, 16.62] {
        let (m, reference) = chain_model(c);
        let f = instability_factor(&m, &reference, 4000);
        eprintln!("uniform taut chain, c = {c} N s/m: verlet unstable at {f:.3} x the bound");
        assert!(f > 1.0 && f < 2.0, "instability factor {f}");
    }
}

#[test]
fn deploy_like_net_goes_unstable_below_twice_the_bound() {
    let (m, reference) = net_model();
    let f = instability_factor(&m, &reference, 3000);
    eprintln!("deploy-like net: verlet unstable at {f:.3} x the bound");
    assert!(f > 1.0 && f < 2.0, "instability factor {f}");
}
