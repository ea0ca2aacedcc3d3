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

/// The tug pulled at 800 N with `segments` tether segments for 20 s: the
/// first tension peak (within 10 s) and the mean tension over 5..20 s [N].
fn peak_and_mean(segments: usize) -> (f64, f64) {
    let ov = tethernet::scene::Overrides {
        tether_segments: Some(segments),
        ..Default::default()
    };
    let mut sim = tethernet::sim::Simulation::from_source("tug", None, &ov).unwrap();
    sim.set_inputs(Inputs {
        thrust_n: THRUST_N,
        ..Default::default()
    })
    .unwrap();
    let dt = 0.01;
    let (mut peak, mut sum, mut n) = (0.0f64, 0.0, 0u32);
    for k in 1..=2000 {
        sim.advance_to(k as f64 * dt).unwrap();
        let t = sim.outputs().tether_tension_n;
        if k <= 1000 {
            peak = peak.max(t);
        }
        if k > 500 {
            sum += t;
            n += 1;
        }
    }
    (peak, sum / n as f64)
}

#[test]
fn tether_damping_of_the_whole_line_converges_as_segments_grow() {
    // Table 2's damping is the whole tether's (a Kelvin-Voigt rod): the
    // dynamics must settle as the discretisation is refined, each doubling
    // changing the first peak and the mean tension less than the one before
    let runs: Vec<(f64, f64)> = [10, 20, 40, 80].map(peak_and_mean).to_vec();
    eprintln!("segments 10, 20, 40, 80: (peak, mean) = {runs:?}");
    let change = |f: fn(&(f64, f64)) -> f64| -> Vec<f64> {
        runs.windows(2)
            .map(|w| (f(&w[1]) - f(&w[0])).abs() / f(&w[1]))
            .collect()
    };
    for (what, d) in [("peak", change(|r| r.0)), ("mean", change(|r| r.1))] {
        eprintln!("{what}: relative change per doubling {d:?}");
        assert!(
            d[1] < d[0] && d[2] < d[1],
            "{what} does not converge: {d:?}"
        );
        assert!(
            d[2] < 2e-3,
            "{what} still changes by {} at 80 segments",
            d[2]
        );
    }
}

/// Decay rate of the tension oscillation of the pulled tug [1/s], from
/// its peaks between 5 and `until_s` s (a line fitted to ln(peak - mean)).
fn decay_rate(segments: usize, until_s: f64) -> f64 {
    let ov = tethernet::scene::Overrides {
        tether_segments: Some(segments),
        ..Default::default()
    };
    let mut sim = tethernet::sim::Simulation::from_source("tug", None, &ov).unwrap();
    sim.set_inputs(Inputs {
        thrust_n: THRUST_N,
        ..Default::default()
    })
    .unwrap();
    let dt = 0.01;
    let mut samples = vec![];
    let mut k = 0;
    while (k as f64) * dt < until_s {
        k += 1;
        sim.advance_to(k as f64 * dt).unwrap();
        samples.push((k as f64 * dt, sim.outputs().tether_tension_n));
    }
    let mean = samples.iter().map(|s| s.1).sum::<f64>() / samples.len() as f64;
    let peaks: Vec<(f64, f64)> = samples
        .windows(3)
        .filter(|w| w[1].0 > 5.0 && w[1].1 > w[0].1 && w[1].1 >= w[2].1)
        .map(|w| (w[1].0, (w[1].1 - mean).ln()))
        .collect();
    // least-squares slope of ln(amplitude) against time
    let n = peaks.len() as f64;
    let (st, sa) = peaks.iter().fold((0.0, 0.0), |a, p| (a.0 + p.0, a.1 + p.1));
    let (tm, am) = (st / n, sa / n);
    let num: f64 = peaks.iter().map(|p| (p.0 - tm) * (p.1 - am)).sum();
    let den: f64 = peaks.iter().map(|p| (p.0 - tm).powi(2)).sum();
    -num / den
}

#[test]
fn the_tug_mode_decays_at_the_rate_of_table_2_whole_tether_damping() {
    // two bodies on a spring k = E A / L with the line's damper c = 16.62 N s/m:
    // the axial mode decays at xi omega = c / (2 m_red), whatever the segments
    let (m_chaser, m_target) = (1300.0, 5000.0);
    let m_red = m_chaser * m_target / (m_chaser + m_target);
    let expected = 16.62 / (2.0 * m_red);
    for segments in [10, 20, 40] {
        let rate = decay_rate(segments, 100.0);
        eprintln!("{segments} segments: decay {rate:.5} 1/s, two-mass {expected:.5} 1/s");
        assert!(
            (rate / expected - 1.0).abs() < 0.02,
            "{segments} segments: decay {rate} 1/s, expected {expected} 1/s"
        );
    }
}

#[test]
fn a_first_mode_damping_ratio_is_the_same_rod_as_a_whole_tether_coefficient() {
    // a Kelvin-Voigt rod of E A, length L, tau: the whole line has
    // c = E A tau / L, its first axial mode (omega_1 = pi sqrt(E / rho) / L)
    // the damping ratio omega_1 tau / 2, so c = (2 xi_1 / pi) A sqrt(E rho)
    let text = tethernet::scene::PRESETS
        .iter()
        .find(|p| p.0 == "tug")
        .unwrap()
        .1;
    let (e, rho, d): (f64, f64, f64) = (32e9, 1390.0, 0.003);
    let area = std::f64::consts::PI * d * d / 4.0;
    let xi_1 = 16.62 * std::f64::consts::PI / (2.0 * area * (e * rho).sqrt());
    let by_ratio = text.replace(
        "damping_n_s_m = 16.62",
        &format!("damping_ratio = {xi_1:e}"),
    );
    assert_ne!(by_ratio, text);
    let build = |t: &str| {
        let scene = tethernet::scene::parse(t, "tug").unwrap();
        tethernet::sim::Simulation::new(&scene).unwrap()
    };
    let (a, b) = (build(text), build(&by_ratio));
    let tether = a.model().roles.tether.clone();
    for s in tether {
        let (ca, cb) = (
            a.rigging().segments.c_n_s_m[s],
            b.rigging().segments.c_n_s_m[s],
        );
        assert!((ca - cb).abs() <= 1e-12 * ca, "segment {s}: {ca} vs {cb}");
    }
}
