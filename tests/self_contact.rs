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
