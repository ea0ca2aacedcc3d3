//! Work-precision benchmark on the `deploy` preset (121 knots, 220
//! threads, 4 bullets, 1.5 s simulated): for each integrator and setting,
//! CPU time per simulated second, force evaluations, and the error of the
//! four corner (bullet) positions at t = 0.5 s against the independent
//! reference (scipy DOP853 with the slack/taut switches located, committed
//! in tests/python/reference/deploy_reference.csv).
//!
//! `cargo run --release --example bench_deploy [-- --csv out/work_precision.csv]`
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
}

/// Checkpoints where corners are compared: before the first chaotic
/// amplification (0.3 s) and the 0.5 s.
const CHECKPOINTS_S: [f64; 2] = [0.3, 0.5];

fn run(label: &str, ov: Overrides, reference: &[Vec<Vec3>], until: f64) -> Result<Row, String> {
    let mut sim = Simulation::from_source("deploy", None, &ov).map_err(|e| e.to_string())?;
    let t0 = cpu_seconds();
    let mut err_m = vec![];
    for (t, r) in CHECKPOINTS_S.iter().zip(reference) {
        sim.advance_to(*t).map_err(|e| e.to_string())?;
        let c = corners(&sim);
        err_m.push(
            c.iter()
                .zip(r)
                .map(|(a, b)| (a - b).norm())
                .fold(0.0, f64::max),
        );
    }
    sim.advance_to(until).map_err(|e| e.to_string())?;
    let cpu = cpu_seconds() - t0;
    let w = sim.state().work;
    Ok(Row {
        label: label.to_string(),
        cpu_s: cpu,
        evals: w.rhs_evals,
        steps: w.steps,
        rejected: w.rejected,
        factorizations: w.factorizations,
        err_m,
    })
}

/// Bullet positions at `t_s` from the committed reference CSV (comment lines start with '#').
fn reference_corners(t_s: f64) -> Option<Vec<Vec3>> {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/python/reference/deploy_reference.csv"
    );
    let text = std::fs::read_to_string(path).ok()?;
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("t_s"))
        .map(|l| {
            l.split(',')
                .map(|x| x.trim().parse::<f64>())
                .collect::<Result<Vec<_>, _>>()
        })
        .filter_map(Result::ok)
        .find(|row| row.len() == 13 && (row[0] - t_s).abs() < 1e-9)
        .map(|row| {
            (0..4)
                .map(|k| Vec3::new(row[1 + 3 * k], row[2 + 3 * k], row[3 + 3 * k]))
                .collect()
        })
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let csv = args
        .iter()
        .position(|a| a == "--csv")
        .and_then(|i| args.get(i + 1).cloned());
    let until = 1.5;

    let reference: Vec<Vec<Vec3>> = CHECKPOINTS_S
        .iter()
        .map(|&t| reference_corners(t).expect("tests/python/reference/deploy_reference.csv row"))
        .collect();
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
        "{:<30} {:>12} {:>12} {:>10} {:>10} {:>9} {:>8} {:>13} {:>13}",
        "case",
        "CPU s/sim s",
        "x real time",
        "evals",
        "steps",
        "rejected",
        "factor.",
        "err@0.3s m",
        "err@0.5s m"
    );
    let mut rows = vec![];
    for (label, ov) in cases {
        match run(&label, ov, &reference, until) {
            Ok(row) => {
                println!(
                    "{:<30} {:>12.4} {:>12.1} {:>10} {:>10} {:>9} {:>8} {:>13.3e} {:>13.3e}",
                    row.label,
                    row.cpu_s / until,
                    until / row.cpu_s,
                    row.evals,
                    row.steps,
                    row.rejected,
                    row.factorizations,
                    row.err_m[0],
                    row.err_m[1]
                );
                rows.push(row);
            }
            Err(e) => println!("{label:<30} failed: {e}"),
        }
    }
    if let Some(path) = csv {
        let mut s = String::from(
            "case,cpu_s_per_sim_s,evals,steps,rejected,factorizations,corner_err_0p3_m,corner_err_m\n",
        );
        for r in &rows {
            s += &format!(
                "{},{},{},{},{},{},{},{}\n",
                r.label,
                r.cpu_s / until,
                r.evals,
                r.steps,
                r.rejected,
                r.factorizations,
                r.err_m[0],
                r.err_m[1]
            );
        }
        if let Some(dir) = std::path::Path::new(&path).parent() {
            let _ = std::fs::create_dir_all(dir);
        }
        std::fs::write(&path, s).expect("write csv");
        println!("\nwrote {path}");
    }
}
