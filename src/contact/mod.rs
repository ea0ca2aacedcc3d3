//! Contact between the net, the tether and the bodies: broad phase, narrow phase, friction.

pub mod broad;
