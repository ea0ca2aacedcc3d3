//! What the orbital environment costs on the `deorbit` preset (5-segment
//! tether, two bodies, verlet): the 800 N burn for `--span` seconds
//! (default 20) with the preset's gravity, J2 and gradient alone, then with
//! drag (exponential or NRLMSISE-00), with solar pressure, and with both
//! (and body-body contact: the preset), and the preset with the slow forces evaluated at every
//! substep instead of every `integrator.slow_step_s`. Rounds are interleaved (`--rounds`, default 3) and each
//! row prints its CPU time per simulated second and its ratio to the first.
//!
//! `cargo run --release --example bench_environment [-- --span 20 --rounds 3]`

use tethernet::forces::external::Inputs;
use tethernet::sim::Simulation;

mod common;
use common::{arg, cpu_seconds};

/// The preset's effects line, and what each variant puts in its place.
const PRESET_EFFECTS: &str =
    "effects = [\"gravity\", \"j2\", \"gravity_gradient\", \"drag\", \"srp\", \"body_contact\"]";

struct Variant {
    label: &'static str,
    effects: &'static str,
    atmosphere: &'static str,
    /// `integrator.slow_step_s` (None: the default).
    slow_step_s: Option<f64>,
}

const VARIANTS: [Variant; 7] = [
    Variant {
        label: "gravity, J2, gradient",
        effects: "\"gravity\", \"j2\", \"gravity_gradient\"",
        atmosphere: "nrlmsise00",
        slow_step_s: None,
    },
    Variant {
        label: "+ drag (exponential)",
        effects: "\"gravity\", \"j2\", \"gravity_gradient\", \"drag\"",
        atmosphere: "exponential",
        slow_step_s: None,
    },
    Variant {
        label: "+ drag (NRLMSISE-00)",
        effects: "\"gravity\", \"j2\", \"gravity_gradient\", \"drag\"",
        atmosphere: "nrlmsise00",
        slow_step_s: None,
    },
    Variant {
        label: "+ srp",
        effects: "\"gravity\", \"j2\", \"gravity_gradient\", \"srp\"",
        atmosphere: "nrlmsise00",
        slow_step_s: None,
    },
    Variant {
        label: "+ drag (NRLMSISE-00) + srp",
        effects: "\"gravity\", \"j2\", \"gravity_gradient\", \"drag\", \"srp\"",
        atmosphere: "nrlmsise00",
        slow_step_s: None,
    },
    Variant {
        label: "+ body contact: the preset",
        effects: "\"gravity\", \"j2\", \"gravity_gradient\", \"drag\", \"srp\", \"body_contact\"",
        atmosphere: "nrlmsise00",
        slow_step_s: None,
    },
    Variant {
        label: "the preset, slow forces at every substep",
        effects: "\"gravity\", \"j2\", \"gravity_gradient\", \"drag\", \"srp\", \"body_contact\"",
        atmosphere: "nrlmsise00",
        slow_step_s: Some(0.0),
    },
];

/// The preset with `v`'s effects (tables of effects that are off removed).
fn scene_text(v: &Variant) -> String {
    let preset = tethernet::scene::PRESETS
        .iter()
        .find(|(n, _)| *n == "deorbit")
        .expect("the deorbit preset")
        .1;
    assert!(
        preset.contains(PRESET_EFFECTS),
        "the preset's effects changed"
    );
    let mut text = String::new();
    let mut skip = false;
    for line in preset.lines() {
        if line.starts_with('[') {
            let table = line.trim_matches(['[', ']']);
            skip = (table == "drag" && !v.effects.contains("drag"))
                || (table == "srp" && !v.effects.contains("srp"))
                || (table == "body_contact" && !v.effects.contains("body_contact"));
        }
        if skip {
            continue;
        }
        let line = if line.starts_with("effects =") {
            format!("effects = [{}]", v.effects)
        } else if line.starts_with("atmosphere =") {
            format!("atmosphere = \"{}\"", v.atmosphere)
        } else {
            line.to_string()
        };
        text.push_str(&line);
        text.push('\n');
        if let (true, Some(s)) = (line.starts_with("[integrator]"), v.slow_step_s) {
            text.push_str(&format!("slow_step_s = {s:?}\n"));
        }
    }
    text
}

/// CPU seconds of one burn of `span_s`, and the force evaluations.
fn run(text: &str, span_s: f64) -> (f64, u64) {
    let scene = tethernet::scene::parse(text, "deorbit").expect("scene");
    let mut sim = Simulation::new(&scene).expect("model");
    sim.set_inputs(Inputs {
        thrust_n: 800.0,
        ..Inputs::default()
    })
    .expect("inputs");
    let t0 = cpu_seconds();
    let comm_s = 0.1;
    let steps = (span_s / comm_s).round() as usize;
    for k in 1..=steps {
        sim.advance_to(k as f64 * comm_s).expect("step");
    }
    (cpu_seconds() - t0, sim.state().work.rhs_evals)
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let span_s = arg(&args, "--span").unwrap_or(20.0);
    let rounds = arg(&args, "--rounds").unwrap_or(3.0) as usize;
    let texts: Vec<String> = VARIANTS.iter().map(scene_text).collect();
    let mut cpu = vec![0.0; VARIANTS.len()];
    let mut evals = vec![0; VARIANTS.len()];
    for _ in 0..rounds {
        for (k, text) in texts.iter().enumerate() {
            let (s, e) = run(text, span_s);
            cpu[k] += s;
            evals[k] = e;
        }
    }
    println!(
        "deorbit, 800 N burn, {span_s} s simulated, {rounds} interleaved rounds (thread CPU time)"
    );
    println!(
        "{:<42} {:>12} {:>10} {:>8}",
        "effects", "CPU s / s", "evals", "ratio"
    );
    for (k, v) in VARIANTS.iter().enumerate() {
        let per_s = cpu[k] / (rounds as f64 * span_s);
        println!(
            "{:<42} {:>12.4} {:>10} {:>8.3}",
            v.label,
            per_s,
            evals[k],
            cpu[k] / cpu[0]
        );
    }
}
