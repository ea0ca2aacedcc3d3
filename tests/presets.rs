//! Every shipped preset loads and builds, its counts and lumped masses match
//! the scene values (computed here from the TOML, not from the builder), and
//! every value in a preset file says where it comes from.

use std::f64::consts::PI;
use tethernet::model::{Model, NodeLabel, SegmentKind};
use tethernet::scene::{self, Scene};

fn load(name: &str) -> (Scene, Model) {
    let scene = scene::load(name, None).unwrap_or_else(|e| panic!("preset {name}: {e}"));
    let (model, _) = Model::build(&scene).unwrap_or_else(|e| panic!("preset {name}: {e}"));
    (scene, model)
}

fn area(d_m: f64) -> f64 {
    PI * d_m * d_m / 4.0
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1e-300)
}

fn count(model: &Model, kind: SegmentKind) -> usize {
    model
        .rigging
        .segments
        .kind
        .iter()
        .filter(|k| **k == kind)
        .count()
}

#[test]
fn every_preset_loads_and_builds() {
    assert_eq!(
        scene::preset_names(),
        [
            "deploy",
            "tug",
            "iod",
            "iod_fixed_point",
            "deorbit",
            "envisat",
            "envisat_conical"
        ]
    );
    for name in scene::preset_names() {
        let (scene, model) = load(name);
        assert_eq!(scene.name, name, "preset file name and scene name agree");
        assert!(
            model.y0.iter().all(|x| x.is_finite()),
            "{name}: finite initial state"
        );
    }
    assert!(scene::preset_names().contains(&scene::DEFAULT_PRESET));
}

/// Net, tether, ring and bullets of a preset \[kg\]: the model's total
/// less the scene's chaser and target (their lumped thread shares stay in).
fn capture_system_kg(s: &Scene, m: &Model) -> f64 {
    let bodies: f64 = [&s.chaser, &s.target]
        .iter()
        .flat_map(|b| b.as_ref())
        .map(|b| b.mass_kg)
        .sum();
    m.rigging.masses.total_kg() - bodies
}

#[test]
fn envisat_is_the_papers_full_scale_net_and_budget() {
    let (s, m) = load("envisat");
    assert_eq!(m.roles.net_points.len(), 56 * 56, "55 x 55 m, 1 m mesh");
    assert_eq!(m.roles.bullets.len(), 4);
    let net = s.net.as_ref().unwrap();
    assert_eq!((net.size_m, net.mesh_m), (55.0, 1.0));
    assert!(s.bullet.iter().all(|b| b.speed_m_s == 5.0), "paper: 5 m/s");
    let kg = capture_system_kg(&s, &m);
    assert!(close(kg, 8.3, 1e-9), "paper: 8.3 kg in all, not {kg}");
    let t = m.roles.target.unwrap();
    assert_eq!(s.target.as_ref().unwrap().mass_kg, 8000.0);
    assert!(m.rigging.masses.body_kg[t] >= 8000.0);
    let w = s.target.as_ref().unwrap().initial.omega_body_deg_s;
    let i = s.target.as_ref().unwrap().inertia_kg_m2.clone();
    assert_eq!(w, [0.0, 0.0, 5.0], "5 deg/s about z");
    let tethernet::scene::Inertia::Diagonal(i) = i else {
        panic!("principal inertia")
    };
    assert!(i[2] > i[0] && i[2] > i[1], "z is the maximum-inertia axis");
    assert!(
        m.contact.as_ref().unwrap().threads.len() > 6000,
        "thread contact on"
    );
}

#[test]
fn envisat_conical_keeps_the_budget_with_8_bullets_on_its_mouth() {
    let (s, m) = load("envisat_conical");
    assert_eq!(m.roles.bullets.len(), 8);
    assert_eq!(m.roles.net_points.len(), 30 * 128 + 1);
    assert!(
        close(capture_system_kg(&s, &m), 8.3, 1e-9),
        "the same 8.3 kg as envisat"
    );
    assert_eq!(m.winches(), 8);
}

#[test]
fn deploy_has_121_knots_4_held_and_220_threads_by_role() {
    let (_, m) = load("deploy");
    assert_eq!(m.roles.net_side, 11);
    assert_eq!(m.roles.net_points.len(), 121);
    assert_eq!(m.n_nodes(), 117, "121 knots less the 4 the bullets hold");
    assert_eq!(m.roles.bullets.len(), 4);
    assert_eq!(m.bodies.len(), 4, "only bullets, no chaser or target");
    assert_eq!(m.rigging.segments.len(), 220, "2 * 11 * 10 threads");
    assert_eq!(count(&m, SegmentKind::NetPerimeter), 40, "4 sides of 10");
    assert_eq!(
        count(&m, SegmentKind::NetMedian),
        20,
        "centre row and column of 10"
    );
    assert_eq!(count(&m, SegmentKind::NetOther), 160);
    assert_eq!(count(&m, SegmentKind::Tether), 0);
    assert!(m.node_label.iter().all(|l| matches!(l, NodeLabel::Net(..))));
    assert!(
        m.rigging.segments.l0_m.iter().all(|l| *l == 0.2),
        "every thread is one 0.2 m mesh"
    );
}

#[test]
fn deploy_net_mass_is_the_scene_net_mass() {
    let (scene, m) = load("deploy");
    let net = scene.net.as_ref().unwrap();
    // free knots plus the knot share the bullets carry on top of their own mass
    let free_kg: f64 = m.rigging.masses.node_kg.iter().sum();
    let held_kg: f64 = m
        .roles
        .bullets
        .iter()
        .zip(&scene.bullet)
        .map(|(&b, spec)| m.rigging.masses.body_kg[b] - spec.mass_kg)
        .sum();
    assert!(held_kg > 0.0, "bullets carry their knots' mass");
    assert!(
        close(free_kg + held_kg, 0.14, 1e-12),
        "net mass {} kg",
        free_kg + held_kg
    );
    assert_eq!(net.mass_kg, Some(0.14));
    // threads alone (from density and diameters) are lighter than the net
    let th = &net.threads;
    let threads_kg = net.density_kg_m3
        * 0.2
        * (40.0 * area(th.perimeter_diameter_m)
            + 20.0 * area(th.median_diameter_m)
            + 160.0 * area(th.other_diameter_m));
    assert!(threads_kg < 0.14, "thread mass {threads_kg} kg");
}

#[test]
fn deploy_thread_stiffness_and_damping_follow_spec_3() {
    let (scene, m) = load("deploy");
    let net = scene.net.as_ref().unwrap();
    let xi = net.damping_ratio.unwrap();
    for s in 0..m.rigging.segments.len() {
        let d = match m.rigging.segments.kind[s] {
            SegmentKind::NetPerimeter => net.threads.perimeter_diameter_m,
            SegmentKind::NetMedian => net.threads.median_diameter_m,
            _ => net.threads.other_diameter_m,
        };
        let k = net.youngs_modulus_pa * area(d) / net.mesh_m;
        // c = 2 xi sqrt(m_s k) = 2 xi sqrt(rho E) A
        let c = 2.0 * xi * (net.density_kg_m3 * net.youngs_modulus_pa).sqrt() * area(d);
        assert!(
            close(m.rigging.segments.k_n_m[s], k, 1e-12),
            "segment {s}: k"
        );
        assert!(
            close(m.rigging.segments.c_n_s_m[s], c, 1e-12),
            "segment {s}: c"
        );
    }
}

#[test]
fn tug_has_20_tether_segments_of_5_m_with_k_from_ea_over_l0_and_table_2_damping_in_series() {
    let (scene, m) = load("tug");
    let t = scene.tether.as_ref().unwrap();
    assert_eq!(m.roles.tether.len(), 20);
    assert_eq!(m.rigging.segments.len(), 20);
    assert_eq!(m.n_nodes(), 19, "beads between the two attached ends");
    assert_eq!(m.attachments.len(), 2);
    let l0 = t.length_m / 20.0;
    assert_eq!(l0, 5.0);
    let k = t.youngs_modulus_pa * area(t.diameter_m) / l0;
    for s in m.roles.tether.clone() {
        assert!(close(m.rigging.segments.l0_m[s], 5.0, 1e-15));
        assert!(
            close(m.rigging.segments.k_n_m[s], k, 1e-12),
            "k = {} N/m, E A / l0 = {k}",
            m.rigging.segments.k_n_m[s]
        );
    }
    // Table 2's 16.62 N s/m is the whole tether's: the segments in series
    let series: f64 = m
        .roles
        .tether
        .clone()
        .map(|s| 1.0 / m.rigging.segments.c_n_s_m[s])
        .sum();
    assert!(
        close(1.0 / series, 16.62, 1e-12),
        "whole tether {} N s/m",
        1.0 / series
    );
}

#[test]
fn tug_tether_mass_is_shared_between_beads_and_bodies() {
    let (scene, m) = load("tug");
    let t = scene.tether.as_ref().unwrap();
    let tether_kg = t.density_kg_m3 * area(t.diameter_m) * t.length_m;
    let beads_kg: f64 = m.rigging.masses.node_kg.iter().sum();
    let chaser_kg = m.rigging.masses.body_kg[m.roles.chaser.unwrap()];
    let target_kg = m.rigging.masses.body_kg[m.roles.target.unwrap()];
    let half_segment = tether_kg / 20.0 / 2.0;
    assert!(close(chaser_kg, 1300.0 + half_segment, 1e-12));
    assert!(close(target_kg, 5000.0 + half_segment, 1e-12));
    assert!(close(beads_kg + 2.0 * half_segment, tether_kg, 1e-12));
    assert!(close(
        m.rigging.masses.total_kg(),
        6300.0 + tether_kg,
        1e-12
    ));
}

#[test]
fn iod_links_chaser_tether_and_net_centre() {
    let (scene, m) = load("iod");
    let t = scene.tether.as_ref().unwrap();
    assert_eq!(m.roles.tether.len(), t.segments);
    assert_eq!(m.roles.net.len(), 220);
    assert_eq!(
        m.n_nodes(),
        117 + (t.segments - 1),
        "free knots plus tether beads"
    );
    assert_eq!(m.bodies.len(), 2 + 4);
    // the tether's last segment ends at the net's centre knot (5, 5)
    let last = m.roles.tether.end - 1;
    let centre = m.roles.net_points[5 * 11 + 5] as usize;
    assert_eq!(m.rigging.segments.j[last] as usize, centre);
    assert_eq!(m.node_label[centre], NodeLabel::Net(5, 5));
}

#[test]
fn deorbit_has_a_100_m_tether_of_5_segments() {
    let (scene, m) = load("deorbit");
    let t = scene.tether.as_ref().unwrap();
    assert_eq!(m.roles.tether.len(), 5);
    let total: f64 = m
        .roles
        .tether
        .clone()
        .map(|s| m.rigging.segments.l0_m[s])
        .sum();
    assert!(close(total, 100.0, 1e-12));
    assert!(m.orbit.is_some());
    assert_eq!(t.damping_n_s_m, Some(16.62));
}

/// Every `key = value` line says where its value comes from: the paper
/// (`Table 1`, `Table 2`, `paper`), a derivation, the spec, or an assumption.
#[test]
fn every_preset_value_states_its_source() {
    const SOURCES: [&str; 5] = ["Table", "paper", "assumption", "derived", "SPEC"];
    for (name, text) in scene::PRESETS {
        for (n, line) in text.lines().enumerate() {
            let t = line.trim();
            let exempt = t.is_empty()
                || t.starts_with('#')
                || t.starts_with('[')
                || t.starts_with("name =")
                || t.starts_with("description =");
            if exempt {
                continue;
            }
            let comment = t.split_once('#').map(|(_, c)| c).unwrap_or("");
            assert!(
                SOURCES.iter().any(|s| comment.contains(s)),
                "preset {name}, line {}: `{t}` needs a comment naming its source ({})",
                n + 1,
                SOURCES.join(", ")
            );
        }
    }
}
