//! The chaser burning propellant: the rocket equation and the propellant
//! consumed, in free space, and the energy ledger with a falling mass.

use tethernet::forces::external::Inputs;
use tethernet::math::Vec3;
use tethernet::sim::Simulation;

/// Standard gravity [m/s^2].
const G0: f64 = 9.80665;

/// A lone chaser of wet mass `wet_kg` with `propellant_kg` on board, main Isp `isp_s`.
fn chaser(wet_kg: f64, propellant_kg: f64, isp_s: f64, integrator: &str) -> Simulation {
    let text = format!(
        r#"
name = "burn"
[chaser]
mass_kg = {wet_kg}
inertia_kg_m2 = [1200.0, 900.0, 1300.0]
size_m = [2.0, 3.0, 2.0]
thrust_axis_body = [0.0, 0.0, 1.0]
[chaser.initial]
frame = "eci"
omega_body_deg_s = [0.0, 0.0, 0.5]
[chaser.propulsion]
main_isp_s = {isp_s}
rcs_isp_s = 220.0
propellant_kg = {propellant_kg}
[integrator]
{integrator}
"#
    );
    Simulation::new(&tethernet::scene::parse(&text, "burn").unwrap()).unwrap()
}

/// Burn `thrust_n` along +z for `t_s` in 1 s steps; returns the speed [m/s].
fn burn(sim: &mut Simulation, thrust_n: f64, t_s: f64) -> f64 {
    sim.set_inputs(Inputs {
        thrust_n,
        ..Default::default()
    })
    .unwrap();
    let t0 = sim.time();
    for k in 1..=(t_s.round() as usize) {
        sim.advance_to(t0 + k as f64).unwrap();
    }
    Vec3::from(sim.outputs().chaser_v_eci_m_s).norm()
}

#[test]
fn an_800_n_burn_of_1300_s_at_isp_300_uses_f_t_over_isp_g0_and_follows_tsiolkovsky() {
    // spinning about the thrust axis: the thrust stays along +z. The
    // ledger: dopri5 integrates it to its tolerance; verlet evaluates the
    // power at the half-step velocity, first order (here 1 s steps)
    for (integrator, ledger_tol) in [
        ("method = \"verlet\"", 1e-3),
        ("method = \"dopri5\"\nrtol = 1e-10", 1e-9),
    ] {
        let (wet, isp, f, t) = (1300.0, 300.0, 800.0, 1300.0);
        let mut sim = chaser(wet, 400.0, isp, integrator);
        let e0 = sim.energy().balance_j();
        let v = burn(&mut sim, f, t);
        let o = sim.outputs();
        let used = f * t / (isp * G0);
        assert!((used - 353.5).abs() < 0.05, "{used} kg");
        assert!(
            (o.chaser_propellant_used_kg / used - 1.0).abs() < 1e-12,
            "{integrator}: {} kg",
            o.chaser_propellant_used_kg
        );
        assert!((o.chaser_mass_kg - (wet - used)).abs() < 1e-9);
        let tsiolkovsky = isp * G0 * (wet / (wet - used)).ln();
        assert!(
            (v / tsiolkovsky - 1.0).abs() < 1e-6,
            "{integrator}: dv {v} m/s, Tsiolkovsky {tsiolkovsky} m/s"
        );
        // the ledger: the thrust's work and the exhaust's share of the energy
        let e = sim.energy();
        let drift = (e.balance_j() - e0).abs() / e.kinetic_j;
        assert!(
            drift < ledger_tol,
            "{integrator}: ledger drifts {drift:e} of the kinetic energy"
        );
    }
}

#[test]
fn out_of_propellant_the_thrust_stops_with_a_warning() {
    let (wet, kg, isp, f) = (1300.0, 100.0, 300.0, 800.0);
    let mut sim = chaser(wet, kg, isp, "method = \"verlet\"");
    let dry_s = kg * isp * G0 / f;
    let v = burn(&mut sim, f, 400.0);
    let w = sim.take_warnings();
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(
        w[0].contains("propellant") && w[0].contains("367 s"),
        "{}",
        w[0]
    );
    let o = sim.outputs();
    assert_eq!(o.chaser_propellant_used_kg, kg);
    assert_eq!(o.chaser_mass_kg, wet - kg);
    // the rocket equation up to the last drop, coasting after: the 1 s step
    // that empties the tank is the only one cut short
    let tsiolkovsky = isp * G0 * (wet / (wet - kg)).ln();
    assert!(
        (v / tsiolkovsky - 1.0).abs() < 2e-3,
        "{v} vs {tsiolkovsky} m/s, dry at {dry_s} s"
    );
    let coasting = burn(&mut sim, f, 10.0);
    assert_eq!(coasting, v, "no thrust without propellant");
}
