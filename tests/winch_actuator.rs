//! Physical closing winches (`[net.closing.winch]`): the input is a
//! setpoint the winch follows at its top speed, through its lag, and not
//! inward while the thread at its drum pulls at the stall tension. The law
//! against its definition, and in the deploy preset with a ring: a
//! full-length command in one step moves the ring as the same command
//! ramped at the winch's speed does, and a stalling winch stops.

mod common;

use tethernet::model::{ClosingRing, WinchActuator};
use tethernet::sim::Simulation;

const DEPLOY: &str = include_str!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/src/scene/presets/deploy.toml"
));

/// The deploy net with a 2 mm ring and physical winches.
fn scene(winch: &str) -> String {
    format!("{DEPLOY}\n[net.closing]\ndiameter_m = 0.002\n[net.closing.winch]\n{winch}\n")
}

fn command(sim: &mut Simulation, s: f64) {
    let mut i = sim.inputs().clone();
    i.winch_reeled_m = vec![s; 4];
    sim.set_inputs(i).unwrap();
}

fn ring(sim: &Simulation) -> ClosingRing {
    sim.model().closing.clone().expect("a ring")
}

#[test]
fn the_law_limits_the_speed_lags_and_stalls_inward_only() {
    let sim = common::sim(&scene("max_speed_m_s = 0.5"));
    let ring = ring(&sim);
    let act = WinchActuator {
        max_speed_m_s: 0.5,
        max_tension_n: 10.0,
        time_constant_s: 0.0,
    };
    let dt = 0.01;
    // far setpoints: top speed either way; near ones: reached
    let (s, stalled) = tethernet::winch::follow(
        &act,
        &ring,
        &[0.5; 4],
        &[1.5, 0.0, 0.502, 0.5],
        &[0.0; 4],
        dt,
    );
    assert_eq!(s, vec![0.505, 0.495, 0.502, 0.5]);
    assert_eq!(stalled, vec![false; 4]);
    // at the stall tension: no reeling in, paying out still allowed
    let (s, stalled) = tethernet::winch::follow(
        &act,
        &ring,
        &[0.5; 4],
        &[1.5, 0.0, 1.5, 1.5],
        &[10.0, 10.0, 9.99, 50.0],
        dt,
    );
    assert_eq!(s, vec![0.5, 0.495, 0.505, 0.5]);
    assert_eq!(stalled, vec![true, false, false, true]);
    // a lag of tau: the gap closes by 1 - exp(-dt / tau) per dt, under the top speed
    let lagged = WinchActuator {
        time_constant_s: 0.2,
        ..act
    };
    let (s, _) = tethernet::winch::follow(&lagged, &ring, &[0.5; 4], &[0.6; 4], &[0.0; 4], dt);
    let expect = 0.5 + 0.1 * (1.0 - (-dt / 0.2f64).exp());
    assert!((s[0] - expect).abs() < 1e-15, "{} vs {expect}", s[0]);
    // beyond the stored thread: clamped as a command is
    let (s, _) = tethernet::winch::follow(
        &act,
        &ring,
        &[ring.max_reel_m(0); 4],
        &[99.0; 4],
        &[0.0; 4],
        dt,
    );
    assert_eq!(s[0], ring.max_reel_m(0));
}

#[test]
fn a_full_length_command_moves_the_ring_as_the_same_command_ramped_at_the_winch_speed() {
    let v = 0.5;
    let mut once = common::sim(&scene(&format!("max_speed_m_s = {v}")));
    let mut ramped = common::sim(&scene(&format!("max_speed_m_s = {v}")));
    for s in [&mut once, &mut ramped] {
        s.advance_to(0.3).unwrap();
    }
    let (h, full) = (0.01, 1.6);
    command(&mut once, full);
    for k in 1..=10 {
        let t = 0.3 + h * k as f64;
        once.advance_to(t).unwrap();
        command(&mut ramped, v * h * k as f64);
        ramped.advance_to(t).unwrap();
    }
    let (a, b) = (
        once.state().closing_reeled_m.clone(),
        ramped.state().closing_reeled_m.clone(),
    );
    for (x, y) in a.iter().zip(&b) {
        assert!(
            (x - 0.05).abs() < 1e-12 && (x - y).abs() < 1e-12,
            "{a:?} vs {b:?}"
        );
    }
    let lay = once.model().layout;
    let worst = (0..once.model().n_nodes())
        .flat_map(|i| (0..3).map(move |c| lay.node_r(i) + c))
        .map(|k| (once.state().y[k] - ramped.state().y[k]).abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-9, "knots differ by {worst} m");
    assert_eq!(once.outputs().winch_reeled_actual_m, a);
}

#[test]
fn a_winch_stops_reeling_in_at_its_stall_tension() {
    // reeled hard at 2 m/s while the net deploys, the ring's drum segments
    // jerk past 5 N now and then: the winches stop for those chunks
    let mut free = common::sim(&scene("max_speed_m_s = 2.0"));
    let mut stalling = common::sim(&scene("max_speed_m_s = 2.0\nmax_tension_n = 5.0"));
    let mut stalls = 0;
    for s in [&mut free, &mut stalling] {
        command(s, 1.6);
    }
    for k in 1..=40 {
        let t = 0.01 * k as f64;
        free.advance_to(t).unwrap();
        stalling.advance_to(t).unwrap();
        stalls += (0..4).filter(|&b| stalling.winch_stalled(b)).count();
        assert!((0..4).all(|b| !free.winch_stalled(b)));
    }
    let (f, s) = (
        &free.state().closing_reeled_m,
        &stalling.state().closing_reeled_m,
    );
    eprintln!(
        "after 0.4 s: reeled {f:?} without a stall tension, {s:?} with 5 N; {stalls} winch-steps stalled"
    );
    assert!(stalls > 0, "no winch stalled");
    assert!(s.iter().zip(f).all(|(a, b)| a < b), "{s:?} vs {f:?}");
}

const IOD: &str = include_str!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/src/scene/presets/iod.toml"
));

#[test]
fn the_iod_capture_holds_with_physical_winches_commanded_once() {
    // the host law "at impact + 0.5 s command 1.9 m on every winch, once":
    // winches of 0.4 m/s that stall at 2 N (the IOD host law's figures)
    // close the ring; then 15 N of tow for 100 s
    let text = IOD.replacen(
        "[net.initial]",
        "[net.closing.winch]\nmax_speed_m_s = 0.4\nmax_tension_n = 2.0\n[net.initial]",
        1,
    );
    assert_ne!(text, IOD);
    let mut s = common::sim(&text);
    let h = 0.05;
    let (mut t_impact, mut t_tow, mut k) = (None, None, 0usize);
    let (mut held, mut samples, mut stalled) = (0usize, 0usize, 0usize);
    loop {
        k += 1;
        let t = k as f64 * h;
        let mut inputs = s.inputs().clone();
        if let Some(ti) = t_impact {
            if t >= ti + 0.5 && inputs.winch_reeled_m.is_empty() {
                inputs.winch_reeled_m = vec![1.9; 4];
            }
            let reeled = s.state().closing_reeled_m.clone();
            if t_tow.is_none() && (reeled.iter().all(|&r| r >= 1.9 - 1e-12) || t > ti + 15.0) {
                t_tow = Some(t);
            }
        }
        if let Some(tt) = t_tow {
            if t - tt > 100.0 {
                break;
            }
            inputs.thrust_n = 15.0;
        }
        s.set_inputs(inputs).unwrap();
        s.advance_to(t).unwrap();
        stalled += (0..4).filter(|&b| s.winch_stalled(b)).count();
        let o = s.outputs();
        if t_impact.is_none() && o.contact_impact {
            t_impact = Some(t);
        }
        assert!(t_impact.is_some() || t < 10.0, "no impact in 10 s");
        if t_tow.is_some() {
            samples += 1;
            held += (o.contact_count > 0) as usize;
        }
    }
    let share = held as f64 / samples as f64;
    let reeled = s.state().closing_reeled_m.clone();
    eprintln!(
        "impact at {:?} s, tow from {:?} s, reeled {reeled:?}, {stalled} winch-steps stalled, contact in {:.1}% of the tow samples",
        t_impact,
        t_tow,
        100.0 * share
    );
    assert!(share > 0.9, "contact in {share} of the tow");
}
