//! Net-target contact (paper sections 2.2-2.3, SPEC section 3): a node is a
//! sphere of the scene's radius; bodies are compounds of oriented boxes.
//! Kernels: the narrow phase per shape pair ([`box_point`], [`compound`]),
//! the Hunt-Crossley normal law ([`hunt_crossley`]), regularised Coulomb
//! friction ([`friction`]). Around them: the broad phase ([`broad`]), the
//! stage in the right-hand side ([`stage`]) with its memory ([`scratch`]),
//! the locally implicit contact kick ([`kick`]), and what the ledger and
//! the step bound ask of a configuration ([`query`], [`estimate`]).

pub mod body_pair;
pub mod box_box;
pub mod box_point;
pub mod broad;
pub mod compound;
pub mod estimate;
pub mod friction;
pub mod hunt_crossley;
pub mod kick;
pub mod query;
pub mod scratch;
pub mod segment_box;
pub mod sink;
pub mod stage;
pub mod threads;
