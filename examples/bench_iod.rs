//! IOD capture benchmark (paper section 3.1, Table 1): the net shot at the
//! tumbling 0.5 m cube 2.5 m away with contact and friction on, the closing
//! ring reeled in after the impact (30% of each span over 4 s, commands fed
//! every 5 ms: coarser reel steps are strain jumps of the stiff ring that
//! collapse the verlet step), then 400 s of towing at 15 N, verlet.
//! Scene: `examples/scenes/iod_capture_bench.toml` (a fixed copy, so the
//! figures stay comparable while the `iod` preset evolves).
//!
//! Prints wall and thread CPU time, x real time, force evaluations and the
//! CPU split by stage (opt-in stage profile of the workspace: kinematics,
//! threads, other force stages, contact broad phase, contact narrow phase
//! with friction, assembly of the derivatives, stability bound, and the
//! integrator's own kicks and drifts as the remainder), then the
//! broad-phase cost per step for a 3,025-knot net far from the target,
//! tree against brute force.
//!
//! `cargo run --release --example bench_iod [-- --tow 400 --capture 10 --reel 0.3 --reel-time 4 --comm 0.1 --every 20 --no-profile]`

use std::time::Instant;
use tethernet::contact::broad::SphereTree;
use tethernet::forces::external::Inputs;
use tethernet::math::Vec3;
use tethernet::scene;
use tethernet::sim::Simulation;

fn cpu_seconds() -> f64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: clock_gettime writes into the timespec we own.
    unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9
}

const SCENE: &str = include_str!("scenes/iod_capture_bench.toml");
/// Communication step of the host [s].
const COMM_S: f64 = 0.1;
/// Free flight and wrapping before the thrust [s].
const CAPTURE_S: f64 = 10.0;
/// Winches reel from the impact + this delay [s] ...
const REEL_DELAY_S: f64 = 0.5;
/// ... over this time [s] ...
const REEL_TIME_S: f64 = 4.0;
/// ... to this fraction of each span's reelable length.
const REEL_FRACTION: f64 = 0.3;
/// Communication step while the winches reel [s].
const REEL_COMM_S: f64 = 0.005;
/// Towing thrust [N] (Table 1).
const THRUST_N: f64 = 15.0;

fn arg(args: &[String], name: &str) -> Option<f64> {
    args.iter()
        .position(|a| a == name)
        .and_then(|i| args.get(i + 1))
        .and_then(|s| s.parse().ok())
}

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
    let capture_s = arg(&args, "--capture").unwrap_or(CAPTURE_S);
    let reel_fraction = arg(&args, "--reel").unwrap_or(REEL_FRACTION);
    let every = arg(&args, "--every").unwrap_or(0.0);
    let comm_s = arg(&args, "--comm").unwrap_or(COMM_S);
    let reel_time_s = arg(&args, "--reel-time").unwrap_or(REEL_TIME_S);
    let profile = !args.iter().any(|a| a == "--no-profile");
    let sc = scene::parse(SCENE, "iod_capture_bench").expect("bench scene");
    let mut sim = Simulation::new(&sc).expect("bench scene compiles");
    sim.set_stage_profile(profile);
    let m = sim.model();
    println!(
        "scene {}: {} free nodes, {} points, {} segments, {} bodies, contact with {} shape bodies",
        m.name,
        m.n_nodes(),
        m.n_points(),
        m.segments.len(),
        m.bodies.len(),
        m.contact.as_ref().map_or(0, |c| c.shapes.len())
    );
    let winches = m.winches();
    let max_reel: Vec<f64> = (0..winches)
        .map(|k| m.closing.as_ref().unwrap().max_reel_m(k))
        .collect();

    let t_end = capture_s + tow_s;
    let every = if every > 0.0 { every } else { t_end / 10.0 };
    let mut next_print = every;
    let mut impact_s: Option<f64> = None;
    let (wall0, cpu0) = (Instant::now(), cpu_seconds());
    let mut inputs = Inputs::default();
    let mut k = 0u64;
    while sim.time() < t_end - 1e-9 {
        let t = sim.time();
        if impact_s.is_none() && sim.state().contact_impact {
            impact_s = Some(t);
        }
        // the winches move in small steps: a reel command is a strain jump
        // of the stiff ring, so it is fed at REEL_COMM_S while reeling
        let mut dt = comm_s;
        if let Some(ti) = impact_s {
            let x = (t - ti - REEL_DELAY_S) / reel_time_s;
            if (0.0..1.0).contains(&x) {
                dt = dt.min(REEL_COMM_S);
            }
            let f = x.clamp(0.0, 1.0) * reel_fraction;
            for (w, max) in max_reel.iter().enumerate() {
                inputs.winch_reeled_m[w] = f * max;
            }
        } else {
            // land on the reel start
            dt = dt.min(REEL_COMM_S.max(0.01));
        }
        inputs.thrust_n = if t >= capture_s - 1e-9 { THRUST_N } else { 0.0 };
        sim.set_inputs(inputs).expect("inputs");
        for w in sim.take_warnings() {
            eprintln!("warning: {w}");
        }
        k += 1;
        let t_next = (t + dt).min(t_end);
        if let Err(e) = sim.advance_to(t_next) {
            eprintln!("failed: {e}");
            std::process::exit(1);
        }
        if sim.time() >= next_print - 1e-9 {
            next_print += every;
            let o = sim.outputs();
            println!(
                "  t = {:6.1} s  contacts {:3}  chaser-target {:6.2} m  evals {}",
                sim.time(),
                o.contact_count,
                distance_chaser_target(&sim),
                sim.state().work.rhs_evals
            );
        }
    }
    let _ = k;
    let wall = wall0.elapsed().as_secs_f64();
    let cpu = cpu_seconds() - cpu0;
    let w = sim.state().work;
    println!(
        "\ncapture {capture_s} s + towing {tow_s} s at {THRUST_N} N (verlet, comm step {comm_s} s, {REEL_COMM_S} s while reeling); impact at {}",
        impact_s.map_or("never".into(), |t| format!("{t:.2} s"))
    );
    println!(
        "wall {wall:.2} s, thread CPU {cpu:.2} s, x real time {:.1} (CPU), force evaluations {} ({:.2} us CPU each), substeps {}",
        t_end / cpu,
        w.rhs_evals,
        1e6 * cpu / w.rhs_evals as f64,
        w.steps
    );
    if let Some(p) = sim.stage_profile() {
        let total = p.total_s();
        let advance = p.advance_s;
        println!(
            "\nsplit by stage (monotonic clock inside advance_to, {advance:.2} s; shares of it):"
        );
        let rows = [
            ("kinematics", p.kinematics_s),
            ("threads (tension)", p.tension_s),
            ("other force stages", p.other_stages_s),
            ("contact broad phase", p.broad_s),
            ("contact narrow phase + friction", p.narrow_s),
            ("derivatives (attachments, Newton, Euler)", p.derivatives_s),
            ("stability bound (per macro step)", p.stable_step_s),
            ("friction + rate kicks", p.kicks_s),
            ("integration (verlet kicks, drifts)", advance - total),
        ];
        for (name, s) in rows {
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
