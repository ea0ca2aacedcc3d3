//! Axes of scene vectors (LVLH at t = 0 or ECI) and the reference orbit
//! from elements or an ECI state.

use super::checks::{R, finite, finite3, positive};
use crate::math::{Mat3, Quat, Vec3};
use crate::model::OrbitModel;
use crate::orbit::{MU_EARTH, R_EARTH, Reference, elements_to_eci, lvlh_axes, lvlh_omega_lvlh};
use crate::scene::{EciState, Elements, Frame, OrbitSpec, SceneError};

/// Axes in which scene vectors are given.
pub(super) struct Frames {
    /// LVLH -> ECI rotation at t = 0 (identity without an orbit).
    pub(super) lvlh_to_eci: Mat3,
    /// LVLH angular velocity in LVLH axes [rad/s].
    pub(super) omega_lvlh: Vec3,
}

impl Frames {
    /// Offset position and velocity in ECI axes from a vector pair given in `frame`.
    pub(super) fn to_eci(&self, frame: Frame, r: Vec3, v: Vec3) -> (Vec3, Vec3) {
        match frame {
            Frame::Eci => (r, v),
            Frame::Lvlh => (
                self.lvlh_to_eci * r,
                self.lvlh_to_eci * (v + self.omega_lvlh.cross(&r)),
            ),
        }
    }
    pub(super) fn q_eci_to(&self, frame: Frame) -> Quat {
        match frame {
            Frame::Eci => Quat::identity(),
            Frame::Lvlh => Quat::from_rotation_matrix(&nalgebra::Rotation3::from_matrix_unchecked(
                self.lvlh_to_eci.transpose(),
            )),
        }
    }
}

/// The reference orbit's initial ECI state \[m, m/s\] from elements or a state.
pub(super) fn orbit(spec: &OrbitSpec) -> R<(Vec3, Vec3)> {
    positive("orbit.recenter_distance_m", spec.recenter_distance_m, "m")?;
    match (&spec.elements, &spec.state_eci) {
        (Some(_), Some(_)) => Err(SceneError::new(
            "orbit",
            "give either elements or state_eci, not both",
        )),
        (None, None) => Err(SceneError::new("orbit", "missing elements or state_eci")),
        (Some(e), None) => from_elements(e),
        (None, Some(s)) => from_state(s),
    }
}

/// A closed orbit whose perigee clears the Earth, from its elements.
fn from_elements(e: &Elements) -> R<(Vec3, Vec3)> {
    let a = positive("orbit.elements.a_m", e.a_m, "m")?;
    let ecc = finite("orbit.elements.e", e.e)?;
    if !(0.0..1.0).contains(&ecc) {
        return Err(SceneError::value(
            "orbit.elements.e",
            ecc,
            "must be in [0, 1) (closed orbit)",
        ));
    }
    if a * (1.0 - ecc) <= R_EARTH {
        return Err(SceneError::value(
            "orbit.elements.a_m",
            a,
            format!(
                "perigee radius {} m is inside the Earth (R_E = {R_EARTH} m)",
                a * (1.0 - ecc)
            ),
        ));
    }
    let d = std::f64::consts::PI / 180.0;
    let ang = |p: &str, x: f64| finite(&format!("orbit.elements.{p}"), x).map(|x| x * d);
    Ok(elements_to_eci(
        a,
        ecc,
        ang("i_deg", e.i_deg)?,
        ang("raan_deg", e.raan_deg)?,
        ang("argp_deg", e.argp_deg)?,
        ang("nu_deg", e.nu_deg)?,
        MU_EARTH,
    ))
}

/// An ECI state outside the Earth on a closed orbit whose perigee clears it
/// (the reference orbit is propagated as an ellipse).
fn from_state(s: &EciState) -> R<(Vec3, Vec3)> {
    let r = finite3("orbit.state_eci.r_m", s.r_m)?;
    let v = finite3("orbit.state_eci.v_m_s", s.v_m_s)?;
    if r.norm() <= R_EARTH {
        return Err(SceneError::value(
            "orbit.state_eci.r_m",
            format!("{:?}", s.r_m),
            "must be outside the Earth",
        ));
    }
    let h = r.cross(&v).norm();
    if h == 0.0 {
        return Err(SceneError::value(
            "orbit.state_eci.v_m_s",
            format!("{:?}", s.v_m_s),
            "must not be parallel to r_m",
        ));
    }
    // vis-viva
    let energy = 0.5 * v.norm_squared() - MU_EARTH / r.norm();
    if energy.is_nan() || energy >= 0.0 {
        return Err(SceneError::value(
            "orbit.state_eci.v_m_s",
            format!("{:?}", s.v_m_s),
            format!(
                "gives an open orbit (speed >= escape speed {} m/s)",
                (2.0 * MU_EARTH / r.norm()).sqrt()
            ),
        ));
    }
    let a = -MU_EARTH / (2.0 * energy);
    let ecc = (1.0 - h * h / (MU_EARTH * a)).max(0.0).sqrt();
    let perigee = a * (1.0 - ecc);
    if perigee.is_nan() || perigee <= R_EARTH {
        return Err(SceneError::value(
            "orbit.state_eci",
            format!("r_m = {:?}, v_m_s = {:?}", s.r_m, s.v_m_s),
            format!("perigee radius {perigee} m is inside the Earth (R_E = {R_EARTH} m)"),
        ));
    }
    Ok((r, v))
}

impl Frames {
    /// Frames of the reference orbit's initial state (identity in free space).
    pub(super) fn new(orbit_state: Option<(Vec3, Vec3)>) -> Self {
        match orbit_state {
            Some((r, v)) => Frames {
                lvlh_to_eci: lvlh_axes(&r, &v).transpose(),
                omega_lvlh: lvlh_omega_lvlh(&r, &v),
            },
            None => Frames {
                lvlh_to_eci: Mat3::identity(),
                omega_lvlh: Vec3::zeros(),
            },
        }
    }
}

/// The orbit constants and the reference the offsets start from: Kepler
/// with gravity on, a straight line with it off, the origin in free space.
pub(super) fn reference(
    orbit_state: Option<(Vec3, Vec3)>,
    spec: Option<&OrbitSpec>,
    gravity: bool,
) -> (Option<OrbitModel>, Reference) {
    let orbit_model = match (orbit_state, spec) {
        (Some((r, v)), Some(spec)) => Some(OrbitModel {
            r0_eci_m: r,
            v0_eci_m_s: v,
            mu_m3_s2: MU_EARTH,
            recenter_distance_m: spec.recenter_distance_m,
        }),
        _ => None,
    };
    let reference = match orbit_model {
        Some(o) => Reference {
            t_anchor_s: 0.0,
            r_eci_m: o.r0_eci_m,
            v_eci_m_s: o.v0_eci_m_s,
            mu_m3_s2: if gravity { o.mu_m3_s2 } else { 0.0 },
        },
        None => Reference {
            t_anchor_s: 0.0,
            r_eci_m: Vec3::zeros(),
            v_eci_m_s: Vec3::zeros(),
            mu_m3_s2: 0.0,
        },
    };
    (orbit_model, reference)
}
