//! Net-target contact (paper sections 2.2-2.3, SPEC section 3): a node is a
//! sphere of the scene's radius; bodies are compounds of oriented boxes.
//! Broad phase (bounding-sphere tree), narrow phase per shape pair,
//! Hunt-Crossley normal law, regularised Coulomb friction, and the stage
//! that applies them inside the right-hand side.

pub mod box_point;
pub mod broad;
pub mod compound;
pub mod friction;
pub mod hunt_crossley;
pub mod stage;
