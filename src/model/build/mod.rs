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
mod frames;
mod net;
mod points;
mod settings;
mod tether;

use super::*;
use crate::orbit::Reference;
use crate::scene::*;
use frames::Frames;
use points::Builder;

type R<T> = Result<T, SceneError>;

impl Model {
    /// Validate `scene` and compile it. Never panics on any input.
    pub fn build(scene: &Scene) -> R<(Model, Reference)> {
        let integrator = settings::integrator(&scene.integrator)?;
        let orbit_state = scene.orbit.as_ref().map(frames::orbit).transpose()?;
        let effects = settings::effects(scene, orbit_state.is_some())?;
        let mut contact_model = contact::model(scene, &effects)?;
        let frames = Frames::new(orbit_state);

        let mut bld = Builder::default();
        let mut roles = Roles::default();
        let tether_points = bodies::add_chaser_and_target(scene, &frames, &mut bld, &mut roles)?;
        contact::add_shapes(scene, &roles, &bld.bodies, contact_model.as_mut())?;
        let net = net::add_net_and_bullets(scene, &frames, &mut bld, &mut roles)?;
        let tether_segments = tether::add_tether(scene, &net, &tether_points, &roles, &mut bld)?;
        let closing_segments = closing::add_ring_segments(net.ring.as_ref(), &mut bld);
        let numbered = bld.number(&tether_segments, &closing_segments)?;
        let n_nodes = numbered.nodes.mass_kg.len();

        roles.net = net.segments;
        roles.tether = tether_segments;
        roles.closing = closing_segments.clone();
        roles.net_side = net.side;
        roles.net_points = (0..net.side * net.side)
            .map(|k| numbered.index[net.first + k])
            .collect();
        if bld.bodies.is_empty() && n_nodes == 0 {
            return Err(SceneError::new(
                "scene",
                "nothing to simulate: no body, tether or net",
            ));
        }

        let mut stages = vec![];
        if effects.gravity {
            stages.push(Stage::Gravity);
        }
        if effects.j2 {
            stages.push(Stage::J2);
        }
        if effects.gravity_gradient && !bld.bodies.is_empty() {
            stages.push(Stage::GravityGradient);
        }
        if roles.chaser.is_some() {
            stages.push(Stage::ChaserInputs);
        }
        if let Some(cm) = &mut contact_model {
            contact::set_points(cm, n_nodes, &numbered.attachments, &bld.bodies);
            stages.push(Stage::Contact);
        }

        let layout = Layout::new(n_nodes, bld.bodies.len());
        let y0 = points::initial_state(&layout, &numbered.node_state, &bld.inits)?;
        let (orbit_model, reference) =
            frames::reference(orbit_state, scene.orbit.as_ref(), effects.gravity);
        let mut model = Model {
            name: scene.name.clone(),
            nodes: numbered.nodes,
            attachments: numbered.attachments,
            segments: numbered.segments,
            bodies: bld.bodies,
            roles,
            orbit: orbit_model,
            effects,
            stages,
            contact: contact_model,
            integrator,
            layout,
            y0,
            closing: None,
        };
        if let Some(pre) = net.ring {
            closing::attach_ring(&mut model, pre, &numbered.index, closing_segments.start);
        }
        Ok((model, reference))
    }
}
