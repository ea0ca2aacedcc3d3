//! Command-line runner: `tethernet check SCENE`, `tethernet run SCENE
//! --until T --every H --out FILE.csv [--thrust N] [--method M]`.

use std::collections::HashMap;
use std::io::Write;
use std::process::ExitCode;
use tethernet::scene::{self, Method, Overrides};
use tethernet::sim::Simulation;

/// Columns of `run`'s CSV, one row per output time.
const HEADER: &str = "time_s,tether_tension_n,tether_tension_max_n,net_tension_max_n,rel_x_m,rel_y_m,rel_z_m,rel_distance_m,target_wx_rad_s,target_wy_rad_s,target_wz_rad_s,kinetic_j,elastic_j,dissipated_j,external_work_j";

fn usage() -> String {
    format!(
        "usage:
  tethernet check SCENE
  tethernet run SCENE --until T --every H --out FILE.csv [--thrust N] [--method M]
SCENE is a preset ({}) or a path to a .toml file; M is {}.",
        scene::preset_names().join(", "),
        Method::names_listed()
    )
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("tethernet: {e}");
            ExitCode::from(2)
        }
    }
}

fn run(args: &[String]) -> Result<(), String> {
    let (cmd, scene_arg) = match args {
        [c, s, ..] => (c.as_str(), s.as_str()),
        _ => return Err(usage()),
    };
    let opts = options(&args[2..])?;
    let mut overrides = Overrides::default();
    if let Some(m) = opts.get("method") {
        let method = Method::ALL.into_iter().find(|x| x.name() == m);
        overrides.method = Some(
            method.ok_or_else(|| format!("--method = {m}: expected {}", Method::names_listed()))?,
        );
    }
    let mut sim =
        Simulation::from_source(scene_arg, None, &overrides).map_err(|e| e.to_string())?;
    match cmd {
        "check" => {
            check(&sim);
            Ok(())
        }
        "run" => run_to_csv(&mut sim, &opts),
        _ => Err(format!("unknown command `{cmd}`\n{}", usage())),
    }
}

/// `--name value` pairs.
fn options(rest: &[String]) -> Result<HashMap<String, String>, String> {
    let mut opts = HashMap::new();
    let mut rest = rest.iter();
    while let Some(k) = rest.next() {
        let Some(name) = k.strip_prefix("--") else {
            return Err(format!("unexpected argument `{k}`\n{}", usage()));
        };
        let v = rest
            .next()
            .ok_or_else(|| format!("--{name} needs a value"))?;
        opts.insert(name.to_string(), v.clone());
    }
    Ok(opts)
}

/// The finite number of `--name`, or `default` when absent.
fn number(opts: &HashMap<String, String>, name: &str, default: Option<f64>) -> Result<f64, String> {
    match opts.get(name) {
        Some(v) => v
            .parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or_else(|| format!("--{name} = {v}: expected a finite number")),
        None => default.ok_or_else(|| format!("--{name} is required\n{}", usage())),
    }
}

/// What the scene compiled into.
fn check(sim: &Simulation) {
    let m = sim.model();
    println!("scene `{}`: valid", m.name);
    println!(
        "  nodes {}, attachments {}, segments {}, bodies {}",
        m.n_nodes(),
        m.attachments.len(),
        m.rigging.segments.len(),
        m.bodies.len()
    );
    println!(
        "  total mass {:.6} kg, state length {}",
        sim.rigging().masses.total_kg(),
        m.layout.len()
    );
    println!(
        "  stages {:?}, integrator {}",
        m.stages,
        m.integrator.method.name()
    );
    println!("  presets: {}", scene::preset_names().join(", "));
}

/// Advance to `--until` writing the outputs every `--every` seconds.
fn run_to_csv(sim: &mut Simulation, opts: &HashMap<String, String>) -> Result<(), String> {
    let until = number(opts, "until", None)?;
    let every = number(opts, "every", None)?;
    if !(until > 0.0 && every > 0.0) {
        return Err("--until and --every must be > 0".into());
    }
    let out = opts
        .get("out")
        .ok_or_else(|| format!("--out is required\n{}", usage()))?;
    let mut inputs = sim.inputs().clone();
    inputs.thrust_n = number(opts, "thrust", Some(0.0))?;
    sim.set_inputs(inputs).map_err(|e| e.to_string())?;
    let file = std::fs::File::create(out).map_err(|e| format!("--out {out}: {e}"))?;
    let mut f = std::io::BufWriter::new(file);
    writeln!(f, "{HEADER}").map_err(|e| e.to_string())?;
    let n = (until / every).round() as u64;
    let started = std::time::Instant::now();
    for k in 0..=n {
        if k > 0 {
            sim.advance_to(k as f64 * every)
                .map_err(|e| e.to_string())?;
        }
        writeln!(f, "{}", row(sim)).map_err(|e| e.to_string())?;
    }
    let w = sim.state().work;
    eprintln!(
        "{}: {} s simulated in {:.3} s wall, {} force evaluations, {} steps",
        sim.model().name,
        until,
        started.elapsed().as_secs_f64(),
        w.rhs_evals,
        w.steps
    );
    Ok(())
}

/// One CSV row of [`HEADER`] at the current time.
fn row(sim: &mut Simulation) -> String {
    let o = sim.outputs();
    let e = o.energy;
    let values = [
        sim.time(),
        o.tether_tension_n,
        o.tether_tension_max_n,
        o.net_tension_max_n,
        o.rel_r_lvlh_m[0],
        o.rel_r_lvlh_m[1],
        o.rel_r_lvlh_m[2],
        o.rel_distance_m,
        o.target_omega_body_rad_s[0],
        o.target_omega_body_rad_s[1],
        o.target_omega_body_rad_s[2],
        e.kinetic_j,
        e.elastic_j,
        e.dissipated_j,
        e.external_work_j,
    ];
    values.map(|x| x.to_string()).join(",")
}
