//! Solar radiation pressure (SPEC section 3): P = 4.56e-6 N/m^2 at 1 AU,
//! scaled by (1 AU / d)^2 and by the sunlit fraction. A surface of
//! projected area A and reflectivity coefficient C_r (1 absorbs, 2 mirrors
//! back) feels F = -P C_r A s, s the unit vector to the Sun: a thread
//! segment A = D |s x l|, a body its boxes' silhouette along s, at its
//! centroid.

use crate::contact::compound::Compound;
use crate::environment::sun::AU_M;
use crate::math::{Mat3, Vec3};

/// Solar radiation pressure at 1 AU \[N/m^2\].
pub const P_1AU_N_M2: f64 = 4.56e-6;

/// Pressure \[N/m^2\] at distance `d_m` from the Sun \[m\] with sunlit fraction `lit`.
#[inline]
pub fn pressure(d_m: f64, lit: f64) -> f64 {
    P_1AU_N_M2 * (AU_M / d_m).powi(2) * lit
}

/// Force on a segment `l_m` (end to end) \[N\] of C_r D `cr_d_m` \[m\] under
/// pressure `p_n_m2` \[N/m^2\] with the Sun along unit `s_eci`.
#[inline]
pub fn segment(p_n_m2: f64, cr_d_m: f64, l_m: &Vec3, s_eci: &Vec3) -> Vec3 {
    s_eci * (-p_n_m2 * cr_d_m * s_eci.cross(l_m).norm())
}

/// Force on a body of outer boxes `shape` \[N\], ECI axes, and its torque
/// about the centre of mass \[N m\], body axes, under pressure `p_n_m2`
/// \[N/m^2\] with the Sun along unit `s_eci` and attitude `c_eci_to_body`.
pub fn body(
    p_n_m2: f64,
    cr: f64,
    s_eci: &Vec3,
    c_eci_to_body: &Mat3,
    shape: &Compound,
) -> (Vec3, Vec3) {
    let (area_m2, cp_body_m) = shape.projected_area(&(c_eci_to_body * s_eci));
    let f = s_eci * (-p_n_m2 * cr * area_m2);
    (f, cp_body_m.cross(&(c_eci_to_body * f)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_plate_facing_the_sun_at_1_au_feels_p_a_cr() {
        let plate = Compound::single(Vec3::new(2.0, 3.0, 1e-3));
        let s = Vec3::z();
        let (f, tau) = body(pressure(AU_M, 1.0), 1.4, &s, &Mat3::identity(), &plate);
        // 6 m^2 face-on (the 1 mm edges show nothing along z)
        let want = 4.56e-6 * 6.0 * 1.4;
        assert!((f.z + want).abs() < 1e-15 && f.x == 0.0 && f.y == 0.0);
        assert_eq!(tau, Vec3::zeros());
        assert!((pressure(2.0 * AU_M, 0.5) - P_1AU_N_M2 / 8.0).abs() < 1e-20);
    }

    #[test]
    fn a_thread_shows_its_length_across_the_sun_and_nothing_along() {
        let s = Vec3::x();
        let across = segment(1e-5, 0.003, &Vec3::new(0.0, 5.0, 0.0), &s);
        assert!((across.x + 1e-5 * 0.003 * 5.0).abs() < 1e-20);
        assert_eq!(
            segment(1e-5, 0.003, &Vec3::new(5.0, 0.0, 0.0), &s).norm(),
            0.0
        );
    }
}
