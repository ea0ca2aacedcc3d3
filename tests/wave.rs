//! Longitudinal wave: a tension step applied at one end of a long straight
//! tether travels at c = sqrt(E / rho) and reaches the other end after L / c.

mod common;

#[test]
fn tension_front_arrives_after_length_over_wave_speed() {
    let (e, rho, l): (f64, f64, f64) = (32e9, 1390.0, 100.0);
    let segments = 200;
    // a very light chaser pulled by a thrust step puts the step tension on
    // the near end within m / (A sqrt(E rho)) ~ 2e-4 s; the target is heavy
    let thrust = 100.0; // N
    let mut sim = common::sim(&common::two_bodies(
        0.01,
        1e6,
        l,
        segments,
        "",
        "method = \"verlet\"",
    ));
    sim.set_inputs(tethernet::forces::external::Inputs {
        thrust_n: thrust,
        ..Default::default()
    })
    .unwrap();
    let c = (e / rho).sqrt();
    let expected = l / c;
    let t_step = thrust;
    let last = sim.model().roles.tether.end - 1;
    let first = sim.model().roles.tether.start;
    assert!(
        sim.model().rigging.segments.j[last] as usize >= sim.model().n_nodes(),
        "last segment ends on the target"
    );
    let dt = expected / 400.0;
    let mut arrival = None;
    let mut near_end = 0.0f64;
    for n in 1..=800 {
        sim.advance_to(n as f64 * dt).unwrap();
        let tens = sim.tensions();
        near_end = near_end.max(tens[first]);
        if tens[last] >= 0.5 * t_step {
            arrival = Some(n as f64 * dt);
            break;
        }
    }
    let arrival = arrival.expect("the front must reach the far end");
    // discretisation smears the front over a few segments: allow 3 segment transits
    let tol = 3.0 * (l / segments as f64) / c;
    assert!(
        (arrival - expected).abs() < tol,
        "front arrived at {arrival} s, expected {expected} s +- {tol} s"
    );
    assert!(
        (near_end / t_step - 1.0).abs() < 0.2,
        "step tension {near_end} N, impedance predicts {t_step} N"
    );
}
