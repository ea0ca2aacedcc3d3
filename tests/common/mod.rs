//! Small scene builders shared by the physics tests.
#![allow(dead_code)]

use tethernet::scene;
use tethernet::sim::Simulation;

/// Build a simulation from inline TOML.
pub fn sim(toml: &str) -> Simulation {
    let sc = scene::parse(toml, "test").unwrap_or_else(|e| panic!("scene: {e}"));
    Simulation::new(&sc).unwrap_or_else(|e| panic!("build: {e}"))
}

/// A preset with an integrator override.
pub fn preset(name: &str, method: Option<scene::Method>) -> Simulation {
    let ov = scene::Overrides {
        method,
        ..Default::default()
    };
    Simulation::from_source(name, None, &ov).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// Two free-space boxes on a tether along z: `chaser` at z = `gap`, target at 0.
pub fn two_bodies(
    m1: f64,
    m2: f64,
    length: f64,
    segments: usize,
    extra: &str,
    integrator: &str,
) -> String {
    format!(
        r#"
name = "two-bodies"
[chaser]
mass_kg = {m1}
inertia_kg_m2 = [10.0, 10.0, 10.0]
size_m = [1.0, 1.0, 1.0]
[chaser.initial]
frame = "eci"
r_m = [0.0, 0.0, {length}]
{extra}
[target]
mass_kg = {m2}
inertia_kg_m2 = [10.0, 10.0, 10.0]
size_m = [1.0, 1.0, 1.0]
[target.initial]
frame = "eci"
[tether]
length_m = {length}
segments = {segments}
diameter_m = 0.003
youngs_modulus_pa = 32e9
density_kg_m3 = 1390.0
damping_n_s_m = 0.0
[integrator]
{integrator}
"#
    )
}

/// Hunt-Crossley rebound ratio of the exact first integral, by bisection:
/// u du / (1 + a u) = -(k/m) x^1.5 dx integrates to zero over a bounce, so
/// the rebound speed e v solves G(v) = G(-e v), G(u) = u/a - ln(1 + a u)/a^2
/// with a = 1.5 alpha, independent of k and m.
pub fn hunt_crossley_restitution(alpha: f64, v: f64) -> f64 {
    let a = 1.5 * alpha;
    let g = |u: f64| u / a - (1.0 + a * u).ln() / (a * a);
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..200 {
        let e = 0.5 * (lo + hi);
        // G(-e v) grows with e; G(v) is the target
        if g(-e * v) > g(v) {
            hi = e;
        } else {
            lo = e;
        }
    }
    0.5 * (lo + hi)
}

/// The rebound ratios of `bounce(alpha, v)` at `speeds` against
/// [`hunt_crossley_restitution`] (to 2e-4), and the slope of 1 - e against
/// v within `slope_tol` (relative) of alpha (paper eq. 8).
pub fn assert_restitution_law(
    bounce: impl Fn(f64, f64) -> f64,
    alpha: f64,
    speeds: &[f64],
    slope_tol: f64,
) {
    let (mut sxy, mut sxx) = (0.0, 0.0);
    for &v in speeds {
        let e = bounce(alpha, v);
        let ex = hunt_crossley_restitution(alpha, v);
        assert!(
            (e - ex).abs() < 2e-4,
            "v = {v} m/s: e = {e}, first integral gives {ex}"
        );
        sxy += v * (1.0 - e);
        sxx += v * v;
    }
    let slope = sxy / sxx;
    assert!(
        (slope - alpha).abs() < slope_tol * alpha,
        "fitted slope of 1 - e vs v is {slope} s/m, alpha = {alpha} s/m"
    );
}
