//! Integrator settings and effect names.

use super::checks::{R, finite};
use crate::model::{Effects, IntegratorSettings};
use crate::scene::{
    ATOL_RANGE_M, Effect, IntegratorSpec, RTOL_RANGE, STEP_RANGE_S, Scene, SceneError,
};

pub(super) fn integrator(spec: &IntegratorSpec) -> R<IntegratorSettings> {
    // lower bounds keep a run finite: below them a step count or an error
    // norm means nothing in f64
    if let Some(h) = spec.step_s {
        let h = finite("integrator.step_s", h)?;
        if !(STEP_RANGE_S.0..=STEP_RANGE_S.1).contains(&h) {
            return Err(SceneError::value(
                "integrator.step_s",
                h,
                "must be in [1e-9, 1000] s",
            ));
        }
    }
    let s = finite("integrator.safety", spec.safety)?;
    if !(1e-3..=1.0).contains(&s) {
        return Err(SceneError::value(
            "integrator.safety",
            s,
            "must be in [0.001, 1]",
        ));
    }
    let rtol = finite("integrator.rtol", spec.rtol)?;
    if !(RTOL_RANGE.0..RTOL_RANGE.1).contains(&rtol) {
        return Err(SceneError::value(
            "integrator.rtol",
            rtol,
            "must be in [1e-14, 1)",
        ));
    }
    let atol = finite("integrator.atol_m", spec.atol_m)?;
    if !(ATOL_RANGE_M.0..=ATOL_RANGE_M.1).contains(&atol) {
        return Err(SceneError::value(
            "integrator.atol_m",
            atol,
            "must be in [1e-15, 1e6] m",
        ));
    }
    let slow = finite("integrator.slow_step_s", spec.slow_step_s)?;
    if !(0.0..=1.0).contains(&slow) {
        return Err(SceneError::value(
            "integrator.slow_step_s",
            slow,
            "must be in [0, 1] s (0: the slow forces at every substep)",
        ));
    }
    if spec.fixed_step && spec.step_s.is_none() {
        return Err(SceneError::new(
            "integrator.fixed_step",
            "fixed_step = true needs integrator.step_s",
        ));
    }
    Ok(IntegratorSettings::from(spec))
}

/// An effect as written in a scene, quoted.
pub(super) fn effect_name(e: Effect) -> &'static str {
    match e {
        Effect::Gravity => "\"gravity\"",
        Effect::J2 => "\"j2\"",
        Effect::GravityGradient => "\"gravity_gradient\"",
        Effect::Contact => "\"contact\"",
        Effect::Friction => "\"friction\"",
        Effect::Drag => "\"drag\"",
        Effect::Srp => "\"srp\"",
        Effect::BodyContact => "\"body_contact\"",
    }
}

/// The effect switches, each listed once, with their prerequisites.
pub(super) fn effects(scene: &Scene, has_orbit: bool) -> R<Effects> {
    let mut effects = Effects::default();
    for (k, e) in scene.effects.iter().enumerate() {
        if scene.effects[..k].contains(e) {
            return Err(SceneError::value(
                format!("effects[{k}]"),
                effect_name(*e),
                "listed twice",
            ));
        }
        match e {
            Effect::Gravity => effects.gravity = true,
            Effect::J2 => effects.j2 = true,
            Effect::GravityGradient => effects.gravity_gradient = true,
            Effect::Contact => effects.contact = true,
            Effect::Friction => effects.friction = true,
            Effect::Drag => effects.drag = true,
            Effect::Srp => effects.srp = true,
            Effect::BodyContact => effects.body_contact = true,
        }
    }
    if effects.gravity && !has_orbit {
        return Err(SceneError::value(
            "effects",
            effect_name(Effect::Gravity),
            "needs an [orbit] table (free-space scenes have no gravity)",
        ));
    }
    if (effects.j2 || effects.gravity_gradient) && !effects.gravity {
        let e = if effects.j2 {
            Effect::J2
        } else {
            Effect::GravityGradient
        };
        return Err(SceneError::value(
            "effects",
            effect_name(e),
            "needs \"gravity\" in effects too",
        ));
    }
    for (on, e) in [(effects.drag, Effect::Drag), (effects.srp, Effect::Srp)] {
        if on && !has_orbit {
            return Err(SceneError::value(
                "effects",
                effect_name(e),
                "needs an [orbit] table (free-space scenes have no atmosphere or Sun)",
            ));
        }
    }
    if effects.friction && !effects.contact {
        return Err(SceneError::value(
            "effects",
            effect_name(Effect::Friction),
            "needs \"contact\" in effects too",
        ));
    }
    Ok(effects)
}
