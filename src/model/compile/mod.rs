//! Scene -> Model: validate every value once and compile flat arrays.
//!
//! Phases, in order (one file each): settings and effects, frames and the
//! reference orbit, chaser and target ([`bodies`]), contact shapes
//! ([`contact`]), the net and its bullets ([`net`]), the tether
//! ([`tether`]), the closing ring ([`closing`]), then numbering of free
//! nodes and attachments ([`points`]) and the initial state vector.
//!
//! Assumptions (documented here, stated again in the presets):
//! - segment mass rho A l0 is lumped half to each end; a half landing on an
//!   attachment point adds to that body's mass (its inertia is unchanged);
//! - a bullet holds its knot at the bullet's centre of mass;
//! - `damping_n_s_m` is the coefficient of every segment (SPEC 3: with a
//!   damping ratio, c = 2 xi sqrt(m_s k) = 2 xi sqrt(rho E) A does not
//!   depend on the discretisation either);
//! - LVLH velocities are as seen in the rotating LVLH frame; body rates are
//!   inertial, in body axes.
//!
//! Validation: every error is a [`SceneError`] `path = value: expectation`.
//! Every float is checked finite (TOML has `nan` and `inf`); counts are
//! capped (net 1000 cells a side, tether 100000 segments) so a hostile file
//! cannot exhaust memory; values derived from extreme inputs (k, c, lumped
//! masses, inertia inverses, the initial state) are checked finite too.
//! Building never panics.

mod bodies;
mod checks;
mod closing;
mod contact;
mod environment;
mod frames;
mod net;
mod points;
mod settings;
mod tether;

use super::{Effects, Layout, Model, Rigging, Roles, Stage};
use crate::orbit::Reference;
use crate::scene::{Scene, SceneError};
use checks::R;
use frames::Frames;
use net::NetPart;
use points::{Builder, Numbered};
use std::ops::Range;

/// The parts laid out before numbering.
struct Parts {
    bld: Builder,
    roles: Roles,
    net: NetPart,
    tether: Range<usize>,
    closing: Range<usize>,
}

impl Model {
    /// Validate `scene` and compile it. Never panics on any input.
    pub fn build(scene: &Scene) -> R<(Model, Reference)> {
        let integrator = settings::integrator(&scene.integrator)?;
        let orbit_state = scene.orbit.as_ref().map(frames::orbit).transpose()?;
        let effects = settings::effects(scene, orbit_state.is_some())?;
        let mut contact_model = contact::model(scene, &effects)?;
        let mut parts = lay_out(scene, &Frames::new(orbit_state), contact_model.as_mut())?;
        let numbered = parts.bld.number(&parts.tether, &parts.closing)?;
        let n_nodes = numbered.node_label.len();
        assign_roles(&mut parts, &numbered);
        if parts.bld.bodies.is_empty() && n_nodes == 0 {
            return Err(SceneError::new(
                "scene",
                "nothing to simulate: no body, tether or net",
            ));
        }
        if let Some(cm) = &mut contact_model {
            contact::set_points(cm, n_nodes, &numbered.attachments, &parts.bld.bodies);
            if scene.contact.as_ref().is_some_and(|c| c.threads) {
                contact::set_threads(cm, &numbered.segments, &parts.bld.seg_diameter_m);
            }
        }
        let env = environment::environment(
            scene,
            &effects,
            &parts.roles,
            &numbered.segments.kind,
            &parts.bld.seg_diameter_m,
        )?;
        let pair = contact::body_pair(scene, &parts.roles)?;
        let body_contact = contact::body_contact(scene, &effects, pair.as_ref())?;
        let stages = stages(&effects, &parts, contact_model.is_some());
        let wet_kg = parts
            .roles
            .chaser
            .map_or(0.0, |c| numbered.masses.body_kg[c]);
        let propulsion = bodies::propulsion(scene, parts.roles.chaser, wet_kg)?;
        let layout = Layout {
            environment: effects.drag || effects.srp,
            propellant: propulsion.is_some(),
            ..Layout::new(n_nodes, parts.bld.bodies.len())
        };
        let y0 = points::initial_state(&layout, &numbered.node_state, &parts.bld.inits)?;
        let (orbit, reference) =
            frames::reference(orbit_state, scene.orbit.as_ref(), effects.gravity);
        let ring = parts.net.ring.take();
        let first_ring_slot = parts.closing.start;
        let index = numbered.index.clone();
        let mut model = Model {
            name: scene.name.clone(),
            node_label: numbered.node_label,
            attachments: numbered.attachments,
            rigging: Rigging {
                segments: numbered.segments,
                masses: numbered.masses,
            },
            bodies: parts.bld.bodies,
            roles: parts.roles,
            orbit,
            effects,
            stages,
            contact: contact_model,
            body_contact,
            pair,
            drag: env.drag,
            srp: env.srp,
            propulsion,
            surfaces: env.surfaces,
            epoch: env.epoch,
            integrator,
            layout,
            y0,
            closing: None,
        };
        if let Some(pre) = ring {
            closing::attach_ring(&mut model, pre, &index, first_ring_slot);
        }
        Ok((model, reference))
    }
}

/// Bodies, contact shapes, net, bullets, tether and ring slots, in that order.
fn lay_out(
    scene: &Scene,
    frames: &Frames,
    contact_model: Option<&mut crate::model::ContactModel>,
) -> R<Parts> {
    let mut bld = Builder::default();
    let mut roles = Roles::default();
    let tether_points = bodies::add_chaser_and_target(scene, frames, &mut bld, &mut roles)?;
    contact::add_shapes(scene, &roles, &bld.bodies, contact_model)?;
    let net = net::add_net_and_bullets(scene, frames, &mut bld, &mut roles)?;
    let tether = tether::add_tether(scene, &net, &tether_points, &roles, &mut bld)?;
    let closing = closing::add_ring_segments(net.ring.as_ref(), &mut bld);
    Ok(Parts {
        bld,
        roles,
        net,
        tether,
        closing,
    })
}

/// Segment ranges and net knots in final numbering.
fn assign_roles(parts: &mut Parts, numbered: &Numbered) {
    let (net, roles) = (&parts.net, &mut parts.roles);
    roles.net = net.segments.clone();
    roles.tether = parts.tether.clone();
    roles.closing = parts.closing.clone();
    roles.net_side = net.side;
    roles.net_points = (0..net.knots)
        .map(|k| numbered.index[net.first + k])
        .collect();
}

/// The force stages the scene asked for, in pipeline order.
fn stages(effects: &Effects, parts: &Parts, contact: bool) -> Vec<Stage> {
    let has_bodies = !parts.bld.bodies.is_empty();
    [
        (effects.gravity, Stage::Gravity),
        (effects.j2, Stage::J2),
        (
            effects.gravity_gradient && has_bodies,
            Stage::GravityGradient,
        ),
        (parts.roles.chaser.is_some(), Stage::ChaserInputs),
        (contact, Stage::Contact),
        (effects.drag, Stage::Drag),
        (effects.srp, Stage::Srp),
        (effects.body_contact, Stage::BodyContact),
    ]
    .into_iter()
    .filter_map(|(on, stage)| on.then_some(stage))
    .collect()
}
