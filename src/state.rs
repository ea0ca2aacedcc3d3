//! What advances in time: the state vector and everything else that a
//! restored state needs to continue bit-identically (reference orbit,
//! inputs, integrator state, work counters). No hidden caches elsewhere.

use crate::forces::external::Inputs;
use crate::integrators::{SolverState, Work};
use crate::math::Vec3;
use crate::model::Model;
use crate::orbit::Reference;

#[derive(Debug, Clone, PartialEq)]
pub struct State {
    /// Time since scene start [s].
    pub t_s: f64,
    /// State vector, see [`crate::model::Layout`].
    pub y: Vec<f64>,
    pub reference: Reference,
    pub inputs: Inputs,
    /// Length reeled in by each closing-ring span as applied (clamped) [m];
    /// empty without a ring. The ring's segments and masses follow from it
    /// ([`crate::closing::configure`]).
    pub closing_reeled_m: Vec<f64>,
    pub solver: SolverState,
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

    /// Little-endian payload: every field in declaration order.
    pub fn encode(&self) -> Vec<u8> {
        let mut b = Vec::with_capacity(8 * (self.y.len() + 40));
        let f = |b: &mut Vec<u8>, x: f64| b.extend_from_slice(&x.to_le_bytes());
        let u = |b: &mut Vec<u8>, x: u64| b.extend_from_slice(&x.to_le_bytes());
        f(&mut b, self.t_s);
        u(&mut b, self.y.len() as u64);
        for &x in &self.y {
            f(&mut b, x);
        }
        let r = &self.reference;
        f(&mut b, r.t_anchor_s);
        for v in [r.r_eci_m, r.v_eci_m_s] {
            for k in 0..3 {
                f(&mut b, v[k]);
            }
        }
        f(&mut b, r.mu_m3_s2);
        let i = &self.inputs;
        f(&mut b, i.thrust_n);
        for v in [i.rcs_force_body_n, i.control_torque_body_n_m] {
            for k in 0..3 {
                f(&mut b, v[k]);
            }
        }
        for &w in &i.winch_reeled_m {
            f(&mut b, w);
        }
        u(&mut b, self.closing_reeled_m.len() as u64);
        for &s in &self.closing_reeled_m {
            f(&mut b, s);
        }
        f(&mut b, self.solver.h_next_s);
        f(&mut b, self.solver.err_prev);
        let w = &self.work;
        for x in [
            w.rhs_evals,
            w.steps,
            w.rejected,
            w.factorizations,
            self.recenterings,
            self.contact_impact as u64,
        ] {
            u(&mut b, x);
        }
        b
    }

    /// Inverse of [`State::encode`]; `expected_len` is the model's state length.
    pub fn decode(bytes: &[u8], expected_len: usize) -> Result<State, String> {
        let mut pos = 0usize;
        let mut take = || -> Result<[u8; 8], String> {
            let s = bytes.get(pos..pos + 8).ok_or_else(|| {
                format!("state payload truncated at byte {pos} of {}", bytes.len())
            })?;
            pos += 8;
            Ok(s.try_into().expect("8 bytes"))
        };
        let t_s = f64::from_le_bytes(take()?);
        let n = u64::from_le_bytes(take()?) as usize;
        if n != expected_len {
            return Err(format!(
                "state vector length {n} does not match this model's {expected_len}"
            ));
        }
        let mut y = Vec::with_capacity(n);
        for _ in 0..n {
            y.push(f64::from_le_bytes(take()?));
        }
        let mut fv = || -> Result<f64, String> { Ok(f64::from_le_bytes(take()?)) };
        let t_anchor_s = fv()?;
        let r = Vec3::new(fv()?, fv()?, fv()?);
        let v = Vec3::new(fv()?, fv()?, fv()?);
        let mu = fv()?;
        let thrust_n = fv()?;
        let rcs = Vec3::new(fv()?, fv()?, fv()?);
        let tau = Vec3::new(fv()?, fv()?, fv()?);
        let mut winch = [0.0; 8];
        for w in &mut winch {
            *w = fv()?;
        }
        let n_spans = fv()?.to_bits(); // a u64 word: the bits are the count
        // a ring has at most 8 spans (one per winch input)
        if n_spans > winch.len() as u64 {
            return Err(format!(
                "state payload has {n_spans} closing spans, at most {}",
                winch.len()
            ));
        }
        let mut closing_reeled_m = Vec::with_capacity(n_spans as usize);
        for _ in 0..n_spans {
            closing_reeled_m.push(fv()?);
        }
        let h_next_s = fv()?;
        let err_prev = fv()?;
        let mut uv = || -> Result<u64, String> { Ok(u64::from_le_bytes(take()?)) };
        let work = Work {
            rhs_evals: uv()?,
            steps: uv()?,
            rejected: uv()?,
            factorizations: uv()?,
        };
        let recenterings = uv()?;
        let contact_impact = match uv()? {
            0 => false,
            1 => true,
            x => {
                return Err(format!(
                    "state payload: contact impact flag {x} is not 0 or 1"
                ));
            }
        };
        if pos != bytes.len() {
            return Err(format!(
                "state payload has {} trailing bytes",
                bytes.len() - pos
            ));
        }
        Ok(State {
            t_s,
            y,
            reference: Reference {
                t_anchor_s,
                r_eci_m: r,
                v_eci_m_s: v,
                mu_m3_s2: mu,
            },
            inputs: Inputs {
                thrust_n,
                rcs_force_body_n: rcs,
                control_torque_body_n_m: tau,
                winch_reeled_m: winch,
            },
            closing_reeled_m,
            solver: SolverState { h_next_s, err_prev },
            work,
            recenterings,
            contact_impact,
        })
    }
}
