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

#[test]
fn a_torque_spins_a_chaser_up_faster_as_its_inertia_falls_with_its_mass() {
    // I = I_wet m / m_wet: under a constant torque tau about the spin
    // (and thrust) axis, dw/dt = tau m_wet / (I_wet m(t)) with
    // m(t) = m_wet - m_dot t, so w(T) = w0 + tau m_wet / (I_wet m_dot)
    // ln(m_wet / m(T)); a constant inertia would give w0 + tau T / I_wet
    let (wet, isp, f, t, tau, i_z) = (1300.0, 300.0, 800.0, 600.0, 2.0, 1300.0);
    let mut sim = chaser(wet, 400.0, isp, "method = \"dopri5\"\nrtol = 1e-12");
    let w0 = sim.outputs().chaser_omega_body_rad_s[2];
    sim.set_inputs(Inputs {
        thrust_n: f,
        control_torque_body_n_m: Vec3::new(0.0, 0.0, tau),
        ..Default::default()
    })
    .unwrap();
    for k in 1..=60 {
        sim.advance_to(t * k as f64 / 60.0).unwrap();
    }
    let o = sim.outputs();
    let m_dot = f / (isp * G0);
    let m_end = wet - m_dot * t;
    assert!((o.chaser_mass_kg - m_end).abs() < 1e-9);
    let want = w0 + tau * wet / (i_z * m_dot) * (wet / m_end).ln();
    let constant_inertia = w0 + tau * t / i_z;
    let w = o.chaser_omega_body_rad_s;
    assert!((w[2] / want - 1.0).abs() < 1e-9, "{} vs {want} rad/s", w[2]);
    assert!(
        (w[2] - constant_inertia).abs() > 1e-3 * w[2],
        "the scaling shows"
    );
    assert!(w[0].abs() < 1e-12 && w[1].abs() < 1e-12);
}

#[test]
fn the_ledger_closes_through_a_burn_in_orbit() {
    // the deorbit burn under dopri5: gravity, J2, gradient, drag, srp and a
    // falling mass. The exhaust takes (m_dot / m) of the chaser's energy,
    // some 7e6 W at -3e10 J: left out, the books would miss by 1e7 J
    let text = tethernet::scene::PRESETS
        .iter()
        .find(|(n, _)| *n == "deorbit")
        .unwrap()
        .1
        .replace(
            "method = \"verlet\"",
            "method = \"dopri5\"\nrtol = 1e-10\natol_m = 1e-9",
        );
    assert!(text.contains("dopri5"));
    let mut sim = Simulation::new(&tethernet::scene::parse(&text, "deorbit").unwrap()).unwrap();
    let e0 = sim.energy().balance_j();
    burn(&mut sim, 800.0, 2.0);
    let e = sim.energy();
    let drift = (e.balance_j() - e0).abs();
    eprintln!(
        "external work {:.4e} J, environment {:.3e} J, ledger drift {drift:.3e} J",
        e.external_work_j, e.environment_work_j
    );
    assert!(e.external_work_j.abs() > 1e6);
    assert!(drift < 1e-9 * e.external_work_j.abs(), "{drift} J");
}
