//! The full-scale `envisat` preset (3,136 knots, thread contact on): thread
//! CPU time per simulated second while the net flies open (free flight,
//! 0-10 s) and while it meets the target (the first 5 s after the first
//! contact), with the share of each stage. Then the contact stage near the
//! target: a deployed net 1.5 m in front of the target's closest face moving
//! onto it at 1 m/s for 3 s, at 1,024, 3,136 and 10,000 knots, with the lazy
//! broad phase and (3,136 knots) by brute force: contact-stage time per
//! evaluation and candidates per evaluation.
//!
//! Then the campaign's use of both cores: two free flights at once on two
//! threads against one alone, in wall time (threads inside one run did
//! not pay: docs/design.md).
//!
//! `cargo run --release --example bench_envisat [-- --quick] [--method rk4]` (--quick:
//! the growth rows only; --method: the scheme of the free flight and the
//! capture, the other rows keep the scene's). Times are this thread's CPU time unless wall.

use tethernet::scene::{self, Overrides};
use tethernet::sim::Simulation;

mod common;
use common::cpu_seconds;

/// CPU seconds per simulated second over `span_s` from the current time, and the stage shares.
fn timed(sim: &mut Simulation, span_s: f64, label: &str) -> f64 {
    sim.set_stage_profile(true);
    let (t0, c0, e0) = (sim.time(), cpu_seconds(), sim.state().work.rhs_evals);
    sim.advance_to(t0 + span_s).unwrap();
    let cpu = cpu_seconds() - c0;
    let evals = sim.state().work.rhs_evals - e0;
    println!(
        "{label}: {span_s} s from t = {t0:.2} s in {cpu:.2} s CPU: {:.3} s CPU per simulated s ({:.2}x real time), {evals} evaluations ({:.1} us each)",
        cpu / span_s,
        span_s / cpu,
        1e6 * cpu / evals as f64
    );
    let p = *sim.stage_profile().expect("profiled");
    for (name, s) in common::stage_rows(&p) {
        println!(
            "    {name:<42} {:5.1} %",
            100.0 * s / p.advance_s.max(1e-300)
        );
    }
    sim.set_stage_profile(false);
    cpu / span_s
}

/// Wall seconds of `span_s` of free flight of `runs` nets at once, one thread each.
fn flights_at_once(runs: usize, span_s: f64) -> f64 {
    let wall = std::time::Instant::now();
    let flights: Vec<_> = (0..runs)
        .map(|_| {
            std::thread::spawn(move || {
                let mut sim =
                    Simulation::from_source("envisat", None, &Overrides::default()).unwrap();
                sim.advance_to(span_s).unwrap();
            })
        })
        .collect();
    flights.into_iter().for_each(|f| f.join().unwrap());
    wall.elapsed().as_secs_f64()
}

/// A campaign's use of both cores: two runs at once against one alone.
fn campaign_row() {
    let span_s = 4.0;
    let one = flights_at_once(1, span_s);
    let two = flights_at_once(2, span_s);
    println!(
        "both cores, a campaign of runs: {span_s} s of free flight alone in {one:.2} s wall, two at once in {two:.2} s: {:.2}x the throughput",
        2.0 * one / two
    );
}

/// The preset with a deployed `cells` x `cells` net 1.5 m before the
/// target's closest face, moving onto it at 1 m/s; bullets on the corners, not shot.
fn near_target(cells: usize) -> Simulation {
    let n = cells + 1;
    let corners = [0, n - 1, n * (n - 1), n * n - 1];
    let mut sets = format!(
        "net.size_m = {cells}.0; net.mass_kg = {}; net.initial.fold_scale = 1.0; \
         net.initial.center_m = [0.0, 69.9, 0.0]; net.initial.velocity_m_s = [0.0, 1.0, 0.0]",
        net_kg(cells)
    );
    for (k, c) in corners.iter().enumerate() {
        sets += &format!("; bullet[{k}].node = {c}; bullet[{k}].speed_m_s = 0.0");
    }
    let ov = Overrides {
        sets: scene::parse_assignments(&sets).unwrap(),
        ..Default::default()
    };
    Simulation::from_source("envisat", None, &ov).unwrap()
}

/// The preset's net mass for `cells` (odd) a side: its 2 mm perimeter and
/// medians (8 cells m), 0.5 mm others, and 0.1417 kg of knots per 3,136.
fn net_kg(cells: usize) -> f64 {
    let c = cells as f64;
    let per_m = |d: f64| 1390.0 * std::f64::consts::PI / 4.0 * d * d;
    let strong = 8.0 * c;
    let others = 2.0 * c * (c + 1.0) - strong;
    strong * per_m(0.002) + others * per_m(0.0005) + 0.1417 * (c + 1.0) * (c + 1.0) / 3136.0
}

/// Contact-stage CPU per evaluation and candidates per evaluation over 3 s.
fn contact_row(cells: usize, brute: bool) {
    let mut sim = near_target(cells);
    sim.set_contact_brute_force(brute);
    sim.set_stage_profile(true);
    let c0 = cpu_seconds();
    let mut contacts = 0;
    for k in 1..=30 {
        sim.advance_to(0.1 * k as f64).unwrap();
        contacts = contacts.max(sim.outputs().contact_count);
    }
    let cpu = cpu_seconds() - c0;
    let p = sim.stage_profile().unwrap();
    let calls = p.rhs_calls.max(1) as f64;
    println!(
        "  {:>6} knots {:<11} {:8.2} us contact stage per evaluation ({:5.1} % of {:.2} s CPU), {:8.1} point candidates per evaluation, up to {contacts} contacts",
        (cells + 1) * (cells + 1),
        if brute { "brute force" } else { "lazy tree" },
        1e6 * (p.broad_s + p.narrow_s) / calls,
        100.0 * (p.broad_s + p.narrow_s) / p.advance_s.max(1e-300),
        cpu,
        p.narrow_points as f64 / calls,
    );
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let quick = args.iter().any(|a| a == "--quick");
    let ov = common::method_overrides(&args);
    if !quick {
        let mut sim = Simulation::from_source("envisat", None, &ov).unwrap();
        let flight = timed(&mut sim, 10.0, "deployment (free flight)");
        while !sim.outputs().contact_impact {
            let t = sim.time();
            sim.advance_to(t + 0.5).unwrap();
            assert!(t < 80.0, "no contact in 80 s");
        }
        let capture = timed(&mut sim, 5.0, "capture (contact on)");
        let verdict = |cpu_s_s: f64| if cpu_s_s <= 1.0 { "met" } else { "not met" };
        println!(
            "goal: at least real time on one core: free flight {:.2}x ({}), capture {:.2}x ({})",
            1.0 / flight,
            verdict(flight),
            1.0 / capture,
            verdict(capture)
        );
        campaign_row();
    }
    println!("contact stage near the target, 3 s of a deployed net moving onto it at 1 m/s:");
    for cells in [31, 55, 99] {
        contact_row(cells, false);
    }
    contact_row(55, true);
}
