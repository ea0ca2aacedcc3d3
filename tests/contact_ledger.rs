//! Energy ledger with contact: E + dissipated - external work stays at its
//! initial value (dopri5 tight), dissipation never decreases, and the
//! reactions on a free tumbling box conserve linear and angular momentum.
//! Also the scene errors of the `[contact]` keys.

use tethernet::diagnostics::momentum;
use tethernet::scene;
use tethernet::sim::Simulation;

/// A free 20 kg, 0.5 m cube spinning at `w` deg/s; a bead of a slack tether
/// from a far heavy chaser thrown obliquely at its top face.
fn scene_text(effects: &str, mu: f64, integrator: &str) -> String {
    format!(
        r#"
name = "ledger"
effects = [{effects}]
[contact]
node_radius_m = 0.01
stiffness_n_m1_5 = 1e4
hysteresis_alpha_s_m = 0.2
friction_mu = {mu}
friction_v_s_m_s = 1e-2
[chaser]
mass_kg = 1e9
inertia_kg_m2 = [1e9, 1e9, 1e9]
size_m = [1.0, 1.0, 1.0]
[chaser.initial]
frame = "eci"
r_m = [0.0, 0.0, 30.0]
[target]
mass_kg = 20.0
inertia_kg_m2 = [0.8, 0.9, 1.0]
size_m = [0.5, 0.5, 0.5]
[target.initial]
frame = "eci"
omega_body_deg_s = [5.0, -20.0, 30.0]
[tether]
length_m = 200.0
segments = 2
diameter_m = 0.003
youngs_modulus_pa = 1e9
density_kg_m3 = 1000.0
damping_n_s_m = 0.0
[integrator]
{integrator}
"#
    )
}

fn thrown(text: &str) -> Simulation {
    let mut s = Simulation::new(&scene::parse(text, "t").unwrap()).unwrap();
    let lay = s.model().layout;
    let mut st = s.state().clone();
    st.y[lay.node_r(0)..lay.node_r(0) + 3].copy_from_slice(&[0.05, -0.03, 0.3]);
    st.y[lay.node_v(0)..lay.node_v(0) + 3].copy_from_slice(&[0.3, 0.2, -1.0]);
    s.set_state(st).unwrap();
    s
}

const DOPRI: &str = "method = \"dopri5\"\nrtol = 1e-11\natol_m = 1e-13";

fn run(s: &mut Simulation, t_end: f64, n: usize) -> (f64, f64, f64) {
    let e0 = s.outputs().energy;
    let (mut worst, mut diss, mut contacts) = (0.0f64, 0.0, 0);
    for k in 1..=n {
        s.advance_to(t_end * k as f64 / n as f64).unwrap();
        let o = s.outputs();
        let e = o.energy;
        worst = worst.max((e.balance_j() - e0.balance_j()).abs());
        assert!(e.dissipated_j >= diss - 1e-14, "dissipation went down");
        diss = e.dissipated_j;
        contacts += o.contact_count;
    }
    assert!(s.outputs().contact_impact, "the bead hit the box");
    let _ = contacts;
    (worst / e0.kinetic_j, diss, e0.kinetic_j)
}

#[test]
fn ledger_closes_on_a_frictionless_oblique_drop() {
    let mut s = thrown(&scene_text("\"contact\"", 0.0, DOPRI));
    let (rel, diss, ke) = run(&mut s, 0.5, 50);
    assert!(rel < 1e-8, "balance drift {rel} of the kinetic energy");
    assert!(diss > 1e-3 * ke, "hysteresis dissipated {diss} J");
}

#[test]
fn ledger_closes_with_friction_on_a_tumbling_box_and_momentum_is_conserved() {
    let mut s = thrown(&scene_text("\"contact\", \"friction\"", 0.4, DOPRI));
    let (p0, l0) = momentum(s.model(), &s.rigging().masses, &s.state().y);
    let (rel, diss, _) = run(&mut s, 0.5, 50);
    assert!(rel < 1e-8, "balance drift {rel} of the kinetic energy");
    assert!(diss > 0.0);
    let (p1, l1) = momentum(s.model(), &s.rigging().masses, &s.state().y);
    assert!((p1 - p0).norm() < 1e-9, "linear momentum {p0:?} -> {p1:?}");
    assert!(
        (l1 - l0).norm() < 1e-8 * (1.0 + l0.norm()),
        "angular momentum {l0:?} -> {l1:?}"
    );
}

#[test]
fn verlet_with_implicit_contact_kicks_keeps_the_ledger_and_momentum() {
    // 1 ms and 0.5 ms substeps (70 and 140 per impact): the normal damping
    // and the friction are kicked backward Euler, and the ledger's drift is
    // the integrator's error, shrinking with h (the normal's about as h^2,
    // friction's as h), not a bias of the kicks' energy accounting
    let drift = |effects: &str, mu: f64, h: f64| {
        let verlet = format!("method = \"verlet\"\nstep_s = {h:e}");
        let mut s = thrown(&scene_text(effects, mu, &verlet));
        let (p0, _) = momentum(s.model(), &s.rigging().masses, &s.state().y);
        let (rel, _, _) = run(&mut s, 0.5, 50);
        let (p1, _) = momentum(s.model(), &s.rigging().masses, &s.state().y);
        assert!((p1 - p0).norm() < 1e-9, "linear momentum {p0:?} -> {p1:?}");
        rel
    };
    let frictionless = [1e-3, 5e-4].map(|h| drift("\"contact\"", 0.0, h));
    let friction = [1e-3, 5e-4].map(|h| drift("\"contact\", \"friction\"", 0.4, h));
    eprintln!("drift at 1 and 0.5 ms: frictionless {frictionless:?}, friction {friction:?}");
    assert!(
        friction[0] < 1e-2,
        "verlet balance drift {} of the kinetic energy",
        friction[0]
    );
    assert!(
        frictionless[1] < 0.4 * frictionless[0],
        "frictionless drift {frictionless:?} not second order in h"
    );
    assert!(
        friction[1] < 0.6 * friction[0],
        "friction drift {friction:?} not first order in h"
    );
}

#[test]
fn verlet_friction_without_hysteresis_conserves_momentum_and_closes_the_ledger() {
    // alpha = 0: the normal impulse stays the explicit one and only the
    // friction is kicked backward Euler; the point and the box exchange
    // equal impulses, and the ledger's drift is verlet's
    let verlet = "method = \"verlet\"\nstep_s = 1e-3";
    let text = scene_text("\"contact\", \"friction\"", 0.4, verlet)
        .replace("hysteresis_alpha_s_m = 0.2", "hysteresis_alpha_s_m = 0.0");
    let mut s = thrown(&text);
    let (p0, _) = momentum(s.model(), &s.rigging().masses, &s.state().y);
    let (rel, diss, _) = run(&mut s, 0.5, 50);
    let (p1, _) = momentum(s.model(), &s.rigging().masses, &s.state().y);
    assert!((p1 - p0).norm() < 1e-9, "linear momentum {p0:?} -> {p1:?}");
    assert!(
        rel < 1e-2,
        "verlet balance drift {rel} of the kinetic energy"
    );
    assert!(diss > 0.0, "friction dissipated {diss} J");
}

fn err(text: &str) -> String {
    match Simulation::new(&scene::parse(text, "t").unwrap()) {
        Ok(_) => panic!("scene accepted"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn contact_scene_errors_name_the_key() {
    let base = scene_text("\"contact\"", 0.0, DOPRI);
    let cases = [
        (base.replace("effects = [\"contact\"]", "effects = [\"friction\"]"), "effects = \"friction\": needs \"contact\""),
        (base.replace("effects = [\"contact\"]", "effects = []"), "contact: the [contact] table needs"),
        (base.replace("friction_mu = 0", "friction_mu = 0.2"), "contact.friction_mu = 0.2: needs \"friction\""),
        (base.replace("effects = [\"contact\"]", "effects = [\"contact\", \"friction\"]"), "contact.friction_mu = 0: must be > 0"),
        (base.replace("node_radius_m = 0.01", "node_radius_m = -1.0"), "contact.node_radius_m = -1: must be > 0 m"),
        (base.replace("[chaser]\n", "[contact.hertz]\nnode_youngs_modulus_pa = 1e9\nnode_poisson = 0.3\nbody_youngs_modulus_pa = 7e10\nbody_poisson = 0.3\n[chaser]\n"), "give either stiffness_n_m1_5 or hertz"),
        (base.replace("stiffness_n_m1_5 = 1e4", ""), "missing stiffness"),
        (base.replace("friction_v_s_m_s = 1e-2", "friction_v_s_m_s = 0.0"), "contact.friction_v_s_m_s = 0: must be > 0"),
        (base.replace("friction_v_s_m_s = 1e-2", "bodies = [\"target\", \"target\"]"), "contact.bodies[1] = \"target\": listed twice"),
        (base.replace("size_m = [0.5, 0.5, 0.5]", "size_m = [0.5, 0.5, 0.5]\n[[target.box]]\nsize_m = [0.5, -1.0, 0.5]"), "target.box[0].size_m[1] = -1: must be > 0 m"),
        (base.replace("size_m = [1.0, 1.0, 1.0]", "size_m = [1.0, 1.0, 1.0]\n[[chaser.box]]\nsize_m = [1.0, 1.0, 1.0]"), "chaser.box: contact boxes need"),
        (base.replace("stiffness_n_m1_5 = 1e4", "").replace("[chaser]\n", "[contact.hertz]\nnode_youngs_modulus_pa = 1e9\nnode_poisson = 0.5\nbody_youngs_modulus_pa = 7e10\nbody_poisson = 0.3\n[chaser]\n"), "contact.hertz.node_poisson = 0.5: must be in [0, 0.5)"),
    ];
    for (text, want) in cases {
        let e = err(&text);
        assert!(e.contains(want), "expected `{want}` in `{e}`");
    }
}

#[test]
fn hertz_stiffness_is_four_thirds_e_star_sqrt_r() {
    let (r, e1, n1, e2, n2) = (0.01, 1e9, 0.3, 7e10, 0.33);
    let e_star = 1.0 / ((1.0 - n1 * n1) / e1 + (1.0 - n2 * n2) / e2);
    let k = tethernet::contact::hunt_crossley::hertz_stiffness(r, e1, n1, e2, n2);
    assert!((k - 4.0 / 3.0 * e_star * r.sqrt()).abs() < 1e-12 * k);
}

#[test]
fn implicit_contacts_conserve_linear_momentum() {
    // the point takes the backward-Euler contact force (normal law and
    // friction linearised over the step), and its body the same reaction;
    // with the body left at the explicit one this drop lost 0.017 kg m/s
    let implicit = "method = \"implicit\"\nstep_s = 1e-3";
    let mut s = thrown(&scene_text("\"contact\", \"friction\"", 0.4, implicit));
    let (p0, _) = momentum(s.model(), &s.rigging().masses, &s.state().y);
    let (rel, _, _) = run(&mut s, 0.5, 50);
    let (p1, _) = momentum(s.model(), &s.rigging().masses, &s.state().y);
    // first order: the step's own dissipation is not booked
    assert!(
        rel < 0.15,
        "implicit balance drift {rel} of the kinetic energy"
    );
    assert!((p1 - p0).norm() < 1e-9, "linear momentum {p0:?} -> {p1:?}");
}
