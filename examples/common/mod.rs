//! Shared by the examples (`mod common;`): thread CPU time, the stage
//! profile's rows, a flag reader, and the host law of the IOD capture. Each example uses a part.
#![allow(dead_code)]

use tethernet::forces::external::Inputs;
use tethernet::sim::Simulation;

/// CPU time of the calling thread [s] (unaffected by other processes' load).
pub fn cpu_seconds() -> f64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: clock_gettime writes into the timespec we own.
    unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9
}

/// The stage profile's rows: (stage, seconds); the last, integration, is
/// what `advance_to` spent outside the right-hand side's stages.
pub fn stage_rows(p: &tethernet::profile::StageProfile) -> [(&'static str, f64); 9] {
    [
        ("kinematics", p.kinematics_s),
        ("threads (tension)", p.tension_s),
        ("other force stages", p.other_stages_s),
        ("contact broad phase", p.broad_s),
        ("contact narrow phase + friction", p.narrow_s),
        ("derivatives (attachments, Newton, Euler)", p.derivatives_s),
        ("stability bound (per macro step)", p.stable_step_s),
        ("contact + rate kicks", p.kicks_s),
        (
            "integration (verlet kicks, drifts)",
            p.advance_s - p.total_s(),
        ),
    ]
}

/// The text after flag `name` in `args`, if any.
pub fn text_arg<'a>(args: &'a [String], name: &str) -> Option<&'a str> {
    args.iter()
        .position(|a| a == name)
        .and_then(|i| args.get(i + 1))
        .map(String::as_str)
}

/// The number after flag `name` in `args`, if any.
pub fn arg(args: &[String], name: &str) -> Option<f64> {
    text_arg(args, name).and_then(|s| s.parse().ok())
}

/// The scheme after `--method <name>` and the step after `--step <s>` in
/// `args` (default: the scene's), as overrides; an unknown name stops the
/// benchmark with the list.
pub fn method_overrides(args: &[String]) -> tethernet::scene::Overrides {
    let method = text_arg(args, "--method").map(|name| {
        tethernet::scene::Method::from_name(name).unwrap_or_else(|e| {
            eprintln!("--method {name}: {e}");
            std::process::exit(2);
        })
    });
    tethernet::scene::Overrides {
        method,
        step_s: arg(args, "--step"),
        ..Default::default()
    }
}

/// The scheme after `--tow-method <name>` and its step after
/// `--tow-step <s>`: what the IOD host switches to when the tow begins.
pub fn tow_integrator(args: &[String]) -> Option<(tethernet::scene::Method, Option<f64>)> {
    let name = text_arg(args, "--tow-method")?;
    let method = tethernet::scene::Method::from_name(name).unwrap_or_else(|e| {
        eprintln!("--tow-method {name}: {e}");
        std::process::exit(2);
    });
    Some((method, arg(args, "--tow-step")))
}

/// Communication step of the IOD host [s].
pub const IOD_COMM_S: f64 = 0.05;

/// The IOD host law, the same as tests/iod_capture.rs and
/// examples/iod_capture.py use (paper section 3.1): wait for the impact; 0.8 s later reel every winch
/// at 0.4 m/s while the ring pulls less than 2 N, to 1.6 m; then tow at
/// 15 N for `tow_s`.
pub struct IodHostLaw {
    /// Time of the first contact [s].
    pub impact_s: Option<f64>,
    /// Time the ring closed and the tow began [s].
    pub tow_from_s: Option<f64>,
    tow_s: f64,
    winches: usize,
    inputs: Inputs,
}

impl IodHostLaw {
    /// Delay between impact and the closing command [s].
    const CLOSE_DELAY_S: f64 = 0.8;
    /// Winch speed [m/s], stall tension [N], reeled length that closes the ring [m].
    const WINCH_M_S: f64 = 0.4;
    const STALL_N: f64 = 2.0;
    const REEL_M: f64 = 1.6;
    /// Towing thrust [N] (Table 1).
    pub const THRUST_N: f64 = 15.0;

    /// The law for `sim`'s winches, towing for `tow_s` [s].
    pub fn new(sim: &Simulation, tow_s: f64) -> Self {
        let winches = sim.model().winches();
        Self {
            impact_s: None,
            tow_from_s: None,
            tow_s,
            winches,
            inputs: Inputs {
                winch_reeled_m: vec![0.0; winches],
                ..Default::default()
            },
        }
    }

    /// The inputs of the communication step that starts at `t` [s], or
    /// `None` when the tow is over.
    pub fn inputs_at(&mut self, sim: &mut Simulation, t: f64) -> Option<Inputs> {
        if self.impact_s.is_none() && sim.state().contact_impact {
            self.impact_s = Some(t);
        }
        if let Some(ti) = self.impact_s
            && self.tow_from_s.is_none()
            && t >= ti + Self::CLOSE_DELAY_S
        {
            let winches = &mut self.inputs.winch_reeled_m[..self.winches];
            if sim.outputs().closing_tension_max_n < Self::STALL_N {
                for w in winches.iter_mut() {
                    *w = (*w + Self::WINCH_M_S * IOD_COMM_S).min(Self::REEL_M);
                }
            }
            if winches.iter().all(|&w| w >= Self::REEL_M) {
                self.tow_from_s = Some(t);
            }
        }
        if let Some(tt) = self.tow_from_s {
            if t >= tt + self.tow_s - 1e-9 {
                return None;
            }
            self.inputs.thrust_n = Self::THRUST_N;
        }
        Some(self.inputs.clone())
    }
}

/// Mean and sample standard deviation.
pub fn stats(x: &[f64]) -> (f64, f64) {
    let n = x.len() as f64;
    let mean = x.iter().sum::<f64>() / n;
    let var = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0).max(1.0);
    (mean, var.sqrt())
}

/// Welch's t of the means of `a` and `b`.
pub fn welch(a: &[f64], b: &[f64]) -> f64 {
    let ((ma, sa), (mb, sb)) = (stats(a), stats(b));
    (ma - mb) / (sa * sa / a.len() as f64 + sb * sb / b.len() as f64).sqrt()
}

/// `job(c, k)` for every case c < `cases` and run k < `runs` on two worker
/// threads (the machine's two cores); the results by case and run.
pub fn on_two_workers<R: Clone + Default + Send>(
    cases: usize,
    runs: usize,
    job: impl Fn(usize, usize) -> R + Sync,
) -> Vec<Vec<R>> {
    let queue = std::sync::Mutex::new((0..cases).flat_map(|c| (0..runs).map(move |k| (c, k))));
    let results = std::sync::Mutex::new(vec![vec![R::default(); runs]; cases]);
    std::thread::scope(|s| {
        for _ in 0..2 {
            s.spawn(|| {
                loop {
                    let Some((c, k)) = queue.lock().unwrap().next() else {
                        break;
                    };
                    let r = job(c, k);
                    results.lock().unwrap()[c][k] = r;
                }
            });
        }
    });
    results.into_inner().unwrap()
}
