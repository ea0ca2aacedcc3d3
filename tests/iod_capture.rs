//! The paper's IOD capture end to end (section 3.1, Table 1, Fig. 10),
//! driven as a host would: shoot at t = 0, wait for `contact.impact`, after
//! a delay reel the closing winches at constant speed, each stalling while
//! the ring pulls harder than its stall tension, and tow at 15 N once the
//! ring is closed. Commands every 0.05 s: the winches ramp through each
//! communication step.
//!
//! What is checked, against physics rather than recorded numbers:
//! - the net hits and wraps the target (impact latched, contacts active,
//!   net centre within the net half-size of the target), all finite, and
//!   the energy ledger closes;
//! - the paper's result: through 400 s of towing the closed net holds the
//!   cube, the tether carries the rigid two-body share of the thrust, and
//!   friction damps the target's angular momentum across the tow line (the
//!   tumble and the whiplash of the first tether jerks) to a small fraction
//!   of its peak after capture. Spin about the tow line is not damped: a
//!   tension-only tether and net have no torsional stiffness, so nothing in
//!   the model (nor in the paper's) can take it out;
//! - the simplified comparison (`iod_fixed_point`, tether fixed to a face
//!   point): under tow the target's rates keep oscillating (tail wagging)
//!   and its angular momentum grows well above the initial one.

use tethernet::forces::external::Inputs;
use tethernet::math::Vec3;
use tethernet::sim::Simulation;

/// Host communication step [s].
const H_S: f64 = 0.05;
/// Delay between impact and the closing command [s] (paper 4.2: event-driven with a delay).
const CLOSE_DELAY_S: f64 = 0.8;
/// Winch reeling speed [m/s].
const WINCH_M_S: f64 = 0.4;
/// Winch stall tension [N]: a winch stops while the ring pulls harder.
const STALL_N: f64 = 2.0;
/// Reeled length that closes the ring [m]: 80% of each 2 m span, so the
/// 8 m mouth cinches to 1.6 m, under the cube's 2 m girth.
const REEL_M: f64 = 1.6;
/// Longest closing before the tow starts anyway [s].
const CLOSE_MAX_S: f64 = 15.0;
/// Thrust [N] (Table 1).
const THRUST_N: f64 = 15.0;

fn env(k: &str, d: f64) -> f64 {
    std::env::var(k)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(d)
}

#[derive(Debug, Clone, Copy)]
struct Sample {
    t_s: f64,
    h_n_m_s: f64,
    /// Target angular momentum along the tow line (target to chaser) [N m s].
    h_axial_n_m_s: f64,
    /// Its part across the tow line [N m s].
    h_cross_n_m_s: f64,
    w_rad_s: [f64; 3],
    tether_max_n: f64,
    /// Tether tension at the chaser [N].
    tether_chaser_n: f64,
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
    let h = Vec3::from(o.target_h_body_n_m_s);
    // tow line in target body axes
    let c = tethernet::math::rotation_from(y, lay.body_q(t));
    let r_c = get3(y, lay.body_r(m.roles.chaser.unwrap()));
    let u = (c * (r_c - r_t)).normalize();
    let h_axial = h.dot(&u);
    let h_cross = (h - h_axial * u).norm();
    // the FMU outputs of the same split
    assert!((o.target_h_tow_axial_n_m_s - h_axial).abs() <= 1e-12 * h.norm().max(1.0));
    assert!((o.target_h_tow_cross_n_m_s - h_cross).abs() <= 1e-12 * h.norm().max(1.0));
    Sample {
        t_s: s.time(),
        h_n_m_s: h.norm(),
        h_axial_n_m_s: h_axial,
        h_cross_n_m_s: h_cross,
        w_rad_s: o.target_omega_body_rad_s,
        tether_max_n: o.tether_tension_max_n,
        tether_chaser_n: o.tether_tension_n,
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
    /// Reeled length of every span when the tow started [m].
    reeled_m: Vec<f64>,
    log: Vec<Sample>,
    /// Factorizations of the implicit scheme over the run.
    factorizations: u64,
}

/// Shoot, wait for impact, close after a delay, tow for `tow_s`.
fn capture(preset: &str, reel_m: f64, tow_s: f64) -> Capture {
    capture_with(preset, reel_m, tow_s, method_from_env(), None)
}

/// The scene's integrator, or for exploration IOD_METHOD=implicit|rk4|dopri5
/// and IOD_STEP_S.
fn method_from_env() -> tethernet::scene::Overrides {
    let mut ov = tethernet::scene::Overrides::default();
    if let Ok(m) = std::env::var("IOD_METHOD") {
        ov.method = Some(match m.as_str() {
            "implicit" => tethernet::scene::Method::Implicit,
            "rk4" => tethernet::scene::Method::Rk4,
            "dopri5" => tethernet::scene::Method::Dopri5,
            _ => tethernet::scene::Method::Verlet,
        });
        ov.step_s = std::env::var("IOD_STEP_S")
            .ok()
            .and_then(|v| v.parse().ok());
    }
    ov
}

/// The integrator a host switches to when the tow begins, and its step.
type TowIntegrator = Option<(tethernet::scene::Method, Option<f64>)>;

/// [`capture`] under the integrator overrides `ov`, switching to `tow` (if
/// any) when the tow begins.
fn capture_with(
    preset: &str,
    reel_m: f64,
    tow_s: f64,
    ov: tethernet::scene::Overrides,
    tow: TowIntegrator,
) -> Capture {
    let mut s = Simulation::from_source(preset, None, &ov).unwrap();
    let spans = s.model().closing.as_ref().map_or(0, |r| r.spans.len());
    let mut log = vec![sample(&mut s)];
    let mut inputs = Inputs {
        winch_reeled_m: vec![0.0; spans],
        ..Default::default()
    };
    let mut t_impact = if spans == 0 { Some(0.0) } else { None };
    let mut t_tow = None;
    let (delay, speed, stall) = (
        env("IOD_DELAY", CLOSE_DELAY_S),
        env("IOD_WINCH_M_S", WINCH_M_S),
        env("IOD_STALL_N", STALL_N),
    );
    let mut k = 0usize;
    loop {
        k += 1;
        let t = k as f64 * H_S;
        if let Some(ti) = t_impact {
            let winches = &mut inputs.winch_reeled_m[..spans];
            if t_tow.is_none() && t >= ti + delay {
                // the winch law: full speed below the stall tension
                if s.outputs().closing_tension_max_n < stall {
                    for w in winches.iter_mut() {
                        *w = (*w + speed * H_S).min(reel_m);
                    }
                }
                let closed = winches.iter().all(|&w| w >= reel_m);
                if closed || t >= ti + delay + CLOSE_MAX_S {
                    t_tow = Some(t - H_S);
                    if let Some((method, step_s)) = tow {
                        s.set_integrator(method, step_s).unwrap();
                    }
                }
            }
            if let Some(tt) = t_tow {
                if t - tt > tow_s + 1e-9 {
                    break;
                }
                inputs.thrust_n = THRUST_N;
            }
        }
        s.set_inputs(inputs.clone()).unwrap();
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
        reeled_m: s.state().closing_reeled_m.clone(),
        log,
        factorizations: s.state().work.factorizations,
    }
}

fn tow_s() -> f64 {
    env("IOD_TOW_S", 400.0)
}

/// Exploration driver for tuning (prints the time history); `IOD_*` env vars.
#[test]
#[ignore]
fn explore_iod() {
    let t0 = std::time::Instant::now();
    let scene = std::env::var("IOD_SCENE").unwrap_or_else(|_| "iod".into());
    let c = capture(&scene, env("IOD_REEL", REEL_M), tow_s());
    println!(
        "{scene}: impact {:.2} s, tow from {:.2} s, reeled {:?}, wall {:.1} s",
        c.t_impact_s,
        c.t_tow_s,
        c.reeled_m,
        t0.elapsed().as_secs_f64()
    );
    for s in c.log.iter().step_by(env("IOD_EVERY", 20.0) as usize) {
        println!(
            "t {:7.2} |h| {:.4} axial {:+.4} cross {:.4} w {:+.4} {:+.4} {:+.4} Tt {:8.2} Tn {:8.2} n {:3} d {:.3} bal {:.3e} ext {:.3e} wall {:.1}",
            s.t_s,
            s.h_n_m_s,
            s.h_axial_n_m_s,
            s.h_cross_n_m_s,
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

/// The ledger's drift is tiny against the thrust work (absolute frame, ~1e7 J).
fn assert_ledger_closes_against_the_thrust_work(c: &Capture) {
    let end = c.log.last().unwrap();
    let drift = (end.balance_j - c.log[0].balance_j).abs();
    eprintln!("ledger drift {drift:.3} J, work {:.4e} J", end.external_j);
    assert!(
        drift < 1e-6 * end.external_j.abs(),
        "ledger drift {drift} J vs work {} J",
        end.external_j
    );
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
    assert_ledger_closes_against_the_thrust_work(&c);
}

/// The paper's result (section 3.1, Figs. 8-10): the closed net holds the
/// cube through 400 s of towing and friction damps its tumble.
#[test]
fn iod_closed_net_holds_the_cube_and_friction_damps_its_tumble() {
    let tow = tow_s();
    assert_closed_net_holds_and_friction_damps(&capture("iod", REEL_M, tow), tow);
}

/// The same result when the host switches to the linearly implicit scheme
/// at 3 ms steps (85 times verlet's) for the tow:
/// the same assertions, ledger included.
#[test]
fn iod_result_holds_with_the_tow_under_the_implicit_scheme_at_3_ms_steps() {
    let tow = tow_s();
    let step_s = 3e-3;
    let implicit = Some((tethernet::scene::Method::Implicit, Some(step_s)));
    let c = capture_with("iod", REEL_M, tow, Default::default(), implicit);
    assert_closed_net_holds_and_friction_damps(&c, tow);
    // about one factorization a step (1.02): lightly loaded threads of the
    // wrap do not snap taut and slack every other step (1.45 when they do,
    // without the near-taut blocks of src/step/jacobian.rs)
    let per_step = c.factorizations as f64 / (tow / step_s);
    println!("factorizations per tow step {per_step:.3}");
    assert!(per_step < 1.3, "{per_step} factorizations per tow step");
}

fn assert_closed_net_holds_and_friction_damps(c: &Capture, tow: f64) {
    assert!(all_finite(&c.log));
    assert!(
        c.reeled_m.iter().all(|&r| r == REEL_M),
        "the ring closed: {:?}",
        c.reeled_m
    );
    let towing: Vec<&Sample> = c.log.iter().filter(|x| x.t_s > c.t_tow_s).collect();
    let window = |a: f64, b: f64| -> Vec<&Sample> {
        towing
            .iter()
            .copied()
            .filter(|x| x.t_s > c.t_tow_s + a && x.t_s <= c.t_tow_s + b)
            .collect()
    };
    let mean = |xs: &[&Sample], f: fn(&Sample) -> f64| {
        xs.iter().map(|x| f(x)).sum::<f64>() / xs.len() as f64
    };
    let early = window(0.0, 60.0);
    let last = window(tow - 20.0, tow);
    let last100 = window(tow - 100.0, tow);
    let h_peak = early.iter().map(|x| x.h_n_m_s).fold(0.0, f64::max);
    let cross_peak = early.iter().map(|x| x.h_cross_n_m_s).fold(0.0, f64::max);
    let (h_end, cross_end) = (mean(&last, |x| x.h_n_m_s), mean(&last, |x| x.h_cross_n_m_s));
    let at_tow = towing[0];
    println!(
        "iod: impact {:.2} s, tow from {:.2} s; |h| at tow start {:.4}, peak {h_peak:.4}, \
         last 20 s {h_end:.4} N m s (ratio {:.3}); across the tow line: at tow start {:.4}, \
         peak {cross_peak:.4}, last 20 s {cross_end:.4} (ratio {:.4}); along it {:+.4} -> {:+.4}",
        c.t_impact_s,
        c.t_tow_s,
        at_tow.h_n_m_s,
        h_end / h_peak,
        at_tow.h_cross_n_m_s,
        cross_end / cross_peak,
        at_tow.h_axial_n_m_s,
        mean(&last, |x| x.h_axial_n_m_s),
    );
    // the net holds: contacts all along the tow, the cube stays in the bag
    let touching = towing.iter().filter(|x| x.count > 0).count();
    assert!(
        touching as f64 >= 0.95 * towing.len() as f64,
        "contacts in {touching} of {} samples",
        towing.len()
    );
    assert!(
        towing.iter().all(|x| x.target_to_net_centre_m < 1.5),
        "the target stays in the net"
    );
    // quasi-static pull of two rigid bodies: the tether passes on the thrust
    // share of everything behind the chaser, F (M - m_c) / M
    let sim = Simulation::from_source("iod", None, &Default::default()).unwrap();
    let m = sim.model();
    // at zero reel-in: reeling moves ring mass between the net's particles,
    // never onto the chaser, and keeps the total
    let m_c = m.rigging.masses.body_kg[m.roles.chaser.unwrap()];
    let expected = THRUST_N * (m.rigging.masses.total_kg() - m_c) / m.rigging.masses.total_kg();
    let pulled = mean(&last100, |x| x.tether_chaser_n);
    println!("tether tension over the last 100 s {pulled:.3} N, two-body pull {expected:.3} N");
    assert!(
        (pulled - expected).abs() < 0.05 * expected,
        "tether {pulled} N vs {expected} N"
    );
    // friction damps the tumble across the tow line (the whiplash included)
    assert!(
        cross_end < 0.1 * cross_peak,
        "across the tow line: {cross_end} vs peak {cross_peak}"
    );
    assert!(h_end < 0.3 * h_peak, "|h| {h_end} vs peak {h_peak}");
    assert_ledger_closes_against_the_thrust_work(c);
}
