//! The FMI 2.0 Co-Simulation adapter: the only module with `unsafe`.
//!
//! - [`types`]: the C types of the standard;
//! - [`abi`]: the 34 exported functions, each a few lines around a safe
//!   [`instance::Instance`] method;
//! - [`modes`]: the one table of modes each function is allowed in;
//! - [`instance`]: the safe instance (parameters, inputs, output cache);
//! - [`variables`]: the variable table, driving get/set and
//! - [`xml`]: the generated `modelDescription.xml`, GUID and HTML list;
//! - [`docs`]: the same list as Markdown for the README;
//! - [`fmu_state`]: FMU state capture and its serialized format;
//! - [`log`], [`resources`], [`hash`]: host logger, resource URI, FNV-1a.

// the one allowance of the crate's deny(unsafe_code): the C ABI
#![allow(unsafe_code)]

pub mod abi;
pub mod docs;
pub mod fmu_state;
pub mod hash;
pub mod instance;
pub mod log;
pub mod modes;
pub mod resources;
pub mod types;
pub mod variables;
pub mod xml;

pub use abi::*;
pub use xml::{guid, model_description, variables_html};
