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
use crate::codec::{Reader, Writer};
use crate::state::State;

/// The blob's first bytes.
pub const MAGIC: &[u8; 8] = b"TNETFMU\0";
/// Version 2: winch commands are stored as a count and their values.
pub const FORMAT_VERSION: u32 = 2;

/// What `fmi2GetFMUstate` captures.
#[derive(Debug, Clone, PartialEq)]
pub struct FmuState {
    /// FNV-1a of the parameter values: a state only fits the same configuration.
    pub config_hash: u64,
    /// Mode of the instance when captured.
    pub mode: Mode,
    /// Host communication time \[s\].
    pub t_host_s: f64,
    /// `fmi2SetupExperiment` start time \[s\].
    pub t_start_s: f64,
    /// Declared stop time \[s\].
    pub t_stop_s: Option<f64>,
    /// Bit k: the absent-winch warning for winch k was given.
    pub winch_warned: u8,
    /// `None` before the simulation is built.
    pub state: Option<State>,
}

impl FmuState {
    /// The blob of `fmi2SerializeFMUstate` (module header).
    pub fn serialize(&self, guid: &str) -> Vec<u8> {
        let mut w = Writer::default();
        w.put_bytes(MAGIC);
        w.put_u32(FORMAT_VERSION);
        w.put_u32(guid.len() as u32);
        w.put_bytes(guid.as_bytes());
        w.put_u64(self.config_hash);
        w.put_u32(self.mode.as_u32());
        w.put_f64(self.t_host_s);
        w.put_f64(self.t_start_s);
        w.put_f64(self.t_stop_s.unwrap_or(f64::NAN));
        w.put_u8(self.winch_warned);
        w.put_u8(self.state.is_some() as u8);
        let payload = self.state.as_ref().map(State::encode).unwrap_or_default();
        w.put_u64(payload.len() as u64);
        w.put_bytes(&payload);
        let sum = fnv1a64(&w.bytes);
        w.put_u64(sum);
        w.bytes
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
        let mut r = Reader::new(body, MAGIC.len(), "FMU state");
        let version = r.get_u32()?;
        if version != FORMAT_VERSION {
            return Err(format!(
                "FMU state format version {version}, expected {FORMAT_VERSION}"
            ));
        }
        let n = r.get_u32()? as usize;
        let g = r.take(n)?;
        if g != guid.as_bytes() {
            return Err(format!(
                "FMU state is from the FMU {}, expected {guid}",
                String::from_utf8_lossy(g)
            ));
        }
        let config_hash = r.get_u64()?;
        let m = r.get_u32()?;
        let mode = Mode::from_u32(m).ok_or_else(|| format!("FMU state mode {m} is not a mode"))?;
        let (t_host_s, t_start_s, t_stop) = (r.get_f64()?, r.get_f64()?, r.get_f64()?);
        let winch_warned = r.get_u8()?;
        let has_state = r.get_u8()?;
        let len = usize::try_from(r.get_u64()?).unwrap_or(usize::MAX);
        let payload = r.take(len)?;
        r.finish()?;
        let state = match has_state {
            0 => None,
            1 => Some(decode_payload(payload)?),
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

/// The state in a payload; its vector length is the payload's second word
/// (the simulation checks that it fits the model).
fn decode_payload(payload: &[u8]) -> Result<State, String> {
    let n_y = payload
        .get(8..16)
        .map(|s| u64::from_le_bytes(s.try_into().expect("8 bytes")) as usize)
        .ok_or("state payload truncated")?;
    State::decode(payload, n_y)
}
