//! IOD capture benchmark (paper section 3.1, Table 1): the `iod` preset, the
//! net shot at the tumbling 0.5 m cube 2.5 m away with contact and friction
//! on, driven by the host law of tests/iod_capture.rs and
//! examples/iod_capture.py (communication step 0.05 s; 0.8 s after the
//! impact the winches reel at 0.4 m/s while the ring pulls less than 2 N,
//! to 1.6 m of each span; then 400 s of towing at 15 N), verlet.
//!
//! Prints wall and thread CPU time, x real time, force evaluations and the
//! CPU split by stage (opt-in stage profile of the workspace: kinematics,
//! threads, other force stages, contact broad phase, contact narrow phase
//! with friction, assembly of the derivatives, stability bound, and the
//! integrator's own kicks and drifts as the remainder), then the
//! broad-phase cost per step for a 3,025-knot net far from the target,
//! tree against brute force.
//!
//! `cargo run --release --example bench_iod [-- --tow 400 --every 20 --no-profile --method rk4 --step 1e-5]`;
//! `--tow-method implicit --tow-step 3e-3` switches the integrator when the
//! tow begins (the speed goal's setting: verlet through the capture).

use std::time::Instant;
use tethernet::contact::broad::SphereTree;
use tethernet::math::Vec3;
use tethernet::sim::Simulation;

mod common;
use common::{IOD_COMM_S, IodHostLaw, arg, cpu_seconds};

fn distance_chaser_target(sim: &Simulation) -> f64 {
    let m = sim.model();
    let y = &sim.state().y;
    let (c, t) = (m.roles.chaser.unwrap(), m.roles.target.unwrap());
    let (oc, ot) = (m.layout.body_r(c), m.layout.body_r(t));
    (Vec3::new(y[oc], y[oc + 1], y[oc + 2]) - Vec3::new(y[ot], y[ot + 1], y[ot + 2])).norm()
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let tow_s = arg(&args, "--tow").unwrap_or(400.0);
    let every = arg(&args, "--every").unwrap_or(tow_s / 10.0);
    let profile = !args.iter().any(|a| a == "--no-profile");
    let ov = common::method_overrides(&args);
    let tow_integrator = common::tow_integrator(&args);
    let mut sim = Simulation::from_source("iod", None, &ov).expect("iod preset");
    sim.set_stage_profile(profile);
    let capture_method = sim.model().integrator.method.name();
    let m = sim.model();
    println!(
        "scene {}: {} free nodes, {} points, {} segments, {} bodies, contact with {} shape bodies",
        m.name,
        m.n_nodes(),
        m.n_points(),
        m.rigging.segments.len(),
        m.bodies.len(),
        m.contact.as_ref().map_or(0, |c| c.shapes.len())
    );
    let mut law = IodHostLaw::new(&sim, tow_s);
    let mut next_print = every;
    let (wall0, cpu0) = (Instant::now(), cpu_seconds());
    let mut k = 0u64;
    loop {
        let t = k as f64 * IOD_COMM_S;
        let towing = law.tow_from_s.is_some();
        let Some(inputs) = law.inputs_at(&mut sim, t) else {
            break;
        };
        if !towing && law.tow_from_s.is_some() {
            next_print = t + every;
            if let Some((method, step_s)) = tow_integrator {
                sim.set_integrator(method, step_s).expect("tow integrator");
            }
        }
        assert!(law.impact_s.is_some() || t < 10.0, "no impact in 10 s");
        sim.set_inputs(inputs).expect("inputs");
        for w in sim.take_warnings() {
            eprintln!("warning: {w}");
        }
        k += 1;
        if let Err(e) = sim.advance_to(k as f64 * IOD_COMM_S) {
            eprintln!("failed: {e}");
            std::process::exit(1);
        }
        if law.tow_from_s.is_some() && sim.time() >= next_print - 1e-9 {
            next_print += every;
            let o = sim.outputs();
            println!(
                "  t = {:6.1} s  contacts {:3}  chaser-target {:6.2} m  |h| across the tow line {:.4} N m s  evals {}",
                sim.time(),
                o.contact_count,
                distance_chaser_target(&sim),
                o.target_h_tow_cross_n_m_s,
                sim.state().work.rhs_evals
            );
        }
    }
    let t_end = sim.time();
    let wall = wall0.elapsed().as_secs_f64();
    let cpu = cpu_seconds() - cpu0;
    let w = sim.state().work;
    // bit-identity check across code changes: FNV-1a over the state's bits
    let hash = sim.state().y.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, x| {
        (h ^ x.to_bits()).wrapping_mul(0x0100_0000_01b3)
    });
    println!("final state hash {hash:016x}");
    println!(
        "\ncapture {:.2} s + towing {tow_s} s at {} N ({}, comm step {IOD_COMM_S} s); impact at {}",
        law.tow_from_s.unwrap_or(t_end),
        IodHostLaw::THRUST_N,
        match tow_integrator {
            Some((m, h)) => format!(
                "{capture_method}, the tow {}{}",
                m.name(),
                h.map_or(String::new(), |h| format!(" at {h} s steps"))
            ),
            None => capture_method.to_string(),
        },
        law.impact_s.map_or("never".into(), |t| format!("{t:.2} s"))
    );
    println!(
        "wall {wall:.2} s, thread CPU {cpu:.2} s, x real time {:.1} (CPU), force evaluations {} ({:.2} us CPU each), substeps {}{}",
        t_end / cpu,
        w.rhs_evals,
        1e6 * cpu / w.rhs_evals as f64,
        w.steps,
        if w.factorizations > 0 {
            format!(", factorizations {}", w.factorizations)
        } else {
            String::new()
        }
    );
    if tow_s == 400.0 {
        println!(
            "goal: capture + 400 s tow under 20 s wall on one core: {wall:.1} s, {:.1}x the goal: {}{}",
            wall / 20.0,
            if wall < 20.0 { "met" } else { "not met" },
            if profile {
                " (stage profile on: --no-profile for the figure)"
            } else {
                ""
            }
        );
    }
    if let Some(p) = sim.stage_profile() {
        let advance = p.advance_s;
        println!(
            "\nsplit by stage (monotonic clock inside advance_to, {advance:.2} s; shares of it):"
        );
        for (name, s) in common::stage_rows(p) {
            println!(
                "  {name:<42} {s:8.3} s  {:5.1} %",
                100.0 * s / advance.max(1e-300)
            );
        }
        println!(
            "  broad-phase tree queries {} (root misses {}), tree refits {}, narrow-phase points {} ({:.1} per evaluation)",
            p.broad_queries,
            p.broad_root_misses,
            p.broad_refits,
            p.narrow_points,
            p.narrow_points as f64 / p.rhs_calls.max(1) as f64
        );
    }
    far_net_broad_phase();
}

/// Broad phase on a 3,025-knot net (55 x 55, mesh 0.04 m) far from a 0.5 m
/// cube's bounding sphere: per step, the lazy tree's fat-root test (O(1))
/// against brute force over every knot (O(N)), and the eager refit + query.
fn far_net_broad_phase() {
    const SIDE: usize = 55;
    const STEPS: usize = 4000;
    const DT_S: f64 = 1e-4;
    let v = Vec3::new(0.5, 0.2, 2.0);
    let r0: Vec<Vec3> = (0..SIDE * SIDE)
        .map(|k| Vec3::new((k % SIDE) as f64 * 0.04, (k / SIDE) as f64 * 0.04, 0.0))
        .collect();
    let pts: Vec<u32> = (0..r0.len() as u32).collect();
    let centre = Vec3::new(1.0, 1.0, 20.0);
    let (radius, leaf) = (0.433 + 0.01, 0.01);
    let mut r = r0.clone();
    let mut out = vec![];
    let mut tree = SphereTree::build(&pts, &r);
    let mut sink = 0usize;
    let time = |f: &mut dyn FnMut(usize)| {
        let t0 = cpu_seconds();
        for s in 0..STEPS {
            f(s);
        }
        (cpu_seconds() - t0) / STEPS as f64
    };
    let move_to = |r: &mut [Vec3], s: usize| {
        for (p, q) in r.iter_mut().zip(&r0) {
            *p = q + v * (s as f64 * DT_S);
        }
    };
    let brute = time(&mut |s| {
        move_to(&mut r, s);
        out.clear();
        out.extend(
            pts.iter()
                .copied()
                .filter(|&p| (r[p as usize] - centre).norm() <= radius + leaf),
        );
        sink += out.len();
    });
    let moving = time(&mut |s| move_to(&mut r, s));
    let lazy = time(&mut |s| {
        move_to(&mut r, s);
        tree.inflate(v.norm() * DT_S);
        out.clear();
        tree.query_sphere_lazy(&r, leaf, &centre, radius, &mut out);
        sink += out.len();
    });
    let lazy_refits = tree.refit_count();
    let eager = time(&mut |s| {
        move_to(&mut r, s);
        tree.refit(&r, leaf);
        out.clear();
        tree.query_sphere(&centre, radius, &mut out);
        sink += out.len();
    });
    println!(
        "\nbroad phase, 3,025-knot net 20 m from the target, per step (moving the knots, {:.2} us, subtracted):",
        moving * 1e6
    );
    println!(
        "  brute force O(N)          {:8.3} us",
        (brute - moving).max(0.0) * 1e6
    );
    println!(
        "  eager refit + query O(N)  {:8.3} us",
        (eager - moving).max(0.0) * 1e6
    );
    println!(
        "  lazy fat root O(1)        {:8.3} us  ({} refits in {} steps)",
        (lazy - moving).max(0.0) * 1e6,
        lazy_refits,
        STEPS
    );
    assert_eq!(sink, 0, "the far net has no candidate");
}
