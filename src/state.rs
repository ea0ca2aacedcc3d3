//! What advances in time: the state vector and everything else that a
//! restored state needs to continue bit-identically (reference orbit,
//! inputs, reeled lengths, integrator state, work counters). No hidden
//! caches elsewhere: the workspace only speeds things up, and the closing
//! ring's segments and masses follow from `closing_reeled_m` alone.
//!
//! Codec ([`State::encode`]), little-endian, fields in declaration order:
//! `t f64 | y (u64 count, f64s) | reference (t_anchor, r[3], v[3], mu) |
//!  inputs (thrust, rcs[3], torque[3], winches (u64 count, f64s)) |
//!  closing_reeled_m (u64 count, f64s) | solver (h_next, err_prev) |
//!  work (4 u64) | recenterings u64 | contact_impact u64 (0 or 1)`.

use crate::codec::{Reader, Writer};
use crate::forces::external::Inputs;
use crate::math::Vec3;
use crate::model::Model;
use crate::orbit::Reference;

/// Work counters (cumulative since the scene started).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Work {
    /// Right-hand-side (force) evaluations.
    pub rhs_evals: u64,
    /// Accepted steps (substeps).
    pub steps: u64,
    /// Rejected steps (dopri5).
    pub rejected: u64,
    /// Matrix factorizations (implicit).
    pub factorizations: u64,
}

/// Persistent integrator state.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SolverState {
    /// Dopri5: step size proposed for the next step \[s\] (0: not yet known).
    pub h_next_s: f64,
    /// Dopri5 PI controller: previous error norm.
    pub err_prev: f64,
}

/// The state of a running scene.
#[derive(Debug, Clone, PartialEq)]
pub struct State {
    /// Time since scene start \[s\].
    pub t_s: f64,
    /// State vector, see [`crate::model::Layout`].
    pub y: Vec<f64>,
    /// The reference orbit the offsets in `y` are measured from.
    pub reference: Reference,
    /// Host inputs held over the coming steps.
    pub inputs: Inputs,
    /// Length reeled in by each closing-ring span as applied (clamped) \[m\];
    /// empty without a ring. The ring's segments and masses follow from it
    /// ([`crate::model::ClosingRing::configure`]).
    pub closing_reeled_m: Vec<f64>,
    /// What the integrator carries from one call to the next.
    pub solver: SolverState,
    /// Work counters.
    pub work: Work,
    /// Times the reference orbit was re-centred.
    pub recenterings: u64,
    /// Latched when the net first touched the target (`contact.impact`).
    pub contact_impact: bool,
}

impl State {
    /// The initial state of a model.
    pub fn initial(model: &Model, reference: Reference) -> Self {
        Self {
            t_s: 0.0,
            y: model.y0.clone(),
            reference,
            inputs: Inputs::default(),
            closing_reeled_m: vec![0.0; model.winches()],
            solver: SolverState::default(),
            work: Work::default(),
            recenterings: 0,
            contact_impact: false,
        }
    }

    /// The codec's bytes (module header).
    pub fn encode(&self) -> Vec<u8> {
        let mut w = Writer::with_capacity(8 * (self.y.len() + 40));
        w.put_f64(self.t_s);
        w.put_f64_vec(&self.y);
        put_reference(&mut w, &self.reference);
        put_inputs(&mut w, &self.inputs);
        w.put_f64_vec(&self.closing_reeled_m);
        w.put_f64(self.solver.h_next_s);
        w.put_f64(self.solver.err_prev);
        put_work(&mut w, &self.work);
        w.put_u64(self.recenterings);
        w.put_u64(self.contact_impact as u64);
        w.bytes
    }

    /// Inverse of [`State::encode`]; `expected_len` is the model's state length.
    pub fn decode(bytes: &[u8], expected_len: usize) -> Result<State, String> {
        let mut r = Reader::new(bytes, 0, "state payload");
        let t_s = r.get_f64()?;
        let n = r.get_u64()?;
        if n != expected_len as u64 {
            return Err(format!(
                "state vector length {n} does not match this model's {expected_len}"
            ));
        }
        let y = r.get_f64s(expected_len)?;
        let reference = get_reference(&mut r)?;
        let inputs = get_inputs(&mut r)?;
        let closing_reeled_m = r.get_f64_vec()?;
        let solver = SolverState {
            h_next_s: r.get_f64()?,
            err_prev: r.get_f64()?,
        };
        let work = get_work(&mut r)?;
        let recenterings = r.get_u64()?;
        let contact_impact = match r.get_u64()? {
            0 => false,
            1 => true,
            x => {
                return Err(format!(
                    "state payload: contact impact flag {x} is not 0 or 1"
                ));
            }
        };
        r.finish()?;
        Ok(State {
            t_s,
            y,
            reference,
            inputs,
            closing_reeled_m,
            solver,
            work,
            recenterings,
            contact_impact,
        })
    }
}

fn put_vec3(w: &mut Writer, v: &Vec3) {
    w.put_f64s(v.as_slice());
}

fn get_vec3(r: &mut Reader) -> Result<Vec3, String> {
    Ok(Vec3::new(r.get_f64()?, r.get_f64()?, r.get_f64()?))
}

fn put_reference(w: &mut Writer, re: &Reference) {
    w.put_f64(re.t_anchor_s);
    put_vec3(w, &re.r_eci_m);
    put_vec3(w, &re.v_eci_m_s);
    w.put_f64(re.mu_m3_s2);
}

fn get_reference(r: &mut Reader) -> Result<Reference, String> {
    Ok(Reference {
        t_anchor_s: r.get_f64()?,
        r_eci_m: get_vec3(r)?,
        v_eci_m_s: get_vec3(r)?,
        mu_m3_s2: r.get_f64()?,
    })
}

fn put_inputs(w: &mut Writer, i: &Inputs) {
    w.put_f64(i.thrust_n);
    put_vec3(w, &i.rcs_force_body_n);
    put_vec3(w, &i.control_torque_body_n_m);
    w.put_f64_vec(&i.winch_reeled_m);
}

fn get_inputs(r: &mut Reader) -> Result<Inputs, String> {
    Ok(Inputs {
        thrust_n: r.get_f64()?,
        rcs_force_body_n: get_vec3(r)?,
        control_torque_body_n_m: get_vec3(r)?,
        winch_reeled_m: r.get_f64_vec()?,
    })
}

fn put_work(w: &mut Writer, k: &Work) {
    for x in [k.rhs_evals, k.steps, k.rejected, k.factorizations] {
        w.put_u64(x);
    }
}

fn get_work(r: &mut Reader) -> Result<Work, String> {
    Ok(Work {
        rhs_evals: r.get_u64()?,
        steps: r.get_u64()?,
        rejected: r.get_u64()?,
        factorizations: r.get_u64()?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A state whose every field differs from its default and from each other.
    fn distinct() -> State {
        State {
            t_s: 1.25,
            y: vec![0.5, -1.5, 2.0e-300, f64::MAX],
            reference: Reference {
                t_anchor_s: 0.75,
                r_eci_m: Vec3::new(7.0e6, -1.0, 2.0),
                v_eci_m_s: Vec3::new(3.0, 7.5e3, -4.0),
                mu_m3_s2: 3.986004418e14,
            },
            inputs: Inputs {
                thrust_n: 15.0,
                rcs_force_body_n: Vec3::new(0.1, -0.2, 0.3),
                control_torque_body_n_m: Vec3::new(-0.01, 0.02, -0.03),
                winch_reeled_m: vec![0.4, 1.6, 0.0],
            },
            closing_reeled_m: vec![0.25, 1.5],
            solver: SolverState {
                h_next_s: 3.0e-5,
                err_prev: 0.125,
            },
            work: Work {
                rhs_evals: 11,
                steps: 12,
                rejected: 13,
                factorizations: 14,
            },
            recenterings: 15,
            contact_impact: true,
        }
    }

    /// Round trip after changing one field: that field comes back.
    fn round_trips(change: impl Fn(&mut State)) {
        let mut s = distinct();
        change(&mut s);
        let back = State::decode(&s.encode(), s.y.len()).expect("decodes");
        assert_eq!(back, s);
    }

    #[test]
    fn every_field_round_trips() {
        round_trips(|_| {});
        round_trips(|s| s.t_s = -0.0);
        round_trips(|s| s.y = vec![]);
        round_trips(|s| s.reference.t_anchor_s = 9.0);
        round_trips(|s| s.reference.r_eci_m.z = -8.0);
        round_trips(|s| s.reference.v_eci_m_s.x = 1e-9);
        round_trips(|s| s.reference.mu_m3_s2 = 0.0);
        round_trips(|s| s.inputs.thrust_n = -2.0);
        round_trips(|s| s.inputs.rcs_force_body_n.y = 5.0);
        round_trips(|s| s.inputs.control_torque_body_n_m.z = 6.0);
        round_trips(|s| s.inputs.winch_reeled_m = vec![]);
        round_trips(|s| s.closing_reeled_m = vec![0.1; 16]);
        round_trips(|s| s.solver.h_next_s = 0.0);
        round_trips(|s| s.solver.err_prev = 7.0);
        round_trips(|s| s.work.rhs_evals = u64::MAX);
        round_trips(|s| s.work.steps = 0);
        round_trips(|s| s.work.rejected = 99);
        round_trips(|s| s.work.factorizations = 1 << 40);
        round_trips(|s| s.recenterings = 0);
        round_trips(|s| s.contact_impact = false);
    }

    #[test]
    fn truncated_padded_and_foreign_payloads_are_refused() {
        let s = distinct();
        let b = s.encode();
        for cut in [0, 7, 8, 15, b.len() / 2, b.len() - 1] {
            let e = State::decode(&b[..cut], s.y.len()).unwrap_err();
            assert!(
                e.contains("truncated") || e.contains("announced"),
                "{cut}: {e}"
            );
        }
        let mut long = b.clone();
        long.push(0);
        assert!(
            State::decode(&long, s.y.len())
                .unwrap_err()
                .contains("trailing")
        );
        assert!(
            State::decode(&b, s.y.len() + 1)
                .unwrap_err()
                .contains("length")
        );
        // a huge announced count is refused before anything is allocated
        let mut huge = b.clone();
        let at = 8 + 8 + 8 * s.y.len() + 8 * 8 + 8 * 7;
        huge[at..at + 8].copy_from_slice(&u64::MAX.to_le_bytes());
        assert!(
            State::decode(&huge, s.y.len())
                .unwrap_err()
                .contains("announced")
        );
        let mut flag = b;
        let n = flag.len();
        flag[n - 8] = 2;
        assert!(
            State::decode(&flag, s.y.len())
                .unwrap_err()
                .contains("impact flag")
        );
    }
}
