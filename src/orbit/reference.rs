//! The reference orbit: every node and body is integrated as an offset from
//! it (Encke). With gravity on it is a Kepler orbit, propagated in closed
//! form; with gravity off it moves in a straight line. It is re-centred
//! onto the system's centre of mass when the offsets grow.

use super::kepler::KeplerOrbit;
use super::propagate_kepler;
use crate::math::Vec3;

#[derive(Debug, Clone, Copy, PartialEq)]
/// The reference orbit: an anchor state at a time and the field it moves in.
pub struct Reference {
    /// Time of the anchor state [s from scene start].
    pub t_anchor_s: f64,
    /// Anchor position, ECI \[m\].
    pub r_eci_m: Vec3,
    /// Anchor velocity, ECI [m/s].
    pub v_eci_m_s: Vec3,
    /// Gravitational parameter, 0 for a straight-line reference [m^3/s^2].
    pub mu_m3_s2: f64,
}

impl Reference {
    /// Absolute ECI state of the reference at `t_s`.
    pub fn state_at(&self, t_s: f64) -> (Vec3, Vec3) {
        let dt = t_s - self.t_anchor_s;
        if self.mu_m3_s2 > 0.0 {
            propagate_kepler(self.r_eci_m, self.v_eci_m_s, dt, self.mu_m3_s2)
        } else {
            (self.r_eci_m + self.v_eci_m_s * dt, self.v_eci_m_s)
        }
    }
}

/// [`Reference::state_at`] for a caller that asks often: the anchor's orbit
/// constants are kept until the reference changes (a re-centring), and the
/// last state until the time does (the stability bound and the first
/// evaluation of a macro step share one). Same results as `state_at`.
#[derive(Debug, Clone, Default)]
pub struct ReferenceCache {
    anchor: Option<(Reference, KeplerOrbit)>,
    last: Option<(f64, Vec3, Vec3)>,
}

impl ReferenceCache {
    /// Absolute ECI state at `t_s` \[s\] of `reference`, as [`Reference::state_at`].
    pub fn state_at(&mut self, reference: &Reference, t_s: f64) -> (Vec3, Vec3) {
        if reference.mu_m3_s2 <= 0.0 {
            return reference.state_at(t_s);
        }
        let orbit = match &self.anchor {
            Some((r, orbit)) if r == reference => *orbit,
            _ => {
                let orbit =
                    KeplerOrbit::new(reference.r_eci_m, reference.v_eci_m_s, reference.mu_m3_s2);
                self.anchor = Some((*reference, orbit));
                self.last = None;
                orbit
            }
        };
        if let Some((t, r, v)) = self.last
            && t == t_s
        {
            return (r, v);
        }
        let (r, v) = orbit.state_after(t_s - reference.t_anchor_s);
        self.last = Some((t_s, r, v));
        (r, v)
    }
}
