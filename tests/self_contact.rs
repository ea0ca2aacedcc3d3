//! Self contact of the net at full scale: the 55 x 55 m, 1 m mesh net
//! (3,136 knots) folded in half like a book, its upper half 0.3 m over the
//! lower with every knot right above its mirror knot, falls onto it at
//! 1 m/s. With `contact.self_contact` the halves meet knot on knot and
//! part again; without it the upper half passes through the lower.

use tethernet::scene;
use tethernet::sim::Simulation;

const SIDE: usize = 56;
const GAP_M: f64 = 0.3;

/// The net alone; with `self_contact` node-node contact on, else no contact at all.
fn scene_text(self_contact: bool) -> String {
    let contact = if self_contact {
        "effects = [\"contact\"]\n[contact]\nnode_radius_m = 0.02\nstiffness_n_m1_5 = 500.0\n\
         hysteresis_alpha_s_m = 0.1\nbodies = []\nself_contact = true"
    } else {
        "effects = []"
    };
    format!(
        r#"
name = "folded"
{contact}
[net]
topology = "planar"
size_m = 55.0
mesh_m = 1.0
mass_kg = 3.6
youngs_modulus_pa = 25e9
density_kg_m3 = 1390.0
damping_ratio = 0.3
[net.threads]
perimeter_diameter_m = 0.002
median_diameter_m = 0.002
other_diameter_m = 0.0005
[net.initial]
frame = "eci"
shoot_axis = [0.0, 0.0, 1.0]
"#
    )
}

/// The net folded about the line between columns 27 and 28: column c < 28
/// lies at x = c, z = 0; column c >= 28 at x = 55 - c, z = GAP_M, falling.
fn folded(self_contact: bool) -> Simulation {
    let text = scene_text(self_contact);
    let mut s = Simulation::new(&scene::parse(&text, "folded").unwrap()).unwrap();
    let lay = s.model().layout;
    let mut st = s.state().clone();
    for r in 0..SIDE {
        for c in 0..SIDE {
            let k = r * SIDE + c;
            let upper = c >= SIDE / 2;
            let x = if upper {
                (SIDE - 1 - c) as f64
            } else {
                c as f64
            };
            let z = if upper { GAP_M } else { 0.0 };
            st.y[lay.node_r(k)..lay.node_r(k) + 3].copy_from_slice(&[x, r as f64, z]);
            let vz = if upper { -1.0 } else { 0.0 };
            st.y[lay.node_v(k)..lay.node_v(k) + 3].copy_from_slice(&[0.0, 0.0, vz]);
        }
    }
    s.set_state(st).unwrap();
    s
}

/// The least height of an upper knot over its mirror knot while the upper
/// half falls for 0.6 s \[m\] (negative: it passed through).
fn least_gap(s: &mut Simulation) -> f64 {
    let lay = s.model().layout;
    let mut least = f64::INFINITY;
    for k in 1..=60 {
        s.advance_to(k as f64 * 0.01).unwrap();
        let y = &s.state().y;
        for r in 0..SIDE {
            for c in SIDE / 2..SIDE {
                let (up, down) = (r * SIDE + c, r * SIDE + SIDE - 1 - c);
                least = least.min(y[lay.node_r(up) + 2] - y[lay.node_r(down) + 2]);
            }
        }
    }
    least
}

#[test]
fn a_net_folded_onto_itself_does_not_pass_through_itself() {
    let mut with = folded(true);
    let gap = least_gap(&mut with);
    println!("self contact: least knot-over-knot gap {gap:.4} m");
    assert!(gap > 0.0, "the halves met and parted: {gap} m");
    assert!(
        gap < 2.0 * 0.02,
        "they touched (within two knot radii): {gap} m"
    );
    let mut without = folded(false);
    let gap = least_gap(&mut without);
    println!("without: {gap:.4} m");
    assert!(
        gap < -0.2,
        "without self contact the upper half passes through: {gap} m"
    );
}

/// The `deploy` preset with node-node contact of stiffness `k_c`
/// \[N/m^1.5\] between knot spheres of 9 mm (the folded net's 2 cm mesh
/// keeps them apart at t = 0), no damping, verlet at its default safety;
/// `None`: no contact at all; `integrator` is the `[integrator]` body.
fn deploy(k_c: Option<f64>, integrator: &str) -> Simulation {
    let preset = include_str!("../src/scene/presets/deploy.toml");
    let (body, _) = preset.split_once("[integrator]").unwrap();
    let mut text = body.replace("effects = []", "effects = [\"contact\"]");
    match k_c {
        Some(k_c) => {
            text += &format!(
                "[contact]\nnode_radius_m = 0.009\nstiffness_n_m1_5 = {k_c:e}\nbodies = []\nself_contact = true\n"
            )
        }
        None => text = text.replace("effects = [\"contact\"]", "effects = []"),
    }
    text += &format!("[integrator]\n{integrator}\n");
    Simulation::new(&scene::parse(&text, "deploy with self contact").unwrap()).unwrap()
}

/// Over stops of 0.01 s to `until`: the largest |ledger(t) - ledger(0)|
/// relative to the shot's kinetic energy, and the least centre distance of
/// two knots no thread joins \[m\].
fn ledger_and_closest(s: &mut Simulation, until: f64) -> (f64, f64) {
    let e0 = s.energy();
    let n = s.model().n_nodes();
    let seg = s.rigging().segments.clone();
    let joined: std::collections::HashSet<(u32, u32)> = (0..seg.len())
        .map(|k| (seg.i[k].min(seg.j[k]), seg.i[k].max(seg.j[k])))
        .collect();
    let (mut drift, mut closest) = (0.0f64, f64::INFINITY);
    for k in 1..=(until / 0.01).round() as usize {
        s.advance_to(k as f64 * 0.01).unwrap();
        drift = drift.max((s.energy().balance_j() - e0.balance_j()).abs() / e0.kinetic_j);
        let y = &s.state().y;
        let r = |p: usize| tethernet::math::Vec3::new(y[3 * p], y[3 * p + 1], y[3 * p + 2]);
        for i in 0..n {
            for j in i + 1..n {
                if !joined.contains(&(i as u32, j as u32)) {
                    closest = closest.min((r(j) - r(i)).norm());
                }
            }
        }
    }
    (drift, closest)
}

/// Stiff node-node contact in the stability bound: with k_c = 3e9 N/m^1.5
/// (what Hertz gives two Technora knots of 9 mm, E = 70 GPa) the knots of
/// the unfolding `deploy` net collide at up to metres per second; a bound
/// that left self contact out kept the threads' substep and the run blew
/// up (ledger 0.57 -> 39 J by 0.55 s at k_c = 1e9). The truths: the
/// ledger closes, and the contact acts (without it knots pass closer than
/// the two radii).
#[test]
fn stiff_self_contact_keeps_verlet_stable_in_a_deployment() {
    let mut stiff = deploy(Some(3e9), "method = \"verlet\"");
    let (drift, closest) = ledger_and_closest(&mut stiff, 0.55);
    let steps = stiff.state().work.steps;
    println!(
        "k_c 3e9: ledger drift {drift:.2e} of E_k0, closest knots {closest:.4} m, {steps} substeps"
    );
    assert!(
        drift < 0.1,
        "the ledger closes with stiff self contact: {drift:.3e} of E_k0"
    );
    assert!(closest > 0.9 * 0.018, "the knots stay apart: {closest} m");
    let mut free = deploy(None, "method = \"verlet\"");
    let (_, closest_free) = ledger_and_closest(&mut free, 0.55);
    let free_steps = free.state().work.steps;
    println!("no contact: closest knots {closest_free:.4} m, {free_steps} substeps");
    assert!(
        closest_free < 0.5 * 0.018,
        "without contact knots pass within a radius of each other, so the contact acted: {closest_free} m"
    );
}

/// The implicit scheme takes node-node contact explicitly (its Jacobian
/// holds the threads), so the contact's bound caps its step: at its
/// default 1e-4 s and k_c = 3e9 the same deployment blew up by 0.4 s
/// before (ledger 0.57 -> 2e9 J).
#[test]
fn stiff_self_contact_keeps_the_implicit_scheme_stable() {
    let mut stiff = deploy(Some(3e9), "method = \"implicit\"");
    let (drift, closest) = ledger_and_closest(&mut stiff, 0.4);
    println!("implicit, k_c 3e9: ledger drift {drift:.2e} of E_k0, closest knots {closest:.4} m");
    // backward Euler's own damping is not booked: the ledger loses some
    // per cent of the shot's energy (6.1e-2 here), a blow-up gains 1e9
    assert!(drift < 0.2, "the ledger stays bounded: {drift:.3e} of E_k0");
    assert!(
        stiff.energy().balance_j()
            < deploy(None, "method = \"implicit\"").energy().balance_j() * 1.01,
        "no energy gained"
    );
    assert!(closest > 0.9 * 0.018, "the knots stay apart: {closest} m");
}
