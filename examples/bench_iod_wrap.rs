//! How the IOD net wraps, by ensembles: `--runs` captures of the `iod`
//! preset under the host law of `bench_iod` (knots shot 1e-9 k m further
//! along x) per capture integrator of `--captures` (verlet at its default
//! safety, `verlet-0.25`, `rk4` at 2.5e-5 s), the tow of `--tow` seconds
//! under the implicit scheme at 3 ms for all; per run the mean contact
//! count over the tow's second half, per capture integrator the ensemble's
//! mean, standard deviation and Welch's t against the first (by default
//! rk4: the contact law explicit at small steps, no verlet kick). Runs go
//! to two worker threads.
//!
//! `cargo run --release --example bench_iod_wrap [-- --runs 8 --tow 100 --captures rk4,verlet,verlet-0.25]`
//! (the defaults: about 75 s on both cores).

use tethernet::scene::{Method, Overrides};
use tethernet::sim::Simulation;

mod common;
use common::{IOD_COMM_S, IodHostLaw, arg, stats, text_arg, welch};

/// The capture's integrator overrides by `--capture` name.
fn capture(name: &str) -> Overrides {
    match name {
        "rk4" => Overrides {
            method: Some(Method::Rk4),
            step_s: Some(2.5e-5),
            ..Default::default()
        },
        "verlet-0.25" => Overrides {
            safety: Some(0.25),
            ..Default::default()
        },
        "verlet" => Overrides::default(),
        other => panic!("--capture {other}: expected verlet, verlet-0.25 or rk4"),
    }
}

/// The mean contact count over the tow's second half of run `k`.
fn run(ov: &Overrides, k: usize, tow_s: f64) -> f64 {
    let mut sim = Simulation::from_source("iod", None, ov).expect("iod preset");
    let mut state = sim.state().clone();
    let m = sim.model();
    for i in 0..m.n_nodes() {
        state.y[m.layout.node_r(i)] += 1e-9 * k as f64;
    }
    sim.set_state(state).expect("perturbed state");
    let mut law = IodHostLaw::new(&sim, tow_s);
    let (mut step, mut sum, mut samples) = (0u64, 0.0, 0.0);
    while let Some(inputs) = law.inputs_at(&mut sim, step as f64 * IOD_COMM_S) {
        if law.tow_from_s.is_some() && sim.model().integrator.method != Method::Implicit {
            sim.set_integrator(Method::Implicit, Some(3e-3))
                .expect("tow integrator");
        }
        sim.set_inputs(inputs).expect("inputs");
        step += 1;
        sim.advance_to(step as f64 * IOD_COMM_S).expect("advance");
        if law.tow_from_s.is_some_and(|t| sim.time() > t + 0.5 * tow_s) {
            sum += sim.outputs().contact_count as f64;
            samples += 1.0;
        }
    }
    sum / samples
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let runs = arg(&args, "--runs").unwrap_or(8.0) as usize;
    let tow_s = arg(&args, "--tow").unwrap_or(100.0);
    let names: Vec<&str> = text_arg(&args, "--captures")
        .unwrap_or("rk4,verlet")
        .split(',')
        .collect();
    let cases: Vec<Overrides> = names.iter().map(|n| capture(n)).collect();
    let counts = common::on_two_workers(names.len(), runs, |c, k| run(&cases[c], k, tow_s));
    println!("IOD capture + {tow_s} s tow (implicit, 3 ms), {runs} runs per capture integrator");
    for (name, c) in names.iter().zip(&counts) {
        let (mean, sd) = stats(c);
        let t = welch(c, &counts[0]);
        let list: Vec<String> = c.iter().map(|x| format!("{x:.1}")).collect();
        println!(
            "{name:<12} contacts over the tow's second half {mean:5.1} +- {sd:4.1}, t against {} {t:6.2}  ({})",
            names[0],
            list.join(", ")
        );
    }
}
