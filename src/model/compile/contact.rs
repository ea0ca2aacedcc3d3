//! Contact settings and the bodies' contact shapes (compounds of boxes).

use super::checks::{R, finite, finite3, non_negative, positive, unit_quaternion};
use super::settings::effect_name;
use crate::contact::compound::{Compound, OrientedBox};
use crate::contact::hunt_crossley::{hertz_stiffness, lambda};
use crate::math::{quat_from_xyzw, v3};
use crate::model::{
    Attachment, Body, BodyContactModel, BodyPair, BodyRole, ContactModel, Effects, Roles,
    SegmentKind, Segments, ThreadCapsule,
};
use crate::scene::{BodySpec, ContactBody, ContactSpec, Effect, Scene, SceneError};

/// A body's contact shape from its `box` entries (default: one box of `size_m`).
pub(super) fn shape(path: &str, spec: &BodySpec) -> R<Compound> {
    if spec.boxes.is_empty() {
        return Ok(Compound::single(v3(spec.size_m)));
    }
    let mut boxes = vec![];
    for (k, b) in spec.boxes.iter().enumerate() {
        let p = format!("{path}.box[{k}]");
        for (a, x) in b.size_m.iter().enumerate() {
            positive(&format!("{p}.size_m[{a}]"), *x, "m")?;
        }
        let c = finite3(&format!("{p}.center_body_m"), b.center_body_m)?;
        let q = unit_quaternion(&format!("{p}.q_body_to_box"), b.q_body_to_box)?;
        boxes.push(OrientedBox {
            center_body_m: c,
            c_body_to_box: quat_from_xyzw(q).to_rotation_matrix().into_inner(),
            half_m: 0.5 * v3(b.size_m),
        });
    }
    Ok(Compound::new(boxes))
}

/// The `[contact]` table, validated (shapes and points are filled by the caller).
pub(super) fn contact(spec: &ContactSpec, effects: &Effects) -> R<ContactModel> {
    let r = positive("contact.node_radius_m", spec.node_radius_m, "m")?;
    let k_c = stiffness(spec, r)?;
    let alpha = non_negative(
        "contact.hysteresis_alpha_s_m",
        spec.hysteresis_alpha_s_m,
        "s/m",
    )?;
    let mu = non_negative("contact.friction_mu", spec.friction_mu, "")?;
    let v_s = positive("contact.friction_v_s_m_s", spec.friction_v_s_m_s, "m/s")?;
    if effects.friction && mu == 0.0 {
        return Err(SceneError::value(
            "contact.friction_mu",
            mu,
            "must be > 0 with the \"friction\" effect",
        ));
    }
    if !effects.friction && mu > 0.0 {
        return Err(SceneError::value(
            "contact.friction_mu",
            mu,
            "needs \"friction\" in effects",
        ));
    }
    check_bodies(spec)?;
    Ok(ContactModel {
        node_radius_m: r,
        k_c,
        lambda: lambda(alpha, k_c),
        alpha_s_m: alpha,
        mu,
        v_s_m_s: v_s,
        self_contact: spec.self_contact,
        shapes: vec![],
        points: vec![],
        threads: vec![],
        threads_end_at_points: false,
        thickest_thread_m: 0.0,
        point_thread_start: vec![],
        point_threads: vec![],
    })
}

/// k_c [N/m^1.5]: given, or from the Hertz materials with node radius `r` \[m\].
fn stiffness(spec: &ContactSpec, r: f64) -> R<f64> {
    let h = match (spec.stiffness_n_m1_5, &spec.hertz) {
        (Some(_), Some(_)) => {
            return Err(SceneError::new(
                "contact",
                "give either stiffness_n_m1_5 or hertz, not both",
            ));
        }
        (None, None) => {
            return Err(SceneError::new(
                "contact",
                "missing stiffness: give stiffness_n_m1_5 or a hertz table",
            ));
        }
        (Some(k), None) => return positive("contact.stiffness_n_m1_5", k, "N/m^1.5"),
        (None, Some(h)) => h,
    };
    let e1 = positive(
        "contact.hertz.node_youngs_modulus_pa",
        h.node_youngs_modulus_pa,
        "Pa",
    )?;
    let e2 = positive(
        "contact.hertz.body_youngs_modulus_pa",
        h.body_youngs_modulus_pa,
        "Pa",
    )?;
    for (p, nu) in [
        ("contact.hertz.node_poisson", h.node_poisson),
        ("contact.hertz.body_poisson", h.body_poisson),
    ] {
        if !(0.0..0.5).contains(&finite(p, nu)?) {
            return Err(SceneError::value(p, nu, "must be in [0, 0.5)"));
        }
    }
    let k = hertz_stiffness(r, e1, h.node_poisson, e2, h.body_poisson);
    if !(k.is_finite() && k > 0.0) {
        return Err(SceneError::value(
            "contact.hertz",
            k,
            "gives a non-finite contact stiffness: moduli out of range",
        ));
    }
    Ok(k)
}

/// `contact.bodies`: each named once, and something to collide.
fn check_bodies(spec: &ContactSpec) -> R<()> {
    for (k, b) in spec.bodies.iter().enumerate() {
        if spec.bodies[..k].contains(b) {
            return Err(SceneError::value(
                format!("contact.bodies[{k}]"),
                format!("\"{b:?}\"").to_lowercase(),
                "listed twice",
            ));
        }
    }
    if spec.bodies.is_empty() && !spec.self_contact {
        return Err(SceneError::new(
            "contact.bodies",
            "no body collides and self_contact is off: nothing to contact",
        ));
    }
    Ok(())
}

/// The contact model when the scene enables contact (shapes and points come later).
pub(super) fn model(scene: &Scene, effects: &Effects) -> R<Option<ContactModel>> {
    match (&scene.contact, effects.contact) {
        (Some(c), true) => Ok(Some(contact(c, effects)?)),
        (None, true) => Err(SceneError::value(
            "effects",
            effect_name(Effect::Contact),
            "needs a [contact] table",
        )),
        (Some(_), false) => Err(SceneError::new(
            "contact",
            "the [contact] table needs \"contact\" in effects",
        )),
        (None, false) => Ok(None),
    }
}

/// Contact shapes of the bodies named in `contact.bodies`; `box` entries
/// on a body that does not collide are an error.
pub(super) fn add_shapes(
    scene: &Scene,
    roles: &Roles,
    bodies: &[Body],
    cm: Option<&mut ContactModel>,
) -> R<()> {
    let mut colliding = vec![];
    if let Some(cm) = cm {
        let names = scene
            .contact
            .as_ref()
            .map(|c| c.bodies.clone())
            .unwrap_or_default();
        for (k, which) in names.iter().enumerate() {
            let (name, spec, index) = match which {
                ContactBody::Target => ("target", &scene.target, roles.target),
                ContactBody::Chaser => ("chaser", &scene.chaser, roles.chaser),
            };
            let (Some(spec), Some(b)) = (spec, index) else {
                return Err(SceneError::value(
                    format!("contact.bodies[{k}]"),
                    format!("\"{name}\""),
                    format!("the scene has no [{name}]"),
                ));
            };
            cm.shapes.push((b, shape(name, spec)?));
            colliding.push(bodies[b].name());
        }
    }
    // drag, solar pressure and body contact act on every body's boxes too
    let surfaces = scene
        .effects
        .iter()
        .any(|e| matches!(e, Effect::Drag | Effect::Srp | Effect::BodyContact));
    for (name, spec) in [("chaser", &scene.chaser), ("target", &scene.target)] {
        if let Some(s) = spec
            && !s.boxes.is_empty()
            && !surfaces
            && !colliding.iter().any(|n| n == name)
        {
            return Err(SceneError::new(
                format!("{name}.box"),
                format!(
                    "contact boxes need \"contact\" in effects and \"{name}\" in contact.bodies (or drag or srp in effects)"
                ),
            ));
        }
    }
    Ok(())
}

/// The colliding points: free nodes, then bullet knots (bullets are small:
/// their knot is the contact sphere).
pub(super) fn set_points(
    cm: &mut ContactModel,
    n_nodes: usize,
    attachments: &[Attachment],
    bodies: &[Body],
) {
    cm.points = (0..n_nodes as u32).collect();
    for (a, att) in attachments.iter().enumerate() {
        if matches!(bodies[att.body].role, BodyRole::Bullet(_)) {
            cm.points.push((n_nodes + a) as u32);
        }
    }
}

/// The net's threads as capsules of half their diameters (after
/// [`set_points`]: whether their ends are all points is kept).
pub(super) fn set_threads(cm: &mut ContactModel, segments: &Segments, diameter_m: &[f64]) {
    let net = |k: SegmentKind| {
        matches!(
            k,
            SegmentKind::NetPerimeter | SegmentKind::NetMedian | SegmentKind::NetOther
        )
    };
    cm.threads = (0..segments.len())
        .filter(|&s| net(segments.kind[s]))
        .map(|s| ThreadCapsule {
            i: segments.i[s],
            j: segments.j[s],
            radius_m: 0.5 * diameter_m[s],
        })
        .collect();
    cm.index_threads();
}

/// The chaser and the target with their shapes, when the scene has both.
pub(super) fn body_pair(scene: &Scene, roles: &Roles) -> R<Option<BodyPair>> {
    let (Some(c), Some(t), Some(cs), Some(ts)) =
        (roles.chaser, roles.target, &scene.chaser, &scene.target)
    else {
        return Ok(None);
    };
    Ok(Some(BodyPair {
        bodies: [c, t],
        shapes: [shape("chaser", cs)?, shape("target", ts)?],
    }))
}

/// The `body_contact` effect's law (it needs the [`BodyPair`]).
pub(super) fn body_contact(
    scene: &Scene,
    effects: &Effects,
    pair: Option<&BodyPair>,
) -> R<Option<BodyContactModel>> {
    if !effects.body_contact {
        if scene.body_contact.is_some() {
            return Err(SceneError::new(
                "body_contact",
                "the [body_contact] table needs \"body_contact\" in effects",
            ));
        }
        return Ok(None);
    }
    if pair.is_none() {
        return Err(SceneError::value(
            "effects",
            effect_name(Effect::BodyContact),
            "needs both a [chaser] and a [target]",
        ));
    }
    let spec = scene.body_contact.clone().unwrap_or_default();
    let k_c = positive(
        "body_contact.stiffness_n_m1_5",
        spec.stiffness_n_m1_5,
        "N/m^1.5",
    )?;
    let alpha = non_negative(
        "body_contact.hysteresis_alpha_s_m",
        spec.hysteresis_alpha_s_m,
        "s/m",
    )?;
    Ok(Some(BodyContactModel {
        k_c,
        lambda: lambda(alpha, k_c),
    }))
}
