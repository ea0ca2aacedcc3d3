//! Net generators (src/model/net.rs, issue 11): planar nets of any cell
//! count, conical and pyramidal nets, their mouth and closing ring. The
//! truths are counting formulas, the deployed geometry (mesh lengths,
//! chords, the apex's depth from the slant), graph facts (simple,
//! connected), the mass budget and the shot's momentum from the bullet
//! specs, never numbers read back from the generators.

mod common;

use std::collections::HashSet;
use tethernet::diagnostics::momentum;
use tethernet::math::Vec3;
use tethernet::model::{Model, SegmentKind};
use tethernet::sim::Simulation;

/// Net thread diameters (perimeter, median, other) [m] and density [kg/m^3].
const D_PER_M: f64 = 0.002;
const D_MED_M: f64 = 0.0015;
const D_OTH_M: f64 = 0.0005;
const RHO_KG_M3: f64 = 1390.0;

/// A free-space scene: the `[net]` keys `net` (topology, sizes, counts),
/// folded by `fold`, shot along +y from the origin, bullets on `nodes`
/// (bullet k: 0.07 + 0.001 k kg, 2 + 0.1 k m/s, 20 + k deg), then `extra`.
fn scene(net: &str, nodes: &[usize], fold: f64, extra: &str) -> String {
    let mut s = format!(
        r#"
name = "net_generators"
effects = []
[net]
{net}
youngs_modulus_pa = 25e9
density_kg_m3 = {RHO_KG_M3}
damping_ratio = 0.3
[net.threads]
perimeter_diameter_m = {D_PER_M}
median_diameter_m = {D_MED_M}
other_diameter_m = {D_OTH_M}
[net.initial]
shoot_axis = [0.0, 1.0, 0.0]
fold_scale = {fold}
"#
    );
    for (k, node) in nodes.iter().enumerate() {
        s += &format!(
            "[[bullet]]\nmass_kg = {}\ninertia_kg_m2 = [2e-5, 2e-5, 1e-5]\nnode = {node}\n\
             speed_m_s = {}\ndivergence_deg = {}\n",
            0.07 + 0.001 * k as f64,
            2.0 + 0.1 * k as f64,
            20.0 + k as f64
        );
    }
    s + "[integrator]\nmethod = \"verlet\"\n" + extra
}

fn planar(cells: usize, mesh_m: f64) -> String {
    format!(
        "topology = \"planar\"\nsize_m = {}\nmesh_m = {mesh_m}",
        cells as f64 * mesh_m
    )
}

fn conical(diameter_m: f64, mesh_m: f64, rings: usize, meridians: usize) -> String {
    format!(
        "topology = \"conical\"\nsize_m = {diameter_m}\nmesh_m = {mesh_m}\nrings = {rings}\nmeridians = {meridians}"
    )
}

fn pyramidal(cells: usize, mesh_m: f64, rings: usize) -> String {
    format!(
        "topology = \"pyramidal\"\nsize_m = {}\nmesh_m = {mesh_m}\nrings = {rings}",
        cells as f64 * mesh_m
    )
}

/// Planar corner knots with `cells` cells a side.
fn corners(cells: usize) -> Vec<usize> {
    let n = cells + 1;
    vec![0, n - 1, n * (n - 1), n * n - 1]
}

/// Position of point `p` at t = 0 [m].
fn at(sim: &Simulation, p: u32) -> Vec3 {
    sim.model().point_state(&sim.state().y, p as usize).0
}

/// The net's threads as (point a, point b, kind, l0).
fn threads(m: &Model) -> Vec<(u32, u32, SegmentKind, f64)> {
    let s = &m.rigging.segments;
    m.roles
        .net
        .clone()
        .map(|k| (s.i[k], s.j[k], s.kind[k], s.l0_m[k]))
        .collect()
}

fn count(m: &Model, kind: SegmentKind) -> usize {
    threads(m).iter().filter(|t| t.2 == kind).count()
}

fn close(a: f64, b: f64, rtol: f64) -> bool {
    (a - b).abs() <= rtol * b.abs().max(1e-300)
}

/// No self-loop, no thread twice (unordered), every knot reached from knot 0.
fn assert_simple_and_connected(m: &Model) {
    let mut seen = HashSet::new();
    let mut parent: Vec<usize> = (0..m.n_points()).collect();
    fn root(parent: &mut [usize], mut x: usize) -> usize {
        while parent[x] != x {
            parent[x] = parent[parent[x]];
            x = parent[x];
        }
        x
    }
    for (a, b, _, _) in threads(m) {
        assert_ne!(a, b, "self-loop at point {a}");
        assert!(seen.insert((a.min(b), a.max(b))), "thread {a}-{b} twice");
        let (ra, rb) = (root(&mut parent, a as usize), root(&mut parent, b as usize));
        parent[ra] = rb;
    }
    let pts = &m.roles.net_points;
    let r0 = root(&mut parent, pts[0] as usize);
    for &p in pts {
        assert_eq!(root(&mut parent, p as usize), r0, "knot point {p} cut off");
    }
}

#[test]
fn planar_counts_follow_the_formulas_for_1_to_7_and_55_cells() {
    for cells in (1..=7).chain([55]) {
        let mesh_m = if cells == 55 { 1.0 } else { 0.2 };
        let sim = common::sim(&scene(&planar(cells, mesh_m), &corners(cells), 0.1, ""));
        let m = sim.model();
        let n = cells + 1;
        assert_eq!(m.roles.net_side, n);
        assert_eq!(m.roles.net_points.len(), n * n, "{cells} cells");
        assert_eq!(threads(m).len(), 2 * n * cells, "{cells} cells");
        assert_eq!(count(m, SegmentKind::NetPerimeter), 4 * cells);
        // one median line each way for an even count, two for an odd one (none at 1)
        let medians = match cells {
            1 => 0,
            c if c % 2 == 0 => 2 * c,
            c => 4 * c,
        };
        assert_eq!(count(m, SegmentKind::NetMedian), medians, "{cells} cells");
    }
}

#[test]
fn deployed_planar_threads_are_one_mesh_long_in_a_simple_connected_graph() {
    for cells in 1..=7 {
        let mesh_m = 0.25;
        let sim = common::sim(&scene(&planar(cells, mesh_m), &corners(cells), 1.0, ""));
        let m = sim.model();
        for (a, b, _, l0) in threads(m) {
            assert_eq!(l0, mesh_m);
            let len = (at(&sim, b) - at(&sim, a)).norm();
            assert!(close(len, mesh_m, 1e-12), "{cells} cells: {len} m");
        }
        assert_simple_and_connected(m);
    }
}

#[test]
fn odd_planar_medians_and_tether_knot_sit_next_to_the_centre() {
    // 3 and 5 cells: no central line; the medians are the lines at +-mesh/2
    for cells in [3, 5] {
        let mesh_m = 0.2;
        let tether = "[chaser]\nmass_kg = 100.0\ninertia_kg_m2 = [10.0, 10.0, 10.0]\n\
                      size_m = [1.0, 1.0, 1.0]\n[chaser.initial]\nr_m = [0.0, -2.0, 0.0]\n\
                      [tether]\nlength_m = 3.0\nsegments = 3\ndiameter_m = 0.002\n\
                      youngs_modulus_pa = 25e9\ndensity_kg_m3 = 1390.0\ndamping_ratio = 0.3\n\
                      from = \"chaser\"\nto = \"net\"\n";
        let sim = common::sim(&scene(&planar(cells, mesh_m), &corners(cells), 1.0, tether));
        let m = sim.model();
        // in-plane coordinates of a knot: the net lies in the x-z plane
        let half = mesh_m / 2.0;
        let on_median = |p: Vec3, q: Vec3| {
            [(p.x, q.x), (p.z, q.z)]
                .iter()
                .any(|&(u, v)| close(u.abs(), half, 1e-9) && close(v, u, 1e-9))
        };
        for (a, b, kind, _) in threads(m) {
            let (p, q) = (at(&sim, a), at(&sim, b));
            let border = [p.x, p.z, q.x, q.z]
                .iter()
                .all(|c| close(c.abs(), cells as f64 * half, 1e-9));
            if kind == SegmentKind::NetMedian {
                assert!(on_median(p, q), "median {p:?}-{q:?}");
            } else if kind == SegmentKind::NetOther {
                assert!(!on_median(p, q) && !border, "other {p:?}-{q:?}");
            }
        }
        // the tether's net end: a knot nearest the centre, on both medians
        let last = m.roles.tether.end - 1;
        let end = m.rigging.segments.j[last];
        assert!(m.roles.net_points.contains(&end));
        let r = at(&sim, end);
        assert!(
            close(r.x.abs(), half, 1e-9) && close(r.z.abs(), half, 1e-9),
            "{r:?}"
        );
    }
}

#[test]
fn conical_counts_follow_the_formulas() {
    for (rings, meridians) in [(1, 3), (2, 4), (3, 8), (5, 12), (4, 16)] {
        let text = scene(&conical(2.0, 1.5, rings, meridians), &[0, 1, 2], 0.1, "");
        let sim = common::sim(&text);
        let m = sim.model();
        let (r, k) = (rings, meridians);
        assert_eq!(m.roles.net_points.len(), r * k + 1, "{r} x {k}");
        assert_eq!(threads(m).len(), 2 * r * k, "{r} x {k}");
        assert_eq!(count(m, SegmentKind::NetPerimeter), k, "the mouth ring");
        assert_eq!(count(m, SegmentKind::NetMedian), r * k, "the meridians");
        assert_eq!(count(m, SegmentKind::NetOther), (r - 1) * k, "inner rings");
        assert_simple_and_connected(m);
    }
}

#[test]
fn deployed_cone_meridians_are_one_mesh_and_rings_are_chords() {
    let (diameter_m, mesh_m, rings, meridians) = (2.0, 0.4, 4, 10);
    let sim = common::sim(&scene(
        &conical(diameter_m, mesh_m, rings, meridians),
        &[0, 5],
        1.0,
        "",
    ));
    let m = sim.model();
    let radius_m = diameter_m / 2.0;
    let slant_m = rings as f64 * mesh_m;
    let depth_m = (slant_m * slant_m - radius_m * radius_m).sqrt();
    let rho = |p: Vec3| (p.x * p.x + p.z * p.z).sqrt();
    for (a, b, kind, l0) in threads(m) {
        let (p, q) = (at(&sim, a), at(&sim, b));
        let len = (q - p).norm();
        assert!(close(len, l0, 1e-12), "deployed at rest length");
        if kind == SegmentKind::NetMedian {
            assert!(close(len, mesh_m, 1e-12), "meridian {len} m");
        } else {
            // a ring thread: both ends on one circle about the axis, a chord of it
            assert!(close(p.y, q.y, 1e-12) || p.y.abs() < 1e-12);
            assert!(close(rho(p), rho(q), 1e-12));
            let chord = 2.0 * rho(p) * (std::f64::consts::PI / meridians as f64).sin();
            assert!(close(len, chord, 1e-12), "ring {len} m, chord {chord} m");
            if kind == SegmentKind::NetPerimeter {
                assert!(p.y.abs() < 1e-12 && close(rho(p), radius_m, 1e-12));
            }
        }
    }
    // the apex: on the axis, depth behind the mouth (the shot runs along +y)
    let apex = at(&sim, *m.roles.net_points.last().unwrap());
    assert!(
        close(apex.y, -depth_m, 1e-12) && rho(apex) < 1e-12,
        "{apex:?}"
    );
}

#[test]
fn pyramids_count_and_measure_by_formula() {
    for (cells, rings) in [(1, 1), (2, 2), (3, 4)] {
        let mesh_m = 0.5;
        let side_m = cells as f64 * mesh_m;
        let k = 4 * cells;
        let bullets = [0, cells, 2 * cells, 3 * cells];
        let sim = common::sim(&scene(&pyramidal(cells, mesh_m, rings), &bullets, 1.0, ""));
        let m = sim.model();
        assert_eq!(m.roles.net_points.len(), rings * k + 1);
        assert_eq!(threads(m).len(), 2 * rings * k);
        assert_eq!(count(m, SegmentKind::NetPerimeter), k);
        assert_simple_and_connected(m);
        // a face's mid-line slant rings * mesh over the half side gives the depth
        let slant_m = rings as f64 * mesh_m;
        let depth_m = (slant_m * slant_m - side_m * side_m / 4.0).sqrt();
        let apex = at(&sim, *m.roles.net_points.last().unwrap());
        assert!(close(apex.y, -depth_m, 1e-12), "apex {apex:?}");
        // the bullets' knots are the mouth's corners
        for b in bullets {
            let p = at(&sim, m.roles.net_points[b]);
            assert!(close(p.x.abs(), side_m / 2.0, 1e-12) && close(p.z.abs(), side_m / 2.0, 1e-12));
        }
        for (a, b, kind, _) in threads(m) {
            let (p, q) = (at(&sim, a), at(&sim, b));
            let len = (q - p).norm();
            if kind == SegmentKind::NetMedian {
                // a meridian: 1 / rings of its line from the mouth to the apex;
                // its upper end lies the fraction 1 + y / depth of that line from the apex
                let upper = if p.y > q.y { p } else { q };
                let whole = (apex - upper).norm() / (1.0 + upper.y / depth_m);
                assert!(close(len, whole / rings as f64, 1e-9), "meridian {len} m");
                if upper.x.abs() < 1e-12 || upper.z.abs() < 1e-12 {
                    assert!(close(len, mesh_m, 1e-9), "mid-face meridian {len} m");
                }
            } else {
                // a ring thread: the mouth's mesh scaled with the ring's height
                let scale = 1.0 + p.y / depth_m;
                assert!(close(p.y, q.y, 1e-9) || p.y.abs() < 1e-12);
                assert!(close(len, mesh_m * scale, 1e-9), "ring {len} m");
            }
        }
    }
}

#[test]
fn net_mass_is_exactly_net_mass_kg_for_every_topology() {
    let nets = [
        planar(3, 0.2),
        planar(4, 0.2),
        conical(1.0, 0.25, 3, 8),
        pyramidal(2, 0.4, 3),
    ];
    for net in nets {
        let net_kg = 0.5;
        let text = scene(&format!("{net}\nmass_kg = {net_kg}"), &[0, 1], 0.1, "");
        let sim = common::sim(&text);
        let total_kg = sim.rigging().masses.total_kg();
        let bullets_kg = 0.07 + 0.071;
        assert!(
            close(total_kg - bullets_kg, net_kg, 1e-12),
            "{net}: net {} kg",
            total_kg - bullets_kg
        );
    }
}

#[test]
fn folded_nets_start_slack_and_the_bullets_carry_the_shot() {
    let cases = [
        (planar(5, 0.2), corners(5)),
        (planar(6, 0.2), corners(6)),
        (conical(2.0, 0.5, 3, 8), (0..8).collect()),
        (pyramidal(2, 0.5, 3), vec![0, 1, 2, 3, 4, 5, 6, 7]),
    ];
    for (net, nodes) in cases {
        let sim = common::sim(&scene(&net, &nodes, 0.1, ""));
        let m = sim.model();
        for (a, b, _, l0) in threads(m) {
            let len = (at(&sim, b) - at(&sim, a)).norm();
            assert!(len <= l0, "{net}: {len} m > l0 {l0} m");
        }
        // knots at rest: the whole momentum is the bullets', each shot as specified
        let axis = Vec3::y();
        let mut p_expected = Vec3::zeros();
        for (k, &body) in m.roles.bullets.iter().enumerate() {
            let r = sim.state().y[m.layout.body_r(body)..][..3].to_vec();
            let r = Vec3::new(r[0], r[1], r[2]);
            let radial = r - axis * r.dot(&axis);
            let out = radial.try_normalize(1e-12).unwrap_or(Vec3::zeros());
            let (speed, div) = (2.0 + 0.1 * k as f64, (20.0 + k as f64).to_radians());
            let v = speed * (div.cos() * axis + div.sin() * out);
            p_expected += sim.rigging().masses.body_kg[body] * v;
        }
        let (p, _) = momentum(m, &sim.rigging().masses, &sim.state().y);
        assert!(
            (p - p_expected).norm() <= 1e-12 * p_expected.norm(),
            "{net}: p {p:?}, specs {p_expected:?}"
        );
    }
}

#[test]
fn envisat_sized_planar_net_builds_with_3136_knots() {
    // paper 3.2: 55 x 55 m, 1 m mesh, four bullets at 5 m/s
    let text =
        scene(&planar(55, 1.0), &corners(55), 0.05, "").replace("speed_m_s = 2", "speed_m_s = 5");
    let sim = common::sim(&text);
    let m = sim.model();
    assert_eq!(m.roles.net_points.len(), 3136);
    assert_eq!(m.roles.net_side, 56);
    assert_eq!(threads(m).len(), 2 * 56 * 55);
    assert_eq!(m.roles.bullets.len(), 4);
}

#[test]
fn closing_ring_runs_along_the_cone_mouth() {
    let (diameter_m, meridians) = (2.0, 12);
    let ring = "[net.closing]\ndiameter_m = 0.001\n";
    let sim = common::sim(&scene(
        &conical(diameter_m, 0.5, 3, meridians),
        &[0, 3, 6, 9],
        0.1,
        ring,
    ));
    let m = sim.model();
    let closing = m.closing.as_ref().expect("ring");
    let chord = diameter_m * (std::f64::consts::PI / meridians as f64).sin();
    let mouth: HashSet<u32> = m.roles.net_points[..meridians].iter().copied().collect();
    assert_eq!(
        m.roles.closing.len(),
        meridians,
        "one ring segment per mouth thread"
    );
    for span in &closing.spans {
        assert_eq!(
            span.points.len(),
            4,
            "3 gaps between bullets 3 meridians apart"
        );
        assert!(span.points.iter().all(|p| mouth.contains(p)));
        assert!(close(span.length_m, 3.0 * chord, 1e-12));
    }
    for s in m.roles.closing.clone() {
        assert!(close(m.rigging.segments.l0_m[s], chord, 1e-12));
    }
}

#[test]
fn pyramid_suggests_corners_and_mid_edges() {
    let geo = tethernet::model::net::pyramidal(2.0, 4, 1.0, 2);
    assert_eq!(geo.bullet_knots, vec![0, 2, 4, 6, 8, 10, 12, 14]);
    assert_eq!(geo.mouth, (0..16).collect::<Vec<_>>());
    assert_eq!(geo.tether_knot, 2 * 16);
    let odd = tethernet::model::net::pyramidal(3.0, 3, 1.0, 2);
    assert_eq!(odd.bullet_knots, vec![0, 3, 6, 9], "corners only");
}

#[test]
fn diagonals_add_both_diagonals_of_every_cell_the_main_ones_as_medians() {
    for cells in [1, 3, 4] {
        let mesh_m = 0.2;
        let net = format!("{}\ndiagonals = true", planar(cells, mesh_m));
        let sim = common::sim(&scene(&net, &corners(cells), 1.0, ""));
        let m = sim.model();
        let n = cells + 1;
        assert_eq!(threads(m).len(), 2 * n * cells + 2 * cells * cells);
        let line_medians = match cells {
            1 => 0,
            c if c % 2 == 0 => 2 * c,
            c => 4 * c,
        };
        // each main diagonal crosses `cells` cells
        assert_eq!(count(m, SegmentKind::NetMedian), line_medians + 2 * cells);
        let mut diagonal = 0;
        for (a, b, kind, l0) in threads(m) {
            let d = at(&sim, b) - at(&sim, a);
            assert!(close(d.norm(), l0, 1e-12));
            if d.x.abs() > 1e-12 && d.z.abs() > 1e-12 {
                diagonal += 1;
                assert!(close(l0, mesh_m * 2f64.sqrt(), 1e-12));
                // a main diagonal's cell diagonal: its ends at |x| = |z|
                let p = at(&sim, a);
                let main = close(p.x.abs(), p.z.abs(), 1e-9) && close(d.x.abs(), d.z.abs(), 1e-9);
                let on_main = main && {
                    let q = at(&sim, b);
                    close(q.x.abs(), q.z.abs(), 1e-9)
                };
                assert_eq!(kind == SegmentKind::NetMedian, on_main, "{p:?} + {d:?}");
            }
        }
        assert_eq!(diagonal, 2 * cells * cells);
        assert_simple_and_connected(m);
    }
}
