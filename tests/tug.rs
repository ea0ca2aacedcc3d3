//! The `tug` preset pulled at 800 N: the two-mass prediction. Accelerating
//! the whole stack at a = F / M, the tether at the chaser carries
//! T = F (m_target + m_tether) / M on average; a suddenly applied load on a
//! lightly damped spring overshoots to about twice that.

mod common;

use tethernet::forces::external::Inputs;

const THRUST_N: f64 = 800.0;

#[test]
fn tug_mean_tension_matches_two_mass_prediction_and_peaks_near_twice() {
    let mut sim = common::preset("tug", None);
    // independent masses from the preset's values (Table 2 + tether 3 mm, 100 m, 1390 kg/m^3)
    let (m_chaser, m_target) = (1300.0, 5000.0);
    let m_tether = 1390.0 * std::f64::consts::PI * 0.003f64.powi(2) / 4.0 * 100.0;
    let m_total = m_chaser + m_target + m_tether;
    let t_qs = THRUST_N * (m_target + m_tether) / m_total;
    assert!((t_qs - 634.9).abs() < 0.5, "quasi-static tension {t_qs} N");

    sim.set_inputs(Inputs {
        thrust_n: THRUST_N,
        ..Default::default()
    })
    .unwrap();
    let dt = 0.01;
    let window = 400.0; // s, ~94 periods of the 4.2 s axial mode
    let (mut sum, mut n, mut peak) = (0.0, 0u64, 0.0f64);
    let mut k = 0u64;
    while (k as f64) * dt < window {
        k += 1;
        sim.advance_to(k as f64 * dt).unwrap();
        let t = sim.outputs().tether_tension_n;
        sum += t;
        n += 1;
        if (k as f64) * dt < 10.0 {
            peak = peak.max(t);
        }
    }
    let mean = sum / n as f64;
    assert!(
        (mean / t_qs - 1.0).abs() < 0.01,
        "mean tension {mean} N, two-mass prediction {t_qs} N"
    );
    let ratio = peak / t_qs;
    assert!(
        (1.85..=2.15).contains(&ratio),
        "first peak {peak} N is {ratio} x quasi-static"
    );
}
