//! Force laws, one file each. Each file has a pure kernel on plain values
//! and, where it applies to many elements, the loop over the flat arrays.

pub mod drag;
pub mod energy;
pub mod external;
pub mod gravity;
pub mod gravity_gradient;
pub mod srp;
pub mod tension;
