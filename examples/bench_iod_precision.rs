//! Work-precision of a contact scene by ensembles (the IOD capture is
//! chaotic past the deployment's first 0.45 s, so one trajectory's error
//! ranks noise): per integrator setting, `--runs` captures of the `iod`
//! preset under the host law of `bench_iod` (impact, closing, then a tow of
//! `--tow` seconds at 15 N), each with the net's knots shot from 1e-9 k m
//! further along x (k = 1..runs). Per run: the target's angular momentum across the tow line
//! at the end (|h|), the peak net tension, the impact time, and the thread
//! CPU time. Per setting: the means and standard deviations and, against
//! the reference ensemble (verlet at a quarter of its stability bound),
//! Welch's t of each mean: a method is accurate here when |t| stays within
//! about 2, i.e. its distribution cannot be told from the reference's.
//!
//! Runs go to two worker threads (the machine's two cores); each run's CPU
//! time is its own thread's.
//!
//! `cargo run --release --example bench_iod_precision [-- --runs 6 --tow 10 --dopri5 --csv out/iod_precision.csv --only implicit]`
//! (`--only`: the reference and the settings whose name contains the text)
//! (the defaults: 3.5 minutes on both cores; `--dopri5` adds dopri5 at
//! rtol 1e-6, 3.5 s CPU per simulated second through the impact and far
//! more in the tow: 8 runs of a 20 s tow did not end in 20 minutes).

use tethernet::scene::{Method, Overrides};
use tethernet::sim::Simulation;

mod common;
use common::{IOD_COMM_S, IodHostLaw, arg, cpu_seconds, stats, welch};

/// One run's figures.
#[derive(Clone, Copy, Default)]
struct Run {
    h_end_n_m_s: f64,
    peak_tension_n: f64,
    impact_s: f64,
    cpu_s: f64,
    sim_s: f64,
    failed: bool,
}

/// A setting: its name, the integrator overrides and the integrator the
/// host switches to when the tow begins (if any).
type Case = (String, Overrides, Option<(Method, Option<f64>)>);

/// The settings compared; the first is the reference.
fn settings() -> Vec<Case> {
    let verlet = |s: f64| Overrides {
        method: Some(Method::Verlet),
        safety: Some(s),
        ..Default::default()
    };
    let mut out = vec![(
        "verlet safety 0.25 (reference)".to_string(),
        verlet(0.25),
        None,
    )];
    for s in [0.9, 0.5] {
        out.push((format!("verlet safety {s}"), verlet(s), None));
    }
    out.push((
        "rk4 step 2.5e-5 s".into(),
        Overrides {
            method: Some(Method::Rk4),
            step_s: Some(2.5e-5),
            ..Default::default()
        },
        None,
    ));
    if std::env::args().any(|a| a == "--dopri5") {
        out.push((
            "dopri5 rtol 1e-6".into(),
            Overrides {
                method: Some(Method::Dopri5),
                rtol: Some(1e-6),
                atol_m: Some(1e-8),
                ..Default::default()
            },
            None,
        ));
    }
    for step_s in [1e-4, 1e-3, 3e-3] {
        out.push((
            format!("implicit step {step_s:e} s"),
            Overrides {
                method: Some(Method::Implicit),
                step_s: Some(step_s),
                ..Default::default()
            },
            None,
        ));
    }
    for step_s in [3e-3, 4e-3] {
        out.push((
            format!("verlet 0.9 + tow implicit {step_s:e} s"),
            verlet(0.9),
            Some((Method::Implicit, Some(step_s))),
        ));
    }
    out
}

/// Capture and tow with every free knot's initial position moved by
/// `offset_m` along x: the deployment, chaotic past 0.45 s, and all after it differ.
fn run(case: &Case, offset_m: f64, tow_s: f64) -> Run {
    let (_, ov, tow_integrator) = case;
    let mut sim = Simulation::from_source("iod", None, ov).expect("iod preset");
    let mut state = sim.state().clone();
    let m = sim.model();
    for i in 0..m.n_nodes() {
        state.y[m.layout.node_r(i)] += offset_m;
    }
    sim.set_state(state).expect("perturbed state");
    let mut law = IodHostLaw::new(&sim, tow_s);
    let (c0, mut peak, mut k) = (cpu_seconds(), 0.0f64, 0u64);
    let mut failed = false;
    while let Some(inputs) = law.inputs_at(&mut sim, k as f64 * IOD_COMM_S) {
        if let (Some((method, step_s)), Some(_)) = (tow_integrator, law.tow_from_s)
            && sim.model().integrator.method != *method
        {
            sim.set_integrator(*method, *step_s)
                .expect("tow integrator");
        }
        sim.set_inputs(inputs).expect("inputs");
        k += 1;
        if sim.advance_to(k as f64 * IOD_COMM_S).is_err() || k as f64 * IOD_COMM_S > 30.0 + tow_s {
            failed = true;
            break;
        }
        peak = peak.max(sim.outputs().net_tension_max_n);
    }
    let o = sim.outputs();
    Run {
        h_end_n_m_s: o.target_h_tow_cross_n_m_s,
        peak_tension_n: peak,
        impact_s: law.impact_s.unwrap_or(f64::NAN),
        cpu_s: cpu_seconds() - c0,
        sim_s: sim.time(),
        failed: failed || law.tow_from_s.is_none(),
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let runs = arg(&args, "--runs").unwrap_or(6.0) as usize;
    let tow_s = arg(&args, "--tow").unwrap_or(10.0);
    let csv = common::text_arg(&args, "--csv").map(str::to_owned);
    // --only: the reference and the settings whose name contains the text
    let only = common::text_arg(&args, "--only").unwrap_or("");
    let cases: Vec<Case> = settings()
        .into_iter()
        .enumerate()
        .filter(|(i, c)| *i == 0 || c.0.contains(only))
        .map(|(_, c)| c)
        .collect();
    let results = common::on_two_workers(cases.len(), runs, |c, k| {
        let r = run(&cases[c], 1e-9 * (k + 1) as f64, tow_s);
        eprintln!(
            "{} run {k}: |h| {:.4} N m s, peak {:.2} N, {:.1} s CPU{}",
            cases[c].0,
            r.h_end_n_m_s,
            r.peak_tension_n,
            r.cpu_s,
            if r.failed { ", failed" } else { "" }
        );
        r
    });
    report(&cases, &results, runs, tow_s);
    if let Some(path) = csv {
        write_csv(&path, &cases, &results);
    }
}

/// The table: per setting, CPU per simulated second, the two measures and their t against the reference.
fn report(cases: &[Case], results: &[Vec<Run>], runs: usize, tow_s: f64) {
    println!(
        "IOD capture + {tow_s} s tow, {runs} runs per setting (knots shot 1e-9 k m along x); reference: {}\n",
        cases[0].0
    );
    println!(
        "{:<32} {:>10} {:>7} {:>20} {:>7} {:>20} {:>7} {:>8}",
        "setting", "CPU s/s", "failed", "|h| end N m s", "t", "peak tension N", "t", "impact s"
    );
    let pick = |rs: &[Run], f: fn(&Run) -> f64| -> Vec<f64> {
        rs.iter().filter(|r| !r.failed).map(f).collect()
    };
    let (h_ref, p_ref) = (
        pick(&results[0], |r| r.h_end_n_m_s),
        pick(&results[0], |r| r.peak_tension_n),
    );
    for ((label, _, _), rs) in cases.iter().zip(results) {
        let (h, p) = (pick(rs, |r| r.h_end_n_m_s), pick(rs, |r| r.peak_tension_n));
        let cpu = rs.iter().map(|r| r.cpu_s).sum::<f64>() / rs.iter().map(|r| r.sim_s).sum::<f64>();
        let failed = rs.iter().filter(|r| r.failed).count();
        let ((hm, hs), (pm, ps)) = (stats(&h), stats(&p));
        let impact = stats(&pick(rs, |r| r.impact_s)).0;
        println!(
            "{label:<32} {cpu:>10.4} {failed:>7} {:>20} {:>7.2} {:>20} {:>7.2} {impact:>8.3}",
            format!("{hm:.4} +- {hs:.4}"),
            welch(&h, &h_ref),
            format!("{pm:.2} +- {ps:.2}"),
            welch(&p, &p_ref),
        );
    }
}

/// One row per run.
fn write_csv(path: &str, cases: &[Case], results: &[Vec<Run>]) {
    let mut text =
        String::from("case,run,h_end_n_m_s,peak_tension_n,impact_s,cpu_s,sim_s,failed\n");
    for ((label, _, _), rs) in cases.iter().zip(results) {
        for (k, r) in rs.iter().enumerate() {
            text += &format!(
                "{label},{k},{},{},{},{},{},{}\n",
                r.h_end_n_m_s, r.peak_tension_n, r.impact_s, r.cpu_s, r.sim_s, r.failed
            );
        }
    }
    if let Some(dir) = std::path::Path::new(path).parent() {
        std::fs::create_dir_all(dir).expect("csv directory");
    }
    std::fs::write(path, text).expect("csv written");
    println!("\nwrote {path}");
}
