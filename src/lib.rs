//! tethernet: tethered-net capture of space debris (Benvenuto, Lavagna &
//! Salvi 2016) as a library and an FMI 2.0 Co-Simulation FMU.
//!
//! From data to time steps, each layer importing only the ones above it in
//! this list (tests/architecture.rs checks that no file imports a file
//! that imports it):
//!
//! | layer | modules |
//! |---|---|
//! | kernels and data | [`math`], [`codec`], [`orbit`] (Kepler, frames, reference orbit, UTC epoch, WGS-84 altitude), [`environment`] (atmospheres, the Sun, the Earth's shadow), [`scene`] (TOML as data, presets, overrides), [`contact`]'s pure kernels ([`contact::box_point`], [`contact::compound`], [`contact::hunt_crossley`], [`contact::friction`], [`contact::broad`]) |
//! | compiled model | [`model`]: flat arrays for nodes and segments, small body structs, the closing ring's rule ([`model::ring`]), the force stages the scene asked for; built once by `Model::build` (`model/compile/`, one file per phase), never written after |
//! | force laws | [`forces`]: tension, gravity and J2, gravity gradient, drag, solar pressure, host inputs, the energy of a body in the fields (one file each) |
//! | run-time data | [`state`] (what advances and what a restored run needs), [`workspace`] (scratch and caches), [`profile`] (opt-in stage timing), [`contact::scratch`] |
//! | the step | [`step`]: one right-hand side as ordered stages (kinematics, tension, the scene's stages, attachments, derivatives); the stability bound, the Jacobian, [`contact::stage`] and the other contact passes; [`integrators`] (verlet, rk4, dopri5, implicit) behind one trait |
//! | bookkeeping | [`diagnostics`] (energy ledger, momenta, non-finite check), [`winch`] (commands, ramp, reeling), [`outputs`] |
//! | safe API | [`sim`]: what hosts drive (CLI, FMU adapter, tests) |
//! | C ABI | `fmi`: the plant's variable table and its [`fmi2::Model`], on the FMI 2.0 adapter crate `fmi2` (`fmu/fmi2/`, shared with the GNC controller); the exported functions are the only `unsafe` of this crate |
//!
//! Where each law lives: tension `forces/tension.rs` (paper eq. 1-3),
//! gravity `forces/gravity.rs`, gravity gradient `forces/gravity_gradient.rs`
//! (eq. 18), drag `forces/drag.rs` (eq. 4-5), solar pressure
//! `forces/srp.rs`, propellant `step/propulsion.rs`, contact
//! `contact/hunt_crossley.rs` (eq. 6-10) and `contact/friction.rs` (eq. 12),
//! the closing ring `model/ring.rs` and `winch.rs`. Design notes:
//! docs/design.md; the orbital environment: docs/environment.md.

#![deny(unsafe_code)]
#![warn(missing_docs)]

pub mod codec;
pub mod contact;
pub mod diagnostics;
pub mod environment;
pub mod fmi;
pub mod forces;
pub mod integrators;
pub mod math;
pub mod model;
pub mod orbit;
pub mod outputs;
pub mod profile;
pub mod scene;
pub mod series;
pub mod sim;
pub mod state;
pub mod step;
pub mod winch;
pub mod workspace;
