//! Every preset and example scene from t = 0, as an FMU host steps it
//! (0.01 s communication steps), with its own integrator: the least thread
//! CPU time of `--runs` runs (default 5) and the CPU time per simulated
//! second. This is the "nothing slower elsewhere" check of the speed work.
//! Build the change and the commit before it, run the two binaries in
//! turn, twice, and quote the ratios: this machine's speed drifts by tens
//! of percent over a day, so only figures from one sitting compare.
//!
//! `cargo run --release --example bench_scenes [-- --runs 7] [--only deorbit]`
//! (`--only`: the scenes whose name contains the text).

use tethernet::scene::Overrides;
use tethernet::sim::Simulation;

mod common;
use common::cpu_seconds;

/// Each scene and the span it runs \[s\]: a tenth of a second of CPU or more.
const SCENES: [(&str, f64); 10] = [
    ("deploy", 1.5),
    ("tug", 30.0),
    ("iod", 2.0),
    ("iod_fixed_point", 10.0),
    ("deorbit", 150.0),
    ("envisat", 1.0),
    ("envisat_conical", 0.5),
    ("examples/scenes/deorbit_net.toml", 6.0),
    ("examples/scenes/deorbit_tumbling.toml", 100.0),
    ("examples/scenes/iod_capture_bench.toml", 1.5),
];

/// Communication step of the runs \[s\].
const COMM_STEP_S: f64 = 0.01;

/// Thread CPU seconds of one run of `source` over `span_s`.
fn one_run(source: &str, span_s: f64) -> Result<f64, String> {
    let mut sim = Simulation::from_source(source, None, &Overrides::default())
        .map_err(|e| format!("{source}: {e}"))?;
    let c0 = cpu_seconds();
    let steps = (span_s / COMM_STEP_S).round() as usize;
    for k in 1..=steps {
        sim.advance_to(k as f64 * COMM_STEP_S)
            .map_err(|e| format!("{source} at {} s: {}", e.t_s, e.message))?;
    }
    Ok(cpu_seconds() - c0)
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let runs = common::arg(&args, "--runs").map_or(5, |r| r.max(1.0) as usize);
    let only = common::text_arg(&args, "--only").unwrap_or("");
    println!(
        "{:44} {:>8} {:>12} {:>14}",
        "scene", "span s", "CPU s", "CPU s / sim s"
    );
    for (source, span_s) in SCENES.into_iter().filter(|(s, _)| s.contains(only)) {
        let best = (0..runs)
            .map(|_| one_run(source, span_s))
            .try_fold(f64::INFINITY, |best, r| r.map(|cpu| best.min(cpu)));
        match best {
            Ok(cpu) => println!("{source:44} {span_s:8} {cpu:12.4} {:14.5}", cpu / span_s),
            Err(e) => println!("{source:44} error: {e}"),
        }
    }
    println!("(least of {runs} runs each, this thread's CPU time)");
}
