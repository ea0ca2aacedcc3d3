//! tethernet: tethered-net capture of space debris (Benvenuto, Lavagna &
//! Salvi 2016) as a library and an FMI 2.0 Co-Simulation FMU.
//!
//! Architecture, from data to time steps:
//! - [`scene`]: a scene file (TOML) as data, presets, overrides;
//! - [`model`]: the scene validated and compiled into flat arrays (nodes,
//!   segments, attachments) and small body structs, plus the list of force
//!   stages the scene asked for;
//! - [`state`]: what advances in time: the state vector `y` (offsets from a
//!   reference orbit, see [`model::Layout`]), the reference orbit, inputs
//!   and work counters;
//! - [`step`]: one right-hand-side evaluation as ordered stages;
//! - [`forces`]: one file per force law; [`orbit`]: Kepler, frames;
//! - [`closing`]: the closing ring and its winches (run-time segments and
//!   masses, rewritten between steps from the reeled lengths in the state);
//! - [`contact`]: narrow phase (sphere vs boxes), Hunt-Crossley, friction;
//! - [`integrators`]: verlet, rk4, dopri5, implicit behind one trait;
//! - [`diagnostics`]: energies, momenta, the non-finite check;
//! - [`sim`]: the safe API a host (CLI, FMU adapter) drives;
//! - `fmi`: the FMI 2.0 C ABI, the only module with `unsafe`.

pub mod closing;
pub mod contact;
pub mod diagnostics;
pub mod fmi;
pub mod forces;
pub mod integrators;
pub mod jacobian;
pub mod math;
pub mod model;
pub mod orbit;
pub mod outputs;
pub mod scene;
pub mod sim;
pub mod state;
pub mod step;
