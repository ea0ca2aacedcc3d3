//! The orbital environment beyond gravity: the atmosphere ([`atmosphere`]),
//! the Sun ([`sun`]) and the Earth's shadow ([`shadow`]).

pub mod atmosphere;
pub mod shadow;
pub mod sun;
