//! Energies, momenta and the non-finite check.
//!
//! Energy ledger: E = kinetic + elastic + potential, with velocities and
//! positions absolute (reference orbit added back); the ledger closes when
//! E(t) + dissipated(t) - external_work(t) = E(0).

use crate::forces::{energy, tension};
use crate::math::{Vec3, rotation_from, vec3_at};
use crate::model::{Masses, Model, Rigging};
use crate::state::State;

/// Energy bookkeeping \[J\].
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Energy {
    /// Kinetic energy, absolute velocities, body spin included.
    pub kinetic_j: f64,
    /// Elastic energy of threads, and of contacts (k_c x^2.5 / 2.5).
    pub elastic_j: f64,
    /// Gravitational potential (0 without gravity).
    pub potential_j: f64,
    /// Dissipated by thread damping, contact hysteresis and friction (and
    /// the clamps) since t = 0.
    pub dissipated_j: f64,
    /// Work done by host inputs since t = 0.
    pub external_work_j: f64,
    /// Work done by drag and solar pressure since t = 0 (0 without them).
    pub environment_work_j: f64,
}

impl Energy {
    /// Mechanical energy kinetic + elastic + potential.
    pub fn mechanical_j(&self) -> f64 {
        self.kinetic_j + self.elastic_j + self.potential_j
    }
    /// Conserved total: mechanical + dissipated - external and environment work.
    pub fn balance_j(&self) -> f64 {
        self.mechanical_j() + self.dissipated_j - self.external_work_j - self.environment_work_j
    }
}

/// Kinetic and potential energy of layout particle `q` (node, then bodies) \[J\].
/// `r_ref`, `v_ref`: the reference orbit's absolute state now.
fn particle_energy(
    model: &Model,
    masses: &Masses,
    state: &State,
    q: usize,
    (r_ref, v_ref): (Vec3, Vec3),
) -> (f64, f64) {
    let y = &state.y;
    let lay = &model.layout;
    let n = model.n_nodes();
    let fields = energy::Fields::of(model, state.reference.mu_m3_s2);
    if q < n {
        let (r, v) = (vec3_at(y, lay.node_r(q)), vec3_at(y, lay.node_v(q)));
        return energy::point(masses.node_kg[q], &(r_ref + r), &(v_ref + v), &fields);
    }
    let (kinetic, potential, _) = energy::body_at(model, masses, y, q - n, &fields, (r_ref, v_ref));
    (kinetic, potential)
}

/// The energy ledger at `state`, the closing ring as `rigging` has it.
pub fn energy(model: &Model, rigging: &Rigging, state: &State) -> Energy {
    let particles: Vec<usize> = (0..model.n_nodes() + model.bodies.len()).collect();
    let segments = 0..rigging.segments.len();
    let mut e = energy_of(model, rigging, state, &particles, segments);
    if let Some(cm) = &model.contact {
        let r: Vec<Vec3> = (0..model.n_points())
            .map(|p| model.point_state(&state.y, p).0)
            .collect();
        e.elastic_j += crate::contact::query::elastic_energy(model, cm, &state.y, &r);
        if !cm.threads.is_empty() {
            e.elastic_j += crate::contact::threads::elastic_energy(model, cm, &state.y, &r);
        }
    }
    if let (Some(law), Some(pair)) = (&model.body_contact, &model.pair) {
        let poses = crate::contact::body_pair::poses(&model.layout, pair, &state.y);
        let mut touches = vec![];
        crate::contact::body_pair::touches(pair, &poses, &mut touches);
        e.elastic_j += crate::contact::body_pair::elastic_energy(law, &touches);
    }
    e
}

/// The ledger's kinetic and potential energy of `particles` (layout
/// numbering) and elastic energy of `segments` only; contact energy is not
/// included. For changes that touch nothing else (a winch command).
pub fn energy_of(
    model: &Model,
    rigging: &Rigging,
    state: &State,
    particles: &[usize],
    segments: std::ops::Range<usize>,
) -> Energy {
    let y = &state.y;
    let lay = &model.layout;
    let mut e = Energy {
        dissipated_j: y[lay.dissipated()],
        external_work_j: y[lay.external_work()],
        environment_work_j: lay.environment_work().map_or(0.0, |k| y[k]),
        ..Default::default()
    };
    let reference = state.reference.state_at(state.t_s);
    for &q in particles {
        let (k, p) = particle_energy(model, &rigging.masses, state, q, reference);
        e.kinetic_j += k;
        e.potential_j += p;
    }
    let s = &rigging.segments;
    for k in segments {
        let r_j = model.point_state(y, s.j[k] as usize).0;
        let r_ij = r_j - model.point_state(y, s.i[k] as usize).0;
        e.elastic_j += tension::elastic_energy(r_ij, s.l0_m[k], s.k_n_m[k]);
    }
    e
}

/// Linear momentum \[kg m/s\] and angular momentum about the reference
/// point \[kg m^2/s\], ECI axes, in the relative frame.
pub fn momentum(model: &Model, masses: &Masses, y: &[f64]) -> (Vec3, Vec3) {
    let lay = &model.layout;
    let (mut p, mut l) = (Vec3::zeros(), Vec3::zeros());
    for i in 0..model.n_nodes() {
        let m = masses.node_kg[i];
        let (r, v) = (vec3_at(y, lay.node_r(i)), vec3_at(y, lay.node_v(i)));
        p += m * v;
        l += m * r.cross(&v);
    }
    for b in 0..model.bodies.len() {
        let (r, v, w) = (
            vec3_at(y, lay.body_r(b)),
            vec3_at(y, lay.body_v(b)),
            vec3_at(y, lay.body_w(b)),
        );
        let props = model.body_props(masses, y, b);
        let m = props.mass_kg;
        p += m * v;
        let c = rotation_from(y, lay.body_q(b)).transpose();
        l += m * r.cross(&v) + c * props.inertia_times(&w);
    }
    (p, l)
}

/// Centre of mass offset \[m\] and velocity \[m/s\] in the relative frame.
pub fn centre_of_mass(model: &Model, masses: &Masses, y: &[f64]) -> (Vec3, Vec3) {
    let lay = &model.layout;
    let (mut r, mut v, mut m_tot) = (Vec3::zeros(), Vec3::zeros(), 0.0);
    for i in 0..model.n_nodes() {
        let m = masses.node_kg[i];
        r += m * vec3_at(y, lay.node_r(i));
        v += m * vec3_at(y, lay.node_v(i));
        m_tot += m;
    }
    for b in 0..model.bodies.len() {
        let m = model.body_mass(masses, y, b).0;
        r += m * vec3_at(y, lay.body_r(b));
        v += m * vec3_at(y, lay.body_v(b));
        m_tot += m;
    }
    (r / m_tot, v / m_tot)
}

/// The first non-finite entry of `y`, named: `net knot (3, 4) velocity[1] = NaN`.
pub fn check_finite(model: &Model, y: &[f64]) -> Result<(), String> {
    let Some(k) = y.iter().position(|x| !x.is_finite()) else {
        return Ok(());
    };
    Err(format!(
        "non-finite state: {} = {}",
        name_of_entry(model, k),
        y[k]
    ))
}

/// What entry `k` of the state vector is, for messages.
fn name_of_entry(model: &Model, k: usize) -> String {
    let lay = &model.layout;
    let n = model.n_nodes();
    let np = lay.n_particles();
    if lay.pos().contains(&k) || lay.vel().contains(&k) {
        let (base, q) = if k < 3 * np {
            (k, "position")
        } else {
            (k - 3 * np, "velocity")
        };
        let p = base / 3;
        let name = if p < n {
            model.point_name(p)
        } else {
            model.bodies[p - n].name()
        };
        format!("{name} {q}[{}]", base % 3)
    } else if lay.quat().contains(&k) {
        let o = k - lay.quat().start;
        format!("{} quaternion[{}]", model.bodies[o / 4].name(), o % 4)
    } else if lay.omega().contains(&k) {
        let o = k - lay.omega().start;
        format!("{} omega_body[{}]", model.bodies[o / 3].name(), o % 3)
    } else {
        "energy ledger".to_string()
    }
}
