//! The bounding-sphere broad phase in the contact stage never misses a
//! contact: a capture-like scene (IOD net shot at a tumbling cube close by,
//! chaser box also touchable, node-node self contact) run with the lazy
//! tree and with brute force gives bit-identical states and identical
//! contact records at every communication step, for verlet and for dopri5
//! (whose rejected steps evaluate states out of time order: the drift bound
//! must hold for any evaluation pattern). Far from every body the stage is
//! the fat-root test alone.

use tethernet::contact::scratch::Record;
use tethernet::scene;
use tethernet::sim::Simulation;

const BENCH: &str = include_str!("../examples/scenes/iod_capture_bench.toml");

/// The bench scene with the target 1.2 m ahead of the chaser (impact after
/// ~0.3 s), optional self contact and integrator settings.
fn scene_text(target_y_m: f64, self_contact: bool, integrator: &str, v_s: f64) -> String {
    let mut s = BENCH.replace(
        "r_m = [0.0, 3.3, 0.0]",
        &format!("r_m = [0.0, {target_y_m}, 0.0]"),
    );
    s = s.replace(
        "friction_v_s_m_s = 1e-4",
        &format!("friction_v_s_m_s = {v_s}\nself_contact = {self_contact}"),
    );
    s.replace("method = \"verlet\"", integrator)
}

fn sim(text: &str, brute: bool) -> Simulation {
    let mut s = Simulation::new(&scene::parse(text, "equivalence").unwrap()).unwrap();
    s.set_contact_brute_force(brute);
    s
}

/// Advance both runs to `t` \[s\]; assert bit-identical states, equal
/// work and equal contact records; return the records.
fn advance_both(tree: &mut Simulation, brute: &mut Simulation, t: f64) -> Vec<Record> {
    tree.advance_to(t).unwrap();
    brute.advance_to(t).unwrap();
    let (a, b) = (tree.state(), brute.state());
    assert!(
        a.y.iter()
            .zip(&b.y)
            .all(|(x, y)| x.to_bits() == y.to_bits()),
        "states differ at t = {t} s"
    );
    assert_eq!(a.work, b.work, "work differs at t = {t} s");
    let (ra, rb) = (
        &tree.contact_scratch().records,
        &brute.contact_scratch().records,
    );
    assert_eq!(ra, rb, "contact records differ at t = {t} s");
    ra.clone()
}

/// Advance both runs in steps of `dt` to `t_end` ([`advance_both`]);
/// return (target contacts seen, body contact records summed over the steps).
fn compare(text: &str, dt: f64, t_end: f64) -> (bool, usize) {
    let (mut tree, mut brute) = (sim(text, false), sim(text, true));
    let steps = (t_end / dt).round() as usize;
    let records = (1..=steps)
        .map(|k| advance_both(&mut tree, &mut brute, k as f64 * dt).len())
        .sum();
    (tree.state().contact_impact, records)
}

#[test]
fn tree_equals_brute_force_through_a_capture_with_verlet() {
    let text = scene_text(1.2, false, "method = \"verlet\"", 1e-4);
    let (impact, records) = compare(&text, 0.02, 1.2);
    assert!(impact, "the net reached the target in the window");
    assert!(records > 20, "contacts were exercised ({records} records)");
}

#[test]
fn tree_equals_brute_force_with_self_contact() {
    let text = scene_text(1.2, true, "method = \"verlet\"", 1e-4);
    let (impact, _) = compare(&text, 0.05, 0.5);
    assert!(impact);
    // self contact is active: the same scene without it moves differently
    let mut with = sim(&text, false);
    let mut without = sim(&scene_text(1.2, false, "method = \"verlet\"", 1e-4), false);
    with.advance_to(0.05).unwrap();
    without.advance_to(0.05).unwrap();
    assert_ne!(with.state().y, without.state().y, "self pairs acted");
}

#[test]
fn tree_equals_brute_force_with_dopri5_rejections() {
    let text = scene_text(
        1.2,
        false,
        "method = \"dopri5\"\nrtol = 1e-5\natol_m = 1e-7",
        1e-2,
    );
    let (impact, records) = compare(&text, 0.02, 0.45);
    assert!(impact && records > 0, "contacts in the window");
    let mut d = sim(&text, false);
    d.advance_to(0.45).unwrap();
    assert!(d.state().work.rejected > 0, "dopri5 rejected steps");
}

#[test]
fn far_net_costs_one_root_test_per_query() {
    let text = scene_text(60.0, false, "method = \"verlet\"", 1e-4)
        .replace("bodies = [\"target\", \"chaser\"]", "bodies = [\"target\"]");
    let mut s = sim(&text, false);
    s.set_stage_profile(true);
    s.advance_to(0.5).unwrap();
    let p = *s.stage_profile().unwrap();
    assert!(p.broad_queries >= 1 && p.rhs_calls > 1000);
    assert_eq!(
        p.broad_root_misses, p.broad_queries,
        "every query answered by the fat root"
    );
    assert_eq!(p.narrow_points, 0, "no point reached the narrow phase");
    // refits only when the drift eats the ~55 m gap: the first one, at most
    assert!(p.broad_refits <= 2, "{} refits", p.broad_refits);
}

/// The `envisat` preset with a deployed `cells` x `cells` net (1 m mesh,
/// bullets on its corners, not shot) 1.5 m before the target, centred
/// `x_m` along LVLH x and moving onto it at 1 m/s.
fn compound_scene(cells: usize, x_m: f64) -> Simulation {
    let n = cells + 1;
    let corners = [0, n - 1, n * (n - 1), n * n - 1];
    let mut sets = format!(
        "net.size_m = {cells}.0; net.initial.fold_scale = 1.0; \
         net.initial.center_m = [{x_m}, 69.9, 0.0]; net.initial.velocity_m_s = [0.0, 1.0, 0.0]"
    );
    for (k, c) in corners.iter().enumerate() {
        sets += &format!("; bullet[{k}].node = {c}; bullet[{k}].speed_m_s = 0.0");
    }
    let ov = scene::Overrides {
        sets: scene::parse_assignments(&sets).unwrap(),
        ..Default::default()
    };
    Simulation::from_source("envisat", None, &ov).unwrap()
}

/// The body box a contact's surface point (body axes) lies on, from the
/// preset's shape: main body x in [-5, 5], boom [-6.5, -5), array beyond.
fn box_of(arm_body_m: &tethernet::math::Vec3) -> usize {
    if arm_body_m.x >= -5.0 - 1e-9 {
        0
    } else if arm_body_m.x >= -6.5 - 1e-9 {
        1
    } else {
        2
    }
}

/// A compound target (the `envisat` body, boom and array): the point
/// cache keeps, per point, only the boxes it came near at the query; the
/// run gives the brute-force trajectory bit for bit while the net touches
/// more than one box.
#[test]
fn tree_equals_brute_force_on_a_compound_target() {
    let (mut tree, mut brute) = (compound_scene(21, 6.0), compound_scene(21, 6.0));
    brute.set_contact_brute_force(true);
    let mut touched = [0usize; 3];
    for k in 1..=25 {
        let records = advance_both(&mut tree, &mut brute, 0.1 * k as f64);
        for rec in records.iter().filter(|r| r.point == r.other) {
            touched[box_of(&rec.arm_body_m)] += 1;
        }
    }
    eprintln!("knot contacts on body, boom, array: {touched:?}");
    assert!(
        touched.iter().filter(|&&c| c > 0).count() >= 2,
        "knots touched more than one box: {touched:?}"
    );
}
