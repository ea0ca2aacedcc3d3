//! Kelvin-Voigt tension-only thread law (SPEC section 3), kernel level.

use tethernet::forces::tension::{elastic_energy, kelvin_voigt};
use tethernet::math::Vec3;

const K: f64 = 1000.0; // N/m
const C: f64 = 5.0; // N s/m
const L0: f64 = 2.0; // m

#[test]
fn tension_is_zero_when_slack_or_compressed() {
    for len in [0.5, 1.0, 1.999_999, 2.0] {
        let (t, u, p) = kelvin_voigt(Vec3::new(len, 0.0, 0.0), Vec3::new(3.0, 0.0, 0.0), L0, K, C);
        assert_eq!((t, p), (0.0, 0.0), "len {len} m");
        assert_eq!(u, Vec3::zeros());
    }
}

#[test]
fn tension_is_k_times_stretch_when_static() {
    let dir = Vec3::new(1.0, 2.0, -2.0) / 3.0;
    let (t, u, p) = kelvin_voigt(dir * 2.01, Vec3::zeros(), L0, K, C);
    assert!((t - K * 0.01).abs() < 1e-9, "T = {t} N, expected 10 N");
    assert!((u - dir).norm() < 1e-15);
    assert_eq!(p, 0.0);
}

#[test]
fn damping_adds_c_times_stretch_rate() {
    let (t, _, p) = kelvin_voigt(
        Vec3::new(0.0, 2.01, 0.0),
        Vec3::new(0.3, 0.2, 0.0),
        L0,
        K,
        C,
    );
    // only the axial part (0.2 m/s) of the relative velocity counts
    assert!((t - (10.0 + C * 0.2)).abs() < 1e-9);
    assert!((p - C * 0.2 * 0.2).abs() < 1e-12, "dissipated power {p} W");
}

#[test]
fn tension_is_never_negative_when_shortening_fast() {
    for rate in [-0.1, -1.0, -10.0, -1e6] {
        let (t, _, p) = kelvin_voigt(
            Vec3::new(2.01, 0.0, 0.0),
            Vec3::new(rate, 0.0, 0.0),
            L0,
            K,
            C,
        );
        assert!(t >= 0.0, "T = {t} N at rate {rate} m/s");
        assert!(p >= 0.0, "dissipation {p} W must be >= 0");
        if K * 0.01 + C * rate < 0.0 {
            // clamped: all the elastic power k x x_dot is lost
            assert_eq!(t, 0.0);
            let expected = -K * 0.01 * rate;
            assert!(
                (p / expected - 1.0).abs() < 1e-9,
                "dissipation {p} W, expected {expected} W"
            );
        }
    }
}

#[test]
fn forces_on_the_two_ends_are_opposite_and_along_the_thread() {
    use tethernet::model::{SegmentKind, Segments};
    let seg = Segments {
        i: vec![0],
        j: vec![1],
        l0_m: vec![L0],
        k_n_m: vec![K],
        c_n_s_m: vec![C],
        kind: vec![SegmentKind::Tether],
    };
    let r = [Vec3::new(0.1, 0.2, 0.3), Vec3::new(1.5, 1.9, 1.1)];
    let v = [Vec3::new(0.0, 0.1, 0.0), Vec3::new(0.5, -0.2, 0.1)];
    let mut f = [Vec3::zeros(); 2];
    let mut t = [0.0];
    tethernet::forces::tension::apply(&seg, &r, &v, &mut f, &mut t);
    assert!(t[0] > 0.0);
    assert!((f[0] + f[1]).norm() < 1e-12);
    let u = (r[1] - r[0]).normalize();
    // force on i pulls i toward j
    assert!((f[0] - u * t[0]).norm() < 1e-12);
}

#[test]
fn elastic_energy_is_half_k_stretch_squared() {
    assert_eq!(elastic_energy(Vec3::new(1.5, 0.0, 0.0), L0, K), 0.0);
    assert!((elastic_energy(Vec3::new(0.0, 0.0, 2.1), L0, K) - 0.5 * K * 0.01).abs() < 1e-9);
}
