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
