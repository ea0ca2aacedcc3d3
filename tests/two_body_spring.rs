//! Two rigid bodies on one massless-ish thread: while taut, the stretch is
//! a sine of angular frequency sqrt(k (m1 + m2) / (m1 m2)) and amplitude
//! v_rel / omega; it lasts exactly half a period before the thread slackens.

mod common;

const E: f64 = 32e9; // Pa
const D: f64 = 0.003; // m
const L: f64 = 10.0; // m
const RHO: f64 = 1390.0; // kg/m^3

fn run(integrator: &str) {
    let (m1, m2) = (200.0, 300.0); // kg
    let v_rel = 0.01; // m/s, bodies separating
    let extra = format!("v_m_s = [0.0, 0.0, {v_rel}]");
    let mut sim = common::sim(&common::two_bodies(m1, m2, L, 1, &extra, integrator));
    let area = std::f64::consts::PI * D * D / 4.0;
    let k = E * area / L;
    // half the thread mass lumps onto each body
    let half = 0.5 * RHO * area * L;
    let (m1, m2) = (m1 + half, m2 + half);
    let omega = (k * (m1 + m2) / (m1 * m2)).sqrt();
    let half_period = std::f64::consts::PI / omega;

    let dt = half_period / 2000.0;
    let mut prev = (0.0, 0.0);
    let mut slack_at = None;
    let mut max_stretch: f64 = 0.0;
    for n in 1..=2200 {
        let t = n as f64 * dt;
        sim.advance_to(t).unwrap();
        let stretch = sim.outputs().rel_distance_m - L;
        max_stretch = max_stretch.max(stretch);
        if prev.1 > 0.0 && stretch <= 0.0 {
            // linear interpolation of the zero crossing
            slack_at = Some(prev.0 + dt * prev.1 / (prev.1 - stretch));
            break;
        }
        prev = (t, stretch);
    }
    let slack_at = slack_at.expect("the thread must slacken after half a period");
    let measured = std::f64::consts::PI / slack_at;
    assert!(
        (measured / omega - 1.0).abs() < 1e-3,
        "{integrator}: omega measured {measured} rad/s, expected {omega} rad/s"
    );
    let amp = v_rel / omega;
    assert!(
        (max_stretch / amp - 1.0).abs() < 1e-3,
        "{integrator}: amplitude {max_stretch} m, expected {amp} m"
    );
}

#[test]
fn two_bodies_oscillate_at_the_reduced_mass_frequency_verlet() {
    run("method = \"verlet\"");
}

#[test]
fn two_bodies_oscillate_at_the_reduced_mass_frequency_dopri5() {
    run("method = \"dopri5\"\nrtol = 1e-10\natol_m = 1e-12");
}
