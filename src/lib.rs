//! tethernet: tethered-net capture of space debris (Benvenuto, Lavagna &
//! Salvi 2016) as a library and an FMI 2.0 Co-Simulation FMU.

#![deny(unsafe_code)]

pub mod codec;
pub mod contact;
pub mod diagnostics;
pub mod fmi;
pub mod forces;
pub mod integrators;
pub mod math;
pub mod model;
pub mod orbit;
pub mod outputs;
pub mod profile;
pub mod scene;
pub mod sim;
pub mod state;
pub mod step;
pub mod winch;
pub mod workspace;
