//! FMU state: a clone of the core [`State`] plus the adapter's own
//! bookkeeping (mode, host time, experiment window, configuration).
//!
//! Serialized form, little-endian:
//! `magic "TNETFMU\0" | version u32 | guid (u32 length + UTF-8) |
//!  config hash u64 | mode u32 | t_host f64 | t_start f64 | t_stop f64 (NaN: none) |
//!  winch warned u8 | has state u8 | payload length u64 | State::encode payload |
//!  FNV-1a 64 of every byte before it`.

use super::hash::fnv1a64;
use super::modes::Mode;
use crate::state::State;

pub const MAGIC: &[u8; 8] = b"TNETFMU\0";
pub const FORMAT_VERSION: u32 = 1;

/// What `fmi2GetFMUstate` captures.
#[derive(Debug, Clone, PartialEq)]
pub struct FmuState {
    /// FNV-1a of the parameter values: a state only fits the same configuration.
    pub config_hash: u64,
    pub mode: Mode,
    /// Host communication time [s].
    pub t_host_s: f64,
    /// `fmi2SetupExperiment` start time [s].
    pub t_start_s: f64,
    /// Declared stop time [s].
    pub t_stop_s: Option<f64>,
    /// Bit k: the absent-winch warning for winch k was given.
    pub winch_warned: u8,
    /// `None` before the simulation is built.
    pub state: Option<State>,
}

impl FmuState {
    pub fn serialize(&self, guid: &str) -> Vec<u8> {
        let mut b = Vec::new();
        b.extend_from_slice(MAGIC);
        b.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        b.extend_from_slice(&(guid.len() as u32).to_le_bytes());
        b.extend_from_slice(guid.as_bytes());
        b.extend_from_slice(&self.config_hash.to_le_bytes());
        b.extend_from_slice(&self.mode.as_u32().to_le_bytes());
        for x in [
            self.t_host_s,
            self.t_start_s,
            self.t_stop_s.unwrap_or(f64::NAN),
        ] {
            b.extend_from_slice(&x.to_le_bytes());
        }
        b.push(self.winch_warned);
        b.push(self.state.is_some() as u8);
        let payload = self.state.as_ref().map(State::encode).unwrap_or_default();
        b.extend_from_slice(&(payload.len() as u64).to_le_bytes());
        b.extend_from_slice(&payload);
        let sum = fnv1a64(&b);
        b.extend_from_slice(&sum.to_le_bytes());
        b
    }

    /// Inverse of [`FmuState::serialize`]; refuses a foreign, truncated or corrupted blob.
    pub fn deserialize(bytes: &[u8], guid: &str) -> Result<FmuState, String> {
        if bytes.len() < MAGIC.len() + 4 + 8 || &bytes[..8] != MAGIC {
            return Err(format!(
                "{} bytes are not a tethernet FMU state (magic bytes missing)",
                bytes.len()
            ));
        }
        let (body, sum) = bytes.split_at(bytes.len() - 8);
        let expected = u64::from_le_bytes(sum.try_into().expect("8 bytes"));
        if fnv1a64(body) != expected {
            return Err(format!(
                "checksum mismatch: the {}-byte FMU state is corrupted or truncated",
                bytes.len()
            ));
        }
        let mut r = Reader { b: body, pos: 8 };
        let version = r.u32()?;
        if version != FORMAT_VERSION {
            return Err(format!(
                "FMU state format version {version}, expected {FORMAT_VERSION}"
            ));
        }
        let n = r.u32()? as usize;
        let g = r.take(n)?;
        if g != guid.as_bytes() {
            return Err(format!(
                "FMU state is from the FMU {}, expected {guid}",
                String::from_utf8_lossy(g)
            ));
        }
        let config_hash = r.u64()?;
        let m = r.u32()?;
        let mode = Mode::from_u32(m).ok_or_else(|| format!("FMU state mode {m} is not a mode"))?;
        let (t_host_s, t_start_s, t_stop) = (r.f64()?, r.f64()?, r.f64()?);
        let winch_warned = r.take(1)?[0];
        let has_state = r.take(1)?[0];
        let len = r.u64()? as usize;
        let payload = r.take(len)?;
        if r.pos != body.len() {
            return Err(format!(
                "FMU state has {} trailing bytes",
                body.len() - r.pos
            ));
        }
        let state = match has_state {
            0 => None,
            1 => {
                // the vector length is the payload's second word; the simulation checks it fits
                let n_y = payload
                    .get(8..16)
                    .map(|s| u64::from_le_bytes(s.try_into().expect("8 bytes")) as usize);
                Some(State::decode(
                    payload,
                    n_y.ok_or("state payload truncated")?,
                )?)
            }
            v => return Err(format!("FMU state flag {v}, expected 0 or 1")),
        };
        Ok(FmuState {
            config_hash,
            mode,
            t_host_s,
            t_start_s,
            t_stop_s: (!t_stop.is_nan()).then_some(t_stop),
            winch_warned,
            state,
        })
    }
}

struct Reader<'a> {
    b: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let s = self
            .b
            .get(self.pos..self.pos.saturating_add(n))
            .ok_or_else(|| {
                format!(
                    "FMU state truncated at byte {} of {}",
                    self.pos,
                    self.b.len()
                )
            })?;
        self.pos += n;
        Ok(s)
    }
    fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(
            self.take(4)?.try_into().expect("4 bytes"),
        ))
    }
    fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(
            self.take(8)?.try_into().expect("8 bytes"),
        ))
    }
    fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_le_bytes(
            self.take(8)?.try_into().expect("8 bytes"),
        ))
    }
}
