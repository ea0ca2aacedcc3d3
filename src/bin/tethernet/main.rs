//! Command-line runner: `tethernet --help` lists the commands, `tethernet
//! run --help` every option. Scene values are overridden with `--set
//! key.path=VALUE` (the same checks and messages as the scene file).

mod columns;

use clap::{Args, Parser, Subcommand};
use std::io::{IsTerminal, Write};
use std::path::PathBuf;
use std::process::ExitCode;
use tethernet::scene::{self, Method, Overrides};
use tethernet::series::vtk::Series;
use tethernet::sim::Simulation;

#[derive(Parser)]
#[command(
    name = "tethernet",
    version,
    about = "Tethered-net capture and removal of space debris (Benvenuto, Lavagna & Salvi 2016)",
    after_help = "SCENE is a preset (see `tethernet presets`) or a path to a .toml scene file."
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Check a scene and print what it compiles into.
    Check {
        #[command(flatten)]
        scene: SceneArgs,
    },
    /// Run a scene, writing outputs as CSV and, optionally, a ParaView series.
    Run(RunArgs),
    /// List the presets with their descriptions.
    Presets,
    /// CPU time per simulated second and force evaluations of each integrator.
    Bench {
        #[command(flatten)]
        scene: SceneArgs,
        /// Simulated time [s].
        #[arg(long, default_value_t = 0.5, allow_hyphen_values = true)]
        until: f64,
        /// Integrators to time (comma separated); default all.
        #[arg(long, value_delimiter = ',', value_parser = Method::from_name)]
        methods: Vec<Method>,
    },
}

/// The scene and the values that change it.
#[derive(Args)]
struct SceneArgs {
    /// Preset name or path to a .toml scene file.
    scene: String,
    /// Override a scene value: `--set net.mesh_m=0.25 --set bullet[0].speed_m_s=2.5`
    /// (VALUE in TOML; arrays of tables 0-based, like the scene's messages).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    sets: Vec<String>,
    /// Integrator: verlet, rk4, dopri5 or implicit (the scene's by default).
    #[arg(long, value_parser = Method::from_name)]
    method: Option<Method>,
    /// Integrator step, or dopri5's largest step [s].
    #[arg(long, allow_hyphen_values = true)]
    step: Option<f64>,
    /// Verlet's fraction of its stability bound [-].
    #[arg(long, allow_hyphen_values = true)]
    safety: Option<f64>,
    /// dopri5 relative tolerance [-].
    #[arg(long, allow_hyphen_values = true)]
    rtol: Option<f64>,
    /// dopri5 absolute tolerance [m].
    #[arg(long, allow_hyphen_values = true)]
    atol: Option<f64>,
}

#[derive(Args)]
struct RunArgs {
    #[command(flatten)]
    scene: SceneArgs,
    /// Simulated time to run to [s].
    #[arg(long, allow_hyphen_values = true)]
    until: f64,
    /// Output interval [s] (CSV rows and ParaView frames).
    #[arg(long, allow_hyphen_values = true)]
    every: f64,
    /// CSV file of the outputs, one row per output time.
    #[arg(long)]
    out: Option<PathBuf>,
    /// CSV columns, comma separated (default: the standard set). Names:
    /// the scalars listed by `--columns help`, `bullet[K]` (K from 1,
    /// position relative to the chaser, LVLH, 3 columns) and `knot[I]` (net
    /// knot I, row-major from 0 as in `bullet.node`, 3 columns).
    #[arg(long, value_delimiter = ',')]
    columns: Vec<String>,
    /// Write a ParaView series (tethernet.pvd and .vtu files) into DIR.
    #[arg(long, value_name = "DIR")]
    vtk: Option<PathBuf>,
    /// Constant main-engine thrust [N].
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    thrust: f64,
    /// Progress bar on stderr: auto (when stdout and stderr are terminals, runs over a second), always or never.
    #[arg(long, default_value = "auto", value_parser = ["auto", "always", "never"])]
    progress: String,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match dispatch(cli.command) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("tethernet: {e}");
            ExitCode::from(2)
        }
    }
}

fn dispatch(command: Command) -> Result<(), String> {
    match command {
        Command::Check { scene } => check(&mut build(&scene, None)?),
        Command::Run(args) => run(&args),
        Command::Presets => {
            presets();
            Ok(())
        }
        Command::Bench {
            scene,
            until,
            methods,
        } => bench(&scene, until, &methods),
    }
}

/// Overrides from the options; `method` replaces `--method` when given.
fn overrides(a: &SceneArgs, method: Option<Method>) -> Result<Overrides, String> {
    let mut sets = vec![];
    for item in &a.sets {
        sets.push(scene::parse_assignment(item).map_err(|e| format!("--set {e}"))?);
    }
    Ok(Overrides {
        sets,
        method: method.or(a.method),
        step_s: a.step,
        safety: a.safety,
        rtol: a.rtol,
        atol_m: a.atol,
        ..Default::default()
    })
}

fn build(a: &SceneArgs, method: Option<Method>) -> Result<Simulation, String> {
    Simulation::from_source(&a.scene, None, &overrides(a, method)?).map_err(|e| e.to_string())
}

/// What the scene compiled into.
fn check(sim: &mut Simulation) -> Result<(), String> {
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
    Ok(())
}

fn presets() {
    for (name, text) in scene::PRESETS {
        let description = scene::parse(text, name)
            .map(|s| s.description)
            .unwrap_or_default();
        println!("{name}\n    {description}");
    }
}

/// Advance to `--until`, writing the outputs every `--every` seconds.
fn run(a: &RunArgs) -> Result<(), String> {
    if !(a.until > 0.0 && a.every > 0.0 && a.until.is_finite() && a.every.is_finite()) {
        return Err(format!(
            "--until = {} and --every = {}: expected finite numbers > 0",
            a.until, a.every
        ));
    }
    if a.out.is_none() && a.vtk.is_none() {
        return Err("nothing to write: give --out FILE.csv, --vtk DIR or both".into());
    }
    let mut sim = build(&a.scene, None)?;
    let cols = columns::select(&a.columns, sim.model())?;
    let mut inputs = sim.inputs().clone();
    inputs.thrust_n = a.thrust;
    sim.set_inputs(inputs).map_err(|e| e.to_string())?;
    let mut csv = match &a.out {
        Some(p) => {
            let f = std::fs::File::create(p).map_err(|e| format!("--out {}: {e}", p.display()))?;
            let mut w = std::io::BufWriter::new(f);
            writeln!(w, "{}", cols.header()).map_err(|e| e.to_string())?;
            Some(w)
        }
        None => None,
    };
    let mut series = a.vtk.as_deref().map(Series::create).transpose()?;
    let n = (a.until / a.every).round() as u64;
    let bar = progress_bar(&a.progress, n);
    let started = std::time::Instant::now();
    for k in 0..=n {
        if k > 0 {
            sim.advance_to(k as f64 * a.every)
                .map_err(|e| e.to_string())?;
        }
        if let Some(w) = csv.as_mut() {
            // a row a reader can see at once: long runs are watched
            writeln!(w, "{}", cols.row(&mut sim))
                .and_then(|_| w.flush())
                .map_err(|e| e.to_string())?;
        }
        if let Some(s) = series.as_mut() {
            s.write(&sim.frame())?;
        }
        bar.set_position(k);
        if bar.is_hidden() && a.progress == "auto" && started.elapsed().as_secs_f64() > 1.0 {
            // a run longer than a second shows its bar from then on
            bar.set_draw_target(draw_target(&a.progress));
        }
    }
    bar.finish_and_clear();
    let w = sim.state().work;
    eprintln!(
        "{}: {} s simulated in {:.3} s wall, {} force evaluations, {} steps{}",
        sim.model().name,
        a.until,
        started.elapsed().as_secs_f64(),
        w.rhs_evals,
        w.steps,
        series.map_or(String::new(), |s| format!(
            ", {} ParaView frames",
            s.frames()
        ))
    );
    Ok(())
}

fn draw_target(mode: &str) -> indicatif::ProgressDrawTarget {
    let on = match mode {
        "always" => true,
        "never" => false,
        // auto: only when a person watches (neither stream redirected)
        _ => std::io::stdout().is_terminal() && std::io::stderr().is_terminal(),
    };
    if on {
        indicatif::ProgressDrawTarget::stderr()
    } else {
        indicatif::ProgressDrawTarget::hidden()
    }
}

/// Hidden at first under `auto`: [`run`] shows it after a second.
fn progress_bar(mode: &str, n: u64) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::with_draw_target(
        Some(n),
        if mode == "always" {
            draw_target(mode)
        } else {
            indicatif::ProgressDrawTarget::hidden()
        },
    );
    let style = indicatif::ProgressStyle::with_template(
        "{bar:40} {pos}/{len} output steps, {elapsed} elapsed, ETA {eta}",
    )
    .expect("a valid template");
    bar.set_style(style);
    bar
}

/// Each integrator from the scene's initial state to `until`: CPU seconds
/// per simulated second, force evaluations, steps.
fn bench(a: &SceneArgs, until: f64, methods: &[Method]) -> Result<(), String> {
    if !(until > 0.0 && until.is_finite()) {
        return Err(format!("--until = {until}: expected a finite number > 0"));
    }
    let methods = if methods.is_empty() {
        Method::ALL.to_vec()
    } else {
        methods.to_vec()
    };
    println!(
        "{:<10} {:>14} {:>14} {:>12} {:>10}",
        "method", "cpu_s_per_s", "x_real_time", "evals", "steps"
    );
    for m in methods {
        let mut sim = build(a, Some(m))?;
        let cpu = cpu_time::ThreadTime::now();
        sim.advance_to(until)
            .map_err(|e| format!("{}: {e}", m.name()))?;
        let per_s = cpu.elapsed().as_secs_f64() / until;
        let w = sim.state().work;
        println!(
            "{:<10} {:>14.6} {:>14.1} {:>12} {:>10}",
            m.name(),
            per_s,
            1.0 / per_s,
            w.rhs_evals,
            w.steps
        );
    }
    Ok(())
}
