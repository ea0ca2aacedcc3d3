//! Free flight of the `deploy` net: no external force, so linear momentum is
//! conserved exactly (forces act in equal and opposite pairs) and the energy
//! ledger (kinetic + elastic + dissipated, clamp losses included) stays at
//! its initial value.

mod common;

use tethernet::diagnostics::momentum;
use tethernet::scene::Method;

fn invariants(method: Method, until: f64, energy_tol: f64, rtol: Option<f64>) {
    let ov = tethernet::scene::Overrides {
        method: Some(method),
        rtol,
        atol_m: rtol.map(|r| r * 1e-2),
        ..Default::default()
    };
    let mut sim = tethernet::sim::Simulation::from_source("deploy", None, &ov).unwrap();
    let (p0, _) = momentum(sim.model(), &sim.rigging().masses, &sim.state().y);
    let e0 = sim.energy();
    assert!(
        e0.elastic_j == 0.0 && e0.kinetic_j > 0.5,
        "folded net starts slack, bullets flying: {e0:?}"
    );
    let mut max_p_err: f64 = 0.0;
    let mut max_e_err: f64 = 0.0;
    let steps = 20;
    for k in 1..=steps {
        sim.advance_to(until * k as f64 / steps as f64).unwrap();
        let (p, _) = momentum(sim.model(), &sim.rigging().masses, &sim.state().y);
        max_p_err = max_p_err.max((p - p0).norm() / p0.norm());
        let e = sim.energy();
        max_e_err = max_e_err.max((e.balance_j() - e0.balance_j()).abs() / e0.balance_j());
    }
    let e = sim.energy();
    assert!(
        e.dissipated_j > 0.01 * e0.kinetic_j,
        "threads went taut and dissipated: {e:?}"
    );
    assert!(
        max_p_err < 1e-12,
        "{method:?}: linear momentum drift {max_p_err:e} relative"
    );
    assert!(
        max_e_err < energy_tol,
        "{method:?}: energy ledger off by {max_e_err:e} relative"
    );
}

#[test]
fn deploy_conserves_momentum_and_closes_the_ledger_dopri5() {
    invariants(Method::Dopri5, 0.6, 1e-6, Some(1e-10));
}

#[test]
fn deploy_conserves_momentum_verlet() {
    // Leapfrog conserves a shadow energy, not E: near its stability bound
    // (h omega ~ 1) the elastic/kinetic split is off by O((h omega)^2), ~5%
    // here; only a gross ledger error (> 10%) fails.
    invariants(Method::Verlet, 0.6, 0.1, None);
}
