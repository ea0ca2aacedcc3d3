//! Chaser and target: mass, inertia, box, initial state.

use super::checks::{R, finite3, inertia, positive, unit_quaternion, unit3};
use super::frames::Frames;
use super::points::{BodyInit, Builder};
use crate::math::{Vec3, quat_from_xyzw, v3};
use crate::model::{Body, BodyRole, Propulsion, Roles};
use crate::scene::{BodySpec, Scene, SceneError};

pub(super) fn body(
    path: &str,
    spec: &BodySpec,
    role: BodyRole,
    frames: &Frames,
) -> R<(Body, f64, BodyInit)> {
    let mass = positive(&format!("{path}.mass_kg"), spec.mass_kg, "kg")?;
    let (inertia_body, inv_inertia_body) =
        inertia(&format!("{path}.inertia_kg_m2"), &spec.inertia_kg_m2)?;
    for (k, s) in spec.size_m.iter().enumerate() {
        positive(&format!("{path}.size_m[{k}]"), *s, "m")?;
    }
    finite3(
        &format!("{path}.tether_point_body_m"),
        spec.tether_point_body_m,
    )?;
    let thrust_axis_body = match spec.thrust_axis_body {
        Some(a) => unit3(&format!("{path}.thrust_axis_body"), a)?,
        None => Vec3::z(),
    };
    let ini = &spec.initial;
    let r = finite3(&format!("{path}.initial.r_m"), ini.r_m)?;
    let v = finite3(&format!("{path}.initial.v_m_s"), ini.v_m_s)?;
    let qa = unit_quaternion(
        &format!("{path}.initial.q_frame_to_body"),
        ini.q_frame_to_body,
    )?;
    let w = finite3(
        &format!("{path}.initial.omega_body_deg_s"),
        ini.omega_body_deg_s,
    )? * std::f64::consts::PI
        / 180.0;
    let (r, v) = frames.to_eci(ini.frame, r, v);
    let q = quat_from_xyzw(qa) * frames.q_eci_to(ini.frame);
    let b = Body {
        role,
        inv_inertia_body,
        inertia_body,
        size_m: v3(spec.size_m),
        thrust_axis_body,
        shape: super::contact::shape(path, spec)?,
    };
    Ok((b, mass, BodyInit { r, v, q, w }))
}

/// Chaser and target as bodies; returns each one's tether point (body index, body axes \[m\]).
pub(super) fn add_chaser_and_target(
    scene: &Scene,
    frames: &Frames,
    bld: &mut Builder,
    roles: &mut Roles,
) -> R<Vec<(usize, Vec3)>> {
    let mut tether_points = vec![];
    for (path, spec, role) in [
        ("chaser", &scene.chaser, BodyRole::Chaser),
        ("target", &scene.target, BodyRole::Target),
    ] {
        if let Some(spec) = spec {
            let (b, mass, init) = body(path, spec, role, frames)?;
            let bi = bld.add_body(b, mass, init);
            match role {
                BodyRole::Chaser => roles.chaser = Some(bi),
                _ => roles.target = Some(bi),
            }
            tether_points.push((bi, v3(spec.tether_point_body_m)));
        }
    }
    if let Some(t) = &scene.target
        && t.thrust_axis_body.is_some()
    {
        return Err(SceneError::new(
            "target.thrust_axis_body",
            "only the chaser has a thrust axis",
        ));
    }
    if let Some(t) = &scene.target
        && t.propulsion.is_some()
    {
        return Err(SceneError::new(
            "target.propulsion",
            "only the chaser has thrusters",
        ));
    }
    Ok(tether_points)
}

/// Standard gravity, for Isp in seconds \[m/s^2\].
const G0_M_S2: f64 = 9.80665;

/// `chaser.propulsion`, validated; `wet_mass_kg` is the chaser's compiled
/// mass (lumped thread included).
pub(super) fn propulsion(
    scene: &Scene,
    chaser: Option<usize>,
    wet_mass_kg: f64,
) -> R<Option<Propulsion>> {
    let (Some(spec), Some(body)) = (scene.chaser.as_ref(), chaser) else {
        return Ok(None);
    };
    let Some(p) = &spec.propulsion else {
        return Ok(None);
    };
    let main = positive("chaser.propulsion.main_isp_s", p.main_isp_s, "s")?;
    let rcs = positive("chaser.propulsion.rcs_isp_s", p.rcs_isp_s, "s")?;
    let kg = positive("chaser.propulsion.propellant_kg", p.propellant_kg, "kg")?;
    if kg >= spec.mass_kg {
        return Err(SceneError::value(
            "chaser.propulsion.propellant_kg",
            kg,
            format!(
                "must be below chaser.mass_kg = {} kg (the wet mass)",
                spec.mass_kg
            ),
        ));
    }
    Ok(Some(Propulsion {
        body,
        wet_mass_kg,
        propellant_kg: kg,
        main_exhaust_m_s: main * G0_M_S2,
        rcs_exhaust_m_s: rcs * G0_M_S2,
    }))
}
