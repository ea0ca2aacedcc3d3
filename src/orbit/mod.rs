//! Orbits: Earth constants, Kepler propagation, elements, LVLH axes, and
//! the reference orbit that every offset is measured from.

mod elements;
pub mod geodetic;
mod kepler;
mod lvlh;
mod reference;
pub mod time;

pub use elements::elements_to_eci;
pub use kepler::{KeplerOrbit, propagate_kepler};
pub use lvlh::{lvlh_axes, lvlh_omega_lvlh};
pub use reference::{Reference, ReferenceCache};

/// Earth gravitational parameter [m^3/s^2].
pub const MU_EARTH: f64 = 3.986004418e14;
/// Earth equatorial radius \[m\].
pub const R_EARTH: f64 = 6_378_137.0;
/// J2 zonal coefficient [-].
pub const J2_EARTH: f64 = 1.08262668e-3;
/// Earth rotation rate [rad/s].
pub const OMEGA_EARTH: f64 = 7.2921159e-5;
