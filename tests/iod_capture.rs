//! The paper's IOD capture end to end (section 3.1, Table 1, Fig. 10):
//! shoot the net, close the mouth after impact, tow at 15 N. Exploration
//! driver first; assertions below.

use tethernet::forces::external::Inputs;
use tethernet::math::Vec3;
use tethernet::sim::Simulation;

/// Host communication step [s].
const H_S: f64 = 0.05;
/// Delay between impact and the closing command [s] (paper 4.2: event-driven with a delay).
fn env(k: &str, d: f64) -> f64 {
    std::env::var(k).ok().and_then(|v| v.parse().ok()).unwrap_or(d)
}
const CLOSE_DELAY_S: f64 = 0.8;
/// Winch ramp duration [s].
const CLOSE_RAMP_S: f64 = 4.0;
/// Thrust [N] (Table 1).
const THRUST_N: f64 = 15.0;

#[derive(Debug, Clone, Copy)]
struct Sample {
    t_s: f64,
    h_n_m_s: f64,
    w_rad_s: [f64; 3],
    tether_max_n: f64,
    net_max_n: f64,
    count: i32,
    target_to_net_centre_m: f64,
    balance_j: f64,
    external_j: f64,
    wall_s: f64,
}

thread_local! { static START: std::time::Instant = std::time::Instant::now(); }

fn get3(y: &[f64], o: usize) -> Vec3 {
    Vec3::new(y[o], y[o + 1], y[o + 2])
}

fn sample(s: &mut Simulation) -> Sample {
    let o = s.outputs();
    let m = s.model();
    let lay = m.layout;
    let y = &s.state().y;
    let t = m.roles.target.unwrap();
    let r_t = get3(y, lay.body_r(t));
    let mut d = 0.0;
    if m.roles.net_side > 0 {
        let n = m.roles.net_side;
        let c = m.roles.net_points[(n / 2) * n + n / 2] as usize;
        d = (get3(y, lay.node_r(c)) - r_t).norm();
        if std::env::var("IOD_GEOM").is_ok() && (s.time() * 4.0).fract() == 0.0 {
            let mid = [n / 2, (n / 2) * n, (n / 2) * n + n - 1, (n - 1) * n + n / 2, (n / 2) * n + n / 2];
            let g: Vec<String> = mid
                .iter()
                .map(|&p| {
                    let q = get3(y, lay.node_r(m.roles.net_points[p] as usize)) - r_t;
                    format!("[{:+.2} {:+.2} {:+.2}]", q.x, q.y, q.z)
                })
                .collect();
            println!("geom t {:.2}: edges+centre {}", s.time(), g.join(" "));
        }
    }
    let h = o.target_h_body_n_m_s;
    Sample {
        t_s: s.time(),
        h_n_m_s: (h[0] * h[0] + h[1] * h[1] + h[2] * h[2]).sqrt(),
        w_rad_s: o.target_omega_body_rad_s,
        tether_max_n: o.tether_tension_max_n,
        net_max_n: o.net_tension_max_n,
        count: o.contact_count,
        target_to_net_centre_m: d,
        balance_j: o.energy.balance_j(),
        external_j: o.energy.external_work_j,
        wall_s: START.with(|t| t.elapsed().as_secs_f64()),
    }
}

struct Capture {
    t_impact_s: f64,
    t_tow_s: f64,
    log: Vec<Sample>,
}

/// Shoot, wait for impact, close after a delay, tow for `tow_s`.
fn capture(preset: &str, reel_m: f64, tow_s: f64) -> Capture {
    let mut s = Simulation::from_source(preset, None, &Default::default()).unwrap();
    let spans = s.model().closing.as_ref().map_or(0, |r| r.spans.len());
    let mut log = vec![sample(&mut s)];
    let mut inputs = Inputs::default();
    let mut t_impact = if spans == 0 { Some(0.0) } else { None };
    let mut t_tow = None;
    let mut k = 0usize;
    loop {
        k += 1;
        let t = k as f64 * H_S;
        if let Some(ti) = t_impact {
            let (cd, cr) = (env("IOD_DELAY", CLOSE_DELAY_S), env("IOD_RAMP", CLOSE_RAMP_S));
            let f = ((t - ti - cd) / cr).clamp(0.0, 1.0);
            for w in inputs.winch_reeled_m.iter_mut().take(spans) {
                *w = f * reel_m;
            }
            if t_tow.is_none() && t >= ti + cd + cr {
                t_tow = Some(t - H_S);
            }
            if let Some(tt) = t_tow {
                inputs.thrust_n = if t - tt <= tow_s + 1e-9 {
                    THRUST_N
                } else {
                    0.0
                };
                if t - tt > tow_s + 1e-9 {
                    break;
                }
            }
        }
        s.set_inputs(inputs).unwrap();
        s.advance_to(t).unwrap_or_else(|e| panic!("{preset}: {e}"));
        let smp = sample(&mut s);
        if t_impact.is_none() && s.outputs().contact_impact {
            t_impact = Some(t);
        }
        assert!(t_impact.is_some() || t < 10.0, "{preset}: no impact in 10 s");
        log.push(smp);
    }
    Capture {
        t_impact_s: t_impact.unwrap(),
        t_tow_s: t_tow.unwrap(),
        log,
    }
}

fn tow_s() -> f64 {
    std::env::var("IOD_TOW_S")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(400.0)
}

#[test]
fn explore_iod() {
    let t0 = std::time::Instant::now();
    let c = capture("iod", env("IOD_REEL", 1.4), tow_s());
    println!(
        "iod: impact {:.2} s, tow from {:.2} s, wall {:.1} s",
        c.t_impact_s,
        c.t_tow_s,
        t0.elapsed().as_secs_f64()
    );
    for s in c.log.iter().step_by(env("IOD_EVERY", 20.0) as usize) {
        println!(
            "t {:7.2} |h| {:.4} w {:+.4} {:+.4} {:+.4} Tt {:8.2} Tn {:8.2} n {:3} d {:.3} bal {:.3e} ext {:.3e} wall {:.1}",
            s.t_s,
            s.h_n_m_s,
            s.w_rad_s[0],
            s.w_rad_s[1],
            s.w_rad_s[2],
            s.tether_max_n,
            s.net_max_n,
            s.count,
            s.target_to_net_centre_m,
            s.balance_j - c.log[0].balance_j,
            s.external_j,
            s.wall_s
        );
    }
}

#[test]
fn probe_step() {
    use tethernet::step::{Dynamics, Workspace};
    let s = Simulation::from_source("iod", None, &Default::default()).unwrap();
    let m = s.model();
    let mut ws = Workspace::for_model(m);
    let st = s.state();
    let mut d = Dynamics {
        model: m,
        inputs: &st.inputs,
        reference: &st.reference,
        ws: &mut ws,
        evals: 0,
    };
    let (r, v) = st.reference.state_at(0.0);
    d.ws.ref_r = r;
    d.ws.ref_v = v;
    let h = d.stable_step(&st.y);
    let mut dy = vec![0.0; st.y.len()];
    let t0 = std::time::Instant::now();
    for _ in 0..10000 {
        d.rhs(0.0, &st.y, &mut dy);
    }
    println!(
        "stable step {h:e} s; rhs {:.2} us",
        t0.elapsed().as_secs_f64() * 100.0
    );
}

#[test]
fn probe_geometry() {
    let mut s = Simulation::from_source("iod", None, &Default::default()).unwrap();
    for k in 1..=40 {
        let t = k as f64 * 0.1;
        s.advance_to(t).unwrap();
        let o = s.outputs();
        let r = o.rel_r_lvlh_m;
        let b: Vec<String> = (0..4)
            .map(|i| {
                let p = o.bullet_r_lvlh_m[i];
                format!(
                    "[{:+.2} {:+.2} {:+.2}]",
                    p[0] - r[0],
                    p[1] - r[1],
                    p[2] - r[2]
                )
            })
            .collect();
        println!(
            "t {t:.1} n {} impact {} Tn {:.2} bullets-target {}",
            o.contact_count,
            o.contact_impact,
            o.net_tension_max_n,
            b.join(" ")
        );
    }
}

#[test]
fn probe_drift() {
    use tethernet::scene;
    for variant in ["as is", "no gravity", "no tether"] {
        let mut sc = scene::load("iod", None).unwrap();
        if variant == "no gravity" {
            sc.effects.retain(|e| !matches!(e, scene::Effect::Gravity | scene::Effect::GravityGradient));
        }
        if variant == "no tether" {
            sc.tether = None;
        }
        let mut s = Simulation::new(&sc).unwrap();
        s.advance_to(2.0).unwrap();
        let m = s.model();
        let n = m.roles.net_side;
        let c = m.roles.net_points[(n / 2) * n + n / 2] as usize;
        let y = &s.state().y;
        let q = get3(y, m.layout.node_r(c));
        let t = get3(y, m.layout.body_r(m.roles.target.unwrap()));
        println!("{variant}: centre - target at 2 s (ECI axes) {:?}", q - t);
    }
}

#[test]
fn probe_drift_steps() {
    for (h, inputs) in [(0.05, false), (0.05, true), (0.5, false)] {
        let mut s = Simulation::from_source("iod", None, &Default::default()).unwrap();
        for k in 1..=((2.0 / h) as usize) {
            if inputs {
                s.set_inputs(Inputs::default()).unwrap();
            }
            s.advance_to(k as f64 * h).unwrap();
        }
        let m = s.model();
        let n = m.roles.net_side;
        let c = m.roles.net_points[(n / 2) * n + n / 2] as usize;
        let y = &s.state().y;
        let q = get3(y, m.layout.node_r(c));
        let t = get3(y, m.layout.body_r(m.roles.target.unwrap()));
        println!("h {h} inputs {inputs}: centre - target at 2 s {:?}", q - t);
    }
}
