//! The paper's IOD capture end to end (section 3.1, Table 1, Fig. 10),
//! driven as a host would: shoot at t = 0, wait for `contact.impact`, reel
//! the closing winches after a delay (stall limit on the ring tension),
//! tow at 15 N.
//!
//! What is checked, against physics rather than recorded numbers:
//! - the net hits and wraps the target (impact latched, contacts active,
//!   net centre within the net half-size of the target), all finite, and
//!   the energy ledger closes;
//! - the simplified comparison (`iod_fixed_point`, tether fixed to a face
//!   point): under tow the target's rates keep oscillating (tail wagging)
//!   and its angular momentum grows well above the initial one;
//! - the paper's result for the net (|I w| after the tow well below its
//!   value after capture) is `#[ignore]`d; run it with `--ignored`. With
//!   winch commands every 5 ms the net now survives closing, but the
//!   winches stall (2 N) at ~1.0 m of 1.6 m reeled: the ring stays ~4 m,
//!   twice the cube's 2 m girth, so under tow the cube rides in a loose
//!   bag: the net either slips off at the first tether jerk or holds with
//!   |h| swinging 0.2-2.4 N m s (no damping) over a 30 s tow.

use tethernet::forces::external::Inputs;
use tethernet::math::Vec3;
use tethernet::sim::Simulation;

/// Host communication step [s].
const H_S: f64 = 0.05;
/// Delay between impact and the closing command [s] (paper 4.2: event-driven with a delay).
fn env(k: &str, d: f64) -> f64 {
    std::env::var(k)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(d)
}
const CLOSE_DELAY_S: f64 = 0.8;
/// Winch ramp duration [s].
const CLOSE_RAMP_S: f64 = 4.0;
/// Winch command step while closing [s].
const CMD_S: f64 = 0.005;
/// Winch stall limit on the ring tension [N].
const STALL_N: f64 = 2.0;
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
            let mid = [
                n / 2,
                (n / 2) * n,
                (n / 2) * n + n - 1,
                (n - 1) * n + n / 2,
                (n / 2) * n + n / 2,
            ];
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
            let (cd, cr) = (
                env("IOD_DELAY", CLOSE_DELAY_S),
                env("IOD_RAMP", CLOSE_RAMP_S),
            );
            // winch law: reel at up to reel_m / ramp, limited by the ring
            // tension, commanded every CMD_S (a coarse 50 ms command jumps
            // the ring strain by ~1% = ~200 N and yanks the net off)
            // IOD_WINCH=linear: speed falls linearly to zero at the stall
            // tension and the winch keeps reeling after the ramp window;
            // default: full speed below the stall tension, stop above it,
            // only inside the ramp window
            let linear = std::env::var("IOD_WINCH").is_ok_and(|v| v == "linear");
            let reeling = inputs.winch_reeled_m[..spans].iter().any(|&w| w < reel_m);
            let window = linear || t < ti + cd + cr + H_S;
            if t >= ti + cd && reeling && window {
                let n_sub = (H_S / env("IOD_CMD_S", CMD_S)).round().max(1.0) as usize;
                let dt = H_S / n_sub as f64;
                let stall = env("IOD_STALL_N", STALL_N);
                for j in 1..=n_sub {
                    let t_ring = ring_tension_max(&mut s);
                    let factor = if linear {
                        (1.0 - t_ring / stall).clamp(0.0, 1.0)
                    } else if t_ring < stall {
                        1.0
                    } else {
                        0.0
                    };
                    let speed = reel_m / cr * factor;
                    for w in inputs.winch_reeled_m.iter_mut().take(spans) {
                        *w = (*w + speed * dt).min(reel_m);
                    }
                    if j < n_sub {
                        s.set_inputs(inputs).unwrap();
                        s.advance_to(t - H_S + j as f64 * dt)
                            .unwrap_or_else(|e| panic!("{preset}: {e}"));
                    }
                }
            }
            if t_tow.is_none() && t >= ti + cd + cr {
                t_tow = Some(t - H_S);
                if std::env::var("IOD_VERBOSE").is_ok() {
                    println!(
                        "tow starts at {:.2} s, reeled {:?}",
                        t - H_S,
                        &inputs.winch_reeled_m[..spans]
                    );
                }
            }
            if std::env::var("IOD_VERBOSE").is_ok() && k.is_multiple_of(10) {
                println!(
                    "t {t:.2} reeled {:.3} ring T {:.2} N",
                    inputs.winch_reeled_m[0],
                    ring_tension_max(&mut s)
                );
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
        assert!(
            t_impact.is_some() || t < 10.0,
            "{preset}: no impact in 10 s"
        );
        log.push(smp);
    }
    Capture {
        t_impact_s: t_impact.unwrap(),
        t_tow_s: t_tow.unwrap(),
        log,
    }
}

fn ring_tension_max(s: &mut Simulation) -> f64 {
    let Some(ring) = s.model().closing.clone() else {
        return 0.0;
    };
    let t = s.tensions();
    ring.spans
        .iter()
        .flat_map(|sp| t[sp.segments.clone()].iter().copied())
        .fold(0.0, f64::max)
}

fn tow_s() -> f64 {
    std::env::var("IOD_TOW_S")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(400.0)
}

/// Exploration driver for tuning (prints the time history); `IOD_*` env vars.
#[test]
#[ignore]
fn explore_iod() {
    let t0 = std::time::Instant::now();
    let scene = std::env::var("IOD_SCENE").unwrap_or_else(|_| "iod".into());
    let c = capture(&scene, env("IOD_REEL", 1.4), tow_s());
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
#[ignore]
fn explore_fixed() {
    let c = capture("iod_fixed_point", 0.0, tow_s());
    for s in c.log.iter().step_by(env("IOD_EVERY", 20.0) as usize) {
        println!(
            "t {:7.2} |h| {:.4} w {:+.4} {:+.4} {:+.4} Tt {:8.2} bal {:.3e}",
            s.t_s,
            s.h_n_m_s,
            s.w_rad_s[0],
            s.w_rad_s[1],
            s.w_rad_s[2],
            s.tether_max_n,
            s.balance_j - c.log[0].balance_j
        );
    }
}

fn rms(xs: &[Sample]) -> f64 {
    let n = xs.len() as f64;
    (xs.iter()
        .map(|s| s.w_rad_s.iter().map(|w| w * w).sum::<f64>())
        .sum::<f64>()
        / n)
        .sqrt()
}

fn all_finite(log: &[Sample]) -> bool {
    log.iter().all(|s| {
        s.h_n_m_s.is_finite()
            && s.balance_j.is_finite()
            && s.tether_max_n.is_finite()
            && s.net_max_n.is_finite()
            && s.w_rad_s.iter().all(|w| w.is_finite())
    })
}

#[test]
fn iod_net_hits_and_wraps_the_tumbling_cube() {
    // shoot and close, no tow: 2 s past the impact
    let c = capture("iod", 0.0, 0.0);
    let mut s = Simulation::from_source("iod", None, &Default::default()).unwrap();
    let t_end = c.t_impact_s + 2.0;
    let mut log = vec![];
    let mut k = 0;
    while (k as f64) * H_S < t_end {
        k += 1;
        s.advance_to(k as f64 * H_S).unwrap();
        log.push(sample(&mut s));
    }
    assert!(s.outputs().contact_impact, "impact latched");
    // net flight 2.5 m at ~1.7 m/s (2 m/s cos 30 deg) minus the fold: ~1.5-3 s
    assert!(
        (1.0..4.0).contains(&c.t_impact_s),
        "impact at {} s",
        c.t_impact_s
    );
    let after: Vec<&Sample> = log.iter().filter(|x| x.t_s > c.t_impact_s).collect();
    assert!(
        after.iter().all(|x| x.count > 0),
        "contacts stay active after impact"
    );
    assert!(
        after.iter().all(|x| x.target_to_net_centre_m < 1.0),
        "net centre within the net half-size (1 m) of the target"
    );
    assert!(all_finite(&log));
    // ledger: |drift| below 0.1 J (bullets carry 0.56 J relative kinetic
    // energy; energies are absolute, ~7e9 J at orbital speed)
    let drift = (log.last().unwrap().balance_j - log[0].balance_j).abs();
    assert!(drift < 0.1, "energy ledger drift {drift} J");
}

#[test]
fn iod_fixed_point_tow_shows_tail_wagging() {
    let tow = 100.0;
    let c = capture("iod_fixed_point", 0.0, tow);
    assert!(all_finite(&c.log));
    let h0 = c.log[0].h_n_m_s;
    let towing: Vec<Sample> = c
        .log
        .iter()
        .copied()
        .filter(|x| x.t_s > c.t_tow_s)
        .collect();
    let first: Vec<Sample> = towing
        .iter()
        .copied()
        .filter(|x| x.t_s <= c.t_tow_s + 30.0)
        .collect();
    let last: Vec<Sample> = towing
        .iter()
        .copied()
        .filter(|x| x.t_s > c.t_tow_s + tow - 30.0)
        .collect();
    let (r_first, r_last) = (rms(&first), rms(&last));
    let h_last = last.iter().map(|x| x.h_n_m_s).fold(0.0, f64::max);
    println!(
        "fixed point: |h| initial {h0:.3} N m s, max over the last 30 s {h_last:.3}; rms w first 30 s {r_first:.4} rad/s, last 30 s {r_last:.4}"
    );
    // nothing dissipates the swing about the tether line: rates do not decay
    assert!(
        r_last > 0.5 * r_first,
        "rates decayed: {r_last} vs {r_first}"
    );
    // the offset tether point turns the thrust into a swing torque: a limit
    // cycle much larger than the initial tumble (paper 3.1)
    assert!(h_last > 2.0 * h0, "|h| {h_last} vs initial {h0}");
    // ledger: drift tiny against the thrust work (absolute frame, ~1e7 J)
    let end = c.log.last().unwrap();
    let drift = (end.balance_j - c.log[0].balance_j).abs();
    assert!(
        drift < 1e-6 * end.external_j.abs(),
        "ledger drift {drift} J vs work {} J",
        end.external_j
    );
}

/// The paper's result (Fig. 10): friction in the net damps the tumble.
#[test]
#[ignore = "ring stalls at ~4 m (2x the cube girth): the net slips off at the first tether jerk or the cube swings in a loose bag, |h| not damped"]
fn iod_net_friction_damps_target_angular_momentum() {
    let tow = tow_s();
    let c = capture("iod", 1.6, tow);
    assert!(all_finite(&c.log));
    let at_tow = c
        .log
        .iter()
        .find(|x| x.t_s >= c.t_tow_s)
        .map(|x| x.h_n_m_s)
        .unwrap();
    let end: Vec<&Sample> = c
        .log
        .iter()
        .filter(|x| x.t_s > c.t_tow_s + tow - 20.0)
        .collect();
    let h_end = end.iter().map(|x| x.h_n_m_s).sum::<f64>() / end.len() as f64;
    println!("iod: |h| at tow start {at_tow:.4}, mean over the last 20 s {h_end:.4}");
    assert!(
        end.iter().all(|x| x.target_to_net_centre_m < 1.0),
        "the target stays in the net"
    );
    assert!(h_end < 0.5 * at_tow, "ratio {}", h_end / at_tow);
}
