//! Drag and solar pressure: the `[drag]` and `[srp]` tables, the epoch, and
//! the per-segment coefficients the stages read.

use super::checks::{R, non_negative, positive};
use super::contact::shape;
use super::settings::effect_name;
use crate::contact::compound::Compound;
use crate::environment::atmosphere::Msis;
use crate::model::{Atmosphere, DragModel, Effects, Roles, SegmentKind, SrpModel};
use crate::orbit::time::Epoch;
use crate::scene::{AtmosphereModel, DragSpec, Effect, Scene, SceneError, SrpSpec};

/// Highest daily Ap the index takes.
const AP_MAX: f64 = 400.0;

/// What the environment stages need from the compiler.
pub(super) struct Environment {
    pub(super) drag: Option<DragModel>,
    pub(super) srp: Option<SrpModel>,
    pub(super) surfaces: Vec<(usize, Compound)>,
    /// `orbit.epoch`, when given.
    pub(super) epoch: Option<Epoch>,
}

/// The drag and srp models of `scene` for segments of `kinds` and
/// diameters `diameters_m`.
pub(super) fn environment(
    scene: &Scene,
    effects: &Effects,
    roles: &Roles,
    kinds: &[SegmentKind],
    diameters_m: &[f64],
) -> R<Environment> {
    let epoch = epoch(scene)?;
    table_needs_effect(scene.drag.is_some(), effects.drag, Effect::Drag, "drag")?;
    table_needs_effect(scene.srp.is_some(), effects.srp, Effect::Srp, "srp")?;
    let per_segment = |tether: f64, net: f64| -> Vec<f64> {
        kinds
            .iter()
            .zip(diameters_m)
            .map(|(k, d)| if *k == SegmentKind::Tether { tether } else { net } * d)
            .collect()
    };
    let drag = match effects.drag {
        true => {
            let spec = scene.drag.clone().unwrap_or_default();
            Some(drag(&spec, epoch, &per_segment)?)
        }
        false => None,
    };
    let srp = match effects.srp {
        true => {
            let spec = scene.srp.clone().unwrap_or_default();
            Some(srp(&spec, epoch, &per_segment)?)
        }
        false => None,
    };
    let surfaces = if effects.drag || effects.srp {
        surfaces(scene, roles)?
    } else {
        vec![]
    };
    Ok(Environment {
        drag,
        srp,
        surfaces,
        epoch,
    })
}

/// `orbit.epoch`, parsed when given.
fn epoch(scene: &Scene) -> R<Option<Epoch>> {
    let Some(text) = scene.orbit.as_ref().and_then(|o| o.epoch.as_ref()) else {
        return Ok(None);
    };
    Epoch::parse(text)
        .map(Some)
        .map_err(|e| SceneError::new("orbit.epoch", e))
}

fn table_needs_effect(table: bool, on: bool, e: Effect, name: &str) -> R<()> {
    if table && !on {
        return Err(SceneError::new(
            name,
            format!("the [{name}] table needs {} in effects", effect_name(e)),
        ));
    }
    Ok(())
}

fn drag(
    spec: &DragSpec,
    epoch: Option<Epoch>,
    per_segment: &dyn Fn(f64, f64) -> Vec<f64>,
) -> R<DragModel> {
    let cd_tether = non_negative("drag.cd_tether", spec.cd_tether, "")?;
    let cd_net = non_negative("drag.cd_net", spec.cd_net, "")?;
    let cd_bodies = non_negative("drag.cd_bodies", spec.cd_bodies, "")?;
    let atmosphere = match spec.atmosphere {
        AtmosphereModel::Exponential => Atmosphere::Exponential,
        AtmosphereModel::Nrlmsise00 => {
            let epoch = epoch.ok_or_else(|| {
                SceneError::value(
                    "drag.atmosphere",
                    "\"nrlmsise00\"",
                    "needs orbit.epoch (the model's day, time and Sun)",
                )
            })?;
            let f107 = positive("drag.f107_sfu", spec.f107_sfu, "sfu")?;
            let f107a = positive("drag.f107_average_sfu", spec.f107_average_sfu, "sfu")?;
            let ap = non_negative("drag.ap", spec.ap, "")?;
            if ap > AP_MAX {
                return Err(SceneError::value("drag.ap", ap, "must be in [0, 400]"));
            }
            Atmosphere::Nrlmsise(Box::new(Msis::new(epoch, f107, f107a, ap)))
        }
    };
    Ok(DragModel {
        atmosphere,
        thread_law: spec.thread_law,
        segment_cd_d_m: per_segment(cd_tether, cd_net),
        cd_bodies,
    })
}

fn srp(
    spec: &SrpSpec,
    epoch: Option<Epoch>,
    per_segment: &dyn Fn(f64, f64) -> Vec<f64>,
) -> R<SrpModel> {
    let epoch = epoch.ok_or_else(|| {
        SceneError::value(
            "effects",
            effect_name(Effect::Srp),
            "needs orbit.epoch (the Sun's place)",
        )
    })?;
    let mut cr = [0.0; 3];
    for (c, (key, x)) in cr.iter_mut().zip([
        ("srp.cr_tether", spec.cr_tether),
        ("srp.cr_net", spec.cr_net),
        ("srp.cr_bodies", spec.cr_bodies),
    ]) {
        *c = non_negative(key, x, "")?;
        if *c > 2.0 {
            return Err(SceneError::value(
                key,
                x,
                "must be in [0, 2] (1 absorbs, 2 mirrors)",
            ));
        }
    }
    Ok(SrpModel {
        epoch,
        segment_cr_d_m: per_segment(cr[0], cr[1]),
        cr_bodies: cr[2],
    })
}

/// The chaser's and target's outer boxes.
fn surfaces(scene: &Scene, roles: &Roles) -> R<Vec<(usize, Compound)>> {
    let mut out = vec![];
    for (name, spec, index) in [
        ("chaser", &scene.chaser, roles.chaser),
        ("target", &scene.target, roles.target),
    ] {
        if let (Some(spec), Some(b)) = (spec, index) {
            out.push((b, shape(name, spec)?));
        }
    }
    Ok(out)
}
