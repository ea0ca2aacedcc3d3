//! Command-line runner: `tethernet check SCENE`, `tethernet run SCENE
//! --until T --every H --out FILE.csv [--thrust N]`.

use std::io::Write;
use std::process::ExitCode;
use tethernet::scene::{self, Overrides};
use tethernet::sim::Simulation;

const USAGE: &str = "usage:
  tethernet check SCENE
  tethernet run SCENE --until T --every H --out FILE.csv [--thrust N] [--method M]
SCENE is a preset (deploy, tug, iod, deorbit) or a path to a .toml file.";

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
        _ => return Err(USAGE.into()),
    };
    let mut opts = std::collections::HashMap::new();
    let mut rest = args[2..].iter();
    while let Some(k) = rest.next() {
        let Some(name) = k.strip_prefix("--") else {
            return Err(format!("unexpected argument `{k}`\n{USAGE}"));
        };
        let v = rest
            .next()
            .ok_or_else(|| format!("--{name} needs a value"))?;
        opts.insert(name.to_string(), v.clone());
    }
    let num = |name: &str, default: Option<f64>| -> Result<f64, String> {
        match opts.get(name) {
            Some(v) => v
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| format!("--{name} = {v}: expected a finite number")),
            None => default.ok_or_else(|| format!("--{name} is required\n{USAGE}")),
        }
    };
    let mut overrides = Overrides::default();
    if let Some(m) = opts.get("method") {
        overrides.method = Some(
            tethernet::scene::Method::ALL
                .into_iter()
                .find(|x| x.name() == m)
                .ok_or_else(|| {
                    format!("--method = {m}: expected verlet, rk4, dopri5 or implicit")
                })?,
        );
    }
    let mut sim =
        Simulation::from_source(scene_arg, None, &overrides).map_err(|e| e.to_string())?;
    match cmd {
        "check" => {
            let m = sim.model();
            println!("scene `{}`: valid", m.name);
            println!(
                "  nodes {}, attachments {}, segments {}, bodies {}",
                m.n_nodes(),
                m.attachments.len(),
                m.segments.len(),
                m.bodies.len()
            );
            println!(
                "  total mass {:.6} kg, state length {}",
                m.total_mass_kg(),
                m.layout.len()
            );
            println!(
                "  stages {:?}, integrator {}",
                m.stages,
                m.integrator.method.name()
            );
            println!("  presets: {}", scene::preset_names().join(", "));
            Ok(())
        }
        "run" => {
            let until = num("until", None)?;
            let every = num("every", None)?;
            if !(until > 0.0 && every > 0.0) {
                return Err("--until and --every must be > 0".into());
            }
            let out = opts
                .get("out")
                .ok_or_else(|| format!("--out is required\n{USAGE}"))?;
            let mut inputs = *sim.inputs();
            inputs.thrust_n = num("thrust", Some(0.0))?;
            sim.set_inputs(inputs).map_err(|e| e.to_string())?;
            let mut f = std::io::BufWriter::new(
                std::fs::File::create(out).map_err(|e| format!("--out {out}: {e}"))?,
            );
            let header = "time_s,tether_tension_n,tether_tension_max_n,net_tension_max_n,rel_x_m,rel_y_m,rel_z_m,rel_distance_m,target_wx_rad_s,target_wy_rad_s,target_wz_rad_s,kinetic_j,elastic_j,dissipated_j,external_work_j";
            writeln!(f, "{header}").map_err(|e| e.to_string())?;
            let n = (until / every).round() as u64;
            let started = std::time::Instant::now();
            for k in 0..=n {
                if k > 0 {
                    sim.advance_to(k as f64 * every)
                        .map_err(|e| e.to_string())?;
                }
                let o = sim.outputs();
                let e = o.energy;
                writeln!(
                    f,
                    "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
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
                    e.external_work_j
                )
                .map_err(|e| e.to_string())?;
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
        _ => Err(format!("unknown command `{cmd}`\n{USAGE}")),
    }
}
