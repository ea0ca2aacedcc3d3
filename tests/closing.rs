//! Closing ring on the winch inputs (src/model/ring.rs, src/winch.rs): topology along the
//! mouth, reeled mass on the winch's bullet, momentum-conserving mass
//! exchange, the energy ledger across a command, merging instead of
//! infinitely stiff segments, clamping with a warning, state round trip,
//! and the FMU path. The truths are the spec's formulas (rho A l0 lumping,
//! k = E A / l0, ring mass rho A L0) and conservation laws, never numbers
//! read back from the code.

mod common;

use tethernet::diagnostics::{energy, momentum};
use tethernet::forces::external::Inputs;
use tethernet::model::SegmentKind;
use tethernet::sim::Simulation;
use tethernet::state::State;

const DEPLOY: &str = include_str!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/src/scene/presets/deploy.toml"
));

/// The deploy preset (11 x 11 knots, 0.2 m mesh, bullets at the corners)
/// with a closing ring of diameter 2 mm of the net's material.
fn ring_scene(extra: &str) -> String {
    format!("{DEPLOY}\n[net.closing]\ndiameter_m = 0.002\n{extra}\n")
}

/// Technora density and modulus of the deploy preset, ring area.
const RHO: f64 = 1390.0;
const E_PA: f64 = 25e9;
fn rho_a() -> f64 {
    RHO * std::f64::consts::PI * 0.002f64.powi(2) / 4.0
}
fn ea() -> f64 {
    E_PA * std::f64::consts::PI * 0.002f64.powi(2) / 4.0
}

fn reel(sim: &mut Simulation, s: [f64; 4]) {
    let mut i = sim.inputs().clone();
    i.winch_reeled_m = s.to_vec();
    sim.set_inputs(i).expect("finite inputs");
}

fn closing_segments(sim: &Simulation) -> std::ops::Range<usize> {
    sim.model().roles.closing.clone()
}

#[test]
fn ring_runs_along_the_mouth_through_every_bullet() {
    let sim = common::sim(&ring_scene(""));
    let plain = common::sim(DEPLOY);
    let m = sim.model();
    let ring = m.closing.as_ref().expect("ring");
    assert_eq!(m.winches(), 4, "one winch per bullet");
    let seg = &sim.rigging().segments;
    let n_ring = seg
        .kind
        .iter()
        .filter(|k| **k == SegmentKind::Closing)
        .count();
    assert_eq!(n_ring, 40, "4 (n - 1) perimeter gaps");
    assert_eq!(closing_segments(&sim).len(), 40);
    // span k starts at bullet k's knot and ends at another bullet's knot, 2 m stored
    let bullet_point = |b: usize| m.roles.net_points[[0, 10, 110, 120][b]];
    for (k, span) in ring.spans.iter().enumerate() {
        assert_eq!(span.bullet, k);
        assert_eq!(span.points[0], bullet_point(k));
        let last = *span.points.last().unwrap();
        assert!((0..4).any(|b| b != k && bullet_point(b) == last));
        assert_eq!(span.points.len(), 11, "10 gaps of the mesh");
        assert!((span.length_m - 2.0).abs() < 1e-12);
        // every gap joins two neighbouring perimeter knots: 0.2 m apart deployed
        for s in span.segments.clone() {
            assert!((seg.l0_m[s] - 0.2).abs() < 1e-15);
            assert!((seg.k_n_m[s] - ea() / 0.2).abs() < 1e-9 * seg.k_n_m[s]);
        }
    }
    // the ring adds rho A times the 8 m perimeter, nothing else
    let added = sim.rigging().masses.total_kg() - plain.rigging().masses.total_kg();
    let expected = rho_a() * 8.0;
    assert!(
        (added - expected).abs() < 1e-12 * expected,
        "ring mass {added} kg, rho A L = {expected} kg"
    );
}

#[test]
fn reeling_moves_mass_onto_the_winch_bullet_with_its_momentum() {
    let mut sim = common::sim(&ring_scene(""));
    sim.advance_to(0.3).unwrap(); // knots moving at different velocities
    let bullet0 = sim.model().roles.bullets[0];
    let m_b0 = sim.rigging().masses.body_kg[bullet0];
    let mass0 = sim.rigging().masses.total_kg();
    let (p0, _) = momentum(sim.model(), &sim.rigging().masses, &sim.state().y);
    let e0 = sim.energy();
    // the kernel a communication step applies chunk by chunk, at one instant
    let (model, mut rigging, mut state) = (
        sim.model().clone(),
        sim.rigging().clone(),
        sim.state().clone(),
    );
    tethernet::winch::reel_to(&model, &mut rigging, &mut state, &[0.5, 0.0, 0.0, 0.0]);
    let (m, rg) = (&model, &rigging);
    // span 0 keeps 10 segments of (2 - 0.5) / 10 m, k = E A / l0
    let span = &m.closing.as_ref().unwrap().spans[0];
    for s in span.segments.clone() {
        assert!((rg.segments.l0_m[s] - 0.15).abs() < 1e-15);
        assert!((rg.segments.k_n_m[s] - ea() / 0.15).abs() < 1e-9 * rg.segments.k_n_m[s]);
    }
    // bullet 0: the reeled rho A s plus the change of its half segment
    let expected = rho_a() * 0.5 + 0.5 * rho_a() * (0.15 - 0.2);
    let got = rg.masses.body_kg[bullet0] - m_b0;
    assert!(
        (got - expected).abs() < 1e-12 * expected,
        "bullet gains {got} kg, expected {expected} kg"
    );
    let mass1 = rg.masses.total_kg();
    assert!((mass1 - mass0).abs() <= 4.0 * f64::EPSILON * mass0);
    let (p1, _) = momentum(m, &rg.masses, &state.y);
    assert!(
        (p1 - p0).norm() <= 1e-14 * p0.norm(),
        "momentum jumps by {:e}",
        (p1 - p0).norm()
    );
    let e1 = energy(m, rg, &state);
    assert!(e1.kinetic_j <= e0.kinetic_j, "the exchange is inelastic");
    assert!(e1.dissipated_j >= e0.dissipated_j);
    assert!(
        (e1.balance_j() - e0.balance_j()).abs() <= 1e-12 * e0.balance_j(),
        "ledger {} -> {}",
        e0.balance_j(),
        e1.balance_j()
    );
}

/// What a reeling run measured.
struct Run {
    /// Verlet substep over the first, the smallest and the last 0.01 s [s].
    h0: f64,
    h_min: f64,
    h_last: f64,
    /// Largest relative drift of total mass and of linear momentum.
    mass_err: f64,
    p_err: f64,
    sim: Simulation,
}

/// Free deployment, the ring reeled to 20% of its length (1.6 of 2 m per
/// span) from 0.5 s to 3 s in 0.01 s steps through `set_inputs`, held to 3.5 s.
fn reel_to_20_percent(extra: &str) -> Run {
    let mut sim = common::sim(&ring_scene(extra));
    let mass0 = sim.rigging().masses.total_kg();
    let (p0, _) = momentum(sim.model(), &sim.rigging().masses, &sim.state().y);
    let dt = 0.01;
    let (t_reel0, t_reel1, n_steps) = (0.5, 3.0, 350);
    let mut h0 = None;
    let (mut h_min, mut h_last) = (f64::INFINITY, 0.0);
    let (mut mass_err, mut p_err): (f64, f64) = (0.0, 0.0);
    for k in 0..n_steps {
        let t = k as f64 * dt;
        let f = ((t - t_reel0) / (t_reel1 - t_reel0)).clamp(0.0, 1.0);
        reel(&mut sim, [1.6 * f; 4]);
        let steps0 = sim.state().work.steps;
        sim.advance_to((k + 1) as f64 * dt)
            .unwrap_or_else(|e| panic!("{e}"));
        let h = dt / (sim.state().work.steps - steps0) as f64;
        h0.get_or_insert(h);
        h_min = h_min.min(h);
        h_last = h;
        assert!(sim.state().y.iter().all(|x| x.is_finite()));
        mass_err = mass_err.max((sim.rigging().masses.total_kg() - mass0).abs() / mass0);
        let (p, _) = momentum(sim.model(), &sim.rigging().masses, &sim.state().y);
        p_err = p_err.max((p - p0).norm() / p0.norm());
    }
    Run {
        h0: h0.unwrap(),
        h_min,
        h_last,
        mass_err,
        p_err,
        sim,
    }
}

#[test]
fn reeling_to_20_percent_keeps_mass_momentum_and_the_step() {
    let mut run = reel_to_20_percent("");
    let sim = &mut run.sim;
    assert!(
        sim.take_warnings().is_empty(),
        "no command was out of range"
    );
    assert_eq!(sim.state().closing_reeled_m, vec![1.6; 4]);
    // 0.4 m left per span, 0.04 m per gap, l_min = 0.1 m (half the mesh):
    // level 2 (4 gaps hold 0.16 m), knot 8 is dropped (2 gaps to the end
    // hold 0.08 m): segments over 4 and 6 gaps keep their shares, 8 slots idle
    for span in &sim.model().closing.as_ref().unwrap().spans {
        let active: Vec<usize> = span
            .segments
            .clone()
            .filter(|&s| sim.rigging().segments.k_n_m[s] > 0.0)
            .collect();
        assert_eq!(active.len(), 2);
        let l0: Vec<f64> = active
            .iter()
            .map(|&s| sim.rigging().segments.l0_m[s])
            .collect();
        for (l, want) in l0.iter().zip([0.16, 0.24]) {
            assert!((l - want).abs() < 1e-12, "{l0:?}");
        }
    }
    let Run {
        h0,
        h_min,
        h_last,
        mass_err,
        p_err,
        ..
    } = run;
    eprintln!(
        "closing to 20%: substep {h0:e} s at start, {h_last:e} s at the end, min {h_min:e} s; \
         mass error {mass_err:e}, momentum error {p_err:e} (relative)"
    );
    assert!(mass_err <= 1e-14, "total mass drifts {mass_err:e}");
    assert!(p_err <= 1e-12, "linear momentum drifts {p_err:e}");
    assert!(
        h_min >= 0.5 * h0,
        "verlet substep fell from {h0:e} s to {h_min:e} s"
    );
}

/// Elastic energy of span 0's ring segments with its knots on a straight
/// line, `d` [m] apart (a uniformly strained span).
fn straight_span_energy(sim: &mut Simulation, s: f64, d: f64) -> f64 {
    let model = sim.model().clone();
    let mut rigging = model.rigging.clone();
    let ring = model.closing.as_ref().unwrap();
    ring.configure(&[s, 0.0, 0.0, 0.0], &mut rigging);
    let span = &ring.spans[0];
    let mut r = vec![tethernet::math::Vec3::zeros(); model.n_points()];
    for (g, &p) in span.points.iter().enumerate() {
        r[p as usize] = tethernet::math::Vec3::new(g as f64 * d, 0.0, 0.0);
    }
    let seg = &rigging.segments;
    span.segments
        .clone()
        .map(|k| {
            let rij = r[seg.j[k] as usize] - r[seg.i[k] as usize];
            tethernet::forces::tension::elastic_energy(rij, seg.l0_m[k], seg.k_n_m[k])
        })
        .sum()
}

#[test]
fn a_merge_does_not_change_the_energy_of_a_uniformly_strained_span() {
    // 10 gaps of 0.2 m, l_min 0.1 m: at s = 1 m every gap holds 0.1 m and
    // pairs merge. A thread of E A, length L stretched uniformly by strain
    // e stores E A L e^2 / 2 however it is cut: across the merge the energy
    // of a straight span is continuous (1e-9 m of command apart).
    let mut sim = common::sim(&ring_scene(""));
    let ring = sim.model().closing.clone().unwrap();
    let d = 0.1 * 1.01;
    let (below, above) = (1.0 - 1e-9, 1.0 + 1e-9);
    assert_eq!(ring.active_segments(0, below), 10);
    assert_eq!(ring.active_segments(0, above), 5);
    let (e0, e1) = (
        straight_span_energy(&mut sim, below, d),
        straight_span_energy(&mut sim, above, d),
    );
    let expected = 0.5 * ea() * 1.0 * 0.01f64.powi(2);
    assert!(
        (e0 - expected).abs() < 1e-6 * expected,
        "{e0} vs {expected}"
    );
    assert!((e1 - e0).abs() < 1e-6 * e0, "merge: {e0} J -> {e1} J");
    // and at the next level (0.05 m per gap: knots 0, 4, 10)
    let s3 = 2.0 - 10.0 * 0.1 / 2.0;
    assert_eq!(ring.ring_knots(0, s3 - 1e-9), vec![0, 2, 4, 6, 8, 10]);
    assert_eq!(ring.ring_knots(0, s3 + 1e-9), vec![0, 4, 10]);
    let (f0, f1) = (
        straight_span_energy(&mut sim, s3 - 1e-9, 0.05 * 1.01),
        straight_span_energy(&mut sim, s3 + 1e-9, 0.05 * 1.01),
    );
    assert!((f1 - f0).abs() < 1e-6 * f0, "merge: {f0} J -> {f1} J");
}

#[test]
fn reeling_in_never_threads_a_skipped_knot_again_and_keeps_l_min() {
    // a knot the ring skipped hangs on its slack perimeter thread up to a
    // mesh off the ring's line: threading it again would start its segment
    // far beyond l0 (a yank). Sweep every span's command over its range.
    for lmin in ["", "min_segment_m = 0.03", "min_segment_m = 0.07"] {
        let sim = common::sim(&ring_scene(lmin));
        let ring = sim.model().closing.clone().unwrap();
        let l_min = ring.min_segment_m;
        let mut prev = ring.ring_knots(0, 0.0);
        assert_eq!(prev, (0..=10).collect::<Vec<_>>());
        let top = ring.max_reel_m(0);
        for i in 1..=4000 {
            let s = top * i as f64 / 4000.0;
            let knots = ring.ring_knots(0, s);
            assert!(
                knots.iter().all(|j| prev.contains(j)),
                "l_min {l_min}, s {s}: {knots:?} not within {prev:?}"
            );
            let share = ring.gap_share_m(0, s);
            for w in knots.windows(2) {
                assert!((w[1] - w[0]) as f64 * share >= l_min * (1.0 - 1e-9));
            }
            assert_eq!(
                (knots[0], *knots.last().unwrap()),
                (0, 10),
                "both ends stay"
            );
            prev = knots;
        }
        assert_eq!(prev, vec![0, 10], "one segment at the limit");
    }
}

#[test]
fn one_coarse_winch_command_follows_the_same_ramp_as_fine_commands() {
    // first-order hold: a command is reached at the end of the step at
    // constant speed, so one 50 ms step to 0.1 m and 10 steps of 5 ms along
    // the straight line to 0.1 m reel the ring alike. (The deploying net is
    // chaotic, a 1e-15 m change of command grows to cm in 0.5 s, so the
    // comparison is kept short.)
    let mut coarse = common::sim(&ring_scene(""));
    let mut fine = common::sim(&ring_scene(""));
    let mut jump = common::sim(&ring_scene(""));
    for s in [&mut coarse, &mut fine, &mut jump] {
        s.advance_to(0.3).unwrap();
    }
    let target = [0.1, 0.05, 0.0, 0.1];
    reel(&mut coarse, target);
    coarse.advance_to(0.35).unwrap();
    for k in 1..=10 {
        let f = k as f64 / 10.0;
        reel(&mut fine, target.map(|x| x * f));
        fine.advance_to(0.3 + 0.005 * k as f64).unwrap();
    }
    assert_eq!(coarse.state().closing_reeled_m, target.to_vec());
    assert_eq!(
        coarse.state().closing_reeled_m,
        fine.state().closing_reeled_m
    );
    let lay = coarse.model().layout;
    let (a, b) = (&coarse.state().y, &fine.state().y);
    let worst = (0..coarse.model().n_nodes())
        .flat_map(|i| (0..3).map(move |c| lay.node_r(i) + c))
        .map(|k| (a[k] - b[k]).abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-9, "knots differ by {worst} m");
    // what the ramp avoids: the same length applied at once pulls the ring
    // with up to E A ds / L (~4 kN for 0.1 m of a 2 m span of 2 mm
    // Technora; less the slack it had)
    let ring_max = |s: &mut Simulation| {
        let t = s.tensions();
        t[closing_segments(s)].iter().copied().fold(0.0, f64::max)
    };
    let model = jump.model().clone();
    let mut rigging = jump.rigging().clone();
    let mut state = jump.state().clone();
    tethernet::winch::reel_to(&model, &mut rigging, &mut state, &target);
    jump.set_state(state).unwrap();
    let (ramped, jumped) = (ring_max(&mut coarse), ring_max(&mut jump));
    eprintln!("ring tension: ramped {ramped} N, jumped {jumped} N");
    assert!(jumped > 0.25 * ea() * 0.1 / 2.0, "jump {jumped} N");
    assert!(
        ramped < 0.1 * jumped,
        "ramped {ramped} N vs jump {jumped} N"
    );
}

#[test]
fn merging_keeps_the_substep_longer_than_shrinking_every_segment() {
    let merged = reel_to_20_percent("");
    // l_min far below 0.04 m: all 10 segments of every span shrink to 0.04 m
    let shrunk = reel_to_20_percent("min_segment_m = 0.001");
    eprintln!(
        "end substep: merged {:e} s, not merged {:e} s (start {:e} s)",
        merged.h_last, shrunk.h_last, merged.h0
    );
    assert!(shrunk.mass_err <= 1e-14 && shrunk.p_err <= 1e-12);
    assert!(
        merged.h_last > 1.2 * shrunk.h_last,
        "merged {:e} s vs not merged {:e} s",
        merged.h_last,
        shrunk.h_last
    );
}

#[test]
fn any_command_stays_finite_and_out_of_range_commands_clamp_with_a_warning() {
    let mut sim = common::sim(&ring_scene("min_segment_m = 0.05"));
    let mass0 = sim.rigging().masses.total_kg();
    let mut t = 0.0;
    for s in [
        -0.3, 0.0, 0.4, 1.0, 1.5, 1.9, 1.95, 1.999, 2.0, 2.5, 50.0, 0.2,
    ] {
        reel(&mut sim, [s, 0.5 * s, 0.0, 2.0 * s]);
        t += 2e-3;
        sim.advance_to(t)
            .unwrap_or_else(|e| panic!("command {s}: {e}"));
        assert!(sim.state().y.iter().all(|x| x.is_finite()), "command {s}");
        let (m, rg) = (sim.model(), sim.rigging());
        assert!((rg.masses.total_kg() - mass0).abs() <= 1e-14 * mass0);
        for (k, span) in m.closing.as_ref().unwrap().spans.iter().enumerate() {
            let reeled = sim.state().closing_reeled_m[k];
            assert!((0.0..=2.0 - 0.05).contains(&reeled));
            for seg in span.segments.clone() {
                let (l0, kk) = (rg.segments.l0_m[seg], rg.segments.k_n_m[seg]);
                assert!(l0 >= 0.05 * (1.0 - 1e-12) && kk <= ea() / 0.05 * (1.0 + 1e-12));
            }
        }
    }
    let w = sim.take_warnings();
    // negative winch 1 and 2, winch 4 beyond 2 m at s = 1.0 .. 50, winch 1 at 2.0 .. 50, winch 2 at 50
    assert!(
        w.iter().any(|m| m.contains("winch[1].reeled = -0.3")),
        "{w:?}"
    );
    assert!(
        w.iter().any(|m| m.contains("winch[4].reeled = 3.8")),
        "{w:?}"
    );
    assert!(
        w.iter().any(|m| m.contains("winch[2].reeled = 25")),
        "{w:?}"
    );
    assert!(w.iter().all(|m| m.contains("clamped to")), "{w:?}");
    // a span reeled to its limit keeps one segment of l_min between two bullets
    reel(&mut sim, [1e3, 0.0, 0.0, 0.0]);
    sim.advance_to(t + 2e-3).unwrap();
    let (m, seg) = (sim.model(), &sim.rigging().segments);
    let span = &m.closing.as_ref().unwrap().spans[0];
    let active: Vec<usize> = span
        .segments
        .clone()
        .filter(|&s| seg.k_n_m[s] > 0.0)
        .collect();
    assert_eq!(active.len(), 1);
    assert!((seg.l0_m[active[0]] - 0.05).abs() < 1e-12);
    assert_eq!(seg.i[active[0]], span.points[0]);
    assert_eq!(seg.j[active[0]], *span.points.last().unwrap());
}

#[test]
fn a_clamped_command_warns_once_until_it_changes() {
    let mut sim = common::sim(&ring_scene(""));
    reel(&mut sim, [5.0, 0.0, 0.0, 0.0]);
    let w = sim.take_warnings();
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(
        w[0].contains("winch[1].reeled = 5 m clamped to 1.9 m"),
        "{}",
        w[0]
    );
    sim.advance_to(1e-3).unwrap();
    assert_eq!(
        sim.state().closing_reeled_m[0],
        1.9,
        "reached over the step"
    );
    reel(&mut sim, [5.0, 0.0, 0.0, 0.0]);
    assert!(sim.take_warnings().is_empty(), "same command: no repeat");
    reel(&mut sim, [6.0, 0.0, 0.0, 0.0]);
    assert_eq!(sim.take_warnings().len(), 1);
    // winches 5..8 do not exist here: ignored by the core (the FMU warns)
    let mut i = sim.inputs().clone();
    i.winch_reeled_m.resize(8, 0.0);
    i.winch_reeled_m[6] = 1.0;
    sim.set_inputs(i).unwrap();
    assert!(sim.take_warnings().is_empty());
}

#[test]
fn state_round_trip_and_reset_restore_the_ring() {
    let mut a = common::sim(&ring_scene(""));
    a.advance_to(0.4).unwrap();
    reel(&mut a, [0.3, 1.2, 1.85, 0.0]);
    a.advance_to(0.45).unwrap();
    let saved = a.state().encode();
    let masses = a.rigging().masses.node_kg.clone();
    let decoded = State::decode(&saved, a.state().y.len()).unwrap();
    assert_eq!(&decoded, a.state());

    let mut b = common::sim(&ring_scene(""));
    b.set_state(decoded).unwrap();
    assert_eq!(b.rigging().masses.node_kg, masses);
    assert_eq!(b.rigging().segments.l0_m, a.rigging().segments.l0_m);
    assert_eq!(b.rigging().segments.i, a.rigging().segments.i);
    a.advance_to(0.5).unwrap();
    b.advance_to(0.5).unwrap();
    assert_eq!(a.state().y, b.state().y, "bit-identical continuation");

    let fresh = common::sim(&ring_scene(""));
    a.reset();
    assert_eq!(a.rigging().masses.node_kg, fresh.rigging().masses.node_kg);
    assert_eq!(a.rigging().segments.k_n_m, fresh.rigging().segments.k_n_m);
    assert_eq!(a.state().closing_reeled_m, vec![0.0; 4]);
    assert_eq!(a.inputs(), &Inputs::default());
}

#[test]
fn scene_errors_name_the_closing_table() {
    let bad = |extra: &str, bullets_moved: bool| {
        let mut text = ring_scene(extra);
        if bullets_moved {
            text = text.replacen("node = 10 ", "node = 60 ", 1);
        }
        let sc = tethernet::scene::parse(&text, "test").unwrap();
        Simulation::new(&sc).err().expect("refused").to_string()
    };
    let e = bad("min_segment_m = 0.3", false);
    assert!(e.contains("net.closing.min_segment_m"), "{e}");
    let text = format!("{DEPLOY}\n[net.closing]\ndiameter_m = -1.0\n");
    let sc = tethernet::scene::parse(&text, "test").unwrap();
    let e = Simulation::new(&sc).err().expect("refused").to_string();
    assert!(e.contains("net.closing.diameter_m"), "{e}");
    let e = bad("", true);
    assert!(
        e.contains("bullet[1].node") && e.contains("perimeter"),
        "{e}"
    );
}

mod fmu {
    //! The FMU adapter: a nonzero command on a present winch acts without the
    //! "no effect" warning; a clamped command is logged as a warning.
    use std::ffi::{CStr, CString, c_char, c_void};
    use std::ptr::null;
    use std::sync::Mutex;
    use tethernet::fmi::types::*;
    use tethernet::fmi::variables;
    use tethernet::fmi::*;

    type Log = Mutex<Vec<String>>;

    // non-variadic stand-in for the host logger (as in tests/fmi_abi.rs)
    unsafe extern "C" fn logger(
        env: fmi2ComponentEnvironment,
        _name: fmi2String,
        status: fmi2Status,
        _cat: fmi2String,
        msg: fmi2String,
    ) {
        let log = unsafe { &*(env as *const Log) };
        let m = unsafe { CStr::from_ptr(msg as *const c_char) }.to_string_lossy();
        log.lock().unwrap().push(format!("[{status:?}] {m}"));
    }
    type Plain = unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
    );
    type Variadic = unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        ...
    );

    fn vr(name: &str) -> u32 {
        variables::by_name(name).unwrap().vr
    }

    /// Run one 0.05 s step with `winch[1].reeled = s`; bullet 1's y and the log.
    fn run(scene_path: &str, s: f64) -> (f64, Vec<String>, fmi2Status, fmi2Status) {
        let log = Box::new(Log::default());
        let plain: Plain = logger;
        // SAFETY: same ABI for the fixed arguments (see tests/fmi_abi.rs)
        let variadic = unsafe { std::mem::transmute::<Plain, Variadic>(plain) };
        let cb = fmi2CallbackFunctions {
            logger: Some(variadic),
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: &*log as *const Log as *mut c_void,
        };
        let guid = CString::new(guid()).unwrap();
        let scene = CString::new(scene_path).unwrap();
        unsafe {
            let c = fmi2Instantiate(c"ring".as_ptr(), 1, guid.as_ptr(), null(), &cb, 0, 1);
            assert!(!c.is_null());
            assert_eq!(
                fmi2SetString(c, &vr("scene"), 1, &scene.as_ptr()),
                fmi2Status::OK
            );
            fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
            fmi2EnterInitializationMode(c);
            assert_eq!(fmi2ExitInitializationMode(c), fmi2Status::OK, "{:?}", log);
            let set = fmi2SetReal(c, &vr("winch[1].reeled"), 1, &s);
            let st = fmi2DoStep(c, 0.0, 0.05, 1);
            let mut y = f64::NAN;
            fmi2GetReal(c, &vr("bullet[1].r_lvlh[2]"), 1, &mut y);
            fmi2FreeInstance(c);
            let msgs = log.lock().unwrap().clone();
            (y, msgs, set, st)
        }
    }

    #[test]
    fn fmu_winch_acts_and_a_clamped_command_is_logged() {
        let dir = std::env::temp_dir().join(format!("tethernet-closing-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("ring.toml");
        std::fs::write(&path, super::ring_scene("")).unwrap();
        let p = path.to_str().unwrap();
        let (y0, _, _, _) = run(p, 0.0);
        let (y1, log1, set1, step1) = run(p, 0.5);
        let (_, log2, _, step2) = run(p, 9.0);
        std::fs::remove_dir_all(&dir).unwrap();
        assert_eq!(set1, fmi2Status::OK, "present winch: {log1:?}");
        // the step that applies a clamped command says so in its status
        assert_eq!(step1, fmi2Status::OK, "{log1:?}");
        assert_eq!(step2, fmi2Status::Warning, "{log2:?}");
        assert!(!log1.iter().any(|m| m.contains("no effect")), "{log1:?}");
        assert!(y1 != y0, "reeled mass slows bullet 1: {y0} vs {y1}");
        assert!(
            log2.iter()
                .any(|m| m.starts_with("[Warning]") && m.contains("winch[1].reeled = 9 m clamped")),
            "{log2:?}"
        );
    }
}

#[test]
fn implicit_integrator_follows_the_rewired_ring() {
    // the implicit scheme's matrix pattern follows the ring's changing pairs
    let text = ring_scene("").replacen(
        "method = \"verlet\"",
        "method = \"implicit\"\nstep_s = 1e-4",
        1,
    );
    let mut sim = common::sim(&text);
    let mass0 = sim.rigging().masses.total_kg();
    let (p0, _) = momentum(sim.model(), &sim.rigging().masses, &sim.state().y);
    for k in 0..40 {
        let s = 1.9 * (k as f64 / 39.0);
        reel(&mut sim, [s, s, s, s]);
        sim.advance_to(0.3 + 0.01 * (k + 1) as f64)
            .unwrap_or_else(|e| panic!("{e}"));
    }
    assert!(sim.state().y.iter().all(|x| x.is_finite()));
    assert!((sim.rigging().masses.total_kg() - mass0).abs() <= 1e-14 * mass0);
    let (p, _) = momentum(sim.model(), &sim.rigging().masses, &sim.state().y);
    assert!(
        (p - p0).norm() <= 1e-10 * p0.norm(),
        "momentum drift {:e}",
        (p - p0).norm() / p0.norm()
    );
}
