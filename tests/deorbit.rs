//! The `deorbit` preset's tether discretisation: the 800 N burn's first
//! tension peak, mean tension and final range converge as the segments
//! double, and the preset's 5 segments sit within 2e-5 of 20.

use tethernet::forces::external::Inputs;

/// First peak (first 10 s), mean over 20..100 s [N] and range at 100 s [m].
fn burn(segments: usize) -> [f64; 3] {
    let ov = tethernet::scene::Overrides {
        tether_segments: Some(segments),
        ..Default::default()
    };
    let mut sim = tethernet::sim::Simulation::from_source("deorbit", None, &ov).unwrap();
    sim.set_inputs(Inputs {
        thrust_n: 800.0,
        ..Default::default()
    })
    .unwrap();
    let (mut peak, mut sum, mut n) = (0.0f64, 0.0, 0u32);
    for k in 1..=1000 {
        sim.advance_to(k as f64 * 0.1).unwrap();
        let t = sim.outputs().tether_tension_n;
        if k <= 100 {
            peak = peak.max(t);
        }
        if k > 200 {
            sum += t;
            n += 1;
        }
    }
    [peak, sum / n as f64, sim.outputs().rel_distance_m]
}

#[test]
fn the_burn_converges_with_the_tether_segments_and_five_are_enough() {
    let preset =
        tethernet::sim::Simulation::from_source("deorbit", None, &Default::default()).unwrap();
    assert_eq!(preset.model().roles.tether.len(), 5);
    let runs = [5, 10, 20].map(burn);
    eprintln!("segments 5, 10, 20: [peak N, mean N, range m] = {runs:?}");
    for (q, what) in ["first peak", "mean tension", "range"].iter().enumerate() {
        let (d1, d2) = (
            (runs[1][q] - runs[0][q]).abs(),
            (runs[2][q] - runs[1][q]).abs(),
        );
        assert!(d2 < d1, "{what} does not converge: {d1:e}, then {d2:e}");
        let rel = (runs[0][q] - runs[2][q]).abs() / runs[2][q];
        assert!(rel < 2e-5, "{what}: 5 segments off 20 by {rel:e}");
    }
}
