//! The controller's laws as functions of what they read (paper section
//! 4.1): attitude PD on one body axis, relative position PD, and the RCS
//! quantiser. Frames: `_eci`, `_body` (chaser), `_lvlh` (the paper's LVLH:
//! X toward the Earth, Z against the orbit normal, Y = Z x X).

use nalgebra::{Matrix3, UnitQuaternion, Vector3};

/// 3-vector.
pub type Vec3 = Vector3<f64>;

/// ECI -> LVLH rotation (rows: the LVLH axes in ECI) of the state
/// (`r_eci` \[m\], `v_eci` \[m/s\]); identity where no orbit defines it.
pub fn lvlh_axes(r_eci: &Vec3, v_eci: &Vec3) -> Matrix3<f64> {
    let h = r_eci.cross(v_eci);
    if r_eci.norm() == 0.0 || h.norm() == 0.0 {
        return Matrix3::identity();
    }
    let x = -r_eci.normalize();
    let z = -h.normalize();
    let y = z.cross(&x);
    Matrix3::from_rows(&[x.transpose(), y.transpose(), z.transpose()])
}

/// Attitude PD gains and limit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AttitudeGains {
    /// Proportional gain \[N m/rad\].
    pub kp_n_m_rad: f64,
    /// Rate gain \[N m s/rad\].
    pub kd_n_m_s_rad: f64,
    /// Largest torque \[N m\] (norm).
    pub torque_max_n_m: f64,
}

/// Angle between body axis `axis_body` and the unit direction `target_eci`
/// \[rad\], and the rotation vector that turns the axis onto it (body axes).
pub fn pointing_error(
    q_eci_to_body: &UnitQuaternion<f64>,
    axis_body: &Vec3,
    target_eci: &Vec3,
) -> (f64, Vec3) {
    let a = axis_body.normalize();
    let t = (q_eci_to_body * target_eci).normalize();
    let angle = a.dot(&t).clamp(-1.0, 1.0).acos();
    let axis = a.cross(&t);
    let axis = if axis.norm() > 1e-12 {
        axis.normalize()
    } else if angle > 1.0 {
        // opposite: any perpendicular turns it
        a.cross(&Vec3::x())
            .try_normalize(1e-6)
            .unwrap_or_else(|| a.cross(&Vec3::y()).normalize())
    } else {
        Vec3::zeros()
    };
    (angle, axis * angle)
}

/// PD torque \[N m, body\]: turns `axis_body` onto `target_eci` and damps
/// the body rates `omega_body` \[rad/s\] toward `omega_ref_eci` (the rate
/// the target direction turns at, ECI axes: the orbit's for the
/// anti-velocity), saturated in norm. Without the reference rate a PD
/// trails a turning target by kd w / kp (0.7 deg at the orbit rate with the
/// default gains).
pub fn point_axis(
    q_eci_to_body: &UnitQuaternion<f64>,
    rates: (&Vec3, &Vec3),
    axis_body: &Vec3,
    target_eci: &Vec3,
    g: &AttitudeGains,
) -> Vec3 {
    let (_, rot) = pointing_error(q_eci_to_body, axis_body, target_eci);
    pd_torque(q_eci_to_body, rates, &rot, g)
}

/// The PD torque \[N m, body\] of an attitude error `rot_body` (rotation
/// vector, body axes) and the rates (body rates, reference rate ECI).
fn pd_torque(
    q_eci_to_body: &UnitQuaternion<f64>,
    (omega_body, omega_ref_eci): (&Vec3, &Vec3),
    rot_body: &Vec3,
    g: &AttitudeGains,
) -> Vec3 {
    let omega_ref_body = q_eci_to_body * omega_ref_eci;
    let tau = rot_body * g.kp_n_m_rad - (omega_body - omega_ref_body) * g.kd_n_m_s_rad;
    let n = tau.norm();
    if n > g.torque_max_n_m {
        tau * (g.torque_max_n_m / n)
    } else {
        tau
    }
}

/// Solar-panel steering: the attitude error (rotation vector, body axes)
/// that turns `axis_body` onto `target_eci` and, about that axis, the panel
/// normal `normal_body` as near the Sun direction `sun_eci` as it can go
/// (onto the Sun's projection across the axis). `None` when the Sun lies
/// within 0.06 deg of the axis line: the roll is then free.
pub fn steering_error(
    q_eci_to_body: &UnitQuaternion<f64>,
    axis_body: &Vec3,
    target_eci: &Vec3,
    normal_body: &Vec3,
    sun_eci: &Vec3,
) -> Option<Vec3> {
    let a = axis_body.normalize();
    let n = (normal_body - a * a.dot(normal_body)).try_normalize(1e-9)?;
    let t = (q_eci_to_body * target_eci).normalize();
    let s = q_eci_to_body * sun_eci;
    let s_across = (s - t * t.dot(&s)).try_normalize(1e-3)?;
    // the rotation taking the body triad (a, n, a x n) onto (t, s_across, t x s_across)
    let from = Matrix3::from_columns(&[a, n, a.cross(&n)]);
    let to = Matrix3::from_columns(&[t, s_across, t.cross(&s_across)]);
    let turn = nalgebra::Rotation3::from_matrix_unchecked(to * from.transpose());
    Some(turn.scaled_axis())
}

/// [`point_axis`] with the panel steered ([`steering_error`]), or the axis
/// alone where the roll is free.
pub fn steer(
    q_eci_to_body: &UnitQuaternion<f64>,
    rates: (&Vec3, &Vec3),
    (axis_body, target_eci): (&Vec3, &Vec3),
    (normal_body, sun_eci): (&Vec3, &Vec3),
    g: &AttitudeGains,
) -> Vec3 {
    match steering_error(q_eci_to_body, axis_body, target_eci, normal_body, sun_eci) {
        Some(rot) => pd_torque(q_eci_to_body, rates, &rot, g),
        None => point_axis(q_eci_to_body, rates, axis_body, target_eci, g),
    }
}

/// Angle between the panel normal `normal_body` and the Sun direction
/// `sun_eci` \[rad\] (0: the panel faces the Sun).
pub fn sun_incidence(
    q_eci_to_body: &UnitQuaternion<f64>,
    normal_body: &Vec3,
    sun_eci: &Vec3,
) -> f64 {
    let s = (q_eci_to_body * sun_eci)
        .try_normalize(1e-12)
        .unwrap_or(Vec3::zeros());
    normal_body.normalize().dot(&s).clamp(-1.0, 1.0).acos()
}

/// Relative position PD gains.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RangeGains {
    /// Range to hold between the centres of mass \[m\].
    pub range_m: f64,
    /// Proportional gain on the range error \[N/m\].
    pub kp_n_m: f64,
    /// Damping of the relative velocity \[N s/m\].
    pub kd_n_s_m: f64,
}

/// Force on the chaser \[N, LVLH\] holding the target (at `rel_r_lvlh` \[m\],
/// moving at `rel_v_lvlh` \[m/s\] relative to the chaser) at the range:
/// toward it when too far or receding, away when too close or closing,
/// and matching its lateral drift.
pub fn hold_range(rel_r_lvlh: &Vec3, rel_v_lvlh: &Vec3, g: &RangeGains) -> Vec3 {
    let range = rel_r_lvlh.norm();
    if range == 0.0 {
        return Vec3::zeros();
    }
    let u = rel_r_lvlh / range;
    let range_rate = u.dot(rel_v_lvlh);
    let lateral = rel_v_lvlh - u * range_rate;
    u * (g.kp_n_m * (range - g.range_m) + g.kd_n_s_m * range_rate) + lateral * g.kd_n_s_m
}

/// RCS per body axis: thrusters of `force_n` \[N\] fired for whole
/// controller periods. Each axis keeps the impulse it was asked for and
/// not yet given; a pulse fires when that reaches the pulse's impulse
/// (`force_n` times the period, at least the minimum impulse bit), so the
/// mean force follows the command (pulse-width modulation at the
/// controller's rate) and no pulse is shorter than the thrusters allow.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Rcs {
    /// Impulse owed per axis \[N s\].
    pub owed_n_s: [f64; 3],
}

impl Rcs {
    /// The forces \[N, body\] for one period `dt_s` of command `f_body` \[N\].
    pub fn fire(&mut self, f_body: &Vec3, dt_s: f64, force_n: f64, min_impulse_n_s: f64) -> Vec3 {
        let mut out = Vec3::zeros();
        let pulse = (force_n * dt_s).max(min_impulse_n_s);
        for k in 0..3 {
            // no more than the thrusters can give is owed
            let ask = f_body[k].clamp(-force_n, force_n) * dt_s;
            self.owed_n_s[k] = (self.owed_n_s[k] + ask).clamp(-2.0 * pulse, 2.0 * pulse);
            if self.owed_n_s[k].abs() >= 0.5 * pulse && force_n * dt_s >= min_impulse_n_s {
                let s = self.owed_n_s[k].signum();
                out[k] = s * force_n;
                self.owed_n_s[k] -= s * force_n * dt_s;
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_lvlh_axes_point_down_along_track_and_against_the_normal() {
        let r = Vec3::new(7.0e6, 0.0, 0.0);
        let v = Vec3::new(0.0, 7.5e3, 0.0);
        let l = lvlh_axes(&r, &v);
        assert_eq!(l * r.normalize(), Vec3::new(-1.0, 0.0, 0.0));
        assert!((l * v.normalize() - Vec3::new(0.0, 1.0, 0.0)).norm() < 1e-15);
        assert!((l * Vec3::z() - Vec3::new(0.0, 0.0, -1.0)).norm() < 1e-15);
        assert_eq!(lvlh_axes(&Vec3::zeros(), &v), Matrix3::identity());
    }

    #[test]
    fn the_torque_turns_the_axis_toward_the_target_and_damps_the_rates() {
        let g = AttitudeGains {
            kp_n_m_rad: 10.0,
            kd_n_m_s_rad: 100.0,
            torque_max_n_m: 5.0,
        };
        let q = UnitQuaternion::identity();
        // body -y to ECI +x: a quarter turn about +z (body)
        let (angle, rot) = pointing_error(&q, &-Vec3::y(), &Vec3::x());
        assert!((angle - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        assert!((rot - Vec3::z() * std::f64::consts::FRAC_PI_2).norm() < 1e-12);
        let tau = point_axis(
            &q,
            (&Vec3::zeros(), &Vec3::zeros()),
            &-Vec3::y(),
            &Vec3::x(),
            &g,
        );
        assert!(
            (tau - Vec3::z() * 5.0).norm() < 1e-12,
            "saturated at 5 N m: {tau:?}"
        );
        // aligned and spinning: only damping
        let tau = point_axis(
            &q,
            (&Vec3::new(0.0, 0.0, 0.01), &Vec3::zeros()),
            &Vec3::x(),
            &Vec3::x(),
            &g,
        );
        assert!((tau - Vec3::new(0.0, 0.0, -1.0)).norm() < 1e-12);
        // aligned and turning with the target: no torque; a turned body
        // sees the reference rate in its own axes
        let q = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::FRAC_PI_2);
        let w_ref_eci = Vec3::new(0.0, 0.0, 1e-3);
        let w_body = q * w_ref_eci;
        assert!(
            (w_body - Vec3::new(0.0, -1e-3, 0.0)).norm() < 1e-15,
            "{w_body:?}"
        );
        let tau = point_axis(&q, (&w_body, &w_ref_eci), &Vec3::x(), &Vec3::x(), &g);
        assert!(tau.norm() < 1e-12, "{tau:?}");
        // a turned body: the error is measured in body axes
        let q = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 0.3);
        let (angle, _) = pointing_error(&q, &Vec3::x(), &(q.inverse() * Vec3::x()));
        assert!(angle < 1e-7, "{angle}");
    }

    #[test]
    fn steering_rolls_the_panel_onto_the_sun_about_the_thrust_axis() {
        // thrust axis body -y on ECI +x, the Sun along ECI +z: the panel
        // normal (body x) must face +z
        let (axis, target, normal, sun) = (-Vec3::y(), Vec3::x(), Vec3::x(), Vec3::z());
        // a body with -y on +x and x on +z: body -> ECI columns (z, -x, -y)
        let body_to_eci = Matrix3::from_columns(&[Vec3::z(), -Vec3::x(), -Vec3::y()]);
        let rot = nalgebra::Rotation3::from_matrix_unchecked(body_to_eci);
        let q = UnitQuaternion::from_rotation_matrix(&rot).inverse();
        let err = steering_error(&q, &axis, &target, &normal, &sun).unwrap();
        assert!(err.norm() < 1e-12, "{err:?}");
        assert!(sun_incidence(&q, &normal, &sun) < 1e-7);
        // rolled 30 deg about the thrust axis: the error is that roll back
        let roll = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), std::f64::consts::FRAC_PI_6);
        let q_rolled = roll * q;
        let err = steering_error(&q_rolled, &axis, &target, &normal, &sun).unwrap();
        assert!(
            (err - Vec3::y() * std::f64::consts::FRAC_PI_6).norm() < 1e-9,
            "{err:?}"
        );
        assert!(
            (sun_incidence(&q_rolled, &normal, &sun) - std::f64::consts::FRAC_PI_6).abs() < 1e-9
        );
        // the same error off the target axis too: primary part as pointing_error
        let (_, rot) = pointing_error(&q, &axis, &Vec3::new(1.0, 0.1, 0.0).normalize());
        let err = steering_error(
            &q,
            &axis,
            &Vec3::new(1.0, 0.1, 0.0).normalize(),
            &normal,
            &sun,
        )
        .unwrap();
        assert!((err - rot).norm() < 1e-9, "{err:?} vs {rot:?}");
        // the Sun on the axis line: no roll to steer
        assert!(steering_error(&q, &axis, &target, &normal, &Vec3::x()).is_none());
    }

    #[test]
    fn the_range_law_pulls_when_far_pushes_when_close_and_matches_drift() {
        let g = RangeGains {
            range_m: 100.0,
            kp_n_m: 2.0,
            kd_n_s_m: 50.0,
        };
        let far = hold_range(&Vec3::new(0.0, 110.0, 0.0), &Vec3::zeros(), &g);
        assert_eq!(far, Vec3::new(0.0, 20.0, 0.0));
        let closing = hold_range(&Vec3::new(0.0, 100.0, 0.0), &Vec3::new(0.0, -0.2, 0.0), &g);
        assert_eq!(closing, Vec3::new(0.0, -10.0, 0.0));
        let drift = hold_range(&Vec3::new(0.0, 100.0, 0.0), &Vec3::new(0.1, 0.0, 0.0), &g);
        assert!((drift - Vec3::new(5.0, 0.0, 0.0)).norm() < 1e-12);
    }

    #[test]
    fn rcs_pulses_give_the_mean_force_asked_in_whole_pulses() {
        // 5 N asked of 25 N thrusters at 0.1 s: one pulse in five
        let mut rcs = Rcs::default();
        let (mut impulse, mut pulses) = (0.0, 0);
        for _ in 0..1000 {
            let f = rcs.fire(&Vec3::new(5.0, 0.0, -30.0), 0.1, 25.0, 0.5);
            assert!(f[0] == 0.0 || f[0] == 25.0);
            assert_eq!(f[2], -25.0, "saturated axis fires every period");
            impulse += f[0] * 0.1;
            pulses += (f[0] != 0.0) as usize;
        }
        assert!(
            (impulse / 100.0 - 5.0).abs() < 0.03,
            "mean {} N",
            impulse / 100.0
        );
        assert_eq!(pulses, 200);
        // a minimum impulse bit larger than one period's pulse: never fires
        let mut rcs = Rcs::default();
        assert_eq!(
            rcs.fire(&Vec3::new(25.0, 0.0, 0.0), 0.01, 25.0, 0.5),
            Vec3::zeros()
        );
    }
}
