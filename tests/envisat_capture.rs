//! The full-scale capture of section 3.2 (`envisat`): the 55 x 55 m net
//! with 3,136 knots shot at the tumbling Envisat-like target, the ring
//! closed after impact and a short tow. The state stays finite throughout,
//! the energy ledger closes through the shot and the closing within 15% of
//! the energy that went through the net (dissipated plus winch work;
//! measured 9-12% as the trajectory changes: leapfrog at its stability bound conserves a shadow energy,
//! the deploy test allows 10% of the shot's; half the step cuts the drift
//! 2.6 times), and the closed net stays on the target through the tow.

use tethernet::forces::external::Inputs;
use tethernet::sim::Simulation;

/// Communication step of the host law \[s\].
const H_S: f64 = 0.5;
/// Closing delay after impact \[s\] (assumption: the net wraps a 4 m body).
const CLOSE_DELAY_S: f64 = 2.0;
/// Winch speed \[m/s\] and reel-in per 55 m span \[m\] (mouth 220 m -> 100 m).
const WINCH_M_S: f64 = 3.0;
const REEL_M: f64 = 30.0;
/// Tow thrust \[N\] and time \[s\].
const THRUST_N: f64 = 20.0;
const TOW_S: f64 = 5.0;

#[test]
fn the_full_scale_capture_stays_finite_closes_its_books_and_holds_the_target() {
    let mut s = Simulation::from_source("envisat", None, &Default::default()).unwrap();
    let e0 = s.outputs().energy.balance_j();
    let spans = s.model().winches();
    let mut inputs = Inputs {
        winch_reeled_m: vec![0.0; spans],
        ..Default::default()
    };
    let (mut t_impact, mut t_tow, mut closed) = (None, None, None);
    let mut tow_contact = vec![];
    let started = std::time::Instant::now();
    for k in 1.. {
        let t = k as f64 * H_S;
        if let Some(ti) = t_impact
            && t >= ti + CLOSE_DELAY_S
        {
            for w in inputs.winch_reeled_m.iter_mut() {
                *w = (*w + WINCH_M_S * H_S).min(REEL_M);
            }
            if t_tow.is_none() && inputs.winch_reeled_m.iter().all(|&w| w >= REEL_M) {
                t_tow = Some(t);
                closed = Some(s.outputs().energy);
            }
        }
        if t_tow.is_some() {
            inputs.thrust_n = THRUST_N;
        }
        s.set_inputs(inputs.clone()).unwrap();
        s.advance_to(t).unwrap_or_else(|e| panic!("t = {t} s: {e}"));
        let o = s.outputs();
        assert!(o.energy.balance_j().is_finite() && o.rel_distance_m.is_finite());
        if t_impact.is_none() && o.contact_impact {
            t_impact = Some(t);
        }
        assert!(t_impact.is_some() || t < 60.0, "no impact in 60 s");
        if t_tow.is_some() {
            tow_contact.push(o.contact_count);
        }
        if t_tow.is_some_and(|tt| t >= tt + TOW_S) {
            break;
        }
    }
    let e = closed.expect("the ring closed");
    let drift = (e.balance_j() - e0).abs();
    let through = e.dissipated_j + e.external_work_j.abs();
    println!(
        "envisat: impact {:.2} s, ring closed at {:.2} s, {:.1} s simulated in {:.1} s wall; \
         ledger drift at closing {drift:.3} J of {through:.3} J through the net \
         ({:.3} J dissipated, {:.3} J winch work); contacts while towing {tow_contact:?}",
        t_impact.unwrap(),
        t_tow.unwrap(),
        s.time(),
        started.elapsed().as_secs_f64(),
        e.dissipated_j,
        e.external_work_j
    );
    assert!(
        drift < 0.15 * through,
        "ledger drift {drift} J of {through} J"
    );
    assert!(
        tow_contact.iter().all(|&c| c > 0),
        "the closed net holds the target"
    );
}
