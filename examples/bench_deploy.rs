//! Work-precision benchmark on the `deploy` preset (121 knots, 220
//! threads, 4 bullets, 1.5 s simulated): for each integrator and setting,
//! CPU time per simulated second, force evaluations, and the error of the
//! four corner (bullet) positions at t = 0.3 and 0.5 s against the
//! independent reference (scipy DOP853 with the slack/taut switches
//! located, committed in tests/python/reference/deploy_reference.csv);
//! then, from a second run to 1.5 s that stops every 0.01 s (the reference
//! rows' spacing, as an FMU host would), its CPU time and the largest
//! corner error over the predictable window [0, 0.4] s, and the cheapest
//! setting within 1 mm there against issue 12's 10 ms CPU per simulated
//! second.
//!
//! `cargo run --release --example bench_deploy [-- --csv out/work_precision.csv] [--only verlet]`
//! Times are this thread's CPU time (robust to a loaded machine); ratios
//! between rows of one run are the figures to quote.

use tethernet::math::Vec3;
use tethernet::scene::{Method, Overrides};
use tethernet::sim::Simulation;

mod common;
use common::cpu_seconds;

fn corners(sim: &Simulation) -> Vec<Vec3> {
    let m = sim.model();
    let lay = m.layout;
    m.roles
        .bullets
        .iter()
        .map(|&b| {
            let o = lay.body_r(b);
            Vec3::new(sim.state().y[o], sim.state().y[o + 1], sim.state().y[o + 2])
        })
        .collect()
}

struct Row {
    label: String,
    cpu_s: f64,
    evals: u64,
    steps: u64,
    rejected: u64,
    factorizations: u64,
    /// Max corner error at each checkpoint [m].
    err_m: Vec<f64>,
    /// Max corner error over the predictable window, at every reference row [m].
    window_err_m: f64,
    /// CPU seconds per simulated second of the window run (stops every 0.01 s to the end).
    window_cpu_s_s: f64,
}

/// The reference corners at `t_s`, if the CSV has that row.
fn reference_at(reference: &[(f64, Vec<Vec3>)], t_s: f64) -> Option<&[Vec3]> {
    let row = reference.iter().find(|(t_r, _)| (t_r - t_s).abs() < 1e-9);
    row.map(|(_, r)| r.as_slice())
}

/// Largest corner (bullet) position error against `reference` corners [m].
fn corner_error(sim: &Simulation, reference: &[Vec3]) -> f64 {
    let c = corners(sim);
    c.iter()
        .zip(reference)
        .map(|(a, b)| (a - b).norm())
        .fold(0.0, f64::max)
}

/// The predictable window of a net shot from rest (goal 3 of issue 12).
const WINDOW_S: f64 = 0.4;

/// Max corner error over [0, `WINDOW_S`] at every reference row, from a
/// run that stops every 0.01 s (the rows' spacing, as an FMU host with
/// 0.01 s steps) to `until`, and its CPU seconds per simulated second.
fn window_run(
    ov: &Overrides,
    reference: &[(f64, Vec<Vec3>)],
    until: f64,
) -> Result<(f64, f64), String> {
    let mut sim = Simulation::from_source("deploy", None, ov).map_err(|e| e.to_string())?;
    let t0 = cpu_seconds();
    let mut worst: f64 = 0.0;
    let stops = (until / 0.01).round() as usize;
    for k in 1..=stops {
        let t = k as f64 * 0.01;
        sim.advance_to(t).map_err(|e| e.to_string())?;
        if let Some(r) = reference_at(reference, t).filter(|_| t <= WINDOW_S + 1e-9) {
            worst = worst.max(corner_error(&sim, r));
        }
    }
    Ok((worst, (cpu_seconds() - t0) / sim.time()))
}

/// Checkpoints where corners are compared: before the first chaotic
/// amplification (0.3 s) and the 0.5 s.
const CHECKPOINTS_S: [f64; 2] = [0.3, 0.5];

fn run(
    label: &str,
    ov: Overrides,
    reference: &[(f64, Vec<Vec3>)],
    until: f64,
) -> Result<Row, String> {
    let mut sim = Simulation::from_source("deploy", None, &ov).map_err(|e| e.to_string())?;
    let t0 = cpu_seconds();
    let mut err_m = vec![];
    for t in CHECKPOINTS_S {
        let r = reference_at(reference, t).expect("a reference row at each checkpoint");
        sim.advance_to(t).map_err(|e| e.to_string())?;
        err_m.push(corner_error(&sim, r));
    }
    sim.advance_to(until).map_err(|e| e.to_string())?;
    let cpu = cpu_seconds() - t0;
    let w = sim.state().work;
    let (window_err_m, window_cpu_s_s) = window_run(&ov, reference, until)?;
    Ok(Row {
        label: label.to_string(),
        cpu_s: cpu,
        evals: w.rhs_evals,
        steps: w.steps,
        rejected: w.rejected,
        factorizations: w.factorizations,
        err_m,
        window_err_m,
        window_cpu_s_s,
    })
}

/// Bullet positions at every time of the committed reference CSV (comment lines start with '#').
fn reference_corners() -> Vec<(f64, Vec<Vec3>)> {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/python/reference/deploy_reference.csv"
    );
    let text = std::fs::read_to_string(path).expect("tests/python/reference/deploy_reference.csv");
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("t_s"))
        .map(|l| {
            l.split(',')
                .map(|x| x.trim().parse::<f64>())
                .collect::<Result<Vec<_>, _>>()
        })
        .filter_map(Result::ok)
        .filter(|row| row.len() == 13)
        .map(|row| {
            let c = (0..4).map(|k| Vec3::new(row[1 + 3 * k], row[2 + 3 * k], row[3 + 3 * k]));
            (row[0], c.collect())
        })
        .collect()
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let csv = common::text_arg(&args, "--csv").map(str::to_owned);
    let until = 1.5;

    let reference = reference_corners();
    println!(
        "reference: scipy DOP853 rtol 1e-10 with located slack/taut switches (tests/python/reference/deploy_reference.csv)\n"
    );

    let mut cases: Vec<(String, Overrides)> = vec![];
    for s in [1.0, 0.9, 0.5, 0.25, 0.1] {
        cases.push((
            format!("verlet safety {s}"),
            Overrides {
                method: Some(Method::Verlet),
                safety: Some(s),
                ..Default::default()
            },
        ));
    }
    for h in [5e-5, 2.5e-5, 1e-5, 5e-6] {
        cases.push((
            format!("rk4 step {h:e} s"),
            Overrides {
                method: Some(Method::Rk4),
                step_s: Some(h),
                ..Default::default()
            },
        ));
    }
    for rtol in [1e-4, 1e-6, 1e-8, 1e-10] {
        cases.push((
            format!("dopri5 rtol {rtol:e}"),
            Overrides {
                method: Some(Method::Dopri5),
                rtol: Some(rtol),
                atol_m: Some(rtol * 1e-2),
                ..Default::default()
            },
        ));
    }
    for h in [1e-3, 1e-4, 1e-5] {
        cases.push((
            format!("implicit step {h:e} s"),
            Overrides {
                method: Some(Method::Implicit),
                step_s: Some(h),
                ..Default::default()
            },
        ));
    }

    println!(
        "{:<30} {:>12} {:>12} {:>10} {:>10} {:>9} {:>8} {:>13} {:>13} {:>13} {:>15}",
        "case",
        "CPU s/sim s",
        "x real time",
        "evals",
        "steps",
        "rejected",
        "factor.",
        "err@0.3s m",
        "err@0.5s m",
        "CPU @0.01 s",
        "max err 0-0.4s"
    );
    // `--only <text>`: the cases whose label contains it
    if let Some(only) = common::text_arg(&args, "--only") {
        cases.retain(|(label, _)| label.contains(only));
    }
    let mut rows = vec![];
    for (label, ov) in cases {
        match run(&label, ov, &reference, until) {
            Ok(row) => {
                println!(
                    "{:<30} {:>12.4} {:>12.1} {:>10} {:>10} {:>9} {:>8} {:>13.3e} {:>13.3e} {:>13.4} {:>15.3e}",
                    row.label,
                    row.cpu_s / until,
                    until / row.cpu_s,
                    row.evals,
                    row.steps,
                    row.rejected,
                    row.factorizations,
                    row.err_m[0],
                    row.err_m[1],
                    row.window_cpu_s_s,
                    row.window_err_m
                );
                rows.push(row);
            }
            Err(e) => println!("{label:<30} failed: {e}"),
        }
    }
    goal_line(&rows);
    if let Some(path) = csv {
        let mut s = String::from(
            "case,cpu_s_per_sim_s,evals,steps,rejected,factorizations,corner_err_0p3_m,corner_err_m,window_max_err_m,window_cpu_s_per_sim_s\n",
        );
        for r in &rows {
            s += &format!(
                "{},{},{},{},{},{},{},{},{},{}\n",
                r.label,
                r.cpu_s / until,
                r.evals,
                r.steps,
                r.rejected,
                r.factorizations,
                r.err_m[0],
                r.err_m[1],
                r.window_err_m,
                r.window_cpu_s_s
            );
        }
        if let Some(dir) = std::path::Path::new(&path).parent() {
            let _ = std::fs::create_dir_all(dir);
        }
        std::fs::write(&path, s).expect("write csv");
        println!("\nwrote {path}");
    }
}

/// Goal 3 of issue 12: the cheapest setting within 1 mm on the window, against 10 ms CPU per simulated s.
fn goal_line(rows: &[Row]) {
    let within = rows.iter().filter(|r| r.window_err_m < 1e-3);
    match within.min_by(|a, b| a.window_cpu_s_s.total_cmp(&b.window_cpu_s_s)) {
        Some(r) => println!(
            "\ngoal: under 0.01 CPU s per simulated s with the corners within 1 mm on [0, {WINDOW_S}] s: \
             the cheapest setting within 1 mm is {} at {:.4} CPU s/s ({:.0}x real time, max error {:.2e} m): {}",
            r.label,
            r.window_cpu_s_s,
            1.0 / r.window_cpu_s_s,
            r.window_err_m,
            if r.window_cpu_s_s <= 0.01 {
                "met"
            } else {
                "not met"
            }
        ),
        None => println!("\ngoal: no setting keeps the corners within 1 mm on [0, {WINDOW_S}] s"),
    }
}
